//! The interface an assembly exposes (its parameters, string parameters, inputs and outputs),
//! built from the description alone, and the checks of the description's blocks that the
//! compilation shares.

use super::super::desc::{BlockDesc, Description};
use super::super::kinds::{self, Command, KindSpec, OutputDef, ValueType};
use super::super::signal::Source;
use super::outputs::ENERGY_OUTPUTS;
use crate::error::Error;
use crate::gearbox::{GearSet, GearboxKind};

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

/// An own input of the assembly (a signal with source "input"): `block.signal`, or
/// `block.signal_command` where the block has an output `signal` (the gearbox's `gear` is the
/// gear engaged, its input the gear selected).
#[derive(Clone, Debug, PartialEq)]
pub struct InputDef {
    pub name: String,
    pub unit: &'static str,
    pub description: &'static str,
    pub start: f64,
    /// A whole number (the gear and the range: FMU Integer inputs).
    pub integer: bool,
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

pub(super) struct Checked<'a> {
    pub(super) block: &'a BlockDesc,
    pub(super) spec: KindSpec,
    /// Parameter values from the description (or defaults), in `spec.params` order.
    pub(super) values: Vec<f64>,
    pub(super) strings: Vec<String>,
    pub(super) sources: Vec<Source>,
}

impl Checked<'_> {
    /// The value of parameter `name`.
    pub(super) fn value(&self, name: &str) -> f64 {
        self.values[self.spec.params.iter().position(|p| p.name == name).expect("a parameter of the kind")]
    }
}

pub(super) fn check_blocks(desc: &Description) -> Result<Vec<Checked<'_>>, Error> {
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
                values[i] = spec.params[i].check(x).map_err(|e| desc.param_error_at(span.clone(), &b.name, e))?;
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

impl Interface {
    /// The interface a description exposes: every block parameter as `block.param` (its value in
    /// the description as start), the own inputs, and the outputs.
    pub fn of(desc: &Description) -> Result<Interface, Error> {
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
            let outs = (c.spec.outputs)(n, &|p: &str| c.value(p));
            for (s, src) in c.spec.signals.iter().zip(&c.sources) {
                if *src == Source::Input {
                    let mut name = format!("{n}.{}", s.name);
                    if outs.iter().any(|o| o.name == name) {
                        name.push_str("_command");
                    }
                    itf.inputs.push(InputDef {
                        name,
                        unit: s.unit,
                        description: s.description,
                        start: s.default,
                        integer: matches!(s.command, Command::Gear | Command::Range),
                    });
                }
            }
            itf.has_control |= c.spec.name == "control";
            if let Some(kind) = GearboxKind::of_kind_name(c.spec.name) {
                itf.gears = Some(kind.gears());
            }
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
