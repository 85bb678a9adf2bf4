//! Engine block (external characteristic) against its curves and governors.
//!
//! - Full and zero throttle against a steady load equal to the curve value: the engine stays at
//!   that speed and its torque equals the table value (the vehicle6x6.md points) to 0.1 %.
//! - Against a speed-dependent (fan-law) load the engine settles at the speed where load and
//!   curve meet, and its torque there equals the curve to 0.1 %.
//! - Idle: zero throttle against a drag holds idle within 2 %.
//! - Fuel cut: at and above the cut speed the torque is the motoring torque; a full-throttle
//!   engine without load runs up to below the cut speed and stays there.
//! - dT/dω (the Jacobian the implicit solver uses) matches finite differences.

use powertrain::engine::{interp, truck_motoring_at_rpm, Engine, EngineMap, PARAMS, RPM, TRUCK_FULL_LOAD_RPM};
use powertrain::Method;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-12)
}

const METHODS: [Method; 2] = [Method::Implicit { order: 2 }, Method::Rk4];

#[test]
fn full_throttle_against_the_curve_load_stays_at_the_table_point() {
    for method in METHODS {
        for &(rpm, t_table) in TRUCK_FULL_LOAD_RPM.iter().take(8) {
            let w0 = rpm * RPM;
            let mut e = Engine::default_truck(w0, 1e-3, method).unwrap();
            e.advance(1.0, t_table, 500).unwrap();
            assert!(rel(e.speed(), w0) < 1e-6, "{method:?} {rpm} rpm: speed drifted to {}", e.speed() / RPM);
            assert!(rel(e.torque(), t_table) < 1e-3, "{method:?} {rpm} rpm: T {} vs {t_table}", e.torque());
            assert!(rel(e.power(), t_table * w0) < 1e-3);
        }
    }
    // 1800 rpm is the paper's 325 kW point.
    let mut e = Engine::default_truck(1800.0 * RPM, 1e-3, Method::Implicit { order: 2 }).unwrap();
    e.advance(1.0, 1724.0, 10).unwrap();
    assert!(rel(e.power(), 325e3) < 2e-3, "P {}", e.power());
}

#[test]
fn zero_throttle_against_the_curve_load_gives_the_motoring_curve() {
    for method in METHODS {
        for rpm in [800.0, 1000.0, 1250.0, 1500.0, 1900.0, 2050.0] {
            let w0 = rpm * RPM;
            let t_mot = -80.0 - 140.0 * (rpm - 600.0) / 1500.0;
            let mut e = Engine::default_truck(w0, 1e-3, method).unwrap();
            // A negative load: the vehicle drives the engine (overrun).
            e.advance(0.0, t_mot, 500).unwrap();
            assert!(rel(e.speed(), w0) < 1e-6, "{method:?} {rpm} rpm: speed {}", e.speed() / RPM);
            assert!(rel(e.torque(), t_mot) < 1e-3, "{method:?} {rpm}: T {} vs {t_mot}", e.torque());
        }
    }
}

#[test]
fn fan_law_load_settles_where_it_meets_the_full_load_curve() {
    // Load c·ω², c chosen to meet the curve at the target speed; the engine starts 150 rpm off.
    for &(rpm, t_table) in &[(800.0, 1750.0), (1100.0, 2100.0), (1500.0, 1950.0), (2000.0, 1450.0)] {
        let w0: f64 = rpm * RPM;
        let c = t_table / (w0 * w0);
        let mut e = Engine::default_truck(w0 - 150.0 * RPM, 1e-3, Method::Implicit { order: 2 }).unwrap();
        for _ in 0..20_000 {
            let w = e.speed();
            e.advance(1.0, c * w * w, 1).unwrap();
        }
        assert!(rel(e.speed(), w0) < 1e-4, "{rpm} rpm: settled at {} rpm", e.speed() / RPM);
        assert!(rel(e.torque(), t_table) < 1e-3, "{rpm} rpm: T {} vs {t_table}", e.torque());
    }
}

#[test]
fn idle_governor_holds_idle_within_2_percent_against_a_drag() {
    let idle = 650.0 * RPM;
    for method in METHODS {
        for drag in [0.0, 50.0, 150.0, 400.0] {
            for start_rpm in [300.0, 650.0, 1200.0] {
                let mut e = Engine::default_truck(start_rpm * RPM, 1e-3, method).unwrap();
                e.advance(0.0, drag, 8000).unwrap();
                assert!(
                    rel(e.speed(), idle) < 0.02 && e.speed() <= idle,
                    "{method:?} drag {drag} from {start_rpm} rpm: {} rpm",
                    e.speed() / RPM
                );
                // Steady: the engine torque balances the drag.
                assert!((e.torque() - drag).abs() < 1e-3 * drag.max(1.0), "T {} vs drag {drag}", e.torque());
            }
        }
    }
    // A viscous drag (a typical auxiliary/clutch drag of 0.8 N·m per rad/s, ≈ 55 N·m at idle).
    let mut e = Engine::default_truck(1000.0 * RPM, 1e-3, Method::Implicit { order: 2 }).unwrap();
    for _ in 0..8000 {
        let w = e.speed();
        e.advance(0.0, 0.8 * w, 1).unwrap();
    }
    assert!(rel(e.speed(), idle) < 0.02, "{} rpm", e.speed() / RPM);
}

#[test]
fn fuel_is_cut_above_the_maximum_speed() {
    let m = EngineMap::default_truck();
    for rpm in [2200.0, 2250.0, 2400.0, 3000.0] {
        let w = rpm * RPM;
        for u in [0.0, 0.5, 1.0] {
            let t = m.torque(w, u);
            assert!(t <= m.motoring_torque(w) + 1e-9, "{rpm} rpm u {u}: T {t}");
            assert!(rel(t, m.motoring_torque(w) - m.viscous * w) < 1e-12);
        }
    }
    // Inside the droop the fuel falls linearly: half-way (2150 rpm) half the span.
    let w = 2150.0 * RPM;
    let span = m.full_load_torque(w) - m.motoring_torque(w);
    assert!(rel(m.torque(w, 1.0), m.motoring_torque(w) + 0.5 * span) < 1e-12);
    // A free-running engine at full throttle governs itself below the cut speed.
    for method in METHODS {
        let mut e = Engine::default_truck(1500.0 * RPM, 1e-3, method).unwrap();
        e.advance(1.0, 0.0, 10_000).unwrap();
        let rpm = e.speed() / RPM;
        assert!(rpm > 2100.0 && rpm < 2200.0, "{method:?}: governed at {rpm} rpm");
        assert!(e.torque().abs() < 1e-3, "T {}", e.torque());
    }
    // Pushed by the load (downhill overrun) above the cut speed: motoring torque, no fuel.
    let mut e = Engine::default_truck(2100.0 * RPM, 1e-3, Method::Implicit { order: 2 }).unwrap();
    e.advance(1.0, -600.0, 3000).unwrap();
    assert!(e.speed() > 2200.0 * RPM);
    assert!(rel(e.torque(), m.motoring_torque(e.speed())) < 1e-12);
}

#[test]
fn viscous_friction_subtracts_b_times_speed() {
    let mut m = EngineMap::default_truck();
    m.viscous = 0.2;
    let mut e = Engine::new(m.clone(), 3.5, 1300.0 * RPM, 0.0, 1e-3, Method::Implicit { order: 2 }).unwrap();
    let w = 1300.0 * RPM;
    let expected = 2080.0 - 0.2 * w;
    e.advance(1.0, expected, 500).unwrap();
    assert!(rel(e.speed(), w) < 1e-6);
    assert!(rel(e.torque(), expected) < 1e-9);
    assert!(rel(m.torque(w, 0.0), truck_motoring_at_rpm(1300.0) - 0.2 * w) < 1e-12);
    assert!(rel(interp(&m.motoring, w), truck_motoring_at_rpm(1300.0)) < 1e-12);
}

#[test]
fn torque_slope_matches_finite_differences() {
    let m = EngineMap::default_truck();
    let mut checked = 0;
    for i in 0..4000 {
        let w = 5.0 + i as f64 * 0.071; // avoids the table points
        for u in [0.0, 0.3, 1.0] {
            let d = 1e-6;
            let fd = (m.torque(w + d, u) - m.torque(w - d, u)) / (2.0 * d);
            // Skip the kinks of the governors and tables (within d of a kink).
            let kink = (m.torque(w + d, u) - 2.0 * m.torque(w, u) + m.torque(w - d, u)).abs() > 1e-6;
            if kink {
                continue;
            }
            assert!(
                (fd - m.dtorque_dw(w, u)).abs() < 1e-5 * (1.0 + fd.abs()),
                "w {w} u {u}: {fd} vs {}",
                m.dtorque_dw(w, u)
            );
            checked += 1;
        }
    }
    assert!(checked > 10_000);
}

#[test]
fn engine_work_equals_kinetic_energy_plus_load_work() {
    let mut e = Engine::default_truck(700.0 * RPM, 1e-3, Method::Implicit { order: 3 }).unwrap();
    let ke0 = e.network().kinetic_energy();
    e.advance(0.8, 900.0, 2000).unwrap();
    let net = e.network();
    let w_engine = net.work(e.engine_element());
    let w_load = net.work(e.load_element());
    let balance = w_engine + w_load - (net.kinetic_energy() - ke0);
    assert!(balance.abs() < 1e-4 * w_engine.abs(), "energy balance off by {balance} J of {w_engine} J");
}

#[test]
fn out_of_range_parameters_are_refused_by_name() {
    let err = Engine::new(EngineMap::default_truck(), 0.0, 0.0, 0.0, 1e-3, Method::Rk4).unwrap_err();
    assert!(err.contains("'J'"), "{err}");
    let mut m = EngineMap::default_truck();
    m.cut_speed = m.max_speed;
    assert!(m.validate().unwrap_err().contains("cut_speed"));
    let mut m = EngineMap::default_truck();
    m.full_load[3].0 = m.full_load[2].0;
    assert!(m.validate().unwrap_err().contains("increase"));
    let mut m = EngineMap::default_truck();
    m.full_load[0].1 = -500.0;
    assert!(m.validate().unwrap_err().contains("below the motoring"));
    assert_eq!(PARAMS.iter().filter(|p| p.name == "idle_gain").count(), 1);
}
