//! The cylinder torque map M(θ, L) over the 720° working cycle ([`CylinderMap`]): from user rows
//! or from the gas model, with its periodic interpolation in θ and linear interpolation in load.

use super::gas::GasModel;
use super::kinematics::Geometry;
use super::FOUR_PI;
use serde::{Deserialize, Serialize};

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
