//! The Co-Simulation state machine of FMI 3.0 (§4.2; the common states §2.3) for an FMU without event mode, clocks or
//! intermediate update, as a view of the shared [`State`]: the instance is the same one the 2.0 entry
//! points drive, and its states are named the 3.0 way (docs/fmi.md, "FMI 3.0").
//!
//! | shared state       | FMI 3.0 state                                       |
//! |--------------------|-----------------------------------------------------|
//! | Instantiated       | Instantiated                                        |
//! | InitializationMode | Initialization Mode                                 |
//! | StepComplete       | Step Mode                                           |
//! | StepFailed         | Step Mode after `fmi3DoStep` returned `fmi3Discard` |
//! | Terminated         | Terminated                                          |
//! | Error              | Terminated, after a call returned `fmi3Error`       |
//! | Fatal              | after a call returned `fmi3Fatal`                   |
//!
//! Configuration, Reconfiguration, Event, Intermediate Update and Clock Activation Mode are never
//! entered (no structural parameters, `hasEventMode="false"`, `providesIntermediateUpdate="false"`),
//! so the functions legal only there are legal nowhere; Model Exchange and Scheduled Execution
//! functions are never legal on a Co-Simulation instance. A call that returns `fmi3Error` puts the
//! instance in Terminated (FMI 3.0 §2.3.1): the values and the FMU state can still be read for a
//! post-mortem, and `fmi3SetFMUState`, `fmi3Reset` or `fmi3FreeInstance` follow (§2.2.4,
//! "fmi3Error"). In Instantiated the getters read the start values (§2.3.2). The shared instance
//! keeps the error apart from a regular Terminated only for its FMI 2.0 view.

use crate::export::state_machine::State;

const I: u32 = State::Instantiated as u32;
const IM: u32 = State::InitializationMode as u32;
const SM: u32 = State::StepComplete as u32;
const SD: u32 = State::StepFailed as u32;
const T: u32 = State::Terminated as u32;

/// The 3.0 name of a state, for log messages.
pub fn state_name(state: State) -> &'static str {
    match state {
        State::Instantiated => "Instantiated",
        State::InitializationMode => "Initialization Mode",
        State::StepComplete => "Step Mode",
        State::StepFailed => "Step Mode after a discarded step",
        State::StepInProgress | State::StepCanceled => "Step Mode",
        State::Terminated => "Terminated",
        State::Error => "Terminated (after an error)",
        State::Fatal => "the fatal state",
    }
}

/// The `fmi3*` functions that take an instance, grouped where they share a row of the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Function3 {
    SetDebugLogging,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// `fmi3Get{Float32 … Binary}` (not `fmi3GetClock`).
    GetValues,
    /// `fmi3Set{Float32 … Binary}` (not `fmi3SetClock`); the per-variable rules are checked apart.
    SetValues,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    /// `fmi3SerializedFMUStateSize`, `fmi3SerializeFMUState`, `fmi3DeserializeFMUState`.
    SerializeFMUState,
    /// `fmi3GetDirectionalDerivative`, `fmi3GetAdjointDerivative`.
    Derivatives,
    /// `fmi3GetNumberOfVariableDependencies`, `fmi3GetVariableDependencies`.
    VariableDependencies,
    EnterConfigurationMode,
    ExitConfigurationMode,
    /// `fmi3EnterEventMode`, `fmi3EnterStepMode`, `fmi3EvaluateDiscreteStates`,
    /// `fmi3UpdateDiscreteStates`: Event Mode, never entered.
    EventMode,
    /// `fmi3Get/SetClock`, `fmi3Get/SetInterval*`, `fmi3Get/SetShift*`: no clocks.
    Clocks,
    /// The ten Model Exchange functions and `fmi3ActivateModelPartition`.
    OtherInterface,
    GetOutputDerivatives,
    DoStep,
}

impl Function3 {
    /// Bit-mask of the (shared) states in which the call is legal.
    pub fn allowed(self) -> u32 {
        use Function3::*;
        match self {
            SetDebugLogging | Reset | SetFMUState | FreeFMUState => I | IM | SM | SD | T,
            EnterInitializationMode => I,
            ExitInitializationMode => IM,
            Terminate => SM | SD,
            GetValues => I | IM | SM | SD | T,
            SetValues => I | IM | SM,
            GetFMUState | SerializeFMUState | VariableDependencies => I | IM | SM | SD | T,
            Derivatives => IM | SM | SD | T,
            EnterConfigurationMode => I | SM,
            GetOutputDerivatives => SM | SD | T,
            DoStep => SM,
            ExitConfigurationMode | EventMode | Clocks | OtherInterface => 0,
        }
    }

    /// Whether the call is legal in `state`; after an error, whether it is legal in Terminated.
    pub fn allowed_in(self, state: State) -> bool {
        let state = if state == State::Error {
            State::Terminated
        } else {
            state
        };
        self.allowed() & state as u32 != 0
    }

    /// Why a call is refused in every state, for the log message.
    pub fn never_reason(self) -> Option<&'static str> {
        use Function3::*;
        match self {
            ExitConfigurationMode => Some("Configuration Mode is never entered"),
            EventMode => Some("this FMU has no Event Mode (hasEventMode=\"false\")"),
            Clocks => Some("this FMU has no clocks"),
            OtherInterface => Some("this is a Co-Simulation instance"),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_function_is_legal_in_the_fatal_state_and_after_an_error_what_is_legal_in_terminated() {
        use Function3::*;
        let all = [
            SetDebugLogging,
            EnterInitializationMode,
            ExitInitializationMode,
            Terminate,
            Reset,
            GetValues,
            SetValues,
            GetFMUState,
            SetFMUState,
            FreeFMUState,
            SerializeFMUState,
            Derivatives,
            VariableDependencies,
            EnterConfigurationMode,
            ExitConfigurationMode,
            EventMode,
            Clocks,
            OtherInterface,
            GetOutputDerivatives,
            DoStep,
        ];
        for f in all {
            assert!(!f.allowed_in(State::Fatal), "{f:?}");
            assert_eq!(f.allowed() == 0, f.never_reason().is_some(), "{f:?}");
        }
        for f in all {
            assert_eq!(
                f.allowed_in(State::Error),
                f.allowed_in(State::Terminated),
                "{f:?}"
            );
        }
        assert!(GetValues.allowed_in(State::Error) && GetValues.allowed_in(State::Instantiated));
        assert!(!DoStep.allowed_in(State::Error) && !Terminate.allowed_in(State::Error));
    }
}
