"""geotraj: geodesic trajectory planning for robot arms.

The shortest motion between two configurations in a Riemannian metric on joint space; in the
paper's pose metric the tool runs on the straight line between its end positions.

    import geotraj
    robot = geotraj.Robot.builtin("rs06l")
    plan = robot.plan(q0, q1, duration=5.0, rate=1000.0, metric="pose")
    plan.q, plan.tool_position, plan.report

`geotraj.plan_many` plans many moves on every core; `geotraj.ray.plan_dataset` spreads them
over a Ray cluster. Every library error is a `geotraj.Error` (a `ValueError`).
"""

from ._geotraj import Error, Plan, Robot, builtin_robots, plan_many

__all__ = ["Error", "Plan", "Robot", "builtin_robots", "plan_many"]
