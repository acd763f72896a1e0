//! The fibre step's response to a change of its loads, from what its free step kept
//! (`kept_response.rs`): the constraint model's Delassus columns (`contacts/delassus.rs`) and its
//! steps taken again with contact loads (`Cloud::restep_fiber`).
//!
//! With implicit bending a sub-step solves one linear system whose matrix does not depend on
//! the external loads; a load enters its right-hand side only (`implicit_bending.rs`: a force
//! F on segment i through the free velocity `M_i F` in the closure rows of joints i and i+1, a
//! torque T in the rotation rows of segment i). A fibre whose free step was a single sub-step
//! of the whole step keeps that system's factors (`tridiagonal6::Factors6`), its scales, its
//! translational mobilities and its solution; the change of its velocities by added loads is
//! then one solve with the kept factors, O(N).
//!
//! - A column ([`Fiber::point_force_response`]): the change of a point's displacement per
//!   newton of a point force, through the derivative of the update (the frames turned through
//!   the rotation's left Jacobian, the joints closed from the anchor): the step's exact
//!   tangent at the free step. What it leaves out is the step's second-order non-linearity in
//!   the loads (and a tension correction the loads would start), which the constraint model's
//!   anchorings at real steps take in.
//! - A step again ([`Fiber::restep_from_response`]): the kept solution plus its change by the
//!   contact loads, then the sub-step's own checks and update: the same linear system for the
//!   same right-hand side, so the same step to round-off, without assembling and factorising
//!   it again.
//!
//! A fibre of one segment without joints (the explicit path) keeps its two mobilities,
//! `v = M_t F` and `w = M_r T` being its whole response. A fibre that took more than one
//! sub-step, or of several segments with explicit bending, keeps nothing: its columns are
//! measured by stepping it, and it is stepped again by a sub-step.

use super::connectivity::too_long_for_limit;
use super::joint_system::JointRows;
use crate::fiber::{Anchor, Fiber};
use crate::frame::rodrigues_coefficients;
use crate::step::workspace::{StepContext, Workspace};
use crate::tridiagonal6::{cross_matrix, Vec6};
use crate::{Error, Mat3, SegmentLoad, Vec3};

/// The buffers of the kept response's solves, kept by the caller (`Workspace::response`) and
/// reused: a column and a step again each allocated nine small vectors (in the benchmark's
/// box, tools/bench-contacts.sh at 1000 fibres, the columns took a fifth fewer instructions
/// without them and the steps again 8 % fewer, with the loads' buffer of `delassus.rs`). Their
/// contents are the last solve's: the change of the kept sub-step's solution by added loads,
/// per segment of its velocity (m/s) and angular velocity (rad/s), per joint 0..=N of its
/// connectivity force (N); the right-hand side and each segment's free velocity; a column's
/// axis and centre changes.
#[derive(Clone, Debug, Default)]
pub(crate) struct ResponseScratch {
    velocity: Vec<Vec3>,
    angular_velocity: Vec<Vec3>,
    joint_force: Vec<Vec3>,
    rhs: Vec<Vec6>,
    moved: Vec<Vec3>,
    axis_change: Vec<Vec3>,
    centre_change: Vec<Vec3>,
}

/// `v` holding `len` copies of `value` (its allocation kept).
fn filled<T: Clone>(v: &mut Vec<T>, len: usize, value: T) {
    v.clear();
    v.resize(len, value);
}

/// The unit vector `z` turned by the rotation vector `phi` (Rodrigues, as `rotate_frame`) and
/// the left Jacobian of the rotation at `phi`: a change `d phi` turns the result by
/// `(J d phi) x`, `J = I + (1 - cos t)/t^2 [phi]x + (t - sin t)/t^3 [phi]x^2`.
fn rotation_and_jacobian(phi: &Vec3, z: &Vec3) -> (Vec3, Mat3) {
    let t2 = phi.norm_squared();
    let (a, b) = rodrigues_coefficients(t2);
    // (t - sin t)/t^3 by its series below t = 1e-6, where the difference loses every digit.
    let c = if t2 < 1e-12 {
        1.0 / 6.0 - t2 / 120.0
    } else {
        let t = t2.sqrt();
        (t - t.sin()) / (t2 * t)
    };
    let pz = phi.cross(z);
    let turned = (z + pz * a + phi.cross(&pz) * b).normalize();
    let k = cross_matrix(phi);
    (turned, Mat3::identity() + k * b + k * k * c)
}

impl Fiber {
    /// The displacement over the step from `time` of `dt` of each point `(segment, offset)` in
    /// `points` (the offset along the segment's axis at the start of the step, m) per newton of
    /// a force along `direction` (a unit vector) at `at` (segment, offset), m/N, appended to
    /// `out`, from the response its free step kept (module docs), with the buffers `scratch`.
    /// False when it kept none for this step (`out` then untouched).
    pub(crate) fn point_force_response(
        &self,
        (time, dt): (f64, f64),
        at: (usize, f64),
        direction: &Vec3,
        points: impl Iterator<Item = (usize, f64)>,
        scratch: &mut ResponseScratch,
        out: &mut Vec<Vec3>,
    ) -> bool {
        let n = self.len();
        if !self.response.holds((time, dt), n) {
            return false;
        }
        let start = self.saved_states();
        let (i, s) = at;
        let lever = start[i].axis() * s;
        let load = |j: usize| {
            if j == i {
                (*direction, lever.cross(direction))
            } else {
                (Vec3::zeros(), Vec3::zeros())
            }
        };
        self.response_to(load, scratch);
        let r = &self.response;
        let free = |i: usize| i < n && !self.props[i].clamped;
        // The derivative of the update (`substep.rs`, stage 6): each free segment's axis
        // turned by the rotation vector phi = h w, through the left Jacobian of the rotation
        // at the free step's phi; the centres moved by h v, then the joints closed from the
        // anchor along the turned axes (`Fiber::correct_positions`).
        let ResponseScratch {
            velocity,
            angular_velocity,
            axis_change,
            centre_change,
            ..
        } = scratch;
        filled(axis_change, n, Vec3::zeros());
        filled(centre_change, n, Vec3::zeros());
        for j in (0..n).filter(|&j| free(j)) {
            let phi = r.angular_velocity[j] * dt;
            let (turned, jacobian) = rotation_and_jacobian(&phi, &start[j].axis());
            axis_change[j] =
                (jacobian * (angular_velocity[j] * dt)).cross(&turned) * self.props[j].half;
            centre_change[j] = velocity[j] * dt;
        }
        let a = match self.anchor {
            Anchor::Segment(a) => a,
            Anchor::Start(_) => {
                centre_change[0] = axis_change[0];
                0
            }
            Anchor::End(_) => {
                centre_change[n - 1] = -axis_change[n - 1];
                n - 1
            }
        };
        for j in a + 1..n {
            centre_change[j] = centre_change[j - 1] + axis_change[j - 1] + axis_change[j];
        }
        for j in (0..a).rev() {
            centre_change[j] = centre_change[j + 1] - axis_change[j + 1] - axis_change[j];
        }
        for (j, offset) in points {
            out.push(centre_change[j] + axis_change[j] * (offset / self.props[j].half));
        }
        true
    }

    /// The change of the kept sub-step's solution by the loads `load(i)` = (force, torque) on
    /// each segment i, N and N m, into `scratch` (its velocity, angular velocity and joint
    /// force): one solve with the kept factors (module docs); the caller checked that it
    /// holds.
    fn response_to(&self, load: impl Fn(usize) -> (Vec3, Vec3), scratch: &mut ResponseScratch) {
        let r = &self.response;
        let n = self.len();
        let joints = JointRows::of(self.anchor, n);
        let free = |i: usize| i < n && !self.props[i].clamped;
        let ResponseScratch {
            velocity,
            angular_velocity,
            joint_force,
            rhs: x,
            moved,
            ..
        } = scratch;
        if let Some(rotation) = r.rigid {
            let (force, torque) = if free(0) {
                load(0)
            } else {
                (Vec3::zeros(), Vec3::zeros())
            };
            filled(velocity, 1, r.mobility_trans[0] * force);
            filled(angular_velocity, 1, rotation * torque);
            filled(joint_force, 2, Vec3::zeros());
            return;
        }
        let joint = |k: usize| k >= joints.lo && k <= joints.hi;
        let (sw, sg) = r.scales;
        // The right-hand side (`implicit_bending.rs`): a torque in the rotation rows of its
        // segment, a force's free velocity `M_i F` in the closure rows of joints i (with -)
        // and i + 1 (with +).
        filled(x, n + 1, Vec6::zeros());
        filled(moved, n, Vec3::zeros());
        for i in (0..n).filter(|&i| free(i)) {
            let (force, torque) = load(i);
            if force == Vec3::zeros() && torque == Vec3::zeros() {
                continue;
            }
            moved[i] = r.mobility_trans[i] * force;
            let mut rows = x[i].fixed_rows_mut::<3>(0);
            rows += torque * sw;
            if joint(i) {
                let mut rows = x[i].fixed_rows_mut::<3>(3);
                rows -= moved[i] * sg;
            }
            if joint(i + 1) {
                let mut rows = x[i + 1].fixed_rows_mut::<3>(3);
                rows += moved[i] * sg;
            }
        }
        r.factors.solve_in_place(x);
        joint_force.clear();
        joint_force.extend((0..=n).map(|k| {
            if joint(k) {
                Vec3::new(x[k][3], x[k][4], x[k][5]) * sg
            } else {
                Vec3::zeros()
            }
        }));
        filled(velocity, n, Vec3::zeros());
        filled(angular_velocity, n, Vec3::zeros());
        for i in (0..n).filter(|&i| free(i)) {
            angular_velocity[i] = Vec3::new(x[i][0], x[i][1], x[i][2]) * sw;
            velocity[i] = moved[i] + r.mobility_trans[i] * (joint_force[i + 1] - joint_force[i]);
        }
    }

    /// Takes the step from `time` of `dt` again from its start (the caller rolled the fibre
    /// back) with `extra` added to the loads of its free step, from the kept response instead
    /// of a sub-step: the kept solution plus its change by `extra`, then the connectivity
    /// limit, the joint turn and the update as the sub-step does them (`substep.rs`, stages
    /// 4a to 6). The same linear system solved for the same right-hand side, so the same step
    /// to round-off. False, the fibre untouched, when it cannot: nothing kept for this step,
    /// the tension correction ran or would run, the sub-step would be rejected, or the fibre
    /// books reactions or stresslets; the caller then steps it.
    pub(crate) fn restep_from_response(
        &mut self,
        ctx: &StepContext,
        (time, dt): (f64, f64),
        extra: &[SegmentLoad],
        work: &mut Workspace,
    ) -> Result<bool, Error> {
        let n = self.len();
        if !self.response.holds((time, dt), n) {
            return Ok(false);
        }
        let joints = JointRows::of(self.anchor, n);
        if self.response.corrected || self.books_reactions() || self.records_stresslets() {
            return Ok(false);
        }
        let load = |i: usize| {
            let l = extra.get(i).copied().unwrap_or_default();
            (l.force, l.torque)
        };
        let mut change = std::mem::take(&mut work.response);
        self.response_to(load, &mut change);
        let r = &self.response;
        for i in 0..n {
            work.new_velocity[i] = r.velocity[i] + change.velocity[i];
            work.new_angular_velocity[i] = r.angular_velocity[i] + change.angular_velocity[i];
        }
        for k in 0..=n {
            work.joint_force[k] = r.joint_force[k] + change.joint_force[k];
        }
        work.response = change;
        work.tension_stiffness[..n].fill(0.0);
        let params = ctx.params;
        let sub = &params.substepping;
        let limit = self.connectivity_limit(params.physics.inertia, true, work, joints);
        if too_long_for_limit(dt, limit, sub.safety) {
            return Ok(false);
        }
        let at = (ctx.fiber, time);
        if self
            .check_joint_turn(sub.automatic, dt, at, work)?
            .is_some()
        {
            return Ok(false);
        }
        if sub.automatic {
            self.geometric_limit = limit;
        }
        self.record_tension(true, joints, work);
        self.update(dt, at, work)?;
        self.check_result(ctx.fiber, time + dt)?;
        self.set_last_substeps(1);
        Ok(true)
    }
}

#[cfg(test)]
mod tests {
    use crate::{
        AnalyticFlow, Cloud, CloudParams, Constraint, ContactModel, Contacts, EquilibriumShape,
        FiberSpec, SegmentLoad, Vec3,
    };

    /// The kept response of a curved fibre's free step in shear against stepping it again with
    /// a small force added: the displacements per newton agree to 1e-5 of the largest (the
    /// secant's non-linearity in its probe), with inertia and without, free, pinned at either
    /// end or with a clamped segment, and for a rigid fibre of one segment; the step taken again from the kept response equals the one a sub-step
    /// takes to round-off.
    #[test]
    fn the_kept_response_is_the_steps_derivative() {
        let cases = [
            (6, false, Constraint::Free),
            (6, true, Constraint::Free),
            (6, false, Constraint::PinnedStart),
            (6, true, Constraint::PinnedEnd),
            (6, false, Constraint::Clamped { segment: 4 }),
            (1, false, Constraint::Free),
            (1, true, Constraint::Free),
        ];
        for (segments, inertia, constraint) in cases {
            let mut params = CloudParams {
                threads: 1,
                contacts: Contacts {
                    model: ContactModel::Constraint,
                    ..Contacts::default()
                },
                ..CloudParams::default()
            };
            params.physics.inertia = inertia;
            let mut cloud = Cloud::new(params).expect("the parameters");
            let (l, d) = (1e-3, 2e-5);
            let mut spec = FiberSpec::straight(segments, l, d);
            spec.youngs_modulus = 1e8;
            if segments > 1 {
                spec.shape = EquilibriumShape::Arc { radius: 2.0 * l };
            }
            spec.constraint = constraint;
            spec.direction = Vec3::new(1.0, 0.4, 0.3).normalize();
            cloud.add_fiber(&spec).expect("a fibre");
            let flow = AnalyticFlow::Shear { shear_rate: 10.0 };
            let dt = 2e-3;
            let mut step = cloud.begin_free_step(dt).expect("a step");
            step.advance_to(dt, &flow).expect("the free step");
            let cloud = step.cloud_mut();
            assert_eq!(cloud.fibers[0].last_substeps(), 1, "one sub-step");
            let time = cloud.time;
            let n = cloud.fibers[0].len();
            let half = 0.5 * l / segments as f64;
            let points: Vec<(usize, f64)> = (0..n).map(|i| (i, 0.6 * half)).collect();
            let at = (2.min(n - 1), -0.8 * half);
            let e = Vec3::new(0.3, -0.8, 0.5).normalize();
            let mut tangent = Vec::new();
            assert!(cloud.fibers[0].point_force_response(
                (time, dt),
                at,
                &e,
                points.iter().copied(),
                &mut crate::step::linear_response::ResponseScratch::default(),
                &mut tangent
            ));
            let start = cloud.fibers[0].saved_states().to_vec();
            let point = |c: &Cloud, (i, s): (usize, f64)| {
                let st = &c.fibers[0].states[i];
                st.position + st.axis() * s
            };
            let free: Vec<Vec3> = points.iter().map(|&p| point(cloud, p)).collect();
            // A probe that moves the point by about 1e-5 d: the secant's own non-linearity is
            // then about 5e-7 of the response (4.5e-6 at 1e-4 d, 4.5e-8 at 1e-6 d: round-off).
            let scale = tangent[at.0].norm();
            assert!(scale > 0.0);
            let probe = 1e-5 * d / scale;
            let mut loads = vec![SegmentLoad::default(); n];
            let z = start[at.0].axis();
            loads[at.0].force = e * probe;
            loads[at.0].torque = (z * at.1).cross(&(e * probe));
            // Again from the kept response, then by a sub-step: the same step to round-off.
            cloud
                .restep_fiber(0, &loads, &[], dt, &flow)
                .expect("the step again");
            let replayed = cloud.fibers[0].states.clone();
            cloud.fibers[0].response.forget();
            cloud
                .restep_fiber(0, &loads, &[], dt, &flow)
                .expect("the step again");
            let fastest = cloud.fibers[0]
                .states
                .iter()
                .map(|s| s.velocity.norm())
                .fold(0.0, f64::max);
            for (a, b) in replayed.iter().zip(&cloud.fibers[0].states) {
                let dx = (a.position - b.position).norm() / l;
                let dz = (a.axis() - b.axis()).norm();
                let dv = (a.velocity - b.velocity).norm() / fastest;
                assert!(
                    dx < 1e-14 && dz < 1e-14 && dv < 1e-13,
                    "{segments} segments, inertia {inertia}, {constraint:?}: replayed against stepped: position {dx:e} L, axis {dz:e}, \
                     velocity {dv:e}"
                );
            }
            let largest = tangent.iter().map(|t| t.norm()).fold(0.0, f64::max);
            for (k, &p) in points.iter().enumerate() {
                let secant = (point(cloud, p) - free[k]) / probe;
                let err = (secant - tangent[k]).norm() / largest;
                assert!(
                    err < 1e-5,
                    "{segments} segments, inertia {inertia}, {constraint:?}, point {k}: the kept response {:?} against the step's \
                     {:?} (error {err:e} of the largest)",
                    tangent[k],
                    secant
                );
            }
            // Another step's time, or length, has no kept response.
            let mut out = Vec::new();
            assert!(!cloud.fibers[0].point_force_response(
                (time, 0.5 * dt),
                at,
                &e,
                points.iter().copied(),
                &mut crate::step::linear_response::ResponseScratch::default(),
                &mut out
            ));
            assert!(out.is_empty());
        }
    }
}
