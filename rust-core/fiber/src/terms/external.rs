//! Loads from outside the model on single segments (a contact, a probe pulling a fibre): an
//! explicit force and torque, constant over a step, with no implicit part. A fibre without them
//! skips the term (an empty list: one length test per segment and sub-step).

use crate::{Error, Vec3};

/// A load on one segment from outside: a force at its centre, N, and a torque about its centre,
/// N m. Given per segment with [`crate::Cloud::set_external_loads`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentLoad {
    /// Force, N.
    pub force: Vec3,
    /// Torque about the segment centre, N m.
    pub torque: Vec3,
}

/// Checks a fibre's loads: one per segment, every component finite.
pub(crate) fn check_loads(loads: &[SegmentLoad], segments: usize) -> Result<(), Error> {
    if loads.len() != segments {
        return Err(Error::BufferLength {
            name: "loads",
            expected: segments,
            got: loads.len(),
        });
    }
    for (i, l) in loads.iter().enumerate() {
        if !l.force.iter().chain(l.torque.iter()).all(|c| c.is_finite()) {
            return Err(Error::invalid(
                "external load",
                format!("a non-finite force or torque on segment {i}"),
                "finite forces, N, and torques, N m",
            ));
        }
    }
    Ok(())
}
