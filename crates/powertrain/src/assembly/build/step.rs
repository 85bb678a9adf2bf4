//! One internal step: the signals and loads applied, the step cut into pieces at the control
//! block's scheduled changes and located conditions, and the blocks' events.

use super::super::signal::Source;
use super::{Assembly, Commands};
use crate::control::Measured;
use crate::elements::Block;
use crate::error::Error;

/// Pieces a step may be cut into at most (scheduled changes of the control block's commands
/// and the iterations locating its conditions).
const MAX_PIECES: usize = 8;

/// A predicted crossing of a control condition closer than this fraction of the step counts as
/// reached (see [`Assembly::step`]).
pub const LOCATE_TOLERANCE: f64 = 0.01;

/// Something that happened in a block (an engine stalled), for the event log.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Event {
    pub time: f64,
    /// The block's index in the description (`Interface` order).
    pub block: usize,
    pub what: &'static str,
    /// A value that goes with it (the gear engaged), NaN for none.
    pub value: f64,
    /// Abuse the importer must hear of (fmi2Warning).
    pub warning: bool,
}

/// The events of the steps since they were last taken: kept without allocating in a step, up
/// to [`MAX_EVENTS`] (the rest are counted).
#[derive(Clone, Debug, Default)]
pub struct Events {
    list: Vec<Event>,
    dropped: usize,
}

/// The most events kept between two [`Assembly::take_events`].
pub const MAX_EVENTS: usize = 64;

impl Events {
    /// An empty log with room for [`MAX_EVENTS`], so that a step never allocates for it.
    pub(super) fn new() -> Events {
        Events { list: Vec::with_capacity(MAX_EVENTS), dropped: 0 }
    }

    fn push(&mut self, e: Event) {
        if self.list.len() < MAX_EVENTS {
            self.list.push(e);
        } else {
            self.dropped += 1;
        }
    }
}

impl Assembly {
    /// Calls `f(event, block name)` for every event up to time `until` (the communication
    /// time: the solver may have run ahead of it, comm.rs) and forgets them; returns how many
    /// did not fit in the log ([`MAX_EVENTS`]) since the last call.
    pub fn take_events(&mut self, until: f64, mut f: impl FnMut(&Event, &str)) -> usize {
        let names = &self.block_names;
        self.events.list.retain(|e| {
            let due = e.time <= until;
            if due {
                f(e, &names[e.block]);
            }
            !due
        });
        std::mem::take(&mut self.events.dropped)
    }

    /// Forgets the events after the network's present time (a step computed ahead was dropped).
    pub(in crate::assembly) fn forget_events_ahead(&mut self) {
        let t = self.net.time();
        self.events.list.retain(|e| e.time <= t);
    }

    pub(in crate::assembly) fn apply_signals(&mut self, t: f64) {
        let Assembly { net, blocks, signals, inputs, commands, .. } = self;
        for s in signals.iter() {
            let input = s.input.map(|i| inputs[i]).unwrap_or(0.0);
            let value = s.source.value(t, commands.get(s.def.command), input);
            blocks[s.block].set_signal(s.signal, value, net, commands);
        }
    }

    /// Sets every tire's load from the vehicle's axle loads (at the acceleration of the step
    /// before), shared equally between the wheels of an axle.
    pub(in crate::assembly) fn update_loads(&mut self) {
        let Some((_, params)) = &self.links.vehicle else { return };
        let loads = params.axle_loads(self.acceleration, self.commands.slope);
        let per_axle = self.wheels_per_axle;
        for w in &self.links.wheels {
            if let Some(Block::Tire(t)) = self.net.block_mut(w.tire) {
                t.fz = (loads[w.axle] / per_axle[w.axle].max(1) as f64).max(0.0);
            }
        }
    }

    /// The sum of the loads the tires on `axle` used in the last step, if it has wheels.
    pub fn tire_loads_used(&self, axle: usize) -> Option<f64> {
        if self.wheels_per_axle.get(axle).copied().unwrap_or(0) == 0 {
            return None;
        }
        let used = self
            .links
            .wheels
            .iter()
            .filter(|w| w.axle == axle)
            .filter_map(|w| match self.net.block(w.tire) {
                Some(Block::Tire(t)) => Some(t.fz),
                _ => None,
            })
            .sum();
        Some(used)
    }

    /// The vehicle's acceleration over the last step (m/s²).
    pub fn acceleration(&self) -> f64 {
        self.acceleration
    }

    /// Advances by one internal step.
    ///
    /// The control block's decisions are not left to the step boundaries: when it schedules a
    /// change of its commands inside the step (the end of a clutch ramp, the next stage of a
    /// shift), or when the condition that ends its phase (an upshift speed, the start of the
    /// braking, the standstill) is predicted to be met inside the step, the step ends at that
    /// instant and the rest follows as another piece. A predicted condition is located by the
    /// secant through the speeds' rates of the last piece; once the next crossing is closer
    /// than [`LOCATE_TOLERANCE`] of the step, the decision is taken there
    /// ([`Controller::update_located`](crate::control::Controller::update_located)). So the shift instants do not move with the step size
    /// (by up to one step otherwise).
    pub fn step(&mut self) -> Result<(), Error> {
        self.comm.live_changed();
        let h = self.net.step_size();
        let t_end = self.net.time() + h;
        let min_piece = 1e-6 * h;
        let mut result = Ok(());
        for _ in 0..MAX_PIECES {
            let t = self.net.time();
            let rest = t_end - t;
            if rest <= min_piece {
                break;
            }
            let phase = self.control_phase();
            let mut piece = self.update_commands(t, rest, h);
            self.phase_event(t, phase);
            piece = self.signal_break(t, piece, min_piece);
            let piece = if rest - piece <= min_piece { rest } else { piece };
            self.net.set_step_size(piece);
            result = self.step_piece(t);
            if result.is_err() {
                break;
            }
        }
        // A step cut into more than MAX_PIECES pieces (not seen: each cut is a distinct event or a
        // secant iteration) ends with one more piece, so that the step always reaches its end.
        if result.is_ok() && t_end - self.net.time() > min_piece {
            let t = self.net.time();
            self.net.set_step_size(t_end - t);
            self.commands_at(t, false);
            result = self.step_piece(t);
        }
        self.net.set_step_size(h);
        result
    }

    /// An event if the control block's phase changed at `t` from `before`.
    fn phase_event(&mut self, t: f64, before: i32) {
        let now = self.control_phase();
        if now != before {
            if let Some(block) = self.links.control_block {
                self.events.push(Event { time: t, block, what: "phase", value: now as f64, warning: false });
            }
        }
    }

    /// Updates the commands at `t` and gives the length of the next piece, no longer than
    /// `rest`: up to the control block's next scheduled change or its predicted condition.
    fn update_commands(&mut self, t: f64, rest: f64, h: f64) -> f64 {
        let active = !self.external_control && self.control.is_some();
        if !active {
            self.commands = self.external;
            return rest;
        }
        // What the control block measures: the state does not change until the next piece.
        let m = self.measure();
        self.commands_from(t, false, &m);
        let mut piece = self.to_scheduled_change(t, rest, h);
        let control = self.control.as_ref().expect("active control");
        match control.predict_condition(&m, &self.rates, piece) {
            Some(dt) if dt <= LOCATE_TOLERANCE * h => {
                // The condition is met now (within the location's tolerance).
                self.commands_from(t, true, &m);
                piece = self.to_scheduled_change(t, rest, h);
            }
            Some(dt) if dt < piece => piece = dt,
            _ => {}
        }
        piece
    }

    /// `rest`, or the time from `t` to the control block's next scheduled change if that comes
    /// first.
    fn to_scheduled_change(&self, t: f64, rest: f64, h: f64) -> f64 {
        match self.control.as_ref().and_then(|c| c.next_event()) {
            Some(te) if te > t + 1e-6 * h && te < t + rest => te - t,
            _ => rest,
        }
    }

    /// Sets the commands for the time from `t` on: the control block's (updated to `t`, with
    /// its condition taken as met when `located`) or the external ones.
    fn commands_at(&mut self, t: f64, located: bool) {
        let m = self.measure();
        self.commands_from(t, located, &m);
    }

    /// [`Self::commands_at`] with what the control block measures now, `m`.
    fn commands_from(&mut self, t: f64, located: bool, m: &Measured) {
        self.commands = match self.control.as_mut() {
            Some(control) if !self.external_control => {
                let c = if located { control.update_located(t, m) } else { control.update(t, m) };
                Commands::from_control(c, self.external.slope)
            }
            _ => self.external,
        };
    }

    /// The piece from `t` shortened to end at the first switching time of a step signal inside
    /// it, if any.
    fn signal_break(&self, t: f64, piece: f64, min_piece: f64) -> f64 {
        self.signals.iter().fold(piece, |p, s| match s.source {
            Source::Step { time, .. } if time > t + min_piece && time < t + p => time - t,
            _ => p,
        })
    }

    /// One network step of the current step size from `t`. The commands and signals are held
    /// over the step at their values at its midpoint: the mean of a ramp (the clutch and brake
    /// ramps of the control block) over the step, so that the torque it transmits over the step
    /// is exact and a ramp does not lag by half a step; a piece never straddles a scheduled
    /// change or a step signal's switching time.
    fn step_piece(&mut self, t: f64) -> Result<(), Error> {
        // The watched states before the commands of the piece are applied (a gear selected now
        // is an event of this piece).
        for (w, b) in self.watched.iter_mut().zip(&self.blocks) {
            *w = b.watch(&self.net);
        }
        let mid = t + 0.5 * self.net.step_size();
        if let Some(control) = self.control.as_ref().filter(|_| !self.external_control) {
            self.commands = Commands::from_control(control.commands(mid), self.external.slope);
        }
        self.apply_signals(mid);
        self.update_loads();
        let v0 = self.vehicle_speed();
        let torques0 = self.control.as_ref().map(|_| (self.clutch_torque(), self.brake_torque()));
        self.net.step()?;
        let Assembly { net, blocks, events, watched, .. } = self;
        for (block, (b, before)) in blocks.iter_mut().zip(watched.iter()).enumerate() {
            b.after_step(net);
            let after = b.watch(net);
            if after != *before {
                if let Some(c) = b.change(*before, after) {
                    events.push(Event { time: net.time(), block, what: c.what, value: c.value, warning: c.warning });
                }
            }
            b.check(net).map_err(|why| Error::Step { time: t, why })?;
        }
        let h = self.net.step_size();
        self.acceleration = (self.vehicle_speed() - v0) / h;
        let (clutch0, brake0) = torques0.unwrap_or_default();
        self.rates = Measured {
            engine_speed: self.links.engine_body.map_or(0.0, |b| self.net.step_rate(b)),
            vehicle_speed: self.links.vehicle.as_ref().map_or(0.0, |(b, _)| self.net.step_rate(*b)),
            clutch_slip: 0.0,
            clutch_torque: torques0.map_or(0.0, |_| (self.clutch_torque() - clutch0) / h),
            brake_torque: torques0.map_or(0.0, |_| (self.brake_torque() - brake0) / h),
        };
        Ok(())
    }

    /// What the control block measures now: the engine and vehicle speeds, the first clutch's
    /// slip and torque, and the sum of the wheels' brake torques.
    pub fn measure(&self) -> Measured {
        let slip = match &self.links.clutch {
            Some(c) => self.net.speed(c.side_1) - self.net.speed(c.side_2),
            None => 0.0,
        };
        Measured {
            engine_speed: self.engine_speed(),
            vehicle_speed: self.vehicle_speed(),
            clutch_slip: slip,
            clutch_torque: self.clutch_torque(),
            brake_torque: self.brake_torque(),
        }
    }

    /// The torque the first clutch transmits to its driven side now (N·m).
    fn clutch_torque(&self) -> f64 {
        match &self.links.clutch {
            Some(c) => -self.net.port_torque(c.coupling, 0),
            None => 0.0,
        }
    }

    /// The sum of the wheels' brake torques now, positive against forward rotation (N·m).
    pub fn brake_torque(&self) -> f64 {
        self.links.wheels.iter().map(|w| -self.net.port_torque(w.brake, 0)).sum()
    }
}
