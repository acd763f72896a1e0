//! The extrapolated time integration (`TimeIntegration::Extrapolated`): second order where the
//! step resolves the motion, damping the stiff modes like the Euler step, stable where it is.

mod common;
use common::*;
use fiberfoam_core::*;

fn extrapolated(mut p: CloudParams) -> CloudParams {
    p.substepping.time_integration = TimeIntegration::Extrapolated;
    p
}

/// The amplification of one extrapolated step for `y' = -rate y` at `z = h rate`.
fn amplification(z: f64) -> f64 {
    2.0 / (1.0 + 0.5 * z).powi(2) - 1.0 / (1.0 + z)
}

/// The first free-free bending mode (the case of the Euler test in `implicit_bending.rs`):
/// at 10 x the explicit limit its decay rate is the exact one within 1e-3 (the Euler step: 1 %);
/// at every step its amplitude falls per step by the extrapolated amplification R(h rate)
/// within 1 % of its rate, so a mode far too fast for the step is damped (|R| < 1, R -> 0),
/// not left to ring.
#[test]
fn first_free_free_mode_decays_by_the_extrapolated_amplification() {
    let (mut cloud, mode) = first_mode_case(TimeIntegration::Extrapolated);
    let rate = mode.rate;
    let start = cloud.segments(0).unwrap().to_vec();
    let explicit_limit = cloud.time_step_limits(0).unwrap().explicit_bending;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    for factor in [10.0, 1e3, 1e4, 1e6] {
        cloud.restore_fiber(0, &start).unwrap();
        let h = factor * explicit_limit;
        let z = h * rate;
        let r = amplification(z);
        // Enough steps to see the decay, few enough to keep the amplitude far above round-off.
        let steps = ((1.0 / z).ceil() as usize)
            .clamp(1, 4000)
            .min(if r.abs() < 0.1 { 2 } else { usize::MAX });
        let a0 = mode.amplitude(&cloud, 0).unwrap();
        for _ in 0..steps {
            assert_eq!(cloud.step(h, &flow).unwrap().max_substeps, 1);
        }
        let a1 = mode.amplitude(&cloud, 0).unwrap();
        let t = h * steps as f64;
        let measured = (a0 / a1).abs().ln() / t;
        let expected = -r.abs().ln() / h;
        let err = (measured - expected).abs() / expected;
        println!(
            "first mode at {factor} x the explicit limit (h rate {z:.2e}): R {r:.4e}, rate \
             measured {measured:.5e} 1/s, expected {expected:.5e} 1/s (difference {err:.2e}), \
             exact {rate:.5e} 1/s"
        );
        assert!(err < 0.01, "{factor} x: rate {measured} against {expected}");
        assert!(r.abs() < 1.0);
        if factor == 10.0 {
            let exact = (measured - rate).abs() / rate;
            assert!(exact < 1e-3, "decay rate error {exact}");
        }
    }
}

/// Second order with every option: free, clamped and pinned fibres, curved and straight, with
/// inertia on and off, twisting implicit, explicit and off, inertial drag and gravity, either
/// hydrodynamics, both bending schemes: halving the step divides the error (against a run at
/// an eighth of the step) by more than 3.5 (second order gives 4 less the reference's share;
/// measured 4.1 to 4.6), by more than 2 with the twist implicit (measured 2.4 to 3.5: the order
/// drops there), and the extrapolated error at h is below the Euler error at h/3 (the same three
/// solves; measured 3 to 800 times below).
#[test]
fn second_order_with_every_option() {
    // A soft fibre, so that the explicit scheme's limit is not far below the steps.
    for OptionCase {
        case,
        label,
        params: mut p,
        spec,
        flow,
    } in every_option_cases(1e4)
    {
        p.physics.bending = if case % 3 == 0 {
            Bending::Explicit
        } else {
            Bending::Implicit
        };
        let (twisting, implicit_twisting) = (p.physics.twisting, p.physics.implicit_twisting);
        // Steps that resolve the motion (flow strain 0.03 per step, to a strain of 1.5), and
        // below the elastic limits, so that no step is split into sub-steps: the steps
        // compared are h, h/2 and h/8.
        let binding = single(p, &spec).time_step_limits(0).unwrap().binding();
        let t_end = 0.5;
        let h = t_end / (t_end / 0.01f64.min(0.4 * binding)).ceil();
        let run = |params: CloudParams, dt: f64| {
            let mut c = single(params, &spec);
            let steps = (t_end / dt).round() as usize;
            for _ in 0..steps {
                let r = c
                    .step(dt, &flow)
                    .unwrap_or_else(|e| panic!("case {case}: {e}"));
                assert_eq!(r.max_substeps, 1, "case {case}: step {dt} split");
            }
            let d = c.diagnostics(0).unwrap();
            assert!(
                d.length_error < 1e-10,
                "case {case}: length {:e}",
                d.length_error
            );
            c.segments(0).unwrap().to_vec()
        };
        let reference = run(extrapolated(p), h / 8.0);
        let difference = |states: &[SegmentState]| {
            reference
                .iter()
                .zip(states)
                .map(|(a, b)| {
                    (a.frame - b.frame)
                        .abs()
                        .max()
                        .max((a.position - b.position).abs().max() / spec.length)
                })
                .fold(0.0f64, f64::max)
        };
        let coarse = difference(&run(extrapolated(p), h));
        let fine = difference(&run(extrapolated(p), h / 2.0));
        let euler = difference(&run(p, h / 3.0));
        println!(
            "case {case} ({label}, {:?}): h {h:.2e}: extrapolated {coarse:.2e} at h, \
                 {fine:.2e} at h/2 (ratio {:.2}); Euler at h/3 {euler:.2e}",
            p.physics.bending,
            coarse / fine
        );
        // With the twist implicit the order drops (see `step/extrapolated.rs`): the twist
        // relaxes within a step while its torque normal to the axes stays explicit.
        let least = if twisting && implicit_twisting {
            2.0
        } else {
            3.5
        };
        assert!(
            coarse / fine > least,
            "case {case}: error {coarse:e} at h, {fine:e} at h/2: ratio below {least}"
        );
        assert!(
            coarse < euler,
            "case {case}: extrapolated {coarse:e} not below Euler at h/3 {euler:e}"
        );
    }
}

/// The stability sweep of `implicit_bending.rs` (its extremes: E 1e5 and 1e12 Pa, l/d 3 and
/// 1000, N 2 and 400, Re_s 1 and 1e4) with the extrapolated integration at 1000 x the explicit
/// bending limit: no failure, a finite state, length error below 1e-10.
#[test]
fn stable_at_1000_times_the_explicit_limit_on_the_extreme_cases() {
    let mut rng = Rng::new(2018);
    for extreme in STABILITY_EXTREMES {
        let (n, aspect, young, reynolds) = extreme;
        let (mut cloud, flow) =
            stability_case(extreme, extrapolated(CloudParams::default()), &mut rng);
        let limits = cloud.time_step_limits(0).unwrap();
        // Capped at 20 strain units of the shear, as the Euler sweep.
        let dt = (1000.0 * limits.explicit_bending).min(2.0);
        let label = format!("N {n}, l/d {aspect}, E {young:e}, Re_s {reynolds:?}");
        for _ in 0..3 {
            cloud
                .step(dt, &flow)
                .unwrap_or_else(|e| panic!("{label}: {e}"));
        }
        let diag = cloud.diagnostics(0).unwrap();
        assert!(
            diag.length_error < 1e-10,
            "{label}: length error {:e}",
            diag.length_error
        );
        assert!(state_is_finite(&cloud), "{label}: non-finite state");
        println!(
            "{label}: dt {dt:.3e} s ({:.0} x the explicit limit), bend {:.2e} rad",
            dt / limits.explicit_bending,
            diag.max_bend_angle
        );
    }
}
