//! The work budget of a solve: a wall-clock [`Deadline`] that the integrators, the Newton loops
//! and the collocation iterations check once per step or iteration, so that a solve which
//! grinds (a far move, a chain with a hard singularity) ends with
//! [`Error::SolveTimeExceeded`] instead of running on.

use crate::error::Error;
use std::time::{Duration, Instant};

/// A point in time after which a solve stops, and the budget it was set from (for the error).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Deadline {
    /// When the work must stop.
    pub at: Instant,
    /// The budget `at` was computed from (reported in the error).
    pub budget: Duration,
}

impl Deadline {
    /// The deadline `budget` from now; `None` when that instant is not representable (a budget
    /// of centuries: no deadline at all).
    pub fn after(budget: Duration) -> Option<Deadline> {
        Instant::now()
            .checked_add(budget)
            .map(|at| Deadline { at, budget })
    }

    /// `Ok` before the deadline, [`Error::SolveTimeExceeded`] (without attempts: the solver
    /// that runs the attempts adds them) from it on.
    pub fn check(&self) -> Result<(), Error> {
        if Instant::now() < self.at {
            Ok(())
        } else {
            Err(self.exceeded())
        }
    }

    /// The error of this deadline, without attempts.
    pub fn exceeded(&self) -> Error {
        Error::SolveTimeExceeded {
            budget: self.budget.as_secs_f64(),
            during: None,
            failed: Vec::new(),
        }
    }
}

/// [`Deadline::check`] of an optional deadline (`None`: no budget).
pub fn check_deadline(deadline: Option<&Deadline>) -> Result<(), Error> {
    deadline.map_or(Ok(()), Deadline::check)
}
