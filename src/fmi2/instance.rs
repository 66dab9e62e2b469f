//! One FMU instance: the FMI 2.0 state machine (`calls`) around a `Component`, its logger,
//! and the mapping of the model's errors to statuses: a step refused before it ran is
//! fmi2Discard (the instance stays usable), every other failure fmi2Error.

use super::calls::{allowed, Call, State};
use super::fmu_state::{self, SavedState};
use super::logger::{Category, Logger};
use super::types::*;
use crate::component::Component;
use crate::error::Error;
use crate::interface::{Causality, ValueType};

pub struct Instance {
    pub logger: Logger,
    /// The interface fingerprint, checked in serialized states.
    pub guid: String,
    pub state: State,
    component: Component,
    stop_time: Option<f64>,
    /// The last step refused before it ran: (communication point, step size). A master that
    /// repeats it unchanged (no value set in between) gets fmi2Error, so that none retries it
    /// forever (fmpy's simulate_fmu does after fmi2Discard). Nothing was computed: the instance
    /// stays at its time and takes a shorter step or new inputs, though the standard lets the
    /// master end the run after fmi2Error.
    refused: Option<(f64, f64)>,
    /// Where the step now running, or the step that failed (fmi2Error from DoStep, or a panic
    /// inside it), began: fmi2LastSuccessfulTime then, wherever inside the step the integration
    /// stopped.
    unfinished_step_from: Option<f64>,
}

/// What a co-simulation master can do when the gears show a run that real gears would not
/// make: appended to those warnings and errors of a step.
const COUPLING_ADVICE: &str = "If a master couples this FMU to another through a port: the communication step such a coupling allows follows from the damping of the port shaft at the cut and the inertias at both of its ends, and is far shorter when the master exchanges the values in parallel than when it steps the FMUs in turn (docs/co-simulation.md, section 4)";

/// Relative tolerance on the master's communication point against the instance's time.
const TIME_TOLERANCE: f64 = 1e-9;

impl Instance {
    pub fn new(logger: Logger, component: Component) -> Instance {
        Instance { guid: component.guid(), logger, state: State::Instantiated, component, stop_time: None, refused: None, unfinished_step_from: None }
    }

    pub fn component(&self) -> &Component {
        &self.component
    }

    /// Logs a refusal and returns fmi2Error.
    pub fn error(&self, message: &str) -> Fmi2Status {
        self.logger.error(message)
    }

    /// Logs each piece of advice as a warning and returns fmi2OK: advice tells the user about
    /// the physics; it is no status of the call, which did all it was asked (strict masters such
    /// as OMSimulator end a run on any status but fmi2OK).
    fn advise(&self, advice: &[String]) -> Fmi2Status {
        for a in advice {
            self.logger.log(Fmi2Status::Warning, Category::Advice, a);
        }
        Fmi2Status::Ok
    }

    pub fn event(&self, message: &str) {
        self.logger.log(Fmi2Status::Ok, Category::Events, message);
    }

    /// Refuses a call made in a state where the standard does not allow it.
    pub fn require(&self, call: Call, name: &str) -> Result<(), Fmi2Status> {
        let states = allowed(call);
        if states.contains(&self.state) {
            Ok(())
        } else {
            Err(self.error(&format!("{name} is not allowed in state {:?} (allowed: {states:?})", self.state)))
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Fmi2Status {
        if let Err(s) = self.require(Call::SetDebugLogging, "fmi2SetDebugLogging") {
            return s;
        }
        match self.logger.switch(on, categories) {
            Ok(()) => Fmi2Status::Ok,
            Err(unknown) => {
                let known: Vec<&str> = super::logger::CATEGORIES.iter().map(|(_, n, _)| *n).collect();
                self.error(&format!("fmi2SetDebugLogging: unknown log category '{unknown}' (categories: {})", known.join(", ")))
            }
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> Fmi2Status {
        if let Err(s) = self.require(Call::SetupExperiment, "fmi2SetupExperiment") {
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
        self.component.set_start_time(start_time);
        self.stop_time = stop_time;
        // The master's tolerance governs the integrator (a later fmi2SetReal of
        // solver.tolerance overrides it); without one, the train file's.
        match tolerance.map(|t| (t, self.component.use_tolerance(t))) {
            Some((asked, (taken, true))) => self.advise(&[format!(
                "fmi2SetupExperiment: tolerance = {asked} lies outside the integrator's range of solver.tolerance: the relative tolerance is {taken}"
            )]),
            Some((_, (taken, false))) => {
                self.event(&format!("fmi2SetupExperiment: the integrator's relative tolerance is the master's, {taken}"));
                Fmi2Status::Ok
            }
            None => {
                self.event(&format!(
                    "fmi2SetupExperiment: no tolerance given: the integrator's relative tolerance is solver.tolerance = {}",
                    self.component.model().solver.tolerance
                ));
                Fmi2Status::Ok
            }
        }
    }

    pub fn enter_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(Call::EnterInitializationMode, "fmi2EnterInitializationMode") {
            return s;
        }
        self.state = State::InitializationMode;
        Fmi2Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(Call::ExitInitializationMode, "fmi2ExitInitializationMode") {
            return s;
        }
        match self.component.start() {
            Ok(()) => {
                self.state = State::StepComplete;
                self.event(&format!("initialization done; the integrator's relative tolerance is {}", self.component.model().solver.tolerance));
                let warnings: Vec<String> = self.component.warnings().iter().map(|w| format!("fmi2ExitInitializationMode: {w}")).collect();
                self.advise(&warnings)
            }
            Err(e) => self.error(&format!("fmi2ExitInitializationMode: the parameters and inputs do not form a valid gear train: {e}")),
        }
    }

    pub fn terminate(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(Call::Terminate, "fmi2Terminate") {
            return s;
        }
        self.state = State::Terminated;
        Fmi2Status::Ok
    }

    pub fn reset(&mut self) -> Fmi2Status {
        if let Err(s) = self.require(Call::Reset, "fmi2Reset") {
            return s;
        }
        self.component.reset();
        self.stop_time = None;
        self.refused = None;
        self.unfinished_step_from = None;
        self.state = State::Instantiated;
        Fmi2Status::Ok
    }

    /// Reads variables of one type; `store(i, value)` receives each value.
    pub fn get(&mut self, call: &str, value_type: ValueType, vrs: &[u32], store: &mut dyn FnMut(usize, f64)) -> Fmi2Status {
        if let Err(s) = self.require(Call::Get, call) {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            if let Err(s) = self.check_type(call, vr, value_type) {
                return s;
            }
            match self.component.get(vr) {
                Ok(v) => store(i, v),
                Err(e) => return self.error(&format!("{call}: {e}")),
            }
        }
        Fmi2Status::Ok
    }

    pub fn set(&mut self, call: &str, value_type: ValueType, vrs: &[u32], values: &dyn Fn(usize) -> f64) -> Fmi2Status {
        if let Err(s) = self.require(Call::Set, call) {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            if let Err(s) = self.check_type(call, vr, value_type) {
                return s;
            }
            let v = self.component.variable(vr).expect("checked");
            // The state machine's rule; what a variable admits at all is the component's.
            if v.causality == Causality::Parameter && !matches!(self.state, State::Instantiated | State::InitializationMode) {
                return self.error(&format!("{call}: {} is a fixed parameter and cannot be set after initialization", v.name));
            }
            if let Err(e) = self.component.set(vr, values(i)) {
                return self.error(&format!("{call}: {e}"));
            }
            // New inputs make a refused step a new request.
            self.refused = None;
        }
        Fmi2Status::Ok
    }

    fn check_type(&self, call: &str, vr: u32, value_type: ValueType) -> Result<(), Fmi2Status> {
        match self.component.variable(vr) {
            Err(e) => Err(self.error(&format!("{call}: {e}"))),
            Ok(v) if v.value_type != value_type => {
                Err(self.error(&format!("{call}: {} (value reference {vr}) is of type {:?}, not {value_type:?}", v.name, v.value_type)))
            }
            Ok(_) => Ok(()),
        }
    }

    pub fn save(&self) -> SavedState {
        SavedState { component: self.component.save(), state: self.state, stop_time: self.stop_time }
    }

    pub fn restore(&mut self, saved: &SavedState) {
        self.component.restore(&saved.component);
        self.state = saved.state;
        self.unfinished_step_from = None;
        self.stop_time = saved.stop_time;
        self.refused = None;
    }

    pub fn serialize(&self, saved: &SavedState) -> Vec<u8> {
        fmu_state::serialize(saved, &self.guid)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<SavedState, Error> {
        fmu_state::deserialize(bytes, &self.guid, &self.component)
    }

    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Fmi2Status {
        if let Err(s) = self.require(Call::SetRealInputDerivatives, "fmi2SetRealInputDerivatives") {
            return s;
        }
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            if order != 1 {
                return self.error(&format!(
                    "fmi2SetRealInputDerivatives: derivative order {order} refused for value reference {vr}: this FMU interpolates inputs to first order"
                ));
            }
            if let Err(e) = self.component.set_input_rate(vr, value) {
                return self.error(&format!("fmi2SetRealInputDerivatives: {e}"));
            }
            self.refused = None;
        }
        Fmi2Status::Ok
    }

    /// First derivatives of outputs (order 1, maxOutputDerivativeOrder) at the current time.
    pub fn get_output_derivatives(&mut self, vrs: &[u32], orders: &[i32], store: &mut dyn FnMut(usize, f64)) -> Fmi2Status {
        const CALL: &str = "fmi2GetRealOutputDerivatives";
        if let Err(s) = self.require(Call::GetRealOutputDerivatives, CALL) {
            return s;
        }
        for (i, (&vr, &order)) in vrs.iter().zip(orders).enumerate() {
            if order != 1 {
                return self.error(&format!(
                    "{CALL}: derivative order {order} refused for value reference {vr}: this FMU gives first derivatives (maxOutputDerivativeOrder = 1)"
                ));
            }
            if let Err(s) = self.check_type(CALL, vr, ValueType::Real) {
                return s;
            }
            match self.component.output_rate(vr) {
                Ok(rate) => store(i, rate),
                Err(e) => return self.error(&format!("{CALL}: {e}")),
            }
        }
        Fmi2Status::Ok
    }

    /// The time up to which the last step computed: the instance's time.
    /// fmi2LastSuccessfulTime: the end of the last communication step that completed (FMI 2.0.4
    /// sec. 4.2.3): the instance's time, which a refused step leaves unchanged, or where the step
    /// that failed (or is running) began.
    pub fn last_successful_time(&self) -> f64 {
        self.unfinished_step_from.unwrap_or_else(|| self.component.time())
    }

    /// fmi2Terminated: whether the slave wants the simulation to end. It does once a step has
    /// failed (the instance can go on only after fmi2Reset or a saved FMU state) or after
    /// fmi2Terminate; never after a refused step, which a shorter one may follow.
    pub fn wants_to_terminate(&self) -> bool {
        matches!(self.state, State::Error | State::Terminated)
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Fmi2Status {
        if let Err(s) = self.require(Call::DoStep, "fmi2DoStep") {
            return s;
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!("fmi2DoStep: communicationStepSize = {h} must be finite and > 0"));
        }
        let time = self.component.time();
        if !current.is_finite() || (current - time).abs() > TIME_TOLERANCE * time.abs().max(1.0) {
            return self.error(&format!("fmi2DoStep: currentCommunicationPoint = {current} does not match the instance's time {time}"));
        }
        let end = current + h;
        if let Some(stop) = self.stop_time {
            if end > stop + TIME_TOLERANCE * stop.abs().max(1.0) {
                return self.error(&format!("fmi2DoStep: the step to {end} s goes beyond stopTime = {stop} s"));
            }
        }
        self.unfinished_step_from = Some(time);
        let result = self.component.step(end - time);
        if !matches!(&result, Err(e) if !e.refuses_step()) {
            self.unfinished_step_from = None;
        }
        match result {
            Ok(warnings) => {
                self.refused = None;
                let advice = |w: &crate::simulation::StepWarning| if w.from_inputs { format!(". {COUPLING_ADVICE}") } else { String::new() };
                let warnings: Vec<String> = warnings.iter().map(|w| format!("fmi2DoStep from t = {time} s: {}{}", w.message, advice(w))).collect();
                self.advise(&warnings)
            }
            Err(e) if e.refuses_step() && self.refused == Some((current, h)) => self.error(&format!(
                "fmi2DoStep from t = {time} s: {e}; this step was refused before (fmi2Discard) and is repeated unchanged: nothing was computed, the instance is still at t = {time} s"
            )),
            Err(e) if e.refuses_step() => {
                self.refused = Some((current, h));
                let next = if matches!(e, Error::PortSpeeds { .. }) { "port speeds the ratios allow" } else { "a shorter step" };
                self.logger.discard(&format!("fmi2DoStep from t = {time} s: {e} (refused before it ran: fmi2LastSuccessfulTime is {time} s and {next} may follow)"))
            }
            Err(e) => {
                let advice = if matches!(e, Error::Diverged { mesh: Some(_), .. }) { format!(". {COUPLING_ADVICE}") } else { String::new() };
                self.error(&format!("fmi2DoStep from t = {time} s: {e}{advice}"))
            }
        }
    }
}
