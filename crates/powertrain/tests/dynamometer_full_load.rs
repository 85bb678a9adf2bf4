//! Dynamometer on the Engine block: the measured full-load curve equals the table (the
//! vehicle6x6.md points, and interpolated values between them) to 0.5 %, the power is T·ω, the
//! motoring curve is measured at zero throttle, and in load mode the engine settles where the
//! curve meets the load on the falling side of the curve.

use powertrain::dynamometer::{Dynamometer, DynoMode, DynoParams};
use powertrain::engine::{truck_motoring_at_rpm, Engine, RPM, TRUCK_FULL_LOAD_RPM};
use powertrain::Method;

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-12)
}

fn dyno() -> Dynamometer<Engine> {
    let e = Engine::default_truck(650.0 * RPM, 1e-3, Method::Implicit { order: 2 }).unwrap();
    Dynamometer::new(e, DynoParams::default()).unwrap()
}

#[test]
fn measures_the_full_load_curve_to_half_a_percent() {
    let mut d = dyno();
    let mut points: Vec<(f64, f64)> = TRUCK_FULL_LOAD_RPM.iter().copied().take(8).collect();
    points.extend([(900.0, 1900.0), (1200.0, 2090.0), (1650.0, 1837.0)]); // midpoints of segments
    for (rpm, t_expected) in points {
        let w = rpm * RPM;
        let (t, p) = d.run_to_steady(w, 1.0).unwrap();
        assert!(rel(t, t_expected) < 5e-3, "{rpm} rpm: measured {t} N·m, curve {t_expected}");
        assert!(rel(p, t_expected * w) < 5e-3, "{rpm} rpm: measured {p} W, curve {}", t_expected * w);
        assert!(rel(d.last_measurement().unwrap().speed, w) < 1e-4);
    }
}

#[test]
fn measures_the_motoring_curve_at_zero_throttle() {
    let mut d = dyno();
    for rpm in [900.0, 1400.0, 2000.0] {
        let (t, _) = d.run_to_steady(rpm * RPM, 0.0).unwrap();
        let expected = truck_motoring_at_rpm(rpm);
        assert!(rel(t, expected) < 5e-3, "{rpm} rpm: {t} vs {expected}");
    }
}

#[test]
fn starting_off_the_set_point_still_converges() {
    // The engine idles; the dynamometer pulls it up to 1500 rpm without a speed preset.
    let mut d = dyno();
    d.set_mode(DynoMode::Speed(1500.0 * RPM), 1.0);
    let m = d.run_for(3.0, 1.0).unwrap();
    assert!(rel(m.speed, 1500.0 * RPM) < 1e-4, "{}", m.speed / RPM);
    assert!(rel(m.torque, 1950.0) < 5e-3, "{}", m.torque);
}

#[test]
fn load_mode_settles_on_the_falling_branch_of_the_curve() {
    let mut d = dyno();
    d.engine_mut().set_speed(1700.0 * RPM);
    let m = d.run_load_to_steady(1950.0, 1.0).unwrap();
    assert!(rel(m.speed, 1500.0 * RPM) < 1e-3, "{} rpm", m.speed / RPM);
    assert!(rel(m.torque, 1950.0) < 1e-12);
    assert!(rel(m.power, 1950.0 * 1500.0 * RPM) < 1e-3);
}

#[test]
fn bad_settings_are_refused_by_name() {
    let e = Engine::default_truck(650.0 * RPM, 1e-3, Method::Rk4).unwrap();
    let err = Dynamometer::new(e, DynoParams { bandwidth: 0.0, ..DynoParams::default() }).unwrap_err();
    assert!(err.contains("'bandwidth'"), "{err}");
}
