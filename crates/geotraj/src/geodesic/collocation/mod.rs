//! The boundary-value problem by Chebyshev collocation: the preconditioned iteration from the
//! joint line ([`preconditioned_iteration`]), Newton's method on the collocation equations
//! ([`newton`]) and the continuation in the goal that chains its solves on long moves
//! ([`continuation`]), on the grids of [`chebyshev`] with the preconditioner of
//! [`frozen_linearization`], Anderson's mixing ([`anderson`]) and the choice of degree
//! ([`refinement`]).

mod anderson;
pub(crate) mod chebyshev;
pub(crate) mod closed_form;
pub(crate) mod continuation;
pub(crate) mod frozen_linearization;
pub(crate) mod newton;
pub(crate) mod preconditioned_iteration;
mod refinement;
