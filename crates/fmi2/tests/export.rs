//! `export_fmi2!` expands to every FMI 2.0 common and co-simulation symbol with the header's
//! signature (checked at compile time against `fmi2::ffi::*TYPE`); the generated functions
//! delegate to the runtime.

mod common;

use common::*;
use fmi2::ffi::*;
use std::ffi::CStr;
use std::ptr::null;

fmi2::export_fmi2!(REGISTRY);

#[test]
fn the_exported_functions_work() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
        let cb = callbacks();
        let g = guid(&INTEGRATOR);
        let c = fmi2Instantiate(c"e".as_ptr(), fmi2CoSimulation, g.as_ptr(), null(), &cb, 0, 0);
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 1.0), Status::Ok);
        assert_eq!(fmi2EnterInitializationMode(c), Status::Ok);
        assert_eq!(fmi2SetReal(c, &vr::U, 1, &2.0), Status::Ok);
        assert_eq!(fmi2ExitInitializationMode(c), Status::Ok);
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), Status::Ok);
        let mut x = 0.0;
        assert_eq!(fmi2GetReal(c, &vr::X, 1, &mut x), Status::Ok);
        assert_eq!(x, 1.0);
        assert_eq!(fmi2DoStep(c, 0.5, 1.0, 1), Status::Error, "past the stop time");
        assert_eq!(fmi2Terminate(c), Status::Ok);
        fmi2FreeInstance(c);
    }
}

#[test]
fn every_function_is_exported() {
    // The names list and the generated functions agree (one per name).
    assert_eq!(FUNCTION_NAMES.len(), 34);
    let exported: [(&str, usize); 34] = [
        ("fmi2GetTypesPlatform", fmi2GetTypesPlatform as *const () as usize),
        ("fmi2GetVersion", fmi2GetVersion as *const () as usize),
        ("fmi2SetDebugLogging", fmi2SetDebugLogging as *const () as usize),
        ("fmi2Instantiate", fmi2Instantiate as *const () as usize),
        ("fmi2FreeInstance", fmi2FreeInstance as *const () as usize),
        ("fmi2SetupExperiment", fmi2SetupExperiment as *const () as usize),
        ("fmi2EnterInitializationMode", fmi2EnterInitializationMode as *const () as usize),
        ("fmi2ExitInitializationMode", fmi2ExitInitializationMode as *const () as usize),
        ("fmi2Terminate", fmi2Terminate as *const () as usize),
        ("fmi2Reset", fmi2Reset as *const () as usize),
        ("fmi2GetReal", fmi2GetReal as *const () as usize),
        ("fmi2GetInteger", fmi2GetInteger as *const () as usize),
        ("fmi2GetBoolean", fmi2GetBoolean as *const () as usize),
        ("fmi2GetString", fmi2GetString as *const () as usize),
        ("fmi2SetReal", fmi2SetReal as *const () as usize),
        ("fmi2SetInteger", fmi2SetInteger as *const () as usize),
        ("fmi2SetBoolean", fmi2SetBoolean as *const () as usize),
        ("fmi2SetString", fmi2SetString as *const () as usize),
        ("fmi2GetFMUstate", fmi2GetFMUstate as *const () as usize),
        ("fmi2SetFMUstate", fmi2SetFMUstate as *const () as usize),
        ("fmi2FreeFMUstate", fmi2FreeFMUstate as *const () as usize),
        ("fmi2SerializedFMUstateSize", fmi2SerializedFMUstateSize as *const () as usize),
        ("fmi2SerializeFMUstate", fmi2SerializeFMUstate as *const () as usize),
        ("fmi2DeSerializeFMUstate", fmi2DeSerializeFMUstate as *const () as usize),
        ("fmi2GetDirectionalDerivative", fmi2GetDirectionalDerivative as *const () as usize),
        ("fmi2SetRealInputDerivatives", fmi2SetRealInputDerivatives as *const () as usize),
        ("fmi2GetRealOutputDerivatives", fmi2GetRealOutputDerivatives as *const () as usize),
        ("fmi2DoStep", fmi2DoStep as *const () as usize),
        ("fmi2CancelStep", fmi2CancelStep as *const () as usize),
        ("fmi2GetStatus", fmi2GetStatus as *const () as usize),
        ("fmi2GetRealStatus", fmi2GetRealStatus as *const () as usize),
        ("fmi2GetIntegerStatus", fmi2GetIntegerStatus as *const () as usize),
        ("fmi2GetBooleanStatus", fmi2GetBooleanStatus as *const () as usize),
        ("fmi2GetStringStatus", fmi2GetStringStatus as *const () as usize),
    ];
    for ((name, f), expected) in exported.iter().zip(FUNCTION_NAMES) {
        assert_eq!(name, expected);
        assert_ne!(*f, 0);
    }
}
