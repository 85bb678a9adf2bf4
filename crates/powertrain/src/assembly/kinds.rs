//! The block types a description can use: their parameters, ports and input signals.

use crate::params::ParamSpec;

/// What a port of a block is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PortKind {
    /// A flange of a mass block: local body index. Two mass flanges joined directly are one rigid
    /// body (their inertias add).
    Mass(usize),
    /// An end of a compliance block (shaft) or a torque source; it must meet a mass flange.
    End(usize),
}

#[derive(Clone, Copy, Debug)]
pub struct PortSpec {
    pub name: &'static str,
    pub kind: PortKind,
    pub optional: bool,
}

/// Which command of the control block (or of the vehicle FMU's external inputs) drives a signal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    Throttle,
    Clutch,
    Gear,
    Range,
    Brake,
    Lock,
    Slope,
    /// Not a vehicle command: constant unless the description gives a source.
    None,
}

/// An input signal of a block.
#[derive(Clone, Copy, Debug)]
pub struct SignalDef {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// Value when nothing drives it.
    pub default: f64,
    pub command: Command,
}

/// A string parameter (a file name).
#[derive(Clone, Copy, Debug)]
pub struct StringParam {
    pub name: &'static str,
    pub default: &'static str,
    pub description: &'static str,
}

pub struct KindSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub params: Vec<ParamSpec>,
    pub strings: &'static [StringParam],
    pub ports: &'static [PortSpec],
    pub signals: &'static [SignalDef],
}

const fn mass(name: &'static str, body: usize) -> PortSpec {
    PortSpec { name, kind: PortKind::Mass(body), optional: false }
}
const fn end(name: &'static str, i: usize) -> PortSpec {
    PortSpec { name, kind: PortKind::End(i), optional: false }
}

const P_INERTIA: &[PortSpec] = &[mass("a", 0), PortSpec { name: "b", kind: PortKind::Mass(0), optional: true }];
const P_SHAFT: &[PortSpec] = &[end("a", 0), end("b", 1)];
const P_TORQUE: &[PortSpec] = &[end("flange", 0)];
const P_ENGINE: &[PortSpec] = &[mass("flange", 0)];
const P_TWO: &[PortSpec] = &[mass("in", 0), mass("out", 1)];
const P_DIFF: &[PortSpec] = &[mass("in", 0), mass("left", 1), mass("right", 2)];
const P_WHEEL: &[PortSpec] = &[PortSpec { name: "hub", kind: PortKind::Mass(0), optional: true }];

pub const WHEEL_PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "J",
        unit: "kg.m2",
        display_unit: None,
        default: 14.0,
        min: 1e-6,
        max: 1e4,
        description: "Inertia of wheel, tire and brake disc",
    },
    ParamSpec {
        name: "r_e",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.52,
        min: 0.05,
        max: 3.0,
        description: "Effective rolling radius",
    },
    ParamSpec {
        name: "axle",
        unit: "1",
        display_unit: None,
        default: 1.0,
        min: 1.0,
        max: 3.0,
        description: "Axle the wheel is on (1 = front)",
    },
    ParamSpec {
        name: "brake.mu",
        unit: "1",
        display_unit: None,
        default: 0.4,
        min: 0.0,
        max: 2.0,
        description: "Brake pad friction coefficient",
    },
    ParamSpec {
        name: "brake.R_m",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.18,
        min: 1e-3,
        max: 2.0,
        description: "Brake mean friction radius",
    },
    ParamSpec {
        name: "brake.surfaces",
        unit: "1",
        display_unit: None,
        default: 2.0,
        min: 1.0,
        max: 20.0,
        description: "Brake friction surfaces",
    },
    ParamSpec {
        name: "brake.F_max",
        unit: "N",
        display_unit: Some("kN"),
        default: 70000.0,
        min: 0.0,
        max: 1e7,
        description: "Brake clamp force at full demand",
    },
];

pub const TORQUE_PARAMS: &[ParamSpec] = &[];

/// The catalog of block types.
pub fn kind(name: &str) -> Option<KindSpec> {
    use crate::{clutch, differential, engine, gearbox, inertia, longitudinal, shaft};
    let k = match name {
        "inertia" => KindSpec {
            name: "inertia",
            description: "Rigid rotating mass (eq. 2)",
            params: inertia::PARAMS[..2].to_vec(),
            strings: &[],
            ports: P_INERTIA,
            signals: &[],
        },
        "shaft" => KindSpec {
            name: "shaft",
            description: "Torsional shaft (eq. 1)",
            params: shaft::PARAMS.to_vec(),
            strings: &[],
            ports: P_SHAFT,
            signals: &[],
        },
        "torque" => KindSpec {
            name: "torque",
            description: "External torque on a flange",
            params: TORQUE_PARAMS.to_vec(),
            strings: &[],
            ports: P_TORQUE,
            signals: &[SignalDef {
                name: "torque",
                unit: "N.m",
                description: "Torque driving the flange",
                default: 0.0,
                command: Command::None,
            }],
        },
        "engine" => KindSpec {
            name: "engine",
            description: "Engine: external characteristic with idle and maximum-speed governors",
            params: engine::PARAMS
                .iter()
                .filter(|p| p.name != "phi_start")
                .copied()
                .chain(engine::TABLE_PARAMS.iter().copied())
                .collect(),
            strings: &[],
            ports: P_ENGINE,
            signals: &[SignalDef {
                name: "throttle",
                unit: "1",
                description: "Throttle 0..1",
                default: 0.0,
                command: Command::Throttle,
            }],
        },
        "clutch" => KindSpec {
            name: "clutch",
            description: "Dry friction clutch, Karnopp stick-slip",
            params: clutch::PARAMS.to_vec(),
            strings: &[],
            ports: P_TWO,
            signals: &[SignalDef {
                name: "engagement",
                unit: "1",
                description: "Engagement 0 (open) .. 1 (closed)",
                default: 1.0,
                command: Command::Clutch,
            }],
        },
        "gearbox_7r" | "gearbox_5r" | "gearbox_1" => KindSpec {
            name: match name {
                "gearbox_7r" => "gearbox_7r",
                "gearbox_5r" => "gearbox_5r",
                _ => "gearbox_1",
            },
            description: "Transmission",
            params: match name {
                "gearbox_7r" => gearbox::PARAMS_7R.to_vec(),
                "gearbox_5r" => gearbox::PARAMS_5R.to_vec(),
                _ => gearbox::PARAMS_1.to_vec(),
            },
            strings: &[],
            ports: P_TWO,
            signals: &[
                SignalDef {
                    name: "gear",
                    unit: "1",
                    description: "Gear: -1 reverse, 0 neutral, 1..n",
                    default: 1.0,
                    command: Command::Gear,
                },
                SignalDef {
                    name: "range",
                    unit: "1",
                    description: "Range: 0 normal, 1 reduced",
                    default: 0.0,
                    command: Command::Range,
                },
            ],
        },
        "differential" => KindSpec {
            name: "differential",
            description: "Differential / transfer case (eqs. 3-4) with lock",
            params: differential::PARAMS.to_vec(),
            strings: &[],
            ports: P_DIFF,
            signals: &[SignalDef {
                name: "lock",
                unit: "1",
                description: "Lock 0 (open) .. 1 (closed)",
                default: 0.0,
                command: Command::Lock,
            }],
        },
        "wheel" => KindSpec {
            name: "wheel",
            description: "Wheel with Magic Formula tire and disc brake",
            params: WHEEL_PARAMS.to_vec(),
            strings: &[StringParam {
                name: "tire",
                default: "315_80R22.5_pac2002.tir",
                description: "Tire property file (.tir, PAC2002), relative to the description",
            }],
            ports: P_WHEEL,
            signals: &[SignalDef {
                name: "brake",
                unit: "1",
                description: "Brake demand 0..1",
                default: 0.0,
                command: Command::Brake,
            }],
        },
        "vehicle" => KindSpec {
            name: "vehicle",
            description: "Longitudinal dynamics (eq. 5), 1-3 axles",
            params: longitudinal::PARAMS.to_vec(),
            strings: &[],
            ports: &[],
            signals: &[SignalDef {
                name: "slope",
                unit: "rad",
                description: "Road slope (positive uphill)",
                default: 0.0,
                command: Command::Slope,
            }],
        },
        "control" => KindSpec {
            name: "control",
            description: "Driver and shift logic (paper §4)",
            params: crate::control::PARAMS.to_vec(),
            strings: &[],
            ports: &[],
            signals: &[],
        },
        _ => return None,
    };
    Some(k)
}

pub const KIND_NAMES: &[&str] = &[
    "inertia",
    "shaft",
    "torque",
    "engine",
    "clutch",
    "gearbox_7r",
    "gearbox_5r",
    "gearbox_1",
    "differential",
    "wheel",
    "vehicle",
    "control",
];
