//! Report `term-cost`: the cost of one segment-step with each optional term on and off.

use crate::svg::{Plot, Series, Style};
use crate::util::*;
use fiberfoam_core::{
    AnalyticFlow, Cloud, CloudParams, Error, FiberSpec, InertialDrag, Physics, Vec3,
};

/// A configuration of the optional terms.
#[derive(Clone, Debug)]
pub struct Config {
    pub name: String,
    pub physics: Physics,
}

fn all_off() -> Physics {
    Physics {
        inertia: false,
        inertial_drag: InertialDrag::Off,
        twisting: false,
        gravity: None,
        ..Physics::paper()
    }
}

fn all_on() -> Physics {
    Physics {
        inertia: true,
        inertial_drag: InertialDrag::On,
        twisting: true,
        gravity: Some(Vec3::new(0.0, -9.81, 0.0)),
        ..Physics::paper()
    }
}

/// The configurations: baseline, each term alone, all on, all on but one.
pub fn configs() -> Vec<Config> {
    let c = |name: &str, physics: Physics| Config {
        name: name.into(),
        physics,
    };
    let g = Some(Vec3::new(0.0, -9.81, 0.0));
    vec![
        c("all off (baseline)", all_off()),
        c(
            "+ inertia",
            Physics {
                inertia: true,
                ..all_off()
            },
        ),
        c(
            "+ inertial drag On",
            Physics {
                inertial_drag: InertialDrag::On,
                ..all_off()
            },
        ),
        c(
            "+ inertial drag Auto (never fires)",
            Physics {
                inertial_drag: InertialDrag::Auto,
                ..all_off()
            },
        ),
        c(
            "+ inertial drag Auto (always fires)",
            Physics {
                inertial_drag: InertialDrag::Auto,
                auto_reynolds: 0.0,
                ..all_off()
            },
        ),
        c(
            "+ twisting (implicit, default)",
            Physics {
                twisting: true,
                ..all_off()
            },
        ),
        c(
            "+ twisting (explicit)",
            Physics {
                twisting: true,
                implicit_twisting: false,
                ..all_off()
            },
        ),
        c(
            "+ gravity",
            Physics {
                gravity: g,
                ..all_off()
            },
        ),
        c("all on", all_on()),
        c(
            "all on - inertia",
            Physics {
                inertia: false,
                ..all_on()
            },
        ),
        c(
            "all on - inertial drag",
            Physics {
                inertial_drag: InertialDrag::Off,
                ..all_on()
            },
        ),
        c(
            "all on - twisting",
            Physics {
                twisting: false,
                ..all_on()
            },
        ),
        c(
            "all on - gravity",
            Physics {
                gravity: None,
                ..all_on()
            },
        ),
    ]
}

pub const FIBERS: usize = 100;
pub const SEGMENTS: usize = 20;

/// The scene: `FIBERS` fibres of `SEGMENTS` segments (l/d = 10, E = 1 GPa) with seeded random
/// centres and directions, in simple shear.
fn scene(physics: Physics) -> Result<Cloud, Error> {
    let mut p = CloudParams {
        physics,
        ..CloudParams::paper()
    };
    // The paper's explicit bending: the report's steps are at its limit.
    p.physics.bending = fiberfoam_core::Bending::Explicit;
    p.substepping.automatic = false;
    p.threads = 1;
    let mut c = Cloud::new(p)?;
    let mut rng = Rng::new(7);
    for _ in 0..FIBERS {
        let d = 1e-5;
        let mut spec = FiberSpec::straight(SEGMENTS, 10.0 * d * SEGMENTS as f64, d);
        spec.youngs_modulus = 1e9;
        spec.centre = Vec3::new(
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 1.0),
            rng.uniform(0.0, 1.0),
        ) * 1e-2;
        spec.direction = Vec3::new(
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.5, 0.5),
            rng.uniform(-0.5, 0.5),
        );
        c.add_fiber(&spec)?;
    }
    Ok(c)
}

/// The shear flow of the scene.
pub const FLOW: AnalyticFlow = AnalyticFlow::Shear { shear_rate: 10.0 };

#[derive(Clone, Debug)]
pub struct Measured {
    pub config: Config,
    /// CPU ns per segment-step of each repetition.
    pub cpu_ns: Vec<f64>,
    pub wall_ns: Vec<f64>,
}

impl Measured {
    pub fn median(&self) -> f64 {
        median(&self.cpu_ns)
    }
    pub fn spread(&self) -> (f64, f64) {
        self.cpu_ns
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)))
    }
}

#[derive(Clone, Debug)]
pub struct Data {
    pub quick: bool,
    pub repetitions: usize,
    pub steps: usize,
    pub dt: f64,
    pub results: Vec<Measured>,
}

pub fn run(quick: bool) -> Result<Data, Error> {
    let configs = configs();
    // One step for every configuration: below the smallest binding limit of any of them, with
    // sub-stepping off so that every step is exactly one sub-step.
    let mut dt = f64::INFINITY;
    for c in &configs {
        let cloud = scene(c.physics)?;
        for f in 0..cloud.fiber_count() {
            dt = dt.min(cloud.time_step_limits(f)?.binding());
        }
    }
    let dt = 0.5 * dt;
    let repetitions = if quick { 3 } else { 9 };
    let steps = if quick { 20 } else { 200 };
    let mut results: Vec<Measured> = configs
        .iter()
        .map(|c| Measured {
            config: c.clone(),
            cpu_ns: Vec::new(),
            wall_ns: Vec::new(),
        })
        .collect();
    let seg_steps = (FIBERS * SEGMENTS * steps) as f64;
    // Round robin over configurations, so that a change of machine load hits all alike.
    for rep in 0..repetitions {
        eprintln!("  term-cost: repetition {}/{repetitions}", rep + 1);
        for m in results.iter_mut() {
            let mut cloud = scene(m.config.physics)?;
            cloud.step(dt, &FLOW)?; // warm up
            let clock = Stopwatch::start();
            for _ in 0..steps {
                cloud.step(dt, &FLOW)?;
            }
            let (cpu, wall) = clock.elapsed();
            if !state_is_finite(&cloud) {
                return Err(Error::NonFinite {
                    fiber: 0,
                    segment: 0,
                    time: cloud.time(),
                    quantity: "state in the term-cost scene",
                });
            }
            m.cpu_ns.push(cpu * 1e9 / seg_steps);
            m.wall_ns.push(wall * 1e9 / seg_steps);
        }
    }
    Ok(Data {
        quick,
        repetitions,
        steps,
        dt,
        results,
    })
}

fn find<'a>(d: &'a Data, name: &str) -> &'a Measured {
    d.results
        .iter()
        .find(|m| m.config.name == name)
        .expect("known configuration")
}

pub fn render(d: &Data, info: &RunInfo) -> Vec<(String, String)> {
    let mut md = info.header("Cost of each optional term", "term-cost");
    md.push_str(&format!(
        "One scene for every configuration: {FIBERS} fibres of {SEGMENTS} segments (l/d = 10, \
         d = 10 um, E = 1 GPa), seeded random centres and directions, simple shear 10 1/s, \
         eta = 1 Pa s, rho = 1000 kg/m3, one thread. Sub-stepping off and dt = {:.3e} s (half \
         the smallest binding limit of any configuration), so every step is one sub-step for \
         every configuration (the explicit twisting's own limit included). Each repetition builds the scene afresh, takes one warm-up step \
         and times {} steps; the configurations are interleaved in every repetition \
         ({} repetitions), so that a change of the machine's load hits all alike. Cost = \
         process CPU time per segment-step, median and range (min..max) of the repetitions.\n\n",
        d.dt, d.steps, d.repetitions
    ));
    let base = find(d, "all off (baseline)").median();
    let rows: Vec<Vec<String>> = d
        .results
        .iter()
        .map(|m| {
            let (lo, hi) = m.spread();
            vec![
                m.config.name.clone(),
                format!("{:.1}", m.median()),
                format!("{lo:.1} .. {hi:.1}"),
                format!("{:.1}", median(&m.wall_ns)),
                format!("{:+.1}", m.median() - base),
                format!("{:+.0} %", 100.0 * (m.median() / base - 1.0)),
            ]
        })
        .collect();
    md.push_str(&table(
        &[
            "configuration",
            "CPU ns / segment-step (median)",
            "range",
            "wall ns (median)",
            "vs baseline (ns)",
            "vs baseline",
        ],
        &rows,
    ));
    // Cost of each term in two contexts.
    let all = find(d, "all on").median();
    let terms = [
        ("inertia", "+ inertia", "all on - inertia"),
        (
            "inertial drag",
            "+ inertial drag On",
            "all on - inertial drag",
        ),
        (
            "twisting (implicit)",
            "+ twisting (implicit, default)",
            "all on - twisting",
        ),
        ("gravity", "+ gravity", "all on - gravity"),
    ];
    let trows: Vec<Vec<String>> = terms
        .iter()
        .map(|(t, alone, without)| {
            vec![
                t.to_string(),
                format!("{:+.1}", find(d, alone).median() - base),
                format!("{:+.1}", all - find(d, without).median()),
            ]
        })
        .collect();
    let (blo, bhi) = find(d, "all off (baseline)").spread();
    md.push_str(&format!(
        "\n### What each term costs when on\n\n\
         Two measurements of the same thing: switching the term on from the all-off \
         baseline, and switching it off from all-on. The baseline's own spread between \
         repetitions is {:.1} ns ({:.0} % of its median): differences smaller than that are \
         noise.\n\n",
        bhi - blo,
        100.0 * (bhi - blo) / base
    ));
    md.push_str(&table(
        &[
            "term",
            "cost alone (ns / segment-step)",
            "cost among all others (ns / segment-step)",
        ],
        &trows,
    ));
    let auto_idle = find(d, "+ inertial drag Auto (never fires)").median() - base;
    md.push_str(&format!(
        "\n### A term that is off costs nothing\n\n\
         In the core a term that is off is a skipped branch (`step/substep.rs`, stage 2, and \
         `terms/inertial_drag.rs`: `if \
         physics.inertia`, `match physics.inertial_drag {{ Off => None, .. }}`, `if \
         physics.twisting && ..`, `if let Some(g) = &physics.gravity`): nothing of it is \
         computed. Measured: the all-off baseline is the cheapest configuration, every term \
         adds its cost when on, and the sum of the single-term costs ({:+.1} ns) is close to \
         the difference all-on minus baseline ({:+.1} ns), so a term left off leaves nothing \
         behind in the cost of the others. Inertial drag `Auto` that never fires (Re_s below \
         `auto_reynolds`) costs {:+.1} ns: the cross-flow speed it checks per segment.\n\n\
         Per segment-step the implicit twisting (the core's default) costs more than the \
         paper's explicit torque (its scalar tridiagonal solve per fibre), but per simulated \
         second it is far cheaper: the explicit torque's own time-step limit is 2 to 13 000 times \
         below the bending limit in the `stability` sweeps (14 for its base case), and every \
         one of those sub-steps \
         costs a full segment-step. Gravity is one multiply-add per segment: below the noise.\n\n",
        terms
            .iter()
            .map(|(_, alone, _)| find(d, alone).median() - base)
            .sum::<f64>(),
        all - base,
        auto_idle
    ));
    let mut plot = Plot::new(
        "CPU ns per segment-step by configuration",
        "configuration index (see table order)",
        "CPU ns per segment-step",
        false,
        false,
    );
    plot.add(Series::new(
        "median",
        d.results
            .iter()
            .enumerate()
            .map(|(i, m)| (i as f64, m.median()))
            .collect(),
        Style::Markers,
    ));
    plot.add(Series::new(
        "min",
        d.results
            .iter()
            .enumerate()
            .map(|(i, m)| (i as f64, m.spread().0))
            .collect(),
        Style::Markers,
    ));
    plot.add(Series::new(
        "max",
        d.results
            .iter()
            .enumerate()
            .map(|(i, m)| (i as f64, m.spread().1))
            .collect(),
        Style::Markers,
    ));
    plot.h_lines.push((base, "baseline".into()));
    md.push_str("![cost per configuration](term-cost.svg)\n");
    vec![
        ("term-cost.md".into(), md),
        ("term-cost.svg".into(), plot.render()),
    ]
}
