//! Longitudinal dynamics block (paper §2.9, eq. 5) for vehicles with 1–3 axles.
//!
//! Equations (paper eq. 5, and the axle loads): see [`EQUATIONS`].
//!
//! The vehicle body is a translational body (speed v in m/s, position = distance travelled);
//! the tires act on it. Air drag and grade are a [`RoadLoad`] element, rolling resistance a
//! friction coupling to the ground (so it never pushes a standing vehicle backwards).
//!
//! Axle loads from the moment balance about the front axle contact, with x measured rearwards
//! from the front axle, h_cg the centre-of-gravity height. For three axles the rear two form a
//! balanced bogie (walking beam) at their midpoint that shares its load equally; L is the
//! distance from the front axle to the bogie centre. A one-axle body carries all of m·g·cos α on
//! that axle. Each axle's load is shared equally by its wheels. The load transfer uses the
//! acceleration of the previous internal step.

/// The block's equations, as its FMU's documentation shows them.
pub const EQUATIONS: &str = "\
m·a_x = ΣF_x − F_roll − F_air − m·g·sin α                                        (5)
dv/dt = a_x,   ds/dt = v
F_air  = ½·ρ·C_d·A·v·|v|
F_roll = f_r·m·g·cos α·sign(v)     (at standstill it holds the vehicle up to f_r·m·g·cos α)
F_z,rear·L = m·g·cos α·x_cg + m·(a_x + g·sin α)·h_cg,    F_z,front = m·g·cos α − F_z,rear
2 axles: L = x_axle_2;  3 axles: the rear bogie at L = (x_axle_2 + x_axle_3)/2 shares F_z,rear equally
1 axle:  F_z = m·g·cos α";

use crate::math::{cos, sin};
use crate::params::ParamSpec;
use crate::solver::{BlockElement, ElemEval, ElemJac, ElemState, ElementPhysics, Ports};
use serde::{Deserialize, Serialize};

pub const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "mass",
        unit: "kg",
        display_unit: Some("t"),
        default: 41000.0,
        min: 1.0,
        max: 1e6,
        description: "Vehicle mass (including wheels)",
    },
    ParamSpec {
        name: "axles",
        unit: "1",
        display_unit: None,
        default: 3.0,
        min: 1.0,
        max: 3.0,
        description: "Number of axles (1-3)",
    },
    ParamSpec {
        name: "x_axle_2",
        unit: "m",
        display_unit: None,
        default: 3.70,
        min: 0.0,
        max: 50.0,
        description: "Axle 2 position behind the front axle",
    },
    ParamSpec {
        name: "x_axle_3",
        unit: "m",
        display_unit: None,
        default: 5.15,
        min: 0.0,
        max: 50.0,
        description: "Axle 3 position behind the front axle",
    },
    ParamSpec {
        name: "x_cg",
        unit: "m",
        display_unit: None,
        default: 2.9,
        min: 0.0,
        max: 50.0,
        description: "Centre of gravity behind the front axle",
    },
    ParamSpec {
        name: "h_cg",
        unit: "m",
        display_unit: None,
        default: 1.4,
        min: 0.0,
        max: 10.0,
        description: "Centre of gravity height",
    },
    ParamSpec {
        name: "f_roll",
        unit: "1",
        display_unit: None,
        default: 0.008,
        min: 0.0,
        max: 0.5,
        description: "Rolling resistance coefficient",
    },
    ParamSpec {
        name: "cd_a",
        unit: "m2",
        display_unit: None,
        default: 5.25,
        min: 0.0,
        max: 100.0,
        description: "Drag coefficient times frontal area",
    },
    ParamSpec {
        name: "rho_air",
        unit: "kg/m3",
        display_unit: None,
        default: 1.2,
        min: 0.0,
        max: 10.0,
        description: "Air density",
    },
    ParamSpec {
        name: "g",
        unit: "m/s2",
        display_unit: None,
        default: 9.81,
        min: 0.0,
        max: 100.0,
        description: "Gravitational acceleration",
    },
    ParamSpec {
        name: "v_start",
        unit: "m/s",
        display_unit: Some("km/h"),
        default: 0.0,
        min: -100.0,
        max: 100.0,
        description: "Initial vehicle speed",
    },
];

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    pub mass: f64,
    pub axles: usize,
    /// Axle positions behind the front axle (axle 1 at 0).
    pub x_axle: [f64; 3],
    pub x_cg: f64,
    pub h_cg: f64,
    pub f_roll: f64,
    pub cd_a: f64,
    pub rho_air: f64,
    pub g: f64,
    pub v_start: f64,
}

impl VehicleParams {
    pub fn from_values(v: &[f64]) -> Result<VehicleParams, String> {
        let c = |i: usize| PARAMS[i].check(v[i]);
        let axles = c(1)?;
        if axles.fract() != 0.0 {
            return Err(format!("parameter 'axles' = {axles} must be a whole number in [1, 3]"));
        }
        let p = VehicleParams {
            mass: c(0)?,
            axles: axles as usize,
            x_axle: [0.0, c(2)?, c(3)?],
            x_cg: c(4)?,
            h_cg: c(5)?,
            f_roll: c(6)?,
            cd_a: c(7)?,
            rho_air: c(8)?,
            g: c(9)?,
            v_start: c(10)?,
        };
        if p.axles >= 2 && p.x_axle[1] <= 0.0 {
            return Err(format!("parameter 'x_axle_2' = {} m must be behind the front axle (> 0)", p.x_axle[1]));
        }
        if p.axles == 3 && p.x_axle[2] <= p.x_axle[1] {
            return Err(format!(
                "parameter 'x_axle_3' = {} m must be behind axle 2 ('x_axle_2' = {} m)",
                p.x_axle[2], p.x_axle[1]
            ));
        }
        let last = p.x_axle[p.axles - 1];
        if p.axles >= 2 && p.x_cg > last {
            return Err(format!("parameter 'x_cg' = {} m must lie within the wheelbase [0, {}] m", p.x_cg, last));
        }
        Ok(p)
    }

    pub fn defaults() -> VehicleParams {
        let v: Vec<f64> = PARAMS.iter().map(|p| p.default).collect();
        Self::from_values(&v).expect("defaults are valid")
    }

    /// Vertical load of each axle (N) at acceleration `a` (m/s²) on a slope `alpha` (rad).
    pub fn axle_loads(&self, a: f64, alpha: f64) -> [f64; 3] {
        let m = self.mass;
        let normal = m * self.g * cos(alpha);
        let mut loads = [0.0; 3];
        match self.axles {
            1 => loads[0] = normal,
            _ => {
                let l = if self.axles == 3 { 0.5 * (self.x_axle[1] + self.x_axle[2]) } else { self.x_axle[1] };
                let rear = (normal * self.x_cg + m * (a + self.g * sin(alpha)) * self.h_cg) / l;
                loads[0] = normal - rear;
                if self.axles == 3 {
                    loads[1] = 0.5 * rear;
                    loads[2] = 0.5 * rear;
                } else {
                    loads[1] = rear;
                }
            }
        }
        loads
    }

    /// Rolling resistance force magnitude (N) on a slope.
    pub fn rolling_force(&self, alpha: f64) -> f64 {
        self.f_roll * self.mass * self.g * cos(alpha)
    }
}

/// Air drag and grade force on the vehicle body.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct RoadLoad {
    pub ports: Ports,
    /// ½·ρ·C_d·A (kg/m).
    pub drag: f64,
    /// Constant force opposing forward motion (N): m·g·sin α for the grade.
    pub force: f64,
}

impl ElementPhysics for RoadLoad {
    #[inline]
    fn ports(&self) -> &Ports {
        &self.ports
    }
    #[inline]
    fn eval(&self, s: &ElemState, out: &mut ElemEval) {
        let v = s.w[self.ports.body[0]];
        out.torque[0] = -self.drag * v * v.abs() - self.force;
    }
    #[inline]
    fn jacobian(&self, s: &ElemState, jac: &mut ElemJac) {
        let v = s.w[self.ports.body[0]];
        jac.ww[0][0] = -2.0 * self.drag * v.abs();
    }
}

impl BlockElement for RoadLoad {
    fn kind(&self) -> &'static str {
        "road"
    }
    /// All of it (a few numbers).
    fn copy_state_from(&mut self, src: &RoadLoad) {
        *self = src.clone();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_axle(x_cg: f64) -> VehicleParams {
        VehicleParams { axles: 2, x_axle: [0.0, 4.0, 0.0], x_cg, h_cg: 1.2, mass: 10000.0, ..VehicleParams::defaults() }
    }

    #[test]
    fn static_axle_loads_sum_to_the_weight_and_follow_the_centre_of_gravity() {
        for x_cg in [0.0, 1.0, 2.0, 3.5, 4.0] {
            let p = two_axle(x_cg);
            let w = p.mass * p.g;
            let l = p.axle_loads(0.0, 0.0);
            assert!((l[0] + l[1] - w).abs() < 1e-9 * w);
            assert!((l[1] - w * x_cg / 4.0).abs() < 1e-9 * w, "rear share at x_cg = {x_cg}");
        }
        let truck = VehicleParams::defaults(); // 3 axles: front and a balanced bogie at 4.425 m
        let l = truck.axle_loads(0.0, 0.0);
        let w = truck.mass * truck.g;
        assert!((l.iter().sum::<f64>() - w).abs() < 1e-9 * w);
        assert!((l[0] - w * (4.425 - 2.9) / 4.425).abs() < 1e-9 * w);
        assert_eq!(l[1], l[2]);
    }

    #[test]
    fn load_transfer_follows_m_a_h_over_the_wheelbase_and_the_slope() {
        let p = two_axle(2.0);
        let (m, g, h, l) = (p.mass, p.g, p.h_cg, 4.0);
        let base = p.axle_loads(0.0, 0.0);
        let a = 1.5;
        let acc = p.axle_loads(a, 0.0);
        assert!((acc[1] - base[1] - m * a * h / l).abs() < 1e-9 * m * g, "rear gains m·a·h/L");
        assert!((acc[0] - base[0] + m * a * h / l).abs() < 1e-9 * m * g, "front loses it");
        // Uphill: the normal force is m·g·cos α, and the grade moves m·g·sin α·h/L to the rear.
        let alpha: f64 = 0.1;
        let up = p.axle_loads(0.0, alpha);
        assert!((up[0] + up[1] - m * g * cos(alpha)).abs() < 1e-9 * m * g);
        let rear = (m * g * cos(alpha) * 2.0 + m * g * sin(alpha) * h) / l;
        assert!((up[1] - rear).abs() < 1e-9 * m * g);
        assert!((p.rolling_force(alpha) - p.f_roll * m * g * cos(alpha)).abs() < 1e-9);
    }

    #[test]
    fn inconsistent_geometry_is_refused_by_name() {
        let mut v: Vec<f64> = PARAMS.iter().map(|p| p.default).collect();
        v[3] = 3.0; // x_axle_3 ahead of x_axle_2 = 3.70
        let e = VehicleParams::from_values(&v).unwrap_err();
        assert!(e.contains("'x_axle_3'") && e.contains("'x_axle_2'"), "{e}");
    }
}
