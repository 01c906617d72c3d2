//! `batch::plan_many`: results in input order, each equal to the plan of its job alone, a
//! failed job that leaves the others planned; `NamedOptions` by the command line's names.

use geotraj::batch::{plan_many, thread_pool, Job};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::planner::{LimitPolicy, NamedOptions, PlanOptions, Planner, DEFAULT_MAX_SOLVE_TIME};
use geotraj::robot::builtin::rs06l;
use geotraj::time_law::TimeLaw;
use geotraj::Error;
use std::time::Duration;

#[test]
fn plans_are_in_input_order_and_equal_to_single_plans() {
    let robot = rs06l();
    let planner = Planner::new(
        &robot,
        PlanOptions {
            rate: 50.0,
            duration: 2.0,
            ..Default::default()
        },
    );
    let goals: Vec<[f64; 6]> = (0..24)
        .map(|k| {
            let mut g = TABLE3_GOAL;
            g[0] += 0.01 * k as f64;
            if k == 5 {
                g[1] = 100.0; // outside the limits
            }
            g
        })
        .collect();
    let jobs: Vec<Job> = goals
        .iter()
        .map(|g| Job {
            planner: &planner,
            from: TABLE3_START.into(),
            to: g.into(),
        })
        .collect();
    let pool = thread_pool(Some(2)).unwrap();
    let results = pool.install(|| plan_many(&jobs, |k, r| (k, r)));
    assert_eq!(results.len(), 24);
    for (k, (index, result)) in results.iter().enumerate() {
        assert_eq!(*index, k);
        if k == 5 {
            assert!(
                matches!(result, Err(Error::OutsideLimits { joint: 2, .. })),
                "{result:?}"
            );
            continue;
        }
        let plan = result.as_ref().unwrap();
        let single = planner.plan(TABLE3_START, goals[k]).unwrap();
        assert_eq!(plan.goal(), &goals[k][..]);
        for (a, b) in plan
            .trajectory
            .samples
            .iter()
            .zip(&single.trajectory.samples)
        {
            assert_eq!(
                (a.t, &a.q, &a.qd, &a.qdd, &a.qddd),
                (b.t, &b.q, &b.qd, &b.qdd, &b.qddd)
            );
            assert_eq!(a.tool.position, b.tool.position);
        }
    }
}

#[test]
fn named_options_read_the_command_line_names() {
    let robot = rs06l();
    let named: NamedOptions = serde_json::from_str(
        r#"{"duration": 2, "rate": 50, "time_law": "septic", "metric": "pose+joint",
            "allow_limit_violations": true, "max_solve_time": 0.5,
            "max_velocity": [1, 2, 3, 4, 5, 6], "max_acceleration": 2.5,
            "max_tool_speed": 0.25, "velocity_scaling": 0.5}"#,
    )
    .unwrap();
    let options = named.plan_options(&robot).unwrap();
    assert_eq!(options.duration, 2.0);
    assert_eq!(options.time_law, TimeLaw::Septic);
    assert_eq!(options.limit_policy, LimitPolicy::Report);
    assert_eq!(options.max_solve_time, Some(Duration::from_millis(500)));
    let v: Vec<Option<f64>> = (1..=6).map(|i| Some(i as f64)).collect();
    assert_eq!(options.limits.max_velocity, v);
    assert_eq!(options.limits.max_acceleration, vec![Some(2.5); 6]);
    assert!(options.limits.max_jerk.is_empty() && options.limits.max_torque.is_empty());
    assert_eq!(options.limits.max_tool_speed, Some(0.25));
    assert_eq!(options.limits.velocity_scaling, 0.5);
    assert_eq!(options.metric.unwrap().terms().len(), 2);
    let defaults = NamedOptions::default().plan_options(&robot).unwrap();
    assert_eq!(
        defaults,
        PlanOptions {
            metric: Some(geotraj::planner::default_metric(&robot)),
            max_solve_time: Some(Duration::from_secs_f64(DEFAULT_MAX_SOLVE_TIME)),
            ..Default::default()
        }
    );

    let bad = |o: NamedOptions| o.plan_options(&robot).unwrap_err().to_string();
    let e = bad(NamedOptions {
        time_law: "cubic".into(),
        ..Default::default()
    });
    assert_eq!(
        e,
        "unknown time law \"cubic\"; use uniform, quintic, septic or optimal"
    );
    let e = bad(NamedOptions {
        method: "newton".into(),
        ..Default::default()
    });
    assert_eq!(
        e,
        "unknown method \"newton\"; use auto, shooting or collocation"
    );
    let e = bad(NamedOptions {
        integrator: "euler".into(),
        ..Default::default()
    });
    assert_eq!(e, "unknown integrator \"euler\"; use rk4 or dopri5");
    let e = bad(NamedOptions {
        duration: f64::NAN,
        ..Default::default()
    });
    assert_eq!(e, "duration must be positive and finite (s), got NaN");
    let e = bad(NamedOptions {
        metric: Some("pose+pose".into()),
        ..Default::default()
    });
    assert!(e.starts_with("metric: "), "{e}");
    let e = bad(NamedOptions {
        max_velocity: Some(vec![1.0, 2.0]),
        ..Default::default()
    });
    assert!(e.contains("velocity") && e.contains('2'), "{e}");
    let e = bad(NamedOptions {
        velocity_scaling: 1.5,
        ..Default::default()
    });
    assert!(e.contains("scaling") && e.contains("1.5"), "{e}");
    let e = bad(NamedOptions {
        max_solve_time: 0.0,
        ..Default::default()
    });
    assert!(e.contains("max_solve_time"), "{e}");
    assert!(thread_pool(Some(1)).is_ok());
}
