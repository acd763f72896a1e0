//! The C parameter structs, their defaults, and their translation into the core's types.

use fiberfoam_core::{
    Bending, CloudParams, Constraint, EquilibriumShape, FiberSpec, Hydrodynamics, InertialDrag,
    TimeIntegration, Vec3,
};

use crate::status::{fiberfoam_status, guard, Failure, Sink};

/// `fiberfoam_cloud_params.inertial_drag`: never compute the inertial drag.
pub const FIBERFOAM_INERTIAL_DRAG_OFF: i32 = 0;
/// `fiberfoam_cloud_params.inertial_drag`: always compute the inertial drag.
pub const FIBERFOAM_INERTIAL_DRAG_ON: i32 = 1;
/// `fiberfoam_cloud_params.inertial_drag`: per segment, when its Reynolds number exceeds
/// `auto_reynolds`.
pub const FIBERFOAM_INERTIAL_DRAG_AUTO: i32 = 2;

/// `fiberfoam_cloud_params.hydrodynamics`: each segment carries its share of the whole fibre's
/// slender-body resistance (results independent of the number of segments; the default).
pub const FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY: i32 = 0;
/// `fiberfoam_cloud_params.hydrodynamics`: the paper's model, each segment an isolated Cox
/// spheroid of its own aspect ratio.
pub const FIBERFOAM_HYDRODYNAMICS_SEGMENTS: i32 = 1;
/// `fiberfoam_cloud_params.bending`: the bending torque implicit (linearised, solved with the
/// drag and the connectivity forces): no bending time-step limit. The default.
pub const FIBERFOAM_BENDING_IMPLICIT: i32 = 0;
/// `fiberfoam_cloud_params.bending`: the paper's explicit bending torque, with its limit.
pub const FIBERFOAM_BENDING_EXPLICIT: i32 = 1;
/// `fiberfoam_cloud_params.time_integration`: one linearly implicit Euler step per sub-step
/// (first order). The default.
pub const FIBERFOAM_TIME_INTEGRATION_EULER: i32 = 0;
/// `fiberfoam_cloud_params.time_integration`: Richardson extrapolation of the Euler step (second
/// order, three solves per sub-step).
pub const FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED: i32 = 1;

/// `fiberfoam_fiber_params.constraint`: a free fibre.
pub const FIBERFOAM_CONSTRAINT_FREE: i32 = 0;
/// `fiberfoam_fiber_params.constraint`: segment `clamped_segment` has a fixed position and frame.
pub const FIBERFOAM_CONSTRAINT_CLAMPED: i32 = 1;
/// `fiberfoam_fiber_params.constraint`: the first end point is fixed, the fibre turns about it.
pub const FIBERFOAM_CONSTRAINT_PINNED_START: i32 = 2;
/// `fiberfoam_fiber_params.constraint`: the last end point is fixed.
pub const FIBERFOAM_CONSTRAINT_PINNED_END: i32 = 3;

/// Parameters of a cloud: the fluid, the physics terms, sub-stepping. Fill it with
/// `fiberfoam_cloud_params_default` and change what differs. Flags are 0 or 1; any other value
/// is rejected with FIBERFOAM_INVALID_PARAMETER naming the field.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct fiberfoam_cloud_params {
    /// Dynamic viscosity, Pa s (default 1.0).
    pub viscosity: f64,
    /// Fluid density, kg/m3 (default 1000). Used by inertial drag and buoyancy.
    pub fluid_density: f64,
    /// Segment mass and rotational inertia, 0/1 (default 1).
    pub inertia: i32,
    /// One of FIBERFOAM_INERTIAL_DRAG_* (default FIBERFOAM_INERTIAL_DRAG_OFF).
    pub inertial_drag: i32,
    /// Cross-flow drag coefficient C_D of the inertial drag (default 1).
    pub drag_coefficient: f64,
    /// Segment Reynolds number above which FIBERFOAM_INERTIAL_DRAG_AUTO switches the inertial
    /// drag on (default 0.1).
    pub auto_reynolds: f64,
    /// Twisting torques, 0/1 (default 1).
    pub twisting: i32,
    /// Gravity and buoyancy, 0/1 (default 0).
    pub gravity: i32,
    /// Gravitational acceleration, m/s2, used when `gravity` = 1 (default 0, 0, -9.81).
    pub gravity_vector: [f64; 3],
    /// Automatic sub-stepping below the stability limit, 0/1 (default 1).
    pub automatic_substepping: i32,
    /// Fraction of the stability limit used per sub-step, in (0, 1] (default 0.5).
    pub substep_safety: f64,
    /// Most sub-steps of one fibre in one step (default 10000000).
    pub max_substeps: u32,
    /// Relative Tikhonov parameter of the connectivity system, in [0, 1e-3) (default 1e-12).
    pub regularisation: f64,
    /// Worker threads, 0 = all cores (default 1).
    pub threads: u32,
    /// One of FIBERFOAM_HYDRODYNAMICS_* (default FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY).
    pub hydrodynamics: i32,
    /// One of FIBERFOAM_BENDING_* (default FIBERFOAM_BENDING_IMPLICIT).
    pub bending: i32,
    /// One of FIBERFOAM_TIME_INTEGRATION_* (default FIBERFOAM_TIME_INTEGRATION_EULER).
    pub time_integration: i32,
}

/// One fibre. Fill it with `fiberfoam_fiber_params_default`, then set at least `segments`,
/// `length` and `diameter` (their defaults are 0, which `fiberfoam_cloud_add_fiber` rejects).
/// Flags are 0 or 1; any other value is rejected with FIBERFOAM_INVALID_PARAMETER naming the
/// field.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct fiberfoam_fiber_params {
    /// Number of segments, >= 1 (default 0: must be set).
    pub segments: u32,
    /// Whole fibre length, m (default 0: must be set).
    pub length: f64,
    /// Segment diameter, m (default 0: must be set).
    pub diameter: f64,
    /// Fibre density, kg/m3 (default 1380).
    pub density: f64,
    /// Young's modulus, Pa (default 2e9).
    pub youngs_modulus: f64,
    /// 0: the shear modulus is E / (2 (1 + 0.35)); 1: `shear_modulus` (default 0).
    pub has_shear_modulus: i32,
    /// Shear modulus, Pa, used when `has_shear_modulus` = 1.
    pub shear_modulus: f64,
    /// Centre of the end-to-end chord, m (default 0, 0, 0).
    pub centre: [f64; 3],
    /// Direction from the first to the last end point (default 1, 0, 0).
    pub direction: [f64; 3],
    /// Radius of the stress-free circular arc, m; 0 = straight (default 0).
    pub curvature_radius: f64,
    /// 0: the arc bends in a plane chosen by the core; 1: normal to `bend_plane_normal`
    /// (default 0).
    pub has_bend_plane_normal: i32,
    /// Normal of the bending plane, used when `has_bend_plane_normal` = 1.
    pub bend_plane_normal: [f64; 3],
    /// One of FIBERFOAM_CONSTRAINT_* (default FIBERFOAM_CONSTRAINT_FREE).
    pub constraint: i32,
    /// The held segment, used when `constraint` = FIBERFOAM_CONSTRAINT_CLAMPED (default 0).
    pub clamped_segment: u32,
    /// 0: the fibre starts in its stress-free shape; 1: it starts as a circular arc of
    /// `initial_curvature_radius` (default 0).
    pub has_initial_shape: i32,
    /// Radius of the arc the fibre starts in, m; 0 = straight. Used when `has_initial_shape` = 1.
    pub initial_curvature_radius: f64,
}

impl Default for fiberfoam_cloud_params {
    fn default() -> Self {
        let p = CloudParams::default();
        let gravity = p.physics.gravity.unwrap_or(Vec3::new(0.0, 0.0, -9.81));
        fiberfoam_cloud_params {
            viscosity: p.fluid.viscosity,
            fluid_density: p.fluid.density,
            inertia: p.physics.inertia.into(),
            inertial_drag: match p.physics.inertial_drag {
                InertialDrag::Off => FIBERFOAM_INERTIAL_DRAG_OFF,
                InertialDrag::On => FIBERFOAM_INERTIAL_DRAG_ON,
                InertialDrag::Auto => FIBERFOAM_INERTIAL_DRAG_AUTO,
            },
            drag_coefficient: p.physics.drag_coefficient,
            auto_reynolds: p.physics.auto_reynolds,
            twisting: p.physics.twisting.into(),
            gravity: p.physics.gravity.is_some().into(),
            gravity_vector: [gravity.x, gravity.y, gravity.z],
            automatic_substepping: p.substepping.automatic.into(),
            substep_safety: p.substepping.safety,
            max_substeps: p.substepping.max_substeps,
            regularisation: p.regularisation,
            threads: u32::try_from(p.threads).unwrap_or(u32::MAX),
            hydrodynamics: match p.physics.hydrodynamics {
                Hydrodynamics::SlenderBody => FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY,
                Hydrodynamics::Segments => FIBERFOAM_HYDRODYNAMICS_SEGMENTS,
            },
            bending: match p.physics.bending {
                Bending::Implicit => FIBERFOAM_BENDING_IMPLICIT,
                Bending::Explicit => FIBERFOAM_BENDING_EXPLICIT,
            },
            time_integration: match p.substepping.time_integration {
                TimeIntegration::Euler => FIBERFOAM_TIME_INTEGRATION_EULER,
                TimeIntegration::Extrapolated => FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED,
            },
        }
    }
}

impl Default for fiberfoam_fiber_params {
    fn default() -> Self {
        let s = FiberSpec::straight(0, 0.0, 0.0);
        fiberfoam_fiber_params {
            segments: 0,
            length: s.length,
            diameter: s.diameter,
            density: s.density,
            youngs_modulus: s.youngs_modulus,
            has_shear_modulus: s.shear_modulus.is_some().into(),
            shear_modulus: s.shear_modulus.unwrap_or(0.0),
            centre: [s.centre.x, s.centre.y, s.centre.z],
            direction: [s.direction.x, s.direction.y, s.direction.z],
            curvature_radius: 0.0,
            has_bend_plane_normal: s.bend_plane_normal.is_some().into(),
            bend_plane_normal: s.bend_plane_normal.map_or([0.0; 3], |n| [n.x, n.y, n.z]),
            constraint: FIBERFOAM_CONSTRAINT_FREE,
            clamped_segment: 0,
            has_initial_shape: s.initial_shape.is_some().into(),
            initial_curvature_radius: 0.0,
        }
    }
}

fn flag(key: &str, v: i32) -> Result<bool, Failure> {
    match v {
        0 => Ok(false),
        1 => Ok(true),
        _ => Err(Failure::invalid(key, v, "0 or 1")),
    }
}

/// A radius of 0 is straight, a finite positive one an arc.
fn arc_or_straight(key: &str, r: f64) -> Result<EquilibriumShape, Failure> {
    if r == 0.0 {
        Ok(EquilibriumShape::Straight)
    } else if r.is_finite() && r > 0.0 {
        Ok(EquilibriumShape::Arc { radius: r })
    } else {
        Err(Failure::invalid(
            key,
            r,
            "0 (straight) or a finite radius > 0 m",
        ))
    }
}

fn vec3(v: &[f64; 3]) -> Vec3 {
    Vec3::new(v[0], v[1], v[2])
}

impl fiberfoam_cloud_params {
    /// The core's parameters (which the core then validates).
    pub(crate) fn to_core(self) -> Result<CloudParams, Failure> {
        let mut p = CloudParams::default();
        p.fluid.viscosity = self.viscosity;
        p.fluid.density = self.fluid_density;
        p.physics.inertia = flag("cloud_params.inertia", self.inertia)?;
        p.physics.inertial_drag = match self.inertial_drag {
            FIBERFOAM_INERTIAL_DRAG_OFF => InertialDrag::Off,
            FIBERFOAM_INERTIAL_DRAG_ON => InertialDrag::On,
            FIBERFOAM_INERTIAL_DRAG_AUTO => InertialDrag::Auto,
            v => {
                return Err(Failure::invalid(
                    "cloud_params.inertial_drag",
                    v,
                    "FIBERFOAM_INERTIAL_DRAG_OFF (0), _ON (1) or _AUTO (2)",
                ))
            }
        };
        p.physics.hydrodynamics = match self.hydrodynamics {
            FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY => Hydrodynamics::SlenderBody,
            FIBERFOAM_HYDRODYNAMICS_SEGMENTS => Hydrodynamics::Segments,
            v => {
                return Err(Failure::invalid(
                    "cloud_params.hydrodynamics",
                    v,
                    "FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY (0) or _SEGMENTS (1)",
                ))
            }
        };
        p.physics.drag_coefficient = self.drag_coefficient;
        p.physics.auto_reynolds = self.auto_reynolds;
        p.physics.twisting = flag("cloud_params.twisting", self.twisting)?;
        p.physics.bending = match self.bending {
            FIBERFOAM_BENDING_IMPLICIT => Bending::Implicit,
            FIBERFOAM_BENDING_EXPLICIT => Bending::Explicit,
            v => {
                return Err(Failure::invalid(
                    "cloud_params.bending",
                    v,
                    "FIBERFOAM_BENDING_IMPLICIT (0) or _EXPLICIT (1)",
                ))
            }
        };
        p.physics.gravity =
            flag("cloud_params.gravity", self.gravity)?.then(|| vec3(&self.gravity_vector));
        p.substepping.automatic = flag(
            "cloud_params.automatic_substepping",
            self.automatic_substepping,
        )?;
        p.substepping.safety = self.substep_safety;
        p.substepping.time_integration = match self.time_integration {
            FIBERFOAM_TIME_INTEGRATION_EULER => TimeIntegration::Euler,
            FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED => TimeIntegration::Extrapolated,
            v => {
                return Err(Failure::invalid(
                    "cloud_params.time_integration",
                    v,
                    "FIBERFOAM_TIME_INTEGRATION_EULER (0) or _EXTRAPOLATED (1)",
                ))
            }
        };
        p.substepping.max_substeps = self.max_substeps;
        p.regularisation = self.regularisation;
        p.threads = self.threads as usize;
        Ok(p)
    }
}

impl fiberfoam_fiber_params {
    /// The core's fibre specification (which the core then validates).
    pub(crate) fn to_core(self) -> Result<FiberSpec, Failure> {
        let mut s = FiberSpec::straight(self.segments as usize, self.length, self.diameter);
        s.density = self.density;
        s.youngs_modulus = self.youngs_modulus;
        s.shear_modulus =
            flag("fiber.has_shear_modulus", self.has_shear_modulus)?.then_some(self.shear_modulus);
        s.centre = vec3(&self.centre);
        s.direction = vec3(&self.direction);
        s.shape = arc_or_straight("fiber.curvature_radius", self.curvature_radius)?;
        s.initial_shape = if flag("fiber.has_initial_shape", self.has_initial_shape)? {
            Some(arc_or_straight(
                "fiber.initial_curvature_radius",
                self.initial_curvature_radius,
            )?)
        } else {
            None
        };
        s.bend_plane_normal = flag("fiber.has_bend_plane_normal", self.has_bend_plane_normal)?
            .then(|| vec3(&self.bend_plane_normal));
        s.constraint = match self.constraint {
            FIBERFOAM_CONSTRAINT_FREE => Constraint::Free,
            FIBERFOAM_CONSTRAINT_CLAMPED => Constraint::Clamped {
                segment: self.clamped_segment as usize,
            },
            FIBERFOAM_CONSTRAINT_PINNED_START => Constraint::PinnedStart,
            FIBERFOAM_CONSTRAINT_PINNED_END => Constraint::PinnedEnd,
            v => {
                return Err(Failure::invalid(
                    "fiber.constraint",
                    v,
                    "FIBERFOAM_CONSTRAINT_FREE (0), _CLAMPED (1), _PINNED_START (2) or \
                     _PINNED_END (3)",
                ))
            }
        };
        Ok(s)
    }
}

/// Fills `*params_out` with the default cloud parameters (those documented on each field).
/// The caller owns the struct.
///
/// Returns FIBERFOAM_NULL_POINTER when `params_out` is NULL (message in `fiberfoam_last_error`).
///
/// # Safety
/// `params_out` must be NULL or point to writable memory for one `fiberfoam_cloud_params`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_cloud_params_default(
    params_out: *mut fiberfoam_cloud_params,
) -> fiberfoam_status {
    guard(Sink::Thread, || {
        if params_out.is_null() {
            return Err(Failure::null("params_out"));
        }
        let p = fiberfoam_cloud_params::default();
        // SAFETY: non-NULL, and valid for writing by the caller's contract.
        unsafe { params_out.write(p) };
        Ok(())
    })
}

/// Fills `*params_out` with the default fibre parameters (those documented on each field;
/// `segments`, `length` and `diameter` are 0 and must be set). The caller owns the struct.
///
/// Returns FIBERFOAM_NULL_POINTER when `params_out` is NULL (message in `fiberfoam_last_error`).
///
/// # Safety
/// `params_out` must be NULL or point to writable memory for one `fiberfoam_fiber_params`.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_fiber_params_default(
    params_out: *mut fiberfoam_fiber_params,
) -> fiberfoam_status {
    guard(Sink::Thread, || {
        if params_out.is_null() {
            return Err(Failure::null("params_out"));
        }
        let p = fiberfoam_fiber_params::default();
        // SAFETY: non-NULL, and valid for writing by the caller's contract.
        unsafe { params_out.write(p) };
        Ok(())
    })
}

/// `*mu_bar_out` receives the elastoviscous number `8 pi eta gamma L^4 / (E I c)` of a fibre of
/// `params` (its `length`, `diameter` and `youngs_modulus`; `I = pi d^4 / 64`,
/// `c = -ln(eps^2 e)`, `eps = d / 2L`) in a fluid of dynamic viscosity `viscosity` (Pa s) at the
/// strain rate `strain_rate` (1/s, `sqrt(2 E:E)`): below about 306 a fibre in shear stays
/// straight. +inf for `youngs_modulus` 0 at a non-zero rate.
///
/// Returns FIBERFOAM_NULL_POINTER, or FIBERFOAM_INVALID_PARAMETER for a length or diameter that
/// is not positive and finite, or a viscosity, rate or modulus that is negative or not finite;
/// `*mu_bar_out` is then not written.
///
/// # Safety
/// `params` must be NULL or a readable struct; `mu_bar_out` NULL or writable for one double.
#[no_mangle]
pub unsafe extern "C" fn fiberfoam_fiber_params_elastoviscous_number(
    params: *const fiberfoam_fiber_params,
    viscosity: f64,
    strain_rate: f64,
    mu_bar_out: *mut f64,
) -> fiberfoam_status {
    guard(Sink::Thread, || {
        if params.is_null() {
            return Err(Failure::null("params"));
        }
        if mu_bar_out.is_null() {
            return Err(Failure::null("mu_bar_out"));
        }
        // SAFETY: non-NULL and readable by the caller's contract.
        let p = unsafe { &*params };
        for (name, v) in [("params.length", p.length), ("params.diameter", p.diameter)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(Failure::invalid(name, v, "a positive finite number"));
            }
        }
        for (name, v) in [
            ("viscosity", viscosity),
            ("strain_rate", strain_rate),
            ("params.youngs_modulus", p.youngs_modulus),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Failure::invalid(name, v, "a finite number >= 0"));
            }
        }
        let mu = fiberfoam_core::elastoviscous_number(
            viscosity,
            strain_rate,
            p.length,
            p.diameter,
            p.youngs_modulus,
        );
        // SAFETY: non-NULL and writable by the caller's contract.
        unsafe { mu_bar_out.write(mu) };
        Ok(())
    })
}
