//! A scene: the TOML document mapped onto the core's parameters. See SCENES.md for every key.
//!
//! Longer than the project's 700 lines (its tests are a third of it): every key is read
//! beside its check and its message, in the order of SCENES.md, so that the schema is one
//! table to read against the document.

use crate::document::{self, Entry, Lines, Table, Value};
use fiberfoam_core::{
    AnalyticFlow, Bending, Cloud, CloudParams, Constraint, ContactModel, EquilibriumShape, Error,
    FiberSpec, Hydrodynamics, InertialDrag, Mat3, TimeIntegration, Vec3,
};
use std::fmt;

/// A scene error: what is wrong and, where known, the line of the scene file.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    pub line: Option<usize>,
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(l) => write!(f, "line {l}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

fn scene_err<T>(line: Option<usize>, message: impl Into<String>) -> Result<T, SceneError> {
    Err(SceneError {
        line,
        message: message.into(),
    })
}

/// Time control of a standalone run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeControl {
    /// Requested time step, s.
    pub dt: f64,
    /// End time, s (the run starts at 0).
    pub end: f64,
    /// Interval between writes, s.
    pub write_interval: f64,
}

impl TimeControl {
    /// The write times after 0: k * write_interval (rounded to 15 significant digits, so that
    /// 3 * 0.1 is written as 0.3), then `end`. A write time within 1e-9 write intervals of
    /// `end` is `end`.
    pub fn write_times(&self) -> Vec<f64> {
        let mut out = Vec::new();
        let mut k: u64 = 1;
        loop {
            let t = round15(k as f64 * self.write_interval);
            if t >= self.end - 1e-9 * self.write_interval {
                out.push(self.end);
                return out;
            }
            out.push(t);
            k += 1;
        }
    }
}

/// Rounds to 15 significant digits.
fn round15(x: f64) -> f64 {
    format!("{x:.14e}").parse().unwrap_or(x)
}

/// Most writes of one run: each is a VTK file (a run of 1e5 writes of 1000 fibres is already
/// tens of GB).
pub const MAX_WRITES: u64 = 100_000;

/// Most steps of one run (each step is sub-stepped as stability needs, so a larger dt costs
/// no accuracy): beyond it a run would not end in any useful time, and `dt = 1e-300` would
/// overflow the step counters.
pub const MAX_STEPS: u64 = 1_000_000_000;

/// One `[[fiber]]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct FiberEntry {
    pub spec: FiberSpec,
    /// Line of its `[[fiber]]` header.
    pub line: usize,
    /// Lines of its keys, for errors from the core.
    pub key_lines: Vec<(String, usize)>,
}

/// A whole scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub params: CloudParams,
    pub flow: AnalyticFlow,
    pub time: TimeControl,
    pub fibers: Vec<FiberEntry>,
    /// The periodic box of the contacts (`[box]`), Lees-Edwards in a shear flow.
    pub contact_box: Option<fiberfoam_core::PeriodicBox>,
    /// Lines of the cloud-level keys ("fluid.viscosity" -> line), for errors from the core.
    key_lines: Vec<(String, usize)>,
}

// The known keys, one list per table: a key is added here and read in `from_document`.

const FLUID_KEYS: &[&str] = &["viscosity", "density"];

/// The keys of `[flow]` for each flow type.
const FLOW_KEYS: &[(&str, &[&str])] = &[
    ("uniform", &["type", "velocity"]),
    ("shear", &["type", "shear_rate"]),
    ("planar_extension", &["type", "rate"]),
    ("linear", &["type", "velocity", "gradient"]),
];

const TIME_KEYS: &[&str] = &["dt", "end", "write_interval"];

const PHYSICS_KEYS: &[&str] = &[
    "hydrodynamics",
    "inertia",
    "inertial_drag",
    "drag_coefficient",
    "auto_reynolds",
    "twisting",
    "bending",
    "gravity",
];

const SUBSTEPPING_KEYS: &[&str] = &[
    "automatic",
    "safety",
    "max_substeps",
    "max_strain_per_substep",
    "time_integration",
];

const SOLVER_KEYS: &[&str] = &["regularisation", "threads"];

/// `threads` when a scene gives none: 0, all cores.
pub const STANDALONE_THREADS: usize = 0;

const FIBER_KEYS: &[&str] = &[
    "segments",
    "length",
    "segment_lengths",
    "diameter",
    "segment_diameters",
    "density",
    "youngs_modulus",
    "shear_modulus",
    "centre",
    "direction",
    "curvature_radius",
    "bend_plane_normal",
    "joint_angles",
    "initial_curvature_radius",
    "initial_joint_angles",
    "clamped",
    "pinned",
];

const TABLES: &[&str] = &[
    "fluid",
    "flow",
    "time",
    "physics",
    "substepping",
    "solver",
    "contacts",
    "box",
    "fiber",
];

const CONTACTS_KEYS: &[&str] = &[
    "model",
    "static_friction",
    "kinetic_friction",
    "repulsion",
    "repulsion_decay",
    "repulsion_range",
    "shear_rate",
    "tolerance",
    "max_passes",
];

const BOX_KEYS: &[&str] = &["size"];

/// One table of the scene as the reader sees it.
#[derive(Clone, Copy)]
struct TableRef<'a> {
    name: &'a str,
    /// Line of its header; None when the scene leaves the table out.
    line: Option<usize>,
    table: &'a Table,
}

/// The table a scene leaves out.
static EMPTY_TABLE: Table = Table {
    entries: Vec::new(),
};

impl TableRef<'static> {
    fn absent(name: &'static str) -> TableRef<'static> {
        TableRef {
            name,
            line: None,
            table: &EMPTY_TABLE,
        }
    }
}

/// The known name closest to `name` (edit distance at most a third of its length), for "did
/// you mean" hints.
pub fn nearest<'k>(name: &str, known: &[&'k str]) -> Option<&'k str> {
    let distance = |a: &str, b: &str| -> usize {
        let b: Vec<char> = b.chars().collect();
        let mut row: Vec<usize> = (0..=b.len()).collect();
        for (i, ca) in a.chars().enumerate() {
            let mut prev = row[0];
            row[0] = i + 1;
            for (j, &cb) in b.iter().enumerate() {
                let cur = row[j + 1];
                row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
                prev = cur;
            }
        }
        row[b.len()]
    };
    known
        .iter()
        .map(|k| (distance(name, k), *k))
        .min()
        .filter(|&(d, k)| d > 0 && d <= name.len().max(k.len()).div_ceil(3))
        .map(|(_, k)| k)
}

/// Reads the keys of one table, rejecting unknown ones.
struct Reader<'a> {
    t: TableRef<'a>,
    label: String,
    lines: &'a Lines,
}

impl<'a> Reader<'a> {
    fn new(
        t: TableRef<'a>,
        lines: &'a Lines,
        label: String,
        known: &[&str],
    ) -> Result<Reader<'a>, SceneError> {
        for e in &t.table.entries {
            if !known.contains(&e.key.as_str()) {
                let hint = nearest(&e.key, known)
                    .map(|k| format!(" (did you mean '{k}'?)"))
                    .unwrap_or_default();
                return scene_err(
                    Some(lines.line(e.key_span.start)),
                    format!(
                        "unknown key '{}' in {label}{hint}; the keys of {label} are: {}",
                        e.key,
                        known.join(", ")
                    ),
                );
            }
        }
        Ok(Reader { t, label, lines })
    }

    fn entry(&self, key: &str) -> Option<&'a Entry> {
        self.t.table.get(key)
    }

    fn line_of(&self, e: &Entry) -> usize {
        self.lines.line(e.key_span.start)
    }

    fn name(&self, key: &str) -> String {
        format!("{}.{key}", self.t.name)
    }

    fn wrong(&self, e: &Entry, allowed: &str) -> SceneError {
        SceneError {
            line: Some(self.line_of(e)),
            message: format!(
                "invalid '{}' = {} ({}): allowed is {allowed}",
                self.name(&e.key),
                e.value.value,
                e.value.value.kind()
            ),
        }
    }

    fn missing(&self, key: &str, allowed: &str) -> SceneError {
        SceneError {
            line: self.t.line,
            message: format!("{} needs the key '{key}' ({allowed})", self.label),
        }
    }

    fn f64(&self, key: &str, allowed: &str) -> Result<Option<f64>, SceneError> {
        match self.entry(key) {
            None => Ok(None),
            Some(e) => match number(&e.value.value) {
                Some(x) if x.is_finite() => Ok(Some(x)),
                Some(_) => Err(self.wrong(e, NOT_FINITE)),
                None => Err(self.wrong(e, allowed)),
            },
        }
    }

    fn req_f64(&self, key: &str, allowed: &str) -> Result<f64, SceneError> {
        self.f64(key, allowed)?
            .ok_or_else(|| self.missing(key, allowed))
    }

    fn int(&self, key: &str, allowed: &str) -> Result<Option<u64>, SceneError> {
        match self.entry(key) {
            None => Ok(None),
            Some(e) => match e.value.value {
                Value::Integer(i) if i >= 0 => Ok(Some(i as u64)),
                _ => Err(self.wrong(e, allowed)),
            },
        }
    }

    fn bool(&self, key: &str) -> Result<Option<bool>, SceneError> {
        match self.entry(key) {
            None => Ok(None),
            Some(e) => match e.value.value {
                Value::Bool(b) => Ok(Some(b)),
                _ => Err(self.wrong(e, "true or false")),
            },
        }
    }

    fn string(&self, key: &str, allowed: &str) -> Result<Option<&'a str>, SceneError> {
        match self.entry(key) {
            None => Ok(None),
            Some(e) => match &e.value.value {
                Value::String(s) => Ok(Some(s.as_str())),
                _ => Err(self.wrong(e, allowed)),
            },
        }
    }

    fn numbers(&self, key: &str, allowed: &str) -> Result<Option<Vec<f64>>, SceneError> {
        match self.entry(key) {
            None => Ok(None),
            Some(e) => match &e.value.value {
                Value::Array(a) => {
                    let v = a
                        .iter()
                        .map(|n| number(&n.value))
                        .collect::<Option<Vec<f64>>>()
                        .ok_or_else(|| self.wrong(e, allowed))?;
                    if v.iter().all(|x| x.is_finite()) {
                        Ok(Some(v))
                    } else {
                        Err(self.wrong(e, NOT_FINITE))
                    }
                }
                _ => Err(self.wrong(e, allowed)),
            },
        }
    }

    fn vec3(&self, key: &str, what: &str) -> Result<Option<Vec3>, SceneError> {
        let allowed = format!("an array of 3 numbers ({what})");
        match self.numbers(key, &allowed)? {
            None => Ok(None),
            Some(v) if v.len() == 3 => Ok(Some(Vec3::new(v[0], v[1], v[2]))),
            Some(_) => Err(self.wrong(self.entry(key).expect("present"), &allowed)),
        }
    }

    fn lines(&self) -> Vec<(String, usize)> {
        self.t
            .table
            .entries
            .iter()
            .map(|e| (self.name(&e.key), self.line_of(e)))
            .collect()
    }
}

/// What a scene allows in place of TOML's `nan` and `inf`.
const NOT_FINITE: &str = "finite numbers only (nan and inf are not scene values)";

fn number(v: &Value) -> Option<f64> {
    match *v {
        Value::Float(x) => Some(x),
        Value::Integer(i) => Some(i as f64),
        _ => None,
    }
}

impl Scene {
    /// Parses and maps a scene; the values are not yet checked by the core (see
    /// [`Scene::build_cloud`]).
    pub fn parse(text: &str) -> Result<Scene, SceneError> {
        let lines = Lines::new(text);
        let root = document::parse(text, &lines).map_err(|e| SceneError {
            line: e.line,
            message: e.message,
        })?;
        Scene::from_document(&root, &lines)
    }

    fn from_document(root: &Table, lines: &Lines) -> Result<Scene, SceneError> {
        let mut tables: Vec<TableRef> = Vec::new();
        let mut fiber_tables: Vec<TableRef> = Vec::new();
        let is_table_array = |v: &Value| match v {
            Value::Array(items) => items.iter().all(|n| matches!(n.value, Value::Table(_))),
            _ => false,
        };
        for e in &root.entries {
            let line = lines.line(e.key_span.start);
            let Some(&name) = TABLES.iter().find(|&&t| t == e.key) else {
                if matches!(e.value.value, Value::Table(_)) || is_table_array(&e.value.value) {
                    let hint = nearest(&e.key, TABLES)
                        .map(|k| format!(" (did you mean [{k}]?)"))
                        .unwrap_or_default();
                    return scene_err(
                        Some(line),
                        format!(
                            "unknown table [{}]{hint}; the tables are [{}] and [[fiber]]",
                            e.key,
                            TABLES[..TABLES.len() - 1].join("], [")
                        ),
                    );
                }
                return scene_err(
                    Some(line),
                    format!(
                        "key '{}' outside of a table; every key belongs to one of [{}]",
                        e.key,
                        TABLES.join("], [")
                    ),
                );
            };
            match &e.value.value {
                Value::Array(items) if name == "fiber" && is_table_array(&e.value.value) => {
                    for item in items {
                        if let Value::Table(table) = &item.value {
                            fiber_tables.push(TableRef {
                                name,
                                line: Some(lines.line(item.span.start)),
                                table,
                            });
                        }
                    }
                }
                Value::Table(_) if name == "fiber" => {
                    return scene_err(
                        Some(line),
                        "fibres are given as [[fiber]] (one such table per fibre), not [fiber]",
                    );
                }
                Value::Table(table) => tables.push(TableRef {
                    name,
                    line: Some(line),
                    table,
                }),
                v if is_table_array(v) => {
                    return scene_err(
                        Some(line),
                        format!("[[{name}]]: only fibres come as [[fiber]]; write [{name}]"),
                    );
                }
                v => {
                    return scene_err(
                        Some(line),
                        format!(
                            "invalid '{name}' = {v} ({}): [{name}] is a table of keys",
                            v.kind()
                        ),
                    );
                }
            }
        }
        let table = |name: &'static str| {
            tables
                .iter()
                .copied()
                .find(|t| t.name == name)
                .unwrap_or(TableRef::absent(name))
        };
        let mut params = CloudParams {
            // A standalone run has the machine to itself: every core by
            // default (the core's default of one thread is for a CFD solver,
            // whose ranks take the cores)
            threads: STANDALONE_THREADS,
            ..CloudParams::default()
        };
        let mut key_lines = Vec::new();

        let fluid = Reader::new(table("fluid"), lines, "[fluid]".into(), FLUID_KEYS)?;
        if let Some(v) = fluid.f64("viscosity", "a number > 0 (dynamic viscosity, Pa s)")? {
            params.fluid.viscosity = v;
        }
        if let Some(v) = fluid.f64("density", "a number >= 0 (kg/m3)")? {
            params.fluid.density = v;
        }
        key_lines.extend(fluid.lines());

        let physics = Reader::new(table("physics"), lines, "[physics]".into(), PHYSICS_KEYS)?;
        let hydro_allowed = "one of \"slender_body\", \"segments\"";
        if let Some(s) = physics.string("hydrodynamics", hydro_allowed)? {
            params.physics.hydrodynamics = match s {
                "slender_body" => Hydrodynamics::SlenderBody,
                "segments" => Hydrodynamics::Segments,
                _ => {
                    let e = physics.entry("hydrodynamics").expect("present");
                    return Err(physics.wrong(e, hydro_allowed));
                }
            };
        }
        if let Some(b) = physics.bool("inertia")? {
            params.physics.inertia = b;
        }
        let drag_allowed = "one of \"off\", \"on\", \"auto\"";
        if let Some(s) = physics.string("inertial_drag", drag_allowed)? {
            params.physics.inertial_drag = match s {
                "off" => InertialDrag::Off,
                "on" => InertialDrag::On,
                "auto" => InertialDrag::Auto,
                _ => {
                    let e = physics.entry("inertial_drag").expect("present");
                    return Err(physics.wrong(e, drag_allowed));
                }
            };
        }
        if let Some(v) = physics.f64("drag_coefficient", "a number > 0")? {
            params.physics.drag_coefficient = v;
        }
        if let Some(v) = physics.f64("auto_reynolds", "a number >= 0")? {
            params.physics.auto_reynolds = v;
        }
        if let Some(b) = physics.bool("twisting")? {
            params.physics.twisting = b;
        }
        let bending_allowed = "one of \"implicit\", \"explicit\"";
        if let Some(s) = physics.string("bending", bending_allowed)? {
            params.physics.bending = match s {
                "implicit" => Bending::Implicit,
                "explicit" => Bending::Explicit,
                _ => {
                    let e = physics.entry("bending").expect("present");
                    return Err(physics.wrong(e, bending_allowed));
                }
            };
        }
        if let Some(g) = physics.vec3("gravity", "gx, gy, gz in m/s2")? {
            params.physics.gravity = Some(g);
        }
        key_lines.extend(physics.lines());

        let sub = Reader::new(
            table("substepping"),
            lines,
            "[substepping]".into(),
            SUBSTEPPING_KEYS,
        )?;
        if let Some(b) = sub.bool("automatic")? {
            params.substepping.automatic = b;
        }
        if let Some(v) = sub.f64("safety", "a number in (0, 1]")? {
            params.substepping.safety = v;
        }
        if let Some(v) = sub.f64("max_strain_per_substep", "a finite number > 0")? {
            params.substepping.max_strain_per_substep = v;
        }
        let integration_allowed = "one of \"euler\", \"extrapolated\"";
        if let Some(s) = sub.string("time_integration", integration_allowed)? {
            params.substepping.time_integration = match s {
                "euler" => TimeIntegration::Euler,
                "extrapolated" => TimeIntegration::Extrapolated,
                _ => {
                    let e = sub.entry("time_integration").expect("present");
                    return Err(sub.wrong(e, integration_allowed));
                }
            };
        }
        let max_allowed = "an integer in 1..=4294967295";
        if let Some(v) = sub.int("max_substeps", max_allowed)? {
            params.substepping.max_substeps = u32::try_from(v)
                .map_err(|_| sub.wrong(sub.entry("max_substeps").expect("present"), max_allowed))?;
        }
        key_lines.extend(sub.lines());

        let solver = Reader::new(table("solver"), lines, "[solver]".into(), SOLVER_KEYS)?;
        if let Some(v) = solver.f64("regularisation", "a number in [0, 1e-3)")? {
            params.regularisation = v;
        }
        if let Some(v) = solver.int("threads", "an integer >= 0 (0 = all cores)")? {
            params.threads = v as usize;
        }
        // The core names this key without its table.
        key_lines.extend(solver.lines().into_iter().map(|(k, l)| {
            (
                k.strip_prefix("solver.")
                    .filter(|k| *k == "regularisation")
                    .map_or(k.clone(), str::to_string),
                l,
            )
        }));

        let flow = Scene::flow(table("flow"), lines)?;
        let time = Scene::time(table("time"), lines)?;

        let contacts_table = table("contacts");
        let contacts_given = contacts_table.line.is_some();
        let contacts = Reader::new(contacts_table, lines, "[contacts]".into(), CONTACTS_KEYS)?;
        let model_allowed = "one of \"none\", \"constraint\", \"repulsive\"";
        if contacts_given {
            // A [contacts] table switches them on: the constraint model unless told otherwise.
            params.contacts.model = ContactModel::Constraint;
        }
        if let Some(s) = contacts.string("model", model_allowed)? {
            params.contacts.model = match s {
                "none" => ContactModel::None,
                "constraint" => ContactModel::Constraint,
                "repulsive" => ContactModel::Repulsive,
                _ => {
                    let e = contacts.entry("model").expect("present");
                    return Err(contacts.wrong(e, model_allowed));
                }
            };
        }
        let c = &mut params.contacts;
        for (key, slot, allowed) in [
            ("static_friction", &mut c.static_friction, "a number >= 0"),
            (
                "kinetic_friction",
                &mut c.kinetic_friction,
                "a number >= 0, at most static_friction",
            ),
            (
                "repulsion",
                &mut c.repulsion,
                "a number > 0 (units of 6 pi eta g l b)",
            ),
            ("repulsion_decay", &mut c.repulsion_decay, "a number > 0"),
            (
                "repulsion_range",
                &mut c.repulsion_range,
                "a number > 0 (radii)",
            ),
            ("tolerance", &mut c.tolerance, "a number > 0 (diameters)"),
        ] {
            if let Some(v) = contacts.f64(key, allowed)? {
                *slot = v;
            }
        }
        match contacts.f64("shear_rate", "a number >= 0, 1/s")? {
            Some(v) => c.shear_rate = v,
            // The repulsive force's scale: the flow's strain rate sqrt(2 E:E) (the shear rate
            // of a simple shear).
            None if c.model == ContactModel::Repulsive => {
                c.shear_rate = fiberfoam_core::strain_rate(&flow.as_linear().1)
            }
            None => {}
        }
        let passes_allowed = "an integer in 1..=4294967295";
        if let Some(v) = contacts.int("max_passes", passes_allowed)? {
            c.max_passes = u32::try_from(v).map_err(|_| {
                contacts.wrong(
                    contacts.entry("max_passes").expect("present"),
                    passes_allowed,
                )
            })?;
        }
        key_lines.extend(contacts.lines());

        let box_table = table("box");
        let box_line = box_table.line;
        let boxed = Reader::new(box_table, lines, "[box]".into(), BOX_KEYS)?;
        let contact_box = match boxed.vec3("size", "Lx, Ly, Lz in m")? {
            None if box_line.is_some() => {
                return Err(boxed.missing("size", "[Lx, Ly, Lz], m"));
            }
            None => None,
            Some(size) => {
                if !params.contacts.on() {
                    return scene_err(
                        box_line,
                        "[box] is the periodic box of the contacts: add [contacts] (or remove \
                         [box])",
                    );
                }
                let shear_rate = match flow {
                    AnalyticFlow::Shear { shear_rate } => shear_rate,
                    AnalyticFlow::Uniform { .. } => 0.0,
                    _ => {
                        return scene_err(
                            box_line,
                            "a periodic [box] needs a uniform flow or a simple shear \
                             (Lees-Edwards); this [flow] is neither",
                        );
                    }
                };
                Some(fiberfoam_core::PeriodicBox { size, shear_rate })
            }
        };
        key_lines.extend(boxed.lines());

        let fibers: Vec<FiberEntry> = fiber_tables
            .into_iter()
            .enumerate()
            .map(|(i, t)| Scene::fiber(i, t, lines))
            .collect::<Result<_, _>>()?;
        if fibers.is_empty() {
            return scene_err(None, "the scene has no fibre: add a [[fiber]] table");
        }
        Ok(Scene {
            params,
            flow,
            time,
            fibers,
            contact_box,
            key_lines,
        })
    }

    fn flow(t: TableRef, lines: &Lines) -> Result<AnalyticFlow, SceneError> {
        let types = "one of \"uniform\", \"shear\", \"planar_extension\", \"linear\"";
        if t.line.is_none() {
            // No [flow] table: the fluid is at rest.
            return Ok(AnalyticFlow::Uniform {
                velocity: Vec3::zeros(),
            });
        }
        let all: Vec<&str> = FLOW_KEYS
            .iter()
            .flat_map(|(_, k)| k.iter().copied())
            .collect();
        let mut all_unique: Vec<&str> = Vec::new();
        for k in all {
            if !all_unique.contains(&k) {
                all_unique.push(k);
            }
        }
        let r = Reader::new(t, lines, "[flow]".into(), &all_unique)?;
        let kind = r
            .string("type", types)?
            .ok_or_else(|| r.missing("type", types))?;
        let Some(&(_, keys)) = FLOW_KEYS.iter().find(|(k, _)| *k == kind) else {
            return Err(r.wrong(r.entry("type").expect("present"), types));
        };
        let label = format!("[flow] of type \"{kind}\"");
        let r = Reader::new(t, lines, label, keys)?;
        Ok(match kind {
            "uniform" => AnalyticFlow::Uniform {
                velocity: r
                    .vec3("velocity", "m/s")?
                    .ok_or_else(|| r.missing("velocity", "an array of 3 numbers, m/s"))?,
            },
            "shear" => AnalyticFlow::Shear {
                shear_rate: r.req_f64("shear_rate", "a number (1/s), v = (shear_rate y, 0, 0)")?,
            },
            "planar_extension" => AnalyticFlow::PlanarExtension {
                rate: r.req_f64("rate", "a number (1/s), v = (rate x, -rate y, 0)")?,
            },
            _ => {
                let g_allowed = "an array of 9 numbers (1/s), row-major L_ij = dv_i/dx_j";
                let g = r
                    .numbers("gradient", g_allowed)?
                    .ok_or_else(|| r.missing("gradient", g_allowed))?;
                if g.len() != 9 {
                    return Err(r.wrong(r.entry("gradient").expect("present"), g_allowed));
                }
                AnalyticFlow::Linear {
                    velocity: r.vec3("velocity", "m/s")?.unwrap_or_else(Vec3::zeros),
                    gradient: Mat3::from_row_slice(&g),
                }
            }
        })
    }

    fn time(t: TableRef, lines: &Lines) -> Result<TimeControl, SceneError> {
        if t.line.is_none() {
            return scene_err(
                None,
                "the scene has no [time] table: it needs at least 'dt' and 'end' (s)",
            );
        };
        let r = Reader::new(t, lines, "[time]".into(), TIME_KEYS)?;
        let positive = |key: &str, v: f64| -> Result<f64, SceneError> {
            if v > 0.0 {
                Ok(v)
            } else {
                scene_err(
                    r.entry(key).map(|e| r.line_of(e)),
                    format!("invalid 'time.{key}' = {v:?}: allowed is a number > 0 (s)"),
                )
            }
        };
        let dt = positive("dt", r.req_f64("dt", "a number > 0, s")?)?;
        let end = positive("end", r.req_f64("end", "a number > 0, s")?)?;
        let write_interval = match r.f64("write_interval", "a number > 0, s")? {
            Some(w) => positive("write_interval", w)?,
            None => end,
        };
        let writes = (end / write_interval).ceil();
        if writes.is_nan() || writes > MAX_WRITES as f64 {
            return scene_err(
                r.entry("write_interval")
                    .or(r.entry("end"))
                    .map(|e| r.line_of(e)),
                format!(
                    "invalid 'time.write_interval' = {write_interval:?}: {writes:e} writes up to \
                     time.end = {end:?} s; allowed is at most {MAX_WRITES} writes (each write is \
                     a VTK file)"
                ),
            );
        }
        // Each write interval's steps are counted in u64: their sum must stay exact.
        let steps = (end / dt).ceil() + writes;
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return scene_err(
                r.entry("dt").map(|e| r.line_of(e)),
                format!(
                    "invalid 'time.dt' = {dt:?}: {steps:.3e} steps up to time.end = {end:?} s; \
                     allowed is at most {MAX_STEPS} steps (a larger dt: the core sub-steps each \
                     step as stability needs)"
                ),
            );
        }
        Ok(TimeControl {
            dt,
            end,
            write_interval,
        })
    }

    fn fiber(index: usize, t: TableRef, lines: &Lines) -> Result<FiberEntry, SceneError> {
        let header = t.line.unwrap_or(0);
        let label = format!("[[fiber]] {index} (line {header})");
        let r = Reader::new(t, lines, label, FIBER_KEYS)?;
        let seg_allowed = "an integer >= 1";
        let segments = r
            .int("segments", seg_allowed)?
            .ok_or_else(|| r.missing("segments", seg_allowed))?;
        let segments = usize::try_from(segments)
            .map_err(|_| r.wrong(r.entry("segments").expect("present"), seg_allowed))?;
        let lengths = r.numbers("segment_lengths", "an array of numbers > 0, m")?;
        let length = match (r.f64("length", "a number > 0, m")?, &lengths) {
            (Some(l), None) => l,
            (None, Some(_)) => 0.0,
            (None, None) => {
                return Err(r.missing("length", "the whole fibre's length, m"));
            }
            (Some(_), Some(_)) => {
                return scene_err(
                    r.entry("segment_lengths").map(|e| r.line_of(e)),
                    format!(
                        "{}: give either 'length' or 'segment_lengths', not both",
                        r.label
                    ),
                );
            }
        };
        let diameters = r.numbers("segment_diameters", "an array of numbers > 0, m")?;
        let diameter = match (r.f64("diameter", "a number > 0, m")?, &diameters) {
            (Some(d), None) => d,
            (None, Some(_)) => 0.0,
            (None, None) => {
                return Err(r.missing("diameter", "the segment diameter, m"));
            }
            (Some(_), Some(_)) => {
                return scene_err(
                    r.entry("segment_diameters").map(|e| r.line_of(e)),
                    format!(
                        "{}: give either 'diameter' or 'segment_diameters', not both",
                        r.label
                    ),
                );
            }
        };
        let mut spec = FiberSpec::straight(segments, length, diameter);
        spec.segment_lengths = lengths;
        spec.segment_diameters = diameters;
        if let Some(v) = r.f64("density", "a number > 0, kg/m3")? {
            spec.density = v;
        }
        if let Some(v) = r.f64("youngs_modulus", "a number >= 0, Pa")? {
            spec.youngs_modulus = v;
        }
        spec.shear_modulus = r.f64("shear_modulus", "a number >= 0, Pa")?;
        if let Some(v) = r.vec3("centre", "m")? {
            spec.centre = v;
        }
        if let Some(v) = r.vec3("direction", "first end -> last end")? {
            spec.direction = v;
        }
        spec.bend_plane_normal = r.vec3("bend_plane_normal", "a direction")?;
        spec.shape = shape(&r, "curvature_radius", "joint_angles")?.unwrap_or_default();
        spec.initial_shape = shape(&r, "initial_curvature_radius", "initial_joint_angles")?;
        let clamped = r.int("clamped", "a segment index (an integer >= 0)")?;
        let pinned_allowed = "\"start\" or \"end\"";
        let pinned = r.string("pinned", pinned_allowed)?;
        spec.constraint = match (clamped, pinned) {
            (None, None) => Constraint::Free,
            (Some(s), None) => Constraint::Clamped {
                segment: usize::try_from(s).unwrap_or(usize::MAX),
            },
            (None, Some("start")) => Constraint::PinnedStart,
            (None, Some("end")) => Constraint::PinnedEnd,
            (None, Some(_)) => {
                return Err(r.wrong(r.entry("pinned").expect("present"), pinned_allowed));
            }
            (Some(_), Some(_)) => {
                return scene_err(
                    r.entry("pinned").map(|e| r.line_of(e)),
                    format!("{}: give either 'clamped' or 'pinned', not both", r.label),
                );
            }
        };
        Ok(FiberEntry {
            spec,
            line: header,
            key_lines: r.lines(),
        })
    }

    /// The line of a core key, for cloud-level errors.
    fn cloud_line(&self, key: &str) -> Option<usize> {
        self.key_lines
            .iter()
            .find(|(k, _)| k == key)
            .map(|&(_, l)| l)
    }

    /// Builds the cloud: the core checks every value, and its error is returned naming the
    /// key, the fibre and the line.
    pub fn build_cloud(&self) -> Result<Cloud, SceneError> {
        let mut cloud = Cloud::new(self.params).map_err(|e| {
            let line = match &e {
                Error::InvalidParameter { key, .. } => self.cloud_line(key),
                _ => None,
            };
            SceneError {
                line,
                message: e.to_string(),
            }
        })?;
        if let Some(b) = self.contact_box {
            cloud
                .set_contact_domain(fiberfoam_core::ContactDomain::Periodic(b))
                .map_err(|e| SceneError {
                    line: self.cloud_line("box.size"),
                    message: e.to_string(),
                })?;
        }
        for (i, f) in self.fibers.iter().enumerate() {
            cloud.add_fiber(&f.spec).map_err(|e| {
                let line = match &e {
                    Error::InvalidParameter { key, .. } => f
                        .key_lines
                        .iter()
                        .find(|(k, _)| k == key)
                        .map(|&(_, l)| l)
                        .or(Some(f.line)),
                    _ => Some(f.line),
                };
                SceneError {
                    line,
                    message: format!("[[fiber]] {i}: {e}"),
                }
            })?;
        }
        Ok(cloud)
    }
}

/// `[[t, b], ...]` or `[t, b, t, b, ...]`.
/// A shape from a radius key or a joint-angles key (at most one of them); None if neither.
fn shape(
    r: &Reader,
    radius_key: &str,
    angles_key: &str,
) -> Result<Option<EquilibriumShape>, SceneError> {
    let radius = r.f64(radius_key, "a number > 0, m")?;
    let angles = match r.entry(angles_key) {
        None => None,
        Some(e) => Some(joint_angles(&e.value.value).ok_or_else(|| {
            r.wrong(
                e,
                "[[twist, bend], ...] or a flat [twist0, bend0, twist1, bend1, ...] of \
                     numbers, rad",
            )
        })?),
    };
    Ok(match (radius, angles) {
        (None, None) => None,
        (Some(radius), None) => Some(EquilibriumShape::Arc { radius }),
        (None, Some(a)) => Some(EquilibriumShape::JointAngles(a)),
        (Some(_), Some(_)) => {
            return scene_err(
                r.entry(angles_key).map(|e| r.line_of(e)),
                format!(
                    "{}: give either '{radius_key}' or '{angles_key}', not both",
                    r.label
                ),
            );
        }
    })
}

fn joint_angles(v: &Value) -> Option<Vec<(f64, f64)>> {
    let Value::Array(items) = v else {
        return None;
    };
    if items.iter().all(|i| matches!(i.value, Value::Array(_))) {
        items
            .iter()
            .map(|p| match &p.value {
                Value::Array(pair) if pair.len() == 2 => {
                    Some((number(&pair[0].value)?, number(&pair[1].value)?))
                }
                _ => None,
            })
            .collect()
    } else {
        if items.len() % 2 != 0 {
            return None;
        }
        let flat: Option<Vec<f64>> = items.iter().map(|n| number(&n.value)).collect();
        let flat = flat?;
        Some(flat.chunks(2).map(|c| (c[0], c[1])).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = "\
[flow]
type = \"shear\"
shear_rate = 4.69
[time]
dt = 0.01
end = 2
write_interval = 0.5
[[fiber]]
segments = 10
length = 1.4e-3
diameter = 7.8e-6
";

    #[test]
    fn a_minimal_scene_takes_the_core_defaults() {
        let s = Scene::parse(MINIMAL).unwrap();
        // Every core's default but the threads: all cores standalone
        assert_eq!(
            s.params,
            CloudParams {
                threads: STANDALONE_THREADS,
                ..CloudParams::default()
            }
        );
        assert_eq!(s.params.threads, 0);
        assert_eq!(s.flow, AnalyticFlow::Shear { shear_rate: 4.69 });
        assert_eq!(
            s.time,
            TimeControl {
                dt: 0.01,
                end: 2.0,
                write_interval: 0.5
            }
        );
        assert_eq!(s.fibers.len(), 1);
        assert_eq!(s.fibers[0].spec, FiberSpec::straight(10, 1.4e-3, 7.8e-6));
        assert_eq!(s.fibers[0].line, 8);
        s.build_cloud().unwrap();
    }

    #[test]
    fn every_key_maps_onto_the_core() {
        let text = "\
[fluid]
viscosity = 0.5
density = 1200
[flow]
type = \"linear\"
velocity = [1, 0, 0]
gradient = [0, 1, 0,  0, 0, 0,  0, 0, 0]
[time]
dt = 1e-3
end = 1
[physics]
hydrodynamics = \"segments\"
inertia = false
inertial_drag = \"auto\"
drag_coefficient = 1.2
auto_reynolds = 0.2
twisting = false
bending = \"explicit\"
gravity = [0, -9.81, 0]
[substepping]
automatic = false
safety = 0.25
max_substeps = 1000
time_integration = \"extrapolated\"
[solver]
regularisation = 1e-10
threads = 2
[[fiber]]
segments = 3
segment_lengths = [1e-4, 2e-4, 1e-4]
segment_diameters = [1e-5, 1e-5, 2e-5]
density = 1000
youngs_modulus = 1e9
shear_modulus = 4e8
centre = [1e-3, 0, 0]
direction = [0, 1, 0]
bend_plane_normal = [0, 0, 1]
joint_angles = [[0.0, 0.1], [0.2, -0.1]]
initial_curvature_radius = 2e-3
pinned = \"end\"
[[fiber]]
segments = 3
length = 1e-3
diameter = 1e-5
curvature_radius = 0.1
initial_joint_angles = [0.0, 0.0, 0.0, 0.05]
clamped = 1
";
        let s = Scene::parse(text).unwrap();
        let p = s.params;
        assert_eq!((p.fluid.viscosity, p.fluid.density), (0.5, 1200.0));
        assert!(!p.physics.inertia && !p.physics.twisting);
        assert_eq!(p.physics.hydrodynamics, Hydrodynamics::Segments);
        assert_eq!(p.physics.inertial_drag, InertialDrag::Auto);
        assert_eq!(p.physics.bending, Bending::Explicit);
        assert_eq!(p.physics.drag_coefficient, 1.2);
        assert_eq!(p.physics.auto_reynolds, 0.2);
        assert_eq!(p.physics.gravity, Some(Vec3::new(0.0, -9.81, 0.0)));
        assert!(!p.substepping.automatic);
        assert_eq!(p.substepping.safety, 0.25);
        assert_eq!(p.substepping.max_substeps, 1000);
        assert_eq!(
            p.substepping.time_integration,
            TimeIntegration::Extrapolated
        );
        assert_eq!(p.regularisation, 1e-10);
        assert_eq!(p.threads, 2);
        let (u0, l) = s.flow.as_linear();
        assert_eq!(u0, Vec3::x());
        assert_eq!(l[(0, 1)], 1.0);
        assert_eq!(l.iter().filter(|&&x| x != 0.0).count(), 1);
        assert_eq!(s.time.write_interval, 1.0, "defaults to end");
        let a = &s.fibers[0].spec;
        assert_eq!(a.segment_lengths, Some(vec![1e-4, 2e-4, 1e-4]));
        assert_eq!(a.segment_diameters, Some(vec![1e-5, 1e-5, 2e-5]));
        assert_eq!((a.density, a.youngs_modulus), (1000.0, 1e9));
        assert_eq!(a.shear_modulus, Some(4e8));
        assert_eq!(a.centre, Vec3::new(1e-3, 0.0, 0.0));
        assert_eq!(a.direction, Vec3::y());
        assert_eq!(a.bend_plane_normal, Some(Vec3::z()));
        assert_eq!(
            a.shape,
            EquilibriumShape::JointAngles(vec![(0.0, 0.1), (0.2, -0.1)])
        );
        assert_eq!(
            a.initial_shape,
            Some(EquilibriumShape::Arc { radius: 2e-3 })
        );
        assert_eq!(a.constraint, Constraint::PinnedEnd);
        let b = &s.fibers[1].spec;
        assert_eq!(b.shape, EquilibriumShape::Arc { radius: 0.1 });
        assert_eq!(
            b.initial_shape,
            Some(EquilibriumShape::JointAngles(vec![(0.0, 0.0), (0.0, 0.05)]))
        );
        assert_eq!(b.constraint, Constraint::Clamped { segment: 1 });
        s.build_cloud().unwrap();
    }

    #[test]
    fn toml_forms_map_onto_the_same_scene() {
        let dotted = "fluid.viscosity = 0.5\n\"time\" = { dt = 0.01, end = 2 }\n\
                      [flow]\ntype = 'shear'\nshear_rate = 4.69\n\
                      [[fiber]]\nsegments = 0xA\nlength = 1.4e-3\ndiameter = 7.8e-6\n";
        let s = Scene::parse(dotted).unwrap();
        assert_eq!(s.params.fluid.viscosity, 0.5);
        assert_eq!(s.time.end, 2.0);
        assert_eq!(s.fibers[0].spec.segments, 10);
        assert_eq!(s.fibers[0].line, 6);
    }

    #[test]
    fn near_misses_are_suggested() {
        let e = error(&MINIMAL.replace("segments = 10", "segmnets = 10"));
        assert!(e.message.contains("did you mean 'segments'"), "{e}");
        let e = error(&MINIMAL.replace("[time]", "[tiem]"));
        assert!(e.message.contains("did you mean [time]"), "{e}");
        assert_eq!(nearest("colour", FIBER_KEYS), None);
    }

    #[test]
    fn flat_joint_angles() {
        let text = MINIMAL.replace(
            "segments = 10",
            "segments = 3\njoint_angles = [0.0, 0.1, 0.2, 0.3]",
        );
        let s = Scene::parse(&text).unwrap();
        assert_eq!(
            s.fibers[0].spec.shape,
            EquilibriumShape::JointAngles(vec![(0.0, 0.1), (0.2, 0.3)])
        );
    }

    /// `[contacts]` switches contacts on (the constraint model unless told), `[box]` makes the
    /// box Lees-Edwards in a shear flow; a box without contacts, or in a flow that cannot be
    /// periodic, is refused naming the table.
    #[test]
    fn contacts_and_box_map_onto_the_core() {
        let s = Scene::parse(&format!("{MINIMAL}[contacts]\nstatic_friction = 0.4\nkinetic_friction = 0.3\n[box]\nsize = [1e-3, 2e-3, 3e-3]\n")).unwrap();
        assert_eq!(s.params.contacts.model, ContactModel::Constraint);
        assert_eq!(s.params.contacts.static_friction, 0.4);
        assert_eq!(s.params.contacts.kinetic_friction, 0.3);
        let b = s.contact_box.unwrap();
        assert_eq!(b.size, Vec3::new(1e-3, 2e-3, 3e-3));
        assert_eq!(b.shear_rate, 4.69);
        let s = Scene::parse(&format!("{MINIMAL}[contacts]\nmodel = \"repulsive\"\n")).unwrap();
        assert_eq!(s.params.contacts.model, ContactModel::Repulsive);
        assert!((s.params.contacts.shear_rate - 4.69).abs() < 1e-12);
        let e = error(&format!("{MINIMAL}[box]\nsize = [1e-3, 1e-3, 1e-3]\n"));
        assert!(e.message.contains("add [contacts]"), "{}", e.message);
        let e = error(&format!("{MINIMAL}[contacts]\nmodel = \"hard\"\n"));
        assert!(e.message.contains("\"constraint\""), "{}", e.message);
        let e = error(&format!(
            "{MINIMAL}[contacts]\nstatic_friction = 0.1\nkinetic_friction = 0.3\n"
        ));
        assert!(e.message.contains("kinetic_friction"), "{}", e.message);
        let extension = MINIMAL.replace(
            "type = \"shear\"\nshear_rate = 4.69",
            "type = \"planar_extension\"\nrate = 1.0",
        );
        let e = error(&format!(
            "{extension}[contacts]\n[box]\nsize = [1e-3, 1e-3, 1e-3]\n"
        ));
        assert!(e.message.contains("Lees-Edwards"), "{}", e.message);
    }

    fn error(text: &str) -> SceneError {
        match Scene::parse(text) {
            Err(e) => e,
            Ok(s) => s
                .build_cloud()
                .err()
                .unwrap_or_else(|| panic!("the scene was accepted:\n{text}")),
        }
    }

    #[test]
    fn errors_name_the_key_and_the_line() {
        let cases: Vec<(String, Option<usize>, &[&str])> = vec![
            (
                MINIMAL.replace("segments = 10", "segments = 0"),
                Some(9),
                &["fiber.segments", "= 0", ">= 1"],
            ),
            (
                MINIMAL.replace("segments = 10", "segments = 2.5"),
                Some(9),
                &["fiber.segments", "2.5", "an integer >= 1"],
            ),
            (
                MINIMAL.replace("length = 1.4e-3", "length = -1.4e-3"),
                Some(10),
                &["fiber.length", "-0.0014", "> 0"],
            ),
            (
                format!("[fluid]\nviscosity = -1\n{MINIMAL}"),
                Some(2),
                &["fluid.viscosity", "-1", "> 0"],
            ),
            (
                MINIMAL.replace("segments = 10", "segments = 100"),
                Some(8),
                &["[[fiber]] 0", "aspect ratio", "1.79", "fewer segments"],
            ),
            (
                MINIMAL.replace("diameter = 7.8e-6", "diameter = 7.8e-6\ncolour = \"red\""),
                Some(12),
                &["unknown key 'colour'", "segments, length", "pinned"],
            ),
            (
                MINIMAL.replace("shear_rate = 4.69", "shear_rate = nan"),
                Some(3),
                &["flow.shear_rate", "nan", "finite"],
            ),
            (
                MINIMAL.replace("shear_rate = 4.69", "rate = 4.69"),
                Some(3),
                &[
                    "unknown key 'rate'",
                    "[flow] of type \"shear\"",
                    "type, shear_rate",
                ],
            ),
            (
                MINIMAL.replace("shear_rate = 4.69\n", ""),
                Some(1),
                &["[flow]", "needs the key 'shear_rate'"],
            ),
            (
                MINIMAL.replace("end = 2\n", ""),
                Some(4),
                &["[time]", "needs the key 'end'"],
            ),
            (
                MINIMAL.replace("type = \"shear\"", "type = \"couette\""),
                Some(2),
                &["flow.type", "couette", "\"planar_extension\""],
            ),
            (
                MINIMAL.replace("dt = 0.01", "dt = -0.01"),
                Some(5),
                &["time.dt", "-0.01", "> 0"],
            ),
            (
                format!("[physics]\ngravity = [0, -9.81]\n{MINIMAL}"),
                Some(2),
                &["physics.gravity", "3 numbers"],
            ),
            (
                format!("[substepping]\nsafety = 2\n{MINIMAL}"),
                Some(2),
                &["substepping.safety", "(0, 1]"],
            ),
            (
                format!("[substepping]\ntime_integration = \"rk4\"\n{MINIMAL}"),
                Some(2),
                &[
                    "substepping.time_integration",
                    "rk4",
                    "\"euler\", \"extrapolated\"",
                ],
            ),
            (
                format!("[solver]\nregularisation = 0.1\n{MINIMAL}"),
                Some(2),
                &["regularisation", "[0, 1e-3)"],
            ),
            (
                format!("[physics]\nbending = \"semi\"\n{MINIMAL}"),
                Some(2),
                &["physics.bending", "semi", "\"implicit\", \"explicit\""],
            ),
            (
                format!("[physics]\ninertia = 1\n{MINIMAL}"),
                Some(2),
                &["physics.inertia", "true or false", "an integer"],
            ),
            (
                format!("[output]\nx = 1\n{MINIMAL}"),
                Some(1),
                &["unknown table [output]", "[fluid]"],
            ),
            (
                MINIMAL.replace("[[fiber]]", "[fiber]"),
                Some(8),
                &["[[fiber]]"],
            ),
            (
                MINIMAL.replace("segments = 10", "segments = 10\nclamped = 10"),
                Some(10),
                &["fiber.clamped", "10", "0..10"],
            ),
            (
                MINIMAL.replace("segments = 10", "segments = 10\npinned = \"middle\""),
                Some(10),
                &["fiber.pinned", "middle", "\"start\" or \"end\""],
            ),
            (
                MINIMAL.replace("segments = 10", "segments = 10\njoint_angles = [[0, 1]]"),
                Some(10),
                &["fiber.joint_angles", "one (twist, bend) pair per joint (9)"],
            ),
            (
                MINIMAL.split("[[fiber]]").next().unwrap().to_string(),
                None,
                &["no fibre"],
            ),
            (
                format!("x = 1\n{MINIMAL}"),
                Some(1),
                &["outside of a table"],
            ),
        ];
        for (text, line, parts) in cases {
            let e = error(&text);
            assert_eq!(e.line, line, "{e}\n{text}");
            for p in parts {
                assert!(e.to_string().contains(p), "'{p}' not in: {e}\n{text}");
            }
        }
    }

    #[test]
    fn write_times_end_exactly_and_round_the_multiples() {
        let t = TimeControl {
            dt: 0.03,
            end: 0.5,
            write_interval: 0.1,
        };
        assert_eq!(t.write_times(), vec![0.1, 0.2, 0.3, 0.4, 0.5]);
        let t = TimeControl {
            dt: 1.0,
            end: 2.5,
            write_interval: 1.0,
        };
        assert_eq!(t.write_times(), vec![1.0, 2.0, 2.5]);
        let t = TimeControl {
            dt: 1.0,
            end: 200.0,
            write_interval: 1.0,
        };
        let w = t.write_times();
        assert_eq!(w.len(), 200);
        assert_eq!(w[199], 200.0);
    }
}
