//! Fibres that join a cloud mid-run (injection over time): a fibre added, or built in the place
//! of a removed one, after the cloud has stepped starts at the cloud's time and then moves as
//! the same fibre does in a fresh cloud started at that time, bit for bit; the fibres already
//! there move as if it had never come. The cloud keeps one time: a joining fibre has no clock
//! of its own beyond the step it is taken into.

use fiberfoam_core::*;

fn shear() -> AnalyticFlow {
    AnalyticFlow::Shear { shear_rate: 4.0 }
}

/// A fibre of `segments` segments, 1 mm long, centred at z = `z`.
fn spec(segments: usize, direction: Vec3, z: f64) -> FiberSpec {
    let mut spec = FiberSpec::straight(segments, 1e-3, 1e-5);
    spec.direction = direction;
    spec.centre = Vec3::new(0.0, 1e-4, z);
    spec.youngs_modulus = 1e6;
    spec
}

fn states(cloud: &Cloud, fiber: usize) -> Vec<SegmentState> {
    cloud.segments(fiber).unwrap().to_vec()
}

fn params(threads: usize) -> CloudParams {
    CloudParams {
        threads,
        ..CloudParams::default()
    }
}

const DT: f64 = 2e-3;
const STEPS: usize = 6;

/// A fibre added after six steps (longer than every fibre already there, on two threads: the
/// workspaces grow) moves as in a fresh cloud started at that time on one thread; the first
/// fibre moves as in a cloud without the newcomer.
#[test]
fn an_added_fibre_moves_as_in_a_fresh_cloud() {
    let first = spec(5, Vec3::new(1.0, 0.3, 0.0), 0.0);
    let late = spec(12, Vec3::new(0.2, 1.0, 0.4), 3e-3);

    let mut running = Cloud::new(params(2)).unwrap();
    let mut alone = Cloud::new(params(1)).unwrap();
    running.add_fiber(&first).unwrap();
    alone.add_fiber(&first).unwrap();
    for _ in 0..STEPS {
        running.step(DT, &shear()).unwrap();
        alone.step(DT, &shear()).unwrap();
    }
    let joined_at = running.time();
    assert!((joined_at - STEPS as f64 * DT).abs() < 1e-15);
    let index = running.add_fiber(&late).unwrap();
    assert_eq!(index, 1);
    assert_eq!(
        running.time(),
        joined_at,
        "adding a fibre keeps the cloud's time"
    );

    let mut fresh = Cloud::new(params(1)).unwrap();
    fresh.set_time(joined_at);
    fresh.add_fiber(&late).unwrap();
    assert_eq!(
        states(&running, 1),
        states(&fresh, 0),
        "at rest where it was placed"
    );

    for _ in 0..STEPS {
        let report = running.step(DT, &shear()).unwrap();
        fresh.step(DT, &shear()).unwrap();
        alone.step(DT, &shear()).unwrap();
        assert_eq!(report.time, fresh.time());
        assert!(report.max_substeps >= 1);
    }
    assert_eq!(states(&running, 1), states(&fresh, 0));
    assert_eq!(states(&running, 0), states(&alone, 0));
    assert_eq!(
        running.diagnostics(1).unwrap().substeps,
        fresh.diagnostics(0).unwrap().substeps
    );
    let moved = states(&running, 1)[0].position - late.centre;
    assert!(moved.norm() > 1e-6, "the late fibre moved ({moved:?})");
}

/// A fibre built mid-run in the place of a removed one (the adapter reuses the places of the
/// fibres that left) moves as in a fresh cloud too, and its neighbour is not disturbed.
#[test]
fn a_fibre_in_a_freed_place_moves_as_in_a_fresh_cloud() {
    let a = spec(5, Vec3::new(1.0, 0.3, 0.0), 0.0);
    let b = spec(5, Vec3::new(0.0, 1.0, 0.0), 2e-3);
    let late = spec(5, Vec3::new(0.5, 0.5, 0.5), -2e-3);

    let mut running = Cloud::new(params(1)).unwrap();
    let mut reference = Cloud::new(params(1)).unwrap();
    running.add_fiber(&a).unwrap();
    running.add_fiber(&b).unwrap();
    reference.add_fiber(&b).unwrap();
    for _ in 0..STEPS {
        running.step(DT, &shear()).unwrap();
        reference.step(DT, &shear()).unwrap();
    }
    running.deactivate(0).unwrap();
    running.replace_fiber(0, &late).unwrap();
    let mut fresh = Cloud::new(params(1)).unwrap();
    fresh.set_time(running.time());
    fresh.add_fiber(&late).unwrap();
    for _ in 0..STEPS {
        running.step(DT, &shear()).unwrap();
        fresh.step(DT, &shear()).unwrap();
        reference.step(DT, &shear()).unwrap();
    }
    assert_eq!(states(&running, 0), states(&fresh, 0));
    assert_eq!(states(&running, 1), states(&reference, 0));
    assert_eq!(running.active_segment_count(), 10);
}
