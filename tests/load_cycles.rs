//! Loading twice is like loading once: 1000 cycles of dlopen → fmi2Instantiate vehicle6x6 →
//! set up, enter and exit initialization → one fmi2DoStep → fmi2Terminate →
//! fmi2FreeInstance → dlclose in one process leave the heap flat (fmpy unloads the library at
//! fmi2FreeInstance, so a parameter study of many runs in one process goes through this cycle
//! once per run).
//!
//! Every [`COPY_EVERY`]th cycle loads a fresh copy of the library from a new temporary
//! directory, as fmpy does (it extracts each FMU into a new directory): the dynamic loader
//! cannot hand back an object it kept, so whatever a load allocates and does not free shows.
//! Those cycles also make a call that is refused and an instantiation with a GUID of no model
//! (error paths). The other cycles load the same path. After each dlclose the test checks in
//! `/proc/self/maps` that the library is really unmapped (a library that registered a
//! thread-local destructor, for one, stays loaded until the thread exits).
//!
//! The heap is glibc's `mallinfo2()`: the bytes in use (`uordblks + hblkhd`, every arena),
//! taken after a few warm-up cycles. `LOAD_CYCLES=n` runs n cycles instead of 1000 (the
//! valgrind check, `scripts/valgrind-dlclose`, runs a few under valgrind).
//!
//! The only test in this binary, so no other test allocates while it measures.

use abi_tests::*;
use fmi2::ffi::*;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::ptr::null;
use std::time::{Duration, Instant};
use test_support::fmu::file_uri;

const MODEL: &str = "vehicle6x6";
const CYCLES: usize = 1000;
/// Cycles before the baseline is taken (the host's own first-use allocations).
const WARM_UP: usize = 5;
/// Every this many cycles loads a fresh copy of the library from a new path.
const COPY_EVERY: usize = 4;
/// The allowed heap growth over all cycles.
const LIMIT: usize = 1 << 20;
/// The communication step: shorter than the internal step, so one internal step is computed.
const STEP: f64 = 1e-3;

/// glibc's `struct mallinfo2` (malloc.h, glibc ≥ 2.33).
#[repr(C)]
#[derive(Default)]
struct Mallinfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> Mallinfo2;
}

/// Bytes of heap in use in the process: allocated chunks of every arena plus mmapped blocks.
fn heap_in_use() -> usize {
    // SAFETY: mallinfo2 only reads the allocator's statistics.
    let m = unsafe { mallinfo2() };
    m.uordblks + m.hblkhd
}

/// Whether `path` is mapped into this process.
fn mapped(path: &Path) -> bool {
    let maps = std::fs::read_to_string("/proc/self/maps").expect("/proc/self/maps");
    let name = path.to_string_lossy();
    maps.lines().any(|l| l.ends_with(&*name))
}

/// A fresh copy of the library laid out as an extracted FMU: `<dir>/binaries/linux64/<model>.so`
/// and `<dir>/resources/`. Returns the library path.
fn extract(dir: &Path, library: &Path) -> PathBuf {
    let bin = dir.join("binaries").join("linux64");
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::create_dir_all(dir.join("resources")).unwrap();
    let so = bin.join(format!("{MODEL}.so"));
    std::fs::copy(library, &so).unwrap_or_else(|e| panic!("copy {} to {}: {e}", library.display(), so.display()));
    so
}

struct Cycle<'a> {
    guid: &'a CString,
    /// Outputs read after the step.
    outputs: &'a [u32],
}

impl Cycle<'_> {
    /// One cycle on the library at `path`; returns the time fmi2Instantiate took. With
    /// `errors`, also a refused call and a refused instantiation (after the instance's, so that
    /// its instantiation is the first after the load).
    fn run(&self, path: &Path, resources: Option<&CString>, errors: bool) -> Duration {
        let api = load_from(path).unwrap_or_else(|e| panic!("{e}"));
        let callbacks = callbacks();
        let name = c"load-cycle";
        let t0 = Instant::now();
        let c = unsafe {
            (api.fmi2Instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                self.guid.as_ptr(),
                resources.map_or(null(), |r| r.as_ptr()),
                &callbacks,
                0,
                0,
            )
        };
        let instantiate = t0.elapsed();
        assert!(!c.is_null(), "fmi2Instantiate({MODEL}) failed: {:?}", take_messages());
        unsafe {
            assert_eq!((api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), Status::Ok, "{}", last_error());
            assert_eq!((api.fmi2EnterInitializationMode)(c), Status::Ok, "{}", last_error());
            assert_eq!((api.fmi2ExitInitializationMode)(c), Status::Ok, "{}", last_error());
            assert_eq!((api.fmi2DoStep)(c, 0.0, STEP, fmi2True), Status::Ok, "{}", last_error());
            let mut out = vec![f64::NAN; self.outputs.len()];
            let st = (api.fmi2GetReal)(c, self.outputs.as_ptr(), self.outputs.len(), out.as_mut_ptr());
            assert_eq!(st, Status::Ok, "{}", last_error());
            assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
            if errors {
                // A refused call: its message is formatted and logged.
                assert_eq!((api.fmi2DoStep)(c, 1.0, STEP, fmi2True), Status::Error);
                assert!(last_error().contains("fmi2DoStep"));
            }
            assert_eq!((api.fmi2Terminate)(c), Status::Ok, "{}", last_error());
            (api.fmi2FreeInstance)(c);
            if errors {
                // A GUID that matches no model: every interface is built for the message.
                let bad = c"{00000000-0000-0000-0000-000000000000}";
                let c = (api.fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, bad.as_ptr(), null(), &callbacks, 0, 0);
                assert!(c.is_null());
                assert!(last_error().contains("does not match any model in this library"));
            }
        }
        drop(api);
        assert!(!mapped(path), "{} is still mapped after dlclose: the library was not unloaded", path.display());
        instantiate
    }
}

#[test]
fn a_thousand_load_instantiate_step_free_unload_cycles_leave_the_heap_flat() {
    let cycles = match std::env::var("LOAD_CYCLES") {
        Ok(n) => n.parse().expect("LOAD_CYCLES is a number of cycles"),
        Err(_) => CYCLES,
    };
    let library = library_file();
    let info = model(MODEL);
    let guid = CString::new(info.guid.clone()).unwrap();
    let outputs: Vec<u32> = ["engine.speed", "vehicle.speed"].iter().map(|n| info.vr(n).unwrap()).collect();
    let cycle = Cycle { guid: &guid, outputs: &outputs };
    let temp = std::env::temp_dir().join(format!("load_cycles-{}", std::process::id()));

    let run = |k: usize| -> Duration {
        if k.is_multiple_of(COPY_EVERY) {
            let dir = temp.join(format!("fmu{k}"));
            let so = extract(&dir, library);
            let t = cycle.run(&so, Some(&file_uri(&dir.join("resources"))), true);
            std::fs::remove_dir_all(&dir).unwrap();
            t
        } else {
            cycle.run(library, None, false)
        }
    };

    let start = heap_in_use();
    let warm_up = WARM_UP.min(cycles);
    for k in 0..warm_up {
        run(k);
    }
    let base = heap_in_use();
    let t0 = Instant::now();
    let mut instantiate = Duration::ZERO;
    for k in 0..cycles {
        instantiate += run(warm_up + k);
    }
    let elapsed = t0.elapsed();
    let end = heap_in_use();
    let _ = std::fs::remove_dir_all(&temp);

    let growth = end as i64 - base as i64;
    let n = cycles.max(1) as f64;
    println!(
        "{cycles} load cycles of {MODEL} (every {COPY_EVERY}th from a fresh copy): heap in use {base} → {end} bytes \
         ({growth:+} bytes, {:+.1} bytes a cycle; {start} before the {warm_up} warm-up cycles)",
        growth as f64 / n
    );
    println!(
        "time: {:.2} s, {:.2} ms a cycle; fmi2Instantiate {:.0} µs on average",
        elapsed.as_secs_f64(),
        elapsed.as_secs_f64() * 1e3 / n,
        instantiate.as_secs_f64() * 1e6 / n
    );
    assert!(
        growth < LIMIT as i64,
        "the heap grew by {growth} bytes over {cycles} load cycles ({:.0} bytes a cycle): a load leaks",
        growth as f64 / n
    );
}
