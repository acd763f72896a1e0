//! What a user specifies for one fibre: geometry, material, equilibrium shape, placement.

use crate::frame::unit_vector;
use crate::params::{check_finite_vec, check_positive};
use crate::{Constraint, Error, Vec3, MIN_SEGMENT_ASPECT_RATIO};

/// Most segments of one fibre. The paper's fibres have 10 to 20; a fibre costs about 1 kB of
/// state and workspace per segment, so the limit keeps one fibre below about 100 MB and every
/// index and size product far from overflow. It is checked before anything is allocated.
pub const MAX_SEGMENTS: usize = 100_000;

/// The stress-free shape of a fibre, as twist and bend angles per joint (paper, Fig. 1).
#[derive(Clone, Debug, PartialEq, Default)]
pub enum EquilibriumShape {
    /// All joint angles zero (default).
    #[default]
    Straight,
    /// A circular arc of the given radius, m, bending in the plane normal to
    /// [`FiberSpec::bend_plane_normal`] (the paper's U-shaped imperfection, R_u = 100 L_f).
    Arc { radius: f64 },
    /// Explicit `(twist, bend)` angles in radians for each of the N-1 joints: the frame of
    /// segment i+1 in equilibrium is that of segment i turned by `twist` about its z axis, then
    /// by `bend` about the turned y axis.
    JointAngles(Vec<(f64, f64)>),
}

/// One fibre, as specified by a scene or by the OpenFOAM dictionary.
#[derive(Clone, Debug, PartialEq)]
pub struct FiberSpec {
    /// Number of segments N, >= 1.
    pub segments: usize,
    /// Whole fibre length L_f, m (segments of equal length L_f/N unless `segment_lengths`).
    pub length: f64,
    /// Optional per-segment lengths, m; when given, `length` is ignored.
    pub segment_lengths: Option<Vec<f64>>,
    /// Segment diameter d, m.
    pub diameter: f64,
    /// Optional per-segment diameters, m; when given, `diameter` is ignored.
    pub segment_diameters: Option<Vec<f64>>,
    /// Fibre material density, kg/m3. Default 1380 (Dacron, the paper's fibres).
    pub density: f64,
    /// Young's modulus E, Pa. Default 2e9 (Dacron, the paper's Table 1). Zero gives a chain of
    /// free hinges.
    pub youngs_modulus: f64,
    /// Shear modulus G, Pa. Default None: E / (2 (1 + 0.35)), an isotropic polymer's Poisson
    /// ratio.
    pub shear_modulus: Option<f64>,
    /// Centre of the fibre's end-to-end chord, m.
    pub centre: Vec3,
    /// Direction of the chord from the first to the last end point (normalised here).
    pub direction: Vec3,
    /// Normal of the plane in which an arc bends. Default None: any normal to `direction`,
    /// preferring the global z axis.
    pub bend_plane_normal: Option<Vec3>,
    /// Stress-free (equilibrium) shape. The fibre starts in it unless `initial_shape` is given.
    pub shape: EquilibriumShape,
    /// The shape the fibre starts in, placed by `centre`, `direction` and `bend_plane_normal`
    /// like the equilibrium shape. Default None: the equilibrium shape. A fibre started away
    /// from its equilibrium (bent, with a straight rest shape) relaxes towards it.
    pub initial_shape: Option<EquilibriumShape>,
    /// Kinematic constraint.
    pub constraint: Constraint,
}

/// Poisson ratio used for the default shear modulus.
pub const DEFAULT_POISSON_RATIO: f64 = 0.35;

impl FiberSpec {
    /// A straight free fibre along x at the origin with the paper's material.
    pub fn straight(segments: usize, length: f64, diameter: f64) -> FiberSpec {
        FiberSpec {
            segments,
            length,
            segment_lengths: None,
            diameter,
            segment_diameters: None,
            density: 1380.0,
            youngs_modulus: 2e9,
            shear_modulus: None,
            centre: Vec3::zeros(),
            direction: Vec3::x(),
            bend_plane_normal: None,
            shape: EquilibriumShape::Straight,
            initial_shape: None,
            constraint: Constraint::Free,
        }
    }

    /// Per-segment lengths, m.
    pub fn lengths(&self) -> Vec<f64> {
        match &self.segment_lengths {
            Some(l) => l.clone(),
            None => vec![self.length / self.segments as f64; self.segments],
        }
    }

    /// Per-segment diameters, m.
    pub fn diameters(&self) -> Vec<f64> {
        match &self.segment_diameters {
            Some(d) => d.clone(),
            None => vec![self.diameter; self.segments],
        }
    }

    /// How many segments have an aspect ratio l/d below [`crate::COX_FIT_MIN_ASPECT_RATIO`]
    /// (accepted, but Cox's fit is extrapolated there: worth a warning), and the smallest l/d.
    pub fn extrapolated_drag_segments(&self) -> (usize, f64) {
        crate::drag_viscous::extrapolated_drag_segments(
            self.lengths()
                .iter()
                .zip(self.diameters())
                .map(|(l, d)| l / d),
        )
    }

    /// The shear modulus, Pa.
    pub fn shear_modulus_or_default(&self) -> f64 {
        self.shear_modulus
            .unwrap_or(self.youngs_modulus / (2.0 * (1.0 + DEFAULT_POISSON_RATIO)))
    }

    /// Checks every entry; the error names the entry (`fiber.<key>`).
    pub fn validate(&self) -> Result<(), Error> {
        if self.segments == 0 || self.segments > MAX_SEGMENTS {
            return Err(Error::invalid(
                "fiber.segments",
                self.segments,
                &format!("an integer >= 1 and at most {MAX_SEGMENTS}"),
            ));
        }
        if let Some(l) = &self.segment_lengths {
            if l.len() != self.segments {
                return Err(Error::invalid(
                    "fiber.segment_lengths",
                    format!("{} values", l.len()),
                    &format!("one value per segment ({})", self.segments),
                ));
            }
            for &v in l {
                check_positive("fiber.segment_lengths", v)?;
            }
        } else {
            check_positive("fiber.length", self.length)?;
        }
        if let Some(d) = &self.segment_diameters {
            if d.len() != self.segments {
                return Err(Error::invalid(
                    "fiber.segment_diameters",
                    format!("{} values", d.len()),
                    &format!("one value per segment ({})", self.segments),
                ));
            }
            for &v in d {
                check_positive("fiber.segment_diameters", v)?;
            }
        } else {
            check_positive("fiber.diameter", self.diameter)?;
        }
        for i in 0..self.segments {
            let l = self
                .segment_lengths
                .as_ref()
                .map_or(self.length / self.segments as f64, |v| v[i]);
            let d = self
                .segment_diameters
                .as_ref()
                .map_or(self.diameter, |v| v[i]);
            let r = l / d;
            if r.is_nan() || r < MIN_SEGMENT_ASPECT_RATIO {
                return Err(Error::invalid(
                    "fiber.length / (fiber.segments * fiber.diameter)",
                    format!("{r:.4}"),
                    &format!(
                        "a segment aspect ratio l/d >= {MIN_SEGMENT_ASPECT_RATIO} (Cox's \
                         equivalent aspect ratio diverges as l/d -> 1); use fewer segments"
                    ),
                ));
            }
        }
        check_positive("fiber.density", self.density)?;
        if !(self.youngs_modulus.is_finite() && self.youngs_modulus >= 0.0) {
            return Err(Error::invalid(
                "fiber.youngs_modulus",
                self.youngs_modulus,
                "a finite number >= 0",
            ));
        }
        let g = self.shear_modulus_or_default();
        if !(g.is_finite() && g >= 0.0) {
            return Err(Error::invalid(
                "fiber.shear_modulus",
                g,
                "a finite number >= 0",
            ));
        }
        check_finite_vec("fiber.centre", &self.centre)?;
        check_finite_vec("fiber.direction", &self.direction)?;
        let Some(dir) = unit_vector(&self.direction) else {
            return Err(Error::invalid(
                "fiber.direction",
                "[0, 0, 0]",
                "a non-zero vector",
            ));
        };
        if let Some(n) = &self.bend_plane_normal {
            check_finite_vec("fiber.bend_plane_normal", n)?;
            let Some(unit) = unit_vector(n) else {
                return Err(Error::invalid(
                    "fiber.bend_plane_normal",
                    "[0, 0, 0]",
                    "a non-zero vector not parallel to fiber.direction",
                ));
            };
            let perp = unit - dir * unit.dot(&dir);
            if perp.norm() <= 1e-9 {
                return Err(Error::invalid(
                    "fiber.bend_plane_normal",
                    format!("[{}, {}, {}]", n.x, n.y, n.z),
                    "a vector not parallel to fiber.direction",
                ));
            }
        }
        self.validate_shape(&self.shape, "fiber.curvature_radius", "fiber.joint_angles")?;
        if let Some(shape) = &self.initial_shape {
            self.validate_shape(
                shape,
                "fiber.initial_curvature_radius",
                "fiber.initial_joint_angles",
            )?;
        }
        match self.constraint {
            Constraint::Clamped { segment } if segment >= self.segments => {
                return Err(Error::invalid(
                    "fiber.clamped",
                    segment,
                    &format!("a segment index in 0..{}", self.segments),
                ));
            }
            _ => {}
        }
        Ok(())
    }

    fn validate_shape(
        &self,
        shape: &EquilibriumShape,
        radius_key: &str,
        angles_key: &str,
    ) -> Result<(), Error> {
        match shape {
            EquilibriumShape::Straight => {}
            EquilibriumShape::Arc { radius } => {
                check_positive(radius_key, *radius)?;
                let total: f64 = match &self.segment_lengths {
                    Some(l) => l.iter().sum(),
                    None => self.length,
                };
                if total >= std::f64::consts::PI * radius * 1.999 {
                    return Err(Error::invalid(
                        radius_key,
                        radius,
                        "a radius with fibre length < 2 pi R (an arc shorter than a full circle)",
                    ));
                }
            }
            EquilibriumShape::JointAngles(a) => {
                if a.len() + 1 != self.segments {
                    return Err(Error::invalid(
                        angles_key,
                        format!("{} pairs", a.len()),
                        &format!("one (twist, bend) pair per joint ({})", self.segments - 1),
                    ));
                }
                if a.iter().any(|(t, b)| !t.is_finite() || !b.is_finite()) {
                    return Err(Error::invalid(
                        angles_key,
                        "a non-finite angle",
                        "finite angles in radians",
                    ));
                }
            }
        }
        Ok(())
    }
}
