"""Type stubs of the geotraj extension module (re-exported by `geotraj`)."""

from collections.abc import Sequence
from typing import Literal, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
F64Array = npt.NDArray[np.float64]

class Error(ValueError):
    """A planning, kinematics, dynamics or robot-model error; its message is the library's."""

def builtin_robots() -> list[str]:
    """The names of the built-in robots."""

class Plan:
    """A planned move: float64 arrays built once (every access returns the same array)."""

    @property
    def t(self) -> F64Array:
        """Sample times, shape (N,), s."""
    @property
    def q(self) -> F64Array:
        """Joint positions, shape (N, n), rad."""
    @property
    def dq(self) -> F64Array:
        """Joint velocities, shape (N, n), rad/s."""
    @property
    def ddq(self) -> F64Array:
        """Joint accelerations, shape (N, n), rad/s^2."""
    @property
    def dddq(self) -> F64Array:
        """Joint jerks, shape (N, n), rad/s^3."""
    @property
    def tool_position(self) -> F64Array:
        """Tool positions, shape (N, 3), m."""
    @property
    def tool_rotation(self) -> F64Array:
        """Tool rotations, shape (N, 3, 3), columns n, o, a."""
    @property
    def start(self) -> F64Array:
        """The start configuration, shape (n,)."""
    @property
    def goal(self) -> F64Array:
        """The goal configuration, shape (n,) (for a pose goal, the branch chosen)."""
    @property
    def joint_names(self) -> list[str]:
        """The joint names, base to tip."""
    @property
    def duration(self) -> float:
        """The duration of the move, s."""
    @property
    def report(self) -> dict[str, float | int | str | None]:
        """length, speed_spread, joint_line_length, endpoint_error, line_deviation,
        line_tracking, orientation_error, peak_speed, peak_acceleration, peak_jerk, solved_by,
        iterations, steps, evaluations, residual, solve_time_s, sample_time_s, samples, metric, limit_violation,
        metric_choice (with metric="auto": the metric taken for the move, else None)."""
    def __len__(self) -> int:
        """The number of samples."""

class Robot:
    """A serial robot arm: an immutable kinematic and dynamic model."""

    @staticmethod
    def builtin(name: str) -> Robot:
        """A built-in robot: rs06l, puma560, ur5, ur5e, kr6r900, irb120, panda."""
    @staticmethod
    def from_urdf(path: str, base: str | None = None, tip: str | None = None) -> Robot:
        """The chain of a URDF file from `base` (default: the root) to `tip` (default: the leaf)."""
    @staticmethod
    def from_file(path: str) -> Robot:
        """A TOML robot file (DH table, limits, optional inertials)."""
    @property
    def name(self) -> str:
        """The robot's name."""
    @property
    def dof(self) -> int:
        """The number of joints."""
    @property
    def joint_names(self) -> list[str]:
        """The joint names, base to tip."""
    @property
    def lower_limits(self) -> F64Array:
        """Lower position limits, shape (n,)."""
    @property
    def upper_limits(self) -> F64Array:
        """Upper position limits, shape (n,)."""
    def plan(
        self,
        q0: ArrayLike,
        q1: ArrayLike,
        *,
        duration: float = 5.0,
        rate: float = 1000.0,
        metric: str | None = None,
        time_law: Literal["uniform", "quintic", "septic", "optimal"] = "uniform",
        integrator: Literal["dopri5", "rk4"] = "dopri5",
        rk4_steps: int = 2000,
        integration_tolerance: float = 1e-12,
        tolerance: float = 1e-10,
        method: Literal["auto", "shooting", "collocation"] = "auto",
        lambda_: float = 1e-3,
        length_scale: float = 1e-3,
        all_branches: bool = False,
        allow_singular_goal: bool = False,
        allow_limit_violations: bool = False,
        max_solve_time: float = 5.0,
        max_velocity: float | Sequence[float] | None = None,
        max_acceleration: float | Sequence[float] | None = None,
        max_jerk: float | Sequence[float] | None = None,
        max_torque: float | Sequence[float] | None = None,
        max_tool_speed: float | None = None,
        max_tool_angular_speed: float | None = None,
        max_tool_acceleration: float | None = None,
        velocity_scaling: float = 1.0,
        acceleration_scaling: float = 1.0,
    ) -> Plan:
        """The geodesic trajectory from configuration q0 to configuration q1."""
    def plan_to_pose(
        self,
        q0: ArrayLike,
        pose: ArrayLike,
        *,
        duration: float = 5.0,
        rate: float = 1000.0,
        metric: str | None = None,
        time_law: Literal["uniform", "quintic", "septic", "optimal"] = "uniform",
        integrator: Literal["dopri5", "rk4"] = "dopri5",
        rk4_steps: int = 2000,
        integration_tolerance: float = 1e-12,
        tolerance: float = 1e-10,
        method: Literal["auto", "shooting", "collocation"] = "auto",
        lambda_: float = 1e-3,
        length_scale: float = 1e-3,
        all_branches: bool = False,
        allow_singular_goal: bool = False,
        allow_limit_violations: bool = False,
        max_solve_time: float = 5.0,
        max_velocity: float | Sequence[float] | None = None,
        max_acceleration: float | Sequence[float] | None = None,
        max_jerk: float | Sequence[float] | None = None,
        max_torque: float | Sequence[float] | None = None,
        max_tool_speed: float | None = None,
        max_tool_angular_speed: float | None = None,
        max_tool_acceleration: float | None = None,
        velocity_scaling: float = 1.0,
        acceleration_scaling: float = 1.0,
    ) -> Plan:
        """The geodesic trajectory from q0 to the tool pose [x, y, z, qx, qy, qz, qw]."""
    def fk(self, q: ArrayLike) -> tuple[F64Array, F64Array]:
        """The tool's position (3,) and rotation (3, 3) at q."""
    def ik(self, pose: ArrayLike, seed: ArrayLike | None = None) -> list[F64Array]:
        """Every inverse-kinematics solution inside the limits (numerical from seed for arms
        without a spherical wrist)."""
    def mass_matrix(self, q: ArrayLike) -> F64Array:
        """M(q), shape (n, n)."""
    def inverse_dynamics(
        self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike, gravity: ArrayLike | None = None
    ) -> F64Array:
        """tau = M(q) qdd + C(q, qd) qd + g(q), shape (n,)."""

@overload
def plan_many(
    robot: Robot,
    starts: ArrayLike,
    goals: ArrayLike,
    *,
    threads: int | None = None,
    errors: Literal["raise"] = "raise",
    **options: float | str | bool | None,
) -> list[Plan]: ...
@overload
def plan_many(
    robot: Robot,
    starts: ArrayLike,
    goals: ArrayLike,
    *,
    threads: int | None = None,
    errors: Literal["return"],
    **options: float | str | bool | None,
) -> list[Plan | Error]: ...
