//! Clutch block (paper §2.4): a dry friction clutch with Karnopp stick–slip (article (5)).
//!
//! Equations (paper §2.4; the effective radius after Shigley, article (4)): see [`EQUATIONS`];
//! engagement ∈ [0, 1]. Stuck, T_c is the torque the balance of the bodies needs (see
//! solver/coupling.rs; for the two side inertias alone [`ClutchParams::holding_torque`]).
//!
//! N is the number of friction surfaces (2 for a single-plate clutch). Side 1 is the driving
//! (flywheel) side, side 2 the driven (disc) side; T_c loads side 1 and drives side 2.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
J_1·dω_1/dt = T_in − T_c          dφ_1/dt = ω_1
J_2·dω_2/dt = T_c − T_out         dφ_2/dt = ω_2
F_n = engagement·F_max
r   = (r_o + r_i)/2                          uniform wear      (Shigley)
r   = (2/3)·(r_o³ − r_i³)/(r_o² − r_i²)      uniform pressure
slipping:  T_c = μ_k·F_n·r·N·sign(ω_1 − ω_2)
stuck:     T_c = (J_2·T_in + J_1·T_out)/(J_1 + J_2)   while |T_c| ≤ μ_s·F_n·r·N
slip = ω_1 − ω_2";

use crate::assembly::kinds::{integer, mass, real, BlockRuntime, Category, Change, Command, KindSpec, Role, SignalDef};
use crate::assembly::{Assembly, Commands};
use crate::params::{readable, spec, ParamSpec, Relations, SignalSpec, SOLVER_PARAMS};
use crate::solver::coupling::friction_torque;
use crate::solver::{BlockElement, BodyId, Coupling, ElementId, Mode, Network, NetworkBuilder, Ports};
use crate::standalone::{Face, Input, Output, Params, Standalone, ValueType, METHOD};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RadiusModel {
    UniformWear,
    UniformPressure,
}

crate::params! {
    pub const PARAMS;
    /// Checked clutch parameters.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct ClutchParams {
        r_o: "m" (display "mm"), default 0.215, range [1e-3, 2.0], "Outer radius of the friction lining";
        r_i: "m" (display "mm"), default 0.125, range [0.0, 2.0], "Inner radius of the friction lining (< r_o)";
        surfaces: count, default 2.0, range [1.0, 40.0], "Number of friction surfaces N";
        mu_k: "1", default 0.27, range [0.0, 2.0], "Kinetic friction coefficient";
        mu_s: "1", default 0.30, range [0.0, 2.0], "Static friction coefficient (>= mu_k)";
        f_max as "F_max": "N" (display "kN"), default 22000.0, range [0.0, 1e7], "Clamp force at full engagement";
        uniform_pressure: "1", default 0.0, range [0.0, 1.0],
            "Effective radius: 0 = uniform wear (r_o+r_i)/2, 1 = uniform pressure";
        j_1 as "J_1": "kg.m2", default 0.05, range [1e-9, 1e6], "Inertia of the driving side (pressure plate)";
        j_2 as "J_2": "kg.m2", default 0.2, range [1e-9, 1e6], "Inertia of the driven side (disc and input shaft)";
    }
}

impl Relations for ClutchParams {
    fn relations(&self) -> crate::error::Result<()> {
        if self.r_i >= self.r_o {
            return Err(format!(
                "parameter 'r_i' = {} m must be below 'r_o' = {} m",
                readable(self.r_i),
                readable(self.r_o)
            )
            .into());
        }
        if self.mu_s < self.mu_k {
            return Err(format!(
                "parameter 'mu_s' = {} must not be below 'mu_k' = {}",
                readable(self.mu_s),
                readable(self.mu_k)
            )
            .into());
        }
        Ok(())
    }
}

impl ClutchParams {
    /// How the effective radius is computed: `uniform_pressure` >= 0.5 selects uniform pressure.
    pub fn radius(&self) -> RadiusModel {
        if self.uniform_pressure >= 0.5 {
            RadiusModel::UniformPressure
        } else {
            RadiusModel::UniformWear
        }
    }

    /// Effective friction radius (Shigley).
    pub fn effective_radius(&self) -> f64 {
        effective_radius(self.r_o, self.r_i, self.radius())
    }

    /// (static, kinetic) torque capacity at an engagement in [0, 1].
    pub fn capacity(&self, engagement: f64) -> (f64, f64) {
        let f_n = engagement.clamp(0.0, 1.0) * self.f_max;
        let base = f_n * self.effective_radius() * self.surfaces;
        (self.mu_s * base, self.mu_k * base)
    }

    /// The torque that keeps the two sides together (stuck) when `t_in` drives side 1 and
    /// `t_out` loads side 2 and nothing else acts on them, from the torque balance of the two
    /// inertias at a common acceleration: (J_2·t_in + J_1·t_out)/(J_1 + J_2).
    pub fn holding_torque(&self, t_in: f64, t_out: f64) -> f64 {
        (self.j_2 * t_in + self.j_1 * t_out) / (self.j_1 + self.j_2)
    }
}

pub fn effective_radius(r_o: f64, r_i: f64, model: RadiusModel) -> f64 {
    match model {
        RadiusModel::UniformWear => 0.5 * (r_o + r_i),
        RadiusModel::UniformPressure => 2.0 / 3.0 * (r_o.powi(3) - r_i.powi(3)) / (r_o * r_o - r_i * r_i),
    }
}

/// A clutch placed in a network: its two side bodies and the friction coupling.
#[derive(Clone, Copy, Debug)]
pub struct ClutchHandle {
    pub params: ClutchParams,
    pub side_1: BodyId,
    pub side_2: BodyId,
    pub coupling: ElementId,
}

impl ClutchHandle {
    /// Inertias of the bodies the clutch needs: [side 1, side 2].
    pub fn body_inertias(p: &ClutchParams) -> Vec<f64> {
        vec![p.j_1, p.j_2]
    }

    /// Adds the two side bodies and the coupling.
    pub fn add<B: BlockElement>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        p: ClutchParams,
        w_1: f64,
        w_2: f64,
    ) -> ClutchHandle {
        let side_1 = b.body(&format!("{name}.side_1"), p.j_1, w_1, 0.0);
        let side_2 = b.body(&format!("{name}.side_2"), p.j_2, w_2, 0.0);
        Self::attach(b, name, p, side_1, side_2)
    }

    /// Adds the coupling between two existing bodies.
    pub fn attach<B: BlockElement>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        p: ClutchParams,
        side_1: BodyId,
        side_2: BodyId,
    ) -> ClutchHandle {
        let coupling = b.coupling(name, Coupling::friction(Ports::two(side_1, 1.0, side_2, -1.0)));
        ClutchHandle { params: p, side_1, side_2, coupling }
    }

    /// Sets the engagement (0 open .. 1 closed) for the next steps.
    pub fn set_engagement<B: BlockElement>(&self, net: &mut Network<B>, engagement: f64) {
        let (s, k) = self.params.capacity(engagement);
        if let Some(c) = net.coupling_mut(self.coupling) {
            c.set_capacity(s, k);
        }
    }

    /// Slip speed ω_1 − ω_2.
    pub fn slip<B: BlockElement>(&self, net: &Network<B>) -> f64 {
        net.speed(self.side_1) - net.speed(self.side_2)
    }

    /// The torque the clutch transmits now (drives side 2).
    pub fn torque<B: BlockElement>(&self, net: &Network<B>) -> f64 {
        -net.element_eval(self.coupling).torque[0]
    }

    pub fn is_stuck<B: BlockElement>(&self, net: &Network<B>) -> bool {
        net.coupling(self.coupling).is_some_and(|c| c.is_stuck())
    }
}

/// The clutch as a block of a description: its two side bodies and the friction coupling,
/// driven by the engagement.
pub fn kind() -> KindSpec {
    KindSpec {
        name: "clutch",
        description: "Dry friction clutch, Karnopp stick-slip",
        params: PARAMS.to_vec(),
        strings: &[],
        ports: const { &[mass("in", 0), mass("out", 1)] },
        signals: &[SignalDef {
            name: "engagement",
            unit: "1",
            description: "Engagement 0 (open) .. 1 (closed)",
            default: 1.0,
            command: Command::Clutch,
        }],
        inertias: &["J_1", "J_2"],
        outputs: |n, _| {
            vec![
                real(n, "slip", "rad/s", Some("rpm"), "Slip speed, driving minus driven side"),
                real(n, "torque", "N.m", None, "Transmitted torque"),
                integer(n, "stuck", "1 when stuck, 0 when slipping or open"),
            ]
        },
        place: |p| {
            let params = ClutchParams::from_lookup(|n| p.value(n)).map_err(|e| p.error(e))?;
            let (side_1, side_2) = (p.body(0), p.body(1));
            let h = ClutchHandle::attach(p.builder, p.name, params, side_1, side_2);
            p.tag(h.coupling, Category::Clutch);
            Ok(Box::new(h))
        },
    }
}

impl BlockRuntime for ClutchHandle {
    fn set_signal(&mut self, _: usize, value: f64, net: &mut crate::elements::Network, _: &mut Commands) {
        self.set_engagement(net, value);
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let net = a.network();
        put(self.slip(net));
        put(self.torque(net));
        put(self.is_stuck(net) as i32 as f64);
    }
    fn watch(&self, net: &crate::elements::Network) -> i64 {
        self.is_stuck(net) as i64
    }
    fn change(&self, _: i64, stuck: i64) -> Option<Change> {
        Some(Change::info(if stuck == 1 { "locked" } else { "broke away (slipping)" }))
    }
    fn role(&self) -> Role {
        Role::Clutch { coupling: self.coupling, side_1: self.side_1, side_2: self.side_2 }
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(*self)
    }
}

/// The Clutch's own FMU: both side inertias with the clutch between them, side 1 driven by
/// `T_in`, side 2 loaded by `T_out`.
#[derive(Clone, Debug)]
pub struct StandaloneClutch {
    net: crate::elements::Network,
    clutch: ClutchHandle,
    drive: ElementId,
    load: ElementId,
}

/// The start values of the Clutch FMU's two sides.
pub const START_PARAMS: &[ParamSpec] = &[
    ParamSpec { description: "Initial speed of side 1 (driving side)", ..W_START },
    ParamSpec { name: "w_2_start", description: "Initial speed of side 2 (driven side)", ..W_START },
];
const W_START: ParamSpec = ParamSpec { name: "w_1_start", ..crate::params::W_START };

const T_IN: usize = 0;
const T_OUT: usize = 1;
const ENGAGEMENT: usize = 2;

impl Standalone for StandaloneClutch {
    type Elem = crate::elements::Block;

    const FACE: Face = Face {
        model_name: "Clutch",
        description: "Dry friction clutch with Karnopp stick-slip between two side inertias (Kučera & Píštěk §2.4)",
        title: "Clutch (Karnopp stick–slip)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block with two sides: <code>T_in</code> drives side 1 (flywheel, pressure \
             plate), <code>T_out</code> loads side 2 (disc, input shaft); it gives the speeds \
             and angles of both. The friction torque T_c loads side 1 and drives side 2. \
             Slipping, T_c is the kinetic torque against the slip; when the slip reaches zero \
             the sides lock with a perfectly inelastic impact (momentum J_1·ω_1 + J_2·ω_2 \
             conserved) and then T_c is the torque that keeps them together, from the torque \
             balance, up to the static limit; above it they break away. μ_k ≤ μ_s, so there \
             is no chatter and no torque jump at engagement. Outputs: speeds, angles, \
             <code>slip</code> and <code>stuck</code> are states (no direct feedthrough); \
             <code>T_c</code> is the torque at the current inputs (direct feedthrough from \
             T_in, T_out and engagement). ",
            crate::solver_note!()
        ),
        params: &[PARAMS, START_PARAMS, SOLVER_PARAMS],
        inputs: &[
            Input::real(
                SignalSpec {
                    name: "T_in",
                    unit: "N.m",
                    display_unit: None,
                    description: "Torque driving side 1 (flywheel side)",
                },
                0.0,
                300.0,
            ),
            Input::real(
                SignalSpec {
                    name: "T_out",
                    unit: "N.m",
                    display_unit: None,
                    description: "Load torque resisting side 2 (disc side)",
                },
                0.0,
                100.0,
            ),
            Input::real(
                SignalSpec {
                    name: "engagement",
                    unit: "1",
                    display_unit: Some("%"),
                    description: "Engagement 0 (open) .. 1 (closed): clamp force = engagement·F_max",
                },
                0.0,
                0.6,
            ),
        ],
        outputs: &[
            Output::state(SignalSpec {
                name: "w_1",
                unit: "rad/s",
                display_unit: Some("rpm"),
                description: "Speed of side 1",
            }),
            Output::state(SignalSpec {
                name: "phi_1",
                unit: "rad",
                display_unit: Some("deg"),
                description: "Angle of side 1",
            }),
            Output::state(SignalSpec {
                name: "w_2",
                unit: "rad/s",
                display_unit: Some("rpm"),
                description: "Speed of side 2",
            }),
            Output::state(SignalSpec {
                name: "phi_2",
                unit: "rad",
                display_unit: Some("deg"),
                description: "Angle of side 2",
            }),
            Output::real(
                SignalSpec {
                    name: "T_c",
                    unit: "N.m",
                    display_unit: None,
                    description: "Torque the clutch transmits (loads side 1, drives side 2) at the current inputs",
                },
                &["T_in", "T_out", "engagement"],
            ),
            Output::state(SignalSpec {
                name: "slip",
                unit: "rad/s",
                display_unit: Some("rpm"),
                description: "Slip speed w_1 - w_2",
            }),
            Output::discrete(
                ValueType::Boolean,
                "stuck",
                "true while the two sides are locked together (Karnopp stick)",
            ),
        ],
        tag: *b"CLTC",
        ..Face::BASE
    };

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<StandaloneClutch> {
        let p = ClutchParams::from_lookup(|n| params.value(n))?;
        let w_1 = spec(START_PARAMS, "w_1_start").check(params.value("w_1_start"))?;
        let w_2 = spec(START_PARAMS, "w_2_start").check(params.value("w_2_start"))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(params.value("internal_step"))?;
        let mut b = crate::elements::NetworkBuilder::new();
        let clutch = ClutchHandle::add(&mut b, "clutch", p, w_1, w_2);
        let drive = b.torque("T_in", Ports::one(clutch.side_1, 1.0));
        let load = b.torque("T_out", Ports::one(clutch.side_2, -1.0));
        let mut net = b.build(step, METHOD)?;
        clutch.set_engagement(&mut net, inputs[ENGAGEMENT]);
        net.settle_modes();
        Ok(StandaloneClutch { net, clutch, drive, load })
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.net.set_torque(self.drive, inputs[T_IN]);
        self.net.set_torque(self.load, inputs[T_OUT]);
        self.clutch.set_engagement(&mut self.net, inputs[ENGAGEMENT]);
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        let (net, c) = (&self.net, &self.clutch);
        let (w_1, w_2) = (net.speed(c.side_1), net.speed(c.side_2));
        let (t_s, t_k) = c.params.capacity(inputs[ENGAGEMENT]);
        let hold = c.params.holding_torque(inputs[T_IN], inputs[T_OUT]);
        let mode = net.coupling(c.coupling).map(|k| k.mode).unwrap_or(Mode::Free);
        out[0] = w_1;
        out[1] = net.angle(c.side_1);
        out[2] = w_2;
        out[3] = net.angle(c.side_2);
        out[4] = friction_torque(mode, w_1 - w_2, t_s, t_k, hold);
        out[5] = w_1 - w_2;
        out[6] = f64::from(u8::from(c.is_stuck(net)));
    }

    fn network(&self) -> Option<&crate::elements::Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut crate::elements::Network> {
        Some(&mut self.net)
    }
}
