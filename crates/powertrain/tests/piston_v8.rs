//! Piston engine (default V8 diesel from the gas-pressure model) against the Engine block.
//!
//! - The map: each row's cycle mean is its load; motored peak pressure p_in·ε^n at TDC; a
//!   plausible full-load peak pressure and indicated efficiency.
//! - Rigid crank at constant speed: the cycle-mean torque of the eight cylinders equals the
//!   Engine block's torque (same speed and throttle, governors included) and the torque holds
//!   only the firing harmonics (multiples of 4 per revolution for the V8, 2 for an inline 4).
//! - Dynamic: on the dynamometer the elastic V8 (damper, four throws, flywheel) delivers the
//!   Engine block's torque within 2 % at several speeds and loads, the fundamental of the crank
//!   torque ripple is the firing frequency, and it idles within 2 % against a drag.
#![allow(clippy::disallowed_methods, reason = "closed-form references and test signals may use the platform's libm")]

use powertrain::dynamometer::{Dynamometer, DynoParams};
use powertrain::engine::{EngineMap, RPM};
use powertrain::piston::{CylinderMap, Layout, PistonConfig, PistonEngine};
use powertrain::solver::{ElemEval, ElemJac, ElemState, ElementPhysics};
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-12)
}

/// Amplitudes of harmonics k = 1..kmax of samples covering exactly one period; [0] is the mean.
fn harmonics(x: &[f64], kmax: usize) -> Vec<f64> {
    let n = x.len() as f64;
    (0..=kmax)
        .map(|k| {
            let (mut re, mut im) = (0.0, 0.0);
            for (i, v) in x.iter().enumerate() {
                let a = 2.0 * PI * k as f64 * i as f64 / n;
                re += v * a.cos();
                im += v * a.sin();
            }
            if k == 0 {
                re / n // the signed mean
            } else {
                2.0 * (re * re + im * im).sqrt() / n
            }
        })
        .collect()
}

#[test]
fn map_rows_and_gas_model_are_consistent() {
    let cfg = PistonConfig::default_v8();
    let m = cfg.cylinder_model().unwrap();
    let map = &m.map;
    assert_eq!(map.n_angle, 720);
    for k in 0..map.loads.len() {
        assert!((map.row_mean(k) - map.loads[k]).abs() < 1e-9 * (1.0 + map.loads[k].abs()));
    }
    assert!(map.loads[0].abs() < 1e-9, "the first row is the motored cylinder: {}", map.loads[0]);
    assert!(map.heat_release.windows(2).all(|w| w[1] > w[0]) && map.heat_release[0].abs() < 1e-6);
    // Motored peak pressure at firing TDC (θ = 2π, index 360): p_in·ε^n.
    let g = cfg.geometry;
    let p0 = CylinderMap::model_pressure(&g, &cfg.gas, 0.0, 720);
    let expected = cfg.gas.p_intake * g.compression_ratio.powf(cfg.gas.n_poly);
    assert!(rel(p0[360], expected) < 1e-12, "{} vs {expected}", p0[360]);
    // Full load: the top row.
    let q = *map.heat_release.last().unwrap();
    let p = CylinderMap::model_pressure(&g, &cfg.gas, q, 720);
    let (imax, pmax) = p.iter().enumerate().fold((0, 0.0), |a, (i, &v)| if v > a.1 { (i, v) } else { a });
    let work = map.loads.last().unwrap() * 4.0 * PI;
    let eta = work / q;
    println!(
        "full-load row: Q {q:.0} J, peak {:.1} bar at {:.0} deg ATDC, indicated efficiency {eta:.3}",
        pmax / 1e5,
        imax as f64 - 360.0
    );
    assert!(pmax > 1.2e7 && pmax < 2.5e7, "peak pressure {} bar", pmax / 1e5);
    assert!(imax > 360 && imax < 390, "peak at {} deg", imax);
    assert!(eta > 0.40 && eta < 0.65, "indicated efficiency {eta}");
}

/// Total torque of a rigid crank at constant speed over one cycle, `n` samples.
fn rigid_crank_torque(e: &PistonEngine, w: f64, u: f64, n: usize) -> Vec<f64> {
    let m = e.model();
    (0..n)
        .map(|i| {
            let phi = i as f64 * 4.0 * PI / n as f64;
            (0..e.n_cylinders()).map(|c| m.torque(phi + e.cylinder(c).phase, w, u)).sum()
        })
        .collect()
}

#[test]
fn rigid_crank_mean_equals_the_engine_block_and_holds_only_firing_harmonics() {
    let e = PistonEngine::default_v8(1000.0 * RPM).unwrap();
    let map = EngineMap::default_truck();
    for rpm in [700.0, 1100.0, 1500.0, 1800.0, 2000.0, 2150.0] {
        for u in [0.0, 0.3, 0.7, 1.0] {
            let w = rpm * RPM;
            let t = rigid_crank_torque(&e, w, u, 2880);
            let h = harmonics(&t, 40);
            let target = map.torque(w, u);
            assert!(
                (h[0] - target).abs() < 1e-3 * target.abs().max(50.0),
                "{rpm} rpm u {u}: mean {} vs {target}",
                h[0]
            );
            // Per-cycle harmonic 8 = 4 per revolution (the V8 firing frequency) dominates; the
            // others below it are absent (identical cylinders 90° apart).
            let fund = h[8];
            assert!(fund > 100.0, "{rpm} rpm u {u}: firing harmonic {fund}");
            for (k, &hk) in h.iter().enumerate().skip(1) {
                if k % 8 != 0 {
                    assert!(hk < 1e-6 * fund, "{rpm} rpm u {u}: harmonic {k} = {hk} (fund {fund})");
                } else {
                    assert!(
                        hk <= fund * 1.0000001,
                        "{rpm} rpm u {u}: harmonic {k} = {hk} above the fundamental {fund}"
                    );
                }
            }
        }
    }
}

#[test]
fn inline_four_fires_twice_per_revolution() {
    let mut cfg = PistonConfig::default_v8();
    cfg.layout = Layout::inline(&[0.0, 180.0, 180.0, 0.0], &[1, 3, 4, 2]);
    cfg.j_throw = 0.2;
    let e = PistonEngine::new(&cfg, 1000.0 * RPM, 5e-5, powertrain::Method::Implicit { order: 2 }).unwrap();
    let t = rigid_crank_torque(&e, 1400.0 * RPM, 1.0, 2880);
    let h = harmonics(&t, 20);
    assert!(rel(h[0], cfg.engine.torque(1400.0 * RPM, 1.0)) < 1e-3);
    let kmax = (1..=20).max_by(|&a, &b| h[a].partial_cmp(&h[b]).unwrap()).unwrap();
    assert_eq!(kmax, 4, "dominant per-cycle harmonic {kmax} (2 per revolution expected)");
    assert!((1..4).all(|k| h[k] < 1e-6 * h[4]));
}

#[test]
fn inconsistent_firing_order_is_refused() {
    let mut cfg = PistonConfig::default_v8();
    cfg.layout.firing_order = vec![1, 2, 3, 4, 5, 6, 7, 8];
    let err = PistonEngine::new(&cfg, 0.0, 5e-5, powertrain::Method::Implicit { order: 2 }).unwrap_err();
    assert!(err.contains("cylinder 3") && err.contains("TDC"), "{err}");
    cfg.layout.firing_order = vec![1, 2, 7, 3, 4, 5, 6, 6];
    assert!(PistonEngine::new(&cfg, 0.0, 5e-5, powertrain::Method::Rk4).unwrap_err().contains("once"));
}

#[test]
fn cylinder_element_jacobian_matches_finite_differences() {
    let e = PistonEngine::default_v8(1000.0 * RPM).unwrap();
    let c = e.cylinder(2);
    let nb = e.network().n_bodies();
    let b = c.ports.body[0];
    for (w, wf, phi, u) in [
        (90.0, 91.0, 0.3, 1.0),
        (150.0, 149.0, 6.5, 0.5),
        (200.0, 200.5, 10.0, 0.0),
        (69.0, 68.5, 1.0, 0.0),
        (225.0, 226.0, 2.0, 1.0),
    ] {
        let mut cyl = c.clone();
        cyl.throttle = u;
        let phis = vec![phi; nb];
        let eval = |w: f64, x: f64| {
            let mut ws = vec![w; nb];
            ws[b] = w;
            let mut out = ElemEval::default();
            cyl.eval(&ElemState { w: &ws, phi: &phis, x, time: 0.0 }, &mut out);
            (out.torque[0], out.dx)
        };
        let mut jac = ElemJac::default();
        cyl.jacobian(&ElemState { w: &vec![w; nb], phi: &phis, x: wf, time: 0.0 }, &mut jac);
        let d = 1e-5;
        let (tp, xp) = eval(w + d, wf);
        let (tm, xm) = eval(w - d, wf);
        let (tq, xq) = eval(w, wf + d);
        let (tn, xn) = eval(w, wf - d);
        let close = |a: f64, b: f64| (a - b).abs() < 1e-4 * (1.0 + b.abs());
        assert!(close(jac.ww[0][0], (tp - tm) / (2.0 * d)), "w {w}: ww {} vs {}", jac.ww[0][0], (tp - tm) / (2.0 * d));
        assert!(close(jac.wx[0], (tq - tn) / (2.0 * d)), "w {w}: wx {} vs {}", jac.wx[0], (tq - tn) / (2.0 * d));
        assert!(close(jac.xw[0], (xp - xm) / (2.0 * d)) && close(jac.xx, (xq - xn) / (2.0 * d)));
    }
}

fn dyno(e: PistonEngine) -> Dynamometer<PistonEngine> {
    Dynamometer::new(e, DynoParams { window_cycles: 4.0, tolerance: 2e-4, max_time: 20.0, ..DynoParams::default() })
        .unwrap()
}

#[test]
fn elastic_v8_on_the_dynamometer_delivers_the_engine_block_torque_within_2_percent() {
    let map = EngineMap::default_truck();
    let mut d = dyno(PistonEngine::default_v8(1000.0 * RPM).unwrap());
    for (rpm, u) in [(1000.0, 1.0), (1500.0, 1.0), (1800.0, 0.5), (1300.0, 0.0)] {
        let w = rpm * RPM;
        let (t, p) = d.run_to_steady(w, u).unwrap();
        let target = map.torque(w, u);
        println!(
            "{rpm} rpm u {u}: piston {t:.1} N·m, engine block {target:.1} N·m ({:+.3} %)",
            100.0 * (t - target) / target
        );
        assert!(rel(t, target) < 0.02, "{rpm} rpm u {u}: {t} vs {target}");
        assert!(rel(p, target * w) < 0.02);
    }
}

#[test]
fn crank_torque_ripple_fundamental_is_the_firing_frequency() {
    let rpm = 1200.0;
    let w = rpm * RPM;
    let mut d = dyno(PistonEngine::default_v8(w).unwrap());
    d.run_to_steady(w, 1.0).unwrap();
    // Record the torque into the flywheel over 8 cycles at (nearly) constant speed.
    let h = d.engine().network().step_size();
    let cycle = 4.0 * PI / w;
    let n = (8.0 * cycle / h).round() as usize;
    let mut torque = Vec::with_capacity(n);
    let mut speed_min = f64::MAX;
    let mut speed_max = f64::MIN;
    for _ in 0..n {
        d.step(1.0).unwrap();
        torque.push(d.engine().crank_torque());
        let s = d.engine().speed();
        speed_min = speed_min.min(s);
        speed_max = speed_max.max(s);
    }
    assert!((speed_max - speed_min) / w < 0.05, "speed ripple {} rpm", (speed_max - speed_min) / RPM);
    // Harmonic j of the 8-cycle window is frequency j/8 per cycle; per-revolution order j/16.
    let a = harmonics(&torque, 16 * 12);
    let jmax = (1..a.len()).max_by(|&x, &y| a[x].partial_cmp(&a[y]).unwrap()).unwrap();
    let order = jmax as f64 / 16.0;
    println!("dominant order {order} per revolution, amplitude {:.0} N·m, mean {:.0} N·m", a[jmax], a[0]);
    assert_eq!(jmax, 64, "dominant order {order} per revolution, firing is 4 (amplitudes {:?})", &a[..70]);
    let f = order * rpm / 60.0;
    assert!((f - 80.0).abs() < 1e-9, "firing frequency {f} Hz");
    // Nothing below the firing frequency comes close.
    assert!(a[1..64].iter().all(|&v| v < 0.2 * a[64]), "sub-firing content {:?}", &a[1..64]);
}

#[test]
fn piston_engine_idles_within_2_percent_against_a_drag() {
    let mut d = dyno(PistonEngine::default_v8(800.0 * RPM).unwrap());
    let m = d.run_load_to_steady(100.0, 0.0).unwrap();
    assert!(rel(m.speed, 650.0 * RPM) < 0.02, "{} rpm", m.speed / RPM);
}

#[test]
fn flywheel_mean_is_the_engine_block_torque_less_the_torsional_damping_losses() {
    // At 1800 rpm full load: over whole cycles, the cylinders' work minus the work dissipated in
    // the damper and crank-section damping is the work delivered to the dynamometer.
    let map = EngineMap::default_truck();
    let w = 1800.0 * RPM;
    let mut d = dyno(PistonEngine::default_v8(w).unwrap());
    d.run_to_steady(w, 1.0).unwrap();
    let e = d.engine();
    let springs: Vec<usize> = std::iter::once(e.damper_element()).chain(e.section_elements().iter().copied()).collect();
    // The cylinders with their friction: the Coulomb part is the throws' friction couplings.
    let cyls: Vec<usize> = e.cylinder_elements().iter().chain(e.friction_elements()).copied().collect();
    let net = e.network();
    let work0: Vec<f64> = springs.iter().map(|&s| net.work(s)).collect();
    let stored0: Vec<f64> = springs.iter().map(|&s| net.stored_energy(s)).collect();
    let cyl0: f64 = cyls.iter().map(|&c| net.work(c)).sum();
    let load0 = net.work(e.load_element());
    let ke0 = net.kinetic_energy();
    let t0 = d.time();
    let m = d.run_for(8.0 * 4.0 * PI / w, 1.0).unwrap();
    let dt = d.time() - t0;
    let e = d.engine();
    let net = e.network();
    let diss: f64 =
        springs.iter().enumerate().map(|(i, &s)| -(net.work(s) - work0[i]) - (net.stored_energy(s) - stored0[i])).sum();
    let cyl_work: f64 = cyls.iter().map(|&c| net.work(c)).sum::<f64>() - cyl0;
    let load_work = net.work(e.load_element()) - load0;
    // The network's energy balance over the window (work integrated by the trapezoid rule).
    let stored1: f64 = springs.iter().map(|&s| net.stored_energy(s)).sum();
    let balance = cyl_work + load_work - (net.kinetic_energy() - ke0) - (stored1 - stored0.iter().sum::<f64>()) - diss;
    assert!(balance.abs() < 2e-5 * cyl_work, "energy balance off by {balance} J of {cyl_work} J");
    assert!(diss > 0.0);
    // Cylinders: the Engine block's torque at the same speed and load (cycle mean, to 0.2 %).
    let cyl_mean = cyl_work / (m.speed * dt);
    let target = map.torque(w, 1.0);
    println!(
        "cylinders {cyl_mean:.1} N·m, engine block {target:.1}, damping {:.2} N·m, flywheel {:.1}",
        diss / (m.speed * dt),
        m.torque
    );
    assert!(rel(cyl_mean, target) < 2e-3, "cylinders {cyl_mean} vs {target}");
    // Flange: the dynamometer's measured mean = cylinders − damping losses (the rest is the
    // difference between the last window and this energy window: tiny).
    assert!(
        rel(m.torque, cyl_mean - diss / (m.speed * dt)) < 1e-3,
        "flange {} vs {}",
        m.torque,
        cyl_mean - diss / (m.speed * dt)
    );
}

#[test]
fn cycle_mean_converges_in_the_internal_step() {
    let w = 1400.0 * RPM;
    let mut means = vec![];
    for h in [1e-4, 5e-5, 2.5e-5] {
        let e =
            PistonEngine::new(&PistonConfig::default_v8(), w, h, powertrain::Method::Implicit { order: 2 }).unwrap();
        let mut d = dyno(e);
        means.push(d.run_to_steady(w, 0.8).unwrap().0);
    }
    println!("means at h = 1e-4, 5e-5, 2.5e-5: {means:?}");
    assert!(rel(means[1], means[2]) < 1e-3 && rel(means[0], means[2]) < 2e-3, "{means:?}");
}
