//! Fibres against walls: the response of a fibre whose segments (capsules of the fibre's
//! diameter) the caller found inside a wall after a step.
//!
//! The caller (the OpenFOAM adapter, which knows the walls) gives each contact: the segment,
//! the point on its axis, the wall's normal into the fluid there and how deep the capsule is in
//! the wall. [`Cloud::resolve_wall_contacts`] then
//! - moves the whole fibre along the walls' normals by the least translation that clears every
//!   contact (`t . n_k >= depth_k` for each, by projections in turn, exact for one wall and
//!   for walls at right angles): the shape and the joints are kept, no part stays in a wall,
//!   and a fibre whose end touches a wall in shear is pushed off by it, as a rigid fibre that
//!   "pole-vaults" on its end is (Stover & Cohen 1990);
//! - reflects the fibre's velocity at the deepest contact: its normal velocity, when it
//!   approaches the wall, becomes `-e` times what it was, by a change of the whole fibre's
//!   translational velocity, and Coulomb friction takes at most `mu (1 + e) |v_n|` off the
//!   tangential velocity of that point (OpenFOAM's `rebound` with restitution e and friction
//!   mu). The rotation is left as the step made it: with the drag of a viscous fluid the next
//!   step sets the velocities again, within the fibre's inertial relaxation time m / zeta.
//!
//! What this leaves out: the torque of the wall's force (a rigid-body impulse at the contact
//! point would turn the fibre too), and a wall curved more than a segment's length (the
//! caller's contact points are the segment's ends and centre). A pinned or clamped fibre does
//! not move; a stuck one ([`Cloud::stick`]) is clamped at the segment that touched.

use crate::cloud::Cloud;
use crate::{Constraint, Error, Vec3};

/// One contact of a segment's capsule with a wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WallContact {
    /// Segment index within the fibre.
    pub segment: usize,
    /// The contact point's offset along the segment axis from its centre, m (within +-l/2).
    pub offset: f64,
    /// The wall's normal into the fluid (normalised here).
    pub normal: Vec3,
    /// How far the capsule is inside the wall along `normal`, m (>= 0).
    pub depth: f64,
    /// Coefficient of restitution of the normal velocity, 0..=1.
    pub restitution: f64,
    /// Coulomb friction coefficient, >= 0.
    pub friction: f64,
}

/// What [`Cloud::resolve_wall_contacts`] did to a fibre.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WallResponse {
    /// The translation of the whole fibre, m.
    pub translation: Vec3,
    /// The change of every segment's velocity, m/s (zero when the fibre moved away from the
    /// wall already).
    pub velocity_change: Vec3,
}

/// Projections in turn onto the contacts' half-spaces: enough for the walls of a corner.
const CLEARING_PASSES: usize = 8;

fn check_contact(k: usize, c: &WallContact, segments: usize, half: f64) -> Result<Vec3, Error> {
    let name = |field: &str| format!("contacts[{k}].{field}");
    if c.segment >= segments {
        return Err(Error::invalid(
            &name("segment"),
            c.segment,
            &format!("a segment of the fibre (0..{segments})"),
        ));
    }
    if !(c.offset.is_finite() && c.offset.abs() <= half * (1.0 + 1e-9)) {
        return Err(Error::invalid(
            &name("offset"),
            c.offset,
            &format!("a point on the segment (|offset| <= l/2 = {half:e} m)"),
        ));
    }
    let n = c.normal.norm();
    if !(n.is_finite() && n > 0.0) {
        return Err(Error::invalid(
            &name("normal"),
            format!("{:?}", c.normal.as_slice()),
            "a finite non-zero vector",
        ));
    }
    for (field, v, ok, allowed) in [
        ("depth", c.depth, c.depth >= 0.0, "a finite number >= 0"),
        (
            "restitution",
            c.restitution,
            (0.0..=1.0).contains(&c.restitution),
            "a number from 0 to 1",
        ),
        (
            "friction",
            c.friction,
            c.friction >= 0.0,
            "a finite number >= 0",
        ),
    ] {
        if !(v.is_finite() && ok) {
            return Err(Error::invalid(&name(field), v, allowed));
        }
    }
    Ok(c.normal / n)
}

impl Cloud {
    /// Moves fibre `fiber` out of the walls of `contacts` and reflects its velocity (module
    /// docs). Nothing changes on an error (a bad contact is named), for no contact, and for a
    /// pinned or clamped fibre.
    pub fn resolve_wall_contacts(
        &mut self,
        fiber: usize,
        contacts: &[WallContact],
    ) -> Result<WallResponse, Error> {
        self.check_index(fiber)?;
        let f = &self.fibers[fiber];
        let mut normals = Vec::with_capacity(contacts.len());
        for (k, c) in contacts.iter().enumerate() {
            let half = f.props.get(c.segment).map_or(0.0, |p| p.half);
            normals.push(check_contact(k, c, f.len(), half)?);
        }
        if contacts.is_empty() || !matches!(f.spec().constraint, Constraint::Free) {
            return Ok(WallResponse::default());
        }
        let mut t = Vec3::zeros();
        for _ in 0..CLEARING_PASSES {
            let mut moved = false;
            for (c, n) in contacts.iter().zip(&normals) {
                let short = c.depth - t.dot(n);
                if short > 0.0 {
                    t += n * short;
                    moved = true;
                }
            }
            if !moved {
                break;
            }
        }
        // The deepest contact's point and the direction the fibre was pushed.
        let deepest = contacts
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.depth.total_cmp(&b.1.depth))
            .map(|(k, _)| k)
            .unwrap_or(0);
        let c = &contacts[deepest];
        let push = if t.norm() > 0.0 {
            t.normalize()
        } else {
            normals[deepest]
        };
        let st = &f.states[c.segment];
        let point_velocity = st.velocity + st.angular_velocity.cross(&(st.axis() * c.offset));
        let v_n = point_velocity.dot(&push);
        let mut dv = Vec3::zeros();
        if v_n < 0.0 {
            let normal_change = -(1.0 + c.restitution) * v_n;
            dv += push * normal_change;
            let tangential = point_velocity - push * v_n;
            let speed = tangential.norm();
            if speed > 0.0 {
                dv -= tangential * (speed.min(c.friction * normal_change) / speed);
            }
        }
        let f = &mut self.fibers[fiber];
        f.translate(&t, &dv);
        Ok(WallResponse {
            translation: t,
            velocity_change: dv,
        })
    }

    /// Sticks fibre `fiber` to a wall at segment `segment`: from now on that segment is clamped
    /// where it is (at rest), the rest of the fibre moves about it. The state is kept. Returns
    /// whether the fibre is now held by the stick (false: it was pinned or clamped before and
    /// stays so). Fails with no change for a segment beyond the fibre.
    pub fn stick(&mut self, fiber: usize, segment: usize) -> Result<bool, Error> {
        self.check_index(fiber)?;
        let f = &self.fibers[fiber];
        if segment >= f.len() {
            return Err(Error::invalid(
                "segment",
                segment,
                &format!("a segment of the fibre (0..{})", f.len()),
            ));
        }
        if !matches!(f.spec().constraint, Constraint::Free) {
            return Ok(false);
        }
        let mut spec = f.spec().clone();
        spec.constraint = Constraint::Clamped { segment };
        let mut states = f.states().to_vec();
        states[segment].velocity = Vec3::zeros();
        states[segment].angular_velocity = Vec3::zeros();
        let books = f.books_reactions();
        let mut built = crate::fiber::Fiber::new(&spec, &self.params)?;
        built.restore(&states)?;
        built.book_reactions(books);
        self.fibers[fiber] = built;
        Ok(true)
    }
}
