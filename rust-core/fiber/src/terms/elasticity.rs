//! Bending and twisting torques at the joints (paper Eqs. 20-21), with angles from cross and
//! dot products so that they stay accurate at the 1e-8 rad a stiff fibre bends by.
//!
//! In the sub-step ([`joint_torques`], stage 1 of `step/substep.rs`) the torques of the state
//! at the start are the explicit part, per segment. With implicit bending the bend is also
//! linearised ([`bend_linearisation`], derived in `step/implicit_bending.rs`), and with the
//! implicit twist the part of the twisting torque along the segment axes is left to the spin
//! solve: those implicit parts couple neighbouring segments and are assembled with the
//! connectivity forces.

use crate::frame::{angle_over_sine, rotation_vector_between};
use crate::step::workspace::Workspace;
use crate::step::Scheme;
use crate::{Mat3, SegmentState, Vec3};

/// Constants of one joint (between segments j and j+1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Joint {
    /// Bending constant k_b = E (I_j + I_{j+1}) / (l_j + l_{j+1}), N m/rad. At a clamped
    /// neighbour, which does not bend, the free segment's half alone: E I / (l / 2).
    pub k_bend: f64,
    /// Twisting constant k_t = G (J_j + J_{j+1}) / (l_j + l_{j+1}), N m/rad.
    pub k_twist: f64,
    /// Equilibrium frame of segment j+1 relative to segment j's frame.
    pub rest_rotation: Mat3,
    /// The rest rotation is the identity (a straight, untwisted joint): skip the product.
    pub straight: bool,
}

/// The bend of joint j: the rotation vector that takes segment j+1's axis to its equilibrium
/// axis (its norm is the bend angle). `rest` is the equilibrium frame of segment j+1.
#[inline]
pub(crate) fn bend_vector(rest: &Mat3, frame_next: &Mat3) -> Vec3 {
    rotation_vector_between(
        &frame_next.column(2).into_owned(),
        &rest.column(2).into_owned(),
    )
}

/// The signed twist of joint j about the unit line of centres `c`: the angle from segment
/// j+1's y axis to its equilibrium y axis, both projected normal to `c`.
#[inline]
pub(crate) fn twist_angle(rest: &Mat3, frame_next: &Mat3, c: &Vec3) -> f64 {
    let project = |y: Vec3| y - c * c.dot(&y);
    let y = project(frame_next.column(1).into_owned());
    let y_rest = project(rest.column(1).into_owned());
    let sine = y.cross(&y_rest).dot(c);
    sine * angle_over_sine(sine.abs(), y.dot(&y_rest))
}

/// The unit vector from one centre to the next.
#[inline]
pub(crate) fn line_of_centres(centre_prev: &Vec3, centre_next: &Vec3) -> Vec3 {
    (centre_next - centre_prev).normalize()
}

/// Stage 1 of the sub-step: the explicit elastic torques of the chain's `states` at the start,
/// per segment, into `work.torque`; with implicit bending each joint's linearised stiffness
/// `k_b D` into `work.bend_stiffness`; with the implicit twist each joint's twist angle and the
/// line of centres' projections on the two axes (`work.twist*`), the axial part of the twisting
/// torque left out of `work.torque`.
pub(crate) fn joint_torques(
    joints: &[Joint],
    states: &[SegmentState],
    twisting: bool,
    scheme: Scheme,
    work: &mut Workspace,
) {
    for t in work.torque.iter_mut() {
        *t = Vec3::zeros();
    }
    for j in 0..joints.len() {
        let joint = &joints[j];
        let rest = if joint.straight {
            states[j].frame
        } else {
            states[j].frame * joint.rest_rotation
        };
        let next = &states[j + 1];
        let bend = bend_vector(&rest, &next.frame) * joint.k_bend;
        if scheme.implicit_bending {
            let z_rest = rest.column(2).into_owned();
            work.bend_stiffness[j] = bend_linearisation(&next.axis(), &z_rest) * joint.k_bend;
        }
        work.torque[j + 1] += bend;
        work.torque[j] -= bend;
        if twisting && joint.k_twist > 0.0 {
            let c = line_of_centres(&states[j].position, &next.position);
            let alpha = twist_angle(&rest, &next.frame, &c);
            let t = c * (joint.k_twist * alpha);
            if scheme.implicit_twist {
                // Only the part normal to each segment's axis stays explicit; the axial
                // part is solved with the spins.
                let (z0, z1) = (states[j].axis(), next.axis());
                work.twist[j] = alpha;
                work.twist_axis_prev[j] = z0.dot(&c);
                work.twist_axis_next[j] = z1.dot(&c);
                work.torque[j + 1] += t - z1 * z1.dot(&t);
                work.torque[j] -= t - z0 * z0.dot(&t);
            } else {
                work.torque[j + 1] += t;
                work.torque[j] -= t;
            }
        }
    }
}

/// The symmetric linearisation D of the bend vector of a joint (see the module docs):
/// `d bend ~= D (eps_rest - eps_next)` for small rotations `eps` of the equilibrium axis
/// `z_rest` and of the next segment's axis `z_next`.
#[inline]
pub(crate) fn bend_linearisation(z_next: &Vec3, z_rest: &Vec3) -> Mat3 {
    let c = z_next.cross(z_rest);
    let s = c.norm();
    let d = z_next.dot(z_rest);
    let mean_projection =
        Mat3::identity() - 0.5 * (z_next * z_next.transpose() + z_rest * z_rest.transpose());
    if s < 1e-12 {
        // Straight (or folded back, where the bend direction is undefined): the projection.
        return mean_projection;
    }
    let theta_over_s = angle_over_sine(s, d);
    // f = (1 - theta/s)/s^2, -1/6 - 3 s^2/40 ... for small s (d > 0).
    let f = if d > 0.0 && s < 1e-4 {
        -1.0 / 6.0
    } else {
        (1.0 - theta_over_s) / (s * s)
    };
    c * c.transpose() * f + mean_projection * theta_over_s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// D agrees with finite differences of the bend vector in d theta at every angle, and in
    /// the relative rotation of a straight joint.
    #[test]
    fn linearisation_matches_finite_differences() {
        let mut rng = fiberfoam_reference::SeededRng::new(3);
        let rot = |phi: &Vec3, v: &Vec3| nalgebra::Rotation3::new(*phi) * v;
        for &angle in &[0.0, 1e-6, 0.1, 0.7, 1.5] {
            let a = Vec3::new(0.0, 0.0, 1.0);
            let b = rot(&Vec3::new(0.0, angle, 0.0), &a);
            let dm = bend_linearisation(&a, &b);
            for _ in 0..5 {
                let eps = Vec3::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                ) * 1e-7;
                // Rotate the rest axis only (a relative rotation).
                let moved = rotation_vector_between(&a, &rot(&eps, &b));
                let base = rotation_vector_between(&a, &b);
                let fd = moved - base;
                let lin = dm * eps;
                if angle == 0.0 || angle == 1e-6 {
                    assert!(
                        (fd - lin).norm() < 1e-3 * eps.norm(),
                        "{angle}: {fd} vs {lin}"
                    );
                } else {
                    // The bend angle's change is exact.
                    let n = base.normalize();
                    assert!(
                        (fd.dot(&n) - lin.dot(&n)).abs() < 1e-4 * eps.norm(),
                        "{angle}: {} vs {}",
                        fd.dot(&n),
                        lin.dot(&n)
                    );
                }
            }
            // Symmetric positive semi-definite.
            assert!((dm - dm.transpose()).amax() < 1e-15);
            let eig = dm.symmetric_eigenvalues();
            assert!(eig.iter().all(|&e| e > -1e-12), "{eig}");
        }
    }
}
