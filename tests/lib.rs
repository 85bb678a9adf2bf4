//! Helpers for loading libfmus.so through its C ABI, as an FMI importer does.
//!
//! - [`api`] builds the library once per test process (`cargo build --release -p fmus`,
//!   unless `FMUS_LIB` names a library to load instead), loads it with libloading and looks
//!   up every FMI 2.0 common and co-simulation function with the header's signature.
//! - [`model`] reads a model's interface (GUID, value references) from `fmus::REGISTRY`, the
//!   same registry the library serves.
//! - [`Instance`] is a minimal importer: one FMU instance with a recording logger, freed on
//!   drop.
//!
//! The recording logger ([`logger`], [`callbacks`], [`take_messages`], [`last_error`]) is
//! `test_support::logger`'s, re-exported here; its documentation explains how a non-variadic
//! Rust function serves as FMI's variadic logger callback.
#![allow(clippy::disallowed_methods, reason = "test signals may use the platform's libm")]

use fmi2::ffi::*;
use fmi2::ModelInfo;
use std::ffi::{c_char, c_void, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, OnceLock};

/// The workspace root (this crate lives in `<root>/tests`).
pub fn workspace_root() -> PathBuf {
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.parent().map(PathBuf::from).unwrap_or(here)
}

/// Where cargo puts release artifacts: `$CARGO_TARGET_DIR/release` or `<root>/target/release`.
pub fn release_dir() -> PathBuf {
    let target = match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) => {
            let dir = PathBuf::from(dir);
            if dir.is_absolute() {
                dir
            } else {
                workspace_root().join(dir)
            }
        }
        None => workspace_root().join("target"),
    };
    target.join("release")
}

/// Builds the release library (once) and returns its path, or `FMUS_LIB` if set.
fn library_path() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("FMUS_LIB") {
        return Ok(PathBuf::from(p));
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| option_env!("CARGO").unwrap_or("cargo").to_string());
    let status = Command::new(&cargo)
        .args(["build", "--release", "-p", "fmus"])
        .current_dir(workspace_root())
        .status()
        .map_err(|e| format!("cannot run {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("`cargo build --release -p fmus` failed: {status}"));
    }
    Ok(release_dir().join(format!("{}fmus{}", std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX)))
}

/// Every FMI 2.0 common and co-simulation function of the loaded library.
#[allow(non_snake_case)]
pub struct Api {
    pub library: libloading::Library,
    pub path: PathBuf,
    pub fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    pub fmi2GetVersion: fmi2GetVersionTYPE,
    pub fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    pub fmi2Instantiate: fmi2InstantiateTYPE,
    pub fmi2FreeInstance: fmi2FreeInstanceTYPE,
    pub fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    pub fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    pub fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    pub fmi2Terminate: fmi2TerminateTYPE,
    pub fmi2Reset: fmi2ResetTYPE,
    pub fmi2GetReal: fmi2GetRealTYPE,
    pub fmi2GetInteger: fmi2GetIntegerTYPE,
    pub fmi2GetBoolean: fmi2GetBooleanTYPE,
    pub fmi2GetString: fmi2GetStringTYPE,
    pub fmi2SetReal: fmi2SetRealTYPE,
    pub fmi2SetInteger: fmi2SetIntegerTYPE,
    pub fmi2SetBoolean: fmi2SetBooleanTYPE,
    pub fmi2SetString: fmi2SetStringTYPE,
    pub fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    pub fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    pub fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    pub fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    pub fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    pub fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    pub fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    pub fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    pub fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    pub fmi2DoStep: fmi2DoStepTYPE,
    pub fmi2CancelStep: fmi2CancelStepTYPE,
    pub fmi2GetStatus: fmi2GetStatusTYPE,
    pub fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    pub fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    pub fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    pub fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

impl Api {
    /// The raw address of `name` in the library (dlsym), if exported.
    pub fn symbol(&self, name: &str) -> Option<*const c_void> {
        // SAFETY: the symbol is only read as an address.
        unsafe { self.library.get::<*const c_void>(name) }.ok().map(|s| *s)
    }
}

/// The function `name` of `library`, typed by the caller (the field it is assigned to).
fn sym<T: Copy>(library: &libloading::Library, path: &std::path::Path, name: &str) -> Result<T, String> {
    // SAFETY: every caller assigns the symbol to a field of the header's function type.
    let symbol = unsafe { library.get::<T>(name) }.map_err(|e| {
        format!(
            "{} does not export {name}: {e} (does crates/fmus invoke fmi2::export_fmi2!(REGISTRY)?)",
            path.display()
        )
    })?;
    Ok(*symbol)
}

/// The library the tests load: built once per test process (or `FMUS_LIB`); panics with the
/// reason if it cannot be built.
pub fn library_file() -> &'static Path {
    static PATH: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    match PATH.get_or_init(library_path) {
        Ok(path) => path,
        Err(e) => panic!("{e}"),
    }
}

fn load() -> Result<Api, String> {
    load_from(library_file())
}

/// Loads the library at `path` (dlopen) and looks up every function. Dropping the `Api`
/// unloads it again (dlclose).
pub fn load_from(path: &Path) -> Result<Api, String> {
    let path = path.to_path_buf();
    // SAFETY: loading runs no initialisers of concern (a Rust cdylib).
    let library =
        unsafe { libloading::Library::new(&path) }.map_err(|e| format!("cannot load {}: {e}", path.display()))?;
    Ok(Api {
        fmi2GetTypesPlatform: sym(&library, &path, "fmi2GetTypesPlatform")?,
        fmi2GetVersion: sym(&library, &path, "fmi2GetVersion")?,
        fmi2SetDebugLogging: sym(&library, &path, "fmi2SetDebugLogging")?,
        fmi2Instantiate: sym(&library, &path, "fmi2Instantiate")?,
        fmi2FreeInstance: sym(&library, &path, "fmi2FreeInstance")?,
        fmi2SetupExperiment: sym(&library, &path, "fmi2SetupExperiment")?,
        fmi2EnterInitializationMode: sym(&library, &path, "fmi2EnterInitializationMode")?,
        fmi2ExitInitializationMode: sym(&library, &path, "fmi2ExitInitializationMode")?,
        fmi2Terminate: sym(&library, &path, "fmi2Terminate")?,
        fmi2Reset: sym(&library, &path, "fmi2Reset")?,
        fmi2GetReal: sym(&library, &path, "fmi2GetReal")?,
        fmi2GetInteger: sym(&library, &path, "fmi2GetInteger")?,
        fmi2GetBoolean: sym(&library, &path, "fmi2GetBoolean")?,
        fmi2GetString: sym(&library, &path, "fmi2GetString")?,
        fmi2SetReal: sym(&library, &path, "fmi2SetReal")?,
        fmi2SetInteger: sym(&library, &path, "fmi2SetInteger")?,
        fmi2SetBoolean: sym(&library, &path, "fmi2SetBoolean")?,
        fmi2SetString: sym(&library, &path, "fmi2SetString")?,
        fmi2GetFMUstate: sym(&library, &path, "fmi2GetFMUstate")?,
        fmi2SetFMUstate: sym(&library, &path, "fmi2SetFMUstate")?,
        fmi2FreeFMUstate: sym(&library, &path, "fmi2FreeFMUstate")?,
        fmi2SerializedFMUstateSize: sym(&library, &path, "fmi2SerializedFMUstateSize")?,
        fmi2SerializeFMUstate: sym(&library, &path, "fmi2SerializeFMUstate")?,
        fmi2DeSerializeFMUstate: sym(&library, &path, "fmi2DeSerializeFMUstate")?,
        fmi2GetDirectionalDerivative: sym(&library, &path, "fmi2GetDirectionalDerivative")?,
        fmi2SetRealInputDerivatives: sym(&library, &path, "fmi2SetRealInputDerivatives")?,
        fmi2GetRealOutputDerivatives: sym(&library, &path, "fmi2GetRealOutputDerivatives")?,
        fmi2DoStep: sym(&library, &path, "fmi2DoStep")?,
        fmi2CancelStep: sym(&library, &path, "fmi2CancelStep")?,
        fmi2GetStatus: sym(&library, &path, "fmi2GetStatus")?,
        fmi2GetRealStatus: sym(&library, &path, "fmi2GetRealStatus")?,
        fmi2GetIntegerStatus: sym(&library, &path, "fmi2GetIntegerStatus")?,
        fmi2GetBooleanStatus: sym(&library, &path, "fmi2GetBooleanStatus")?,
        fmi2GetStringStatus: sym(&library, &path, "fmi2GetStringStatus")?,
        library,
        path,
    })
}

/// The loaded library (built and loaded on first use; panics with the reason if it cannot be).
pub fn api() -> &'static Api {
    static API: OnceLock<Result<Api, String>> = OnceLock::new();
    match API.get_or_init(load) {
        Ok(api) => api,
        Err(e) => panic!("{e}"),
    }
}

/// The interface of the model called `name`, from `fmus::REGISTRY` (models whose interface
/// needs an FMU's resources are skipped).
pub fn model(name: &str) -> Arc<ModelInfo> {
    let found = fmus::REGISTRY.iter().filter_map(|m| m.info(None).ok()).find(|info| info.model_name == name);
    found.unwrap_or_else(|| panic!("fmus::REGISTRY has no model {name}"))
}

// ----------------------------------------------------------------------------------------
// The recording logger: test-support's, re-exported for the tests of this crate.

pub use test_support::logger::{callbacks, last_error, logger, take_messages, Message, ENV};

// ----------------------------------------------------------------------------------------
// A minimal importer.

/// One FMU instance of the loaded library, freed on drop.
pub struct Instance {
    pub c: fmi2Component,
    pub info: Arc<ModelInfo>,
    pub api: &'static Api,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) }
    }
}

impl Instance {
    /// An instance of `model` (debug logging off), or a panic with the logged reason.
    pub fn new(model_name: &str) -> Instance {
        let api = api();
        let info = model(model_name);
        let callbacks = Box::new(callbacks());
        let name = CString::new(format!("{model_name}-under-test")).unwrap();
        let guid = CString::new(info.guid.clone()).unwrap();
        let c = unsafe {
            (api.fmi2Instantiate)(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &*callbacks, 0, 0)
        };
        assert!(!c.is_null(), "fmi2Instantiate({model_name}) failed: {:?}", take_messages());
        Instance { c, info, api, _callbacks: callbacks }
    }

    /// Instantiated, set up on [0, stop], parameters set, initialized.
    pub fn initialized(model_name: &str, stop: Option<f64>, parameters: &[(&str, f64)]) -> Instance {
        let i = Instance::new(model_name);
        assert_eq!(i.setup(0.0, stop), Status::Ok);
        for (name, x) in parameters {
            assert_eq!(i.set(name, *x), Status::Ok, "{name} = {x}: {}", last_error());
        }
        assert_eq!(i.enter(), Status::Ok, "{}", last_error());
        assert_eq!(i.exit(), Status::Ok, "{}", last_error());
        i
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.info.vr(name).unwrap()
    }
    pub fn setup(&self, start: f64, stop: Option<f64>) -> Status {
        unsafe { (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, start, stop.is_some() as i32, stop.unwrap_or(0.0)) }
    }
    pub fn enter(&self) -> Status {
        unsafe { (self.api.fmi2EnterInitializationMode)(self.c) }
    }
    pub fn exit(&self) -> Status {
        unsafe { (self.api.fmi2ExitInitializationMode)(self.c) }
    }
    pub fn terminate(&self) -> Status {
        unsafe { (self.api.fmi2Terminate)(self.c) }
    }
    pub fn reset(&self) -> Status {
        unsafe { (self.api.fmi2Reset)(self.c) }
    }
    pub fn step(&self, t: f64, h: f64) -> Status {
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, fmi2True) }
    }
    pub fn set(&self, name: &str, x: f64) -> Status {
        let vr = self.vr(name);
        unsafe { (self.api.fmi2SetReal)(self.c, &vr, 1, &x) }
    }
    /// `fmi2GetReal` of one variable, asserting fmi2OK.
    pub fn get(&self, name: &str) -> f64 {
        let vr = self.vr(name);
        let mut x = f64::NAN;
        let status = unsafe { (self.api.fmi2GetReal)(self.c, &vr, 1, &mut x) };
        assert_eq!(status, Status::Ok, "fmi2GetReal({name}): {}", last_error());
        x
    }
    /// `fmi2GetInteger` of one variable, asserting fmi2OK.
    pub fn get_int(&self, name: &str) -> i32 {
        let vr = self.vr(name);
        let mut x = 0;
        let status = unsafe { (self.api.fmi2GetInteger)(self.c, &vr, 1, &mut x) };
        assert_eq!(status, Status::Ok, "fmi2GetInteger({name}): {}", last_error());
        x
    }
    /// The values of every Real variable, in value-reference order.
    pub fn all_reals(&self) -> Vec<f64> {
        let vrs: Vec<u32> = self
            .info
            .variables
            .iter()
            .filter(|v| v.kind.var_type() == fmi2::meta::VarType::Real)
            .map(|v| v.value_reference)
            .collect();
        let mut out = vec![f64::NAN; vrs.len()];
        let status = unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(status, Status::Ok, "{}", last_error());
        out
    }
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, asserting fmi2OK.
    pub fn time(&self) -> f64 {
        let mut t = f64::NAN;
        let status = unsafe { (self.api.fmi2GetRealStatus)(self.c, fmi2LastSuccessfulTime, &mut t) };
        assert_eq!(status, Status::Ok, "{}", last_error());
        t
    }
}

// ----------------------------------------------------------------------------------------
// Driving every shipped model (FMU-state, isolation and fuzz tests).

/// The models the project ships as FMUs, by name, in registry order.
pub fn shipped() -> Vec<String> {
    fmus::shipped_models().expect("the shipped interfaces build").iter().map(|i| i.model_name.clone()).collect()
}

/// An input value: Real inputs through `fmi2SetReal`, Integer ones through `fmi2SetInteger`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum In {
    R(f64),
    I(i32),
}

/// Input values at time `t` that make `model` move (torques, throttles, gear changes); the
/// vehicles run their built-in control, which needs none. The blocks listed here are driven
/// with inputs that vary in time (their recorded runs were made with them); any other block
/// with a standalone face is driven with the example values its face declares.
pub fn drive(model: &str, t: f64) -> Vec<(&'static str, In)> {
    let listed = drive_listed(model, t);
    if !listed.is_empty() {
        return listed;
    }
    match fmus::standalone_examples().into_iter().find(|(m, _)| *m == model) {
        Some((_, examples)) => examples
            .into_iter()
            .map(|(name, x, integer)| (name, if integer { In::I(x as i32) } else { In::R(x) }))
            .collect(),
        None => vec![],
    }
}

/// The time-varying inputs of [`drive`], for the blocks that have them.
fn drive_listed(model: &str, t: f64) -> Vec<(&'static str, In)> {
    use In::*;
    let s = |w: f64| (w * t).sin();
    match model {
        "Inertia" => vec![("T_1", R(1.0 + 3.0 * s(5.0))), ("T_2", R(0.5))],
        "Shaft" => vec![("phi_1", R(0.01 * s(3.0))), ("w_1", R(1.0)), ("phi_2", R(0.002)), ("w_2", R(0.5 * (t).cos()))],
        "Clutch" => vec![("T_in", R(300.0)), ("T_out", R(100.0)), ("engagement", R((t / 0.5).min(1.0)))],
        "Control" => vec![("w_engine", R(100.0 + 50.0 * t)), ("v_vehicle", R(2.0 * t))],
        "Differential" => {
            vec![
                ("T_in", R(500.0)),
                ("T_l", R(100.0)),
                ("T_r", R(120.0)),
                ("lock", R(if t >= 0.3 { 0.5 } else { 0.0 })),
            ]
        }
        "Dynamometer" => vec![("u", R(0.8))],
        "Engine" => vec![("u", R(0.5 + 0.3 * s(1.0))), ("T_out", R(500.0))],
        "PistonEngine" => vec![("u", R(0.6)), ("T_out", R(300.0))],
        "Gearbox7R" | "Gearbox5R" => vec![
            ("T_in", R(200.0)),
            ("T_out", R(50.0)),
            (
                "gear",
                I(if t < 0.3 {
                    1
                } else if t < 0.6 {
                    2
                } else {
                    -1
                }),
            ),
        ],
        "Gearbox1" => vec![("T_in", R(200.0)), ("T_out", R(50.0)), ("gear", I(if t < 0.3 { 1 } else { 0 }))],
        "LongitudinalDynamics" => vec![("Fx_total", R(20000.0)), ("slope", R(0.02))],
        "Tire" => vec![("T_drive", R(2000.0)), ("T_brake", R(0.0)), ("Fz", R(35000.0)), ("vx", R(1.0 + t))],
        _ => vec![],
    }
}

/// The communication step the tests use for `model` (its default experiment's).
pub fn step_size(model_name: &str) -> f64 {
    model(model_name).default_experiment.as_ref().and_then(|d| d.step_size).unwrap_or(1e-3)
}

impl Instance {
    /// Sets the inputs `drive(model, t)`, asserting fmi2OK.
    pub fn drive(&self, t: f64) {
        for (name, x) in drive(&self.info.model_name, t) {
            let vr = self.vr(name);
            let status = match x {
                In::R(x) => unsafe { (self.api.fmi2SetReal)(self.c, &vr, 1, &x) },
                In::I(n) => unsafe { (self.api.fmi2SetInteger)(self.c, &vr, 1, &n) },
            };
            assert_eq!(status, Status::Ok, "{} = {x:?}: {}", name, last_error());
        }
    }

    /// The values of every Integer variable, in value-reference order.
    pub fn all_integers(&self) -> Vec<i32> {
        let vrs: Vec<u32> = self
            .info
            .variables
            .iter()
            .filter(|v| v.kind.var_type() == fmi2::meta::VarType::Integer)
            .map(|v| v.value_reference)
            .collect();
        let mut out = vec![0; vrs.len()];
        let status = unsafe { (self.api.fmi2GetInteger)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(status, Status::Ok, "{}", last_error());
        out
    }

    /// Every Real (as bits) and Integer value: what "bit-identical" compares.
    pub fn snapshot_bits(&self) -> Vec<u64> {
        let mut v: Vec<u64> = self.all_reals().iter().map(|x| x.to_bits()).collect();
        v.extend(self.all_integers().iter().map(|&n| n as u32 as u64));
        v
    }

    /// Drives and steps `n` communication steps of `h` from `t0`, returning a hash of every
    /// value after each step (FNV-1a over the bits).
    pub fn run(&self, t0: f64, h: f64, n: usize) -> Vec<u64> {
        let mut hashes = Vec::with_capacity(n);
        for k in 0..n {
            let t = t0 + k as f64 * h;
            self.drive(t);
            assert_eq!(self.step(t, h), Status::Ok, "{} at t = {t}: {}", self.info.model_name, last_error());
            hashes.push(hash_bits(&self.snapshot_bits()));
        }
        hashes
    }

    /// `fmi2GetFMUstate` into a new state, asserting fmi2OK.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { (self.api.fmi2GetFMUstate)(self.c, &mut s) }, Status::Ok, "{}", last_error());
        assert!(!s.is_null());
        s
    }
    // The state pointer goes to the library, which checks it (NULL, magic number, model).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, s: fmi2FMUstate) -> Status {
        unsafe { (self.api.fmi2SetFMUstate)(self.c, s) }
    }
    // The state pointer goes to the library, which checks it (NULL, magic number, model).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { (self.api.fmi2FreeFMUstate)(self.c, &mut s) }, Status::Ok, "{}", last_error());
        assert!(s.is_null());
    }
    /// The serialized bytes of `s`, asserting fmi2OK.
    // The state pointer goes to the library, which checks it (NULL, magic number, model).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { (self.api.fmi2SerializedFMUstateSize)(self.c, s, &mut size) },
            Status::Ok,
            "{}",
            last_error()
        );
        let mut bytes = vec![0u8; size];
        let st = unsafe { (self.api.fmi2SerializeFMUstate)(self.c, s, bytes.as_mut_ptr() as *mut c_char, size) };
        assert_eq!(st, Status::Ok, "{}", last_error());
        bytes
    }
    /// A state from bytes, or the logged error.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, String> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        match unsafe {
            (self.api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s)
        } {
            Status::Ok => Ok(s),
            other => Err(format!("{other:?}: {}", last_error())),
        }
    }
}

/// FNV-1a 64 over the little-endian bytes of `bits`.
pub fn hash_bits(bits: &[u64]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bits.iter().flat_map(|x| x.to_le_bytes()) {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}
