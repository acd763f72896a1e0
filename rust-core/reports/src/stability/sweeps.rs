//! The sweeps of report `stability` (see `mod.rs`) and what they measured.

use crate::util::*;
use fiberfoam_core::{
    AnalyticFlow, Bending, CloudParams, Constraint, Error, FiberSpec, InertialDrag, TimeStepLimits,
    Vec3,
};

/// One point of the sweeps.
#[derive(Clone, Debug)]
pub struct Case {
    /// Which sweep: "E", "l/d", "N", "Re_s".
    pub group: &'static str,
    pub segments: usize,
    /// Segment aspect ratio l/d.
    pub aspect: f64,
    pub young: f64,
    /// Segment Reynolds number of the cross flow (inertial drag on), for the Re_s sweep.
    pub reynolds: Option<f64>,
}

/// Base case: N = 20 segments of l/d = 20, d = 10 um, E = 1 GPa, in water.
pub const BASE_SEGMENTS: usize = 20;
pub const BASE_ASPECT: f64 = 20.0;
pub const BASE_YOUNG: f64 = 1e9;
pub const DIAMETER: f64 = 1e-5;
pub const WATER_VISCOSITY: f64 = 1e-3;
/// Shear rate of the automatic sub-stepping runs, 1/s.
pub const SHEAR: f64 = 10.0;
/// Re_s sweep: cross-flow speed, m/s, and stiffness (stiff enough that the drag bends the
/// fibre by about a percent of its length even at Re_s = 1e4).
pub const CROSS_FLOW: f64 = 1e-4;
pub const RE_YOUNG: f64 = 1e11;
/// Amplitude of the seeded random rotation of every segment, rad.
pub const PERTURBATION: f64 = 1e-3;
pub const SEED: u64 = 2013;

impl Case {
    fn base(group: &'static str) -> Case {
        Case {
            group,
            segments: BASE_SEGMENTS,
            aspect: BASE_ASPECT,
            young: BASE_YOUNG,
            reynolds: None,
        }
    }

    pub fn label(&self) -> String {
        match self.group {
            "E" => format!("E = {:.0e} Pa", self.young),
            "l/d" => format!("l/d = {}", self.aspect),
            "N" => format!("N = {}", self.segments),
            _ => format!("Re_s = {:.0e}", self.reynolds.unwrap_or(0.0)),
        }
    }

    /// Parameters, fibre, the flow of the bisection and the flow of the automatic runs.
    pub fn scene(&self, twist: Twist) -> (CloudParams, FiberSpec, AnalyticFlow, AnalyticFlow) {
        let mut p = CloudParams::paper();
        p.fluid.viscosity = WATER_VISCOSITY;
        p.fluid.density = 1000.0;
        p.physics.twisting = twist != Twist::Off;
        p.physics.implicit_twisting = twist == Twist::Implicit;
        let n = self.segments;
        let mut spec = FiberSpec::straight(n, self.aspect * DIAMETER * n as f64, DIAMETER);
        spec.youngs_modulus = self.young;
        match self.reynolds {
            Some(re) => {
                // Re_s = rho d U / eta, set through the fluid density at a fixed slow cross
                // flow: the inertial drag sees Re_s, the viscous drag and the fibre do not
                // change along the sweep.
                p.fluid.density = re * WATER_VISCOSITY / (DIAMETER * CROSS_FLOW);
                p.physics.inertial_drag = InertialDrag::On;
                spec.direction = Vec3::y();
                spec.constraint = Constraint::Clamped { segment: n / 2 };
                let flow = AnalyticFlow::Uniform {
                    velocity: Vec3::new(CROSS_FLOW, 0.0, 0.0),
                };
                (p, spec, flow, flow)
            }
            None => {
                spec.direction = Vec3::new(1.0, -1.0, 0.0);
                (
                    p,
                    spec,
                    AnalyticFlow::Uniform {
                        velocity: Vec3::zeros(),
                    },
                    AnalyticFlow::Shear { shear_rate: SHEAR },
                )
            }
        }
    }
}

/// How the twisting torque is treated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Twist {
    Off,
    /// The core's default: implicit in the segments' axial spin (no time-step limit).
    Implicit,
    /// The paper's explicit torque, with its own limit.
    Explicit,
}

/// The sweeps (one parameter at a time around the base case).
pub fn cases(quick: bool) -> Vec<Case> {
    let mut out = Vec::new();
    let youngs: &[f64] = if quick {
        &[1e5, 1e9, 1e12]
    } else {
        &[1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12]
    };
    for &e in youngs {
        out.push(Case {
            young: e,
            ..Case::base("E")
        });
    }
    let aspects: &[f64] = if quick {
        &[3.0, 1000.0]
    } else {
        &[3.0, 5.0, 10.0, 30.0, 100.0, 300.0, 1000.0]
    };
    for &a in aspects {
        out.push(Case {
            aspect: a,
            ..Case::base("l/d")
        });
    }
    let ns: &[usize] = if quick {
        &[2, 3, 200]
    } else {
        &[2, 3, 5, 10, 50, 100, 200, 400]
    };
    for &n in ns {
        out.push(Case {
            segments: n,
            ..Case::base("N")
        });
    }
    let res: &[f64] = if quick {
        &[1e-4, 1.0, 1e4]
    } else {
        &[1e-4, 1e-2, 1.0, 1e2, 1e4]
    };
    for &re in res {
        out.push(Case {
            reynolds: Some(re),
            young: RE_YOUNG,
            ..Case::base("Re_s")
        });
    }
    out
}

/// Result of a bisection for the largest stable step without sub-stepping.
#[derive(Clone, Debug)]
pub struct Bisection {
    /// The derived limit it is compared with, s.
    pub predicted: f64,
    /// Largest step found stable and smallest found unstable, s. `unstable` is infinite when no
    /// instability was found up to the largest step tried.
    pub stable: f64,
    pub unstable: f64,
    /// The error that reported the instability at `unstable`.
    pub error_kind: String,
    /// Successful steps after which a state held a non-finite number (must be 0).
    pub nan_after_ok: usize,
    pub trials: usize,
}

impl Bisection {
    pub fn measured(&self) -> f64 {
        if self.unstable.is_finite() {
            (self.stable * self.unstable).sqrt()
        } else {
            f64::INFINITY
        }
    }
    pub fn ratio(&self) -> f64 {
        self.measured() / self.predicted
    }
}

fn error_kind(e: &Error) -> String {
    match e {
        Error::Unstable { .. } => "Unstable".into(),
        Error::NonFinite { quantity, .. } => format!("NonFinite ({quantity})"),
        Error::TooManySubsteps { .. } => "TooManySubsteps".into(),
        other => other.to_string(),
    }
}

/// Runs `steps` steps of `h` without sub-stepping from the seeded perturbation. Ok(()) if every
/// step succeeded with a finite state; the error kind otherwise. Counts successful steps that
/// left a non-finite state in `nan_after_ok`.
fn trial(
    case: &Case,
    twisting: Twist,
    h: f64,
    steps: usize,
    nan_after_ok: &mut usize,
) -> Result<(), String> {
    let (mut p, spec, flow, _) = case.scene(twisting);
    p.substepping.automatic = false;
    let mut cloud = single(p, &spec).map_err(|e| error_kind(&e))?;
    perturb_fiber(&mut cloud, 0, PERTURBATION, SEED).map_err(|e| error_kind(&e))?;
    for _ in 0..steps {
        cloud.step(h, &flow).map_err(|e| error_kind(&e))?;
        if !state_is_finite(&cloud) {
            *nan_after_ok += 1;
            return Err("non-finite state after a successful step".into());
        }
    }
    Ok(())
}

/// Bisection (geometric) for the largest stable step, to relative width `tol`.
pub fn bisect(case: &Case, twisting: Twist, predicted: f64, steps: usize, tol: f64) -> Bisection {
    let mut nan = 0;
    let mut trials = 0;
    let mut run = |h: f64, nan: &mut usize| {
        trials += 1;
        trial(case, twisting, h, steps, nan)
    };
    let mut lo = 0.05 * predicted;
    while run(lo, &mut nan).is_err() && lo > 1e-6 * predicted {
        lo *= 0.25;
    }
    let mut hi = 2.0 * predicted;
    let mut kind = loop {
        match run(hi, &mut nan) {
            Err(k) => break Some(k),
            Ok(()) => {
                lo = hi;
                if hi > 1e4 * predicted {
                    break None;
                }
                hi *= 4.0;
            }
        }
    };
    if kind.is_none() {
        return Bisection {
            predicted,
            stable: lo,
            unstable: f64::INFINITY,
            error_kind: "none".into(),
            nan_after_ok: nan,
            trials,
        };
    }
    while hi / lo > 1.0 + tol {
        let mid = (lo * hi).sqrt();
        match run(mid, &mut nan) {
            Ok(()) => lo = mid,
            Err(k) => {
                hi = mid;
                kind = Some(k);
            }
        }
    }
    Bisection {
        predicted,
        stable: lo,
        unstable: hi,
        error_kind: kind.unwrap_or_default(),
        nan_after_ok: nan,
        trials,
    }
}

/// Growth rate, 1/s, of the fastest compression-driven bending mode that the segments can
/// represent (wavenumbers pi/L .. pi/l), for the shear scene of the automatic runs (fibre at
/// -45 degrees: compression rate gamma_dot/2). Local drag per length 3 pi eta Y^A across,
/// 3 pi eta X^A along; compression T = zeta_par (gamma_dot/2) L^2/8 at the centre; growth
/// (T k^2 - E I k^4) / zeta_perp. The derived limits know nothing of this physical time scale:
/// a sub-step h with growth * h >> 1 cannot follow the crumpling, and the core reports it.
pub fn compression_growth_rate(case: &Case) -> f64 {
    if case.reynolds.is_some() {
        return 0.0; // cross flow on a clamped fibre: no compression from the flow
    }
    let l = case.aspect * DIAMETER;
    let big_l = l * case.segments as f64;
    let c = fiberfoam_core::SpheroidCoefficients::for_cylinder(case.aspect);
    let zeta_perp = 3.0 * std::f64::consts::PI * WATER_VISCOSITY * c.ya;
    let zeta_par = 3.0 * std::f64::consts::PI * WATER_VISCOSITY * c.xa;
    let t = zeta_par * 0.5 * SHEAR * big_l * big_l / 8.0;
    let ei = case.young * std::f64::consts::PI * DIAMETER.powi(4) / 64.0;
    let (k_lo, k_hi) = (std::f64::consts::PI / big_l, std::f64::consts::PI / l);
    let k = (t / (2.0 * ei)).sqrt().clamp(k_lo, k_hi);
    ((t * k * k - ei * k.powi(4)) / zeta_perp).max(0.0)
}

/// The elastoviscous number of the automatic runs' shear, `8 pi eta gamma_dot L^4 / (E I c)`,
/// `c = -ln(eps^2 e)`, eps = d / (2 L) (Becker & Shelley's, whose first buckling is at 306).
pub fn elastoviscous_number(case: &Case) -> f64 {
    let big_l = case.aspect * DIAMETER * case.segments as f64;
    let eps = DIAMETER / (2.0 * big_l);
    let c = -(eps * eps * std::f64::consts::E).ln();
    let ei = case.young * std::f64::consts::PI * DIAMETER.powi(4) / 64.0;
    8.0 * std::f64::consts::PI * WATER_VISCOSITY * SHEAR * big_l.powi(4) / (ei * c)
}

/// Up to this elastoviscous number the automatic runs must all pass (tests); above, a fibre
/// coils in the shear, and the derived limits (small deflections of a straight chain) may not
/// bound the stiffest mode of the coil.
pub const COIL_NUMBER: f64 = 1e6;

/// One run with automatic sub-stepping.
#[derive(Clone, Debug)]
pub struct AutoRun {
    /// The requested step, as a label relative to the limit it was chosen from.
    pub label: String,
    pub dt: f64,
    pub steps: usize,
    pub substeps: u32,
    pub ok: bool,
    pub error: String,
    /// Every state after every step finite.
    pub finite: bool,
    pub length_error: f64,
    /// Largest joint bend angle of the last good state, rad.
    pub max_bend: f64,
    /// [`compression_growth_rate`] times the shortest sub-step the run took.
    pub growth_times_substep: f64,
}

/// Requested steps of the automatic runs: multiples of the binding limit and of Eq. 32.
pub const BINDING_FACTORS: [f64; 5] = [1e-2, 0.5, 2.0, 10.0, 1e3];
pub const RELAXATION_FACTORS: [f64; 3] = [1e-2, 1.0, 1e2];

fn auto_run(case: &Case, label: String, dt: f64, bending: Bending, budget: f64) -> AutoRun {
    let (mut p, spec, _, flow) = case.scene(Twist::Implicit);
    p.physics.bending = bending;
    let mut out = AutoRun {
        label,
        dt,
        steps: 0,
        substeps: 0,
        ok: false,
        error: String::new(),
        finite: true,
        length_error: 0.0,
        max_bend: 0.0,
        growth_times_substep: f64::NAN,
    };
    let mut cloud = match single(p, &spec) {
        Ok(c) => c,
        Err(e) => {
            out.error = e.to_string();
            return out;
        }
    };
    if let Err(e) = perturb_fiber(&mut cloud, 0, PERTURBATION, SEED) {
        out.error = e.to_string();
        return out;
    }
    let limit = cloud
        .time_step_limits(0)
        .map(|l| l.binding())
        .unwrap_or(f64::NAN);
    // Sub-steps per step, to keep the run within the budget: the stability limit's, or with
    // none (implicit bending) the flow strain's.
    let substep = if limit.is_finite() {
        p.substepping.safety * limit
    } else {
        p.substepping.max_strain_per_substep / flow.as_linear().1.norm()
    };
    let per_step = (dt / substep).ceil().max(1.0);
    let growth = compression_growth_rate(case);
    let steps = (budget / (per_step * case.segments as f64)).clamp(3.0, 100.0) as usize;
    out.steps = steps;
    for _ in 0..steps {
        match cloud.step(dt, &flow) {
            Ok(r) => {
                out.substeps = out.substeps.max(r.max_substeps);
                if !state_is_finite(&cloud) {
                    out.finite = false;
                    out.error = "non-finite state after a successful step".into();
                    return out;
                }
                if let Ok(d) = cloud.diagnostics(0) {
                    out.length_error = out.length_error.max(d.length_error);
                    out.max_bend = d.max_bend_angle;
                }
                out.growth_times_substep = growth * dt / f64::from(out.substeps.max(1));
            }
            Err(e) => {
                out.error = error_kind(&e);
                return out;
            }
        }
    }
    out.ok = true;
    out
}

impl Case {
    /// Whether the drag is viscous (Re_s < 1): the derived limits leave the inertial drag out.
    pub fn is_viscous(&self) -> bool {
        self.reynolds.is_none_or(|re| re < 1.0)
    }
}

impl CaseResult {
    /// The automatic runs with one bending scheme.
    pub fn runs(&self, bending: Bending) -> &[AutoRun] {
        match bending {
            Bending::Explicit => &self.auto,
            Bending::Implicit => &self.auto_implicit,
        }
    }

    /// The three bisections.
    pub fn bisections(&self) -> [&Bisection; 3] {
        [&self.twist_on, &self.twist_explicit, &self.twist_off]
    }
}

#[derive(Clone, Debug)]
pub struct CaseResult {
    pub case: Case,
    /// Limits with the default (implicit) twisting.
    pub limits: TimeStepLimits,
    /// Limits with the explicit twisting torque.
    pub explicit_limits: TimeStepLimits,
    /// Bending limit with twisting off.
    pub bending_only: f64,
    /// Bisections: default (implicit) twisting, explicit twisting, twisting off.
    pub twist_on: Bisection,
    pub twist_explicit: Bisection,
    pub twist_off: Bisection,
    /// Automatic sub-stepping with explicit bending (the paper's scheme, whose limits the
    /// bisections measure).
    pub auto: Vec<AutoRun>,
    /// The same requested steps with implicit bending (the core's default).
    pub auto_implicit: Vec<AutoRun>,
}

/// One row of the N^4 measurement.
#[derive(Clone, Debug)]
pub struct ScalingRow {
    pub segments: usize,
    pub limit: f64,
    /// Sub-steps the automatic sub-stepping takes per simulated second.
    pub substeps_per_second: f64,
    /// CPU seconds per simulated second.
    pub cpu_per_second: f64,
    /// The same with implicit bending (the core's default).
    pub implicit_substeps_per_second: f64,
    pub implicit_cpu_per_second: f64,
    /// Largest stable step without sub-stepping (bisection), s.
    pub measured_step: f64,
}

#[derive(Clone, Debug)]
pub struct Data {
    pub quick: bool,
    pub steps: usize,
    pub tolerance: f64,
    pub results: Vec<CaseResult>,
    pub scaling: Vec<ScalingRow>,
    pub slope_substeps: f64,
    pub slope_measured: f64,
    pub slope_cpu: f64,
}

/// The fixed fibre of the N^4 measurement: the paper's springy fibre, eta = 1 Pa s.
fn scaling_case(n: usize) -> (CloudParams, FiberSpec) {
    let mut p = CloudParams::paper();
    p.physics.twisting = false;
    let spec = FiberSpec::straight(n, 2.42e-3, 7.8e-6);
    (p, spec)
}

fn scaling_row(n: usize, steps: usize, tol: f64) -> Result<ScalingRow, Error> {
    let (p, mut spec) = scaling_case(n);
    spec.direction = Vec3::new(1.0, -1.0, 0.0);
    let mut cloud = single(p, &spec)?;
    let limit = cloud.time_step_limits(0)?.binding();
    perturb_fiber(&mut cloud, 0, PERTURBATION, SEED)?;
    let flow = AnalyticFlow::Shear { shear_rate: 4.45 };
    let dt = 0.01;
    let clock = Stopwatch::start();
    let r = cloud.step(dt, &flow)?;
    let (cpu, _) = clock.elapsed();
    // The same step with implicit bending: no bending limit, the sub-steps set by the flow.
    let (mut p_implicit, _) = scaling_case(n);
    p_implicit.physics.bending = fiberfoam_core::Bending::Implicit;
    let mut implicit = single(p_implicit, &spec)?;
    perturb_fiber(&mut implicit, 0, PERTURBATION, SEED)?;
    let clock = Stopwatch::start();
    let r_implicit = implicit.step(dt, &flow)?;
    let (cpu_implicit, _) = clock.elapsed();
    // Bisection without sub-stepping, in still fluid, as for the sweeps.
    let mut nan = 0;
    let mut run = |h: f64| -> bool {
        let (mut p, spec) = scaling_case(n);
        p.substepping.automatic = false;
        let Ok(mut c) = single(p, &spec) else {
            return false;
        };
        if perturb_fiber(&mut c, 0, PERTURBATION, SEED).is_err() {
            return false;
        }
        let still = AnalyticFlow::Uniform {
            velocity: Vec3::zeros(),
        };
        for _ in 0..steps {
            if c.step(h, &still).is_err() {
                return false;
            }
            if !state_is_finite(&c) {
                nan += 1;
                return false;
            }
        }
        true
    };
    let (mut lo, mut hi) = (0.25 * limit, 4.0 * limit);
    if !run(lo) || run(hi) {
        return Ok(ScalingRow {
            segments: n,
            limit,
            substeps_per_second: r.max_substeps as f64 / dt,
            cpu_per_second: cpu / dt,
            implicit_substeps_per_second: r_implicit.max_substeps as f64 / dt,
            implicit_cpu_per_second: cpu_implicit / dt,
            measured_step: f64::NAN,
        });
    }
    while hi / lo > 1.0 + tol {
        let mid = (lo * hi).sqrt();
        if run(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok(ScalingRow {
        segments: n,
        limit,
        substeps_per_second: r.max_substeps as f64 / dt,
        cpu_per_second: cpu / dt,
        implicit_substeps_per_second: r_implicit.max_substeps as f64 / dt,
        implicit_cpu_per_second: cpu_implicit / dt,
        measured_step: (lo * hi).sqrt(),
    })
}

pub fn run(quick: bool) -> Result<Data, Error> {
    let steps = if quick { 200 } else { 1000 };
    let tol = if quick { 0.03 } else { 0.01 };
    let budget = if quick { 2e5 } else { 2e6 };
    let mut results = Vec::new();
    for case in cases(quick) {
        eprintln!("  stability: {} {}", case.group, case.label());
        let limits_of = |t: Twist| -> Result<TimeStepLimits, Error> {
            let (p, spec, _, _) = case.scene(t);
            single(p, &spec)?.time_step_limits(0)
        };
        let limits = limits_of(Twist::Implicit)?;
        let explicit_limits = limits_of(Twist::Explicit)?;
        let bending_only = limits_of(Twist::Off)?.bending;
        let twist_on = bisect(&case, Twist::Implicit, limits.binding(), steps, tol);
        let twist_explicit = bisect(
            &case,
            Twist::Explicit,
            explicit_limits.binding(),
            steps,
            tol,
        );
        let twist_off = bisect(&case, Twist::Off, bending_only, steps, tol);
        // The requested steps, as multiples of the explicit scheme's limits for both schemes
        let mut requested: Vec<(String, f64)> = BINDING_FACTORS
            .iter()
            .map(|f| (format!("{f:e} x binding"), f * limits.binding()))
            .collect();
        if limits.inertial_relaxation.is_finite() {
            for g in RELAXATION_FACTORS {
                let dt = g * limits.inertial_relaxation;
                // Keep one step within the budget: far above the binding limit this many
                // sub-steps say nothing the binding multiples do not.
                if dt / limits.binding() > 1e5 {
                    continue;
                }
                requested.push((format!("{g:e} x Eq. 32"), dt));
            }
        }
        let runs = |bending: Bending| -> Vec<AutoRun> {
            requested
                .iter()
                .map(|(label, dt)| auto_run(&case, label.clone(), *dt, bending, budget))
                .collect()
        };
        let auto = runs(Bending::Explicit);
        let auto_implicit = runs(Bending::Implicit);
        results.push(CaseResult {
            case,
            limits,
            explicit_limits,
            bending_only,
            twist_on,
            twist_explicit,
            twist_off,
            auto,
            auto_implicit,
        });
    }
    eprintln!("  stability: N^4 scaling");
    let ns: &[usize] = if quick {
        &[5, 10, 20]
    } else {
        &[5, 10, 20, 40, 80]
    };
    let scaling: Vec<ScalingRow> = ns
        .iter()
        .map(|&n| scaling_row(n, steps, tol))
        .collect::<Result<_, _>>()?;
    let fit = |f: &dyn Fn(&ScalingRow) -> f64| {
        let pts: Vec<(f64, f64)> = scaling
            .iter()
            .filter(|r| f(r).is_finite() && f(r) > 0.0)
            .map(|r| ((r.segments as f64).ln(), f(r).ln()))
            .collect();
        slope(&pts)
    };
    let slope_substeps = fit(&|r| r.substeps_per_second);
    let slope_measured = fit(&|r| r.measured_step);
    let slope_cpu = fit(&|r| r.cpu_per_second);
    Ok(Data {
        quick,
        steps,
        tolerance: tol,
        results,
        scaling,
        slope_substeps,
        slope_measured,
        slope_cpu,
    })
}

/// Band in which the measured/predicted ratio of the viscous cases must lie (the tests assert
/// it for Re_s < 1; above, the inertial drag the limit leaves out makes the scheme more stable
/// than predicted, and only the lower bound is asserted).
pub const RATIO_BAND: (f64, f64) = (0.5, 2.5);
