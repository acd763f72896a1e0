//! The bending modes of a straight free chain in fluid at rest: the exact linear relaxation that
//! the bending schemes are measured against (tests, the `mode-damping` report).
//!
//! Small deflections in the x-y plane of a straight chain of N segments of length l along x, the
//! paper's segment drag (hydrodynamics `segments`), no inertia, twisting irrelevant (planar). The
//! coordinates are `q = (Y, phi_0 .. phi_{N-1})`: the transverse position of the chain's start
//! and the segment angles. The segment centres are at `y_i = Y + l sum_{m<i} phi_m + (l/2) phi_i`,
//! so the chain stays connected. With the transverse and rotational resistances of one segment
//! `zeta_t = 3 pi eta l Y^A` and `zeta_r = pi eta l^3 Y^C` (Cox's equivalent spheroid) the
//! resistance is `R = sum_i zeta_t grad(y_i) grad(y_i)^T + zeta_r e_i e_i^T`. The stiffness
//! comes from the bending energy `k_b/2 sum_j (phi_{j+1} - phi_j)^2`, `k_b = E I / l`. The motion
//! is `R q' = -K q`: every mode decays as `exp(-rate t)`, `rate` an eigenvalue of `R^-1 K`. Two
//! are zero (translation and rotation of the whole chain), and the other N - 1 are the bending
//! modes. A scheme's sub-step of h multiplies a mode by its amplification factor: exactly
//! `exp(-rate h)`; implicit (backward) Euler `1/(1 + rate h)`; explicit Euler `1 - rate h`.

use fiberfoam_core::{Cloud, Error, SpheroidCoefficients, Vec3, MIN_SEGMENT_ASPECT_RATIO};

/// An invalid input, in the core's error type.
fn invalid(key: &str, value: impl std::fmt::Display, allowed: &str) -> Error {
    Error::InvalidParameter {
        key: key.to_string(),
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

/// One bending mode of a straight free chain.
#[derive(Clone, Debug, PartialEq)]
pub struct BendingMode {
    /// Decay rate of the mode in the exact linear motion, 1/s.
    pub rate: f64,
    /// The joint angles `phi_{j+1} - phi_j` of the mode (N - 1 values, arbitrary scale), rad.
    pub joint_angles: Vec<f64>,
}

/// Most segments [`free_bending_modes`] takes: its eigenproblem is dense, O(N^2) memory and
/// O(N^3) time (a second at this size); a larger count is an error, not an allocation that
/// could fail.
pub const MAX_MODE_SEGMENTS: usize = 1000;

/// The N - 1 bending modes of a straight free chain of `segments` segments of `segment_length`
/// (m) and `diameter` (m), Young's modulus `youngs_modulus` (Pa), in a fluid of `viscosity`
/// (Pa s) at rest, slowest first. See the module docs for the model.
pub fn free_bending_modes(
    segments: usize,
    segment_length: f64,
    diameter: f64,
    viscosity: f64,
    youngs_modulus: f64,
) -> Result<Vec<BendingMode>, Error> {
    if !(2..=MAX_MODE_SEGMENTS).contains(&segments) {
        return Err(invalid(
            "segments",
            segments,
            &format!("2 to {MAX_MODE_SEGMENTS} (a single segment does not bend)"),
        ));
    }
    for (key, v) in [
        ("segment_length", segment_length),
        ("diameter", diameter),
        ("viscosity", viscosity),
        ("youngs_modulus", youngs_modulus),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(invalid(key, v, "finite and > 0"));
        }
    }
    let aspect = segment_length / diameter;
    if aspect < MIN_SEGMENT_ASPECT_RATIO {
        return Err(invalid(
            "segment_length",
            segment_length,
            &format!("at least {MIN_SEGMENT_ASPECT_RATIO} diameters (the segment drag's range)"),
        ));
    }
    let (n, l) = (segments, segment_length);
    let c = SpheroidCoefficients::for_cylinder(l / diameter);
    let pi = std::f64::consts::PI;
    let zeta_t = 3.0 * pi * viscosity * l * c.ya;
    let zeta_r = pi * viscosity * l.powi(3) * c.yc;
    let k_b = youngs_modulus * pi * diameter.powi(4) / 64.0 / l;
    let dim = n + 1;
    let mut r = nalgebra::DMatrix::<f64>::zeros(dim, dim);
    let mut k = nalgebra::DMatrix::<f64>::zeros(dim, dim);
    let mut g = nalgebra::DVector::<f64>::zeros(dim);
    for i in 0..n {
        g.fill(0.0);
        g[0] = 1.0;
        for m in 0..i {
            g[1 + m] = l;
        }
        g[1 + i] = 0.5 * l;
        r += &g * g.transpose() * zeta_t;
        r[(1 + i, 1 + i)] += zeta_r;
    }
    for j in 0..n - 1 {
        let (a, b) = (1 + j, 2 + j);
        k[(a, a)] += k_b;
        k[(b, b)] += k_b;
        k[(a, b)] -= k_b;
        k[(b, a)] -= k_b;
    }
    // L^-1 K L^-T with R = L L^T: symmetric, the same eigenvalues as R^-1 K; its eigenvectors
    // u give the modes q = L^-T u.
    let chol = r.cholesky().ok_or_else(|| {
        invalid(
            "segment_length",
            l,
            "a chain whose drag resistance is positive definite",
        )
    })?;
    let l_inv = chol.l().try_inverse().ok_or_else(|| {
        invalid(
            "segment_length",
            l,
            "a chain whose drag resistance is invertible",
        )
    })?;
    let eig = (&l_inv * &k * l_inv.transpose()).symmetric_eigen();
    let mut order: Vec<usize> = (0..dim).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    if eig.eigenvalues.iter().any(|v| !v.is_finite()) {
        return Err(invalid(
            "segment_length / diameter",
            aspect,
            "a segment whose drag and stiffness are finite",
        ));
    }
    // The two rigid-body modes (rate zero to round-off) come first.
    Ok(order[2..]
        .iter()
        .map(|&idx| {
            let q = l_inv.transpose() * eig.eigenvectors.column(idx);
            BendingMode {
                rate: eig.eigenvalues[idx],
                joint_angles: (0..n - 1).map(|j| q[2 + j] - q[1 + j]).collect(),
            }
        })
        .collect())
}

impl BendingMode {
    /// Bends fibre `fiber` of `cloud` (a straight chain, any direction in the x-y plane) in the
    /// x-y plane along the mode, the largest joint angle `peak` rad, every joint closed.
    pub fn bend(&self, cloud: &mut Cloud, fiber: usize, peak: f64) -> Result<(), Error> {
        let mut states = cloud.segments(fiber)?.to_vec();
        let lengths = cloud.segment_lengths(fiber)?.to_vec();
        if states.len() != self.joint_angles.len() + 1 {
            return Err(Error::BufferLength {
                name: "joint_angles",
                expected: states.len().saturating_sub(1),
                got: self.joint_angles.len(),
            });
        }
        let largest = self.joint_angles.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        let amplitude = peak / largest;
        if !(peak.is_finite() && amplitude.is_finite()) {
            return Err(invalid(
                "peak",
                peak,
                "a finite joint angle, rad, of a mode with a joint that bends",
            ));
        }
        let mut angle = 0.0;
        for (i, state) in states.iter_mut().enumerate() {
            if i > 0 {
                angle += amplitude * self.joint_angles[i - 1];
            }
            let turn = nalgebra::Rotation3::from_axis_angle(&Vec3::z_axis(), angle).into_inner();
            state.frame = turn * state.frame;
        }
        for i in 1..states.len() {
            let prev = states[i - 1];
            states[i].position = prev.position
                + prev.axis() * (0.5 * lengths[i - 1])
                + states[i].axis() * (0.5 * lengths[i]);
        }
        cloud.restore_fiber(fiber, &states)
    }

    /// The mode's amplitude in fibre `fiber` of `cloud`: its joint angles in the x-y plane
    /// projected on the mode's (1 for the shape [`BendingMode::bend`] makes with
    /// `peak = max |joint_angles|`).
    pub fn amplitude(&self, cloud: &Cloud, fiber: usize) -> Result<f64, Error> {
        let s = cloud.segments(fiber)?;
        if s.len() != self.joint_angles.len() + 1 {
            return Err(Error::BufferLength {
                name: "joint_angles",
                expected: s.len().saturating_sub(1),
                got: self.joint_angles.len(),
            });
        }
        let norm2: f64 = self.joint_angles.iter().map(|m| m * m).sum();
        let projection: f64 = self
            .joint_angles
            .iter()
            .enumerate()
            .map(|(j, m)| {
                let (a, b) = (s[j].axis(), s[j + 1].axis());
                a.cross(&b).z.atan2(a.dot(&b)) * m
            })
            .sum();
        Ok(projection / norm2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_two_segment_chain_has_one_mode_at_the_hand_derived_rate() {
        // N = 2: the one bending mode is phi_0 = a, phi_1 = -a. Both centres are then at
        // Y + (l/2) a, and with no net force they stay put: each segment turns about its own
        // centre. Dissipation 2 zeta_r a'^2, energy k_b (2a)^2 / 2: 2 zeta_r a' = -4 k_b a.
        let (l, d, eta, e) = (1e-4, 1e-5, 1.0, 1e9);
        let modes = free_bending_modes(2, l, d, eta, e).unwrap();
        assert_eq!(modes.len(), 1);
        let c = SpheroidCoefficients::for_cylinder(l / d);
        let pi = std::f64::consts::PI;
        let zeta_r = pi * eta * l.powi(3) * c.yc;
        let k_b = e * pi * d.powi(4) / 64.0 / l;
        let exact = 2.0 * k_b / zeta_r;
        assert!(
            (modes[0].rate - exact).abs() < 1e-10 * exact,
            "{} against {exact}",
            modes[0].rate
        );
    }

    #[test]
    fn rates_rise_and_the_stiffest_mode_zig_zags() {
        let modes = free_bending_modes(20, 1e-4, 1e-5, 1.0, 1e9).unwrap();
        assert_eq!(modes.len(), 19);
        assert!(modes.windows(2).all(|w| w[0].rate < w[1].rate));
        assert!(modes[0].rate > 0.0);
        // The slowest mode bends every joint the same way; the stiffest alternates.
        let first = &modes[0].joint_angles;
        assert!(first.iter().all(|a| a * first[0] > 0.0));
        let last = &modes[18].joint_angles;
        assert!(last.windows(2).all(|w| w[0] * w[1] < 0.0));
    }

    #[test]
    fn bad_input_is_an_error() {
        for (n, l, d, eta, e, key) in [
            (1, 1e-4, 1e-5, 1.0, 1e9, "segments"),
            (MAX_MODE_SEGMENTS + 1, 1e-4, 1e-5, 1.0, 1e9, "segments"),
            (5, 1e-5, 1e-5, 1.0, 1e9, "segment_length"),
            (5, 1e300, 1e-300, 1.0, 1e9, "segment_length"),
            (5, 0.0, 1e-5, 1.0, 1e9, "segment_length"),
            (5, 1e-4, f64::NAN, 1.0, 1e9, "diameter"),
            (5, 1e-4, 1e-5, -1.0, 1e9, "viscosity"),
            (5, 1e-4, 1e-5, 1.0, f64::INFINITY, "youngs_modulus"),
        ] {
            match free_bending_modes(n, l, d, eta, e) {
                Err(Error::InvalidParameter { key: k, .. }) => assert_eq!(k, key),
                other => panic!("{key}: {other:?}"),
            }
        }
    }
}
