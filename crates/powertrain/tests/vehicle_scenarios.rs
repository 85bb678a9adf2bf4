//! The paper's start / shift / brake-to-stop run of the 6x6 truck and the other presets,
//! checked against physics: gear order, engine speed range, the power balance in top gear,
//! standstill, the energy audit, and convergence in the internal step.

use powertrain::assembly::{Assembly, Description, NoOverrides};
use std::f64::consts::PI;
use std::path::PathBuf;
use std::sync::OnceLock;

const RPM: f64 = PI / 30.0;

struct Trace {
    names: Vec<String>,
    t: Vec<f64>,
    rows: Vec<Vec<f64>>,
    desc: Description,
}

impl Trace {
    fn col(&self, name: &str) -> Vec<f64> {
        let i = self.names.iter().position(|n| n == name).unwrap_or_else(|| panic!("no output {name}"));
        self.rows.iter().map(|r| r[i]).collect()
    }
}

fn description(name: &str) -> (Description, PathBuf) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles").join(format!("{name}.toml"));
    let text = std::fs::read_to_string(&path).unwrap();
    (Description::parse(&text, &format!("{name}.toml")).unwrap(), path)
}

/// Runs a preset over its default experiment, sampling every 10 ms.
fn run(name: &str, internal_step: Option<f64>) -> Trace {
    let (mut desc, path) = description(name);
    if let Some(h) = internal_step {
        desc.solver.internal_step = h;
    }
    let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let mut out = vec![0.0; names.len()];
    let comm = 0.01;
    let n = (desc.experiment.stop_time / comm).round() as usize;
    let mut tr = Trace { names, t: vec![], rows: vec![], desc: desc.clone() };
    a.outputs(&mut out);
    tr.t.push(0.0);
    tr.rows.push(out.clone());
    for i in 1..=n {
        a.advance(comm, desc.solver.internal_step).unwrap();
        a.outputs(&mut out);
        tr.t.push(i as f64 * comm);
        tr.rows.push(out.clone());
    }
    tr
}

fn truck() -> &'static Trace {
    static T: OnceLock<Trace> = OnceLock::new();
    T.get_or_init(|| run("vehicle6x6", None))
}

fn gear_sequence(tr: &Trace) -> Vec<i64> {
    let mut seq: Vec<i64> = Vec::new();
    for g in tr.col("gearbox.gear") {
        let g = g as i64;
        if g != 0 && seq.last() != Some(&g) {
            seq.push(g);
        }
    }
    seq
}

#[test]
fn gears_1_to_7_are_engaged_in_order() {
    assert_eq!(gear_sequence(truck()), (1..=7).collect::<Vec<_>>());
}

#[test]
fn after_launch_the_engine_stays_between_idle_and_its_maximum_speed() {
    let tr = truck();
    let w = tr.col("engine.speed");
    for (t, w) in tr.t.iter().zip(&w) {
        if *t > 2.5 {
            let rpm = w / RPM;
            assert!((0.95 * 650.0..=1.05 * 2100.0).contains(&rpm), "{rpm} rpm at {t} s");
        }
    }
}

#[test]
fn no_output_is_ever_nan() {
    for r in &truck().rows {
        assert!(r.iter().all(|x| x.is_finite()));
    }
}

#[test]
fn top_gear_acceleration_follows_the_power_balance() {
    // m_eff·a = η·P_e/v − P_slip/v − f_r·m·g − ½·ρ·C_dA·v², with every inertia reflected to the
    // vehicle through the top gear (1.0) and the axle ratio 4.7 at r_e 0.52 m, and the driveline
    // efficiency along the power path: gearbox 0.97 · transfer 0.98 · axle 0.96, with the 2/3
    // that goes to the bogie also through the inter-axle differential (0.98).
    let tr = truck();
    let (m, g, f_r, cda, rho) = (41000.0, 9.81, 0.008, 5.25, 1.2);
    let (r, i_axle) = (0.52, 4.7);
    let k = i_axle / r;
    let j_engine_side = 3.5 + 0.01 + 0.2 + 0.05; // crank, clutch plate, disc, gearbox input
    let j_prop_side = 0.1 + 3.0 * 0.05 + 3.0 * 0.05 + 3.0 * 0.05; // gearbox out, transfer, bogie, pinions
    let j_wheel_side = 6.0 * 14.0 + 6.0 * 0.1; // wheels and differential side gears
    let m_eff = m + j_wheel_side / (r * r) + (j_prop_side + j_engine_side) * k * k;
    let eta = 0.97 * 0.98 * 0.96 * (1.0 / 3.0 + 2.0 / 3.0 * 0.98);
    let (v, p_e, phase, gear) =
        (tr.col("vehicle.speed"), tr.col("engine.power"), tr.col("control.phase"), tr.col("gearbox.gear"));
    let wheels: Vec<String> = ["1l", "1r", "2l", "2r", "3l", "3r"].iter().map(|w| format!("wheel_{w}")).collect();
    let (fx, ww): (Vec<Vec<f64>>, Vec<Vec<f64>>) =
        wheels.iter().map(|w| (tr.col(&format!("{w}.Fx")), tr.col(&format!("{w}.speed")))).unzip();
    let mut checked = 0;
    for (i, t) in tr.t.iter().enumerate() {
        if ![35.0, 42.0, 49.0].iter().any(|s: &f64| (t - s).abs() < 1e-9) {
            continue;
        }
        assert_eq!((phase[i], gear[i]), (2.0, 7.0), "in top gear, driving, at {t}");
        let a_measured = (v[i + 50] - v[i - 50]) / 1.0;
        let p_slip: f64 = (0..6).map(|w| fx[w][i] * (r * ww[w][i] - v[i])).sum();
        let force = (eta * p_e[i] - p_slip) / v[i] - f_r * m * g - 0.5 * rho * cda * v[i] * v[i];
        let a_predicted = force / m_eff;
        assert!(
            (a_measured - a_predicted).abs() < 0.02 * a_predicted,
            "{t} s: a = {a_measured} vs power balance {a_predicted}"
        );
        checked += 1;
    }
    assert_eq!(checked, 3);
}

#[test]
fn the_truck_stops_and_stays_stopped_and_distance_never_decreases() {
    let tr = truck();
    let (v, d, phase) = (tr.col("vehicle.speed"), tr.col("vehicle.distance"), tr.col("control.phase"));
    let hold = phase.iter().position(|&p| p == 7.0).expect("the run reaches standstill and holds");
    assert!(tr.t[hold] < 90.0, "stopped at {} s, with time to stand", tr.t[hold]);
    for (i, &vi) in v.iter().enumerate().skip(hold) {
        assert!(vi.abs() < 0.01, "moving at {vi} m/s at {} s", tr.t[i]);
    }
    let last = v.len() - 1;
    assert!(
        v[last].abs() < 1e-9 && (d[last] - d[hold + 500]).abs() < 1e-6,
        "no creep: {} m/s, {} m",
        v[last],
        d[last] - d[hold + 500]
    );
    for i in 1..d.len() {
        assert!(d[i] >= d[i - 1] - 1e-9, "distance decreased by {} at {} s", d[i - 1] - d[i], tr.t[i]);
    }
}

#[test]
fn the_energy_audit_closes_to_a_tenth_of_a_percent_of_engine_work() {
    let tr = truck();
    let (work, balance) = (tr.col("energy.engine_work"), tr.col("energy.balance"));
    let final_work = *work.last().unwrap();
    assert!(final_work > 1e7, "engine work {final_work} J");
    let worst = work.iter().zip(&balance).map(|(w, b)| b.abs() / w.abs().max(1e3)).fold(0.0, f64::max);
    eprintln!(
        "energy balance {:.1} J of {final_work:.4e} J at the end, at worst {worst:.2e} of the engine work",
        balance.last().unwrap()
    );
    for (w, b) in work.iter().zip(&balance) {
        assert!(b.abs() <= 0.001 * w.abs().max(1e3), "balance {b} J at engine work {w} J");
    }
    for loss in ["clutch", "gears", "tire_slip", "rolling", "air", "brakes", "shafts"] {
        let l = *tr.col(&format!("energy.{loss}")).last().unwrap();
        assert!(l > 0.0, "{loss} loss {l} J");
    }
    // At standstill every joule the engine gave to the truck has been dissipated: the only
    // kinetic energy change left is the idling engine's (crank and clutch plate, 3.51 kg·m²).
    let kinetic = *tr.col("energy.kinetic").last().unwrap();
    let w = tr.col("engine.speed");
    let engine = 0.5 * 3.51 * (w.last().unwrap().powi(2) - w[0].powi(2));
    assert!(
        (kinetic - engine).abs() < 1e-6 * final_work,
        "kinetic energy change {kinetic} J vs the idling engine's {engine} J"
    );
}

#[test]
fn halving_the_internal_step_changes_the_traces_by_less_than_one_percent() {
    let (desc, _) = description("vehicle6x6");
    let fine = run("vehicle6x6", Some(0.5 * desc.solver.internal_step));
    let tr = truck();
    for (name, scale) in [("vehicle.speed", 1.0), ("engine.speed", 1.0)] {
        let (a, b) = (tr.col(name), fine.col(name));
        let range = a.iter().cloned().fold(0.0_f64, |m, x| m.max(x.abs())) * scale;
        let rms = ((0..a.len()).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
        let worst = (0..a.len()).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
        eprintln!(
            "{name}: rms difference {:.4}%, largest {:.3}% of the range",
            100.0 * rms / range,
            100.0 * worst / range
        );
        assert!(rms < 0.01 * range, "{name}: rms difference {rms} vs range {range}");
    }
}

#[test]
fn the_other_presets_run_their_own_launch_shifts_and_stop() {
    for name in ["vehicle4x2", "vehicle4x4", "vehicle6x4"] {
        let tr = run(name, None);
        let n_gears = tr
            .desc
            .block("control")
            .and_then(|b| b.entries.iter().find(|e| e.0 == "n_gears"))
            .map(|e| e.1.as_integer().unwrap())
            .unwrap();
        assert_eq!(gear_sequence(&tr), (1..=n_gears).collect::<Vec<_>>(), "{name}");
        let (v, phase, work, balance) =
            (tr.col("vehicle.speed"), tr.col("control.phase"), tr.col("energy.engine_work"), tr.col("energy.balance"));
        assert!(v.iter().cloned().fold(0.0, f64::max) > 15.0, "{name} reaches speed");
        let braking = phase.iter().position(|&p| p == 6.0).unwrap_or_else(|| panic!("{name} brakes"));
        let hold = (braking..v.len()).find(|&i| v[i].abs() < 0.01).unwrap_or_else(|| panic!("{name} stops"));
        assert!(v[hold..].iter().all(|v| v.abs() < 0.01), "{name} stays stopped");
        assert!(balance.last().unwrap().abs() < 0.005 * work.last().unwrap(), "{name} energy audit");
    }
}

/// One truth for the loads: each axle's load output is the sum of the loads its tires used
/// in the same step, at every sample of the default run (shift transients included), on every
/// preset; and the axle loads carry the truck's weight on the flat.
#[test]
fn axle_loads_are_the_loads_the_tires_used() {
    for name in ["vehicle6x6", "vehicle4x2", "vehicle4x4", "vehicle6x4"] {
        let tr = if name == "vehicle6x6" { truck() } else { &run(name, None) };
        let itf = powertrain::assembly::Interface::of(&tr.desc).unwrap();
        let value = |p: &str| itf.params.iter().find(|d| d.name == p).unwrap_or_else(|| panic!("{p}")).value;
        let axles = value("vehicle.axles") as usize;
        let wheels: Vec<(String, usize)> = tr
            .desc
            .blocks
            .iter()
            .filter(|b| b.kind == "wheel")
            .map(|b| (b.name.clone(), value(&format!("{}.axle", b.name)) as usize))
            .collect();
        for a in 1..=axles {
            let axle = tr.col(&format!("vehicle.axle[{a}].Fz"));
            let tires: Vec<Vec<f64>> =
                wheels.iter().filter(|(_, w)| *w == a).map(|(n, _)| tr.col(&format!("{n}.Fz"))).collect();
            assert!(!tires.is_empty(), "{name}: no wheel on axle {a}");
            for (i, load) in axle.iter().enumerate() {
                let used: f64 = tires.iter().map(|t| t[i]).sum();
                assert!(
                    (load - used).abs() <= 1e-9 * used.abs().max(1.0),
                    "{name}: axle {a} at t = {}: output {load} N, its tires used {used} N",
                    tr.t[i]
                );
            }
        }
        let weight = value("vehicle.mass") * value("vehicle.g");
        let total: f64 = (1..=axles).map(|a| tr.col(&format!("vehicle.axle[{a}].Fz"))[0]).sum();
        assert!((total - weight).abs() < 1e-9 * weight, "{name}: {total} N on the axles at rest, weight {weight} N");
    }
}

/// The vehicle's brake torque (what the control block's hill hold reads, and what an external
/// control block is given) is the sum of its wheels' brake torques at every sample; the 6x6's
/// brakes stop 41 t from its top speed, so the sum reaches at least the torque that decelerates
/// the truck at the rate it slows down with (F·r_e per wheel summed: m·|a|·r_e, less the
/// resistances' share), and it is zero while the truck drives.
#[test]
fn the_vehicle_brake_torque_is_the_sum_of_its_wheels() {
    let tr = truck();
    let total = tr.col("vehicle.brake_torque");
    let wheels: Vec<Vec<f64>> = tr
        .desc
        .blocks
        .iter()
        .filter(|b| b.kind == "wheel")
        .map(|b| tr.col(&format!("{}.brake_torque", b.name)))
        .collect();
    assert_eq!(wheels.len(), 6);
    for (i, t) in total.iter().enumerate() {
        let sum: f64 = wheels.iter().map(|w| w[i]).sum();
        assert!((t - sum).abs() <= 1e-9 * sum.abs().max(1.0), "t = {}: {t} N·m, wheels {sum} N·m", tr.t[i]);
    }
    let peak = total.iter().cloned().fold(0.0, f64::max);
    let itf = powertrain::assembly::Interface::of(&tr.desc).unwrap();
    let value = |p: &str| itf.params.iter().find(|d| d.name == p).unwrap_or_else(|| panic!("{p}")).value;
    let decel = tr.col("vehicle.acceleration").iter().cloned().fold(0.0, f64::min);
    let needed = value("vehicle.mass") * -decel * value("wheel_1l.r_e");
    assert!(peak > 0.5 * needed && peak < 1.5 * needed, "peak brake torque {peak} N·m, m·|a|·r_e = {needed} N·m");
    let driving = tr.t.iter().position(|&t| t >= 20.0).unwrap();
    assert_eq!(total[driving], 0.0, "brakes at 20 s");
}
