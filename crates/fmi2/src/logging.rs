//! Messages to the importer's logger callback.
//!
//! Policy:
//! - `fmi2Error` and `fmi2Fatal` messages are always passed to the logger (when the importer
//!   gave one), whatever `loggingOn` and the enabled categories say: an importer that left
//!   debug logging off must still learn why a call failed. They use the categories
//!   `logStatusError` and `logStatusFatal`.
//! - Everything else is debug logging and is passed only while `loggingOn` is true and its
//!   category is enabled: model warnings (`logStatusWarning`, the call then returns
//!   `fmi2Warning`), model events (`logEvents`) and call traces (`logAll`, formatted only
//!   when enabled, so a disabled trace costs no allocation).
//! - With `loggingOn` at `fmi2Instantiate` every category but the call trace is enabled;
//!   `fmi2SetDebugLogging(on, 0, NULL)` enables (or disables) every category, `logAll` too;
//!   with names it enables exactly those; an unknown name is an error and changes nothing.
//! - The logger is called as `logger(env, instanceName, status, category, "%s", message)`:
//!   the message is an argument of a constant format, never the format itself. The category
//!   is never NULL. NUL bytes in a message are dropped.
//! - The last error message is kept for inspection ([`crate::runtime::last_error`]).

use crate::ffi::{fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment, Status};
use crate::meta::ModelInfo;
use crate::model::Log;
use std::ffi::{CStr, CString};

pub const CATEGORY_ERROR: &str = "logStatusError";
pub const CATEGORY_FATAL: &str = "logStatusFatal";
pub const CATEGORY_WARNING: &str = "logStatusWarning";
pub const CATEGORY_EVENTS: &str = "logEvents";
pub const CATEGORY_ALL: &str = "logAll";

/// `text` as a C string, with NUL bytes dropped.
pub(crate) fn c_string(text: &str) -> CString {
    CString::new(text).unwrap_or_else(|e| {
        let mut bytes = e.into_vec();
        bytes.retain(|b| *b != 0);
        CString::new(bytes).unwrap_or_default()
    })
}

/// Calls `logger` with a constant `"%s"` format.
///
/// # Safety
/// `logger` must be a valid logger callback; `env` is passed through untouched.
unsafe fn call(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: &CStr,
    status: Status,
    category: &CStr,
    message: &str,
) {
    let message = c_string(message);
    // SAFETY: `logger` is a valid callback (the contract above); every string is NUL-terminated
    // and outlives the call, and the format "%s" takes exactly the one string argument passed.
    unsafe { logger(env, instance_name.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) };
}

/// Logs through the callbacks of an `fmi2Instantiate` call that did not produce an instance.
///
/// # Safety
/// The logger in `functions`, if any, must be a valid callback.
pub(crate) unsafe fn log_without_instance(
    functions: Option<&fmi2CallbackFunctions>,
    instance_name: &CStr,
    status: Status,
    message: &str,
) {
    if let Some(f) = functions {
        if let Some(logger) = f.logger {
            let category = c_string(if status == Status::Fatal { CATEGORY_FATAL } else { CATEGORY_ERROR });
            // SAFETY: the logger of `functions` is a valid callback (the contract above).
            unsafe { call(logger, f.componentEnvironment, instance_name, status, &category, message) };
        }
    }
}

struct Category {
    name: String,
    c_name: CString,
    enabled: bool,
}

/// The logging side of an instance: callback, debug-logging switches and the last error.
pub(crate) struct Logger {
    callback: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    debug: bool,
    categories: Vec<Category>,
    last_error: String,
    /// A warning was logged during the current call (reset by the runtime per call).
    pub(crate) warned: bool,
    /// `enabled(CATEGORY_ALL)` and `enabled(CATEGORY_EVENTS)`, kept because they are asked at
    /// every call and step (see `refresh`).
    trace_on: bool,
    events_on: bool,
}

impl Logger {
    /// # Safety
    /// The logger in `functions`, if any, must stay a valid callback as long as the `Logger`
    /// lives (the importer's `fmi2Instantiate` callbacks, until `fmi2FreeInstance`).
    pub(crate) unsafe fn new(
        functions: Option<&fmi2CallbackFunctions>,
        instance_name: CString,
        logging_on: bool,
        info: &ModelInfo,
    ) -> Logger {
        let mut log = Logger {
            callback: functions.and_then(|f| f.logger),
            env: functions.map_or(std::ptr::null_mut(), |f| f.componentEnvironment),
            instance_name,
            debug: logging_on,
            categories: info
                .log_categories
                .iter()
                // The call trace is verbose and formats a message at every call (libcosim
                // instantiates with loggingOn and would get one per fmi2DoStep): it is on only
                // once fmi2SetDebugLogging asks for it, by name or for all categories.
                .map(|c| Category { name: c.name.clone(), c_name: c_string(&c.name), enabled: c.name != CATEGORY_ALL })
                .collect(),
            last_error: String::new(),
            warned: false,
            trace_on: false,
            events_on: false,
        };
        log.refresh();
        log
    }

    /// Recomputes the kept switches after a change of `debug` or of the categories.
    fn refresh(&mut self) {
        self.trace_on = self.enabled(CATEGORY_ALL);
        self.events_on = self.enabled(CATEGORY_EVENTS);
    }

    pub(crate) fn last_error(&self) -> &str {
        &self.last_error
    }

    /// Whether a debug message of `category` would reach the logger.
    pub(crate) fn enabled(&self, category: &str) -> bool {
        self.debug && self.callback.is_some() && self.categories.iter().any(|c| c.enabled && c.name == category)
    }

    fn emit(&self, status: Status, category: &str, message: &str) {
        let Some(logger) = self.callback else { return };
        let declared = self.categories.iter().find(|c| c.name == category);
        let fallback;
        let c_category: &CStr = match declared {
            Some(c) => &c.c_name,
            None => {
                fallback = c_string(category);
                &fallback
            }
        };
        // SAFETY: `logger` is the callback given to `Logger::new`, valid while `self` lives (its
        // contract).
        unsafe { call(logger, self.env, &self.instance_name, status, c_category, message) }
    }

    /// Records and always logs an error (`Status::Error`) or fatal error (`Status::Fatal`).
    pub(crate) fn error(&mut self, status: Status, message: &str) {
        self.last_error.clear();
        self.last_error.push_str(message);
        let category = if status == Status::Fatal { CATEGORY_FATAL } else { CATEGORY_ERROR };
        self.emit(status, category, message);
    }

    /// A debug warning not coming from the model (e.g. an undecodable resource location).
    pub(crate) fn debug_warning(&self, message: &str) {
        if self.enabled(CATEGORY_WARNING) {
            self.emit(Status::Warning, CATEGORY_WARNING, message);
        }
    }

    /// A call trace under `logAll`; `message` is only evaluated when that category is enabled.
    pub(crate) fn trace(&self, message: impl FnOnce() -> String) {
        if self.trace_on {
            self.emit(Status::Ok, CATEGORY_ALL, &message());
        }
    }

    /// `fmi2SetDebugLogging`. Validates every name before changing anything.
    pub(crate) fn set_debug_logging(&mut self, on: bool, names: &[&CStr]) -> Result<(), String> {
        let mut selected = vec![names.is_empty(); self.categories.len()];
        for name in names {
            let name = name.to_string_lossy();
            match self.categories.iter().position(|c| c.name == name) {
                Some(i) => selected[i] = true,
                None => {
                    let declared: Vec<&str> = self.categories.iter().map(|c| c.name.as_str()).collect();
                    return Err(format!("unknown log category '{name}' (declared: {})", declared.join(", ")));
                }
            }
        }
        self.debug = on;
        for (c, sel) in self.categories.iter_mut().zip(selected) {
            c.enabled = sel;
        }
        self.refresh();
        Ok(())
    }
}

impl Log for Logger {
    fn warning(&mut self, message: &str) {
        self.warned = true;
        if self.enabled(CATEGORY_WARNING) {
            self.emit(Status::Warning, CATEGORY_WARNING, message);
        }
    }

    fn info(&mut self, message: &str) {
        if self.events_on {
            self.emit(Status::Ok, CATEGORY_EVENTS, message);
        }
    }

    fn events_enabled(&self) -> bool {
        self.events_on
    }
}
