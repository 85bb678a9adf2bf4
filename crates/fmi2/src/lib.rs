//! FMI 2.0 co-simulation runtime.
//!
//! - [`meta`]: the interface of a model (variables, units, capabilities) and its GUID;
//! - [`xml`]: `modelDescription.xml` written from a [`meta::ModelInfo`];
//! - [`model`]: the trait a model implements and the registry the runtime serves;
//! - [`runtime`]: every `fmi2*` entry point as a Rust function over the raw C arguments, with
//!   call-state checks ([`state`]), time checks ([`clock`]), logging ([`logging`]),
//!   value-reference dispatch and FMU states ([`snapshot`]); [`export_fmi2!`] binds them to
//!   the C symbols (types in [`ffi`]) in a cdylib;
//! - [`uri`]: the resource location URI decoded to a path.
//!
//! This crate knows nothing of vehicles.

// The C ABI needs unsafe code (raw pointers from the importer, `Box::into_raw` handles, the
// logger callback). Each unsafe operation sits in its own `unsafe {}` block with a `// SAFETY:`
// comment, also inside an `unsafe fn`, whose `# Safety` section lists the caller's obligations.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod clock;
pub mod error;
mod export;
pub mod ffi;
pub mod logging;
pub mod meta;
pub mod model;
pub mod runtime;
pub mod snapshot;
pub mod state;
pub mod units;
pub mod uri;
pub mod xml;

pub use error::{Error, ErrorKind};
pub use meta::{ModelBuilder, ModelInfo};
pub use model::{Log, Model, ModelType, Registry, StaticModel, Value, Values};

/// Log categories every model declares. The runtime logs errors under `logStatusError`,
/// warnings under `logStatusWarning`, call traces under `logAll`.
pub const STANDARD_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Model events with their time: gear engaged or neutral, clutch lock and break-away, brake hold, control phases, engine stall and start"),
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusDiscard", "Calls that return fmi2Discard"),
    ("logStatusError", "Calls that return fmi2Error"),
    ("logStatusFatal", "Calls that return fmi2Fatal"),
    ("logAll", "Every call with its arguments (only once fmi2SetDebugLogging enables it or all categories)"),
];
