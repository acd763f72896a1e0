//! Shared helpers of the physics tests: a seeded generator for bounded random inputs, and orbit
//! measurements.
#![allow(dead_code)]

use fiberfoam_core::{AnalyticFlow, Cloud, CloudParams, FiberSpec, Mat3, SeededRng, Vec3};

/// The core's seeded generator, with the vectors and rotations the property tests draw.
pub struct Rng(SeededRng);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(SeededRng::new(seed))
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0.uniform(lo, hi)
    }
    pub fn unit_vector(&mut self) -> Vec3 {
        loop {
            let v = Vec3::new(
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
                self.uniform(-1.0, 1.0),
            );
            let n = v.norm();
            if n > 0.1 && n <= 1.0 {
                return v / n;
            }
        }
    }
    /// A random rotation matrix.
    pub fn rotation(&mut self) -> Mat3 {
        let axis = self.unit_vector();
        let angle = self.uniform(0.0, std::f64::consts::TAU);
        nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle)
            .into_inner()
    }
}

/// Jeffery's period of a spheroid of aspect ratio r in shear rate g.
pub fn jeffery_period(r: f64, shear_rate: f64) -> f64 {
    std::f64::consts::TAU * (r + 1.0 / r) / shear_rate
}

/// Runs a one-fibre cloud in shear and returns the time at which the end-to-end vector's
/// angle in the x-y plane has turned by one full revolution (linear interpolation between
/// steps), or None if it did not within `t_max`.
pub fn measure_period(cloud: &mut Cloud, shear_rate: f64, dt: f64, t_max: f64) -> Option<f64> {
    let flow = AnalyticFlow::Shear { shear_rate };
    let angle = |c: &Cloud| {
        let e = c.diagnostics(0).unwrap().end_to_end;
        e.y.atan2(e.x)
    };
    let start = angle(cloud);
    let mut prev = start;
    let mut turned = 0.0;
    let mut t = 0.0;
    while t < t_max {
        cloud.step(dt, &flow).unwrap();
        t += dt;
        let a = angle(cloud);
        let mut d = a - prev;
        if d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        } else if d < -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        let before = turned;
        turned += d;
        prev = a;
        // Shear (gamma_dot y, 0, 0) turns fibres clockwise: the angle decreases.
        if turned <= -std::f64::consts::TAU {
            let frac = (-std::f64::consts::TAU - before) / (turned - before);
            return Some(t - dt + frac * dt);
        }
    }
    None
}

/// A one-fibre cloud.
pub fn single(params: CloudParams, spec: &FiberSpec) -> Cloud {
    let mut c = Cloud::new(params).unwrap();
    c.add_fiber(spec).unwrap();
    c
}

/// Both bending schemes: every physics test runs under each.
pub const SCHEMES: [fiberfoam_core::Bending; 2] = [
    fiberfoam_core::Bending::Explicit,
    fiberfoam_core::Bending::Implicit,
];

/// `params` with the bending scheme `bending`.
pub fn with_bending(mut params: CloudParams, bending: fiberfoam_core::Bending) -> CloudParams {
    params.physics.bending = bending;
    params
}
