//! The paper's Table 2 recomputed from its Table 3 by forward kinematics.

use geotraj::kinematics::forward_kinematics;
use geotraj::paper::{table2_erratum, TABLE2_GOAL, TABLE2_START, TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;

#[test]
fn fk_of_table3_reproduces_table2_position_and_approach() {
    let robot = rs06l();
    for (q, printed) in [(TABLE3_START, TABLE2_START), (TABLE3_GOAL, TABLE2_GOAL)] {
        let pose = forward_kinematics(&robot, &q);
        let p_mm = pose.translation.vector * 1000.0;
        for k in 0..3 {
            assert!(
                (p_mm[k] - printed.p[k]).abs() < 0.02,
                "p[{k}] = {} mm, Table 2 prints {}",
                p_mm[k],
                printed.p[k]
            );
            let a = pose.rotation.matrix()[(k, 2)];
            assert!(
                (a - printed.a[k]).abs() < 1e-4,
                "a[{k}] = {a}, Table 2 prints {}",
                printed.a[k]
            );
        }
    }
}

#[test]
fn entries_not_in_the_errata_match_fk() {
    let robot = rs06l();
    for (end, (q, printed)) in [(TABLE3_START, TABLE2_START), (TABLE3_GOAL, TABLE2_GOAL)]
        .into_iter()
        .enumerate()
    {
        let r = *forward_kinematics(&robot, &q).rotation.matrix();
        for (col, name, values) in [(0, "n", printed.n), (1, "o", printed.o)] {
            for k in 0..3 {
                let fk = r[(k, col)];
                match table2_erratum(end, name, k) {
                    None => assert!(
                        (fk - values[k]).abs() < 1e-4,
                        "{name}[{k}] at end {end}: FK {fk}, printed {}",
                        values[k]
                    ),
                    Some(_) => assert!(
                        (fk - values[k]).abs() > 1e-2,
                        "{name}[{k}] at end {end} is listed as an erratum but matches FK"
                    ),
                }
            }
        }
    }
}

#[test]
fn the_printed_alpha5_plus_90_does_not_reproduce_table2() {
    // docs/paper-errata.md section 1: alpha_5 = +90 deg (as printed) gives another approach
    // vector.
    use geotraj::robot::dh::{robot_from_dh, DhConvention, DhRow};
    use geotraj::robot::{JointKind, JointLimits};
    let deg = std::f64::consts::PI / 180.0;
    let rows: Vec<DhRow> = [
        (0.0, 0.0, 0.0),
        (90.0, 0.0, 0.0),
        (0.0, 0.65, 0.0),
        (-90.0, 0.0, 0.9),
        (90.0, 0.0, 0.0),
        (90.0, 0.0, 0.0),
    ]
    .iter()
    .enumerate()
    .map(|(i, &(alpha, a, d))| DhRow {
        name: format!("j{i}"),
        kind: JointKind::Revolute,
        alpha: alpha * deg,
        a,
        d,
        theta_offset: 0.0,
        limits: JointLimits::position(-4.0, 4.0),
    })
    .collect();
    let printed = robot_from_dh(
        "rs06l-printed",
        "",
        DhConvention::Modified,
        &rows,
        Default::default(),
    )
    .unwrap();
    let r = *forward_kinematics(&printed, &TABLE3_START)
        .rotation
        .matrix();
    let a_err = (0..3)
        .map(|k| (r[(k, 2)] - TABLE2_START.a[k]).abs())
        .fold(0.0, f64::max);
    assert!(a_err > 0.1, "approach error {a_err}");
}
