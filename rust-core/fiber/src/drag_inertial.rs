//! Inertial (form) drag of a segment in cross flow (paper Eqs. 15-19), from integrating the
//! drag `1/2 C_D rho d |v_perp| v_perp` over the slices of the cylinder.

use crate::Vec3;

/// Linearised inertial resistance of one segment for the current cross-flow speed: the
/// translational coefficient multiplies (I - zz), the rotational one (I - zz) and the strain
/// coupling z x (E z).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub(crate) struct InertialResistance {
    /// 1/2 C_D rho d l v_perp, kg/s (Eq. 17).
    pub trans_perp: f64,
    /// 1/24 C_D rho d l^3 v_perp, kg m2/s (Eqs. 18 and 19).
    pub rot_perp: f64,
}

/// The cross-flow speed |(I - zz)(v_fluid - v_segment)|.
#[inline]
pub(crate) fn cross_flow_speed(z: &Vec3, relative_velocity: &Vec3) -> f64 {
    (relative_velocity - z * z.dot(relative_velocity)).norm()
}

impl InertialResistance {
    /// For a segment of length `l` and diameter `d` in a fluid of density `rho`.
    ///
    /// The slice integral gives the torque `c l^3/12 [(I - zz)(Omega - omega) + z x (E z)]`
    /// with `c = 1/2 C_D rho d v_perp`: the strain coupling enters with the same sign as the
    /// viscous one (a slender body follows the flow), which fixes the sign convention of the
    /// paper's Eq. (19).
    #[inline]
    pub(crate) fn new(drag_coefficient: f64, rho: f64, l: f64, d: f64, v_perp: f64) -> Self {
        let c = 0.5 * drag_coefficient * rho * d * v_perp;
        InertialResistance {
            trans_perp: c * l,
            rot_perp: c * l * l * l / 12.0,
        }
    }
}
