//! Plans the paper's RS06L move through the library's front door, then the same move to a
//! goal pose, and prints what a user checks first: the endpoint, the tool's distance from the
//! straight line, the peak joint speeds and how the solve went.
//!
//! `cargo run --release --example plan`

use geotraj::kinematics::forward_kinematics;
use geotraj::paper::{DURATION, TABLE3_GOAL, TABLE3_START};
use geotraj::planner::{PlanOptions, Planner};
use geotraj::robot::builtin::rs06l;
use geotraj::time_law::TimeLaw;
use geotraj::trajectory::{cartesian_deviation, peak_joint_values};

fn main() -> Result<(), geotraj::Error> {
    let robot = rs06l();
    let options = PlanOptions {
        duration: DURATION,
        rate: 250.0,
        time_law: TimeLaw::Septic,
        ..Default::default()
    };
    let planner = Planner::new(&robot, options);

    let plan = planner.plan(TABLE3_START, TABLE3_GOAL)?;
    let deviation = cartesian_deviation(&plan.trajectory);
    let peaks = peak_joint_values(&plan.trajectory);
    println!(
        "{} ({} joints), metric {}",
        robot.name(),
        robot.dof(),
        planner.metric()
    );
    println!(
        "{} samples over {} s, septic time law (rest to rest)",
        plan.trajectory.samples.len(),
        plan.trajectory.duration
    );
    println!(
        "tool distance from the straight line: {:.2e} m",
        deviation.line_distance
    );
    println!("orientation error: {:.2e} rad", deviation.orientation);
    println!(
        "peak joint speed: {:.4} rad/s (joint {})",
        peaks.velocity.0,
        peaks.velocity.1 + 1
    );
    println!(
        "solved by {:?}: {} Newton iterations, endpoint residual {:.1e} rad, {:?}",
        plan.report().method,
        plan.report().iterations,
        plan.report().residual,
        plan.solve_time
    );

    // The same move to the goal's tool pose: every IK branch is a candidate, the shortest wins.
    let pose = forward_kinematics(&robot, &TABLE3_GOAL);
    let to_pose = planner.plan(TABLE3_START, pose)?;
    let selection = to_pose.branches.as_ref().expect("a pose goal").selection();
    println!(
        "to the pose: branch {} of {} candidates, goal {:?}",
        selection.chosen().candidate.label,
        selection.branches.len(),
        to_pose.goal()
    );
    Ok(())
}
