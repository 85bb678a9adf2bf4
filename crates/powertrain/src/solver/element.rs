//! The element vocabulary: the ports through which an element acts on its bodies, what it gives
//! the solver at a state (the torques on its bodies, the rate of its own state and their partial
//! derivatives), the generic elements (springs, torques set from outside) and the enum of every
//! element kind a network holds.

use super::coupling::Coupling;
use crate::engine::EngineElement;
use crate::longitudinal::RoadLoad;
use crate::piston::CylinderElement;
use crate::tire::TireElement;
use serde::{Deserialize, Serialize};

pub type BodyId = usize;
pub type ElementId = usize;

/// The bodies an element acts on and the gain of each in its port rate `v = Σ g_k·ω_k`.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Ports {
    pub n: usize,
    pub body: [BodyId; 3],
    pub gain: [f64; 3],
}

impl Ports {
    pub fn one(b: BodyId, g: f64) -> Ports {
        Ports { n: 1, body: [b, 0, 0], gain: [g, 0.0, 0.0] }
    }
    pub fn two(a: BodyId, ga: f64, b: BodyId, gb: f64) -> Ports {
        Ports { n: 2, body: [a, b, 0], gain: [ga, gb, 0.0] }
    }
    pub fn three(a: BodyId, ga: f64, b: BodyId, gb: f64, c: BodyId, gc: f64) -> Ports {
        Ports { n: 3, body: [a, b, c], gain: [ga, gb, gc] }
    }
    #[inline]
    pub fn rate(&self, w: &[f64]) -> f64 {
        (0..self.n).map(|k| self.gain[k] * w[self.body[k]]).sum()
    }
    /// `Σ g_k²/J_k` from the bodies' `1/J`: the inverse of the inertia the port sees when its
    /// bodies are free.
    pub fn inverse_inertia(&self, inv_inertia: &[f64]) -> f64 {
        (0..self.n).map(|k| self.gain[k] * self.gain[k] * inv_inertia[self.body[k]]).sum()
    }
}

/// What an element contributes at one state.
#[derive(Clone, Copy, Debug, Default)]
pub struct ElemEval {
    /// Torque (force) applied to each port body.
    pub torque: [f64; 3],
    /// Derivative of the element's own state.
    pub dx: f64,
}

/// Partial derivatives of an element at one state: τ over port speeds (ww) and own state (wx),
/// ẋ over port speeds (xw) and own state (xx).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ElemJac {
    pub ww: [[f64; 3]; 3],
    pub wx: [f64; 3],
    pub xw: [f64; 3],
    pub xx: f64,
}

/// The state an element sees.
pub struct ElemState<'a> {
    pub w: &'a [f64],
    pub phi: &'a [f64],
    pub x: f64,
    pub time: f64,
}

/// The physics of an element kind.
pub trait ElementPhysics {
    fn ports(&self) -> &Ports;
    /// Whether the element has its own state x.
    fn has_state(&self) -> bool {
        false
    }
    fn eval(&self, s: &ElemState, out: &mut ElemEval);
    /// Partial derivatives; the default is none (an explicit source).
    fn jacobian(&self, _s: &ElemState, _jac: &mut ElemJac) {}
    /// `eval` and `jacobian` at one state (the solver's start of a step); an element may share
    /// the work between them. Must give exactly what the two give.
    fn eval_jacobian(&self, s: &ElemState, out: &mut ElemEval, jac: &mut ElemJac) {
        self.eval(s, out);
        self.jacobian(s, jac);
    }
    /// Called by the solver at the start of every step, after the element's inputs were set
    /// (loads, throttles) and before any evaluation in that step: an element may compute here
    /// what depends on its inputs alone. Evaluations must give the same values without it.
    fn prepare(&mut self) {}
    /// Energy stored in the element at state x (J).
    fn stored_energy(&self, _x: f64) -> f64 {
        0.0
    }
}

/// A shaft: the compliance block of eq. 1 between two port rates.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Spring {
    pub ports: Ports,
    /// Torsional stiffness c (N·m/rad).
    pub stiffness: f64,
    /// Internal damping k (N·m·s/rad).
    pub damping: f64,
}

impl Spring {
    /// Shaft torque, eq. 1, with x = φ_i + φ_1 − φ_2 the twist and v = ω_1 − ω_2.
    #[inline]
    pub fn torque(&self, twist: f64, rate: f64) -> f64 {
        self.stiffness * twist + self.damping * rate
    }
}

impl ElementPhysics for Spring {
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
        let t = self.torque(s.x, v);
        for k in 0..self.ports.n {
            out.torque[k] = -self.ports.gain[k] * t;
        }
        out.dx = v;
    }
    #[inline]
    fn jacobian(&self, _s: &ElemState, jac: &mut ElemJac) {
        let p = &self.ports;
        for k in 0..p.n {
            for l in 0..p.n {
                jac.ww[k][l] = -p.gain[k] * self.damping * p.gain[l];
            }
            jac.wx[k] = -p.gain[k] * self.stiffness;
            jac.xw[k] = p.gain[k];
        }
        jac.xx = 0.0;
    }
    fn stored_energy(&self, x: f64) -> f64 {
        0.5 * self.stiffness * x * x
    }
}

/// A torque (force) set from outside the network: an FMU input, a control signal.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Torque {
    pub ports: Ports,
    /// The torque applied at the port; body k receives `g_k·value`.
    pub value: f64,
}

impl ElementPhysics for Torque {
    #[inline]
    fn ports(&self) -> &Ports {
        &self.ports
    }
    #[inline]
    fn eval(&self, _s: &ElemState, out: &mut ElemEval) {
        for k in 0..self.ports.n {
            out.torque[k] = self.ports.gain[k] * self.value;
        }
    }
}

/// Every element kind a network can hold.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Element {
    Spring(Spring),
    Torque(Torque),
    Coupling(Coupling),
    Engine(EngineElement),
    Cylinder(CylinderElement),
    Tire(TireElement),
    Road(RoadLoad),
}

macro_rules! dispatch {
    ($self:expr, $e:ident => $body:expr) => {
        match $self {
            Element::Spring($e) => $body,
            Element::Torque($e) => $body,
            Element::Coupling($e) => $body,
            Element::Engine($e) => $body,
            Element::Cylinder($e) => $body,
            Element::Tire($e) => $body,
            Element::Road($e) => $body,
        }
    };
}

impl Element {
    pub fn physics(&self) -> &dyn ElementPhysics {
        dispatch!(self, e => e as &dyn ElementPhysics)
    }
    // Statically dispatched forms of the `ElementPhysics` methods, for the solver's loops.
    #[inline]
    pub(super) fn ports(&self) -> &Ports {
        dispatch!(self, e => e.ports())
    }
    #[inline]
    pub(super) fn has_state(&self) -> bool {
        dispatch!(self, e => e.has_state())
    }
    #[inline]
    pub(super) fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        dispatch!(self, e => e.eval(s, out))
    }
    #[inline]
    pub(super) fn eval_jacobian(&self, s: &ElemState, out: &mut ElemEval, jac: &mut ElemJac) {
        dispatch!(self, e => e.eval_jacobian(s, out, jac))
    }
    #[inline]
    pub(super) fn prepare(&mut self) {
        dispatch!(self, e => e.prepare())
    }
}
