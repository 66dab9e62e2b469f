//! Rigid-body kinematics of the train: the speed ratio and the sense of rotation of every
//! member (the gears, then the carriers of the planetary sets).
//!
//! Every angle is measured positive in the member's own running direction (seeds 000, 001),
//! so a rigid rotation of the train is theta_m = ratio_m * Theta, with Theta the angle of the
//! reference port node and all ratios >= 0 (a member held by a brake has ratio 0 and counts
//! counter-clockwise). The speeds follow from linear constraints on the physical angular
//! velocities w (counter-clockwise positive):
//! - a shaft or closed clutch: w_a = w_b; a closed brake: w = 0;
//! - an external mesh: z_a w_a + z_b w_b = 0, r_b,a theta_a = r_b,b theta_b (seed 003 eq. 2.14
//!   with zero TE); an internal one: z_a w_a - z_b w_b = 0;
//! - a mesh of a planetary set the same in the frame of its carrier c: w - w_c in place of w
//!   (Willis' equation);
//! - a face-gear mesh: z_f w_f = s z_p w_p (`face_sense`).

use crate::train::{Drive, Train, TrainError};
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

fn constraints(train: &Train) -> Vec<Constraint> {
    let mut list = Vec::new();
    let member = |name: &str| train.member_index(name).expect("validated member");
    for s in &train.shafts {
        list.push(Constraint { terms: vec![(member(&s.gears[0]), 1.0), (member(&s.gears[1]), -1.0)], element: format!("shaft '{}'", s.name) });
    }
    for c in train.clutches.iter().filter(|c| c.closed) {
        list.push(Constraint { terms: vec![(member(&c.members[0]), 1.0), (member(&c.members[1]), -1.0)], element: format!("clutch '{}'", c.name) });
    }
    for b in train.brakes.iter().filter(|b| b.closed) {
        list.push(Constraint { terms: vec![(member(&b.member), 1.0)], element: format!("brake '{}'", b.name) });
    }
    for m in &train.meshes {
        let (a, b) = (member(&m.gears[0]), member(&m.gears[1]));
        let (za, zb) = (train.gears[a].teeth as f64, train.gears[b].teeth as f64);
        let zb = if train.gears[a].internal || train.gears[b].internal {
            -zb
        } else if let Some(side) = train.gears[b].face {
            // A face gear: z_f w_f = s z_p w_p, s = +1 when it lies above the pinion's axis and
            // on the side the axis points to (each sense about the gear's own axis).
            -zb / face_sense(train, m, side)
        } else {
            zb
        };
        let mut terms = vec![(a, za), (b, zb)];
        if let Some(p) = m.planet_of {
            terms.push((train.gears.len() + p.set, -(za + zb)));
        }
        list.push(Constraint { terms, element: format!("mesh '{}'", m.name) });
    }
    list
}

/// s of a face-gear mesh: +-1, the sense of the face gear per sense of its pinion.
pub fn face_sense(train: &Train, mesh: &crate::train::Mesh, side: crate::train::FaceSide) -> f64 {
    let pinion = &train.gears[train.gear_index(&mesh.gears[0]).expect("validated")];
    let psi = train.degrees(&mesh.installation_angle_deg).expect("validated").to_radians();
    let axis = pinion.axis_deg.expect("a face gear's pinion has an axis").to_radians();
    side.above() * (psi - axis).cos().signum()
}

impl Kinematics {
    pub fn new(train: &Train) -> Result<Kinematics, TrainError> {
        let reference_port = train.ports.iter().position(|p| p.drive == Drive::Speed).unwrap_or(0);
        let root = train.member_index(&train.ports[reference_port].gear).expect("validated port member");
        let constraints = constraints(train);
        let n = train.member_count();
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
            solve_loops(train, &constraints, &unknown, &mut w, reference_port)?;
        }
        // Every constraint holds: otherwise two paths disagree and the train locks.
        for c in &constraints {
            let residual: f64 = c.terms.iter().map(|(m, k)| k * w[*m]).sum();
            let scale: f64 = c.terms.iter().map(|(m, k)| (k * w[*m]).abs()).fold(0.0, f64::max);
            if residual.abs() > AGREEMENT * scale.max(1e-300) {
                let speeds: Vec<String> =
                    c.terms.iter().map(|(m, _)| format!("'{}' at {:.6} times the reference speed", train.member_name(*m), w[*m])).collect();
                return Err(TrainError::invalid(
                    c.element.clone(),
                    format!("closes a loop that locks the train: the other paths turn {}, which this element does not allow", speeds.join(" and ")),
                ));
            }
        }
        let w: Vec<f64> = w.into_iter().map(|x| if x.abs() < 1e-12 { 0.0 } else { x }).collect();
        Ok(Kinematics { reference_port, ratio: w.iter().map(|x| x.abs()).collect(), sense: w.iter().map(|x| if *x < 0.0 { -1.0 } else { 1.0 }).collect() })
    }

    /// Mesh cycles per radian of the reference angle: z |w - w_c| / (2 pi) of the mesh's first
    /// gear, in the frame of the carrier for a mesh of a planetary set.
    pub fn mesh_cycles_per_radian(&self, train: &Train, mesh: usize) -> f64 {
        let m = &train.meshes[mesh];
        let a = train.gear_index(&m.gears[0]).expect("validated");
        let w = |i: usize| self.ratio[i] * self.sense[i];
        let relative = match m.planet_of {
            Some(p) => w(a) - w(train.gears.len() + p.set),
            None => w(a),
        };
        train.gears[a].teeth as f64 * relative.abs() / (2.0 * std::f64::consts::PI)
    }
}

/// Solves the constraints for the `unknown` members at once (least squares over the
/// constraints that hold one); refuses a train in which they do not fix every speed.
fn solve_loops(train: &Train, constraints: &[Constraint], unknown: &[usize], w: &mut [f64], reference_port: usize) -> Result<(), TrainError> {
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
    if rows.is_empty() || rank < unknown.len() {
        // The direction the constraints leave free names the members without a fixed speed.
        let free = if rows.is_empty() { DVector::from_element(unknown.len(), 1.0) } else { nullspace_vector(&a) };
        let peak = free.amax();
        let names: Vec<&str> = unknown.iter().enumerate().filter(|(j, _)| free[*j].abs() > 1e-6 * peak).map(|(_, &m)| train.member_name(m)).collect();
        return Err(TrainError::invalid(
            format!("member '{}'", names.first().copied().unwrap_or("?")),
            format!(
                "the speeds of {} are not fixed by the speed of port '{}': the meshes, shafts, clutches and brakes leave them a degree of freedom (close a clutch or a brake, or connect them)",
                names.iter().map(|n| format!("'{n}'")).collect::<Vec<_>>().join(", "),
                train.ports[reference_port].name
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
