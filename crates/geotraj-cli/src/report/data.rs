//! The data object a report embeds: the robot, the metric and limits, the summary text, and for
//! each method the chain's world frames at the animation frames and the chart series. A robot
//! with visuals (URDF boxes, cylinders, spheres) also gets its shapes and, per frame, the world
//! pose of every link they move with.

use geotraj::kinematics::chain_frames;
use geotraj::robot::visual::{Visual, VisualShape};
use geotraj::trajectory::{Trajectory, TrajectorySample};
use geotraj::Robot;
use nalgebra::{IsometryMatrix3, Point3, UnitQuaternion};
use serde::{Deserialize, Serialize};

/// Largest number of animation frames kept per method (the first and last sample always).
pub const MAX_FRAMES: usize = 301;
/// Largest number of chart points kept per method (the first and last sample always).
pub const MAX_CHART_POINTS: usize = 501;
/// Line colours in method order: the palette of the PNG/SVG figures (`plot/render.rs`).
const COLOURS: [&str; 6] = [
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
];

/// Everything the page shows.
#[derive(Serialize, Deserialize, Debug)]
pub struct ReportData {
    /// Page title.
    pub title: String,
    /// The robot.
    pub robot: RobotInfo,
    /// The metric, as `Metric`'s display.
    pub metric: String,
    /// How joint limits were treated.
    pub limits: String,
    /// The plain-text summary (the plan's or the comparison's table).
    pub summary: String,
    /// Duration of the move (s).
    pub duration: f64,
    /// Each method, the geodesic first.
    pub methods: Vec<MethodData>,
}

/// The robot's name and joints.
#[derive(Serialize, Deserialize, Debug)]
pub struct RobotInfo {
    /// Name.
    pub name: String,
    /// Where the model came from.
    pub source: String,
    /// Joints, base to tip.
    pub joints: Vec<JointInfo>,
    /// The shapes drawn for the links (empty when the description has none).
    #[serde(default)]
    pub visuals: Vec<VisualInfo>,
    /// How many visuals of the description are meshes (or other geometry), not drawn.
    #[serde(default)]
    pub undrawn_visuals: usize,
}

/// One shape drawn for a link.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct VisualInfo {
    /// Index of the link it moves with (0 = base, `i` = the link joint `i` moves): its pose at
    /// each frame is `Frame::links[link]`.
    pub link: usize,
    /// The description's name of the link it belongs to.
    pub name: String,
    /// `"box"`, `"cylinder"` (about its z axis) or `"sphere"`.
    pub shape: String,
    /// Box edge lengths x, y, z; cylinder `[radius, radius, length]`; sphere `[r, r, r]` (m).
    pub size: [f64; 3],
    /// Pose in the link frame: position (m, to 1e-9) and unit quaternion `[w, x, y, z]`
    /// (to 1e-9).
    pub origin: Pose,
    /// Colour (CSS `#rrggbb`), where the description gives one.
    pub colour: Option<String>,
    /// Opacity in `0..=1`.
    pub opacity: f64,
    /// World position of [`surface_point`] of the shape at the first frame of each method
    /// (`null` for a failed one) and at its last: what the page's drawn meshes are checked
    /// against.
    pub check: Vec<Option<[[f64; 3]; 2]>>,
}

/// A rigid pose: position `p` (m) and unit quaternion `q = [w, x, y, z]`.
#[derive(Serialize, Deserialize, Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// Position (m).
    pub p: [f64; 3],
    /// Rotation as a unit quaternion `[w, x, y, z]`.
    pub q: [f64; 4],
}

/// One joint's name, kind and limits (SI; `null` where a limit is absent or infinite).
#[derive(Serialize, Deserialize, Debug)]
pub struct JointInfo {
    /// Name.
    pub name: String,
    /// Revolute (rad) or prismatic (m).
    pub revolute: bool,
    /// Lower position limit.
    pub lower: Option<f64>,
    /// Upper position limit.
    pub upper: Option<f64>,
    /// Velocity limit.
    pub velocity: Option<f64>,
    /// Effort limit.
    pub effort: Option<f64>,
}

/// One method: its frames and charts, or why it failed.
#[derive(Serialize, Deserialize, Debug)]
pub struct MethodData {
    /// Name ("geodesic", "joint linear", ...).
    pub name: String,
    /// Line colour (CSS).
    pub colour: String,
    /// Why the method has no trajectory.
    pub error: Option<String>,
    /// The animation frames (empty on error).
    pub frames: Vec<Frame>,
    /// The chart series (empty on error).
    pub charts: Option<Charts>,
}

/// The chain at one sample, world frame (m): what the 3D view draws.
#[derive(Serialize, Deserialize, Debug, Clone, PartialEq)]
pub struct Frame {
    /// Time (s).
    pub t: f64,
    /// The points the links join, base to tool (to 1e-6 m): the base origin, then for each
    /// joint its origin and the origin of the link it moves, then the tool origin.
    pub points: Vec<[f64; 3]>,
    /// World axis of each joint (to 1e-6).
    pub axes: Vec<[f64; 3]>,
    /// Tool position `P` (m, to 1e-9 m), by forward kinematics of the sample's `q`.
    pub tool_p: [f64; 3],
    /// Tool rotation `R = [n o a]`, row-major (to 1e-6).
    pub tool_r: [f64; 9],
    /// World pose of each link, base first (to 1e-9), when the robot has visuals to draw;
    /// otherwise empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub links: Vec<Pose>,
}

/// Chart series, each a list over the kept samples.
#[derive(Serialize, Deserialize, Debug)]
pub struct Charts {
    /// Time (s).
    pub t: Vec<f64>,
    /// Joint positions, one list per joint.
    pub q: Vec<Vec<f64>>,
    /// Joint velocities.
    pub qd: Vec<Vec<f64>>,
    /// Joint accelerations.
    pub qdd: Vec<Vec<f64>>,
    /// Joint jerks.
    pub qddd: Vec<Vec<f64>>,
    /// Tool position x, y, z (m).
    pub tool_p: Vec<Vec<f64>>,
    /// Tool linear velocity x, y, z (m/s).
    pub tool_v: Vec<Vec<f64>>,
    /// Tool linear acceleration (m/s^2).
    pub tool_a: Vec<Vec<f64>>,
    /// Tool linear jerk (m/s^3).
    pub tool_j: Vec<Vec<f64>>,
    /// Tool path speed `|v|` (m/s).
    pub speed: Vec<f64>,
    /// Distance of the tool from the straight segment between its end positions (mm).
    pub line_mm: Vec<f64>,
}

/// A method's name and its trajectory, or the message of its failure.
pub struct MethodInput<'a> {
    /// Name.
    pub name: &'a str,
    /// The trajectory or the error message.
    pub trajectory: Result<&'a Trajectory, String>,
}

/// Indices `0 = i_0 < i_1 < ... < i_k = len - 1`, evenly spread, at most `max` of them.
pub fn kept_indices(len: usize, max: usize) -> Vec<usize> {
    if len == 0 {
        return Vec::new();
    }
    let step = (len - 1).div_ceil(max.saturating_sub(1).max(1)).max(1);
    let mut idx: Vec<usize> = (0..len).step_by(step).collect();
    if idx.last() != Some(&(len - 1)) {
        idx.push(len - 1);
    }
    idx
}

/// `x` rounded to 1e-9: the tool position (m), far below the 1e-6 m the view is checked to.
fn nano(x: f64) -> f64 {
    (x * 1e9).round() / 1e9
}

/// `x` rounded to 1e-6: what the view only draws (link points in m, unit axes, the tool's
/// rotation), a thousandth of a millimetre on screen.
fn micro(x: f64) -> f64 {
    (x * 1e6).round() / 1e6
}

/// `x` to 6 significant digits, as the charts show it; the JSON stays short.
fn significant(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    format!("{x:.5e}").parse().unwrap_or(x)
}

fn limit(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// `pose` to 1e-9 (position in m, quaternion components), the quaternion with `w >= 0`.
fn pose(pose: &IsometryMatrix3<f64>) -> Pose {
    let p = pose.translation.vector;
    let q = UnitQuaternion::from_rotation_matrix(&pose.rotation);
    let sign = if q.w < 0.0 { -1.0 } else { 1.0 };
    Pose {
        p: [nano(p.x), nano(p.y), nano(p.z)],
        q: [q.w, q.i, q.j, q.k].map(|c| nano(sign * c)),
    }
}

/// A point on the surface of `shape`, in its own frame: a box's `(+x, -y, +z)` corner, a
/// cylinder's top rim at `+y`, a sphere's point on `+x`. Away from the shape's centre, it
/// moves with the shape's rotation as well as its position.
pub fn surface_point(shape: &VisualShape) -> Point3<f64> {
    match *shape {
        VisualShape::Box { size } => Point3::new(size[0] / 2.0, -size[1] / 2.0, size[2] / 2.0),
        VisualShape::Cylinder { radius, length } => Point3::new(0.0, radius, length / 2.0),
        VisualShape::Sphere { radius } => Point3::new(radius, 0.0, 0.0),
    }
}

/// World pose of link `link` (0 = base) at `q`.
fn link_pose(robot: &Robot, q: &[f64], link: usize) -> IsometryMatrix3<f64> {
    let f = chain_frames(robot, q);
    if link == 0 {
        f.base
    } else {
        f.link[link - 1]
    }
}

/// `[r, g, b]` in `0..=1` as CSS `#rrggbb`.
fn css_colour(rgb: &[f64]) -> String {
    let byte = |c: f64| (c.clamp(0.0, 1.0) * 255.0).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        byte(rgb[0]),
        byte(rgb[1]),
        byte(rgb[2])
    )
}

/// One visual of link `link`, with its surface point's world position at the ends of each
/// of `methods`.
fn visual_info(robot: &Robot, link: usize, v: &Visual, methods: &[MethodInput]) -> VisualInfo {
    let (shape, size) = match v.shape {
        VisualShape::Box { size } => ("box", size),
        VisualShape::Cylinder { radius, length } => ("cylinder", [radius, radius, length]),
        VisualShape::Sphere { radius } => ("sphere", [radius; 3]),
    };
    let point = surface_point(&v.shape);
    let at = |q: &[f64]| {
        let w = link_pose(robot, q, link) * v.origin * point;
        [w.x, w.y, w.z]
    };
    VisualInfo {
        link,
        name: v.link.clone(),
        shape: shape.to_string(),
        size,
        origin: pose(&v.origin),
        colour: v.rgba.map(|c| css_colour(&c[..3])),
        opacity: v.rgba.map_or(1.0, |c| c[3]),
        check: methods
            .iter()
            .map(|m| match &m.trajectory {
                Ok(t) if !t.samples.is_empty() => {
                    Some([at(&t.samples[0].q), at(&t.samples[t.samples.len() - 1].q)])
                }
                _ => None,
            })
            .collect(),
    }
}

/// The robot's name, source, joints and visuals, the visuals checked at the ends of each of
/// `methods`.
pub fn robot_info_with_visuals(robot: &Robot, methods: &[MethodInput]) -> RobotInfo {
    let mut info = robot_info(robot);
    if let Some(v) = robot.visuals() {
        info.visuals = v
            .links
            .iter()
            .enumerate()
            .flat_map(|(link, list)| list.iter().map(move |x| (link, x)))
            .map(|(link, x)| visual_info(robot, link, x, methods))
            .collect();
        info.undrawn_visuals = v.undrawn;
    }
    info
}

/// The robot's name, source and joints.
pub fn robot_info(robot: &Robot) -> RobotInfo {
    RobotInfo {
        name: robot.name().to_string(),
        source: robot.source().to_string(),
        joints: robot
            .joints()
            .iter()
            .map(|j| JointInfo {
                name: j.name.clone(),
                revolute: matches!(j.kind, geotraj::robot::JointKind::Revolute),
                lower: limit(j.limits.lower),
                upper: limit(j.limits.upper),
                velocity: j.limits.velocity.and_then(limit),
                effort: j.limits.effort.and_then(limit),
            })
            .collect(),
        visuals: Vec::new(),
        undrawn_visuals: 0,
    }
}

/// The chain's frame at one sample, by `chain_frames` of its `q`; with the links' world poses
/// when the robot has visuals to draw.
pub fn frame(robot: &Robot, s: &TrajectorySample) -> Frame {
    let f = chain_frames(robot, &s.q);
    let v = |p: nalgebra::Vector3<f64>| [micro(p.x), micro(p.y), micro(p.z)];
    let mut points = vec![v(f.base_origin())];
    for i in 0..f.dof() {
        points.push(v(f.joint_origin[i]));
        points.push(v(f.link_origin(i)));
    }
    points.push(v(f.tool_position()));
    let p = f.tool_position();
    let tool_p = [nano(p.x), nano(p.y), nano(p.z)];
    let r = f.tool.rotation.matrix();
    let mut tool_r = [0.0; 9];
    for row in 0..3 {
        for col in 0..3 {
            tool_r[3 * row + col] = micro(r[(row, col)]);
        }
    }
    Frame {
        t: s.t,
        points,
        axes: (0..f.dof())
            .map(|i| {
                let a = f.axis[i];
                [micro(a.x), micro(a.y), micro(a.z)]
            })
            .collect(),
        tool_p,
        tool_r,
        links: if robot.visuals().is_some_and(|v| v.count() > 0) {
            std::iter::once(&f.base)
                .chain(&f.link[..f.dof()])
                .map(pose)
                .collect()
        } else {
            Vec::new()
        },
    }
}

/// The chart series of `traj` at the samples `idx`.
fn charts(traj: &Trajectory, idx: &[usize]) -> Charts {
    let samples: Vec<&TrajectorySample> = idx.iter().map(|&i| &traj.samples[i]).collect();
    let n = traj.joint_names.len();
    let per_joint = |f: &dyn Fn(&TrajectorySample, usize) -> f64| -> Vec<Vec<f64>> {
        (0..n)
            .map(|j| samples.iter().map(|s| significant(f(s, j))).collect())
            .collect()
    };
    let xyz = |f: &dyn Fn(&TrajectorySample) -> nalgebra::Vector3<f64>| -> Vec<Vec<f64>> {
        (0..3)
            .map(|k| samples.iter().map(|s| significant(f(s)[k])).collect())
            .collect()
    };
    let p0 = traj.samples[0].tool.position;
    let d = traj.samples[traj.samples.len() - 1].tool.position - p0;
    let len2 = d.norm_squared();
    Charts {
        t: samples.iter().map(|s| significant(s.t)).collect(),
        q: per_joint(&|s, j| s.q[j]),
        qd: per_joint(&|s, j| s.qd[j]),
        qdd: per_joint(&|s, j| s.qdd[j]),
        qddd: per_joint(&|s, j| s.qddd[j]),
        tool_p: xyz(&|s| s.tool.position),
        tool_v: xyz(&|s| s.tool.velocity.linear),
        tool_a: xyz(&|s| s.tool.acceleration.linear),
        tool_j: xyz(&|s| s.tool.jerk.linear),
        speed: samples
            .iter()
            .map(|s| significant(s.tool.velocity.linear.norm()))
            .collect(),
        line_mm: samples
            .iter()
            .map(|s| {
                let r = s.tool.position - p0;
                let u = if len2 > 0.0 {
                    (r.dot(&d) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                significant((r - d * u).norm() * 1e3)
            })
            .collect(),
    }
}

/// One method's data: frames at up to [`MAX_FRAMES`] samples and charts at up to
/// [`MAX_CHART_POINTS`], both evenly spread and including the first and last sample.
pub fn method_data(robot: &Robot, index: usize, m: &MethodInput) -> MethodData {
    let colour = COLOURS[index % COLOURS.len()].to_string();
    match &m.trajectory {
        Ok(traj) if !traj.samples.is_empty() => MethodData {
            name: m.name.to_string(),
            colour,
            error: None,
            frames: kept_indices(traj.samples.len(), MAX_FRAMES)
                .into_iter()
                .map(|i| frame(robot, &traj.samples[i]))
                .collect(),
            charts: Some(charts(
                traj,
                &kept_indices(traj.samples.len(), MAX_CHART_POINTS),
            )),
        },
        Ok(_) => MethodData {
            name: m.name.to_string(),
            colour,
            error: Some("no samples".into()),
            frames: Vec::new(),
            charts: None,
        },
        Err(e) => MethodData {
            name: m.name.to_string(),
            colour,
            error: Some(e.clone()),
            frames: Vec::new(),
            charts: None,
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kept_indices_start_at_zero_end_at_the_last_and_stay_within_the_bound() {
        for (len, max) in [
            (1, 5),
            (2, 5),
            (5001, 301),
            (5001, 1001),
            (7, 3),
            (300, 301),
        ] {
            let idx = kept_indices(len, max);
            assert_eq!(idx[0], 0);
            assert_eq!(*idx.last().unwrap(), len - 1);
            assert!(idx.len() <= max, "{len} {max}: {}", idx.len());
            assert!(idx.windows(2).all(|w| w[0] < w[1]));
        }
        assert_eq!(kept_indices(300, 301).len(), 300);
        assert!(kept_indices(0, 10).is_empty());
    }

    #[test]
    fn a_failed_method_keeps_its_message_and_has_nothing_to_draw() {
        let robot = geotraj::robot::builtin::ur5();
        let m = method_data(
            &robot,
            3,
            &MethodInput {
                name: "cartesian line+IK",
                trajectory: Err("no IK solution at t = 1.2 s".into()),
            },
        );
        assert_eq!(m.error.as_deref(), Some("no IK solution at t = 1.2 s"));
        assert!(m.frames.is_empty() && m.charts.is_none());
        assert_eq!(m.colour, "#d62728");
    }

    #[test]
    fn a_frame_chains_base_joints_links_and_tool_at_the_fk_pose() {
        let robot = geotraj::robot::builtin::ur5();
        let planner = geotraj::planner::Planner::new(
            &robot,
            geotraj::planner::PlanOptions {
                rate: 50.0,
                duration: 1.0,
                ..Default::default()
            },
        );
        let from = [0.0, -1.2, 1.5, -1.8, -1.57, 0.0];
        let to = [0.6, -1.0, 1.3, -1.9, -1.57, 0.3];
        let plan = planner.plan(&from[..], &to[..]).unwrap();
        let s = plan.trajectory.samples.last().unwrap();
        let f = frame(&robot, s);
        assert_eq!(f.points.len(), 2 + 2 * 6);
        let fk = geotraj::kinematics::forward_kinematics(&robot, &to);
        for k in 0..3 {
            assert!((f.tool_p[k] - fk.translation.vector[k]).abs() < 1e-9);
            for c in 0..3 {
                assert!((f.tool_r[3 * k + c] - fk.rotation.matrix()[(k, c)]).abs() < 1e-6);
            }
        }
        for a in &f.axes {
            let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            assert!((norm - 1.0).abs() < 1e-5, "{a:?}");
        }
    }
}
