use fiberfoam_core::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(10);
    let dt: f64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0.01);
    let inertia: bool = args.get(3).map(|s| s == "1").unwrap_or(true);
    let mut p = CloudParams::default();
    p.physics.inertia = inertia;
    p.physics.twisting = std::env::var("TWIST").is_ok();
    let mut spec = FiberSpec::straight(n, 1.4e-3, 7.8e-6);
    spec.direction = Vec3::new(1.0, 0.02, 0.0);
    let mut c = Cloud::new(p).unwrap();
    c.add_fiber(&spec).unwrap();
    println!("limits {:?}", c.time_step_limits(0).unwrap());
    let gd: f64 = std::env::var("GD")
        .map(|s| s.parse().unwrap())
        .unwrap_or(4.69);
    let flow = AnalyticFlow::Shear { shear_rate: gd };
    let t0 = std::time::Instant::now();
    let mut t = 0.0;
    let mut prev = {
        let d = c.diagnostics(0).unwrap();
        d.end_to_end.y.atan2(d.end_to_end.x)
    };
    let mut turned = 0.0;
    let mut steps = 0u64;
    while t < 4000.0 {
        let r = c.step(dt, &flow).unwrap();
        steps += r.total_substeps;
        t += dt;
        let d = c.diagnostics(0).unwrap();
        let a = d.end_to_end.y.atan2(d.end_to_end.x);
        let mut da = a - prev;
        if da > 3.14159 {
            da -= std::f64::consts::TAU
        } else if da < -3.14159 {
            da += std::f64::consts::TAU
        }
        turned += da;
        prev = a;
        if turned < -std::f64::consts::TAU {
            println!("period {t:.3} s");
            break;
        }
        if (t / dt).round() as u64 % ((20.0 / dt) as u64) == 0 {
            println!(
                "t {t:.1} e2e {:?} lerr {:e} bend {:e} sub {}",
                d.end_to_end.as_slice(),
                d.length_error,
                d.max_bend_angle,
                d.substeps
            );
        }
    }
    let re = cox_equivalent_aspect_ratio(1.4e-3 / 7.8e-6);
    println!(
        "jeffery+cox {:.3}  wall {:?} substeps {steps} ns/segstep {:.1}",
        std::f64::consts::TAU * (re + 1.0 / re) / gd,
        t0.elapsed(),
        t0.elapsed().as_nanos() as f64 / (steps as f64 * n as f64)
    );
}
