//! Vehicle powertrain blocks after Kučera & Píštěk, "Simulink block library for assembling a
//! vehicle", and the solver that assembles them into one system.
//!
//! Units are SI throughout: N·m, rad, rad/s, kg·m², N, m, m/s, s.
//!
//! Layers, each using only those before it:
//!
//! - [`solver`]: bodies (mass blocks) and elements (compliances, couplings, sources), the
//!   fixed-step solver (extrapolated linearly implicit Euler, or RK4), its sparse LU and saved
//!   states; generic over the element kinds the blocks add, and naming none;
//! - blocks: [`shaft`] (eq. 1), [`inertia`] (eq. 2) and the other blocks of the paper, each in
//!   its module with its element kinds;
//! - [`elements`]: every block element kind in one enum, and the network types over it;
//! - [`assembly`]: a whole drivetrain from a description, solved as one network.

#![forbid(unsafe_code)]

pub mod assembly;
pub mod brake;
pub mod clutch;
pub mod control;
pub mod differential;
pub mod dynamometer;
pub mod elements;
pub mod engine;
pub mod error;
pub mod gearbox;
pub mod inertia;
pub mod longitudinal;
pub mod math;
pub mod params;
pub mod piston;
pub mod retarder;
pub mod shaft;
pub mod solver;
pub mod standalone;
pub mod tire;

pub use elements::{Network, NetworkBuilder};
pub use error::{Error, ParamError};

use assembly::kinds::KindSpec;

/// Every block kind a description can use, in catalog order: one constructor each, the kind's
/// name being the `name` of its [`KindSpec`], so the catalog, the names a description may use
/// and the interface cannot disagree.
pub const CATALOG: &[fn() -> KindSpec] = &[
    inertia::kind,
    shaft::kind,
    assembly::system_kinds::torque,
    engine::kind,
    clutch::kind,
    gearbox::kind_7r,
    gearbox::kind_5r,
    gearbox::kind_1,
    differential::kind,
    assembly::system_kinds::wheel,
    assembly::system_kinds::vehicle,
    assembly::system_kinds::control,
    retarder::kind,
];

/// The blocks that are FMUs through the generic standalone face ([`standalone::Standalone`]):
/// `standalone_blocks!(callback)` expands to `callback! { Type, ... }` with each block's type,
/// for the FMU library's registry.
#[macro_export]
macro_rules! standalone_blocks {
    ($callback:ident) => {
        $callback! {
            $crate::inertia::Inertia,
            $crate::engine::Engine,
            $crate::dynamometer::Dynamometer<$crate::engine::Engine>,
            $crate::clutch::StandaloneClutch,
            $crate::gearbox::StandaloneGearbox<$crate::gearbox::Box7R>,
            $crate::gearbox::StandaloneGearbox<$crate::gearbox::Box5R>,
            $crate::gearbox::StandaloneGearbox<$crate::gearbox::Box1>,
            $crate::differential::StandaloneDifferential,
            $crate::tire::face::StandaloneTire,
            $crate::longitudinal::StandaloneVehicle,
            $crate::control::StandaloneControl,
            $crate::brake::BrakedWheel,
            $crate::retarder::Retarder,
            $crate::piston::PistonEngine,
        }
    };
}
pub use solver::{Method, Ports};

// The solver's files stood at the top of the crate; their old paths stay valid.

/// Old path of [`solver`]'s network types (the element vocabulary, the builder, the network),
/// with the network types over the library's block elements ([`elements`]).
pub mod network {
    pub use crate::elements::{Element, EnergyView, Network, NetworkBuilder};
    pub use crate::solver::element::*;
    pub use crate::solver::network::{Body, Method};
    pub use crate::solver::step::{EVENT_SUBSTEPS, JACOBIAN_REUSE, MAX_ORDER};
}
/// Old path of [`solver::coupling`].
pub mod coupling {
    pub use crate::solver::coupling::*;
}
/// Old path of [`solver::sparse`].
pub mod sparse {
    pub use crate::solver::sparse::*;
}
/// Old path of [`solver::state`], with the saved-state types over the library's block
/// elements ([`elements`]).
pub mod state {
    pub use crate::elements::{Checkpoint, NetworkState};
    pub use crate::solver::state::{decode, encode, VERSION};
}
