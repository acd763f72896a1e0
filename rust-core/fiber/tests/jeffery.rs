//! A rigid straight segment (or fibre) in simple shear turns in Jeffery orbits.

mod common;
use common::*;
use fiberfoam_core::*;

#[test]
fn single_segment_period_matches_jeffery_with_cox_ratio() {
    let (l, d) = (1e-4, 1e-5);
    let r_e = cox_equivalent_aspect_ratio(l / d);
    let g = 1.0;
    let expected = jeffery_period(r_e, g);
    for tilt in [0.0f64, 0.6] {
        let mut spec = FiberSpec::straight(1, l, d);
        // Start in the flow-gradient plane, 0.3 rad from the flow (and tilted out of it).
        spec.direction = Vec3::new(0.3f64.cos(), 0.3f64.sin(), tilt);
        let mut cloud = single(CloudParams::paper(), &spec);
        let t = measure_period(&mut cloud, g, 2e-3, 3.0 * expected).expect("no full turn");
        let err = (t - expected).abs() / expected;
        println!("tilt {tilt}: period {t:.5} s, Jeffery {expected:.5} s, error {err:.2e}");
        assert!(err < 5e-3, "period error {err} above 0.5 %");
    }
}

/// Jeffery's angle from the flow direction, in the flow-gradient plane, starting aligned.
fn jeffery_angle(r: f64, g: f64, t: f64) -> f64 {
    let a = g * r * t / (r * r + 1.0);
    // Unwrapped: atan of -(1/r) tan(a), continued through the flips.
    let k = ((a / std::f64::consts::PI) + 0.5).floor();
    -((a.tan() / r).atan()) - k * std::f64::consts::PI
}

fn angle_error_at(dt: f64, t_end: f64) -> f64 {
    let (l, d, g) = (1e-4, 1e-5, 1.0);
    let r = cox_equivalent_aspect_ratio(l / d);
    let mut cloud = single(CloudParams::paper(), &FiberSpec::straight(1, l, d));
    let flow = AnalyticFlow::Shear { shear_rate: g };
    let steps = (t_end / dt).round() as usize;
    for _ in 0..steps {
        cloud.step(dt, &flow).unwrap();
    }
    let e = cloud.diagnostics(0).unwrap().end_to_end;
    let angle = e.y.atan2(e.x);
    let exact = jeffery_angle(r, g, steps as f64 * dt);
    // Compare modulo pi (the orientation is a director).
    let mut diff = (angle - exact) % std::f64::consts::PI;
    if diff > std::f64::consts::FRAC_PI_2 {
        diff -= std::f64::consts::PI;
    } else if diff < -std::f64::consts::FRAC_PI_2 {
        diff += std::f64::consts::PI;
    }
    diff.abs()
}

#[test]
fn orientation_error_falls_at_first_order_in_the_time_step() {
    // Mid-flip, where the angular velocity is largest: t = T/4 (angle about -pi/2).
    let r = cox_equivalent_aspect_ratio(10.0);
    let t_end = jeffery_period(r, 1.0) / 4.0;
    let errors: Vec<f64> = [0.04, 0.02, 0.01, 0.005]
        .iter()
        .map(|&dt| angle_error_at(dt, t_end))
        .collect();
    println!("errors {errors:?}");
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        println!("observed order {order:.3}");
        assert!((0.8..1.25).contains(&order), "order {order} is not 1");
    }
    // And the constant: the angle error stays below 2.5 gamma_dot dt at a quarter period.
    for (e, dt) in errors.iter().zip([0.04, 0.02, 0.01, 0.005]) {
        assert!(*e < 2.5 * dt, "error {e} at dt {dt}");
    }
}

#[test]
fn rigid_fibre_of_segments_orbits_slower_than_jeffery() {
    // The paper's rigid fibre (L/d = 180) as 5 segments: a chain of Cox spheroids orbits
    // slower than Jeffery + Cox for the whole fibre (the paper reports about 20 % for its
    // discretisation). This pins the direction and size of the model's departure.
    let (l, d, g) = (1.4e-3, 7.8e-6, 4.69);
    let mut p = CloudParams::paper();
    p.physics.twisting = false;
    let mut spec = FiberSpec::straight(5, l, d);
    spec.direction = Vec3::new(1.0, 0.02, 0.0);
    let mut cloud = single(p, &spec);
    let expected = jeffery_period(cox_equivalent_aspect_ratio(l / d), g);
    let t = measure_period(&mut cloud, g, 0.01, 2.0 * expected).expect("no full turn");
    let ratio = t / expected;
    println!("5 segments: period {t:.2} s, Jeffery + Cox {expected:.2} s, ratio {ratio:.4}");
    assert!((1.03..1.12).contains(&ratio), "ratio {ratio}");
}
