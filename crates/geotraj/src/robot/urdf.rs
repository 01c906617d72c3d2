//! URDF import: a serial chain between two links of a URDF tree, as a [`Robot`].
//!
//! Reads the `<link>` and `<joint>` children of `<robot>` (ROS URDF specification,
//! <http://wiki.ros.org/urdf/XML>) with the `roxmltree` XML parser, and the `<material>` colours
//! of its visuals; every other element (`<gazebo>`, `<transmission>`, collisions) is ignored.
//!
//! * The chain runs from the base link down to the tip link. Each revolute, continuous
//!   (limits `-inf..inf`) or prismatic joint on it becomes a [`Joint`]; a fixed joint on it is
//!   merged into the origin of the next moving joint, or into the robot's `tool` after the last
//!   one. Floating and planar joints, and mimic joints, on the chain are errors.
//! * Joint origins are `Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)` (the URDF convention); axes
//!   (default `1 0 0`) are normalized, and a zero axis is an error.
//! * A zero `velocity` or `effort` limit is read as "not given" (URDF files use 0 for unknown,
//!   e.g. the ROS-Industrial KUKA descriptions); a negative one is an error.
//! * Every link of the base's subtree that is not a chain link is rigidly attached, with the
//!   joints between at `q = 0`, to the nearest chain body above it: fixed children of chain
//!   links, links after the tip (hand, flange) and links off the chain (gripper fingers). Their
//!   inertials are lumped into that body: total mass, mass-weighted centre of mass, and inertia
//!   tensors moved to the common centre of mass by the parallel-axis theorem,
//!   `I = sum_k R_k I_k R_k^T + m_k (|d_k|^2 E - d_k d_k^T)`, `d_k = c_k - c`
//!   (Featherstone, *Rigid Body Dynamics Algorithms*, 2008, sec. 2.13).
//! * Inertials: a link without `<inertial>`, or with mass 0 and an all-zero inertia tensor (the
//!   usual marker of a frame-only link such as `panda_link8` or `tool0`), contributes nothing;
//!   a moving body that receives nothing keeps `inertial: None`. Any other inertial of a moving
//!   body must have a positive mass and a positive-definite inertia obeying the triangle
//!   inequality; errors name the URDF link. The fixed base and everything rigidly attached to
//!   it do not move and carry no kinetic energy: the model's base link gets `inertial: None`
//!   and their inertials are not checked.
//! * Links not below the base link are not part of the model.
//! * Visuals: each `<visual>` box, cylinder or sphere of a link below the base becomes a
//!   [`Visual`] of the model link that link is rigidly attached to (by the same rule as the
//!   inertials), posed `pose_link origin_visual` in that model link's frame, where `pose_link`
//!   places the URDF link in it (the fixed joints between, at `q = 0`). Its colour is the
//!   `<material>`'s `<color rgba>`, given inline or by the name of a top-level `<material>`.
//!   Meshes (and any other geometry) are counted in [`RobotVisuals::undrawn`]. A URDF with any
//!   `<visual>` below the base gives a robot with [`Robot::visuals`].

use super::visual::{RobotVisuals, Visual, VisualShape};
use super::{check_inertial, Inertial, Joint, JointKind, JointLimits, Link, Robot, RobotSpec};
use crate::error::{RobotError, UrdfError};
use nalgebra::{IsometryMatrix3, Matrix3, Point3, Rotation3, Translation3, Unit, Vector3};

/// The serial chain from link `base` (default: the root link) to link `tip` (default: the
/// single leaf below the base) of a URDF document, as a validated [`Robot`] named after the
/// URDF robot.
pub fn robot_from_urdf(
    urdf: &str,
    base: Option<&str>,
    tip: Option<&str>,
) -> Result<Robot, RobotError> {
    let tree = UrdfTree::parse(urdf)?;
    let base = tree.base_link(base)?;
    let tip = match tip {
        Some(name) => tree.link_index(name, "tip")?,
        None => {
            let leaves = tree.leaves_below(base);
            if leaves.len() != 1 {
                return Err(UrdfError::AmbiguousTip {
                    base: tree.links[base].name.clone(),
                    leaves: leaves.iter().map(|&l| tree.links[l].name.clone()).collect(),
                }
                .into());
            }
            leaves[0]
        }
    };
    let path = tree.path(base, tip)?;
    tree.build(base, tip, &path)
}

/// The leaf links (links without child joints) below link `base` (default: the root link):
/// the candidate tips of [`robot_from_urdf`], in document order.
pub fn urdf_leaves(urdf: &str, base: Option<&str>) -> Result<Vec<String>, RobotError> {
    let tree = UrdfTree::parse(urdf)?;
    let base = tree.base_link(base)?;
    Ok(tree
        .leaves_below(base)
        .into_iter()
        .map(|l| tree.links[l].name.clone())
        .collect())
}

/// A URDF joint type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum UrdfJointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

impl UrdfJointType {
    fn parse(text: &str) -> Option<Self> {
        Some(match text {
            "revolute" => Self::Revolute,
            "continuous" => Self::Continuous,
            "prismatic" => Self::Prismatic,
            "fixed" => Self::Fixed,
            "floating" => Self::Floating,
            "planar" => Self::Planar,
            _ => return None,
        })
    }
}

/// `<limit>` of a joint, as written.
#[derive(Clone, Copy, Debug)]
struct UrdfLimit {
    lower: f64,
    upper: f64,
    effort: Option<f64>,
    velocity: Option<f64>,
}

/// `<inertial>` of a link, in the link frame.
#[derive(Clone, Copy, Debug)]
struct UrdfInertial {
    mass: f64,
    /// Pose of the inertial frame (origin at the centre of mass) in the link frame.
    origin: IsometryMatrix3<f64>,
    /// Inertia about the centre of mass, in the inertial frame's axes.
    inertia: Matrix3<f64>,
}

impl UrdfInertial {
    /// Mass 0 with a zero tensor: a frame-only link.
    fn is_massless_marker(&self) -> bool {
        self.mass == 0.0 && self.inertia.iter().all(|&x| x == 0.0)
    }
}

/// `<visual>` of a link, in the link frame: a primitive, or a mesh (or other geometry) that is
/// not drawn.
#[derive(Clone, Copy, Debug)]
enum UrdfVisual {
    Primitive {
        origin: IsometryMatrix3<f64>,
        shape: VisualShape,
        rgba: Option<[f64; 4]>,
    },
    Undrawn,
}

#[derive(Clone, Debug)]
struct UrdfLink {
    name: String,
    inertial: Option<UrdfInertial>,
    visuals: Vec<UrdfVisual>,
}

#[derive(Clone, Debug)]
struct UrdfJoint {
    name: String,
    kind: UrdfJointType,
    parent: usize,
    child: usize,
    origin: IsometryMatrix3<f64>,
    axis: Vector3<f64>,
    limit: Option<UrdfLimit>,
    mimic: Option<String>,
}

/// The kinematic tree of a URDF document.
#[derive(Clone, Debug)]
struct UrdfTree {
    name: String,
    links: Vec<UrdfLink>,
    joints: Vec<UrdfJoint>,
    /// Per link: the joint whose child it is.
    parent_joint: Vec<Option<usize>>,
    /// Per link: the joints whose parent it is, in document order.
    child_joints: Vec<Vec<usize>>,
    root: usize,
}

/// The element children of `node` with tag `tag`.
fn children<'a, 'i>(
    node: roxmltree::Node<'a, 'i>,
    tag: &'static str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    node.children()
        .filter(move |n| n.is_element() && n.tag_name().name() == tag)
}

fn child<'a, 'i>(
    node: roxmltree::Node<'a, 'i>,
    tag: &'static str,
) -> Option<roxmltree::Node<'a, 'i>> {
    children(node, tag).next()
}

fn attribute<'a>(
    node: roxmltree::Node<'a, '_>,
    element: &dyn Fn() -> String,
    name: &'static str,
) -> Result<&'a str, UrdfError> {
    node.attribute(name)
        .ok_or_else(|| UrdfError::MissingAttribute {
            element: element(),
            attribute: name,
        })
}

fn number(
    node: roxmltree::Node<'_, '_>,
    element: &dyn Fn() -> String,
    name: &'static str,
    default: Option<f64>,
) -> Result<f64, UrdfError> {
    let Some(text) = node.attribute(name) else {
        return default.ok_or_else(|| UrdfError::MissingAttribute {
            element: element(),
            attribute: name,
        });
    };
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(UrdfError::BadNumber {
            element: element(),
            attribute: name,
            text: text.to_string(),
            expected: "a finite number",
        }),
    }
}

fn triple(
    node: roxmltree::Node<'_, '_>,
    element: &dyn Fn() -> String,
    name: &'static str,
    default: [f64; 3],
) -> Result<[f64; 3], UrdfError> {
    let Some(text) = node.attribute(name) else {
        return Ok(default);
    };
    let bad = || UrdfError::BadNumber {
        element: element(),
        attribute: name,
        text: text.to_string(),
        expected: "3 finite numbers",
    };
    let values: Vec<f64> = text
        .split_whitespace()
        .map(|s| s.parse::<f64>().ok().filter(|v| v.is_finite()))
        .collect::<Option<_>>()
        .ok_or_else(bad)?;
    values.try_into().map_err(|_| bad())
}

/// `Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)` from an `<origin>` element (identity if absent).
fn origin(
    parent: roxmltree::Node<'_, '_>,
    element: &dyn Fn() -> String,
) -> Result<IsometryMatrix3<f64>, UrdfError> {
    let Some(node) = child(parent, "origin") else {
        return Ok(IsometryMatrix3::identity());
    };
    let element = || format!("{} <origin>", element());
    let [x, y, z] = triple(node, &element, "xyz", [0.0; 3])?;
    let [roll, pitch, yaw] = triple(node, &element, "rpy", [0.0; 3])?;
    Ok(IsometryMatrix3::from_parts(
        Translation3::new(x, y, z),
        rpy_rotation(roll, pitch, yaw),
    ))
}

/// The URDF rotation `Rz(yaw) Ry(pitch) Rx(roll)`.
fn rpy_rotation(roll: f64, pitch: f64, yaw: f64) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), yaw)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), pitch)
        * Rotation3::from_axis_angle(&Vector3::x_axis(), roll)
}

/// `<color rgba>` of a `<material>`: 4 numbers in `0..=1`.
fn colour(
    material: roxmltree::Node<'_, '_>,
    element: &dyn Fn() -> String,
) -> Result<Option<[f64; 4]>, UrdfError> {
    let Some(node) = child(material, "color") else {
        return Ok(None);
    };
    let element = || format!("{} <color>", element());
    let text = attribute(node, &element, "rgba")?;
    let values: Option<Vec<f64>> = text
        .split_whitespace()
        .map(|s| s.parse::<f64>().ok().filter(|v| (0.0..=1.0).contains(v)))
        .collect();
    values
        .and_then(|v| <[f64; 4]>::try_from(v).ok())
        .map(Some)
        .ok_or_else(|| UrdfError::BadNumber {
            element: element(),
            attribute: "rgba",
            text: text.to_string(),
            expected: "4 numbers in 0..1",
        })
}

/// A dimension of a primitive: a positive finite number.
fn dimension(
    node: roxmltree::Node<'_, '_>,
    element: &dyn Fn() -> String,
    name: &'static str,
) -> Result<f64, UrdfError> {
    let v = number(node, element, name, None)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(UrdfError::BadNumber {
            element: element(),
            attribute: name,
            text: node.attribute(name).unwrap_or_default().to_string(),
            expected: "a positive number",
        })
    }
}

/// The `<visual>` elements of a link; `materials` are the top-level named colours.
fn parse_visuals(
    node: roxmltree::Node<'_, '_>,
    link: &str,
    materials: &[(String, [f64; 4])],
) -> Result<Vec<UrdfVisual>, UrdfError> {
    let mut out = Vec::new();
    for (k, visual) in children(node, "visual").enumerate() {
        let element = || format!("link {link:?} <visual> {}", k + 1);
        let geometry = child(visual, "geometry").ok_or_else(|| UrdfError::MissingElement {
            element: element(),
            child: "geometry",
        })?;
        let Some(shape_node) = geometry.children().find(|n| n.is_element()) else {
            return Err(UrdfError::MissingElement {
                element: format!("{} <geometry>", element()),
                child: "box, cylinder, sphere or mesh",
            });
        };
        let tag = shape_node.tag_name().name();
        let shape_element = || format!("{} <{tag}>", element());
        let shape = match tag {
            "box" => {
                let text = attribute(shape_node, &shape_element, "size")?;
                let size = triple(shape_node, &shape_element, "size", [0.0; 3])?;
                if !size.iter().all(|&d| d > 0.0) {
                    return Err(UrdfError::BadNumber {
                        element: shape_element(),
                        attribute: "size",
                        text: text.to_string(),
                        expected: "3 positive numbers",
                    });
                }
                VisualShape::Box { size }
            }
            "cylinder" => VisualShape::Cylinder {
                radius: dimension(shape_node, &shape_element, "radius")?,
                length: dimension(shape_node, &shape_element, "length")?,
            },
            "sphere" => VisualShape::Sphere {
                radius: dimension(shape_node, &shape_element, "radius")?,
            },
            _ => {
                out.push(UrdfVisual::Undrawn);
                continue;
            }
        };
        let rgba = match child(visual, "material") {
            Some(material) => {
                let material_element = || format!("{} <material>", element());
                match colour(material, &material_element)? {
                    Some(c) => Some(c),
                    None => material.attribute("name").and_then(|name| {
                        materials.iter().find(|(n, _)| n == name).map(|&(_, c)| c)
                    }),
                }
            }
            None => None,
        };
        out.push(UrdfVisual::Primitive {
            origin: origin(visual, &element)?,
            shape,
            rgba,
        });
    }
    Ok(out)
}

fn parse_inertial(
    node: roxmltree::Node<'_, '_>,
    link: &str,
) -> Result<Option<UrdfInertial>, UrdfError> {
    let Some(inertial) = child(node, "inertial") else {
        return Ok(None);
    };
    let element = || format!("link {link:?} <inertial>");
    let mass_node = child(inertial, "mass").ok_or_else(|| UrdfError::MissingElement {
        element: element(),
        child: "mass",
    })?;
    let mass = number(
        mass_node,
        &|| format!("{} <mass>", element()),
        "value",
        None,
    )?;
    let inertia_node = child(inertial, "inertia").ok_or_else(|| UrdfError::MissingElement {
        element: element(),
        child: "inertia",
    })?;
    let inertia_element = || format!("{} <inertia>", element());
    let mut values = [0.0; 6];
    for (value, name) in values
        .iter_mut()
        .zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"])
    {
        *value = number(inertia_node, &inertia_element, name, None)?;
    }
    let [ixx, ixy, ixz, iyy, iyz, izz] = values;
    Ok(Some(UrdfInertial {
        mass,
        origin: origin(inertial, &element)?,
        inertia: Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
    }))
}

impl UrdfTree {
    fn parse(text: &str) -> Result<UrdfTree, UrdfError> {
        let doc = roxmltree::Document::parse(text).map_err(|e| UrdfError::Xml(e.to_string()))?;
        let robot = doc.root_element();
        if robot.tag_name().name() != "robot" {
            return Err(UrdfError::NotRobot(robot.tag_name().name().to_string()));
        }
        let name = attribute(robot, &|| "<robot>".to_string(), "name")?.to_string();

        let mut materials: Vec<(String, [f64; 4])> = Vec::new();
        for node in children(robot, "material") {
            let name = attribute(node, &|| "a top-level <material>".to_string(), "name")?;
            if let Some(c) = colour(node, &|| format!("material {name:?}"))? {
                materials.push((name.to_string(), c));
            }
        }

        let mut links: Vec<UrdfLink> = Vec::new();
        for node in children(robot, "link") {
            let link_name = attribute(node, &|| "a <link>".to_string(), "name")?;
            if links.iter().any(|l| l.name == link_name) {
                return Err(UrdfError::DuplicateLink(link_name.to_string()));
            }
            links.push(UrdfLink {
                name: link_name.to_string(),
                inertial: parse_inertial(node, link_name)?,
                visuals: parse_visuals(node, link_name, &materials)?,
            });
        }
        let find_link = |joint: &str, link: &str| {
            links
                .iter()
                .position(|l| l.name == link)
                .ok_or_else(|| UrdfError::UndefinedLink {
                    joint: joint.to_string(),
                    link: link.to_string(),
                })
        };

        let mut joints: Vec<UrdfJoint> = Vec::new();
        for node in children(robot, "joint") {
            let joint_name = attribute(node, &|| "a <joint>".to_string(), "name")?.to_string();
            if joints.iter().any(|j| j.name == joint_name) {
                return Err(UrdfError::DuplicateJoint(joint_name));
            }
            let element = || format!("joint {joint_name:?}");
            let kind_text = attribute(node, &element, "type")?;
            let kind =
                UrdfJointType::parse(kind_text).ok_or_else(|| UrdfError::UnknownJointType {
                    joint: joint_name.clone(),
                    kind: kind_text.to_string(),
                })?;
            let link_of = |tag: &'static str| -> Result<usize, UrdfError> {
                let n = child(node, tag).ok_or_else(|| UrdfError::MissingElement {
                    element: element(),
                    child: tag,
                })?;
                let link = attribute(n, &|| format!("{} <{tag}>", element()), "link")?;
                find_link(&joint_name, link)
            };
            let parent = link_of("parent")?;
            let child_link = link_of("child")?;
            let axis = match child(node, "axis") {
                Some(n) => triple(
                    n,
                    &|| format!("{} <axis>", element()),
                    "xyz",
                    [1.0, 0.0, 0.0],
                )?,
                None => [1.0, 0.0, 0.0],
            };
            let limit = match child(node, "limit") {
                Some(n) => {
                    let el = || format!("{} <limit>", element());
                    let optional = |name| -> Result<Option<f64>, UrdfError> {
                        let v = number(n, &el, name, Some(0.0))?;
                        Ok((v != 0.0).then_some(v))
                    };
                    Some(UrdfLimit {
                        lower: number(n, &el, "lower", Some(0.0))?,
                        upper: number(n, &el, "upper", Some(0.0))?,
                        effort: optional("effort")?,
                        velocity: optional("velocity")?,
                    })
                }
                None => None,
            };
            if limit.is_none() && matches!(kind, UrdfJointType::Revolute | UrdfJointType::Prismatic)
            {
                return Err(UrdfError::MissingElement {
                    element: element(),
                    child: "limit",
                });
            }
            let mimic = match child(node, "mimic") {
                Some(n) => {
                    Some(attribute(n, &|| format!("{} <mimic>", element()), "joint")?.to_string())
                }
                None => None,
            };
            joints.push(UrdfJoint {
                origin: origin(node, &element)?,
                name: joint_name,
                kind,
                parent,
                child: child_link,
                axis: Vector3::from(axis),
                limit,
                mimic,
            });
        }

        let mut parent_joint: Vec<Option<usize>> = vec![None; links.len()];
        let mut child_joints: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
        for (j, joint) in joints.iter().enumerate() {
            if let Some(first) = parent_joint[joint.child] {
                return Err(UrdfError::SeveralParents {
                    link: links[joint.child].name.clone(),
                    first: joints[first].name.clone(),
                    second: joint.name.clone(),
                });
            }
            parent_joint[joint.child] = Some(j);
            child_joints[joint.parent].push(j);
        }
        let roots: Vec<usize> = (0..links.len())
            .filter(|&l| parent_joint[l].is_none())
            .collect();
        let tree = UrdfTree {
            name,
            links,
            joints,
            parent_joint,
            child_joints,
            root: roots.first().copied().unwrap_or(0),
        };
        // One root from which every link is reached: otherwise several trees, or a cycle.
        if roots.len() != 1 || tree.subtree(tree.root).len() != tree.links.len() {
            return Err(UrdfError::NotATree {
                roots: roots.iter().map(|&l| tree.links[l].name.clone()).collect(),
            });
        }
        Ok(tree)
    }

    fn link_index(&self, name: &str, role: &'static str) -> Result<usize, UrdfError> {
        self.links
            .iter()
            .position(|l| l.name == name)
            .ok_or_else(|| UrdfError::UnknownLink {
                role,
                link: name.to_string(),
            })
    }

    fn base_link(&self, base: Option<&str>) -> Result<usize, UrdfError> {
        match base {
            Some(name) => self.link_index(name, "base"),
            None => Ok(self.root),
        }
    }

    /// The links of the subtree rooted at `link` (itself first), depth first.
    fn subtree(&self, link: usize) -> Vec<usize> {
        let mut out = Vec::new();
        let mut stack = vec![link];
        while let Some(l) = stack.pop() {
            out.push(l);
            stack.extend(
                self.child_joints[l]
                    .iter()
                    .rev()
                    .map(|&j| self.joints[j].child),
            );
        }
        out
    }

    /// Leaves below `base`, in document order of the links.
    fn leaves_below(&self, base: usize) -> Vec<usize> {
        let mut leaves: Vec<usize> = self
            .subtree(base)
            .into_iter()
            .filter(|&l| self.child_joints[l].is_empty())
            .collect();
        leaves.sort_unstable();
        leaves
    }

    /// The joints from `base` down to `tip`.
    fn path(&self, base: usize, tip: usize) -> Result<Vec<usize>, UrdfError> {
        let mut path = Vec::new();
        let mut link = tip;
        while link != base {
            match self.parent_joint[link] {
                Some(j) => {
                    path.push(j);
                    link = self.joints[j].parent;
                }
                None => {
                    return Err(UrdfError::TipNotBelowBase {
                        base: self.links[base].name.clone(),
                        tip: self.links[tip].name.clone(),
                    })
                }
            }
        }
        path.reverse();
        Ok(path)
    }

    fn build(&self, base: usize, tip: usize, path: &[usize]) -> Result<Robot, RobotError> {
        // Moving joints of the chain, with fixed joints merged into the next origin.
        let mut joints = Vec::new();
        let mut pending = IsometryMatrix3::identity();
        // Per URDF link on the path: the model body it belongs to (0 = base).
        let mut body_of_joint_child = std::collections::HashMap::new();
        let mut body = 0;
        for &j in path {
            let joint = &self.joints[j];
            if let Some(mimicked) = &joint.mimic {
                if joint.kind != UrdfJointType::Fixed {
                    return Err(UrdfError::MimicOnChain {
                        joint: joint.name.clone(),
                        mimicked: mimicked.clone(),
                    }
                    .into());
                }
            }
            let kind = match joint.kind {
                UrdfJointType::Fixed => {
                    pending *= joint.origin;
                    body_of_joint_child.insert(j, body);
                    continue;
                }
                UrdfJointType::Revolute | UrdfJointType::Continuous => JointKind::Revolute,
                UrdfJointType::Prismatic => JointKind::Prismatic,
                UrdfJointType::Floating | UrdfJointType::Planar => {
                    return Err(UrdfError::UnsupportedJoint {
                        joint: joint.name.clone(),
                        kind: if joint.kind == UrdfJointType::Floating {
                            "floating"
                        } else {
                            "planar"
                        },
                    }
                    .into())
                }
            };
            let norm = joint.axis.norm();
            if norm == 0.0 {
                return Err(UrdfError::ZeroAxis {
                    joint: joint.name.clone(),
                }
                .into());
            }
            let limits = match (joint.kind, joint.limit) {
                (UrdfJointType::Continuous, limit) => JointLimits {
                    lower: f64::NEG_INFINITY,
                    upper: f64::INFINITY,
                    velocity: limit.and_then(|l| l.velocity),
                    effort: limit.and_then(|l| l.effort),
                    acceleration: None,
                    jerk: None,
                },
                (_, Some(l)) => JointLimits {
                    lower: l.lower,
                    upper: l.upper,
                    velocity: l.velocity,
                    effort: l.effort,
                    acceleration: None,
                    jerk: None,
                },
                (_, None) => {
                    return Err(UrdfError::MissingElement {
                        element: format!("joint {:?}", joint.name),
                        child: "limit",
                    }
                    .into())
                }
            };
            joints.push(Joint {
                name: joint.name.clone(),
                kind,
                origin: pending * joint.origin,
                axis: Unit::new_unchecked(joint.axis / norm),
                limits,
            });
            pending = IsometryMatrix3::identity();
            body += 1;
            body_of_joint_child.insert(j, body);
        }

        // Every link below the base, placed in its body's frame at q = 0.
        let n = joints.len();
        let mut parts: Vec<Vec<(usize, IsometryMatrix3<f64>)>> = vec![Vec::new(); n + 1];
        let mut stack = vec![(base, 0usize, IsometryMatrix3::identity())];
        while let Some((link, body, pose)) = stack.pop() {
            parts[body].push((link, pose));
            for &j in self.child_joints[link].iter().rev() {
                let joint = &self.joints[j];
                let next = match body_of_joint_child.get(&j) {
                    Some(&b) if b != body => (joint.child, b, IsometryMatrix3::identity()),
                    _ => (joint.child, body, pose * joint.origin),
                };
                stack.push(next);
            }
        }

        let mut links = vec![Link {
            name: self.links[base].name.clone(),
            inertial: None,
        }];
        // The chain link each moving joint drives.
        let mut body_links = Vec::with_capacity(n);
        for &j in path {
            let joint = &self.joints[j];
            if joint.kind != UrdfJointType::Fixed {
                body_links.push(joint.child);
            }
        }
        for (body, &link) in body_links.iter().enumerate() {
            links.push(Link {
                name: self.links[link].name.clone(),
                inertial: self.lumped_inertial(&parts[body + 1])?,
            });
        }

        let mut visuals = RobotVisuals {
            links: vec![Vec::new(); n + 1],
            undrawn: 0,
        };
        let mut any_visual = false;
        for (body, body_parts) in parts.iter().enumerate() {
            for &(link, pose) in body_parts {
                for visual in &self.links[link].visuals {
                    any_visual = true;
                    match *visual {
                        UrdfVisual::Primitive {
                            origin,
                            shape,
                            rgba,
                        } => visuals.links[body].push(Visual {
                            link: self.links[link].name.clone(),
                            origin: pose * origin,
                            shape,
                            rgba,
                        }),
                        UrdfVisual::Undrawn => visuals.undrawn += 1,
                    }
                }
            }
        }

        let robot = Robot::new(RobotSpec {
            name: self.name.clone(),
            source: format!(
                "URDF robot {:?}, chain {} -> {}",
                self.name, self.links[base].name, self.links[tip].name
            ),
            base: IsometryMatrix3::identity(),
            joints,
            links,
            tool: pending,
        })?;
        if any_visual {
            robot.with_visuals(visuals)
        } else {
            Ok(robot)
        }
    }

    /// The inertials of `parts` (links with their poses in the body frame) combined into one,
    /// about the common centre of mass, in the body frame's axes.
    fn lumped_inertial(
        &self,
        parts: &[(usize, IsometryMatrix3<f64>)],
    ) -> Result<Option<Inertial>, RobotError> {
        let mut bodies: Vec<Inertial> = Vec::new();
        for &(link, pose) in parts {
            let Some(inertial) = self.links[link].inertial else {
                continue;
            };
            if inertial.is_massless_marker() {
                continue;
            }
            let own = Inertial {
                mass: inertial.mass,
                center_of_mass: Vector3::zeros(),
                inertia: inertial.inertia,
            };
            check_inertial(&self.links[link].name, &own)?;
            let frame = pose * inertial.origin;
            let r = frame.rotation.matrix();
            bodies.push(Inertial {
                mass: inertial.mass,
                center_of_mass: (frame * Point3::origin()).coords,
                inertia: r * inertial.inertia * r.transpose(),
            });
        }
        if bodies.is_empty() {
            return Ok(None);
        }
        let mass: f64 = bodies.iter().map(|b| b.mass).sum();
        let com = bodies
            .iter()
            .map(|b| b.center_of_mass * b.mass)
            .sum::<Vector3<f64>>()
            / mass;
        let inertia = bodies
            .iter()
            .map(|b| {
                let d = b.center_of_mass - com;
                b.inertia + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * b.mass
            })
            .sum::<Matrix3<f64>>();
        Ok(Some(Inertial {
            mass,
            center_of_mass: com,
            inertia,
        }))
    }
}

/// The Franka Panda of `tests/data/robots/panda.urdf` (vendored in this crate), to its flange
/// `panda_link8`: the tests' real 7-joint arm.
#[cfg(test)]
pub(crate) fn shared_panda() -> crate::Robot {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/robots/panda.urdf");
    let text = std::fs::read_to_string(path).expect("tests/data/robots/panda.urdf");
    robot_from_urdf(&text, None, Some("panda_link8")).unwrap()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpy_is_z_yaw_then_y_pitch_then_x_roll() {
        let (r, p, y) = (0.3, -0.7, 1.1);
        let expected = Rotation3::from_euler_angles(r, p, y);
        assert!(
            (rpy_rotation(r, p, y).matrix() - expected.matrix())
                .abs()
                .max()
                < 1e-15
        );
    }
}
