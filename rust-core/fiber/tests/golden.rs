//! Golden outputs: scenes that between them switch on every term and every scheme of the step,
//! run with the code as it is, and compared byte for byte with the files in `tests/golden/`
//! that an earlier version wrote. A change of the step's arithmetic shows up here even where
//! every physics test still passes.
//!
//! Numbers are written with `{:e}`, Rust's shortest representation that reads back to the same
//! f64, so the text is exact. After a change that is meant to alter results, regenerate with
//! `FIBERFOAM_BLESS_GOLDEN=1 cargo test -p fiberfoam-core --test golden` and say in the commit
//! which outputs changed and by how much (the failure message prints the largest relative
//! difference).

use fiberfoam_core::*;
use fiberfoam_reference::SeededRng;
use std::fmt::Write;
use std::path::PathBuf;

/// When and what a scene writes: every `every` steps the cloud's report and each active
/// fibre's diagnostics; at the end every segment's state as well.
struct Run<'a> {
    dt: f64,
    steps: usize,
    every: usize,
    flow: &'a dyn Fn(&Cloud) -> AnalyticFlow,
    /// Applies the flow to the cloud: analytic, or sampled at the centres as the adapter does.
    sampled: bool,
}

fn vec(v: &Vec3) -> String {
    format!("{:e} {:e} {:e}", v.x, v.y, v.z)
}

fn write_fibers(out: &mut String, cloud: &Cloud, states: bool) {
    for f in cloud.active_fibers() {
        let d = cloud.diagnostics(f).unwrap();
        writeln!(
            out,
            "  fibre {f} substeps {} end_to_end {} length_error {:e} bend {:e} twist {:e}",
            d.substeps,
            vec(&d.end_to_end),
            d.length_error,
            d.max_bend_angle,
            d.max_twist_angle
        )
        .unwrap();
        if states {
            for (i, s) in cloud.segments(f).unwrap().iter().enumerate() {
                let fr = s.frame;
                writeln!(
                    out,
                    "    {i} x {} v {} w {} frame {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e} {:e}",
                    vec(&s.position),
                    vec(&s.velocity),
                    vec(&s.angular_velocity),
                    fr[0],
                    fr[1],
                    fr[2],
                    fr[3],
                    fr[4],
                    fr[5],
                    fr[6],
                    fr[7],
                    fr[8]
                )
                .unwrap();
            }
        }
    }
}

fn step(cloud: &mut Cloud, run: &Run) -> StepReport {
    let flow = (run.flow)(cloud);
    if !run.sampled {
        return cloud.step(run.dt, &flow).unwrap();
    }
    let n = cloud.active_segment_count();
    let mut centres = vec![0.0; 3 * n];
    cloud.segment_centres(&mut centres).unwrap();
    let (u0, l) = flow.as_linear();
    let mut velocity = Vec::with_capacity(3 * n);
    let mut gradient = Vec::with_capacity(9 * n);
    for c in centres.chunks(3) {
        let u = u0 + l * Vec3::new(c[0], c[1], c[2]);
        velocity.extend_from_slice(u.as_slice());
        for i in 0..3 {
            for j in 0..3 {
                gradient.push(l[(i, j)]);
            }
        }
    }
    let sampled = SampledFlow::new(&centres, &velocity, &gradient).unwrap();
    cloud.step(run.dt, &sampled).unwrap()
}

fn record(cloud: &mut Cloud, run: &Run) -> String {
    let mut out = String::new();
    writeln!(out, "time {:e}", cloud.time()).unwrap();
    write_fibers(&mut out, cloud, true);
    for k in 1..=run.steps {
        let report = step(cloud, run);
        if k % run.every == 0 || k == run.steps {
            writeln!(
                out,
                "time {:e} max_substeps {} total_substeps {}",
                report.time, report.max_substeps, report.total_substeps
            )
            .unwrap();
            write_fibers(&mut out, cloud, k == run.steps);
        }
    }
    out
}

fn golden_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.txt"))
}

/// The largest relative difference between the numbers of two texts of the same layout.
fn largest_relative_difference(a: &str, b: &str) -> f64 {
    let numbers = |s: &str| -> Vec<f64> {
        s.split_whitespace()
            .filter_map(|w| w.parse::<f64>().ok())
            .collect()
    };
    let (x, y) = (numbers(a), numbers(b));
    if x.len() != y.len() {
        return f64::INFINITY;
    }
    x.iter()
        .zip(&y)
        .map(|(p, q)| {
            let scale = p.abs().max(q.abs());
            if scale == 0.0 {
                0.0
            } else {
                (p - q).abs() / scale
            }
        })
        .fold(0.0, f64::max)
}

fn check(name: &str, text: &str) {
    let path = golden_path(name);
    if std::env::var_os("FIBERFOAM_BLESS_GOLDEN").is_some() {
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, text).unwrap();
        return;
    }
    let expected = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (bless to create it)", path.display()));
    if text != expected {
        let line = text
            .lines()
            .zip(expected.lines())
            .position(|(a, b)| a != b)
            .map_or(text.lines().count().min(expected.lines().count()), |l| l);
        panic!(
            "{name}: differs from {} from line {} on; largest relative difference {:e}",
            path.display(),
            line + 1,
            largest_relative_difference(text, &expected)
        );
    }
}

fn shear(rate: f64) -> impl Fn(&Cloud) -> AnalyticFlow {
    move |_| AnalyticFlow::Shear { shear_rate: rate }
}

/// The paper's rigid fibre and scheme: segments hydrodynamics, explicit bending and twisting
/// limits, Euler, in shear.
#[test]
fn rigid_paper_scheme_in_shear() {
    let mut cloud = Cloud::new(CloudParams::paper()).unwrap();
    let mut spec = FiberSpec::straight(10, 1.4e-3, 7.8e-6);
    spec.direction = Vec3::new(1.0, 0.2, 0.1);
    cloud.add_fiber(&spec).unwrap();
    let run = Run {
        dt: 0.01,
        steps: 300,
        every: 50,
        flow: &shear(4.69),
        sampled: false,
    };
    check("rigid_paper", &record(&mut cloud, &run));
}

/// The springy fibre (a U-shaped equilibrium) with the defaults (slender body, implicit
/// bending and twist) under the extrapolated time integration, during its flip.
#[test]
fn springy_extrapolated_in_shear() {
    let mut params = CloudParams::default();
    params.substepping.time_integration = TimeIntegration::Extrapolated;
    let mut cloud = Cloud::new(params).unwrap();
    let mut spec = FiberSpec::straight(12, 2.42e-3, 7.8e-6);
    spec.shape = EquilibriumShape::Arc { radius: 0.242 };
    spec.bend_plane_normal = Some(Vec3::z());
    spec.direction = Vec3::new(1.0, 0.05, 0.02);
    cloud.add_fiber(&spec).unwrap();
    let run = Run {
        dt: 0.05,
        steps: 160,
        every: 20,
        flow: &shear(4.45),
        sampled: false,
    };
    check("springy_extrapolated", &record(&mut cloud, &run));
}

/// Inertia, gravity with buoyancy, inertial drag on and the explicit twist: a pendulum pinned
/// at its start swinging in air, and a free fibre settling beside it.
#[test]
fn pendulum_and_settling_under_gravity() {
    let mut params = CloudParams {
        fluid: Fluid {
            viscosity: 1.8e-5,
            density: 1.2,
        },
        ..CloudParams::default()
    };
    params.physics.gravity = Some(Vec3::new(0.0, -9.81, 0.0));
    params.physics.inertial_drag = InertialDrag::On;
    params.physics.implicit_twisting = false;
    let mut cloud = Cloud::new(params).unwrap();
    let mut pendulum = FiberSpec::straight(5, 1e-2, 2e-4);
    pendulum.constraint = Constraint::PinnedStart;
    pendulum.direction = Vec3::new(1.0, -0.3, 0.2);
    pendulum.shape = EquilibriumShape::JointAngles(vec![(0.1, 0.05); 4]);
    pendulum.youngs_modulus = 1e7;
    cloud.add_fiber(&pendulum).unwrap();
    let mut settling = FiberSpec::straight(4, 5e-3, 1e-4);
    settling.centre = Vec3::new(0.0, 0.0, 0.05);
    settling.direction = Vec3::new(1.0, 0.5, 0.0);
    cloud.add_fiber(&settling).unwrap();
    let run = Run {
        dt: 2e-3,
        steps: 150,
        every: 25,
        flow: &shear(2.0),
        sampled: false,
    };
    check("pendulum_settling", &record(&mut cloud, &run));
}

/// A soft fibre compressed in planar extension (buckling: the connectivity forces' limit
/// and retried sub-steps) beside one stretched along the extension (the tension correction),
/// stepped on two threads.
#[test]
fn buckling_and_stretching_in_planar_extension() {
    let params = CloudParams {
        threads: 2,
        ..CloudParams::default()
    };
    let mut cloud = Cloud::new(params).unwrap();
    let mut compressed = FiberSpec::straight(16, 1e-3, 1e-5);
    compressed.direction = Vec3::new(0.02, 1.0, 0.0);
    compressed.youngs_modulus = 2e4;
    compressed.initial_shape = Some(EquilibriumShape::Arc { radius: 0.05 });
    compressed.bend_plane_normal = Some(Vec3::z());
    cloud.add_fiber(&compressed).unwrap();
    let mut stretched = FiberSpec::straight(8, 1e-3, 1e-5);
    stretched.centre = Vec3::new(0.0, 0.0, 2e-3);
    stretched.direction = Vec3::new(1.0, 0.1, 0.0);
    stretched.youngs_modulus = 2e4;
    cloud.add_fiber(&stretched).unwrap();
    let run = Run {
        dt: 0.02,
        steps: 100,
        every: 20,
        flow: &|_: &Cloud| AnalyticFlow::PlanarExtension { rate: 2.0 },
        sampled: false,
    };
    check("buckling_stretching", &record(&mut cloud, &run));
}

/// Explicit bending under the extrapolated integration, inertial drag switching itself on:
/// a cantilever clamped at segment 0 and a fibre pinned at its end, both in a uniform stream.
#[test]
fn cantilever_and_pinned_end_in_a_stream() {
    let mut params = CloudParams::paper();
    params.physics.inertial_drag = InertialDrag::Auto;
    params.substepping.time_integration = TimeIntegration::Extrapolated;
    let mut cloud = Cloud::new(params).unwrap();
    let mut cantilever = FiberSpec::straight(6, 2e-3, 5e-5);
    cantilever.constraint = Constraint::Clamped { segment: 0 };
    cantilever.direction = Vec3::new(0.0, 1.0, 0.0);
    cantilever.youngs_modulus = 1e6;
    cloud.add_fiber(&cantilever).unwrap();
    let mut pinned = FiberSpec::straight(5, 2e-3, 5e-5);
    pinned.constraint = Constraint::PinnedEnd;
    pinned.centre = Vec3::new(0.0, 0.0, 5e-3);
    pinned.direction = Vec3::new(0.3, 1.0, 0.1);
    pinned.youngs_modulus = 1e6;
    cloud.add_fiber(&pinned).unwrap();
    let run = Run {
        dt: 1e-3,
        steps: 100,
        every: 20,
        flow: &|_: &Cloud| AnalyticFlow::Uniform {
            velocity: Vec3::new(0.2, 0.0, 0.05),
        },
        sampled: false,
    };
    check("cantilever_pinned", &record(&mut cloud, &run));
}

/// A cloud as the adapter drives it: a flow sampled at the centres at each step, seeded
/// random fibres of uneven segments and twisted equilibrium shapes, no automatic sub-stepping,
/// no twisting and no inertia, one fibre deactivated and one restored from an earlier state
/// part-way (a restart).
#[test]
fn sampled_cloud_with_restart_and_deactivation() {
    let mut params = CloudParams::default();
    params.physics.inertia = false;
    params.physics.twisting = false;
    params.physics.hydrodynamics = Hydrodynamics::Segments;
    params.substepping.automatic = false;
    let mut cloud = Cloud::new(params).unwrap();
    let mut rng = SeededRng::new(21);
    for f in 0..5 {
        let n = 3 + f;
        let mut spec = FiberSpec::straight(n, 1e-3, 2e-5);
        spec.segment_lengths = Some(
            (0..n)
                .map(|_| rng.uniform(0.5, 1.5) * 1e-3 / n as f64)
                .collect(),
        );
        spec.segment_diameters = Some((0..n).map(|_| rng.uniform(1.5e-5, 2.5e-5)).collect());
        spec.length = spec.segment_lengths.as_ref().unwrap().iter().sum();
        spec.shape = EquilibriumShape::JointAngles(
            (0..n - 1)
                .map(|_| (rng.uniform(-0.3, 0.3), rng.uniform(0.0, 0.2)))
                .collect(),
        );
        spec.centre = Vec3::new(
            rng.uniform(-1e-3, 1e-3),
            rng.uniform(-1e-3, 1e-3),
            rng.uniform(-1e-3, 1e-3),
        );
        spec.direction = Vec3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        );
        cloud.add_fiber(&spec).unwrap();
    }
    let gradient = Mat3::new(0.1, 1.0, 0.0, -0.2, -0.3, 0.4, 0.0, 0.5, 0.2);
    let flow = move |_: &Cloud| AnalyticFlow::Linear {
        velocity: Vec3::new(1e-3, 0.0, -2e-3),
        gradient,
    };
    let run = Run {
        dt: 0.01,
        steps: 40,
        every: 10,
        flow: &flow,
        sampled: true,
    };
    let mut text = record(&mut cloud, &run);
    let earlier: Vec<SegmentState> = cloud.segments(3).unwrap().to_vec();
    cloud.deactivate(1).unwrap();
    text += &record(&mut cloud, &run);
    cloud.restore_fiber(3, &earlier).unwrap();
    text += &record(&mut cloud, &run);
    check("sampled_cloud", &text);
}
