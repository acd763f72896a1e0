//! The rigid pendulum: a uniform solid cylinder swinging about one end under gravity.

use std::f64::consts::{PI, TAU};

/// Arithmetic-geometric mean.
fn agm(mut a: f64, mut b: f64) -> f64 {
    for _ in 0..60 {
        let (a1, b1) = (0.5 * (a + b), (a * b).sqrt());
        a = a1;
        b = b1;
        if (a - b).abs() < 1e-16 * a {
            break;
        }
    }
    a
}

/// Exact period of a uniform solid cylinder of length `l` and diameter `d` (m) swinging about
/// one end in gravity `g` (m/s2) with amplitude `amplitude` (rad):
/// `T0 2 K(sin(amplitude/2)) / pi`, `T0 = 2 pi sqrt(I / (m g l/2))`, `I = m (d^2/16 + l^2/3)`.
/// Returns (exact, small-amplitude thin-rod 2 pi sqrt(2l/(3g))), s.
pub fn pendulum_periods(l: f64, d: f64, g: f64, amplitude: f64) -> (f64, f64) {
    let i_over_m = d * d / 16.0 + l * l / 3.0;
    let t0 = TAU * (i_over_m / (g * l / 2.0)).sqrt();
    let k = (0.5 * amplitude).sin();
    let big_k = PI / (2.0 * agm(1.0, (1.0 - k * k).sqrt()));
    (t0 * 2.0 * big_k / PI, TAU * (2.0 * l / (3.0 * g)).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Small swings: the thin rod's `2 pi sqrt(2l/(3g))` (a thin rod: d << l); large ones are
    /// slower, by `1 + a^2/16` to leading order.
    #[test]
    fn small_swings_have_the_thin_rod_period() {
        let (exact, thin) = pendulum_periods(0.1, 1e-6, 9.81, 1e-4);
        assert!((exact - thin).abs() < 1e-8 * thin, "{exact} vs {thin}");
        let a = 0.2;
        let (large, _) = pendulum_periods(0.1, 1e-6, 9.81, a);
        let leading = thin * (1.0 + a * a / 16.0);
        assert!(
            (large - leading).abs() < 1e-4 * thin,
            "{large} vs {leading}"
        );
    }
}
