//! The Inertia block (eq. 2) as an FMU.

use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::inertia::{self, Inertia};
use powertrain::params::{checked_substeps, SOLVER_PARAMS};
use powertrain::Method;
use std::sync::Arc;

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "Inertia",
        "Rigid rotating mass J·dω/dt = T_1 − T_2 (Kučera & Píštěk eq. 2)",
        &iface::doc(
            "Inertia (eq. 2)",
            "J·dω/dt = T_1 − T_2\ndφ/dt = ω\ndw = (T_1 − T_2)/J",
            "A mass block: it takes the driving torque T_1 at its input flange and the load torque \
             T_2 at its output flange and gives its speed and angle. Inputs are held over a \
             communication step, which is cut into equal internal steps no longer than \
             internal_step and integrated by extrapolated linearly implicit Euler steps \
             (exact for constant torque).",
        ),
    );
    iface::params(&mut b, inertia::PARAMS);
    iface::params(&mut b, SOLVER_PARAMS);
    for s in inertia::INPUTS {
        iface::input(&mut b, s, 0.0);
    }
    for s in inertia::OUTPUTS {
        let deps: &[&str] = if s.name == "dw" { &["T_1", "T_2"] } else { &[] };
        iface::output(&mut b, s, deps);
    }
    b.default_experiment(0.0, 1.0, Some(1e-3));
    iface::fmu_state(&mut b);
    b.build()
}

#[derive(Clone)]
struct InertiaFmu {
    vr: [u32; 9],
    model: Option<Inertia>,
}

const J: usize = 0;
const W_START: usize = 1;
const PHI_START: usize = 2;
const STEP: usize = 3;
const T_1: usize = 4;
const T_2: usize = 5;
const W: usize = 6;
const PHI: usize = 7;
const DW: usize = 8;

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    let vr = iface::vrs(info, ["J", "w_start", "phi_start", "internal_step", "T_1", "T_2", "w", "phi", "dw"])?;
    Ok(Box::new(InertiaFmu { vr, model: None }))
}

impl InertiaFmu {
    fn build(&self, v: &Values) -> Result<Inertia, String> {
        Inertia::new(
            v.real(self.vr[J]),
            v.real(self.vr[W_START]),
            v.real(self.vr[PHI_START]),
            v.real(self.vr[STEP]),
            Method::Implicit { order: 2 },
        )
    }

    fn write_outputs(&self, v: &mut Values) {
        let j = v.real(self.vr[J]);
        let (w, phi) = match &self.model {
            Some(m) => (m.speed(), m.angle()),
            None => (v.real(self.vr[W_START]), v.real(self.vr[PHI_START])),
        };
        v.set_real(self.vr[W], w);
        v.set_real(self.vr[PHI], phi);
        v.set_real(self.vr[DW], (v.real(self.vr[T_1]) - v.real(self.vr[T_2])) / j);
    }
}

impl Model for InertiaFmu {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.write_outputs(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.model = Some(self.build(v)?);
        self.write_outputs(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _time: f64, h: f64, _log: &mut dyn Log) -> Result<(), String> {
        let n = checked_substeps(h, v.real(self.vr[STEP]))?;
        let (t1, t2) = (v.real(self.vr[T_1]), v.real(self.vr[T_2]));
        let m = self.model.as_mut().ok_or("the model is not initialized")?;
        m.set_step_size(h / n as f64);
        m.advance(t1, t2, n)?;
        self.write_outputs(v);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), String> {
        iface::save_network(b"INRT", self.model.as_ref().map(|m| m.network()), out)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), String> {
        self.model = iface::restore_network(b"INRT", bytes, || self.build(v), |m| m.network_mut())?;
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
