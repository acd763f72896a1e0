//! Mass and rotational inertia of a solid cylindrical segment (paper Eqs. 22-24).

use crate::{Mat3, Vec3};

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
    #[inline]
    pub(crate) fn tensor(&self, z: &Vec3) -> Mat3 {
        crate::drag_viscous::axisymmetric(self.perp, self.axial, z)
    }
}

/// Time derivative of a body-fixed inertia tensor rotating at `omega`:
/// dI/dt = [omega]x I - I [omega]x (paper Eq. 23).
#[inline]
pub(crate) fn inertia_rate(inertia: &Mat3, omega: &Vec3) -> Mat3 {
    let w = omega.cross_matrix();
    w * inertia - inertia * w
}
