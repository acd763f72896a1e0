//! Golden outputs of the standalone tutorials: `fibers.csv` of each scene in
//! `tutorials/standalone/`, compared byte for byte with the file an earlier version wrote
//! (`tests/golden/`). The CSV's numbers are shortest round-trip representations, so any change
//! of a result shows. Regenerate after an intended change with
//! `FIBERFOAM_BLESS_GOLDEN=1 cargo test -p fiberfoam-cli --test golden`, and say which scenes
//! changed and by how much.

use std::fs;
use std::path::PathBuf;
use std::process::Command;

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs `tutorials/standalone/<scene>.toml` with its rows written every `write_interval`
/// seconds (the springy and snake-like scenes write every step; a coarser series keeps the
/// golden files small, the steps are the same) and returns its `fibers.csv`.
fn run_scene(scene: &str, write_interval: Option<&str>) -> String {
    let source =
        fs::read_to_string(repo().join(format!("tutorials/standalone/{scene}.toml"))).unwrap();
    let text = match write_interval {
        None => source,
        Some(w) => {
            let line = source
                .lines()
                .find(|l| l.starts_with("write_interval"))
                .expect("the scene sets write_interval");
            source.replace(line, &format!("write_interval = {w}"))
        }
    };
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("golden-{scene}"));
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    let path = dir.join("scene.toml");
    fs::write(&path, text).unwrap();
    let out = dir.join("out");
    let status = Command::new(env!("CARGO_BIN_EXE_fiberfoam"))
        .args([
            "run",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        status.status.success(),
        "{scene}: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    fs::read_to_string(out.join("fibers.csv")).unwrap()
}

fn check(scene: &str, write_interval: Option<&str>) {
    let csv = run_scene(scene, write_interval);
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{scene}.fibers.csv"));
    if std::env::var_os("FIBERFOAM_BLESS_GOLDEN").is_some() {
        fs::create_dir_all(path.parent().unwrap()).unwrap();
        fs::write(&path, &csv).unwrap();
        return;
    }
    let expected = fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless to create it)", path.display()));
    if csv != expected {
        let row = csv
            .lines()
            .zip(expected.lines())
            .position(|(a, b)| a != b)
            .unwrap_or(csv.lines().count().min(expected.lines().count()));
        panic!(
            "{scene}: fibers.csv differs from {} from row {} on:\n  now:    {}\n  golden: {}",
            path.display(),
            row + 1,
            csv.lines().nth(row).unwrap_or("(none)"),
            expected.lines().nth(row).unwrap_or("(none)")
        );
    }
}

#[test]
fn shear_scene() {
    check("shear", None);
}

#[test]
fn springy_scene() {
    check("springy", Some("0.5"));
}

#[test]
fn snake_like_scene() {
    check("snakeLike", Some("0.5"));
}
