//! Saved states of an assembly (FMU state serialization of the vehicle FMUs).
//!
//! Restored into an assembly built from the same description and parameters (see
//! [`crate::state`]): the bytes carry everything that evolves while it runs — the network's
//! state, the control block's state machine, the gear and range of every gearbox, the vehicle
//! acceleration (it sets the axle loads of the next step), the rates of the engine and vehicle
//! speeds (they locate the control block's conditions), the commands of the last step, the
//! own inputs, the external commands and `external_control`, and, while the solver runs ahead
//! of the communication time (comm.rs), the anchor of that step with its inputs, the
//! communication time and the outputs at both ends. The signals (constants, sines,
//! steps) are functions of time and the energy-audit references are fixed at the build, so
//! neither is saved.

use super::build::{Assembly, BlockRt, Commands};
use crate::control::Controller;
use super::comm::Snapshot;
use crate::state::{decode, encode, Checkpoint, NetworkState};
use serde::{Deserialize, Serialize};

const TAG: &[u8; 4] = b"ASMB";

#[derive(Serialize, Deserialize)]
struct AssemblyState {
    net: NetworkState,
    control: Option<Controller>,
    /// (gear, range) of every gearbox block, in block order.
    gearboxes: Vec<(i32, i32)>,
    acceleration: f64,
    rates: [f64; 2],
    commands: Commands,
    inputs: Vec<f64>,
    external: Commands,
    external_control: bool,
    /// The step computed ahead of the communication time (comm.rs), if the solver is ahead.
    ahead: Option<Box<AheadState>>,
}

/// The anchor of a step computed ahead, the inputs it was computed with, the communication
/// time and the outputs at both ends.
#[derive(Serialize, Deserialize)]
struct AheadState {
    time: f64,
    /// The internal step it was computed with (s).
    step: f64,
    anchor: NetworkState,
    control: Option<Controller>,
    commands: Commands,
    acceleration: f64,
    rates: [f64; 2],
    /// (gear, range) of every block.
    gears: Vec<(i32, i32)>,
    inputs: Vec<f64>,
    external: Commands,
    external_control: bool,
    out_anchor: Vec<f64>,
    out_solver: Vec<f64>,
}

impl Assembly {
    /// Appends the state (one framed payload, tag `ASMB`) to `out`.
    pub fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let gearboxes = self
            .blocks
            .iter()
            .filter_map(|b| match b {
                BlockRt::Gearbox(h) => Some((h.gear, h.range)),
                _ => None,
            })
            .collect();
        let s = AssemblyState {
            net: self.net.state(),
            control: self.control.clone(),
            gearboxes,
            acceleration: self.acceleration,
            rates: self.rates,
            commands: self.commands,
            inputs: self.inputs.clone(),
            external: self.external,
            external_control: self.external_control,
            ahead: self.ahead_state().map(Box::new),
        };
        encode(TAG, &s, out)
    }

    /// Restores bytes written by [`Assembly::save_state`] of an assembly built from the same
    /// description; checks everything first and changes nothing on error.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let s: AssemblyState = decode(TAG, bytes)?;
        let n_gearboxes = self.blocks.iter().filter(|b| matches!(b, BlockRt::Gearbox(_))).count();
        if s.gearboxes.len() != n_gearboxes {
            return Err(format!("the saved assembly has {} gearboxes, this one {n_gearboxes}", s.gearboxes.len()));
        }
        if s.control.is_some() != self.control.is_some() {
            return Err("the saved assembly and this one differ in having a control block".to_string());
        }
        if s.inputs.len() != self.inputs.len() {
            return Err(format!("the saved assembly has {} inputs, this one {}", s.inputs.len(), self.inputs.len()));
        }
        let ahead = match s.ahead {
            Some(a) => Some(self.check_ahead(*a)?),
            None => None,
        };
        self.net.set_state(s.net)?;
        let mut saved = s.gearboxes.into_iter();
        for b in &mut self.blocks {
            if let BlockRt::Gearbox(h) = b {
                if let Some((gear, range)) = saved.next() {
                    h.gear = gear;
                    h.range = range;
                }
            }
        }
        self.control = s.control;
        self.acceleration = s.acceleration;
        self.rates = s.rates;
        self.commands = s.commands;
        self.inputs = s.inputs;
        self.external = s.external;
        self.external_control = s.external_control;
        self.comm.forget_energy();
        match ahead {
            Some((time, step, anchor, out_anchor, out_solver)) => {
                let c = &mut self.comm;
                c.ahead_step = step;
                c.slot = 0;
                c.slots[0] = anchor;
                c.out_anchor = out_anchor;
                c.out_solver = out_solver;
                c.out_solver_valid = true;
                c.time = time;
                c.ahead = true;
            }
            None => {
                self.comm.ahead = false;
                self.comm.live_changed();
            }
        }
        Ok(())
    }

    fn ahead_state(&self) -> Option<AheadState> {
        let c = &self.comm;
        if !c.ahead {
            return None;
        }
        let a = &c.slots[c.slot];
        Some(AheadState {
            time: c.time,
            step: c.ahead_step,
            anchor: a.net.state()?,
            control: a.control.clone(),
            commands: a.commands,
            acceleration: a.acceleration,
            rates: a.rates,
            gears: a.gears.clone(),
            inputs: a.inputs.clone(),
            external: a.external,
            external_control: a.external_control,
            out_anchor: c.out_anchor.clone(),
            out_solver: c.out_solver.clone(),
        })
    }

    /// Checks a saved step computed ahead against this assembly; gives the communication time,
    /// the anchor and the outputs at both ends.
    fn check_ahead(&self, a: AheadState) -> Result<(f64, f64, Snapshot, Vec<f64>, Vec<f64>), String> {
        self.net.check_state(&a.anchor)?;
        let n_out = self.interface().outputs.len();
        if a.gears.len() != self.blocks.len() || a.inputs.len() != self.inputs.len() || a.out_anchor.len() != n_out || a.out_solver.len() != n_out {
            return Err("the saved step computed ahead is of another model".to_string());
        }
        if a.control.is_some() != self.control.is_some() {
            return Err("the saved assembly and this one differ in having a control block".to_string());
        }
        if !a.time.is_finite() || !(a.step > 0.0 && a.step.is_finite()) {
            return Err(format!("the saved communication time {} or internal step {} is invalid", a.time, a.step));
        }
        let snap = Snapshot {
            net: Checkpoint::from_state(a.anchor),
            control: a.control,
            commands: a.commands,
            acceleration: a.acceleration,
            rates: a.rates,
            gears: a.gears,
            inputs: a.inputs,
            external: a.external,
            external_control: a.external_control,
        };
        Ok((a.time, a.step, snap, a.out_anchor, a.out_solver))
    }
}
