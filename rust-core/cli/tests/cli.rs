//! The `fiberfoam` binary end to end: usage, bad scenes, a good run, a failing run.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fiberfoam"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str]) -> Output {
    bin().args(args).output().unwrap()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Two cheap fibres in shear; dt does not divide the write interval.
const GOOD: &str = "\
[flow]
type = \"shear\"
shear_rate = 4.69
[time]
dt = 0.03
end = 0.5
write_interval = 0.1
[physics]
twisting = false
[[fiber]]
segments = 4
length = 1.4e-3
diameter = 7.8e-6
[[fiber]]
segments = 4
length = 1.0e-3
diameter = 7.8e-6
centre = [0.0, 1e-3, 0.0]
direction = [1.0, 1.0, 0.0]
";

#[test]
fn help_and_usage_errors() {
    for args in [&["--help"][..], &["run", "--help"], &["check", "--help"]] {
        let o = run(args);
        assert!(o.status.success(), "{args:?}");
        assert!(text(&o.stdout).contains("Usage"), "{args:?}");
    }
    let o = run(&["--version"]);
    assert_eq!(
        text(&o.stdout).trim(),
        format!("fiberfoam {}", env!("CARGO_PKG_VERSION"))
    );
    let dir = scratch("usage");
    let scene = dir.join("s.toml");
    fs::write(&scene, GOOD).unwrap();
    let s = scene.to_str().unwrap();
    // clap's errors: "error: ..." and a usage line, exit status 2.
    let cases: &[(&[&str], &str)] = &[
        (&[], "Usage: fiberfoam <COMMAND>"),
        (&["fly"], "unrecognized subcommand 'fly'"),
        (&["run"], "<SCENE>"),
        (&["run", s], "--out <DIR>"),
        (
            &["run", s, "--out"],
            "a value is required for '--out <DIR>'",
        ),
        (
            &["run", s, "--fast", "--out", "x"],
            "unexpected argument '--fast'",
        ),
        (&["run", s, s, "--out", "x"], "unexpected argument"),
        (&["check"], "<SCENE>"),
    ];
    for (args, what) in cases {
        let o = run(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let err = text(&o.stderr);
        assert!(err.contains(what), "{args:?}: {err}");
    }
    let o = run(&["check", "/nonexistent/scene.toml"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).starts_with("fiberfoam: error: cannot read /nonexistent/scene.toml"));
}

/// Each bad scene: `check` and `run` exit 2, name the file, the line and the key, and `run`
/// writes nothing.
#[test]
fn bad_scenes_exit_2_naming_the_key() {
    let dir = scratch("bad");
    let cases: Vec<(&str, String, &[&str])> = vec![
        (
            "zero_segments",
            GOOD.replacen("segments = 4", "segments = 0", 1),
            &[":11:", "'fiber.segments' = 0", ">= 1"],
        ),
        (
            "negative_length",
            GOOD.replacen("length = 1.4e-3", "length = -1.4e-3", 1),
            &[":12:", "'fiber.length' = -0.0014", "> 0"],
        ),
        (
            "negative_viscosity",
            format!("[fluid]\nviscosity = -1.0\n{GOOD}"),
            &[":2:", "'fluid.viscosity' = -1", "> 0"],
        ),
        (
            "aspect_ratio",
            GOOD.replacen("segments = 4", "segments = 100", 1),
            &[":10:", "[[fiber]] 0", "aspect ratio", "fewer segments"],
        ),
        (
            "unknown_key",
            GOOD.replacen("diameter = 7.8e-6", "diameter = 7.8e-6\ndiametre = 1.0", 1),
            &[":14:", "unknown key 'diametre'", "segments, length"],
        ),
        (
            "nan",
            GOOD.replace("shear_rate = 4.69", "shear_rate = nan"),
            &[":3:", "flow.shear_rate", "nan", "finite"],
        ),
        (
            "missing_key",
            GOOD.replace("dt = 0.03\n", ""),
            &[":4:", "[time] needs the key 'dt'"],
        ),
    ];
    for (name, scene, parts) in cases {
        let path = dir.join(format!("{name}.toml"));
        fs::write(&path, &scene).unwrap();
        let p = path.to_str().unwrap();
        let out = dir.join(format!("{name}.out"));
        for args in [
            vec!["check", p],
            vec!["run", p, "--out", out.to_str().unwrap()],
        ] {
            let o = run(&args);
            let err = text(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{name} {args:?}: {err}");
            assert!(
                err.starts_with(&format!("fiberfoam: error: {p}:")),
                "{name}: {err}"
            );
            assert_eq!(err.lines().count(), 1, "{name}: one line: {err}");
            for part in parts {
                assert!(err.contains(part), "{name}: '{part}' not in: {err}");
            }
        }
        assert!(!out.exists(), "{name}: run wrote {}", out.display());
    }
}

fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    let t = fs::read_to_string(path).unwrap();
    let mut lines = t.lines();
    assert!(lines.next().unwrap().starts_with(
        "time,fiber,end_to_end_x,end_to_end_y,end_to_end_z,end_to_end_distance,length_error,\
         max_bend_angle,max_twist_angle,substeps"
    ));
    lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

fn series_times(path: &Path) -> Vec<(String, f64)> {
    fiberfoam_output::read_series(path)
        .unwrap()
        .into_iter()
        .map(|e| (e.name, e.time))
        .collect()
}

#[test]
fn a_good_scene_writes_every_write_time_exactly() {
    let dir = scratch("good");
    let scene = dir.join("good.toml");
    fs::write(&scene, GOOD).unwrap();
    let out = dir.join("out");
    let o = run(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // stderr is not a terminal here: no progress bar, nothing on stderr.
    assert_eq!(text(&o.stderr), "");
    let times = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5];
    let rows = csv_rows(&out.join("fibers.csv"));
    assert_eq!(rows.len(), 2 * times.len());
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 22);
        // Bit-exact write times: 0.3, not 0.30000000000000004.
        assert_eq!(r[0].parse::<f64>().unwrap(), times[i / 2], "row {i}");
        assert_eq!(r[1], (i % 2).to_string());
        for v in r[2..9].iter().chain(&r[10..16]) {
            assert!(v.parse::<f64>().unwrap().is_finite(), "row {i}: {v}");
        }
        // The chains stay closed.
        assert!(r[6].parse::<f64>().unwrap() < 1e-12, "row {i}: {}", r[6]);
    }
    // The fibre turns with the shear: clockwise (y component of the first fibre goes negative).
    let last = &rows[rows.len() - 2];
    assert!(last[3].parse::<f64>().unwrap() < 0.0, "{last:?}");
    let series = series_times(&out.join("fibers.vtp.series"));
    assert_eq!(series.len(), times.len());
    for (k, (name, t)) in series.iter().enumerate() {
        assert_eq!(*t, times[k]);
        assert_eq!(name, &format!("fibers_{k}.vtp"));
        assert!(out.join(name).is_file());
    }
    // 4 steps per write interval (0.03, 0.06, 0.09, then 0.1), 5 intervals.
    let summary = fs::read_to_string(out.join("summary.txt")).unwrap();
    assert!(summary.contains("steps:              20\n"), "{summary}");
    assert!(summary.contains("status:             ok"), "{summary}");
    assert!(summary.contains("segment-steps/s:"), "{summary}");
    assert_eq!(text(&o.stdout), summary);
    assert_eq!(fs::read_to_string(out.join("scene.toml")).unwrap(), GOOD);

    // A second, shorter run into the same directory needs --force, then replaces the series
    // and its files.
    fs::write(&scene, GOOD.replace("end = 0.5", "end = 0.2")).unwrap();
    let mut args = vec![
        "run",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    let o = run(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("add --force"),
        "{}",
        text(&o.stderr)
    );
    assert_eq!(series_times(&out.join("fibers.vtp.series")).len(), 6);
    args.push("--force");
    let o = run(&args);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(series_times(&out.join("fibers.vtp.series")).len(), 3);
    assert_eq!(csv_rows(&out.join("fibers.csv")).len(), 2 * 3);
    assert!(!out.join("fibers_3.vtp").exists());
}

#[test]
fn check_prints_the_time_step_limits() {
    let dir = scratch("check");
    let scene = dir.join("good.toml");
    fs::write(&scene, GOOD).unwrap();
    let o = run(&["check", scene.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert!(s.contains("valid"), "{s}");
    assert_eq!(s.matches("time-step limits: bending").count(), 2, "{s}");
    assert!(s.contains("twisting none"), "{s}");
    // Both bending schemes, the default one selected, each with what binds.
    assert_eq!(s.matches("bending implicit (selected): ").count(), 2, "{s}");
    assert_eq!(
        s.matches("bending explicit: bending binds").count(),
        2,
        "{s}"
    );
    assert!(s.contains("estimated: 20 steps"), "{s}");
    assert_eq!(
        s.matches("time integration Euler: one solve per sub-step")
            .count(),
        2,
        "{s}"
    );
    assert!(
        fs::read_dir(&dir).unwrap().count() == 1,
        "check wrote files"
    );
    // The extrapolated integration, selected in the scene, is reported as such.
    let extrapolated = dir.join("extrapolated.toml");
    let text_extrapolated = format!("[substepping]\ntime_integration = \"extrapolated\"\n{GOOD}");
    fs::write(&extrapolated, text_extrapolated).unwrap();
    let o = run(&["check", extrapolated.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let s = text(&o.stdout);
    assert_eq!(
        s.matches("time integration extrapolated (Richardson, second order)")
            .count(),
        2,
        "{s}"
    );
}

/// Segments with l/d from 2 to 3 run, with a warning naming the fibre's line and the ratio;
/// a fibre inside the range of Cox's fit gets none.
#[test]
fn segments_below_coxs_fit_are_run_with_a_warning() {
    let dir = scratch("cox-fit");
    // Fibre 1 (line 9): 4 segments of 0.25 mm, d = 0.1 mm: l/d = 2.5.
    // With the paper's segments hydrodynamics: the slender-body drag uses no segment fit.
    let scene_text = GOOD
        .replace(
            "length = 1.0e-3\ndiameter = 7.8e-6",
            "length = 1.0e-3\ndiameter = 1.0e-4",
        )
        .replace("[physics]\n", "[physics]\nhydrodynamics = \"segments\"\n");
    assert_ne!(scene_text, GOOD);
    let scene = dir.join("thick.toml");
    fs::write(&scene, &scene_text).unwrap();
    let p = scene.to_str().unwrap();
    let line = scene_text
        .lines()
        .enumerate()
        .filter(|(_, l)| *l == "[[fiber]]")
        .nth(1)
        .unwrap()
        .0
        + 1;
    let expected = format!("fiberfoam: warning: {p}:{line}: fibre 1: 4 of 4 segments");
    let o = run(&["check", p]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let err = text(&o.stderr);
    assert!(err.contains(&expected), "{err}");
    assert!(
        err.contains("smallest 2.5000") && err.contains("below 3"),
        "{err}"
    );
    assert_eq!(err.matches("warning").count(), 1, "{err}");
    assert!(text(&o.stdout).contains("4 segments have l/d below 3"));
    let out = dir.join("out");
    let o = run(&["run", p, "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(text(&o.stderr).contains(&expected));
    // The good scene warns about nothing.
    let good = dir.join("good.toml");
    fs::write(&good, GOOD).unwrap();
    let o = run(&["check", good.to_str().unwrap()]);
    assert!(!text(&o.stderr).contains("warning"), "{}", text(&o.stderr));
    // Nor does the thick fibre with the slender-body drag (the default).
    let slender = dir.join("thick-slender.toml");
    fs::write(
        &slender,
        scene_text.replace("hydrodynamics = \"segments\"\n", ""),
    )
    .unwrap();
    let o = run(&["check", slender.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(!text(&o.stderr).contains("warning"), "{}", text(&o.stderr));
}

#[test]
fn a_run_that_fails_mid_way_exits_1_and_keeps_valid_output() {
    let dir = scratch("fail");
    let scene = dir.join("unstable.toml");
    // Automatic sub-stepping off and dt ten times the bending limit: the zig-zag mode grows
    // until the core reports the step as unstable.
    let text_scene = GOOD
        .replace("dt = 0.03", "dt = 2e-3")
        .replace("end = 0.5", "end = 1.0")
        .replace("write_interval = 0.1", "write_interval = 0.004")
        .replace(
            "[physics]",
            "[substepping]\nautomatic = false\n[physics]\nbending = \"explicit\"",
        )
        .replace("segments = 4", "segments = 10");
    fs::write(&scene, &text_scene).unwrap();
    let out = dir.join("out");
    let o = run(&[
        "run",
        scene.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.starts_with("fiberfoam: error: step "), "{err}");
    assert!(err.contains("fibre"), "{err}");
    assert!(err.contains("holds the output up to t = "), "{err}");
    // What was written is whole: the CSV has 2 rows per write, the series names existing files
    // at the write times, and the summary says the run failed.
    let rows = csv_rows(&out.join("fibers.csv"));
    assert!(!rows.is_empty() && rows.len().is_multiple_of(2));
    let series = series_times(&out.join("fibers.vtp.series"));
    assert_eq!(series.len(), rows.len() / 2);
    for (k, (name, t)) in series.iter().enumerate() {
        assert!(out.join(name).is_file());
        assert_eq!(*t, rows[2 * k][0].parse::<f64>().unwrap());
    }
    let summary = fs::read_to_string(out.join("summary.txt")).unwrap();
    assert!(
        summary.contains("status:             failed: step"),
        "{summary}"
    );
}

#[test]
fn the_tutorial_scene_is_valid() {
    let scene = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tutorials/standalone/shear.toml");
    let o = run(&["check", scene.to_str().unwrap()]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        text(&o.stdout).contains("10 segments"),
        "{}",
        text(&o.stdout)
    );
}

/// The fibre stress: `fibers.csv` has each fibre's stresslet; with a periodic `[box]`,
/// `stress.csv` has their sum over the box volume at every write time (to 1e-12 relative:
/// the sum of numbers that read back to the same doubles); without one there is no
/// `stress.csv`. Fibres stretched in the shear: positive xy.
#[test]
fn the_stresslets_and_the_extra_stress_of_a_box() {
    let dir = scratch("stress");
    let boxed = format!("{GOOD}[contacts]\n[box]\nsize = [4e-3, 4e-3, 4e-3]\n");
    for (name, scene_text) in [("boxed", boxed.as_str()), ("unboxed", GOOD)] {
        let scene = dir.join(format!("{name}.toml"));
        fs::write(&scene, scene_text).unwrap();
        let out = dir.join(name);
        let o = run(&[
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{name}: {}", text(&o.stderr));
        let header = fs::read_to_string(out.join("fibers.csv")).unwrap();
        let header: Vec<&str> = header.lines().next().unwrap().split(',').collect();
        let col = |c: &str| header.iter().position(|h| *h == c).unwrap();
        let rows = csv_rows(&out.join("fibers.csv"));
        let last = &rows[rows.len() - 2..];
        for r in last {
            let xy: f64 = r[col("stresslet_xy")].parse().unwrap();
            assert!(xy > 0.0, "{name}: {r:?}");
        }
        if name == "unboxed" {
            assert!(!out.join("stress.csv").exists());
            continue;
        }
        let stress = fs::read_to_string(out.join("stress.csv")).unwrap();
        let mut lines = stress.lines();
        assert_eq!(lines.next().unwrap(), fiberfoam_cli_stress_header());
        let rows_by_time: Vec<Vec<f64>> = lines
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows_by_time.len(), rows.len() / 2);
        let volume = 4e-3f64.powi(3);
        for (k, s) in rows_by_time.iter().enumerate() {
            assert_eq!(s[1], 2.0);
            for (c, name) in ["xx", "xy", "xz", "yy", "yz", "zz"].iter().enumerate() {
                let i = col(&format!("stresslet_{name}"));
                let sum: f64 = rows[2 * k..2 * k + 2]
                    .iter()
                    .map(|r| r[i].parse::<f64>().unwrap())
                    .sum();
                let want = sum / volume;
                assert!(
                    (s[2 + c] - want).abs() <= 1e-12 * want.abs(),
                    "t {}: {name} {} vs {want}",
                    s[0],
                    s[2 + c]
                );
            }
        }
        assert!(rows_by_time.last().unwrap()[3] > 0.0);
    }
}

/// The header of `stress.csv` (`run::STRESS_CSV_HEADER`; the binary's, not a library's).
fn fiberfoam_cli_stress_header() -> &'static str {
    "time,fibers,extra_stress_xx,extra_stress_xy,extra_stress_xz,extra_stress_yy,\
     extra_stress_yz,extra_stress_zz"
}
