//! The Shaft block (eq. 1) as an FMU: the compliance between two mass-block FMUs of a
//! co-simulation, coupled so that it does not pump energy into them
//! ([`powertrain::shaft::StepCoupling`], docs/design.md "Co-simulation of block FMUs").

use crate::iface;
use fmi2::{Log, Model, ModelInfo, Values};
use powertrain::shaft::{self, Shaft, StepCoupling};
use powertrain::solver::state::{decode, encode};
use std::sync::Arc;

pub fn info() -> Result<ModelInfo, String> {
    let mut b = iface::builder(
        "Shaft",
        "Torsional shaft T = c·(φ_i + φ_1 − φ_2) + k·(ω_1 − ω_2) (Kučera & Píštěk eq. 1), coupled for \
         co-simulation: T is held over the next communication step",
        &iface::doc(
            "Shaft (eq. 1)",
            &format!(
                "{}\n\nθ = φ_i + φ_1 − φ_2,  Δω = ω_1 − ω_2,  h the communication step; at point n+1:\n\
                 y_(n+1) = ¼·y_(n−1) − y_(n−3) + ⅞·(θ_n + θ_(n−1)) + 4·h·(Δω_n − Δω_(n−1))\n\
                 T_(n+1) = c·y_(n+1) + k·Δω_n\n\
                 at the start: T_0 = c·(θ_0 + Δω_0·h_start/2) + k·Δω_0",
                shaft::EQUATIONS
            ),
            "A compliance block: it takes the angles and speeds of both ends and gives the torque. T \
             loads end 1 and drives end 2: connect T to the load input (T_2) of the inertia at end 1 \
             and to the driving input (T_1) of the inertia at end 2. The torque it gives at a \
             communication point is the one the masses are to hold over the next communication step: \
             eq. 1 at the twist y predicted for the middle of that step from the angles and speeds \
             of the points so far, by a time-symmetric recursion. For ends at rest T is eq. 1; for \
             ends turning at constant speeds y is the twist at the middle of the step exactly. Both \
             ends get the same torque, so angular momentum is exact, and with masses that integrate \
             held torques exactly (every mass-block FMU of this library does) the coupled system \
             does not gain energy: for two inertias (reduced inertia J = J_1·J_2/(J_1 + J_2)) it is \
             stable while h·k/J + 2.15·h²·c/J &lt; 1, and undamped (k = 0) its energy stays within \
             0.2 % at h²·c/J = 0.02 (the defaults at h = 1 ms). The torque depends on the inputs of \
             the previous points only (no direct feedthrough), so a master may step every FMU at \
             once (Jacobi); before the first step it follows the inputs (T_0 above, for a first \
             step of h_start). The shaft has no internal step. E_loss books the damping's work \
             (the damping part k·Δω of each torque held over a step times the twist over that \
             step), for an energy audit across the components.",
        ),
    );
    iface::params(&mut b, shaft::PARAMS);
    iface::params(&mut b, &shaft::COUPLING_PARAMS[..1]);
    for s in shaft::INPUTS {
        iface::input(&mut b, s, 0.0);
    }
    for s in shaft::OUTPUTS {
        iface::output(&mut b, s, &[]);
    }
    // Declared after the others, so that their value references stay.
    iface::params(&mut b, &shaft::COUPLING_PARAMS[1..]);
    b.default_experiment(0.0, 1.0, Some(1e-3));
    iface::fmu_state(&mut b);
    b.build()
}

/// The Shaft FMU: its value references and the coupling's state.
#[derive(Clone)]
struct ShaftFmu {
    vr: [u32; 11],
    coupling: StepCoupling,
}

const C: usize = 0;
const K: usize = 1;
const PHI_I: usize = 2;
const H_START: usize = 3;
const PHI_1: usize = 4;
const W_1: usize = 5;
const PHI_2: usize = 6;
const W_2: usize = 7;
const T: usize = 8;
const E_LOSS: usize = 9;
const K_HF: usize = 10;

pub fn make(info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    let vr = iface::vrs(info, ["c", "k", "phi_i", "h_start", "phi_1", "w_1", "phi_2", "w_2", "T", "E_loss", "k_hf"])?;
    let coupling = StepCoupling::new(&Shaft { c: 0.0, k: 0.0, phi_i: 0.0 }, 0.0, 0.0, 0.0);
    Ok(Box::new(ShaftFmu { vr, coupling }))
}

impl ShaftFmu {
    fn shaft(&self, v: &Values) -> Shaft {
        let r = |i: usize| v.real(self.vr[i]);
        Shaft { c: r(C), k: r(K), phi_i: r(PHI_I) }
    }

    /// The twist and the speed difference at the inputs.
    fn inputs(&self, s: &Shaft, v: &Values) -> (f64, f64) {
        let r = |i: usize| v.real(self.vr[i]);
        (s.twist(r(PHI_1), r(PHI_2)), r(W_1) - r(W_2))
    }

    /// The coupling at the start, from the present parameters and the inputs `theta`, `dw`.
    fn start_coupling(&self, s: &Shaft, v: &Values, theta: f64, dw: f64) -> StepCoupling {
        StepCoupling::new(s, v.real(self.vr[H_START]), theta, dw).with_high_frequency_damping(v.real(self.vr[K_HF]))
    }

    /// Before the first step: the start torque from the present parameters and inputs.
    fn restart(&mut self, v: &mut Values) {
        let s = self.shaft(v);
        let (theta, dw) = self.inputs(&s, v);
        self.coupling = self.start_coupling(&s, v, theta, dw);
        v.set_real(self.vr[T], self.coupling.start_torque());
        v.set_real(self.vr[E_LOSS], 0.0);
    }
}

impl Model for ShaftFmu {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        self.restart(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        let r = |i: usize| v.real(self.vr[i]);
        Shaft::new(r(C), r(K), r(PHI_I)).map_err(fmi2::Error::argument)?;
        for (spec, i) in shaft::COUPLING_PARAMS.iter().zip([H_START, K_HF]) {
            spec.check(r(i)).map_err(|e| iface::build_error(e.into()))?;
        }
        self.restart(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, _time: f64, h: f64, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        let s = self.shaft(v);
        let (theta, dw) = self.inputs(&s, v);
        let mut coupling = self.coupling;
        if coupling.at_start() {
            // The start torque is that of the inputs the first step starts from (a function of
            // the values, not of whether a get has read it since they were set).
            coupling = self.start_coupling(&s, v, theta, dw);
        }
        let torque = coupling.step(&s, theta, dw, h).map_err(fmi2::Error::model)?;
        self.coupling = coupling;
        v.set_real(self.vr[T], torque);
        v.set_real(self.vr[E_LOSS], coupling.damping_loss());
        Ok(())
    }
    /// Until the first step the torque follows the inputs (the start torque); after, it is the
    /// one computed at the last step, whatever the inputs are set to.
    fn update_outputs(&mut self, v: &mut Values) {
        if self.coupling.at_start() {
            self.restart(v);
        }
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), fmi2::Error> {
        Ok(encode(b"SHFT", &self.coupling, out)?)
    }
    fn deserialize(&mut self, _v: &Values, bytes: &[u8]) -> Result<(), fmi2::Error> {
        self.coupling = decode::<StepCoupling>(b"SHFT", bytes)?;
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
