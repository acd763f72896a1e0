//! The markdown and the plots of report `stability`, from the sweeps' data.

use super::sweeps::*;
use crate::svg::{Plot, Series, Style};
use crate::util::*;
use fiberfoam_core::Bending;

/// One cell of the main table: whether every automatic run of a case passed, with the most
/// sub-steps per step and the largest length error.
fn runs_summary(runs: &[AutoRun]) -> String {
    let all_ok = runs.iter().all(|a| a.ok && a.finite);
    let max_sub = runs.iter().map(|a| a.substeps).max().unwrap_or(0);
    let len_err = runs.iter().map(|a| a.length_error).fold(0.0, f64::max);
    format!(
        "{} ({} runs, max {} sub-steps, length error {})",
        if all_ok { "all pass" } else { "FAIL" },
        runs.len(),
        max_sub,
        e3(len_err)
    )
}

/// The table of automatic runs, one row per (case label, run).
fn runs_table<'a>(runs: impl Iterator<Item = (String, &'a AutoRun)>) -> String {
    let rows: Vec<Vec<String>> = runs
        .map(|(case, a)| {
            vec![
                case,
                a.label.clone(),
                e3(a.dt),
                a.steps.to_string(),
                a.substeps.to_string(),
                if a.ok && a.finite {
                    "ok".to_string()
                } else {
                    a.error.clone()
                },
                e3(a.length_error),
                e3(a.max_bend),
                g3(a.growth_times_substep),
            ]
        })
        .collect();
    table(
        &[
            "case",
            "requested step",
            "dt (s)",
            "steps",
            "sub-steps per step",
            "result",
            "max length error",
            "final max bend (rad)",
            "compression growth x shortest sub-step",
        ],
        &rows,
    )
}

pub fn render(d: &Data, info: &RunInfo) -> Vec<(String, String)> {
    let mut md = info.header(
        "Stability: derived limits against measured ones",
        "stability",
    );
    md.push_str(&format!(
        "Each case is one parameter changed from the base case: N = {BASE_SEGMENTS} segments \
         of l/d = {BASE_ASPECT}, d = {} um, E = {BASE_YOUNG:.0e} Pa, fibre density 1380 kg/m3, \
         water (eta = 1e-3 Pa s, rho = 1000 kg/m3), inertia on. Every segment starts turned by \
         a seeded random rotation (components uniform in +-{PERTURBATION:e} rad, seed {SEED}), \
         which excites every bending and twisting mode.\n\n\
         - **Automatic sub-stepping on** (the default): requested steps of {:?} x the binding \
         limit and {:?} x the paper's Eq. 32 scale m/(eta l) (`inertial_relaxation`), in simple \
         shear (gamma_dot = {SHEAR} 1/s, fibre at -45 degrees, in the compressional \
         quadrant), with explicit bending (the paper's scheme, whose limits the bisections \
         measure) and with implicit bending (the core's default, no bending limit) at the same \
         requested steps. A run passes when every step succeeds and every state after every \
         step is finite.\n\
         - **Sub-stepping off**: the largest stable step, by geometric bisection to {:.0} %: a \
         step size is stable when {} steps from the perturbed state in still fluid all succeed \
         (an instability must come back as `Error::Unstable` or `Error::NonFinite`; every state \
         after every successful step is checked for NaN). Three treatments of twisting: the \
         core's default (twisting torque implicit in the axial spin: no twisting limit, the \
         bending limit binds), the paper's explicit torque (`implicit_twisting = false`: the \
         binding limit is min(bending, twisting)), and twisting off. Each is compared with the \
         derived binding limit `Cloud::time_step_limits(..).binding()` of its own \
         configuration. The derivation (stability.rs, `compute_limits`) bounds the zig-zag mode \
         of a uniform chain by Gershgorin, so measured/predicted should be about 1, or a little \
         above where the chain's ends make the true stiffest mode softer than the bound.\n\
         - **Re_s sweep**: the fibre is held by its middle segment (clamped) across a uniform \
         flow U = {CROSS_FLOW:e} m/s, inertial drag on, E = {RE_YOUNG:.0e} Pa; Re_s = rho d U / \
         eta is set through the fluid density (not a physical fluid; it makes only the \
         inertial drag change along the sweep), both for the bisection and the automatic runs.\n\n",
        DIAMETER * 1e6,
        BINDING_FACTORS,
        RELAXATION_FACTORS,
        100.0 * d.tolerance,
        d.steps,
    ));
    // Main table.
    let mut rows = Vec::new();
    for r in &d.results {
        rows.push(vec![
            r.case.group.to_string(),
            r.case.label(),
            if r.case.reynolds.is_some() {
                "-".to_string()
            } else {
                e3(elastoviscous_number(&r.case))
            },
            e3(r.limits.bending),
            e3(r.explicit_limits.twisting),
            e3(r.limits.inertial_relaxation),
            e3(r.twist_on.measured()),
            g3(r.twist_on.ratio()),
            e3(r.twist_explicit.measured()),
            g3(r.twist_explicit.ratio()),
            e3(r.twist_off.measured()),
            g3(r.twist_off.ratio()),
            r.twist_on.error_kind.clone(),
            runs_summary(&r.auto),
            runs_summary(&r.auto_implicit),
            r.bisections()
                .iter()
                .map(|b| b.nan_after_ok)
                .sum::<usize>()
                .to_string(),
        ]);
    }
    md.push_str("## Results\n\n");
    md.push_str(&table(
        &[
            "sweep",
            "case",
            "mu_bar in the shear",
            "bending limit (s)",
            "explicit twisting limit (s)",
            "Eq. 32 (s)",
            "measured, default twisting (s)",
            "measured / bending",
            "measured, explicit twisting (s)",
            "measured / min(bending, twisting)",
            "measured, twisting off (s)",
            "measured / bending",
            "reported as",
            "automatic sub-stepping, explicit bending",
            "automatic sub-stepping, implicit bending",
            "NaN after Ok",
        ],
        &rows,
    ));
    let count = |bending: Bending| -> (usize, usize) {
        let all = d.results.iter().flat_map(|r| r.runs(bending));
        let failed = all.clone().filter(|a| !(a.ok && a.finite)).count();
        (failed, all.count())
    };
    let (n_fail, n_auto) = count(Bending::Explicit);
    let (n_fail_implicit, n_auto_implicit) = count(Bending::Implicit);
    let nan: usize = d
        .results
        .iter()
        .flat_map(|r| r.bisections().into_iter().map(|b| b.nan_after_ok))
        .sum();
    let viscous: Vec<f64> = d
        .results
        .iter()
        .filter(|r| r.case.is_viscous())
        .flat_map(|r| r.bisections().into_iter().map(|b| b.ratio()))
        .collect();
    let (rmin, rmax) = viscous
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
    md.push_str(&format!(
        "\n**Summary.** Automatic sub-stepping: {} of {n_auto} runs with explicit bending and \
         {n_fail_implicit} of {n_auto_implicit} with implicit bending (the same requested steps) \
         failed or blew up. Without sub-stepping every instability was reported as an error; non-finite states \
         after a successful step: {nan}. Measured/predicted largest stable step, over the \
         cases with Re_s < 1 (all three twisting treatments): {} to {} (band asserted by the tests: \
         {:?}).\n\n",
        n_fail,
        g3(rmin),
        g3(rmax),
        RATIO_BAND
    ));
    // Failures in detail.
    let fails: Vec<Vec<String>> = d
        .results
        .iter()
        .flat_map(|r| {
            let explicit = r.auto.iter().map(|a| ("explicit", a));
            let implicit = r.auto_implicit.iter().map(|a| ("implicit", a));
            explicit
                .chain(implicit)
                .filter(|(_, a)| !(a.ok && a.finite))
                .map(move |(bending, a)| {
                    vec![
                        r.case.label(),
                        bending.to_string(),
                        a.label.clone(),
                        a.error.clone(),
                        e3(a.max_bend),
                        g3(a.growth_times_substep),
                    ]
                })
        })
        .collect();
    if !fails.is_empty() {
        md.push_str("Failed automatic runs:\n\n");
        md.push_str(&table(
            &[
                "case",
                "bending",
                "requested step",
                "error",
                "largest bend of the last good state (rad)",
                "compression growth x sub-step",
            ],
            &fails,
        ));
        md.push_str(
            "\nEvery failure came back as an error (the state before the step kept), none as a \
             NaN. All are the very flexible fibre with 1 cm segments of 10 um (l/d = 1000, a \
             20 cm thread in water) after a long run in shear: it coils (column 'largest bend'; \
             0 where the first requested step already failed), and the derived limits, worked out for small \
             deflections of a straight chain, no longer bound the stiffest mode of the coil. \
             The last column is the growth rate of the fastest compression-driven bending mode \
             of the straight fibre times the sub-step taken (`compression_growth_rate` in \
             `rust-core/reports/src/stability.rs`): it stays near 1 because of the core's \
             flow-strain limit |L| h <= 0.1; it is not what fails. What is missing in the core: \
             a sub-step limit for a strongly deformed chain (or a retry after `Unstable` with \
             a shorter sub-step). The tests require every automatic run to pass up to \
             mu_bar = 1e6 in the shear (column 'mu_bar in the shear'; Becker & Shelley's first \
             buckling is at 306), and beyond it every failure to be a reported error.\n",
        );
        md.push('\n');
    }
    // Automatic runs in detail.
    for (scheme, bending) in [
        ("explicit", Bending::Explicit),
        ("implicit", Bending::Implicit),
    ] {
        md.push_str(&format!(
            "### Automatic sub-stepping, every run, {scheme} bending\n\n"
        ));
        md.push_str(&runs_table(d.results.iter().flat_map(|r| {
            r.runs(bending).iter().map(move |a| (r.case.label(), a))
        })));
        md.push('\n');
    }
    // Ratio plot per sweep.
    let mut svgs = Vec::new();
    for (group, x_label) in [
        ("E", "Young's modulus E (Pa)"),
        ("l/d", "segment aspect ratio l/d"),
        ("N", "segments N"),
        ("Re_s", "segment Reynolds number Re_s"),
    ] {
        let sel: Vec<&CaseResult> = d.results.iter().filter(|r| r.case.group == group).collect();
        let x = |r: &CaseResult| match group {
            "E" => r.case.young,
            "l/d" => r.case.aspect,
            "N" => r.case.segments as f64,
            _ => r.case.reynolds.unwrap_or(f64::NAN),
        };
        let mut plot = Plot::new(
            &format!("Largest stable step / derived limit ({group} sweep)"),
            x_label,
            "measured / predicted",
            true,
            true,
        );
        plot.add(Series::new(
            "default twisting / bending",
            sel.iter().map(|r| (x(r), r.twist_on.ratio())).collect(),
            Style::LineMarkers,
        ));
        plot.add(Series::new(
            "explicit twisting / binding",
            sel.iter()
                .map(|r| (x(r), r.twist_explicit.ratio()))
                .collect(),
            Style::LineMarkers,
        ));
        plot.add(Series::new(
            "twisting off / bending",
            sel.iter().map(|r| (x(r), r.twist_off.ratio())).collect(),
            Style::LineMarkers,
        ));
        plot.h_lines.push((1.0, "derived limit".into()));
        let file = format!(
            "stability-ratio-{}.svg",
            match group {
                "l/d" => "aspect",
                "Re_s" => "reynolds",
                g => g,
            }
        );
        md.push_str(&format!("\n![{group} sweep]({file})\n"));
        svgs.push((file, plot.render()));
    }
    // N^4.
    md.push_str(
        "\n## Step count against N at fixed stiffness\n\n\
         The paper's springy fibre (L = 2.42 mm, d = 7.8 um, E = 2 GPa, eta = 1 Pa s, twisting \
         off) cut into N segments. The bending limit is zeta / k_eff with zeta = pi eta l^3 Y^C \
         and k = E I / l: it falls as l^4 (times the slow change of Y^C with l/d), so the \
         explicit bending needs N^4 sub-steps per simulated second, and N^5 segment-steps. \
         Sub-steps per second: counted by the automatic sub-stepping in one requested step \
         of 0.01 s in shear (4.45 1/s). Measured stable step: bisection without sub-stepping \
         as above. The last two columns take the same step with implicit bending (the core's \
         default, `bending = \"implicit\"`), which has no bending limit: its sub-steps are set \
         by the flow strain |L| h <= 0.1 and do not grow with N.\n\n",
    );
    let drift = slope(
        &d.scaling
            .iter()
            .map(|r| {
                let n = r.segments as f64;
                (n.ln(), (r.limit * n.powi(4)).ln())
            })
            .collect::<Vec<_>>(),
    );
    let srows: Vec<Vec<String>> = d
        .scaling
        .iter()
        .map(|r| {
            vec![
                r.segments.to_string(),
                e3(r.limit),
                e3(r.limit * (r.segments as f64).powi(4)),
                e3(r.measured_step),
                g3(r.measured_step / r.limit),
                e3(r.substeps_per_second),
                e3(r.cpu_per_second),
                e3(r.implicit_substeps_per_second),
                e3(r.implicit_cpu_per_second),
            ]
        })
        .collect();
    md.push_str(&table(
        &[
            "N",
            "bending limit (s)",
            "limit x N^4 (s)",
            "measured stable step (s)",
            "measured / limit",
            "sub-steps per simulated s",
            "CPU s per simulated s",
            "implicit bending: sub-steps per simulated s",
            "implicit bending: CPU s per simulated s",
        ],
        &srows,
    ));
    md.push_str(&format!(
        "\nLog-log slopes against N: sub-steps per simulated second {:.2}, measured stable step \
         {:.2}, CPU time per simulated second {:.2}. Expected: 4 for the steps and 5 for the \
         CPU time (N^4 steps of O(N) cost), less the drift of limit x N^4 (slope {:.2}, from \
         Y^C growing as the segments get shorter), i.e. {:.2} and {:.2}.\n",
        d.slope_substeps,
        d.slope_measured,
        d.slope_cpu,
        drift,
        4.0 - drift,
        5.0 - drift
    ));
    let mut plot = Plot::new(
        "Sub-steps per simulated second vs N (fixed fibre)",
        "segments N",
        "sub-steps per simulated second",
        true,
        true,
    );
    plot.add(Series::new(
        "automatic sub-stepping",
        d.scaling
            .iter()
            .map(|r| (r.segments as f64, r.substeps_per_second))
            .collect(),
        Style::LineMarkers,
    ));
    plot.add(Series::new(
        "implicit bending",
        d.scaling
            .iter()
            .map(|r| (r.segments as f64, r.implicit_substeps_per_second))
            .collect(),
        Style::LineMarkers,
    ));
    plot.add(Series::new(
        "1 / measured stable step",
        d.scaling
            .iter()
            .map(|r| (r.segments as f64, 1.0 / r.measured_step))
            .collect(),
        Style::LineMarkers,
    ));
    if let Some(first) = d.scaling.first() {
        let n0 = first.segments as f64;
        plot.add(Series::new(
            "N^4",
            d.scaling
                .iter()
                .map(|r| {
                    (
                        r.segments as f64,
                        first.substeps_per_second * (r.segments as f64 / n0).powi(4),
                    )
                })
                .collect(),
            Style::Dashed,
        ));
    }
    md.push_str("\n![steps against N](stability-n4.svg)\n");
    svgs.push(("stability-n4.svg".into(), plot.render()));
    let mut out = vec![("stability.md".to_string(), md)];
    out.extend(svgs);
    out
}
