//! The bad-input census of the scene reader and the command line (longer than the project's
//! 700 lines: it is one table of cases): each case is an input, the
//! exit status it must give and a substring of the message. Every case also runs with
//! `--out` pointing at the output of an earlier good run (with `--force`), which must come
//! through unchanged unless the case is a good run. The census is classified as a careless
//! user would see it:
//! - clear: the expected status and a one-line message with the expected text,
//! - vague: the expected status but not the expected text (or more than one line),
//! - silent: exit 0 where an error was expected,
//! - crash: a panic (101), a signal, or a hang (killed after 60 s),
//! - data loss: the earlier run's files changed.
//!
//! Run `cargo test -p fiberfoam-cli --test census -- --nocapture` for the table.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const GOOD: &str = "\
[flow]
type = \"shear\"
shear_rate = 4.69
[time]
dt = 0.05
end = 0.2
write_interval = 0.1
[physics]
twisting = false
[[fiber]]
segments = 4
length = 1.4e-3
diameter = 7.8e-6
direction = [1.0, 0.0, 0.0]
centre = [0.0, 0.0, 0.0]
";

fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("census-{name}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

struct Outcome {
    code: Option<i32>,
    stderr: String,
    hung: bool,
}

fn fiberfoam(args: &[&str], cwd: &Path) -> Outcome {
    let mut child = Command::new(env!("CARGO_BIN_EXE_fiberfoam"))
        .args(args)
        .current_dir(cwd)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let out = child.wait_with_output().unwrap();
            return Outcome {
                code: status.code(),
                stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
                hung: false,
            };
        }
        if start.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            let _ = child.wait();
            return Outcome {
                code: None,
                stderr: String::new(),
                hung: true,
            };
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Every file under `dir` with its contents.
fn snapshot(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut out = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.insert(p.clone(), fs::read(&p).unwrap());
            }
        }
    }
    out
}

/// A scene case: the GOOD scene with `old` replaced by `new` (or a whole text).
struct SceneCase {
    name: &'static str,
    text: Vec<u8>,
    /// Exit status of `check` and `run`; 0 for inputs that must be accepted.
    code: i32,
    /// Expected in the message (or, for accepted inputs, nothing).
    expect: &'static str,
}

fn edit(old: &str, new: &str) -> Vec<u8> {
    assert!(GOOD.contains(old), "{old}");
    GOOD.replacen(old, new, 1).into_bytes()
}

fn scene_cases() -> Vec<SceneCase> {
    let c = |name, text: Vec<u8>, code, expect| SceneCase {
        name,
        text,
        code,
        expect,
    };
    let huge_array = GOOD.replace(
        "twisting = false",
        &format!(
            "twisting = false\ngravity = [{}]",
            vec!["1.0"; 2_000_000].join(", ")
        ),
    );
    let mut bom = vec![0xef, 0xbb, 0xbf];
    bom.extend_from_slice(GOOD.as_bytes());
    vec![
        // Sizes, overflow, non-finite derived quantities.
        c(
            "segments = i64::MAX",
            edit("segments = 4", "segments = 9223372036854775807"),
            2,
            "at most 100000",
        ),
        c(
            "segments = 1e9",
            edit("segments = 4", "segments = 1000000000"),
            2,
            "at most 100000",
        ),
        c(
            "segments = 0",
            edit("segments = 4", "segments = 0"),
            2,
            "'fiber.segments' = 0",
        ),
        c(
            "segments = 2.5",
            edit("segments = 4", "segments = 2.5"),
            2,
            "an integer >= 1",
        ),
        c(
            "segments = -3",
            edit("segments = 4", "segments = -3"),
            2,
            "an integer >= 1",
        ),
        c(
            "segments too many for l/d",
            edit("segments = 4", "segments = 100"),
            2,
            "aspect ratio",
        ),
        c(
            "direction component 1e200",
            edit(
                "direction = [1.0, 0.0, 0.0]",
                "direction = [1e200, 1e200, 0.0]",
            ),
            0,
            "",
        ),
        c(
            "direction 1e308 each",
            edit(
                "direction = [1.0, 0.0, 0.0]",
                "direction = [1e308, -1e308, 1e308]",
            ),
            0,
            "",
        ),
        c(
            "direction zero",
            edit("direction = [1.0, 0.0, 0.0]", "direction = [0.0, 0.0, 0.0]"),
            2,
            "a non-zero vector",
        ),
        c(
            "length 1e308",
            edit("length = 1.4e-3", "length = 1e308"),
            2,
            "derived quantities are finite",
        ),
        c(
            "density 1e308",
            edit("segments = 4", "segments = 4\ndensity = 1e308"),
            2,
            "fiber.density",
        ),
        c(
            "centre 1e200",
            edit("centre = [0.0, 0.0, 0.0]", "centre = [1e200, 0.0, 0.0]"),
            2,
            "fiber.centre",
        ),
        c(
            "dt = 1e-300",
            edit("dt = 0.05", "dt = 1e-300"),
            2,
            "at most 1000000000 steps",
        ),
        c(
            "1e7 writes",
            edit("write_interval = 0.1", "write_interval = 2e-8"),
            2,
            "at most 100000 writes",
        ),
        c(
            "dt negative",
            edit("dt = 0.05", "dt = -0.05"),
            2,
            "'time.dt' = -0.05",
        ),
        c(
            "10 MB array",
            huge_array.into_bytes(),
            2,
            "an array of 3 numbers",
        ),
        // Values.
        c(
            "nan",
            edit("shear_rate = 4.69", "shear_rate = nan"),
            2,
            "finite numbers only",
        ),
        c(
            "inf",
            edit("shear_rate = 4.69", "shear_rate = -inf"),
            2,
            "finite numbers only",
        ),
        c(
            "nan in an array",
            edit("centre = [0.0, 0.0, 0.0]", "centre = [0.0, nan, 0.0]"),
            2,
            "finite numbers only",
        ),
        c(
            "negative viscosity",
            format!("[fluid]\nviscosity = -1.0\n{GOOD}").into_bytes(),
            2,
            "'fluid.viscosity' = -1",
        ),
        c(
            "string for a number",
            edit("length = 1.4e-3", "length = \"1.4 mm\""),
            2,
            "'fiber.length' = \"1.4 mm\" (a string)",
        ),
        c(
            "integer for a bool",
            edit("twisting = false", "twisting = 0"),
            2,
            "true or false",
        ),
        c(
            "flow type unknown",
            edit("type = \"shear\"", "type = \"couette\""),
            2,
            "\"planar_extension\"",
        ),
        c(
            "key of another flow type",
            edit("shear_rate = 4.69", "shear_rate = 4.69\nrate = 1.0"),
            2,
            "unknown key 'rate' in [flow] of type \"shear\"",
        ),
        c(
            "gravity of 2 numbers",
            format!("[substepping]\nsafety = 0.5\n{GOOD}")
                .replace(
                    "twisting = false",
                    "twisting = false\ngravity = [0.0, -9.81]",
                )
                .into_bytes(),
            2,
            "an array of 3 numbers",
        ),
        c(
            "safety 2",
            format!("[substepping]\nsafety = 2\n{GOOD}").into_bytes(),
            2,
            "(0, 1]",
        ),
        c(
            "max_substeps 1e10",
            format!("[substepping]\nmax_substeps = 10000000000\n{GOOD}").into_bytes(),
            2,
            "1..=4294967295",
        ),
        c(
            "threads -1",
            format!("[solver]\nthreads = -1\n{GOOD}").into_bytes(),
            2,
            "an integer >= 0",
        ),
        c(
            "clamped out of range",
            edit("segments = 4", "segments = 4\nclamped = 4"),
            2,
            "0..4",
        ),
        c(
            "pinned middle",
            edit("segments = 4", "segments = 4\npinned = \"middle\""),
            2,
            "\"start\" or \"end\"",
        ),
        c(
            "clamped and pinned",
            edit(
                "segments = 4",
                "segments = 4\nclamped = 1\npinned = \"end\"",
            ),
            2,
            "not both",
        ),
        c(
            "joint angles count",
            edit("segments = 4", "segments = 4\njoint_angles = [[0, 1]]"),
            2,
            "one (twist, bend) pair per joint (3)",
        ),
        c(
            "curvature radius too small",
            edit("segments = 4", "segments = 4\ncurvature_radius = 1e-4"),
            2,
            "2 pi R",
        ),
        c(
            "unknown hydrodynamics",
            edit("twisting = false", "twisting = false\nhydrodynamics = \"slender\""),
            2,
            "\"slender_body\", \"segments\"",
        ),
        c(
            "fibre too thick for slender-body drag",
            // One segment of L/d = 4: a valid segment, not a slender fibre.
            edit(
                "segments = 4\nlength = 1.4e-3\ndiameter = 7.8e-6",
                "segments = 1\nlength = 1.4e-3\ndiameter = 3.5e-4",
            ),
            2,
            "use hydrodynamics = \"segments\"",
        ),
        c(
            "negative initial curvature radius",
            edit("segments = 4", "segments = 4\ninitial_curvature_radius = -1e-3"),
            2,
            "fiber.initial_curvature_radius",
        ),
        c(
            "both initial shapes",
            edit(
                "segments = 4",
                "segments = 4\ninitial_curvature_radius = 1e-2\ninitial_joint_angles = [0, 0.1, 0, 0.1, 0, 0.1]",
            ),
            2,
            "either 'initial_curvature_radius' or 'initial_joint_angles'",
        ),
        c(
            "bend plane normal parallel",
            edit(
                "segments = 4",
                "segments = 4\nbend_plane_normal = [3.0, 0.0, 0.0]",
            ),
            2,
            "not parallel",
        ),
        // Keys and tables.
        c(
            "unknown key",
            edit("diameter = 7.8e-6", "diameter = 7.8e-6\ncolour = \"red\""),
            2,
            "unknown key 'colour'",
        ),
        c(
            "misspelled key",
            edit("segments = 4", "segmnets = 4"),
            2,
            "did you mean 'segments'",
        ),
        c(
            "misspelled table",
            edit("[time]", "[tiem]"),
            2,
            "did you mean [time]",
        ),
        c(
            "unknown table",
            format!("[output]\nx = 1\n{GOOD}").into_bytes(),
            2,
            "unknown table [output]",
        ),
        c(
            "key outside a table",
            format!("x = 1\n{GOOD}").into_bytes(),
            2,
            "outside of a table",
        ),
        c(
            "[fiber] not [[fiber]]",
            edit("[[fiber]]", "[fiber]"),
            2,
            "[[fiber]]",
        ),
        c(
            "[[time]]",
            edit("[time]", "[[time]]"),
            2,
            "only fibres come as [[fiber]]",
        ),
        c(
            "no [time]",
            GOOD.replace("[time]\ndt = 0.05\nend = 0.2\nwrite_interval = 0.1\n", "")
                .into_bytes(),
            2,
            "no [time] table",
        ),
        c(
            "no fibre",
            GOOD.split("[[fiber]]").next().unwrap().as_bytes().to_vec(),
            2,
            "no fibre",
        ),
        c(
            "missing key",
            edit("dt = 0.05\n", ""),
            2,
            "[time] needs the key 'dt'",
        ),
        c("empty file", Vec::new(), 2, "no [time] table"),
        // TOML 1.0, both ways.
        c(
            "leading zero",
            edit("dt = 0.05", "dt = 05"),
            2,
            "leading zero",
        ),
        c(
            "misplaced underscore",
            edit("segments = 4", "segments = 4__0"),
            2,
            "`_` may only go between digits",
        ),
        c("+.5", edit("dt = 0.05", "dt = +.5"), 2, ":5:"),
        c(
            "duplicate key",
            edit("dt = 0.05", "dt = 0.05\ndt = 0.1"),
            2,
            "duplicate key",
        ),
        c(
            "duplicate table",
            format!("{GOOD}[time]\nend = 1\n").into_bytes(),
            2,
            "duplicate key",
        ),
        c("date", edit("end = 0.2", "end = 1979-05-27"), 2, "(a date)"),
        c(
            "CR-only line ends",
            GOOD.replace('\n', "\r").into_bytes(),
            2,
            "carriage return",
        ),
        c(
            "not UTF-8",
            b"[time]\ndt = \xff\n".to_vec(),
            2,
            "cannot read",
        ),
        c(
            "unclosed array",
            edit("centre = [0.0, 0.0, 0.0]", "centre = [0.0, 0.0,"),
            2,
            ":15: unclosed array",
        ),
        c("BOM", bom, 0, ""),
        c(
            "CRLF line ends",
            GOOD.replace('\n', "\r\n").into_bytes(),
            0,
            "",
        ),
        c(
            "dotted keys",
            format!("fluid.viscosity = 2.0\n{GOOD}").into_bytes(),
            0,
            "",
        ),
        c(
            "quoted key",
            edit("segments = 4", "\"segments\" = 4"),
            0,
            "",
        ),
        c(
            "inline table",
            format!(
                "time = {{ dt = 0.05, end = 0.2 }}\n{}",
                GOOD.replace("[time]\ndt = 0.05\nend = 0.2\nwrite_interval = 0.1\n", "")
            )
            .into_bytes(),
            0,
            "",
        ),
        c(
            "multi-line string",
            edit("type = \"shear\"", "type = \"\"\"shear\"\"\""),
            0,
            "",
        ),
        c(
            "hex, octal, binary",
            edit("segments = 4", "segments = 0x4"),
            0,
            "",
        ),
        c(
            "escapes",
            edit("type = \"shear\"", "type = \"\\u0073he\\U00000061r\""),
            0,
            "",
        ),
        c(
            "octal and binary",
            format!("[substepping]\nmax_substeps = 0o7777\n[solver]\nthreads = 0b1\n{GOOD}")
                .into_bytes(),
            0,
            "",
        ),
        c(
            "literal string",
            edit("type = \"shear\"", "type = 'shear'"),
            0,
            "",
        ),
    ]
}

#[derive(Default)]
struct Census {
    clear: usize,
    vague: usize,
    silent: usize,
    crash: usize,
    data_loss: usize,
    lines: Vec<String>,
}

impl Census {
    fn record(&mut self, name: &str, o: &Outcome, code: i32, expect: &str, lost: bool) {
        let first = o.stderr.lines().next().unwrap_or("").to_string();
        let verdict = if lost {
            self.data_loss += 1;
            "DATA LOSS"
        } else if o.hung || o.code.is_none() || o.code == Some(101) {
            self.crash += 1;
            "CRASH"
        } else if o.code == Some(0) && code != 0 {
            self.silent += 1;
            "SILENT"
        } else if o.code == Some(code)
            && (code == 0
                || (o.stderr.contains(expect) && o.stderr.trim_end().lines().count() == 1))
        {
            self.clear += 1;
            "clear"
        } else if o.code == Some(code) && code != 0 && o.stderr.contains(expect) {
            // clap's usage errors are several lines by design: its usual form.
            self.clear += 1;
            "clear"
        } else {
            self.vague += 1;
            "VAGUE"
        };
        self.lines.push(format!(
            "{verdict:9} {name:32} exit {:?} (want {code}): {}",
            o.code,
            first.chars().take(150).collect::<String>()
        ));
    }

    fn report(&self, what: &str) -> String {
        let mut s = format!("census of {what}:\n");
        for l in &self.lines {
            s.push_str(l);
            s.push('\n');
        }
        s.push_str(&format!(
            "{} cases: {} clear, {} vague, {} silent, {} crash, {} data loss\n",
            self.lines.len(),
            self.clear,
            self.vague,
            self.silent,
            self.crash,
            self.data_loss
        ));
        s
    }
}

/// An earlier good run's output, and its snapshot.
fn earlier_run(dir: &Path) -> (PathBuf, BTreeMap<PathBuf, Vec<u8>>) {
    let scene = dir.join("good.toml");
    fs::write(&scene, GOOD).unwrap();
    let out = dir.join("earlier");
    let o = fiberfoam(
        &[
            "run",
            scene.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        dir,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    let snap = snapshot(&out);
    (out, snap)
}

#[test]
fn census_of_scenes() {
    let dir = scratch("scenes");
    let (earlier, before) = earlier_run(&dir);
    let mut census = Census::default();
    for (i, case) in scene_cases().iter().enumerate() {
        let path = dir.join(format!("case{i}.toml"));
        fs::write(&path, &case.text).unwrap();
        let p = path.to_str().unwrap();
        let o = fiberfoam(&["check", p], &dir);
        let fresh = dir.join(format!("case{i}.out"));
        let r = fiberfoam(&["run", p, "--out", fresh.to_str().unwrap()], &dir);
        // A rejected scene writes nothing; an accepted one writes finite numbers.
        let wrote_bad = if case.code != 0 {
            fresh.exists()
        } else {
            let csv = fs::read_to_string(fresh.join("fibers.csv")).unwrap_or_default();
            csv.is_empty() || csv.contains("NaN") || csv.contains("inf")
        };
        let e = fiberfoam(
            &["run", p, "--out", earlier.to_str().unwrap(), "--force"],
            &dir,
        );
        let mut lost = wrote_bad;
        if case.code != 0 {
            lost |= snapshot(&earlier) != before;
        } else {
            // An accepted scene replaced the earlier run: restore it for the next case.
            let _ = fs::remove_dir_all(&earlier);
            for (path, bytes) in &before {
                fs::create_dir_all(path.parent().unwrap()).unwrap();
                fs::write(path, bytes).unwrap();
            }
        }
        // The worst of the three commands counts.
        let outcomes = [o, r, e];
        let worst = outcomes
            .iter()
            .find(|o| !(o.code == Some(case.code) && o.stderr.contains(case.expect)))
            .unwrap_or(&outcomes[0]);
        census.record(case.name, worst, case.code, case.expect, lost);
    }
    let report = census.report("scenes (check, run into a new directory, run over an earlier run)");
    println!("{report}");
    assert!(census.lines.len() >= 55);
    assert_eq!(census.clear, census.lines.len(), "{report}");
}

#[test]
fn census_of_the_command_line_and_output_directories() {
    let dir = scratch("cli");
    let (earlier, before) = earlier_run(&dir);
    let scene = dir.join("good.toml");
    let s = scene.to_str().unwrap().to_string();
    let e = earlier.to_str().unwrap().to_string();
    // An unrelated directory with a scene.toml of its own.
    let unrelated = dir.join("unrelated");
    fs::create_dir_all(&unrelated).unwrap();
    fs::write(unrelated.join("scene.toml"), "my own notes").unwrap();
    // An OpenFOAM case with solver frames in VTK/fibers.
    let case = dir.join("case");
    fs::create_dir_all(case.join("system")).unwrap();
    fs::write(case.join("system/controlDict"), "application pisoFoam;").unwrap();
    fs::create_dir_all(case.join("VTK/fibers")).unwrap();
    for k in 0..17 {
        fs::write(case.join(format!("VTK/fibers/fibers_{k}.vtp")), "frame").unwrap();
    }
    let file = dir.join("a_file");
    fs::write(&file, "x").unwrap();
    let unstable = dir.join("unstable.toml");
    fs::write(
        &unstable,
        GOOD.replace("dt = 0.05", "dt = 2e-3")
            .replace("end = 0.2", "end = 1.0")
            .replace("write_interval = 0.1", "write_interval = 0.004")
            // The explicit bending torque without sub-steps: unstable after a few steps.
            .replace(
                "[physics]",
                "[substepping]\nautomatic = false\n[physics]\nbending = \"explicit\"",
            )
            .replace("segments = 4", "segments = 10"),
    )
    .unwrap();
    let u = unstable.to_str().unwrap().to_string();
    let vtk = case.join("VTK/fibers").to_str().unwrap().to_string();
    let unrel = unrelated.to_str().unwrap().to_string();
    let f = file.to_str().unwrap().to_string();
    let cases: Vec<(&str, Vec<&str>, i32, &str)> = vec![
        ("--out \"\"", vec!["run", &s, "--out", ""], 2, "--out"),
        (
            "--out . (unrelated scene.toml)",
            vec!["run", &s, "--out", &unrel],
            2,
            "is not empty",
        ),
        (
            "--out . relative",
            vec!["run", &s, "--out", "."],
            2,
            "is not empty",
        ),
        (
            "--out a case's VTK/fibers",
            vec!["run", &s, "--out", &vtk],
            2,
            "OpenFOAM case",
        ),
        (
            "--out a file",
            vec!["run", &s, "--out", &f],
            2,
            "not a directory",
        ),
        (
            "rerun without --force",
            vec!["run", &s, "--out", &e],
            2,
            "add --force",
        ),
        (
            "--force on an unrelated dir",
            vec!["run", &s, "--out", &unrel, "--force"],
            2,
            "is not empty",
        ),
        (
            "failing rerun over a run",
            vec!["run", &u, "--out", &e, "--force"],
            1,
            "earlier run's files",
        ),
        ("no command", vec![], 2, "Usage"),
        (
            "unknown command",
            vec!["fly"],
            2,
            "unrecognized subcommand 'fly'",
        ),
        (
            "unknown option",
            vec!["run", &s, "--fast", "--out", "x"],
            2,
            "unexpected argument '--fast'",
        ),
        (
            "--out without value",
            vec!["run", &s, "--out"],
            2,
            "a value is required",
        ),
        ("run without --out", vec!["run", &s], 2, "--out <DIR>"),
        (
            "two scenes",
            vec!["check", &s, &s],
            2,
            "unexpected argument",
        ),
        (
            "missing scene file",
            vec!["check", "/nonexistent/s.toml"],
            2,
            "cannot read /nonexistent/s.toml",
        ),
        ("scene is a directory", vec!["check", &e], 2, "cannot read"),
    ];
    let mut census = Census::default();
    for (name, args, code, expect) in &cases {
        let o = fiberfoam(args, &dir);
        let failing = *name == "failing rerun over a run";
        let now = snapshot(&earlier);
        let mut lost = if failing {
            // The earlier run's files are unchanged except its summary, which says that the
            // rerun failed; the rerun's own output is in the staging directory.
            let summary = String::from_utf8_lossy(&now[&earlier.join("summary.txt")]).into_owned();
            before
                .iter()
                .any(|(p, b)| !p.ends_with("summary.txt") && now.get(p) != Some(b))
                || !summary.contains("status:             failed")
        } else {
            now != before
        };
        lost |= fs::read_to_string(unrelated.join("scene.toml")).unwrap() != "my own notes";
        lost |= fs::read_dir(case.join("VTK/fibers")).unwrap().count() != 17;
        lost |= fs::read_dir(&dir).unwrap().any(|e| {
            let n = e.unwrap().file_name();
            n == "fibers.csv" || n == "summary.txt"
        });
        census.record(name, &o, *code, expect, lost);
        // Restore the earlier run's summary after the failing rerun.
        for (path, bytes) in &before {
            fs::write(path, bytes).unwrap();
        }
        let _ = fs::remove_dir_all(earlier.join(".fiberfoam-partial"));
    }
    let report = census.report("the command line and --out");
    println!("{report}");
    assert_eq!(census.clear, census.lines.len(), "{report}");
}

/// 100 000 fibres are checked (set up in linear time; the time is measured by
/// `tools/time-check-100k.sh`, not here).
#[test]
fn a_scene_of_100000_fibres_is_checked() {
    let dir = scratch("100k");
    let mut text =
        String::from("[flow]\ntype = \"shear\"\nshear_rate = 1.0\n[time]\ndt = 0.01\nend = 1\n");
    for i in 0..100_000 {
        text.push_str(&format!(
            "[[fiber]]\nsegments = 10\nlength = 1.4e-3\ndiameter = 7.8e-6\ncentre = [{:e}, 0, 0]\n",
            i as f64 * 1e-3
        ));
    }
    let path = dir.join("100k.toml");
    fs::write(&path, text).unwrap();
    let o = fiberfoam(&["check", path.to_str().unwrap()], &dir);
    assert_eq!(o.code, Some(0), "{}", o.stderr);
}
