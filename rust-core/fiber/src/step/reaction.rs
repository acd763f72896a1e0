//! What the fluid gave each segment over a step: booked at the end of every sub-step that is
//! taken (stage 6 of `substep.rs`), never in one that is rejected and retried, and kept with the
//! state (saved and rolled back with it). The seam that two-way coupling hangs on: the
//! impulse is the momentum the fluid solver puts back into its cell, the coefficient the part
//! it can treat implicitly, as OpenFOAM's `KinematicParcel` books `dUTrans` and `Spu`.
//!
//! Booking is off until [`crate::Cloud::book_reactions`] turns it on, so that a one-way
//! coupled run keeps its memory (the reactions and their saved copy are 384 bytes per segment)
//! and its cost.

use crate::terms::{axisymmetric_times, Load, Resistance};
use crate::{Mat3, Vec3};

/// What one segment gave the fluid over the sub-steps of the last step (the sign of
/// OpenFOAM's `dUTrans`: minus the hydrodynamic impulse on the segment). A clamped segment
/// feels no drag and books nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentReaction {
    /// Impulse the segment gave the fluid, N s: minus the time integral of the drag force on
    /// it, `-sum h A (u - v)`, with the segment's velocity v at the end of each sub-step (the
    /// drag is implicit in it).
    pub impulse: Vec3,
    /// Angular impulse about the segment centre, N m s: minus the time integral of the drag
    /// torque.
    pub angular_impulse: Vec3,
    /// The time integral of the translational resistance A of the drag, kg: the coefficient
    /// of the velocity difference in `impulse` (OpenFOAM's `Spu` times the time step).
    pub coefficient: Mat3,
    /// The time integral of the rotational resistance, kg m2.
    pub angular_coefficient: Mat3,
    /// Moment of the segment's own line of axial forces the fluid received, N m s: minus the
    /// time integral of `k (z . E z)`, the axial drag of a rigid segment in a strain, which
    /// sums to zero along it and has the moment `k z z`, `k = A_par l^2 / 12` (`stresslet.rs`).
    /// Like `angular_impulse` a moment no force at the centre holds
    /// (`step/carried_moments.rs`).
    pub axial_dipole: f64,
}

impl Default for SegmentReaction {
    fn default() -> Self {
        SegmentReaction {
            impulse: Vec3::zeros(),
            angular_impulse: Vec3::zeros(),
            coefficient: Mat3::zeros(),
            angular_coefficient: Mat3::zeros(),
            axial_dipole: 0.0,
        }
    }
}

/// The drag of one segment in the sub-step being computed: its implicit and explicit parts
/// (`terms/viscous_drag.rs`), kept by stage 2 for the booking and the stresslet
/// (`stresslet.rs`), with the fluid's stretching rate along the segment `z . E z`, 1/s.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct DragParts {
    pub resistance: Resistance,
    pub explicit: Load,
    pub axial_strain: f64,
}

impl SegmentReaction {
    /// Books a sub-step of length `h` of a segment along `z` (its axis at the start of the
    /// sub-step) that ended at the velocities `v`, `w`; `line` is the `k` of its axial line
    /// (`axial_dipole`), kg m2/s.
    #[inline]
    pub(crate) fn book(
        &mut self,
        h: f64,
        z: &Vec3,
        drag: &DragParts,
        (v, w): (&Vec3, &Vec3),
        line: f64,
    ) {
        let r = &drag.resistance;
        let force = drag.explicit.force - axisymmetric_times(r.trans_perp, r.trans_axial, z, v);
        let torque = drag.explicit.torque - axisymmetric_times(r.rot_perp, r.rot_axial, z, w);
        self.impulse -= force * h;
        self.angular_impulse -= torque * h;
        self.axial_dipole -= line * drag.axial_strain * h;
        let zz = z * z.transpose();
        self.coefficient += Mat3::from_diagonal_element(h * r.trans_perp)
            + zz * (h * (r.trans_axial - r.trans_perp));
        self.angular_coefficient +=
            Mat3::from_diagonal_element(h * r.rot_perp) + zz * (h * (r.rot_axial - r.rot_perp));
    }

    /// Adds what `other` booked (a later part of the same step).
    pub(crate) fn add(&mut self, other: &SegmentReaction) {
        self.impulse += other.impulse;
        self.angular_impulse += other.angular_impulse;
        self.coefficient += other.coefficient;
        self.angular_coefficient += other.angular_coefficient;
        self.axial_dipole += other.axial_dipole;
    }

    /// `2 self - other`: the extrapolated sub-step's combination (`extrapolated.rs`).
    pub(crate) fn extrapolate(&mut self, other: &SegmentReaction) {
        self.impulse = self.impulse * 2.0 - other.impulse;
        self.angular_impulse = self.angular_impulse * 2.0 - other.angular_impulse;
        self.coefficient = self.coefficient * 2.0 - other.coefficient;
        self.angular_coefficient = self.angular_coefficient * 2.0 - other.angular_coefficient;
        self.axial_dipole = self.axial_dipole * 2.0 - other.axial_dipole;
    }
}
