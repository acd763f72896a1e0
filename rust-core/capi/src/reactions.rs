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
    /// What to spread at the segment centre, N s: `impulse` plus the segment's share of its
    /// fibre's own moments (the segments' angular impulses and axial lines) carried as forces
    /// (the core's `step/carried_moments.rs`). Over a fibre these sum to its `impulse` and
    /// their moment carries its `angular_impulse`, which a host that spreads these must not
    /// spread again. Without it a torque-free fibre gives the fluid a spurious rotlet, which
    /// shortens a two-way Jeffery orbit by a tenth and more.
    pub spread_impulse: [f64; 3],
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
        let mut spread = Vec::new();
        for f in c.active_fibers() {
            let booked = c.reactions(f)?;
            c.spread_impulses(f, &mut spread)?;
            for (s, carried) in spread.iter().enumerate() {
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
                            spread_impulse: [carried.x, carried.y, carried.z],
                        }
                    }
                });
            }
        }
        out.copy_from_slice(&all);
        Ok(())
    })
}

/// The outer radii of the two-way drag per cell size, R / dx, across and along a segment's axis
/// (the core's `drag_two_way.rs`: measured for a line of forces on cubic cells). Written only
/// on success.
///
/// Returns FIBERFOAM_NULL_POINTER.
///
/// # Safety
/// `across_out` and `along_out` must be NULL or writable for one double each.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_two_way_radius_per_cell(
    across_out: *mut f64,
    along_out: *mut f64,
) -> fiberfoam_status {
    crate::status::guard(crate::status::Sink::Thread, || {
        crate::cloud::check_out(across_out, "across_out")?;
        crate::cloud::check_out(along_out, "along_out")?;
        // SAFETY: non-NULL; writable for one double each by the caller's contract.
        unsafe {
            across_out.write(fiberfoam_core::SPREADING_RADIUS_ACROSS_PER_CELL);
            along_out.write(fiberfoam_core::SPREADING_RADIUS_ALONG_PER_CELL);
        }
        Ok(())
    })
}

/// Sets the size of the cells, m, whose flow fibre `fiber` samples under two-way coupling (the
/// cube root of a cell's volume): its segments then feel slender-body theory's local drag out
/// to the spreading's radius on such cells, beyond which that flow carries their own
/// disturbance (the core's `drag_two_way.rs`). `cell_size` 0 goes back to the whole fibre's
/// drag (the default, for a flow that does not feel the fibres).
///
/// On error nothing changes. Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_FIBER_INDEX or
/// FIBERFOAM_INVALID_PARAMETER (cells too small for the fibre's diameter, a negative or
/// non-finite size, or a fibre with segment hydrodynamics).
///
/// # Safety
/// `cloud` must be NULL or a live handle.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_set_two_way_cell_size(
    cloud: *mut fiberfoam_cloud,
    fiber: usize,
    cell_size: f64,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        crate::cloud::check_fiber(cloud, fiber)?;
        let size = if cell_size == 0.0 {
            None
        } else {
            Some(cell_size)
        };
        cloud.set_two_way_cell_size(fiber, size)?;
        Ok(())
    })
}
