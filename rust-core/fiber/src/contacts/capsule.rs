//! A segment as a capsule: the segment's axis (centre +- half its length along z) swept by a
//! sphere of the fibre's radius, and the geometry of two capsules that may touch.

use super::closest::{closest_points, ClosestPoints};
use super::domain::ContactDomain;
use crate::Vec3;

/// One segment as a capsule.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capsule {
    /// Centre, m (unbounded coordinates).
    pub centre: Vec3,
    /// Half the axis: the ends are `centre +- half_axis`, m.
    pub half_axis: Vec3,
    /// Radius (half the fibre's diameter), m.
    pub radius: f64,
    /// The fibre it belongs to.
    pub fiber: usize,
    /// Its index along that fibre.
    pub segment: usize,
}

impl Capsule {
    /// Half its length plus its radius: how far its surface reaches from its centre, m.
    pub fn reach(&self) -> f64 {
        self.half_axis.norm() + self.radius
    }

    /// Whether `other`, its centre at `r` from this one's (the minimum image), may come
    /// closer than `cutoff`: false only when it cannot. Every point of `other`'s axis is within
    /// its half length of its centre, so the axes are at least the distance of that centre
    /// from this axis less that half length apart, and the gap at least that less the two
    /// radii; the same the other way round. Much tighter than the centres' distance for long
    /// segments, and no closest points. A hair wide: the exact test is [`pair_geometry`]'s.
    pub fn could_touch(&self, other: &Capsule, r: &Vec3, cutoff: f64) -> bool {
        self.could_touch_reaching(other, r, cutoff, (self.reach(), other.reach()))
    }

    /// [`Capsule::could_touch`] with the two capsules' reaches ([`Capsule::reach`]) known
    /// already (the cell search keeps them): the same answer.
    pub(crate) fn could_touch_reaching(
        &self,
        other: &Capsule,
        r: &Vec3,
        cutoff: f64,
        (reach, other_reach): (f64, f64),
    ) -> bool {
        // The distance squared of the point `p` from the axis `h` (both from its centre).
        let from_axis = |h: &Vec3, p: &Vec3| {
            let t = (p.dot(h) / h.norm_squared()).clamp(-1.0, 1.0);
            (p - h * t).norm_squared()
        };
        let na = (other_reach + self.radius + cutoff) * (1.0 + 1e-9);
        if from_axis(&self.half_axis, r) > na * na {
            return false;
        }
        let nb = (reach + other.radius + cutoff) * (1.0 + 1e-9);
        from_axis(&other.half_axis, &-r) <= nb * nb
    }

    /// The half edges of the box about its centre that holds it: `|half axis| + radius` along
    /// each axis, m.
    #[inline]
    pub(crate) fn extent(&self) -> Vec3 {
        self.half_axis.abs().add_scalar(self.radius)
    }

    /// Whether the boxes about the two capsules' centres that hold them ([`Capsule::extent`]),
    /// `other`'s centre at `r` from this one's, come closer than `cutoff` along every axis:
    /// false only when the capsules cannot. Three comparisons that rule out most pairs
    /// [`Capsule::could_touch`] would, for less. A hair wide, as it.
    #[inline]
    pub fn boxes_may_touch(&self, other: &Capsule, r: &Vec3, cutoff: f64) -> bool {
        !boxes_apart(r, &self.extent().add_scalar(cutoff), &other.extent())
    }

    /// Neighbours along a chain never touch (their joint is shared): the same fibre and
    /// segments at most one apart.
    pub fn excluded(&self, other: &Capsule) -> bool {
        self.fiber == other.fiber && self.segment.abs_diff(other.segment) <= 1
    }
}

/// Whether the boxes about two centres `r` apart, of half edges `first` and `second`, miss
/// each other along some axis by more than a hair (1e-9 of their reach; all three compared,
/// one branch).
#[inline(always)]
pub(crate) fn boxes_apart(r: &Vec3, first: &Vec3, second: &Vec3) -> bool {
    let wide = 1.0 + 1e-9;
    (r.x.abs() > (first.x + second.x) * wide)
        | (r.y.abs() > (first.y + second.y) * wide)
        | (r.z.abs() > (first.z + second.z) * wide)
}

/// Two capsules at their closest points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairGeometry {
    /// Surface gap: the axes' distance minus the two radii, m (negative: overlap).
    pub gap: f64,
    /// Unit normal from the first capsule's closest point to the second's.
    pub normal: Vec3,
    /// The closest point's offset from the first capsule's centre, along its axis, m.
    pub offset_first: f64,
    /// The same on the second capsule, m.
    pub offset_second: f64,
    /// The second capsule's centre minus the first's, minimum image, m.
    pub separation: Vec3,
}

/// The closest points of two capsules, the second taken at its image nearest the first.
pub fn pair_geometry(a: &Capsule, b: &Capsule, domain: &ContactDomain, time: f64) -> PairGeometry {
    pair_geometry_at(a, b, domain.minimum_image(&(b.centre - a.centre), time))
}

/// [`pair_geometry`] with the minimum image of the separation `r` already taken (the same
/// result, bit for bit, when `r` is `domain.minimum_image(&(b.centre - a.centre), time)`).
pub(crate) fn pair_geometry_at(a: &Capsule, b: &Capsule, r: Vec3) -> PairGeometry {
    Closest::of(a, b, r).geometry()
}

/// Two capsules' closest points, the second's centre at `separation` from the first's: the gap
/// at once, the rest of [`PairGeometry`] (a normal and two lengths, a division and three square
/// roots) only for the pairs that need it ([`Closest::geometry`]). The pair searches look at
/// many more pairs than they keep: at 10 000 fibres of the benchmark's box
/// (tools/bench-contacts.sh) a search of the cells took the closest points of 9.4 candidates a
/// capsule and kept 3.8, and the geometry of the others was a third of their cost.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Closest<'a> {
    first: &'a Capsule,
    second: &'a Capsule,
    separation: Vec3,
    points: ClosestPoints,
}

impl<'a> Closest<'a> {
    /// The closest points of `a` and `b`, b's centre at `r` from a's (its image nearest a).
    #[inline]
    pub(crate) fn of(a: &'a Capsule, b: &'a Capsule, r: Vec3) -> Closest<'a> {
        Closest {
            first: a,
            second: b,
            separation: r,
            points: closest_points(
                &(-a.half_axis),
                &a.half_axis,
                &(r - b.half_axis),
                &(r + b.half_axis),
            ),
        }
    }

    /// The surface gap, m: [`PairGeometry::gap`], bit for bit.
    #[inline]
    pub(crate) fn gap(&self) -> f64 {
        self.points.distance - self.first.radius - self.second.radius
    }

    /// The pair's whole geometry.
    pub(crate) fn geometry(&self) -> PairGeometry {
        let (a, b, r, c) = (self.first, self.second, self.separation, &self.points);
        let d = c.on_second - c.on_first;
        let normal = if c.distance > 1e-300 {
            d / c.distance
        } else {
            // The axes cross: push apart across both (or along the separation when parallel).
            let n = a.half_axis.cross(&b.half_axis);
            if n.norm() > 0.0 {
                let n = n.normalize();
                if n.dot(&r) < 0.0 {
                    -n
                } else {
                    n
                }
            } else if r.norm() > 0.0 {
                r.normalize()
            } else {
                Vec3::x()
            }
        };
        let la = a.half_axis.norm();
        let lb = b.half_axis.norm();
        PairGeometry {
            gap: self.gap(),
            normal,
            offset_first: (2.0 * c.s - 1.0) * la,
            offset_second: (2.0 * c.t - 1.0) * lb,
            separation: r,
        }
    }
}
