//! The geodesic equation (5) as a first-order system in the path parameter `s in [0, 1]`:
//! `dq/ds = v`, `dv/ds = -G(q)^{-1} b(q, v)`, with guards that stop runaway integrations.

use super::state::PathState;
use crate::error::Error;
use crate::metric::{geodesic_acceleration, Metric, DEFAULT_SINGULAR_THRESHOLD};
use crate::robot::Robot;

/// When an integration counts as failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Guards {
    /// `G` with a (Jacobi-scaled) reciprocal condition estimate below this is singular.
    pub singular_threshold: f64,
    /// A joint speed `|dq_i/ds|` above `runaway_factor * max(|v0|_inf, 1e-3)` is a runaway.
    /// A geodesic keeps its metric speed; joint speeds grow that much only near a singularity.
    pub runaway_factor: f64,
    /// When the integration must stop ([`Error::SolveTimeExceeded`]), checked once per step;
    /// `None`: no time budget.
    pub deadline: Option<super::Deadline>,
}

impl Default for Guards {
    fn default() -> Self {
        Guards {
            singular_threshold: DEFAULT_SINGULAR_THRESHOLD,
            runaway_factor: 100.0,
            deadline: None,
        }
    }
}

/// The right-hand side with its guards, for one initial speed.
pub struct GeodesicSystem<'a> {
    /// The robot.
    pub robot: &'a Robot,
    /// The metric.
    pub metric: &'a Metric,
    /// The guards.
    pub guards: Guards,
    /// `|dq_i/ds|` above this is a runaway.
    pub speed_limit: f64,
}

impl<'a> GeodesicSystem<'a> {
    /// The system for an integration starting with velocity `v0`.
    pub fn new(robot: &'a Robot, metric: &'a Metric, guards: Guards, v0: &[f64]) -> Self {
        let v0max = v0.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        GeodesicSystem {
            robot,
            metric,
            guards,
            speed_limit: guards.runaway_factor * v0max.max(1e-3),
        }
    }

    /// `Ok` before the guards' deadline (or without one), [`Error::SolveTimeExceeded`] after.
    #[inline]
    pub fn check_deadline(&self) -> Result<(), Error> {
        super::check_deadline(self.guards.deadline.as_ref())
    }

    /// `d(q, v)/ds` at `s`, or why the integration must stop there. Allocates nothing (except
    /// for the configuration in the error when it stops).
    #[inline]
    pub fn derivative(&self, s: f64, y: &PathState) -> Result<PathState, Error> {
        for (i, &vi) in y.v.iter().enumerate() {
            if vi.is_nan() || vi.abs() > self.speed_limit {
                return Err(Error::Runaway {
                    s,
                    q: y.q.to_vec(),
                    joint: i + 1,
                    speed: vi.abs(),
                    limit: self.speed_limit,
                });
            }
        }
        let a = geodesic_acceleration(
            self.robot,
            self.metric,
            &y.q,
            &y.v,
            self.guards.singular_threshold,
        )
        .map_err(|e| Error::SingularMetric {
            s,
            q: y.q.to_vec(),
            reciprocal_condition: e.reciprocal_condition,
            threshold: self.guards.singular_threshold,
        })?;
        Ok(PathState { q: y.v, v: a })
    }
}
