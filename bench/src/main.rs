//! The Rust half of `scripts/bench` (the fmpy half is `scripts/bench_fmpy.py`).
//!
//! ```text
//! bench all [--runs N] [--lib PATH] [--json FILE]   every measurement below; prints tables, writes JSON
//! bench rtf [--runs N] [--step H] [--order K] [--preset NAME]
//!                                                   (a) real-time factor and accuracy of each preset
//! bench scaling [--runs N]                          (c) time per step of chains of N inertia–shaft pairs
//! bench fmu [--runs N]                              in-process cost of fmi2DoStep + fmi2GetReal at 1 ms
//!                                                   (BENCH_FMU_STEPS steps, default 20000, of
//!                                                   BENCH_FMU_H seconds, default 0.001)
//! bench load --lib PATH [--runs N]                  (d) dlopen + instantiate + initialize, fresh process each
//! bench profile PRESET [SECONDS] [STEP]              runs a preset in-process (for perf / callgrind)
//! bench dump FILE [STEP] [METHOD]                   every output at every communication point, full precision
//! bench trace PRESET STEP T0 T1                     engine speed, clutch and control phase every 5 ms
//! bench describe PRESET                             the bodies and elements of a preset's network
//! ```
//!
//! Every figure is the median over `--runs` repetitions (default 5). Nothing here is a test:
//! the targets are checked and reported, not asserted.
#![allow(clippy::disallowed_methods, reason = "test signals and fits, not physics")]

use fmi2::ffi::*;
use powertrain::assembly::{Assembly, Description, NoOverrides};
use std::ffi::{c_void, CString};
use std::path::{Path, PathBuf};
use std::time::Instant;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// A JSON object written by hand (the bench needs no serde_json).
#[derive(Default)]
struct Json(Vec<String>);

impl Json {
    fn num(&mut self, k: &str, v: f64) -> &mut Self {
        let s = if v.is_finite() { format!("{v:e}") } else { "null".into() };
        self.0.push(format!("\"{k}\": {s}"));
        self
    }
    fn str(&mut self, k: &str, v: &str) -> &mut Self {
        self.0.push(format!("\"{k}\": \"{}\"", v.replace('\\', "\\\\").replace('"', "\\\"")));
        self
    }
    fn raw(&mut self, k: &str, v: String) -> &mut Self {
        self.0.push(format!("\"{k}\": {v}"));
        self
    }
    fn done(&self) -> String {
        format!("{{{}}}", self.0.join(", "))
    }
}

fn list(items: Vec<String>) -> String {
    format!("[{}]", items.join(", "))
}

// ------------------------------------------------------------------------------------------
// (a) Real-time factor and accuracy of each vehicle preset.

fn presets() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("vehicles"))
        .expect("vehicles/")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    v.sort();
    v
}

fn load_description(path: &Path) -> Description {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    Description::parse(&text, &path.file_name().unwrap().to_string_lossy()).unwrap()
}

/// One run of a preset's default experiment: communication step `experiment.step_size`,
/// `Assembly::advance` per step, vehicle and engine speed read at every communication point.
/// Returns (wall seconds of the stepping, vehicle speeds, engine speeds).
fn run_preset(desc: &Description, dir: &Path, internal_step: f64) -> (f64, Vec<f64>, Vec<f64>) {
    let mut a = Assembly::new(desc, &NoOverrides, dir).unwrap();
    let comm = desc.experiment.step_size;
    let n = ((desc.experiment.stop_time - desc.experiment.start_time) / comm).round() as usize;
    let (mut v, mut w) = (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
    v.push(a.vehicle_speed());
    w.push(a.engine_speed());
    let start = Instant::now();
    for _ in 0..n {
        a.advance(comm, internal_step).unwrap();
        v.push(a.vehicle_speed());
        w.push(a.engine_speed());
    }
    (start.elapsed().as_secs_f64(), v, w)
}

/// (max, rms) of |a − b| relative to the range (max − min) of `b`.
fn difference(a: &[f64], b: &[f64]) -> (f64, f64) {
    let lo = b.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = b.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let range = (hi - lo).max(1e-300);
    let max = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let rms = (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt();
    (max / range, rms / range)
}

/// `step`/`order`: override the presets' solver settings (for exploring; `all` uses the defaults).
fn rtf(runs: usize, step: Option<f64>, order: Option<usize>, only: Option<&str>) -> Vec<String> {
    println!("(a) In-process real-time factor of each preset over its default experiment (Assembly::advance per");
    println!("    communication step, vehicle and engine speed read at each), median of {runs} runs; accuracy against");
    println!("    one run at a 10x finer internal step (differences relative to the fine run's range)");
    println!(
        "{:<12} {:>8} {:>9} {:>6} {:>9} {:>10} {:>9} {:>8} {:>8} {:>8} {:>8}",
        "preset",
        "stop [s]",
        "step [ms]",
        "order",
        "wall [s]",
        "RTF",
        "us/step",
        "v max%",
        "v rms%",
        "w max%",
        "w rms%"
    );
    let mut out = Vec::new();
    for path in presets() {
        let mut desc = load_description(&path);
        if only.is_some_and(|o| o != desc.name) {
            continue;
        }
        if let Some(h) = step {
            desc.solver.internal_step = h;
        }
        if let Some(k) = order {
            desc.solver.order = k;
        }
        let dir = path.parent().unwrap();
        let h = desc.solver.internal_step;
        let sim = desc.experiment.stop_time - desc.experiment.start_time;
        let mut walls = Vec::new();
        let mut coarse = None;
        for _ in 0..runs {
            let (wall, v, w) = run_preset(&desc, dir, h);
            walls.push(wall);
            coarse = Some((v, w));
        }
        let (v, w) = coarse.unwrap();
        let (_, vf, wf) = run_preset(&desc, dir, h / 10.0);
        let (v_max, v_rms) = difference(&v, &vf);
        let (w_max, w_rms) = difference(&w, &wf);
        // BENCH_WHERE=1: where the largest engine speed differences are.
        if std::env::var_os("BENCH_WHERE").is_some() {
            let mut d: Vec<(f64, usize)> = w.iter().zip(&wf).map(|(a, b)| (a - b).abs()).zip(0..).collect();
            d.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap());
            for (x, i) in d.iter().take(8) {
                let t = *i as f64 * desc.experiment.step_size;
                eprintln!("  w diff {:.2} rad/s at t = {t:.2}: {:.2} vs fine {:.2}", x, w[*i], wf[*i]);
            }
        }
        let wall = median(walls);
        let n_comm = (sim / desc.experiment.step_size).round();
        let steps = n_comm * powertrain::params::substeps(desc.experiment.step_size, h) as f64;
        println!(
            "{:<12} {:>8.1} {:>9.3} {:>6} {:>9.4} {:>10.0} {:>9.3} {:>8.3} {:>8.3} {:>8.3} {:>8.3}",
            desc.name,
            sim,
            h * 1e3,
            if desc.solver.method == "rk4" { "rk4".to_string() } else { desc.solver.order.to_string() },
            wall,
            sim / wall,
            wall / steps * 1e6,
            100.0 * v_max,
            100.0 * v_rms,
            100.0 * w_max,
            100.0 * w_rms
        );
        out.push(
            Json::default()
                .str("preset", &desc.name)
                .num("sim_time", sim)
                .num("internal_step", h)
                .str("method", &desc.solver.method)
                .num("order", desc.solver.order as f64)
                .num("wall", wall)
                .num("rtf", sim / wall)
                .num("us_per_step", wall / steps * 1e6)
                .num("v_max", v_max)
                .num("v_rms", v_rms)
                .num("w_max", w_max)
                .num("w_rms", w_rms)
                .done(),
        );
    }
    println!();
    out
}

// ------------------------------------------------------------------------------------------
// (c) Scaling with drivetrain size.

/// A chain of `n` inertia–shaft pairs closed by one more inertia, driven by a sine torque at
/// the first inertia.
pub fn chain_description(n: usize) -> String {
    let mut s = format!("name = \"chain{n}\"\nconnect = [\n  [\"drive.flange\", \"J0.a\"],\n");
    for i in 0..n {
        s += &format!("  [\"J{i}.b\", \"S{i}.a\"],\n  [\"S{i}.b\", \"J{}.a\"],\n", i + 1);
    }
    s += "]\n[solver]\ninternal_step = 0.001\nmethod = \"implicit\"\norder = 2\n";
    s += "[blocks.drive]\ntype = \"torque\"\ntorque = { signal = \"sine\", amplitude = 100.0, frequency = 2.0 }\n";
    for i in 0..=n {
        s += &format!("[blocks.J{i}]\ntype = \"inertia\"\nJ = 0.5\n");
    }
    for i in 0..n {
        s += &format!("[blocks.S{i}]\ntype = \"shaft\"\nc = 20000.0\nk = 5.0\n");
    }
    s
}

fn scaling(runs: usize) -> String {
    println!("(c) Chains of N inertia-shaft pairs (Description::parse of a generated description), implicit");
    println!("    order 2, internal step 1 ms: wall time per Assembly::step, median of {runs} runs");
    println!("{:>6} {:>7} {:>9} {:>9} {:>12} {:>12}", "N", "bodies", "elements", "steps", "us/step", "build [ms]");
    let mut rows = Vec::new();
    let mut pts = Vec::new();
    for n in [10usize, 100, 1000] {
        let text = chain_description(n);
        let desc = Description::parse(&text, &format!("chain{n}.toml")).unwrap();
        let steps = (200_000 / n).max(200);
        let mut per = Vec::new();
        let mut builds = Vec::new();
        let mut shape = (0, 0);
        for _ in 0..runs {
            let t0 = Instant::now();
            let mut a = Assembly::new(&desc, &NoOverrides, Path::new(".")).unwrap();
            builds.push(t0.elapsed().as_secs_f64());
            shape = (a.network().n_bodies(), a.network().n_elements());
            for _ in 0..10 {
                a.step().unwrap();
            }
            let t0 = Instant::now();
            for _ in 0..steps {
                a.step().unwrap();
            }
            per.push(t0.elapsed().as_secs_f64() / steps as f64);
        }
        let t = median(per);
        let b = median(builds);
        println!("{:>6} {:>7} {:>9} {:>9} {:>12.3} {:>12.2}", n, shape.0, shape.1, steps, t * 1e6, b * 1e3);
        pts.push(((n as f64).ln(), t.ln()));
        rows.push(
            Json::default()
                .num("n", n as f64)
                .num("bodies", shape.0 as f64)
                .num("us_per_step", t * 1e6)
                .num("build_ms", b * 1e3)
                .done(),
        );
    }
    let m = pts.len() as f64;
    let (sx, sy) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
    let (mx, my) = (sx / m, sy / m);
    let slope =
        pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>() / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    println!("    fitted exponent (log-log least squares of time per step against N): {slope:.3}\n");
    Json::default().raw("rows", list(rows)).num("exponent", slope).done()
}

// ------------------------------------------------------------------------------------------
// In-process FMU: fmi2DoStep + fmi2GetReal through the fmus crate's exported functions.

/// The runs of the fmpy half (`RUNS` in scripts/bench_fmpy.py): (label, model, outputs read).
const FMU_RUNS: &[(&str, &str, &[&str])] = &[
    ("Inertia", "Inertia", &["w", "phi"]),
    ("vehicle6x6", "vehicle6x6", &["vehicle.speed", "engine.speed"]),
    ("vehicle6x6_3", "vehicle6x6", &["vehicle.speed", "engine.speed", "clutch.slip"]),
];

unsafe fn instantiate(name: &str, outs: &[&str]) -> (fmi2Component, Vec<u32>) {
    let info = fmus::shipped_models().unwrap().into_iter().find(|i| i.model_name == name).unwrap();
    let vrs = outs.iter().map(|o| info.vr(o).unwrap()).collect();
    let inst = CString::new("bench").unwrap();
    let guid = CString::new(info.guid.clone()).unwrap();
    let cb = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut::<c_void>(),
    };
    let c = fmus::fmi2Instantiate(
        inst.as_ptr(),
        fmi2CoSimulation,
        guid.as_ptr(),
        std::ptr::null(),
        &cb,
        fmi2False,
        fmi2False,
    );
    assert!(!c.is_null(), "instantiate {name}");
    assert_eq!(fmus::fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), Status::Ok);
    assert_eq!(fmus::fmi2EnterInitializationMode(c), Status::Ok);
    assert_eq!(fmus::fmi2ExitInitializationMode(c), Status::Ok);
    (c, vrs)
}

/// Seconds per (fmi2DoStep of 1 ms + fmi2GetReal of the outputs the fmpy master reads).
fn fmu_step_cost(name: &str, outs: &[&str], steps: usize) -> f64 {
    unsafe {
        let (c, vrs) = instantiate(name, outs);
        let mut out = vec![0.0; vrs.len()];
        let h: f64 = std::env::var("BENCH_FMU_H").ok().and_then(|s| s.parse().ok()).unwrap_or(1e-3);
        let start = Instant::now();
        for i in 0..steps {
            let s = fmus::fmi2DoStep(c, i as f64 * h, h, fmi2True);
            debug_assert_eq!(s, Status::Ok);
            fmus::fmi2GetReal(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
        }
        let t = start.elapsed().as_secs_f64() / steps as f64;
        assert!(out.iter().all(|x| x.is_finite()));
        fmus::fmi2FreeInstance(c);
        t
    }
}

fn fmu(runs: usize) -> String {
    let steps: usize = std::env::var("BENCH_FMU_STEPS").ok().and_then(|s| s.parse().ok()).unwrap_or(20_000);
    println!("In-process FMU (fmus::fmi2DoStep at 1 ms + fmi2GetReal of the outputs the fmpy master reads),");
    println!("    {steps} steps from t = 0, median of {runs} runs");
    let mut res = Json::default();
    for &(label, name, outs) in FMU_RUNS {
        let t = median((0..runs).map(|_| fmu_step_cost(name, outs, steps)).collect());
        println!("    {name:<12} {:>8.3} us per step ({})", t * 1e6, outs.join(", "));
        res.num(label, t * 1e6);
    }
    println!();
    res.done()
}

// ------------------------------------------------------------------------------------------
// (d) Load + instantiate + initialize through the C ABI, each in a fresh process.

type Fn0 = unsafe extern "C" fn(fmi2Component) -> fmi2Status;

/// One cold load in this (fresh) process; prints `dlopen instantiate init` in seconds.
fn load_once(lib: &Path, model: &str) {
    let info = fmus::shipped_models().unwrap().into_iter().find(|i| i.model_name == model).unwrap();
    let guid = CString::new(info.guid.clone()).unwrap();
    drop(info);
    unsafe {
        let t0 = Instant::now();
        let l = libloading::Library::new(lib).unwrap();
        let inst: libloading::Symbol<fmi2InstantiateTYPE> = l.get(b"fmi2Instantiate").unwrap();
        let setup: libloading::Symbol<fmi2SetupExperimentTYPE> = l.get(b"fmi2SetupExperiment").unwrap();
        let enter: libloading::Symbol<Fn0> = l.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: libloading::Symbol<Fn0> = l.get(b"fmi2ExitInitializationMode").unwrap();
        let free: libloading::Symbol<unsafe extern "C" fn(fmi2Component)> = l.get(b"fmi2FreeInstance").unwrap();
        let t1 = Instant::now();
        let name = CString::new("load").unwrap();
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let c = inst(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, fmi2False, fmi2False);
        assert!(!c.is_null());
        let t2 = Instant::now();
        assert_eq!(setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), Status::Ok);
        assert_eq!(enter(c), Status::Ok);
        assert_eq!(exit(c), Status::Ok);
        let t3 = Instant::now();
        free(c);
        println!("{:e} {:e} {:e}", (t1 - t0).as_secs_f64(), (t2 - t1).as_secs_f64(), (t3 - t2).as_secs_f64());
    }
}

fn load(lib: &Path, runs: usize) -> String {
    println!("(d) Load through the C ABI (libloading: dlopen + symbol lookup; fmi2Instantiate; fmi2SetupExperiment +");
    println!(
        "    Enter/ExitInitializationMode), each run in a fresh process, median of {runs} runs: {}",
        lib.display()
    );
    println!(
        "{:<12} {:>12} {:>16} {:>12} {:>12}",
        "model", "dlopen [ms]", "instantiate [ms]", "init [ms]", "total [ms]"
    );
    let exe = std::env::current_exe().unwrap();
    let mut res = Vec::new();
    for model in ["Inertia", "vehicle6x6"] {
        let mut parts: [Vec<f64>; 4] = Default::default();
        for _ in 0..runs {
            let o = std::process::Command::new(&exe).arg("load-once").arg(lib).arg(model).output().unwrap();
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let v: Vec<f64> =
                String::from_utf8_lossy(&o.stdout).split_whitespace().map(|s| s.parse().unwrap()).collect();
            for k in 0..3 {
                parts[k].push(v[k]);
            }
            parts[3].push(v.iter().sum());
        }
        let m: Vec<f64> = parts.into_iter().map(median).collect();
        println!("{:<12} {:>12.3} {:>16.3} {:>12.3} {:>12.3}", model, m[0] * 1e3, m[1] * 1e3, m[2] * 1e3, m[3] * 1e3);
        res.push(
            Json::default()
                .str("model", model)
                .num("dlopen_ms", m[0] * 1e3)
                .num("instantiate_ms", m[1] * 1e3)
                .num("init_ms", m[2] * 1e3)
                .num("total_ms", m[3] * 1e3)
                .done(),
        );
    }
    println!();
    list(res)
}

// ------------------------------------------------------------------------------------------

fn profile(preset: &str, seconds: f64, step: Option<f64>) {
    let path = root().join("vehicles").join(format!("{preset}.toml"));
    let mut desc = load_description(&path);
    if let Some(h) = step {
        desc.solver.internal_step = h;
    }
    let mut a = Assembly::new(&desc, &NoOverrides, path.parent().unwrap()).unwrap();
    let h = desc.solver.internal_step;
    let n = (seconds / h).round() as usize;
    let t0 = Instant::now();
    for _ in 0..n {
        a.step().unwrap();
    }
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "{preset}: {n} steps of {} ms in {wall:.3} s: {:.3} us/step, {:.0}x real time",
        h * 1e3,
        wall / n as f64 * 1e6,
        seconds / wall
    );
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let runs: usize = flag("--runs").map(|s| s.parse().expect("--runs N")).unwrap_or(5);
    match args.first().map(String::as_str) {
        Some("rtf") => {
            let step = flag("--step").map(|s| s.parse().expect("--step SECONDS"));
            let order = flag("--order").map(|s| s.parse().expect("--order K"));
            rtf(runs, step, order, flag("--preset").as_deref());
        }
        Some("scaling") => {
            scaling(runs);
        }
        Some("fmu") => {
            fmu(runs);
        }
        Some("load") => {
            load(Path::new(&flag("--lib").expect("--lib PATH")), runs);
        }
        Some("trace") => {
            let path = root().join("vehicles").join(format!("{}.toml", args[1]));
            let desc = load_description(&path);
            let p = |i: usize| args[i].parse::<f64>().unwrap();
            trace_window(&desc, path.parent().unwrap(), p(2), p(3), p(4));
        }
        Some("describe") => {
            let path = root().join("vehicles").join(format!("{}.toml", args[1]));
            describe(&load_description(&path), &root().join("vehicles"));
        }
        Some("dump") => {
            dump(Path::new(&args[1]), args.get(2).map(|s| s.parse().unwrap()), args.get(3).map(String::as_str))
        }
        Some("load-once") => load_once(Path::new(&args[1]), &args[2]),
        Some("profile") => profile(
            &args[1],
            args.get(2).map(|s| s.parse().unwrap()).unwrap_or(100.0),
            args.get(3).map(|s| s.parse().unwrap()),
        ),
        Some("all") => {
            let mut j = Json::default();
            j.raw("presets", list(rtf(runs, None, None, None)));
            j.raw("scaling", scaling(runs));
            j.raw("fmu_in_process_us", fmu(runs));
            if let Some(lib) = flag("--lib") {
                j.raw("load", load(Path::new(&lib), runs));
            }
            j.num("runs", runs as f64);
            if let Some(file) = flag("--json") {
                std::fs::write(&file, j.done() + "\n").unwrap_or_else(|e| panic!("{file}: {e}"));
            }
        }
        _ => {
            eprintln!("usage: bench all|rtf|scaling|fmu|load|profile|dump|trace|describe [--runs N] [--lib PATH] [--json FILE] (see bench/src/main.rs)");
            std::process::exit(2);
        }
    }
}

/// `bench trace`: the engine speed, clutch slip and state, control phase and gear every 5 ms.
pub fn trace_window(desc: &Description, dir: &Path, h: f64, t0: f64, t1: f64) {
    let mut desc = desc.clone();
    desc.solver.internal_step = h;
    let mut a = Assembly::new(&desc, &NoOverrides, dir).unwrap();
    let names: Vec<String> = a.interface().outputs.iter().map(|o| o.name.clone()).collect();
    let idx = |n: &str| names.iter().position(|x| x == n).unwrap();
    let (ic, ip, ist) = (idx("clutch.slip"), idx("control.phase"), idx("clutch.stuck"));
    let mut out = vec![0.0; names.len()];
    while a.time() < t1 - 1e-12 {
        a.step().unwrap();
        if a.time() >= t0 && ((a.time() / 0.005).round() * 0.005 - a.time()).abs() < 1e-9 {
            a.outputs(&mut out);
            eprintln!(
                "{:.4} w {:.3} slip {:.3} stuck {} phase {} gear {}",
                a.time(),
                a.engine_speed(),
                out[ic],
                out[ist],
                out[ip],
                a.gear()
            );
        }
    }
}

/// `bench describe`: the bodies and elements of a preset's network.
pub fn describe(desc: &Description, dir: &Path) {
    let a = Assembly::new(desc, &NoOverrides, dir).unwrap();
    let n = a.network();
    eprintln!("{} bodies, {} elements", n.n_bodies(), n.n_elements());
    for e in 0..n.n_elements() {
        let el = n.element(e);
        let kind = match el {
            powertrain::solver::Element::Coupling(c) if c.ports.n == 3 => "coupling3",
            _ => el.kind(),
        };
        eprintln!("  {:<28} {kind}", n.element_name(e));
    }
}

/// Every output at every communication point of a description's default experiment, at full
/// precision (to check that an optimisation leaves results bit for bit).
fn dump(file: &Path, internal_step: Option<f64>, method: Option<&str>) {
    let text = std::fs::read_to_string(file).unwrap();
    let mut desc = Description::parse(&text, &file.to_string_lossy()).unwrap();
    if let Some(h) = internal_step {
        desc.solver.internal_step = h;
    }
    if let Some(m) = method {
        desc.solver.method = m.to_string();
    }
    let mut a = Assembly::new(&desc, &NoOverrides, file.parent().unwrap()).unwrap();
    let mut out = vec![0.0; a.interface().outputs.len()];
    let comm = desc.experiment.step_size;
    let n = (desc.experiment.stop_time / comm).round() as usize;
    let h = desc.solver.internal_step;
    for _ in 0..n {
        a.advance(comm, h).unwrap();
        a.outputs(&mut out);
        println!("{}", out.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(" "));
    }
}
