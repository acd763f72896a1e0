//! The fibre stress: each fibre's stresslet, the symmetric first moment of the hydrodynamic
//! forces on it about its centre (Batchelor, J. Fluid Mech. 41, 1970; 44, 1970). Output only:
//! nothing here feeds back into a step.
//!
//! # Definition
//! ```text
//! S = sum_i [ sym((x_i - x_c) (x) F_i)  +  sym(z_i (x) (T_i x z_i))  +  k_i (z_i . E_i z_i) z_i z_i ]
//! ```
//! over the segments i of the fibre, with
//! - `F_i`, `T_i`: the force and torque of the fluid ON segment i (its drag, viscous and
//!   inertial, `terms/viscous_drag.rs`), `F = A u - A v`, `T = C Omega + H z x E z - C w`, with
//!   the velocities `v`, `w` the sub-step solved for and the axes and positions at the
//!   sub-step's start: the force of the sub-step's solve, as the tension is recorded
//!   (`internal_forces.rs`) and the reactions are booked (`step/reaction.rs`, which book
//!   minus its time integral);
//! - `x_i` the segment centre, `x_c` the fibre's centre of volume (`FiberDiagnostics::centre`),
//!   both at the sub-step's start;
//! - the second and third terms the segment's own first moment: a segment is a short straight
//!   piece of line, and the forces along it that make its torque (transverse, linear along it:
//!   the antisymmetric part of their moment is the torque) have the symmetric part
//!   `sym(z (x) (T x z))`; a rigid segment in a strain also carries an axial force
//!   distribution that sums to zero, the line of its axial drag `A_par / l` stretched at the
//!   rate `z . E z`, with the moment `k_i = A_par,i l_i^2 / 12` (`A_par,i` the segment's axial
//!   viscous resistance, `zeta_par l_i` with slender-body hydrodynamics).
//!
//! With the segments' own moments the stresslet of a rigid straight fibre does not depend on
//! the number of segments (the parallel-axis theorem): turning with the flow, torque-free, a
//! uniform fibre along p has `S = zeta_par L^3 / 12 (p . E p) p p` exactly, and the transverse
//! end correction of `drag_slender_body.rs` (the `(1 - lambda)` in the strain coupling) cancels
//! between the forces and the torques (`tests/stresslet.rs` derives it). Without them the sum
//! of the force moments alone is `(1 - 1/N^2)` of that (1 % at N = 10).
//!
//! # Conventions
//! - The full symmetric moment, its trace included. In an incompressible fluid the isotropic
//!   part is a pressure: the particle stress of rheology is the deviatoric part,
//!   `S - tr(S)/3 I`; the off-diagonal components are the same in both.
//! - Sign: the moment of the force of the fluid on the fibre (Batchelor's `-int x f` with f the
//!   force the particle exerts on the fluid). A fibre stretched by the flow has positive
//!   `S : E`: it dissipates, and in shear `(gamma y, 0, 0)` a fibre with `p_x p_y > 0` has
//!   `S_xy > 0`: extra viscosity.
//! - The centre: for a force-free fibre S does not depend on it; a fibre with a net force
//!   (settling, held, loaded) has its moment about its centre of volume.
//! - Units N m. Components in OpenFOAM's symmTensor order: xx, xy, xz, yy, yz, zz.
//! - A clamped segment feels no drag and adds nothing (its support is not a fluid force).
//!
//! # Cost
//! Off until [`crate::Cloud::record_stresslets`] turns it on: a one-way run that does not ask
//! keeps its cost and memory (one test per sub-step). On, it adds about 100 flops per segment
//! and sub-step and 96 bytes per segment (the shares and their saved copy): 100 fibres of 20
//! segments in shear took 0.46 to 0.52 us of CPU time per segment-sub-step either way, the
//! difference within the noise of a shared 2-core machine (+-7 %).

use crate::fiber::{Fiber, SegmentProps};
use crate::step::reaction::DragParts;
use crate::terms::axisymmetric_times;
use crate::Vec3;

/// A symmetric tensor in OpenFOAM's symmTensor order: xx, xy, xz, yy, yz, zz.
pub type SymmTensor = [f64; 6];

/// `sym(a (x) b)` in symmTensor order.
#[inline]
fn sym_outer(a: &Vec3, b: &Vec3) -> SymmTensor {
    [
        a.x * b.x,
        0.5 * (a.x * b.y + a.y * b.x),
        0.5 * (a.x * b.z + a.z * b.x),
        a.y * b.y,
        0.5 * (a.y * b.z + a.z * b.y),
        a.z * b.z,
    ]
}

/// The sum of symmetric tensors.
pub fn sum_symm<'a>(parts: impl Iterator<Item = &'a SymmTensor>) -> SymmTensor {
    parts.fold([0.0; 6], |mut s, p| {
        for (a, b) in s.iter_mut().zip(p) {
            *a += b;
        }
        s
    })
}

/// `k = A_par l^2 / 12` of a segment, kg m2/s: the moment of its own line of axial drag per
/// unit stretching rate `z . E z` (module docs).
#[inline]
pub(crate) fn axial_line(p: &SegmentProps) -> f64 {
    p.viscous.trans_axial * p.length * p.length / 12.0
}

impl Fiber {
    /// Whether the fibre records its stresslet.
    #[inline]
    pub(crate) fn records_stresslets(&self) -> bool {
        !self.stresslets.is_empty()
    }

    /// Starts or stops recording the stresslet (zero until the next sub-step).
    pub(crate) fn record_stresslets(&mut self, on: bool) {
        let n = if on { self.len() } else { 0 };
        self.stresslets = vec![[0.0; 6]; n];
        self.saved_stresslets = self.stresslets.clone();
    }

    /// Stage 6 of a sub-step, before the update: per segment its share of the stresslet
    /// (module docs) from the drag of stage 2 and the velocities solved for.
    pub(crate) fn record_stresslet_shares(&mut self, drag: &[DragParts], v: &[Vec3], w: &[Vec3]) {
        let (mut weighted, mut volume) = (Vec3::zeros(), 0.0);
        for (p, st) in self.props.iter().zip(&self.states) {
            let vol = p.length * p.diameter * p.diameter;
            weighted += st.position * vol;
            volume += vol;
        }
        let centre = weighted / volume;
        for i in 0..self.len() {
            let p = &self.props[i];
            if p.clamped {
                self.stresslets[i] = [0.0; 6];
                continue;
            }
            let st = &self.states[i];
            let z = st.axis();
            let d = &drag[i];
            let r = &d.resistance;
            let force =
                d.explicit.force - axisymmetric_times(r.trans_perp, r.trans_axial, &z, &v[i]);
            let torque = d.explicit.torque - axisymmetric_times(r.rot_perp, r.rot_axial, &z, &w[i]);
            let arm = st.position - centre;
            let mut share = sym_outer(&arm, &force);
            let own = sym_outer(&z, &torque.cross(&z));
            let stretch = axial_line(p) * d.axial_strain;
            let axial = sym_outer(&z, &z);
            for k in 0..6 {
                share[k] += own[k] + stretch * axial[k];
            }
            self.stresslets[i] = share;
        }
    }

    /// Per segment its share of the stresslet in the last sub-step, N m (empty when not
    /// recorded).
    pub(crate) fn stresslet_shares(&self) -> &[SymmTensor] {
        &self.stresslets
    }

    /// The fibre's stresslet, N m: the sum of its segments' shares (zero when not recorded).
    pub(crate) fn stresslet(&self) -> SymmTensor {
        sum_symm(self.stresslets.iter())
    }

    pub(crate) fn save_stresslets(&mut self) {
        self.saved_stresslets.copy_from_slice(&self.stresslets);
    }

    pub(crate) fn rollback_stresslets(&mut self) {
        self.stresslets.copy_from_slice(&self.saved_stresslets);
    }
}
