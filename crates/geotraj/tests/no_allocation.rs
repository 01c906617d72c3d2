//! The geodesic right-hand side allocates nothing: a counting global allocator watches it.

use geotraj::details::geodesic::GeodesicSystem;
use geotraj::geodesic::{Guards, PathState};
use geotraj::metric::{
    geodesic_acceleration, geodesic_derivatives, JointMetric, Metric, MetricTerm,
};
use geotraj::paper::{TABLE3_GOAL, TABLE3_START};
use geotraj::robot::builtin::rs06l;
use geotraj::JointVector;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

mod common;
use common::load_urdf;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted: only the measured code's thread, since
    /// the test harness's own thread may allocate (print, format) at the same time.
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.try_with(Cell::get).unwrap_or(false) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations made by `f` on this thread.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTING.with(|c| c.set(true));
    f();
    COUNTING.with(|c| c.set(false));
    ALLOCATIONS.load(Ordering::SeqCst) - before
}

#[test]
fn the_right_hand_side_and_the_sampling_kernel_do_not_allocate() {
    let robot = rs06l();
    let panda = load_urdf("panda.urdf", "panda_link8");
    let metrics = [
        (robot.clone(), Metric::pose(1e-3)),
        (
            robot.clone(),
            Metric::pose(1.0).plus(0.1, MetricTerm::Joint(JointMetric::identity(6))),
        ),
        (panda.clone(), Metric::kinetic()),
        (
            panda.clone(),
            Metric::pose(1e-3)
                .plus(1e-3, MetricTerm::Joint(JointMetric::identity(7)))
                .plus(0.5, MetricTerm::Kinetic),
        ),
    ];
    for (robot, metric) in &metrics {
        let n = robot.dof();
        let q = JointVector::from_fn(n, |i| {
            if n == 6 {
                TABLE3_START[i]
            } else {
                0.3 - 0.2 * i as f64
            }
        });
        let v = JointVector::from_fn(n, |i| {
            if n == 6 {
                TABLE3_GOAL[i] - TABLE3_START[i]
            } else {
                0.1
            }
        });
        let sys = GeodesicSystem::new(robot, metric, Guards::default(), &v);
        let state = PathState { q, v };
        // Warm up anything lazily initialized, then count.
        sys.derivative(0.5, &state).unwrap();
        let count = allocations_in(|| {
            for _ in 0..100 {
                std::hint::black_box(sys.derivative(0.5, &state).unwrap());
                std::hint::black_box(geodesic_acceleration(robot, metric, &q, &v, 1e-12).unwrap());
                std::hint::black_box(geodesic_derivatives(robot, metric, &q, &v, 1e-12).unwrap());
            }
        });
        assert_eq!(
            count,
            0,
            "{} with {} terms allocated",
            robot.name(),
            metric.terms().len()
        );
    }
    // The counter does count: a Vec allocates.
    assert!(allocations_in(|| drop(std::hint::black_box(vec![1.0_f64; 8]))) >= 1);
}
