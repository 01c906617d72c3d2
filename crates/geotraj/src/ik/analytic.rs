//! Closed-form inverse kinematics of a 6R arm with a spherical wrist: every solution.
//!
//! Decoupling (Pieper 1968) on the product-of-exponentials form
//! `T(q) = e^[xi1 q1] ... e^[xi6 q6] M` (Murray, Li and Sastry 1994, section 3.3), with the
//! Paden-Kahan subproblems (the crate-private `ik::subproblems`):
//!
//! 1. Joints 4-6 fix the wrist centre `c`, so the goal's wrist centre is `p_w = T_goal M^-1 c`
//!    and `e^[xi1 q1] e^[xi2 q2] e^[xi3 q3] c = p_w`.
//! 2. **q1**: rotations about the parallel axes 2 and 3 keep the component along `w2`, so
//!    `w2 . e^[-xi1 q1] p_w = w2 . c`: an equation `a cos q1 + b sin q1 = k` with two roots
//!    (Front and Back shoulder).
//! 3. **q3** (subproblem 3): rotations about axis 2 keep the distance from it, so `q3` puts
//!    `e^[xi3 q3] c` at the distance of `x = e^[-xi1 q1] p_w` from axis 2: two roots (elbow Up
//!    and Down). **q2** (subproblem 1): the rotation about axis 2 taking `e^[xi3 q3] c` to `x`.
//! 4. **q4, q5** (subproblem 2): `R_w = (R1 R2 R3)^T R_goal R_M^T = R4 R5 R6` and `R_w w6 =
//!    R4 R5 w6`: two roots (NoFlip and Flip). **q6** (subproblem 1): `R6 = (R4 R5)^T R_w` applied
//!    to a vector perpendicular to `w6`.
//!
//! Up to 2 x 2 x 2 = 8 solutions. The branch names are those of [`crate::ik::Branch`].
//!
//! **Reach.** When the wrist centre is out of reach the error gives the distance by which it
//! misses the reachable set, measured in the plane of the arm (perpendicular to axis 2, after
//! `q1`): how far it is beyond the stretched arm or inside the folded arm. For arms whose axes 1
//! and 2 are perpendicular and intersect (RS06L, KUKA, ABB) this is the Euclidean distance
//! to the wrist-centre workspace. A wrist centre too close to axis 1 for a shoulder offset
//! (PUMA) is reported as inside by `offset - distance from axis 1` (m).

use super::spherical_wrist::SphericalWristArm;
use super::subproblems::{
    harmonic_equation, perpendicular, point_rotation_angle, rotate_by, rotate_point_by,
    rotation_angle, rotation_to_distance, two_axis_rotation, Angle,
};
use crate::branch::{Branch, Elbow, Shoulder, Singularities, Wrist};
use crate::error::{IkError, LimitViolation, ReachSide};
use crate::robot::JointLimits;
use nalgebra::{IsometryMatrix3, Matrix3, Vector3};
use std::f64::consts::{PI, TAU};

/// One analytic solution before joint limits: angles in `(-pi, pi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BranchSolution {
    /// Joint angles (rad), each in `(-pi, pi]`.
    pub q: [f64; 6],
    /// Its branch.
    pub branch: Branch,
    /// Singularities it sits on.
    pub singularities: Singularities,
}

/// Up to eight [`BranchSolution`]s, stored inline.
#[derive(Clone, Copy, Debug)]
pub struct BranchSolutions {
    len: usize,
    items: [BranchSolution; 8],
}

impl BranchSolutions {
    /// The solutions.
    pub fn as_slice(&self) -> &[BranchSolution] {
        &self.items[..self.len]
    }

    /// Number of solutions.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when there are none (never, for a returned value).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    fn push(&mut self, s: BranchSolution) {
        self.items[self.len] = s;
        self.len += 1;
    }
}

/// `q` wrapped into `(-pi, pi]` (the solver's angles are within `[-3 pi, 3 pi]`).
#[inline]
fn wrap(q: f64) -> f64 {
    if q > PI {
        if q - TAU > PI {
            q - 2.0 * TAU
        } else {
            q - TAU
        }
    } else if q <= -PI {
        if q + TAU <= -PI {
            q + 2.0 * TAU
        } else {
            q + TAU
        }
    } else {
        q
    }
}

/// 0 clamped into the limits: the representative of a free joint.
fn free_joint_value(limits: &JointLimits) -> f64 {
    0.0f64.clamp(limits.lower, limits.upper)
}

fn check_pose(pose: &IsometryMatrix3<f64>) -> Result<(), IkError> {
    let r: &Matrix3<f64> = pose.rotation.matrix();
    if !(pose.translation.vector.iter().all(|x| x.is_finite()) && r.iter().all(|x| x.is_finite())) {
        return Err(IkError::InvalidPose {
            reason: "it has a NaN or infinite entry".into(),
        });
    }
    let defect = (r.transpose() * r - Matrix3::identity()).abs().max();
    if defect > 1e-9 || r.determinant() < 0.0 {
        return Err(IkError::InvalidPose {
            reason: format!(
                "its rotation is not orthonormal (|R^T R - I|_max = {defect:.3e}, det = {:.6})",
                r.determinant()
            ),
        });
    }
    Ok(())
}

/// Why a branch produced nothing: the smallest position and orientation misses.
#[derive(Default)]
struct Misses {
    position: Option<(f64, ReachSide)>,
    orientation: Option<f64>,
}

impl Misses {
    fn position(&mut self, distance: f64, side: ReachSide) {
        if self.position.is_none_or(|(d, _)| distance < d) {
            self.position = Some((distance, side));
        }
    }

    fn orientation(&mut self, angle: f64) {
        if self.orientation.is_none_or(|a| angle < a) {
            self.orientation = Some(angle);
        }
    }

    fn into_error(self) -> IkError {
        match (self.position, self.orientation) {
            (Some((distance, side)), _) => IkError::Unreachable { distance, side },
            (None, Some(angle)) => IkError::UnreachableOrientation { angle },
            (None, None) => IkError::Unreachable {
                distance: 0.0,
                side: ReachSide::Outside,
            },
        }
    }
}

/// Every analytic solution for the tool pose `pose` (world frame), angles in `(-pi, pi]`,
/// without joint limits: up to 8, fewer at singularities (flagged) or when branches are out of
/// reach. Allocation-free.
///
/// Errors: [`IkError::InvalidPose`] (not finite, rotation not orthonormal),
/// [`IkError::Unreachable`] (with the distance, see the [module docs](self)),
/// [`IkError::UnreachableOrientation`].
pub fn branch_solutions(
    arm: &SphericalWristArm,
    pose: &IsometryMatrix3<f64>,
) -> Result<BranchSolutions, IkError> {
    check_pose(pose)?;
    let opt = &arm.options;
    let ax = &arm.wrist.axes;
    let w: [Vector3<f64>; 6] = std::array::from_fn(|i| ax[i].direction);
    let c = arm.wrist.wrist_centre;
    let p_w = pose.rotation * arm.wrist.wrist_centre_in_tool + pose.translation.vector;
    let r_target = pose.rotation * arm.tool_zero_rotation_inverse;
    // R_target applied to axis 6 and to the reference perpendicular to it: all the wrist
    // needs of R_w = R123^T R_target.
    let target_6 = r_target * w[5];
    let target_ref = r_target * arm.sixth_reference;

    let mut out = BranchSolutions {
        len: 0,
        items: [BranchSolution {
            q: [0.0; 6],
            branch: Branch {
                shoulder: Shoulder::Front,
                elbow: Elbow::Up,
                wrist: Wrist::NoFlip,
            },
            singularities: Singularities::default(),
        }; 8],
    };
    let mut misses = Misses::default();

    // Step 2: q1 from  a cos q1 + b sin q1 = k.
    let v = p_w - ax[0].point;
    let v_par = w[0] * w[0].dot(&v);
    let v_perp = v - v_par;
    let harmonic = harmonic_equation(
        w[1].dot(&v_perp),
        -w[1].dot(&w[0].cross(&v_perp)),
        w[1].dot(&(c - ax[0].point)) - w[1].dot(&v_par),
    );
    let mut shoulder_singular = false;
    let (q1_values, q1_count) = if harmonic.amplitude <= opt.singular_distance
        && harmonic.excess <= opt.singular_distance
    {
        shoulder_singular = true;
        ([free_joint_value(&arm.limits[0]), 0.0], 1)
    } else if harmonic.excess > opt.singular_distance {
        return Err(IkError::Unreachable {
            distance: harmonic.excess,
            side: ReachSide::Inside,
        });
    } else if harmonic.excess > -opt.singular_distance {
        shoulder_singular = true;
        ([harmonic.phi + harmonic.half, 0.0], 1)
    } else {
        (
            [harmonic.phi + harmonic.half, harmonic.phi - harmonic.half],
            2,
        )
    };

    for &q1 in &q1_values[..q1_count] {
        let a1 = Angle::new(q1);
        // Step 3: q3 by subproblem 3, q2 by subproblem 1.
        let x = rotate_point_by(&ax[0], a1.neg(), &p_w);
        let delta = perpendicular(&w[1], &(x - ax[1].point)).norm();
        let sp3 = rotation_to_distance(&ax[2], &c, &ax[1].point, delta);
        if sp3.beyond_outer > opt.singular_distance {
            misses.position(sp3.beyond_outer, ReachSide::Outside);
            continue;
        }
        if sp3.inside_inner > opt.singular_distance {
            misses.position(sp3.inside_inner, ReachSide::Inside);
            continue;
        }
        let elbow_singular =
            sp3.beyond_outer > -opt.singular_distance || sp3.inside_inner > -opt.singular_distance;
        let q3_values = [sp3.center + sp3.half, sp3.center - sp3.half];
        let q3_count = if elbow_singular { 1 } else { 2 };
        let front_world = rotate_by(&w[0], a1, &arm.front);
        let shoulder = if front_world.dot(&v_perp) >= 0.0 {
            Shoulder::Front
        } else {
            Shoulder::Back
        };
        let (t1, ref1) = (
            rotate_by(&w[0], a1.neg(), &target_6),
            rotate_by(&w[0], a1.neg(), &target_ref),
        );
        for &q3 in &q3_values[..q3_count] {
            let a3 = Angle::new(q3);
            let y = rotate_point_by(&ax[2], a3, &c);
            let a2 = point_rotation_angle(&ax[1], &y, &x);
            let elbow_side = w[1].dot(&(ax[2].point - ax[1].point).cross(&(y - ax[1].point)));
            let elbow = if elbow_side * arm.elbow_up_sign >= 0.0 {
                Elbow::Up
            } else {
                Elbow::Down
            };
            // Step 4: the wrist. R_w = R3^T R2^T R1^T R_target, applied to w6 and the reference.
            let pull_back =
                |v: &Vector3<f64>| rotate_by(&w[2], a3.neg(), &rotate_by(&w[1], a2.neg(), v));
            let (t, r_w_ref) = (pull_back(&t1), pull_back(&ref1));
            let mut wrist_pairs = [(Angle::new(0.0), Angle::new(0.0)); 2];
            let wrist_singular = w[3].cross(&t).norm() < opt.singular_angle;
            let wrist_count = if wrist_singular {
                let a4 = Angle::new(free_joint_value(&arm.limits[3]));
                let t4 = rotate_by(&w[3], a4.neg(), &t);
                wrist_pairs[0] = (a4, rotation_angle(&w[4], &w[5], &t4));
                1
            } else {
                let count = if arm.orthogonal_wrist.is_some() { 1 } else { 2 };
                let sp2 = two_axis_rotation(&w[3], &w[4], &w[5], &t, count);
                if sp2.gamma_squared < 0.0 {
                    let miss = cone_miss(&w[3], &w[4], &w[5], &t);
                    if miss > opt.singular_angle {
                        misses.orientation(miss);
                        continue;
                    }
                }
                wrist_pairs = sp2.solutions;
                if let Some(twice_aligned) = arm.orthogonal_wrist {
                    // z- is z+ turned by pi about w4 and mirrored about w5's aligned angle.
                    let (a4, a5) = wrist_pairs[0];
                    wrist_pairs[1] = (
                        Angle {
                            value: a4.value + PI,
                            cos: -a4.cos,
                            sin: -a4.sin,
                        },
                        Angle {
                            value: twice_aligned.value - a5.value,
                            cos: twice_aligned.cos * a5.cos + twice_aligned.sin * a5.sin,
                            sin: twice_aligned.sin * a5.cos - twice_aligned.cos * a5.sin,
                        },
                    );
                }
                if sp2.gamma_squared <= 0.0 {
                    1
                } else {
                    2
                }
            };
            for &(a4, a5) in &wrist_pairs[..wrist_count] {
                let u = rotate_by(&w[4], a5.neg(), &rotate_by(&w[3], a4.neg(), &r_w_ref));
                let a6 = rotation_angle(&w[5], &arm.sixth_reference, &u);
                // sin(q5 - q5_aligned)
                let flip_sine = a5.sin * arm.q5_aligned.cos - a5.cos * arm.q5_aligned.sin;
                let wrist = if flip_sine >= 0.0 {
                    Wrist::NoFlip
                } else {
                    Wrist::Flip
                };
                out.push(BranchSolution {
                    q: [q1, a2.value, q3, a4.value, a5.value, a6.value].map(wrap),
                    branch: Branch {
                        shoulder,
                        elbow,
                        wrist,
                    },
                    singularities: Singularities {
                        shoulder: shoulder_singular,
                        elbow: elbow_singular,
                        wrist: wrist_singular,
                    },
                });
            }
        }
    }
    if out.is_empty() {
        return Err(misses.into_error());
    }
    Ok(out)
}

/// The angle by which the cone of directions `rot(w_b, .) p` misses the cone of directions at
/// the angle of `q` from `w_a` (0 when they meet): why subproblem 2 has no root.
fn cone_miss(w_a: &Vector3<f64>, w_b: &Vector3<f64>, p: &Vector3<f64>, q: &Vector3<f64>) -> f64 {
    let ta = w_a.dot(q).clamp(-1.0, 1.0).acos();
    let tb = w_b.dot(p).clamp(-1.0, 1.0).acos();
    let phi = w_a.dot(w_b).clamp(-1.0, 1.0).acos();
    ((ta - tb).abs() - phi)
        .max(phi - (ta + tb))
        .max(ta + tb + phi - TAU)
        .max(0.0)
}

/// One configuration reaching the goal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution {
    /// Joint angles (rad).
    pub q: [f64; 6],
    /// Its branch.
    pub branch: Branch,
    /// Singularities it sits on.
    pub singularities: Singularities,
    /// Whether every joint is inside its position limits.
    pub within_limits: bool,
}

/// Every analytic solution of a goal, with joint limits applied.
#[derive(Clone, Debug, PartialEq)]
pub struct AnalyticIkSolutions {
    /// Inside-limit solutions, every `2 pi` equivalent of each branch inside the limits
    /// (unless [`super::AnalyticIkOptions::list_turn_equivalents`] is off), then one flagged
    /// `within_limits: false` entry for each branch with a joint outside its limits (each
    /// joint at its equivalent nearest the limits). Ordered by branch as solved.
    pub solutions: Vec<IkSolution>,
    /// The joints outside their limits, for the branches outside.
    pub violations: Vec<LimitViolation>,
}

impl AnalyticIkSolutions {
    /// The solutions inside the joint limits; [`IkError::OutsideLimits`] naming the joints when
    /// there is none.
    pub fn within_limits(&self) -> Result<Vec<IkSolution>, IkError> {
        let inside: Vec<IkSolution> = self
            .solutions
            .iter()
            .filter(|s| s.within_limits)
            .copied()
            .collect();
        if inside.is_empty() {
            Err(IkError::OutsideLimits {
                violations: self.violations.clone(),
            })
        } else {
            Ok(inside)
        }
    }
}

/// The most `2 pi` equivalents of one joint value that [`analytic_ik`] lists: a joint whose
/// limits hold more (a span above `8 pi`) gets only the one nearest its value, so that a
/// branch gives at most `4^6 = 4096` configurations however wide the limits.
pub const MAX_TURN_EQUIVALENTS: usize = 4;

/// The equivalents `q + 2 pi k` of `q` inside `limits`, appended to `out`; with `all` false, or
/// more than [`MAX_TURN_EQUIVALENTS`] of them, only the one nearest `q`. Returns false when
/// there is none.
fn turn_equivalents(q: f64, limits: &JointLimits, all: bool, out: &mut Vec<f64>) -> bool {
    let k_lo = ((limits.lower - q) / TAU).ceil();
    let k_hi = ((limits.upper - q) / TAU).floor();
    if k_lo.partial_cmp(&k_hi).is_none_or(|o| o.is_gt()) {
        return false;
    }
    if all && k_hi - k_lo < MAX_TURN_EQUIVALENTS as f64 {
        let mut k = k_lo;
        while k <= k_hi {
            let value = q + TAU * k;
            if limits.contains(value) {
                out.push(value);
            }
            k += 1.0;
        }
    } else {
        let k = 0.0f64.clamp(k_lo, k_hi);
        out.push(q + TAU * k);
    }
    true
}

/// Of the equivalents of `q`, the one nearest the interval `limits`.
fn nearest_equivalent(q: f64, limits: &JointLimits) -> f64 {
    let mid = if limits.lower.is_finite() && limits.upper.is_finite() {
        0.5 * (limits.lower + limits.upper)
    } else if limits.lower.is_finite() {
        limits.lower
    } else {
        limits.upper
    };
    let near_mid = q + TAU * ((mid - q) / TAU).round();
    let distance = |v: f64| (limits.lower - v).max(v - limits.upper).max(0.0);
    [near_mid - TAU, near_mid, near_mid + TAU]
        .into_iter()
        .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
        .unwrap_or(q)
}

/// Every analytic solution of the tool pose `pose` (world frame) of the arm, with joint limits
/// applied: see [`AnalyticIkSolutions`]; [`AnalyticIkSolutions::within_limits`] filters them.
/// Errors as [`branch_solutions`].
pub fn analytic_ik(
    arm: &SphericalWristArm,
    pose: &IsometryMatrix3<f64>,
) -> Result<AnalyticIkSolutions, IkError> {
    let branches = branch_solutions(arm, pose)?;
    let all = arm.options.list_turn_equivalents;
    let mut result = AnalyticIkSolutions {
        solutions: Vec::with_capacity(branches.len()),
        violations: Vec::new(),
    };
    let mut outside = Vec::new();
    let mut values: [Vec<f64>; 6] = Default::default();
    for b in branches.as_slice() {
        let mut ok = true;
        for (j, list) in values.iter_mut().enumerate() {
            list.clear();
            if !turn_equivalents(b.q[j], &arm.limits[j], all, list) {
                ok = false;
                result.violations.push(LimitViolation {
                    branch: b.branch,
                    joint: j + 1,
                    name: arm.names[j].clone(),
                    value: nearest_equivalent(b.q[j], &arm.limits[j]),
                    lower: arm.limits[j].lower,
                    upper: arm.limits[j].upper,
                });
            }
        }
        if !ok {
            outside.push(IkSolution {
                q: std::array::from_fn(|j| nearest_equivalent(b.q[j], &arm.limits[j])),
                branch: b.branch,
                singularities: b.singularities,
                within_limits: false,
            });
            continue;
        }
        // The Cartesian product of the per-joint equivalents, like an odometer.
        let mut index = [0usize; 6];
        loop {
            result.solutions.push(IkSolution {
                q: std::array::from_fn(|j| values[j][index[j]]),
                branch: b.branch,
                singularities: b.singularities,
                within_limits: true,
            });
            let mut j = 5;
            loop {
                index[j] += 1;
                if index[j] < values[j].len() {
                    break;
                }
                index[j] = 0;
                if j == 0 {
                    break;
                }
                j -= 1;
            }
            if index.iter().all(|&i| i == 0) {
                break;
            }
        }
    }
    result.solutions.extend(outside);
    Ok(result)
}
