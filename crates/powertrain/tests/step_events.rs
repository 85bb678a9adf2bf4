//! Events inside a fixed step: a coupling that locks within a step is located to a quarter of
//! it (the step is redone as substeps), the control block's scheduled command changes end a
//! step at their instant, its upshift condition is located inside the step, its ramps act with
//! their mean over each step, and a step-size change keeps the torque a stuck coupling holds.

use powertrain::assembly::{Assembly, Description, NoOverrides};
use powertrain::control::{ControlParams, Controller, Phase};
use powertrain::solver::{Coupling, Mode};
use powertrain::{Method, NetworkBuilder, Ports};
use std::path::PathBuf;

/// Two free inertias (J_a spinning at ω0, J_b at rest) joined by a friction coupling of
/// kinetic torque T, at internal step h. Returns the network after `steps` steps.
fn two_inertias(h: f64, steps: usize) -> (powertrain::Network, usize, usize) {
    let mut b = NetworkBuilder::new();
    let a = b.body("a", 2.0, 10.0, 0.0);
    let c = b.body("b", 3.0, 0.0, 0.0);
    let mut cl = Coupling::friction(Ports::two(a, 1.0, c, -1.0));
    cl.set_capacity(60.0, 50.0);
    b.coupling("clutch", cl);
    let mut net = b.build(h, Method::Implicit { order: 2 }).unwrap();
    for _ in 0..steps {
        net.step().unwrap();
    }
    (net, a, c)
}

#[test]
fn a_lock_inside_a_step_happens_within_a_quarter_of_it() {
    // Slip 10 rad/s closes at T·(1/2 + 1/3) = 41.67 rad/s², so the lock is at t* = 0.24 s,
    // inside the step [0.2, 0.3] of h = 0.1 s. Exact angles at 0.3 s: each body moves with its
    // constant acceleration until t*, then both at the common speed ω_c = 10·2/5 = 4 rad/s.
    let h = 0.1;
    let (net, a, c) = two_inertias(h, 3);
    let t_lock = 10.0 / (50.0 * (1.0 / 2.0 + 1.0 / 3.0));
    let wc = 4.0;
    let exact = |w0: f64, acc: f64| w0 * t_lock + 0.5 * acc * t_lock * t_lock + wc * (0.3 - t_lock);
    let (pa, pb) = (exact(10.0, -25.0), exact(0.0, 50.0 / 3.0));
    assert_eq!(net.coupling(0).unwrap().mode, Mode::Stuck);
    assert!(
        (net.speed(a) - wc).abs() < 1e-9 && (net.speed(c) - wc).abs() < 1e-9,
        "common speed {} {}",
        net.speed(a),
        net.speed(c)
    );
    // A lock at the end of the step would leave the slip's angle error of about
    // ½·Δω·(0.3 − t*) ≈ 0.18 rad; located to h/4 it is a few hundredths.
    let slip_angle = (net.angle(a) - net.angle(c)) - (pa - pb);
    eprintln!("relative angle error {slip_angle:.4} rad (lock at {t_lock:.4} s inside a step of {h} s)");
    assert!(slip_angle.abs() < 0.05, "relative angle error {slip_angle} rad");
    // Momentum is conserved through the substeps and the impact.
    let momentum = 2.0 * net.speed(a) + 3.0 * net.speed(c);
    assert!((momentum - 20.0).abs() < 1e-9, "momentum {momentum}");
}

#[test]
fn a_stuck_coupling_keeps_its_torque_when_the_step_changes() {
    // A torque holds the coupled pair against a brake-like stuck coupling to the ground; the
    // anchor's stiffness scales with 1/h², its twist with h², the torque it holds stays.
    let mut b = NetworkBuilder::new();
    let a = b.body("a", 1.0, 0.0, 0.0);
    let drive = b.torque("drive", Ports::one(a, 1.0));
    let mut hold = Coupling::friction(Ports::one(a, 1.0));
    hold.set_capacity(100.0, 80.0);
    let e = b.coupling("hold", hold);
    let mut net = b.build(0.004, Method::Implicit { order: 2 }).unwrap();
    net.set_torque(drive, 30.0);
    for _ in 0..200 {
        net.step().unwrap();
    }
    let torque = |n: &powertrain::Network| -n.element_eval(e).torque[0];
    let before = torque(&net);
    assert!((before - 30.0).abs() < 1e-6, "holding {before} N·m");
    for h in [0.001, 0.0001, 0.01] {
        net.set_step_size(h);
        for _ in 0..3 {
            net.step().unwrap();
            assert_eq!(net.coupling(e).unwrap().mode, Mode::Stuck, "no breakaway at h = {h}");
            assert!(net.speed(a).abs() < 1e-9, "stays at rest: {}", net.speed(a));
        }
        assert!((torque(&net) - 30.0).abs() < 1e-6, "holds {} N·m at h = {h}", torque(&net));
    }
}

#[test]
fn the_control_block_names_its_scheduled_events() {
    let p = ControlParams::default();
    let mut c = Controller::new(p);
    assert_eq!(c.next_event(), Some(p.start_delay));
    c.update(p.start_delay, 0.0, 0.0);
    assert_eq!(c.phase(), Phase::Launch);
    assert_eq!(c.next_event(), Some(p.start_delay + p.launch_time));
    c.update(p.start_delay + p.launch_time, 0.0, 0.0);
    assert_eq!(c.phase(), Phase::Drive);
    assert_eq!(c.next_event(), None, "an upshift waits for the engine speed");
    let t = 5.0;
    c.update(t, p.upshift_speed, 1.0);
    assert_eq!(c.phase(), Phase::ShiftOpen);
    assert_eq!(c.next_event(), Some(t + p.shift_open_time));
}

fn truck(text_edit: impl Fn(&str) -> String, h: f64, stop: f64) -> (Vec<f64>, Vec<f64>) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/vehicle6x6.toml");
    let text = text_edit(&std::fs::read_to_string(&path).unwrap());
    let mut desc = Description::parse(&text, "vehicle6x6.toml").unwrap();
    desc.solver.internal_step = h;
    let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
    let comm = desc.experiment.step_size;
    let (mut w, mut v) = (vec![], vec![]);
    for _ in 0..(stop / comm).round() as usize {
        a.advance(comm, h).unwrap();
        w.push(a.engine_speed());
        v.push(a.vehicle_speed());
    }
    (w, v)
}

#[test]
fn shift_times_off_the_step_grid_are_met_at_their_instant() {
    // Launch and shift durations that are no multiples of the 5 ms step: each change of the
    // commands ends a step at its instant. Over the launch and the first shifts (40 s) the 5 ms
    // run follows a 0.5 ms run within 1.4 % of the engine speed's range at the worst moment of
    // a shift and 0.18 % RMS. With the upshifts decided at step ends and the ramps held at
    // each step's start value it was 2.9 % and 0.33 %; with the commands changing only at the
    // next step as well 3.9 % and 0.47 % (7.6 % and 0.59 % without the lock substeps).
    let edit = |t: &str| {
        t.replace(
            "n_gears = 7",
            "n_gears = 7\nlaunch_time = 1.5031\nshift_open_time = 0.3017\nshift_close_time = 0.5023",
        )
    };
    let (w, _) = truck(edit, 0.005, 40.0);
    let (wf, _) = truck(edit, 0.0005, 40.0);
    let range = wf.iter().cloned().fold(f64::MIN, f64::max) - wf.iter().cloned().fold(f64::MAX, f64::min);
    let worst = w.iter().zip(&wf).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / range;
    let rms = (w.iter().zip(&wf).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / w.len() as f64).sqrt() / range;
    eprintln!("engine speed: largest difference {:.2} %, rms {:.3} % of the range", 100.0 * worst, 100.0 * rms);
    assert!(worst < 0.02, "largest difference {} of the range", worst);
    assert!(rms < 0.0025, "rms difference {} of the range", rms);
}

/// The 6x6 truck at internal step h over its first `stop` seconds, stepped one internal step
/// at a time: (time, engine speed, control phase, phase start) after every step.
fn truck_steps(h: f64, stop: f64) -> Vec<(f64, f64, Phase, f64)> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/vehicle6x6.toml");
    let mut desc = Description::parse(&std::fs::read_to_string(&path).unwrap(), "vehicle6x6.toml").unwrap();
    desc.solver.internal_step = h;
    let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
    let mut out = vec![];
    while a.time() < stop - 1e-9 {
        a.step().unwrap();
        let c = a.controller().unwrap();
        out.push((a.time(), a.engine_speed(), c.phase(), c.phase_start()));
    }
    out
}

#[test]
fn an_upshift_is_decided_where_the_engine_speed_reaches_the_upshift_speed() {
    // The engine speed crosses the upshift speed inside a 5 ms step; the step ends there and the
    // shift starts at that instant, not at the next step end. The instant is checked against
    // the crossing of the linear interpolant of the run's own engine speed at the step ends
    // around it (which is within (h²/8)·|ω̈|/ω̇ of the true crossing: microseconds here).
    let h = 0.005;
    let upshift = ControlParams::default().upshift_speed;
    let run = truck_steps(h, 12.0);
    let mut checked = 0;
    for k in 1..run.len() {
        let (prev, now) = (run[k - 1], run[k]);
        if prev.2 == Phase::Drive && now.2 == Phase::ShiftOpen {
            let start = now.3;
            // The speed at the step end before the shift and the one after the crossing (the
            // clutch opens from the shift instant on, so take the extrapolation of the last two
            // step ends in Drive).
            let (t0, w0) = (prev.0, prev.1);
            let (tm, wm) = (run[k - 2].0, run[k - 2].1);
            let rate = (w0 - wm) / (t0 - tm);
            let crossing = t0 + (upshift - w0) / rate;
            eprintln!("upshift at {start:.6} s, the speed's crossing at {crossing:.6} s (step end {:.3} s)", now.0);
            assert!(start > t0 && start < now.0, "the shift starts inside the step: {start} in ({t0}, {})", now.0);
            assert!((start - crossing).abs() < 2e-4, "shift at {start} s, crossing at {crossing} s");
            checked += 1;
        }
    }
    assert!(checked >= 3, "{checked} upshifts in the first 12 s");
}

#[test]
fn a_command_ramp_acts_with_its_mean_over_each_step() {
    // The clutch closes along a 1.5 s ramp at the launch, slipping all the way: the torque it
    // passes is proportional to the engagement. Held over each step at its midpoint value (the
    // step's mean), the 5 ms run follows a 0.05 ms run within 0.005 rad/s of the engine speed
    // during the launch; held at the value of each step's start the ramp lags by half a step,
    // and the engine ran 0.57 rad/s fast at the end of the launch.
    let coarse = truck_steps(0.005, 2.3);
    let fine = truck_steps(0.00005, 2.3);
    let mut worst: f64 = 0.0;
    for &(t, w, phase, _) in &coarse {
        if phase != Phase::Launch || t < 1.01 {
            continue;
        }
        let k = ((t / 0.00005).round() as usize).saturating_sub(1);
        let (tf, wf, _, _) = fine[k];
        assert!((tf - t).abs() < 1e-9, "{tf} {t}");
        worst = worst.max((w - wf).abs());
    }
    eprintln!("launch: largest engine speed difference 5 ms vs 0.05 ms {worst:.5} rad/s");
    assert!(worst < 0.005, "largest difference {worst} rad/s");
}

#[test]
fn a_jacobian_kept_over_steps_changes_the_truck_run_by_a_fraction_of_its_step_error() {
    // The implicit method keeps a Jacobian for up to 8 steps (a W-method). Against a new one at
    // every step, over the launch and the first four shifts at the preset's own step, the speeds
    // differ by far less than either differs from a 10x finer step (0.85 % of the engine speed's
    // range at worst, 0.07 % RMS; BENCHMARKS.md).
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/vehicle6x6.toml");
    let desc = Description::parse(&std::fs::read_to_string(&path).unwrap(), "vehicle6x6.toml").unwrap();
    let run = |reuse: usize| {
        let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
        a.set_jacobian_reuse(reuse);
        let (mut w, mut v) = (vec![], vec![]);
        let comm = desc.experiment.step_size;
        for _ in 0..(20.0 / comm).round() as usize {
            a.advance(comm, desc.solver.internal_step).unwrap();
            w.push(a.engine_speed());
            v.push(a.vehicle_speed());
        }
        (w, v)
    };
    let (w1, v1) = run(1);
    let (w8, v8) = run(8);
    let diff = |a: &[f64], b: &[f64]| {
        let range = b.iter().cloned().fold(f64::MIN, f64::max) - b.iter().cloned().fold(f64::MAX, f64::min);
        let worst = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / range;
        let rms = (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt() / range;
        (worst, rms)
    };
    let (ww, wr) = diff(&w8, &w1);
    let (vw, vr) = diff(&v8, &v1);
    eprintln!("kept Jacobian vs a new one every step: engine speed {:.4} % / {:.5} % RMS, vehicle speed {:.5} % / {:.6} % RMS", 100.0 * ww, 100.0 * wr, 100.0 * vw, 100.0 * vr);
    // Measured: 0.0044 % / 0.0008 % RMS (engine), 0.00015 % / 0.00006 % RMS (vehicle).
    assert!(ww < 2e-4 && wr < 4e-5, "engine speed: largest {ww}, rms {wr} of the range");
    assert!(vw < 1e-5 && vr < 3e-6, "vehicle speed: largest {vw}, rms {vr} of the range");
}
