//! The step of one fibre: a sub-step in named stages (`substep.rs`), the two ways of solving for
//! the connectivity forces and the velocities (`joint_system.rs` with explicit bending,
//! `implicit_bending.rs` with implicit bending), the connectivity forces' time-step limit and
//! the tension correction (`connectivity.rs`), the extrapolated sub-step (`extrapolated.rs`), and
//! the booking of what the fluid gave each segment (`reaction.rs`) and what a host spreads of it,
//! the segments' own moments (drag torques, axial lines) carried as forces
//! (`carried_moments.rs`). How many sub-steps a step
//! takes, and their retries, is the cloud's clock (`clock.rs`). The step's response to a load,
//! from what the free step keeps for the contacts (`kept_response.rs`), is `linear_response.rs`.

pub(crate) mod carried_moments;
pub(crate) mod clock;
mod connectivity;
mod extrapolated;
pub(crate) mod implicit_bending;
mod joint_system;
pub(crate) mod kept_response;
pub(crate) mod linear_response;
pub(crate) mod reaction;
pub(crate) mod stepper;
mod substep;
pub(crate) mod workspace;

use crate::Physics;

/// How a fibre's sub-step solves, from the parameters and its number of segments.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Scheme {
    /// The bending torque linearised and solved with the rest (`Bending::Implicit`); a single
    /// segment has no joint and takes the explicit path.
    pub implicit_bending: bool,
    /// The axial part of the twisting torque implicit in the spins.
    pub implicit_twist: bool,
}

impl Scheme {
    pub(crate) fn new(physics: &Physics, segments: usize) -> Scheme {
        Scheme {
            implicit_bending: physics.bending == crate::Bending::Implicit && segments > 1,
            implicit_twist: physics.twisting && physics.implicit_twisting && segments > 1,
        }
    }

    /// The scalar spin solve of the implicit twist: implicit bending solves the spins in its
    /// own system.
    pub(crate) fn spin_solve(&self) -> bool {
        self.implicit_twist && !self.implicit_bending
    }
}
