//! The constraint model's iteration on each fibre's linear response (`constraint.rs`).
//!
//! The fibre step is linear in its loads to within its own small non-linearity (the tension
//! correction, the sub-steps): the end-of-step displacement of a contact point is `x = x_ref +
//! W (F - F_ref)`, W the block of the fibre's mobility over the step between its contact
//! points (the Delassus operator's block). Its columns are measured when first needed (a
//! contact point whose force leaves zero), by stepping the fibre once per such point and force
//! direction (the normal without friction, the three axes with it), and kept for the search's
//! solves; the projected-gradient passes run on `x_ref + W (F - F_ref)`: each pass costs
//! O(contacts), not a fibre step, and a contact that never carries force costs no step. When the linear problem has converged the touched
//! fibres are stepped with its forces, the real residuals checked with the tolerance the
//! iteration on real steps uses (`Cloud::iterate`), and if they miss it the model is anchored
//! again at the real state (`x_ref`, `F_ref` the present ones, W kept) and solved again. A
//! model that does not converge within `MAX_ANCHORS` gives the forces it reached to the
//! iteration on real steps, which goes on from there.

use super::capsule::Capsule;
use super::constraint::{point_displacement, Contact, Solved};
use crate::cloud::Cloud;
use crate::{Error, FlowField, SegmentLoad, Vec3};

/// Anchorings of the linear model at the real state before giving up on it.
const MAX_ANCHORS: usize = 20;

/// The linear model's tolerance, as a fraction of the real one: what the fibre step's
/// non-linearity adds is then within the rest.
const INNER_TOLERANCE: f64 = 0.25;

/// One end of a contact on its fibre.
#[derive(Clone, Copy, Debug)]
struct Slot {
    capsule: usize,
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
    /// Per touched fibre, its slots.
    fiber_slots: Vec<Vec<usize>>,
    /// Per slot p and direction d, `columns[p * dirs + d]`: the displacement of each slot of
    /// p's fibre (in `fiber_slots` order) per unit force along d at p, m/N; None until needed.
    columns: Vec<Option<Vec<Vec3>>>,
    /// Force directions per slot: 1 (the contact's normal) or 3 (x, y, z).
    dirs: usize,
}

/// What the steps of one solve share.
struct Setting<'a> {
    dt: f64,
    flow: &'a dyn FlowField,
    start: &'a [Capsule],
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
    fn new(s: &Solved, start: &[Capsule], friction: bool) -> Delassus {
        let mut touched: Vec<usize> = s
            .contacts
            .iter()
            .flat_map(|c| [start[c.a].fiber, start[c.b].fiber])
            .collect();
        touched.sort_unstable();
        touched.dedup();
        let mut slots = Vec::with_capacity(2 * s.contacts.len());
        let mut fiber_slots = vec![Vec::new(); touched.len()];
        for c in &s.contacts {
            for (capsule, offset, sign) in [(c.a, c.offset_a, -1.0), (c.b, c.offset_b, 1.0)] {
                let t = touched
                    .binary_search(&start[capsule].fiber)
                    .expect("a touched fibre");
                fiber_slots[t].push(slots.len());
                slots.push(Slot {
                    capsule,
                    offset,
                    sign,
                    normal: c.normal,
                    fiber: t,
                });
            }
        }
        let dirs = if friction { 3 } else { 1 };
        Delassus {
            columns: vec![None; slots.len() * dirs],
            touched,
            slots,
            fiber_slots,
            dirs,
        }
    }

    /// The contact loads of touched fibre t for the forces (normal, friction) of every contact.
    fn loads(
        &self,
        cloud: &Cloud,
        t: usize,
        start: &[Capsule],
        normal: &[f64],
        friction: &[Vec3],
    ) -> Vec<SegmentLoad> {
        let mut l = vec![SegmentLoad::default(); cloud.fibers[self.touched[t]].len()];
        for &p in &self.fiber_slots[t] {
            let k = p / 2;
            let slot = &self.slots[p];
            let force = (slot.normal * normal[k] + friction[k]) * slot.sign;
            add_point_load(&mut l, &start[slot.capsule], slot.offset, &force);
        }
        l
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
        for &p in &self.fiber_slots[t] {
            let slot = &self.slots[p];
            let c0 = &set.start[slot.capsule];
            let now = cloud.capsule_now(f, c0.segment);
            x[p] = point_displacement(c0, &now, slot.offset);
        }
        Ok(())
    }

    /// The change of the forces at slot p from the reference along each direction.
    fn amount(&self, p: usize, d: usize, s: &Solved, f_ref: &[f64], t_ref: &[Vec3]) -> f64 {
        let k = p / 2;
        let slot = &self.slots[p];
        let df = (slot.normal * (s.normal[k] - f_ref[k]) + (s.friction[k] - t_ref[k])) * slot.sign;
        df.dot(&direction(self.dirs, d, &slot.normal))
    }

    /// Measures every column the forces of `s` need (a slot whose force differs from the
    /// reference) that is not measured yet: a step of its fibre with a probe force added to
    /// the reference loads. `x_ref` the real displacements at the reference.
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
    ) -> Result<(), Error> {
        for p in 0..self.slots.len() {
            for d in 0..self.dirs {
                if self.columns[p * self.dirs + d].is_some()
                    || self.amount(p, d, s, f_ref, t_ref) == 0.0
                {
                    continue;
                }
                self.measure_one(cloud, set, (p, d), f_ref, t_ref, x_ref, stepped, x)?;
            }
        }
        Ok(())
    }

    /// Measures the column of slot p and direction d (`measure`); `x` scratch.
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
        let c0 = &set.start[slot.capsule];
        let props = &cloud.fibers[c0.fiber].props[c0.segment];
        // A probe that moves the segment by about a hundredth of its diameter.
        let probe = 0.01 * props.diameter * props.viscous.trans_perp / set.dt;
        let mut l = self.loads(cloud, t, set.start, f_ref, t_ref);
        let e = direction(self.dirs, d, &slot.normal);
        add_point_load(&mut l, c0, slot.offset, &(e * probe));
        self.step_to(cloud, set, t, &l, stepped, x)?;
        let column = self.fiber_slots[t]
            .iter()
            .map(|&q| (x[q] - x_ref[q]) / probe)
            .collect();
        self.columns[p * self.dirs + d] = Some(column);
        Ok(())
    }

    /// The linear model's displacements at the forces of `s` (every column needed measured).
    fn model(&self, s: &Solved, f_ref: &[f64], t_ref: &[Vec3], x_ref: &[Vec3], x: &mut [Vec3]) {
        x.copy_from_slice(x_ref);
        for p in 0..self.slots.len() {
            for d in 0..self.dirs {
                let amount = self.amount(p, d, s, f_ref, t_ref);
                if amount == 0.0 {
                    continue;
                }
                let column = self.columns[p * self.dirs + d]
                    .as_ref()
                    .expect("a measured column");
                for (&q, r) in self.fiber_slots[self.slots[p].fiber].iter().zip(column) {
                    x[q] += r * amount;
                }
            }
        }
    }
}

impl Cloud {
    /// Segment `i` of fibre `f` as a capsule now.
    fn capsule_now(&self, f: usize, i: usize) -> Capsule {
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

    /// The projected-gradient iteration on the fibres' linear responses (module docs).
    /// Returns false when the linear model did not converge (the forces in `s` are then those
    /// it reached, the fibres stepped with them, for the iteration on real steps to go on).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn iterate_linear(
        &mut self,
        dt: f64,
        flow: &dyn FlowField,
        start: &[Capsule],
        user: &[Vec<SegmentLoad>],
        tol: f64,
        stepped: &mut [Vec<SegmentLoad>],
        s: &mut Solved,
        cache: &mut Option<Delassus>,
    ) -> Result<bool, Error> {
        let settings = self.params.contacts;
        let n = s.contacts.len();
        let friction_on = settings.static_friction > 0.0 || settings.kinetic_friction > 0.0;
        let set = Setting {
            dt,
            flow,
            start,
            user,
        };
        let w = cache.get_or_insert_with(|| Delassus::new(s, start, friction_on));
        // A fibre stepped with contact loads in an earlier search that has no contact in this
        // one goes back to its free step.
        for f in 0..stepped.len() {
            if !stepped[f].is_empty() && w.touched.binary_search(&f).is_err() {
                let zero = vec![SegmentLoad::default(); self.fibers[f].len()];
                self.restep_fiber(f, &zero, &user[f], dt, flow)?;
                stepped[f].clear();
            }
        }
        let bound = |c: &Contact| {
            if c.sliding {
                settings.kinetic_friction
            } else {
                settings.static_friction
            }
        };
        let project = |c: &Contact, f: f64, t: Vec3| -> (f64, Vec3) {
            let f = f.max(0.0);
            let t = t - c.normal * t.dot(&c.normal);
            let r = bound(c) * f;
            let m = t.norm();
            (f, if m > r { t * (r / m) } else { t })
        };
        let converged = |s: &Solved, residual: &[(f64, Vec3)], alpha: f64, tol: f64| -> bool {
            s.contacts.iter().enumerate().all(|(k, c)| {
                let (rn, u) = residual[k];
                let f = s.normal[k];
                let normal_ok = rn >= -tol && (rn <= tol || f <= alpha * tol);
                let t = s.friction[k];
                let r = bound(c) * f;
                let friction_ok = if r <= 0.0 {
                    true
                } else if t.norm() < r * (1.0 - 1e-9) {
                    u.norm() <= tol
                } else {
                    (u + t * (u.norm() / t.norm())).norm() <= tol
                };
                normal_ok && friction_ok
            })
        };
        // A sticking contact that slips at its static bound breaks loose.
        let break_loose = |s: &mut Solved, residual: &[(f64, Vec3)], tol: f64| -> bool {
            let mut broke = false;
            for (k, (c, res)) in s.contacts.iter_mut().zip(residual).enumerate() {
                let r = settings.static_friction * s.normal[k];
                if !c.sliding
                    && r > 0.0
                    && s.friction[k].norm() >= r * (1.0 - 1e-9)
                    && res.1.norm() > tol
                {
                    c.sliding = true;
                    broke = true;
                }
            }
            if broke {
                for k in 0..s.contacts.len() {
                    let (f, t) = project(&s.contacts[k], s.normal[k], s.friction[k]);
                    s.normal[k] = f;
                    s.friction[k] = t;
                }
            }
            broke
        };
        // The residuals from the slots' displacements.
        let residual_of = |s: &Solved, x: &[Vec3], residual: &mut [(f64, Vec3)]| {
            for (k, c) in s.contacts.iter().enumerate() {
                let rel = x[2 * k + 1] - x[2 * k] + c.image_velocity * dt;
                let rn = rel.dot(&c.normal);
                residual[k] = (c.gap + rn - c.target, rel - c.normal * rn);
            }
        };
        let mut alpha = s.contacts.first().map_or(1.0, |c| {
            let p = &self.fibers[start[c.a].fiber].props[start[c.a].segment];
            0.5 * p.viscous.trans_perp / dt
        });
        let mut residual = vec![(0.0f64, Vec3::zeros()); n];
        let mut x_ref = vec![Vec3::zeros(); 2 * n];
        let mut x = vec![Vec3::zeros(); 2 * n];
        let mut passes = 0u32;
        let inner_tol = INNER_TOLERANCE * tol;
        let mut converged_real = false;
        for anchor in 0..=MAX_ANCHORS {
            // The real state at the present forces.
            for t in 0..w.touched.len() {
                let l = w.loads(self, t, start, &s.normal, &s.friction);
                w.step_to(self, &set, t, &l, stepped, &mut x_ref)?;
            }
            residual_of(s, &x_ref, &mut residual);
            passes += 1;
            if converged(s, &residual, alpha, tol) {
                if break_loose(s, &residual, tol) {
                    continue;
                }
                converged_real = true;
                break;
            }
            if anchor == MAX_ANCHORS {
                break;
            }
            // The linear problem about the real state now.
            let f_ref = s.normal.clone();
            let t_ref = s.friction.clone();
            let mut inner = 0u32;
            loop {
                if converged(s, &residual, alpha, inner_tol) {
                    if !break_loose(s, &residual, inner_tol) {
                        break;
                    }
                    w.measure(self, &set, s, &f_ref, &t_ref, &x_ref, stepped, &mut x)?;
                    w.model(s, &f_ref, &t_ref, &x_ref, &mut x);
                    residual_of(s, &x, &mut residual);
                    continue;
                }
                if inner >= settings.max_passes {
                    break;
                }
                inner += 1;
                let old_normal = s.normal.clone();
                let old_friction = s.friction.clone();
                let old_residual = residual.clone();
                for (k, &(rn, u)) in old_residual.iter().enumerate() {
                    let (f, t) = project(
                        &s.contacts[k],
                        s.normal[k] - alpha * rn,
                        s.friction[k] - u * alpha,
                    );
                    s.normal[k] = f;
                    s.friction[k] = t;
                }
                w.measure(self, &set, s, &f_ref, &t_ref, &x_ref, stepped, &mut x)?;
                w.model(s, &f_ref, &t_ref, &x_ref, &mut x);
                residual_of(s, &x, &mut residual);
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
            passes += inner;
            if inner >= settings.max_passes {
                // The fibres to the forces reached, for the iteration on real steps.
                for t in 0..w.touched.len() {
                    let l = w.loads(self, t, start, &s.normal, &s.friction);
                    w.step_to(self, &set, t, &l, stepped, &mut x_ref)?;
                }
                break;
            }
        }
        s.passes += passes;
        Ok(converged_real)
    }
}
