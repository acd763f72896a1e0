//! Constrained fibres against classical mechanics: a physical pendulum and a cantilever.

mod common;
use common::*;
use fiberfoam_core::*;

#[test]
fn two_segment_pendulum_swings_with_the_physical_pendulum_period() {
    let (l, d, g) = (0.1, 1e-3, 9.81);
    let mut p = CloudParams::paper();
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
    println!("pendulum period {period:.5} s, expected {expected:.5} s, error {err:.2e}, amplitude {a0:.3} rad");
    assert!(err < 0.01, "pendulum period error {err}");
    // The hinge stays closed and the clamped segment stays put.
    assert!(cloud.diagnostics(0).unwrap().length_error < 1e-12);
    assert_eq!(cloud.segments(0).unwrap()[0].velocity, Vec3::zeros());
}

#[test]
fn cantilever_in_a_slow_cross_flow_deflects_as_euler_bernoulli() {
    {
        let free = 20usize;
        let (l, d, young, eta, u) = (1e-4, 1e-5, 1e9, 1.0, 1e-7);
        let mut p = CloudParams::paper();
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
        let dt = 200.0 * cloud.time_step_limits(0).unwrap().binding();
        let coeffs = SpheroidCoefficients::for_cylinder(l / d);
        let drag_per_length = 3.0 * std::f64::consts::PI * eta * coeffs.ya * u;
        let ei = young * std::f64::consts::PI * d.powi(4) / 64.0;
        let expected = drag_per_length * big_l.powi(4) / (8.0 * ei);
        // Relax to steady state: 8 times the slowest bending time (first cantilever mode).
        let relax =
            3.0 * std::f64::consts::PI * eta * coeffs.ya * big_l.powi(4) / (1.875f64.powi(4) * ei);
        let steps = (8.0 * relax / dt).ceil() as usize;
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
            (t2 - t1).abs() < 1e-3 * t2.abs(),
            "not steady: {t1:e} -> {t2:e}"
        );
        let err = (t2 - expected).abs() / expected;
        println!("cantilever {free} free segments: tip {t2:.5e} m, Euler-Bernoulli {expected:.5e} m, error {err:.2e}, deflection/L {:.1e}", t2 / big_l);
        assert!(err < 0.05, "tip deflection error {err}");
    }
}

#[test]
fn pendulum_with_long_steps_stays_solvable() {
    // Regression: the gyroscopic term applied to the new angular velocity made the rotational
    // matrix singular at |w| h = sqrt(I_a / I_p) (here dt = 0.0259 s failed at step 4).
    let (l, d, g) = (0.1, 1e-3, 9.81);
    let mut p = CloudParams::paper();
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
