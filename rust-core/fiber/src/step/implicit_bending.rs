//! Implicit bending: the bending torques at the end of the sub-step, linearised about its start,
//! solved together with drag, inertia, the implicit twist and the connectivity forces.
//!
//! # Linearisation of the bending torque
//!
//! Joint j bends by `b_j = theta n = rotation_vector_between(a, b)`, `a` the axis of segment j+1,
//! `b` its equilibrium axis (segment j's axis, or segment j's frame times the rest rotation), and
//! exerts `+k_b b_j` on segment j+1 and `-k_b b_j` on segment j. In a sub-step of length h the
//! axes turn by `eps_a = h w_{j+1}` and `eps_b = h w_j`. With `s = sin theta`, `m_a = n x a`,
//! `m_b = n x b`, the exact first variation is
//!
//! `db = n n^T (eps_b - eps_a) + (theta/s) (m_a m_b^T eps_b - m_b m_a^T eps_a)`
//!
//! (`d theta = n.(eps_b - eps_a)`; the plane normal n turns as either axis leaves the plane).
//! Here the two in-plane dyads are replaced by their symmetric mean (`bend_linearisation` in
//! `terms/elasticity.rs`), so that
//!
//! `db ~= D (eps_b - eps_a)`, `D = n n^T + (theta/s) (m_a m_a^T + m_b m_b^T) / 2`
//! `  = f c c^T + (theta/s) (P_a + P_b) / 2`, `c = a x b`, `f = (1 - theta/s)/s^2`, `P_x = I - x x^T`.
//!
//! D is symmetric positive semi-definite, exact in the relative rotation of a straight joint
//! (`D = I - a a^T` at theta = 0) and exact in `d theta` at every angle; what it leaves out is
//! the turning of the bend vector with a rigid rotation of the whole joint, a term of order
//! `k_b theta |w| h` that the flow-strain limit keeps small and the explicit scheme also
//! neglects. The end-of-step torques are then
//!
//! `tau_{j+1} + h k_b D (w_j - w_{j+1})` on segment j+1 and `tau_j - h k_b D (w_j - w_{j+1})` on j,
//!
//! a stiffness that adds `h k_b D` to the rotational resistance of both segments and `-h k_b D`
//! between them. The implicit twist (see `Physics::implicit_twisting`) enters the same way, as
//! `h k_t (a z_j - b z_{j+1})(a z_j - b z_{j+1})^T` with `a = z_j.c`, `b = z_{j+1}.c`.
//!
//! # The system
//!
//! Per segment i, with `A_i` the rotational resistance (drag, inertia/h, the stiffness above),
//! `T_i` the explicit torques, `H_i = [(l_i/2) z_i]x`, `M_i` the translational mobility and
//! `v_i^f` the free velocity:
//!
//! `v_i = v_i^f + M_i (G_{i+1} - G_i)`,
//! `sum_j A_ij w_j - H_i (G_i + G_{i+1}) = T_i` (j = i-1, i, i+1),
//!
//! and at each joint k the velocity closure (end "-" of segment k = end "+" of segment k-1):
//!
//! `H_k w_k + H_{k-1} w_{k-1} - (M_k + M_{k-1}) G_k + M_k G_{k+1} + M_{k-1} G_{k-1}
//!  = v_{k-1}^f - v_k^f`.
//!
//! The angular velocities are coupled through the stiffness, so they cannot be eliminated per
//! segment as in the explicit scheme. Grouping the unknowns in blocks `x_b = (w_b, G_b)`,
//! b = 0..=N (w_N and the joints 0 and N of an unpinned end are dummies fixed at zero), every
//! equation of block b involves blocks b-1, b and b+1 only: a block-tridiagonal system with 6x6
//! blocks. As `H^T = -H`, it is symmetric, `[[A, B], [B^T, -S]]` with A positive definite and S
//! (the joints' compliance `J M^-1 J^T`) positive semi-definite: quasi-definite, so block
//! elimination without pivoting succeeds (see `tridiagonal6.rs`). The cost is O(N) per fibre.
//! The unknowns are scaled by `1/sqrt` of the mean diagonal of A and of S, which makes the
//! blocks O(1) whatever the units.
//!
//! # Time-step limits that remain
//!
//! No bending limit (nor twisting, when implicit): the linearised stiffness is damped like
//! backward Euler, unconditionally stable for the linear joint modes with or without inertia.
//! What stays explicit or is not linearised keeps its check:
//! - the flow strain `|L| h <= 0.1`: the orientation update is first order in the strain and
//!   the drag is evaluated at the start-of-step orientation;
//! - the geometric stiffness of the connectivity forces in compression: the torque
//!   `(l/2) z x G` uses the start-of-step axis, so a large compression still limits h where
//!   its stiffness `k = (l/2)(|G_i| + |G_{i+1}|)` exceeds the implicit bending stiffness of the
//!   segment's joints (checked per sub-step from the forces just solved, retried shorter; see
//!   `connectivity.rs`): a soft fibre in a strong flow, never a stiff one. A
//!   tension that large is made implicit instead (the tension correction of step 3a: the
//!   system solved again with the tension stiffness `(l/2) z.(G_i + G_{i+1})` of the forces
//!   just found on the diagonal), so a towed or stretched soft fibre takes the flow's step;
//!   compression stays explicit, so that a fibre buckling at the scale of its segments grows
//!   at its own rate, resolved;
//! - the joint turn (at most 0.5 rad per sub-step): the linearisation is about the start of the
//!   sub-step and holds for small turns only (a coiling fibre);
//! - inertia adds no limit: inertia/h is on the diagonal of A; the gyroscopic term is taken at
//!   the start-of-step angular velocity, as in the explicit scheme.
//!
//! The explicit parts of the twisting torque (normal to the axes) are unchanged.

use super::joint_system::JointRows;
use crate::fiber::Fiber;
use crate::step::workspace::Workspace;
use crate::tridiagonal6::{cross_matrix, Coupling, Mat6, Vec6};
use crate::{Mat3, Vec3};

#[inline]
fn put(m: &mut Mat6, row: usize, col: usize, block: &Mat3) {
    m.fixed_view_mut::<3, 3>(row, col).copy_from(block);
}

impl Fiber {
    /// Adds the joints' linearised bending stiffness (and the implicit twist) of a sub-step of
    /// length `h` to the rotational resistance: expects per joint `work.bend_stiffness` (k_b D)
    /// and the twist data, per segment `work.rot_diag` (drag and inertia resistance) and
    /// `work.rot_rhs` (explicit torques); adds to both and fills `work.rot_next`. Once per
    /// sub-step, before the first [`Fiber::solve_implicit_bending`].
    pub(crate) fn add_joint_stiffness(&self, h: f64, implicit_twist: bool, work: &mut Workspace) {
        let n = self.states.len();
        let free = |i: usize| i < n && !self.props[i].clamped;

        // The rotational resistance with the linearised stiffness: A_ii in rot_diag, A_{j,j+1}
        // in rot_next (A_{j+1,j} is its transpose).
        for j in 0..self.joints.len() {
            let mut coupling = -work.bend_stiffness[j] * h;
            let mut stiff_prev = work.bend_stiffness[j] * h;
            let mut stiff_next = stiff_prev;
            if implicit_twist && self.joints[j].k_twist > 0.0 {
                let k = self.joints[j].k_twist;
                let (a, b) = (work.twist_axis_prev[j], work.twist_axis_next[j]);
                let alpha = work.twist[j];
                let (z0, z1) = (self.states[j].axis(), self.states[j + 1].axis());
                stiff_prev += z0 * z0.transpose() * (h * k * a * a);
                stiff_next += z1 * z1.transpose() * (h * k * b * b);
                coupling -= z0 * z1.transpose() * (h * k * a * b);
                if free(j) {
                    work.rot_rhs[j] -= z0 * (k * a * alpha);
                }
                if free(j + 1) {
                    work.rot_rhs[j + 1] += z1 * (k * b * alpha);
                }
            }
            work.rot_diag[j] += stiff_prev;
            work.rot_diag[j + 1] += stiff_next;
            work.rot_next[j] = if free(j) && free(j + 1) {
                coupling
            } else {
                Mat3::zeros()
            };
        }
    }

    /// Solves the implicit-bending system of one sub-step, assembled by
    /// [`Fiber::add_joint_stiffness`] (`work.rot_diag`, `work.rot_next`, `work.rot_rhs`), with
    /// `work.mobility_trans` and `work.free_trans`. Joint k (0..=N) exists when
    /// `joints.lo <= k <= joints.hi`. Fills `work.joint_force` (N+1), `work.new_velocity` and
    /// `work.new_angular_velocity` and changes nothing else, so that it may be repeated with a
    /// changed `rot_diag` (the tension correction of `connectivity.rs`). Returns false on a
    /// singular or non-finite solve.
    pub(crate) fn solve_implicit_bending(
        &self,
        regularisation: f64,
        joints: JointRows,
        work: &mut Workspace,
    ) -> bool {
        let (k_lo, k_hi) = (joints.lo, joints.hi);
        let n = self.states.len();
        let free = |i: usize| i < n && !self.props[i].clamped;
        let joint = |k: usize| k >= k_lo && k <= k_hi;

        // Scales: w = sw w', G = sg G', with sw^2 and sg^2 the inverse mean diagonals.
        let (mut a_sum, mut a_count) = (0.0, 0usize);
        for i in (0..n).filter(|&i| free(i)) {
            a_sum += work.rot_diag[i].trace();
            a_count += 3;
        }
        let (mut s_sum, mut s_count) = (0.0, 0usize);
        for k in (k_lo..=k_hi).filter(|&k| k <= n) {
            if k >= 1 {
                s_sum += work.mobility_trans[k - 1].trace();
            }
            if k < n {
                s_sum += work.mobility_trans[k].trace();
            }
            s_count += 3;
        }
        let a_mean = a_sum / a_count.max(1) as f64;
        let s_mean = if s_count > 0 {
            s_sum / s_count as f64
        } else {
            1.0
        };
        if !(a_mean.is_finite() && a_mean > 0.0 && s_mean.is_finite()) {
            return false;
        }
        // A chain with every mobility zero (a clamped segment alone) has S = 0: any scale will do.
        let s_mean = if s_mean > 0.0 { s_mean } else { 1.0 / a_mean };
        let (sw, sg) = (1.0 / a_mean.sqrt(), 1.0 / s_mean.sqrt());
        let (aa, ag, gg) = (sw * sw, sw * sg, sg * sg);

        let sys = &mut work.bending_system;
        let eye = Mat3::identity();
        for b in 0..=n {
            let mut diag = Mat6::zeros();
            let mut upper = Coupling::default();
            let mut rhs = Vec6::zeros();
            // Rotation rows of segment b.
            if free(b) {
                let hz = self.states[b].axis() * self.props[b].half;
                put(
                    &mut diag,
                    0,
                    0,
                    &(work.rot_diag[b] * aa + eye * regularisation),
                );
                if joint(b) {
                    // -[hz]x and, symmetric, the closure rows' [hz]x.
                    let h = cross_matrix(&(hz * ag));
                    put(&mut diag, 0, 3, &(-h));
                    put(&mut diag, 3, 0, &h);
                }
                if b + 1 < n {
                    upper.rot = work.rot_next[b] * aa;
                }
                if joint(b + 1) {
                    upper.lever = hz * ag;
                }
                rhs.fixed_rows_mut::<3>(0)
                    .copy_from(&(work.rot_rhs[b] * sw));
            } else {
                // A clamped segment or the dummy w_N: w = 0.
                put(&mut diag, 0, 0, &eye);
            }
            // Closure rows of joint b.
            if joint(b) {
                let mut compliance = Mat3::zeros();
                let mut closure_rhs = Vec3::zeros();
                if b >= 1 {
                    compliance += work.mobility_trans[b - 1];
                    closure_rhs += work.free_trans[b - 1];
                }
                if b < n {
                    compliance += work.mobility_trans[b];
                    closure_rhs -= work.free_trans[b];
                    if joint(b + 1) {
                        upper.force = work.mobility_trans[b] * gg;
                    }
                }
                put(
                    &mut diag,
                    3,
                    3,
                    &(-(compliance * gg) - eye * regularisation),
                );
                rhs.fixed_rows_mut::<3>(3).copy_from(&(closure_rhs * sg));
            } else {
                put(&mut diag, 3, 3, &(-eye));
            }
            sys.diag[b] = diag;
            sys.upper[b] = upper;
            sys.rhs[b] = rhs;
        }
        if !sys.solve(n + 1) {
            return false;
        }
        work.bending_scales = (sw, sg);
        for b in 0..=n {
            let x = &sys.solution[b];
            work.joint_force[b] = if joint(b) {
                Vec3::new(x[3], x[4], x[5]) * sg
            } else {
                Vec3::zeros()
            };
        }
        for i in 0..n {
            if !free(i) {
                work.new_velocity[i] = Vec3::zeros();
                work.new_angular_velocity[i] = Vec3::zeros();
                continue;
            }
            let x = &sys.solution[i];
            work.new_angular_velocity[i] = Vec3::new(x[0], x[1], x[2]) * sw;
            work.new_velocity[i] = work.free_trans[i]
                + work.mobility_trans[i] * (work.joint_force[i + 1] - work.joint_force[i]);
        }
        true
    }
}
