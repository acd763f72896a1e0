//! The two-way drag (`drag_two_way.rs`): in cells of size dx, a fibre's segments feel the
//! local slender-body drag of a cylinder of radius a out to the spreading's radius R,
//! `4 pi eta / ln(R_across/a)` across and `2 pi eta / ln(R_along/a)` along, never less than the
//! whole fibre's; the mesh flow carries the rest. Checked on the settling speed of a rigid fibre in still fluid (overdamped), for several
//! segment counts.

use fiberfoam_core::{
    cylinder_drag_per_length, least_two_way_cell_size, AnalyticFlow, Cloud, CloudParams, FiberSpec,
    Hydrodynamics, Physics, Vec3, SPREADING_RADIUS_ACROSS_PER_CELL,
    SPREADING_RADIUS_ALONG_PER_CELL,
};
use std::f64::consts::PI;

const L: f64 = 1e-3;
const D: f64 = 2e-5;
const ETA: f64 = 1e-3;

fn params(hydrodynamics: Hydrodynamics) -> CloudParams {
    let mut p = CloudParams {
        physics: Physics {
            hydrodynamics,
            inertia: false,
            twisting: false,
            gravity: Some(Vec3::new(0.0, -9.81, 0.0)),
            ..Physics::default()
        },
        ..CloudParams::default()
    };
    p.fluid.viscosity = ETA;
    p
}

fn fibre(n: usize, direction: Vec3) -> FiberSpec {
    let mut spec = FiberSpec::straight(n, L, D);
    spec.direction = direction;
    spec.density = 8000.0;
    spec
}

/// Settling speed (m/s, down) of fibre 0 over 10 steps of 1 us.
fn settle(cloud: &mut Cloud) -> f64 {
    let centre = |c: &Cloud| {
        let s = c.segments(0).unwrap();
        s.iter().map(|x| x.position).sum::<Vec3>() / s.len() as f64
    };
    let x0 = centre(cloud);
    let dt = 1e-6;
    for _ in 0..10 {
        cloud
            .step(dt, &AnalyticFlow::Shear { shear_rate: 0.0 })
            .unwrap();
    }
    -(centre(cloud) - x0).y / (10.0 * dt)
}

#[test]
fn a_fibre_in_cells_settles_with_the_local_drag() {
    let weight = (8000.0 - 1000.0) * PI * 0.25 * D * D * L * 9.81;
    for n in [4, 16, 24] {
        for (r_over_a, broadside) in [(8.0, true), (20.0, true), (8.0, false), (20.0, false)] {
            let dir = if broadside { Vec3::x() } else { Vec3::y() };
            let mut cloud = Cloud::new(params(Hydrodynamics::SlenderBody)).unwrap();
            cloud.add_fiber(&fibre(n, dir)).unwrap();
            // Cells whose outer radius in the settling direction is r_over_a fibre radii
            let per_cell = if broadside {
                SPREADING_RADIUS_ACROSS_PER_CELL
            } else {
                SPREADING_RADIUS_ALONG_PER_CELL
            };
            let dx = r_over_a * 0.5 * D / per_cell;
            cloud.set_two_way_cell_size(0, Some(dx)).unwrap();
            assert_eq!(cloud.two_way_cell_size(0).unwrap(), Some(dx));
            let zeta = if broadside { 4.0 } else { 2.0 } * PI * ETA / f64::ln(r_over_a);
            let theory = weight / (zeta * L);
            let v = settle(&mut cloud);
            assert!(
                (v / theory - 1.0).abs() < 1e-9,
                "N {n}, R/a {r_over_a}, broadside {broadside}: {v} vs {theory}"
            );
        }
    }
}

#[test]
fn without_an_outer_radius_the_drag_is_the_whole_fibres_again() {
    let weight = (8000.0 - 1000.0) * PI * 0.25 * D * D * L * 9.81;
    let (perp, _) = cylinder_drag_per_length(ETA, L / D);
    let mut fresh = Cloud::new(params(Hydrodynamics::SlenderBody)).unwrap();
    fresh.add_fiber(&fibre(10, Vec3::x())).unwrap();
    let mut set = Cloud::new(params(Hydrodynamics::SlenderBody)).unwrap();
    set.add_fiber(&fibre(10, Vec3::x())).unwrap();
    set.set_two_way_cell_size(0, Some(10.0 * D)).unwrap();
    set.set_two_way_cell_size(0, None).unwrap();
    let (a, b) = (settle(&mut fresh), settle(&mut set));
    assert_eq!(a, b, "bit for bit as a fibre never given a radius");
    assert!((a / (weight / (perp * L)) - 1.0).abs() < 1e-9);
    // Cells far larger than the fibre: the local drag would be weaker than the whole fibre's
    // in both directions, which is kept.
    let mut far = Cloud::new(params(Hydrodynamics::SlenderBody)).unwrap();
    far.add_fiber(&fibre(10, Vec3::x())).unwrap();
    far.set_two_way_cell_size(0, Some(100.0 * L)).unwrap();
    assert_eq!(settle(&mut far), a);
}

#[test]
fn cells_too_small_and_segment_hydrodynamics_are_refused() {
    let mut cloud = Cloud::new(params(Hydrodynamics::SlenderBody)).unwrap();
    cloud.add_fiber(&fibre(10, Vec3::x())).unwrap();
    let least = least_two_way_cell_size(D);
    cloud.set_two_way_cell_size(0, Some(least)).unwrap();
    cloud.set_two_way_cell_size(0, None).unwrap();
    for bad in [0.99 * least, -1.0, f64::NAN, f64::INFINITY] {
        let e = cloud.set_two_way_cell_size(0, Some(bad)).unwrap_err();
        assert!(e.to_string().contains("cell size"), "{e}");
        assert_eq!(
            cloud.two_way_cell_size(0).unwrap(),
            None,
            "no change on error"
        );
    }
    assert!(cloud.set_two_way_cell_size(1, Some(L)).is_err());
    let mut paper = Cloud::new(params(Hydrodynamics::Segments)).unwrap();
    paper.add_fiber(&fibre(10, Vec3::x())).unwrap();
    let e = paper.set_two_way_cell_size(0, Some(L)).unwrap_err();
    assert!(e.to_string().contains("slenderBody"), "{e}");
    // Going back to none is always fine.
    paper.set_two_way_cell_size(0, None).unwrap();
}
