//! The Piston engine block (paper §2.3, article (6)) as an FMU: a V8 diesel built from cylinder
//! torques, crank-shaft stiffness, a torsional damper and a flywheel.

use super::{real_by_name, Block, BlockFmu, METHOD};
use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::engine::{self, EngineEvent, EngineMap};
use powertrain::params::{spec, ParamSpec};
use powertrain::piston::{self, CylinderElement, PistonConfig, PistonEngine};
use powertrain::solver::Network;
use std::sync::Arc;

/// The Engine map parameters the piston engine takes (the speed-dependent fuel and governors).
fn map_params() -> Vec<ParamSpec> {
    engine::PARAMS
        .iter()
        .filter(|p| !matches!(p.name, "J" | "w_start" | "phi_start"))
        .chain(engine::TABLE_PARAMS.iter())
        .copied()
        .collect()
}

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "PistonEngine",
        "V8 diesel from per-cylinder 720° torque, crank stiffness, torsional damper and flywheel (Kučera & Píštěk §2.3)",
        &iface::doc(
            "Piston engine",
            piston::EQUATIONS,
            "A mass block: it takes the load torque <code>T_out</code> at the flywheel and gives the \
             flywheel speed and angle. The default V8 (firing order 1-2-7-3-4-5-6-8, 90° V, \
             crossplane crank) reproduces the Engine block's curves as its cycle mean; the torque \
             ripple has the firing frequency (4 per revolution). Keep the internal step below \
             about 1° of crank angle at the highest speed (default 50 µs). Stall and start: once \
             it has run above <code>w_stall</code>, the engine stalls when the flywheel falls \
             below it (or whenever it turns backwards); a stopped engine burns no fuel, its \
             cylinders only compress and expand their charge (no mean torque over a cycle) and \
             its friction, the motoring curve, opposes the rotation either way (its value at \
             zero speed as a Karnopp friction of the throws), so it never turns under its own \
             torque; <code>start</code> ≥ 0.5 engages the starter on the flywheel of a stopped \
             engine, and it fires at <code>w_fire</code> and runs up to idle. \
             <code>running</code> is 1 while it runs; stalls and starts are logged under \
             <code>logEvents</code>. Outputs are states at the end of the step (no direct \
             feedthrough).",
        ),
    );
    iface::params(&mut b, piston::PARAMS);
    iface::params(&mut b, &map_params());
    // The stall and start variables come after those the FMU had before them, which keep their
    // value references.
    let added = |name: &str| matches!(name, "start" | "running");
    for s in piston::INPUTS.iter().filter(|s| !added(s.name)) {
        iface::input(&mut b, s, 0.0);
    }
    for s in piston::OUTPUTS.iter().filter(|s| !added(s.name)) {
        iface::output(&mut b, s, &[]);
    }
    iface::params(&mut b, &piston::stall_params());
    for s in piston::INPUTS.iter().filter(|s| added(s.name)) {
        iface::input(&mut b, s, 0.0);
    }
    for s in piston::OUTPUTS.iter().filter(|s| added(s.name)) {
        iface::output(&mut b, s, &[]);
    }
    b.default_experiment(0.0, 1.0, Some(1e-3));
    iface::fmu_state(&mut b);
    b.build()
}

/// The PistonEngine FMU's value references (and its interface, to read the parameters by name).
#[derive(Clone)]
struct PistonBlock {
    info: Arc<ModelInfo>,
    step: u32,
    /// u, T_out, start; w, phi, T, T_cyl, P, running.
    io: [u32; 9],
}

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    for p in piston::PARAMS.iter().chain(map_params().iter()).chain(piston::stall_params().iter()) {
        info.vr(p.name)?;
    }
    let step = info.vr("internal_step")?;
    let io = iface::vrs(info, ["u", "T_out", "start", "w", "phi", "T", "T_cyl", "P", "running"])?;
    Ok(BlockFmu::boxed(PistonBlock { info: info.clone(), step, io }))
}

impl PistonBlock {
    fn value(&self, v: &Values, specs: &[ParamSpec], name: &str) -> Result<f64, String> {
        Ok(spec(specs, name).check(v.real(self.info.vr(name)?))?)
    }
}

impl Block for PistonBlock {
    type Sim = PistonEngine;
    type Elem = CylinderElement;
    const TAG: [u8; 4] = *b"PSTN";

    fn internal_step(&self) -> u32 {
        self.step
    }

    fn build(&self, v: &Values) -> Result<PistonEngine, String> {
        let p = |n: &str| self.value(v, piston::PARAMS, n);
        let mut cfg = PistonConfig::default_v8();
        cfg.engine = EngineMap::from_params(real_by_name(&self.info, v))?;
        cfg.geometry.bore = p("bore")?;
        cfg.geometry.stroke = p("stroke")?;
        cfg.geometry.rod = p("rod")?;
        cfg.geometry.compression_ratio = p("compression_ratio")?;
        cfg.gas.p_intake = p("p_intake")?;
        cfg.gas.p_crankcase = p("p_crankcase")?;
        cfg.gas.n_poly = p("n_poly")?;
        cfg.gas.soc = p("soc")?;
        cfg.gas.duration = p("burn_duration")?;
        cfg.gas.wiebe_a = p("wiebe_a")?;
        cfg.gas.wiebe_m = p("wiebe_m")?;
        cfg.m_osc = p("m_osc")?;
        cfg.fuel_filter_time = p("fuel_filter_time")?;
        cfg.j_throw = p("J_throw")?;
        cfg.j_damper = p("J_damper")?;
        cfg.j_flywheel = p("J_flywheel")?;
        cfg.c_crank = p("c_crank")?;
        cfg.k_crank = p("k_crank")?;
        cfg.c_flywheel = p("c_flywheel")?;
        cfg.k_flywheel = p("k_flywheel")?;
        cfg.c_damper = p("c_damper")?;
        cfg.k_damper = p("k_damper")?;
        cfg.stall = piston::stall_from_lookup(real_by_name(&self.info, v))?;
        PistonEngine::new(&cfg, p("w_start")?, p("internal_step")?, METHOD)
    }

    fn advance(&self, m: &mut PistonEngine, v: &Values, h: f64, n: usize) -> Result<(), String> {
        m.set_step_size(h);
        m.set_start(v.real(self.io[2]) >= 0.5);
        m.advance(v.real(self.io[0]), v.real(self.io[1]), n)
    }

    fn log_events(&self, m: &mut PistonEngine, time: f64, step: f64, log: &mut dyn Log) {
        // The engine's clock counts its internal steps from 0; the importer's from its start.
        let offset = time + step - m.network().time();
        let listening = log.events_enabled();
        m.take_events(|t, e| {
            if listening {
                let what = match e {
                    EngineEvent::Stall => "stalled",
                    EngineEvent::Start => "started",
                };
                log.info(&format!("t = {:.6} s: engine: {what}", t + offset));
            }
        });
    }

    fn write_outputs(&self, m: &mut PistonEngine, v: &mut Values) {
        let [_, _, _, w, phi, t, t_cyl, pw, running] = self.io;
        v.set_real(w, m.speed());
        v.set_real(phi, m.angle());
        v.set_real(t, m.crank_torque());
        v.set_real(t_cyl, m.cylinder_torque_sum());
        v.set_real(pw, m.power());
        v.set_real(running, if m.running() { 1.0 } else { 0.0 });
    }

    fn network(m: &PistonEngine) -> &Network<CylinderElement> {
        m.network()
    }
    fn network_mut(m: &mut PistonEngine) -> &mut Network<CylinderElement> {
        m.network_mut()
    }
}
