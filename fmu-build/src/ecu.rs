//! A vehicle with its control block as an ECU in the loop (`--ssp FILE --ecu`): the SSP of two
//! components, the description's monolithic vehicle FMU with `external_control = true` and the
//! Control FMU with the description's control parameters, connected as an engine control unit
//! is to a vehicle:
//!
//! | from (vehicle)            | to (control)     |   | from (control) | to (vehicle) |
//! |---------------------------|------------------|---|----------------|--------------|
//! | `<engine>.speed`          | `w_engine`       |   | `throttle`     | `throttle`   |
//! | `<vehicle>.speed`         | `v_vehicle`      |   | `clutch`       | `clutch`     |
//! | `<clutch>.slip`           | `clutch_slip`    |   | `gear`         | `gear`       |
//! | `<clutch>.torque`         | `clutch_torque`  |   | `brake`        | `brake`      |
//! | `<vehicle>.brake_torque`  | `brake_torque`   |   |                |              |
//!
//! These are the quantities the built-in control block measures and commands, so the loop
//! drives the vehicle as its built-in control does, up to the co-simulation's sampling: the
//! control sees the vehicle at the communication points and its commands are held over a step.

use crate::ssp::{block_values, given_step, Component, Link, Plan, Value, CONTROL};
use fmi2::ModelInfo;
use powertrain::assembly::{Description, Interface};
use std::sync::Arc;

/// The communication step of the loop when the description's `[ssp] ecu_step_size` does not
/// give one. The control's decisions are taken at the communication points, and a fixed-step
/// master of Jacobi type (libcosim's) hands each side the other's outputs of the point before,
/// so a command reaches the vehicle one step after the measurement it answers; the delays add
/// up over the run. At 1 ms the truck's gears engage within 0.02 s of the built-in control's;
/// at 10 ms, a typical ECU task period, up to 0.11 s later by 7th gear.
pub const DEFAULT_STEP: f64 = 1e-3;

/// The ECU-in-the-loop plan of `desc`, whose monolithic FMU is `vehicle` (`models` holds the
/// shipped block models, Control among them).
pub fn plan(desc: &Description, vehicle: &ModelInfo, models: &[Arc<ModelInfo>]) -> Result<Plan, powertrain::Error> {
    let interface = Interface::of(desc)?;
    let first = |kind: &str| desc.blocks.iter().find(|b| b.kind == kind);
    let need = |kind: &str| {
        first(kind).ok_or_else(|| {
            format!("{}: the ECU loop needs a block of type '{kind}' (the description has none)", desc.file)
        })
    };
    let control = need("control")?;
    let engine = need("engine")?;
    let clutch = need("clutch")?;
    let body = need("vehicle")?;
    let step = given_step(desc, &desc.ssp.ecu_step_size, "ecu_step_size", DEFAULT_STEP)?;
    let control_info =
        models.iter().find(|m| m.model_name == "Control").ok_or_else(|| "no shipped model 'Control'".to_string())?;
    let v = vehicle.model_name.clone();
    let components = vec![
        Component {
            name: v.clone(),
            model: v.clone(),
            values: vec![("external_control".to_string(), Value::Boolean(true))],
        },
        Component {
            name: CONTROL.to_string(),
            model: control_info.model_name.clone(),
            values: block_values(desc, &interface, control, control_info, &[])?,
        },
    ];
    let link = |from: (&str, String), to: (&str, &str)| Link {
        from: (from.0.to_string(), from.1),
        to: (to.0.to_string(), to.1.to_string()),
        factor: 1.0,
    };
    let links = vec![
        link((&v, format!("{}.speed", engine.name)), (CONTROL, "w_engine")),
        link((&v, format!("{}.speed", body.name)), (CONTROL, "v_vehicle")),
        link((&v, format!("{}.slip", clutch.name)), (CONTROL, "clutch_slip")),
        link((&v, format!("{}.torque", clutch.name)), (CONTROL, "clutch_torque")),
        link((&v, format!("{}.brake_torque", body.name)), (CONTROL, "brake_torque")),
        link((CONTROL, "throttle".to_string()), (&v, "throttle")),
        link((CONTROL, "clutch".to_string()), (&v, "clutch")),
        link((CONTROL, "gear".to_string()), (&v, "gear")),
        link((CONTROL, "brake".to_string()), (&v, "brake")),
    ];
    Ok(Plan {
        name: format!("{}_ecu", desc.name),
        description: format!("{} driven by its control block as an ECU in the loop (Control FMU)", desc.name),
        components,
        links,
        start_time: desc.experiment.start_time,
        stop_time: desc.experiment.stop_time,
        step,
        warnings: Vec::new(),
    })
}
