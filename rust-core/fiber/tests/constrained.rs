//! Constrained fibres against classical mechanics: a physical pendulum and a cantilever.

mod common;
use common::*;
use fiberfoam_core::*;

#[test]
fn two_segment_pendulum_swings_with_the_physical_pendulum_period() {
    for bending in SCHEMES {
        pendulum_swings_with_the_physical_pendulum_period(bending);
    }
}

fn pendulum_swings_with_the_physical_pendulum_period(bending: Bending) {
    let (l, d, g) = (0.1, 1e-3, 9.81);
    let mut p = with_bending(CloudParams::paper(), bending);
    p.fluid.viscosity = 1e-9; // negligible drag
    p.fluid.density = 0.0; // no buoyancy
    p.physics.gravity = Some(Vec3::new(0.0, -g, 0.0));
    let mut spec = FiberSpec::straight(2, 2.0 * l, d);
    spec.direction = -Vec3::y();
    spec.bend_plane_normal = Some(Vec3::z());
    spec.youngs_modulus = 0.0; // a free hinge
    spec.shape = EquilibriumShape::JointAngles(vec![(0.0, 0.05)]);
    spec.constraint = Constraint::Clamped { segment: 0 };
    let mut cloud = single(p, &spec);
    // Segment 1 starts 0.05 rad off the vertical below the hinge; the chord direction is
    // imposed, so measure the swing angle of segment 1 itself.
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let swing = |c: &Cloud| {
        let z = c.segments(0).unwrap()[1].axis();
        z.x.atan2(-z.y)
    };
    let a0 = swing(&cloud);
    let dt = 1e-4;
    let mut t = 0.0;
    let mut prev = a0;
    let mut crossings = Vec::new();
    while crossings.len() < 5 && t < 5.0 {
        cloud.step(dt, &flow).unwrap();
        t += dt;
        let a = swing(&cloud);
        if (a > 0.0) != (prev > 0.0) {
            crossings.push(t - dt + dt * prev.abs() / (prev.abs() + a.abs()));
        }
        prev = a;
    }
    assert!(
        crossings.len() == 5,
        "the pendulum did not swing: {crossings:?}"
    );
    // Four half periods between the first and the fifth crossing.
    let period = (crossings[4] - crossings[0]) / 2.0;
    let expected = std::f64::consts::TAU * (2.0 * l / (3.0 * g)).sqrt();
    let err = (period - expected).abs() / expected;
    println!("{bending:?} bending: pendulum period {period:.5} s, expected {expected:.5} s, error {err:.2e}, amplitude {a0:.3} rad");
    assert!(err < 0.01, "pendulum period error {err}");
    // The hinge stays closed and the clamped segment stays put.
    assert!(cloud.diagnostics(0).unwrap().length_error < 1e-12);
    assert_eq!(cloud.segments(0).unwrap()[0].velocity, Vec3::zeros());
}

#[test]
fn cantilever_in_a_slow_cross_flow_deflects_as_euler_bernoulli() {
    for bending in SCHEMES {
        cantilever_tip(bending, 20, 8.0, 1e-3);
    }
}

#[test]
fn cantilever_steady_deflection_is_the_same_under_both_schemes() {
    // Relaxed for 20 times the slowest bending time, so that the remaining transient, e^-20,
    // is below the comparison's 1e-6 (10 free segments keep the explicit run short).
    let tips: Vec<f64> = SCHEMES
        .iter()
        .map(|&b| cantilever_tip(b, 10, 20.0, 1e-8))
        .collect();
    // The steady state (w = 0) solves the same equations under both schemes.
    let diff = (tips[1] - tips[0]).abs() / tips[0].abs();
    println!(
        "cantilever tip: explicit {:.9e} m, implicit {:.9e} m, relative difference {diff:.1e}",
        tips[0], tips[1]
    );
    assert!(
        diff < 1e-6,
        "implicit and explicit steady deflections differ by {diff:e}"
    );
}

/// The tip deflection of a cantilever of `free` segments after `relax_times` times its
/// slowest bending time, steady to `steady` (relative change over a tenth more).
fn cantilever_tip(bending: Bending, free: usize, relax_times: f64, steady: f64) -> f64 {
    {
        let (l, d, young, eta, u) = (1e-4, 1e-5, 1e9, 1.0, 1e-7);
        let mut p = with_bending(CloudParams::paper(), bending);
        p.fluid.viscosity = eta;
        p.physics.twisting = false;
        // The relaxation takes ~N^4 explicit bending steps: use most of the stable step.
        p.substepping.safety = 0.9;
        let mut spec = FiberSpec::straight(free + 1, l * (free + 1) as f64, d);
        spec.youngs_modulus = young;
        spec.constraint = Constraint::Clamped { segment: 0 };
        let mut cloud = single(p, &spec);
        let flow = AnalyticFlow::Uniform {
            velocity: Vec3::new(0.0, u, 0.0),
        };
        let big_l = l * free as f64;
        // The same requested step for both schemes (the implicit one takes it in one sub-step).
        let dt = 200.0 * cloud.time_step_limits(0).unwrap().explicit_bending;
        let coeffs = SpheroidCoefficients::for_cylinder(l / d);
        let drag_per_length = 3.0 * std::f64::consts::PI * eta * coeffs.ya * u;
        let ei = young * std::f64::consts::PI * d.powi(4) / 64.0;
        let expected = drag_per_length * big_l.powi(4) / (8.0 * ei);
        // Relax towards the steady state (the slowest bending time: first cantilever mode).
        let relax =
            3.0 * std::f64::consts::PI * eta * coeffs.ya * big_l.powi(4) / (1.875f64.powi(4) * ei);
        let steps = (relax_times * relax / dt).ceil() as usize;
        let tip = |c: &Cloud| {
            let s = c.segments(0).unwrap();
            let last = s.last().unwrap();
            (last.position + last.axis() * (0.5 * l)).y
        };
        for _ in 0..steps {
            cloud.step(dt, &flow).unwrap();
        }
        let t1 = tip(&cloud);
        for _ in 0..steps / 10 {
            cloud.step(dt, &flow).unwrap();
        }
        let t2 = tip(&cloud);
        assert!(
            (t2 - t1).abs() < steady * t2.abs(),
            "not steady: {t1:e} -> {t2:e}"
        );
        let err = (t2 - expected).abs() / expected;
        println!("{bending:?} bending: cantilever {free} free segments: tip {t2:.5e} m, Euler-Bernoulli {expected:.5e} m, error {err:.2e}, deflection/L {:.1e}", t2 / big_l);
        assert!(err < 0.05, "tip deflection error {err}");
        t2
    }
}

#[test]
fn pendulum_with_long_steps_stays_solvable() {
    for bending in SCHEMES {
        pendulum_with_long_steps(bending);
    }
}

fn pendulum_with_long_steps(bending: Bending) {
    // Regression: the gyroscopic term applied to the new angular velocity made the rotational
    // matrix singular at |w| h = sqrt(I_a / I_p) (here dt = 0.0259 s failed at step 4).
    let (l, d, g) = (0.1, 1e-3, 9.81);
    let mut p = with_bending(CloudParams::paper(), bending);
    p.fluid.viscosity = 1e-9;
    p.fluid.density = 0.0;
    p.physics.gravity = Some(Vec3::new(0.0, -g, 0.0));
    let mut spec = FiberSpec::straight(2, 2.0 * l, d);
    spec.direction = -Vec3::y();
    spec.bend_plane_normal = Some(Vec3::z());
    spec.youngs_modulus = 0.0;
    spec.shape = EquilibriumShape::JointAngles(vec![(0.0, 0.1)]);
    spec.constraint = Constraint::Clamped { segment: 0 };
    let mut cloud = single(p, &spec);
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    for _ in 0..100 {
        cloud.step(0.0259, &flow).unwrap();
    }
    assert!(cloud.diagnostics(0).unwrap().length_error < 1e-12);
}
