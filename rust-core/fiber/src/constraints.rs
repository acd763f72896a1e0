//! Kinematic constraints on a fibre, for the pendulum and cantilever checks and for anchored
//! fibres.

/// A fibre is free, or held by one segment or one end.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Constraint {
    /// No constraint (default).
    #[default]
    Free,
    /// Segment `segment` has a fixed position and frame. Implemented as an infinite mass and
    /// rotational inertia in the implicit step, so it needs no extra unknowns.
    Clamped { segment: usize },
    /// The start point of segment 0 is fixed in space; the fibre rotates freely about it.
    PinnedStart,
    /// The end point of the last segment is fixed in space.
    PinnedEnd,
}
