//! A drivetrain as a network of bodies and elements, solved as one system.
//!
//! *Bodies* are the mass blocks of the paper (inertia, engine crank, clutch halves, gear shafts,
//! differential sides, wheels, the vehicle body): each has one degree of freedom with speed ω
//! (rad/s, or m/s for the vehicle body) and position φ, and a constant inertia J (kg·m², or kg).
//! *Elements* act on one to three bodies through a port: the port rate is `v = Σ g_k·ω_k` with
//! constant gains g (a gear ratio, a differential's ½, −1 for the far side). An element applies
//! the torque `τ_k` to body k; a shaft with torque T applies `τ_k = −g_k·T`.
//!
//! Equations of motion (eq. 2 for every body, the element laws of eq. 1 and the other blocks):
//!
//! ```text
//!   J_b·dω_b/dt = Σ_e τ_{e,b}(ω, φ, x_e)        dφ_b/dt = ω_b        dx_e/dt = ẋ_e(ω, φ, x_e)
//! ```
//!
//! where x_e is an element's own state (a shaft's twist, a tire's transient slip deflection, the
//! twist of a stuck clutch since it locked).
//!
//! ## Solver
//! A linearly implicit Euler step, `(I − h·J)·Δy = h·f(y)`, is reduced exactly to the bodies:
//! each element's own state is eliminated locally (it couples only its own bodies), leaving
//!
//! ```text
//!   [M − h·Σ_e (J_ww + h·J_wx·W·J_xw)]·Δω = h·Σ_e (τ + h·J_wx·W·ẋ),    W = 1/(1 − h·J_xx)
//!   Δx_e = h·W·(ẋ_e + J_xw·Δω)                                       Δφ = h·(ω + Δω)
//! ```
//!
//! a sparse matrix with the pattern of the drivetrain graph (factorised without fill for a tree).
//! Steps with 1, 2, …, K substeps are combined by Aitken–Neville extrapolation in h, as
//! Simulink's ode14x does (order K = `Method::Implicit { order }`). `Method::Rk4` is the classic
//! explicit Runge–Kutta method for non-stiff assemblies.
//!
//! J is the Jacobian at the start of a step, kept with its factorised matrices for up to
//! [`JACOBIAN_REUSE`] steps while the step size and every coupling's mode, port gains and power
//! flow stay as they were (the stiff parts — shafts, stuck couplings — are linear, and only the
//! tires' and the engine's slopes drift). With such an approximate J the step is a W-method: it
//! stays consistent, the extrapolation keeps its order, and only the damping of the stiff modes
//! depends on J. The kept Jacobian is part of the saved state, so a restored state goes on
//! exactly as the original.
//!
//! Friction couplings (clutch, brake, differential lock, gear mesh) switch between slip and stick
//! at internal-step boundaries (see `coupling.rs`); their mode is frozen within a step, and a step
//! within which a mode changes is redone as [`EVENT_SUBSTEPS`] substeps.

use crate::coupling::{Coupling, Mode};
use crate::engine::EngineElement;
use crate::longitudinal::RoadLoad;
use crate::piston::CylinderElement;
use crate::sparse::SparseLu;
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
    fn ports(&self) -> &Ports {
        dispatch!(self, e => e.ports())
    }
    #[inline]
    fn has_state(&self) -> bool {
        dispatch!(self, e => e.has_state())
    }
    #[inline]
    fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        dispatch!(self, e => e.eval(s, out))
    }
    #[inline]
    fn eval_jacobian(&self, s: &ElemState, out: &mut ElemEval, jac: &mut ElemJac) {
        dispatch!(self, e => e.eval_jacobian(s, out, jac))
    }
    #[inline]
    fn prepare(&mut self) {
        dispatch!(self, e => e.prepare())
    }
}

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

/// Builds a network; `build` checks it and allocates every buffer the solver uses.
#[derive(Default)]
pub struct NetworkBuilder {
    bodies: Vec<Body>,
    w0: Vec<f64>,
    phi0: Vec<f64>,
    elements: Vec<(String, Element, f64)>,
}

impl NetworkBuilder {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn body(&mut self, name: &str, inertia: f64, w0: f64, phi0: f64) -> BodyId {
        self.bodies.push(Body { name: name.to_string(), inertia });
        self.w0.push(w0);
        self.phi0.push(phi0);
        self.bodies.len() - 1
    }
    /// Sets the initial speed of a body already added.
    pub fn set_initial_speed(&mut self, b: BodyId, w0: f64) {
        self.w0[b] = w0;
    }
    /// Adds an element with its initial own state `x0`.
    pub fn element(&mut self, name: &str, e: Element, x0: f64) -> ElementId {
        self.elements.push((name.to_string(), e, x0));
        self.elements.len() - 1
    }
    pub fn spring(&mut self, name: &str, ports: Ports, stiffness: f64, damping: f64, twist0: f64) -> ElementId {
        self.element(name, Element::Spring(Spring { ports, stiffness, damping }), twist0)
    }
    pub fn torque(&mut self, name: &str, ports: Ports) -> ElementId {
        self.element(name, Element::Torque(Torque { ports, value: 0.0 }), 0.0)
    }
    pub fn coupling(&mut self, name: &str, c: Coupling) -> ElementId {
        self.element(name, Element::Coupling(c), 0.0)
    }

    #[allow(clippy::needless_range_loop, reason = "the stamp's rows and columns are indexed with the ports' bodies")]
    pub fn build(self, step: f64, method: Method) -> Result<Network, String> {
        if !(step > 0.0 && step.is_finite()) {
            return Err(format!("internal step {step} s must be positive and finite"));
        }
        if let Method::Implicit { order } = method {
            if !(1..=MAX_ORDER).contains(&order) {
                return Err(format!("extrapolation order {order} outside the allowed range [1, {MAX_ORDER}]"));
            }
        }
        let nb = self.bodies.len();
        if nb == 0 {
            return Err("the network has no body (no mass to integrate)".into());
        }
        for b in &self.bodies {
            if !(b.inertia > 0.0 && b.inertia.is_finite()) {
                return Err(format!("body '{}': inertia {} must be positive and finite", b.name, b.inertia));
            }
        }
        let mut edges = Vec::new();
        for (name, e, _) in &self.elements {
            let p = e.physics().ports();
            for k in 0..p.n {
                if p.body[k] >= nb {
                    return Err(format!("element '{name}': port body {} does not exist", p.body[k]));
                }
                for l in 0..p.n {
                    edges.push((p.body[k], p.body[l]));
                }
            }
        }
        let lu = SparseLu::new(nb, &edges);
        let mut stamp = Vec::with_capacity(self.elements.len());
        for (_, e, _) in &self.elements {
            let p = e.physics().ports();
            let mut s = [[0usize; 3]; 3];
            for k in 0..p.n {
                for l in 0..p.n {
                    s[k][l] = lu.slot(p.body[k], p.body[l]).expect("pattern holds every element's bodies");
                }
            }
            stamp.push(s);
        }
        let diag: Vec<usize> = (0..nb).map(|b| lu.slot(b, b).unwrap()).collect();
        let ne = self.elements.len();
        let ns = 2 * nb + ne;
        let k = match method {
            Method::Implicit { order } => order,
            Method::Rk4 => 1,
        };
        let inertia: Vec<f64> = self.bodies.iter().map(|b| b.inertia).collect();
        let mut y = vec![0.0; ns];
        y[..nb].copy_from_slice(&self.w0);
        y[nb..2 * nb].copy_from_slice(&self.phi0);
        let mut names = Vec::with_capacity(ne);
        let mut elements = Vec::with_capacity(ne);
        for (i, (name, e, x0)) in self.elements.into_iter().enumerate() {
            y[2 * nb + i] = x0;
            names.push(name);
            elements.push(e);
        }
        let with_state: Vec<usize> = (0..ne).filter(|&e| elements[e].has_state()).collect();
        let mut net = Network {
            bodies: self.bodies,
            inv_inertia: inertia.iter().map(|j| 1.0 / j).collect(),
            inertia,
            element_names: names,
            elements,
            step,
            method,
            time: 0.0,
            y,
            work: vec![0.0; ne],
            impulse_loss: vec![0.0; ne],
            power: vec![0.0; ne],
            ws: Workspace {
                lus: vec![lu; k],
                stamp,
                diag,
                frozen: FrozenJacobian { jac: vec![ElemJac::default(); ne], ..FrozenJacobian::default() },
                factored: false,
                table: vec![vec![0.0; ns]; k],
                y0: vec![0.0; ns],
                yk: vec![0.0; ns],
                f: vec![0.0; ns],
                f0: vec![0.0; ns],
                wgt: vec![0.0; k * ne],
                with_state,
                state_couplings: Vec::new(),
                rhs: vec![0.0; nb],
                k1: vec![0.0; ns],
                k2: vec![0.0; ns],
                k3: vec![0.0; ns],
                k4: vec![0.0; ns],
                power_start: vec![0.0; ne],
                power_mid: vec![0.0; ne],
                rate: vec![0.0; nb],
            },
            undo: Default::default(),
            jacobian_reuse: JACOBIAN_REUSE,
        };
        net.settle_modes();
        Ok(net)
    }
}

/// Work, stored and kinetic energy of a network state: the network's present one or one saved
/// in a checkpoint ([`Network::energy_view`], [`Network::checkpoint_energy_view`]).
#[derive(Clone, Copy)]
pub struct EnergyView<'a> {
    elements: &'a [Element],
    y: &'a [f64],
    work: &'a [f64],
    impulse_loss: &'a [f64],
    inertia: &'a [f64],
}

impl EnergyView<'_> {
    /// Work element `e` has delivered to the bodies since the start (J); negative for losses.
    pub fn work(&self, e: ElementId) -> f64 {
        self.work[e] - self.impulse_loss[e]
    }
    /// Energy stored in element `e` (J).
    pub fn stored_energy(&self, e: ElementId) -> f64 {
        let nb = self.inertia.len();
        self.elements[e].physics().stored_energy(self.y[2 * nb + e])
    }
    /// Σ ½·J·ω² over all bodies (J).
    pub fn kinetic_energy(&self) -> f64 {
        self.inertia.iter().zip(self.y).map(|(j, w)| 0.5 * j * w * w).sum()
    }
}

/// Internal steps for which the implicit method keeps a Jacobian and its factorised matrices
/// (see the module documentation).
pub const JACOBIAN_REUSE: usize = 8;

/// What a kept Jacobian depends on discretely, per coupling: a change of any (a lock, a
/// breakaway, a gear or lock selection, a reversal of the power flow through a lossy mesh)
/// makes the next step compute it anew.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct CouplingKey {
    mode: Mode,
    gains: [f64; 3],
    flow: f64,
}

impl CouplingKey {
    fn of(c: &Coupling) -> CouplingKey {
        CouplingKey { mode: c.mode, gains: c.ports.gain, flow: c.flow() }
    }
}

/// The element Jacobians the implicit steps use, the step they were factorised for and how
/// many more steps may use them.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) struct FrozenJacobian {
    pub(crate) jac: Vec<ElemJac>,
    pub(crate) h: f64,
    pub(crate) left: usize,
    pub(crate) key: Vec<CouplingKey>,
}

/// How an element's own state enters a substep of an extrapolation column (substep hs, W the
/// elimination weight 1/(1 − hs·J_xx)): it pushes the body equations by `push_k·ẋ` and moves by
/// `gain·(ẋ + Σ pull_k·Δω_k)`.
#[derive(Clone, Copy, Debug, Default)]
struct StateCoupling {
    /// Position of the element's state in y.
    x: usize,
    n: usize,
    body: [usize; 3],
    /// hs²·J_wx,k·W
    push: [f64; 3],
    /// J_xw,k
    pull: [f64; 3],
    /// hs·W
    gain: f64,
}

/// Substeps of a step within which a coupling changes mode (see [`Network::step`]).
pub const EVENT_SUBSTEPS: usize = 4;

/// The largest extrapolation order offered.
pub const MAX_ORDER: usize = 6;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub(crate) struct Workspace {
    lus: Vec<SparseLu>,
    stamp: Vec<[[usize; 3]; 3]>,
    diag: Vec<usize>,
    /// The Jacobian the implicit steps use, kept over steps (see [`JACOBIAN_REUSE`]).
    pub(crate) frozen: FrozenJacobian,
    /// Whether `lus` hold the factorised matrices of `frozen` (not after a restored state).
    #[serde(skip)]
    pub(crate) factored: bool,
    table: Vec<Vec<f64>>,
    y0: Vec<f64>,
    yk: Vec<f64>,
    f: Vec<f64>,
    /// f at the start of the step (implicit method): every extrapolation column's first
    /// substep starts there.
    f0: Vec<f64>,
    /// 1/(1 − hs·J_xx) of every element (0 without a state), column after column.
    wgt: Vec<f64>,
    /// The elements with a state of their own (the kinds never change).
    with_state: Vec<usize>,
    /// Per extrapolation column, the elements with a state and their couplings to the bodies
    /// in the substeps, from the kept Jacobian (built with the column matrices).
    #[serde(skip)]
    state_couplings: Vec<Vec<StateCoupling>>,
    rhs: Vec<f64>,
    k1: Vec<f64>,
    k2: Vec<f64>,
    k3: Vec<f64>,
    k4: Vec<f64>,
    power_start: Vec<f64>,
    /// Each element's power at the half step of the two-substep column (implicit, order ≥ 2).
    power_mid: Vec<f64>,
    /// The rate of every body's speed over the last step (see [`Network::step_rate`]).
    rate: Vec<f64>,
}

/// An assembled network with its state and preallocated solver buffers.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Network {
    bodies: Vec<Body>,
    inertia: Vec<f64>,
    /// 1/J of every body (the equations of motion multiply by it).
    inv_inertia: Vec<f64>,
    element_names: Vec<String>,
    pub(crate) elements: Vec<Element>,
    pub(crate) step: f64,
    method: Method,
    pub(crate) time: f64,
    /// State: [ω of every body, φ of every body, x of every element].
    pub(crate) y: Vec<f64>,
    /// Work each element has done on the bodies since the start (J).
    pub(crate) work: Vec<f64>,
    /// Energy each coupling dissipated in lock-up impacts (J, ≥ 0).
    pub(crate) impulse_loss: Vec<f64>,
    /// Power each element delivered to the bodies at the end of the last step (W), for the
    /// trapezoid rule of the work (order 1, RK4; see `step_refined`).
    pub(crate) power: Vec<f64>,
    pub(crate) ws: Workspace,
    /// Steps a Jacobian is kept for (1 ..= [`JACOBIAN_REUSE`]; 1: a new one every step).
    jacobian_reuse: usize,
    /// The dynamic state saved by `save_undo`, to undo a failed communication step (state.rs).
    #[serde(skip)]
    pub(crate) undo: crate::state::Checkpoint,
}

impl Network {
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
    pub fn element(&self, e: ElementId) -> &Element {
        &self.elements[e]
    }
    pub fn element_name(&self, e: ElementId) -> &str {
        &self.element_names[e]
    }
    pub fn element_mut(&mut self, e: ElementId) -> &mut Element {
        &mut self.elements[e]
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
        self.elements[e].physics().eval(&s, &mut out);
        out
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
    pub fn energy_view(&self) -> EnergyView<'_> {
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
    pub fn checkpoint_energy_view<'a>(&'a self, cp: &'a crate::state::Checkpoint) -> Option<EnergyView<'a>> {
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

    /// Re-evaluates coupling modes and lock-up impacts after inputs changed (engagement, gear).
    /// Called automatically at every step; call it after setting couplings between steps when
    /// the new state should be visible before the next step.
    pub fn settle_modes(&mut self) {
        let nb = self.bodies.len();
        let mut locked: Option<ElementId> = None;
        for e in 0..self.elements.len() {
            let Element::Coupling(c) = &mut self.elements[e] else { continue };
            let (w, rest) = self.y.split_at_mut(nb);
            let rate = c.ports.rate(w);
            if c.update_mode_at_step_start(w, rate, &mut rest[nb + e], &self.inv_inertia, self.step, self.method) {
                self.y[2 * nb + e] = 0.0;
                locked.get_or_insert(e);
            }
        }
        if let Some(e) = locked {
            self.lock_impact(e, 0.0);
        }
    }

    /// The impact of a lock-up: the smallest change of the body speeds, in the kinetic-energy
    /// metric, that brings every stuck coupling's rate to zero — a perfectly inelastic impact of
    /// each rigid cluster, conserving its momentum. Computed by cyclic projections onto one
    /// stuck coupling at a time, which converge to the projection onto all of them; the energy
    /// the impact dissipates is booked to `booked_to` (the coupling that locked).
    ///
    /// `within`: the length of the step the impact ends (0 for an impact at a step's start).
    /// A slip that reversed within a step locks at its end, but the step has already moved the
    /// positions with the overshooting speeds; they are moved as the step's position update
    /// φ += h·ω would have with the speeds after the impact (φ += h·Δω), so that, e.g., a
    /// vehicle braked to a stop does not roll back by the overshoot. Positions only: the
    /// elements' own states (twists, deflections) and so the energies are not touched.
    fn lock_impact(&mut self, booked_to: ElementId, within: f64) {
        let nb = self.bodies.len();
        let before = self.kinetic_energy();
        self.ws.rhs[..nb].copy_from_slice(&self.y[..nb]);
        let scale = self.y[..nb].iter().fold(1.0_f64, |m, w| m.max(w.abs()));
        for _sweep in 0..200 {
            let mut worst: f64 = 0.0;
            for e in 0..self.elements.len() {
                let Element::Coupling(c) = &self.elements[e] else { continue };
                if c.mode != Mode::Stuck {
                    continue;
                }
                let p = c.ports;
                let rate = p.rate(&self.y[..nb]);
                let inv = p.inverse_inertia(&self.inv_inertia);
                if inv <= 0.0 || rate == 0.0 {
                    continue;
                }
                worst = worst.max(rate.abs());
                let impulse = rate / inv;
                for k in 0..p.n {
                    let b = p.body[k];
                    self.y[b] -= p.gain[k] * impulse / self.inertia[b];
                }
            }
            if worst <= 1e-14 * scale {
                break;
            }
        }
        self.impulse_loss[booked_to] += (before - self.kinetic_energy()).max(0.0);
        if within > 0.0 {
            for b in 0..nb {
                self.y[nb + b] += within * (self.y[b] - self.ws.rhs[b]);
            }
        }
    }

    /// Evaluates f(y) into `f` and, with `power`, each element's power (no allocation); with
    /// `jac`, also every element's Jacobian (from the same evaluation).
    #[inline(always)]
    fn evaluate(
        elements: &[Element],
        inv_inertia: &[f64],
        time: f64,
        y: &[f64],
        f: &mut [f64],
        mut power: Option<&mut [f64]>,
        mut jac: Option<&mut [ElemJac]>,
    ) {
        let nb = inv_inertia.len();
        let (w, rest) = y.split_at(nb);
        let (phi, x) = rest.split_at(nb);
        let (fw, rest) = f.split_at_mut(nb);
        let (fphi, fx) = rest.split_at_mut(nb);
        fw.iter_mut().for_each(|v| *v = 0.0);
        for (e, el) in elements.iter().enumerate() {
            // A free coupling (open clutch, released brake, unlocked differential) applies
            // nothing and has no Jacobian: its evaluation would add zeros.
            if let Element::Coupling(c) = el {
                if c.mode == Mode::Free {
                    if let Some(jac) = jac.as_deref_mut() {
                        jac[e] = ElemJac::default();
                    }
                    if let Some(power) = power.as_deref_mut() {
                        power[e] = 0.0;
                    }
                    fx[e] = 0.0;
                    continue;
                }
            }
            let s = ElemState { w, phi, x: x[e], time };
            let mut out = ElemEval::default();
            match jac.as_deref_mut() {
                Some(jac) => {
                    let j = &mut jac[e];
                    *j = ElemJac::default();
                    el.eval_jacobian(&s, &mut out, j);
                }
                None => el.eval(&s, &mut out),
            }
            let p = el.ports();
            for k in 0..p.n {
                fw[p.body[k]] += out.torque[k];
            }
            if let Some(power) = power.as_deref_mut() {
                let mut pw = 0.0;
                for k in 0..p.n {
                    pw += out.torque[k] * w[p.body[k]];
                }
                power[e] = pw;
            }
            fx[e] = if el.has_state() { out.dx } else { 0.0 };
        }
        fw.iter_mut().zip(inv_inertia).for_each(|(v, inv)| *v *= inv);
        fphi.copy_from_slice(w);
    }

    /// Evaluates f(y) into `f` and each element's power into `power` (no allocation).
    fn derivatives(elements: &[Element], inv_inertia: &[f64], time: f64, y: &[f64], f: &mut [f64], power: &mut [f64]) {
        Self::evaluate(elements, inv_inertia, time, y, f, Some(power), None)
    }

    /// Advances the network by one internal step.
    ///
    /// When a coupling changes mode within the step (a slip reverses, a stuck coupling's
    /// holding torque exceeds its capacity), the step is done again from its start as
    /// [`EVENT_SUBSTEPS`] equal substeps, so that the lock or breakaway happens within h/4 of
    /// its instant instead of at the end of the step: the stick/slip events during a clutch
    /// engagement otherwise dominate the error of larger steps.
    pub fn step(&mut self) -> Result<(), String> {
        self.step_refined(EVENT_SUBSTEPS)
    }

    fn step_refined(&mut self, refine: usize) -> Result<(), String> {
        self.settle_modes();
        for el in &mut self.elements {
            el.prepare();
        }
        let h = self.step;
        let ns = self.y.len();
        let nb = self.bodies.len();
        // The state at the start: f (the first substep of every extrapolation column, RK4's k1),
        // the power for the work trapezoid and, for the implicit method, the Jacobians.
        match self.method {
            Method::Implicit { order } => {
                if self.ws.frozen.left > 0 && self.ws.frozen.h == h && self.coupling_keys_match() {
                    // The kept Jacobian (factorised again if the state was restored).
                    if !self.ws.factored {
                        self.factor_columns(h, order)?;
                    }
                    self.ws.frozen.left -= 1;
                    let ws = &mut self.ws;
                    // The power at the start only serves the trapezoid rule (order 1).
                    let power = (order < 2).then_some(&mut ws.power_start[..]);
                    Self::evaluate(&self.elements, &self.inv_inertia, self.time, &self.y, &mut ws.f0, power, None);
                } else {
                    let ws = &mut self.ws;
                    let power = (order < 2).then_some(&mut ws.power_start[..]);
                    Self::evaluate(
                        &self.elements,
                        &self.inv_inertia,
                        self.time,
                        &self.y,
                        &mut ws.f0,
                        power,
                        Some(&mut ws.frozen.jac),
                    );
                    ws.frozen.h = h;
                    ws.frozen.left = 0;
                    ws.frozen.key.clear();
                    for el in &self.elements {
                        if let Element::Coupling(c) = el {
                            ws.frozen.key.push(CouplingKey::of(c));
                        }
                    }
                    self.factor_columns(h, order)?;
                    self.ws.frozen.left = self.jacobian_reuse - 1;
                }
                self.implicit_step(h, order)?
            }
            Method::Rk4 => {
                let ws = &mut self.ws;
                Self::derivatives(
                    &self.elements,
                    &self.inv_inertia,
                    self.time,
                    &self.y,
                    &mut ws.k1,
                    &mut ws.power_start,
                );
                self.rk4_step(h)
            }
        }
        if refine > 1 && self.y.iter().all(|v| v.is_finite()) && self.event_within() {
            self.y.copy_from_slice(&self.ws.y0);
            let big = self.step;
            self.step = big / refine as f64;
            let mut r = Ok(());
            for _ in 0..refine {
                r = self.step_refined(0);
                if r.is_err() {
                    break;
                }
            }
            self.step = big;
            return r;
        }
        // Work over the step with the modes the step used: the midpoint rule at the half-step
        // state of the two-substep column (an evaluation the step has made anyway), else the
        // trapezoid rule with an evaluation at the end.
        match self.method {
            Method::Implicit { order } if order >= 2 => {
                let ws = &self.ws;
                for e in 0..self.elements.len() {
                    self.work[e] += h * ws.power_mid[e];
                }
            }
            _ => {
                let ws = &mut self.ws;
                Self::derivatives(
                    &self.elements,
                    &self.inv_inertia,
                    self.time + h,
                    &self.y,
                    &mut ws.f,
                    &mut self.power,
                );
                for e in 0..self.elements.len() {
                    self.work[e] += 0.5 * h * (ws.power_start[e] + self.power[e]);
                }
                ws.rate.copy_from_slice(&ws.f[..nb]);
            }
        }
        if self.y[..ns].iter().any(|v| !v.is_finite()) {
            return Err(format!("the state became non-finite at t = {:.6} s", self.time + h));
        }
        self.time += h;
        // Slip that reversed within the step locks the coupling (Karnopp).
        let mut locked: Option<ElementId> = None;
        for e in 0..self.elements.len() {
            let Element::Coupling(c) = &mut self.elements[e] else { continue };
            let rate = c.ports.rate(&self.y[..nb]);
            if c.check_lock_at_step_end(rate) {
                self.y[2 * nb + e] = 0.0;
                locked.get_or_insert(e);
            }
        }
        if let Some(e) = locked {
            self.lock_impact(e, h);
        }
        Ok(())
    }

    /// Whether a coupling changes mode within the step just computed (in `y`, from `ws.y0`): a
    /// slip that reverses, or a stuck coupling whose holding torque exceeds its capacity.
    fn event_within(&self) -> bool {
        let nb = self.bodies.len();
        self.elements.iter().enumerate().any(|(e, el)| {
            let Element::Coupling(c) = el else { return false };
            let rate = c.ports.rate(&self.y[..nb]);
            match c.mode {
                Mode::SlipForward => rate <= 0.0 && c.static_limit > 0.0,
                Mode::SlipBackward => rate >= 0.0 && c.static_limit > 0.0,
                Mode::Stuck => c.holding_torque(rate, self.y[2 * nb + e]).abs() > c.static_limit,
                Mode::Free => false,
            }
        })
    }

    /// Whether every coupling is in the mode, with the gains and the power flow, that the kept
    /// Jacobian was computed with.
    fn coupling_keys_match(&self) -> bool {
        let mut keys = self.ws.frozen.key.iter();
        for el in &self.elements {
            if let Element::Coupling(c) = el {
                if keys.next() != Some(&CouplingKey::of(c)) {
                    return false;
                }
            }
        }
        keys.next().is_none()
    }

    /// The matrices of the extrapolation columns (substeps h/(j + 1)) from the kept element
    /// Jacobians, factorised; the elimination weights W_e of every column.
    #[allow(clippy::needless_range_loop, reason = "Jacobian rows and columns are indexed together with the stamp")]
    fn factor_columns(&mut self, h: f64, order: usize) -> Result<(), String> {
        self.ws.factored = false;
        let nb = self.bodies.len();
        let Workspace { lus, stamp, diag, frozen, wgt, with_state, state_couplings, .. } = &mut self.ws;
        let jac = &frozen.jac;
        // W_e = 1/(1 − hs·J_xx) of every element with a state, for every column.
        let ne = self.elements.len();
        state_couplings.resize_with(order, Vec::new);
        for (j, w) in wgt.chunks_exact_mut(ne).take(order).enumerate() {
            let hs = h / (j + 1) as f64;
            w.iter_mut().for_each(|x| *x = 0.0);
            let column = &mut state_couplings[j];
            column.clear();
            for &e in with_state.iter() {
                w[e] = 1.0 / (1.0 - hs * jac[e].xx);
                let p = self.elements[e].ports();
                let mut c =
                    StateCoupling { x: 2 * nb + e, n: p.n, body: p.body, gain: hs * w[e], ..StateCoupling::default() };
                for k in 0..p.n {
                    c.push[k] = hs * hs * jac[e].wx[k] * w[e];
                    c.pull[k] = jac[e].xw[k];
                }
                column.push(c);
            }
        }
        // The body matrix of every column (substep hs = h/(j + 1)), stamped in one pass over
        // the elements.
        for lu in &mut lus[..order] {
            lu.clear();
            for b in 0..nb {
                lu.add_at(diag[b], self.inertia[b]);
            }
        }
        for (e, el) in self.elements.iter().enumerate() {
            let p = el.ports();
            let jac = &jac[e];
            for (j, lu) in lus[..order].iter_mut().enumerate() {
                let hs = h / (j + 1) as f64;
                let wgt = wgt[j * ne + e];
                for k in 0..p.n {
                    for l in 0..p.n {
                        let a = jac.ww[k][l] + hs * jac.wx[k] * wgt * jac.xw[l];
                        if a != 0.0 {
                            lu.add_at(stamp[e][k][l], -hs * a);
                        }
                    }
                }
            }
        }
        // Factor the columns' matrices, two at a time.
        for pair in lus[..order].chunks_mut(2) {
            let r = match pair {
                [a, b] => SparseLu::factor_pair(a, b),
                [a] => a.factor(),
                _ => Ok(()),
            };
            if r.is_err() {
                frozen.left = 0;
                return r;
            }
        }
        self.ws.factored = true;
        Ok(())
    }

    /// The extrapolated linearly implicit Euler step from `y` with `ws.f0` = f(y), the kept
    /// Jacobians and their factorised column matrices.
    fn implicit_step(&mut self, h: f64, order: usize) -> Result<(), String> {
        let nb = self.bodies.len();
        let Workspace { lus, table, y0, yk, f, f0, rhs, k2, state_couplings, power_mid, rate, .. } = &mut self.ws;
        y0.copy_from_slice(&self.y);
        for j in 0..order {
            let n_sub = (j + 1) as f64;
            let hs = h / n_sub;
            // n_sub linearly implicit Euler substeps from y0; the first one from f0 = f(y0).
            yk.copy_from_slice(y0);
            for i in 0..(j + 1) {
                let fk: &[f64] = if i == 0 {
                    f0
                } else if j == 1 {
                    // The half step of the two-substep column: its power integrates the work
                    // (midpoint rule), its rates are the step's.
                    Self::derivatives(&self.elements, &self.inv_inertia, self.time, yk, f, power_mid);
                    rate.copy_from_slice(&f[..nb]);
                    f
                } else {
                    Self::derivatives(&self.elements, &self.inv_inertia, self.time, yk, f, k2);
                    f
                };
                for b in 0..nb {
                    rhs[b] = hs * fk[b] * self.inertia[b];
                }
                let column = &state_couplings[j];
                for c in column {
                    let dx = fk[c.x];
                    for k in 0..c.n {
                        rhs[c.body[k]] += c.push[k] * dx;
                    }
                }
                lus[j].solve(rhs);
                for c in column {
                    let mut coupled = fk[c.x];
                    for k in 0..c.n {
                        coupled += c.pull[k] * rhs[c.body[k]];
                    }
                    yk[c.x] += c.gain * coupled;
                }
                for b in 0..nb {
                    let dw = rhs[b];
                    yk[nb + b] += hs * (yk[b] + dw);
                    yk[b] += dw;
                }
            }
            table[j].copy_from_slice(yk);
            // Aitken–Neville: the error of implicit Euler is a series in h, n_j = j + 1.
            for k in (0..j).rev() {
                // 1/(n_j/n_k − 1), multiplied rather than divided by (exactly 1 for order 2).
                let c = 1.0 / ((j + 1) as f64 / (k + 1) as f64 - 1.0);
                let (lo, hi) = table.split_at_mut(k + 1);
                let (tk, tk1) = (&mut lo[k], &hi[0]);
                for (a, &b) in tk.iter_mut().zip(tk1.iter()) {
                    *a = b + (b - *a) * c;
                }
            }
            // table[0] now holds the value extrapolated from all j + 1 substep counts.
        }
        self.y.copy_from_slice(&table[0]);
        Ok(())
    }

    fn rk4_step(&mut self, h: f64) {
        let ns = self.y.len();
        let t = self.time;
        let ws = &mut self.ws;
        ws.y0.copy_from_slice(&self.y);
        // k1 = f(y0) was evaluated at the start of the step.
        for i in 0..ns {
            ws.yk[i] = ws.y0[i] + 0.5 * h * ws.k1[i];
        }
        Self::derivatives(&self.elements, &self.inv_inertia, t + 0.5 * h, &ws.yk, &mut ws.k2, &mut ws.f);
        for i in 0..ns {
            ws.yk[i] = ws.y0[i] + 0.5 * h * ws.k2[i];
        }
        Self::derivatives(&self.elements, &self.inv_inertia, t + 0.5 * h, &ws.yk, &mut ws.k3, &mut ws.f);
        for i in 0..ns {
            ws.yk[i] = ws.y0[i] + h * ws.k3[i];
        }
        Self::derivatives(&self.elements, &self.inv_inertia, t + h, &ws.yk, &mut ws.k4, &mut ws.f);
        for i in 0..ns {
            self.y[i] = ws.y0[i] + h / 6.0 * (ws.k1[i] + 2.0 * ws.k2[i] + 2.0 * ws.k3[i] + ws.k4[i]);
        }
    }
}
