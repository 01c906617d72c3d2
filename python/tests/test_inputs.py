"""Inputs of any real dtype and shape errors; every library error is a geotraj.Error with the
library's message; bad input raises, never crashes."""

import math

import numpy as np
import pytest

import geotraj
from conftest import PAPER_GOAL, PAPER_START, ROBOTS


@pytest.mark.parametrize(
    "convert",
    [
        lambda q: list(q),
        lambda q: tuple(q),
        lambda q: np.asarray(q, dtype=np.float64),
        lambda q: np.asarray(q, dtype=np.longdouble),
        lambda q: np.asarray([q], dtype=np.float64)[0],
    ],
)
def test_float64_inputs_of_any_container_give_the_same_plan(rs06l, convert):
    reference = rs06l.plan(PAPER_START, PAPER_GOAL, rate=20.0)
    plan = rs06l.plan(convert(PAPER_START), convert(PAPER_GOAL), rate=20.0)
    assert np.array_equal(plan.q, reference.q)


def test_float32_and_int_inputs_are_converted(rs06l):
    q0 = np.asarray(PAPER_START, dtype=np.float32)
    q1 = np.asarray(PAPER_GOAL, dtype=np.float32)
    plan = rs06l.plan(q0, q1, rate=20.0)
    # The float32 values, widened exactly to float64, are the ends.
    assert np.array_equal(plan.q[0], q0.astype(np.float64))
    assert plan.q.dtype == np.float64
    panda = geotraj.Robot.builtin("panda")
    pos, rot = panda.fk([0, 0, 0, -2, 0, 2, 0])
    assert pos.dtype == np.float64 and rot.shape == (3, 3)
    assert np.array_equal(pos, panda.fk(np.array([0, 0, 0, -2, 0, 2, 0], dtype=np.int32))[0])


def test_wrong_lengths_and_shapes_raise_value_error_naming_the_argument(rs06l):
    with pytest.raises(ValueError, match=r"q1: expected 6 values"):
        rs06l.plan(PAPER_START, PAPER_GOAL[:5])
    with pytest.raises(ValueError, match=r"q0: expected a 1-D sequence of numbers, got shape \(2, 6\)"):
        rs06l.plan([PAPER_START, PAPER_START], PAPER_GOAL)
    with pytest.raises(ValueError, match=r"pose: expected 7 values"):
        rs06l.plan_to_pose(PAPER_START, [0.5, 0.0, 0.5])
    with pytest.raises(ValueError, match=r"starts: expected shape \(M, 6\)"):
        geotraj.plan_many(rs06l, np.zeros((3, 5)), np.zeros((3, 6)))
    with pytest.raises(ValueError, match="starts and goals"):
        geotraj.plan_many(rs06l, [PAPER_START], [PAPER_GOAL, PAPER_GOAL])


def test_wrong_types_raise_type_error_naming_the_argument(rs06l):
    with pytest.raises(TypeError, match="q0: expected a sequence of numbers"):
        rs06l.plan("abc", PAPER_GOAL)
    with pytest.raises(TypeError, match="q1: expected a sequence of numbers"):
        rs06l.plan(PAPER_START, [1, 2, "x", 4, 5, 6])
    with pytest.raises(TypeError, match="duration: expected a number, got str"):
        rs06l.plan(PAPER_START, PAPER_GOAL, duration="5")
    with pytest.raises(TypeError, match="unexpected keyword argument 'speed'"):
        rs06l.plan(PAPER_START, PAPER_GOAL, speed=1.0)
    with pytest.raises(TypeError):
        geotraj.Robot.builtin(6)


def test_library_errors_are_geotraj_errors_with_the_library_message(rs06l):
    assert issubclass(geotraj.Error, ValueError)
    with pytest.raises(geotraj.Error, match=r"^unknown robot \"nope\": not one of the built-in robots \(rs06l"):
        geotraj.Robot.builtin("nope")
    with pytest.raises(geotraj.Error, match=r"^unknown time law \"cubic\"; use uniform, quintic, septic or optimal$"):
        rs06l.plan(PAPER_START, PAPER_GOAL, time_law="cubic")
    with pytest.raises(geotraj.Error, match=r"^duration must be positive and finite \(s\), got -1$"):
        rs06l.plan(PAPER_START, PAPER_GOAL, duration=-1.0)
    with pytest.raises(geotraj.Error, match=r"^metric: "):
        rs06l.plan(PAPER_START, PAPER_GOAL, metric="pose+pose")
    with pytest.raises(geotraj.Error, match=r"^unknown method \"newton\""):
        rs06l.plan(PAPER_START, PAPER_GOAL, method="newton")
    outside = list(PAPER_GOAL)
    outside[0] = 100.0
    with pytest.raises(geotraj.Error, match=r"^goal: joint 1 \(.*\) = 100 is outside its limits"):
        rs06l.plan(PAPER_START, outside)
    with pytest.raises(geotraj.Error, match="cannot read"):
        geotraj.Robot.from_file("/no/such/robot.toml")


def test_nan_and_infinity_raise(rs06l):
    bad = list(PAPER_GOAL)
    bad[2] = math.nan
    with pytest.raises(geotraj.Error, match=r"joint 3 .* is not finite"):
        rs06l.plan(PAPER_START, bad)
    with pytest.raises(geotraj.Error, match="not finite"):
        rs06l.fk([math.inf] + PAPER_GOAL[1:])
    with pytest.raises(geotraj.Error):
        rs06l.plan_to_pose(PAPER_START, [0.5, 0.0, math.nan, 0, 0, 0, 1])
    with pytest.raises(geotraj.Error):
        rs06l.plan(PAPER_START, PAPER_GOAL, rate=math.nan)
    with pytest.raises(geotraj.Error, match="not finite"):
        geotraj.Robot.from_urdf(str(ROBOTS / "panda.urdf"), tip="panda_link8").mass_matrix([math.nan] * 7)


def test_unreachable_poses_raise(rs06l):
    far = [10.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0]
    with pytest.raises(geotraj.Error, match="reach"):
        rs06l.plan_to_pose(PAPER_START, far)
    with pytest.raises(geotraj.Error, match="reach"):
        rs06l.ik(far)
    with pytest.raises(geotraj.Error, match="quaternion"):
        rs06l.ik([0.5, 0.0, 0.5, 0.0, 0.0, 0.0, 2.0])
    ur5 = geotraj.Robot.builtin("ur5")
    with pytest.raises(geotraj.Error):
        ur5.ik(far)
