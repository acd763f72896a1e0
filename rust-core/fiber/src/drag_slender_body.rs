//! Slender-body hydrodynamics for the whole fibre ([`crate::Hydrodynamics::SlenderBody`]):
//! each segment carries its share of the resistance of the fibre it belongs to, so that the
//! answers do not change with the number of segments.
//!
//! # Why
//! In the paper's model each segment is an isolated Cox spheroid whose resistance carries the
//! logarithm of its own aspect ratio l/d. Refining a fibre makes l/d smaller, so every
//! hydrodynamic time scale changes with N (a rigid fibre's period is 1.15 x Jeffery + Cox at
//! N = 10, 1.29 x at N = 20). Slender-body theory says the force per unit length of a slender
//! fibre carries the logarithm of the FIBRE's aspect ratio L/d.
//!
//! # Translation: local slender-body theory of a cylinder
//! Cox (J. Fluid Mech. 44, 1970, Eqs. 8.1-8.2; also Batchelor, J. Fluid Mech. 44, 1970) give the
//! drag per unit length of a straight circular cylinder of aspect ratio r = L/d moving through a
//! fluid of viscosity eta, to O(1 / ln(2r)^3):
//! ```text
//! zeta_par  = 2 pi eta / (ln 2r - 0.807)     (along the axis),  N s/m2
//! zeta_perp = 4 pi eta / (ln 2r + 0.193)     (across the axis), N s/m2
//! ```
//! Segment i (length l_i, diameter d_i) of a fibre of length L gets the translational
//! resistance `A_i = l_i (zeta_perp,i (I - zz) + zeta_par,i zz)`, with `r = L / d_i` in the
//! logarithm: the local diameter and the fibre's length, as in Tornberg & Shelley's local
//! operator (J. Comput. Phys. 196, 2004), whose logarithm is of the fibre length over the local
//! radius. For a uniform fibre every segment has the same zeta, the fibre's.
//!
//! # Rotation and strain coupling: Jeffery's period for any N
//! A rigid straight chain turning with angular velocity w about its centre of resistance (the
//! point about which translation and rotation decouple) in a linear flow with vorticity Omega
//! and strain rate E: segment i, at arclength offset s_i from that centre, moves relative to the
//! fluid by `s_i (w x z - L z)`, and its translational drag exerts about the centre the torque
//! `zeta_perp,i l_i s_i^2 (Omega_perp - w_perp + z x E z)` (`z x L z = Omega_perp + z x E z`).
//! Its own rotational resistance `c_i` and strain coupling `h_i` add
//! `c_i (Omega - w)_perp + h_i z x E z`. With no external torque the chain therefore turns
//! like a spheroid (Jeffery, Bretherton) with the shape factor
//! ```text
//! lambda_chain = H / C,   C = sum_i (zeta_perp,i l_i s_i^2 + c_i),   H = sum_i (zeta_perp,i l_i s_i^2 + h_i).
//! ```
//! We choose
//! ```text
//! c_i = zeta_perp,i l_i^3 / 12                              (the segment's own line of drag)
//! h_i = c_i - (1 - lambda) zeta_perp,i (l_i^3 / 12 + l_i s_i^2)
//! ```
//! with `lambda = (r_e^2 - 1) / (r_e^2 + 1)` Bretherton's factor of Cox's equivalent aspect
//! ratio of the whole fibre, `r_e = 1.24 r / sqrt(ln r)`, r = L / d_mean (d_mean the
//! length-weighted mean diameter). Then `H = lambda C` exactly, for any N, any segment lengths
//! and any diameters: a straight rigid chain turns with Jeffery's period for Cox's r_e of the
//! whole fibre. For a uniform fibre the parallel-axis theorem gives
//! `C = zeta_perp L^3 / 12` for every partition into segments: the rotational resistance of
//! local slender-body theory.
//!
//! # What is matched and what is not
//! - Translation (settling, drift): exactly Cox's cylinder, for every N.
//! - Orbit period of a straight rigid fibre: exactly Jeffery + Cox of the whole fibre.
//! - The rotational resistance C itself is local slender-body theory's `zeta_perp L^3 / 12`, not
//!   the Cox spheroid's `pi eta L^3 Y^C(r_e)`, which is larger (by 27 % at r = 180: the
//!   rotation's force distribution, linear along the fibre, interacts less with itself than the
//!   uniform one of translation, an O(1/ln 2r) effect of the non-local theory). Matching it with
//!   a rotational resistance per segment (a couple per unit length) would also resist every
//!   bending mode and slow the relaxation of a bent fibre by about a fifth, and matching it only for
//!   the rigid-body rotation needs a term that couples all segments. The period does not depend
//!   on C (a torque-free fibre turns with Omega + lambda z x E z); C enters only under external
//!   torques (a clamped or pinned fibre, or gravity on an asymmetric one).
//! - The strain correction `(1 - lambda)` is about 2 / r_e^2 (2e-4 at r = 180): `h_i` differs from
//!   `c_i` by a fraction of a percent for a fibre of a few segments. For many segments it can
//!   make the end segments' `h_i` negative; it is a forcing term, not a resistance, so that is
//!   harmless.
//! - The axial spin: an infinite cylinder spinning about its axis feels the torque
//!   `4 pi eta a^2` per unit length per unit angular velocity (a = d/2), exactly:
//!   `c_axial,i = pi eta d_i^2 l_i`.
//!
//! # N = 1
//! One segment: `A = L (zeta_perp (I - zz) + zeta_par zz)`, `C = zeta_perp L^3 / 12`,
//! `H = lambda C`: Cox's cylinder in translation and Jeffery + Cox in rotation.
//!
//! # A bent fibre
//! The coefficients are material constants of each segment, computed once on the straightened
//! fibre (s_i from the arclength). For a bent fibre the model is local slender-body theory: each
//! piece of the fibre feels the drag of a straight slender cylinder moving as it does. What it
//! leaves out is the non-local interaction between distant parts of the fibre (the arms of a
//! U-shaped fibre shield each other), an O(1/ln 2r) correction (Tornberg & Shelley 2004), and the
//! end correction `(1 - lambda)` is the straight fibre's.

use crate::cox_equivalent_aspect_ratio;
use crate::drag_viscous::ViscousResistance;
use std::f64::consts::PI;

/// Smallest fibre aspect ratio L/d (over every segment's diameter) accepted with slender-body
/// hydrodynamics. The theory is an expansion in 1 / ln(2 L/d); at L/d = 5 the axial constant
/// `ln 2r - 0.807` is 1.5, and below it the fibre is not slender.
pub const MIN_SLENDER_ASPECT_RATIO: f64 = 5.0;

/// Cox's (1970) constant of the axial drag per length of a cylinder: `ln 2r - 0.807`.
const COX_AXIAL: f64 = -0.807;
/// Cox's (1970) constant of the transverse drag per length of a cylinder: `ln 2r + 0.193`.
const COX_TRANSVERSE: f64 = 0.193;

/// Drag per unit length of a slender cylinder of aspect ratio `r = L/d`: (across, along), N s/m2.
pub fn cylinder_drag_per_length(viscosity: f64, aspect_ratio: f64) -> (f64, f64) {
    let log = (2.0 * aspect_ratio).ln();
    (
        4.0 * PI * viscosity / (log + COX_TRANSVERSE),
        2.0 * PI * viscosity / (log + COX_AXIAL),
    )
}

/// Bretherton's shape factor of the whole fibre, `(r_e^2 - 1) / (r_e^2 + 1)` with Cox's
/// equivalent aspect ratio of `r = L / d_mean`.
pub fn fiber_shape_factor(lengths: &[f64], diameters: &[f64]) -> f64 {
    let total: f64 = lengths.iter().sum();
    let mean_d = lengths
        .iter()
        .zip(diameters)
        .map(|(l, d)| l * d)
        .sum::<f64>()
        / total;
    let r_e = cox_equivalent_aspect_ratio(total / mean_d);
    (r_e * r_e - 1.0) / (r_e * r_e + 1.0)
}

/// The per-segment resistances of a fibre with slender-body hydrodynamics (module docs).
/// `lengths` and `diameters` are per segment, m; the caller has checked them (positive,
/// `L / d_i >= MIN_SLENDER_ASPECT_RATIO`). `cell_size`: none for the whole fibre's
/// resistance; with two-way coupling, the size of the cells whose flow carries the fibre's own
/// disturbance beyond the spreading's radius (`drag_two_way.rs`), m, checked by
/// [`crate::check_two_way_cell_size`].
pub(crate) fn slender_body_resistances(
    viscosity: f64,
    lengths: &[f64],
    diameters: &[f64],
    cell_size: Option<f64>,
) -> Vec<ViscousResistance> {
    let total: f64 = lengths.iter().sum();
    let lambda = fiber_shape_factor(lengths, diameters);
    let drag: Vec<(f64, f64)> = diameters
        .iter()
        .map(|d| {
            let whole = cylinder_drag_per_length(viscosity, total / d);
            match cell_size {
                None => whole,
                Some(dx) => crate::drag_two_way::local_drag_per_length(viscosity, dx, *d, whole),
            }
        })
        .collect();
    // Arclength of each centre, and the centre of resistance of the straightened fibre.
    let mut centres = Vec::with_capacity(lengths.len());
    let mut s = 0.0;
    for l in lengths {
        centres.push(s + 0.5 * l);
        s += l;
    }
    let weight: f64 = lengths.iter().zip(&drag).map(|(l, z)| z.0 * l).sum();
    let centre = lengths
        .iter()
        .zip(&drag)
        .zip(&centres)
        .map(|((l, z), c)| z.0 * l * c)
        .sum::<f64>()
        / weight;
    lengths
        .iter()
        .zip(diameters)
        .zip(drag.iter().zip(&centres))
        .map(|((&l, &d), (&(perp, axial), &c))| {
            let own = perp * l.powi(3) / 12.0;
            let offset = c - centre;
            ViscousResistance {
                trans_perp: perp * l,
                trans_axial: axial * l,
                rot_perp: own,
                rot_axial: PI * viscosity * d * d * l,
                strain: own - (1.0 - lambda) * (own + perp * l * offset * offset),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rotational resistance and strain coupling of a straight rigid chain about its centre of
    /// resistance (the sums of the module docs).
    fn chain_sums(r: &[ViscousResistance], lengths: &[f64]) -> (f64, f64, f64) {
        let mut centres = Vec::new();
        let mut s = 0.0;
        for l in lengths {
            centres.push(s + 0.5 * l);
            s += l;
        }
        let w: f64 = r.iter().map(|x| x.trans_perp).sum();
        let c0 = r
            .iter()
            .zip(&centres)
            .map(|(x, c)| x.trans_perp * c)
            .sum::<f64>()
            / w;
        let arm: f64 = r
            .iter()
            .zip(&centres)
            .map(|(x, c)| x.trans_perp * (c - c0).powi(2))
            .sum();
        (
            w,
            arm + r.iter().map(|x| x.rot_perp).sum::<f64>(),
            arm + r.iter().map(|x| x.strain).sum::<f64>(),
        )
    }

    #[test]
    fn a_rigid_chain_has_the_fibre_resistance_for_any_partition() {
        let (eta, total, d) = (1.3, 1.4e-3, 7.8e-6);
        let (perp, _) = cylinder_drag_per_length(eta, total / d);
        let r_e = cox_equivalent_aspect_ratio(total / d);
        let lambda = (r_e * r_e - 1.0) / (r_e * r_e + 1.0);
        for n in [1usize, 2, 5, 10, 40, 60] {
            let lengths = vec![total / n as f64; n];
            let r = slender_body_resistances(eta, &lengths, &vec![d; n], None);
            let (a, c, h) = chain_sums(&r, &lengths);
            assert!((a / (perp * total) - 1.0).abs() < 1e-13, "N {n}: A");
            assert!(
                (c / (perp * total.powi(3) / 12.0) - 1.0).abs() < 1e-12,
                "N {n}: C"
            );
            assert!((h / c - lambda).abs() < 1e-13, "N {n}: H / C");
        }
        // Unequal lengths and diameters: H = lambda C still holds exactly.
        let lengths = [1e-4, 3e-4, 2e-4, 5e-4, 1.5e-4];
        let diameters = [8e-6, 7e-6, 9e-6, 7.5e-6, 8.5e-6];
        let r = slender_body_resistances(eta, &lengths, &diameters, None);
        let (_, c, h) = chain_sums(&r, &lengths);
        assert!((h / c - fiber_shape_factor(&lengths, &diameters)).abs() < 1e-13);
    }

    #[test]
    fn cox_constants_differ_from_the_spheroid_by_a_few_percent() {
        // At r = 180 Cox's cylinder and the slender spheroid (ln 2r -+ 1/2) differ by about 5 %
        // (shared/docs: beyond-the-paper); a check that the constants are the cylinder's.
        let r: f64 = 180.0;
        let (perp, axial) = cylinder_drag_per_length(1.0, r);
        let log = (2.0 * r).ln();
        let spheroid_perp = 4.0 * PI / (log + 0.5);
        let spheroid_axial = 2.0 * PI / (log - 0.5);
        assert!((perp / spheroid_perp - 1.0 - 0.050).abs() < 0.002);
        assert!((axial / spheroid_axial - 1.0 - 0.060).abs() < 0.002);
    }
}
