//! Every option at once, at random extreme parameters: a step either succeeds with a finite,
//! closed chain, or fails with an error that leaves the fibre as it was. Never a panic, never a
//! non-finite number, never a step that runs without bound.

mod common;
use common::*;
use fiberfoam_core::*;

/// Log-uniform in [lo, hi).
fn log_uniform(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    rng.uniform(lo.ln(), hi.ln()).exp()
}

fn chance(rng: &mut Rng, p: f64) -> bool {
    rng.uniform(0.0, 1.0) < p
}

/// A random scene: the options drawn independently, the parameters log-uniform over many
/// decades (segment l/d 1.2 to 3000, E 1e3 to 1e13 Pa, viscosity 1e-5 to 10 Pa s, gradient
/// norm 1e-3 to 1e4 1/s, dt from 1e-7 to 1 strain units). `max_substeps` is 2000 so that a
/// case the limits make expensive ends as `TooManySubsteps` instead of taking minutes.
fn random_case(rng: &mut Rng) -> (CloudParams, FiberSpec, AnalyticFlow, f64) {
    let mut p = CloudParams::default();
    p.physics.hydrodynamics = if chance(rng, 0.5) {
        Hydrodynamics::Segments
    } else {
        Hydrodynamics::SlenderBody
    };
    p.physics.inertia = chance(rng, 0.7);
    p.physics.inertial_drag = [InertialDrag::Off, InertialDrag::On, InertialDrag::Auto]
        [(rng.uniform(0.0, 3.0) as usize).min(2)];
    p.physics.twisting = chance(rng, 0.7);
    p.physics.implicit_twisting = chance(rng, 0.7);
    p.physics.bending = if chance(rng, 0.7) {
        Bending::Implicit
    } else {
        Bending::Explicit
    };
    if chance(rng, 0.3) {
        p.physics.gravity = Some(rng.unit_vector() * log_uniform(rng, 0.1, 1000.0));
    }
    p.substepping.time_integration = if chance(rng, 0.7) {
        TimeIntegration::Euler
    } else {
        TimeIntegration::Extrapolated
    };
    p.substepping.max_substeps = 2000;
    p.fluid.viscosity = log_uniform(rng, 1e-5, 10.0);
    p.fluid.density = log_uniform(rng, 1.0, 3000.0);

    let n = if chance(rng, 0.2) {
        1 + rng.uniform(0.0, 3.0) as usize
    } else {
        (log_uniform(rng, 1.0, 40.0) as usize).max(1)
    };
    let length = log_uniform(rng, 1e-5, 1e-1);
    let segment_aspect = log_uniform(rng, 1.2, 3000.0);
    let mut spec = FiberSpec::straight(n, length, length / (segment_aspect * n as f64));
    spec.density = log_uniform(rng, 10.0, 20000.0);
    spec.youngs_modulus = log_uniform(rng, 1e3, 1e13);
    spec.direction = rng.unit_vector();
    spec.shape = match rng.uniform(0.0, 3.0) as usize {
        0 => EquilibriumShape::Straight,
        1 => EquilibriumShape::Arc {
            radius: length * log_uniform(rng, 0.2, 1000.0),
        },
        _ => EquilibriumShape::JointAngles(
            (0..n - 1)
                .map(|_| (rng.uniform(-1.0, 1.0), rng.uniform(-1.5, 1.5)))
                .collect(),
        ),
    };
    if chance(rng, 0.3) {
        spec.initial_shape = Some(EquilibriumShape::Arc {
            radius: length * log_uniform(rng, 0.2, 10.0),
        });
    }
    spec.constraint = match rng.uniform(0.0, 4.0) as usize {
        0 | 1 => Constraint::Free,
        2 => Constraint::Clamped {
            segment: (rng.uniform(0.0, n as f64) as usize).min(n - 1),
        },
        _ if chance(rng, 0.5) => Constraint::PinnedStart,
        _ => Constraint::PinnedEnd,
    };

    // A traceless linear flow of random direction and strength, with a uniform part.
    let rate = log_uniform(rng, 1e-3, 1e4);
    let mut gradient = Mat3::zeros();
    for g in gradient.iter_mut() {
        *g = rng.uniform(-1.0, 1.0) * rate;
    }
    let trace = gradient.trace() / 3.0;
    for k in 0..3 {
        gradient[(k, k)] -= trace;
    }
    let velocity = rng.unit_vector() * log_uniform(rng, 1e-6, 10.0);
    let flow = AnalyticFlow::Linear { velocity, gradient };
    let dt = log_uniform(rng, 1e-7, 1.0) / rate;
    (p, spec, flow, dt)
}

#[test]
fn random_extreme_scenes_step_or_fail_cleanly() {
    let mut rng = Rng::new(20261220);
    let (mut stepped, mut failed, mut rejected) = (0, 0, 0);
    for case in 0..1000 {
        let (params, spec, flow, dt) = random_case(&mut rng);
        let label = format!(
            "case {case}: N {}, L {:.2e} m, d {:.2e} m, E {:.2e} Pa, eta {:.2e} Pa s, dt {dt:.2e} \
             s, {:?}, {:?}, {:?}",
            spec.segments,
            spec.length,
            spec.diameter,
            spec.youngs_modulus,
            params.fluid.viscosity,
            params.physics.bending,
            params.physics.hydrodynamics,
            spec.constraint
        );
        let mut cloud = Cloud::new(params).unwrap();
        if cloud.add_fiber(&spec).is_err() {
            // A fibre whose derived quantities are out of range is refused (bad_input.rs).
            rejected += 1;
            continue;
        }
        for _ in 0..5 {
            let before = cloud.segments(0).unwrap().to_vec();
            let time = cloud.time();
            match cloud.step(dt, &flow) {
                Ok(_) => {
                    assert!(state_is_finite(&cloud), "{label}: non-finite state");
                    let d = cloud.diagnostics(0).unwrap();
                    assert!(
                        d.length_error < 1e-8,
                        "{label}: length {:e}",
                        d.length_error
                    );
                    assert!(
                        d.max_bend_angle.is_finite() && d.max_twist_angle.is_finite(),
                        "{label}: non-finite diagnostics"
                    );
                }
                Err(e) => {
                    // A fibre that was accepted fails a step only as the step's own failures.
                    assert!(
                        matches!(
                            e,
                            Error::TooManySubsteps { .. }
                                | Error::Unstable { .. }
                                | Error::NonFinite { .. }
                                | Error::Runaway { .. }
                        ),
                        "{label}: {e}"
                    );
                    assert_eq!(cloud.segments(0).unwrap(), &before[..], "{label}: {e}");
                    assert_eq!(cloud.time(), time, "{label}: {e}");
                    failed += 1;
                    break;
                }
            }
            stepped += 1;
        }
    }
    println!("{stepped} steps taken, {failed} cases failed cleanly, {rejected} fibres refused");
    // The draw covers both outcomes.
    assert!(
        stepped > 2000 && failed > 0,
        "{stepped} steps, {failed} failures"
    );
}
