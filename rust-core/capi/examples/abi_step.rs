//! The fibre of `tutorials/shearBox/rigid` stepped through the C ABI as the function object steps
//! it (centres out, sampled simple shear in, `fiberfoam_cloud_step`), 800 steps of 0.05 s: the
//! time per step of the ABI path, to compare with the core alone (`fiberfoam-core` example
//! `tutorial_step`). `cargo run --release -p fiberfoam-capi --example abi_step [explicit]`.
use fiberfoam_capi::*;
use std::time::Instant;

fn main() {
    let mut params = fiberfoam_cloud_params::default();
    unsafe { fiberfoam_cloud_params_default(&mut params) };
    params.hydrodynamics = FIBERFOAM_HYDRODYNAMICS_SEGMENTS;
    if std::env::args().nth(1).as_deref() == Some("explicit") {
        params.bending = FIBERFOAM_BENDING_EXPLICIT;
    }
    let mut cloud = std::ptr::null_mut();
    assert_eq!(
        unsafe { fiberfoam_cloud_new(&params, &mut cloud) },
        fiberfoam_status::FIBERFOAM_OK
    );
    let mut fp = fiberfoam_fiber_params::default();
    unsafe { fiberfoam_fiber_params_default(&mut fp) };
    fp.segments = 10;
    fp.length = 1.4e-3;
    fp.diameter = 7.8e-6;
    fp.density = 1380.0;
    fp.youngs_modulus = 2e9;
    fp.curvature_radius = 0.14;
    fp.bend_plane_normal = [0.0, 0.0, 1.0];
    fp.direction = [1.0, 0.0, 0.0];
    let mut index = 0;
    assert_eq!(
        unsafe { fiberfoam_cloud_add_fiber(cloud, &fp, &mut index) },
        fiberfoam_status::FIBERFOAM_OK
    );
    let rate = 4.69;
    let mut centres = vec![0.0; 30];
    let mut velocity = vec![0.0; 30];
    let mut grad = vec![0.0; 90];
    let mut report = fiberfoam_step_report::default();
    let steps = 800;
    let mut substeps = 0u64;
    let start = Instant::now();
    for _ in 0..steps {
        unsafe { fiberfoam_cloud_segment_centres(cloud, centres.as_mut_ptr(), centres.len()) };
        for k in 0..10 {
            velocity[3 * k] = rate * centres[3 * k + 1];
            // grad(U)_yx = dU_x/dy in OpenFOAM's order
            grad[9 * k + 3] = rate;
        }
        let st = unsafe {
            fiberfoam_cloud_step(
                cloud,
                0.05,
                velocity.as_ptr(),
                velocity.len(),
                grad.as_ptr(),
                grad.len(),
                &mut report,
            )
        };
        assert_eq!(st, fiberfoam_status::FIBERFOAM_OK);
        substeps += report.total_substeps;
    }
    let s = start.elapsed().as_secs_f64();
    println!(
        "{steps} steps, {substeps} sub-steps: {:.2} us per step, {:.3} us per segment-sub-step",
        1e6 * s / steps as f64,
        1e6 * s / (substeps as f64 * 10.0)
    );
    unsafe { fiberfoam_cloud_free(cloud) };
}
