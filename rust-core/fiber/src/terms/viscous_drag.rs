//! Viscous drag: the fluid's resistance to a segment moving through it, the implicit part the
//! resistance itself, the explicit part the resistance times the fluid's motion at the centre
//! (its velocity, its angular velocity, and the strain coupling `z x (E z)` that turns a slender
//! body with the flow). The coefficients are per segment, fixed when the fibre is built:
//! `drag_viscous.rs` (the paper's Kim & Karrila spheroid with Cox's ratio, `segments`) or
//! `drag_slender_body.rs` (the whole fibre's slender-body resistance shared, the default).
//! Inertial drag (`inertial_drag.rs`) adds to the same resistance before its explicit part is
//! formed, so that the drag is one term with one reference motion, the fluid's.

use super::{axisymmetric_times, Load, Resistance};
use crate::drag_viscous::ViscousResistance;
use crate::{FlowSample, Mat3, Vec3};

/// The fluid's motion at a segment centre.
#[derive(Clone, Copy, Debug)]
pub(crate) struct FluidMotion {
    /// Velocity u, m/s.
    pub velocity: Vec3,
    /// Angular velocity, half the vorticity, rad/s.
    pub rotation: Vec3,
    /// Strain rate E = (L + L^T)/2, 1/s.
    pub strain: Mat3,
}

impl FluidMotion {
    #[inline]
    pub(crate) fn of(sample: &FlowSample) -> FluidMotion {
        let grad = &sample.gradient;
        FluidMotion {
            velocity: sample.velocity,
            rotation: 0.5
                * Vec3::new(
                    grad[(2, 1)] - grad[(1, 2)],
                    grad[(0, 2)] - grad[(2, 0)],
                    grad[(1, 0)] - grad[(0, 1)],
                ),
            strain: 0.5 * (grad + grad.transpose()),
        }
    }
}

/// The drag of one segment in one sub-step: its resistance and the coefficient of its strain
/// coupling, kg m2/s.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Drag {
    pub resistance: Resistance,
    pub strain_coupling: f64,
}

impl Drag {
    /// The viscous drag alone.
    #[inline]
    pub(crate) fn viscous(r: &ViscousResistance) -> Drag {
        Drag {
            resistance: Resistance {
                trans_perp: r.trans_perp,
                trans_axial: r.trans_axial,
                rot_perp: r.rot_perp,
                rot_axial: r.rot_axial,
            },
            strain_coupling: r.strain,
        }
    }

    /// The explicit part for a segment along `z`: the force `A u` and the torque
    /// `C Omega + strain z x (E z)`. The implicit part is [`Drag::resistance`].
    #[inline]
    pub(crate) fn explicit(&self, fluid: &FluidMotion, z: &Vec3) -> Load {
        let r = &self.resistance;
        Load {
            force: axisymmetric_times(r.trans_perp, r.trans_axial, z, &fluid.velocity),
            torque: axisymmetric_times(r.rot_perp, r.rot_axial, z, &fluid.rotation)
                + self.strain_coupling * z.cross(&(fluid.strain * z)),
        }
    }
}
