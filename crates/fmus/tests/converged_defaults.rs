//! Each block FMU with dynamics is converged at its default internal step: in a demanding case
//! of its own, run at the default experiment's communication step, its outputs at the default
//! internal step are within 1 % of those at a 100× finer internal step — at the stop time
//! (relative to the finer run's value), and for the continuous outputs (speeds, the tire force)
//! at every communication point (relative to the finer run's range of that output). A torque
//! that jumps when a coupling locks is compared at the stop time only: at a lock-up it shows
//! the holding torque from the next internal step on, so the sample at the event differs by
//! the jump.
//!
//! `CONVERGENCE_TABLE=1` prints the values of every case.

mod common;

use common::{model, NoLog};
use fmi2::{Value, Values};

/// The inputs of a case at a communication point (held over the step that starts there).
type Inputs = fn(f64) -> Vec<(&'static str, Value)>;

struct Case {
    model: &'static str,
    what: &'static str,
    /// Parameters other than their defaults.
    params: &'static [(&'static str, f64)],
    inputs: Inputs,
    /// The stop time (s); `None`: the default experiment's.
    stop: Option<f64>,
    /// The outputs compared: name, the absolute difference below which it counts as equal at
    /// the stop time (for a value that is zero there, a stopped wheel), and whether it is
    /// continuous and compared over the whole run.
    outputs: &'static [(&'static str, f64, bool)],
}

/// The default internal step of `name` (the start value of its `internal_step` parameter).
fn default_step(name: &str) -> f64 {
    let (info, _, v) = model(name);
    v.real(info.vr("internal_step").unwrap())
}

/// The compared outputs of `case` at every communication point, with the internal step `h`.
fn run(case: &Case, h: f64) -> Vec<Vec<f64>> {
    let (info, mut m, mut v) = model(case.model);
    let set = |v: &mut Values, name: &str, x: Value| {
        *v.slot_mut(info.vr(name).unwrap_or_else(|e| panic!("{e}"))).unwrap() = x;
    };
    for &(name, x) in case.params {
        set(&mut v, name, Value::Real(x));
    }
    set(&mut v, "internal_step", Value::Real(h));
    for (name, x) in (case.inputs)(0.0) {
        set(&mut v, name, x);
    }
    let exp = info.default_experiment.clone().unwrap();
    let comm = exp.step_size.unwrap();
    let stop = case.stop.unwrap_or(exp.stop_time);
    m.enter_initialization(&mut v, &mut NoLog).unwrap();
    m.exit_initialization(&mut v, &mut NoLog).unwrap();
    let outs: Vec<u32> = case.outputs.iter().map(|(o, _, _)| info.vr(o).unwrap()).collect();
    let mut series = vec![Vec::new(); outs.len()];
    let n = (stop / comm).round() as usize;
    for k in 0..n {
        let t = k as f64 * comm;
        for (name, x) in (case.inputs)(t) {
            set(&mut v, name, x);
        }
        m.do_step(&mut v, t, comm, &mut NoLog).unwrap_or_else(|e| panic!("{}: {e}", case.model));
        for (s, &r) in series.iter_mut().zip(&outs) {
            s.push(v.real(r));
        }
    }
    series
}

/// Runs `case` at the default internal step and at a 100× finer one; the failures.
fn check(case: &Case) -> Vec<String> {
    let h = default_step(case.model);
    let (coarse, fine) = (run(case, h), run(case, h / 100.0));
    let show = std::env::var_os("CONVERGENCE_TABLE").is_some();
    let mut failures = Vec::new();
    for (((name, floor, whole_run), c), f) in case.outputs.iter().zip(&coarse).zip(&fine) {
        let (end, end_ref) = (*c.last().unwrap(), *f.last().unwrap());
        let range = f.iter().fold(f64::MIN, |a, &b| a.max(b)) - f.iter().fold(f64::MAX, |a, &b| a.min(b));
        let worst = c.iter().zip(f).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let end_err = (end - end_ref).abs();
        let end_ok = end_err <= 0.01 * end_ref.abs() || end_err <= *floor;
        let run_ok = !whole_run || worst <= 0.01 * range;
        if show {
            println!(
                "{} ({}), {name}: h = {h:e} s: {end:.6e}, h/100: {end_ref:.6e} (difference {:.2e} of the value, \
                 largest over the run {:.2e} of the range)",
                case.model,
                case.what,
                end_err / end_ref.abs(),
                worst / range
            );
        }
        if !end_ok {
            failures.push(format!(
                "{} ({}): {name} at the stop time {end} at h = {h} s, {end_ref} at h/100",
                case.model, case.what
            ));
        }
        if !run_ok {
            failures.push(format!(
                "{} ({}): {name} differs by up to {worst} ({:.2} % of its range {range}) from h/100",
                case.model,
                case.what,
                100.0 * worst / range
            ));
        }
    }
    failures
}

fn assert_converged(cases: &[Case]) {
    let failures: Vec<String> = cases.iter().flat_map(check).collect();
    assert!(failures.is_empty(), "not converged at the default internal step:\n{}", failures.join("\n"));
}

fn r(x: f64) -> Value {
    Value::Real(x)
}

/// The Tire: low speed (at VXLOW, where the low-speed damping has faded out) with a high
/// drive torque on a wheel that starts locked, to the default experiment's stop time, and a
/// hard brake on a rolling wheel while the vehicle speed input falls to a stop at 1 m/s².
#[test]
fn tire_is_converged_at_its_default_step() {
    assert_converged(&[
        Case {
            model: "Tire",
            what: "vx = 1 m/s, Fz = 30 kN, T_drive = 1 kN·m from w = 0",
            params: &[],
            inputs: |_| vec![("vx", r(1.0)), ("Fz", r(30e3)), ("T_drive", r(1000.0)), ("T_brake", r(0.0))],
            stop: None,
            outputs: &[("Fx", 0.0, true), ("w", 0.0, true)],
        },
        Case {
            model: "Tire",
            what: "braking to a stop: vx 2 -> 0 m/s in 2 s, T_brake = 4 kN·m, Fz = 30 kN",
            params: &[("w_start", 2.0 / 0.52)],
            inputs: |t| {
                let vx = (2.0 - t).max(0.0);
                vec![("vx", r(vx)), ("Fz", r(30e3)), ("T_drive", r(0.0)), ("T_brake", r(4000.0))]
            },
            stop: Some(2.5),
            outputs: &[("Fx", 0.0, true), ("w", 1e-9, true)],
        },
    ]);
}

/// The other block FMUs with dynamics, each in a case with its events: clutch lock-up and
/// breakaway, stick–slip of a brake, an unsynchronised gear engagement, a differential lock,
/// the engine's idle governor and fuel cut, a retarder filling, a vehicle coasting to a stop
/// on a slope. (They have no springs, so their dynamics are first order between events.)
#[test]
fn other_block_fmus_are_converged_at_their_default_steps() {
    use std::f64::consts::PI;
    assert_converged(&[
        Case {
            model: "Clutch",
            what: "engagement ramp to lock-up, then released to 40 % under load: breakaway",
            params: &[("w_1_start", 150.0), ("J_1", 3.5), ("J_2", 10.0)],
            inputs: |t| {
                let engagement = if t < 0.8 { (t / 0.5).min(1.0) } else { 0.4 };
                vec![("engagement", r(engagement)), ("T_in", r(1200.0)), ("T_out", r(800.0))]
            },
            stop: None,
            outputs: &[("w_1", 0.0, true), ("w_2", 0.0, true), ("T_c", 0.0, false), ("slip", 0.0, true)],
        },
        Case {
            model: "Brake",
            what: "demand 0.3 against a 2 Hz drive torque of 3.5 kN·m: stick and slip",
            params: &[("w_start", 5.0)],
            inputs: |t| vec![("demand", r(0.3)), ("T_drive", r(3500.0 * powertrain::math::sin(2.0 * PI * 2.0 * t)))],
            stop: None,
            // Stuck at the stop time: a few nrad/s of the stuck coupling's spring.
            outputs: &[("w", 1e-6, true), ("T_b", 0.0, false)],
        },
        Case {
            model: "Retarder",
            what: "filled at 0.2 s on a 50 kg·m² shaft at 150 rad/s driven with 1 kN·m: valve limit, then k·w²",
            params: &[("w_start", 150.0), ("J", 50.0)],
            inputs: |t| vec![("fill", r(if t < 0.2 { 0.0 } else { 1.0 })), ("T_drive", r(1000.0))],
            stop: None,
            outputs: &[("w", 0.0, true), ("T_r", 0.0, true)],
        },
        Case {
            model: "Gearbox7R",
            what: "1st, neutral at 0.3 s, 2nd engaged unsynchronised at 0.5 s",
            params: &[("w_in_start", 150.0), ("w_out_start", 150.0 / 7.53), ("J_in", 0.5), ("J_out", 50.0)],
            inputs: |t| {
                let (gear, t_in) = if t < 0.3 {
                    (1, 1000.0)
                } else if t < 0.5 {
                    (0, 0.0)
                } else {
                    (2, 1000.0)
                };
                vec![("gear", Value::Integer(gear)), ("T_in", r(t_in)), ("T_out", r(3000.0))]
            },
            stop: None,
            outputs: &[("w_in", 0.0, true), ("w_out", 0.0, true)],
        },
        Case {
            model: "Differential",
            what: "uneven side loads on 14 kg·m² sides, the lock closing from 0.3 to 0.5 s",
            params: &[("J_l", 14.0), ("J_r", 14.0)],
            inputs: |t| {
                let lock = ((t - 0.3) / 0.2).clamp(0.0, 1.0);
                vec![("T_in", r(2000.0)), ("T_l", r(3000.0)), ("T_r", r(6000.0)), ("lock", r(lock))]
            },
            stop: None,
            outputs: &[("w_in", 0.0, true), ("w_l", 0.0, true), ("w_r", 0.0, true), ("T_left", 0.0, false)],
        },
        Case {
            model: "Engine",
            what: "idle under a 600 N·m load step, then full throttle into the fuel cut",
            params: &[],
            inputs: |t| {
                let (u, load) = (if t < 1.0 { 0.0 } else { 1.0 }, if t < 0.5 { 0.0 } else { 600.0 });
                vec![("u", r(u)), ("T_out", r(load))]
            },
            stop: None,
            outputs: &[("w", 0.0, true), ("T", 0.0, true)],
        },
        Case {
            model: "LongitudinalDynamics",
            what: "coasting to a stop from 1 m/s on a 0.3 % slope, held by the rolling resistance",
            params: &[("v_start", 1.0)],
            inputs: |_| vec![("Fx_total", r(0.0)), ("slope", r(0.003))],
            stop: None,
            outputs: &[("v", 1e-6, true), ("distance", 0.0, true)],
        },
    ]);
}
