//! Segment frames: rotations, the joint's equilibrium rotation, re-orthonormalisation.

use crate::{Mat3, Vec3};

/// Rotation by `angle` about the local z axis.
pub(crate) fn rot_z(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Rotation by `angle` about the local y axis.
pub(crate) fn rot_y(angle: f64) -> Mat3 {
    let (s, c) = angle.sin_cos();
    Mat3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// The equilibrium frame of segment i+1 relative to segment i: twist about z, then bend about
/// the twisted y (intrinsic rotations, so they multiply on the right).
pub(crate) fn joint_rotation(twist: f64, bend: f64) -> Mat3 {
    rot_z(twist) * rot_y(bend)
}

/// Rotation by the rotation vector `phi` (axis * angle), Rodrigues' formula; exact for any
/// angle and orthonormal to round-off.
pub(crate) fn rotation_from_vector(phi: &Vec3) -> Mat3 {
    let theta2 = phi.norm_squared();
    let k = phi.cross_matrix();
    if theta2 < 1e-16 {
        // Series to second order; the error is below round-off at these angles.
        return Mat3::identity() + k + k * k * 0.5;
    }
    let theta = theta2.sqrt();
    let (s, c) = theta.sin_cos();
    Mat3::identity() + k * (s / theta) + k * k * ((1.0 - c) / theta2)
}

/// Gram-Schmidt on (z, x), y = z cross x: removes the round-off drift of repeated rotations.
pub(crate) fn orthonormalize(frame: &mut Mat3) {
    let z = frame.column(2).normalize();
    let x0 = frame.column(0).into_owned();
    let x = (x0 - z * z.dot(&x0)).normalize();
    let y = z.cross(&x);
    frame.set_column(0, &x);
    frame.set_column(1, &y);
    frame.set_column(2, &z);
}

/// A right-handed frame with z along `z` and x as close as possible to `x_hint`.
pub(crate) fn frame_from_axis(z: &Vec3, x_hint: &Vec3) -> Mat3 {
    let z = z.normalize();
    let mut x = x_hint - z * z.dot(x_hint);
    if x.norm() < 1e-9 {
        let alt = if z.x.abs() < 0.9 {
            Vec3::x()
        } else {
            Vec3::y()
        };
        x = alt - z * z.dot(&alt);
    }
    let x = x.normalize();
    let y = z.cross(&x);
    Mat3::from_columns(&[x, y, z])
}

/// The angle between unit vectors a and b and the unit axis of the rotation from a to b, as the
/// rotation vector `angle * axis`. Accurate at tiny angles (a stiff fibre bends by 1e-8 rad),
/// where arccos of the dot product loses every digit.
pub(crate) fn rotation_vector_between(a: &Vec3, b: &Vec3) -> Vec3 {
    let c = a.cross(b);
    let s = c.norm();
    let d = a.dot(b);
    if s < 1e-300 {
        return Vec3::zeros();
    }
    c * (s.atan2(d) / s)
}
