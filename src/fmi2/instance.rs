//! One FMU instance: the FMI 2.0 state machine around a `Model`, and its logger.

use super::state::{self, SavedState};
use super::types::*;
use crate::interface::{Causality, ValueType};
use crate::model::Model;
use crate::train::Train;
use std::ffi::CString;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// A step failed (fmi2Error from DoStep, or a panic): only Get*, Reset and FreeInstance.
    Error,
    Terminated,
}

/// The log categories declared in modelDescription.xml.
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    ("logEvents", "lifecycle and step events"),
    ("logStatusWarning", "calls that returned fmi2Warning"),
    ("logStatusError", "calls that returned fmi2Error, with the reason"),
    ("logStatusFatal", "calls that returned fmi2Fatal"),
    ("logAll", "everything"),
];

/// The master's logger with the instance name and the categories switched on.
pub struct Logger {
    name: CString,
    callback: Fmi2CallbackLogger,
    environment: Fmi2ComponentEnvironment,
    /// Categories on, per LOG_CATEGORIES; errors are logged whatever the setting.
    categories: [bool; 5],
}

impl Logger {
    pub fn new(name: &str, callbacks: Option<&Fmi2CallbackFunctions>, logging_on: bool) -> Logger {
        Logger {
            name: CString::new(name.replace('\0', "")).expect("nul bytes removed"),
            callback: callbacks.and_then(|c| c.logger),
            environment: callbacks.map_or(std::ptr::null_mut(), |c| c.component_environment),
            categories: [logging_on; 5],
        }
    }

    /// Sends one message through the master's logger ("%s" format, the master's environment).
    pub fn log(&self, status: Fmi2Status, category: &str, message: &str) {
        let Some(callback) = self.callback else { return };
        let index = LOG_CATEGORIES.iter().position(|(c, _)| *c == category).unwrap_or(4);
        let always = matches!(status, Fmi2Status::Error | Fmi2Status::Fatal);
        if !(always || self.categories[index] || self.categories[4]) {
            return;
        }
        let category = CString::new(category).expect("static category names");
        let message = CString::new(message.replace('\0', " ")).expect("nul bytes removed");
        // SAFETY: the master's logger, called with a "%s" format and one C string argument.
        unsafe { callback(self.environment, self.name.as_ptr(), status, category.as_ptr(), c"%s".as_ptr(), message.as_ptr()) };
    }

    pub fn error(&self, message: &str) -> Fmi2Status {
        self.log(Fmi2Status::Error, "logStatusError", message);
        Fmi2Status::Error
    }
}

pub struct Instance {
    pub logger: Logger,
    /// The interface fingerprint, checked in serialized states.
    pub guid: String,
    pub state: State,
    /// The train as loaded, for fmi2Reset.
    original: Train,
    pub model: Model,
    stop_time: Option<f64>,
}

/// Relative tolerance on the master's communication point against the instance's time.
const TIME_TOLERANCE: f64 = 1e-9;

impl Instance {
    pub fn new(logger: Logger, train: Train) -> Instance {
        let model = Model::new(train.clone());
        Instance { guid: crate::interface::guid(model.train(), model.variables()), logger, state: State::Instantiated, model, original: train, stop_time: None }
    }

    /// Logs a refusal and returns fmi2Error.
    pub fn error(&self, message: &str) -> Fmi2Status {
        self.logger.error(message)
    }

    pub fn event(&self, message: &str) {
        self.logger.log(Fmi2Status::Ok, "logEvents", message);
    }

    /// Refuses a call made in a state where the standard does not allow it.
    pub fn require(&self, call: &str, allowed: &[State]) -> Result<(), Fmi2Status> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            Err(self.error(&format!("{call} is not allowed in state {:?} (allowed: {allowed:?})", self.state)))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Fmi2Status {
        if categories.is_empty() {
            self.logger.categories = [on; 5];
            return Fmi2Status::Ok;
        }
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(name, _)| name == c) {
                Some(i) => self.logger.categories[i] = on,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return self.error(&format!("fmi2SetDebugLogging: unknown log category '{c}' (categories: {})", known.join(", ")));
                }
            }
        }
        Fmi2Status::Ok
    }

    pub fn setup_experiment(&mut self, start_time: f64, stop_time: Option<f64>) -> Fmi2Status {
        if let Err(s) = self.require("fmi2SetupExperiment", &[State::Instantiated]) {
            return s;
        }
        if !start_time.is_finite() {
            return self.error(&format!("fmi2SetupExperiment: startTime = {start_time} must be finite"));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return self.error(&format!("fmi2SetupExperiment: stopTime = {stop} must be finite and >= startTime = {start_time}"));
            }
        }
        self.model.set_start_time(start_time);
        self.stop_time = stop_time;
        Fmi2Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.require("fmi2EnterInitializationMode", &[State::Instantiated]) {
            return s;
        }
        self.state = State::InitializationMode;
        Fmi2Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.require("fmi2ExitInitializationMode", &[State::InitializationMode]) {
            return s;
        }
        match self.model.prepare() {
            Ok(_) => {
                self.state = State::StepComplete;
                self.event("initialization done");
                Fmi2Status::Ok
            }
            Err(e) => self.error(&format!("fmi2ExitInitializationMode: {e}")),
        }
    }

    pub fn terminate(&mut self) -> Fmi2Status {
        if let Err(s) = self.require("fmi2Terminate", &[State::StepComplete, State::Error]) {
            return s;
        }
        self.state = State::Terminated;
        Fmi2Status::Ok
    }

    pub fn reset(&mut self) -> Fmi2Status {
        self.model = Model::new(self.original.clone());
        self.stop_time = None;
        self.state = State::Instantiated;
        Fmi2Status::Ok
    }

    const GET_STATES: [State; 4] = [State::InitializationMode, State::StepComplete, State::Error, State::Terminated];
    const SET_STATES: [State; 3] = [State::Instantiated, State::InitializationMode, State::StepComplete];

    /// Reads variables of one type; `store(i, value)` receives each value.
    pub fn get(&mut self, call: &str, value_type: ValueType, vrs: &[u32], store: &mut dyn FnMut(usize, f64)) -> Fmi2Status {
        if let Err(s) = self.require(call, &Self::GET_STATES) {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            if let Err(s) = self.check_type(call, vr, value_type) {
                return s;
            }
            match self.model.get(vr) {
                Ok(v) => store(i, v),
                Err(e) => return self.error(&format!("{call}: {e}")),
            }
        }
        Fmi2Status::Ok
    }

    pub fn set(&mut self, call: &str, value_type: ValueType, vrs: &[u32], values: &dyn Fn(usize) -> f64) -> Fmi2Status {
        if let Err(s) = self.require(call, &Self::SET_STATES) {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            if let Err(s) = self.check_type(call, vr, value_type) {
                return s;
            }
            let v = self.model.variable(vr).expect("checked");
            match (v.causality, self.state) {
                (Causality::Input, _) | (Causality::Parameter, State::Instantiated | State::InitializationMode) => {}
                (Causality::Parameter, _) => {
                    return self.error(&format!("{call}: {} is a fixed parameter and cannot be set after initialization", v.name));
                }
                _ => return self.error(&format!("{call}: {} is {:?} and cannot be set", v.name, v.causality)),
            }
            if let Err(e) = self.model.set(vr, values(i)) {
                return self.error(&format!("{call}: {e}"));
            }
        }
        Fmi2Status::Ok
    }

    fn check_type(&self, call: &str, vr: u32, value_type: ValueType) -> Result<(), Fmi2Status> {
        match self.model.variable(vr) {
            None => Err(self.error(&format!("{call}: unknown value reference {vr} (this model has {} variables)", self.model.variables().len()))),
            Some(v) if v.value_type != value_type => {
                Err(self.error(&format!("{call}: {} (value reference {vr}) is of type {:?}, not {value_type:?}", v.name, v.value_type)))
            }
            Some(_) => Ok(()),
        }
    }

    pub fn save(&self) -> SavedState {
        SavedState { model: self.model.clone(), state: self.state, stop_time: self.stop_time }
    }

    pub fn restore(&mut self, saved: &SavedState) {
        self.model = saved.model.clone();
        self.state = saved.state;
        self.stop_time = saved.stop_time;
    }

    pub fn serialize(&self, saved: &SavedState) -> Vec<u8> {
        state::serialize(saved, &self.guid)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<SavedState, String> {
        state::deserialize(bytes, &self.guid, &Model::new(self.original.clone()))
    }

    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Fmi2Status {
        if let Err(s) = self.require("fmi2SetRealInputDerivatives", &Self::SET_STATES) {
            return s;
        }
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            if order != 1 {
                return self.error(&format!(
                    "fmi2SetRealInputDerivatives: derivative order {order} refused for value reference {vr}: this FMU interpolates inputs to first order"
                ));
            }
            if let Err(e) = self.model.set_input_rate(vr, value) {
                return self.error(&format!("fmi2SetRealInputDerivatives: {e}"));
            }
        }
        Fmi2Status::Ok
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Fmi2Status {
        if let Err(s) = self.require("fmi2DoStep", &[State::StepComplete]) {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!("fmi2DoStep: communicationStepSize = {h} must be finite and > 0"));
        }
        let time = self.model.time();
        if !current.is_finite() || (current - time).abs() > TIME_TOLERANCE * time.abs().max(1.0) {
            return self.error(&format!("fmi2DoStep: currentCommunicationPoint = {current} does not match the instance's time {time}"));
        }
        let end = current + h;
        if let Some(stop) = self.stop_time {
            if end > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.error(&format!("fmi2DoStep: the step to {end} s goes beyond stopTime = {stop} s"));
            }
        }
        match self.model.step(end - time) {
            Ok(()) => Fmi2Status::Ok,
            Err(e) => {
                self.state = State::Error;
                self.error(&format!("fmi2DoStep from t = {time} s: {e}"))
            }
        }
    }
}
