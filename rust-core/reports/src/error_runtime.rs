//! Report `error-vs-runtime`: how much accuracy a second of CPU time buys, for (a) the rigid
//! fibre's Jeffery period, (b) a springy fibre's shape after a fixed strain, (c) the two-segment
//! pendulum. Sweeps of the time step and of the number of segments.

use crate::cases::*;
use crate::svg::{Plot, Series, Style};
use crate::util::*;
use fiberfoam_core::{
    cox_equivalent_aspect_ratio, AnalyticFlow, Bending, CloudParams, Constraint, EquilibriumShape,
    Error, FiberSpec, Hydrodynamics, TimeIntegration, Vec3,
};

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

/// Pendulum: rod length l of each segment, diameter, gravity.
pub const PENDULUM_LENGTH: f64 = 0.1;
pub const PENDULUM_DIAMETER: f64 = 1e-3;
pub const GRAVITY: f64 = 9.81;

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

/// One row of `docs/data/coupled-runtime.csv`.
#[derive(Clone, Debug)]
pub struct CoupledRow {
    pub case: String,
    pub segments: usize,
    pub dt: f64,
    pub cpu: f64,
    pub wall: f64,
    pub error: f64,
}

/// Parses the coupled-run CSV (header `case,segments,dt,cpu_seconds,wall_seconds,error`).
pub fn parse_coupled(text: &str) -> Result<Vec<CoupledRow>, String> {
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let header = lines.next().ok_or("empty file")?;
    let expected = "case,segments,dt,cpu_seconds,wall_seconds,error";
    if header.replace(' ', "") != expected {
        return Err(format!("header '{header}', expected '{expected}'"));
    }
    lines
        .enumerate()
        .map(|(i, l)| {
            let f: Vec<&str> = l.split(',').map(str::trim).collect();
            if f.len() != 6 {
                return Err(format!("row {}: {} fields, expected 6", i + 1, f.len()));
            }
            let num = |k: usize| {
                f[k].parse::<f64>()
                    .map_err(|_| format!("row {}: '{}' is not a number", i + 1, f[k]))
            };
            Ok(CoupledRow {
                case: f[0].to_string(),
                segments: f[1]
                    .parse()
                    .map_err(|_| format!("row {}: segments '{}'", i + 1, f[1]))?,
                dt: num(2)?,
                cpu: num(3)?,
                wall: num(4)?,
                error: num(5)?,
            })
        })
        .collect()
}

fn rows(points: &[Point]) -> Vec<Vec<String>> {
    points
        .iter()
        .map(|p| {
            vec![
                p.segments.to_string(),
                e3(p.dt),
                p.substeps.to_string(),
                if p.value != 0.0 {
                    format!("{:.6}", p.value)
                } else {
                    "-".into()
                },
                e3(p.error),
                g3(p.cpu),
                g3(p.wall),
            ]
        })
        .collect()
}

const HEADER: [&str; 7] = [
    "N",
    "time step (s)",
    "sub-steps",
    "value",
    "error",
    "CPU (s)",
    "wall (s)",
];

/// Observed order of the error from the last two halvings.
pub fn order(points: &[Point]) -> f64 {
    let m = points.len();
    if m < 3 {
        return f64::NAN;
    }
    0.5 * (points[m - 3].error / points[m - 1].error).log2()
}

fn xy(points: &[Point]) -> Vec<(f64, f64)> {
    points.iter().map(|p| (p.cpu, p.error)).collect()
}

/// The markdown and the plots. `coupled` is the content of `docs/data/coupled-runtime.csv`.
/// The CPU time of the cheapest run of a sweep whose error is at most `target`.
pub fn cpu_to_reach(points: &[Point], target: f64) -> Option<f64> {
    points
        .iter()
        .filter(|p| p.error <= target)
        .map(|p| p.cpu)
        .min_by(f64::total_cmp)
}

/// Shape error the springy comparison asks for, relative to L.
pub const SHAPE_TARGET: f64 = 1e-3;
/// Period errors the rigid comparison asks for, relative: 1e-4 (ten times below what the
/// tutorial's check allows between the schemes) and 1e-6.
pub const PERIOD_TARGETS: [f64; 2] = [1e-4, 1e-6];

/// The CPU time each scheme needs for a given accuracy, and their ratios: the springy shape to
/// `SHAPE_TARGET` L and the rigid period to each of `PERIOD_TARGETS`.
fn cost_to_reach(d: &Data) -> String {
    let mut md = format!(
        "CPU time to reach a given accuracy (the cheapest run of each sweep within it; the \
         explicit scheme cannot run above its automatic step, so its cheapest run may be far \
         more accurate than asked). Shape error {} L for the springy fibre, period errors {} \
         and {} for the rigid fibre (against the references above):\n\n",
        e3(SHAPE_TARGET),
        e3(PERIOD_TARGETS[0]),
        e3(PERIOD_TARGETS[1])
    );
    let show = |c: Option<f64>| c.map_or(String::from("not reached"), |c| format!("{} s", g3(c)));
    let ratio = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{:.1} x", a / b),
        _ => String::from("-"),
    };
    let mut body = Vec::new();
    fn find(v: &[(usize, Vec<Point>)], n: usize) -> &[Point] {
        v.iter()
            .find(|(m, _)| *m == n)
            .map_or(&[], |(_, p)| p.as_slice())
    }
    for (n, explicit) in &d.shape_dt {
        let e = cpu_to_reach(explicit, SHAPE_TARGET);
        let i = cpu_to_reach(find(&d.shape_dt_implicit, *n), SHAPE_TARGET);
        let x = cpu_to_reach(find(&d.shape_dt_extrapolated, *n), SHAPE_TARGET);
        body.push(vec![
            format!("springy shape, N = {n}"),
            show(e),
            show(i),
            show(x),
            ratio(e, i),
            ratio(e, x),
        ]);
    }
    for (target, s) in PERIOD_TARGETS
        .iter()
        .flat_map(|t| d.n_segments.iter().map(move |s| (*t, s)))
    {
        let n = s.segments;
        let e = cpu_to_reach(&s.points, target);
        let i = cpu_to_reach(find(&d.n_segments_implicit, n), target);
        let x = cpu_to_reach(find(&d.n_segments_extrapolated, n), target);
        body.push(vec![
            format!("rigid period to {}, N = {n}", e3(target)),
            show(e),
            show(i),
            show(x),
            ratio(e, i),
            ratio(e, x),
        ]);
    }
    md.push_str(&table(
        &[
            "case",
            "explicit",
            "implicit, Euler",
            "implicit, extrapolated",
            "explicit / Euler",
            "explicit / extrapolated",
        ],
        &body,
    ));
    md.push('\n');
    md
}

pub fn render(d: &Data, info: &RunInfo, coupled: Option<&str>) -> Vec<(String, String)> {
    let mut md = info.header("Error against run time", "error-vs-runtime");
    md.push_str(
        "How much accuracy a second of CPU time buys, for three cases. Every error is relative \
         and says what it is measured against. The time step is the one actually integrated \
         with (the requested step divided by the automatic sub-steps, which keep every \
         sub-step below half the binding elastic stability limit and below the flow-strain \
         limit |L| h <= 0.1). Fixed inputs, no randomness. One \
         thread.\n\n",
    );
    // (a)
    md.push_str("## (a) Rigid fibre: Jeffery period\n\n");
    md.push_str(&format!(
        "The paper's rigid fibre: L = {} mm, d = {} um (r_f = {:.1}), E = 2 GPa, \
         eta = 1 Pa s, gamma_dot = {} 1/s, starting along the flow; twisting off (planar motion \
         never twists), inertia on. The period is the time to turn by a full 2 pi from the \
         start angle.\n\n",
        RIGID_LENGTH * 1e3,
        DIAMETER * 1e6,
        RIGID_LENGTH / DIAMETER,
        RIGID_SHEAR
    ));
    md.push_str(&format!(
        "**One segment** (r_c = 180): error against the analytic Jeffery period with Cox's \
         equivalent aspect ratio, T = {:.4} s. Observed order of the period error: {:.2} (the \
         step is first order; the error of a full orbit, measured from the start angle back \
         to it, cancels to second order).\n\n",
        d.one_segment_jeffery,
        order(&d.one_segment)
    ));
    md.push_str(&table(&HEADER, &rows(&d.one_segment)));
    md.push_str(
        "\n**N segments**: the chain's period differs from Jeffery + Cox by the model's own \
         discretisation (report `segments`), so the time-step error is measured against the \
         model's converged period for the same N: the Richardson extrapolation \
         `T(h) + (T(h) - T(2h)) / (2^p - 1)` of the two finest runs, p the order observed on \
         the three finest. The largest step is the automatic sub-step \
         (half the bending limit, and at most the flow-strain limit 0.1 / gamma_dot); the \
         scheme cannot run with a larger one.\n\n",
    );
    let worst = d
        .n_segments
        .iter()
        .flat_map(|s| s.points.iter().map(|p| p.error))
        .fold(0.0f64, f64::max);
    md.push_str(&format!(
        "Largest time-step error of any N-segment run: {}. For these stiff chains the step \
         that stability allows (half the bending limit) already gives a period converged to \
         about that: the cost of a rigid chain is set by the stability limit, not by accuracy, \
         and halving the step buys nothing (the error columns are at the resolution of the \
         period measurement, so the observed orders below say nothing).\n\n",
        e3(worst)
    ));
    let mut summary = Vec::new();
    for s in &d.n_segments {
        md.push_str(&format!(
            "N = {}: Richardson period {:.4} s (Jeffery + Cox {:.4} s), observed order {:.2}.\n\n",
            s.segments, s.richardson, s.jeffery_cox, s.observed_order
        ));
        md.push_str(&table(&HEADER, &rows(&s.points)));
        md.push('\n');
        summary.push((s.segments, s.richardson / s.jeffery_cox - 1.0));
    }
    let mut plot = Plot::new(
        "Rigid fibre: period error vs CPU time",
        "CPU time (s)",
        "relative period error",
        true,
        true,
    );
    plot.add(Series::new(
        "1 segment vs Jeffery+Cox",
        xy(&d.one_segment),
        Style::LineMarkers,
    ));
    for s in &d.n_segments {
        plot.add(Series::new(
            &format!("{} segments vs Richardson", s.segments),
            xy(&s.points),
            Style::LineMarkers,
        ));
    }
    md.push_str(
        "Implicit bending (`bending = \"implicit\"`, the core's default): no bending limit, so \
         the largest step is the flow-strain step 0.1 / gamma_dot, halved down. Error against \
         the explicit scheme's Richardson period of the same N (above).\n\n",
    );
    for (n, pts) in &d.n_segments_implicit {
        md.push_str(&format!("N = {n}, implicit bending:\n\n"));
        md.push_str(&table(&HEADER, &rows(pts)));
        md.push('\n');
        plot.add(Series::new(
            &format!("{n} segments, implicit bending"),
            xy(pts),
            Style::LineMarkers,
        ));
    }
    md.push_str(
        "Implicit bending with the extrapolated time integration (`time_integration = \
         \"extrapolated\"`: a sub-step of h and two of h/2 combined, second order, three \
         solves per sub-step), from the same flow-strain step down, against the same reference. \
         Planar motion, twisting off: second order here (with the twist implicit the order \
         drops, `rust-core/fiber/src/step/extrapolated.rs`).\n\n",
    );
    for (n, pts) in &d.n_segments_extrapolated {
        md.push_str(&format!(
            "N = {n}, implicit bending, extrapolated (observed order {:.2}):\n\n",
            order(pts)
        ));
        md.push_str(&table(&HEADER, &rows(pts)));
        md.push('\n');
        plot.add(Series::new(
            &format!("{n} segments, implicit, extrapolated"),
            xy(pts),
            Style::LineMarkers,
        ));
    }
    md.push_str("![period error against CPU time](error-vs-runtime-period.svg)\n\n");
    // (b)
    md.push_str("## (b) Springy fibre: shape after a fixed strain\n\n");
    md.push_str(&format!(
        "The paper's springy fibre: L = {} mm, d = {} um, E = 2 GPa, U-shaped equilibrium \
         R_u = 100 L bending in the flow-gradient plane, eta = 1 Pa s, gamma_dot = {} 1/s, \
         starting at {:.1} degrees from the flow (just into the compressional quadrant), \
         twisting off. The shape is compared after gamma_dot t = {}, early in the first flip: \
         error = RMS over {} equally spaced arc-length stations of the centre-line position \
         difference, divided by L. At the end of the finest time-step run the largest joint \
         bend angle (from the U-shaped equilibrium) is {} rad: the fibre is bent. The bending \
         here grows from the imperfection in the compressional quadrant (the fibre is far past \
         its buckling threshold), so the shape at a fixed strain is sensitive: small changes \
         of the orbit rate or of the growth show up amplified.\n\n",
        SPRINGY_LENGTH * 1e3,
        DIAMETER * 1e6,
        SPRINGY_SHEAR,
        SHAPE_START_ANGLE.to_degrees(),
        SHAPE_STRAIN,
        STATIONS,
        e3(d.shape_max_bend)
    ));
    let mut plot_b = Plot::new(
        "Springy fibre: shape error vs CPU time",
        "CPU time (s)",
        "RMS position error / L",
        true,
        true,
    );
    for (n, pts) in &d.shape_dt {
        md.push_str(&format!(
            "Time-step sweep, N = {n}: against the finest step of the same N (the last, \
             {}x smaller than the first).\n\n",
            2usize.pow(pts.len() as u32)
        ));
        md.push_str(&table(&HEADER, &rows(pts)));
        md.push('\n');
        plot_b.add(Series::new(
            &format!("N = {n}, dt sweep"),
            xy(pts),
            Style::LineMarkers,
        ));
    }
    for (n, pts) in &d.shape_dt_implicit {
        md.push_str(&format!(
            "Time-step sweep with implicit bending, N = {n}: from the flow-strain step \
             0.1 / gamma_dot down, against the explicit scheme's finest step of the same N \
             (above).\n\n"
        ));
        md.push_str(&table(&HEADER, &rows(pts)));
        md.push('\n');
        plot_b.add(Series::new(
            &format!("N = {n}, dt sweep, implicit bending"),
            xy(pts),
            Style::LineMarkers,
        ));
    }
    for (n, pts) in &d.shape_dt_extrapolated {
        md.push_str(&format!(
            "Time-step sweep with implicit bending and the extrapolated time integration, \
             N = {n}: from the flow-strain step down, against the same reference (observed \
             order {:.2} on the three largest steps; the smallest errors reach the \
             reference's own time-step error, about 1e-6).\n\n",
            order(&pts[..pts.len().min(3)])
        ));
        md.push_str(&table(&HEADER, &rows(pts)));
        md.push('\n');
        plot_b.add(Series::new(
            &format!("N = {n}, dt sweep, implicit, extrapolated"),
            xy(pts),
            Style::LineMarkers,
        ));
    }
    md.push_str(&format!(
        "Segment sweep at the automatic step (half the bending limit of each N): against \
         N = {} (the finest discretisation run). The time-step error at each N (above) is \
         well below the discretisation error in N, so this column is the error of the \
         discretisation.\n\n",
        d.shape_reference_n
    ));
    md.push_str(&table(&HEADER, &rows(&d.shape_n)));
    md.push('\n');
    plot_b.add(Series::new(
        &format!("N sweep vs N = {}", d.shape_reference_n),
        xy(&d.shape_n),
        Style::LineMarkers,
    ));
    md.push_str("![shape error against CPU time](error-vs-runtime-shape.svg)\n\n");
    // (c)
    md.push_str("## (c) Two-segment pendulum\n\n");
    md.push_str(&format!(
        "Segment 0 clamped, segment 1 (l = {} m, d = {} m) free about the joint, E = 0 (a free \
         hinge), gravity {} m/s2, viscosity 1e-9 Pa s, fluid density 0 (no buoyancy), start \
         amplitude {:.4} rad. The period is measured over two periods (first to fifth zero \
         crossing); observed order of the error {:.2}. Error against the exact period of a solid cylinder about its end at this \
         amplitude, T = {:.6} s (2 pi sqrt(I/(m g l/2)) 2 K(sin(a/2))/pi with \
         I = m (d^2/16 + l^2/3)); the thin-rod small-amplitude formula 2 pi sqrt(2 l/(3 g)) = \
         {:.6} s differs from it by {:.1e}.\n\n",
        PENDULUM_LENGTH,
        PENDULUM_DIAMETER,
        GRAVITY,
        d.pendulum.amplitude,
        order(&d.pendulum.points),
        d.pendulum.exact,
        d.pendulum.small_amplitude,
        (d.pendulum.exact / d.pendulum.small_amplitude - 1.0).abs()
    ));
    md.push_str(&table(&HEADER, &rows(&d.pendulum.points)));
    if !d.pendulum.failures.is_empty() {
        md.push_str(
            "\nSteps at which the run failed (the core reported an error; no state was written):\n\n",
        );
        let f: Vec<Vec<String>> = d
            .pendulum
            .failures
            .iter()
            .map(|(dt, e)| vec![e3(*dt), e.clone()])
            .collect();
        md.push_str(&table(&["time step (s)", "error"], &f));
        md.push_str(
            "\nThis is a limitation of the core's implicit rotational inertia, not of the \
             pendulum: the matrix `dI/dt + I/h + C` of a segment (terms/inertia.rs) contains \
             `dI/dt = [w]x I - I [w]x`, which is symmetric but indefinite. With negligible \
             drag (C ~ 0), its 2x2 block in the plane of the segment axis and the rotation is \
             `[[a/h, a w], [a w, b/h]]` (a, b the transverse and axial moments of inertia), \
             singular when |w| h = sqrt(b/a) (here about d/l * 1.22 = 0.012). The automatic \
             sub-stepping does not know this limit (the derived limits are infinite for E = 0). \
             Physically `(dI/dt) w = w x (I w)` vanishes for w normal to the axis; the spurious \
             coupling comes from applying the matrix to the new angular velocity.\n",
        );
    }
    let mut plot_c = Plot::new(
        "Pendulum: period error vs CPU time",
        "CPU time (s)",
        "relative period error",
        true,
        true,
    );
    plot_c.add(Series::new(
        "2 segments vs exact",
        xy(&d.pendulum.points),
        Style::LineMarkers,
    ));
    md.push_str("\n![pendulum error against CPU time](error-vs-runtime-pendulum.svg)\n\n");
    // Coupled.
    md.push_str("## Coupled OpenFOAM run\n\n");
    md.push_str(
        "Filled from `docs/data/coupled-runtime.csv` when that file exists (written by the \
         coupled tutorial runs, not by this generator). Format: a header line \
         `case,segments,dt,cpu_seconds,wall_seconds,error`, then one row per run: case name, \
         segments per fibre, fibre time step (s), CPU and wall time of the whole solver run \
         (s), relative error of the case's measured quantity against the reference the case \
         states. Lines starting with `#` are comments.\n\n",
    );
    match coupled.map(parse_coupled) {
        None => {
            md.push_str("No coupled-run data yet (`docs/data/coupled-runtime.csv` is absent).\n")
        }
        Some(Err(e)) => md.push_str(&format!(
            "`docs/data/coupled-runtime.csv` could not be read: {e}.\n"
        )),
        Some(Ok(rows)) => {
            let notes: Vec<&str> = coupled
                .unwrap_or_default()
                .lines()
                .filter_map(|l| l.strip_prefix('#'))
                .map(str::trim)
                .collect();
            if !notes.is_empty() {
                md.push_str("What the file says about its runs:\n\n> ");
                md.push_str(&notes.join("\n> "));
                md.push_str("\n\n");
            }
            md.push_str(
                "Their error is against the reference the file states, which may differ from \
                 the references of the curves above (the N-segment curves are against the \
                 model's own converged period): in the period plot they are separate markers, \
                 comparable with the one-segment curve or with the converged N-segment \
                 deviations in the summary below only when the references agree.\n\n",
            );
            let body: Vec<Vec<String>> = rows
                .iter()
                .map(|r| {
                    vec![
                        r.case.clone(),
                        r.segments.to_string(),
                        e3(r.dt),
                        g3(r.cpu),
                        g3(r.wall),
                        e3(r.error),
                    ]
                })
                .collect();
            md.push_str(&table(
                &["case", "N", "dt (s)", "CPU (s)", "wall (s)", "error"],
                &body,
            ));
            plot.add(Series::new(
                "coupled OpenFOAM runs",
                rows.iter().map(|r| (r.cpu, r.error)).collect(),
                Style::Markers,
            ));
        }
    }
    let (model_md, model_plots) = crate::model_error::render(&d.model_error);
    md.push_str(&model_md);
    md.push_str("\n## Summary\n\n");
    md.push_str(&cost_to_reach(d));

    if let (Some(first), Some(last)) = (d.one_segment.first(), d.one_segment.last()) {
        md.push_str(&format!(
            "- One segment vs Jeffery + Cox: error {} at dt = {} s ({} s CPU) down to {} at \
             dt = {} s ({} s CPU).\n",
            e3(first.error),
            e3(first.dt),
            g3(first.cpu),
            e3(last.error),
            e3(last.dt),
            g3(last.cpu)
        ));
    }
    for (n, dev) in summary {
        md.push_str(&format!(
            "- {n} segments: converged period {:+.1} % from Jeffery + Cox.\n",
            100.0 * dev
        ));
    }
    if let Some(last) = d.pendulum.points.last() {
        md.push_str(&format!(
            "- Pendulum: error {} at the finest step {} s.\n",
            e3(last.error),
            e3(last.dt)
        ));
    }
    let mut files = vec![
        ("error-vs-runtime.md".into(), md),
        ("error-vs-runtime-period.svg".into(), plot.render()),
        ("error-vs-runtime-shape.svg".into(), plot_b.render()),
        ("error-vs-runtime-pendulum.svg".into(), plot_c.render()),
    ];
    files.extend(model_plots);
    files
}
