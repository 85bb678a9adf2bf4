//! `fmu-build --ssp`: an assembly description → an SSP (System Structure and Parameterization
//! 1.0) archive of FMUs, which FMI tools (libcosim, OMSimulator) co-simulate:
//!
//! ```text
//! SystemStructure.ssd        the system: one component per block or sub-assembly, connections
//!                            with units, the default experiment (libcosim's fixed-step annotation)
//! resources/<Model>.fmu      each FMU used, once (components share it)
//! resources/<component>.ssv  each component's parameter values (an SSV parameter set)
//! ```
//!
//! A block becomes the FMU of its type ([`BLOCK_FMUS`]): a mass block takes the torques at its
//! flanges and gives their speeds and angles, a shaft takes the angles and speeds of its ends
//! and gives the torque, coupled so that a fixed-step master does not pump energy into the
//! masses (docs/design.md, "Co-simulation of block FMUs"). Blocks that cannot be cut apart that
//! way (joined flange to flange, the vehicle body with its wheels, the description's
//! partitions) are a sub-assembly FMU of their own ([`crate::partition`]); the control block is
//! the Control FMU, wired to every command and measurement. So every connection between
//! components joins a shaft end and a mass flange. Errors name the description's file and
//! line, like those of `--from`.

use crate::partition;
use fmi2::meta::{Causality, VarKind};
use fmi2::ModelInfo;
use fmus::assembly::Source;
use powertrain::assembly::desc::{line_of, BlockDesc, Description};
use powertrain::assembly::kinds::{self, PortKind};
use powertrain::assembly::Interface;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::sync::Arc;

/// A mass flange of a block FMU: the torque input acting on it and its speed and angle outputs.
#[derive(Clone, Copy, Debug)]
pub struct Flange {
    /// The port of the description's block type.
    pub port: &'static str,
    /// The FMU input of the torque at the flange.
    pub torque: &'static str,
    /// Whether a positive value of that input drives the flange forward (`T_in`, `T_1`) or
    /// loads it (`T_out`, `T_2`: positive resists forward rotation).
    pub drives: bool,
    pub speed: &'static str,
    pub angle: &'static str,
}

/// A block type a description may use and the block FMU it becomes.
#[derive(Clone, Copy, Debug)]
pub struct BlockFmu {
    pub kind: &'static str,
    pub model: &'static str,
    /// The mass flanges (empty for the shaft, whose ends are [`SHAFT_ENDS`]).
    pub flanges: &'static [Flange],
    /// The block type's input signals and the FMU inputs they are (`None`: the FMU has no
    /// such input, the signal has no effect on it).
    pub signals: &'static [(&'static str, Option<&'static str>)],
    /// Parameters of the block type that are the assembly's checks, not the block's: an SSP
    /// does not carry them.
    pub assembly_only: &'static [&'static str],
}

const fn flange(
    port: &'static str,
    torque: &'static str,
    drives: bool,
    speed: &'static str,
    angle: &'static str,
) -> Flange {
    Flange { port, torque, drives, speed, angle }
}

/// The block types the SSP export takes, and their FMUs.
pub const BLOCK_FMUS: &[BlockFmu] = &[
    BlockFmu {
        kind: "inertia",
        model: "Inertia",
        flanges: &[flange("a", "T_1", true, "w", "phi"), flange("b", "T_2", false, "w", "phi")],
        signals: &[],
        assembly_only: &[],
    },
    BlockFmu { kind: "shaft", model: "Shaft", flanges: &[], signals: &[], assembly_only: &[] },
    BlockFmu {
        kind: "engine",
        model: "Engine",
        flanges: &[flange("flange", "T_out", false, "w", "phi")],
        signals: &[("throttle", Some("u")), ("start", Some("start"))],
        assembly_only: &["overspeed_factor", "overspeed_error"],
    },
    BlockFmu {
        kind: "clutch",
        model: "Clutch",
        flanges: &[flange("in", "T_in", true, "w_1", "phi_1"), flange("out", "T_out", false, "w_2", "phi_2")],
        signals: &[("engagement", Some("engagement"))],
        assembly_only: &[],
    },
    BlockFmu {
        kind: "gearbox_7r",
        model: "Gearbox7R",
        flanges: &[flange("in", "T_in", true, "w_in", "phi_in"), flange("out", "T_out", false, "w_out", "phi_out")],
        signals: &[("gear", Some("gear")), ("range", Some("range"))],
        assembly_only: &[],
    },
    BlockFmu {
        kind: "gearbox_5r",
        model: "Gearbox5R",
        flanges: &[flange("in", "T_in", true, "w_in", "phi_in"), flange("out", "T_out", false, "w_out", "phi_out")],
        signals: &[("gear", Some("gear")), ("range", None)],
        assembly_only: &[],
    },
    BlockFmu {
        kind: "gearbox_1",
        model: "Gearbox1",
        flanges: &[flange("in", "T_in", true, "w_in", "phi_in"), flange("out", "T_out", false, "w_out", "phi_out")],
        signals: &[("gear", Some("gear")), ("range", None)],
        assembly_only: &[],
    },
    BlockFmu {
        kind: "differential",
        model: "Differential",
        flanges: &[
            flange("in", "T_in", true, "w_in", "phi_in"),
            flange("left", "T_l", false, "w_l", "phi_l"),
            flange("right", "T_r", false, "w_r", "phi_r"),
        ],
        signals: &[("lock", Some("lock"))],
        assembly_only: &[],
    },
    BlockFmu {
        kind: "retarder",
        model: "Retarder",
        flanges: &[flange("flange", "T_drive", true, "w", "phi")],
        signals: &[("fill", Some("fill"))],
        assembly_only: &[],
    },
];

/// The shaft's ends: (port, angle input, speed input, the sign of the Shaft FMU's torque `T`
/// on the mass at that end: it loads end 1 and drives end 2).
pub const SHAFT_ENDS: [(&str, &str, &str, f64); 2] = [("a", "phi_1", "w_1", -1.0), ("b", "phi_2", "w_2", 1.0)];

/// A value bound to a component's variable by its parameter set.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real { value: f64, unit: Option<String> },
    Integer(i32),
    Boolean(bool),
}

/// One component of the system: a block and its FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    pub name: String,
    pub model: String,
    /// The parameter set: variable name → value, in the FMU's order.
    pub values: Vec<(String, Value)>,
}

/// One connection, from an output to an input, with the factor the input takes it by (−1 where
/// the shaft's torque acts on a flange against the sign of the flange's torque input).
#[derive(Clone, Debug, PartialEq)]
pub struct Link {
    pub from: (String, String),
    pub to: (String, String),
    pub factor: f64,
}

/// A description as a system of block FMUs.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    pub name: String,
    pub description: String,
    pub components: Vec<Component>,
    pub links: Vec<Link>,
    pub start_time: f64,
    pub stop_time: f64,
    /// The communication step of the default experiment.
    pub step: f64,
    /// What the export cannot vouch for (printed by `fmu-build`).
    pub warnings: Vec<String>,
}

impl Plan {
    /// The models used, each once, in the order of their first component.
    pub fn models(&self) -> Vec<&str> {
        let mut out: Vec<&str> = Vec::new();
        for c in &self.components {
            if !out.contains(&c.model.as_str()) {
                out.push(&c.model);
            }
        }
        out
    }
}

fn block_fmu(kind: &str) -> Option<&'static BlockFmu> {
    BLOCK_FMUS.iter().find(|b| b.kind == kind)
}

fn model<'a>(models: &'a [Arc<ModelInfo>], name: &str) -> Result<&'a ModelInfo, String> {
    models.iter().find(|m| m.model_name == name).map(|m| &**m).ok_or_else(|| format!("no shipped model '{name}'"))
}

/// The largest stable step of the coupling of two inertias by a shaft (docs/design.md):
/// h·k/J + 2.15·h²·c/J < 1, undamped h²·c/J < 0.638, with J the reduced inertia.
pub fn shaft_step_limit(c: f64, k: f64, j_reduced: f64) -> f64 {
    if c <= 0.0 {
        return if k > 0.0 { j_reduced / k } else { f64::INFINITY };
    }
    if k <= 0.0 {
        return (0.638 * j_reduced / c).sqrt();
    }
    // 2.15·c·h² + k·h − J = 0
    (-k + (k * k + 4.0 * 2.15 * c * j_reduced).sqrt()) / (2.0 * 2.15 * c)
}

/// The system of block FMUs and sub-assemblies ([`crate::partition`]) of the description of
/// `src` (already checked as an assembly: every block type, parameter and port exists), with
/// `models` the shipped interfaces; with the interfaces of its sub-assemblies, which are not
/// among them.
pub fn plan(src: &Source, models: &[Arc<ModelInfo>]) -> Result<(Plan, Vec<Arc<ModelInfo>>), powertrain::Error> {
    let desc = &src.desc;
    let interface = Interface::of(desc)?;
    let step = ssp_step(desc, desc.experiment.step_size)?;
    let groups = partition::groups(desc, |kind| block_fmu(kind).is_some())?;
    let control = desc.blocks.iter().find(|b| b.kind == "control");
    let mut components = Vec::new();
    let mut assemblies: Vec<Arc<ModelInfo>> = Vec::new();
    let mut links = Vec::new();
    // (the Control FMU's output, component, input) for every signal the control block drives.
    let mut commands: Vec<(&'static str, String, String)> = Vec::new();
    for g in &groups {
        if g.assembly {
            let text = partition::description(desc, g, step)?;
            let sub = Description::parse(&text, &format!("{} (sub-assembly {})", desc.file, g.name))?;
            let sub_interface = Interface::of(&sub)?;
            // The files its blocks name (the tire files of its wheels), as `Source::load` reads them.
            let files = src
                .files
                .iter()
                .filter(|(name, _)| sub_interface.strings.iter().any(|s| &s.value == name))
                .cloned()
                .collect();
            let info = fmus::assembly::info(&Source { desc: sub, files })?;
            let mut values = Vec::new();
            for p in &sub_interface.params {
                values.push((
                    p.name.clone(),
                    match p.spec.integer {
                        true => Value::Integer(p.value as i32),
                        false => Value::Real { value: p.value, unit: var_unit(&info, &p.name) },
                    },
                ));
            }
            for name in &g.blocks {
                let b = desc.block(name).expect("a block of the description");
                let kind =
                    kinds::kind(&b.kind).ok_or_else(|| format!("block type '{}' is not in the catalog", b.kind))?;
                for s in kind.signals {
                    if let (true, Some(out)) =
                        (partition::driven_by_control(desc, b, s.name, s.command), partition::control_output(s.command))
                    {
                        // `block.signal`, or `block.signal_command` beside an output `signal`.
                        let base = format!("{name}.{}", s.name);
                        let input = sub_interface
                            .inputs
                            .iter()
                            .find(|i| i.name == base || i.name == format!("{base}_command"))
                            .ok_or_else(|| format!("sub-assembly {}: no input for signal {base}", g.name))?;
                        commands.push((out, g.name.clone(), input.name.clone()));
                    }
                }
            }
            components.push(Component { name: g.name.clone(), model: info.model_name.clone(), values });
            assemblies.push(Arc::new(info));
            continue;
        }
        let b = desc.block(&g.blocks[0]).expect("a block of the description");
        let fmu = block_fmu(&b.kind).expect("a group of one block without a block FMU is a sub-assembly");
        let info = model(models, fmu.model)?;
        let kind = kinds::kind(&b.kind).ok_or_else(|| format!("block type '{}' is not in the catalog", b.kind))?;
        let mut values = block_values(desc, &interface, b, info, fmu.assembly_only)?;
        let unit_of = |name: &str| var_unit(info, name);
        // Its signals: constants become the start values of the FMU's inputs; the control
        // block's commands come from the Control FMU.
        for s in kind.signals {
            let Some(&(_, input)) = fmu.signals.iter().find(|(n, _)| *n == s.name) else {
                return Err(format!("block type '{}': signal '{}' has no FMU input", b.kind, s.name).into());
            };
            let entry = b.entries.iter().find(|(k, _, _)| k == s.name);
            let constant = if partition::driven_by_control(desc, b, s.name, s.command) {
                match (partition::control_output(s.command), input) {
                    (Some(out), Some(input)) => {
                        commands.push((out, b.name.clone(), input.to_string()));
                        None
                    }
                    (Some(_), None) => None,
                    // The commands the control block does not give, as under it in the assembly.
                    (None, _) => Some(0.0),
                }
            } else {
                match entry {
                    None => Some(s.default),
                    Some((_, toml::Value::Float(x), _)) => Some(*x),
                    Some((_, toml::Value::Integer(i), _)) => Some(*i as f64),
                    Some((_, toml::Value::String(x), _)) if x == "input" => None,
                    Some((_, _, span)) => {
                        return Err(desc.error_at(
                            span.clone(),
                            &format!(
                                "block '{}': signal '{}' is not a constant; the SSP export takes constant signals \
                                 (the FMU input's start value), \"input\" (left for the user to connect) and \
                                 \"control\" (the Control FMU's command)",
                                b.name, s.name
                            ),
                        ))
                    }
                }
            };
            if let (None, Some((_, _, span)), Some(x)) = (input, entry, constant) {
                if x != s.default {
                    return Err(desc.error_at(
                        span.clone(),
                        &format!(
                            "block '{}': signal '{}' = {x} has no input on the {} FMU, which runs as at {}",
                            b.name, s.name, fmu.model, s.default
                        ),
                    ));
                }
            }
            let (Some(input), Some(x)) = (input, constant) else { continue };
            let var = info
                .variables
                .iter()
                .find(|v| v.name == input && v.causality == Causality::Input)
                .ok_or_else(|| format!("the {} FMU has no input '{input}'", fmu.model))?;
            values.push((
                input.to_string(),
                match var.kind {
                    VarKind::Integer { .. } => Value::Integer(x.round() as i32),
                    _ => Value::Real { value: x, unit: unit_of(input) },
                },
            ));
        }
        if b.kind == "shaft" {
            // The torque at the start is held over a first step of the SSP's step.
            values.push(("h_start".to_string(), Value::Real { value: step, unit: Some("s".to_string()) }));
            // A shaft cut next to a sub-assembly that solves shafts inside: the coupling's own
            // modes damped (docs/design.md, "Sub-assemblies and partitions").
            if next_to_inner_compliance(desc, &groups, &b.name) {
                let c = interface.params.iter().find(|p| p.name == format!("{}.c", b.name)).map_or(0.0, |p| p.value);
                let unit = Some("N.m.s/rad".to_string());
                values.push(("k_hf".to_string(), Value::Real { value: CUT_DAMPING * c * step, unit }));
            }
        }
        components.push(Component { name: b.name.clone(), model: fmu.model.to_string(), values });
    }

    // Connections: inside a sub-assembly they are its own; every other joins a shaft end and a
    // mass flange, of a block FMU or of a sub-assembly (at its external torque of that end).
    let mut flange_taken: BTreeMap<(String, String), usize> = BTreeMap::new();
    let mut end_taken: BTreeMap<(String, String), usize> = BTreeMap::new();
    for c in &desc.connections {
        let line = line_of(&desc.text, c.span.start);
        let side = |name: &str| -> Result<(String, String, String), powertrain::Error> {
            let (b, p) = name.split_once('.').ok_or_else(|| desc.error_at(c.span.clone(), "not block.port"))?;
            let kind = desc.block(b).map(|x| x.kind.clone()).unwrap_or_default();
            Ok((b.to_string(), p.to_string(), kind))
        };
        let (a, b) = (side(&c.a)?, side(&c.b)?);
        let (ga, gb) = (partition::group_of(&groups, &a.0), partition::group_of(&groups, &b.0));
        if ga.is_some() && ga == gb && ga.is_some_and(|g| g.assembly) {
            continue;
        }
        let (end, mass) = match (a.2 == "shaft", b.2 == "shaft") {
            (true, false) => (a, b),
            (false, true) => (b, a),
            (true, true) => {
                return Err(desc.error_at(
                    c.span.clone(),
                    &format!("connection {} – {}: joins two shaft ends; a shaft end meets a mass flange", c.a, c.b),
                ))
            }
            (false, false) => unreachable!("blocks joined without a shaft are one sub-assembly"),
        };
        let &(_, angle_in, speed_in, sign) = SHAFT_ENDS
            .iter()
            .find(|(p, ..)| *p == end.1)
            .ok_or_else(|| desc.error_at(c.span.clone(), &format!("shaft '{}' has no end '{}'", end.0, end.1)))?;
        if let Some(taken) = end_taken.insert((end.0.clone(), end.1.clone()), line) {
            return Err(desc.error_at(
                c.span.clone(),
                &format!("shaft end {}.{} is connected a second time (first on line {taken})", end.0, end.1),
            ));
        }
        let g = partition::group_of(&groups, &mass.0).expect("every block but the control block is in a component");
        let (component, speed, angle, torque, factor) = if g.assembly {
            let cut = format!("{}_{}", end.0, end.1);
            (g.name.clone(), format!("{cut}.w"), format!("{cut}.phi"), format!("{cut}.torque"), sign)
        } else {
            let fmu = block_fmu(&mass.2).expect("a block FMU");
            let fl = fmu.flanges.iter().find(|f| f.port == mass.1).ok_or_else(|| {
                desc.error_at(c.span.clone(), &format!("block '{}': port '{}' is not a mass flange", mass.0, mass.1))
            })?;
            if let Some(first) = flange_taken.insert((mass.0.clone(), mass.1.clone()), line) {
                return Err(desc.error_at(
                    c.span.clone(),
                    &format!(
                        "flange {}.{} is connected a second time (first on line {first}); its FMU takes one torque \
                         per flange: join the shafts through an inertia",
                        mass.0, mass.1
                    ),
                ));
            }
            let factor = if fl.drives { sign } else { -sign };
            (mass.0.clone(), fl.speed.to_string(), fl.angle.to_string(), fl.torque.to_string(), factor)
        };
        links.push(Link { from: (component.clone(), speed), to: (end.0.clone(), speed_in.to_string()), factor: 1.0 });
        links.push(Link { from: (component.clone(), angle), to: (end.0.clone(), angle_in.to_string()), factor: 1.0 });
        links.push(Link { from: (end.0.clone(), "T".to_string()), to: (component, torque), factor });
    }

    if let Some(control) = control {
        let (component, control_links) = control_component(desc, &interface, control, &groups, models)?;
        components.push(component);
        links.extend(control_links);
        for (out, comp, input) in commands {
            links.push(Link { from: (CONTROL.to_string(), out.to_string()), to: (comp, input), factor: 1.0 });
        }
    }

    // Shafts inside a sub-assembly are solved there, not exchanged.
    check_step(desc, &interface, step, |shaft| partition::group_of(&groups, shaft).is_some_and(|g| g.assembly))?;
    let mut warnings = Vec::new();
    for g in groups.iter().filter(|g| g.assembly) {
        let shafts = partition::inner_shafts(desc, g);
        if !shafts.is_empty() && !partition::cuts(desc, g).is_empty() {
            warnings.push(format!(
                "sub-assembly '{}' holds shafts ({}) and is cut through shafts outside it: a compliance solved \
                 inside an FMU next to a cut is outside the coupling's stability analysis; the shafts cut next to \
                 it damp the coupling's own modes (k_hf = {}·c·h), which keeps the 6x6's partition (engine, clutch \
                 and gearbox | axles | body) stable at 0.25 ms through its whole run: check yours at its step \
                 (docs/design.md, \"Sub-assemblies and partitions\")",
                g.name,
                shafts.join(", "),
                CUT_DAMPING
            ));
        }
    }
    let plan = Plan {
        name: desc.name.clone(),
        description: desc.description.clone(),
        components,
        links,
        start_time: desc.experiment.start_time,
        stop_time: desc.experiment.stop_time,
        step,
        warnings,
    };
    Ok((plan, assemblies))
}

/// The damping of the coupling's own modes of a shaft cut next to a sub-assembly that holds
/// shafts, in units of c·h (the coupling's torque per unit speed difference over a step).
pub const CUT_DAMPING: f64 = 0.5;

/// Whether shaft `shaft` meets a sub-assembly that holds shafts of its own.
fn next_to_inner_compliance(desc: &Description, groups: &[partition::Group], shaft: &str) -> bool {
    groups.iter().filter(|g| g.assembly).any(|g| {
        !partition::inner_shafts(desc, g).is_empty() && partition::cuts(desc, g).iter().any(|c| c.shaft == shaft)
    })
}

/// The name of the Control FMU's component.
pub const CONTROL: &str = "control";

/// The Control FMU of the control block `control`, and its measurements: the engine's and
/// the vehicle's speed, the clutch's slip and torque, the wheels' brake torque (as the
/// control block measures them in the assembly).
fn control_component(
    desc: &Description,
    interface: &Interface,
    control: &BlockDesc,
    groups: &[partition::Group],
    models: &[Arc<ModelInfo>],
) -> Result<(Component, Vec<Link>), powertrain::Error> {
    let info = model(models, "Control")?;
    let values = block_values(desc, interface, control, info, &[])?;
    let block = |kind: &str| {
        desc.blocks.iter().find(|b| b.kind == kind).ok_or_else(|| {
            desc.error_at(
                control.span.clone(),
                &format!(
                    "block '{}': the control block measures a block of type '{kind}' (the description has none)",
                    control.name
                ),
            )
        })
    };
    // (block type, its output in an assembly, its output as a block FMU, the Control input)
    let measured = [
        ("engine", "speed", Some("w"), "w_engine"),
        ("vehicle", "speed", None, "v_vehicle"),
        ("clutch", "slip", Some("slip"), "clutch_slip"),
        ("clutch", "torque", Some("T_c"), "clutch_torque"),
        ("vehicle", "brake_torque", None, "brake_torque"),
    ];
    let mut links = Vec::new();
    for (kind, output, block_output, input) in measured {
        let b = block(kind)?;
        let g = partition::group_of(groups, &b.name).expect("every block but the control is in a component");
        let from = match (g.assembly, block_output) {
            (true, _) => format!("{}.{output}", b.name),
            (false, Some(o)) => o.to_string(),
            (false, None) => unreachable!("the vehicle body is a sub-assembly"),
        };
        links.push(Link { from: (g.name.clone(), from), to: (CONTROL.to_string(), input.to_string()), factor: 1.0 });
    }
    Ok((Component { name: CONTROL.to_string(), model: info.model_name.clone(), values }, links))
}

/// The SSP's communication step: the description's `[ssp] step_size` (refused at its line
/// unless positive and finite), else `default`.
pub fn ssp_step(desc: &Description, default: f64) -> Result<f64, powertrain::Error> {
    given_step(desc, &desc.ssp.step_size, "step_size", default)
}

/// A step of the `[ssp]` section, `key` (refused at its line unless positive and finite), else
/// `default`.
pub fn given_step(
    desc: &Description,
    step: &Option<toml::Spanned<f64>>,
    key: &str,
    default: f64,
) -> Result<f64, powertrain::Error> {
    match step {
        Some(h) if !(h.get_ref().is_finite() && *h.get_ref() > 0.0) => {
            Err(desc.error_at(h.span(), &format!("[ssp] {key} = {} s must be positive", h.get_ref())))
        }
        Some(h) => Ok(*h.get_ref()),
        None => Ok(default),
    }
}

/// The parameter values of block `b` of `desc` (given or default) bound to the parameters of its
/// FMU `info`, by name, leaving out `assembly_only` (checks of the whole vehicle, which the
/// block's FMU does not have).
pub fn block_values(
    desc: &Description,
    interface: &Interface,
    b: &BlockDesc,
    info: &ModelInfo,
    assembly_only: &[&str],
) -> Result<Vec<(String, Value)>, powertrain::Error> {
    let mut values = Vec::new();
    let prefix = format!("{}.", b.name);
    for p in interface.params.iter().filter(|p| p.name.starts_with(&prefix)) {
        let name = &p.name[prefix.len()..];
        if assembly_only.contains(&name) {
            continue;
        }
        let var = info.variables.iter().find(|v| v.name == name && v.causality == Causality::Parameter);
        if var.is_none() {
            return Err(desc.error_at(
                b.span.clone(),
                &format!("block '{}': parameter '{name}' is not a parameter of the {} FMU", b.name, info.model_name),
            ));
        }
        let value = if p.spec.integer {
            Value::Integer(p.value as i32)
        } else {
            Value::Real { value: p.value, unit: var_unit(info, name) }
        };
        values.push((name.to_string(), value));
    }
    Ok(values)
}

/// The step against the stability of every mass the shafts meet. For one shaft between two
/// inertias the condition is h·k/J + 2.15·h²·c/J < 1 with J the reduced inertia. For a network
/// of masses and shafts the highest mode ω² of J⁻¹·K is that of the symmetric J^(-1/2)·K·J^(-1/2),
/// which Gershgorin's theorem bounds by the largest row sum over the bodies i:
/// Σ_shafts c·(1/J_i + 1/√(J_i·J_j)), j the body at the shaft's other end; the damping likewise.
/// So each body is checked with h·k_i + 2.15·h²·c_i < 1 for these sums: for two equal inertias on
/// one shaft the sum is c/J_reduced, the exact condition; for unequal ones it is a little above
/// c/J_reduced, and for chains a bound (inertias joined rigidly inside a block, a gear pair, are
/// constraints, which do not raise the highest frequency).
fn check_step(
    desc: &Description,
    interface: &Interface,
    step: f64,
    inside: impl Fn(&str) -> bool,
) -> Result<(), powertrain::Error> {
    let value =
        |block: &str, p: &str| interface.params.iter().find(|d| d.name == format!("{block}.{p}")).map(|d| d.value);
    // The mass body at a port: (block, body index, inertia).
    let body_at = |port: &str| -> Option<(String, usize, f64)> {
        let (mb, mp) = port.split_once('.')?;
        let spec = kinds::kind(&desc.block(mb)?.kind)?;
        let PortKind::Mass(i) = spec.ports.iter().find(|p| p.name == mp)?.kind else { return None };
        Some((mb.to_string(), i, value(mb, spec.inertias.get(i)?)?))
    };
    // Every shaft's two end bodies.
    let mut ends: BTreeMap<String, Vec<(String, usize, f64)>> = BTreeMap::new();
    for c in &desc.connections {
        for (here, there) in [(&c.a, &c.b), (&c.b, &c.a)] {
            let Some((sb, _)) = here.split_once('.') else { continue };
            if !partition::is_shaft(desc, sb) || inside(sb) {
                continue;
            }
            if let Some(body) = body_at(there) {
                ends.entry(sb.to_string()).or_default().push(body);
            }
        }
    }
    /// A mass body the shafts meet: its inertia, the row sums of stiffness and damping, the shafts.
    type Body = (f64, f64, f64, Vec<String>);
    let mut bodies: BTreeMap<(String, usize), Body> = BTreeMap::new();
    for (shaft, at) in &ends {
        let (c, k) = (value(shaft, "c").unwrap_or(0.0), value(shaft, "k").unwrap_or(0.0));
        for (n, (block, i, j)) in at.iter().enumerate() {
            // The other end's inertia (every shaft end meets a mass; were one missing, the
            // equal-inertia bound).
            let other = at.iter().enumerate().find(|(m, _)| *m != n).map_or(*j, |(_, o)| o.2);
            let row = 1.0 / j + 1.0 / (j * other).sqrt();
            let entry = bodies.entry((block.clone(), *i)).or_insert((*j, 0.0, 0.0, Vec::new()));
            entry.1 += c * row;
            entry.2 += k * row;
            entry.3.push(shaft.clone());
        }
    }
    // The body with the shortest stable step, so that the message gives the step that works.
    let tightest = bodies
        .iter()
        .map(|(key, body)| (shaft_step_limit(body.1, body.2, 1.0), key, body))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    if let Some((limit, (block, _), (j, c_row, k_row, shafts))) = tightest {
        if step >= limit {
            let b = desc.block(block).expect("a block of the description");
            return Err(desc.error_at(
                b.span.clone(),
                &format!(
                    "block '{block}': the co-simulation step of {} s is too long for the shafts that meet its \
                     inertia of {} kg.m2 ({}): the masses and shafts are stable for h·Σk·r + 2.15·h²·Σc·r < 1, \
                     r = 1/J + 1/√(J·J_other) (Σc·r = {} 1/s², Σk·r = {} 1/s), i.e. a step below {} s; give \
                     [ssp] step_size (docs/design.md, \"Co-simulation of block FMUs\")",
                    fmi2::xml::real(step),
                    short(*j),
                    shafts.join(", "),
                    short(*c_row),
                    short(*k_row),
                    short(limit)
                ),
            ));
        }
    }
    Ok(())
}

/// `x` with 3 significant digits, for a message.
fn short(x: f64) -> String {
    format!("{x:.3e}").parse::<f64>().map_or_else(|_| x.to_string(), fmi2::xml::real)
}

/// An XML attribute value, escaped (line breaks as character references, which a reader keeps).
fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' => out.push_str("&#9;"),
            c => out.push(c),
        }
    }
    out
}

/// The `<Units>` element (namespace prefix `ns`) defining `names` from the units of `models`.
fn units_element(out: &mut String, indent: &str, ns: &str, names: &[String], models: &[Arc<ModelInfo>]) {
    if names.is_empty() {
        return;
    }
    let _ = writeln!(out, "{indent}<{ns}:Units>");
    for name in names {
        let unit = models.iter().flat_map(|m| m.units.iter()).find(|u| &u.name == name);
        let _ = write!(out, "{indent}  <ssc:Unit name=\"{}\">\n{indent}    <ssc:BaseUnit", esc(name));
        if let Some(u) = unit {
            let b = &u.base;
            for (attr, e) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("mol", b.mol),
                ("cd", b.cd),
                ("rad", b.rad),
            ] {
                if e != 0 {
                    let _ = write!(out, " {attr}=\"{e}\"");
                }
            }
            if b.factor != 1.0 {
                let _ = write!(out, " factor=\"{}\"", fmi2::xml::real(b.factor));
            }
            if b.offset != 0.0 {
                let _ = write!(out, " offset=\"{}\"", fmi2::xml::real(b.offset));
            }
        }
        let _ = writeln!(out, "/>\n{indent}  </ssc:Unit>");
    }
    let _ = writeln!(out, "{indent}</{ns}:Units>");
}

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// The path of a component's parameter set inside the archive.
pub fn ssv_path(component: &str) -> String {
    format!("resources/{component}.ssv")
}

/// The unit of variable `name` of `info` (Reals only).
fn var_unit(info: &ModelInfo, name: &str) -> Option<String> {
    info.variables.iter().find(|v| v.name == name).and_then(|v| match &v.kind {
        VarKind::Real { unit, .. } => unit.clone(),
        _ => None,
    })
}

/// `SystemStructure.ssd` of `plan`, dated `generated_at` (seconds since 1970-01-01T00:00:00Z).
pub fn ssd(plan: &Plan, models: &[Arc<ModelInfo>], generated_at: i64) -> Result<String, String> {
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        out,
        "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" xmlns:osp=\"{NS_OSP}\" \
         version=\"1.0\" name=\"{}\" description=\"{}\" generationTool=\"{}\" generationDateAndTime=\"{}\">",
        esc(&plan.name),
        esc(&plan.description),
        esc(concat!("powertrain-fmu fmu-build ", env!("CARGO_PKG_VERSION"))),
        fmi2::xml::utc_date_time(generated_at)
    );
    let _ = writeln!(out, "  <ssd:System name=\"{}\">", esc(&plan.name));
    let _ = writeln!(out, "    <ssd:Elements>");
    let mut units: Vec<String> = Vec::new();
    for c in &plan.components {
        let info = model(models, &c.model)?;
        let _ = writeln!(
            out,
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}.fmu\" \
             implementation=\"CoSimulation\">",
            esc(&c.name),
            esc(&c.model)
        );
        // The connectors the connections name, in the FMU's variable order.
        let used: Vec<&str> = plan
            .links
            .iter()
            .flat_map(|l| [(&l.from, Causality::Output), (&l.to, Causality::Input)])
            .filter(|((comp, _), _)| comp == &c.name)
            .map(|((_, var), _)| var.as_str())
            .collect();
        let connectors: Vec<_> = info.variables.iter().filter(|v| used.contains(&v.name.as_str())).collect();
        if !connectors.is_empty() {
            let _ = writeln!(out, "        <ssd:Connectors>");
            for v in connectors {
                let kind = match v.causality {
                    Causality::Input => "input",
                    Causality::Output => "output",
                    _ => return Err(format!("{}.{} is neither an input nor an output", c.name, v.name)),
                };
                let ty = match &v.kind {
                    VarKind::Real { unit: Some(u), .. } => {
                        if !units.contains(u) {
                            units.push(u.clone());
                        }
                        format!("<ssc:Real unit=\"{}\"/>", esc(u))
                    }
                    VarKind::Real { unit: None, .. } => "<ssc:Real/>".to_string(),
                    VarKind::Integer { .. } => "<ssc:Integer/>".to_string(),
                    VarKind::Boolean { .. } => "<ssc:Boolean/>".to_string(),
                    VarKind::String { .. } => "<ssc:String/>".to_string(),
                };
                let _ = writeln!(
                    out,
                    "          <ssd:Connector name=\"{}\" kind=\"{kind}\">{ty}</ssd:Connector>",
                    esc(&v.name)
                );
            }
            let _ = writeln!(out, "        </ssd:Connectors>");
        }
        if !c.values.is_empty() {
            let _ = writeln!(
                out,
                "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" \
                 source=\"{}\"/>\n        </ssd:ParameterBindings>",
                esc(&ssv_path(&c.name))
            );
        }
        let _ = writeln!(out, "      </ssd:Component>");
    }
    let _ = writeln!(out, "    </ssd:Elements>");
    if !plan.links.is_empty() {
        let _ = writeln!(out, "    <ssd:Connections>");
        for l in &plan.links {
            let head = format!(
                "<ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"",
                esc(&l.from.0),
                esc(&l.from.1),
                esc(&l.to.0),
                esc(&l.to.1)
            );
            if l.factor == 1.0 {
                let _ = writeln!(out, "      {head}/>");
            } else {
                let _ = writeln!(
                    out,
                    "      {head}>\n        <ssc:LinearTransformation factor=\"{}\"/>\n      </ssd:Connection>",
                    fmi2::xml::real(l.factor)
                );
            }
        }
        let _ = writeln!(out, "    </ssd:Connections>");
    }
    let _ = writeln!(out, "  </ssd:System>");
    units_element(&mut out, "  ", "ssd", &units, models);
    // libcosim's fixed-step algorithm: no worker threads (numWorkerThreads = 0 steps the
    // components in the master's thread). A block FMU's step takes microseconds, less than
    // handing it to a worker thread and back: with libcosim's default pool the 6x6 ran 3.5x
    // slower on 2 cores, with the same results.
    let _ = writeln!(
        out,
        "  <ssd:DefaultExperiment startTime=\"{}\" stopTime=\"{}\">\n    <ssd:Annotations>\n      \
         <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          \
         <osp:FixedStepAlgorithm baseStepSize=\"{}\" numWorkerThreads=\"0\"/>\n        </osp:Algorithm>\n      </ssc:Annotation>\n    \
         </ssd:Annotations>\n  </ssd:DefaultExperiment>",
        fmi2::xml::real(plan.start_time),
        fmi2::xml::real(plan.stop_time),
        fmi2::xml::real(plan.step)
    );
    let _ = writeln!(out, "</ssd:SystemStructureDescription>");
    Ok(out)
}

/// The SSV parameter set of `component`.
pub fn ssv(component: &Component, models: &[Arc<ModelInfo>]) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        out,
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" xmlns:ssc=\"{NS_SSC}\" version=\"1.0\" name=\"{}\">",
        esc(&component.name)
    );
    let _ = writeln!(out, "  <ssv:Parameters>");
    let mut units: Vec<String> = Vec::new();
    for (name, value) in &component.values {
        let v = match value {
            Value::Real { value, unit: Some(u) } => {
                if !units.contains(u) {
                    units.push(u.clone());
                }
                format!("<ssv:Real value=\"{}\" unit=\"{}\"/>", fmi2::xml::real(*value), esc(u))
            }
            Value::Real { value, unit: None } => format!("<ssv:Real value=\"{}\"/>", fmi2::xml::real(*value)),
            Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
            Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        };
        let _ = writeln!(out, "    <ssv:Parameter name=\"{}\">{v}</ssv:Parameter>", esc(name));
    }
    let _ = writeln!(out, "  </ssv:Parameters>");
    units_element(&mut out, "  ", "ssv", &units, models);
    let _ = writeln!(out, "</ssv:ParameterSet>");
    out
}

/// Every entry of the SSP archive of `plan`: the SSD, the FMUs (`fmus`: model name → archive
/// bytes, one for each of [`Plan::models`]) and the parameter sets.
pub fn entries(
    plan: &Plan,
    models: &[Arc<ModelInfo>],
    fmus: &[(String, Vec<u8>)],
    generated_at: i64,
) -> Result<Vec<crate::package::Entry>, String> {
    use crate::package::Entry;
    let mut out = vec![Entry {
        path: "SystemStructure.ssd".to_string(),
        contents: ssd(plan, models, generated_at)?.into_bytes(),
        mode: 0o644,
    }];
    for m in plan.models() {
        let (_, bytes) =
            fmus.iter().find(|(name, _)| name == m).ok_or_else(|| format!("no FMU of model '{m}' to package"))?;
        out.push(Entry { path: format!("resources/{m}.fmu"), contents: bytes.clone(), mode: 0o644 });
    }
    for c in plan.components.iter().filter(|c| !c.values.is_empty()) {
        out.push(Entry { path: ssv_path(&c.name), contents: ssv(c, models).into_bytes(), mode: 0o644 });
    }
    Ok(out)
}

/// The variables a plan names (components' values and connections' ends) that the FMUs do not
/// have with the causality the plan needs; empty when the plan is whole.
pub fn check(plan: &Plan, models: &[Arc<ModelInfo>]) -> Vec<String> {
    let mut problems = Vec::new();
    let find = |comp: &str, var: &str| -> Option<Causality> {
        let c = plan.components.iter().find(|c| c.name == comp)?;
        let info = model(models, &c.model).ok()?;
        info.variables.iter().find(|v| v.name == var).map(|v| v.causality)
    };
    for l in &plan.links {
        if find(&l.from.0, &l.from.1) != Some(Causality::Output) {
            problems.push(format!("{}.{} is not an output", l.from.0, l.from.1));
        }
        if find(&l.to.0, &l.to.1) != Some(Causality::Input) {
            problems.push(format!("{}.{} is not an input", l.to.0, l.to.1));
        }
    }
    for c in &plan.components {
        for (name, _) in &c.values {
            if !matches!(find(&c.name, name), Some(Causality::Parameter | Causality::Input)) {
                problems.push(format!("{}.{name} is neither a parameter nor an input", c.name));
            }
        }
        if let Ok(info) = model(models, &c.model) {
            for (name, value) in &c.values {
                if let Value::Real { unit: Some(u), .. } = value {
                    if var_unit(info, name).as_deref() != Some(u) {
                        problems.push(format!("{}.{name}: unit {u} is not the FMU's", c.name));
                    }
                }
            }
        }
    }
    problems
}
