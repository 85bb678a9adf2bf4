//! The Piston engine block (paper §2.3, article (6)) as an FMU: a V8 diesel built from cylinder
//! torques, crank-shaft stiffness, a torsional damper and a flywheel.

use super::{real_by_name, Block, BlockFmu, METHOD};
use crate::iface;
use fmi2::{Model, ModelInfo, Values};
use powertrain::engine::{self, EngineMap};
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
             about 1° of crank angle at the highest speed (default 50 µs). Outputs are states at \
             the end of the step (no direct feedthrough).",
        ),
    );
    iface::params(&mut b, piston::PARAMS);
    iface::params(&mut b, &map_params());
    for s in piston::INPUTS {
        iface::input(&mut b, s, 0.0);
    }
    for s in piston::OUTPUTS {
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
    /// u, T_out; w, phi, T, T_cyl, P.
    io: [u32; 7],
}

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    for p in piston::PARAMS.iter().chain(map_params().iter()) {
        info.vr(p.name)?;
    }
    let step = info.vr("internal_step")?;
    let io = iface::vrs(info, ["u", "T_out", "w", "phi", "T", "T_cyl", "P"])?;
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
        PistonEngine::new(&cfg, p("w_start")?, p("internal_step")?, METHOD)
    }

    fn advance(&self, m: &mut PistonEngine, v: &Values, h: f64, n: usize) -> Result<(), String> {
        m.set_step_size(h);
        m.advance(v.real(self.io[0]), v.real(self.io[1]), n)
    }

    fn write_outputs(&self, m: &mut PistonEngine, v: &mut Values) {
        let [_, _, w, phi, t, t_cyl, pw] = self.io;
        v.set_real(w, m.speed());
        v.set_real(phi, m.angle());
        v.set_real(t, m.crank_torque());
        v.set_real(t_cyl, m.cylinder_torque_sum());
        v.set_real(pw, m.power());
    }

    fn network(m: &PistonEngine) -> &Network<CylinderElement> {
        m.network()
    }
    fn network_mut(m: &mut PistonEngine) -> &mut Network<CylinderElement> {
        m.network_mut()
    }
}
