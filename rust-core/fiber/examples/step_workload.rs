//! A fixed, seeded stepping workload for instruction counting (`valgrind --tool=callgrind`):
//! 100 fibres of 20 segments, 200 sub-steps in shear, default physics with the hydrodynamics
//! given as the argument: `segments` (the paper's, the default here) or `slender_body`.
//!
//! `valgrind --tool=callgrind target/release/examples/step_workload slender_body`
use fiberfoam_core::{AnalyticFlow, Cloud, CloudParams, FiberSpec, Hydrodynamics, Vec3};

fn main() {
    let mut p = CloudParams::paper();
    match std::env::args().nth(1).as_deref() {
        None | Some("segments") => {}
        Some("slender_body") => p.physics.hydrodynamics = Hydrodynamics::SlenderBody,
        Some(other) => {
            eprintln!("step_workload: unknown hydrodynamics '{other}' (segments, slender_body)");
            std::process::exit(2);
        }
    }
    let mut c = Cloud::new(p).unwrap();
    for k in 0..100 {
        let a = k as f64 * 0.7;
        let mut spec = FiberSpec::straight(20, 2e-3, 1e-5);
        spec.youngs_modulus = 1e9;
        spec.direction = Vec3::new(a.cos(), a.sin(), 0.3 * (2.0 * a).sin());
        c.add_fiber(&spec).unwrap();
    }
    let dt = 0.5 * c.time_step_limits(0).unwrap().binding();
    let flow = AnalyticFlow::Shear { shear_rate: 10.0 };
    for _ in 0..200 {
        c.step(dt, &flow).unwrap();
    }
    let e = c.diagnostics(7).unwrap().end_to_end;
    println!("{:.12e} {:.12e} {:.12e}", e.x, e.y, e.z);
}
