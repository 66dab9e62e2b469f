//! The static start: the equilibrium of the mean-stiffness system under the inputs held (in
//! the frame of the rigid-body acceleration for a free train). A mesh with backlash may rest on
//! its back flanks (a reversed load) or, in a parallel path, apart: the flanks in contact are
//! found by repeating the linear solve with each mesh's dead-zone branch until none changes.

use crate::error::{Error, Result};
use crate::physics::assembly::Assembly;
use crate::physics::dynamics::{dead_zone, PortDrive};
use crate::physics::excitation::Waveforms;
use nalgebra::DVector;

/// u of the static equilibrium with the meshes' waveforms `waveforms`.
pub fn static_equilibrium(assembly: &Assembly, waveforms: &[Waveforms], drive: &PortDrive) -> Result<DVector<f64>> {
    let mut contact = vec![1.0; assembly.meshes.len()];
    let mut u = with_contact(assembly, waveforms, drive, &contact)?;
    for _ in 0..2 * contact.len() + 2 {
        let next: Vec<f64> = assembly
            .meshes
            .iter()
            .zip(waveforms)
            .zip(&contact)
            .map(|((m, w), &flank)| {
                let delta = m.project(u.as_slice()) - m.excitation.mean_ste(w);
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
        match with_contact(assembly, waveforms, drive, &contact) {
            Ok(v) => u = v,
            // The meshes apart leave some body unheld: keep the last solution.
            Err(_) => break,
        }
    }
    Ok(u)
}

/// The static equilibrium with the given flanks in contact (1 driving, 0 apart, -1 back).
fn with_contact(assembly: &Assembly, waveforms: &[Waveforms], drive: &PortDrive, contact: &[f64]) -> Result<DVector<f64>> {
    let n = assembly.dimension();
    let mut f = DVector::zeros(n);
    for (tp, torque) in assembly.torque_ports.iter().zip(&drive.port_torque) {
        f[tp.node] += torque;
    }
    // k (v.u - e - b) on the back flanks, k (v.u - e) on the driving ones.
    for ((m, w), &flank) in assembly.meshes.iter().zip(waveforms).zip(contact).filter(|(_, &flank)| flank != 0.0) {
        let preload = m.excitation.mean_stiffness(w) * (m.excitation.mean_ste(w) - if flank < 0.0 { m.backlash } else { 0.0 });
        for &(i, c) in &m.v {
            f[i] += c * preload;
        }
    }
    let mut k = assembly.mean_stiffness_with(waveforms, |m| contact[m] != 0.0);
    // In a turning carrier frame: the centrifugal load m Omega^2 (p + x) at the start speed.
    for frame in &assembly.frames {
        let rate = frame.rate_per_theta * drive.omega0;
        for b in &frame.bodies {
            f[b.x] += b.mass * rate * rate * b.place[0];
            f[b.y] += b.mass * rate * rate * b.place[1];
        }
        for (i, value) in frame.stiffness(drive.omega0) {
            k[(i, i)] += value;
        }
    }
    // A planet's tilt in its carrier's frame: the stiffness S of its spinning in that frame.
    for body in &assembly.tilting {
        let (_, stiffness, _) = body.coefficients(drive.omega0, 0.0);
        for i in body.tilt {
            k[(i, i)] += stiffness;
        }
    }
    if assembly.is_free() {
        // K u = f - M r a with a = r^T f / r^T M r; the term gamma M r r^T M fixes r^T M u = 0.
        let mr = assembly.mass.component_mul(&assembly.rigid);
        let generalized_mass = assembly.rigid.dot(&mr);
        let acceleration = assembly.rigid.dot(&f) / generalized_mass;
        f -= &mr * acceleration;
        let gamma = k.diagonal().max() / (generalized_mass * generalized_mass);
        k += &mr * mr.transpose() * gamma;
    }
    let cholesky = k.cholesky().ok_or_else(|| {
        Error::invalid("train", "the mean-stiffness matrix is not positive definite at the static start: some coordinate is held by no spring")
    })?;
    Ok(cholesky.solve(&f))
}
