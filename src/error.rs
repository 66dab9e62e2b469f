//! The one error type of the model's paths: reading a gear-train file, resolving and assembling
//! it, setting and getting values, stepping. Each variant names the thing and the bound; the FMI
//! layer maps them to statuses (`Error::refuses_step`: fmi2Discard, the rest fmi2Error).

use crate::units::Bound;
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A gear-train file or a table it names cannot be read.
    Read { file: String, message: String },
    /// The file is no TOML or does not fit the schema of a gear-train file.
    Syntax { file: String, message: String },
    /// An entry of the gear train breaks a rule: a name, a reference, a bound, the geometry or
    /// the kinematics. `file` is None for parameters set at the interface.
    InvalidTrain { file: Option<String>, entry: String, message: String },
    /// A value reference the model does not have.
    UnknownVariable { reference: u32, count: usize },
    /// A value outside its variable's bound, or not finite, or not whole for an Integer.
    Value { variable: String, value: f64, rule: ValueRule },
    /// A variable that cannot be set (an output, a calculated parameter, a fixed parameter after
    /// initialization) or that takes no derivative (not an input).
    NotSettable { variable: String, reason: String },
    /// An output derivative asked of a variable that has none.
    NoDerivative { variable: String, reason: String },
    /// A calculated value or an output that needs the model built, which failed.
    CannotCompute { variable: String, cause: Box<Error> },
    /// Speed-driven ports prescribe speeds that the gear ratios do not allow.
    PortSpeeds { port: String, message: String },
    /// A communication step that needs more internal steps than `limit`: refused before it runs.
    StepTooLong { step: f64, internal_step: f64, limit: f64 },
    /// A communication step that meets more stiffness jumps than `limit`: refused before it runs.
    TooManyJumps { step: f64, jumps: f64, limit: usize },
    /// A step whose stiffness jumps took more integration segments than their count before the
    /// step allowed (a free train that sped up, or the vibration moving the mesh phases far
    /// beyond the rotation's): refused, the run back where the step began.
    JumpsBeyondEstimate { time: f64, segments: usize },
    /// The run grew without bound (in `mesh` where a mesh showed it) or the integration failed.
    Diverged { time: f64, mesh: Option<String>, reason: String },
    /// A saved or serialized FMU state that this model cannot take.
    SavedState { reason: String },
}

/// What a refused value broke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ValueRule {
    Finite,
    Within(Bound),
    Integer,
}

impl ValueRule {
    /// The rule a value breaks, if any: finite, within its bound, whole for an integer. The one
    /// check of a number wherever one arrives (the file, fmi2Set, a serialized state).
    pub fn broken_by(value: f64, bound: Bound, integer: bool) -> Option<ValueRule> {
        if !value.is_finite() {
            Some(ValueRule::Finite)
        } else if !bound.admits(value) {
            Some(ValueRule::Within(bound))
        } else if integer && value.fract() != 0.0 {
            Some(ValueRule::Integer)
        } else {
            None
        }
    }
}

impl Error {
    pub fn invalid(entry: impl Into<String>, message: impl Into<String>) -> Error {
        Error::InvalidTrain { file: None, entry: entry.into(), message: message.into() }
    }

    /// Attaches the file name to an error found in a file's entries (an error that names its
    /// file, a table's, keeps it).
    pub fn in_file(self, origin: &str) -> Error {
        match self {
            Error::InvalidTrain { file: None, entry, message } => Error::InvalidTrain { file: Some(origin.to_string()), entry, message },
            // A file whose start speeds the ratios do not allow: refused as the file's.
            Error::PortSpeeds { port, message } => Error::InvalidTrain { file: Some(origin.to_string()), entry: format!("port '{port}'"), message },
            other => other,
        }
    }

    /// A communication step refused before it ran: nothing changed, and a shorter step or other
    /// inputs may be taken (fmi2Discard).
    pub fn refuses_step(&self) -> bool {
        matches!(self, Error::PortSpeeds { .. } | Error::StepTooLong { .. } | Error::TooManyJumps { .. } | Error::JumpsBeyondEstimate { .. })
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Read { file, message } => write!(f, "{file}: cannot read: {message}"),
            Error::Syntax { file, message } => write!(f, "{file}: {}", message.trim_end()),
            Error::InvalidTrain { file: Some(file), entry, message } => write!(f, "{file}: {entry}: {message}"),
            Error::InvalidTrain { file: None, entry, message } => write!(f, "{entry}: {message}"),
            Error::UnknownVariable { reference, count } => write!(f, "unknown value reference {reference} (this model has {count} variables)"),
            Error::Value { variable, value, rule: ValueRule::Finite } => write!(f, "{variable} = {value} refused: the value must be finite"),
            Error::Value { variable, value, rule: ValueRule::Within(bound) } => write!(f, "{variable} = {value} refused: the value must be {bound}"),
            Error::Value { variable, value, rule: ValueRule::Integer } => write!(f, "{variable} = {value} refused: the value must be an integer"),
            Error::NotSettable { variable, reason } => write!(f, "{variable} {reason}"),
            Error::NoDerivative { variable, reason } => write!(f, "{variable}: no derivative: it {reason}"),
            Error::CannotCompute { variable, cause } => write!(f, "{variable} cannot be computed: {cause}"),
            Error::PortSpeeds { port, message } => write!(f, "port '{port}': {message}"),
            Error::StepTooLong { step, internal_step, limit } => write!(
                f,
                "a step of {step} s needs over {limit:e} internal steps (the dynamics need steps below {internal_step:.3e} s): use shorter communication steps"
            ),
            Error::TooManyJumps { step, jumps, limit } => {
                write!(f, "a step of {step} s meets about {jumps:.0} stiffness jumps, over {limit}: use shorter communication steps")
            }
            Error::JumpsBeyondEstimate { time, segments } => write!(
                f,
                "by t = {time} s the stiffness jumps of this step needed over {segments} integration segments, more than their count before the step allowed (the train sped up, or its vibration moved the mesh phases far beyond the rotation): nothing was kept; use shorter communication steps"
            ),
            Error::Diverged { time, mesh: Some(mesh), reason } => write!(f, "the run left the model's range at t = {time} s: mesh '{mesh}': {reason}"),
            Error::Diverged { time, mesh: None, reason } => write!(f, "integration failed at t = {time} s: {reason}"),
            Error::SavedState { reason } => write!(f, "{reason}"),
        }
    }
}

impl std::error::Error for Error {}

pub type Result<T> = std::result::Result<T, Error>;
