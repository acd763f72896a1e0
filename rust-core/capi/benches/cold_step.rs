//! Benchmark of the calls the OpenFOAM function object makes into the core once per
//! solver step (segment centres, step, fibre diagnostics for the time-series row), for the
//! tutorial's fibre (tutorials/shearBox/rigid) at pisoFoam's step of 0.05 s, with each bending
//! scheme: warm (the calls repeated back to back) and with the caches cleared before every
//! step by streaming a buffer through them, as the solver's own step does between two calls of
//! the function object.
//!
//! `cargo bench -p fiberfoam-capi --bench cold_step` prints microseconds per solver step.
//! The figures set beside those of `tools/bench-fibre-cost.sh` (measured inside pisoFoam) show
//! how much of the in-run cost of a short implicit step is the cost of cold caches: a step of
//! 3 sub-steps pays it once, as does a step of 500.

use fiberfoam_capi::fiberfoam_status::FIBERFOAM_OK;
use fiberfoam_capi::*;
use std::hint::black_box;
use std::time::Instant;

const SHEAR_RATE: f64 = 4.69;
const DT: f64 = 0.05;
const SEGMENTS: usize = 10;

/// The tutorial's fibre in a fresh cloud with the given bending scheme.
fn tutorial_cloud(bending: i32) -> *mut fiberfoam_cloud {
    let mut cp = fiberfoam_cloud_params::default();
    // SAFETY: writable for one struct.
    assert_eq!(
        unsafe { fiberfoam_cloud_params_default(&mut cp) },
        FIBERFOAM_OK
    );
    cp.hydrodynamics = FIBERFOAM_HYDRODYNAMICS_SEGMENTS;
    cp.bending = bending;
    let mut fp = fiberfoam_fiber_params::default();
    // SAFETY: writable for one struct.
    assert_eq!(
        unsafe { fiberfoam_fiber_params_default(&mut fp) },
        FIBERFOAM_OK
    );
    fp.segments = SEGMENTS as u32;
    fp.length = 1.4e-3;
    fp.diameter = 7.8e-6;
    fp.density = 1380.0;
    fp.youngs_modulus = 2e9;
    fp.centre = [0.0; 3];
    fp.direction = [1.0, 0.0, 0.0];
    fp.curvature_radius = 0.14;
    fp.has_bend_plane_normal = 1;
    fp.bend_plane_normal = [0.0, 0.0, 1.0];
    let mut cloud = std::ptr::null_mut();
    let mut index = 0;
    // SAFETY: valid parameter structs and output pointers; the statuses are asserted.
    unsafe {
        assert_eq!(fiberfoam_cloud_new(&cp, &mut cloud), FIBERFOAM_OK);
        assert_eq!(
            fiberfoam_cloud_add_fiber(cloud, &fp, &mut index),
            FIBERFOAM_OK
        );
    }
    cloud
}

/// Microseconds per solver step spent in the three calls (the median over `steps` steps after
/// 20 untimed ones: the machine's other load lengthens some steps, never shortens one), and the
/// sub-steps per step; before each step `stream` is read and written whole (nothing when it is
/// empty).
fn per_step(bending: i32, steps: usize, stream: &mut [u64]) -> (f64, f64) {
    let cloud = tutorial_cloud(bending);
    let mut centres = [0.0; 3 * SEGMENTS];
    let mut velocity = [0.0; 3 * SEGMENTS];
    // OpenFOAM's grad(U)_ij = dU_j/dx_i: simple shear u_x = G y is component yx.
    let mut grad = [0.0; 9 * SEGMENTS];
    for g in grad.chunks_exact_mut(9) {
        g[3] = SHEAR_RATE;
    }
    let mut seconds = Vec::with_capacity(steps);
    let mut substeps = 0u64;
    for k in 0..20 + steps {
        for (i, x) in stream.iter_mut().enumerate() {
            *x = x.wrapping_add(i as u64 ^ k as u64);
        }
        black_box(&mut *stream);
        let start = Instant::now();
        let mut report = fiberfoam_step_report::default();
        let mut row = fiberfoam_fiber_diagnostics::default();
        // SAFETY: a live handle, buffers of the lengths passed, writable outputs.
        unsafe {
            assert_eq!(
                fiberfoam_cloud_segment_centres(cloud, centres.as_mut_ptr(), centres.len()),
                FIBERFOAM_OK
            );
            for (u, c) in velocity.chunks_exact_mut(3).zip(centres.chunks_exact(3)) {
                u[0] = SHEAR_RATE * c[1];
            }
            assert_eq!(
                fiberfoam_cloud_step(
                    cloud,
                    DT,
                    velocity.as_ptr(),
                    velocity.len(),
                    grad.as_ptr(),
                    grad.len(),
                    &mut report,
                ),
                FIBERFOAM_OK
            );
            assert_eq!(
                fiberfoam_cloud_fiber_diagnostics(cloud, 0, &mut row),
                FIBERFOAM_OK
            );
        }
        black_box(row);
        if k >= 20 {
            seconds.push(start.elapsed().as_secs_f64());
            substeps += report.total_substeps;
        }
    }
    // SAFETY: the handle from `tutorial_cloud`, freed once.
    unsafe { fiberfoam_cloud_free(cloud) };
    seconds.sort_by(f64::total_cmp);
    (seconds[steps / 2] * 1e6, substeps as f64 / steps as f64)
}

fn main() {
    println!("the function object's calls per solver step (segment centres, step, diagnostics)");
    println!("for the tutorial's fibre (shearBox/rigid: N = 10, E = 2 GPa, shear 4.69 1/s, dt");
    println!("0.05 s), us per step, with a buffer of the given size streamed before each step");
    println!("(0: warm):");
    println!(
        "  {:>8} {:>10} {:>10} {:>18}",
        "stream", "implicit", "explicit", "explicit/implicit"
    );
    for megabytes in [0usize, 1, 4, 16, 64] {
        let mut stream = vec![0u64; megabytes * (1 << 20) / 8];
        let (implicit, implicit_sub) = per_step(FIBERFOAM_BENDING_IMPLICIT, 2000, &mut stream);
        let (explicit, explicit_sub) = per_step(FIBERFOAM_BENDING_EXPLICIT, 100, &mut stream);
        println!(
            "  {:>5} MB {implicit:>10.1} {explicit:>10.1} {:>18.1}   ({implicit_sub:.0} and \
             {explicit_sub:.0} sub-steps per step)",
            megabytes,
            explicit / implicit
        );
    }
}
