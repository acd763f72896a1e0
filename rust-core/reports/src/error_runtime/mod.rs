//! Report `error-vs-runtime`: how much accuracy a second of CPU time buys, for (a) the rigid
//! fibre's Jeffery period, (b) a springy fibre's shape after a fixed strain, (c) the two-segment
//! pendulum. Sweeps of the time step and of the number of segments; the report's markdown and
//! plots in `render.rs`.

use crate::cases::*;
use crate::util::*;
use fiberfoam_core::{
    cox_equivalent_aspect_ratio, AnalyticFlow, Bending, CloudParams, Constraint, EquilibriumShape,
    Error, FiberSpec, Hydrodynamics, TimeIntegration, Vec3,
};

mod data;
mod render;
pub use data::{Data, PendulumSweep, PeriodSweep};
pub use render::{
    cpu_to_reach, order, parse_coupled, render, CoupledRow, PERIOD_TARGETS, SHAPE_TARGET,
};

/// (a) The one-segment fibre against Jeffery + Cox.
pub fn one_segment_sweep(levels: usize) -> Result<(Vec<Point>, f64), Error> {
    let expected = jeffery_period(
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        RIGID_SHEAR,
    );
    let mut out = Vec::new();
    for k in 0..levels {
        // From the core's flow-strain limit |L| h = 0.1 (the largest step it takes unsplit).
        let dt = flow_step(RIGID_SHEAR) / 2f64.powi(k as i32);
        let mut cloud = single(paper_planar(), &rigid_spec(1))?;
        let r = run_period(&mut cloud, RIGID_SHEAR, dt, 3.0 * expected)?;
        let t = r.period.unwrap_or(f64::NAN);
        out.push(Point {
            segments: 1,
            dt: r.effective_dt,
            cpu: r.cpu,
            wall: r.wall,
            substeps: r.substeps,
            value: t,
            error: (t - expected).abs() / expected,
        });
    }
    Ok((out, expected))
}

/// (a) The paper's rigid fibre as `n` segments: time-step sweep from the automatic sub-step
/// (half the binding limit) down by factors of 2.
pub fn n_segment_sweep(n: usize, levels: usize) -> Result<PeriodSweep, Error> {
    let expected = jeffery_period(
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        RIGID_SHEAR,
    );
    let probe = single(paper_planar(), &rigid_spec(n))?;
    let h0 = 0.5 * probe.time_step_limits(0)?.binding();
    let mut points = Vec::new();
    for k in 0..levels {
        let dt = h0.min(flow_step(RIGID_SHEAR)) / 2f64.powi(k as i32);
        let mut cloud = single(paper_planar(), &rigid_spec(n))?;
        let r = run_period(&mut cloud, RIGID_SHEAR, dt, 3.0 * expected)?;
        points.push(Point {
            segments: n,
            dt: r.effective_dt,
            cpu: r.cpu,
            wall: r.wall,
            substeps: r.substeps,
            value: r.period.unwrap_or(f64::NAN),
            error: f64::NAN,
        });
    }
    let m = points.len();
    let (t1, t2) = (points[m - 2].value, points[m - 1].value);
    let observed_order = if m >= 3 {
        let t0 = points[m - 3].value;
        ((t0 - t1) / (t1 - t2)).abs().log2()
    } else {
        f64::NAN
    };
    // Richardson with the observed order (first order if it cannot be measured).
    let p = if (0.5..=4.0).contains(&observed_order) {
        observed_order
    } else {
        1.0
    };
    let richardson = t2 + (t2 - t1) / (2f64.powf(p) - 1.0);
    for p in &mut points {
        p.error = (p.value - richardson).abs() / richardson;
    }
    Ok(PeriodSweep {
        segments: n,
        points,
        richardson,
        observed_order,
        jeffery_cox: expected,
    })
}

/// The springy fibre's centre line with the explicit scheme at its automatic step halved
/// `levels - 1` times: the finest run of `shape_dt_sweep(n, levels)`, the reference of the
/// time-step sweeps.
pub fn shape_reference(n: usize, levels: usize) -> Result<Vec<Vec3>, Error> {
    let h0 = auto_step(paper_planar(), n)?;
    Ok(springy_run(paper_planar(), n, h0 / 2f64.powi(levels as i32 - 1))?.0)
}

/// (b) Time-step sweep at fixed N, against the finest step. Returns the points, the largest
/// bend angle at the end of the finest run and that run's centre line (the reference).
pub fn shape_dt_sweep(n: usize, levels: usize) -> Result<(Vec<Point>, f64, Vec<Vec3>), Error> {
    let h0 = auto_step(paper_planar(), n)?;
    let mut runs: Vec<(Vec<Vec3>, Point, f64)> = (0..levels)
        .map(|k| springy_run(paper_planar(), n, h0 / 2f64.powi(k as i32)))
        .collect::<Result<_, _>>()?;
    let (reference, _, bend) = runs.pop().expect("levels >= 1");
    let points = runs
        .into_iter()
        .map(|(line, mut p, _)| {
            p.error = rms_over_length(&line, &reference);
            p
        })
        .collect();
    Ok((points, bend, reference))
}

/// (b) Time-step sweep at fixed N with implicit bending and `integration`, from the flow-strain
/// step down by factors of 2 (`levels` runs), against `reference` (the explicit scheme's finest
/// run, `shape_dt_sweep` or `shape_reference`).
pub fn shape_dt_sweep_implicit(
    n: usize,
    levels: usize,
    reference: &[Vec3],
    integration: TimeIntegration,
) -> Result<Vec<Point>, Error> {
    (0..levels)
        .map(|k| {
            let h = flow_step(SPRINGY_SHEAR) / 2f64.powi(k as i32);
            let mut params = planar_params(Hydrodynamics::Segments, Bending::Implicit);
            params.substepping.time_integration = integration;
            let (line, mut p, _) = springy_run(params, n, h)?;
            p.error = rms_over_length(&line, reference);
            Ok(p)
        })
        .collect()
}

/// (a) The rigid fibre as `n` segments with implicit bending, from the flow-strain step down
/// by factors of 2, against `reference` (the explicit scheme's Richardson period).
pub fn n_segment_sweep_implicit(
    n: usize,
    levels: usize,
    reference: f64,
    integration: TimeIntegration,
) -> Result<Vec<Point>, Error> {
    let expected = jeffery_period(
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        RIGID_SHEAR,
    );
    (0..levels)
        .map(|k| {
            let dt = flow_step(RIGID_SHEAR) / 2f64.powi(k as i32);
            let mut params = planar_params(Hydrodynamics::Segments, Bending::Implicit);
            params.substepping.time_integration = integration;
            let mut cloud = single(params, &rigid_spec(n))?;
            let r = run_period(&mut cloud, RIGID_SHEAR, dt, 3.0 * expected)?;
            let t = r.period.unwrap_or(f64::NAN);
            Ok(Point {
                segments: n,
                dt: r.effective_dt,
                cpu: r.cpu,
                wall: r.wall,
                substeps: r.substeps,
                value: t,
                error: (t - reference).abs() / reference,
            })
        })
        .collect()
}

/// (b) Segment sweep at the automatic step, against the largest N.
pub fn shape_n_sweep(ns: &[usize]) -> Result<Vec<Point>, Error> {
    let runs: Vec<(Vec<Vec3>, Point, f64)> = ns
        .iter()
        .map(|&n| springy_run(paper_planar(), n, auto_step(paper_planar(), n)?))
        .collect::<Result<_, _>>()?;
    let reference = runs.last().expect("one N at least").0.clone();
    Ok(runs
        .into_iter()
        .take(ns.len() - 1)
        .map(|(line, mut p, _)| {
            p.error = rms_over_length(&line, &reference);
            p
        })
        .collect())
}

/// Exact period of the pendulum with amplitude `amplitude` (see
/// [`fiberfoam_reference::pendulum_periods`]). Returns (exact, small-amplitude thin rod).
pub fn pendulum_periods(amplitude: f64) -> (f64, f64) {
    fiberfoam_reference::pendulum_periods(PENDULUM_LENGTH, PENDULUM_DIAMETER, GRAVITY, amplitude)
}

/// One pendulum run: the period from the first to the fifth zero crossing of the free
/// segment's swing angle (two periods), and the amplitude at the start.
pub fn pendulum_run(dt: f64) -> Result<(f64, f64, Point), Error> {
    let mut p = CloudParams::paper();
    p.fluid.viscosity = 1e-9; // negligible drag
    p.fluid.density = 0.0; // no buoyancy
    p.physics.gravity = Some(Vec3::new(0.0, -GRAVITY, 0.0));
    let mut spec = FiberSpec::straight(2, 2.0 * PENDULUM_LENGTH, PENDULUM_DIAMETER);
    spec.direction = -Vec3::y();
    spec.bend_plane_normal = Some(Vec3::z());
    spec.youngs_modulus = 0.0; // a free hinge
    spec.shape = EquilibriumShape::JointAngles(vec![(0.0, 0.1)]);
    spec.constraint = Constraint::Clamped { segment: 0 };
    let mut cloud = single(p, &spec)?;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let swing = |c: &fiberfoam_core::Cloud| {
        let z = c.segments(0).expect("fibre 0")[1].axis();
        z.x.atan2(-z.y)
    };
    let a0 = swing(&cloud);
    let clock = Stopwatch::start();
    let (mut t, mut prev, mut crossings, mut substeps) = (0.0, a0, Vec::new(), 0u64);
    while crossings.len() < 5 && t < 10.0 {
        substeps += cloud.step(dt, &flow)?.total_substeps;
        t += dt;
        let a = swing(&cloud);
        if (a > 0.0) != (prev > 0.0) {
            crossings.push(t - dt + dt * prev.abs() / (prev.abs() + a.abs()));
        }
        prev = a;
    }
    let (cpu, wall) = clock.elapsed();
    let period = if crossings.len() == 5 {
        (crossings[4] - crossings[0]) / 2.0
    } else {
        f64::NAN
    };
    Ok((
        period,
        a0.abs(),
        Point {
            segments: 2,
            dt,
            cpu,
            wall,
            substeps,
            value: period,
            error: f64::NAN,
        },
    ))
}

/// (c) Pendulum time-step sweep from T/16 down by factors of 2. Steps at which the core reports
/// an error are kept as failures (step, message) instead of points.
pub fn pendulum_sweep(levels: usize) -> Result<PendulumSweep, Error> {
    let (_, t_thin) = pendulum_periods(0.0);
    let mut points = Vec::new();
    let mut failures = Vec::new();
    let mut amplitude = 0.0;
    for k in 0..levels {
        let dt = t_thin / 16.0 / 2f64.powi(k as i32);
        match pendulum_run(dt) {
            Ok((period, a0, mut pt)) => {
                amplitude = a0;
                let (exact, _) = pendulum_periods(a0);
                pt.error = (period - exact).abs() / exact;
                points.push(pt);
            }
            Err(e) => failures.push((dt, e.to_string())),
        }
    }
    let (exact, small) = pendulum_periods(amplitude);
    Ok(PendulumSweep {
        points,
        failures,
        exact,
        small_amplitude: small,
        amplitude,
    })
}

pub fn run(quick: bool) -> Result<Data, Error> {
    let say = |s: &str| eprintln!("  error-vs-runtime: {s}");
    say("one segment");
    let (one_segment, one_segment_jeffery) = one_segment_sweep(if quick { 6 } else { 11 })?;
    let plan: &[(usize, usize)] = if quick {
        &[(3, 4)]
    } else {
        &[(3, 6), (5, 6), (10, 4)]
    };
    let mut n_segments = Vec::new();
    for &(n, levels) in plan {
        say(&format!("{n} segments"));
        n_segments.push(n_segment_sweep(n, levels)?);
    }
    let mut n_segments_implicit = Vec::new();
    let mut n_segments_extrapolated = Vec::new();
    for s in &n_segments {
        say(&format!("{} segments, implicit bending", s.segments));
        let levels = if quick { 3 } else { 6 };
        n_segments_implicit.push((
            s.segments,
            n_segment_sweep_implicit(s.segments, levels, s.richardson, TimeIntegration::Euler)?,
        ));
        let levels = if quick { 2 } else { 4 };
        n_segments_extrapolated.push((
            s.segments,
            n_segment_sweep_implicit(
                s.segments,
                levels,
                s.richardson,
                TimeIntegration::Extrapolated,
            )?,
        ));
    }
    say("springy fibre shape");
    let dt_plan: &[(usize, usize)] = if quick {
        &[(10, 4)]
    } else {
        &[(20, 6), (40, 4)]
    };
    let mut shape_dt = Vec::new();
    let mut shape_references = Vec::new();
    let mut shape_max_bend = 0.0;
    for &(n, levels) in dt_plan {
        let (pts, bend, reference) = shape_dt_sweep(n, levels)?;
        shape_max_bend = bend;
        shape_dt.push((n, pts));
        shape_references.push(reference);
    }
    let mut shape_dt_implicit = Vec::new();
    let mut shape_dt_extrapolated = Vec::new();
    for (&(n, _), reference) in dt_plan.iter().zip(&shape_references) {
        say(&format!("springy fibre shape, N = {n}, implicit bending"));
        let implicit_levels = if quick { 4 } else { 8 };
        shape_dt_implicit.push((
            n,
            shape_dt_sweep_implicit(n, implicit_levels, reference, TimeIntegration::Euler)?,
        ));
        let extrapolated_levels = if quick { 3 } else { 5 };
        shape_dt_extrapolated.push((
            n,
            shape_dt_sweep_implicit(
                n,
                extrapolated_levels,
                reference,
                TimeIntegration::Extrapolated,
            )?,
        ));
    }
    let ns: &[usize] = if quick {
        &[5, 10, 20]
    } else {
        &[5, 10, 20, 40, 80]
    };
    let shape_n = shape_n_sweep(ns)?;
    say("pendulum");
    let pendulum = pendulum_sweep(if quick { 8 } else { 13 })?;
    say("model error of each hydrodynamics option");
    let model_error = crate::model_error::run(quick)?;
    Ok(Data {
        quick,
        one_segment,
        one_segment_jeffery,
        n_segments,
        n_segments_implicit,
        n_segments_extrapolated,
        shape_dt,
        shape_dt_implicit,
        shape_dt_extrapolated,
        shape_n,
        shape_reference_n: *ns.last().expect("non-empty"),
        shape_max_bend,
        pendulum,
        model_error,
    })
}
