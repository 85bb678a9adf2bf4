//! Communication points inside an internal step (assembly/comm.rs): the solver keeps its
//! internal step and runs one step ahead; the outputs between step ends are the linear
//! interpolant; an input set inside a step takes effect at that instant.

use powertrain::assembly::{Assembly, Description, NoOverrides, ValueType};
use std::path::PathBuf;

const H: f64 = 0.005;
const COMM: f64 = 0.001;

fn truck() -> Assembly {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles/vehicle6x6.toml");
    let mut desc = Description::parse(&std::fs::read_to_string(&path).unwrap(), "vehicle6x6.toml").unwrap();
    desc.solver.internal_step = H;
    Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap()
}

fn outputs(a: &mut Assembly) -> Vec<f64> {
    let mut out = vec![0.0; a.interface().outputs.len()];
    a.outputs(&mut out);
    out
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn step_ends_match_a_run_at_the_internal_step_and_points_between_interpolate() {
    // 4 s: the launch (a clutch ramp with stick/slip), the first upshift and its clutch events.
    let (mut fine, mut coarse) = (truck(), truck());
    let n = 800;
    let mut prev = outputs(&mut coarse);
    let discrete: Vec<bool> = coarse.interface().outputs.iter().map(|o| o.ty == ValueType::Integer).collect();
    let mut worst_between: f64 = 0.0;
    for _ in 0..n {
        coarse.advance(H, H).unwrap();
        let next = outputs(&mut coarse);
        for k in 1..=5 {
            fine.advance(COMM, H).unwrap();
            let got = outputs(&mut fine);
            // One at a time (as an FMU reads them), the same values.
            let one_by_one: Vec<f64> = (0..got.len()).map(|i| fine.output(i)).collect();
            assert_eq!(bits(&one_by_one), bits(&got), "output(k) against outputs()");
            if k == 5 {
                assert_eq!(
                    bits(&got),
                    bits(&next),
                    "at a step end the outputs are those of the 5 ms run, t = {}",
                    coarse.time()
                );
                assert!((fine.communication_time() - coarse.time()).abs() < 1e-12);
            } else {
                let theta = k as f64 / 5.0;
                for (i, &x) in got.iter().enumerate() {
                    let want = if discrete[i] { prev[i] } else { prev[i] + theta * (next[i] - prev[i]) };
                    let err = (x - want).abs() / (1.0 + want.abs());
                    worst_between = worst_between.max(err);
                }
            }
        }
        prev = next;
    }
    assert!(worst_between < 1e-10, "between step ends: the interpolant, within {worst_between}");
    // The solver took 5 ms steps: its time runs at most one step ahead.
    assert!((fine.time() - 4.0).abs() < 1e-9, "solver at {} s", fine.time());
}

#[test]
fn an_input_set_inside_a_step_takes_effect_at_that_instant() {
    // External control: full throttle with the clutch open from t = 0; at t = 2 ms (inside the
    // first 5 ms step, which was computed ahead with zero throttle) the throttle drops to 0.2.
    // The run must equal one whose first step ends at 2 ms: the step computed ahead is dropped
    // and redone up to 2 ms with the old input.
    let setup = |a: &mut Assembly| {
        a.external_control = true;
        a.external.throttle = 1.0;
        a.external.gear = 1;
    };
    let (mut a, mut b) = (truck(), truck());
    setup(&mut a);
    setup(&mut b);
    a.advance(COMM, H).unwrap();
    a.advance(COMM, H).unwrap();
    assert!(a.time() > a.communication_time(), "the solver runs ahead");
    b.advance(0.002, 0.002).unwrap();
    a.external.throttle = 0.2;
    b.external.throttle = 0.2;
    for k in 0..200 {
        a.advance(COMM, H).unwrap();
        b.advance(COMM, H).unwrap();
        assert_eq!(bits(&outputs(&mut a)), bits(&outputs(&mut b)), "step {k}");
    }
    // And the change acted: the same run without it is faster by then.
    let mut c = truck();
    setup(&mut c);
    for _ in 0..202 {
        c.advance(COMM, H).unwrap();
    }
    assert!(c.engine_speed() > a.engine_speed() + 1.0, "{} vs {}", c.engine_speed(), a.engine_speed());
}

#[test]
fn a_saved_state_inside_a_step_continues_bit_for_bit() {
    let mut a = truck();
    for _ in 0..2503 {
        a.advance(COMM, H).unwrap();
    }
    assert!(a.time() > a.communication_time() + 1e-4, "saved while running ahead");
    let mut bytes = Vec::new();
    a.save_state(&mut bytes).unwrap();
    let mut b = truck();
    b.restore_state(&bytes).unwrap();
    assert_eq!(bits(&outputs(&mut a)), bits(&outputs(&mut b)));
    for k in 0..2000 {
        a.advance(COMM, H).unwrap();
        b.advance(COMM, H).unwrap();
        assert_eq!(bits(&outputs(&mut a)), bits(&outputs(&mut b)), "step {k} after the restore");
    }
}

/// A failing step leaves the assembly as before the call. `comm_steps` before the failure:
/// inside a step computed ahead (the step is redone up to there, then the next one fails) or at
/// its end (the next step ahead fails).
fn failure_changes_nothing(comm_steps: usize) {
    let drive = |a: &mut Assembly, n: usize| {
        for _ in 0..n {
            a.advance(COMM, H).unwrap();
        }
    };
    let (mut a, mut twin) = (truck(), truck());
    for x in [&mut a, &mut twin] {
        x.external_control = true;
        x.external.gear = 1;
        x.external.throttle = 0.5;
        drive(x, comm_steps);
    }
    // A slope that makes the grade force non-finite fails the step.
    a.external.slope = f64::NAN;
    assert!(a.advance(COMM, H).is_err());
    a.external.slope = 0.0;
    assert_eq!(bits(&outputs(&mut a)), bits(&outputs(&mut twin)), "after the failed step");
    for k in 0..500 {
        a.advance(COMM, H).unwrap();
        twin.advance(COMM, H).unwrap();
        assert_eq!(bits(&outputs(&mut a)), bits(&outputs(&mut twin)), "step {k} after the failure");
    }
}

#[test]
fn a_failed_step_inside_a_step_computed_ahead_changes_nothing() {
    failure_changes_nothing(1502);
}

#[test]
fn a_failed_step_ahead_from_a_step_end_changes_nothing() {
    failure_changes_nothing(1500);
}

#[test]
fn outputs_first_read_inside_a_step_computed_ahead_are_exact() {
    // A master that reads only the engine speed, and from a point inside a step on the clutch
    // torque and a tire force too: only the blocks read are computed at the step ends, so the
    // first reads need the anchor's values, which the step computed again gives. Every value
    // equals that of a twin that reads every output at every point.
    let (mut lazy, mut full) = (truck(), truck());
    let names: Vec<String> = lazy.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap();
    let (engine, clutch, fx) = (idx("engine.speed"), idx("clutch.torque"), idx("wheel_1l.Fx"));
    for k in 0..3000 {
        lazy.advance(COMM, H).unwrap();
        full.advance(COMM, H).unwrap();
        let all = outputs(&mut full);
        assert_eq!(lazy.output(engine).to_bits(), all[engine].to_bits(), "engine speed at {k} ms");
        if k >= 1502 {
            assert_eq!(lazy.output(clutch).to_bits(), all[clutch].to_bits(), "clutch torque at {k} ms");
            assert_eq!(lazy.output(fx).to_bits(), all[fx].to_bits(), "tire force at {k} ms");
        }
        assert_eq!(lazy.time().to_bits(), full.time().to_bits(), "the solver's time at {k} ms");
    }
}
