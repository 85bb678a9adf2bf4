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

/// The type of an exposed value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
}

/// One value the assembly exposes (an FMU output).
#[derive(Clone, Debug, PartialEq)]
pub struct OutputDef {
    pub name: String,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub ty: ValueType,
}

/// A parameter value of a block by name (the block's own parameters).
pub type Value<'a> = &'a dyn Fn(&str) -> f64;

/// One block type: everything the assembly needs to know of it, declared in one place.
pub struct KindSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub params: Vec<ParamSpec>,
    pub strings: &'static [StringParam],
    pub ports: &'static [PortSpec],
    pub signals: &'static [SignalDef],
    /// The parameters holding the inertias of the block's mass flanges, by local body
    /// ([`PortKind::Mass`]).
    pub inertias: &'static [&'static str],
    /// The block's outputs, named `block.output`, from its parameter values.
    pub outputs: fn(block: &str, value: Value) -> Vec<OutputDef>,
}

fn real(block: &str, name: &str, unit: &'static str, display_unit: Option<&'static str>, d: &str) -> OutputDef {
    OutputDef { name: format!("{block}.{name}"), unit, display_unit, description: d.to_string(), ty: ValueType::Real }
}

fn integer(block: &str, name: &str, d: &str) -> OutputDef {
    OutputDef {
        name: format!("{block}.{name}"),
        unit: "1",
        display_unit: None,
        description: d.into(),
        ty: ValueType::Integer,
    }
}

fn no_outputs(_: &str, _: Value) -> Vec<OutputDef> {
    vec![]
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

/// The catalog of block types: one constructor each. A kind's name is the `name` of its
/// `KindSpec`, so the catalog, the names a description may use and the interface cannot disagree.
const CATALOG: &[fn() -> KindSpec] =
    &[inertia, shaft, torque, engine, clutch, gearbox_7r, gearbox_5r, gearbox_1, differential, wheel, vehicle, control];

/// The block type called `name`.
pub fn kind(name: &str) -> Option<KindSpec> {
    CATALOG.iter().map(|make| make()).find(|k| k.name == name)
}

/// The names of the block types a description can use, in catalog order.
pub fn kind_names() -> Vec<&'static str> {
    CATALOG.iter().map(|make| make().name).collect()
}

fn inertia() -> KindSpec {
    KindSpec {
        name: "inertia",
        description: "Rigid rotating mass (eq. 2)",
        params: crate::inertia::PARAMS[..2].to_vec(),
        strings: &[],
        ports: P_INERTIA,
        signals: &[],
        inertias: &["J"],
        outputs: |n, _| vec![real(n, "w", "rad/s", Some("rpm"), "Speed"), real(n, "phi", "rad", Some("deg"), "Angle")],
    }
}

fn shaft() -> KindSpec {
    KindSpec {
        name: "shaft",
        description: "Torsional shaft (eq. 1)",
        params: crate::shaft::PARAMS.to_vec(),
        strings: &[],
        ports: P_SHAFT,
        signals: &[],
        inertias: &[],
        outputs: |n, _| {
            vec![real(n, "T", "N.m", None, "Shaft torque (eq. 1)"), real(n, "twist", "rad", Some("deg"), "Twist")]
        },
    }
}

fn torque() -> KindSpec {
    KindSpec {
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
        inertias: &[],
        outputs: no_outputs,
    }
}

fn engine() -> KindSpec {
    KindSpec {
        name: "engine",
        description: "Engine: external characteristic with idle and maximum-speed governors",
        params: crate::engine::PARAMS
            .iter()
            .filter(|p| p.name != "phi_start")
            .copied()
            .chain(crate::engine::TABLE_PARAMS.iter().copied())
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
        inertias: &["J"],
        outputs: |n, _| {
            vec![
                real(n, "speed", "rad/s", Some("rpm"), "Engine speed"),
                real(n, "torque", "N.m", None, "Engine torque with the governors"),
                real(n, "power", "W", Some("kW"), "Engine power"),
            ]
        },
    }
}

fn clutch() -> KindSpec {
    KindSpec {
        name: "clutch",
        description: "Dry friction clutch, Karnopp stick-slip",
        params: crate::clutch::PARAMS.to_vec(),
        strings: &[],
        ports: P_TWO,
        signals: &[SignalDef {
            name: "engagement",
            unit: "1",
            description: "Engagement 0 (open) .. 1 (closed)",
            default: 1.0,
            command: Command::Clutch,
        }],
        inertias: &["J_1", "J_2"],
        outputs: |n, _| {
            vec![
                real(n, "slip", "rad/s", Some("rpm"), "Slip speed, driving minus driven side"),
                real(n, "torque", "N.m", None, "Transmitted torque"),
                integer(n, "stuck", "1 when stuck, 0 when slipping or open"),
            ]
        },
    }
}

fn gearbox(name: &'static str, params: &[ParamSpec]) -> KindSpec {
    KindSpec {
        name,
        description: "Transmission",
        params: params.to_vec(),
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
        inertias: &["J_in", "J_out"],
        outputs: |n, _| {
            vec![
                integer(n, "gear", "Engaged gear (-1 reverse, 0 neutral)"),
                real(n, "speed_in", "rad/s", Some("rpm"), "Input shaft speed"),
                real(n, "speed_out", "rad/s", Some("rpm"), "Output shaft speed"),
            ]
        },
    }
}

fn gearbox_7r() -> KindSpec {
    gearbox("gearbox_7r", crate::gearbox::PARAMS_7R)
}

fn gearbox_5r() -> KindSpec {
    gearbox("gearbox_5r", crate::gearbox::PARAMS_5R)
}

fn gearbox_1() -> KindSpec {
    gearbox("gearbox_1", crate::gearbox::PARAMS_1)
}

fn differential() -> KindSpec {
    KindSpec {
        name: "differential",
        description: "Differential / transfer case (eqs. 3-4) with lock",
        params: crate::differential::PARAMS.to_vec(),
        strings: &[],
        ports: P_DIFF,
        signals: &[SignalDef {
            name: "lock",
            unit: "1",
            description: "Lock 0 (open) .. 1 (closed)",
            default: 0.0,
            command: Command::Lock,
        }],
        inertias: &["J_in", "J_l", "J_r"],
        outputs: |n, _| {
            vec![
                real(n, "speed_left", "rad/s", Some("rpm"), "Left output speed"),
                real(n, "speed_right", "rad/s", Some("rpm"), "Right output speed"),
            ]
        },
    }
}

fn wheel() -> KindSpec {
    KindSpec {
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
        inertias: &["J"],
        outputs: |n, _| {
            vec![
                real(n, "speed", "rad/s", Some("rpm"), "Wheel speed"),
                real(n, "Fx", "N", Some("kN"), "Longitudinal tire force"),
                real(n, "slip", "1", Some("%"), "Transient longitudinal slip"),
                real(n, "Fz", "N", Some("kN"), "Vertical tire load"),
                real(n, "brake_torque", "N.m", None, "Brake torque"),
            ]
        },
    }
}

fn vehicle() -> KindSpec {
    KindSpec {
        name: "vehicle",
        description: "Longitudinal dynamics (eq. 5), 1-3 axles",
        params: crate::longitudinal::PARAMS.to_vec(),
        strings: &[],
        ports: &[],
        signals: &[SignalDef {
            name: "slope",
            unit: "rad",
            description: "Road slope (positive uphill)",
            default: 0.0,
            command: Command::Slope,
        }],
        inertias: &[],
        outputs: |n, value| {
            let mut v = vec![
                real(n, "speed", "m/s", Some("km/h"), "Vehicle speed"),
                real(n, "distance", "m", None, "Distance travelled"),
                real(n, "acceleration", "m/s2", None, "Longitudinal acceleration"),
            ];
            for a in 1..=value("axles") as usize {
                v.push(real(
                    n,
                    &format!("axle[{a}].Fz"),
                    "N",
                    Some("kN"),
                    &format!("Vertical load of axle {a}: the sum of the loads its tires used in the last step"),
                ));
            }
            v
        },
    }
}

fn control() -> KindSpec {
    KindSpec {
        name: "control",
        description: "Driver and shift logic (paper §4)",
        params: crate::control::PARAMS.to_vec(),
        strings: &[],
        ports: &[],
        signals: &[],
        inertias: &[],
        outputs: |n, _| vec![integer(n, "phase", "Phase of the control sequence")],
    }
}
