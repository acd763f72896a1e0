//! What a host spreads on its mesh for two-way coupling: each segment's impulse, with the
//! segments' own moments (their drag torques and the lines of their axial drag) carried as
//! forces at the segment centres.
//!
//! # Why the moments must reach the fluid
//! A host spreads forces at points (the segment centres). The segments' drag torques
//! ([`SegmentReaction::angular_impulse`]) are the part of the fibre's force distribution that
//! points cannot hold: the line of force along each segment, and the end correction that gives
//! a straight fibre Jeffery's period for Cox's aspect ratio (`drag_slender_body.rs`, the
//! `(1 - lambda)` of the strain coupling). A torque-free fibre's forces have a moment about its
//! centre equal and opposite to the sum of those torques. Spread without them, the fluid
//! receives that moment, a rotlet that is not there: it turns the fluid round the fibre with
//! the fibre. In a shear flow the fibre aligned with the flow turns at `gamma / (r_e^2 + 1)`
//! only, and a spurious rotation of a thousandth of gamma shortens its half period by a tenth at
//! r = 20: measured, 0.871 of Jeffery's at L/dx 4, 0.706 at L/dx 8 (`tools/sweep-two-way-period.sh`).
//! A segment's axial line (the axial drag of a rigid segment in a strain, which sums to zero
//! along it) is a first moment too: left out, the fluid receives `1 - 1/N^2` of the fibre's
//! stresslet, and a suspension's wall stress falls short of its particle stress by as much.
//!
//! # The carrying forces
//! Two parts of the segments' own moments go to the fluid, each as forces at the segment
//! centres that are linear in the offset `r_k` from the fibre's centre of resistance
//! `sum w_k x_k / sum w_k`, the shape of a straight fibre's own line of drag; `w_k` is the
//! transverse translational resistance of segment k (kg, the time integral of
//! `zeta_perp l_k`), the moments are the fluid's side:
//! - the angular impulse `J = sum_i J_i`, distributed like the drag of a rigid rotation,
//!   ```text
//!   f_k = w_k W x r_k,   W = Theta^+ J,   Theta = sum_k w_k (|r_k|^2 I - r_k r_k^T);
//!   ```
//!   then `sum f_k = 0` and `sum r_k x f_k = J`. For a straight fibre Theta is singular along
//!   the fibre: J's part along it is the axial spin, of order `eta d^2 l`, which no force at
//!   the axis holds. `Theta^+` takes `1 / lambda` for the eigenvalues above a hundredth of the
//!   largest and `lambda / tau^2` below (tau that hundredth): continuous as a fibre straightens,
//!   and never more than `1 / tau`, so that the spin of a nearly straight fibre does not come
//!   back as large forces on a short lever arm;
//! - the axial lines `D_i` ([`SegmentReaction::axial_dipole`], the moment `D_i z_i z_i`), as
//!   axial forces along the fibre's principal axis p (the largest eigenvector of
//!   `sum w_k r_k r_k^T`, eigenvalue `lambda_p`):
//!   `f_k = w_k (p . r_k) D p / lambda_p`, `D = sum_i D_i (z_i . p)^2`, with the moment `D p p`.
//!
//! For a straight fibre the first moment the fluid then receives from these forces is that of
//! the segments' own lines, `sum_i z_i (x) (J_i x z_i) + D_i z_i z_i`: its symmetric part is
//! the segments' own share of the stresslet (`stresslet.rs`).
//!
//! # Why this distribution
//! A straight rigid fibre in a linear flow, torque-free on its Jeffery orbit, feels transverse
//! forces `zeta_perp l_k s_k (w x p - (L p)_perp)`: linear in s, of the same shape as the
//! carrying forces and with the opposite moment. Together they cancel: the fluid receives the
//! axial forces of the stresslet and no transverse force at all, as slender-body theory gives
//! for a torque-free fibre (its transverse forces are the O(1 / r_e^2) end correction). The fluid
//! then has no disturbance of the fibre's rotation to give back, and the two-way fibre keeps
//! the one-way orbit: T/2 over Jeffery + Cox 0.9971 at L/dx 4 and 0.9929 at L/dx 8 (r = 20;
//! 0.8714 and 0.7062 with the torques left out), 1.0000 at r = 180 (docs/two-way.md, where
//! L/dx 16 at the drag's limits is 2.5 % short). Carried instead by
//! pairs of forces on each segment's neighbours, the end segments' pairs make end forces that
//! the line's forces do not cancel: 0.9082 at L/dx 4. The first moment the fluid receives is
//! then the fibre's stresslet (its symmetric part) for a straight fibre, the segments' own
//! moments included: the particle stress is what the fluid feels.
//!
//! # Limits
//! - A bent fibre's torques are carried as a rigid body's, and its axial lines along its
//!   principal axis: its segments' own moments are small (the segment's line, `1/N^2` of the
//!   fibre's rotational resistance, and the end correction, `2 / r_e^2`), so that the shape
//!   matters little. The symmetric part of what it receives is then not exactly its segments'
//!   share of the stresslet; a fibre closed into a ring has no principal axis to carry its
//!   axial lines along.
//! - A fibre of one segment has no lever arm: nothing is carried, and the fluid misses its
//!   torque (two-way coupling wants segments no longer than half a cell anyway).
//! - The weights are the transverse resistances: for a fibre of uneven diameter the carried
//!   axial forces are shaped by them, not by the axial ones (the logarithms differ little).
//! - Clamped segments book nothing and carry nothing.

use crate::step::reaction::SegmentReaction;
use crate::{Mat3, SegmentState, Vec3};

/// Writes into `out` (cleared first, one per segment) the impulse to spread at each segment
/// centre: the segment's own `impulse` plus its share of the fibre's own moments carried as
/// forces (module docs), N s. `reactions` and `states` are one fibre's, segment by segment; an
/// empty `reactions` (booking off) gives zeros.
pub fn impulses_with_carried_moments(
    reactions: &[SegmentReaction],
    states: &[SegmentState],
    out: &mut Vec<Vec3>,
) {
    out.clear();
    if reactions.len() != states.len() {
        out.resize(states.len(), Vec3::zeros());
        return;
    }
    out.extend(reactions.iter().map(|r| r.impulse));
    let weights = || {
        reactions.iter().zip(states).map(|(r, s)| {
            let z = s.axis();
            // The transverse resistance: half of what the trace has beyond the axial part
            0.5 * (r.coefficient.trace() - z.dot(&(r.coefficient * z)))
        })
    };
    let total: f64 = weights().sum();
    if total.is_nan() || total <= 0.0 {
        return;
    }
    let centre = weights()
        .zip(states)
        .map(|(w, s)| s.position * w)
        .sum::<Vec3>()
        / total;
    let mut theta = Mat3::zeros();
    let mut angular = Vec3::zeros();
    for ((w, s), r) in weights().zip(states).zip(reactions) {
        let arm = s.position - centre;
        theta += (Mat3::identity() * arm.norm_squared() - arm * arm.transpose()) * w;
        angular += r.angular_impulse;
    }
    // Theta = tr(R) I - R: its smallest eigenvector is R's largest, the principal axis
    let eigen = theta.symmetric_eigen();
    let largest = eigen.eigenvalues.max();
    if largest.is_nan() || largest <= 0.0 {
        return; // one segment, or all at one point: no lever arm
    }
    let tau = 1e-2 * largest;
    let mut rate = Vec3::zeros();
    for (k, &lambda) in eigen.eigenvalues.iter().enumerate() {
        let v = eigen.eigenvectors.column(k);
        let inverse = if lambda >= tau {
            1.0 / lambda
        } else {
            lambda.max(0.0) / (tau * tau)
        };
        rate += v * (v.dot(&angular) * inverse);
    }
    let smallest = eigen.eigenvalues.imin();
    let axis: Vec3 = eigen.eigenvectors.column(smallest).into_owned();
    let along = eigen.eigenvalues.sum() / 2.0 - eigen.eigenvalues[smallest];
    let dipole: f64 = reactions
        .iter()
        .zip(states)
        .map(|(r, s)| r.axial_dipole * s.axis().dot(&axis).powi(2))
        .sum();
    let stretch = if along > 0.0 { dipole / along } else { 0.0 };
    for ((f, w), s) in out.iter_mut().zip(weights()).zip(states) {
        let arm = s.position - centre;
        *f += (rate.cross(&arm) + axis * (axis.dot(&arm) * stretch)) * w;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn state(position: Vec3, axis: Vec3) -> SegmentState {
        let z = axis.normalize();
        let x = if z.x.abs() < 0.9 {
            Vec3::x()
        } else {
            Vec3::y()
        };
        let x = (x - z * z.dot(&x)).normalize();
        let y = z.cross(&x);
        SegmentState {
            position,
            frame: Mat3::from_columns(&[x, y, z]),
            velocity: Vec3::zeros(),
            angular_velocity: Vec3::zeros(),
        }
    }

    fn reaction(impulse: Vec3, angular: Vec3, axis: &Vec3, perp: f64, par: f64) -> SegmentReaction {
        let z = axis.normalize();
        SegmentReaction {
            impulse,
            angular_impulse: angular,
            coefficient: Mat3::from_diagonal_element(perp) + z * z.transpose() * (par - perp),
            angular_coefficient: Mat3::zeros(),
            axial_dipole: 0.0,
        }
    }

    #[test]
    fn a_bent_fibre_keeps_its_impulse_and_carries_its_angular_impulse() {
        // Five segments on a bent, uneven line (not in a plane), with unequal resistances,
        // torques and axial lines
        let points = [
            Vec3::new(0.0, 0.0, 0.0),
            Vec3::new(1.0, 0.2, 0.0),
            Vec3::new(2.0, 0.1, 0.3),
            Vec3::new(2.7, -0.5, 0.6),
            Vec3::new(3.1, -1.2, 0.7),
        ];
        let states: Vec<_> = (0..5)
            .map(|k| {
                let next = if k < 4 {
                    points[k + 1]
                } else {
                    points[4] * 2.0 - points[3]
                };
                state(points[k], next - points[k])
            })
            .collect();
        let reactions: Vec<_> = (0..5)
            .map(|k| {
                let t = k as f64;
                let mut r = reaction(
                    Vec3::new(0.1 * t, -0.2, 0.05 * t * t),
                    Vec3::new(0.3 - 0.1 * t, 0.02 * t, -0.4 + 0.2 * t),
                    &states[k].axis(),
                    1.0 + 0.3 * t,
                    0.5 + 0.1 * t,
                );
                r.axial_dipole = 0.1 - 0.07 * t;
                r
            })
            .collect();
        let mut out = Vec::new();
        impulses_with_carried_moments(&reactions, &states, &mut out);
        let carried: Vec<Vec3> = out
            .iter()
            .zip(&reactions)
            .map(|(f, r)| f - r.impulse)
            .collect();
        let sum = carried.iter().sum::<Vec3>();
        assert!(sum.norm() < 1e-14, "{sum}");
        // About any point: the segments' angular impulses (the fibre is bent in three
        // dimensions, well above the straight limit of Theta^+)
        let about = Vec3::new(0.3, -2.0, 1.0);
        let torque = carried
            .iter()
            .zip(&states)
            .map(|(f, s)| (s.position - about).cross(f))
            .sum::<Vec3>();
        let angular = reactions.iter().map(|r| r.angular_impulse).sum::<Vec3>();
        assert!(
            (torque - angular).norm() < 1e-12 * angular.norm(),
            "{torque} {angular}"
        );
    }

    #[test]
    fn a_straight_fibre_carries_its_axial_lines_as_axial_forces() {
        let p = Vec3::new(0.0, 0.6, 0.8);
        let s = |k: usize| k as f64 * 0.25 - 0.5;
        let states: Vec<_> = (0..5).map(|k| state(p * s(k), p)).collect();
        let reactions: Vec<_> = (0..5)
            .map(|k| {
                let mut r = reaction(Vec3::zeros(), Vec3::zeros(), &p, 2.0, 1.0);
                r.axial_dipole = 0.01 * (k as f64 + 1.0);
                r
            })
            .collect();
        let mut out = Vec::new();
        impulses_with_carried_moments(&reactions, &states, &mut out);
        let total: f64 = reactions.iter().map(|r| r.axial_dipole).sum();
        let second: f64 = (0..5).map(|k| 2.0 * s(k) * s(k)).sum();
        for (k, f) in out.iter().enumerate() {
            let expected = p * (2.0 * s(k) * total / second);
            assert!((f - expected).norm() < 1e-15, "segment {k}: {f} {expected}");
        }
    }

    #[test]
    fn a_torque_free_straight_fibre_on_its_orbit_gives_the_fluid_no_transverse_force() {
        // A straight uniform fibre along p whose transverse forces are linear in s and balanced
        // by its torques: what is spread has no transverse part
        let p = Vec3::new(1.0, 1.0, 0.0).normalize();
        let n = Vec3::new(-1.0, 1.0, 0.0).normalize();
        let segments = 8;
        let (perp, par) = (2.0, 1.0);
        let s = |k: usize| (k as f64 + 0.5) / segments as f64 - 0.5;
        let states: Vec<_> = (0..segments).map(|k| state(p * s(k), p)).collect();
        // Transverse force on the fluid perp s_k g n, axial ones along p; the torques carry
        // minus the forces' moment
        let g = 0.7;
        let moment: f64 = (0..segments).map(|k| perp * s(k) * s(k) * g).sum();
        let reactions: Vec<_> = (0..segments)
            .map(|k| {
                let axial = p * (0.4 * s(k));
                let torque = p.cross(&n) * (-moment / segments as f64);
                reaction(n * (perp * s(k) * g) + axial, torque, &p, perp, par)
            })
            .collect();
        let mut out = Vec::new();
        impulses_with_carried_moments(&reactions, &states, &mut out);
        for (k, f) in out.iter().enumerate() {
            let transverse = f - p * p.dot(f);
            assert!(transverse.norm() < 1e-12, "segment {k}: {transverse}");
            assert!((p.dot(f) - 0.4 * s(k)).abs() < 1e-12, "segment {k}: {f}");
        }
    }

    #[test]
    fn one_segment_or_no_booking_carries_nothing() {
        let z = Vec3::z();
        let states = vec![state(Vec3::new(1.0, 2.0, 3.0), z)];
        let reactions = vec![reaction(Vec3::x(), Vec3::y(), &z, 1.0, 0.5)];
        let mut out = Vec::new();
        impulses_with_carried_moments(&reactions, &states, &mut out);
        assert_eq!(out, vec![Vec3::x()]);
        impulses_with_carried_moments(&[], &states, &mut out);
        assert_eq!(out, vec![Vec3::zeros()]);
    }
}
