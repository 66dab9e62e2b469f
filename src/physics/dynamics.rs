//! The equations of motion of `assembly` as a first-order system y = [u, u'] over one
//! communication step, with the port motions prescribed by the master held over the step.

use super::assembly::{Assembly, MeshElement};
use super::excitation::Waveforms;
use crate::solver::OdeSystem;
use std::cell::Cell;

/// The prescribed motion and loads over one communication step: values at its start and
/// their first derivatives (inputs ramp linearly within a step when the master gives
/// derivatives, FMI 2.0 canInterpolateInputs).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PortDrive {
    /// Start of the step, s.
    pub t0: f64,
    /// Reference angle Theta at t0, its rate and its acceleration, rad, rad/s, rad/s^2.
    pub theta0: f64,
    pub omega0: f64,
    pub acceleration: f64,
    /// Per speed port (order of `Assembly::speed_ports`): node angle minus its rigid-body
    /// angle, delta_p = theta_p - ratio_p Theta, at t0, its rate and acceleration.
    pub speed_offset0: Vec<f64>,
    pub speed_offset_rate: Vec<f64>,
    pub speed_offset_acceleration: Vec<f64>,
    /// Per torque port (order of `Assembly::torque_ports`): torque on the node at t0 and its
    /// rate, N m and N m/s.
    pub port_torque: Vec<f64>,
    pub port_torque_rate: Vec<f64>,
}

impl PortDrive {
    pub fn theta(&self, t: f64) -> f64 {
        let tau = t - self.t0;
        self.theta0 + tau * (self.omega0 + 0.5 * self.acceleration * tau)
    }

    pub fn omega(&self, t: f64) -> f64 {
        self.omega0 + self.acceleration * (t - self.t0)
    }

    pub fn speed_offset(&self, p: usize, t: f64) -> f64 {
        let tau = t - self.t0;
        self.speed_offset0[p] + tau * (self.speed_offset_rate[p] + 0.5 * self.speed_offset_acceleration[p] * tau)
    }

    pub fn speed_offset_rate(&self, p: usize, t: f64) -> f64 {
        self.speed_offset_rate[p] + self.speed_offset_acceleration[p] * (t - self.t0)
    }

    pub fn port_torque(&self, p: usize, t: f64) -> f64 {
        self.port_torque[p] + self.port_torque_rate[p] * (t - self.t0)
    }
}

/// The state of one mesh at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshState {
    /// Mesh phase, cycles.
    pub phase: f64,
    pub stiffness: f64,
    /// Static transmission error e(phi), m.
    pub ste: f64,
    /// Dynamic transmission error v^T q, m.
    pub dte: f64,
    /// Normal tooth force k f(delta) + c delta', delta = dte - ste, N.
    pub force: f64,
    /// Which flanks touch: 1 the driving flanks, 0 none (inside the backlash), -1 the back flanks.
    pub contact: f64,
}

/// The dead zone of a mesh with backlash b ([Jin et al. 2018]): the compression of the tooth spring for
/// an approach delta along the normal, and which flanks touch. With b = 0 it is delta itself.
/// The viscous term c delta' (oil film and tooth damping) acts throughout, as in the classic
/// backlash model of a gear pair, so the force stays continuous when the teeth part or meet
/// and the error-controlled integrator sees kinks, not jumps: it neither chatters nor steps
/// over a contact change without noticing.
pub fn dead_zone(delta: f64, backlash: f64) -> (f64, f64) {
    if delta >= 0.0 {
        (delta, 1.0)
    } else if delta > -backlash {
        (0.0, 0.0)
    } else {
        (delta + backlash, -1.0)
    }
}

/// The state of a mesh with waveforms `w` at reference angle and speed theta, omega.
pub fn mesh_state(m: &MeshElement, w: &Waveforms, theta: f64, omega: f64, u: &[f64], du: &[f64]) -> MeshState {
    mesh_state_at_level(m, w, theta, omega, u, du, None)
}

/// `mesh_state` with the level of a jumping stiffness taken at `level_phase` when given.
#[inline(always)]
pub fn mesh_state_at_level(m: &MeshElement, w: &Waveforms, theta: f64, omega: f64, u: &[f64], du: &[f64], level_phase: Option<f64>) -> MeshState {
    let (phase, phase_rate) = m.phase(theta, omega, u, du);
    let (stiffness, ste, ste_slope) = m.excitation.at_level(w, phase, level_phase.unwrap_or(phase));
    let dte = m.project(u);
    let deformation_rate = m.project(du) - ste_slope * phase_rate;
    let (compression, contact) = dead_zone(dte - ste, m.backlash);
    let force = stiffness * compression + m.damping * deformation_rate;
    MeshState { phase, stiffness, ste, dte, force, contact }
}

/// The right-hand side M^-1 (f - C0 u' - K0 u - sum_i F_i v_i) of the assembled equations.
pub struct Dynamics<'a> {
    pub assembly: &'a Assembly,
    /// Per mesh, its waveforms at the load it carries.
    pub waveforms: &'a [Waveforms],
    pub drive: &'a PortDrive,
    pub error_scale: &'a [f64],
    /// Per mesh, the phase at which a jumping stiffness takes its level during the current
    /// integration segment (None: the mesh has no jumps).
    pub level_phases: &'a [Cell<Option<f64>>],
}

impl Dynamics<'_> {
    pub fn mesh_state(&self, mesh: usize, t: f64, u: &[f64], du: &[f64]) -> MeshState {
        let level = self.level_phases.get(mesh).and_then(Cell::get);
        mesh_state_at_level(&self.assembly.meshes[mesh], &self.waveforms[mesh], self.drive.theta(t), self.drive.omega(t), u, du, level)
    }
}

impl OdeSystem for Dynamics<'_> {
    fn dimension(&self) -> usize {
        2 * self.assembly.dimension()
    }

    fn derivative(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let asm = self.assembly;
        let n = asm.dimension();
        let (u, du) = y.split_at(n);
        let (dq, acc) = dy.split_at_mut(n);
        dq.copy_from_slice(du);
        acc.iter_mut().for_each(|a| *a = 0.0);
        for &(i, j, k, c) in &asm.coupling {
            acc[i] -= k * u[j] + c * du[j];
        }
        for (p, tp) in asm.torque_ports.iter().enumerate() {
            acc[tp.node] += self.drive.port_torque(p, t);
        }
        for (p, sp) in asm.speed_ports.iter().enumerate() {
            acc[sp.gear_rotation] += sp.k * self.drive.speed_offset(p, t) + sp.c * self.drive.speed_offset_rate(p, t);
        }
        let omega = self.drive.omega(t);
        for frame in &asm.frames {
            frame.add_inertial_forces(omega, self.drive.acceleration, u, du, acc);
        }
        for body in &asm.tilting {
            body.add_inertial_moments(omega, self.drive.acceleration, u, du, acc);
        }
        // -M r Theta'': the inertia of the prescribed rigid-body acceleration.
        if self.drive.acceleration != 0.0 {
            for i in 0..n {
                acc[i] -= asm.mass[i] * asm.rigid[i] * self.drive.acceleration;
            }
        }
        let theta = self.drive.theta(t);
        for ((m, w), level) in asm.meshes.iter().zip(self.waveforms).zip(self.level_phases) {
            let force = mesh_state_at_level(m, w, theta, omega, u, du, level.get()).force;
            for &(i, c) in &m.v {
                acc[i] -= c * force;
            }
        }
        for (a, inverse) in acc.iter_mut().zip(&asm.inverse_mass) {
            *a *= inverse;
        }
    }

    fn error_scale(&self) -> &[f64] {
        self.error_scale
    }
}
