//! A Verlet list: the pairs closer than a search distance plus a skin, kept across steps and
//! searched again (by the cell list, `cells.rs`) only when some segment may have come closer
//! to one outside it than the skin allows.
//!
//! # When the list still holds
//!
//! The list is built at time `t0` from the capsules then, with the distance `L = c0 + skin`
//! (c0 the cut-off asked for then). A point at parameter s along a segment is the convex
//! combination of its ends, so it moves as they do. Let every end move as the reference flow
//! carries it plus a peculiar part: `e(t) = e0 + (t - t0) v(e0) + p`, with `v(x) = (g x_y, 0,
//! 0)` in a Lees-Edwards box of shear rate g (whose images move with that flow, so the
//! minimum-image separation of two points changes by `(t - t0) G r0` plus the difference of
//! their peculiar parts, G the shear's gradient, |G| = |g|), and `v = 0` elsewhere. With P the
//! largest `|p|` of all ends, two points r0 apart at `t0` are at t at least
//! `sigma |r0| - 2 P` apart, sigma the smallest singular value of `I + (t - t0) G`:
//! `(sqrt(s^2 + 4) - s) / 2` with `s = |g| (t - t0)`, about `1 - s / 2` (the shear turns a
//! separation as much as it stretches it). So a pair that was not listed (its gap at least L,
//! the sum of its radii at most `d_max`, the largest diameter) has at t a gap of at least
//! `L - (L + d_max) (1 - sigma) - 2 P`, and the list is complete for a cut-off c while this
//! is at least c; [`PairList::covers`] checks it. The list also stops holding when the capsules
//! are not the same ones (a fibre added, removed, switched on or off).
//!
//! # Which listed pairs are looked at
//!
//! The same bound holds for a listed pair: its closest points now were at least its gap at the
//! search `g0` plus the two radii apart then, so its gap now is at least
//! `g0 sigma - d_max (1 - sigma) - 2 P`. A step looks only at the pairs for
//! which that bound is below the cut-off (their closest points computed again); the others
//! cannot be within it. Early in the list's life that is the pairs within about the cut-off,
//! not the whole skin's worth. Then each pair is looked at only if the bound with the two
//! capsules' own peculiar displacements, `g0 sigma - d_max (1 - sigma) - P_a - P_b`, is
//! below the cut-off. The list is kept in pair order, so that the look reads the first
//! capsules of its pairs in their order and gives its pairs sorted.
//!
//! # Searching about the capsules that moved too far
//!
//! The bound for an unlisted pair also holds with its two capsules' own peculiar
//! displacements: its gap is at least `L sigma - d_max (1 - sigma) - P_a - P_b`.
//! With `Q = L sigma - d_max (1 - sigma) - c`, a pair can be missing only when
//! `P_a + P_b > Q`, so one of its capsules has `P > Q / 2`. Those capsules ("hot": the ends of
//! fibres turning against the shear, where the non-affine motion is largest) are searched
//! about afresh at every step (`cells::search_about`: all capsules sorted into the cells, the
//! neighbourhoods of the hot ones tested), and their pairs within the cut-off join the listed
//! ones. The listed pairs are then looked at only when both capsules are cold, and the bound
//! that chooses them takes the largest displacement of the cold capsules for P (at most
//! `Q / 2`), not the hot ones'. The whole list is searched again only when more than
//! [`HOT_FRACTION`] of the capsules are hot (or `Q < 0`). The pairs found are the same either
//! way (every pair within the cut-off, its geometry from the same routine): cost, not result.
//! In the benchmark's box
//! (tools/bench-contacts.sh, 1000 fibres, counted by callgrind over 20 steps) the searches took
//! 588 million instructions with the whole list searched again whenever `2 P_max > Q`, 444
//! million with the hot capsules searched about; a tenth did better than 0.05, 0.2 and 0.4.
//!
//! # Shares of the cut-off
//!
//! A pair's cut-off need not be the same for every pair: [`PairList::find_each`] gives each
//! capsule a share `c_a` and finds the pairs whose gap is below `c_a + c_b` (the contacts give
//! a fibre that moved little a small share, so that one fast fibre does not widen the search
//! of every pair). The bounds above hold pair by pair with `c_a + c_b` for c: an unlisted pair
//! can be within its cut-off only when `(P_a + c_a) + (P_b + c_b) > L sigma - d_max (1 -
//! sigma)`, so one of its capsules has `P + c` above half of that, and the hot
//! capsules are those. The list is searched at twice the largest share plus the skin, its
//! pairs looked at as above with their own `c_a + c_b`. When a few capsules' shares grow
//! between two looks at the same capsules (a later round of a step's contacts), only their
//! pairs are searched again ([`PairList::widen`]): the others' cut-offs did not change.

use super::capsule::{Capsule, Closest, PairGeometry};
use super::cells::{search, search_about, CapsulePair, Images};
use super::domain::ContactDomain;
use crate::Error;

/// The default skin, in diameters (the smallest of the cloud). In the dense sheared box of
/// tools/bench-contacts.sh (N = 60, segments of 10 d, `g dt = 0.02`) the fibres' rotation
/// moves segment ends by up to about half a diameter a step against the affine shear, so the
/// list holds for a few steps only: the cell list was searched 0.5 times a step with a skin of
/// 1 d, 0.3 with 2 d, 0.25 with 3 d, and the search's cost (the list's pairs checked every step
/// against the searches saved) was lowest at 2 d.
pub const DEFAULT_SKIN: f64 = 2.0;

/// The pairs within a search distance plus a skin, at the time of their search.
#[derive(Clone, Debug, Default)]
pub struct PairList {
    /// Pairs of capsules closer than `distance` at `time`, sorted.
    pairs: Vec<CapsulePair>,
    /// Each pair's gap at the search, m.
    gaps: Vec<f64>,
    /// The capsules at the search.
    built: Vec<Capsule>,
    /// Time of the search, s.
    time: f64,
    /// The distance searched, m.
    distance: f64,
    /// Searches made (the cell list).
    searches: u64,
    /// The geometry of each pair the last [`PairList::find`] gave, in its order.
    geometry: Vec<PairGeometry>,
    /// Scratch of [`PairList::find`]: the pairs within the cut-off and their geometry.
    near: Vec<(CapsulePair, PairGeometry)>,
    /// Each capsule's largest peculiar end displacement since the search, m (`drift`).
    peculiar: Vec<f64>,
    /// Scratch: the capsules searched about, and which they are.
    hot: Vec<usize>,
    is_hot: Vec<bool>,
    /// Searches about the capsules that moved too far (`find`).
    searches_about: u64,
    /// Searches about capsules whose shares grew (`widen`).
    widenings: u64,
    /// Scratch of [`PairList::find`]: its pairs' order ([`pair_order_key`]).
    order: Vec<u128>,
    /// What the last [`PairList::find_each`] saw, for [`PairList::widen`] ([`Looked`]).
    looked: Option<Looked>,
    /// The pairs the last [`PairList::find_each`] found about its hot capsules, with their
    /// geometry: every pair of a hot capsule within the hottest share plus the largest.
    hot_found: Vec<(CapsulePair, PairGeometry)>,
    /// Scratch of [`PairList::widen`]: which capsules' pairs it looks for.
    is_about: Vec<bool>,
    /// Scratch of [`PairList::find_each`]: each capsule's peculiar displacement, share and
    /// whether it is hot ([`LookedAt`]).
    looked_at: Vec<LookedAt>,
}

/// What a look at the list needs of a capsule (`PairList::find_each`).
#[derive(Clone, Copy, Debug, Default)]
struct LookedAt {
    peculiar: f64,
    share: f64,
    hot: bool,
}

/// What a look at the list ([`PairList::find_each`]) saw, for [`PairList::widen`] to go on
/// from: the time and the number of capsules, how far they may have come closer since the
/// search (its peculiar displacements are `PairList::peculiar`), the largest share, the
/// largest share of a hot capsule, and the largest `P + c` of a cold one.
#[derive(Clone, Copy, Debug)]
struct Looked {
    time: f64,
    capsules: usize,
    drift: Drift,
    largest: f64,
    hottest: f64,
    widest_cold: f64,
}

/// The geometry now of a listed pair of capsules whose gap at the search was `g0` and whose
/// peculiar displacements add up to `moved`, when its gap is below `cutoff`: None when it is
/// not, or when the bound (module docs, "Which listed pairs are looked at") or the first test
/// rules it out before the closest points.
#[inline]
fn listed_within(
    (a, b): (&Capsule, &Capsule),
    g0: f64,
    moved: f64,
    (cutoff, drift, (domain, time)): (f64, &Drift, (&ContactDomain, f64)),
) -> Option<PairGeometry> {
    if drift.lowest_gap_moved(g0, moved) >= cutoff + 1e-9 * (cutoff.abs() + g0.abs()) {
        return None;
    }
    // Most listed pairs are further apart than the cut-off by more than the skin's worth: they
    // need no closest points.
    pair_within((a, b), cutoff, (domain, time))
}

/// The geometry now of two capsules (the first lower in the list), when their gap is below
/// `cutoff`: the closest points only for a pair the first test (`could_touch`) leaves.
#[inline]
fn pair_within(
    (a, b): (&Capsule, &Capsule),
    cutoff: f64,
    (domain, time): (&ContactDomain, f64),
) -> Option<PairGeometry> {
    let r = domain.minimum_image(&(b.centre - a.centre), time);
    if !a.boxes_may_touch(b, &r, cutoff) || !a.could_touch(b, &r, cutoff) {
        return None;
    }
    let closest = Closest::of(a, b, r);
    (closest.gap() < cutoff).then(|| closest.geometry())
}

/// The largest of the capsules' shares of the cut-off (`PairList::find_each`), m, or an error
/// naming the first that is not finite and >= 0 (or a list of another length).
fn largest_share(capsules: &[Capsule], shares: &[f64]) -> Result<f64, Error> {
    if shares.len() != capsules.len() {
        return Err(Error::invalid(
            "contact cut-off shares",
            shares.len(),
            &format!("one per capsule, {}", capsules.len()),
        ));
    }
    let mut largest = 0.0f64;
    for &c in shares {
        if !(c.is_finite() && c >= 0.0) {
            return Err(Error::invalid(
                "contact cut-off share",
                c,
                "a finite distance >= 0 m",
            ));
        }
        largest = largest.max(c);
    }
    Ok(largest)
}

/// A pair and a place (each below 2^32: a cloud of 2^32 capsules would not fit in memory) as
/// one integer that sorts as (pair, place).
fn pair_order_key(pair: CapsulePair, place: usize) -> u128 {
    debug_assert!(place < 1 << 32);
    ((pair_key(pair) as u128) << 32) | place as u128
}

/// A pair (each index below 2^32) as one integer that sorts as the pair.
fn pair_key((a, b): CapsulePair) -> u64 {
    debug_assert!(a < 1 << 32 && b < 1 << 32);
    ((a as u64) << 32) | b as u64
}

/// At most this fraction of the capsules are searched about (`PairList::find`, module docs)
/// before the whole list is searched again: 0.1, the best of 0.05, 0.1, 0.2 and 0.4 in the
/// benchmark's box at 1000 fibres (and better than 0.15 at 10 000).
pub const HOT_FRACTION: f64 = 0.1;

/// How far the capsules may have come closer since the list's search (module docs): how much
/// the shear can shorten a separation, the largest diameter and the largest peculiar
/// displacement of an end, m.
#[derive(Clone, Copy, Debug, Default)]
struct Drift {
    /// `1 - sigma`, sigma the smallest factor by which the shear since the search shortens a
    /// separation ([`shear_shortening`]).
    shrink: f64,
    d_max: f64,
    peculiar: f64,
}

impl Drift {
    /// The smallest gap now of a pair whose gap at the search was `gap`.
    fn lowest_gap(&self, gap: f64) -> f64 {
        self.lowest_gap_moved(gap, 2.0 * self.peculiar)
    }

    /// The same for a pair whose two capsules' peculiar displacements add up to `moved`.
    fn lowest_gap_moved(&self, gap: f64, moved: f64) -> f64 {
        gap * (1.0 - self.shrink) - self.d_max * self.shrink - moved
    }
}

/// `1 - sigma` for a simple shear of strain `s = |g| (t - t0)`: sigma, the smallest singular
/// value of `I + s e_x e_y^T`, is `(sqrt(s^2 + 4) - s) / 2`, the least factor by which the
/// shear shortens a separation (about `1 - s / 2`). The bound `1 - s` of any gradient of norm
/// |g| took twice that off the room: in the benchmark's box (1000 fibres, 40 steps after 10,
/// callgrind) the whole searches went from 8 to 7 and the contacts' part of the step from 1804
/// to 1763 million instructions with sigma.
fn shear_shortening(strain: f64) -> f64 {
    let s = strain.abs();
    1.0 - 0.5 * ((s * s + 4.0).sqrt() - s)
}

impl PairList {
    /// An empty list (the first [`PairList::find`] searches).
    pub fn new() -> PairList {
        PairList::default()
    }

    /// How many times the cell list was searched.
    pub fn searches(&self) -> u64 {
        self.searches
    }

    /// Searches the cell list again: the pairs of `capsules` closer than `cutoff + skin` at
    /// `time`.
    pub fn build(
        &mut self,
        capsules: &[Capsule],
        domain: &ContactDomain,
        time: f64,
        cutoff: f64,
        skin: f64,
    ) -> Result<(), Error> {
        let distance = cutoff + skin;
        // About as many pairs as the last search found: no growing by copies.
        let mut found = Vec::with_capacity(self.pairs.len() + self.pairs.len() / 4);
        search(
            capsules,
            domain,
            time,
            distance,
            Images::FromCells,
            |pair, g| found.push((pair_key(pair), g.gap())),
        )?;
        // By pair: the order does not depend on the search's, and a look reads the first
        // capsules of the pairs in their order. Sorted as one integer each (a pair and its gap
        // take 24 bytes, a key and its gap 16: the sort of the pairs themselves took 5 % more
        // of a whole search at 1000 fibres of the benchmark's box).
        found.sort_unstable_by_key(|&(key, _)| key);
        self.pairs.clear();
        self.gaps.clear();
        for (key, gap) in found {
            self.pairs.push(((key >> 32) as usize, key as u32 as usize));
            self.gaps.push(gap);
        }
        self.built.clear();
        self.built.extend_from_slice(capsules);
        self.time = time;
        self.distance = distance;
        self.searches += 1;
        Ok(())
    }

    /// How far `capsules` at `time` may have come closer since the search, or None when they
    /// are not the capsules searched (or earlier).
    fn drift(&mut self, capsules: &[Capsule], domain: &ContactDomain, time: f64) -> Option<Drift> {
        if self.built.len() != capsules.len()
            || self.built.is_empty()
            || time < self.time
            || !self
                .built
                .iter()
                .zip(capsules)
                .all(|(a, b)| a.fiber == b.fiber && a.segment == b.segment)
        {
            return None;
        }
        let tau = time - self.time;
        let g = match domain {
            ContactDomain::Periodic(b) => b.shear_rate,
            ContactDomain::Unbounded => 0.0,
        };
        let mut peculiar = 0.0f64;
        let mut d_max = 0.0f64;
        self.peculiar.clear();
        for (a, b) in self.built.iter().zip(capsules) {
            d_max = d_max.max(2.0 * a.radius.max(b.radius));
            let mut own = 0.0f64;
            for sign in [-1.0, 1.0] {
                let e0 = a.centre + a.half_axis * sign;
                let e = b.centre + b.half_axis * sign;
                let mut p = e - e0;
                p.x -= tau * g * e0.y;
                own = own.max(p.norm());
            }
            self.peculiar.push(own);
            peculiar = peculiar.max(own);
        }
        Some(Drift {
            shrink: shear_shortening(g * tau),
            d_max,
            peculiar,
        })
    }

    /// Whether the list alone holds every pair of `capsules` closer than `cutoff` at `time`
    /// (module docs; a hair of 1e-9 short, as [`PairList::find`]: the list's gaps are its
    /// cells' images', within rounding of brute force's).
    pub fn covers(
        &mut self,
        capsules: &[Capsule],
        domain: &ContactDomain,
        time: f64,
        cutoff: f64,
    ) -> bool {
        let distance = self.distance;
        self.drift(capsules, domain, time).is_some_and(|d| {
            let closest = d.lowest_gap(distance);
            closest.is_finite() && closest - cutoff >= 1e-9 * (cutoff.abs() + distance.abs())
        })
    }

    /// How many times the pairs were searched again about capsules whose shares grew
    /// ([`PairList::widen`]).
    pub fn widenings(&self) -> u64 {
        self.widenings
    }

    /// How many times the capsules that moved too far were searched about.
    pub fn searches_about(&self) -> u64 {
        self.searches_about
    }

    /// The pairs of `capsules` closer than `cutoff` at `time`, sorted, in `out` (cleared
    /// first): from the list when it covers them, else after a search at `cutoff + skin`.
    /// Their geometry at `time` is then [`PairList::geometry`]. [`PairList::find_each`] with
    /// every capsule's share half the cut-off.
    pub fn find(
        &mut self,
        capsules: &[Capsule],
        domain: &ContactDomain,
        time: f64,
        cutoff: f64,
        skin: f64,
        out: &mut Vec<CapsulePair>,
    ) -> Result<(), Error> {
        let shares = vec![0.5 * cutoff; capsules.len()];
        self.find_each(capsules, domain, time, &shares, skin, out)
    }

    /// The pairs (a, b) of `capsules` whose gap at `time` is below `shares[a] + shares[b]`
    /// (each capsule's share of the pair's cut-off, m), sorted, in `out` (cleared first): from
    /// the list where it covers them (module docs, "Shares of the cut-off"), else after a
    /// search at twice the largest share plus `skin`. Their geometry at `time` is then
    /// [`PairList::geometry`].
    pub fn find_each(
        &mut self,
        capsules: &[Capsule],
        domain: &ContactDomain,
        time: f64,
        shares: &[f64],
        skin: f64,
        out: &mut Vec<CapsulePair>,
    ) -> Result<(), Error> {
        let largest = largest_share(capsules, shares)?;
        // The capsules whose peculiar displacement and share add up to more than half of what
        // an unlisted pair's two may before it could be within its cut-off: every such pair
        // has one of them (module docs, "Searching about the capsules that moved too far").
        self.hot.clear();
        let held = self.drift(capsules, domain, time).filter(|d| {
            // What two capsules' displacements and shares may add up to (module docs).
            let room = d.lowest_gap_moved(self.distance, 0.0);
            if !room.is_finite() {
                return false;
            }
            let half = 0.5 * room * (1.0 - 1e-9);
            let peculiar = &self.peculiar;
            self.hot
                .extend((0..capsules.len()).filter(|&i| peculiar[i] + shares[i] > half));
            self.hot.len() as f64 <= HOT_FRACTION * capsules.len() as f64
        });
        let mut drift = match held {
            Some(d) => d,
            None => {
                self.hot.clear();
                self.build(capsules, domain, time, 2.0 * largest, skin)?;
                self.peculiar.clear();
                self.peculiar.resize(capsules.len(), 0.0);
                Drift::default()
            }
        };
        self.is_hot.clear();
        self.is_hot.resize(capsules.len(), false);
        for &h in &self.hot {
            self.is_hot[h] = true;
        }
        // Every pair with a hot capsule is found by the search about it (below): the listed
        // pairs need looking at only when both capsules are cold, which bounds what they may
        // have come closer by with the cold capsules' largest displacement, not the hot ones'.
        let (mut cold_moved, mut widest_cold) = (0.0f64, 0.0f64);
        for ((&hot, &moved), &share) in self.is_hot.iter().zip(&self.peculiar).zip(shares) {
            if !hot {
                cold_moved = cold_moved.max(moved);
                widest_cold = widest_cold.max(moved + share);
            }
        }
        let hottest = self.hot.iter().map(|&h| shares[h]).fold(0.0, f64::max);
        self.looked = Some(Looked {
            time,
            capsules: capsules.len(),
            drift,
            largest,
            hottest,
            widest_cold,
        });
        if !self.hot.is_empty() {
            drift.peculiar = cold_moved;
        }
        // The listed pairs that may be within their cut-off: those whose gap at the search,
        // less what they may have come closer since, is below twice the largest share (a hair
        // wide: the exact test follows); first by the largest displacement (from the gaps
        // alone, read in order: early in the list's life most pairs stop there), then by the
        // pair's own displacements and shares.
        let widest = 2.0 * largest;
        // What the look needs of each capsule side by side: one read of a pair's second
        // capsule (all over memory in a large box) instead of three.
        self.looked_at.clear();
        self.looked_at
            .extend(self.peculiar.iter().zip(shares).zip(&self.is_hot).map(
                |((&peculiar, &share), &hot)| LookedAt {
                    peculiar,
                    share,
                    hot,
                },
            ));
        self.near.clear();
        for (&(a, b), &g0) in self.pairs.iter().zip(&self.gaps) {
            if drift.lowest_gap(g0) >= widest + 1e-9 * (widest.abs() + g0.abs()) {
                continue;
            }
            let (own_a, own_b) = (self.looked_at[a], self.looked_at[b]);
            if own_a.hot || own_b.hot {
                continue;
            }
            let moved = own_a.peculiar + own_b.peculiar;
            let within = (own_a.share + own_b.share, &drift, (domain, time));
            if let Some(g) = listed_within((&capsules[a], &capsules[b]), g0, moved, within) {
                self.near.push(((a, b), g));
            }
        }
        // Those in pair order already, the list's.
        let listed = self.near.len();
        self.hot_found.clear();
        if !self.hot.is_empty() {
            let (near, hot_found) = (&mut self.near, &mut self.hot_found);
            search_about(
                capsules,
                domain,
                time,
                hottest + largest,
                (&self.hot, &self.is_hot),
                |(a, b), g| {
                    let g = g.geometry();
                    hot_found.push(((a, b), g));
                    if g.gap < shares[a] + shares[b] {
                        near.push(((a, b), g));
                    }
                },
            )?;
            self.searches_about += 1;
        }
        self.collect(listed, out);
        Ok(())
    }

    /// After the shares of the capsules `about` (ascending) grew: the pairs in `out` and
    /// [`PairList::geometry`], as the last [`PairList::find_each`] (or `widen`) with the
    /// same capsules at the same `time` left them, become those of the new `shares`. The pairs
    /// without a capsule of `about` are kept as they were (their cut-offs did not change);
    /// those with one are searched afresh about them.
    pub fn widen(
        &mut self,
        capsules: &[Capsule],
        domain: &ContactDomain,
        time: f64,
        shares: &[f64],
        about: &[usize],
        out: &mut Vec<CapsulePair>,
    ) -> Result<(), Error> {
        let largest = largest_share(capsules, shares)?;
        if about.is_empty() {
            return Ok(());
        }
        if out.len() != self.geometry.len() || about.iter().any(|&h| h >= capsules.len()) {
            return Err(Error::invalid(
                "contact pairs to widen",
                out.len(),
                "the pairs of the last search of the same capsules",
            ));
        }
        self.is_about.clear();
        self.is_about.resize(capsules.len(), false);
        for &h in about {
            self.is_about[h] = true;
        }
        self.near.clear();
        for (&(a, b), &g) in out.iter().zip(&self.geometry) {
            if !self.is_about[a] && !self.is_about[b] {
                self.near.push(((a, b), g));
            }
        }
        let kept = self.near.len();
        // Where a capsule of `about` finds its pairs without a search (module docs, "Shares of
        // the cut-off"): a cold one with a cold partner in the list, while its displacement
        // and share with the largest of a cold capsule stay within what an unlisted pair's two
        // may add up to; with a hot partner among the pairs found about the hot capsules,
        // while its share is at most the largest then. A hot one finds all its pairs there
        // while its share is at most the hottest then. The others (or all, when the last look
        // was not at these capsules) are searched about in the cells.
        let mut searched = Vec::new();
        let looked = self
            .looked
            .filter(|l| l.time == time && l.capsules == capsules.len());
        match looked {
            Some(l) => {
                let room = l.drift.lowest_gap_moved(self.distance, 0.0) * (1.0 - 1e-9);
                // A cold capsule whose share outgrew the largest then has its pairs with the
                // hot capsules tested one by one (a few capsules against the hot ones, where a
                // search in the cells sorts every capsule).
                let mut against_hot = Vec::new();
                for &h in about {
                    let covered = if self.is_hot[h] {
                        shares[h] <= l.hottest
                    } else if self.peculiar[h] + shares[h] + l.widest_cold <= room {
                        if shares[h] > l.largest {
                            against_hot.push(h);
                        }
                        true
                    } else {
                        false
                    };
                    if !covered {
                        searched.push(h);
                    }
                }
                for &h in &against_hot {
                    for &j in &self.hot {
                        let (a, b) = (h.min(j), h.max(j));
                        let pair = (&capsules[a], &capsules[b]);
                        if pair.0.excluded(pair.1) {
                            continue;
                        }
                        if let Some(g) = pair_within(pair, shares[a] + shares[b], (domain, time)) {
                            self.near.push(((a, b), g));
                        }
                    }
                }
                // Nothing to look at when every capsule is searched about.
                let look = searched.len() < about.len();
                let pairs = if look { &self.pairs[..] } else { &[] };
                for (k, &(a, b)) in pairs.iter().enumerate() {
                    if !(self.is_about[a] || self.is_about[b]) || self.is_hot[a] || self.is_hot[b] {
                        continue;
                    }
                    let moved = self.peculiar[a] + self.peculiar[b];
                    let within = (shares[a] + shares[b], &l.drift, (domain, time));
                    let pair = (&capsules[a], &capsules[b]);
                    if let Some(g) = listed_within(pair, self.gaps[k], moved, within) {
                        self.near.push(((a, b), g));
                    }
                }
                let hot_found = if look { &self.hot_found[..] } else { &[] };
                for &((a, b), g) in hot_found {
                    if (self.is_about[a] || self.is_about[b]) && g.gap < shares[a] + shares[b] {
                        self.near.push(((a, b), g));
                    }
                }
            }
            None => searched.extend_from_slice(about),
        }
        if !searched.is_empty() {
            // Their pairs from the search alone.
            self.is_about.fill(false);
            for &h in &searched {
                self.is_about[h] = true;
            }
            let is_about = &self.is_about;
            let mut k = kept;
            for j in kept..self.near.len() {
                let ((a, b), _) = self.near[j];
                if !is_about[a] && !is_about[b] {
                    self.near.swap(k, j);
                    k += 1;
                }
            }
            self.near.truncate(k);
            let widest = searched.iter().map(|&h| shares[h]).fold(0.0, f64::max);
            let near = &mut self.near;
            search_about(
                capsules,
                domain,
                time,
                widest + largest,
                (&searched, &self.is_about),
                |(a, b), g| {
                    if g.gap() < shares[a] + shares[b] {
                        near.push(((a, b), g.geometry()));
                    }
                },
            )?;
        }
        // The looks' hot capsules and what a widening may take from them are those of the
        // shares before: a second widening searches about every capsule.
        self.looked = None;
        self.widenings += 1;
        self.collect(kept, out);
        Ok(())
    }

    /// The pairs found (`near`) in pair order into `out` (cleared first) and their geometry,
    /// the first `kept` of them in pair order already and none of the others among them (0:
    /// none): the others sorted by one integer each (pair and place), so that the geometry is
    /// not moved about in the sort (at 1000 fibres of the benchmark sorting the pairs with it
    /// was 4 % of the contacts' step), then the two merged. A pair both listed and found about
    /// a capsule is the same pair with the same geometry.
    fn collect(&mut self, kept: usize, out: &mut Vec<CapsulePair>) {
        self.order.clear();
        self.order.extend(
            self.near[kept..]
                .iter()
                .enumerate()
                .map(|(k, &((a, b), _))| pair_order_key((a, b), kept + k)),
        );
        self.order.sort_unstable();
        out.clear();
        self.geometry.clear();
        let (mut i, mut j) = (0, 0);
        while i < kept || j < self.order.len() {
            // The place in `near` of the next of the others.
            let next = self
                .order
                .get(j)
                .map(|&key| (key & u128::from(u32::MAX)) as usize);
            let (pair, g) = match next {
                Some(at) if i == kept || self.near[at].0 <= self.near[i].0 => {
                    j += 1;
                    self.near[at]
                }
                _ => {
                    i += 1;
                    self.near[i - 1]
                }
            };
            if out.last() != Some(&pair) {
                out.push(pair);
                self.geometry.push(g);
            }
        }
    }

    /// The geometry of the pairs the last [`PairList::find`] gave, in its order.
    pub fn geometry(&self) -> &[PairGeometry] {
        &self.geometry
    }
}

#[cfg(test)]
mod tests {
    use super::{pair_key, pair_order_key, shear_shortening};
    use crate::Vec3;

    /// The keys sort as the pairs (and places) they stand for.
    #[test]
    fn order_keys_sort_as_their_parts() {
        let mut keyed = vec![(7, 2), (1, 9), (7, 1), (0, 1 << 31), (1, 8)];
        keyed.sort_unstable_by_key(|&p| pair_key(p));
        assert_eq!(keyed, vec![(0, 1 << 31), (1, 8), (1, 9), (7, 1), (7, 2)]);
        let mut pairs = vec![((3, 9), 0), ((1, 2), 5), ((3, 4), 1), ((1, 2), 2)];
        pairs.sort_unstable_by_key(|&(p, k)| pair_order_key(p, k));
        assert_eq!(
            pairs,
            vec![((1, 2), 2), ((1, 2), 5), ((3, 4), 1), ((3, 9), 0)]
        );
    }

    /// No separation shortens by more than `1 - sigma` under a simple shear of strain s, and
    /// the directions in the x-y plane come within 1e-7 of it (the grid's step): over
    /// strains from 0 to 0.5 of either sign, 20 000 directions each (every 1/10 000 turn in
    /// the plane, the rest at random in space).
    #[test]
    fn shear_shortening_is_the_least_stretch() {
        let mut seed = 7u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        for k in -10..=10 {
            let s = 0.05 * k as f64;
            let sigma = 1.0 - shear_shortening(s);
            let stretched = |r: Vec3| Vec3::new(r.x + s * r.y, r.y, r.z).norm() / r.norm();
            let mut least = f64::INFINITY;
            for i in 0..10_000 {
                let t = std::f64::consts::TAU * i as f64 / 10_000.0;
                least = least.min(stretched(Vec3::new(t.cos(), t.sin(), 0.0)));
            }
            assert!(
                (least - sigma).abs() < 1e-7,
                "s = {s}: {least} against {sigma}"
            );
            for _ in 0..10_000 {
                let r = Vec3::new(next(), next(), next());
                if r.norm() > 1e-3 {
                    least = least.min(stretched(r));
                }
            }
            assert!(least >= sigma - 1e-12, "s = {s}: {least} below {sigma}");
        }
    }
}
