//! Engine block (paper §2.3, "Engine": the external characteristic of the engine).
//!
//! The engine is a mass block: the crank mechanism with flywheel is one body of inertia J_e,
//! driven by the engine torque and loaded by the load torque at the flange (eq. 2). Equations
//! (paper eq. 2 and the Engine block): see [`EQUATIONS`].
//!
//! - T_max(ω): full-fuel (full-load) torque curve, T_min(ω): zero-fuel (motoring, friction and
//!   pumping) torque curve, both tables of (ω in rad/s, torque in N·m) interpolated linearly.
//!   **Outside the table's speed range the end values are held** (constant extrapolation, no
//!   slope); the curves are brake (net flange) torques.
//! - b (N·m·s/rad): an additional viscous friction, for users whose curves exclude it; the
//!   default is 0 because the default curves are already net torques.
//! - The idle governor is proportional (droop): below ω_idle it adds fuel in proportion to the
//!   relative speed deficit with gain K; with the default K = 20 the speed droops by
//!   (T_drag − T_min(ω_idle))/(K·(T_max − T_min)) ≈ 0.6 % of idle under a 100 N·m drag and stays
//!   within 2 % for drags up to ≈ 500 N·m (the fuel it can add is limited to u = 1: "while fuel is
//!   available"). It takes the larger of the driver's throttle and its own demand.
//! - The maximum-speed governor droops the fuel linearly from full at ω_max to zero at ω_cut; at
//!   and above ω_cut the fuel is cut and T = T_min(ω) − b·ω (≤ 0: the motoring torque).
//! - Stall and start (not in the paper; [`StallParams`]): a running engine produces the map's
//!   torque; once it has run above the stall speed ω_stall it stalls when it falls below it, and
//!   at any time when it turns backwards. A stopped engine produces no torque: its friction and
//!   compression are a friction coupling of the crank to the ground of capacity T_drag (both
//!   static and kinetic, Karnopp): it holds the crank at standstill up to T_drag and resists
//!   rotation either way with T_drag, so a vehicle can still push or pull it round through a
//!   closed clutch, but it never turns under its own torque. The starter, while the start
//!   command is on and the engine stopped, adds T_starter·(1 − ω/ω_starter) (a DC motor's line);
//!   the engine fires when the crank reaches ω_fire and runs up to idle under the idle
//!   governor (an engine built running at ω = 0, as the Engine FMU's default, runs up the same
//!   way). Stall and start take effect at internal-step boundaries, like the couplings' modes.
//!
//! Sign convention (blocks.md): T drives the crank, T_out is the load torque resisting at the
//! flange; speeds are positive in the driving direction.
//!
//! Default truck map ([`EngineMap::default_truck`], vehicle6x6.md, an assumption fitted to the
//! paper's 2100 N·m at 1100 rpm and 325 kW at 1800 rpm): full load through (600, 1300),
//! (800, 1750), (1000, 2050), (1100, 2100), (1300, 2080), (1500, 1950), (1800, 1724),
//! (2000, 1450), (2100, 1250) [rpm, N·m]; motoring linear from −80 N·m at 600 rpm to −220 N·m
//! at 2100 rpm; idle 650 rpm; governed 2100 rpm, fuel zero at 2200 rpm; J_e = 3.5 kg·m².
//!
//! FMU table parameters ([`TABLE_PARAMS`]): both curves share one speed grid of
//! [`N_TABLE`] points, exposed as `table.speed[i]` (rad/s, display rpm, strictly increasing),
//! `full_load.torque[i]` and `motoring.torque[i]` (N·m), i = 1..N_TABLE (FMI's 1-based
//! array-element naming). The speeds are parameters too, so an engine with another speed range
//! fits. The speeds must increase strictly (a zero-length segment is refused), so a curve known
//! at fewer points puts the spare points at increasing speeds beyond its range, with the end
//! torque (outside the range the end value is held anyway). [`EngineMap::from_params`] builds
//! the map from these names (and [`PARAMS`]), [`EngineMap::from_table`] from the three arrays.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
J_e·dω/dt = T(ω, u) − T_out,        dφ/dt = ω                                  (eq. 2)
T(ω, u)   = T_min(ω) + u_eff·(T_max(ω) − T_min(ω)) − b·ω
u_eff     = min( max(u, u_idle(ω)), u_gov(ω) ),        u clamped to [0, 1]
u_idle(ω) = clamp( K·(ω_idle − ω)/ω_idle, 0, 1 )                      (idle governor)
u_gov(ω)  = clamp( (ω_cut − ω)/(ω_cut − ω_max), 0, 1 )           (max-speed governor)
P         = T·ω

T_max(ω): full-load curve  (table.speed[i], full_load.torque[i]), linear, ends held
T_min(ω): motoring curve   (table.speed[i], motoring.torque[i]),  linear, ends held

running:  as above; stalls when ω < ω_stall (once it has run above it) or ω < 0
stopped:  T = T_s(ω) while starting, else 0;  friction coupling to ground, capacity T_drag
T_s(ω)    = T_starter·clamp(1 − ω/ω_starter, 0, 1);  fires (runs) at ω ≥ ω_fire";

use crate::assembly::kinds::{integer, mass, real, BlockRuntime, Category, Change, Command, KindSpec, Role, SignalDef};
use crate::assembly::{Assembly, Commands};
use crate::params::{readable, ParamSpec, Relations, SignalSpec, PHI_START, SOLVER_PARAMS, W_START};
use crate::solver::{
    BlockElement, BodyId, Coupling, ElemEval, ElemJac, ElemState, ElementId, ElementPhysics, Method, Network,
    NetworkBuilder, Ports,
};
use crate::standalone::{Face, Input, Output, Params, Standalone, METHOD};
use serde::{Deserialize, Serialize};

/// rad/s per rpm.
pub const RPM: f64 = std::f64::consts::PI / 30.0;

/// Linear interpolation in a table of (x, y) points sorted by x, holding the end values outside.
#[inline]
pub fn interp(table: &[(f64, f64)], x: f64) -> f64 {
    let n = table.len();
    if n == 0 {
        return 0.0;
    }
    if x <= table[0].0 {
        return table[0].1;
    }
    if x >= table[n - 1].0 {
        return table[n - 1].1;
    }
    let i = segment(table, x);
    let (x0, y0) = table[i];
    let (x1, y1) = table[i + 1];
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

/// Slope dy/dx of [`interp`]: the slope of the segment holding x (the right-hand segment at a
/// table point), 0 outside the table.
#[inline]
pub fn interp_slope(table: &[(f64, f64)], x: f64) -> f64 {
    let n = table.len();
    if n < 2 || x < table[0].0 || x >= table[n - 1].0 {
        return 0.0;
    }
    let i = segment(table, x);
    let (x0, y0) = table[i];
    let (x1, y1) = table[i + 1];
    (y1 - y0) / (x1 - x0)
}

/// Index i of the segment [x_i, x_{i+1}) holding x, for x inside the table.
#[inline]
fn segment(table: &[(f64, f64)], x: f64) -> usize {
    let n = table.len();
    let mut i = 0;
    while i + 2 < n && x >= table[i + 1].0 {
        i += 1;
    }
    i
}

/// The engine's external characteristic with its idle and maximum-speed governors.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EngineMap {
    /// Full-fuel torque T_max: (ω rad/s, N·m), speeds strictly increasing.
    pub full_load: Vec<(f64, f64)>,
    /// Zero-fuel (motoring) torque T_min: (ω rad/s, N·m), speeds strictly increasing.
    pub motoring: Vec<(f64, f64)>,
    /// Idle speed ω_idle (rad/s).
    pub idle_speed: f64,
    /// Governed maximum speed ω_max (rad/s): full fuel up to here.
    pub max_speed: f64,
    /// Cut speed ω_cut (rad/s): fuel zero from here.
    pub cut_speed: f64,
    /// Additional viscous friction b (N·m·s/rad).
    pub viscous: f64,
    /// Idle governor gain K (fuel fraction per relative speed deficit, dimensionless).
    pub idle_gain: f64,
}

/// Full-load points of the default truck engine (rpm, N·m), vehicle6x6.md.
pub const TRUCK_FULL_LOAD_RPM: [(f64, f64); 9] = [
    (600.0, 1300.0),
    (800.0, 1750.0),
    (1000.0, 2050.0),
    (1100.0, 2100.0),
    (1300.0, 2080.0),
    (1500.0, 1950.0),
    (1800.0, 1724.0),
    (2000.0, 1450.0),
    (2100.0, 1250.0),
];

/// Motoring torque of the default truck engine at `rpm`: linear from −80 N·m at 600 rpm to
/// −220 N·m at 2100 rpm (vehicle6x6.md).
pub fn truck_motoring_at_rpm(rpm: f64) -> f64 {
    -80.0 - 140.0 * (rpm - 600.0) / 1500.0
}

/// Number of points of each engine curve an FMU exposes as parameters.
pub const N_TABLE: usize = 9;

impl EngineMap {
    /// The default truck engine of vehicle6x6.md.
    pub fn default_truck() -> EngineMap {
        let full_load: Vec<(f64, f64)> = TRUCK_FULL_LOAD_RPM.iter().map(|&(n, t)| (n * RPM, t)).collect();
        let motoring: Vec<(f64, f64)> =
            TRUCK_FULL_LOAD_RPM.iter().map(|&(n, _)| (n * RPM, truck_motoring_at_rpm(n))).collect();
        EngineMap {
            full_load,
            motoring,
            idle_speed: 650.0 * RPM,
            max_speed: 2100.0 * RPM,
            cut_speed: 2200.0 * RPM,
            viscous: 0.0,
            idle_gain: 20.0,
        }
    }

    /// A map from the FMU parameter layout: one speed grid for both curves.
    #[allow(clippy::too_many_arguments)]
    pub fn from_table(
        speeds: &[f64],
        full_load: &[f64],
        motoring: &[f64],
        idle_speed: f64,
        max_speed: f64,
        cut_speed: f64,
        viscous: f64,
        idle_gain: f64,
    ) -> Result<EngineMap, String> {
        if speeds.len() != full_load.len() || speeds.len() != motoring.len() {
            return Err(format!(
                "engine table: {} speeds, {} full-load and {} motoring torques; the counts must agree",
                speeds.len(),
                full_load.len(),
                motoring.len()
            ));
        }
        let m = EngineMap {
            full_load: speeds.iter().zip(full_load).map(|(&w, &t)| (w, t)).collect(),
            motoring: speeds.iter().zip(motoring).map(|(&w, &t)| (w, t)).collect(),
            idle_speed,
            max_speed,
            cut_speed,
            viscous,
            idle_gain,
        };
        m.validate()?;
        Ok(m)
    }

    /// A map from named parameter values: [`PARAMS`] (`idle_speed`, `max_speed`, `cut_speed`,
    /// `b`, `idle_gain`) and [`TABLE_PARAMS`], looked up by name through `get` (an FMU passes
    /// its variable store). Values are range-checked by their specs.
    pub fn from_params(get: impl Fn(&str) -> f64) -> Result<EngineMap, String> {
        let val = |specs: &[ParamSpec], name: &str| crate::params::spec(specs, name).check(get(name));
        let mut speeds = [0.0; N_TABLE];
        let mut full = [0.0; N_TABLE];
        let mut mot = [0.0; N_TABLE];
        for i in 0..N_TABLE {
            speeds[i] = TABLE_PARAMS[i].check(get(TABLE_PARAMS[i].name))?;
            full[i] = TABLE_PARAMS[N_TABLE + i].check(get(TABLE_PARAMS[N_TABLE + i].name))?;
            mot[i] = TABLE_PARAMS[2 * N_TABLE + i].check(get(TABLE_PARAMS[2 * N_TABLE + i].name))?;
            if i > 0 && speeds[i] <= speeds[i - 1] {
                let point = |k: usize| {
                    format!("'{}' = {} rad/s ({:.0} rpm)", TABLE_PARAMS[k].name, readable(speeds[k]), speeds[k] / RPM)
                };
                return Err(format!(
                    "parameter {} must be above {}: the table speeds increase strictly",
                    point(i),
                    point(i - 1)
                ));
            }
        }
        EngineMap::from_table(
            &speeds,
            &full,
            &mot,
            val(PARAMS, "idle_speed")?,
            val(PARAMS, "max_speed")?,
            val(PARAMS, "cut_speed")?,
            val(PARAMS, "b")?,
            val(PARAMS, "idle_gain")?,
        )
    }

    /// Checks the tables and the governor speeds; the error names what is wrong.
    pub fn validate(&self) -> Result<(), String> {
        for (name, t) in [("full_load", &self.full_load), ("motoring", &self.motoring)] {
            if t.is_empty() {
                return Err(format!("engine table '{name}' is empty"));
            }
            for (i, &(w, v)) in t.iter().enumerate() {
                if !w.is_finite() || !v.is_finite() {
                    return Err(format!(
                        "engine table '{name}' point {}: ({}, {}) is not finite",
                        i + 1,
                        readable(w),
                        readable(v)
                    ));
                }
                if w < 0.0 {
                    return Err(format!(
                        "engine table '{name}' point {}: speed {} rad/s is negative",
                        i + 1,
                        readable(w)
                    ));
                }
                if i > 0 && w <= t[i - 1].0 {
                    return Err(format!(
                        "engine table '{name}': speeds must increase strictly, but point {} ({} rad/s) follows {} rad/s",
                        i + 1,
                        readable(w),
                        readable(t[i - 1].0)
                    ));
                }
            }
        }
        for &(w, _) in self.full_load.iter().chain(self.motoring.iter()) {
            let (hi, lo) = (interp(&self.full_load, w), interp(&self.motoring, w));
            if hi < lo {
                return Err(format!(
                    "engine: full-load torque {} N·m is below the motoring torque {} N·m at {} rad/s ({:.0} rpm)",
                    readable(hi),
                    readable(lo),
                    readable(w),
                    w / RPM
                ));
            }
        }
        for (name, v) in [
            ("idle_speed", self.idle_speed),
            ("max_speed", self.max_speed),
            ("cut_speed", self.cut_speed),
            ("b", self.viscous),
            ("idle_gain", self.idle_gain),
        ] {
            crate::params::spec(PARAMS, name).check(v)?;
        }
        if !(self.idle_speed < self.max_speed && self.max_speed < self.cut_speed) {
            return Err(format!(
                "engine: speeds must satisfy idle_speed < max_speed < cut_speed, got {} < {} < {} rad/s",
                readable(self.idle_speed),
                readable(self.max_speed),
                readable(self.cut_speed)
            ));
        }
        Ok(())
    }

    /// Full-fuel torque T_max(ω) (N·m).
    #[inline]
    pub fn full_load_torque(&self, w: f64) -> f64 {
        interp(&self.full_load, w)
    }
    /// Zero-fuel torque T_min(ω) (N·m).
    #[inline]
    pub fn motoring_torque(&self, w: f64) -> f64 {
        interp(&self.motoring, w)
    }
    /// Idle governor fuel demand u_idle(ω).
    #[inline]
    pub fn idle_fuel(&self, w: f64) -> f64 {
        (self.idle_gain * (self.idle_speed - w) / self.idle_speed).clamp(0.0, 1.0)
    }
    /// Maximum-speed governor fuel limit u_gov(ω).
    #[inline]
    pub fn governor_limit(&self, w: f64) -> f64 {
        ((self.cut_speed - w) / (self.cut_speed - self.max_speed)).clamp(0.0, 1.0)
    }
    /// Effective fuel u_eff(ω, u) ∈ [0, 1].
    #[inline]
    pub fn effective_fuel(&self, w: f64, throttle: f64) -> f64 {
        let u = if throttle.is_nan() { 0.0 } else { throttle.clamp(0.0, 1.0) };
        u.max(self.idle_fuel(w)).min(self.governor_limit(w))
    }
    /// d u_eff/dω (1/(rad/s)).
    fn effective_fuel_slope(&self, w: f64, throttle: f64) -> f64 {
        let u = if throttle.is_nan() { 0.0 } else { throttle.clamp(0.0, 1.0) };
        let ui = self.idle_fuel(w);
        let ug = self.governor_limit(w);
        let (demand, d_demand) = if ui > u {
            let raw = self.idle_gain * (self.idle_speed - w) / self.idle_speed;
            (ui, if raw < 1.0 { -self.idle_gain / self.idle_speed } else { 0.0 })
        } else {
            (u, 0.0)
        };
        if ug < demand {
            if ug > 0.0 && ug < 1.0 {
                -1.0 / (self.cut_speed - self.max_speed)
            } else {
                0.0
            }
        } else {
            d_demand
        }
    }

    /// The fuelled part of the torque, u_eff·(T_max − T_min) (N·m): what the combustion adds to
    /// the motoring torque.
    #[inline]
    pub fn fuel_torque(&self, w: f64, throttle: f64) -> f64 {
        self.effective_fuel(w, throttle) * (self.full_load_torque(w) - self.motoring_torque(w))
    }
    /// d/dω of [`Self::fuel_torque`].
    pub fn dfuel_torque_dw(&self, w: f64, throttle: f64) -> f64 {
        let span = self.full_load_torque(w) - self.motoring_torque(w);
        let dspan = interp_slope(&self.full_load, w) - interp_slope(&self.motoring, w);
        self.effective_fuel(w, throttle) * dspan + self.effective_fuel_slope(w, throttle) * span
    }
    /// The friction part T_min(ω) − b·ω (N·m, the torque at zero fuel).
    #[inline]
    pub fn friction_torque(&self, w: f64) -> f64 {
        self.motoring_torque(w) - self.viscous * w
    }
    /// d/dω of [`Self::friction_torque`].
    #[inline]
    pub fn dfriction_torque_dw(&self, w: f64) -> f64 {
        interp_slope(&self.motoring, w) - self.viscous
    }

    /// Engine torque T(ω, u) = T_min + u_eff·(T_max − T_min) − b·ω (N·m).
    #[inline]
    pub fn torque(&self, w: f64, throttle: f64) -> f64 {
        self.friction_torque(w) + self.fuel_torque(w, throttle)
    }
    /// ∂T/∂ω at (ω, u) (N·m·s/rad), piecewise: the table slopes, the governor droops and b.
    pub fn dtorque_dw(&self, w: f64, throttle: f64) -> f64 {
        self.dfriction_torque_dw(w) + self.dfuel_torque_dw(w, throttle)
    }
    /// The largest fuelled torque span max_ω (T_max − T_min) over the table points (N·m).
    pub fn max_fuel_span(&self) -> f64 {
        self.full_load
            .iter()
            .chain(self.motoring.iter())
            .map(|&(w, _)| self.full_load_torque(w) - self.motoring_torque(w))
            .fold(0.0, f64::max)
    }
}

crate::params! {
    pub const STALL_PARAMS;
    /// Stall and start of the engine (see the module documentation).
    #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
    pub struct StallParams {
        w_stall: "rad/s" (display "rpm"), default 300.0 * RPM, range [0.0, 1e3],
            "A running engine that has run faster stalls below this speed";
        w_fire: "rad/s" (display "rpm"), default 150.0 * RPM, range [1e-3, 1e3],
            "A cranked engine fires at this speed";
        t_drag as "T_drag": "N.m", default 150.0, range [0.0, 1e5],
            "Friction and compression torque of the stopped engine (static and kinetic)";
        t_starter as "T_starter": "N.m", default 500.0, range [0.0, 1e5],
            "Starter torque at standstill";
        w_starter: "rad/s" (display "rpm"), default 250.0 * RPM, range [1e-3, 1e3],
            "Starter no-load speed (its torque falls linearly to zero there)";
    }
}

impl Relations for StallParams {
    fn relations(&self) -> crate::error::Result<()> {
        if self.w_fire >= self.w_starter {
            return Err(format!(
                "parameter 'w_fire' = {} rad/s must be below 'w_starter' = {} rad/s (the starter could never fire it)",
                self.w_fire, self.w_starter
            )
            .into());
        }
        Ok(())
    }
}

impl StallParams {
    /// The starter torque at crank speed `w` and its derivative.
    #[inline]
    pub fn starter_torque(&self, w: f64) -> (f64, f64) {
        let x = 1.0 - w / self.w_starter;
        if x >= 1.0 {
            (self.t_starter, 0.0)
        } else if x > 0.0 {
            (self.t_starter * x, -self.t_starter / self.w_starter)
        } else {
            (0.0, 0.0)
        }
    }
}

/// A change of the engine's running state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EngineEvent {
    Stall,
    Start,
}

impl EngineEvent {
    /// How the event is logged (`logEvents`) after its time.
    pub fn logged(self) -> &'static str {
        match self {
            EngineEvent::Stall => "engine: stalled",
            EngineEvent::Start => "engine: started",
        }
    }
}

/// Whether an engine runs, and what decides its next stall or start ([`StallParams`]): the
/// state machine the Engine block and the piston engine share.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct RunState {
    /// Whether the engine runs (burns fuel).
    pub running: bool,
    /// Whether a running engine has run above the stall speed since it started.
    pub armed: bool,
    /// Whether the starter turns the stopped engine.
    pub cranking: bool,
}

impl RunState {
    /// A running engine that has not yet run above its stall speed (as built).
    pub const RUNNING: RunState = RunState { running: true, armed: false, cranking: false };

    /// Engages the starter while `on` and the engine is stopped.
    pub fn set_start(&mut self, on: bool) {
        self.cranking = on && !self.running;
    }

    /// The running state after a step that ended at crank speed `w`: a running engine that has
    /// run above ω_stall stalls below it, and at any speed below zero; a cranked engine fires at
    /// ω_fire.
    pub fn update(&mut self, w: f64, p: &StallParams) -> Option<EngineEvent> {
        if self.running {
            self.armed |= w >= p.w_stall;
            if w < 0.0 || (self.armed && w < p.w_stall) {
                self.running = false;
                self.armed = false;
                return Some(EngineEvent::Stall);
            }
        } else if self.cranking && w >= p.w_fire {
            self.running = true;
            self.cranking = false;
            self.armed = w >= p.w_stall;
            return Some(EngineEvent::Start);
        }
        None
    }
}

/// The engine's torque as a network element acting on the crank body (usually gain 1):
/// τ = g·T(g·ω, throttle) while running, the starter's torque while starting, else none.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EngineElement {
    pub ports: Ports,
    pub map: EngineMap,
    pub stall: StallParams,
    /// Throttle u ∈ [0, 1], set each step from outside.
    pub throttle: f64,
    /// Whether the engine runs (produces the map's torque).
    pub running: bool,
    /// Whether a running engine has run above the stall speed since it started.
    pub armed: bool,
    /// Whether the starter turns the stopped engine.
    pub cranking: bool,
}

impl EngineElement {
    /// A running engine with the default stall and start parameters.
    pub fn new(body: BodyId, map: EngineMap) -> EngineElement {
        Self::with_stall(body, map, StallParams::defaults())
    }

    pub fn with_stall(body: BodyId, map: EngineMap, stall: StallParams) -> EngineElement {
        EngineElement {
            ports: Ports::one(body, 1.0),
            map,
            stall,
            throttle: 0.0,
            running: true,
            armed: false,
            cranking: false,
        }
    }

    /// The crank torque at crank speed `w` and its derivative.
    #[inline]
    pub fn torque(&self, w: f64) -> (f64, f64) {
        if self.running {
            (self.map.torque(w, self.throttle), self.map.dtorque_dw(w, self.throttle))
        } else if self.cranking {
            self.stall.starter_torque(w)
        } else {
            (0.0, 0.0)
        }
    }

    /// The engine's running state.
    pub fn run_state(&self) -> RunState {
        RunState { running: self.running, armed: self.armed, cranking: self.cranking }
    }
    fn set_run_state(&mut self, s: RunState) {
        (self.running, self.armed, self.cranking) = (s.running, s.armed, s.cranking);
    }

    /// Engages the starter while `on` and the engine is stopped.
    pub fn set_start(&mut self, on: bool) {
        let mut s = self.run_state();
        s.set_start(on);
        self.set_run_state(s);
    }

    /// The running state after a step that ended at crank speed `w` ([`RunState::update`]).
    pub fn update_running(&mut self, w: f64) -> Option<EngineEvent> {
        let mut s = self.run_state();
        let event = s.update(w, &self.stall);
        self.set_run_state(s);
        event
    }
}

/// What holds an engine element: the engine's own network, or the library's element enum.
pub trait HoldsEngine: BlockElement {
    fn engine(&self) -> Option<&EngineElement>;
    fn engine_mut(&mut self) -> Option<&mut EngineElement>;
}

impl HoldsEngine for EngineElement {
    fn engine(&self) -> Option<&EngineElement> {
        Some(self)
    }
    fn engine_mut(&mut self) -> Option<&mut EngineElement> {
        Some(self)
    }
}

/// An engine in a network: its crank body, its element and the friction coupling that is the
/// stopped engine's drag.
#[derive(Clone, Copy, Debug)]
pub struct EngineHandle {
    pub body: BodyId,
    pub element: ElementId,
    pub drag: ElementId,
}

impl EngineHandle {
    /// Adds the engine element (running) and its drag coupling on `body`.
    pub fn add<B: HoldsEngine>(
        b: &mut NetworkBuilder<B>,
        name: &str,
        body: BodyId,
        map: EngineMap,
        stall: StallParams,
    ) -> EngineHandle
    where
        EngineElement: Into<B>,
    {
        let element = b.block(name, EngineElement::with_stall(body, map, stall), 0.0);
        let drag = b.coupling(&format!("{name}.drag"), Coupling::friction(Ports::one(body, 1.0)));
        EngineHandle { body, element, drag }
    }

    pub fn element<'a, B: HoldsEngine>(&self, net: &'a Network<B>) -> Option<&'a EngineElement> {
        net.block(self.element).and_then(|b| b.engine())
    }

    pub fn set_throttle<B: HoldsEngine>(&self, net: &mut Network<B>, u: f64) {
        if let Some(e) = net.block_mut(self.element).and_then(|b| b.engine_mut()) {
            e.throttle = u;
        }
    }

    pub fn set_start<B: HoldsEngine>(&self, net: &mut Network<B>, on: bool) {
        if let Some(e) = net.block_mut(self.element).and_then(|b| b.engine_mut()) {
            e.set_start(on);
        }
    }

    pub fn running<B: HoldsEngine>(&self, net: &Network<B>) -> bool {
        self.element(net).is_some_and(|e| e.running)
    }

    /// Stalls or starts the engine after a step, from the crank speed it ended at, and sets the
    /// drag of the stopped engine. Call after every internal step (and once after building).
    pub fn update<B: HoldsEngine>(&self, net: &mut Network<B>) -> Option<EngineEvent> {
        let w = net.speed(self.body);
        let e = net.block_mut(self.element).and_then(|b| b.engine_mut())?;
        let event = e.update_running(w);
        let drag = if e.running { 0.0 } else { e.stall.t_drag };
        if let Some(c) = net.coupling_mut(self.drag) {
            c.set_capacity(drag, drag);
        }
        event
    }
}

impl ElementPhysics for EngineElement {
    #[inline]
    fn ports(&self) -> &Ports {
        &self.ports
    }
    #[inline]
    fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        let w = self.ports.rate(s.w);
        let (t, _) = self.torque(w);
        for k in 0..self.ports.n {
            out.torque[k] = self.ports.gain[k] * t;
        }
    }
    #[inline]
    fn jacobian(&self, s: &ElemState, jac: &mut ElemJac) {
        let w = self.ports.rate(s.w);
        let (_, d) = self.torque(w);
        let p = &self.ports;
        for k in 0..p.n {
            for l in 0..p.n {
                jac.ww[k][l] = p.gain[k] * d * p.gain[l];
            }
        }
    }
}

impl BlockElement for EngineElement {
    fn kind(&self) -> &'static str {
        "engine"
    }
    /// The ports, the throttle and the running state (the map and the stall parameters never
    /// change in a running network).
    fn copy_state_from(&mut self, src: &EngineElement) {
        self.ports = src.ports;
        self.throttle = src.throttle;
        self.running = src.running;
        self.armed = src.armed;
        self.cranking = src.cranking;
    }
}

pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "J",
        unit: "kg.m2",
        display_unit: None,
        default: 3.5,
        min: 1e-4,
        max: 1e4,
        integer: false,
        description: "Inertia of the crank mechanism and flywheel",
    },
    ParamSpec {
        name: "idle_speed",
        unit: "rad/s",
        display_unit: Some("rpm"),
        default: 650.0 * RPM,
        min: 1.0,
        max: 2000.0,
        integer: false,
        description: "Idle speed held by the idle governor",
    },
    ParamSpec {
        name: "max_speed",
        unit: "rad/s",
        display_unit: Some("rpm"),
        default: 2100.0 * RPM,
        min: 1.0,
        max: 5000.0,
        integer: false,
        description: "Governed maximum speed: full fuel available up to here",
    },
    ParamSpec {
        name: "cut_speed",
        unit: "rad/s",
        display_unit: Some("rpm"),
        default: 2200.0 * RPM,
        min: 1.0,
        max: 5000.0,
        integer: false,
        description: "Fuel cut speed: the governor droops the fuel linearly to zero at this speed",
    },
    ParamSpec {
        name: "b",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 0.0,
        min: 0.0,
        max: 1e3,
        integer: false,
        description: "Additional viscous friction (the default curves are net torques already)",
    },
    ParamSpec {
        name: "idle_gain",
        unit: "1",
        display_unit: None,
        default: 20.0,
        min: 0.0,
        max: 1e3,
        integer: false,
        description: "Idle governor gain K: fuel fraction added per relative speed deficit below idle",
    },
    ParamSpec { default: 650.0 * RPM, min: -1e4, max: 1e4, description: "Initial crank speed", ..W_START },
    ParamSpec { description: "Initial crank angle", ..PHI_START },
];

macro_rules! table_point {
    ($name:literal, speed, $rpm:expr) => {
        ParamSpec {
            name: $name,
            unit: "rad/s",
            display_unit: Some("rpm"),
            default: $rpm * RPM,
            min: 0.0,
            max: 5000.0,
            integer: false,
            description: "Speed of an engine-curve table point (shared by the full-load and motoring curves; strictly increasing)",
        }
    };
    ($name:literal, full, $t:expr) => {
        ParamSpec {
            name: $name,
            unit: "N.m",
            display_unit: None,
            default: $t,
            min: -1e5,
            max: 1e5,
            integer: false,
            description: "Full-fuel torque T_max at the table speed of the same index",
        }
    };
    ($name:literal, motoring, $rpm:expr) => {
        ParamSpec {
            name: $name,
            unit: "N.m",
            display_unit: None,
            default: -80.0 - 140.0 * ($rpm - 600.0) / 1500.0,
            min: -1e5,
            max: 1e5,
            integer: false,
            description: "Zero-fuel (motoring) torque T_min at the table speed of the same index",
        }
    };
}

/// The engine curves as FMU parameters: `table.speed[1..9]`, `full_load.torque[1..9]`,
/// `motoring.torque[1..9]`, in that order, defaults from [`EngineMap::default_truck`].
pub const TABLE_PARAMS: &[ParamSpec] = &[
    table_point!("table.speed[1]", speed, 600.0),
    table_point!("table.speed[2]", speed, 800.0),
    table_point!("table.speed[3]", speed, 1000.0),
    table_point!("table.speed[4]", speed, 1100.0),
    table_point!("table.speed[5]", speed, 1300.0),
    table_point!("table.speed[6]", speed, 1500.0),
    table_point!("table.speed[7]", speed, 1800.0),
    table_point!("table.speed[8]", speed, 2000.0),
    table_point!("table.speed[9]", speed, 2100.0),
    table_point!("full_load.torque[1]", full, 1300.0),
    table_point!("full_load.torque[2]", full, 1750.0),
    table_point!("full_load.torque[3]", full, 2050.0),
    table_point!("full_load.torque[4]", full, 2100.0),
    table_point!("full_load.torque[5]", full, 2080.0),
    table_point!("full_load.torque[6]", full, 1950.0),
    table_point!("full_load.torque[7]", full, 1724.0),
    table_point!("full_load.torque[8]", full, 1450.0),
    table_point!("full_load.torque[9]", full, 1250.0),
    table_point!("motoring.torque[1]", motoring, 600.0),
    table_point!("motoring.torque[2]", motoring, 800.0),
    table_point!("motoring.torque[3]", motoring, 1000.0),
    table_point!("motoring.torque[4]", motoring, 1100.0),
    table_point!("motoring.torque[5]", motoring, 1300.0),
    table_point!("motoring.torque[6]", motoring, 1500.0),
    table_point!("motoring.torque[7]", motoring, 1800.0),
    table_point!("motoring.torque[8]", motoring, 2000.0),
    table_point!("motoring.torque[9]", motoring, 2100.0),
];

/// The table parameters (see the module documentation for the layout).
pub fn table_params() -> &'static [ParamSpec] {
    TABLE_PARAMS
}

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "u", unit: "1", display_unit: Some("%"), description: "Throttle (fuel demand) 0..1" },
    SignalSpec { name: "T_out", unit: "N.m", display_unit: None, description: "Load torque at the flange" },
    SignalSpec {
        name: "start",
        unit: "1",
        display_unit: None,
        description: "Starter: 1 cranks a stopped engine (from 0.5), 0 releases it",
    },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Crank speed" },
    SignalSpec { name: "phi", unit: "rad", display_unit: Some("deg"), description: "Crank angle" },
    SignalSpec { name: "T", unit: "N.m", display_unit: None, description: "Engine torque T(w, u) with the governors" },
    SignalSpec { name: "P", unit: "W", display_unit: Some("kW"), description: "Engine power T·w" },
    SignalSpec {
        name: "running",
        unit: "1",
        display_unit: None,
        description: "1 while the engine runs, 0 when stopped",
    },
];

/// A standalone engine: the crank body, the engine torque, the stopped engine's drag and the
/// load torque.
#[derive(Clone, Debug)]
pub struct Engine {
    /// A network of the engine element only: the block sits below `crate::elements`.
    net: Network<EngineElement>,
    handle: EngineHandle,
    load: ElementId,
    j: f64,
    /// Stalls and starts not yet taken ([`Self::take_events`]), with their times (s).
    events: Vec<(f64, EngineEvent)>,
}

/// How many stalls and starts [`Engine`] keeps until they are taken (more are dropped).
const EVENT_CAPACITY: usize = 16;

impl Engine {
    /// A running engine with the default stall and start parameters.
    pub fn new(
        map: EngineMap,
        j: f64,
        w_start: f64,
        phi_start: f64,
        internal_step: f64,
        method: Method,
    ) -> Result<Engine, String> {
        Self::with_stall(map, StallParams::defaults(), j, w_start, phi_start, internal_step, method)
    }

    #[allow(clippy::too_many_arguments)]
    pub fn with_stall(
        map: EngineMap,
        stall: StallParams,
        j: f64,
        w_start: f64,
        phi_start: f64,
        internal_step: f64,
        method: Method,
    ) -> Result<Engine, String> {
        map.validate()?;
        stall.validate()?;
        let j = crate::params::spec(PARAMS, "J").check(j)?;
        let w_start = crate::params::spec(PARAMS, "w_start").check(w_start)?;
        let phi_start = crate::params::spec(PARAMS, "phi_start").check(phi_start)?;
        let mut b = NetworkBuilder::new();
        let crank = b.body("crank", j, w_start, phi_start);
        let handle = EngineHandle::add(&mut b, "engine", crank, map, stall);
        let load = b.torque("T_out", Ports::one(crank, -1.0));
        let net = b.build(internal_step, method)?;
        let mut e = Engine { net, handle, load, j, events: Vec::with_capacity(EVENT_CAPACITY) };
        e.handle.update(&mut e.net);
        e.net.settle_modes();
        Ok(e)
    }

    /// The default truck engine (J_e = 3.5 kg·m²) started at `w_start`.
    pub fn default_truck(w_start: f64, internal_step: f64, method: Method) -> Result<Engine, String> {
        Engine::new(EngineMap::default_truck(), 3.5, w_start, 0.0, internal_step, method)
    }

    fn element(&self) -> &EngineElement {
        self.net.block(self.handle.element).expect("the engine element is a block element")
    }
    fn element_mut(&mut self) -> &mut EngineElement {
        self.net.block_mut(self.handle.element).expect("the engine element is a block element")
    }

    /// Whether the engine runs.
    pub fn running(&self) -> bool {
        self.element().running
    }
    /// Engages the starter while `on` (and the engine stopped).
    pub fn set_start(&mut self, on: bool) {
        self.element_mut().set_start(on);
    }

    pub fn map(&self) -> &EngineMap {
        &self.element().map
    }
    pub fn throttle(&self) -> f64 {
        self.element().throttle
    }
    /// Sets the throttle held from now on (also set by [`Self::advance`]).
    pub fn set_throttle(&mut self, u: f64) {
        self.element_mut().throttle = u;
    }
    pub fn inertia(&self) -> f64 {
        self.j
    }
    pub fn speed(&self) -> f64 {
        self.net.speed(self.handle.body)
    }
    pub fn angle(&self) -> f64 {
        self.net.angle(self.handle.body)
    }
    /// Sets the crank speed (a test rig or an FMU re-initialisation).
    pub fn set_speed(&mut self, w: f64) {
        self.net.set_speed(self.handle.body, w);
    }
    /// Engine torque at the current state and throttle (N·m): T(ω, u) while running, the
    /// starter's while starting, else zero (the stopped engine's drag is [`Self::drag_torque`]).
    pub fn torque(&self) -> f64 {
        self.element().torque(self.speed()).0
    }
    /// The torque of the stopped engine's drag on the crank now (N·m, ≤ 0 against forward
    /// rotation; zero while running).
    pub fn drag_torque(&self) -> f64 {
        self.net.element_eval(self.handle.drag).torque[0]
    }
    /// Engine power T·ω (W).
    pub fn power(&self) -> f64 {
        self.torque() * self.speed()
    }
    pub fn network(&self) -> &Network<EngineElement> {
        &self.net
    }
    pub fn network_mut(&mut self) -> &mut Network<EngineElement> {
        &mut self.net
    }
    pub fn crank_body(&self) -> BodyId {
        self.handle.body
    }
    pub fn engine_element(&self) -> ElementId {
        self.handle.element
    }
    pub fn load_element(&self) -> ElementId {
        self.load
    }
    pub fn set_step_size(&mut self, h: f64) {
        self.net.set_step_size(h);
    }
    pub fn step_size(&self) -> f64 {
        self.net.step_size()
    }

    /// Advances by `substeps` internal steps with throttle and load torque held; the engine
    /// stalls or starts at internal-step boundaries. A failed step leaves the engine as before
    /// the first.
    pub fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> crate::error::Result<()> {
        self.set_throttle(throttle);
        self.net.set_torque(self.load, load_torque);
        self.net.save_undo();
        let n_events = self.events.len();
        for _ in 0..substeps {
            if let Err(e) = self.net.step() {
                self.net.undo();
                self.events.truncate(n_events);
                return Err(e);
            }
            if let Some(e) = self.handle.update(&mut self.net) {
                if self.events.len() < EVENT_CAPACITY {
                    self.events.push((self.net.time(), e));
                }
            }
        }
        Ok(())
    }

    /// The stalls and starts since the last call, each with its time (s, the network's time
    /// at the end of the internal step it happened in), in order.
    pub fn take_events(&mut self, mut f: impl FnMut(f64, EngineEvent)) {
        for &(t, e) in &self.events {
            f(t, e);
        }
        self.events.clear();
    }
}

/// The engine as a block of a description: its crank body, the engine element and the stopped
/// engine's drag, driven by the throttle and the starter.
pub fn kind() -> KindSpec {
    KindSpec {
        name: "engine",
        description: "Engine: external characteristic with idle and maximum-speed governors, stall and start",
        params: PARAMS
            .iter()
            .filter(|p| p.name != "phi_start")
            .chain(TABLE_PARAMS)
            .chain(STALL_PARAMS)
            .chain(OVERSPEED_PARAMS)
            .copied()
            .collect(),
        strings: &[],
        ports: const { &[mass("flange", 0)] },
        signals: &[
            SignalDef {
                name: "throttle",
                unit: "1",
                description: "Throttle 0..1",
                default: 0.0,
                command: Command::Throttle,
            },
            SignalDef {
                name: "start",
                unit: "1",
                description: "Starter: at 0.5 or more it cranks a stopped engine",
                default: 0.0,
                command: Command::Start,
            },
        ],
        inertias: &["J"],
        outputs: |n, _| {
            vec![
                real(n, "speed", "rad/s", Some("rpm"), "Engine speed"),
                real(
                    n,
                    "torque",
                    "N.m",
                    None,
                    "Engine torque on the crank: the map with the governors while running; the starter's \
                     and the stopped engine's drag otherwise",
                ),
                real(n, "power", "W", Some("kW"), "Engine power"),
                integer(n, "running", "1 while the engine runs, 0 when stalled or stopped"),
                integer(n, "overspeed", "1 while the crank turns faster than overspeed_factor × max_speed"),
            ]
        },
        place: |p| {
            let map = EngineMap::from_params(|n| p.value(n)).map_err(|e| p.error(e))?;
            let stall = StallParams::from_lookup(|n| p.value(n)).map_err(|e| p.error(e))?;
            let abuse = OverspeedParams::from_lookup(|n| p.value(n)).map_err(|e| p.error(e))?;
            let body = p.body(0);
            p.builder.set_initial_speed(body, p.value("w_start"));
            let limit = abuse.overspeed_factor * map.max_speed;
            let handle = EngineHandle::add(p.builder, p.name, body, map, stall);
            p.tag(handle.element, Category::Engine);
            p.tag(handle.drag, Category::Engine);
            Ok(Box::new(PlacedEngine { handle, limit, hard_stop: abuse.overspeed_error >= 0.5 }))
        },
    }
}

crate::params! {
    pub const OVERSPEED_PARAMS;
    /// What the vehicle does when the driveline drives its engine past a limit speed.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct OverspeedParams {
        overspeed_factor: "1", default 1.25, range [1.0, 10.0],
            "Limit speed as a multiple of max_speed: above it the engine is overspeeding";
        overspeed_error: "1", default 0.0, range [0.0, 1.0],
            "0: an overspeed is a warning (logged, fmi2Warning); 1: it is an error that refuses the step";
    }
}

impl Relations for OverspeedParams {}

/// The engine in an assembly: the engine and the limit speed a driveline must not drive it past.
#[derive(Clone, Copy, Debug)]
struct PlacedEngine {
    handle: EngineHandle,
    /// overspeed_factor × max_speed (rad/s).
    limit: f64,
    /// Whether an overspeed refuses the step.
    hard_stop: bool,
}

impl PlacedEngine {
    fn overspeed(&self, net: &crate::elements::Network) -> bool {
        net.speed(self.handle.body).abs() > self.limit
    }
}

/// The engine kind's signals.
const THROTTLE: usize = 0;

/// Bits of the engine's watched state.
const RUNNING: i64 = 1;
const OVERSPEED: i64 = 2;

impl BlockRuntime for PlacedEngine {
    fn set_signal(&mut self, signal: usize, value: f64, net: &mut crate::elements::Network, _: &mut Commands) {
        if signal == THROTTLE {
            self.handle.set_throttle(net, value.clamp(0.0, 1.0));
        } else {
            self.handle.set_start(net, value >= 0.5);
        }
    }
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let (net, h) = (a.network(), &self.handle);
        let t = net.element_eval(h.element).torque[0] + net.element_eval(h.drag).torque[0];
        put(net.speed(h.body));
        put(t);
        put(t * net.speed(h.body));
        put(h.running(net) as i32 as f64);
        put(self.overspeed(net) as i32 as f64);
    }
    fn after_step(&mut self, net: &mut crate::elements::Network) {
        self.handle.update(net);
    }
    fn check(&self, net: &crate::elements::Network) -> Result<(), String> {
        if self.hard_stop && self.overspeed(net) {
            return Err(format!(
                "the engine is driven to {:.0} rpm, past its limit of {:.0} rpm (overspeed_error = 1)",
                net.speed(self.handle.body).abs() / RPM,
                self.limit / RPM
            ));
        }
        Ok(())
    }
    fn watch(&self, net: &crate::elements::Network) -> i64 {
        RUNNING * self.handle.running(net) as i64 + OVERSPEED * self.overspeed(net) as i64
    }
    fn change(&self, before: i64, after: i64) -> Option<Change> {
        if (before ^ after) & OVERSPEED != 0 {
            return Some(if after & OVERSPEED != 0 {
                Change::warning("overspeed: driven past its limit speed (rpm)", self.limit / RPM)
            } else {
                Change::info("back below its limit speed")
            });
        }
        Some(Change::info(if after & RUNNING != 0 { "started" } else { "stalled" }))
    }
    fn role(&self) -> Role {
        Role::Engine { body: self.handle.body }
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(*self)
    }
}

/// The Engine FMU: the crank inertia driven by the engine torque and loaded at the flange, with
/// stall and start.
impl Standalone for Engine {
    type Elem = EngineElement;

    const FACE: Face = Face {
        model_name: "Engine",
        description: "Engine external characteristic with idle and maximum-speed governors on the crank inertia \
                      (Kučera & Píštěk §2.3)",
        title: "Engine (external characteristic)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block: the crank mechanism with flywheel is one inertia J driven by the \
             engine torque T and loaded by the load torque <code>T_out</code> at the flange; it \
             gives the crank speed and angle. Sign convention: T drives the crank, T_out \
             resists at the flange, speeds are positive in the driving direction. The curves \
             are brake (net flange) torques; the default map is the truck engine fitted to \
             the paper's 2100 N·m at 1100 rpm and 325 kW at 1800 rpm. Below idle the idle \
             governor adds fuel; from ω_max the fuel droops to zero at ω_cut. Stall and \
             start: once it has run above <code>w_stall</code>, the engine stalls when it \
             falls below it (or whenever it turns backwards); a stopped engine gives no \
             torque and is held and braked by its friction and compression, \
             <code>T_drag</code> either way (a Karnopp friction to the ground), so it never \
             turns under its own torque; <code>start</code> ≥ 0.5 engages the starter on a \
             stopped engine, and it fires at <code>w_fire</code> and runs up to idle. \
             <code>running</code> is 1 while it runs. Outputs <code>w</code>, \
             <code>phi</code>, <code>running</code> are states (no direct feedthrough); \
             <code>T</code> and <code>P</code> are the engine torque (the map's while running, \
             the starter's and the drag otherwise) and power at the current speed and the \
             current throttle <code>u</code> (direct feedthrough from u). ",
            crate::solver_note!()
        ),
        params: &[PARAMS, TABLE_PARAMS, STALL_PARAMS, SOLVER_PARAMS],
        inputs: &[
            Input::real(INPUTS[0], 0.0, 0.6),
            Input::real(INPUTS[1], 0.0, 500.0),
            Input::real(INPUTS[2], 0.0, 0.0),
        ],
        outputs: &[
            Output::state(OUTPUTS[0]),
            Output::state(OUTPUTS[1]),
            Output::real(OUTPUTS[2], &["u"]),
            Output::real(OUTPUTS[3], &["u"]),
            Output::state(OUTPUTS[4]),
        ],
        tag: *b"ENGN",
        stop_time: 2.0,
        ..Face::BASE
    };

    fn build(p: &dyn Params, _inputs: &[f64]) -> crate::error::Result<Engine> {
        let map = EngineMap::from_params(|n| p.value(n))?;
        let stall = StallParams::from_lookup(|n| p.value(n))?;
        let step = crate::params::spec(SOLVER_PARAMS, "internal_step").check(p.value("internal_step"))?;
        Ok(Engine::with_stall(map, stall, p.value("J"), p.value("w_start"), p.value("phi_start"), step, METHOD)?)
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.set_start(inputs[2] >= 0.5);
        self.set_throttle(inputs[0]);
        self.net.set_torque(self.load, inputs[1]);
    }

    /// The engine's own steps (its stall and start are updated after each).
    fn advance(&mut self, inputs: &[f64], _time: f64, h: f64, n: usize) -> crate::error::Result<()> {
        self.set_step_size(h / n as f64);
        self.set_start(inputs[2] >= 0.5);
        Engine::advance(self, inputs[0], inputs[1], n)
    }

    fn take_events(&mut self, end: f64, f: &mut dyn FnMut(f64, &str)) {
        // The engine's clock counts its internal steps from 0; the importer's from its start.
        let offset = end - self.net.time();
        Engine::take_events(self, |t, e| f(t + offset, e.logged()));
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        let w = self.speed();
        // The torque at the current throttle (feedthrough), from the element's running state.
        let u = self.throttle();
        self.set_throttle(inputs[0]);
        let t = self.torque() + self.drag_torque();
        self.set_throttle(u);
        out[0] = w;
        out[1] = self.angle();
        out[2] = t;
        out[3] = t * w;
        out[4] = if self.running() { 1.0 } else { 0.0 };
    }

    fn network(&self) -> Option<&Network<EngineElement>> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut Network<EngineElement>> {
        Some(&mut self.net)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_holds_the_ends_and_is_linear_inside() {
        let t = [(1.0, 10.0), (2.0, 20.0), (4.0, 0.0)];
        assert_eq!(interp(&t, 0.0), 10.0);
        assert_eq!(interp(&t, 5.0), 0.0);
        assert_eq!(interp(&t, 1.5), 15.0);
        assert_eq!(interp(&t, 3.0), 10.0);
        assert_eq!(interp_slope(&t, 3.0), -10.0);
        assert_eq!(interp_slope(&t, 2.0), -10.0);
        assert_eq!(interp_slope(&t, 0.5), 0.0);
        assert_eq!(interp_slope(&t, 4.5), 0.0);
    }

    #[test]
    fn default_map_is_valid_and_table_params_reproduce_it() {
        let m = EngineMap::default_truck();
        m.validate().unwrap();
        assert_eq!(TABLE_PARAMS.len(), 3 * N_TABLE);
        let get =
            |name: &str| TABLE_PARAMS.iter().chain(PARAMS.iter()).find(|p| p.name == name).map(|p| p.default).unwrap();
        let m2 = EngineMap::from_params(get).unwrap();
        for (a, b) in m.full_load.iter().zip(&m2.full_load) {
            assert!((a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12);
        }
        for (a, b) in m.motoring.iter().zip(&m2.motoring) {
            assert!((a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12);
        }
    }
}
