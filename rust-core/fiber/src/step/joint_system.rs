//! The connectivity forces and the new velocities with explicit bending (stage 4 of
//! `substep.rs`): each segment's velocities are eliminated through its own mobilities, which
//! leaves the joint closure as a 3x3 block-tridiagonal system in the forces G_k, solved in
//! O(N); with the implicit twist the spins about the axes are then solved as a scalar
//! tridiagonal system.
//!
//! Unknowns per segment i: velocity v_i and angular velocity w_i; per joint k (between
//! segments k-1 and k) the connectivity force G_k that segment k exerts on segment k-1.
//! Segment i feels `G_{i+1} - G_i` and the torque `(l_i/2) z_i x (G_{i+1} + G_i)`. Eliminating
//! v and w, the velocity-level joint closure
//! `v_{k-1} + (l_{k-1}/2) w_{k-1} x z_{k-1} = v_k - (l_k/2) w_k x z_k`
//! (the time derivative of Eq. 3; the printed Eq. 4 has the sign of its right-hand side
//! reversed) becomes a block-tridiagonal system in the G_k. A pinned end adds the joint k = 0
//! or k = N, whose far side is the fixed point.

use crate::fiber::{Anchor, Fiber};
use crate::step::workspace::Workspace;
use crate::terms::elasticity::line_of_centres;
use crate::tridiagonal::BlockTridiagonal;
use crate::{Error, Mat3, Vec3};

/// The joints of a fibre's closure system: joints `lo..=hi` exist (joint 0 only with a pinned
/// start, joint N only with a pinned end), `rows` of them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct JointRows {
    pub lo: usize,
    pub hi: usize,
    pub rows: usize,
}

impl JointRows {
    pub(crate) fn of(anchor: Anchor, segments: usize) -> JointRows {
        let lo = usize::from(!matches!(anchor, Anchor::Start(_)));
        let hi = if matches!(anchor, Anchor::End(_)) {
            segments
        } else {
            segments - 1
        };
        JointRows {
            lo,
            hi,
            rows: (hi + 1).saturating_sub(lo),
        }
    }
}

/// The force G_k of joint k after the solve (zero at a free end): from the implicit bending
/// system, or else from the joint system.
#[inline]
pub(crate) fn solved_joint_force(
    sys: &BlockTridiagonal,
    joint_force: &[Vec3],
    implicit_bending: bool,
    k: usize,
    joints: JointRows,
) -> Vec3 {
    if implicit_bending {
        joint_force[k]
    } else if k < joints.lo || k > joints.hi || joints.rows == 0 {
        Vec3::zeros()
    } else {
        sys.solution[k - joints.lo]
    }
}

impl Fiber {
    /// Records the tension at every point of the chain from the forces just solved (before
    /// the positions move: the axes the forces were solved with).
    pub(crate) fn record_tension(
        &mut self,
        implicit_bending: bool,
        joints: JointRows,
        work: &Workspace,
    ) {
        let n = self.len();
        for k in 0..=n {
            let g =
                solved_joint_force(&work.system, &work.joint_force, implicit_bending, k, joints);
            let axis = if k == 0 {
                self.states[0].axis()
            } else if k == n {
                self.states[n - 1].axis()
            } else {
                line_of_centres(&self.states[k - 1].position, &self.states[k].position)
            };
            self.tension[k] = g.dot(&axis);
        }
    }

    /// Assembles the joint closure rows (row r = k - lo) from the segments' mobilities and free
    /// velocities of stage 2 and solves for the connectivity forces.
    pub(crate) fn solve_joint_system(
        &self,
        regularisation: f64,
        joints: JointRows,
        (fiber, time): (usize, f64),
        work: &mut Workspace,
    ) -> Result<(), Error> {
        let n = self.len();
        let sys = &mut work.system;
        for k in joints.lo..=joints.hi.max(joints.lo) {
            if joints.rows == 0 {
                break;
            }
            let r = k - joints.lo;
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
        if !sys.solve(joints.rows, regularisation) {
            return Err(Error::NonFinite {
                fiber,
                segment: 0,
                time,
                quantity: "connectivity force (singular joint system)",
            });
        }
        Ok(())
    }

    /// The spins about the axes with the twisting torque implicit: the twist of joint j after
    /// the step is alpha_j + h (a_j s_j - b_j s_{j+1}), a = z_j.c, b = z_{j+1}.c; the rows of
    /// the segments' own terms are from stage 2.
    pub(crate) fn solve_spins(
        &self,
        h: f64,
        (fiber, time): (usize, f64),
        work: &mut Workspace,
    ) -> Result<(), Error> {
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
        if !spin.solve(self.len()) {
            return Err(Error::NonFinite {
                fiber,
                segment: 0,
                time,
                quantity: "spin (singular twist system)",
            });
        }
        Ok(())
    }

    /// The new velocities from the connectivity forces (and the spins, when solved), into
    /// `work.new_velocity` and `work.new_angular_velocity`: not yet stored, a rejected
    /// sub-step must leave the state as it was.
    pub(crate) fn joint_system_velocities(
        &self,
        joints: JointRows,
        spin_solve: bool,
        (fiber, time): (usize, f64),
        work: &mut Workspace,
    ) -> Result<(), Error> {
        let force_at =
            |k: usize| solved_joint_force(&work.system, &work.joint_force, false, k, joints);
        for i in 0..self.len() {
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
        Ok(())
    }
}
