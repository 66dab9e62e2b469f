//! The FMI 2.0 Co-Simulation state machine: the states of an instance and, in one table, the
//! states each call is allowed in (FMI 2.0.4 sec. 4.2.3). A call in another state is refused
//! with fmi2Error and the states it needs named.

/// The states of an instance. A step refused before it ran (fmi2Discard) leaves it in
/// `StepComplete`: nothing was computed, and the master may take a shorter step. FMI 2.0 puts
/// an instance after fmi2Discard into stepFailed, where only Get*, fmi2GetStatus, Terminate,
/// Reset and FMU states are allowed; this FMU is more lenient (a step refused before it runs
/// leaves nothing to fail), and every call a stepFailed instance allows is allowed here too.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// A call returned fmi2Error (any call, in any state; or a panic): Get*, Terminate, Reset,
    /// FMU states.
    Error,
    Terminated,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    GetStatus,
    FmuState,
}

use State::*;

const ANY: &[State] = &[Instantiated, InitializationMode, StepComplete, Error, Terminated];

/// The states each call is allowed in.
const ALLOWED: [(Call, &[State]); 13] = [
    (Call::SetDebugLogging, ANY),
    (Call::SetupExperiment, &[Instantiated]),
    (Call::EnterInitializationMode, &[Instantiated]),
    (Call::ExitInitializationMode, &[InitializationMode]),
    (Call::Terminate, &[StepComplete, Error]),
    (Call::Reset, ANY),
    (Call::Get, &[InitializationMode, StepComplete, Error, Terminated]),
    (Call::Set, &[Instantiated, InitializationMode, StepComplete]),
    (Call::SetRealInputDerivatives, &[Instantiated, InitializationMode, StepComplete]),
    (Call::GetRealOutputDerivatives, &[StepComplete, Error, Terminated]),
    (Call::DoStep, &[StepComplete]),
    (Call::GetStatus, &[StepComplete, Error, Terminated]),
    (Call::FmuState, ANY),
];

/// The states a call is allowed in.
pub fn allowed(call: Call) -> &'static [State] {
    ALLOWED.iter().find(|(c, _)| *c == call).map(|(_, states)| *states).expect("every call is in the table")
}
