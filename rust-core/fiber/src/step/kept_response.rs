//! What a fibre's free step keeps for the constraint model's contacts: the factorised system of
//! its one sub-step, its scales, mobilities and solution (`linear_response.rs` uses them). Kept
//! in the fibre, reused from step to step (nothing is allocated once the vectors have grown),
//! and valid only for the step it was kept in.

use crate::step::workspace::Workspace;
use crate::tridiagonal6::Factors6;
use crate::{Mat3, Vec3};

/// A fibre's kept response (`linear_response.rs`): valid for the step from `time` of `h` when
/// its free step took exactly one sub-step.
#[derive(Clone, Debug, Default)]
pub(crate) struct KeptResponse {
    /// The cloud time of the step kept, its length and the sub-steps the free step took.
    time: f64,
    h: f64,
    substeps: u32,
    /// The scales of the unknowns, (w, G) = (sw w', sg G').
    pub(super) scales: (f64, f64),
    pub(super) factors: Factors6,
    pub(super) mobility_trans: Vec<Mat3>,
    /// What the sub-step solved: the velocities, m/s, the angular velocities, rad/s, and the
    /// connectivity forces at the joints 0..=N, N.
    pub(super) velocity: Vec<Vec3>,
    pub(super) angular_velocity: Vec<Vec3>,
    pub(super) joint_force: Vec<Vec3>,
    /// The tension correction ran (`connectivity.rs`): its stiffness is in the factors.
    pub(super) corrected: bool,
    /// A fibre of one free segment (the explicit path, no joint): its rotational mobility,
    /// 1/(N m s), and no factors.
    pub(super) rigid: Option<Mat3>,
}

impl KeptResponse {
    /// Forgets what was kept, at the first sub-step of a free step from `time`.
    pub(crate) fn start(&mut self, time: f64) {
        self.time = time;
        self.substeps = 0;
    }

    /// Keeps the system of the sub-step of length `h` just solved (`work`).
    pub(crate) fn keep(&mut self, h: f64, segments: usize, work: &Workspace) {
        self.substeps += 1;
        self.rigid = None;
        self.h = h;
        self.scales = work.bending_scales;
        work.bending_system
            .factors_into(segments + 1, &mut self.factors);
        self.mobility_trans.clear();
        self.mobility_trans
            .extend_from_slice(&work.mobility_trans[..segments]);
        self.velocity.clear();
        self.velocity
            .extend_from_slice(&work.new_velocity[..segments]);
        self.angular_velocity.clear();
        self.angular_velocity
            .extend_from_slice(&work.new_angular_velocity[..segments]);
        self.joint_force.clear();
        self.joint_force
            .extend_from_slice(&work.joint_force[..=segments]);
        self.corrected = work.tension_stiffness[..segments].iter().any(|&k| k != 0.0);
    }

    /// Keeps the sub-step of length `h` just solved (`work`) of a fibre of one segment without
    /// joints (the explicit path): `v = M_t F`, `w = M_r T`, so its mobilities are the
    /// response.
    pub(crate) fn keep_rigid(&mut self, h: f64, work: &Workspace) {
        self.substeps += 1;
        self.h = h;
        self.scales = (1.0, 1.0);
        self.factors = Factors6::default();
        self.rigid = Some(work.mobility_rot[0]);
        self.mobility_trans.clear();
        self.mobility_trans.push(work.mobility_trans[0]);
        self.velocity.clear();
        self.velocity.push(work.new_velocity[0]);
        self.angular_velocity.clear();
        self.angular_velocity.push(work.new_angular_velocity[0]);
        self.joint_force.clear();
        self.joint_force.extend([Vec3::zeros(); 2]);
        self.corrected = false;
    }

    /// Forgets what was kept (tests: the step taken again by a sub-step).
    #[cfg(test)]
    pub(crate) fn forget(&mut self) {
        self.substeps = 0;
    }

    /// Kept for the step from `time` of `dt`, a fibre of `segments`.
    pub(super) fn holds(&self, (time, dt): (f64, f64), segments: usize) -> bool {
        let shape = match self.rigid {
            Some(_) => segments == 1,
            None => self.factors.rows() == segments + 1,
        };
        self.substeps == 1 && self.h == dt && self.time == time && shape
    }
}
