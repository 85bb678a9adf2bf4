//! One cylinder's torque: the model all cylinders share ([`CylinderModel`]: map, friction,
//! oscillating mass, fuel-speed filter) and the cylinder as a network element on its crank
//! throw ([`CylinderElement`], `Block::Cylinder`).

use super::cylinder_map::CylinderMap;
use super::kinematics::Geometry;
use crate::engine::{EngineMap, RunState};
use crate::solver::{BlockElement, ElemEval, ElemJac, ElemState, ElementPhysics, Ports};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// What all cylinders of an engine share.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CylinderModel {
    pub map: CylinderMap,
    /// The engine curves and governors (the fuelled torque and the friction).
    pub engine: EngineMap,
    pub geometry: Geometry,
    /// Oscillating mass per cylinder (kg).
    pub m_osc: f64,
    pub n_cyl: usize,
    /// Time constant τ_f of the fuel-speed filter (s).
    pub fuel_filter_time: f64,
}

impl CylinderModel {
    /// Torque of one cylinder at cycle angle θ, speed ω, fuel speed ω_f, throttle u (N·m),
    /// fuelled (the engine runs): the gas and oscillating-mass torque plus its share of the
    /// whole friction, Coulomb part included ([`Self::friction`]).
    #[inline]
    pub fn torque_filtered(&self, theta: f64, w: f64, w_fuel: f64, u: f64) -> f64 {
        self.gas_torque(theta, w, w_fuel, u, true) + self.friction(w) / self.n_cyl as f64
    }
    /// Torque at steady speed (ω_f = ω) (N·m), fuelled.
    #[inline]
    pub fn torque(&self, theta: f64, w: f64, u: f64) -> f64 {
        self.torque_filtered(theta, w, w, u)
    }
    /// The gas and oscillating-mass torque of one cylinder (N·m): M(θ, L) with the load L of
    /// the fuel when `fuelled`, else the motored row (L = 0: compression and expansion only,
    /// zero mean over a cycle), minus m_osc·ω²·x'·x''. No friction.
    #[inline]
    pub fn gas_torque(&self, theta: f64, w: f64, w_fuel: f64, u: f64, fuelled: bool) -> f64 {
        let load = if fuelled { self.engine.fuel_torque(w_fuel, u) / self.n_cyl as f64 } else { 0.0 };
        self.map.torque_at(theta, load) - self.m_osc * w * w * self.geometry.dx(theta) * self.geometry.ddx(theta)
    }
    /// The Coulomb part of the engine's friction F_0 = −T_min(0) (N·m, whole engine, ≥ 0): the
    /// motoring torque at zero speed, which the friction couplings of the crank throws give
    /// (static and kinetic).
    #[inline]
    pub fn coulomb_friction(&self) -> f64 {
        -self.engine.motoring_torque(0.0)
    }
    /// The engine's friction torque (N·m, whole engine), odd in the speed so that it always
    /// opposes the rotation: −sign(ω)·F(|ω|) with F(|ω|) = −T_min(|ω|) + b·|ω| (for ω > 0 the
    /// Engine block's zero-fuel torque T_min(ω) − b·ω). Discontinuous at ω = 0 by the Coulomb
    /// part F_0, which in the network is the throws' friction couplings.
    #[inline]
    pub fn friction(&self, w: f64) -> f64 {
        let f = -self.engine.motoring_torque(w.abs()) + self.engine.viscous * w.abs();
        if w > 0.0 {
            -f
        } else if w < 0.0 {
            f
        } else {
            0.0
        }
    }
    /// The speed-dependent rest of the friction beyond its Coulomb part, T_r(ω) =
    /// friction(ω) + sign(ω)·F_0 = sign(ω)·(T_min(|ω|) − T_min(0)) − b·ω (N·m, whole engine),
    /// continuous through ω = 0 (zero there), and its derivative.
    #[inline]
    pub fn friction_rest(&self, w: f64) -> (f64, f64) {
        let e = &self.engine;
        let a = w.abs();
        let sign = if w > 0.0 {
            1.0
        } else if w < 0.0 {
            -1.0
        } else {
            0.0
        };
        let t = sign * (e.motoring_torque(a) - e.motoring_torque(0.0)) - e.viscous * w;
        (t, crate::engine::interp_slope(&e.motoring, a) - e.viscous)
    }
    /// The torque of one cylinder element on its throw (N·m): the gas torque and its share of
    /// [`Self::friction_rest`] (the Coulomb part is the throw's friction coupling).
    #[inline]
    pub fn element_torque(&self, theta: f64, w: f64, w_fuel: f64, u: f64, fuelled: bool) -> f64 {
        self.gas_torque(theta, w, w_fuel, u, fuelled) + self.friction_rest(w).0 / self.n_cyl as f64
    }
    /// ∂(element torque)/∂ω (N·m·s/rad) at fixed fuel speed.
    #[inline]
    pub fn dtorque_dw(&self, theta: f64, w: f64, _w_fuel: f64, _u: f64) -> f64 {
        let n = self.n_cyl as f64;
        self.friction_rest(w).1 / n - 2.0 * self.m_osc * w * self.geometry.dx(theta) * self.geometry.ddx(theta)
    }
    /// ∂T_cyl/∂ω_f (N·m·s/rad) of a fuelled cylinder.
    #[inline]
    pub fn dtorque_dw_fuel(&self, theta: f64, w_fuel: f64, u: f64) -> f64 {
        let n = self.n_cyl as f64;
        let load = self.engine.fuel_torque(w_fuel, u) / n;
        self.map.dtorque_dload(theta, load) * self.engine.dfuel_torque_dw(w_fuel, u) / n
    }
}

mod arc_serde {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};
    use std::sync::Arc;
    pub fn serialize<S: Serializer, T: Serialize>(v: &Arc<T>, s: S) -> Result<S::Ok, S::Error> {
        T::serialize(v, s)
    }
    pub fn deserialize<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Arc<T>, D::Error> {
        T::deserialize(d).map(Arc::new)
    }
}

/// One cylinder as a network element on its crank-throw body: τ = g·T_cyl(g·φ + phase, g·ω,
/// x, u), with its own state x = ω_f the filtered speed the fuel metering sees
/// (dx/dt = (g·ω − x)/τ_f; start it at the initial speed).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CylinderElement {
    pub ports: Ports,
    #[serde(with = "arc_serde")]
    pub model: Arc<CylinderModel>,
    /// Cycle angle at throw angle 0: 2π − δ_c (rad).
    pub phase: f64,
    /// Throttle u ∈ [0, 1], set each step.
    pub throttle: f64,
    /// The engine's running state, the same in every cylinder: a running engine fuels its
    /// cylinders; a stopped one's cylinders only compress and expand their charge.
    pub run: RunState,
}

impl CylinderElement {
    #[inline]
    fn angle_rate(&self, s: &ElemState) -> (f64, f64) {
        let p = &self.ports;
        let mut phi = 0.0;
        let mut w = 0.0;
        for k in 0..p.n {
            phi += p.gain[k] * s.phi[p.body[k]];
            w += p.gain[k] * s.w[p.body[k]];
        }
        (phi + self.phase, w)
    }
    /// The element's torque at a state (N·m, without the Coulomb friction of the throw's
    /// coupling); `s.x` is the fuel speed ω_f.
    pub fn torque(&self, s: &ElemState) -> f64 {
        let (theta, w) = self.angle_rate(s);
        self.model.element_torque(theta, w, s.x, self.throttle, self.run.running)
    }
}

impl ElementPhysics for CylinderElement {
    fn ports(&self) -> &Ports {
        &self.ports
    }
    fn has_state(&self) -> bool {
        true
    }
    fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        let (theta, w) = self.angle_rate(s);
        let t = self.model.element_torque(theta, w, s.x, self.throttle, self.run.running);
        for k in 0..self.ports.n {
            out.torque[k] = self.ports.gain[k] * t;
        }
        out.dx = (w - s.x) / self.model.fuel_filter_time;
    }
    fn jacobian(&self, s: &ElemState, jac: &mut ElemJac) {
        let (theta, w) = self.angle_rate(s);
        let d = self.model.dtorque_dw(theta, w, s.x, self.throttle);
        let dx = if self.run.running { self.model.dtorque_dw_fuel(theta, s.x, self.throttle) } else { 0.0 };
        let tf = self.model.fuel_filter_time;
        let p = &self.ports;
        for k in 0..p.n {
            for l in 0..p.n {
                jac.ww[k][l] = p.gain[k] * d * p.gain[l];
            }
            jac.wx[k] = p.gain[k] * dx;
            jac.xw[k] = p.gain[k] / tf;
        }
        jac.xx = -1.0 / tf;
    }
}

impl BlockElement for CylinderElement {
    fn kind(&self) -> &'static str {
        "cylinder"
    }
    /// The ports, the phase, the throttle and the running state (the model is shared and never
    /// changes).
    fn copy_state_from(&mut self, src: &CylinderElement) {
        self.ports = src.ports;
        self.phase = src.phase;
        self.throttle = src.throttle;
        self.run = src.run;
    }
}
