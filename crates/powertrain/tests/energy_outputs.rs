//! The energy the gearbox and differential FMUs report as lost (`E_loss`), against the mesh's
//! closed form and the blocks' energy balance: port work (constant torques held over the run,
//! so the work is torque times angle) minus the kinetic energy gained.

use powertrain::differential::StandaloneDifferential;
use powertrain::gearbox::{Box7R, StandaloneGearbox};
use powertrain::standalone::Standalone;

/// The block built at its defaults with `changes`, its inputs `inputs`, stepped for `t` s.
fn run<S: Standalone>(
    changes: &[(&str, f64)],
    inputs: &[f64],
    t: f64,
    n_out: usize,
) -> (Vec<f64>, impl Fn(&str) -> f64) {
    let changes: Vec<(String, f64)> = changes.iter().map(|(n, x)| (n.to_string(), *x)).collect();
    let value = move |name: &str| {
        changes
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, x)| *x)
            .unwrap_or_else(|| S::FACE.all_params().find(|p| p.name == name).unwrap().default)
    };
    let mut block = S::build(&value, inputs).unwrap();
    let h = value("internal_step");
    let n = (t / h).round() as usize;
    block.advance(inputs, 0.0, n as f64 * h, n).unwrap();
    let mut out = vec![0.0; n_out];
    block.outputs(inputs, &mut out);
    (out, value)
}

#[test]
fn the_gearbox_loses_one_minus_its_efficiency_of_the_mesh_power() {
    // Gear 2, T_in = 200 N.m driving, T_out = 50 N.m load, from rest: constant accelerations,
    // ω_in = i·ω_out. With the mesh torque T_m on the input side,
    //   J_in·ω̇_in = T_in − T_m,   J_out·ω̇_out = η·i·T_m − T_out
    // ⇒ T_m = (J_out·T_in + i·J_in·T_out)/(J_out + η·i²·J_in), and the mesh loses
    // (1 − η)·T_m·ω_in, i.e. (1 − η)·T_m·Δφ_in over the run.
    let (t_in, t_out) = (200.0, 50.0);
    let (out, p) = run::<StandaloneGearbox<Box7R>>(&[], &[t_in, t_out, 2.0, 0.0], 1.0, 7);
    let (w_in, phi_in, w_out, phi_out, i, loss) = (out[0], out[1], out[2], out[3], out[5], out[6]);
    let (j_in, j_out, eta) = (p("J_in"), p("J_out"), p("efficiency"));
    assert!(i > 1.0 && eta < 1.0, "{i} {eta}");
    let t_m = (j_out * t_in + i * j_in * t_out) / (j_out + eta * i * i * j_in);
    let mesh = (1.0 - eta) * t_m * phi_in;
    let books = t_in * phi_in - t_out * phi_out - 0.5 * (j_in * w_in * w_in + j_out * w_out * w_out);
    println!("gear {i:.3}: E_loss {loss:.3} J, (1 − η)·T_m·Δφ_in {mesh:.3} J, port work − kinetic {books:.3} J");
    assert!(loss > 100.0, "{loss}");
    assert!((loss / mesh - 1.0).abs() < 1e-6, "{loss} vs {mesh}");
    assert!((loss / books - 1.0).abs() < 1e-6, "{loss} vs {books}");
}

#[test]
fn the_differential_loss_is_its_port_work_less_its_kinetic_energy() {
    // Pinion driven at 300 N.m, the two sides loaded unequally (the side gears turn at
    // different speeds through the spider gears), from rest, for 1 s.
    let (t_in, t_l, t_r) = (300.0, 310.0, 290.0);
    let (out, p) = run::<StandaloneDifferential>(&[], &[t_in, t_l, t_r, 0.0], 1.0, 9);
    let (w_in, phi_in, w_l, phi_l, w_r, phi_r, loss) = (out[0], out[1], out[2], out[3], out[4], out[5], out[8]);
    let kinetic = 0.5 * (p("J_in") * w_in * w_in + p("J_l") * w_l * w_l + p("J_r") * w_r * w_r);
    let work = t_in * phi_in - t_l * phi_l - t_r * phi_r;
    println!(
        "E_loss {loss:.3} J of port work {work:.3} J (kinetic {kinetic:.3} J); sides at {w_l:.3} and {w_r:.3} rad/s"
    );
    assert!((w_l - w_r).abs() > 1.0, "the sides turn at different speeds");
    assert!(loss > 0.01 * work && loss < 0.2 * work, "{loss} of {work}");
    assert!((loss - (work - kinetic)).abs() < 1e-6 * work, "{loss} vs {}", work - kinetic);
}
