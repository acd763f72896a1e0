//! fiberfoam-core: the flexible-fibre model of Andric et al. (ICMF 2013).
//!
//! A fibre is a chain of rigid cylindrical segments. Each segment feels viscous drag (Kim &
//! Karrila spheroid tensors with Cox's equivalent aspect ratio), optional inertial drag, bending
//! and twisting torques from its neighbours, and the connectivity forces that hold the chain
//! together. The connectivity forces and the velocities are solved implicitly, in O(N) per fibre.
//!
//! The coupling is one-way: the caller provides the fluid velocity and velocity gradient at the
//! segment centres through a [`FlowField`], the fibres move. The seams for more: loads from
//! outside on single segments ([`Cloud::set_external_loads`]), the impulse each segment gave
//! the fluid in a step ([`Cloud::book_reactions`], [`SegmentReaction`]), and steps that bring
//! every fibre to common times inside them ([`Cloud::begin_step`], [`CloudStep`]).
//!
//! Layout: `terms/` holds each physics term of a sub-step (its explicit and implicit part),
//! `step/` the sub-step in stages, its solves and the clock of a step; `fiber.rs` one fibre,
//! `cloud.rs` the fibres of one fluid.
//!
//! Conventions: SI units; a velocity gradient is `L_ij = dv_i/dx_j` (so `v(x+dx) = v(x) + L dx`);
//! a segment frame is a rotation matrix whose columns are the segment's x, y and z axes, z along
//! the segment.

mod cloud;
mod constraints;
pub mod contacts;
mod diagnostics;
mod drag_slender_body;
mod drag_two_way;
mod drag_viscous;
mod error;
mod fiber;
mod fiber_spec;
mod flow;
mod frame;
mod internal_forces;
mod params;
mod stability;
mod step;
mod stresslet;
mod terms;
mod tridiagonal;
mod tridiagonal6;
mod wall_contact;

pub use cloud::{Cloud, StepReport, MAX_FIBERS};
pub use constraints::Constraint;
pub use contacts::{ContactDomain, ContactModel, Contacts, PeriodicBox, RememberedContact};
pub use diagnostics::FiberDiagnostics;
pub use drag_slender_body::{
    cylinder_drag_per_length, fiber_shape_factor, MIN_SLENDER_ASPECT_RATIO,
};
pub use drag_two_way::{
    check_two_way_cell_size, least_two_way_cell_size, SPREADING_RADIUS_ACROSS_PER_CELL,
    SPREADING_RADIUS_ALONG_PER_CELL,
};
pub use drag_viscous::{
    cox_equivalent_aspect_ratio, SpheroidCoefficients, COX_FIT_MIN_ASPECT_RATIO,
    MIN_SEGMENT_ASPECT_RATIO,
};
pub use error::Error;
pub use fiber::MAX_COORDINATE;
pub use fiber_spec::{EquilibriumShape, FiberSpec, MAX_SEGMENTS};
pub use flow::{AnalyticFlow, FlowField, FlowSample, SampledFlow, SegmentRef};
pub use frame::unit_vector;
pub use internal_forces::{elastoviscous_number, strain_rate, SegmentInternalLoad};
pub use params::{
    Bending, CloudParams, Fluid, Hydrodynamics, InertialDrag, Physics, Substepping, TimeIntegration,
};
pub use stability::TimeStepLimits;
pub use step::carried_moments::impulses_with_carried_moments;
pub use step::reaction::SegmentReaction;
pub use step::stepper::CloudStep;
pub use stresslet::{sum_symm, SymmTensor};
pub use terms::external::SegmentLoad;
pub use wall_contact::{WallContact, WallResponse};

/// A 3-vector of f64.
pub type Vec3 = nalgebra::Vector3<f64>;
/// A 3x3 matrix of f64.
pub type Mat3 = nalgebra::Matrix3<f64>;

/// The state of one segment: what is integrated in time and what a restart needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SegmentState {
    /// Centre of mass, m.
    pub position: Vec3,
    /// Orientation: columns are the segment's x, y, z axes (z along the segment).
    pub frame: Mat3,
    /// Velocity of the centre, m/s.
    pub velocity: Vec3,
    /// Angular velocity, rad/s.
    pub angular_velocity: Vec3,
}

impl SegmentState {
    /// The unit vector along the segment.
    pub fn axis(&self) -> Vec3 {
        self.frame.column(2).into_owned()
    }
}
