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
use crate::params::{spec, Relations, SignalSpec, SOLVER_PARAMS};
use crate::solver::coupling::friction_torque;
use crate::solver::{
    BlockElement, BodyId, Coupling, ElemEval, ElemJac, ElemState, ElementId, ElementPhysics, Mode, Ports,
};
use crate::standalone::{Face, Input, Output, Params, Standalone, METHOD};
use serde::{Deserialize, Serialize};

crate::params! {
    pub const PARAMS;
    #[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
    pub struct VehicleParams {
        mass: "kg" (display "t"), default 41000.0, range [1.0, 1e6], "Vehicle mass (including wheels)";
        axles: count, default 3.0, range [1.0, 3.0], "Number of axles (1-3)";
        x_axle_2: "m", default 3.70, range [0.0, 50.0], "Axle 2 position behind the front axle";
        x_axle_3: "m", default 5.15, range [0.0, 50.0], "Axle 3 position behind the front axle";
        x_cg: "m", default 2.9, range [0.0, 50.0], "Centre of gravity behind the front axle";
        h_cg: "m", default 1.4, range [0.0, 10.0], "Centre of gravity height";
        f_roll: "1", default 0.008, range [0.0, 0.5], "Rolling resistance coefficient";
        cd_a: "m2", default 5.25, range [0.0, 100.0], "Drag coefficient times frontal area";
        rho_air: "kg/m3", default 1.2, range [0.0, 10.0], "Air density";
        g: "m/s2", default 9.81, range [0.0, 100.0], "Gravitational acceleration";
        v_start: "m/s" (display "km/h"), default 0.0, range [-100.0, 100.0], "Initial vehicle speed";
    }
}

impl Relations for VehicleParams {
    fn relations(&self) -> crate::error::Result<()> {
        if self.axles.fract() != 0.0 {
            return Err(format!("parameter 'axles' = {} must be a whole number in [1, 3]", self.axles).into());
        }
        let (axles, [_, x_2, x_3]) = (self.axle_count(), self.axle_positions());
        if axles >= 2 && x_2 <= 0.0 {
            return Err(format!("parameter 'x_axle_2' = {x_2} m must be behind the front axle (> 0)").into());
        }
        if axles == 3 && x_3 <= x_2 {
            return Err(format!("parameter 'x_axle_3' = {x_3} m must be behind axle 2 ('x_axle_2' = {x_2} m)").into());
        }
        let last = self.axle_positions()[axles - 1];
        if axles >= 2 && self.x_cg > last {
            return Err(
                format!("parameter 'x_cg' = {} m must lie within the wheelbase [0, {}] m", self.x_cg, last).into()
            );
        }
        Ok(())
    }
}

impl VehicleParams {
    /// The number of axles (`axles` is a whole number in [1, 3]).
    pub fn axle_count(&self) -> usize {
        self.axles as usize
    }

    /// Axle positions behind the front axle (axle 1 at 0).
    pub fn axle_positions(&self) -> [f64; 3] {
        [0.0, self.x_axle_2, self.x_axle_3]
    }

    /// Vertical load of each axle (N) at acceleration `a` (m/s²) on a slope `alpha` (rad).
    pub fn axle_loads(&self, a: f64, alpha: f64) -> [f64; 3] {
        let m = self.mass;
        let normal = m * self.g * cos(alpha);
        let mut loads = [0.0; 3];
        match self.axle_count() {
            1 => loads[0] = normal,
            axles => {
                let l = if axles == 3 { 0.5 * (self.x_axle_2 + self.x_axle_3) } else { self.x_axle_2 };
                let rear = (normal * self.x_cg + m * (a + self.g * sin(alpha)) * self.h_cg) / l;
                loads[0] = normal - rear;
                if axles == 3 {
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

/// The vehicle's odometer: its own state is the distance travelled, ∫|v|dt, which never
/// decreases (the body's angle is the signed position). It acts on nothing.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Odometer {
    pub ports: Ports,
}

impl ElementPhysics for Odometer {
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
        out.dx = s.w[self.ports.body[0]].abs();
    }
    #[inline]
    fn jacobian(&self, s: &ElemState, jac: &mut ElemJac) {
        let v = s.w[self.ports.body[0]];
        jac.xw[0] = if v > 0.0 {
            1.0
        } else if v < 0.0 {
            -1.0
        } else {
            0.0
        };
    }
}

impl BlockElement for Odometer {
    fn kind(&self) -> &'static str {
        "odometer"
    }
    fn copy_state_from(&mut self, src: &Odometer) {
        self.ports = src.ports;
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
        VehicleParams {
            axles: 2.0,
            x_axle_2: 4.0,
            x_axle_3: 0.0,
            x_cg,
            h_cg: 1.2,
            mass: 10000.0,
            ..VehicleParams::defaults()
        }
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
        let p = VehicleParams { x_axle_3: 3.0, ..VehicleParams::defaults() }; // ahead of x_axle_2 = 3.70
        let e = p.validate().unwrap_err().to_string();
        assert!(e.contains("'x_axle_3'") && e.contains("'x_axle_2'"), "{e}");
    }
}

/// The Longitudinal dynamics block's own FMU: the vehicle body with air drag, grade and
/// rolling resistance, driven by the sum of the tire forces on a road slope.
#[derive(Clone, Debug)]
pub struct StandaloneVehicle {
    net: crate::elements::Network,
    p: VehicleParams,
    body: BodyId,
    drive: ElementId,
    grade: ElementId,
    rolling: ElementId,
}

const FX_TOTAL: usize = 0;
const SLOPE: usize = 1;
const DIRECT: &[&str] = &["Fx_total", "slope"];

const fn axle_load(name: &'static str, description: &'static str) -> Output {
    Output::real(SignalSpec { name, unit: "N", display_unit: Some("kN"), description }, DIRECT)
}

impl StandaloneVehicle {
    /// Acceleration (m/s²) at the current state with the inputs `fx`, `alpha`.
    fn acceleration(&self, fx: f64, alpha: f64) -> f64 {
        let p = &self.p;
        let v = self.net.speed(self.body);
        let free = fx - 0.5 * p.rho_air * p.cd_a * v * v.abs() - p.mass * p.g * sin(alpha);
        let f_roll = p.rolling_force(alpha);
        let mode = self.net.coupling(self.rolling).map(|c| c.mode).unwrap_or(Mode::Free);
        (free - friction_torque(mode, v, f_roll, f_roll, free)) / p.mass
    }
}

impl Standalone for StandaloneVehicle {
    type Elem = crate::elements::Block;

    const FACE: Face = Face {
        model_name: "LongitudinalDynamics",
        description: "Vehicle body with air drag, grade and rolling resistance, and axle loads with load transfer \
                      (Kučera & Píštěk eq. 5)",
        title: "Longitudinal dynamics (eq. 5)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block: the vehicle body of mass m (speed v, position = distance \
             travelled) takes the sum of the tire forces <code>Fx_total</code> (positive \
             forward) and the road slope α (<code>slope</code>, positive uphill) and gives \
             speed, distance, acceleration and the vertical load of each axle. Rolling \
             resistance is a friction coupling to the ground, so it never pushes a standing \
             vehicle backwards. <code>axle[k].Fz</code> is the load of the whole axle k \
             (share it among its wheels); axles beyond <code>axles</code> carry 0. \
             <code>v</code>, <code>distance</code> are states; <code>a</code> and the axle \
             loads are computed at the current inputs (direct feedthrough from Fx_total and \
             slope). ",
            crate::solver_note!()
        ),
        params: &[PARAMS, SOLVER_PARAMS],
        inputs: &[
            Input::real(
                SignalSpec {
                    name: "Fx_total",
                    unit: "N",
                    display_unit: Some("kN"),
                    description: "Sum of the longitudinal tire forces on the vehicle, positive forward",
                },
                0.0,
                20000.0,
            ),
            Input::real(
                SignalSpec {
                    name: "slope",
                    unit: "rad",
                    display_unit: Some("deg"),
                    description: "Road slope angle, positive uphill",
                },
                0.0,
                0.02,
            ),
        ],
        outputs: &[
            Output::state(SignalSpec {
                name: "v",
                unit: "m/s",
                display_unit: Some("km/h"),
                description: "Vehicle speed",
            }),
            Output::state(SignalSpec {
                name: "distance",
                unit: "m",
                display_unit: None,
                description: "Distance travelled",
            }),
            Output::real(
                SignalSpec {
                    name: "a",
                    unit: "m/s2",
                    display_unit: None,
                    description: "Vehicle acceleration at the current inputs",
                },
                DIRECT,
            ),
            axle_load("axle[1].Fz", "Vertical load of axle 1 (0 if the vehicle has fewer axles)"),
            axle_load("axle[2].Fz", "Vertical load of axle 2 (0 if the vehicle has fewer axles)"),
            axle_load("axle[3].Fz", "Vertical load of axle 3 (0 if the vehicle has fewer axles)"),
        ],
        tag: *b"LONG",
        stop_time: 10.0,
        step: 1e-2,
        ..Face::BASE
    };

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<StandaloneVehicle> {
        let p = VehicleParams::from_lookup(|n| params.value(n))?;
        let step = spec(SOLVER_PARAMS, "internal_step").check(params.value("internal_step"))?;
        let mut b = crate::elements::NetworkBuilder::new();
        let body = b.body("vehicle", p.mass, p.v_start, 0.0);
        let drive = b.torque("Fx_total", Ports::one(body, 1.0));
        let road = |drag: f64| RoadLoad { ports: Ports::one(body, 1.0), drag, force: 0.0 };
        b.block("air", road(0.5 * p.rho_air * p.cd_a), 0.0);
        let grade = b.block("grade", road(0.0), 0.0);
        let rolling = b.coupling("rolling", Coupling::friction(Ports::one(body, 1.0)));
        let net = b.build(step, METHOD)?;
        let mut s = StandaloneVehicle { net, p, body, drive, grade, rolling };
        s.set_inputs(inputs);
        s.net.settle_modes();
        Ok(s)
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        let alpha = inputs[SLOPE];
        self.net.set_torque(self.drive, inputs[FX_TOTAL]);
        if let Some(crate::elements::Block::Road(r)) = self.net.block_mut(self.grade) {
            r.force = self.p.mass * self.p.g * sin(alpha);
        }
        let f = self.p.rolling_force(alpha);
        if let Some(c) = self.net.coupling_mut(self.rolling) {
            c.set_capacity(f, f);
        }
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        let (fx, alpha) = (inputs[FX_TOTAL], inputs[SLOPE]);
        let a = self.acceleration(fx, alpha);
        let loads = self.p.axle_loads(a, alpha);
        out[0] = self.net.speed(self.body);
        out[1] = self.net.angle(self.body);
        out[2] = a;
        out[3..6].copy_from_slice(&loads);
    }

    fn network(&self) -> Option<&crate::elements::Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut crate::elements::Network> {
        Some(&mut self.net)
    }
}
