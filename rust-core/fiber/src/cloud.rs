//! A cloud of independent fibres stepped together (the stepper: `step/stepper.rs`).

use crate::fiber::Fiber;
use crate::step::clock::FiberClock;
use crate::step::workspace::Workspace;
use crate::terms::external::check_loads;
use crate::{
    CloudParams, Error, FiberDiagnostics, FiberSpec, SegmentInternalLoad, SegmentLoad,
    SegmentReaction, SegmentState, TimeStepLimits,
};

/// What one step did.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StepReport {
    /// Cloud time after the step, s.
    pub time: f64,
    /// Largest number of sub-steps any fibre took.
    pub max_substeps: u32,
    /// Sub-steps summed over fibres.
    pub total_substeps: u64,
}

/// Most fibres of one cloud: 1e7 fibres of 10 segments are about 100 GB, more than any machine
/// this runs on; the limit turns a runaway count into an error instead of an allocation failure.
pub const MAX_FIBERS: usize = 10_000_000;

/// A cloud of fibres in one fluid.
pub struct Cloud {
    pub(crate) params: CloudParams,
    pub(crate) fibers: Vec<Fiber>,
    pub(crate) active: Vec<bool>,
    /// Global index of each fibre's first segment in the active-segment order.
    pub(crate) offsets: Vec<usize>,
    /// Scratch space of a step, one per worker thread, sized for the longest fibre: shared by
    /// the fibres a thread steps, so the cloud's working set is its state alone.
    pub(crate) workspaces: Vec<Workspace>,
    pub(crate) time: f64,
    /// Whether the fibres book their reactions (a fibre added later books them too).
    pub(crate) reactions: bool,
    /// Whether the fibres record their stresslets (a fibre added later records them too).
    pub(crate) stresslets: bool,
    /// Each fibre's clock within the step being taken (`step/clock.rs`).
    pub(crate) clocks: Vec<FiberClock>,
    /// Where contacts are looked for (`contacts/domain.rs`).
    pub(crate) contact_domain: crate::ContactDomain,
    /// The contact forces of the last step, by pair (the constraint model's warm start).
    pub(crate) contact_memory: crate::contacts::ContactMemory,
    /// The constraint model's pair list, kept across steps (`contacts/verlet.rs`).
    pub(crate) contact_pairs: crate::contacts::PairList,
    /// What the contacts of the last step did.
    pub(crate) contact_summary: crate::contacts::ContactStepSummary,
    /// Each fibre's key in the contacts' order (`contacts/order.rs`; None: its index).
    pub(crate) contact_keys: Option<Vec<u64>>,
    /// The fibres the constraint model stepped again since it last read their capsules
    /// (`contacts/constraint.rs`), scratch of a step.
    pub(crate) contact_restepped: Vec<usize>,
    /// The largest buffers of a step with contacts, kept for the next.
    pub(crate) contact_scratch: crate::contacts::ContactScratch,
}

impl Cloud {
    /// An empty cloud; the parameters are checked.
    pub fn new(params: CloudParams) -> Result<Cloud, Error> {
        params.validate()?;
        Ok(Cloud {
            params,
            fibers: Vec::new(),
            active: Vec::new(),
            offsets: Vec::new(),
            workspaces: Vec::new(),
            time: 0.0,
            reactions: false,
            stresslets: false,
            clocks: Vec::new(),
            contact_domain: crate::ContactDomain::Unbounded,
            contact_memory: Default::default(),
            contact_pairs: Default::default(),
            contact_summary: Default::default(),
            contact_keys: None,
            contact_restepped: Vec::new(),
            contact_scratch: Default::default(),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &CloudParams {
        &self.params
    }

    /// Adds a fibre in its equilibrium shape at rest; returns its index.
    /// Fails with no change beyond [`MAX_FIBERS`] fibres. Constant time apart from the fibre's
    /// own set-up, so a cloud of n fibres is built in O(n).
    pub fn add_fiber(&mut self, spec: &FiberSpec) -> Result<usize, Error> {
        if self.fibers.len() >= MAX_FIBERS {
            return Err(Error::invalid(
                "fibers",
                format!("{} fibres and one more", self.fibers.len()),
                &format!("at most {MAX_FIBERS} fibres in one cloud"),
            ));
        }
        let grown = self
            .fibers
            .try_reserve(1)
            .and_then(|()| self.active.try_reserve(1))
            .and_then(|()| self.offsets.try_reserve(1));
        grown.map_err(|_| Error::OutOfMemory {
            what: "the cloud's fibre list",
            bytes: (self.fibers.len() + 1) * std::mem::size_of::<Fiber>(),
        })?;
        let mut fiber = Fiber::new(spec, &self.params)?;
        fiber.book_reactions(self.reactions);
        fiber.record_stresslets(self.stresslets);
        // Its first segment follows every active segment: one offset appended, so that placing
        // n fibres takes time in proportion to n.
        let offset = match (self.offsets.last(), self.fibers.last(), self.active.last()) {
            (Some(&last), Some(previous), Some(&active)) => {
                last + if active { previous.len() } else { 0 }
            }
            _ => 0,
        };
        self.fibers.push(fiber);
        self.active.push(true);
        self.offsets.push(offset);
        self.key_added_fiber();
        Ok(self.fibers.len() - 1)
    }

    /// Fibres ever added (active or not).
    pub fn fiber_count(&self) -> usize {
        self.fibers.len()
    }

    /// Whether fibre `fiber` is still stepped.
    pub fn is_active(&self, fiber: usize) -> bool {
        self.active.get(fiber).copied().unwrap_or(false)
    }

    /// Stops stepping and reporting a fibre (it left the domain). Its index stays valid.
    pub fn deactivate(&mut self, fiber: usize) -> Result<(), Error> {
        self.check_index(fiber)?;
        self.active[fiber] = false;
        self.update_offsets();
        self.forget_contacts_of(fiber);
        Ok(())
    }

    /// Builds a new fibre from `spec` in the place of the inactive fibre `fiber`, which becomes
    /// active again under the same index: a processor that hands fibres to its neighbours and
    /// receives others keeps as many fibres as it holds at once, not as many as ever passed
    /// through it. Fails with no change when the fibre is active or `spec` is invalid.
    pub fn replace_fiber(&mut self, fiber: usize, spec: &FiberSpec) -> Result<(), Error> {
        self.check_index(fiber)?;
        if self.active[fiber] {
            return Err(Error::invalid(
                "fiber",
                fiber,
                "an inactive fibre (one that was deactivated) to build the new one in its place",
            ));
        }
        let mut built = Fiber::new(spec, &self.params)?;
        built.book_reactions(self.reactions);
        built.record_stresslets(self.stresslets);
        self.fibers[fiber] = built;
        self.active[fiber] = true;
        self.update_offsets();
        self.forget_contacts_of(fiber);
        Ok(())
    }

    fn update_offsets(&mut self) {
        self.offsets.clear();
        let mut k = 0;
        for (fiber, &active) in self.fibers.iter().zip(&self.active) {
            self.offsets.push(k);
            if active {
                k += fiber.len();
            }
        }
    }

    /// Segments of the active fibres.
    pub fn active_segment_count(&self) -> usize {
        self.active_fibers().map(|f| self.fibers[f].len()).sum()
    }

    /// Indices of the active fibres, in order.
    pub fn active_fibers(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.fibers.len()).filter(|&f| self.active[f])
    }

    /// Cloud time, s.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Sets the cloud time (restart), s.
    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    /// The specification fibre `fiber` was built from.
    pub fn spec(&self, fiber: usize) -> Result<&FiberSpec, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].spec())
    }

    /// The segment states of one fibre.
    pub fn segments(&self, fiber: usize) -> Result<&[SegmentState], Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].states())
    }

    /// Segment lengths of one fibre, m.
    pub fn segment_lengths(&self, fiber: usize) -> Result<&[f64], Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].lengths())
    }

    /// Segment diameters of one fibre, m.
    pub fn segment_diameters(&self, fiber: usize) -> Result<&[f64], Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].diameters())
    }

    /// Per joint of one fibre, the deviation of (bend, twist) from equilibrium, rad. Joint j
    /// joins segments j and j+1.
    pub fn joint_deviations(&self, fiber: usize) -> Result<Vec<(f64, f64)>, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].joint_deviations())
    }

    /// Writes the centres of all active segments, 3 values each, into `out`.
    pub fn segment_centres(&self, out: &mut [f64]) -> Result<(), Error> {
        let n = self.active_segment_count();
        if out.len() != 3 * n {
            return Err(Error::BufferLength {
                name: "centres",
                expected: 3 * n,
                got: out.len(),
            });
        }
        let mut k = 0;
        for f in self.active_fibers() {
            for s in self.fibers[f].states() {
                out[3 * k..3 * k + 3].copy_from_slice(s.position.as_slice());
                k += 1;
            }
        }
        Ok(())
    }

    /// Overwrites the state of one fibre (restart). The chain must be closed within 1e-6 of the
    /// fibre length and the frames orthonormal within 1e-6; both are then made exact (a frame only
    /// when off by more than round-off, so that the state a step left is restored bit for bit).
    pub fn restore_fiber(&mut self, fiber: usize, states: &[SegmentState]) -> Result<(), Error> {
        self.check_index(fiber)?;
        self.fibers[fiber].restore(states)
    }

    /// Diagnostics of one fibre.
    pub fn diagnostics(&self, fiber: usize) -> Result<FiberDiagnostics, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].diagnostics(self.params.fluid.viscosity))
    }

    /// Per segment of fibre `fiber` the tension and bending moment at its centre
    /// (`internal_forces.rs`: the mean of its two ends').
    pub fn internal_loads(&self, fiber: usize) -> Result<Vec<SegmentInternalLoad>, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].internal_loads())
    }

    /// The tension at the points 0..=N of fibre `fiber` (its ends and joints) in its last
    /// sub-step, N.
    pub fn joint_tensions(&self, fiber: usize) -> Result<&[f64], Error> {
        self.check_index(fiber)?;
        Ok(&self.fibers[fiber].tension)
    }

    /// The bending moment at the points 0..=N of fibre `fiber` (zero at the ends), N m.
    pub fn joint_bending_moments(&self, fiber: usize) -> Result<Vec<f64>, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].bending_moments())
    }

    /// Time-step limits of one fibre.
    pub fn time_step_limits(&self, fiber: usize) -> Result<TimeStepLimits, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].time_step_limits())
    }

    /// Starts (`true`) or stops booking, for every fibre, what the fluid got from each
    /// segment in a step: [`Cloud::reactions`]. Off by default, so that a one-way coupled
    /// cloud keeps its memory (384 bytes per segment) and its cost. The reactions are zero
    /// until the next step.
    pub fn book_reactions(&mut self, on: bool) {
        self.reactions = on;
        for fiber in &mut self.fibers {
            fiber.book_reactions(on);
        }
    }

    /// What each segment of fibre `fiber` gave the fluid over the sub-steps of the last step
    /// (see [`SegmentReaction`]); empty unless [`Cloud::book_reactions`] is on. After a failed
    /// step, those of the step before, with the state.
    pub fn reactions(&self, fiber: usize) -> Result<&[SegmentReaction], Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].reactions())
    }

    /// What a host spreads at each segment centre of fibre `fiber` for the last step, N s: the
    /// segments' impulses with their own moments (drag torques, axial lines) carried as forces
    /// ([`impulses_with_carried_moments`]), written into `out`; zeros unless
    /// [`Cloud::book_reactions`] is on.
    pub fn spread_impulses(&self, fiber: usize, out: &mut Vec<crate::Vec3>) -> Result<(), Error> {
        self.check_index(fiber)?;
        let f = &self.fibers[fiber];
        crate::impulses_with_carried_moments(f.reactions(), f.states(), out);
        Ok(())
    }

    /// Sets the size of the cells (m) whose flow fibre `fiber` samples under two-way coupling:
    /// its segments then feel slender-body theory's local drag out to the spreading's radius
    /// on such cells, beyond which that flow carries their own disturbance (`drag_two_way.rs`).
    /// None (the default) is the whole fibre's drag, for a flow that does not feel the fibres.
    /// Fails with no change on cells too small for the fibre
    /// ([`crate::least_two_way_cell_size`]) or a fibre with segment hydrodynamics.
    pub fn set_two_way_cell_size(
        &mut self,
        fiber: usize,
        cell_size: Option<f64>,
    ) -> Result<(), Error> {
        self.check_index(fiber)?;
        self.fibers[fiber].set_two_way_cell_size(cell_size, &self.params)
    }

    /// The cell size of fibre `fiber`'s two-way drag, m ([`Cloud::set_two_way_cell_size`]).
    pub fn two_way_cell_size(&self, fiber: usize) -> Result<Option<f64>, Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].two_way_cell_size())
    }

    /// Starts (`true`) or stops recording, for every fibre, its stresslet
    /// ([`FiberDiagnostics::stresslet`], `stresslet.rs`) and its segments' shares of it
    /// ([`Cloud::stresslet_shares`]). Off by default, so that a run that does not ask keeps its
    /// cost; recording changes no result. Zero until the next step.
    pub fn record_stresslets(&mut self, on: bool) {
        self.stresslets = on;
        for fiber in &mut self.fibers {
            fiber.record_stresslets(on);
        }
    }

    /// Per segment of fibre `fiber` its share of the fibre's stresslet in the last sub-step,
    /// N m, symmTensor order (they sum to [`FiberDiagnostics::stresslet`]); empty unless
    /// [`Cloud::record_stresslets`] is on.
    pub fn stresslet_shares(&self, fiber: usize) -> Result<&[crate::SymmTensor], Error> {
        self.check_index(fiber)?;
        Ok(self.fibers[fiber].stresslet_shares())
    }

    /// Sets the loads from outside on the segments of fibre `fiber` (one per segment: a force
    /// at the centre, N, and a torque about it, N m), applied in every sub-step from the next
    /// step on until changed or cleared. Fails with no change on a wrong length or a
    /// non-finite value.
    pub fn set_external_loads(&mut self, fiber: usize, loads: &[SegmentLoad]) -> Result<(), Error> {
        self.check_index(fiber)?;
        let f = &mut self.fibers[fiber];
        check_loads(loads, f.len())?;
        f.set_loads(loads);
        Ok(())
    }

    /// Removes the external loads of fibre `fiber`.
    pub fn clear_external_loads(&mut self, fiber: usize) -> Result<(), Error> {
        self.check_index(fiber)?;
        self.fibers[fiber].set_loads(&[]);
        Ok(())
    }

    pub(crate) fn check_index(&self, fiber: usize) -> Result<(), Error> {
        if fiber < self.fibers.len() {
            Ok(())
        } else {
            Err(Error::FiberIndex {
                index: fiber,
                count: self.fibers.len(),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::CloudParams;

    /// A replaced fibre is active again under its index, with the new specification and the
    /// offsets of the active segments recomputed; an active fibre cannot be replaced.
    #[test]
    fn replaced_fibre_takes_the_inactive_place() {
        let mut cloud = Cloud::new(CloudParams::default()).unwrap();
        for i in 0..3 {
            let mut spec = FiberSpec::straight(4, 1.0e-3, 2.0e-5);
            spec.centre = crate::Vec3::new(i as f64 * 2e-3, 0.0, 0.0);
            cloud.add_fiber(&spec).unwrap();
        }
        let mut other = FiberSpec::straight(6, 2.0e-3, 2.0e-5);
        other.centre = crate::Vec3::new(0.0, 5e-3, 0.0);
        assert!(cloud.replace_fiber(1, &other).is_err(), "fibre 1 is active");
        cloud.deactivate(1).unwrap();
        assert_eq!(cloud.active_segment_count(), 8);
        cloud.replace_fiber(1, &other).unwrap();
        assert!(cloud.is_active(1));
        assert_eq!(cloud.fiber_count(), 3);
        assert_eq!(cloud.segments(1).unwrap().len(), 6);
        assert_eq!(cloud.active_segment_count(), 14);
        assert_eq!(cloud.offsets, vec![0, 4, 10]);
        assert!((cloud.segments(1).unwrap()[0].position.y - 5e-3).abs() < 1e-12);
        assert!(cloud.replace_fiber(3, &other).is_err(), "no fibre 3");
    }

    /// The offsets appended by add_fiber equal the ones recomputed from scratch, also after
    /// fibres of different lengths were deactivated between additions.
    #[test]
    fn appended_offsets_equal_recomputed_ones() {
        let mut cloud = Cloud::new(CloudParams::default()).unwrap();
        for (i, segments) in [3usize, 5, 2, 7, 4, 6].iter().enumerate() {
            let mut spec = FiberSpec::straight(*segments, 1.0e-3, 2.0e-5);
            spec.centre = crate::Vec3::new(i as f64 * 2e-3, 0.0, 0.0);
            cloud.add_fiber(&spec).unwrap();
            if i == 1 || i == 3 {
                cloud.deactivate(i).unwrap();
            }
            let appended = cloud.offsets.clone();
            cloud.update_offsets();
            assert_eq!(appended, cloud.offsets, "after fibre {i}");
        }
        // Active fibres 0, 2, 4, 5 hold 3 + 2 + 4 + 6 segments
        assert_eq!(cloud.offsets, vec![0, 3, 3, 5, 5, 9]);
        assert_eq!(cloud.active_segment_count(), 15);
    }
}
