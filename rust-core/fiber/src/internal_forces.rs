//! What the fibre carries inside: the tension and the bending moment along it, and its
//! elastoviscous number. Output only: nothing here feeds back into a step.
//!
//! The chain's points are numbered k = 0..=N: its first end, the joints (k between segments
//! k-1 and k) and its last end.
//! - Tension at a joint: the connectivity force G_k (what segment k exerts on segment k-1,
//!   `step/joint_system.rs`) along the line of centres, N; positive pulls, negative
//!   compresses. It is the force of the sub-step's solve, taken with the axes at the sub-step's
//!   start, recorded when the sub-step is taken (`Fiber::record_tension`,
//!   `step/joint_system.rs`): at an output time, that of the last sub-step.
//!   At a free end zero; at a pinned end the pin's force along the end segment's axis.
//! - Bending moment at a joint: k_b times the joint's bend from its equilibrium, N m (the
//!   elastic torque of paper Eq. 20); zero at the ends (a pinned end turns freely).
//!
//! A segment carries, per [`SegmentInternalLoad`], the values at its centre: the mean of its
//! two ends' (the profile interpolated linearly between the joints), which a lagrangian cloud
//! of segment centres shows as the profile along the fibre (in a planar extension within
//! (l/L)^2 of the largest tension of slender-body theory's parabola, at every segment). The
//! fibre's largest tension and bending moment ([`crate::FiberDiagnostics`]) are the largest
//! at its points (joints and ends): what breaks it; they exceed the largest segment value by
//! the profile's curvature over a segment, 2 (l/L)^2 of the largest for the parabola (0.5 % at
//! N = 20).

use crate::fiber::Fiber;
use crate::Mat3;
use std::f64::consts::{E, PI};

/// Internal load at the centre of one segment: the mean of its two ends' (module docs).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SegmentInternalLoad {
    /// Axial force, N: positive tension, negative compression; 0 before the first step.
    pub tension: f64,
    /// Bending moment, N m.
    pub bending_moment: f64,
}

impl Fiber {
    /// The bending moment at point k of the chain, N m (zero at the ends).
    pub(crate) fn bending_moment(&self, k: usize) -> f64 {
        if k == 0 || k >= self.len() {
            return 0.0;
        }
        self.joints[k - 1].k_bend * self.joint_deviation(k - 1).0
    }

    /// Per segment the tension and bending moment at its centre.
    pub(crate) fn internal_loads(&self) -> Vec<SegmentInternalLoad> {
        let moments = self.bending_moments();
        (0..self.len())
            .map(|i| SegmentInternalLoad {
                tension: 0.5 * (self.tension[i] + self.tension[i + 1]),
                bending_moment: 0.5 * (moments[i] + moments[i + 1]),
            })
            .collect()
    }

    /// The bending moment at the points 0..=N, N m.
    pub(crate) fn bending_moments(&self) -> Vec<f64> {
        (0..=self.len()).map(|k| self.bending_moment(k)).collect()
    }

    /// The tension of the largest magnitude along the fibre, signed, N.
    pub(crate) fn max_tension(&self) -> f64 {
        self.tension
            .iter()
            .fold(0.0, |m: f64, &t| if t.abs() > m.abs() { t } else { m })
    }

    /// The elastoviscous number `mu_bar = 8 pi eta gamma L^4 / (E I c)` (Becker & Shelley
    /// 2001; `c = -ln(eps^2 e)`, `eps = d / 2L`), with `gamma` the largest strain rate
    /// `sqrt(2 E:E)` at the segments in the last sub-step (0 before the first step), `d` the
    /// length-weighted mean diameter and `E I` its bending stiffness. Below about 306 a fibre
    /// in shear stays straight; +inf for a fibre without bending stiffness (E = 0).
    pub(crate) fn elastoviscous_number(&self, viscosity: f64) -> f64 {
        elastoviscous_number(
            viscosity,
            self.strain_rate,
            self.total_length,
            self.mean_diameter(),
            self.spec().youngs_modulus,
        )
    }

    fn mean_diameter(&self) -> f64 {
        self.props
            .iter()
            .map(|p| p.length * p.diameter)
            .sum::<f64>()
            / self.total_length
    }
}

/// The strain rate `sqrt(2 E:E)` of a velocity gradient `L` (E its symmetric part), 1/s;
/// scaled so that it does not overflow before the result does.
pub fn strain_rate(gradient: &Mat3) -> f64 {
    let scale = gradient.amax();
    if scale == 0.0 || !scale.is_finite() {
        return scale;
    }
    let g = gradient / scale;
    let e = 0.5 * (g + g.transpose());
    scale * (2.0 * e.norm_squared()).sqrt()
}

/// `mu_bar = 8 pi eta gamma L^4 / (E I c)` for a fibre of length `length` and diameter
/// `diameter` with Young's modulus `youngs_modulus` in a flow of strain rate `strain_rate`
/// (see [`Fiber::elastoviscous_number`]); +inf when E = 0 and the rate is not, 0 at rest.
pub fn elastoviscous_number(
    viscosity: f64,
    strain_rate: f64,
    length: f64,
    diameter: f64,
    youngs_modulus: f64,
) -> f64 {
    let eps = diameter / (2.0 * length);
    let c = -(eps * eps * E).ln();
    let stiffness = youngs_modulus * PI * diameter.powi(4) / 64.0;
    let drive = 8.0 * PI * viscosity * strain_rate * length.powi(4);
    if drive == 0.0 {
        0.0
    } else {
        drive / (stiffness * c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The formula against a hand calculation, and its two limits.
    #[test]
    fn elastoviscous_number_by_hand() {
        // eta 1e-3 Pa s, gamma 10/s, L 1e-3 m, d 1e-5 m, E 1e9 Pa.
        let eps: f64 = 1e-5 / 2e-3;
        let c = -(eps * eps).ln() - 1.0;
        let ei = 1e9 * PI * 1e-20 / 64.0;
        let want = 8.0 * PI * 1e-3 * 10.0 * 1e-12 / (ei * c);
        let got = elastoviscous_number(1e-3, 10.0, 1e-3, 1e-5, 1e9);
        assert!((got - want).abs() <= 1e-12 * want, "{got} vs {want}");
        assert_eq!(elastoviscous_number(1e-3, 0.0, 1e-3, 1e-5, 0.0), 0.0);
        assert_eq!(
            elastoviscous_number(1e-3, 1.0, 1e-3, 1e-5, 0.0),
            f64::INFINITY
        );
    }

    /// sqrt(2 E:E) is the shear rate of simple shear and 2 e of planar extension, and does not
    /// overflow for gradients near the largest double.
    #[test]
    fn strain_rate_of_shear_extension_and_huge_gradients() {
        let mut shear = Mat3::zeros();
        shear[(0, 1)] = 3.0;
        assert!((strain_rate(&shear) - 3.0).abs() < 1e-15);
        let ext = Mat3::from_diagonal(&crate::Vec3::new(2.0, -2.0, 0.0));
        assert!((strain_rate(&ext) - 4.0).abs() < 1e-15);
        let huge = shear * 1e307;
        assert!((strain_rate(&huge) / 3e307 - 1.0).abs() < 1e-15);
        assert_eq!(strain_rate(&Mat3::zeros()), 0.0);
    }
}
