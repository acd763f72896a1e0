//! The fluid's side of a step for two-way coupling: what each segment gave the fluid (the
//! core's `step/reaction.rs`). Booking is off until `fiberfoam_cloud_book_reactions` turns it
//! on, so that a one-way coupled host keeps the core's memory and cost.

use crate::cloud::{fiberfoam_cloud, output, with_cloud, with_cloud_mut};
use crate::status::fiberfoam_status;

/// What one segment gave the fluid over the sub-steps of the last step (the sign of
/// OpenFOAM's `dUTrans`: minus the hydrodynamic impulse on the segment). Zero before the first
/// booked step and for a clamped segment.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct fiberfoam_segment_reaction {
    /// Impulse the segment gave the fluid, N s: minus the time integral of the drag on it.
    pub impulse: [f64; 3],
    /// Angular impulse about the segment centre, N m s: minus the time integral of the drag
    /// torque.
    pub angular_impulse: [f64; 3],
    /// Time integral of the translational resistance of the drag, kg, row-major 3x3: the
    /// coefficient of the fluid's velocity in `impulse` (OpenFOAM's `Spu` times the step).
    pub coefficient: [f64; 9],
    /// Time integral of the rotational resistance, kg m2, row-major 3x3.
    pub angular_coefficient: [f64; 9],
}

/// Starts (`on` non-zero) or stops booking what each segment gives the fluid in a step; a
/// fibre added later books too. The reactions are zero until the next step.
///
/// Returns FIBERFOAM_NULL_POINTER.
///
/// # Safety
/// `cloud` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_book_reactions(
    cloud: *mut fiberfoam_cloud,
    on: i32,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        cloud.book_reactions(on != 0);
        Ok(())
    })
}

/// Starts (`on` non-zero) or stops recording each fibre's stresslet (the diagnostics'
/// `stresslet`) and its segments' shares of it (the segment states' `stresslet`); a fibre
/// added later records too. Off by default: a host that does not ask keeps the core's cost.
/// Recording changes no result. Zero until the next step.
///
/// Returns FIBERFOAM_NULL_POINTER.
///
/// # Safety
/// `cloud` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_record_stresslets(
    cloud: *mut fiberfoam_cloud,
    on: i32,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        cloud.record_stresslets(on != 0);
        Ok(())
    })
}

/// Writes what every active segment (fibre by fibre, segment by segment: the order of
/// `fiberfoam_cloud_segment_states`) gave the fluid in the last step into `reactions`, owned
/// by the caller; `reactions_len` must be the active segment count (NULL is accepted when it
/// is 0). All zero when booking is off.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_BUFFER_LENGTH; `reactions` is then not written.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `reactions` NULL or writable for `reactions_len`
/// structs.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_reactions(
    cloud: *const fiberfoam_cloud,
    reactions: *mut fiberfoam_segment_reaction,
    reactions_len: usize,
) -> fiberfoam_status {
    with_cloud(cloud, |h| {
        let c = h.cloud();
        let n = c.active_segment_count();
        // SAFETY: forwarded from the caller's contract.
        let out = unsafe { output(reactions, reactions_len, "reactions", n) }?;
        let mut all = Vec::with_capacity(n);
        for f in c.active_fibers() {
            let booked = c.reactions(f)?;
            let segments = c.segments(f)?.len();
            for s in 0..segments {
                all.push(match booked.get(s) {
                    None => fiberfoam_segment_reaction::default(),
                    Some(r) => {
                        let mut m = [0.0; 9];
                        let mut a = [0.0; 9];
                        for i in 0..3 {
                            for j in 0..3 {
                                m[3 * i + j] = r.coefficient[(i, j)];
                                a[3 * i + j] = r.angular_coefficient[(i, j)];
                            }
                        }
                        fiberfoam_segment_reaction {
                            impulse: [r.impulse.x, r.impulse.y, r.impulse.z],
                            angular_impulse: [
                                r.angular_impulse.x,
                                r.angular_impulse.y,
                                r.angular_impulse.z,
                            ],
                            coefficient: m,
                            angular_coefficient: a,
                        }
                    }
                });
            }
        }
        out.copy_from_slice(&all);
        Ok(())
    })
}
