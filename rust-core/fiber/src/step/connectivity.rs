//! The connectivity forces' own time-step limit (geometric stiffness) and, with implicit
//! bending, the tension correction: stage 4a of `substep.rs`.
//!
//! A force G at the ends of a segment turned by theta exerts the torque (l/2)|G| theta per end,
//! a stiffness k = (l/2)(|G_i| + |G_{i+1}|) in the zig-zag mode, restoring in tension and
//! driving buckling in compression. Both need h below the limit of the bending analysis with
//! this k (see [`Fiber::connectivity_limit`]). Computed from the forces just solved; a sub-step
//! that is too long is rejected before anything changes, and the caller retries with the
//! returned length.
//!
//! With implicit bending a tension too stiff for the sub-step is made implicit instead (the
//! tension correction): the torque (l/2) z x G at the end of the sub-step, with the axis turned
//! by h w x z, differs from the one at its start axis by `(l/2) h (w x z) x (G_i + G_{i+1})`,
//! whose part normal to the axis is `-h k_t (I - z z^T) w` with `k_t = (l/2) z.(G_i + G_{i+1})`,
//! the tension stiffness (its axial part, `(l/2) h w.G_perp` with G_perp the load normal to the
//! axis, is left out: zero for a load along the axis, and the spin has no geometric stiffness).
//! Where k_t > 0 (tension; compression stays explicit, as a buckling fibre's growth should)
//! `h k_t (I - z z^T)` is added to the segment's rotational resistance, with k_t from the
//! forces of the previous solve of this same sub-step, and the system is solved again: at most
//! MAX_TENSION_CORRECTIONS times, and only when the limit binds, so that every sub-step the
//! limit allows is computed as before. Deterministic (no force is carried from one sub-step to
//! the next), so a restarted run repeats an uninterrupted one. Without automatic sub-stepping
//! the correction runs all the same (nothing is rejected then: an instability is reported by
//! the later checks).

use super::joint_system::{solved_joint_force, JointRows};
use super::Scheme;
use crate::drag_viscous::axisymmetric;
use crate::fiber::Fiber;
use crate::step::workspace::Workspace;
use crate::{CloudParams, Error};

/// How many times a sub-step's implicit-bending system is solved again with the tension
/// stiffness of its latest forces before the sub-step is rejected as too long: one correction
/// meets the steady tension of a towed or stretched fibre; a second covers a tension that the
/// first changes.
const MAX_TENSION_CORRECTIONS: usize = 2;

/// Whether a sub-step of length `h` is too long for the connectivity forces' limit `limit` at
/// the sub-stepping's `safety`: with some slack, so that slowly growing forces do not make every
/// step a retry.
pub(super) fn too_long_for_limit(h: f64, limit: f64, safety: f64) -> bool {
    h > 1.5 * (safety * limit)
}

pub(crate) fn singular_bending(fiber: usize, time: f64) -> Error {
    Error::NonFinite {
        fiber,
        segment: 0,
        time,
        quantity: "velocities (singular implicit bending system)",
    }
}

impl Fiber {
    /// Stage 4a: `Ok(Some(allowed))` when the sub-step of length `h` is too long for its
    /// connectivity forces (only with automatic sub-stepping), after the tension correction
    /// with implicit bending. Keeps the limit found for the next step's first sub-step.
    pub(crate) fn check_connectivity(
        &mut self,
        params: &CloudParams,
        h: f64,
        scheme: Scheme,
        joints: JointRows,
        (fiber, time): (usize, f64),
        work: &mut Workspace,
    ) -> Result<Option<f64>, Error> {
        let sub = &params.substepping;
        let implicit_bending = scheme.implicit_bending;
        if !(sub.automatic || implicit_bending) {
            return Ok(None);
        }
        let inertia = params.physics.inertia;
        let too_long = |limit: f64| too_long_for_limit(h, limit, sub.safety);
        let mut limit = self.connectivity_limit(inertia, implicit_bending, work, joints);
        let mut corrections = 0;
        while implicit_bending && too_long(limit) && corrections < MAX_TENSION_CORRECTIONS {
            let mut changed = false;
            for i in (0..self.len()).filter(|&i| !self.props[i].clamped) {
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
            if !self.solve_implicit_bending(params.regularisation, joints, work) {
                return Err(singular_bending(fiber, time));
            }
            limit = self.connectivity_limit(inertia, implicit_bending, work, joints);
            corrections += 1;
        }
        if sub.automatic {
            self.geometric_limit = limit;
            if too_long(limit) {
                return Ok(Some(sub.safety * limit));
            }
        }
        Ok(None)
    }

    /// The connectivity forces' time-step limit, s, from the forces just solved.
    ///
    /// Zig-zag mode of segment i, a = its perpendicular rotational inertia (0 without inertia),
    /// zeta its perpendicular rotational drag, k = (l/2)(|G_i| + |G_{i+1}|) the geometric
    /// stiffness taken at the start-of-step axis. With implicit bending the segment's mode also
    /// feels the implicit bending stiffness k_b of its joints and the tension stiffness k_t that
    /// the tension correction put into the solve, both at the end of the sub-step:
    /// `(a/h^2)(r - 1)^2 + (zeta/h)(r^2 - r) + (k_b + k_t) r^2 + (k - k_t) r = 0` has its root
    /// r = -1 at the limit `h = (zeta + sqrt(zeta^2 + 4 a k')) / k'` with `k' = k - k_b - 2 k_t`,
    /// and none when k' <= 0 (a stiff fibre, or a tension met by the correction).
    pub(super) fn connectivity_limit(
        &self,
        inertia: bool,
        implicit_bending: bool,
        work: &Workspace,
        joints: JointRows,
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
    use crate::drag_viscous::axisymmetric;
    use crate::frame::rotate_frame;
    use crate::Vec3;

    /// The tension correction's term: the part normal to the axis of the change of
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
