//! The reports' quick sweeps, with the assertions that keep the published reports honest.
//! No timing is asserted (timing belongs in the reports).

use fiberfoam_core::{Bending, Hydrodynamics, TimeIntegration};
use fiberfoam_reports::{buckling, error_runtime, mode_damping, segments, stability};

#[test]
fn stability_quick_sweep() {
    let d = stability::run(true).expect("stability sweep");
    let (lo, hi) = stability::RATIO_BAND;
    let mut beyond = 0;
    for r in &d.results {
        let case = r.case.label();
        for (bending, a) in [Bending::Explicit, Bending::Implicit]
            .into_iter()
            .flat_map(|b| r.runs(b).iter().map(move |a| (b, a)))
        {
            let label = format!("{case}, {bending:?} bending");
            // Never a NaN in a state after a successful step.
            assert!(a.finite, "{label}, {}: non-finite state", a.label);
            if a.ok || stability::elastoviscous_number(&r.case) <= stability::COIL_NUMBER {
                // Automatic sub-stepping: no run fails.
                assert!(
                    a.ok,
                    "{label}, {}: automatic sub-stepping failed: {}",
                    a.label, a.error
                );
                assert!(
                    a.length_error < 1e-9,
                    "{label}, {}: length error {}",
                    a.label,
                    a.length_error
                );
            } else {
                beyond += 1;
                // A thread far past buckling coils; it may fail, but only as a reported error.
                assert!(
                    a.error == "Unstable" || a.error.starts_with("NonFinite"),
                    "{label}, {}: {}",
                    a.label,
                    a.error
                );
            }
        }
        for (what, b) in ["default twisting", "explicit twisting", "twisting off"]
            .iter()
            .zip(r.bisections())
        {
            // Without sub-stepping an instability is found and reported as an error, never
            // as a NaN in the state.
            assert_eq!(
                b.nan_after_ok, 0,
                "{case}, {what}: NaN after a successful step"
            );
            assert!(
                b.unstable.is_finite(),
                "{case}, {what}: no instability up to {:e} s",
                b.stable
            );
            assert!(
                b.error_kind == "Unstable" || b.error_kind.starts_with("NonFinite"),
                "{case}, {what}: reported as {}",
                b.error_kind
            );
            let ratio = b.ratio();
            // The derived limit predicts the measured one where the drag is viscous; from
            // Re_s = 1 the inertial drag (not in the limit) adds damping.
            if r.case.is_viscous() {
                assert!(
                    (lo..=hi).contains(&ratio),
                    "{case}, {what}: measured/predicted {ratio} outside {lo}..{hi}"
                );
            } else {
                assert!(
                    ratio >= lo,
                    "{case}, {what}: measured/predicted {ratio} < {lo}"
                );
            }
        }
    }
    // Known: the l/d = 1000 thread (mu_bar ~ 4e7) coils in long runs and then fails
    // (reported). Printed, so that the day the core handles coils this shows.
    println!("{beyond} automatic runs of coiling threads failed (reported as errors)");
    // Explicit bending at fixed stiffness: the step count grows as N^4 (within the slow change
    // of the drag coefficients with l/d).
    assert!(
        (3.5..4.5).contains(&d.slope_substeps),
        "sub-steps grow as N^{}",
        d.slope_substeps
    );
    assert!(
        (-4.5..-3.5).contains(&d.slope_measured),
        "measured stable step falls as N^{}",
        d.slope_measured
    );
    // Implicit bending: the flow strain sets the sub-steps, 0.1 per sub-step of |L| = 4.45 1/s
    // in a step of 0.01 s (one sub-step), whatever N.
    for r in &d.scaling {
        assert_eq!(
            r.implicit_substeps_per_second * 0.01,
            1.0,
            "N = {}: implicit bending took {} sub-steps per step",
            r.segments,
            r.implicit_substeps_per_second * 0.01
        );
    }
}

#[test]
fn pendulum_matches_the_physical_pendulum() {
    let sweep = error_runtime::pendulum_sweep(8).expect("pendulum");
    let (points, exact, amplitude) = (&sweep.points, sweep.exact, sweep.amplitude);
    assert!(
        amplitude > 0.01,
        "the pendulum must swing ({amplitude} rad)"
    );
    let finest = points.last().expect("points");
    assert!(
        finest.error < 0.01,
        "pendulum period error {} at dt {} (exact {exact} s)",
        finest.error,
        finest.dt
    );
    // First order: the error falls with the step.
    assert!(points.first().expect("points").error > 4.0 * finest.error);
}

#[test]
fn one_segment_period_error_falls_with_the_step() {
    let (points, _) = error_runtime::one_segment_sweep(6).expect("sweep");
    for w in points.windows(2) {
        assert!(
            w[1].error < w[0].error,
            "error {} at dt {} not below {} at dt {}",
            w[1].error,
            w[1].dt,
            w[0].error,
            w[0].dt
        );
    }
    // And towards Jeffery + Cox: first order, so the finest of six halvings is within 1e-3.
    assert!(points.last().expect("points").error < 1e-3);
}

#[test]
fn springy_shape_error_falls_with_the_step() {
    let (points, bend, _) = error_runtime::shape_dt_sweep(10, 4).expect("sweep");
    assert!(bend > 1e-3, "the springy fibre must bend ({bend} rad)");
    for w in points.windows(2) {
        assert!(w[1].error < w[0].error, "{points:?}");
    }
}

#[test]
fn implicit_bending_shape_error_falls_at_first_order_and_costs_less() {
    // Implicit bending from the flow-strain step down: first order (each halving about halves
    // the error), and at the step that reaches the explicit scheme's cheapest run's accuracy
    // region (1e-3 L) far cheaper than that run.
    let (explicit, _, reference) = error_runtime::shape_dt_sweep(10, 4).expect("sweep");
    let implicit =
        error_runtime::shape_dt_sweep_implicit(10, 4, &reference, TimeIntegration::Euler)
            .expect("sweep");
    for w in implicit.windows(2) {
        let ratio = w[0].error / w[1].error;
        assert!(
            (1.6..2.4).contains(&ratio),
            "halving the step: error ratio {ratio}"
        );
    }
    let cheapest = &explicit[0];
    let first = &implicit[0];
    assert!(
        first.substeps * 10 < cheapest.substeps,
        "implicit {} sub-steps, explicit {}",
        first.substeps,
        cheapest.substeps
    );
}

#[test]
fn extrapolated_shape_error_at_the_flow_step_is_below_the_euler_error_at_a_quarter_of_it() {
    // The springy fibre (N = 10) at the flow-strain step: the extrapolated integration within
    // 1e-3 L of the explicit reference, and closer than Euler at a quarter of the step (which
    // costs 4/3 as much).
    let reference = error_runtime::shape_reference(10, 4).expect("reference");
    let euler = error_runtime::shape_dt_sweep_implicit(10, 3, &reference, TimeIntegration::Euler)
        .expect("sweep");
    let extrapolated =
        error_runtime::shape_dt_sweep_implicit(10, 1, &reference, TimeIntegration::Extrapolated)
            .expect("sweep");
    let (x, e) = (extrapolated[0].error, euler[2].error);
    assert!(x < 1e-3, "extrapolated {x:e} at the flow-strain step");
    assert!(x < e, "extrapolated {x:e} at h, Euler {e:e} at h/4");
}

#[test]
fn rigid_fibre_period_against_jeffery_cox() {
    // One segment is Jeffery + Cox; chains orbit slower (the model's discretisation).
    let (one, expected) = segments::period(1, Hydrodynamics::Segments, 1.0).expect("one segment");
    let t1 = one.period.expect("a full turn");
    assert!(
        (t1 / expected - 1.0).abs() < 2e-3,
        "one segment {t1} vs {expected}"
    );
    let (three, _) = segments::period(3, Hydrodynamics::Segments, 1.0).expect("three segments");
    let t3 = three.period.expect("a full turn");
    assert!(t3 > t1 * 1.01, "3 segments {t3} not slower than one {t1}");
}

#[test]
fn buckling_threshold_within_a_factor_of_the_prediction() {
    // The linear theory reproduces the slender-body value (153.2 in planar extension).
    let sbt = buckling::continuum_threshold(0.5, 60, buckling::Parity::Any);
    assert!(
        (sbt / 153.2 - 1.0).abs() < 0.01,
        "slender-body threshold {sbt}"
    );
    let c = buckling::chain_sweep(10, Hydrodynamics::Segments, true, 60, 6.0).expect("chain sweep");
    assert!(c.measured.is_finite(), "no threshold found: {:?}", c.points);
    // Below the threshold the perturbation decays, above it grows.
    assert!(c.points.first().expect("points").1 < 0.0);
    assert!(c.points.last().expect("points").1 > 0.0);
    let ratio = c.measured / c.predicted;
    assert!(
        (0.5..2.5).contains(&ratio),
        "measured threshold {} vs model prediction {} (ratio {ratio})",
        c.measured,
        c.predicted
    );
}

#[test]
fn slender_body_buckling_threshold_is_the_local_theorys_for_any_n() {
    // Becker & Shelley's local slender-body threshold, 306.4 / 2 = 153.2 on the compressional
    // axis, in their mu_bar = 8 pi eta e L^4 / (E I c): within 10 %. Cox's cylinder drag
    // differs from the leading-order local theory's 8 pi eta / c by its O(1) constants, so the
    // threshold is also checked in the model's own elastoviscous number
    // mu = zeta_perp e L^4 / (E I), where only the drag ratio zeta_par / zeta_perp (0.585 at
    // r = 400, against 1/2) moves it: within 10 % too. And it must not depend on N (5 %).
    let mut thresholds = Vec::new();
    for n in [10, 20] {
        let c = buckling::chain_sweep(n, Hydrodynamics::SlenderBody, true, 60, 6.0)
            .expect("chain sweep");
        assert!(
            c.measured.is_finite(),
            "N = {n}: no threshold: {:?}",
            c.points
        );
        let own = c.measured / c.magnitude;
        println!(
            "slender body, N = {n}: mu_bar_c {:.2} ({:.3} of 153.2), in zeta_perp units {own:.2} \
             ({:.3} of 153.2), predicted {:.2}",
            c.measured,
            c.measured / 153.2,
            own / 153.2,
            c.predicted
        );
        assert!((own / 153.2 - 1.0).abs() < 0.10, "N = {n}: {own}");
        assert!(
            (c.measured / 153.2 - 1.0).abs() < 0.10,
            "N = {n}: {}",
            c.measured
        );
        thresholds.push(c.measured);
    }
    let spread = thresholds[1] / thresholds[0] - 1.0;
    assert!(spread.abs() < 0.05, "N = 10 vs 20: {thresholds:?}");
}

#[test]
fn slender_body_removes_the_model_error_that_segments_has() {
    let d = fiberfoam_reports::model_error::run(true).expect("model error sweep");
    for r in &d.periods {
        match r.hydrodynamics {
            // The paper's chain: a model error far above the time-step error (+6 % at N = 5).
            Hydrodynamics::Segments => {
                assert!(r.error > 100.0 * r.step_error, "{r:?}");
                assert!(r.segments < 3 || r.error > 0.01, "{r:?}");
            }
            // The whole fibre's resistance: Jeffery + Cox to the fibre's flexibility (2e-4).
            Hydrodynamics::SlenderBody => assert!(r.error < 1e-3, "{r:?}"),
        }
    }
    // The slender-body shape converges with N: each doubling at least halves the error.
    let slender: Vec<f64> = d
        .shapes
        .iter()
        .filter(|r| r.hydrodynamics == Hydrodynamics::SlenderBody)
        .map(|r| r.error)
        .collect();
    println!(
        "slender-body shape errors against N = {}: {slender:?}",
        d.shape_reference_n
    );
    for w in slender.windows(2) {
        assert!(w[1] < 0.5 * w[0], "{slender:?}");
    }
}

#[test]
fn every_bending_mode_decays_by_its_schemes_amplification() {
    use mode_damping::{Scheme, FLOOR};
    let d = mode_damping::run(true).expect("mode damping");
    for r in &d.results {
        let h = r.case.step;
        assert_eq!(r.modes.len(), r.case.segments - 1, "{}", r.case.label);
        // The explicit scheme sub-steps to half its bending limit.
        let expected_substeps = (h / (0.5 * r.explicit_limit)).ceil() as u32;
        for m in &r.modes {
            let label = format!("{}, mode {}", r.case.label, m.index);
            for (scheme, x) in Scheme::ALL.iter().zip(&m.measured) {
                // The scheme is exactly its amplification on every mode, to the nonlinear
                // terms of the small bend (PEAK^2 = 1e-8 relative).
                assert!(
                    (x.factor - x.predicted).abs() < 1e-6,
                    "{label}, {}: factor {} against {}",
                    scheme.name(),
                    x.factor,
                    x.predicted
                );
                // Never amplified.
                assert!(
                    x.factor.abs() < 1.0,
                    "{label}, {}: {}",
                    scheme.name(),
                    x.factor
                );
            }
            let [euler, extrapolated, explicit] = &m.measured;
            // Backward Euler: monotone decay (no sign change), one sub-step in fluid at rest.
            assert!(
                euler.factor > 0.0 && euler.substeps == 1,
                "{label}: {euler:?}"
            );
            assert_eq!(extrapolated.substeps, 1, "{label}");
            assert!(
                explicit.substeps.abs_diff(expected_substeps) <= 1,
                "{label}: {} explicit sub-steps, expected {expected_substeps}",
                explicit.substeps
            );
            // The exact factor is what the explicit scheme converges to where it resolves the
            // mode (z per sub-step below 0.1: first order, error z/2 in the rate).
            let z = m.rate * h / f64::from(explicit.substeps);
            if z < 0.1 && explicit.factor > FLOOR {
                let ratio = explicit.rate_ratio(m.rate, h);
                assert!(
                    (ratio - 1.0).abs() < z,
                    "{label}: explicit rate ratio {ratio}, z {z}"
                );
            }
        }
    }
}
