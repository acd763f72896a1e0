//! Closest points of two line segments (Ericson, Real-Time Collision Detection 5.1.9, with the
//! parallel case of Eberly's "Robust computation of distance between line segments").
//!
//! Segments `p1 + s d1` and `p2 + t d2`, `s, t` in [0, 1]. The general case solves the 2x2
//! normal equations and clamps; it is well conditioned while `sin^2` of the angle between the
//! segments is above [`PARALLEL_SIN2`]. Below that the segments are treated as parallel: the
//! distance is then (to within `PARALLEL_SIN2^(1/2)` times their length) the same along their
//! whole overlap, and the points returned are at the middle of the overlap (projected onto
//! segment 1), so that the contact force of two parallel touching segments acts at the middle
//! of where they touch instead of at an arbitrary end.

use crate::Vec3;

/// Below this `sin^2` of the angle between them two segments are parallel: the distance error
/// of treating them so is at most `sqrt(PARALLEL_SIN2)` times the longer length (1e-7 L).
pub(crate) const PARALLEL_SIN2: f64 = 1e-14;

/// The closest points of two segments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosestPoints {
    /// Parameter on segment 1, in [0, 1].
    pub s: f64,
    /// Parameter on segment 2, in [0, 1].
    pub t: f64,
    /// The point on segment 1.
    pub on_first: Vec3,
    /// The point on segment 2.
    pub on_second: Vec3,
    /// Their distance.
    pub distance: f64,
}

#[inline]
fn clamp01(x: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(0.0, 1.0)
    }
}

/// The closest points of the segments `p1 -> q1` and `p2 -> q2` (module docs). A segment of
/// zero length is a point.
pub fn closest_points(p1: &Vec3, q1: &Vec3, p2: &Vec3, q2: &Vec3) -> ClosestPoints {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.dot(&d1);
    let e = d2.dot(&d2);
    let f = d2.dot(&r);
    let (s, t) = if a <= f64::MIN_POSITIVE && e <= f64::MIN_POSITIVE {
        (0.0, 0.0)
    } else if a <= f64::MIN_POSITIVE {
        (0.0, clamp01(f / e))
    } else {
        let c = d1.dot(&r);
        if e <= f64::MIN_POSITIVE {
            (clamp01(-c / a), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            if denom <= PARALLEL_SIN2 * a * e {
                parallel(a, b, c, e, f)
            } else {
                let mut s = clamp01((b * f - c * e) / denom);
                let mut t = (b * s + f) / e;
                if t < 0.0 {
                    t = 0.0;
                    s = clamp01(-c / a);
                } else if t > 1.0 {
                    t = 1.0;
                    s = clamp01((b - c) / a);
                }
                (s, t)
            }
        }
    };
    let on_first = p1 + d1 * s;
    let on_second = p2 + d2 * t;
    ClosestPoints {
        s,
        t,
        on_first,
        on_second,
        distance: (on_first - on_second).norm(),
    }
}

/// Parallel segments: segment 2's ends projected onto segment 1 give an interval of s; where
/// it overlaps [0, 1] the middle of the overlap, else the end of segment 1 nearest to it; then
/// the point of segment 2 nearest to that, and (at an end of segment 2) the point of segment 1
/// nearest to that one.
fn parallel(a: f64, b: f64, c: f64, e: f64, f: f64) -> (f64, f64) {
    // s of p2 and of q2 on line 1: p2 = p1 - r, so s0 = -c / a, and s1 = s0 + b / a.
    let s0 = -c / a;
    let s1 = s0 + b / a;
    let (lo, hi) = if s0 <= s1 { (s0, s1) } else { (s1, s0) };
    let (from, to) = (lo.max(0.0), hi.min(1.0));
    let s = if from <= to {
        0.5 * (from + to)
    } else if hi < 0.0 {
        0.0
    } else {
        1.0
    };
    // t of the point p1 + s d1 on segment 2: (r + s d1) . d2 / e.
    let t = clamp01((f + s * b) / e);
    // Back to segment 1 (changes s only when segment 2 ends before it).
    let s = if from <= to {
        s
    } else {
        clamp01((t * b - c) / a)
    };
    (s, t)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (SplitMix64) for the property tests.
    pub(crate) struct Rng(u64);
    impl Rng {
        pub(crate) fn new(seed: u64) -> Rng {
            Rng(seed)
        }
        pub(crate) fn next(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 53) as f64
        }
        pub(crate) fn range(&mut self, lo: f64, hi: f64) -> f64 {
            lo + (hi - lo) * self.next()
        }
        pub(crate) fn vec(&mut self, half: f64) -> Vec3 {
            Vec3::new(
                self.range(-half, half),
                self.range(-half, half),
                self.range(-half, half),
            )
        }
    }

    /// The distance of a point to a segment, exactly (the clamped projection).
    fn point_segment(x: &Vec3, p: &Vec3, q: &Vec3) -> f64 {
        let d = q - p;
        let t = clamp01((x - p).dot(&d) / d.dot(&d));
        (p + d * t - x).norm()
    }

    /// Brute force: segment 1 sampled at `n + 1` points, each with its exact distance to
    /// segment 2, and the same the other way round. The true distance is at most this, and at
    /// least this minus half a sample spacing of the longer segment.
    fn brute(p1: &Vec3, q1: &Vec3, p2: &Vec3, q2: &Vec3, n: usize) -> f64 {
        let mut best = f64::INFINITY;
        for k in 0..=n {
            let u = k as f64 / n as f64;
            best = best.min(point_segment(&(p1 + (q1 - p1) * u), p2, q2));
            best = best.min(point_segment(&(p2 + (q2 - p2) * u), p1, q1));
        }
        best
    }

    fn check(p1: &Vec3, q1: &Vec3, p2: &Vec3, q2: &Vec3, n: usize, case: &str) {
        let c = closest_points(p1, q1, p2, q2);
        assert!(
            (0.0..=1.0).contains(&c.s) && (0.0..=1.0).contains(&c.t),
            "{case}"
        );
        assert!(
            (c.on_first - (p1 + (q1 - p1) * c.s)).norm() < 1e-12
                && (c.on_second - (p2 + (q2 - p2) * c.t)).norm() < 1e-12,
            "{case}: the points are on the segments"
        );
        let b = brute(p1, q1, p2, q2, n);
        let spacing = (q1 - p1).norm().max((q2 - p2).norm()) / n as f64;
        // Never above the sampled minimum (beyond 1e-7 L for segments treated as parallel,
        // the bound in the module docs; 1e-12 else), never further below it than the sampling
        // can miss (the routine's points are points of the segments).
        let longer = (q1 - p1).norm().max((q2 - p2).norm());
        assert!(
            c.distance <= b + 1e-12 + PARALLEL_SIN2.sqrt() * longer,
            "{case}: {} above brute force {b}",
            c.distance
        );
        assert!(
            c.distance >= b - 0.5 * spacing - 1e-12,
            "{case}: {} below brute force {b} by more than the sampling",
            c.distance
        );
    }

    /// Random segments in a unit cube, against 4000 samples per segment: distance within
    /// +1e-12 (+1e-7 L if treated as parallel) and -(half a sample spacing) of brute force.
    #[test]
    fn random_segments_match_brute_force() {
        let mut rng = Rng::new(1);
        for k in 0..2000 {
            let (p1, q1, p2, q2) = (rng.vec(0.5), rng.vec(0.5), rng.vec(0.5), rng.vec(0.5));
            check(&p1, &q1, &p2, &q2, 4000, &format!("random {k}"));
        }
    }

    /// Parallel, anti-parallel and nearly parallel segments (angles 1e-9 to 1e-3 rad), offset
    /// sideways and along: within the same tolerance of brute force, plus 1e-7 L above it for
    /// the segments treated as parallel (angles below 1e-7 rad).
    #[test]
    fn nearly_parallel_segments_match_brute_force() {
        let mut rng = Rng::new(2);
        for k in 0..2000 {
            let dir = rng.vec(0.5).normalize();
            let p1 = rng.vec(0.5);
            let l1 = rng.range(0.1, 1.0);
            let q1 = p1 + dir * l1;
            let angle = [0.0, 1e-9, 1e-7, 1e-5, 1e-3][k % 5];
            let mut side = rng.vec(0.5);
            side -= dir * side.dot(&dir);
            let tilt = (dir + side.normalize() * angle).normalize();
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            let p2 = p1 + dir * rng.range(-1.2, 1.2) + side * rng.range(0.0, 0.2);
            let q2 = p2 + tilt * (sign * rng.range(0.1, 1.0));
            check(
                &p1,
                &q1,
                &p2,
                &q2,
                4000,
                &format!("parallel {k} angle {angle}"),
            );
        }
    }

    /// Parallel overlapping segments: the points are at the middle of the overlap, exactly
    /// (1e-12); disjoint collinear ones give the facing ends.
    #[test]
    fn parallel_overlap_contact_is_at_its_middle() {
        let c = closest_points(
            &Vec3::new(0.0, 0.0, 0.0),
            &Vec3::new(1.0, 0.0, 0.0),
            &Vec3::new(1.6, 0.1, 0.0),
            &Vec3::new(0.4, 0.1, 0.0),
        );
        assert!((c.on_first.x - 0.7).abs() < 1e-12, "{c:?}");
        assert!((c.on_second.x - 0.7).abs() < 1e-12, "{c:?}");
        assert!((c.distance - 0.1).abs() < 1e-12);
        let c = closest_points(
            &Vec3::new(0.0, 0.0, 0.0),
            &Vec3::new(1.0, 0.0, 0.0),
            &Vec3::new(3.0, 0.0, 0.0),
            &Vec3::new(2.0, 0.0, 0.0),
        );
        assert_eq!((c.s, c.t), (1.0, 1.0));
        assert!((c.distance - 1.0).abs() < 1e-12);
    }
}
