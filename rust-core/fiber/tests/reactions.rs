//! A load going in, a reaction coming out: the external loads on segments and the impulse each
//! segment gave the fluid, booked over the sub-steps a step took.

use fiberfoam_core::*;
use std::f64::consts::PI;

const ETA: f64 = 1.0;

fn uniform(velocity: Vec3) -> AnalyticFlow {
    AnalyticFlow::Uniform { velocity }
}

fn total_impulse(cloud: &Cloud, fiber: usize) -> Vec3 {
    cloud
        .reactions(fiber)
        .unwrap()
        .iter()
        .map(|r| r.impulse)
        .sum()
}

/// The momentum of a fibre's segments, kg m/s.
fn momentum(cloud: &Cloud, fiber: usize) -> Vec3 {
    let spec = cloud.spec(fiber).unwrap();
    let lengths = cloud.segment_lengths(fiber).unwrap();
    let diameters = cloud.segment_diameters(fiber).unwrap();
    cloud
        .segments(fiber)
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, s)| s.velocity * (spec.density * PI * 0.25 * diameters[i].powi(2) * lengths[i]))
        .sum()
}

/// A fibre pinned at its upstream end in a uniform stream along it comes to rest; then each
/// segment's booked impulse over a step is minus its drag times the step, `-c_a l u dt`, with
/// Cox's axial drag per length `c_a` of the whole fibre's L/d (slender body), and its booked
/// coefficient `c_a l dt` along the axis, both to 1e-9 relative (the fibre's velocities relax
/// in m/(c l), about 1e-7 s, far within the 0.2 s run; what is left is the solver's
/// regularisation, 1e-12).
#[test]
fn booked_impulse_at_steady_state_is_minus_the_drag_times_the_step() {
    let mut cloud = Cloud::new(CloudParams::default()).unwrap();
    cloud.book_reactions(true);
    let (length, diameter) = (1e-3, 1e-5);
    let mut spec = FiberSpec::straight(6, length, diameter);
    spec.constraint = Constraint::PinnedStart;
    cloud.add_fiber(&spec).unwrap();
    let u = Vec3::new(2e-3, 0.0, 0.0);
    let dt = 1e-3;
    for _ in 0..200 {
        cloud.step(dt, &uniform(u)).unwrap();
    }
    let (_, axial) = cylinder_drag_per_length(ETA, length / diameter);
    let l = length / 6.0;
    let expected = -u * (axial * l * dt);
    for (i, r) in cloud.reactions(0).unwrap().iter().enumerate() {
        let error = (r.impulse - expected).norm() / expected.norm();
        // At rest to round-off: the drag is that of the stream alone.
        assert!(
            error < 1e-9,
            "segment {i}: impulse {}, expected {expected}",
            r.impulse
        );
        let along = r.coefficient * Vec3::x();
        assert!((along.x - axial * l * dt).abs() < 1e-9 * axial * l * dt);
        assert!(along.y.abs() + along.z.abs() < 1e-9 * axial * l * dt);
    }
}

/// A free fibre at rest in fluid at rest under a constant external force on every segment,
/// across its axis and along it, reaches the speed at which the drag law balances the load,
/// `F / (c l)`, and then books the load as its impulse: what it pushes into the fluid. Both to
/// 1e-9 relative, as above.
#[test]
fn an_external_load_equals_the_drag_it_balances() {
    let (length, diameter, n) = (1e-3, 1e-5, 5);
    let (perp, axial) = cylinder_drag_per_length(ETA, length / diameter);
    let l = length / n as f64;
    for (force, drag_per_length) in [
        (Vec3::new(0.0, 3e-9, 0.0), perp),
        (Vec3::new(0.0, 0.0, 3e-9), axial),
    ] {
        let mut cloud = Cloud::new(CloudParams::default()).unwrap();
        cloud.book_reactions(true);
        let mut spec = FiberSpec::straight(n, length, diameter);
        spec.direction = Vec3::z();
        cloud.add_fiber(&spec).unwrap();
        let loads = vec![
            SegmentLoad {
                force,
                torque: Vec3::zeros(),
            };
            n
        ];
        cloud.set_external_loads(0, &loads).unwrap();
        let dt = 1e-3;
        for _ in 0..100 {
            cloud.step(dt, &uniform(Vec3::zeros())).unwrap();
        }
        let expected = force / (drag_per_length * l);
        for (i, s) in cloud.segments(0).unwrap().iter().enumerate() {
            let error = (s.velocity - expected).norm() / expected.norm();
            assert!(
                error < 1e-9,
                "{force}: segment {i} at {}, expected {expected}",
                s.velocity
            );
        }
        for r in cloud.reactions(0).unwrap() {
            let error = (r.impulse - force * dt).norm() / (force.norm() * dt);
            assert!(error < 1e-9, "{force}: impulse {}", r.impulse);
        }
    }
}

/// A step whose first sub-step is rejected (the flow, at rest in the step before, now shears
/// at |L| dt = 2, twenty times the strain a sub-step may take) books the sub-steps taken and
/// not the rejected one: the fibre's momentum balance over the step, change of momentum =
/// external loads minus the impulse given to the fluid (the connectivity forces cancel), holds
/// to 1e-9 of the impulse (measured: 1e-14), under both time integrations; a rejected sub-step
/// booked would break it by its whole share of the impulse. A step that fails leaves the
/// reactions of the step before, with the state.
#[test]
fn a_retried_sub_step_books_nothing_and_a_failed_step_rolls_back() {
    for integration in [TimeIntegration::Euler, TimeIntegration::Extrapolated] {
        let mut params = CloudParams::default();
        params.substepping.time_integration = integration;
        params.substepping.max_substeps = 40;
        let mut cloud = Cloud::new(params).unwrap();
        cloud.book_reactions(true);
        let mut spec = FiberSpec::straight(8, 1e-3, 1e-5);
        spec.direction = Vec3::new(1.0, 1.0, 0.3);
        spec.youngs_modulus = 1e5;
        spec.density = 3000.0;
        cloud.add_fiber(&spec).unwrap();
        let load = SegmentLoad {
            force: Vec3::new(1e-9, -2e-9, 0.5e-9),
            torque: Vec3::new(0.0, 0.0, 1e-14),
        };
        cloud.set_external_loads(0, &[load; 8]).unwrap();
        let dt = 0.2;
        cloud.step(dt, &uniform(Vec3::zeros())).unwrap();
        let shear = AnalyticFlow::Shear { shear_rate: 10.0 };
        let before = momentum(&cloud, 0);
        let report = cloud.step(dt, &shear).unwrap();
        // The planned single sub-step was rejected, and |L| dt / 0.1 = 20 taken.
        assert_eq!(report.total_substeps, 20, "{integration:?}");
        let change = momentum(&cloud, 0) - before;
        let balance = load.force * (8.0 * dt) - total_impulse(&cloud, 0);
        let error = (change - balance).norm() / total_impulse(&cloud, 0).norm();
        assert!(
            error < 1e-9,
            "{integration:?}: momentum change {change}, loads minus impulse {balance}"
        );

        let kept: Vec<SegmentReaction> = cloud.reactions(0).unwrap().to_vec();
        let state: Vec<SegmentState> = cloud.segments(0).unwrap().to_vec();
        let faster = AnalyticFlow::Shear { shear_rate: 100.0 };
        assert!(matches!(
            cloud.step(dt, &faster),
            Err(Error::TooManySubsteps { .. })
        ));
        assert_eq!(cloud.reactions(0).unwrap(), &kept[..], "{integration:?}");
        assert_eq!(cloud.segments(0).unwrap(), &state[..], "{integration:?}");
    }
}

/// Without booking, a cloud has no reactions to give; loads of the wrong length or non-finite
/// are refused with nothing changed, and cleared loads stop acting.
#[test]
fn booking_is_off_by_default_and_bad_loads_are_refused() {
    let mut cloud = Cloud::new(CloudParams::default()).unwrap();
    cloud
        .add_fiber(&FiberSpec::straight(3, 1e-3, 1e-5))
        .unwrap();
    cloud.step(1e-3, &uniform(Vec3::x())).unwrap();
    assert!(cloud.reactions(0).unwrap().is_empty());
    let load = SegmentLoad {
        force: Vec3::new(1e-9, 0.0, 0.0),
        torque: Vec3::zeros(),
    };
    assert!(matches!(
        cloud.set_external_loads(0, &[load; 2]),
        Err(Error::BufferLength { .. })
    ));
    let mut bad = [load; 3];
    bad[1].torque.y = f64::NAN;
    assert!(cloud.set_external_loads(0, &bad).is_err());
    assert!(cloud.set_external_loads(1, &[load; 3]).is_err());

    // Two clouds stepped alike, one with a load set and cleared again: the same states.
    let mut other = Cloud::new(CloudParams::default()).unwrap();
    other
        .add_fiber(&FiberSpec::straight(3, 1e-3, 1e-5))
        .unwrap();
    other.step(1e-3, &uniform(Vec3::x())).unwrap();
    cloud.set_external_loads(0, &[load; 3]).unwrap();
    cloud.clear_external_loads(0).unwrap();
    for c in [&mut cloud, &mut other] {
        c.step(1e-3, &uniform(Vec3::x())).unwrap();
    }
    assert_eq!(cloud.segments(0).unwrap(), other.segments(0).unwrap());
}
