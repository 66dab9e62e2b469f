//! A gear-train model behind the FMU interface: the parameters (a resolved `Model`), the
//! inputs, the variable table and the running `Simulation`, addressed by value reference. The
//! FMI layer drives it; it knows the FMI state machine no more than the physics does.
//!
//! The parameters and the assembled equations are shared (`Arc`) with the FMU states taken of
//! it; a state is the run state and the inputs beside those, not a copy of them.

use crate::error::{Error, Result, ValueRule};
use crate::interface::{self, Binding, Causality, ValueType, Variable};
use crate::model::parameters::{info_of, Owner, Presence, SOLVER_TOLERANCE};
use crate::model::Model;
use crate::simulation::{Equations, RunState, Simulation, StepWarning};
use crate::snapshot::Reader;
use std::sync::Arc;

pub struct Component {
    /// The model as its file resolved it: for a reset, and the base of serialized states.
    original: Arc<Model>,
    /// The current parameters.
    model: Arc<Model>,
    variables: Arc<[Variable]>,
    /// The assembled equations of `model`; None after a parameter changed.
    equations: Option<Arc<Equations>>,
    /// The inputs of every port and their rates, SI, until the simulation takes them over.
    inputs: Vec<f64>,
    input_rates: Vec<f64>,
    /// Built from the current parameters and inputs and initialised at `start_time`; None
    /// when a parameter or an input changed before the first step.
    simulation: Option<Simulation>,
    /// What the static start of the simulation found unusual.
    start_warnings: Vec<String>,
    start_time: f64,
    /// Whether the static start is frozen (fmi2ExitInitializationMode): inputs then act from
    /// the next step on instead of starting the run again.
    started: bool,
}

/// A saved component: shared parameters and equations, and the inputs and run state.
#[derive(Clone)]
pub struct ComponentState {
    model: Arc<Model>,
    equations: Option<Arc<Equations>>,
    inputs: Vec<f64>,
    input_rates: Vec<f64>,
    start_time: f64,
    started: bool,
    run: Option<RunState>,
}

impl Component {
    /// A component of a resolved model; refuses one that does not assemble.
    pub fn new(model: Model) -> Result<Component> {
        let equations = Arc::new(Equations::new(&model)?);
        let variables: Arc<[Variable]> = interface::variables(&model, &equations).into();
        let model = Arc::new(model);
        Ok(Component::with(model.clone(), model, variables, Some(equations)))
    }

    /// The component of a gear-train file; every refusal names the file.
    pub fn from_file(path: &std::path::Path) -> Result<Component> {
        Model::from_file(path).and_then(Component::new).map_err(|e| e.in_file(&path.display().to_string()))
    }

    fn with(original: Arc<Model>, model: Arc<Model>, variables: Arc<[Variable]>, equations: Option<Arc<Equations>>) -> Component {
        let inputs: Vec<f64> = model.ports.values().map(|p| p.start_input()).collect();
        let input_rates = vec![0.0; inputs.len()];
        Component { original, model, variables, equations, inputs, input_rates, simulation: None, start_warnings: Vec::new(), start_time: 0.0, started: false }
    }

    /// A component of the same parameters, equations, inputs and start time whose static start
    /// is yet to be taken: what probes the start at other inputs works on.
    pub fn before_start(&self) -> Component {
        let mut c = Component::with(self.original.clone(), self.model.clone(), self.variables.clone(), self.equations.clone());
        c.inputs.clone_from(&self.inputs);
        c.input_rates.clone_from(&self.input_rates);
        c.start_time = self.start_time;
        c
    }

    /// The component as it was made: parameters, inputs and time of its file.
    pub fn reset(&mut self) {
        // The equations stay those of the file when only the integrator's settings changed, and
        // no run adapted them (modes at another speed, grids about a load).
        let same_train = *self.original == Model { solver: self.original.solver, ..(*self.model).clone() };
        let equations = same_train.then(|| self.equations.clone()).flatten().filter(|e| !e.is_adapted(&self.original));
        *self = Component::with(self.original.clone(), self.original.clone(), self.variables.clone(), equations);
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    pub fn variable(&self, vr: u32) -> Result<&Variable> {
        self.variables.get(vr as usize).ok_or(Error::UnknownVariable { reference: vr, count: self.variables.len() })
    }

    /// The interface fingerprint of modelDescription.xml.
    pub fn guid(&self) -> String {
        interface::guid(&self.model, &self.variables)
    }

    /// The integrator's relative tolerance from the master (fmi2SetupExperiment), within the
    /// bound of the `solver.tolerance` parameter: the tolerance taken, and whether the bound
    /// changed it.
    pub fn use_tolerance(&mut self, tolerance: f64) -> (f64, bool) {
        let p = SOLVER_TOLERANCE;
        let bound = info_of(p).bound();
        let taken = if tolerance.is_finite() { tolerance.clamp(bound.0, bound.1) } else { self.model.solver.tolerance };
        if taken != self.model.solver.tolerance {
            Arc::make_mut(&mut self.model).set_parameter(p, taken);
            self.simulation = None;
        }
        (taken, taken != tolerance)
    }

    pub fn set_start_time(&mut self, t0: f64) {
        self.start_time = t0;
        self.simulation = None;
    }

    /// The assembled equations of the current parameters.
    pub fn equations(&mut self) -> Result<&Arc<Equations>> {
        if self.equations.is_none() {
            self.equations = Some(Arc::new(Equations::new(&self.model)?));
        }
        Ok(self.equations.as_ref().expect("just built"))
    }

    /// The static start at the parameters and inputs set so far, frozen: inputs set from here
    /// on act from the next step on (as after a step), and the outputs now follow no input.
    pub fn start(&mut self) -> Result<()> {
        self.prepare()?;
        self.started = true;
        Ok(())
    }

    /// Builds and initialises the simulation if parameters or inputs changed since.
    pub fn prepare(&mut self) -> Result<&mut Simulation> {
        if self.simulation.is_none() {
            // The modes of spinning bodies that tilt at the speed the run starts from.
            let equations = self.equations()?.clone();
            let reference = equations.assembly.kinematics.reference_port;
            let speed = match self.model.ports.values().nth(reference).map(|p| p.drive) {
                Some(crate::train::Drive::Speed) => self.inputs[reference],
                _ => equations.mode_speed,
            };
            if equations.assembly.spins() && speed != equations.mode_speed {
                self.equations = Some(Arc::new(equations.at_speed(&self.model, speed)));
            }
            let mut sim = Simulation::of(self.equations()?.clone(), self.model.solver);
            for (p, (&value, &rate)) in self.inputs.iter().zip(&self.input_rates).enumerate() {
                sim.set_port_input(p, value);
                sim.set_port_input_rate(p, rate);
            }
            self.start_warnings = sim.initialize(self.start_time)?;
            // The start may have solved a tilting flanks mesh's grid again about its load.
            self.equations = Some(sim.equations().clone());
            self.simulation = Some(sim);
        }
        Ok(self.simulation.as_mut().expect("just built"))
    }

    /// What is unusual about the parameters and the static start, though not wrong (the
    /// assembly's plausibility checks and the static contact stresses).
    pub fn warnings(&self) -> Vec<String> {
        let assembly = self.equations.as_ref().map_or(&[][..], |e| &e.assembly.warnings[..]);
        assembly.iter().chain(&self.start_warnings).cloned().collect()
    }

    pub fn time(&self) -> f64 {
        self.simulation.as_ref().map_or(self.start_time, Simulation::time)
    }

    /// One communication step of h, and what it showed that real gears would not do (warnings);
    /// a step refused before it runs (`Error::refuses_step`) leaves everything as it was.
    pub fn step(&mut self, h: f64) -> Result<Vec<StepWarning>> {
        let sim = self.prepare()?;
        sim.step(h)?;
        let warnings = sim.take_warnings();
        self.started = true;
        self.input_rates.iter_mut().for_each(|r| *r = 0.0);
        Ok(warnings)
    }

    /// The value a variable admits: finite, within its bound, whole for an Integer.
    fn check(v: &Variable, value: f64) -> Result<()> {
        match ValueRule::broken_by(value, v.bound, v.value_type == ValueType::Integer) {
            Some(rule) => Err(Error::Value { variable: v.name.clone(), value, rule }),
            None => Ok(()),
        }
    }

    /// Sets a parameter or an input (SI); a refused value changes nothing.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<()> {
        let v = self.variable(vr)?;
        let binding = v.binding;
        match binding {
            Binding::Parameter(p) => {
                Self::check(v, value)?;
                Arc::make_mut(&mut self.model).set_parameter(p, value);
                // The integrator's settings take a new simulation; the rest new equations.
                if p.owner != Owner::Solver {
                    self.equations = None;
                }
                self.simulation = None;
            }
            Binding::PortInput(port) => {
                Self::check(v, value)?;
                self.inputs[port.0] = value;
                match &mut self.simulation {
                    Some(sim) if self.started => sim.set_port_input(port.0, value),
                    _ => self.simulation = None,
                }
            }
            Binding::Output(..) | Binding::Calculated(..) | Binding::Derived(_) => {
                let kind = if v.causality == Causality::Output { "an output" } else { "a calculated parameter" };
                return Err(Error::NotSettable { variable: v.name.clone(), reason: format!("is {kind} and cannot be set") });
            }
        }
        Ok(())
    }

    /// Sets the time derivative of an input over the next step (first order); it holds until
    /// that step, whatever is built in between.
    pub fn set_input_rate(&mut self, vr: u32, rate: f64) -> Result<()> {
        let v = self.variable(vr)?;
        let Binding::PortInput(port) = v.binding else {
            return Err(Error::NotSettable { variable: v.name.clone(), reason: "is not an input: only inputs take derivatives".into() });
        };
        if !rate.is_finite() {
            return Err(Error::Value { variable: format!("the derivative of {}", v.name), value: rate, rule: ValueRule::Finite });
        }
        self.input_rates[port.0] = rate;
        if let Some(sim) = &mut self.simulation {
            sim.set_port_input_rate(port.0, rate);
        }
        Ok(())
    }

    /// The value of any variable (SI); outputs build and initialise the simulation, calculated
    /// parameters the equations.
    pub fn get(&mut self, vr: u32) -> Result<f64> {
        let v = self.variable(vr)?;
        let (binding, name) = (v.binding, v.name.clone());
        let cannot = |cause: Error| Error::CannotCompute { variable: name.clone(), cause: Box::new(cause) };
        match binding {
            Binding::Parameter(p) => match self.model.parameter(p) {
                Presence::Given(value) => Ok(value),
                _ => unreachable!("a parameter variable is given"),
            },
            Binding::PortInput(port) => Ok(self.simulation.as_ref().map_or(self.inputs[port.0], |s| s.port_input(port.0))),
            Binding::Derived(p) => {
                let equations = self.equations().map_err(cannot)?.clone();
                Ok(interface::derived_value(&equations, &self.model, p))
            }
            Binding::Calculated(row, i) => {
                let equations = self.equations().map_err(cannot)?.clone();
                Ok((row.value)(&equations, &self.model, i))
            }
            Binding::Output(row, i) => {
                let sim = self.prepare().map_err(cannot)?;
                Ok((row.value.now)(sim, i))
            }
        }
    }

    /// The first derivative of an output now, SI per second: the ports' angles, speeds and
    /// torques have one.
    pub fn output_rate(&mut self, vr: u32) -> Result<f64> {
        let v = self.variable(vr)?;
        let name = v.name.clone();
        let Binding::Output(row, i) = v.binding else {
            return Err(Error::NoDerivative { variable: name, reason: "is no output".into() });
        };
        let Some(rate) = row.value.rate else {
            return Err(Error::NoDerivative {
                variable: name,
                reason: "has none here: the first derivatives are those of the ports' angle, speed and torque outputs".into(),
            });
        };
        let sim = self.prepare().map_err(|cause| Error::CannotCompute { variable: name, cause: Box::new(cause) })?;
        Ok(rate(sim, i))
    }
}

/// FMU states: saved in memory, and as numbers.
impl Component {
    pub fn save(&self) -> ComponentState {
        ComponentState {
            model: self.model.clone(),
            equations: self.equations.clone(),
            inputs: self.inputs.clone(),
            input_rates: self.input_rates.clone(),
            start_time: self.start_time,
            started: self.started,
            run: self.simulation.as_ref().map(|s| s.run_state().clone()),
        }
    }

    pub fn restore(&mut self, state: &ComponentState) {
        self.model = state.model.clone();
        self.equations = state.equations.clone();
        self.inputs.clone_from(&state.inputs);
        self.input_rates.clone_from(&state.input_rates);
        self.start_time = state.start_time;
        self.started = state.started;
        self.simulation = match (&state.run, &state.equations) {
            (Some(run), Some(equations)) => match self.simulation.take() {
                Some(mut sim) if Arc::ptr_eq(sim.equations(), equations) => {
                    sim.restore(run, self.model.solver);
                    Some(sim)
                }
                _ => Some(Simulation::restored(equations.clone(), run.clone(), self.model.solver)),
            },
            _ => None,
        };
    }

    /// A saved state as numbers: the given parameters, the inputs and their rates, the start
    /// time, and the run state. `from_numbers` on a component of the same file restores it.
    pub fn to_numbers(state: &ComponentState) -> Vec<f64> {
        let mut out: Vec<f64> =
            state.model.all_parameters().into_iter().filter_map(|p| if let Presence::Given(v) = state.model.parameter(p) { Some(v) } else { None }).collect();
        out.extend(&state.inputs);
        out.extend(&state.input_rates);
        out.extend([state.start_time, f64::from(u8::from(state.started)), f64::from(u8::from(state.run.is_some()))]);
        if let Some(run) = &state.run {
            run.save(&mut out);
            // What the run adapted its equations to: the modes' speed, the tilting flanks meshes'
            // misalignment grids.
            let equations = state.equations.as_ref().expect("a run has its equations");
            out.push(equations.mode_speed);
            out.extend(equations.grid_centres());
        }
        out
    }

    pub fn from_numbers(&self, numbers: &[f64]) -> Result<ComponentState> {
        let mut r = Reader::new(numbers);
        let mut model = (*self.original).clone();
        for p in model.all_parameters() {
            if let Presence::Given(_) = model.parameter(p) {
                let value = r.number()?;
                let info = info_of(p);
                if let Some(rule) = ValueRule::broken_by(value, info.bound(), info.integer) {
                    let variable = model.parameter_name(p);
                    return Err(Error::SavedState {
                        reason: format!("the state holds a value this model refuses: {}", Error::Value { variable, value, rule }),
                    });
                }
                model.set_parameter(p, value);
            }
        }
        let mut inputs = self.inputs.clone();
        let mut input_rates = self.input_rates.clone();
        r.fill(&mut inputs)?;
        r.fill(&mut input_rates)?;
        // The inputs as fmi2SetReal and fmi2SetRealInputDerivatives take them.
        for v in self.variables.iter() {
            if let Binding::PortInput(port) = v.binding {
                let rate = input_rates[port.0];
                let rate_rule =
                    (!rate.is_finite()).then(|| Error::Value { variable: format!("the derivative of {}", v.name), value: rate, rule: ValueRule::Finite });
                if let Some(e) = Self::check(v, inputs[port.0]).err().or(rate_rule) {
                    return Err(Error::SavedState { reason: format!("the state holds a value this model refuses: {e}") });
                }
            }
        }
        let start_time = r.number()?;
        let started = r.number()? != 0.0;
        let has_run = r.number()? != 0.0;
        let model = if model == *self.model { self.model.clone() } else { Arc::new(model) };
        let mut equations = if Arc::ptr_eq(&model, &self.model) { self.equations.clone() } else { None };
        let run = if has_run {
            let built = match &equations {
                Some(e) => e.clone(),
                None => Arc::new(
                    Equations::new(&model).map_err(|e| Error::SavedState { reason: format!("the state's parameters do not form a valid gear train: {e}") })?,
                ),
            };
            let mut sim = Simulation::of(built.clone(), model.solver);
            sim.load(&mut r)?;
            let mode_speed = r.number()?;
            let mut centres = built.grid_centres();
            r.fill(&mut centres)?;
            let adapted = built.adapted(&model, mode_speed, &centres);
            equations = Some(if adapted.mode_speed == built.mode_speed && adapted.grid_centres() == built.grid_centres() { built } else { Arc::new(adapted) });
            Some(sim.run_state().clone())
        } else {
            None
        };
        if !r.finished() {
            return Err(Error::SavedState { reason: "the state holds more numbers than this model has".into() });
        }
        Ok(ComponentState { model, equations, inputs, input_rates, start_time, started, run })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_integrators_settings_change_the_simulation_not_the_equations() {
        // A master's tolerance or a new solver.method takes a new integrator; the assembly, the
        // modes and the checks of the train stay (and a reset keeps them), while any other
        // parameter builds them again.
        let mut component = Component::new(Model::preset("GearPair").unwrap()).unwrap();
        let built = component.equations().unwrap().clone();
        let (taken, _) = component.use_tolerance(component.model().solver.tolerance * 0.5);
        assert_eq!(component.model().solver.tolerance, taken);
        component.prepare().unwrap();
        assert!(Arc::ptr_eq(component.equations().unwrap(), &built), "a tolerance rebuilt the equations");
        let method = component.variables().iter().position(|v| v.name == "solver.method").unwrap() as u32;
        component.set(method, 2.0).unwrap();
        assert!(Arc::ptr_eq(component.equations().unwrap(), &built), "solver.method rebuilt the equations");
        component.reset();
        assert!(Arc::ptr_eq(component.equations().unwrap(), &built), "a reset rebuilt the equations");
        let k_mean = component.variables().iter().position(|v| v.name == "mesh.k_mean").unwrap() as u32;
        component.set(k_mean, 4e8).unwrap();
        assert!(!Arc::ptr_eq(component.equations().unwrap(), &built), "a stiffness must rebuild the equations");
    }

    #[test]
    fn a_saved_state_is_checked_like_a_value_set() {
        // A serialized state comes from outside: each of its parameters meets the rules of
        // fmi2SetReal (a method number between 1 and 2 that is not whole used to panic).
        let component = Component::new(Model::preset("GearPair").unwrap()).unwrap();
        let numbers = Component::to_numbers(&component.save());
        let given: Vec<String> = component
            .model()
            .all_parameters()
            .into_iter()
            .filter(|&p| matches!(component.model().parameter(p), Presence::Given(_)))
            .map(|p| component.model().parameter_name(p))
            .collect();
        let method = given.iter().position(|n| n == "solver.method").expect("the method is a parameter");
        for (value, rule) in [(1.5, "integer"), (4.0, "must be"), (f64::NAN, "finite")] {
            let mut bad = numbers.clone();
            bad[method] = value;
            let refusal = component.from_numbers(&bad).err().expect("refused").to_string();
            assert!(refusal.contains("solver.method") && refusal.contains(rule), "{value}: {refusal}");
        }
        // Its inputs too: the input speed beyond its range.
        let speed = given.len();
        let mut bad = numbers.clone();
        bad[speed] = 1e9;
        let refusal = component.from_numbers(&bad).err().expect("refused").to_string();
        assert!(refusal.contains("input.speed") && refusal.contains("must be"), "{refusal}");
        assert!(component.from_numbers(&numbers).is_ok());
    }
}
