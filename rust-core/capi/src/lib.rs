//! fiberfoam-capi: the C ABI of the fiberfoam fibre cloud.
//!
//! Everything `extern "C"` and every raw pointer of the project lives here; the physics is in
//! `fiberfoam-core`. The C header `include/fiberfoam.h` is generated from this crate by cbindgen
//! (see `cbindgen.toml`; `tests/header.rs` fails when the checked-in header is out of date).
//!
//! Conventions of the ABI:
//! - Names are `fiberfoam_<type>_<verb>`. One opaque type, `fiberfoam_cloud`, with one create
//!   (`fiberfoam_cloud_new`) and one free (`fiberfoam_cloud_free`, which accepts NULL).
//! - Every fallible function returns a `fiberfoam_status`; inputs come before outputs; every
//!   buffer is followed by its length in elements (doubles or structs); vectors are flat arrays
//!   of 3n doubles. Outputs are written only on success ("no partial successes").
//! - Pointers and lengths are checked first: NULL gives FIBERFOAM_NULL_POINTER, a wrong length
//!   FIBERFOAM_BUFFER_LENGTH (a NULL buffer is accepted where its length is 0). Each body runs
//!   inside a panic boundary: a panic becomes FIBERFOAM_PANIC, never an unwind into C. After
//!   FIBERFOAM_PANIC the cloud's state is unspecified; free it.
//! - The detailed message of the last failure is kept on the handle
//!   (`fiberfoam_cloud_last_error`), or, where there is no handle (`fiberfoam_cloud_new`, the
//!   `*_params_default` functions, a NULL handle), in a slot of the calling thread
//!   (`fiberfoam_last_error`).
//! - Fibres are referred to by index, in the order they were added, starting at 0. "Active
//!   segments" are the segments of the active fibres, fibre by fibre, segment by segment: the
//!   order of every per-segment buffer.
//! - SI units. The velocity gradient passed to `fiberfoam_cloud_step` is OpenFOAM's
//!   `grad(U)_ij = dU_j/dx_i`, row-major; a segment frame is row-major with the segment's axes as
//!   its columns.

#![allow(non_camel_case_types)]

mod cloud;
mod contacts;
mod params;
mod reactions;
mod status;
mod walls;

#[cfg(test)]
mod tests;

pub use cloud::*;
pub use contacts::*;
pub use params::*;
pub use reactions::*;
pub use status::{fiberfoam_last_error, fiberfoam_status, fiberfoam_status_description};
pub use walls::*;

use std::ffi::c_char;

/// Major version of the library; agrees with `fiberfoam_version()` and Cargo.toml (tested).
pub const FIBERFOAM_VERSION_MAJOR: u32 = 0;
/// Minor version of the library.
pub const FIBERFOAM_VERSION_MINOR: u32 = 1;
/// Patch version of the library.
pub const FIBERFOAM_VERSION_PATCH: u32 = 0;

/// The library version, "MAJOR.MINOR.PATCH": a static NUL-terminated string the caller must not
/// free.
#[no_mangle]
pub extern "C" fn fiberfoam_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}
