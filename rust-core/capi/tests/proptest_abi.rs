//! Property tests of the C ABI with random parameters, buffers and lengths, called as a C host
//! would: no call panics (FIBERFOAM_PANIC) or aborts, every status is one of the documented
//! codes, a failing call leaves the cloud as it was, and a successful one leaves finite state.

use fiberfoam_capi::fiberfoam_status::*;
use fiberfoam_capi::*;
use proptest::prelude::*;
use std::ptr::null_mut;

struct Owned(*mut fiberfoam_cloud);

impl Drop for Owned {
    fn drop(&mut self) {
        unsafe { fiberfoam_cloud_free(self.0) };
    }
}

fn new_cloud() -> Owned {
    let mut p = fiberfoam_cloud_params::default();
    assert_eq!(
        unsafe { fiberfoam_cloud_params_default(&mut p) },
        FIBERFOAM_OK
    );
    let mut c = null_mut();
    assert_eq!(unsafe { fiberfoam_cloud_new(&p, &mut c) }, FIBERFOAM_OK);
    Owned(c)
}

/// Any double, weighted towards the values that break arithmetic.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => -1e3..1e3f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e308),
        1 => Just(-1e308),
        1 => Just(1e-308),
        1 => Just(0.0),
        1 => any::<f64>(),
    ]
}

/// A sane fibre parameter, sometimes replaced by a wild one.
fn param(sane: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    prop_oneof![4 => sane, 1 => wild()]
}

fn vec3() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        4 => [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
        1 => [wild(), wild(), wild()],
    ]
}

prop_compose! {
    fn fiber()(
        segments in prop_oneof![4 => 1u32..12, 1 => any::<u32>()],
        length in param(1e-4..1e-2),
        diameter in param(1e-6..1e-5),
        density in param(500.0..3000.0),
        youngs_modulus in param(1e5..1e10),
        has_shear_modulus in 0i32..3,
        shear_modulus in param(1e5..1e10),
        centre in vec3(),
        direction in vec3(),
        curvature_radius in prop_oneof![3 => Just(0.0), 1 => param(1e-2..1.0)],
        has_bend_plane_normal in 0i32..3,
        bend_plane_normal in vec3(),
        constraint in -1i32..5,
        clamped_segment in 0u32..14,
    ) -> fiberfoam_fiber_params {
        let mut p = fiberfoam_fiber_params::default();
        assert_eq!(unsafe { fiberfoam_fiber_params_default(&mut p) }, FIBERFOAM_OK);
        fiberfoam_fiber_params {
            segments,
            length,
            diameter,
            density,
            youngs_modulus,
            has_shear_modulus,
            shear_modulus,
            centre,
            direction,
            curvature_radius,
            has_bend_plane_normal,
            bend_plane_normal,
            constraint,
            clamped_segment,
            // The initial shape at its default (the stress-free shape).
            ..p
        }
    }
}

fn documented(st: fiberfoam_status) -> bool {
    (st as i32) <= FIBERFOAM_OUT_OF_MEMORY as i32 && st != FIBERFOAM_PANIC
}

fn centres(c: &Owned) -> Vec<f64> {
    let mut n = 0usize;
    assert_eq!(
        unsafe { fiberfoam_cloud_segment_count(c.0, &mut n) },
        FIBERFOAM_OK
    );
    let mut out = vec![0.0; 3 * n];
    let st = unsafe { fiberfoam_cloud_segment_centres(c.0, out.as_mut_ptr(), out.len()) };
    assert_eq!(st, FIBERFOAM_OK);
    out
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn adding_random_fibres_never_panics_and_keeps_finite_state(
        fibers in proptest::collection::vec(fiber(), 1..6)
    ) {
        let c = new_cloud();
        for p in &fibers {
            let before = centres(&c);
            let mut index = usize::MAX;
            let st = unsafe { fiberfoam_cloud_add_fiber(c.0, p, &mut index) };
            prop_assert!(documented(st), "status {st:?}");
            if st == FIBERFOAM_OK {
                prop_assert!(index != usize::MAX);
            } else {
                prop_assert_eq!(index, usize::MAX, "written on failure");
                prop_assert_eq!(centres(&c), before);
            }
        }
        prop_assert!(centres(&c).iter().all(|x| x.is_finite()));
    }

    #[test]
    fn stepping_with_random_buffers_never_panics_and_keeps_the_state_on_failure(
        dt in prop_oneof![3 => 1e-6..1e-2f64, 1 => wild()],
        velocity in proptest::collection::vec(prop_oneof![5 => -1.0..1.0f64, 1 => wild()], 0..40),
        grad in proptest::collection::vec(prop_oneof![5 => -10.0..10.0f64, 1 => wild()], 0..120),
        velocity_len_delta in -2i64..3,
        grad_len_delta in -2i64..3,
        null_velocity in any::<bool>(),
    ) {
        let c = new_cloud();
        let mut p = fiberfoam_fiber_params::default();
        assert_eq!(unsafe { fiberfoam_fiber_params_default(&mut p) }, FIBERFOAM_OK);
        p.segments = 3;
        p.length = 1e-3;
        p.diameter = 5e-5;
        let mut index = 0;
        prop_assert_eq!(unsafe { fiberfoam_cloud_add_fiber(c.0, &p, &mut index) }, FIBERFOAM_OK);
        let before = centres(&c);
        // Lengths near the right ones (9 and 27), within the buffers actually allocated.
        let vlen = ((9 + velocity_len_delta).max(0) as usize).min(velocity.len());
        let glen = ((27 + grad_len_delta).max(0) as usize).min(grad.len());
        let vptr = if null_velocity { std::ptr::null() } else { velocity.as_ptr() };
        let mut report = fiberfoam_step_report { time: -1.0, max_substeps: 0, total_substeps: 0 };
        let st = unsafe {
            fiberfoam_cloud_step(c.0, dt, vptr, vlen, grad.as_ptr(), glen, &mut report)
        };
        prop_assert!(documented(st), "status {st:?}");
        let after = centres(&c);
        if st == FIBERFOAM_OK {
            prop_assert!(after.iter().all(|x| x.is_finite() && x.abs() <= 1e100), "{after:?}");
            prop_assert!(report.time.is_finite() && report.time > 0.0);
        } else {
            prop_assert_eq!(after, before);
            prop_assert_eq!(report.time, -1.0, "report written on failure");
        }
    }

    #[test]
    fn restoring_random_states_never_panics(
        values in proptest::collection::vec(wild(), 3 * 23),
        len in 0usize..5,
        fiber_field in 0usize..3,
    ) {
        let c = new_cloud();
        let mut p = fiberfoam_fiber_params::default();
        assert_eq!(unsafe { fiberfoam_fiber_params_default(&mut p) }, FIBERFOAM_OK);
        p.segments = 3;
        p.length = 1e-3;
        p.diameter = 5e-5;
        let mut index = 0;
        prop_assert_eq!(unsafe { fiberfoam_cloud_add_fiber(c.0, &p, &mut index) }, FIBERFOAM_OK);
        let mut states = vec![fiberfoam_segment_state::default(); 3];
        prop_assert_eq!(
            unsafe { fiberfoam_cloud_segment_states(c.0, states.as_mut_ptr(), 3) },
            FIBERFOAM_OK
        );
        for (k, s) in states.iter_mut().enumerate() {
            let v = &values[23 * k..23 * (k + 1)];
            s.fiber = fiber_field;
            if k == 1 {
                s.position.copy_from_slice(&v[0..3]);
                s.frame.copy_from_slice(&v[3..12]);
                s.velocity.copy_from_slice(&v[12..15]);
                s.angular_velocity.copy_from_slice(&v[15..18]);
            }
        }
        let before = centres(&c);
        let st = unsafe { fiberfoam_cloud_restore_fiber(c.0, 0, states.as_ptr(), len) };
        prop_assert!(documented(st), "status {st:?}");
        if st != FIBERFOAM_OK {
            prop_assert_eq!(centres(&c), before);
        } else {
            prop_assert!(centres(&c).iter().all(|x| x.is_finite()));
        }
    }
}
