//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 section 4.2.4).

use serde::{Deserialize, Serialize};

/// States an instance can be in (StartEnd is "no instance", so it is not represented).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::StepComplete => "StepComplete",
            Phase::StepFailed => "StepFailed",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
        }
    }

    #[inline]
    fn bit(self) -> u8 {
        1 << (self as u8)
    }

    #[inline]
    pub fn is_in(self, set: Phases) -> bool {
        set.0 & self.bit() != 0
    }
}

/// A set of phases in which a function may be called.
#[derive(Clone, Copy, Debug)]
pub struct Phases(u8);

const fn bits(list: &[Phase]) -> Phases {
    let mut b = 0u8;
    let mut i = 0;
    while i < list.len() {
        b |= 1 << (list[i] as u8);
        i += 1;
    }
    Phases(b)
}

use Phase::*;

/// Every phase but Fatal.
pub const ANY: Phases = bits(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
pub const INSTANTIATED: Phases = bits(&[Instantiated]);
pub const INIT_MODE: Phases = bits(&[InitializationMode]);
pub const STEP_COMPLETE: Phases = bits(&[StepComplete]);
/// fmi2SetReal etc.
pub const SETTABLE: Phases = bits(&[Instantiated, InitializationMode, StepComplete]);
/// fmi2GetReal etc., fmi2GetDirectionalDerivative.
pub const READABLE: Phases = bits(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
/// fmi2GetRealOutputDerivatives.
pub const AFTER_INIT: Phases = bits(&[StepComplete, StepFailed, Terminated, Error]);
/// fmi2Terminate.
pub const TERMINABLE: Phases = bits(&[StepComplete, StepFailed]);
/// fmi2GetStatus and friends.
pub const STATUS: Phases = bits(&[StepComplete, StepFailed, Terminated]);
/// fmi2Reset, FMU-state functions, fmi2SetDebugLogging.
pub const RESETTABLE: Phases = ANY;
