//! The error type of the physics core.

use std::fmt;

/// Everything that can go wrong in the core. Every variant names what was wrong.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A parameter is out of its allowed range.
    InvalidParameter {
        /// The parameter's name, as a scene or dictionary key (e.g. `fiber.diameter`).
        key: String,
        /// The offending value, printed.
        value: String,
        /// What is allowed.
        allowed: String,
    },
    /// A non-finite value appeared during a step; the cloud keeps its last good state.
    NonFinite {
        fiber: usize,
        segment: usize,
        time: f64,
        /// What became non-finite (velocity, angular velocity, position, ...).
        quantity: &'static str,
    },
    /// A step put a segment beyond [`crate::MAX_COORDINATE`]; the cloud keeps its last good
    /// state.
    Runaway {
        fiber: usize,
        segment: usize,
        time: f64,
        /// The segment's largest coordinate after the step, m.
        distance: f64,
    },
    /// Memory for a fibre or the cloud could not be reserved; nothing changed.
    OutOfMemory { what: &'static str, bytes: usize },
    /// A fibre index that does not exist (or is no longer active).
    FiberIndex { index: usize, count: usize },
    /// A buffer of the wrong length.
    BufferLength {
        name: &'static str,
        expected: usize,
        got: usize,
    },
    /// A joint turned by more than half a radian in one sub-step: the time step is beyond the
    /// stability limit (automatic sub-stepping off, or a limit the estimate missed). The cloud
    /// keeps its last good state.
    Unstable {
        fiber: usize,
        joint: usize,
        time: f64,
        dt: f64,
        limit: f64,
    },
    /// A step needs more sub-steps than the configured maximum.
    TooManySubsteps {
        fiber: usize,
        needed: u64,
        max: u32,
        dt: f64,
        limit: f64,
    },
    /// The contacts of a step could not be resolved: the constraint iteration did not meet its
    /// tolerance, or the repulsive model's step is beyond its stability limit. The cloud keeps
    /// its last good state.
    Contacts {
        time: f64,
        dt: f64,
        /// What failed, with the figures.
        message: String,
    },
}

impl Error {
    pub(crate) fn invalid(key: &str, value: impl fmt::Display, allowed: &str) -> Error {
        Error::InvalidParameter {
            key: key.to_string(),
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::InvalidParameter {
                key,
                value,
                allowed,
            } => write!(f, "invalid '{key}' = {value}: allowed is {allowed}"),
            Error::NonFinite {
                fiber,
                segment,
                time,
                quantity,
            } => write!(
                f,
                "non-finite {quantity} in fibre {fiber}, segment {segment} at time {time:e} s; \
                 the last good state is kept"
            ),
            Error::Runaway {
                fiber,
                segment,
                time,
                distance,
            } => write!(
                f,
                "runaway step: fibre {fiber}, segment {segment} would be at {distance:e} m at \
                 time {time:e} s (at most {:e} m from the origin); check the flow velocity and \
                 the time step. The last good state is kept",
                crate::MAX_COORDINATE
            ),
            Error::OutOfMemory { what, bytes } => write!(
                f,
                "out of memory: {bytes} bytes for {what} could not be reserved; nothing changed"
            ),
            Error::FiberIndex { index, count } => {
                write!(f, "fibre index {index} out of range (active fibres: {count})")
            }
            Error::BufferLength {
                name,
                expected,
                got,
            } => write!(f, "buffer '{name}' has length {got}, expected {expected}"),
            Error::Unstable {
                fiber,
                joint,
                time,
                dt,
                limit,
            } => write!(
                f,
                "unstable step in fibre {fiber} at joint {joint}, time {time:e} s: sub-step \
                 {dt:e} s against the derived stability limit {limit:e} s; enable automatic \
                 sub-stepping or reduce the time step. The last good state is kept"
            ),
            Error::TooManySubsteps {
                fiber,
                needed,
                max,
                dt,
                limit,
            } => write!(
                f,
                "fibre {fiber} needs {needed} sub-steps for dt = {dt:e} s (stable limit {limit:e} s), \
                 more than max_substeps = {max}"
            ),
            Error::Contacts { time, dt, message } => write!(
                f,
                "contacts of the step of {dt:e} s from time {time:e} s: {message}. The last \
                 good state is kept"
            ),
        }
    }
}

impl std::error::Error for Error {}
