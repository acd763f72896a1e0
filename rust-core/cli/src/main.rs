//! fiberfoam: the standalone runner of the flexible-fibre model in analytic flows.

mod document;
#[cfg(test)]
mod fuzz;
mod output_dir;
mod progress;
mod run;
mod scene;

use clap::{Parser, Subcommand};
use output_dir::{OutputDir, Refused};
use scene::{Scene, SceneError};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// fiberfoam: flexible fibres (chains of rigid segments) in an analytic flow.
///
/// The scene keys (SI units, defaults) are documented in SCENES.md.
#[derive(Parser, Debug)]
#[command(
    name = "fiberfoam",
    version,
    after_help = "Exit status: 0 ok, 1 the run failed, 2 bad input or usage."
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scene from t = 0 to [time] end and write its output into DIR.
    #[command(after_help = RUN_HELP)]
    Run {
        /// The scene file (TOML).
        scene: PathBuf,
        /// The output directory: new, empty, or one an earlier `fiberfoam run` wrote.
        #[arg(short, long, value_name = "DIR")]
        out: PathBuf,
        /// Replace the output of an earlier run in DIR (only the files that run listed).
        #[arg(long)]
        force: bool,
    },
    /// Validate a scene and print each fibre's time-step limits; writes nothing.
    #[command(after_help = "Exit status: 0 valid, 2 bad scene or usage.")]
    Check {
        /// The scene file (TOML).
        scene: PathBuf,
    },
}

const RUN_HELP: &str = "\
Writes into DIR (created if missing):
  DIR/fibers.csv             one row per fibre at t = 0 and every write interval
  DIR/fibers_<k>.vtp         the fibres as polylines (VTK PolyData), one file per write
  DIR/fibers.vtp.series      the index ParaView opens as one time series
  DIR/contacts.csv           with [contacts]: touching pairs, smallest gap, contact forces
  DIR/stress.csv             with a periodic [box]: the fibres' extra stress, sum(S)/V, Pa
  DIR/summary.txt            steps, sub-steps, wall time, segment-steps per second, status
  DIR/scene.toml             a copy of the scene
  DIR/.fiberfoam-run         the list of the files above (what --force may replace)
DIR must be new, empty, or the output of an earlier run (then --force replaces it). The
files are written under temporary names and renamed when the run ends: a run that fails
leaves an earlier run's files as they were, and its summary says that it failed. The
summary is also printed on stdout; a progress bar is drawn on stderr when stderr is a
terminal.

Exit status: 0 ok; 1 the run failed (the files written up to the failure stay valid);
2 bad scene, bad output directory or usage.";

fn error(message: &str, code: u8) -> ExitCode {
    eprintln!("fiberfoam: error: {message}");
    ExitCode::from(code)
}

fn scene_error(path: &Path, e: &SceneError) -> ExitCode {
    match e.line {
        Some(l) => error(&format!("{}:{l}: {}", path.display(), e.message), 2),
        None => error(&format!("{}: {}", path.display(), e.message), 2),
    }
}

fn load(path: &Path) -> Result<(String, Scene), ExitCode> {
    let text = fs::read_to_string(path)
        .map_err(|e| error(&format!("cannot read {}: {e}", path.display()), 2))?;
    let scene = Scene::parse(&text).map_err(|e| scene_error(path, &e))?;
    for w in drag_fit_warnings(path, &scene) {
        eprintln!("fiberfoam: warning: {w}");
    }
    Ok((text, scene))
}

/// One warning per valid fibre with segments of l/d below the range of Cox's fit (accepted down
/// to `MIN_SEGMENT_ASPECT_RATIO`, but the fit is extrapolated there). An invalid fibre gets its
/// error instead, when the cloud is built. Only with the paper's `segments` hydrodynamics: the
/// slender-body drag does not use a segment's Cox fit.
fn drag_fit_warnings(path: &Path, scene: &Scene) -> Vec<String> {
    if !scene.params.physics.hydrodynamics.uses_segment_cox_fit() {
        return Vec::new();
    }
    scene
        .fibers
        .iter()
        .enumerate()
        .filter(|(_, entry)| entry.spec.validate().is_ok())
        .filter_map(|(f, entry)| {
            let (below, min_ratio) = entry.spec.extrapolated_drag_segments();
            (below > 0).then(|| {
                format!(
                    "{}:{}: fibre {f}: {below} of {} segments have an aspect ratio l/d below \
                     {} (smallest {min_ratio:.4}): Cox's equivalent aspect ratio is extrapolated \
                     there, so their drag is less certain; use fewer segments (SCENES.md)",
                    path.display(),
                    entry.line,
                    entry.spec.segments,
                    fiberfoam_core::COX_FIT_MIN_ASPECT_RATIO
                )
            })
        })
        .collect()
}

fn main() -> ExitCode {
    match Cli::parse().command {
        Command::Run { scene, out, force } => cmd_run(&scene, &out, force),
        Command::Check { scene } => cmd_check(&scene),
    }
}

fn cmd_run(scene_path: &Path, out: &Path, force: bool) -> ExitCode {
    let (text, scene) = match load(scene_path) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let cloud = match scene.build_cloud() {
        Ok(c) => c,
        Err(e) => return scene_error(scene_path, &e),
    };
    let output = match OutputDir::prepare(out, force) {
        Ok(o) => o,
        Err(Refused(m)) => return error(&m, 2),
    };
    let (stats, result) = run::run(
        &scene,
        cloud,
        &text,
        output.staging(),
        out,
        progress::stderr_is_terminal(),
    );
    let mut summary = run::summary(&scene, scene_path, out, &stats, &result);
    if result.is_err() && output.keeps_earlier_on_failure() {
        summary.push_str(&format!(
            "earlier output:     unchanged in {}; this run's output up to the failure is in {}\n",
            out.display(),
            output.staging().display()
        ));
    }
    print!("{summary}");
    let finished = output.finish(result.is_ok(), &summary);
    match (result, finished) {
        (Ok(()), Ok(_)) => ExitCode::SUCCESS,
        (Ok(()), Err(e)) => error(&format!("moving the output into {}: {e}", out.display()), 1),
        (Err(run::RunError::Failed(m)), Ok(place)) => {
            let m = if place == out {
                m
            } else {
                format!(
                    "{m}; the earlier run's files in {} are unchanged, this run's output is in {}",
                    out.display(),
                    place.display()
                )
            };
            error(&m, 1)
        }
        (Err(run::RunError::Failed(m)), Err(e)) => error(
            &format!(
                "{m}; moving the output into {} failed too: {e}",
                out.display()
            ),
            1,
        ),
    }
}

fn cmd_check(scene_path: &Path) -> ExitCode {
    let (_, scene) = match load(scene_path) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let cloud = match scene.build_cloud() {
        Ok(c) => c,
        Err(e) => return scene_error(scene_path, &e),
    };
    print!("{}", check_report(scene_path, &scene, &cloud));
    ExitCode::SUCCESS
}

fn check_report(path: &Path, scene: &Scene, cloud: &fiberfoam_core::Cloud) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    let p = &scene.params;
    let t = &scene.time;
    let _ = writeln!(s, "{}: valid", path.display());
    let (u0, l) = scene.flow.as_linear();
    let _ = writeln!(
        s,
        "fluid: viscosity {:?} Pa s, density {:?} kg/m3; flow: v = U0 + L x with U0 = {:?} m/s, \
         L = {:?} 1/s (row-major)",
        p.fluid.viscosity,
        p.fluid.density,
        u0.as_slice(),
        l.transpose().as_slice()
    );
    let _ = writeln!(
        s,
        "hydrodynamics: {}",
        match p.physics.hydrodynamics {
            fiberfoam_core::Hydrodynamics::SlenderBody => {
                "slender_body (the whole fibre's slender-body resistance, independent of N)"
            }
            fiberfoam_core::Hydrodynamics::Segments => {
                "segments (the paper's model: each segment an isolated Cox spheroid)"
            }
        }
    );
    let c = &p.contacts;
    match c.model {
        // Nothing said: the report of a scene without contacts is as before.
        fiberfoam_core::ContactModel::None => {}
        model => {
            let _ = writeln!(
                s,
                "contacts: {} model, static friction {:?}, kinetic friction {:?}; {}",
                if model == fiberfoam_core::ContactModel::Constraint {
                    "constraint"
                } else {
                    "repulsive"
                },
                c.static_friction,
                c.kinetic_friction,
                match scene.contact_box {
                    Some(b) if b.shear_rate != 0.0 => format!(
                        "Lees-Edwards box {:?} m, shear rate {:?} 1/s",
                        b.size.as_slice(),
                        b.shear_rate
                    ),
                    Some(b) => format!("periodic box {:?} m", b.size.as_slice()),
                    None => "unbounded".to_string(),
                }
            );
            if let Some(limit) = cloud.contact_step_limit() {
                let _ = writeln!(
                    s,
                    "contacts: repulsive step limit {limit:.4e} s (2 zeta_eff / k, k = F* a / b); \
                     dt {:?} s is {}",
                    t.dt,
                    if t.dt <= limit {
                        "within it"
                    } else {
                        "BEYOND it: the run will stop at the first step"
                    }
                );
            }
        }
    }
    let writes = t.write_times().len() + 1;
    let _ = writeln!(
        s,
        "time: dt {:?} s, end {:?} s, write interval {:?} s ({writes} writes)",
        t.dt, t.end, t.write_interval
    );
    let mut steps: u64 = 0;
    let mut t0 = 0.0;
    for tw in t.write_times() {
        // As the run steps: t0 + k dt, the last step shortened to land on tw.
        steps += ((tw - t0) / t.dt - 1e-9).floor().max(0.0) as u64 + 1;
        t0 = tw;
    }
    // The strain rate sqrt(2 E:E) of the flow, E the symmetric part of L.
    let strain_rate = fiberfoam_core::strain_rate(&l);
    let mut total = 0.0;
    let mut too_many = false;
    for f in cloud.active_fibers() {
        let spec = &scene.fibers[f].spec;
        let lengths = spec.lengths();
        let length: f64 = lengths.iter().sum();
        let min_ratio = lengths
            .iter()
            .zip(spec.diameters())
            .map(|(l, d)| l / d)
            .fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "fibre {f} (line {}): {} segments, length {:.6e} m, segment aspect ratio l/d {:.4} \
             (minimum)",
            scene.fibers[f].line, spec.segments, length, min_ratio
        );
        let diameters = spec.diameters();
        let mean_d = lengths
            .iter()
            .zip(&diameters)
            .map(|(l, d)| l * d)
            .sum::<f64>()
            / length;
        let mu_bar = fiberfoam_core::elastoviscous_number(
            p.fluid.viscosity,
            strain_rate,
            length,
            mean_d,
            spec.youngs_modulus,
        );
        let mu_bar = if mu_bar.is_finite() {
            format!("{mu_bar:.4}")
        } else {
            String::from("unbounded (no bending stiffness, or a rate beyond range)")
        };
        let _ = writeln!(
            s,
            "  elastoviscous number {mu_bar} (8 pi eta gamma L^4 / (E I c) at the flow's strain \
             rate gamma = {strain_rate:.4e} 1/s; in shear a fibre buckles above about 306)"
        );
        let (below, _) = spec.extrapolated_drag_segments();
        if below > 0 && p.physics.hydrodynamics.uses_segment_cox_fit() {
            let _ = writeln!(
                s,
                "  warning: {below} segments have l/d below {}, where Cox's fit is extrapolated",
                fiberfoam_core::COX_FIT_MIN_ASPECT_RATIO
            );
        }
        let Ok(lim) = cloud.time_step_limits(f) else {
            continue;
        };
        let show = |x: f64| {
            if x.is_finite() {
                format!("{x:.4e} s")
            } else {
                String::from("none")
            }
        };
        let _ = writeln!(
            s,
            "  time-step limits: bending {}, twisting {}, binding {}",
            show(lim.bending),
            show(lim.twisting),
            show(lim.binding())
        );
        // Which limits bind under each bending scheme: the elastic one (explicit bending,
        // explicit twisting) or the flow strain; the connectivity forces and the joint turn
        // are checked per sub-step during the run.
        let rate = l.norm();
        let strain = if rate > 0.0 {
            p.substepping.max_strain_per_substep / rate
        } else {
            f64::INFINITY
        };
        let sub = &p.substepping;
        let twisting = lim.twisting;
        let mut selected_per_step = 1.0;
        for (name, bending) in [
            ("implicit", f64::INFINITY),
            ("explicit", lim.explicit_bending),
        ] {
            let elastic = bending.min(twisting) * sub.safety;
            let (binds, h) = if elastic <= strain {
                if bending <= twisting {
                    ("bending", elastic)
                } else {
                    ("twisting", elastic)
                }
            } else {
                ("flow strain |L| h <= max_strain_per_substep", strain)
            };
            let selected = match p.physics.bending {
                fiberfoam_core::Bending::Implicit => name == "implicit",
                fiberfoam_core::Bending::Explicit => name == "explicit",
            };
            let per_step = if h.is_finite() {
                (t.dt / h).ceil().max(1.0)
            } else {
                1.0
            };
            if selected {
                selected_per_step = per_step;
            }
            // A count that overflowed (a huge dt or flow rate) is said in words, not as inf.
            let count = if per_step.is_finite() {
                format!("{per_step}")
            } else {
                String::from("more than 1e308")
            };
            let _ = writeln!(
                s,
                "  bending {name}{}: {binds} binds, sub-step {} ({count} per step of dt)",
                if selected { " (selected)" } else { "" },
                show(h)
            );
        }
        let _ = writeln!(
            s,
            "  inertial relaxation m/(eta l): {} (a time scale, not a limit)",
            show(lim.inertial_relaxation)
        );
        let sub = &p.substepping;
        let per_step = if !sub.automatic {
            1.0
        } else {
            selected_per_step
        };
        if !sub.automatic && t.dt > lim.binding() {
            let _ = writeln!(
                s,
                "  warning: automatic sub-stepping is off and dt = {:?} s exceeds the binding \
                 limit: the run will stop as unstable",
                t.dt
            );
        }
        if per_step > f64::from(sub.max_substeps) {
            // Also a per_step that overflowed (dt = 1e308 against a limit of 1e-4 s).
            let _ = writeln!(
                s,
                "  warning: a step of dt = {:?} s needs {} sub-steps, more than max_substeps = {}: \
                 the run will stop with an error",
                t.dt,
                if per_step.is_finite() {
                    format!("{per_step:.3e}")
                } else {
                    String::from("more than 1e308")
                },
                sub.max_substeps
            );
            too_many = true;
            continue;
        }
        let _ = writeln!(
            s,
            "  sub-steps per step of dt = {:?} s: {per_step} (safety {})",
            t.dt, sub.safety
        );
        // An extrapolated sub-step is three Euler solves (one of h, two of h/2).
        match sub.time_integration {
            fiberfoam_core::TimeIntegration::Euler => {
                let _ = writeln!(s, "  time integration Euler: one solve per sub-step");
            }
            fiberfoam_core::TimeIntegration::Extrapolated => {
                let _ = writeln!(
                    s,
                    "  time integration extrapolated (Richardson, second order): three solves \
                     per sub-step"
                );
            }
        }
        total += per_step * steps as f64 * spec.segments as f64;
    }
    if too_many {
        let _ = writeln!(
            s,
            "estimated: {steps} steps; the run stops at the first (too many sub-steps)"
        );
    } else {
        let _ = writeln!(s, "estimated: {steps} steps and {total:.3e} segment-steps");
    }
    s
}
