//! Modal analysis of the mean-stiffness system: K_mean phi = omega^2 M phi, solved as the
//! symmetric problem M^-1/2 K_mean M^-1/2 (M diagonal).

use super::assembly::{Assembly, Axis, Dof};
use crate::model::Model;
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use std::f64::consts::PI;

/// A natural mode: frequency and mass-normalised shape over the coordinates of `Assembly::dofs`.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    pub frequency: f64,
    pub shape: Vec<f64>,
}

/// The elastic modes, ascending; the rigid-body mode of a free train is left out.
pub fn natural_modes(asm: &Assembly) -> Vec<Mode> {
    let n = asm.dimension();
    let k = asm.mean_stiffness();
    let inv_sqrt_m: Vec<f64> = asm.mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    let a = DMatrix::from_fn(n, n, |i, j| k[(i, j)] * inv_sqrt_m[i] * inv_sqrt_m[j]);
    let eigen = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let rigid_modes = usize::from(asm.is_free());
    order
        .into_iter()
        .skip(rigid_modes)
        .map(|i| Mode {
            frequency: eigen.eigenvalues[i].max(0.0).sqrt() / (2.0 * PI),
            shape: (0..n).map(|r| eigen.eigenvectors[(r, i)] * inv_sqrt_m[r]).collect(),
        })
        .collect()
}

/// Where the energy of a mode sits, as fractions. Kinetic energy (phi^T M phi = 1 for a
/// mass-normalised shape) is split by kind of coordinate and by part; strain energy
/// (phi^T K_mean phi = omega^2) by kind of spring, so that a mesh mode (most strain in the tooth
/// springs) can be told from a bearing mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeEnergy {
    pub torsional: f64,
    pub lateral: f64,
    /// Axial translations, and the tilt and translation of balance beams.
    pub axial: f64,
    pub mesh_strain: f64,
    pub bearing_strain: f64,
    /// Kinetic energy per part: the gears (rotation; a body's translations go to its first
    /// gear), then the port nodes, then the balance beams, then the carriers, in the order of
    /// the train file.
    pub parts: Vec<f64>,
}

impl ModeEnergy {
    /// The part with the largest share of the kinetic energy.
    pub fn dominant_part(&self) -> usize {
        (0..self.parts.len()).max_by(|&a, &b| self.parts[a].total_cmp(&self.parts[b])).unwrap_or(0)
    }
}

pub fn mode_energy(asm: &Assembly, mode: &Mode, model: &Model) -> ModeEnergy {
    let (gears, ports, beams) = (model.gears.len(), model.ports.len(), model.beams.len());
    // A member's part: a gear's own, a carrier's after the beams.
    let member_part = |m: crate::model::MemberId| if m.0 < gears { m.0 } else { gears + ports + beams + (m.0 - gears) };
    let phi = &mode.shape;
    let kinetic: Vec<f64> = phi.iter().zip(asm.mass.iter()).map(|(p, m)| m * p * p).collect();
    let total_kinetic: f64 = kinetic.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let (mut torsional, mut lateral, mut axial) = (0.0, 0.0, 0.0);
    let mut parts = vec![0.0; gears + ports + beams + model.sets.len()];
    for (dof, e) in asm.dofs.iter().zip(&kinetic) {
        let e = e / total_kinetic;
        let part = match *dof {
            Dof::Rotation(g) => {
                torsional += e;
                member_part(g)
            }
            Dof::PortRotation(p) => {
                torsional += e;
                gears + p.0
            }
            Dof::Translation(g, Axis::Z) => {
                axial += e;
                member_part(g)
            }
            Dof::Translation(g, _) => {
                lateral += e;
                member_part(g)
            }
            Dof::BeamTilt(b) | Dof::BeamTranslation(b) => {
                axial += e;
                gears + ports + b.0
            }
        };
        parts[part] += e;
    }
    let k = asm.mean_stiffness();
    let total_strain = (DVector::from_column_slice(phi).dot(&(&k * DVector::from_column_slice(phi)))).max(f64::MIN_POSITIVE);
    let mesh_strain: f64 = asm.meshes.iter().map(|m| m.excitation.mean_stiffness(m.excitation.waveforms()) * m.project(phi).powi(2)).sum();
    let bearing_strain: f64 = asm
        .bearings
        .iter()
        .flat_map(|b| (0..3).filter_map(move |axis| Some((b.translation[axis]?, b.springs[axis]?.0))))
        .map(|(i, k)| k * phi[i] * phi[i])
        .sum();
    ModeEnergy { torsional, lateral, axial, mesh_strain: mesh_strain / total_strain, bearing_strain: bearing_strain / total_strain, parts }
}

/// The springs a mode strains, by name, each with its share of the mode's strain energy
/// phi^T K phi, largest first; what no named element holds (planet pins, balance beams, the
/// turning pins' stiffness) is the last entry.
pub fn strain_shares(asm: &Assembly, mode: &Mode, model: &Model) -> Vec<(String, f64)> {
    let phi = &mode.shape;
    let twist = |a: usize, b: Option<usize>| phi[a] - b.map_or(0.0, |b| phi[b]);
    let mut shares: Vec<(String, f64)> = Vec::new();
    for (m, element) in model.meshes.values().zip(&asm.meshes) {
        shares.push((format!("mesh '{}'", m.name), element.excitation.mean_stiffness(element.excitation.waveforms()) * element.project(phi).powi(2)));
    }
    for (b, element) in model.bearings.values().zip(&asm.bearings) {
        let energy: f64 = (0..3).filter_map(|axis| Some(element.springs[axis]?.0 * phi[element.translation[axis]?].powi(2))).sum();
        shares.push((format!("bearing '{}'", b.name), energy));
    }
    let torsional = model.shafts.values().map(|s| format!("shaft '{}'", s.name)).zip(asm.shafts.iter().map(Some));
    let clutches = model.clutches.values().map(|c| format!("clutch '{}'", c.name)).zip(asm.clutches.iter().map(Option::as_ref));
    let brakes = model.brakes.values().map(|b| format!("brake '{}'", b.name)).zip(asm.brakes.iter().map(Option::as_ref));
    for (name, spring) in torsional.chain(clutches).chain(brakes) {
        if let Some(s) = spring {
            shares.push((name, s.k * twist(s.a, s.b).powi(2)));
        }
    }
    for sp in &asm.speed_ports {
        shares.push((format!("the shaft of port '{}'", model.ports[sp.port].name), sp.k * phi[sp.gear_rotation].powi(2)));
    }
    for tp in &asm.torque_ports {
        shares.push((format!("the shaft of port '{}'", model.ports[tp.port].name), tp.k * twist(tp.gear_rotation, Some(tp.node)).powi(2)));
    }
    let k = asm.mean_stiffness();
    let total = (DVector::from_column_slice(phi).dot(&(&k * DVector::from_column_slice(phi)))).max(f64::MIN_POSITIVE);
    let named: f64 = shares.iter().map(|(_, e)| e).sum();
    shares.push(("planet pins and balance beams".to_string(), (total - named).max(0.0)));
    for share in &mut shares {
        share.1 /= total;
    }
    shares.sort_by(|a, b| b.1.total_cmp(&a.1));
    shares
}

/// The name of a mode's part (`ModeEnergy::parts`): a gear, a port node, a beam, a carrier.
pub fn part_name(model: &Model, part: usize) -> String {
    let names = (model.gears.values().map(|g| format!("gear '{}'", g.name)))
        .chain(model.ports.values().map(|p| format!("the node of port '{}'", p.name)))
        .chain(model.beams.values().map(|b| format!("beam '{}'", b.name)))
        .chain(model.sets.values().map(|s| format!("carrier '{}'", s.carrier)));
    names.into_iter().nth(part).unwrap_or_else(|| format!("part {part}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_fractions_partition_each_mode() {
        for name in crate::train::PRESET_NAMES {
            let model = Model::preset(name).unwrap();
            let asm = Assembly::new(&model).unwrap();
            for mode in natural_modes(&asm) {
                let e = mode_energy(&asm, &mode, &model);
                assert!((e.torsional + e.lateral + e.axial - 1.0).abs() < 1e-9, "{name}");
                assert!((e.parts.iter().sum::<f64>() - 1.0).abs() < 1e-9, "{name}");
                assert!(e.mesh_strain >= 0.0 && e.bearing_strain >= 0.0 && e.mesh_strain + e.bearing_strain <= 1.0 + 1e-9, "{name}");
                // The named springs never hold more than the whole strain energy, their mesh and
                // bearing shares are those of the mode energy, and a train without planets or
                // beams has nothing left unnamed.
                let shares = strain_shares(&asm, &mode, &model);
                let total: f64 = shares.iter().map(|s| s.1).sum();
                assert!((total - 1.0).abs() < 1e-9, "{name}: strain shares sum to {total}");
                let of = |prefix: &str| shares.iter().filter(|s| s.0.starts_with(prefix)).map(|s| s.1).sum::<f64>();
                assert!((of("mesh ") - e.mesh_strain).abs() < 1e-9 && (of("bearing ") - e.bearing_strain).abs() < 1e-9, "{name}");
                if model.sets.is_empty() && model.beams.is_empty() {
                    assert!(of("planet pins") < 1e-9, "{name}: {} of the strain energy unnamed", of("planet pins"));
                }
            }
        }
    }
}
