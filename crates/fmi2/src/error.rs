//! Why an `fmi2*` call failed, and what the runtime does about it: the [`ErrorKind`] decides
//! the status the call returns and whether the instance can go on (the error policy of
//! [`crate::runtime`]).

use crate::ffi::Status;

/// What kind of failure a call met.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ErrorKind {
    /// The call is not allowed in the instance's state ([`crate::state::CALL_TABLE`]).
    CallState,
    /// A bad argument: an unknown or mistyped value reference, NaN/Inf, a value outside
    /// `[min, max]`, a NULL pointer, a step that does not start at the last communication
    /// point, a foreign FMU state. Nothing was changed.
    Argument,
    /// The model refused or failed (`Model::do_step`, the initialization calls, restoring an
    /// FMU state): the instance stays at its last good state.
    Model,
    /// A function this runtime does not provide (directional derivatives, fmi2CancelStep).
    Unsupported,
    /// The instance cannot go on: `fmi2Reset` could not re-create the model. It enters state
    /// `error`, from which `fmi2Reset` or an earlier FMU state recovers it.
    Unusable,
}

impl ErrorKind {
    /// The status a call that failed so returns. Always `fmi2Error`: the runtime can continue
    /// after every kind, and `fmi2Discard` ("computed only up to some point") is never the
    /// case, since a failed step leaves the instance at its start.
    pub fn status(self) -> Status {
        match self {
            ErrorKind::CallState
            | ErrorKind::Argument
            | ErrorKind::Model
            | ErrorKind::Unsupported
            | ErrorKind::Unusable => Status::Error,
        }
    }

    /// Whether the instance leaves its state for `error`.
    pub fn makes_unusable(self) -> bool {
        self == ErrorKind::Unusable
    }
}

/// A failed call: its kind and the message the importer's logger gets.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct Error {
    pub kind: ErrorKind,
    pub message: String,
}

impl Error {
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Error {
        Error { kind, message: message.into() }
    }
    pub fn model(message: impl Into<String>) -> Error {
        Error::new(ErrorKind::Model, message)
    }
    pub fn unsupported(message: impl Into<String>) -> Error {
        Error::new(ErrorKind::Unsupported, message)
    }
    pub fn argument(message: impl Into<String>) -> Error {
        Error::new(ErrorKind::Argument, message)
    }
    /// An error a model returned (`crate::Model`), given the runtime's `message`: a bad
    /// argument or an unsupported function stays so, anything else is the model's failure (a
    /// model cannot make its instance unusable or speak for the call state).
    pub(crate) fn of_model(&self, message: String) -> Error {
        let kind = match self.kind {
            ErrorKind::Argument | ErrorKind::Unsupported => self.kind,
            _ => ErrorKind::Model,
        };
        Error::new(kind, message)
    }
    /// The status the call returns ([`ErrorKind::status`]).
    pub fn status(&self) -> Status {
        self.kind.status()
    }
    /// The same error with `prefix: ` before its message (the function's name).
    pub(crate) fn prefixed(self, prefix: &str) -> Error {
        Error { kind: self.kind, message: format!("{prefix}: {}", self.message) }
    }
}

/// A message alone is a bad argument: the runtime's argument checks build their messages as
/// strings.
impl From<String> for Error {
    fn from(message: String) -> Error {
        Error::new(ErrorKind::Argument, message)
    }
}

impl From<&str> for Error {
    fn from(message: &str) -> Error {
        Error::new(ErrorKind::Argument, message)
    }
}

/// The message alone, for code that speaks in messages.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.message
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_alone_is_a_bad_argument_and_every_kind_is_fmi2_error() {
        let e = Error::from("vr 7 is not a Real".to_string()).prefixed("fmi2SetReal");
        assert_eq!((e.kind, e.to_string().as_str()), (ErrorKind::Argument, "fmi2SetReal: vr 7 is not a Real"));
        for k in
            [ErrorKind::CallState, ErrorKind::Argument, ErrorKind::Model, ErrorKind::Unsupported, ErrorKind::Unusable]
        {
            assert_eq!(k.status(), Status::Error);
            assert_eq!(k.makes_unusable(), k == ErrorKind::Unusable);
        }
    }
}
