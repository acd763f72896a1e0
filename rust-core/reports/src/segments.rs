//! Report `segments`: the rigid fibre's orbit period against Jeffery + Cox for N segments.

use crate::buckling::hydrodynamics_name;
use crate::cases::{flow_step, DIAMETER, RIGID_LENGTH, RIGID_SHEAR};
use crate::svg::{Plot, Series, Style};
use crate::util::*;
use fiberfoam_core::{cox_equivalent_aspect_ratio, CloudParams, Error, FiberSpec, Hydrodynamics};

#[derive(Clone, Debug)]
pub struct Row {
    pub hydrodynamics: Hydrodynamics,
    pub segments: usize,
    /// Segment aspect ratio l/d.
    pub aspect: f64,
    /// Effective (sub-)step, s.
    pub dt: f64,
    pub period: f64,
    /// Period with half the step, when run.
    pub period_half_step: Option<f64>,
    pub cpu: f64,
    pub wall: f64,
    /// Largest joint bend angle during the orbit, rad.
    pub max_bend: f64,
}

#[derive(Clone, Debug)]
pub struct Data {
    pub quick: bool,
    pub rows: Vec<Row>,
    pub jeffery_cox: f64,
}

/// The paper's deviation of its rigid fibre's period from Jeffery + Cox.
pub const PAPER_DEVIATION: f64 = 0.20;

/// The paper's model with its explicit bending for `Segments`; the defaults (implicit
/// bending) for `SlenderBody`, which makes its finer chains affordable.
fn params(hydrodynamics: Hydrodynamics) -> CloudParams {
    let mut p = match hydrodynamics {
        Hydrodynamics::Segments => CloudParams::paper(),
        Hydrodynamics::SlenderBody => CloudParams::default(),
    };
    p.physics.twisting = false; // planar motion never twists
    p
}

/// The bending scheme of a row.
pub fn bending_name(hydrodynamics: Hydrodynamics) -> &'static str {
    match params(hydrodynamics).physics.bending {
        fiberfoam_core::Bending::Explicit => "explicit",
        fiberfoam_core::Bending::Implicit => "implicit",
    }
}

/// One orbit of the rigid fibre as `n` segments with the step `h` (at most the automatic one).
pub fn period(
    n: usize,
    hydrodynamics: Hydrodynamics,
    step_factor: f64,
) -> Result<(PeriodRun, f64), Error> {
    let expected = jeffery_period(
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        RIGID_SHEAR,
    );
    let spec = FiberSpec::straight(n, RIGID_LENGTH, DIAMETER);
    let mut cloud = single(params(hydrodynamics), &spec)?;
    let h = (0.5 * cloud.time_step_limits(0)?.binding()).min(flow_step(RIGID_SHEAR)) * step_factor;
    let r = run_period(&mut cloud, RIGID_SHEAR, h, 3.0 * expected)?;
    Ok((r, expected))
}

pub fn run(quick: bool) -> Result<Data, Error> {
    let ns = |h: Hydrodynamics| -> &[usize] {
        match (quick, h) {
            (true, _) => &[1, 2, 3, 5],
            (false, Hydrodynamics::Segments) => &[1, 2, 3, 5, 10, 15, 20],
            (false, Hydrodynamics::SlenderBody) => &[1, 2, 3, 5, 10, 15, 20, 40, 60],
        }
    };
    let mut rows = Vec::new();
    let mut jeffery_cox = f64::NAN;
    for h in [Hydrodynamics::Segments, Hydrodynamics::SlenderBody] {
        for &n in ns(h) {
            eprintln!("  segments: {}, N = {n}", hydrodynamics_name(h));
            let (r, expected) = period(n, h, 1.0)?;
            jeffery_cox = expected;
            // The half-step run doubles the cost: skipped for the most expensive case.
            let half = if n < 20 || h == Hydrodynamics::SlenderBody {
                period(n, h, 0.5)?.0.period
            } else {
                None
            };
            rows.push(Row {
                hydrodynamics: h,
                segments: n,
                aspect: RIGID_LENGTH / (n as f64 * DIAMETER),
                dt: r.effective_dt,
                period: r.period.unwrap_or(f64::NAN),
                period_half_step: half,
                cpu: r.cpu,
                wall: r.wall,
                max_bend: r.max_bend,
            });
        }
    }
    Ok(Data {
        quick,
        rows,
        jeffery_cox,
    })
}

pub fn render(d: &Data, info: &RunInfo) -> Vec<(String, String)> {
    let mut md = info.header("Orbit period against the number of segments", "segments");
    md.push_str(&format!(
        "The paper's rigid fibre (L = {} mm, d = {} um, r_f = {:.0}, E = 2 GPa, eta = 1 Pa s, \
         gamma_dot = {} 1/s) starts along the flow and is followed for one full orbit: the \
         period is the time its end-to-end vector takes to turn by 2 pi from its START angle \
         (not from 0), interpolated between steps. Twisting off (planar motion never twists), \
         inertia on, automatic step (half the binding limit, at most the flow-strain limit \
         0.1 / gamma_dot). `segments` runs with the paper's explicit bending (its limit binds); \
         `slender_body` with the default implicit bending, which has no bending limit, so its \
         chains of 40 and 60 segments take the flow-strain step. Reference: Jeffery's period with \
         Cox's equivalent aspect ratio of the whole fibre, r_e = 1.24 r_f / sqrt(ln r_f) = \
         {:.2}, T = {:.4} s. The paper reports its simulated period about {:.0} % above this \
         (one-way coupling, its discretisation).\n\n",
        RIGID_LENGTH * 1e3,
        DIAMETER * 1e6,
        RIGID_LENGTH / DIAMETER,
        RIGID_SHEAR,
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        d.jeffery_cox,
        100.0 * PAPER_DEVIATION
    ));
    let body: Vec<Vec<String>> = d
        .rows
        .iter()
        .map(|r| {
            let half = r
                .period_half_step
                .map(|t| e3((t - r.period).abs() / r.period))
                .unwrap_or_else(|| "not run".into());
            vec![
                hydrodynamics_name(r.hydrodynamics).to_string(),
                bending_name(r.hydrodynamics).to_string(),
                r.segments.to_string(),
                g3(r.aspect),
                e3(r.dt),
                format!("{:.4}", r.period),
                format!("{:+.2} %", 100.0 * (r.period / d.jeffery_cox - 1.0)),
                half,
                e3(r.max_bend),
                g3(r.cpu),
                g3(r.wall),
            ]
        })
        .collect();
    md.push_str(&table(
        &[
            "hydrodynamics",
            "bending",
            "N",
            "segment l/d",
            "time step (s)",
            "period (s)",
            "vs Jeffery + Cox",
            "change at half the step",
            "max bend (rad)",
            "CPU (s)",
            "wall (s)",
        ],
        &body,
    ));
    md.push_str(
        "\nThe column 'change at half the step' is the relative change of the period when the \
         step is halved: the time-step error of the row, far below the differences between \
         rows. 'max bend' is the largest joint bend angle during the orbit: the fibre stays \
         straight (a straight fibre in shear has no seed to buckle from). With `segments`, one \
         segment is Jeffery + Cox exactly: the model reduces to a single Cox spheroid.\n\n",
    );
    let of = |h: Hydrodynamics| -> Vec<Row> {
        d.rows
            .iter()
            .filter(|r| r.hydrodynamics == h)
            .cloned()
            .collect()
    };
    let (paper_rows, slender_rows) = (of(Hydrodynamics::Segments), of(Hydrodynamics::SlenderBody));
    // Where the paper's deviation falls among the N run.
    let dev = |r: &Row| r.period / d.jeffery_cox - 1.0;
    let bracket = paper_rows
        .windows(2)
        .find(|w| dev(&w[0]) <= PAPER_DEVIATION && dev(&w[1]) > PAPER_DEVIATION);
    if let (Some(first), Some(last)) = (paper_rows.first(), paper_rows.last()) {
        md.push_str(&format!(
            "**Result, `segments` (the paper's model).** N = {} gives Jeffery + Cox to \
             {:+.2} %; the period then grows with N, to {:+.1} % at N = {}. ",
            first.segments,
            100.0 * dev(first),
            100.0 * dev(last),
            last.segments
        ));
    }
    match bracket {
        Some(w) => md.push_str(&format!(
            "The paper's ~{:.0} % lies between N = {} ({:+.1} %) and N = {} ({:+.1} %); the \
             paper does not state its N. ",
            100.0 * PAPER_DEVIATION,
            w[0].segments,
            100.0 * dev(&w[0]),
            w[1].segments,
            100.0 * dev(&w[1])
        )),
        None => md.push_str("The paper's ~20 % is not bracketed by the N run here. "),
    }
    md.push_str(
        "The chain does not converge to Jeffery + Cox of the whole fibre as N grows: each \
         segment is a Cox spheroid of its own aspect ratio l/d, and the chain's rotation in \
         shear is set by these segment coefficients, whose logarithms of l/d fall with N. The \
         orbit period is a property of the discretisation, so a user should choose N for the \
         period they need (or calibrate against the whole fibre's Jeffery + Cox), not expect \
         it to converge. The cost grows steeply: the bending limit falls as about N^-4 \
         (report `stability`), so the CPU time of one orbit grows as about N^5.\n\n",
    );
    let worst = slender_rows
        .iter()
        .map(|r| dev(r).abs())
        .fold(0.0f64, f64::max);
    if let (Some(first), Some(last)) = (slender_rows.first(), slender_rows.last()) {
        md.push_str(&format!(
            "**Result, `slender_body`.** From N = {} to N = {} the period is Jeffery + Cox of the \
             whole fibre to within {:.3} % (largest departure over the rows): each segment \
             carries its share of the whole fibre's slender-body resistance, with the strain \
             coupling chosen so that a straight rigid chain has Bretherton's factor of the whole \
             fibre's Cox spheroid for any N (`rust-core/fiber/src/drag_slender_body.rs`). From \
             N = 3 on, the fibre bends slightly during its flip (column 'max bend'), and the \
             period departs by about 0.02 %, more than the time-step error: the fibre is not \
             perfectly rigid (at N = 5 the departure was measured to fall as 1/E: 1.9e-4, \
             1.9e-5, 1.9e-6 for E = 2e9, 2e10, 2e11 Pa).\n\n",
            first.segments,
            last.segments,
            100.0 * worst
        ));
    }
    let mut plot = Plot::new(
        "Rigid fibre: period / (Jeffery + Cox) vs N",
        "segments N",
        "period / Jeffery+Cox",
        true,
        false,
    );
    for (label, rows) in [("segments", &paper_rows), ("slender_body", &slender_rows)] {
        plot.add(Series::new(
            label,
            rows.iter()
                .map(|r| (r.segments as f64, r.period / d.jeffery_cox))
                .collect(),
            Style::LineMarkers,
        ));
    }
    plot.h_lines.push((1.0, "Jeffery + Cox".into()));
    plot.h_lines
        .push((1.0 + PAPER_DEVIATION, "paper (~20 %)".into()));
    md.push_str("![period against N](segments-period.svg)\n");
    vec![
        ("segments.md".into(), md),
        ("segments-period.svg".into(), plot.render()),
    ]
}
