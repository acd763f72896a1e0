//! The parameters of fibre-fibre contacts: off by default.

use crate::Error;

/// How touching segments interact.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ContactModel {
    /// Fibres pass through each other (the default: a dilute suspension, and the model of the
    /// paper). Nothing is searched or solved; a step costs what it did without contacts.
    #[default]
    None,
    /// Non-negative contact forces, found per step together with the fibres' implicit step,
    /// that keep every pair's gap >= 0 at the end of the step (`contacts/constraint.rs`). The
    /// step is limited by geometry, never by a stiffness.
    Constraint,
    /// The explicit exponential repulsion of Schmid, Switzer & Klingenberg (J. Rheol. 44,
    /// 2000), `F = F* exp(-a h / b)` (`contacts/repulsive.rs`), with its step limit.
    Repulsive,
}

/// Contacts between segments (of different fibres, and of one fibre's non-neighbouring
/// segments).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contacts {
    /// The model. Default [`ContactModel::None`].
    pub model: ContactModel,
    /// Coulomb's static coefficient, dimensionless: a contact that stuck in the step before
    /// holds while its friction force is below `static_friction` times the normal force.
    /// Default 0 (frictionless).
    pub static_friction: f64,
    /// Coulomb's kinetic coefficient, dimensionless (at most the static one): a sliding contact
    /// carries `kinetic_friction` times the normal force, against the sliding. Default 0.
    pub kinetic_friction: f64,
    /// The repulsive model's force scale F* in units of `6 pi eta g l b` (g
    /// [`Contacts::shear_rate`], l the segment's half length, b its radius). Default 150
    /// (Schmid, Switzer & Klingenberg 2000).
    pub repulsion: f64,
    /// The repulsive model's decay a, dimensionless: `exp(-a h / b)`. Default 20 (the same).
    pub repulsion_decay: f64,
    /// The repulsive model's cut-off: no force beyond a gap of `repulsion_range` radii.
    /// Default 0.66 (the same).
    pub repulsion_range: f64,
    /// The shear rate that scales the repulsive force, 1/s; must be > 0 with that model (the
    /// runner takes the flow's shear rate). Default 0.
    pub shear_rate: f64,
    /// The constraint model's tolerance on the gap at the end of a step, in diameters:
    /// the iteration stops when no gap is below `-tolerance d` and the forces are
    /// complementary to the gaps within it. Default 1e-4: ten times below the 1e-3 d the tests
    /// ask, and above the floor (about 1.5e-5 d in a dense box) where the fibre step's own
    /// non-linearity (the tension correction, the sub-steps) stops the iteration.
    pub tolerance: f64,
    /// Most passes of the constraint iteration in one step; reaching it without meeting the
    /// tolerance is an error (the step is not taken). Default 2000.
    pub max_passes: u32,
}

impl Default for Contacts {
    fn default() -> Self {
        Contacts {
            model: ContactModel::None,
            static_friction: 0.0,
            kinetic_friction: 0.0,
            repulsion: 150.0,
            repulsion_decay: 20.0,
            repulsion_range: 0.66,
            shear_rate: 0.0,
            tolerance: 1e-4,
            max_passes: 2000,
        }
    }
}

impl Contacts {
    /// Whether contacts are searched for at all.
    pub fn on(&self) -> bool {
        self.model != ContactModel::None
    }

    /// Checks every entry; the error names it.
    pub fn validate(&self) -> Result<(), Error> {
        use crate::params::{check_non_negative, check_positive};
        check_non_negative("contacts.static_friction", self.static_friction)?;
        check_non_negative("contacts.kinetic_friction", self.kinetic_friction)?;
        if self.kinetic_friction > self.static_friction {
            return Err(Error::invalid(
                "contacts.kinetic_friction",
                self.kinetic_friction,
                &format!("at most the static coefficient, {}", self.static_friction),
            ));
        }
        check_positive("contacts.repulsion", self.repulsion)?;
        check_positive("contacts.repulsion_decay", self.repulsion_decay)?;
        check_positive("contacts.repulsion_range", self.repulsion_range)?;
        check_non_negative("contacts.shear_rate", self.shear_rate)?;
        if self.model == ContactModel::Repulsive && self.shear_rate <= 0.0 {
            return Err(Error::invalid(
                "contacts.shear_rate",
                self.shear_rate,
                "a shear rate > 0 1/s to scale the repulsive force",
            ));
        }
        check_positive("contacts.tolerance", self.tolerance)?;
        if self.max_passes == 0 {
            return Err(Error::invalid("contacts.max_passes", 0, "an integer >= 1"));
        }
        Ok(())
    }
}
