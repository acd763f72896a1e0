//! The cloud's stepper brings every fibre to common times inside a step (what contacts between
//! fibres will need), and a step in progress is undone when it fails or is abandoned.

use fiberfoam_core::*;

fn shear() -> AnalyticFlow {
    AnalyticFlow::Shear { shear_rate: 4.0 }
}

fn cloud(params: CloudParams) -> Cloud {
    let mut cloud = Cloud::new(params).unwrap();
    for (i, direction) in [Vec3::new(1.0, 0.3, 0.0), Vec3::new(0.2, 1.0, 0.4)]
        .iter()
        .enumerate()
    {
        let mut spec = FiberSpec::straight(5, 1e-3, 1e-5);
        spec.direction = *direction;
        spec.centre = Vec3::new(0.0, 0.0, i as f64 * 2e-3);
        spec.youngs_modulus = 1e6;
        cloud.add_fiber(&spec).unwrap();
    }
    cloud
}

fn states(cloud: &Cloud) -> Vec<SegmentState> {
    cloud
        .active_fibers()
        .flat_map(|f| cloud.segments(f).unwrap().to_vec())
        .collect()
}

/// With one sub-step per step (no automatic sub-stepping), a step of dt stopped at dt/2 takes
/// the same two sub-steps as two steps of dt/2: the same states, bit for bit, at the stop and
/// at the end, on two threads.
#[test]
fn a_stop_inside_the_step_ends_a_sub_step_there() {
    let mut params = CloudParams::default();
    params.substepping.automatic = false;
    params.threads = 2;
    let (mut stopped, mut halves) = (cloud(params), cloud(params));
    let dt = 0.01;
    let mut step = stopped.begin_step(dt).unwrap();
    step.advance_to(0.5 * dt, &shear()).unwrap();
    halves.step(0.5 * dt, &shear()).unwrap();
    assert_eq!(step.time(), 0.5 * dt);
    assert_eq!(states(step.cloud()), states(&halves));
    step.advance_to(dt, &shear()).unwrap();
    let report = step.finish().unwrap();
    halves.step(0.5 * dt, &shear()).unwrap();
    assert_eq!(states(&stopped), states(&halves));
    assert_eq!(report.time, dt);
    assert_eq!(report.total_substeps, 4, "two fibres, two sub-steps each");
}

/// With automatic sub-stepping every fibre reaches each of the common times (every segment
/// has turned since the stop before), a load set at a stop acts for the rest of
/// the step only, and the step's end is where an unstopped step ends to the time-step error.
#[test]
fn every_fibre_reaches_each_common_time() {
    let params = CloudParams::default();
    let (mut stopped, mut plain) = (cloud(params), cloud(params));
    let dt = 0.1;
    let mut step = stopped.begin_step(dt).unwrap();
    let stops = [0.013, 0.05, 0.0711, dt];
    let mut previous = states(step.cloud());
    for &t in &stops {
        step.advance_to(t, &shear()).unwrap();
        assert_eq!(step.time(), t);
        let now = states(step.cloud());
        assert!(now.iter().zip(&previous).all(|(a, b)| a.frame != b.frame));
        previous = now;
    }
    step.finish().unwrap();
    plain.step(dt, &shear()).unwrap();
    for (a, b) in states(&stopped).iter().zip(states(&plain).iter()) {
        // Sub-steps of a different length: the same motion to the first-order error of a
        // sub-step of |L| h = 0.1, far below the 1e-3 of the fibre length this allows.
        assert!((a.position - b.position).norm() < 1e-6, "{a:?} vs {b:?}");
    }

    // A load from a stop on: the fibre moves differently from then, not before.
    let (mut loaded, mut free) = (cloud(params), cloud(params));
    let mut step = loaded.begin_step(dt).unwrap();
    step.advance_to(0.05, &shear()).unwrap();
    let at_stop = states(step.cloud());
    let load = SegmentLoad {
        force: Vec3::new(0.0, 0.0, 1e-8),
        torque: Vec3::zeros(),
    };
    step.set_external_loads(0, &[load; 5]).unwrap();
    step.advance_to(dt, &shear()).unwrap();
    step.finish().unwrap();
    let mut step = free.begin_step(dt).unwrap();
    step.advance_to(0.05, &shear()).unwrap();
    assert_eq!(states(step.cloud()), at_stop);
    step.advance_to(dt, &shear()).unwrap();
    step.finish().unwrap();
    let moved = loaded.segments(0).unwrap()[0].position - free.segments(0).unwrap()[0].position;
    assert!(moved.z > 0.0, "{moved}");
    assert_eq!(loaded.segments(1).unwrap(), free.segments(1).unwrap());
}

/// A step dropped before its end, one that failed, and wrong times leave the cloud as it was.
#[test]
fn an_unfinished_or_failed_step_changes_nothing() {
    let mut params = CloudParams::default();
    params.substepping.max_substeps = 5;
    let mut cloud = cloud(params);
    let before = states(&cloud);
    let dt = 0.01;
    {
        let mut step = cloud.begin_step(dt).unwrap();
        step.advance_to(0.5 * dt, &shear()).unwrap();
        assert!(step.advance_to(0.2 * dt, &shear()).is_err(), "backwards");
        assert!(
            step.advance_to(2.0 * dt, &shear()).is_err(),
            "past the step"
        );
    }
    assert_eq!(states(&cloud), before);
    assert_eq!(cloud.time(), 0.0);

    let step = cloud.begin_step(dt).unwrap();
    assert!(step.finish().is_err(), "not at the end");
    assert_eq!(states(&cloud), before);

    let mut step = cloud.begin_step(dt).unwrap();
    let fast = AnalyticFlow::Shear { shear_rate: 1e3 };
    assert!(matches!(
        step.advance_to(dt, &fast),
        Err(Error::TooManySubsteps { .. })
    ));
    assert!(
        step.advance_to(dt, &shear()).is_err(),
        "a failed step goes no further"
    );
    drop(step);
    assert_eq!(states(&cloud), before);
    assert!(cloud.begin_step(f64::NAN).is_err());
}
