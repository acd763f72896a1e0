//! A seeded, bounded fuzz test of the scene reader and of `fiberfoam check`: mutants of the
//! tutorial scenes (bytes flipped, lines deleted, duplicated or swapped, values replaced by
//! extreme ones, tokens inserted) go through `Scene::parse`, `build_cloud` and the check
//! report. No mutant may panic, take long, or put a non-finite number into the report; each is
//! either rejected with a one-line message or checked.

use crate::scene::Scene;
use fiberfoam_reference::SeededRng;
use std::path::Path;
use std::time::{Duration, Instant};

const TUTORIALS: &[(&str, &str)] = &[
    (
        "shear.toml",
        include_str!("../../../tutorials/standalone/shear.toml"),
    ),
    (
        "springy.toml",
        include_str!("../../../tutorials/standalone/springy.toml"),
    ),
    (
        "snakeLike.toml",
        include_str!("../../../tutorials/standalone/snakeLike.toml"),
    ),
];

/// What a careless edit or a corrupted file puts into a scene.
const TOKENS: &[&str] = &[
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-308",
    "5e-324",
    "1e200",
    "0",
    "-0.0",
    "9223372036854775807",
    "-9223372036854775808",
    "4294967296",
    "100001",
    "1e-300",
    "0x7fffffffffffffff",
    "[[fiber]]",
    "[fiber]",
    "[time]",
    "[flow]",
    "[",
    "]",
    "{",
    "}",
    "=",
    ",",
    "\"",
    "'",
    "\"\"\"",
    "#",
    "\n",
    "\r",
    "\t",
    "\u{feff}",
    "1979-05-27",
    "true",
    "[1e200, 1e200, 1e200]",
    "[0, 0, 0]",
    "segments = 100000",
    "segments = 3\njoint_angles = [[1e300, 1e300], [0, 0]]",
    "curvature_radius = 1e-300",
    "dt = 1e-9",
    "write_interval = 1e-5",
];

fn mutate(text: &str, rng: &mut SeededRng) -> String {
    let pick = |rng: &mut SeededRng, n: usize| (rng.next_u64() % n.max(1) as u64) as usize;
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let edits = 1 + pick(rng, 4);
    for _ in 0..edits {
        if lines.is_empty() {
            lines.push(String::new());
        }
        let i = pick(rng, lines.len());
        match pick(rng, 8) {
            0 => {
                lines.remove(i);
            }
            1 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            2 => {
                let j = pick(rng, lines.len());
                lines.swap(i, j);
            }
            3 => {
                // The value of a `key = value` line replaced by a token.
                if let Some(eq) = lines[i].find('=') {
                    let t = TOKENS[pick(rng, TOKENS.len())];
                    lines[i] = format!("{}= {t}", &lines[i][..eq]);
                }
            }
            4 => {
                // A token inserted at a character boundary.
                let l = &lines[i];
                let mut at = pick(rng, l.len() + 1);
                while !l.is_char_boundary(at) {
                    at -= 1;
                }
                let t = TOKENS[pick(rng, TOKENS.len())];
                lines[i] = format!("{}{t}{}", &l[..at], &l[at..]);
            }
            5 => {
                // One byte changed to a printable ASCII character.
                let mut bytes = lines[i].clone().into_bytes();
                if !bytes.is_empty() {
                    let at = pick(rng, bytes.len());
                    if bytes[at].is_ascii() {
                        bytes[at] = 32 + (rng.next_u64() % 95) as u8;
                    }
                }
                lines[i] = String::from_utf8(bytes).unwrap_or_default();
            }
            6 => {
                // A number scaled by a huge or tiny factor.
                let l = lines[i].clone();
                if let Some(eq) = l.find('=') {
                    let v = l[eq + 1..].split('#').next().unwrap_or("").trim();
                    if let Ok(x) = v.parse::<f64>() {
                        let e = pick(rng, 617) as i32 - 308;
                        lines[i] = format!("{}= {:e}", &l[..eq], x * 10f64.powi(e));
                    }
                }
            }
            _ => {
                // Another tutorial's line.
                let (_, other) = TUTORIALS[pick(rng, TUTORIALS.len())];
                let o: Vec<&str> = other.lines().collect();
                lines.insert(i, o[pick(rng, o.len())].to_string());
            }
        }
    }
    let mut s = lines.join("\n");
    s.push('\n');
    s
}

/// True if the report prints a non-finite number (`NaN`, `inf` as a number).
fn has_non_finite(report: &str) -> bool {
    report.contains("NaN")
        || report
            .split(|c: char| !(c.is_ascii_alphanumeric() || c == '.' || c == '-'))
            .any(|w| w.trim_start_matches('-') == "inf")
}

#[derive(Debug, Default)]
struct Totals {
    mutants: usize,
    rejected_by_parse: usize,
    rejected_by_core: usize,
    checked: usize,
}

#[test]
fn mutants_of_the_tutorial_scenes_never_panic_hang_or_print_non_finite_numbers() {
    const MUTANTS_PER_SCENE: usize = 5000;
    let start = Instant::now();
    let mut totals = Totals::default();
    let mut slowest = Duration::ZERO;
    for (k, (name, text)) in TUTORIALS.iter().enumerate() {
        let mut rng = SeededRng::new(0x5ce7e + k as u64);
        for m in 0..MUTANTS_PER_SCENE {
            let mutant = mutate(text, &mut rng);
            let t0 = Instant::now();
            let outcome = std::panic::catch_unwind(|| match Scene::parse(&mutant) {
                Err(e) => Err((true, e.to_string())),
                Ok(scene) => match scene.build_cloud() {
                    Err(e) => Err((false, e.to_string())),
                    Ok(cloud) => Ok(crate::check_report(Path::new(name), &scene, &cloud)),
                },
            });
            let took = t0.elapsed();
            slowest = slowest.max(took);
            assert!(
                took < Duration::from_secs(5),
                "{name} mutant {m} took {took:?}:\n{mutant}"
            );
            totals.mutants += 1;
            match outcome {
                Err(_) => panic!("{name} mutant {m} panicked:\n{mutant}"),
                Ok(Err((parse, message))) => {
                    assert!(!message.contains('\n'), "two lines: {message}");
                    assert!(!message.is_empty());
                    if parse {
                        totals.rejected_by_parse += 1;
                    } else {
                        totals.rejected_by_core += 1;
                    }
                }
                Ok(Ok(report)) => {
                    assert!(
                        !has_non_finite(&report),
                        "{name} mutant {m}: non-finite number in the report:\n{report}\n{mutant}"
                    );
                    totals.checked += 1;
                }
            }
        }
    }
    println!(
        "fuzz: {totals:?} in {:.2} s (slowest mutant {slowest:?})",
        start.elapsed().as_secs_f64()
    );
    assert_eq!(totals.mutants, TUTORIALS.len() * MUTANTS_PER_SCENE);
    // The mutants reach every stage.
    assert!(totals.rejected_by_parse > 0 && totals.rejected_by_core > 0 && totals.checked > 0);
    assert!(start.elapsed() < Duration::from_secs(60));
}

#[test]
fn the_non_finite_detector_detects() {
    assert!(has_non_finite("limit NaN s"));
    assert!(has_non_finite("dt inf s"));
    assert!(has_non_finite("[-inf, 0]"));
    assert!(!has_non_finite("inertial relaxation: none; info"));
}
