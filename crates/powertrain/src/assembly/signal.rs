//! Where a block's input signal comes from.

use super::kinds::{Command, SignalDef};
use std::f64::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Source {
    /// The control block, or the vehicle's external command inputs.
    Control,
    Const(f64),
    /// offset + amplitude·sin(2π·frequency·t + phase)
    Sine {
        amplitude: f64,
        frequency: f64,
        phase: f64,
        offset: f64,
    },
    /// `before` until `time`, `after` from then on.
    Step {
        time: f64,
        before: f64,
        after: f64,
    },
    /// An FMU input of its own, `<block>.<signal>`.
    Input,
}

impl Source {
    pub fn value(&self, t: f64, command: f64, input: f64) -> f64 {
        match *self {
            Source::Control => command,
            Source::Const(v) => v,
            Source::Sine { amplitude, frequency, phase, offset } => {
                offset + amplitude * crate::math::sin(2.0 * PI * frequency * t + phase)
            }
            Source::Step { time, before, after } => {
                if t >= time {
                    after
                } else {
                    before
                }
            }
            Source::Input => input,
        }
    }

    /// Parses a signal entry: a number, "input", "control", or a table with `signal = "sine"`
    /// (amplitude, frequency, phase, offset) or `signal = "step"` (time, before, after).
    pub fn parse(v: &toml::Value, def: &SignalDef) -> Result<Source, String> {
        let num = |t: &toml::Table, key: &str, default: f64| -> Result<f64, String> {
            match t.get(key) {
                None => Ok(default),
                Some(toml::Value::Float(x)) => Ok(*x),
                Some(toml::Value::Integer(i)) => Ok(*i as f64),
                Some(other) => Err(format!("signal '{}': '{key}' must be a number, not {other}", def.name)),
            }
        };
        match v {
            toml::Value::Float(x) => Ok(Source::Const(*x)),
            toml::Value::Integer(i) => Ok(Source::Const(*i as f64)),
            toml::Value::String(s) if s == "input" => Ok(Source::Input),
            toml::Value::String(s) if s == "control" => Ok(Source::Control),
            toml::Value::Table(t) => {
                for key in t.keys() {
                    if !["signal", "amplitude", "frequency", "phase", "offset", "time", "before", "after"].contains(&key.as_str()) {
                        return Err(format!("signal '{}': unknown key '{key}'", def.name));
                    }
                }
                match t.get("signal").and_then(|s| s.as_str()) {
                    Some("sine") => Ok(Source::Sine {
                        amplitude: num(t, "amplitude", 1.0)?,
                        frequency: num(t, "frequency", 1.0)?,
                        phase: num(t, "phase", 0.0)?,
                        offset: num(t, "offset", 0.0)?,
                    }),
                    Some("step") => {
                        Ok(Source::Step { time: num(t, "time", 0.0)?, before: num(t, "before", 0.0)?, after: num(t, "after", 1.0)? })
                    }
                    other => Err(format!("signal '{}': 'signal' must be \"sine\" or \"step\", not {other:?}", def.name)),
                }
            }
            other => Err(format!(
                "signal '{}': expected a number, \"input\", \"control\" or a table {{ signal = \"sine\" | \"step\", ... }}, not {other}",
                def.name
            )),
        }
    }

    pub fn default_for(def: &SignalDef, has_control: bool) -> Source {
        if has_control && def.command != Command::None {
            Source::Control
        } else {
            Source::Const(def.default)
        }
    }
}
