//! Everything that defines a piston engine ([`PistonConfig`]): engine curves, geometry, gas
//! model, layout, inertias and stiffnesses; the default V8 diesel and the shared cylinder model.

use super::cylinder::CylinderModel;
use super::cylinder_map::CylinderMap;
use super::gas::GasModel;
use super::kinematics::Geometry;
use super::layout::Layout;
use super::params::PARAMS;
use crate::engine::{EngineMap, StallParams};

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
    /// Stall and start ([`super::stall_defaults`]; the piston engine does not use `t_drag`:
    /// its drag is its friction and the compression of its cylinders).
    pub stall: StallParams,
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
            stall: super::params::stall_defaults(),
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
        // The motoring curve is the friction (made odd in the speed): it must not drive.
        if let Some(&(w, t)) = self.engine.motoring.iter().find(|p| p.1 > 0.0) {
            return Err(format!(
                "piston engine: the motoring torque {} N·m at {:.0} rpm is positive; it is the engine's friction, which must oppose the rotation (≤ 0)",
                crate::params::readable(t),
                w / crate::engine::RPM
            ));
        }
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
