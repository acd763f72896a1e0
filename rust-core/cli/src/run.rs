//! `fiberfoam run`: the time loop, the writes and the summary.

use crate::progress::Progress;
use crate::scene::Scene;
use fiberfoam_core::Cloud;
use fiberfoam_output::{write_vtk, CsvWriter};
use std::fmt::Write as _;
use std::fs;
use std::io;
use std::path::Path;
use std::time::{Duration, Instant};

/// The VTK series name in the output directory.
pub const VTK_NAME: &str = "fibers";

/// Why a run stopped.
#[derive(Debug)]
pub enum RunError {
    /// The run failed: a core error during a step, or an output error (exit status 1).
    Failed(String),
}

/// Counters of a run.
#[derive(Clone, Debug, Default)]
pub struct Stats {
    pub steps: u64,
    /// Sub-steps summed over fibres.
    pub substeps: u64,
    /// Sub-steps times segments, summed over fibres.
    pub segment_substeps: u64,
    /// Largest sub-step count of a fibre in one step.
    pub max_substeps: u32,
    pub writes: usize,
    /// Time of the last write, s.
    pub last_write: f64,
    pub stepping: Duration,
    pub output: Duration,
    pub wall: Duration,
}

struct Writer<'a> {
    out: &'a Path,
    csv: CsvWriter,
    /// `contacts.csv`, when contacts are on.
    contacts: Option<io::BufWriter<fs::File>>,
    /// `stress.csv` and the box volume, m3, when the scene has a periodic `[box]`.
    stress: Option<(io::BufWriter<fs::File>, f64)>,
}

/// The header of `stress.csv` (a periodic `[box]`): time s; active fibres; the suspension's
/// extra stress, Pa: the sum of the fibres' stresslets (the `stresslet_*` columns of
/// `fibers.csv`) over the box volume Lx Ly Lz, in OpenFOAM's symmTensor order. The full
/// symmetric moment: its deviatoric part is the particle stress of rheology (the off-diagonal
/// components are the same in both); in the shear `(g y, 0, 0)` the fibres' extra viscosity is
/// `extra_stress_xy / g`.
pub const STRESS_CSV_HEADER: &str = "time,fibers,extra_stress_xx,extra_stress_xy,\
extra_stress_xz,extra_stress_yy,extra_stress_yz,extra_stress_zz";

/// The suspension's extra stress of the active fibres in a box of `volume` m3, Pa
/// ([`STRESS_CSV_HEADER`]), and the number of fibres.
pub fn extra_stress(cloud: &Cloud, volume: f64) -> Result<([f64; 6], usize), String> {
    let mut sum = [0.0; 6];
    let mut n = 0;
    for f in cloud.active_fibers() {
        let d = cloud.diagnostics(f).map_err(|e| e.to_string())?;
        for (a, b) in sum.iter_mut().zip(d.stresslet) {
            *a += b;
        }
        n += 1;
    }
    Ok((sum.map(|s| s / volume), n))
}

/// The header of `contacts.csv` (contacts on): time s; touching pairs; overlapping pairs (gap
/// below -1e-4 d); the smallest gap, m; over the last step the pairs carrying a force, the sum
/// of the normal forces, N, and of the friction forces' magnitudes, N; the passes of the
/// constraint iteration.
pub const CONTACTS_CSV_HEADER: &str =
    "time,touching,overlapping,min_gap,force_pairs,normal_force,friction_force,passes";

impl Writer<'_> {
    fn write(&mut self, cloud: &Cloud, time: f64, stats: &mut Stats) -> Result<(), RunError> {
        let start = Instant::now();
        self.csv
            .write(cloud, time)
            .map_err(|e| RunError::Failed(format!("writing fibers.csv: {e}")))?;
        write_vtk(cloud, self.out, VTK_NAME, time)
            .map_err(|e| RunError::Failed(format!("writing the VTK series: {e}")))?;
        if let Some(out) = &mut self.contacts {
            use std::io::Write as _;
            let failed = |e: String| RunError::Failed(format!("writing contacts.csv: {e}"));
            let census = cloud.contact_census().map_err(|e| failed(e.to_string()))?;
            let last = cloud.contact_step_summary();
            writeln!(
                out,
                "{time:?},{},{},{:e},{},{:e},{:e},{}",
                census.touching,
                census.overlapping,
                census.min_gap,
                last.pairs,
                last.normal_force,
                last.friction_force,
                last.passes
            )
            .and_then(|()| out.flush())
            .map_err(|e| failed(e.to_string()))?;
        }
        if let Some((out, volume)) = &mut self.stress {
            use std::io::Write as _;
            let failed = |e: String| RunError::Failed(format!("writing stress.csv: {e}"));
            let (sigma, n) = extra_stress(cloud, *volume).map_err(failed)?;
            write!(out, "{time:?},{n}").map_err(|e| failed(e.to_string()))?;
            for c in sigma {
                write!(out, ",{c:e}").map_err(|e| failed(e.to_string()))?;
            }
            writeln!(out)
                .and_then(|()| out.flush())
                .map_err(|e| failed(e.to_string()))?;
        }
        stats.writes += 1;
        stats.last_write = time;
        stats.output += start.elapsed();
        Ok(())
    }
}

/// Runs `scene` from its `cloud` and writes into `dir` (the staging directory; `out` is where
/// the files will be, for messages). Returns the counters, also of a failed run (with the
/// error).
pub fn run(
    scene: &Scene,
    cloud: Cloud,
    scene_text: &str,
    dir: &Path,
    out: &Path,
    show_progress: bool,
) -> (Stats, Result<(), RunError>) {
    let mut stats = Stats::default();
    let wall = Instant::now();
    let result = run_inner(
        scene,
        cloud,
        scene_text,
        dir,
        out,
        show_progress,
        &mut stats,
    );
    stats.wall = wall.elapsed();
    (stats, result)
}

fn run_inner(
    scene: &Scene,
    mut cloud: Cloud,
    scene_text: &str,
    dir: &Path,
    out: &Path,
    show_progress: bool,
    stats: &mut Stats,
) -> Result<(), RunError> {
    let io_err = |what: &str, p: &Path, e: io::Error| {
        RunError::Failed(format!("{what} {}: {e}", p.display()))
    };
    let copy = dir.join("scene.toml");
    fs::write(&copy, scene_text).map_err(|e| io_err("writing", &copy, e))?;
    let csv_path = dir.join("fibers.csv");
    let contacts_on = cloud.params().contacts.on();
    let csv = if contacts_on {
        CsvWriter::create_with_contacts(&csv_path)
    } else {
        CsvWriter::create(&csv_path)
    }
    .map_err(|e| io_err("creating", &csv_path, e))?;
    let contacts = if contacts_on {
        use std::io::Write as _;
        let path = dir.join("contacts.csv");
        let mut w =
            io::BufWriter::new(fs::File::create(&path).map_err(|e| io_err("creating", &path, e))?);
        writeln!(w, "{CONTACTS_CSV_HEADER}").map_err(|e| io_err("writing", &path, e))?;
        Some(w)
    } else {
        None
    };
    if contacts_on {
        if let Ok(c) = cloud.contact_census() {
            eprintln!(
                "contacts: {} pairs touching and {} overlapping at the start (the overlaps are \
                 pushed apart by the first steps)",
                c.touching, c.overlapping
            );
        }
    }
    // The stresslets in fibers.csv (and stress.csv): recorded from the first step on.
    cloud.record_stresslets(true);
    let stress = match &scene.contact_box {
        Some(b) => {
            use std::io::Write as _;
            let path = dir.join("stress.csv");
            let mut w = io::BufWriter::new(
                fs::File::create(&path).map_err(|e| io_err("creating", &path, e))?,
            );
            writeln!(w, "{STRESS_CSV_HEADER}").map_err(|e| io_err("writing", &path, e))?;
            Some((w, b.size.x * b.size.y * b.size.z))
        }
        None => None,
    };
    let mut writer = Writer {
        out: dir,
        csv,
        contacts,
        stress,
    };
    writer.write(&cloud, 0.0, stats)?;

    // Segments per fibre, when all fibres have the same count (the common case): then the
    // segment sub-steps follow from the step report without asking each fibre.
    let sizes: Vec<usize> = cloud
        .active_fibers()
        .map(|f| cloud.segments(f).map_or(0, |s| s.len()))
        .collect();
    let uniform = sizes
        .first()
        .copied()
        .filter(|&n| sizes.iter().all(|&m| m == n));

    let dt = scene.time.dt;
    let mut progress = Progress::new(show_progress, scene.time.end);
    let mut t = 0.0;
    for tw in scene.time.write_times() {
        let t0 = t;
        let mut k: u64 = 1;
        while t < tw {
            // Step times are t0 + k dt, the last one shortened to land on the write time; a
            // remainder below 1e-9 dt (round-off) is merged into the step before it.
            let mut target = t0 + k as f64 * dt;
            if target > tw - 1e-9 * dt {
                target = tw;
            }
            let h = target - t;
            let start = Instant::now();
            let report = cloud.step(h, &scene.flow);
            stats.stepping += start.elapsed();
            let report = match report {
                Ok(r) => r,
                Err(e) => {
                    progress.finish();
                    return Err(RunError::Failed(format!(
                        "step {} from t = {t:?} s to {target:?} s failed: {e}; {} holds the \
                         output up to t = {:?} s",
                        stats.steps + 1,
                        out.display(),
                        stats.last_write
                    )));
                }
            };
            cloud.set_time(target);
            t = target;
            k += 1;
            stats.steps += 1;
            stats.substeps += report.total_substeps;
            stats.max_substeps = stats.max_substeps.max(report.max_substeps);
            stats.segment_substeps += match uniform {
                Some(n) => report.total_substeps * n as u64,
                None => cloud
                    .active_fibers()
                    .zip(&sizes)
                    .map(|(f, &n)| {
                        cloud
                            .diagnostics(f)
                            .map_or(0, |d| u64::from(d.substeps) * n as u64)
                    })
                    .sum(),
            };
            progress.update(t);
        }
        if let Err(e) = writer.write(&cloud, tw, stats) {
            progress.finish();
            return Err(e);
        }
    }
    progress.finish();
    Ok(())
}

/// The summary of a run, as printed and written to `summary.txt`.
pub fn summary(
    scene: &Scene,
    scene_path: &Path,
    out: &Path,
    stats: &Stats,
    result: &Result<(), RunError>,
) -> String {
    let mut s = String::new();
    let segments: usize = scene.fibers.iter().map(|f| f.spec.segments).sum();
    let _ = writeln!(s, "fiberfoam {} run summary", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(s, "scene:              {}", scene_path.display());
    let _ = writeln!(s, "output:             {}", out.display());
    let _ = writeln!(
        s,
        "fibres:             {} ({segments} segments)",
        scene.fibers.len()
    );
    let _ = writeln!(
        s,
        "time:               0 to {:?} s, dt = {:?} s, write interval {:?} s",
        scene.time.end, scene.time.dt, scene.time.write_interval
    );
    let _ = writeln!(s, "steps:              {}", stats.steps);
    let _ = writeln!(
        s,
        "sub-steps:          {} summed over fibres (at most {} per step for one fibre)",
        stats.substeps, stats.max_substeps
    );
    let _ = writeln!(
        s,
        "segment-steps:      {} (sub-steps x segments)",
        stats.segment_substeps
    );
    let stepping = stats.stepping.as_secs_f64();
    let rate = if stepping > 0.0 {
        stats.segment_substeps as f64 / stepping
    } else {
        0.0
    };
    let _ = writeln!(
        s,
        "wall time:          {:.3} s (stepping {:.3} s, output {:.3} s)",
        stats.wall.as_secs_f64(),
        stepping,
        stats.output.as_secs_f64()
    );
    if rate > 0.0 {
        let _ = writeln!(
            s,
            "segment-steps/s:    {rate:.4e} ({:.4} us per segment-step)",
            1e6 / rate
        );
    }
    let _ = writeln!(
        s,
        "writes:             {} (last at t = {:?} s): fibers.csv, {VTK_NAME}.vtp.series{}",
        stats.writes,
        stats.last_write,
        if scene.contact_box.is_some() {
            ", stress.csv"
        } else {
            ""
        }
    );
    match result {
        Ok(()) => {
            let _ = writeln!(s, "status:             ok");
        }
        Err(RunError::Failed(m)) => {
            let _ = writeln!(s, "status:             failed: {m}");
        }
    }
    s
}
