//! Drivetrains joined only through the road: a part of the description that drives one axle on
//! its own (an electric motor on the rear axle of an engine-driven truck, or the wheels of an
//! SSP's body sub-assembly, each driven at its hub from outside), and the FMU inputs of signals
//! beside outputs of the same name.

use powertrain::assembly::{Assembly, Description, Interface, NoOverrides};
use std::path::PathBuf;

const TIR: &str = "315_80R22.5_pac2002.tir";

/// Two axles, each wheel driven by an external torque at its hub (two parts, joined only
/// through the road): the front one by `torque`, the rear one by none; 10 t, no air drag.
fn text(torque: &str) -> String {
    format!(
        "name = \"road\"\nconnect = [[\"motor.flange\", \"front.hub\"], [\"idle.flange\", \"rear.hub\"]]\n\
         [solver]\ninternal_step = 0.001\n\
         [blocks.motor]\ntype = \"torque\"\ntorque = {torque}\n\
         [blocks.front]\ntype = \"wheel\"\naxle = 1\ntire = \"{TIR}\"\n\
         [blocks.idle]\ntype = \"torque\"\ntorque = 0.0\n\
         [blocks.rear]\ntype = \"wheel\"\naxle = 2\ntire = \"{TIR}\"\n\
         [blocks.vehicle]\ntype = \"vehicle\"\nmass = 10000.0\naxles = 2\ncd_a = 0.0\n"
    )
}

fn assembly(text: &str) -> Assembly {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles");
    let desc = Description::parse(text, "road.toml").unwrap();
    Assembly::new(&desc, &NoOverrides, &dir).unwrap()
}

#[test]
fn a_wheel_driven_on_its_own_drives_the_vehicle_through_the_road() {
    // 2 kN·m at the front hub: F = T/r_e less rolling resistance on the 10 t, over the mass and
    // the wheels' rotary inertia (two 14 kg·m² wheels on 0.52 m), once the tire's transient slip
    // has built up (relaxation: a few tenths of a second).
    let mut a = assembly(&text("2000.0"));
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let mut out = vec![0.0; names.len()];
    let speed = |out: &[f64]| out[names.iter().position(|n| n == "vehicle.speed").unwrap()];
    for _ in 0..2000 {
        a.advance(1e-3, 1e-3).unwrap();
    }
    a.outputs(&mut out);
    let v2 = speed(&out);
    for _ in 0..2000 {
        a.advance(1e-3, 1e-3).unwrap();
    }
    a.outputs(&mut out);
    let v4 = speed(&out);
    let (r, m, j, f_roll, g) = (0.52, 10000.0, 14.0, 0.008, 9.81);
    let accel = (2000.0 / r - f_roll * m * g) / (m + 2.0 * j / (r * r));
    let measured = (v4 - v2) / 2.0;
    println!("acceleration from 2 to 4 s: {measured:.5} m/s² (closed form {accel:.5}); speed at 4 s {v4:.3} m/s");
    assert!((measured / accel - 1.0).abs() < 0.01, "{measured} vs {accel}");
}

#[test]
fn a_detached_part_without_a_wheel_is_still_refused() {
    let text = text("1.0")
        + "\n[blocks.j]\ntype = \"inertia\"\n[blocks.s]\ntype = \"shaft\"\n[blocks.k]\ntype = \"inertia\"\n";
    let text = text.replace("connect = [", "connect = [[\"j.a\", \"s.a\"], [\"s.b\", \"k.a\"], ");
    let desc = Description::parse(&text, "road.toml").unwrap();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles");
    let e = Assembly::new(&desc, &NoOverrides, &dir).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("is not connected to the drivetrain of"), "{e}");
}

#[test]
fn an_input_beside_an_output_of_its_name_is_the_signal_command_and_a_gear_is_an_integer() {
    let text = "name = \"g\"\nconnect = [[\"j.a\", \"s.a\"], [\"s.b\", \"box.in\"], [\"box.out\", \"k.a\"]]\n\
                [blocks.j]\ntype = \"inertia\"\n[blocks.s]\ntype = \"shaft\"\n\
                [blocks.box]\ntype = \"gearbox_7r\"\ngear = \"input\"\nrange = \"input\"\n[blocks.k]\ntype = \"inertia\"\n";
    let itf = Interface::of(&Description::parse(text, "g.toml").unwrap()).unwrap();
    let inputs: Vec<(&str, bool)> = itf.inputs.iter().map(|i| (i.name.as_str(), i.integer)).collect();
    assert_eq!(inputs, [("box.gear_command", true), ("box.range", true)]);
    assert!(itf.outputs.iter().any(|o| o.name == "box.gear"), "the engaged gear keeps its name");
}
