//! The clock of one fibre within a cloud's step: how many sub-steps the step takes, their
//! retries, and how far into the step the fibre got, kept by the cloud's stepper
//! (`stepper.rs`) so that every fibre can be brought to common times inside a step.
//!
//! Each requested step is split into equal sub-steps below `safety` times the binding elastic
//! limit and below `max_strain_per_substep / |L|` for the largest velocity gradient the fibre
//! saw in its last sub-step, and no longer than the connectivity forces' limit found then; a
//! sub-step that is rejected (`substep.rs`: a faster flow, the connectivity forces, a joint
//! turning too far) splits the rest of the step into equal shorter ones. A stop inside the step
//! (a common time of the cloud) ends the sub-step that would cross it there and splits the rest
//! of the step again into as many equal sub-steps as remained; without stops the sub-steps are
//! those of the plan.

use crate::fiber::Fiber;
use crate::step::workspace::{StepContext, Workspace};
use crate::{CloudParams, Error, TimeIntegration};

/// Where one fibre is within a step.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct FiberClock {
    /// The sub-steps are planned (at the fibre's first advance in the step).
    planned: bool,
    /// Time into the step reached, s.
    t: f64,
    /// Length of the next sub-steps, s.
    h: f64,
    /// Sub-steps left in the plan.
    remaining: u64,
    /// Sub-steps taken.
    count: u64,
}

impl FiberClock {
    /// A clock at the start of a step, to be planned at the fibre's first advance.
    pub(crate) fn start() -> FiberClock {
        FiberClock::default()
    }
}

/// Sub-steps for a requested step: below `safety` times the binding elastic limit, and below
/// `max_strain_per_substep / |L|` for the largest velocity gradient `rate` the fibre saw last.
fn substeps_for(
    fiber: &Fiber,
    index: usize,
    dt: f64,
    rate: f64,
    params: &CloudParams,
) -> Result<u32, Error> {
    let sub = &params.substepping;
    if !sub.automatic {
        return Ok(1);
    }
    let elastic = fiber.time_step_limits().binding() * sub.safety;
    let flow = if rate > 0.0 {
        sub.max_strain_per_substep / rate
    } else {
        f64::INFINITY
    };
    let limit = elastic.min(flow);
    if !limit.is_finite() {
        return Ok(1);
    }
    let needed = (dt / limit).ceil().max(1.0);
    if needed > sub.max_substeps as f64 {
        return Err(Error::TooManySubsteps {
            fiber: index,
            needed: needed.min(u64::MAX as f64) as u64,
            max: sub.max_substeps,
            dt,
            limit: limit / sub.safety.min(1.0),
        });
    }
    Ok(needed as u32)
}

/// The plan of a step of `dt` for a fibre: equal sub-steps, starting from the connectivity
/// forces' limit of the previous step.
fn plan(fiber: &Fiber, index: usize, dt: f64, params: &CloudParams) -> Result<FiberClock, Error> {
    let n = substeps_for(fiber, index, dt, fiber.flow_rate, params)?;
    let mut h = dt / n as f64;
    if params.substepping.automatic {
        let geometric = params.substepping.safety * fiber.geometric_limit;
        if geometric < h {
            h = dt / (dt / geometric).ceil();
        }
    }
    Ok(FiberClock {
        planned: true,
        t: 0.0,
        h,
        remaining: ((dt / h).round() as u64).max(1),
        count: 0,
    })
}

/// Advances `fiber` within the step of `dt` from cloud time `time` until `until` into the step
/// (`until = dt`: to its end), taking sub-steps as its clock says. At the end of the step the
/// state is checked and the sub-steps counted for the diagnostics.
pub(crate) fn advance_fiber(
    fiber: &mut Fiber,
    clock: &mut FiberClock,
    ctx: &StepContext,
    (dt, time, until): (f64, f64, f64),
    work: &mut Workspace,
) -> Result<(), Error> {
    let params = ctx.params;
    if !clock.planned {
        fiber.clear_reactions();
        if ctx.keep_response {
            fiber.response.start(time);
        }
        *clock = plan(fiber, ctx.fiber, dt, params)?;
    }
    let stop = until < dt;
    let c = clock;
    while c.remaining > 0 && !(stop && c.t >= until) {
        let planned = if c.remaining == 1 { dt - c.t } else { c.h };
        // A stop inside the step ends the sub-step that reaches it there.
        let landing = stop && c.t + planned >= until;
        let this = if landing { until - c.t } else { planned };
        let outcome = match params.substepping.time_integration {
            TimeIntegration::Euler => fiber.substep(ctx, this, time + c.t, work)?,
            TimeIntegration::Extrapolated => {
                fiber.extrapolated_substep(ctx, this, time + c.t, work)?
            }
        };
        match outcome {
            None if landing => {
                c.t = until;
                c.count += 1;
                c.h = (dt - c.t) / c.remaining as f64;
            }
            None => {
                c.t += this;
                c.count += 1;
                c.remaining -= 1;
            }
            Some(allowed) => {
                c.remaining = ((dt - c.t) / allowed).ceil().max(1.0) as u64;
                c.h = (dt - c.t) / c.remaining as f64;
            }
        }
        if c.count + c.remaining > params.substepping.max_substeps as u64 {
            return Err(Error::TooManySubsteps {
                fiber: ctx.fiber,
                needed: c.count + c.remaining,
                max: params.substepping.max_substeps,
                dt,
                limit: c.h / params.substepping.safety,
            });
        }
    }
    if c.remaining == 0 {
        fiber.check_result(ctx.fiber, time + dt)?;
        fiber.set_last_substeps(c.count as u32);
    } else {
        fiber.check_result(ctx.fiber, time + until)?;
    }
    Ok(())
}
