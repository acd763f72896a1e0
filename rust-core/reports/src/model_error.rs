//! Section (d) of report `error-vs-runtime`: the model error of each hydrodynamics option
//! (`segments`, the paper's; `slender_body`, the default) next to its time-step error, both
//! against the physical reference: Jeffery + Cox of the whole fibre for the rigid fibre's
//! period, the finest N of the same option for the springy fibre's shape. Both options run the
//! paper's explicit bending, so that they differ in the hydrodynamics alone.

use crate::buckling::hydrodynamics_name;
use crate::cases::{
    auto_step, flow_step, planar_params, rms_over_length, springy_run, DIAMETER, RIGID_LENGTH,
    RIGID_SHEAR,
};
use crate::svg::{Plot, Series, Style};
use crate::util::*;
use fiberfoam_core::{cox_equivalent_aspect_ratio, Bending, Error, FiberSpec, Hydrodynamics};

const OPTIONS: [Hydrodynamics; 2] = [Hydrodynamics::Segments, Hydrodynamics::SlenderBody];

/// One rigid-fibre period at the automatic step, and at half of it (the time-step error).
#[derive(Clone, Debug)]
pub struct PeriodRow {
    pub hydrodynamics: Hydrodynamics,
    pub segments: usize,
    pub dt: f64,
    pub period: f64,
    /// |T - T_JC| / T_JC: model error plus time-step error.
    pub error: f64,
    /// |T(h) - T(h/2)| / T(h): the time-step error.
    pub step_error: f64,
    pub cpu: f64,
}

/// One springy-fibre shape at the automatic step against the finest N of the same option.
#[derive(Clone, Debug)]
pub struct ShapeRow {
    pub hydrodynamics: Hydrodynamics,
    pub segments: usize,
    pub dt: f64,
    pub error: f64,
    pub cpu: f64,
}

#[derive(Clone, Debug)]
pub struct Data {
    pub jeffery_cox: f64,
    pub periods: Vec<PeriodRow>,
    pub shapes: Vec<ShapeRow>,
    pub shape_reference_n: usize,
}

fn rigid_period(h: Hydrodynamics, n: usize, factor: f64) -> Result<PeriodRun, Error> {
    let expected = jeffery_period(
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        RIGID_SHEAR,
    );
    let spec = FiberSpec::straight(n, RIGID_LENGTH, DIAMETER);
    let mut cloud = single(planar_params(h, Bending::Explicit), &spec)?;
    let dt = (0.5 * cloud.time_step_limits(0)?.binding()).min(flow_step(RIGID_SHEAR)) * factor;
    run_period(&mut cloud, RIGID_SHEAR, dt, 3.0 * expected)
}

pub fn run(quick: bool) -> Result<Data, Error> {
    let jeffery_cox = jeffery_period(
        cox_equivalent_aspect_ratio(RIGID_LENGTH / DIAMETER),
        RIGID_SHEAR,
    );
    let rigid_ns: &[usize] = if quick { &[3, 5] } else { &[3, 5, 10] };
    let shape_ns: &[usize] = if quick {
        &[5, 10, 20]
    } else {
        &[5, 10, 20, 40, 80]
    };
    let mut periods = Vec::new();
    let mut shapes = Vec::new();
    for h in OPTIONS {
        for &n in rigid_ns {
            let full = rigid_period(h, n, 1.0)?;
            let half = rigid_period(h, n, 0.5)?;
            let (t, t2) = (
                full.period.unwrap_or(f64::NAN),
                half.period.unwrap_or(f64::NAN),
            );
            periods.push(PeriodRow {
                hydrodynamics: h,
                segments: n,
                dt: full.effective_dt,
                period: t,
                error: (t - jeffery_cox).abs() / jeffery_cox,
                step_error: (t - t2).abs() / t,
                cpu: full.cpu,
            });
        }
        let runs = shape_ns
            .iter()
            .map(|&n| {
                let p = planar_params(h, Bending::Explicit);
                springy_run(p, n, auto_step(p, n)?)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let reference = runs.last().expect("one N at least").0.clone();
        for (line, point, _) in runs.iter().take(shape_ns.len() - 1) {
            shapes.push(ShapeRow {
                hydrodynamics: h,
                segments: point.segments,
                dt: point.dt,
                error: rms_over_length(line, &reference),
                cpu: point.cpu,
            });
        }
    }
    Ok(Data {
        jeffery_cox,
        periods,
        shapes,
        shape_reference_n: *shape_ns.last().expect("non-empty"),
    })
}

/// The markdown section and its plot.
pub fn render(d: &Data) -> (String, Vec<(String, String)>) {
    let mut md = String::from("## (d) Model error of each hydrodynamics option\n\n");
    md.push_str(&format!(
        "The two hydrodynamics options, both with the paper's explicit bending, against the \
         physical reference instead of the model's own converged value. Rigid fibre (as in \
         (a)): the period against Jeffery + Cox of the whole fibre, T = {:.4} s, at the \
         automatic step; 'time-step error' is the change of the period when the step is \
         halved. With `segments` the error is the model's (each segment a Cox spheroid of \
         its own l/d) and grows with N; with `slender_body` (each segment carries its share of \
         the whole fibre's slender-body resistance) what is left is the fibre's slight \
         flexibility (report `segments`) and the time-step error.\n\n",
        d.jeffery_cox
    ));
    let rows: Vec<Vec<String>> = d
        .periods
        .iter()
        .map(|r| {
            vec![
                hydrodynamics_name(r.hydrodynamics).to_string(),
                r.segments.to_string(),
                e3(r.dt),
                format!("{:.4}", r.period),
                e3(r.error),
                e3(r.step_error),
                g3(r.cpu),
            ]
        })
        .collect();
    md.push_str(&table(
        &[
            "hydrodynamics",
            "N",
            "time step (s)",
            "period (s)",
            "error vs Jeffery + Cox",
            "time-step error",
            "CPU (s)",
        ],
        &rows,
    ));
    md.push_str(&format!(
        "\nSpringy fibre (as in (b)): the shape after the fixed strain at the automatic step of \
         each N, against N = {} of the same option. With `segments` the shape converges \
         slowly or not at all (the drag per length changes with N); with `slender_body` the \
         drag per length is the same for every N and the error is the discretisation of the \
         bending alone.\n\n",
        d.shape_reference_n
    ));
    let rows: Vec<Vec<String>> = d
        .shapes
        .iter()
        .map(|r| {
            vec![
                hydrodynamics_name(r.hydrodynamics).to_string(),
                r.segments.to_string(),
                e3(r.dt),
                e3(r.error),
                g3(r.cpu),
            ]
        })
        .collect();
    md.push_str(&table(
        &[
            "hydrodynamics",
            "N",
            "time step (s)",
            &format!("RMS error / L vs N = {}", d.shape_reference_n),
            "CPU (s)",
        ],
        &rows,
    ));
    let mut plot = Plot::new(
        "Error against the physical reference vs CPU time",
        "CPU time (s)",
        "relative error",
        true,
        true,
    );
    for h in OPTIONS {
        let name = hydrodynamics_name(h);
        let periods: Vec<&PeriodRow> = d.periods.iter().filter(|r| r.hydrodynamics == h).collect();
        let series = [
            (
                "period vs Jeffery + Cox",
                periods.iter().map(|r| (r.cpu, r.error)).collect::<Vec<_>>(),
                Style::LineMarkers,
            ),
            (
                "period time-step error",
                periods.iter().map(|r| (r.cpu, r.step_error)).collect(),
                Style::Markers,
            ),
            (
                "shape vs finest N",
                d.shapes
                    .iter()
                    .filter(|r| r.hydrodynamics == h)
                    .map(|r| (r.cpu, r.error))
                    .collect(),
                Style::LineMarkers,
            ),
        ];
        for (what, points, style) in series {
            plot.add(Series::new(&format!("{name}: {what}"), points, style));
        }
    }
    md.push_str("\n![model error against CPU time](error-vs-runtime-hydrodynamics.svg)\n\n");
    (
        md,
        vec![("error-vs-runtime-hydrodynamics.svg".into(), plot.render())],
    )
}
