//! Report `mode-damping`: what each bending scheme does to every bending mode of a fibre in one
//! sub-step of the flow's size. Where implicit bending loses accuracy, measured mode by mode.
//!
//! Each case is a straight free fibre in fluid at rest (the paper's segment drag, inertia and
//! twisting off: the linear model of `fiberfoam_reference::free_bending_modes`, exact for this
//! chain). It is bent along one bending mode at a time and advanced by one requested step h,
//! the sub-step the flow strain allows the case's shear (what implicit bending takes in the
//! tutorials). The amplitude factor over the step is measured for each scheme and compared with
//! the exact `exp(-rate h)` and with the scheme's own amplification: backward Euler
//! `1/(1 + z)` (implicit, Euler), `R(z) = 2/(1 + z/2)^2 - 1/(1 + z)` (implicit, extrapolated),
//! `(1 - z/n)^n` over the explicit scheme's n automatic sub-steps, with `z = rate h`.

use crate::cases::{flow_step, DIAMETER, RIGID_LENGTH, RIGID_SHEAR, SPRINGY_LENGTH, SPRINGY_SHEAR};
use crate::svg::{Plot, Series, Style};
use crate::util::*;
use fiberfoam_core::{AnalyticFlow, Bending, CloudParams, Error, FiberSpec, TimeIntegration, Vec3};
use fiberfoam_reference::{free_bending_modes, BendingMode};

/// The largest joint angle of the bent fibre, rad: small enough for the linear model (its
/// nonlinear terms are of order PEAK^2 relative), large enough to stay far above round-off.
pub const PEAK: f64 = 1e-4;

/// Amplitude factors below this are reported as fully damped: the measurement's floor is the
/// round-off of the joint angles (about 1e-16 / PEAK).
pub const FLOOR: f64 = 1e-10;

/// The three ways one step can be taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    ImplicitEuler,
    ImplicitExtrapolated,
    /// The paper's scheme, sub-stepped to its stability limit.
    Explicit,
}

impl Scheme {
    pub const ALL: [Scheme; 3] = [
        Scheme::ImplicitEuler,
        Scheme::ImplicitExtrapolated,
        Scheme::Explicit,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Scheme::ImplicitEuler => "implicit, Euler",
            Scheme::ImplicitExtrapolated => "implicit, extrapolated",
            Scheme::Explicit => "explicit",
        }
    }

    fn params(self) -> CloudParams {
        let mut p = CloudParams::paper();
        p.fluid.viscosity = 1.0;
        p.physics.inertia = false;
        p.physics.twisting = false;
        p.physics.bending = match self {
            Scheme::Explicit => Bending::Explicit,
            _ => Bending::Implicit,
        };
        p.substepping.time_integration = match self {
            Scheme::ImplicitExtrapolated => TimeIntegration::Extrapolated,
            _ => TimeIntegration::Euler,
        };
        p
    }

    /// The scheme's amplification of a mode of rate `rate` over a step `h` in `substeps`.
    pub fn amplification(self, rate: f64, h: f64, substeps: u32) -> f64 {
        let z = rate * h;
        match self {
            Scheme::ImplicitEuler => 1.0 / (1.0 + z),
            Scheme::ImplicitExtrapolated => 2.0 / (1.0 + 0.5 * z).powi(2) - 1.0 / (1.0 + z),
            Scheme::Explicit => {
                let n = f64::from(substeps.max(1));
                (1.0 - z / n).powf(n)
            }
        }
    }
}

/// One fibre and its step.
#[derive(Clone, Debug)]
pub struct Case {
    pub label: String,
    pub segments: usize,
    pub length: f64,
    pub shear_rate: f64,
    /// The requested step: the flow-strain sub-step of the shear, s.
    pub step: f64,
}

/// One scheme's step of one mode.
#[derive(Clone, Copy, Debug)]
pub struct Measured {
    /// Amplitude after the step / before.
    pub factor: f64,
    /// The scheme's amplification for the mode (see [`Scheme::amplification`]).
    pub predicted: f64,
    pub substeps: u32,
}

impl Measured {
    /// The decay rate over the step / the exact rate (NaN where the mode is damped below
    /// [`FLOOR`], where the ratio is round-off).
    pub fn rate_ratio(&self, rate: f64, h: f64) -> f64 {
        if self.factor.abs() < FLOOR {
            f64::NAN
        } else {
            -self.factor.abs().ln() / (rate * h)
        }
    }
}

#[derive(Clone, Debug)]
pub struct ModeRow {
    /// 1 = the slowest bending mode.
    pub index: usize,
    pub rate: f64,
    /// Per scheme, in the order of [`Scheme::ALL`].
    pub measured: [Measured; 3],
}

#[derive(Clone, Debug)]
pub struct CaseResult {
    pub case: Case,
    /// The explicit scheme's bending limit for this fibre, s.
    pub explicit_limit: f64,
    pub modes: Vec<ModeRow>,
}

#[derive(Clone, Debug)]
pub struct Data {
    pub quick: bool,
    pub results: Vec<CaseResult>,
}

pub fn cases(quick: bool) -> Vec<Case> {
    let rigid_step = {
        // The tutorial's step of 0.05 s in as many equal sub-steps as the flow strain needs.
        let dt = 0.05;
        dt / (dt / flow_step(RIGID_SHEAR)).ceil()
    };
    let mut out = vec![Case {
        label: "the paper's rigid fibre (the default tutorial)".into(),
        segments: 10,
        length: RIGID_LENGTH,
        shear_rate: RIGID_SHEAR,
        step: rigid_step,
    }];
    let springy: &[usize] = if quick { &[10] } else { &[20, 40] };
    for &n in springy {
        out.push(Case {
            label: format!("the paper's springy fibre, N = {n}"),
            segments: n,
            length: SPRINGY_LENGTH,
            shear_rate: SPRINGY_SHEAR,
            step: flow_step(SPRINGY_SHEAR),
        });
    }
    out
}

fn spec(case: &Case) -> FiberSpec {
    let mut spec = FiberSpec::straight(case.segments, case.length, DIAMETER);
    spec.direction = Vec3::x();
    spec.bend_plane_normal = Some(Vec3::z());
    spec
}

fn measure(case: &Case, mode: &BendingMode, scheme: Scheme) -> Result<Measured, Error> {
    let mut cloud = single(scheme.params(), &spec(case))?;
    mode.bend(&mut cloud, 0, PEAK)?;
    let still = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let before = mode.amplitude(&cloud, 0)?;
    let report = cloud.step(case.step, &still)?;
    let after = mode.amplitude(&cloud, 0)?;
    Ok(Measured {
        factor: after / before,
        predicted: scheme.amplification(mode.rate, case.step, report.max_substeps),
        substeps: report.max_substeps,
    })
}

pub fn run(quick: bool) -> Result<Data, Error> {
    let mut results = Vec::new();
    for case in cases(quick) {
        eprintln!("  mode-damping: {}", case.label);
        let s = spec(&case);
        let modes = free_bending_modes(
            case.segments,
            case.length / case.segments as f64,
            DIAMETER,
            Scheme::Explicit.params().fluid.viscosity,
            s.youngs_modulus,
        )?;
        let explicit_limit = single(Scheme::Explicit.params(), &s)?
            .time_step_limits(0)?
            .bending;
        let mut rows = Vec::new();
        for (k, mode) in modes.iter().enumerate() {
            let m = |scheme| measure(&case, mode, scheme);
            rows.push(ModeRow {
                index: k + 1,
                rate: mode.rate,
                measured: [
                    m(Scheme::ImplicitEuler)?,
                    m(Scheme::ImplicitExtrapolated)?,
                    m(Scheme::Explicit)?,
                ],
            });
        }
        results.push(CaseResult {
            case,
            explicit_limit,
            modes: rows,
        });
    }
    Ok(Data { quick, results })
}

/// Modes resolved by a scheme: decay rate within `tol` of the exact one.
pub fn resolved(r: &CaseResult, scheme: usize, tol: f64) -> usize {
    r.modes
        .iter()
        .take_while(|m| (m.measured[scheme].rate_ratio(m.rate, r.case.step) - 1.0).abs() <= tol)
        .count()
}

fn factor_cell(f: f64) -> String {
    if f.abs() < FLOOR {
        format!("< {FLOOR:.0e}")
    } else {
        e3(f)
    }
}

fn ratio_cell(x: f64) -> String {
    if x.is_nan() {
        "-".into()
    } else {
        format!("{x:.4}")
    }
}

pub fn render(d: &Data, info: &RunInfo) -> Vec<(String, String)> {
    let mut md = info.header(
        "Mode damping: every bending mode through one sub-step of the flow's size",
        "mode-damping",
    );
    md.push_str(&format!(
        "Where implicit bending loses accuracy, mode by mode. A straight free fibre in fluid at \
         rest (the paper's segment drag, eta = 1 Pa s, inertia and twisting off) is bent along \
         one of its bending modes (largest joint angle {PEAK:e} rad) and advanced by one \
         requested step h: the sub-step the flow strain allows in the case's shear (|L| h <= \
         0.1), which is what implicit bending takes in the tutorials. The modes and their \
         exact decay rates are those of the linear chain (`fiberfoam_reference::free_bending_modes`, \
         `rust-core/reference/src/bending_modes.rs`); the amplitude after the step is the bent \
         shape projected on the mode.\n\n\
         Columns: the factor by which the mode's amplitude falls in the step, exact \
         exp(-rate h) and measured per scheme, and the measured decay rate over the exact one \
         (1 = the mode relaxes at its physical rate; below 1 it relaxes too slowly). Implicit \
         Euler is backward Euler for every mode, 1/(1 + rate h); the extrapolated step has \
         R = 2/(1 + z/2)^2 - 1/(1 + z), z = rate h, negative for stiff modes (they decay with \
         alternating sign); the explicit scheme takes its n automatic sub-steps, (1 - z/n)^n. \
         Factors below {FLOOR:.0e} are round-off (the mode is gone, as it is in the exact \
         motion).\n\n\
         What a mode relaxing too slowly means for a fibre in flow depends on how much the \
         flow excites it: a fibre that barely bends in its orbit (the rigid fibre) keeps its \
         orbit (its period against the explicit scheme's: `tests/implicit_bending.rs`), while \
         for a bending fibre the error in its shape is measured in \
         [error-vs-runtime.md](error-vs-runtime.md).\n\n"
    ));
    let mut svgs = Vec::new();
    for (ci, r) in d.results.iter().enumerate() {
        let h = r.case.step;
        md.push_str(&format!(
            "## {}\n\n{} segments, L = {} mm, d = {} um, E = {:.0e} Pa; shear {} 1/s, h = {} s \
             (the explicit bending limit {} s: {} explicit sub-steps).\n\n",
            r.case.label,
            r.case.segments,
            r.case.length * 1e3,
            DIAMETER * 1e6,
            spec(&r.case).youngs_modulus,
            r.case.shear_rate,
            g3(h),
            e3(r.explicit_limit),
            r.modes.first().map_or(0, |m| m.measured[2].substeps),
        ));
        let rows: Vec<Vec<String>> = r
            .modes
            .iter()
            .map(|m| {
                let mut row = vec![
                    m.index.to_string(),
                    e3(m.rate),
                    e3(m.rate * h),
                    factor_cell((-m.rate * h).exp()),
                ];
                for s in &m.measured {
                    row.push(factor_cell(s.factor));
                    row.push(ratio_cell(s.rate_ratio(m.rate, h)));
                }
                row
            })
            .collect();
        md.push_str(&table(
            &[
                "mode",
                "rate (1/s)",
                "rate h",
                "exact factor",
                "implicit, Euler: factor",
                "rate / exact",
                "implicit, extrapolated: factor",
                "rate / exact",
                "explicit: factor",
                "rate / exact",
            ],
            &rows,
        ));
        let agree = |s: usize| {
            r.modes
                .iter()
                .map(|m| {
                    let x = &m.measured[s];
                    (x.factor - x.predicted).abs()
                })
                .fold(0.0, f64::max)
        };
        let last = r.modes.last().expect("a fibre of two segments or more");
        md.push_str(&format!(
            "\nModes within 1 % of their exact decay rate: {} of {} with implicit Euler, {} with \
             the extrapolated step, {} with explicit bending. The stiffest mode (rate h = {}) \
             relaxes at {} of its rate with implicit Euler: it is damped, not resolved. Every \
             measured factor is the scheme's amplification to {} (Euler), {} (extrapolated), {} \
             (explicit), absolute.\n\n",
            resolved(r, 0, 0.01),
            r.modes.len(),
            resolved(r, 1, 0.01),
            resolved(r, 2, 0.01),
            e3(last.rate * h),
            e3(last.measured[0].rate_ratio(last.rate, h)),
            e3(agree(0)),
            e3(agree(1)),
            e3(agree(2)),
        ));
        let mut plot = Plot::new(
            &format!("Decay rate / exact, {}", r.case.label),
            "rate h",
            "measured decay rate / exact",
            true,
            true,
        );
        for (idx, s) in Scheme::ALL.iter().enumerate() {
            let pts: Vec<(f64, f64)> = r
                .modes
                .iter()
                .map(|m| (m.rate * h, m.measured[idx].rate_ratio(m.rate, h)))
                .filter(|p| p.1.is_finite() && p.1 > 0.0)
                .collect();
            plot.add(Series::new(s.name(), pts, Style::LineMarkers));
        }
        let file = format!("mode-damping-{}.svg", ci + 1);
        md.push_str(&format!("![{}]({file})\n\n", r.case.label));
        svgs.push((file, plot.render()));
    }
    let mut files = vec![("mode-damping.md".to_string(), md)];
    files.extend(svgs);
    files
}
