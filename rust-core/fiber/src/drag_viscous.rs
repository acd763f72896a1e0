//! Viscous drag of a segment: Kim & Karrila's resistance functions of a prolate spheroid with
//! Cox's equivalent aspect ratio (paper Eqs. 7-14, with the corrected Y^C of the model notes).

use crate::{Mat3, Vec3};

/// Smallest segment aspect ratio l/d accepted: Cox's `r_e = 1.24 r_c / sqrt(ln r_c)` diverges as
/// r_c -> 1 and falls below 1 (an oblate "spheroid") for r_c < 1.9. At r_c = 2.0, r_e = 2.98.
pub const MIN_SEGMENT_ASPECT_RATIO: f64 = 2.0;

/// Smallest segment aspect ratio l/d inside the range of Cox's fit. Cox's formula is a
/// slender-body result, fitted to cylinders of large aspect ratio; between
/// [`MIN_SEGMENT_ASPECT_RATIO`] and this value it is extrapolated (r_e = 2.98 at l/d = 2, 3.55 at
/// l/d = 3) and the segments are accepted with a warning: the runner prints one, the diagnostics
/// count them (`FiberDiagnostics::extrapolated_drag_segments`, also at the C ABI) and the
/// function object logs one. 3 is where the model notes put "well above 1"; no published error
/// bound for the segments exists below l/d = 10 (Lindstrom & Uesaka: period within 3.4 % for
/// l/d >= 10, two-way coupled).
pub const COX_FIT_MIN_ASPECT_RATIO: f64 = 3.0;

/// How many of the aspect ratios `l/d` lie below [`COX_FIT_MIN_ASPECT_RATIO`], and the smallest
/// of them (+inf for none).
pub(crate) fn extrapolated_drag_segments(aspect_ratios: impl Iterator<Item = f64>) -> (usize, f64) {
    aspect_ratios.fold((0, f64::INFINITY), |(n, min), r| {
        (n + usize::from(r < COX_FIT_MIN_ASPECT_RATIO), min.min(r))
    })
}

/// Cox's (1971) equivalent spheroid aspect ratio of a cylinder of aspect ratio `r_c = l/d`.
pub fn cox_equivalent_aspect_ratio(r_c: f64) -> f64 {
    1.24 * r_c / r_c.ln().sqrt()
}

/// Dimensionless resistance functions of a prolate spheroid of eccentricity e. X^A, Y^A, X^C and
/// Y^C tend to 1 as e -> 0 (a sphere); Y^H = Y^C e^2 / (2 - e^2) tends to 0 there, as a sphere
/// has no shape coupling to the strain rate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpheroidCoefficients {
    pub e: f64,
    /// Translation along the axis.
    pub xa: f64,
    /// Translation across the axis.
    pub ya: f64,
    /// Rotation about the axis.
    pub xc: f64,
    /// Rotation about a transverse axis.
    pub yc: f64,
    /// Coupling of a transverse rotation with the strain rate.
    pub yh: f64,
}

impl SpheroidCoefficients {
    /// From the eccentricity e in (0, 1). The closed forms lose about `-2 log10(e)` digits to
    /// cancellation as e -> 0; segments (l/d >= 2, so e >= 0.94) are far from that.
    pub fn from_eccentricity(e: f64) -> SpheroidCoefficients {
        let e2 = e * e;
        let e3 = e2 * e;
        let l = 2.0 * e.atanh();
        let dxa = -2.0 * e + (1.0 + e2) * l;
        SpheroidCoefficients {
            e,
            xa: 8.0 / 3.0 * e3 / dxa,
            ya: 16.0 / 3.0 * e3 / (2.0 * e + (3.0 * e2 - 1.0) * l),
            xc: 4.0 / 3.0 * e3 * (1.0 - e2) / (2.0 * e - (1.0 - e2) * l),
            yc: 4.0 / 3.0 * e3 * (2.0 - e2) / dxa,
            yh: 4.0 / 3.0 * e3 * e2 / dxa,
        }
    }

    /// For a cylindrical segment of aspect ratio `l/d`, through Cox's equivalent spheroid
    /// (major axis l, minor axis from Eq. 8).
    pub fn for_cylinder(aspect_ratio: f64) -> SpheroidCoefficients {
        let r_e = cox_equivalent_aspect_ratio(aspect_ratio);
        Self::from_eccentricity((1.0 - 1.0 / (r_e * r_e)).sqrt())
    }

    /// Bretherton's shape factor Y^H / Y^C = (r_e^2 - 1)/(r_e^2 + 1).
    pub fn shape_factor(&self) -> f64 {
        self.yh / self.yc
    }
}

/// The viscous resistance of one segment, as the scalars of `a I + b zz` forms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ViscousResistance {
    /// Translational: A = 3 pi eta l (Y^A I + (X^A - Y^A) zz): (transverse, axial) resistance.
    pub trans_perp: f64,
    pub trans_axial: f64,
    /// Rotational: C = pi eta l^3 (Y^C I + (X^C - Y^C) zz).
    pub rot_perp: f64,
    pub rot_axial: f64,
    /// Strain coupling: (H : E) = pi eta l^3 Y^H z x (E z).
    pub strain: f64,
}

impl ViscousResistance {
    pub(crate) fn new(viscosity: f64, length: f64, c: &SpheroidCoefficients) -> Self {
        let t = 3.0 * std::f64::consts::PI * viscosity * length;
        let r = std::f64::consts::PI * viscosity * length.powi(3);
        ViscousResistance {
            trans_perp: t * c.ya,
            trans_axial: t * c.xa,
            rot_perp: r * c.yc,
            rot_axial: r * c.xc,
            strain: r * c.yh,
        }
    }
}

/// `perp (I - zz) + axial zz`.
#[inline]
pub(crate) fn axisymmetric(perp: f64, axial: f64, z: &Vec3) -> Mat3 {
    let zz = z * z.transpose();
    Mat3::from_diagonal_element(perp) + zz * (axial - perp)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_tend_to_one_for_a_sphere() {
        for e in [1e-2, 3e-3] {
            let c = SpheroidCoefficients::from_eccentricity(e);
            for (name, v) in [("XA", c.xa), ("YA", c.ya), ("XC", c.xc), ("YC", c.yc)] {
                // The leading corrections are O(e^2) with coefficients below 2 (X^C's is 6/5);
                // the closed forms' round-off grows as 1e-16 / e^3.
                assert!(
                    (v - 1.0).abs() < 2.0 * e * e + 1e-16 / e.powi(3),
                    "{name}({e}) = {v}"
                );
            }
            // Y^H = Y^C e^2 / (2 - e^2) vanishes for a sphere (no shape coupling), like e^2 / 2.
            assert!((c.yh / (0.5 * e * e) - 1.0).abs() < 2.0 * e * e + 1e-16 / e.powi(5));
        }
    }

    #[test]
    fn shape_factor_is_brethertons() {
        for r_c in [2.0, 3.0, 10.0, 180.0, 1000.0] {
            let r_e = cox_equivalent_aspect_ratio(r_c);
            let c = SpheroidCoefficients::for_cylinder(r_c);
            let e2 = c.e * c.e;
            assert!((c.yh / c.yc - e2 / (2.0 - e2)).abs() < 1e-13);
            let bretherton = (r_e * r_e - 1.0) / (r_e * r_e + 1.0);
            assert!((c.shape_factor() - bretherton).abs() < 1e-12, "r_c {r_c}");
            // All resistances positive (the printed Y^C would be negative).
            assert!(c.xa > 0.0 && c.ya > 0.0 && c.xc > 0.0 && c.yc > 0.0 && c.yh > 0.0);
            // A prolate body: easier to move along its axis than across.
            assert!(c.xa < c.ya);
        }
    }
}
