//! What a model implements to be served by the runtime, and how the runtime finds it.
//!
//! The runtime owns the variable values (`Values`, indexed by value reference), checks every
//! `fmi2Set*` against the interface (type, causality, variability, call state, finiteness,
//! min/max) and calls the model only at initialization, at each `fmi2DoStep` and when an
//! output with direct feedthrough is read after an input changed.

use crate::error::Error;
use crate::meta::ModelInfo;
use std::path::Path;
use std::sync::{Arc, Mutex, MutexGuard, OnceLock};

/// One variable's current value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// All variable values of an instance, indexed by value reference.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    slots: Vec<Value>,
}

impl Values {
    /// Values initialised to the start values of `info` (zero / false / "" where none is given).
    pub fn from_info(info: &ModelInfo) -> Values {
        use crate::meta::VarKind;
        let slots = info
            .variables
            .iter()
            .map(|v| match &v.kind {
                VarKind::Real { start, .. } => Value::Real(start.unwrap_or(0.0)),
                VarKind::Integer { start, .. } => Value::Integer(start.unwrap_or(0)),
                VarKind::Boolean { start } => Value::Boolean(start.unwrap_or(false)),
                VarKind::String { start } => Value::String(start.clone().unwrap_or_default()),
            })
            .collect();
        Values { slots }
    }

    pub fn len(&self) -> usize {
        self.slots.len()
    }
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }
    pub fn slot(&self, vr: u32) -> Option<&Value> {
        self.slots.get(vr as usize)
    }
    pub fn slot_mut(&mut self, vr: u32) -> Option<&mut Value> {
        self.slots.get_mut(vr as usize)
    }

    /// The number at `vr`, a Real or an Integer (a count parameter); NaN for another type.
    #[inline]
    pub fn number(&self, vr: u32) -> f64 {
        match self.slots.get(vr as usize) {
            Some(Value::Real(x)) => *x,
            Some(Value::Integer(i)) => *i as f64,
            _ => f64::NAN,
        }
    }

    /// The Real at `vr`; 0.0 if `vr` is not a Real (the interface tests rule that out).
    #[inline]
    pub fn real(&self, vr: u32) -> f64 {
        match self.slots.get(vr as usize) {
            Some(Value::Real(x)) => *x,
            _ => 0.0,
        }
    }
    #[inline]
    pub fn set_real(&mut self, vr: u32, x: f64) {
        if let Some(Value::Real(slot)) = self.slots.get_mut(vr as usize) {
            *slot = x;
        }
    }
    #[inline]
    pub fn integer(&self, vr: u32) -> i32 {
        match self.slots.get(vr as usize) {
            Some(Value::Integer(x)) => *x,
            _ => 0,
        }
    }
    #[inline]
    pub fn set_integer(&mut self, vr: u32, x: i32) {
        if let Some(Value::Integer(slot)) = self.slots.get_mut(vr as usize) {
            *slot = x;
        }
    }
    #[inline]
    pub fn boolean(&self, vr: u32) -> bool {
        matches!(self.slots.get(vr as usize), Some(Value::Boolean(true)))
    }
    #[inline]
    pub fn set_boolean(&mut self, vr: u32, x: bool) {
        if let Some(Value::Boolean(slot)) = self.slots.get_mut(vr as usize) {
            *slot = x;
        }
    }
    pub fn string(&self, vr: u32) -> &str {
        match self.slots.get(vr as usize) {
            Some(Value::String(s)) => s,
            _ => "",
        }
    }
    /// Makes `self` equal to `other`, reusing `self`'s storage. When both hold the same
    /// variables (as the runtime's rollback copy does) Real, Integer and Boolean slots are
    /// copied without allocating and String slots reuse their capacity.
    pub fn copy_from(&mut self, other: &Values) {
        if self.slots.len() != other.slots.len() {
            self.slots.clone_from(&other.slots);
            return;
        }
        for (dst, src) in self.slots.iter_mut().zip(&other.slots) {
            match (dst, src) {
                (Value::Real(d), Value::Real(s)) => *d = *s,
                (Value::Integer(d), Value::Integer(s)) => *d = *s,
                (Value::Boolean(d), Value::Boolean(s)) => *d = *s,
                (Value::String(d), Value::String(s)) => {
                    d.clear();
                    d.push_str(s);
                }
                (d, s) => *d = s.clone(),
            }
        }
    }

    pub fn set_string(&mut self, vr: u32, s: &str) {
        if let Some(Value::String(slot)) = self.slots.get_mut(vr as usize) {
            slot.clear();
            slot.push_str(s);
        }
    }
}

/// Where a model may report a non-fatal message (a warning) during a call.
pub trait Log {
    fn warning(&mut self, message: &str);
    /// A model event (category `logEvents`).
    fn info(&mut self, message: &str);
    /// Whether [`Log::info`] messages reach the importer: a model formats an event only then.
    fn events_enabled(&self) -> bool {
        true
    }
}

/// A running model. An error says what failed — the caller's bad argument (a parameter value
/// the model refuses: [`crate::ErrorKind::Argument`]) or the model itself (a failed step:
/// [`crate::ErrorKind::Model`]) — with the message for the importer's logger; the runtime turns it into
/// `fmi2Error` and keeps the instance at its last good state (each method says what it must
/// leave unchanged on `Err`). A message alone (`?` on a `String`) is a bad argument.
pub trait Model: Send {
    /// `fmi2EnterInitializationMode`: parameters (and inputs) are set; outputs may be read.
    fn enter_initialization(&mut self, _values: &mut Values, _log: &mut dyn Log) -> Result<(), Error> {
        Ok(())
    }
    /// `fmi2ExitInitializationMode`: check parameters that depend on each other, build the
    /// internal state and compute every output.
    fn exit_initialization(&mut self, values: &mut Values, log: &mut dyn Log) -> Result<(), Error>;
    /// Advance from `time` by `step` (> 0). Must not allocate. On `Err` the model's own state
    /// and `values` must be as before the call: compute into locals, commit at the end, and
    /// write outputs into `values` only once the step has succeeded (the runtime keeps no copy
    /// of either, so that a step costs no per-variable copying).
    fn do_step(&mut self, values: &mut Values, time: f64, step: f64, log: &mut dyn Log) -> Result<(), Error>;
    /// Recompute outputs with direct feedthrough after inputs changed (called before a get).
    fn update_outputs(&mut self, _values: &mut Values) {}
    /// Called before `fmi2Get*` reads the values of `vrs` (already checked, after
    /// `update_outputs`), outside the instantiated state: a model that computes its outputs
    /// only when they are read writes those of `vrs` here. Must not allocate.
    fn prepare_get(&mut self, _values: &mut Values, _vrs: &[u32]) {}
    /// A copy of the whole model state (FMU state and rollback).
    fn box_clone(&self) -> Box<dyn Model>;
    /// The model state as bytes (FMU state serialization), without the runtime's header.
    fn serialize(&self, _out: &mut Vec<u8>) -> Result<(), Error> {
        Err(Error::unsupported("this model cannot serialize its state"))
    }
    /// Restore the model state from bytes written by `serialize`. `values` are the values of
    /// the same FMU state, already restored (parameters included), so a model may rebuild its
    /// internal objects from them as `exit_initialization` does and then overwrite the dynamic
    /// state from `bytes`. On `Err` the runtime discards `self`.
    fn deserialize(&mut self, _values: &Values, _bytes: &[u8]) -> Result<(), Error> {
        Err(Error::unsupported("this model cannot deserialize a state"))
    }
}

/// A kind of model that an instance can be created from. A static model has one fixed
/// interface; a described model (an assembly) reads its interface from the FMU's resources.
pub trait ModelType: Sync {
    /// The interface for an FMU whose resources are in `resources` (static models ignore it).
    fn info(&self, resources: Option<&Path>) -> Result<Arc<ModelInfo>, String>;
    /// A new model instance for `info` (as returned by `info`).
    fn instantiate(&self, info: &Arc<ModelInfo>, resources: Option<&Path>) -> Result<Box<dyn Model>, String>;
    /// The GUID of the interface for `resources` if the model type knows it without building
    /// the interface (see [`GuidCell`]); `fmi2Instantiate` then skips a model type whose GUID
    /// differs. `None` (the default): the interface is built to compare GUIDs.
    fn known_guid(&self, _resources: Option<&Path>) -> Option<&str> {
        None
    }
    /// Drops what the model type keeps for its live instances (see [`Shared`]) if nothing uses
    /// it any more. The runtime calls it after freeing an instance and after `fmi2Instantiate`
    /// looked at the model type, so that a library without live instances holds no heap
    /// memory in statics and unloading it (dlclose) leaks nothing.
    fn release(&self) {}
}

/// The models a shared library serves.
pub type Registry = &'static [&'static dyn ModelType];

/// Makes a model instance for an interface (as `ModelType::instantiate`).
type MakeModel = fn(&Arc<ModelInfo>) -> Result<Box<dyn Model>, String>;

/// A value for a `static`, shared by whoever uses it (the live instances of a model type)
/// and dropped when nobody does: built on first use by [`Shared::get_or_try_init`], dropped
/// by [`Shared::release_if`]. It holds no heap memory while nobody uses the value, so that
/// unloading the library (dlclose) leaks nothing: a `OnceLock` in a static would keep its
/// value, on the heap, until the process ends.
pub struct Shared<T> {
    slot: Mutex<Option<T>>,
}

impl<T: Clone> Shared<T> {
    pub const fn new() -> Self {
        Shared { slot: Mutex::new(None) }
    }

    fn lock(&self) -> MutexGuard<'_, Option<T>> {
        // A panic while building leaves the slot empty: nothing to recover.
        self.slot.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    /// The shared value, built by `build` if there is none (an error is not kept). Concurrent
    /// callers wait for one build.
    pub fn get_or_try_init<E>(&self, build: impl FnOnce() -> Result<T, E>) -> Result<T, E> {
        let mut slot = self.lock();
        if let Some(value) = &*slot {
            return Ok(value.clone());
        }
        let value = build()?;
        *slot = Some(value.clone());
        Ok(value)
    }

    /// Drops the value if `unused` says nobody else holds it (typically
    /// `Arc::strong_count(..) == 1`: a new holder can only clone it from here, under the lock).
    pub fn release_if(&self, unused: impl FnOnce(&T) -> bool) {
        let dropped = {
            let mut slot = self.lock();
            if slot.as_ref().is_some_and(unused) {
                slot.take()
            } else {
                None
            }
        };
        drop(dropped);
    }
}

impl<T: Clone> Default for Shared<T> {
    fn default() -> Self {
        Shared::new()
    }
}

/// The longest GUID a [`GuidCell`] holds (`{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}` has 38 bytes).
const GUID_CAPACITY: usize = 64;

/// A model type's GUID in fixed-size static storage (no heap), set once the interface has
/// been built: `fmi2Instantiate` compares GUIDs without building every model's interface.
pub struct GuidCell {
    guid: OnceLock<(u8, [u8; GUID_CAPACITY])>,
}

impl GuidCell {
    pub const fn new() -> Self {
        GuidCell { guid: OnceLock::new() }
    }
    /// The GUID, once set.
    pub fn get(&self) -> Option<&str> {
        let (len, bytes) = self.guid.get()?;
        std::str::from_utf8(&bytes[..*len as usize]).ok()
    }
    /// Keeps `guid` (a GUID too long to keep is not kept; the first one set stays).
    pub fn set(&self, guid: &str) {
        if guid.len() <= GUID_CAPACITY {
            let mut bytes = [0u8; GUID_CAPACITY];
            bytes[..guid.len()].copy_from_slice(guid.as_bytes());
            let _ = self.guid.set((guid.len() as u8, bytes));
        }
    }
}

impl Default for GuidCell {
    fn default() -> Self {
        GuidCell::new()
    }
}

/// A model type with a fixed interface, built on first use and shared by the live instances
/// (built again after the last one was freed); its GUID is kept in static storage.
pub struct StaticModel {
    build: fn() -> Result<ModelInfo, String>,
    make: MakeModel,
    info: Shared<Arc<ModelInfo>>,
    guid: GuidCell,
}

impl StaticModel {
    pub const fn new(build: fn() -> Result<ModelInfo, String>, make: MakeModel) -> Self {
        StaticModel { build, make, info: Shared::new(), guid: GuidCell::new() }
    }
}

impl ModelType for StaticModel {
    fn info(&self, _resources: Option<&Path>) -> Result<Arc<ModelInfo>, String> {
        self.info.get_or_try_init(|| {
            let info = (self.build)()?;
            self.guid.set(&info.guid);
            Ok(Arc::new(info))
        })
    }
    fn instantiate(&self, info: &Arc<ModelInfo>, _resources: Option<&Path>) -> Result<Box<dyn Model>, String> {
        (self.make)(info)
    }
    fn known_guid(&self, _resources: Option<&Path>) -> Option<&str> {
        self.guid.get()
    }
    fn release(&self) {
        self.info.release_if(|info| Arc::strong_count(info) == 1);
    }
}
