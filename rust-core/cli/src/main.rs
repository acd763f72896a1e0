//! fiberfoam: the standalone runner of the flexible-fibre model in analytic flows.

mod progress;
mod run;
mod scene;
mod toml;

use scene::{Scene, SceneError};
use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const HELP: &str = "\
fiberfoam: flexible fibres (chains of rigid segments) in an analytic flow

Usage:
  fiberfoam run SCENE.toml --out DIR   run a scene
  fiberfoam check SCENE.toml           validate a scene, print the time-step limits
  fiberfoam --help | --version

Run 'fiberfoam run --help' or 'fiberfoam check --help' for details. The scene keys (SI
units, defaults) are documented in SCENES.md.

Exit status: 0 ok, 1 the run failed, 2 bad input or usage.
";

const RUN_HELP: &str = "\
Usage: fiberfoam run SCENE.toml --out DIR

Runs the scene from t = 0 to [time] end and writes into DIR (created if missing):
  DIR/fibers.csv             one row per fibre at t = 0 and every write interval
  DIR/fibers_<k>.vtp         the fibres as polylines (VTK PolyData), one file per write
  DIR/fibers.vtp.series      the index ParaView opens as one time series
  DIR/summary.txt            steps, sub-steps, wall time, segment-steps per second
  DIR/scene.toml             a copy of the scene
A previous run's series in DIR is replaced. The summary is also printed on stdout; a
progress bar is drawn on stderr when stderr is a terminal.

Exit status: 0 ok; 1 the run failed (the files written up to the failure stay valid);
2 bad scene or usage.
";

const CHECK_HELP: &str = "\
Usage: fiberfoam check SCENE.toml

Parses the scene, checks every value as 'run' does, and prints for each fibre its
time-step limits and the sub-steps each requested step will take. Writes nothing.

Exit status: 0 valid, 2 bad scene or usage.
";

fn usage_error(message: &str) -> ExitCode {
    eprintln!("fiberfoam: error: {message}");
    eprintln!("Run 'fiberfoam --help' for usage.");
    ExitCode::from(2)
}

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
    Ok((text, scene))
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        None => usage_error("no command given"),
        Some("-h" | "--help" | "help") => {
            print!("{HELP}");
            ExitCode::SUCCESS
        }
        Some("-V" | "--version") => {
            println!("fiberfoam {}", env!("CARGO_PKG_VERSION"));
            ExitCode::SUCCESS
        }
        Some("run") => cmd_run(&args[1..]),
        Some("check") => cmd_check(&args[1..]),
        Some(other) => usage_error(&format!(
            "unknown command '{other}'; the commands are 'run' and 'check'"
        )),
    }
}

fn cmd_run(args: &[String]) -> ExitCode {
    let mut scene_path: Option<PathBuf> = None;
    let mut out: Option<PathBuf> = None;
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        match a {
            "-h" | "--help" => {
                print!("{RUN_HELP}");
                return ExitCode::SUCCESS;
            }
            "-o" | "--out" => {
                let Some(dir) = args.get(i + 1) else {
                    return usage_error("--out needs a directory");
                };
                out = Some(PathBuf::from(dir));
                i += 1;
            }
            _ if a.starts_with("--out=") => out = Some(PathBuf::from(&a["--out=".len()..])),
            _ if a.starts_with('-') && a.len() > 1 => {
                return usage_error(&format!(
                    "unknown option '{a}' for 'run'; the options are --out DIR and --help"
                ));
            }
            _ if scene_path.is_none() => scene_path = Some(PathBuf::from(a)),
            _ => return usage_error(&format!("'run' takes one scene file; '{a}' is extra")),
        }
        i += 1;
    }
    let Some(scene_path) = scene_path else {
        return usage_error("'run' needs a scene file: fiberfoam run SCENE.toml --out DIR");
    };
    let Some(out) = out else {
        return usage_error("'run' needs an output directory: --out DIR");
    };
    let (text, scene) = match load(&scene_path) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let (stats, result) = run::run(
        &scene,
        &scene_path,
        &text,
        &out,
        progress::stderr_is_terminal(),
    );
    if let Err(run::RunError::Scene(e)) = &result {
        return scene_error(&scene_path, e);
    }
    let summary = run::summary(&scene, &scene_path, &out, &stats, &result);
    print!("{summary}");
    let summary_path = run::summary_path(&out);
    let written = if out.is_dir() {
        fs::write(&summary_path, &summary)
    } else {
        Ok(())
    };
    match result {
        Ok(()) => match written {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => error(&format!("writing {}: {e}", summary_path.display()), 1),
        },
        Err(run::RunError::Failed(m)) => error(&m, 1),
        Err(run::RunError::Scene(e)) => scene_error(&scene_path, &e),
    }
}

fn cmd_check(args: &[String]) -> ExitCode {
    let mut scene_path: Option<PathBuf> = None;
    for a in args {
        match a.as_str() {
            "-h" | "--help" => {
                print!("{CHECK_HELP}");
                return ExitCode::SUCCESS;
            }
            _ if a.starts_with('-') && a.len() > 1 => {
                return usage_error(&format!(
                    "unknown option '{a}' for 'check'; the only option is --help"
                ));
            }
            _ if scene_path.is_none() => scene_path = Some(PathBuf::from(a)),
            _ => return usage_error(&format!("'check' takes one scene file; '{a}' is extra")),
        }
    }
    let Some(scene_path) = scene_path else {
        return usage_error("'check' needs a scene file: fiberfoam check SCENE.toml");
    };
    let (_, scene) = match load(&scene_path) {
        Ok(s) => s,
        Err(code) => return code,
    };
    let cloud = match scene.build_cloud() {
        Ok(c) => c,
        Err(e) => return scene_error(&scene_path, &e),
    };
    print!("{}", check_report(&scene_path, &scene, &cloud));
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
    let mut total = 0.0;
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
            let _ = writeln!(
                s,
                "  bending {name}{}: {binds} binds, sub-step {} ({per_step} per step of dt)",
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
        let _ = writeln!(
            s,
            "  sub-steps per step of dt = {:?} s: {per_step} (safety {})",
            t.dt, sub.safety
        );
        total += per_step * steps as f64 * spec.segments as f64;
    }
    let _ = writeln!(s, "estimated: {steps} steps and {total:.3e} segment-steps");
    s
}
