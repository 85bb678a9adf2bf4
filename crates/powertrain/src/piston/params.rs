//! The Piston engine block's FMU parameters ([`PARAMS`]), inputs ([`INPUTS`]) and outputs
//! ([`OUTPUTS`]), with their units, defaults and ranges.

use super::DEG;
use crate::engine::{self, StallParams, RPM};
use crate::params::{spec, ParamSpec, SignalSpec, SOLVER_PARAMS, W_START};

/// The piston engine's default starter torque at standstill (N·m): it must carry the crank
/// over the compression of the stopped engine (up to 1483 N·m for the default V8) and its
/// friction (80 N·m). See the module documentation of [`crate::piston`].
pub const STARTER_TORQUE: f64 = 2000.0;

/// The stall and start parameters of the piston engine: the Engine block's
/// ([`engine::STALL_PARAMS`]) without `T_drag` (the stopped piston engine's drag is its friction
/// and the compression of its cylinders), with the starter torque of [`STARTER_TORQUE`].
pub const STALL_PARAMS: &[ParamSpec] = {
    let e = engine::STALL_PARAMS;
    &[e[0], e[1], ParamSpec { default: STARTER_TORQUE, ..e[3] }, e[4]]
};

/// The Engine map parameters the piston engine takes besides [`engine::TABLE_PARAMS`]: the Engine
/// block's [`engine::PARAMS`] without `J`, `w_start` and `phi_start` (the speed-dependent fuel
/// and governors).
pub const MAP_PARAMS: &[ParamSpec] = engine::PARAMS.split_at(6).0.split_at(1).1;

/// [`StallParams`] from the values of [`STALL_PARAMS`] looked up by name (`T_drag`, which the
/// piston engine does not use, at its default).
pub fn stall_from_lookup(get: impl Fn(&str) -> f64) -> crate::error::Result<StallParams> {
    StallParams::from_lookup(|n| if n == "T_drag" { spec(engine::STALL_PARAMS, n).default } else { get(n) })
}

/// The piston engine's default stall and start parameters.
pub fn stall_defaults() -> StallParams {
    stall_from_lookup(|n| spec(STALL_PARAMS, n).default).expect("the defaults are valid")
}

pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "bore",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.120,
        min: 0.01,
        max: 1.0,
        integer: false,
        description: "Cylinder bore",
    },
    ParamSpec {
        name: "stroke",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.140,
        min: 0.01,
        max: 2.0,
        integer: false,
        description: "Piston stroke (twice the crank radius)",
    },
    ParamSpec {
        name: "rod",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.240,
        min: 0.01,
        max: 5.0,
        integer: false,
        description: "Connecting-rod length (centre to centre)",
    },
    ParamSpec {
        name: "compression_ratio",
        unit: "1",
        display_unit: None,
        default: 17.0,
        min: 2.0,
        max: 40.0,
        integer: false,
        description: "Geometric compression ratio",
    },
    ParamSpec {
        name: "p_intake",
        unit: "Pa",
        display_unit: Some("bar"),
        default: 2.2e5,
        min: 1e4,
        max: 1e7,
        integer: false,
        description: "Intake (boost) pressure, absolute; the exhaust stroke is at the same pressure",
    },
    ParamSpec {
        name: "p_crankcase",
        unit: "Pa",
        display_unit: Some("bar"),
        default: 1.0e5,
        min: 0.0,
        max: 1e6,
        integer: false,
        description: "Crankcase pressure under the piston",
    },
    ParamSpec {
        name: "n_poly",
        unit: "1",
        display_unit: None,
        default: 1.35,
        min: 1.0,
        max: 1.7,
        integer: false,
        description: "Polytropic exponent of compression and expansion",
    },
    ParamSpec {
        name: "soc",
        unit: "rad",
        display_unit: Some("deg"),
        default: -4.0 * DEG,
        min: -60.0 * DEG,
        max: 60.0 * DEG,
        integer: false,
        description: "Start of combustion relative to firing TDC (negative: before TDC)",
    },
    ParamSpec {
        name: "burn_duration",
        unit: "rad",
        display_unit: Some("deg"),
        default: 55.0 * DEG,
        min: 1.0 * DEG,
        max: 180.0 * DEG,
        integer: false,
        description: "Combustion duration of the Wiebe heat release",
    },
    ParamSpec {
        name: "wiebe_a",
        unit: "1",
        display_unit: None,
        default: 6.908,
        min: 0.1,
        max: 20.0,
        integer: false,
        description: "Wiebe efficiency parameter a",
    },
    ParamSpec {
        name: "wiebe_m",
        unit: "1",
        display_unit: None,
        default: 1.5,
        min: 0.0,
        max: 10.0,
        integer: false,
        description: "Wiebe shape factor m",
    },
    ParamSpec {
        name: "m_osc",
        unit: "kg",
        display_unit: None,
        default: 3.0,
        min: 0.0,
        max: 1e3,
        integer: false,
        description: "Oscillating mass per cylinder (piston, pin, rings, small end of the rod)",
    },
    ParamSpec {
        name: "fuel_filter_time",
        unit: "s",
        display_unit: Some("ms"),
        default: 0.02,
        min: 1e-4,
        max: 10.0,
        integer: false,
        description: "Time constant of the low-pass filter on the speed the fuel metering and governors see",
    },
    ParamSpec {
        name: "J_throw",
        unit: "kg.m2",
        display_unit: None,
        default: 0.15,
        min: 1e-5,
        max: 1e3,
        integer: false,
        description: "Inertia of each crank throw with the rotating part of its rods",
    },
    ParamSpec {
        name: "J_damper",
        unit: "kg.m2",
        display_unit: None,
        default: 0.3,
        min: 1e-5,
        max: 1e3,
        integer: false,
        description: "Torsional damper ring inertia",
    },
    ParamSpec {
        name: "J_flywheel",
        unit: "kg.m2",
        display_unit: None,
        default: 2.6,
        min: 1e-5,
        max: 1e4,
        integer: false,
        description: "Flywheel inertia",
    },
    ParamSpec {
        name: "c_crank",
        unit: "N.m/rad",
        display_unit: None,
        default: 1.5e6,
        min: 1.0,
        max: 1e10,
        integer: false,
        description: "Torsional stiffness of each crank section between throws",
    },
    ParamSpec {
        name: "k_crank",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 5.0,
        min: 0.0,
        max: 1e6,
        integer: false,
        description: "Damping of each crank section",
    },
    ParamSpec {
        name: "c_flywheel",
        unit: "N.m/rad",
        display_unit: None,
        default: 2.0e6,
        min: 1.0,
        max: 1e10,
        integer: false,
        description: "Torsional stiffness from the last throw to the flywheel",
    },
    ParamSpec {
        name: "k_flywheel",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 5.0,
        min: 0.0,
        max: 1e6,
        integer: false,
        description: "Damping from the last throw to the flywheel",
    },
    ParamSpec {
        name: "c_damper",
        unit: "N.m/rad",
        display_unit: None,
        default: 4.0e5,
        min: 1.0,
        max: 1e10,
        integer: false,
        description: "Stiffness of the torsional damper's elastic element",
    },
    ParamSpec {
        name: "k_damper",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 100.0,
        min: 0.0,
        max: 1e6,
        integer: false,
        description: "Damping of the torsional damper",
    },
    ParamSpec { default: 650.0 * RPM, min: -1e4, max: 1e4, description: "Initial speed of every body", ..W_START },
    ParamSpec {
        default: 5e-5,
        max: 1e-2,
        description: "Internal step (keep it below about 1 deg of crank angle at the highest speed)",
        ..SOLVER_PARAMS[0]
    },
];

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "u", unit: "1", display_unit: Some("%"), description: "Throttle (fuel demand) 0..1" },
    SignalSpec { name: "T_out", unit: "N.m", display_unit: None, description: "Load torque at the flywheel" },
    SignalSpec {
        name: "start",
        unit: "1",
        display_unit: None,
        description: "Starter: 1 cranks a stopped engine (from 0.5), 0 releases it",
    },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Flywheel speed" },
    SignalSpec { name: "phi", unit: "rad", display_unit: Some("deg"), description: "Flywheel angle" },
    SignalSpec {
        name: "T",
        unit: "N.m",
        display_unit: None,
        description: "Crank torque into the flywheel (last crank section)",
    },
    SignalSpec { name: "T_cyl", unit: "N.m", display_unit: None, description: "Sum of the cylinder torques" },
    SignalSpec { name: "P", unit: "W", display_unit: Some("kW"), description: "Power into the flywheel T·w" },
    SignalSpec {
        name: "running",
        unit: "1",
        display_unit: None,
        description: "1 while the engine runs, 0 when stopped",
    },
];
