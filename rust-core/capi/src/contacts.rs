//! The contacts' side of the ABI: switching fibre-fibre contacts on (`fiberfoam_cloud_set_contacts`,
//! off by default), where they are looked for (`fiberfoam_cloud_set_contact_box`: all of space or
//! a periodic box), what they did (`fiberfoam_cloud_contact_census`,
//! `fiberfoam_cloud_contact_step_limit`), and what the cloud remembers of them between steps,
//! for a restart (`fiberfoam_cloud_contact_memory`, `fiberfoam_cloud_restore_contact_memory`).
//! The physics is the core's `contacts/` (docs/contacts.md).

use crate::cloud::output;
use crate::cloud::{check_out, fiberfoam_cloud, with_cloud, with_cloud_mut};
use crate::status::{fiberfoam_status, guard, Failure, Sink};
use fiberfoam_core::{ContactDomain, ContactModel, Contacts, PeriodicBox, RememberedContact, Vec3};

/// No contacts: fibres pass through each other (the default).
pub const FIBERFOAM_CONTACTS_NONE: i32 = 0;
/// Non-negative contact forces solved with the implicit step, no overlap at the end of a step.
pub const FIBERFOAM_CONTACTS_CONSTRAINT: i32 = 1;
/// The explicit repulsion of Schmid, Switzer & Klingenberg (2000), with its step limit.
pub const FIBERFOAM_CONTACTS_REPULSIVE: i32 = 2;

/// The contact model and its coefficients (the core's `Contacts`; units SI).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct fiberfoam_contact_params {
    /// One of FIBERFOAM_CONTACTS_* (default FIBERFOAM_CONTACTS_NONE).
    pub model: i32,
    /// Coulomb's static coefficient (default 0).
    pub static_friction: f64,
    /// Coulomb's kinetic coefficient, at most the static one (default 0).
    pub kinetic_friction: f64,
    /// The repulsive model's force scale in units of 6 pi eta g l b (default 150).
    pub repulsion: f64,
    /// The repulsive model's decay a in exp(-a h / b) (default 20).
    pub repulsion_decay: f64,
    /// The repulsive model's range in radii (default 0.66).
    pub repulsion_range: f64,
    /// The shear rate scaling the repulsive force, 1/s (> 0 with that model; default 0).
    pub shear_rate: f64,
    /// The constraint model's gap tolerance, in diameters (default 1e-4).
    pub tolerance: f64,
    /// The constraint model's most passes in a step (default 2000).
    pub max_passes: u32,
}

impl From<&Contacts> for fiberfoam_contact_params {
    fn from(c: &Contacts) -> Self {
        fiberfoam_contact_params {
            model: match c.model {
                ContactModel::None => FIBERFOAM_CONTACTS_NONE,
                ContactModel::Constraint => FIBERFOAM_CONTACTS_CONSTRAINT,
                ContactModel::Repulsive => FIBERFOAM_CONTACTS_REPULSIVE,
            },
            static_friction: c.static_friction,
            kinetic_friction: c.kinetic_friction,
            repulsion: c.repulsion,
            repulsion_decay: c.repulsion_decay,
            repulsion_range: c.repulsion_range,
            shear_rate: c.shear_rate,
            tolerance: c.tolerance,
            max_passes: c.max_passes,
        }
    }
}

impl fiberfoam_contact_params {
    fn to_core(self) -> Result<Contacts, Failure> {
        let model = match self.model {
            FIBERFOAM_CONTACTS_NONE => ContactModel::None,
            FIBERFOAM_CONTACTS_CONSTRAINT => ContactModel::Constraint,
            FIBERFOAM_CONTACTS_REPULSIVE => ContactModel::Repulsive,
            other => {
                return Err(Failure::invalid(
                    "contact_params.model",
                    other,
                    "FIBERFOAM_CONTACTS_NONE (0), FIBERFOAM_CONTACTS_CONSTRAINT (1) or \
                     FIBERFOAM_CONTACTS_REPULSIVE (2)",
                ))
            }
        };
        Ok(Contacts {
            model,
            static_friction: self.static_friction,
            kinetic_friction: self.kinetic_friction,
            repulsion: self.repulsion,
            repulsion_decay: self.repulsion_decay,
            repulsion_range: self.repulsion_range,
            shear_rate: self.shear_rate,
            tolerance: self.tolerance,
            max_passes: self.max_passes,
        })
    }
}

/// One fibre's contacts now.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct fiberfoam_fiber_contacts {
    /// Segment pairs touching it (gap below 1e-2 d), overlaps included.
    pub contacts: usize,
    /// The smallest gap of its segments to any segment within one diameter, m (negative: an
    /// overlap); +infinity when none is that close.
    pub min_gap: f64,
}

/// The cloud's contacts now and what those of the last step did.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct fiberfoam_contact_totals {
    /// Touching pairs (gap below 1e-2 d), overlaps included.
    pub touching: usize,
    /// Overlapping pairs (gap below -1e-4 d).
    pub overlapping: usize,
    /// The smallest gap of all, m (+infinity when no pair is within a diameter).
    pub min_gap: f64,
    /// Contact points that carried a force in the last step.
    pub forced_points: usize,
    /// The normal forces of the last step, summed, N.
    pub normal_force: f64,
    /// The friction forces' magnitudes of the last step, summed, N.
    pub friction_force: f64,
    /// Passes of the constraint solve in the last step.
    pub passes: u32,
}

/// Fills `*params_out` with the default contact parameters (contacts off; the coefficients
/// documented on each field).
///
/// Returns FIBERFOAM_NULL_POINTER when `params_out` is NULL (message in `fiberfoam_last_error`).
///
/// # Safety
/// `params_out` must be NULL or point to writable memory for one `fiberfoam_contact_params`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_contact_params_default(
    params_out: *mut fiberfoam_contact_params,
) -> fiberfoam_status {
    guard(Sink::Thread, || {
        check_out(params_out, "params_out")?;
        let p = fiberfoam_contact_params::from(&Contacts::default());
        // SAFETY: non-NULL, and valid for writing by the caller's contract.
        unsafe { params_out.write(p) };
        Ok(())
    })
}

/// Sets the contact model of the cloud (`model` FIBERFOAM_CONTACTS_NONE switches them off). The
/// contacts remembered from earlier steps are dropped. On error nothing changes.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_INVALID_PARAMETER (the message names the entry).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `params` NULL or readable for one struct.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_set_contacts(
    cloud: *mut fiberfoam_cloud,
    params: *const fiberfoam_contact_params,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if params.is_null() {
            return Err(Failure::null("params"));
        }
        // SAFETY: non-NULL; readable for one struct by the caller's contract.
        let p = unsafe { params.read() };
        cloud.set_contacts(p.to_core()?)?;
        Ok(())
    })
}

/// Where contacts are looked for: `size` NULL for all of space (the default), else a periodic
/// box of edges `size[0..3]`, m, sheared at `shear_rate` (1/s, Lees-Edwards, the flow
/// `(g y, 0, 0)`; 0 for a plain periodic box). On error nothing changes.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_INVALID_PARAMETER.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `size` NULL or readable for 3 doubles.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_set_contact_box(
    cloud: *mut fiberfoam_cloud,
    size: *const f64,
    shear_rate: f64,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        let domain = if size.is_null() {
            ContactDomain::Unbounded
        } else {
            // SAFETY: non-NULL; readable for 3 doubles by the caller's contract.
            let s = unsafe { std::slice::from_raw_parts(size, 3) };
            ContactDomain::Periodic(PeriodicBox {
                size: Vec3::new(s[0], s[1], s[2]),
                shear_rate,
            })
        };
        cloud.set_contact_domain(domain)?;
        Ok(())
    })
}

/// The contacts now: per active fibre (`fibers_out`, `fibers_len` structs, exactly the active
/// fibres; NULL with 0 to skip) and the totals (`totals_out`), searched afresh in the contact
/// domain whatever the model; the forces and passes are those of the last step. Written only
/// on success.
///
/// Returns FIBERFOAM_NULL_POINTER, FIBERFOAM_BUFFER_LENGTH or FIBERFOAM_INVALID_PARAMETER.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `fibers_out` NULL or writable for `fibers_len`
/// structs; `totals_out` writable for one.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_contact_census(
    cloud: *const fiberfoam_cloud,
    fibers_out: *mut fiberfoam_fiber_contacts,
    fibers_len: usize,
    totals_out: *mut fiberfoam_contact_totals,
) -> fiberfoam_status {
    with_cloud(cloud, |handle| {
        check_out(totals_out, "totals_out")?;
        let cloud = handle.cloud();
        let active = cloud.active_fibers().count();
        if fibers_len != 0 && fibers_len != active {
            return Err(Failure::buffer_length("fibers_len", active, fibers_len));
        }
        if fibers_len != 0 && fibers_out.is_null() {
            return Err(Failure::null("fibers_out"));
        }
        let census = cloud.contact_census()?;
        let step = cloud.contact_step_summary();
        let totals = fiberfoam_contact_totals {
            touching: census.touching,
            overlapping: census.overlapping,
            min_gap: census.min_gap,
            forced_points: step.pairs,
            normal_force: step.normal_force,
            friction_force: step.friction_force,
            passes: step.passes,
        };
        if fibers_len != 0 {
            // SAFETY: non-NULL; writable for fibers_len structs by the caller's contract.
            let out = unsafe { std::slice::from_raw_parts_mut(fibers_out, fibers_len) };
            for (o, f) in out.iter_mut().zip(&census.fibers) {
                *o = fiberfoam_fiber_contacts {
                    contacts: f.contacts,
                    min_gap: f.min_gap,
                };
            }
        }
        // SAFETY: non-NULL; writable for one struct by the caller's contract.
        unsafe { totals_out.write(totals) };
        Ok(())
    })
}

/// The repulsive model's largest stable step, s, in `*limit_out`; 0 when the model is not the
/// repulsive one (no contact step limit: the constraint model's step is set by geometry).
///
/// Returns FIBERFOAM_NULL_POINTER.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `limit_out` writable for one double.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_contact_step_limit(
    cloud: *const fiberfoam_cloud,
    limit_out: *mut f64,
) -> fiberfoam_status {
    with_cloud(cloud, |handle| {
        check_out(limit_out, "limit_out")?;
        let limit = handle.cloud().contact_step_limit().unwrap_or(0.0);
        // SAFETY: non-NULL; writable for one double by the caller's contract.
        unsafe { limit_out.write(limit) };
        Ok(())
    })
}

/// One contact point the cloud remembers from its last step (the constraint model's friction
/// state and warm start): the core's `RememberedContact`. A restart that restores the fibres
/// but not these starts every contact afresh (sticking, no force), and a run with friction then
/// differs from the uninterrupted one.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct fiberfoam_remembered_contact {
    /// Fibre and segment of the pair's first segment (the earlier in the cloud's order).
    pub first_fiber: usize,
    pub first_segment: usize,
    /// Fibre and segment of the second segment (after the first: a larger fibre index, or
    /// the same fibre and a larger segment).
    pub second_fiber: usize,
    pub second_segment: usize,
    /// Which point of the pair: 0 the closest points, 1 and 2 the ends of a nearly parallel
    /// pair's overlap.
    pub point: u32,
    /// 1 while it slides (its friction bound is the kinetic one), else 0.
    pub sliding: i32,
    /// The normal force, N (> 0).
    pub normal_force: f64,
    /// The friction force on the second segment, N.
    pub friction: [f64; 3],
}

impl From<&RememberedContact> for fiberfoam_remembered_contact {
    fn from(m: &RememberedContact) -> Self {
        fiberfoam_remembered_contact {
            first_fiber: m.first.0,
            first_segment: m.first.1,
            second_fiber: m.second.0,
            second_segment: m.second.1,
            point: u32::from(m.point),
            sliding: i32::from(m.sliding),
            normal_force: m.normal_force,
            friction: [m.friction.x, m.friction.y, m.friction.z],
        }
    }
}

/// The number of contact points the cloud remembers now, in `*len_out` (the length
/// `fiberfoam_cloud_contact_memory` wants; 0 with contacts off or before the first step).
///
/// Returns FIBERFOAM_NULL_POINTER.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `len_out` writable for one size_t.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_contact_memory_len(
    cloud: *const fiberfoam_cloud,
    len_out: *mut usize,
) -> fiberfoam_status {
    with_cloud(cloud, |handle| {
        check_out(len_out, "len_out")?;
        let n = handle.cloud().contact_memory().len();
        // SAFETY: non-NULL; writable for one size_t by the caller's contract.
        unsafe { len_out.write(n) };
        Ok(())
    })
}

/// The contact points the cloud remembers, sorted by pair and point, into `out` (`out_len`
/// structs: exactly `fiberfoam_cloud_contact_memory_len`; NULL with 0). Written only on
/// success.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_BUFFER_LENGTH.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `out` NULL or writable for `out_len` structs.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_contact_memory(
    cloud: *const fiberfoam_cloud,
    out: *mut fiberfoam_remembered_contact,
    out_len: usize,
) -> fiberfoam_status {
    with_cloud(cloud, |handle| {
        let memory = handle.cloud().contact_memory();
        // SAFETY: forwarded from the caller's contract.
        let out = unsafe { output(out, out_len, "out", memory.len()) }?;
        for (o, m) in out.iter_mut().zip(&memory) {
            *o = m.into();
        }
        Ok(())
    })
}

/// Sets each fibre's key in the contacts' order: `keys[f]` for fibre f, `keys_len` equal to
/// the fibres added (`fiberfoam_cloud_fiber_count`), distinct among the active fibres. A pair's
/// first segment is then the one of the smaller key (then the smaller segment index), and the
/// contacts are solved in the keys' order, so that a caller holding fibres at indices of its
/// own (a decomposed run: each processor's local indices) solves each pair as any other
/// holder would (the fibres' global indices as keys). The remembered contacts are turned round
/// where their order changes; `fiberfoam_cloud_contact_memory` and
/// `fiberfoam_cloud_restore_contact_memory` use this order. Default: the fibres' indices. A
/// fibre added later gets a key after every other. On error nothing changes.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_INVALID_PARAMETER (the count, or the first
/// repeated key: `contact_order[f]`).
///
/// # Safety
/// `cloud` must be NULL or a live handle; `keys` NULL or readable for `keys_len` values.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_set_contact_order(
    cloud: *mut fiberfoam_cloud,
    keys: *const u64,
    keys_len: usize,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if keys.is_null() && keys_len != 0 {
            return Err(Failure::null("keys"));
        }
        let keys = if keys_len == 0 {
            &[][..]
        } else {
            // SAFETY: non-NULL; readable for keys_len values by the caller's contract.
            unsafe { std::slice::from_raw_parts(keys, keys_len) }
        };
        cloud.set_contact_order(keys).map_err(Failure::from)
    })
}

/// Restart: replaces what the cloud remembers of its contacts by `memory` (`memory_len`
/// structs, as `fiberfoam_cloud_contact_memory` wrote them; NULL with 0 forgets them all).
/// Call it after restoring the fibres and setting the contacts (`fiberfoam_cloud_set_contacts`
/// drops the memory). Each entry is checked (segments of fibres of the cloud, the first before
/// the second in the contacts' order (`fiberfoam_cloud_set_contact_order`), `point` 0 to 2, `sliding` 0 or 1, each pair and point once, the normal force
/// finite and positive, the friction finite), the first bad one named in the message
/// (`memory[k].field`). On error nothing changes.
///
/// Returns FIBERFOAM_NULL_POINTER or FIBERFOAM_INVALID_PARAMETER.
///
/// # Safety
/// `cloud` must be NULL or a live handle; `memory` NULL or readable for `memory_len` structs.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_restore_contact_memory(
    cloud: *mut fiberfoam_cloud,
    memory: *const fiberfoam_remembered_contact,
    memory_len: usize,
) -> fiberfoam_status {
    with_cloud_mut(cloud, |cloud, _, _| {
        if memory.is_null() && memory_len != 0 {
            return Err(Failure::null("memory"));
        }
        let entries = if memory_len == 0 {
            &[][..]
        } else {
            // SAFETY: non-NULL; readable for memory_len structs by the caller's contract.
            unsafe { std::slice::from_raw_parts(memory, memory_len) }
        };
        let mut remembered = Vec::with_capacity(entries.len());
        for (k, e) in entries.iter().enumerate() {
            let point = match u8::try_from(e.point) {
                Ok(p) if p <= 2 => p,
                _ => {
                    return Err(Failure::invalid(
                        &format!("memory[{k}].point"),
                        e.point,
                        "0, 1 or 2",
                    ))
                }
            };
            let sliding = match e.sliding {
                0 => false,
                1 => true,
                other => {
                    return Err(Failure::invalid(
                        &format!("memory[{k}].sliding"),
                        other,
                        "0 or 1",
                    ))
                }
            };
            remembered.push(RememberedContact {
                first: (e.first_fiber, e.first_segment),
                second: (e.second_fiber, e.second_segment),
                point,
                normal_force: e.normal_force,
                friction: Vec3::from_column_slice(&e.friction),
                sliding,
            });
        }
        cloud.restore_contact_memory(&remembered).map_err(|e| {
            // The core names entries as contact_memory[k].field; here the buffer is `memory`.
            let mut f = Failure::from(e);
            f.message = f.message.replace("contact_memory[", "memory[");
            f
        })
    })
}
