//! Bending and twisting torques at the joints (paper Eqs. 20-21), with angles from cross and
//! dot products so that they stay accurate at the 1e-8 rad a stiff fibre bends by.
//!
//! In the sub-step ([`Fiber::joint_torques`], stage 1 of `step/substep.rs`) the torques of the
//! state at the start are the explicit part, per segment. With implicit bending the bend is
//! also linearised (`step/implicit_bending.rs`), and with the implicit twist the part of the
//! twisting torque along the segment axes is left to the spin solve: those implicit parts
//! couple neighbouring segments and are assembled with the connectivity forces.

use crate::fiber::Fiber;
use crate::frame::{angle_over_sine, rotation_vector_between};
use crate::step::implicit_bending::bend_linearisation;
use crate::step::workspace::Workspace;
use crate::step::Scheme;
use crate::{Mat3, Vec3};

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

impl Fiber {
    /// Stage 1 of the sub-step: the explicit elastic torques of the state at the start, per
    /// segment, into `work.torque`; with implicit bending each joint's linearised stiffness
    /// `k_b D` into `work.bend_stiffness`; with the implicit twist each joint's twist angle and
    /// the line of centres' projections on the two axes (`work.twist*`), the axial part of the
    /// twisting torque left out of `work.torque`.
    pub(crate) fn joint_torques(&self, twisting: bool, scheme: Scheme, work: &mut Workspace) {
        for t in work.torque.iter_mut() {
            *t = Vec3::zeros();
        }
        for j in 0..self.joints.len() {
            let joint = &self.joints[j];
            let rest = if joint.straight {
                self.states[j].frame
            } else {
                self.states[j].frame * joint.rest_rotation
            };
            let next = &self.states[j + 1];
            let bend = bend_vector(&rest, &next.frame) * joint.k_bend;
            if scheme.implicit_bending {
                let z_rest = rest.column(2).into_owned();
                work.bend_stiffness[j] = bend_linearisation(&next.axis(), &z_rest) * joint.k_bend;
            }
            work.torque[j + 1] += bend;
            work.torque[j] -= bend;
            if twisting && joint.k_twist > 0.0 {
                let c = line_of_centres(&self.states[j].position, &next.position);
                let alpha = twist_angle(&rest, &next.frame, &c);
                let t = c * (joint.k_twist * alpha);
                if scheme.implicit_twist {
                    // Only the part normal to each segment's axis stays explicit; the axial
                    // part is solved with the spins.
                    let (z0, z1) = (self.states[j].axis(), next.axis());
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
}
