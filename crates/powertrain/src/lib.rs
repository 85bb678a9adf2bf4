//! Vehicle powertrain blocks after Kučera & Píštěk, "Simulink block library for assembling a
//! vehicle", and the solver that assembles them into one system.
//!
//! Units are SI throughout: N·m, rad, rad/s, kg·m², N, m, m/s, s.
//!
//! - [`network`]: bodies (mass blocks) and elements (compliances, couplings, sources) and the
//!   fixed-step solver (extrapolated linearly implicit Euler, or RK4);
//! - [`sparse`]: the sparse LU the implicit step uses;
//! - blocks: [`shaft`] (eq. 1), [`inertia`] (eq. 2), [`coupling`] (Karnopp friction and gear
//!   meshes).

#![forbid(unsafe_code)]

pub mod assembly;
pub mod brake;
pub mod clutch;
pub mod control;
pub mod coupling;
pub mod differential;
pub mod dynamometer;
pub mod engine;
pub mod gearbox;
pub mod inertia;
pub mod longitudinal;
pub mod math;
pub mod network;
pub mod params;
pub mod piston;
pub mod shaft;
pub mod sparse;
pub mod state;
pub mod tire;

pub use network::{Method, Network, NetworkBuilder, Ports};
