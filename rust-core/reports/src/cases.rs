//! The paper's rigid and springy fibres in shear (Table 1), the parameters they run with and
//! the springy fibre's run to a fixed strain: the cases that several reports share
//! (`error_runtime`, `model_error`, `mode_damping`, `segments`).

use crate::util::*;
use fiberfoam_core::{
    AnalyticFlow, Bending, CloudParams, EquilibriumShape, Error, FiberSpec, Hydrodynamics, Vec3,
};

/// One run of a sweep.
#[derive(Clone, Debug)]
pub struct Point {
    pub segments: usize,
    /// The time step actually integrated with (requested step / sub-steps), s.
    pub dt: f64,
    pub cpu: f64,
    pub wall: f64,
    pub substeps: u64,
    /// What was measured: a period (s) or a shape (unused, 0).
    pub value: f64,
    /// Relative error against the stated reference.
    pub error: f64,
}

// The paper's fibres (Table 1) and shear rates (the printed eta * gamma_dot scaled by 0.01,
// see docs/README.md), eta = 1 Pa s.
pub const RIGID_LENGTH: f64 = 1.4e-3;
pub const SPRINGY_LENGTH: f64 = 2.42e-3;
pub const DIAMETER: f64 = 7.8e-6;
pub const RIGID_SHEAR: f64 = 4.69;
pub const SPRINGY_SHEAR: f64 = 4.45;
/// Strain after which the springy fibre's shape is compared: early in its first flip, when it
/// is bent (largest joint bend about 0.05 rad).
pub const SHAPE_STRAIN: f64 = 18.0;
/// Start angle of the springy fibre, from the flow direction (just into the compressional
/// quadrant, as a fibre that was aligned with the flow).
pub const SHAPE_START_ANGLE: f64 = -0.05;

/// The largest sub-step the core takes in a flow of velocity-gradient norm `rate`
/// (`Substepping::max_strain_per_substep / |L|`).
pub fn flow_step(rate: f64) -> f64 {
    fiberfoam_core::Substepping::default().max_strain_per_substep / rate
}

/// The paper's model: segments hydrodynamics, explicit bending, twisting off.
pub fn paper_planar() -> CloudParams {
    planar_params(Hydrodynamics::Segments, Bending::Explicit)
}

/// The paper's model with the given hydrodynamics and bending scheme, twisting off (planar
/// motion never twists).
pub fn planar_params(hydrodynamics: Hydrodynamics, bending: Bending) -> CloudParams {
    let mut p = CloudParams::paper();
    p.physics.hydrodynamics = hydrodynamics;
    p.physics.bending = bending;
    p.physics.twisting = false;
    p
}

pub fn rigid_spec(n: usize) -> FiberSpec {
    FiberSpec::straight(n, RIGID_LENGTH, DIAMETER)
}

pub fn springy_spec(n: usize) -> FiberSpec {
    let mut spec = FiberSpec::straight(n, SPRINGY_LENGTH, DIAMETER);
    spec.shape = EquilibriumShape::Arc {
        radius: 100.0 * SPRINGY_LENGTH,
    };
    spec.bend_plane_normal = Some(Vec3::z());
    spec.direction = Vec3::new(SHAPE_START_ANGLE.cos(), SHAPE_START_ANGLE.sin(), 0.0);
    spec
}

/// Stations on the centre line at which shapes are compared.
pub const STATIONS: usize = 101;

/// Runs the springy fibre with `params`, `n` segments and sub-step `h` (or less) to the fixed
/// strain; returns the centre line, the run's point and the final largest bend angle.
pub fn springy_run(
    params: CloudParams,
    n: usize,
    h: f64,
) -> Result<(Vec<Vec3>, Point, f64), Error> {
    let t_end = SHAPE_STRAIN / SPRINGY_SHEAR;
    let steps = (t_end / h).ceil().max(1.0) as usize;
    let dt = t_end / steps as f64;
    let mut cloud = single(params, &springy_spec(n))?;
    let flow = AnalyticFlow::Shear {
        shear_rate: SPRINGY_SHEAR,
    };
    let clock = Stopwatch::start();
    let mut substeps = 0;
    for _ in 0..steps {
        substeps += cloud.step(dt, &flow)?.total_substeps;
    }
    let (cpu, wall) = clock.elapsed();
    let bend = cloud.diagnostics(0)?.max_bend_angle;
    Ok((
        centre_line(&cloud, STATIONS),
        Point {
            segments: n,
            dt: t_end / substeps as f64,
            cpu,
            wall,
            substeps,
            value: 0.0,
            error: f64::NAN,
        },
        bend,
    ))
}

pub fn rms_over_length(a: &[Vec3], b: &[Vec3]) -> f64 {
    let s: f64 = a.iter().zip(b).map(|(p, q)| (p - q).norm_squared()).sum();
    (s / a.len() as f64).sqrt() / SPRINGY_LENGTH
}

/// Half the binding limit of the springy fibre of `n` segments with `params`.
pub fn auto_step(params: CloudParams, n: usize) -> Result<f64, Error> {
    let c = single(params, &springy_spec(n))?;
    Ok(0.5 * c.time_step_limits(0)?.binding())
}

/// The pendulum (report `error-vs-runtime`, section c): rod length l of each segment,
/// diameter, gravity.
pub const PENDULUM_LENGTH: f64 = 0.1;
pub const PENDULUM_DIAMETER: f64 = 1e-3;
pub const GRAVITY: f64 = 9.81;
