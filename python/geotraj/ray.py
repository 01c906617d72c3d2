"""Planning data sets on a Ray cluster: `plan_dataset` splits the moves into chunks, plans each
chunk with `geotraj.plan_many` in a Ray task, and gathers the results in order (or writes one
`.npz` file per chunk, for data sets larger than memory).

`ray` is imported only when `plan_dataset` is called; install it with `pip install ray`.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from . import Plan, Robot, plan_many

__all__ = ["plan_dataset", "load_robot"]


def load_robot(robot_spec: str | dict[str, Any]) -> Robot:
    """The robot of `robot_spec`: a built-in name ("rs06l"), a path to a `.urdf` or `.toml`
    file, or a dict {"urdf": path, "base": link, "tip": link} / {"file": path}. A spec (not a
    Robot) is what travels to the Ray workers; each loads the robot once per task."""
    if isinstance(robot_spec, dict):
        if "urdf" in robot_spec:
            return Robot.from_urdf(robot_spec["urdf"], robot_spec.get("base"), robot_spec.get("tip"))
        if "file" in robot_spec:
            return Robot.from_file(robot_spec["file"])
        raise ValueError(f"robot_spec: expected a dict with 'urdf' or 'file', got {sorted(robot_spec)}")
    if not isinstance(robot_spec, str):
        raise TypeError(f"robot_spec: expected a str or dict, got {type(robot_spec).__name__}")
    if robot_spec.endswith(".urdf"):
        return Robot.from_urdf(robot_spec)
    if robot_spec.endswith(".toml"):
        return Robot.from_file(robot_spec)
    return Robot.builtin(robot_spec)


def _chunk_arrays(plans: list[Plan | Exception]) -> dict[str, np.ndarray]:
    """The plans of one chunk as stacked arrays (moves of equal sample counts), for `np.savez`;
    a failed move has NaN rows and its message in `errors`."""
    ok = [p for p in plans if isinstance(p, Plan)]
    if not ok:
        return {"errors": np.array([str(p) for p in plans])}
    n_samples, dof = ok[0].q.shape
    out: dict[str, np.ndarray] = {}
    for name, shape in (
        ("t", (n_samples,)),
        ("q", (n_samples, dof)),
        ("dq", (n_samples, dof)),
        ("ddq", (n_samples, dof)),
        ("dddq", (n_samples, dof)),
        ("tool_position", (n_samples, 3)),
        ("tool_rotation", (n_samples, 3, 3)),
    ):
        stack = np.full((len(plans),) + shape, np.nan)
        for k, p in enumerate(plans):
            if isinstance(p, Plan):
                stack[k] = getattr(p, name)
        out[name] = stack
    out["errors"] = np.array(["" if isinstance(p, Plan) else str(p) for p in plans])
    return out


def _plan_chunk(robot_spec, starts, goals, options, out_path):
    robot = load_robot(robot_spec)
    plans = plan_many(robot, starts, goals, errors="return", **options)
    if out_path is None:
        return plans
    np.savez(out_path, **_chunk_arrays(plans))
    return out_path


def plan_dataset(
    robot_spec: str | dict[str, Any],
    starts,
    goals,
    chunk_size: int = 1024,
    out_dir: str | os.PathLike | None = None,
    **options,
) -> list[Plan | Exception] | list[str]:
    """Plans `starts[k] -> goals[k]` for every k on the Ray cluster (`ray.init()` is called
    with no arguments if Ray is not initialized yet): one Ray task per `chunk_size` moves, each
    running `geotraj.plan_many(robot, ..., errors="return", **options)` on all the cores Ray
    gives it.

    Without `out_dir`: the list of M results in input order, each a `Plan` or the move's
    `geotraj.Error`. With `out_dir`: one `chunk-00000.npz` file per chunk (arrays t, q, dq,
    ddq, dddq, tool_position, tool_rotation stacked over the chunk's moves, NaN rows and the
    message in `errors` for a failed move), and the list of their paths in order.
    """
    import ray  # imported here: ray is optional

    if chunk_size < 1:
        raise ValueError(f"chunk_size: expected a positive integer, got {chunk_size}")
    starts = np.asarray(starts, dtype=np.float64)
    goals = np.asarray(goals, dtype=np.float64)
    if starts.ndim != 2 or goals.shape != starts.shape:
        raise ValueError(
            f"starts and goals: expected two arrays of shape (M, n), got {starts.shape} and {goals.shape}"
        )
    if not ray.is_initialized():
        ray.init()
    task = ray.remote(_plan_chunk)
    if out_dir is not None:
        os.makedirs(out_dir, exist_ok=True)
    refs = []
    for c, first in enumerate(range(0, len(starts), chunk_size)):
        last = first + chunk_size
        path = None if out_dir is None else os.path.join(os.fspath(out_dir), f"chunk-{c:05d}.npz")
        refs.append(task.remote(robot_spec, starts[first:last], goals[first:last], options, path))
    chunks = ray.get(refs)
    if out_dir is not None:
        return list(chunks)
    return [plan for chunk in chunks for plan in chunk]
