//! One fibre: its constant properties and its state; the scratch space of a step. Its
//! sub-step is in `step/`, its terms in `terms/`, the clock of its steps in `step/clock.rs`.

use crate::drag_slender_body::{slender_body_resistances, MIN_SLENDER_ASPECT_RATIO};
use crate::drag_viscous::{extrapolated_drag_segments, SpheroidCoefficients, ViscousResistance};
use crate::frame::{frame_from_axis, joint_rotation, orthonormalize, unit_vector};
use crate::terms::elasticity::{bend_vector, line_of_centres, twist_angle, Joint};
use crate::terms::inertia::SegmentInertia;
use crate::{
    CloudParams, Constraint, EquilibriumShape, Error, FiberDiagnostics, FiberSpec, Hydrodynamics,
    Mat3, SegmentLoad, SegmentReaction, SegmentState, TimeStepLimits, Vec3,
};
use std::f64::consts::PI;

/// The orthonormality error of a frame the step left (orthonormalised every sub-step: about
/// 1e-16) is below this; a restart's frame above it (written with fewer digits) is made exact.
const FRAME_ROUND_OFF: f64 = 1e-14;

/// Constant properties of one segment.
#[derive(Clone, Copy, Debug)]
pub(crate) struct SegmentProps {
    pub length: f64,
    pub half: f64,
    pub diameter: f64,
    pub inertia: SegmentInertia,
    pub viscous: ViscousResistance,
    /// Weight minus buoyancy per unit gravitational acceleration, kg: (rho_fibre - rho_fluid) V.
    pub buoyant_mass: f64,
    pub clamped: bool,
}

/// Where the position correction holds the chain.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Anchor {
    /// This segment keeps its integrated centre; the others are placed to close every joint.
    Segment(usize),
    /// The start point of segment 0 stays at this point.
    Start(Vec3),
    /// The end point of the last segment stays at this point.
    End(Vec3),
}

/// Largest coordinate of a segment centre, m: no flow domain is larger, and beyond it squared
/// distances come close to overflowing. A step that puts a segment farther away has run away
/// (a huge velocity or time step) and fails with the state kept.
pub const MAX_COORDINATE: f64 = 1e100;

/// Upper estimate of the bytes a fibre allocates per segment (its state, properties, joints and
/// its share of a step workspace).
const BYTES_PER_SEGMENT: usize = 2048;

/// Fails with [`Error::OutOfMemory`] when `bytes` cannot be reserved now, so that a fibre too
/// large for the machine is an error to the caller (across the C ABI, a status) rather than an
/// abort of the host program in the allocator.
pub(crate) fn reserve_or_fail(what: &'static str, bytes: usize) -> Result<(), Error> {
    let mut probe: Vec<u8> = Vec::new();
    probe
        .try_reserve_exact(bytes)
        .map_err(|_| Error::OutOfMemory { what, bytes })
}

#[derive(Clone)]
pub(crate) struct Fiber {
    spec: FiberSpec,
    lengths: Vec<f64>,
    diameters: Vec<f64>,
    pub(crate) props: Vec<SegmentProps>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) states: Vec<SegmentState>,
    saved: Vec<SegmentState>,
    pub(crate) anchor: Anchor,
    pub(crate) total_length: f64,
    /// How the drag was shared among the segments.
    hydrodynamics: Hydrodynamics,
    /// The cell size of the two-way drag (`drag_two_way.rs`), m; none: the whole fibre's drag.
    two_way_cell_size: Option<f64>,
    limits: TimeStepLimits,
    last_substeps: u32,
    saved_substeps: u32,
    /// The connectivity forces' time-step limit found in the last sub-step, s.
    pub(crate) geometric_limit: f64,
    /// The largest velocity-gradient norm |L| at the segments in the last sub-step, 1/s.
    pub(crate) flow_rate: f64,
    /// The largest strain rate sqrt(2 E:E) at the segments in the last sub-step, 1/s (for the
    /// elastoviscous number).
    pub(crate) strain_rate: f64,
    /// The tension at the chain's points 0..=N in the last sub-step, N (`internal_forces.rs`),
    /// and its copy for a rollback.
    pub(crate) tension: Vec<f64>,
    saved_tension: Vec<f64>,
    /// External loads per segment (`terms/external.rs`); empty: none.
    pub(crate) loads: Vec<SegmentLoad>,
    /// What the fluid got from each segment in the step taken (`step/reaction.rs`), and its
    /// copy for a rollback; empty while the fibre does not book them.
    pub(crate) reactions: Vec<SegmentReaction>,
    saved_reactions: Vec<SegmentReaction>,
    /// Per segment its share of the stresslet in the last sub-step (`stresslet.rs`), and its
    /// copy for a rollback; empty while the fibre does not record it.
    pub(crate) stresslets: Vec<crate::SymmTensor>,
    pub(crate) saved_stresslets: Vec<crate::SymmTensor>,
    /// The step's response to a load, kept from the constraint model's free step
    /// (`step/linear_response.rs`).
    pub(crate) response: crate::step::kept_response::KeptResponse,
}

/// The `(twist, bend)` angles of each joint of a shape.
fn joint_angles(shape: &EquilibriumShape, lengths: &[f64]) -> Vec<(f64, f64)> {
    let joints = lengths.len().saturating_sub(1);
    match shape {
        EquilibriumShape::Straight => vec![(0.0, 0.0); joints],
        EquilibriumShape::Arc { radius } => (0..joints)
            .map(|j| {
                // Consecutive chords of a circle turn by half of each one's central angle.
                let half_angle = |l: f64| (0.5 * l / radius).asin();
                (0.0, half_angle(lengths[j]) + half_angle(lengths[j + 1]))
            })
            .collect(),
        EquilibriumShape::JointAngles(a) => a.clone(),
    }
}

impl Fiber {
    pub(crate) fn new(spec: &FiberSpec, params: &CloudParams) -> Result<Fiber, Error> {
        spec.validate()?;
        let n = spec.segments;
        reserve_or_fail("a fibre", n.saturating_mul(BYTES_PER_SEGMENT))?;
        let lengths = spec.lengths();
        let diameters = spec.diameters();
        let eta = params.fluid.viscosity;
        let rho = params.fluid.density;
        let clamped =
            |i: usize| matches!(spec.constraint, Constraint::Clamped { segment } if segment == i);
        let viscous: Vec<ViscousResistance> = match params.physics.hydrodynamics {
            Hydrodynamics::Segments => lengths
                .iter()
                .zip(&diameters)
                .map(|(&l, &d)| {
                    ViscousResistance::new(eta, l, &SpheroidCoefficients::for_cylinder(l / d))
                })
                .collect(),
            Hydrodynamics::SlenderBody => {
                let total: f64 = lengths.iter().sum();
                let thickest = diameters.iter().cloned().fold(0.0, f64::max);
                let r = total / thickest;
                if r.is_nan() || r < MIN_SLENDER_ASPECT_RATIO {
                    return Err(Error::invalid(
                        "fiber aspect ratio L/d (length / largest diameter)",
                        format!("{r:.4}"),
                        &format!(
                            "L/d >= {MIN_SLENDER_ASPECT_RATIO} with slender-body hydrodynamics \
                             (a thicker body is not slender); use hydrodynamics = \"segments\""
                        ),
                    ));
                }
                slender_body_resistances(eta, &lengths, &diameters, None)
            }
        };
        let props: Vec<SegmentProps> = (0..n)
            .map(|i| {
                let (l, d) = (lengths[i], diameters[i]);
                let inertia = SegmentInertia::cylinder(spec.density, l, d);
                let volume = PI * 0.25 * d * d * l;
                SegmentProps {
                    length: l,
                    half: 0.5 * l,
                    diameter: d,
                    inertia,
                    viscous: viscous[i],
                    buoyant_mass: (spec.density - rho) * volume,
                    clamped: clamped(i),
                }
            })
            .collect();

        // Equilibrium joint angles, and the angles the fibre starts with.
        let angles = joint_angles(&spec.shape, &lengths);
        let start_angles = match &spec.initial_shape {
            Some(shape) => joint_angles(shape, &lengths),
            None => angles.clone(),
        };
        let young = spec.youngs_modulus;
        let shear = spec.shear_modulus_or_default();
        let joints: Vec<Joint> = (0..n.saturating_sub(1))
            .map(|j| {
                let area_moment = |d: f64| PI * d.powi(4) / 64.0;
                let (i0, i1) = (area_moment(diameters[j]), area_moment(diameters[j + 1]));
                let (l0, l1) = (lengths[j], lengths[j + 1]);
                // A clamped neighbour does not bend: the joint is the free segment's half alone.
                let (k_bend, k_twist) = if clamped(j) {
                    (young * i1 / (0.5 * l1), shear * 2.0 * i1 / (0.5 * l1))
                } else if clamped(j + 1) {
                    (young * i0 / (0.5 * l0), shear * 2.0 * i0 / (0.5 * l0))
                } else {
                    (
                        young * (i0 + i1) / (l0 + l1),
                        shear * 2.0 * (i0 + i1) / (l0 + l1),
                    )
                };
                Joint {
                    k_bend,
                    k_twist,
                    rest_rotation: joint_rotation(angles[j].0, angles[j].1),
                    straight: angles[j] == (0.0, 0.0),
                }
            })
            .collect();

        // Build the initial chain in a local frame (segment 0 along z), then place it.
        let mut frames = Vec::with_capacity(n);
        frames.push(Mat3::identity());
        for j in 0..n.saturating_sub(1) {
            let mut f = frames[j] * joint_rotation(start_angles[j].0, start_angles[j].1);
            orthonormalize(&mut f);
            frames.push(f);
        }
        let mut centres = Vec::with_capacity(n);
        let mut p = Vec3::zeros();
        for i in 0..n {
            let z = frames[i].column(2).into_owned();
            centres.push(p + z * (0.5 * lengths[i]));
            p += z * lengths[i];
        }
        let chord = p;
        let chord_mid = 0.5 * p;
        let local_dir = match unit_vector(&chord) {
            Some(u) if chord.amax() > 1e-12 * lengths.iter().sum::<f64>() => u,
            _ => Vec3::z(),
        };
        // The local bend plane normal is segment 0's y axis (bends are about y). The chord maps
        // exactly onto `direction`, the normal as close as it can onto `bend_plane_normal`.
        let local = frame_from_axis(&local_dir, &Vec3::y());
        let dir = unit_vector(&spec.direction).expect("validated: a finite non-zero direction");
        let normal_hint = spec
            .bend_plane_normal
            .and_then(|n| unit_vector(&n))
            .unwrap_or_else(|| {
                if dir.z.abs() < 0.9 {
                    Vec3::z()
                } else {
                    Vec3::y()
                }
            });
        let global = frame_from_axis(&dir, &normal_hint);
        let q = global * local.transpose();
        let states: Vec<SegmentState> = (0..n)
            .map(|i| {
                let mut frame = q * frames[i];
                orthonormalize(&mut frame);
                SegmentState {
                    position: q * (centres[i] - chord_mid) + spec.centre,
                    frame,
                    velocity: Vec3::zeros(),
                    angular_velocity: Vec3::zeros(),
                }
            })
            .collect();

        let anchor = match spec.constraint {
            Constraint::Free => Anchor::Segment(n / 2),
            Constraint::Clamped { segment } => Anchor::Segment(segment),
            Constraint::PinnedStart => {
                Anchor::Start(states[0].position - states[0].axis() * (0.5 * lengths[0]))
            }
            Constraint::PinnedEnd => {
                Anchor::End(states[n - 1].position + states[n - 1].axis() * (0.5 * lengths[n - 1]))
            }
        };
        let total_length = lengths.iter().sum();
        let mut fiber = Fiber {
            spec: spec.clone(),
            lengths,
            diameters,
            props,
            joints,
            saved: states.clone(),
            states,
            anchor,
            total_length,
            hydrodynamics: params.physics.hydrodynamics,
            two_way_cell_size: None,
            limits: TimeStepLimits {
                bending: f64::INFINITY,
                explicit_bending: f64::INFINITY,
                twisting: f64::INFINITY,
                inertial_relaxation: f64::INFINITY,
            },
            last_substeps: 0,
            saved_substeps: 0,
            geometric_limit: f64::INFINITY,
            flow_rate: 0.0,
            strain_rate: 0.0,
            tension: vec![0.0; n + 1],
            saved_tension: vec![0.0; n + 1],
            loads: Vec::new(),
            reactions: Vec::new(),
            saved_reactions: Vec::new(),
            stresslets: Vec::new(),
            saved_stresslets: Vec::new(),
            response: Default::default(),
        };
        fiber.limits = fiber.compute_limits(params);
        fiber.check_derived()?;
        Ok(fiber)
    }

    /// Every derived quantity finite (a length of 1e308 m or a density of 1e300 kg/m3 is a
    /// finite input whose mass, inertia or drag is not): the error names the quantity and the
    /// inputs it comes from.
    fn check_derived(&self) -> Result<(), Error> {
        let bad = |what: &str, inputs: &str, value: f64| {
            Err(Error::InvalidParameter {
                key: inputs.to_string(),
                value: format!("a {what} of {value:e}"),
                allowed: "values whose derived quantities are finite".into(),
            })
        };
        if !self.total_length.is_finite() {
            return bad("fibre length", "fiber.length", self.total_length);
        }
        for p in &self.props {
            let i = &p.inertia;
            for (what, v) in [
                ("segment mass", i.mass),
                ("moment of inertia", i.perp.max(i.axial)),
                ("buoyant mass", p.buoyant_mass),
            ] {
                if !v.is_finite() {
                    return bad(what, "fiber.length, fiber.diameter, fiber.density", v);
                }
            }
            let r = &p.viscous;
            for v in [
                r.trans_perp,
                r.trans_axial,
                r.rot_perp,
                r.rot_axial,
                r.strain,
            ] {
                if !v.is_finite() {
                    return bad(
                        "viscous resistance",
                        "fiber.length, fiber.diameter, fluid.viscosity",
                        v,
                    );
                }
            }
        }
        for j in &self.joints {
            for v in [j.k_bend, j.k_twist] {
                if !v.is_finite() {
                    return bad(
                        "joint stiffness",
                        "fiber.youngs_modulus, fiber.shear_modulus, fiber.diameter",
                        v,
                    );
                }
            }
        }
        for s in &self.states {
            if !s.frame.iter().all(|c| c.is_finite()) {
                return bad(
                    "segment orientation",
                    "fiber.direction, fiber.bend_plane_normal",
                    f64::NAN,
                );
            }
            if !s
                .position
                .iter()
                .all(|c| c.is_finite() && c.abs() <= MAX_COORDINATE)
            {
                return bad(
                    "segment position",
                    "fiber.centre, fiber.length",
                    s.position.amax(),
                );
            }
        }
        Ok(())
    }

    /// After a step: every state finite and within [`MAX_COORDINATE`]; else the step failed
    /// (the cloud then restores the state before it).
    pub(crate) fn check_result(&self, fiber: usize, time: f64) -> Result<(), Error> {
        for (segment, s) in self.states.iter().enumerate() {
            let finite = |v: &Vec3| v.iter().all(|c| c.is_finite());
            let quantity = if !finite(&s.position) {
                "position"
            } else if !finite(&s.velocity) {
                "velocity"
            } else if !finite(&s.angular_velocity) {
                "angular velocity"
            } else if !s.frame.iter().all(|c| c.is_finite()) {
                "orientation"
            } else if s.position.amax() > MAX_COORDINATE {
                return Err(Error::Runaway {
                    fiber,
                    segment,
                    time,
                    distance: s.position.amax(),
                });
            } else {
                continue;
            };
            return Err(Error::NonFinite {
                fiber,
                segment,
                time,
                quantity,
            });
        }
        Ok(())
    }

    pub(crate) fn len(&self) -> usize {
        self.states.len()
    }

    pub(crate) fn spec(&self) -> &FiberSpec {
        &self.spec
    }

    pub(crate) fn states(&self) -> &[SegmentState] {
        &self.states
    }

    pub(crate) fn lengths(&self) -> &[f64] {
        &self.lengths
    }

    pub(crate) fn diameters(&self) -> &[f64] {
        &self.diameters
    }

    pub(crate) fn last_substeps(&self) -> u32 {
        self.last_substeps
    }

    /// The sub-steps the last step took (`step/clock.rs`).
    pub(crate) fn set_last_substeps(&mut self, substeps: u32) {
        self.last_substeps = substeps;
    }

    pub(crate) fn time_step_limits(&self) -> TimeStepLimits {
        self.limits
    }

    /// The equilibrium frame of segment j+1 given segment j's current frame.
    #[inline]
    pub(crate) fn rest_frame(&self, j: usize) -> Mat3 {
        self.states[j].frame * self.joints[j].rest_rotation
    }

    pub(crate) fn joint_deviations(&self) -> Vec<(f64, f64)> {
        (0..self.joints.len())
            .map(|j| self.joint_deviation(j))
            .collect()
    }

    /// The deviation of joint `j` from equilibrium: (bend, twist), rad.
    pub(crate) fn joint_deviation(&self, j: usize) -> (f64, f64) {
        let rest = self.rest_frame(j);
        let next = &self.states[j + 1];
        let c = line_of_centres(&self.states[j].position, &next.position);
        (
            bend_vector(&rest, &next.frame).norm(),
            twist_angle(&rest, &next.frame, &c),
        )
    }

    /// `viscosity`: the fluid's dynamic viscosity, Pa s (for the elastoviscous number).
    pub(crate) fn diagnostics(&self, viscosity: f64) -> FiberDiagnostics {
        let n = self.len();
        let s = &self.states;
        let start = s[0].position - s[0].axis() * self.props[0].half;
        let end = s[n - 1].position + s[n - 1].axis() * self.props[n - 1].half;
        let mut gaps = 0.0;
        for j in 0..n - 1 {
            let a = s[j].position + s[j].axis() * self.props[j].half;
            let b = s[j + 1].position - s[j + 1].axis() * self.props[j + 1].half;
            gaps += (a - b).norm();
        }
        let (mut max_bend, mut max_twist, mut max_moment) = (0.0f64, 0.0f64, 0.0f64);
        // Joint by joint, not collected: the time series asks for this every step.
        for (j, (b, t)) in (0..self.joints.len()).map(|j| (j, self.joint_deviation(j))) {
            max_bend = max_bend.max(b);
            max_twist = max_twist.max(t.abs());
            max_moment = max_moment.max(self.joints[j].k_bend * b);
        }
        let (mut weighted, mut volume) = (Vec3::zeros(), 0.0);
        for (p, st) in self.props.iter().zip(s) {
            let v = p.length * p.diameter * p.diameter;
            weighted += st.position * v;
            volume += v;
        }
        let (mut extrapolated, min_ratio) =
            extrapolated_drag_segments(self.props.iter().map(|p| p.length / p.diameter));
        if !self.hydrodynamics.uses_segment_cox_fit() {
            // Cox's fit for a segment is not used: the drag is the whole fibre's.
            extrapolated = 0;
        }
        FiberDiagnostics {
            end_to_end: end - start,
            length_error: gaps / self.total_length,
            max_bend_angle: max_bend,
            max_twist_angle: max_twist,
            substeps: self.last_substeps,
            extrapolated_drag_segments: u32::try_from(extrapolated).unwrap_or(u32::MAX),
            min_segment_aspect_ratio: min_ratio,
            centre: weighted / volume,
            max_tension: self.max_tension(),
            max_bending_moment: max_moment,
            elastoviscous_number: self.elastoviscous_number(viscosity),
            stresslet: self.stresslet(),
        }
    }

    /// Sets the cell size of the two-way drag (`drag_two_way.rs`) and the resistances and
    /// time-step limits that follow from it; none goes back to the whole fibre's drag. Fails
    /// with no change on a size [`crate::check_two_way_cell_size`] refuses, or with the paper's
    /// segment hydrodynamics, whose drag has no outer radius.
    pub(crate) fn set_two_way_cell_size(
        &mut self,
        cell_size: Option<f64>,
        params: &CloudParams,
    ) -> Result<(), Error> {
        if cell_size == self.two_way_cell_size {
            return Ok(());
        }
        if let Some(dx) = cell_size {
            if self.hydrodynamics != Hydrodynamics::SlenderBody {
                return Err(Error::invalid(
                    "hydrodynamics",
                    "segments",
                    "slenderBody for the two-way drag (each segment of the paper's model is an \
                     isolated spheroid, whose drag has no outer radius)",
                ));
            }
            let thickest = self.diameters.iter().cloned().fold(0.0, f64::max);
            crate::check_two_way_cell_size(dx, thickest)?;
        }
        let viscous = slender_body_resistances(
            params.fluid.viscosity,
            &self.lengths,
            &self.diameters,
            cell_size,
        );
        for (p, v) in self.props.iter_mut().zip(viscous) {
            p.viscous = v;
        }
        self.two_way_cell_size = cell_size;
        self.limits = self.compute_limits(params);
        Ok(())
    }

    /// The cell size of the two-way drag, m; none: the whole fibre's drag.
    pub(crate) fn two_way_cell_size(&self) -> Option<f64> {
        self.two_way_cell_size
    }

    pub(crate) fn restore(&mut self, states: &[SegmentState]) -> Result<(), Error> {
        if states.len() != self.len() {
            return Err(Error::BufferLength {
                name: "states",
                expected: self.len(),
                got: states.len(),
            });
        }
        for s in states {
            let finite = s
                .position
                .iter()
                .chain(s.frame.iter())
                .chain(s.velocity.iter())
                .chain(s.angular_velocity.iter())
                .all(|v| v.is_finite());
            if !finite {
                return Err(Error::invalid(
                    "restart state",
                    "a non-finite value",
                    "finite positions, frames and velocities",
                ));
            }
            let ortho = (s.frame.transpose() * s.frame - Mat3::identity())
                .abs()
                .max();
            if ortho > 1e-6 || s.frame.determinant() < 0.0 {
                return Err(Error::invalid(
                    "restart state frame",
                    format!("orthonormality error {ortho:e}"),
                    "a rotation matrix (error <= 1e-6)",
                ));
            }
        }
        let old = std::mem::replace(&mut self.states, states.to_vec());
        // Only frames off by more than round-off: orthonormalising is not idempotent in the last
        // bits, and a frame the step left (orthonormalised there) taken again would move a
        // restart off the uninterrupted run by an ulp.
        for s in &mut self.states {
            let error = (s.frame.transpose() * s.frame - Mat3::identity())
                .abs()
                .max();
            if error > FRAME_ROUND_OFF {
                orthonormalize(&mut s.frame);
            }
        }
        let gaps = self.diagnostics(0.0).length_error;
        if gaps > 1e-6 {
            self.states = old;
            return Err(Error::invalid(
                "restart state positions",
                format!("joint gaps {gaps:e} of the length"),
                "a closed chain (gaps <= 1e-6 of the fibre length)",
            ));
        }
        self.anchor = match self.anchor {
            Anchor::Segment(i) => Anchor::Segment(i),
            Anchor::Start(_) => {
                Anchor::Start(self.states[0].position - self.states[0].axis() * self.props[0].half)
            }
            Anchor::End(_) => {
                let n = self.len();
                Anchor::End(
                    self.states[n - 1].position
                        + self.states[n - 1].axis() * self.props[n - 1].half,
                )
            }
        };
        self.correct_positions();
        self.saved.copy_from_slice(&self.states);
        Ok(())
    }

    /// Moves every segment by `t` and changes its velocity by `dv` (a wall's response,
    /// `wall_contact.rs`); the anchor moves with the fibre.
    pub(crate) fn translate(&mut self, t: &Vec3, dv: &Vec3) {
        for s in &mut self.states {
            s.position += t;
            s.velocity += dv;
        }
        self.anchor = match self.anchor {
            Anchor::Segment(i) => Anchor::Segment(i),
            Anchor::Start(p) => Anchor::Start(p + t),
            Anchor::End(p) => Anchor::End(p + t),
        };
        self.saved.copy_from_slice(&self.states);
    }

    /// The state kept by [`Fiber::save`]: the start of the step being taken.
    pub(crate) fn saved_states(&self) -> &[SegmentState] {
        &self.saved
    }

    /// Keeps the current state for [`Fiber::rollback`].
    pub(crate) fn save(&mut self) {
        self.saved.copy_from_slice(&self.states);
        self.saved_substeps = self.last_substeps;
        self.saved_reactions.copy_from_slice(&self.reactions);
        self.saved_tension.copy_from_slice(&self.tension);
        self.save_stresslets();
    }

    pub(crate) fn rollback(&mut self) {
        self.states.copy_from_slice(&self.saved);
        self.last_substeps = self.saved_substeps;
        self.reactions.copy_from_slice(&self.saved_reactions);
        self.tension.copy_from_slice(&self.saved_tension);
        self.rollback_stresslets();
    }

    /// Sets the external loads, one per segment (checked by the caller), or none (`&[]`).
    pub(crate) fn set_loads(&mut self, loads: &[SegmentLoad]) {
        if loads.is_empty() {
            self.loads = Vec::new();
        } else {
            self.loads.clear();
            self.loads.extend_from_slice(loads);
        }
    }

    /// Whether the fibre books its reactions.
    #[inline]
    pub(crate) fn books_reactions(&self) -> bool {
        !self.reactions.is_empty()
    }

    /// Starts or stops booking the reactions (zero until the next step).
    pub(crate) fn book_reactions(&mut self, on: bool) {
        let n = if on { self.len() } else { 0 };
        self.reactions = vec![SegmentReaction::default(); n];
        self.saved_reactions = self.reactions.clone();
    }

    /// The reactions booked in the last step taken (empty when not booked).
    pub(crate) fn reactions(&self) -> &[SegmentReaction] {
        &self.reactions
    }

    /// Zeroes the booked reactions at the start of a step.
    pub(crate) fn clear_reactions(&mut self) {
        self.reactions.fill(SegmentReaction::default());
    }

    /// Closes every joint exactly from the anchor outwards, keeping the frames.
    pub(crate) fn correct_positions(&mut self) {
        let n = self.len();
        let (start, first) = match self.anchor {
            Anchor::Segment(a) => (a, None),
            Anchor::Start(p) => (0, Some(p + self.states[0].axis() * self.props[0].half)),
            Anchor::End(p) => (
                n - 1,
                Some(p - self.states[n - 1].axis() * self.props[n - 1].half),
            ),
        };
        if let Some(c) = first {
            self.states[start].position = c;
        }
        for i in start + 1..n {
            let prev = self.states[i - 1];
            self.states[i].position = prev.position
                + prev.axis() * self.props[i - 1].half
                + self.states[i].axis() * self.props[i].half;
        }
        for i in (0..start).rev() {
            let next = self.states[i + 1];
            self.states[i].position = next.position
                - next.axis() * self.props[i + 1].half
                - self.states[i].axis() * self.props[i].half;
        }
    }
}
