//! Seeded benchmark of the fibre step: prints segment-steps per second.
//!
//! `cargo bench -p fiberfoam-core --bench fiber_step` runs
//! 1. 1000 fibres of 20 segments in shear on one thread and on all threads;
//! 2. the cost per segment-step for N = 5 ... 200 segments (it must stay flat: the step is O(N)),
//!    with implicit bending (the default) and explicit bending (the paper's scheme);
//! 3. the cost of each optional term (inertia, inertial drag, twisting, gravity) on and off;
//! 4. the cost per segment-step with each hydrodynamics option (slender_body, segments);
//! 5. the tutorial's fibre (tutorials/shearBox/rigid) at pisoFoam's step of 0.05 s with each
//!    bending scheme: the core's time per solver step, warm (the same fibre stepped again and
//!    again), to set beside the in-run figure of `tools/bench-fibre-cost.sh`.
//!
//! Cases 1 to 4 take one sub-step per step (dt at the fibres' explicit elastic limit times the
//! safety, the same for both bending schemes), so the figures are per segment and sub-step.

use fiberfoam_core::{
    AnalyticFlow, Bending, Cloud, CloudParams, EquilibriumShape, FiberSpec, Hydrodynamics,
    InertialDrag, Vec3,
};
use fiberfoam_reference::SeededRng;
use std::time::Instant;

fn cloud(params: CloudParams, fibers: usize, segments: usize, seed: u64) -> Cloud {
    let mut rng = SeededRng::new(seed);
    let mut c = Cloud::new(params).unwrap();
    for _ in 0..fibers {
        // Segment aspect ratio 10 whatever N, so that every case is a valid, flexible fibre.
        let d = 1e-5;
        let mut spec = FiberSpec::straight(segments, 10.0 * d * segments as f64, d);
        spec.youngs_modulus = 1e9;
        spec.centre = Vec3::new(
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 1.0),
        ) * 1e-2;
        spec.direction = Vec3::new(
            rng.uniform(0.0, 1.0) - 0.5,
            rng.uniform(0.0, 1.0) - 0.5,
            rng.uniform(0.0, 1.0) - 0.5,
        );
        c.add_fiber(&spec).unwrap();
    }
    c
}

/// Nanoseconds per segment-step, and segment-steps per second.
fn measure(mut c: Cloud, min_segment_steps: f64) -> (f64, f64) {
    let flow = AnalyticFlow::Shear { shear_rate: 10.0 };
    let p = *c.params();
    let dt = (0..c.fiber_count())
        .map(|f| {
            let l = c.time_step_limits(f).unwrap();
            l.explicit_bending.min(l.twisting)
        })
        .fold(f64::INFINITY, f64::min)
        .min(1e-3)
        * p.substepping.safety;
    let segments = c.active_segment_count() as f64;
    let steps = (min_segment_steps / segments).ceil().max(3.0) as usize;
    let (secs, sub) = timed_steps(&mut c, dt, &flow, 1, steps);
    let seg_steps = sub as f64 / c.fiber_count() as f64 * segments;
    (secs * 1e9 / seg_steps, seg_steps / secs)
}

fn main() {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("fiberfoam-core step benchmark (seeded), {cores} cores available");
    println!();
    println!("1000 fibres x 20 segments, simple shear, default physics:");
    for threads in [1, 0] {
        let p = CloudParams {
            threads,
            ..Default::default()
        };
        let (ns, rate) = measure(cloud(p, 1000, 20, 1), 2e7);
        let label = if threads == 1 {
            "1 thread".to_string()
        } else {
            format!("{cores} threads")
        };
        println!("  {label:>10}: {ns:7.1} ns per segment-step, {rate:.3e} segment-steps/s");
    }
    println!();
    println!("cost against segments per fibre (1 thread, 1e7 segment-steps each), ns per");
    println!("segment-sub-step with implicit and explicit bending:");
    println!(
        "  {:>5} {:>8} {:>10} {:>10} {:>7}",
        "N", "fibres", "implicit", "explicit", "ratio"
    );
    for n in [5, 10, 20, 50, 100, 200] {
        let fibers = (20_000 / n).max(1);
        let scheme = |bending: Bending| {
            let mut p = CloudParams::paper();
            p.physics.bending = bending;
            measure(cloud(p, fibers, n, 2), 1e7).0
        };
        let (implicit, explicit) = (scheme(Bending::Implicit), scheme(Bending::Explicit));
        println!(
            "  {n:>5} {fibers:>8} {implicit:>10.1} {explicit:>10.1} {:>7.2}",
            implicit / explicit
        );
    }
    println!();
    println!("cost of each optional term (1000 x 20, 1 thread):");
    let base = CloudParams {
        physics: fiberfoam_core::Physics {
            inertia: false,
            inertial_drag: InertialDrag::Off,
            twisting: false,
            gravity: None,
            ..Default::default()
        },
        ..Default::default()
    };
    let (ns0, _) = measure(cloud(base, 1000, 20, 3), 1e7);
    println!("  {:<28} {ns0:7.1} ns", "all optional terms off");
    type Switch = fn(&mut CloudParams);
    let cases: [(&str, Switch); 5] = [
        ("inertia on", |p| p.physics.inertia = true),
        ("inertial drag on", |p| {
            p.physics.inertial_drag = InertialDrag::On
        }),
        ("inertial drag auto", |p| {
            p.physics.inertial_drag = InertialDrag::Auto
        }),
        ("twisting on", |p| p.physics.twisting = true),
        ("gravity on", |p| {
            p.physics.gravity = Some(Vec3::new(0.0, -9.81, 0.0))
        }),
    ];
    for (name, set) in cases {
        let mut p = base;
        set(&mut p);
        let (ns, _) = measure(cloud(p, 1000, 20, 3), 1e7);
        println!("  {name:<28} {ns:7.1} ns ({:+.1} ns)", ns - ns0);
    }
    println!();
    println!("cost per segment-step with each hydrodynamics option (1000 x 20, 1 thread):");
    let mut costs = Vec::new();
    for (label, h) in [
        ("segments (the paper's)", Hydrodynamics::Segments),
        ("slender_body", Hydrodynamics::SlenderBody),
    ] {
        let mut p = CloudParams::default();
        p.physics.hydrodynamics = h;
        let (ns, _) = measure(cloud(p, 1000, 20, 4), 1e7);
        println!("  {label:<28} {ns:7.1} ns");
        costs.push(ns);
    }
    println!(
        "  {:<28} {:7.3}",
        "slender_body / segments",
        costs[1] / costs[0]
    );
    println!();
    println!("the tutorial's fibre (shearBox/rigid: N = 10, E = 2 GPa, shear 4.69 1/s) at");
    println!("pisoFoam's step of 0.05 s, warm:");
    for (label, bending) in [
        ("implicit", Bending::Implicit),
        ("explicit", Bending::Explicit),
    ] {
        let (us, substeps) = tutorial_step(bending);
        println!("  {label:<10} {us:9.1} us per step, {substeps:.0} sub-steps per step");
    }
}

/// Microseconds per 0.05 s step of the tutorial's fibre, and its sub-steps per step.
fn tutorial_step(bending: Bending) -> (f64, f64) {
    let mut p = CloudParams::default();
    p.physics.hydrodynamics = Hydrodynamics::Segments;
    p.physics.bending = bending;
    let mut c = Cloud::new(p).unwrap();
    let mut spec = FiberSpec::straight(10, 1.4e-3, 7.8e-6);
    spec.density = 1380.0;
    spec.youngs_modulus = 2e9;
    spec.shape = EquilibriumShape::Arc { radius: 0.14 };
    spec.bend_plane_normal = Some(Vec3::new(0.0, 0.0, 1.0));
    c.add_fiber(&spec).unwrap();
    let flow = AnalyticFlow::Shear { shear_rate: 4.69 };
    let steps = if bending == Bending::Implicit {
        4000
    } else {
        200
    };
    let (secs, sub) = timed_steps(&mut c, 0.05, &flow, 20, steps);
    (secs * 1e6 / steps as f64, sub as f64 / steps as f64)
}

/// Seconds taken by `steps` steps of `dt` after `warm_up` untimed ones, and the sub-steps
/// the timed steps took (summed over the fibres).
fn timed_steps(
    c: &mut Cloud,
    dt: f64,
    flow: &AnalyticFlow,
    warm_up: usize,
    steps: usize,
) -> (f64, u64) {
    for _ in 0..warm_up {
        c.step(dt, flow).unwrap();
    }
    let start = Instant::now();
    let mut sub = 0u64;
    for _ in 0..steps {
        sub += c.step(dt, flow).unwrap().total_substeps;
    }
    (start.elapsed().as_secs_f64(), sub)
}
