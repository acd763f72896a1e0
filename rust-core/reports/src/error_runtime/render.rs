//! The markdown and the plots of report `error-vs-runtime`, from the sweeps of `mod.rs`, and
//! the rows of the coupled OpenFOAM run read from `docs/data/coupled-runtime.csv`.

use super::data::Data;
use crate::cases::*;
use crate::svg::{Plot, Series, Style};
use crate::util::*;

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
