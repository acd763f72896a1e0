//! The fibre's tension, bending moment and elastoviscous number against analytic answers.
//!
//! - Tension: a straight fibre along the stretching axis of a planar extension
//!   `v = (e x, -e y, 0)` stays at rest; slender-body theory's axial force per length
//!   `zeta_par e s` gives the parabola `T(s) = zeta_par e (L^2/4 - s^2) / 2`, zero at the ends.
//!   The model's joints sum the segments' lumped drags, which is that integral exactly at the
//!   joints; at the segment centres (the mean of two joints) it differs by `zeta_par e l^2 / 8`,
//!   (l/L)^2 = 0.25 % of the largest tension at N = 20: the tolerance is the 2 %, the
//!   measured error is printed.
//! - Bending moment: a fibre held as an arc of radius R carries E I / R at every joint.
//! - Elastoviscous number: in simple shear the strain rate is the shear rate.

use fiberfoam_core::{
    cylinder_drag_per_length, elastoviscous_number, AnalyticFlow, Bending, Cloud, CloudParams,
    EquilibriumShape, FiberSpec, Physics, Vec3,
};
use std::f64::consts::PI;

const L: f64 = 1.4e-3;
const D: f64 = 7.8e-6;
const N: usize = 20;
const RATE: f64 = 10.0;
const VISCOSITY: f64 = 1e-3;

fn params(bending: Bending, inertia: bool) -> CloudParams {
    let mut p = CloudParams {
        physics: Physics {
            bending,
            inertia,
            ..Physics::default()
        },
        ..CloudParams::default()
    };
    p.fluid.viscosity = VISCOSITY;
    p
}

/// A cloud of one straight fibre of N segments along `direction`, centred at the origin, after
/// `steps` steps of planar extension.
fn stretched(bending: Bending, inertia: bool, direction: Vec3, steps: usize) -> Cloud {
    let mut spec = FiberSpec::straight(N, L, D);
    spec.direction = direction;
    let mut cloud = Cloud::new(params(bending, inertia)).unwrap();
    cloud.add_fiber(&spec).unwrap();
    let flow = AnalyticFlow::PlanarExtension { rate: RATE };
    for _ in 0..steps {
        cloud.step(1e-4, &flow).unwrap();
    }
    cloud
}

fn sbt_tension(s: f64) -> f64 {
    let (_, zeta_par) = cylinder_drag_per_length(VISCOSITY, L / D);
    0.5 * zeta_par * RATE * (0.25 * L * L - s * s)
}

#[test]
fn planar_extension_tension_is_the_slender_body_parabola() {
    let l = L / N as f64;
    let peak = sbt_tension(0.0);
    for (bending, inertia) in [
        (Bending::Implicit, true),
        (Bending::Implicit, false),
        (Bending::Explicit, true),
        (Bending::Explicit, false),
    ] {
        let cloud = stretched(bending, inertia, Vec3::x(), 5);
        let loads = cloud.internal_loads(0).unwrap();
        assert_eq!(loads.len(), N);
        let mut worst = 0.0f64;
        for (i, load) in loads.iter().enumerate() {
            let s = -0.5 * L + (i as f64 + 0.5) * l;
            worst = worst.max((load.tension - sbt_tension(s)).abs() / peak);
        }
        let joints = cloud.joint_tensions(0).unwrap();
        let mut worst_joint = 0.0f64;
        for (k, t) in joints.iter().enumerate() {
            let s = -0.5 * L + k as f64 * l;
            worst_joint = worst_joint.max((t - sbt_tension(s)).abs() / peak);
        }
        let d = cloud.diagnostics(0).unwrap();
        println!(
            "{bending:?}, inertia {inertia}: largest tension {:.6e} N (theory {peak:.6e} N), \
             segment centres within {worst:.3e}, joints within {worst_joint:.3e} of it",
            d.max_tension
        );
        assert!(worst < 0.02, "segment centres off by {worst} of the peak");
        // The joints sum the lumped drags: the parabola itself, to the solve's round-off.
        assert!(
            worst_joint < 1e-6,
            "joints off by {worst_joint} of the peak"
        );
        // Zero at the free ends, exactly.
        assert_eq!(joints[0], 0.0);
        assert_eq!(joints[N], 0.0);
        // The series' largest is the middle joint's, and no segment centre exceeds it.
        assert!(
            (d.max_tension - peak).abs() < 1e-6 * peak,
            "{}",
            d.max_tension
        );
        let largest_segment = loads.iter().map(|x| x.tension).fold(0.0, f64::max);
        assert!(largest_segment <= d.max_tension);
        let gap = (d.max_tension - largest_segment) / peak;
        // The middle segments' centres: the mean of T(0) and T(l), 2 (l/L)^2 below the peak.
        let expected = 2.0 * (l / L).powi(2);
        assert!(
            (gap - expected).abs() < 1e-3 * expected,
            "largest segment below the largest joint by {gap}, 2 (l/L)^2 = {expected}"
        );
        // A straight fibre carries no bending moment.
        assert!(d.max_bending_moment < 1e-6 * peak * l);
    }
}

#[test]
fn compressed_fibre_has_negative_tension() {
    // Along the compression axis: the same parabola with the sign reversed (a few steps, too
    // few for a stiff fibre to buckle from round-off).
    let cloud = stretched(Bending::Implicit, true, Vec3::y(), 3);
    let d = cloud.diagnostics(0).unwrap();
    let peak = sbt_tension(0.0);
    assert!(
        (d.max_tension + peak).abs() < 1e-6 * peak,
        "{} vs {}",
        d.max_tension,
        -peak
    );
    assert!(cloud
        .internal_loads(0)
        .unwrap()
        .iter()
        .all(|x| x.tension <= 0.0));
}

#[test]
fn tension_is_zero_before_the_first_step_and_at_rest() {
    let cloud = stretched(Bending::Implicit, true, Vec3::x(), 0);
    assert!(cloud.joint_tensions(0).unwrap().iter().all(|&t| t == 0.0));
    let mut cloud = stretched(Bending::Implicit, true, Vec3::x(), 0);
    cloud
        .step(
            1e-4,
            &AnalyticFlow::Uniform {
                velocity: Vec3::zeros(),
            },
        )
        .unwrap();
    let d = cloud.diagnostics(0).unwrap();
    assert_eq!(d.max_tension, 0.0);
    assert_eq!(d.elastoviscous_number, 0.0);
}

#[test]
fn arc_carries_e_i_over_r_at_every_joint() {
    let radius = 2e-3;
    let young = 2e9;
    let mut spec = FiberSpec::straight(N, L, D);
    spec.youngs_modulus = young;
    // Straight at rest, held as an arc: the joints bend by the arc's angle.
    spec.initial_shape = Some(EquilibriumShape::Arc { radius });
    let mut cloud = Cloud::new(params(Bending::Implicit, true)).unwrap();
    cloud.add_fiber(&spec).unwrap();
    let ei = young * PI * D.powi(4) / 64.0;
    let l = L / N as f64;
    // The model's joint angle 2 asin(l / 2R) times k_b = E I / l.
    let exact = ei / l * 2.0 * (0.5 * l / radius).asin();
    let moments = cloud.joint_bending_moments(0).unwrap();
    assert_eq!(moments[0], 0.0);
    assert_eq!(moments[N], 0.0);
    for m in &moments[1..N] {
        assert!((m - exact).abs() < 1e-9 * exact, "{m} vs {exact}");
    }
    // E I / R within the chord's (l/R)^2 / 24.
    assert!((exact - ei / radius).abs() < (l / radius).powi(2) / 20.0 * exact);
    let d = cloud.diagnostics(0).unwrap();
    assert!((d.max_bending_moment - exact).abs() < 1e-9 * exact);
    let loads = cloud.internal_loads(0).unwrap();
    // The segment centres: the mean of the two ends (half at the end segments).
    assert!((loads[0].bending_moment - 0.5 * exact).abs() < 1e-9 * exact);
    assert!((loads[N / 2].bending_moment - exact).abs() < 1e-9 * exact);
}

#[test]
fn elastoviscous_number_of_the_rigid_shear_box() {
    // tutorials/shearBox/rigid: eta gamma = 4.69 Pa, L = 1.4 mm, d = 7.8 um, E = 2 GPa: 116.
    let shear = 4.69 / VISCOSITY;
    let mut spec = FiberSpec::straight(10, L, D);
    spec.youngs_modulus = 2e9;
    spec.direction = Vec3::new(1.0, 0.1, 0.0);
    let mut cloud = Cloud::new(params(Bending::Implicit, true)).unwrap();
    cloud.add_fiber(&spec).unwrap();
    cloud
        .step(1e-6, &AnalyticFlow::Shear { shear_rate: shear })
        .unwrap();
    let mu = cloud.diagnostics(0).unwrap().elastoviscous_number;
    let want = elastoviscous_number(VISCOSITY, shear, L, D, 2e9);
    assert!((mu - want).abs() < 1e-12 * want, "{mu} vs {want}");
    assert!((mu - 115.7).abs() < 0.1, "{mu}");
}

#[test]
fn centre_of_mass_of_a_straight_fibre_is_its_centre() {
    let mut spec = FiberSpec::straight(7, L, D);
    spec.centre = Vec3::new(1e-3, -2e-3, 3e-3);
    spec.direction = Vec3::new(1.0, 2.0, -0.5);
    let mut cloud = Cloud::new(params(Bending::Implicit, true)).unwrap();
    cloud.add_fiber(&spec).unwrap();
    let c = cloud.diagnostics(0).unwrap().centre;
    assert!((c - spec.centre).norm() < 1e-15, "{c}");
}

#[test]
fn towed_fibre_pinned_upstream_carries_its_drag_at_the_pin() {
    // Flow U along a fibre pinned at its upstream end: at rest, the tension falls linearly from
    // the whole axial drag zeta_par U L at the pin to zero at the free end.
    let speed = 0.01;
    let mut spec = FiberSpec::straight(N, L, D);
    spec.direction = Vec3::x();
    spec.constraint = fiberfoam_core::Constraint::PinnedStart;
    let mut cloud = Cloud::new(params(Bending::Implicit, true)).unwrap();
    cloud.add_fiber(&spec).unwrap();
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::new(speed, 0.0, 0.0),
    };
    for _ in 0..5 {
        cloud.step(1e-4, &flow).unwrap();
    }
    let (_, zeta_par) = cylinder_drag_per_length(VISCOSITY, L / D);
    let at_pin = zeta_par * speed * L;
    let joints = cloud.joint_tensions(0).unwrap();
    for (k, t) in joints.iter().enumerate() {
        let want = at_pin * (1.0 - k as f64 / N as f64);
        assert!((t - want).abs() < 1e-6 * at_pin, "point {k}: {t} vs {want}");
    }
    let d = cloud.diagnostics(0).unwrap();
    assert!((d.max_tension - at_pin).abs() < 1e-6 * at_pin);
}
