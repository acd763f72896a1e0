//! The cost of contacts per segment-step (tools/bench-contacts.sh): a dense periodic box in
//! simple shear (Lees-Edwards), fibres of 5 segments, L/d = 50, at the crowding number
//! N = (2/3) phi (L/d)^2 = 60 (about 3.6 segment pairs per fibre within the search's cut-off),
//! straight fibres placed at random without overlaps (seeded), step `g dt = 0.02`, one thread.
//! The same box is stepped with contacts off (the fibre step alone) and with the constraint
//! model; printed per segment-step: the fibre step alone, and with contacts its free step,
//! the search, the solve, the total: the CPU time of the thread, split in proportion to the
//! wall-clock timers of `ContactStepSummary`.
//!
//! `bench_contacts FIBRES [STEPS] [WARMUP] [CROWDING]` (defaults: 20 steps after 10 of warm-up,
//! N = 60).
use fiberfoam_core::contacts::{pair_geometry, Capsule, ContactDomain, PeriodicBox};
use fiberfoam_core::{AnalyticFlow, Cloud, CloudParams, ContactModel, Contacts, FiberSpec, Vec3};
use std::f64::consts::PI;
use std::time::Instant;

/// SplitMix64 in [0, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
    fn isotropic(&mut self) -> Vec3 {
        let z = 2.0 * self.next() - 1.0;
        let phi = 2.0 * PI * self.next();
        let s = (1.0 - z * z).sqrt();
        Vec3::new(s * phi.cos(), s * phi.sin(), z)
    }
}

const SEGMENTS: usize = 5;
const D: f64 = 1e-5;
const LENGTH: f64 = 50.0 * D;

fn capsules_of(centre: &Vec3, dir: &Vec3, fiber: usize, out: &mut Vec<Capsule>) {
    for i in 0..SEGMENTS {
        out.push(Capsule {
            centre: centre + dir * (LENGTH * (i as f64 - 2.0) / SEGMENTS as f64),
            half_axis: dir * (0.5 * LENGTH / SEGMENTS as f64),
            radius: 0.5 * D,
            fiber,
            segment: i,
        });
    }
}

/// Centres and directions of `fibres` straight fibres without overlaps in the box, placed one
/// after the other: a fibre that overlaps one placed before is drawn again (the placed
/// segments binned by their centres, cells at least two reaches wide).
fn placement(fibres: usize, domain: &ContactDomain, size: &Vec3) -> Vec<(Vec3, Vec3)> {
    let mut rng = Rng(2024);
    let reach = 0.5 * LENGTH / SEGMENTS as f64 + 0.5 * D;
    let n = [0, 1, 2].map(|k| ((size[k] / (2.0 * reach)).floor() as i64).max(1));
    let bin = |x: &Vec3| -> [i64; 3] {
        [0, 1, 2].map(|k| ((x[k].rem_euclid(size[k]) / size[k] * n[k] as f64) as i64).min(n[k] - 1))
    };
    let index = |c: [i64; 3]| -> usize {
        let w = [0, 1, 2].map(|k| c[k].rem_euclid(n[k]) as usize);
        (w[2] * n[1] as usize + w[1]) * n[0] as usize + w[0]
    };
    let mut bins: Vec<Vec<Capsule>> = vec![Vec::new(); (n[0] * n[1] * n[2]) as usize];
    let mut out = Vec::with_capacity(fibres);
    let mut new = Vec::new();
    while out.len() < fibres {
        let c = Vec3::new(
            rng.next() * size.x,
            rng.next() * size.y,
            rng.next() * size.z,
        );
        let p = rng.isotropic();
        new.clear();
        capsules_of(&c, &p, out.len(), &mut new);
        let clear = new.iter().all(|a| {
            let at = bin(&a.centre);
            (-1..=1).all(|dz| {
                (-1..=1).all(|dy| {
                    (-1..=1).all(|dx| {
                        bins[index([at[0] + dx, at[1] + dy, at[2] + dz])]
                            .iter()
                            .all(|b| pair_geometry(a, b, domain, 0.0).gap > 0.0)
                    })
                })
            })
        });
        if clear {
            for a in &new {
                bins[index(bin(&a.centre))].push(*a);
            }
            out.push((c, p));
        }
    }
    out
}

/// The CPU time of this thread so far, s (Linux: /proc/thread-self/schedstat; NaN elsewhere).
fn thread_cpu() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns * 1e-9)
}

struct Figures {
    step: f64,
    cpu: f64,
    free: f64,
    search: f64,
    solve: f64,
    passes: f64,
    solves: f64,
    components: f64,
    largest: f64,
    forces: f64,
    searches: f64,
    searches_about: f64,
    touching: f64,
    min_gap: f64,
    /// Steps taken in parts (warm-up included: the instruction count covers it).
    split: f64,
}

fn run(
    model: ContactModel,
    start: &[(Vec3, Vec3)],
    domain: ContactDomain,
    steps: usize,
    warmup: usize,
) -> Figures {
    let params = CloudParams {
        threads: 1,
        contacts: Contacts {
            model,
            static_friction: 0.0,
            kinetic_friction: 0.0,
            ..Contacts::default()
        },
        ..CloudParams::default()
    };
    let mut cloud = Cloud::new(params).expect("the parameters");
    cloud.set_contact_domain(domain).expect("the box");
    for (c, p) in start {
        let mut spec = FiberSpec::straight(SEGMENTS, LENGTH, D);
        spec.centre = *c;
        spec.direction = *p;
        cloud.add_fiber(&spec).expect("a fibre");
    }
    let g = 1.0;
    let flow = AnalyticFlow::Shear { shear_rate: g };
    let dt = 0.02 / g;
    let mut f = Figures {
        step: 0.0,
        cpu: 0.0,
        free: 0.0,
        search: 0.0,
        solve: 0.0,
        passes: 0.0,
        solves: 0.0,
        components: 0.0,
        largest: 0.0,
        forces: 0.0,
        searches: 0.0,
        searches_about: 0.0,
        touching: 0.0,
        min_gap: f64::INFINITY,
        split: 0.0,
    };
    for k in 0..warmup + steps {
        let (t, cpu) = (Instant::now(), thread_cpu());
        cloud.step(dt, &flow).expect("a step");
        let elapsed = t.elapsed().as_secs_f64();
        let cpu = thread_cpu() - cpu;
        if cloud.contact_step_summary().contact_substeps > 1 {
            f.split += 1.0;
        }
        if k < warmup {
            continue;
        }
        let s = cloud.contact_step_summary();
        f.step += elapsed;
        f.cpu += cpu;
        f.free += s.free_step_seconds;
        f.search += s.search_seconds;
        f.solve += s.solve_seconds;
        f.passes += s.passes as f64;
        f.solves += s.solves as f64;
        f.components += s.components as f64;
        f.largest = f.largest.max(s.largest_component as f64);
        f.forces += s.pairs as f64;
        f.searches += s.cell_searches as f64;
        f.searches_about += s.searches_about as f64;
        if model != ContactModel::None {
            let census = cloud.contact_census().expect("the census");
            f.touching += census.touching as f64;
            f.min_gap = f.min_gap.min(census.min_gap);
        }
    }
    let segment_steps = (steps * start.len() * SEGMENTS) as f64;
    // The wall-clock split scaled to the CPU time (the machine may be shared).
    let scale = if f.cpu.is_finite() && f.step > 0.0 {
        f.cpu / f.step
    } else {
        1.0
    };
    Figures {
        step: f.step * scale / segment_steps,
        cpu: scale,
        free: f.free * scale / segment_steps,
        search: f.search * scale / segment_steps,
        solve: f.solve * scale / segment_steps,
        passes: f.passes / steps as f64,
        solves: f.solves / steps as f64,
        components: f.components / steps as f64,
        largest: f.largest,
        forces: 2.0 * f.forces / (steps * start.len()) as f64,
        searches: f.searches / steps as f64,
        searches_about: f.searches_about / steps as f64,
        touching: 2.0 * f.touching / (steps * start.len()) as f64,
        min_gap: f.min_gap,
        split: f.split,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let number = |k: usize, default: usize| -> usize {
        args.get(k).map_or(default, |a| {
            a.parse().unwrap_or_else(|_| {
                eprintln!("usage: bench_contacts FIBRES [STEPS] [WARMUP] [CROWDING]");
                std::process::exit(2)
            })
        })
    };
    let fibres = number(0, 1000);
    let steps = number(1, 20).max(1);
    let warmup = number(2, 10);
    let crowding = number(3, 60) as f64;
    let phi = 1.5 * crowding / 2500.0;
    let volume = fibres as f64 * PI / 4.0 * D * D * LENGTH / phi;
    let edge = volume.cbrt();
    let size = Vec3::new(edge, edge, edge);
    let domain = ContactDomain::Periodic(PeriodicBox {
        size,
        shear_rate: 1.0,
    });
    let t = Instant::now();
    let start = placement(fibres, &domain, &size);
    let placed = t.elapsed().as_secs_f64();
    let off = run(ContactModel::None, &start, domain, steps, warmup);
    let on = run(ContactModel::Constraint, &start, domain, steps, warmup);
    let us = 1e6;
    println!(
        "{fibres} fibres of {SEGMENTS} segments, N = {crowding}, box {:.1} d, {steps} steps of \
         g dt = 0.02 after {warmup} (placed in {placed:.1} s)",
        edge / D
    );
    println!(
        "  CPU time of the thread per segment-step, split by the wall-clock timers (CPU / wall \
         {:.2} off, {:.2} on)",
        off.cpu, on.cpu
    );
    println!(
        "  fibre step alone (contacts off)   {:9.3} us per segment-step",
        off.step * us
    );
    println!(
        "  with contacts: free step          {:9.3} us",
        on.free * us
    );
    println!(
        "                 search             {:9.3} us",
        on.search * us
    );
    println!(
        "                 solve              {:9.3} us",
        on.solve * us
    );
    println!(
        "                 total              {:9.3} us",
        on.step * us
    );
    println!(
        "  contacts (search + solve) / fibre step alone: {:.2}",
        (on.search + on.solve) / off.step
    );
    println!(
        "  cell-list searches per step {:.2}, searches about the capsules that moved too far {:.2}",
        on.searches, on.searches_about
    );
    println!(
        "  components with contacts per step {:.1} (the largest {} fibres); solves of a pair \
         list per step {:.2} (the fibre whose components took most)",
        on.components, on.largest, on.solves
    );
    println!(
        "  per fibre: {:.2} touching pairs (gap < 1e-2 d), {:.2} contact points with force; \
         passes per step {:.1}, smallest gap {:.2e} d; steps taken in parts {} (of {})",
        on.touching,
        on.forces,
        on.passes,
        on.min_gap / D,
        on.split,
        warmup + steps
    );
}
