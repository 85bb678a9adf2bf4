//! The retarder against its closed forms: the spin-down of a shaft in each regime of the law
//! (k·ω², T_max, P_max/|ω|), its energy books in an assembly, standstill and bad parameters.

use powertrain::assembly::{Assembly, Description, NoOverrides};
use powertrain::params::{spec, SOLVER_PARAMS};
use powertrain::retarder::{torque_magnitude, Retarder, RetarderParams, PARAMS, START_PARAMS};
use powertrain::standalone::Standalone;

/// A standalone retarder with parameter `changes` over the defaults, at `w_start` (rad/s).
fn retarder(changes: &[(&str, f64)], w_start: f64, fill: f64) -> Result<Retarder, String> {
    let value = |name: &str| {
        if name == "w_start" {
            return w_start;
        }
        if let Some((_, x)) = changes.iter().find(|(n, _)| *n == name) {
            return *x;
        }
        PARAMS.iter().chain(START_PARAMS).chain(SOLVER_PARAMS).find(|p| p.name == name).unwrap().default
    };
    Ok(Retarder::build(&value, &[0.0, fill])?)
}

/// The shaft speed after `t` s of spin-down with `fill`, at the default 1 ms step.
fn spin_down(changes: &[(&str, f64)], w_start: f64, fill: f64, t: f64) -> f64 {
    let mut r = retarder(changes, w_start, fill).unwrap();
    let h = spec(SOLVER_PARAMS, "internal_step").default;
    let n = (t / h).round() as usize;
    r.advance(&[0.0, fill], 0.0, n as f64 * h, n).unwrap();
    let mut out = [0.0; 4];
    r.outputs(&[0.0, fill], &mut out);
    out[0]
}

#[test]
fn the_law_has_three_regimes_and_is_continuous() {
    let (k, t_max, p_max) = (3000.0 / 150.0f64.powi(2), 3000.0, 500e3);
    // k·ω² below 150 rad/s, T_max up to P_max/T_max = 166.7 rad/s, P_max/ω above.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1.0);
    let (t, dt) = torque_magnitude(k, t_max, p_max, 100.0);
    assert!(close(t, 4e4 / 30.0) && close(dt, 2.0 * k * 100.0), "{t} {dt}");
    assert_eq!(torque_magnitude(k, t_max, p_max, -100.0), (t, dt), "the magnitude is even in ω");
    assert_eq!(torque_magnitude(k, t_max, p_max, 160.0), (t_max, 0.0));
    let (t, dt) = torque_magnitude(k, t_max, p_max, 250.0);
    assert!((t - 2000.0).abs() < 1e-9 && (dt + 8.0).abs() < 1e-12, "{t} {dt}");
    for w in [150.0, p_max / t_max] {
        let (below, above) = (
            torque_magnitude(k, t_max, p_max, w * (1.0 - 1e-9)).0,
            torque_magnitude(k, t_max, p_max, w * (1.0 + 1e-9)).0,
        );
        assert!((below - above).abs() < 1e-5, "continuous at {w} rad/s: {below} vs {above}");
    }
    assert_eq!(torque_magnitude(k, t_max, 0.0, 0.0), (0.0, 0.0), "no 0/0 at standstill with P_max = 0");
}

#[test]
fn quadratic_spin_down_follows_the_hyperbola() {
    // J·dω/dt = −fill·k·ω²  ⇒  ω(t) = ω0/(1 + fill·k·ω0·t/J)
    let p = RetarderParams::defaults();
    let (w0, fill, t) = (100.0, 0.6, 2.0);
    let exact = w0 / (1.0 + fill * p.k() * w0 * t / p.j);
    let w = spin_down(&[], w0, fill, t);
    assert!(((w - exact) / exact).abs() < 1e-4, "ω(2 s) = {w}, closed form {exact}");
}

#[test]
fn torque_limited_spin_down_is_linear() {
    // Power limit out of reach: J·dω/dt = −fill·T_max from ω0 until k·ω² < T_max.
    let changes = [("P_max", 1e8), ("T_max", 1000.0), ("w_T_max", 50.0), ("J", 2.0)];
    let (w0, fill, t) = (200.0, 1.0, 0.25);
    let exact = w0 - fill * 1000.0 * t / 2.0;
    let w = spin_down(&changes, w0, fill, t);
    assert!((w - exact).abs() < 1e-6 * w0, "ω(0.25 s) = {w}, closed form {exact}");
}

#[test]
fn power_limited_spin_down_loses_energy_at_p_max() {
    // J·ω·dω/dt = −fill·P_max  ⇒  ω² = ω0² − 2·fill·P_max·t/J (while P_max/ω < T_max).
    let changes = [("J", 5.0)];
    let (w0, fill, t): (f64, f64, f64) = (300.0, 1.0, 0.2);
    let exact = (w0 * w0 - 2.0 * fill * 500e3 * t / 5.0).sqrt();
    let w = spin_down(&changes, w0, fill, t);
    assert!(((w - exact) / exact).abs() < 1e-5, "ω(0.2 s) = {w}, closed form {exact}");
    assert!(exact > 500e3 / 3000.0, "the run stays in the power-limited regime");
}

#[test]
fn an_empty_retarder_does_not_brake_and_a_full_one_cannot_hold() {
    assert_eq!(spin_down(&[], 100.0, 0.0, 1.0), 100.0, "fill 0: no torque");
    // At standstill the torque is zero: 10 N·m on 0.5 kg·m² turns the shaft whatever the fill.
    let mut r = retarder(&[], 0.0, 1.0).unwrap();
    r.advance(&[10.0, 1.0], 0.0, 0.1, 100).unwrap();
    let mut out = [0.0; 4];
    r.outputs(&[10.0, 1.0], &mut out);
    assert!(out[0] > 1.0 && out[0] < 10.0 * 0.1 / 0.5, "ω after 0.1 s = {}", out[0]);
    assert!(out[2] > 0.0 && out[3] > 0.0, "it brakes against the rotation: T_r {} P {}", out[2], out[3]);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let e = retarder(&[("T_max", -1.0)], 0.0, 0.0).unwrap_err();
    assert!(e.contains("'T_max'") && e.contains("-1"), "{e}");
    let e = retarder(&[("w_T_max", 0.0)], 0.0, 0.0).unwrap_err();
    assert!(e.contains("'w_T_max'"), "{e}");
}

const DRUM: &str = r#"
name = "RetarderDrum"
connect = [["drum.a", "retarder.flange"]]

[solver]
internal_step = 0.001

[experiment]
stop_time = 3.0
step_size = 0.001

[blocks.drum]
type = "inertia"
J = 4.5
w_start = 220.0

[blocks.retarder]
type = "retarder"
fill = 0.8
"#;

#[test]
fn in_an_assembly_its_heat_is_the_kinetic_energy_lost() {
    let desc = Description::parse(DRUM, "drum.toml").unwrap();
    let mut a = Assembly::new(&desc, &NoOverrides, std::path::Path::new(".")).unwrap();
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap_or_else(|| panic!("no output {n}"));
    let mut out = vec![0.0; names.len()];
    for _ in 0..3000 {
        a.step().unwrap();
    }
    a.outputs(&mut out);
    let j = 4.5 + RetarderParams::defaults().j;
    let w = out[idx("drum.w")];
    let lost = 0.5 * j * (220.0f64.powi(2) - w * w);
    let brakes = out[idx("energy.brakes")];
    assert!(w > 0.0 && w < 100.0, "ω(3 s) = {w}");
    // The heat is the solver's quadrature of T_r·ω over the steps, the kinetic energy exact:
    // they agree to the order of the 1 ms step.
    assert!(((brakes - lost) / lost).abs() < 1e-5, "heat {brakes} J, kinetic energy lost {lost} J");
    let balance = out[idx("energy.balance")];
    assert!(balance.abs() < 1e-5 * lost, "balance {balance} J of {lost} J");
    println!("heat {brakes} J, kinetic energy lost {lost} J, balance {balance} J");
    // The torque output is the law at the present speed (quadratic regime below 150 rad/s).
    let t = out[idx("retarder.torque")];
    let k = RetarderParams::defaults().k();
    assert!((t - 0.8 * k * w * w).abs() < 1e-9 * t, "T_r = {t}, law {}", 0.8 * k * w * w);
    assert!((out[idx("retarder.power")] - t * w).abs() < 1e-9 * t * w);
}
