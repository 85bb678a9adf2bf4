//! The standalone face of a block: what a block declares to become an FMU of its own through
//! the FMU library's one generic wrapper — its name and documentation, its parameters, inputs
//! and outputs (name, unit, type and meaning together), the tag of its saved states — and how
//! it is built, driven, read and saved. Nothing here knows FMI: the wrapper (crates/fmus) maps
//! the face to value references and the FMI calls.
//!
//! The blocks with such a face are listed once, in [`crate::standalone_blocks!`].

use crate::params::{ParamSpec, SignalSpec};
use crate::solver::state::{decode, encode, NetworkState};
use crate::solver::{BlockElement, Method, Network};

/// The solver of every standalone block: extrapolated linearly implicit Euler of order 2.
pub const METHOD: Method = Method::Implicit { order: 2 };

/// How the solver is described in a block's documentation, as a literal (for `concat!` in a
/// [`Face::notes`]); [`SOLVER_NOTE`] is the same text as a constant.
#[macro_export]
macro_rules! solver_note {
    () => {
        "Inputs are held over a communication step, which is cut into equal internal steps no \
         longer than <code>internal_step</code> and integrated by extrapolated linearly implicit \
         Euler steps (order 2); friction couplings switch between slip and stick (Karnopp) at \
         internal-step boundaries."
    };
}

/// How the solver is described in a block's documentation.
pub const SOLVER_NOTE: &str = solver_note!();

/// The type of an input or output value. Integer and Boolean values reach the block as the
/// numbers they are (a Boolean as 0 or 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
    Boolean,
}

/// An input of a standalone block.
#[derive(Clone, Copy, Debug)]
pub struct Input {
    /// Its name, unit (Real only) and meaning.
    pub signal: SignalSpec,
    /// Real or Integer.
    pub kind: ValueType,
    /// Its value until the importer sets one.
    pub start: f64,
    /// The range the importer may set (the FMU refuses values outside it), if any.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// A value that makes the block do something (tests and examples drive it with this).
    pub example: f64,
}

impl Input {
    /// A Real input.
    pub const fn real(signal: SignalSpec, start: f64, example: f64) -> Input {
        Input { signal, kind: ValueType::Real, start, min: None, max: None, example }
    }
    /// An Integer input (no unit) with its range.
    pub const fn integer(
        name: &'static str,
        description: &'static str,
        start: f64,
        [min, max]: [f64; 2],
        example: f64,
    ) -> Input {
        let signal = SignalSpec { name, unit: "1", display_unit: None, description };
        Input { signal, kind: ValueType::Integer, start, min: Some(min), max: Some(max), example }
    }
    /// This input with the lower bound `min`.
    pub const fn at_least(self, min: f64) -> Input {
        Input { min: Some(min), ..self }
    }
}

/// An output of a standalone block.
#[derive(Clone, Copy, Debug)]
pub struct Output {
    /// Its name, unit (Real only) and meaning.
    pub signal: SignalSpec,
    pub kind: ValueType,
    /// The inputs it depends on directly (within the same communication point).
    pub depends_on: &'static [&'static str],
}

impl Output {
    /// A Real output.
    pub const fn real(signal: SignalSpec, depends_on: &'static [&'static str]) -> Output {
        Output { signal, kind: ValueType::Real, depends_on }
    }
    /// A Real state output (no direct feedthrough).
    pub const fn state(signal: SignalSpec) -> Output {
        Output::real(signal, &[])
    }
    /// An Integer or Boolean output (no unit) without direct feedthrough.
    pub const fn discrete(kind: ValueType, name: &'static str, description: &'static str) -> Output {
        Output { signal: SignalSpec { name, unit: "1", display_unit: None, description }, kind, depends_on: &[] }
    }
}

/// A torque signal (N·m).
pub const fn torque(name: &'static str, description: &'static str) -> SignalSpec {
    SignalSpec { name, unit: "N.m", display_unit: None, description }
}

/// An energy state output (J, shown in kJ): what a block has dissipated since the start, for
/// an energy audit across the components of a co-simulation.
pub const fn energy(name: &'static str, description: &'static str) -> Output {
    Output::state(SignalSpec { name, unit: "J", display_unit: Some("kJ"), description })
}

/// A speed state output (rad/s, shown in rpm).
pub const fn speed(name: &'static str, description: &'static str) -> Output {
    Output::state(SignalSpec { name, unit: "rad/s", display_unit: Some("rpm"), description })
}

/// An angle state output (rad, shown in deg).
pub const fn angle(name: &'static str, description: &'static str) -> Output {
    Output::state(SignalSpec { name, unit: "rad", display_unit: Some("deg"), description })
}

/// A String parameter (the name of a file in the FMU's resources).
#[derive(Clone, Copy, Debug)]
pub struct StringParam {
    pub name: &'static str,
    pub description: &'static str,
    pub default: &'static str,
}

/// Everything a block's FMU declares. Its variables come in this order: the parameter groups,
/// the String parameters, the inputs, the outputs (with [`Face::earlier`], the variables of the
/// earlier interface in this order, then those added since in this order).
#[derive(Clone, Copy, Debug)]
pub struct Face {
    /// The model name (`Retarder`): the FMU is `<model_name>.fmu`.
    pub model_name: &'static str,
    /// One line for the modelDescription.
    pub description: &'static str,
    /// The documentation page: its title, the block's equations and the notes below them (the
    /// whole text: most end with [`SOLVER_NOTE`]).
    pub title: &'static str,
    pub equations: &'static str,
    pub notes: &'static str,
    /// The parameters, in groups (the block's own, the solver's `internal_step`).
    pub params: &'static [&'static [ParamSpec]],
    pub strings: &'static [StringParam],
    pub inputs: &'static [Input],
    pub outputs: &'static [Output],
    /// Files the FMU carries in its resources: path and contents.
    pub resources: &'static [(&'static str, &'static str)],
    /// The four-byte tag of its saved states ([`crate::solver::state::encode`]).
    pub tag: [u8; 4],
    /// The default experiment: stop time and communication step (s).
    pub stop_time: f64,
    pub step: f64,
    /// For an interface that gained variables after it was published: how many of the
    /// parameter groups, inputs and outputs it had. Those come first, so that they keep their
    /// value references; the block sees its inputs and outputs in declaration order all the
    /// same.
    pub earlier: Option<Earlier>,
}

/// The extent of an earlier interface ([`Face::earlier`]): the first `params` parameter groups
/// (with the String parameters), `inputs` inputs and `outputs` outputs of a [`Face`].
#[derive(Clone, Copy, Debug)]
pub struct Earlier {
    pub params: usize,
    pub inputs: usize,
    pub outputs: usize,
}

impl Face {
    /// A face with no String parameters and no resources (set the fields to add them).
    pub const BASE: Face = Face {
        model_name: "",
        description: "",
        title: "",
        equations: "",
        notes: "",
        params: &[],
        strings: &[],
        inputs: &[],
        outputs: &[],
        resources: &[],
        tag: *b"____",
        stop_time: 1.0,
        step: 1e-3,
        earlier: None,
    };

    /// Every parameter, in declaration order.
    pub fn all_params(&self) -> impl Iterator<Item = &'static ParamSpec> {
        self.params.iter().flat_map(|group| group.iter())
    }
}

/// The parameter values a block is built from, by name.
pub trait Params {
    /// The value of the numeric parameter `name` (Real or Integer; NaN if there is none, which
    /// the range check refuses by name). Not yet range-checked.
    fn value(&self, name: &str) -> f64;
    /// The value of the String parameter `name` ("" if there is none).
    fn string(&self, name: &str) -> &str;
}

/// Numeric values by name from a function (a block with no String parameter, in tests).
impl<F: Fn(&str) -> f64> Params for F {
    fn value(&self, name: &str) -> f64 {
        self(name)
    }
    fn string(&self, _name: &str) -> &str {
        ""
    }
}

/// A block that is an FMU of its own.
pub trait Standalone: Clone + Send + Sync + 'static {
    /// The block elements of its network.
    type Elem: BlockElement;

    const FACE: Face;

    /// Whether entering initialization builds the block already, from the start values, so
    /// that the outputs can be read in initialization mode (errors are reported when leaving
    /// it, after the importer has set every parameter). Without, the block is built when
    /// initialization ends and [`Standalone::unbuilt_outputs`] gives the outputs before.
    const BUILD_AT_ENTER: bool = true;

    /// The block from its parameter values (every parameter of [`Face::params`] and
    /// [`Face::strings`]; the values are not yet range-checked) and its inputs (in
    /// [`Face::inputs`] order). The error names the bad parameter, its value and the allowed
    /// range.
    fn build(p: &dyn Params, inputs: &[f64]) -> crate::error::Result<Self>;

    /// The outputs while the block is not built (see [`Standalone::BUILD_AT_ENTER`]), written
    /// to `out`; `false` (the default) keeps the outputs as they are.
    fn unbuilt_outputs(_p: &dyn Params, _inputs: &[f64], _out: &mut [f64]) -> bool {
        false
    }

    /// Holds `inputs` ([`Face::inputs`] order) for the next steps.
    fn set_inputs(&mut self, inputs: &[f64]);

    /// Writes the outputs ([`Face::outputs`] order) at the present state with `inputs` (for the
    /// outputs that depend on them directly); no allocation. It may refresh what the outputs
    /// are computed from (the tire's load), not what the next step sees.
    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]);

    /// The network that holds the block's evolving state, if it has one; a block without
    /// (the Control block) gives its own [`Standalone::advance`], [`Standalone::save`] and
    /// [`Standalone::restore`].
    fn network(&self) -> Option<&Network<Self::Elem>>;
    fn network_mut(&mut self) -> Option<&mut Network<Self::Elem>>;

    /// Holds `inputs` and advances over the communication step from `time` to `time + h` in
    /// `n` equal internal steps; a failed step leaves the block as before.
    fn advance(&mut self, inputs: &[f64], _time: f64, h: f64, n: usize) -> crate::error::Result<()> {
        self.set_inputs(inputs);
        match self.network_mut() {
            Some(net) => {
                net.set_step_size(h / n as f64);
                net.steps_or_undo(n)
            }
            None => Ok(()),
        }
    }

    /// Passes the events of the steps taken since the last call (a stall, a start) to `f`,
    /// each with its time on the importer's clock and what happened (`"engine: stalled"`), and
    /// forgets them; `end` is the importer's time at the end of the last step. No allocation.
    /// By default a block has none.
    fn take_events(&mut self, _end: f64, _f: &mut dyn FnMut(f64, &str)) {}

    /// The saved-state bytes of `block` (`None` before it is built): by default its network's
    /// state under [`Face::tag`].
    fn save(block: Option<&Self>, out: &mut Vec<u8>) -> Result<(), String> {
        encode(&Self::FACE.tag, &block.and_then(|b| b.network()).map(|n| n.state()), out)
    }

    /// The block of bytes written by [`Standalone::save`]: built by `build` (from the
    /// parameters of the same saved state) and given the saved state.
    fn restore(bytes: &[u8], build: &dyn Fn() -> crate::error::Result<Self>) -> Result<Option<Self>, String> {
        match decode::<Option<NetworkState<Self::Elem>>>(&Self::FACE.tag, bytes)? {
            Some(state) => {
                let mut block = build()?;
                if let Some(net) = block.network_mut() {
                    net.set_state(state)?;
                }
                Ok(Some(block))
            }
            None => Ok(None),
        }
    }
}
