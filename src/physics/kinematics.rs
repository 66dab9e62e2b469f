//! Rigid-body kinematics of the train: the speed ratio and the sense of rotation of every
//! member (the gears, then the carriers of the planetary sets).
//!
//! Every angle is measured positive in the member's own running direction ([Rashidi & Krantz 1992], [Double-input split n.d.]),
//! so a rigid rotation of the train is theta_m = ratio_m * Theta, with Theta the angle of the
//! reference port node and all ratios >= 0 (a member held by a brake has ratio 0 and counts
//! counter-clockwise). The speeds follow from linear constraints on the physical angular
//! velocities w (counter-clockwise positive):
//! - a shaft or closed clutch: w_a = w_b; a closed brake: w = 0;
//! - an external mesh: z_a w_a + z_b w_b = 0, r_b,a theta_a = r_b,b theta_b ([Nilsson 2013] eq. 2.14
//!   with zero TE); an internal one: z_a w_a - z_b w_b = 0;
//! - a mesh of a planetary set the same in the frame of its carrier c: w - w_c in place of w
//!   (Willis' equation);
//! - a face-gear mesh: z_f w_f = s z_p w_p (`mesh::Face`).

use super::mesh::MeshKind;
use crate::error::{Error, Result};
use crate::model::{MemberId, MeshId, Model};
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, PartialEq)]
pub struct Kinematics {
    /// Index of the port whose node angle is the reference angle Theta.
    pub reference_port: usize,
    /// |d theta_m / d Theta| for every member (gears, then carriers).
    pub ratio: Vec<f64>,
    /// Physical sense of rotation about +Z of every member: +1 counter-clockwise, -1 clockwise.
    pub sense: Vec<f64>,
}

/// sum_j c_j w_j = 0 over a few members.
struct Constraint {
    terms: Vec<(usize, f64)>,
    element: String,
}

/// Relative rounding below which two speeds agree (the ratios are products of tooth counts).
const AGREEMENT: f64 = 1e-9;

fn constraints(model: &Model, kinds: &[MeshKind]) -> Vec<Constraint> {
    let mut list = Vec::new();
    let pair = |[a, b]: [MemberId; 2]| vec![(a.0, 1.0), (b.0, -1.0)];
    for s in model.shafts.values() {
        list.push(Constraint { terms: pair(s.members), element: format!("shaft '{}'", s.name) });
    }
    for c in model.clutches.values().filter(|c| c.closed) {
        list.push(Constraint { terms: pair(c.members), element: format!("clutch '{}'", c.name) });
    }
    for b in model.brakes.values().filter(|b| b.closed) {
        list.push(Constraint { terms: vec![(b.member.0, 1.0)], element: format!("brake '{}'", b.name) });
    }
    for ((_, m), kind) in model.meshes.iter().zip(kinds) {
        let [a, b] = m.gears;
        let (za, zb) = (f64::from(model.gears[a].teeth), f64::from(model.gears[b].teeth));
        // z_b w_b = s z_a w_a: z_a w_a - (z_b / s) w_b = 0.
        let zb = -zb / kind.physics().relative_sense(model, m);
        let mut terms = vec![(a.0, za), (b.0, zb)];
        if let Some(p) = m.planet_of {
            terms.push((model.carrier_member(p.set).0, -(za + zb)));
        }
        list.push(Constraint { terms, element: format!("mesh '{}'", m.name) });
    }
    list
}

impl Kinematics {
    pub fn new(model: &Model, kinds: &[MeshKind]) -> Result<Kinematics> {
        let reference_port = model.reference_port().0;
        let root = model.ports.values().nth(reference_port).expect("a train has a port").member.0;
        let constraints = constraints(model, kinds);
        let n = model.member_count();
        let mut w = vec![f64::NAN; n];
        w[root] = 1.0;
        // Propagate along constraints with one unknown member (exact products of tooth-count
        // ratios, as in a plain gear train); what stays unknown after that (the loops a
        // planetary set closes) comes from one linear solve.
        loop {
            let mut progress = false;
            for c in &constraints {
                let unknown: Vec<usize> = c.terms.iter().enumerate().filter(|(_, (m, _))| w[*m].is_nan()).map(|(i, _)| i).collect();
                if let [i] = unknown[..] {
                    let known: f64 = c.terms.iter().filter(|(m, _)| !w[*m].is_nan()).map(|(m, k)| k * w[*m]).sum();
                    w[c.terms[i].0] = -known / c.terms[i].1;
                    progress = true;
                }
            }
            if !progress {
                break;
            }
        }
        let unknown: Vec<usize> = (0..n).filter(|&m| w[m].is_nan()).collect();
        if !unknown.is_empty() {
            solve_loops(model, &constraints, &unknown, &mut w, reference_port)?;
        }
        // Every constraint holds: otherwise two paths disagree and the train locks.
        for c in &constraints {
            let residual: f64 = c.terms.iter().map(|(m, k)| k * w[*m]).sum();
            let scale: f64 = c.terms.iter().map(|(m, k)| (k * w[*m]).abs()).fold(0.0, f64::max);
            if residual.abs() > AGREEMENT * scale.max(1e-300) {
                let speeds: Vec<String> =
                    c.terms.iter().map(|(m, _)| format!("'{}' at {:.6} times the reference speed", model.member_name(MemberId(*m)), w[*m])).collect();
                return Err(Error::invalid(
                    c.element.clone(),
                    format!("closes a loop that locks the train: the other paths turn {}, which this element does not allow", speeds.join(" and ")),
                ));
            }
        }
        let w: Vec<f64> = w.into_iter().map(|x| if x.abs() < 1e-12 { 0.0 } else { x }).collect();
        Ok(Kinematics { reference_port, ratio: w.iter().map(|x| x.abs()).collect(), sense: w.iter().map(|x| if *x < 0.0 { -1.0 } else { 1.0 }).collect() })
    }

    /// Physical angular velocity of a member per unit reference speed, counter-clockwise positive.
    pub fn rate(&self, m: MemberId) -> f64 {
        self.ratio[m.0] * self.sense[m.0]
    }

    /// Mesh cycles per radian of the reference angle: z |w - w_c| / (2 pi) of the mesh's first
    /// gear, in the frame of the carrier for a mesh of a planetary set.
    pub fn mesh_cycles_per_radian(&self, model: &Model, mesh: MeshId) -> f64 {
        let m = &model.meshes[mesh];
        let a = m.gears[0];
        let relative = match m.planet_of {
            Some(p) => self.rate(a.into()) - self.rate(model.carrier_member(p.set)),
            None => self.rate(a.into()),
        };
        f64::from(model.gears[a].teeth) * relative.abs() / (2.0 * std::f64::consts::PI)
    }
}

/// Solves the constraints for the `unknown` members at once (least squares over the
/// constraints that hold one); refuses a train in which they do not fix every speed.
fn solve_loops(model: &Model, constraints: &[Constraint], unknown: &[usize], w: &mut [f64], reference_port: usize) -> Result<()> {
    // A member no mesh, shaft, clutch or brake names has no speed to find.
    if let Some(&alone) = unknown.iter().find(|&&m| !constraints.iter().any(|c| c.terms.iter().any(|(n, _)| *n == m))) {
        let name = model.member_name(MemberId(alone));
        let kind = match model.member(MemberId(alone)) {
            crate::model::Member::Gear(_) => "gear",
            crate::model::Member::Carrier(_) => "carrier",
        };
        return Err(Error::invalid(
            format!("{kind} '{name}'"),
            format!("'{name}' is connected to nothing: no mesh, shaft, clutch or brake names it (remove it, or mesh it with a gear of the train)"),
        ));
    }
    let column = |m: usize| unknown.iter().position(|&u| u == m);
    let rows: Vec<&Constraint> = constraints.iter().filter(|c| c.terms.iter().any(|(m, _)| column(*m).is_some())).collect();
    let mut a = DMatrix::zeros(rows.len(), unknown.len());
    let mut b = DVector::zeros(rows.len());
    for (r, c) in rows.iter().enumerate() {
        for &(m, k) in &c.terms {
            match column(m) {
                Some(j) => a[(r, j)] += k,
                None => b[r] -= k * w[m],
            }
        }
    }
    let svd = a.clone().svd(true, true);
    let largest = svd.singular_values.max();
    let rank = svd.singular_values.iter().filter(|&&s| s > 1e-10 * largest).count();
    if rank < unknown.len() {
        // The direction the constraints leave free names the members without a fixed speed.
        let free = nullspace_vector(&a);
        let peak = free.amax();
        let names: Vec<&str> = unknown.iter().enumerate().filter(|(j, _)| free[*j].abs() > 1e-6 * peak).map(|(_, &m)| model.member_name(MemberId(m))).collect();
        return Err(Error::invalid(
            format!("member '{}'", names.first().copied().unwrap_or("?")),
            format!(
                "the speeds of {} are not fixed by the speed of port '{}': the meshes, shafts, clutches and brakes leave them a degree of freedom (close a clutch or a brake, or connect them)",
                names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", "),
                model.ports.values().nth(reference_port).expect("the reference port").name
            ),
        ));
    }
    let x = svd.solve(&b, 1e-10 * largest).expect("computed U and V");
    for (j, &m) in unknown.iter().enumerate() {
        w[m] = x[j];
    }
    Ok(())
}

/// A unit vector x with a x = 0 when a has rank below its columns: the eigenvector of a^T a
/// with the smallest eigenvalue.
fn nullspace_vector(a: &DMatrix<f64>) -> DVector<f64> {
    let eigen = (a.transpose() * a).symmetric_eigen();
    let i = (0..a.ncols()).min_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j])).unwrap_or(0);
    eigen.eigenvectors.column(i).into_owned()
}
