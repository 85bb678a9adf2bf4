//! Parameter and signal declarations shared by the Rust API and the FMU interfaces: every
//! parameter has a unit, a default, a valid range and a description, and a value outside the
//! range gets an error naming the parameter, the value and the range.

/// One block parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    pub name: &'static str,
    pub unit: &'static str,
    /// The unit engineers read it in (rpm, deg, km/h), if other than `unit`.
    pub display_unit: Option<&'static str>,
    pub default: f64,
    pub min: f64,
    pub max: f64,
    pub description: &'static str,
}

impl ParamSpec {
    /// `value` if it is finite and inside [min, max], else an error naming the parameter.
    pub fn check(&self, value: f64) -> Result<f64, String> {
        if !value.is_finite() {
            return Err(format!("parameter '{}' = {} is not a finite number", self.name, value));
        }
        if value < self.min || value > self.max {
            // Dimensionless values ("1") are written without a unit.
            let unit = if self.unit == "1" { String::new() } else { format!(" {}", self.unit) };
            return Err(format!(
                "parameter '{}' = {}{unit} is outside the allowed range [{}, {}]{unit}",
                self.name, value, self.min, self.max
            ));
        }
        Ok(value)
    }
}

/// One block input or output signal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SignalSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
}

/// The parameter of `specs` called `name`.
pub fn spec<'a>(specs: &'a [ParamSpec], name: &str) -> &'a ParamSpec {
    specs.iter().find(|p| p.name == name).unwrap_or_else(|| panic!("no parameter spec '{name}'"))
}

/// Parameters of the fixed-step solver of a standalone block or an assembly.
pub const SOLVER_PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "internal_step",
    unit: "s",
    display_unit: Some("ms"),
    default: 1e-3,
    min: 1e-7,
    max: 1.0,
    description: "Internal integration step; a communication step is cut into equal substeps no longer than this",
}];

/// The most internal steps one communication step may take (see [`checked_substeps`]).
pub const MAX_SUBSTEPS: usize = 10_000_000;

/// [`substeps`], refusing a communication step that would take more than [`MAX_SUBSTEPS`]
/// internal steps (a step of 1e300 s would otherwise run for hours; found by the ABI fuzzer).
pub fn checked_substeps(h: f64, internal_step: f64) -> Result<usize, String> {
    let n = (h / internal_step * (1.0 - 1e-12)).ceil();
    if h.is_finite() && h > 0.0 && (n.is_nan() || n > MAX_SUBSTEPS as f64) {
        return Err(format!(
            "a communication step of {h} s needs {n:e} internal steps of at most {internal_step} s, \
             more than the limit of {:e} (use smaller communication steps)",
            MAX_SUBSTEPS as f64
        ));
    }
    Ok(substeps(h, internal_step))
}

/// How many equal substeps of at most `internal_step` make a communication step `h`.
pub fn substeps(h: f64, internal_step: f64) -> usize {
    let n = (h / internal_step * (1.0 - 1e-12)).ceil();
    if n.is_finite() && n >= 1.0 {
        n.min(1e9) as usize
    } else {
        1
    }
}
