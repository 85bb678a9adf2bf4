//! Saved states of an assembly (FMU state serialization of the vehicle FMUs).
//!
//! Restored into an assembly built from the same description and parameters (see
//! [`crate::state`]): the bytes carry everything that evolves while it runs — the network's
//! state, the control block's state machine, the gear and range of every gearbox, the vehicle
//! acceleration (it sets the axle loads of the next step), the commands of the last step, the
//! own inputs, the external commands and `external_control`. The signals (constants, sines,
//! steps) are functions of time and the energy-audit references are fixed at the build, so
//! neither is saved.

use super::build::{Assembly, BlockRt, Commands};
use crate::control::Controller;
use crate::state::{decode, encode, NetworkState};
use serde::{Deserialize, Serialize};

const TAG: &[u8; 4] = b"ASMB";

#[derive(Serialize, Deserialize)]
struct AssemblyState {
    net: NetworkState,
    control: Option<Controller>,
    /// (gear, range) of every gearbox block, in block order.
    gearboxes: Vec<(i32, i32)>,
    acceleration: f64,
    commands: Commands,
    inputs: Vec<f64>,
    external: Commands,
    external_control: bool,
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
            commands: self.commands,
            inputs: self.inputs.clone(),
            external: self.external,
            external_control: self.external_control,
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
        self.commands = s.commands;
        self.inputs = s.inputs;
        self.external = s.external;
        self.external_control = s.external_control;
        Ok(())
    }
}
