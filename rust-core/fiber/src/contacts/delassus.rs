//! The constraint model's iteration on each fibre's linear response (`constraint.rs`).
//!
//! The fibre step is linear in its loads to within its own small non-linearity (the tension
//! correction, the sub-steps): the end-of-step displacement of a contact point is `x = x_ref +
//! W (F - F_ref)`, W the block of the fibre's mobility over the step between its contact
//! points (the Delassus operator's block). Its columns are found when first needed (a contact
//! point whose force leaves zero), one per such point and force direction (the normal without
//! friction, the three axes with it), and kept for the search's solves: from the response the
//! fibre's free step kept (`step/linear_response.rs`: the step's exact tangent at the free
//! step, one O(N) solve with its factors), or, for a fibre that kept none (several sub-steps,
//! explicit bending), measured by stepping it with a probe force added. The solves run on
//! `x_ref + W (F - F_ref)`: they cost O(contacts), not a fibre step each, and a contact that
//! never carries force costs nothing. When the linear problem has converged the touched fibres
//! are stepped with its forces (again from the kept response where it can: the same step to
//! round-off, without assembling it), the real residuals checked with
//! the tolerance the iteration on real steps uses (`Cloud::iterate`), and if they miss it the
//! model is anchored again at the real state (`x_ref`, `F_ref` the present ones, W kept) and
//! solved again. The first anchoring of a step is at the free step (`F_ref = 0`), which the
//! fibres hold already; the forces of the step before only start the solve. A model that does
//! not converge within `MAX_ANCHORS` gives the forces it reached to the iteration on real
//! steps, which goes on from there.
//!
//! At each anchoring only the contacts that carry force or are within the inner tolerance of
//! their target take part, in groups that share no fibre, each solved on its own; a group
//! that already meets the tolerance at the real state keeps its forces, and only the fibres
//! of the groups solved again are stepped at the next anchoring. A frictionless group of up
//! to `DIRECT_GROUP` contacts is solved directly on its block of W (`lcp.rs`: principal
//! pivoting, exact for nearly dependent contacts). The others (with friction, or larger)
//! iterate by projected gradients with their own Barzilai-Borwein step, so that one slow
//! cluster does not hold up the passes of all the others (the passes a step needs then follow
//! the hardest cluster, not the number of contacts times it); a group that has not converged
//! in `BB_PASSES` passes goes on with the fixed step 1 / trace(W), which cannot cycle.

use super::capsule::Capsule;
use super::constraint::{point_displacement, Solved};
use crate::cloud::Cloud;
use crate::{Error, FlowField, SegmentLoad, Vec3};

/// Anchorings of the linear model at the real state before giving up on it.
const MAX_ANCHORS: usize = 20;

/// Barzilai-Borwein passes of a group before its fixed step (`iterate_linear`).
const BB_PASSES: u32 = 50;

/// The largest group of frictionless contacts solved directly on its block of W (`lcp.rs`)
/// instead of by the projected-gradient passes. At 10 000 fibres in the benchmark's box
/// groups of 14 to 36 contacts formed, and some took the 2000 passes of `max_passes` by
/// projected gradients; a pivot of the direct solve costs O(n^3), at 64 about 10^5 flops,
/// little against the fibre step each measured column costs.
const DIRECT_GROUP: usize = 64;

/// The linear model's tolerance, as a fraction of the real one: what the fibre step's
/// non-linearity adds is then within the rest.
const INNER_TOLERANCE: f64 = 0.25;

/// One end of a contact on its fibre.
#[derive(Clone, Copy, Debug)]
struct Slot {
    /// Its segment as a capsule at the start of the step.
    capsule: Capsule,
    /// Its index among the step's capsules.
    index: usize,
    offset: f64,
    /// -1 on the contact's first segment (the force is -n f - t), +1 on its second.
    sign: f64,
    /// The contact's normal.
    normal: Vec3,
    /// Its fibre, as an index into the touched fibres.
    fiber: usize,
}

/// The measured responses of one search's contacts.
pub(crate) struct Delassus {
    touched: Vec<usize>,
    /// Slots 2k (first segment) and 2k + 1 (second) of contact k.
    slots: Vec<Slot>,
    /// Per touched fibre t, its slots: `slot_list[slot_start[t]..slot_start[t + 1]]`.
    slot_start: Vec<usize>,
    slot_list: Vec<usize>,
    /// Per slot p and direction d, where `column_data` holds its column (`NOT_MEASURED` until
    /// needed, [`Delassus::column`]): the displacement of each slot of p's fibre (in
    /// `fiber_slots` order) per unit force along d at p, m/N. One vector for all the columns:
    /// a vector each was an allocation per column measured.
    column_at: Vec<usize>,
    column_data: Vec<Vec3>,
    /// Force directions per slot: 1 (the contact's normal) or 3 (x, y, z).
    dirs: usize,
    /// Every slot's displacement at the forces the last solve that converged left the fibres
    /// with (None: not known), where the next solve of the search (after a correction of the
    /// gaps, which moves nothing) starts without looking at every fibre again.
    held: Option<Vec<Vec3>>,
    /// A buffer of one displacement per slot, when `held` is not using it.
    spare: Vec<Vec3>,
}

/// The vectors of a model, kept from one component's solves to the next and from step to step
/// (`ContactScratch::model`): a large component's are tens of megabytes, which the allocator
/// maps afresh and the kernel clears every time they are allocated again (at 100 000 fibres of
/// the benchmark's box writing a new model's slots was a third of the linear solve's time).
/// Their contents are a model's alone.
#[derive(Clone, Debug, Default)]
pub(crate) struct ModelBuffers {
    touched: Vec<usize>,
    slots: Vec<Slot>,
    slot_start: Vec<usize>,
    slot_list: Vec<usize>,
    column_at: Vec<usize>,
    column_data: Vec<Vec3>,
    displacements: Vec<Vec3>,
}

/// A column not measured yet (`Delassus::column_at`).
const NOT_MEASURED: usize = usize::MAX;

/// The scratch of [`Delassus::new`]'s counting sort of the slots by fibre, kept by the cloud
/// (`ContactScratch::slot_counts`): a count per fibre of the cloud, zero between models, so
/// that a component costs its own fibres, not the cloud's; each touched fibre's next place;
/// each slot's touched fibre.
#[derive(Clone, Debug, Default)]
pub(crate) struct SlotCounts {
    per_fibre: Vec<usize>,
    fill: Vec<usize>,
    fiber_of_slot: Vec<usize>,
}

/// What the steps of one solve share.
struct Setting<'a> {
    dt: f64,
    flow: &'a dyn FlowField,
    user: &'a [Vec<SegmentLoad>],
}

/// Force direction d of a slot: the contact's normal (one direction) or the axes.
fn direction(dirs: usize, d: usize, normal: &Vec3) -> Vec3 {
    if dirs == 1 {
        *normal
    } else {
        let mut e = Vec3::zeros();
        e[d] = 1.0;
        e
    }
}

/// Adds `force` at `offset` along capsule `c`'s axis to its segment's load (the force at the
/// centre and the torque of its lever arm).
fn add_point_load(loads: &mut [SegmentLoad], c: &Capsule, offset: f64, force: &Vec3) {
    let z = c.half_axis / c.half_axis.norm();
    let l = &mut loads[c.segment];
    l.force += force;
    l.torque += (z * offset).cross(force);
}

impl Delassus {
    /// The model of the contacts of `s` (`start` the capsules at the start of the step), in
    /// `buffers` (an earlier model's, or new), with the scratch `counts` (its counts left
    /// zero).
    fn new(
        s: &Solved,
        start: &[Capsule],
        friction: bool,
        counts: &mut SlotCounts,
        buffers: ModelBuffers,
    ) -> Delassus {
        let ModelBuffers {
            mut touched,
            mut slots,
            mut slot_start,
            mut slot_list,
            mut column_at,
            mut column_data,
            displacements,
        } = buffers;
        let SlotCounts {
            per_fibre,
            fill,
            fiber_of_slot,
        } = counts;
        // Every slot by its fibre (in slot order within a fibre): the touched fibres in
        // ascending order, each one's run of slots, by a counting sort over the touched fibres
        // (at 10 000 fibres of the benchmark sorting the slots was 1.2 % of the contacts'
        // step). The counts are kept in the cloud's scratch, so that a component costs its
        // own fibres, not the cloud's: at 100 000 fibres of the benchmark's box, 170
        // components a step each cleared and scanned a count for every fibre, and that was
        // almost half of the linear solve's time. Slot 2k is on contact k's first fibre,
        // 2k + 1 on its second.
        let slot_fibres = || s.contacts.iter().flat_map(|c| [c.fibres.0, c.fibres.1]);
        let slot_count = 2 * s.contacts.len();
        let fibre_count = slot_fibres().max().map_or(0, |f| f + 1);
        if per_fibre.len() < fibre_count {
            per_fibre.resize(fibre_count, 0);
        }
        // Per fibre its slots, then its place among the touched fibres.
        touched.clear();
        for f in slot_fibres() {
            if per_fibre[f] == 0 {
                touched.push(f);
            }
            per_fibre[f] += 1;
        }
        touched.sort_unstable();
        slot_start.clear();
        let mut at = 0;
        for (t, &f) in touched.iter().enumerate() {
            slot_start.push(at);
            at += per_fibre[f];
            per_fibre[f] = t;
        }
        slot_start.push(at);
        fill.clear();
        fill.extend_from_slice(&slot_start);
        slot_list.clear();
        slot_list.resize(slot_count, 0);
        fiber_of_slot.clear();
        fiber_of_slot.resize(slot_count, 0);
        for (slot, f) in slot_fibres().enumerate() {
            let t = per_fibre[f];
            slot_list[fill[t]] = slot;
            fill[t] += 1;
            fiber_of_slot[slot] = t;
        }
        for &f in &touched {
            per_fibre[f] = 0;
        }
        slots.clear();
        for c in &s.contacts {
            for (index, offset, sign) in [(c.a, c.offset_a, -1.0), (c.b, c.offset_b, 1.0)] {
                // The capsule at the start read once, in contact order, and kept with the
                // slot: the later passes do not go all over memory for it.
                let capsule = start[index];
                slots.push(Slot {
                    capsule,
                    index,
                    offset,
                    sign,
                    normal: c.normal,
                    fiber: fiber_of_slot[slots.len()],
                });
            }
        }
        let dirs = if friction { 3 } else { 1 };
        column_at.clear();
        column_at.resize(slots.len() * dirs, NOT_MEASURED);
        column_data.clear();
        Delassus {
            column_at,
            column_data,
            touched,
            slots,
            slot_start,
            slot_list,
            dirs,
            held: None,
            spare: displacements,
        }
    }

    /// Its vectors, for the next model ([`ModelBuffers`]).
    pub(crate) fn into_buffers(self) -> ModelBuffers {
        ModelBuffers {
            touched: self.touched,
            slots: self.slots,
            slot_start: self.slot_start,
            slot_list: self.slot_list,
            column_at: self.column_at,
            column_data: self.column_data,
            displacements: self.held.unwrap_or(self.spare),
        }
    }

    /// A buffer of one displacement per slot (its contents left over: every use writes each
    /// slot's before reading it).
    fn displacement_buffer(&mut self) -> Vec<Vec3> {
        let mut v = std::mem::take(&mut self.spare);
        v.resize(self.slots.len(), Vec3::zeros());
        v
    }

    /// The column of slot p and direction d (`column_at`), if measured.
    fn column(&self, p: usize, d: usize) -> Option<&[Vec3]> {
        let at = self.column_at[p * self.dirs + d];
        (at != NOT_MEASURED)
            .then(|| &self.column_data[at..at + self.fiber_slots(self.slots[p].fiber).len()])
    }

    /// The slots on touched fibre t, in slot order.
    fn fiber_slots(&self, t: usize) -> &[usize] {
        &self.slot_list[self.slot_start[t]..self.slot_start[t + 1]]
    }

    /// The contact loads of touched fibre t for the forces (normal, friction) of every contact,
    /// in `l` (its earlier contents dropped, its allocation kept: a new vector each was an
    /// allocation per fibre stepped).
    fn loads(
        &self,
        cloud: &Cloud,
        t: usize,
        (normal, friction): (&[f64], &[Vec3]),
        l: &mut Vec<SegmentLoad>,
    ) {
        l.clear();
        l.resize(cloud.fibers[self.touched[t]].len(), SegmentLoad::default());
        for &p in self.fiber_slots(t) {
            let k = p / 2;
            let slot = &self.slots[p];
            let force = (slot.normal * normal[k] + friction[k]) * slot.sign;
            add_point_load(l, &slot.capsule, slot.offset, &force);
        }
    }

    /// Steps touched fibre t with `loads` unless it holds them; its slots' displacements in x.
    fn step_to(
        &self,
        cloud: &mut Cloud,
        set: &Setting,
        t: usize,
        loads: &[SegmentLoad],
        stepped: &mut [Vec<SegmentLoad>],
        x: &mut [Vec3],
    ) -> Result<(), Error> {
        let f = self.touched[t];
        let zero = loads.iter().all(|l| *l == SegmentLoad::default());
        let same = if stepped[f].is_empty() {
            zero
        } else {
            stepped[f] == loads
        };
        if !same {
            cloud.restep_fiber(f, loads, &set.user[f], set.dt, set.flow)?;
            stepped[f].clear();
            if !zero {
                stepped[f].extend_from_slice(loads);
            }
        }
        self.displacements(cloud, t, x);
        Ok(())
    }

    /// The displacements of every slot over the step as it stands, into x, from `now` (the
    /// step's capsules as the fibres hold them: one read each from one array, where reading
    /// them from the fibres was a sixth of the linear solve's time at 10 000 fibres of the
    /// benchmark's box).
    fn all_displacements(&self, now: &[Capsule], x: &mut [Vec3]) {
        for (p, slot) in self.slots.iter().enumerate() {
            x[p] = point_displacement(&slot.capsule, &now[slot.index], slot.offset);
        }
    }

    /// The displacements of touched fibre t's slots over the step as it stands, into x.
    fn displacements(&self, cloud: &Cloud, t: usize, x: &mut [Vec3]) {
        let f = self.touched[t];
        for &p in self.fiber_slots(t) {
            let slot = &self.slots[p];
            let c0 = &slot.capsule;
            let now = cloud.capsule_now(f, c0.segment);
            x[p] = point_displacement(c0, &now, slot.offset);
        }
    }

    /// The change of the forces at slot p from the reference along each direction.
    fn amount(&self, p: usize, d: usize, s: &Solved, f_ref: &[f64], t_ref: &[Vec3]) -> f64 {
        let k = p / 2;
        let slot = &self.slots[p];
        let df = (slot.normal * (s.normal[k] - f_ref[k]) + (s.friction[k] - t_ref[k])) * slot.sign;
        df.dot(&direction(self.dirs, d, &slot.normal))
    }

    /// Finds every column the forces of `s` need (a slot whose force differs from the
    /// reference) that is not known yet (`measure_one`). `x_ref` the real displacements at
    /// the reference.
    #[allow(clippy::too_many_arguments)]
    fn measure(
        &mut self,
        cloud: &mut Cloud,
        set: &Setting,
        s: &Solved,
        f_ref: &[f64],
        t_ref: &[Vec3],
        x_ref: &[Vec3],
        stepped: &mut [Vec<SegmentLoad>],
        x: &mut [Vec3],
        group: &[usize],
    ) -> Result<(), Error> {
        for p in group.iter().flat_map(|&k| [2 * k, 2 * k + 1]) {
            for d in 0..self.dirs {
                if self.column(p, d).is_some() || self.amount(p, d, s, f_ref, t_ref) == 0.0 {
                    continue;
                }
                self.measure_one(cloud, set, (p, d), f_ref, t_ref, x_ref, stepped, x)?;
            }
        }
        Ok(())
    }

    /// The column of slot p and direction d (`measure`): from the response the fibre's free
    /// step kept, else measured by a step of the fibre with a probe force added to the
    /// reference loads; `x` scratch.
    #[allow(clippy::too_many_arguments)]
    fn measure_one(
        &mut self,
        cloud: &mut Cloud,
        set: &Setting,
        (p, d): (usize, usize),
        f_ref: &[f64],
        t_ref: &[Vec3],
        x_ref: &[Vec3],
        stepped: &mut [Vec<SegmentLoad>],
        x: &mut [Vec3],
    ) -> Result<(), Error> {
        let slot = self.slots[p];
        let t = slot.fiber;
        let c0 = &slot.capsule;
        let e = direction(self.dirs, d, &slot.normal);
        // From the response the fibre's free step kept, when it kept one: a solve with its
        // factors instead of a step.
        let mut data = std::mem::take(&mut self.column_data);
        let at = data.len();
        let points = self
            .fiber_slots(t)
            .iter()
            .map(|&q| (self.slots[q].capsule.segment, self.slots[q].offset));
        let kept = cloud.fibers[c0.fiber].point_force_response(
            (cloud.time, set.dt),
            (c0.segment, slot.offset),
            &e,
            points,
            &mut cloud.workspaces[0].response,
            &mut data,
        );
        let measured = if kept {
            Ok(())
        } else {
            let props = &cloud.fibers[c0.fiber].props[c0.segment];
            // A probe that moves the segment by about a hundredth of its diameter.
            let probe = 0.01 * props.diameter * props.viscous.trans_perp / set.dt;
            let mut l = Vec::new();
            self.loads(cloud, t, (f_ref, t_ref), &mut l);
            add_point_load(&mut l, c0, slot.offset, &(e * probe));
            let stepped = self.step_to(cloud, set, t, &l, stepped, x);
            if stepped.is_ok() {
                data.extend(
                    self.fiber_slots(t)
                        .iter()
                        .map(|&q| (x[q] - x_ref[q]) / probe),
                );
            }
            stepped
        };
        self.column_data = data;
        measured?;
        self.column_at[p * self.dirs + d] = at;
        Ok(())
    }

    /// The linear model's displacements at the forces of `s`, at every slot of the fibres of
    /// the contacts in `group` (every column needed measured, the other contacts on those
    /// fibres at their reference forces).
    fn model(
        &self,
        s: &Solved,
        f_ref: &[f64],
        t_ref: &[Vec3],
        x_ref: &[Vec3],
        x: &mut [Vec3],
        group: &[usize],
    ) {
        for p in group.iter().flat_map(|&k| [2 * k, 2 * k + 1]) {
            for &q in self.fiber_slots(self.slots[p].fiber) {
                x[q] = x_ref[q];
            }
        }
        for p in group.iter().flat_map(|&k| [2 * k, 2 * k + 1]) {
            for d in 0..self.dirs {
                let amount = self.amount(p, d, s, f_ref, t_ref);
                if amount == 0.0 {
                    continue;
                }
                let column = self.column(p, d).expect("a measured column");
                for (&q, r) in self.fiber_slots(self.slots[p].fiber).iter().zip(column) {
                    x[q] += r * amount;
                }
            }
        }
    }

    /// The trace of contact k's diagonal block of W (how its residual, normal and tangential,
    /// follows its own force; every column of its slots measured), m/N.
    fn trace(&self, k: usize) -> f64 {
        let mut sum = 0.0;
        for d in 0..self.dirs {
            let e = direction(self.dirs, d, &self.slots[2 * k].normal);
            let mut rel = Vec3::zeros();
            for p in [2 * k, 2 * k + 1] {
                let column = self.column(p, d).expect("a measured column");
                let sign = self.slots[p].sign;
                for (&q, r) in self.fiber_slots(self.slots[p].fiber).iter().zip(column) {
                    if q == 2 * k + 1 {
                        rel += r * sign;
                    } else if q == 2 * k {
                        rel -= r * sign;
                    }
                }
            }
            sum += rel.dot(&e);
        }
        sum
    }

    /// Column `j` of group's normal block of W (frictionless: one direction per slot): how
    /// the normal residual of each contact of the group follows contact `group[j]`'s normal
    /// force, m/N; `local` maps a contact to its place in the group (`usize::MAX` outside).
    /// Measures its slots' columns if they are not yet.
    #[allow(clippy::too_many_arguments)]
    fn normal_column(
        &mut self,
        cloud: &mut Cloud,
        set: &Setting,
        (f_ref, t_ref, x_ref): (&[f64], &[Vec3], &[Vec3]),
        stepped: &mut [Vec<SegmentLoad>],
        scratch: &mut [Vec3],
        (j, local): (usize, &[usize]),
        out: &mut [f64],
    ) -> Result<(), Error> {
        debug_assert_eq!(self.dirs, 1);
        out.fill(0.0);
        for p in [2 * j, 2 * j + 1] {
            if self.column(p, 0).is_none() {
                self.measure_one(cloud, set, (p, 0), f_ref, t_ref, x_ref, stepped, scratch)?;
            }
            let sign = self.slots[p].sign;
            let column = self.column(p, 0).expect("a measured column");
            for (&q, r) in self.fiber_slots(self.slots[p].fiber).iter().zip(column) {
                let i = local[q / 2];
                if i == usize::MAX {
                    continue;
                }
                // The residual is n.(x_b - x_a): the second slot counts up, the first down.
                let side = if q % 2 == 1 { 1.0 } else { -1.0 };
                out[i] += side * sign * r.dot(&self.slots[q].normal);
            }
        }
        Ok(())
    }

    /// The contacts that carry force or whose normal residual is below `tol`, in groups that
    /// share no fibre (union-find over the fibres), each in contact order.
    fn groups(&self, s: &Solved, residual: &[(f64, Vec3)], tol: f64) -> Vec<Vec<usize>> {
        let mut parent: Vec<usize> = (0..self.touched.len()).collect();
        fn root(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let active: Vec<usize> = (0..s.contacts.len())
            .filter(|&k| s.normal[k] > 0.0 || s.friction[k] != Vec3::zeros() || residual[k].0 < tol)
            .collect();
        for &k in &active {
            let (a, b) = (self.slots[2 * k].fiber, self.slots[2 * k + 1].fiber);
            let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
            if ra != rb {
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
        let mut slot_of = vec![usize::MAX; self.touched.len()];
        let mut groups: Vec<Vec<usize>> = Vec::new();
        for &k in &active {
            let r = root(&mut parent, self.slots[2 * k].fiber);
            if slot_of[r] == usize::MAX {
                slot_of[r] = groups.len();
                groups.push(Vec::new());
            }
            groups[slot_of[r]].push(k);
        }
        groups
    }
}

impl Cloud {
    /// Segment `i` of fibre `f` as a capsule now.
    pub(crate) fn capsule_now(&self, f: usize, i: usize) -> Capsule {
        let fiber = &self.fibers[f];
        let (st, p) = (&fiber.states[i], &fiber.props[i]);
        Capsule {
            centre: st.position,
            half_axis: st.axis() * p.half,
            radius: 0.5 * p.diameter,
            fiber: f,
            segment: i,
        }
    }

    /// The projected-gradient iteration on the fibres' linear responses (module docs), `start`
    /// the step's capsules at its start and `now` as the fibres hold them (none stepped again
    /// since `now` was read). Returns false when the linear model did not converge (the
    /// forces in `s` are then those it reached, the fibres stepped with them, for the
    /// iteration on real steps to go on).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn iterate_linear(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        (start, now): (&[Capsule], &[Capsule]),
        user: &[Vec<SegmentLoad>],
        tol: f64,
        members: &[usize],
        stepped: &mut [Vec<SegmentLoad>],
        s: &mut Solved,
        (cache, warm): (&mut Option<Delassus>, bool),
    ) -> Result<bool, Error> {
        let settings = self.params.contacts;
        let n = s.contacts.len();
        let friction_on = settings.static_friction > 0.0 || settings.kinetic_friction > 0.0;
        let set = Setting { dt, flow, user };
        let w = match cache {
            Some(w) => w,
            None => {
                let scratch = &mut self.contact_scratch;
                let buffers = std::mem::take(&mut scratch.model);
                cache.insert(Delassus::new(
                    s,
                    start,
                    friction_on,
                    &mut scratch.slot_counts,
                    buffers,
                ))
            }
        };
        // Touched fibres that hold the forces the solve starts with (an earlier round's): the
        // real state at them is where they are, and no fibre needs a step to find it.
        if warm && w.held.is_none() {
            let mut held = w.displacement_buffer();
            w.all_displacements(now, &mut held);
            w.held = Some(held);
        }
        // A fibre of the component stepped with contact loads in an earlier solve that has no
        // contact in this one goes back to its free step.
        for &f in members {
            if !stepped[f].is_empty() && w.touched.binary_search(&f).is_err() {
                let zero = vec![SegmentLoad::default(); self.fibers[f].len()];
                self.restep_fiber(f, &zero, &user[f], dt, flow)?;
                stepped[f].clear();
            }
        }
        let converged =
            |s: &Solved, residual: &[(f64, Vec3)], alpha: f64, tol: f64, group: &[usize]| {
                group
                    .iter()
                    .all(|&k| s.converged_at(k, residual[k], alpha, tol, &settings))
            };
        // The residuals from the slots' displacements.
        let residual_of =
            |s: &Solved, x: &[Vec3], residual: &mut [(f64, Vec3)], group: &[usize]| {
                for &k in group {
                    let c = &s.contacts[k];
                    let rel = x[2 * k + 1] - x[2 * k] + c.image_velocity * dt;
                    let rn = rel.dot(&c.normal);
                    residual[k] = (c.gap + rn - c.target, rel - c.normal * rn);
                }
            };
        let alpha0 = s.contacts.first().map_or(1.0, |c| {
            let p = &self.fibers[start[c.a].fiber].props[start[c.a].segment];
            0.5 * p.viscous.trans_perp / dt
        });
        // The per-contact buffers of the solves before (`ContactScratch::linear`): a large
        // component's are megabytes, mapped afresh and cleared by the kernel when allocated
        // anew (at 10 000 fibres of the benchmark's box a twentieth of the linear solve). Their
        // contents are left over, not cleared (at 100 000 fibres clearing them was a tenth):
        // every residual is written at each anchoring before one is read, and every
        // displacement of a fibre's slots by the model or a step of the fibre before they are
        // read.
        let (mut residual, mut x, mut scratch) = std::mem::take(&mut self.contact_scratch.linear);
        residual.resize(n, (0.0, Vec3::zeros()));
        for v in [&mut x, &mut scratch] {
            v.resize(2 * n, Vec3::zeros());
        }
        let mut passes = 0u32;
        let inner_tol = INNER_TOLERANCE * tol;
        let all: Vec<usize> = (0..n).collect();
        let mut converged_real = false;
        // The touched fibres whose forces may have changed since they were last stepped.
        let mut dirty = vec![true; w.touched.len()];
        // A fibre's contact loads, for each step of one.
        let mut l = Vec::new();
        // Held, or written whole at the first anchoring: the free step's displacements of every
        // slot, or every touched fibre stepped.
        let mut x_ref = match w.held.take() {
            Some(held) => {
                dirty.fill(false);
                held
            }
            None => w.displacement_buffer(),
        };
        for anchor in 0..=MAX_ANCHORS {
            // The first linear problem of a step is anchored at the free step (no contact
            // forces), which every touched fibre then holds already: that costs no step, where
            // anchoring at the forces of the step before (they start the solve all the same)
            // would step every fibre that carried force.
            let free = anchor == 0 && w.touched.iter().all(|&f| stepped[f].is_empty());
            let (f_ref, t_ref) = if free {
                // Every touched fibre holds its free step already.
                w.all_displacements(now, &mut x_ref);
                dirty.fill(false);
                residual_of(s, &x_ref, &mut residual, &all);
                (vec![0.0; n], vec![Vec3::zeros(); n])
            } else {
                // The real state at the present forces: the fibres of the groups solved at the
                // last anchoring are stepped again, the others hold their forces already and
                // `x_ref` is theirs.
                for (t, dirty) in dirty.iter_mut().enumerate() {
                    if *dirty {
                        w.loads(self, t, (&s.normal, &s.friction), &mut l);
                        w.step_to(self, &set, t, &l, stepped, &mut x_ref)?;
                        *dirty = false;
                    }
                }
                residual_of(s, &x_ref, &mut residual, &all);
                passes += 1;
                if converged(s, &residual, alpha0, tol, &all) {
                    if s.break_loose(&all, &residual, tol, &settings) {
                        dirty.fill(true);
                        continue;
                    }
                    converged_real = true;
                    break;
                }
                if anchor == MAX_ANCHORS {
                    break;
                }
                // The linear problem about the real state now.
                (s.normal.clone(), s.friction.clone())
            };
            // The contacts that carry force or are within the inner tolerance of their target,
            // in groups joined by the fibres they share: each group's linear problem is
            // independent of the others' (the contacts left out carry no force and are open;
            // one that a group's forces close is found by the real check, and joins at the
            // next anchoring). Each group iterates with its own step length.
            let groups = w.groups(s, &residual, inner_tol);
            let mut local = vec![usize::MAX; n];
            let mut inner = 0u32;
            let mut failed = false;
            for group in &groups {
                // A group that meets the tolerance at the real state keeps its forces: the
                // groups share no fibre, so its residuals do not depend on the others', and
                // its fibres need no step at the next anchoring.
                if !free
                    && converged(s, &residual, alpha0, tol, group)
                    && !s.break_loose(group, &residual, tol, &settings)
                {
                    continue;
                }
                let mut alpha = alpha0;
                let mut count = 0u32;
                if !friction_on && group.len() <= DIRECT_GROUP {
                    // A small frictionless group is solved directly on its block of W
                    // (`lcp.rs`): nearly dependent contacts, where the passes below crawl,
                    // are exact there. The passes go on from its answer if it failed or
                    // the answer misses the inner tolerance (it should not).
                    for (i, &k) in group.iter().enumerate() {
                        local[k] = i;
                    }
                    let m = group.len();
                    let mut column = |j: usize, out: &mut [f64]| {
                        w.normal_column(
                            self,
                            &set,
                            (&f_ref, &t_ref, &x_ref),
                            stepped,
                            &mut scratch,
                            (group[j], &local),
                            out,
                        )
                    };
                    // The residual at zero force: the reference's less W f_ref.
                    let mut q: Vec<f64> = group.iter().map(|&k| residual[k].0).collect();
                    let mut col = vec![0.0; m];
                    for (j, &k) in group.iter().enumerate() {
                        if f_ref[k] > 0.0 {
                            column(j, &mut col)?;
                            for i in 0..m {
                                q[i] -= col[i] * f_ref[k];
                            }
                        }
                    }
                    let mut f: Vec<f64> = group.iter().map(|&k| s.normal[k]).collect();
                    let direct = super::lcp::solve(&q, &mut f, 0.01 * inner_tol, &mut column)?;
                    for &k in group {
                        local[k] = usize::MAX;
                    }
                    if direct {
                        for (&k, &fk) in group.iter().zip(&f) {
                            s.normal[k] = fk;
                        }
                        w.model(s, &f_ref, &t_ref, &x_ref, &mut x, group);
                        residual_of(s, &x, &mut residual, group);
                        count += 1;
                    }
                }
                // After BB_PASSES passes without convergence (Barzilai-Borwein steps can
                // cycle on nearly dependent contacts, two points of one joint on one
                // segment) the group goes on with the fixed step 1 / trace(W), at most the
                // reciprocal of W's largest eigenvalue: projected gradient descent with it
                // decreases the error every pass.
                let mut fixed = false;
                loop {
                    if count == BB_PASSES && !fixed {
                        for p in group.iter().flat_map(|&k| [2 * k, 2 * k + 1]) {
                            for d in 0..w.dirs {
                                if w.column(p, d).is_none() {
                                    w.measure_one(
                                        self,
                                        &set,
                                        (p, d),
                                        &f_ref,
                                        &t_ref,
                                        &x_ref,
                                        stepped,
                                        &mut scratch,
                                    )?;
                                }
                            }
                        }
                        let trace: f64 = group.iter().map(|&k| w.trace(k)).sum();
                        if trace > 0.0 {
                            alpha = 1.0 / trace;
                            fixed = true;
                        }
                    }
                    if converged(s, &residual, alpha, inner_tol, group) {
                        if !s.break_loose(group, &residual, inner_tol, &settings) {
                            break;
                        }
                        w.measure(
                            self, &set, s, &f_ref, &t_ref, &x_ref, stepped, &mut x, group,
                        )?;
                        w.model(s, &f_ref, &t_ref, &x_ref, &mut x, group);
                        residual_of(s, &x, &mut residual, group);
                        continue;
                    }
                    if count >= settings.max_passes {
                        failed = true;
                        break;
                    }
                    count += 1;
                    let old: Vec<(f64, Vec3, (f64, Vec3))> = group
                        .iter()
                        .map(|&k| (s.normal[k], s.friction[k], residual[k]))
                        .collect();
                    for &k in group {
                        s.descend(k, alpha, residual[k], &settings);
                    }
                    w.measure(
                        self, &set, s, &f_ref, &t_ref, &x_ref, stepped, &mut x, group,
                    )?;
                    w.model(s, &f_ref, &t_ref, &x_ref, &mut x, group);
                    residual_of(s, &x, &mut residual, group);
                    // Barzilai-Borwein: alpha = s.s / s.y.
                    let (mut ss, mut sy) = (0.0, 0.0);
                    for (&k, (f0, t0, r0)) in group.iter().zip(&old) {
                        let dn = s.normal[k] - f0;
                        let dt_ = s.friction[k] - t0;
                        let yn = residual[k].0 - r0.0;
                        let yt = residual[k].1 - r0.1;
                        ss += dn * dn + dt_.norm_squared();
                        sy += dn * yn + dt_.dot(&yt);
                    }
                    if sy > 0.0 && ss > 0.0 && !fixed {
                        alpha = ss / sy;
                    }
                }
                for &k in group {
                    dirty[w.slots[2 * k].fiber] = true;
                    dirty[w.slots[2 * k + 1].fiber] = true;
                }
                inner = inner.max(count);
                if failed {
                    break;
                }
            }
            passes += inner;
            if failed {
                // The fibres to the forces reached, for the iteration on real steps.
                for t in 0..w.touched.len() {
                    w.loads(self, t, (&s.normal, &s.friction), &mut l);
                    w.step_to(self, &set, t, &l, stepped, &mut x_ref)?;
                }
                break;
            }
        }
        s.passes += passes;
        if converged_real {
            w.held = Some(x_ref);
        } else {
            w.spare = x_ref;
        }
        self.contact_scratch.linear = (residual, x, scratch);
        Ok(converged_real)
    }
}
