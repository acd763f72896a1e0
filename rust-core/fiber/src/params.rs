//! Parameters of a fibre cloud: the fluid, which physics terms are on, sub-stepping.

use crate::{Error, Vec3};

/// The carrier fluid.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fluid {
    /// Dynamic viscosity eta, Pa s. Default 1.0: the paper's shear cases are characterised by the
    /// shear stress eta * gamma_dot, so a unit viscosity makes the shear rate equal that stress.
    pub viscosity: f64,
    /// Density rho, kg/m3. Default 1000 (water). Used by inertial drag and buoyancy only.
    pub density: f64,
}

impl Default for Fluid {
    fn default() -> Self {
        Fluid {
            viscosity: 1.0,
            density: 1000.0,
        }
    }
}

/// Whether the inertial (form) drag of Eqs. (15)-(19) is computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InertialDrag {
    /// Never: the segment Reynolds numbers are small (the default, the paper's shear cases).
    Off,
    /// Always.
    On,
    /// Per segment and step, when the cross-flow segment Reynolds number
    /// `rho d v_perp / eta` exceeds [`Physics::auto_reynolds`].
    Auto,
}

/// How the fluid's resistance is shared among a fibre's segments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hydrodynamics {
    /// Each segment carries its share of the whole fibre's resistance: the drag per unit length
    /// of slender-body theory with the fibre's aspect ratio L/d (Cox 1970's constants for a
    /// cylinder), and a strain coupling that makes a straight rigid fibre of any N turn with
    /// Jeffery's period for Cox's equivalent aspect ratio of the whole fibre. The default: the
    /// answers (orbit period, settling speed, bending relaxation, buckling threshold) do not
    /// depend on the number of segments. Derivation: `rust-core/fiber/src/drag_slender_body.rs`.
    SlenderBody,
    /// The paper's model (Andric et al. 2013): each segment is an isolated Cox spheroid of its
    /// own aspect ratio l/d (Kim & Karrila's resistance functions). Reproduces the paper's
    /// results; every hydrodynamic time scale of a fibre then changes with N.
    Segments,
}

/// How the bending torque enters the step.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bending {
    /// The bending torques at the end of the sub-step, linearised about its start, solved with
    /// drag, inertia and the connectivity forces (`step/implicit_bending.rs`). No bending time-step
    /// limit: a stiff fibre is sub-stepped only for the flow strain, the connectivity forces and
    /// the joint turn. The default.
    Implicit,
    /// The paper's scheme: the bending torque from the frames at the start of the sub-step, with
    /// the stability limit [`crate::TimeStepLimits::bending`] (Eq. 36).
    Explicit,
}

/// How a sub-step is integrated in time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TimeIntegration {
    /// One linearly implicit Euler step per sub-step (`step/substep.rs`): first order in the
    /// sub-step, one block-tridiagonal solve. The default: at the flow-strain step it already
    /// resolves a rigid or gently bent fibre's orbit (period error 1.5e-5 for the paper's rigid
    /// fibre), and it is the cheapest per sub-step.
    Euler,
    /// Richardson extrapolation of that step (`step/extrapolated.rs`): a sub-step of h and two
    /// of h/2 from the same state, combined as `2 y(h/2, h/2) - y(h)`. Second order, A- and
    /// L-stable (the amplification `2/(1 - z/2)^2 - 1/(1 - z)` is below 1 in the left half
    /// plane and vanishes for stiff modes), three solves per sub-step. For shapes that are
    /// sensitive to the step (a buckling fibre), where first order needs sub-steps far below
    /// the flow-strain step.
    Extrapolated,
}

/// Which physics terms are on. A term that is off is not computed at all.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Physics {
    /// How the resistance is shared among the segments. Default
    /// [`Hydrodynamics::SlenderBody`]: results independent of N. [`Hydrodynamics::Segments`]
    /// is the paper's model.
    pub hydrodynamics: Hydrodynamics,
    /// Segment mass and rotational inertia (Eqs. 22-24). Default on: the paper's model. Off gives
    /// the overdamped (Stokes) limit, which is what the segment's inertial time scale m/(eta l)
    /// (Eq. 32, about 1e-8 s for the paper's fibres) suggests for slow flows.
    pub inertia: bool,
    /// Inertial drag. Default [`InertialDrag::Off`]: the paper's cases run at Re_s << 1.
    pub inertial_drag: InertialDrag,
    /// Cross-flow drag coefficient C_D of the inertial drag. Default 1 (Tritton, for
    /// 1e2 <= Re <= 3e5, as the paper).
    pub drag_coefficient: f64,
    /// Segment Reynolds number above which [`InertialDrag::Auto`] switches the inertial drag on.
    /// Default 0.1: Lindstrom & Uesaka found the viscous drag alone adequate for Re_s <= 0.1.
    pub auto_reynolds: f64,
    /// Twisting torques about the joints (Eq. 21). Default on. Off leaves the spin of each
    /// segment about its axis to the fluid alone (and lifts the twisting time-step limit).
    pub twisting: bool,
    /// Treat the twisting torque implicitly in the segments' spin about their axes. Default on.
    /// The explicit torque of the paper limits the time step to about `pi eta l^3 X^C / k_t`
    /// (the small axial rotational drag against the twisting stiffness), 40 times below the
    /// bending limit for the paper's fibres. The spin about the axis does not enter the
    /// connectivity system (a joint force has no torque about the segment's own axis), so the
    /// implicit twist costs one scalar tridiagonal solve per fibre and lifts that limit.
    /// Off: the paper's explicit torque, with [`crate::TimeStepLimits::twisting`] binding.
    pub implicit_twisting: bool,
    /// The bending scheme. Default [`Bending::Implicit`]: the explicit torque's stability limit,
    /// not accuracy, sets the cost of every stiff fibre (500 sub-steps per 0.05 s step for the
    /// paper's rigid fibre). [`Bending::Explicit`] keeps the paper's scheme reproducible.
    pub bending: Bending,
    /// Gravitational acceleration, m/s2, with buoyancy from the fluid density. Default none: the
    /// paper's equations have no body force.
    pub gravity: Option<Vec3>,
}

impl Default for Physics {
    fn default() -> Self {
        Physics {
            hydrodynamics: Hydrodynamics::SlenderBody,
            inertia: true,
            inertial_drag: InertialDrag::Off,
            drag_coefficient: 1.0,
            auto_reynolds: 0.1,
            twisting: true,
            implicit_twisting: true,
            bending: Bending::Implicit,
            gravity: None,
        }
    }
}

/// How a requested time step is split into stable sub-steps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Substepping {
    /// Split each requested step so that every sub-step is below `safety` times the binding
    /// stability limit of the fibre ([`crate::TimeStepLimits`]). Default on. Off takes the
    /// requested step as it is; an instability is then detected and reported as an error.
    pub automatic: bool,
    /// Fraction of the derived stability limit used per sub-step. Default 0.5: the limits are
    /// derived for the worst (zig-zag) mode of a uniform chain; half of it leaves a margin for
    /// non-uniform chains and large deflections.
    pub safety: f64,
    /// Upper bound on the sub-steps of one fibre in one requested step. Default 10_000_000, so
    /// that a mistaken stiffness fails with an error instead of running for days.
    pub max_substeps: u32,
    /// Largest flow strain per sub-step, `|L| h` (|L| the Frobenius norm of the velocity
    /// gradient at the fibre's segments at the start of the step). Default 0.1. The elastic
    /// limits say nothing about the flow: a long, soft fibre may have an elastic limit of
    /// seconds, while a sub-step must still resolve its turning and buckling in the flow, which
    /// happen on the time scale 1/|L| (the scheme's orientation update is first order in
    /// |L| h). At 0.1 a sub-step turns a segment by at most about 0.05 rad.
    pub max_strain_per_substep: f64,
    /// The time integration of each sub-step. Default [`TimeIntegration::Euler`].
    pub time_integration: TimeIntegration,
}

impl Default for Substepping {
    fn default() -> Self {
        Substepping {
            automatic: true,
            safety: 0.5,
            max_substeps: 10_000_000,
            max_strain_per_substep: 0.1,
            time_integration: TimeIntegration::Euler,
        }
    }
}

/// All parameters of a cloud.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CloudParams {
    pub fluid: Fluid,
    pub physics: Physics,
    pub substepping: Substepping,
    /// Tikhonov parameter of the dimensionless connectivity system, relative to the mean
    /// diagonal of the system. Default 1e-12: far below the smallest relative eigenvalue of a
    /// well-posed chain (so results do not depend on it, as the tests show), large enough to keep
    /// a degenerate chain (all segments clamped) solvable.
    pub regularisation: f64,
    /// Worker threads for stepping fibres in parallel. 0 means all available cores. Default 1:
    /// inside a CFD solver the cores are usually taken by the solver's own MPI ranks.
    pub threads: usize,
    /// Contacts between fibres ([`crate::Contacts`]). Default off: a dilute suspension, and
    /// the paper's model; a cloud without contacts pays nothing for them.
    pub contacts: crate::Contacts,
}

impl Default for CloudParams {
    fn default() -> Self {
        CloudParams {
            fluid: Fluid::default(),
            physics: Physics::default(),
            substepping: Substepping::default(),
            regularisation: 1e-12,
            threads: 1,
            contacts: crate::Contacts::default(),
        }
    }
}

pub(crate) fn check_positive(key: &str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, v, "a finite number > 0"))
    }
}

pub(crate) fn check_non_negative(key: &str, v: f64) -> Result<(), Error> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(key, v, "a finite number >= 0"))
    }
}

pub(crate) fn check_finite_vec(key: &str, v: &Vec3) -> Result<(), Error> {
    if v.iter().all(|c| c.is_finite()) {
        Ok(())
    } else {
        Err(Error::invalid(
            key,
            format!("[{}, {}, {}]", v.x, v.y, v.z),
            "three finite numbers",
        ))
    }
}

impl Hydrodynamics {
    /// Whether a segment's drag comes from Cox's fit for its own l/d (so that segments below
    /// [`crate::COX_FIT_MIN_ASPECT_RATIO`] extrapolate it): only with `Segments`.
    pub fn uses_segment_cox_fit(self) -> bool {
        self == Hydrodynamics::Segments
    }
}

impl Physics {
    /// The paper's model: [`Hydrodynamics::Segments`] and [`Bending::Explicit`], every other
    /// term at its default.
    pub fn paper() -> Physics {
        Physics {
            hydrodynamics: Hydrodynamics::Segments,
            bending: Bending::Explicit,
            ..Physics::default()
        }
    }
}

impl CloudParams {
    /// The defaults with the paper's hydrodynamics and bending ([`Physics::paper`]): what reproduces the
    /// paper's results.
    pub fn paper() -> CloudParams {
        CloudParams {
            physics: Physics::paper(),
            ..CloudParams::default()
        }
    }

    /// Checks every entry; the error names the entry.
    pub fn validate(&self) -> Result<(), Error> {
        check_positive("fluid.viscosity", self.fluid.viscosity)?;
        check_non_negative("fluid.density", self.fluid.density)?;
        check_positive("physics.drag_coefficient", self.physics.drag_coefficient)?;
        check_non_negative("physics.auto_reynolds", self.physics.auto_reynolds)?;
        if let Some(g) = &self.physics.gravity {
            check_finite_vec("physics.gravity", g)?;
        }
        let s = self.substepping.safety;
        if !(s.is_finite() && s > 0.0 && s <= 1.0) {
            return Err(Error::invalid(
                "substepping.safety",
                s,
                "a number in (0, 1]",
            ));
        }
        let m = self.substepping.max_strain_per_substep;
        if !(m.is_finite() && m > 0.0) {
            return Err(Error::invalid(
                "substepping.max_strain_per_substep",
                m,
                "a finite number > 0",
            ));
        }
        if self.substepping.max_substeps == 0 {
            return Err(Error::invalid(
                "substepping.max_substeps",
                0,
                "an integer >= 1",
            ));
        }
        self.contacts.validate()?;
        let r = self.regularisation;
        if !(r.is_finite() && (0.0..1e-3).contains(&r)) {
            return Err(Error::invalid("regularisation", r, "a number in [0, 1e-3)"));
        }
        Ok(())
    }
}
