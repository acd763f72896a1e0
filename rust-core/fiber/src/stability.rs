//! Time-step limits of the scheme, per fibre.

/// The time-step limits of one fibre, s. `f64::INFINITY` where a limit does not apply.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeStepLimits {
    /// Explicit bending torque against the implicit rotational drag and inertia. Infinite with
    /// [`crate::Bending::Implicit`] (the default), which has no such limit.
    pub bending: f64,
    /// The bending limit of the explicit scheme, whichever scheme is selected: what
    /// [`crate::Bending::Explicit`] would need (for reports and `fiberfoam check`).
    pub explicit_bending: f64,
    /// Explicit twisting torque against the axial rotational drag and inertia. Infinite with
    /// [`crate::Physics::implicit_twisting`] (the default), which has no such limit.
    pub twisting: f64,
    /// Paper Eq. 32, m/(eta l): the relaxation time of segment velocity. With implicit drag this
    /// is an accuracy scale for inertial transients, not a stability limit.
    pub inertial_relaxation: f64,
}

impl TimeStepLimits {
    /// The limit that binds: the smaller of bending and twisting.
    pub fn binding(&self) -> f64 {
        self.bending.min(self.twisting)
    }
}
