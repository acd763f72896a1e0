//! The calls a host makes every step allocate nothing once the cloud has stepped once: the
//! function object calls them every solver step, so an allocation there is a cost per step.
//! Counted by a global allocator, per thread (the test harness runs tests on several threads).

use fiberfoam_capi::fiberfoam_status::*;
use fiberfoam_capi::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    // `try_with`: the thread's counter may be gone while the thread ends.
    let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
}

// SAFETY: forwards to the system allocator; the counter allocates nothing.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

/// Allocations made by `f` on this thread.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = allocations();
    f();
    allocations() - before
}

#[test]
fn the_calls_of_a_step_allocate_nothing() {
    for bending in [FIBERFOAM_BENDING_IMPLICIT, FIBERFOAM_BENDING_EXPLICIT] {
        let mut params = fiberfoam_cloud_params::default();
        assert_eq!(
            unsafe { fiberfoam_cloud_params_default(&mut params) },
            FIBERFOAM_OK
        );
        params.bending = bending;
        let mut cloud = std::ptr::null_mut();
        assert_eq!(
            unsafe { fiberfoam_cloud_new(&params, &mut cloud) },
            FIBERFOAM_OK
        );
        let mut fp = fiberfoam_fiber_params::default();
        assert_eq!(
            unsafe { fiberfoam_fiber_params_default(&mut fp) },
            FIBERFOAM_OK
        );
        fp.segments = 10;
        fp.length = 1.4e-3;
        fp.diameter = 7.8e-6;
        fp.youngs_modulus = 2e9;
        let mut index = 0;
        assert_eq!(
            unsafe { fiberfoam_cloud_add_fiber(cloud, &fp, &mut index) },
            FIBERFOAM_OK
        );

        let mut centres = vec![0.0; 30];
        let mut velocity = vec![0.0; 30];
        let mut grad = vec![0.0; 90];
        let mut report = fiberfoam_step_report::default();
        // The sampled shear at the centres, as a host gives it
        let step = |centres: &mut Vec<f64>,
                    velocity: &mut Vec<f64>,
                    grad: &mut Vec<f64>,
                    report: &mut fiberfoam_step_report| {
            let mut n = 0;
            assert_eq!(
                unsafe { fiberfoam_cloud_segment_count(cloud, &mut n) },
                FIBERFOAM_OK
            );
            assert_eq!(
                unsafe { fiberfoam_cloud_segment_centres(cloud, centres.as_mut_ptr(), 3 * n) },
                FIBERFOAM_OK
            );
            for k in 0..n {
                velocity[3 * k] = 4.69 * centres[3 * k + 1];
                grad[9 * k + 3] = 4.69;
            }
            let status = unsafe {
                fiberfoam_cloud_step(
                    cloud,
                    0.05,
                    velocity.as_ptr(),
                    velocity.len(),
                    grad.as_ptr(),
                    grad.len(),
                    report,
                )
            };
            assert_eq!(status, FIBERFOAM_OK);
            let mut d = fiberfoam_fiber_diagnostics::default();
            assert_eq!(
                unsafe { fiberfoam_cloud_fiber_diagnostics(cloud, 0, &mut d) },
                FIBERFOAM_OK
            );
            let mut t = 0.0;
            assert_eq!(unsafe { fiberfoam_cloud_time(cloud, &mut t) }, FIBERFOAM_OK);
        };
        // The first step sizes the cloud's buffers
        step(&mut centres, &mut velocity, &mut grad, &mut report);
        let n = allocations_in(|| {
            for _ in 0..5 {
                step(&mut centres, &mut velocity, &mut grad, &mut report);
            }
        });
        assert_eq!(n, 0, "bending {bending:?}: {n} allocations in 5 steps");
        unsafe { fiberfoam_cloud_free(cloud) };
    }
}
