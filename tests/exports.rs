//! The library exports every FMI 2.0 common and co-simulation function (importers refuse a
//! library that lacks one, even one whose capability is off).

use abi_tests::api;
use std::ffi::CStr;

/// FMI 2.0 §2.1 and §4.2, written out here independently of `fmi2::ffi::FUNCTION_NAMES`.
const STANDARD: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

#[test]
fn every_common_and_co_simulation_function_is_exported() {
    let api = api();
    let missing: Vec<&str> = STANDARD.iter().copied().filter(|name| api.symbol(name).is_none()).collect();
    assert!(missing.is_empty(), "{} lacks {missing:?}", api.path.display());
    let mut ours: Vec<&str> = fmi2::ffi::FUNCTION_NAMES.to_vec();
    let mut standard = STANDARD.to_vec();
    ours.sort_unstable();
    standard.sort_unstable();
    assert_eq!(ours, standard, "fmi2::ffi::FUNCTION_NAMES is the standard's list");
}

#[test]
fn version_and_types_platform() {
    let api = api();
    unsafe {
        assert_eq!(CStr::from_ptr((api.fmi2GetVersion)()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr((api.fmi2GetTypesPlatform)()).to_str().unwrap(), "default");
    }
}
