//! Modal analysis of the mean-stiffness system: K_mean phi = omega^2 M phi, solved as the
//! symmetric problem M^-1/2 K_mean M^-1/2 (M diagonal). Where spinning bodies tilt, their
//! gyroscopic moments (`TiltingBody`) make it M x'' + G x' + K x = 0 with G skew: its modes are
//! complex (whirl), found from the skew-symmetric first-order form (`gyroscopic_modes`).

use super::assembly::{Assembly, Axis, Dof};
use crate::model::Model;
use nalgebra::{Cholesky, Complex, DMatrix, DVector, SymmetricEigen};
use std::f64::consts::PI;

/// A natural mode: frequency and mass-normalised shape over the coordinates of `Assembly::dofs`.
/// A whirling mode of a gyroscopic system is complex, shape + i quadrature (phi^H M phi = 1);
/// `quadrature` is empty for a real mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    pub frequency: f64,
    pub shape: Vec<f64>,
    pub quadrature: Vec<f64>,
}

impl Mode {
    /// The real and the imaginary part of the shape: a quadratic form of the mode is the sum of
    /// its values on both (phi^H A phi for a real symmetric A).
    pub fn parts(&self) -> impl Iterator<Item = &[f64]> {
        std::iter::once(self.shape.as_slice()).chain((!self.quadrature.is_empty()).then_some(self.quadrature.as_slice()))
    }

    /// sum over the parts of f(part)^2: |f(phi)|^2 for a linear f.
    fn squared(&self, f: impl Fn(&[f64]) -> f64) -> f64 {
        self.parts().map(|p| f(p).powi(2)).sum()
    }
}

/// The elastic modes at reference speed `omega` (rad/s: it sets the spin of the tilting bodies),
/// ascending; the rigid-body mode of a free train is left out.
pub fn natural_modes(asm: &Assembly, omega: f64) -> Vec<Mode> {
    if asm.spins() && omega != 0.0 {
        if let Some(modes) = gyroscopic_modes(asm, omega) {
            return modes;
        }
    }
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
            quadrature: Vec::new(),
        })
        .collect()
}

/// The modes of M x'' + G x' + K x = 0 (G the spin's I_p Omega_p on each tilting body's tilts,
/// `TiltingBody::spin_gyroscopic`): with
/// z = (x, x'), A = diag(K, M) and the skew B = [[0, K], [-K, -G]], A z' = B z; with A = F F^T
/// the matrix C = F^-1 B F^-T is real and skew, so -i C is Hermitian: its positive eigenvalues
/// are the natural frequencies omega_j and its eigenvectors give x_j = (F^-T w_j)[..n]
/// ([Meirovitch 1974], docs/references.md). A free train's rigid-body mode r (K r = 0,
/// G r = 0) is lifted to a frequency of its own by K + mu M r r^T M, which leaves the other
/// modes as they are, and left out. None when K is not positive definite (a coordinate no
/// spring holds, which the static start refuses): the caller falls back to the symmetric modes.
fn gyroscopic_modes(asm: &Assembly, omega: f64) -> Option<Vec<Mode>> {
    let n = asm.dimension();
    let mut k = asm.mean_stiffness();
    let mut g = DMatrix::<f64>::zeros(n, n);
    for t in &asm.tilting {
        let gyroscopic = t.spin_gyroscopic(omega);
        let [x, y] = t.tilt;
        g[(x, y)] += gyroscopic;
        g[(y, x)] -= gyroscopic;
    }
    let rigid = asm.is_free().then(|| {
        let mr = asm.mass.component_mul(&asm.rigid);
        let scale = (0..n).map(|i| k[(i, i)] / asm.mass[i]).fold(0.0, f64::max);
        let norm = asm.rigid.dot(&mr);
        k += &mr * mr.transpose() * (scale / norm);
        mr / norm.sqrt()
    });
    // With K = L L^T and A = diag(L, M^1/2) diag(L, M^1/2)^T, C = [[0, L^T M^-1/2],
    // [-M^-1/2 L, -M^-1/2 G M^-1/2]]: no inverse, and z = (L^-T w_x, M^-1/2 w_v).
    let l = Cholesky::new(k)?.l();
    let inv_sqrt_m: Vec<f64> = asm.mass.iter().map(|m| 1.0 / m.sqrt()).collect();
    let hermitian = DMatrix::from_fn(2 * n, 2 * n, |i, j| {
        let c = match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => l[(j - n, i)] * inv_sqrt_m[j - n],
            (false, true) => -inv_sqrt_m[i - n] * l[(i - n, j)],
            (false, false) => -inv_sqrt_m[i - n] * g[(i - n, j - n)] * inv_sqrt_m[j - n],
        };
        Complex::new(0.0, -c)
    });
    let eigen = SymmetricEigen::new(hermitian);
    let l_t = l.transpose().map(|x| Complex::new(x, 0.0));
    let mut modes: Vec<(f64, DVector<Complex<f64>>)> = (0..2 * n)
        .filter(|&i| eigen.eigenvalues[i] > 0.0)
        .map(|i| {
            let w_x = eigen.eigenvectors.column(i).rows(0, n).into_owned();
            let x = l_t.solve_upper_triangular(&w_x).expect("K is positive definite");
            (eigen.eigenvalues[i], x)
        })
        .collect();
    modes.sort_by(|p, q| p.0.total_cmp(&q.0));
    if let Some(r) = rigid {
        let overlap = |x: &DVector<Complex<f64>>| x.iter().zip(r.iter()).map(|(a, b)| a * *b).sum::<Complex<f64>>().norm() / x.norm();
        let rigid_mode = (0..modes.len()).max_by(|&i, &j| overlap(&modes[i].1).total_cmp(&overlap(&modes[j].1)))?;
        modes.remove(rigid_mode);
    }
    Some(
        modes
            .into_iter()
            .map(|(w, x)| {
                // Mass-normalised, turned so that its largest entry is real.
                let generalized_mass: f64 = x.iter().zip(asm.mass.iter()).map(|(x, m)| m * x.norm_sqr()).sum();
                let largest = x.iter().copied().max_by(|p, q| p.norm().total_cmp(&q.norm())).unwrap_or(Complex::new(1.0, 0.0));
                let turn = largest.conj() / largest.norm() / generalized_mass.sqrt();
                let x = x.map(|x| x * turn);
                Mode { frequency: w / (2.0 * PI), shape: x.iter().map(|x| x.re).collect(), quadrature: x.iter().map(|x| x.im).collect() }
            })
            .collect(),
    )
}

/// Where the energy of a mode sits, as fractions. Kinetic energy (phi^T M phi = 1 for a
/// mass-normalised shape) is split by kind of coordinate and by part; strain energy
/// (phi^T K_mean phi = omega^2) by kind of spring, so that a mesh mode (most strain in the tooth
/// springs) can be told from a bearing mode.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeEnergy {
    pub torsional: f64,
    pub lateral: f64,
    /// Tilts of bodies (balance beams aside).
    pub tilt: f64,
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
    let kinetic: Vec<f64> = (0..asm.dimension()).map(|i| asm.mass[i] * mode.squared(|p| p[i])).collect();
    let total_kinetic: f64 = kinetic.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let (mut torsional, mut lateral, mut axial, mut tilt) = (0.0, 0.0, 0.0, 0.0);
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
            Dof::Tilt(g, _) => {
                tilt += e;
                member_part(g)
            }
            Dof::BeamTilt(b) | Dof::BeamTranslation(b) => {
                axial += e;
                gears + ports + b.0
            }
        };
        parts[part] += e;
    }
    let total_strain = strain(asm, mode);
    let mesh_strain: f64 = asm.meshes.iter().map(|m| m.excitation.mean_stiffness(m.excitation.waveforms()) * mode.squared(|p| m.project(p))).sum();
    let bearing_strain: f64 = asm.bearings.iter().map(|b| bearing_strain(b, mode)).sum();
    ModeEnergy { torsional, lateral, axial, tilt, mesh_strain: mesh_strain / total_strain, bearing_strain: bearing_strain / total_strain, parts }
}

/// phi^H K_mean phi, the strain energy of a mode (twice it).
fn strain(asm: &Assembly, mode: &Mode) -> f64 {
    let k = asm.mean_stiffness();
    mode.parts().map(|p| DVector::from_column_slice(p).dot(&(&k * DVector::from_column_slice(p)))).sum::<f64>().max(f64::MIN_POSITIVE)
}

/// The strain energy of a bearing's springs, its moment springs with them (twice it).
fn bearing_strain(b: &crate::physics::assembly::BearingElement, mode: &Mode) -> f64 {
    b.springs.iter().chain(&b.moments).flatten().map(|s| s.k * mode.squared(|p| s.extension_of(p))).sum()
}

/// The springs a mode strains, by name, each with its share of the mode's strain energy
/// phi^T K phi, largest first; what no named element holds (planet pins, balance beams, the
/// turning pins' stiffness) is the last entry.
pub fn strain_shares(asm: &Assembly, mode: &Mode, model: &Model) -> Vec<(String, f64)> {
    let twist = |a: usize, b: Option<usize>| mode.squared(|p| p[a] - b.map_or(0.0, |b| p[b]));
    let mut shares: Vec<(String, f64)> = Vec::new();
    for (m, element) in model.meshes.values().zip(&asm.meshes) {
        shares.push((format!("mesh '{}'", m.name), element.excitation.mean_stiffness(element.excitation.waveforms()) * mode.squared(|p| element.project(p))));
    }
    for (b, element) in model.bearings.values().zip(&asm.bearings) {
        shares.push((format!("bearing '{}'", b.name), bearing_strain(element, mode)));
    }
    let torsional = model.shafts.values().map(|s| format!("shaft '{}'", s.name)).zip(asm.shafts.iter().map(Some));
    let clutches = model.clutches.values().map(|c| format!("clutch '{}'", c.name)).zip(asm.clutches.iter().map(Option::as_ref));
    let brakes = model.brakes.values().map(|b| format!("brake '{}'", b.name)).zip(asm.brakes.iter().map(Option::as_ref));
    for (name, spring) in torsional.chain(clutches).chain(brakes) {
        if let Some(s) = spring {
            shares.push((name, s.k * twist(s.a, s.b)));
        }
    }
    for sp in &asm.speed_ports {
        shares.push((format!("the shaft of port '{}'", model.ports[sp.port].name), sp.k * twist(sp.gear_rotation, None)));
    }
    for tp in &asm.torque_ports {
        shares.push((format!("the shaft of port '{}'", model.ports[tp.port].name), tp.k * twist(tp.gear_rotation, Some(tp.node))));
    }
    let total = strain(asm, mode);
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
            for mode in natural_modes(&asm, 0.0) {
                let e = mode_energy(&asm, &mode, &model);
                assert!((e.torsional + e.lateral + e.axial + e.tilt - 1.0).abs() < 1e-9, "{name}");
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
