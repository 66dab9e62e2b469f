//! A running gear-train model: the assembled equations, the state, the inputs held over a
//! communication step and the integrator. This is what the FMI layer steps; it knows no FMI.

use crate::physics::assembly::{Assembly, Axis, Dof};
use crate::physics::dynamics::{dead_zone, mesh_state, Dynamics, MeshState, PortDrive};
use crate::physics::geometry;
use crate::physics::modal::{mode_energy, natural_modes, Mode, ModeEnergy};
use crate::signals::{LoadSharing, StepStatistics};
use crate::snapshot::Reader;
use crate::solver::{Integrator, Solver, SolverError};
use crate::train::{Port, Train, TrainError};
use nalgebra::DVector;

/// Displacement scale of the error control, m: errors are controlled relative to
/// max(|u|, this) along the line of action (1 um, the scale of a transmission-error ripple).
const DISPLACEMENT_SCALE: f64 = 1e-6;
/// Internal steps per period of the highest excited mesh harmonic, at least: a guard against
/// steps that skip whole excitation periods; each step samples the excitation at six stages,
/// and error control decides below it (`cargo xtask bench` measures the DTE error).
const STEPS_PER_HARMONIC_PERIOD: f64 = 2.0;

#[derive(Debug, Clone)]
pub struct Simulation {
    pub assembly: Assembly,
    pub modes: Vec<Mode>,
    /// Where each mode's energy sits (same order as `modes`).
    pub mode_energies: Vec<ModeEnergy>,
    /// Per port: the prescribed speed (speed-driven) or torque (torque-driven) input, and its
    /// time derivative over the next step.
    port_input: Vec<f64>,
    port_input_rate: Vec<f64>,
    time: f64,
    /// Reference angle Theta, the rounding its compensated sum still owes, and its rate.
    theta: f64,
    theta_compensation: f64,
    omega: f64,
    /// delta_p per speed port.
    speed_offset: Vec<f64>,
    /// [u, u'].
    state: Vec<f64>,
    error_scale: Vec<f64>,
    integrator: Solver,
    harmonics: usize,
    statistics: Vec<StepStatistics>,
    stages: Vec<LoadSharing>,
    /// Mesh states at the latest internal step (a buffer of the step observer).
    mesh_states: Vec<MeshState>,
    mesh_names: Vec<String>,
    port_names: Vec<String>,
    /// |dte| beyond which a run is taken to grow without bound, m.
    runaway_limit: f64,
}

/// Stiffness jumps closer in time than this, s, are taken as one instant.
const SIMULTANEOUS_JUMPS: f64 = 1e-9;
/// A communication step that meets more stiffness jumps than this is refused.
const MAX_JUMP_SEGMENTS: usize = 400_000;

/// The interval between two jumps of a mesh's stiffness that its phase is in: the level of the
/// rectangular wave is held over it (evaluated at `level`, its middle), and `next` is the
/// phase of its end in the direction of turning (+1 or -1).
#[derive(Debug, Clone, Copy, PartialEq)]
struct JumpInterval {
    next: f64,
    level: f64,
    direction: f64,
}

impl JumpInterval {
    /// The interval at `phase`; a jump exactly at `phase` counts as behind.
    fn at(jumps: &[f64], phase: f64, direction: f64) -> JumpInterval {
        let (mut ahead, mut behind) = (f64::INFINITY, f64::INFINITY);
        let (mut next, mut previous) = (phase, phase);
        let base = phase.floor();
        for k in [base - 1.0, base, base + 1.0, base + 2.0] {
            for &f in jumps {
                let distance = (k + f - phase) * direction;
                if distance > 0.0 && distance < ahead {
                    (ahead, next) = (distance, k + f);
                } else if distance <= 0.0 && -distance < behind {
                    (behind, previous) = (-distance, k + f);
                }
            }
        }
        JumpInterval { next, level: 0.5 * (previous + next), direction }
    }

    /// The interval after `next`.
    fn following(self, jumps: &[f64]) -> JumpInterval {
        JumpInterval::at(jumps, self.next, self.direction)
    }

    /// Time until the phase reaches `next`, from the phase and its rate (0 when already there;
    /// infinite when the mesh does not move toward it).
    fn time_to_next(self, (phase, rate): (f64, f64)) -> f64 {
        if rate * self.direction <= 0.0 {
            return f64::INFINITY;
        }
        ((self.next - phase) / rate).max(0.0)
    }
}

/// A run is taken to grow without bound when a dynamic TE exceeds this many times the
/// largest static TE (and 1 um): no gear pair survives that, and a linear model with
/// parametric excitation can (seed 000, "Results and discussion").
const RUNAWAY_FACTOR: f64 = 1e3;
/// A communication step that needs more internal steps than this is refused (it would run
/// for minutes) rather than started.
const MAX_INTERNAL_STEPS: f64 = 2e6;

/// The radius that turns a member's rotation into a length: a gear's reference radius, a
/// carrier's radius.
fn member_radius(train: &Train, assembly: &Assembly, member: usize) -> f64 {
    match train.carrier_set(member) {
        Some(s) => assembly.carrier_radius[s],
        None => 0.5 * geometry::reference_diameter(&train.gears[member]),
    }
}

impl Simulation {
    /// Assembles the model of a validated train, with the ports' start values as inputs.
    pub fn new(train: &Train) -> Result<Simulation, TrainError> {
        let assembly = Assembly::new(train)?;
        let modes = natural_modes(&assembly);
        let mode_energies = modes.iter().map(|m| mode_energy(&assembly, m, train)).collect();
        let n = assembly.dimension();
        let omega_max = 2.0 * std::f64::consts::PI * modes.last().map_or(1.0, |m| m.frequency.max(1.0));
        let mut error_scale = vec![0.0; 2 * n];
        for (i, dof) in assembly.dofs.iter().enumerate() {
            let length_per_unit = match dof {
                Dof::Rotation(m) => member_radius(train, &assembly, *m),
                Dof::PortRotation(p) => member_radius(train, &assembly, train.member_index(&train.ports[*p].gear).expect("validated")),
                Dof::Translation(..) | Dof::BeamTranslation(_) => 1.0,
                Dof::BeamTilt(b) => train.beams[*b].arm,
            };
            error_scale[i] = DISPLACEMENT_SCALE / length_per_unit;
            error_scale[n + i] = omega_max * DISPLACEMENT_SCALE / length_per_unit;
        }
        let harmonics = assembly.meshes.iter().map(|m| m.excitation.harmonics()).max().unwrap_or(1);
        let port_input = train.ports.iter().map(Port::start_input).collect();
        let mut sim = Simulation {
            modes,
            mode_energies,
            port_input_rate: vec![0.0; train.ports.len()],
            port_input,
            time: 0.0,
            theta: 0.0,
            theta_compensation: 0.0,
            omega: 0.0,
            speed_offset: vec![0.0; assembly.speed_ports.len()],
            state: vec![0.0; 2 * n],
            error_scale,
            integrator: Solver::new(train.solver.method, train.solver.tolerance),
            harmonics,
            statistics: vec![StepStatistics::default(); assembly.meshes.len()],
            stages: train.stages.iter().map(|s| LoadSharing::new(s.meshes.iter().map(|m| train.mesh_index(m).expect("validated")).collect())).collect(),
            mesh_states: Vec::with_capacity(assembly.meshes.len()),
            mesh_names: train.meshes.iter().map(|m| m.name.clone()).collect(),
            port_names: train.ports.iter().map(|p| p.name.clone()).collect(),
            runaway_limit: f64::INFINITY,
            assembly,
        };
        sim.omega = sim.reference_speed_input().unwrap_or_else(|| train.ports[sim.assembly.kinematics.reference_port].start_speed());
        Ok(sim)
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn port_input(&self, port: usize) -> f64 {
        self.port_input[port]
    }

    /// Sets the speed (rad/s) of a speed-driven port or the torque (N m) of a torque-driven one;
    /// it holds from the next step on.
    pub fn set_port_input(&mut self, port: usize, value: f64) {
        self.port_input[port] = value;
    }

    /// Sets the rate of change of a port input over the next step (rad/s^2 or N m/s); the input
    /// then ramps linearly and, after the step, holds its end value with a zero rate.
    pub fn set_port_input_rate(&mut self, port: usize, rate: f64) {
        self.port_input_rate[port] = rate;
    }

    fn reference_speed_rate(&self) -> f64 {
        let reference = self.assembly.kinematics.reference_port;
        self.assembly.speed_ports.iter().find(|sp| sp.port == reference).map_or(0.0, |sp| self.port_input_rate[sp.port])
    }

    fn reference_speed_input(&self) -> Option<f64> {
        let reference = self.assembly.kinematics.reference_port;
        self.assembly.speed_ports.iter().find(|sp| sp.port == reference).map(|sp| self.port_input[sp.port])
    }

    fn drive(&self) -> PortDrive {
        let acceleration = self.reference_speed_rate();
        PortDrive {
            t0: self.time,
            theta0: self.theta,
            omega0: self.omega,
            acceleration,
            speed_offset0: self.speed_offset.clone(),
            speed_offset_rate: self.assembly.speed_ports.iter().map(|sp| self.port_input[sp.port] - sp.ratio * self.omega).collect(),
            speed_offset_acceleration: self.assembly.speed_ports.iter().map(|sp| self.port_input_rate[sp.port] - sp.ratio * acceleration).collect(),
            port_torque: self.assembly.torque_ports.iter().map(|tp| self.port_input[tp.port]).collect(),
            port_torque_rate: self.assembly.torque_ports.iter().map(|tp| self.port_input_rate[tp.port]).collect(),
        }
    }

    /// Starts at time t0 in the static equilibrium of the mean-stiffness system under the
    /// current inputs (in the frame of the rigid-body acceleration for a free train), at rest
    /// relative to the rigid-body rotation.
    pub fn initialize(&mut self, t0: f64) -> Result<(), SolverError> {
        self.time = t0;
        self.theta = 0.0;
        self.theta_compensation = 0.0;
        if let Some(speed) = self.reference_speed_input() {
            self.omega = speed;
        }
        self.speed_offset.iter_mut().for_each(|d| *d = 0.0);
        let n = self.assembly.dimension();
        let mut u = self.static_equilibrium()?;
        // Tables that follow the torque: the equilibrium load selects the table, which changes
        // the equilibrium a little; a few fixed-point passes settle both.
        if self.assembly.meshes.iter().any(|m| m.excitation.follows_torque()) {
            for _ in 0..4 {
                for m in &mut self.assembly.meshes {
                    let force = m.excitation.mean_stiffness() * (m.project(u.as_slice()) - m.excitation.mean_ste());
                    m.excitation.set_torque(force * m.driving_torque_per_force());
                }
                u = self.static_equilibrium()?;
            }
        }
        self.state.iter_mut().for_each(|s| *s = 0.0);
        self.state[..n].copy_from_slice(u.as_slice());
        self.reset_statistics();
        let states: Vec<MeshState> = (0..self.assembly.meshes.len()).map(|i| self.mesh(i)).collect();
        for stage in &mut self.stages {
            stage.start(&states);
        }
        let largest_static = states.iter().map(|s| s.dte.abs()).fold(1e-6, f64::max);
        self.runaway_limit = RUNAWAY_FACTOR * largest_static;
        self.check_port_speeds()
    }

    /// Speed-driven ports must prescribe speeds the gear ratios allow: otherwise their shafts
    /// wind up without bound.
    fn check_port_speeds(&self) -> Result<(), SolverError> {
        let Some(reference) = self.reference_speed_input() else {
            return Ok(());
        };
        let reference_port = self.assembly.kinematics.reference_port;
        for sp in &self.assembly.speed_ports {
            let expected = sp.ratio * reference;
            let speed = self.port_input[sp.port];
            if (speed - expected).abs() > 1e-9 * expected.abs().max(1e-3) {
                return Err(SolverError::Refused(format!(
                    "the speed-driven ports disagree with the gear ratios: {}.speed must be {expected} rad/s ({} times {}.speed = {reference} rad/s), not {speed} rad/s",
                    self.port_names[sp.port], sp.ratio, self.port_names[reference_port]
                )));
            }
        }
        Ok(())
    }

    /// u of the static equilibrium of the mean-stiffness system under the current inputs. A
    /// mesh with backlash may rest on its back flanks (a reversed load) or, in a parallel path,
    /// apart: the flanks in contact are found by repeating the linear solve with each mesh's
    /// dead-zone branch until no branch changes.
    fn static_equilibrium(&self) -> Result<DVector<f64>, SolverError> {
        let mut contact = vec![1.0; self.assembly.meshes.len()];
        let mut u = self.static_equilibrium_with(&contact)?;
        for _ in 0..2 * contact.len() + 2 {
            let next: Vec<f64> = self
                .assembly
                .meshes
                .iter()
                .zip(&contact)
                .map(|(m, &flank)| {
                    let delta = m.project(u.as_slice()) - m.excitation.mean_ste();
                    // A driving contact that would pull carries a reversed load: try the back
                    // flanks first (the gap in between holds no load).
                    if flank > 0.0 && delta < 0.0 {
                        -1.0
                    } else {
                        dead_zone(delta, m.backlash).1
                    }
                })
                .collect();
            if next == contact {
                break;
            }
            contact = next;
            match self.static_equilibrium_with(&contact) {
                Ok(v) => u = v,
                // The meshes apart leave some body unheld: keep the last solution.
                Err(_) => break,
            }
        }
        Ok(u)
    }

    /// The static equilibrium with the given flanks in contact (1 driving, 0 apart, -1 back).
    fn static_equilibrium_with(&self, contact: &[f64]) -> Result<DVector<f64>, SolverError> {
        let n = self.assembly.dimension();
        let drive = self.drive();
        let mut f = DVector::zeros(n);
        for (tp, torque) in self.assembly.torque_ports.iter().zip(&drive.port_torque) {
            f[tp.node] += torque;
        }
        // k (v.u - e - b) on the back flanks, k (v.u - e) on the driving ones.
        for (m, &flank) in self.assembly.meshes.iter().zip(contact).filter(|(_, &flank)| flank != 0.0) {
            let preload = m.excitation.mean_stiffness() * (m.excitation.mean_ste() - if flank < 0.0 { m.backlash } else { 0.0 });
            for &(i, c) in &m.v {
                f[i] += c * preload;
            }
        }
        let mut k = self.assembly.mean_stiffness_with(|m| contact[m] != 0.0);
        // In a turning carrier frame: the centrifugal load m Omega^2 (p + x) at the start speed.
        for frame in &self.assembly.frames {
            let rate = frame.rate_per_theta * drive.omega0;
            for b in &frame.bodies {
                f[b.x] += b.mass * rate * rate * b.place[0];
                f[b.y] += b.mass * rate * rate * b.place[1];
            }
            for (i, value) in frame.stiffness(drive.omega0) {
                k[(i, i)] += value;
            }
        }
        if self.assembly.is_free() {
            // K u = f - M r a with a = r^T f / r^T M r; the term gamma M r r^T M fixes r^T M u = 0.
            let mr = self.assembly.mass.component_mul(&self.assembly.rigid);
            let generalized_mass = self.assembly.rigid.dot(&mr);
            let acceleration = self.assembly.rigid.dot(&f) / generalized_mass;
            f -= &mr * acceleration;
            let gamma = k.diagonal().max() / (generalized_mass * generalized_mass);
            k += &mr * mr.transpose() * gamma;
        }
        let cholesky = k.cholesky().ok_or_else(|| SolverError::Diverged {
            time: self.time,
            reason: "the mean-stiffness matrix is not positive definite: some coordinate is held by no spring".into(),
        })?;
        Ok(cholesky.solve(&f))
    }

    fn reset_statistics(&mut self) {
        let (t, theta, omega) = (self.time, self.theta, self.omega);
        let n = self.assembly.dimension();
        let (u, du) = self.state.split_at(n);
        for (m, stats) in self.assembly.meshes.iter().zip(self.statistics.iter_mut()) {
            stats.start(t, &mesh_state(m, theta, omega, u, du));
        }
    }

    /// The largest internal step at reference speed `omega`: a fraction of the shortest period of
    /// the excitation (the highest harmonic of the fastest mesh).
    fn max_step(&self, omega: f64) -> f64 {
        // An explicit method resolves every mode (half a period of the highest); an L-stable
        // implicit one damps what it does not resolve.
        let modal_limit = if self.integrator.resolves_every_mode() { 0.5 / self.modes.last().map_or(1.0, |m| m.frequency.max(1.0)) } else { f64::INFINITY };
        let fastest_mesh = self.assembly.meshes.iter().map(|m| (m.cycles_per_theta * omega).abs()).fold(0.0, f64::max);
        if fastest_mesh > 0.0 {
            modal_limit.min(1.0 / (fastest_mesh * self.harmonics as f64 * STEPS_PER_HARMONIC_PERIOD))
        } else {
            modal_limit
        }
    }

    /// Advances by h with the inputs held; the statistics then cover this step.
    pub fn step(&mut self, h: f64) -> Result<(), SolverError> {
        self.check_port_speeds()?;
        // At the fastest the reference turns during the step: a new prescribed speed, ramped.
        let speed = self.reference_speed_input().unwrap_or(self.omega);
        let max_step = self.max_step(speed.abs().max((speed + self.reference_speed_rate() * h).abs()));
        if h / max_step > MAX_INTERNAL_STEPS {
            return Err(SolverError::Refused(format!(
                "a step of {h} s needs over {MAX_INTERNAL_STEPS:e} internal steps (the dynamics need steps below {max_step:.3e} s): use shorter communication steps"
            )));
        }
        let n = self.assembly.dimension();
        self.take_reference_speed();
        // Each communication step starts the integrator afresh (what it derived from the last
        // step, such as an implicit method's Jacobian, is taken again): a restored FMU state
        // then continues exactly as the original.
        self.integrator.restart();
        self.reset_statistics();
        let drive = self.drive();
        let mut intervals = self.jump_intervals(&drive);
        self.integrator.set_max_step(max_step);
        let dynamics = Dynamics {
            assembly: &self.assembly,
            drive: &drive,
            error_scale: &self.error_scale,
            level_phases: intervals.iter().map(|i| std::cell::Cell::new(i.map(|i| i.level))).collect(),
        };
        let meshes = &self.assembly.meshes;
        let statistics = &mut self.statistics;
        let stages = &mut self.stages;
        let states = &mut self.mesh_states;
        let limit = self.runaway_limit;
        let mut runaway = None;
        let t_end = self.time + h;
        let integrator = &mut self.integrator;
        let mut observe = |t: f64, y: &[f64]| {
            let (u, du) = y.split_at(n);
            states.clear();
            states.extend((0..meshes.len()).map(|m| dynamics.mesh_state(m, t, u, du)));
            for (s, stats) in states.iter().zip(statistics.iter_mut()) {
                stats.add(t, s);
            }
            for stage in stages.iter_mut() {
                stage.add(states);
            }
            // NaN counts as a runaway too.
            match states.iter().position(|s| s.dte.is_nan() || s.dte.abs() > limit) {
                Some(m) => {
                    runaway = Some((t, m, states[m].dte));
                    false
                }
                None => true,
            }
        };
        // Integrate from jump to jump of the stiffness waveforms, so that no internal step
        // straddles a discontinuity (the derivative after a jump is a new start). A jump's time
        // is predicted from the phase and its rate; the integration stops at 99 % of the way,
        // predicts again over the short rest (error ~ u'' tau^2, far below a nanosecond) and
        // switches the level there. The second prediction is needed: from a whole step away
        // the phase's vibration puts the jump tens of nanoseconds off, and FaceGearSplit's DTE
        // then errs by several per cent.
        let mut result = Ok(());
        let mut t = self.time;
        let mut approached = None;
        let mut segments = 0usize;
        let mut due = Vec::with_capacity(meshes.len());
        while t < t_end {
            let (u, du) = self.state.split_at(n);
            let (theta, omega) = (drive.theta(t), drive.omega(t));
            due.clear();
            due.extend(
                meshes.iter().zip(&intervals).map(|(mesh, interval)| interval.map_or(f64::INFINITY, |i| i.time_to_next(mesh.phase(theta, omega, u, du)))),
            );
            let next = due.iter().copied().enumerate().min_by(|a, b| a.1.total_cmp(&b.1));
            let (target, switch) = match next {
                Some((m, dt)) if t + dt < t_end => {
                    if approached != Some(m) && dt > SIMULTANEOUS_JUMPS {
                        approached = Some(m);
                        (t + 0.99 * dt, None)
                    } else {
                        (t + dt, Some(dt))
                    }
                }
                _ => (t_end, None),
            };
            if target > t {
                result = integrator.advance(&dynamics, t, &mut self.state, target, &mut observe);
                if result.is_err() {
                    break;
                }
                t = target;
            }
            // Every mesh whose jump falls on this instant switches with it (meshes driven by
            // one pinion jump together): no sample may see one switched and the other not.
            if let Some(dt) = switch {
                for m in (0..due.len()).filter(|&m| due[m] <= dt + SIMULTANEOUS_JUMPS) {
                    let jumps = meshes[m].excitation.jumps();
                    intervals[m] = intervals[m].map(|i| i.following(jumps));
                    dynamics.level_phases[m].set(intervals[m].map(|i| i.level));
                }
                // A new start after the jump; the approach point before it is none (the
                // integrator keeps its last derivative there).
                integrator.new_segment();
                approached = None;
            }
            segments += 1;
            if segments > MAX_JUMP_SEGMENTS {
                result = Err(SolverError::Refused(format!("a step of {h} s meets over {MAX_JUMP_SEGMENTS} stiffness jumps: use shorter communication steps")));
                break;
            }
        }
        if let Some((t, m, dte)) = runaway {
            return Err(SolverError::Diverged {
                time: t,
                reason: format!(
                    "mesh {}: the dynamic TE reached {dte:.3e} m, over {RUNAWAY_FACTOR} times the static TE: the response grows without bound (a parametric instability of the linear model)",
                    self.mesh_names[m]
                ),
            });
        }
        result?;
        self.time = t_end;
        // Theta grows without bound: add its increments with Kahan's compensation, so that the
        // mesh phase after 1e5 steps carries no accumulated rounding.
        let increment = drive.theta(t_end) - drive.theta0 - self.theta_compensation;
        let theta = self.theta + increment;
        self.theta_compensation = (theta - self.theta) - increment;
        self.theta = theta;
        self.omega = drive.omega(t_end);
        for (p, d) in self.speed_offset.iter_mut().enumerate() {
            *d = drive.speed_offset(p, t_end);
        }
        // The ramped inputs hold their end values.
        for (value, rate) in self.port_input.iter_mut().zip(self.port_input_rate.iter_mut()) {
            *value += *rate * h;
            *rate = 0.0;
        }
        if self.assembly.is_free() {
            self.rebase_rigid_motion();
        }
        // Tables that follow the torque take the mean load of the step just done.
        for (m, stats) in self.assembly.meshes.iter_mut().zip(&self.statistics) {
            if m.excitation.follows_torque() {
                m.excitation.set_torque(stats.force_mean() * m.driving_torque_per_force());
            }
        }
        Ok(())
    }

    /// A prescribed reference speed that differs from the current one takes effect: the bodies
    /// keep their absolute speeds r Omega + u'.
    fn take_reference_speed(&mut self) {
        let n = self.assembly.dimension();
        if let Some(speed) = self.reference_speed_input() {
            let jump = speed - self.omega;
            if jump != 0.0 {
                for i in 0..n {
                    self.state[n + i] -= self.assembly.rigid[i] * jump;
                }
                self.omega = speed;
            }
        }
    }

    /// The equations of motion with the inputs held as they are now (as the next `step` takes
    /// them), the state they start from and the largest internal step, handed to `run`: for
    /// integrating the same model with another integrator (`cargo xtask bench` compares a
    /// crate's). None for a train whose stiffness jumps: its segments between jumps are this
    /// simulation's own.
    pub fn with_equations<R>(&mut self, run: impl FnOnce(&Dynamics, &[f64], f64) -> R) -> Option<R> {
        if self.assembly.meshes.iter().any(|m| !m.excitation.jumps().is_empty()) {
            return None;
        }
        self.take_reference_speed();
        let drive = self.drive();
        let dynamics = Dynamics {
            assembly: &self.assembly,
            drive: &drive,
            error_scale: &self.error_scale,
            level_phases: self.assembly.meshes.iter().map(|_| std::cell::Cell::new(None)).collect(),
        };
        Some(run(&dynamics, &self.state, self.max_step(self.omega)))
    }

    /// Per mesh whose stiffness jumps, the interval between jumps that its phase is in at the
    /// step's start, in the direction the driving gear turns.
    fn jump_intervals(&self, drive: &PortDrive) -> Vec<Option<JumpInterval>> {
        let n = self.assembly.dimension();
        let (u, du) = self.state.split_at(n);
        self.assembly
            .meshes
            .iter()
            .map(|m| {
                let jumps = m.excitation.jumps();
                let direction = (m.cycles_per_theta * drive.omega0).signum();
                (!jumps.is_empty() && drive.omega0 != 0.0).then(|| JumpInterval::at(jumps, m.phase(drive.theta0, drive.omega0, u, du).0, direction))
            })
            .collect()
    }

    /// Moves the rigid-body part of u (its M-projection on r) into Theta and Omega, so that u
    /// stays a small deviation in a train that turns freely. q itself is unchanged.
    fn rebase_rigid_motion(&mut self) {
        let n = self.assembly.dimension();
        let mr = self.assembly.mass.component_mul(&self.assembly.rigid);
        let generalized_mass = self.assembly.rigid.dot(&mr);
        let (u, du) = self.state.split_at_mut(n);
        let angle: f64 = mr.iter().zip(u.iter()).map(|(a, b)| a * b).sum::<f64>() / generalized_mass;
        let rate: f64 = mr.iter().zip(du.iter()).map(|(a, b)| a * b).sum::<f64>() / generalized_mass;
        for i in 0..n {
            u[i] -= self.assembly.rigid[i] * angle;
            du[i] -= self.assembly.rigid[i] * rate;
        }
        self.theta += angle;
        self.omega += rate;
    }

    fn split_state(&self) -> (&[f64], &[f64]) {
        self.state.split_at(self.assembly.dimension())
    }

    pub fn mesh(&self, i: usize) -> MeshState {
        let (u, du) = self.split_state();
        mesh_state(&self.assembly.meshes[i], self.theta, self.omega, u, du)
    }

    pub fn mesh_statistics(&self, i: usize) -> &StepStatistics {
        &self.statistics[i]
    }

    /// Speed of a gear, rad/s.
    pub fn gear_speed(&self, g: usize) -> f64 {
        let (_, du) = self.split_state();
        let i = self.assembly.member_dofs[g].rotation;
        self.assembly.rigid[i] * self.omega + du[i]
    }

    /// Torque a closed clutch transmits, N m (0 while open).
    pub fn clutch_torque(&self, c: usize) -> f64 {
        let (u, du) = self.split_state();
        self.assembly.clutches[c].as_ref().map_or(0.0, |s| s.torque(u, du))
    }

    /// Torque a closed brake takes from its member, N m (0 while open).
    pub fn brake_torque(&self, b: usize) -> f64 {
        let (u, du) = self.split_state();
        self.assembly.brakes[b].as_ref().map_or(0.0, |s| s.torque(u, du))
    }

    /// Translation of a gear's body, m (0 in a rigid direction).
    pub fn gear_translation(&self, g: usize, axis: Axis) -> f64 {
        let (u, _) = self.split_state();
        self.assembly.member_dofs[g].translation[axis as usize].map_or(0.0, |i| u[i])
    }

    /// Force a bearing transmits to the housing along a global axis, N: spring and damper in a
    /// flexible direction; in a rigid direction the mesh load on the body, carried by the
    /// gear's first bearing.
    pub fn bearing_force(&self, b: usize, axis: Axis) -> f64 {
        let (u, du) = self.split_state();
        let bearing = &self.assembly.bearings[b];
        let a = axis as usize;
        if let (Some((k, c)), Some(i)) = (bearing.springs[a], self.assembly.member_dofs[bearing.gear].translation[a]) {
            return k * u[i] + c * du[i];
        }
        if !bearing.carries_rigid[a] {
            return 0.0;
        }
        let mut load = 0.0;
        for (mi, m) in self.assembly.meshes.iter().enumerate() {
            let force = self.mesh(mi).force;
            if m.gears[0] == bearing.gear {
                load -= force * m.normal[a];
            }
            if m.gears[1] == bearing.gear {
                load += force * m.normal[a];
            }
        }
        load
    }

    /// Angle (rad), speed (rad/s) and torque on the train (N m) at a port.
    pub fn port_angle(&self, port: usize) -> f64 {
        let (u, _) = self.split_state();
        if let Some(p) = self.assembly.speed_ports.iter().position(|sp| sp.port == port) {
            return self.assembly.speed_ports[p].ratio * self.theta + self.speed_offset[p];
        }
        let tp = self.assembly.torque_ports.iter().find(|tp| tp.port == port).expect("every port is speed or torque driven");
        tp.ratio * self.theta + u[tp.node]
    }

    pub fn port_speed(&self, port: usize) -> f64 {
        if self.assembly.speed_ports.iter().any(|sp| sp.port == port) {
            return self.port_input[port];
        }
        let (_, du) = self.split_state();
        let tp = self.assembly.torque_ports.iter().find(|tp| tp.port == port).expect("every port is speed or torque driven");
        tp.ratio * self.omega + du[tp.node]
    }

    /// Torque the port shaft applies to the train, positive in the running direction: the
    /// reaction of a speed-driven port, the input of a torque-driven one.
    pub fn port_torque(&self, port: usize) -> f64 {
        match self.assembly.speed_ports.iter().position(|sp| sp.port == port) {
            Some(p) => {
                let sp = &self.assembly.speed_ports[p];
                let (u, du) = self.split_state();
                let rate = self.port_input[port] - sp.ratio * self.omega;
                sp.k * (self.speed_offset[p] - u[sp.gear_rotation]) + sp.c * (rate - du[sp.gear_rotation])
            }
            None => self.port_input[port],
        }
    }

    pub fn stage(&self, s: usize) -> &LoadSharing {
        &self.stages[s]
    }

    /// Value of a coordinate of the deviation u (beam tilt and translation, for instance).
    pub fn coordinate(&self, dof: Dof) -> f64 {
        let i = self.assembly.dofs.iter().position(|d| *d == dof).expect("a coordinate of this model");
        self.state[i]
    }

    /// The running state as numbers (FMU-state serialization); `load` of a simulation built
    /// from the same parameters restores it exactly.
    pub fn save(&self, out: &mut Vec<f64>) {
        out.extend([self.time, self.theta, self.theta_compensation, self.omega, self.runaway_limit]);
        out.extend(&self.port_input);
        out.extend(&self.port_input_rate);
        out.extend(&self.speed_offset);
        out.extend(&self.state);
        out.extend(self.integrator.history());
        for s in &self.statistics {
            s.save(out);
        }
        for s in &self.stages {
            s.save(out);
        }
        out.extend(self.assembly.meshes.iter().map(|m| m.excitation.torque()));
    }

    pub fn load(&mut self, r: &mut Reader) -> Result<(), String> {
        self.time = r.number()?;
        self.theta = r.number()?;
        self.theta_compensation = r.number()?;
        self.omega = r.number()?;
        self.runaway_limit = r.number()?;
        r.fill(&mut self.port_input)?;
        r.fill(&mut self.port_input_rate)?;
        r.fill(&mut self.speed_offset)?;
        r.fill(&mut self.state)?;
        let mut history = [0.0; 3];
        r.fill(&mut history)?;
        self.integrator.set_history(history);
        for s in &mut self.statistics {
            s.load(r)?;
        }
        for s in &mut self.stages {
            s.load(r)?;
        }
        for m in &mut self.assembly.meshes {
            let torque = r.number()?;
            if m.excitation.follows_torque() {
                m.excitation.set_torque(torque);
            }
        }
        Ok(())
    }

    /// Deviation state [u, u'] (for tests and diagnostics).
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    /// Accepted internal integration steps so far.
    pub fn internal_steps(&self) -> u64 {
        self.integrator.steps()
    }

    /// Rejected internal steps so far (each cost a right-hand side evaluation series).
    pub fn rejected_steps(&self) -> u64 {
        self.integrator.rejected_steps()
    }
}
