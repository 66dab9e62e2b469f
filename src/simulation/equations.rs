//! What every run of one parameter set shares, immutable: the assembled equations, their
//! natural modes, the integrator's error weights and the names that messages use.

use crate::error::{Error, Result};
use crate::model::{Member, MeshId, Model};
use crate::physics::assembly::{Assembly, Dof};
use crate::physics::geometry;
use crate::physics::modal::{self, mode_energy, natural_modes, Mode, ModeEnergy};
use crate::physics::plausibility;
use crate::solver::{LinearPart, RankOne};
use nalgebra::DVector;
use std::sync::Arc;

/// Displacement scale of the error control, m: errors are controlled relative to
/// max(|u|, this) along the line of action (1 um, the scale of a transmission-error ripple).
const DISPLACEMENT_SCALE: f64 = 1e-6;

/// Natural frequencies above this are not gear-train dynamics but a mistyped mass or
/// stiffness; the integrator's step would follow them to a standstill.
const MAX_NATURAL_FREQUENCY: f64 = 1e6;

#[derive(Debug, Clone)]
pub struct Equations {
    pub assembly: Assembly,
    /// The elastic modes of the mean-stiffness system at reference speed `mode_speed` (rad/s:
    /// the spin of the bodies that tilt), ascending.
    pub modes: Vec<Mode>,
    pub mode_speed: f64,
    /// Where each mode's energy sits (same order as `modes`).
    pub mode_energies: Vec<ModeEnergy>,
    /// Error weight per component of [u, u'].
    pub error_scale: Vec<f64>,
    /// The most harmonics of any mesh's excitation, which the step must resolve.
    pub harmonics: usize,
    /// Per stage, its meshes.
    pub stages: Vec<Vec<MeshId>>,
    pub mesh_names: Vec<String>,
    /// Per mesh, the normal module of its driving gear, m: a TE beyond it has no teeth to act on.
    pub mesh_modules: Vec<f64>,
    /// Per mesh, the ISO 6336-2 nominal contact stress per square root of the normal tooth
    /// force, Pa/N^0.5 (None where the standard does not cover the kind).
    pub contact_stress_per_root_force: Vec<Option<f64>>,
    pub port_names: Vec<String>,
    pub bearing_names: Vec<String>,
    /// Per port, its start speed, rad/s (the reference speed of a train without a speed port),
    /// and the start value of its input (speed or torque).
    pub start_speeds: Vec<f64>,
    pub start_inputs: Vec<f64>,
    /// The part of the equations an implicit-explicit integrator takes implicitly.
    pub linear_part: Option<Arc<LinearPart>>,
    /// The largest step at which an explicit integrator keeps every mode stable, s.
    pub explicit_step_limit: f64,
}

/// The constant linear part of the equations: M, K0 and C0 with each mesh's mean stiffness and
/// its damping along its line of action. What varies (the stiffness ripple about the mean, the
/// transmission error, the inertial forces of spinning bodies and frames, friction, the ports)
/// is the rest. The mean is the no-load waveform's: a flanks mesh's load moves it a little,
/// and the explicit part carries the difference.
fn linear_part(asm: &Assembly) -> Option<Arc<LinearPart>> {
    let meshes = asm.meshes.iter().map(|m| RankOne { v: m.v.clone(), stiffness: m.excitation.mean_stiffness(m.excitation.waveforms()), damping: m.damping });
    LinearPart::new(asm.mass.iter().copied().collect(), asm.coupling.clone(), meshes.collect()).map(Arc::new)
}

/// The largest explicit step that keeps every mode stable (`solver::stable_step`), from each
/// mode's damping ratio phi^T C phi / (2 omega phi^T M phi).
fn explicit_step_limit(asm: &Assembly, modes: &[Mode]) -> f64 {
    // phi^T C phi with C = C0 + sum_i c_i v_i v_i^T, phi^T M phi, over the shape's parts.
    let damping = |p: &[f64]| {
        let shape = DVector::from_column_slice(p);
        (&asm.c0 * &shape).dot(&shape) + asm.meshes.iter().map(|m| m.damping * m.project(p).powi(2)).sum::<f64>()
    };
    let mass = |p: &[f64]| p.iter().zip(&asm.mass).map(|(x, m)| m * x * x).sum::<f64>();
    crate::solver::stable_step(modes.iter().map(|mode| {
        let omega = 2.0 * std::f64::consts::PI * mode.frequency;
        (omega, mode.parts().map(damping).sum::<f64>() / (2.0 * omega * mode.parts().map(mass).sum::<f64>()))
    }))
}

/// The highest natural frequency of ascending modes, Hz (1 Hz for a train without elastic modes).
fn highest_frequency(modes: &[Mode]) -> f64 {
    modes.last().map_or(1.0, |m| m.frequency.max(1.0))
}

/// The radius that turns a member's rotation into a length: a gear's reference radius, a
/// carrier's radius.
fn member_radius(model: &Model, assembly: &Assembly, member: crate::model::MemberId) -> f64 {
    match model.member(member) {
        Member::Carrier(s) => assembly.carrier_radius[s.0],
        Member::Gear(g) => 0.5 * geometry::reference_diameter(&model.gears[g]),
    }
}

impl Equations {
    /// Assembles a resolved model; refuses one whose geometry, kinematics or natural
    /// frequencies do not form a gear train.
    pub fn new(model: &Model) -> Result<Equations> {
        let assembly = Assembly::new(model)?;
        // The modes at the start speed of the reference port: the spin of the bodies that tilt.
        let mode_speed = Self::file_mode_speed(model, &assembly);
        let modes = natural_modes(&assembly, mode_speed);
        if let Some(highest) = modes.last().filter(|m| m.frequency > MAX_NATURAL_FREQUENCY) {
            let part = modal::part_name(model, mode_energy(&assembly, highest, model).dominant_part());
            let spring = modal::strain_shares(&assembly, highest, model)
                .into_iter()
                .next()
                .map_or_else(String::new, |(name, share)| format!(" and strains {name} most ({:.0} % of its strain energy)", 100.0 * share));
            return Err(Error::invalid(
                "train",
                format!(
                    "the highest natural frequency is {:.3e} Hz, above {MAX_NATURAL_FREQUENCY:e} Hz: that mode moves {part} most{spring}. A mass or inertia far too small for its stiffnesses does this; check their units (kg, kg m^2, N/m)",
                    highest.frequency
                ),
            ));
        }
        let mode_energies = modes.iter().map(|m| mode_energy(&assembly, m, model)).collect();
        let n = assembly.dimension();
        let omega_max = 2.0 * std::f64::consts::PI * highest_frequency(&modes);
        // The ledger's integrals after u, u' are not controlled (`Dynamics::controlled`); for an
        // integrator that controls every component, their weight is nil.
        let mut error_scale = vec![1e30; 2 * n + crate::physics::dynamics::Ledger::of(&assembly).count()];
        for (i, dof) in assembly.dofs.iter().enumerate() {
            let length_per_unit = match *dof {
                // A tilt theta moves the teeth at radius r by r theta.
                Dof::Rotation(m) | Dof::Tilt(m, _) => member_radius(model, &assembly, m),
                Dof::PortRotation(p) => member_radius(model, &assembly, model.ports[p].member),
                Dof::Translation(..) | Dof::BeamTranslation(_) => 1.0,
                Dof::BeamTilt(b) => model.beams[b].arm,
            };
            error_scale[i] = DISPLACEMENT_SCALE / length_per_unit;
            error_scale[n + i] = omega_max * DISPLACEMENT_SCALE / length_per_unit;
        }
        let explicit_step_limit = explicit_step_limit(&assembly, &modes);
        Ok(Equations {
            explicit_step_limit,
            harmonics: assembly.meshes.iter().map(|m| m.excitation.harmonics()).max().unwrap_or(1),
            modes,
            mode_speed,
            mode_energies,
            error_scale,
            stages: model.stages.values().map(|s| s.meshes.clone()).collect(),
            mesh_names: model.meshes.values().map(|m| m.name.clone()).collect(),
            bearing_names: model.bearings.values().map(|b| b.name.clone()).collect(),
            mesh_modules: model.meshes.values().map(|m| model.gears[m.gears[0]].normal_module).collect(),
            contact_stress_per_root_force: model
                .meshes
                .values()
                .zip(&assembly.meshes)
                .map(|(m, e)| plausibility::contact_stress_per_root_force(m.gears.map(|g| &model.gears[g]), &e.kind, &e.geometry))
                .collect(),
            port_names: model.ports.values().map(|p| p.name.clone()).collect(),
            start_speeds: model.ports.values().map(|p| p.speed).collect(),
            start_inputs: model.ports.values().map(|p| p.start_input()).collect(),
            linear_part: linear_part(&assembly),
            assembly,
        })
    }

    /// The same equations with their modes at reference speed `omega`, rad/s (the integrator's
    /// error weights stay those of the modes at the file's start speed).
    pub fn at_speed(&self, model: &Model, omega: f64) -> Equations {
        let modes = natural_modes(&self.assembly, omega);
        let mode_energies = modes.iter().map(|m| mode_energy(&self.assembly, m, model)).collect();
        let explicit_step_limit = explicit_step_limit(&self.assembly, &modes);
        Equations { modes, mode_energies, mode_speed: omega, explicit_step_limit, ..self.clone() }
    }

    /// The same equations with the misalignment grids of the tilting flanks meshes solved again
    /// about `centres` (per mesh; None: as it is).
    pub fn recentred(&self, centres: &[Option<f64>]) -> Equations {
        let mut equations = self.clone();
        for (m, centre) in equations.assembly.meshes.iter_mut().zip(centres) {
            if let Some(centre) = centre {
                m.excitation = m.excitation.recentred(*centre);
            }
        }
        equations
    }

    /// Whether a run adapted these equations away from those `Equations::new` builds of `model`.
    pub fn is_adapted(&self, model: &Model) -> bool {
        self.mode_speed != Self::file_mode_speed(model, &self.assembly) || self.grid_centres().iter().any(|&c| c != 0.0)
    }

    /// The start speed of the reference port: the speed of the modes of a new model.
    fn file_mode_speed(model: &Model, assembly: &Assembly) -> f64 {
        model.ports.values().nth(assembly.kinematics.reference_port).map_or(0.0, |p| p.speed)
    }

    /// The centres of the tilting flanks meshes' misalignment grids, m, in mesh order.
    pub fn grid_centres(&self) -> Vec<f64> {
        self.assembly.meshes.iter().filter_map(|m| m.excitation.misalignment_grid().map(|g| g.centre())).collect()
    }

    /// These equations adapted as a run adapts them (`Equations::at_speed`, `Simulation::initialize`):
    /// modes at `mode_speed`, the grids about `centres` (`grid_centres`' order).
    pub fn adapted(&self, model: &Model, mode_speed: f64, centres: &[f64]) -> Equations {
        let mut equations = if mode_speed != self.mode_speed && self.assembly.spins() { self.at_speed(model, mode_speed) } else { self.clone() };
        let mut given = centres.iter();
        let per_mesh: Vec<Option<f64>> = (equations.assembly.meshes.iter())
            .map(|m| m.excitation.misalignment_grid().and_then(|g| given.next().copied().filter(|&c| c != g.centre())))
            .collect();
        if per_mesh.iter().any(Option::is_some) {
            equations = equations.recentred(&per_mesh);
        }
        equations
    }

    /// The highest natural frequency, Hz (1 Hz for a train without elastic modes).
    pub fn highest_frequency(&self) -> f64 {
        highest_frequency(&self.modes)
    }
}
