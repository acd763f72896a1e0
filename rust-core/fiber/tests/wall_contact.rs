//! Fibres against walls (`wall_contact.rs`): the fibre is moved clear of every contact, its
//! normal velocity reflected with the restitution, friction bounded by Coulomb's law, and a
//! stuck fibre held at its touching segment.

use fiberfoam_core::{
    AnalyticFlow, Cloud, CloudParams, FiberSpec, Physics, SegmentState, Vec3, WallContact,
};

const L: f64 = 1.4e-3;
const D: f64 = 7.8e-6;

fn cloud_with(spec: &FiberSpec) -> Cloud {
    let mut c = Cloud::new(CloudParams {
        physics: Physics {
            inertia: true,
            ..Physics::default()
        },
        ..CloudParams::default()
    })
    .unwrap();
    c.add_fiber(spec).unwrap();
    c
}

/// The contacts of a fibre's capsules with the wall plane through `origin` with normal `n`
/// (into the fluid): each segment's two ends, where the capsule of radius d/2 is inside.
fn plane_contacts(c: &Cloud, origin: Vec3, n: Vec3, e: f64, mu: f64) -> Vec<WallContact> {
    let lengths = c.segment_lengths(0).unwrap();
    let mut out = Vec::new();
    for (i, s) in c.segments(0).unwrap().iter().enumerate() {
        for sign in [-0.5, 0.5] {
            let offset = sign * lengths[i];
            let p = s.position + s.axis() * offset;
            let depth = 0.5 * D - (p - origin).dot(&n);
            if depth > 0.0 {
                out.push(WallContact {
                    segment: i,
                    offset,
                    normal: n,
                    depth,
                    restitution: e,
                    friction: mu,
                });
            }
        }
    }
    out
}

/// The smallest gap between the fibre's capsules and the plane, m.
fn gap(c: &Cloud, origin: Vec3, n: Vec3) -> f64 {
    let lengths = c.segment_lengths(0).unwrap();
    let mut g = f64::INFINITY;
    for (i, s) in c.segments(0).unwrap().iter().enumerate() {
        for sign in [-0.5, 0.5] {
            let p = s.position + s.axis() * (sign * lengths[i]);
            g = g.min((p - origin).dot(&n) - 0.5 * D);
        }
    }
    g
}

fn tilted(segments: usize, centre: Vec3) -> FiberSpec {
    let mut spec = FiberSpec::straight(segments, L, D);
    spec.direction = Vec3::new(1.0, -0.3, 0.2);
    spec.centre = centre;
    spec
}

#[test]
fn a_fibre_in_a_wall_is_moved_clear_of_it_keeping_its_shape() {
    let n = Vec3::new(0.0, 1.0, 0.0);
    let mut c = cloud_with(&tilted(10, Vec3::new(0.0, 1e-4, 0.0)));
    let before: Vec<SegmentState> = c.segments(0).unwrap().to_vec();
    let contacts = plane_contacts(&c, Vec3::zeros(), n, 1.0, 0.0);
    assert!(!contacts.is_empty());
    let deepest = contacts.iter().map(|k| k.depth).fold(0.0, f64::max);
    let r = c.resolve_wall_contacts(0, &contacts).unwrap();
    // One wall: the translation is the deepest contact's depth along its normal.
    assert!(
        (r.translation - n * deepest).norm() < 1e-15 * L,
        "{}",
        r.translation
    );
    let g = gap(&c, Vec3::zeros(), n);
    assert!(g.abs() <= 1e-6 * D, "gap {g} after the correction");
    for (a, b) in before.iter().zip(c.segments(0).unwrap()) {
        assert!((b.position - a.position - r.translation).norm() < 1e-15);
        assert_eq!(a.frame, b.frame);
    }
    assert!(c.diagnostics(0).unwrap().length_error < 1e-12);
}

#[test]
fn a_fibre_in_a_corner_is_moved_clear_of_both_walls() {
    let (nx, ny) = (Vec3::x(), Vec3::y());
    let mut spec = FiberSpec::straight(8, L, D);
    spec.direction = Vec3::new(1.0, 1.0, 0.3);
    spec.centre = Vec3::new(0.3 * L, 0.3 * L, 0.0);
    let mut c = cloud_with(&spec);
    let mut contacts = plane_contacts(&c, Vec3::zeros(), nx, 1.0, 0.0);
    contacts.extend(plane_contacts(&c, Vec3::zeros(), ny, 1.0, 0.0));
    assert!(contacts.iter().any(|k| k.normal == nx) && contacts.iter().any(|k| k.normal == ny));
    c.resolve_wall_contacts(0, &contacts).unwrap();
    for n in [nx, ny] {
        let g = gap(&c, Vec3::zeros(), n);
        assert!(g >= -1e-6 * D, "gap {g} to the wall of normal {n}");
    }
}

/// Sets every segment's velocity (a rigid translation).
fn with_velocity(c: &mut Cloud, v: Vec3) {
    let mut states: Vec<SegmentState> = c.segments(0).unwrap().to_vec();
    for s in &mut states {
        s.velocity = v;
        s.angular_velocity = Vec3::zeros();
    }
    c.restore_fiber(0, &states).unwrap();
}

#[test]
fn the_normal_velocity_is_reflected_with_the_restitution_and_friction_is_coulombs() {
    let n = Vec3::y();
    for (e, mu, v) in [
        (1.0, 0.0, Vec3::new(0.3, -0.2, 0.0)),
        (0.5, 0.1, Vec3::new(0.3, -0.2, 0.1)),
        (0.0, 10.0, Vec3::new(0.3, -0.2, 0.0)),
    ] {
        let mut c = cloud_with(&tilted(6, Vec3::new(0.0, 1e-4, 0.0)));
        with_velocity(&mut c, v);
        let contacts = plane_contacts(&c, Vec3::zeros(), n, e, mu);
        c.resolve_wall_contacts(0, &contacts).unwrap();
        let after = c.segments(0).unwrap()[0].velocity;
        let v_n = v.dot(&n);
        assert!((after.dot(&n) + e * v_n).abs() < 1e-15, "e {e}: {after}");
        let (t0, t1) = (v - n * v_n, after - n * after.dot(&n));
        // Friction takes mu (1 + e) |v_n| off the tangential speed, never more than all of it.
        let expected = (t0.norm() - mu * (1.0 + e) * v_n.abs()).max(0.0);
        assert!(
            (t1.norm() - expected).abs() < 1e-15,
            "mu {mu}: {} vs {expected}",
            t1.norm()
        );
        if expected > 0.0 {
            assert!((t1.normalize() - t0.normalize()).norm() < 1e-12);
        }
    }
    // Moving away already: the position is corrected, the velocity kept.
    let mut c = cloud_with(&tilted(6, Vec3::new(0.0, 1e-4, 0.0)));
    with_velocity(&mut c, Vec3::new(0.0, 0.2, 0.0));
    let contacts = plane_contacts(&c, Vec3::zeros(), n, 0.5, 0.3);
    let r = c.resolve_wall_contacts(0, &contacts).unwrap();
    assert_eq!(r.velocity_change, Vec3::zeros());
}

/// A heavy rigid fibre sent at a wall through a fluid at rest: its normal velocity decays by
/// the implicit drag, 1 / (1 + h / tau) per step (tau = m / zeta, with zeta the fibre's drag
/// across its axis: the fibre is parallel to the wall), until it reaches the wall; there it
/// leaves with -e times its velocity at the contact, and decays again the same way.
#[test]
fn a_heavy_fibre_rebounds_from_a_wall_with_the_restitution_then_slows_by_its_drag() {
    let n = Vec3::y();
    let e = 0.6;
    let mut spec = FiberSpec::straight(5, L, D);
    spec.direction = Vec3::x();
    spec.density = 1e4;
    spec.centre = Vec3::new(0.0, 2e-5, 0.0);
    // A thin fluid: tau = m / (zeta_perp L) of about 0.02 s, 20 steps.
    let mut params = CloudParams {
        physics: Physics {
            inertia: true,
            ..Physics::default()
        },
        ..CloudParams::default()
    };
    params.fluid.viscosity = 1e-5;
    let mut c = Cloud::new(params).unwrap();
    c.add_fiber(&spec).unwrap();
    let v0 = -1e-3;
    with_velocity(&mut c, Vec3::new(0.0, v0, 0.0));
    let still = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let h = 1e-3;
    // The decay per step, measured away from the wall.
    c.step(h, &still).unwrap();
    let ratio = c.segments(0).unwrap()[0].velocity.y / v0;
    assert!(ratio > 0.9 && ratio < 1.0, "{ratio}");
    let mut bounced = false;
    let mut prev = c.segments(0).unwrap()[0].velocity.y;
    for _ in 0..200 {
        c.step(h, &still).unwrap();
        let stepped = c.segments(0).unwrap()[0].velocity.y;
        let contacts = plane_contacts(&c, Vec3::zeros(), n, e, 0.0);
        if !contacts.is_empty() {
            c.resolve_wall_contacts(0, &contacts).unwrap();
            let after = c.segments(0).unwrap()[0].velocity.y;
            assert!(
                (after + e * stepped).abs() < 1e-12 * stepped.abs(),
                "{after} vs {stepped}"
            );
            assert!(gap(&c, Vec3::zeros(), n) >= -1e-6 * D);
            bounced = true;
            prev = after;
            break;
        }
        assert!(
            (stepped / prev - ratio).abs() < 1e-9,
            "decay {} vs {ratio}",
            stepped / prev
        );
        prev = stepped;
    }
    assert!(bounced, "the fibre never reached the wall");
    // Away from the wall again, by the same decay.
    c.step(h, &still).unwrap();
    let next = c.segments(0).unwrap()[0].velocity.y;
    assert!(next > 0.0);
    assert!(
        (next / prev - ratio).abs() < 1e-9,
        "{} vs {ratio}",
        next / prev
    );
}

#[test]
fn a_bad_contact_is_named_and_changes_nothing() {
    let mut c = cloud_with(&tilted(4, Vec3::zeros()));
    let before: Vec<SegmentState> = c.segments(0).unwrap().to_vec();
    let good = WallContact {
        segment: 0,
        offset: 0.0,
        normal: Vec3::y(),
        depth: 1e-6,
        restitution: 1.0,
        friction: 0.0,
    };
    for (bad, name) in [
        (WallContact { segment: 9, ..good }, "contacts[1].segment"),
        (WallContact { offset: L, ..good }, "contacts[1].offset"),
        (
            WallContact {
                normal: Vec3::zeros(),
                ..good
            },
            "contacts[1].normal",
        ),
        (
            WallContact {
                depth: -1.0,
                ..good
            },
            "contacts[1].depth",
        ),
        (
            WallContact {
                restitution: 1.5,
                ..good
            },
            "contacts[1].restitution",
        ),
        (
            WallContact {
                friction: f64::NAN,
                ..good
            },
            "contacts[1].friction",
        ),
    ] {
        let e = c.resolve_wall_contacts(0, &[good, bad]).unwrap_err();
        assert!(e.to_string().contains(name), "{e}");
        assert_eq!(c.segments(0).unwrap(), &before[..]);
    }
    assert!(c.resolve_wall_contacts(3, &[good]).is_err());
}

#[test]
fn a_stuck_fibre_holds_its_touching_segment_in_place() {
    let mut c = cloud_with(&tilted(8, Vec3::zeros()));
    let shear = AnalyticFlow::Shear { shear_rate: 10.0 };
    c.step(1e-3, &shear).unwrap();
    assert!(c.stick(0, 2).unwrap());
    assert!(!c.stick(0, 3).unwrap(), "a stuck fibre is clamped already");
    let held = c.segments(0).unwrap()[2];
    let other = c.segments(0).unwrap()[7].position;
    for _ in 0..50 {
        c.step(1e-3, &shear).unwrap();
    }
    let s = c.segments(0).unwrap();
    assert!(
        (s[2].position - held.position).norm() < 1e-15,
        "{}",
        s[2].position
    );
    assert!((s[2].frame - held.frame).amax() < 1e-15);
    assert!(
        (s[7].position - other).norm() > 1e-6,
        "the free part did not move"
    );
    assert!(c.diagnostics(0).unwrap().length_error < 1e-9);
    assert!(c.stick(0, 8).is_err());
}
