//! Finding the pairs of capsules closer than a cut-off: a cell list, linear in the number of
//! segments.
//!
//! Cells are at least `reach = 2 (largest half length + largest radius) + cut-off` wide, so two
//! capsules whose surfaces are closer than the cut-off have centres in the same or adjacent
//! cells. The capsules are sorted into the cells by a counting sort (O(M)); each cell then
//! looks at its own pairs and at the capsules of its neighbours (27, fewer distinct ones in a
//! box of fewer than 3 cells) that come after it, each pair of cells once. Within a cell the
//! capsules are in the order of their x, so that a capsule tests only the run of a
//! neighbour's capsules within its reach along x, and none of a neighbour further than that.
//! In a periodic box the cells wrap; in a Lees-Edwards box a cell next to the y faces looks at
//! five cells in x, shifted by the offset, on the other side (a superset of the three it
//! touches). Unbounded, the cells cover the bounding box of the centres, and are made wider if
//! there would be more than four cells per capsule (so the memory stays linear too).

use super::capsule::{boxes_apart, pair_geometry, Capsule, Closest};
use super::domain::ContactDomain;
use crate::Error;

/// A pair of capsules (indices into the list, `first < second`) closer than the cut-off.
pub type CapsulePair = (usize, usize);

/// The grid of cells.
struct Grid {
    n: [usize; 3],
    origin: [f64; 3],
    width: [f64; 3],
    periodic: bool,
}

impl Grid {
    fn index(&self, c: [usize; 3]) -> usize {
        (c[2] * self.n[1] + c[1]) * self.n[0] + c[0]
    }

    fn cell_of(&self, x: &crate::Vec3) -> [usize; 3] {
        let mut c = [0; 3];
        for k in 0..3 {
            // At 1 and above the cast truncates, which is the floor there: no library call.
            let q = (x[k] - self.origin[k]) / self.width[k];
            c[k] = if q.is_finite() && q >= 1.0 {
                (q as usize).min(self.n[k] - 1)
            } else {
                0
            };
        }
        c
    }
}

/// The minimum image of the separation of two points already wrapped into the box ([0, L)
/// along every edge), by comparisons (no rounding calls): the search's first, cheap test.
struct WrappedImage {
    size: [f64; 3],
    offset: f64,
    periodic: bool,
}

impl WrappedImage {
    fn new(domain: &ContactDomain, time: f64) -> WrappedImage {
        match domain {
            ContactDomain::Unbounded => WrappedImage {
                size: [f64::INFINITY; 3],
                offset: 0.0,
                periodic: false,
            },
            ContactDomain::Periodic(b) => WrappedImage {
                size: [b.size.x, b.size.y, b.size.z],
                offset: domain.shear_offset(time),
                periodic: true,
            },
        }
    }

    fn separation(&self, a: &crate::Vec3, b: &crate::Vec3) -> crate::Vec3 {
        let mut r = b - a;
        if !self.periodic {
            return r;
        }
        let [lx, ly, lz] = self.size;
        if r.y > 0.5 * ly {
            r.y -= ly;
            r.x -= self.offset;
        } else if r.y < -0.5 * ly {
            r.y += ly;
            r.x += self.offset;
        }
        while r.x > 0.5 * lx {
            r.x -= lx;
        }
        while r.x < -0.5 * lx {
            r.x += lx;
        }
        if r.z > 0.5 * lz {
            r.z -= lz;
        } else if r.z < -0.5 * lz {
            r.z += lz;
        }
        r
    }
}

/// How many cells of width at least `reach` fit along `length` (at least 1).
fn cells_along(length: f64, reach: f64) -> usize {
    ((length / reach).floor() as usize).max(1)
}

/// Every pair of capsules whose surfaces are closer than `cutoff` (m), neighbours along a chain
/// excluded, each pair once, in `pairs` (cleared first, sorted). Distances are between minimum images
/// in a periodic box at time `time`. A periodic box must be at least twice the reach (twice the
/// longest segment plus its diameter plus the cut-off) along every edge, so that no capsule
/// meets two images of another; else an error names the box.
pub fn find_pairs(
    capsules: &[Capsule],
    domain: &ContactDomain,
    time: f64,
    cutoff: f64,
    pairs: &mut Vec<CapsulePair>,
) -> Result<(), Error> {
    pairs.clear();
    search(
        capsules,
        domain,
        time,
        cutoff,
        Images::AsBruteForce,
        |pair, _| pairs.push(pair),
    )?;
    pairs.sort_unstable();
    Ok(())
}

/// The capsules sorted into the cells of a grid at least the reach wide (module docs).
struct Binned<'a> {
    capsules: &'a [Capsule],
    domain: &'a ContactDomain,
    time: f64,
    cutoff: f64,
    grid: Grid,
    /// Each capsule's cell.
    cell: Vec<[usize; 3]>,
    /// Cell k holds `by_cell[start[k]..start[k + 1]]`.
    start: Vec<usize>,
    /// What the first tests need of each capsule, in cell order ([`Entry`]). The candidates
    /// are then read from a few contiguous runs, not from all over the capsules (at 10 000
    /// fibres of the benchmark the first read of each candidate, missing the cache, was the
    /// largest single cost of the contacts' step in a profile).
    by_cell: Vec<Entry>,
    /// Each capsule's place in `by_cell`.
    place: Vec<usize>,
    /// The largest reach of a capsule, m.
    reach_max: f64,
    /// The largest extent of a capsule along each axis ([`Entry::extent`]), m.
    extent_max: crate::Vec3,
    image: WrappedImage,
    sheared: bool,
    /// The Lees-Edwards offset in whole cells.
    shift_cells: i64,
    /// With at least three cells along every edge (five along x in a Lees-Edwards box),
    /// each neighbour cell is one image of one cell, so a candidate's image is its cell's
    /// shift: the separation is a subtraction, no minimum image per candidate. (Any image
    /// within the reach is the minimum image: the edges are at least twice the reach.) In
    /// smaller boxes one cell can be a neighbour by two images, and each candidate takes its
    /// minimum image.
    by_shift: bool,
    /// How a pair's geometry is taken: with the image its cells give (by shift, when
    /// `by_shift`), the same as brute force's but for rounding (about 1e-16 of the box) and a
    /// minimum image less per pair found, or as brute force takes it.
    images: Images,
}

/// What the first tests need of a capsule: its index, its centre wrapped into the box, its
/// reach ([`Capsule::reach`]) and its extent along each axis ([`Capsule::extent`]).
#[derive(Clone, Copy, Debug)]
struct Entry {
    index: usize,
    centre: crate::Vec3,
    reach: f64,
    extent: crate::Vec3,
}

/// A cell next to another: its index, the shift that takes a centre in it to its image next to
/// the other, and its lower corner (unshifted).
#[derive(Clone, Copy, Debug)]
struct Neighbour {
    index: usize,
    shift: crate::Vec3,
    lower: crate::Vec3,
}

impl<'a> Binned<'a> {
    /// The capsules binned for pairs closer than `cutoff` at `time`, their geometry taken as
    /// `images` says (None: fewer than two capsules).
    fn new(
        capsules: &'a [Capsule],
        domain: &'a ContactDomain,
        time: f64,
        cutoff: f64,
        images: Images,
    ) -> Result<Option<Binned<'a>>, Error> {
        if capsules.len() < 2 {
            return Ok(None);
        }
        let reach_one = capsules.iter().map(Capsule::reach).fold(0.0, f64::max);
        let reach = 2.0 * reach_one + cutoff.max(0.0);
        if !(reach.is_finite() && reach > 0.0) {
            return Err(Error::invalid(
                "contact cut-off",
                reach,
                "a finite search distance > 0 m",
            ));
        }
        let offset = domain.shear_offset(time);
        let wrapped: Vec<crate::Vec3> = capsules
            .iter()
            .map(|c| domain.wrap(&c.centre, offset))
            .collect();
        let grid = match domain {
            ContactDomain::Periodic(b) => {
                if domain.shortest_edge() < 2.0 * reach {
                    return Err(Error::invalid(
                        "box.size",
                        format!("{:?}", b.size.as_slice()),
                        &format!(
                            "edges of at least twice the contact reach, {:e} m (the longest \
                             segment plus its diameter plus the cut-off, twice)",
                            2.0 * reach
                        ),
                    ));
                }
                let n = [0, 1, 2].map(|k| cells_along(b.size[k], reach));
                Grid {
                    n,
                    origin: [0.0; 3],
                    width: [0, 1, 2].map(|k| b.size[k] / n[k] as f64),
                    periodic: true,
                }
            }
            ContactDomain::Unbounded => {
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                for x in &wrapped {
                    for k in 0..3 {
                        lo[k] = lo[k].min(x[k]);
                        hi[k] = hi[k].max(x[k]);
                    }
                }
                let mut width = reach;
                let mut n = [0, 1, 2].map(|k| cells_along(hi[k] - lo[k], width));
                while n.iter().map(|&c| c as f64).product::<f64>() > 4.0 * capsules.len() as f64 {
                    width *= 2.0;
                    n = [0, 1, 2].map(|k| cells_along(hi[k] - lo[k], width));
                }
                Grid {
                    n,
                    origin: lo,
                    width: [0, 1, 2].map(|k| ((hi[k] - lo[k]) / n[k] as f64).max(width)),
                    periodic: false,
                }
            }
        };
        let cells = grid.n[0] * grid.n[1] * grid.n[2];
        // Counting sort of the capsules into the cells.
        let cell: Vec<[usize; 3]> = wrapped.iter().map(|x| grid.cell_of(x)).collect();
        let mut start = vec![0usize; cells + 1];
        for c in &cell {
            start[grid.index(*c) + 1] += 1;
        }
        for k in 0..cells {
            start[k + 1] += start[k];
        }
        let mut fill = start.clone();
        let mut place = vec![0usize; capsules.len()];
        let mut by_cell = vec![
            Entry {
                index: 0,
                centre: crate::Vec3::zeros(),
                reach: 0.0,
                extent: crate::Vec3::zeros(),
            };
            capsules.len()
        ];
        let mut extent_max = crate::Vec3::zeros();
        for (i, c) in cell.iter().enumerate() {
            let k = grid.index(*c);
            let capsule = &capsules[i];
            let extent = capsule.extent();
            extent_max = extent_max.sup(&extent);
            by_cell[fill[k]] = Entry {
                index: i,
                centre: wrapped[i],
                reach: capsule.reach(),
                extent,
            };
            fill[k] += 1;
        }
        // Each cell's capsules by their x, so that a capsule's candidates in a cell are the
        // run within its reach along x (`Binned::test`).
        for k in 0..cells {
            by_cell[start[k]..start[k + 1]]
                .sort_unstable_by(|a, b| a.centre.x.total_cmp(&b.centre.x));
        }
        for (at, e) in by_cell.iter().enumerate() {
            place[e.index] = at;
        }
        let sheared = matches!(domain, ContactDomain::Periodic(b) if b.shear_rate != 0.0);
        let shift_cells = if sheared {
            (domain.shear_offset(time) / grid.width[0]).floor() as i64
        } else {
            0
        };
        let by_shift = grid.n.iter().all(|&n| n >= 3) && (!sheared || grid.n[0] >= 5);
        Ok(Some(Binned {
            capsules,
            domain,
            time,
            cutoff,
            grid,
            cell,
            start,
            by_cell,
            place,
            reach_max: reach_one,
            extent_max,
            image: WrappedImage::new(domain, time),
            sheared,
            shift_cells,
            by_shift,
            images,
        }))
    }

    /// The cells next to cell `c` (itself included), each once, with the shift that takes a
    /// centre in it to its image next to `c`, in `out` (cleared first), by index.
    fn neighbours(&self, c: [usize; 3], out: &mut Vec<Neighbour>) {
        let grid = &self.grid;
        out.clear();
        for dz in -1i64..=1 {
            for dy in -1i64..=1 {
                let y = c[1] as i64 + dy;
                let crosses = y < 0 || y >= grid.n[1] as i64;
                // Across a Lees-Edwards face: five cells in x about the shifted one.
                let (x_from, x_to, x_shift) = if crosses && self.sheared {
                    let s = self.shift_cells;
                    (-2i64, 2i64, if y < 0 { s } else { -s })
                } else {
                    (-1, 1, 0)
                };
                for dx in x_from..=x_to {
                    let mut at = [c[0] as i64 + dx + x_shift, y, c[2] as i64 + dz];
                    let mut inside = true;
                    let mut shift = crate::Vec3::zeros();
                    for (k, (a, &n)) in at.iter_mut().zip(&grid.n).enumerate() {
                        let n = n as i64;
                        if (0..n).contains(a) {
                            continue;
                        }
                        if grid.periodic {
                            // Off the grid by a cell or by the Lees-Edwards shift: the integer
                            // division only then (three a neighbour were most of the cost of
                            // finding the neighbours).
                            let wrapped = a.rem_euclid(n);
                            shift[k] = ((*a - wrapped) / n) as f64 * self.image.size[k];
                            *a = wrapped;
                        } else {
                            inside = false;
                        }
                    }
                    // The image below the box is the top one moved back by the offset.
                    if self.sheared {
                        shift.x += (shift.y / self.image.size[1]) * self.image.offset;
                    }
                    if inside {
                        let at = at.map(|a| a as usize);
                        out.push(Neighbour {
                            index: grid.index(at),
                            shift,
                            lower: crate::Vec3::from_fn(|k, _| {
                                grid.origin[k] + at[k] as f64 * grid.width[k]
                            }),
                        });
                    }
                }
            }
        }
        // With three cells or more along every edge (five along x in a Lees-Edwards box) the
        // cells are distinct already; in smaller boxes one cell can come twice.
        if !self.by_shift {
            out.sort_unstable_by_key(|n| n.index);
            out.dedup_by_key(|n| n.index);
        }
    }

    /// Tests the pair of the capsule at `at_a` in cell order against the capsules of cell
    /// `cell` from place `first` on (in cell order, seen through its shift) and gives each
    /// closer than the cut-off to `found`, in capsule order, with its closest points; `skip`
    /// leaves a candidate out.
    fn test(
        &self,
        at_a: usize,
        cell: &Neighbour,
        first: usize,
        skip: impl Fn(usize) -> bool,
        found: &mut impl FnMut(CapsulePair, &Closest),
    ) {
        let own = self.by_cell[at_a];
        let (centre_a, own_reach) = (own.centre, own.reach);
        let cutoff = self.cutoff;
        // What every candidate's first tests share, taken out of the loop (the loop runs about
        // 100 times a capsule in the benchmark's box; the rounding moves by an ulp, within the
        // hair of the tests).
        let from = centre_a - cell.shift;
        let reach_a = own_reach + cutoff;
        // The half edges of the box about a's centre that holds every point closer than the
        // cut-off to it: a candidate whose box ([`Entry::extent`]) misses it is further.
        let box_a = own.extent.add_scalar(cutoff);
        let mut candidates = first.max(self.start[cell.index])..self.start[cell.index + 1];
        if self.by_shift {
            // The candidates' centres are in the cell, in the order of their x: a cell further
            // than the largest first-test distance is passed over, and of the others only the
            // run within it along x is tested (twice the hair of the test: what is left out
            // fails it after rounding too). In the benchmark's box (tools/bench-contacts.sh,
            // 1000 fibres, 30 steps) 9.7 of 20.6 million candidates were left to test with
            // the reaches alone: the contacts' step 1210 -> 1191 million instructions (20
            // steps). Along each axis the boxes bound it more tightly than the reaches.
            let reach = (reach_a + self.reach_max) * (1.0 + 2e-9);
            let bound = (box_a + self.extent_max) * (1.0 + 2e-9);
            let mut outside = 0.0;
            for k in 0..3 {
                let (lo, x) = (cell.lower[k], from[k]);
                let hi = lo + self.grid.width[k];
                let e = (lo - x).max(x - hi).max(0.0);
                if e > bound[k] {
                    return;
                }
                outside += e * e;
            }
            if outside > reach * reach {
                return;
            }
            let run = &self.by_cell[candidates.clone()];
            let lo = run.partition_point(|c| c.centre.x - from.x < -bound.x);
            let hi = run.partition_point(|c| c.centre.x - from.x <= bound.x);
            candidates = candidates.start + lo..candidates.start + hi.max(lo);
        }
        // A hair wider than the boxes: the exact test is the closest points'. The boxes first,
        // in a loop of their own: in the benchmark's box they leave about half of what the
        // reaches leave, for three comparisons, and most candidates stop there.
        let run = &self.by_cell[candidates];
        if self.by_shift {
            for candidate in run {
                let r = candidate.centre - from;
                if !boxes_apart(&r, &box_a, &candidate.extent) {
                    self.close(&own, candidate, r, &skip, found);
                }
            }
        } else {
            for candidate in run {
                let r = self.image.separation(&centre_a, &candidate.centre);
                if !boxes_apart(&r, &box_a, &candidate.extent) {
                    self.close(&own, candidate, r, &skip, found);
                }
            }
        }
    }

    /// The rest of [`Binned::test`] for a candidate whose box meets the capsule's (`r` the
    /// candidate's centre from the capsule's, seen through the cell's shift): the reaches,
    /// `skip`, the chain's neighbours, `could_touch`, then the closest points. Kept out of the
    /// boxes' loop, which then holds its values in registers.
    #[inline(never)]
    fn close(
        &self,
        own: &Entry,
        candidate: &Entry,
        r: crate::Vec3,
        skip: &impl Fn(usize) -> bool,
        found: &mut impl FnMut(CapsulePair, &Closest),
    ) {
        let cutoff = self.cutoff;
        let (i, j) = (own.index, candidate.index);
        let near = (own.reach + cutoff + candidate.reach) * (1.0 + 1e-9);
        if r.norm_squared() > near * near || skip(j) {
            return;
        }
        let (a, b) = (&self.capsules[i], &self.capsules[j]);
        if a.excluded(b) || !a.could_touch_reaching(b, &r, cutoff, (own.reach, candidate.reach)) {
            return;
        }
        // The pair in capsule order, its gap as brute force takes it (or with its cells'
        // image).
        let (lo, hi) = (i.min(j), i.max(j));
        let (c_lo, c_hi) = (&self.capsules[lo], &self.capsules[hi]);
        let separation = if self.images == Images::FromCells && self.by_shift {
            if i < j {
                r
            } else {
                -r
            }
        } else {
            self.domain
                .minimum_image(&(c_hi.centre - c_lo.centre), self.time)
        };
        let closest = Closest::of(c_lo, c_hi, separation);
        if closest.gap() < cutoff {
            found((lo, hi), &closest);
        }
    }
}

/// How a pair's geometry is taken (`Binned::images`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Images {
    /// With the minimum image of the raw separation, as brute force takes it (bit for bit).
    AsBruteForce,
    /// With the image the pair's cells give: the same but for rounding, for a Verlet list,
    /// whose gaps only order and bound (with a hair of 1e-9).
    FromCells,
}

/// The search of [`find_pairs`], each pair found (in capsule order, unsorted) given to `found`
/// with its closest points, taken as `images` says.
pub(crate) fn search(
    capsules: &[Capsule],
    domain: &ContactDomain,
    time: f64,
    cutoff: f64,
    images: Images,
    mut found: impl FnMut(CapsulePair, &Closest),
) -> Result<(), Error> {
    let Some(binned) = Binned::new(capsules, domain, time, cutoff, images)? else {
        return Ok(());
    };
    let cells = binned.start.len() - 1;
    let mut neighbours = Vec::with_capacity(45);
    for here in 0..cells {
        let (from, to) = (binned.start[here], binned.start[here + 1]);
        if from == to {
            continue;
        }
        binned.neighbours(binned.cell[binned.by_cell[from].index], &mut neighbours);
        // Cells are neighbours both ways (across a Lees-Edwards face too: cell x of the top
        // row sees x - shift +- 2 of the bottom one, which sees x + shift +- 2 of the top), so
        // each pair of cells is visited once, from the lower one, and a cell's own pairs once.
        neighbours.retain(|n| n.index >= here);
        for at_a in from..to {
            for n in &neighbours {
                let first = if n.index == here { at_a + 1 } else { 0 };
                binned.test(at_a, n, first, |_| false, &mut found);
            }
        }
    }
    Ok(())
}

/// The pairs closer than `cutoff` at `time` that have at least one capsule of `about`
/// (indices, ascending, `is_about` true for them), each once, given to `found` as
/// [`search`] gives them: the search about a few capsules, for the cost of sorting all into
/// the cells and of their neighbourhoods.
pub(crate) fn search_about(
    capsules: &[Capsule],
    domain: &ContactDomain,
    time: f64,
    cutoff: f64,
    (about, is_about): (&[usize], &[bool]),
    mut found: impl FnMut(CapsulePair, &Closest),
) -> Result<(), Error> {
    let Some(binned) = Binned::new(capsules, domain, time, cutoff, Images::AsBruteForce)? else {
        return Ok(());
    };
    let mut neighbours = Vec::with_capacity(45);
    // In the order of their cells, so that capsules about the same cells find them in the
    // cache (at 100 000 fibres of the benchmark's box, in the order of the capsules, the first
    // reads of the neighbour cells were a third of the search about the hot capsules). The
    // pairs found are the same in any order.
    let mut in_cells: Vec<(usize, usize)> = about
        .iter()
        .map(|&h| (binned.grid.index(binned.cell[h]), h))
        .collect();
    in_cells.sort_unstable();
    for &(_, h) in &in_cells {
        binned.neighbours(binned.cell[h], &mut neighbours);
        let at_h = binned.place[h];
        for n in &neighbours {
            // A pair of two such capsules is found from the first of them.
            let skip = |j: usize| j == h || (is_about[j] && j < h);
            binned.test(at_h, n, 0, skip, &mut found);
        }
    }
    Ok(())
}

/// Every pair by brute force, O(M^2): the reference for the tests.
pub fn find_pairs_brute_force(
    capsules: &[Capsule],
    domain: &ContactDomain,
    time: f64,
    cutoff: f64,
) -> Vec<CapsulePair> {
    let mut pairs = Vec::new();
    for i in 0..capsules.len() {
        for j in i + 1..capsules.len() {
            if !capsules[i].excluded(&capsules[j])
                && pair_geometry(&capsules[i], &capsules[j], domain, time).gap < cutoff
            {
                pairs.push((i, j));
            }
        }
    }
    pairs
}
