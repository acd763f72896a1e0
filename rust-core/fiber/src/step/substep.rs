//! One sub-step of one fibre (paper Eqs. 22, 24, 25 and 27), in stages:
//!
//! 1. elastic torques: the bending and twisting torques of the state at the start
//!    (`terms/elasticity.rs`);
//! 2. segment terms: per segment the terms' explicit and implicit parts added up (drag,
//!    gravity, elasticity, inertia, external loads; `terms/`) into its mobilities and its free
//!    velocities;
//! 3. flow check: a flow faster than the one the sub-step length was chosen for rejects it;
//! 4. solve: the connectivity forces and the new velocities, drag, inertia and the
//!    connectivity forces implicit (`joint_system.rs`, or with implicit bending
//!    `implicit_bending.rs`, where the bending torque is linearised about the start of the
//!    sub-step and solved with the rest); 4a, the connectivity forces' own limit and the
//!    tension correction (`connectivity.rs`);
//! 5. joint-turn check: a joint turning by more than half a radian rejects the sub-step;
//! 6. update: positions and frames, the position correction from the anchor, and the booking
//!    of what the fluid gave each segment (`reaction.rs`).
//!
//! A rejection (stages 3, 4a, 5) returns the length to retry with and leaves the state as it
//! was: nothing is stored before stage 6.

use super::connectivity::singular_bending;
use super::joint_system::JointRows;
use super::Scheme;
use crate::drag_viscous::axisymmetric;
use crate::fiber::Fiber;
use crate::frame::rotate_frame;
use crate::step::reaction::DragParts;
use crate::step::workspace::{StepContext, Workspace};
use crate::terms::elasticity::joint_torques;
use crate::terms::gravity::gravity_force;
use crate::terms::inertia::inertia_term;
use crate::terms::inertial_drag::inertial_resistance;
use crate::terms::viscous_drag::{Drag, FluidMotion};
use crate::{Error, Mat3, SegmentRef, Vec3};

/// A joint that turns by more than this in one sub-step signals an unstable step.
const MAX_JOINT_TURN_PER_STEP: f64 = 0.5;

/// The inverse of `perp (I - zz) + axial zz`.
#[inline]
fn axisymmetric_inverse(perp: f64, axial: f64, z: &Vec3) -> Mat3 {
    axisymmetric(1.0 / perp, 1.0 / axial, z)
}

impl Fiber {
    /// One sub-step of size `h` from `time`: `Ok(None)` when taken, `Ok(Some(allowed))` when
    /// rejected (the state as it was, `allowed < h`).
    pub(crate) fn substep(
        &mut self,
        ctx: &StepContext,
        h: f64,
        time: f64,
        work: &mut Workspace,
    ) -> Result<Option<f64>, Error> {
        let params = ctx.params;
        let scheme = Scheme::new(&params.physics, self.len());
        let at = (ctx.fiber, time);

        // 1. Elastic torques.
        joint_torques(
            &self.joints,
            &self.states,
            params.physics.twisting,
            scheme,
            work,
        );

        // 2. Segment terms.
        let (rate, strain_rate) = self.assemble_segments(ctx, h, scheme, work);

        // 3. Flow check.
        self.flow_rate = rate;
        self.strain_rate = strain_rate;
        let max_strain = params.substepping.max_strain_per_substep;
        if params.substepping.automatic && h * rate > 1.5 * max_strain {
            return Ok(Some(max_strain / rate));
        }

        // 4. Solve.
        let joints = JointRows::of(self.anchor, self.len());
        if scheme.implicit_bending {
            self.add_joint_stiffness(h, scheme.implicit_twist, work);
            work.tension_stiffness[..self.len()].fill(0.0);
            if !self.solve_implicit_bending(params.regularisation, joints, work) {
                return Err(singular_bending(ctx.fiber, time));
            }
        } else {
            self.solve_joint_system(params.regularisation, joints, at, work)?;
        }
        if let Some(allowed) = self.check_connectivity(params, h, scheme, joints, at, work)? {
            return Ok(Some(allowed));
        }
        if !scheme.implicit_bending {
            if scheme.spin_solve() {
                self.solve_spins(h, at, work)?;
            }
            self.joint_system_velocities(joints, scheme.spin_solve(), at, work)?;
        }

        // 5. Joint-turn check.
        if let Some(allowed) = self.check_joint_turn(params.substepping.automatic, h, at, work)? {
            return Ok(Some(allowed));
        }

        if ctx.keep_response {
            if scheme.implicit_bending {
                self.response.keep(h, self.len(), work);
            } else if self.len() == 1 && joints.rows == 0 {
                self.response.keep_rigid(h, work);
            }
        }

        // 6. Update (the tension and the stresslet recorded first: with the axes and positions
        // they were solved with).
        self.record_tension(scheme.implicit_bending, joints, work);
        if self.records_stresslets() {
            self.record_stresslet_shares(
                &work.drag,
                &work.new_velocity,
                &work.new_angular_velocity,
            );
        }
        self.update(h, at, work)?;
        Ok(None)
    }

    /// Stage 2: per free segment the flow sample, the terms added up in a fixed order (drag,
    /// gravity, elasticity, inertia, external loads: the order fixes the rounding), and from
    /// them `work.mobility_trans` and `work.free_trans`; for the rotation, with explicit
    /// bending the mobility, the end compliance, the free angular velocity and the spin rows,
    /// with implicit bending the resistance and the torque (`work.rot_diag`, `work.rot_rhs`).
    /// Returns the largest velocity-gradient norm |L| and the largest strain rate
    /// sqrt(2 E:E) found, 1/s.
    fn assemble_segments(
        &self,
        ctx: &StepContext,
        h: f64,
        scheme: Scheme,
        work: &mut Workspace,
    ) -> (f64, f64) {
        let physics = &ctx.params.physics;
        let fluid_properties = (ctx.params.fluid.density, ctx.params.fluid.viscosity);
        let spin_solve = scheme.spin_solve();
        let book = self.books_reactions() || self.records_stresslets();
        let (mut rate, mut strain_rate) = (0.0f64, 0.0f64);
        for i in 0..self.len() {
            let p = &self.props[i];
            let st = &self.states[i];
            if p.clamped {
                clamp_rows(i, scheme, work);
                continue;
            }
            let sample = ctx.flow.sample(
                SegmentRef {
                    fiber: ctx.fiber,
                    segment: i,
                    global: ctx.offset + i,
                },
                &st.position,
            );
            rate = rate.max(sample.gradient.norm());
            strain_rate = strain_rate.max(crate::strain_rate(&sample.gradient));
            let fluid = FluidMotion::of(&sample);
            let z = st.axis();

            let mut drag = Drag::viscous(&p.viscous);
            let relative = fluid.velocity - st.velocity;
            if let Some(r) = inertial_resistance(physics, fluid_properties, p, &z, &relative) {
                drag.add_inertial(&r);
            }
            let drag_explicit = drag.explicit(&fluid, &z);
            if book {
                work.drag[i] = DragParts {
                    resistance: drag.resistance,
                    explicit: drag_explicit,
                    axial_strain: z.dot(&(fluid.strain * z)),
                };
            }
            let mut implicit = drag.resistance;
            let mut explicit = drag_explicit;
            if let Some(g) = &physics.gravity {
                explicit.force += gravity_force(g, p.buoyant_mass);
            }
            explicit.torque += work.torque[i];
            if physics.inertia {
                let (r, l) = inertia_term(&p.inertia, h, &z, st);
                implicit.add(&r);
                explicit.force += l.force;
                explicit.torque += l.torque;
            }
            let external = self.loads.get(i);
            if let Some(e) = external {
                explicit.force += e.force;
                explicit.torque += e.torque;
            }

            // Translation: (m/h + A) v = m/h v_old + A u + F_body + G_{i+1} - G_i.
            let mob_t = axisymmetric_inverse(implicit.trans_perp, implicit.trans_axial, &z);
            work.mobility_trans[i] = mob_t;
            work.free_trans[i] = mob_t * explicit.force;
            // Rotation: (dI/dt + I/h + C) w = I/h w_old + C Omega + H:E + torques, with
            // dI/dt = (I_a - I_p)(q z^T + z q^T), q = w_old x z (see inertia::inertia_rate).
            // In the basis (z, q, z x q) this matrix is block diagonal, which gives its inverse
            // M_r^-1 and the end compliance K = -(l/2)^2 [z]x M_r^-1 [z]x in closed form.
            let (alpha, beta) = (implicit.rot_perp, implicit.rot_axial);
            if scheme.implicit_bending {
                // The rotational resistance itself: the angular velocities are solved together.
                work.rot_diag[i] = axisymmetric(alpha, beta, &z);
                work.rot_rhs[i] = explicit.torque;
                continue;
            }
            let mob_r = axisymmetric_inverse(alpha, beta, &z);
            if spin_solve {
                // Spin about the axis: (I_a/h + C_a) s = I_a/h s_old + C_a Omega.z + z.torque,
                // plus the implicit twist of the joints (`joint_system.rs`).
                let i_h = if physics.inertia {
                    p.inertia.axial / h
                } else {
                    0.0
                };
                let rot_axial = drag.resistance.rot_axial;
                let spin = &mut work.spin;
                spin.diag[i] = i_h + rot_axial;
                spin.rhs[i] = i_h * st.angular_velocity.dot(&z)
                    + rot_axial * fluid.rotation.dot(&z)
                    + work.torque[i].dot(&z);
                if let Some(e) = external {
                    spin.rhs[i] += e.torque.dot(&z);
                }
                spin.lower[i] = 0.0;
                spin.upper[i] = 0.0;
            }
            work.mobility_rot[i] = mob_r;
            // K_i: how a force at an end moves that end by rotation;
            // K = -(l/2)^2 [z]x M_r^-1 [z]x = (l/2)^2 (I - zz) / alpha.
            work.end_compliance[i] = axisymmetric(p.half * p.half / alpha, 0.0, &z);
            work.free_rot[i] = mob_r * explicit.torque;
        }
        (rate, strain_rate)
    }

    /// Stage 5: a joint that would turn by more than half a radian. With automatic sub-stepping
    /// the sub-step is retried shorter (aiming at a quarter radian), else the step is unstable.
    /// This covers what the limits derived for small bends of a straight chain do not (a
    /// coiling fibre).
    pub(super) fn check_joint_turn(
        &self,
        automatic: bool,
        h: f64,
        (fiber, time): (usize, f64),
        work: &Workspace,
    ) -> Result<Option<f64>, Error> {
        let mut worst = 0.0f64;
        let mut worst_joint = 0;
        for j in 0..self.joints.len() {
            let turn = (work.new_angular_velocity[j + 1] - work.new_angular_velocity[j]).norm() * h;
            if turn.is_nan() || turn > worst {
                worst = if turn.is_nan() { f64::INFINITY } else { turn };
                worst_joint = j;
            }
        }
        if worst <= MAX_JOINT_TURN_PER_STEP {
            return Ok(None);
        }
        if automatic && worst.is_finite() {
            return Ok(Some(h * 0.5 * MAX_JOINT_TURN_PER_STEP / worst));
        }
        Err(Error::Unstable {
            fiber,
            joint: worst_joint,
            time,
            dt: h,
            limit: self.time_step_limits().binding(),
        })
    }

    /// Stage 6: the new velocities stored, positions and frames advanced, the joints closed
    /// from the anchor; the reactions booked with the start-of-sub-step axes.
    pub(super) fn update(
        &mut self,
        h: f64,
        (fiber, time): (usize, f64),
        work: &Workspace,
    ) -> Result<(), Error> {
        for i in 0..self.len() {
            let (v, w) = (work.new_velocity[i], work.new_angular_velocity[i]);
            if !self.props[i].clamped && !self.reactions.is_empty() {
                let z = self.states[i].axis();
                let line = crate::stresslet::axial_line(&self.props[i]);
                self.reactions[i].book(h, &z, &work.drag[i], (&v, &w), line);
            }
            let st = &mut self.states[i];
            st.velocity = v;
            st.angular_velocity = w;
            if !self.props[i].clamped {
                st.position += v * h;
                rotate_frame(&mut st.frame, &(w * h));
            }
        }
        self.correct_positions();
        for (i, st) in self.states.iter().enumerate() {
            if !st.position.iter().all(|c| c.is_finite()) {
                return Err(Error::NonFinite {
                    fiber,
                    segment: i,
                    time,
                    quantity: "position",
                });
            }
        }
        Ok(())
    }
}

/// The rows of a clamped segment: no motion (and with the spin solve, the row s_i = 0).
fn clamp_rows(i: usize, scheme: Scheme, work: &mut Workspace) {
    work.mobility_trans[i] = Mat3::zeros();
    work.mobility_rot[i] = Mat3::zeros();
    work.end_compliance[i] = Mat3::zeros();
    work.free_trans[i] = Vec3::zeros();
    work.free_rot[i] = Vec3::zeros();
    if scheme.implicit_bending {
        work.rot_diag[i] = Mat3::zeros();
        work.rot_rhs[i] = Vec3::zeros();
    }
    if scheme.spin_solve() {
        let spin = &mut work.spin;
        spin.diag[i] = 1.0;
        spin.rhs[i] = 0.0;
        spin.lower[i] = 0.0;
        spin.upper[i] = 0.0;
    }
}
