//! The scratch space of a fibre's step, sized once and shared by the fibres a thread steps,
//! and what a fibre's step needs from the cloud.

use crate::step::reaction::DragParts;
use crate::tridiagonal::BlockTridiagonal;
use crate::tridiagonal6::BlockTridiagonal6;
use crate::{CloudParams, FlowField, Mat3, SegmentReaction, SegmentState, Vec3};

/// Scratch space of a step, sized once.
#[derive(Clone, Debug)]
pub(crate) struct Workspace {
    pub torque: Vec<Vec3>,
    pub mobility_trans: Vec<Mat3>,
    pub mobility_rot: Vec<Mat3>,
    pub end_compliance: Vec<Mat3>,
    pub free_trans: Vec<Vec3>,
    pub free_rot: Vec<Vec3>,
    pub system: BlockTridiagonal,
    /// The implicit twist: per joint the twist angle, the line of centres' projections on the
    /// two segment axes; per segment the scalar spin system and its solution.
    pub twist: Vec<f64>,
    pub twist_axis_prev: Vec<f64>,
    pub twist_axis_next: Vec<f64>,
    pub spin: crate::tridiagonal::ScalarTridiagonal,
    /// Implicit bending: per joint k_b D (the linearised bend stiffness) and the rotational
    /// coupling A_{j,j+1}; per segment the rotational resistance A_ii and the explicit torques;
    /// the connectivity forces G_0..=G_N and the 6x6 block system; per segment the tension
    /// stiffness included in the solve (zero unless the tension correction ran, see step 3a of
    /// `step/connectivity.rs`).
    pub bend_stiffness: Vec<Mat3>,
    pub rot_next: Vec<Mat3>,
    pub rot_diag: Vec<Mat3>,
    pub rot_rhs: Vec<Vec3>,
    pub joint_force: Vec<Vec3>,
    pub tension_stiffness: Vec<f64>,
    pub bending_system: BlockTridiagonal6,
    /// The scales of the last implicit-bending solve's unknowns, (w, G) = (sw w', sg G').
    pub bending_scales: (f64, f64),
    /// Velocities of the sub-step being computed, stored only once it is accepted.
    pub new_velocity: Vec<Vec3>,
    pub new_angular_velocity: Vec<Vec3>,
    /// The extrapolated sub-step: the state at its start and after its single sub-step of h.
    pub step_start: Vec<SegmentState>,
    pub single_step: Vec<SegmentState>,
    /// Per segment the drag of the sub-step, for the booking of the reactions and the
    /// stresslet (filled only when the fibre books or records them); the extrapolated sub-step's reactions at its start and after
    /// its single sub-step.
    pub drag: Vec<DragParts>,
    pub reaction_start: Vec<SegmentReaction>,
    pub reaction_single: Vec<SegmentReaction>,
    /// The kept response's solves (`linear_response.rs`), for the constraint model's contacts.
    pub response: crate::step::linear_response::ResponseScratch,
}

/// What a fibre's step needs from the cloud.
pub(crate) struct StepContext<'a> {
    pub params: &'a CloudParams,
    pub flow: &'a dyn FlowField,
    /// The fibre's index.
    pub fiber: usize,
    /// Global index of its segment 0 among the active segments.
    pub offset: usize,
    /// Whether the fibre keeps its step's response to a load (`linear_response.rs`): the free
    /// step of the constraint model's contacts.
    pub keep_response: bool,
}

impl Workspace {
    /// Scratch space for fibres of up to `n` segments.
    pub(crate) fn for_segments(n: usize) -> Workspace {
        Workspace {
            torque: vec![Vec3::zeros(); n],
            mobility_trans: vec![Mat3::zeros(); n],
            mobility_rot: vec![Mat3::zeros(); n],
            end_compliance: vec![Mat3::zeros(); n],
            free_trans: vec![Vec3::zeros(); n],
            free_rot: vec![Vec3::zeros(); n],
            system: BlockTridiagonal::with_rows(n + 1),
            twist: vec![0.0; n],
            twist_axis_prev: vec![0.0; n],
            twist_axis_next: vec![0.0; n],
            spin: crate::tridiagonal::ScalarTridiagonal::with_rows(n),
            bend_stiffness: vec![Mat3::zeros(); n],
            rot_next: vec![Mat3::zeros(); n],
            rot_diag: vec![Mat3::zeros(); n],
            rot_rhs: vec![Vec3::zeros(); n],
            joint_force: vec![Vec3::zeros(); n + 1],
            tension_stiffness: vec![0.0; n],
            bending_system: BlockTridiagonal6::with_rows(n + 1),
            bending_scales: (1.0, 1.0),
            new_velocity: vec![Vec3::zeros(); n],
            new_angular_velocity: vec![Vec3::zeros(); n],
            step_start: Vec::with_capacity(n),
            single_step: Vec::with_capacity(n),
            drag: Vec::new(),
            reaction_start: Vec::new(),
            reaction_single: Vec::new(),
            response: Default::default(),
        }
    }

    /// Grows (never shrinks) to fibres of `n` segments; `reactions`: with room for the drag
    /// of the booking (or of the stresslet).
    pub(crate) fn fit(&mut self, n: usize, reactions: bool) {
        if self.torque.len() < n {
            *self = Workspace::for_segments(n);
        }
        if reactions && self.drag.len() < n {
            self.drag.resize(n, DragParts::default());
            self.reaction_start.reserve(n);
            self.reaction_single.reserve(n);
        }
    }
}
