//! Contacts between fibres (`contacts/`, docs/contacts.md): the pair list against brute
//! force, contact counts against Onsager's excluded volume, two fibres crossing in shear
//! against the hard-contact result, Coulomb friction (a fibre pulled along a held one, and the
//! capstan), the repulsive model's step limit, and a dense sheared box that never overlaps and
//! never tunnels.

use fiberfoam_core::contacts::{
    find_pairs, find_pairs_brute_force, pair_geometry, Capsule, ContactDomain, PairList,
    PeriodicBox,
};
use fiberfoam_core::{
    AnalyticFlow, Cloud, CloudParams, Constraint, ContactModel, Contacts, Error, FiberSpec, Mat3,
    RememberedContact, SegmentLoad, SegmentState, Vec3,
};
use std::collections::HashMap;
use std::f64::consts::PI;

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
    fn planar(&mut self) -> Vec3 {
        let phi = PI * self.next();
        Vec3::new(phi.cos(), phi.sin(), 0.0)
    }
    fn in_box(&mut self, size: &Vec3) -> Vec3 {
        Vec3::new(
            self.next() * size.x,
            self.next() * size.y,
            self.next() * size.z,
        )
    }
}

fn capsules(rng: &mut Rng, m: usize, size: &Vec3, l: f64, d: f64, planar: bool) -> Vec<Capsule> {
    (0..m)
        .map(|k| {
            let dir = if planar {
                rng.planar()
            } else {
                rng.isotropic()
            };
            Capsule {
                centre: rng.in_box(size),
                half_axis: dir * (0.5 * l),
                radius: 0.5 * d,
                fiber: k / 3,
                segment: k % 3,
            }
        })
        .collect()
}

/// The cell list finds exactly the pairs brute force finds (no pair missed, none extra),
/// unbounded, periodic and Lees-Edwards at several offsets, for cut-offs 0 to 2 d.
#[test]
fn pair_list_equals_brute_force() {
    let mut rng = Rng(7);
    let d = 1.0;
    let l = 6.0;
    let size = Vec3::new(31.0, 27.0, 29.0);
    for (case, domain) in [
        ContactDomain::Unbounded,
        ContactDomain::Periodic(PeriodicBox {
            size,
            shear_rate: 0.0,
        }),
        ContactDomain::Periodic(PeriodicBox {
            size,
            shear_rate: 0.37,
        }),
    ]
    .iter()
    .enumerate()
    {
        for (k, time) in [0.0, 1.3, 2.9, 17.7].iter().enumerate() {
            let caps = capsules(&mut rng, 900, &size, l, d, k % 2 == 1);
            for cutoff in [0.0, 0.5 * d, 2.0 * d] {
                let mut list = Vec::new();
                find_pairs(&caps, domain, *time, cutoff, &mut list).unwrap();
                list.sort_unstable();
                let brute = find_pairs_brute_force(&caps, domain, *time, cutoff);
                assert!(!brute.is_empty());
                assert_eq!(list, brute, "domain {case}, time {time}, cut-off {cutoff}");
            }
        }
    }
}

/// One step of the Verlet lists' tests: every capsule carried by the shear `(g y, 0, 0)` over
/// `dt`, then its centre and each end moved at random within a ball of radius `moves(i)`, its
/// length `l` kept.
fn shear_and_move(
    caps: &mut [Capsule],
    rng: &mut Rng,
    (shear, dt): (f64, f64),
    l: f64,
    moves: &dyn Fn(usize) -> f64,
) {
    for (i, c) in caps.iter_mut().enumerate() {
        let mut ball = || loop {
            let v = Vec3::new(rng.next(), rng.next(), rng.next()) * 2.0 - Vec3::new(1.0, 1.0, 1.0);
            if v.norm() <= 1.0 {
                return v;
            }
        };
        let step = moves(i);
        c.centre.x += shear * c.centre.y * dt;
        c.half_axis.x += shear * c.half_axis.y * dt;
        c.centre += ball() * step;
        c.half_axis = (c.half_axis + ball() * step).normalize() * (0.5 * l);
    }
}

/// What a run of the Verlet list's tests saw: the whole searches, the steps without one (and of
/// those, the steps with a search about capsules that moved too far), and the pairs `counted`
/// that came within the cut-off on those steps.
struct VerletRun {
    searches: u64,
    held: usize,
    held_about: usize,
    newcomers: usize,
}

/// The box of the Verlet lists' tests: 600 capsules (l = 6 d) in a 31 x 27 x 29 d box, a list
/// at cut-off 0.5 d with a skin of 1 d, 40 steps of `shear_and_move` (g dt = 0.01 in a
/// Lees-Edwards box, from t = 1.3), the list's pairs within the cut-off equal to brute force's
/// at every step.
fn run_verlet_list(
    rng: &mut Rng,
    domain: &ContactDomain,
    moves: &dyn Fn(usize) -> f64,
    counted: &dyn Fn(&(usize, usize)) -> bool,
) -> VerletRun {
    let (d, l) = (1.0, 6.0);
    let size = Vec3::new(31.0, 27.0, 29.0);
    let (cutoff, skin, dt) = (0.5 * d, 1.0 * d, 0.01 / VERLET_SHEAR);
    let shear = match domain {
        ContactDomain::Periodic(b) => b.shear_rate,
        ContactDomain::Unbounded => 0.0,
    };
    let mut caps = capsules(rng, 600, &size, l, d, false);
    let mut time = 1.3;
    let mut list = PairList::new();
    let mut pairs = Vec::new();
    list.find(&caps, domain, time, cutoff, skin, &mut pairs)
        .unwrap();
    let first: std::collections::HashSet<_> = pairs.iter().copied().collect();
    let mut run = VerletRun {
        searches: 0,
        held: 0,
        held_about: 0,
        newcomers: 0,
    };
    for step in 0..40 {
        shear_and_move(&mut caps, rng, (shear, dt), l, moves);
        time += dt;
        let (searches, about) = (list.searches(), list.searches_about());
        list.find(&caps, domain, time, cutoff, skin, &mut pairs)
            .unwrap();
        let brute = find_pairs_brute_force(&caps, domain, time, cutoff);
        assert_eq!(pairs, brute, "{domain:?}, step {step}");
        if list.searches() == searches {
            run.held += 1;
            if list.searches_about() > about {
                run.held_about += 1;
            }
            run.newcomers += pairs
                .iter()
                .filter(|p| !first.contains(p) && counted(p))
                .count();
        }
    }
    run.searches = list.searches();
    run
}

/// The shear rate of the Verlet lists' tests' Lees-Edwards box, 1/s.
const VERLET_SHEAR: f64 = 0.37;

/// The Verlet list (`contacts/verlet.rs`) stays complete while it says it covers the pairs,
/// in the box of `run_verlet_list` with random moves of up to 0.05 d of the centre and of each
/// end a step, unbounded, periodic and Lees-Edwards (images shifted). At every step the list's
/// pairs within the cut-off equal brute force's exactly, whether it held (no whole search) or
/// searched again; it must hold for some steps with pairs that came within the cut-off after
/// the build, and search again before the bound would let a pair through.
#[test]
fn verlet_list_stays_complete_without_rebuild() {
    let mut rng = Rng(11);
    let size = Vec3::new(31.0, 27.0, 29.0);
    for (case, shear_rate) in [None, Some(0.0), Some(VERLET_SHEAR)]
        .into_iter()
        .enumerate()
    {
        let domain = shear_rate.map_or(ContactDomain::Unbounded, |shear_rate| {
            ContactDomain::Periodic(PeriodicBox { size, shear_rate })
        });
        let run = run_verlet_list(&mut rng, &domain, &|_| 0.05, &|_| true);
        let (held, newcomers) = (run.held, run.newcomers);
        eprintln!("verlet, domain {case}: held {held} of 40 steps, {newcomers} pairs came within the cut-off meanwhile, {} searches", run.searches);
        assert!(held >= 3, "domain {case}: held {held} steps");
        assert!(
            newcomers > 0,
            "domain {case}: no pair came closer while the list held"
        );
        assert!(held < 40, "domain {case}: never searched again");
    }
}

/// The search about the capsules that moved too far (`contacts/verlet.rs`): in the box of
/// `run_verlet_list`, 3 % of the capsules (every 33rd) move by up to 0.4 d a step and the
/// others by up to 0.01 d, unbounded and Lees-Edwards. At every step the pairs within the
/// cut-off equal brute force's exactly; the fast capsules are searched about while the list
/// holds for the others (fewer whole searches than steps, searches about on steps the list
/// held), and some pairs of a fast capsule came within the cut-off meanwhile.
#[test]
fn verlet_list_searches_about_capsules_that_moved_too_far() {
    let mut rng = Rng(23);
    let size = Vec3::new(31.0, 27.0, 29.0);
    for (case, shear_rate) in [None, Some(VERLET_SHEAR)].into_iter().enumerate() {
        let domain = shear_rate.map_or(ContactDomain::Unbounded, |shear_rate| {
            ContactDomain::Periodic(PeriodicBox { size, shear_rate })
        });
        let fast = |i: usize| i.is_multiple_of(33);
        let moves = |i: usize| if fast(i) { 0.4 } else { 0.01 };
        let run = run_verlet_list(&mut rng, &domain, &moves, &|p| fast(p.0) || fast(p.1));
        let (held_about, newcomers) = (run.held_about, run.newcomers);
        eprintln!(
            "search about, domain {case}: {} whole searches in 40 steps, {held_about} steps \
             held with a search about the fast capsules, {newcomers} of their pairs new",
            run.searches
        );
        assert!(held_about >= 5, "domain {case}: {held_about} steps");
        assert!(run.searches < 40, "domain {case}: searched every step");
        assert!(newcomers > 0, "domain {case}: no fast capsule came closer");
    }
}

/// The pairs brute force finds whose gap is below the sum of the two capsules' shares.
fn brute_force_with_shares(
    caps: &[Capsule],
    domain: &ContactDomain,
    time: f64,
    shares: &[f64],
) -> Vec<(usize, usize)> {
    let widest = 2.0 * shares.iter().fold(0.0, |a: f64, &b| a.max(b));
    find_pairs_brute_force(caps, domain, time, widest)
        .into_iter()
        .filter(|&(a, b)| {
            pair_geometry(&caps[a], &caps[b], domain, time).gap < shares[a] + shares[b]
        })
        .collect()
}

/// Shares of the cut-off (`PairList::find_each`, `PairList::widen`): in the box of
/// `run_verlet_list` with random moves of up to 0.1 d a step (0.4 d for every 33rd capsule, which
/// turn hot: searched about, and widened against), each capsule with its own share
/// of 0.05 to 0.45 d, drawn again every step, unbounded and Lees-Edwards. At every step the
/// pairs found equal brute force's with the same shares exactly, their geometry is the
/// closest points' of the pair, and after every 7th capsule's share grows by up to 0.5 d
/// (a later round of the contacts) the widened pairs equal brute force's with the new shares.
/// The list must hold (no whole search) on some steps, and the widening find pairs.
#[test]
fn verlet_list_with_shares_equals_brute_force() {
    let mut rng = Rng(31);
    let (d, l) = (1.0, 6.0);
    let size = Vec3::new(31.0, 27.0, 29.0);
    let (skin, dt) = (1.0 * d, 0.01 / VERLET_SHEAR);
    for (case, shear_rate) in [None, Some(VERLET_SHEAR)].into_iter().enumerate() {
        let domain = shear_rate.map_or(ContactDomain::Unbounded, |shear_rate| {
            ContactDomain::Periodic(PeriodicBox { size, shear_rate })
        });
        let mut caps = capsules(&mut rng, 600, &size, l, d, false);
        let mut list = PairList::new();
        let mut pairs = Vec::new();
        let (mut time, mut held, mut gained) = (1.3, 0, 0);
        for step in 0..30 {
            if step > 0 {
                shear_and_move(
                    &mut caps,
                    &mut rng,
                    (shear_rate.unwrap_or(0.0), dt),
                    l,
                    &|i| if i % 33 == 0 { 0.4 } else { 0.1 },
                );
                time += dt;
            }
            let mut shares: Vec<f64> = (0..caps.len())
                .map(|_| (0.05 + 0.4 * rng.next()) * d)
                .collect();
            let searches = list.searches();
            list.find_each(&caps, &domain, time, &shares, skin, &mut pairs)
                .unwrap();
            if step > 0 && list.searches() == searches {
                held += 1;
            }
            let same_as_brute_force =
                |pairs: &[(usize, usize)], list: &PairList, shares: &[f64]| {
                    assert_eq!(
                        pairs,
                        brute_force_with_shares(&caps, &domain, time, shares),
                        "domain {case}, step {step}"
                    );
                    for (&(a, b), g) in pairs.iter().zip(list.geometry()) {
                        assert_eq!(*g, pair_geometry(&caps[a], &caps[b], &domain, time));
                    }
                };
            same_as_brute_force(&pairs, &list, &shares);
            let before = pairs.len();
            let about: Vec<usize> = (0..caps.len()).step_by(7).collect();
            for &h in &about {
                shares[h] += 0.5 * d * rng.next();
            }
            list.widen(&caps, &domain, time, &shares, &about, &mut pairs)
                .unwrap();
            same_as_brute_force(&pairs, &list, &shares);
            gained += pairs.len() - before;
        }
        eprintln!(
            "shares, domain {case}: held {held} of 29 steps, {gained} pairs gained by widening"
        );
        assert!(held >= 3, "domain {case}: held {held} steps");
        assert!(held < 29, "domain {case}: never searched again");
        assert!(gained > 0, "domain {case}: widening found no pair");
    }
}

/// Onsager: two capsules of length l and diameter D overlap in an excluded volume
/// `(4 pi / 3) D^3 + 2 pi D^2 l + 2 D l^2 <|sin g|>`, `<|sin g|>` = pi/4 isotropic, 2/pi planar.
/// M capsules placed at random in a periodic box of volume V give `M (M - 1) / 2 V_ex / V`
/// overlapping pairs on average: 4 samples of about 3000 pairs each agree within 4 standard
/// errors (sqrt of the count, about 3.6 %).
#[test]
fn contact_counts_equal_the_excluded_volume() {
    let d = 1.0;
    let l = 5.0;
    let size = Vec3::new(37.0, 37.0, 37.0);
    let domain = ContactDomain::Periodic(PeriodicBox {
        size,
        shear_rate: 0.0,
    });
    let m = 2000;
    for (planar, sin_mean) in [(false, PI / 4.0), (true, 2.0 / PI)] {
        let v_ex = 4.0 * PI / 3.0 * d * d * d + 2.0 * PI * d * d * l + 2.0 * d * l * l * sin_mean;
        let samples = 4;
        let expected =
            samples as f64 * (m * (m - 1)) as f64 / 2.0 * v_ex / (size.x * size.y * size.z);
        let mut rng = Rng(11 + planar as u64);
        let mut count = 0usize;
        for _ in 0..samples {
            let mut caps = capsules(&mut rng, m, &size, l, d, planar);
            for (k, c) in caps.iter_mut().enumerate() {
                c.fiber = k;
                c.segment = 0;
            }
            let mut list = Vec::new();
            find_pairs(&caps, &domain, 0.0, 0.0, &mut list).unwrap();
            count += list.len();
        }
        let sigma = expected.sqrt();
        eprintln!(
            "excluded volume, planar {planar}: {count} pairs against {expected:.1} \
             ({:+.2} standard errors)",
            (count as f64 - expected) / sigma
        );
        assert!((count as f64 - expected).abs() < 4.0 * sigma);
    }
}

fn contact_params(model: ContactModel, static_friction: f64, kinetic_friction: f64) -> CloudParams {
    CloudParams {
        contacts: Contacts {
            model,
            static_friction,
            kinetic_friction,
            ..Contacts::default()
        },
        ..CloudParams::default()
    }
}

/// Two straight fibres along the vorticity axis z in the shear v = (g y, 0, 0), their axes
/// `h = d / 2` apart in y, frictionless. Hard contact (derived in docs/contacts.md): while
/// touching, the relative position r = d (cos t, sin t) slides on the circle |r| = d with
/// `dt/dtime = -g sin^2 t`, so cot t = X / Y grows at the rate g: contact lasts
/// `sqrt(d^2 - h^2) / (g h)` and ends at Y = d, which the fibres keep: the final offset in y is
/// d. Measured: the offset within 1 % of d, the contact time within 3 steps.
#[test]
fn crossing_fibres_in_shear_end_one_diameter_apart() {
    let d = 2e-5;
    let length = 4e-4;
    let g = 1.0;
    let h = 0.5 * d;
    // A tolerance of 1e-5 d: a contact may push up to the tolerance further than it must in a
    // step, and this adds up over the 173 steps of the contact (1.7e-3 d at most).
    let mut params = contact_params(ContactModel::Constraint, 0.0, 0.0);
    params.contacts.tolerance = 1e-5;
    let mut cloud = Cloud::new(params).unwrap();
    for (x, y) in [(-2.0 * d, 0.5 * h), (2.0 * d, -0.5 * h)] {
        let mut spec = FiberSpec::straight(4, length, d);
        spec.direction = Vec3::z();
        spec.centre = Vec3::new(x, y, 0.0);
        cloud.add_fiber(&spec).unwrap();
    }
    let flow = AnalyticFlow::Shear { shear_rate: g };
    let dt = 0.01 / g;
    let (mut first, mut last) = (None, None);
    let mut min_gap = f64::INFINITY;
    for k in 0..1200 {
        cloud.step(dt, &flow).unwrap();
        if cloud.contact_step_summary().pairs > 0 {
            first.get_or_insert(k);
            last = Some(k);
        }
        min_gap = min_gap.min(cloud.contact_census().unwrap().min_gap);
    }
    let centre = |f: usize| {
        let s = cloud.segments(f).unwrap();
        s.iter().map(|s| s.position).sum::<Vec3>() / s.len() as f64
    };
    let offset = centre(0).y - centre(1).y;
    let contact_time = (last.unwrap() - first.unwrap() + 1) as f64 * dt;
    let expected = (d * d - h * h).sqrt() / (g * h);
    eprintln!(
        "crossing: offset {:.5} d (1 expected), contact {contact_time:.4} s against \
         {expected:.4} s, smallest gap {:.2e} d",
        offset / d,
        min_gap / d
    );
    assert!((offset / d - 1.0).abs() < 0.01);
    assert!((contact_time - expected).abs() <= 3.0 * dt);
    assert!(min_gap >= -1e-3 * d);
}

/// A fibre of 4 segments (fibre 0) lying on a held one of 1 (fibre 1), both along x and
/// touching: the set-up of the friction and restart tests.
fn fibre_on_a_held_one(model: ContactModel, mu_s: f64, mu_k: f64, length: f64, d: f64) -> Cloud {
    let mut cloud = Cloud::new(contact_params(model, mu_s, mu_k)).unwrap();
    let (top, held) = top_and_held(length, d);
    cloud.add_fiber(&top).unwrap();
    cloud.add_fiber(&held).unwrap();
    cloud
}

/// The two fibres of [`fibre_on_a_held_one`]: a free one (4 segments) one diameter above a
/// clamped one (1 segment), both along x.
fn top_and_held(length: f64, d: f64) -> (FiberSpec, FiberSpec) {
    let mut top = FiberSpec::straight(4, length, d);
    top.centre = Vec3::new(0.0, d, 0.0);
    let mut held = FiberSpec::straight(1, length, d);
    held.constraint = Constraint::Clamped { segment: 0 };
    (top, held)
}

/// The loads on the 4 segments of [`fibre_on_a_held_one`]'s upper fibre: pressed down with
/// `press` and pulled along x with `pull` in all, N.
fn pressed_and_pulled(press: f64, pull: f64) -> Vec<SegmentLoad> {
    vec![
        SegmentLoad {
            force: Vec3::new(pull / 4.0, -press / 4.0, 0.0),
            torque: Vec3::zeros(),
        };
        4
    ]
}

/// A fibre lying on a held one (both along x, touching), pressed down with N and pulled along
/// its axis with P. Below the static limit (P = 0.35 N < 0.4 N) it stays: its centre moves less
/// than 1e-3 of what it would slide freely. Above (P = 0.5 N), it slides at the speed of a free
/// fibre pulled with P - mu_k N = 0.2 N, within 1 %.
#[test]
fn friction_sticks_below_the_static_limit_and_slides_at_the_kinetic_one() {
    let d = 2e-5;
    let length = 1e-3;
    let (mu_s, mu_k) = (0.4, 0.3);
    let press = 1e-6;
    let dt = 2e-3;
    let steps = 100;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let pulled = |model: ContactModel, pull: f64, pressed: bool| {
        let mut cloud = fibre_on_a_held_one(model, mu_s, mu_k, length, d);
        let n = if pressed { press } else { 0.0 };
        cloud
            .set_external_loads(0, &pressed_and_pulled(n, pull))
            .unwrap();
        let x0 = cloud.segments(0).unwrap()[0].position.x;
        // A transient of 20 steps, then the speed over the rest.
        for _ in 0..20 {
            cloud.step(dt, &flow).unwrap();
        }
        let x1 = cloud.segments(0).unwrap()[0].position.x;
        for _ in 20..steps {
            cloud.step(dt, &flow).unwrap();
        }
        let x2 = cloud.segments(0).unwrap()[0].position.x;
        let census = cloud.contact_census().unwrap();
        (
            x2 - x0,
            (x2 - x1) / ((steps - 20) as f64 * dt),
            census.min_gap,
        )
    };
    let (_, free_speed, _) = pulled(ContactModel::None, (0.5 - mu_k) * press, false);
    let (_, free_stuck, _) = pulled(ContactModel::None, 0.35 * press, false);
    let (stuck, _, gap) = pulled(ContactModel::Constraint, 0.35 * press, true);
    let (_, sliding, gap2) = pulled(ContactModel::Constraint, 0.5 * press, true);
    eprintln!(
        "friction: stuck moved {:.3e} of the free slide; sliding {sliding:.6e} m/s against \
         {free_speed:.6e} ({:+.3} %); gaps {:.2e} d, {:.2e} d",
        stuck / (free_stuck * steps as f64 * dt),
        100.0 * (sliding / free_speed - 1.0),
        gap / d,
        gap2 / d
    );
    assert!(stuck.abs() < 1e-3 * free_stuck * steps as f64 * dt);
    assert!((sliding / free_speed - 1.0).abs() < 0.01);
    assert!(gap >= -1e-3 * d && gap2 >= -1e-3 * d);
}

/// The repulsive model: two parallel one-segment fibres pressed together settle at a steady gap at half its
/// step limit (over the last 100 of 2000 steps the gap varies by less than 1e-4 d, and no
/// change of the gap alternates in sign, as an unstable explicit step's would), and a step above the limit
/// is refused with an error naming it, the cloud unchanged.
#[test]
fn repulsive_model_is_stable_below_its_limit_and_refused_above() {
    let d = 2e-5;
    let length = 1e-3;
    let params = CloudParams {
        contacts: Contacts {
            model: ContactModel::Repulsive,
            shear_rate: 1.0,
            ..Contacts::default()
        },
        ..CloudParams::default()
    };
    let mut cloud = Cloud::new(params).unwrap();
    for y in [0.0, 1.05 * d] {
        let mut spec = FiberSpec::straight(1, length, d);
        spec.centre = Vec3::new(0.0, y, 0.0);
        cloud.add_fiber(&spec).unwrap();
    }
    let press = 1e-5;
    for (f, sign) in [(0usize, 1.0), (1, -1.0)] {
        let loads = vec![
            SegmentLoad {
                force: Vec3::new(0.0, sign * press, 0.0),
                torque: Vec3::zeros(),
            };
            1
        ];
        cloud.set_external_loads(f, &loads).unwrap();
    }
    let limit = cloud.contact_step_limit().unwrap();
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let gap = |c: &Cloud| c.contact_census().unwrap().min_gap;
    let mut gaps = Vec::new();
    for _ in 0..2000 {
        cloud.step(0.5 * limit, &flow).unwrap();
        gaps.push(gap(&cloud));
    }
    let tail = &gaps[1900..];
    let spread = tail.iter().cloned().fold(f64::NEG_INFINITY, f64::max)
        - tail.iter().cloned().fold(f64::INFINITY, f64::min);
    // An unstable explicit step would alternate: successive changes of opposite sign.
    let alternating = gaps
        .windows(3)
        .filter(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0 && (w[2] - w[1]).abs() > 1e-9 * d)
        .count();
    eprintln!(
        "repulsive: limit {limit:e} s, settled gap {:.4} d (spread of the last 100 steps \
         {:.1e} d, {alternating} alternating changes)",
        tail[99] / d,
        spread / d
    );
    assert!(spread < 1e-4 * d && tail[99] > 0.0 && alternating == 0);
    let before = cloud.segments(0).unwrap().to_vec();
    let refused = cloud.step(1.5 * limit, &flow);
    assert!(
        matches!(refused, Err(Error::Contacts { .. })),
        "{refused:?}"
    );
    assert_eq!(cloud.segments(0).unwrap(), &before[..]);
}

/// A dense sheared box: `fibres` fibres of 5 segments, L/d = 50, at the crowding number
/// N = (2/3) phi (L/d)^2 = 60, in a Lees-Edwards box, placed at random (overlaps and all).
/// The fibres of the dense box (L = 50 d, d = 10 um, 5 segments, N = 60, seed 2024), placed at
/// random, without overlaps when `separate`; and the box's edges.
fn dense_box_fibres(fibres: usize, separate: bool) -> (Vec<FiberSpec>, Vec3) {
    let d = 1e-5;
    let length = 50.0 * d;
    let crowding = 60.0;
    let phi = 1.5 * crowding / 2500.0;
    let volume = fibres as f64 * PI / 4.0 * d * d * length / phi;
    let edge = volume.cbrt();
    let size = Vec3::new(edge, edge, edge);
    let domain = ContactDomain::Periodic(PeriodicBox {
        size,
        shear_rate: 1.0,
    });
    let mut rng = Rng(2024);
    let mut placed: Vec<Capsule> = Vec::new();
    let mut specs = Vec::with_capacity(fibres);
    for f in 0..fibres {
        loop {
            let mut spec = FiberSpec::straight(5, length, d);
            spec.centre = rng.in_box(&size);
            spec.direction = rng.isotropic();
            let new: Vec<Capsule> = (0..5)
                .map(|i| Capsule {
                    centre: spec.centre + spec.direction * (length * (i as f64 - 2.0) / 5.0),
                    half_axis: spec.direction * (0.1 * length),
                    radius: 0.5 * d,
                    fiber: f,
                    segment: i,
                })
                .collect();
            // Without overlaps: a new fibre that overlaps a placed one is drawn again.
            let clear = !separate
                || new.iter().all(|a| {
                    placed
                        .iter()
                        .all(|b| pair_geometry(a, b, &domain, 0.0).gap > 0.0)
                });
            if clear {
                placed.extend(new);
                specs.push(spec);
                break;
            }
        }
    }
    (specs, size)
}

/// After 20 steps (the start's overlaps halve every step), for `strain` strain units: the
/// smallest gap, and the pairs that passed through each other (the sign of
/// (p_i x p_j).(x_j - x_i) at interior closest points, axes at least 0.1 rad from parallel,
/// flipping between steps). Returns (overlaps at the start, smallest gap / d, pass-throughs).
fn dense_box(
    fibres: usize,
    strain: f64,
    model: ContactModel,
    separate: bool,
) -> (usize, f64, usize) {
    let d = 1e-5;
    let length = 50.0 * d;
    let g = 1.0;
    let (specs, size) = dense_box_fibres(fibres, separate);
    let mut cloud = Cloud::new(contact_params(model, 0.0, 0.0)).unwrap();
    cloud
        .set_contact_domain(ContactDomain::Periodic(PeriodicBox {
            size,
            shear_rate: g,
        }))
        .unwrap();
    for spec in &specs {
        cloud.add_fiber(spec).unwrap();
    }
    let start = cloud.contact_census().unwrap().overlapping;
    let flow = AnalyticFlow::Shear { shear_rate: g };
    let dt = 0.02 / g;
    let steps = (strain / (g * dt)).ceil() as usize;
    let domain = *cloud.contact_domain();
    let mut signs: HashMap<(usize, usize, usize, usize), f64> = HashMap::new();
    let (mut min_gap, mut through) = (f64::INFINITY, 0);
    for k in 0..20 + steps {
        cloud.step(dt, &flow).unwrap();
        if k < 20 {
            continue;
        }
        let mut caps = Vec::new();
        for f in 0..cloud.fiber_count() {
            for (i, s) in cloud.segments(f).unwrap().iter().enumerate() {
                caps.push(Capsule {
                    centre: s.position,
                    half_axis: s.axis() * (0.1 * length),
                    radius: 0.5 * d,
                    fiber: f,
                    segment: i,
                });
            }
        }
        let mut pairs = Vec::new();
        find_pairs(&caps, &domain, cloud.time(), d, &mut pairs).unwrap();
        let mut next = HashMap::with_capacity(pairs.len());
        for &(a, b) in &pairs {
            let (ca, cb) = (&caps[a], &caps[b]);
            let geo = pair_geometry(ca, cb, &domain, cloud.time());
            min_gap = min_gap.min(geo.gap);
            let (la, lb) = (ca.half_axis.norm(), cb.half_axis.norm());
            let cross = (ca.half_axis / la).cross(&(cb.half_axis / lb));
            if cross.norm() < 0.1 || geo.offset_first.abs() >= la || geo.offset_second.abs() >= lb {
                continue;
            }
            let between = geo.separation + cb.half_axis * (geo.offset_second / lb)
                - ca.half_axis * (geo.offset_first / la);
            let sign = cross.dot(&between).signum();
            let key = (ca.fiber, ca.segment, cb.fiber, cb.segment);
            if signs.get(&key).is_some_and(|&s| s != sign) {
                through += 1;
            }
            next.insert(key, sign);
        }
        signs = next;
    }
    (start, min_gap / d, through)
}

/// 500 fibres at N = 60, placed without overlaps, over 1 strain unit with the constraint
/// model: no gap below -1e-3 d, no pass-through; with contacts off, both fail. The full 1000
/// strain units: `cargo test --release -p fiberfoam-core --test contacts -- --ignored
/// dense_box_1000` (long: not run yet).
#[test]
fn dense_sheared_box_never_overlaps_nor_tunnels() {
    let (start, gap, through) = dense_box(500, 1.0, ContactModel::Constraint, true);
    eprintln!(
        "dense box: {start} overlaps at the start; then smallest gap {gap:.3e} d, {through} \
         pass-throughs"
    );
    assert_eq!(start, 0);
    assert!(gap >= -1e-3, "smallest gap {gap} d");
    assert_eq!(through, 0);
    let (_, gap, through) = dense_box(500, 1.0, ContactModel::None, true);
    eprintln!("dense box, contacts off: smallest gap {gap:.3e} d, {through} pass-throughs");
    assert!(gap < -1e-3 && through > 0);
}

/// Overlaps at the start are pushed apart: 100 fibres at N = 60 placed at random (about 240
/// overlapping pairs), after the 20 steps of the warm-up (each halves the overlaps) and 0.4
/// strain units more, no gap is below -1e-3 d and nothing passed through.
#[test]
fn overlaps_at_the_start_are_pushed_apart() {
    let (start, gap, through) = dense_box(100, 0.4, ContactModel::Constraint, false);
    eprintln!(
        "random start: {start} overlaps at the start; after 20 steps smallest gap {gap:.3e} d, \
         {through} pass-throughs"
    );
    assert!(start > 100);
    assert!(gap >= -1e-3, "smallest gap {gap} d");
    assert_eq!(through, 0);
}

/// The full run of the issue: 1000 strain units (long; run by hand, see above).
#[test]
#[ignore]
fn dense_box_1000_strain_units() {
    let (start, gap, through) = dense_box(500, 1000.0, ContactModel::Constraint, true);
    eprintln!("dense box 1000: {start} overlaps at the start; smallest gap {gap:.3e} d, {through} pass-throughs");
    assert!(gap >= -1e-3);
    assert_eq!(through, 0);
}

/// With contacts on, a step in parts (`Cloud::begin_step`) is refused and leaves the cloud as
/// it was, since the contacts are solved over whole steps; `Cloud::step` goes on.
#[test]
fn begin_step_is_refused_with_contacts_on() {
    let mut cloud = Cloud::new(contact_params(ContactModel::Constraint, 0.0, 0.0)).unwrap();
    cloud
        .add_fiber(&FiberSpec::straight(5, 5e-4, 1e-5))
        .unwrap();
    let before = cloud.segments(0).unwrap().to_vec();
    assert!(cloud.begin_step(1e-3).is_err());
    assert_eq!(cloud.segments(0).unwrap(), &before[..]);
    assert_eq!(cloud.time(), 0.0);
    let flow = AnalyticFlow::Shear { shear_rate: 1.0 };
    cloud.step(1e-3, &flow).unwrap();
    assert!(cloud.time() > 0.0);
}

/// A belt of free hinges (E = 0, bending resists nothing), diameter d, wrapped half round
/// (theta = pi) a held fibre of radius 25 d along z, in a fluid at rest: `m` segments
/// circumscribe the contact circle (radius R = 25.5 d, each touching at its middle, turning
/// by pi / m at the joints between them and pi / 2m at the tails), with straight tails of 8
/// segments along -y. The end of the tail at -x is held back with T2 = 1e-6 N along -y, that
/// at +x pulled with `ratio` T2 along -y. Returns the cloud (the belt fibre 0, the held one
/// fibre 1), the belt's segments and its segment length.
fn capstan_belt(m: usize, mu: f64, ratio: f64) -> (Cloud, usize, f64) {
    let d = CAPSTAN_D;
    let radius = 25.5 * d;
    let alpha = PI / m as f64;
    let l = 2.0 * radius * (0.5 * alpha).tan();
    let tail = 8;
    let n = 2 * tail + m;
    let heading = |psi: f64| Vec3::new(psi.sin(), psi.cos(), 0.0);
    let mut centres = Vec::with_capacity(n);
    let mut axes = Vec::with_capacity(n);
    let first = {
        let phi = PI - 0.5 * alpha;
        radius * Vec3::new(phi.cos(), phi.sin(), 0.0) - heading(0.5 * alpha) * (0.5 * l)
    };
    for i in 0..tail {
        centres.push(first - Vec3::y() * ((tail - i) as f64 - 0.5) * l);
        axes.push(Vec3::y());
    }
    for k in 0..m {
        let phi = PI - (k as f64 + 0.5) * alpha;
        centres.push(radius * Vec3::new(phi.cos(), phi.sin(), 0.0));
        axes.push(heading((k as f64 + 0.5) * alpha));
    }
    let last = centres[tail + m - 1] + axes[tail + m - 1] * (0.5 * l);
    for i in 0..tail {
        centres.push(last - Vec3::y() * (i as f64 + 0.5) * l);
        axes.push(-Vec3::y());
    }
    let states: Vec<SegmentState> = centres
        .iter()
        .zip(&axes)
        .map(|(c, t)| SegmentState {
            position: *c,
            frame: Mat3::from_columns(&[Vec3::z(), t.cross(&Vec3::z()), *t]),
            velocity: Vec3::zeros(),
            angular_velocity: Vec3::zeros(),
        })
        .collect();
    let mut cloud = Cloud::new(contact_params(ContactModel::Constraint, mu, mu)).unwrap();
    let mut belt = FiberSpec::straight(n, n as f64 * l, d);
    belt.youngs_modulus = 0.0;
    cloud.add_fiber(&belt).unwrap();
    cloud.restore_fiber(0, &states).unwrap();
    let mut held = FiberSpec::straight(1, 250.0 * d, 50.0 * d);
    held.direction = Vec3::z();
    held.constraint = Constraint::Clamped { segment: 0 };
    cloud.add_fiber(&held).unwrap();
    let mut loads = vec![
        SegmentLoad {
            force: Vec3::zeros(),
            torque: Vec3::zeros(),
        };
        n
    ];
    loads[0].force = -Vec3::y() * CAPSTAN_T2;
    loads[n - 1].force = -Vec3::y() * (ratio * CAPSTAN_T2);
    cloud.set_external_loads(0, &loads).unwrap();
    (cloud, n, l)
}

const CAPSTAN_D: f64 = 2e-5;
const CAPSTAN_T2: f64 = 1e-6;

/// Whether the belt of [`capstan_belt`] slips at the pull `ratio` T2. Stepped from rest for
/// 40 steps, it first settles (the circumscribed polygon is not quite the shape the static
/// friction holds: up to 0.02 d in the first steps, longer near the limit); it slips if its
/// pulled end moved more than 0.01 d over the last 20 steps (or 0.5 d in all). The step is
/// such that a pull above the sticking limit by 1e-3 of the load slides it by about 5e-3 d a
/// step (its drag along the whole belt, slender body: about 2 pi eta / ln(L/d) per length;
/// measured 1.4e-3 d at m = 8 and 3.4e-3 d at m = 16), while below the limit the end creeps
/// by 1e-5 d a step or less. Returns (slipped, the pulled end's displacement over the last 20
/// steps / d, the smallest gap / d).
fn capstan_slips(m: usize, mu: f64, ratio: f64) -> (bool, f64, f64) {
    let d = CAPSTAN_D;
    let (mut cloud, n, l) = capstan_belt(m, mu, ratio);
    let dt = capstan_step(&cloud, n, l, mu);
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let tip = |c: &Cloud| -c.segments(0).unwrap()[n - 1].position.y / d;
    let start = tip(&cloud);
    let (mut half, mut min_gap) = (start, f64::INFINITY);
    for k in 0..40 {
        if k == 20 {
            half = tip(&cloud);
        }
        cloud.step(dt, &flow).unwrap();
        min_gap = min_gap.min(cloud.contact_census().unwrap().min_gap / d);
        if (tip(&cloud) - start).abs() > 0.5 {
            return (true, tip(&cloud) - start, min_gap);
        }
    }
    let moved = tip(&cloud) - half;
    (moved.abs() > 0.01, moved, min_gap)
}

/// The step of [`capstan_slips`] for the belt of [`capstan_belt`] (`n` segments of length
/// `l`): a pull above the sticking limit by 1e-3 of the load slides it by about 5e-3 d a step.
fn capstan_step(cloud: &Cloud, n: usize, l: f64, mu: f64) -> f64 {
    let d = CAPSTAN_D;
    let (eta, length) = (cloud.params().fluid.viscosity, n as f64 * l);
    let zeta = 2.0 * PI * eta / (length / d).ln();
    let speed = 1e-3 * (mu * PI).exp() * CAPSTAN_T2 / (zeta * length);
    0.005 * d / speed
}

/// The sticking limit of the pull over T2 by bisection from `lo` (sticks) and `hi` (slips)
/// to a width of 1e-3 of `lo`. Returns (the limit, the largest |displacement| / d over the
/// last 20 steps of a run that stuck, the smallest gap / d).
fn capstan_limit(m: usize, mu: f64, mut lo: f64, mut hi: f64) -> (f64, f64, f64) {
    let (mut creep, mut min_gap) = (0.0f64, f64::INFINITY);
    for (ratio, slips) in [(lo, false), (hi, true)] {
        let (slipped, moved, gap) = capstan_slips(m, mu, ratio);
        assert_eq!(
            slipped, slips,
            "m {m}, mu {mu}: the bracket's end {ratio} ({moved} d)"
        );
        min_gap = min_gap.min(gap);
        if !slipped {
            creep = creep.max(moved.abs());
        }
    }
    while hi - lo > 1e-3 * lo {
        let mid = 0.5 * (lo + hi);
        let (slipped, moved, gap) = capstan_slips(m, mu, mid);
        min_gap = min_gap.min(gap);
        if slipped {
            hi = mid;
        } else {
            lo = mid;
            creep = creep.max(moved.abs());
        }
    }
    (0.5 * (lo + hi), creep, min_gap)
}

/// The regular polygon's capstan ratio over m turns of pi / m with friction mu (see
/// `capstan_limit_approaches_exp_mu_theta`).
fn capstan_polygon_ratio(m: usize, mu: f64) -> f64 {
    let alpha = PI / m as f64;
    let h = (-alpha.cos() + (alpha.cos().powi(2) + (1.0 + mu * mu) * alpha.sin().powi(2)).sqrt())
        / ((1.0 + mu * mu) * alpha.sin());
    let (c, s) = ((0.5 * alpha).cos(), (0.5 * alpha).sin());
    let q = ((1.0 + mu * h) * c + h * s) / ((1.0 - mu * h) * c + h * s);
    q.powi(m as i32)
}

/// The capstan limits at the given segment counts (mu = 0.3, theta = pi), checked against the
/// regular polygon's ratio; returns (m, limit, relative error against exp(mu theta)).
fn capstan_refinement(counts: &[usize]) -> Vec<(usize, f64, f64)> {
    let mu = 0.3;
    let e = (mu * PI).exp();
    counts
        .iter()
        .map(|&m| {
            let (limit, creep, gap) = capstan_limit(m, mu, 0.85 * e, 1.05 * e);
            let polygon = capstan_polygon_ratio(m, mu);
            eprintln!(
                "capstan, m = {m}: sticks up to T1/T2 = {limit:.5} ({:+.3} % against \
                 exp(mu theta) = {e:.5}; {:+.3} % against the polygon's {polygon:.5}); \
                 largest creep when stuck {creep:.1e} d over 20 steps, smallest gap {gap:.2e} d",
                100.0 * (limit / e - 1.0),
                100.0 * (limit / polygon - 1.0)
            );
            assert!((limit / polygon - 1.0).abs() < 3e-3, "m {m}");
            assert!(gap >= -1e-3, "m {m}: smallest gap {gap} d");
            (m, limit, limit / e - 1.0)
        })
        .collect()
}

/// Errors against exp(mu theta) fall by more than 3 times at each doubling of the segments (the
/// polygon's error is second order: 4 times).
fn assert_converges(levels: &[(usize, f64, f64)]) {
    for w in levels.windows(2) {
        assert!(
            w[0].2.abs() > 3.0 * w[1].2.abs(),
            "m {} to {}: {} to {}",
            w[0].0,
            w[1].0,
            w[0].2,
            w[1].2
        );
    }
}

/// Capstan (Euler-Eytelwein): a belt on a held cylinder, on the verge of slipping, holds
/// T1 / T2 = exp(mu theta) (along it dT/dphi = mu T, the normal force per angle being T).
///
/// Here ([`capstan_belt`]) a belt of free hinges wraps half round (theta = pi) a held fibre
/// (radius 25 d, along z) as m segments circumscribing the contact circle, mu_s = mu_k = 0.3;
/// one tail is held back with T2, the other pulled with T1, both along -y; the largest T1 / T2
/// at which it sticks is found by bisection to 1e-3 ([`capstan_slips`]: stepped from rest,
/// does the pulled end still move after it settles). It sticks: nothing moves, so the fluid's
/// drag takes no part in the limit.
///
/// The discrete belt: segment k touches at its middle (normal force N_k, radial, and friction
/// mu N_k against the slip) and is loaded otherwise by its joints, J_k at its end towards T1
/// and -J_(k-1) at the other. Torque about its middle: J_k + J_(k-1) = 2 S_k t_k (t_k along
/// it, S_k its tension); forces: J_k - J_(k-1) = -N_k n_k + mu N_k t_k (n_k outward). In a
/// regular polygon (a turn alpha at each joint) the forces grow geometrically from segment to
/// segment, N_k = 2 h S_k, and a joint's force written from both of its segments (in the frame
/// of the joint's bisector) gives `(1 + mu^2) h^2 sin(alpha) + 2 h cos(alpha) - sin(alpha) = 0`
/// and the ratio per joint `q = ((1 + mu h) c + h s) / ((1 - mu h) c + h s)`, c and s the cosine
/// and sine of alpha / 2 (mu = 0: h = tan(alpha / 2), q = 1). So m turns of pi / m give q^m
/// ([`capstan_polygon_ratio`]) = exp(mu pi) (1 + O(1/m^2)): -9.53 %, -2.57 %, -0.656 %,
/// -0.165 % at m = 4, 8, 16, 32. The belt here has m - 1 turns of pi / m and two of pi / 2m at
/// the tails.
///
/// Measured (docs/contacts.md): T1 / T2 = 2.32073, 2.49917, 2.54929 at m = 4, 8, 16 (-9.57 %,
/// -2.62 %, -0.66 % against exp(0.3 pi) = 2.56633; within 0.05 % of q^m), 2.56332 at m = 32
/// (-0.12 %, `capstan_limit_at_32_segments`, ignored: two minutes). Asserted: each within 0.3 %
/// of q^m, the error against exp(mu theta) more than 3 times smaller at each doubling, within
/// 1 % at m = 16; and without friction the limit is 1 within 2e-3 (the belt slips at any
/// imbalance).
#[test]
fn capstan_limit_approaches_exp_mu_theta() {
    let levels = capstan_refinement(&[4, 8, 16]);
    assert_converges(&levels);
    assert!(levels[2].2.abs() < 0.01);
    let (limit, creep, gap) = capstan_limit(8, 0.0, 1.0, 1.05);
    eprintln!(
        "capstan, mu = 0, m = 8: sticks up to {limit:.5}; creep {creep:.1e} d, gap {gap:.2e} d"
    );
    assert!((limit - 1.0).abs() < 2e-3 && gap >= -1e-3);
}

/// The capstan's next refinement, m = 32 (about two minutes on the shared machine):
/// `cargo test --release -p fiberfoam-core --test contacts -- --ignored capstan_limit_at_32`.
#[test]
#[ignore]
fn capstan_limit_at_32_segments() {
    let levels = capstan_refinement(&[16, 32]);
    assert_converges(&levels);
    assert!(levels[1].2.abs() < 3e-3);
}

/// A restart with friction where the sticking state matters: a fibre pressed (N) on a held one
/// is pulled with 0.5 N for 10 steps (it breaks loose: 0.5 > mu_s = 0.4) and then with 0.35 N,
/// between mu_k N and mu_s N, so it slides on only because it is sliding (kinetic bound 0.3);
/// a contact that is new, or forgotten, sticks (static bound 0.4). 40 steps uninterrupted
/// against 20, then a fresh cloud with the fibres' states, the time and the exported memory,
/// 20 more: the positions equal bit for bit. Without restoring the memory the fibre sticks
/// after the restart instead. The
/// same restored into a cloud that holds the two at other indices, after an unrelated fibre,
/// with their first indices as keys and the memory mapped (a decomposed run's processor taking
/// them over with what the contacts remember of them) steps as the uninterrupted run too.
#[test]
fn restart_with_the_memory_equals_the_uninterrupted_run() {
    let d = 2e-5;
    let length = 1e-3;
    let (mu_s, mu_k) = (0.4, 0.3);
    let press = 1e-6;
    let dt = 2e-3;
    let (steps, half) = (40, 20);
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let fresh = || fibre_on_a_held_one(ContactModel::Constraint, mu_s, mu_k, length, d);
    // The top fibre at index `top` pressed and pulled.
    let step_pulling = |cloud: &mut Cloud, k: usize, top: usize| {
        let pull = if k < 10 { 0.5 } else { 0.35 } * press;
        cloud
            .set_external_loads(top, &pressed_and_pulled(press, pull))
            .unwrap();
        cloud.step(dt, &flow).unwrap();
    };
    let step = |cloud: &mut Cloud, k: usize| step_pulling(cloud, k, 0);
    let positions = |cloud: &Cloud| -> Vec<Vec3> {
        (0..2)
            .flat_map(|f| cloud.segments(f).unwrap().iter().map(|s| s.position))
            .collect()
    };
    let mut full = fresh();
    let mut at_half = None;
    for k in 0..steps {
        if k == half {
            at_half = Some((
                (0..2)
                    .map(|f| full.segments(f).unwrap().to_vec())
                    .collect::<Vec<_>>(),
                full.time(),
                full.contact_memory(),
            ));
        }
        step(&mut full, k);
    }
    let (states, time, memory) = at_half.unwrap();
    assert!(
        memory.iter().any(|m| m.sliding),
        "the contact slides at the restart"
    );
    let restarted = |restore: bool| {
        let mut cloud = fresh();
        for (f, s) in states.iter().enumerate() {
            cloud.restore_fiber(f, s).unwrap();
        }
        cloud.set_time(time);
        if restore {
            cloud.restore_contact_memory(&memory).unwrap();
            assert_eq!(cloud.contact_memory(), memory);
        }
        for k in half..steps {
            step(&mut cloud, k);
        }
        cloud
    };
    let difference = |cloud: &Cloud| {
        positions(&full)
            .iter()
            .zip(positions(cloud))
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max)
            / length
    };
    let with = restarted(true);
    let without = restarted(false);
    // The same restored into a cloud that holds the two fibres at other indices after an
    // unrelated one (held at 1, top at 2), with their first indices as the contacts' keys and
    // the memory mapped to the new indices: what a processor of a decomposed run does when a
    // cluster of fibres in contact comes to it.
    let moved = {
        let mut cloud = Cloud::new(contact_params(ContactModel::Constraint, mu_s, mu_k)).unwrap();
        let (top, held) = top_and_held(length, d);
        let mut far = FiberSpec::straight(2, length, d);
        far.centre = Vec3::new(0.0, 100.0 * length, 0.0);
        for spec in [&far, &held, &top] {
            cloud.add_fiber(spec).unwrap();
        }
        let new_index = [2, 1];
        for (f, s) in states.iter().enumerate() {
            cloud.restore_fiber(new_index[f], s).unwrap();
        }
        cloud.set_time(time);
        cloud.set_contact_order(&[7, 1, 0]).unwrap();
        let mapped: Vec<RememberedContact> = memory
            .iter()
            .map(|m| RememberedContact {
                first: (new_index[m.first.0], m.first.1),
                second: (new_index[m.second.0], m.second.1),
                ..*m
            })
            .collect();
        cloud.restore_contact_memory(&mapped).unwrap();
        for k in half..steps {
            step_pulling(&mut cloud, k, 2);
        }
        let at = |f: usize| cloud.segments(f).unwrap().iter().map(|s| s.position);
        positions(&full)
            .iter()
            .zip(at(2).chain(at(1)))
            .map(|(a, b)| (a - b).norm())
            .fold(0.0, f64::max)
            / length
    };
    let x = |cloud: &Cloud| cloud.segments(0).unwrap()[0].position.x;
    let slid = x(&full) - states[0][0].position.x;
    eprintln!(
        "restart: with the memory max |dx| / L = {:.3e}; without {:.3e}; slid after the \
         restart {:.3e} m uninterrupted, {:.3e} m without the memory",
        difference(&with),
        difference(&without),
        slid,
        x(&without) - states[0][0].position.x
    );
    eprintln!("restored at other indices with keys: max |dx| / L = {moved:.3e}");
    assert!(difference(&with) <= 1e-12);
    assert!(difference(&without) > 1e3 * difference(&with).max(1e-12));
    assert!(moved <= 1e-12);
}

/// The memory's restore checks each entry, names it, and changes nothing on error.
#[test]
fn contact_memory_restore_is_checked() {
    let mut cloud = Cloud::new(contact_params(ContactModel::Constraint, 0.4, 0.3)).unwrap();
    cloud
        .add_fiber(&FiberSpec::straight(4, 1e-3, 2e-5))
        .unwrap();
    cloud
        .add_fiber(&FiberSpec::straight(2, 1e-3, 2e-5))
        .unwrap();
    let good = RememberedContact {
        first: (0, 1),
        second: (1, 0),
        point: 0,
        normal_force: 1e-7,
        friction: Vec3::new(1e-8, 0.0, 0.0),
        sliding: true,
    };
    cloud.restore_contact_memory(&[good]).unwrap();
    let other = RememberedContact {
        first: (0, 0),
        normal_force: 2e-7,
        ..good
    };
    let bad = [
        (
            RememberedContact {
                first: (2, 0),
                ..good
            },
            "contact_memory[1].first",
        ),
        (
            RememberedContact {
                second: (1, 2),
                ..good
            },
            "contact_memory[1].second",
        ),
        (
            RememberedContact {
                first: (1, 0),
                second: (0, 1),
                ..good
            },
            "contact_memory[1].second",
        ),
        (
            RememberedContact { point: 3, ..good },
            "contact_memory[1].point",
        ),
        (
            RememberedContact {
                normal_force: 0.0,
                ..good
            },
            "contact_memory[1].normal_force",
        ),
        (
            RememberedContact {
                normal_force: f64::NAN,
                ..good
            },
            "contact_memory[1].normal_force",
        ),
        (
            RememberedContact {
                friction: Vec3::new(0.0, f64::INFINITY, 0.0),
                ..good
            },
            "contact_memory[1].friction",
        ),
        (other, "contact_memory[1]"),
    ];
    for (entry, name) in bad {
        let e = cloud.restore_contact_memory(&[other, entry]).unwrap_err();
        let message = e.to_string();
        assert!(message.contains(name), "{message} names {name}");
        assert_eq!(
            cloud.contact_memory(),
            vec![good],
            "unchanged after {message}"
        );
    }
}

/// The contacts' order follows the fibres' keys, not their indices: 150 fibres of the dense box
/// with friction (mu_s 0.4, mu_k 0.3), held in a cloud in reverse order with each fibre's
/// key its index in the other, step exactly as the cloud in order (20 steps, g dt = 0.02,
/// hundreds of contacts); a decomposed run, whose processors hold fibres at local indices,
/// relies on it. Without the keys the reversed cloud turns its pairs round and differs at
/// round-off (2.7e-14 L when written).
#[test]
fn contact_order_follows_the_keys_not_the_indices() {
    let (specs, size) = dense_box_fibres(150, true);
    let n = specs.len();
    let run = |reversed: bool, keyed: bool| {
        let mut cloud = Cloud::new(contact_params(ContactModel::Constraint, 0.4, 0.3)).unwrap();
        cloud
            .set_contact_domain(ContactDomain::Periodic(PeriodicBox {
                size,
                shear_rate: 1.0,
            }))
            .unwrap();
        let order: Vec<usize> = if reversed {
            (0..n).rev().collect()
        } else {
            (0..n).collect()
        };
        for &f in &order {
            cloud.add_fiber(&specs[f]).unwrap();
        }
        if keyed {
            let keys: Vec<u64> = order.iter().map(|&f| f as u64).collect();
            cloud.set_contact_order(&keys).unwrap();
        }
        let flow = AnalyticFlow::Shear { shear_rate: 1.0 };
        let mut forced = 0;
        for _ in 0..20 {
            cloud.step(0.02, &flow).unwrap();
            forced += cloud.contact_step_summary().pairs;
        }
        // Positions by the fibres' identities.
        let mut at = vec![Vec::new(); n];
        for (local, &f) in order.iter().enumerate() {
            at[f] = cloud
                .segments(local)
                .unwrap()
                .iter()
                .map(|s| s.position)
                .collect::<Vec<_>>();
        }
        (at, forced)
    };
    let (ordered, forced) = run(false, false);
    let difference = |other: &[Vec<Vec3>]| {
        ordered
            .iter()
            .zip(other)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(p, q)| (p - q).norm()))
            .fold(0.0f64, f64::max)
    };
    let keyed = difference(&run(true, true).0);
    let unkeyed = difference(&run(true, false).0);
    let length = 50e-5;
    eprintln!(
        "{forced} contact points with force over 20 steps; reversed with keys {:.3e} L, \
         without {:.3e} L",
        keyed / length,
        unkeyed / length
    );
    assert!(
        forced > 200,
        "{forced} contact points with force: too few to tell"
    );
    assert_eq!(
        keyed,
        0.0,
        "reversed with keys: {:e} L apart",
        keyed / length
    );
}

/// The contacts of a set of fibres that share no candidate pair with the rest of the cloud
/// depend on them alone: 150 fibres of the dense box with friction (mu_s 0.4, mu_k 0.3) in all
/// of space (no periodic box), shear 1/s, g dt = 0.02, step alone exactly as beside 120 more
/// fibres of the dense box 10 of the first box's edges away in z (their own rounds, their
/// own failures). A decomposed run steps a cluster beside other clusters than serial does and
/// relies on it. Before the rounds were local (`solve_contact_constraints`) the two parted at
/// step 120, where a group of the far fibres fell back to the iteration on real steps.
#[test]
fn far_fibres_do_not_change_a_cluster() {
    let (specs, size) = dense_box_fibres(150, true);
    let (far, _) = dense_box_fibres(120, true);
    let steps = 150;
    let run = |with_far: bool| {
        let mut cloud = Cloud::new(contact_params(ContactModel::Constraint, 0.4, 0.3)).unwrap();
        for spec in &specs {
            cloud.add_fiber(spec).unwrap();
        }
        if with_far {
            for spec in &far {
                let mut spec = spec.clone();
                spec.centre.z += 10.0 * size.z;
                cloud.add_fiber(&spec).unwrap();
            }
        }
        let flow = AnalyticFlow::Shear { shear_rate: 1.0 };
        let (mut forced, mut positions) = (0, Vec::with_capacity(steps));
        for _ in 0..steps {
            cloud.step(0.02, &flow).unwrap();
            forced += cloud.contact_step_summary().pairs;
            let at: Vec<Vec3> = (0..specs.len())
                .flat_map(|f| cloud.segments(f).unwrap().iter().map(|s| s.position))
                .collect();
            positions.push(at);
        }
        (positions, forced)
    };
    let (alone, forced_alone) = run(false);
    let (beside, forced_beside) = run(true);
    let length = 50e-5;
    let mut first = None;
    let mut worst = 0.0f64;
    for (k, (a, b)) in alone.iter().zip(&beside).enumerate() {
        let diff = a
            .iter()
            .zip(b)
            .map(|(p, q)| (p - q).norm())
            .fold(0.0f64, f64::max);
        if diff > 0.0 && first.is_none() {
            first = Some(k);
        }
        worst = worst.max(diff);
    }
    eprintln!(
        "{forced_alone} contact points with force over {steps} steps alone ({forced_beside} with \
         the far fibres); largest difference {:.3e} L, first at step {first:?}",
        worst / length
    );
    assert!(
        forced_alone > 2000,
        "{forced_alone} contact points with force: too few to tell"
    );
    assert_eq!(
        worst,
        0.0,
        "apart by {:e} L from step {first:?}",
        worst / length
    );
}

/// The belt of [`capstan_belt`] (m = 4) pulled 5 % above its sticking limit with steps
/// `scale` times those of [`capstan_slips`] (at 4 it slides by about 0.24 d a step at first
/// and faster as it goes, about 1 d a step by step 20), stepped `steps` times or until a step
/// fails. Returns the smallest gap / d over the steps taken, the most parts a step was taken in
/// and how many steps were taken in parts, and the failure with the cloud before and after it
/// (the belt's segments, the time and the contact memory).
#[allow(clippy::type_complexity)]
fn capstan_too_long_steps(
    scale: f64,
    steps: usize,
) -> (
    f64,
    u32,
    usize,
    Option<(Error, [(Vec<SegmentState>, f64, Vec<RememberedContact>); 2])>,
) {
    let d = CAPSTAN_D;
    let mu = 0.3;
    let (mut cloud, n, l) = capstan_belt(4, mu, 1.05 * 2.32073);
    let dt = scale * capstan_step(&cloud, n, l, mu);
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let (mut min_gap, mut parts, mut split) = (f64::INFINITY, 0, 0);
    let state = |c: &Cloud| {
        (
            c.segments(0).unwrap().to_vec(),
            c.time(),
            c.contact_memory(),
        )
    };
    for _ in 0..steps {
        let before = state(&cloud);
        if let Err(e) = cloud.step(dt, &flow) {
            return (min_gap, parts, split, Some((e, [before, state(&cloud)])));
        }
        let taken = cloud.contact_step_summary().contact_substeps;
        parts = parts.max(taken);
        split += usize::from(taken > 1);
        min_gap = min_gap.min(cloud.contact_census().unwrap().min_gap / d);
    }
    (min_gap, parts, split, None)
}

/// Too long steps (issue 25, docs/contacts.md "Limits"): the capstan's belt slid by 0.24 to
/// 1 d a step ([`capstan_too_long_steps`], 4 times the capstan's step, 24 steps). Before, the
/// gap corrections ran out and the step was accepted as it was: first below -1e-3 d at step
/// 16 (-4.2e-3 d), -8.5e-2 d at step 17, then down to -1.436 d, without an error. Now that step
/// is taken in parts (a contact would have ended it 4.2e-3 d deep, its second half 4.4e-3 d,
/// that half's quarters do not): 3 parts (a half and two quarters), the smallest gap
/// -1.64e-4 d.
#[test]
fn too_long_steps_are_taken_in_parts() {
    let (gap, parts, split, failed) = capstan_too_long_steps(4.0, 24);
    eprintln!(
        "capstan, too long steps: smallest gap {gap:.3e} d; {split} steps split, into up to \
         {parts} parts"
    );
    assert!(failed.is_none(), "{:?}", failed.map(|f| f.0.to_string()));
    assert!(gap >= -1e-3, "smallest gap {gap} d");
    assert!(split >= 1 && parts > 1);
}

/// Steps so long that 32 parts do not help (64 times the capstan's step, 0.4 d a step) are
/// refused, naming the pair, its gap, the allowed and the advice, and leave the cloud as it
/// was (the belt, the time, the contact memory).
#[test]
fn too_long_steps_that_parts_do_not_help_are_refused() {
    let (gap, _, _, failed) = capstan_too_long_steps(64.0, 12);
    let (error, [before, after]) = failed.expect("a step refused");
    let message = error.to_string();
    eprintln!("capstan, far too long steps: smallest gap {gap:.3e} d before: {message}");
    assert!(matches!(error, Error::Contacts { .. }));
    for part in [
        "fibre 0 segment 9 and fibre 1 segment 0",
        "below their bound 0.000e0 d by more than the 1.0e-3 d allowed",
        "1/32 of it",
        "take a shorter step",
    ] {
        assert!(message.contains(part), "{part:?} not in {message:?}");
    }
    assert!(gap >= -1e-3, "smallest gap {gap} d");
    assert_eq!(before.0, after.0);
    assert_eq!(before.1, after.1);
    assert_eq!(before.2, after.2);
}

/// A step taken in parts is its parts taken one by one: the capstan's belt of
/// [`too_long_steps_are_taken_in_parts`] to its step 16 (which is split), against the same
/// belt stepped to step 16 and then by two half steps (the second split again), with the
/// reactions booked: the belt's segments and the contact memory after it equal bit for bit, the
/// reactions are the sum of the halves' and the time is the step's.
#[test]
fn a_step_in_parts_equals_its_parts_taken_one_by_one() {
    let mu = 0.3;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    let belt = || {
        let (mut cloud, n, l) = capstan_belt(4, mu, 1.05 * 2.32073);
        cloud.book_reactions(true);
        let dt = 4.0 * capstan_step(&cloud, n, l, mu);
        for _ in 0..16 {
            cloud.step(dt, &flow).unwrap();
            assert_eq!(cloud.contact_step_summary().contact_substeps, 1);
        }
        (cloud, dt)
    };
    let (mut whole, dt) = belt();
    let t0 = whole.time();
    whole.step(dt, &flow).unwrap();
    assert_eq!(whole.contact_step_summary().contact_substeps, 3);
    let (mut parts, _) = belt();
    parts.step(0.5 * dt, &flow).unwrap();
    assert_eq!(parts.contact_step_summary().contact_substeps, 1);
    let first = parts.reactions(0).unwrap().to_vec();
    parts.step(0.5 * dt, &flow).unwrap();
    assert_eq!(parts.contact_step_summary().contact_substeps, 2);
    assert_eq!(whole.segments(0).unwrap(), parts.segments(0).unwrap());
    assert_eq!(whole.contact_memory(), parts.contact_memory());
    for (w, (a, b)) in whole
        .reactions(0)
        .unwrap()
        .iter()
        .zip(first.iter().zip(parts.reactions(0).unwrap()))
    {
        assert_eq!(w.impulse, a.impulse + b.impulse);
        assert_eq!(w.coefficient, a.coefficient + b.coefficient);
        assert_eq!(w.angular_impulse, a.angular_impulse + b.angular_impulse);
    }
    assert_eq!(whole.time(), t0 + dt);
}

/// A fibre pushed into a third one that its free step kept clear of. Three crossing fibres
/// stacked in y at rest: A along x, B along z 0.1 d above it, C along x 0.3 d above B. A is
/// loaded so that its free step moves it 1.2 d up; B and C have no load. Each pair's cut-off
/// counts its own fibres' free displacements, so B-C (0.3 d apart, neither moving freely) is
/// left out of the first solve; A pushes B about 0.55 d, into C. The solve must find that B
/// moved further than B-C's cut-off allowed and solve again with it: then no gap ends below
/// -1e-3 d, and C is pushed (by more than 0.1 d). Without that check B and C end 0.25 d deep.
#[test]
fn a_fibre_pushed_into_a_third_is_held_off_it() {
    let d = 2e-5;
    let length = 20.0 * d;
    let flow = AnalyticFlow::Uniform {
        velocity: Vec3::zeros(),
    };
    // One segment each, crossing at their middles: each pair touches at one point, and
    // nothing turns.
    let fibres = [
        (Vec3::x(), Vec3::zeros()),
        (Vec3::z(), Vec3::new(0.0, 1.1 * d, 0.0)),
        (Vec3::x(), Vec3::new(0.0, 2.4 * d, 0.0)),
    ];
    let cloud_with = |model: ContactModel, push: f64| {
        let mut cloud = Cloud::new(contact_params(model, 0.0, 0.0)).unwrap();
        for (direction, centre) in fibres {
            let mut spec = FiberSpec::straight(1, length, d);
            spec.direction = direction;
            spec.centre = centre;
            cloud.add_fiber(&spec).unwrap();
        }
        let load = SegmentLoad {
            force: Vec3::new(0.0, push, 0.0),
            torque: Vec3::zeros(),
        };
        cloud.set_external_loads(0, &[load]).unwrap();
        cloud
    };
    let centre_y = |cloud: &Cloud, f: usize| {
        let s = cloud.segments(f).unwrap();
        s.iter().map(|s| s.position.y).sum::<f64>() / s.len() as f64
    };
    let dt = 1e-3;
    // The load that moves A by 1.2 d in a step on its own (the step is linear in it).
    let probe = 1e-9;
    let mut free = cloud_with(ContactModel::None, probe);
    free.step(dt, &flow).unwrap();
    let push = probe * 1.2 * d / (centre_y(&free, 0) - 0.0);
    let mut cloud = cloud_with(ContactModel::Constraint, push);
    cloud.step(dt, &flow).unwrap();
    let summary = cloud.contact_step_summary();
    let census = cloud.contact_census().unwrap();
    let moved = |f: usize| (centre_y(&cloud, f) - fibres[f].1.y) / d;
    eprintln!(
        "pushed: A {:.3} d, B {:.3} d, C {:.3} d; smallest gap {:.2e} d, {} contact points with \
         force, {} solves",
        moved(0),
        moved(1),
        moved(2),
        census.min_gap / d,
        summary.pairs,
        summary.solves
    );
    assert!(
        census.min_gap >= -1e-3 * d,
        "gap {:e} d",
        census.min_gap / d
    );
    assert!(moved(2) > 0.1, "C moved {} d", moved(2));
    assert_eq!(summary.pairs, 2);
}
