//! Isolation: many instances of the vehicle6x6 FMU in one process, stepped interleaved, and
//! instances on their own threads, each equal a solo run bit for bit.

use abi_tests::*;
use fmi2::ffi::Status;

const MODEL: &str = "vehicle6x6";
/// Simulated time of every run (s) and the communication step (the default experiment's).
const SPAN: f64 = 2.0;

/// Four variants (road slopes), so that instances that shared state would not agree by chance.
const SLOPES: [f64; 4] = [0.0, 0.01, 0.02, -0.01];

fn start(variant: usize) -> Instance {
    let i = Instance::initialized(MODEL, None, &[]);
    assert_eq!(i.set("slope", SLOPES[variant]), Status::Ok, "{}", last_error());
    i
}

fn n_steps() -> (f64, usize) {
    let h = step_size(MODEL);
    (h, (SPAN / h).round() as usize)
}

/// The solo run of each variant: a hash of every value after each step.
fn solo_runs() -> Vec<Vec<u64>> {
    let (h, n) = n_steps();
    (0..SLOPES.len()).map(|v| start(v).run(0.0, h, n)).collect()
}

#[test]
fn a_hundred_instances_stepped_interleaved_each_equal_a_solo_run() {
    let solo = solo_runs();
    assert_ne!(solo[0].last(), solo[1].last(), "the variants differ");
    let (h, n) = n_steps();
    let instances: Vec<Instance> = (0..100).map(|k| start(k % SLOPES.len())).collect();
    let mut hashes = vec![Vec::with_capacity(n); instances.len()];
    for step in 0..n {
        let t = step as f64 * h;
        for (k, i) in instances.iter().enumerate() {
            assert_eq!(i.step(t, h), Status::Ok, "instance {k} at t = {t}: {}", last_error());
            hashes[k].push(hash_bits(&i.snapshot_bits()));
        }
    }
    for (k, got) in hashes.iter().enumerate() {
        assert_eq!(got, &solo[k % SLOPES.len()], "instance {k} differs from its solo run");
    }
    for i in &instances {
        assert_eq!(i.time(), n as f64 * h);
    }
}

#[test]
fn eight_instances_on_eight_threads_each_equal_a_solo_run() {
    let solo = solo_runs();
    let (h, n) = n_steps();
    let barrier = std::sync::Barrier::new(8);
    let results: Vec<Vec<u64>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..8)
            .map(|k| {
                let barrier = &barrier;
                scope.spawn(move || {
                    let i = start(k % SLOPES.len());
                    barrier.wait();
                    i.run(0.0, h, n)
                })
            })
            .collect();
        handles.into_iter().map(|t| t.join().expect("the thread finished")).collect()
    });
    for (k, got) in results.iter().enumerate() {
        assert_eq!(got, &solo[k % SLOPES.len()], "thread {k} differs from its solo run");
    }
}

#[test]
fn every_shipped_model_runs_alike_on_parallel_threads() {
    // One instance of every model per thread, two threads at once, against a solo run.
    let models = shipped();
    let runs = |name: &str| {
        let h = step_size(name);
        let n = ((if name.starts_with("vehicle") { 1.0 } else { 0.5 }) / h).round() as usize;
        Instance::initialized(name, None, &[]).run(0.0, h, n)
    };
    let solo: Vec<Vec<u64>> = models.iter().map(|m| runs(m)).collect();
    let parallel: Vec<Vec<Vec<u64>>> = std::thread::scope(|scope| {
        let handles: Vec<_> =
            (0..2).map(|_| scope.spawn(|| models.iter().map(|m| runs(m)).collect::<Vec<_>>())).collect();
        handles.into_iter().map(|t| t.join().unwrap()).collect()
    });
    for p in &parallel {
        for (k, name) in models.iter().enumerate() {
            assert_eq!(p[k], solo[k], "{name}");
        }
    }
}
