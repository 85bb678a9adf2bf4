//! Standalone co-simulation FMUs of the powertrain blocks (blocks.md), one file per block.
//!
//! Every FMU follows the co-simulation face of blocks.md: *mass* blocks (engine, clutch halves,
//! gearbox shafts, differential, wheel, vehicle body) take torques (forces) as inputs and give
//! speeds and angles (positions) as outputs. A block that integrates is a small
//! [`powertrain::Network`] solved by the extrapolated linearly implicit Euler method of order 2;
//! a communication step is cut into equal internal steps no longer than `internal_step`, the
//! inputs are held over it. State outputs (speeds, angles, modes) have no direct feedthrough;
//! algebraic outputs (a friction torque at the current inputs, an acceleration) depend on the
//! inputs they are computed from, and their `depends_on` says which.
//!
//! Shared here: value-reference lookup by parameter spec, substepping a network, and the
//! torque a Karnopp friction coupling carries at a communication point.

pub mod brake;
pub mod clutch;
pub mod control;
pub mod differential;
pub mod dynamometer;
pub mod engine;
pub mod gearbox;
pub mod longitudinal;
pub mod piston;
pub mod tire;

use fmi2::{ModelInfo, Values};
use powertrain::params::{checked_substeps, ParamSpec};
use powertrain::solver::coupling::{Mode, LOCK_RATE};
use powertrain::{Method, Network};

/// The solver every block FMU uses (as the Inertia FMU does).
pub(crate) const METHOD: Method = Method::Implicit { order: 2 };

/// How the solver is described in every block's documentation.
pub(crate) const SOLVER_NOTE: &str = "Inputs are held over a communication step, which is cut into equal \
     internal steps no longer than <code>internal_step</code> and integrated by extrapolated \
     linearly implicit Euler steps (order 2); friction couplings switch between slip and stick \
     (Karnopp) at internal-step boundaries.";

/// Value references of the variables named by `specs`, in the same order.
pub(crate) fn spec_vrs(info: &ModelInfo, specs: &[ParamSpec]) -> Result<Vec<u32>, String> {
    specs.iter().map(|s| info.vr(s.name)).collect()
}

/// The Real values at `vrs`.
pub(crate) fn reals(v: &Values, vrs: &[u32]) -> Vec<f64> {
    vrs.iter().map(|&r| v.real(r)).collect()
}

/// Advances `net` by a communication step `h` in equal substeps no longer than `internal_step`.
pub(crate) fn advance(net: &mut Network, h: f64, internal_step: f64) -> Result<(), String> {
    let n = checked_substeps(h, internal_step)?;
    net.set_step_size(h / n as f64);
    // A failed step leaves the network as before it (the Model::do_step contract).
    net.steps_or_undo(n)
}

/// The torque T a Karnopp friction coupling (solver/coupling.rs) carries at a communication point,
/// in the coupling's own sign (body k receives −g_k·T), for its current `mode`, port `rate`,
/// static and kinetic capacities `t_s`, `t_k` at the current inputs, and `hold`: the torque that
/// keeps the rate at zero, from the torque balance of the bodies at the current inputs.
///
/// It follows the mode decision the solver makes at the start of the next step: no capacity →
/// 0; a coupling free or slipping whose rate is (or has reached) zero → stuck; stuck → `hold`
/// while |hold| ≤ t_s, else it breaks away and slips with t_k in the direction of `hold`;
/// slipping → t_k·sign(slip).
pub(crate) fn friction_torque(mode: Mode, rate: f64, t_s: f64, t_k: f64, hold: f64) -> f64 {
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
