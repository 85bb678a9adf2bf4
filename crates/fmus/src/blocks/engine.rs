//! The Engine block (external characteristic with idle and maximum-speed governors) as an FMU.

use super::{spec_vrs, METHOD, SOLVER_NOTE};
use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::engine::{self, Engine, EngineMap};
use powertrain::params::{checked_substeps, spec, SOLVER_PARAMS};
use std::sync::Arc;

pub const EQUATIONS: &str = "\
J_e·dω/dt = T(ω, u) − T_out,        dφ/dt = ω                                  (eq. 2)
T(ω, u)   = T_min(ω) + u_eff·(T_max(ω) − T_min(ω)) − b·ω
u_eff     = min( max(u, u_idle(ω)), u_gov(ω) ),        u clamped to [0, 1]
u_idle(ω) = clamp( K·(ω_idle − ω)/ω_idle, 0, 1 )                      (idle governor)
u_gov(ω)  = clamp( (ω_cut − ω)/(ω_cut − ω_max), 0, 1 )           (max-speed governor)
P         = T·ω

T_max(ω): full-load curve  (table.speed[i], full_load.torque[i]), linear, ends held
T_min(ω): motoring curve   (table.speed[i], motoring.torque[i]),  linear, ends held";

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "Engine",
        "Engine external characteristic with idle and maximum-speed governors on the crank inertia (Kučera & Píštěk §2.3)",
        &iface::doc(
            "Engine (external characteristic)",
            EQUATIONS,
            &format!(
                "A mass block: the crank mechanism with flywheel is one inertia J driven by the \
                 engine torque T and loaded by the load torque <code>T_out</code> at the flange; it \
                 gives the crank speed and angle. Sign convention: T drives the crank, T_out \
                 resists at the flange, speeds are positive in the driving direction. The curves \
                 are brake (net flange) torques; the default map is the truck engine fitted to \
                 the paper's 2100 N·m at 1100 rpm and 325 kW at 1800 rpm. Below idle the idle \
                 governor adds fuel (there is no stall or starter model); from ω_max the fuel \
                 droops to zero at ω_cut. Outputs <code>w</code>, <code>phi</code> are states (no \
                 direct feedthrough); <code>T</code> and <code>P</code> are the engine torque and \
                 power at the current speed and the current throttle <code>u</code> (direct \
                 feedthrough from u). {SOLVER_NOTE}"
            ),
        ),
    );
    iface::params(&mut b, engine::PARAMS);
    iface::params(&mut b, engine::TABLE_PARAMS);
    iface::params(&mut b, SOLVER_PARAMS);
    for s in engine::INPUTS {
        iface::input(&mut b, s, 0.0);
    }
    for s in engine::OUTPUTS {
        let deps: &[&str] = match s.name {
            "T" | "P" => &["u"],
            _ => &[],
        };
        iface::output(&mut b, s, deps);
    }
    b.default_experiment(0.0, 2.0, Some(1e-3));
    iface::fmu_state(&mut b);
    b.build()
}

#[derive(Clone)]
struct EngineFmu {
    info: Arc<ModelInfo>,
    j: u32,
    w_start: u32,
    phi_start: u32,
    step: u32,
    u: u32,
    t_out: u32,
    w: u32,
    phi: u32,
    t: u32,
    p: u32,
    model: Option<Engine>,
}

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    // Every parameter must exist (the map reads them by name at initialization).
    spec_vrs(info, engine::PARAMS)?;
    spec_vrs(info, engine::TABLE_PARAMS)?;
    let [j, w_start, phi_start, step, u, t_out, w, phi, t, p] =
        iface::vrs(info, ["J", "w_start", "phi_start", "internal_step", "u", "T_out", "w", "phi", "T", "P"])?;
    Ok(Box::new(EngineFmu { info: info.clone(), j, w_start, phi_start, step, u, t_out, w, phi, t, p, model: None }))
}

impl EngineFmu {
    fn build(&self, v: &Values) -> Result<Engine, String> {
        let info = &self.info;
        let map = EngineMap::from_params(|name| info.vr(name).map(|r| v.real(r)).unwrap_or(f64::NAN))?;
        spec(SOLVER_PARAMS, "internal_step").check(v.real(self.step))?;
        Engine::new(map, v.real(self.j), v.real(self.w_start), v.real(self.phi_start), v.real(self.step), METHOD)
    }

    fn write_outputs(&self, v: &mut Values) {
        let Some(m) = &self.model else { return };
        let (w, u) = (m.speed(), v.real(self.u));
        let t = m.map().torque(w, u);
        v.set_real(self.w, w);
        v.set_real(self.phi, m.angle());
        v.set_real(self.t, t);
        v.set_real(self.p, t * w);
    }
}

impl Model for EngineFmu {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        // Outputs readable in initialization mode when the start values are valid; errors are
        // reported at exit_initialization, after the importer has set every parameter.
        self.model = self.build(v).ok();
        self.write_outputs(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.model = Some(self.build(v)?);
        self.write_outputs(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _time: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        let n = checked_substeps(h, v.real(self.step))?;
        let (u, load) = (v.real(self.u), v.real(self.t_out));
        let m = self.model.as_mut().ok_or("the model is not initialized")?;
        m.set_step_size(h / n as f64);
        m.advance(u, load, n)?;
        self.write_outputs(v);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), String> {
        iface::save_network(b"ENGN", self.model.as_ref().map(|m| m.network()), out)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), String> {
        self.model = iface::restore_network(b"ENGN", bytes, || self.build(v), |m| m.network_mut())?;
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
