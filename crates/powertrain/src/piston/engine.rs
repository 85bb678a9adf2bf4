//! The assembled piston engine ([`PistonEngine`]): damper ring, crank throws, flywheel, the
//! cylinder elements, the throws' friction couplings and the starter as one network, its
//! running state (stall and start), its outputs, and its interface to the Dynamometer block
//! ([`DynoEngine`]).

use super::config::PistonConfig;
use super::cylinder::{CylinderElement, CylinderModel};
use super::params::PARAMS;
use crate::dynamometer::DynoEngine;
use crate::engine::{EngineEvent, RunState, StallParams};
use crate::solver::{BodyId, Coupling, ElementId, Method, Network, NetworkBuilder, Ports};
use std::f64::consts::PI;
use std::sync::Arc;

/// A whole piston engine: damper ring, crank throws, flywheel, cylinders.
#[derive(Clone, Debug)]
pub struct PistonEngine {
    /// A network of cylinder elements only: the block sits below `crate::elements`.
    net: Network<CylinderElement>,
    damper: BodyId,
    throws: Vec<BodyId>,
    flywheel: BodyId,
    /// The cylinder elements, in cylinder order.
    cylinders: Vec<ElementId>,
    sections: Vec<ElementId>,
    damper_spring: ElementId,
    /// The Coulomb friction of each throw (a friction coupling to the ground).
    frictions: Vec<ElementId>,
    /// The starter's torque on the flywheel.
    starter: ElementId,
    load: ElementId,
    throttle: f64,
    j_total: f64,
    model: Arc<CylinderModel>,
    stall: StallParams,
    /// Stalls and starts not yet taken ([`Self::take_events`]), with their times (s).
    events: Vec<(f64, EngineEvent)>,
}

/// How many stalls and starts [`PistonEngine`] keeps until they are taken (more are dropped).
const EVENT_CAPACITY: usize = 16;

impl PistonEngine {
    pub fn new(cfg: &PistonConfig, w_start: f64, internal_step: f64, method: Method) -> Result<PistonEngine, String> {
        let chk = |n: &str, v: f64| crate::params::spec(PARAMS, n).check(v);
        for (n, v) in [
            ("m_osc", cfg.m_osc),
            ("J_throw", cfg.j_throw),
            ("J_damper", cfg.j_damper),
            ("J_flywheel", cfg.j_flywheel),
            ("c_crank", cfg.c_crank),
            ("k_crank", cfg.k_crank),
            ("c_flywheel", cfg.c_flywheel),
            ("k_flywheel", cfg.k_flywheel),
            ("c_damper", cfg.c_damper),
            ("k_damper", cfg.k_damper),
            ("w_start", w_start),
        ] {
            chk(n, v)?;
        }
        cfg.stall.validate()?;
        let delays = cfg.layout.firing_delays()?;
        let model = Arc::new(cfg.cylinder_model()?);
        let mut b = NetworkBuilder::new();
        let damper = b.body("damper ring", cfg.j_damper, w_start, 0.0);
        let throws: Vec<BodyId> = (0..cfg.layout.throw_angles.len())
            .map(|k| b.body(&format!("throw {}", k + 1), cfg.j_throw, w_start, 0.0))
            .collect();
        let flywheel = b.body("flywheel", cfg.j_flywheel, w_start, 0.0);
        let damper_spring =
            b.spring("damper", Ports::two(damper, 1.0, throws[0], -1.0), cfg.c_damper, cfg.k_damper, 0.0);
        let mut sections = Vec::new();
        for k in 0..throws.len() {
            let (next, c, d) = if k + 1 < throws.len() {
                (throws[k + 1], cfg.c_crank, cfg.k_crank)
            } else {
                (flywheel, cfg.c_flywheel, cfg.k_flywheel)
            };
            sections.push(b.spring(
                &format!("crank section {}", k + 1),
                Ports::two(throws[k], 1.0, next, -1.0),
                c,
                d,
                0.0,
            ));
        }
        let mut cylinders = Vec::new();
        for (c, place) in cfg.layout.cylinders.iter().enumerate() {
            let el = CylinderElement {
                ports: Ports::one(throws[place.throw], 1.0),
                model: model.clone(),
                phase: 2.0 * PI - delays[c],
                throttle: 0.0,
                run: RunState::RUNNING,
            };
            // Own state: the fuel speed, starting at the initial speed.
            cylinders.push(b.block(&format!("cylinder {}", c + 1), el, w_start));
        }
        // The Coulomb part of the friction, shared by the throws as their cylinders.
        let n_cyl = cfg.layout.cylinders.len() as f64;
        let mut frictions = Vec::new();
        for (k, &throw) in throws.iter().enumerate() {
            let share = cfg.layout.cylinders.iter().filter(|p| p.throw == k).count() as f64 / n_cyl;
            let mut c = Coupling::friction(Ports::one(throw, 1.0));
            let cap = share * model.coulomb_friction();
            c.set_capacity(cap, cap);
            frictions.push(b.coupling(&format!("throw {} friction", k + 1), c));
        }
        let starter = b.torque("starter", Ports::one(flywheel, 1.0));
        let load = b.torque("T_out", Ports::one(flywheel, -1.0));
        let net = b.build(internal_step, method)?;
        let mut e = PistonEngine {
            net,
            damper,
            throws,
            flywheel,
            cylinders,
            sections,
            damper_spring,
            frictions,
            starter,
            load,
            throttle: 0.0,
            j_total: cfg.total_inertia(),
            model,
            stall: cfg.stall,
            events: Vec::with_capacity(EVENT_CAPACITY),
        };
        e.update_running();
        e.events.clear();
        e.net.settle_modes();
        Ok(e)
    }

    /// The default V8 diesel at `w_start` with the default internal step (5e-5 s).
    pub fn default_v8(w_start: f64) -> Result<PistonEngine, String> {
        PistonEngine::new(&PistonConfig::default_v8(), w_start, 5e-5, Method::Implicit { order: 2 })
    }

    pub fn model(&self) -> &CylinderModel {
        &self.model
    }
    pub fn n_cylinders(&self) -> usize {
        self.cylinders.len()
    }
    /// Cylinder c (0-based) as it sits in the network.
    pub fn cylinder(&self, c: usize) -> &CylinderElement {
        self.net.block(self.cylinders[c]).expect("cylinder elements are block elements")
    }
    /// The network ids of the cylinder elements.
    pub fn cylinder_elements(&self) -> &[ElementId] {
        &self.cylinders
    }
    pub fn network(&self) -> &Network<CylinderElement> {
        &self.net
    }
    pub fn throttle(&self) -> f64 {
        self.throttle
    }
    pub fn flywheel_body(&self) -> BodyId {
        self.flywheel
    }
    pub fn throw_bodies(&self) -> &[BodyId] {
        &self.throws
    }
    pub fn damper_body(&self) -> BodyId {
        self.damper
    }
    pub fn damper_element(&self) -> ElementId {
        self.damper_spring
    }
    pub fn section_elements(&self) -> &[ElementId] {
        &self.sections
    }
    pub fn load_element(&self) -> ElementId {
        self.load
    }
    /// Flywheel speed (rad/s).
    pub fn speed(&self) -> f64 {
        self.net.speed(self.flywheel)
    }
    /// Flywheel angle (rad).
    pub fn angle(&self) -> f64 {
        self.net.angle(self.flywheel)
    }
    /// Torque of the last crank section into the flywheel (N·m).
    pub fn crank_torque(&self) -> f64 {
        self.net.element_eval(*self.sections.last().unwrap()).torque[1]
    }
    /// Power into the flywheel (W).
    pub fn power(&self) -> f64 {
        self.crank_torque() * self.speed()
    }
    /// Sum of the cylinder torques at the current state, their friction included (N·m): the
    /// cylinder elements and the throws' friction couplings.
    pub fn cylinder_torque_sum(&self) -> f64 {
        (0..self.cylinders.len()).map(|c| self.cylinder_torque(c)).sum::<f64>() + self.coulomb_friction_torque()
    }
    /// Torque of cylinder element c (0-based) at the current state (N·m): gas, oscillating
    /// masses and the speed-dependent rest of its friction share (without the Coulomb part,
    /// which its throw's friction coupling gives).
    pub fn cylinder_torque(&self, c: usize) -> f64 {
        self.net.element_eval(self.cylinders[c]).torque[0]
    }
    /// The torque of the throws' friction couplings on the crank now (N·m, the Coulomb part of
    /// the friction: −F_0 while turning forwards, up to ±F_0 holding it at standstill).
    pub fn coulomb_friction_torque(&self) -> f64 {
        self.frictions.iter().map(|&e| self.net.element_eval(e).torque[0]).sum()
    }
    /// The network ids of the throws' friction couplings, front to rear.
    pub fn friction_elements(&self) -> &[ElementId] {
        &self.frictions
    }
    /// The network id of the starter's torque on the flywheel.
    pub fn starter_element(&self) -> ElementId {
        self.starter
    }
    /// The starter's torque on the flywheel now (N·m; zero unless cranking).
    pub fn starter_torque(&self) -> f64 {
        self.net.element_eval(self.starter).torque[0]
    }
    /// The stall and start parameters.
    pub fn stall_params(&self) -> &StallParams {
        &self.stall
    }
    /// The running state (the same in every cylinder).
    pub fn run_state(&self) -> RunState {
        self.cylinder(0).run
    }
    /// Whether the engine runs (fuels its cylinders).
    pub fn running(&self) -> bool {
        self.run_state().running
    }
    /// Engages the starter while `on` (and the engine stopped).
    pub fn set_start(&mut self, on: bool) {
        let mut s = self.run_state();
        s.set_start(on);
        self.set_run_state(s);
    }
    /// Stops the engine at once (the fuel cut off, as a driver turns the key off); the
    /// starter is released.
    pub fn stop(&mut self) {
        if self.running() {
            self.set_run_state(RunState { running: false, armed: false, cranking: false });
            self.push_event(EngineEvent::Stall);
        }
    }
    /// The stalls and starts since the last call, each with its time (s, the network's time
    /// at the end of the internal step it happened in), in order.
    pub fn take_events(&mut self, mut f: impl FnMut(f64, EngineEvent)) {
        for &(t, e) in &self.events {
            f(t, e);
        }
        self.events.clear();
    }
    fn set_run_state(&mut self, s: RunState) {
        for &e in &self.cylinders {
            if let Some(c) = self.net.block_mut(e) {
                c.run = s;
            }
        }
    }
    fn push_event(&mut self, e: EngineEvent) {
        if self.events.len() < EVENT_CAPACITY {
            self.events.push((self.net.time(), e));
        }
    }
    /// Stalls or starts the engine from the flywheel speed at the end of a step.
    fn update_running(&mut self) {
        let before = self.run_state();
        let mut s = before;
        let event = s.update(self.speed(), &self.stall);
        if s != before {
            self.set_run_state(s);
        }
        if let Some(e) = event {
            self.push_event(e);
        }
    }
    /// The fuel speed ω_f of cylinder c (rad/s).
    pub fn fuel_speed(&self, c: usize) -> f64 {
        self.net.element_state(self.cylinders[c])
    }
    pub fn total_inertia(&self) -> f64 {
        self.j_total
    }
    pub fn set_step_size(&mut self, h: f64) {
        self.net.set_step_size(h);
    }
    /// The network, for saving and restoring its state (FMU state).
    pub fn network_mut(&mut self) -> &mut Network<CylinderElement> {
        &mut self.net
    }
    /// Sets every body to speed `w` (the twists are kept; the fuel speeds follow within τ_f,
    /// the network offers no setter for an element's own state).
    pub fn set_all_speeds(&mut self, w: f64) {
        for b in 0..self.net.n_bodies() {
            self.net.set_speed(b, w);
        }
    }
    /// Sets the throttle of every cylinder (also done by [`Self::advance`]).
    pub fn set_throttle(&mut self, u: f64) {
        self.throttle = u;
        for &e in &self.cylinders {
            if let Some(c) = self.net.block_mut(e) {
                c.throttle = u;
            }
        }
    }
    /// Sets the load torque at the flywheel (also done by [`Self::advance`]).
    pub fn set_load_torque(&mut self, t: f64) {
        self.net.set_torque(self.load, t);
    }

    /// Advances by `substeps` internal steps with throttle and load torque held. The starter's
    /// torque is held over each internal step at its value at the step's start; the engine
    /// stalls or starts at internal-step ends. A failed step leaves the engine as before the
    /// first.
    pub fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> crate::error::Result<()> {
        self.set_throttle(throttle);
        self.net.set_torque(self.load, load_torque);
        self.net.save_undo();
        let n_events = self.events.len();
        for _ in 0..substeps {
            let s = self.run_state();
            let t_start = if s.cranking { self.stall.starter_torque(self.speed()).0 } else { 0.0 };
            self.net.set_torque(self.starter, t_start);
            if let Err(e) = self.net.step() {
                self.net.undo();
                self.events.truncate(n_events);
                return Err(e);
            }
            self.update_running();
        }
        Ok(())
    }
}

impl DynoEngine for PistonEngine {
    fn flange_speed(&self) -> f64 {
        self.speed()
    }
    fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> crate::error::Result<()> {
        PistonEngine::advance(self, throttle, load_torque, substeps)
    }
    fn step_size(&self) -> f64 {
        self.net.step_size()
    }
    fn total_inertia(&self) -> f64 {
        self.j_total
    }
    fn set_all_speeds(&mut self, w: f64) {
        PistonEngine::set_all_speeds(self, w);
    }
    fn torque_hint(&self, w: f64, throttle: f64) -> f64 {
        self.model().engine.torque(w, throttle)
    }
}
