//! [`export_fmi2!`]: the C symbols of every FMI 2.0 common and co-simulation function.

/// Defines, at the invocation site, every FMI 2.0 common and co-simulation function
/// (`fmi2GetTypesPlatform` … `fmi2GetStringStatus`, see [`crate::ffi::FUNCTION_NAMES`]) as a
/// `#[unsafe(no_mangle)] unsafe extern "C"` function with the exact signature of
/// `fmi2Functions.h`, each delegating to [`crate::runtime`]. `$registry` (a [`crate::Registry`]) is the set of models
/// `fmi2Instantiate` chooses from by GUID. Invoke it once, at the root of the cdylib crate:
///
/// ```ignore
/// pub static REGISTRY: fmi2::Registry = &[&INERTIA, &SHAFT];
/// fmi2::export_fmi2!(REGISTRY);
/// ```
///
/// Each function is checked at compile time against its `fmi2XxxTYPE` in [`crate::ffi`].
/// Functions whose capability is off are exported too and return `fmi2Error` with a message:
/// importers refuse a library that lacks one. Each is an `unsafe fn`: its caller (the importer)
/// has the obligations of the `# Safety` section of the runtime function it delegates to.
///
/// The unsafe code of the expansion is written here, not at the invocation site, so an invoking
/// crate can keep `#![forbid(unsafe_code)]` (rustc does not report that lint for tokens of
/// another crate's macro); the generated items must not carry `#[allow(unsafe_code)]`, which
/// `forbid` rejects (E0453).
#[macro_export]
macro_rules! export_fmi2 {
    ($registry:expr) => {
        // SAFETY (`no_mangle`, every function below): the names are those of `fmi2Functions.h`,
        // defined once per library (invoke the macro once), and no other symbol of the library
        // has them; each signature is that of the header (the `const _` checks).
        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::runtime::get_types_platform()
        }
        const _: $crate::ffi::fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::runtime::get_version()
        }
        const _: $crate::ffi::fmi2GetVersionTYPE = fmi2GetVersion;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::ffi::fmi2Component,
            logging_on: $crate::ffi::fmi2Boolean,
            n_categories: usize,
            categories: *const $crate::ffi::fmi2String,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_debug_logging` are those of this C function's caller.
            unsafe { $crate::runtime::set_debug_logging(c, logging_on, n_categories, categories) }
        }
        const _: $crate::ffi::fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::ffi::fmi2String,
            fmu_type: $crate::ffi::fmi2Type,
            guid: $crate::ffi::fmi2String,
            resource_location: $crate::ffi::fmi2String,
            functions: *const $crate::ffi::fmi2CallbackFunctions,
            visible: $crate::ffi::fmi2Boolean,
            logging_on: $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Component {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::instantiate` are those of this C function's caller.
            unsafe {
                $crate::runtime::instantiate(
                    $registry,
                    instance_name,
                    fmu_type,
                    guid,
                    resource_location,
                    functions,
                    visible,
                    logging_on,
                )
            }
        }
        const _: $crate::ffi::fmi2InstantiateTYPE = fmi2Instantiate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::ffi::fmi2Component) {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::free_instance` are those of this C function's caller.
            unsafe { $crate::runtime::free_instance(c) }
        }
        const _: $crate::ffi::fmi2FreeInstanceTYPE = fmi2FreeInstance;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::ffi::fmi2Component,
            tolerance_defined: $crate::ffi::fmi2Boolean,
            tolerance: $crate::ffi::fmi2Real,
            start_time: $crate::ffi::fmi2Real,
            stop_time_defined: $crate::ffi::fmi2Boolean,
            stop_time: $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::setup_experiment` are those of this C function's caller.
            unsafe {
                $crate::runtime::setup_experiment(
                    c,
                    tolerance_defined,
                    tolerance,
                    start_time,
                    stop_time_defined,
                    stop_time,
                )
            }
        }
        const _: $crate::ffi::fmi2SetupExperimentTYPE = fmi2SetupExperiment;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::enter_initialization_mode` are those of this C function's caller.
            unsafe { $crate::runtime::enter_initialization_mode(c) }
        }
        const _: $crate::ffi::fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::exit_initialization_mode` are those of this C function's caller.
            unsafe { $crate::runtime::exit_initialization_mode(c) }
        }
        const _: $crate::ffi::fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Terminate(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::terminate` are those of this C function's caller.
            unsafe { $crate::runtime::terminate(c) }
        }
        const _: $crate::ffi::fmi2TerminateTYPE = fmi2Terminate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2Reset(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::reset` are those of this C function's caller.
            unsafe { $crate::runtime::reset(c) }
        }
        const _: $crate::ffi::fmi2ResetTYPE = fmi2Reset;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_real` are those of this C function's caller.
            unsafe { $crate::runtime::get_real(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2GetRealTYPE = fmi2GetReal;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::ffi::fmi2Integer,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_integer` are those of this C function's caller.
            unsafe { $crate::runtime::get_integer(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2GetIntegerTYPE = fmi2GetInteger;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_boolean` are those of this C function's caller.
            unsafe { $crate::runtime::get_boolean(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2GetBooleanTYPE = fmi2GetBoolean;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::ffi::fmi2String,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_string` are those of this C function's caller.
            unsafe { $crate::runtime::get_string(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2GetStringTYPE = fmi2GetString;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_real` are those of this C function's caller.
            unsafe { $crate::runtime::set_real(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2SetRealTYPE = fmi2SetReal;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::ffi::fmi2Integer,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_integer` are those of this C function's caller.
            unsafe { $crate::runtime::set_integer(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2SetIntegerTYPE = fmi2SetInteger;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_boolean` are those of this C function's caller.
            unsafe { $crate::runtime::set_boolean(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2SetBooleanTYPE = fmi2SetBoolean;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::ffi::fmi2String,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_string` are those of this C function's caller.
            unsafe { $crate::runtime::set_string(c, vr, nvr, value) }
        }
        const _: $crate::ffi::fmi2SetStringTYPE = fmi2SetString;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::ffi::fmi2Component,
            state: *mut $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_fmu_state` are those of this C function's caller.
            unsafe { $crate::runtime::get_fmu_state(c, state) }
        }
        const _: $crate::ffi::fmi2GetFMUstateTYPE = fmi2GetFMUstate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::ffi::fmi2Component,
            state: $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_fmu_state` are those of this C function's caller.
            unsafe { $crate::runtime::set_fmu_state(c, state) }
        }
        const _: $crate::ffi::fmi2SetFMUstateTYPE = fmi2SetFMUstate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::ffi::fmi2Component,
            state: *mut $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::free_fmu_state` are those of this C function's caller.
            unsafe { $crate::runtime::free_fmu_state(c, state) }
        }
        const _: $crate::ffi::fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::ffi::fmi2Component,
            state: $crate::ffi::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::serialized_fmu_state_size` are those of this C function's caller.
            unsafe { $crate::runtime::serialized_fmu_state_size(c, state, size) }
        }
        const _: $crate::ffi::fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::ffi::fmi2Component,
            state: $crate::ffi::fmi2FMUstate,
            bytes: *mut $crate::ffi::fmi2Byte,
            size: usize,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::serialize_fmu_state` are those of this C function's caller.
            unsafe { $crate::runtime::serialize_fmu_state(c, state, bytes, size) }
        }
        const _: $crate::ffi::fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::ffi::fmi2Component,
            bytes: *const $crate::ffi::fmi2Byte,
            size: usize,
            state: *mut $crate::ffi::fmi2FMUstate,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::deserialize_fmu_state` are those of this C function's caller.
            unsafe { $crate::runtime::deserialize_fmu_state(c, bytes, size, state) }
        }
        const _: $crate::ffi::fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::ffi::fmi2Component,
            v_unknown: *const $crate::ffi::fmi2ValueReference,
            n_unknown: usize,
            v_known: *const $crate::ffi::fmi2ValueReference,
            n_known: usize,
            dv_known: *const $crate::ffi::fmi2Real,
            dv_unknown: *mut $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_directional_derivative` are those of this C function's caller.
            unsafe {
                $crate::runtime::get_directional_derivative(
                    c, v_unknown, n_unknown, v_known, n_known, dv_known, dv_unknown,
                )
            }
        }
        const _: $crate::ffi::fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::ffi::fmi2Integer,
            value: *const $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::set_real_input_derivatives` are those of this C function's caller.
            unsafe { $crate::runtime::set_real_input_derivatives(c, vr, nvr, order, value) }
        }
        const _: $crate::ffi::fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::ffi::fmi2Component,
            vr: *const $crate::ffi::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::ffi::fmi2Integer,
            value: *mut $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_real_output_derivatives` are those of this C function's caller.
            unsafe { $crate::runtime::get_real_output_derivatives(c, vr, nvr, order, value) }
        }
        const _: $crate::ffi::fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::ffi::fmi2Component,
            current_communication_point: $crate::ffi::fmi2Real,
            communication_step_size: $crate::ffi::fmi2Real,
            no_set_fmu_state_prior_to_current_point: $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::do_step` are those of this C function's caller.
            unsafe {
                $crate::runtime::do_step(
                    c,
                    current_communication_point,
                    communication_step_size,
                    no_set_fmu_state_prior_to_current_point,
                )
            }
        }
        const _: $crate::ffi::fmi2DoStepTYPE = fmi2DoStep;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2CancelStep(c: $crate::ffi::fmi2Component) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::cancel_step` are those of this C function's caller.
            unsafe { $crate::runtime::cancel_step(c) }
        }
        const _: $crate::ffi::fmi2CancelStepTYPE = fmi2CancelStep;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::ffi::fmi2Component,
            kind: $crate::ffi::fmi2StatusKind,
            value: *mut $crate::ffi::fmi2Status,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_status` are those of this C function's caller.
            unsafe { $crate::runtime::get_status(c, kind, value) }
        }
        const _: $crate::ffi::fmi2GetStatusTYPE = fmi2GetStatus;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::ffi::fmi2Component,
            kind: $crate::ffi::fmi2StatusKind,
            value: *mut $crate::ffi::fmi2Real,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_real_status` are those of this C function's caller.
            unsafe { $crate::runtime::get_real_status(c, kind, value) }
        }
        const _: $crate::ffi::fmi2GetRealStatusTYPE = fmi2GetRealStatus;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::ffi::fmi2Component,
            kind: $crate::ffi::fmi2StatusKind,
            value: *mut $crate::ffi::fmi2Integer,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_integer_status` are those of this C function's caller.
            unsafe { $crate::runtime::get_integer_status(c, kind, value) }
        }
        const _: $crate::ffi::fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::ffi::fmi2Component,
            kind: $crate::ffi::fmi2StatusKind,
            value: *mut $crate::ffi::fmi2Boolean,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_boolean_status` are those of this C function's caller.
            unsafe { $crate::runtime::get_boolean_status(c, kind, value) }
        }
        const _: $crate::ffi::fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;

        #[unsafe(no_mangle)]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::ffi::fmi2Component,
            kind: $crate::ffi::fmi2StatusKind,
            value: *mut $crate::ffi::fmi2String,
        ) -> $crate::ffi::fmi2Status {
            // SAFETY: the arguments are passed on unchanged, so the obligations of
            // `runtime::get_string_status` are those of this C function's caller.
            unsafe { $crate::runtime::get_string_status(c, kind, value) }
        }
        const _: $crate::ffi::fmi2GetStringStatusTYPE = fmi2GetStringStatus;
    };
}
