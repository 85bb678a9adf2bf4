//! The Inertia block (eq. 2) as an FMU.

use super::{Block, BlockFmu, METHOD};
use crate::iface;
use fmi2::{Model, ModelInfo, Values};
use powertrain::elements::{self, Network};
use powertrain::inertia::{self, Inertia};
use powertrain::params::SOLVER_PARAMS;
use std::sync::Arc;

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "Inertia",
        "Rigid rotating mass J·dω/dt = T_1 − T_2 (Kučera & Píštěk eq. 2)",
        &iface::doc(
            "Inertia (eq. 2)",
            inertia::EQUATIONS,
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

/// The Inertia FMU's value references.
#[derive(Clone)]
struct InertiaBlock {
    vr: [u32; 9],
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
    Ok(BlockFmu::boxed(InertiaBlock { vr }))
}

impl InertiaBlock {
    fn write(&self, v: &mut Values, w: f64, phi: f64) {
        let j = v.real(self.vr[J]);
        v.set_real(self.vr[W], w);
        v.set_real(self.vr[PHI], phi);
        v.set_real(self.vr[DW], (v.real(self.vr[T_1]) - v.real(self.vr[T_2])) / j);
    }
}

impl Block for InertiaBlock {
    type Sim = Inertia;
    type Elem = elements::Block;
    const TAG: [u8; 4] = *b"INRT";
    /// Built at exit only; in initialization mode the outputs are the start values.
    const BUILD_AT_ENTER: bool = false;

    fn internal_step(&self) -> u32 {
        self.vr[STEP]
    }

    fn build(&self, v: &Values) -> Result<Inertia, String> {
        let r = |i: usize| v.real(self.vr[i]);
        Inertia::new(r(J), r(W_START), r(PHI_START), r(STEP), METHOD)
    }

    fn advance(&self, m: &mut Inertia, v: &Values, h: f64, n: usize) -> Result<(), String> {
        m.set_step_size(h);
        m.advance(v.real(self.vr[T_1]), v.real(self.vr[T_2]), n)
    }

    fn write_outputs(&self, m: &mut Inertia, v: &mut Values) {
        self.write(v, m.speed(), m.angle());
    }

    fn write_unbuilt_outputs(&self, v: &mut Values) {
        self.write(v, v.real(self.vr[W_START]), v.real(self.vr[PHI_START]));
    }

    fn network(m: &Inertia) -> &Network {
        m.network()
    }
    fn network_mut(m: &mut Inertia) -> &mut Network {
        m.network_mut()
    }
}
