//! Transmission blocks (paper §2.5; article (7)): 7 forward + reverse with a normal/reduced
//! range (14 forward ratios), 5 forward + reverse, and a single ratio.
//!
//! Equations (paper §2.5): see [`EQUATIONS`]; in steady state T_out = η·i·T_in driving (power
//! in → out) and T_out = i·T_in/η in overrun (power out → in).
//!
//! The input shaft (J_in) and the output shaft (J_out) are bodies joined by a positive mesh
//! coupling of port rate ω_in/i − ω_out, so the output inertia is reflected to the input through
//! the engaged ratio by the solver itself. Neutral disconnects the two. The box is
//! unsynchronised (article (7)): engaging a gear at a speed mismatch is a perfectly inelastic
//! impact of the two shafts, with the energy lost booked to the gearbox; synchronisers are not
//! modelled. Gear: −1 reverse, 0 neutral, 1..n forward; range: 0 normal, 1 reduced.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
ω_in = i·ω_out,   i = i_gear·i_range   (i < 0 in reverse)
J_in·dω_in/dt  = T_in − T_m/i                    dφ_in/dt  = ω_in
J_out·dω_out/dt = e·T_m − T_out                  dφ_out/dt = ω_out
driving  (power in → out):  e = η     (T_out = η·i·T_in in steady state)
overrun  (power out → in):  e = 1/η   (losses always oppose the power flow)
neutral: T_m = 0 (the shafts are disconnected)";

use crate::assembly::kinds::{
    integer, mass, real, BlockRuntime, Category, Change, Command, KindSpec, Place, Role, SignalDef,
};
use crate::assembly::{Assembly, Commands};
use crate::params::{spec, ParamSpec, SignalSpec, SOLVER_PARAMS};
use crate::solver::state::{decode, encode, NetworkState};
use crate::solver::{BlockElement, BodyId, Coupling, ElementId, Network, NetworkBuilder, Ports};
use crate::standalone::{angle, energy, speed, torque, Face, Input, Output, Params, Standalone, ValueType, METHOD};
use std::marker::PhantomData;

macro_rules! ratio {
    ($name:expr, $default:expr, $desc:expr) => {
        ParamSpec {
            name: $name,
            unit: "1",
            display_unit: None,
            default: $default,
            min: 0.05,
            max: 50.0,
            integer: false,
            description: $desc,
        }
    };
}

const COMMON: [ParamSpec; 3] = [
    ParamSpec {
        name: "efficiency",
        unit: "1",
        display_unit: None,
        default: 0.97,
        min: 0.5,
        max: 1.0,
        integer: false,
        description: "Mesh efficiency; losses oppose the power flow in driving and overrun",
    },
    ParamSpec {
        name: "J_in",
        unit: "kg.m2",
        display_unit: None,
        default: 0.1,
        min: 1e-9,
        max: 1e6,
        integer: false,
        description: "Inertia of the input shaft with its gears",
    },
    ParamSpec {
        name: "J_out",
        unit: "kg.m2",
        display_unit: None,
        default: 0.1,
        min: 1e-9,
        max: 1e6,
        integer: false,
        description: "Inertia of the output shaft with its gears",
    },
];

pub const PARAMS_7R: &[ParamSpec] = &[
    ratio!("ratio_1", 7.53, "Ratio of gear 1"),
    ratio!("ratio_2", 5.38, "Ratio of gear 2"),
    ratio!("ratio_3", 3.84, "Ratio of gear 3"),
    ratio!("ratio_4", 2.74, "Ratio of gear 4"),
    ratio!("ratio_5", 1.96, "Ratio of gear 5"),
    ratio!("ratio_6", 1.40, "Ratio of gear 6"),
    ratio!("ratio_7", 1.00, "Ratio of gear 7"),
    ratio!("ratio_R", 7.0, "Ratio of reverse (magnitude)"),
    ratio!("range_normal", 1.0, "Ratio of the normal range"),
    ratio!("range_reduced", 1.7, "Ratio of the reduced range"),
    COMMON[0],
    COMMON[1],
    COMMON[2],
];

pub const PARAMS_5R: &[ParamSpec] = &[
    ratio!("ratio_1", 5.0, "Ratio of gear 1"),
    ratio!("ratio_2", 3.0, "Ratio of gear 2"),
    ratio!("ratio_3", 1.9, "Ratio of gear 3"),
    ratio!("ratio_4", 1.3, "Ratio of gear 4"),
    ratio!("ratio_5", 1.0, "Ratio of gear 5"),
    ratio!("ratio_R", 4.5, "Ratio of reverse (magnitude)"),
    COMMON[0],
    COMMON[1],
    COMMON[2],
];

pub const PARAMS_1: &[ParamSpec] = &[ratio!("ratio", 1.0, "Ratio"), COMMON[0], COMMON[1], COMMON[2]];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GearboxKind {
    SevenWithRange,
    Five,
    Single,
}

/// The gears a box offers: forward gears 1..=forward, reverse (−1) if it has one, and whether
/// it has a range (normal/reduced).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GearSet {
    pub forward: i32,
    pub reverse: bool,
    pub range: bool,
}

impl GearboxKind {
    /// The kind of the description block type `name` (`gearbox_7r`, …).
    pub fn of_kind_name(name: &str) -> Option<GearboxKind> {
        match name {
            "gearbox_7r" => Some(GearboxKind::SevenWithRange),
            "gearbox_5r" => Some(GearboxKind::Five),
            "gearbox_1" => Some(GearboxKind::Single),
            _ => None,
        }
    }

    pub fn gears(self) -> GearSet {
        match self {
            GearboxKind::SevenWithRange => GearSet { forward: 7, reverse: true, range: true },
            GearboxKind::Five => GearSet { forward: 5, reverse: true, range: false },
            GearboxKind::Single => GearSet { forward: 1, reverse: false, range: false },
        }
    }

    pub fn params(self) -> &'static [ParamSpec] {
        match self {
            GearboxKind::SevenWithRange => PARAMS_7R,
            GearboxKind::Five => PARAMS_5R,
            GearboxKind::Single => PARAMS_1,
        }
    }
}

/// Checked transmission parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct GearboxParams {
    pub kind: GearboxKind,
    /// Forward ratios, gear 1 first.
    pub forward: Vec<f64>,
    pub reverse: Option<f64>,
    /// (normal, reduced) range ratios.
    pub range: Option<(f64, f64)>,
    pub efficiency: f64,
    pub j_in: f64,
    pub j_out: f64,
}

impl GearboxParams {
    /// Each value of `kind.params()` by its name, checked against its spec (in that order).
    pub fn from_lookup(kind: GearboxKind, value: impl Fn(&str) -> f64) -> Result<GearboxParams, String> {
        let v = |name: &str| crate::params::spec(kind.params(), name).check(value(name));
        let gears = |n: usize| (1..=n).map(|g| v(&format!("ratio_{g}"))).collect::<Result<Vec<_>, _>>();
        let (forward, reverse, range) = match kind {
            GearboxKind::SevenWithRange => {
                (gears(7)?, Some(v("ratio_R")?), Some((v("range_normal")?, v("range_reduced")?)))
            }
            GearboxKind::Five => (gears(5)?, Some(v("ratio_R")?), None),
            GearboxKind::Single => (vec![v("ratio")?], None, None),
        };
        Ok(GearboxParams {
            kind,
            forward,
            reverse,
            range,
            efficiency: v("efficiency")?,
            j_in: v("J_in")?,
            j_out: v("J_out")?,
        })
    }

    pub fn defaults(kind: GearboxKind) -> GearboxParams {
        Self::from_lookup(kind, |name| crate::params::spec(kind.params(), name).default).expect("defaults are valid")
    }

    pub fn gears(&self) -> usize {
        self.forward.len()
    }

    /// Total ratio for a gear (−1 reverse, 0 neutral → None) and range (0 normal, 1 reduced).
    pub fn ratio(&self, gear: i32, range: i32) -> Option<f64> {
        let r = match self.range {
            Some((normal, reduced)) => {
                if range == 1 {
                    reduced
                } else {
                    normal
                }
            }
            None => 1.0,
        };
        match gear {
            g if g >= 1 && (g as usize) <= self.forward.len() => Some(self.forward[g as usize - 1] * r),
            -1 => self.reverse.map(|i| -i * r),
            _ => None,
        }
    }
}

/// A transmission placed in a network.
#[derive(Clone, Debug)]
pub struct GearboxHandle {
    pub params: GearboxParams,
    pub input: BodyId,
    pub output: BodyId,
    pub mesh: ElementId,
    pub(crate) gear: i32,
    pub(crate) range: i32,
}

impl GearboxHandle {
    /// Adds the two shafts and the mesh, in `gear`.
    pub fn add<B: BlockElement>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        p: GearboxParams,
        gear: i32,
        w_out: f64,
    ) -> GearboxHandle {
        let i0 = p.ratio(gear, 0);
        let input = b.body(&format!("{name}.input"), p.j_in, w_out * i0.unwrap_or(0.0), 0.0);
        let output = b.body(&format!("{name}.output"), p.j_out, w_out, 0.0);
        Self::attach(b, name, p, gear, input, output)
    }

    /// Inertias of the bodies the gearbox needs: [input, output].
    pub fn body_inertias(p: &GearboxParams) -> Vec<f64> {
        vec![p.j_in, p.j_out]
    }

    /// Adds the mesh between two existing bodies, in `gear`.
    pub fn attach<B: BlockElement>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        p: GearboxParams,
        gear: i32,
        input: BodyId,
        output: BodyId,
    ) -> GearboxHandle {
        let i0 = p.ratio(gear, 0);
        let mut mesh = Coupling::mesh(Ports::two(input, 1.0 / i0.unwrap_or(1.0), output, -1.0), p.efficiency, 1);
        if i0.is_none() {
            mesh.set_engaged(false);
        }
        let mesh = b.coupling(name, mesh);
        GearboxHandle { params: p, input, output, mesh, gear, range: 0 }
    }

    pub fn gear(&self) -> i32 {
        self.gear
    }
    pub fn range(&self) -> i32 {
        self.range
    }

    /// Selects a gear (−1, 0 = neutral, 1..n) and range; an invalid gear selects neutral.
    pub fn select<B: BlockElement>(&mut self, net: &mut Network<B>, gear: i32, range: i32) {
        if gear == self.gear && range == self.range {
            return;
        }
        let ratio = self.params.ratio(gear, range);
        self.gear = if ratio.is_some() { gear } else { 0 };
        self.range = range;
        if let Some(c) = net.coupling_mut(self.mesh) {
            match ratio {
                Some(i) => {
                    c.set_gains([1.0 / i, -1.0, 0.0]);
                    c.set_engaged(true);
                }
                None => c.set_engaged(false),
            }
        }
    }

    /// Sets the engaged gear and range without touching the network: for restoring a saved
    /// state, whose network already has the mesh of that selection.
    pub fn restore_selection(&mut self, gear: i32, range: i32) {
        self.gear = gear;
        self.range = range;
    }

    /// The engaged total ratio (None in neutral).
    pub fn ratio(&self) -> Option<f64> {
        self.params.ratio(self.gear, self.range)
    }
}

/// The gearboxes as blocks of a description: input and output shaft bodies and the mesh,
/// driven by the gear and range commands.
pub fn kind_7r() -> KindSpec {
    kind(GearboxKind::SevenWithRange)
}
pub fn kind_5r() -> KindSpec {
    kind(GearboxKind::Five)
}
pub fn kind_1() -> KindSpec {
    kind(GearboxKind::Single)
}

fn kind(k: GearboxKind) -> KindSpec {
    let (name, place): (_, fn(&mut Place) -> _) = match k {
        GearboxKind::SevenWithRange => ("gearbox_7r", |p| place(p, GearboxKind::SevenWithRange)),
        GearboxKind::Five => ("gearbox_5r", |p| place(p, GearboxKind::Five)),
        GearboxKind::Single => ("gearbox_1", |p| place(p, GearboxKind::Single)),
    };
    KindSpec {
        name,
        description: "Transmission",
        params: k.params().to_vec(),
        strings: &[],
        ports: const { &[mass("in", 0), mass("out", 1)] },
        signals: &[
            SignalDef {
                name: "gear",
                unit: "1",
                description: "Gear: -1 reverse, 0 neutral, 1..n",
                default: 1.0,
                command: Command::Gear,
            },
            SignalDef {
                name: "range",
                unit: "1",
                description: "Range: 0 normal, 1 reduced",
                default: 0.0,
                command: Command::Range,
            },
        ],
        inertias: &["J_in", "J_out"],
        outputs: |n, _| {
            vec![
                integer(n, "gear", "Engaged gear (-1 reverse, 0 neutral)"),
                real(n, "speed_in", "rad/s", Some("rpm"), "Input shaft speed"),
                real(n, "speed_out", "rad/s", Some("rpm"), "Output shaft speed"),
            ]
        },
        place,
    }
}

fn place(p: &mut Place, kind: GearboxKind) -> crate::error::Result<Box<dyn BlockRuntime>> {
    let params = GearboxParams::from_lookup(kind, |n| p.value(n)).map_err(|e| p.error(e))?;
    let (input, output) = (p.body(0), p.body(1));
    let h = GearboxHandle::attach(p.builder, p.name, params, 0, input, output);
    p.tag(h.mesh, Category::Gears);
    Ok(Box::new(h))
}

/// Input signals of the gearbox kinds.
const GEAR: usize = 0;

impl BlockRuntime for GearboxHandle {
    fn set_signal(&mut self, signal: usize, value: f64, net: &mut crate::elements::Network, _: &mut Commands) {
        if signal == GEAR {
            let range = self.range();
            self.select(net, value.round() as i32, range);
        } else {
            let gear = self.gear();
            self.select(net, gear, value.round() as i32);
        }
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let net = a.network();
        put(self.gear() as f64);
        put(net.speed(self.input));
        put(net.speed(self.output));
    }
    fn watch(&self, _: &crate::elements::Network) -> i64 {
        self.gear as i64
    }
    fn change(&self, _: i64, gear: i64) -> Option<Change> {
        Some(match gear {
            0 => Change::info("neutral"),
            -1 => Change::info("reverse engaged"),
            g => Change::with("gear engaged", g as f64),
        })
    }
    fn role(&self) -> Role {
        Role::Gearbox { gear: self.gear }
    }
    fn discrete_state(&self) -> (i32, i32) {
        (self.gear, self.range)
    }
    fn set_discrete_state(&mut self, (gear, range): (i32, i32)) {
        self.restore_selection(gear, range);
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}

/// A gearbox's own FMU: the input and output shafts joined by the engaged gear mesh, the input
/// driven by `T_in`, the output loaded by `T_out`, the gear (and range) selected by Integer
/// inputs. One type for the three boxes: `M` says which ([`Box7R`], [`Box5R`], [`Box1`]).
#[derive(Debug)]
pub struct StandaloneGearbox<M> {
    net: crate::elements::Network,
    gearbox: GearboxHandle,
    drive: ElementId,
    load: ElementId,
    model: PhantomData<fn() -> M>,
}

impl<M> Clone for StandaloneGearbox<M> {
    fn clone(&self) -> Self {
        StandaloneGearbox {
            net: self.net.clone(),
            gearbox: self.gearbox.clone(),
            drive: self.drive,
            load: self.load,
            model: PhantomData,
        }
    }
}

/// Which gearbox a [`StandaloneGearbox`] is: its kind and its face.
pub trait GearboxModel: 'static {
    const KIND: GearboxKind;
    const FACE: Face;
}

/// The 7-speed box with reverse and two ranges (`Gearbox7R`).
pub struct Box7R;
/// The 5-speed box with reverse (`Gearbox5R`).
pub struct Box5R;
/// The single ratio (`Gearbox1`).
pub struct Box1;

/// The start speeds of a gearbox FMU's shafts.
pub const START_PARAMS: &[ParamSpec] = &[
    ParamSpec { name: "w_out_start", description: "Initial speed of the output shaft", ..crate::params::W_START },
    ParamSpec {
        name: "w_in_start",
        description: "Initial speed of the input shaft when the box starts in neutral (in gear it starts at \
                      ratio·w_out_start)",
        ..crate::params::W_START
    },
];

const T_IN: SignalSpec = torque("T_in", "Torque driving the input shaft");
const T_OUT: SignalSpec = torque("T_out", "Load torque resisting at the output shaft");
const GEAR_DESCRIPTION: &str = "Selected gear: -1 reverse, 0 neutral, 1..n forward";
const OUTPUTS: [Output; 7] = [
    speed("w_in", "Speed of the input shaft"),
    angle("phi_in", "Angle of the input shaft"),
    speed("w_out", "Speed of the output shaft"),
    angle("phi_out", "Angle of the output shaft"),
    Output::discrete(ValueType::Integer, "gear_engaged", "Engaged gear: -1 reverse, 0 neutral, 1..n forward"),
    Output::state(SignalSpec {
        name: "ratio_engaged",
        unit: "1",
        display_unit: None,
        description: "Engaged total ratio w_in/w_out (negative in reverse, 0 in neutral)",
    }),
    energy("E_loss", "Energy lost in the mesh (its efficiency) and at gear engagements since the start"),
];

/// The face of one gearbox model: its name, what it is, its gear (and range) documentation,
/// its parameters and inputs.
macro_rules! gearbox_face {
    ($name:literal, $what:literal, $gear_doc:literal, $range_doc:literal, $params:expr, $inputs:expr) => {
        Face {
            model_name: $name,
            description: concat!(
                "Transmission with ",
                $what,
                ": input and output shafts joined by the engaged gear mesh (Kučera & Píštěk §2.5)"
            ),
            title: concat!($name, ": transmission with ", $what),
            equations: EQUATIONS,
            notes: concat!(
                "A mass block with two shafts: <code>T_in</code> drives the input shaft, \
                 <code>T_out</code> loads the output shaft; it gives both speeds and angles. The \
                 engaged gear is a positive mesh coupling of rate ω_in/i − ω_out, so the output \
                 inertia is reflected to the input through the engaged ratio. ",
                $gear_doc,
                ";",
                $range_doc,
                " a gear or range change takes effect at the start of the next communication step; \
                 an invalid gear selects neutral. The box is unsynchronised (article (7)): \
                 engaging at a speed mismatch is a perfectly inelastic impact of the two shafts \
                 (momentum through the ratio conserved). Outputs <code>gear_engaged</code> and \
                 <code>ratio_engaged</code> (total ratio, 0 in neutral) are those of the last step; all \
                 outputs are states (no direct feedthrough). ",
                crate::solver_note!()
            ),
            params: &[$params, START_PARAMS, SOLVER_PARAMS],
            inputs: $inputs,
            outputs: &OUTPUTS,
            tag: *b"GBOX",
            ..Face::BASE
        }
    };
}

impl GearboxModel for Box7R {
    const KIND: GearboxKind = GearboxKind::SevenWithRange;
    const FACE: Face = gearbox_face!(
        "Gearbox7R",
        "7 forward gears and reverse with a normal and a reduced range (14 forward ratios)",
        "<code>gear</code>: −1 reverse, 0 neutral, 1..7 forward",
        " <code>range</code>: 0 normal, 1 reduced (i_range = range_normal or range_reduced);",
        PARAMS_7R,
        &[
            Input::real(T_IN, 0.0, 200.0),
            Input::real(T_OUT, 0.0, 50.0),
            Input::integer("gear", GEAR_DESCRIPTION, 1.0, [-1.0, 7.0], 2.0),
            Input::integer("range", "Selected range: 0 normal, 1 reduced", 0.0, [0.0, 1.0], 0.0),
        ]
    );
}

impl GearboxModel for Box5R {
    const KIND: GearboxKind = GearboxKind::Five;
    const FACE: Face = gearbox_face!(
        "Gearbox5R",
        "5 forward gears and reverse",
        "<code>gear</code>: −1 reverse, 0 neutral, 1..5 forward",
        "",
        PARAMS_5R,
        &[
            Input::real(T_IN, 0.0, 200.0),
            Input::real(T_OUT, 0.0, 50.0),
            Input::integer("gear", GEAR_DESCRIPTION, 1.0, [-1.0, 5.0], 2.0),
        ]
    );
}

impl GearboxModel for Box1 {
    const KIND: GearboxKind = GearboxKind::Single;
    const FACE: Face = gearbox_face!(
        "Gearbox1",
        "a single ratio",
        "<code>gear</code>: 0 neutral, 1 engaged",
        "",
        PARAMS_1,
        &[
            Input::real(T_IN, 0.0, 200.0),
            Input::real(T_OUT, 0.0, 50.0),
            Input::integer("gear", GEAR_DESCRIPTION, 1.0, [0.0, 1.0], 1.0),
        ]
    );
}

/// The selected gear and range of inputs `[T_in, T_out, gear, (range)]`.
fn selection(inputs: &[f64]) -> (i32, i32) {
    (inputs[2] as i32, inputs.get(3).map_or(0, |&r| r as i32))
}

impl<M: GearboxModel> Standalone for StandaloneGearbox<M> {
    type Elem = crate::elements::Block;

    const FACE: Face = M::FACE;

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<Self> {
        let p = GearboxParams::from_lookup(M::KIND, |n| params.value(n))?;
        let w_out = spec(START_PARAMS, "w_out_start").check(params.value("w_out_start"))?;
        let w_in_neutral = spec(START_PARAMS, "w_in_start").check(params.value("w_in_start"))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(params.value("internal_step"))?;
        let (gear, range) = selection(inputs);
        let w_in = p.ratio(gear, range).map_or(w_in_neutral, |i| i * w_out);
        let mut b = crate::elements::NetworkBuilder::new();
        let input = b.body("gearbox.input", p.j_in, w_in, 0.0);
        let output = b.body("gearbox.output", p.j_out, w_out, 0.0);
        // Attached in neutral, so that building does not lock the mesh at the normal range's
        // ratio; the selection (gear and range) is engaged below at matching speeds.
        let mut gearbox = GearboxHandle::attach(&mut b, "gearbox", p, 0, input, output);
        let drive = b.torque("T_in", Ports::one(input, 1.0));
        let load = b.torque("T_out", Ports::one(output, -1.0));
        let mut net = b.build(step, METHOD)?;
        gearbox.select(&mut net, gear, range);
        net.settle_modes();
        Ok(StandaloneGearbox { net, gearbox, drive, load, model: PhantomData })
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        let (gear, range) = selection(inputs);
        self.net.set_torque(self.drive, inputs[0]);
        self.net.set_torque(self.load, inputs[1]);
        self.gearbox.select(&mut self.net, gear, range);
    }

    fn outputs(&mut self, _inputs: &[f64], out: &mut [f64]) {
        let (net, g) = (&self.net, &self.gearbox);
        out[0] = net.speed(g.input);
        out[1] = net.angle(g.input);
        out[2] = net.speed(g.output);
        out[3] = net.angle(g.output);
        out[4] = f64::from(g.gear());
        out[5] = g.ratio().unwrap_or(0.0);
        out[6] = net.dissipated(g.mesh, 0.0);
    }

    fn network(&self) -> Option<&crate::elements::Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut crate::elements::Network> {
        Some(&mut self.net)
    }

    /// The network's state with the selected gear and range.
    fn save(block: Option<&Self>, out: &mut Vec<u8>) -> Result<(), String> {
        let state = block.map(|s| (s.net.state(), s.gearbox.gear(), s.gearbox.range()));
        encode(&M::FACE.tag, &state, out)
    }
    fn restore(bytes: &[u8], build: &dyn Fn() -> crate::error::Result<Self>) -> Result<Option<Self>, String> {
        type Saved = Option<(NetworkState<crate::elements::Block>, i32, i32)>;
        Ok(match decode::<Saved>(&M::FACE.tag, bytes)? {
            Some((state, gear, range)) => {
                let mut s = build()?;
                s.net.set_state(state)?;
                s.gearbox.restore_selection(gear, range);
                Some(s)
            }
            None => None,
        })
    }
}
