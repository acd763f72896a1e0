//! The repulsive model of Schmid, Switzer & Klingenberg (J. Rheol. 44, 2000): between segments
//! whose surfaces are closer than `range b` (b the radius), a normal force
//! `F = F* exp(-a h / b)`, h the gap, `F* = repulsion 6 pi eta g l b` (l the segment's half
//! length, g the shear rate), taken at the start of the step and held over it (explicit).
//! Friction, Coulomb: against the relative tangential velocity of the contact points at the
//! start of the step, at most what stops it within the step (`zeta_eff |u|`), up to the static
//! bound `mu_s F`; a contact that needs more slides with `mu_k F`.
//!
//! # Step limit
//!
//! The force's stiffness at contact is `k = F* a / b`. Two segments of translational resistance
//! zeta_a and zeta_b, joined by it, relax with the rate `k / zeta_eff`, zeta_eff =
//! `zeta_a zeta_b / (zeta_a + zeta_b)`; forward Euler on that is stable for
//! `dt < 2 zeta_eff / k` (inertia, implicit here, only loosens it: `k dt < 4 m / dt + 2 zeta`).
//! The limit reported is the smallest over the segments, with zeta_a = zeta_b = zeta of the
//! segment (its perpendicular drag alone: its fibre's other segments only add resistance, so
//! this is the safe side): `dt_max = zeta / k`. About `2e-4 / g` for the paper's constants, which
//! is why Schmid et al. stepped at g dt = 1e-4.

use super::capsule::{pair_geometry, Capsule};
use super::cells::find_pairs;
use crate::cloud::Cloud;
use crate::{Error, SegmentLoad, Vec3};

/// Per fibre its repulsive loads (empty: none), the normal and friction forces summed, N, and
/// the pairs within range.
pub(crate) type RepulsiveLoads = (Vec<Vec<SegmentLoad>>, f64, f64, usize);

impl Cloud {
    /// The repulsive model's step limit (module docs), s; `None` with another model or no
    /// fibre.
    pub fn contact_step_limit(&self) -> Option<f64> {
        let c = &self.params.contacts;
        if c.model != super::ContactModel::Repulsive {
            return None;
        }
        let eta = self.params.fluid.viscosity;
        let mut limit = None::<f64>;
        for f in self.active_fibers() {
            for p in &self.fibers[f].props {
                let force = c.repulsion * 6.0 * std::f64::consts::PI * eta * c.shear_rate * p.half;
                // k = F* a / b with F* = force b: k = force a.
                let k = force * c.repulsion_decay;
                let dt = p.viscous.trans_perp / k;
                limit = Some(limit.map_or(dt, |l| l.min(dt)));
            }
        }
        limit
    }

    /// The repulsive loads of the state now, one list per fibre (empty: no contact), and the
    /// totals of the normal and friction forces, N.
    pub(crate) fn repulsive_loads(
        &self,
        start: &[Capsule],
        dt: f64,
    ) -> Result<RepulsiveLoads, Error> {
        let c = self.params.contacts;
        let eta = self.params.fluid.viscosity;
        let domain = self.contact_domain;
        let range = start
            .iter()
            .map(|k| k.radius * c.repulsion_range)
            .fold(0.0, f64::max);
        let mut pairs = Vec::new();
        find_pairs(start, &domain, self.time, range, &mut pairs)?;
        let mut loads: Vec<Vec<SegmentLoad>> = vec![Vec::new(); self.fibers.len()];
        let (mut normal_total, mut friction_total, mut count) = (0.0, 0.0, 0);
        for &(a, b) in &pairs {
            let (ca, cb) = (&start[a], &start[b]);
            let g = pair_geometry(ca, cb, &domain, self.time);
            let radius = 0.5 * (ca.radius + cb.radius);
            if g.gap >= c.repulsion_range * radius {
                continue;
            }
            let half = 0.5 * (ca.half_axis.norm() + cb.half_axis.norm());
            let star =
                c.repulsion * 6.0 * std::f64::consts::PI * eta * c.shear_rate * half * radius;
            let fn_ = star * (-c.repulsion_decay * g.gap / radius).exp();
            let (pa, pb) = (
                &self.fibers[ca.fiber].props[ca.segment],
                &self.fibers[cb.fiber].props[cb.segment],
            );
            let (sa, sb) = (
                &self.fibers[ca.fiber].states[ca.segment],
                &self.fibers[cb.fiber].states[cb.segment],
            );
            let (za, zb) = (sa.axis(), sb.axis());
            let ua = sa.velocity + sa.angular_velocity.cross(&(za * g.offset_first));
            let ub = sb.velocity + sb.angular_velocity.cross(&(zb * g.offset_second));
            let mut rel = ub - ua + domain.image_velocity(&(cb.centre - ca.centre));
            rel -= g.normal * rel.dot(&g.normal);
            let speed = rel.norm();
            let zeta = pa.viscous.trans_perp * pb.viscous.trans_perp
                / (pa.viscous.trans_perp + pb.viscous.trans_perp);
            let stop = zeta * speed;
            let _ = dt;
            let magnitude = if stop <= c.static_friction * fn_ {
                stop
            } else {
                c.kinetic_friction * fn_
            };
            let friction = if speed > 0.0 {
                -rel * (magnitude / speed)
            } else {
                Vec3::zeros()
            };
            normal_total += fn_;
            count += 1;
            friction_total += magnitude;
            let force = g.normal * fn_ + friction;
            for (cap, offset, sign) in [(ca, g.offset_first, -1.0), (cb, g.offset_second, 1.0)] {
                let list = &mut loads[cap.fiber];
                if list.is_empty() {
                    *list = vec![SegmentLoad::default(); self.fibers[cap.fiber].len()];
                }
                let z = cap.half_axis / cap.half_axis.norm();
                list[cap.segment].force += force * sign;
                list[cap.segment].torque += (z * offset).cross(&(force * sign));
            }
        }
        Ok((loads, normal_total, friction_total, count))
    }
}
