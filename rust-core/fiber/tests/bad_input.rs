//! Bad input is rejected with an error that names the entry.

use fiberfoam_core::*;

fn key_of(e: Error) -> String {
    match e {
        Error::InvalidParameter { key, .. } => key,
        other => panic!("expected an invalid parameter, got {other}"),
    }
}

fn add(spec: FiberSpec) -> String {
    let mut c = Cloud::new(CloudParams::paper()).unwrap();
    key_of(c.add_fiber(&spec).unwrap_err())
}

#[test]
fn bad_fibres_name_the_entry() {
    let base = FiberSpec::straight(10, 1.4e-3, 7.8e-6);
    let mut s = base.clone();
    s.segments = 0;
    assert_eq!(add(s), "fiber.segments");
    let mut s = base.clone();
    s.length = -1.0;
    assert_eq!(add(s), "fiber.length");
    let mut s = base.clone();
    s.diameter = f64::NAN;
    assert_eq!(add(s), "fiber.diameter");
    let mut s = base.clone();
    s.segments = 100; // l/d = 1.8 < 2
    assert!(add(s).contains("fiber.segments"));
    let mut s = base.clone();
    s.direction = Vec3::zeros();
    assert_eq!(add(s), "fiber.direction");
    let mut s = base.clone();
    s.centre = Vec3::new(0.0, f64::INFINITY, 0.0);
    assert_eq!(add(s), "fiber.centre");
    let mut s = base.clone();
    s.youngs_modulus = -2e9;
    assert_eq!(add(s), "fiber.youngs_modulus");
    let mut s = base.clone();
    s.shape = EquilibriumShape::Arc { radius: 1e-4 };
    assert_eq!(add(s), "fiber.curvature_radius");
    let mut s = base.clone();
    s.constraint = Constraint::Clamped { segment: 10 };
    assert_eq!(add(s), "fiber.clamped");
    let mut s = base;
    s.bend_plane_normal = Some(Vec3::new(2.0, 0.0, 0.0));
    assert_eq!(add(s), "fiber.bend_plane_normal");
}

#[test]
fn bad_cloud_parameters_name_the_entry() {
    let check = |f: &dyn Fn(&mut CloudParams), key: &str| {
        let mut p = CloudParams::paper();
        f(&mut p);
        let e = Cloud::new(p).err().expect("accepted");
        let text = e.to_string();
        assert_eq!(key_of(e), key);
        assert!(text.contains(key) && text.contains("allowed"), "{text}");
    };
    check(&|p| p.fluid.viscosity = -1.0, "fluid.viscosity");
    check(&|p| p.fluid.viscosity = f64::NAN, "fluid.viscosity");
    check(&|p| p.fluid.density = -1.0, "fluid.density");
    check(&|p| p.substepping.safety = 1.5, "substepping.safety");
    check(
        &|p| p.substepping.max_substeps = 0,
        "substepping.max_substeps",
    );
    check(
        &|p| p.physics.drag_coefficient = 0.0,
        "physics.drag_coefficient",
    );
    check(
        &|p| p.physics.gravity = Some(Vec3::new(f64::NAN, 0.0, 0.0)),
        "physics.gravity",
    );
    check(&|p| p.regularisation = 1.0, "regularisation");
}

#[test]
fn bad_time_steps_and_buffers_are_rejected() {
    let mut c = Cloud::new(CloudParams::paper()).unwrap();
    c.add_fiber(&FiberSpec::straight(4, 1e-3, 1e-5)).unwrap();
    let flow = AnalyticFlow::Shear { shear_rate: 1.0 };
    for dt in [0.0, -1.0, f64::NAN] {
        assert_eq!(key_of(c.step(dt, &flow).unwrap_err()), "dt");
    }
    let mut short = vec![0.0; 5];
    assert!(matches!(
        c.segment_centres(&mut short),
        Err(Error::BufferLength { expected: 12, .. })
    ));
    assert!(matches!(
        c.diagnostics(3),
        Err(Error::FiberIndex { index: 3, count: 1 })
    ));
}

/// Segments with l/d from 2 to 3 are accepted (Cox's fit extrapolated) and counted, by the spec
/// before the fibre exists and by the diagnostics after.
#[test]
fn segments_below_the_range_of_coxs_fit_are_counted() {
    // 1.4 mm in 10 segments: l = 0.14 mm; l/d = 18 (inside), 2.5 and exactly 3 (inside).
    let cases = [
        (7.8e-6, 0, 17.95),
        (0.056e-3, 10, 2.5),
        (0.14e-3 / 3.0, 0, 3.0),
    ];
    for (d, below, min_ratio) in cases {
        let spec = FiberSpec::straight(10, 1.4e-3, d);
        let (n, r) = spec.extrapolated_drag_segments();
        assert_eq!(n, below, "d = {d}");
        assert!((r - min_ratio).abs() < 0.01 * min_ratio, "d = {d}: {r}");
        let mut c = Cloud::new(CloudParams::paper()).unwrap();
        let f = c.add_fiber(&spec).unwrap();
        let diag = c.diagnostics(f).unwrap();
        assert_eq!(diag.extrapolated_drag_segments as usize, below);
        assert_eq!(diag.min_segment_aspect_ratio, r);
        // The slender-body drag uses no segment fit: nothing is extrapolated.
        let mut c = Cloud::new(CloudParams::default()).unwrap();
        let f = c.add_fiber(&spec).unwrap();
        assert_eq!(c.diagnostics(f).unwrap().extrapolated_drag_segments, 0);
    }
    // Per-segment diameters: only the thick segments (l/d = 2.5, not 3.75) count.
    let mut spec = FiberSpec::straight(4, 1.0e-3, 0.0);
    spec.segment_diameters = Some(vec![0.1e-3, 0.1e-3, 0.1e-3, 0.1e-3 / 1.5]);
    spec.segment_lengths = Some(vec![0.25e-3; 4]);
    assert_eq!(spec.extrapolated_drag_segments().0, 3);
}

#[test]
fn sizes_are_bounded_before_anything_is_allocated() {
    for n in [MAX_SEGMENTS + 1, 1_000_000_000, usize::MAX] {
        let mut s = FiberSpec::straight(10, 1.4e-3, 7.8e-6);
        s.segments = n;
        let mut c = Cloud::new(CloudParams::default()).unwrap();
        let e = c.add_fiber(&s).unwrap_err();
        assert!(e.to_string().contains("at most 100000"), "{e}");
        assert_eq!(c.fiber_count(), 0);
    }
}

#[test]
fn huge_and_tiny_directions_are_normalised() {
    for d in [
        Vec3::new(1e200, 0.0, 0.0),
        Vec3::new(1e308, -1e308, 1e308),
        Vec3::new(0.0, 1e-310, 0.0),
    ] {
        let mut s = FiberSpec::straight(4, 1e-3, 1e-5);
        s.direction = d;
        s.bend_plane_normal = Some(Vec3::new(0.0, 0.0, 1e300));
        if d.z != 0.0 {
            s.bend_plane_normal = None;
        }
        let mut c = Cloud::new(CloudParams::default()).unwrap();
        c.add_fiber(&s).unwrap();
        let mut centres = vec![0.0; 12];
        c.segment_centres(&mut centres).unwrap();
        assert!(centres.iter().all(|x| x.is_finite()), "{d:?}: {centres:?}");
        // The chord points along d and has the fibre's length.
        let chord = Vec3::new(
            centres[9] - centres[0],
            centres[10] - centres[1],
            centres[11] - centres[2],
        );
        let u = unit_vector(&d).unwrap();
        assert!((chord.dot(&u) - 0.75e-3).abs() < 1e-15, "{d:?}: {chord:?}");
    }
}

#[test]
fn finite_inputs_with_non_finite_derived_quantities_are_rejected() {
    let mut s = FiberSpec::straight(10, 1e308, 1e305);
    s.density = 1.0;
    let mut c = Cloud::new(CloudParams::default()).unwrap();
    let e = c.add_fiber(&s).unwrap_err();
    assert!(
        e.to_string().contains("derived quantities are finite"),
        "{e}"
    );
    let mut s = FiberSpec::straight(4, 1e-3, 1e-5);
    s.density = 1e308;
    let e = c.add_fiber(&s).unwrap_err();
    assert!(e.to_string().contains("fiber.density"), "{e}");
    let mut s = FiberSpec::straight(4, 1e-3, 1e-5);
    s.centre = Vec3::new(1e200, 0.0, 0.0);
    let e = c.add_fiber(&s).unwrap_err();
    assert!(e.to_string().contains("fiber.centre"), "{e}");
    assert_eq!(c.fiber_count(), 0);
}

#[test]
fn a_runaway_step_fails_with_the_state_kept() {
    let mut c = Cloud::new(CloudParams::default()).unwrap();
    c.add_fiber(&FiberSpec::straight(4, 1e-3, 1e-5)).unwrap();
    let mut before = vec![0.0; 12];
    c.segment_centres(&mut before).unwrap();
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::new(1e300, 0.0, 0.0),
    };
    let e = c.step(1.0, &flow).unwrap_err();
    assert!(
        matches!(e, Error::Runaway { .. } | Error::NonFinite { .. }),
        "{e}"
    );
    let mut after = vec![0.0; 12];
    c.segment_centres(&mut after).unwrap();
    assert_eq!(before, after);
    assert_eq!(c.time(), 0.0);
    // The same fibre in a sane flow still steps.
    c.step(1e-3, &AnalyticFlow::Shear { shear_rate: 1.0 })
        .unwrap();
}

#[test]
fn adding_fibres_keeps_the_segment_offsets() {
    let mut c = Cloud::new(CloudParams::default()).unwrap();
    for k in 0..5 {
        let mut s = FiberSpec::straight(2 + k, 1e-3, 1e-5);
        s.centre = Vec3::new(k as f64, 0.0, 0.0);
        c.add_fiber(&s).unwrap();
    }
    c.deactivate(1).unwrap();
    let mut s = FiberSpec::straight(3, 1e-3, 1e-5);
    s.centre = Vec3::new(9.0, 0.0, 0.0);
    c.add_fiber(&s).unwrap();
    let n = c.active_segment_count();
    assert_eq!(n, 2 + 4 + 5 + 6 + 3);
    let mut centres = vec![0.0; 3 * n];
    c.segment_centres(&mut centres).unwrap();
    // The last fibre's segments come last.
    assert!((centres[3 * (n - 1)] - 9.0).abs() < 1e-3);
    c.step(1e-3, &AnalyticFlow::Shear { shear_rate: 1.0 })
        .unwrap();
}
