//! Parameter and signal declarations shared by the Rust API and the FMU interfaces: every
//! parameter has a unit, a default, a valid range and a description, and a value outside the
//! range gets an error naming the parameter, the value and the range.

use crate::error::{ParamError, ParamProblem};

/// `x` for a message, readable: the shortest decimal form that reads back to `x`, positional
/// for 1e-5 ≤ |x| < 1e16 (`0.25`, `22000`) and with an exponent otherwise (`1e308`, `1e-9`),
/// as the model descriptions write numbers; `inf`, `-inf`, `NaN`. (`{}` would print 1e308 as
/// a 309-digit integer.)
pub fn readable(x: f64) -> String {
    if !x.is_finite() {
        x.to_string()
    } else if x == 0.0 || (1e-5..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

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
    /// Whether it is a whole number (a count: friction surfaces, axles, gears), an FMU
    /// Integer variable; a fraction is refused.
    pub integer: bool,
    pub description: &'static str,
}

impl ParamSpec {
    /// `value` if it is finite and inside [min, max], else an error naming the parameter.
    pub fn check(&self, value: f64) -> Result<f64, ParamError> {
        let refuse = |problem| Err(ParamError { block: None, name: self.name, value, problem });
        if !value.is_finite() {
            return refuse(ParamProblem::NotFinite);
        }
        if value < self.min || value > self.max {
            return refuse(ParamProblem::OutOfRange { min: self.min, max: self.max, unit: self.unit });
        }
        if self.integer && value.fract() != 0.0 {
            return refuse(ParamProblem::NotWhole);
        }
        Ok(value)
    }
}

/// Relations between a block's parameters that their ranges do not express (clutch
/// `r_i < r_o`), checked by the `from_lookup` that [`params!`] generates after the ranges; the
/// error is the message naming the parameters ([`crate::Error::Other`]).
pub trait Relations {
    fn relations(&self) -> crate::error::Result<()> {
        Ok(())
    }
}

/// A block's parameters declared once, as a table: the `const` of their [`ParamSpec`]s (in
/// the order of the rows, the order of the FMU's variables) and a struct of one `pub f64`
/// field per row, with
///
/// - `from_lookup(value)`: each value by its parameter's name, checked against its spec (rows
///   in order, the first error returned: [`crate::Error::Param`]), then against
///   [`Relations::relations`], which the block implements (an empty `impl` keeps the default:
///   no relations);
/// - `defaults()`: the checked defaults;
/// - `value(name)`: the field of the parameter called `name`;
/// - `validate()`: `from_lookup` over the fields (for a struct built by hand).
///
/// A row is `field: "unit", default D, range [MIN, MAX], "description";`, with `as "name"`
/// after the field if the parameter's name is not the field's, and `(display "unit")` after
/// the unit for the unit engineers read it in. The unit `count` (no quotes) declares a whole
/// number (unit "1", an FMU Integer; a fraction is refused). The description also documents the
/// field.
///
/// ```
/// powertrain::params! {
///     pub const PARAMS;
///     /// Checked pad parameters.
///     #[derive(Clone, Copy, Debug, PartialEq)]
///     pub struct Pad {
///         mu: "1", default 0.4, range [0.0, 2.0], "Pad friction coefficient";
///         r_m as "R_m": "m" (display "mm"), default 0.18, range [1e-3, 2.0], "Mean friction radius";
///     }
/// }
/// impl powertrain::params::Relations for Pad {}
///
/// assert_eq!((PARAMS[1].name, PARAMS[1].display_unit), ("R_m", Some("mm")));
/// let pad = Pad::from_lookup(|name| if name == "mu" { 0.3 } else { 0.2 }).unwrap();
/// assert_eq!((pad.mu, pad.r_m), (0.3, 0.2));
/// assert!(matches!(Pad::from_lookup(|_| 3.0), Err(powertrain::Error::Param(e)) if e.name == "mu"));
/// ```
#[macro_export]
macro_rules! params {
    (
        $cvis:vis const $specs:ident;
        $(#[$meta:meta])*
        $vis:vis struct $name:ident {
            $(
                $(#[$fmeta:meta])*
                $field:ident $(as $pname:literal)?: $unit:tt $((display $display:literal))?,
                    default $default:expr, range [$min:expr, $max:expr], $desc:literal;
            )*
        }
    ) => {
        $cvis const $specs: &[$crate::params::ParamSpec] = &[$(
            $crate::params::ParamSpec {
                name: $crate::params!(@name $field $($pname)?),
                unit: $crate::params!(@unit $unit),
                display_unit: $crate::params!(@display $($display)?),
                default: $default,
                min: $min,
                max: $max,
                integer: $crate::params!(@integer $unit),
                description: $desc,
            },
        )*];

        $(#[$meta])*
        $vis struct $name {
            $(
                #[doc = concat!($desc, " (`", $crate::params!(@name $field $($pname)?), "`, ", $crate::params!(@unit $unit), ").")]
                $(#[$fmeta])*
                pub $field: f64,
            )*
        }

        impl $name {
            /// Each value by its parameter's name, checked against its spec, then the relations.
            pub fn from_lookup(value: impl Fn(&str) -> f64) -> $crate::error::Result<$name> {
                let check = |name: &str| $crate::params::spec($specs, name).check(value(name));
                let p = $name { $($field: check($crate::params!(@name $field $($pname)?))?,)* };
                $crate::params::Relations::relations(&p)?;
                Ok(p)
            }

            pub fn defaults() -> $name {
                $name::from_lookup(|name| $crate::params::spec($specs, name).default).expect("defaults are valid")
            }

            /// The field of the parameter called `name`.
            pub fn value(&self, name: &str) -> Option<f64> {
                match name {
                    $($crate::params!(@name $field $($pname)?) => Some(self.$field),)*
                    _ => None,
                }
            }

            /// Checks every field against its spec, then the relations.
            pub fn validate(&self) -> $crate::error::Result<()> {
                $name::from_lookup(|name| self.value(name).unwrap_or(f64::NAN)).map(|_| ())
            }
        }
    };
    (@name $field:ident) => { stringify!($field) };
    (@name $field:ident $pname:literal) => { $pname };
    (@unit count) => { "1" };
    (@unit $unit:literal) => { $unit };
    (@integer count) => { true };
    (@integer $unit:literal) => { false };
    (@display) => { None };
    (@display $display:literal) => { Some($display) };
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
    integer: false,
    description: "Internal integration step; a communication step is cut into equal substeps no longer than this",
}];

/// The initial speed of a body, for a block's start parameters to take by struct update
/// (`ParamSpec { description: "Initial wheel speed", ..W_START }`).
pub const W_START: ParamSpec = ParamSpec {
    name: "w_start",
    unit: "rad/s",
    display_unit: Some("rpm"),
    default: 0.0,
    min: -1e5,
    max: 1e5,
    integer: false,
    description: "Initial speed",
};

/// The initial angle of a body (see [`W_START`]).
pub const PHI_START: ParamSpec = ParamSpec {
    name: "phi_start",
    unit: "rad",
    display_unit: Some("deg"),
    default: 0.0,
    min: -1e9,
    max: 1e9,
    integer: false,
    description: "Initial angle",
};

/// The most internal steps one communication step may take (see [`checked_substeps`]).
pub const MAX_SUBSTEPS: usize = 10_000_000;

/// [`substeps`], refusing a communication step that would take more than [`MAX_SUBSTEPS`]
/// internal steps (a step of 1e300 s would otherwise run for hours; found by the ABI fuzzer).
pub fn checked_substeps(h: f64, internal_step: f64) -> Result<usize, String> {
    let n = (h / internal_step * (1.0 - 1e-12)).ceil();
    if h.is_finite() && h > 0.0 && (n.is_nan() || n > MAX_SUBSTEPS as f64) {
        return Err(format!(
            "a communication step of {} s needs {n:e} internal steps of at most {} s, \
             more than the limit of {:e} (use smaller communication steps)",
            readable(h),
            readable(internal_step),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_in_messages_are_readable() {
        assert_eq!(readable(1e308), "1e308");
        assert_eq!(readable(-1e20), "-1e20");
        assert_eq!(readable(1e-9), "1e-9");
        assert_eq!(readable(0.3), "0.3");
        assert_eq!(readable(22000.0), "22000");
        assert_eq!(readable(1e6), "1000000");
        assert_eq!(readable(0.0), "0");
        assert_eq!(readable(f64::INFINITY), "inf");
        assert_eq!(readable(f64::NAN), "NaN");
        let spec = ParamSpec {
            name: "mass",
            unit: "kg",
            display_unit: None,
            default: 1.0,
            min: 1.0,
            max: 1e6,
            integer: false,
            description: "test",
        };
        assert_eq!(
            spec.check(1e308).unwrap_err().to_string(),
            "parameter 'mass' = 1e308 kg is outside the allowed range [1, 1000000] kg"
        );
    }
}
