//! The Brake block (disc brake, paper §2.7) as an FMU: a wheel inertia with the brake.

use super::{advance, friction_torque, reals, spec_vrs, METHOD, SOLVER_NOTE};
use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::brake::{self, BrakeHandle, BrakeParams};
use powertrain::elements::{Network, NetworkBuilder};
use powertrain::params::{spec, ParamSpec, SignalSpec, SOLVER_PARAMS};
use powertrain::solver::{ElementId, Mode, Ports};
use std::sync::Arc;

pub const WHEEL_PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "J",
        unit: "kg.m2",
        display_unit: None,
        default: 14.0,
        min: 1e-6,
        max: 1e4,
        description: "Inertia of the braked wheel (wheel, tire and brake disc)",
    },
    ParamSpec {
        name: "w_start",
        unit: "rad/s",
        display_unit: Some("rpm"),
        default: 0.0,
        min: -1e5,
        max: 1e5,
        description: "Initial wheel speed",
    },
    ParamSpec {
        name: "phi_start",
        unit: "rad",
        display_unit: Some("deg"),
        default: 0.0,
        min: -1e9,
        max: 1e9,
        description: "Initial wheel angle",
    },
];

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec {
        name: "T_drive",
        unit: "N.m",
        display_unit: None,
        description: "Net torque driving the wheel (drive minus road load), positive forward",
    },
    SignalSpec {
        name: "demand",
        unit: "1",
        display_unit: Some("%"),
        description: "Brake demand 0..1: clamp force = demand·F_max",
    },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Wheel speed" },
    SignalSpec { name: "phi", unit: "rad", display_unit: Some("deg"), description: "Wheel angle" },
    SignalSpec {
        name: "T_b",
        unit: "N.m",
        display_unit: None,
        description: "Brake torque acting on the wheel at the current inputs, positive against forward rotation",
    },
];

pub const EQUATIONS: &str = "\
J·dω/dt = T_drive − T_b,      dφ/dt = ω
T_max = μ·F·R_m·N,            F = demand·F_max
rotating:    T_b = T_max·sign(ω)                  (against the rotation)
standstill:  T_b = T_drive  while |T_drive| ≤ T_max (held, never driven backwards)";

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "Brake",
        "Disc brake on a wheel inertia: T_b = mu·F·R_m·N against the rotation, holding at standstill (Kučera & Píštěk §2.7)",
        &iface::doc(
            "Brake (disc)",
            EQUATIONS,
            &format!(
                "A mass block: the wheel inertia J with a disc brake to the ground. \
                 <code>T_drive</code> drives the wheel (positive forward), <code>demand</code> \
                 sets the clamp force; it gives the wheel speed and angle. The brake is a Karnopp \
                 friction coupling to the ground: while the wheel turns it brakes with the full \
                 torque against the rotation; when the wheel stops within an internal step it \
                 locks (it never drives the wheel backwards) and holds it as long as the torque \
                 needed stays below μ·F·R_m·N. <code>T_b</code> is the brake torque at the \
                 current inputs, positive against forward rotation (direct feedthrough from \
                 T_drive and demand); <code>w</code>, <code>phi</code> are states. {SOLVER_NOTE}"
            ),
        ),
    );
    iface::params(&mut b, WHEEL_PARAMS);
    iface::params(&mut b, brake::PARAMS);
    iface::params(&mut b, SOLVER_PARAMS);
    for s in INPUTS {
        iface::input(&mut b, s, 0.0);
    }
    for s in OUTPUTS {
        let deps: &[&str] = if s.name == "T_b" { &["T_drive", "demand"] } else { &[] };
        iface::output(&mut b, s, deps);
    }
    b.default_experiment(0.0, 1.0, Some(1e-3));
    iface::fmu_state(&mut b);
    b.build()
}

#[derive(Clone)]
struct Sim {
    net: Network,
    brake: BrakeHandle,
    drive: ElementId,
}

#[derive(Clone)]
struct BrakeFmu {
    wheel: [u32; 3],
    params: Vec<u32>,
    step: u32,
    t_drive: u32,
    demand: u32,
    out: [u32; 3],
    sim: Option<Sim>,
}

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    let [step, t_drive, demand] = iface::vrs(info, ["internal_step", "T_drive", "demand"])?;
    Ok(Box::new(BrakeFmu {
        wheel: iface::vrs(info, ["J", "w_start", "phi_start"])?,
        params: spec_vrs(info, brake::PARAMS)?,
        step,
        t_drive,
        demand,
        out: iface::vrs(info, ["w", "phi", "T_b"])?,
        sim: None,
    }))
}

impl BrakeFmu {
    fn build(&self, v: &Values) -> Result<Sim, String> {
        let p = BrakeParams::from_values(&reals(v, &self.params))?;
        let [j, w0, phi0] = [0, 1, 2].map(|i| WHEEL_PARAMS[i].check(v.real(self.wheel[i])));
        let step = spec(SOLVER_PARAMS, "internal_step").check(v.real(self.step))?;
        let mut b = NetworkBuilder::new();
        let wheel = b.body("wheel", j?, w0?, phi0?);
        let brake = BrakeHandle::add(&mut b, "brake", p, wheel);
        let drive = b.torque("T_drive", Ports::one(wheel, 1.0));
        let mut net = b.build(step, METHOD)?;
        brake.set_demand(&mut net, v.real(self.demand));
        net.settle_modes();
        Ok(Sim { net, brake, drive })
    }

    fn write_outputs(&self, v: &mut Values) {
        let Some(s) = &self.sim else { return };
        let (net, br) = (&s.net, &s.brake);
        let w = net.speed(br.wheel);
        let t_max = br.params.torque(v.real(self.demand));
        let mode = net.coupling(br.coupling).map(|c| c.mode).unwrap_or(Mode::Free);
        let t_b = friction_torque(mode, w, t_max, t_max, v.real(self.t_drive));
        v.set_real(self.out[0], w);
        v.set_real(self.out[1], net.angle(br.wheel));
        v.set_real(self.out[2], t_b);
    }
}

impl Model for BrakeFmu {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.sim = self.build(v).ok();
        self.write_outputs(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.sim = Some(self.build(v)?);
        self.write_outputs(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _time: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        let (t_drive, demand, internal) = (v.real(self.t_drive), v.real(self.demand), v.real(self.step));
        // Refuse a step with too many substeps before changing anything.
        powertrain::params::checked_substeps(h, internal)?;
        let s = self.sim.as_mut().ok_or("the model is not initialized")?;
        s.net.set_torque(s.drive, t_drive);
        s.brake.set_demand(&mut s.net, demand);
        advance(&mut s.net, h, internal)?;
        self.write_outputs(v);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), String> {
        iface::save_network(b"BRKE", self.sim.as_ref().map(|m| &m.net), out)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), String> {
        self.sim = iface::restore_network(b"BRKE", bytes, || self.build(v), |m| &mut m.net)?;
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
