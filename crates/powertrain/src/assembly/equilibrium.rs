//! The initial state of a vehicle standing on a slope with its brakes held: the tire
//! deflections that carry the grade, so that nothing moves at the start.
//!
//! A vehicle is built at rest with its tires undeflected, which is the equilibrium on the
//! flat only. On a slope α the grade pulls the body back with m·g·sin α, and undeflected
//! tires carry nothing: the truck would first roll back until its tires (springs of
//! C_Fκ/σκ, 2.33 MN/m together for the 6x6 truck's) carry the grade — 18.8 mm on 10 % (19.5 mm at the
//! farthest) — though its brakes hold. The slope is an input, known only when the
//! run starts, so the deflections are set then: [`Assembly::settle_initial_state`], called
//! when the first step starts at t = 0 (and by the FMU at the end of its initialization, so
//! the outputs at t = 0 show it).
//!
//! The state it sets is the one the vehicle settles into when it is let down onto the slope
//! with its wheels held: the body moves back by the same distance at every tire (the vehicle
//! is rigid and every contact patch sticks), so every tire gets the same deflection u with
//! `Σ F_i(u) = m·g·sin α`, each F_i the tire's standstill force at its load on the slope (the
//! rising branch of the Magic Formula, of slope C_Fκ/σκ at u = 0; solved by Newton's method).
//! Each wheel's brake holds its tire's torque r_e·F_i up to its capacity: a tire whose brake
//! would slip carries what the brake holds (its wheel turned until it does) and the others
//! more; when every brake is at its limit the rolling-resistance coupling of the body holds the
//! rest, up to f_r·m·g·cos α (brake 0.32 on 10 % for the truck: the brakes 37.2 kN, the rolling
//! coupling 2.8 kN). When even that is not enough (brake 0.3 on 10 %: 34.9 + 3.2 kN against
//! 40.0 kN), or the tires cannot carry the grade at all, there is no equilibrium and the tires
//! stay undeflected: the vehicle rolls, as it would. The shafts carry nothing in this state
//! (each wheel is held by its own brake), so their twists stay zero; a vehicle held through its
//! driveline only (in gear, without brakes) is left as built.
//!
//! The energy audit counts from the state at the start, so its references are taken again
//! after the deflections are set (the elastic energy they store is the state's, not work done
//! in the run); the references are part of the saved FMU state.

use super::build::{Assembly, Commands};
use crate::elements::Block;
use crate::solver::ElementId;
use crate::tire::TireElement;

/// Newton iterations for a deflection (2–4 are needed; more means no equilibrium).
const MAX_ITERATIONS: usize = 50;

/// The share of a brake's capacity a tire is given at most: a stuck brake whose holding
/// torque exceeds its capacity breaks away, so a brake at its limit is left a little margin.
const BRAKE_MARGIN: f64 = 1.0 - 1e-6;

impl Assembly {
    /// At t = 0 with the vehicle and its wheels at rest: sets every tire's deflection so that
    /// the tires carry the grade of the slope the first step starts on with the brakes the
    /// first step applies, if they hold (see the module documentation); does nothing at any
    /// other time. Returns whether it changed the state. Idempotent: called again with the
    /// same inputs it sets the same deflections; with others (a slope set between the FMU's
    /// initialization and its first step) it sets theirs.
    pub fn settle_initial_state(&mut self) -> bool {
        if self.net.time() != 0.0 {
            return false;
        }
        let Some((body, params)) = self.links.vehicle else {
            return false;
        };
        let wheels: Vec<(ElementId, ElementId, f64)> =
            self.links.wheels.iter().map(|w| (w.tire, w.brake, self.net.speed(w.body))).collect();
        if wheels.is_empty() || self.net.speed(body) != 0.0 || wheels.iter().any(|w| w.2 != 0.0) {
            return false;
        }
        let commands = self.initial_commands();
        let undeflected = wheels.iter().all(|&(tire, ..)| self.net.element_state(tire) == 0.0);
        if commands.slope == 0.0 && undeflected {
            // The flat: the state as built is the equilibrium.
            return false;
        }
        // The brakes' capacities and the tire loads the first step starts with, on a copy (the
        // first step applies the commands itself, with the events they make).
        let mut probe = self.clone();
        probe.commands = commands;
        probe.apply_signals(0.0);
        probe.update_loads();
        let grade = params.mass * params.g * crate::math::sin(commands.slope);
        let deflections = probe.deflections(&wheels, grade, params.rolling_force(commands.slope));
        for (k, &(tire, ..)) in wheels.iter().enumerate() {
            let load = match probe.net.block(tire) {
                Some(Block::Tire(t)) => t.fz,
                _ => continue,
            };
            if let Some(Block::Tire(t)) = self.net.block_mut(tire) {
                t.fz = load;
            }
            self.net.set_element_state(tire, deflections.as_ref().map_or(0.0, |u| u[k]));
        }
        self.comm.live_changed();
        self.comm.forget_energy();
        self.reset_energy_baseline();
        true
    }

    /// The commands the first step applies: the control block's at t = 0 (on a copy of it,
    /// the step takes them again), or the external ones.
    fn initial_commands(&self) -> Commands {
        match self.control.as_ref() {
            Some(c) if !self.external_control => {
                let mut c = c.clone();
                c.update(0.0, &self.measure());
                Commands::from_control(c.commands(0.0), self.external.slope)
            }
            _ => self.external,
        }
    }

    /// The tire deflections (m, in `wheels` order) at which the tires standing together carry
    /// `force` (N), each no more than its brake holds, and the rolling coupling (which holds
    /// up to `rolling`) the rest; `None` if they cannot.
    ///
    /// The tires whose brakes hold their share are deflected by one common u (the body moved
    /// by u on them); a tire whose brake would slip at that share carries what its brake
    /// holds (its wheel turned until it does) and the others more. The common u solves
    /// `Σ_i clamp(F_i(u), ±L_i) = force` by Newton's method from 0, which rises monotonically
    /// to it (the clamped standstill forces are concave for u > 0, convex for u < 0).
    fn deflections(&self, wheels: &[(ElementId, ElementId, f64)], force: f64, rolling: f64) -> Option<Vec<f64>> {
        // Each tire with the force its brake holds at its rolling radius.
        let mut tires = Vec::with_capacity(wheels.len());
        for &(tire, brake, _) in wheels {
            let (Some(Block::Tire(t)), Some(b)) = (self.net.block(tire), self.net.coupling(brake)) else {
                return None;
            };
            tires.push((t, BRAKE_MARGIN * b.static_limit / t.rolling_radius()));
        }
        let carried = |u: f64| {
            tires.iter().fold((0.0, 0.0), |(f, df), &(t, limit)| {
                let (fi, dfi) = t.standstill_force(u);
                if fi.abs() <= limit {
                    (f + fi, df + dfi)
                } else {
                    (f + limit.copysign(fi), df)
                }
            })
        };
        let tolerance = 1e-9 * force.abs().max(1.0);
        let mut u = 0.0;
        for _ in 0..MAX_ITERATIONS {
            let (f, df) = carried(u);
            if (f - force).abs() <= tolerance {
                return tires
                    .iter()
                    .map(|&(t, limit)| {
                        let fi = t.standstill_force(u).0;
                        if fi.abs() <= limit {
                            Some(u)
                        } else {
                            deflection_for(t, limit.copysign(fi))
                        }
                    })
                    .collect();
            }
            if df.is_nan() || df <= 0.0 {
                // Every brake at its limit (or every tire past the peak of its force, or
                // lifted): the rolling coupling holds the rest, if it can.
                let limits: f64 = tires.iter().map(|&(_, limit)| limit).sum();
                if (force.abs() - limits).max(0.0) > rolling {
                    return None;
                }
                let target = |limit: f64| limit.min(force.abs()).copysign(force);
                return tires.iter().map(|&(t, limit)| deflection_for(t, target(limit))).collect();
            }
            u += (force - f) / df;
        }
        None
    }
}

/// The deflection (m) at which tire `t` standing carries `force` (N), by Newton's method from
/// 0 on its rising branch; `None` past its peak.
fn deflection_for(t: &TireElement, force: f64) -> Option<f64> {
    let tolerance = 1e-9 * force.abs().max(1.0);
    let mut u = 0.0;
    for _ in 0..MAX_ITERATIONS {
        let (f, df) = t.standstill_force(u);
        if (f - force).abs() <= tolerance {
            return Some(u);
        }
        if df.is_nan() || df <= 0.0 {
            return None;
        }
        u += (force - f) / df;
    }
    None
}
