//! Report `stability`: sweeps of stiffness, segment aspect ratio, segments per fibre and
//! segment Reynolds number, with time steps from far below to far above the derived limits.
//! Automatic sub-stepping on: nothing may blow up. Off: the largest stable step, found by
//! bisection, against the derived binding limit. The sweeps in `sweeps.rs`, the report's
//! markdown and plots in `render.rs`.

mod render;
mod sweeps;

pub use render::render;
pub use sweeps::*;
