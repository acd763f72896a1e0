//! Shared helpers of the physics tests: a seeded generator for bounded random inputs, and orbit
//! measurements. The reference solutions are `fiberfoam-reference`'s.
#![allow(dead_code)]

use fiberfoam_core::{AnalyticFlow, Cloud, CloudParams, FiberSpec, Mat3, Vec3};
// Not every test that includes this module measures a period.
#[allow(unused_imports)]
pub use fiberfoam_reference::jeffery_period;
use fiberfoam_reference::{free_bending_modes, BendingMode, SeededRng};

/// The reference crate's seeded generator, with the vectors and rotations the property tests draw.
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

/// One configuration of the every-option tests.
pub struct OptionCase {
    /// 1-based index, for messages.
    pub case: usize,
    /// What the case turns on, for messages.
    pub label: String,
    pub params: CloudParams,
    pub spec: FiberSpec,
    pub flow: AnalyticFlow,
}

/// Every option on a fibre of 8 segments (E `youngs_modulus`) in a general linear flow: free,
/// clamped (end and middle) and pinned (start and end) fibres, curved and straight-with-joint-
/// angle shapes, inertia on and off, twisting implicit, explicit and off, inertial drag off, on
/// and auto, gravity, both hydrodynamics (alternating over the cases and so over both shapes).
/// 15 cases, the core's default bending scheme.
pub fn every_option_cases(youngs_modulus: f64) -> Vec<OptionCase> {
    use fiberfoam_core::{Constraint, EquilibriumShape, Hydrodynamics, InertialDrag};
    let constraints = [
        Constraint::Free,
        Constraint::Clamped { segment: 0 },
        Constraint::Clamped { segment: 3 },
        Constraint::PinnedStart,
        Constraint::PinnedEnd,
    ];
    let mut cases = Vec::new();
    for constraint in constraints {
        for (inertia, twisting, implicit_twisting, inertial_drag, gravity) in [
            (true, true, true, InertialDrag::Off, false),
            (false, true, false, InertialDrag::On, true),
            (true, false, true, InertialDrag::Auto, true),
        ] {
            let case = cases.len() + 1;
            let mut p = CloudParams::default();
            p.fluid.viscosity = 1e-2;
            p.physics.inertia = inertia;
            p.physics.twisting = twisting;
            p.physics.implicit_twisting = implicit_twisting;
            p.physics.inertial_drag = inertial_drag;
            p.physics.auto_reynolds = 0.0;
            p.physics.gravity = gravity.then(|| Vec3::new(0.0, -9.81, 0.0));
            p.physics.hydrodynamics = if (case / 2) % 2 == 0 {
                Hydrodynamics::SlenderBody
            } else {
                Hydrodynamics::Segments
            };
            let mut spec = FiberSpec::straight(8, 1.6e-3, 2e-5);
            spec.youngs_modulus = youngs_modulus;
            spec.density = 2500.0;
            spec.direction = Vec3::new(1.0, 0.3, 0.2);
            spec.constraint = constraint;
            spec.shape = if case % 2 == 0 {
                EquilibriumShape::Arc { radius: 3e-3 }
            } else {
                EquilibriumShape::JointAngles((0..7).map(|j| (0.02 * j as f64, 0.05)).collect())
            };
            let flow = AnalyticFlow::Linear {
                velocity: Vec3::new(1e-4, 0.0, 2e-5),
                gradient: Mat3::new(0.0, 3.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, -0.5),
            };
            let label = format!(
                "{constraint:?}, {:?}, inertia {inertia}, twisting {twisting}/{implicit_twisting}, \
                 {inertial_drag:?}, gravity {gravity}",
                p.physics.hydrodynamics
            );
            cases.push(OptionCase {
                case,
                label,
                params: p,
                spec,
                flow,
            });
        }
    }
    cases
}

/// The extremes of the stability sweep around N = 20, l/d = 20, d = 10 um, E = 1 GPa in water:
/// (N, l/d, E in Pa, segment Reynolds number of a cross flow or none for a shear).
pub const STABILITY_EXTREMES: [(usize, f64, f64, Option<f64>); 9] = [
    (20, 20.0, 1e9, None),
    (20, 20.0, 1e5, None),
    (20, 20.0, 1e12, None),
    (20, 3.0, 1e9, None),
    (20, 1000.0, 1e9, None),
    (2, 20.0, 1e9, None),
    (400, 20.0, 1e9, None),
    (20, 20.0, 1e11, Some(1.0)),
    (20, 20.0, 1e11, Some(1e4)),
];

/// A case of the stability sweep with `params` (its fluid set here): a shear of 10 1/s, or with
/// a Reynolds number the fibre clamped at its middle in a uniform cross flow with inertial drag;
/// every segment turned by a random 1e-3 rad from `rng` and the joints closed.
pub fn stability_case(
    (n, aspect, young, reynolds): (usize, f64, f64, Option<f64>),
    mut params: CloudParams,
    rng: &mut Rng,
) -> (Cloud, AnalyticFlow) {
    use fiberfoam_core::{Constraint, InertialDrag};
    let d = 1e-5;
    params.fluid.viscosity = 1e-3;
    let mut spec = FiberSpec::straight(n, aspect * d * n as f64, d);
    spec.youngs_modulus = young;
    let cross_flow = 1e-4;
    let flow = match reynolds {
        Some(re) => {
            // Re_s = rho d U / eta through the fluid density.
            params.fluid.density = re * 1e-3 / (d * cross_flow);
            params.physics.inertial_drag = InertialDrag::On;
            spec.direction = Vec3::y();
            spec.constraint = Constraint::Clamped { segment: n / 2 };
            AnalyticFlow::Uniform {
                velocity: Vec3::new(cross_flow, 0.0, 0.0),
            }
        }
        None => {
            spec.direction = Vec3::new(1.0, -1.0, 0.0);
            AnalyticFlow::Shear { shear_rate: 10.0 }
        }
    };
    let mut cloud = single(params, &spec);
    let mut states = cloud.segments(0).unwrap().to_vec();
    let l = spec.length / n as f64;
    for s in states.iter_mut() {
        let phi = Vec3::new(
            rng.uniform(-1e-3, 1e-3),
            rng.uniform(-1e-3, 1e-3),
            rng.uniform(-1e-3, 1e-3),
        );
        s.frame = nalgebra::Rotation3::new(phi).into_inner() * s.frame;
    }
    for i in 1..n {
        let prev = states[i - 1];
        states[i].position = prev.position + prev.axis() * (0.5 * l) + states[i].axis() * (0.5 * l);
    }
    cloud.restore_fiber(0, &states).unwrap();
    (cloud, flow)
}

/// Every number of every segment's state is finite.
pub fn state_is_finite(cloud: &Cloud) -> bool {
    cloud.segments(0).unwrap().iter().all(|s| {
        s.position
            .iter()
            .chain(s.frame.iter())
            .chain(s.velocity.iter())
            .chain(s.angular_velocity.iter())
            .all(|v| v.is_finite())
    })
}

/// The free-free mode case: a straight chain of 40 segments (l = 0.1 mm, d = 10 um, E = 1 GPa)
/// in a fluid of 1 Pa s at rest, the paper's segment drag (for which
/// `fiberfoam_reference::free_bending_modes` is exact), implicit bending, no inertia, no twisting,
/// `integration`; bent along its first bending mode, largest joint angle 1e-4 rad. Returns the
/// cloud and the mode (its exact decay rate and joint angles).
pub fn first_mode_case(integration: fiberfoam_core::TimeIntegration) -> (Cloud, BendingMode) {
    let (n, l, d, eta, young) = (40usize, 1e-4, 1e-5, 1.0, 1e9);
    let mode = free_bending_modes(n, l, d, eta, young).unwrap().remove(0);
    let mut p = CloudParams::paper();
    p.physics.bending = fiberfoam_core::Bending::Implicit;
    p.substepping.time_integration = integration;
    p.fluid.viscosity = eta;
    p.physics.inertia = false;
    p.physics.twisting = false;
    let mut spec = FiberSpec::straight(n, n as f64 * l, d);
    spec.youngs_modulus = young;
    spec.direction = Vec3::x();
    spec.bend_plane_normal = Some(Vec3::z());
    let mut cloud = single(p, &spec);
    mode.bend(&mut cloud, 0, 1e-4).unwrap();
    (cloud, mode)
}
