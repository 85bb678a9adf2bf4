//! The kinds that are the assembly's own rather than a block of the library: an external torque
//! on a flange, the vehicle body (longitudinal dynamics, eq. 5, with its road loads), a wheel
//! (Magic Formula tire and disc brake on one wheel body) and the control block. The assembly
//! reads them through their [`Role`]s: the tire loads come from the vehicle body, the control
//! block's commands drive every other block.

use super::build::{Assembly, Commands};
use super::kinds::{
    end, integer, real, BlockRuntime, Category, Change, Command, KindSpec, Place, PortKind, PortSpec, Role, SignalDef,
    StringParam,
};
use crate::brake::{BrakeHandle, BrakeParams};
use crate::control::{ControlParams, Controller};
use crate::elements::{Block, Network};
use crate::longitudinal::{Odometer, RoadLoad, VehicleParams};
use crate::params::{ParamSpec, SignalSpec};
use crate::solver::{BodyId, Coupling, ElementId, Mode, Ports};
use crate::tire::{MfLongitudinal, TirFile, TireElement};

/// The inertia of a wheel (a description's and the Tire FMU's).
pub const WHEEL_J: ParamSpec = ParamSpec {
    name: "J",
    unit: "kg.m2",
    display_unit: None,
    default: 14.0,
    min: 1e-6,
    max: 1e4,
    integer: false,
    description: "Inertia of wheel, tire and brake disc",
};

/// The effective rolling radius of a wheel (a description's and the Tire FMU's).
pub const WHEEL_R_E: ParamSpec = ParamSpec {
    name: "r_e",
    unit: "m",
    display_unit: Some("mm"),
    default: 0.52,
    min: 0.05,
    max: 3.0,
    integer: false,
    description: "Effective rolling radius",
};

/// A wheel FMU's speed and angle outputs (the Brake's and the Tire's).
pub const WHEEL_SPEED: SignalSpec =
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Wheel speed" };
pub const WHEEL_ANGLE: SignalSpec =
    SignalSpec { name: "phi", unit: "rad", display_unit: Some("deg"), description: "Wheel angle" };

pub const WHEEL_PARAMS: &[ParamSpec] = &[
    WHEEL_J,
    WHEEL_R_E,
    ParamSpec {
        name: "axle",
        unit: "1",
        display_unit: None,
        default: 1.0,
        min: 1.0,
        max: 3.0,
        integer: true,
        description: "Axle the wheel is on (1 = front)",
    },
    ParamSpec {
        name: "brake.mu",
        unit: "1",
        display_unit: None,
        default: 0.4,
        min: 0.0,
        max: 2.0,
        integer: false,
        description: "Brake pad friction coefficient",
    },
    ParamSpec {
        name: "brake.R_m",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.18,
        min: 1e-3,
        max: 2.0,
        integer: false,
        description: "Brake mean friction radius",
    },
    ParamSpec {
        name: "brake.surfaces",
        unit: "1",
        display_unit: None,
        default: 2.0,
        min: 1.0,
        max: 20.0,
        integer: true,
        description: "Brake friction surfaces",
    },
    ParamSpec {
        name: "brake.F_max",
        unit: "N",
        display_unit: Some("kN"),
        default: 70000.0,
        min: 0.0,
        max: 1e7,
        integer: false,
        description: "Brake clamp force at full demand",
    },
];

pub const TORQUE_PARAMS: &[ParamSpec] = &[];

/// An external torque on a flange, set by its signal.
pub fn torque() -> KindSpec {
    KindSpec {
        name: "torque",
        description: "External torque on a flange",
        params: TORQUE_PARAMS.to_vec(),
        strings: &[],
        ports: const { &[end("flange", 0)] },
        signals: &[SignalDef {
            name: "torque",
            unit: "N.m",
            description: "Torque driving the flange",
            default: 0.0,
            command: Command::None,
        }],
        inertias: &[],
        // The motion of the flange it drives: with its torque an FMU input, the block is a
        // mechanical port of the assembly (torque in, speed and angle out), as a sub-assembly
        // of an SSP has at each shaft it is cut through (`fmu-build --ssp`).
        outputs: |n, _| {
            vec![
                real(n, "w", "rad/s", Some("rpm"), "Speed of the driven flange"),
                real(n, "phi", "rad", Some("deg"), "Angle of the driven flange"),
            ]
        },
        place: |p| {
            let flange = p.end(0, "its flange must meet a mass flange")?;
            let element = p.builder.torque(p.name, Ports::one(flange, 1.0));
            p.tag(element, Category::External);
            Ok(Box::new(ExternalTorque { element, flange }))
        },
    }
}

#[derive(Clone, Debug)]
struct ExternalTorque {
    element: ElementId,
    flange: BodyId,
}

impl BlockRuntime for ExternalTorque {
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        put(a.network().speed(self.flange));
        put(a.network().angle(self.flange));
    }
    fn set_signal(&mut self, _: usize, value: f64, net: &mut Network, _: &mut Commands) {
        net.set_torque(self.element, value);
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}

/// A wheel: wheel body, Magic Formula tire to the vehicle body and disc brake to the ground.
pub fn wheel() -> KindSpec {
    KindSpec {
        name: "wheel",
        description: "Wheel with Magic Formula tire and disc brake",
        params: WHEEL_PARAMS.to_vec(),
        strings: &[StringParam {
            name: "tire",
            default: "315_80R22.5_pac2002.tir",
            description: "Tire property file (.tir, PAC2002), relative to the description",
        }],
        ports: &[PortSpec { name: "hub", kind: PortKind::Mass(0), optional: true }],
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
        place: place_wheel,
    }
}

fn place_wheel(p: &mut Place) -> crate::error::Result<Box<dyn BlockRuntime>> {
    let (vp, vbody) = p.vehicle.expect("checked: a vehicle exists");
    let axle = p.value("axle");
    if axle.fract() != 0.0 || axle as usize > vp.axle_count() {
        return Err(p.error(format!(
            "parameter 'axle' = {axle} must be a whole number in [1, {}] (the vehicle's axles)",
            vp.axle_count()
        )));
    }
    let axle = axle as usize - 1;
    p.wheels_per_axle[axle] += 1;
    let file = &p.strings[0];
    let text = (p.read)(file).map_err(|e| p.error(e))?;
    let tir = TirFile::parse(&text, file).map_err(|e| p.error(e))?;
    let mf = MfLongitudinal::from_tir(&tir).map_err(|e| p.error(e))?;
    let wheel = p.body(0);
    let mut t = TireElement::new(wheel, vbody, p.value("r_e"), mf);
    t.fz = vp.axle_loads(0.0, 0.0)[axle] / 2.0;
    let tire = p.builder.block(p.name, t, 0.0);
    p.tag(tire, Category::Tire);
    let bp = BrakeParams::from_lookup(|n| p.value(&format!("brake.{n}"))).map_err(|e| p.error(e))?;
    let brake = BrakeHandle::add(p.builder, &format!("{}.brake", p.name), bp, wheel);
    p.tag(brake.coupling, Category::Brake);
    Ok(Box::new(Wheel { body: wheel, tire, brake, axle }))
}

#[derive(Clone, Debug)]
struct Wheel {
    body: BodyId,
    tire: ElementId,
    brake: BrakeHandle,
    axle: usize,
}

impl BlockRuntime for Wheel {
    fn set_signal(&mut self, _: usize, value: f64, net: &mut Network, _: &mut Commands) {
        self.brake.set_demand(net, value);
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let net = a.network();
        put(net.speed(self.body));
        put(net.element_eval(self.tire).torque[1]);
        let (slip, fz) = match net.block(self.tire) {
            Some(Block::Tire(t)) => (t.transient_slip(net.element_state(self.tire)), t.fz),
            _ => (0.0, 0.0),
        };
        put(slip);
        put(fz);
        put(self.brake.torque(net));
    }
    fn watch(&self, net: &Network) -> i64 {
        net.coupling(self.brake.coupling).is_some_and(|c| c.mode == Mode::Stuck) as i64
    }
    fn change(&self, _: i64, held: i64) -> Option<Change> {
        Some(Change::info(if held == 1 { "brake holds the wheel" } else { "brake released the wheel" }))
    }
    fn role(&self) -> Role {
        Role::Wheel { tire: self.tire, axle: self.axle, body: self.body, brake: self.brake.coupling }
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}

/// The vehicle body: its mass, and the air drag, grade and rolling resistance on it.
pub fn vehicle() -> KindSpec {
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
                real(n, "distance", "m", None, "Distance travelled (odometer: never decreases)"),
                real(
                    n,
                    "position",
                    "m",
                    None,
                    "Position along the road from the start (signed: rolling back lowers it)",
                ),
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
            v.push(real(
                n,
                "brake_torque",
                "N.m",
                None,
                "Sum of the wheels' brake torques, positive against forward rotation (negative while the brakes \
                 hold the vehicle against rolling back): the control block's brake_torque input",
            ));
            v
        },
        place: place_vehicle,
    }
}

/// The vehicle's parameters and a new body for it: made before the other blocks are placed,
/// since the wheels' tires act between their wheel and this body.
pub(super) fn vehicle_body(
    values: &dyn Fn(&str) -> f64,
    builder: &mut crate::elements::NetworkBuilder,
) -> Result<(VehicleParams, BodyId), String> {
    let p = VehicleParams::from_lookup(values)?;
    Ok((p, builder.body("vehicle", p.mass, p.v_start, 0.0)))
}

fn place_vehicle(p: &mut Place) -> crate::error::Result<Box<dyn BlockRuntime>> {
    let (params, body) = p.vehicle.expect("the vehicle body is made first");
    let air = p.builder.block(
        "air",
        RoadLoad { ports: Ports::one(body, 1.0), drag: 0.5 * params.rho_air * params.cd_a, force: 0.0 },
        0.0,
    );
    p.tag(air, Category::Air);
    let grade = p.builder.block("grade", RoadLoad { ports: Ports::one(body, 1.0), drag: 0.0, force: 0.0 }, 0.0);
    p.tag(grade, Category::Grade);
    let rolling = p.builder.coupling("rolling", Coupling::friction(Ports::one(body, 1.0)));
    p.tag(rolling, Category::Rolling);
    let odometer = p.builder.block("odometer", Odometer { ports: Ports::one(body, 1.0) }, 0.0);
    Ok(Box::new(Vehicle { body, grade, rolling, odometer, params }))
}

#[derive(Clone, Debug)]
struct Vehicle {
    body: BodyId,
    grade: ElementId,
    rolling: ElementId,
    odometer: ElementId,
    params: VehicleParams,
}

impl BlockRuntime for Vehicle {
    fn set_signal(&mut self, _: usize, alpha: f64, net: &mut Network, commands: &mut Commands) {
        if let Some(Block::Road(r)) = net.block_mut(self.grade) {
            r.force = self.params.mass * self.params.g * crate::math::sin(alpha);
        }
        let f = self.params.rolling_force(alpha);
        if let Some(c) = net.coupling_mut(self.rolling) {
            c.set_capacity(f, f);
        }
        commands.slope = alpha;
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let net = a.network();
        put(net.speed(self.body));
        put(net.element_state(self.odometer));
        put(net.angle(self.body));
        put(a.acceleration());
        // One truth for the loads: an axle with wheels reports the sum of the loads its tires
        // used in the step (set from the acceleration of the step before, see
        // Assembly::update_loads); an axle without wheels, the load the body puts on it.
        let loads = self.params.axle_loads(a.acceleration(), a.commands().slope);
        for (axle, load) in loads.iter().enumerate().take(self.params.axle_count()) {
            put(a.tire_loads_used(axle).unwrap_or(*load));
        }
        put(a.brake_torque());
    }
    fn role(&self) -> Role {
        Role::Vehicle { body: self.body, params: self.params }
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}

/// The control block: the driver and shift logic of paper §4.
pub fn control() -> KindSpec {
    KindSpec {
        name: "control",
        description: "Driver and shift logic (paper §4)",
        params: crate::control::PARAMS.to_vec(),
        strings: &[],
        ports: &[],
        signals: &[],
        inertias: &[],
        outputs: |n, _| vec![integer(n, "phase", "Phase of the control sequence")],
        place: |p| {
            let params = ControlParams::from_lookup(|n| p.value(n)).map_err(|e| p.error(e))?;
            *p.controller = Some(Controller::new(params));
            Ok(Box::new(ControlBlock))
        },
    }
}

#[derive(Clone, Debug)]
struct ControlBlock;

impl BlockRuntime for ControlBlock {
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        put(a.control_phase() as f64);
    }
    fn role(&self) -> Role {
        Role::Control
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}
