//! Compiles a [`Description`] onto one [`Network`] and runs it: the block catalog's bodies are
//! created (flanges joined directly become one rigid body), shafts and couplings connect them,
//! and every internal step applies the signals (control block, constants, sines, steps, FMU
//! inputs), the axle loads and the slope before the solver step.

use super::desc::{BlockDesc, Description};
use super::kinds::{self, BlockRuntime, Category, Command, KindSpec, Place, PortKind, Role, SignalDef};
pub use super::kinds::{OutputDef, ValueType};
use super::links::Links;
use super::signal::Source;
use crate::control::{Controller, Measured};
use crate::elements::{Block, EnergyView, Network, NetworkBuilder};
use crate::gearbox::{GearSet, GearboxKind};
use crate::solver::{BodyId, Method};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Commands of the control block, or the vehicle's external inputs.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Commands {
    pub throttle: f64,
    /// The engine's starter: at 0.5 or more it cranks a stopped engine.
    pub start: f64,
    pub clutch: f64,
    pub gear: i32,
    pub range: i32,
    pub brake: f64,
    pub lock: f64,
    pub slope: f64,
}

impl Default for Commands {
    fn default() -> Self {
        Commands { throttle: 0.0, start: 0.0, clutch: 0.0, gear: 0, range: 0, brake: 0.0, lock: 0.0, slope: 0.0 }
    }
}

impl Commands {
    /// The control block's commands (it drives neither the range nor the differential locks),
    /// with the external slope.
    pub(super) fn from_control(c: crate::control::Commands, slope: f64) -> Commands {
        Commands {
            throttle: c.throttle,
            start: 0.0,
            clutch: c.clutch,
            gear: c.gear,
            range: 0,
            brake: c.brake,
            lock: 0.0,
            slope,
        }
    }

    fn get(&self, c: Command) -> f64 {
        match c {
            Command::Throttle => self.throttle,
            Command::Start => self.start,
            Command::Clutch => self.clutch,
            Command::Gear => self.gear as f64,
            Command::Range => self.range as f64,
            Command::Brake => self.brake,
            Command::Lock => self.lock,
            Command::Slope => self.slope,
            Command::None => 0.0,
        }
    }
}

#[derive(Clone, Debug)]
struct SignalRt {
    block: usize,
    /// The signal's index in its block's kind.
    signal: usize,
    def: SignalDef,
    source: Source,
    /// Index into `inputs` when the source is an FMU input.
    input: Option<usize>,
}

/// One parameter the assembly exposes, with its value in the description.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamDef {
    pub name: String,
    pub spec: crate::params::ParamSpec,
    pub value: f64,
}

#[derive(Clone, Debug, PartialEq)]
pub struct StringParamDef {
    pub name: String,
    pub description: &'static str,
    pub value: String,
}

/// An own input of the assembly (a signal with source "input").
#[derive(Clone, Debug, PartialEq)]
pub struct InputDef {
    pub name: String,
    pub unit: &'static str,
    pub description: &'static str,
    pub start: f64,
}

/// The interface an assembly exposes; built from the description alone.
#[derive(Clone, Debug, PartialEq)]
pub struct Interface {
    pub params: Vec<ParamDef>,
    pub strings: Vec<StringParamDef>,
    pub inputs: Vec<InputDef>,
    pub outputs: Vec<OutputDef>,
    /// Whether a control block drives the vehicle commands (then `external_control` and the
    /// command inputs are offered too).
    pub has_control: bool,
    /// The gears of the gearbox, if the assembly has one (the `gear` input's range).
    pub gears: Option<GearSet>,
}

struct Checked<'a> {
    block: &'a BlockDesc,
    spec: KindSpec,
    /// Parameter values from the description (or defaults), in `spec.params` order.
    values: Vec<f64>,
    strings: Vec<String>,
    sources: Vec<Source>,
}

impl Checked<'_> {
    /// The value of parameter `name`.
    fn value(&self, name: &str) -> f64 {
        self.values[self.spec.params.iter().position(|p| p.name == name).expect("a parameter of the kind")]
    }
}

fn check_blocks(desc: &Description) -> Result<Vec<Checked<'_>>, String> {
    let has_control = desc.blocks.iter().any(|b| b.kind == "control");
    let mut out = Vec::new();
    for b in &desc.blocks {
        let spec = kinds::kind(&b.kind).ok_or_else(|| {
            desc.error_at(
                b.kind_span.clone(),
                &format!(
                    "block '{}': unknown block type '{}' (known: {})",
                    b.name,
                    b.kind,
                    kinds::kind_names().join(", ")
                ),
            )
        })?;
        let mut values: Vec<f64> = spec.params.iter().map(|p| p.default).collect();
        let mut strings: Vec<String> = spec.strings.iter().map(|s| s.default.to_string()).collect();
        let mut sources: Vec<Source> = spec.signals.iter().map(|s| Source::default_for(s, has_control)).collect();
        for (key, value, span) in &b.entries {
            let at = |msg: String| desc.error_at(span.clone(), &format!("block '{}': {msg}", b.name));
            if let Some(i) = spec.params.iter().position(|p| p.name == key) {
                let x = match value {
                    toml::Value::Float(x) => *x,
                    toml::Value::Integer(i) => *i as f64,
                    other => return Err(at(format!("parameter '{key}' must be a number, not {other}"))),
                };
                values[i] = spec.params[i].check(x).map_err(at)?;
            } else if let Some(i) = spec.strings.iter().position(|s| s.name == key) {
                match value {
                    toml::Value::String(s) => strings[i] = s.clone(),
                    other => return Err(at(format!("parameter '{key}' must be a string, not {other}"))),
                }
            } else if let Some(i) = spec.signals.iter().position(|s| s.name == key) {
                sources[i] = Source::parse(value, &spec.signals[i]).map_err(at)?;
            } else {
                let mut known: Vec<&str> = spec.params.iter().map(|p| p.name).collect();
                known.extend(spec.strings.iter().map(|s| s.name));
                known.extend(spec.signals.iter().map(|s| s.name));
                return Err(at(format!(
                    "unknown parameter '{key}' of block type '{}' (known: {})",
                    spec.name,
                    known.join(", ")
                )));
            }
        }
        out.push(Checked { block: b, spec, values, strings, sources });
    }
    let count = |k: &str| desc.blocks.iter().filter(|b| b.kind == k).count();
    for single in ["vehicle", "control"] {
        if count(single) > 1 {
            let b = desc.blocks.iter().filter(|b| b.kind == single).nth(1).unwrap();
            return Err(desc.error_at(
                b.span.clone(),
                &format!("block '{}': a description has at most one '{single}' block", b.name),
            ));
        }
    }
    if count("wheel") > 0 && count("vehicle") == 0 {
        let b = desc.blocks.iter().find(|b| b.kind == "wheel").unwrap();
        return Err(
            desc.error_at(b.span.clone(), &format!("block '{}': wheels need a 'vehicle' block to act on", b.name))
        );
    }
    if has_control {
        let c = desc.blocks.iter().find(|b| b.kind == "control").unwrap();
        for needed in ["engine", "vehicle"] {
            if count(needed) != 1 {
                return Err(desc.error_at(
                    c.span.clone(),
                    &format!("block '{}': the control block needs exactly one '{needed}' block", c.name),
                ));
            }
        }
        if count("gearbox_7r") + count("gearbox_5r") + count("gearbox_1") != 1 || count("clutch") != 1 {
            return Err(desc.error_at(
                c.span.clone(),
                &format!("block '{}': the control block needs exactly one clutch and one gearbox", c.name),
            ));
        }
        // The control shifts through n_gears: the box must have them.
        let control = out.iter().find(|k| k.spec.name == "control").expect("the control block was checked");
        let n_gears = control.value("n_gears");
        if let Some((gearbox, set)) =
            out.iter().find_map(|k| GearboxKind::of_kind_name(k.spec.name).map(|g| (k.block, g.gears())))
        {
            if n_gears > set.forward as f64 {
                return Err(desc.error_at(
                    c.span.clone(),
                    &format!(
                        "block '{}': parameter 'n_gears' = {} is more than the {} forward gears of '{}' ({})",
                        c.name,
                        crate::params::readable(n_gears),
                        set.forward,
                        gearbox.name,
                        gearbox.kind
                    ),
                ));
            }
        }
    }
    Ok(out)
}

/// The connections must make the blocks one tree: a block in a part of its own is not driven
/// by anything of the drivetrain (a detached ring of inertias), and a loop of connections
/// closes a kinematic ring that no road closes (a differential connected back to itself); both
/// are refused, at the line of the block or connection.
fn check_graph(desc: &Description) -> Result<(), String> {
    let n = desc.blocks.len();
    let index = |port: &str| desc.blocks.iter().position(|b| Some(b.name.as_str()) == port.split('.').next());
    let mut parent: Vec<usize> = (0..n).collect();
    let root = find_root;
    for conn in &desc.connections {
        // Unknown blocks and ports are reported when the connections are resolved.
        let (Some(a), Some(b)) = (index(&conn.a), index(&conn.b)) else { continue };
        let (ra, rb) = (root(&mut parent, a), root(&mut parent, b));
        if ra == rb {
            return Err(desc.error_at(
                conn.span.clone(),
                &format!(
                    "connection ['{}', '{}'] closes a loop of blocks that no road closes: a drivetrain's \
                     connections form a tree from its sources to its wheels",
                    conn.a, conn.b
                ),
            ));
        }
        parent[ra] = rb;
    }
    // Every connected block must be connected to all the others (the vehicle body and the
    // control block have no ports, and a free-rolling wheel leaves its optional hub open: they
    // act through the road and the signals).
    let connected: Vec<usize> =
        (0..n).filter(|&i| desc.connections.iter().any(|c| index(&c.a) == Some(i) || index(&c.b) == Some(i))).collect();
    let ported = connected;
    let Some(&first) = ported.first() else { return Ok(()) };
    let main = root(&mut parent, first);
    let size = |r: usize, p: &mut Vec<usize>| ported.iter().filter(|&&i| root(p, i) == r).count();
    let main_size = size(main, &mut parent);
    for &i in &ported {
        let r = root(&mut parent, i);
        if r != main {
            // Name a block of the smaller part: that is the one detached.
            let other = size(r, &mut parent);
            let (lone, rest) = if other <= main_size { (i, first) } else { (first, i) };
            return Err(desc.error_at(
                desc.blocks[lone].span.clone(),
                &format!(
                    "block '{}' is not connected to the drivetrain of '{}': its connections make a part of \
                     their own, which nothing of the drivetrain drives",
                    desc.blocks[lone].name, desc.blocks[rest].name
                ),
            ));
        }
    }
    Ok(())
}

/// A port reference "block.port" resolved.
fn resolve(
    desc: &Description,
    checked: &[Checked],
    name: &str,
    span: &std::ops::Range<usize>,
) -> Result<(usize, usize), String> {
    let (b, p) = name
        .split_once('.')
        .ok_or_else(|| desc.error_at(span.clone(), &format!("'{name}' is not of the form \"block.port\"")))?;
    let bi = checked
        .iter()
        .position(|c| c.block.name == b)
        .ok_or_else(|| desc.error_at(span.clone(), &format!("connection '{name}': there is no block '{b}'")))?;
    let pi = checked[bi].spec.ports.iter().position(|q| q.name == p).ok_or_else(|| {
        let known: Vec<&str> = checked[bi].spec.ports.iter().map(|q| q.name).collect();
        desc.error_at(
            span.clone(),
            &format!(
                "connection '{name}': block '{b}' ({}) has no port '{p}' (ports: {})",
                checked[bi].spec.name,
                known.join(", ")
            ),
        )
    })?;
    Ok((bi, pi))
}

fn local_inertias(c: &Checked) -> Vec<f64> {
    c.spec.inertias.iter().map(|name| c.value(name)).collect()
}

/// The root of `i` in the union–find forest `p` (with path halving).
fn find_root(p: &mut [usize], mut i: usize) -> usize {
    while p[i] != i {
        p[i] = p[p[i]];
        i = p[i];
    }
    i
}

impl Interface {
    /// The interface a description exposes: every block parameter as `block.param` (its value in
    /// the description as start), the own inputs, and the outputs.
    pub fn of(desc: &Description) -> Result<Interface, String> {
        let checked = check_blocks(desc)?;
        let mut itf = Interface {
            params: vec![],
            strings: vec![],
            inputs: vec![],
            outputs: vec![],
            has_control: false,
            gears: None,
        };
        for c in &checked {
            let n = &c.block.name;
            for (p, v) in c.spec.params.iter().zip(&c.values) {
                itf.params.push(ParamDef { name: format!("{n}.{}", p.name), spec: *p, value: *v });
            }
            for (s, v) in c.spec.strings.iter().zip(&c.strings) {
                itf.strings.push(StringParamDef {
                    name: format!("{n}.{}", s.name),
                    description: s.description,
                    value: v.clone(),
                });
            }
            for (s, src) in c.spec.signals.iter().zip(&c.sources) {
                if *src == Source::Input {
                    itf.inputs.push(InputDef {
                        name: format!("{n}.{}", s.name),
                        unit: s.unit,
                        description: s.description,
                        start: s.default,
                    });
                }
            }
            itf.has_control |= c.spec.name == "control";
            if let Some(kind) = GearboxKind::of_kind_name(c.spec.name) {
                itf.gears = Some(kind.gears());
            }
            let outs = (c.spec.outputs)(n, &|p: &str| c.value(p));
            itf.outputs.extend(outs);
        }
        for (name, d) in ENERGY_OUTPUTS {
            itf.outputs.push(OutputDef {
                name: format!("energy.{name}"),
                unit: "J",
                display_unit: Some("kJ"),
                description: d.to_string(),
                ty: ValueType::Real,
            });
        }
        Ok(itf)
    }
}

/// The energy audit: engine work + external work = kinetic + every loss + grade + stored + balance.
/// The number of energy-audit outputs (the last outputs of every assembly).
pub const N_ENERGY: usize = 13;

pub const ENERGY_OUTPUTS: &[(&str, &str); N_ENERGY] = &[
    ("engine_work", "Work the engine delivered to the crank since the start"),
    ("external_work", "Work of external torque sources since the start"),
    ("kinetic", "Kinetic energy gained since the start"),
    ("clutch", "Energy dissipated in clutch slip and lock-up"),
    ("gears", "Energy lost in gear meshes, differentials and their locks"),
    ("tire_slip", "Energy dissipated in tire slip"),
    ("rolling", "Energy lost to rolling resistance"),
    ("air", "Energy lost to air drag"),
    ("brakes", "Energy dissipated in the brakes"),
    ("shafts", "Energy dissipated in shaft damping"),
    ("grade", "Potential energy gained on the slope"),
    ("stored", "Elastic energy stored in shafts, tires and stuck couplings (change since the start)"),
    ("balance", "Residual of the energy audit (engine + external work minus everything above)"),
];

/// Pieces a step may be cut into at most (scheduled changes of the control block's commands
/// and the iterations locating its conditions).
const MAX_PIECES: usize = 8;

/// A predicted crossing of a control condition closer than this fraction of the step counts as
/// reached (see [`Assembly::step`]).
pub const LOCATE_TOLERANCE: f64 = 0.01;

/// An assembled drivetrain, ready to step.
#[derive(Clone, Debug)]
pub struct Assembly {
    pub name: String,
    pub(super) net: Network,
    pub(super) blocks: Vec<Box<dyn BlockRuntime>>,
    signals: Vec<SignalRt>,
    pub(super) inputs: Vec<f64>,
    pub(super) control: Option<Controller>,
    /// External commands (used when there is no control block or `external_control` is set).
    pub external: Commands,
    pub external_control: bool,
    pub(super) commands: Commands,
    gearbox: Option<usize>,
    wheels_per_axle: [usize; 3],
    /// The blocks' fixed roles, found once (links.rs).
    pub(super) links: Links,
    pub(super) acceleration: f64,
    /// Rates of what the control block measures over the last step (per second: the engine
    /// speed's and the vehicle speed's from `Network::step_rate`, the clutch and brake torques'
    /// from their values at the ends of the step), for locating its conditions.
    pub(super) rates: Measured,
    /// The communication time and the step computed ahead of it (comm.rs).
    pub(super) comm: super::comm::Comm,
    /// (first output, number of outputs) of every block.
    out_blocks: Vec<(usize, usize)>,
    /// The block of every output but the energy audit.
    output_block: Vec<usize>,
    categories: Vec<Option<Category>>,
    events: Events,
    /// Every block's [`BlockRuntime::watch`] at the start of the step being taken.
    watched: Vec<i64>,
    /// The name of every block, for the event log.
    block_names: Vec<String>,
    pub(super) stored0: Vec<f64>,
    pub(super) kinetic0: f64,
    interface: Interface,
}

/// Something that happened in a block (an engine stalled), for the event log.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    pub time: f64,
    /// The block's index in the description (`Interface` order).
    pub block: usize,
    pub what: &'static str,
    /// A value that goes with it (the gear engaged), NaN for none.
    pub value: f64,
    /// Abuse the importer must hear of (fmi2Warning).
    pub warning: bool,
}

/// The events of the steps since they were last taken: kept without allocating in a step, up
/// to [`MAX_EVENTS`] (the rest are counted).
#[derive(Clone, Debug, Default)]
pub struct Events {
    list: Vec<Event>,
    dropped: usize,
}

/// The most events kept between two [`Assembly::take_events`].
pub const MAX_EVENTS: usize = 64;

impl Events {
    fn push(&mut self, e: Event) {
        if self.list.len() < MAX_EVENTS {
            self.list.push(e);
        } else {
            self.dropped += 1;
        }
    }
}

/// Parameter values that override the description (an FMU's parameters).
pub trait Overrides {
    fn real(&self, name: &str) -> Option<f64>;
    fn string(&self, name: &str) -> Option<String>;
}

/// No overrides: the description's values.
pub struct NoOverrides;
impl Overrides for NoOverrides {
    fn real(&self, _: &str) -> Option<f64> {
        None
    }
    fn string(&self, _: &str) -> Option<String> {
        None
    }
}

impl Assembly {
    /// Builds the assembly; relative file parameters (tire files) are looked up in `dir`.
    pub fn new(desc: &Description, overrides: &dyn Overrides, dir: &Path) -> Result<Assembly, String> {
        let read = |file: &str| -> Result<String, String> {
            let path = if Path::new(file).is_absolute() { PathBuf::from(file) } else { dir.join(file) };
            std::fs::read_to_string(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
        };
        Self::with_files(desc, overrides, &read)
    }

    /// Builds the assembly; `read(name)` gives the text of a file the description names.
    pub fn with_files(
        desc: &Description,
        overrides: &dyn Overrides,
        read: &dyn Fn(&str) -> Result<String, String>,
    ) -> Result<Assembly, String> {
        let mut checked = check_blocks(desc)?;
        let interface = Interface::of(desc)?;
        for c in checked.iter_mut() {
            for (i, p) in c.spec.params.iter().enumerate() {
                if let Some(v) = overrides.real(&format!("{}.{}", c.block.name, p.name)) {
                    c.values[i] = p.check(v).map_err(|e| format!("block '{}': {e}", c.block.name))?;
                }
            }
            for (i, s) in c.spec.strings.iter().enumerate() {
                if let Some(v) = overrides.string(&format!("{}.{}", c.block.name, s.name)) {
                    c.strings[i] = v;
                }
            }
        }
        // Ports and connections: mass flanges joined directly merge (union–find); ends meet flanges.
        let mut first_body = Vec::with_capacity(checked.len());
        let mut inertias: Vec<f64> = Vec::new();
        let mut body_names: Vec<String> = Vec::new();
        for c in &checked {
            first_body.push(inertias.len());
            for (k, j) in local_inertias(c).into_iter().enumerate() {
                inertias.push(j);
                body_names.push(format!("{}#{k}", c.block.name));
            }
        }
        let mut parent: Vec<usize> = (0..inertias.len()).collect();
        let find = find_root;
        let mut used: BTreeMap<(usize, usize), std::ops::Range<usize>> = BTreeMap::new();
        let mut end_at: BTreeMap<(usize, usize), usize> = BTreeMap::new(); // (block, end) -> local body
        for conn in &desc.connections {
            let a = resolve(desc, &checked, &conn.a, &conn.span)?;
            let b = resolve(desc, &checked, &conn.b, &conn.span)?;
            for (end, name) in [(a, &conn.a), (b, &conn.b)] {
                if let Some(prev) = used.insert(end, conn.span.clone()) {
                    return Err(desc.error_at(
                        conn.span.clone(),
                        &format!(
                            "port '{name}' is connected twice (first on line {})",
                            super::desc::line_of(&desc.text, prev.start)
                        ),
                    ));
                }
            }
            let ka = checked[a.0].spec.ports[a.1].kind;
            let kb = checked[b.0].spec.ports[b.1].kind;
            match (ka, kb) {
                (PortKind::Mass(la), PortKind::Mass(lb)) => {
                    let (ra, rb) = (find(&mut parent, first_body[a.0] + la), find(&mut parent, first_body[b.0] + lb));
                    parent[ra] = rb;
                }
                (PortKind::End(e), PortKind::Mass(l)) => {
                    end_at.insert((a.0, e), first_body[b.0] + l);
                }
                (PortKind::Mass(l), PortKind::End(e)) => {
                    end_at.insert((b.0, e), first_body[a.0] + l);
                }
                (PortKind::End(_), PortKind::End(_)) => {
                    return Err(desc.error_at(
                        conn.span.clone(),
                        &format!(
                            "'{}' and '{}' are both compliance ends: a loop of blocks with no mass to integrate \
                             (put an inertia between them)",
                            conn.a, conn.b
                        ),
                    ))
                }
            }
        }
        for (bi, c) in checked.iter().enumerate() {
            for (pi, p) in c.spec.ports.iter().enumerate() {
                if !p.optional && !used.contains_key(&(bi, pi)) {
                    return Err(desc.error_at(
                        c.block.span.clone(),
                        &format!("port '{}.{}' is not connected", c.block.name, p.name),
                    ));
                }
            }
        }
        check_graph(desc)?;
        // One network body per rigid group.
        let mut b = NetworkBuilder::new();
        let mut group_body: BTreeMap<usize, BodyId> = BTreeMap::new();
        let mut body_of = vec![0usize; inertias.len()];
        let mut group_j: BTreeMap<usize, (f64, String)> = BTreeMap::new();
        for i in 0..inertias.len() {
            let r = find(&mut parent, i);
            let e = group_j.entry(r).or_insert((0.0, String::new()));
            e.0 += inertias[i];
            if !e.1.is_empty() {
                e.1.push('+');
            }
            e.1.push_str(&body_names[i]);
        }
        for (r, (j, name)) in &group_j {
            group_body.insert(*r, b.body(name, *j, 0.0, 0.0));
        }
        for i in 0..inertias.len() {
            body_of[i] = group_body[&find(&mut parent, i)];
        }
        let body = |bi: usize, local: usize| body_of[first_body[bi] + local];

        let mut categories: Vec<Option<Category>> = Vec::new();
        let mut controller = None;
        // The vehicle body first: the wheels' tires act between their wheel and it.
        let vehicle_body = checked
            .iter()
            .find(|c| c.spec.name == "vehicle")
            .map(|c| super::system_kinds::vehicle_body(&|p: &str| c.value(p), &mut b))
            .transpose()
            .map_err(|e| {
                let vi = checked.iter().position(|c| c.spec.name == "vehicle").expect("a vehicle block");
                desc.error_at(checked[vi].block.span.clone(), &format!("block '{}': {e}", checked[vi].block.name))
            })?;
        let mut wheels_per_axle = [0usize; 3];
        let mut blocks = Vec::with_capacity(checked.len());
        for (bi, c) in checked.iter().enumerate() {
            let bodies: Vec<BodyId> = (0..c.spec.inertias.len()).map(|local| body(bi, local)).collect();
            let n_ends = c.spec.ports.iter().filter(|p| matches!(p.kind, PortKind::End(_))).count();
            let ends: Vec<Option<BodyId>> = (0..n_ends).map(|e| end_at.get(&(bi, e)).map(|&i| body_of[i])).collect();
            let error_at_block = |e: &str| desc.error_at(c.block.span.clone(), e);
            let mut place = Place {
                name: &c.block.name,
                spec: &c.spec,
                values: &c.values,
                strings: &c.strings,
                bodies: &bodies,
                ends: &ends,
                builder: &mut b,
                categories: &mut categories,
                read,
                vehicle: vehicle_body,
                controller: &mut controller,
                wheels_per_axle: &mut wheels_per_axle,
                error_at_block: &error_at_block,
            };
            blocks.push((c.spec.place)(&mut place)?);
        }
        let role = |r: fn(Role) -> bool| blocks.iter().position(|b| r(b.role()));
        let gearbox = role(|r| matches!(r, Role::Gearbox { .. }));
        let control = controller;
        let method = match desc.solver.method.as_str() {
            "implicit" => Method::Implicit { order: desc.solver.order },
            "rk4" => Method::Rk4,
            other => return Err(format!("{}: [solver] method '{other}' is not \"implicit\" or \"rk4\"", desc.file)),
        };
        let mut net = b.build(desc.solver.internal_step, method).map_err(|e| format!("{}: {e}", desc.file))?;
        let mut signals = Vec::new();
        let mut n_inputs = 0;
        for (bi, c) in checked.iter().enumerate() {
            for (signal, (def, src)) in c.spec.signals.iter().zip(&c.sources).enumerate() {
                let input = if *src == Source::Input {
                    n_inputs += 1;
                    Some(n_inputs - 1)
                } else {
                    None
                };
                signals.push(SignalRt { block: bi, signal, def: *def, source: *src, input });
            }
        }
        let stored0 = Vec::new();
        let mut a = Assembly {
            name: desc.name.clone(),
            net: {
                net.settle_modes();
                net
            },
            blocks,
            inputs: interface.inputs.iter().map(|i| i.start).collect(),
            signals,
            control,
            external: Commands::default(),
            external_control: false,
            commands: Commands::default(),
            gearbox,
            wheels_per_axle,
            links: Links::default(),
            acceleration: 0.0,
            rates: Measured::default(),
            comm: super::comm::Comm::default(),
            out_blocks: Vec::new(),
            output_block: Vec::new(),
            categories,
            events: Events { list: Vec::with_capacity(MAX_EVENTS), dropped: 0 },
            watched: vec![0; checked.len()],
            block_names: checked.iter().map(|c| c.block.name.clone()).collect(),
            stored0,
            kinetic0: 0.0,
            interface,
        };
        a.links = Links::of(&a.blocks);
        (a.out_blocks, a.output_block) = a.output_layout();
        if a.output_block.len() + N_ENERGY != a.interface.outputs.len() {
            return Err(format!(
                "internal error: the blocks give {} outputs, the interface declares {}",
                a.output_block.len() + N_ENERGY,
                a.interface.outputs.len()
            ));
        }
        a.comm = super::comm::Comm::new(a.interface.outputs.len(), a.blocks.len());
        a.apply_signals(0.0);
        a.net.settle_modes();
        a.reset_energy_baseline();
        Ok(a)
    }

    /// Calls `f(event, block name)` for every event up to time `until` (the communication
    /// time: the solver may have run ahead of it, comm.rs) and forgets them; returns how many
    /// did not fit in the log ([`MAX_EVENTS`]) since the last call.
    pub fn take_events(&mut self, until: f64, mut f: impl FnMut(&Event, &str)) -> usize {
        let names = &self.block_names;
        self.events.list.retain(|e| {
            let due = e.time <= until;
            if due {
                f(e, &names[e.block]);
            }
            !due
        });
        std::mem::take(&mut self.events.dropped)
    }

    /// Forgets the events after the network's present time (a step computed ahead was dropped).
    pub(super) fn forget_events_ahead(&mut self) {
        let t = self.net.time();
        self.events.list.retain(|e| e.time <= t);
    }

    pub(super) fn reset_energy_baseline(&mut self) {
        let n = self.categories.len();
        self.categories.resize(n.max(self.element_count()), None);
        self.stored0 = (0..self.element_count()).map(|e| self.net.stored_energy(e)).collect();
        self.kinetic0 = self.net.kinetic_energy();
    }

    fn element_count(&self) -> usize {
        self.net.n_elements()
    }

    pub fn interface(&self) -> &Interface {
        &self.interface
    }
    pub fn network(&self) -> &Network {
        &self.net
    }
    pub fn time(&self) -> f64 {
        self.net.time()
    }
    pub fn internal_step(&self) -> f64 {
        self.net.step_size()
    }
    /// See [`Network::set_jacobian_reuse`].
    pub fn set_jacobian_reuse(&mut self, steps: usize) {
        self.net.set_jacobian_reuse(steps);
    }
    pub fn set_internal_step(&mut self, h: f64) {
        self.net.set_step_size(h);
    }
    /// Sets the value of own input `i` (in `interface().inputs` order).
    pub fn set_input(&mut self, i: usize, value: f64) {
        if let Some(x) = self.inputs.get_mut(i) {
            *x = value;
        }
    }
    pub fn commands(&self) -> Commands {
        self.commands
    }

    pub(super) fn apply_signals(&mut self, t: f64) {
        let Assembly { net, blocks, signals, inputs, commands, .. } = self;
        for s in signals.iter() {
            let input = s.input.map(|i| inputs[i]).unwrap_or(0.0);
            let value = s.source.value(t, commands.get(s.def.command), input);
            blocks[s.block].set_signal(s.signal, value, net, commands);
        }
    }

    /// Sets every tire's load from the vehicle's axle loads (at the acceleration of the step
    /// before), shared equally between the wheels of an axle.
    pub(super) fn update_loads(&mut self) {
        let Some((_, params)) = &self.links.vehicle else { return };
        let loads = params.axle_loads(self.acceleration, self.commands.slope);
        let per_axle = self.wheels_per_axle;
        for w in &self.links.wheels {
            if let Some(Block::Tire(t)) = self.net.block_mut(w.tire) {
                t.fz = (loads[w.axle] / per_axle[w.axle].max(1) as f64).max(0.0);
            }
        }
    }

    /// The sum of the loads the tires on `axle` used in the last step, if it has wheels.
    pub fn tire_loads_used(&self, axle: usize) -> Option<f64> {
        if self.wheels_per_axle.get(axle).copied().unwrap_or(0) == 0 {
            return None;
        }
        let used = self
            .links
            .wheels
            .iter()
            .filter(|w| w.axle == axle)
            .filter_map(|w| match self.net.block(w.tire) {
                Some(Block::Tire(t)) => Some(t.fz),
                _ => None,
            })
            .sum();
        Some(used)
    }

    /// The vehicle's acceleration over the last step (m/s²).
    pub fn acceleration(&self) -> f64 {
        self.acceleration
    }

    /// Advances by one internal step.
    ///
    /// The control block's decisions are not left to the step boundaries: when it schedules a
    /// change of its commands inside the step (the end of a clutch ramp, the next stage of a
    /// shift), or when the condition that ends its phase (an upshift speed, the start of the
    /// braking, the standstill) is predicted to be met inside the step, the step ends at that
    /// instant and the rest follows as another piece. A predicted condition is located by the
    /// secant through the speeds' rates of the last piece; once the next crossing is closer
    /// than [`LOCATE_TOLERANCE`] of the step, the decision is taken there
    /// ([`Controller::update_located`]). So the shift instants do not move with the step size
    /// (by up to one step otherwise).
    pub fn step(&mut self) -> Result<(), String> {
        self.comm.live_changed();
        let h = self.net.step_size();
        let t_end = self.net.time() + h;
        let min_piece = 1e-6 * h;
        let mut result = Ok(());
        for _ in 0..MAX_PIECES {
            let t = self.net.time();
            let rest = t_end - t;
            if rest <= min_piece {
                break;
            }
            let phase = self.control_phase();
            let mut piece = self.update_commands(t, rest, h);
            self.phase_event(t, phase);
            piece = self.signal_break(t, piece, min_piece);
            let piece = if rest - piece <= min_piece { rest } else { piece };
            self.net.set_step_size(piece);
            result = self.step_piece(t);
            if result.is_err() {
                break;
            }
        }
        // A step cut into more than MAX_PIECES pieces (not seen: each cut is a distinct event or a
        // secant iteration) ends with one more piece, so that the step always reaches its end.
        if result.is_ok() && t_end - self.net.time() > min_piece {
            let t = self.net.time();
            self.net.set_step_size(t_end - t);
            self.commands_at(t, false);
            result = self.step_piece(t);
        }
        self.net.set_step_size(h);
        result
    }

    /// An event if the control block's phase changed at `t` from `before`.
    fn phase_event(&mut self, t: f64, before: i32) {
        let now = self.control_phase();
        if now != before {
            if let Some(block) = self.links.control_block {
                self.events.push(Event { time: t, block, what: "phase", value: now as f64, warning: false });
            }
        }
    }

    /// Updates the commands at `t` and gives the length of the next piece, no longer than
    /// `rest`: up to the control block's next scheduled change or its predicted condition.
    fn update_commands(&mut self, t: f64, rest: f64, h: f64) -> f64 {
        let active = !self.external_control && self.control.is_some();
        if !active {
            self.commands = self.external;
            return rest;
        }
        // What the control block measures: the state does not change until the next piece.
        let m = self.measure();
        self.commands_from(t, false, &m);
        let mut piece = self.to_scheduled_change(t, rest, h);
        let control = self.control.as_ref().expect("active control");
        match control.predict_condition(&m, &self.rates, piece) {
            Some(dt) if dt <= LOCATE_TOLERANCE * h => {
                // The condition is met now (within the location's tolerance).
                self.commands_from(t, true, &m);
                piece = self.to_scheduled_change(t, rest, h);
            }
            Some(dt) if dt < piece => piece = dt,
            _ => {}
        }
        piece
    }

    /// `rest`, or the time from `t` to the control block's next scheduled change if that comes
    /// first.
    fn to_scheduled_change(&self, t: f64, rest: f64, h: f64) -> f64 {
        match self.control.as_ref().and_then(|c| c.next_event()) {
            Some(te) if te > t + 1e-6 * h && te < t + rest => te - t,
            _ => rest,
        }
    }

    /// Sets the commands for the time from `t` on: the control block's (updated to `t`, with
    /// its condition taken as met when `located`) or the external ones.
    fn commands_at(&mut self, t: f64, located: bool) {
        let m = self.measure();
        self.commands_from(t, located, &m);
    }

    /// [`Self::commands_at`] with what the control block measures now, `m`.
    fn commands_from(&mut self, t: f64, located: bool, m: &Measured) {
        self.commands = match self.control.as_mut() {
            Some(control) if !self.external_control => {
                let c = if located { control.update_located(t, m) } else { control.update(t, m) };
                Commands::from_control(c, self.external.slope)
            }
            _ => self.external,
        };
    }

    /// The piece from `t` shortened to end at the first switching time of a step signal inside
    /// it, if any.
    fn signal_break(&self, t: f64, piece: f64, min_piece: f64) -> f64 {
        self.signals.iter().fold(piece, |p, s| match s.source {
            Source::Step { time, .. } if time > t + min_piece && time < t + p => time - t,
            _ => p,
        })
    }

    /// One network step of the current step size from `t`. The commands and signals are held
    /// over the step at their values at its midpoint: the mean of a ramp (the clutch and brake
    /// ramps of the control block) over the step, so that the torque it transmits over the step
    /// is exact and a ramp does not lag by half a step; a piece never straddles a scheduled
    /// change or a step signal's switching time.
    fn step_piece(&mut self, t: f64) -> Result<(), String> {
        // The watched states before the commands of the piece are applied (a gear selected now
        // is an event of this piece).
        for (w, b) in self.watched.iter_mut().zip(&self.blocks) {
            *w = b.watch(&self.net);
        }
        let mid = t + 0.5 * self.net.step_size();
        if let Some(control) = self.control.as_ref().filter(|_| !self.external_control) {
            self.commands = Commands::from_control(control.commands(mid), self.external.slope);
        }
        self.apply_signals(mid);
        self.update_loads();
        let v0 = self.vehicle_speed();
        let torques0 = self.control.as_ref().map(|_| (self.clutch_torque(), self.brake_torque()));
        self.net.step()?;
        let Assembly { net, blocks, events, watched, .. } = self;
        for (block, (b, before)) in blocks.iter_mut().zip(watched.iter()).enumerate() {
            b.after_step(net);
            let after = b.watch(net);
            if after != *before {
                if let Some(c) = b.change(*before, after) {
                    events.push(Event { time: net.time(), block, what: c.what, value: c.value, warning: c.warning });
                }
            }
            b.check(net)?;
        }
        let h = self.net.step_size();
        self.acceleration = (self.vehicle_speed() - v0) / h;
        let (clutch0, brake0) = torques0.unwrap_or_default();
        self.rates = Measured {
            engine_speed: self.links.engine_body.map_or(0.0, |b| self.net.step_rate(b)),
            vehicle_speed: self.links.vehicle.as_ref().map_or(0.0, |(b, _)| self.net.step_rate(*b)),
            clutch_slip: 0.0,
            clutch_torque: torques0.map_or(0.0, |_| (self.clutch_torque() - clutch0) / h),
            brake_torque: torques0.map_or(0.0, |_| (self.brake_torque() - brake0) / h),
        };
        Ok(())
    }

    /// What the control block measures now: the engine and vehicle speeds, the first clutch's
    /// slip and torque, and the sum of the wheels' brake torques.
    pub fn measure(&self) -> Measured {
        let slip = match &self.links.clutch {
            Some(c) => self.net.speed(c.side_1) - self.net.speed(c.side_2),
            None => 0.0,
        };
        Measured {
            engine_speed: self.engine_speed(),
            vehicle_speed: self.vehicle_speed(),
            clutch_slip: slip,
            clutch_torque: self.clutch_torque(),
            brake_torque: self.brake_torque(),
        }
    }

    /// The torque the first clutch transmits to its driven side now (N·m).
    fn clutch_torque(&self) -> f64 {
        match &self.links.clutch {
            Some(c) => -self.net.port_torque(c.coupling, 0),
            None => 0.0,
        }
    }

    /// The sum of the wheels' brake torques now, positive against forward rotation (N·m).
    pub fn brake_torque(&self) -> f64 {
        self.links.wheels.iter().map(|w| -self.net.port_torque(w.brake, 0)).sum()
    }

    pub fn engine_speed(&self) -> f64 {
        self.links.engine_body.map_or(0.0, |b| self.net.speed(b))
    }
    pub fn vehicle_speed(&self) -> f64 {
        self.links.vehicle.as_ref().map_or(0.0, |(b, _)| self.net.speed(*b))
    }
    pub fn distance(&self) -> f64 {
        self.links.vehicle.as_ref().map_or(0.0, |(b, _)| self.net.angle(*b))
    }
    pub fn gear(&self) -> i32 {
        match self.gearbox.map(|i| self.blocks[i].role()) {
            Some(Role::Gearbox { gear }) => gear,
            _ => 0,
        }
    }
    /// The control block's state machine, if the assembly has one.
    pub fn controller(&self) -> Option<&Controller> {
        self.control.as_ref()
    }
    pub fn control_phase(&self) -> i32 {
        self.control.as_ref().map(|c| c.phase().code()).unwrap_or(0)
    }

    /// The energy-audit outputs ([`ENERGY_OUTPUTS`] order) of a state of this assembly's network.
    pub(super) fn energy(&self, net: EnergyView) -> [f64; N_ENERGY] {
        let mut work = [0.0; 10];
        let mut lost = [0.0; 10];
        let mut stored = 0.0;
        for e in 0..self.net.n_elements() {
            let Some(cat) = self.categories.get(e).copied().flatten() else { continue };
            let i = cat as usize;
            // As `Network::dissipated`, with the stored energy (a quadrature for a tire)
            // evaluated once.
            let (w, now) = (net.work(e), net.stored_energy(e));
            work[i] += w;
            lost[i] += -w - (now - self.stored0[e]);
            stored += now - self.stored0[e];
        }
        use Category as C;
        let engine = work[C::Engine as usize];
        let external = work[C::External as usize];
        let kinetic = net.kinetic_energy() - self.kinetic0;
        let grade = -work[C::Grade as usize];
        let losses = [C::Clutch, C::Gears, C::Tire, C::Rolling, C::Air, C::Brake, C::Shaft].map(|c| lost[c as usize]);
        let balance = engine + external - kinetic - losses.iter().sum::<f64>() - grade - stored;
        [
            engine, external, kinetic, losses[0], losses[1], losses[2], losses[3], losses[4], losses[5], losses[6],
            grade, stored, balance,
        ]
    }

    /// Writes every output of the solver's present state but the energy audit (the last
    /// [`N_ENERGY`]), in `interface().outputs` order, into `out` (no allocation);
    /// [`Assembly::outputs`] gives all of them at the communication time.
    pub(super) fn live_outputs(&self, out: &mut [f64]) {
        for b in 0..self.blocks.len() {
            self.live_block_outputs(b, out);
        }
    }

    /// Writes the outputs of block `b` of the solver's present state into their places in `out`
    /// (`interface().outputs` order; no allocation).
    pub(super) fn live_block_outputs(&self, b: usize, out: &mut [f64]) {
        let (Some(blk), Some(&(first, count))) = (self.blocks.get(b), self.out_blocks.get(b)) else { return };
        let Some(out) = out.get_mut(first..first + count) else { return };
        let mut slots = out.iter_mut();
        blk.outputs(self, &mut |x| {
            if let Some(slot) = slots.next() {
                *slot = x;
            }
        });
    }

    /// (first output, number of outputs) of every block, and the block of every output but the
    /// energy audit (the last [`N_ENERGY`]).
    fn output_layout(&self) -> (Vec<(usize, usize)>, Vec<usize>) {
        let mut blocks = Vec::with_capacity(self.blocks.len());
        let mut of = Vec::new();
        for (b, blk) in self.blocks.iter().enumerate() {
            let mut count = 0;
            blk.outputs(self, &mut |_| count += 1);
            blocks.push((of.len(), count));
            of.extend(std::iter::repeat_n(b, count));
        }
        (blocks, of)
    }

    /// The block whose outputs include output `k` (`None` for the energy audit).
    pub(super) fn block_of_output(&self, k: usize) -> Option<usize> {
        self.output_block.get(k).copied()
    }

    pub(super) fn n_blocks(&self) -> usize {
        self.blocks.len()
    }
}
