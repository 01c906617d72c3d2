//! Many moves on every core: [`plan_many`] plans a list of jobs on a thread pool and returns
//! the results in input order; a failed job does not stop the others.
//!
//! ```
//! use geotraj::batch::{plan_many, thread_pool, Job};
//! use geotraj::planner::{PlanOptions, Planner};
//! use geotraj::robot::builtin::rs06l;
//!
//! let robot = rs06l();
//! let planner = Planner::new(&robot, PlanOptions { rate: 20.0, ..Default::default() });
//! let start = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825];
//! let jobs: Vec<Job> = (0..4)
//!     .map(|k| {
//!         let mut goal = start;
//!         goal[0] += 0.1 * k as f64;
//!         Job { planner: &planner, from: start.into(), to: goal.into() }
//!     })
//!     .collect();
//! let pool = thread_pool(Some(2))?;
//! let plans = pool.install(|| plan_many(&jobs, |_, plan| plan));
//! assert_eq!(plans.len(), 4);
//! assert!(plans.iter().all(|p| p.is_ok()));
//! # Ok::<(), geotraj::Error>(())
//! ```

use crate::error::Error;
use crate::planner::{Endpoint, Plan, Planner};
use rayon::prelude::*;

/// One move of a batch: the planner (robot and options) and the two ends.
#[derive(Clone, Debug)]
pub struct Job<'a> {
    /// The robot and options of this move.
    pub planner: &'a Planner<'a>,
    /// The start.
    pub from: Endpoint,
    /// The goal.
    pub to: Endpoint,
}

/// Plans every job on the current rayon thread pool (the pool of an enclosing
/// [`rayon::ThreadPool::install`], else rayon's global pool) and passes each result with its
/// index to `finish` on the worker that planned it (to summarize or write it there, in
/// parallel). Result `k` is job `k`'s, whatever the order the workers finished in; each plan
/// is the same as [`Planner::plan`] of that job alone (the planner holds no state between
/// plans).
pub fn plan_many<T, F>(jobs: &[Job], finish: F) -> Vec<T>
where
    T: Send,
    F: Fn(usize, Result<Plan, Error>) -> T + Sync,
{
    jobs.par_iter()
        .enumerate()
        .map(|(k, job)| finish(k, job.planner.plan(job.from.clone(), job.to.clone())))
        .collect()
}

/// A thread pool with `threads` workers (`None` or `Some(0)`: one per core, or
/// `RAYON_NUM_THREADS`). Errors: [`Error::ThreadPool`] when the system cannot start them.
pub fn thread_pool(threads: Option<usize>) -> Result<rayon::ThreadPool, Error> {
    let n = threads.unwrap_or(0);
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .map_err(|e| Error::ThreadPool {
            threads: n,
            reason: e.to_string(),
        })
}
