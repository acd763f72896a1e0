//! Jeffery's (1922) orbits of a spheroid in simple shear.

/// Jeffery's period of a spheroid of aspect ratio `r` in a shear of rate `shear_rate` (1/s),
/// s: `2 pi (r + 1/r) / shear_rate`.
pub fn jeffery_period(r: f64, shear_rate: f64) -> f64 {
    std::f64::consts::TAU * (r + 1.0 / r) / shear_rate
}
