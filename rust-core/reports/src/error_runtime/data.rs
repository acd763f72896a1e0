//! What the sweeps of report `error-vs-runtime` measured, for its renderer.

use crate::cases::Point;

/// Everything the report shows.
#[derive(Clone, Debug)]
pub struct Data {
    pub quick: bool,
    /// (a) one segment, against Jeffery + Cox.
    pub one_segment: Vec<Point>,
    pub one_segment_jeffery: f64,
    /// (a) N segments, against the model's Richardson-extrapolated period.
    pub n_segments: Vec<PeriodSweep>,
    /// (a) N segments with implicit bending, from the flow-strain step down, against the
    /// explicit scheme's Richardson period of the same N.
    pub n_segments_implicit: Vec<(usize, Vec<Point>)>,
    /// (a) the same with the extrapolated time integration.
    pub n_segments_extrapolated: Vec<(usize, Vec<Point>)>,
    /// (b) time-step sweeps at fixed N, against the finest step of the same N.
    pub shape_dt: Vec<(usize, Vec<Point>)>,
    /// (b) the same with implicit bending, from the flow-strain step down, against the same
    /// reference (the explicit scheme's finest step).
    pub shape_dt_implicit: Vec<(usize, Vec<Point>)>,
    /// (b) the same with the extrapolated time integration.
    pub shape_dt_extrapolated: Vec<(usize, Vec<Point>)>,
    /// (b) segment sweep at the automatic step, against the largest N.
    pub shape_n: Vec<Point>,
    pub shape_reference_n: usize,
    /// Largest joint bend angle at the end of the finest shape run, rad.
    pub shape_max_bend: f64,
    /// (c) pendulum time-step sweep against the exact period.
    pub pendulum: PendulumSweep,
    /// (d) the model error of each hydrodynamics option next to the time-step error.
    pub model_error: crate::model_error::Data,
}

/// The rigid fibre's period as N segments, one time-step sweep.
#[derive(Clone, Debug)]
pub struct PeriodSweep {
    pub segments: usize,
    pub points: Vec<Point>,
    /// Richardson extrapolation of the two finest runs with the observed order, s.
    pub richardson: f64,
    /// Observed order of convergence from the three finest runs.
    pub observed_order: f64,
    pub jeffery_cox: f64,
}

/// The pendulum sweep.
#[derive(Clone, Debug)]
pub struct PendulumSweep {
    pub points: Vec<Point>,
    /// Steps at which a run failed, with the core's message.
    pub failures: Vec<(f64, String)>,
    pub exact: f64,
    pub small_amplitude: f64,
    pub amplitude: f64,
}
