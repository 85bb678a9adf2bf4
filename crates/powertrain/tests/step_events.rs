//! Events inside a fixed step: a coupling that locks within a step is located to a quarter of
//! it (the step is redone as substeps), the control block's scheduled command changes end a
//! step at their instant, its upshift condition is located inside the step, its ramps act with
//! their mean over each step, and a step-size change keeps the torque a stuck coupling holds.

use powertrain::assembly::{Assembly, Description, NoOverrides};
use powertrain::control::{ControlParams, Controller, Measured, Phase};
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
    let speeds = Measured::speeds;
    assert_eq!(c.next_event(), Some(p.start_delay));
    // The engine idles (70 rad/s, 668 rpm: above launch_hold_speed, so the clutch closes on
    // schedule).
    c.update(p.start_delay, &speeds(70.0, 0.0));
    assert_eq!(c.phase(), Phase::Launch);
    assert_eq!(c.next_event(), Some(p.start_delay + p.launch_time));
    let drive = p.start_delay + p.launch_time;
    c.update(drive, &speeds(70.0, 0.0));
    assert_eq!(c.phase(), Phase::Drive);
    // The throttle's rise to the drive throttle ends, then the pull before an upshift.
    let rise = drive + (p.drive_throttle - p.launch_throttle) * p.throttle_rise_time;
    assert_eq!(c.next_event(), Some(rise));
    c.update(rise, &speeds(100.0, 1.0));
    assert_eq!(c.next_event(), Some(rise + p.upshift_pull_time));
    c.update(rise + p.upshift_pull_time, &speeds(100.0, 1.0));
    assert_eq!(c.next_event(), None, "pulled: an upshift waits for the engine speed");
    let t = 5.0;
    c.update(t, &Measured { clutch_torque: 500.0, ..speeds(p.upshift_speed, 1.0) });
    assert_eq!(c.phase(), Phase::ShiftOpen);
    // The throttle falls with the clutch closed; the clutch opens at the torque reversal.
    assert_eq!(c.next_event(), Some(t + p.drive_throttle * p.shift_unload_time));
    c.update(t + 0.1, &speeds(p.upshift_speed, 1.0));
    assert_eq!(c.next_event(), Some(t + 0.1 + p.shift_open_time));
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
    // run follows a 0.5 ms run within 0.31 % of the engine speed's range at the worst moment of
    // a shift and 0.045 % RMS. With the paper's control sequence it was 1.4 % and 0.18 % (22 kN
    // clutch), and 2.9 % and 0.28 % with the 30 kN clutch, which locks earlier: the engine then
    // reached the upshift speed at the crest of the driveline's shuffle, where it rises slowly
    // and a 0.01 rad/s difference moves the shift by milliseconds; now no upshift comes before
    // the engine has pulled for 0.5 s. With the upshifts decided at step ends and the ramps held
    // at each step's start value it was 2.9 % and 0.33 % (22 kN); with the commands changing
    // only at the next step as well 3.9 % and 0.47 % (7.6 % and 0.59 % without the lock
    // substeps).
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

/// What `truck_steps` records after every internal step.
#[derive(Clone, Copy, Debug)]
struct StepEnd {
    t: f64,
    /// Engine speed (rad/s).
    w: f64,
    phase: Phase,
    /// Start of the control phase.
    start: f64,
    /// The instant from which an upshift may start (in Drive, with the clutch locked).
    pull_end: Option<f64>,
    /// The clutch is stuck.
    stuck: bool,
}

/// The 6x6 truck at internal step h over its first `stop` seconds, stepped one internal step
/// at a time.
fn truck_steps(h: f64, stop: f64) -> Vec<StepEnd> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/vehicle6x6.toml");
    let mut desc = Description::parse(&std::fs::read_to_string(&path).unwrap(), "vehicle6x6.toml").unwrap();
    desc.solver.internal_step = h;
    let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
    let stuck = a.interface().outputs.iter().position(|o| o.name == "clutch.stuck").unwrap();
    let mut out = vec![];
    let mut values = vec![0.0; a.interface().outputs.len()];
    while a.time() < stop - 1e-9 {
        a.step().unwrap();
        a.outputs_now(&mut values);
        let c = a.controller().unwrap();
        out.push(StepEnd {
            t: a.time(),
            w: a.engine_speed(),
            phase: c.phase(),
            start: c.phase_start(),
            pull_end: c.pull_end(),
            stuck: values[stuck] == 1.0,
        });
    }
    out
}

#[test]
fn an_upshift_is_decided_where_the_engine_speed_reaches_the_upshift_speed() {
    // An upshift needs the clutch locked at full throttle for the pull time, then the engine
    // speed at the upshift speed. Where the engine speed crosses the upshift speed inside a
    // 5 ms step after the pull, the step ends there and the shift starts at that instant, not
    // at the next step end. The instant is checked against the crossing of the quadratic
    // through the run's own engine speed at the last three step ends before it, which is within
    // about (h³/6)·|ω⃛|/ω̇ of the true crossing: microseconds, also where the speed reaches the
    // upshift speed at the crest of the driveline's shuffle, where ω̇ falls by 3600 rad/s² per
    // second (the linear extrapolation of two step ends that this test used to take was 0.5 ms
    // off there, (h²/2)·|ω̈|/ω̇). Where the engine speed is above the upshift speed when the
    // pull ends, the shift starts at the pull's end (a scheduled event).
    let h = 0.005;
    let upshift = ControlParams::default().upshift_speed;
    let run = truck_steps(h, 35.0);
    let (mut located, mut pulled) = (0, 0);
    for k in 3..run.len() {
        let (prev, now) = (run[k - 1], run[k]);
        if prev.phase == Phase::Drive && now.phase == Phase::ShiftOpen {
            let start = now.start;
            let pull_end = prev.pull_end.expect("an upshift with the clutch locked");
            assert!(start >= pull_end - 1e-9, "the shift at {start} s before the pull's end {pull_end} s");
            if prev.w >= upshift || pull_end > prev.t {
                // Above the upshift speed at the pull's end: the shift starts there.
                eprintln!("upshift at {start:.6} s, at the pull's end");
                assert!((start - pull_end).abs() < 1e-9, "shift at {start} s, the pull ended at {pull_end} s");
                pulled += 1;
                continue;
            }
            // The crossing of the quadratic through the last three step ends in Drive (Newton's
            // backward form in s = (t − t0)/h).
            let (w0, w1, w2) = (prev.w, run[k - 2].w, run[k - 3].w);
            let (d1, d2) = (w0 - w1, w0 - 2.0 * w1 + w2);
            let mut s = (upshift - w0) / d1;
            for _ in 0..20 {
                let f = w0 + s * d1 + 0.5 * s * (s + 1.0) * d2 - upshift;
                s -= f / (d1 + (s + 0.5) * d2);
            }
            let crossing = prev.t + s * h;
            eprintln!("upshift at {start:.6} s, the speed's crossing at {crossing:.6} s (step end {:.3} s)", now.t);
            assert!(
                start > prev.t && start < now.t,
                "the shift starts inside the step: {start} in ({}, {})",
                prev.t,
                now.t
            );
            assert!((start - crossing).abs() < 2e-4, "shift at {start} s, crossing at {crossing} s");
            located += 1;
        }
    }
    assert_eq!(located + pulled, 6, "every upshift of the run");
    assert!(located >= 3, "{located} upshifts located at the speed's crossing");
}

#[test]
fn a_command_ramp_acts_with_its_mean_over_each_step() {
    // The clutch closes along a 1.5 s ramp at the launch, slipping until it locks (at 2.04 s
    // with the 30 kN clamp force, when its kinetic capacity e·2754 N·m has pulled the engine
    // down to the disc's speed): while it slips, the torque it passes is proportional to the
    // engagement. Held over each step at its midpoint value (the step's mean), the 5 ms run
    // follows a 0.05 ms run within 0.005 rad/s of the engine speed while the clutch slips; held
    // at the value of each step's start the ramp lags by half a step, and the engine ran
    // 0.57 rad/s fast at the end of a launch that slipped throughout (22 kN). After the lock
    // the difference is that of the lock's instant, located to a quarter step
    // (a_lock_inside_a_step_happens_within_a_quarter_of_it): 0.027 rad/s.
    let coarse = truck_steps(0.005, 2.3);
    let fine = truck_steps(0.00005, 2.3);
    let lock = |run: &[StepEnd]| run.iter().find(|s| s.phase == Phase::Launch && s.stuck).map(|s| s.t);
    let (lock_c, lock_f) = (lock(&coarse).unwrap_or(f64::INFINITY), lock(&fine).unwrap_or(f64::INFINITY));
    let slipping_until = lock_c.min(lock_f);
    assert!(
        slipping_until > 2.0,
        "the clutch slips over two thirds of the ramp at least: locked at {slipping_until} s"
    );
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    for s in &coarse {
        if s.phase != Phase::Launch || s.t < 1.01 || s.t >= slipping_until - 0.005 {
            continue;
        }
        let k = ((s.t / 0.00005).round() as usize).saturating_sub(1);
        let f = fine[k];
        assert!((f.t - s.t).abs() < 1e-9, "{} {}", f.t, s.t);
        worst = worst.max((s.w - f.w).abs());
        compared += 1;
    }
    eprintln!(
        "launch: largest engine speed difference 5 ms vs 0.05 ms {worst:.5} rad/s over {compared} steps (clutch locked at {lock_c:.4} s / {lock_f:.4} s)"
    );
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
    // Measured: 0.0055 % / 0.00068 % RMS (engine), 0.00026 % / 0.000084 % RMS (vehicle); with
    // the paper's control sequence 0.0044 % / 0.0008 % at 22 kN, and 0.031 % / 0.0069 % at
    // 30 kN, whose run had events decided on a knife's edge that amplify any small difference:
    // the 2→3 upshift at the crest of a shuffle, and breakaways where the clutch torque's
    // shuffle peak after a throttle step just met the static capacity (3062 against 3060 N·m
    // in 3rd gear).
    assert!(ww < 2e-4 && wr < 4e-5, "engine speed: largest {ww}, rms {wr} of the range");
    assert!(vw < 1e-5 && vr < 3e-6, "vehicle speed: largest {vw}, rms {vr} of the range");
}
