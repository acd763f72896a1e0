//! Implicit bending: stable far above the explicit limit, accurate where the step resolves the
//! motion, the same steady states and orbits as the explicit scheme.

mod common;
use common::*;
use fiberfoam_core::*;

/// The stability sweep (one parameter at a time around N = 20, l/d = 20, d = 10 um, E = 1 GPa in
/// water; the extremes of `docs/stability.md`), every segment turned by a random 1e-3 rad, at
/// requested steps of 1, 10, 100 and 1000 times the explicit bending limit: no failure, a finite
/// state, length error below 1e-10. For the softest fibres (E = 1e5 Pa, l/d = 1000) 1000 times
/// the explicit limit is seconds to minutes, thousands of strain units of the shear, all
/// sub-stepped by the flow strain alone; the request is capped at 20 strain units there to keep
/// the test short (the capped factor is printed).
#[test]
fn stability_sweep_at_up_to_1000_times_the_explicit_limit() {
    let mut rng = Rng::new(2013);
    for extreme in STABILITY_EXTREMES {
        let (n, aspect, young, reynolds) = extreme;
        for factor in [1.0, 10.0, 100.0, 1000.0] {
            let (mut cloud, flow) = stability_case(extreme, CloudParams::default(), &mut rng);
            let limits = cloud.time_step_limits(0).unwrap();
            assert_eq!(limits.bending, f64::INFINITY);
            let dt = (factor * limits.explicit_bending).min(20.0 / 10.0);
            let label = format!("N {n}, l/d {aspect}, E {young:e}, Re_s {reynolds:?}, {factor} x");
            let mut substeps = 0;
            for _ in 0..3 {
                let r = cloud
                    .step(dt, &flow)
                    .unwrap_or_else(|e| panic!("{label}: {e}"));
                substeps = substeps.max(r.max_substeps);
            }
            let diag = cloud.diagnostics(0).unwrap();
            assert!(
                diag.length_error < 1e-10,
                "{label}: length error {:e}",
                diag.length_error
            );
            assert!(state_is_finite(&cloud), "{label}: non-finite state");
            if factor == 1000.0 {
                println!(
                    "{label}: dt {dt:.3e} s ({:.0} x), {substeps} sub-steps, bend {:.2e} rad",
                    dt / limits.explicit_bending,
                    diag.max_bend_angle
                );
            }
        }
    }
}

#[test]
fn first_free_free_mode_decays_at_the_exact_rate_at_10_times_the_explicit_limit() {
    // The exact rate is that of the paper's segment drag (each segment's Cox spheroid).
    let (mut cloud, mode) = first_mode_case(TimeIntegration::Euler);
    let rate = mode.rate;
    let projection = |c: &Cloud| mode.amplitude(c, 0).unwrap();
    let explicit_limit = cloud.time_step_limits(0).unwrap().explicit_bending;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let start = cloud.segments(0).unwrap().to_vec();
    // At 10 x the explicit limit the step resolves the mode: its rate within 1 %. At longer
    // steps the linearised scheme is backward Euler for the mode, amplitude 1/(1 + h rate) per
    // step: the measured rate is ln(1 + h rate)/h (within 1 %), slower than the exact one.
    for factor in [10.0, 1e3, 1e4] {
        cloud.restore_fiber(0, &start).unwrap();
        let h = factor * explicit_limit;
        let a0 = projection(&cloud);
        let steps = (1.0 / (rate * h)).ceil().max(3.0) as usize;
        for _ in 0..steps {
            let r = cloud.step(h, &flow).unwrap();
            assert_eq!(r.max_substeps, 1);
        }
        let a1 = projection(&cloud);
        let t = h * steps as f64;
        let measured = (a0 / a1).ln() / t;
        let backward_euler = (1.0 + h * rate).ln() / h;
        let err = (measured - rate).abs() / rate;
        let err_be = (measured - backward_euler).abs() / backward_euler;
        println!(
            "first mode at {factor} x the explicit limit (h = {h:.3e} s, h rate {:.2e}): exact \
             rate {rate:.5e} 1/s, measured {measured:.5e} 1/s (error {err:.2e}), backward Euler \
             {backward_euler:.5e} 1/s (difference {err_be:.2e})",
            h * rate
        );
        assert!(
            err_be < 0.01,
            "{factor} x: rate {measured} against {backward_euler}"
        );
        if factor == 10.0 {
            assert!(err < 0.01, "decay rate error {err}");
        }
    }
}

#[test]
fn the_papers_rigid_fibre_in_shear_takes_the_flow_step_with_the_explicit_period() {
    // The default tutorial's fibre (10 segments, E = 2 GPa) at the flow solver's dt = 0.05 s.
    let (l, d, g, dt) = (1.4e-3, 7.8e-6, 4.69, 0.05);
    let run = |bending: Bending| {
        let mut p = with_bending(CloudParams::default(), bending);
        p.fluid.density = 1000.0;
        let mut spec = FiberSpec::straight(10, l, d);
        spec.youngs_modulus = 2e9;
        spec.density = 1380.0;
        spec.direction = Vec3::new(1.0, 0.02, 0.0);
        let mut cloud = single(p, &spec);
        let expected = jeffery_period(cox_equivalent_aspect_ratio(l / d), g);
        // Half a period: the end-to-end angle turns by pi.
        let flow = AnalyticFlow::Shear { shear_rate: g };
        let angle = |c: &Cloud| {
            let e = c.diagnostics(0).unwrap().end_to_end;
            e.y.atan2(e.x)
        };
        let mut prev = angle(&cloud);
        let mut turned = 0.0;
        let mut t = 0.0;
        let mut most = 0;
        loop {
            let r = cloud.step(dt, &flow).unwrap();
            most = most.max(r.max_substeps);
            t += dt;
            let a = angle(&cloud);
            let mut da = a - prev;
            if da > std::f64::consts::PI {
                da -= std::f64::consts::TAU;
            } else if da < -std::f64::consts::PI {
                da += std::f64::consts::TAU;
            }
            let before = turned;
            turned += da;
            prev = a;
            if turned <= -std::f64::consts::PI {
                let frac = (-std::f64::consts::PI - before) / (turned - before);
                return (2.0 * (t - dt + frac * dt), most);
            }
            assert!(t < 2.0 * expected, "{bending:?}: no half turn");
        }
    };
    let (explicit, explicit_substeps) = run(Bending::Explicit);
    let (implicit, implicit_substeps) = run(Bending::Implicit);
    let diff = (implicit - explicit).abs() / explicit;
    println!(
        "rigid fibre: period explicit {explicit:.4} s ({explicit_substeps} sub-steps per step), \
         implicit {implicit:.4} s ({implicit_substeps} sub-steps per step), difference {diff:.1e}"
    );
    assert!(implicit_substeps <= 3, "{implicit_substeps} sub-steps");
    assert!(diff < 1e-3, "periods differ by {diff:e}");
}

/// Without automatic sub-stepping, implicit bending is stable at steps where the explicit
/// scheme is reported unstable (the case of `without_substepping_an_unstable_step_is_reported`).
#[test]
fn without_substepping_implicit_bending_is_stable_far_above_the_explicit_limit() {
    let mut p = CloudParams::default();
    p.substepping.automatic = false;
    p.physics.twisting = false;
    let mut spec = FiberSpec::straight(20, 1.4e-3, 7.8e-6);
    spec.youngs_modulus = 2e9;
    spec.direction = Vec3::new(1.0, 1.0, 0.0);
    spec.shape = EquilibriumShape::Arc { radius: 1e-2 };
    let mut cloud = single(p, &spec);
    let limit = cloud.time_step_limits(0).unwrap().explicit_bending;
    let flow = AnalyticFlow::Shear { shear_rate: 100.0 };
    for factor in [4.0, 40.0] {
        for _ in 0..100 {
            cloud.step(factor * limit, &flow).unwrap();
        }
    }
    let diag = cloud.diagnostics(0).unwrap();
    assert!(diag.length_error < 1e-12);
    assert!(diag.max_bend_angle.is_finite());
}

/// Every option under both schemes: at a sub-step well below the explicit limit the two agree
/// (both are first order; their difference is O(h)) for free, clamped and pinned fibres, curved
/// and straight, with inertia on and off, twisting implicit, explicit and off, inertial drag
/// and gravity, with either hydrodynamics; and the implicit scheme alone stays close at 20 times
/// the explicit limit.
#[test]
fn both_schemes_agree_below_the_explicit_limit_with_every_option() {
    for OptionCase {
        case,
        label,
        params: p,
        spec,
        flow,
    } in every_option_cases(1e7)
    {
        let limit = single(p, &spec)
            .time_step_limits(0)
            .unwrap()
            .explicit_bending
            .min(0.02);
        let t_end = 100.0 * limit;
        let run = |bending: Bending, dt: f64| {
            let mut c = single(with_bending(p, bending), &spec);
            let steps = (t_end / dt).round() as usize;
            for _ in 0..steps {
                c.step(dt, &flow)
                    .unwrap_or_else(|e| panic!("case {case}: {e}"));
            }
            let d = c.diagnostics(0).unwrap();
            assert!(
                d.length_error < 1e-10,
                "case {case}: length {:e}",
                d.length_error
            );
            c.segments(0).unwrap().to_vec()
        };
        let reference = run(Bending::Explicit, 0.05 * limit);
        let difference = |states: &[SegmentState]| {
            reference
                .iter()
                .zip(states)
                .map(|(a, b)| (a.frame - b.frame).abs().max())
                .fold(0.0f64, f64::max)
        };
        let small = difference(&run(Bending::Implicit, 0.05 * limit));
        let large = difference(&run(Bending::Implicit, 20.0 * limit));
        println!(
            "case {case} ({label}): frame difference {small:.2e} at 0.05 x, {large:.2e} at \
                 20 x the explicit limit"
        );
        assert!(small < 5e-5, "case {case}: schemes differ by {small:e}");
        assert!(
            large < 5e-3,
            "case {case}: implicit at 20 x differs by {large:e}"
        );
    }
}

/// A soft fibre towed by a pinned end through still fluid (uniform flow past the pin): its
/// tension, not its bending, is the stiff term, (l/2)|G| far above the joints' bending stiffness.
/// With explicit bending (the paper's scheme, the geometric stiffness explicit) it takes
/// sub-steps of the connectivity forces' limit; with implicit bending the tension correction
/// makes it implicit, one sub-step per step, with or without automatic sub-stepping (without
/// it the explicit scheme fails). Both swing the fibre from 45 degrees into the flow along the
/// same path: the implicit free end converges to the explicit one at first order in the step,
/// and the fibre ends straight along the flow.
#[test]
fn a_towed_soft_fibre_takes_the_flows_step_with_implicit_bending() {
    let mut spec = FiberSpec::straight(10, 1e-3, 1e-6);
    spec.youngs_modulus = 1e6;
    spec.direction = Vec3::new(1.0, 1.0, 0.0).normalize();
    spec.constraint = Constraint::PinnedStart;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::new(0.1, 0.0, 0.0),
    };
    // The swing takes about L/U = 0.01 s: compared half-way.
    let t_end = 0.005;
    let run = |params: CloudParams, dt: f64| {
        let mut c = single(params, &spec);
        let mut substeps = 0;
        for _ in 0..(t_end / dt).round() as usize {
            let r = c.step(dt, &flow).unwrap();
            substeps = substeps.max(r.max_substeps);
        }
        let d = c.diagnostics(0).unwrap();
        assert!(d.length_error < 1e-10, "length error {:e}", d.length_error);
        (d.end_to_end, substeps)
    };
    let scheme = |bending: Bending| with_bending(CloudParams::default(), bending);
    let (reference, explicit_substeps) = run(scheme(Bending::Explicit), 1e-3);
    let (coarse, coarse_substeps) = run(scheme(Bending::Implicit), 1e-3);
    let (half, half_substeps) = run(scheme(Bending::Implicit), 5e-4);
    let (quarter, quarter_substeps) = run(scheme(Bending::Implicit), 2.5e-4);
    let error = |e: Vec3| (e - reference).norm() / spec.length;
    let errors = [error(coarse), error(half), error(quarter)];
    println!(
        "end-to-end {reference:?} (explicit, {explicit_substeps} sub-steps per 1e-3 s step); \
         implicit, sub-steps per step {coarse_substeps}, {half_substeps}, {quarter_substeps}: \
         error {:.3e} L at 1e-3 s, {:.3e} L at 5e-4 s, {:.3e} L at 2.5e-4 s",
        errors[0], errors[1], errors[2]
    );
    assert!(explicit_substeps > 20, "the tension limit does not bind");
    assert_eq!(
        [coarse_substeps, half_substeps, quarter_substeps],
        [1, 1, 1]
    );
    assert!(errors[0] < 1e-2, "error {:e} L", errors[0]);
    for k in 0..2 {
        let order = (errors[k] / errors[k + 1]).log2();
        assert!(order > 0.8, "convergence order {order}");
    }

    // Without automatic sub-stepping: the same steps (the correction does not depend on it),
    // where the explicit scheme's steps are unstable.
    let mut manual = CloudParams::default();
    manual.substepping.automatic = false;
    assert_eq!(run(manual, 1e-3).0, coarse);
    let mut c = single(with_bending(manual, Bending::Explicit), &spec);
    let failed = (0..(t_end / 1e-3).round() as usize).any(|_| c.step(1e-3, &flow).is_err());
    assert!(failed, "explicit scheme stable without sub-stepping");

    // Long after the swing: straight along the flow.
    let mut c = single(CloudParams::default(), &spec);
    for _ in 0..200 {
        assert_eq!(c.step(1e-3, &flow).unwrap().max_substeps, 1);
    }
    let d = c.diagnostics(0).unwrap();
    let along = d.end_to_end.normalize();
    println!(
        "after 0.2 s: direction {along:?}, largest bend {:.2e} rad",
        d.max_bend_angle
    );
    assert!((along.x - 1.0).abs() < 1e-6, "direction {along:?}");
    assert!(d.max_bend_angle < 1e-6, "bend {:e}", d.max_bend_angle);
}
