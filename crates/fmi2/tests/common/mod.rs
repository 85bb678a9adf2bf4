//! A tiny test model and an importer-side harness for calling the runtime directly.
//!
//! The logger is `test_support::logger`'s recording logger (re-exported here), which also
//! documents how a non-variadic Rust function serves as FMI's variadic logger callback.

#![allow(dead_code)]

use fmi2::ffi::*;
use fmi2::model::{Log, Model, StaticModel, Values};
use fmi2::{ModelBuilder, ModelInfo, ModelType, Registry};
use std::ffi::{CStr, CString};
use std::sync::Arc;

/// Value references of the Integrator model, in declaration order.
pub mod vr {
    pub const K: u32 = 0;
    pub const X0: u32 = 1;
    pub const FAIL_AT: u32 = 2;
    pub const PANIC_AT: u32 = 3;
    pub const U: u32 = 4;
    pub const MODE: u32 = 5;
    pub const HOLD: u32 = 6;
    pub const LABEL: u32 = 7;
    pub const X: u32 = 8;
    pub const Y: u32 = 9;
    pub const N: u32 = 10;
    pub const HELD: u32 = 11;
    pub const ECHO: u32 = 12;
}

fn build(name: &str, fmu_state: bool) -> Result<ModelInfo, String> {
    let mut b = ModelBuilder::new(name, "x' = k*u, y = k*u; for runtime tests");
    b.default_experiment(0.0, 1.0, Some(1e-3));
    b.capabilities().can_get_and_set_fmu_state = fmu_state;
    b.capabilities().can_serialize_fmu_state = fmu_state;
    b.real("k", "Gain").parameter().unit("1/s").start(1.0).range(0.0, 10.0);
    b.real("x0", "Initial state").parameter().start(0.0);
    b.real("fail_at", "do_step fails when a step ends after this time").tunable().start(1e300);
    b.real("panic_at", "do_step panics when a step ends after this time").tunable().start(1e300);
    b.real("u", "Input").input().start(0.0);
    b.integer("mode", "Integer input").input().start(0.0).range(0.0, 2.0);
    b.boolean("hold", "Freeze the state").input().start_bool(false);
    b.string("label", "A string parameter").parameter().start_str("none");
    b.real("x", "State").output().depends_on(&[]);
    b.real("y", "Direct feedthrough k*u").output().depends_on(&["u"]);
    b.integer("n", "Steps taken").output().depends_on(&[]);
    b.boolean("held", "hold at the last step").output().depends_on(&[]);
    b.string("echo", "label, copied at initialization").output().depends_on(&[]);
    b.build()
}

#[derive(Clone, Debug, PartialEq)]
pub struct Integrator {
    x: f64,
    n: i32,
}

impl Model for Integrator {
    fn exit_initialization(&mut self, values: &mut Values, _log: &mut dyn Log) -> Result<(), fmi2::Error> {
        if values.real(vr::X0) > 1e6 {
            return Err(fmi2::Error::argument("x0 is too large"));
        }
        self.x = values.real(vr::X0);
        self.n = 0;
        values.set_real(vr::X, self.x);
        values.set_real(vr::Y, values.real(vr::K) * values.real(vr::U));
        values.set_integer(vr::N, 0);
        let label = values.string(vr::LABEL).to_string();
        values.set_string(vr::ECHO, &label);
        Ok(())
    }

    fn do_step(&mut self, values: &mut Values, time: f64, step: f64, log: &mut dyn Log) -> Result<(), fmi2::Error> {
        let end = time + step;
        if end > values.real(vr::PANIC_AT) {
            panic!("deliberate panic at {end}");
        }
        // Fail before writing anything (the Model::do_step contract).
        if end > values.real(vr::FAIL_AT) {
            return Err(fmi2::Error::model(format!("deliberate failure at {end}")));
        }
        let u = values.real(vr::U);
        if u > 100.0 {
            log.warning("u is above 100");
        }
        let hold = values.boolean(vr::HOLD);
        if !hold {
            self.x += values.real(vr::K) * u * step;
        }
        self.n += 1;
        values.set_real(vr::X, self.x);
        values.set_real(vr::Y, values.real(vr::K) * u);
        values.set_integer(vr::N, self.n);
        values.set_boolean(vr::HELD, hold);
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut Values) {
        values.set_real(vr::Y, values.real(vr::K) * values.real(vr::U));
    }

    fn box_clone(&self) -> Box<dyn Model> {
        Box::new(self.clone())
    }

    fn serialize(&self, out: &mut Vec<u8>) -> Result<(), fmi2::Error> {
        out.extend_from_slice(&self.x.to_le_bytes());
        out.extend_from_slice(&self.n.to_le_bytes());
        Ok(())
    }

    fn deserialize(&mut self, _values: &Values, bytes: &[u8]) -> Result<(), fmi2::Error> {
        if bytes.len() != 12 {
            return Err(fmi2::Error::argument(format!("expected 12 bytes, got {}", bytes.len())));
        }
        self.x = f64::from_le_bytes(bytes[..8].try_into().unwrap());
        self.n = i32::from_le_bytes(bytes[8..].try_into().unwrap());
        Ok(())
    }
}

fn make(_info: &Arc<ModelInfo>) -> Result<Box<dyn Model>, String> {
    Ok(Box::new(Integrator { x: 0.0, n: 0 }))
}

pub static INTEGRATOR: StaticModel = StaticModel::new(|| build("Integrator", true), make);
/// The same model without FMU-state capabilities.
pub static PLAIN: StaticModel = StaticModel::new(|| build("Plain", false), make);
pub static REGISTRY: Registry = &[&INTEGRATOR, &PLAIN];

pub fn guid(model: &StaticModel) -> CString {
    CString::new(model.info(None).unwrap().guid.clone()).unwrap()
}

// ----------------------------------------------------------------------------------------
// The recording logger (thread-local, as tests run in parallel threads): test-support's.

#[allow(unused_imports, reason = "every test file includes this module and uses a part of it")]
pub use test_support::logger::{callbacks, last_message, logger, take_messages, Message, ENV};

// ----------------------------------------------------------------------------------------
// A thin importer over the runtime functions.

use fmi2::runtime as rt;

pub struct Fmu {
    pub c: fmi2Component,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { rt::free_instance(self.c) };
    }
}

impl Fmu {
    pub fn new(model: &StaticModel, logging_on: bool) -> Fmu {
        let callbacks = Box::new(callbacks());
        let g = guid(model);
        let c = unsafe {
            rt::instantiate(
                REGISTRY,
                c"inst".as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                c"file:///tmp/resources".as_ptr(),
                &*callbacks,
                fmi2False,
                logging_on as fmi2Boolean,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", take_messages());
        Fmu { c, _callbacks: callbacks }
    }

    /// Instantiated, set up for [0, stop] (or no stop time), initialized.
    pub fn initialized(model: &StaticModel, stop: Option<f64>) -> Fmu {
        let f = Fmu::new(model, false);
        assert_eq!(f.setup(0.0, stop), Status::Ok);
        assert_eq!(f.enter(), Status::Ok);
        assert_eq!(f.exit(), Status::Ok);
        f
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        unsafe { rt::setup_experiment(self.c, fmi2False, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    pub fn enter(&self) -> Status {
        unsafe { rt::enter_initialization_mode(self.c) }
    }
    pub fn exit(&self) -> Status {
        unsafe { rt::exit_initialization_mode(self.c) }
    }
    pub fn step(&self, t: f64, h: f64) -> Status {
        unsafe { rt::do_step(self.c, t, h, fmi2True) }
    }
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(unsafe { rt::get_real_status(self.c, fmi2LastSuccessfulTime, &mut t) }, Status::Ok);
        t
    }
    pub fn set_reals(&self, vrs: &[u32], xs: &[f64]) -> Status {
        assert_eq!(vrs.len(), xs.len());
        unsafe { rt::set_real(self.c, vrs.as_ptr(), vrs.len(), xs.as_ptr()) }
    }
    pub fn set_real(&self, vr: u32, x: f64) -> Status {
        self.set_reals(&[vr], &[x])
    }
    pub fn real(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        let s = unsafe { rt::get_real(self.c, &vr, 1, &mut x) };
        assert_eq!(s, Status::Ok, "get_real({vr}): {}", self.last_error());
        x
    }
    pub fn integer(&self, vr: u32) -> i32 {
        let mut x = -1;
        assert_eq!(unsafe { rt::get_integer(self.c, &vr, 1, &mut x) }, Status::Ok);
        x
    }
    pub fn boolean(&self, vr: u32) -> bool {
        let mut x = -1;
        assert_eq!(unsafe { rt::get_boolean(self.c, &vr, 1, &mut x) }, Status::Ok);
        x != 0
    }
    pub fn string(&self, vr: u32) -> String {
        let mut p: fmi2String = std::ptr::null();
        assert_eq!(unsafe { rt::get_string(self.c, &vr, 1, &mut p) }, Status::Ok);
        unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string()
    }
    pub fn last_error(&self) -> String {
        unsafe { rt::last_error(self.c) }.unwrap_or_default()
    }
    pub fn state(&self) -> fmi2::state::State {
        unsafe { rt::instance_state(self.c) }.unwrap()
    }
}
