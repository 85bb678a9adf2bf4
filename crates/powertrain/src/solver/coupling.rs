//! Friction and positive couplings: clutch, brake, differential lock, gear mesh.
//!
//! A coupling acts on a port rate `v = Σ g_k·ω_k` (a clutch: ω_1 − ω_2; a brake: ω_wheel
//! against the ground; a gear mesh: ω_in/i − ω_out) and has three modes (Karnopp, article (5)):
//!
//! - *Free*: no capacity (clutch open, brake released, gear in neutral): no torque.
//! - *Slip* with sign s = sign(v): the kinetic friction torque `T = T_k·s`
//!   (for a clutch `T_k = μ_k·F_n·r·N`).
//! - *Stuck*: the torque that keeps v = 0, as long as `|T| ≤ T_s` (`T_s = μ_s·F_n·r·N`; infinite
//!   for a gear mesh). The step solves the torque balance of the whole assembly at once, so
//!   several stuck couplings in one drivetrain hold together (coupled clutches, a locked
//!   differential behind a stuck clutch). It is realised by a spring–damper anchored at the lock
//!   instant, critically damped at `ω_n = κ/h` (h the internal step): numerically rigid, with no
//!   creep at standstill because the anchor spring holds the position.
//!
//! Transitions happen at internal-step boundaries: a slip whose rate reverses (or reaches zero)
//! within a step locks with a perfectly inelastic impact of the bodies (momentum conserved, the
//! energy lost booked to this coupling); a stuck coupling whose holding torque exceeds `T_s`
//! breaks away into slip in the direction of that torque. Because `T_k ≤ T_s` there is no chatter:
//! after breakaway the slip torque is below what was needed, so the rate grows away from zero.
//! The network redoes a step within which a coupling changes mode as substeps (see
//! `Network::step`), so a transition is placed within a quarter of the step.
//!
//! Torque applied to port body k: `τ_k = −g_k·e_k·T`, with `e_k = 1` on the input side and, on
//! the output side (ports from `output_from` on), `η` when power flows from input to output and
//! `1/η` when it flows back (losses oppose the power flow in driving and in overrun).

use super::element::{ElemEval, ElemJac, ElemState, ElementPhysics, Ports};
use super::network::Method;
use serde::{Deserialize, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    Free,
    SlipForward,
    SlipBackward,
    Stuck,
}

/// ω_n·h of the anchor spring–damper of a stuck coupling in the implicit method. Large, so the
/// coupling is rigid to about 1/κ² of a load change per step (the implicit step is unconditionally
/// stable and damps the anchor mode within the step); the body matrix stays well conditioned.
pub const STUCK_STIFFNESS_IMPLICIT: f64 = 1000.0;

/// Rates below this (rad/s) count as zero for a lock-up decision.
pub const LOCK_RATE: f64 = 1e-9;

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Coupling {
    pub ports: Ports,
    /// Static capacity T_s (N·m, ≥ 0); `f64::INFINITY` for a positive (gear) coupling.
    pub static_limit: f64,
    /// Kinetic (slipping) torque T_k (N·m, 0 ≤ T_k ≤ T_s).
    pub kinetic_limit: f64,
    /// Mesh efficiency η (1 for friction couplings).
    pub efficiency: f64,
    /// Ports with index ≥ `output_from` are the output side for the efficiency.
    pub output_from: usize,
    pub mode: Mode,
    /// Stick/slip switch counters (locks, breakaways), for diagnostics and chatter tests.
    pub locks: u64,
    pub breakaways: u64,
    stiffness: f64,
    damping: f64,
    flow: f64,
}

impl Coupling {
    /// A friction coupling, open until a capacity is set.
    pub fn friction(ports: Ports) -> Coupling {
        Coupling {
            ports,
            static_limit: 0.0,
            kinetic_limit: 0.0,
            efficiency: 1.0,
            output_from: ports.n,
            mode: Mode::Free,
            locks: 0,
            breakaways: 0,
            stiffness: 0.0,
            damping: 0.0,
            flow: 1.0,
        }
    }

    /// A positive coupling (gear mesh, dog clutch) with efficiency η; engaged.
    pub fn mesh(ports: Ports, efficiency: f64, output_from: usize) -> Coupling {
        let mut c = Coupling::friction(ports);
        c.static_limit = f64::INFINITY;
        c.kinetic_limit = f64::INFINITY;
        c.efficiency = efficiency;
        c.output_from = output_from;
        c
    }

    /// Sets the capacity: static limit T_s and kinetic torque T_k (N·m). Zero opens it.
    pub fn set_capacity(&mut self, static_limit: f64, kinetic_limit: f64) {
        self.static_limit = static_limit.max(0.0);
        self.kinetic_limit = kinetic_limit.clamp(0.0, self.static_limit);
    }

    /// Engages (`true`, infinite capacity) or disengages a positive coupling.
    pub fn set_engaged(&mut self, engaged: bool) {
        let cap = if engaged { f64::INFINITY } else { 0.0 };
        self.static_limit = cap;
        self.kinetic_limit = cap;
    }

    /// Changes the port gains (a gear change). The coupling re-engages with an impact.
    pub fn set_gains(&mut self, gains: [f64; 3]) {
        if gains != self.ports.gain {
            self.ports.gain = gains;
            if self.mode == Mode::Stuck {
                self.mode = Mode::Free;
            }
        }
    }

    pub fn is_stuck(&self) -> bool {
        self.mode == Mode::Stuck
    }

    /// The torque T the coupling transmits at port rate `rate` and anchor twist `x`.
    pub fn torque(&self, rate: f64, x: f64) -> f64 {
        match self.mode {
            Mode::Free => 0.0,
            Mode::SlipForward => self.kinetic_limit,
            Mode::SlipBackward => -self.kinetic_limit,
            Mode::Stuck => self.stiffness * x + self.damping * rate,
        }
    }

    /// The torque a stuck coupling holds at port rate `rate` and anchor twist `x`.
    pub(crate) fn holding_torque(&self, rate: f64, x: f64) -> f64 {
        self.stiffness * x + self.damping * rate
    }

    /// The factor of the output side for the power-flow direction (η or 1/η; 1 without losses).
    pub(crate) fn flow(&self) -> f64 {
        self.flow
    }

    fn side_factor(&self, k: usize) -> f64 {
        if k >= self.output_from {
            self.flow
        } else {
            1.0
        }
    }

    /// The torque the coupling applies to port `k` when it transmits `t`.
    #[inline]
    fn on_port(&self, k: usize, t: f64) -> f64 {
        -self.ports.gain[k] * self.side_factor(k) * t
    }

    /// The torque the coupling applies to port `k` at body speeds `w` and anchor twist `x`: what
    /// its evaluation gives there, without the other ports.
    pub fn port_torque(&self, w: &[f64], x: f64, k: usize) -> f64 {
        self.on_port(k, self.torque(self.ports.rate(w), x))
    }

    /// Mode decision at the start of a step. Returns true when the coupling locks now (the
    /// caller applies the lock impact and resets the anchor). A coupling that stays stuck while
    /// the step changes (and with it the anchor stiffness ∝ 1/h²) keeps the torque it holds:
    /// its anchor twist `x` is scaled by old/new stiffness.
    pub(crate) fn update_mode_at_step_start(
        &mut self,
        w: &[f64],
        rate: f64,
        x_state: &mut f64,
        inv_inertia: &[f64],
        h: f64,
        method: Method,
    ) -> bool {
        let x = *x_state;
        let old_stiffness = self.stiffness;
        let inv = self.ports.inverse_inertia(inv_inertia);
        let j_eff = if inv > 0.0 { 1.0 / inv } else { 0.0 };
        let kappa = match method {
            Method::Implicit { .. } => STUCK_STIFFNESS_IMPLICIT,
            Method::Rk4 => 1.0,
        };
        let wn = kappa / h;
        let mut locked_now = false;
        if self.static_limit <= 0.0 {
            self.mode = Mode::Free;
        } else {
            match self.mode {
                Mode::Free => {
                    if rate.abs() <= LOCK_RATE || self.static_limit.is_infinite() {
                        locked_now = true;
                    } else {
                        self.mode = if rate > 0.0 { Mode::SlipForward } else { Mode::SlipBackward };
                    }
                }
                Mode::SlipForward | Mode::SlipBackward => {
                    let s = if self.mode == Mode::SlipForward { 1.0 } else { -1.0 };
                    if self.static_limit.is_infinite() || s * rate <= LOCK_RATE {
                        locked_now = true;
                    }
                }
                Mode::Stuck => {
                    let t = self.stiffness * x + self.damping * rate;
                    if t.abs() > self.static_limit {
                        self.mode = if t > 0.0 { Mode::SlipForward } else { Mode::SlipBackward };
                        self.breakaways += 1;
                    }
                }
            }
        }
        if locked_now {
            self.mode = Mode::Stuck;
            self.locks += 1;
        }
        self.stiffness = wn * wn * j_eff;
        self.damping = 2.0 * wn * j_eff;
        if self.mode == Mode::Stuck
            && !locked_now
            && old_stiffness > 0.0
            && self.stiffness > 0.0
            && self.stiffness != old_stiffness
        {
            *x_state = x * (old_stiffness / self.stiffness);
        }
        let x = *x_state;
        // Power-flow direction for the efficiency, from the torque the coupling carries now:
        // the input side gives power when T·Σ_{k<out} g_k·ω_k > 0 (driving).
        self.flow = 1.0;
        if self.efficiency < 1.0 && self.mode == Mode::Stuck && !locked_now {
            let input_rate: f64 =
                (0..self.output_from.min(self.ports.n)).map(|k| self.ports.gain[k] * w[self.ports.body[k]]).sum();
            let t = self.torque(rate, x);
            self.flow = if t * input_rate >= 0.0 { self.efficiency } else { 1.0 / self.efficiency };
        }
        locked_now
    }

    /// Lock check at the end of a step: a slip whose rate reversed locks.
    pub(crate) fn check_lock_at_step_end(&mut self, rate: f64) -> bool {
        let s = match self.mode {
            Mode::SlipForward => 1.0,
            Mode::SlipBackward => -1.0,
            _ => return false,
        };
        if s * rate <= 0.0 && self.static_limit > 0.0 {
            self.mode = Mode::Stuck;
            self.locks += 1;
            return true;
        }
        false
    }
}

/// The torque T a friction coupling carries at a communication point, in the coupling's own
/// sign (body k receives −g_k·T), for its current `mode`, port `rate`, static and kinetic
/// capacities `t_s`, `t_k` at the current inputs, and `hold`: the torque that keeps the rate at
/// zero, from the torque balance of the bodies at the current inputs. (A block FMU reports it
/// between steps, before the network has seen the new inputs.)
///
/// It follows the mode decision `Coupling::update_mode_at_step_start` makes at the start of
/// the next step: no capacity → 0; a coupling free or slipping whose rate is (or has reached)
/// zero → stuck; stuck → `hold` while |hold| ≤ t_s, else it breaks away and slips with t_k in
/// the direction of `hold`; slipping → t_k·sign(slip).
pub fn friction_torque(mode: Mode, rate: f64, t_s: f64, t_k: f64, hold: f64) -> f64 {
    if t_s <= 0.0 {
        return 0.0;
    }
    let stuck = |hold: f64| if hold.abs() <= t_s { hold } else { t_k * hold.signum() };
    match mode {
        Mode::Free => {
            if rate.abs() <= LOCK_RATE {
                stuck(hold)
            } else {
                t_k * rate.signum()
            }
        }
        Mode::SlipForward => {
            if rate <= LOCK_RATE {
                stuck(hold)
            } else {
                t_k
            }
        }
        Mode::SlipBackward => {
            if -rate <= LOCK_RATE {
                stuck(hold)
            } else {
                -t_k
            }
        }
        Mode::Stuck => stuck(hold),
    }
}

impl ElementPhysics for Coupling {
    #[inline]
    fn ports(&self) -> &Ports {
        &self.ports
    }
    #[inline]
    fn has_state(&self) -> bool {
        true
    }
    #[inline]
    fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        let v = self.ports.rate(s.w);
        let t = self.torque(v, s.x);
        for k in 0..self.ports.n {
            out.torque[k] = self.on_port(k, t);
        }
        out.dx = if self.mode == Mode::Stuck { v } else { 0.0 };
    }
    #[inline]
    fn jacobian(&self, _s: &ElemState, jac: &mut ElemJac) {
        if self.mode != Mode::Stuck {
            return;
        }
        let p = &self.ports;
        for k in 0..p.n {
            let gk = p.gain[k] * self.side_factor(k);
            for l in 0..p.n {
                jac.ww[k][l] = -gk * self.damping * p.gain[l];
            }
            jac.wx[k] = -gk * self.stiffness;
            jac.xw[k] = p.gain[k];
        }
    }
    fn stored_energy(&self, x: f64) -> f64 {
        if self.mode == Mode::Stuck {
            0.5 * self.stiffness * x * x
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn friction_torque_follows_the_karnopp_modes() {
        // Open: nothing.
        assert_eq!(friction_torque(Mode::Stuck, 0.0, 0.0, 0.0, 5.0), 0.0);
        // Stuck below the static limit: the holding torque; above: kinetic in its direction.
        assert_eq!(friction_torque(Mode::Stuck, 0.0, 10.0, 8.0, 5.0), 5.0);
        assert_eq!(friction_torque(Mode::Stuck, 0.0, 10.0, 8.0, -15.0), -8.0);
        // Slipping: kinetic torque with the sign of the slip.
        assert_eq!(friction_torque(Mode::SlipForward, 3.0, 10.0, 8.0, 1.0), 8.0);
        assert_eq!(friction_torque(Mode::SlipBackward, -3.0, 10.0, 8.0, 1.0), -8.0);
        assert_eq!(friction_torque(Mode::Free, -3.0, 10.0, 8.0, 1.0), -8.0);
        // A free coupling at zero rate that gets capacity locks.
        assert_eq!(friction_torque(Mode::Free, 0.0, 10.0, 8.0, 2.0), 2.0);
    }
}
