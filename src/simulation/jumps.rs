//! The stiffness jumps of rectangular waves, and the jumps of a spur mesh's friction, as the events of the integration (`solver::driver`):
//! per mesh, the interval between two jumps its phase is in. The wave's level is held over the
//! interval (evaluated at its middle), so that no internal step meets the jump whatever the
//! small vibratory part of the phase does.

use crate::physics::assembly::MeshElement;
use crate::physics::dynamics::{mesh_state_at_level, Ledger, PortDrive};
use crate::physics::excitation::Waveforms;
use crate::solver::driver::Events;
use std::cell::Cell;

/// The interval between two jumps of a mesh's stiffness that its phase is in: `level` is its
/// middle, and `next` the phase of its end in the direction of turning (+1 or -1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JumpInterval {
    next: f64,
    pub level: f64,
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

/// The interval between jumps a mesh at `phase` is in, turning at reference speed omega: None
/// without jumps or at rest.
fn interval_at(m: &MeshElement, omega: f64, phase: f64) -> Option<JumpInterval> {
    let jumps = m.jumps();
    let direction = (m.cycles_per_theta * omega).signum();
    (!jumps.is_empty() && omega != 0.0).then(|| JumpInterval::at(jumps, phase, direction))
}

/// The level a mesh's jumping right-hand side takes at `phase` (None without jumps): what a step
/// that starts there integrates, and so what its outputs show.
pub fn level_at(m: &MeshElement, omega: f64, phase: f64) -> Option<f64> {
    interval_at(m, omega, phase).map(|i| i.level)
}

/// The jumps of every mesh over one communication step.
pub struct MeshJumps<'a> {
    pub meshes: &'a [MeshElement],
    /// The number of coordinates n of the state y = [u, u', ...].
    pub dimension: usize,
    pub drive: &'a PortDrive,
    /// Per mesh whose stiffness jumps, its interval now.
    pub intervals: &'a mut [Option<JumpInterval>],
    /// Per mesh, the phase its wave's level is taken at (shared with the right-hand side).
    pub levels: &'a [Cell<Option<f64>>],
    /// Per mesh, its waveforms; per coordinate 1 / M_ii (the impulse of a jump); the ledger's
    /// layout (what an impulse cannot pay).
    pub waveforms: &'a [Waveforms],
    pub inverse_mass: &'a [f64],
    pub ledger: Ledger,
}

impl MeshJumps<'_> {
    /// Per mesh whose stiffness jumps, the interval its phase is in at the step's start, in the
    /// direction the driving gear turns; the levels the right-hand side takes.
    pub fn start(meshes: &[MeshElement], n: usize, drive: &PortDrive, y: &[f64], intervals: &mut [Option<JumpInterval>], levels: &[Cell<Option<f64>>]) {
        let (u, du) = (&y[..n], &y[n..2 * n]);
        for ((m, interval), level) in meshes.iter().zip(intervals.iter_mut()).zip(levels) {
            *interval = interval_at(m, drive.omega0, m.phase(drive.theta0, drive.omega0, u, du).0);
            level.set(interval.map(|i| i.level));
        }
    }

    /// An upper bound of the jumps a step of length h meets at reference speeds up to `omega`
    /// (the rigid rotation; every mesh counted, also those that jump together): a mesh whose
    /// cycle holds n jumps meets at most (floor(L) + 1) n of them in L cycles.
    pub fn estimate(meshes: &[MeshElement], omega: f64, h: f64) -> f64 {
        meshes
            .iter()
            .map(|m| {
                let per_cycle = m.jumps().len() as f64;
                if per_cycle == 0.0 {
                    0.0
                } else {
                    ((m.cycles_per_theta * omega).abs() * h).floor().mul_add(per_cycle, per_cycle)
                }
            })
            .sum()
    }

    /// The integration segments the driver may take for `jumps` jumps: an approach and an
    /// arrival per jump, the last segment, and room for the vibration to move the mesh phases
    /// a little beyond the rigid rotation's count.
    pub fn segment_limit(jumps: f64) -> usize {
        (2.2 * jumps).ceil() as usize + 64
    }
}

impl Events for MeshJumps<'_> {
    fn time_to_next(&self, t: f64, y: &[f64], due: &mut [f64]) {
        let (u, du) = (&y[..self.dimension], &y[self.dimension..2 * self.dimension]);
        let (theta, omega) = (self.drive.theta(t), self.drive.omega(t));
        for ((d, m), interval) in due.iter_mut().zip(self.meshes).zip(self.intervals.iter()) {
            *d = interval.map_or(f64::INFINITY, |i| i.time_to_next(m.phase(theta, omega, u, du)));
        }
    }

    fn pass(&mut self, m: usize, t: f64, y: &mut [f64]) {
        let mesh = &self.meshes[m];
        let before = self.levels[m].get();
        self.intervals[m] = self.intervals[m].map(|i| i.following(mesh.jumps()));
        self.levels[m].set(self.intervals[m].map(|i| i.level));
        let (Some(before), Some(after)) = (before, self.levels[m].get()) else { return };
        let n = self.dimension;
        let w = &self.waveforms[m];
        let (theta, omega, u, du) = (self.drive.theta(t), self.drive.omega(t), &y[..n], &y[n..2 * n]);
        let s = mesh_state_at_level(mesh, w, theta, omega, u, du, Some(before));
        let energy = mesh_state_at_level(mesh, w, theta, omega, u, du, Some(after)).energy - s.energy;
        if energy == 0.0 || s.phase_rate == 0.0 {
            return;
        }
        // The impulse p w_j changes the kinetic energy by p phi' + a p^2, a = sum w_j^2 / (2 M_j):
        // it takes exactly dV (the root near -dV / phi'). Where the phase's motion holds less
        // (a stiffer wave met at a crawl), p = -phi' / (2 a) takes all it holds and stops the
        // phase; the ledger books the rest, dV - phi'^2 / (4 a), as a negative loss so that the
        // balance stays whole.
        let a: f64 = mesh.phase_terms.iter().map(|&(i, weight)| 0.5 * weight * weight * self.inverse_mass[i]).sum();
        let discriminant = s.phase_rate * s.phase_rate - 4.0 * a * energy;
        let impulse = if discriminant >= 0.0 {
            -2.0 * energy / (s.phase_rate + s.phase_rate.signum() * discriminant.sqrt())
        } else {
            let unpaid = energy - s.phase_rate * s.phase_rate / (4.0 * a);
            let ledger = &mut y[2 * n..];
            ledger[self.ledger.mesh(m)] -= unpaid;
            ledger[self.ledger.total()] -= unpaid;
            -s.phase_rate / (2.0 * a)
        };
        let du = &mut y[n..2 * n];
        for &(i, weight) in &mesh.phase_terms {
            du[i] += impulse * weight * self.inverse_mass[i];
        }
    }
}
