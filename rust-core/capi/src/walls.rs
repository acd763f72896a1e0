//! The walls' side of the ABI: a host that knows the walls hands the core the contacts it found
//! (`fiberfoam_cloud_resolve_wall_contacts`) and sticks fibres to them
//! (`fiberfoam_cloud_stick_fiber`); see the core's `wall_contact.rs`.

use crate::cloud::{check_fiber, check_out, fiberfoam_cloud, with_cloud_mut};
use crate::status::{fiberfoam_status, Failure};
use fiberfoam_core::{Vec3, WallContact};

/// One contact of a segment's capsule (a cylinder of the fibre's diameter with hemispherical
/// ends) with a wall, as the host found it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct fiberfoam_wall_contact {
    /// Segment index within the fibre.
    pub segment: usize,
    /// The contact point's offset along the segment axis from its centre, m (|offset| <= l/2).
    pub offset: f64,
    /// The wall's normal into the fluid (need not be normalised; not zero).
    pub normal: [f64; 3],
    /// How far the capsule is inside the wall along the normal, m (>= 0).
    pub depth: f64,
    /// Coefficient of restitution, 0 to 1.
    pub restitution: f64,
    /// Coulomb friction coefficient, >= 0.
    pub friction: f64,
}

/// Moves fibre `fiber` clear of the walls of `contacts` (`contacts_len` of them, only read;
/// NULL when 0) by the least translation of the whole fibre that clears each, and reflects its
/// velocity at the deepest contact (normal velocity times -restitution when it approaches the
/// wall, Coulomb friction on the tangential). `*translation_out` (3 doubles; NULL if not
/// wanted) receives the translation, m. A pinned or clamped fibre is not moved.
///
/// On error nothing changes. Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_FIBER_INDEX or
/// FIBERFOAM_INVALID_PARAMETER (the message names the contact and its field).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `contacts` NULL or readable for `contacts_len`
/// structs; `translation_out` NULL or writable for 3 doubles.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_resolve_wall_contacts(
    cloud: *mut fiberfoam_cloud,
    fiber: usize,
    contacts: *const fiberfoam_wall_contact,
    contacts_len: usize,
    translation_out: *mut f64,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if contacts.is_null() && contacts_len != 0 {
            return Err(Failure::null("contacts"));
        }
        check_fiber(cloud, fiber)?;
        let given: &[fiberfoam_wall_contact] = if contacts_len == 0 {
            &[]
        } else {
            // SAFETY: non-NULL and readable for `contacts_len` structs by the caller's contract.
            unsafe { std::slice::from_raw_parts(contacts, contacts_len) }
        };
        let core: Vec<WallContact> = given
            .iter()
            .map(|c| WallContact {
                segment: c.segment,
                offset: c.offset,
                normal: Vec3::from_column_slice(&c.normal),
                depth: c.depth,
                restitution: c.restitution,
                friction: c.friction,
            })
            .collect();
        let response = cloud.resolve_wall_contacts(fiber, &core)?;
        if !translation_out.is_null() {
            // SAFETY: non-NULL and writable for 3 doubles by the caller's contract.
            let out = unsafe { std::slice::from_raw_parts_mut(translation_out, 3) };
            out.copy_from_slice(response.translation.as_slice());
        }
        Ok(())
    })
}

/// Sticks fibre `fiber` to a wall at segment `segment`: that segment is clamped where it is, at
/// rest, from now on (a pinned or clamped fibre stays as it is). `*stuck_out` (NULL if not
/// wanted) receives 1 when the fibre is now held by the stick, 0 when it was pinned or clamped
/// before.
///
/// On error nothing changes. Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_FIBER_INDEX or
/// FIBERFOAM_INVALID_PARAMETER (a segment beyond the fibre).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `stuck_out` NULL or writable for one int.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_stick_fiber(
    cloud: *mut fiberfoam_cloud,
    fiber: usize,
    segment: usize,
    stuck_out: *mut i32,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        check_fiber(cloud, fiber)?;
        let stuck = cloud.stick(fiber, segment)?;
        if !stuck_out.is_null() {
            check_out(stuck_out, "stuck_out")?;
            // SAFETY: non-NULL and writable by the caller's contract.
            unsafe { stuck_out.write(i32::from(stuck)) };
        }
        Ok(())
    })
}
