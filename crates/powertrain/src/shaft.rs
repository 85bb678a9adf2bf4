//! Shaft block (paper §2.1, eq. 1): torsional stiffness and internal damping between two ends.
//!
//! Equation (paper eq. 1): see [`EQUATIONS`]. c torsional stiffness (N·m/rad), k internal
//! damping (N·m·s/rad), φ_i initial twist (rad). Sign convention: T is the torque the shaft
//! transmits from end 1 to end 2: it loads end 1 (acts as −T on it) and drives end 2 (+T). A
//! compliance block: it takes the angles and speeds of both ends and gives the torque, so
//! Inertia–Shaft–Inertia chains have no algebraic loop. In an assembly the shaft is a
//! [`crate::solver::Spring`] whose own state is the twist `φ_i + φ_1 − φ_2`.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "T = c·(φ_i + φ_1 − φ_2) + k·(ω_1 − ω_2)";

use crate::assembly::kinds::{end, real, BlockRuntime, Category, KindSpec};
use crate::assembly::Assembly;
use crate::params::{ParamSpec, Relations, SignalSpec};
use crate::solver::{ElementId, Ports};

crate::params! {
    pub const PARAMS;
    /// A shaft with checked parameters.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Shaft {
        c: "N.m/rad", default 1.0e4, range [0.0, 1.0e10], "Torsional stiffness";
        k: "N.m.s/rad", default 10.0, range [0.0, 1.0e8], "Internal (viscous) damping";
        phi_i: "rad" (display "deg"), default 0.0, range [-1.0e3, 1.0e3],
            "Initial twist: the twist at which the shaft carries no torque is -phi_i";
    }
}

impl Relations for Shaft {}

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "phi_1", unit: "rad", display_unit: Some("deg"), description: "Angle of end 1" },
    SignalSpec { name: "w_1", unit: "rad/s", display_unit: Some("rpm"), description: "Speed of end 1" },
    SignalSpec { name: "phi_2", unit: "rad", display_unit: Some("deg"), description: "Angle of end 2" },
    SignalSpec { name: "w_2", unit: "rad/s", display_unit: Some("rpm"), description: "Speed of end 2" },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec {
        name: "T",
        unit: "N.m",
        display_unit: None,
        description: "Shaft torque, eq. 1, held over the next communication step: loads end 1, drives end 2",
    },
    SignalSpec {
        name: "E_loss",
        unit: "J",
        display_unit: Some("kJ"),
        description: "Energy the damping k has dissipated: the work of the damping part k·Δω of each torque held \
                      over a step against the twist over that step, up to the last input point",
    },
];

impl Shaft {
    pub fn new(c: f64, k: f64, phi_i: f64) -> Result<Shaft, String> {
        let shaft = Shaft { c, k, phi_i };
        shaft.validate()?;
        Ok(shaft)
    }

    /// The twist φ_i + φ_1 − φ_2.
    #[inline]
    pub fn twist(&self, phi_1: f64, phi_2: f64) -> f64 {
        self.phi_i + phi_1 - phi_2
    }

    /// Eq. 1.
    #[inline]
    pub fn torque(&self, phi_1: f64, w_1: f64, phi_2: f64, w_2: f64) -> f64 {
        self.c * (self.phi_i + phi_1 - phi_2) + self.k * (w_1 - w_2)
    }
}

/// The shaft FMU's own parameter, beside [`PARAMS`]: the step its start torque is held over
/// (see [`StepCoupling`]). Not a parameter of the shaft in a description, where the assembly
/// solves the shaft with its masses.
pub const COUPLING_PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "h_start",
        unit: "s",
        display_unit: Some("ms"),
        default: 1e-3,
        min: 0.0,
        max: 1e3,
        integer: false,
        description: "Length of the first communication step: the torque at the start is held over it, so it is \
                  eq. 1 at the middle of that step with the ends turning at their start speeds (0: eq. 1 at the \
                  start instant); a first step of another length is made up for in the next torque",
    },
    ParamSpec {
        name: "k_hf",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 0.0,
        min: 0.0,
        max: 1e6,
        integer: false,
        description: "Damping of the coupling's own modes: the torque adds k_hf·(Δω_n − Δω_(n−1)), which a steady \
                      motion does not feel and the coupling's 2.6-step mode does (0 between mass blocks; fmu-build \
                      sets it for a shaft cut next to a sub-assembly that solves shafts inside, docs/design.md)",
    },
];

/// The shaft between two mass blocks of a co-simulation (the Shaft FMU): the torque it gives at
/// a communication point is the one the masses hold over the next communication step, so it is
/// eq. 1 at the twist predicted for the middle of that step, by a time-symmetric recursion that
/// does not pump energy into the coupled masses (docs/design.md, "Co-simulation of block FMUs").
///
/// With θ = φ_i + φ_1 − φ_2 and Δω = ω_1 − ω_2 the inputs at point n and h the step, the
/// torque at point n+1 is `T = c·y_{n+1} + k·Δω_n` with
///
/// ```text
/// y_{n+1} = ¼·y_{n−1} − y_{n−3} + ⅞·(θ_n + θ_{n−1}) + 4·h·(Δω_n − Δω_{n−1})
/// ```
///
/// For ends turning at constant speeds y is exactly the twist at the middle of the step; for
/// ends at rest it is θ, and T is eq. 1. Both ends receive the same T over a step, so angular
/// momentum is exact. For masses that integrate the held torques exactly (every mass block
/// FMU does) the coupled undamped two-mass system has a characteristic polynomial whose roots
/// come in pairs z, 1/z: they lie on the unit circle while `h²·c/J ≤ 0.638` (J the reduced
/// inertia J_1·J_2/(J_1 + J_2)): no drift of the energy. With damping the condition is
/// `h·k/J + 2.15·h²·c/J < 1`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepCoupling {
    /// The torque the masses hold over the first step, until it is taken.
    start: f64,
    /// Whether the first step has been taken (the history below is set).
    started: bool,
    /// y_n, y_{n−1}, y_{n−2}, y_{n−3}.
    y: [f64; 4],
    /// θ_n and Δω_n of the last step (the inputs it held).
    theta: f64,
    dw: f64,
    /// The damping parts k·Δω of the torques held over the step ending at the last input point
    /// and over the one after it.
    damping: [f64; 2],
    /// The damping's work since the start (J): Σ damping·(θ_(n+1) − θ_n) over the steps whose
    /// ends have been inputs.
    loss: f64,
    /// The damping of the coupling's own modes, k_hf (N·m·s/rad).
    k_hf: f64,
}

impl StepCoupling {
    /// A coupling at the start, its torque being the one held over the first step: eq. 1 at
    /// the middle of a step of `h_start` with the speed difference `dw` (`theta` the twist
    /// φ_i + φ_1 − φ_2 at the start).
    pub fn new(shaft: &Shaft, h_start: f64, theta: f64, dw: f64) -> StepCoupling {
        let start = shaft.c * (theta + 0.5 * h_start * dw) + shaft.k * dw;
        StepCoupling {
            start,
            started: false,
            y: [0.0; 4],
            theta,
            dw,
            damping: [shaft.k * dw, 0.0],
            loss: 0.0,
            k_hf: 0.0,
        }
    }

    /// The coupling with its own modes damped by `k_hf` (N·m·s/rad): the torque adds
    /// k_hf·(Δω_n − Δω_(n−1)). A steady motion (ends at rest or turning at constant speeds) does
    /// not feel it; a mode of angular frequency ω feels about k_hf·(1 − cos ω·h), so the
    /// coupling's 2.6-step mode (ω·h = 2.42) 100 times more than a 775 rad/s mode at h = 0.25 ms.
    /// Its work is booked with the damping's ([`Self::damping_loss`]).
    pub fn with_high_frequency_damping(mut self, k_hf: f64) -> StepCoupling {
        self.k_hf = k_hf;
        self
    }

    /// The energy the damping has dissipated since the start (J).
    pub fn damping_loss(&self) -> f64 {
        self.loss
    }

    /// Whether no step has been taken: the torque still follows the inputs (see [`Self::new`]).
    pub fn at_start(&self) -> bool {
        !self.started
    }

    /// The torque held over the first step (before it is taken).
    pub fn start_torque(&self) -> f64 {
        self.start
    }

    /// The torque held over the step after the one from the inputs `theta`, `dw` of length `h`,
    /// and the coupling advanced past that step. Errors (a non-finite torque) leave it as it
    /// was.
    pub fn step(&mut self, shaft: &Shaft, theta: f64, dw: f64, h: f64) -> Result<f64, String> {
        let mut next = *self;
        let mut made_up = 0.0;
        // The damping of the coupling's own modes, from the change of the speed difference
        // since the last point (none before the first step).
        let high = if next.started && next.k_hf != 0.0 { next.k_hf * (dw - next.dw) } else { 0.0 };
        if next.started {
            // The step that ended at these inputs held the torque whose damping part is
            // damping[0]; the torque computed now is held over the step after the next one.
            next.loss += next.damping[0] * (theta - next.theta);
            next.damping = [next.damping[1], shaft.k * dw + high];
        } else {
            // The first step holds the start torque (its damping part from the start inputs);
            // the torque computed now is held over the second.
            next.damping = [next.damping[0], shaft.k * dw];
        }
        if !next.started {
            // The past as steady turning at the speeds of the start: y_{−j} the twist at the
            // middle of step −j, θ_{−1} one step back. The masses held the start torque over
            // the first step; the impulse it lacks against eq. 1 at the middle of this step is
            // added to the next torque.
            let middle = theta + 0.5 * h * dw;
            next.y = [middle, middle - h * dw, middle - 2.0 * h * dw, middle - 3.0 * h * dw];
            next.theta = theta - h * dw;
            next.dw = dw;
            made_up = shaft.c * middle + shaft.k * dw - next.start;
            next.started = true;
        }
        let [y0, y1, y2, y3] = next.y;
        let y = 0.25 * y1 - y3 + 0.875 * (theta + next.theta) + 4.0 * h * (dw - next.dw);
        next.y = [y, y0, y1, y2];
        next.theta = theta;
        next.dw = dw;
        let mut torque = shaft.c * y + shaft.k * dw + made_up;
        if high != 0.0 {
            torque += high;
        }
        if !torque.is_finite() {
            return Err(format!(
                "the shaft torque after a step of {} s is not finite (twist {}, speed difference {})",
                crate::params::readable(h),
                crate::params::readable(theta),
                crate::params::readable(dw)
            ));
        }
        *self = next;
        Ok(torque)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_is_equation_1_exactly() {
        let s = Shaft::new(2500.0, 12.5, 0.01).unwrap();
        for &(p1, w1, p2, w2) in &[(0.0, 0.0, 0.0, 0.0), (0.3, 10.0, 0.1, 9.0), (-2.0, -5.0, 1.0, 3.0)] {
            let expected = 2500.0 * (0.01 + p1 - p2) + 12.5 * (w1 - w2);
            assert_eq!(s.torque(p1, w1, p2, w2), expected);
        }
    }

    #[test]
    fn rejects_out_of_range_parameters_by_name() {
        let e = Shaft::new(-1.0, 1.0, 0.0).unwrap_err();
        assert!(e.contains("'c'") && e.contains("-1") && e.contains("[0, 10000000000]"), "{e}");
        assert!(Shaft::new(1.0, f64::NAN, 0.0).unwrap_err().contains("'k'"));
    }
}

/// The shaft as a block of a description: a [`crate::solver::Spring`] between the bodies its
/// two ends meet.
pub fn kind() -> KindSpec {
    KindSpec {
        name: "shaft",
        description: "Torsional shaft (eq. 1)",
        params: PARAMS.to_vec(),
        strings: &[],
        ports: const { &[end("a", 0), end("b", 1)] },
        signals: &[],
        inertias: &[],
        outputs: |n, _| {
            vec![real(n, "T", "N.m", None, "Shaft torque (eq. 1)"), real(n, "twist", "rad", Some("deg"), "Twist")]
        },
        place: |p| {
            let (Ok(a), Ok(b)) = (p.end(0, ""), p.end(1, "")) else {
                return Err(p.error_at_block("both shaft ends must meet a mass flange"));
            };
            if a == b {
                return Err(p.error_at_block("both ends are on one rigid body"));
            }
            let spring =
                p.builder.spring(p.name, Ports::two(a, 1.0, b, -1.0), p.value("c"), p.value("k"), p.value("phi_i"));
            p.tag(spring, Category::Shaft);
            Ok(Box::new(PlacedShaft { spring }))
        },
    }
}

#[derive(Clone, Debug)]
struct PlacedShaft {
    spring: ElementId,
}

impl BlockRuntime for PlacedShaft {
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        let net = a.network();
        put(-net.element_eval(self.spring).torque[0]);
        put(net.element_state(self.spring));
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}
