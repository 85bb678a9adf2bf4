//! The single-zone gas-pressure model ([`GasModel`]) the default torque map is made from:
//! polytropic compression and expansion with a Wiebe heat release (module doc of
//! [`crate::piston`], "Default map").

use super::kinematics::Geometry;
use super::params::PARAMS;
use super::{DEG, FOUR_PI};
use crate::math::{exp, powf};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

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

    pub(super) fn validate(&self) -> Result<(), String> {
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
