//! fiberfoam-reference: what the fibre physics is measured against, in one place for the tests
//! of every crate and the validation reports, outside the core's public API.
//!
//! - [`jeffery_period`]: Jeffery's orbit period of a spheroid in simple shear; with the core's
//!   [`cox_equivalent_aspect_ratio`], the period of a rigid fibre (Jeffery + Cox).
//! - [`free_bending_modes`]: the exact linear relaxation of a straight free chain, mode by mode.
//! - [`pendulum_periods`]: the exact period of a rigid cylinder swinging about one end.
//! - [`SeededRng`]: a small seeded generator, the same numbers on every machine.

mod bending_modes;
mod jeffery;
mod pendulum;
mod seeded_rng;

pub use bending_modes::{free_bending_modes, BendingMode, MAX_MODE_SEGMENTS};
pub use fiberfoam_core::cox_equivalent_aspect_ratio;
pub use jeffery::jeffery_period;
pub use pendulum::pendulum_periods;
pub use seeded_rng::SeededRng;
