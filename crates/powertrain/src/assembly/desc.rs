//! The declarative description of an assembly: a TOML file of blocks and connections.
//!
//! ```toml
//! name = "vehicle4x2"
//! description = "Two-axle truck, rear axle driven"
//! connect = [
//!   ["engine.flange", "clutch.in"],
//!   ["clutch.out", "input_shaft.a"],
//! ]
//! [solver]                       # optional
//! internal_step = 0.001          # s
//! method = "implicit"            # or "rk4"
//! order = 2                      # extrapolation order of the implicit method
//! [experiment]                   # optional: the FMU's DefaultExperiment
//! stop_time = 60.0
//! step_size = 0.01
//! [blocks.engine]
//! type = "engine"
//! J = 3.5                        # any parameter of the block type; the rest take defaults
//! [blocks.clutch]
//! type = "clutch"
//! engagement = { signal = "step", time = 1.0, after = 1.0 }   # a signal source
//! ```
//!
//! Every error names the file, the line and the item.

use serde::Deserialize;
use std::collections::BTreeMap;
use std::ops::Range;
use toml::Spanned;

/// A description with the text it came from (for line numbers in later errors).
#[derive(Clone, Debug)]
pub struct Description {
    pub file: String,
    pub text: String,
    pub name: String,
    pub description: String,
    pub blocks: Vec<BlockDesc>,
    pub connections: Vec<Connection>,
    pub solver: SolverDesc,
    pub experiment: ExperimentDesc,
}

#[derive(Clone, Debug)]
pub struct BlockDesc {
    pub name: String,
    pub kind: String,
    pub span: Range<usize>,
    pub kind_span: Range<usize>,
    /// Parameter and signal entries other than `type`, with their spans.
    pub entries: Vec<(String, toml::Value, Range<usize>)>,
}

#[derive(Clone, Debug)]
pub struct Connection {
    pub a: String,
    pub b: String,
    pub span: Range<usize>,
}

#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SolverDesc {
    #[serde(default = "default_step")]
    pub internal_step: f64,
    #[serde(default = "default_method")]
    pub method: String,
    #[serde(default = "default_order")]
    pub order: usize,
}

fn default_step() -> f64 {
    1e-3
}
fn default_method() -> String {
    "implicit".into()
}
fn default_order() -> usize {
    2
}

impl Default for SolverDesc {
    fn default() -> Self {
        SolverDesc { internal_step: default_step(), method: default_method(), order: default_order() }
    }
}

#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ExperimentDesc {
    #[serde(default)]
    pub start_time: f64,
    #[serde(default = "default_stop")]
    pub stop_time: f64,
    #[serde(default = "default_comm")]
    pub step_size: f64,
}

fn default_stop() -> f64 {
    10.0
}
fn default_comm() -> f64 {
    1e-2
}

impl Default for ExperimentDesc {
    fn default() -> Self {
        ExperimentDesc { start_time: 0.0, stop_time: default_stop(), step_size: default_comm() }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    name: Spanned<String>,
    #[serde(default)]
    description: String,
    #[serde(default)]
    connect: Vec<Spanned<Vec<Spanned<String>>>>,
    #[serde(default)]
    solver: Option<SolverDesc>,
    #[serde(default)]
    experiment: Option<ExperimentDesc>,
    #[serde(default)]
    blocks: BTreeMap<String, Spanned<RawBlock>>,
}

/// A block's table: its keys and values with their spans.
type RawBlock = BTreeMap<Spanned<String>, Spanned<toml::Value>>;

/// 1-based line of byte offset `pos` in `text`.
pub fn line_of(text: &str, pos: usize) -> usize {
    text[..pos.min(text.len())].bytes().filter(|&b| b == b'\n').count() + 1
}

impl Description {
    /// Parses a description; `file` names it in errors.
    pub fn parse(text: &str, file: &str) -> Result<Description, String> {
        let raw: Raw = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| line_of(text, s.start)).unwrap_or(0);
            format!("{file}:{line}: {}", e.message())
        })?;
        let mut d = Description {
            file: file.to_string(),
            text: text.to_string(),
            name: raw.name.get_ref().clone(),
            description: raw.description,
            blocks: Vec::new(),
            connections: Vec::new(),
            solver: raw.solver.unwrap_or_default(),
            experiment: raw.experiment.unwrap_or_default(),
        };
        if !d.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') || d.name.is_empty() {
            return Err(d.error_at(raw.name.span(), &format!("name '{}': use letters, digits and '_' only", d.name)));
        }
        for (name, table) in raw.blocks {
            let span = table.span();
            let mut kind = None;
            let mut entries = Vec::new();
            for (k, v) in table.into_inner() {
                let kspan = k.span();
                let key = k.into_inner();
                if key == "type" {
                    match v.get_ref() {
                        toml::Value::String(s) => kind = Some((s.clone(), v.span())),
                        _ => return Err(d.error_at(v.span(), &format!("block '{name}': 'type' must be a string"))),
                    }
                } else {
                    entries.push((key, v.get_ref().clone(), kspan.start..v.span().end));
                }
            }
            let Some((kind, kind_span)) = kind else {
                return Err(d.error_at(span, &format!("block '{name}' has no 'type'")));
            };
            d.blocks.push(BlockDesc { name, kind, span, kind_span, entries });
        }
        for c in raw.connect {
            let span = c.span();
            let ends = c.into_inner();
            if ends.len() != 2 {
                return Err(d.error_at(span, "a connection joins exactly two ports: [\"block.port\", \"block.port\"]"));
            }
            d.connections.push(Connection { a: ends[0].get_ref().clone(), b: ends[1].get_ref().clone(), span });
        }
        Ok(d)
    }

    /// `file:line: message` for an item at `span`.
    pub fn error_at(&self, span: Range<usize>, message: &str) -> String {
        format!("{}:{}: {}", self.file, line_of(&self.text, span.start), message)
    }

    pub fn block(&self, name: &str) -> Option<&BlockDesc> {
        self.blocks.iter().find(|b| b.name == name)
    }
}
