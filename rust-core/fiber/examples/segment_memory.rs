//! Memory of the core per segment: the growth of the resident set when a cloud of fibres is
//! built and stepped once, divided by its segments (Linux: `/proc/self/statm`). An input of the
//! scaling model in `docs/coupled-performance.md`.
//!
//! `cargo run --release -p fiberfoam-core --example segment_memory [FIBRES]` (default 100 000
//! fibres of 10 segments, the fibre of the shear-box tutorials).
use fiberfoam_core::{AnalyticFlow, Cloud, CloudParams, FiberSpec, SegmentState, Vec3};

/// Resident set size of this process, bytes.
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_else(|e| {
        eprintln!("segment_memory: cannot read /proc/self/statm ({e}): Linux only");
        std::process::exit(1);
    });
    let pages: usize = statm
        .split_whitespace()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| {
            eprintln!("segment_memory: unexpected /proc/self/statm: {statm}");
            std::process::exit(1);
        });
    // The page size of Linux on x86-64 and aarch64 (4 KiB)
    pages * 4096
}

fn main() {
    let fibres: usize = match std::env::args().nth(1) {
        None => 100_000,
        Some(a) => a.parse().unwrap_or_else(|_| {
            eprintln!("segment_memory: FIBRES must be a positive integer, got '{a}'");
            std::process::exit(2);
        }),
    };
    let segments = 10;
    let before = resident_bytes();
    let mut cloud = Cloud::new(CloudParams::paper()).unwrap();
    for k in 0..fibres {
        let a = k as f64 * 0.7;
        // The fibre of tutorials/shearBox: L = 1.4 mm, d = 7.8 um, E = 2 GPa
        let mut spec = FiberSpec::straight(segments, 1.4e-3, 7.8e-6);
        spec.youngs_modulus = 2e9;
        spec.centre = Vec3::new(a.sin(), a.cos(), (0.3 * a).sin()) * 4e-3;
        spec.direction = Vec3::new(a.cos(), a.sin(), 0.3 * (2.0 * a).sin());
        cloud.add_fiber(&spec).unwrap();
    }
    let built = resident_bytes();
    cloud
        .step(1e-3, &AnalyticFlow::Shear { shear_rate: 4.69 })
        .unwrap();
    let stepped = resident_bytes();
    let n = (fibres * segments) as f64;
    println!(
        "{fibres} fibres of {segments} segments ({} segments)",
        fibres * segments
    );
    println!(
        "resident set growth: {:.0} bytes per segment built, {:.0} after one step",
        (built.saturating_sub(before)) as f64 / n,
        (stepped.saturating_sub(before)) as f64 / n
    );
    println!(
        "segment state (position, frame, velocity, angular velocity): {} bytes; \
         the fibre keeps it twice (current and saved for a retried sub-step)",
        std::mem::size_of::<SegmentState>()
    );
    println!(
        "fibre specification (what a fibre handed to another owner needs besides its states): \
         {} bytes",
        std::mem::size_of::<FiberSpec>()
    );
}
