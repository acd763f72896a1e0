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
}
