//! Contacts between fibres: segments are capsules of their fibre's diameter that must not
//! overlap. Off by default ([`ContactModel::None`]): a cloud without contacts steps exactly as
//! before, with no search.
//!
//! One concept per file: `closest.rs` the segment-segment closest points, `capsule.rs` a
//! segment as a capsule and the geometry of a pair, `domain.rs` all of space or a periodic
//! (Lees-Edwards) box, `cells.rs` the cell list that finds the pairs, `params.rs` the
//! parameters, `constraint.rs` the constraint model and its solve with the fibre step,
//! `delassus.rs` that solve on the fibres' measured linear responses, `lcp.rs` the direct
//! solve of a small frictionless group of contacts, `memory.rs` the contact memory's export and
//! restore (restarts), `order.rs` the fibres' order in the contacts (their keys), `verlet.rs` the pair list kept across
//! steps, `repulsive.rs` the repulsive model of Schmid, Switzer & Klingenberg, `census.rs` what is
//! reported (contacts per fibre, smallest gaps, forces). See docs/contacts.md.

mod capsule;
mod cells;
mod census;
mod closest;
mod constraint;
mod delassus;
mod domain;
mod lcp;
mod memory;
mod order;
mod params;
mod repulsive;
mod verlet;

pub use capsule::{pair_geometry, Capsule, PairGeometry};
pub use cells::{find_pairs, find_pairs_brute_force, CapsulePair};
pub use census::{ContactCensus, ContactStepSummary, FiberContacts, TOUCHING_GAP};
pub use closest::{closest_points, ClosestPoints};
pub use domain::{ContactDomain, PeriodicBox};
pub use memory::RememberedContact;
pub use params::{ContactModel, Contacts};
pub use verlet::{PairList, DEFAULT_SKIN};

use crate::cloud::Cloud;
use crate::{Error, FlowField, StepReport, Vec3};
use rustc_hash::FxHashMap;

/// A pair by its segments: (fibre, segment) of each, in capsule order.
pub(crate) type PairKey = (usize, usize, usize, usize);

pub(crate) fn pair_key(a: &Capsule, b: &Capsule) -> PairKey {
    (a.fiber, a.segment, b.fiber, b.segment)
}

/// A contact's forces and state at the end of the step before.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Remembered {
    pub normal: f64,
    pub friction: Vec3,
    pub sliding: bool,
}

/// By pair and point (`constraint.rs`).
pub(crate) type ContactMemory = FxHashMap<(PairKey, u8), Remembered>;

/// The largest buffers of a step with contacts, kept for the next (their contents are a
/// step's alone): at 100 000 fibres each is tens of megabytes, which the allocator maps
/// afresh, and the kernel clears, every time it is allocated again.
#[derive(Clone, Debug, Default)]
pub(crate) struct ContactScratch {
    /// The capsules at the start of the step (`Cloud::step_with_contacts`).
    pub start: Vec<Capsule>,
    /// The capsules as the solve leaves them (`Cloud::solve_contact_constraints`).
    pub now: Vec<Capsule>,
    /// The flow at every segment at the start of the step (the same).
    pub affine: Vec<crate::FlowSample>,
    /// The linear solve's residual per contact and two displacements per slot
    /// (`Cloud::iterate_linear`).
    pub linear: LinearScratch,
    /// The counting sort's scratch of a component's slots by fibre (`delassus::SlotCounts`).
    pub slot_counts: delassus::SlotCounts,
    /// The vectors of the last linear model (`delassus::ModelBuffers`).
    pub model: delassus::ModelBuffers,
    /// The pairs a step's rounds look at.
    pub lists: ContactLists,
    /// The step's contacts and forces as the last step left them (their vectors reused).
    pub solved: constraint::Solved,
}

/// The pairs a step's rounds look at (`Cloud::solve_contact_constraints`): the pairs, their
/// geometry, and the capsules searched about again. At 100 000 fibres of the benchmark's box,
/// growing these afresh every step was a third of the page faults of the contacts' solve.
#[derive(Clone, Debug, Default)]
pub(crate) struct ContactLists {
    pub pairs: Vec<CapsulePair>,
    pub geometry: Vec<PairGeometry>,
    pub about: Vec<usize>,
}

/// The linear solve's buffers (`ContactScratch::linear`).
pub(crate) type LinearScratch = (Vec<(f64, Vec3)>, Vec<Vec3>, Vec<Vec3>);

impl Cloud {
    /// Sets the contact model and its coefficients (checked: on error nothing changes). The
    /// contacts remembered from earlier steps (forces, sticking) and the pair list are dropped:
    /// the next step searches afresh.
    pub fn set_contacts(&mut self, contacts: Contacts) -> Result<(), Error> {
        contacts.validate()?;
        self.params.contacts = contacts;
        self.contact_memory.clear();
        self.contact_pairs = PairList::default();
        self.contact_summary = ContactStepSummary::default();
        Ok(())
    }

    /// Sets where contacts are looked for (default [`ContactDomain::Unbounded`]). Checked.
    pub fn set_contact_domain(&mut self, domain: ContactDomain) -> Result<(), Error> {
        domain.validate()?;
        self.contact_domain = domain;
        Ok(())
    }

    /// Where contacts are looked for.
    pub fn contact_domain(&self) -> &ContactDomain {
        &self.contact_domain
    }

    /// What the contacts of the last step did (zero before the first step or with contacts
    /// off).
    pub fn contact_step_summary(&self) -> &ContactStepSummary {
        &self.contact_summary
    }

    /// A step with contacts on (`Cloud::step` comes here).
    pub(crate) fn step_with_contacts(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
    ) -> Result<StepReport, Error> {
        // The capsules at the start into the buffer of the step before (`ContactScratch`).
        let mut start = std::mem::take(&mut self.contact_scratch.start);
        self.capsules(&mut start);
        let result = self.step_with_contacts_from(dt, flow, &start);
        self.contact_scratch.start = start;
        result
    }

    /// [`Cloud::step_with_contacts`] from the capsules at the start of the step.
    fn step_with_contacts_from(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        start: &[Capsule],
    ) -> Result<StepReport, Error> {
        let time = self.time;
        match self.params.contacts.model {
            ContactModel::None => unreachable!("contacts are on"),
            ContactModel::Repulsive => {
                if let Some(limit) = self.contact_step_limit() {
                    if dt > limit {
                        return Err(Error::Contacts {
                            time,
                            dt,
                            message: format!(
                                "the repulsive model is stable for steps up to {limit:e} s \
                                 (2 zeta_eff / k, see fiberfoam check); take a shorter step \
                                 or the constraint model"
                            ),
                        });
                    }
                }
                let searching = std::time::Instant::now();
                let (loads, normal, friction, contacts) = self.repulsive_loads(start, dt)?;
                let search_seconds = searching.elapsed().as_secs_f64();
                let user: Vec<_> = self.fibers.iter().map(|f| f.loads.clone()).collect();
                for (f, extra) in loads.iter().enumerate() {
                    if extra.is_empty() {
                        continue;
                    }
                    let mut l = extra.clone();
                    for (a, u) in l.iter_mut().zip(&user[f]) {
                        a.force += u.force;
                        a.torque += u.torque;
                    }
                    self.fibers[f].set_loads(&l);
                }
                let stepping = std::time::Instant::now();
                let result = self.step_plain(dt, flow);
                let free_step_seconds = stepping.elapsed().as_secs_f64();
                for (f, u) in user.iter().enumerate() {
                    self.fibers[f].set_loads(u);
                }
                let report = result?;
                self.contact_summary = ContactStepSummary {
                    pairs: contacts,
                    normal_force: normal,
                    friction_force: friction,
                    passes: 0,
                    solves: 0,
                    components: 0,
                    largest_component: 0,
                    free_step_seconds,
                    search_seconds,
                    solve_seconds: 0.0,
                    cell_searches: 1,
                    searches_about: 0,
                    contact_substeps: 1,
                };
                Ok(report)
            }
            ContactModel::Constraint => self.constraint_step(dt, flow, start, (time, dt), 0),
        }
    }

    /// A step of `dt` with the constraint model (`constraint.rs`) from the capsules `start`:
    /// the free step, the solve, and if a contact would end the step more than
    /// [`constraint::DEEP_GAP_TOLERANCES`] tolerances below its target, the step again in two
    /// halves (`halved`: how often it was halved already, at most [`MAX_STEP_HALVINGS`]; `whole`
    /// the time and length of the step asked for). On error every fibre, the contact memory
    /// and the pair list are as before the step.
    fn constraint_step(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        start: &[Capsule],
        whole: (f64, f64),
        halved: u32,
    ) -> Result<StepReport, Error> {
        let searches = self.contact_pairs.searches();
        let searches_about = self.contact_pairs.searches_about();
        let stepping = std::time::Instant::now();
        let mut step = self.begin_free_step(dt)?;
        let memory = std::mem::take(&mut step.cloud_mut().contact_memory);
        if let Err(e) = step.advance_to(dt, flow) {
            drop(step);
            self.contact_memory = memory;
            return Err(e);
        }
        let free_step_seconds = stepping.elapsed().as_secs_f64();
        let solving = std::time::Instant::now();
        let solved = step
            .cloud_mut()
            .solve_contact_constraints(dt, flow, start, &memory);
        let solved = match solved {
            Ok(s) => s,
            Err(e) => {
                drop(step);
                self.contact_memory = memory;
                return Err(e);
            }
        };
        if let Some(deep) = solved.too_deep {
            // Dropped unfinished, the step leaves every fibre at its start.
            drop(step);
            self.contact_memory = memory;
            if halved >= MAX_STEP_HALVINGS {
                let d = self.fibers[deep.a.0].props[deep.a.1].diameter;
                let d_b = self.fibers[deep.b.0].props[deep.b.1].diameter;
                let d = d.min(d_b);
                return Err(Error::Contacts {
                    time: whole.0,
                    dt: whole.1,
                    message: format!(
                        "fibre {} segment {} and fibre {} segment {} end a part of {:e} s of \
                         the step at a gap of {:.3e} d (from {:.3e} d at its start), below their \
                         bound {:.3e} d by more than the {:.1e} d allowed, with the step halved \
                         {halved} times (this part 1/{} of it; the gap corrections ran out): \
                         take a shorter step",
                        deep.a.0,
                        deep.a.1,
                        deep.b.0,
                        deep.b.1,
                        dt,
                        deep.gap / d,
                        deep.start_gap / d,
                        deep.bound / d,
                        deep.allowed / d,
                        1u64 << halved,
                    ),
                });
            }
            return self.halved_step(dt, flow, whole, halved);
        }
        let report = step.finish()?;
        let solve_seconds = solving.elapsed().as_secs_f64() - solved.search_seconds;
        // As large as what it keeps (the contacts with force, a tenth of all in the benchmark's
        // box): a table for every contact was a fresh megabyte per 10 000 of them.
        let with_force = solved.normal.iter().filter(|&&f| f > 0.0).count();
        let mut kept = ContactMemory::with_capacity_and_hasher(with_force, Default::default());
        let (mut normal, mut friction, mut pairs) = (0.0, 0.0, 0);
        for (k, c) in solved.contacts.iter().enumerate() {
            let f = solved.normal[k];
            if f > 0.0 {
                let t = solved.friction[k];
                let bound = self.params.contacts.kinetic_friction * f;
                // Sliding on: at its bound (it broke loose or kept sliding).
                let sliding = c.sliding && t.norm() >= bound * (1.0 - 1e-9) && bound > 0.0;
                kept.insert(
                    (pair_key(&start[c.a], &start[c.b]), c.point),
                    Remembered {
                        normal: f,
                        friction: t,
                        sliding,
                    },
                );
                normal += f;
                friction += t.norm();
                pairs += 1;
            }
        }
        self.contact_memory = kept;
        self.contact_summary = ContactStepSummary {
            pairs,
            normal_force: normal,
            friction_force: friction,
            passes: solved.passes,
            solves: solved.solves,
            components: solved.components,
            largest_component: solved.largest_component,
            free_step_seconds,
            search_seconds: solved.search_seconds,
            solve_seconds,
            cell_searches: (self.contact_pairs.searches() - searches) as u32,
            searches_about: (self.contact_pairs.searches_about() - searches_about) as u32,
            contact_substeps: 1,
        };
        // Its vectors for the next step's (`ContactScratch::solved`).
        self.contact_scratch.solved = solved;
        Ok(report)
    }

    /// The step of `dt` (not taken: every fibre at its start) as two halves, each with the
    /// same flow (`halved` times halved before). The halves add up to the step: the time
    /// advances by `dt`, the reactions booked are the sum of both halves' (impulses), the
    /// sub-steps of each fibre are counted over both, the contact memory is the second half's
    /// and the step summary adds up the passes, searches and times (the forces and the points
    /// carrying them are the second half's). If either half fails, everything is as before.
    fn halved_step(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        whole: (f64, f64),
        halved: u32,
    ) -> Result<StepReport, Error> {
        let time = self.time;
        let fibers = self.fibers.clone();
        let memory = self.contact_memory.clone();
        let pair_list = self.contact_pairs.clone();
        let summary = self.contact_summary;
        let half = 0.5 * dt;
        let mut parts = Vec::with_capacity(2);
        for _ in 0..2 {
            let mut start = Vec::new();
            self.capsules(&mut start);
            let part = self.constraint_step(half, flow, &start, whole, halved + 1);
            match part {
                Ok(_) => parts.push((
                    self.contact_summary,
                    self.fibers
                        .iter()
                        .map(|f| (f.reactions.clone(), f.last_substeps()))
                        .collect::<Vec<_>>(),
                )),
                Err(e) => {
                    self.fibers = fibers;
                    self.contact_memory = memory;
                    self.contact_pairs = pair_list;
                    self.contact_summary = summary;
                    self.time = time;
                    return Err(e);
                }
            }
        }
        let (first, booked) = &parts[0];
        let second = parts[1].0;
        // Only the active fibres stepped (the others keep what they had).
        for (f, (reactions, substeps)) in booked.iter().enumerate() {
            if !self.active[f] {
                continue;
            }
            let fiber = &mut self.fibers[f];
            for (r, earlier) in fiber.reactions.iter_mut().zip(reactions) {
                r.add(earlier);
            }
            let total = fiber.last_substeps().saturating_add(*substeps);
            fiber.set_last_substeps(total);
        }
        self.time = time + dt;
        self.contact_summary = ContactStepSummary {
            passes: first.passes + second.passes,
            solves: first.solves + second.solves,
            cell_searches: first.cell_searches + second.cell_searches,
            searches_about: first.searches_about + second.searches_about,
            free_step_seconds: first.free_step_seconds + second.free_step_seconds,
            search_seconds: first.search_seconds + second.search_seconds,
            solve_seconds: first.solve_seconds + second.solve_seconds,
            contact_substeps: first.contact_substeps + second.contact_substeps,
            ..second
        };
        Ok(self.step_report())
    }
}

/// How often a constraint step may be halved when a contact would end it too deep
/// (`Cloud::constraint_step`): at most 2^5 = 32 parts, each then its own step of the contacts.
pub(crate) const MAX_STEP_HALVINGS: u32 = 5;
