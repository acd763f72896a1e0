//! Invariants of the scheme: translation with a uniform flow, rotation of the whole scene,
//! conservation of length and orthonormality, independence of the regularisation.

mod common;
use common::*;
use fiberfoam_core::*;

fn flexible_spec() -> FiberSpec {
    let mut spec = FiberSpec::straight(8, 1.0e-3, 2.0e-5);
    spec.youngs_modulus = 1e6;
    spec.shape = EquilibriumShape::Arc { radius: 2e-3 };
    spec
}

#[test]
fn straight_fibre_translates_with_a_uniform_flow() {
    for bending in SCHEMES {
        for inertia in [false, true] {
            translates_with_uniform_flow(inertia, bending);
        }
    }
}

fn translates_with_uniform_flow(inertia: bool, bending: Bending) {
    let u = Vec3::new(1e-3, -2e-3, 5e-4);
    let mut spec = FiberSpec::straight(6, 1.0e-3, 2.0e-5);
    spec.direction = Vec3::new(1.0, 2.0, -0.5);
    let mut p = with_bending(CloudParams::paper(), bending);
    p.physics.inertia = inertia;
    let mut cloud = single(p, &spec);
    // Starting at rest, a massive segment lags the flow by its relaxation time m / A.
    let lag = if inertia {
        2.0 * cloud.time_step_limits(0).unwrap().inertial_relaxation * u.norm()
    } else {
        0.0
    };
    let before: Vec<SegmentState> = cloud.segments(0).unwrap().to_vec();
    let flow = AnalyticFlow::Uniform { velocity: u };
    let (dt, steps) = (1e-3, 2000);
    for _ in 0..steps {
        cloud.step(dt, &flow).unwrap();
    }
    let t = dt * steps as f64;
    for (a, b) in before.iter().zip(cloud.segments(0).unwrap()) {
        let moved = b.position - a.position - u * t;
        // Round-off of the many sub-steps accumulates to about 1e-13 of the distance.
        let round_off = 1e-10 * u.norm() * t;
        assert!(
            moved.norm() < round_off + lag,
            "segment drifted by {moved:?} (lag {lag:e})"
        );
        let turned = (b.frame - a.frame).abs().max();
        assert!(turned < 1e-12, "segment frame turned by {turned}");
    }
    let d = cloud.diagnostics(0).unwrap();
    assert!(d.max_bend_angle < 1e-12);
}

/// Runs a random scene and the same scene rotated by Q; the results must be rotated by Q.
#[test]
fn rotating_the_scene_rotates_the_result() {
    for bending in SCHEMES {
        rotating_the_scene_rotates_the_result_under(bending);
    }
}

fn rotating_the_scene_rotates_the_result_under(bending: Bending) {
    let mut rng = Rng::new(0x5eed_0001);
    for case in 0..8 {
        let q = rng.rotation();
        let mut grad = Mat3::zeros();
        for v in grad.iter_mut() {
            *v = rng.uniform(-2.0, 2.0);
        }
        // Incompressible: remove the trace.
        let tr = grad.trace() / 3.0;
        grad -= Mat3::identity() * tr;
        let u0 = Vec3::new(rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3), 0.0);
        let mut spec = flexible_spec();
        spec.segments = 2 + (rng.next_u64() % 7) as usize;
        spec.youngs_modulus = rng.uniform(1e5, 1e7);
        spec.centre = Vec3::new(rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3), 0.0);
        spec.direction = rng.unit_vector();
        spec.bend_plane_normal = Some(rng.unit_vector().cross(&spec.direction));
        let mut rotated = spec.clone();
        rotated.centre = q * spec.centre;
        rotated.direction = q * spec.direction;
        rotated.bend_plane_normal = spec.bend_plane_normal.map(|n| q * n);
        let flow = AnalyticFlow::Linear {
            velocity: u0,
            gradient: grad,
        };
        let flow_q = AnalyticFlow::Linear {
            velocity: q * u0,
            gradient: q * grad * q.transpose(),
        };
        let p = with_bending(CloudParams::paper(), bending);
        let mut a = single(p, &spec);
        let mut b = single(p, &rotated);
        for _ in 0..200 {
            a.step(2e-3, &flow).unwrap();
            b.step(2e-3, &flow_q).unwrap();
        }
        let scale = spec.length;
        for (sa, sb) in a.segments(0).unwrap().iter().zip(b.segments(0).unwrap()) {
            let dp = (q * sa.position - sb.position).norm() / scale;
            let df = (q * sa.frame - sb.frame).abs().max();
            assert!(
                dp < 1e-9,
                "case {case}: positions differ by {dp:e} of the length"
            );
            assert!(df < 1e-9, "case {case}: frames differ by {df:e}");
        }
    }
}

#[test]
fn length_and_orthonormality_are_conserved_over_1e5_steps() {
    for bending in SCHEMES {
        length_and_orthonormality_are_conserved(bending);
    }
}

fn length_and_orthonormality_are_conserved(bending: Bending) {
    let mut spec = flexible_spec();
    spec.direction = Vec3::new(1.0, 0.3, 0.2);
    let mut cloud = single(with_bending(CloudParams::paper(), bending), &spec);
    let flow = AnalyticFlow::Shear { shear_rate: 10.0 };
    // Half the explicit limit, one sub-step per step under both schemes.
    let dt = 0.5 * cloud.time_step_limits(0).unwrap().explicit_bending;
    for step in 0..100_000 {
        cloud.step(dt, &flow).unwrap();
        if step % 10_000 == 0 || step == 99_999 {
            let d = cloud.diagnostics(0).unwrap();
            assert!(d.length_error < 1e-10, "length error {:e}", d.length_error);
            for s in cloud.segments(0).unwrap() {
                let e = (s.frame.transpose() * s.frame - Mat3::identity())
                    .abs()
                    .max();
                assert!(e < 1e-12, "frame orthonormality error {e:e}");
                assert!((s.frame.determinant() - 1.0).abs() < 1e-12);
            }
        }
    }
    // The fibre did move: the scene is not trivially at rest.
    let e = cloud.diagnostics(0).unwrap().end_to_end;
    assert!(e.y.abs() > 1e-5 || e.z.abs() > 1e-5);
}

#[test]
fn results_do_not_depend_on_the_regularisation() {
    for bending in SCHEMES {
        results_do_not_depend_on_the_regularisation_under(bending);
    }
}

fn results_do_not_depend_on_the_regularisation_under(bending: Bending) {
    let run = |eps: f64| {
        let p = with_bending(
            CloudParams {
                regularisation: eps,
                ..Default::default()
            },
            bending,
        );
        let mut spec = flexible_spec();
        spec.direction = Vec3::new(1.0, 0.4, 0.1);
        spec.constraint = Constraint::Free;
        let mut c = single(p, &spec);
        let flow = AnalyticFlow::Shear { shear_rate: 5.0 };
        for _ in 0..400 {
            c.step(5e-3, &flow).unwrap();
        }
        c.segments(0).unwrap().to_vec()
    };
    let reference = run(0.0);
    for eps in [1e-14, 1e-12, 1e-10] {
        let r = run(eps);
        for (a, b) in reference.iter().zip(&r) {
            let d = (a.position - b.position).norm() / 1e-3;
            assert!(
                d < 1e-8,
                "regularisation {eps:e} moved a segment by {d:e} of the length"
            );
        }
    }
}

#[test]
fn results_scale_with_the_units() {
    for bending in SCHEMES {
        results_scale_with_the_units_under(bending);
    }
}

fn results_scale_with_the_units_under(bending: Bending) {
    // The same scene in millimetres, milliseconds and grams: positions must scale by 1e3.
    // Viscosity Pa s = kg/(m s) -> g/(mm ms): factor 1e3 / (1e3 1e3) = 1e-3.
    // Density kg/m3 -> g/mm3: factor 1e3 / 1e9 = 1e-6. Modulus Pa = kg/(m s2) -> 1e3/(1e3 1e6) = 1e-6.
    let run = |len: f64, time: f64, dens: f64, modulus: f64| {
        let mut p = with_bending(CloudParams::paper(), bending);
        p.fluid.density *= dens;
        p.fluid.viscosity *= dens * len * len / time;
        let mut spec = flexible_spec();
        spec.length *= len;
        spec.diameter *= len;
        spec.density *= dens;
        spec.youngs_modulus *= modulus;
        spec.shape = EquilibriumShape::Arc { radius: 2e-3 * len };
        spec.direction = Vec3::new(1.0, 0.4, 0.1);
        let mut c = single(p, &spec);
        let flow = AnalyticFlow::Shear {
            shear_rate: 5.0 / time,
        };
        for _ in 0..300 {
            c.step(5e-3 * time, &flow).unwrap();
        }
        c.segments(0).unwrap().to_vec()
    };
    let si = run(1.0, 1.0, 1.0, 1.0);
    let mm = run(1e3, 1e3, 1e-6, 1e-6);
    for (a, b) in si.iter().zip(&mm) {
        let d = (a.position * 1e3 - b.position).norm() / 1.0;
        assert!(d < 1e-8, "unit change moved a segment by {d:e} mm");
    }
}

#[test]
fn threads_give_the_same_result_as_one() {
    for bending in SCHEMES {
        threads_give_the_same_result_under(bending);
    }
}

fn threads_give_the_same_result_under(bending: Bending) {
    let run = |threads: usize| {
        let p = with_bending(
            CloudParams {
                threads,
                ..Default::default()
            },
            bending,
        );
        let mut c = Cloud::new(p).unwrap();
        let mut rng = Rng::new(7);
        for _ in 0..9 {
            let mut spec = flexible_spec();
            spec.direction = rng.unit_vector();
            spec.centre = Vec3::new(rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3), 0.0);
            c.add_fiber(&spec).unwrap();
        }
        c.deactivate(4).unwrap();
        let flow = AnalyticFlow::Shear { shear_rate: 5.0 };
        for _ in 0..50 {
            c.step(5e-3, &flow).unwrap();
        }
        (0..9)
            .map(|f| c.segments(f).unwrap().to_vec())
            .collect::<Vec<_>>()
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(4));
    assert_eq!(one, run(0));
}
