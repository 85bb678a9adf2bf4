//! The Piston engine as a standalone FMU: a V8 diesel built from cylinder torques, crank-shaft
//! stiffness, a torsional damper and a flywheel, with stall and start.

use super::{stall_from_lookup, CylinderElement};
use super::{PistonConfig, PistonEngine, INPUTS, MAP_PARAMS, OUTPUTS, PARAMS, STALL_PARAMS};
use crate::engine::{EngineMap, TABLE_PARAMS};
use crate::params::spec;
use crate::solver::Network;
use crate::standalone::{Earlier, Face, Input, Output, Params, Standalone, METHOD};

/// The PistonEngine FMU. Its stall and start variables came after the others, which keep their
/// value references ([`Face::earlier`]).
impl Standalone for PistonEngine {
    type Elem = CylinderElement;

    const FACE: Face = Face {
        model_name: "PistonEngine",
        description: "V8 diesel from per-cylinder 720° torque, crank stiffness, torsional damper and flywheel \
                      (Kučera & Píštěk §2.3)",
        title: "Piston engine",
        equations: super::EQUATIONS,
        notes: "A mass block: it takes the load torque <code>T_out</code> at the flywheel and gives the \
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
        // PARAMS holds the solver's internal_step, with the piston engine's own advice.
        params: &[PARAMS, MAP_PARAMS, TABLE_PARAMS, STALL_PARAMS],
        inputs: &[
            Input::real(INPUTS[0], 0.0, 0.6),
            Input::real(INPUTS[1], 0.0, 300.0),
            Input::real(INPUTS[2], 0.0, 0.0),
        ],
        outputs: &[
            Output::state(OUTPUTS[0]),
            Output::state(OUTPUTS[1]),
            Output::state(OUTPUTS[2]),
            Output::state(OUTPUTS[3]),
            Output::state(OUTPUTS[4]),
            Output::state(OUTPUTS[5]),
        ],
        tag: *b"PSTN",
        earlier: Some(Earlier { params: 3, inputs: 2, outputs: 5 }),
        ..Face::BASE
    };

    fn build(p: &dyn Params, _inputs: &[f64]) -> crate::error::Result<PistonEngine> {
        let v = |n: &str| spec(PARAMS, n).check(p.value(n));
        let mut cfg = PistonConfig::default_v8();
        cfg.engine = EngineMap::from_params(|n| p.value(n))?;
        cfg.geometry.bore = v("bore")?;
        cfg.geometry.stroke = v("stroke")?;
        cfg.geometry.rod = v("rod")?;
        cfg.geometry.compression_ratio = v("compression_ratio")?;
        cfg.gas.p_intake = v("p_intake")?;
        cfg.gas.p_crankcase = v("p_crankcase")?;
        cfg.gas.n_poly = v("n_poly")?;
        cfg.gas.soc = v("soc")?;
        cfg.gas.duration = v("burn_duration")?;
        cfg.gas.wiebe_a = v("wiebe_a")?;
        cfg.gas.wiebe_m = v("wiebe_m")?;
        cfg.m_osc = v("m_osc")?;
        cfg.fuel_filter_time = v("fuel_filter_time")?;
        cfg.j_throw = v("J_throw")?;
        cfg.j_damper = v("J_damper")?;
        cfg.j_flywheel = v("J_flywheel")?;
        cfg.c_crank = v("c_crank")?;
        cfg.k_crank = v("k_crank")?;
        cfg.c_flywheel = v("c_flywheel")?;
        cfg.k_flywheel = v("k_flywheel")?;
        cfg.c_damper = v("c_damper")?;
        cfg.k_damper = v("k_damper")?;
        cfg.stall = stall_from_lookup(|n| p.value(n))?;
        Ok(PistonEngine::new(&cfg, v("w_start")?, v("internal_step")?, METHOD)?)
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.set_start(inputs[2] >= 0.5);
        self.set_throttle(inputs[0]);
        self.set_load_torque(inputs[1]);
    }

    /// The engine's own steps (its stall and start are updated after each).
    fn advance(&mut self, inputs: &[f64], _time: f64, h: f64, n: usize) -> crate::error::Result<()> {
        self.set_step_size(h / n as f64);
        self.set_start(inputs[2] >= 0.5);
        PistonEngine::advance(self, inputs[0], inputs[1], n)
    }

    fn outputs(&mut self, _inputs: &[f64], out: &mut [f64]) {
        out[0] = self.speed();
        out[1] = self.angle();
        out[2] = self.crank_torque();
        out[3] = self.cylinder_torque_sum();
        out[4] = self.power();
        out[5] = if self.running() { 1.0 } else { 0.0 };
    }

    fn take_events(&mut self, end: f64, f: &mut dyn FnMut(f64, &str)) {
        // The engine's clock counts its internal steps from 0; the importer's from its start.
        let offset = end - self.network().time();
        PistonEngine::take_events(self, |t, e| f(t + offset, e.logged()));
    }

    fn network(&self) -> Option<&Network<CylinderElement>> {
        Some(PistonEngine::network(self))
    }
    fn network_mut(&mut self) -> Option<&mut Network<CylinderElement>> {
        Some(PistonEngine::network_mut(self))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_parameters_are_the_engine_blocks_but_its_inertia_and_start() {
        let names: Vec<&str> = MAP_PARAMS.iter().map(|p| p.name).collect();
        let expected: Vec<&str> = crate::engine::PARAMS
            .iter()
            .map(|p| p.name)
            .filter(|n| !matches!(*n, "J" | "w_start" | "phi_start"))
            .collect();
        assert_eq!(names, expected);
        let stall: Vec<&str> = STALL_PARAMS.iter().map(|p| p.name).collect();
        assert_eq!(stall, ["w_stall", "w_fire", "T_starter", "w_starter"]);
    }
}
