//! The fibre stress (`src/stresslet.rs`): the stresslet of a rigid straight fibre in simple
//! shear and in planar extension against the model's own analytic value, and the zero
//! stresslet of a symmetric fibre that only translates.
//!
//! # The model's analytic stresslet
//! A rigid straight uniform fibre along p (length L, N segments of length l at arclength
//! offsets s_i from its centre), torque-free and force-free without inertia, in the linear
//! flow `u = u_c + L_g (x - x_c)` (strain rate E, vorticity Omega), translates with `u_c` and
//! turns as `p' = Omega x p + lambda (E p - (p.E p) p)` (`drag_slender_body.rs`: Jeffery with
//! Bretherton's lambda of Cox's r_e). Segment i then moves relative to the fluid by
//! `s_i [(1 - lambda)(I - pp) E p + (p.E p) p]` and feels
//! ```text
//! F_i = l s_i [zeta_perp (1 - lambda)(I - pp) E p + zeta_par (p.E p) p]
//! T_i = c_i (Omega - w)_perp + h_i p x E p = (h_i - lambda c_i) p x E p
//!     = -(1 - lambda) zeta_perp l s_i^2 p x E p
//! ```
//! with `c_i = zeta_perp l^3/12` and `h_i = c_i - (1 - lambda)(c_i + zeta_perp l s_i^2)` (the
//! end correction). The force moments give `sum l s_i^2 [zeta_par (p.E p) pp + zeta_perp
//! (1 - lambda) sym(p (x) (I - pp) E p)]`; the torques' symmetric partners
//! `sym(p (x) (T_i x p))` cancel the second part exactly; the segments' own stretching adds
//! `sum zeta_par l^3/12 (p.E p) pp`. By the parallel-axis theorem `sum (l s_i^2 + l^3/12) =
//! L^3/12`, so for every N
//! ```text
//! S = zeta_par L^3 / 12 (p.E p) p p,   zeta_par = 2 pi eta / (ln 2r - 0.807),  r = L/d.
//! ```
//! With inertia the fibre lags the flow by the segments' relaxation time m/(zeta l), about
//! 1e-8 s here: a relative change of order 1e-7 at these shear rates, below the tolerances.
//!
//! # Against Batchelor
//! Batchelor's slender-body stresslet at leading order is `pi eta L^3 / (6 ln 2r) (p.E p) pp`
//! (its deviatoric part). The model's is `pi eta L^3 / (6 (ln 2r - 0.807))`: the ratio
//! `ln 2r / (ln 2r - 0.807)` is 1.159 for the paper's fibre (r = 179.5) and 1.108 at r = 1000.
//! The model uses Cox's constant of a uniformly translating cylinder for the linear force
//! distribution of stretching; Batchelor's higher-order terms for that distribution are not in
//! the model (an O(1 / ln 2r) difference, as the rotational resistance's in
//! `drag_slender_body.rs`).

use fiberfoam_core::{
    cylinder_drag_per_length, AnalyticFlow, Cloud, CloudParams, FiberSpec, Hydrodynamics, Mat3,
    Physics, Substepping, SymmTensor, Vec3,
};
use std::f64::consts::PI;

/// The paper's rigid fibre: L = 1.4 mm, d = 7.8 um (r = 179.5), E = 2 GPa.
const L: f64 = 1.4e-3;
const D: f64 = 7.8e-6;
const SHEAR: f64 = 4.69;

fn params(inertia: bool) -> CloudParams {
    CloudParams {
        physics: Physics {
            hydrodynamics: Hydrodynamics::SlenderBody,
            inertia,
            ..Physics::default()
        },
        ..CloudParams::default()
    }
}

fn as_tensor(s: &SymmTensor) -> Mat3 {
    Mat3::new(s[0], s[1], s[2], s[1], s[3], s[4], s[2], s[4], s[5])
}

/// The model's analytic stresslet of a rigid fibre along `p` in a flow of gradient `grad`.
fn analytic(eta: f64, p: &Vec3, grad: &Mat3) -> Mat3 {
    let (_, zeta_par) = cylinder_drag_per_length(eta, L / D);
    let e = 0.5 * (grad + grad.transpose());
    zeta_par * L.powi(3) / 12.0 * p.dot(&(e * p)) * (p * p.transpose())
}

/// The fibre's direction from its end-to-end vector.
fn direction(cloud: &Cloud) -> Vec3 {
    cloud.diagnostics(0).unwrap().end_to_end.normalize()
}

/// Runs a rigid fibre of `n` segments started along `start` in `flow` for `steps` steps of
/// `dt`, each one sub-step (so that the last sub-step starts at the direction before the last
/// step); returns the recorded stresslet and the model's analytic one at that direction,
/// relative to the analytic one's largest component.
fn measured_and_analytic(
    n: usize,
    start: Vec3,
    flow: &AnalyticFlow,
    inertia: bool,
    (dt, steps): (f64, usize),
) -> (Mat3, Mat3) {
    let mut p = params(inertia);
    p.substepping = Substepping {
        automatic: false,
        ..Substepping::default()
    };
    let eta = p.fluid.viscosity;
    let mut spec = FiberSpec::straight(n, L, D);
    spec.direction = start;
    let mut cloud = Cloud::new(p).unwrap();
    cloud.add_fiber(&spec).unwrap();
    cloud.record_stresslets(true);
    let mut before = direction(&cloud);
    for _ in 0..steps {
        before = direction(&cloud);
        cloud.step(dt, flow).unwrap();
        assert_eq!(cloud.diagnostics(0).unwrap().substeps, 1);
    }
    let diagnostics = cloud.diagnostics(0).unwrap();
    if steps > 1 {
        println!("    largest bend {:.2e} rad", diagnostics.max_bend_angle);
    }
    let s = diagnostics.stresslet;
    let shares = cloud.stresslet_shares(0).unwrap();
    assert_eq!(shares.len(), n);
    let summed = fiberfoam_core::sum_symm(shares.iter());
    for k in 0..6 {
        assert!((summed[k] - s[k]).abs() <= 1e-14 * s.iter().map(|x| x.abs()).fold(0.0, f64::max));
    }
    (as_tensor(&s), analytic(eta, &before, &flow.as_linear().1))
}

fn relative_error(got: &Mat3, want: &Mat3) -> f64 {
    (got - want).amax() / want.amax()
}

/// Tolerance after 20 steps, relative to the largest component: the fibre is not exactly
/// rigid. The end correction's torques differ from segment to segment and bend the chain a
/// little (the largest joint bend is printed: up to 4e-5 rad); that changes the stresslet by
/// up to 2.7e-5 (measured; the same at time steps of 1e-4 and 1e-3 s). A single segment cannot
/// bend and agrees to round-off (1e-13); a straight chain in its first step agrees within
/// 1e-9 (`first_step_of_a_straight_chain_is_exact`).
const TURNED_TOLERANCE: f64 = 1e-4;

/// Rigid fibres in shear at several orientations (in the shear plane and out of it), in
/// overdamped motion and with the segments' inertia (a lag of a few 1e-7), for 1, 5 and 20
/// segments, after 20 steps of turning with the flow: the stresslet is the model's
/// `zeta_par L^3/12 (p.E p) pp` within [`TURNED_TOLERANCE`] of its largest component.
/// Positive S_xy for p_x p_y > 0.
#[test]
fn rigid_fibre_in_shear_has_the_models_analytic_stresslet() {
    let flow = AnalyticFlow::Shear { shear_rate: SHEAR };
    let mut worst = 0.0f64;
    for n in [1usize, 5, 20] {
        for inertia in [false, true] {
            for start in [
                Vec3::new(1.0, 1.0, 0.0),
                Vec3::new(1.0, -0.3, 0.0),
                Vec3::new(0.2, 1.0, 0.0),
                Vec3::new(1.0, 0.7, 0.6),
                Vec3::new(-0.4, 0.5, 1.0),
            ] {
                let (got, want) = measured_and_analytic(n, start, &flow, inertia, (1e-3, 20));
                let err = relative_error(&got, &want);
                println!("shear N {n:>2} inertia {inertia:>5} p0 {start:?}: rel. error {err:.2e}, S_xy {:.4e} N m", got[(0, 1)]);
                let tolerance = if n == 1 { 1e-6 } else { TURNED_TOLERANCE };
                assert!(
                    err < tolerance,
                    "N {n}, inertia {inertia}, p0 {start:?}: {err:e}"
                );
                assert_eq!(got[(0, 1)].signum(), want[(0, 1)].signum());
                worst = worst.max(err);
            }
        }
    }
    println!("shear: worst relative error {worst:.2e}");
    // The sign convention: a fibre at 45 degrees in the shear plane adds viscosity.
    let (s, _) = measured_and_analytic(10, Vec3::new(1.0, 1.0, 0.0), &flow, false, (1e-4, 1));
    assert!(s[(0, 1)] > 0.0);
}

/// Planar extension: the same, and the fibre along the stretching axis carries the largest
/// stresslet, `zeta_par L^3/12 rate` along x x.
#[test]
fn rigid_fibre_in_planar_extension_has_the_models_analytic_stresslet() {
    let rate = 2.0;
    let flow = AnalyticFlow::PlanarExtension { rate };
    let mut worst = 0.0f64;
    for n in [1usize, 5, 20] {
        for start in [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(1.0, 0.5, 0.0),
            Vec3::new(0.3, 1.0, 0.2),
            Vec3::new(1.0, 0.2, 1.0),
        ] {
            let (got, want) = measured_and_analytic(n, start, &flow, false, (1e-3, 20));
            let err = relative_error(&got, &want);
            println!("extension N {n:>2} p0 {start:?}: rel. error {err:.2e}");
            let tolerance = if n == 1 { 1e-12 } else { TURNED_TOLERANCE };
            assert!(err < tolerance, "N {n}, p0 {start:?}: {err:e}");
            worst = worst.max(err);
        }
    }
    println!("extension: worst relative error {worst:.2e}");
    let (got, _) = measured_and_analytic(10, Vec3::new(1.0, 0.0, 0.0), &flow, false, (1e-3, 1));
    let (_, zeta_par) = cylinder_drag_per_length(CloudParams::default().fluid.viscosity, L / D);
    let along = zeta_par * L.powi(3) / 12.0 * rate;
    assert!(
        (got[(0, 0)] / along - 1.0).abs() < 1e-9,
        "{} vs {along}",
        got[(0, 0)]
    );
    // Against Batchelor's leading order pi eta L^3 / (6 ln 2r): the model's constant.
    let eta = CloudParams::default().fluid.viscosity;
    let batchelor = PI * eta * L.powi(3) / (6.0 * (2.0 * L / D).ln()) * rate;
    let ratio = got[(0, 0)] / batchelor;
    println!("model / Batchelor leading order: {ratio:.4}");
    let log = (2.0 * L / D).ln();
    assert!((ratio - log / (log - 0.807)).abs() < 1e-6);
}

/// A straight chain in its first step: the analytic value within 1e-9 (measured 6e-11 at
/// N = 20 and 2.3e-10 at N = 40, growing as N^2: the implicit solve's round-off), in shear
/// and in extension.
#[test]
fn first_step_of_a_straight_chain_is_exact() {
    let flows = [
        AnalyticFlow::Shear { shear_rate: SHEAR },
        AnalyticFlow::PlanarExtension { rate: 2.0 },
    ];
    for flow in &flows {
        for n in [2usize, 5, 20, 40] {
            for start in [Vec3::new(1.0, 0.5, 0.0), Vec3::new(0.3, 1.0, 0.8)] {
                let (got, want) = measured_and_analytic(n, start, flow, false, (1e-3, 1));
                let err = relative_error(&got, &want);
                assert!(err < 1e-9, "{flow:?} N {n} p0 {start:?}: {err:e}");
            }
        }
    }
}

/// No gradient: a symmetric fibre settling obliquely through a uniform stream feels a net
/// force (its weight less buoyancy) but no first moment about its centre: zero to round-off
/// (1e-12 of |F| L), for 1 to 21 segments; without recording, zero.
#[test]
fn symmetric_fibre_in_a_uniform_flow_has_no_stresslet() {
    for n in [1usize, 2, 7, 21] {
        let mut p = params(true);
        p.fluid.viscosity = 1e-3;
        p.physics.gravity = Some(Vec3::new(0.0, -9.81, 0.0));
        let mut spec = FiberSpec::straight(n, L, D);
        spec.direction = Vec3::new(1.0, 0.6, -0.3);
        let mut cloud = Cloud::new(p).unwrap();
        cloud.add_fiber(&spec).unwrap();
        let flow = AnalyticFlow::Uniform {
            velocity: Vec3::new(0.02, 0.01, -0.03),
        };
        cloud.step(1e-4, &flow).unwrap();
        assert_eq!(cloud.diagnostics(0).unwrap().stresslet, [0.0; 6]);
        assert!(cloud.stresslet_shares(0).unwrap().is_empty());
        cloud.record_stresslets(true);
        for _ in 0..5 {
            cloud.step(1e-4, &flow).unwrap();
        }
        let weight = (1380.0 - 1000.0) * PI * 0.25 * D * D * L * 9.81;
        let s = cloud.diagnostics(0).unwrap().stresslet;
        let largest = s.iter().map(|x| x.abs()).fold(0.0, f64::max);
        println!(
            "uniform N {n:>2}: largest |S| {largest:.2e} N m, |F| L {:.2e} N m",
            weight * L
        );
        assert!(largest <= 1e-12 * weight * L, "N {n}: {s:?}");
        // The shares are not zero one by one when the fibre has several segments.
        if n > 1 {
            let share = cloud.stresslet_shares(0).unwrap()[0];
            assert!(share.iter().any(|x| x.abs() > 1e-6 * weight * L));
        }
    }
}

/// Recording changes no result: the same steps with and without it give the same states.
#[test]
fn recording_the_stresslet_changes_nothing() {
    let run = |record: bool| {
        let mut spec = FiberSpec::straight(8, L, D);
        spec.direction = Vec3::new(1.0, 0.4, 0.2);
        let mut cloud = Cloud::new(params(true)).unwrap();
        cloud.add_fiber(&spec).unwrap();
        cloud.record_stresslets(record);
        for _ in 0..10 {
            cloud
                .step(2e-3, &AnalyticFlow::Shear { shear_rate: SHEAR })
                .unwrap();
        }
        cloud.segments(0).unwrap().to_vec()
    };
    assert_eq!(run(false), run(true));
}
