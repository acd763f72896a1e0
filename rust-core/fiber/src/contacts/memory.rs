//! The contact memory across a restart: what the constraint model carries from one step to
//! the next (each contact point's forces and whether it slides), exported and restored.
//!
//! Nothing else of the contacts carries between steps and changes the result: the pair list
//! (`verlet.rs`) gives the same pairs, in the same order and with the same geometry, whether it
//! held or was searched again, so a fresh cloud's empty list only costs a search; the measured
//! responses (`delassus.rs`) live within a step; the step summary is only reported. So a cloud
//! restored with its fibres' states, its time and this memory takes the uninterrupted cloud's
//! next step (tests/contacts.rs: `restart_with_the_memory_equals_the_uninterrupted_run`).

use super::{ContactMemory, Remembered};
use crate::cloud::Cloud;
use crate::{Error, Vec3};

/// One remembered contact point: its forces at the end of the last step and its friction state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RememberedContact {
    /// (fibre, segment) of the pair's first segment, the one earlier in the contacts' order
    /// (`Cloud::set_contact_order`; by default the fibres' indices).
    pub first: (usize, usize),
    /// (fibre, segment) of the second segment (after the first).
    pub second: (usize, usize),
    /// Which point of the pair: 0 the closest points, 1 and 2 the ends of a nearly parallel
    /// pair's overlap.
    pub point: u8,
    /// The normal force, N (> 0: only contacts that carried force are remembered).
    pub normal_force: f64,
    /// The friction force on the second segment, N.
    pub friction: Vec3,
    /// Whether it slides (its friction bound is the kinetic one).
    pub sliding: bool,
}

impl Cloud {
    /// The contacts remembered from the last step (the constraint model's; empty with another
    /// model or before the first step), sorted by pair (in the contacts' order) and point so
    /// that the export does not depend on the memory's hashing.
    pub fn contact_memory(&self) -> Vec<RememberedContact> {
        let mut out: Vec<RememberedContact> = self
            .contact_memory
            .iter()
            .map(|(&((fa, sa, fb, sb), point), m)| RememberedContact {
                first: (fa, sa),
                second: (fb, sb),
                point,
                normal_force: m.normal,
                friction: m.friction,
                sliding: m.sliding,
            })
            .collect();
        out.sort_by_key(|m| {
            (
                (self.contact_key(m.first.0), m.first.1),
                (self.contact_key(m.second.0), m.second.1),
                m.point,
            )
        });
        out
    }

    /// Replaces the remembered contacts by `memory` (a restart: after the fibres, the time and
    /// the contact model are set, since setting the model drops the memory). Checked, each
    /// entry named in the error: segments of existing fibres, the first before the second and
    /// not the same, the point 0 to 2, each pair and point once, the normal force finite and
    /// positive, the friction finite. On error nothing changes.
    pub fn restore_contact_memory(&mut self, memory: &[RememberedContact]) -> Result<(), Error> {
        let mut kept = ContactMemory::with_capacity_and_hasher(memory.len(), Default::default());
        for (k, m) in memory.iter().enumerate() {
            for (name, (f, s)) in [("first", m.first), ("second", m.second)] {
                let key = format!("contact_memory[{k}].{name}");
                if f >= self.fibers.len() {
                    return Err(Error::invalid(
                        &key,
                        format!("fibre {f}"),
                        &format!("a fibre of the cloud (fewer than {})", self.fibers.len()),
                    ));
                }
                let n = self.fibers[f].len();
                if s >= n {
                    return Err(Error::invalid(
                        &key,
                        format!("fibre {f} segment {s}"),
                        &format!("a segment of fibre {f} (fewer than {n})"),
                    ));
                }
            }
            if !self.contact_precedes(m.first, m.second) {
                return Err(Error::invalid(
                    &format!("contact_memory[{k}].second"),
                    format!("{:?} after {:?}", m.second, m.first),
                    "a segment after the first one in the contacts' order (fibre, then \
                     segment; the fibres' keys when set)",
                ));
            }
            if m.point > 2 {
                return Err(Error::invalid(
                    &format!("contact_memory[{k}].point"),
                    m.point,
                    "0, 1 or 2",
                ));
            }
            if !(m.normal_force.is_finite() && m.normal_force > 0.0) {
                return Err(Error::invalid(
                    &format!("contact_memory[{k}].normal_force"),
                    m.normal_force,
                    "a finite force above 0 N",
                ));
            }
            if !m.friction.iter().all(|v| v.is_finite()) {
                return Err(Error::invalid(
                    &format!("contact_memory[{k}].friction"),
                    format!("{:?}", m.friction.as_slice()),
                    "finite components",
                ));
            }
            let key = ((m.first.0, m.first.1, m.second.0, m.second.1), m.point);
            let old = kept.insert(
                key,
                Remembered {
                    normal: m.normal_force,
                    friction: m.friction,
                    sliding: m.sliding,
                },
            );
            if old.is_some() {
                return Err(Error::invalid(
                    &format!("contact_memory[{k}]"),
                    format!("{:?} {:?} point {}", m.first, m.second, m.point),
                    "each pair and point once",
                ));
            }
        }
        self.contact_memory = kept;
        Ok(())
    }
}
