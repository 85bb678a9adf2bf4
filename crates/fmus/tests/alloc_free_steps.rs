//! No heap allocation inside a step: for every shipped model, through the library's own exported
//! C functions (`fmus::fmi2*`, linked in-process), after initialization and a few warm-up
//! steps, at least 1000 rounds (and the whole default experiment, so that a vehicle goes
//! through its launch, every shift, the braking and the hold) of fmi2SetReal (every Real input at its start value), fmi2DoStep (the
//! model's default communication step), fmi2GetReal of every Real output and fmi2GetInteger of
//! every Integer output allocate nothing. Deterministic: it counts calls to the allocator on
//! this thread, it does not time anything.

use fmi2::ffi::*;
use fmi2::meta::{Causality, VarKind};
use std::ffi::CString;
use test_support::alloc::allocations_in;
use test_support::fmu::{file_uri, write_resources};
use test_support::logger::silent_callbacks;

// Counts the allocations (alloc, alloc_zeroed, realloc) made on each thread.
test_support::count_allocations!();

/// Rounds counted: at least this many, and enough to cover the default experiment.
const MIN_STEPS: usize = 1000;

#[test]
fn no_model_allocates_in_a_step_after_initialization() {
    let models = fmus::shipped_models().unwrap();
    assert!(models.len() >= 2);
    let mut report = Vec::new();
    for info in &models {
        // Resources (tire files, descriptions) written out as an importer's extracted FMU.
        let dir =
            std::env::temp_dir().join(format!("alloc_free_steps_{}_{}", std::process::id(), info.model_identifier));
        let _ = std::fs::remove_dir_all(&dir);
        write_resources(info, &dir);
        let uri = file_uri(&dir);
        let real_inputs: Vec<(u32, f64)> = info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .filter_map(|v| match v.kind {
                VarKind::Real { start, .. } => Some((v.value_reference, start.unwrap_or(0.0))),
                _ => None,
            })
            .collect();
        let outputs = |real: bool| -> Vec<u32> {
            info.variables
                .iter()
                .filter(|v| v.causality == Causality::Output)
                .filter(|v| {
                    matches!(v.kind, VarKind::Real { .. }) == real
                        && (real || matches!(v.kind, VarKind::Integer { .. }))
                })
                .map(|v| v.value_reference)
                .collect()
        };
        let (real_out, int_out) = (outputs(true), outputs(false));
        assert!(!real_out.is_empty(), "{} has Real outputs", info.model_name);
        let (in_vr, in_val): (Vec<u32>, Vec<f64>) = real_inputs.into_iter().unzip();
        let h = info.default_experiment.as_ref().and_then(|e| e.step_size).unwrap_or(1e-3);
        let span = info.default_experiment.as_ref().map(|e| e.stop_time - e.start_time).unwrap_or(0.0);
        let steps = MIN_STEPS.max((span / h).ceil() as usize).min(100_000);
        let name = CString::new("alloc").unwrap();
        let guid = CString::new(info.guid.clone()).unwrap();
        let cb = silent_callbacks();
        let mut reals = vec![0.0; real_out.len()];
        let mut ints = vec![0; int_out.len()];
        let mut t = 0.0;
        unsafe {
            let c = fmus::fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &cb,
                fmi2False,
                fmi2False,
            );
            assert!(!c.is_null(), "{}: instantiate", info.model_name);
            assert_eq!(fmus::fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), Status::Ok);
            assert_eq!(fmus::fmi2EnterInitializationMode(c), Status::Ok);
            assert_eq!(fmus::fmi2ExitInitializationMode(c), Status::Ok, "{}: initialize", info.model_name);
            let mut round = |t: &mut f64| {
                let s1 = fmus::fmi2SetReal(c, in_vr.as_ptr(), in_vr.len(), in_val.as_ptr());
                let s2 = fmus::fmi2DoStep(c, *t, h, fmi2True);
                *t += h;
                let s3 = fmus::fmi2GetReal(c, real_out.as_ptr(), real_out.len(), reals.as_mut_ptr());
                let s4 = fmus::fmi2GetInteger(c, int_out.as_ptr(), int_out.len(), ints.as_mut_ptr());
                [s1, s2, s3, s4]
            };
            for _ in 0..10 {
                assert_eq!(round(&mut t), [Status::Ok; 4], "{}: warm-up step at {t}", info.model_name);
            }
            let mut statuses = Vec::with_capacity(steps);
            let n = allocations_in(|| {
                for _ in 0..steps {
                    // `statuses` has its capacity: pushing does not allocate.
                    statuses.push(round(&mut t));
                }
            });
            assert!(statuses.iter().all(|s| *s == [Status::Ok; 4]), "{}: every call succeeded", info.model_name);
            assert!(reals.iter().all(|x| x.is_finite()), "{}: finite outputs {reals:?}", info.model_name);
            report.push((info.model_name.clone(), n, steps, t));
            fmus::fmi2FreeInstance(c);
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
    for (name, n, steps, t) in &report {
        eprintln!("{name:<22} {n} allocations in {steps} steps (to t = {t:.3} s)");
    }
    let bad: Vec<_> = report.iter().filter(|r| r.1 != 0).collect();
    assert!(bad.is_empty(), "models that allocated in a step: {bad:?}");
    // The counter itself works: an allocation in the window is seen.
    assert_eq!(allocations_in(|| drop(std::hint::black_box(vec![1u8; 16]))), 1);
}
