//! The fibres' order in the contacts: which segment of a pair is its first, the order of the
//! contacts in the solve and of the remembered ones. By default the fibres' indices; a caller
//! whose indices are not the fibres' identities (a decomposed run, where each processor holds
//! its fibres at local indices of its own) gives each fibre a key, so that a pair has the same
//! orientation and the contacts the same order whichever processor solves them.

use crate::cloud::Cloud;
use crate::Error;

impl Cloud {
    /// Sets each fibre's key in the contacts' order (`keys[f]` for fibre f, one per fibre
    /// added, active or not; distinct among the active fibres). Checked: on error nothing
    /// changes. The remembered contacts are turned round where their order changes (the
    /// friction force is kept on the second segment), so that they stay those of the same
    /// pairs.
    pub fn set_contact_order(&mut self, keys: &[u64]) -> Result<(), Error> {
        if keys.len() != self.fibers.len() {
            return Err(Error::invalid(
                "contact_order",
                format!("{} keys", keys.len()),
                &format!("one key per fibre of the cloud ({})", self.fibers.len()),
            ));
        }
        let mut seen: Vec<(u64, usize)> = self.active_fibers().map(|f| (keys[f], f)).collect();
        seen.sort_unstable();
        if let Some(w) = seen.windows(2).find(|w| w[0].0 == w[1].0) {
            return Err(Error::invalid(
                &format!("contact_order[{}]", w[1].1),
                w[1].0,
                &format!("a key no other active fibre has (fibre {} has it)", w[0].1),
            ));
        }
        let memory = std::mem::take(&mut self.contact_memory);
        self.contact_keys = Some(keys.to_vec());
        self.contact_memory = memory
            .into_iter()
            .map(|(((fa, sa, fb, sb), point), mut m)| {
                if self.contact_precedes((fa, sa), (fb, sb)) {
                    (((fa, sa, fb, sb), point), m)
                } else {
                    m.friction = -m.friction;
                    (((fb, sb, fa, sa), point), m)
                }
            })
            .collect();
        Ok(())
    }

    /// Fibre f's key in the contacts' order.
    pub(crate) fn contact_key(&self, f: usize) -> u64 {
        self.contact_keys.as_ref().map_or(f as u64, |k| k[f])
    }

    /// Whether segment `a` (fibre, segment) comes before `b` in the contacts' order.
    pub(crate) fn contact_precedes(&self, a: (usize, usize), b: (usize, usize)) -> bool {
        (self.contact_key(a.0), a.1) < (self.contact_key(b.0), b.1)
    }

    /// The active fibres in the contacts' order.
    pub(crate) fn contact_sequence(&self) -> Vec<usize> {
        let mut fibers: Vec<usize> = self.active_fibers().collect();
        if let Some(keys) = &self.contact_keys {
            fibers.sort_unstable_by_key(|&f| keys[f]);
        }
        fibers
    }

    /// A fibre added after the keys were set comes after every other.
    pub(crate) fn key_added_fiber(&mut self) {
        if let Some(keys) = &mut self.contact_keys {
            let next = keys.iter().max().map_or(0, |k| k + 1);
            keys.push(next);
        }
    }

    /// What the contacts remember of a fibre that is removed or replaced is forgotten: its
    /// index may be reused for another fibre.
    pub(crate) fn forget_contacts_of(&mut self, fiber: usize) {
        self.contact_memory
            .retain(|&((fa, _, fb, _), _), _| fa != fiber && fb != fiber);
    }
}
