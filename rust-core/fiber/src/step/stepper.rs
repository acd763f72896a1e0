//! The cloud's stepper: a step of every active fibre, each on its own clock (`clock.rs`), in
//! contiguous chunks of fibres on the worker threads. [`Cloud::step`] takes a step whole;
//! [`Cloud::begin_step`] gives a [`CloudStep`] that brings every fibre to common times inside
//! the step ([`CloudStep::advance_to`]), where the states can be read and the external loads
//! changed before the fibres go on, as contacts between fibres need. A step that fails, or one
//! dropped unfinished, leaves every fibre as before it.

use super::clock::{advance_fiber, FiberClock};
use crate::fiber::Fiber;
use crate::step::workspace::{StepContext, Workspace};
use crate::{Cloud, Error, FlowField, SegmentLoad, StepReport};

/// A step of a cloud in progress, from [`Cloud::begin_step`]: advance it to common times
/// inside the step, then [`CloudStep::finish`] it. Dropped unfinished, or after a failed
/// advance, it leaves the cloud as before the step.
pub struct CloudStep<'a> {
    cloud: &'a mut Cloud,
    dt: f64,
    /// Time into the step every active fibre has reached, s.
    reached: f64,
    /// Rolled back (after a failure) or finished: nothing is left to undo.
    done: bool,
}

impl Cloud {
    /// Advances every active fibre by `dt`, sub-stepping as the parameters say. The flow is
    /// sampled at each segment's current centre at every sub-step. On error no fibre changes.
    ///
    /// With contacts on ([`crate::Contacts`]) the step also finds and resolves them
    /// (`contacts/`); [`Cloud::begin_step`] is then refused.
    pub fn step(&mut self, dt: f64, flow: &dyn FlowField) -> Result<StepReport, Error> {
        if self.params.contacts.on() {
            if !(dt.is_finite() && dt > 0.0) {
                return Err(Error::invalid("dt", dt, "a finite time step > 0 s"));
            }
            return self.step_with_contacts(dt, flow);
        }
        self.step_plain(dt, flow)
    }

    /// A step without contacts.
    pub(crate) fn step_plain(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
    ) -> Result<StepReport, Error> {
        let mut step = self.begin_free_step(dt)?;
        step.advance_to(dt, flow)?;
        step.finish()
    }

    /// Starts a step of `dt`, s: every fibre's state is saved (a failure rolls all of them back
    /// to it) and its reactions are zeroed. Nothing moves until [`CloudStep::advance_to`].
    ///
    /// Refused with contacts on: their forces are solved over whole steps ([`Cloud::step`]),
    /// and a step taken in parts would let the fibres pass through each other.
    pub fn begin_step(&mut self, dt: f64) -> Result<CloudStep<'_>, Error> {
        if self.params.contacts.on() {
            return Err(Error::invalid(
                "step",
                "begin_step with contacts on",
                "Cloud::step, which resolves the contacts over the whole step",
            ));
        }
        self.begin_free_step(dt)
    }

    /// [`Cloud::begin_step`] without contacts, whatever the parameters say (the contacts'
    /// own free step).
    pub(crate) fn begin_free_step(&mut self, dt: f64) -> Result<CloudStep<'_>, Error> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(Error::invalid("dt", dt, "a finite time step > 0 s"));
        }
        // Every fibre saves its state first, so that a failure anywhere rolls all of them back
        // to the state before this step, whichever fibres the failing thread reached.
        for fiber in &mut self.fibers {
            fiber.save();
        }
        self.clocks.clear();
        self.clocks.resize(self.fibers.len(), FiberClock::start());
        Ok(CloudStep {
            cloud: self,
            dt,
            reached: 0.0,
            done: false,
        })
    }
}

impl CloudStep<'_> {
    /// The cloud, every active fibre at the time reached ([`CloudStep::time`]).
    pub fn cloud(&self) -> &Cloud {
        self.cloud
    }

    /// The cloud, to resolve contacts inside the step.
    pub(crate) fn cloud_mut(&mut self) -> &mut Cloud {
        self.cloud
    }

    /// The cloud time every active fibre has reached, s.
    pub fn time(&self) -> f64 {
        self.cloud.time + self.reached
    }

    /// Sets the external loads of fibre `fiber` for the rest of the step (and after it, as
    /// [`Cloud::set_external_loads`]).
    pub fn set_external_loads(&mut self, fiber: usize, loads: &[SegmentLoad]) -> Result<(), Error> {
        self.cloud.set_external_loads(fiber, loads)
    }

    /// Brings every active fibre to `until` into the step, s (`0 < until <= dt`, not before
    /// the time already reached): each takes the sub-steps of its own plan, the one that would
    /// cross `until` ending there. On error every fibre is rolled back to the start of the
    /// step, and the step can go no further.
    pub fn advance_to(&mut self, until: f64, flow: &dyn FlowField) -> Result<(), Error> {
        if self.done {
            return Err(Error::invalid(
                "step",
                "a step that failed or finished",
                "a step in progress (begin another one)",
            ));
        }
        if !(until.is_finite() && until >= self.reached && until <= self.dt) {
            return Err(Error::invalid(
                "until",
                until,
                &format!(
                    "a time into the step from {:e} (reached) to {:e} s (the step)",
                    self.reached, self.dt
                ),
            ));
        }
        let result = self.cloud.advance_fibers(self.dt, until, flow);
        if result.is_err() {
            self.roll_back();
        } else {
            self.reached = until;
        }
        result
    }

    /// Ends the step: every active fibre must have reached its end. The cloud time advances
    /// by the step; the report counts the sub-steps.
    pub fn finish(mut self) -> Result<StepReport, Error> {
        if self.done || self.reached < self.dt {
            return Err(Error::invalid(
                "step",
                format!("finished at {:e} of {:e} s", self.reached, self.dt),
                "a step advanced to its end",
            ));
        }
        self.done = true;
        let cloud = &mut *self.cloud;
        cloud.time += self.dt;
        Ok(cloud.step_report())
    }

    fn roll_back(&mut self) {
        for fiber in &mut self.cloud.fibers {
            fiber.rollback();
        }
        self.done = true;
    }
}

impl Drop for CloudStep<'_> {
    fn drop(&mut self) {
        if !self.done {
            self.roll_back();
        }
    }
}

impl Cloud {
    /// Every active fibre to `until` into the step of `dt`, on the worker threads.
    pub(crate) fn advance_fibers(
        &mut self,
        dt: f64,
        until: f64,
        flow: &dyn FlowField,
    ) -> Result<(), Error> {
        let time = self.time;
        let params = self.params;
        let threads = match params.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get()),
            t => t,
        }
        .min(self.fibers.len().max(1));
        let longest = self.fibers.iter().map(Fiber::len).max().unwrap_or(0);
        if self.workspaces.len() < threads {
            self.workspaces
                .resize_with(threads, || Workspace::for_segments(longest));
        }
        for w in &mut self.workspaces {
            w.fit(longest, self.reactions || self.stresslets);
        }
        let active = &self.active;
        let offsets = &self.offsets;
        let keep_response = params.contacts.model == crate::ContactModel::Constraint;
        // Contiguous chunks of fibres, one per thread; nothing is allocated on one thread.
        let run = |first: usize,
                   chunk: &mut [Fiber],
                   clocks: &mut [FiberClock],
                   work: &mut Workspace|
         -> Result<(), Error> {
            for (k, (fiber, clock)) in chunk.iter_mut().zip(clocks.iter_mut()).enumerate() {
                let f = first + k;
                if active[f] {
                    let ctx = StepContext {
                        params: &params,
                        flow,
                        fiber: f,
                        offset: offsets[f],
                        keep_response,
                    };
                    advance_fiber(fiber, clock, &ctx, (dt, time, until), work)?;
                }
            }
            Ok(())
        };
        if threads <= 1 {
            return run(
                0,
                &mut self.fibers,
                &mut self.clocks,
                &mut self.workspaces[0],
            );
        }
        let per = self.fibers.len().div_ceil(threads);
        std::thread::scope(|scope| {
            let handles: Vec<_> = self
                .fibers
                .chunks_mut(per)
                .zip(self.clocks.chunks_mut(per))
                .zip(self.workspaces.iter_mut())
                .enumerate()
                .map(|(c, ((chunk, clocks), work))| {
                    scope.spawn(move || run(c * per, chunk, clocks, work))
                })
                .collect();
            let mut first = Ok(());
            for h in handles {
                let r = h.join().unwrap_or_else(|p| std::panic::resume_unwind(p));
                if first.is_ok() {
                    first = r;
                }
            }
            first
        })
    }
}

impl Cloud {
    /// The report of the step just taken: the cloud's time and the active fibres' sub-steps.
    pub(crate) fn step_report(&self) -> StepReport {
        let mut report = StepReport {
            time: self.time,
            ..Default::default()
        };
        for f in self.active_fibers() {
            let s = self.fibers[f].last_substeps();
            report.max_substeps = report.max_substeps.max(s);
            report.total_substeps += s as u64;
        }
        report
    }
}
