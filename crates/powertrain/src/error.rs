//! The errors of the library, by what went wrong, so that a caller can tell a refused
//! parameter or description from a failed step or a state that cannot be restored. Each
//! displays as the message users read (an FMU's log, `fmu-build`'s output); the messages are
//! part of the interface (tests/errors.rs, tests/description_errors.rs, the Python tests).
//!
//! Functions whose errors nobody branches on (the leaf checks of the blocks, the parameter
//! relations) still return their message as a `String`; `?` turns it into [`Error::Other`]
//! where it meets these types, and `From<Error> for String` goes the other way for the code
//! that still speaks in messages.

use crate::params::readable;
use std::fmt;

/// A parameter value its declaration ([`crate::params::ParamSpec`]) refuses.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamError {
    /// The block it belongs to, when the message names it (an assembly's override).
    pub block: Option<String>,
    pub name: &'static str,
    pub value: f64,
    pub problem: ParamProblem,
}

/// Why a parameter value is refused.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamProblem {
    NotFinite,
    /// Outside `[min, max]`, in `unit` ("1" for dimensionless).
    OutOfRange {
        min: f64,
        max: f64,
        unit: &'static str,
    },
    /// A count (a whole number) given a fraction.
    NotWhole,
}

impl ParamError {
    /// The same error, naming block `block`.
    pub fn in_block(self, block: &str) -> ParamError {
        ParamError { block: Some(block.to_string()), ..self }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(b) = &self.block {
            write!(f, "block '{b}': ")?;
        }
        let (name, value) = (self.name, readable(self.value));
        match self.problem {
            ParamProblem::NotFinite => write!(f, "parameter '{name}' = {value} is not a finite number"),
            ParamProblem::OutOfRange { min, max, unit } => {
                // Dimensionless values ("1") are written without a unit.
                let unit = if unit == "1" { String::new() } else { format!(" {unit}") };
                write!(
                    f,
                    "parameter '{name}' = {value}{unit} is outside the allowed range [{}, {}]{unit}",
                    readable(min),
                    readable(max)
                )
            }
            ParamProblem::NotWhole => write!(f, "parameter '{name}' = {value} must be a whole number"),
        }
    }
}

impl std::error::Error for ParamError {}

impl From<ParamError> for String {
    fn from(e: ParamError) -> String {
        e.to_string()
    }
}

/// A description that cannot be built, at a line of its file (or the file as a whole).
#[derive(Clone, Debug, PartialEq)]
pub struct DescriptionError {
    /// The name the description was read under (its file name).
    pub file: String,
    /// The line the error is at (1-based; 0 when the TOML parser gave no position), `None`
    /// for an error of the whole file (its size, its solver).
    pub line: Option<usize>,
    /// What is wrong, naming the block, parameter or connection.
    pub message: String,
    /// The parameter value refused, when that is the error.
    pub param: Option<ParamError>,
}

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

/// What can go wrong in the library.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum Error {
    /// A parameter value outside its declaration (range, finiteness, whole number).
    #[error(transparent)]
    Param(#[from] ParamError),
    /// A description that is not valid.
    #[error("{0}")]
    Description(Box<DescriptionError>),
    /// An internal step that failed (the state became non-finite, a singular system, a block
    /// refusing its state such as an engine past its limit with `overspeed_error`); the step
    /// was not taken.
    #[error("{why}")]
    Step { time: f64, why: String },
    /// A saved state that cannot be restored here (damaged, another version, another model).
    #[error("{0}")]
    State(String),
    /// Anything else, as its message (a file that cannot be read, parameters that contradict
    /// each other, a communication step of too many internal steps).
    #[error("{0}")]
    Other(String),
}

impl Error {
    /// A description error at `line` of `file`.
    pub fn at(file: &str, line: usize, message: impl Into<String>) -> Error {
        Error::Description(Box::new(DescriptionError {
            file: file.to_string(),
            line: Some(line),
            message: message.into(),
            param: None,
        }))
    }

    /// A description error of the whole of `file`.
    pub fn in_file(file: &str, message: impl Into<String>) -> Error {
        Error::Description(Box::new(DescriptionError {
            file: file.to_string(),
            line: None,
            message: message.into(),
            param: None,
        }))
    }
}

impl From<String> for Error {
    fn from(message: String) -> Error {
        Error::Other(message)
    }
}

impl From<&str> for Error {
    fn from(message: &str) -> Error {
        Error::Other(message.to_string())
    }
}

impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

/// The library's results.
pub type Result<T, E = Error> = std::result::Result<T, E>;
