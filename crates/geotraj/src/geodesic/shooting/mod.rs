//! The boundary-value problem by single shooting: Newton's method on the initial velocity
//! ([`newton`]), the sensitivity of the shooting map ([`sensitivity`]), the starting velocities
//! ([`initial_guess`]) and the integrators of the initial-value problem it solves at every step
//! ([`integrator`]: [`dopri5`], [`rk4`]).

pub(crate) mod dopri5;
pub(crate) mod initial_guess;
pub(crate) mod integrator;
pub(crate) mod newton;
pub(crate) mod rk4;
pub(crate) mod sensitivity;
