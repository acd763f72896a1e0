//! Shared pieces of the reports: CPU and wall clocks, a seeded generator, markdown tables,
//! machine information, and the fibre scenes and measurements several reports use.

use fiberfoam_core::{
    AnalyticFlow, Cloud, CloudParams, Error, FiberSpec, Mat3, SegmentState, Vec3,
};
use std::time::Instant;

/// CPU time of this process (all threads), s: `clock_gettime(CLOCK_PROCESS_CPUTIME_ID)`.
pub fn process_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant libc defines.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    if rc != 0 {
        return f64::NAN;
    }
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

/// Process CPU time and wall time since creation.
pub struct Stopwatch {
    cpu: f64,
    wall: Instant,
}

impl Stopwatch {
    pub fn start() -> Stopwatch {
        Stopwatch {
            cpu: process_cpu_seconds(),
            wall: Instant::now(),
        }
    }
    /// (CPU seconds, wall seconds).
    pub fn elapsed(&self) -> (f64, f64) {
        (
            process_cpu_seconds() - self.cpu,
            self.wall.elapsed().as_secs_f64(),
        )
    }
}

/// SplitMix64: small, seeded, reproducible.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A markdown table.
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = format!("| {} |\n|", header.join(" | "));
    for _ in header {
        s.push_str(" --- |");
    }
    s.push('\n');
    for r in rows {
        s.push_str(&format!("| {} |\n", r.join(" | ")));
    }
    s
}

/// `x` with 3 significant digits in exponent form.
pub fn e3(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.2e}")
    } else {
        format!("{x}")
    }
}

/// `x` with 3 significant digits, plain form where that reads well.
pub fn g3(x: f64) -> String {
    let a = x.abs();
    if !x.is_finite() {
        format!("{x}")
    } else if a == 0.0 {
        "0".to_string()
    } else if (0.01..1e4).contains(&a) {
        let digits = (2 - a.log10().floor() as i32).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{x:.2e}")
    }
}

/// What the reports say about the machine they ran on.
#[derive(Clone, Debug)]
pub struct RunInfo {
    pub command: String,
    pub quick: bool,
    pub load_before: String,
    pub load_after: String,
    pub cpu_model: String,
    pub cores: usize,
    pub date: String,
    pub commit: String,
    pub cpu_seconds: f64,
    pub wall_seconds: f64,
}

/// The 1, 5 and 15 minute load averages.
pub fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".to_string())
}

pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".to_string())
}

/// Today's date (UTC), yyyy-mm-dd.
pub fn utc_date() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() as i64)
        .unwrap_or(0);
    // Days to civil date (H. Hinnant's algorithm).
    let z = secs.div_euclid(86_400) + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!("{y:04}-{m:02}-{d:02}")
}

/// The checked-out commit, if git is there.
pub fn git_commit() -> String {
    std::process::Command::new("git")
        .args(["rev-parse", "--short", "HEAD"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".to_string())
}

impl RunInfo {
    /// The header every report starts with.
    pub fn header(&self, title: &str, report: &str) -> String {
        let quick = if self.quick {
            "\n**Quick run (`--quick`): reduced sweeps, not the committed figures.**\n"
        } else {
            ""
        };
        format!(
            "# {title}\n\n\
             Generated by `cargo run --release -p fiberfoam-reports -- {report}` on {date} \
             (commit {commit}).{quick}\n\
             Machine: {model}, {cores} cores shared with other jobs; load average (1, 5, 15 min) \
             {before} at the start, {after} at the end. Run times are process CPU time \
             (`clock_gettime(CLOCK_PROCESS_CPUTIME_ID)`, one thread), which other jobs disturb \
             less than wall time; wall time is listed too. This report took {cpu:.1} s CPU, \
             {wall:.1} s wall.\n\n",
            date = self.date,
            commit = self.commit,
            model = self.cpu_model,
            cores = self.cores,
            before = self.load_before,
            after = self.load_after,
            cpu = self.cpu_seconds,
            wall = self.wall_seconds,
        )
    }
}

/// A one-fibre cloud.
pub fn single(params: CloudParams, spec: &FiberSpec) -> Result<Cloud, Error> {
    let mut c = Cloud::new(params)?;
    c.add_fiber(spec)?;
    Ok(c)
}

/// Every number in the state of every fibre is finite.
pub fn state_is_finite(cloud: &Cloud) -> bool {
    (0..cloud.fiber_count()).all(|f| {
        cloud.segments(f).is_ok_and(|s| {
            s.iter().all(|st| {
                st.position
                    .iter()
                    .chain(st.frame.iter())
                    .chain(st.velocity.iter())
                    .chain(st.angular_velocity.iter())
                    .all(|v| v.is_finite())
            })
        })
    })
}

/// The in-plane (x-y) angle of the end-to-end vector of fibre 0.
pub fn in_plane_angle(cloud: &Cloud) -> f64 {
    let e = cloud
        .diagnostics(0)
        .map(|d| d.end_to_end)
        .unwrap_or(Vec3::x());
    e.y.atan2(e.x)
}

/// Jeffery's period of a spheroid of aspect ratio r in shear rate g.
pub fn jeffery_period(r: f64, shear_rate: f64) -> f64 {
    std::f64::consts::TAU * (r + 1.0 / r) / shear_rate
}

/// What an orbit-period run measured.
#[derive(Clone, Debug)]
pub struct PeriodRun {
    /// Time to turn by 2 pi from the start angle, s (None if not within the time allowed).
    pub period: Option<f64>,
    pub cpu: f64,
    pub wall: f64,
    /// Sub-steps actually taken (the effective time step is t / sub-steps).
    pub substeps: u64,
    pub effective_dt: f64,
    /// Largest joint bend angle seen, rad.
    pub max_bend: f64,
}

/// Runs fibre 0 of `cloud` in simple shear with requested step `dt` until its end-to-end vector
/// has turned by a full 2 pi from its START angle (interpolated between steps), or `t_max`.
pub fn run_period(
    cloud: &mut Cloud,
    shear_rate: f64,
    dt: f64,
    t_max: f64,
) -> Result<PeriodRun, Error> {
    let flow = AnalyticFlow::Shear { shear_rate };
    let clock = Stopwatch::start();
    let mut prev = in_plane_angle(cloud);
    let mut turned = 0.0;
    let mut t = 0.0;
    let mut substeps = 0u64;
    let mut max_bend = 0.0f64;
    let mut period = None;
    while t < t_max {
        let r = cloud.step(dt, &flow)?;
        substeps += r.total_substeps;
        t += dt;
        let a = in_plane_angle(cloud);
        let mut d = a - prev;
        if d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        } else if d < -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        let before = turned;
        turned += d;
        prev = a;
        max_bend = max_bend.max(cloud.diagnostics(0)?.max_bend_angle);
        // Shear (gamma_dot y, 0, 0) turns fibres clockwise: the angle decreases.
        if turned <= -std::f64::consts::TAU {
            let frac = (-std::f64::consts::TAU - before) / (turned - before);
            period = Some(t - dt + frac * dt);
            break;
        }
    }
    let (cpu, wall) = clock.elapsed();
    Ok(PeriodRun {
        period,
        cpu,
        wall,
        substeps,
        effective_dt: t / substeps.max(1) as f64,
        max_bend,
    })
}

/// The end points of fibre 0's segments (N+1 points).
pub fn end_points(cloud: &Cloud) -> Vec<Vec3> {
    let s = cloud.segments(0).expect("fibre 0");
    let l = cloud.segment_lengths(0).expect("fibre 0");
    let mut p = vec![s[0].position - s[0].axis() * (0.5 * l[0])];
    for (st, li) in s.iter().zip(l) {
        p.push(st.position + st.axis() * (0.5 * li));
    }
    p
}

/// The centre line of fibre 0 sampled at `m` equally spaced arc-length stations.
pub fn centre_line(cloud: &Cloud, m: usize) -> Vec<Vec3> {
    let p = end_points(cloud);
    let l = cloud.segment_lengths(0).expect("fibre 0");
    let total: f64 = l.iter().sum();
    let mut out = Vec::with_capacity(m);
    let mut seg = 0;
    let mut s0 = 0.0;
    for k in 0..m {
        let s = total * k as f64 / (m - 1) as f64;
        while seg + 1 < l.len() && s > s0 + l[seg] {
            s0 += l[seg];
            seg += 1;
        }
        let f = ((s - s0) / l[seg]).clamp(0.0, 1.0);
        out.push(p[seg] + (p[seg + 1] - p[seg]) * f);
    }
    out
}

/// A closed chain through the given segment axes, with its first end point at `start`; frames
/// are the rotations that take each original frame's z onto the new axis (minimal rotation).
pub fn chain_from_axes(
    original: &[SegmentState],
    lengths: &[f64],
    frames: &[Mat3],
    start: Vec3,
) -> Vec<SegmentState> {
    let mut p = start;
    original
        .iter()
        .zip(frames)
        .zip(lengths)
        .map(|((st, f), l)| {
            let z = f.column(2).into_owned();
            let centre = p + z * (0.5 * l);
            p += z * *l;
            SegmentState {
                position: centre,
                frame: *f,
                velocity: st.velocity,
                angular_velocity: st.angular_velocity,
            }
        })
        .collect()
}

/// Rotation by the rotation vector `phi` (Rodrigues).
pub fn rotation(phi: &Vec3) -> Mat3 {
    let angle = phi.norm();
    if angle < 1e-300 {
        return Mat3::identity();
    }
    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(*phi), angle).into_inner()
}

/// Turns every segment of fibre `fiber` by a random rotation vector (components uniform in
/// +-`amplitude` rad) and closes the chain again from the first end point: a seeded
/// perturbation of every bending and twisting mode.
pub fn perturb_fiber(
    cloud: &mut Cloud,
    fiber: usize,
    amplitude: f64,
    seed: u64,
) -> Result<(), Error> {
    let mut rng = Rng::new(seed);
    let states = cloud.segments(fiber)?.to_vec();
    let lengths = cloud.segment_lengths(fiber)?.to_vec();
    let frames: Vec<Mat3> = states
        .iter()
        .map(|s| {
            let phi = Vec3::new(
                rng.uniform(-amplitude, amplitude),
                rng.uniform(-amplitude, amplitude),
                rng.uniform(-amplitude, amplitude),
            );
            rotation(&phi) * s.frame
        })
        .collect();
    let start = states[0].position - states[0].axis() * (0.5 * lengths[0]);
    let new = chain_from_axes(&states, &lengths, &frames, start);
    cloud.restore_fiber(fiber, &new)
}

/// Least-squares slope of y against x.
pub fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    sxy / sxx
}

/// Median of a sample.
pub fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(|a, b| a.total_cmp(b));
    let n = s.len();
    if n == 0 {
        f64::NAN
    } else if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}
