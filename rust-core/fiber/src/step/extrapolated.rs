//! Richardson extrapolation of the implicit sub-step ([`crate::TimeIntegration::Extrapolated`]).
//!
//! The linearly implicit Euler sub-step of `substep.rs` is a smooth one-step map with a
//! local error `C h^2 + O(h^3)`. From the same state, one sub-step of h gives `y_1`, two of h/2
//! give `y_2`; `2 y_2 - y_1` cancels the `h^2` term: a second-order step. For the test equation
//! `y' = lambda y` its amplification is `R(z) = 2 / (1 - z/2)^2 - 1 / (1 - z)`, `z = h lambda`:
//! `|R| < 1` in the whole left half plane (A-stable) and `R -> 0` as `z -> -inf` (L-stable), so
//! the stiff bending and inertial modes are damped as by the Euler step itself, while the slow
//! motion (the orbit in the flow, the growth of a buckling mode) is second order. It costs three
//! solves per sub-step.
//!
//! Where it loses order: with the twist implicit (`Physics::implicit_twisting`, the default),
//! the twist of a joint relaxes within a step far shorter than the motion's (its axial drag is
//! small), while the part of the twisting torque normal to the segment axes stays explicit
//! (`terms/elasticity.rs`); the extrapolation then cancels only part of the error of that stiff
//! coupling, and halving the step divides the error by 2.4 to 3.5 instead of 4
//! (`tests/extrapolated.rs`), still well below the Euler error at the same cost. Without
//! twisting (planar motion) or with the explicit twist it is second order.
//!
//! What is combined: positions, velocities and angular velocities linearly; frames as
//! `2 R_2 - R_1`, re-orthonormalised (the two differ by O(h^2), so the projection changes the
//! result by O(h^4)); then the joints are closed from the anchor as after every sub-step, so the
//! segment lengths and the joints stay exact. Every check of the Euler sub-step (flow strain,
//! geometric stiffness, joint turn) runs on each of the three; a rejection by any of them
//! rejects the whole sub-step with the state as it was. The booked reactions
//! (`reaction.rs`) are combined as the velocities are, `2 r_2 - r_1`.

use crate::fiber::Fiber;
use crate::frame::orthonormalize;
use crate::step::workspace::{StepContext, Workspace};
use crate::{Error, SegmentReaction, SegmentState};

impl Fiber {
    /// One extrapolated sub-step of size `h` from `time`. `Ok(Some(allowed))` when a part was
    /// rejected: the state is as before the call and `allowed < h`.
    pub(crate) fn extrapolated_substep(
        &mut self,
        ctx: &StepContext,
        h: f64,
        time: f64,
        work: &mut Workspace,
    ) -> Result<Option<f64>, Error> {
        let mut start = std::mem::take(&mut work.step_start);
        let mut single = std::mem::take(&mut work.single_step);
        start.clear();
        start.extend_from_slice(&self.states);
        let mut booked = std::mem::take(&mut work.reaction_start);
        booked.clear();
        booked.extend_from_slice(&self.reactions);
        let result = self.extrapolate(ctx, h, time, work, (&start, &booked), &mut single);
        if !matches!(result, Ok(None)) {
            self.states.copy_from_slice(&start);
            self.reactions.copy_from_slice(&booked);
        }
        work.step_start = start;
        work.single_step = single;
        work.reaction_start = booked;
        result
    }

    fn extrapolate(
        &mut self,
        ctx: &StepContext,
        h: f64,
        time: f64,
        work: &mut Workspace,
        (start, booked): (&[SegmentState], &[SegmentReaction]),
        single: &mut Vec<SegmentState>,
    ) -> Result<Option<f64>, Error> {
        // y_1: one sub-step of h (a rejection leaves the state as it was).
        if let Some(allowed) = self.substep(ctx, h, time, work)? {
            return Ok(Some(allowed));
        }
        single.clear();
        single.extend_from_slice(&self.states);
        self.states.copy_from_slice(start);
        let mut single_booked = std::mem::take(&mut work.reaction_single);
        single_booked.clear();
        single_booked.extend_from_slice(&self.reactions);
        self.reactions.copy_from_slice(booked);
        // y_2: two sub-steps of h/2. A rejection there allows twice its half-step, still < h.
        let half = 0.5 * h;
        let mut halves = Ok(None);
        for k in 0..2 {
            halves = self.substep(ctx, half, time + k as f64 * half, work);
            if !matches!(halves, Ok(None)) {
                break;
            }
        }
        for (r, one) in self.reactions.iter_mut().zip(single_booked.iter()) {
            r.extrapolate(one);
        }
        work.reaction_single = single_booked;
        if let Some(allowed) = halves? {
            return Ok(Some(2.0 * allowed));
        }
        for (st, one) in self.states.iter_mut().zip(single.iter()) {
            st.position = st.position * 2.0 - one.position;
            st.velocity = st.velocity * 2.0 - one.velocity;
            st.angular_velocity = st.angular_velocity * 2.0 - one.angular_velocity;
            st.frame = st.frame * 2.0 - one.frame;
            orthonormalize(&mut st.frame);
        }
        self.correct_positions();
        self.check_result(ctx.fiber, time + h)?;
        Ok(None)
    }
}
