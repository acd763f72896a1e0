//! Mass and rotational inertia of a solid cylindrical segment (paper Eqs. 22-24), and the
//! inertia term of a sub-step of length h: implicit `m/h` and `I/h`, explicit `m/h v_old` and
//! `I/h w_old` minus the gyroscopic torque.

use super::{axisymmetric_times, Load, Resistance};
#[cfg(test)]
use crate::Mat3;
use crate::{SegmentState, Vec3};

/// Mass properties of one segment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct SegmentInertia {
    /// Mass, kg.
    pub mass: f64,
    /// Moment of inertia about a transverse axis through the centre, kg m2:
    /// m (3 r^2 + l^2) / 12.
    pub perp: f64,
    /// Moment of inertia about the segment axis, kg m2: m r^2 / 2.
    pub axial: f64,
}

impl SegmentInertia {
    pub(crate) fn cylinder(density: f64, length: f64, diameter: f64) -> Self {
        let r = 0.5 * diameter;
        let mass = density * std::f64::consts::PI * r * r * length;
        SegmentInertia {
            mass,
            perp: mass * (3.0 * r * r + length * length) / 12.0,
            axial: 0.5 * mass * r * r,
        }
    }

    /// The inertia tensor in the global frame for a segment along `z`.
    #[cfg(test)]
    pub(crate) fn tensor(&self, z: &Vec3) -> Mat3 {
        crate::drag_viscous::axisymmetric(self.perp, self.axial, z)
    }
}

/// The inertia term of a segment along `z` in state `st` for a sub-step of length `h`:
/// `(m/h)(v - v_old)` and `(I/h)(w - w_old) + (dI/dt) w_old`, as implicit and explicit parts.
///
/// The gyroscopic term (dI/dt) w = (I_a - I_p) (z.w) (w x z) (Eq. 23) is taken at the old
/// angular velocity. Applied to the new one, as (dI/dt)_{n-1} w_n, it couples w_n with a matrix
/// that is singular at |w| h = sqrt(I_a / I_p) when drag is small (a pendulum, a fibre in air),
/// although (dI/dt) w vanishes for every w normal to the axis.
#[inline]
pub(crate) fn inertia_term(
    inertia: &SegmentInertia,
    h: f64,
    z: &Vec3,
    st: &SegmentState,
) -> (Resistance, Load) {
    let m_h = inertia.mass / h;
    let (ip, ia) = (inertia.perp / h, inertia.axial / h);
    let w = &st.angular_velocity;
    let implicit = Resistance {
        trans_perp: m_h,
        trans_axial: m_h,
        rot_perp: ip,
        rot_axial: ia,
    };
    let explicit = Load {
        force: st.velocity * m_h,
        torque: axisymmetric_times(ip, ia, z, w)
            - w.cross(z) * ((inertia.axial - inertia.perp) * z.dot(w)),
    };
    (implicit, explicit)
}

/// Time derivative of the inertia tensor of a segment along `z` rotating at `omega`
/// (paper Eq. 23): dI/dt = [omega]x I - I [omega]x, which for the axisymmetric
/// I = I_perp (1 - zz) + I_axial zz is (I_axial - I_perp) (u z^T + z u^T), u = omega x z.
#[cfg(test)]
pub(crate) fn inertia_rate(inertia: &SegmentInertia, z: &Vec3, omega: &Vec3) -> Mat3 {
    let u = omega.cross(z);
    let uz = u * z.transpose();
    (uz + uz.transpose()) * (inertia.axial - inertia.perp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_rate_is_the_commutator() {
        let m = SegmentInertia::cylinder(1380.0, 1e-3, 1e-4);
        let z = Vec3::new(0.3, -0.5, 0.8).normalize();
        let w = Vec3::new(1.0, 2.0, -0.7);
        let i = m.tensor(&z);
        let k = w.cross_matrix();
        let expected = k * i - i * k;
        let got = inertia_rate(&m, &z, &w);
        assert!((expected - got).abs().max() < 1e-12 * expected.abs().max());
        // The gyroscopic torque the step uses: (dI/dt) w = (I_a - I_p) (z.w) (w x z).
        let gyro = w.cross(&z) * ((m.axial - m.perp) * z.dot(&w));
        assert!((got * w - gyro).norm() < 1e-12 * gyro.norm());
    }
}
