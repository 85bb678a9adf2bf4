//! What an assembly reports: the engine's and vehicle's speeds, the gear, the control phase,
//! the energy audit and every block's outputs.

use super::super::kinds::{Category, Role};
use super::Assembly;
use crate::control::Controller;
use crate::elements::EnergyView;

/// The energy audit: engine work + external work = kinetic + every loss + grade + stored + balance.
/// The number of energy-audit outputs (the last outputs of every assembly).
pub const N_ENERGY: usize = 13;

pub const ENERGY_OUTPUTS: &[(&str, &str); N_ENERGY] = &[
    ("engine_work", "Work the engine delivered to the crank since the start"),
    ("external_work", "Work of external torque sources since the start"),
    ("kinetic", "Kinetic energy gained since the start"),
    ("clutch", "Energy dissipated in clutch slip and lock-up"),
    ("gears", "Energy lost in gear meshes, differentials and their locks"),
    ("tire_slip", "Energy dissipated in tire slip"),
    ("rolling", "Energy lost to rolling resistance"),
    ("air", "Energy lost to air drag"),
    ("brakes", "Energy dissipated in the brakes"),
    ("shafts", "Energy dissipated in shaft damping"),
    ("grade", "Potential energy gained on the slope"),
    ("stored", "Elastic energy stored in shafts, tires and stuck couplings (change since the start)"),
    ("balance", "Residual of the energy audit (engine + external work minus everything above)"),
];

impl Assembly {
    pub fn engine_speed(&self) -> f64 {
        self.links.engine_body.map_or(0.0, |b| self.net.speed(b))
    }
    pub fn vehicle_speed(&self) -> f64 {
        self.links.vehicle.as_ref().map_or(0.0, |(b, _)| self.net.speed(*b))
    }
    pub fn distance(&self) -> f64 {
        self.links.vehicle.as_ref().map_or(0.0, |(b, _)| self.net.angle(*b))
    }
    pub fn gear(&self) -> i32 {
        match self.gearbox.map(|i| self.blocks[i].role()) {
            Some(Role::Gearbox { gear }) => gear,
            _ => 0,
        }
    }
    /// The control block's state machine, if the assembly has one.
    pub fn controller(&self) -> Option<&Controller> {
        self.control.as_ref()
    }
    pub fn control_phase(&self) -> i32 {
        self.control.as_ref().map(|c| c.phase().code()).unwrap_or(0)
    }

    /// The energy-audit outputs ([`ENERGY_OUTPUTS`] order) of a state of this assembly's network.
    pub(in crate::assembly) fn energy(&self, net: EnergyView) -> [f64; N_ENERGY] {
        let mut work = [0.0; 10];
        let mut lost = [0.0; 10];
        let mut stored = 0.0;
        for e in 0..self.net.n_elements() {
            let Some(cat) = self.categories.get(e).copied().flatten() else { continue };
            let i = cat as usize;
            // As `Network::dissipated`, with the stored energy (a quadrature for a tire)
            // evaluated once.
            let (w, now) = (net.work(e), net.stored_energy(e));
            work[i] += w;
            lost[i] += -w - (now - self.stored0[e]);
            stored += now - self.stored0[e];
        }
        use Category as C;
        let engine = work[C::Engine as usize];
        let external = work[C::External as usize];
        let kinetic = net.kinetic_energy() - self.kinetic0;
        let grade = -work[C::Grade as usize];
        let losses = [C::Clutch, C::Gears, C::Tire, C::Rolling, C::Air, C::Brake, C::Shaft].map(|c| lost[c as usize]);
        let balance = engine + external - kinetic - losses.iter().sum::<f64>() - grade - stored;
        [
            engine, external, kinetic, losses[0], losses[1], losses[2], losses[3], losses[4], losses[5], losses[6],
            grade, stored, balance,
        ]
    }

    /// Writes every output of the solver's present state but the energy audit (the last
    /// [`N_ENERGY`]), in `interface().outputs` order, into `out` (no allocation);
    /// [`Assembly::outputs`] gives all of them at the communication time.
    pub(in crate::assembly) fn live_outputs(&self, out: &mut [f64]) {
        for b in 0..self.blocks.len() {
            self.live_block_outputs(b, out);
        }
    }

    /// Writes the outputs of block `b` of the solver's present state into their places in `out`
    /// (`interface().outputs` order; no allocation).
    pub(in crate::assembly) fn live_block_outputs(&self, b: usize, out: &mut [f64]) {
        let (Some(blk), Some(&(first, count))) = (self.blocks.get(b), self.out_blocks.get(b)) else { return };
        let Some(out) = out.get_mut(first..first + count) else { return };
        let mut slots = out.iter_mut();
        blk.outputs(self, &mut |x| {
            if let Some(slot) = slots.next() {
                *slot = x;
            }
        });
    }

    /// (first output, number of outputs) of every block, and the block of every output but the
    /// energy audit (the last [`N_ENERGY`]).
    pub(super) fn output_layout(&self) -> (Vec<(usize, usize)>, Vec<usize>) {
        let mut blocks = Vec::with_capacity(self.blocks.len());
        let mut of = Vec::new();
        for (b, blk) in self.blocks.iter().enumerate() {
            let mut count = 0;
            blk.outputs(self, &mut |_| count += 1);
            blocks.push((of.len(), count));
            of.extend(std::iter::repeat_n(b, count));
        }
        (blocks, of)
    }

    /// The block whose outputs include output `k` (`None` for the energy audit).
    pub(in crate::assembly) fn block_of_output(&self, k: usize) -> Option<usize> {
        self.output_block.get(k).copied()
    }

    pub(in crate::assembly) fn n_blocks(&self) -> usize {
        self.blocks.len()
    }
}
