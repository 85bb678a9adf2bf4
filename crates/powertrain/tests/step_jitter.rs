//! A master that passes `h = t(n+1) − t(n)` (fmpy, fmusim) instead of exactly its nominal step
//! (OMSimulator, fmuCheck) takes the same path: every output of every preset agrees at every
//! communication point, energy audit included, at 10 ms (a step cut into three substeps of
//! 3.3 ms) and at 20 ms (five internal steps of 4 ms). The test asks for 1e-9 of each output's
//! range; the runs are in fact bit-identical. Before the substeps were rounded (comm.rs,
//! `substep_on_grid`), the 10 ms runs differed by up to 1 % of `energy.balance`'s range.

use powertrain::assembly::{Assembly, Description, NoOverrides};
use std::path::PathBuf;

fn run(name: &str, h: f64, jitter: bool) -> (Vec<String>, Vec<Vec<f64>>) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../vehicles");
    let file = dir.join(format!("{name}.toml"));
    let desc = Description::parse(&std::fs::read_to_string(&file).unwrap(), &format!("{name}.toml")).unwrap();
    let mut a = Assembly::new(&desc, &NoOverrides, &dir).unwrap();
    let names = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let mut out = vec![0.0; a.interface().outputs.len()];
    let mut rows = Vec::new();
    for k in 0..(desc.experiment.stop_time / h).round() as usize {
        // t(n) = n·h, as a master keeping its time as a multiple of its step computes it.
        let step = if jitter { (k + 1) as f64 * h - k as f64 * h } else { h };
        a.advance(step, desc.solver.internal_step).unwrap();
        a.outputs(&mut out);
        rows.push(out.clone());
    }
    (names, rows)
}

#[test]
fn a_master_passing_t_next_minus_t_gets_the_outputs_of_one_passing_h() {
    let mut jittered_steps = 0;
    for name in ["vehicle6x6", "vehicle4x2", "vehicle4x4", "vehicle6x4"] {
        for h in [0.01, 0.02] {
            let n = 100;
            jittered_steps += (0..n).filter(|&k| (k + 1) as f64 * h - k as f64 * h != h).count();
            let (names, exact) = run(name, h, false);
            let (_, jittered) = run(name, h, true);
            for (j, output) in names.iter().enumerate() {
                let col: Vec<f64> = exact.iter().map(|r| r[j]).collect();
                let range = col.iter().cloned().fold(f64::MIN, f64::max) - col.iter().cloned().fold(f64::MAX, f64::min);
                let worst = exact.iter().zip(&jittered).map(|(a, b)| (a[j] - b[j]).abs()).fold(0.0, f64::max);
                assert!(
                    worst <= 1e-9 * range,
                    "{name} at {h} s: {output} differs by {worst:e} ({:e} of its range)",
                    worst / range
                );
            }
        }
    }
    // The jittered steps really differ from h (else the test would compare a run with itself).
    assert!(jittered_steps > 10, "only {jittered_steps} of the first steps differ from h");
}
