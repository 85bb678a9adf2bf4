//! The reference of the description format, generated from the block kinds' declarations (the
//! catalog, `crate::CATALOG`) so that it cannot drift from what the parser and the FMUs accept:
//! `docs/description-format.md` is this text (a test checks it).

use super::kinds::{kind_names, PortKind, ValueType};
use crate::params::readable;
use std::fmt::Write;

/// The Markdown reference of the description format.
pub fn markdown() -> String {
    let mut m = String::new();
    m.push_str(
        "<!-- Generated from the block kinds' declarations by powertrain::assembly::reference; \
         do not edit: `WRITE_REFERENCE=1 cargo test -p powertrain --test description_reference` \
         rewrites it. -->\n\
         # The description format\n\n\
         A description is a TOML file that `fmu-build --from FILE` turns into one FMU (the shipped \
         vehicles in `vehicles/` are descriptions too). Its parts:\n\n\
         ```toml\n\
         name = \"my_truck\"              # the model name (letters, digits, '_')\n\
         description = \"...\"            # one line for the modelDescription\n\
         connect = [                     # which ports are joined: [\"block.port\", \"block.port\"]\n  \
         [\"engine.flange\", \"clutch.in\"],\n]\n\n\
         [solver]\n\
         internal_step = 0.004           # s (default 0.001)\n\
         method = \"implicit\"             # \"implicit\" (extrapolated linearly implicit Euler) or \"rk4\"\n\
         order = 2                       # extrapolation order of the implicit method\n\n\
         [experiment]                    # the FMU's default experiment\n\
         start_time = 0.0\n\
         stop_time = 10.0                # s (default 10)\n\
         step_size = 0.02                # communication step, s\n\n\
         [ssp]                           # for `fmu-build --ssp` only (an SSP of block FMUs)\n\
         step_size = 0.00025             # its co-simulation step, s (default: the experiment's)\n\
         partitions = { drive = [\"engine\", \"clutch\"] }  # blocks that share one FMU\n\n\
         [blocks.engine]                 # one table per block: its name\n\
         type = \"engine\"                 # its kind (below)\n\
         J = 3.5                         # parameters by name; the rest keep their defaults\n\
         \"full_load.torque[3]\" = 1750.0  # table entries are quoted names\n\
         throttle = 0.6                  # a signal: a constant, \"input\", \"control\" or a table\n\
         ```\n\n\
         **Ports.** A *mass* port is a flange of a block with inertia; two mass ports joined directly \
         are one rigid body (their inertias add). An *end* is a compliance's or a torque source's \
         end: it must meet a mass port. The connections must form a tree (a loop, or a part \
         connected to nothing of the rest, is refused; parts that hold wheels are joined through \
         the road).\n\n\
         **Signals.** Each signal of a block is one of: a number (constant); `\"input\"` (an FMU \
         input named `block.signal`, or `block.signal_command` where the block has an output of that \
         name, as the gearbox's `gear`; an Integer for the gear and the range); `\"control\"` (the control block's command, or under \
         `external_control` the vehicle's command input; the default when the description has a \
         control block and the signal has a command); `{ signal = \"sine\", amplitude, frequency, \
         phase, offset }`; `{ signal = \"step\", time, before, after }`.\n\n\
         **Parameters** are range-checked; an error names the file, the line, the parameter, its \
         value and the allowed range. *Count* parameters are whole numbers (FMU Integer). Every \
         parameter is also an FMU parameter named `block.parameter`.\n\n\
         Every assembly also outputs the energy audit `energy.*` (J).\n\n## Block kinds\n\n",
    );
    for name in kind_names() {
        let k = super::kinds::kind(name).expect("a catalog kind");
        let _ = writeln!(m, "### `{}`\n\n{}.\n", k.name, k.description);
        if !k.ports.is_empty() {
            let ports: Vec<String> = k
                .ports
                .iter()
                .map(|p| {
                    let what = match p.kind {
                        PortKind::Mass(_) => "mass",
                        PortKind::End(_) => "end",
                    };
                    format!("`{}` ({what}{})", p.name, if p.optional { ", optional" } else { "" })
                })
                .collect();
            let _ = writeln!(m, "Ports: {}.\n", ports.join(", "));
        }
        if !k.signals.is_empty() {
            let _ = writeln!(m, "| Signal | Unit | Default | Driven by | Meaning |\n|---|---|---|---|---|");
            for s in k.signals {
                let command = match s.command {
                    super::kinds::Command::None => "constant unless given".to_string(),
                    c => format!("the control block ({c:?})").to_lowercase(),
                };
                let _ = writeln!(
                    m,
                    "| `{}` | {} | {} | {command} | {} |",
                    s.name,
                    s.unit,
                    readable(s.default),
                    s.description
                );
            }
            m.push('\n');
        }
        if !k.params.is_empty() {
            let _ = writeln!(m, "| Parameter | Unit | Default | Range | Meaning |\n|---|---|---|---|---|");
            for p in &k.params {
                let unit = if p.integer { "count".to_string() } else { p.unit.to_string() };
                let _ = writeln!(
                    m,
                    "| `{}` | {unit} | {} | [{}, {}] | {} |",
                    p.name,
                    readable(p.default),
                    readable(p.min),
                    readable(p.max),
                    p.description
                );
            }
            m.push('\n');
        }
        for s in k.strings {
            let _ = writeln!(m, "String parameter `{}` (default `{}`): {}.\n", s.name, s.default, s.description);
        }
        let defaults = |n: &str| k.params.iter().find(|p| p.name == n).map_or(0.0, |p| p.default);
        let outputs = (k.outputs)(k.name, &defaults);
        if !outputs.is_empty() {
            let list: Vec<String> = outputs
                .iter()
                .map(|o| {
                    let short = o.name.strip_prefix(&format!("{}.", k.name)).unwrap_or(&o.name);
                    let unit = match o.ty {
                        ValueType::Integer => "Integer".to_string(),
                        ValueType::Real => o.unit.to_string(),
                    };
                    format!("`{short}` ({unit}): {}", o.description)
                })
                .collect();
            let _ = writeln!(m, "Outputs (`block.output`): {}.\n", list.join("; "));
        }
    }
    m
}
