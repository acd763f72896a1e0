//! CPU time to a given accuracy with implicit and with explicit bending, for the two cases of
//! the error-vs-runtime report: the springy fibre's shape after 18 strain units (N = 20,
//! target 1e-3 L) and the rigid fibre's period (N = 10, target 1e-3 relative). Implicit bending
//! with each time integration: Euler (the default) and extrapolated.
//!
//! `cargo run --release -p fiberfoam-reports --example bending_schemes`
//!
//! The explicit scheme runs at its automatic sub-step (half its bending limit), the cheapest
//! stable one; the implicit scheme from the flow-strain step 0.1/|L| down by factors of 2 until
//! the target is met. References: the explicit scheme at an eighth of its automatic step.

use fiberfoam_core::{Bending, CloudParams, Error, Hydrodynamics, TimeIntegration};
use fiberfoam_reports::cases::{
    flow_step, planar_params, rigid_spec, rms_over_length, springy_run, springy_spec, RIGID_SHEAR,
    SPRINGY_LENGTH, SPRINGY_SHEAR,
};
use fiberfoam_reports::util::{run_period, single};

/// The paper's hydrodynamics (segments) with the given bending scheme and time integration,
/// twisting off.
fn params(bending: Bending, integration: TimeIntegration) -> CloudParams {
    let mut p = planar_params(Hydrodynamics::Segments, bending);
    p.substepping.time_integration = integration;
    p
}

const INTEGRATIONS: [TimeIntegration; 2] = [TimeIntegration::Euler, TimeIntegration::Extrapolated];
const EULER: TimeIntegration = TimeIntegration::Euler;

/// The springy fibre's centre line at the fixed strain, the CPU time and the sub-steps.
fn springy(
    bending: Bending,
    integration: TimeIntegration,
    n: usize,
    h: f64,
) -> Result<(Vec<fiberfoam_core::Vec3>, f64, u64), Error> {
    let (line, point, _) = springy_run(params(bending, integration), n, h)?;
    Ok((line, point.cpu, point.substeps))
}

fn period(
    bending: Bending,
    integration: TimeIntegration,
    n: usize,
    h: f64,
) -> Result<(f64, f64, u64), Error> {
    let mut cloud = single(params(bending, integration), &rigid_spec(n))?;
    let r = run_period(&mut cloud, RIGID_SHEAR, h, 400.0)?;
    Ok((r.period.unwrap_or(f64::NAN), r.cpu, r.substeps))
}

fn main() -> Result<(), Error> {
    let n = 20;
    let auto = 0.5
        * single(params(Bending::Explicit, EULER), &springy_spec(n))?
            .time_step_limits(0)?
            .binding();
    let (reference, _, _) = springy(Bending::Explicit, EULER, n, auto / 8.0)?;
    let (line, cpu_explicit, sub_explicit) = springy(Bending::Explicit, EULER, n, auto)?;
    let err_explicit = rms_over_length(&line, &reference);
    println!(
        "springy fibre, N = {n}, L = {SPRINGY_LENGTH:e} m: explicit at h = {auto:.3e} s: \
         error {err_explicit:.2e} L, {sub_explicit} sub-steps, CPU {cpu_explicit:.3} s"
    );
    for integration in INTEGRATIONS {
        let mut h = flow_step(SPRINGY_SHEAR);
        for _ in 0..10 {
            let (line, cpu, sub) = springy(Bending::Implicit, integration, n, h)?;
            let err = rms_over_length(&line, &reference);
            println!(
                "  implicit, {integration:?}, at h = {h:.3e} s: error {err:.2e} L, {sub} \
                 sub-steps, CPU {cpu:.4} s, CPU ratio explicit/implicit {:.1}",
                cpu_explicit / cpu
            );
            if err <= 1e-3 {
                break;
            }
            h *= 0.5;
        }
    }

    let n = 10;
    let auto = 0.5
        * single(params(Bending::Explicit, EULER), &rigid_spec(n))?
            .time_step_limits(0)?
            .binding();
    let (reference, _, _) = period(Bending::Explicit, EULER, n, auto / 8.0)?;
    let (t_explicit, cpu_explicit, sub_explicit) = period(Bending::Explicit, EULER, n, auto)?;
    println!(
        "rigid fibre, N = {n}: period reference {reference:.5} s; explicit at h = {auto:.3e} s: \
         error {:.2e}, {sub_explicit} sub-steps, CPU {cpu_explicit:.3} s",
        (t_explicit - reference).abs() / reference
    );
    for integration in INTEGRATIONS {
        let mut h = flow_step(RIGID_SHEAR);
        for _ in 0..10 {
            let (t, cpu, sub) = period(Bending::Implicit, integration, n, h)?;
            let err = (t - reference).abs() / reference;
            println!(
                "  implicit, {integration:?}, at h = {h:.3e} s: error {err:.2e}, {sub} \
                 sub-steps, CPU {cpu:.4} s, CPU ratio explicit/implicit {:.1}",
                cpu_explicit / cpu
            );
            if err <= 1e-3 {
                break;
            }
            h *= 0.5;
        }
    }
    Ok(())
}
