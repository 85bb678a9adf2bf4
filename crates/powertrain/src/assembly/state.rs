//! Saved states of an assembly (FMU state serialization of the vehicle FMUs).
//!
//! Restored into an assembly built from the same description and parameters (see
//! [`crate::solver::state`]): the bytes carry everything that evolves while it runs — the network's
//! state, the control block's state machine, the gear and range of every gearbox, the vehicle
//! acceleration (it sets the axle loads of the next step), the rates of what the control block
//! measures (they locate its conditions), the commands of the last step, the
//! own inputs, the external commands and `external_control`, and, while the solver runs ahead
//! of the communication time (comm.rs), the anchor of that step with its inputs, the
//! communication time, its internal step and the outputs at both ends (both states in the
//! form of a `comm::Snapshot`), and the energy-audit references (the stored and kinetic energies
//! at the start, taken at the build and again when the initial equilibrium on a slope is set,
//! equilibrium.rs). The signals (constants, sines, steps) are functions of time, so they are not
//! saved.

use super::build::{Assembly, Commands};
use super::comm::Snapshot;
use crate::control::Controller;
use crate::elements::{Checkpoint, NetworkState};
use crate::error::Error;
use crate::solver::state::{decode, encode};
use serde::{Deserialize, Serialize};

const TAG: &[u8; 4] = b"ASMB";

#[derive(Serialize, Deserialize)]
struct AssemblyState {
    /// The solver's state.
    live: SavedSnapshot,
    /// The step computed ahead of the communication time (comm.rs), if the solver is ahead.
    ahead: Option<Box<AheadState>>,
    /// The energy audit's references: every element's stored energy and the kinetic energy at
    /// the start.
    stored0: Vec<f64>,
    kinetic0: f64,
}

/// The evolving state of an assembly (a `comm::Snapshot`) in saved form.
#[derive(Serialize, Deserialize)]
struct SavedSnapshot {
    net: NetworkState,
    control: Option<Controller>,
    /// (gear, range) of every block (the non-gearboxes' entries unused).
    gears: Vec<(i32, i32)>,
    acceleration: f64,
    rates: crate::control::Measured,
    commands: Commands,
    inputs: Vec<f64>,
    external: Commands,
    external_control: bool,
}

/// The anchor of a step computed ahead (with the inputs it was computed with), the
/// communication time, the internal step and the outputs at both ends.
#[derive(Serialize, Deserialize)]
struct AheadState {
    time: f64,
    step: f64,
    anchor: SavedSnapshot,
    out_anchor: Vec<f64>,
    out_solver: Vec<f64>,
}

impl SavedSnapshot {
    fn of(s: &Snapshot) -> Option<SavedSnapshot> {
        Some(SavedSnapshot {
            net: s.net.state()?,
            control: s.control.clone(),
            gears: s.gears.clone(),
            acceleration: s.acceleration,
            rates: s.rates,
            commands: s.commands,
            inputs: s.inputs.clone(),
            external: s.external,
            external_control: s.external_control,
        })
    }

    /// The snapshot, and the network state apart.
    fn split(self) -> (NetworkState, Snapshot) {
        let SavedSnapshot { net, control, gears, acceleration, rates, commands, inputs, external, external_control } =
            self;
        (
            net,
            Snapshot {
                net: Checkpoint::default(),
                control,
                commands,
                acceleration,
                rates,
                gears,
                inputs,
                external,
                external_control,
            },
        )
    }
}

impl Assembly {
    /// Appends the state (one framed payload, tag `ASMB`) to `out`.
    pub fn save_state(&self, out: &mut Vec<u8>) -> Result<(), Error> {
        self.save_framed(out).map_err(Error::State)
    }

    fn save_framed(&self, out: &mut Vec<u8>) -> Result<(), String> {
        let mut live = Snapshot::default();
        self.save_snapshot(&mut live);
        let c = &self.comm;
        let ahead = if c.ahead {
            Some(Box::new(AheadState {
                time: c.time,
                step: c.ahead_step,
                anchor: SavedSnapshot::of(&c.slots[c.slot]).ok_or("the step computed ahead has no anchor")?,
                out_anchor: c.out_anchor.clone(),
                out_solver: c.out_solver.clone(),
            }))
        } else {
            None
        };
        let s = AssemblyState {
            live: SavedSnapshot::of(&live).ok_or("the network state was not saved")?,
            ahead,
            stored0: self.stored0.clone(),
            kinetic0: self.kinetic0,
        };
        encode(TAG, &s, out)
    }

    /// Restores bytes written by [`Assembly::save_state`] of an assembly built from the same
    /// description; checks everything first and changes nothing on error.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), Error> {
        self.restore_checked(bytes).map_err(Error::State)
    }

    fn restore_checked(&mut self, bytes: &[u8]) -> Result<(), String> {
        let s: AssemblyState = decode(TAG, bytes)?;
        self.check_saved(&s.live)?;
        if s.stored0.len() != self.stored0.len() || !s.kinetic0.is_finite() {
            return Err(format!(
                "the saved energy references are for {} elements, this assembly has {}",
                s.stored0.len(),
                self.stored0.len()
            ));
        }
        if let Some(a) = &s.ahead {
            self.check_saved(&a.anchor)?;
            let n_out = self.interface().outputs.len();
            if a.out_anchor.len() != n_out || a.out_solver.len() != n_out {
                return Err(format!(
                    "the saved step computed ahead has {} outputs, this assembly {n_out}",
                    a.out_anchor.len()
                ));
            }
            if !(a.time.is_finite() && a.step > 0.0 && a.step.is_finite()) {
                return Err(format!("the saved communication time {} or internal step {} is invalid", a.time, a.step));
            }
        }
        let (net, live) = s.live.split();
        self.net.set_state(net)?;
        self.restore_beside_network(&live);
        self.inputs = live.inputs;
        self.external = live.external;
        self.external_control = live.external_control;
        self.comm.forget_energy();
        self.stored0 = s.stored0;
        self.kinetic0 = s.kinetic0;
        match s.ahead {
            Some(a) => {
                let AheadState { time, step, anchor, out_anchor, out_solver } = *a;
                let (net, mut anchor) = anchor.split();
                anchor.net = Checkpoint::from_state(net);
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
            None => self.comm.ahead = false,
        }
        Ok(())
    }

    /// Checks that `s` is a state of this assembly (its network, blocks, control block and
    /// inputs).
    fn check_saved(&self, s: &SavedSnapshot) -> Result<(), String> {
        self.net.check_state(&s.net)?;
        if s.gears.len() != self.blocks.len() {
            return Err(format!("the saved assembly has {} blocks, this one {}", s.gears.len(), self.blocks.len()));
        }
        if s.control.is_some() != self.control.is_some() {
            return Err("the saved assembly and this one differ in having a control block".to_string());
        }
        if s.inputs.len() != self.inputs.len() {
            return Err(format!("the saved assembly has {} inputs, this one {}", s.inputs.len(), self.inputs.len()));
        }
        Ok(())
    }
}
