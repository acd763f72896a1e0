//! The physics terms of a sub-step, one file each: viscous drag (`viscous_drag.rs`), inertial
//! drag (`inertial_drag.rs`), inertia (`inertia.rs`), gravity (`gravity.rs`), bending and
//! twisting (`elasticity.rs`) and loads from outside (`external.rs`).
//!
//! Each term gives, per segment, an explicit part and an implicit part, as OpenFOAM's
//! `ParticleForce::calcCoupled` returns a `forceSuSp`: the load it puts on the segment over the
//! sub-step is `explicit - implicit . (v, w)`, with `(v, w)` the segment's velocity and angular
//! velocity at the end of the sub-step. The explicit part ([`Load`]) is a force and a torque
//! from the state at the start of the sub-step (for the drag: the resistance times the fluid's
//! motion; for inertia: the mass over h times the old velocity); the implicit part
//! ([`Resistance`]) is axisymmetric about the segment axis. The sub-step adds the terms up in a
//! fixed order (`step/substep.rs`, stage 2) and solves for `(v, w)` with the connectivity
//! forces. The bending and twisting torques act between segments: their explicit part is per
//! segment, their implicit part (with implicit bending) couples neighbours and is assembled into
//! the bending system (`step/implicit_bending.rs`).

pub(crate) mod elasticity;
pub(crate) mod external;
pub(crate) mod gravity;
pub(crate) mod inertia;
pub(crate) mod inertial_drag;
pub(crate) mod viscous_drag;

use crate::Vec3;

/// The implicit part of a term on one segment: a resistance `perp (I - zz) + axial zz` to
/// translation, kg/s, and one to rotation, kg m2/s.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Resistance {
    pub trans_perp: f64,
    pub trans_axial: f64,
    pub rot_perp: f64,
    pub rot_axial: f64,
}

impl Resistance {
    /// Adds another term's implicit part.
    #[inline]
    pub(crate) fn add(&mut self, other: &Resistance) {
        self.trans_perp += other.trans_perp;
        self.trans_axial += other.trans_axial;
        self.rot_perp += other.rot_perp;
        self.rot_axial += other.rot_axial;
    }
}

/// The explicit part of a term on one segment: a force, N, and a torque about the centre, N m.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Load {
    pub force: Vec3,
    pub torque: Vec3,
}

/// `perp (I - zz) + axial zz` applied to v, without forming the matrix.
#[inline]
pub(crate) fn axisymmetric_times(perp: f64, axial: f64, z: &Vec3, v: &Vec3) -> Vec3 {
    v * perp + z * ((axial - perp) * z.dot(v))
}
