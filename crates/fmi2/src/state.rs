//! The co-simulation call-state machine of FMI 2.0 §4.2.4, as one table.
//!
//! [`CALL_TABLE`] lists, for every function, the states in which the standard allows it to be
//! called (the "x" marks of the table in §4.2.4). [`Func::allowed`] looks a function up; the
//! runtime refuses any other call with `fmi2Error` and a message naming the function, the
//! current state and the states the function is allowed in, and leaves the state unchanged.
//!
//! `stepInProgress` and `stepCanceled` exist because the table has them, but this runtime
//! never enters them: `fmi2DoStep` is synchronous (it never returns `fmi2Pending`), so
//! `fmi2CancelStep` is never allowed. `stepFailed` is never entered either, because a failing
//! step returns `fmi2Error` with the instance restored instead of `fmi2Discard` (see
//! [`crate::runtime`]).

/// A state of a co-simulation slave.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum State {
    Instantiated = 0,
    InitializationMode = 1,
    StepComplete = 2,
    StepInProgress = 3,
    StepFailed = 4,
    StepCanceled = 5,
    Terminated = 6,
    Error = 7,
    Fatal = 8,
}

impl State {
    pub const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The state's name as the standard writes it.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }

    /// The state whose `as u8` value is `code` (used by the FMU-state byte format).
    pub fn from_code(code: u8) -> Option<State> {
        State::ALL.get(code as usize).copied()
    }

    /// After initialization: the states in which outputs have been computed by the model.
    pub fn is_initialized(self) -> bool {
        !matches!(self, State::Instantiated | State::InitializationMode)
    }
}

/// A set of states, as a bit mask over `State as u8`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct States(u16);

impl States {
    pub const NONE: States = States(0);

    pub const fn of(states: &[State]) -> States {
        let mut bits = 0u16;
        let mut i = 0;
        while i < states.len() {
            bits |= 1 << states[i] as u8;
            i += 1;
        }
        States(bits)
    }

    pub const fn contains(self, s: State) -> bool {
        self.0 & (1 << s as u8) != 0
    }

    /// The names of the states in the set, comma separated (for error messages).
    pub fn names(self) -> String {
        let names: Vec<&str> = State::ALL.iter().filter(|s| self.contains(**s)).map(|s| s.name()).collect();
        if names.is_empty() {
            "no state".to_string()
        } else {
            names.join(", ")
        }
    }
}

/// Every common and co-simulation function that takes an instance.
/// (`fmi2GetTypesPlatform`, `fmi2GetVersion` and `fmi2Instantiate` take none and are always
/// allowed.)
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use State::*;

const ALIVE: States = States::of(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
]);
/// `fmi2FreeInstance`, `fmi2Reset` and the FMU-state functions: every state but
/// `stepInProgress` and `fatal`.
const NOT_BUSY: States =
    States::of(&[Instantiated, InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
const GET: States = States::of(&[InitializationMode, StepComplete, StepFailed, StepCanceled, Terminated, Error]);
const SET: States = States::of(&[Instantiated, InitializationMode, StepComplete]);
const STATUS: States = States::of(&[StepComplete, StepInProgress, StepFailed, Terminated]);

/// FMI 2.0 §4.2.4: for each function, the states it may be called in.
///
/// Deviation, on purpose: `fmi2FreeInstance` is also accepted in `fatal` (the shared rules:
/// "after fmi2Fatal only free"), so that an importer can always release the memory.
pub const CALL_TABLE: &[(Func, &str, States)] = &[
    (Func::SetDebugLogging, "fmi2SetDebugLogging", ALIVE),
    (
        Func::FreeInstance,
        "fmi2FreeInstance",
        States::of(&[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]),
    ),
    (Func::SetupExperiment, "fmi2SetupExperiment", States::of(&[Instantiated])),
    (Func::EnterInitializationMode, "fmi2EnterInitializationMode", States::of(&[Instantiated])),
    (Func::ExitInitializationMode, "fmi2ExitInitializationMode", States::of(&[InitializationMode])),
    (Func::Terminate, "fmi2Terminate", States::of(&[StepComplete, StepFailed])),
    (Func::Reset, "fmi2Reset", NOT_BUSY),
    (Func::GetReal, "fmi2GetReal", GET),
    (Func::GetInteger, "fmi2GetInteger", GET),
    (Func::GetBoolean, "fmi2GetBoolean", GET),
    (Func::GetString, "fmi2GetString", GET),
    (Func::SetReal, "fmi2SetReal", SET),
    (Func::SetInteger, "fmi2SetInteger", SET),
    (Func::SetBoolean, "fmi2SetBoolean", SET),
    (Func::SetString, "fmi2SetString", SET),
    (Func::GetFMUstate, "fmi2GetFMUstate", NOT_BUSY),
    (Func::SetFMUstate, "fmi2SetFMUstate", NOT_BUSY),
    (Func::FreeFMUstate, "fmi2FreeFMUstate", NOT_BUSY),
    (Func::SerializedFMUstateSize, "fmi2SerializedFMUstateSize", NOT_BUSY),
    (Func::SerializeFMUstate, "fmi2SerializeFMUstate", NOT_BUSY),
    (Func::DeSerializeFMUstate, "fmi2DeSerializeFMUstate", NOT_BUSY),
    (Func::GetDirectionalDerivative, "fmi2GetDirectionalDerivative", GET),
    (
        Func::SetRealInputDerivatives,
        "fmi2SetRealInputDerivatives",
        States::of(&[Instantiated, InitializationMode, StepComplete]),
    ),
    (
        Func::GetRealOutputDerivatives,
        "fmi2GetRealOutputDerivatives",
        States::of(&[StepComplete, StepFailed, StepCanceled, Terminated, Error]),
    ),
    (Func::DoStep, "fmi2DoStep", States::of(&[StepComplete])),
    (Func::CancelStep, "fmi2CancelStep", States::of(&[StepInProgress])),
    (Func::GetStatus, "fmi2GetStatus", STATUS),
    (Func::GetRealStatus, "fmi2GetRealStatus", STATUS),
    (Func::GetIntegerStatus, "fmi2GetIntegerStatus", STATUS),
    (Func::GetBooleanStatus, "fmi2GetBooleanStatus", STATUS),
    (Func::GetStringStatus, "fmi2GetStringStatus", STATUS),
];

impl Func {
    fn entry(self) -> &'static (Func, &'static str, States) {
        // The table is in declaration order (checked by a unit test), so this is an index.
        &CALL_TABLE[self as usize]
    }

    /// The C name of the function (`fmi2DoStep`).
    pub fn name(self) -> &'static str {
        self.entry().1
    }

    /// The states in which the function may be called.
    pub fn allowed(self) -> States {
        self.entry().2
    }

    /// `Ok` if the function may be called in `state`, else the message for the importer.
    pub fn check(self, state: State) -> Result<(), String> {
        if self.allowed().contains(state) {
            Ok(())
        } else {
            Err(format!(
                "{} is not allowed in state {} (allowed in: {})",
                self.name(),
                state.name(),
                self.allowed().names()
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_indexed_by_func() {
        for (i, (f, name, _)) in CALL_TABLE.iter().enumerate() {
            assert_eq!(*f as usize, i, "{name} is out of order in CALL_TABLE");
            assert_eq!(f.name(), *name);
        }
        assert_eq!(CALL_TABLE.len(), Func::GetStringStatus as usize + 1);
    }

    #[test]
    fn table_names_are_exported_functions() {
        for (_, name, _) in CALL_TABLE {
            assert!(crate::ffi::FUNCTION_NAMES.contains(name), "{name}");
        }
    }

    #[test]
    fn some_rules_of_the_standard() {
        assert!(Func::DoStep.check(StepComplete).is_ok());
        assert!(Func::DoStep.check(InitializationMode).is_err());
        assert!(Func::GetReal.check(Instantiated).is_err());
        assert!(Func::GetReal.check(Error).is_ok());
        assert!(Func::SetReal.check(Terminated).is_err());
        assert!(Func::SetInteger.check(StepComplete).is_ok());
        for s in State::ALL {
            assert!(Func::FreeInstance.check(s).is_ok() || s == StepInProgress);
            assert_eq!(Func::Reset.check(s).is_ok(), !matches!(s, StepInProgress | Fatal));
            assert_eq!(Func::SetDebugLogging.check(s).is_ok(), s != Fatal);
            assert!(Func::CancelStep.check(s).is_err() || s == StepInProgress);
        }
        let msg = Func::DoStep.check(Instantiated).unwrap_err();
        assert_eq!(msg, "fmi2DoStep is not allowed in state instantiated (allowed in: stepComplete)");
    }

    #[test]
    fn state_codes_round_trip() {
        for s in State::ALL {
            assert_eq!(State::from_code(s as u8), Some(s));
        }
        assert_eq!(State::from_code(9), None);
    }
}
