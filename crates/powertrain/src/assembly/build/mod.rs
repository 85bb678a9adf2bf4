//! Compiles a [`Description`] onto one [`Network`] and runs it: the block catalog's bodies are
//! created (flanges joined directly become one rigid body), shafts and couplings connect them,
//! and every internal step applies the signals (control block, constants, sines, steps, FMU
//! inputs), the axle loads and the slope before the solver step.
//!
//! - [`interface`]: the variables an assembly exposes, from the description alone (and the
//!   checks of its blocks that building shares);
//! - [`compile`]: description → network (bodies, connections, every kind's placement);
//! - [`step`]: one internal step, cut into pieces at the control block's events;
//! - [`outputs`]: what the assembly reports (speeds, the energy audit, every block's outputs).
//!
//! [`Description`]: super::desc::Description

use super::kinds::{BlockRuntime, Category, Command, SignalDef};
pub use super::kinds::{OutputDef, ValueType};
use super::links::Links;
use super::signal::Source;
use crate::control::{Controller, Measured};
use crate::elements::Network;

pub mod compile;
pub mod interface;
pub mod outputs;
pub mod step;

pub use interface::{InputDef, Interface, ParamDef, StringParamDef};
pub use outputs::{ENERGY_OUTPUTS, N_ENERGY};
pub use step::{Event, Events, LOCATE_TOLERANCE, MAX_EVENTS};

/// Commands of the control block, or the vehicle's external inputs.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Commands {
    pub throttle: f64,
    /// The engine's starter: at 0.5 or more it cranks a stopped engine.
    pub start: f64,
    pub clutch: f64,
    pub gear: i32,
    pub range: i32,
    pub brake: f64,
    pub lock: f64,
    pub slope: f64,
}

impl Default for Commands {
    fn default() -> Self {
        Commands { throttle: 0.0, start: 0.0, clutch: 0.0, gear: 0, range: 0, brake: 0.0, lock: 0.0, slope: 0.0 }
    }
}

impl Commands {
    /// The control block's commands (it drives neither the range nor the differential locks),
    /// with the external slope.
    pub(super) fn from_control(c: crate::control::Commands, slope: f64) -> Commands {
        Commands {
            throttle: c.throttle,
            start: 0.0,
            clutch: c.clutch,
            gear: c.gear,
            range: 0,
            brake: c.brake,
            lock: 0.0,
            slope,
        }
    }

    fn get(&self, c: Command) -> f64 {
        match c {
            Command::Throttle => self.throttle,
            Command::Start => self.start,
            Command::Clutch => self.clutch,
            Command::Gear => self.gear as f64,
            Command::Range => self.range as f64,
            Command::Brake => self.brake,
            Command::Lock => self.lock,
            Command::Slope => self.slope,
            Command::None => 0.0,
        }
    }
}

#[derive(Clone, Debug)]
struct SignalRt {
    block: usize,
    /// The signal's index in its block's kind.
    signal: usize,
    def: SignalDef,
    source: Source,
    /// Index into `inputs` when the source is an FMU input.
    input: Option<usize>,
}

/// An assembled drivetrain, ready to step.
#[derive(Clone, Debug)]
pub struct Assembly {
    pub name: String,
    pub(super) net: Network,
    pub(super) blocks: Vec<Box<dyn BlockRuntime>>,
    signals: Vec<SignalRt>,
    pub(super) inputs: Vec<f64>,
    pub(super) control: Option<Controller>,
    /// External commands (used when there is no control block or `external_control` is set).
    pub external: Commands,
    pub external_control: bool,
    pub(super) commands: Commands,
    gearbox: Option<usize>,
    wheels_per_axle: [usize; 3],
    /// The blocks' fixed roles, found once (links.rs).
    pub(super) links: Links,
    pub(super) acceleration: f64,
    /// Rates of what the control block measures over the last step (per second: the engine
    /// speed's and the vehicle speed's from `Network::step_rate`, the clutch and brake torques'
    /// from their values at the ends of the step), for locating its conditions.
    pub(super) rates: Measured,
    /// The communication time and the step computed ahead of it (comm.rs).
    pub(super) comm: super::comm::Comm,
    /// (first output, number of outputs) of every block.
    out_blocks: Vec<(usize, usize)>,
    /// The block of every output but the energy audit.
    output_block: Vec<usize>,
    categories: Vec<Option<Category>>,
    events: Events,
    /// Every block's [`BlockRuntime::watch`] at the start of the step being taken.
    watched: Vec<i64>,
    /// The name of every block, for the event log.
    block_names: Vec<String>,
    pub(super) stored0: Vec<f64>,
    pub(super) kinetic0: f64,
    interface: Interface,
}

/// Parameter values that override the description (an FMU's parameters).
pub trait Overrides {
    fn real(&self, name: &str) -> Option<f64>;
    fn string(&self, name: &str) -> Option<String>;
}

/// No overrides: the description's values.
pub struct NoOverrides;
impl Overrides for NoOverrides {
    fn real(&self, _: &str) -> Option<f64> {
        None
    }
    fn string(&self, _: &str) -> Option<String> {
        None
    }
}

impl Assembly {
    pub(super) fn reset_energy_baseline(&mut self) {
        let n = self.categories.len();
        self.categories.resize(n.max(self.element_count()), None);
        self.stored0 = (0..self.element_count()).map(|e| self.net.stored_energy(e)).collect();
        self.kinetic0 = self.net.kinetic_energy();
    }

    fn element_count(&self) -> usize {
        self.net.n_elements()
    }

    pub fn interface(&self) -> &Interface {
        &self.interface
    }
    pub fn network(&self) -> &Network {
        &self.net
    }
    pub fn time(&self) -> f64 {
        self.net.time()
    }
    pub fn internal_step(&self) -> f64 {
        self.net.step_size()
    }
    /// See [`Network::set_jacobian_reuse`].
    pub fn set_jacobian_reuse(&mut self, steps: usize) {
        self.net.set_jacobian_reuse(steps);
    }
    pub fn set_internal_step(&mut self, h: f64) {
        self.net.set_step_size(h);
    }
    /// Sets the value of own input `i` (in `interface().inputs` order).
    pub fn set_input(&mut self, i: usize, value: f64) {
        if let Some(x) = self.inputs.get_mut(i) {
            *x = value;
        }
    }
    pub fn commands(&self) -> Commands {
        self.commands
    }
}
