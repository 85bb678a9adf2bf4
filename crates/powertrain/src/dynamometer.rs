//! Dynamometer block (paper §2.3, the last of the engine blocks): a virtual test bed that holds
//! an engine at a speed set-point, or loads it with a given torque, and measures its torque and
//! power.
//!
//! Equations (both modes and the measurement): see [`EQUATIONS`].
//!
//! Speed mode — a PI speed controller sets the absorbed (load) torque at the engine flange. J_e
//! is the engine's total inertia, ω_c (rad/s) the closed-loop bandwidth and ζ its damping
//! ratio: with a flat torque curve the speed error then obeys J_e·ë + K_p·ė + K_i·e = 0 (poles
//! at −ζω_c ± ω_c·√(ζ² − 1)). The integrator starts at the engine's own torque estimate at the
//! set point so the transient is short; I and T_load are limited to ±T_max (anti-windup). The
//! load torque is computed from the speed at the start of each internal step and held over it.
//!
//! Load mode — the load torque is the given T_set (the engine finds its own speed).
//!
//! Measurement — over a window of N working cycles (N·θ_cycle/ω, θ_cycle = 4π for a four-stroke
//! engine; rounded to whole internal steps) the mean speed ω̄ = Δφ/Δt, the mean power
//! P̄ = ∫T_load·ω dt/Δt and the cycle-mean torque T̄ = ∫T_load dφ/Δφ = P̄/ω̄ (the work per unit
//! crank angle at the flange). For a steady periodic run these are the engine's cycle-mean
//! (brake) torque and power, because the kinetic and spring energies return to their values
//! after whole cycles. The angle weighting matters for a piston engine: the controller's
//! proportional action makes T_load ripple with the speed, and the time mean of T_load then
//! misses the power K_p·⟨δω²⟩ the dynamometer absorbs from the speed ripple.
//! [`Dynamometer::run_to_steady`] repeats windows until two consecutive windows agree within
//! the tolerance (relative, with the speed within the tolerance of its set-point).
//!
//! Sign convention: T_load > 0 absorbs power (the engine drives the dynamometer); P = T_load·ω.
//! Units SI: N·m, rad/s, W, s.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
J_e·dω/dt = T(ω, u) − T_load                      (the Engine block, see its equations)
speed mode (mode = 0):
  e = ω − ω_set,   T_load = K_p·e + I,   dI/dt = K_i·e,   |T_load|, |I| ≤ max_torque
  K_p = 2·ζ·ω_c·J_e,   K_i = ω_c²·J_e          (ω_c bandwidth, ζ damping_ratio)
load mode (mode = 1):  T_load = T_set
P = T_load·ω
window of N working cycles (N·4π/ω):  w_mean = Δφ/Δt,  P_mean = ∫T_load·ω dt/Δt,  T_mean = P_mean/w_mean";

use crate::engine::{self, Engine, EngineElement, EngineMap, RPM};
use crate::params::{spec, ParamSpec, Relations, SignalSpec, SOLVER_PARAMS};
use crate::solver::state::{decode, encode, NetworkState};
use crate::solver::Network;
use crate::standalone::{Face, Input, Output, Params, Standalone, METHOD};
use serde::{Deserialize, Serialize};

/// What a dynamometer needs of an engine: a flange speed, a load torque input and a step.
pub trait DynoEngine {
    /// Speed of the flange the dynamometer holds (rad/s).
    fn flange_speed(&self) -> f64;
    /// Advances by `substeps` internal steps with the throttle and the load torque held.
    fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> crate::error::Result<()>;
    /// The internal step (s).
    fn step_size(&self) -> f64;
    /// Total rotating inertia seen at the flange at low frequency (kg·m²).
    fn total_inertia(&self) -> f64;
    /// Sets every body of the engine to speed `w` (rad/s), to start a run near the set point.
    fn set_all_speeds(&mut self, w: f64);
    /// The engine's expected mean torque at (ω, u), to preload the controller (N·m).
    fn torque_hint(&self, _w: f64, _throttle: f64) -> f64 {
        0.0
    }
    /// Crank angle of one working cycle (rad): 4π for a four-stroke engine.
    fn cycle_angle(&self) -> f64 {
        4.0 * std::f64::consts::PI
    }
}

impl DynoEngine for Engine {
    fn flange_speed(&self) -> f64 {
        self.speed()
    }
    fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> crate::error::Result<()> {
        Engine::advance(self, throttle, load_torque, substeps)
    }
    fn step_size(&self) -> f64 {
        Engine::step_size(self)
    }
    fn total_inertia(&self) -> f64 {
        self.inertia()
    }
    fn set_all_speeds(&mut self, w: f64) {
        self.set_speed(w);
    }
    fn torque_hint(&self, w: f64, throttle: f64) -> f64 {
        self.map().torque(w, throttle)
    }
}

crate::params! {
    pub const PARAMS;
    /// Settings of the test bed.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct DynoParams {
        bandwidth: "rad/s", default 20.0, range [1e-3, 1e4], "Closed-loop bandwidth w_c of the PI speed controller";
        damping_ratio: "1", default 1.0, range [0.05, 10.0], "Damping ratio of the speed control loop";
        window_cycles: "1", default 10.0, range [1.0, 1e5],
            "Measurement window in working cycles (720 deg each for a four-stroke engine)";
        tolerance: "1", default 1e-5, range [1e-12, 0.1],
            "Steady when two consecutive window means agree within this relative tolerance";
        max_time: "s", default 60.0, range [1e-3, 1e6], "Longest run allowed to reach a steady state";
        max_torque: "N.m", default 2e4, range [1.0, 1e7],
            "Torque capacity of the dynamometer (limits the controller, anti-windup)";
    }
}

impl Relations for DynoParams {}

impl Default for DynoParams {
    fn default() -> Self {
        DynoParams::defaults()
    }
}

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "u", unit: "1", display_unit: Some("%"), description: "Engine throttle 0..1" },
    SignalSpec { name: "w_set", unit: "rad/s", display_unit: Some("rpm"), description: "Speed set-point (speed mode)" },
    SignalSpec { name: "T_set", unit: "N.m", display_unit: None, description: "Load torque (load mode)" },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Engine flange speed" },
    SignalSpec {
        name: "T_load",
        unit: "N.m",
        display_unit: None,
        description: "Load torque the dynamometer applies now",
    },
    SignalSpec {
        name: "T_mean",
        unit: "N.m",
        display_unit: None,
        description: "Cycle-mean torque (work per crank angle) over the last measurement window",
    },
    SignalSpec {
        name: "P_mean",
        unit: "W",
        display_unit: Some("kW"),
        description: "Mean power T_load·w over the last measurement window",
    },
    SignalSpec {
        name: "w_mean",
        unit: "rad/s",
        display_unit: Some("rpm"),
        description: "Mean speed over the last measurement window",
    },
];

/// Hold a speed (PI control of the load torque) or apply a load torque.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum DynoMode {
    /// Speed set-point (rad/s).
    Speed(f64),
    /// Load torque (N·m).
    Load(f64),
}

/// Means over one measurement window.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Measurement {
    /// Mean flange speed (rad/s).
    pub speed: f64,
    /// Cycle-mean load torque ∫T_load dφ/Δφ = P̄/ω̄ (N·m).
    pub torque: f64,
    /// Mean absorbed power T_load·ω (W).
    pub power: f64,
    /// Window length (s).
    pub duration: f64,
}

/// A dynamometer holding an engine.
#[derive(Clone, Debug)]
pub struct Dynamometer<E: DynoEngine> {
    engine: E,
    params: DynoParams,
    mode: DynoMode,
    kp: f64,
    ki: f64,
    integral: f64,
    load: f64,
    time: f64,
    // Window accumulators.
    win_steps: usize,
    win_target: usize,
    acc_w: f64,
    acc_p: f64,
    last: Option<Measurement>,
}

impl<E: DynoEngine> Dynamometer<E> {
    pub fn new(engine: E, params: DynoParams) -> Result<Dynamometer<E>, String> {
        params.validate()?;
        let j = engine.total_inertia();
        let kp = 2.0 * params.damping_ratio * params.bandwidth * j;
        let ki = params.bandwidth * params.bandwidth * j;
        Ok(Dynamometer {
            engine,
            params,
            mode: DynoMode::Load(0.0),
            kp,
            ki,
            integral: 0.0,
            load: 0.0,
            time: 0.0,
            win_steps: 0,
            win_target: 1,
            acc_w: 0.0,
            acc_p: 0.0,
            last: None,
        })
    }

    pub fn engine(&self) -> &E {
        &self.engine
    }
    pub fn engine_mut(&mut self) -> &mut E {
        &mut self.engine
    }
    pub fn into_engine(self) -> E {
        self.engine
    }
    pub fn params(&self) -> &DynoParams {
        &self.params
    }
    pub fn mode(&self) -> DynoMode {
        self.mode
    }
    /// Controller gains (K_p in N·m·s/rad, K_i in N·m/rad).
    pub fn gains(&self) -> (f64, f64) {
        (self.kp, self.ki)
    }
    /// Time since the dynamometer was created (s).
    pub fn time(&self) -> f64 {
        self.time
    }
    /// The load torque applied over the last step (N·m).
    pub fn load_torque(&self) -> f64 {
        self.load
    }
    /// The means of the last completed window, if any.
    pub fn last_measurement(&self) -> Option<Measurement> {
        self.last
    }

    /// Switches the mode; the speed controller's integrator starts from the engine's torque
    /// estimate at the set point with throttle `throttle`. Restarts the measurement window.
    pub fn set_mode(&mut self, mode: DynoMode, throttle: f64) {
        self.mode = mode;
        if let DynoMode::Speed(w) = mode {
            let cap = self.params.max_torque;
            self.integral = self.engine.torque_hint(w, throttle).clamp(-cap, cap);
        }
        self.restart_window();
    }

    fn window_steps(&self) -> usize {
        let w = match self.mode {
            DynoMode::Speed(w) => w,
            DynoMode::Load(_) => self.engine.flange_speed(),
        }
        .abs()
        .max(1.0);
        let t = self.params.window_cycles * self.engine.cycle_angle() / w;
        ((t / self.engine.step_size()).round() as usize).max(1)
    }

    fn restart_window(&mut self) {
        self.win_steps = 0;
        self.win_target = self.window_steps();
        self.acc_w = 0.0;
        self.acc_p = 0.0;
    }

    /// One internal step of the engine with the dynamometer's load. Returns the measurement
    /// when this step completed a window.
    pub fn step(&mut self, throttle: f64) -> crate::error::Result<Option<Measurement>> {
        let h = self.engine.step_size();
        let w0 = self.engine.flange_speed();
        let cap = self.params.max_torque;
        self.load = match self.mode {
            DynoMode::Speed(ws) => {
                let e = w0 - ws;
                let t = (self.kp * e + self.integral).clamp(-cap, cap);
                // Integrate only while the output is not limited (anti-windup).
                if (self.kp * e + self.integral).abs() < cap {
                    self.integral = (self.integral + self.ki * e * h).clamp(-cap, cap);
                }
                t
            }
            DynoMode::Load(t) => t,
        };
        self.engine.advance(throttle, self.load, 1)?;
        self.time += h;
        let w1 = self.engine.flange_speed();
        // Trapezoid over the step with the load held.
        self.acc_w += 0.5 * (w0 + w1) * h;
        self.acc_p += self.load * 0.5 * (w0 + w1) * h;
        self.win_steps += 1;
        if self.win_steps >= self.win_target {
            let d = self.win_steps as f64 * h;
            let torque = if self.acc_w != 0.0 { self.acc_p / self.acc_w } else { self.load };
            let m = Measurement { speed: self.acc_w / d, torque, power: self.acc_p / d, duration: d };
            self.last = Some(m);
            self.restart_window();
            return Ok(Some(m));
        }
        Ok(None)
    }

    /// Runs for at least `duration` s (whole windows) and gives the last window's means.
    pub fn run_for(&mut self, duration: f64, throttle: f64) -> Result<Measurement, String> {
        let end = self.time + duration;
        loop {
            if let Some(m) = self.step(throttle)? {
                if self.time >= end - 1e-12 {
                    return Ok(m);
                }
            }
        }
    }

    fn run_until_steady(&mut self, throttle: f64, target_speed: Option<f64>) -> Result<Measurement, String> {
        let tol = self.params.tolerance;
        let end = self.time + self.params.max_time;
        let mut prev: Option<Measurement> = None;
        while self.time < end {
            let Some(m) = self.step(throttle)? else { continue };
            if let Some(p) = prev {
                let scale = m.torque.abs().max(1e-3 * self.params.max_torque);
                let torque_ok = (m.torque - p.torque).abs() <= tol * scale;
                let speed_ok = match target_speed {
                    Some(ws) => (m.speed - ws).abs() <= tol * ws.abs().max(1.0),
                    None => (m.speed - p.speed).abs() <= tol * m.speed.abs().max(1.0),
                };
                if torque_ok && speed_ok {
                    return Ok(m);
                }
            }
            prev = Some(m);
            // The window follows the speed in load mode.
            self.win_target = self.window_steps();
        }
        Err(format!("dynamometer: no steady state within {} s (last window: {:?})", self.params.max_time, self.last))
    }

    /// Holds the engine at `speed` (rad/s) with throttle `throttle` until the window means are
    /// steady; gives the mean (torque N·m, power W).
    pub fn run_to_steady(&mut self, speed: f64, throttle: f64) -> Result<(f64, f64), String> {
        self.engine.set_all_speeds(speed);
        self.set_mode(DynoMode::Speed(speed), throttle);
        let m = self.run_until_steady(throttle, Some(speed))?;
        Ok((m.torque, m.power))
    }

    /// Loads the engine with `torque` (N·m) at throttle `throttle` until steady; gives the
    /// window means (the speed is where the engine torque meets the load on a stable branch).
    pub fn run_load_to_steady(&mut self, torque: f64, throttle: f64) -> Result<Measurement, String> {
        self.set_mode(DynoMode::Load(torque), throttle);
        self.run_until_steady(throttle, None)
    }
}

// ---------------------------------------------------------------------------------------------
// Saved states: the FMU state and undoing a failed communication step.

#[derive(Serialize, Deserialize)]
struct DynoState {
    net: NetworkState<EngineElement>,
    own: DynoUndo,
}

impl Dynamometer<Engine> {
    /// The test bed's own evolving state: speed controller, measurement window, last result.
    fn own_state(&self) -> DynoUndo {
        DynoUndo {
            mode: self.mode,
            integral: self.integral,
            load: self.load,
            time: self.time,
            win_steps: self.win_steps,
            win_target: self.win_target,
            acc_w: self.acc_w,
            acc_p: self.acc_p,
            last: self.last,
        }
    }

    fn set_own_state(&mut self, u: DynoUndo) {
        self.mode = u.mode;
        self.integral = u.integral;
        self.load = u.load;
        self.time = u.time;
        self.win_steps = u.win_steps;
        self.win_target = u.win_target;
        self.acc_w = u.acc_w;
        self.acc_p = u.acc_p;
        self.last = u.last;
    }

    /// The engine's network and the test bed's controller and window state (tag `DYNO`).
    pub fn save_state(&self, out: &mut Vec<u8>) -> Result<(), String> {
        encode(b"DYNO", &DynoState { net: self.engine.network().state(), own: self.own_state() }, out)
    }

    /// Restores a payload written by `save_state` of a dynamometer with the same engine.
    pub fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let s: DynoState = decode(b"DYNO", bytes)?;
        if s.own.win_target == 0 {
            return Err("the saved dynamometer state has an empty measurement window".to_string());
        }
        self.engine.network_mut().set_state(s.net)?;
        self.set_own_state(s.own);
        Ok(())
    }

    /// Saves the state (the engine's network inside it) for [`Dynamometer::undo_to`].
    pub fn save_undo(&mut self) -> DynoUndo {
        self.engine.network_mut().save_undo();
        self.own_state()
    }
    /// Puts the dynamometer back as it was at `save_undo`.
    pub fn undo_to(&mut self, u: DynoUndo) {
        self.engine.network_mut().undo();
        self.set_own_state(u);
    }
}

/// The dynamometer's own evolving state: kept for undoing a failed communication step (see
/// [`crate::solver::Checkpoint`]) and saved with the engine's network in an FMU state.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct DynoUndo {
    mode: DynoMode,
    integral: f64,
    load: f64,
    time: f64,
    win_steps: usize,
    win_target: usize,
    acc_w: f64,
    acc_p: f64,
    last: Option<Measurement>,
}

/// The dynamometer parameters of the Dynamometer FMU (`tolerance` and `max_time` only steer
/// the Rust API's run-to-steady loops).
pub const FMU_PARAMS: &[ParamSpec] = &[PARAMS[0], PARAMS[1], PARAMS[2], PARAMS[5]];

/// The Dynamometer FMU's mode: a fixed Integer parameter.
pub const MODE_PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "mode",
    unit: "1",
    display_unit: None,
    default: 0.0,
    min: 0.0,
    max: 1.0,
    integer: true,
    description: "0: hold the speed set-point w_set; 1: apply the load torque T_set",
}];

const U: usize = 0;
const W_SET: usize = 1;
const T_SET: usize = 2;

impl Dynamometer<Engine> {
    /// The demand of the FMU inputs, in speed or load mode as the dynamometer is.
    fn demanded(&self, load: bool, inputs: &[f64]) -> DynoMode {
        if load {
            DynoMode::Load(inputs[T_SET])
        } else {
            DynoMode::Speed(inputs[W_SET])
        }
    }
}

/// The Dynamometer FMU: the Engine block on the test bed.
impl Standalone for Dynamometer<Engine> {
    type Elem = EngineElement;

    const FACE: Face = Face {
        model_name: "Dynamometer",
        description: "Engine test bed: holds the Engine block at a speed set-point (PI load torque) or loads it, \
                      and measures torque and power",
        title: "Dynamometer",
        equations: EQUATIONS,
        notes: "The Engine block (all its parameters) on a dynamometer. In speed mode a PI \
                controller sets the absorbed torque so the engine holds <code>w_set</code>; the \
                integrator starts (and restarts whenever <code>w_set</code> changes) at the engine's \
                own torque at the set point and throttle, so the transient is short. In load mode \
                the absorbed torque is <code>T_set</code> and the engine finds its own speed. The \
                load torque is computed from the speed at the start of each internal step and held \
                over it. Sign convention: T_load &gt; 0 absorbs power (the engine drives the \
                dynamometer), P = T_load·ω. <code>T_mean</code>, <code>P_mean</code>, \
                <code>w_mean</code> are the means of the last completed window of \
                <code>window_cycles</code> working cycles (until the first window completes: the \
                instantaneous values). All outputs are states (no direct feedthrough). A \
                communication step is cut into equal internal steps no longer than \
                <code>internal_step</code>.",
        params: &[engine::PARAMS, engine::TABLE_PARAMS, FMU_PARAMS, SOLVER_PARAMS, MODE_PARAMS],
        // The examples are the start values: the test bed runs the engine at full throttle at
        // the set point.
        inputs: &[
            Input::real(INPUTS[0], 1.0, 1.0),
            Input::real(INPUTS[1], 1100.0 * RPM, 1100.0 * RPM),
            Input::real(INPUTS[2], 0.0, 0.0),
        ],
        outputs: &[
            Output::state(OUTPUTS[0]),
            Output::state(OUTPUTS[1]),
            Output::state(OUTPUTS[2]),
            Output::state(OUTPUTS[3]),
            Output::state(OUTPUTS[4]),
            Output::state(SignalSpec {
                name: "P",
                unit: "W",
                display_unit: Some("kW"),
                description: "Power absorbed now, T_load·w",
            }),
        ],
        tag: *b"DYNF",
        stop_time: 2.0,
        ..Face::BASE
    };

    fn build(p: &dyn Params, inputs: &[f64]) -> crate::error::Result<Self> {
        let map = EngineMap::from_params(|n| p.value(n))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(p.value("internal_step"))?;
        let engine = Engine::new(map, p.value("J"), p.value("w_start"), p.value("phi_start"), step, METHOD)?;
        let params = DynoParams {
            bandwidth: p.value("bandwidth"),
            damping_ratio: p.value("damping_ratio"),
            window_cycles: p.value("window_cycles"),
            max_torque: p.value("max_torque"),
            ..DynoParams::default()
        };
        let mut d = Dynamometer::new(engine, params)?;
        let mode = d.demanded(p.value("mode") == 1.0, inputs);
        d.set_mode(mode, inputs[U]);
        Ok(d)
    }

    /// A change of the set-point (re)starts the controller at it.
    fn set_inputs(&mut self, inputs: &[f64]) {
        let mode = self.demanded(matches!(self.mode(), DynoMode::Load(_)), inputs);
        if mode != self.mode() {
            self.set_mode(mode, inputs[U]);
        }
    }

    /// The dynamometer's own steps (its load torque is computed at each), undone together on
    /// failure.
    fn advance(&mut self, inputs: &[f64], _time: f64, h: f64, n: usize) -> crate::error::Result<()> {
        self.engine_mut().set_step_size(h / n as f64);
        self.set_inputs(inputs);
        let undo = self.save_undo();
        for _ in 0..n {
            if let Err(e) = self.step(inputs[U]) {
                self.undo_to(undo);
                return Err(e);
            }
        }
        Ok(())
    }

    fn outputs(&mut self, _inputs: &[f64], out: &mut [f64]) {
        let w = self.engine().speed();
        let t = self.load_torque();
        let m = self.last_measurement();
        out[0] = w;
        out[1] = t;
        out[2] = m.map_or(t, |m| m.torque);
        out[3] = m.map_or(t * w, |m| m.power);
        out[4] = m.map_or(w, |m| m.speed);
        out[5] = t * w;
    }

    /// The engine's network; the saved state adds the controller's (see `save`).
    fn network(&self) -> Option<&Network<EngineElement>> {
        Some(self.engine().network())
    }
    fn network_mut(&mut self) -> Option<&mut Network<EngineElement>> {
        Some(self.engine_mut().network_mut())
    }

    /// The engine's network and the controller's state ([`Dynamometer::save_state`]).
    fn save(block: Option<&Self>, out: &mut Vec<u8>) -> Result<(), String> {
        let state = match block {
            Some(d) => {
                let mut bytes = Vec::new();
                d.save_state(&mut bytes)?;
                Some(bytes)
            }
            None => None,
        };
        encode(&Self::FACE.tag, &state, out)
    }
    fn restore(bytes: &[u8], build: &dyn Fn() -> crate::error::Result<Self>) -> Result<Option<Self>, String> {
        Ok(match decode::<Option<Vec<u8>>>(&Self::FACE.tag, bytes)? {
            Some(state) => {
                let mut d = build()?;
                d.restore_state(&state)?;
                Some(d)
            }
            None => None,
        })
    }
}
