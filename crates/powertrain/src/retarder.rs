//! Retarder block: the hydrodynamic auxiliary brake heavy trucks carry on the gearbox output.
//!
//! Equations: see [`EQUATIONS`]. A rotor on the shaft churns oil against a stator; the braking
//! torque grows with the square of the speed (k·ω²) until the control valve limits it to T_max,
//! and at high speed the cooling limits the heat to P_max (T = P_max/|ω|). The fill level
//! (0 empty .. 1 full) is the command; it scales the torque. The torque always acts against the
//! rotation and vanishes at standstill: a retarder cannot hold a vehicle. Its heat (T·|ω|) is
//! booked with the brakes in the energy audit.
//!
//! Sign convention: `T_r` is the braking torque, positive against forward (positive)
//! rotation; the shaft receives −T_r.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
J·dω/dt = T_drive − T_r,      dφ/dt = ω
T_r = fill·min(k·ω², T_max, P_max/|ω|)·sign(ω)      fill ∈ [0, 1]
k   = T_max/ω_T²                                      ω_T: speed where k·ω² reaches T_max
P   = T_r·ω                                           heat into the oil (≥ 0)";

use crate::assembly::kinds::{mass, real, BlockRuntime, Category, Command, KindSpec, SignalDef};
use crate::assembly::{Assembly, Commands};
use crate::elements::{Block, Network, NetworkBuilder};
use crate::params::{spec, ParamSpec, Relations, SignalSpec, PHI_START, SOLVER_PARAMS, W_START};
use crate::solver::{BodyId, ElementId, Ports, SpeedLaw};
use crate::standalone::{Face, Input, Output, Params, Standalone, METHOD};

crate::params! {
    pub const PARAMS;
    /// Checked retarder parameters.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct RetarderParams {
        j as "J": "kg.m2", default 0.5, range [1e-6, 1e4], "Inertia of the rotor and the shaft it brakes";
        t_max as "T_max": "N.m", default 3000.0, range [0.0, 1e6], "Maximum braking torque (control valve limit)";
        w_t_max as "w_T_max": "rad/s" (display "rpm"), default 150.0, range [1e-3, 1e5],
            "Shaft speed at which the full retarder's k·w² reaches T_max (k = T_max/w_T_max²)";
        p_max as "P_max": "W" (display "kW"), default 500e3, range [0.0, 1e8], "Maximum braking power (cooling limit)";
    }
}

impl Relations for RetarderParams {}

impl RetarderParams {
    /// The torque coefficient k = T_max/ω_T² (N·m·s²/rad²).
    pub fn k(&self) -> f64 {
        self.t_max / (self.w_t_max * self.w_t_max)
    }

    /// The law's coefficients as a [`SpeedLaw`] holds them.
    fn coefficients(&self) -> [f64; 4] {
        [self.k(), self.t_max, self.p_max, 0.0]
    }
}

/// The braking torque magnitude at full fill and its derivative over |ω|:
/// min(k·ω², T_max, P_max/|ω|).
pub fn torque_magnitude(k: f64, t_max: f64, p_max: f64, speed: f64) -> (f64, f64) {
    let w = speed.abs();
    let quadratic = k * w * w;
    // Compared as products, so that ω = 0 with P_max = 0 gives no 0/0.
    if quadratic <= t_max && quadratic * w <= p_max {
        (quadratic, 2.0 * k * w)
    } else if t_max * w <= p_max {
        (t_max, 0.0)
    } else {
        (p_max / w, -p_max / (w * w))
    }
}

/// The torque on the shaft (−T_r) and its derivative over the shaft speed: the law of the
/// retarder's [`SpeedLaw`] element, coefficients [k, T_max, P_max, −].
fn shaft_torque(c: &[f64; 4], fill: f64, speed: f64) -> (f64, f64) {
    let (magnitude, slope) = torque_magnitude(c[0], c[1], c[2], speed);
    let sign = if speed > 0.0 {
        1.0
    } else if speed < 0.0 {
        -1.0
    } else {
        0.0
    };
    (-fill * magnitude * sign, -fill * slope)
}

/// A retarder placed in a network: its speed-law element on the shaft's body.
#[derive(Clone, Copy, Debug)]
pub struct RetarderHandle {
    pub shaft: BodyId,
    pub element: ElementId,
}

impl RetarderHandle {
    /// Adds the retarder on `shaft`, empty.
    pub fn add(b: &mut NetworkBuilder, name: &str, p: &RetarderParams, shaft: BodyId) -> RetarderHandle {
        let law =
            SpeedLaw { ports: Ports::one(shaft, 1.0), coefficients: p.coefficients(), command: 0.0, law: shaft_torque };
        RetarderHandle { shaft, element: b.block(name, law, 0.0) }
    }

    /// Sets the fill level (clamped to [0, 1]).
    pub fn set_fill(&self, net: &mut Network, fill: f64) {
        if let Some(Block::Law(l)) = net.block_mut(self.element) {
            l.command = fill.clamp(0.0, 1.0);
        }
    }

    /// The braking torque T_r now (positive against forward rotation).
    pub fn torque(&self, net: &Network) -> f64 {
        -net.element_eval(self.element).torque[0]
    }

    /// The heat power into the oil now (W, ≥ 0).
    pub fn power(&self, net: &Network) -> f64 {
        self.torque(net) * net.speed(self.shaft)
    }
}

/// The retarder as a block of a description: its rotor inertia on one flange, the fill level
/// as its signal (a constant, a signal or an FMU input; no command of the control block drives
/// it).
pub fn kind() -> KindSpec {
    KindSpec {
        name: "retarder",
        description: "Hydrodynamic retarder: T = fill·min(k·w², T_max, P_max/|w|) against the rotation",
        params: PARAMS.to_vec(),
        strings: &[],
        ports: const { &[mass("flange", 0)] },
        signals: &[SignalDef {
            name: "fill",
            unit: "1",
            description: "Fill level 0 (empty) .. 1 (full)",
            default: 0.0,
            command: Command::None,
        }],
        inertias: &["J"],
        outputs: |n, _| {
            vec![
                real(n, "torque", "N.m", None, "Braking torque, positive against forward rotation"),
                real(n, "power", "W", Some("kW"), "Braking power (heat into the oil)"),
            ]
        },
        place: |p| {
            let params = RetarderParams::from_lookup(|n| p.value(n)).map_err(|e| p.error(e))?;
            let h = RetarderHandle::add(p.builder, p.name, &params, p.body(0));
            p.tag(h.element, Category::Brake);
            Ok(Box::new(h))
        },
    }
}

impl BlockRuntime for RetarderHandle {
    fn set_signal(&mut self, _: usize, value: f64, net: &mut Network, _: &mut Commands) {
        self.set_fill(net, value);
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        put(self.torque(a.network()));
        put(self.power(a.network()));
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(*self)
    }
}

/// The Retarder's own FMU: the rotor inertia with the retarder, driven by a net torque and
/// the fill level.
#[derive(Clone, Debug)]
pub struct Retarder {
    net: Network,
    retarder: RetarderHandle,
    drive: ElementId,
}

/// The start values of the Retarder FMU's shaft.
pub const START_PARAMS: &[ParamSpec] = &[
    ParamSpec { description: "Initial shaft speed", ..W_START },
    ParamSpec { description: "Initial shaft angle", ..PHI_START },
];

const T_DRIVE: usize = 0;
const FILL: usize = 1;

impl Standalone for Retarder {
    type Elem = Block;

    const FACE: Face = Face {
        model_name: "Retarder",
        description: "Hydrodynamic retarder on a shaft: T_r = fill·min(k·w², T_max, P_max/|w|) against the rotation",
        title: "Retarder (hydrodynamic)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block: the rotor and shaft inertia J with the retarder. <code>T_drive</code> \
                drives the shaft (positive forward), <code>fill</code> sets the fill level; it gives \
                the shaft speed and angle. The braking torque grows as k·ω² up to the valve limit \
                T_max and the cooling limit P_max/|ω|, scaled by the fill, always against the \
                rotation; it vanishes at standstill, so a retarder slows a vehicle but cannot hold \
                it. <code>T_r</code> and <code>P</code> are the torque and heat power at the \
                present speed and fill (direct feedthrough from fill); <code>w</code>, \
                <code>phi</code> are states. ",
            crate::solver_note!()
        ),
        params: &[PARAMS, START_PARAMS, SOLVER_PARAMS],
        inputs: &[
            Input::real(
                SignalSpec {
                    name: "T_drive",
                    unit: "N.m",
                    display_unit: None,
                    description: "Net torque driving the shaft, positive forward",
                },
                0.0,
                500.0,
            ),
            Input::real(
                SignalSpec {
                    name: "fill",
                    unit: "1",
                    display_unit: Some("%"),
                    description: "Fill level 0 (empty) .. 1 (full)",
                },
                0.0,
                0.5,
            ),
        ],
        outputs: &[
            Output::state(SignalSpec {
                name: "w",
                unit: "rad/s",
                display_unit: Some("rpm"),
                description: "Shaft speed",
            }),
            Output::state(SignalSpec {
                name: "phi",
                unit: "rad",
                display_unit: Some("deg"),
                description: "Shaft angle",
            }),
            Output::real(
                SignalSpec {
                    name: "T_r",
                    unit: "N.m",
                    display_unit: None,
                    description: "Braking torque, positive against forward rotation",
                },
                &["fill"],
            ),
            Output::real(
                SignalSpec {
                    name: "P",
                    unit: "W",
                    display_unit: Some("kW"),
                    description: "Braking power (heat into the oil)",
                },
                &["fill"],
            ),
        ],
        tag: *b"RTDR",
        stop_time: 10.0,
        step: 1e-3,
        ..Face::BASE
    };

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<Retarder> {
        let value = |name: &str| params.value(name);
        let p = RetarderParams::from_lookup(value)?;
        let w0 = spec(START_PARAMS, "w_start").check(value("w_start"))?;
        let phi0 = spec(START_PARAMS, "phi_start").check(value("phi_start"))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(value("internal_step"))?;
        let mut b = NetworkBuilder::new();
        let shaft = b.body("shaft", p.j, w0, phi0);
        let retarder = RetarderHandle::add(&mut b, "retarder", &p, shaft);
        let drive = b.torque("T_drive", Ports::one(shaft, 1.0));
        let mut s = Retarder { net: b.build(step, METHOD)?, retarder, drive };
        s.set_inputs(inputs);
        Ok(s)
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.net.set_torque(self.drive, inputs[T_DRIVE]);
        self.retarder.set_fill(&mut self.net, inputs[FILL]);
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        let w = self.net.speed(self.retarder.shaft);
        let c = match self.net.block(self.retarder.element) {
            Some(Block::Law(l)) => l.coefficients,
            _ => [0.0; 4],
        };
        let t_r = -shaft_torque(&c, inputs[FILL].clamp(0.0, 1.0), w).0;
        out[0] = w;
        out[1] = self.net.angle(self.retarder.shaft);
        out[2] = t_r;
        out[3] = t_r * w;
    }

    fn network(&self) -> Option<&Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut Network> {
        Some(&mut self.net)
    }
}
