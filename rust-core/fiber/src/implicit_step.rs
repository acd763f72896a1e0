//! The implicit step of one fibre (paper Eqs. 22, 24, 25 and 27): drag, inertia and the
//! connectivity forces implicit, elastic torques explicit; then the frame rotation and the
//! position correction.
//!
//! Unknowns per segment i: velocity v_i and angular velocity w_i; per joint k (between
//! segments k-1 and k) the connectivity force G_k that segment k exerts on segment k-1.
//! Segment i feels `G_{i+1} - G_i` and the torque `(l_i/2) z_i x (G_{i+1} + G_i)`. Eliminating
//! v and w, the velocity-level joint closure
//! `v_{k-1} + (l_{k-1}/2) w_{k-1} x z_{k-1} = v_k - (l_k/2) w_k x z_k`
//! (the time derivative of Eq. 3; the printed Eq. 4 has the sign of its right-hand side
//! reversed) becomes a block-tridiagonal system in the G_k, solved in O(N). A pinned end adds the
//! joint k = 0 or k = N, whose far side is the fixed point.
//!
//! With [`crate::Bending::Implicit`] (the default) the bending torque is linearised about the
//! start of the sub-step instead, which couples neighbouring angular velocities; steps 3 to 4
//! then solve one 6x6 block-tridiagonal system in `(w_i, G_i)` (see `implicit_bending.rs`).

use crate::drag_inertial::{cross_flow_speed, InertialResistance};
use crate::drag_viscous::axisymmetric;
use crate::elasticity::{bend_vector, line_of_centres, twist_angle};
use crate::fiber::{Anchor, Fiber, StepContext, Workspace};
use crate::frame::rotate_frame;
use crate::implicit_bending::bend_linearisation;
use crate::tridiagonal::BlockTridiagonal;
use crate::{Bending, Error, InertialDrag, Mat3, SegmentRef, Vec3};

/// A joint that turns by more than this in one sub-step signals an unstable step.
const MAX_JOINT_TURN_PER_STEP: f64 = 0.5;

/// How many times a sub-step's implicit-bending system is solved again with the tension
/// stiffness of its latest forces (step 3a) before the sub-step is rejected as too long: one
/// correction meets the steady tension of a towed or stretched fibre; a second covers a tension
/// that the first changes.
const MAX_TENSION_CORRECTIONS: usize = 2;

fn singular_bending(fiber: usize, time: f64) -> Error {
    Error::NonFinite {
        fiber,
        segment: 0,
        time,
        quantity: "velocities (singular implicit bending system)",
    }
}

/// The force G_k of joint k after the solve of step 3 (zero at a free end): from the implicit
/// bending system, or else from the joint system of rows `k_lo..=k_hi`.
#[inline]
fn solved_joint_force(
    sys: &BlockTridiagonal,
    joint_force: &[Vec3],
    implicit_bending: bool,
    k: usize,
    (k_lo, k_hi, rows): (usize, usize, usize),
) -> Vec3 {
    if implicit_bending {
        joint_force[k]
    } else if k < k_lo || k > k_hi || rows == 0 {
        Vec3::zeros()
    } else {
        sys.solution[k - k_lo]
    }
}

/// The inverse of `perp (I - zz) + axial zz`.
#[inline]
fn axisymmetric_inverse(perp: f64, axial: f64, z: &Vec3) -> Mat3 {
    axisymmetric(1.0 / perp, 1.0 / axial, z)
}

impl Fiber {
    /// One sub-step of size `h` from `time`.
    pub(crate) fn substep(
        &mut self,
        ctx: &StepContext,
        h: f64,
        time: f64,
        work: &mut Workspace,
    ) -> Result<Option<f64>, Error> {
        let (fiber, offset, flow, params) = (ctx.fiber, ctx.offset, ctx.flow, ctx.params);
        let n = self.states.len();
        let physics = &params.physics;
        let implicit_twist = physics.twisting && physics.implicit_twisting && n > 1;
        let implicit_bending = physics.bending == Bending::Implicit && n > 1;
        // The scalar spin solve of the implicit twist; implicit bending solves the spins in its
        // own system.
        let spin_solve = implicit_twist && !implicit_bending;
        let eta = params.fluid.viscosity;
        let rho = params.fluid.density;

        // 1. Explicit elastic torques from the state at the start of the step.
        for t in work.torque.iter_mut() {
            *t = Vec3::zeros();
        }
        for j in 0..self.joints.len() {
            let joint = &self.joints[j];
            let rest = if joint.straight {
                self.states[j].frame
            } else {
                self.states[j].frame * joint.rest_rotation
            };
            let next = &self.states[j + 1];
            let bend = bend_vector(&rest, &next.frame) * joint.k_bend;
            if implicit_bending {
                let z_rest = rest.column(2).into_owned();
                work.bend_stiffness[j] = bend_linearisation(&next.axis(), &z_rest) * joint.k_bend;
            }
            work.torque[j + 1] += bend;
            work.torque[j] -= bend;
            if physics.twisting && joint.k_twist > 0.0 {
                let c = line_of_centres(&self.states[j].position, &next.position);
                let alpha = twist_angle(&rest, &next.frame, &c);
                let t = c * (joint.k_twist * alpha);
                if implicit_twist {
                    // Only the part normal to each segment's axis stays explicit; the axial
                    // part is solved with the spins below.
                    let (z0, z1) = (self.states[j].axis(), next.axis());
                    work.twist[j] = alpha;
                    work.twist_axis_prev[j] = z0.dot(&c);
                    work.twist_axis_next[j] = z1.dot(&c);
                    work.torque[j + 1] += t - z1 * z1.dot(&t);
                    work.torque[j] -= t - z0 * z0.dot(&t);
                } else {
                    work.torque[j + 1] += t;
                    work.torque[j] -= t;
                }
            }
        }

        // 2. Per segment: the mobilities and the free (unconstrained) velocities.
        let mut rate = 0.0f64;
        for i in 0..n {
            let p = &self.props[i];
            let st = &self.states[i];
            let z = st.axis();
            if p.clamped {
                work.mobility_trans[i] = Mat3::zeros();
                work.mobility_rot[i] = Mat3::zeros();
                work.end_compliance[i] = Mat3::zeros();
                work.free_trans[i] = Vec3::zeros();
                work.free_rot[i] = Vec3::zeros();
                if implicit_bending {
                    work.rot_diag[i] = Mat3::zeros();
                    work.rot_rhs[i] = Vec3::zeros();
                }
                if spin_solve {
                    // A clamped segment does not spin: the row s_i = 0.
                    let spin = &mut work.spin;
                    spin.diag[i] = 1.0;
                    spin.rhs[i] = 0.0;
                    spin.lower[i] = 0.0;
                    spin.upper[i] = 0.0;
                }
                continue;
            }
            let sample = flow.sample(
                SegmentRef {
                    fiber,
                    segment: i,
                    global: offset + i,
                },
                &st.position,
            );
            let u = sample.velocity;
            let grad = sample.gradient;
            rate = rate.max(grad.norm());
            let strain = 0.5 * (grad + grad.transpose());
            let vorticity_half = 0.5
                * Vec3::new(
                    grad[(2, 1)] - grad[(1, 2)],
                    grad[(0, 2)] - grad[(2, 0)],
                    grad[(1, 0)] - grad[(0, 1)],
                );

            let mut trans_perp = p.viscous.trans_perp;
            let mut rot_perp = p.viscous.rot_perp;
            let mut strain_coupling = p.viscous.strain;
            let use_inertial = match physics.inertial_drag {
                InertialDrag::Off => None,
                InertialDrag::On => Some(cross_flow_speed(&z, &(u - st.velocity))),
                InertialDrag::Auto => {
                    let v_perp = cross_flow_speed(&z, &(u - st.velocity));
                    (rho * p.diameter * v_perp > physics.auto_reynolds * eta).then_some(v_perp)
                }
            };
            if let Some(v_perp) = use_inertial {
                let r = InertialResistance::new(
                    physics.drag_coefficient,
                    rho,
                    p.length,
                    p.diameter,
                    v_perp,
                );
                trans_perp += r.trans_perp;
                rot_perp += r.rot_perp;
                strain_coupling += r.rot_perp;
            }
            let trans_axial = p.viscous.trans_axial;
            let rot_axial = p.viscous.rot_axial;
            // `perp (I - zz) + axial zz` applied to v, without forming the matrix.
            let axi = |perp: f64, axial: f64, v: &Vec3| v * perp + z * ((axial - perp) * z.dot(v));

            // Translation: (m/h + A) v = m/h v_old + A u + F_body + G_{i+1} - G_i.
            let mut force = axi(trans_perp, trans_axial, &u);
            let mut torque = axi(rot_perp, rot_axial, &vorticity_half)
                + strain_coupling * z.cross(&(strain * z))
                + work.torque[i];
            if let Some(g) = &physics.gravity {
                force += g * p.buoyant_mass;
            }
            // Rotation: (dI/dt + I/h + C) w = I/h w_old + C Omega + H:E + torques, with
            // dI/dt = (I_a - I_p)(q z^T + z q^T), q = w_old x z (see inertia::inertia_rate).
            // In the basis (z, q, z x q) this matrix is block diagonal, which gives its inverse
            // M_r^-1 and the end compliance K = -(l/2)^2 [z]x M_r^-1 [z]x in closed form.
            let (m_h, alpha, beta) = if physics.inertia {
                let m_h = p.inertia.mass / h;
                let (ip, ia) = (p.inertia.perp / h, p.inertia.axial / h);
                force += st.velocity * m_h;
                let w = &st.angular_velocity;
                // The gyroscopic term (dI/dt) w = (I_a - I_p) (z.w) (w x z) (Eq. 23) is taken
                // at the old angular velocity. Applied to the new one, as (dI/dt)_{n-1} w_n, it
                // couples w_n with a matrix that is singular at |w| h = sqrt(I_a / I_p) when
                // drag is small (a pendulum, a fibre in air), although (dI/dt) w vanishes for
                // every w normal to the axis.
                torque +=
                    axi(ip, ia, w) - w.cross(&z) * ((p.inertia.axial - p.inertia.perp) * z.dot(w));
                (m_h, rot_perp + ip, rot_axial + ia)
            } else {
                (0.0, rot_perp, rot_axial)
            };
            let mob_t = axisymmetric_inverse(trans_perp + m_h, trans_axial + m_h, &z);
            work.mobility_trans[i] = mob_t;
            work.free_trans[i] = mob_t * force;
            if implicit_bending {
                // The rotational resistance itself: the angular velocities are solved together.
                work.rot_diag[i] = axisymmetric(alpha, beta, &z);
                work.rot_rhs[i] = torque;
                continue;
            }
            let mob_r = axisymmetric_inverse(alpha, beta, &z);
            // K = -(l/2)^2 [z]x M_r^-1 [z]x = (l/2)^2 (I - zz) / alpha.
            let end_compliance = axisymmetric(p.half * p.half / alpha, 0.0, &z);
            if spin_solve {
                // Spin about the axis: (I_a/h + C_a) s = I_a/h s_old + C_a Omega.z + z.torque,
                // plus the implicit twist of the joints (assembled below).
                let i_h = if physics.inertia {
                    p.inertia.axial / h
                } else {
                    0.0
                };
                let spin = &mut work.spin;
                spin.diag[i] = i_h + rot_axial;
                spin.rhs[i] = i_h * st.angular_velocity.dot(&z)
                    + rot_axial * vorticity_half.dot(&z)
                    + work.torque[i].dot(&z);
                spin.lower[i] = 0.0;
                spin.upper[i] = 0.0;
            }
            work.mobility_rot[i] = mob_r;
            // K_i: how a force at an end moves that end by rotation.
            work.end_compliance[i] = end_compliance;
            work.free_rot[i] = mob_r * torque;
        }

        // A flow faster than the one this sub-step length was chosen for: retry shorter.
        self.flow_rate = rate;
        let max_strain = params.substepping.max_strain_per_substep;
        if params.substepping.automatic && h * rate > 1.5 * max_strain {
            return Ok(Some(max_strain / rate));
        }

        // 3. Assemble the joint closure rows k_lo..=k_hi (row r = k - k_lo).
        let k_lo = usize::from(!matches!(self.anchor, Anchor::Start(_)));
        let k_hi = if matches!(self.anchor, Anchor::End(_)) {
            n
        } else {
            n - 1
        };
        let rows = (k_hi + 1).saturating_sub(k_lo);
        if implicit_bending {
            self.add_joint_stiffness(h, implicit_twist, work);
            work.tension_stiffness[..n].fill(0.0);
            if !self.solve_implicit_bending(params.regularisation, (k_lo, k_hi), work) {
                return Err(singular_bending(fiber, time));
            }
        }
        let sys = &mut work.system;
        for k in k_lo..=k_hi.max(k_lo) {
            if rows == 0 || implicit_bending {
                break;
            }
            let r = k - k_lo;
            let mut diag = Mat3::zeros();
            let mut lower = Mat3::zeros();
            let mut upper = Mat3::zeros();
            let mut rhs = Vec3::zeros();
            if k >= 1 {
                // Segment k-1, its + end.
                let i = k - 1;
                let (mt, kc) = (work.mobility_trans[i], work.end_compliance[i]);
                diag += mt + kc;
                lower = kc - mt;
                let hz = self.states[i].axis() * self.props[i].half;
                // p+ = v_free - (l/2) z x w_free
                rhs -= work.free_trans[i] - hz.cross(&work.free_rot[i]);
            }
            if k < n {
                // Segment k, its - end.
                let i = k;
                let (mt, kc) = (work.mobility_trans[i], work.end_compliance[i]);
                diag += mt + kc;
                upper = kc - mt;
                let hz = self.states[i].axis() * self.props[i].half;
                // p- = v_free + (l/2) z x w_free
                rhs += work.free_trans[i] + hz.cross(&work.free_rot[i]);
            }
            sys.diag[r] = diag;
            sys.lower[r] = lower;
            sys.upper[r] = upper;
            sys.rhs[r] = rhs;
        }
        if !implicit_bending && !sys.solve(rows, params.regularisation) {
            return Err(Error::NonFinite {
                fiber,
                segment: 0,
                time,
                quantity: "connectivity force (singular joint system)",
            });
        }
        let joints = (k_lo, k_hi, rows);

        // 3a. The connectivity forces' own time-step limit (geometric stiffness): a force G at
        // the ends of a segment turned by theta exerts the torque (l/2)|G| theta per end, a
        // stiffness k = (l/2)(|G_i| + |G_{i+1}|) in the zig-zag mode, restoring in tension and
        // driving buckling in compression. Both need h below the limit of the bending analysis
        // with this k (see `connectivity_limit`). Computed from the forces just solved; a
        // sub-step that is too long is rejected before anything changes, and the caller retries
        // with the returned length.
        //
        // With implicit bending a tension too stiff for the sub-step is made implicit instead
        // (the tension correction): the torque (l/2) z x G at the end of the sub-step, with the
        // axis turned by h w x z, differs from the one at its start axis by
        // `(l/2) h (w x z) x (G_i + G_{i+1})`, whose part normal to the axis is
        // `-h k_t (I - z z^T) w` with `k_t = (l/2) z.(G_i + G_{i+1})`, the tension stiffness
        // (its axial part, `(l/2) h w.G_perp` with G_perp the load normal to the axis, is left
        // out: zero for a load along the axis, and the spin has no geometric stiffness).
        // Where k_t > 0 (tension; compression stays explicit, as a buckling fibre's growth
        // should) `h k_t (I - z z^T)` is added to the segment's rotational resistance, with k_t
        // from the forces of the previous solve of this same sub-step, and the system is solved
        // again: at most MAX_TENSION_CORRECTIONS times, and only when the limit binds, so that
        // every sub-step the limit allows is computed as before. Deterministic (no force is
        // carried from one sub-step to the next), so a restarted run repeats an uninterrupted
        // one. Without automatic sub-stepping the correction runs all the same (nothing is
        // rejected then: an instability is reported by the checks below).
        if params.substepping.automatic || implicit_bending {
            // Some slack, so that slowly growing forces do not make every step a retry.
            let too_long = |limit: f64| h > 1.5 * (params.substepping.safety * limit);
            let mut limit =
                self.connectivity_limit(physics.inertia, implicit_bending, work, joints);
            let mut corrections = 0;
            while implicit_bending && too_long(limit) && corrections < MAX_TENSION_CORRECTIONS {
                let mut changed = false;
                for i in (0..n).filter(|&i| !self.props[i].clamped) {
                    let z = self.states[i].axis();
                    let load = work.joint_force[i] + work.joint_force[i + 1];
                    let k_t = (self.props[i].half * z.dot(&load)).max(0.0);
                    let added = k_t - work.tension_stiffness[i];
                    if added != 0.0 {
                        work.rot_diag[i] += axisymmetric(h * added, 0.0, &z);
                        work.tension_stiffness[i] = k_t;
                        changed = true;
                    }
                }
                if !changed {
                    break;
                }
                if !self.solve_implicit_bending(params.regularisation, (k_lo, k_hi), work) {
                    return Err(singular_bending(fiber, time));
                }
                limit = self.connectivity_limit(physics.inertia, implicit_bending, work, joints);
                corrections += 1;
            }
            if params.substepping.automatic {
                self.geometric_limit = limit;
                if too_long(limit) {
                    return Ok(Some(params.substepping.safety * limit));
                }
            }
        }
        let sys = &work.system;
        let joint_force = &work.joint_force;
        let force_at = |k: usize| solved_joint_force(sys, joint_force, implicit_bending, k, joints);

        // 3b. The spins about the axes with the twisting torque implicit: the twist of joint j
        // after the step is alpha_j + h (a_j s_j - b_j s_{j+1}), a = z_j.c, b = z_{j+1}.c.
        if spin_solve {
            let spin = &mut work.spin;
            for j in 0..self.joints.len() {
                let k = self.joints[j].k_twist;
                if k <= 0.0 {
                    continue;
                }
                let a = work.twist_axis_prev[j];
                let b = work.twist_axis_next[j];
                let alpha = work.twist[j];
                // Segment j feels -k alpha_new a, segment j+1 feels +k alpha_new b.
                if !self.props[j].clamped {
                    spin.diag[j] += h * k * a * a;
                    spin.upper[j] -= h * k * a * b;
                    spin.rhs[j] -= k * a * alpha;
                }
                if !self.props[j + 1].clamped {
                    spin.diag[j + 1] += h * k * b * b;
                    spin.lower[j + 1] -= h * k * a * b;
                    spin.rhs[j + 1] += k * b * alpha;
                }
            }
            if !spin.solve(n) {
                return Err(Error::NonFinite {
                    fiber,
                    segment: 0,
                    time,
                    quantity: "spin (singular twist system)",
                });
            }
        }

        // 4. New velocities (not yet stored: a rejected sub-step must leave the state as it was).
        for i in (0..n).filter(|_| !implicit_bending) {
            if self.props[i].clamped {
                work.new_velocity[i] = Vec3::zeros();
                work.new_angular_velocity[i] = Vec3::zeros();
                continue;
            }
            let (g_minus, g_plus) = (force_at(i), force_at(i + 1));
            let z = self.states[i].axis();
            let half = self.props[i].half;
            let v = work.free_trans[i] + work.mobility_trans[i] * (g_plus - g_minus);
            let mut w =
                work.free_rot[i] + work.mobility_rot[i] * ((z * half).cross(&(g_plus + g_minus)));
            if spin_solve {
                w += z * (work.spin.solution[i] - w.dot(&z));
            }
            if !v.iter().all(|c| c.is_finite()) {
                return Err(Error::NonFinite {
                    fiber,
                    segment: i,
                    time,
                    quantity: "velocity",
                });
            }
            if !w.iter().all(|c| c.is_finite()) {
                return Err(Error::NonFinite {
                    fiber,
                    segment: i,
                    time,
                    quantity: "angular velocity",
                });
            }
            work.new_velocity[i] = v;
            work.new_angular_velocity[i] = w;
        }

        // 5. A joint that would turn by more than half a radian: with automatic sub-stepping the
        // sub-step is retried shorter (aiming at a quarter radian), else the step is unstable.
        // This covers what the limits derived for small bends of a straight chain do not (a
        // coiling fibre).
        let mut worst = 0.0f64;
        let mut worst_joint = 0;
        for j in 0..self.joints.len() {
            let turn = (work.new_angular_velocity[j + 1] - work.new_angular_velocity[j]).norm() * h;
            if turn.is_nan() || turn > worst {
                worst = if turn.is_nan() { f64::INFINITY } else { turn };
                worst_joint = j;
            }
        }
        if worst > MAX_JOINT_TURN_PER_STEP {
            if params.substepping.automatic && worst.is_finite() {
                return Ok(Some(h * 0.5 * MAX_JOINT_TURN_PER_STEP / worst));
            }
            return Err(Error::Unstable {
                fiber,
                joint: worst_joint,
                time,
                dt: h,
                limit: self.time_step_limits().binding(),
            });
        }

        // 6. Positions and frames, then the position correction from the anchor.
        for i in 0..n {
            let (v, w) = (work.new_velocity[i], work.new_angular_velocity[i]);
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
        Ok(None)
    }

    /// The connectivity forces' time-step limit of step 3a, s, from the forces just solved
    /// (`joints`: `(k_lo, k_hi, rows)` of the joint system).
    ///
    /// Zig-zag mode of segment i, a = its perpendicular rotational inertia (0 without inertia),
    /// zeta its perpendicular rotational drag, k = (l/2)(|G_i| + |G_{i+1}|) the geometric
    /// stiffness taken at the start-of-step axis. With implicit bending the segment's mode also
    /// feels the implicit bending stiffness k_b of its joints and the tension stiffness k_t that
    /// the tension correction put into the solve, both at the end of the sub-step:
    /// `(a/h^2)(r - 1)^2 + (zeta/h)(r^2 - r) + (k_b + k_t) r^2 + (k - k_t) r = 0` has its root
    /// r = -1 at the limit `h = (zeta + sqrt(zeta^2 + 4 a k')) / k'` with `k' = k - k_b - 2 k_t`,
    /// and none when k' <= 0 (a stiff fibre, or a tension met by the correction).
    fn connectivity_limit(
        &self,
        inertia: bool,
        implicit_bending: bool,
        work: &Workspace,
        joints: (usize, usize, usize),
    ) -> f64 {
        let force_at = |k: usize| {
            solved_joint_force(&work.system, &work.joint_force, implicit_bending, k, joints)
        };
        let mut limit = f64::INFINITY;
        for i in 0..self.states.len() {
            let pr = &self.props[i];
            if pr.clamped {
                continue;
            }
            let mut k = pr.half * (force_at(i).norm() + force_at(i + 1).norm());
            if implicit_bending {
                let left = if i > 0 {
                    self.joints[i - 1].k_bend
                } else {
                    0.0
                };
                let right = self.joints.get(i).map_or(0.0, |j| j.k_bend);
                k -= left + right + 2.0 * work.tension_stiffness[i];
            }
            if k > 0.0 {
                let zeta = pr.viscous.rot_perp;
                let a = if inertia { pr.inertia.perp } else { 0.0 };
                limit = limit.min((zeta + (zeta * zeta + 4.0 * a * k).sqrt()) / k);
            }
        }
        limit
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tension correction's term (step 3a): the part normal to the axis of the change of
    /// `(l/2) z x G` when the segment turns by `h w` is `-h k_t (I - z z^T) w`, with
    /// `k_t = (l/2) z.G`, to first order in h, for any load G and angular velocity w.
    #[test]
    fn tension_stiffness_is_the_linearised_torque_of_the_turned_axis() {
        let half = 0.7;
        let cases = [
            (
                Vec3::new(0.0, 0.0, 1.0),
                Vec3::new(0.3, -0.2, 2.0),
                Vec3::new(1.0, 0.5, -0.3),
            ),
            (
                Vec3::new(0.6, 0.0, 0.8),
                Vec3::new(-1.0, 0.4, 0.1),
                Vec3::new(-0.2, 1.5, 0.9),
            ),
            (
                Vec3::new(0.0, 0.6, -0.8),
                Vec3::new(0.0, 3.0, -4.0),
                Vec3::new(0.7, 0.0, 0.2),
            ),
        ];
        for (z, load, w) in cases {
            let mut frame = nalgebra::Rotation3::rotation_between(&Vec3::z(), &z)
                .unwrap()
                .into_inner();
            let h = 1e-6;
            rotate_frame(&mut frame, &(w * h));
            let turned = frame.column(2).into_owned();
            let change = (turned - z).cross(&load) * half;
            let normal = change - z * z.dot(&change);
            let k_t = half * z.dot(&load);
            let predicted = -axisymmetric(h * k_t, 0.0, &z) * w;
            let error = (normal - predicted).norm() / predicted.norm();
            assert!(error < 1e-5, "z {z:?}: relative error {error:e}");
        }
    }
}
