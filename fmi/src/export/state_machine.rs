//! The Co-Simulation state machine of FMI 2.0 §4.2.4: the states, and for every function the bit-mask
//! of states in which it may be called (FMI 2.0.4 §4.2.4; docs/fmi.md).

use serde::{Deserialize, Serialize};

/// An instance's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated = 1 << 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1 << 1,
    /// A step completed (or initialization finished).
    StepComplete = 1 << 2,
    /// Asynchronous step running (never entered: `fmi2DoStep` is synchronous).
    StepInProgress = 1 << 3,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed = 1 << 4,
    /// `fmi2CancelStep` was called (never entered, see `StepInProgress`).
    StepCanceled = 1 << 5,
    /// After `fmi2Terminate`.
    Terminated = 1 << 6,
    /// A call returned `fmi2Error`.
    Error = 1 << 7,
    /// A call returned `fmi2Fatal`.
    Fatal = 1 << 8,
}

impl State {
    /// Name for log messages.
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

    /// All states, for tests that walk the table.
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
}

const I: u32 = State::Instantiated as u32;
const IM: u32 = State::InitializationMode as u32;
const SC: u32 = State::StepComplete as u32;
const SP: u32 = State::StepInProgress as u32;
const SF: u32 = State::StepFailed as u32;
const SX: u32 = State::StepCanceled as u32;
const T: u32 = State::Terminated as u32;
const E: u32 = State::Error as u32;

/// The functions that take an instance, with the states in which each is allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Function {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetValues,
    SetValues,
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
}

impl Function {
    /// Bit-mask of the states in which the call is legal (FMI 2.0 §4.2.4 table). For Get/Set the
    /// per-variable conditions are checked separately.
    pub fn allowed(self) -> u32 {
        use Function::*;
        match self {
            SetDebugLogging => I | IM | SC | SP | SF | SX | T | E,
            FreeInstance => I | IM | SC | SF | SX | T | E,
            SetupExperiment | EnterInitializationMode => I,
            ExitInitializationMode => IM,
            Terminate => SC | SF,
            Reset => I | IM | SC | SF | SX | T | E,
            GetValues => IM | SC | SF | SX | T | E,
            SetValues => I | IM | SC,
            GetFMUstate => I | IM | SC | SF | SX | T | E,
            SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => I | IM | SC | SF | SX | T | E,
            GetDirectionalDerivative => IM | SC | SF | SX | T | E,
            SetRealInputDerivatives => I | IM | SC,
            GetRealOutputDerivatives => SC | SF | SX | T | E,
            DoStep => SC,
            CancelStep => SP,
            GetStatus => SC | SP | SF | T,
        }
    }

    /// Whether the call is legal in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed() & state as u32 != 0
    }
}
