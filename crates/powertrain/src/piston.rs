//! Piston engine block (paper §2.3 "Piston", after Kučera & Píštěk, "Virtual Diesel Engine in
//! Simulink", article (6)): the torque of every cylinder over its 720° working cycle from a
//! torque map, the cylinders phased by the firing order and the crank offsets, each crank
//! throw a body joined to the next by crank-shaft stiffness (the Shaft block, eq. 1), a
//! torsional damper (a ring inertia on a spring–damper at the crank nose) and a flywheel.
//!
//! ## Cylinder torque (per cylinder, on its crank-throw body)
//!
//! ```text
//!   T_cyl(θ, ω, ω_f, u) = M(θ, L) + (T_min(ω) − b·ω)/n_cyl − m_osc·ω²·x'(θ)·x''(θ)
//!   L(ω_f, u)      = u_eff(ω_f, u)·(T_max(ω_f) − T_min(ω_f))/n_cyl   (indicated mean torque)
//!   τ_f·dω_f/dt    = ω − ω_f                                          (fuel-speed filter)
//!   θ              = φ_throw + 2π − δ_c   (mod 4π)                   (cycle angle)
//! ```
//!
//! - ω_f: the speed the fuel metering (and its governors) sees, a first-order low-pass of the
//!   throw speed with time constant τ_f (default 0.02 s). The fuel per cycle of a real engine is
//!   set per injection, not by the speed ripple within the cycle; without the filter the fuel
//!   would follow the firing ripple and bias the cycle mean. It is the element's own state.
//!
//! - M(θ, L): the gas-torque map, a table over the cycle angle θ ∈ [0, 4π) (uniform grid,
//!   periodic linear interpolation) for a set of loads; the load coordinate of a row is its
//!   cycle-mean torque (N·m), and rows are interpolated linearly in L (held outside the rows).
//!   Hence the cycle mean of M(·, L) is exactly L, and at constant speed the cycle mean of the
//!   whole engine is `T_min + u_eff·(T_max − T_min) − b·ω`: the Engine block's torque
//!   ([`crate::engine`]) with the same map, governors included. At the flywheel the mean is
//!   lower by the power the crank, damper and flywheel-section damping dissipate from the
//!   torsional vibration, divided by the speed (0.03–0.4 % for the default V8).
//! - The friction (the Engine block's motoring curve and b) is shared equally by the cylinders.
//! - The oscillating-mass torque −m_osc·ω²·x'·x'' is the constant-speed form of the inertia
//!   force of piston, pin, rings and the oscillating part of the rod (m_osc) acting through
//!   the slider-crank (virtual work: T·dθ = F·dx); it has zero cycle mean. The variable-inertia
//!   term −m_osc·x'²·dω/dt is neglected (standard first approximation).
//! - Cycle angle θ: 0 = TDC of gas exchange, intake 0…π, compression π…2π, firing TDC at 2π,
//!   expansion 2π…3π, exhaust 3π…4π. φ_throw is the angle of the cylinder's throw body; the
//!   engine's crank angle φ = 0 is the TDC of the first cylinder of the firing order, and δ_c
//!   is cylinder c's firing delay (crank angle after the first cylinder fires).
//!
//! ## Slider-crank kinematics (r = stroke/2, l rod length, λ = r/l)
//!
//! ```text
//!   x(θ)  = r·(1 − cos θ) + l·(1 − s),     s = √(1 − λ²·sin²θ)        (piston from TDC)
//!   x'(θ) = r·sin θ·(1 + λ·cos θ/s)
//!   x''(θ)= r·cos θ + r·λ·(cos 2θ/s + λ²·sin²θ·cos²θ/s³)
//!   V(θ)  = V_c + A·x(θ),   A = π·B²/4,   V_c = A·stroke/(ε − 1)
//! ```
//!
//! ## Default map: a documented single-zone gas-pressure model ([`GasModel`])
//!
//! Intake and exhaust strokes at the boost pressure p_in (no pumping loop); inlet valve closes
//! and exhaust valve opens at BDC (θ = π, 3π; instantaneous blow-down to p_in). Between them the
//! first law with a polytropic exponent n standing for the heat loss, and a Wiebe heat release
//! of Q per cycle (Heywood, *Internal Combustion Engine Fundamentals*, 1988, §9.2 / §14.4):
//!
//! ```text
//!   dp/dθ = −n·p/V·dV/dθ + (n − 1)/V·Q·dx_b/dθ
//!   x_b(θ) = 1 − exp(−a·((θ − θ_soc)/Δθ)^(m+1))    for θ ≥ θ_soc
//!   ⇒ p(θ) = p_in·(V_bdc/V)^n + Q·(n − 1)/V^n · ∫_{θ_soc}^{θ} V^(n−1)·dx_b      (exact)
//!   T_gas(θ) = (p(θ) − p_cc)·A·x'(θ)                                   (p_cc crankcase)
//! ```
//!
//! The pressure is linear in Q, so the gas torque is T_motored(θ) + Q·T_unit(θ); each load row
//! takes the Q that makes its cycle mean the row's load (`Q = (L − mean T_motored)/mean T_unit`;
//! the heat release per load point is scaled, the combustion phasing is the same at every
//! load). The rows span 0 … 1.05·max(T_max − T_min)/n_cyl of the engine curves, so the map
//! reproduces the Engine block's curve at every speed and load.
//!
//! ## Default V8 diesel ([`PistonConfig::default_v8`]) — assumptions, documented
//!
//! The paper's engine (2100 N·m at 1100 rpm, 325 kW at 1800 rpm) is a V8 diesel; its data are
//! not given. Assumed: bore 120 mm, stroke 140 mm (12.7 l, the Tatra T3 family), rod 240 mm,
//! ε = 17, boost 2.2 bar abs., n = 1.35, start of combustion 4° before TDC, duration 55°,
//! Wiebe a = 6.908, m = 1.5; oscillating mass 3 kg per cylinder. 90° V, cross-plane crank:
//! throws 1–4 at 0°, 90°, 270°, 180°; cylinder 2k−1 on throw k in bank A (0°), cylinder 2k on
//! throw k in bank B (90°); firing order 1-2-7-3-4-5-6-8 (every 90°; the cylinders' TDC
//! angles from the crank geometry are checked against it). Inertias (sum 3.5 kg·m², the
//! Engine block's J): throws 4 × 0.15, damper ring 0.3, flywheel 2.6 kg·m². Crank sections
//! 1.5 MN·m/rad, throw 4 – flywheel 2.0 MN·m/rad (damping 5 N·m·s/rad each); damper ring on
//! 0.4 MN·m/rad and 100 N·m·s/rad (a rubber damper tuned near the first mode, ≈ 190 Hz).
//!
//! FMU parameters ([`PARAMS`]): the geometry, the gas model, the inertias and stiffnesses; the
//! torque map is regenerated from them and from the Engine block's curves ([`crate::engine`]
//! `PARAMS`/`TABLE_PARAMS`) at instantiation. A measured map is a Rust-side option
//! ([`PistonConfig::map`], [`CylinderMap::from_rows`]); the layout is fixed to the V8 in the FMU
//! parameters (a Rust [`Layout`] for others).
//!
//! Bodies: damper ring, throw 1 … throw n (front to rear), flywheel. Sign convention as for the
//! Engine block: cylinder torques drive their throws, the load torque T_out resists at the
//! flywheel; a crank-section torque is positive when it carries torque rearwards.
//!
//! ## Network integration
//! [`CylinderElement`] implements [`ElementPhysics`] and [`BlockElement`] (a network's
//! `Block::Cylinder`, and the block element of the piston engine's own network):
//! τ = T_cyl, with ∂τ/∂ω, ∂τ/∂ω_f and the filter in the Jacobian (treated implicitly); the angle
//! dependence is explicit (evaluated at every substep), so keep the internal step ≲ 1° of crank
//! angle (the default 5e-5 s is 0.6° at 2100 rpm; the cycle mean converges in h, see the tests).

use crate::dynamometer::DynoEngine;
use crate::engine::{EngineMap, RPM};
use crate::math::{cos, exp, powf, sin, sin_cos};
use crate::params::{ParamSpec, SignalSpec};
use crate::solver::{
    BlockElement, BodyId, ElemEval, ElemJac, ElemState, ElementId, ElementPhysics, Method, Network, NetworkBuilder,
    Ports,
};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use std::sync::Arc;

const DEG: f64 = PI / 180.0;
const FOUR_PI: f64 = 4.0 * PI;

/// Cylinder and crank geometry (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Geometry {
    pub bore: f64,
    pub stroke: f64,
    pub rod: f64,
    pub compression_ratio: f64,
}

impl Geometry {
    pub fn crank_radius(&self) -> f64 {
        0.5 * self.stroke
    }
    pub fn lambda(&self) -> f64 {
        self.crank_radius() / self.rod
    }
    pub fn area(&self) -> f64 {
        0.25 * PI * self.bore * self.bore
    }
    /// Swept volume of one cylinder (m³).
    pub fn swept_volume(&self) -> f64 {
        self.area() * self.stroke
    }
    pub fn clearance_volume(&self) -> f64 {
        self.swept_volume() / (self.compression_ratio - 1.0)
    }
    /// Piston travel from TDC x(θ) (m).
    pub fn x(&self, theta: f64) -> f64 {
        let (r, l, lam) = (self.crank_radius(), self.rod, self.lambda());
        let s = (1.0 - lam * lam * sin(theta).powi(2)).sqrt();
        r * (1.0 - cos(theta)) + l * (1.0 - s)
    }
    /// dx/dθ (m/rad).
    #[inline]
    pub fn dx(&self, theta: f64) -> f64 {
        let (r, lam) = (self.crank_radius(), self.lambda());
        let (sn, cs) = sin_cos(theta);
        let s = (1.0 - lam * lam * sn * sn).sqrt();
        r * sn * (1.0 + lam * cs / s)
    }
    /// d²x/dθ² (m/rad²).
    #[inline]
    pub fn ddx(&self, theta: f64) -> f64 {
        let (r, lam) = (self.crank_radius(), self.lambda());
        let (sn, cs) = sin_cos(theta);
        let s = (1.0 - lam * lam * sn * sn).sqrt();
        r * cs + r * lam * ((cs * cs - sn * sn) / s + lam * lam * sn * sn * cs * cs / (s * s * s))
    }
    /// Cylinder volume V(θ) (m³).
    pub fn volume(&self, theta: f64) -> f64 {
        self.clearance_volume() + self.area() * self.x(theta)
    }
    fn validate(&self) -> Result<(), String> {
        for (n, v) in [
            ("bore", self.bore),
            ("stroke", self.stroke),
            ("rod", self.rod),
            ("compression_ratio", self.compression_ratio),
        ] {
            crate::params::spec(PARAMS, n).check(v)?;
        }
        if self.rod <= self.crank_radius() {
            return Err(format!(
                "piston: rod length {} m must exceed the crank radius {} m",
                self.rod,
                self.crank_radius()
            ));
        }
        Ok(())
    }
}

/// The single-zone gas-pressure model the default torque map is made from (see module doc).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GasModel {
    /// Intake (boost) and exhaust pressure p_in (Pa, absolute).
    pub p_intake: f64,
    /// Crankcase pressure p_cc under the piston (Pa).
    pub p_crankcase: f64,
    /// Polytropic exponent n of compression and expansion.
    pub n_poly: f64,
    /// Start of combustion relative to firing TDC (rad, negative before TDC).
    pub soc: f64,
    /// Combustion duration Δθ (rad).
    pub duration: f64,
    /// Wiebe efficiency parameter a (6.908: 99.9 % burnt at the end).
    pub wiebe_a: f64,
    /// Wiebe shape factor m.
    pub wiebe_m: f64,
}

impl Default for GasModel {
    fn default() -> Self {
        GasModel {
            p_intake: 2.2e5,
            p_crankcase: 1.0e5,
            n_poly: 1.35,
            soc: -4.0 * DEG,
            duration: 55.0 * DEG,
            wiebe_a: 6.908,
            wiebe_m: 1.5,
        }
    }
}

impl GasModel {
    /// Burnt fraction x_b at cycle angle θ (firing TDC at 2π).
    pub fn burnt_fraction(&self, theta: f64) -> f64 {
        let z = (theta - (2.0 * PI + self.soc)) / self.duration;
        if z <= 0.0 {
            0.0
        } else {
            1.0 - exp(-self.wiebe_a * powf(z, self.wiebe_m + 1.0))
        }
    }

    /// Motored pressure and the pressure per joule of heat released, sampled at the
    /// `n` uniform cycle angles θ_i = i·4π/n (Pa, Pa/J).
    pub fn pressure_parts(&self, g: &Geometry, n: usize) -> (Vec<f64>, Vec<f64>) {
        let np = self.n_poly;
        let v_bdc = g.volume(PI);
        let mut p_m = vec![0.0; n];
        let mut p_u = vec![0.0; n];
        let dth = FOUR_PI / n as f64;
        const SUB: usize = 16;
        let mut integral = 0.0; // ∫ V^(n−1) dx_b from IVC
        let mut prev_xb = self.burnt_fraction(PI);
        let mut prev_f = powf(g.volume(PI), np - 1.0);
        for (i, (pm, pu)) in p_m.iter_mut().zip(p_u.iter_mut()).enumerate() {
            let th = i as f64 * dth;
            if !(PI - 1e-12..3.0 * PI - 1e-12).contains(&th) {
                *pm = self.p_intake;
                *pu = 0.0;
                continue;
            }
            // Advance the heat-release integral from the previous sample to θ (midpoint in x_b).
            let th0 = (th - dth).max(PI);
            if th > PI + 1e-12 {
                for k in 1..=SUB {
                    let t = th0 + (th - th0) * k as f64 / SUB as f64;
                    let xb = self.burnt_fraction(t);
                    let f = powf(g.volume(t), np - 1.0);
                    integral += 0.5 * (f + prev_f) * (xb - prev_xb);
                    prev_xb = xb;
                    prev_f = f;
                }
            }
            let v = g.volume(th);
            *pm = self.p_intake * powf(v_bdc / v, np);
            *pu = (np - 1.0) * integral / powf(v, np);
        }
        (p_m, p_u)
    }

    fn validate(&self) -> Result<(), String> {
        for (n, v) in [
            ("p_intake", self.p_intake),
            ("p_crankcase", self.p_crankcase),
            ("n_poly", self.n_poly),
            ("soc", self.soc),
            ("burn_duration", self.duration),
            ("wiebe_a", self.wiebe_a),
            ("wiebe_m", self.wiebe_m),
        ] {
            crate::params::spec(PARAMS, n).check(v)?;
        }
        Ok(())
    }
}

/// A cylinder's torque map over the working cycle, per load.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CylinderMap {
    /// Angle points per cycle (uniform grid θ_i = i·4π/n_angle).
    pub n_angle: usize,
    /// Load coordinate of each row: its cycle-mean torque (N·m), strictly increasing.
    pub loads: Vec<f64>,
    /// Torque rows, row-major: `torque[k·n_angle + i]` = M(θ_i, `loads[k]`) (N·m).
    pub torque: Vec<f64>,
    /// Heat released per cycle for each row (J), when made by the gas model.
    pub heat_release: Vec<f64>,
}

impl CylinderMap {
    /// A map from user rows (each `n_angle` torques over one cycle, uniform from θ = 0 at the
    /// TDC of gas exchange); each row's load is its cycle mean, which must increase row by row.
    pub fn from_rows(rows: &[Vec<f64>]) -> Result<CylinderMap, String> {
        let n = rows.first().map(|r| r.len()).unwrap_or(0);
        if n < 8 {
            return Err(format!("cylinder map: each row needs at least 8 angle points, got {n}"));
        }
        let mut loads = Vec::with_capacity(rows.len());
        let mut torque = Vec::with_capacity(rows.len() * n);
        for (k, r) in rows.iter().enumerate() {
            if r.len() != n {
                return Err(format!("cylinder map: row {} has {} points, row 1 has {n}", k + 1, r.len()));
            }
            if r.iter().any(|v| !v.is_finite()) {
                return Err(format!("cylinder map: row {} holds a non-finite torque", k + 1));
            }
            let mean = r.iter().sum::<f64>() / n as f64;
            if let Some(&last) = loads.last() {
                if mean <= last {
                    return Err(format!(
                        "cylinder map: the cycle-mean torque must increase from row to row, row {} has {mean} after {last} N·m",
                        k + 1
                    ));
                }
            }
            loads.push(mean);
            torque.extend_from_slice(r);
        }
        Ok(CylinderMap { n_angle: n, loads, torque, heat_release: vec![] })
    }

    /// The map of the gas-pressure model for the given row loads (cycle-mean torques, N·m).
    pub fn from_gas_model(g: &Geometry, gas: &GasModel, loads: &[f64], n_angle: usize) -> Result<CylinderMap, String> {
        g.validate()?;
        gas.validate()?;
        let (p_m, p_u) = gas.pressure_parts(g, n_angle);
        let a = g.area();
        let dth = FOUR_PI / n_angle as f64;
        let t_m: Vec<f64> = (0..n_angle).map(|i| (p_m[i] - gas.p_crankcase) * a * g.dx(i as f64 * dth)).collect();
        let t_u: Vec<f64> = (0..n_angle).map(|i| p_u[i] * a * g.dx(i as f64 * dth)).collect();
        let mean_m = t_m.iter().sum::<f64>() / n_angle as f64;
        let mean_u = t_u.iter().sum::<f64>() / n_angle as f64;
        if mean_u <= 0.0 {
            return Err("gas model: the heat release produces no mean torque (check the combustion phasing)".into());
        }
        let mut rows = Vec::with_capacity(loads.len());
        let mut heat = Vec::with_capacity(loads.len());
        for &l in loads {
            let mut q = (l - mean_m) / mean_u;
            // The motored mean is zero analytically (same exponent both ways); allow roundoff.
            if q < 0.0 && (l - mean_m).abs() <= 1e-9 * (1.0 + mean_m.abs()) {
                q = 0.0;
            }
            if q < 0.0 {
                return Err(format!("gas model: load {l} N·m is below the motored mean torque {mean_m} N·m"));
            }
            heat.push(q);
            rows.push((0..n_angle).map(|i| t_m[i] + q * t_u[i]).collect::<Vec<f64>>());
        }
        let mut m = CylinderMap::from_rows(&rows)?;
        m.heat_release = heat;
        Ok(m)
    }

    /// Cylinder pressure (Pa) of the gas model at cycle angle θ and heat release q (J).
    pub fn model_pressure(g: &Geometry, gas: &GasModel, q: f64, n_angle: usize) -> Vec<f64> {
        let (p_m, p_u) = gas.pressure_parts(g, n_angle);
        p_m.iter().zip(&p_u).map(|(m, u)| m + q * u).collect()
    }

    #[inline]
    fn locate(&self, theta: f64, load: f64) -> (usize, usize, f64, usize, f64) {
        let n = self.n_angle;
        let pos = theta.rem_euclid(FOUR_PI) / FOUR_PI * n as f64;
        let i0 = (pos.floor() as usize).min(n - 1);
        let fa = (pos - i0 as f64).clamp(0.0, 1.0);
        let i1 = if i0 + 1 == n { 0 } else { i0 + 1 };
        let nl = self.loads.len();
        let (k, fl) = if nl == 1 || load <= self.loads[0] {
            (0, 0.0)
        } else if load >= self.loads[nl - 1] {
            (nl - 2, 1.0)
        } else {
            let mut k = 0;
            while k + 2 < nl && load >= self.loads[k + 1] {
                k += 1;
            }
            (k, (load - self.loads[k]) / (self.loads[k + 1] - self.loads[k]))
        };
        (i0, i1, fa, k, fl)
    }

    #[inline]
    fn row_at(&self, k: usize, i0: usize, i1: usize, fa: f64) -> f64 {
        let r = &self.torque[k * self.n_angle..(k + 1) * self.n_angle];
        r[i0] + fa * (r[i1] - r[i0])
    }

    /// M(θ, L) (N·m): periodic linear interpolation in θ, linear in L, held outside the rows.
    #[inline]
    pub fn torque_at(&self, theta: f64, load: f64) -> f64 {
        let (i0, i1, fa, k, fl) = self.locate(theta, load);
        if self.loads.len() == 1 {
            return self.row_at(0, i0, i1, fa);
        }
        let a = self.row_at(k, i0, i1, fa);
        let b = self.row_at(k + 1, i0, i1, fa);
        a + fl * (b - a)
    }

    /// ∂M/∂L at (θ, L) (0 outside the rows).
    #[inline]
    pub fn dtorque_dload(&self, theta: f64, load: f64) -> f64 {
        let nl = self.loads.len();
        if nl < 2 || load < self.loads[0] || load >= self.loads[nl - 1] {
            return 0.0;
        }
        let (i0, i1, fa, k, _) = self.locate(theta, load);
        (self.row_at(k + 1, i0, i1, fa) - self.row_at(k, i0, i1, fa)) / (self.loads[k + 1] - self.loads[k])
    }

    /// Cycle mean of row k (its load coordinate).
    pub fn row_mean(&self, k: usize) -> f64 {
        self.torque[k * self.n_angle..(k + 1) * self.n_angle].iter().sum::<f64>() / self.n_angle as f64
    }
}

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

/// Where a cylinder sits: its crank throw (0-based) and its bank angle (rad).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CylinderPlace {
    pub throw: usize,
    pub bank: f64,
}

/// Crank and cylinder layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Layout {
    /// Angular position of each throw at crank angle 0 (rad), front to rear.
    pub throw_angles: Vec<f64>,
    /// Cylinders 1..n (numbered as the firing order refers to them).
    pub cylinders: Vec<CylinderPlace>,
    /// Firing order (1-based cylinder numbers), equal firing intervals of 4π/n.
    pub firing_order: Vec<usize>,
}

impl Layout {
    /// The default V8: 90° V, cross-plane crank, firing order 1-2-7-3-4-5-6-8 (module doc).
    pub fn v8_crossplane() -> Layout {
        let throw_angles = vec![0.0, 90.0 * DEG, 270.0 * DEG, 180.0 * DEG];
        let cylinders =
            (0..8).map(|c| CylinderPlace { throw: c / 2, bank: if c % 2 == 0 { 0.0 } else { 90.0 * DEG } }).collect();
        Layout { throw_angles, cylinders, firing_order: vec![1, 2, 7, 3, 4, 5, 6, 8] }
    }

    /// An inline engine with the throws at the given angles (deg), one cylinder per throw.
    pub fn inline(throw_angles_deg: &[f64], firing_order: &[usize]) -> Layout {
        Layout {
            throw_angles: throw_angles_deg.iter().map(|a| a * DEG).collect(),
            cylinders: (0..throw_angles_deg.len()).map(|k| CylinderPlace { throw: k, bank: 0.0 }).collect(),
            firing_order: firing_order.to_vec(),
        }
    }

    /// Crank angle (mod 2π) at which cylinder c (0-based) is at a TDC: its throw points along
    /// its bank, bank − throw angle.
    pub fn tdc_angle(&self, c: usize) -> f64 {
        let p = self.cylinders[c];
        (p.bank - self.throw_angles[p.throw]).rem_euclid(2.0 * PI)
    }

    /// Firing delays δ_c (rad, 0-based cylinder index) after the first cylinder of the firing
    /// order, checked against the crank geometry: each must be one of the cylinder's TDCs.
    pub fn firing_delays(&self) -> Result<Vec<f64>, String> {
        let n = self.cylinders.len();
        if n == 0 {
            return Err("piston layout: no cylinders".into());
        }
        if self.throw_angles.is_empty() {
            return Err("piston layout: no crank throws".into());
        }
        for (c, p) in self.cylinders.iter().enumerate() {
            if p.throw >= self.throw_angles.len() {
                return Err(format!(
                    "piston layout: cylinder {} sits on throw {} of {}",
                    c + 1,
                    p.throw + 1,
                    self.throw_angles.len()
                ));
            }
        }
        let mut seen = vec![false; n];
        if self.firing_order.len() != n {
            return Err(format!(
                "piston layout: the firing order names {} cylinders, the engine has {n}",
                self.firing_order.len()
            ));
        }
        for &c in &self.firing_order {
            if c == 0 || c > n || seen[c - 1] {
                return Err(format!(
                    "piston layout: firing order {:?} must name each cylinder 1..{n} once",
                    self.firing_order
                ));
            }
            seen[c - 1] = true;
        }
        let first = self.firing_order[0] - 1;
        let base = self.tdc_angle(first);
        let mut delays = vec![0.0; n];
        for (pos, &c) in self.firing_order.iter().enumerate() {
            let d = pos as f64 * FOUR_PI / n as f64;
            let expect = (base + d).rem_euclid(2.0 * PI);
            let tdc = self.tdc_angle(c - 1);
            let off = (expect - tdc).rem_euclid(2.0 * PI);
            if off.min(2.0 * PI - off) > 1e-6 {
                return Err(format!(
                    "piston layout: cylinder {c} is number {} in the firing order, due to fire at {:.1}° crank, but its crank throw and bank put its TDC at {:.1}° (mod 360°)",
                    pos + 1,
                    (base + d) / DEG,
                    tdc / DEG
                ));
            }
            delays[c - 1] = d;
        }
        Ok(delays)
    }
}

/// Everything that defines a piston engine.
#[derive(Clone, Debug, PartialEq)]
pub struct PistonConfig {
    /// The engine curves and governors the cylinders reproduce on average.
    pub engine: EngineMap,
    pub geometry: Geometry,
    pub gas: GasModel,
    pub layout: Layout,
    /// Oscillating mass per cylinder (kg).
    pub m_osc: f64,
    /// Time constant of the fuel-speed filter (s).
    pub fuel_filter_time: f64,
    /// Inertia of each crank throw with its rods' rotating parts (kg·m²).
    pub j_throw: f64,
    /// Torsional damper ring inertia (kg·m²).
    pub j_damper: f64,
    /// Flywheel inertia (kg·m²).
    pub j_flywheel: f64,
    /// Stiffness and damping of each crank section between throws (N·m/rad, N·m·s/rad).
    pub c_crank: f64,
    pub k_crank: f64,
    /// Stiffness and damping of the section from the last throw to the flywheel.
    pub c_flywheel: f64,
    pub k_flywheel: f64,
    /// Stiffness and damping of the torsional damper's elastic element.
    pub c_damper: f64,
    pub k_damper: f64,
    /// Angle points of the generated map per 720° cycle.
    pub n_angle: usize,
    /// Load rows of the generated map.
    pub n_loads: usize,
    /// A user map instead of the gas model's (rows per load, see [`CylinderMap::from_rows`]).
    pub map: Option<CylinderMap>,
}

impl PistonConfig {
    /// The default V8 diesel (module doc), reproducing the default truck Engine curves.
    pub fn default_v8() -> PistonConfig {
        let v = |n: &str| crate::params::spec(PARAMS, n).default;
        PistonConfig {
            engine: EngineMap::default_truck(),
            geometry: Geometry {
                bore: v("bore"),
                stroke: v("stroke"),
                rod: v("rod"),
                compression_ratio: v("compression_ratio"),
            },
            gas: GasModel::default(),
            layout: Layout::v8_crossplane(),
            m_osc: v("m_osc"),
            fuel_filter_time: v("fuel_filter_time"),
            j_throw: v("J_throw"),
            j_damper: v("J_damper"),
            j_flywheel: v("J_flywheel"),
            c_crank: v("c_crank"),
            k_crank: v("k_crank"),
            c_flywheel: v("c_flywheel"),
            k_flywheel: v("k_flywheel"),
            c_damper: v("c_damper"),
            k_damper: v("k_damper"),
            n_angle: 720,
            n_loads: 6,
            map: None,
        }
    }

    /// Total inertia (kg·m²).
    pub fn total_inertia(&self) -> f64 {
        self.j_throw * self.layout.throw_angles.len() as f64 + self.j_damper + self.j_flywheel
    }

    /// The shared cylinder model: the user map, or the gas model's rows spanning
    /// 0 … 1.05·max(T_max − T_min)/n_cyl.
    pub fn cylinder_model(&self) -> Result<CylinderModel, String> {
        self.engine.validate()?;
        let n_cyl = self.layout.cylinders.len().max(1);
        let map = match &self.map {
            Some(m) => m.clone(),
            None => {
                if self.n_loads < 2 || self.n_angle < 72 {
                    return Err(format!(
                        "piston: the generated map needs at least 2 load rows and 72 angle points, got {} and {}",
                        self.n_loads, self.n_angle
                    ));
                }
                let top = 1.05 * self.engine.max_fuel_span() / n_cyl as f64;
                let loads: Vec<f64> = (0..self.n_loads).map(|k| top * k as f64 / (self.n_loads - 1) as f64).collect();
                CylinderMap::from_gas_model(&self.geometry, &self.gas, &loads, self.n_angle)?
            }
        };
        crate::params::spec(PARAMS, "fuel_filter_time").check(self.fuel_filter_time)?;
        Ok(CylinderModel {
            map,
            engine: self.engine.clone(),
            geometry: self.geometry,
            m_osc: self.m_osc,
            n_cyl,
            fuel_filter_time: self.fuel_filter_time,
        })
    }
}

pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "bore",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.120,
        min: 0.01,
        max: 1.0,
        description: "Cylinder bore",
    },
    ParamSpec {
        name: "stroke",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.140,
        min: 0.01,
        max: 2.0,
        description: "Piston stroke (twice the crank radius)",
    },
    ParamSpec {
        name: "rod",
        unit: "m",
        display_unit: Some("mm"),
        default: 0.240,
        min: 0.01,
        max: 5.0,
        description: "Connecting-rod length (centre to centre)",
    },
    ParamSpec {
        name: "compression_ratio",
        unit: "1",
        display_unit: None,
        default: 17.0,
        min: 2.0,
        max: 40.0,
        description: "Geometric compression ratio",
    },
    ParamSpec {
        name: "p_intake",
        unit: "Pa",
        display_unit: Some("bar"),
        default: 2.2e5,
        min: 1e4,
        max: 1e7,
        description: "Intake (boost) pressure, absolute; the exhaust stroke is at the same pressure",
    },
    ParamSpec {
        name: "p_crankcase",
        unit: "Pa",
        display_unit: Some("bar"),
        default: 1.0e5,
        min: 0.0,
        max: 1e6,
        description: "Crankcase pressure under the piston",
    },
    ParamSpec {
        name: "n_poly",
        unit: "1",
        display_unit: None,
        default: 1.35,
        min: 1.0,
        max: 1.7,
        description: "Polytropic exponent of compression and expansion",
    },
    ParamSpec {
        name: "soc",
        unit: "rad",
        display_unit: Some("deg"),
        default: -4.0 * DEG,
        min: -60.0 * DEG,
        max: 60.0 * DEG,
        description: "Start of combustion relative to firing TDC (negative: before TDC)",
    },
    ParamSpec {
        name: "burn_duration",
        unit: "rad",
        display_unit: Some("deg"),
        default: 55.0 * DEG,
        min: 1.0 * DEG,
        max: 180.0 * DEG,
        description: "Combustion duration of the Wiebe heat release",
    },
    ParamSpec {
        name: "wiebe_a",
        unit: "1",
        display_unit: None,
        default: 6.908,
        min: 0.1,
        max: 20.0,
        description: "Wiebe efficiency parameter a",
    },
    ParamSpec {
        name: "wiebe_m",
        unit: "1",
        display_unit: None,
        default: 1.5,
        min: 0.0,
        max: 10.0,
        description: "Wiebe shape factor m",
    },
    ParamSpec {
        name: "m_osc",
        unit: "kg",
        display_unit: None,
        default: 3.0,
        min: 0.0,
        max: 1e3,
        description: "Oscillating mass per cylinder (piston, pin, rings, small end of the rod)",
    },
    ParamSpec {
        name: "fuel_filter_time",
        unit: "s",
        display_unit: Some("ms"),
        default: 0.02,
        min: 1e-4,
        max: 10.0,
        description: "Time constant of the low-pass filter on the speed the fuel metering and governors see",
    },
    ParamSpec {
        name: "J_throw",
        unit: "kg.m2",
        display_unit: None,
        default: 0.15,
        min: 1e-5,
        max: 1e3,
        description: "Inertia of each crank throw with the rotating part of its rods",
    },
    ParamSpec {
        name: "J_damper",
        unit: "kg.m2",
        display_unit: None,
        default: 0.3,
        min: 1e-5,
        max: 1e3,
        description: "Torsional damper ring inertia",
    },
    ParamSpec {
        name: "J_flywheel",
        unit: "kg.m2",
        display_unit: None,
        default: 2.6,
        min: 1e-5,
        max: 1e4,
        description: "Flywheel inertia",
    },
    ParamSpec {
        name: "c_crank",
        unit: "N.m/rad",
        display_unit: None,
        default: 1.5e6,
        min: 1.0,
        max: 1e10,
        description: "Torsional stiffness of each crank section between throws",
    },
    ParamSpec {
        name: "k_crank",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 5.0,
        min: 0.0,
        max: 1e6,
        description: "Damping of each crank section",
    },
    ParamSpec {
        name: "c_flywheel",
        unit: "N.m/rad",
        display_unit: None,
        default: 2.0e6,
        min: 1.0,
        max: 1e10,
        description: "Torsional stiffness from the last throw to the flywheel",
    },
    ParamSpec {
        name: "k_flywheel",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 5.0,
        min: 0.0,
        max: 1e6,
        description: "Damping from the last throw to the flywheel",
    },
    ParamSpec {
        name: "c_damper",
        unit: "N.m/rad",
        display_unit: None,
        default: 4.0e5,
        min: 1.0,
        max: 1e10,
        description: "Stiffness of the torsional damper's elastic element",
    },
    ParamSpec {
        name: "k_damper",
        unit: "N.m.s/rad",
        display_unit: None,
        default: 100.0,
        min: 0.0,
        max: 1e6,
        description: "Damping of the torsional damper",
    },
    ParamSpec {
        name: "w_start",
        unit: "rad/s",
        display_unit: Some("rpm"),
        default: 650.0 * RPM,
        min: -1e4,
        max: 1e4,
        description: "Initial speed of every body",
    },
    ParamSpec {
        name: "internal_step",
        unit: "s",
        display_unit: Some("ms"),
        default: 5e-5,
        min: 1e-7,
        max: 1e-2,
        description: "Internal step (keep it below about 1 deg of crank angle at the highest speed)",
    },
];

pub const INPUTS: &[SignalSpec] = &[
    SignalSpec { name: "u", unit: "1", display_unit: Some("%"), description: "Throttle (fuel demand) 0..1" },
    SignalSpec { name: "T_out", unit: "N.m", display_unit: None, description: "Load torque at the flywheel" },
];

pub const OUTPUTS: &[SignalSpec] = &[
    SignalSpec { name: "w", unit: "rad/s", display_unit: Some("rpm"), description: "Flywheel speed" },
    SignalSpec { name: "phi", unit: "rad", display_unit: Some("deg"), description: "Flywheel angle" },
    SignalSpec {
        name: "T",
        unit: "N.m",
        display_unit: None,
        description: "Crank torque into the flywheel (last crank section)",
    },
    SignalSpec { name: "T_cyl", unit: "N.m", display_unit: None, description: "Sum of the cylinder torques" },
    SignalSpec { name: "P", unit: "W", display_unit: Some("kW"), description: "Power into the flywheel T·w" },
];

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
    load: ElementId,
    throttle: f64,
    j_total: f64,
    model: Arc<CylinderModel>,
}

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
            };
            // Own state: the fuel speed, starting at the initial speed.
            cylinders.push(b.block(&format!("cylinder {}", c + 1), el, w_start));
        }
        let load = b.torque("T_out", Ports::one(flywheel, -1.0));
        let net = b.build(internal_step, method)?;
        Ok(PistonEngine {
            net,
            damper,
            throws,
            flywheel,
            cylinders,
            sections,
            damper_spring,
            load,
            throttle: 0.0,
            j_total: cfg.total_inertia(),
            model,
        })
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
    /// Sum of the cylinder torques at the current state (N·m).
    pub fn cylinder_torque_sum(&self) -> f64 {
        (0..self.cylinders.len()).map(|c| self.cylinder_torque(c)).sum()
    }
    /// Torque of cylinder c (0-based) at the current state (N·m).
    pub fn cylinder_torque(&self, c: usize) -> f64 {
        self.net.element_eval(self.cylinders[c]).torque[0]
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

    /// Advances by `substeps` internal steps with throttle and load torque held.
    pub fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> Result<(), String> {
        self.set_throttle(throttle);
        self.net.set_torque(self.load, load_torque);
        // A failed step leaves the network as before it (solver/state.rs).
        self.net.steps_or_undo(substeps)
    }
}

impl DynoEngine for PistonEngine {
    fn flange_speed(&self) -> f64 {
        self.speed()
    }
    fn advance(&mut self, throttle: f64, load_torque: f64, substeps: usize) -> Result<(), String> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kinematics_derivatives_match_finite_differences() {
        let g = Geometry { bore: 0.12, stroke: 0.14, rod: 0.24, compression_ratio: 17.0 };
        for i in 0..100 {
            let th = i as f64 * 0.0731;
            let d = 1e-6;
            assert!((g.dx(th) - (g.x(th + d) - g.x(th - d)) / (2.0 * d)).abs() < 1e-8);
            assert!((g.ddx(th) - (g.dx(th + d) - g.dx(th - d)) / (2.0 * d)).abs() < 1e-7);
        }
        assert!(g.x(0.0).abs() < 1e-15 && (g.x(PI) - 0.14).abs() < 1e-12);
    }

    #[test]
    fn default_v8_layout_fires_every_90_degrees() {
        let d = Layout::v8_crossplane().firing_delays().unwrap();
        let mut s = d.clone();
        s.sort_by(|a, b| a.partial_cmp(b).unwrap());
        for (k, v) in s.iter().enumerate() {
            assert!((v - k as f64 * PI / 2.0).abs() < 1e-12);
        }
    }
}
