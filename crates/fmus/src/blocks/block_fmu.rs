//! The FMI face every block FMU with a state shares: [`BlockFmu`] implements [`fmi2::Model`]
//! once, a block supplies what is its own through [`Block`].
//!
//! The shared life cycle: the block's simulation object (its *sim*, usually a small
//! [`Network`] over the library's block elements, `powertrain::elements::Network`) is built from the parameter values at initialization, a communication step is
//! cut into equal internal steps no longer than the `internal_step` parameter and the inputs
//! are held over it, the outputs are written after each step, and the FMU state is the sim's
//! evolving state framed under the block's four-byte tag.

use crate::iface;
use fmi2::{Log, Model, Values};
use powertrain::params::checked_substeps;
use powertrain::solver::{BlockElement, Network};

/// What a block FMU supplies to [`BlockFmu`]: its value references (in `self`), how to build
/// its sim from the parameters, how the inputs drive it and what it outputs.
pub(crate) trait Block: Clone + Send + 'static {
    /// What evolves: built from the parameters, advanced by the steps, saved in FMU states.
    type Sim: Clone + Send + 'static;

    /// The block elements of the sim's network: `powertrain::elements::Block` for most blocks,
    /// the engine's or the cylinders' own element for the Engine, Dynamometer and Piston engine.
    type Elem: BlockElement;

    /// The four-byte tag of the block's FMU-state bytes (`powertrain::solver::state::encode`).
    const TAG: [u8; 4];

    /// Whether `enter_initialization` builds the sim already, from the start values, so that
    /// the outputs can be read in initialization mode (errors are reported at
    /// `exit_initialization`, after the importer has set every parameter). Without, the sim is
    /// built at `exit_initialization` only and [`Block::write_unbuilt_outputs`] writes the
    /// outputs before.
    const BUILD_AT_ENTER: bool = true;

    /// The value reference of the `internal_step` parameter (a communication step is cut into
    /// equal substeps no longer than it).
    fn internal_step(&self) -> u32;

    /// A new sim from the parameter (and input) values; the error names the bad parameter.
    fn build(&self, v: &Values) -> Result<Self::Sim, String>;

    /// Holds the inputs in `v` and advances `sim` by `n` internal steps of `h`. On `Err` the
    /// sim's evolving state must be as before (`Network::steps_or_undo`).
    fn advance(&self, sim: &mut Self::Sim, v: &Values, h: f64, n: usize) -> Result<(), String>;

    /// Writes the outputs of `sim` (and those with direct feedthrough from the inputs in `v`).
    /// It may update what the outputs are computed from (the Tire's load and vehicle speed), not
    /// what the next step sees.
    fn write_outputs(&self, sim: &mut Self::Sim, v: &mut Values);

    /// Passes the events of the step just taken (from `time` by `step`) to `log` (`logEvents`,
    /// formatted only when the importer listens). By default a block has none.
    fn log_events(&self, _sim: &mut Self::Sim, _time: f64, _step: f64, _log: &mut dyn Log) {}

    /// The outputs while there is no sim (see [`Block::BUILD_AT_ENTER`]); by default they keep
    /// their values.
    fn write_unbuilt_outputs(&self, _v: &mut Values) {}

    /// The network that holds the sim's evolving state.
    fn network(sim: &Self::Sim) -> &Network<Self::Elem>;
    fn network_mut(sim: &mut Self::Sim) -> &mut Network<Self::Elem>;

    /// The FMU-state bytes of `sim` (`None` before it is built). By default the network's state
    /// under [`Block::TAG`].
    fn save(&self, sim: Option<&Self::Sim>, out: &mut Vec<u8>) -> Result<(), String> {
        iface::save_network(&Self::TAG, sim.map(Self::network), out)
    }

    /// The sim of bytes written by [`Block::save`], built from `v` (the parameters of the same
    /// FMU state, already restored) and given the saved state. By default the network's state.
    fn restore(&self, v: &Values, bytes: &[u8]) -> Result<Option<Self::Sim>, String> {
        iface::restore_network(&Self::TAG, bytes, || self.build(v), Self::network_mut)
    }
}

/// A block as an FMI model: the block's value references and its sim, once built.
#[derive(Clone)]
pub(crate) struct BlockFmu<B: Block> {
    block: B,
    sim: Option<B::Sim>,
}

impl<B: Block> BlockFmu<B> {
    /// The model of `block`, not yet initialized.
    pub(crate) fn boxed(block: B) -> Box<dyn Model> {
        Box::new(BlockFmu { block, sim: None })
    }

    fn write_outputs(&mut self, v: &mut Values) {
        match &mut self.sim {
            Some(sim) => self.block.write_outputs(sim, v),
            None => self.block.write_unbuilt_outputs(v),
        }
    }
}

impl<B: Block> Model for BlockFmu<B> {
    fn enter_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        if B::BUILD_AT_ENTER {
            self.sim = self.block.build(v).ok();
        }
        self.write_outputs(v);
        Ok(())
    }
    fn exit_initialization(&mut self, v: &mut Values, _log: &mut dyn Log) -> Result<(), String> {
        self.sim = Some(self.block.build(v)?);
        self.write_outputs(v);
        Ok(())
    }
    fn do_step(&mut self, v: &mut Values, time: f64, h: f64, log: &mut dyn Log) -> Result<(), String> {
        // Refuse a step with too many substeps before changing anything.
        let n = checked_substeps(h, v.real(self.block.internal_step()))?;
        let sim = self.sim.as_mut().ok_or("the model is not initialized")?;
        self.block.advance(sim, v, h / n as f64, n)?;
        self.block.log_events(sim, time, h, log);
        self.block.write_outputs(sim, v);
        Ok(())
    }
    fn update_outputs(&mut self, v: &mut Values) {
        self.write_outputs(v);
    }
    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), String> {
        self.block.save(self.sim.as_ref(), out)
    }
    fn deserialize(&mut self, v: &Values, bytes: &[u8]) -> Result<(), String> {
        self.sim = self.block.restore(v, bytes)?;
        Ok(())
    }
    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }
}
