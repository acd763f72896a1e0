//! The constraint model: contact forces that keep every gap >= 0 at the end of a step, solved
//! with the fibres' own implicit step.
//!
//! # The problem
//!
//! A contact k joins segment a (of fibre A) and segment b (of fibre B, or of A itself) at their
//! closest points at the start of the step: the gap `g_k`, the unit normal `n_k` from a to b,
//! the points' offsets along the axes. It carries a normal force `f_k >= 0` (on b along +n, on
//! a along -n) and a friction force `t_k` normal to n_k, `|t_k| <= mu f_k`; each is a load at
//! the segment's centre and a torque about it (`offset z x force`), constant over the step and
//! added to the loads the caller set. The fibre step is linear in its loads (the implicit
//! system's right-hand side is; the mobilities do not depend on them): the end-of-step
//! displacement of the contact points is `dx = dx0 + M F`, M the fibres' mobility over the step
//! (symmetric positive definite, block-diagonal by fibre). The conditions, per contact:
//!
//! - Signorini: `g_k + n_k.(dx_b - dx_a) >= target_k`, `f_k >= 0`, one of them at its bound;
//! - Coulomb: the tangential relative displacement `u_k` zero while `|t_k| < mu f_k` (stick),
//!   else `t_k = -mu f_k u_k / |u_k|` (slide);
//!
//! with `target_k = 0` for a pair that does not overlap and `target_k = g_k / 2` for one that
//! does (an overlap at the start, from a random placement, halves every step: pushed apart
//! within a few steps without an impulse). This is the velocity-level (linearised) contact
//! problem of Anitescu & Potra and of Yan, Zhang & Shelley (2019): the normals and the contact
//! points are those of the start of the step.
//!
//! # The solve
//!
//! A projected gradient iteration with Barzilai-Borwein steps (BBPGD, as Yan et al.): the
//! residual `(g + n.dx - target, u)` at the forces `F` is the gradient; `F <- proj(F - alpha r)`
//! projects onto `f >= 0` and the friction disc. Every pass evaluates the residual by stepping
//! again the fibres whose loads changed: each fibre's O(N) block solve with the new loads (no
//! matrix is ever formed), from the state saved at the start of the step. The iteration stops
//! when no gap is below `target - tol`, every contact carrying force is at its target within
//! tol, every sticking contact slips less than tol and every sliding one slides against its
//! friction force within tol (tol = `Contacts::tolerance` times the smallest diameter).
//! The forces of the step before start the iteration (warm start), by pair. The gaps'
//! second-order error is corrected by re-anchoring (at most `MAX_GAP_CORRECTIONS` times);
//! a contact still below its bound by more than `DEEP_GAP_TOLERANCES` tolerances at the end
//! is reported (`Solved::too_deep`), and the step is then taken in halves
//! (`Cloud::constraint_step`, `contacts/mod.rs`) or refused.
//!
//! # Static and kinetic friction
//!
//! A contact that stuck at the end of the step before (or is new) has the bound `mu_s f`; if
//! the solve finds it slipping at that bound, it breaks loose and the step is solved again with
//! `mu_k f` for it. A sliding contact keeps `mu_k f` until a step ends with it inside its disc
//! (stuck). What this approximates: Coulomb's law with the friction force constant over the step
//! and the sliding direction that of the whole step (the maximal dissipation of the step), the
//! switch from static to kinetic at step resolution.
//!
//! # No tunnelling
//!
//! The pairs are searched after the free step (no contact forces). A segment's end moves by the
//! flow at its start (`u dt` at the centre, `L a dt` for the half axis a) plus a non-affine
//! part; two points r apart (r at most twice the largest reach plus the cut-off), one on fibre
//! A and one on fibre B, approach by at most the two fibres' largest non-affine end
//! displacements `D_A + D_B` plus `|L| dt r`. A pair's cut-off is
//! `c_AB = (D_A + D_B + 2 |L| dt reach + margin) / (1 - |L| dt)` (margin a quarter diameter;
//! |L|, the reach and the margin the larger of the two fibres'), so no pair beyond it can close
//! its gap in the step; after the solve the D are measured again, and a pair left out that is
//! within its cut-off with them is solved again (`Cloud::solve_contact_constraints`, "Local
//! rounds"). A fast fibre does not widen the cut-off of pairs it is not in. Every point of a
//! segment moves at most as
//! far as one of its ends (to first order in the rotation), so this holds however thin the
//! fibres. The bound on the flow's part assumes a linear flow between the two points (the
//! runner's flows are linear); |L| dt must stay below 0.5.

use super::capsule::{Capsule, Closest, PairGeometry};
use super::delassus::Delassus;
use super::ContactMemory;
use crate::cloud::Cloud;
use crate::step::clock::{advance_fiber, FiberClock};
use crate::step::workspace::StepContext;
use crate::{Error, FlowField, SegmentLoad, SegmentRef, Vec3};
use rustc_hash::FxHashMap;

/// What the solve of a component's pair list shares: the step, the flow, the capsules at the
/// start, the caller's loads, the tolerance.
type Setting<'a> = (
    f64,
    &'a dyn FlowField,
    &'a [Capsule],
    &'a [Vec<SegmentLoad>],
    f64,
);

/// What decides a component's cut-off (`Cloud::solve_contact_constraints`), over its fibres:
/// the largest non-affine end displacement, flow gradient, reach and diameter.
#[derive(Clone, Copy, Debug, Default)]
struct Reach {
    moved: f64,
    rate: f64,
    reach: f64,
    diameter: f64,
}

impl Reach {
    fn join(&self, other: &Reach) -> Reach {
        Reach {
            moved: self.moved.max(other.moved),
            rate: self.rate.max(other.rate),
            reach: self.reach.max(other.reach),
            diameter: self.diameter.max(other.diameter),
        }
    }

    /// This fibre's share of the cut-offs its pairs are looked for at (`PairList::find_each`),
    /// `all` the cloud's reach: `(D + 3 m / 4 + s R) / (1 - s)`, D its non-affine
    /// displacement, m, s and R the cloud's largest margin, strain and reach. Two fibres'
    /// shares add up to at least their pair's cut-off (`pair_cutoff`: the pair's strain, reach
    /// and margin at most the cloud's) and a quarter margin each beyond it, so that the check
    /// after a solve finds its pairs among them unless a fibre moved further than that
    /// (`share_needed`). The look-ahead trades the pairs looked at against the fibres searched
    /// again: in the benchmark's box (tools/bench-contacts.sh, callgrind, the contacts' step)
    /// none, a quarter and half a margin took 1177, 1187 and 1207 million instructions at 1000
    /// fibres (10 steps after 10), 5988, 5872 and 5997 at 10 000 (5 after 5). The shares
    /// decide what is looked at, not what is found: that is every pair below its own cut-off.
    fn share(&self, all: &Reach, dt: f64) -> f64 {
        let strain = all.rate * dt;
        (self.moved + 0.75 * all.margin() + strain * all.reach) / (1.0 - strain)
    }

    /// The share the check after a solve needs of a fibre whose displacement is now
    /// `moved_now` (D'): `(D' + s R) / (1 - s)`, so that two such add up to at least the
    /// pair's cut-off with the displacements after the solve (no margin). A fibre's share from
    /// its D covers it while `D' <= D + 3 m / 4`.
    fn share_needed(moved_now: f64, all: &Reach, dt: f64) -> f64 {
        let strain = all.rate * dt;
        (moved_now + strain * all.reach) / (1.0 - strain)
    }

    /// The cut-off of a pair of a fibre of `a` and one of `b`: the two non-affine
    /// displacements (not twice the larger), the rest of the two joined.
    fn pair_cutoff(a: &Reach, b: &Reach, dt: f64) -> f64 {
        let both = a.join(b);
        let strain = both.rate * dt;
        (a.moved + b.moved + 2.0 * strain * both.reach + both.margin()) / (1.0 - strain)
    }

    /// The cut-offs' margin: a quarter of the largest diameter, m.
    fn margin(&self) -> f64 {
        0.25 * self.diameter
    }
}

/// A component solved in the step: its fibres (in the contacts' order), its contacts and
/// forces, its smallest diameter and tolerance.
struct Part {
    fibres: Vec<usize>,
    solved: Solved,
    /// Each contact's gap at the end of the step when the gap corrections found them all
    /// within their bounds (None: not looked at after the last solve).
    end_gaps: Option<Vec<f64>>,
    d_min: f64,
    tol: f64,
    /// The round it was solved in.
    round: usize,
}

/// The fibres (`sequence`, in the contacts' order; `own` what decides each one's cut-off)
/// split into the components that the listed pairs (`pairs`, their `geometry` at the start)
/// whose gap is below their own cut-off (`Reach::pair_cutoff`) join, in chains. Each fibre's
/// component, and the components' fibres (in order of their first fibre).
fn components(
    pairs: &[super::CapsulePair],
    geometry: &[PairGeometry],
    start: &[Capsule],
    sequence: &[usize],
    own: &[Reach],
    dt: f64,
) -> (Vec<usize>, Vec<Vec<usize>>) {
    fn root(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    let n = own.len();
    let mut parent: Vec<usize> = (0..n).collect();
    for (&(a, b), g) in pairs.iter().zip(geometry) {
        let (fa, fb) = (start[a].fiber, start[b].fiber);
        let ra = root(&mut parent, fa);
        let rb = root(&mut parent, fb);
        if ra != rb && g.gap < Reach::pair_cutoff(&own[fa], &own[fb], dt) {
            parent[ra.max(rb)] = ra.min(rb);
        }
    }
    let mut component_of = vec![usize::MAX; n];
    let mut of_root = vec![usize::MAX; n];
    let mut members: Vec<Vec<usize>> = Vec::new();
    for &f in sequence {
        let r = root(&mut parent, f);
        if of_root[r] == usize::MAX {
            of_root[r] = members.len();
            members.push(Vec::new());
        }
        members[of_root[r]].push(f);
        component_of[f] = of_root[r];
    }
    (component_of, members)
}

/// The contacts of a component: of its listed pairs (`listed`, indices into `pairs` and their
/// `geometry` at the start), those below their own cut-off (`Reach::pair_cutoff` with `own`),
/// one for each point of the pair (`contact_points`), in the list's order, with the forces of
/// the step before (`memory`, by pair and point; the friction projected onto the new tangent
/// plane) and whether they slid.
fn component_contacts(
    listed: &[usize],
    (pairs, geometry): (&[super::CapsulePair], &[PairGeometry]),
    (start, own, dt): (&[Capsule], &[Reach], f64),
    (domain, memory): (&super::ContactDomain, &ContactMemory),
    points: &mut Vec<(u8, PairGeometry)>,
) -> Solved {
    let mut solved = Solved::default();
    solved.contacts.reserve(listed.len());
    solved.normal.reserve(listed.len());
    solved.friction.reserve(listed.len());
    for &k in listed {
        let ((a, b), g) = (pairs[k], geometry[k]);
        let cutoff = Reach::pair_cutoff(&own[start[a].fiber], &own[start[b].fiber], dt);
        if g.gap >= cutoff {
            continue;
        }
        contact_points(&start[a], &start[b], g, cutoff, points);
        for &(point, g) in points.iter() {
            let key = (super::pair_key(&start[a], &start[b]), point);
            let old = memory.get(&key);
            solved.contacts.push(Contact {
                a,
                b,
                fibres: (start[a].fiber, start[b].fiber),
                normal: g.normal,
                offset_a: g.offset_first,
                offset_b: g.offset_second,
                gap: g.gap,
                target: g.gap.min(0.0) * 0.5,
                image_velocity: domain.image_velocity(&(start[b].centre - start[a].centre)),
                point,
                sliding: old.is_some_and(|m| m.sliding),
            });
            let (f0, t0) = old.map_or((0.0, Vec3::zeros()), |m| (m.normal, m.friction));
            solved.normal.push(f0);
            solved.friction.push(t0 - g.normal * t0.dot(&g.normal));
        }
    }
    solved
}

/// Carries into `solved` (a component's contacts and the forces they start from) what the
/// parts of the step's earlier rounds left (`part_of` each fibre's last part): a contact one of
/// them solved keeps its state (forces, corrected gap, sliding), which its fibres hold; a
/// contact none solved starts without force (its fibres hold none). Each contact's gap at its
/// last look (NaN: not looked at, or a part whose gap corrections ran out).
///
/// A contact solved before is in the last part of its first fibre (the cut-offs only grow
/// within a step, so a later part holds every contact of the earlier ones among its fibres),
/// and every part lists its contacts in the order of their capsules and point, as `solved`
/// does: one cursor per part finds them, no table.
fn carry_earlier_rounds(solved: &mut Solved, parts: &[Part], part_of: &[usize]) -> Vec<f64> {
    let key = |c: &Contact| (c.a, c.b, c.point);
    let mut cursor: FxHashMap<usize, usize> = FxHashMap::default();
    let mut gaps = vec![f64::NAN; solved.contacts.len()];
    for (k, c) in solved.contacts.iter_mut().enumerate() {
        let q = part_of[c.fibres.0];
        if q == usize::MAX {
            solved.normal[k] = 0.0;
            solved.friction[k] = Vec3::zeros();
            continue;
        }
        let old = &parts[q];
        let at = cursor.entry(q).or_insert(0);
        while *at < old.solved.contacts.len() && key(&old.solved.contacts[*at]) < key(c) {
            *at += 1;
        }
        if *at < old.solved.contacts.len() && key(&old.solved.contacts[*at]) == key(c) {
            let j = *at;
            *c = old.solved.contacts[j];
            solved.normal[k] = old.solved.normal[j];
            solved.friction[k] = old.solved.friction[j];
            if let Some(g) = &old.end_gaps {
                gaps[k] = g[j];
            }
        } else {
            solved.normal[k] = 0.0;
            solved.friction[k] = Vec3::zeros();
        }
    }
    gaps
}

/// One contact of the step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Contact {
    pub a: usize,
    pub b: usize,
    /// The fibres of capsules a and b (kept here: the capsules are read all over memory).
    pub fibres: (usize, usize),
    pub normal: Vec3,
    pub offset_a: f64,
    pub offset_b: f64,
    pub gap: f64,
    pub target: f64,
    /// How fast the minimum image of b moves against b's raw position (Lees-Edwards), m/s.
    pub image_velocity: Vec3,
    /// Which point of the pair: 0 the closest points, 1 and 2 the ends of a nearly parallel
    /// pair's overlap.
    pub point: u8,
    /// The friction bound is the kinetic one.
    pub sliding: bool,
}

/// What the solve of a step found.
#[derive(Clone, Debug, Default)]
pub(crate) struct Solved {
    pub contacts: Vec<Contact>,
    pub normal: Vec<f64>,
    pub friction: Vec<Vec3>,
    pub passes: u32,
    /// Solves of a pair list (gap corrections and repeats included) of the components of the
    /// fibre whose components took most.
    pub solves: u32,
    /// The components with contacts the step ended with, and the fibres of the largest.
    pub components: u32,
    pub largest_component: u32,
    /// Wall-clock time of the searches, s.
    pub search_seconds: f64,
    /// The contact furthest below its target at the end of the step, when it is more than
    /// [`DEEP_GAP_TOLERANCES`] tolerances below: the step is too long to be taken whole.
    pub too_deep: Option<TooDeep>,
}

/// A contact that ends its step too far below its target (`Solved::too_deep`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TooDeep {
    /// (fibre, segment) of the pair's two segments.
    pub a: (usize, usize),
    pub b: (usize, usize),
    /// Its gap at the start and at the end of the step and the bound it is below, m (its
    /// target, or for an overlap the gap corrections leave out its gap at the start).
    pub start_gap: f64,
    pub gap: f64,
    pub bound: f64,
    /// How far below its target it may end, m.
    pub allowed: f64,
}

impl Contact {
    /// The Coulomb coefficient that bounds this contact's friction: the kinetic one while it
    /// slides, else the static one.
    fn friction_coefficient(&self, settings: &crate::Contacts) -> f64 {
        if self.sliding {
            settings.kinetic_friction
        } else {
            settings.static_friction
        }
    }

    /// A normal force `f` and friction `t` projected onto this contact's cone: `f >= 0`, the
    /// friction tangential and within the Coulomb bound.
    pub(crate) fn project(&self, f: f64, t: Vec3, settings: &crate::Contacts) -> (f64, Vec3) {
        let f = f.max(0.0);
        let t = t - self.normal * t.dot(&self.normal);
        let r = self.friction_coefficient(settings) * f;
        let m = t.norm();
        (f, if m > r { t * (r / m) } else { t })
    }
}

impl Solved {
    /// A projected-gradient step of length `alpha` for contact `k` against its residual.
    pub(crate) fn descend(
        &mut self,
        k: usize,
        alpha: f64,
        (rn, u): (f64, Vec3),
        settings: &crate::Contacts,
    ) {
        let (f, t) = self.contacts[k].project(
            self.normal[k] - alpha * rn,
            self.friction[k] - u * alpha,
            settings,
        );
        self.normal[k] = f;
        self.friction[k] = t;
    }

    /// Whether contact `k` meets the complementarity conditions within `tol` (module docs):
    /// no overlap, and a gap only where the normal force is spent (to `alpha tol`); friction
    /// that stops the slip inside its cone, or opposes it on the cone's rim.
    pub(crate) fn converged_at(
        &self,
        k: usize,
        (rn, u): (f64, Vec3),
        alpha: f64,
        tol: f64,
        settings: &crate::Contacts,
    ) -> bool {
        let f = self.normal[k];
        let normal_ok = rn >= -tol && (rn <= tol || f <= alpha * tol);
        let t = self.friction[k];
        let r = self.contacts[k].friction_coefficient(settings) * f;
        let friction_ok = if r <= 0.0 {
            true
        } else if t.norm() < r * (1.0 - 1e-9) {
            u.norm() <= tol
        } else {
            (u + t * (u.norm() / t.norm())).norm() <= tol
        };
        normal_ok && friction_ok
    }

    /// The sticking contacts of `group` whose friction is at its static bound while they still
    /// slip (beyond `tol`) break loose; when one does, the forces of `group` are projected onto
    /// their cones again. Whether one did.
    pub(crate) fn break_loose(
        &mut self,
        group: &[usize],
        residual: &[(f64, Vec3)],
        tol: f64,
        settings: &crate::Contacts,
    ) -> bool {
        let mut broke = false;
        for &k in group {
            let r = settings.static_friction * self.normal[k];
            let c = &mut self.contacts[k];
            if !c.sliding
                && r > 0.0
                && self.friction[k].norm() >= r * (1.0 - 1e-9)
                && residual[k].1.norm() > tol
            {
                c.sliding = true;
                broke = true;
            }
        }
        if broke {
            for &k in group {
                let (f, t) = self.contacts[k].project(self.normal[k], self.friction[k], settings);
                self.normal[k] = f;
                self.friction[k] = t;
            }
        }
        broke
    }
}

/// The displacement of the point at `offset` along the axis of capsule `c0` -> `c`.
pub(crate) fn point_displacement(c0: &Capsule, c: &Capsule, offset: f64) -> Vec3 {
    let l0 = c0.half_axis.norm();
    let l = c.half_axis.norm();
    c.centre + c.half_axis * (offset / l) - c0.centre - c0.half_axis * (offset / l0)
}

/// Below this sine of the angle between them a pair also has constraints at the two ends of
/// its overlap: the closest points of nearly parallel segments jump along them as they tilt,
/// and a single constraint at the middle lets an end dip in by (l/2) times the tilt. 0.2:
/// about 11 degrees.
const PARALLEL_PAIR_SINE: f64 = 0.2;

/// Re-linearisations of a step's contacts about its end (`solve_contact_constraints`).
const MAX_GAP_CORRECTIONS: usize = 6;

/// The gap corrections leave out the pairs whose target is below minus this many diameters
/// (the smallest): those that overlapped by more than a tenth of a diameter at the start.
const DEEPEST_CORRECTED_TARGET: f64 = 0.05;

/// A step whose contact ends below its bound by more than this many tolerances is not taken
/// whole (`Solved::too_deep`); the bound is the target, for a pair the gap corrections leave
/// out (an overlap deeper than a tenth of a diameter at the start) its gap at the start. 10:
/// at the default tolerance (1e-4 d) the bound of -1e-3 d on the smallest gap. A step
/// the gap corrections finish ends within one tolerance; what they left when they ran out on
/// the tests' steps was at most 2e-4 d (the dense box, the capstan), so the bound sits five
/// times above that. The deep overlaps of a random start miss their halving by up to 0.07 d
/// (their closest points and normals are ill-defined, `overlaps_at_the_start_are_pushed_apart`)
/// and a shorter step does not help them: they only have to get no deeper.
pub(crate) const DEEP_GAP_TOLERANCES: f64 = 10.0;

/// The linearised gap of contact `c` at the end of the step.
fn linear_gap(c: &Contact, start: &[Capsule], now: &[Capsule], dt: f64) -> f64 {
    let da = point_displacement(&start[c.a], &now[c.a], c.offset_a);
    let db = point_displacement(&start[c.b], &now[c.b], c.offset_b);
    c.gap + (db - da + c.image_velocity * dt).dot(&c.normal)
}

/// The gap contact `c` really has at the end of the step: the pair's for its closest points,
/// for an overlap end the distance of that point of a to b's axis.
fn actual_gap(c: &Contact, now: &[Capsule], domain: &super::ContactDomain, time: f64) -> f64 {
    let (a, b) = (&now[c.a], &now[c.b]);
    let r = domain.minimum_image(&(b.centre - a.centre), time);
    if c.point == 0 {
        // The gap alone: `pair_geometry(a, b, domain, time).gap`, bit for bit.
        return Closest::of(a, b, r).gap();
    }
    let p = a.half_axis * (c.offset_a / a.half_axis.norm());
    let lb = b.half_axis.norm();
    let zb = b.half_axis / lb;
    let t = (p - r).dot(&zb).clamp(-lb, lb);
    (r + zb * t - p).norm() - a.radius - b.radius
}

/// The contact furthest below its bound at the end of the step (`now`; `end_gaps` the
/// contacts' gaps there when known), if it is below by more than [`DEEP_GAP_TOLERANCES`] times
/// `tol`. The bound is its target (0, or half its gap for a pair that overlapped at the start),
/// or for a pair overlapping by more than a tenth of a diameter at the start (`d_min` the
/// smallest diameter), which the gap corrections leave out, its gap at the start: it must get
/// no deeper.
fn too_deep(
    (contacts, end_gaps): (&[Contact], Option<&[f64]>),
    start: &[Capsule],
    now: &[Capsule],
    domain: &super::ContactDomain,
    (time, dt): (f64, f64),
    tol: f64,
    d_min: f64,
) -> Option<TooDeep> {
    let allowed = DEEP_GAP_TOLERANCES * tol;
    let mut worst: Option<TooDeep> = None;
    for (k, c) in contacts.iter().enumerate() {
        let gap = end_gaps.map_or_else(|| actual_gap(c, now, domain, time + dt), |g| g[k]);
        if gap >= c.target - allowed {
            continue;
        }
        let start_gap = actual_gap(c, start, domain, time);
        let bound = if c.target > -DEEPEST_CORRECTED_TARGET * d_min {
            c.target
        } else {
            start_gap
        };
        if gap < bound - allowed && worst.is_none_or(|w| gap - bound < w.gap - w.bound) {
            worst = Some(TooDeep {
                a: (start[c.a].fiber, start[c.a].segment),
                b: (start[c.b].fiber, start[c.b].segment),
                start_gap,
                gap,
                bound,
                allowed,
            });
        }
    }
    worst
}

/// The constrained points of a pair (`g` its geometry), into `points` (cleared first): its
/// closest points, and for a nearly parallel pair the two ends of its overlap (on the first
/// segment, with the nearest points of the second) when their gaps are within the cut-off.
fn contact_points(
    a: &Capsule,
    b: &Capsule,
    g: PairGeometry,
    cutoff: f64,
    points: &mut Vec<(u8, PairGeometry)>,
) {
    points.clear();
    points.push((0u8, g));
    let (la, lb) = (a.half_axis.norm(), b.half_axis.norm());
    let (za, zb) = (a.half_axis / la, b.half_axis / lb);
    if za.cross(&zb).norm() >= PARALLEL_PAIR_SINE {
        return;
    }
    let r = g.separation;
    // b's ends projected on a's axis.
    let (s0, s1) = ((r - b.half_axis).dot(&za), (r + b.half_axis).dot(&za));
    let (lo, hi) = (s0.min(s1).max(-la), s0.max(s1).min(la));
    if lo >= hi {
        return;
    }
    for (k, s) in [(1u8, lo), (2u8, hi)] {
        let p = za * s;
        let t = (p - r).dot(&zb).clamp(-lb, lb);
        let q = r + zb * t;
        let dist = (q - p).norm();
        if dist <= 1e-300 {
            continue;
        }
        let gap = dist - a.radius - b.radius;
        if gap < cutoff {
            points.push((
                k,
                PairGeometry {
                    gap,
                    normal: (q - p) / dist,
                    offset_first: s,
                    offset_second: t,
                    separation: r,
                },
            ));
        }
    }
}

impl Cloud {
    /// The capsules of the active fibres, in the contacts' order (`order.rs`).
    pub(crate) fn capsules(&self, out: &mut Vec<Capsule>) {
        out.clear();
        for f in self.contact_sequence() {
            let fiber = &self.fibers[f];
            for (i, st) in fiber.states.iter().enumerate() {
                let p = &fiber.props[i];
                out.push(Capsule {
                    centre: st.position,
                    half_axis: st.axis() * p.half,
                    radius: 0.5 * p.diameter,
                    fiber: f,
                    segment: i,
                });
            }
        }
    }

    /// Steps fibre `f` again from the saved start of the step with the caller's loads plus
    /// `extra` (one per segment).
    pub(crate) fn restep_fiber(
        &mut self,
        f: usize,
        extra: &[SegmentLoad],
        user: &[SegmentLoad],
        dt: f64,
        flow: &dyn FlowField,
    ) -> Result<(), Error> {
        let params = self.params;
        self.contact_restepped.push(f);
        let fiber = &mut self.fibers[f];
        fiber.rollback();
        let ctx = StepContext {
            params: &params,
            flow,
            fiber: f,
            offset: self.offsets[f],
            keep_response: false,
        };
        let time = self.time;
        // From the response the free step kept, where it can (`step/linear_response.rs`): the
        // same step without assembling and factorising its system again.
        if fiber.restep_from_response(&ctx, (time, dt), extra, &mut self.workspaces[0])? {
            return Ok(());
        }
        let mut loads: Vec<SegmentLoad> = extra.to_vec();
        if !user.is_empty() {
            for (l, u) in loads.iter_mut().zip(user) {
                l.force += u.force;
                l.torque += u.torque;
            }
        }
        fiber.set_loads(&loads);
        let mut clock = FiberClock::start();
        let result = advance_fiber(
            fiber,
            &mut clock,
            &ctx,
            (dt, time, dt),
            &mut self.workspaces[0],
        );
        fiber.set_loads(user);
        result
    }

    /// The constraint model's part of a step of `dt` (module docs), after the free step of
    /// every fibre: `start` the capsules at the start of the step. Leaves every fibre at the end
    /// of the step with its contact forces.
    ///
    /// # Local rounds
    ///
    /// Each pair of fibres A, B has its own cut-off `c_AB = (D_A + D_B + 2 s R + m) / (1 - s)`
    /// (`Reach::pair_cutoff`: D each fibre's largest non-affine end displacement, s the flow's
    /// strain, R the reach, m the margin, the last three the larger of A's and B's). The
    /// fibres are split into components (`components`): fibres joined, in chains, by the pairs
    /// whose gap at the start is below their cut-off. Each component has its own contacts (its
    /// pairs below their cut-off), gap corrections, anchorings and fallback to the iteration on
    /// real steps, so a component and its result depend on its own fibres only.
    ///
    /// After every component is solved, each fibre's D' is measured again. A pair left out
    /// (its gap at least `c_AB`) cannot have closed when its gap is also at least
    /// `(D'_A + D'_B + 2 s R) / (1 - s)`; one that is not has its fibres' D raised to their D'
    /// (the pair is then within its cut-off), and the next round solves again, from where
    /// the round before left its fibres, every component whose contacts that changes (with
    /// larger cut-offs, perhaps joined to others); the others keep their result. The pairs
    /// are looked for below the sum of their fibres' shares (`Reach::share`,
    /// `PairList::find_each`: `(D + 3 m / 4 + s R) / (1 - s)` each, s, R and m the cloud's
    /// largest), so that one fast fibre widens the search of its own pairs only. Before the
    /// check the pairs of each fibre with `D' > D + 3 m / 4` are searched again with its D'
    /// (`PairList::widen`, the other pairs kept), so that every pair the check needs is
    /// there: a fibre is raised only for a pair of its own, and what is found does not
    /// depend on the list, its shares or the cloud's other fibres. Most fibres
    /// move about as their free step did, so a pair's cut-off follows its own two fibres, not
    /// the fastest fibre of its component: in the benchmark's box at 1000 fibres 2400 pairs a
    /// step were within their own cut-off against 3700 within their component's.
    pub(crate) fn solve_contact_constraints(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        start: &[Capsule],
        memory: &ContactMemory,
    ) -> Result<Solved, Error> {
        // Into the buffers of the step before (`ContactScratch`).
        let mut now = std::mem::take(&mut self.contact_scratch.now);
        let mut affine = std::mem::take(&mut self.contact_scratch.affine);
        let mut lists = std::mem::take(&mut self.contact_scratch.lists);
        let result = self.solve_contact_constraints_in(
            dt,
            flow,
            start,
            memory,
            (&mut now, &mut affine, &mut lists),
        );
        self.contact_scratch.now = now;
        self.contact_scratch.affine = affine;
        self.contact_scratch.lists = lists;
        result
    }

    /// [`Cloud::solve_contact_constraints`] with the buffers for the capsules now, the flow
    /// at the start and the pairs looked at (`super::ContactLists`).
    fn solve_contact_constraints_in(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        start: &[Capsule],
        memory: &ContactMemory,
        (now, affine, lists): (
            &mut Vec<Capsule>,
            &mut Vec<crate::FlowSample>,
            &mut super::ContactLists,
        ),
    ) -> Result<Solved, Error> {
        let settings = self.params.contacts;
        let frictionless = settings.static_friction == 0.0 && settings.kinetic_friction == 0.0;
        let time = self.time;
        let domain = self.contact_domain;
        let d_min = start
            .iter()
            .map(|c| 2.0 * c.radius)
            .fold(f64::INFINITY, f64::min);
        let skin = super::verlet::DEFAULT_SKIN * d_min;
        let user: Vec<Vec<SegmentLoad>> = self.fibers.iter().map(|f| f.loads.clone()).collect();
        self.capsules(now);
        self.contact_restepped.clear();
        let fibres = self.fibers.len();
        // Each fibre's first capsule (a fibre's capsules are consecutive) and the fibres in
        // the contacts' order.
        let mut first = vec![usize::MAX; fibres];
        let mut sequence = Vec::new();
        for (i, c) in start.iter().enumerate() {
            if first[c.fiber] == usize::MAX {
                first[c.fiber] = i;
                sequence.push(c.fiber);
            }
        }
        let lengths: Vec<usize> = self.fibers.iter().map(|f| f.len()).collect();
        let count = |f: usize| lengths[f];
        // The flow at every segment's start: its motion is taken off the displacements, the
        // relative motion it gives a pair is bounded by its gradient (module docs). Per fibre:
        // its largest gradient, reach and diameter.
        affine.clear();
        let mut own = vec![Reach::default(); fibres];
        for c in start {
            let s = flow.sample(
                SegmentRef {
                    fiber: c.fiber,
                    segment: c.segment,
                    global: self.offsets[c.fiber] + c.segment,
                },
                &c.centre,
            );
            let r = &mut own[c.fiber];
            r.rate = r.rate.max(s.gradient.norm());
            r.reach = r.reach.max(c.reach());
            r.diameter = r.diameter.max(2.0 * c.radius);
            affine.push(s);
        }
        let strain = own.iter().map(|r| r.rate).fold(0.0, f64::max) * dt;
        if strain >= 0.5 {
            return Err(Error::Contacts {
                time,
                dt,
                message: format!(
                    "the flow strains by |L| dt = {strain:e} in the step: at most 0.5 for the \
                     contact search"
                ),
            });
        }
        // The largest non-affine end displacement of fibre f's segments.
        let non_affine = |now: &[Capsule], f: usize| {
            (first[f]..first[f] + count(f))
                .map(|i| {
                    let (a, b, s) = (&start[i], &now[i], &affine[i]);
                    let u = s.velocity * dt;
                    let du = s.gradient * a.half_axis * dt;
                    let dc = b.centre - a.centre - u;
                    let da = b.half_axis - a.half_axis - du;
                    (dc + da).norm().max((dc - da).norm())
                })
                .fold(0.0, f64::max)
        };
        for &f in &sequence {
            own[f].moved = non_affine(now, f);
        }
        // Each fibre's part: the component it was last solved in (usize::MAX: none yet).
        let mut part_of = vec![usize::MAX; fibres];
        let mut parts: Vec<Part> = Vec::new();
        // The solves and passes each fibre's components took in the step.
        let mut solves_of = vec![0u32; fibres];
        let mut passes_of = vec![0u32; fibres];
        // The pairs whose gap is below the sum of their fibres' shares (`Reach::share`), as
        // they were last looked for (`found_share`, per fibre; NaN: not yet): a round takes
        // those below their own cut-off from them, and the check after its solve those in
        // their window. The list is looked at once a step; a later round whose fibres' shares
        // grew searches again about those fibres alone (`PairList::widen`).
        let super::ContactLists {
            pairs,
            geometry,
            about,
        } = lists;
        pairs.clear();
        geometry.clear();
        let mut found_share = vec![f64::NAN; fibres];
        let mut shares = vec![0.0; start.len()];
        let mut looked = false;
        about.clear();
        // The contact loads each fibre was last stepped with in this step (empty: none, the
        // free step), kept across the rounds.
        let mut stepped: Vec<Vec<SegmentLoad>> = vec![Vec::new(); fibres];
        let mut search_seconds = 0.0;
        let mut moved = 0.0f64;
        // Scratch: the constrained points of a pair.
        let mut points = Vec::with_capacity(3);
        // Whether each fibre's capsules changed at the last update (`update_capsules`).
        let mut moved_fibres = vec![false; fibres];
        // Whether each fibre's capsules changed since its non-affine displacement was last
        // measured (`moved_now`): the others keep theirs.
        let mut unmeasured = vec![false; fibres];
        // Each fibre's non-affine end displacement after its last solve (before: its free
        // step's).
        let mut moved_now: Vec<f64> = own.iter().map(|r| r.moved).collect();
        // The round after which each fibre's displacement was last raised (0: never): a
        // component solved in a later round whose fibres are the same has the same contacts.
        let mut raised_after = vec![0usize; fibres];
        for round in 0..8 {
            let searching = std::time::Instant::now();
            // The pairs below the sums of their fibres' shares, those of the fibres whose share
            // grew (all at the first round) looked for again.
            let all = own.iter().fold(Reach::default(), |a, b| a.join(b));
            moved = all.moved;
            about.clear();
            for &f in &sequence {
                let share = own[f].share(&all, dt);
                // Not a number (a fibre's displacement was not) is looked for, and refused.
                if share > found_share[f] || share.is_nan() || found_share[f].is_nan() {
                    found_share[f] = share;
                    shares[first[f]..first[f] + count(f)].fill(share);
                    about.extend(first[f]..first[f] + count(f));
                }
            }
            if !looked {
                self.contact_pairs
                    .find_each(start, &domain, time, &shares, skin, pairs)?;
                looked = true;
            } else if !about.is_empty() {
                self.contact_pairs
                    .widen(start, &domain, time, &shares, about, pairs)?;
            }
            if !about.is_empty() {
                geometry.clear();
                geometry.extend_from_slice(self.contact_pairs.geometry());
            }
            let (component_of, components) =
                components(pairs, geometry, start, &sequence, &own, dt);
            // The pairs of each component, in the list's order.
            let mut listed: Vec<Vec<usize>> = vec![Vec::new(); components.len()];
            for (k, &(a, b)) in pairs.iter().enumerate() {
                let c = component_of[start[a].fiber];
                if c == component_of[start[b].fiber] {
                    listed[c].push(k);
                }
            }
            search_seconds += searching.elapsed().as_secs_f64();
            for (c, members) in components.iter().enumerate() {
                // A component solved before with the same fibres, none raised since, keeps its
                // result without its contacts listed again: their cut-offs are the same, and a
                // pair found since (a fibre's share grew without a raise) is beyond the sum of
                // the shares before, which its cut-off is not (at 100 000 fibres of the
                // benchmark's box listing the contacts again was most of the rounds' cost
                // outside the solves).
                let p = part_of[members[0]];
                let same_fibres = p != usize::MAX
                    && parts[p].fibres.len() == members.len()
                    && members.iter().all(|&f| part_of[f] == p);
                if same_fibres && members.iter().all(|&f| raised_after[f] <= parts[p].round) {
                    debug_assert_eq!(
                        component_contacts(
                            &listed[c],
                            (pairs, geometry),
                            (start, &own, dt),
                            (&domain, memory),
                            &mut points,
                        )
                        .contacts
                        .len(),
                        parts[p].solved.contacts.len(),
                        "a component none of whose fibres was raised keeps its contacts"
                    );
                    continue;
                }
                let d_min = members
                    .iter()
                    .flat_map(|&f| &start[first[f]..first[f] + count(f)])
                    .map(|c| 2.0 * c.radius)
                    .fold(f64::INFINITY, f64::min);
                let tol = settings.tolerance * d_min;
                let searching = std::time::Instant::now();
                let mut solved = component_contacts(
                    &listed[c],
                    (pairs, geometry),
                    (start, &own, dt),
                    (&domain, memory),
                    &mut points,
                );
                search_seconds += searching.elapsed().as_secs_f64();
                // Or with the same fibres and contacts: the cut-offs only grow within a step, so
                // the same number of contacts is the same contacts.
                if same_fibres && parts[p].solved.contacts.len() == solved.contacts.len() {
                    continue;
                }
                // Fibres solved in an earlier round of the step (every fibre after the first
                // round) go on from there (`carry_earlier_rounds`). The cut-offs only grow
                // within a step, so every contact solved before is among these.
                let warm = p != usize::MAX;
                let carried_gaps = if warm {
                    carry_earlier_rounds(&mut solved, &parts, &part_of)
                } else {
                    vec![f64::NAN; solved.contacts.len()]
                };
                let mut solves = 0u32;
                let mut end_gaps = None;
                if solved.contacts.is_empty() {
                    // Fibres stepped with contact loads in an earlier round go back to their
                    // free step, and their capsules with them.
                    for &f in members {
                        if !stepped[f].is_empty() {
                            let zero = vec![SegmentLoad::default(); count(f)];
                            self.restep_fiber(f, &zero, &user[f], dt, flow)?;
                            stepped[f].clear();
                        }
                    }
                    self.update_capsules(
                        members,
                        &first,
                        now,
                        (&mut moved_fibres, &mut unmeasured),
                    );
                } else {
                    // The fibres' responses to this component's contacts, measured at the
                    // first solve.
                    let mut model = None;
                    let set = (dt, flow, start, user.as_slice(), tol);
                    // The gaps are linearised about the start of the step; what the rotations
                    // leave (second order in the step) is corrected by re-anchoring each
                    // violated contact's linear model at the gap it really has now, and solving
                    // again (warm). Not pairs that overlapped deeply at the start (more than
                    // a tenth of a diameter: their closest points and normal are ill-defined,
                    // and they only have to halve), and at most a twentieth of a diameter per
                    // correction (the error is second order).
                    let violated = |c: &Contact, actual: f64| {
                        c.target > -DEEPEST_CORRECTED_TARGET * d_min && actual < c.target - tol
                    };
                    // Looks at contact c's gap as the fibres now stand, into `gap`, and if it
                    // is violated re-anchors its linear model there: whether it was.
                    let correct = |c: &mut Contact, gap: &mut f64, now: &[Capsule]| {
                        let actual = actual_gap(c, now, &domain, time + dt);
                        *gap = actual;
                        let violated = violated(c, actual);
                        if violated {
                            let linear = linear_gap(c, start, now, dt);
                            c.gap += (actual - linear).clamp(-0.05 * d_min, 0.0);
                        }
                        violated
                    };
                    // Each contact's gap at its last look (NaN: not looked at yet). After the
                    // first look, only the contacts whose fibres the last solve moved, and
                    // those violated at their last look, can be violated: the others keep
                    // the gap they were found to have.
                    let mut gaps = carried_gaps;
                    // Without friction, a component none of whose fibres was solved before is
                    // still at its free step, where no contact force acts yet: its first
                    // correction is taken there, before the first solve, from the gaps the
                    // free step really left. What the rotations leave of a linear gap comes
                    // mostly from the segments sliding along each other, which a normal force
                    // does not stop (a sticking one does). In the benchmark's box at 1000
                    // fibres about 110 of 2800 contacts were violated after the first solve,
                    // about 8 with this (docs/contacts.md).
                    if !warm && frictionless {
                        for (c, gap) in solved.contacts.iter_mut().zip(&mut gaps) {
                            correct(c, gap, now);
                        }
                    }
                    // The first solve (from the earlier rounds' forces when `warm`), then one
                    // after each correction.
                    for correction in 0..=MAX_GAP_CORRECTIONS {
                        let warm = warm && correction == 0;
                        self.solve_pairs(
                            set,
                            now,
                            members,
                            &mut stepped,
                            &mut solved,
                            (&mut model, warm),
                        )?;
                        solves += 1;
                        self.update_capsules(
                            members,
                            &first,
                            now,
                            (&mut moved_fibres, &mut unmeasured),
                        );
                        if correction == MAX_GAP_CORRECTIONS {
                            break;
                        }
                        let mut corrected = false;
                        for (c, gap) in solved.contacts.iter_mut().zip(&mut gaps) {
                            let (fa, fb) = c.fibres;
                            let stale = gap.is_nan() || violated(c, *gap);
                            if !stale && !moved_fibres[fa] && !moved_fibres[fb] {
                                continue;
                            }
                            corrected |= correct(c, gap, now);
                        }
                        if !corrected {
                            // Every contact's gap at the end of the step, as looked at last.
                            end_gaps = Some(std::mem::take(&mut gaps));
                            break;
                        }
                    }
                    // Its vectors for the next component's model.
                    if let Some(m) = model {
                        self.contact_scratch.model = m.into_buffers();
                    }
                }
                for &f in members {
                    if unmeasured[f] {
                        moved_now[f] = non_affine(now, f);
                        unmeasured[f] = false;
                    }
                }
                for &f in members {
                    solves_of[f] += solves;
                    passes_of[f] += solved.passes;
                    part_of[f] = parts.len();
                }
                parts.push(Part {
                    fibres: members.clone(),
                    solved,
                    end_gaps,
                    d_min,
                    tol,
                    round,
                });
            }
            // Moved further than the cut-offs allowed: a pair left out whose gap at the start
            // is below its cut-off with the displacements its fibres had (no margin). Its
            // fibres' displacements are raised to what they had, and the next round solves
            // again, from where this round left it, each component whose contacts that
            // changes (the pair left out is within its cut-off then). The pairs looked at
            // hold every such pair once each fibre's share is at least the one its D' gives
            // (`Reach::share`): the fibres that moved further than their share covers are
            // searched about again first (`PairList::widen`; most find no pair to raise).
            let moved_by = |f: usize| Reach {
                moved: moved_now[f],
                diameter: 0.0,
                ..own[f]
            };
            about.clear();
            for &f in &sequence {
                if Reach::share_needed(moved_now[f], &all, dt) > found_share[f]
                    || moved_now[f].is_nan()
                {
                    let share = Reach {
                        moved: moved_now[f],
                        ..own[f]
                    }
                    .share(&all, dt);
                    found_share[f] = share;
                    shares[first[f]..first[f] + count(f)].fill(share);
                    about.extend(first[f]..first[f] + count(f));
                }
            }
            if !about.is_empty() {
                let searching = std::time::Instant::now();
                self.contact_pairs
                    .widen(start, &domain, time, &shares, about, pairs)?;
                geometry.clear();
                geometry.extend_from_slice(self.contact_pairs.geometry());
                search_seconds += searching.elapsed().as_secs_f64();
            }
            let mut raised = Vec::new();
            for (&(a, b), g) in pairs.iter().zip(geometry.iter()) {
                let (fa, fb) = (start[a].fiber, start[b].fiber);
                if g.gap >= Reach::pair_cutoff(&own[fa], &own[fb], dt)
                    && g.gap < Reach::pair_cutoff(&moved_by(fa), &moved_by(fb), dt)
                {
                    raised.extend([fa, fb]);
                }
            }
            if !raised.is_empty() {
                for f in raised {
                    own[f].moved = own[f].moved.max(moved_now[f]);
                    raised_after[f] = round + 1;
                }
                continue;
            }
            // Every fibre's last part met its cut-off: the step's contacts, part by part in
            // the order of their first fibre.
            let mut done: Vec<usize> = sequence.iter().map(|&f| part_of[f]).collect();
            done.dedup();
            done.sort_unstable_by_key(|&p| first[parts[p].fibres[0]]);
            done.dedup();
            // Into the vectors of the step before, as large as all the parts (or of the first
            // part, below): grown from nothing, a large component's were copied as they grew
            // into fresh pages (a quarter of the contacts' page faults at 100 000 fibres of
            // the benchmark's box).
            let kept = std::mem::take(&mut self.contact_scratch.solved);
            let mut out = Solved {
                search_seconds,
                passes: passes_of.iter().copied().max().unwrap_or(0),
                solves: solves_of.iter().copied().max().unwrap_or(0),
                contacts: kept.contacts,
                normal: kept.normal,
                friction: kept.friction,
                ..Solved::default()
            };
            let all: usize = done.iter().map(|&p| parts[p].solved.contacts.len()).sum();
            out.contacts.clear();
            out.normal.clear();
            out.friction.clear();
            // Each part counted and checked for contacts that end too deep.
            let account = |out: &mut Solved, part: &Part, solved: &Solved| {
                if !solved.contacts.is_empty() {
                    out.components += 1;
                    out.largest_component = out.largest_component.max(part.fibres.len() as u32);
                }
                let deep = too_deep(
                    (&solved.contacts, part.end_gaps.as_deref()),
                    start,
                    now,
                    &domain,
                    (time, dt),
                    part.tol,
                    part.d_min,
                );
                if let Some(d) = deep {
                    if out
                        .too_deep
                        .is_none_or(|w| d.gap - d.bound < w.gap - w.bound)
                    {
                        out.too_deep = Some(d);
                    }
                }
            };
            let mut order = done.into_iter().peekable();
            // A first part with most of the contacts (in the benchmark's box one component
            // holds nearly every fibre) lends its vectors, and the others follow it: copying
            // its contacts was 2 % of the contacts' part at 1000 fibres.
            if let Some(&p) = order.peek() {
                if all > 0 && 2 * parts[p].solved.contacts.len() >= all {
                    order.next();
                    let solved = std::mem::take(&mut parts[p].solved);
                    account(&mut out, &parts[p], &solved);
                    out.contacts = solved.contacts;
                    out.normal = solved.normal;
                    out.friction = solved.friction;
                }
            }
            let lent = out.contacts.len();
            out.contacts.reserve(all - lent);
            out.normal.reserve(all - lent);
            out.friction.reserve(all - lent);
            for p in order {
                let solved = std::mem::take(&mut parts[p].solved);
                account(&mut out, &parts[p], &solved);
                out.contacts.extend(solved.contacts);
                out.normal.extend(solved.normal);
                out.friction.extend(solved.friction);
            }
            return Ok(out);
        }
        Err(Error::Contacts {
            time,
            dt,
            message: format!(
                "segments moved {moved:e} m in the step, more than every search distance \
                 tried: the step is too long for the contacts"
            ),
        })
    }

    /// The capsules of fibres `members` now, into `now` (`first` each fibre's first capsule);
    /// `moved` says of each whether they differ from what `now` held, and `changed` is set
    /// for those that do. Only the fibres stepped again since the last update are read
    /// (`contact_restepped`): the others are where `now` has them, and a large component's
    /// solve steps few of its fibres again.
    fn update_capsules(
        &mut self,
        members: &[usize],
        first: &[usize],
        now: &mut [Capsule],
        (moved, changed): (&mut [bool], &mut [bool]),
    ) {
        for &f in members {
            moved[f] = false;
        }
        let mut restepped = std::mem::take(&mut self.contact_restepped);
        for &f in &restepped {
            for i in 0..self.fibers[f].len() {
                let c = self.capsule_now(f, i);
                let held = &mut now[first[f] + i];
                if *held != c {
                    *held = c;
                    moved[f] = true;
                    changed[f] = true;
                }
            }
        }
        restepped.clear();
        self.contact_restepped = restepped;
    }

    /// The solve of one component's pair list: on the fibres' linear responses
    /// (`delassus.rs`), and if that does not converge on from its forces by the iteration on
    /// real steps; `now` the capsules as the fibres hold them, `members` the component's
    /// fibres, `warm` whether its touched fibres hold the forces `s` starts with (an earlier
    /// round's, `Delassus::iterate_linear`).
    fn solve_pairs(
        &mut self,
        (dt, flow, start, user, tol): Setting,
        now: &[Capsule],
        members: &[usize],
        stepped: &mut [Vec<SegmentLoad>],
        s: &mut Solved,
        (model, warm): (&mut Option<Delassus>, bool),
    ) -> Result<(), Error> {
        if !s.contacts.is_empty()
            && self.iterate_linear(
                dt,
                flow,
                (start, now),
                user,
                tol,
                members,
                stepped,
                s,
                (model, warm),
            )?
        {
            return Ok(());
        }
        self.iterate(dt, flow, start, user, tol, members, stepped, s)
    }

    /// The projected gradient iteration of one pair list on real steps: every pass steps again
    /// the fibres whose loads changed; `stepped` the contact loads each fibre holds now
    /// (empty: none).
    #[allow(clippy::too_many_arguments)]
    fn iterate(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        start: &[Capsule],
        user: &[Vec<SegmentLoad>],
        tol: f64,
        members: &[usize],
        stepped: &mut [Vec<SegmentLoad>],
        s: &mut Solved,
    ) -> Result<(), Error> {
        let settings = self.params.contacts;
        let n = s.contacts.len();
        // The fibres of the contacts, and the contacts of each fibre.
        let mut touched: Vec<usize> = s
            .contacts
            .iter()
            .flat_map(|c| [c.fibres.0, c.fibres.1])
            .collect();
        touched.sort_unstable();
        touched.dedup();
        // A fibre of the component stepped with contact loads in an earlier solve that has no
        // contact in this one goes back to its free step.
        for &f in members {
            if !stepped[f].is_empty() && touched.binary_search(&f).is_err() {
                let zero = vec![SegmentLoad::default(); self.fibers[f].len()];
                self.restep_fiber(f, &zero, &user[f], dt, flow)?;
                stepped[f].clear();
            }
        }
        let slot = |f: usize| touched.binary_search(&f).expect("a touched fibre");
        // The initial step length: half a segment's drag over the step (the mobility of one
        // free segment, both sides), from the first contact.
        let mut alpha = s.contacts.first().map_or(1.0, |c| {
            let p = &self.fibers[start[c.a].fiber].props[start[c.a].segment];
            0.5 * p.viscous.trans_perp / dt
        });
        let mut loads: Vec<Vec<SegmentLoad>> = touched
            .iter()
            .map(|&f| vec![SegmentLoad::default(); self.fibers[f].len()])
            .collect();
        let mut residual = vec![(0.0f64, Vec3::zeros()); n];
        // Evaluate the residual at the current forces: restep what changed.
        let evaluate = |cloud: &mut Cloud,
                        s: &Solved,
                        stepped: &mut [Vec<SegmentLoad>],
                        loads: &mut Vec<Vec<SegmentLoad>>,
                        residual: &mut Vec<(f64, Vec3)>|
         -> Result<(), Error> {
            for l in loads.iter_mut() {
                l.fill(SegmentLoad::default());
            }
            for (k, c) in s.contacts.iter().enumerate() {
                let force = c.normal * s.normal[k] + s.friction[k];
                for (cap, offset, sign) in [(c.a, c.offset_a, -1.0), (c.b, c.offset_b, 1.0)] {
                    let cp = &start[cap];
                    let z = cp.half_axis / cp.half_axis.norm();
                    let l = &mut loads[slot(cp.fiber)][cp.segment];
                    l.force += force * sign;
                    l.torque += (z * offset).cross(&(force * sign));
                }
            }
            for (t, &f) in touched.iter().enumerate() {
                let zero = loads[t].iter().all(|l| *l == SegmentLoad::default());
                let same = if stepped[f].is_empty() {
                    zero
                } else {
                    loads[t] == stepped[f]
                };
                if !same {
                    cloud.restep_fiber(f, &loads[t], &user[f], dt, flow)?;
                    stepped[f].clear();
                    if !zero {
                        stepped[f].extend_from_slice(&loads[t]);
                    }
                }
            }
            for (k, c) in s.contacts.iter().enumerate() {
                let (ca, cb) = (&start[c.a], &start[c.b]);
                let da =
                    point_displacement(ca, &cloud.capsule_now(ca.fiber, ca.segment), c.offset_a);
                let db =
                    point_displacement(cb, &cloud.capsule_now(cb.fiber, cb.segment), c.offset_b);
                let rel = db - da + c.image_velocity * dt;
                let rn = rel.dot(&c.normal);
                residual[k] = (c.gap + rn - c.target, rel - c.normal * rn);
            }
            Ok(())
        };
        evaluate(self, s, stepped, &mut loads, &mut residual)?;
        let all: Vec<usize> = (0..n).collect();
        let mut passes = 0u32;
        loop {
            if all
                .iter()
                .all(|&k| s.converged_at(k, residual[k], alpha, tol, &settings))
            {
                // A sticking contact that slips at its static bound breaks loose.
                if !s.break_loose(&all, &residual, tol, &settings) {
                    break;
                }
                evaluate(self, s, stepped, &mut loads, &mut residual)?;
                continue;
            }
            if passes >= settings.max_passes {
                let worst = residual.iter().map(|r| r.0).fold(f64::INFINITY, f64::min);
                return Err(Error::Contacts {
                    time: self.time,
                    dt,
                    message: format!(
                        "the constraint iteration did not converge in {passes} passes \
                         ({n} contacts, smallest gap residual {worst:e} m, tolerance {tol:e} m)"
                    ),
                });
            }
            passes += 1;
            let old_normal = s.normal.clone();
            let old_friction = s.friction.clone();
            let old_residual = residual.clone();
            for (k, &r) in residual.iter().enumerate() {
                s.descend(k, alpha, r, &settings);
            }
            evaluate(self, s, stepped, &mut loads, &mut residual)?;
            // Barzilai-Borwein: alpha = s.s / s.y.
            let (mut ss, mut sy) = (0.0, 0.0);
            for k in 0..n {
                let dn = s.normal[k] - old_normal[k];
                let dt_ = s.friction[k] - old_friction[k];
                let yn = residual[k].0 - old_residual[k].0;
                let yt = residual[k].1 - old_residual[k].1;
                ss += dn * dn + dt_.norm_squared();
                sy += dn * yn + dt_.dot(&yt);
            }
            if sy > 0.0 && ss > 0.0 {
                alpha = ss / sy;
            }
        }
        s.passes += passes;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::contacts::{ContactDomain, PeriodicBox};
    use crate::{AnalyticFlow, Cloud, CloudParams, ContactModel, Contacts, FiberSpec, Vec3};

    /// The pair list kept across steps (`verlet.rs`) and widened about the fibres a round
    /// raises changes the work, not the result: a dense sheared box placed at random
    /// (overlaps pushed apart, fibres raised, rounds repeated) steps bit for bit the same as
    /// the same box whose list is dropped before every step (every step's first look a whole
    /// search), while the whole searches differ, and some rounds widened the search.
    #[test]
    fn the_pair_list_changes_the_work_not_the_result() {
        let d = 1e-5;
        let length = 50.0 * d;
        let fibres = 150;
        let phi = 1.5 * 60.0 / 2500.0;
        let edge = (fibres as f64 * std::f64::consts::PI / 4.0 * d * d * length / phi).cbrt();
        let size = Vec3::new(edge, edge, edge);
        let mut seed = 2024u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut specs = Vec::new();
        for _ in 0..fibres {
            let mut spec = FiberSpec::straight(5, length, d);
            spec.centre = Vec3::new(next() * edge, next() * edge, next() * edge);
            let z = 2.0 * next() - 1.0;
            let a = 2.0 * std::f64::consts::PI * next();
            let s = (1.0 - z * z).sqrt();
            spec.direction = Vec3::new(s * a.cos(), s * a.sin(), z);
            specs.push(spec);
        }
        let cloud = || {
            let params = CloudParams {
                contacts: Contacts {
                    model: ContactModel::Constraint,
                    ..Contacts::default()
                },
                ..CloudParams::default()
            };
            let mut cloud = Cloud::new(params).unwrap();
            cloud
                .set_contact_domain(ContactDomain::Periodic(PeriodicBox {
                    size,
                    shear_rate: 1.0,
                }))
                .unwrap();
            for spec in &specs {
                cloud.add_fiber(spec).unwrap();
            }
            cloud
        };
        let (mut kept, mut dropped) = (cloud(), cloud());
        let flow = AnalyticFlow::Shear { shear_rate: 1.0 };
        let mut dropped_searches = 0;
        for _ in 0..30 {
            dropped.contact_pairs = super::super::PairList::new();
            kept.step(0.02, &flow).unwrap();
            dropped.step(0.02, &flow).unwrap();
            dropped_searches += dropped.contact_pairs.searches();
            for f in 0..fibres {
                assert_eq!(kept.segments(f).unwrap(), dropped.segments(f).unwrap());
            }
        }
        let (searches, widened) = (
            kept.contact_pairs.searches(),
            kept.contact_pairs.widenings(),
        );
        println!(
            "whole searches {searches} in 30 steps with the list kept, {dropped_searches} with it \
             dropped; rounds that widened the search {widened}"
        );
        assert!(searches < dropped_searches);
        assert!(widened > 0, "no round widened the search");
    }
}
