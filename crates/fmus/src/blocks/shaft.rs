//! The Shaft block (eq. 1) as an FMU.

use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::shaft::{self, Shaft};
use powertrain::solver::state::{decode, encode};
use std::sync::Arc;

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "Shaft",
        "Torsional shaft T = c·(φ_i + φ_1 − φ_2) + k·(ω_1 − ω_2) (Kučera & Píštěk eq. 1)",
        &iface::doc(
            "Shaft (eq. 1)",
            shaft::EQUATIONS,
            "A compliance block: it takes the angles and speeds of both ends and gives the torque \
             (direct feedthrough). T loads end 1 and drives end 2: connect T to the load input \
             (T_2) of the inertia at end 1 and to the driving input (T_1) of the inertia at end 2. \
             It has no state, so it has no internal step: the torque is exact at every \
             communication point.",
        ),
    );
    iface::params(&mut b, shaft::PARAMS);
    for s in shaft::INPUTS {
        iface::input(&mut b, s, 0.0);
    }
    let all: Vec<&str> = shaft::INPUTS.iter().map(|s| s.name).collect();
    for s in shaft::OUTPUTS {
        iface::output(&mut b, s, &all);
    }
    b.default_experiment(0.0, 1.0, Some(1e-3));
    iface::fmu_state(&mut b);
    b.build()
}

#[derive(Clone)]
struct ShaftFmu {
    vr: [u32; 8],
}

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    let vr = iface::vrs(info, ["c", "k", "phi_i", "phi_1", "w_1", "phi_2", "w_2", "T"])?;
    Ok(Box::new(ShaftFmu { vr }))
}

impl ShaftFmu {
    fn write_outputs(&self, v: &mut Values) {
        let r = |i: usize| v.real(self.vr[i]);
        let s = Shaft { c: r(0), k: r(1), phi_i: r(2) };
        let t = s.torque(r(3), r(4), r(5), r(6));
        v.set_real(self.vr[7], t);
    }
}

impl Model for ShaftFmu {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.write_outputs(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        let r = |i: usize| v.real(self.vr[i]);
        Shaft::new(r(0), r(1), r(2))?;
        self.write_outputs(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _time: f64, _h: f64, _log: &mut dyn Log) -> Result<(), String> {
        self.write_outputs(v);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }
    /// The shaft has no state of its own: its bytes are an empty framed payload.
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), String> {
        encode(b"SHFT", &(), out)
    }
    fn deserialize(&mut self, _v: &Values, bytes: &[u8]) -> Result<(), String> {
        decode::<()>(b"SHFT", bytes)
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
