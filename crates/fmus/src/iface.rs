//! Turns the powertrain crate's parameter and signal declarations into FMU variables, so each
//! block's interface has one source.

use fmi2::meta::ModelBuilder;
use fmi2::{ErrorKind, ModelInfo};
use powertrain::params::{ParamSpec, SignalSpec};

pub const AUTHOR: &str = "powertrain-fmu contributors";
pub const TOOL: &str = concat!("powertrain-fmu ", env!("CARGO_PKG_VERSION"));

/// A builder with the project's common header.
pub fn builder(name: &str, description: &str, documentation: &str) -> ModelBuilder {
    let mut b = ModelBuilder::new(name, description);
    b.author(AUTHOR).generation_tool(TOOL).license("MIT").documentation(documentation);
    b
}

/// FMU states: every model the project ships can get, set and serialize its state
/// (`Model::serialize`/`deserialize`, framed by `powertrain::solver::state`).
pub fn fmu_state(b: &mut ModelBuilder) {
    let c = b.capabilities();
    c.can_get_and_set_fmu_state = true;
    c.can_serialize_fmu_state = true;
}

pub fn param(b: &mut ModelBuilder, p: &ParamSpec) {
    if p.integer {
        b.integer(p.name, p.description).parameter().start(p.default).range(p.min, p.max);
        return;
    }
    let mut v = b.real(p.name, p.description).parameter().unit(p.unit).start(p.default).range(p.min, p.max);
    if let Some(d) = p.display_unit {
        v = v.display_unit(d);
    }
    let _ = v;
}

pub fn params(b: &mut ModelBuilder, ps: &[ParamSpec]) {
    for p in ps {
        param(b, p);
    }
}

pub fn input(b: &mut ModelBuilder, s: &SignalSpec, start: f64) {
    let mut v = b.real(s.name, s.description).input().unit(s.unit).start(start);
    if let Some(d) = s.display_unit {
        v = v.display_unit(d);
    }
    let _ = v;
}

pub fn output(b: &mut ModelBuilder, s: &SignalSpec, depends_on: &[&str]) {
    let mut v = b.real(s.name, s.description).output().unit(s.unit).depends_on(depends_on);
    if let Some(d) = s.display_unit {
        v = v.display_unit(d);
    }
    let _ = v;
}

/// Value references looked up by name once at instantiation.
pub fn vrs<const N: usize>(info: &ModelInfo, names: [&str; N]) -> Result<[u32; N], String> {
    let mut out = [0u32; N];
    for (i, n) in names.iter().enumerate() {
        out[i] = info.vr(n)?;
    }
    Ok(out)
}

/// An HTML page fragment: the block's equations as preformatted text plus notes.
pub fn doc(title: &str, equations: &str, notes: &str) -> String {
    format!(
        "<h2>{title}</h2>\n<pre class=\"equations\">\n{}\n</pre>\n<p>{notes}</p>\n",
        equations.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
    )
}

/// A library error at the FMU boundary, by what it says of the call: a refused parameter value
/// or description is the caller's bad argument ([`ErrorKind::Argument`]), a failed step the
/// model's failure ([`ErrorKind::Model`]); the rest is `other`. The message is the library's.
fn to_fmi(e: powertrain::Error, other: ErrorKind) -> fmi2::Error {
    let kind = match e {
        powertrain::Error::Param(_) | powertrain::Error::Description(_) => ErrorKind::Argument,
        powertrain::Error::Step { .. } => ErrorKind::Model,
        powertrain::Error::State(_) | powertrain::Error::Other(_) => other,
    };
    fmi2::Error::new(kind, e.to_string())
}

/// A model that could not be built (initialization, restoring an FMU state): what it was built
/// from is the importer's (parameter values that contradict each other too), unless a step
/// failed.
pub fn build_error(e: powertrain::Error) -> fmi2::Error {
    to_fmi(e, ErrorKind::Argument)
}

/// A step that failed: the model's failure unless it refused a parameter or description.
pub fn step_error(e: powertrain::Error) -> fmi2::Error {
    to_fmi(e, ErrorKind::Model)
}
