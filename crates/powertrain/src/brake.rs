//! Brake block (paper §2.7): a disc brake on a wheel.
//!
//! Equations (paper §2.7): see [`EQUATIONS`]; demand ∈ [0, 1]. μ pad friction coefficient, R_m
//! mean friction radius, N friction surfaces (2 for a disc with two pads). The torque acts
//! against the rotation; at standstill the brake holds the wheel up to the same limit and never
//! drives it backwards: it is a friction coupling of the wheel to the ground (see
//! solver/coupling.rs), stuck when the wheel stops and the holding torque suffices.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
J·dω/dt = T_drive − T_b,      dφ/dt = ω
T_max = μ·F·R_m·N,            F = demand·F_max
rotating:    T_b = T_max·sign(ω)                  (against the rotation)
standstill:  T_b = T_drive  while |T_drive| ≤ T_max (held, never driven backwards)";

use crate::assembly::system_kinds::{WHEEL_ANGLE, WHEEL_J, WHEEL_SPEED};
use crate::params::Relations;
use crate::params::{spec, ParamSpec, SignalSpec, PHI_START, SOLVER_PARAMS, W_START};
use crate::solver::coupling::friction_torque;
use crate::solver::{BlockElement, BodyId, Coupling, ElementId, Mode, Network, NetworkBuilder, Ports};
use crate::standalone::{Face, Input, Output, Params, Standalone};

crate::params! {
    pub const PARAMS;
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct BrakeParams {
        mu: "1", default 0.4, range [0.0, 2.0], "Pad friction coefficient";
        r_m as "R_m": "m" (display "mm"), default 0.18, range [1e-3, 2.0], "Mean friction radius";
        surfaces: count, default 2.0, range [1.0, 20.0], "Number of friction surfaces N";
        f_max as "F_max": "N" (display "kN"), default 70000.0, range [0.0, 1e7], "Clamp force at full demand";
    }
}

impl Relations for BrakeParams {}

impl BrakeParams {
    /// Brake torque capacity at a demand in [0, 1].
    pub fn torque(&self, demand: f64) -> f64 {
        self.mu * demand.clamp(0.0, 1.0) * self.f_max * self.r_m * self.surfaces
    }
}

#[derive(Clone, Copy, Debug)]
pub struct BrakeHandle {
    pub params: BrakeParams,
    pub wheel: BodyId,
    pub coupling: ElementId,
}

impl BrakeHandle {
    /// Adds the brake acting between `wheel` and the ground.
    pub fn add<B: BlockElement>(b: &mut NetworkBuilder<B>, name: &str, p: BrakeParams, wheel: BodyId) -> BrakeHandle {
        let coupling = b.coupling(name, Coupling::friction(Ports::one(wheel, 1.0)));
        BrakeHandle { params: p, wheel, coupling }
    }
    pub fn set_demand<B: BlockElement>(&self, net: &mut Network<B>, demand: f64) {
        let t = self.params.torque(demand);
        if let Some(c) = net.coupling_mut(self.coupling) {
            c.set_capacity(t, t);
        }
    }
    /// The braking torque acting on the wheel now (N·m, opposing its rotation).
    pub fn torque<B: BlockElement>(&self, net: &Network<B>) -> f64 {
        -net.element_eval(self.coupling).torque[0]
    }
}

/// The Brake block's own FMU: a wheel inertia with the disc brake to the ground, driven by a
/// net torque and the brake demand.
#[derive(Clone, Debug)]
pub struct BrakedWheel {
    net: crate::elements::Network,
    brake: BrakeHandle,
    drive: ElementId,
}

/// The braked wheel's own parameters (the brake's are [`PARAMS`]).
pub const WHEEL_PARAMS: &[ParamSpec] = &[
    ParamSpec { description: "Inertia of the braked wheel (wheel, tire and brake disc)", ..WHEEL_J },
    ParamSpec { description: "Initial wheel speed", ..W_START },
    ParamSpec { description: "Initial wheel angle", ..PHI_START },
];

/// Inputs of the Brake FMU.
const T_DRIVE: usize = 0;
const DEMAND: usize = 1;

impl Standalone for BrakedWheel {
    type Elem = crate::elements::Block;

    const FACE: Face = Face {
        model_name: "Brake",
        description: "Disc brake on a wheel inertia: T_b = mu·F·R_m·N against the rotation, holding at standstill \
                      (Kučera & Píštěk §2.7)",
        title: "Brake (disc)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block: the wheel inertia J with a disc brake to the ground. \
                <code>T_drive</code> drives the wheel (positive forward), <code>demand</code> \
                sets the clamp force; it gives the wheel speed and angle. The brake is a Karnopp \
                friction coupling to the ground: while the wheel turns it brakes with the full \
                torque against the rotation; when the wheel stops within an internal step it \
                locks (it never drives the wheel backwards) and holds it as long as the torque \
                needed stays below μ·F·R_m·N. <code>T_b</code> is the brake torque at the \
                current inputs, positive against forward rotation (direct feedthrough from \
                T_drive and demand); <code>w</code>, <code>phi</code> are states. ",
            crate::solver_note!()
        ),
        params: &[WHEEL_PARAMS, PARAMS, SOLVER_PARAMS],
        inputs: &[
            Input::real(
                SignalSpec {
                    name: "T_drive",
                    unit: "N.m",
                    display_unit: None,
                    description: "Net torque driving the wheel (drive minus road load), positive forward",
                },
                0.0,
                500.0,
            ),
            Input::real(
                SignalSpec {
                    name: "demand",
                    unit: "1",
                    display_unit: Some("%"),
                    description: "Brake demand 0..1: clamp force = demand·F_max",
                },
                0.0,
                // 202 N·m: the wheel turns against the brake.
                0.02,
            ),
        ],
        outputs: &[
            Output::state(WHEEL_SPEED),
            Output::state(WHEEL_ANGLE),
            Output::real(
                SignalSpec {
                    name: "T_b",
                    unit: "N.m",
                    display_unit: None,
                    description: "Brake torque acting on the wheel at the current inputs, positive against forward \
                                  rotation",
                },
                &["T_drive", "demand"],
            ),
        ],
        tag: *b"BRKE",
        stop_time: 1.0,
        step: 1e-3,
        ..Face::BASE
    };

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<BrakedWheel> {
        let value = |name: &str| params.value(name);
        let p = BrakeParams::from_lookup(value)?;
        let [j, w0, phi0] = [0, 1, 2].map(|i| WHEEL_PARAMS[i].check(value(WHEEL_PARAMS[i].name)));
        let step = spec(SOLVER_PARAMS, "internal_step").check(value("internal_step"))?;
        let mut b = crate::elements::NetworkBuilder::new();
        let wheel = b.body("wheel", j?, w0?, phi0?);
        let brake = BrakeHandle::add(&mut b, "brake", p, wheel);
        let drive = b.torque("T_drive", Ports::one(wheel, 1.0));
        let mut net = b.build(step, crate::standalone::METHOD)?;
        brake.set_demand(&mut net, inputs[DEMAND]);
        net.settle_modes();
        Ok(BrakedWheel { net, brake, drive })
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.net.set_torque(self.drive, inputs[T_DRIVE]);
        self.brake.set_demand(&mut self.net, inputs[DEMAND]);
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        let w = self.net.speed(self.brake.wheel);
        let t_max = self.brake.params.torque(inputs[DEMAND]);
        let mode = self.net.coupling(self.brake.coupling).map_or(Mode::Free, |c| c.mode);
        out[0] = w;
        out[1] = self.net.angle(self.brake.wheel);
        out[2] = friction_torque(mode, w, t_max, t_max, inputs[T_DRIVE]);
    }

    fn network(&self) -> Option<&crate::elements::Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut crate::elements::Network> {
        Some(&mut self.net)
    }
}
