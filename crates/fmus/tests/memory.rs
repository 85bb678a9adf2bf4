//! 1000 instantiate/free cycles of every shipped model leave memory flat, measured: a counting
//! global allocator keeps the live heap bytes of the process, and after the cycles they are
//! back at the baseline taken after a warm-up (which keeps every model's GUID in static storage;
//! a model's interface is shared by its live instances and dropped with the last one).
//!
//! Each cycle goes through the whole life of an instance as an importer drives it, through the
//! library's own exported C functions (`fmus::fmi2*`, linked in-process): instantiate, set up,
//! initialize, step, get / serialize / deserialize / set / free FMU states, a refused call
//! (its error message is logged and dropped), reset, initialize again, step, free.
//!
//! The only test in this binary, so no other test allocates while it measures.

use fmi2::ffi::*;
use std::ffi::{c_char, CString};
use test_support::alloc::{allocated_bytes, live_bytes};
use test_support::fmu::{file_uri, write_resources};
use test_support::logger::silent_callbacks;

test_support::count_allocations!();

const CYCLES: usize = 1000;

/// One life of an instance of `info` (see the module documentation). Panics on an unexpected
/// status.
unsafe fn cycle(info: &fmi2::ModelInfo, guid: &CString, uri: &CString) {
    let name = c"memory";
    let cb = silent_callbacks();
    let h = info.default_experiment.as_ref().and_then(|e| e.step_size).unwrap_or(1e-3);
    let c =
        fmus::fmi2Instantiate(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), uri.as_ptr(), &cb, fmi2False, fmi2False);
    assert!(!c.is_null(), "{}: instantiate", info.model_name);
    let ok = |s: Status, what: &str| assert_eq!(s, Status::Ok, "{}: {what}", info.model_name);
    ok(fmus::fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), "setup");
    ok(fmus::fmi2EnterInitializationMode(c), "enter");
    ok(fmus::fmi2ExitInitializationMode(c), "exit");
    for k in 0..3 {
        ok(fmus::fmi2DoStep(c, k as f64 * h, h, fmi2True), "step");
    }
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    ok(fmus::fmi2GetFMUstate(c, &mut s), "get state");
    let mut size = 0usize;
    ok(fmus::fmi2SerializedFMUstateSize(c, s, &mut size), "size");
    let mut bytes = vec![0 as c_char; size];
    ok(fmus::fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size), "serialize");
    let mut r: fmi2FMUstate = std::ptr::null_mut();
    ok(fmus::fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut r), "deserialize");
    ok(fmus::fmi2SetFMUstate(c, r), "set state");
    ok(fmus::fmi2FreeFMUstate(c, &mut r), "free state");
    ok(fmus::fmi2FreeFMUstate(c, &mut s), "free state");
    // A refused call: the error message is formatted and logged (no logger: dropped).
    assert_eq!(fmus::fmi2DoStep(c, 99.0, h, fmi2True), Status::Error);
    assert_eq!(fmus::fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size / 2, &mut r), Status::Error);
    ok(fmus::fmi2Reset(c), "reset");
    ok(fmus::fmi2EnterInitializationMode(c), "enter again");
    ok(fmus::fmi2ExitInitializationMode(c), "exit again");
    ok(fmus::fmi2DoStep(c, 0.0, h, fmi2True), "step again");
    ok(fmus::fmi2Terminate(c), "terminate");
    fmus::fmi2FreeInstance(c);
}

#[test]
fn a_thousand_instantiate_free_cycles_leave_memory_flat() {
    let models = fmus::shipped_models().unwrap();
    let dir = std::env::temp_dir().join(format!("fmus_memory_{}", std::process::id()));
    let mut report = Vec::new();
    for info in &models {
        let res = dir.join(&info.model_identifier);
        write_resources(info, &res);
        let uri = file_uri(&res);
        let guid = CString::new(info.guid.clone()).unwrap();
        unsafe {
            for _ in 0..5 {
                cycle(info, &guid, &uri);
            }
            let baseline = live_bytes();
            let before = allocated_bytes();
            for _ in 0..CYCLES {
                cycle(info, &guid, &uri);
            }
            let growth = live_bytes() - baseline;
            let churn = allocated_bytes() - before;
            report.push((info.model_name.clone(), baseline, growth, churn / CYCLES as u64));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    eprintln!("model                  live heap before   growth after {CYCLES} cycles   allocated per cycle");
    for (name, baseline, growth, per_cycle) in &report {
        eprintln!("{name:<22} {baseline:>12} B   {growth:>+12} B   {per_cycle:>12} B");
    }
    for (name, _, growth, per_cycle) in &report {
        // The cycles really allocate (an instance, its model, states)...
        assert!(*per_cycle > 1000, "{name}: {per_cycle} bytes per cycle");
        // ...and give every byte back.
        assert_eq!(*growth, 0, "{name}: live heap grew by {growth} bytes over {CYCLES} cycles");
    }
}
