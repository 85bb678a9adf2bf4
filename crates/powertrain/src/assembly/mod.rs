//! Assemblies: any drivetrain described in a short declarative file, solved as one system.
//!
//! A description ([`desc`]) lists blocks of the catalog ([`kinds`]) with their parameters and
//! the connections between their ports; [`build`] turns it into one [`crate::Network`] with the
//! signals that drive it (control block, constants, sines, steps, or inputs).

pub mod build;
pub mod checks;
mod comm;
pub mod desc;
mod equilibrium;
pub mod kinds;
mod links;
pub mod reference;
pub mod signal;
pub mod state;
pub mod system_kinds;

pub use build::{Assembly, Commands, Interface, NoOverrides, OutputDef, Overrides, ValueType};
pub use desc::Description;
