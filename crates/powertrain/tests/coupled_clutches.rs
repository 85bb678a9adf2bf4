//! Modelica.Mechanics.Rotational.Examples.CoupledClutches against Dymola's reference result
//! (validation/reference/CoupledClutches, DASSL at tolerance 1e-6; origin and licence in its README).
//!
//! Four inertias of 1 kg·m² joined by three clutches (μ 0.5, peak 1.1, fn_max 20 N, cgeo 1):
//! J1 starts at 10 rad/s and is driven by 10·sin(2π·5·t) N·m; clutch 1 is pressed with
//! max(0, sin(2π·0.2·t + π/2)), clutch 2 from 0.4 s, clutch 3 from 0.9 s.
#![allow(clippy::disallowed_methods, reason = "closed-form references and test signals may use the platform's libm")]

use powertrain::solver::{Coupling, Mode};
use powertrain::{Method, NetworkBuilder, Ports};
use std::f64::consts::PI;
use std::path::PathBuf;

struct Reference {
    t: Vec<f64>,
    /// Speeds of J1..J4.
    w: [Vec<f64>; 4],
    /// Friction mode of each clutch (-1, 0 stuck, 1, 2 free).
    mode: [Vec<i32>; 3],
}

fn reference() -> Reference {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../validation/reference/CoupledClutches/CoupledClutches.csv");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut r = Reference { t: vec![], w: Default::default(), mode: Default::default() };
    for line in text.lines().skip(1) {
        let f: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        r.t.push(f[0]);
        let w1 = f[2];
        let w2 = w1 + f[4];
        let w3 = w2 + f[6];
        let w4 = w3 + f[8];
        for (k, w) in [w1, w2, w3, w4].into_iter().enumerate() {
            r.w[k].push(w);
        }
        for k in 0..3 {
            r.mode[k].push(f[9 + 3 * k] as i32);
        }
    }
    r
}

/// Instants at which a clutch enters (lock) or leaves (unlock) the stuck mode.
fn transitions(t: &[f64], stuck: &[bool]) -> Vec<(f64, bool)> {
    (1..t.len()).filter(|&i| stuck[i] != stuck[i - 1]).map(|i| (t[i], stuck[i])).collect()
}

fn normal_force(k: usize, t: f64) -> f64 {
    match k {
        0 => (2.0 * PI * 0.2 * t + PI / 2.0).sin().max(0.0),
        1 => (t >= 0.4) as u8 as f64,
        _ => (t >= 0.9) as u8 as f64,
    }
}

fn simulate(h: f64) -> (Vec<f64>, [Vec<f64>; 4], [Vec<bool>; 3]) {
    let mut b = NetworkBuilder::new();
    let j: Vec<usize> =
        (0..4).map(|k| b.body(&format!("J{}", k + 1), 1.0, if k == 0 { 10.0 } else { 0.0 }, 0.0)).collect();
    let drive = b.torque("torque", Ports::one(j[0], 1.0));
    let clutches: Vec<usize> = (0..3)
        .map(|k| b.coupling(&format!("clutch{}", k + 1), Coupling::friction(Ports::two(j[k], 1.0, j[k + 1], -1.0))))
        .collect();
    let mut net = b.build(h, Method::Implicit { order: 2 }).unwrap();
    let n = (1.5 / h).round() as usize;
    let mut t_out = vec![0.0];
    let mut w_out: [Vec<f64>; 4] = Default::default();
    let mut stuck: [Vec<bool>; 3] = Default::default();
    let record = |net: &powertrain::Network, w_out: &mut [Vec<f64>; 4], stuck: &mut [Vec<bool>; 3]| {
        for k in 0..4 {
            w_out[k].push(net.speed(j[k]));
        }
        for k in 0..3 {
            stuck[k].push(net.coupling(clutches[k]).unwrap().mode == Mode::Stuck);
        }
    };
    record(&net, &mut w_out, &mut stuck);
    for i in 0..n {
        let t = i as f64 * h;
        net.set_torque(drive, 10.0 * (2.0 * PI * 5.0 * t).sin());
        for (k, &clutch) in clutches.iter().enumerate() {
            let fn_ = 20.0 * normal_force(k, t);
            net.coupling_mut(clutch).unwrap().set_capacity(1.1 * 0.5 * fn_, 0.5 * fn_);
        }
        net.step().unwrap();
        t_out.push((i + 1) as f64 * h);
        record(&net, &mut w_out, &mut stuck);
    }
    (t_out, w_out, stuck)
}

/// The same model from its description file, validation/CoupledClutches.toml.
#[allow(clippy::type_complexity, reason = "the step and the traces, destructured at the one call site")]
fn simulate_description() -> (f64, Vec<f64>, [Vec<f64>; 4], [Vec<bool>; 3]) {
    use powertrain::assembly::{Assembly, Description, NoOverrides};
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../validation/CoupledClutches.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let desc = Description::parse(&text, "CoupledClutches.toml").unwrap();
    let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap_or_else(|| panic!("no output {n}"));
    let wi: Vec<usize> = (1..=4).map(|k| idx(&format!("J{k}.w"))).collect();
    let si: Vec<usize> = (1..=3).map(|k| idx(&format!("clutch{k}.stuck"))).collect();
    let h = desc.solver.internal_step;
    let mut out = vec![0.0; names.len()];
    let mut t = vec![0.0];
    let mut w: [Vec<f64>; 4] = Default::default();
    let mut stuck: [Vec<bool>; 3] = Default::default();
    let mut record = |a: &mut Assembly, w: &mut [Vec<f64>; 4], stuck: &mut [Vec<bool>; 3]| {
        a.outputs(&mut out);
        for k in 0..4 {
            w[k].push(out[wi[k]]);
        }
        for k in 0..3 {
            stuck[k].push(out[si[k]] > 0.5);
        }
    };
    record(&mut a, &mut w, &mut stuck);
    let n = (desc.experiment.stop_time / h).round() as usize;
    for i in 0..n {
        a.step().unwrap();
        t.push((i + 1) as f64 * h);
        record(&mut a, &mut w, &mut stuck);
    }
    (h, t, w, stuck)
}

#[test]
fn coupled_clutches_from_the_network_match_dymola() {
    let h = 5e-4; // the reference's output interval
    let (t, w, stuck) = simulate(h);
    compare(h, &t, &w, &stuck);
}

#[test]
fn coupled_clutches_from_the_description_file_match_dymola() {
    let (h, t, w, stuck) = simulate_description();
    compare(h, &t, &w, &stuck);
}

#[allow(clippy::needless_range_loop, reason = "the reference's and our traces of body (clutch) k are indexed together")]
fn compare(h: f64, t: &[f64], w: &[Vec<f64>; 4], stuck: &[Vec<bool>; 3]) {
    let r = reference();
    // The reference repeats a time at each event; compare with our value at the same instant.
    let at = |tr: f64| ((tr / h).round() as usize).min(t.len() - 1);
    for k in 0..4 {
        let lo = r.w[k].iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = r.w[k].iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let worst = (0..r.t.len()).map(|i| (w[k][at(r.t[i])] - r.w[k][i]).abs()).fold(0.0, f64::max);
        eprintln!(
            "J{}: max deviation {:.4} rad/s = {:.3}% of the range {:.2}",
            k + 1,
            worst,
            100.0 * worst / (hi - lo),
            hi - lo
        );
        assert!(worst <= 0.005 * (hi - lo), "J{}: {worst} vs range {}", k + 1, hi - lo);
    }
    for k in 0..3 {
        let ref_stuck: Vec<bool> = r.mode[k].iter().map(|&m| m == 0).collect();
        let expected = transitions(&r.t, &ref_stuck);
        let got = transitions(t, &stuck[k]);
        eprintln!("clutch{}: reference {:?}\n          ours      {:?}", k + 1, expected, got);
        assert_eq!(expected.len(), got.len(), "clutch{}: number of lock/unlock events", k + 1);
        for (e, g) in expected.iter().zip(&got) {
            assert_eq!(e.1, g.1);
            assert!((e.0 - g.0).abs() <= 2e-3, "clutch{}: event at {} vs reference {}", k + 1, g.0, e.0);
        }
    }
}
