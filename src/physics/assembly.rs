//! Assembly of the equations of motion (DESIGN.md sec. 3, the common form of seeds 000-004):
//!
//!   M u'' + C0 u' + K0 u + sum_i v_i [k_i(phi_i) (v_i^T u - e_i) + c_i (v_i^T u' - e_i')]
//!       = f_ports - M r Theta''
//!
//! written for the deviation u = q - r Theta from the rigid-body rotation r Theta of the
//! train (Theta: the reference port angle, r: the speed ratios of `Kinematics`). Every element
//! satisfies K0 r = 0, C0 r = 0 and v_i^T r = 0, so u stays small however far the train turns
//! and the transmission error v_i^T q = v_i^T u keeps its precision over long runs.

use super::excitation::MeshExcitation;
use super::geometry::{self, MeshGeometry};
use super::kinematics::Kinematics;
use super::stiffness;
use crate::train::{Drive, Hand, LineOfAction, Train, TrainError};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// What a generalized coordinate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    /// Rotation of a gear, rad, positive in its running direction.
    Rotation(usize),
    /// Translation of a gear's body along global x, y or z (axial), m.
    Translation(usize, Axis),
    /// Rotation of the node of a torque-driven port, rad.
    PortRotation(usize),
    /// Tilt (rad) and axial translation (m) of a balance beam.
    BeamTilt(usize),
    BeamTranslation(usize),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    X = 0,
    Y = 1,
    Z = 2,
}

/// The coordinates of one gear: its rotation and the translations its body's bearings (and
/// balance beams) allow; gears on one body share the translations.
#[derive(Debug, Clone, PartialEq)]
pub struct GearDofs {
    pub rotation: usize,
    pub translation: [Option<usize>; 3],
}

/// A mesh as a rank-one element: delta = v^T u - e(phi) along the tooth normal.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshElement {
    pub gears: [usize; 2],
    pub geometry: MeshGeometry,
    pub excitation: MeshExcitation,
    /// Nonzero entries of v (coordinate index, coefficient).
    pub v: Vec<(usize, f64)>,
    /// Unit normal (global x, y, z) of the force the first gear exerts on the second.
    pub normal: [f64; 3],
    /// Viscous mesh damping c = 2 zeta sqrt(k_mean m_eq), N s/m.
    pub damping: f64,
    /// Teeth of the driving gear: phi = z_a theta_a / (2 pi) + phase.
    pub driver_teeth: f64,
    pub driver_rotation: usize,
    pub driver_ratio: f64,
    /// Phase offset, cycles.
    pub phase: f64,
    /// Clearance along the tooth normal, m (0: always in contact).
    pub backlash: f64,
}

impl MeshElement {
    /// Mesh phase phi (cycles) and its rate (cycles/s) at reference angle/speed Theta, Omega.
    pub fn phase(&self, theta: f64, omega: f64, u: &[f64], du: &[f64]) -> (f64, f64) {
        let z = self.driver_teeth / (2.0 * PI);
        let phi = z * (self.driver_ratio * theta + u[self.driver_rotation]) + self.phase;
        let rate = z * (self.driver_ratio * omega + du[self.driver_rotation]);
        (phi, rate)
    }

    /// v^T x.
    pub fn project(&self, x: &[f64]) -> f64 {
        self.v.iter().map(|&(i, c)| c * x[i]).sum()
    }

    /// Torque on the driving gear per unit normal tooth force: r_b,a cos(beta_b).
    pub fn driving_torque_per_force(&self) -> f64 {
        self.geometry.base_radius[0] * self.geometry.base_helix_angle.cos()
    }
}

/// A bearing with the coordinates and constants of each direction.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingElement {
    pub gear: usize,
    /// Per direction: stiffness and damping if the bearing has stiffness there.
    pub springs: [Option<(f64, f64)>; 3],
    /// Per direction: whether this bearing carries the load of a rigid direction of its gear.
    pub carries_rigid: [bool; 3],
}

/// A port whose speed the master prescribes: a shaft spring from a moving node to its gear.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedPort {
    pub port: usize,
    pub gear_rotation: usize,
    /// d(node angle)/d Theta of rigid rotation (the ratio of its gear).
    pub ratio: f64,
    pub k: f64,
    pub c: f64,
}

/// A port whose torque the master prescribes, acting on a port node with inertia.
#[derive(Debug, Clone, PartialEq)]
pub struct TorquePort {
    pub port: usize,
    pub node: usize,
    pub ratio: f64,
}

/// The assembled model: matrices, elements and the map of coordinates.
#[derive(Debug, Clone)]
pub struct Assembly {
    pub kinematics: Kinematics,
    pub dofs: Vec<Dof>,
    pub gear_dofs: Vec<GearDofs>,
    /// Diagonal of M.
    pub mass: DVector<f64>,
    pub k0: DMatrix<f64>,
    pub c0: DMatrix<f64>,
    /// The nonzero entries (i, j, K0_ij, C0_ij): K0 and C0 are sparse (springs couple few
    /// coordinates), and the equations of motion run over these only.
    pub coupling: Vec<(usize, usize, f64, f64)>,
    /// Rigid-body direction r: dq/dTheta.
    pub rigid: DVector<f64>,
    pub meshes: Vec<MeshElement>,
    pub bearings: Vec<BearingElement>,
    pub speed_ports: Vec<SpeedPort>,
    pub torque_ports: Vec<TorquePort>,
}

/// c = 2 zeta sqrt(k m) (seed 000: proportional damping per element; its text garbles it).
fn element_damping(zeta: f64, k: f64, m: f64) -> f64 {
    2.0 * zeta * (k * m).sqrt()
}

/// k v v^T for a spring on the combination v^T q of coordinates.
fn add_rank_one(k: &mut DMatrix<f64>, v: &[(usize, f64)], value: f64) {
    for &(i, ci) in v {
        for &(j, cj) in v {
            k[(i, j)] += value * ci * cj;
        }
    }
}

fn add_spring(k: &mut DMatrix<f64>, a: usize, b: Option<usize>, value: f64) {
    k[(a, a)] += value;
    if let Some(b) = b {
        k[(b, b)] += value;
        k[(a, b)] -= value;
        k[(b, a)] -= value;
    }
}

impl Assembly {
    pub fn new(train: &Train) -> Result<Assembly, TrainError> {
        let kinematics = Kinematics::new(train)?;
        let ng = train.gears.len();
        let mut dofs = Vec::new();
        let mut gear_dofs: Vec<GearDofs> = Vec::with_capacity(ng);
        // The first gear of each body owns the body's translations.
        let body_owner: Vec<usize> = (0..ng).map(|g| (0..ng).find(|&h| train.body_of(h) == train.body_of(g)).expect("g itself")).collect();
        for g in 0..ng {
            let rotation = dofs.len();
            dofs.push(Dof::Rotation(g));
            let translation = if body_owner[g] != g {
                gear_dofs[body_owner[g]].translation
            } else {
                let on_body = |name: &String| train.gear_index(name).is_some_and(|h| body_owner[h] == g);
                let mut translation = [None; 3];
                for axis in [Axis::X, Axis::Y, Axis::Z] {
                    let bearing = train.bearings.iter().filter(|b| on_body(&b.gear)).any(|b| [b.kx, b.ky, b.kz][axis as usize].is_some());
                    let beam = axis == Axis::Z && train.beams.iter().any(|b| b.gears.iter().any(on_body));
                    if bearing || beam {
                        translation[axis as usize] = Some(dofs.len());
                        dofs.push(Dof::Translation(g, axis));
                    }
                }
                translation
            };
            gear_dofs.push(GearDofs { rotation, translation });
        }
        let mut beam_dofs = Vec::new();
        for (i, _) in train.beams.iter().enumerate() {
            beam_dofs.push((dofs.len(), dofs.len() + 1));
            dofs.push(Dof::BeamTilt(i));
            dofs.push(Dof::BeamTranslation(i));
        }
        let mut torque_ports = Vec::new();
        for (p, port) in train.ports.iter().enumerate() {
            if port.drive == Drive::Torque {
                let g = train.gear_index(&port.gear).expect("validated");
                torque_ports.push(TorquePort { port: p, node: dofs.len(), ratio: kinematics.gear_ratio[g] });
                dofs.push(Dof::PortRotation(p));
            }
        }
        let n = dofs.len();
        let gear_mass: Vec<f64> = train.gears.iter().map(geometry::mass).collect();
        let gear_inertia: Vec<f64> = train.gears.iter().map(geometry::inertia).collect();

        let mut mass = DVector::zeros(n);
        let mut rigid = DVector::zeros(n);
        for (g, d) in gear_dofs.iter().enumerate() {
            mass[d.rotation] = gear_inertia[g];
            rigid[d.rotation] = kinematics.gear_ratio[g];
            for t in d.translation.iter().flatten() {
                mass[*t] += gear_mass[g];
            }
        }
        for (beam, &(tilt, axial)) in train.beams.iter().zip(&beam_dofs) {
            mass[tilt] = beam.inertia;
            mass[axial] = beam.mass;
        }
        for tp in &torque_ports {
            mass[tp.node] = train.ports[tp.port].inertia.expect("validated");
            rigid[tp.node] = tp.ratio;
        }

        let mut k0 = DMatrix::zeros(n, n);
        let mut c0 = DMatrix::zeros(n, n);
        // Bearings: springs from a body to the housing along x, y, z (seed 000 eq. 7).
        let mut bearings = Vec::new();
        let mut rigid_claimed = vec![[false; 3]; ng];
        for b in &train.bearings {
            let g = body_owner[train.gear_index(&b.gear).expect("validated")];
            let mut springs = [None; 3];
            let mut carries_rigid = [false; 3];
            for axis in 0..3 {
                match (gear_dofs[g].translation[axis], [b.kx, b.ky, b.kz][axis]) {
                    (Some(i), Some(k)) => {
                        let body_mass = mass[i];
                        let c = element_damping(b.damping_ratio, k, body_mass);
                        add_spring(&mut k0, i, None, k);
                        add_spring(&mut c0, i, None, c);
                        springs[axis] = Some((k, c));
                    }
                    (None, _) if !rigid_claimed[g][axis] => {
                        rigid_claimed[g][axis] = true;
                        carries_rigid[axis] = true;
                    }
                    _ => {}
                }
            }
            bearings.push(BearingElement { gear: g, springs, carries_rigid });
        }
        // Balance beams (seed 000 eq. 9): z_a - arm phi - z, z_b + arm phi - z, and z itself.
        for (beam, &(tilt, axial)) in train.beams.iter().zip(&beam_dofs) {
            let z_of = |gear: &String| {
                gear_dofs[train.gear_index(gear).expect("validated")].translation[Axis::Z as usize].expect("a beam gives its bodies an axial coordinate")
            };
            let springs = [
                (beam.k_a, vec![(z_of(&beam.gears[0]), 1.0), (tilt, -beam.arm), (axial, -1.0)]),
                (beam.k_b, vec![(z_of(&beam.gears[1]), 1.0), (tilt, beam.arm), (axial, -1.0)]),
                (beam.k_pivot, vec![(axial, 1.0)]),
            ];
            for (k, v) in springs {
                add_rank_one(&mut k0, &v, k);
                add_rank_one(&mut c0, &v, element_damping(beam.damping_ratio, k, beam.mass));
            }
        }
        // Shafts: torsional springs between two gears (seed 000 eq. 8).
        for s in &train.shafts {
            let a = train.gear_index(&s.gears[0]).expect("validated");
            let b = train.gear_index(&s.gears[1]).expect("validated");
            let j_eq = gear_inertia[a] * gear_inertia[b] / (gear_inertia[a] + gear_inertia[b]);
            let (ia, ib) = (gear_dofs[a].rotation, gear_dofs[b].rotation);
            add_spring(&mut k0, ia, Some(ib), s.k);
            add_spring(&mut c0, ia, Some(ib), element_damping(s.damping_ratio, s.k, j_eq));
        }
        // Ports: a shaft spring from the port node to its gear.
        let mut speed_ports = Vec::new();
        for (p, port) in train.ports.iter().enumerate() {
            let g = train.gear_index(&port.gear).expect("validated");
            let ig = gear_dofs[g].rotation;
            match port.drive {
                Drive::Speed => {
                    let c = element_damping(port.shaft_damping_ratio, port.shaft_k, gear_inertia[g]);
                    add_spring(&mut k0, ig, None, port.shaft_k);
                    add_spring(&mut c0, ig, None, c);
                    speed_ports.push(SpeedPort { port: p, gear_rotation: ig, ratio: kinematics.gear_ratio[g], k: port.shaft_k, c });
                }
                Drive::Torque => {
                    let node = torque_ports.iter().find(|tp| tp.port == p).expect("assembled above").node;
                    let j_port = mass[node];
                    let j_eq = j_port * gear_inertia[g] / (j_port + gear_inertia[g]);
                    add_spring(&mut k0, ig, Some(node), port.shaft_k);
                    add_spring(&mut c0, ig, Some(node), element_damping(port.shaft_damping_ratio, port.shaft_k, j_eq));
                }
            }
        }
        // Meshes: rank-one terms along the tooth normal (seed 000 eq. 4-6, seed 001 eq. 5).
        let mut meshes = Vec::new();
        for m in &train.meshes {
            let a = train.gear_index(&m.gears[0]).expect("validated");
            let b = train.gear_index(&m.gears[1]).expect("validated");
            let geom =
                MeshGeometry::new(&train.gears[a], &train.gears[b], m.center_distance).map_err(|e| TrainError::invalid(format!("mesh '{}'", m.name), e))?;
            let k_mean = m.k_mean.unwrap_or_else(|| stiffness::mean_mesh_stiffness(&train.gears[a], &train.gears[b], &geom));
            let sense_a = kinematics.gear_sense[a];
            // The driving flank of gear a pushes gear b along the line of action, which leaves the
            // centre line (angle psi) at psi + s_a (90 deg - alpha_wt), s_a the sense of gear a;
            // for an internal pair the pitch point lies behind the pinion: the opposite direction.
            let psi = train
                .degrees(&m.installation_angle_deg)
                .map_err(|e| TrainError::invalid(format!("mesh '{}'", m.name), format!("installation_angle_deg {e}")))?
                .to_radians();
            let behind = if geom.internal { PI } else { 0.0 };
            let pressure_angle = match m.line_of_action {
                LineOfAction::PressureAngle => geom.working_pressure_angle,
                LineOfAction::Tangential => 0.0,
            };
            let lambda = psi + sense_a * (0.5 * PI - pressure_angle) + behind;
            let (cb, sb) = (geom.base_helix_angle.cos(), geom.base_helix_angle.sin());
            // Axial share of the tooth normal: -s_a h_a sin(beta_b), h = +1 right hand.
            let hand = match train.gears[a].hand {
                Some(Hand::Right) => 1.0,
                Some(Hand::Left) => -1.0,
                None => 0.0,
            };
            let normal = [cb * lambda.cos(), cb * lambda.sin(), -sense_a * hand * sb];
            let mut v = vec![(gear_dofs[a].rotation, cb * geom.base_radius[0]), (gear_dofs[b].rotation, -cb * geom.base_radius[1])];
            for axis in 0..3 {
                if normal[axis] != 0.0 {
                    if let Some(i) = gear_dofs[a].translation[axis] {
                        v.push((i, normal[axis]));
                    }
                    if let Some(i) = gear_dofs[b].translation[axis] {
                        v.push((i, -normal[axis]));
                    }
                }
            }
            // m_eq = I_a I_b / (I_a r_b^2 + I_b r_a^2) (DESIGN.md sec. 3).
            let (ia, ib) = (gear_inertia[a], gear_inertia[b]);
            let (ra, rb) = (geom.base_radius[0], geom.base_radius[1]);
            let m_eq = ia * ib / (ia * rb * rb + ib * ra * ra);
            let excitation = MeshExcitation::new(m, &geom, k_mean, 0.0);
            meshes.push(MeshElement {
                gears: [a, b],
                damping: element_damping(m.damping_ratio, excitation.mean_stiffness(), m_eq),
                excitation,
                v,
                normal,
                driver_teeth: train.gears[a].teeth as f64,
                driver_rotation: gear_dofs[a].rotation,
                driver_ratio: kinematics.gear_ratio[a],
                phase: train.degrees(&m.phase_deg).map_err(|e| TrainError::invalid(format!("mesh '{}'", m.name), format!("phase_deg {e}")))? / 360.0,
                geometry: geom,
                backlash: m.backlash,
            });
        }
        let coupling = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .filter(|&(i, j)| k0[(i, j)] != 0.0 || c0[(i, j)] != 0.0)
            .map(|(i, j)| (i, j, k0[(i, j)], c0[(i, j)]))
            .collect();
        Ok(Assembly { kinematics, dofs, gear_dofs, mass, k0, c0, coupling, rigid, meshes, bearings, speed_ports, torque_ports })
    }

    pub fn dimension(&self) -> usize {
        self.dofs.len()
    }

    /// Whether the train can turn freely (no port prescribes a speed): one rigid-body mode.
    pub fn is_free(&self) -> bool {
        self.speed_ports.is_empty()
    }

    /// K0 + sum_i k_mean,i v_i v_i^T: the stiffness of the mean-stiffness system.
    pub fn mean_stiffness(&self) -> DMatrix<f64> {
        self.mean_stiffness_with(|_| true)
    }

    /// The same with only the meshes whose teeth touch (`in_contact(mesh index)`).
    pub fn mean_stiffness_with(&self, in_contact: impl Fn(usize) -> bool) -> DMatrix<f64> {
        let mut k = self.k0.clone();
        for m in self.meshes.iter().enumerate().filter(|(i, _)| in_contact(*i)).map(|(_, m)| m) {
            for &(i, ci) in &m.v {
                for &(j, cj) in &m.v {
                    k[(i, j)] += m.excitation.mean_stiffness() * ci * cj;
                }
            }
        }
        k
    }
}
