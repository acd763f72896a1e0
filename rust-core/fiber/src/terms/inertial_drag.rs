//! Inertial (form) drag of a segment in cross flow (paper Eqs. 15-19), from integrating the
//! drag `1/2 C_D rho d |v_perp| v_perp` over the slices of the cylinder.
//!
//! Two limits of this form, the paper's (documented in `rust-core/cli/SCENES.md` too):
//! - One speed per segment. The coefficient `c = 1/2 C_D rho d v_perp` of both the force and
//!   the torque takes the cross-flow speed at the segment centre, `|(I - zz)(v_fluid -
//!   v_segment)|` there. A segment turning end over end about its centre in fluid at rest has
//!   `v_perp = 0` and feels no inertial torque, though its ends cross the fluid at `|omega| l/2`;
//!   the slice integral with each slice's own speed would give `C_D rho d l^4 |omega| omega / 64`
//!   for it. So the inertial torque is underestimated where the relative rotation dominates,
//!   `|Omega - omega| l / 2` comparable with or above `v_perp`; the model holds where the relative
//!   motion of the segment is mostly a translation.
//! - No fluid-acceleration force. The force of the undisturbed flow's pressure gradient on the
//!   fluid the segment displaces, `rho_fluid V Du/Dt`, is absent (and with it the added mass,
//!   the history and the lift forces); only the hydrostatic part, buoyancy, is in (with gravity).
//!   `Du/Dt` is zero in simple shear and in a uniform flow, not in an extension (`rate^2 x` in
//!   planar extension) or an unsteady flow, where the missing force is `rho_fluid / rho_fibre`
//!   (0.72 for the default Dacron in water) of the fibre's own inertial force: the inertia terms
//!   are incomplete wherever they matter, that is where the segment's relaxation time `m/(eta l)`
//!   is not small against the flow's time scale.
//!
//! In the sub-step it is part of the drag: its resistance, for the cross-flow speed at the start
//! of the sub-step, adds to the viscous one ([`Drag::add_inertial`]), with the same reference
//! motion, the fluid's (`viscous_drag.rs`).

use super::viscous_drag::Drag;
use crate::fiber::SegmentProps;
use crate::{InertialDrag, Physics, Vec3};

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

/// The inertial resistance of a segment along `z` moving at `relative_velocity` through the
/// fluid (fluid minus segment), when `Physics::inertial_drag` has it on: always (`On`), or
/// (`Auto`) when the segment Reynolds number `rho d v_perp / eta` exceeds
/// `Physics::auto_reynolds`.
#[inline]
pub(crate) fn inertial_resistance(
    physics: &Physics,
    (rho, eta): (f64, f64),
    p: &SegmentProps,
    z: &Vec3,
    relative_velocity: &Vec3,
) -> Option<InertialResistance> {
    let v_perp = match physics.inertial_drag {
        InertialDrag::Off => None,
        InertialDrag::On => Some(cross_flow_speed(z, relative_velocity)),
        InertialDrag::Auto => {
            let v_perp = cross_flow_speed(z, relative_velocity);
            (rho * p.diameter * v_perp > physics.auto_reynolds * eta).then_some(v_perp)
        }
    }?;
    Some(InertialResistance::new(
        physics.drag_coefficient,
        rho,
        p.length,
        p.diameter,
        v_perp,
    ))
}

impl Drag {
    /// Adds the inertial drag: to the perpendicular resistances, and (Eq. 19) to the strain
    /// coupling as much as to the perpendicular rotational resistance.
    #[inline]
    pub(crate) fn add_inertial(&mut self, r: &InertialResistance) {
        self.resistance.trans_perp += r.trans_perp;
        self.resistance.rot_perp += r.rot_perp;
        self.strain_coupling += r.rot_perp;
    }
}
