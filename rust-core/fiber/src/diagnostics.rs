//! Per-fibre diagnostics at an output time.

use crate::Vec3;

/// What a user watches per fibre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FiberDiagnostics {
    /// Last end point minus first end point, m.
    pub end_to_end: Vec3,
    /// Sum of the gaps at the joints divided by the fibre length (0 for an intact chain).
    pub length_error: f64,
    /// Largest deviation of a joint's bend from its equilibrium, rad.
    pub max_bend_angle: f64,
    /// Largest deviation of a joint's twist from its equilibrium, rad.
    pub max_twist_angle: f64,
    /// Sub-steps used in the last step.
    pub substeps: u32,
    /// Segments whose aspect ratio l/d lies below [`crate::COX_FIT_MIN_ASPECT_RATIO`], where
    /// Cox's equivalent aspect ratio is extrapolated (a property of the fibre, constant in time;
    /// 0 when every segment is inside the fit's range).
    pub extrapolated_drag_segments: u32,
    /// The smallest segment aspect ratio l/d of the fibre.
    pub min_segment_aspect_ratio: f64,
    /// Centre of mass (of the segments' volumes: the fibre's density is uniform), m.
    pub centre: Vec3,
    /// The tension of the largest magnitude along the fibre in its last sub-step, N: positive
    /// tension, negative compression (`internal_forces.rs`; 0 before the first step).
    pub max_tension: f64,
    /// The largest bending moment at a joint, N m.
    pub max_bending_moment: f64,
    /// The elastoviscous number 8 pi eta gamma L^4 / (E I c) in the strain rate of the last
    /// sub-step (see [`crate::elastoviscous_number`]).
    pub elastoviscous_number: f64,
    /// The stresslet, N m: the symmetric first moment of the fluid's forces on the fibre about
    /// its centre in its last sub-step, in OpenFOAM's symmTensor order xx, xy, xz, yy, yz, zz
    /// (`stresslet.rs`: the full moment, trace included; positive S_xy in shear is extra
    /// viscosity). Zero unless [`crate::Cloud::record_stresslets`] is on, and before the
    /// first step.
    pub stresslet: [f64; 6],
}
