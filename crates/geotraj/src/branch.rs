//! Names of the up to eight analytic solutions of a 6R arm with a spherical wrist, and of the
//! singularities a goal or a path can meet: value types that the kinematics, the inverse
//! kinematics and the errors share, depending on nothing else in the crate.
//!
//! The definitions are geometric and computed from the model, so they hold for any arm the
//! analytic solver accepts. Notation: world axes `w1..w6` (as oriented in the model), `f` the
//! model's *front* direction (below), `up` the direction of `w1` that points to world `+z`
//! (`w1` itself when axis 1 is horizontal).
//!
//! - **Shoulder** [`Shoulder::Front`] / [`Shoulder::Back`]: the wrist centre lies on the front /
//!   back side of the plane through axis 1 parallel to axis 2. The front side is the side where
//!   the wrist centre lies at the zero configuration (or the side `w1 x w2` points to, when the
//!   zero configuration's wrist centre lies on that plane). For an arm with a shoulder offset
//!   (PUMA 560) these are the classic *righty* / *lefty* postures (which is which depends on the
//!   offset's sign); for the RS06L, KUKA and ABB arms it is reaching forward vs. reaching back
//!   over the top.
//! - **Elbow** [`Elbow::Up`] / [`Elbow::Down`]: whether the elbow (axis 3) lies above or below the
//!   line from the shoulder (axis 2) to the wrist centre, judged in the Front posture and
//!   mirrored in the Back posture, so that it is a property of `q3` alone. Precisely: with `s`,
//!   `e`, `c` points of axis 2, axis 3 and the wrist centre and `a2` the world axis 2, the elbow
//!   is Up when `sign(a2 . ((e - s) x (c - s)))` equals `sign(w2 . (up x f))` evaluated at the zero
//!   configuration (where an Up elbow of an arm reaching along `f` sits on the `up` side).
//! - **Wrist** [`Wrist::NoFlip`] / [`Wrist::Flip`]: `sin(q5 - q5_aligned) > 0` / `< 0`, where
//!   `q5_aligned` is the angle of joint 5 at which axes 4 and 6 point the same way (0 in the DH
//!   models of the RS06L, PUMA, KUKA and ABB arms, so NoFlip is `0 < q5 < pi`). The two wrist
//!   solutions are `(q4, q5, q6)` and about `(q4 + pi, 2 q5_aligned - q5, q6 + pi)`.

use std::fmt;

/// Shoulder posture: which side of the plane through axis 1 parallel to axis 2 holds the
/// wrist centre (see the docs of [`crate::ik`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Shoulder {
    /// The zero configuration's side.
    Front,
    /// The other side.
    Back,
}

/// Elbow posture (see the docs of [`crate::ik`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Elbow {
    /// Elbow above the shoulder-wrist line in the Front posture.
    Up,
    /// Elbow below it.
    Down,
}

/// Wrist posture (see the docs of [`crate::ik`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Wrist {
    /// `sin(q5 - q5_aligned) > 0`.
    NoFlip,
    /// `sin(q5 - q5_aligned) < 0`.
    Flip,
}

/// The branch of one analytic solution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Branch {
    /// Shoulder posture.
    pub shoulder: Shoulder,
    /// Elbow posture.
    pub elbow: Elbow,
    /// Wrist posture.
    pub wrist: Wrist,
}

impl fmt::Display for Branch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self.shoulder {
            Shoulder::Front => "front",
            Shoulder::Back => "back",
        };
        let e = match self.elbow {
            Elbow::Up => "up",
            Elbow::Down => "down",
        };
        let w = match self.wrist {
            Wrist::NoFlip => "no flip",
            Wrist::Flip => "flip",
        };
        write!(f, "shoulder {s}, elbow {e}, wrist {w}")
    }
}

/// Singularities an analytic solution sits on (within the solver's tolerances). At one, two
/// branches coincide or a joint is free; the solver returns one representative solution.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Singularities {
    /// The wrist centre is on axis 1: `q1` is free; the representative has `q1` = 0 clamped
    /// into the limits. The Front and Back postures coincide.
    pub shoulder: bool,
    /// The arm is stretched or folded: the wrist centre is at the largest or smallest distance
    /// from axis 2 that the elbow allows. The Up and Down postures coincide.
    pub elbow: bool,
    /// Axes 4 and 6 are aligned: only `q4 + q6` (or `q4 - q6`) is fixed; the representative has
    /// `q4` = 0 clamped into the limits. The Flip and NoFlip postures coincide.
    pub wrist: bool,
}

impl Singularities {
    /// True when the solution is on any singularity.
    pub fn any(&self) -> bool {
        self.shoulder || self.elbow || self.wrist
    }
}

/// Which singularity a configuration is near.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SingularityKind {
    /// Axes 4 and 6 aligned (spherical wrist).
    Wrist,
    /// Arm stretched or folded.
    Elbow,
    /// Wrist centre in the plane of axes 1 and 2 (on axis 1 without shoulder offset).
    Shoulder,
    /// Not a 6R spherical-wrist arm: a kinematic singularity named by its lost direction.
    Other,
}

impl fmt::Display for SingularityKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SingularityKind::Wrist => "wrist",
            SingularityKind::Elbow => "elbow",
            SingularityKind::Shoulder => "shoulder",
            SingularityKind::Other => "kinematic",
        })
    }
}

impl SingularityKind {
    /// How far from the singularity `closeness` is, in words with units: the unit is the
    /// kind's (see [`crate::kinematics::SingularityProximity::closeness`]).
    pub fn describe_closeness(&self, closeness: f64) -> String {
        match self {
            SingularityKind::Wrist => {
                format!("{closeness:.3e} rad (angle of axes 4 and 6 from aligned)")
            }
            SingularityKind::Elbow => format!(
                "{:.3} mm (wrist centre from the edge of the elbow's reach)",
                closeness * 1e3
            ),
            SingularityKind::Shoulder => format!(
                "{:.3} mm (wrist centre from the plane of axes 1 and 2)",
                closeness * 1e3
            ),
            SingularityKind::Other => {
                format!("{closeness:.3e} (smallest singular value of the weighted Jacobian)")
            }
        }
    }
}
