//! A gear-train model behind the FMU interface: the parameters (the `Train`), the inputs, the
//! variable table and the running `Simulation`, addressed by value reference. The FMI layer
//! drives it; it knows the FMI state machine no more than the physics does.

use crate::interface::{self, Binding, Causality, Output, Variable};
use crate::physics::assembly::Dof;
use crate::simulation::Simulation;
use crate::snapshot::Reader;
use crate::train::{Port, Train};

#[derive(Clone)]
pub struct Model {
    train: Train,
    variables: Vec<Variable>,
    /// The inputs of every port, SI (also before the simulation exists).
    port_input: Vec<f64>,
    /// Built from the current parameters and initialised at `start_time`; None when a
    /// parameter or input changed before the first step.
    simulation: Option<Simulation>,
    start_time: f64,
    stepped: bool,
}

/// Natural frequencies above this are not gear-train dynamics but a mistyped mass or
/// stiffness; the integrator's step would follow them to a standstill.
const MAX_NATURAL_FREQUENCY: f64 = 1e6;

/// A refused access; the message names the variable and the reason.
pub type Refusal = String;

impl Model {
    /// A model of a validated train.
    pub fn new(train: Train) -> Model {
        let variables = interface::variables(&train);
        let port_input = train.ports.iter().map(Port::start_input).collect();
        Model { train, variables, port_input, simulation: None, start_time: 0.0, stepped: false }
    }

    pub fn train(&self) -> &Train {
        &self.train
    }

    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    pub fn set_start_time(&mut self, t0: f64) {
        self.start_time = t0;
        self.simulation = None;
    }

    /// Builds and initialises the simulation if parameters or inputs changed since; the
    /// whole-model check of the parameters happens here.
    pub fn prepare(&mut self) -> Result<&mut Simulation, Refusal> {
        if self.simulation.is_none() {
            self.train.validate().map_err(|e| format!("the parameters do not form a valid gear train: {e}"))?;
            let mut sim = Simulation::new(&self.train).map_err(|e| e.to_string())?;
            if let Some(highest) = sim.modes.last().filter(|m| m.frequency > MAX_NATURAL_FREQUENCY) {
                return Err(format!(
                    "the highest natural frequency is {:.3e} Hz, above {MAX_NATURAL_FREQUENCY:e} Hz: some mass or inertia is far too small for its stiffnesses",
                    highest.frequency
                ));
            }
            for (p, value) in self.port_input.iter().enumerate() {
                sim.set_port_input(p, *value);
            }
            sim.initialize(self.start_time).map_err(|e| e.to_string())?;
            self.simulation = Some(sim);
        }
        Ok(self.simulation.as_mut().expect("just built"))
    }

    pub fn time(&self) -> f64 {
        self.simulation.as_ref().map_or(self.start_time, |s| s.time())
    }

    pub fn step(&mut self, h: f64) -> Result<(), Refusal> {
        let sim = self.prepare()?;
        sim.step(h).map_err(|e| e.to_string())?;
        self.stepped = true;
        Ok(())
    }

    /// Sets a parameter or an input (SI). Values outside the variable's bound are refused with
    /// the bound named; nothing changes then.
    pub fn set(&mut self, vr: u32, value: f64) -> Result<(), Refusal> {
        let v = self.variable(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        if !value.is_finite() {
            return Err(format!("{} = {value} refused: the value must be finite", v.name));
        }
        match v.binding {
            Binding::Parameter(p) => {
                if !v.bound.admits(value) {
                    return Err(format!("{} = {value} refused: the value must be {}", v.name, v.bound));
                }
                if v.value_type == interface::ValueType::Integer && value.fract() != 0.0 {
                    return Err(format!("{} = {value} refused: the value must be an integer", v.name));
                }
                interface::write_parameter(&mut self.train, p, value);
                self.simulation = None;
                Ok(())
            }
            Binding::PortInput(port) => {
                if !v.bound.admits(value) {
                    return Err(format!("{} = {value} refused: the value must be {}", v.name, v.bound));
                }
                self.port_input[port] = value;
                match &mut self.simulation {
                    Some(sim) if self.stepped => sim.set_port_input(port, value),
                    _ => self.simulation = None,
                }
                Ok(())
            }
            Binding::Output(_) | Binding::Calculated(_) => {
                let kind = if v.causality == Causality::Output { "an output" } else { "a calculated parameter" };
                Err(format!("{} is {kind} and cannot be set", v.name))
            }
        }
    }

    /// Sets the time derivative of an input over the next step (first order).
    pub fn set_input_rate(&mut self, vr: u32, rate: f64) -> Result<(), Refusal> {
        let v = self.variable(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        let Binding::PortInput(port) = v.binding else {
            return Err(format!("{} is not an input: only inputs take derivatives", v.name));
        };
        if !rate.is_finite() {
            return Err(format!("the derivative of {} = {rate} refused: it must be finite", v.name));
        }
        let sim = self.prepare()?;
        sim.set_port_input_rate(port, rate);
        Ok(())
    }

    /// Everything that makes this model's state, as numbers: parameters, inputs, and the
    /// running simulation. `from_numbers` on a model of the same train restores it exactly.
    pub fn to_numbers(&self) -> Vec<f64> {
        let mut out: Vec<f64> = self
            .variables
            .iter()
            .filter_map(|v| match v.binding {
                Binding::Parameter(p) => Some(interface::read_parameter(&self.train, p)),
                _ => None,
            })
            .collect();
        out.extend(&self.port_input);
        out.extend([self.start_time, f64::from(u8::from(self.stepped)), f64::from(u8::from(self.simulation.is_some()))]);
        if let Some(sim) = &self.simulation {
            sim.save(&mut out);
        }
        out
    }

    pub fn from_numbers(&mut self, numbers: &[f64]) -> Result<(), Refusal> {
        let mut r = Reader::new(numbers);
        let mut train = self.train.clone();
        for v in &self.variables {
            if let Binding::Parameter(p) = v.binding {
                let value = r.number()?;
                if !v.bound.admits(value) {
                    return Err(format!("the state holds {} = {value}, outside its bound", v.name));
                }
                interface::write_parameter(&mut train, p, value);
            }
        }
        let mut port_input = self.port_input.clone();
        r.fill(&mut port_input)?;
        let start_time = r.number()?;
        let stepped = r.number()? != 0.0;
        let simulation = if r.number()? != 0.0 {
            train.validate().map_err(|e| format!("the state's parameters do not form a valid gear train: {e}"))?;
            let mut sim = Simulation::new(&train).map_err(|e| e.to_string())?;
            sim.load(&mut r)?;
            Some(sim)
        } else {
            None
        };
        if !r.finished() {
            return Err("the state holds more numbers than this model has".into());
        }
        *self = Model { train, variables: self.variables.clone(), port_input, simulation, start_time, stepped };
        Ok(())
    }

    /// The value of any variable (SI); outputs and calculated parameters build the model first.
    pub fn get(&mut self, vr: u32) -> Result<f64, Refusal> {
        let v = self.variable(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        let name = v.name.clone();
        match v.binding {
            Binding::Parameter(p) => Ok(interface::read_parameter(&self.train, p)),
            Binding::PortInput(port) => Ok(self.simulation.as_ref().map_or(self.port_input[port], |s| s.port_input(port))),
            Binding::Calculated(c) => {
                self.prepare().map_err(|e| format!("{name} cannot be computed: {e}"))?;
                let sim = self.simulation.as_ref().expect("prepared");
                Ok(interface::calculated_value(&self.train, sim, c))
            }
            Binding::Output(o) => {
                let sim = self.prepare().map_err(|e| format!("{name} cannot be computed: {e}"))?;
                Ok(output(sim, o))
            }
        }
    }
}

fn output(sim: &Simulation, o: Output) -> f64 {
    match o {
        Output::PortTorque(p) => sim.port_torque(p),
        Output::PortSpeed(p) => sim.port_speed(p),
        Output::PortAngle(p) => sim.port_angle(p),
        Output::MeshDte(m) => sim.mesh(m).dte,
        Output::MeshForce(m) => sim.mesh(m).force,
        Output::MeshStiffness(m) => sim.mesh(m).stiffness,
        Output::MeshSte(m) => sim.mesh(m).ste,
        Output::MeshDteRms(m) => sim.mesh_statistics(m).dte_rms(),
        Output::MeshDtePeakToPeak(m) => sim.mesh_statistics(m).dte_peak_to_peak(),
        Output::MeshContact(m) => sim.mesh(m).contact,
        Output::MeshForceMax(m) => sim.mesh_statistics(m).force_max(),
        Output::BearingForce(b, axis) => sim.bearing_force(b, axis),
        Output::GearTranslation(g, axis) => sim.gear_translation(g, axis),
        Output::GearSpeed(g) => sim.gear_speed(g),
        Output::ClutchTorque(c) => sim.clutch_torque(c),
        Output::BrakeTorque(b) => sim.brake_torque(b),
        Output::BeamTilt(b) => sim.coordinate(Dof::BeamTilt(b)),
        Output::BeamTranslation(b) => sim.coordinate(Dof::BeamTranslation(b)),
        Output::StageLoadSharing(s) => sim.stage(s).coefficient(),
        Output::StageLoadSharingPeriod(s) => sim.stage(s).last_period(),
    }
}
