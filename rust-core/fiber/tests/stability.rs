//! Stiff and badly stepped fibres: sub-stepping keeps them finite, and without it an instability
//! is reported, never written out.

mod common;
use common::*;
use fiberfoam_core::*;

fn stiff_spec() -> FiberSpec {
    let mut spec = FiberSpec::straight(50, 1.4e-3, 7.8e-6);
    spec.youngs_modulus = 2e11;
    spec.direction = Vec3::new(1.0, 1.0, 0.0);
    spec
}

#[test]
fn very_stiff_fibre_in_shear_stays_finite_and_keeps_its_length() {
    for bending in SCHEMES {
        very_stiff_fibre_in_shear(bending);
    }
}

fn very_stiff_fibre_in_shear(bending: Bending) {
    let mut cloud = single(with_bending(CloudParams::paper(), bending), &stiff_spec());
    let limits = cloud.time_step_limits(0).unwrap();
    println!("stiff fibre limits: {limits:?}");
    let flow = AnalyticFlow::Shear { shear_rate: 4.69 };
    let dt = 2e-6;
    let mut substeps = 0;
    for _ in 0..5 {
        let r = cloud.step(dt, &flow).unwrap();
        substeps = r.max_substeps;
    }
    if bending == Bending::Explicit {
        assert!(substeps > 1, "a stiff fibre must be sub-stepped");
    } else {
        // No bending limit; the flow strain per step is 1e-5.
        assert_eq!(substeps, 1, "implicit bending needs no sub-step here");
    }
    let d = cloud.diagnostics(0).unwrap();
    assert!(d.length_error < 1e-12, "length error {:e}", d.length_error);
    // At 45 degrees in shear it turns; a rigid fibre barely bends.
    assert!(d.max_bend_angle < 1e-6, "bend {:e}", d.max_bend_angle);
    for s in cloud.segments(0).unwrap() {
        assert!(s
            .position
            .iter()
            .chain(s.angular_velocity.iter())
            .all(|v| v.is_finite()));
    }
    let w = cloud.segments(0).unwrap()[25].angular_velocity.z;
    assert!(
        w < 0.0,
        "the fibre must turn clockwise in this shear, w_z = {w}"
    );
}

#[test]
fn without_substepping_an_unstable_step_is_reported_and_the_state_kept() {
    // The explicit scheme's instability (implicit bending has no bending limit).
    let mut p = with_bending(CloudParams::paper(), Bending::Explicit);
    p.substepping.automatic = false;
    p.physics.twisting = false;
    let mut spec = stiff_spec();
    spec.segments = 20;
    spec.youngs_modulus = 2e9;
    // Slightly bent, so the bending modes are excited.
    spec.shape = EquilibriumShape::Arc { radius: 1e-2 };
    let mut cloud = single(p, &spec);
    // A second, soft fibre that would step fine: it must be rolled back too.
    let mut soft = FiberSpec::straight(2, 1e-3, 1e-5);
    soft.centre = Vec3::new(0.0, 1e-3, 0.0);
    cloud.add_fiber(&soft).unwrap();
    let limit = cloud.time_step_limits(0).unwrap().binding();
    let flow = AnalyticFlow::Shear { shear_rate: 100.0 };
    // Stable below the limit ...
    for _ in 0..50 {
        cloud.step(0.9 * limit, &flow).unwrap();
    }
    // ... and reported well above it, within a few steps.
    let snapshot = |c: &Cloud| -> Vec<Vec<SegmentState>> {
        (0..2).map(|f| c.segments(f).unwrap().to_vec()).collect()
    };
    let mut last_good = snapshot(&cloud);
    let mut t_good = cloud.time();
    let mut reported = None;
    for step in 0..200 {
        match cloud.step(4.0 * limit, &flow) {
            Ok(_) => {
                for f in 0..2 {
                    for s in cloud.segments(f).unwrap() {
                        assert!(
                            s.position.iter().all(|v| v.is_finite()),
                            "NaN written at step {step}"
                        );
                    }
                }
                last_good = snapshot(&cloud);
                t_good = cloud.time();
            }
            Err(e) => {
                reported = Some(e);
                break;
            }
        }
    }
    let err = reported.expect("an unstable step was not detected");
    println!("reported: {err}");
    assert!(matches!(
        err,
        Error::Unstable { fiber: 0, .. } | Error::NonFinite { fiber: 0, .. }
    ));
    // The failed call changed nothing: the state is the one after the last good call.
    assert_eq!(cloud.time(), t_good);
    assert_eq!(snapshot(&cloud), last_good);
}

#[test]
fn a_failed_step_leaves_every_fibre_as_it_was() {
    // Regression: a failure in one fibre rolled other fibres back by one extra step. The
    // explicit scheme: its bending limit makes the stiff fibre need too many sub-steps.
    let mut p = with_bending(CloudParams::paper(), Bending::Explicit);
    p.substepping.max_substeps = 1000;
    let mut cloud = Cloud::new(p).unwrap();
    cloud
        .add_fiber(&FiberSpec::straight(2, 1e-3, 1e-5))
        .unwrap();
    let flow = AnalyticFlow::Shear { shear_rate: 1.0 };
    cloud.step(1e-3, &flow).unwrap();
    // A stiff fibre added later cannot take a long step within 1000 sub-steps.
    cloud.add_fiber(&stiff_spec()).unwrap();
    let soft_before = cloud.segments(0).unwrap().to_vec();
    let err = cloud.step(1e-2, &flow).unwrap_err();
    assert!(
        matches!(err, Error::TooManySubsteps { fiber: 1, .. }),
        "{err}"
    );
    assert_eq!(cloud.segments(0).unwrap(), &soft_before[..]);
}

#[test]
fn derived_limits_scale_as_the_theory_says() {
    // Without inertia the limit is 2 zeta / k_eff, k_eff = 4 k_b in the interior of a uniform
    // chain: inversely proportional to the modulus.
    let mut p = with_bending(CloudParams::paper(), Bending::Explicit);
    p.physics.inertia = false;
    p.physics.implicit_twisting = false;
    let mut a = FiberSpec::straight(10, 1e-3, 1e-5);
    a.youngs_modulus = 1e9;
    let mut b = a.clone();
    b.youngs_modulus = 4e9;
    let la = single(p, &a).time_step_limits(0).unwrap();
    let lb = single(p, &b).time_step_limits(0).unwrap();
    assert!((la.bending / lb.bending - 4.0).abs() < 1e-12);
    assert!((la.twisting / lb.twisting - 4.0).abs() < 1e-12);
    // Uniform chain: bending limit = zeta / (2 k_b) with zeta = pi eta l^3 Y^C, k_b = E I / l.
    let l = 1e-4;
    let c = SpheroidCoefficients::for_cylinder(l / 1e-5);
    let zeta = std::f64::consts::PI * l.powi(3) * c.yc;
    let k_b = 1e9 * std::f64::consts::PI * 1e-20 / 64.0 / l;
    let expected = zeta / (2.0 * k_b);
    assert!(
        (la.bending / expected - 1.0).abs() < 1e-12,
        "{} vs {expected}",
        la.bending
    );
    // Implicit bending: no bending limit, the explicit one still reported beside it.
    let li = single(with_bending(p, Bending::Implicit), &a)
        .time_step_limits(0)
        .unwrap();
    assert_eq!(li.bending, f64::INFINITY);
    assert_eq!(li.explicit_bending, la.bending);
    assert_eq!(li.twisting, la.twisting);
}

/// A fibre whose segments are turned about their axes relaxes its twist in a fluid at rest.
fn twisted_relaxation(implicit: bool, bending: Bending, dt: f64, t_end: f64) -> Vec<SegmentState> {
    let mut p = with_bending(CloudParams::paper(), bending);
    p.physics.implicit_twisting = implicit;
    p.physics.inertia = false;
    let mut spec = FiberSpec::straight(6, 1.2e-3, 2e-5);
    spec.youngs_modulus = 1e8;
    spec.shape = EquilibriumShape::Arc { radius: 3e-3 };
    let mut cloud = single(p, &spec);
    let mut states = cloud.segments(0).unwrap().to_vec();
    for (i, s) in states.iter_mut().enumerate() {
        let z = s.axis();
        let turn = nalgebra::Rotation3::from_axis_angle(
            &nalgebra::Unit::new_normalize(z),
            if i % 2 == 0 { 0.05 } else { -0.05 },
        );
        s.frame = turn.into_inner() * s.frame;
    }
    cloud.restore_fiber(0, &states).unwrap();
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let steps = (t_end / dt).round() as usize;
    let initial = cloud.diagnostics(0).unwrap().max_twist_angle;
    assert!(initial > 0.09);
    for _ in 0..steps {
        cloud.step(dt, &flow).unwrap();
    }
    cloud.segments(0).unwrap().to_vec()
}

#[test]
fn implicit_twist_relaxes_like_the_explicit_one_at_far_larger_steps() {
    let mut p = with_bending(CloudParams::paper(), Bending::Explicit);
    p.physics.inertia = false;
    p.physics.implicit_twisting = false;
    let mut spec = FiberSpec::straight(6, 1.2e-3, 2e-5);
    spec.youngs_modulus = 1e8;
    let limits = single(p, &spec).time_step_limits(0).unwrap();
    assert!(limits.twisting < limits.bending);
    // The twist relaxes on the scale of the explicit limit: compare mid-way and at the end.
    println!("limits: {limits:?}");
    for t_end in [40.0 * limits.twisting, 400.0 * limits.twisting] {
        let explicit = twisted_relaxation(false, Bending::Explicit, 0.2 * limits.twisting, t_end);
        // Implicit: twice the explicit twisting limit and more, within the bending limit.
        let dt = (t_end / 20.0).min(0.5 * limits.bending);
        println!(
            "implicit step {:.1} x the explicit twisting limit",
            dt / limits.twisting
        );
        assert!(dt >= 2.0 * limits.twisting);
        // With implicit bending too, the same step (the twist is solved in the bending system).
        for bending in SCHEMES {
            let implicit = twisted_relaxation(true, bending, dt, t_end);
            let mut worst = 0.0f64;
            for (a, b) in explicit.iter().zip(&implicit) {
                worst = worst.max((a.frame - b.frame).abs().max());
            }
            println!(
                "{bending:?} bending, t = {t_end:.2e} s: largest frame difference {worst:.2e}"
            );
            // First-order schemes at different steps: agreement to a few per cent of the
            // 0.05 rad initial twist mid-way, and to round-off once relaxed.
            assert!(
                worst < 5e-3,
                "implicit and explicit twist differ by {worst}"
            );
        }
    }
}

#[test]
fn long_soft_segments_in_compression_are_sub_stepped_by_the_flow() {
    for bending in SCHEMES {
        long_soft_segments_in_compression(bending);
    }
}

fn long_soft_segments_in_compression(bending: Bending) {
    // Regression: with l/d = 1000 the elastic limit is seconds, and a step at that limit turned
    // the buckling fibre by radians per sub-step (reported as unstable). The flow-strain limit
    // keeps |L| h <= 0.1.
    let mut p = with_bending(CloudParams::paper(), bending);
    p.fluid.viscosity = 1e-3;
    let d = 1e-5;
    let mut spec = FiberSpec::straight(20, 20.0 * 1000.0 * d, d);
    spec.youngs_modulus = 1e9;
    spec.direction = Vec3::new(1.0, -1.0, 0.0); // the compressional quadrant of the shear
    let mut rng = Rng::new(2013);
    spec.shape = EquilibriumShape::JointAngles(
        (0..19)
            .map(|_| (rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3)))
            .collect(),
    );
    let mut cloud = single(p, &spec);
    let elastic = cloud.time_step_limits(0).unwrap().binding();
    let g = 10.0;
    let flow = AnalyticFlow::Shear { shear_rate: g };
    let dt = 0.2 / g; // two strain units per requested step... at most 0.1 per sub-step
    assert!(
        dt < elastic,
        "the elastic limit {elastic} must not bind here"
    );
    for _ in 0..20 {
        let r = cloud.step(dt, &flow).unwrap();
        assert!(r.max_substeps >= 2);
    }
    let d = cloud.diagnostics(0).unwrap();
    assert!(d.length_error < 1e-12);
    assert!(cloud
        .segments(0)
        .unwrap()
        .iter()
        .all(|s| s.position.iter().all(|v| v.is_finite())));
}

#[test]
fn a_perturbed_long_thread_takes_steps_far_beyond_the_bending_limit() {
    for bending in SCHEMES {
        a_perturbed_long_thread(bending);
    }
}

fn a_perturbed_long_thread(bending: Bending) {
    // A 20 cm thread (l/d = 1000), every segment turned by a small random rotation, in shear
    // at requested steps of 10 x its bending limit: the sub-stepping (elastic, flow-strain,
    // geometric and joint-turn limits) keeps it finite and closed.
    let mut p = with_bending(CloudParams::paper(), bending);
    p.fluid.viscosity = 1e-3;
    let d = 1e-5;
    let l = 1000.0 * d;
    let mut spec = FiberSpec::straight(20, 20.0 * l, d);
    spec.youngs_modulus = 1e9;
    spec.direction = Vec3::new(1.0, -1.0, 0.0);
    let mut cloud = single(p, &spec);
    let mut rng = Rng::new(2013);
    let mut states = cloud.segments(0).unwrap().to_vec();
    for s in states.iter_mut() {
        let phi = Vec3::new(
            rng.uniform(-1e-3, 1e-3),
            rng.uniform(-1e-3, 1e-3),
            rng.uniform(-1e-3, 1e-3),
        );
        let turn = nalgebra::Rotation3::new(phi).into_inner();
        s.frame = turn * s.frame;
    }
    // Close the chain again from segment 0.
    for i in 1..states.len() {
        let prev = states[i - 1];
        states[i].position = prev.position + prev.axis() * (0.5 * l) + states[i].axis() * (0.5 * l);
    }
    cloud.restore_fiber(0, &states).unwrap();
    let flow = AnalyticFlow::Shear { shear_rate: 10.0 };
    let dt = 10.0 * cloud.time_step_limits(0).unwrap().explicit_bending;
    let mut most_bent = 0.0f64;
    for _ in 0..3 {
        cloud.step(dt, &flow).unwrap();
        let diag = cloud.diagnostics(0).unwrap();
        assert!(diag.length_error < 1e-12);
        most_bent = most_bent.max(diag.max_bend_angle);
    }
    println!("{bending:?} bending: largest bend at the step ends {most_bent:.3e}");
}
