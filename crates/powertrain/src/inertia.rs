//! Inertia block (paper §2.2, eq. 2): a rigid rotating mass.
//!
//! Equations (paper eq. 2): see [`EQUATIONS`]. J moment of inertia (kg·m²); T_1 the torque
//! driving it at its input flange, T_2 the load torque at its output flange (N·m). A mass block:
//! it takes torques and gives ω and φ.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
J·dω/dt = T_1 − T_2
dφ/dt = ω
dw = (T_1 − T_2)/J";

use crate::assembly::kinds::{mass, real, BlockRuntime, KindSpec, PortKind, PortSpec};
use crate::assembly::Assembly;
use crate::elements::{Block, Network, NetworkBuilder};
use crate::params::{spec, ParamSpec, SignalSpec, PHI_START, SOLVER_PARAMS, W_START};
use crate::solver::{BodyId, ElementId, Method, Ports};
use crate::standalone::{Face, Input, Output, Params, Standalone, METHOD};

pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "J",
        unit: "kg.m2",
        display_unit: None,
        default: 1.0,
        min: 1e-9,
        max: 1e6,
        integer: false,
        description: "Moment of inertia",
    },
    ParamSpec { description: "Initial angular speed", ..W_START },
    PHI_START,
];

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "T_1", unit: "N.m", display_unit: None, description: "Driving torque at the input flange" },
    SignalSpec { name: "T_2", unit: "N.m", display_unit: None, description: "Load torque at the output flange" },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Angular speed" },
    SignalSpec { name: "phi", unit: "rad", display_unit: Some("deg"), description: "Angle" },
    SignalSpec { name: "dw", unit: "rad/s2", display_unit: None, description: "Angular acceleration (T_1 - T_2)/J" },
];

/// A standalone inertia driven by two external torques.
#[derive(Clone, Debug)]
pub struct Inertia {
    net: Network,
    body: BodyId,
    drive: ElementId,
    load: ElementId,
    j: f64,
}

impl Inertia {
    pub fn new(j: f64, w_start: f64, phi_start: f64, internal_step: f64, method: Method) -> Result<Inertia, String> {
        let j = spec(PARAMS, "J").check(j)?;
        let mut b = NetworkBuilder::new();
        let body =
            b.body("inertia", j, spec(PARAMS, "w_start").check(w_start)?, spec(PARAMS, "phi_start").check(phi_start)?);
        let drive = b.torque("T_1", Ports::one(body, 1.0));
        let load = b.torque("T_2", Ports::one(body, -1.0));
        let net = b.build(internal_step, method)?;
        Ok(Inertia { net, body, drive, load, j })
    }

    pub fn speed(&self) -> f64 {
        self.net.speed(self.body)
    }
    pub fn angle(&self) -> f64 {
        self.net.angle(self.body)
    }
    pub fn inertia(&self) -> f64 {
        self.j
    }
    pub fn network(&self) -> &Network {
        &self.net
    }
    /// The network (to restore a saved state into it).
    pub fn network_mut(&mut self) -> &mut Network {
        &mut self.net
    }

    /// Advances by `substeps` internal steps with the torques held.
    pub fn advance(&mut self, t_1: f64, t_2: f64, substeps: usize) -> crate::error::Result<()> {
        self.net.set_torque(self.drive, t_1);
        self.net.set_torque(self.load, t_2);
        // A failed step leaves the network as before it (solver/state.rs).
        self.net.steps_or_undo(substeps)
    }

    /// Sets the internal step (a communication step is cut into equal substeps of this size).
    pub fn set_step_size(&mut self, h: f64) {
        self.net.set_step_size(h);
    }

    /// Holds the driving torque `t_1` and the load torque `t_2` for the next steps.
    pub fn set_torques(&mut self, t_1: f64, t_2: f64) {
        self.net.set_torque(self.drive, t_1);
        self.net.set_torque(self.load, t_2);
    }
}

/// The Inertia FMU: a mass block driven by [`INPUTS`], giving [`OUTPUTS`] (`dw` at the current
/// torques). Built when initialization ends; before, the outputs are the start values.
impl Standalone for Inertia {
    type Elem = Block;

    const FACE: Face = Face {
        model_name: "Inertia",
        description: "Rigid rotating mass J·dω/dt = T_1 − T_2 (Kučera & Píštěk eq. 2)",
        title: "Inertia (eq. 2)",
        equations: EQUATIONS,
        notes: "A mass block: it takes the driving torque T_1 at its input flange and the load torque \
                T_2 at its output flange and gives its speed and angle. Inputs are held over a \
                communication step, which is cut into equal internal steps no longer than \
                internal_step and integrated by extrapolated linearly implicit Euler steps \
                (exact for constant torque).",
        params: &[PARAMS, SOLVER_PARAMS],
        inputs: &[Input::real(INPUTS[0], 0.0, 2.0), Input::real(INPUTS[1], 0.0, 0.5)],
        outputs: &[Output::state(OUTPUTS[0]), Output::state(OUTPUTS[1]), Output::real(OUTPUTS[2], &["T_1", "T_2"])],
        tag: *b"INRT",
        ..Face::BASE
    };
    const BUILD_AT_ENTER: bool = false;

    fn build(p: &dyn Params, _inputs: &[f64]) -> crate::error::Result<Inertia> {
        Ok(Inertia::new(p.value("J"), p.value("w_start"), p.value("phi_start"), p.value("internal_step"), METHOD)?)
    }

    fn unbuilt_outputs(p: &dyn Params, inputs: &[f64], out: &mut [f64]) -> bool {
        out.copy_from_slice(&[p.value("w_start"), p.value("phi_start"), (inputs[0] - inputs[1]) / p.value("J")]);
        true
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.set_torques(inputs[0], inputs[1]);
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        out[0] = self.speed();
        out[1] = self.angle();
        out[2] = (inputs[0] - inputs[1]) / self.j;
    }

    fn network(&self) -> Option<&Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut Network> {
        Some(&mut self.net)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs().max(1e-300)
    }

    #[test]
    fn constant_torque_gives_linear_speed_and_quadratic_angle() {
        for method in [Method::Implicit { order: 2 }, Method::Implicit { order: 4 }, Method::Rk4] {
            let (j, w0, phi0, t1, t2) = (2.5, 3.0, 0.4, 7.0, 2.0);
            let mut m = Inertia::new(j, w0, phi0, 1e-3, method).unwrap();
            m.advance(t1, t2, 1500).unwrap();
            let t = 1.5;
            let a = (t1 - t2) / j;
            assert!(rel(m.speed(), w0 + a * t) < 1e-9, "{method:?}: w {}", m.speed());
            assert!(rel(m.angle(), phi0 + w0 * t + 0.5 * a * t * t) < 1e-9, "{method:?}: phi {}", m.angle());
        }
    }

    #[test]
    fn invalid_inertia_is_refused_by_name() {
        let e = Inertia::new(0.0, 0.0, 0.0, 1e-3, Method::Rk4).unwrap_err();
        assert!(e.contains("'J'") && e.contains("= 0"), "{e}");
    }
}

/// The inertia as a block of a description: a rigid mass with its start speed.
pub fn kind() -> KindSpec {
    KindSpec {
        name: "inertia",
        description: "Rigid rotating mass (eq. 2)",
        params: PARAMS[..2].to_vec(),
        strings: &[],
        ports: const { &[mass("a", 0), PortSpec { name: "b", kind: PortKind::Mass(0), optional: true }] },
        signals: &[],
        inertias: &["J"],
        outputs: |n, _| vec![real(n, "w", "rad/s", Some("rpm"), "Speed"), real(n, "phi", "rad", Some("deg"), "Angle")],
        place: |p| {
            let body = p.body(0);
            p.builder.set_initial_speed(body, p.value("w_start"));
            Ok(Box::new(PlacedInertia { body }))
        },
    }
}

#[derive(Clone, Debug)]
struct PlacedInertia {
    body: BodyId,
}

impl BlockRuntime for PlacedInertia {
    fn outputs(&self, a: &Assembly, put: &mut dyn FnMut(f64)) {
        put(a.network().speed(self.body));
        put(a.network().angle(self.body));
    }
    fn box_clone(&self) -> Box<dyn BlockRuntime> {
        Box::new(self.clone())
    }
}
