//! The vocabulary of block kinds: what a block type a description can use declares (its
//! parameters, ports, input signals and outputs, [`KindSpec`]) and how it is placed in the
//! assembly's network and driven there ([`Place`], [`BlockRuntime`]).
//!
//! Each kind is declared once, in its block's module (`crate::clutch::kind`, …; the kinds that
//! are the assembly's own, the vehicle body, the wheels, the control block and the external
//! torque, in `system_kinds.rs`), and listed in [`crate::CATALOG`]: the names a description may
//! use, the interface and the outputs all come from that list.

use super::build::{Assembly, Commands};
use crate::control::Controller;
use crate::elements::{Network, NetworkBuilder};
use crate::longitudinal::VehicleParams;
use crate::params::ParamSpec;
use crate::solver::{BodyId, ElementId};
use std::fmt::Debug;

/// What a port of a block is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PortKind {
    /// A flange of a mass block: local body index. Two mass flanges joined directly are one rigid
    /// body (their inertias add).
    Mass(usize),
    /// An end of a compliance block (shaft) or a torque source; it must meet a mass flange.
    End(usize),
}

#[derive(Clone, Copy, Debug)]
pub struct PortSpec {
    pub name: &'static str,
    pub kind: PortKind,
    pub optional: bool,
}

/// Which command of the control block (or of the vehicle FMU's external inputs) drives a signal.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Command {
    Throttle,
    /// The engine's starter.
    Start,
    Clutch,
    Gear,
    Range,
    Brake,
    Lock,
    Slope,
    /// Not a vehicle command: constant unless the description gives a source.
    None,
}

/// An input signal of a block.
#[derive(Clone, Copy, Debug)]
pub struct SignalDef {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// Value when nothing drives it.
    pub default: f64,
    pub command: Command,
}

/// A string parameter (a file name).
#[derive(Clone, Copy, Debug)]
pub struct StringParam {
    pub name: &'static str,
    pub default: &'static str,
    pub description: &'static str,
}

/// The type of an exposed value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
}

/// One value the assembly exposes (an FMU output).
#[derive(Clone, Debug, PartialEq)]
pub struct OutputDef {
    pub name: String,
    pub unit: &'static str,
    pub display_unit: Option<&'static str>,
    pub description: String,
    pub ty: ValueType,
}

/// A parameter value of a block by name (the block's own parameters).
pub type Value<'a> = &'a dyn Fn(&str) -> f64;

/// One block type: everything the assembly needs to know of it, declared in one place.
pub struct KindSpec {
    pub name: &'static str,
    pub description: &'static str,
    pub params: Vec<ParamSpec>,
    pub strings: &'static [StringParam],
    pub ports: &'static [PortSpec],
    pub signals: &'static [SignalDef],
    /// The parameters holding the inertias of the block's mass flanges, by local body
    /// ([`PortKind::Mass`]).
    pub inertias: &'static [&'static str],
    /// The block's outputs, named `block.output`, from its parameter values; the block's
    /// [`BlockRuntime::outputs`] writes them in this order.
    pub outputs: fn(block: &str, value: Value) -> Vec<OutputDef>,
    /// Places the block in the assembly's network.
    pub place: fn(&mut Place) -> crate::error::Result<Box<dyn BlockRuntime>>,
}

pub fn real(block: &str, name: &str, unit: &'static str, display_unit: Option<&'static str>, d: &str) -> OutputDef {
    OutputDef { name: format!("{block}.{name}"), unit, display_unit, description: d.to_string(), ty: ValueType::Real }
}

pub fn integer(block: &str, name: &str, d: &str) -> OutputDef {
    OutputDef {
        name: format!("{block}.{name}"),
        unit: "1",
        display_unit: None,
        description: d.into(),
        ty: ValueType::Integer,
    }
}

pub fn no_outputs(_: &str, _: Value) -> Vec<OutputDef> {
    vec![]
}

pub const fn mass(name: &'static str, body: usize) -> PortSpec {
    PortSpec { name, kind: PortKind::Mass(body), optional: false }
}
pub const fn end(name: &'static str, i: usize) -> PortSpec {
    PortSpec { name, kind: PortKind::End(i), optional: false }
}

/// Energy bookkeeping groups of the assembly's energy audit (`energy.*` outputs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    Engine,
    Clutch,
    Gears,
    Tire,
    Rolling,
    Air,
    Grade,
    /// The brakes and the other auxiliary brakes (a retarder).
    Brake,
    Shaft,
    External,
}

/// What a block is to the assembly beyond its own physics: the bodies and elements the
/// assembly reads for the control block, the tire loads and the vehicle outputs.
#[derive(Clone, Copy, Debug)]
pub enum Role {
    None,
    /// The engine: its crank body (the control block reads its speed).
    Engine {
        body: BodyId,
    },
    /// The gearbox: its engaged gear.
    Gearbox {
        gear: i32,
    },
    /// A wheel: its tire element (the assembly sets its load) on `axle` (0 = front), its
    /// body and its brake (a friction coupling to the ground: the control block's hill hold
    /// reads the torque it holds, the initial equilibrium on a slope what it can hold).
    Wheel {
        tire: ElementId,
        axle: usize,
        body: BodyId,
        brake: ElementId,
    },
    /// A clutch: its friction coupling between the bodies of its two sides (the control block
    /// reads its slip and torque).
    Clutch {
        coupling: ElementId,
        side_1: BodyId,
        side_2: BodyId,
    },
    /// The vehicle body.
    Vehicle {
        body: BodyId,
        params: VehicleParams,
    },
    /// The control block (its state machine is the assembly's `Controller`).
    Control,
}

/// What happened in a block, for the event log.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Change {
    pub what: &'static str,
    /// A value that goes with it (the gear engaged), NaN for none.
    pub value: f64,
    /// Whether it is abuse the importer must hear of (fmi2Warning), not only an event.
    pub warning: bool,
}

impl Change {
    pub fn info(what: &'static str) -> Change {
        Change { what, value: f64::NAN, warning: false }
    }
    pub fn with(what: &'static str, value: f64) -> Change {
        Change { what, value, warning: false }
    }
    pub fn warning(what: &'static str, value: f64) -> Change {
        Change { what, value, warning: true }
    }
}

/// A block placed in the assembly's network: how its input signals drive it and what it
/// outputs. Made by its kind's [`KindSpec::place`].
pub trait BlockRuntime: Debug + Send + Sync {
    /// Sets input signal `signal` (an index into the kind's `signals`) to `value`.
    fn set_signal(&mut self, _signal: usize, _value: f64, _net: &mut Network, _commands: &mut Commands) {}

    /// Writes the block's outputs (its kind's `outputs`, in order) of the assembly's present
    /// state through `put` (no allocation).
    fn outputs(&self, _assembly: &Assembly, _put: &mut dyn FnMut(f64)) {}

    /// Called after every internal step (piece): a block with discrete state of its own (an
    /// engine that stalls) updates it.
    fn after_step(&mut self, _net: &mut Network) {}

    /// A discrete state of the block whose changes are events for the log (an engaged gear, a
    /// clutch's lock), read before and after every internal step; 0 for none.
    fn watch(&self, _net: &Network) -> i64 {
        0
    }

    /// The event of a change of [`BlockRuntime::watch`] from `before` to `after`.
    fn change(&self, _before: i64, _after: i64) -> Option<Change> {
        None
    }

    /// Checked after every internal step: an error refuses the step (the assembly is put back
    /// as before it), with the message.
    fn check(&self, _net: &Network) -> Result<(), String> {
        Ok(())
    }

    fn role(&self) -> Role {
        Role::None
    }

    /// State of the block kept beside the network (a gearbox's gear and range), saved in the
    /// assembly's snapshots.
    fn discrete_state(&self) -> (i32, i32) {
        (0, 0)
    }
    fn set_discrete_state(&mut self, _state: (i32, i32)) {}

    fn box_clone(&self) -> Box<dyn BlockRuntime>;
}

impl Clone for Box<dyn BlockRuntime> {
    fn clone(&self) -> Self {
        self.box_clone()
    }
}

/// What a kind's `place` gets: the block's checked parameter values, its bodies and port ends,
/// the network being built and what the assembly's own kinds need.
pub struct Place<'a> {
    /// The block's name in the description.
    pub name: &'a str,
    pub(super) spec: &'a KindSpec,
    pub(super) values: &'a [f64],
    /// The block's string parameters, in `strings` order.
    pub strings: &'a [String],
    /// The network body of each of the block's local mass bodies ([`PortKind::Mass`]).
    pub(super) bodies: &'a [BodyId],
    /// The body each of the block's compliance ends ([`PortKind::End`]) meets, if connected.
    pub(super) ends: &'a [Option<BodyId>],
    pub builder: &'a mut NetworkBuilder,
    pub(super) categories: &'a mut Vec<Option<Category>>,
    /// The text of a file the description names (a tire file).
    pub read: &'a dyn Fn(&str) -> Result<String, String>,
    /// The vehicle's parameters and body, if the description has a vehicle.
    pub vehicle: Option<(VehicleParams, BodyId)>,
    /// The control block's state machine, set by the control block.
    pub controller: &'a mut Option<Controller>,
    /// Wheels placed on each axle so far.
    pub wheels_per_axle: &'a mut [usize; 3],
    pub(super) error_at_block: &'a dyn Fn(&str) -> crate::Error,
}

impl Place<'_> {
    /// The value of parameter `name` of the block (checked against its range).
    pub fn value(&self, name: &str) -> f64 {
        let i = self.spec.params.iter().position(|p| p.name == name);
        self.values[i.unwrap_or_else(|| panic!("kind '{}' declares no parameter '{name}'", self.spec.name))]
    }
    /// The network body of local mass body `local`.
    pub fn body(&self, local: usize) -> BodyId {
        self.bodies[local]
    }
    /// The body compliance end `end` meets, or an error naming the block.
    pub fn end(&self, end: usize, what: &str) -> crate::error::Result<BodyId> {
        self.ends.get(end).copied().flatten().ok_or_else(|| self.error_at_block(what))
    }
    /// Books element `e` under energy category `c`.
    pub fn tag(&mut self, e: ElementId, c: Category) {
        if self.categories.len() <= e {
            self.categories.resize(e + 1, None);
        }
        self.categories[e] = Some(c);
    }
    /// `e` as an error of this block, at its lines in the description:
    /// "FILE:LINE: block 'NAME': e".
    pub fn error(&self, e: impl std::fmt::Display) -> crate::Error {
        (self.error_at_block)(&format!("block '{}': {e}", self.name))
    }
    /// `e` as an error at the block's lines in the description: "FILE:LINE: block 'NAME': e".
    pub fn error_at_block(&self, e: &str) -> crate::Error {
        (self.error_at_block)(&format!("block '{}': {e}", self.name))
    }
}

/// The block type called `name`.
pub fn kind(name: &str) -> Option<KindSpec> {
    crate::CATALOG.iter().map(|make| make()).find(|k| k.name == name)
}

/// The names of the block types a description can use, in catalog order.
pub fn kind_names() -> Vec<&'static str> {
    crate::CATALOG.iter().map(|make| make().name).collect()
}
