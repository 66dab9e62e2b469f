//! The state of a run, apart from the fixed equations it runs: time, reference angle and speed,
//! coordinates, the integrator's history, the statistics of the last communication step, the
//! inputs and their rates. An FMU state holds a copy of it; its numbers are the serialized form,
//! described once (`Numbers`) for writing and reading.

use crate::error::{Error, Result};
use crate::signals::{LoadSharing, StepStatistics};
use crate::snapshot::{Numbers, Pass, Reader};
use crate::solver::History;

#[derive(Debug, Clone, PartialEq)]
pub struct RunState {
    pub time: f64,
    /// Reference angle Theta, the rounding its compensated sum still owes, and its rate.
    pub theta: f64,
    pub theta_compensation: f64,
    pub omega: f64,
    /// Per port: the prescribed speed (speed-driven) or torque (torque-driven) input, and its
    /// time derivative over the next step.
    pub port_input: Vec<f64>,
    pub port_input_rate: Vec<f64>,
    /// delta_p = theta_p - ratio_p Theta per speed port.
    pub speed_offset: Vec<f64>,
    /// [u, u', the ledger's integrals over the step so far] (`physics::dynamics::Ledger`).
    pub state: Vec<f64>,
    pub integrator: History,
    pub statistics: Vec<StepStatistics>,
    /// Per mesh, its statistics since the last point of the tables' schedule
    /// (`simulation::TABLE_INTERVAL`): the mean load and misalignment the next point takes.
    pub table_load: Vec<StepStatistics>,
    pub stages: Vec<LoadSharing>,
    /// Per mesh, the driving-gear torque its tables were last interpolated at, N m, and the
    /// misalignment its gears' tilts added then, m (a flanks mesh whose gears tilt).
    pub table_torque: Vec<f64>,
    pub table_misalignment: Vec<f64>,
    /// When the run started, and per mesh its DTE then (the static start), m: what a run that
    /// grows without bound is measured against.
    pub start_time: f64,
    pub static_dte: Vec<f64>,
    /// Per mesh, the tooth force at the static start, N; the mean force of the last step (the
    /// static force before any), which a change of sign is told against, and the largest such
    /// mean since the start; when a change of sign was last told (-inf: never).
    pub static_force: Vec<f64>,
    pub load_reference: Vec<f64>,
    pub largest_load: Vec<f64>,
    pub flank_change_reported: Vec<f64>,
    /// Per mesh, its friction coefficient over the next step (taken at the last step's mean
    /// load and the speed).
    pub friction: Vec<f64>,
    /// The ledger's means over the last communication step (W), and the heat since the start
    /// (J): every loss of the train integrated.
    pub ledger_means: Vec<f64>,
    pub heat: f64,
}

impl RunState {
    /// Becomes a copy of `other`, a run of the same equations, in the memory it already holds
    /// (the run kept before each step that may have to be put back). The destructuring names
    /// every field, so that a new one cannot be left out.
    pub fn copy_from(&mut self, other: &RunState) {
        let RunState {
            time,
            theta,
            theta_compensation,
            omega,
            port_input,
            port_input_rate,
            speed_offset,
            state,
            integrator,
            statistics,
            table_load,
            stages,
            table_torque,
            table_misalignment,
            start_time,
            static_dte,
            static_force,
            load_reference,
            largest_load,
            flank_change_reported,
            friction,
            ledger_means,
            heat,
        } = other;
        (self.time, self.theta, self.theta_compensation, self.omega, self.integrator, self.start_time, self.heat) =
            (*time, *theta, *theta_compensation, *omega, *integrator, *start_time, *heat);
        self.friction.clone_from(friction);
        self.ledger_means.clone_from(ledger_means);
        self.port_input.clone_from(port_input);
        self.port_input_rate.clone_from(port_input_rate);
        self.speed_offset.clone_from(speed_offset);
        self.state.clone_from(state);
        self.statistics.clone_from(statistics);
        self.table_load.clone_from(table_load);
        self.table_torque.clone_from(table_torque);
        self.table_misalignment.clone_from(table_misalignment);
        self.static_dte.clone_from(static_dte);
        self.static_force.clone_from(static_force);
        self.load_reference.clone_from(load_reference);
        self.largest_load.clone_from(largest_load);
        self.flank_change_reported.clone_from(flank_change_reported);
        if self.stages.len() == stages.len() {
            self.stages.iter_mut().zip(stages).for_each(|(mine, theirs)| mine.copy_from(theirs));
        } else {
            self.stages.clone_from(stages);
        }
    }

    /// The numbers of the state, in the order `load` reads them.
    pub fn save(&self, out: &mut Vec<f64>) {
        Numbers::save(self, out);
    }

    /// Reads the numbers `save` wrote into a state of the same equations (its sizes).
    pub fn load(&mut self, r: &mut Reader) -> Result<()> {
        Numbers::load(self, r)?;
        if !(self.time.is_finite() && self.state.iter().all(|x| x.is_finite())) {
            return Err(Error::SavedState { reason: "the state holds a time or coordinates that are not finite".into() });
        }
        Ok(())
    }
}

/// The run state's numbers, each once in its order: what a saved FMU state holds.
impl Numbers for RunState {
    fn each_number(&mut self, pass: &mut dyn Pass) -> Result<()> {
        let RunState {
            time,
            theta,
            theta_compensation,
            omega,
            port_input,
            port_input_rate,
            speed_offset,
            state,
            integrator,
            statistics,
            table_load,
            stages,
            table_torque,
            table_misalignment,
            start_time,
            static_dte,
            static_force,
            load_reference,
            largest_load,
            flank_change_reported,
            friction,
            ledger_means,
            heat,
        } = self;
        for x in [time, theta, theta_compensation, omega, start_time, heat] {
            pass.number(x)?;
        }
        for xs in [port_input, port_input_rate, speed_offset, state] {
            pass.numbers(xs)?;
        }
        integrator.each_number(pass)?;
        for s in statistics.iter_mut().chain(table_load.iter_mut()) {
            s.each_number(pass)?;
        }
        for s in stages.iter_mut() {
            s.each_number(pass)?;
        }
        for xs in [table_torque, table_misalignment, static_dte, static_force, load_reference, largest_load, flank_change_reported, friction, ledger_means] {
            pass.numbers(xs)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;
    use crate::simulation::Simulation;

    /// Sets each number to its place in the order, 1, 2, 3, ...
    struct Count(f64);

    impl Pass for Count {
        fn number(&mut self, x: &mut f64) -> Result<()> {
            self.0 += 1.0;
            *x = self.0;
            Ok(())
        }
    }

    /// Every number of a run state (of a train with speed and torque ports, statistics and a
    /// load-sharing stage) is written in its place of the one order and read back into it: a
    /// state of the same train whose numbers were all zero becomes the one saved.
    #[test]
    fn every_number_of_a_run_state_round_trips_in_its_place() {
        let text = crate::train::preset_text("DoubleInputSplit").expect("a preset");
        let sim = Simulation::new(&Model::from_toml(text, "DoubleInputSplit").expect("valid")).expect("valid");
        let mut run = sim.run_state().clone();
        assert!(!run.stages.is_empty() && !run.statistics.is_empty());
        run.each_number(&mut Count(0.0)).expect("counted");
        let mut out = Vec::new();
        run.save(&mut out);
        assert_eq!(out, (1..=out.len()).map(|i| i as f64).collect::<Vec<_>>());
        let mut back = sim.run_state().clone();
        back.each_number(&mut Count(f64::NEG_INFINITY)).expect("cleared");
        let mut reader = Reader::new(&out);
        back.load(&mut reader).expect("read back");
        assert!(reader.finished());
        assert_eq!(back, run);
    }
}
