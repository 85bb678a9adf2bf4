//! Every FMI 2.0 common and co-simulation function as a Rust function over raw C arguments.
//! [`crate::export_fmi2!`] binds them to the C symbols; tests may call them directly.
//!
//! # Safety at the boundary
//! - Every entry point runs inside `catch_unwind`: a panic never unwinds into C. It becomes
//!   `fmi2Fatal`, the instance goes to state `fatal` (only `fmi2FreeInstance` is accepted
//!   afterwards) and the panic message is logged. Instances share no mutable state, so a
//!   fatal error in one leaves the others usable.
//! - A NULL instance gives `fmi2Error` (nothing can be logged without an instance). A
//!   non-NULL pointer that is not an instance of this library is detected by a magic number
//!   on a best-effort basis (a dangling pointer remains undefined behaviour).
//! - NULL array arguments with a non-zero length, NULL output pointers and NULL strings are
//!   errors, never dereferenced.
//! - The `# Safety` sections below say *live instance* for a pointer returned by
//!   [`instantiate`], not yet passed to [`free_instance`] and not in use by another call at the
//!   same time.
//!
//! # Error policy
//! - A call in a state where [`crate::state::CALL_TABLE`] does not allow it returns
//!   `fmi2Error` and changes nothing.
//! - Bad arguments (unknown or mistyped value reference, NaN/Inf, a value outside
//!   `[min, max]`, a variable that may not be set in the current state, a NULL pointer, a
//!   `fmi2DoStep` time that is not the end of the last step, a non-positive step, a step past
//!   the stop time, a foreign FMU state) return `fmi2Error` and leave the instance unchanged
//!   in its previous state: the standard lets the FMU decide whether it can continue after
//!   `fmi2Error`, and here it always can. Every `fmi2Set*` call is atomic: all values are
//!   checked before any is written.
//! - A model failure (`Model::do_step`, `enter_initialization` or `exit_initialization`
//!   returning `Err`) also returns `fmi2Error`: the model leaves its state and, in `do_step`,
//!   the values unchanged by contract (for the initialization calls the values are restored
//!   from a preallocated copy taken before the call), and the instance stays in its state
//!   (`stepComplete` at the last good communication point, or initialization mode).
//!   `fmi2Discard` is not used: it means "computed only up to some point", which is never the
//!   case, and it would move the instance to `stepFailed`, from which it cannot step again.
//! - The instance enters state `error` only when it is really unusable: when `fmi2Reset`
//!   cannot re-create the model. Then `fmi2Reset` (or an earlier FMU state) can recover it.
//!
//! # Time
//! See [`crate::clock`]: `currentCommunicationPoint` must match the end of the last step
//! within `1e-9·max(1, |t|)`; time is kept as `base + n·h`. `fmi2SetupExperiment` is
//! optional: without it the start time is 0 and there is no stop time.
//!
//! # Variables
//! Which variables may be set follows FMI 2.0 §4.2.4: before initialization (`instantiated`)
//! inputs and variables with `initial` exact or approx; in initialization mode inputs and
//! variables with `initial` exact; in `stepComplete` inputs and tunable parameters; constants,
//! calculated variables and the independent variable never. Outputs with direct feedthrough
//! are recomputed (`Model::update_outputs`) before the first get after a set.
//!
//! # Logging
//! See [`crate::logging`]: errors are always passed to the importer's logger, debug messages
//! only when enabled.

// Patterns match the FMI constants under their C names (fmi2CoSimulation, fmi2Terminated, …).
#![allow(non_upper_case_globals)]

use crate::clock::show;
use crate::clock::Clock;
use crate::error::{Error, ErrorKind};
use crate::ffi::*;
use crate::logging::{c_string, log_without_instance, Logger};
use crate::meta::{Causality, Initial, ModelInfo, ScalarVariable, VarKind, VarType, Variability};
use crate::model::{Model, ModelType, Registry, Values};
use crate::snapshot::Snapshot;
use crate::state::{Func, State};
use std::any::Any;
use std::ffi::{c_char, CStr, CString};
use std::mem::MaybeUninit;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;
use std::sync::Arc;

const INSTANCE_MAGIC: u64 = u64::from_le_bytes(*b"PTFMI2IN");

/// One FMU instance (`fmi2Component` points to a boxed `Instance`). `repr(C)` keeps the
/// magic number at offset 0, where a foreign pointer is checked.
#[repr(C)]
pub struct Instance {
    magic: u64,
    model_type: &'static dyn ModelType,
    resources: Option<PathBuf>,
    info: Arc<ModelInfo>,
    model: Box<dyn Model>,
    values: Values,
    /// Copy of `values` taken before the initialization calls, to restore on failure. Same
    /// shape as `values`, so `copy_from` does not allocate.
    backup: Values,
    state: State,
    clock: Clock,
    /// Inputs were set since the model last computed its outputs.
    dirty: bool,
    log: Logger,
    /// The strings returned by the last `fmi2GetString`, valid until the next one.
    strings: Vec<CString>,
    /// Per value reference, what a get or set checks (see [`Access`]).
    access: Vec<Access>,
}

impl Drop for Instance {
    fn drop(&mut self) {
        self.magic = 0;
    }
}

type Outcome = Result<Status, Error>;

fn panic_message(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The instance behind `c`, or `None` for NULL or a pointer that is not an instance.
///
/// # Safety
/// `c` must be NULL or a live instance. (Another pointer to readable memory is refused by the
/// magic number on a best-effort basis.)
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    let ptr = c as *mut Instance;
    // SAFETY: `ptr` is non-NULL here and, by the contract, readable for an `Instance`, whose
    // first field is the magic number (`repr(C)`); it is read without forming a reference.
    if ptr.is_null() || unsafe { (*ptr).magic } != INSTANCE_MAGIC {
        return None;
    }
    // SAFETY: `ptr` is a live instance (the contract; the magic number matched) that no other
    // call uses, so this is the only reference to it during the call.
    Some(unsafe { &mut *ptr })
}

/// Runs `body` for `inst` (the instance of the call, from [`instance`]; `None` is
/// `fmi2Error`) after the call-state check, inside `catch_unwind`, and turns its outcome into a
/// status (logging errors, naming `func`).
fn guarded(inst: Option<&mut Instance>, func: Func, body: impl FnOnce(&mut Instance) -> Outcome) -> Status {
    let Some(inst) = inst else {
        return Status::Error;
    };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        inst.log.warned = false;
        func.check(inst.state).map_err(|m| Error::new(ErrorKind::CallState, m))?;
        body(&mut *inst).map_err(|e| e.prefixed(func.name()))
    }));
    match outcome {
        Ok(Ok(status)) if status == Status::Ok && inst.log.warned => Status::Warning,
        Ok(Ok(status)) => status,
        Ok(Err(e)) => {
            if e.kind.makes_unusable() {
                inst.state = State::Error;
            }
            inst.log.error(e.status(), &e.message);
            e.status()
        }
        Err(payload) => {
            inst.state = State::Fatal;
            let message = format!("{}: internal error (panic): {}", func.name(), panic_message(&*payload));
            // The logger is C code and cannot panic; guard anyway so nothing unwinds into C.
            let _ = catch_unwind(AssertUnwindSafe(|| inst.log.error(Status::Fatal, &message)));
            Status::Fatal
        }
    }
}

/// The slice behind a C array argument; NULL is an error unless `n` is 0.
///
/// # Safety
/// `ptr` must be NULL or point to `n` initialized, aligned `T`s that are not written while the
/// slice lives (`'a`).
unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL (with {n} elements)"))
    } else {
        // SAFETY: non-NULL (checked above) and valid for reading `n` elements (the contract).
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// The storage behind a C output array, which may be uninitialized (it is only written); NULL
/// is an error unless `n` is 0.
///
/// # Safety
/// `ptr` must be NULL or point to `n` aligned, writable `T`s, not accessed otherwise while the
/// slice lives (`'a`).
unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [MaybeUninit<T>], String> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(format!("{what} is NULL (with {n} elements)"))
    } else {
        // SAFETY: non-NULL (checked above), valid for writing `n` elements and accessed only
        // through this slice (the contract); `MaybeUninit<T>` has `T`'s layout and needs no
        // initialized value.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr.cast::<MaybeUninit<T>>(), n) })
    }
}

/// The storage behind a C output pointer, which may be uninitialized (it is only written); NULL
/// is an error.
///
/// # Safety
/// `ptr` must be NULL or point to an aligned, writable `T`, not accessed otherwise while the
/// reference lives (`'a`).
unsafe fn out_ptr<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut MaybeUninit<T>, String> {
    // SAFETY: `as_mut` maps NULL to `None`; any other `ptr` is valid for writing one `T` (the
    // contract), and `MaybeUninit<T>` has `T`'s layout and needs no initialized value.
    unsafe { ptr.cast::<MaybeUninit<T>>().as_mut() }.ok_or_else(|| format!("{what} is NULL"))
}

/// The importer's `fmi2FMUstate` variable behind `state` (read, then written); NULL is an
/// error.
///
/// # Safety
/// `state` must be NULL or point to a writable `fmi2FMUstate` holding NULL or an FMU state,
/// not accessed otherwise while the reference lives (`'a`).
unsafe fn state_slot<'a>(state: *mut fmi2FMUstate) -> Result<&'a mut fmi2FMUstate, String> {
    // SAFETY: `as_mut` maps NULL to `None`; any other `state` is valid for reading and writing
    // an initialized `fmi2FMUstate` (the contract).
    unsafe { state.as_mut() }.ok_or_else(|| "FMUstate is NULL".to_string())
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The variable with value reference `vr`, checked to be of type `expected`.
fn variable(info: &ModelInfo, vr: u32, expected: VarType) -> Result<&ScalarVariable, String> {
    let v = info.by_vr(vr).ok_or_else(|| {
        format!(
            "unknown value reference {vr} (model {} has value references 0..{})",
            info.model_name,
            info.variables.len().saturating_sub(1)
        )
    })?;
    let actual = v.kind.var_type();
    if actual != expected {
        return Err(format!(
            "value reference {vr} is the {} variable '{}', not {} {} variable",
            type_name(actual),
            v.name,
            if expected == VarType::Integer { "an" } else { "a" },
            type_name(expected)
        ));
    }
    Ok(v)
}

/// Whether `v` may be set in `state` (FMI 2.0 §4.2.4), else the rule that forbids it.
fn check_settable(v: &ScalarVariable, state: State) -> Result<(), String> {
    let input = v.causality == Causality::Input;
    let not_constant = v.variability != Variability::Constant;
    let (ok, rule) = match state {
        State::Instantiated => (
            input || (not_constant && matches!(v.initial, Some(Initial::Exact | Initial::Approx))),
            "before initialization only inputs and variables with initial exact or approx can be set",
        ),
        State::InitializationMode => (
            input || (not_constant && v.initial == Some(Initial::Exact)),
            "in initialization mode only inputs and variables with initial exact can be set",
        ),
        State::StepComplete => (
            input || (v.causality == Causality::Parameter && v.variability == Variability::Tunable),
            "after initialization only inputs and tunable parameters can be set",
        ),
        _ => (false, "no variable can be set in this state"),
    };
    if ok {
        return Ok(());
    }
    let initial = match v.initial {
        Some(i) => format!(", initial {}", crate::xml::initial_name(i)),
        None => String::new(),
    };
    Err(format!(
        "variable '{}' (vr {}, causality {}, variability {}{}) cannot be set in state {}: {}",
        v.name,
        v.value_reference,
        crate::xml::causality_name(v.causality),
        crate::xml::variability_name(v.variability),
        initial,
        state.name(),
        rule
    ))
}

fn bound<T: std::fmt::Display>(b: Option<T>, infinite: &str) -> String {
    b.map_or_else(|| infinite.to_string(), |x| x.to_string())
}

fn check_real(v: &ScalarVariable, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("variable '{}' (vr {}): {} is not a finite number", v.name, v.value_reference, show(x)));
    }
    if let VarKind::Real { min, max, .. } = &v.kind {
        if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) {
            return Err(format!(
                "variable '{}' (vr {}): {} is outside its range [{}, {}]",
                v.name,
                v.value_reference,
                show(x),
                min.map_or("-inf".to_string(), show),
                max.map_or("inf".to_string(), show)
            ));
        }
    }
    Ok(())
}

fn check_integer(v: &ScalarVariable, x: i32) -> Result<(), String> {
    if let VarKind::Integer { min, max, .. } = &v.kind {
        if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) {
            return Err(format!(
                "variable '{}' (vr {}): {x} is outside its range [{}, {}]",
                v.name,
                v.value_reference,
                bound(*min, &i32::MIN.to_string()),
                bound(*max, &i32::MAX.to_string())
            ));
        }
    }
    Ok(())
}

/// What a get or set of one value reference checks, in a few bytes where the variable's
/// description is a few hundred: its type, the states in which it may be set and its range.
/// Computed from the same rules (`variable`, `check_settable`, `check_real`, `check_integer`),
/// so that it accepts exactly what they accept; a value it does not accept goes through them
/// for their message. A master sets and gets some hundred values a step across an SSP.
#[derive(Clone, Copy, Debug)]
struct Access {
    /// None for a value reference that is not its variable's index (refused by `variable`).
    ty: Option<VarType>,
    /// Bit `state as u16` is set where the variable may be set.
    settable: u16,
    /// The range of Real and Integer values (±∞ where the variable has no bound).
    min: f64,
    max: f64,
}

impl Access {
    fn table(info: &ModelInfo) -> Vec<Access> {
        (0..info.variables.len())
            .map(|i| match info.by_vr(i as u32) {
                Some(v) => {
                    let (min, max) = match &v.kind {
                        VarKind::Real { min, max, .. } => (*min, *max),
                        VarKind::Integer { min, max, .. } => (min.map(f64::from), max.map(f64::from)),
                        _ => (None, None),
                    };
                    let settable =
                        State::ALL.iter().filter(|&&s| check_settable(v, s).is_ok()).fold(0, |m, &s| m | 1 << s as u16);
                    let ty = Some(v.kind.var_type());
                    Access { ty, settable, min: min.unwrap_or(f64::NEG_INFINITY), max: max.unwrap_or(f64::INFINITY) }
                }
                None => Access { ty: None, settable: 0, min: f64::NAN, max: f64::NAN },
            })
            .collect()
    }
}

/// A value's range check, as `check_real` and `check_integer` make it (a Boolean has none).
trait InRange: Copy {
    fn in_range(self, a: &Access) -> bool;
}
impl InRange for f64 {
    fn in_range(self, a: &Access) -> bool {
        self.is_finite() && self >= a.min && self <= a.max
    }
}
impl InRange for i32 {
    fn in_range(self, a: &Access) -> bool {
        f64::from(self) >= a.min && f64::from(self) <= a.max
    }
}

impl Instance {
    /// The checks of `vr` if it is a variable of type `ty` (else `variable` says why not).
    fn access_of(&self, vr: u32, ty: VarType) -> Option<&Access> {
        self.access.get(vr as usize).filter(|a| a.ty == Some(ty))
    }

    /// The model's interface.
    pub fn info(&self) -> &Arc<ModelInfo> {
        &self.info
    }
    pub fn state(&self) -> State {
        self.state
    }
    pub fn time(&self) -> f64 {
        self.clock.time
    }
    /// The message of the last error or fatal error ("" if none).
    pub fn last_error(&self) -> &str {
        self.log.last_error()
    }

    /// Recomputes direct-feedthrough outputs if inputs changed since the model last did, and
    /// lets the model write the values of `vr` it computes on demand.
    fn refresh_outputs(&mut self, vr: &[fmi2ValueReference]) {
        if self.state == State::Instantiated {
            return;
        }
        if self.dirty {
            self.model.update_outputs(&mut self.values);
            self.dirty = false;
        }
        self.model.prepare_get(&mut self.values, vr);
    }

    /// Checks every `(vr, value)` pair with `check` before `write` writes any: a call either
    /// sets all its values or none.
    fn set_all<T: Copy>(
        &mut self,
        vr: &[fmi2ValueReference],
        values: &[T],
        ty: VarType,
        check: impl Fn(&ScalarVariable, T) -> Result<(), String>,
        in_range: impl Fn(&Access, T) -> bool,
        write: impl Fn(&mut Values, u32, T),
    ) -> Outcome {
        let state_bit = 1u16 << self.state as u16;
        for (r, x) in vr.iter().zip(values) {
            let accepted = self.access_of(*r, ty).is_some_and(|a| a.settable & state_bit != 0 && in_range(a, *x));
            if !accepted {
                let v = variable(&self.info, *r, ty)?;
                check_settable(v, self.state)?;
                check(v, *x)?;
            }
        }
        for (r, x) in vr.iter().zip(values) {
            write(&mut self.values, *r, *x);
        }
        if !vr.is_empty() {
            self.dirty = true;
        }
        Ok(Status::Ok)
    }

    /// Checks that every value reference is of type `ty`, then reads them with `read`.
    fn get_all<T>(
        &mut self,
        vr: &[fmi2ValueReference],
        out: &mut [MaybeUninit<T>],
        ty: VarType,
        read: impl Fn(&Values, u32) -> T,
    ) -> Outcome {
        for r in vr {
            if self.access_of(*r, ty).is_none() {
                variable(&self.info, *r, ty)?;
            }
        }
        self.refresh_outputs(vr);
        for (r, o) in vr.iter().zip(out.iter_mut()) {
            o.write(read(&self.values, *r));
        }
        Ok(Status::Ok)
    }

    fn snapshot(&self) -> Snapshot {
        Snapshot::new(&self.info, self.model.box_clone(), self.values.clone(), self.clock, self.state, self.dirty)
    }

    fn require_fmu_state(&self) -> Result<(), String> {
        if self.info.capabilities.can_get_and_set_fmu_state {
            Ok(())
        } else {
            Err(format!("model {} does not support FMU states (canGetAndSetFMUstate=\"false\")", self.info.model_name))
        }
    }

    fn require_serialization(&self) -> Result<(), String> {
        self.require_fmu_state()?;
        if self.info.capabilities.can_serialize_fmu_state {
            Ok(())
        } else {
            Err(format!(
                "model {} does not support serializing FMU states (canSerializeFMUstate=\"false\")",
                self.info.model_name
            ))
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Functions without an instance.

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: an instance of the model in `registry` whose GUID is `guid`, or NULL
/// (with a message through `functions->logger` when there is one).
///
/// # Safety
/// `instance_name`, `guid` and `resource_location` must be NULL or NUL-terminated strings;
/// `functions` must be NULL or point to a readable `fmi2CallbackFunctions` whose non-NULL
/// `logger` stays a valid callback until the instance is freed (the struct itself is copied).
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    registry: Registry,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: `functions` is NULL or points to a readable `fmi2CallbackFunctions` (the contract).
    let functions: Option<fmi2CallbackFunctions> = unsafe { functions.as_ref() }.copied();
    // SAFETY: non-NULL (checked) and NUL-terminated (the contract).
    let name: &CStr = if instance_name.is_null() { c"" } else { unsafe { CStr::from_ptr(instance_name) } };
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `guid` and `resource_location` are NULL or NUL-terminated, and the logger in
        // `functions` stays valid until the instance is freed (the contract).
        unsafe {
            create(
                registry,
                instance_name,
                name,
                fmu_type,
                guid,
                resource_location,
                functions.as_ref(),
                logging_on != 0,
            )
        }
    }));
    if !matches!(outcome, Ok(Ok(_))) {
        // Whatever the failed call built and shared is not kept.
        let _ = catch_unwind(AssertUnwindSafe(|| release(registry)));
    }
    match outcome {
        Ok(Ok(inst)) => Box::into_raw(inst) as fmi2Component,
        Ok(Err(message)) => {
            // SAFETY: the logger in `functions`, if any, is a valid callback (the contract).
            unsafe {
                log_without_instance(functions.as_ref(), name, Status::Error, &format!("fmi2Instantiate: {message}"))
            };
            std::ptr::null_mut()
        }
        Err(payload) => {
            let message = format!("fmi2Instantiate: internal error (panic): {}", panic_message(&*payload));
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: the logger in `functions`, if any, is a valid callback (the contract).
                unsafe { log_without_instance(functions.as_ref(), name, Status::Fatal, &message) }
            }));
            std::ptr::null_mut()
        }
    }
}

/// The instance [`instantiate`] returns, or the message of why there is none.
///
/// # Safety
/// `guid` and `resource_location` must be NULL or NUL-terminated strings; the logger in
/// `functions`, if any, must stay a valid callback as long as the instance lives.
#[allow(clippy::too_many_arguments)]
unsafe fn create(
    registry: Registry,
    instance_name: fmi2String,
    name: &CStr,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: Option<&fmi2CallbackFunctions>,
    logging_on: bool,
) -> Result<Box<Instance>, String> {
    if instance_name.is_null() {
        return Err("instanceName is NULL".to_string());
    }
    let shown = name.to_string_lossy();
    match fmu_type {
        fmi2CoSimulation => {}
        fmi2ModelExchange => {
            return Err(format!(
                "instance '{shown}': fmuType fmi2ModelExchange (0) is not supported; this library implements only fmi2CoSimulation (1)"
            ))
        }
        other => {
            return Err(format!(
                "instance '{shown}': invalid fmuType {other}; this library implements only fmi2CoSimulation (1)"
            ))
        }
    }
    if guid.is_null() {
        return Err(format!("instance '{shown}': fmuGUID is NULL"));
    }
    // SAFETY: non-NULL (checked above) and NUL-terminated (the contract).
    let guid = unsafe { CStr::from_ptr(guid) }.to_string_lossy();

    let mut warnings = Vec::new();
    let resources = if resource_location.is_null() {
        None
    } else {
        // SAFETY: non-NULL (checked above) and NUL-terminated (the contract).
        match unsafe { CStr::from_ptr(resource_location) }.to_str() {
            Ok(uri) => match crate::uri::resource_path(uri) {
                Ok(path) => Some(path),
                Err(e) => {
                    warnings.push(format!("fmi2Instantiate: {e}; continuing without resources"));
                    None
                }
            },
            Err(_) => {
                warnings.push(
                    "fmi2Instantiate: the resource location is not UTF-8; continuing without resources".to_string(),
                );
                None
            }
        }
    };

    // A model type whose GUID is known (in static storage, from an earlier instantiation) and
    // differs is skipped without building its interface.
    let mut found = None;
    for model_type in registry.iter().copied() {
        if model_type.known_guid(resources.as_deref()).is_some_and(|g| g != guid) {
            continue;
        }
        if let Ok(info) = model_type.info(resources.as_deref()) {
            if info.guid == guid {
                found = Some((model_type, info));
                break;
            }
        }
    }
    // The interfaces built only to compare GUIDs are not kept (the matched one is in use).
    release(registry);
    let Some((model_type, info)) = found else {
        let mut known = Vec::new();
        let mut unavailable = Vec::new();
        for model_type in registry {
            match model_type.info(resources.as_deref()) {
                Ok(info) => {
                    // A preset and the description in the resources can be the same model.
                    let entry = format!("{} {}", info.model_name, info.guid);
                    if !known.contains(&entry) {
                        known.push(entry);
                    }
                }
                Err(e) => unavailable.push(e),
            }
        }
        release(registry);
        if resources.is_some() && !unavailable.is_empty() {
            // A model type that reads its interface from the FMU's resources could not: for an
            // FMU whose model is described there, that is the cause, so it comes first and
            // alone (not as the end of a list of every model's GUID).
            return Err(format!(
                "instance '{shown}': {}; GUID {guid} does not match any of the {} models compiled into this library either",
                unavailable.join("; "),
                known.len()
            ));
        }
        let mut message = format!(
            "instance '{shown}': GUID {guid} does not match any model in this library (models: {})",
            if known.is_empty() { "none".to_string() } else { known.join(", ") }
        );
        if !unavailable.is_empty() {
            message.push_str(&format!("; not available with these resources: {}", unavailable.join("; ")));
        }
        return Err(message);
    };
    let model = model_type
        .instantiate(&info, resources.as_deref())
        .map_err(|e| format!("instance '{shown}': model {} could not be instantiated: {e}", info.model_name))?;

    let values = Values::from_info(&info);
    // SAFETY: the logger in `functions` stays valid as long as the instance, which owns `log`,
    // lives (the contract).
    let log = unsafe { Logger::new(functions, name.to_owned(), logging_on, &info) };
    for w in &warnings {
        log.debug_warning(w);
    }
    log.trace(|| {
        format!(
            "fmi2Instantiate: instance '{shown}' of model {} (resources: {})",
            info.model_name,
            resources.as_ref().map_or("none".to_string(), |p| p.display().to_string())
        )
    });
    let access = Access::table(&info);
    Ok(Box::new(Instance {
        magic: INSTANCE_MAGIC,
        model_type,
        resources,
        backup: values.clone(),
        values,
        model,
        info,
        state: State::Instantiated,
        clock: Clock::new(0.0, None),
        dirty: false,
        log,
        strings: Vec::new(),
        access,
    }))
}

/// `fmi2FreeInstance`. NULL is ignored.
///
/// # Safety
/// `c` must be NULL or a live instance; it is not live afterwards.
pub unsafe fn free_instance(c: fmi2Component) {
    // SAFETY: `c` is NULL or a live instance (the contract).
    let Some(inst) = (unsafe { instance(c) }) else { return };
    let freed = catch_unwind(AssertUnwindSafe(|| {
        if let Err(message) = Func::FreeInstance.check(inst.state) {
            inst.log.error(Status::Error, &message);
            return false;
        }
        inst.log.trace(|| "fmi2FreeInstance".to_string());
        true
    }));
    if matches!(freed, Ok(true) | Err(_)) {
        let model_type = inst.model_type;
        // Dropping runs model code; a panic there is contained and the memory leaked.
        // SAFETY: `c` is a live instance, which `instantiate` made with `Box::into_raw`; `inst`
        // is not used after this, and the importer does not use `c` again (the contract).
        let _ = catch_unwind(AssertUnwindSafe(|| drop(unsafe { Box::from_raw(c as *mut Instance) })));
        // What the model type shares with its live instances goes with the last one.
        let _ = catch_unwind(AssertUnwindSafe(|| model_type.release()));
    }
}

/// [`ModelType::release`] for every model type of `registry`: drops what no live instance uses.
fn release(registry: Registry) {
    for model_type in registry {
        model_type.release();
    }
}

/// The last error message logged by instance `c` (for tests and diagnostics).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn last_error(c: fmi2Component) -> Option<String> {
    // SAFETY: `c` is NULL or a live instance (the contract).
    unsafe { instance(c) }.map(|i| i.last_error().to_string())
}

/// The call state of instance `c`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn instance_state(c: fmi2Component) -> Option<State> {
    // SAFETY: `c` is NULL or a live instance (the contract).
    unsafe { instance(c) }.map(|i| i.state)
}

// ---------------------------------------------------------------------------------------------
// Common functions with an instance. Safety, for all: `c` must be NULL or a live instance;
// pointer arguments must be NULL or valid as each function's `# Safety` says.

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `c` must be NULL or a live instance; `categories` must be NULL or point to `n_categories`
/// strings, each NULL or NUL-terminated.
pub unsafe fn set_debug_logging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetDebugLogging, |inst| {
        // SAFETY: `categories` is NULL or points to `n_categories` strings (the contract).
        let ptrs = unsafe { slice(categories, n_categories, "categories") }?;
        let mut names = Vec::with_capacity(ptrs.len());
        for (i, p) in ptrs.iter().enumerate() {
            if p.is_null() {
                return Err(format!("categories[{i}] is NULL").into());
            }
            // SAFETY: non-NULL (checked above) and NUL-terminated (the contract).
            names.push(unsafe { CStr::from_ptr(*p) });
        }
        inst.log.set_debug_logging(logging_on != 0, &names)?;
        Ok(Status::Ok)
    })
}

/// `fmi2SetupExperiment`: start time and optional stop time (the tolerance is not used).
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn setup_experiment(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetupExperiment, |inst| {
        if !start_time.is_finite() {
            return Err(format!("startTime {} is not a finite number", show(start_time)).into());
        }
        let stop = if stop_time_defined != 0 {
            if !stop_time.is_finite() || stop_time < start_time {
                return Err(format!(
                    "stopTime {} must be a finite number >= startTime {}",
                    show(stop_time),
                    show(start_time)
                )
                .into());
            }
            Some(stop_time)
        } else {
            None
        };
        inst.clock = Clock::new(start_time, stop);
        inst.log.trace(|| {
            let stop = stop.map_or("no stopTime".to_string(), |t| format!("stopTime {}", show(t)));
            format!("fmi2SetupExperiment: startTime {}, {stop}", show(start_time))
        });
        Ok(Status::Ok)
    })
}

/// `fmi2EnterInitializationMode`: calls `Model::enter_initialization`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn enter_initialization_mode(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::EnterInitializationMode, |inst| {
        inst.backup.copy_from(&inst.values);
        if let Err(e) = inst.model.enter_initialization(&mut inst.values, &mut inst.log) {
            inst.values.copy_from(&inst.backup);
            return Err(e.of_model(format!("model {}: {e}", inst.info.model_name)));
        }
        inst.state = State::InitializationMode;
        inst.log.trace(|| "fmi2EnterInitializationMode".to_string());
        Ok(Status::Ok)
    })
}

/// `fmi2ExitInitializationMode`: calls `Model::exit_initialization`, which computes every
/// output; on failure the values are restored and the instance stays in initialization mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn exit_initialization_mode(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::ExitInitializationMode, |inst| {
        inst.backup.copy_from(&inst.values);
        if let Err(e) = inst.model.exit_initialization(&mut inst.values, &mut inst.log) {
            inst.values.copy_from(&inst.backup);
            return Err(e.of_model(format!("model {}: {e}", inst.info.model_name)));
        }
        inst.state = State::StepComplete;
        inst.dirty = false;
        inst.log.trace(|| "fmi2ExitInitializationMode".to_string());
        Ok(Status::Ok)
    })
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn terminate(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::Terminate, |inst| {
        inst.state = State::Terminated;
        inst.log.trace(|| format!("fmi2Terminate at time {}", show(inst.clock.time)));
        Ok(Status::Ok)
    })
}

/// `fmi2Reset`: back to the state right after `fmi2Instantiate` (new model instance, start
/// values, time 0, no stop time). The debug-logging settings are kept.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn reset(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::Reset, |inst| {
        match inst.model_type.instantiate(&inst.info, inst.resources.as_deref()) {
            Ok(model) => inst.model = model,
            Err(e) => {
                return Err(Error::new(
                    ErrorKind::Unusable,
                    format!(
                        "model {} could not be re-created: {e}; the instance is unusable until a successful fmi2Reset",
                        inst.info.model_name
                    ),
                ));
            }
        }
        inst.values = Values::from_info(&inst.info);
        inst.backup = inst.values.clone();
        inst.clock = Clock::new(0.0, None);
        inst.state = State::Instantiated;
        inst.dirty = false;
        inst.strings.clear();
        inst.log.trace(|| "fmi2Reset".to_string());
        Ok(Status::Ok)
    })
}

/// `fmi2GetReal`.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` must be NULL or point to `nvr` value references,
/// and `value` NULL or to `nvr` writable values not overlapping `vr`.
pub unsafe fn get_real(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetReal, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` writable values apart from `vr` (the contract).
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        inst.get_all(vr, out, VarType::Real, |v, r| v.real(r))
    })
}

/// `fmi2GetInteger`.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` must be NULL or point to `nvr` value references,
/// and `value` NULL or to `nvr` writable values not overlapping `vr`.
pub unsafe fn get_integer(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetInteger, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` writable values apart from `vr` (the contract).
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        inst.get_all(vr, out, VarType::Integer, |v, r| v.integer(r))
    })
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` must be NULL or point to `nvr` value references,
/// and `value` NULL or to `nvr` writable values not overlapping `vr`.
pub unsafe fn get_boolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetBoolean, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` writable values apart from `vr` (the contract).
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        inst.get_all(vr, out, VarType::Boolean, |v, r| if v.boolean(r) { fmi2True } else { fmi2False })
    })
}

/// `fmi2GetString`. The returned pointers stay valid until the next `fmi2GetString` (or
/// `fmi2Reset`/`fmi2FreeInstance`) on the instance.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` must be NULL or point to `nvr` value references,
/// and `value` NULL or to `nvr` writable string pointers not overlapping `vr`.
pub unsafe fn get_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetString, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` writable values apart from `vr` (the contract).
        let out = unsafe { slice_mut(value, nvr, "value") }?;
        for r in vr {
            variable(&inst.info, *r, VarType::String)?;
        }
        inst.refresh_outputs(vr);
        inst.strings.clear();
        for r in vr {
            inst.strings.push(c_string(inst.values.string(*r)));
        }
        for (o, s) in out.iter_mut().zip(&inst.strings) {
            o.write(s.as_ptr());
        }
        Ok(Status::Ok)
    })
}

/// `fmi2SetReal`: refuses NaN/Inf and values outside `[min, max]`; atomic.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` must be NULL or point to `nvr` value
/// references and values.
pub unsafe fn set_real(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetReal, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` values (the contract).
        let values = unsafe { slice(value, nvr, "value") }?;
        inst.set_all(vr, values, VarType::Real, check_real, |a, x| x.in_range(a), |v, r, x| v.set_real(r, x))
    })
}

/// `fmi2SetInteger`: refuses values outside `[min, max]`; atomic.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` must be NULL or point to `nvr` value
/// references and values.
pub unsafe fn set_integer(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetInteger, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` values (the contract).
        let values = unsafe { slice(value, nvr, "value") }?;
        inst.set_all(vr, values, VarType::Integer, check_integer, |a, x| x.in_range(a), |v, r, x| v.set_integer(r, x))
    })
}

/// `fmi2SetBoolean`: any non-zero value is true; atomic.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` must be NULL or point to `nvr` value
/// references and values.
pub unsafe fn set_boolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetBoolean, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` values (the contract).
        let values = unsafe { slice(value, nvr, "value") }?;
        inst.set_all(vr, values, VarType::Boolean, |_, _| Ok(()), |_, _| true, |v, r, x| v.set_boolean(r, x != 0))
    })
}

/// `fmi2SetString`: refuses NULL and non-UTF-8 strings; copies the text; atomic.
///
/// # Safety
/// `c` must be NULL or a live instance; `vr` and `value` must be NULL or point to `nvr` value
/// references and strings, each string NULL or NUL-terminated.
pub unsafe fn set_string(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetString, |inst| {
        // SAFETY: `vr` is NULL or points to `nvr` value references (the contract).
        let vr = unsafe { slice(vr, nvr, "vr") }?;
        // SAFETY: `value` is NULL or points to `nvr` values (the contract).
        let values = unsafe { slice(value, nvr, "value") }?;
        let check = |v: &ScalarVariable, p: fmi2String| {
            if p.is_null() {
                return Err(format!("variable '{}' (vr {}): the string is NULL", v.name, v.value_reference));
            }
            // SAFETY: non-NULL (checked above) and NUL-terminated (the contract).
            match unsafe { CStr::from_ptr(p) }.to_str() {
                Ok(_) => Ok(()),
                Err(_) => Err(format!("variable '{}' (vr {}): the string is not UTF-8", v.name, v.value_reference)),
            }
        };
        let write = |v: &mut Values, r: u32, p: fmi2String| {
            // SAFETY: `set_all` writes only after `check` accepted every value, so `p` is
            // non-NULL (and UTF-8); NUL-terminated (the contract).
            if let Ok(s) = unsafe { CStr::from_ptr(p) }.to_str() {
                v.set_string(r, s)
            }
        };
        // Strings always take the full check (NULL and UTF-8).
        inst.set_all(vr, values, VarType::String, check, |_, _| false, write)
    })
}

// ---------------------------------------------------------------------------------------------
// FMU state.

/// `fmi2GetFMUstate`: a new snapshot, or the snapshot `*state` overwritten when it is not NULL.
///
/// # Safety
/// `c` must be NULL or a live instance; `state` must be NULL or point to a writable
/// `fmi2FMUstate` that is NULL or a live FMU state of this library.
pub unsafe fn get_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetFMUstate, |inst| {
        inst.require_fmu_state()?;
        // SAFETY: `state` is NULL or points to a writable `fmi2FMUstate` holding NULL or an FMU
        // state (the contract).
        let out = unsafe { state_slot(state) }?;
        let snapshot = inst.snapshot();
        if out.is_null() {
            *out = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
        } else {
            // SAFETY: a non-NULL `*state` is a live FMU state of this library (the contract).
            *unsafe { Snapshot::from_ptr(*out) }? = snapshot;
        }
        Ok(Status::Ok)
    })
}

/// `fmi2SetFMUstate`: restores a snapshot of an instance of the same model.
///
/// # Safety
/// `c` must be NULL or a live instance; `state` must be NULL or a live FMU state of this
/// library.
pub unsafe fn set_fmu_state(c: fmi2Component, state: fmi2FMUstate) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetFMUstate, |inst| {
        inst.require_fmu_state()?;
        // SAFETY: `state` is NULL or a live FMU state of this library (the contract).
        let snapshot = unsafe { Snapshot::from_ptr(state) }?;
        snapshot.check_model(&inst.info)?;
        inst.model = snapshot.model.box_clone();
        inst.values.copy_from(&snapshot.values);
        inst.clock = snapshot.clock;
        inst.state = snapshot.state;
        inst.dirty = snapshot.dirty;
        Ok(Status::Ok)
    })
}

/// `fmi2FreeFMUstate`: frees `*state` and sets it to NULL (a NULL `*state` is ignored).
///
/// # Safety
/// `c` must be NULL or a live instance; `state` must be NULL or point to a writable
/// `fmi2FMUstate` that is NULL or a live FMU state of this library, which is not live
/// afterwards.
pub unsafe fn free_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::FreeFMUstate, |inst| {
        inst.require_fmu_state()?;
        // SAFETY: `state` is NULL or points to a writable `fmi2FMUstate` holding NULL or an FMU
        // state (the contract).
        let slot = unsafe { state_slot(state) }?;
        if slot.is_null() {
            return Ok(Status::Ok);
        }
        // SAFETY: a non-NULL `*state` is a live FMU state of this library (the contract).
        let snapshot: *mut Snapshot = unsafe { Snapshot::from_ptr(*slot) }?;
        // SAFETY: a live FMU state is a `Box<Snapshot>` that `get_fmu_state` or
        // `deserialize_fmu_state` leaked with `Box::into_raw`; it is freed once: the slot is set
        // to NULL below and the importer does not use the state again (the contract).
        drop(unsafe { Box::from_raw(snapshot) });
        *slot = std::ptr::null_mut();
        Ok(Status::Ok)
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` must be NULL or a live instance; `state` must be NULL or a live FMU state of this
/// library; `size` NULL or writable.
pub unsafe fn serialized_fmu_state_size(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SerializedFMUstateSize, |inst| {
        inst.require_serialization()?;
        // SAFETY: `size` is NULL or writable (the contract).
        let out = unsafe { out_ptr(size, "size") }?;
        // SAFETY: `state` is NULL or a live FMU state of this library (the contract).
        let snapshot = unsafe { Snapshot::from_ptr(state) }?;
        snapshot.check_model(&inst.info)?;
        out.write(snapshot.to_bytes()?.len());
        Ok(Status::Ok)
    })
}

/// `fmi2SerializeFMUstate`: writes the bytes into `bytes[..size]`; `size` must be at least
/// the size reported by `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `c` must be NULL or a live instance; `state` must be NULL or a live FMU state of this
/// library; `bytes` NULL or writable for `size` bytes.
pub unsafe fn serialize_fmu_state(c: fmi2Component, state: fmi2FMUstate, bytes: *mut fmi2Byte, size: usize) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SerializeFMUstate, |inst| {
        inst.require_serialization()?;
        // SAFETY: `state` is NULL or a live FMU state of this library (the contract).
        let snapshot = unsafe { Snapshot::from_ptr(state) }?;
        snapshot.check_model(&inst.info)?;
        let data = snapshot.to_bytes()?;
        if size < data.len() {
            return Err(format!("the buffer has {size} bytes; the FMU state needs {}", data.len()).into());
        }
        // SAFETY: `bytes` is NULL or writable for `size` >= `data.len()` bytes (checked above; the
        // contract); `fmi2Byte` is `u8`'s size and alignment.
        let out = unsafe { slice_mut(bytes as *mut u8, data.len(), "serializedState") }?;
        for (o, b) in out.iter_mut().zip(&data) {
            o.write(*b);
        }
        Ok(Status::Ok)
    })
}

/// `fmi2DeSerializeFMUstate`: a snapshot from bytes (into `*state` when it is not NULL).
/// Truncated or corrupted bytes, another format version and another model's state are
/// refused.
///
/// # Safety
/// `c` must be NULL or a live instance; `bytes` must be NULL or readable for `size` bytes;
/// `state` NULL or pointing to a writable `fmi2FMUstate` that is NULL or a live FMU state of
/// this library.
pub unsafe fn deserialize_fmu_state(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::DeSerializeFMUstate, |inst| {
        inst.require_serialization()?;
        // SAFETY: `state` is NULL or points to a writable `fmi2FMUstate` holding NULL or an FMU
        // state (the contract).
        let out = unsafe { state_slot(state) }?;
        // SAFETY: `bytes` is NULL or readable for `size` bytes (the contract); `fmi2Byte` is `u8`'s
        // size and alignment.
        let data = unsafe { slice(bytes as *const u8, size, "serializedState") }?;
        let snapshot = Snapshot::from_bytes(data, &inst.info, inst.model.box_clone())?;
        if out.is_null() {
            *out = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
        } else {
            // SAFETY: a non-NULL `*state` is a live FMU state of this library (the contract).
            *unsafe { Snapshot::from_ptr(*out) }? = snapshot;
        }
        Ok(Status::Ok)
    })
}

/// `fmi2GetDirectionalDerivative`: not provided.
///
/// # Safety
/// `c` must be NULL or a live instance; the other arguments are not read.
pub unsafe fn get_directional_derivative(
    c: fmi2Component,
    _v_unknown: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetDirectionalDerivative, |_| {
        Err(Error::unsupported(
            "directional derivatives are not provided by this runtime (providesDirectionalDerivative=\"false\")",
        ))
    })
}

// ---------------------------------------------------------------------------------------------
// Co-simulation functions.

/// `fmi2SetRealInputDerivatives`: inputs are not interpolated.
///
/// # Safety
/// `c` must be NULL or a live instance; the other arguments are not read.
pub unsafe fn set_real_input_derivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::SetRealInputDerivatives, |_| {
        Err(Error::unsupported("input derivatives are not supported by this runtime (canInterpolateInputs=\"false\")"))
    })
}

/// `fmi2GetRealOutputDerivatives`: output derivatives are not provided.
///
/// # Safety
/// `c` must be NULL or a live instance; the other arguments are not read.
pub unsafe fn get_real_output_derivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetRealOutputDerivatives, |_| {
        Err(Error::unsupported("output derivatives are not provided by this runtime (maxOutputDerivativeOrder=\"0\")"))
    })
}

/// `fmi2DoStep`: advances from the end of the last step by `h`. Does not allocate unless it
/// fails or call tracing is on.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn do_step(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::DoStep, |inst| {
        let h = communication_step_size;
        let planned = inst.clock.plan(current_communication_point, h)?;
        inst.log.trace(|| format!("fmi2DoStep: from {} by {}", show(planned.start), show(h)));
        // No copy of the values: a model's do_step writes them only once it has succeeded
        // (the `Model::do_step` contract), which keeps a step free of per-variable copies.
        if let Err(e) = inst.model.do_step(&mut inst.values, planned.start, h, &mut inst.log) {
            let start = show(planned.start);
            return Err(e.of_model(format!(
                "model {} failed in the step from {start} by {}: {e}; the instance stays at time {start}",
                inst.info.model_name,
                show(h)
            )));
        }
        inst.clock.commit(planned, h);
        inst.dirty = false;
        Ok(Status::Ok)
    })
}

/// `fmi2CancelStep`: never allowed, since `fmi2DoStep` is synchronous.
///
/// # Safety
/// `c` must be NULL or a live instance.
pub unsafe fn cancel_step(c: fmi2Component) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::CancelStep, |_| {
        Err(Error::unsupported("fmi2DoStep is synchronous: there is no step to cancel"))
    })
}

/// The error for a status query whose kind the called function does not provide.
fn no_status(kind: fmi2StatusKind) -> String {
    match kind {
        fmi2DoStepStatus | fmi2PendingStatus => format!(
            "{}: fmi2DoStep is synchronous and never returns fmi2Pending, so there is no step status to query",
            if kind == fmi2DoStepStatus { "fmi2DoStepStatus" } else { "fmi2PendingStatus" }
        ),
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime is a Real status; use fmi2GetRealStatus".to_string(),
        fmi2Terminated => "fmi2Terminated is a Boolean status; use fmi2GetBooleanStatus".to_string(),
        other => format!("invalid fmi2StatusKind {other}"),
    }
}

/// `fmi2GetStatus`: no kind applies (`fmi2DoStepStatus` is only defined after `fmi2Pending`).
///
/// # Safety
/// `c` must be NULL or a live instance; `value` must be NULL or writable.
pub unsafe fn get_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Status) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetStatus, |_| {
        // SAFETY: `value` is NULL or writable (the contract).
        unsafe { out_ptr(value, "value") }?;
        Err(no_status(kind).into())
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the end of the last successful step.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` must be NULL or writable.
pub unsafe fn get_real_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetRealStatus, |inst| {
        // SAFETY: `value` is NULL or writable (the contract).
        let out = unsafe { out_ptr(value, "value") }?;
        if kind != fmi2LastSuccessfulTime {
            return Err(no_status(kind).into());
        }
        out.write(inst.clock.time);
        Ok(Status::Ok)
    })
}

/// `fmi2GetIntegerStatus`: FMI 2.0 defines no Integer status.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` must be NULL or writable.
pub unsafe fn get_integer_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Integer) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetIntegerStatus, |_| {
        // SAFETY: `value` is NULL or writable (the contract).
        unsafe { out_ptr(value, "value") }?;
        Err(no_status(kind).into())
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the slave never asks to end
/// the simulation).
///
/// # Safety
/// `c` must be NULL or a live instance; `value` must be NULL or writable.
pub unsafe fn get_boolean_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetBooleanStatus, |_| {
        // SAFETY: `value` is NULL or writable (the contract).
        let out = unsafe { out_ptr(value, "value") }?;
        if kind != fmi2Terminated {
            return Err(no_status(kind).into());
        }
        out.write(fmi2False);
        Ok(Status::Ok)
    })
}

/// `fmi2GetStringStatus`: `fmi2PendingStatus` is only defined while a step is pending, which
/// never happens.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` must be NULL or writable.
pub unsafe fn get_string_status(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2String) -> Status {
    // SAFETY: `c` is NULL or a live instance (the contract).
    guarded(unsafe { instance(c) }, Func::GetStringStatus, |_| {
        // SAFETY: `value` is NULL or writable (the contract).
        unsafe { out_ptr(value, "value") }?;
        Err(no_status(kind).into())
    })
}

#[cfg(test)]
mod access_tests {
    use super::*;
    use crate::meta::ModelBuilder;

    /// The access table accepts exactly what `variable`, `check_settable` and the range checks
    /// accept, for every kind of variable, state and value.
    #[test]
    fn the_access_table_accepts_what_the_rules_accept() {
        let mut b = ModelBuilder::new("m", "access");
        b.real("time", "t").independent();
        b.real("p", "fixed parameter").parameter().start(1.0).range(0.0, 2.0);
        b.real("q", "tunable parameter").parameter().tunable().start(1.0).min(0.5);
        b.real("u", "input").input().start(0.0).max(3.0);
        b.real("y", "output").output();
        b.real("x", "local").local();
        b.integer("n", "integer input").input().start(1.0).range(-1.0, 7.0);
        b.integer("k", "integer parameter").parameter().start(2.0);
        b.boolean("on", "Boolean input").input().start_bool(false);
        b.string("s", "string parameter").parameter().start_str("a");
        let info = b.build().unwrap();
        let table = Access::table(&info);
        let reals = [0.0, 0.5, 0.4999, 2.0, 2.0001, 3.0, 3.1, -1e300, f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
        let integers = [-2, -1, 0, 7, 8, i32::MIN, i32::MAX];
        for vr in 0..info.variables.len() as u32 + 2 {
            for state in State::ALL {
                for ty in [VarType::Real, VarType::Integer, VarType::Boolean, VarType::String] {
                    let found = variable(&info, vr, ty);
                    let a = table.get(vr as usize).filter(|a| a.ty == Some(ty));
                    assert_eq!(a.is_some(), found.is_ok(), "vr {vr} as {ty:?}");
                    let Ok(v) = found else { continue };
                    let a = a.unwrap();
                    assert_eq!(
                        a.settable & (1 << state as u16) != 0,
                        check_settable(v, state).is_ok(),
                        "{} in {state:?}",
                        v.name
                    );
                    match ty {
                        VarType::Real => {
                            for x in reals {
                                assert_eq!(x.in_range(a), check_real(v, x).is_ok(), "{} = {x}", v.name);
                            }
                        }
                        VarType::Integer => {
                            for x in integers {
                                assert_eq!(x.in_range(a), check_integer(v, x).is_ok(), "{} = {x}", v.name);
                            }
                        }
                        _ => {}
                    }
                }
            }
        }
    }
}
