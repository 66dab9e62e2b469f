//! A running gear-train model: the fixed equations (`Equations`, shared), the state of the run
//! (`RunState`, what an FMU state saves) and the buffers the stepping reuses. This is what the
//! FMU steps; it knows no FMI.

mod equations;
mod equilibrium;
mod jumps;
mod run_state;

pub use equations::Equations;
pub use run_state::RunState;

use crate::error::{Error, Result};
use crate::model::{BodyId, Model, PortId, SolverSettings};
use crate::physics::assembly::{Assembly, Axis, Dof};
use crate::physics::dynamics::{dead_zone, mesh_friction, mesh_state, mesh_state_at_level, Dynamics, Ledger, MeshState, PortDrive};
use crate::physics::excitation::Waveforms;
use crate::physics::modal::{Mode, ModeEnergy};
use crate::signals::{LoadSharing, StepStatistics};
use crate::snapshot::Reader;
use crate::solver::{driver, OdeSystem, Solver, SolverError};
use jumps::{JumpInterval, MeshJumps};
use std::cell::Cell;
use std::sync::Arc;

/// Internal steps per period of the highest excited mesh harmonic, at least: a guard against
/// steps that skip whole excitation periods; each step samples the excitation at six stages,
/// and error control decides below it (`cargo xtask bench` measures the DTE error).
const STEPS_PER_HARMONIC_PERIOD: f64 = 2.0;
/// A communication step that meets more stiffness jumps than this is refused.
const MAX_JUMPS: usize = 200_000;
/// A run is taken to grow without bound when a dynamic TE exceeds this many times the
/// largest static TE (and 1 um): no gear pair survives that, and a linear model with
/// parametric excitation can ([Rashidi & Krantz 1992], "Results and discussion").
const RUNAWAY_FACTOR: f64 = 1e3;

/// The radial stiffness below which no rolling bearing is, N/m: a small deep-groove ball
/// bearing's is of order 1e7 to 1e8 N/m, the presets' 1e8 to 1e9 N/m.
const SOFTEST_BEARING: f64 = 1e7;

/// The least time between two tellings of a mesh's tooth force changing sign, s: each event is
/// told, a rattle not once a step.
const ADVICE_INTERVAL: f64 = 0.1;

/// The interval of the tables' schedule, s: tables that follow the load (flanks meshes, tables
/// with more than one torque), the misalignment a tilting flanks mesh's gears add, and ISO/TR
/// 14179-2's friction coefficient are taken at whole intervals from the start, each at the mean
/// of the interval before, whatever steps the master takes. Half a millisecond is about a mesh
/// period of a fast mesh (0.53 ms at 6000 rpm on 19 teeth), and costs GearPair on its flanks 8 %
/// of its speed at 1 ms steps (0.1 ms cost a third: each point starts the integrator afresh). A
/// train with none of them integrates each communication step whole.
pub const TABLE_INTERVAL: f64 = 5e-4;
/// A communication step that needs more internal steps than this is refused (it would run
/// for minutes) rather than started.
const MAX_INTERNAL_STEPS: f64 = 2e6;

#[derive(Debug, Clone)]
pub struct Simulation {
    equations: Arc<Equations>,
    /// The integrator's method and tolerance: the run's, not the equations' (a new tolerance
    /// takes a new integrator, not a new assembly).
    solver: SolverSettings,
    run: RunState,
    work: Workspace,
}

/// What the stepping reuses, rebuilt from the equations and the run state: the integrator's
/// stages, the meshes' waveforms at their loads, and buffers.
#[derive(Debug, Clone)]
struct Workspace {
    integrator: Solver,
    waveforms: Vec<Waveforms>,
    /// Mesh states at the latest internal step (a buffer of the step observer).
    mesh_states: Vec<MeshState>,
    levels: Vec<Cell<Option<f64>>>,
    intervals: Vec<Option<JumpInterval>>,
    due: Vec<f64>,
    drive: PortDrive,
    /// Integration segments of the last step (a diagnostic: 2 per stiffness jump, and one),
    /// and whether any mesh's stiffness jumps at all.
    segments: usize,
    jump_times: bool,
    /// The warnings of the steps not yet taken by `take_warnings`.
    warnings: Vec<StepWarning>,
    /// Per mesh, the |DTE| beyond which a run has grown without bound (buffer of `integrate`).
    runaway_limits: Vec<f64>,
    /// Per mesh, the first (time, force) of the step at which its tooth force changed sign
    /// against the static start (buffer of `integrate`).
    crossings: Vec<Option<(f64, f64)>>,
    /// The run before the step, for a train whose stiffness jumps may outrun their count.
    before: Option<RunState>,
    /// Per mesh, its normal and friction forces in the evaluation under way (a buffer of the
    /// right-hand side).
    mesh_forces: Vec<Cell<[f64; 2]>>,
}

impl Workspace {
    fn new(equations: &Equations, run: &RunState, solver: SolverSettings) -> Workspace {
        let meshes = &equations.assembly.meshes;
        let mut integrator = Solver::new(solver.method, solver.tolerance, equations.linear_part.clone());
        integrator.set_history(run.integrator);
        Workspace {
            integrator,
            waveforms: meshes.iter().enumerate().map(|(i, m)| m.excitation.waveforms_at(run.table_torque[i], run.table_misalignment[i], None)).collect(),
            mesh_states: Vec::with_capacity(meshes.len()),
            levels: vec![Cell::new(None); meshes.len()],
            intervals: vec![None; meshes.len()],
            due: vec![f64::INFINITY; meshes.len()],
            runaway_limits: vec![f64::INFINITY; meshes.len()],
            crossings: vec![None; meshes.len()],
            before: None,
            drive: PortDrive::default(),
            segments: 0,
            jump_times: meshes.iter().any(|m| !m.jumps().is_empty()),
            warnings: Vec::new(),
            mesh_forces: vec![Cell::new([0.0; 2]); meshes.len()],
        }
    }
}

impl Simulation {
    /// Assembles a resolved model, with the ports' start values as inputs.
    pub fn new(model: &Model) -> Result<Simulation> {
        Ok(Simulation::of(Arc::new(Equations::new(model)?), model.solver))
    }

    /// A simulation of assembled equations, with the ports' start values as inputs, not yet
    /// initialised.
    pub fn of(equations: Arc<Equations>, solver: SolverSettings) -> Simulation {
        let asm = &equations.assembly;
        let n = asm.dimension();
        let ports = equations.start_speeds.len();
        let port_input: Vec<f64> = equations.start_inputs.clone();
        let run = RunState {
            time: 0.0,
            theta: 0.0,
            theta_compensation: 0.0,
            // A speed-driven reference port's start speed is its start input.
            omega: equations.start_speeds[asm.kinematics.reference_port],
            port_input,
            port_input_rate: vec![0.0; ports],
            speed_offset: vec![0.0; asm.speed_ports.len()],
            state: vec![0.0; 2 * n + Ledger::of(asm).count()],
            integrator: Default::default(),
            statistics: vec![StepStatistics::default(); asm.meshes.len()],
            table_load: vec![StepStatistics::default(); asm.meshes.len()],
            stages: equations.stages.iter().map(|meshes| LoadSharing::new(meshes.iter().map(|m| m.0).collect())).collect(),
            table_torque: vec![0.0; asm.meshes.len()],
            table_misalignment: vec![0.0; asm.meshes.len()],
            start_time: 0.0,
            static_dte: vec![0.0; asm.meshes.len()],
            static_force: vec![0.0; asm.meshes.len()],
            load_reference: vec![0.0; asm.meshes.len()],
            largest_load: vec![0.0; asm.meshes.len()],
            flank_change_reported: vec![f64::NEG_INFINITY; asm.meshes.len()],
            friction: vec![0.0; asm.meshes.len()],
            ledger_means: vec![0.0; Ledger::of(asm).count()],
            heat: 0.0,
        };
        let work = Workspace::new(&equations, &run, solver);
        Simulation { equations, solver, run, work }
    }

    /// A simulation of these equations in a saved run state.
    pub fn restored(equations: Arc<Equations>, run: RunState, solver: SolverSettings) -> Simulation {
        let work = Workspace::new(&equations, &run, solver);
        Simulation { equations, solver, run, work }
    }

    pub fn equations(&self) -> &Arc<Equations> {
        &self.equations
    }

    pub fn assembly(&self) -> &Assembly {
        &self.equations.assembly
    }

    pub fn modes(&self) -> &[Mode] {
        &self.equations.modes
    }

    pub fn mode_energies(&self) -> &[ModeEnergy] {
        &self.equations.mode_energies
    }

    pub fn run_state(&self) -> &RunState {
        &self.run
    }

    /// Takes a saved run state of the same equations, integrated with `solver`.
    pub fn restore(&mut self, run: &RunState, solver: SolverSettings) {
        self.run.clone_from(run);
        self.solver = solver;
        self.work = Workspace::new(&self.equations, &self.run, solver);
    }

    /// Reads a run state's numbers (`RunState::save`) into this simulation.
    pub fn load(&mut self, r: &mut Reader) -> Result<()> {
        let mut run = self.run.clone();
        run.load(r)?;
        self.restore(&run, self.solver);
        Ok(())
    }

    pub fn time(&self) -> f64 {
        self.run.time
    }

    pub fn port_input(&self, port: usize) -> f64 {
        self.run.port_input[port]
    }

    /// Sets the speed (rad/s) of a speed-driven port or the torque (N m) of a torque-driven one;
    /// it holds from the next step on.
    pub fn set_port_input(&mut self, port: usize, value: f64) {
        self.run.port_input[port] = value;
    }

    /// Sets the rate of change of a port input over the next step (rad/s^2 or N m/s); the input
    /// then ramps linearly and, after the step, holds its end value with a zero rate.
    pub fn set_port_input_rate(&mut self, port: usize, rate: f64) {
        self.run.port_input_rate[port] = rate;
    }

    fn reference_speed_port(&self) -> Option<PortId> {
        let reference = self.assembly().kinematics.reference_port;
        self.assembly().speed_ports.iter().find(|sp| sp.port.0 == reference).map(|sp| sp.port)
    }

    fn reference_speed_rate(&self) -> f64 {
        self.reference_speed_port().map_or(0.0, |p| self.run.port_input_rate[p.0])
    }

    fn reference_speed_input(&self) -> Option<f64> {
        self.reference_speed_port().map(|p| self.run.port_input[p.0])
    }

    /// The prescribed motions and loads over the next step, into the workspace.
    fn fill_drive(&mut self) {
        let acceleration = self.reference_speed_rate();
        drive_from(&self.equations.assembly, &self.run, acceleration, &mut self.work.drive);
    }

    /// Starts at time t0 in the static equilibrium of the mean-stiffness system under the
    /// current inputs, at rest relative to the rigid-body rotation. Refuses a static load that
    /// pushes a mesh's teeth further than a module; returns what is unusual about it (a contact
    /// stress beyond what steel carries). A tilting flanks mesh whose static misalignment lies
    /// outside the fine part of its grid has its grid solved again about it, and the start
    /// taken again: the equations are then this simulation's own (`equations`).
    pub fn initialize(&mut self, t0: f64) -> Result<Vec<String>> {
        let warnings = self.static_start(t0)?;
        let centres: Vec<Option<f64>> = (self.equations.assembly.meshes.iter().zip(&self.run.table_misalignment))
            .map(|(m, &offset)| m.excitation.misalignment_grid().filter(|g| !g.covers(offset)).map(|_| offset))
            .collect();
        if centres.iter().all(Option::is_none) {
            return Ok(warnings);
        }
        self.equations = Arc::new(self.equations.recentred(&centres));
        self.work = Workspace::new(&self.equations, &self.run, self.solver);
        self.static_start(t0)
    }

    fn static_start(&mut self, t0: f64) -> Result<Vec<String>> {
        self.run.time = t0;
        self.run.theta = 0.0;
        self.run.theta_compensation = 0.0;
        if let Some(speed) = self.reference_speed_input() {
            self.run.omega = speed;
        }
        self.run.speed_offset.iter_mut().for_each(|d| *d = 0.0);
        self.fill_drive();
        let equations = self.equations.clone();
        let asm = &equations.assembly;
        let n = asm.dimension();
        let mut u = equilibrium::static_equilibrium(asm, &self.work.waveforms, &self.work.drive)?;
        // Tables that follow the torque: the equilibrium load selects the table, which changes
        // the equilibrium a little; fixed-point passes settle both, to rounding (so that the
        // static start does not depend on the block the waveforms stood at before).
        let mut unsettled = None;
        if asm.meshes.iter().any(|m| m.excitation.follows_torque()) {
            for _ in 0..50 {
                // The largest change of a table torque, relative to the largest table torque, and
                // of a tilt misalignment (micrometres: settled at a femtometre).
                let (mut change, mut largest, mut moved): (f64, f64, f64) = (0.0, 0.0, 0.0);
                for (i, m) in asm.meshes.iter().enumerate().filter(|(_, m)| m.excitation.follows_torque()) {
                    let w = &self.work.waveforms[i];
                    let force = m.excitation.mean_stiffness(w) * (m.project(u.as_slice()) - m.excitation.mean_ste(w));
                    let torque = force * m.driving_torque_per_force();
                    change = change.max((torque - self.run.table_torque[i]).abs());
                    largest = largest.max(torque.abs());
                    self.run.table_torque[i] = torque;
                    let misalignment = m.tilt_misalignment(u.as_slice());
                    moved = moved.max((misalignment - self.run.table_misalignment[i]).abs());
                    self.run.table_misalignment[i] = misalignment;
                }
                self.refresh_waveforms();
                u = equilibrium::static_equilibrium(asm, &self.work.waveforms, &self.work.drive)?;
                unsettled = (change > 1e-12 * largest || moved > 1e-15).then_some((change / largest, moved));
                if unsettled.is_none() {
                    break;
                }
            }
        }
        self.run.state.iter_mut().for_each(|s| *s = 0.0);
        self.run.state[..n].copy_from_slice(u.as_slice());
        self.run.ledger_means.iter_mut().for_each(|w| *w = 0.0);
        self.run.heat = 0.0;
        self.reset_statistics();
        self.start_statistics(|run| &mut run.table_load, self.run.time, self.run.theta, self.run.omega);
        self.take_friction_coefficients();
        let states: Vec<MeshState> = (0..asm.meshes.len()).map(|i| self.mesh(i)).collect();
        for stage in &mut self.run.stages {
            stage.start(&states);
        }
        self.run.start_time = t0;
        self.run.static_dte = states.iter().map(|s| s.dte).collect();
        // The static force is the mean stiffness's at the mean TE (the equilibrium's own), not
        // the force the waves give at the start's phase.
        let u = &self.run.state[..n];
        self.run.static_force = (asm.meshes.iter().zip(&self.work.waveforms))
            .map(|(m, w)| m.excitation.mean_stiffness(w) * dead_zone(m.project(u) - m.excitation.mean_ste(w), m.backlash).0)
            .collect();
        self.run.load_reference.clone_from(&self.run.static_force);
        self.run.largest_load = self.run.static_force.iter().map(|f| f.abs()).collect();
        self.run.flank_change_reported.iter_mut().for_each(|t| *t = f64::NEG_INFINITY);
        self.check_port_speeds()?;
        let mut warnings = self.check_static_load(&states)?;
        if let Some((change, moved)) = unsettled.filter(|&(c, moved)| c > 1e-9 || moved > 1e-12) {
            warnings.push(format!(
                "the static start of the meshes whose tables follow the torque did not settle: in the last of 50 passes their torques still changed by {change:.1e} of the largest, the misalignments their gears' tilts add by {moved:.1e} m (a stiffness that changes steeply with the load)"
            ));
        }
        Ok(warnings)
    }

    /// The static start's tooth deflections against the teeth, and its contact stresses against
    /// steel (ISO 6336-2 nominal sigma_H0).
    fn check_static_load(&self, states: &[MeshState]) -> Result<Vec<String>> {
        let e = &self.equations;
        let mut warnings = Vec::new();
        // A bearing that gives way more than a module has moved its gear out of mesh, though the
        // teeth may still bear the load (a speed-driven pinion rolls along): named first.
        let module = e.mesh_modules.iter().cloned().fold(f64::INFINITY, f64::min);
        if let Some(error) = self.support_out_of_place(module) {
            return Err(error);
        }
        for (m, s) in states.iter().enumerate() {
            if s.dte.abs() > e.mesh_modules[m] {
                return Err(Error::invalid(
                    format!("mesh '{}'", e.mesh_names[m]),
                    format!(
                        "at the static start its teeth deflect {:.3e} m along the tooth normal, more than the normal module {:.3e} m (tooth force {:.3e} N): a load, a stiffness or a static TE is far out, perhaps by a unit (N m, N/m, m)",
                        s.compression, e.mesh_modules[m], s.force
                    ),
                ));
            }
            if let Some(per_root_force) = e.contact_stress_per_root_force[m] {
                let stress = per_root_force * s.force.abs().sqrt();
                if stress > crate::physics::plausibility::CONTACT_STRESS_WARNED {
                    warnings.push(format!(
                        "mesh '{}': the nominal contact stress at the static load is {:.0} MPa (ISO 6336-2 sigma_H0, tooth force {:.3e} N), beyond the about 1500 MPa case-hardened steel carries: is the load or the face width off?",
                        e.mesh_names[m],
                        stress / 1e6,
                        s.force
                    ));
                }
            }
        }
        Ok(warnings)
    }

    /// The bearing that gives way most at the static start, where that is more than `module`
    /// (the smallest normal module of the train's meshes) and its stiffness below a rolling
    /// bearing's (where it is not, the load is off, and the teeth say so), named with its
    /// stiffness and the unit it may have been meant in.
    fn support_out_of_place(&self, module: f64) -> Option<Error> {
        let n = self.assembly().dimension();
        let u = &self.run.state[..n];
        let (b, axis, extension, k) = (self.assembly().bearings.iter().enumerate())
            .flat_map(|(b, bearing)| bearing.springs.iter().enumerate().filter_map(move |(axis, s)| s.as_ref().map(|s| (b, axis, s))))
            .map(|(b, axis, spring)| (b, axis, spring.extension_of(u), spring.k))
            .max_by(|a, b| a.2.abs().total_cmp(&b.2.abs()))?;
        (extension.abs() > module && k < SOFTEST_BEARING).then(|| {
            Error::invalid(
                format!("bearing '{}'", self.equations.bearing_names[b]),
                format!(
                    "at the static start it gives way {extension:.3e} m along {} under {:.3e} N (its stiffness {k:e} N/m), more than the normal module {module:.3e} m: its gear leaves the mesh; a rolling bearing holds about 1e7 to 1e10 N/m ({:e} N/m if {k:e} was meant in N/mm)",
                    ["x", "y", "z"][axis],
                    (k * extension).abs(),
                    k * 1e3
                ),
            )
        })
    }

    /// The waveforms of the meshes whose tables follow the torque, at their run's torques and
    /// misalignments.
    fn refresh_waveforms(&mut self) {
        for (i, (m, w)) in self.equations.assembly.meshes.iter().zip(&mut self.work.waveforms).enumerate() {
            if m.excitation.follows_torque() {
                *w = m.excitation.waveforms_at(self.run.table_torque[i], self.run.table_misalignment[i], Some(&*w));
            }
        }
    }

    /// Speed-driven ports must prescribe speeds the gear ratios allow: otherwise their shafts
    /// wind up without bound.
    fn check_port_speeds(&self) -> Result<()> {
        let Some(reference) = self.reference_speed_input() else {
            return Ok(());
        };
        let asm = self.assembly();
        let names = &self.equations.port_names;
        for sp in &asm.speed_ports {
            let expected = sp.ratio * reference;
            let speed = self.run.port_input[sp.port.0];
            if (speed - expected).abs() > 1e-9 * expected.abs().max(1e-3) {
                let rpm = |w: f64| w * 30.0 / std::f64::consts::PI;
                let (port, first) = (&names[sp.port.0], &names[asm.kinematics.reference_port]);
                return Err(Error::PortSpeeds {
                    port: port.clone(),
                    message: format!(
                        "the speed-driven ports disagree with the gear ratios: {port}.speed is {:.6} rpm ({speed} rad/s) where the ratios give {:.6} rpm ({expected} rad/s), {} times the speed of '{first}', the train's first speed-driven port ({:.6} rpm); in a gear-train file, speed_rpm = {:.6} for port '{port}'",
                        rpm(speed),
                        rpm(expected),
                        sp.ratio,
                        rpm(reference),
                        rpm(expected)
                    ),
                });
            }
        }
        Ok(())
    }

    /// Per mesh statistics (`pick`: the step's, or the tables' load) started at time t, reference
    /// angle theta and speed omega, at the state now.
    fn start_statistics(&mut self, pick: fn(&mut RunState) -> &mut Vec<StepStatistics>, t: f64, theta: f64, omega: f64) {
        let n = self.equations.assembly.dimension();
        // Taken out of the run while the run's state is read, and put back: no copy.
        let mut statistics = std::mem::take(pick(&mut self.run));
        let (u, du) = (&self.run.state[..n], &self.run.state[n..2 * n]);
        for ((m, w), stats) in self.equations.assembly.meshes.iter().zip(&self.work.waveforms).zip(statistics.iter_mut()) {
            stats.start(t, &mesh_state(m, w, theta, omega, u, du), m.tilt_misalignment(u));
        }
        *pick(&mut self.run) = statistics;
    }

    fn reset_statistics(&mut self) {
        let (t, theta, omega) = (self.run.time, self.run.theta, self.run.omega);
        self.start_statistics(|run| &mut run.statistics, t, theta, omega);
    }

    /// The largest internal step at reference speed `omega`: a fraction of the shortest period of
    /// the excitation (the highest harmonic of the fastest mesh).
    fn max_step(&self, omega: f64) -> f64 {
        // An explicit method keeps every mode inside its stability region; an L-stable implicit
        // part damps what it does not resolve.
        let modal_limit = if self.work.integrator.resolves_every_mode() { self.equations.explicit_step_limit } else { f64::INFINITY };
        let fastest_mesh = self.assembly().meshes.iter().map(|m| (m.cycles_per_theta * omega).abs()).fold(0.0, f64::max);
        if fastest_mesh > 0.0 {
            modal_limit.min(1.0 / (fastest_mesh * self.equations.harmonics as f64 * STEPS_PER_HARMONIC_PERIOD))
        } else {
            modal_limit
        }
    }

    /// What refuses a step of length h before it runs: speeds the ratios do not allow, too many
    /// internal steps, too many stiffness jumps. Returns the largest internal step and the
    /// integration segments the jumps allow.
    fn admit_step(&self, h: f64) -> Result<(f64, usize)> {
        self.check_port_speeds()?;
        let fastest = self.fastest_reference_speed(h);
        let max_step = self.max_step(fastest);
        if h / max_step > MAX_INTERNAL_STEPS {
            return Err(Error::StepTooLong { step: h, internal_step: max_step, limit: MAX_INTERNAL_STEPS });
        }
        let jumps = MeshJumps::estimate(&self.assembly().meshes, fastest, h);
        if jumps > MAX_JUMPS as f64 {
            return Err(Error::TooManyJumps { step: h, jumps, limit: MAX_JUMPS });
        }
        Ok((max_step, MeshJumps::segment_limit(jumps)))
    }

    /// The fastest the reference turns during a step of h: a new prescribed speed, ramped (a
    /// train without a speed port at its present speed: its own dynamics change it).
    fn fastest_reference_speed(&self, h: f64) -> f64 {
        let speed = self.reference_speed_input().unwrap_or(self.run.omega);
        speed.abs().max((speed + self.reference_speed_rate() * h).abs())
    }

    /// Advances by h with the inputs held; the statistics then cover this step. A step refused
    /// (`Error::refuses_step`: before it runs, or when its stiffness jumps outrun their count)
    /// leaves the run as it was.
    pub fn step(&mut self, h: f64) -> Result<()> {
        let (max_step, segment_limit) = self.admit_step(h)?;
        // A train whose stiffness jumps may meet more of them than counted (a free train that
        // speeds up): the run before the step, to go back to.
        if self.work.jump_times {
            match &mut self.work.before {
                Some(before) => before.copy_from(&self.run),
                empty => *empty = Some(self.run.clone()),
            }
        }
        self.take_reference_speed();
        // Each communication step starts the integrator afresh (what it derived from the last
        // step, such as an implicit method's Jacobian, is taken again): a restored FMU state
        // then continues exactly as the original.
        self.work.integrator.set_history(self.run.integrator);
        self.work.integrator.restart();
        self.work.integrator.set_max_step(max_step);
        let n = self.assembly().dimension();
        self.run.state[2 * n..].iter_mut().for_each(|w| *w = 0.0);
        self.reset_statistics();
        self.fill_drive();
        let t_end = self.run.time + h;
        let warned = self.work.warnings.len();
        let outcome = self.integrate_on_schedule(t_end, segment_limit);
        self.run.integrator = self.work.integrator.history();
        self.work.segments = *outcome.as_ref().unwrap_or(&0);
        if outcome.is_err() {
            // A step that fails or is put back has nothing to warn of: its run did not happen.
            self.work.warnings.truncate(warned);
        }
        if let (Err(Error::JumpsBeyondEstimate { .. }), Some(before)) = (&outcome, &self.work.before) {
            self.run.copy_from(before);
        }
        outcome?;
        self.finish_step(h);
        Ok(())
    }

    /// Integrates the run from its time to t_end, stopping at each point of the tables' schedule
    /// on the way to take the tables and friction coefficients there: the segments taken.
    fn integrate_on_schedule(&mut self, t_end: f64, segment_limit: usize) -> Result<usize> {
        let (mut from, mut segments) = (self.run.time, 0);
        let scheduled = self.assembly().meshes.iter().any(|m| m.excitation.follows_torque() || m.friction.as_ref().is_some_and(|f| f.follows_load()));
        if !scheduled {
            return self.integrate(from, t_end, segment_limit);
        }
        loop {
            // The schedule's points lie at whole intervals from the start, whatever the master's
            // steps (a point within rounding of the step's end is the end).
            let done = ((from - self.run.start_time) / TABLE_INTERVAL + 1e-6).floor();
            let point = self.run.start_time + (done + 1.0) * TABLE_INTERVAL;
            let until = if point < t_end - 1e-6 * TABLE_INTERVAL { point } else { t_end };
            segments += self.integrate(from, until, segment_limit)?;
            if (point - until).abs() <= 1e-6 * TABLE_INTERVAL {
                self.take_tables(until);
            }
            if until == t_end {
                return Ok(segments);
            }
            from = until;
        }
    }

    /// At a point of the tables' schedule, time t: tables that follow the torque take the mean
    /// load since the last point, a flanks mesh whose gears tilt the mean misalignment they
    /// added, and the friction laws the mean load; the integrator starts afresh on the new
    /// right-hand side.
    fn take_tables(&mut self, t: f64) {
        for (i, (m, load)) in self.equations.assembly.meshes.iter().zip(&self.run.table_load).enumerate() {
            if m.excitation.follows_torque() {
                self.run.table_torque[i] = load.force_mean() * m.driving_torque_per_force();
                self.run.table_misalignment[i] = load.misalignment_mean();
            }
        }
        self.refresh_waveforms();
        self.take_friction_coefficients();
        self.start_statistics(|run| &mut run.table_load, t, self.work.drive.theta(t), self.work.drive.omega(t));
        self.work.integrator.restart();
    }

    /// Integrates the run from `from` to t_end with the statistics sampled at every internal
    /// step; a dynamic TE beyond the runaway limit ends it with the mesh named.
    fn integrate(&mut self, from: f64, t_end: f64, segment_limit: usize) -> Result<usize> {
        let equations = &*self.equations;
        let Workspace { integrator, waveforms, mesh_states, levels, intervals, due, drive, warnings, runaway_limits, crossings, mesh_forces, .. } =
            &mut self.work;
        let asm = &equations.assembly;
        let n = asm.dimension();
        // The jumps' intervals and levels follow the run through the events; a stop of the
        // tables' schedule inside the step keeps them (taken again from the phase, a phase that
        // vibrates back across a jump would pass it twice).
        if from == self.run.time {
            MeshJumps::start(&asm.meshes, n, drive, &self.run.state, intervals, levels);
        }
        let dynamics =
            Dynamics { assembly: asm, waveforms, drive, error_scale: &equations.error_scale, level_phases: levels, friction: &self.run.friction, mesh_forces };
        let (statistics, table_load, stages) = (&mut self.run.statistics, &mut self.run.table_load, &mut self.run.stages);
        // A run grows without bound when a DTE passes 1000 times the largest static one, or the
        // teeth: its mesh's module.
        let runaway = RUNAWAY_FACTOR * self.run.static_dte.iter().map(|d| d.abs()).fold(1e-6, f64::max);
        for (limit, &module) in runaway_limits.iter_mut().zip(&equations.mesh_modules) {
            *limit = module.min(runaway);
        }
        let limits = &*runaway_limits;
        let mut stopped = None;
        // A mesh without backlash whose tooth force changes sign against the load it carried over
        // the step before passes to its other flanks at once, where real teeth cross their
        // backlash with impacts: say when and how much, at most once per ADVICE_INTERVAL a mesh.
        let (load_reference, largest_load, reported) = (&self.run.load_reference, &self.run.largest_load, &mut self.run.flank_change_reported);
        crossings.iter_mut().for_each(|c| *c = None);
        let crossing = &mut *crossings;
        let mut observe = |t: f64, y: &[f64]| {
            let (u, du) = (&y[..n], &y[n..2 * n]);
            mesh_states.clear();
            mesh_states.extend((0..asm.meshes.len()).map(|m| dynamics.mesh_state(m, t, u, du)));
            // The tilts' misalignment here, not in the right-hand side, which does not need it.
            for (((s, stats), load), m) in mesh_states.iter().zip(statistics.iter_mut()).zip(table_load.iter_mut()).zip(&asm.meshes) {
                let misalignment = m.tilt_misalignment(u);
                stats.add(t, s, misalignment);
                load.add(t, s, misalignment);
            }
            for stage in stages.iter_mut() {
                stage.add(mesh_states);
            }
            for (((c, s), m), &reference) in crossing.iter_mut().zip(mesh_states.iter()).zip(&asm.meshes).zip(load_reference) {
                if c.is_none() && m.backlash == 0.0 && s.force * reference < 0.0 {
                    *c = Some((t, s.force));
                }
            }
            // NaN counts as a runaway too.
            match mesh_states.iter().zip(limits).position(|(s, &limit)| s.dte.is_nan() || s.dte.abs() > limit) {
                Some(m) => {
                    stopped = Some((t, m, mesh_states[m].dte));
                    false
                }
                None => true,
            }
        };
        let mut events =
            MeshJumps { meshes: &asm.meshes, dimension: n, drive, intervals, levels, waveforms, inverse_mass: &asm.inverse_mass, ledger: Ledger::of(asm) };
        let result = driver::advance(integrator, &dynamics, &mut events, due, from, &mut self.run.state, t_end, &mut observe, segment_limit);
        for (m, &first) in crossings.iter().enumerate() {
            let Some((time, force)) = first.filter(|&(time, _)| time - reported[m] >= ADVICE_INTERVAL) else { continue };
            reported[m] = time;
            let reference = load_reference[m];
            // Within the first two mesh periods it is the start's transient: the static start
            // is the equilibrium at the mean stiffness and TE, which a wave leaves at once.
            let period = 1.0 / (asm.meshes[m].cycles_per_theta * self.run.omega).abs().max(f64::MIN_POSITIVE);
            let in_start = time - self.run.start_time < 2.0 * period;
            // A load near zero (within 5 % of the largest mean the mesh carried) that passes
            // through it is the drive reversing (regeneration, coasting), no fault of the run.
            let through_zero = !in_start && reference.abs() < 0.05 * largest_load[m];
            let cause = if in_start {
                format!("It happened in the start's transient, {:.2} mesh periods in: the static start is the equilibrium at the mean stiffness and TE, which the stiffness wave leaves at once; discard the first periods, or give more damping", (time - self.run.start_time) / period)
            } else if through_zero {
                "The load itself passed through zero (the drive reversing: regeneration, coasting): the other flanks carry it from here".to_string()
            } else {
                "A dynamic force beyond the static load does this (little load, a resonance), and so does an input that changes too abruptly, such as one exchanged with a coupled model at too long intervals".to_string()
            };
            let before = if self.run.time == self.run.start_time { "at the static start" } else { "over the step before" };
            warnings.push(StepWarning {
                message: format!(
                    "mesh '{}': at t = {time} s its tooth force changed sign, from {reference:.3e} N {before} to {force:.3e} N: the load passed to the other flanks, which real teeth reach across their backlash with an impact, and this mesh (backlash 0) at once; give it its backlash to follow that. {cause}",
                    equations.mesh_names[m]
                ),
                from_inputs: !in_start && !through_zero,
            });
        }
        if let Some((time, m, dte)) = stopped {
            return Err(Error::Diverged { time, mesh: Some(equations.mesh_names[m].clone()), reason: self.runaway_reason(time, m, dte) });
        }
        result.map_err(|e: SolverError| match e {
            SolverError::TooManySegments { time, limit } => Error::JumpsBeyondEstimate { time, segments: limit },
            e => Error::Diverged { time: e.time(), mesh: None, reason: e.to_string() },
        })
    }

    /// What a run that grew without bound showed, and what to try.
    fn runaway_reason(&self, time: f64, m: usize, dte: f64) -> String {
        let e = &self.equations;
        let (module, start) = (e.mesh_modules[m], self.run.static_dte[m]);
        let seen = format!("its dynamic TE grew from {start:.3e} m at the static start to {dte:.3e} m in {:.4} s", time - self.run.start_time);
        let limit = if dte.abs() > module {
            format!("more than the normal module {module:.3e} m, where the teeth would have left contact or run through each other (which this linear model does not follow)")
        } else {
            format!("over {RUNAWAY_FACTOR} times the static TE")
        };
        format!(
            "{seen}, {limit}: the response grows without bound. A stiffness ripple near twice a natural frequency with little damping does this (a parametric instability; more damping or less ripple help), so does an input far beyond the loads of the static start (check its unit), and so does an input exchanged with a coupled model at intervals too long for the coupling"
        )
    }

    /// The warnings of the steps since the last call: what the run showed that real gears would
    /// not do, at most every ADVICE_INTERVAL a mesh.
    pub fn take_warnings(&mut self) -> Vec<StepWarning> {
        std::mem::take(&mut self.work.warnings)
    }

    /// Each mesh's friction coefficient until the next point of the tables' schedule: its law at
    /// the mean tooth force since the last point (the static force at the start) and the
    /// reference speed.
    fn take_friction_coefficients(&mut self) {
        for ((mu, m), stats) in self.run.friction.iter_mut().zip(&self.equations.assembly.meshes).zip(&self.run.table_load) {
            *mu = m.friction.as_ref().map_or(0.0, |f| f.coefficient(stats.force_mean().abs(), self.run.omega));
        }
    }

    /// The run after a step of h: time, reference angle and speed, the ramped inputs at their
    /// end values, the rigid motion of a free train taken out of u, tables at the mean load, the
    /// ledger's means and the heat.
    fn finish_step(&mut self, h: f64) {
        let n = self.equations.assembly.dimension();
        let total = Ledger::of(&self.equations.assembly).total();
        self.run.heat += self.run.state[2 * n + total];
        for (mean, integral) in self.run.ledger_means.iter_mut().zip(&self.run.state[2 * n..]) {
            *mean = integral / h;
        }
        let run = &mut self.run;
        let drive = &self.work.drive;
        let t_end = run.time + h;
        run.time = t_end;
        // Theta grows without bound: add its increments with Kahan's compensation, so that the
        // mesh phase after 1e5 steps carries no accumulated rounding.
        let increment = drive.theta(t_end) - drive.theta0 - run.theta_compensation;
        let theta = run.theta + increment;
        run.theta_compensation = (theta - run.theta) - increment;
        run.theta = theta;
        run.omega = drive.omega(t_end);
        for (p, d) in run.speed_offset.iter_mut().enumerate() {
            *d = drive.speed_offset(p, t_end);
        }
        for (value, rate) in run.port_input.iter_mut().zip(run.port_input_rate.iter_mut()) {
            *value += *rate * h;
            *rate = 0.0;
        }
        if self.equations.assembly.is_free() {
            self.rebase_rigid_motion();
        }
        // The load each mesh carried over the step: what its next change of sign is told against.
        for ((reference, largest), stats) in self.run.load_reference.iter_mut().zip(self.run.largest_load.iter_mut()).zip(&self.run.statistics) {
            *reference = stats.force_mean();
            *largest = largest.max(reference.abs());
        }
    }

    /// A prescribed reference speed that differs from the current one takes effect: the bodies
    /// keep their absolute speeds r Omega + u'.
    fn take_reference_speed(&mut self) {
        let n = self.assembly().dimension();
        if let Some(speed) = self.reference_speed_input() {
            let jump = speed - self.run.omega;
            if jump != 0.0 {
                for i in 0..n {
                    self.run.state[n + i] -= self.equations.assembly.rigid[i] * jump;
                }
                self.run.omega = speed;
            }
        }
    }

    /// The equations of motion with the inputs held as they are now (as the next `step` takes
    /// them), the state they start from and the largest internal step, handed to `run`: for
    /// integrating the same model with another integrator (`cargo xtask bench` compares a
    /// crate's). None for a train whose stiffness jumps: its segments between jumps are this
    /// simulation's own.
    pub fn with_equations<R>(&mut self, run: impl FnOnce(&Dynamics, &[f64], f64) -> R) -> Option<R> {
        if self.work.jump_times {
            return None;
        }
        self.take_reference_speed();
        self.fill_drive();
        let max_step = self.max_step(self.run.omega);
        let levels = vec![Cell::new(None); self.assembly().meshes.len()];
        let dynamics = Dynamics {
            assembly: &self.equations.assembly,
            waveforms: &self.work.waveforms,
            drive: &self.work.drive,
            error_scale: &self.equations.error_scale,
            level_phases: &levels,
            friction: &self.run.friction,
            mesh_forces: &self.work.mesh_forces,
        };
        Some(run(&dynamics, &self.run.state, max_step))
    }

    /// Moves the rigid-body part of u (its M-projection on r) into Theta and Omega, so that u
    /// stays a small deviation in a train that turns freely. q itself is unchanged.
    fn rebase_rigid_motion(&mut self) {
        let asm = &self.equations.assembly;
        let n = asm.dimension();
        let mr = asm.mass.component_mul(&asm.rigid);
        let generalized_mass = asm.rigid.dot(&mr);
        let (u, rest) = self.run.state.split_at_mut(n);
        let du = &mut rest[..n];
        let angle: f64 = mr.iter().zip(u.iter()).map(|(a, b)| a * b).sum::<f64>() / generalized_mass;
        let rate: f64 = mr.iter().zip(du.iter()).map(|(a, b)| a * b).sum::<f64>() / generalized_mass;
        for i in 0..n {
            u[i] -= asm.rigid[i] * angle;
            du[i] -= asm.rigid[i] * rate;
        }
        self.run.theta += angle;
        self.run.omega += rate;
    }
}

/// What a step showed that real gears would not do, and whether the inputs may have caused it
/// (for a co-simulation: a coupling at too long steps).
#[derive(Debug, Clone, PartialEq)]
pub struct StepWarning {
    pub message: String,
    pub from_inputs: bool,
}

/// The prescribed motions and loads from the run's time on, with its inputs held and ramped at
/// their rates: reference acceleration `acceleration`.
fn drive_from(asm: &Assembly, run: &RunState, acceleration: f64, drive: &mut PortDrive) {
    drive.t0 = run.time;
    drive.theta0 = run.theta;
    drive.omega0 = run.omega;
    drive.acceleration = acceleration;
    let refill = |list: &mut Vec<f64>, values: &mut dyn Iterator<Item = f64>| {
        list.clear();
        list.extend(values);
    };
    refill(&mut drive.speed_offset0, &mut run.speed_offset.iter().copied());
    refill(&mut drive.speed_offset_rate, &mut asm.speed_ports.iter().map(|sp| run.port_input[sp.port.0] - sp.ratio * run.omega));
    refill(&mut drive.speed_offset_acceleration, &mut asm.speed_ports.iter().map(|sp| run.port_input_rate[sp.port.0] - sp.ratio * acceleration));
    refill(&mut drive.port_torque, &mut asm.torque_ports.iter().map(|tp| run.port_input[tp.port.0]));
    refill(&mut drive.port_torque_rate, &mut asm.torque_ports.iter().map(|tp| run.port_input_rate[tp.port.0]));
}

/// The outputs of the run now.
impl Simulation {
    fn split_state(&self) -> (&[f64], &[f64]) {
        let n = self.assembly().dimension();
        (&self.run.state[..n], &self.run.state[n..2 * n])
    }

    /// A mesh's state now, its jumping parts (a rectangular wave's level, a spur contact's pairs)
    /// at the level the next step integrates from (`jumps::level_at`).
    pub fn mesh(&self, i: usize) -> MeshState {
        let (u, du) = self.split_state();
        let m = &self.assembly().meshes[i];
        let level = jumps::level_at(m, self.run.omega, m.phase(self.run.theta, self.run.omega, u, du).0);
        mesh_state_at_level(m, &self.work.waveforms[i], self.run.theta, self.run.omega, u, du, level)
    }

    /// A flanks mesh's face load factor K_Hbeta and loaded contact ratio at the force and
    /// phase it has now (1 and 0 while it carries nothing); None for another waveform.
    pub fn flank_indicators(&self, i: usize) -> Option<(f64, f64)> {
        let m = &self.assembly().meshes[i];
        let state = self.mesh(i);
        let (u, _) = self.split_state();
        if m.excitation.solves_contact() {
            let level = jumps::level_at(m, self.run.omega, state.phase).unwrap_or(state.phase);
            let indicators = m.excitation.contact_indicators(&self.work.waveforms[i], state.phase, level, state.dte, m.backlash, state.contact)?;
            return Some(if state.contact != 0.0 && state.force != 0.0 { indicators } else { (1.0, 0.0) });
        }
        let torque = state.force * m.driving_torque_per_force();
        let (factor, pairs) = m.excitation.flank_indicators(torque, m.tilt_misalignment(u), m.excitation.contact_phase(state.phase))?;
        Some(if state.contact > 0.0 && state.force > 0.0 { (factor, pairs) } else { (1.0, 0.0) })
    }

    /// A mesh's waveforms at the load it carries now.
    pub fn mesh_waveforms(&self, i: usize) -> &Waveforms {
        &self.work.waveforms[i]
    }

    pub fn mesh_statistics(&self, i: usize) -> &StepStatistics {
        &self.run.statistics[i]
    }

    /// Speed of a member, rad/s.
    pub fn gear_speed(&self, member: usize) -> f64 {
        let (_, du) = self.split_state();
        let i = self.assembly().member_dofs[member].rotation;
        self.assembly().rigid[i] * self.run.omega + du[i]
    }

    /// Torque a closed clutch transmits, N m (0 while open).
    pub fn clutch_torque(&self, c: usize) -> f64 {
        let (u, du) = self.split_state();
        self.assembly().clutches[c].as_ref().map_or(0.0, |s| s.torque(u, du))
    }

    /// Torque a closed brake takes from its member, N m (0 while open).
    pub fn brake_torque(&self, b: usize) -> f64 {
        let (u, du) = self.split_state();
        self.assembly().brakes[b].as_ref().map_or(0.0, |s| s.torque(u, du))
    }

    /// Translation of a member's body, m (0 in a rigid direction).
    pub fn gear_translation(&self, member: usize, axis: Axis) -> f64 {
        let (u, _) = self.split_state();
        self.assembly().member_dofs[member].translation[axis as usize].map_or(0.0, |i| u[i])
    }

    /// Tilt of a member's body about x or y, rad (0 for a body rigid in tilt).
    pub fn gear_tilt(&self, member: usize, axis: Axis) -> f64 {
        let (u, _) = self.split_state();
        self.assembly().member_dofs[member].tilt.map_or(0.0, |t| u[t[axis as usize]])
    }

    /// Moment a bearing's k_tilt transmits to the housing about x or y, N m.
    pub fn bearing_moment(&self, b: usize, axis: Axis) -> f64 {
        let (u, du) = self.split_state();
        self.assembly().bearings[b].moments[axis as usize].as_ref().map_or(0.0, |s| s.force(u, du))
    }

    /// Force a bearing transmits to the housing along a housing axis, N: spring and damper in a
    /// flexible direction; in a rigid direction the body's support force (`support_force`),
    /// carried by the body's first bearing.
    pub fn bearing_force(&self, b: usize, axis: Axis) -> f64 {
        let (u, du) = self.split_state();
        let bearing = &self.assembly().bearings[b];
        let a = axis as usize;
        if bearing.springs[a].is_none() {
            return if bearing.carries_rigid[a] { self.support_force(bearing.body, axis) } else { 0.0 };
        }
        // The springs act in the frame the body translates in: turn x, y into the housing's.
        let spring = |axis: usize| bearing.springs[axis].as_ref().map_or(0.0, |s| s.force(u, du));
        let in_frame = [spring(0), spring(1), spring(2)];
        self.to_housing(in_frame, bearing.frame_rate)[a]
    }

    /// The force (N, housing axes) a body passes to the housing along a direction in which it
    /// is held rigidly: the loads of its meshes (their normal and friction forces), and of the
    /// planet pins on a carrier's body.
    pub fn support_force(&self, body: BodyId, axis: Axis) -> f64 {
        let (u, du) = self.split_state();
        let asm = self.assembly();
        let mut load = [0.0; 3];
        for (mi, m) in asm.meshes.iter().enumerate() {
            let sign = f64::from(u8::from(asm.body_of_member[m.gears[1].0] == body)) - f64::from(u8::from(asm.body_of_member[m.gears[0].0] == body));
            if sign != 0.0 {
                let normal = self.to_housing(m.normal, m.frame_rate);
                let state = self.mesh(mi);
                let force = sign * state.force;
                for (l, n) in load.iter_mut().zip(normal) {
                    *l += force * n;
                }
                if let Some(friction) = &m.friction {
                    let [tx, ty] = friction.across;
                    let across = self.to_housing([tx, ty, 0.0], m.frame_rate);
                    let force = sign * self.friction_force_in(mi, &state);
                    for (l, t) in load.iter_mut().zip(across) {
                        *l += force * t;
                    }
                }
            }
        }
        for pin in asm.pins.iter().filter(|p| p.carrier_body == body) {
            for spring in &pin.springs {
                let tension: f64 = spring.extension.iter().map(|&(i, w)| spring.k * w * u[i] + spring.c * w * du[i]).sum();
                let force = self.to_housing(spring.direction.map(|d| tension * d), pin.frame_rate);
                for (l, f) in load.iter_mut().zip(force) {
                    *l += f;
                }
            }
        }
        load[axis as usize]
    }

    /// A vector of a frame that turns at `frame_rate` Theta, in the housing's axes.
    fn to_housing(&self, [x, y, z]: [f64; 3], frame_rate: f64) -> [f64; 3] {
        if frame_rate == 0.0 {
            return [x, y, z];
        }
        let (s, c) = (frame_rate * self.run.theta).sin_cos();
        [c * x - s * y, s * x + c * y, z]
    }

    /// Angle (rad), speed (rad/s) and torque on the train (N m) at a port.
    pub fn port_angle(&self, port: usize) -> f64 {
        let (u, _) = self.split_state();
        let asm = self.assembly();
        if let Some(p) = asm.speed_ports.iter().position(|sp| sp.port.0 == port) {
            return asm.speed_ports[p].ratio * self.run.theta + self.run.speed_offset[p];
        }
        let tp = asm.torque_ports.iter().find(|tp| tp.port.0 == port).expect("every port is speed or torque driven");
        tp.ratio * self.run.theta + u[tp.node]
    }

    pub fn port_speed(&self, port: usize) -> f64 {
        let asm = self.assembly();
        if asm.speed_ports.iter().any(|sp| sp.port.0 == port) {
            return self.run.port_input[port];
        }
        let (_, du) = self.split_state();
        let tp = asm.torque_ports.iter().find(|tp| tp.port.0 == port).expect("every port is speed or torque driven");
        tp.ratio * self.run.omega + du[tp.node]
    }

    /// Torque the port shaft applies to the train, positive in its member's forward sense: the
    /// reaction of a speed-driven port, the input of a torque-driven one.
    pub fn port_torque(&self, port: usize) -> f64 {
        let asm = self.assembly();
        match asm.speed_ports.iter().position(|sp| sp.port.0 == port) {
            Some(p) => {
                let sp = &asm.speed_ports[p];
                let (u, du) = self.split_state();
                let rate = self.run.port_input[port] - sp.ratio * self.run.omega;
                sp.k * (self.run.speed_offset[p] - u[sp.gear_rotation]) + sp.c * (rate - du[sp.gear_rotation])
            }
            None => self.run.port_input[port],
        }
    }

    /// The torque a torque-driven port's shaft applies to the train now, N m, in the sense of
    /// `port_torque`: k (u_node - u_gear) + c (u_node' - u_gear'), which differs from the input
    /// torque by what the port node's inertia takes (a motor's shaft torque).
    pub fn port_shaft_torque(&self, port: usize) -> Option<f64> {
        let tp = self.assembly().torque_ports.iter().find(|tp| tp.port.0 == port)?;
        let (u, du) = self.split_state();
        Some(tp.k * (u[tp.node] - u[tp.gear_rotation]) + tp.c * (du[tp.node] - du[tp.gear_rotation]))
    }

    /// The rate of the state now, (u', u''), with the inputs as they are set and ramped (what
    /// the next step starts from).
    fn state_rate(&self) -> Vec<f64> {
        let mut drive = PortDrive::default();
        drive_from(self.assembly(), &self.run, self.reference_speed_rate(), &mut drive);
        let equations = &*self.equations;
        let dynamics = Dynamics {
            assembly: &equations.assembly,
            waveforms: &self.work.waveforms,
            drive: &drive,
            error_scale: &equations.error_scale,
            level_phases: &self.work.levels,
            friction: &self.run.friction,
            mesh_forces: &self.work.mesh_forces,
        };
        let mut rate = vec![0.0; self.run.state.len()];
        dynamics.derivative(self.run.time, &self.run.state, &mut rate);
        rate
    }

    /// The rates of a port's angle, speed and torque, rad/s, rad/s^2 and N m/s, from the
    /// equations of motion now (for a master that extrapolates the coupling).
    pub fn port_rates(&self, port: usize) -> [f64; 3] {
        let asm = self.assembly();
        let n = asm.dimension();
        let rate = self.state_rate();
        let (du, ddu) = rate.split_at(n);
        let alpha = self.reference_speed_rate();
        match asm.speed_ports.iter().position(|sp| sp.port.0 == port) {
            // T = k (delta - u_g) + c (delta' - u_g'), delta' = w_in - ratio Omega.
            Some(p) => {
                let sp = &asm.speed_ports[p];
                let offset_rate = self.run.port_input[port] - sp.ratio * self.run.omega;
                let offset_acceleration = self.run.port_input_rate[port] - sp.ratio * alpha;
                let torque_rate = sp.k * (offset_rate - du[sp.gear_rotation]) + sp.c * (offset_acceleration - ddu[sp.gear_rotation]);
                [self.port_speed(port), self.run.port_input_rate[port], torque_rate]
            }
            None => {
                let tp = asm.torque_ports.iter().find(|tp| tp.port.0 == port).expect("every port is speed or torque driven");
                [self.port_speed(port), tp.ratio * alpha + ddu[tp.node], self.run.port_input_rate[port]]
            }
        }
    }

    pub fn stage(&self, s: usize) -> &LoadSharing {
        &self.run.stages[s]
    }

    /// The friction force of mesh i now, N: across the line of action in the transverse plane,
    /// the force the first gear exerts on the second along e_z x l (l the line of action).
    pub fn mesh_friction_force(&self, i: usize) -> f64 {
        self.friction_force_in(i, &self.mesh(i))
    }

    /// The friction force of mesh i in its state s (`mesh_friction_force`).
    fn friction_force_in(&self, i: usize, s: &MeshState) -> f64 {
        let (m, w) = (&self.assembly().meshes[i], &self.work.waveforms[i]);
        let (_, du) = self.split_state();
        let level = jumps::level_at(m, self.run.omega, s.phase);
        mesh_friction(m, w, s, self.run.friction[i], self.run.omega, du, level).map_or(0.0, |(f, arms, _)| f * arms.sliding)
    }

    /// The friction coefficient mesh i runs with in this step, 1.
    pub fn mesh_friction_coefficient(&self, i: usize) -> f64 {
        self.run.friction[i]
    }

    /// Mean power over the last communication step, W: lost in mesh i (sliding friction and
    /// damping), in bearing b (its friction), in the whole train, and done on the train at port p.
    pub fn mesh_power_loss(&self, i: usize) -> f64 {
        self.run.ledger_means[self.ledger().mesh(i)]
    }

    pub fn bearing_power_loss(&self, b: usize) -> f64 {
        self.run.ledger_means[self.ledger().bearing(b)]
    }

    pub fn train_power_loss(&self) -> f64 {
        self.run.ledger_means[self.ledger().total()]
    }

    pub fn port_power(&self, p: usize) -> f64 {
        self.run.ledger_means[self.ledger().port(p)]
    }

    /// The train's efficiency over the last communication step, 1 - loss / (the power its ports
    /// put in), whichever way the power flows (a motor driving, a wheel regenerating): never
    /// above 1, as no loss is negative, where the ports' power out over in also counts the
    /// energy the train stored within the step; over whole mesh cycles of steady running the two
    /// agree. 0 while no power flows in, or where the losses exceed it (the stored energy pays
    /// them: a coast-down).
    pub fn train_efficiency(&self) -> f64 {
        let input: f64 = (0..self.ledger().ports).map(|p| self.port_power(p).max(0.0)).sum();
        if input > 0.0 {
            (1.0 - self.train_power_loss() / input).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// The heat the train's losses made since the start, J.
    pub fn train_heat(&self) -> f64 {
        self.run.heat
    }

    fn ledger(&self) -> Ledger {
        Ledger::of(self.assembly())
    }

    /// The vibration energy stored now, J: the kinetic energy of the bodies' absolute motion
    /// (1/2 (r Omega + u')^T M (r Omega + u')), the springs' (1/2 u^T K0 u with the speed ports'
    /// shafts wound against their prescribed nodes) and the tooth springs' (1/2 k f^2). Its
    /// change over a step is the ports' work less the losses (the trains whose carriers turn
    /// add the work of their frames' inertial forces).
    pub fn stored_energy(&self) -> f64 {
        let asm = self.assembly();
        let (u, du) = self.split_state();
        let kinetic: f64 = (0..asm.dimension()).map(|i| 0.5 * asm.mass[i] * (asm.rigid[i] * self.run.omega + du[i]).powi(2)).sum();
        let springs: f64 = asm.coupling.iter().map(|&(i, j, k, _)| 0.5 * k * u[i] * u[j]).sum();
        let ports: f64 =
            asm.speed_ports.iter().enumerate().map(|(p, sp)| sp.k * self.run.speed_offset[p] * (0.5 * self.run.speed_offset[p] - u[sp.gear_rotation])).sum();
        let teeth: f64 = (0..asm.meshes.len()).map(|i| self.mesh(i).energy()).sum();
        kinetic + springs + ports + teeth
    }

    /// Value of a coordinate of the deviation u (beam tilt and translation, for instance).
    pub fn coordinate(&self, dof: Dof) -> f64 {
        let i = self.assembly().dofs.iter().position(|d| *d == dof).expect("a coordinate of this model");
        self.run.state[i]
    }

    /// Deviation state [u, u'] (for tests and diagnostics).
    pub fn state(&self) -> &[f64] {
        &self.run.state[..2 * self.assembly().dimension()]
    }

    /// The integration segments of the last step: one, and two per stiffness jump it met.
    pub fn segments(&self) -> usize {
        self.work.segments
    }

    /// Upper bound of the stiffness jumps a step of h meets: the count its admission checks.
    pub fn jump_estimate(&self, h: f64) -> f64 {
        MeshJumps::estimate(&self.assembly().meshes, self.fastest_reference_speed(h), h)
    }

    /// Accepted internal integration steps so far.
    pub fn internal_steps(&self) -> u64 {
        self.run.integrator.steps
    }

    /// Rejected internal steps so far (each cost a right-hand side evaluation series).
    pub fn rejected_steps(&self) -> u64 {
        self.run.integrator.rejected
    }
}
