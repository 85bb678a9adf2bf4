//! One cylinder's torque: the model all cylinders share ([`CylinderModel`]: map, friction,
//! oscillating mass, fuel-speed filter) and the cylinder as a network element on its crank
//! throw ([`CylinderElement`], `Block::Cylinder`).

use super::cylinder_map::CylinderMap;
use super::kinematics::Geometry;
use crate::engine::EngineMap;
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
    /// Torque of one cylinder at cycle angle θ, speed ω, fuel speed ω_f, throttle u (N·m).
    #[inline]
    pub fn torque_filtered(&self, theta: f64, w: f64, w_fuel: f64, u: f64) -> f64 {
        let n = self.n_cyl as f64;
        let load = self.engine.fuel_torque(w_fuel, u) / n;
        self.map.torque_at(theta, load) + self.engine.friction_torque(w) / n
            - self.m_osc * w * w * self.geometry.dx(theta) * self.geometry.ddx(theta)
    }
    /// Torque at steady speed (ω_f = ω) (N·m).
    #[inline]
    pub fn torque(&self, theta: f64, w: f64, u: f64) -> f64 {
        self.torque_filtered(theta, w, w, u)
    }
    /// ∂T_cyl/∂ω (N·m·s/rad) at fixed fuel speed.
    #[inline]
    pub fn dtorque_dw(&self, theta: f64, w: f64, _w_fuel: f64, _u: f64) -> f64 {
        let n = self.n_cyl as f64;
        self.engine.dfriction_torque_dw(w) / n
            - 2.0 * self.m_osc * w * self.geometry.dx(theta) * self.geometry.ddx(theta)
    }
    /// ∂T_cyl/∂ω_f (N·m·s/rad).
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
    /// The cylinder torque at a state (N·m); `s.x` is the fuel speed ω_f.
    pub fn torque(&self, s: &ElemState) -> f64 {
        let (theta, w) = self.angle_rate(s);
        self.model.torque_filtered(theta, w, s.x, self.throttle)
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
        let t = self.model.torque_filtered(theta, w, s.x, self.throttle);
        for k in 0..self.ports.n {
            out.torque[k] = self.ports.gain[k] * t;
        }
        out.dx = (w - s.x) / self.model.fuel_filter_time;
    }
    fn jacobian(&self, s: &ElemState, jac: &mut ElemJac) {
        let (theta, w) = self.angle_rate(s);
        let d = self.model.dtorque_dw(theta, w, s.x, self.throttle);
        let dx = self.model.dtorque_dw_fuel(theta, s.x, self.throttle);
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
    /// The ports, the phase and the throttle (the model is shared and never changes).
    fn copy_state_from(&mut self, src: &CylinderElement) {
        self.ports = src.ports;
        self.phase = src.phase;
        self.throttle = src.throttle;
    }
}
