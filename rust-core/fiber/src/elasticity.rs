//! Bending and twisting torques at the joints (paper Eqs. 20-21), with angles from cross and
//! dot products so that they stay accurate at the 1e-8 rad a stiff fibre bends by.

use crate::frame::{angle_over_sine, rotation_vector_between};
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
