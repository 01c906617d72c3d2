"""geotraj.plan_many: the same plans as one at a time, bit for bit, in order; failed moves as
exceptions or entries."""

import numpy as np
import pytest

import geotraj
from conftest import PAPER_GOAL, PAPER_START

FIELDS = ("t", "q", "dq", "ddq", "dddq", "tool_position", "tool_rotation", "start", "goal")


def moves(count, seed=7):
    rng = np.random.default_rng(seed)
    starts = np.tile(PAPER_START, (count, 1)) + rng.uniform(-0.05, 0.05, (count, 6))
    goals = np.tile(PAPER_GOAL, (count, 1)) + rng.uniform(-0.05, 0.05, (count, 6))
    return starts, goals


def test_plan_many_equals_single_plans_bit_for_bit(rs06l):
    starts, goals = moves(150)
    plans = geotraj.plan_many(rs06l, starts, goals, threads=2, rate=50.0, duration=2.0)
    assert len(plans) == 150
    for k in (0, 1, 63, 64, 65, 149):
        single = rs06l.plan(starts[k], goals[k], rate=50.0, duration=2.0)
        for name in FIELDS:
            assert np.array_equal(getattr(plans[k], name), getattr(single, name)), (k, name)
    # In order: plan k starts at starts[k].
    assert all(np.array_equal(p.q[0], s) for p, s in zip(plans, starts))


def test_thread_counts_give_the_same_plans(rs06l):
    starts, goals = moves(20, seed=3)
    one = geotraj.plan_many(rs06l, starts, goals, threads=1, rate=20.0)
    many = geotraj.plan_many(rs06l, starts, goals, rate=20.0)
    for a, b in zip(one, many):
        assert np.array_equal(a.q, b.q) and np.array_equal(a.ddq, b.ddq)


def test_failed_moves_raise_or_are_returned(rs06l):
    starts, goals = moves(5, seed=1)
    goals[2, 0] = 100.0  # outside the limits
    goals[4, 1] = np.nan
    with pytest.raises(geotraj.Error, match=r"^move 2: goal: joint 1 .* outside its limits"):
        geotraj.plan_many(rs06l, starts, goals, rate=10.0)
    out = geotraj.plan_many(rs06l, starts, goals, rate=10.0, errors="return")
    assert [type(p).__name__ for p in out] == ["Plan", "Plan", "Error", "Plan", "Error"]
    assert isinstance(out[2], geotraj.Error) and "outside its limits" in str(out[2])
    assert "not finite" in str(out[4])
    single = rs06l.plan(starts[3], goals[3], rate=10.0)
    assert np.array_equal(out[3].q, single.q)


def test_plan_many_argument_errors(rs06l):
    starts, goals = moves(2)
    with pytest.raises(ValueError, match="errors: expected"):
        geotraj.plan_many(rs06l, starts, goals, errors="ignore")
    with pytest.raises(ValueError, match="threads"):
        geotraj.plan_many(rs06l, starts, goals, threads=0)
    with pytest.raises(geotraj.Error, match="unknown time law"):
        geotraj.plan_many(rs06l, starts, goals, time_law="linear")
    assert geotraj.plan_many(rs06l, np.zeros((0, 6)), np.zeros((0, 6))) == []
