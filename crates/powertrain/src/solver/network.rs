//! The assembled network: its bodies, elements and state, what can be read and set of it
//! between steps, and its energies. Advancing it is in `step.rs`, its saved states in
//! `state.rs`.

use super::coupling::Coupling;
use super::element::{BlockElement, BodyId, ElemEval, ElemState, Element, ElementId, ElementPhysics};
use super::state::Checkpoint;
use super::step::{Workspace, JACOBIAN_REUSE};
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Body {
    pub name: String,
    /// Inertia (kg·m²) or mass (kg) of a translational body.
    pub inertia: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Method {
    /// Linearly implicit Euler steps with 1..=order substeps combined by extrapolation.
    Implicit { order: usize },
    /// Classic explicit fourth-order Runge–Kutta.
    Rk4,
}

/// Work, stored and kinetic energy of a network state: the network's present one or one saved
/// in a checkpoint ([`Network::energy_view`], [`Network::checkpoint_energy_view`]).
pub struct EnergyView<'a, B> {
    elements: &'a [Element<B>],
    y: &'a [f64],
    work: &'a [f64],
    impulse_loss: &'a [f64],
    inertia: &'a [f64],
}

impl<B> Clone for EnergyView<'_, B> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<B> Copy for EnergyView<'_, B> {}

impl<B: BlockElement> EnergyView<'_, B> {
    /// Work element `e` has delivered to the bodies since the start (J); negative for losses.
    pub fn work(&self, e: ElementId) -> f64 {
        self.work[e] - self.impulse_loss[e]
    }
    /// Energy stored in element `e` (J).
    pub fn stored_energy(&self, e: ElementId) -> f64 {
        let nb = self.inertia.len();
        self.elements[e].stored_energy(self.y[2 * nb + e])
    }
    /// Σ ½·J·ω² over all bodies (J).
    pub fn kinetic_energy(&self) -> f64 {
        self.inertia.iter().zip(self.y).map(|(j, w)| 0.5 * j * w * w).sum()
    }
}

/// An assembled network over the block elements `B`, with its state and preallocated solver
/// buffers.
#[derive(Clone, Debug)]
pub struct Network<B> {
    pub(super) bodies: Vec<Body>,
    pub(super) inertia: Vec<f64>,
    /// 1/J of every body (the equations of motion multiply by it).
    pub(super) inv_inertia: Vec<f64>,
    pub(super) element_names: Vec<String>,
    pub(super) elements: Vec<Element<B>>,
    pub(super) step: f64,
    pub(super) method: Method,
    pub(super) time: f64,
    /// State: [ω of every body, φ of every body, x of every element].
    pub(super) y: Vec<f64>,
    /// Work each element has done on the bodies since the start (J).
    pub(super) work: Vec<f64>,
    /// Energy each coupling dissipated in lock-up impacts (J, ≥ 0).
    pub(super) impulse_loss: Vec<f64>,
    /// Power each element delivered to the bodies at the end of the last step (W), for the
    /// trapezoid rule of the work (order 1, RK4; see `step_refined`).
    pub(super) power: Vec<f64>,
    pub(super) ws: Workspace,
    /// Steps a Jacobian is kept for (1 ..= [`JACOBIAN_REUSE`]; 1: a new one every step).
    pub(super) jacobian_reuse: usize,
    /// The dynamic state saved by `save_undo`, to undo a failed communication step (state.rs).
    pub(super) undo: Checkpoint<B>,
}

impl<B: BlockElement> Network<B> {
    pub fn n_elements(&self) -> usize {
        self.elements.len()
    }
    pub fn n_bodies(&self) -> usize {
        self.bodies.len()
    }
    pub fn body(&self, b: BodyId) -> &Body {
        &self.bodies[b]
    }
    pub fn step_size(&self) -> f64 {
        self.step
    }
    /// Changes the internal step (used when a communication step is cut into equal substeps).
    pub fn set_step_size(&mut self, h: f64) {
        if h > 0.0 && h.is_finite() {
            self.step = h;
        }
    }
    /// How many steps the implicit method keeps a Jacobian for, at most [`JACOBIAN_REUSE`]
    /// (the default); 1 computes it at every step.
    pub fn set_jacobian_reuse(&mut self, steps: usize) {
        self.jacobian_reuse = steps.clamp(1, JACOBIAN_REUSE);
        self.ws.frozen.left = self.ws.frozen.left.min(self.jacobian_reuse - 1);
    }
    pub fn method(&self) -> Method {
        self.method
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn set_time(&mut self, t: f64) {
        self.time = t;
    }
    #[inline]
    pub fn speed(&self, b: BodyId) -> f64 {
        self.y[b]
    }
    /// The rate of body `b`'s speed (rad/s² or m/s²) over the last step, with its modes and
    /// inputs: at the half step of the two-substep column (implicit, order ≥ 2), else at its
    /// end (before a lock-up there); 0 before the first step.
    pub fn step_rate(&self, b: BodyId) -> f64 {
        self.ws.rate.get(b).copied().unwrap_or(0.0)
    }
    #[inline]
    pub fn angle(&self, b: BodyId) -> f64 {
        self.y[self.bodies.len() + b]
    }
    /// An element's own state (a shaft's twist, a tire's deflection).
    #[inline]
    pub fn element_state(&self, e: ElementId) -> f64 {
        self.y[2 * self.bodies.len() + e]
    }
    pub fn set_speed(&mut self, b: BodyId, w: f64) {
        self.y[b] = w;
    }
    /// Sets an element's own state (a tire's deflection) between steps; the next step
    /// computes its Jacobian anew.
    pub fn set_element_state(&mut self, e: ElementId, x: f64) {
        self.y[2 * self.bodies.len() + e] = x;
        self.ws.frozen.left = 0;
    }
    pub fn element(&self, e: ElementId) -> &Element<B> {
        &self.elements[e]
    }
    pub fn element_name(&self, e: ElementId) -> &str {
        &self.element_names[e]
    }
    pub fn element_mut(&mut self, e: ElementId) -> &mut Element<B> {
        &mut self.elements[e]
    }
    /// Element `e` if it is a block element.
    pub fn block(&self, e: ElementId) -> Option<&B> {
        self.elements[e].block()
    }
    pub fn block_mut(&mut self, e: ElementId) -> Option<&mut B> {
        self.elements[e].block_mut()
    }
    pub fn set_torque(&mut self, e: ElementId, value: f64) {
        if let Element::Torque(t) = &mut self.elements[e] {
            t.value = value;
        }
    }
    pub fn coupling(&self, e: ElementId) -> Option<&Coupling> {
        match &self.elements[e] {
            Element::Coupling(c) => Some(c),
            _ => None,
        }
    }
    pub fn coupling_mut(&mut self, e: ElementId) -> Option<&mut Coupling> {
        match &mut self.elements[e] {
            Element::Coupling(c) => Some(c),
            _ => None,
        }
    }

    /// Torques every element applies to its port bodies at the current state.
    pub fn element_eval(&self, e: ElementId) -> ElemEval {
        let nb = self.bodies.len();
        let s = ElemState { w: &self.y[..nb], phi: &self.y[nb..2 * nb], x: self.y[2 * nb + e], time: self.time };
        let mut out = ElemEval::default();
        self.elements[e].eval(&s, &mut out);
        out
    }

    /// The torque element `e` applies to its port `k` now: [`Self::element_eval`]'s, computed
    /// for that port alone when the element is a coupling (the control block reads the clutch
    /// and brake torques every step).
    pub fn port_torque(&self, e: ElementId, k: usize) -> f64 {
        match &self.elements[e] {
            Element::Coupling(c) => {
                let nb = self.bodies.len();
                c.port_torque(&self.y[..nb], self.y[2 * nb + e], k)
            }
            _ => self.element_eval(e).torque[k],
        }
    }

    /// Work element `e` has delivered to the bodies since the start (J); negative for losses.
    pub fn work(&self, e: ElementId) -> f64 {
        self.energy_view().work(e)
    }
    /// Energy stored in element `e` now (J).
    pub fn stored_energy(&self, e: ElementId) -> f64 {
        self.energy_view().stored_energy(e)
    }
    /// Σ ½·J·ω² over all bodies (J).
    pub fn kinetic_energy(&self) -> f64 {
        self.energy_view().kinetic_energy()
    }
    /// The energies of the present state.
    pub fn energy_view(&self) -> EnergyView<'_, B> {
        EnergyView {
            elements: &self.elements,
            y: &self.y,
            work: &self.work,
            impulse_loss: &self.impulse_loss,
            inertia: &self.inertia,
        }
    }
    /// The energies of a state saved in `cp` from this network (`None` if `cp` holds none or
    /// is of a network of another size).
    pub fn checkpoint_energy_view<'a>(&'a self, cp: &'a Checkpoint<B>) -> Option<EnergyView<'a, B>> {
        let s = cp.network_state()?;
        (s.elements.len() == self.elements.len() && s.y.len() == self.y.len()).then(|| EnergyView {
            elements: &s.elements,
            y: &s.y,
            work: &s.work,
            impulse_loss: &s.impulse_loss,
            inertia: &self.inertia,
        })
    }
    /// Energy that element `e` has dissipated since the start: work taken from the bodies that
    /// is not stored in it (J, ≥ 0 for a passive element).
    pub fn dissipated(&self, e: ElementId, stored_at_start: f64) -> f64 {
        -self.work(e) - (self.stored_energy(e) - stored_at_start)
    }
}
