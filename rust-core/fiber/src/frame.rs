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

/// `v / |v|`, computed after scaling by the largest component so that neither a huge (1e200)
/// nor a tiny (1e-200) finite vector overflows or underflows. None for a zero or non-finite
/// vector.
pub fn unit_vector(v: &Vec3) -> Option<Vec3> {
    let m = v.amax();
    if !(m.is_finite() && m > 0.0) {
        return None;
    }
    let scaled = v / m;
    Some(scaled / scaled.norm())
}

/// Gram-Schmidt on (z, x), y = z cross x: removes the round-off drift of repeated rotations.
#[inline]
pub(crate) fn orthonormalize(frame: &mut Mat3) {
    let m = frame.as_slice(); // column-major: x = m[0..3], y = m[3..6], z = m[6..9]
    let (zx, zy, zz) = (m[6], m[7], m[8]);
    let zi = 1.0 / (zx * zx + zy * zy + zz * zz).sqrt();
    let (zx, zy, zz) = (zx * zi, zy * zi, zz * zi);
    let (xx, xy, xz) = (m[0], m[1], m[2]);
    let d = xx * zx + xy * zy + xz * zz;
    let (xx, xy, xz) = (xx - d * zx, xy - d * zy, xz - d * zz);
    let xi = 1.0 / (xx * xx + xy * xy + xz * xz).sqrt();
    let (xx, xy, xz) = (xx * xi, xy * xi, xz * xi);
    *frame = Mat3::new(
        xx,
        zy * xz - zz * xy,
        zx,
        xy,
        zz * xx - zx * xz,
        zy,
        xz,
        zx * xy - zy * xx,
        zz,
    );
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
#[inline]
pub(crate) fn rotation_vector_between(a: &Vec3, b: &Vec3) -> Vec3 {
    let c = a.cross(b);
    let s = c.norm();
    let d = a.dot(b);
    c * angle_over_sine(s, d)
}

/// `atan2(s, d) / s` for `s = |sin| >= 0`, `d = cos`: the factor that turns a cross product into
/// a rotation vector. Small angles (the common case) use the series, which avoids atan2 and is
/// exact to round-off there: atan(t)/t = 1 - t^2/3 + t^4/5 - ..., truncated below 1e-17 for
/// t < 1e-3.
#[inline]
pub(crate) fn angle_over_sine(s: f64, d: f64) -> f64 {
    if d > 0.0 && s < 1e-3 * d {
        let t2 = (s / d) * (s / d);
        (1.0 - t2 / 3.0 + t2 * t2 / 5.0) / d
    } else if s < 1e-300 {
        0.0
    } else {
        s.atan2(d) / s
    }
}

/// The coefficients of Rodrigues' formula for a rotation vector `phi` with `theta2 = |phi|^2`:
/// `v' = v + a (phi x v) + b phi x (phi x v)`, `a = sin(t)/t`, `b = (1 - cos(t))/t^2` (their
/// series for a tiny angle).
#[inline]
pub(crate) fn rodrigues_coefficients(theta2: f64) -> (f64, f64) {
    if theta2 < 1e-16 {
        (1.0 - theta2 / 6.0, 0.5 - theta2 / 24.0)
    } else {
        let theta = theta2.sqrt();
        let (s, c) = theta.sin_cos();
        (s / theta, (1.0 - c) / theta2)
    }
}

/// Rotates the frame by the rotation vector `phi` (axis * angle) with Rodrigues' formula applied
/// to its x and z axes (y follows from them in [`orthonormalize`]), then re-orthonormalises.
#[inline]
pub(crate) fn rotate_frame(frame: &mut Mat3, phi: &Vec3) {
    let (a, b) = rodrigues_coefficients(phi.norm_squared());
    let turn = |v: Vec3| {
        let pv = phi.cross(&v);
        v + pv * a + phi.cross(&pv) * b
    };
    let x = turn(frame.column(0).into_owned());
    let z = turn(frame.column(2).into_owned());
    frame.set_column(0, &x);
    frame.set_column(2, &z);
    orthonormalize(frame);
}

#[cfg(test)]
mod unit_vector_tests {
    use super::*;

    #[test]
    fn huge_and_tiny_vectors_normalise() {
        for v in [
            Vec3::new(1e200, 0.0, 0.0),
            Vec3::new(1e308, 1e308, 0.0),
            Vec3::new(1e-320, 0.0, 0.0),
            Vec3::new(3.0, 4.0, 0.0),
        ] {
            let u = unit_vector(&v).unwrap();
            assert!((u.norm() - 1.0).abs() < 1e-15, "{v:?} -> {u:?}");
            assert!(u.dot(&v) > 0.0);
        }
        assert_eq!(unit_vector(&Vec3::zeros()), None);
        assert_eq!(unit_vector(&Vec3::new(f64::NAN, 0.0, 0.0)), None);
    }
}
