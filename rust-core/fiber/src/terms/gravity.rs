//! Gravity: the weight of a segment minus its buoyancy, `(rho_fibre - rho_fluid) V g`, an
//! explicit force with no implicit part (`Physics::gravity`; off by default).

use crate::Vec3;

/// The force of gravity on a segment of buoyant mass `buoyant_mass`, kg (`SegmentProps`).
#[inline]
pub(crate) fn gravity_force(g: &Vec3, buoyant_mass: f64) -> Vec3 {
    g * buoyant_mass
}
