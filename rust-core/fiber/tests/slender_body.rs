//! Slender-body hydrodynamics: answers that do not change with the number of segments.
//! Orbit period against Jeffery + Cox of the whole fibre, settling speeds against Cox's
//! slender-cylinder drag, and the relaxation of a bent fibre against the first free-free mode.

mod common;

use common::{jeffery_period, measure_period};
use fiberfoam_core::{
    cox_equivalent_aspect_ratio, cylinder_drag_per_length, AnalyticFlow, Cloud, CloudParams,
    EquilibriumShape, FiberSpec, Hydrodynamics, Physics, Vec3,
};
use std::f64::consts::PI;

/// The paper's rigid fibre: L = 1.4 mm, d = 7.8 um (r_f = 179.5), E = 2 GPa.
const L: f64 = 1.4e-3;
const D: f64 = 7.8e-6;
const SHEAR: f64 = 4.69;

fn slender(inertia: bool) -> CloudParams {
    CloudParams {
        physics: Physics {
            hydrodynamics: Hydrodynamics::SlenderBody,
            inertia,
            twisting: false,
            ..Physics::default()
        },
        ..CloudParams::default()
    }
}

fn single(params: CloudParams, spec: &FiberSpec) -> Cloud {
    let mut c = Cloud::new(params).unwrap();
    c.add_fiber(spec).unwrap();
    c
}

/// Period of a straight rigid fibre in shear, started slightly off the flow direction.
fn rigid_period(n: usize, dt: f64) -> f64 {
    let mut spec = FiberSpec::straight(n, L, D);
    spec.direction = Vec3::new(1.0, 0.02, 0.0);
    let mut cloud = single(slender(true), &spec);
    let expected = jeffery_period(cox_equivalent_aspect_ratio(L / D), SHEAR);
    measure_period(&mut cloud, SHEAR, dt, 1.5 * expected).expect("no full turn")
}

#[test]
fn rigid_period_is_jeffery_cox_of_the_whole_fibre_for_any_n() {
    let expected = jeffery_period(cox_equivalent_aspect_ratio(L / D), SHEAR);
    for n in [1, 2, 5, 10, 20, 40, 60] {
        let t = rigid_period(n, 0.02);
        let ratio = t / expected;
        println!("N = {n:>2}: period {t:.4} s, Jeffery + Cox {expected:.4} s, ratio {ratio:.6}");
        // 1 %: the tolerance; the time-step error at this step is about 1e-5.
        assert!((ratio - 1.0).abs() < 0.01, "N = {n}: ratio {ratio}");
    }
}

/// Settling speed of a rigid straight fibre along `direction` under gravity along -y.
fn settling_speed(n: usize, direction: Vec3) -> f64 {
    let mut p = slender(false);
    p.fluid.viscosity = 1e-3;
    p.physics.gravity = Some(Vec3::new(0.0, -9.81, 0.0));
    let mut spec = FiberSpec::straight(n, L, D);
    spec.direction = direction;
    let mut cloud = single(p, &spec);
    let before = cloud.diagnostics(0).unwrap();
    let centre = |c: &Cloud| {
        let s = c.segments(0).unwrap();
        s.iter().map(|x| x.position).sum::<Vec3>() / s.len() as f64
    };
    let x0 = centre(&cloud);
    // Overdamped: the fibre settles at its terminal speed from the first step.
    let dt = 1e-6;
    for _ in 0..10 {
        cloud
            .step(dt, &AnalyticFlow::Shear { shear_rate: 0.0 })
            .unwrap();
    }
    let after = cloud.diagnostics(0).unwrap();
    // A settling straight fibre neither turns nor bends.
    assert!((after.end_to_end - before.end_to_end).norm() < 1e-9 * L);
    -(centre(&cloud) - x0).y / (10.0 * dt)
}

#[test]
fn settling_speed_is_the_slender_cylinders_for_any_n() {
    // Cox (1970): drag per length 4 pi eta / (ln 2r + 0.193) across, 2 pi eta / (ln 2r - 0.807)
    // along a cylinder of aspect ratio r = L/d; weight less buoyancy (rho_f - rho) V g.
    let (perp, axial) = cylinder_drag_per_length(1e-3, L / D);
    let weight = (1380.0 - 1000.0) * PI * 0.25 * D * D * L * 9.81;
    for (what, dir, zeta) in [("broadside", Vec3::x(), perp), ("end-on", Vec3::y(), axial)] {
        let theory = weight / (zeta * L);
        let speeds: Vec<f64> = [5, 10, 20, 40]
            .iter()
            .map(|&n| settling_speed(n, dir))
            .collect();
        println!("{what}: slender-body theory {theory:.6e} m/s, N = 5, 10, 20, 40: {speeds:?}");
        for (n, s) in [5, 10, 20, 40].iter().zip(&speeds) {
            assert!(
                (s / speeds[0] - 1.0).abs() < 0.01,
                "{what}, N = {n}: {s} vs {}",
                speeds[0]
            );
            assert!(
                (s / theory - 1.0).abs() < 0.05,
                "{what}, N = {n}: {s} vs theory {theory}"
            );
        }
    }
}

/// Decay rate (1/s) of the slowest bending mode of a free fibre started as a shallow arc, with
/// a straight rest shape, in still fluid: from the angle between its end segments.
fn bending_decay_rate(n: usize, tau: f64) -> f64 {
    let mut spec = FiberSpec::straight(n, L, D);
    spec.initial_shape = Some(EquilibriumShape::Arc { radius: 20.0 * L });
    let mut cloud = single(slender(false), &spec);
    let turning = |c: &Cloud| {
        let s = c.segments(0).unwrap();
        s[0].axis().cross(&s[s.len() - 1].axis()).norm()
    };
    assert!((turning(&cloud) - (1.0 - 1.0 / n as f64) / 20.0).abs() < 1e-3);
    let still = AnalyticFlow::Shear { shear_rate: 0.0 };
    // The higher symmetric modes decay 29 times faster: gone by t = 0.3 tau (e^-8.8).
    let steps = 100;
    let dt = tau / steps as f64;
    let mut samples = Vec::new();
    for k in 1..=steps + steps / 2 {
        cloud.step(dt, &still).unwrap();
        let t = k as f64 * dt;
        if t >= 0.3 * tau - 1e-12 {
            samples.push((t, turning(&cloud).ln()));
        }
    }
    // Least-squares slope of ln(angle) against t.
    let m = samples.len() as f64;
    let (st, sy) = samples
        .iter()
        .fold((0.0, 0.0), |a, (t, y)| (a.0 + t, a.1 + y));
    let (tm, ym) = (st / m, sy / m);
    let (num, den) = samples.iter().fold((0.0, 0.0), |a, (t, y)| {
        (a.0 + (t - tm) * (y - ym), a.1 + (t - tm) * (t - tm))
    });
    -num / den
}

#[test]
fn bending_relaxation_is_the_free_free_mode_for_any_n() {
    let (perp, _) = cylinder_drag_per_length(1.0, L / D);
    let ei = 2e9 * PI * D.powi(4) / 64.0;
    // First free-free mode: cos(bL) cosh(bL) = 1, (bL)^4 = 500.564.
    let theory = 500.564 * ei / (perp * L.powi(4));
    let rates: Vec<f64> = [10, 20, 40]
        .iter()
        .map(|&n| bending_decay_rate(n, 1.0 / theory))
        .collect();
    println!(
        "slowest bending mode: theory {theory:.4} 1/s, N = 10, 20, 40: {rates:.4?} (ratios {:.4?})",
        rates.iter().map(|r| r / theory).collect::<Vec<_>>()
    );
    for (n, r) in [10, 20, 40].iter().zip(&rates) {
        assert!(
            (r / rates[2] - 1.0).abs() < 0.02,
            "N = {n}: {r} vs {}",
            rates[2]
        );
        assert!(
            (r / theory - 1.0).abs() < 0.02,
            "N = {n}: {r} vs theory {theory}"
        );
    }
}

#[test]
fn a_thick_body_is_refused_with_slender_body_and_accepted_with_segments() {
    // L/d = 4: not slender.
    let spec = FiberSpec::straight(1, 4e-5, 1e-5);
    let err = Cloud::new(slender(true))
        .unwrap()
        .add_fiber(&spec)
        .unwrap_err()
        .to_string();
    assert!(err.contains("L/d >= 5"), "{err}");
    assert!(err.contains("segments"), "{err}");
    Cloud::new(CloudParams::paper())
        .unwrap()
        .add_fiber(&spec)
        .unwrap();
}

#[test]
fn the_initial_shape_is_separate_from_the_rest_shape() {
    // Started bent with a straight rest shape: bent now, and straighter after a while.
    let mut spec = FiberSpec::straight(10, L, D);
    spec.initial_shape = Some(EquilibriumShape::Arc { radius: 5.0 * L });
    let mut cloud = single(slender(false), &spec);
    let bend0 = cloud.diagnostics(0).unwrap().max_bend_angle;
    assert!((bend0 - 0.1 / 5.0).abs() < 1e-3 * bend0, "bend {bend0}");
    // 0.1 s is 2.3 relaxation times of the slowest mode (43.7 ms).
    cloud
        .step(0.1, &AnalyticFlow::Shear { shear_rate: 0.0 })
        .unwrap();
    let bend1 = cloud.diagnostics(0).unwrap().max_bend_angle;
    assert!(bend1 < 0.5 * bend0, "{bend1} vs {bend0}");
    // Given as the rest shape too, it starts at rest (no bend away from its equilibrium) and
    // stays so.
    spec.shape = EquilibriumShape::Arc { radius: 5.0 * L };
    let mut cloud = single(slender(false), &spec);
    assert!(cloud.diagnostics(0).unwrap().max_bend_angle < 1e-12);
    cloud
        .step(0.1, &AnalyticFlow::Shear { shear_rate: 0.0 })
        .unwrap();
    assert!(cloud.diagnostics(0).unwrap().max_bend_angle < 1e-9);
}
