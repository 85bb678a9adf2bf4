//! Control block (paper §4): the driver of the start–shift–stop run as a state machine.
//!
//! The paper gives the algorithm in words (no equations): stand still with the clutch open in
//! the lowest gear; after a set time engage the clutch and move off; shift up each time the
//! engine reaches a set speed (clutch open, throttle minimum, next gear, clutch close, throttle
//! up) until no gear is left; in top gear at the speed limit open the clutch, throttle to
//! minimum, brake until the vehicle stops, and hold. The set points (vehicle6x6.md) are all
//! parameters ([`ControlParams`], [`PARAMS`]).
//!
//! Phases and commands (t_s the start of the phase; ramp(x) = clamp(x, 0, 1), and a ramp of
//! zero duration is a step): see [`EQUATIONS`].
//!
//! What a driver does that the paper's sequence does not say (each a parameter):
//!
//! - **Hill hold.** Standing, the brakes hold at b; from the launch on they stay on until the
//!   clutch carries the load, that is until the brakes no longer hold the vehicle against
//!   rolling back (the sum of the wheels' brake torques, positive against forward rotation,
//!   has risen to 0), and are then released at once: they hold nothing at that instant, so
//!   the release is no jolt, and the vehicle never rolls back on a slope. On the flat they
//!   hold nothing from the start and are released when the launch begins. (A truck's hill
//!   start aid releases the brake pressure when the driveline torque exceeds the torque that
//!   holds the vehicle on the slope; the model measures that balance directly.)
//! - **The throttle is a pedal, not a switch.** After the launch and after each shift it rises
//!   to u_drive at the rate 1/T_rise (full travel in T_rise), and at the start of a shift it
//!   falls at 1/T_unload. A step of the throttle excites the driveline's shuffle (its first
//!   mode, the engine against the vehicle through the soft shafts and tires, 1-2 Hz in the low
//!   gears of the 6x6 truck): the
//!   clutch torque overshoots to nearly twice the step, beyond the static capacity, and the
//!   clutch breaks loose at full throttle although it holds the engine's peak torque.
//! - **No upshift before the engine has pulled.** An upshift needs the clutch locked
//!   (|slip| ≤ w_lock) at the drive throttle for T_pull without interruption, then the engine
//!   speed at ω_up. Without it the shuffle after an engagement throws the engine speed over
//!   ω_up within 0.1 s and the next gear is selected at a vehicle speed where it lugs the
//!   engine.
//! - **The clutch stays closed through the shift's torque reversal, and the gear comes out
//!   there.** At the start of a shift the throttle falls with the clutch closed; once the torque
//!   the clutch transmits has reversed (from driving the gearbox to being driven by it: the
//!   driveline has unwound), the gearbox goes to neutral, unloaded, the clutch still closed, as
//!   a driver floats an unsynchronised box out of gear; then the clutch opens over T_open for
//!   the next gear. If the torque does not reverse, the gear comes out T_unload after the
//!   throttle reached 0. The disc and the gearbox input stay with the engine. Opening the
//!   clutch while the wound-up driveline swings back (the paper's sequence) lets it break away
//!   backwards, and the unwinding shafts whip the light disc and gearbox input (0.25 kg·m²) far
//!   above the engine's governed speed, still in gear (2450 rpm at the 3→4 shift of the 6x6
//!   truck); opening it at the reversal is no better, since the shuffle winds the driveline on
//!   into overrun while the clutch takes T_open to open.
//!
//! Easing off at the stop (v_rel, b_s): below the release speed v_rel the brake demand falls
//! with the speed towards b_s, as a driver eases off for a stop without a jerk. Braking at full
//! demand down to standstill would leave the tires wound up by the whole braking force, and on
//! standstill that elastic carcass deflection springs the vehicle back (centimetres for this
//! truck tire's relaxation length); with the demand eased off, the deflection at the stop is
//! small and the vehicle stays where it stopped. Once stopped the brakes ramp back up to b and
//! hold (t_h the start of Hold).
//!
//! Timing: a phase triggered by a condition (upshift, the torque reversal, brake) starts at the
//! time of the update that saw the condition; the phases that follow start at the scheduled end
//! of the previous one (t_s + duration), so the ramps follow the ideal timeline and the
//! commands are its samples at the update times (each event is seen within one update step). A
//! solver can do better: [`Controller::next_event`] names the next scheduled change and
//! [`Controller::predict_condition`] the time to the next condition, so that a step ends there.
//! Several phases may pass in one update if the update step is longer than a phase. Upshifts
//! are only decided in Drive (not while launching), the brake condition only in Drive in the
//! top gear. Gear 0 is neutral: the gearbox is in neutral from a shift's torque reversal
//! through the gear-change time.
//!
//! Units: SI inside (rad/s, m/s, s, N·m); commands are dimensionless fractions (throttle,
//! clutch engagement, brake force fraction of its maximum). `update` is deterministic and
//! allocation free; the controller is `Clone` (an FMU state copy).

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
phase        throttle             clutch engagement            gear  brake                         ends
Stand        0                    0                            1     b                             t ≥ t_start
Launch       u_launch             ramp((t − t_s)/T_launch)     1     b until released              t ≥ t_s + T_launch
Drive        u_0 → u_drive at     1                            g     0 (b until released)          g < n, locked for T_pull at u_drive
             the rate 1/T_rise                                                                       and ω_e ≥ ω_up → ShiftOpen
                                                                                                    top gear and (ω_e ≥ ω_brake or v ≥ v_brake) → Brake
ShiftOpen    u_0 → 0 at the       1 until t_o, then            g,    0                             t ≥ t_o + T_open
             rate 1/T_unload      1 − ramp((t − t_o)/T_open)   0 from t_o
ShiftChange  0                    0                            0     0                             t ≥ t_s + T_change, then g ← g + 1
ShiftClose   0                    ramp((t − t_s)/T_close)      g     0                             t ≥ t_s + T_close → Drive
Brake        0                    1 − ramp((t − t_s)/T_bopen)  n     min(b·ramp((t − t_s)/T_ramp),  |v| ≤ v_stand → Hold
                                                                          b_s + (b − b_s)·|v|/v_rel)
Hold         0                    0                            n     b_s + (b − b_s)·ramp((t − t_h)/T_ramp)  never (held)

t_s start of the phase, t_h start of Hold, ramp(x) = clamp(x, 0, 1); phase codes 0 Stand .. 7 Hold
u_0 the throttle at the start of the phase; locked: |slip| ≤ w_lock
hill hold: the brakes hold at b from t = 0 until the brake torque Σ T_b (positive against forward rotation) ≥ 0
  from the launch on: then the clutch carries the load; released once, for the rest of the run
ShiftOpen: t_o the first instant with T_c ≤ 0 (the transmitted torque has reversed: neutral, unloaded,
  then the clutch opens), at the latest T_unload after the throttle reached 0
v_rel = stop_release_speed, b_s = stop_brake_level: below v_rel the brake eases off towards b_s";

use crate::params::{spec, ParamSpec, Relations, SignalSpec};
use crate::solver::state::{decode, encode};
use crate::standalone::{Face, Input, Output, Params, Standalone, ValueType};
use serde::{Deserialize, Serialize};

const RPM: f64 = std::f64::consts::PI / 30.0;
const KMH: f64 = 1.0 / 3.6;

crate::params! {
    pub const PARAMS;
    /// The set points of the control block (SI units).
    #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
    pub struct ControlParams {
        start_delay: "s", default 1.0, range [0.0, 1e6],
            "Time standing still (clutch open, lowest gear) before moving off";
        launch_time: "s", default 1.5, range [0.0, 1e3], "Clutch closing time when moving off";
        launch_throttle: "1" (display "%"), default 0.6, range [0.0, 1.0],
            "Throttle while the clutch closes at moving off";
        drive_throttle: "1" (display "%"), default 1.0, range [0.0, 1.0], "Throttle while driving between shifts";
        upshift_speed: "rad/s" (display "rpm"), default 1800.0 * RPM, range [0.0, 1e4],
            "Engine speed at which the next gear is selected";
        shift_open_time: "s", default 0.3, range [0.0, 100.0],
            "Clutch opening time at a shift, from the torque reversal (in neutral)";
        shift_change_time: "s", default 0.2, range [0.0, 100.0], "Gear change time (neutral, clutch open)";
        shift_close_time: "s", default 0.5, range [0.0, 100.0],
            "Clutch closing time after a shift (then the drive throttle)";
        brake_engine_speed: "rad/s" (display "rpm"), default 1900.0 * RPM, range [0.0, 1e4],
            "Engine speed in top gear at which the run ends by braking";
        brake_vehicle_speed: "m/s" (display "km/h"), default 85.0 * KMH, range [0.0, 1e3],
            "Vehicle speed in top gear at which the run ends by braking";
        brake_clutch_open_time: "s", default 0.3, range [0.0, 100.0], "Clutch opening time when the braking starts";
        brake_ramp_time: "s", default 0.5, range [0.0, 100.0], "Time over which the brake rises to its level";
        brake_level: "1" (display "%"), default 0.6, range [0.0, 1.0],
            "Brake demand (fraction of the maximum clamp force) when stopping and holding, and standing before the launch (hill hold)";
        n_gears: count, default 7.0, range [1.0, 32.0],
            "Number of forward gears used (an integer): shifts go 1, 2, ..., n_gears";
        standstill_speed: "m/s" (display "km/h"), default 0.005, range [0.0, 10.0],
            "Vehicle speed below which the vehicle counts as stopped (then the brakes hold)";
        stop_release_speed: "m/s" (display "km/h"), default 2.0, range [0.0, 100.0],
            "Speed below which the brake demand eases off towards stop_brake_level for a stop without a jerk (0: no easing)";
        stop_brake_level: "1" (display "%"), default 0.01, range [0.0, 1.0],
            "Brake demand at the moment of standstill when easing off";
        throttle_rise_time: "s", default 0.5, range [0.0, 100.0],
            "Time the throttle takes to rise from 0 to 1 after the launch and after each shift (a pedal, not a step, which would excite the driveline's shuffle)";
        upshift_pull_time: "s", default 0.5, range [0.0, 1e3],
            "Time the clutch must have been locked at the drive throttle before an upshift";
        lock_slip_speed: "rad/s" (display "rpm"), default 0.1, range [0.0, 1e3],
            "Clutch slip speed up to which the clutch counts as locked";
        shift_unload_time: "s", default 0.3, range [0.0, 100.0],
            "Time the throttle takes to fall from 1 to 0 at the start of a shift, the clutch kept closed; the gear comes out (then the clutch opens) once the clutch torque has reversed, at the latest this time after the throttle reached 0";
        launch_hold_speed: "rad/s" (display "rpm"), default 600.0 * RPM, range [0.0, 1e4],
            "Engine speed below which the clutch closes more slowly when moving off, and stops closing at launch_open_speed (0: the clutch closes on schedule whatever the engine does)";
        launch_open_speed: "rad/s" (display "rpm"), default 500.0 * RPM, range [0.0, 1e4],
            "Engine speed below which the clutch opens again when moving off, ten times as fast as it closes on schedule from 100 rpm below (the driver keeps the engine from stalling)";
    }
}

impl Relations for ControlParams {
    fn relations(&self) -> crate::error::Result<()> {
        if self.n_gears.fract() != 0.0 {
            return Err(format!("parameter 'n_gears' = {} must be a whole number", self.n_gears).into());
        }
        if self.launch_hold_speed > 0.0 && self.launch_open_speed >= self.launch_hold_speed {
            return Err(format!(
                "parameter 'launch_open_speed' = {} rpm must be below launch_hold_speed = {} rpm (or set \
                 launch_hold_speed = 0 to close the clutch on schedule)",
                self.launch_open_speed / RPM,
                self.launch_hold_speed / RPM
            )
            .into());
        }
        Ok(())
    }
}

/// How much faster than its schedule the clutch opens again when the engine is pulled 100 rpm
/// below `launch_open_speed` at moving off (negative: opening).
const LAUNCH_OPEN_RATE: f64 = -10.0;

impl ControlParams {
    /// The top gear, `n_gears` (a whole number).
    pub fn top_gear(&self) -> i32 {
        self.n_gears as i32
    }

    /// The rate at which the launch's clutch ramp advances at engine speed `w`, relative to its
    /// schedule: 1 down to `launch_hold_speed`, falling linearly to 0 at `launch_open_speed`
    /// (the clutch held), and below it opening, up to ten times as fast as it closes from
    /// 100 rpm below: an engine pulled down falls to its stall speed within a tenth of a
    /// second, which a driver's foot answers faster than the clutch was let in.
    pub fn launch_rate(&self, w: f64) -> f64 {
        if self.launch_hold_speed <= 0.0 || w >= self.launch_hold_speed {
            return 1.0;
        }
        if w >= self.launch_open_speed {
            return (w - self.launch_open_speed) / (self.launch_hold_speed - self.launch_open_speed);
        }
        (-LAUNCH_OPEN_RATE * (w - self.launch_open_speed) / (100.0 * RPM)).max(LAUNCH_OPEN_RATE)
    }
}

impl Default for ControlParams {
    fn default() -> Self {
        ControlParams::defaults()
    }
}

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w_engine", unit: "rad/s", display_unit: Some("rpm"), description: "Engine speed" },
    SignalSpec { name: "v_vehicle", unit: "m/s", display_unit: Some("km/h"), description: "Vehicle speed" },
    SignalSpec {
        name: "clutch_slip",
        unit: "rad/s",
        display_unit: Some("rpm"),
        description: "Clutch slip speed, engine side minus disc side (0: locked)",
    },
    SignalSpec {
        name: "clutch_torque",
        unit: "N.m",
        display_unit: None,
        description: "Torque the clutch transmits to the gearbox (negative when the gearbox drives the engine)",
    },
    SignalSpec {
        name: "brake_torque",
        unit: "N.m",
        display_unit: None,
        description: "Sum of the wheels' brake torques, positive against forward rotation (negative while the brakes hold the vehicle against rolling back)",
    },
];

/// What the control block measures at an update (SI units), its [`INPUTS`] in order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Measured {
    /// Engine speed (rad/s).
    pub engine_speed: f64,
    /// Vehicle speed (m/s).
    pub vehicle_speed: f64,
    /// Clutch slip speed, engine side minus disc side (rad/s).
    pub clutch_slip: f64,
    /// Torque the clutch transmits to the gearbox (N·m).
    pub clutch_torque: f64,
    /// Sum of the wheels' brake torques, positive against forward rotation (N·m).
    pub brake_torque: f64,
}

impl Measured {
    /// Engine and vehicle speed alone: the clutch locked and transmitting nothing, the brakes
    /// holding nothing (so the hill hold releases at the launch, a shift goes to neutral at
    /// once, and the clutch counts as locked throughout).
    pub fn speeds(engine_speed: f64, vehicle_speed: f64) -> Measured {
        Measured { engine_speed, vehicle_speed, ..Measured::default() }
    }
}

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "throttle", unit: "1", display_unit: Some("%"), description: "Throttle command 0..1" },
    SignalSpec {
        name: "clutch",
        unit: "1",
        display_unit: Some("%"),
        description: "Clutch engagement command 0 (open)..1 (closed)",
    },
    SignalSpec {
        name: "gear",
        unit: "1",
        display_unit: None,
        description: "Gear command (integer): 0 neutral, 1..n_gears",
    },
    SignalSpec {
        name: "brake",
        unit: "1",
        display_unit: Some("%"),
        description: "Brake command 0..1 (fraction of the maximum clamp force)",
    },
    SignalSpec {
        name: "phase",
        unit: "1",
        display_unit: None,
        description:
            "Control phase: 0 stand, 1 launch, 2 drive, 3 shift-open, 4 shift-change, 5 shift-close, 6 brake, 7 hold",
    },
];

/// The phase of the run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[repr(i32)]
pub enum Phase {
    /// `Phase as i32` equals [`Phase::code`].
    Stand,
    Launch,
    Drive,
    ShiftOpen,
    ShiftChange,
    ShiftClose,
    Brake,
    Hold,
}

impl Phase {
    /// The number the `phase` output carries.
    pub fn code(self) -> i32 {
        match self {
            Phase::Stand => 0,
            Phase::Launch => 1,
            Phase::Drive => 2,
            Phase::ShiftOpen => 3,
            Phase::ShiftChange => 4,
            Phase::ShiftClose => 5,
            Phase::Brake => 6,
            Phase::Hold => 7,
        }
    }
}

/// The commands of one update.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Commands {
    /// Throttle 0..1.
    pub throttle: f64,
    /// Clutch engagement 0 (open) .. 1 (closed).
    pub clutch: f64,
    /// Gear: 0 neutral, 1..n_gears.
    pub gear: i32,
    /// Brake 0..1 (fraction of the maximum clamp force).
    pub brake: f64,
    pub phase: Phase,
}

/// The control state machine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Controller {
    params: ControlParams,
    phase: Phase,
    /// Start time of the current phase (s).
    phase_start: f64,
    /// Start time of the braking (s), for the brake ramp that continues into Hold.
    brake_start: f64,
    /// The engaged (or last engaged) forward gear.
    gear: i32,
    /// Number of upshifts made.
    shifts: u32,
    /// Vehicle speed at the last update (m/s), for easing off the brake at the stop.
    vehicle_speed: f64,
    /// Time of the last update (s).
    now: f64,
    /// Hill hold: the brakes hold the vehicle until the clutch carries its load.
    hill_hold: bool,
    /// Throttle at the start of the current Drive or ShiftOpen phase (it moves from there).
    throttle_from: f64,
    /// In Drive: the update time from which the clutch has been locked without interruption.
    locked_since: Option<f64>,
    /// In ShiftOpen: the instant of the torque reversal, from which the gearbox is in neutral
    /// and the clutch opens (None while the driveline unloads).
    open_start: Option<f64>,
    /// In Launch: how far the clutch ramp has fallen behind its schedule (s) at the last
    /// update, because the engine speed fell below `launch_hold_speed`; exactly 0 while it
    /// has not.
    launch_lag: f64,
    /// In Launch: the ramp's rate since the last update ([`ControlParams::launch_rate`]).
    launch_rate: f64,
    /// In Launch: the time of the last update (s), from which the rate holds.
    launch_since: f64,
}

/// Slack on time comparisons (s), so that a scheduled event at t = k·h is not missed by rounding.
const TIME_EPS: f64 = 1e-9;

#[inline]
fn ramp(elapsed: f64, duration: f64) -> f64 {
    if duration <= 0.0 {
        1.0
    } else {
        (elapsed / duration).clamp(0.0, 1.0)
    }
}

/// The throttle moving from `from` towards `to` at the rate 1/`full_travel` (full travel, 0 to
/// 1, in `full_travel`), `elapsed` after it started.
#[inline]
fn pedal(from: f64, to: f64, elapsed: f64, full_travel: f64) -> f64 {
    // At its scheduled end (to rounding) the pedal is there.
    if elapsed + TIME_EPS >= (to - from).abs() * full_travel {
        return to;
    }
    let step = elapsed.max(0.0) / full_travel;
    from + (to - from).clamp(-step, step)
}

impl Controller {
    /// A controller standing still at t = 0. The parameters are taken as they are (build them
    /// with [`ControlParams::from_lookup`], which checks them, or use [`Controller::checked`]).
    pub fn new(params: ControlParams) -> Controller {
        Controller {
            params,
            phase: Phase::Stand,
            phase_start: 0.0,
            brake_start: 0.0,
            gear: 1,
            shifts: 0,
            vehicle_speed: 0.0,
            now: 0.0,
            hill_hold: true,
            throttle_from: 0.0,
            locked_since: None,
            open_start: None,
            launch_lag: 0.0,
            launch_rate: 1.0,
            launch_since: 0.0,
        }
    }

    /// [`Controller::new`] after checking every parameter against its spec.
    pub fn checked(params: ControlParams) -> Result<Controller, String> {
        params.validate()?;
        Ok(Controller::new(params))
    }

    /// Back to standing still at t = 0.
    pub fn reset(&mut self) {
        *self = Controller::new(self.params);
    }

    pub fn params(&self) -> &ControlParams {
        &self.params
    }
    pub fn phase(&self) -> Phase {
        self.phase
    }
    /// Start time of the current phase (s).
    pub fn phase_start(&self) -> f64 {
        self.phase_start
    }
    /// Number of upshifts made so far.
    pub fn shifts(&self) -> u32 {
        self.shifts
    }
    /// Whether the brakes still hold the vehicle for the launch (hill hold).
    pub fn hill_hold(&self) -> bool {
        self.hill_hold
    }
    /// In ShiftOpen, the instant of the torque reversal, from which the gearbox is in neutral and
    /// the clutch opens (None while the driveline unloads).
    pub fn open_start(&self) -> Option<f64> {
        self.open_start
    }

    /// In Launch: how far the clutch ramp is behind its schedule at `t` (s), at the rate since
    /// the last update; never more than the time since the phase started (the clutch open).
    fn lag_at(&self, t: f64) -> f64 {
        if self.launch_rate == 1.0 {
            return self.launch_lag;
        }
        let lag = self.launch_lag + (t - self.launch_since).max(0.0) * (1.0 - self.launch_rate);
        lag.min(t - self.phase_start).max(0.0)
    }

    fn enter(&mut self, phase: Phase, start: f64) {
        self.phase = phase;
        self.phase_start = start;
    }

    /// In Drive: the instant the throttle reaches the drive throttle.
    fn rise_end(&self) -> f64 {
        let p = &self.params;
        self.phase_start + (p.drive_throttle - self.throttle_from).abs() * p.throttle_rise_time
    }

    /// In ShiftOpen: the instant the throttle reaches 0.
    fn unload_end(&self) -> f64 {
        self.phase_start + self.throttle_from * self.params.shift_unload_time
    }

    /// In Drive: the instant from which an upshift may start (the clutch locked at the drive
    /// throttle for `upshift_pull_time`), if the clutch is locked.
    pub fn pull_end(&self) -> Option<f64> {
        self.locked_since.map(|l| l.max(self.rise_end()) + self.params.upshift_pull_time)
    }

    /// The time at which the commands next change by schedule after the last update (a ramp's
    /// end, a shift's next stage, the end of the pull before an upshift), if one is due: a
    /// solver can end a step there, so that the commands change at that instant rather than at
    /// the next update.
    pub fn next_event(&self) -> Option<f64> {
        let p = &self.params;
        let s = self.phase_start;
        let after = |t: f64| t > self.now + TIME_EPS;
        let first = |times: &[Option<f64>]| {
            times
                .iter()
                .flatten()
                .copied()
                .filter(|&t| after(t))
                .fold(None, |m: Option<f64>, t| Some(m.map_or(t, |m| m.min(t))))
        };
        match self.phase {
            Phase::Stand => Some(p.start_delay),
            Phase::Launch => Some(s + p.launch_time + self.launch_lag),
            Phase::Drive => {
                let pull = if self.gear < p.top_gear() { self.pull_end() } else { None };
                first(&[Some(self.rise_end()), pull])
            }
            Phase::ShiftOpen => match self.open_start {
                None => first(&[Some(self.unload_end()), Some(self.unload_end() + p.shift_unload_time)]),
                Some(o) => Some(o + p.shift_open_time),
            },
            Phase::ShiftChange => Some(s + p.shift_change_time),
            Phase::ShiftClose => Some(s + p.shift_close_time),
            Phase::Brake | Phase::Hold => None,
        }
    }

    /// The time from now until the current phase's condition is met (the hill hold's release,
    /// an upshift, a shift's torque reversal, the start of the braking, the standstill),
    /// predicted linearly from the measurements `m` and their rates `rate` (per second; the
    /// slip's rate is not used); `None` when the phase does not end by a condition now or no
    /// crossing is predicted within `horizon` (s), `Some(0.0)` when the condition holds already.
    /// A solver ends its step at this instant and then calls [`Controller::update_located`],
    /// so that the decision does not wait for the next step.
    pub fn predict_condition(&self, m: &Measured, rate: &Measured, horizon: f64) -> Option<f64> {
        let p = &self.params;
        // Time until g + ġ·dt reaches 0 for the event function g (met when g ≥ 0).
        let crossing = |g: f64, rate: f64| -> Option<f64> {
            if g >= 0.0 {
                Some(0.0)
            } else if rate > 0.0 && g + rate * horizon >= 0.0 {
                Some(-g / rate)
            } else {
                None
            }
        };
        let earliest = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(x), Some(y)) => Some(x.min(y)),
            (x, y) => x.or(y),
        };
        match self.phase {
            Phase::Launch if self.hill_hold => crossing(m.brake_torque, rate.brake_torque),
            Phase::Drive if self.gear < p.top_gear() => match self.pull_end() {
                Some(e) if e <= self.now + TIME_EPS => crossing(m.engine_speed - p.upshift_speed, rate.engine_speed),
                _ => None,
            },
            Phase::Drive => earliest(
                crossing(m.engine_speed - p.brake_engine_speed, rate.engine_speed),
                crossing(m.vehicle_speed - p.brake_vehicle_speed, rate.vehicle_speed),
            ),
            Phase::ShiftOpen if self.open_start.is_none() => crossing(-m.clutch_torque, -rate.clutch_torque),
            Phase::Brake => {
                let s = m.vehicle_speed.signum();
                crossing(p.standstill_speed - m.vehicle_speed.abs(), -s * rate.vehicle_speed)
            }
            _ => None,
        }
    }

    /// Advances the state machine to time `t` (s) with the measurements `m`, and gives the
    /// commands for the time from `t` on.
    pub fn update(&mut self, t: f64, m: &Measured) -> Commands {
        self.advance(t, m, false)
    }

    /// As [`Controller::update`] at the instant a solver located for the current phase's
    /// condition ([`Controller::predict_condition`]): the condition counts as met, though the
    /// measurements may miss its threshold by the location's rounding.
    pub fn update_located(&mut self, t: f64, m: &Measured) -> Commands {
        self.advance(t, m, true)
    }

    fn advance(&mut self, t: f64, m: &Measured, mut located: bool) -> Commands {
        self.vehicle_speed = m.vehicle_speed;
        self.now = t;
        let p = self.params;
        let due = |at: f64| t + TIME_EPS >= at;
        let locked = m.clutch_slip.abs() <= p.lock_slip_speed;
        // Each pass makes at most one transition; with zero-length phases one update may run
        // through all shifts, so the bound covers 4 passes per gear.
        for _ in 0..(4 * p.top_gear().max(1) as usize + 8) {
            let s = self.phase_start;
            match self.phase {
                Phase::Stand => {
                    if due(p.start_delay) {
                        self.enter(Phase::Launch, p.start_delay);
                        self.launch_lag = 0.0;
                        self.launch_rate = 1.0;
                        self.launch_since = p.start_delay;
                        continue;
                    }
                }
                Phase::Launch => {
                    let met = std::mem::take(&mut located);
                    if self.hill_hold && (met || m.brake_torque >= 0.0) {
                        self.hill_hold = false;
                    }
                    // The driver watches the engine: the ramp falls behind its schedule while
                    // the engine speed is below launch_hold_speed.
                    self.launch_lag = self.lag_at(t);
                    self.launch_since = t;
                    self.launch_rate = p.launch_rate(m.engine_speed);
                    let end = s + p.launch_time + self.launch_lag;
                    if self.launch_rate == 1.0 && due(end) {
                        self.enter(Phase::Drive, end);
                        self.throttle_from = p.launch_throttle;
                        self.locked_since = None;
                        continue;
                    }
                }
                Phase::Drive => {
                    let met = std::mem::take(&mut located);
                    if self.hill_hold && m.brake_torque >= 0.0 {
                        self.hill_hold = false;
                    }
                    self.locked_since = if locked { Some(self.locked_since.unwrap_or(t)) } else { None };
                    if self.gear < p.top_gear() {
                        let pulled = self.pull_end().is_some_and(due);
                        if pulled && (met || m.engine_speed >= p.upshift_speed) {
                            let from = self.commands(t).throttle;
                            self.enter(Phase::ShiftOpen, t);
                            self.throttle_from = from;
                            self.open_start = None;
                            continue;
                        }
                    } else if met || m.engine_speed >= p.brake_engine_speed || m.vehicle_speed >= p.brake_vehicle_speed
                    {
                        self.enter(Phase::Brake, t);
                        self.brake_start = t;
                        continue;
                    }
                }
                Phase::ShiftOpen => {
                    let met = std::mem::take(&mut located);
                    if self.open_start.is_none() {
                        let unloaded = self.unload_end();
                        if met || m.clutch_torque <= 0.0 {
                            self.open_start = Some(t);
                        } else if due(unloaded + p.shift_unload_time) {
                            self.open_start = Some(unloaded + p.shift_unload_time);
                        }
                    }
                    if let Some(o) = self.open_start {
                        if due(o + p.shift_open_time) {
                            self.enter(Phase::ShiftChange, o + p.shift_open_time);
                            continue;
                        }
                    }
                }
                Phase::ShiftChange => {
                    if due(s + p.shift_change_time) {
                        self.gear = (self.gear + 1).min(p.top_gear());
                        self.shifts += 1;
                        self.enter(Phase::ShiftClose, s + p.shift_change_time);
                        continue;
                    }
                }
                Phase::ShiftClose => {
                    if due(s + p.shift_close_time) {
                        self.enter(Phase::Drive, s + p.shift_close_time);
                        self.throttle_from = 0.0;
                        self.locked_since = None;
                        continue;
                    }
                }
                Phase::Brake => {
                    if std::mem::take(&mut located) || m.vehicle_speed.abs() <= p.standstill_speed {
                        self.enter(Phase::Hold, t);
                        continue;
                    }
                }
                Phase::Hold => {}
            }
            break;
        }
        self.commands(t)
    }

    /// The commands of the current phase at time `t` (no state change).
    pub fn commands(&self, t: f64) -> Commands {
        let p = &self.params;
        let e = t - self.phase_start;
        let hold = if self.hill_hold { p.brake_level } else { 0.0 };
        let (throttle, clutch, gear, brake) = match self.phase {
            Phase::Stand => (0.0, 0.0, 1, p.brake_level),
            Phase::Launch => (p.launch_throttle, ramp(e - self.lag_at(t), p.launch_time), 1, hold),
            Phase::Drive => {
                (pedal(self.throttle_from, p.drive_throttle, e, p.throttle_rise_time), 1.0, self.gear, hold)
            }
            Phase::ShiftOpen => {
                let throttle = pedal(self.throttle_from, 0.0, e, p.shift_unload_time);
                match self.open_start {
                    None => (throttle, 1.0, self.gear, 0.0),
                    Some(o) => (throttle, 1.0 - ramp(t - o, p.shift_open_time), 0, 0.0),
                }
            }
            Phase::ShiftChange => (0.0, 0.0, 0, 0.0),
            Phase::ShiftClose => (0.0, ramp(e, p.shift_close_time), self.gear, 0.0),
            Phase::Brake => {
                let mut brake = p.brake_level * ramp(e, p.brake_ramp_time);
                if p.stop_release_speed > 0.0 && self.vehicle_speed.abs() < p.stop_release_speed {
                    let eased = p.stop_brake_level
                        + (p.brake_level - p.stop_brake_level) * self.vehicle_speed.abs() / p.stop_release_speed;
                    brake = brake.min(eased);
                }
                (0.0, 1.0 - ramp(e, p.brake_clutch_open_time), self.gear, brake)
            }
            Phase::Hold => {
                let from =
                    if p.stop_release_speed > 0.0 { p.stop_brake_level.min(p.brake_level) } else { p.brake_level };
                (0.0, 0.0, self.gear, from + (p.brake_level - from) * ramp(e, p.brake_ramp_time))
            }
        };
        Commands { throttle, clutch, gear, brake, phase: self.phase }
    }
}

/// The update period of the Control FMU's state machine (same name as the solver step of the
/// other blocks).
pub const UPDATE_PARAMS: &[ParamSpec] = &[ParamSpec {
    description: "Update period: a communication step is cut into equal substeps no longer than this and the \
                  controller is updated at the end of each",
    ..crate::params::SOLVER_PARAMS[0]
}];

/// The Control block's own FMU: the controller, the communication time of its first step (it
/// counts time from it) and the commands of its last update (its outputs).
#[derive(Clone, Debug)]
pub struct StandaloneControl {
    ctrl: Controller,
    start: Option<f64>,
    commands: Commands,
}

fn measured(inputs: &[f64]) -> Measured {
    Measured {
        engine_speed: inputs[0],
        vehicle_speed: inputs[1],
        clutch_slip: inputs[2],
        clutch_torque: inputs[3],
        brake_torque: inputs[4],
    }
}

impl Standalone for StandaloneControl {
    type Elem = crate::elements::Block;

    const FACE: Face = Face {
        model_name: "Control",
        description: "Driver of the start-shift-stop run: throttle, clutch, gear and brake commands (Kučera & Píštěk §4)",
        title: "Control block (§4)",
        equations: EQUATIONS,
        notes: "The paper's algorithm as a state machine, driven as a driver does: stand still with \
                the clutch open in the lowest gear and the brakes on; after <code>start_delay</code> \
                engage the clutch and move off, the brakes held until the clutch carries the load \
                (<code>brake_torque</code> has risen to 0: no roll-back on a slope); shift up once \
                the clutch has been locked (<code>clutch_slip</code>) at the drive throttle for \
                <code>upshift_pull_time</code> and the engine reaches <code>upshift_speed</code> \
                (throttle off with the clutch closed until <code>clutch_torque</code> reverses, then \
                neutral and the clutch opens, next gear, clutch close, throttle up at \
                <code>throttle_rise_time</code>) until the top gear <code>n_gears</code>; in the top \
                gear at <code>brake_engine_speed</code> or <code>brake_vehicle_speed</code> open the \
                clutch, brake until the vehicle stops (easing off below \
                <code>stop_release_speed</code> so the wound-up tires do not spring the vehicle back) \
                and hold. Unconnected, the clutch and brake inputs are 0: the clutch counts as locked \
                and unloaded, the brakes as holding nothing. Time is counted from the start of the simulation. A communication step is cut \
                into equal substeps no longer than <code>internal_step</code>; the controller is \
                updated at the end of each with the inputs held, so phase changes are seen within \
                one substep and the ramps follow the ideal timeline. The outputs are the commands \
                for the time from the last update on: they depend on the inputs of the previous \
                communication step, not directly on the current ones (no direct feedthrough); at \
                initialization the controller is updated once at t = 0 with the initial inputs.",
        params: &[PARAMS, UPDATE_PARAMS],
        inputs: &[
            Input::real(INPUTS[0], 0.0, 150.0),
            Input::real(INPUTS[1], 0.0, 2.0),
            Input::real(INPUTS[2], 0.0, 0.0),
            Input::real(INPUTS[3], 0.0, 0.0),
            Input::real(INPUTS[4], 0.0, 0.0),
        ],
        outputs: &[
            Output::state(OUTPUTS[0]),
            Output::state(OUTPUTS[1]),
            Output::discrete(ValueType::Integer, OUTPUTS[2].name, OUTPUTS[2].description),
            Output::state(OUTPUTS[3]),
            Output::discrete(ValueType::Integer, OUTPUTS[4].name, OUTPUTS[4].description),
        ],
        tag: *b"CTRL",
        stop_time: 10.0,
        step: 1e-2,
        ..Face::BASE
    };

    /// The controller, updated once at t = 0 with the initial inputs.
    fn build(p: &dyn Params, inputs: &[f64]) -> crate::error::Result<StandaloneControl> {
        let params = ControlParams::from_lookup(|n| p.value(n))?;
        spec(UPDATE_PARAMS, "internal_step").check(p.value("internal_step"))?;
        let mut ctrl = Controller::new(params);
        ctrl.update(0.0, &measured(inputs));
        let commands = ctrl.commands(0.0);
        Ok(StandaloneControl { ctrl, start: None, commands })
    }

    /// The controller reads its inputs at its updates (see [`Standalone::advance`]).
    fn set_inputs(&mut self, _inputs: &[f64]) {}

    /// Updates the controller at the end of each of the `n` substeps, with the inputs held,
    /// counting time from the first step's communication time.
    fn advance(&mut self, inputs: &[f64], time: f64, h: f64, n: usize) -> crate::error::Result<()> {
        let m = measured(inputs);
        let base = time - *self.start.get_or_insert(time);
        let hs = h / n as f64;
        let mut cmd = self.ctrl.commands(base);
        for k in 1..=n {
            let t = if k == n { base + h } else { base + k as f64 * hs };
            cmd = self.ctrl.update(t, &m);
        }
        self.commands = cmd;
        Ok(())
    }

    fn outputs(&mut self, _inputs: &[f64], out: &mut [f64]) {
        let c = &self.commands;
        out.copy_from_slice(&[c.throttle, c.clutch, f64::from(c.gear), c.brake, f64::from(c.phase.code())]);
    }

    fn network(&self) -> Option<&crate::elements::Network> {
        None
    }
    fn network_mut(&mut self) -> Option<&mut crate::elements::Network> {
        None
    }

    /// The controller and the time of the first step.
    fn save(block: Option<&Self>, out: &mut Vec<u8>) -> Result<(), String> {
        encode(&Self::FACE.tag, &(block.map(|b| &b.ctrl), block.and_then(|b| b.start)), out)
    }
    fn restore(bytes: &[u8], build: &dyn Fn() -> crate::error::Result<Self>) -> Result<Option<Self>, String> {
        let (ctrl, start): (Option<Controller>, Option<f64>) = decode(&Self::FACE.tag, bytes)?;
        match ctrl {
            Some(ctrl) => {
                // The FMU keeps the restored outputs (they have no direct feedthrough, so nothing
                // rewrites them before the next step, which writes its own commands): the
                // commands held here until then are not read.
                let commands = build()?.commands;
                Ok(Some(StandaloneControl { ctrl, start, commands }))
            }
            None => Ok(None),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_launch_clutch_slows_holds_and_opens_as_the_engine_is_pulled_down() {
        let p = ControlParams::default();
        let rate = |rpm: f64| p.launch_rate(rpm * RPM);
        assert_eq!([rate(650.0), rate(600.0), rate(500.0), rate(400.0), rate(300.0)], [1.0, 1.0, 0.0, -10.0, -10.0]);
        assert!((rate(550.0) - 0.5).abs() < 1e-12 && (rate(450.0) + 5.0).abs() < 1e-12);
        let off = ControlParams { launch_hold_speed: 0.0, ..p };
        assert_eq!(off.launch_rate(0.0), 1.0);
        // Launch at 1 s; the engine idles for 0.3 s, then is held at 550 rpm for 0.2 s (the
        // ramp at half its rate), then at 500 rpm (held), then pulled to 400 rpm (opening at
        // ten times its closing rate).
        let mut c = Controller::new(p);
        let clutch = |c: &Controller, t: f64| c.commands(t).clutch;
        c.update(1.0, &Measured::speeds(700.0 * RPM, 0.0));
        c.update(1.3, &Measured::speeds(550.0 * RPM, 0.0));
        assert!((clutch(&c, 1.3) - 0.3 / 1.5).abs() < 1e-12);
        c.update(1.5, &Measured::speeds(500.0 * RPM, 0.0));
        assert!((clutch(&c, 1.5) - 0.4 / 1.5).abs() < 1e-12, "{}", clutch(&c, 1.5));
        assert!((clutch(&c, 1.6) - 0.4 / 1.5).abs() < 1e-12, "held");
        c.update(1.6, &Measured::speeds(400.0 * RPM, 0.0));
        assert!((clutch(&c, 1.62) - (0.4 - 0.2) / 1.5).abs() < 1e-12, "{}", clutch(&c, 1.62));
        assert_eq!(clutch(&c, 1.7), 0.0, "open, not below");
        // The launch ends once the ramp, lagged, is complete: not at 2.5 s.
        c.update(1.7, &Measured::speeds(700.0 * RPM, 0.0));
        c.update(2.5, &Measured::speeds(700.0 * RPM, 0.0));
        assert_eq!(c.phase(), Phase::Launch);
        c.update(3.2, &Measured::speeds(700.0 * RPM, 0.0));
        assert_eq!(c.phase(), Phase::Drive);
    }

    #[test]
    fn defaults_agree_with_the_specs() {
        let d = ControlParams::default();
        let from = ControlParams::from_lookup(|n| crate::params::spec(PARAMS, n).default).unwrap();
        assert_eq!(d, from);
        d.validate().unwrap();
    }

    /// Measurements with the given speeds and rates (the clutch locked, no torques).
    fn speeds(w: f64, v: f64) -> Measured {
        Measured::speeds(w, v)
    }

    #[test]
    fn conditions_are_predicted_and_taken_at_the_located_instant() {
        let p = ControlParams::default();
        let mut c = Controller::new(p);
        assert_eq!(c.predict_condition(&speeds(0.0, 0.0), &speeds(1e3, 1.0), 10.0), None, "standing ends by time");
        let drive = p.start_delay + p.launch_time;
        c.update(drive, &speeds(100.0, 1.0));
        assert_eq!(c.phase(), Phase::Drive);
        // The throttle rises from the launch throttle to the drive throttle, then the clutch
        // must stay locked for the pull time: the next scheduled event is the pedal's end, then
        // the pull's; no upshift is predicted before.
        let rise = drive + (p.drive_throttle - p.launch_throttle) * p.throttle_rise_time;
        assert!((c.next_event().unwrap() - rise).abs() < 1e-12);
        let w = p.upshift_speed - 8.5;
        assert_eq!(c.predict_condition(&speeds(w, 1.0), &speeds(100.0, 0.5), 0.1), None, "not pulled yet");
        c.update(rise, &speeds(w, 1.0));
        assert!((c.next_event().unwrap() - (rise + p.upshift_pull_time)).abs() < 1e-12);
        c.update(rise + p.upshift_pull_time, &speeds(w, 1.0));
        assert_eq!(c.phase(), Phase::Drive);
        // 8.5 rad/s below the upshift speed, rising at 100 rad/s²: 85 ms ahead.
        let dt = c.predict_condition(&speeds(w, 1.0), &speeds(100.0, 0.5), 0.1).unwrap();
        assert!((dt - 0.085).abs() < 1e-12, "{dt}");
        assert_eq!(c.predict_condition(&speeds(w, 1.0), &speeds(100.0, 0.5), 0.08), None, "beyond the horizon");
        assert_eq!(c.predict_condition(&speeds(w, 1.0), &speeds(-100.0, 0.5), 1.0), None, "falling");
        let at = speeds(p.upshift_speed, 1.0);
        assert_eq!(c.predict_condition(&at, &speeds(0.0, 0.0), 0.1), Some(0.0), "met already");
        // update() waits for the threshold; update_located() takes the condition as met.
        let t = rise + p.upshift_pull_time + 0.1;
        let mut d = c.clone();
        d.update(t, &speeds(p.upshift_speed - 1e-4, 1.0));
        assert_eq!(d.phase(), Phase::Drive);
        d.update_located(t, &speeds(p.upshift_speed - 1e-4, 1.0));
        assert_eq!((d.phase(), d.phase_start()), (Phase::ShiftOpen, t));
        // A slipping clutch restarts the pull.
        let mut e = c.clone();
        e.update(t, &Measured { clutch_slip: 1.0, ..speeds(p.upshift_speed, 1.0) });
        e.update(t + 0.01, &speeds(p.upshift_speed, 1.0));
        assert_eq!(e.phase(), Phase::Drive, "locked again only from t + 0.01");
        assert!((e.next_event().unwrap() - (t + 0.01 + p.upshift_pull_time)).abs() < 1e-12);
        // In the top gear the first of the two braking conditions counts.
        let mut top = Controller::new(ControlParams { n_gears: 1.0, ..p });
        top.update(drive, &speeds(100.0, 1.0));
        let v = p.brake_vehicle_speed - 1.0;
        let m = speeds(p.brake_engine_speed - 10.0, v);
        let dt = top.predict_condition(&m, &speeds(50.0, 2.0), 1.0).unwrap();
        assert!((dt - 0.2).abs() < 1e-12, "the engine speed first: {dt}");
        let dt = top.predict_condition(&m, &speeds(5.0, 2.0), 1.0).unwrap();
        assert!((dt - 0.5).abs() < 1e-12, "the vehicle speed first: {dt}");
        // Braking: the standstill is predicted from the deceleration.
        top.update(10.0, &speeds(p.brake_engine_speed, v));
        assert_eq!(top.phase(), Phase::Brake);
        let dt = top.predict_condition(&speeds(0.0, 0.105), &speeds(0.0, -1.0), 1.0).unwrap();
        assert!((dt - 0.1).abs() < 1e-12, "{dt}");
    }

    #[test]
    fn the_hill_hold_releases_when_the_brakes_no_longer_hold_the_vehicle_back() {
        let p = ControlParams::default();
        let mut c = Controller::new(p);
        // Standing on a slope the brakes hold the vehicle against rolling back.
        let held = |t: f64| Measured { brake_torque: -4e4 + 4e4 * (t - p.start_delay).max(0.0), ..speeds(70.0, 0.0) };
        assert_eq!(c.update(0.5, &held(0.5)).brake, p.brake_level);
        let launch = c.update(p.start_delay + 0.25, &held(p.start_delay + 0.25));
        assert_eq!((launch.phase, launch.brake), (Phase::Launch, p.brake_level), "held while the clutch closes");
        // The brake torque reaches 0 at 1 s after the start delay: predicted, then released.
        let t = p.start_delay + 0.5;
        let dt = c.predict_condition(&held(t), &Measured { brake_torque: 4e4, ..Measured::default() }, 1.0).unwrap();
        assert!((dt - 0.5).abs() < 1e-12, "{dt}");
        assert_eq!(c.update(t, &held(t)).brake, p.brake_level);
        assert!(c.hill_hold());
        let released = c.update_located(t + dt, &held(t + dt - 1e-9));
        assert_eq!(released.brake, 0.0, "released at the located instant");
        assert!(!c.hill_hold());
        assert_eq!(c.update(t + 0.7, &held(0.0)).brake, 0.0, "released once, for good");
        // On the flat the brakes hold nothing: released when the launch begins.
        let mut flat = Controller::new(p);
        assert_eq!(flat.update(p.start_delay - 0.01, &speeds(70.0, 0.0)).brake, p.brake_level);
        assert_eq!(flat.update(p.start_delay, &speeds(70.0, 0.0)).brake, 0.0);
    }

    #[test]
    fn a_shift_keeps_the_clutch_closed_until_its_torque_has_reversed_and_selects_neutral_there() {
        let p = ControlParams::default();
        let mut c = Controller::new(p);
        let drive = p.start_delay + p.launch_time;
        c.update(drive, &speeds(100.0, 1.0));
        let t0 = drive + 2.0;
        let m = |t_c: f64| Measured { clutch_torque: t_c, ..speeds(p.upshift_speed, 3.0) };
        c.update(t0, &m(2000.0));
        assert_eq!((c.phase(), c.phase_start()), (Phase::ShiftOpen, t0));
        // The throttle falls from 1 to 0 over the unload time, the clutch closed.
        let mid = c.update(t0 + 0.5 * p.shift_unload_time, &m(800.0));
        assert!((mid.throttle - 0.5).abs() < 1e-12 && mid.clutch == 1.0, "{mid:?}");
        let end = t0 + p.shift_unload_time;
        assert!((c.next_event().unwrap() - end).abs() < 1e-12);
        // At 0 throttle the clutch still drives the gearbox: it stays closed; the reversal is
        // predicted from the torque's fall.
        let at_end = c.update(end, &m(300.0));
        assert_eq!((at_end.throttle, at_end.clutch, at_end.gear, c.open_start()), (0.0, 1.0, 1, None));
        let dt = c.predict_condition(&m(300.0), &Measured { clutch_torque: -3000.0, ..Measured::default() }, 1.0);
        assert!((dt.unwrap() - 0.1).abs() < 1e-12, "{dt:?}");
        let reversed = c.update_located(end + 0.1, &m(1.0));
        assert_eq!((c.open_start(), reversed.gear, reversed.clutch), (Some(end + 0.1), 0, 1.0), "neutral, unloaded");
        let opening = c.commands(end + 0.1 + 0.5 * p.shift_open_time);
        assert!((opening.clutch - 0.5).abs() < 1e-12 && opening.throttle == 0.0, "{opening:?}");
        c.update(end + 0.1 + p.shift_open_time, &m(0.0));
        assert_eq!((c.phase(), c.phase_start()), (Phase::ShiftChange, end + 0.1 + p.shift_open_time));
        // If the torque never reverses, the gear comes out and the clutch opens the unload time
        // after the throttle reached 0.
        let mut d = Controller::new(p);
        d.update(drive, &speeds(100.0, 1.0));
        d.update(t0, &m(2000.0));
        d.update(end, &m(500.0));
        assert!((d.next_event().unwrap() - (end + p.shift_unload_time)).abs() < 1e-12);
        d.update(end + p.shift_unload_time, &m(500.0));
        assert_eq!(d.open_start(), Some(end + p.shift_unload_time));
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        let p = ControlParams { brake_level: 1.5, ..ControlParams::default() };
        assert!(Controller::checked(p).unwrap_err().contains("'brake_level'"));
        let p = ControlParams { n_gears: 0.0, ..ControlParams::default() };
        assert!(Controller::checked(p).unwrap_err().contains("'n_gears'"));
        let d = ControlParams::default();
        assert_eq!(ControlParams::from_lookup(|n| d.value(n).unwrap()).unwrap(), d);
        assert!(ControlParams::from_lookup(|n| if n == "launch_time" { f64::NAN } else { d.value(n).unwrap() })
            .unwrap_err()
            .to_string()
            .contains("'launch_time'"));
        let e =
            ControlParams::from_lookup(|n| if n == "n_gears" { 2.5 } else { crate::params::spec(PARAMS, n).default })
                .unwrap_err()
                .to_string();
        assert!(e.contains("whole number"), "{e}");
    }
}
