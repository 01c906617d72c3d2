"""Single plans: the paper's move against the straight-line oracle, the arrays' shapes and
dtypes, pose goals, kinematics and dynamics."""

import numpy as np
import pytest

import geotraj
from conftest import PAPER_GOAL, PAPER_START


def test_paper_move_runs_on_the_straight_line(rs06l):
    plan = rs06l.plan(PAPER_START, PAPER_GOAL, duration=5.0, rate=1000.0, metric="pose")
    p = plan.tool_position
    p0, p1 = p[0], p[-1]
    d = (p1 - p0) / np.linalg.norm(p1 - p0)
    along = (p - p0) @ d
    off = p - p0 - np.outer(along, d)
    # The tool stays on the segment between its end positions: off the line by at most 1e-9 m
    # and between the ends.
    assert np.max(np.linalg.norm(off, axis=1)) < 1e-9
    assert along.min() > -1e-9 and along.max() < np.linalg.norm(p1 - p0) + 1e-9
    # The uniform time law runs along the line at constant speed.
    s = plan.t / plan.duration
    assert np.max(np.abs(along - s * np.linalg.norm(p1 - p0))) < 1e-9
    # The ends are the requested configurations, and the report agrees with the arrays.
    assert np.max(np.abs(plan.q[0] - PAPER_START)) == 0.0
    assert np.max(np.abs(plan.q[-1] - PAPER_GOAL)) < 1e-9
    assert plan.report["line_deviation"] < 1e-9
    assert plan.report["solved_by"] == "closed form"
    assert plan.report["length"] <= plan.report["joint_line_length"]


def test_arrays_have_the_documented_shapes_and_are_built_once(rs06l):
    plan = rs06l.plan(PAPER_START, PAPER_GOAL, duration=2.0, rate=100.0)
    n = 201
    assert len(plan) == n
    assert plan.t.shape == (n,)
    for name in ("q", "dq", "ddq", "dddq"):
        a = getattr(plan, name)
        assert a.shape == (n, 6) and a.dtype == np.float64
    assert plan.tool_position.shape == (n, 3)
    assert plan.tool_rotation.shape == (n, 3, 3)
    assert plan.q is plan.q, "an attribute is built once, not per access"
    assert plan.t[-1] == 2.0
    # Rotations are orthonormal; their third column is the approach axis of fk.
    r = plan.tool_rotation
    assert np.max(np.abs(r @ np.swapaxes(r, 1, 2) - np.eye(3))) < 1e-12
    pos, rot = rs06l.fk(plan.q[57])
    assert np.max(np.abs(pos - plan.tool_position[57])) < 1e-12
    assert np.max(np.abs(rot - r[57])) < 1e-12
    # Velocities are the derivative of the positions (central differences at 100 Hz).
    fd = (plan.q[2:] - plan.q[:-2]) / (2 * 0.01)
    assert np.max(np.abs(fd - plan.dq[1:-1])) < 1e-4


def test_time_laws_and_options_by_the_command_line_names(rs06l):
    plan = rs06l.plan(PAPER_START, PAPER_GOAL, duration=1.0, rate=50.0, time_law="quintic")
    assert np.max(np.abs(plan.dq[0])) == 0.0 and np.max(np.abs(plan.dq[-1])) < 1e-12
    plan = rs06l.plan(PAPER_START, PAPER_GOAL, rate=10.0, metric="pose+0.01*joint", lambda_=1e-2)
    assert plan.report["metric"].startswith("pose")
    plan = rs06l.plan(PAPER_START, PAPER_GOAL, rate=10.0, integrator="rk4", rk4_steps=500)
    assert plan.report["endpoint_error"] < 1e-6


def test_plan_to_pose_reaches_the_pose(rs06l):
    pos, rot = rs06l.fk(PAPER_GOAL)
    # Rotation matrix to quaternion (x, y, z, w) for a rotation far from 180 degrees.
    w = np.sqrt(1.0 + np.trace(rot)) / 2.0
    quat = [(rot[2, 1] - rot[1, 2]) / (4 * w), (rot[0, 2] - rot[2, 0]) / (4 * w),
            (rot[1, 0] - rot[0, 1]) / (4 * w), w]
    plan = rs06l.plan_to_pose(PAPER_START, list(pos) + quat, rate=100.0)
    assert np.max(np.abs(plan.tool_position[-1] - pos)) < 1e-9
    assert np.max(np.abs(plan.goal - PAPER_GOAL)) < 1e-6
    solutions = rs06l.ik(list(pos) + quat)
    assert any(np.max(np.abs(q - PAPER_GOAL)) < 1e-9 for q in solutions)
    for q in solutions:
        p, _ = rs06l.fk(q)
        assert np.max(np.abs(p - pos)) < 1e-9


def test_robot_properties_and_dynamics():
    from conftest import ROBOTS

    with pytest.raises(geotraj.Error, match="mass properties"):
        geotraj.Robot.builtin("panda").mass_matrix(np.zeros(7))
    panda = geotraj.Robot.from_urdf(str(ROBOTS / "panda.urdf"), tip="panda_link8")
    assert panda.dof == 7 and len(panda.joint_names) == 7
    assert np.all(panda.lower_limits < panda.upper_limits)
    q = np.zeros(7)
    q[3] = -1.5
    m = panda.mass_matrix(q)
    assert m.shape == (7, 7)
    assert np.max(np.abs(m - m.T)) < 1e-12
    assert np.all(np.linalg.eigvalsh(m) > 0)
    qdd = np.linspace(-1, 1, 7)
    tau = panda.inverse_dynamics(q, np.zeros(7), qdd)
    g = panda.inverse_dynamics(q, np.zeros(7), np.zeros(7))
    # tau = M qdd + g at rest.
    assert np.max(np.abs(tau - (m @ qdd + g))) < 1e-9
    no_gravity = panda.inverse_dynamics(q, np.zeros(7), np.zeros(7), gravity=[0, 0, 0])
    assert np.max(np.abs(no_gravity)) == 0.0
    assert "panda" in geotraj.builtin_robots()
    # The kinetic metric's geodesic on the URDF arm (collocation by default).
    plan = panda.plan(q, q + 0.2, metric="kinetic", duration=1.0, rate=20.0)
    assert plan.report["solved_by"] == "collocation"
    assert np.max(np.abs(plan.q[-1] - (q + 0.2))) < 1e-9


def test_urdf_arm_plans_on_the_line():
    from conftest import ROBOTS

    ur5 = geotraj.Robot.from_urdf(str(ROBOTS / "ur5.urdf"), tip="tool0")
    assert ur5.dof == 6
    q0 = np.array([0.3, -1.2, 1.4, -1.5, -1.4, 0.2])
    q1 = q0 + np.array([0.3, -0.1, 0.2, 0.1, 0.1, 0.1])
    plan = ur5.plan(q0, q1, duration=2.0, rate=200.0)
    p = plan.tool_position
    d = (p[-1] - p[0]) / np.linalg.norm(p[-1] - p[0])
    off = (p - p[0]) - np.outer((p - p[0]) @ d, d)
    assert np.max(np.linalg.norm(off, axis=1)) < 1e-9
    with pytest.raises(geotraj.Error, match="tool0|link"):
        geotraj.Robot.from_urdf(str(ROBOTS / "ur5.urdf"), tip="no_such_link")


def test_pickled_plan_is_equal(rs06l):
    import pickle

    plan = rs06l.plan(PAPER_START, PAPER_GOAL, rate=20.0)
    again = pickle.loads(pickle.dumps(plan))
    for name in ("t", "q", "dq", "ddq", "dddq", "tool_position", "tool_rotation", "goal"):
        assert np.array_equal(getattr(plan, name), getattr(again, name))
    assert again.report == plan.report


def test_optimal_time_law_under_joint_limits(rs06l):
    plan = rs06l.plan(
        PAPER_START,
        PAPER_GOAL,
        time_law="optimal",
        rate=500.0,
        max_velocity=0.5,
        max_acceleration=[2.0, 2.0, 2.0, 4.0, 4.0, 4.0],
    )
    # The duration is the law's result, and the last sample is at it.
    assert plan.t[-1] == plan.duration
    assert plan.duration > 0.0
    assert np.all(np.abs(plan.dq) <= 0.5 * (1 + 1e-9))
    limit = np.array([2.0, 2.0, 2.0, 4.0, 4.0, 4.0])
    assert np.all(np.abs(plan.ddq) <= limit * (1 + 1e-9))
    # Some joint reaches the velocity limit on the way: the law is as fast as the limits allow.
    assert np.max(np.abs(plan.dq)) > 0.5 * (1 - 1e-3)
    assert np.all(plan.dq[0] == 0.0) and np.all(np.abs(plan.dq[-1]) < 1e-9)


def test_a_limit_list_of_the_wrong_length_is_an_error(rs06l):
    with pytest.raises(geotraj.Error, match="velocity"):
        rs06l.plan(PAPER_START, PAPER_GOAL, time_law="optimal", max_velocity=[1.0, 2.0])


def test_metric_auto_plans_a_move_the_pose_metric_cannot_and_says_which_it_took(rs06l):
    # Joint 5 from -0.4 to +0.4 rad: the wrist branch flips, so the straight tool line meets
    # the wrist singularity and the pose metric fails.
    q0 = [0.2, -0.4, -2.2, 0.3, -0.4, 0.2]
    q1 = [0.3, -0.3, -2.1, 0.2, 0.4, 0.1]
    with pytest.raises(geotraj.Error, match="wrist singularity"):
        rs06l.plan(q0, q1, duration=5.0, rate=50.0, metric="pose")
    plan = rs06l.plan(q0, q1, duration=5.0, rate=50.0, metric="auto")
    assert np.max(np.abs(plan.q[-1] - np.array(q1))) < 1e-8
    assert plan.report["metric_choice"].startswith("pose + ")
    assert plan.report["line_deviation"] > 0.0
    # Where the pose geodesic exists, auto takes it: the paper's move, on the line.
    paper = rs06l.plan(PAPER_START, PAPER_GOAL, duration=5.0, rate=100.0, metric="auto")
    assert paper.report["metric_choice"].startswith("pose (")
    assert paper.report["line_deviation"] < 1e-9
