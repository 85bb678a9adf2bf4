//! The runtime's entry points called directly, as an importer would call the C symbols.

mod common;

use common::*;
use fmi2::ffi::*;
use fmi2::runtime as rt;
use fmi2::state::State;
use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};

unsafe fn instantiate_with(name: *const c_char, fmu_type: i32, guid: *const c_char) -> fmi2Component {
    let cb = callbacks();
    rt::instantiate(REGISTRY, name, fmu_type, guid, null(), &cb, fmi2False, fmi2False)
}

#[test]
fn instantiate_checks_its_arguments() {
    take_messages();
    let g = guid(&INTEGRATOR);
    unsafe {
        let c = instantiate_with(c"ok".as_ptr(), fmi2CoSimulation, g.as_ptr());
        assert!(!c.is_null());
        rt::free_instance(c);

        let c = instantiate_with(c"a".as_ptr(), fmi2CoSimulation, c"{00000000-0000-0000-0000-000000000000}".as_ptr());
        assert!(c.is_null());
        let m = take_messages().pop().unwrap();
        assert_eq!(m.status, Status::Error);
        assert_eq!(m.category, "logStatusError");
        assert_eq!(m.instance, "a");
        assert_eq!(m.env, ENV);
        assert!(m.text.contains("GUID {00000000-0000-0000-0000-000000000000} does not match any model"), "{}", m.text);
        assert!(m.text.contains("Integrator {") && m.text.contains("Plain {"), "lists the models: {}", m.text);

        assert!(instantiate_with(c"me".as_ptr(), fmi2ModelExchange, g.as_ptr()).is_null());
        assert!(last_message().contains("fmi2ModelExchange (0) is not supported"));
        assert!(instantiate_with(c"x".as_ptr(), 7, g.as_ptr()).is_null());
        assert!(last_message().contains("invalid fmuType 7"));
        assert!(instantiate_with(null(), fmi2CoSimulation, g.as_ptr()).is_null());
        assert!(last_message().contains("instanceName is NULL"));
        assert!(instantiate_with(c"x".as_ptr(), fmi2CoSimulation, null()).is_null());
        assert!(last_message().contains("fmuGUID is NULL"));

        // An empty name is allowed; no callbacks at all, or a NULL logger, never crash.
        let c = instantiate_with(c"".as_ptr(), fmi2CoSimulation, g.as_ptr());
        assert!(!c.is_null());
        rt::free_instance(c);
        let c = rt::instantiate(REGISTRY, c"n".as_ptr(), 1, g.as_ptr(), null(), null(), 0, 1);
        assert!(!c.is_null());
        assert_eq!(rt::do_step(c, 0.0, 1.0, 0), Status::Error, "errors without a logger are fine");
        rt::free_instance(c);
        let mut cb = callbacks();
        cb.logger = None;
        assert!(rt::instantiate(REGISTRY, c"n".as_ptr(), 0, g.as_ptr(), null(), &cb, 0, 1).is_null());
        rt::free_instance(null_mut());
    }
}

#[test]
fn resource_locations() {
    let g = guid(&INTEGRATOR);
    let cb = callbacks();
    take_messages();
    for uri in [c"file:///tmp/a%20b/resources", c"file:/tmp/x", c"/tmp/plain"] {
        let c = unsafe { rt::instantiate(REGISTRY, c"r".as_ptr(), 1, g.as_ptr(), uri.as_ptr(), &cb, 0, 1) };
        assert!(!c.is_null());
        unsafe { rt::free_instance(c) };
    }
    assert!(take_messages().iter().all(|m| m.status != Status::Warning));
    // An undecodable location is not fatal: the model gets no resource path, with a warning.
    let c = unsafe { rt::instantiate(REGISTRY, c"r".as_ptr(), 1, g.as_ptr(), c"http://x/y".as_ptr(), &cb, 0, 1) };
    assert!(!c.is_null());
    let w = take_messages().into_iter().find(|m| m.status == Status::Warning).expect("a warning");
    assert!(w.text.contains("scheme 'http:'"), "{}", w.text);
    unsafe { rt::free_instance(c) };
}

#[test]
fn a_full_run() {
    let f = Fmu::new(&INTEGRATOR, false);
    assert_eq!(f.state(), State::Instantiated);
    assert_eq!(f.setup(0.0, Some(1.0)), Status::Ok);
    assert_eq!(f.set_reals(&[vr::K, vr::X0], &[2.0, 1.0]), Status::Ok);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.set_real(vr::U, 3.0), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.real(vr::X), 1.0);
    for i in 0..1000 {
        assert_eq!(f.step(i as f64 * 1e-3, 1e-3), Status::Ok, "step {i}: {}", f.last_error());
    }
    assert_eq!(f.time(), 1.0, "1000 steps of 1e-3 end exactly at 1");
    assert!((f.real(vr::X) - 7.0).abs() < 1e-12, "x = 1 + 2*3*1");
    assert_eq!(f.integer(vr::N), 1000);
    assert_eq!(f.step(1.0, 1e-3), Status::Error, "the stop time is 1");
    assert_eq!(unsafe { rt::terminate(f.c) }, Status::Ok);
    assert_eq!(f.state(), State::Terminated);
    assert_eq!(f.real(vr::X), f.real(vr::X), "outputs stay readable after terminate");
}

#[test]
fn set_real_refuses_bad_values_atomically() {
    let f = Fmu::new(&INTEGRATOR, false);
    for (x, needle) in [
        (f64::NAN, "NaN is not a finite number"),
        (f64::INFINITY, "inf is not a finite number"),
        (f64::NEG_INFINITY, "-inf is not a finite number"),
        (11.0, "11 is outside its range [0, 10]"),
        (-1e-300, "is outside its range [0, 10]"),
    ] {
        assert_eq!(f.set_real(vr::K, x), Status::Error);
        let e = f.last_error();
        assert!(e.starts_with("fmi2SetReal: variable 'k' (vr 0): "), "{e}");
        assert!(e.contains(needle), "{e}");
    }
    // A valid value before a bad one in the same call is not written either.
    assert_eq!(f.set_reals(&[vr::X0, vr::K], &[5.0, f64::NAN]), Status::Error);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.real(vr::K), 1.0);
    assert_eq!(f.real(vr::X0), 0.0);
    assert_eq!(f.state(), State::InitializationMode, "the instance stays usable");
    assert_eq!(f.set_reals(&[vr::X0, vr::K], &[5.0, 10.0]), Status::Ok, "the bounds are inclusive");
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.real(vr::X), 5.0);
}

#[test]
fn value_references_and_types() {
    let f = Fmu::initialized(&INTEGRATOR, None);
    let mut x = 0.0;
    unsafe {
        assert_eq!(rt::get_real(f.c, &99, 1, &mut x), Status::Error);
        assert!(f.last_error().contains("unknown value reference 99 (model Integrator has value references 0..12)"));
        assert_eq!(rt::set_real(f.c, &99, 1, &1.0), Status::Error);
        assert!(f.last_error().contains("unknown value reference 99"));
        assert_eq!(rt::get_real(f.c, &vr::MODE, 1, &mut x), Status::Error);
        assert!(f.last_error().contains("value reference 5 is the Integer variable 'mode', not a Real variable"));
        let mut i = 0;
        assert_eq!(rt::get_integer(f.c, &vr::U, 1, &mut i), Status::Error);
        assert_eq!(rt::set_integer(f.c, &vr::U, 1, &1), Status::Error);
        assert_eq!(rt::set_boolean(f.c, &vr::MODE, 1, &1), Status::Error);
        assert_eq!(rt::set_string(f.c, &vr::U, 1, &c"a".as_ptr()), Status::Error);
        // NULL arrays with n > 0 are errors; with n = 0 they are fine.
        assert_eq!(rt::get_real(f.c, null(), 1, &mut x), Status::Error);
        assert!(f.last_error().contains("fmi2GetReal: vr is NULL"));
        assert_eq!(rt::get_real(f.c, &vr::X, 1, null_mut()), Status::Error);
        assert!(f.last_error().contains("fmi2GetReal: value is NULL"));
        assert_eq!(rt::set_real(f.c, &vr::U, 1, null()), Status::Error);
        assert_eq!(rt::set_real(f.c, null(), 1, &1.0), Status::Error);
        assert_eq!(rt::get_real(f.c, null(), 0, null_mut()), Status::Ok);
        assert_eq!(rt::set_real(f.c, null(), 0, null()), Status::Ok);
        assert_eq!(rt::get_string(f.c, null(), 2, null_mut()), Status::Error);
        assert_eq!(rt::set_string(f.c, &vr::LABEL, 1, null()), Status::Error);
    }
    assert_eq!(f.step(0.0, 0.1), Status::Ok, "still usable");
}

#[test]
fn integers_booleans_strings() {
    let f = Fmu::new(&INTEGRATOR, false);
    unsafe {
        assert_eq!(rt::set_integer(f.c, &vr::MODE, 1, &3), Status::Error);
        assert!(f.last_error().contains("variable 'mode' (vr 5): 3 is outside its range [0, 2]"));
        assert_eq!(rt::set_integer(f.c, &vr::MODE, 1, &2), Status::Ok);
        assert_eq!(rt::set_boolean(f.c, &vr::HOLD, 1, &7), Status::Ok, "non-zero is true");
        let strings = [c"first".as_ptr(), null()];
        assert_eq!(rt::set_string(f.c, [vr::LABEL, vr::LABEL].as_ptr(), 2, strings.as_ptr()), Status::Error);
        assert!(f.last_error().contains("variable 'label' (vr 7): the string is NULL"));
        let bad = [0xffu8, 0];
        assert_eq!(rt::set_string(f.c, &vr::LABEL, 1, &(bad.as_ptr() as *const c_char)), Status::Error);
        assert!(f.last_error().contains("not UTF-8"));
        // The text is copied: the importer's buffer may go away.
        let owned = std::ffi::CString::new("caf\u{e9} 100%").unwrap();
        assert_eq!(rt::set_string(f.c, &vr::LABEL, 1, &owned.as_ptr()), Status::Ok);
        drop(owned);
    }
    assert_eq!(f.setup(0.0, None), Status::Ok);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.integer(vr::MODE), 2);
    assert!(f.boolean(vr::HOLD));
    assert_eq!(f.string(vr::ECHO), "caf\u{e9} 100%");
    assert_eq!(f.step(0.0, 0.5), Status::Ok);
    assert!(f.boolean(vr::HELD));

    // Several strings in one call; pointers stay valid until the next fmi2GetString.
    let mut out = [null(); 2];
    unsafe {
        assert_eq!(rt::get_string(f.c, [vr::LABEL, vr::ECHO].as_ptr(), 2, out.as_mut_ptr()), Status::Ok);
        assert_eq!(f.real(vr::X), 0.0);
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "caf\u{e9} 100%");
        assert_eq!(CStr::from_ptr(out[1]).to_str().unwrap(), "caf\u{e9} 100%");
    }
}

#[test]
fn calls_in_the_wrong_state() {
    let f = Fmu::new(&INTEGRATOR, false);
    assert_eq!(f.step(0.0, 1e-3), Status::Error);
    assert_eq!(f.last_error(), "fmi2DoStep is not allowed in state instantiated (allowed in: stepComplete)");
    let mut x = 0.0;
    assert_eq!(unsafe { rt::get_real(f.c, &vr::X, 1, &mut x) }, Status::Error);
    assert!(f.last_error().starts_with("fmi2GetReal is not allowed in state instantiated"));
    assert_eq!(f.exit(), Status::Error);
    assert_eq!(unsafe { rt::terminate(f.c) }, Status::Error);
    assert_eq!(f.state(), State::Instantiated, "state errors change nothing");

    // Setting an output is never allowed; approx/exact variables only before initialization.
    assert_eq!(f.set_real(vr::X, 1.0), Status::Error);
    assert!(f.last_error().contains("variable 'x' (vr 8, causality output, variability continuous, initial calculated) cannot be set in state instantiated"), "{}", f.last_error());
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.enter(), Status::Error);
    assert_eq!(f.setup(0.0, None), Status::Error, "fmi2SetupExperiment only before initialization");
    assert_eq!(f.exit(), Status::Ok);

    // After initialization: a fixed parameter is refused, a tunable one and inputs are fine.
    assert_eq!(f.set_real(vr::K, 2.0), Status::Error);
    let e = f.last_error();
    assert!(e.contains("variable 'k' (vr 0, causality parameter, variability fixed, initial exact) cannot be set in state stepComplete: after initialization only inputs and tunable parameters can be set"), "{e}");
    assert_eq!(f.real(vr::K), 1.0, "the old value is kept");
    assert_eq!(f.set_real(vr::FAIL_AT, 5.0), Status::Ok);
    assert_eq!(f.set_real(vr::U, 1.0), Status::Ok);
    assert_eq!(unsafe { rt::set_string(f.c, &vr::LABEL, 1, &c"x".as_ptr()) }, Status::Error);
    assert_eq!(unsafe { rt::cancel_step(f.c) }, Status::Error);
    assert!(f.last_error().contains("fmi2CancelStep is not allowed in state stepComplete"));
    assert_eq!(f.step(0.0, 0.5), Status::Ok);

    assert_eq!(unsafe { rt::terminate(f.c) }, Status::Ok);
    assert_eq!(f.step(0.5, 0.5), Status::Error);
    assert_eq!(f.set_real(vr::U, 1.0), Status::Error);
    assert!(f.last_error().contains("fmi2SetReal is not allowed in state terminated"));
    assert_eq!(f.real(vr::X), 0.5);
}

#[test]
fn do_step_checks_its_time_arguments() {
    let f = Fmu::initialized(&INTEGRATOR, Some(1.0));
    assert_eq!(f.set_real(vr::U, 1.0), Status::Ok);
    assert_eq!(f.step(0.0, 0.25), Status::Ok);
    for (t, h, needle) in [
        (0.25, 0.0, "communicationStepSize 0 must be a finite number > 0"),
        (0.25, -0.1, "communicationStepSize -0.1 must be"),
        (0.25, f64::NAN, "communicationStepSize NaN must be"),
        (0.25, f64::INFINITY, "communicationStepSize inf must be"),
        (f64::NAN, 0.1, "currentCommunicationPoint NaN is not a finite number"),
        (0.0, 0.1, "currentCommunicationPoint 0 is not the end of the last step (0.25)"),
        (0.3, 0.1, "currentCommunicationPoint 0.3 is not the end of the last step (0.25)"),
        (0.25, 0.76, "ends at 1.01, after the stop time 1"),
    ] {
        assert_eq!(f.step(t, h), Status::Error, "t={t} h={h}");
        let e = f.last_error();
        assert!(e.starts_with("fmi2DoStep: ") && e.contains(needle), "{e}");
        assert_eq!(f.state(), State::StepComplete);
        assert_eq!(f.time(), 0.25);
        assert_eq!(f.real(vr::X), 0.25, "nothing moved");
    }
    // A master time off by rounding is accepted; the instance continues on its own clock.
    assert_eq!(f.step(0.25 + 1e-12, 0.25), Status::Ok);
    assert_eq!(f.time(), 0.5);
    assert_eq!(f.step(0.5, 0.5 + 1e-12), Status::Ok, "an end within tolerance of the stop time is snapped");
    assert_eq!(f.time(), 1.0);
    assert_eq!(f.real(vr::X), 1.0 + 1e-12);
}

#[test]
fn a_failing_step_is_rolled_back() {
    let f = Fmu::initialized(&INTEGRATOR, None);
    assert_eq!(f.set_reals(&[vr::U, vr::FAIL_AT], &[2.0, 0.3]), Status::Ok);
    assert_eq!(f.step(0.0, 0.25), Status::Ok);
    assert_eq!(f.real(vr::X), 0.5);
    assert_eq!(f.step(0.25, 0.25), Status::Error);
    let e = f.last_error();
    assert!(e.contains("model Integrator failed in the step from 0.25 by 0.25: deliberate failure at 0.5"), "{e}");
    assert_eq!(f.real(vr::X), 0.5, "the output stays at the last good step");
    assert_eq!(f.time(), 0.25);
    assert_eq!(f.state(), State::StepComplete);
    assert_eq!(f.set_real(vr::FAIL_AT, 1e300), Status::Ok);
    assert_eq!(f.step(0.25, 0.25), Status::Ok, "the instance continues from its last good state");
    assert_eq!(f.real(vr::X), 1.0);
    assert_eq!(f.integer(vr::N), 2);
}

#[test]
fn a_failing_initialization_stays_in_initialization_mode() {
    let f = Fmu::new(&INTEGRATOR, false);
    assert_eq!(f.set_real(vr::X0, 1e7), Status::Ok);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Error);
    assert!(f.last_error().contains("fmi2ExitInitializationMode: model Integrator: x0 is too large"));
    assert_eq!(f.state(), State::InitializationMode);
    assert_eq!(f.set_real(vr::X0, 1.0), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.real(vr::X), 1.0);
}

#[test]
fn a_panic_becomes_fatal() {
    take_messages();
    let f = Fmu::initialized(&INTEGRATOR, None);
    assert_eq!(f.set_real(vr::PANIC_AT, 0.5), Status::Ok);
    assert_eq!(f.step(0.0, 0.25), Status::Ok);
    assert_eq!(f.step(0.25, 0.5), Status::Fatal);
    assert_eq!(f.state(), State::Fatal);
    let m = take_messages().pop().unwrap();
    assert_eq!((m.status, m.category.as_str()), (Status::Fatal, "logStatusFatal"));
    assert!(m.text.contains("fmi2DoStep: internal error (panic): deliberate panic at 0.75"), "{}", m.text);
    // Only free is allowed now.
    let mut x = 0.0;
    assert_eq!(unsafe { rt::get_real(f.c, &vr::X, 1, &mut x) }, Status::Error);
    assert_eq!(unsafe { rt::reset(f.c) }, Status::Error);
    assert_eq!(f.step(0.25, 0.25), Status::Error);
    // Other instances are unaffected.
    let g = Fmu::initialized(&INTEGRATOR, None);
    assert_eq!(g.step(0.0, 1.0), Status::Ok);
}

#[test]
fn direct_feedthrough_is_updated_before_a_get() {
    let f = Fmu::initialized(&INTEGRATOR, None);
    assert_eq!(f.set_real(vr::U, 4.0), Status::Ok);
    assert_eq!(f.real(vr::Y), 4.0, "y = k*u without a step");
    assert_eq!(f.real(vr::X), 0.0);
}

#[test]
fn reset_returns_to_the_instantiated_state() {
    let f = Fmu::new(&INTEGRATOR, false);
    assert_eq!(f.setup(2.0, Some(3.0)), Status::Ok);
    assert_eq!(f.set_real(vr::X0, 4.0), Status::Ok);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.set_real(vr::U, 1.0), Status::Ok);
    assert_eq!(f.step(2.0, 0.5), Status::Ok);
    assert_eq!(unsafe { rt::reset(f.c) }, Status::Ok);
    assert_eq!(f.state(), State::Instantiated);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(f.real(vr::X0), 0.0, "start values again");
    assert_eq!(f.real(vr::U), 0.0);
    assert_eq!(f.time(), 0.0, "time too");
    assert_eq!(f.integer(vr::N), 0);
    assert_eq!(f.step(0.0, 10.0), Status::Ok, "no stop time any more");
}

#[test]
fn logging_follows_set_debug_logging() {
    take_messages();
    let f = Fmu::new(&INTEGRATOR, true);
    // loggingOn enables every category but the call trace, which is asked for explicitly.
    let trace = take_messages();
    assert!(trace.iter().all(|m| m.category != "logAll"), "{trace:?}");
    assert_eq!(f.setup(0.0, None), Status::Ok);
    assert!(take_messages().is_empty());
    assert_eq!(unsafe { rt::reset(f.c) }, Status::Ok);
    assert_eq!(unsafe { rt::set_debug_logging(f.c, 1, 0, null()) }, Status::Ok);
    assert_eq!(f.setup(0.0, None), Status::Ok);
    let trace = take_messages();
    assert!(trace.iter().any(|m| m.category == "logAll" && m.text.contains("fmi2SetupExperiment")), "{trace:?}");
    assert!(trace.iter().all(|m| m.instance == "inst" && m.env == ENV));
    assert_eq!(unsafe { rt::reset(f.c) }, Status::Ok);

    unsafe {
        let cats = [c"logStatusWarning".as_ptr(), c"logNoSuchThing".as_ptr()];
        assert_eq!(rt::set_debug_logging(f.c, 1, 2, cats.as_ptr()), Status::Error);
        assert!(f
            .last_error()
            .contains("unknown log category 'logNoSuchThing' (declared: logEvents, logStatusWarning"));
        assert_eq!(rt::set_debug_logging(f.c, 1, 1, null()), Status::Error);
        let cats = [null::<c_char>()];
        assert_eq!(rt::set_debug_logging(f.c, 1, 1, cats.as_ptr()), Status::Error);
        assert!(f.last_error().contains("categories[0] is NULL"));
        take_messages();
        // Only warnings: no call traces any more.
        let cats = [c"logStatusWarning".as_ptr()];
        assert_eq!(rt::set_debug_logging(f.c, 1, 1, cats.as_ptr()), Status::Ok);
    }
    assert_eq!(f.setup(0.0, None), Status::Ok);
    assert_eq!(f.enter(), Status::Ok);
    assert_eq!(f.exit(), Status::Ok);
    assert_eq!(take_messages(), vec![]);
    assert_eq!(f.set_real(vr::U, 200.0), Status::Ok);
    assert_eq!(f.step(0.0, 0.1), Status::Warning, "a model warning makes the call return fmi2Warning");
    let m = take_messages();
    assert_eq!(m.len(), 1);
    assert_eq!(
        (m[0].status, m[0].category.as_str(), m[0].text.as_str()),
        (Status::Warning, "logStatusWarning", "u is above 100")
    );

    // Debug logging off: warnings are silent, errors are still reported.
    assert_eq!(unsafe { rt::set_debug_logging(f.c, 0, 0, null()) }, Status::Ok);
    assert_eq!(f.step(0.1, 0.1), Status::Warning);
    assert_eq!(take_messages(), vec![]);
    assert_eq!(f.step(5.0, 0.1), Status::Error);
    let m = take_messages();
    assert_eq!(m.len(), 1);
    assert_eq!((m[0].status, m[0].category.as_str()), (Status::Error, "logStatusError"));

    // All categories again.
    assert_eq!(unsafe { rt::set_debug_logging(f.c, 1, 0, null()) }, Status::Ok);
    assert_eq!(f.step(0.2, 0.1), Status::Warning);
    let m = take_messages();
    assert!(m.iter().any(|m| m.category == "logAll" && m.text.starts_with("fmi2DoStep: from 0.2")), "{m:?}");
    assert!(m.iter().any(|m| m.category == "logStatusWarning"));
}

/// Logged text reads as plain text: numbers in their shortest form, no Rust `Debug` forms
/// (`Some(60.0)`, `None`).
#[test]
fn traced_calls_read_as_plain_text() {
    take_messages();
    let texts = |f: &Fmu, stop: Option<f64>| {
        assert_eq!(unsafe { rt::set_debug_logging(f.c, 1, 0, null()) }, Status::Ok);
        assert_eq!(f.setup(0.0, stop), Status::Ok);
        assert_eq!(f.enter(), Status::Ok);
        assert_eq!(f.exit(), Status::Ok);
        assert_eq!(f.step(0.0, 0.25), Status::Ok);
        assert_eq!(unsafe { rt::terminate(f.c) }, Status::Ok);
        take_messages().into_iter().map(|m| m.text).collect::<Vec<_>>()
    };
    let f = Fmu::new(&INTEGRATOR, true);
    let with_stop = texts(&f, Some(60.0));
    let f = Fmu::new(&INTEGRATOR, true);
    let without = texts(&f, None);
    for (texts, setup) in [
        (&with_stop, "fmi2SetupExperiment: startTime 0, stopTime 60"),
        (&without, "fmi2SetupExperiment: startTime 0, no stopTime"),
    ] {
        assert!(texts.iter().any(|t| t == setup), "{setup:?} in {texts:?}");
        assert!(texts.iter().any(|t| t == "fmi2DoStep: from 0 by 0.25"), "{texts:?}");
        assert!(texts.iter().any(|t| t == "fmi2Terminate at time 0.25"), "{texts:?}");
        for t in texts {
            assert!(!t.contains("Some(") && !t.contains("None") && !t.contains(".0,"), "Rust formatting in {t:?}");
        }
    }
    // A huge value is written as 1e300, not as 301 digits.
    let f = Fmu::new(&INTEGRATOR, true);
    assert_eq!(f.setup(1e300, Some(0.0)), Status::Error);
    assert!(f.last_error().contains("stopTime 0 must be a finite number >= startTime 1e300"), "{}", f.last_error());
}

#[test]
fn messages_are_not_format_strings() {
    take_messages();
    let f = Fmu::new(&INTEGRATOR, false);
    // Percent signs in a message reach the logger verbatim (the logger asserts format "%s").
    let weird = c"%s%n%x";
    assert!(unsafe { instantiate_with(c"%n".as_ptr(), 1, weird.as_ptr()) }.is_null());
    let m = take_messages().pop().unwrap();
    assert!(m.text.contains("GUID %s%n%x does not match"), "{}", m.text);
    assert_eq!(m.instance, "%n");
    drop(f);
}

#[test]
fn status_queries() {
    let f = Fmu::initialized(&INTEGRATOR, None);
    unsafe {
        let mut s = Status::Ok;
        assert_eq!(rt::get_status(f.c, fmi2DoStepStatus, &mut s), Status::Error);
        assert!(f.last_error().contains("fmi2DoStep is synchronous"));
        let mut x = -1.0;
        assert_eq!(rt::get_real_status(f.c, fmi2LastSuccessfulTime, &mut x), Status::Ok);
        assert_eq!(x, 0.0);
        assert_eq!(rt::get_real_status(f.c, fmi2Terminated, &mut x), Status::Error);
        assert!(f.last_error().contains("use fmi2GetBooleanStatus"));
        assert_eq!(rt::get_real_status(f.c, 42, &mut x), Status::Error);
        assert!(f.last_error().contains("invalid fmi2StatusKind 42"));
        assert_eq!(rt::get_real_status(f.c, fmi2LastSuccessfulTime, null_mut()), Status::Error);
        let mut b = 7;
        assert_eq!(rt::get_boolean_status(f.c, fmi2Terminated, &mut b), Status::Ok);
        assert_eq!(b, fmi2False);
        let mut i = 0;
        assert_eq!(rt::get_integer_status(f.c, fmi2DoStepStatus, &mut i), Status::Error);
        let mut p: fmi2String = null();
        assert_eq!(rt::get_string_status(f.c, fmi2PendingStatus, &mut p), Status::Error);
        assert!(f.last_error().contains("fmi2PendingStatus"));
        assert_eq!(f.step(0.0, 0.5), Status::Ok);
        assert_eq!(rt::get_real_status(f.c, fmi2LastSuccessfulTime, &mut x), Status::Ok);
        assert_eq!(x, 0.5);
        // Unsupported capabilities.
        assert_eq!(rt::set_real_input_derivatives(f.c, &vr::U, 1, &1, &1.0), Status::Error);
        assert!(f.last_error().contains("canInterpolateInputs"));
        assert_eq!(rt::get_real_output_derivatives(f.c, &vr::X, 1, &1, &mut x), Status::Error);
        assert!(f.last_error().contains("maxOutputDerivativeOrder"));
        assert_eq!(rt::get_directional_derivative(f.c, &vr::X, 1, &vr::U, 1, &1.0, &mut x), Status::Error);
        assert!(f.last_error().contains("providesDirectionalDerivative"));
    }
    assert_eq!(f.step(0.5, 0.5), Status::Ok);
}

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(CStr::from_ptr(rt::get_types_platform()).to_str().unwrap(), "default");
        assert_eq!(CStr::from_ptr(rt::get_version()).to_str().unwrap(), "2.0");
    }
}

#[test]
fn a_null_instance_is_an_error_for_every_function() {
    let c: fmi2Component = null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let mut p: fmi2String = null();
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let mut s = Status::Ok;
    let mut buf = [0 as c_char; 8];
    let e = Status::Error;
    unsafe {
        assert_eq!(rt::set_debug_logging(c, 1, 0, null()), e);
        assert_eq!(rt::setup_experiment(c, 0, 0.0, 0.0, 0, 0.0), e);
        assert_eq!(rt::enter_initialization_mode(c), e);
        assert_eq!(rt::exit_initialization_mode(c), e);
        assert_eq!(rt::terminate(c), e);
        assert_eq!(rt::reset(c), e);
        assert_eq!(rt::get_real(c, &0, 1, &mut x), e);
        assert_eq!(rt::get_integer(c, &0, 1, &mut i), e);
        assert_eq!(rt::get_boolean(c, &0, 1, &mut i), e);
        assert_eq!(rt::get_string(c, &0, 1, &mut p), e);
        assert_eq!(rt::set_real(c, &0, 1, &1.0), e);
        assert_eq!(rt::set_integer(c, &0, 1, &1), e);
        assert_eq!(rt::set_boolean(c, &0, 1, &1), e);
        assert_eq!(rt::set_string(c, &0, 1, &c"".as_ptr()), e);
        assert_eq!(rt::get_fmu_state(c, &mut st), e);
        assert_eq!(rt::set_fmu_state(c, st), e);
        assert_eq!(rt::free_fmu_state(c, &mut st), e);
        assert_eq!(rt::serialized_fmu_state_size(c, st, &mut size), e);
        assert_eq!(rt::serialize_fmu_state(c, st, buf.as_mut_ptr(), buf.len()), e);
        assert_eq!(rt::deserialize_fmu_state(c, buf.as_ptr(), buf.len(), &mut st), e);
        assert_eq!(rt::get_directional_derivative(c, null(), 0, null(), 0, null(), null_mut()), e);
        assert_eq!(rt::set_real_input_derivatives(c, null(), 0, null(), null()), e);
        assert_eq!(rt::get_real_output_derivatives(c, null(), 0, null(), null_mut()), e);
        assert_eq!(rt::do_step(c, 0.0, 1.0, 0), e);
        assert_eq!(rt::cancel_step(c), e);
        assert_eq!(rt::get_status(c, 0, &mut s), e);
        assert_eq!(rt::get_real_status(c, 2, &mut x), e);
        assert_eq!(rt::get_integer_status(c, 0, &mut i), e);
        assert_eq!(rt::get_boolean_status(c, 3, &mut i), e);
        assert_eq!(rt::get_string_status(c, 1, &mut p), e);
        rt::free_instance(c);
        // A pointer that is not an instance is recognised as well.
        let mut not_an_instance = [0u64; 64];
        let bogus = not_an_instance.as_mut_ptr() as fmi2Component;
        assert_eq!(rt::do_step(bogus, 0.0, 1.0, 0), e);
        rt::free_instance(bogus);
    }
}

#[test]
fn instances_are_independent_across_threads() {
    let handles: Vec<_> = (0..4)
        .map(|k| {
            std::thread::spawn(move || {
                let f = Fmu::initialized(&INTEGRATOR, None);
                assert_eq!(f.set_real(vr::U, k as f64), Status::Ok);
                for i in 0..100 {
                    assert_eq!(f.step(i as f64 * 0.01, 0.01), Status::Ok);
                }
                f.real(vr::X)
            })
        })
        .collect();
    for (k, h) in handles.into_iter().enumerate() {
        assert!((h.join().unwrap() - k as f64).abs() < 1e-12);
    }
}
