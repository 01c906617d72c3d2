//! Solutions that differ only by whole turns of revolute joints: the same tool pose reached with
//! joint `i` at `q_i + 2 pi k`. [`turn_equivalence_classes`] groups them, so that a list of
//! inverse-kinematics solutions can show each distinct solution once with its equivalents.

use crate::robot::{JointKind, Robot};
use std::f64::consts::TAU;

/// How far (rad or m) two joint values may be from differing by a whole number of turns (a
/// prismatic joint: from being equal) and still count as equivalent: well above the numerical
/// solver's accuracy, far below any distinct solution.
pub const TURN_EQUIVALENCE_TOLERANCE: f64 = 1e-6;

/// True when `a` and `b` differ only by whole turns of revolute joints of `robot`.
pub fn turn_equivalent(robot: &Robot, a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len()
        && robot
            .joints()
            .iter()
            .zip(a.iter().zip(b))
            .all(|(j, (x, y))| {
                let d = x - y;
                match j.kind {
                    JointKind::Revolute => {
                        (d - TAU * (d / TAU).round()).abs() <= TURN_EQUIVALENCE_TOLERANCE
                    }
                    JointKind::Prismatic => d.abs() <= TURN_EQUIVALENCE_TOLERANCE,
                }
            })
}

/// The indices of `solutions` grouped by [`turn_equivalent`], each group in the order given and
/// the groups in the order of their first member. A solution joins the first group whose first
/// member it is equivalent to.
pub fn turn_equivalence_classes<Q: AsRef<[f64]>>(
    robot: &Robot,
    solutions: &[Q],
) -> Vec<Vec<usize>> {
    let mut classes: Vec<Vec<usize>> = Vec::new();
    for (k, q) in solutions.iter().enumerate() {
        match classes
            .iter_mut()
            .find(|c| turn_equivalent(robot, solutions[c[0]].as_ref(), q.as_ref()))
        {
            Some(class) => class.push(k),
            None => classes.push(vec![k]),
        }
    }
    classes
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::builtin::ur5;

    #[test]
    fn solutions_a_turn_apart_share_a_class_and_others_do_not() {
        let robot = ur5();
        let a = [0.1, -1.0, 1.2, -0.5, 0.3, 0.2];
        let mut b = a;
        b[0] -= TAU;
        b[5] += 2.0 * TAU;
        let mut c = a;
        c[2] += 0.5;
        let mut d = a;
        d[3] += TAU + 1e-3;
        let classes = turn_equivalence_classes(&robot, &[a, c, b, d]);
        assert_eq!(classes, vec![vec![0, 2], vec![1], vec![3]]);
        assert!(!turn_equivalent(&robot, &a, &a[..5]));
    }
}
