//! The Longitudinal dynamics block (paper §2.9, eq. 5) as an FMU: the vehicle body with air
//! drag, grade and rolling resistance, and the axle loads with load transfer.

use super::{advance, friction_torque, reals, spec_vrs, METHOD, SOLVER_NOTE};
use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::elements::{Block, Network, NetworkBuilder};
use powertrain::longitudinal::{self, RoadLoad, VehicleParams};
use powertrain::params::{spec, SOLVER_PARAMS};
use powertrain::solver::{Coupling, ElementId, Mode, Ports};
use std::sync::Arc;

pub const EQUATIONS: &str = "\
m·a_x = ΣF_x − F_roll − F_air − m·g·sin α                                        (5)
dv/dt = a_x,   ds/dt = v
F_air  = ½·ρ·C_d·A·v·|v|
F_roll = f_r·m·g·cos α·sign(v)     (at standstill it holds the vehicle up to f_r·m·g·cos α)
F_z,rear·L = m·g·cos α·x_cg + m·(a_x + g·sin α)·h_cg,    F_z,front = m·g·cos α − F_z,rear
2 axles: L = x_axle_2;  3 axles: the rear bogie at L = (x_axle_2 + x_axle_3)/2 shares F_z,rear equally
1 axle:  F_z = m·g·cos α";

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "LongitudinalDynamics",
        "Vehicle body with air drag, grade and rolling resistance, and axle loads with load transfer (Kučera & Píštěk eq. 5)",
        &iface::doc(
            "Longitudinal dynamics (eq. 5)",
            EQUATIONS,
            &format!(
                "A mass block: the vehicle body of mass m (speed v, position = distance \
                 travelled) takes the sum of the tire forces <code>Fx_total</code> (positive \
                 forward) and the road slope α (<code>slope</code>, positive uphill) and gives \
                 speed, distance, acceleration and the vertical load of each axle. Rolling \
                 resistance is a friction coupling to the ground, so it never pushes a standing \
                 vehicle backwards. <code>axle[k].Fz</code> is the load of the whole axle k \
                 (share it among its wheels); axles beyond <code>axles</code> carry 0. \
                 <code>v</code>, <code>distance</code> are states; <code>a</code> and the axle \
                 loads are computed at the current inputs (direct feedthrough from Fx_total and \
                 slope). {SOLVER_NOTE}"
            ),
        ),
    );
    iface::params(&mut b, longitudinal::PARAMS);
    iface::params(&mut b, SOLVER_PARAMS);
    b.real("Fx_total", "Sum of the longitudinal tire forces on the vehicle, positive forward")
        .input()
        .unit("N")
        .display_unit("kN")
        .start(0.0);
    b.real("slope", "Road slope angle, positive uphill").input().unit("rad").display_unit("deg").start(0.0);
    b.real("v", "Vehicle speed").output().unit("m/s").display_unit("km/h").depends_on(&[]);
    b.real("distance", "Distance travelled").output().unit("m").depends_on(&[]);
    let direct = ["Fx_total", "slope"];
    b.real("a", "Vehicle acceleration at the current inputs").output().unit("m/s2").depends_on(&direct);
    for k in 1..=3 {
        b.real(&format!("axle[{k}].Fz"), &format!("Vertical load of axle {k} (0 if the vehicle has fewer axles)"))
            .output()
            .unit("N")
            .display_unit("kN")
            .depends_on(&direct);
    }
    b.default_experiment(0.0, 10.0, Some(1e-2));
    iface::fmu_state(&mut b);
    b.build()
}

#[derive(Clone)]
struct Sim {
    net: Network,
    p: VehicleParams,
    body: usize,
    drive: ElementId,
    grade: ElementId,
    rolling: ElementId,
}

impl Sim {
    fn set_inputs(&mut self, fx: f64, alpha: f64) {
        self.net.set_torque(self.drive, fx);
        if let Some(Block::Road(r)) = self.net.block_mut(self.grade) {
            r.force = self.p.mass * self.p.g * powertrain::math::sin(alpha);
        }
        let f = self.p.rolling_force(alpha);
        if let Some(c) = self.net.coupling_mut(self.rolling) {
            c.set_capacity(f, f);
        }
    }

    /// Acceleration (m/s²) at the current state with the inputs `fx`, `alpha`.
    fn acceleration(&self, fx: f64, alpha: f64) -> f64 {
        let p = &self.p;
        let v = self.net.speed(self.body);
        let free = fx - 0.5 * p.rho_air * p.cd_a * v * v.abs() - p.mass * p.g * powertrain::math::sin(alpha);
        let f_roll = p.rolling_force(alpha);
        let mode = self.net.coupling(self.rolling).map(|c| c.mode).unwrap_or(Mode::Free);
        (free - friction_torque(mode, v, f_roll, f_roll, free)) / p.mass
    }
}

#[derive(Clone)]
struct LongitudinalFmu {
    params: Vec<u32>,
    step: u32,
    fx: u32,
    slope: u32,
    out: [u32; 6],
    sim: Option<Sim>,
}

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    let [step, fx, slope] = iface::vrs(info, ["internal_step", "Fx_total", "slope"])?;
    Ok(Box::new(LongitudinalFmu {
        params: spec_vrs(info, longitudinal::PARAMS)?,
        step,
        fx,
        slope,
        out: iface::vrs(info, ["v", "distance", "a", "axle[1].Fz", "axle[2].Fz", "axle[3].Fz"])?,
        sim: None,
    }))
}

impl LongitudinalFmu {
    fn build(&self, v: &Values) -> Result<Sim, String> {
        let p = VehicleParams::from_values(&reals(v, &self.params))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(v.real(self.step))?;
        let mut b = NetworkBuilder::new();
        let body = b.body("vehicle", p.mass, p.v_start, 0.0);
        let drive = b.torque("Fx_total", Ports::one(body, 1.0));
        let road = |drag: f64| RoadLoad { ports: Ports::one(body, 1.0), drag, force: 0.0 };
        b.block("air", road(0.5 * p.rho_air * p.cd_a), 0.0);
        let grade = b.block("grade", road(0.0), 0.0);
        let rolling = b.coupling("rolling", Coupling::friction(Ports::one(body, 1.0)));
        let net = b.build(step, METHOD)?;
        let mut s = Sim { net, p, body, drive, grade, rolling };
        s.set_inputs(v.real(self.fx), v.real(self.slope));
        s.net.settle_modes();
        Ok(s)
    }

    fn write_outputs(&self, v: &mut Values) {
        let Some(s) = &self.sim else { return };
        let (fx, alpha) = (v.real(self.fx), v.real(self.slope));
        let a = s.acceleration(fx, alpha);
        let loads = s.p.axle_loads(a, alpha);
        let o = &self.out;
        v.set_real(o[0], s.net.speed(s.body));
        v.set_real(o[1], s.net.angle(s.body));
        v.set_real(o[2], a);
        for k in 0..3 {
            v.set_real(o[3 + k], loads[k]);
        }
    }
}

impl Model for LongitudinalFmu {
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
        let (fx, alpha, internal) = (v.real(self.fx), v.real(self.slope), v.real(self.step));
        // Refuse a step with too many substeps before changing anything.
        powertrain::params::checked_substeps(h, internal)?;
        let s = self.sim.as_mut().ok_or("the model is not initialized")?;
        s.set_inputs(fx, alpha);
        advance(&mut s.net, h, internal)?;
        self.write_outputs(v);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), String> {
        iface::save_network(b"LONG", self.sim.as_ref().map(|m| &m.net), out)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), String> {
        self.sim = iface::restore_network(b"LONG", bytes, || self.build(v), |m| &mut m.net)?;
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
