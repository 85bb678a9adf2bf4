//! The recording logger: an FMI logger callback that keeps every message in a thread-local list
//! (tests run in parallel threads, and the runtime calls the logger on the thread of the FMI
//! call), [`callbacks`] that pass it, and the helpers that take the recorded messages.
//!
//! FMI's logger callback is variadic, which stable Rust cannot define. The recording logger is a
//! non-variadic `extern "C"` function with the five fixed parameters and one `*const c_char`
//! for the single argument of the `"%s"` format the runtime always passes, transmuted to the
//! variadic pointer type. On x86_64 System V (and aarch64 Linux) a variadic call passes these
//! pointer/integer arguments in the same registers as a non-variadic call, so the callee reads
//! them correctly. The logger checks the format: a message must be the argument, never the
//! format, and the category must never be NULL (a failed check panics in the callback, which
//! aborts the test process).

use fmi2::ffi::{fmi2CallbackFunctions, fmi2CallbackLogger, Status};
use std::cell::RefCell;
use std::ffi::{c_char, c_void, CStr};

/// One logged message.
#[derive(Clone, Debug, PartialEq)]
pub struct Message {
    /// The componentEnvironment the logger received.
    pub env: usize,
    pub instance: String,
    pub status: Status,
    pub category: String,
    /// The message: the `"%s"` argument.
    pub text: String,
}

thread_local! {
    static MESSAGES: RefCell<Vec<Message>> = const { RefCell::new(Vec::new()) };
}

/// A C string argument as text, `"<NULL>"` for a null pointer.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string that stays valid during the call.
unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_string()
    } else {
        // SAFETY: not null, and NUL-terminated and valid by the caller's guarantee.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// The logger with the fixed parameters plus the `"%s"` argument (see the module documentation).
///
/// # Safety
/// Every pointer argument is null or a NUL-terminated string valid during the call, as FMI
/// requires of the caller.
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    status: Status,
    category: *const c_char,
    format: *const c_char,
    arg: *const c_char,
) {
    // SAFETY: the strings are null or valid C strings (this function's contract).
    let (instance_text, category_text, format_text, arg_text) =
        unsafe { (text(instance), text(category), text(format), text(arg)) };
    let message =
        Message { env: env as usize, instance: instance_text, status, category: category_text, text: arg_text };
    assert_eq!(format_text, "%s", "the message must be an argument, not the format: {message:?}");
    assert!(!category.is_null(), "the category must never be NULL: {message:?}");
    MESSAGES.with(|m| m.borrow_mut().push(message));
}

/// The recording logger as the variadic callback type (see the module documentation).
pub fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, *const c_char);
    let f: Fixed = record;
    // SAFETY: both are `unsafe extern "C"` function pointers of the same size; a caller that
    // passes the five fixed arguments and one `char*` vararg (the runtime's `"%s"`, message)
    // puts them where `record` reads them on the supported ABIs (x86_64 System V, aarch64
    // Linux; see the module documentation), and `record` checks that the format is `"%s"`.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(f) }
}

/// The componentEnvironment [`callbacks`] passes; the logger receives it back.
pub const ENV: usize = 0xfee1;

/// The callbacks of a listening importer: the recording logger, no memory callbacks (FMI 2.0.x
/// runtimes allocate themselves), no stepFinished, componentEnvironment [`ENV`].
pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: ENV as *mut c_void,
    }
}

/// The callbacks of an importer that does not listen: no logger (messages are dropped), no
/// memory callbacks, no stepFinished, a NULL componentEnvironment.
pub fn silent_callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Takes the messages logged on this thread so far.
pub fn take_messages() -> Vec<Message> {
    MESSAGES.with(|m| std::mem::take(&mut *m.borrow_mut()))
}

/// Takes the messages and returns the last error's text ("" if there was none).
pub fn last_error() -> String {
    take_messages().into_iter().rev().find(|m| m.status == Status::Error).map(|m| m.text).unwrap_or_default()
}

/// Takes the messages and returns the last one's text, whatever its status ("" if there was
/// none).
pub fn last_message() -> String {
    take_messages().pop().map(|m| m.text).unwrap_or_default()
}
