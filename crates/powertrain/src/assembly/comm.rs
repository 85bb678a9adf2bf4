//! Communication points inside an internal step.
//!
//! An importer may communicate more often than the assembly's internal step (a 1 ms master
//! with the presets' 4 ms step, a real-time rig's frame). Stepping the drivetrain at every
//! communication point would make it take steps nobody asked for: four times the work at 1 ms,
//! for accuracy the internal step was chosen not to need. Instead the solver keeps its own step
//! and runs ahead of the importer:
//!
//! ```text
//!   anchor t_a ─────────── one internal step h ───────────▶ solver t_a + h
//!        │  communication points t_a < t_c ≤ t_a + h: outputs y(t_c) = y_a + θ·(y_b − y_a),
//!        │  θ = (t_c − t_a)/h (Integer outputs: y_a until θ = 1)
//! ```
//!
//! - A communication step that ends inside the next internal step makes the solver take that
//!   whole step at once, from the anchor (the state at the last step end, kept in a
//!   preallocated copy), with the inputs of that moment; the outputs of the communication
//!   points inside it are interpolated linearly between the outputs at its two ends.
//! - The inputs are piecewise constant (FMI co-simulation): if the importer sets other inputs
//!   (or `external_control`) at a communication point inside a step computed ahead, that step
//!   is dropped and the solver goes from the anchor to the communication point with the old
//!   inputs in one step of t_c − t_a, exactly as if the point had been a step end, and goes on
//!   from there with the new inputs. So an input takes effect exactly when it is set, and a run
//!   with inputs changing at every point costs what it cost without running ahead (plus the
//!   dropped step when the inputs start to change).
//! - A communication step at least as long as the internal step is made of equal steps no
//!   longer than it, ending exactly at the communication point (no interpolation).
//!
//! So at communication points that are internal step ends the outputs are those of a run
//! communicating at the internal step, bit for bit; between them they are the interpolant,
//! within h²/8·|ÿ| of the solution (0.0012 rad/s for an engine speed changing at 600 rad/s² over
//! 4 ms). A failed step leaves everything as before the call.

use super::build::{Assembly, Commands, ValueType, N_ENERGY};
use crate::control::Controller;
use crate::elements::Checkpoint;
use crate::error::Error;

/// The evolving state of an assembly, copied in place (no allocation once sized).
#[derive(Clone, Debug, Default)]
pub(crate) struct Snapshot {
    pub(crate) net: Checkpoint,
    pub(crate) control: Option<Controller>,
    pub(crate) commands: Commands,
    pub(crate) acceleration: f64,
    pub(crate) rates: crate::control::Measured,
    /// (gear, range) of every block (the non-gearboxes' slots unused).
    pub(crate) gears: Vec<(i32, i32)>,
    /// The inputs the state was stepped with.
    pub(crate) inputs: Vec<f64>,
    pub(crate) external: Commands,
    pub(crate) external_control: bool,
}

/// The communication time and what the solver computed ahead of it (see the module).
#[derive(Clone, Debug, Default)]
pub(crate) struct Comm {
    /// The communication time (s): the solver's time, or earlier when `ahead`.
    pub(crate) time: f64,
    /// Whether the solver is one internal step ahead of the communication time.
    pub(crate) ahead: bool,
    /// Which of `slots` holds the anchor while `ahead`.
    pub(crate) slot: usize,
    pub(crate) slots: [Snapshot; 2],
    /// The state before the communication step in progress, to undo it if it fails.
    undo: Snapshot,
    /// Outputs at the anchor and at the solver's time (valid while `ahead`).
    pub(crate) out_anchor: Vec<f64>,
    pub(crate) out_solver: Vec<f64>,
    /// Whether `out_solver` holds the outputs of the solver's present state (those of the
    /// blocks in `wanted`; the energy audit is computed when it is read, into the caches below).
    pub(crate) out_solver_valid: bool,
    scratch: Vec<f64>,
    /// The blocks whose outputs have been read: only theirs are computed at the step ends.
    wanted: Vec<bool>,
    /// The internal step of the step computed ahead (s).
    pub(crate) ahead_step: f64,
    /// The energy audit at the anchor and at the solver's state, once computed.
    energy_anchor: Option<[f64; N_ENERGY]>,
    energy_solver: Option<[f64; N_ENERGY]>,
}

impl Comm {
    pub(crate) fn new(n_outputs: usize, n_blocks: usize) -> Comm {
        Comm {
            out_anchor: vec![0.0; n_outputs],
            out_solver: vec![0.0; n_outputs],
            scratch: vec![0.0; n_outputs],
            wanted: vec![false; n_blocks],
            ..Comm::default()
        }
    }

    /// The solver's state changed: its outputs are to be computed again.
    pub(crate) fn live_changed(&mut self) {
        self.out_solver_valid = false;
        self.energy_solver = None;
    }

    /// Both ends of the step computed ahead were replaced (a restored FMU state).
    pub(crate) fn forget_energy(&mut self) {
        self.energy_anchor = None;
        self.energy_solver = None;
    }
}

impl Assembly {
    pub(crate) fn save_snapshot(&self, s: &mut Snapshot) {
        self.net.save_to(&mut s.net);
        s.control.clone_from(&self.control);
        s.commands = self.commands;
        s.acceleration = self.acceleration;
        s.rates = self.rates;
        s.gears.resize(self.blocks.len(), (0, 0));
        for (slot, b) in s.gears.iter_mut().zip(&self.blocks) {
            *slot = b.discrete_state();
        }
        s.inputs.clone_from(&self.inputs);
        s.external = self.external;
        s.external_control = self.external_control;
    }

    /// Restores the evolving state saved by `save_snapshot` (not the inputs).
    pub(crate) fn restore_snapshot(&mut self, s: &Snapshot) {
        self.net.restore_from(&s.net);
        self.restore_beside_network(s);
    }

    /// Restores what `restore_snapshot` restores beside the network.
    pub(crate) fn restore_beside_network(&mut self, s: &Snapshot) {
        self.comm.live_changed();
        self.forget_events_ahead();
        self.control.clone_from(&s.control);
        self.commands = s.commands;
        self.acceleration = s.acceleration;
        self.rates = s.rates;
        for (b, &state) in self.blocks.iter_mut().zip(&s.gears) {
            b.set_discrete_state(state);
        }
    }

    /// Whether the inputs differ from those the step computed ahead was made with.
    fn inputs_changed(&self) -> bool {
        let s = &self.comm.slots[self.comm.slot];
        s.inputs != self.inputs || s.external != self.external || s.external_control != self.external_control
    }

    /// Advances the communication time by `h` with an internal step no longer than
    /// `internal_step` (see the module documentation). A failed step leaves the assembly as
    /// before the call: the network, the controller, the gear selections, the last step's
    /// commands and rates, and what was computed ahead.
    pub fn advance(&mut self, h: f64, internal_step: f64) -> Result<(), Error> {
        crate::params::checked_substeps(h, internal_step)?;
        // A vehicle standing on a slope starts in equilibrium (equilibrium.rs).
        self.settle_initial_state();
        if !self.comm.ahead {
            self.comm.time = self.net.time();
        }
        let target = self.comm.time + h;
        let eps = 1e-9 * internal_step;
        // Only a new interpolation point: nothing to compute.
        if self.comm.ahead && target <= self.net.time() + eps && !self.inputs_changed() {
            self.comm.time = if target >= self.net.time() - eps { self.net.time() } else { target };
            return Ok(());
        }
        let (ahead, slot, time) = (self.comm.ahead, self.comm.slot, self.comm.time);
        // The common case of a master communicating more often than the internal step: the
        // solver goes on from its present state with one step ahead. That state becomes the
        // new anchor (in the slot the present one does not use), which is all an undo needs.
        let from = self.net.time();
        let redo = ahead && time < from - eps && self.inputs_changed();
        let only_ahead = !redo && target - from > eps && target - from < internal_step - eps;
        let mut undo = std::mem::take(&mut self.comm.undo);
        if !only_ahead {
            self.save_snapshot(&mut undo);
        }
        let step = self.net.step_size();
        let result = self.advance_to(target, internal_step);
        self.net.set_step_size(step);
        if result.is_err() {
            if only_ahead {
                self.restore_slot(1 - slot);
            } else {
                self.restore_snapshot(&undo);
            }
            (self.comm.ahead, self.comm.slot, self.comm.time) = (ahead, slot, time);
            // A failing call writes only `scratch` and the slot the step computed ahead does not
            // use: the outputs of that step are still in `out_solver`.
            self.comm.out_solver_valid = ahead;
        }
        self.comm.undo = undo;
        result
    }

    fn advance_to(&mut self, target: f64, internal_step: f64) -> Result<(), Error> {
        let eps = 1e-9 * internal_step;
        if self.comm.ahead {
            self.comm.ahead = false;
            if self.comm.time < self.net.time() - eps && self.inputs_changed() {
                // Drop the step computed ahead: from the anchor to the communication point with
                // the inputs it was computed with, then on with the new ones.
                let slot = self.comm.slot;
                self.restore_slot(slot);
                let piece = self.comm.time - self.net.time();
                if piece > eps {
                    self.step_with_inputs_of(slot, piece)?;
                }
            }
            // Otherwise the step computed ahead is taken as it is: the solver's state stays.
        }
        let rest = target - self.net.time();
        if rest >= internal_step - eps {
            let n = crate::params::checked_substeps(rest, internal_step)?;
            // A communication step of n internal steps (up to rounding: (t + h) − t is not h)
            // takes exactly the internal step, as a step computed ahead does, so that both
            // kinds of master see the same steps bit for bit.
            let hs = rest / n as f64;
            self.net.set_step_size(if (hs - internal_step).abs() <= eps { internal_step } else { substep_on_grid(hs) });
            for _ in 0..n {
                self.step()?;
            }
            self.comm.time = self.net.time();
        } else if rest > eps {
            // Run one internal step ahead of the communication point.
            let slot = 1 - self.comm.slot;
            let mut anchor = std::mem::take(&mut self.comm.slots[slot]);
            self.save_snapshot(&mut anchor);
            self.comm.slots[slot] = anchor;
            let anchor_outputs_ready = self.comm.out_solver_valid;
            let anchor_energy = self.comm.energy_solver;
            if !anchor_outputs_ready {
                let mut scratch = std::mem::take(&mut self.comm.scratch);
                self.wanted_outputs(&mut scratch);
                self.comm.scratch = scratch;
            }
            self.net.set_step_size(internal_step);
            self.step()?;
            let c = &mut self.comm;
            if anchor_outputs_ready {
                std::mem::swap(&mut c.out_anchor, &mut c.out_solver);
            } else {
                std::mem::swap(&mut c.out_anchor, &mut c.scratch);
            }
            c.energy_anchor = anchor_energy;
            self.compute_solver_outputs();
            let c = &mut self.comm;
            c.ahead = true;
            c.ahead_step = internal_step;
            c.slot = slot;
            c.time = target;
        } else {
            self.comm.time = self.net.time();
        }
        Ok(())
    }

    /// Restores the solver's state from the anchor in `slots[slot]`.
    fn restore_slot(&mut self, slot: usize) {
        let anchor = std::mem::take(&mut self.comm.slots[slot]);
        self.restore_snapshot(&anchor);
        self.comm.slots[slot] = anchor;
    }

    /// One step of `h` with the inputs saved in `slots[slot]` (those a step computed ahead was
    /// made with); the step size and the present inputs are kept.
    fn step_with_inputs_of(&mut self, slot: usize, h: f64) -> Result<(), Error> {
        let step = self.net.step_size();
        self.swap_inputs(slot);
        self.net.set_step_size(h);
        let r = self.step();
        self.swap_inputs(slot);
        self.net.set_step_size(step);
        r
    }

    /// The outputs of every wanted block at the solver's present state, into `out_solver`.
    fn compute_solver_outputs(&mut self) {
        let mut out = std::mem::take(&mut self.comm.out_solver);
        self.wanted_outputs(&mut out);
        self.comm.out_solver = out;
        self.comm.out_solver_valid = true;
    }

    /// Swaps the inputs with those saved in `slots[slot]` (no allocation: the vectors trade
    /// places).
    fn swap_inputs(&mut self, slot: usize) {
        let s = &mut self.comm.slots[slot];
        std::mem::swap(&mut self.inputs, &mut s.inputs);
        std::mem::swap(&mut self.external, &mut s.external);
        std::mem::swap(&mut self.external_control, &mut s.external_control);
    }

    /// The communication time (s): the solver's time, or earlier while it runs ahead.
    pub fn communication_time(&self) -> f64 {
        if self.comm.ahead {
            self.comm.time
        } else {
            self.net.time()
        }
    }

    /// Writes every output at the communication time, in `interface().outputs` order, into
    /// `out` (no allocation once every block's outputs are computed; see [`Assembly::output`]):
    /// the solver's state's, or while it runs ahead the interpolant between the anchor and the
    /// solver's time.
    pub fn outputs(&mut self, out: &mut [f64]) {
        for b in 0..self.n_blocks() {
            self.want(b);
        }
        if !self.comm.ahead {
            self.outputs_now(out);
            return;
        }
        let n = out.len().min(self.interface().outputs.len());
        let first_energy = n.saturating_sub(N_ENERGY);
        let live = self.energy(self.net.energy_view());
        let theta = self.interpolation_fraction();
        let anchor = self.anchor_energy();
        for (k, x) in out.iter_mut().enumerate().take(first_energy) {
            *x = self.interpolated(k, theta);
        }
        for (j, x) in out[first_energy..n].iter_mut().enumerate() {
            *x = lerp(anchor[j], live[j], theta);
        }
    }

    /// Every output of the solver's present state, which is the communication time's when the
    /// solver does not run ahead (as after initialization).
    pub fn outputs_now(&self, out: &mut [f64]) {
        let n = out.len().min(self.interface().outputs.len());
        let first_energy = n.saturating_sub(N_ENERGY);
        self.live_outputs(out);
        let live = self.energy(self.net.energy_view());
        out[first_energy..n].copy_from_slice(&live[..n - first_energy]);
    }

    /// Output `k` (in `interface().outputs` order) at the communication time, as
    /// [`Assembly::outputs`] gives it (no allocation). Outputs are computed when they are read:
    /// from the first read of one of a block's outputs on, that block's are computed at every
    /// step end (the first read inside a step computed ahead computes the step again, the same
    /// bit for bit, for its value at the anchor); the energy audit once after each step, at the
    /// first read of one of its outputs.
    pub fn output(&mut self, k: usize) -> f64 {
        let n = self.interface().outputs.len();
        if k >= n {
            return 0.0;
        }
        if k + N_ENERGY >= n {
            let j = k + N_ENERGY - n;
            if self.comm.energy_solver.is_none() {
                self.comm.energy_solver = Some(self.energy(self.net.energy_view()));
            }
            let live = self.comm.energy_solver.expect("computed")[j];
            if !self.comm.ahead {
                return live;
            }
            if self.comm.energy_anchor.is_none() {
                self.comm.energy_anchor = Some(self.anchor_energy());
            }
            return lerp(self.comm.energy_anchor.expect("computed")[j], live, self.interpolation_fraction());
        }
        if let Some(b) = self.block_of_output(k) {
            self.want(b);
        }
        if self.comm.ahead {
            return self.interpolated(k, self.interpolation_fraction());
        }
        if !self.comm.out_solver_valid {
            self.compute_solver_outputs();
        }
        self.comm.out_solver.get(k).copied().unwrap_or(0.0)
    }

    /// The outputs of every wanted block of the solver's present state, into their places.
    fn wanted_outputs(&self, out: &mut [f64]) {
        for b in 0..self.comm.wanted.len() {
            if self.comm.wanted[b] {
                self.live_block_outputs(b, out);
            }
        }
    }

    /// Adds block `b` to the blocks whose outputs are computed, and computes them where they
    /// are needed now: at the solver's state, and while it runs ahead at the anchor too.
    fn want(&mut self, b: usize) {
        if self.comm.wanted.get(b) != Some(&false) {
            return;
        }
        self.comm.wanted[b] = true;
        if !self.comm.out_solver_valid {
            return;
        }
        if !self.comm.ahead {
            let mut out = std::mem::take(&mut self.comm.out_solver);
            self.live_block_outputs(b, &mut out);
            self.comm.out_solver = out;
            return;
        }
        // The anchor's values of the block: from the anchor, the step computed ahead again
        // (the same state, inputs and step, so the same result bit for bit).
        let (slot, time) = (self.comm.slot, self.comm.time);
        let mut undo = std::mem::take(&mut self.comm.undo);
        self.save_snapshot(&mut undo);
        self.restore_slot(slot);
        let mut out = std::mem::take(&mut self.comm.out_anchor);
        self.wanted_outputs(&mut out);
        self.comm.out_anchor = out;
        let redone = self.step_with_inputs_of(slot, self.comm.ahead_step);
        if redone.is_err() {
            // Not seen (it succeeded before): back to the step computed ahead, whose other
            // blocks' values are still in `out_solver`; the anchor's values are in place.
            self.restore_snapshot(&undo);
            let mut out = std::mem::take(&mut self.comm.out_solver);
            self.live_block_outputs(b, &mut out);
            self.comm.out_solver = out;
            self.comm.out_solver_valid = true;
        } else {
            self.compute_solver_outputs();
        }
        self.comm.undo = undo;
        self.comm.ahead = true;
        self.comm.time = time;
    }

    /// The energy audit at the anchor of the step computed ahead.
    fn anchor_energy(&self) -> [f64; N_ENERGY] {
        let c = &self.comm;
        match self.net.checkpoint_energy_view(&c.slots[c.slot].net) {
            Some(view) => self.energy(view),
            None => [0.0; N_ENERGY],
        }
    }

    /// θ of the communication time between the anchor and the solver's time.
    fn interpolation_fraction(&self) -> f64 {
        let c = &self.comm;
        let (ta, tb) = (c.slots[c.slot].net.time(), self.net.time());
        if tb > ta {
            ((c.time - ta) / (tb - ta)).clamp(0.0, 1.0)
        } else {
            1.0
        }
    }

    fn interpolated(&self, k: usize, theta: f64) -> f64 {
        let c = &self.comm;
        let (a, b) = (c.out_anchor.get(k).copied().unwrap_or(0.0), c.out_solver.get(k).copied().unwrap_or(0.0));
        if self.interface().outputs.get(k).is_some_and(|o| o.ty == ValueType::Integer) && theta < 1.0 {
            a
        } else {
            lerp(a, b, theta)
        }
    }
}

/// a + θ·(b − a), exactly b at θ = 1.
fn lerp(a: f64, b: f64, theta: f64) -> f64 {
    if theta >= 1.0 {
        b
    } else {
        a + theta * (b - a)
    }
}

/// `h` rounded to 32 significant bits. A master that passes `t(n+1) − t(n)` instead of its
/// nominal step gives communication steps that differ in their last bits (by up to
/// ulp(t)/h relative: 10⁻¹² at t = 100 s, h = 10 ms); cut into substeps that are not the
/// internal step, those would differ too, and every such difference changes the solver's path
/// (a kept Jacobian is kept only for the same step size). Rounded, they are the same substep;
/// each communication step then ends within 2⁻³²·h of its point (10⁻¹² s at 10 ms), far
/// inside the runtime's 10⁻⁹ tolerance of communication times.
fn substep_on_grid(h: f64) -> f64 {
    if !(h.is_normal() && h > 0.0) {
        return h;
    }
    // The 52-bit fraction rounded to its top 31 bits (32 with the leading one), half up; a carry
    // moves into the exponent as it should. Integer arithmetic: the same bits everywhere.
    const DROP: u32 = 21;
    let bits = h.to_bits() + (1u64 << (DROP - 1));
    f64::from_bits(bits & !((1u64 << DROP) - 1))
}
