//! [`Sampler`]: the samples of a trajectory one at a time, in time order, without holding
//! them: what [`super::sample_trajectory`] collects and what a writer streams to a file.

use super::{assemble, PathInterpolant, SamplingOptions, TrajectorySample};
use crate::error::Error;
use crate::geodesic::{Geodesic, Guards};
use crate::metric::Metric;
use crate::robot::Robot;

/// The samples of `geodesic` at `options.rate` over `[0, T]`, as an iterator of
/// `Result<TrajectorySample, Error>` (the first error ends it).
///
/// Sample `k` is at `t_k = k / rate` for `k < n - 1` and the last at `T`
/// ([`SamplingOptions::sample_count`], [`SamplingOptions::time`]); each is computed as
/// [`super::sample_trajectory`] documents. The interpolant is built once (its nodes are the
/// integrator's steps, a fixed cost); each sample then costs one Hermite evaluation, the chain
/// rule of the time law and one forward kinematics. The step holding `s(t_k)` is found by
/// walking forward from the previous sample's step (the time laws are monotone in `t`), so the
/// whole pass costs `O(n + steps)`, with a binary search as fallback if `s` ever moves back.
pub struct Sampler<'a> {
    robot: &'a Robot,
    path: PathInterpolant<'a>,
    options: SamplingOptions,
    guards: Guards,
    count: usize,
    next: usize,
    cursor: usize,
    failed: bool,
}

impl<'a> Sampler<'a> {
    /// The sampler of `geodesic` under `options`, checked against the in-memory cap
    /// ([`SamplingOptions::validate`]): for streaming to a file, build it with
    /// [`Sampler::streamed`].
    ///
    /// Errors: those of [`SamplingOptions::validate`]; a singular metric at an interpolation
    /// node ([`Error::SingularMetric`]).
    pub fn new(
        robot: &'a Robot,
        metric: &'a Metric,
        geodesic: &'a Geodesic,
        options: &SamplingOptions,
        guards: &'a Guards,
    ) -> Result<Sampler<'a>, Error> {
        options.validate()?;
        Sampler::unchecked(robot, metric, geodesic, options, guards)
    }

    /// As [`Sampler::new`], with the streaming cap [`super::MAX_STREAMED_SAMPLES`]
    /// ([`SamplingOptions::validate_streamed`]) instead of the in-memory one.
    pub fn streamed(
        robot: &'a Robot,
        metric: &'a Metric,
        geodesic: &'a Geodesic,
        options: &SamplingOptions,
        guards: &'a Guards,
    ) -> Result<Sampler<'a>, Error> {
        options.validate_streamed()?;
        Sampler::unchecked(robot, metric, geodesic, options, guards)
    }

    fn unchecked(
        robot: &'a Robot,
        metric: &'a Metric,
        geodesic: &'a Geodesic,
        options: &SamplingOptions,
        guards: &'a Guards,
    ) -> Result<Sampler<'a>, Error> {
        Ok(Sampler {
            robot,
            path: PathInterpolant::new(robot, metric, geodesic, guards)?,
            options: *options,
            guards: *guards,
            count: options.sample_count(),
            next: 0,
            cursor: 0,
            failed: false,
        })
    }

    /// The number of samples in all (taken or not).
    pub fn sample_count(&self) -> usize {
        self.count
    }

    /// Sample `k` (`k < sample_count()`), in any order; the same value the iterator yields.
    ///
    /// Errors: a singular metric on a fixed-step path; durations so short that the time
    /// derivatives overflow ([`Error::InvalidParameter`]).
    #[inline]
    pub fn sample(&mut self, k: usize) -> Result<TrajectorySample, Error> {
        let t = self.options.time(k);
        let phase = self.options.time_law.phase(t, self.options.duration);
        let s = phase.s.clamp(0.0, 1.0);
        let point = self.path.point_near(s, &mut self.cursor)?;
        assemble(
            self.robot,
            t,
            self.options.duration,
            &phase,
            &point,
            &self.guards,
        )
    }
}

impl Sampler<'_> {
    /// Calls `f` on each sample not yet taken, in time order, passing it by reference (one
    /// sample is built at a time, in place: the fastest way through, as the streaming writers
    /// use it). Stops at the first error, of the sampling (`E: From<Error>`) or of `f`.
    #[inline]
    pub fn try_for_each_sample<E: From<Error>>(
        mut self,
        mut f: impl FnMut(&TrajectorySample) -> Result<(), E>,
    ) -> Result<(), E> {
        while self.next < self.count && !self.failed {
            let k = self.next;
            self.next += 1;
            let sample = self.sample(k)?;
            f(&sample)?;
        }
        Ok(())
    }
}

impl Iterator for Sampler<'_> {
    type Item = Result<TrajectorySample, Error>;

    #[inline]
    fn next(&mut self) -> Option<Self::Item> {
        if self.failed || self.next >= self.count {
            return None;
        }
        let k = self.next;
        self.next += 1;
        let out = self.sample(k);
        self.failed = out.is_err();
        Some(out)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = if self.failed {
            0
        } else {
            self.count - self.next
        };
        (0, Some(left))
    }
}
