//! The methods [`crate::geodesic::solve_geodesic`] tries in turn, and why one failed: kept as
//! typed values in its report and in [`Error::Unsolved`].
//!
//! They live beside [`Error`] because an [`AttemptFailure`] holds an [`Error`] and
//! [`Error::Unsolved`] holds attempt failures.

use super::Error;
use std::fmt;

/// One method of solving the geodesic boundary-value problem.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Attempt {
    /// The preconditioned collocation iteration from the joint line
    /// ([`crate::details::geodesic::solve_by_collocation`]).
    Collocation,
    /// Newton collocation with continuation in the goal
    /// ([`crate::details::geodesic::solve_by_continuation`]); tried where the collocation iteration
    /// did not converge.
    Continuation,
    /// Shooting from the initial velocity of the continuation's polynomial that solved the
    /// collocation equations but did not resolve the geodesic; tried where there is one.
    ShootingFromCollocation,
    /// Shooting from the start the options ask for (the closed-form start falls back to the
    /// joint line when its first integration stops).
    Shooting,
}

impl fmt::Display for Attempt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Attempt::Collocation => "collocation",
            Attempt::Continuation => "collocation with continuation in the goal",
            Attempt::ShootingFromCollocation => "shooting from the collocation polynomial",
            Attempt::Shooting => "shooting",
        })
    }
}

/// An attempt that did not solve the problem, and its error.
#[derive(Clone, Debug, PartialEq)]
pub struct AttemptFailure {
    /// The method tried.
    pub attempt: Attempt,
    /// Why it failed.
    pub error: Error,
}

impl fmt::Display for AttemptFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.attempt, self.error)
    }
}

/// The failures in order, each as `attempt: error`, joined by `"; "`.
pub(super) fn describe_failures(failures: &[AttemptFailure]) -> String {
    failures
        .iter()
        .map(|a| a.to_string())
        .collect::<Vec<_>>()
        .join("; ")
}
