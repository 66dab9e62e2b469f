//! The equations of motion of `assembly` as a first-order system y = [u, u'] over one
//! communication step, with the port motions prescribed by the master held over the step.

use super::assembly::{Assembly, MeshElement};
use super::excitation::Waveforms;
use super::friction::{regularised_sign, FrictionArms, Sliding, SPIN_THRESHOLD};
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
    /// Mesh phase, cycles, and its rate, cycles/s.
    pub phase: f64,
    pub phase_rate: f64,
    pub stiffness: f64,
    /// Static transmission error e(phi), m, and de/dphi, m per cycle.
    pub ste: f64,
    pub ste_slope: f64,
    /// Dynamic transmission error v^T q, m.
    pub dte: f64,
    /// The compression of the tooth spring f(delta), delta = dte - ste (`dead_zone`), m, and the
    /// rate delta' of the approach, m/s.
    pub compression: f64,
    pub deformation_rate: f64,
    /// Normal tooth force k f(delta) + c delta', N.
    pub force: f64,
    /// Which flanks touch: 1 the driving flanks, 0 none (inside the backlash), -1 the back flanks.
    pub contact: f64,
    /// The stored energy of the tooth spring V, J.
    pub energy: f64,
    /// The reaction of the mesh's phase-dependent energy and damping on its phase, the
    /// generalized force per unit phase (N m per cycle): -dV/dphi - dR/dphi' with R the
    /// damping's c delta'^2 / 2. It acts on the phase's coordinates (phi = w . q): the shafts
    /// then pay for the work the waves do.
    pub phase_reaction: f64,
    /// A solved flanks contact's friction arms under the actual sliding (`friction`).
    pub arms: Option<FrictionArms>,
}

/// The compression below which touching flanks are reported as carrying nothing (`<mesh>.contact`
/// 0), m: 10 nm, a hundredth of a tooth's deflection under the lightest load a mesh is built for.
/// A mesh without backlash that rests unloaded otherwise reports each nanometre of vibration as
/// the load passing from one flank to the other.
pub const CONTACT_COMPRESSION: f64 = 1e-8;

impl MeshState {
    /// The stored energy of the tooth spring, J.
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// Which flanks carry the load, as `<mesh>.contact` reports it: `contact`, and 0 where the
    /// flanks touch under less than `CONTACT_COMPRESSION`.
    pub fn loaded_flanks(&self) -> f64 {
        if self.compression.abs() < CONTACT_COMPRESSION {
            0.0
        } else {
            self.contact
        }
    }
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
    let level = level_phase.unwrap_or(phase);
    let dte = m.project(u);
    if m.excitation.solves_contact() {
        return solved_contact_state(m, w, (phase, phase_rate), level, dte, omega, du);
    }
    let x = m.excitation.at_level(w, phase, level);
    let deformation_rate = m.project(du) - x.ste_slope * phase_rate;
    let (compression, contact) = dead_zone(dte - x.ste, m.backlash);
    let force = x.stiffness * compression + m.damping * deformation_rate;
    MeshState {
        phase,
        phase_rate,
        stiffness: x.stiffness,
        ste: x.ste,
        ste_slope: x.ste_slope,
        dte,
        compression,
        deformation_rate,
        force,
        contact,
        // V = k(phi) f^2 / 2 and R = c delta'^2 / 2: -dV/dphi - dR/dphi' = F e'(phi) - k'(phi) f^2 / 2.
        energy: 0.5 * x.stiffness * compression * compression,
        phase_reaction: force * x.ste_slope - 0.5 * x.stiffness_slope * compression * compression,
        arms: None,
    }
}

/// The state of a flanks mesh whose contact is solved where the integrator is (`excitation::
/// MeshExcitation::engage`): the spring's force from its potential V(dte, phi), and the reaction
/// -dV/dphi + c delta' e'(phi) on the phase.
#[inline(never)]
fn solved_contact_state(m: &MeshElement, w: &Waveforms, (phase, phase_rate): (f64, f64), level: f64, dte: f64, omega: f64, du: &[f64]) -> MeshState {
    let sliding = m.friction.as_ref().map(|f| f.sliding(omega, du));
    let c = m.excitation.engage(w, phase, level, dte, m.backlash, sliding.as_ref()).expect("a mesh that solves its contact");
    let deformation_rate = m.project(du) - c.ste_slope * phase_rate;
    let force = c.spring_force + m.damping * deformation_rate;
    MeshState {
        phase,
        phase_rate,
        stiffness: c.stiffness,
        ste: c.ste,
        ste_slope: c.ste_slope,
        dte,
        compression: c.spring_force / c.stiffness,
        deformation_rate,
        force,
        contact: c.contact,
        energy: c.energy,
        phase_reaction: c.phase_force + m.damping * deformation_rate * c.ste_slope,
        arms: sliding.map(|_| c.arms),
    }
}

/// The sliding friction of a mesh in state `s` with coefficient mu at reference speed omega and
/// deviation rates u': mu |F|, the arms under the actual sliding (`friction`) and that sliding,
/// while the teeth touch. A force against the mesh's sense (the listed driving gear driven, or
/// the back flanks) slides on the same line of action, as the mesh's spring acts on it.
#[inline]
pub fn mesh_friction(
    m: &MeshElement,
    w: &Waveforms,
    s: &MeshState,
    mu: f64,
    omega: f64,
    du: &[f64],
    level_phase: Option<f64>,
) -> Option<(f64, FrictionArms, Sliding)> {
    let friction = m.friction.as_ref()?;
    if mu == 0.0 || s.contact == 0.0 {
        return None;
    }
    let sliding = friction.sliding(omega, du);
    let arms = s.arms.unwrap_or_else(|| friction.arms(s.phase, level_phase.unwrap_or(s.phase), w.friction_arms(), &sliding));
    Some((mu * s.force.abs(), arms, sliding))
}

/// The integrals a communication step accumulates beside the state (J), at the end of y: per
/// mesh its loss (sliding friction and damping), per bearing its friction loss, the whole
/// train's loss (every damper besides), per port the work it did on the train.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ledger {
    pub meshes: usize,
    pub bearings: usize,
    pub ports: usize,
}

impl Ledger {
    pub fn of(asm: &Assembly) -> Ledger {
        Ledger { meshes: asm.meshes.len(), bearings: asm.bearings.len(), ports: asm.speed_ports.len() + asm.torque_ports.len() }
    }

    /// How many integrals it holds.
    pub fn count(&self) -> usize {
        self.meshes + self.bearings + 1 + self.ports
    }

    pub fn mesh(&self, i: usize) -> usize {
        i
    }

    pub fn bearing(&self, i: usize) -> usize {
        self.meshes + i
    }

    pub fn total(&self) -> usize {
        self.meshes + self.bearings
    }

    pub fn port(&self, p: usize) -> usize {
        self.meshes + self.bearings + 1 + p
    }
}

/// The right-hand side M^-1 (f - C0 u' - K0 u - sum_i F_i v_i) of the assembled equations, with
/// the reactions of the meshes' phase-dependent energy, the friction of teeth and bearings, and
/// the integrals of the `Ledger`.
pub struct Dynamics<'a> {
    pub assembly: &'a Assembly,
    /// Per mesh, its waveforms at the load it carries.
    pub waveforms: &'a [Waveforms],
    pub drive: &'a PortDrive,
    pub error_scale: &'a [f64],
    /// Per mesh, the phase at which a jumping stiffness takes its level during the current
    /// integration segment (None: the mesh has no jumps).
    pub level_phases: &'a [Cell<Option<f64>>],
    /// Per mesh, its friction coefficient over the step (0: none).
    pub friction: &'a [f64],
    /// Per mesh, its normal force and its friction force across the line of action in the
    /// evaluation under way (a buffer: the bearings' loads).
    pub mesh_forces: &'a [Cell<[f64; 2]>],
}

impl Dynamics<'_> {
    pub fn mesh_state(&self, mesh: usize, t: f64, u: &[f64], du: &[f64]) -> MeshState {
        let level = self.level_phases.get(mesh).and_then(Cell::get);
        mesh_state_at_level(&self.assembly.meshes[mesh], &self.waveforms[mesh], self.drive.theta(t), self.drive.omega(t), u, du, level)
    }

    /// The ledger's layout.
    pub fn ledger(&self) -> Ledger {
        Ledger::of(self.assembly)
    }
}

impl OdeSystem for Dynamics<'_> {
    fn dimension(&self) -> usize {
        2 * self.assembly.dimension() + self.ledger().count()
    }

    fn derivative(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let asm = self.assembly;
        let n = asm.dimension();
        let ledger = self.ledger();
        let (u, du) = (&y[..n], &y[n..2 * n]);
        let (dq, rest) = dy.split_at_mut(n);
        let (acc, losses) = rest.split_at_mut(n);
        dq.copy_from_slice(du);
        acc.iter_mut().for_each(|a| *a = 0.0);
        losses.iter_mut().for_each(|l| *l = 0.0);
        for &(i, j, k, c) in &asm.coupling {
            acc[i] -= k * u[j] + c * du[j];
        }
        // The dampers of C0 dissipate u'^T C0 u' (they do no work on the rigid motion).
        let mut dissipation: f64 = asm.dissipation.iter().map(|&(i, j, c)| c * du[i] * du[j]).sum();
        let omega = self.drive.omega(t);
        for (p, tp) in asm.torque_ports.iter().enumerate() {
            let torque = self.drive.port_torque(p, t);
            acc[tp.node] += torque;
            losses[ledger.port(tp.port.0)] = torque * (tp.ratio * omega + du[tp.node]);
        }
        for (p, sp) in asm.speed_ports.iter().enumerate() {
            let (offset, rate) = (self.drive.speed_offset(p, t), self.drive.speed_offset_rate(p, t));
            acc[sp.gear_rotation] += sp.k * offset + sp.c * rate;
            let torque = sp.k * (offset - u[sp.gear_rotation]) + sp.c * (rate - du[sp.gear_rotation]);
            losses[ledger.port(sp.port.0)] = torque * (sp.ratio * omega + rate);
            // Its damper, c (delta_p' - u_g')^2, of which u'^T C0 u' holds c u_g'^2.
            dissipation += sp.c * rate * (rate - 2.0 * du[sp.gear_rotation]);
        }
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
        for (mi, ((m, w), level)) in asm.meshes.iter().zip(self.waveforms).zip(self.level_phases).enumerate() {
            let s = mesh_state_at_level(m, w, theta, omega, u, du, level.get());
            for &(i, c) in &m.v {
                acc[i] -= c * s.force;
            }
            let reaction = s.phase_reaction;
            if reaction != 0.0 {
                for &(i, weight) in &m.phase_terms {
                    acc[i] += reaction * weight;
                }
            }
            let mut loss = m.damping * s.deformation_rate * s.deformation_rate;
            let mut across = 0.0;
            if let Some((f, arms, sliding)) = mesh_friction(m, w, &s, self.friction[mi], omega, du, level.get()) {
                let friction = m.friction.as_ref().expect("a mesh with friction has its vectors");
                // Q = -f (A_0 g_0 + A_1 g_s + A_2 g_z); its loss -Q . (r Omega + u') = f sum w sigma v.
                for (terms, arm) in [(&friction.base, arms.sliding), (&friction.along_path, arms.lever), (&friction.across_face, arms.across)] {
                    for &(i, g) in terms {
                        acc[i] -= f * arm * g;
                    }
                }
                loss += f * sliding.power(&arms);
                across = f * arms.sliding;
            }
            self.mesh_forces[mi].set([s.force, across]);
            losses[ledger.mesh(mi)] = loss;
            dissipation += loss;
        }
        for (b, bearing) in asm.bearings.iter().enumerate() {
            let Some(friction) = &bearing.friction else { continue };
            // Against the body's actual spin r Omega + u' (a body that stands still loses nothing).
            let spin = asm.rigid[friction.rotation] * omega + du[friction.rotation];
            if spin == 0.0 {
                continue;
            }
            let sense = regularised_sign(spin, SPIN_THRESHOLD);
            let mut load = [0.0; 3];
            for (axis, spring) in bearing.springs.iter().enumerate() {
                if let Some(spring) = spring {
                    load[axis] = spring.force(u, du);
                }
            }
            for &(mesh, axis, normal, across) in &bearing.rigid_loads {
                let [force, friction] = self.mesh_forces[mesh].get();
                load[axis] += normal * force + across * friction;
            }
            let torque = sense * friction.torque((load[0] * load[0] + load[1] * load[1] + load[2] * load[2]).sqrt());
            acc[friction.rotation] -= torque;
            let loss = torque * spin;
            losses[ledger.bearing(b)] = loss;
            dissipation += loss;
        }
        losses[ledger.total()] = dissipation;
        for (a, inverse) in acc.iter_mut().zip(&asm.inverse_mass) {
            *a *= inverse;
        }
    }

    fn error_scale(&self) -> &[f64] {
        self.error_scale
    }

    /// The state u, u'; the ledger's integrals after it are not controlled.
    fn controlled(&self) -> usize {
        2 * self.assembly.dimension()
    }
}
