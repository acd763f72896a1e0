//! The output directory of `fiberfoam run`: what it may write into, and how it replaces an
//! earlier run without destroying anything it did not write.
//!
//! - `--out` must be new, empty, or a directory an earlier run wrote (recognised by the manifest
//!   [`MANIFEST`], the list of the files that run wrote); `""` and paths inside an OpenFOAM case
//!   are refused. Replacing an earlier run needs `--force` and removes only the files it listed.
//! - A run writes into the staging directory [`STAGING`] inside `--out` and moves its files into
//!   place when it ends. A run that fails leaves an earlier run's files as they were (its own
//!   output up to the failure stays in the staging directory) and a summary saying it failed;
//!   a failed first run moves what it wrote into place, valid up to the failure.

use std::fs;
use std::io;
use std::path::{Component, Path, PathBuf};

/// The list of the files a run wrote, one name a line after the header line.
pub const MANIFEST: &str = ".fiberfoam-run";
/// Where a run writes before its files are moved into place.
pub const STAGING: &str = ".fiberfoam-partial";
const MANIFEST_HEADER: &str =
    "# fiberfoam run output: the files below were written by fiberfoam run";

/// An output directory ready for a run.
#[derive(Debug)]
pub struct OutputDir {
    out: PathBuf,
    staging: PathBuf,
    /// The files of the earlier run (to be replaced), if any.
    earlier: Option<Vec<String>>,
}

/// Why `--out` was refused (exit status 2).
#[derive(Debug)]
pub struct Refused(pub String);

/// The directories of an OpenFOAM case that the case itself writes or reads (besides the time
/// directories and `processor*`).
const CASE_DIRS: &[&str] = &[
    "VTK",
    "postProcessing",
    "system",
    "constant",
    "lagrangian",
    "dynamicCode",
];

/// The OpenFOAM case (a directory with `system/controlDict`) whose own files `dir` is among:
/// the case directory itself, its time directories, `processor*`, or one of [`CASE_DIRS`].
/// Other directories in a case (a `validation/` of one's own) are allowed.
fn case_owning(dir: &Path) -> Option<PathBuf> {
    let absolute = if dir.is_absolute() {
        dir.to_path_buf()
    } else {
        std::env::current_dir().ok()?.join(dir)
    };
    // Lexically normalised, then the longest existing ancestor resolved (symbolic links).
    let mut normal = PathBuf::new();
    for c in absolute.components() {
        match c {
            Component::ParentDir => {
                normal.pop();
            }
            Component::CurDir => {}
            other => normal.push(other),
        }
    }
    let mut existing = normal.as_path();
    while !existing.exists() {
        existing = existing.parent()?;
    }
    let resolved = fs::canonicalize(existing).ok()?;
    let rest = normal.strip_prefix(existing).ok()?;
    let full = resolved.join(rest);
    full.ancestors()
        .find(|a| {
            if !a.join("system").join("controlDict").is_file() {
                return false;
            }
            let Ok(rel) = full.strip_prefix(a) else {
                return false;
            };
            match rel.components().next() {
                None => true,
                Some(first) => {
                    let first = first.as_os_str().to_string_lossy();
                    CASE_DIRS.contains(&first.as_ref())
                        || first.starts_with("processor")
                        || first.parse::<f64>().is_ok()
                }
            }
        })
        .map(Path::to_path_buf)
}

/// Reads a manifest: the file names it lists (plain names only).
fn read_manifest(path: &Path) -> io::Result<Vec<String>> {
    let text = fs::read_to_string(path)?;
    let mut lines = text.lines();
    if lines.next() != Some(MANIFEST_HEADER) {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!("{} is not a fiberfoam manifest", path.display()),
        ));
    }
    Ok(lines
        .filter(|l| is_plain_name(l))
        .map(str::to_string)
        .collect())
}

fn is_plain_name(name: &str) -> bool {
    let p = Path::new(name);
    !name.is_empty()
        && name != MANIFEST
        && name != STAGING
        && p.components().count() == 1
        && matches!(p.components().next(), Some(Component::Normal(_)))
}

/// Writes `contents` to `path` through a temporary name in the same directory and a rename.
pub fn write_atomic(path: &Path, contents: &[u8]) -> io::Result<()> {
    let name = path.file_name().map_or_else(
        || std::ffi::OsString::from("file"),
        std::ffi::OsStr::to_os_string,
    );
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(&name);
    tmp_name.push(".tmp");
    let tmp = path.with_file_name(tmp_name);
    fs::write(&tmp, contents)?;
    fs::rename(&tmp, path).inspect_err(|_| {
        let _ = fs::remove_file(&tmp);
    })
}

impl OutputDir {
    /// Checks `out` and creates it and its staging directory. Nothing that exists is changed
    /// except an earlier run's staging directory.
    pub fn prepare(out: &Path, force: bool) -> Result<OutputDir, Refused> {
        let shown = out.display();
        if out.as_os_str().is_empty() {
            return Err(Refused(
                "--out \"\" names no directory; give a new or empty directory, or the output \
                 of an earlier fiberfoam run"
                    .into(),
            ));
        }
        if let Some(case) = case_owning(out) {
            return Err(Refused(format!(
                "--out {shown} is the OpenFOAM case {} or its own output (VTK/, postProcessing/, \
                 time or processor directories, system/, constant/): choose a directory outside \
                 them",
                case.display()
            )));
        }
        let mut earlier = None;
        if out.exists() {
            if !out.is_dir() {
                return Err(Refused(format!(
                    "--out {shown} exists and is not a directory"
                )));
            }
            let entries: Vec<String> = fs::read_dir(out)
                .map_err(|e| Refused(format!("--out {shown}: cannot list it: {e}")))?
                .filter_map(|e| e.ok())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .filter(|n| n != STAGING)
                .collect();
            if !entries.is_empty() {
                let manifest = out.join(MANIFEST);
                if !manifest.is_file() {
                    return Err(Refused(format!(
                        "--out {shown} is not empty and is not the output of a fiberfoam run \
                         (no {MANIFEST} in it): nothing is written into it; choose a new or \
                         empty directory"
                    )));
                }
                let listed =
                    read_manifest(&manifest).map_err(|e| Refused(format!("--out {shown}: {e}")))?;
                if !force {
                    return Err(Refused(format!(
                        "--out {shown} holds the output of an earlier fiberfoam run; add \
                         --force to replace it (only the {} files it lists in {MANIFEST} are \
                         removed)",
                        listed.len()
                    )));
                }
                earlier = Some(listed);
            }
        }
        let staging = out.join(STAGING);
        let created = fs::create_dir_all(out).and_then(|()| {
            if staging.exists() {
                fs::remove_dir_all(&staging)?;
            }
            fs::create_dir(&staging)
        });
        created.map_err(|e| Refused(format!("--out {shown}: cannot write into it: {e}")))?;
        Ok(OutputDir {
            out: out.to_path_buf(),
            staging,
            earlier,
        })
    }

    /// Whether a failed run leaves an earlier run's files in place (its own output then stays
    /// in the staging directory).
    pub fn keeps_earlier_on_failure(&self) -> bool {
        self.earlier.is_some()
    }

    /// Where the run writes.
    pub fn staging(&self) -> &Path {
        &self.staging
    }

    /// Ends a run: writes the summary and moves the run's files into place, unless the run
    /// failed and an earlier run's files are there (then those stay and the run's own output
    /// stays in the staging directory). Returns where the run's files are.
    pub fn finish(&self, succeeded: bool, summary: &str) -> io::Result<PathBuf> {
        if !succeeded && self.earlier.is_some() {
            write_atomic(&self.staging.join("summary.txt"), summary.as_bytes())?;
            write_atomic(&self.out.join("summary.txt"), summary.as_bytes())?;
            return Ok(self.staging.clone());
        }
        write_atomic(&self.staging.join("summary.txt"), summary.as_bytes())?;
        let mut names: Vec<String> = fs::read_dir(&self.staging)?
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| is_plain_name(n))
            .collect();
        names.sort();
        if let Some(earlier) = &self.earlier {
            for name in earlier {
                match fs::remove_file(self.out.join(name)) {
                    Err(e) if e.kind() != io::ErrorKind::NotFound => return Err(e),
                    _ => {}
                }
            }
        }
        let mut manifest = String::from(MANIFEST_HEADER);
        for n in &names {
            manifest.push('\n');
            manifest.push_str(n);
        }
        manifest.push('\n');
        // The manifest first: whatever happens next, the directory is recognised as a run's.
        write_atomic(&self.out.join(MANIFEST), manifest.as_bytes())?;
        for n in &names {
            fs::rename(self.staging.join(n), self.out.join(n))?;
        }
        fs::remove_dir(&self.staging)?;
        Ok(self.out.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("fiberfoam-outdir-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn refusals_name_the_reason() {
        let d = scratch("refuse");
        assert!(OutputDir::prepare(Path::new(""), true)
            .unwrap_err()
            .0
            .contains("\"\""));
        fs::write(d.join("notes.txt"), "mine").unwrap();
        let e = OutputDir::prepare(&d, true).unwrap_err().0;
        assert!(e.contains("not the output of a fiberfoam run"), "{e}");
        let case = d.join("case");
        fs::create_dir_all(case.join("system")).unwrap();
        fs::write(case.join("system/controlDict"), "").unwrap();
        let e = OutputDir::prepare(&case.join("VTK/fibers"), true)
            .unwrap_err()
            .0;
        assert!(e.contains("the OpenFOAM case"), "{e}");
        for bad in [
            "VTK/../x/../VTK",
            ".",
            "0.5",
            "processor0",
            "postProcessing/f",
        ] {
            let e = OutputDir::prepare(&case.join(bad), true).unwrap_err().0;
            assert!(e.contains("the OpenFOAM case"), "{bad}: {e}");
        }
        // A directory of one's own inside a case is allowed.
        OutputDir::prepare(&case.join("validation/output"), false).unwrap();
        assert_eq!(fs::read_to_string(d.join("notes.txt")).unwrap(), "mine");
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_rerun_replaces_only_the_listed_files() {
        let d = scratch("rerun");
        let out = d.join("out");
        let first = OutputDir::prepare(&out, false).unwrap();
        fs::write(first.staging().join("a.vtp"), "1").unwrap();
        fs::write(first.staging().join("b.vtp"), "1").unwrap();
        first.finish(true, "ok").unwrap();
        fs::write(out.join("mine.txt"), "keep").unwrap();
        let e = OutputDir::prepare(&out, false).unwrap_err().0;
        assert!(e.contains("--force"), "{e}");
        // A failed rerun keeps the earlier files; its summary says it failed.
        let failed = OutputDir::prepare(&out, true).unwrap();
        fs::write(failed.staging().join("a.vtp"), "2").unwrap();
        failed.finish(false, "failed").unwrap();
        assert_eq!(fs::read_to_string(out.join("a.vtp")).unwrap(), "1");
        assert_eq!(fs::read_to_string(out.join("b.vtp")).unwrap(), "1");
        assert_eq!(
            fs::read_to_string(out.join("summary.txt")).unwrap(),
            "failed"
        );
        // A successful rerun removes the listed files only.
        let second = OutputDir::prepare(&out, true).unwrap();
        fs::write(second.staging().join("a.vtp"), "3").unwrap();
        second.finish(true, "ok").unwrap();
        assert_eq!(fs::read_to_string(out.join("a.vtp")).unwrap(), "3");
        assert!(!out.join("b.vtp").exists());
        assert_eq!(fs::read_to_string(out.join("mine.txt")).unwrap(), "keep");
        assert!(!out.join(STAGING).exists());
        let listed = read_manifest(&out.join(MANIFEST)).unwrap();
        assert_eq!(listed, vec!["a.vtp", "summary.txt"]);
        fs::remove_dir_all(&d).unwrap();
    }
}
