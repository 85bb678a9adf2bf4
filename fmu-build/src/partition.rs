//! The components of a description's SSP: which blocks share one FMU.
//!
//! Block FMUs exchange torques, speeds and angles once per communication step, which is stable
//! only through a compliance (docs/design.md, "Co-simulation of block FMUs"). So the blocks that
//! the assembly joins without one become one *sub-assembly* FMU, built by the assembly solver
//! from a description of their own:
//!
//! - blocks joined flange to flange (one rigid body in the assembly: the engine and the clutch's
//!   input side), and an external torque with the flange it drives;
//! - the vehicle body with its wheels: the tire forces act between each wheel and the body
//!   through the road contact, which holds the truck at rest by static friction (the tire
//!   statics, docs/design.md "Standstill"), a constraint no fixed-step exchange of forces keeps;
//! - the partitions the description gives (`[ssp] partitions = { name = [blocks] }`), each with
//!   the blocks joined rigidly to its own.
//!
//! Every other block is a component of its own: its block FMU. A shaft outside the partitions is
//! its own component; a partition is cut from the rest only through such shafts. The control
//! block is the Control FMU, which drives the commands of every component.
//!
//! A sub-assembly takes the torque of each shaft it is cut through as an external torque block
//! named `<shaft>_<end>` (FMU input `<shaft>_<end>.torque`) on the flange the shaft meets, and
//! gives that flange's speed and angle (`<shaft>_<end>.w`, `.phi`) to the shaft.

use powertrain::assembly::desc::{BlockDesc, Description};
use powertrain::assembly::kinds::{self, Command};

/// One component of the SSP: a block FMU or a sub-assembly.
#[derive(Clone, Debug, PartialEq)]
pub struct Group {
    /// The component's name: the block's, the partition's, the vehicle body's for the body
    /// with its wheels, or the names of the rigidly joined blocks joined by `_`.
    pub name: String,
    /// Its blocks, in the order of the description.
    pub blocks: Vec<String>,
    /// Whether it is a sub-assembly FMU (built from a description of its blocks) rather than
    /// the block FMU of its one block.
    pub assembly: bool,
}

impl Group {
    /// Whether the port `block.port` is a port of one of the group's blocks.
    pub fn holds_port(&self, port: &str) -> bool {
        port.split_once('.').is_some_and(|(block, _)| self.blocks.iter().any(|b| b == block))
    }
}

/// A flange of a sub-assembly where a shaft outside it meets it.
#[derive(Clone, Debug, PartialEq)]
pub struct Cut {
    /// The external torque block standing for the shaft: `<shaft>_<end>`.
    pub name: String,
    pub shaft: String,
    /// The shaft's end: `a` or `b`.
    pub end: String,
    /// The flange, `block.port`.
    pub flange: String,
}

/// The control command an SSP's Control FMU gives for a signal's command, if it gives one:
/// the control block drives the throttle, the clutch, the gear and the brakes.
pub fn control_output(command: Command) -> Option<&'static str> {
    match command {
        Command::Throttle => Some("throttle"),
        Command::Clutch => Some("clutch"),
        Command::Gear => Some("gear"),
        Command::Brake => Some("brake"),
        _ => None,
    }
}

/// Whether a signal of block `b` is driven by the control block: given as `"control"`, or not
/// given while the description has a control block and the signal has a command.
pub fn driven_by_control(desc: &Description, b: &BlockDesc, name: &str, command: Command) -> bool {
    let has_control = desc.blocks.iter().any(|b| b.kind == "control");
    match b.entries.iter().find(|(k, _, _)| k == name) {
        Some((_, toml::Value::String(s), _)) => s == "control",
        Some(_) => false,
        None => has_control && command != Command::None,
    }
}

struct Sets(Vec<usize>);

impl Sets {
    fn find(&mut self, i: usize) -> usize {
        let mut r = i;
        while self.0[r] != r {
            r = self.0[r];
        }
        self.0[i] = r;
        r
    }
    fn join(&mut self, a: usize, b: usize) {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra != rb {
            self.0[ra.max(rb)] = ra.min(rb);
        }
    }
}

/// The component of `groups` that holds `block`.
pub fn group_of<'a>(groups: &'a [Group], block: &str) -> Option<&'a Group> {
    groups.iter().find(|g| g.blocks.iter().any(|b| b == block))
}

/// Whether `block` is a shaft of `desc`.
pub fn is_shaft(desc: &Description, block: &str) -> bool {
    desc.block(block).is_some_and(|b| b.kind == "shaft")
}

/// The shafts `group` solves inside (a sub-assembly's own compliances).
pub fn inner_shafts<'a>(desc: &Description, group: &'a Group) -> Vec<&'a str> {
    group.blocks.iter().filter(|b| is_shaft(desc, b)).map(|b| b.as_str()).collect()
}

/// The components of `desc` but its control block, in the order of their first block in the
/// description. `has_block_fmu` tells which block types have a block FMU.
pub fn groups(desc: &Description, has_block_fmu: impl Fn(&str) -> bool) -> Result<Vec<Group>, powertrain::Error> {
    let index = |name: &str| desc.blocks.iter().position(|b| b.name == name);
    let block_of = |port: &str| port.split_once('.').map_or(port, |(b, _)| b).to_string();
    let mut sets = Sets((0..desc.blocks.len()).collect());
    // Rigid joints: every connection without a shaft end.
    for c in &desc.connections {
        let (a, b) = (block_of(&c.a), block_of(&c.b));
        if !is_shaft(desc, &a) && !is_shaft(desc, &b) {
            if let (Some(i), Some(j)) = (index(&a), index(&b)) {
                sets.join(i, j);
            }
        }
    }
    // The vehicle body and its wheels.
    let road: Vec<usize> = desc
        .blocks
        .iter()
        .enumerate()
        .filter(|(_, b)| b.kind == "vehicle" || b.kind == "wheel")
        .map(|(i, _)| i)
        .collect();
    for w in road.windows(2) {
        sets.join(w[0], w[1]);
    }
    // The given partitions: each takes the rigid groups of its blocks.
    let mut partition_of: Vec<Option<usize>> = vec![None; desc.blocks.len()];
    let partitions: Vec<_> = desc.ssp.partitions.iter().collect();
    for (p, (name, members)) in partitions.iter().enumerate() {
        if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') || name.is_empty() {
            return Err(desc.error_at(members.span(), &format!("partition '{name}': use letters, digits and '_' only")));
        }
        if members.get_ref().is_empty() {
            return Err(desc.error_at(members.span(), &format!("partition '{name}' has no blocks")));
        }
        for m in members.get_ref() {
            let Some(i) = index(m.get_ref()) else {
                return Err(desc.error_at(m.span(), &format!("partition '{name}': no block '{}'", m.get_ref())));
            };
            if desc.blocks[i].kind == "control" {
                return Err(desc.error_at(
                    m.span(),
                    &format!(
                        "partition '{name}': the control block '{}' is the SSP's Control FMU, in no partition",
                        m.get_ref()
                    ),
                ));
            }
            let root = sets.find(i);
            for (j, other) in partition_of.iter().enumerate() {
                let Some(q) = other.filter(|&q| q != p && sets.find(j) == root) else { continue };
                let message = if j == i {
                    format!("partition '{name}': block '{}' is already in partition '{}'", m.get_ref(), partitions[q].0)
                } else {
                    format!(
                        "partition '{name}': block '{}' is joined without a shaft to block '{}' of partition '{}'; \
                         a partition is cut from the rest only through shafts",
                        m.get_ref(),
                        desc.blocks[j].name,
                        partitions[q].0
                    )
                };
                return Err(desc.error_at(m.span(), &message));
            }
            partition_of[i] = Some(p);
        }
        let first = index(members.get_ref()[0].get_ref()).expect("checked above");
        for m in members.get_ref() {
            sets.join(first, index(m.get_ref()).expect("checked above"));
        }
    }
    // A shaft in a partition: both its ends inside.
    for c in &desc.connections {
        for (here, there) in [(&c.a, &c.b), (&c.b, &c.a)] {
            let (s, m) = (block_of(here), block_of(there));
            let (Some(i), Some(j)) = (index(&s), index(&m)) else { continue };
            if is_shaft(desc, &s) && !is_shaft(desc, &m) && partition_of[i].is_some() && sets.find(i) != sets.find(j) {
                return Err(desc.error_at(
                    c.span.clone(),
                    &format!(
                        "connection {} – {}: partition '{}' holds shaft '{s}' but not block '{m}' at its end; a \
                         partition is cut from the rest only through shafts outside it",
                        c.a,
                        c.b,
                        partitions[partition_of[i].expect("checked")].0
                    ),
                ));
            }
        }
    }
    // The components, in the order of their first blocks.
    let mut out: Vec<(usize, Group)> = Vec::new();
    for (i, b) in desc.blocks.iter().enumerate() {
        if b.kind == "control" {
            continue;
        }
        let root = sets.find(i);
        if let Some((_, g)) = out.iter_mut().find(|(r, _)| *r == root) {
            g.blocks.push(b.name.clone());
        } else {
            out.push((root, Group { name: String::new(), blocks: vec![b.name.clone()], assembly: false }));
        }
    }
    let mut groups: Vec<Group> = Vec::new();
    for (_, mut g) in out {
        let members: Vec<usize> = g.blocks.iter().map(|n| index(n).expect("a block")).collect();
        let given = members.iter().find_map(|&i| partition_of[i]);
        let vehicle = members.iter().find(|&&i| desc.blocks[i].kind == "vehicle");
        g.assembly = given.is_some() || g.blocks.len() > 1 || !has_block_fmu(&desc.blocks[members[0]].kind);
        g.name = match (given, vehicle) {
            (Some(p), _) => partitions[p].0.clone(),
            (None, Some(&v)) => desc.blocks[v].name.clone(),
            (None, None) => g.blocks.join("_"),
        };
        if let Some(clash) = groups.iter().find(|o| o.name == g.name) {
            return Err(powertrain::Error::in_file(
                &desc.file,
                format!(
                    "the SSP would have two components named '{}' ({} and {})",
                    g.name,
                    clash.blocks.join(", "),
                    g.blocks.join(", ")
                ),
            ));
        }
        if g.assembly && !g.blocks.contains(&g.name) && desc.block(&g.name).is_some() {
            return Err(powertrain::Error::in_file(
                &desc.file,
                format!(
                    "the sub-assembly of blocks {} would be named '{}', the name of another block: rename that \
                     block or give the blocks a partition",
                    g.blocks.join(", "),
                    g.name
                ),
            ));
        }
        groups.push(g);
    }
    Ok(groups)
}

/// The shafts outside `group` that meet its flanges.
pub fn cuts(desc: &Description, group: &Group) -> Vec<Cut> {
    let mut out = Vec::new();
    for c in &desc.connections {
        for (here, there) in [(&c.a, &c.b), (&c.b, &c.a)] {
            let Some((s, end)) = here.split_once('.') else { continue };
            if is_shaft(desc, s) && !group.holds_port(here) && group.holds_port(there) {
                out.push(Cut {
                    name: format!("{s}_{end}"),
                    shaft: s.to_string(),
                    end: end.to_string(),
                    flange: there.clone(),
                });
            }
        }
    }
    out
}

/// The description of sub-assembly `group` of `desc` at the SSP's step `step`: its blocks with
/// their parameters, the connections among them, an external torque block at each cut, and
/// its signals the control block drives as FMU inputs (`block.signal`) for the Control FMU (the
/// commands it does not give take the value the assembly gives them under the control block:
/// 0, the slope an input of its own). Its solver steps no longer than the SSP's step.
pub fn description(desc: &Description, group: &Group, step: f64) -> Result<String, powertrain::Error> {
    let raw: toml::Table =
        toml::from_str(&desc.text).map_err(|e| powertrain::Error::in_file(&desc.file, e.to_string()))?;
    let table = |key: &str| raw.get(key).and_then(|v| v.as_table()).cloned().unwrap_or_default();
    let mut out = toml::Table::new();
    out.insert("name".into(), format!("{}_{}", desc.name, group.name).into());
    out.insert(
        "description".into(),
        format!("{}: the sub-assembly {} of its SSP ({})", desc.name, group.name, group.blocks.join(", ")).into(),
    );
    let mut connect: Vec<toml::Value> = desc
        .connections
        .iter()
        .filter(|c| group.holds_port(&c.a) && group.holds_port(&c.b))
        .map(|c| toml::Value::Array(vec![c.a.clone().into(), c.b.clone().into()]))
        .collect();
    let cuts = cuts(desc, group);
    for cut in &cuts {
        connect.push(toml::Value::Array(vec![format!("{}.flange", cut.name).into(), cut.flange.clone().into()]));
    }
    out.insert("connect".into(), toml::Value::Array(connect));
    let mut solver = table("solver");
    if desc.solver.internal_step > step {
        solver.insert("internal_step".into(), step.into());
    }
    out.insert("solver".into(), solver.into());
    let mut experiment = table("experiment");
    experiment.insert("step_size".into(), step.into());
    out.insert("experiment".into(), experiment.into());
    let given = table("blocks");
    let mut blocks = toml::Table::new();
    for name in &group.blocks {
        let b = desc.block(name).expect("a block of the description");
        let mut t = given.get(name).and_then(|v| v.as_table()).cloned().unwrap_or_default();
        let kind = kinds::kind(&b.kind).ok_or_else(|| format!("block type '{}' is not in the catalog", b.kind))?;
        for s in kind.signals {
            if driven_by_control(desc, b, s.name, s.command) {
                let value: toml::Value = match (control_output(s.command), s.command) {
                    (Some(_), _) | (None, Command::Slope) => "input".into(),
                    _ => 0.0.into(),
                };
                t.insert(s.name.into(), value);
            }
        }
        blocks.insert(name.clone(), t.into());
    }
    for cut in &cuts {
        if desc.block(&cut.name).is_some() {
            return Err(powertrain::Error::in_file(
                &desc.file,
                format!(
                    "block '{}' has the name the SSP gives the end {} of shaft '{}' in sub-assembly '{}': rename it",
                    cut.name, cut.end, cut.shaft, group.name
                ),
            ));
        }
        let mut t = toml::Table::new();
        t.insert("type".into(), "torque".into());
        t.insert("torque".into(), "input".into());
        blocks.insert(cut.name.clone(), t.into());
    }
    out.insert("blocks".into(), blocks.into());
    toml::to_string(&out).map_err(|e| powertrain::Error::in_file(&desc.file, e.to_string()))
}
