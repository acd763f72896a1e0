//! The fluid as the fibres see it: velocity and velocity gradient at a point.

use crate::{Error, Mat3, Vec3};

/// Which segment a flow sample is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SegmentRef {
    /// Fibre index in the cloud.
    pub fiber: usize,
    /// Segment index in the fibre.
    pub segment: usize,
    /// Position of the segment in the cloud's list of active segments (the order of
    /// [`crate::Cloud::segment_centres`]).
    pub global: usize,
}

/// Fluid velocity and velocity gradient at a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowSample {
    /// Velocity v, m/s.
    pub velocity: Vec3,
    /// Velocity gradient `L_ij = dv_i/dx_j`, 1/s. (OpenFOAM's `fvc::grad(U)` is the transpose.)
    pub gradient: Mat3,
}

/// A flow that can be sampled at any segment centre. Called once per segment and sub-step with
/// the segment's current centre.
pub trait FlowField: Sync {
    fn sample(&self, segment: SegmentRef, x: &Vec3) -> FlowSample;
}

/// The built-in analytic flows for standalone runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AnalyticFlow {
    /// `v = U`.
    Uniform { velocity: Vec3 },
    /// Simple shear `v = (shear_rate y, 0, 0)`.
    Shear { shear_rate: f64 },
    /// Planar extension `v = (rate x, -rate y, 0)`: stretching along x, compression along y.
    PlanarExtension { rate: f64 },
    /// General linear flow `v = U0 + L x`.
    Linear { velocity: Vec3, gradient: Mat3 },
}

impl AnalyticFlow {
    /// As a general linear flow `v = U0 + L x`.
    pub fn as_linear(&self) -> (Vec3, Mat3) {
        match *self {
            AnalyticFlow::Uniform { velocity } => (velocity, Mat3::zeros()),
            AnalyticFlow::Shear { shear_rate } => {
                let mut l = Mat3::zeros();
                l[(0, 1)] = shear_rate;
                (Vec3::zeros(), l)
            }
            AnalyticFlow::PlanarExtension { rate } => {
                let mut l = Mat3::zeros();
                l[(0, 0)] = rate;
                l[(1, 1)] = -rate;
                (Vec3::zeros(), l)
            }
            AnalyticFlow::Linear { velocity, gradient } => (velocity, gradient),
        }
    }
}

impl FlowField for AnalyticFlow {
    fn sample(&self, _segment: SegmentRef, x: &Vec3) -> FlowSample {
        let (u0, l) = self.as_linear();
        FlowSample {
            velocity: u0 + l * x,
            gradient: l,
        }
    }
}

/// Velocities and gradients sampled by a CFD code at the segment centres at the start of a step.
/// During sub-steps, a segment that has moved by dx sees `v + L dx`: the sampled gradient
/// carries the flow to where the segment is, consistent to first order in dx.
#[derive(Clone, Copy, Debug)]
pub struct SampledFlow<'a> {
    centres: &'a [f64],
    velocity: &'a [f64],
    gradient: &'a [f64],
}

impl<'a> SampledFlow<'a> {
    /// `centres` and `velocity` hold 3 values per active segment, `gradient` 9, row-major
    /// `L_ij = dv_i/dx_j` (index `9 s + 3 i + j`).
    pub fn new(
        centres: &'a [f64],
        velocity: &'a [f64],
        gradient: &'a [f64],
    ) -> Result<SampledFlow<'a>, Error> {
        let n = centres.len() / 3;
        if centres.len() != 3 * n {
            return Err(Error::BufferLength {
                name: "centres",
                expected: 3 * n,
                got: centres.len(),
            });
        }
        if velocity.len() != 3 * n {
            return Err(Error::BufferLength {
                name: "velocity",
                expected: 3 * n,
                got: velocity.len(),
            });
        }
        if gradient.len() != 9 * n {
            return Err(Error::BufferLength {
                name: "gradient",
                expected: 9 * n,
                got: gradient.len(),
            });
        }
        Ok(SampledFlow {
            centres,
            velocity,
            gradient,
        })
    }

    /// Number of segments sampled.
    pub fn len(&self) -> usize {
        self.centres.len() / 3
    }

    /// True when nothing was sampled.
    pub fn is_empty(&self) -> bool {
        self.centres.is_empty()
    }
}

impl FlowField for SampledFlow<'_> {
    fn sample(&self, segment: SegmentRef, x: &Vec3) -> FlowSample {
        let s = segment.global;
        let x0 = Vec3::from_column_slice(&self.centres[3 * s..3 * s + 3]);
        let u0 = Vec3::from_column_slice(&self.velocity[3 * s..3 * s + 3]);
        let l = Mat3::from_row_slice(&self.gradient[9 * s..9 * s + 9]);
        FlowSample {
            velocity: u0 + l * (x - x0),
            gradient: l,
        }
    }
}
