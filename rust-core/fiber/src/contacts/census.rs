//! What is reported of the contacts: per fibre the segment pairs touching it and its smallest
//! gap, for the whole cloud the pairs, the overlaps, and the forces of the last step.

use super::capsule::pair_geometry;
use super::cells::find_pairs;
use crate::cloud::Cloud;
use crate::Error;

/// A pair touches when its gap is below this many diameters (the smaller of the two): the
/// constraint model holds touching pairs at a gap of 0 within its tolerance (1e-4 d), so a
/// count of gaps below zero would count about half of them. Overlaps are included.
pub const TOUCHING_GAP: f64 = 1e-2;

/// One fibre's contacts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FiberContacts {
    /// Segment pairs (with another fibre's segment or a non-neighbouring one of its own) that
    /// touch ([`TOUCHING_GAP`]), overlaps included. A pair within one fibre counts once.
    pub contacts: usize,
    /// The smallest gap of its segments to any segment within one diameter, m (negative: an
    /// overlap); infinite when none is that close.
    pub min_gap: f64,
}

/// The contacts of the cloud now.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactCensus {
    /// Per active fibre, in order.
    pub fibers: Vec<FiberContacts>,
    /// Touching pairs.
    pub touching: usize,
    /// Overlapping pairs (gap < 0 by more than the constraint tolerance, 1e-4 d).
    pub overlapping: usize,
    /// The smallest gap of all, m (infinite when no pair is within a diameter).
    pub min_gap: f64,
}

/// What the contacts of the last step did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactStepSummary {
    /// Contact points carrying a force (constraint: a normal force > 0, a nearly parallel pair
    /// has up to three points; repulsive: pairs within its range).
    pub pairs: usize,
    /// The normal forces summed over the pairs, N.
    pub normal_force: f64,
    /// The magnitudes of the friction forces summed over the pairs, N.
    pub friction_force: f64,
    /// Passes of the constraint iteration (0 for the repulsive model): on the linear model
    /// the passes of its slowest group at every anchoring, plus one real check per anchoring
    /// (and the passes on real steps, should it fall back to them), summed over the solves of
    /// a component and over the components a fibre was solved in during the step (searches
    /// repeated included), for the fibre where that is most.
    pub passes: u32,
    /// Constraint: the solves of a pair list (gap corrections and repeats included) that the
    /// components of the fibre whose components took most went through (the step's rounds are
    /// per component of fibres that may touch, `constraint.rs`); 0 for the repulsive model.
    pub solves: u32,
    /// Constraint: the components (of fibres that may touch) with contacts the step ended
    /// with, and the fibres of the largest; 0 for the repulsive model.
    pub components: u32,
    pub largest_component: u32,
    /// Searches of the cell list in the step (0: the Verlet list held, `verlet.rs`).
    pub cell_searches: u32,
    /// Searches about the capsules that moved too far for the Verlet list, in the step
    /// (`verlet.rs`).
    pub searches_about: u32,
    /// Wall-clock time of the step's fibre steps without contact forces (the free step), s.
    pub free_step_seconds: f64,
    /// Wall-clock time of the step's pair searches (the Verlet list, the cell list when it is
    /// searched again, the contact points; repulsive: the search and the forces), s.
    pub search_seconds: f64,
    /// Wall-clock time of the rest of the contacts' part of the step (the solve, the fibres
    /// stepped with the contact forces, the gap corrections), s.
    pub solve_seconds: f64,
    /// The parts the step was taken in (constraint: 1, or 2^k when a contact would have ended
    /// the whole step too deep and it was halved k times, `constraint.rs`; repulsive: 1).
    pub contact_substeps: u32,
}

impl Cloud {
    /// The contacts of the cloud now ([`ContactCensus`]): searched afresh (a cell list, linear
    /// in the segments), whatever the model, in the contact domain.
    pub fn contact_census(&self) -> Result<ContactCensus, Error> {
        let mut caps = Vec::new();
        self.capsules(&mut caps);
        let d_max = caps.iter().map(|c| 2.0 * c.radius).fold(0.0, f64::max);
        let mut pairs = Vec::new();
        find_pairs(&caps, &self.contact_domain, self.time, d_max, &mut pairs)?;
        let mut slot = vec![usize::MAX; self.fibers.len()];
        for (k, f) in self.active_fibers().enumerate() {
            slot[f] = k;
        }
        let active = self.active_fibers().count();
        let mut fibers = vec![
            FiberContacts {
                contacts: 0,
                min_gap: f64::INFINITY,
            };
            active
        ];
        let (mut touching, mut overlapping, mut min_gap) = (0, 0, f64::INFINITY);
        for &(a, b) in &pairs {
            let (ca, cb) = (&caps[a], &caps[b]);
            let g = pair_geometry(ca, cb, &self.contact_domain, self.time).gap;
            let d = 2.0 * ca.radius.min(cb.radius);
            if g >= d {
                continue;
            }
            min_gap = min_gap.min(g);
            let touch = g < TOUCHING_GAP * d;
            touching += usize::from(touch);
            overlapping += usize::from(g < -1e-4 * d);
            for (k, f) in [ca.fiber, cb.fiber].into_iter().enumerate() {
                if k == 1 && ca.fiber == cb.fiber {
                    break;
                }
                let e = &mut fibers[slot[f]];
                e.min_gap = e.min_gap.min(g);
                e.contacts += usize::from(touch);
            }
        }
        Ok(ContactCensus {
            fibers,
            touching,
            overlapping,
            min_gap,
        })
    }
}
