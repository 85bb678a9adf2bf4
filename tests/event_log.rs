//! The vehicle FMU's event log as an importer sees it: with `logEvents` enabled the default run
//! logs every gear, the clutch's locks and the stop, each with its simulation time; with the
//! category off nothing is logged. The Engine and PistonEngine FMUs log their stalls and starts.

use abi_tests::*;
use fmi2::ffi::Status;
use std::ffi::CString;

/// Runs vehicle6x6's default experiment with debug logging `on` for `categories` (all if none);
/// the messages logged under `logEvents`.
fn default_run_events(on: bool, categories: &[&str]) -> Vec<String> {
    let info = model("vehicle6x6");
    let exp = info.default_experiment.clone().unwrap();
    let h = exp.step_size.unwrap();
    let i = Instance::new("vehicle6x6");
    let names: Vec<CString> = categories.iter().map(|c| CString::new(*c).unwrap()).collect();
    let ptrs: Vec<*const std::ffi::c_char> = names.iter().map(|c| c.as_ptr()).collect();
    let status = unsafe { (i.api.fmi2SetDebugLogging)(i.c, on as i32, ptrs.len(), ptrs.as_ptr()) };
    assert_eq!(status, Status::Ok, "{}", last_error());
    assert_eq!(i.setup(0.0, Some(exp.stop_time)), Status::Ok);
    assert_eq!(i.enter(), Status::Ok);
    assert_eq!(i.exit(), Status::Ok);
    take_messages();
    let n = ((exp.stop_time - exp.start_time) / h).round() as usize;
    let mut events = Vec::new();
    for k in 0..n {
        assert_eq!(i.step(k as f64 * h, h), Status::Ok, "{}", last_error());
        events.extend(take_messages().into_iter().filter(|m| m.category == "logEvents").map(|m| m.text));
    }
    events
}

/// The time of a logged event "t = 12.345678 s: block: what".
fn time_of(message: &str) -> f64 {
    message.strip_prefix("t = ").and_then(|r| r.split(" s:").next()).and_then(|t| t.parse().ok()).unwrap()
}

#[test]
fn the_default_run_logs_its_gears_clutch_and_stop_under_log_events() {
    let events = default_run_events(true, &["logEvents"]);
    let gears: Vec<&String> = events.iter().filter(|e| e.contains(": gearbox: gear engaged")).collect();
    assert_eq!(gears.len(), 7, "{gears:#?}");
    for (k, e) in gears.iter().enumerate() {
        assert!(e.ends_with(&format!("gear engaged {}", k + 1)), "{e}");
    }
    assert!(events.iter().any(|e| e.ends_with(": clutch: locked")));
    assert!(events.iter().filter(|e| e.contains("brake holds the wheel")).count() >= 6);
    assert!(events.iter().any(|e| e.contains(": control: phase ")));
    let times: Vec<f64> = events.iter().map(|e| time_of(e)).collect();
    assert!(times.windows(2).all(|w| w[0] <= w[1]), "in time order");
    let stop = model("vehicle6x6").default_experiment.clone().unwrap().stop_time;
    assert!(times.iter().all(|t| (0.0..=stop).contains(t)), "within the run: {times:?}");
}

#[test]
fn nothing_is_logged_when_the_category_is_off() {
    assert!(default_run_events(true, &["logStatusWarning"]).is_empty());
    assert!(default_run_events(false, &[]).is_empty());
}

/// The messages logged under `logEvents` in the steps of `h` from `t0` until `running` is
/// `until` (at most `n` steps), with the inputs set, and the time reached.
fn block_events(i: &Instance, inputs: &[(&str, f64)], t0: f64, h: f64, n: usize, until: f64) -> (Vec<String>, f64) {
    for &(name, x) in inputs {
        assert_eq!(i.set(name, x), Status::Ok);
    }
    let mut events = Vec::new();
    let mut t = t0;
    for _ in 0..n {
        assert_eq!(i.step(t, h), Status::Ok, "{}", last_error());
        t += h;
        events.extend(take_messages().into_iter().filter(|m| m.category == "logEvents").map(|m| m.text));
        if i.get("running") == until {
            break;
        }
    }
    (events, t)
}

/// `model` (an engine block) braked to a stall, then started unloaded: each logged under
/// `logEvents` once, at the step it happened in.
fn logs_stall_and_start(model: &str) {
    let i = Instance::new(model);
    let events = CString::new("logEvents").unwrap();
    let status = unsafe { (i.api.fmi2SetDebugLogging)(i.c, 1, 1, &events.as_ptr()) };
    assert_eq!(status, Status::Ok, "{}", last_error());
    assert_eq!(i.setup(0.0, None), Status::Ok);
    assert_eq!(i.enter(), Status::Ok);
    assert_eq!(i.exit(), Status::Ok);
    take_messages();
    let h = 1e-3;
    let (stalled, t) = block_events(&i, &[("u", 0.0), ("T_out", 3000.0)], 0.0, h, 500, 0.0);
    assert_eq!(stalled.len(), 1, "{model}: {stalled:?}");
    assert!(stalled[0].ends_with(" s: engine: stalled"), "{model}: {stalled:?}");
    assert!((t - h..=t).contains(&time_of(&stalled[0])), "{model} at {t}: {stalled:?}");
    let (started, t) = block_events(&i, &[("T_out", 0.0), ("start", 1.0)], t, h, 2000, 1.0);
    assert_eq!(started.len(), 1, "{model}: {started:?}");
    assert!(started[0].ends_with(" s: engine: started"), "{model}: {started:?}");
    assert!((t - h..=t).contains(&time_of(&started[0])), "{model} at {t}: {started:?}");
}

#[test]
fn the_engine_logs_its_stall_and_start() {
    logs_stall_and_start("Engine");
}

#[test]
fn the_piston_engine_logs_its_stall_and_start() {
    logs_stall_and_start("PistonEngine");
}
