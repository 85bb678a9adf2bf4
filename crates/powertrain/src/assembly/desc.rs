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
//! [ssp]                          # optional: for `fmu-build --ssp` (an SSP of block FMUs)
//! step_size = 0.001              # s, its co-simulation step (default: the experiment's)
//! partitions = { drive = ["engine", "clutch"] }   # blocks joined into one FMU of the SSP
//! ecu_step_size = 0.001          # s, the step of `--ssp --ecu` (default 1 ms)
//! [blocks.engine]
//! type = "engine"
//! J = 3.5                        # any parameter of the block type; the rest take defaults
//! [blocks.clutch]
//! type = "clutch"
//! engagement = { signal = "step", time = 1.0, after = 1.0 }   # a signal source
//! ```
//!
//! Every error names the file, the line and the item (a relation between a block's parameters:
//! the line of its block). A description, and each file it names, is at most 1 MB of text
//! ([`MAX_TEXT_BYTES`], [`read_text`]).

use crate::error::{DescriptionError, Error, ParamError};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::ops::Range;
use std::path::Path;
use toml::Spanned;

/// The largest description accepted, and the largest file it may name (1 MB): the shipped
/// vehicles are 5–8 kB and a tire file 10 kB; a description of 50 MB (of comments) would be
/// carried twice into every FMU and parsed at every instantiation.
pub const MAX_TEXT_BYTES: usize = 1_000_000;

/// The text of a description or of a file it names (`what`: "description", "tire file"),
/// refused with a message naming the file when it is a folder, larger than
/// [`MAX_TEXT_BYTES`], or not text (not UTF-8, or with NUL bytes: a binary file).
pub fn read_text(path: &Path, what: &str) -> Result<String, String> {
    use std::io::Read;
    let shown = path.display();
    let file = std::fs::File::open(path).map_err(|e| format!("{shown}: cannot read the {what}: {e}"))?;
    let meta = file.metadata().map_err(|e| format!("{shown}: cannot read the {what}: {e}"))?;
    if meta.is_dir() {
        return Err(format!("{shown}: is a folder, not a {what} file"));
    }
    let too_large = |size: u64| {
        format!(
            "{shown}: the {what} has {size} bytes, more than the limit of 1 MB ({MAX_TEXT_BYTES} bytes); \
             is it the right file?"
        )
    };
    if meta.len() > MAX_TEXT_BYTES as u64 {
        return Err(too_large(meta.len()));
    }
    let mut bytes = Vec::new();
    file.take(MAX_TEXT_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{shown}: cannot read the {what}: {e}"))?;
    if bytes.len() > MAX_TEXT_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    match String::from_utf8(bytes) {
        Ok(text) if !text.contains('\0') => Ok(text),
        _ => Err(format!(
            "{shown}: not a text {what}: the file is binary (not UTF-8 text){}",
            if what == "description" {
                "; a description is a TOML text file, like vehicles/vehicle4x2.toml"
            } else {
                ""
            }
        )),
    }
}

/// The message for a TOML error at `span`: toml's own, with the key named for a duplicate
/// key (toml says only "duplicate key") and the line where it was first given, if found.
fn toml_message(text: &str, message: &str, span: Option<Range<usize>>) -> String {
    let message = message.trim_end();
    let Some(span) = span.filter(|s| message == "duplicate key" && s.end <= text.len() && s.start < s.end) else {
        return message.to_string();
    };
    let line_start = text[..span.start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[span.start..].find('\n').map_or(text.len(), |i| span.start + i);
    let line = text[line_start..line_end].trim();
    let unquote = |k: &str| k.trim().trim_matches('"').trim_matches('\'').to_string();
    let first = |line_no: Option<usize>| line_no.map_or(String::new(), |n| format!(" (first given on line {n})"));
    if line.starts_with('[') {
        // A table header given twice: look for the same header above.
        let header = line.split(']').next().unwrap_or(line).to_string() + "]";
        let earlier = text[..line_start].lines().position(|l| l.trim().starts_with(&header)).map(|i| i + 1);
        return format!("table {header} is given twice{}: a table may be defined once", first(earlier));
    }
    // The key as written before '=' (a dotted key whole), unless the span is inside the value
    // (a key of an inline table).
    let key = match text[line_start..line_end].find('=') {
        Some(eq) if span.end <= line_start + eq => unquote(&text[line_start..line_start + eq]),
        _ => unquote(&text[span.clone()]),
    };
    // The same key earlier in the same table (above, up to the table's header).
    let mut earlier = None;
    let above: Vec<&str> = text[..line_start].lines().collect();
    for (i, l) in above.iter().enumerate().rev() {
        let l = l.trim();
        if l.starts_with('[') {
            break;
        }
        if l.split_once('=').is_some_and(|(k, _)| unquote(k) == key) {
            earlier = Some(i + 1);
            break;
        }
    }
    format!("duplicate key '{key}'{}: a key may be given once in a table", first(earlier))
}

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
    pub ssp: SspDesc,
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

/// How `fmu-build --ssp` exports the description as an SSP of block FMUs; the assembly FMU
/// ignores it.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SspDesc {
    /// The co-simulation step of the SSP's default experiment (s); the experiment's step when
    /// not given.
    #[serde(default)]
    pub step_size: Option<Spanned<f64>>,
    /// The step of the ECU loop (`fmu-build --ssp --ecu`: the vehicle FMU driven by the
    /// Control FMU, which exchange signals only); 1 ms when not given.
    #[serde(default)]
    pub ecu_step_size: Option<Spanned<f64>>,
    /// Sub-assemblies: partition name → its blocks, each partition one FMU of the SSP (cut
    /// from the rest only through shafts).
    #[serde(default)]
    pub partitions: BTreeMap<String, Spanned<Vec<Spanned<String>>>>,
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
    ssp: Option<SspDesc>,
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
    pub fn parse(text: &str, file: &str) -> Result<Description, Error> {
        if text.len() > MAX_TEXT_BYTES {
            return Err(Error::in_file(
                file,
                format!(
                    "the description has {} bytes, more than the limit of 1 MB ({MAX_TEXT_BYTES} bytes)",
                    text.len()
                ),
            ));
        }
        let raw: Raw = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| line_of(text, s.start)).unwrap_or(0);
            Error::at(file, line, toml_message(text, e.message(), e.span()))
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
            ssp: raw.ssp.unwrap_or_default(),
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
    pub fn error_at(&self, span: Range<usize>, message: &str) -> Error {
        Error::at(&self.file, line_of(&self.text, span.start), message)
    }

    /// The error of block `block`'s parameter value refused at `span`.
    pub fn param_error_at(&self, span: Range<usize>, block: &str, e: ParamError) -> Error {
        let e = e.in_block(block);
        Error::Description(Box::new(DescriptionError {
            file: self.file.clone(),
            line: Some(line_of(&self.text, span.start)),
            message: e.to_string(),
            param: Some(e),
        }))
    }

    pub fn block(&self, name: &str) -> Option<&BlockDesc> {
        self.blocks.iter().find(|b| b.name == name)
    }

    /// Where parameter `block.param` is given: its entry, or its block's table when the
    /// parameter takes its default (`None` when there is no such block).
    pub fn param_span(&self, name: &str) -> Option<Range<usize>> {
        let (block, param) = name.split_once('.')?;
        let b = self.block(block)?;
        Some(b.entries.iter().find(|(k, _, _)| k == param).map_or(b.span.clone(), |(_, _, span)| span.clone()))
    }
}
