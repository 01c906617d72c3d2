//! What a link looks like: the primitive shapes of URDF `<visual>` elements, for drawing.
//!
//! Visuals play no part in kinematics or dynamics; a [`Robot`](super::Robot) carries them only
//! so that a viewer can draw the arm as its description shows it. Each visual is posed in the
//! frame of the model link it moves with (the base, or the link a joint moves), the frame
//! [`crate::kinematics::chain_frames`] gives the world pose of: its world pose at `q` is
//! `T_link(q) origin`.

use nalgebra::IsometryMatrix3;

/// A primitive shape, centred on its visual frame's origin (URDF `<geometry>`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum VisualShape {
    /// A box with these edge lengths along the frame's x, y, z (m).
    Box {
        /// Edge lengths (m).
        size: [f64; 3],
    },
    /// A cylinder about the frame's z axis.
    Cylinder {
        /// Radius (m).
        radius: f64,
        /// Length along z (m).
        length: f64,
    },
    /// A sphere.
    Sphere {
        /// Radius (m).
        radius: f64,
    },
}

/// One drawable visual.
#[derive(Clone, Debug, PartialEq)]
pub struct Visual {
    /// The URDF link the visual belongs to (a link rigidly attached to a model link keeps its
    /// own name here).
    pub link: String,
    /// Pose of the shape's frame in the model link's frame.
    pub origin: IsometryMatrix3<f64>,
    /// The shape.
    pub shape: VisualShape,
    /// Colour `[r, g, b, a]`, each in `0..=1`, where the description gives one.
    pub rgba: Option<[f64; 4]>,
}

/// The visuals of a robot: per model link (base first, as [`super::Robot::links`]) the shapes
/// that move with it, and how many visuals could not be drawn.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RobotVisuals {
    /// `dof + 1` lists, base first.
    pub links: Vec<Vec<Visual>>,
    /// Visuals whose geometry is not a box, cylinder or sphere (meshes): not drawn.
    pub undrawn: usize,
}

impl RobotVisuals {
    /// Number of drawable visuals over all links.
    pub fn count(&self) -> usize {
        self.links.iter().map(Vec::len).sum()
    }
}
