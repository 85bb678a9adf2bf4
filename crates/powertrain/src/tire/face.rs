//! The Tire block's own FMU: the wheel inertia with the tire against a vehicle speed input, a
//! drive torque and a brake (a friction coupling to the ground).

use super::{MfLongitudinal, TirFile, TireElement, EQUATIONS};
use crate::assembly::system_kinds::{WHEEL_ANGLE, WHEEL_SPEED};
use crate::elements::{Block, Network, NetworkBuilder};
use crate::params::{spec, ParamSpec, SignalSpec, PHI_START, SOLVER_PARAMS, W_START};
use crate::solver::{BodyId, Coupling, ElemState, ElementId, Ports};
use crate::standalone::{Face, Input, Output, Params, Standalone, StringParam, METHOD};

/// The tire property file the Tire FMU carries in its resources.
pub const SHIPPED_TIR: &str = "315_80R22.5_pac2002.tir";
const SHIPPED_TIR_TEXT: &str = include_str!("../../../../vehicles/315_80R22.5_pac2002.tir");

/// The Tire FMU's default internal step (s): 40 µs, 1/25 of the default communication step.
///
/// Why not the 1 ms of the other block FMUs: at low speed above VXLOW the wheel rings on the
/// tire's longitudinal spring C_Fκ/σκ, and the only damping there is the relaxation,
/// ζ = |V_x|/(2·σκ·ω). At V_x = 1 m/s and F_z = 30 kN (σκ = 0.70 m, C_Fκ/σκ = 0.68 MN/m, the
/// 14 kg·m² wheel: ω = r_e·√(C_Fκ/(σκ·J)) = 114 rad/s, 18 Hz) that is ζ = 0.006: the ring
/// decays with a time constant of 1.4 s. The order-2 method's phase error is (ω·h)³/6 per step, 0.24 rad after the
/// 1 s default experiment at 1 ms, so a force sampled mid-swing (−184 N on a ±3 kN ring about 1.9 kN) came
/// out at −584 N. Its error falls as h² (−311 N at 0.5 ms, −189 N at 0.1 ms); at 40 µs it is
/// 0.5 % of that sample. The Jacobian is exact (finite differences; a fresh one every step
/// changes −584.5 N to −583.9 N only), so there is no defect to fix instead. Order 4 of the
/// same method would be within 0.2 % at 1 ms, but it is not A-stable: at 1 ms it makes this ring
/// grow for wheels of 0.1–1 kg·m² (order 3 is neither accurate enough, 6 %, nor A-stable).
/// Checked by `crates/fmus/tests/converged_defaults.rs`.
pub const INTERNAL_STEP: f64 = 4e-5;

/// The solver parameters of the Tire FMU: those of every block, with [`INTERNAL_STEP`].
pub const TIRE_SOLVER_PARAMS: &[ParamSpec] = &[ParamSpec { default: INTERNAL_STEP, ..SOLVER_PARAMS[0] }];

/// The wheel of the Tire FMU: the inertia and rolling radius of a description's wheel
/// ([`crate::assembly::system_kinds::WHEEL_J`], [`crate::assembly::system_kinds::WHEEL_R_E`])
/// and its start values.
pub const WHEEL_PARAMS: &[ParamSpec] = &[
    crate::assembly::system_kinds::WHEEL_J,
    crate::assembly::system_kinds::WHEEL_R_E,
    ParamSpec { description: "Initial wheel speed", ..W_START },
    ParamSpec { description: "Initial wheel angle", ..PHI_START },
];

/// The coefficients of the tire file called `name` (only the shipped one is available).
fn coefficients(name: &str) -> Result<MfLongitudinal, String> {
    if name != SHIPPED_TIR {
        return Err(format!(
            "parameter 'tir_file' = '{name}': no such tire file in this FMU's resources (it carries '{SHIPPED_TIR}')"
        ));
    }
    let tir = TirFile::parse(SHIPPED_TIR_TEXT, name).map_err(|e| format!("parameter 'tir_file': {e}"))?;
    MfLongitudinal::from_tir(&tir).map_err(|e| format!("parameter 'tir_file': {e}"))
}

/// The Tire FMU: the wheel body, the tire element, the drive torque and the brake coupling.
#[derive(Clone, Debug)]
pub struct StandaloneTire {
    net: Network,
    wheel: BodyId,
    tire: ElementId,
    drive: ElementId,
    brake: ElementId,
}

const T_DRIVE: usize = 0;
const T_BRAKE: usize = 1;
const FZ: usize = 2;
const VX: usize = 3;

impl StandaloneTire {
    /// Sets the load and the vehicle speed of the tire.
    fn set_load(&mut self, fz: f64, vx: f64) {
        if let Some(t) = TireElement::from_element_mut(self.net.element_mut(self.tire)) {
            t.fz = fz;
            t.vx_input = Some(vx);
        }
    }
}

impl Standalone for StandaloneTire {
    type Elem = Block;

    const FACE: Face = Face {
        model_name: "Tire",
        description: "Wheel with a PAC2002 Magic Formula tire (pure longitudinal, transient slip) against a vehicle \
                      speed input, with drive and brake torques (Kučera & Píštěk §2.8)",
        title: "Tire (Pacejka Magic Formula, PAC2002, with transient slip)",
        equations: EQUATIONS,
        notes: concat!(
            "A mass block: the wheel inertia J takes the drive torque <code>T_drive</code> \
             (positive forward), the brake torque <code>T_brake</code> (a magnitude ≥ 0, \
             applied against the rotation by a friction coupling to the ground, so it holds a \
             stopped wheel and never drives it backwards) and the tire force; it gives the \
             wheel speed and angle. The vehicle speed <code>vx</code> and the vertical load \
             <code>Fz</code> are inputs. Sign convention: F_x is positive forward (driving) on \
             the vehicle and acts with −r_e·F_x on the wheel; κ' > 0 when driving. The \
             relaxation equation is Pacejka's (Tyre and Vehicle Dynamics, §7.2, §8) written \
             with −V_sx = Ω·r_e − V_x, so it holds in forward and reverse motion and at \
             standstill, where the tire acts as a spring to the ground. The coefficients are \
             read from the .tir file named by <code>tir_file</code>; this FMU carries \
             <code>315_80R22.5_pac2002.tir</code> (a 315/80 R22.5 truck tire) in its resources, and any \
             other name is refused at initialization. <code>Fx</code> (direct feedthrough \
             from Fz and vx) and <code>slip</code> (the transient slip κ', direct \
             feedthrough from Fz) are evaluated at the current inputs; <code>w</code>, \
             <code>phi</code> are states. ",
            crate::solver_note!(),
            " The default internal step is 40 µs, \
             not 1 ms: just above VXLOW the wheel rings on the tire's longitudinal spring \
             (18 Hz for this wheel and tire at 30 kN) with a damping ratio of about \
             |vx|/(2·σκ·ω), 0.6 % at 1 m/s, and a 1 ms step puts the ring's phase 0.24 rad off \
             after a second; at 40 µs the force and wheel speed are within 1 % of a 100× \
             finer step."
        ),
        params: &[WHEEL_PARAMS, TIRE_SOLVER_PARAMS],
        strings: &[StringParam {
            name: "tir_file",
            description: "Tire property file (.tir, PAC2002) in the FMU's resources",
            default: SHIPPED_TIR,
        }],
        inputs: &[
            Input::real(
                SignalSpec {
                    name: "T_drive",
                    unit: "N.m",
                    display_unit: None,
                    description: "Torque driving the wheel, positive forward",
                },
                0.0,
                2000.0,
            ),
            Input::real(
                SignalSpec {
                    name: "T_brake",
                    unit: "N.m",
                    display_unit: None,
                    description: "Brake torque magnitude (>= 0), acting against the rotation",
                },
                0.0,
                0.0,
            )
            .at_least(0.0),
            Input::real(
                SignalSpec {
                    name: "Fz",
                    unit: "N",
                    display_unit: Some("kN"),
                    description: "Vertical load on the tire",
                },
                35000.0,
                35000.0,
            ),
            Input::real(
                SignalSpec {
                    name: "vx",
                    unit: "m/s",
                    display_unit: Some("km/h"),
                    description: "Vehicle (wheel centre) speed, positive forward",
                },
                0.0,
                1.0,
            ),
        ],
        outputs: &[
            Output::state(WHEEL_SPEED),
            Output::state(WHEEL_ANGLE),
            Output::real(
                SignalSpec {
                    name: "Fx",
                    unit: "N",
                    display_unit: Some("kN"),
                    description: "Longitudinal tire force on the vehicle, positive forward, at the current inputs",
                },
                &["Fz", "vx"],
            ),
            Output::real(
                SignalSpec {
                    name: "slip",
                    unit: "1",
                    display_unit: None,
                    description: "Transient longitudinal slip kappa' = u/sigma_kappa, positive when driving",
                },
                &["Fz"],
            ),
        ],
        resources: &[(SHIPPED_TIR, SHIPPED_TIR_TEXT)],
        tag: *b"TIRE",
        ..Face::BASE
    };

    fn build(params: &dyn Params, inputs: &[f64]) -> crate::error::Result<StandaloneTire> {
        let [j, r_e, w0, phi0] =
            ["J", "r_e", "w_start", "phi_start"].map(|name| spec(WHEEL_PARAMS, name).check(params.value(name)));
        let step = spec(TIRE_SOLVER_PARAMS, "internal_step").check(params.value("internal_step"))?;
        let mf = coefficients(params.string("tir_file"))?;
        let (t_brake, fz, vx) = (inputs[T_BRAKE], inputs[FZ], inputs[VX]);
        let mut b = NetworkBuilder::new();
        let wheel = b.body("wheel", j?, w0?, phi0?);
        let tire = b.block("tire", TireElement::standalone(wheel, r_e?, mf, vx).with_load(fz), 0.0);
        let drive = b.torque("T_drive", Ports::one(wheel, 1.0));
        let brake = b.coupling("brake", Coupling::friction(Ports::one(wheel, 1.0)));
        let mut net = b.build(step, METHOD)?;
        if let Some(c) = net.coupling_mut(brake) {
            c.set_capacity(t_brake, t_brake);
        }
        net.settle_modes();
        Ok(StandaloneTire { net, wheel, tire, drive, brake })
    }

    fn set_inputs(&mut self, inputs: &[f64]) {
        self.set_load(inputs[FZ], inputs[VX]);
        self.net.set_torque(self.drive, inputs[T_DRIVE]);
        let t_brake = inputs[T_BRAKE];
        if let Some(c) = self.net.coupling_mut(self.brake) {
            c.set_capacity(t_brake, t_brake);
        }
    }

    fn outputs(&mut self, inputs: &[f64], out: &mut [f64]) {
        // The force and slip at the current load and vehicle speed (they are set again before
        // each step, so this changes nothing the solver sees).
        self.set_load(inputs[FZ], inputs[VX]);
        let net = &self.net;
        let (w, phi, u) = (net.speed(self.wheel), net.angle(self.wheel), net.element_state(self.tire));
        out[0] = w;
        out[1] = phi;
        if let Some(t) = TireElement::from_element(net.element(self.tire)) {
            let state = ElemState { w: &[w], phi: &[phi], x: u, time: net.time() };
            out[2] = t.longitudinal_force(&state);
            out[3] = t.slip(u);
        }
    }

    fn network(&self) -> Option<&Network> {
        Some(&self.net)
    }
    fn network_mut(&mut self) -> Option<&mut Network> {
        Some(&mut self.net)
    }
}
