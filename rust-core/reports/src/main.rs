//! `fiberfoam-report <report> [--quick] [--out DIR]`: regenerates one validation report (or
//! `all`) as markdown and SVG in `docs/` (quick runs go to `target/reports-quick/` unless `--out`
//! says otherwise, so that they never overwrite the committed reports).

use fiberfoam_reports::util::{self, RunInfo, Stopwatch};
use fiberfoam_reports::{
    buckling, error_runtime, mode_damping, segments, stability, term_cost, two_way,
};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

const REPORTS: [&str; 7] = [
    "error-vs-runtime",
    "stability",
    "mode-damping",
    "term-cost",
    "buckling",
    "segments",
    "two-way",
];

fn usage() -> String {
    format!(
        "usage: fiberfoam-report <report>|all [--quick] [--out DIR]\n  reports: {}\n  \
         --quick  reduced sweeps (seconds to minutes); written to target/reports-quick/\n  \
         --out    output directory (default: docs/ of the repository)",
        REPORTS.join(", ")
    )
}

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn run_one(name: &str, quick: bool, out: &Path) -> Result<(), String> {
    eprintln!("{name}{}", if quick { " (quick)" } else { "" });
    let load_before = util::load_average();
    let clock = Stopwatch::start();
    let fail = |e: fiberfoam_core::Error| format!("{name}: {e}");
    // Each report returns its data; rendering needs the run information, filled in after.
    enum Any {
        E(Box<error_runtime::Data>),
        S(stability::Data),
        T(term_cost::Data),
        B(buckling::Data),
        G(segments::Data),
        M(mode_damping::Data),
        W(two_way::Data),
    }
    let data = match name {
        "error-vs-runtime" => Any::E(Box::new(error_runtime::run(quick).map_err(fail)?)),
        "stability" => Any::S(stability::run(quick).map_err(fail)?),
        "term-cost" => Any::T(term_cost::run(quick).map_err(fail)?),
        "buckling" => Any::B(buckling::run(quick).map_err(fail)?),
        "segments" => Any::G(segments::run(quick).map_err(fail)?),
        "mode-damping" => Any::M(mode_damping::run(quick).map_err(fail)?),
        // The OpenFOAM sweeps' figures, read (the sweeps take hours: tools/sweep-two-way-*.sh)
        "two-way" => Any::W(
            two_way::read(&repo_root().join("docs/data")).map_err(|e| format!("{name}: {e}"))?,
        ),
        _ => return Err(format!("unknown report '{name}'\n{}", usage())),
    };
    let (cpu, wall) = clock.elapsed();
    let info = RunInfo {
        command: name.to_string(),
        quick,
        load_before,
        load_after: util::load_average(),
        cpu_model: util::cpu_model(),
        cores: std::thread::available_parallelism().map_or(1, |n| n.get()),
        date: util::utc_date(),
        commit: util::git_commit(),
        cpu_seconds: cpu,
        wall_seconds: wall,
    };
    let files = match &data {
        Any::E(d) => {
            let csv =
                std::fs::read_to_string(repo_root().join("docs/data/coupled-runtime.csv")).ok();
            error_runtime::render(d, &info, csv.as_deref())
        }
        Any::S(d) => stability::render(d, &info),
        Any::T(d) => term_cost::render(d, &info),
        Any::B(d) => buckling::render(d, &info),
        Any::G(d) => segments::render(d, &info),
        Any::M(d) => mode_damping::render(d, &info),
        Any::W(d) => two_way::render(d),
    };
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    for (file, text) in files {
        let path = out.join(&file);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        eprintln!("  wrote {}", path.display());
    }
    eprintln!("  {name}: {cpu:.1} s CPU, {wall:.1} s wall");
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut quick = false;
    let mut out = None;
    let mut names = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--quick" => quick = true,
            "--out" => match it.next() {
                Some(d) => out = Some(PathBuf::from(d)),
                None => {
                    eprintln!("--out needs a directory\n{}", usage());
                    return ExitCode::from(2);
                }
            },
            "-h" | "--help" => {
                println!("{}", usage());
                return ExitCode::SUCCESS;
            }
            "all" => names.extend(REPORTS.iter().map(|s| s.to_string())),
            n if REPORTS.contains(&n) => names.push(n.to_string()),
            other => {
                eprintln!("unknown argument '{other}'\n{}", usage());
                return ExitCode::from(2);
            }
        }
    }
    if names.is_empty() {
        eprintln!("{}", usage());
        return ExitCode::from(2);
    }
    let out = out.unwrap_or_else(|| {
        if quick {
            repo_root().join("target/reports-quick")
        } else {
            repo_root().join("docs")
        }
    });
    for n in names {
        if let Err(e) = run_one(&n, quick, &out) {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    }
    ExitCode::SUCCESS
}
