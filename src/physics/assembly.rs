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
use crate::train::{Drive, Hand, LineOfAction, PlanetOf, Train, TrainError};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// What a generalized coordinate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    /// Rotation of a member (a gear, or a carrier after the gears), rad, positive in its
    /// running direction.
    Rotation(usize),
    /// Translation of a member's body along x, y or z (axial), m: the global axes, or those of
    /// the carrier frame for the bodies of a planetary set.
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

/// The coordinates of one member: its rotation and the translations its body's bearings (and
/// balance beams, and a planet's pin) allow; members on one body share the translations.
#[derive(Debug, Clone, PartialEq)]
pub struct MemberDofs {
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
    /// Mesh phase phi = cycles_per_theta Theta + sum_j w_j u_j + phase (cycles): z_a theta_a /
    /// (2 pi) of the driving gear, or z s (phi_g - phi_c) / (2 pi) of a planetary set's sun or
    /// ring against its carrier; (coordinate, w_j) per rotation and the rigid-body rate >= 0.
    pub phase_terms: Vec<(usize, f64)>,
    pub cycles_per_theta: f64,
    /// Phase offset, cycles.
    pub phase: f64,
    /// Clearance along the tooth normal, m (0: always in contact).
    pub backlash: f64,
}

impl MeshElement {
    /// Mesh phase phi (cycles) and its rate (cycles/s) at reference angle/speed Theta, Omega.
    pub fn phase(&self, theta: f64, omega: f64, u: &[f64], du: &[f64]) -> (f64, f64) {
        let (mut phi, mut rate) = (self.cycles_per_theta * theta + self.phase, self.cycles_per_theta * omega);
        for &(i, w) in &self.phase_terms {
            phi += w * u[i];
            rate += w * du[i];
        }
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
    /// The member that owns the bearing's body.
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

/// A body that translates in the frame of a turning carrier: in that frame (angle w_c Theta,
/// rate Omega = w_c Theta') m (x'' + 2 Omega J x' + Omega' J (p + x) - Omega^2 (p + x)) = F,
/// J the quarter turn and p the body's place in the frame (a planet's pin, the centre).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameBody {
    pub x: usize,
    pub y: usize,
    pub mass: f64,
    pub place: [f64; 2],
}

/// The bodies of one planetary set whose carrier turns, and the carrier's rate per unit
/// reference speed w_c (counter-clockwise positive).
#[derive(Debug, Clone, PartialEq)]
pub struct RotatingFrame {
    pub rate_per_theta: f64,
    pub bodies: Vec<FrameBody>,
    /// The carrier's rotation and sum m_p R_c^2 over its planets: the pins carry the planets'
    /// centrifugal loads P = m_p Omega^2 R_c and turn them with the carrier, a torsional
    /// stiffness Omega^2 sum m_p R_c^2 (the second-order term 1/2 k_pin theta_c^2 R_c x_r of the
    /// pin springs at x_r = P / k_pin). It cancels the tangential pull the centrifugal field
    /// exerts on planets the carrier has turned, which no rigid rotation may feel.
    pub carrier_rotation: usize,
    pub planet_inertia_about_axis: f64,
}

impl RotatingFrame {
    /// Adds the frame's inertial forces (Coriolis, centrifugal, Euler) and the turning pin
    /// loads at reference speed and acceleration omega, alpha to `force`; the Euler term on p
    /// is M r Theta'' (`Assembly::rigid`).
    pub fn add_inertial_forces(&self, omega: f64, alpha: f64, u: &[f64], du: &[f64], force: &mut [f64]) {
        let (rate, rate_change) = (self.rate_per_theta * omega, self.rate_per_theta * alpha);
        for b in &self.bodies {
            let (x, y) = (u[b.x], u[b.y]);
            force[b.x] += b.mass * (2.0 * rate * du[b.y] + rate_change * y + rate * rate * (b.place[0] + x));
            force[b.y] += b.mass * (-2.0 * rate * du[b.x] - rate_change * x + rate * rate * (b.place[1] + y));
        }
        force[self.carrier_rotation] -= rate * rate * self.planet_inertia_about_axis * u[self.carrier_rotation];
    }

    /// The stiffness these forces add at reference speed omega, as diagonal entries (the
    /// constant centrifugal load m Omega^2 p aside).
    pub fn stiffness(&self, omega: f64) -> Vec<(usize, f64)> {
        let rate_squared = (self.rate_per_theta * omega).powi(2);
        let mut entries: Vec<(usize, f64)> = self.bodies.iter().flat_map(|b| [(b.x, -b.mass * rate_squared), (b.y, -b.mass * rate_squared)]).collect();
        entries.push((self.carrier_rotation, rate_squared * self.planet_inertia_about_axis));
        entries
    }
}

/// The radii and planet places of the planetary sets.
struct PlanetaryLayout {
    /// Carrier radius R_c per set: the working centre distance of its sun-planet meshes.
    radius: Vec<f64>,
    planets: Vec<u32>,
}

impl PlanetaryLayout {
    /// Checks that each planet meshes with sun and ring at one centre distance.
    fn new(train: &Train) -> Result<PlanetaryLayout, TrainError> {
        let mut radius = Vec::new();
        for (s, set) in train.planetary_sets.iter().enumerate() {
            let entry = format!("planetary set '{}'", set.name);
            let sun = &train.gears[train.gear_index(&set.sun).expect("validated")];
            let ring = &train.gears[train.gear_index(&set.ring).expect("validated")];
            let mut r_c = None;
            for planet in train.gears.iter().filter(|g| g.planet_of.is_some_and(|p| p.set == s)) {
                let a_sun = MeshGeometry::new(sun, planet, None).map_err(|e| TrainError::invalid(&entry, e))?.center_distance;
                let a_ring = MeshGeometry::new(planet, ring, None).map_err(|e| TrainError::invalid(&entry, e))?.center_distance;
                if (a_sun - a_ring).abs() > 1e-9 * a_sun || r_c.is_some_and(|r: f64| (r - a_sun).abs() > 1e-9 * a_sun) {
                    return Err(TrainError::invalid(
                        &entry,
                        format!(
                            "planet '{}' meets the sun at a centre distance of {a_sun:.6e} m and the ring at {a_ring:.6e} m: they must be one carrier radius (z_ring = z_sun + 2 z_planet without profile shifts)",
                            planet.name
                        ),
                    ));
                }
                r_c = Some(a_sun);
            }
            radius.push(r_c.expect("a set has planets"));
        }
        Ok(PlanetaryLayout { radius, planets: train.planetary_sets.iter().map(|s| s.planets).collect() })
    }

    /// The radial and tangential unit vectors of a planet's place in its carrier frame.
    fn directions(&self, p: PlanetOf) -> ([f64; 2], [f64; 2]) {
        let psi = 2.0 * PI * p.planet as f64 / self.planets[p.set] as f64;
        ([psi.cos(), psi.sin()], [-psi.sin(), psi.cos()])
    }
}

/// The bodies that translate in the frame of a turning carrier. Their bearings must be
/// isotropic (the frame turns against the housing) and they may not also mesh in the housing
/// frame or in another set.
fn rotating_frames(
    train: &Train,
    kinematics: &Kinematics,
    member_dofs: &[MemberDofs],
    body_owner: &[usize],
    mass: &DVector<f64>,
    layout: &PlanetaryLayout,
) -> Result<Vec<RotatingFrame>, TrainError> {
    let ng = train.gears.len();
    let mut frame_of_body: Vec<Option<usize>> = vec![None; train.member_count()];
    let mut place: Vec<[f64; 2]> = vec![[0.0; 2]; train.member_count()];
    for (s, set) in train.planetary_sets.iter().enumerate() {
        let members = [set.sun.as_str(), set.ring.as_str(), set.carrier.as_str()].map(|n| train.member_index(n).expect("validated"));
        let planets = (0..ng).filter(|&g| train.gears[g].planet_of.is_some_and(|p| p.set == s));
        for m in members.into_iter().chain(planets) {
            let body = body_owner[m];
            if member_dofs[body].translation[0].is_none() && member_dofs[body].translation[1].is_none() {
                continue;
            }
            if let Some(other) = frame_of_body[body].filter(|&o| o != s) {
                return Err(TrainError::invalid(
                    format!("body '{}'", train.body_of(body)),
                    format!(
                        "translates in the carrier frames of the sets '{}' and '{}': hold it radially (no kx, ky) in one of them",
                        train.planetary_sets[other].name, set.name
                    ),
                ));
            }
            frame_of_body[body] = Some(s);
            if let Some(p) = train.gears.get(m).and_then(|g| g.planet_of) {
                let (e_r, _) = layout.directions(p);
                place[body] = [layout.radius[s] * e_r[0], layout.radius[s] * e_r[1]];
            }
        }
    }
    for m in train.meshes.iter().filter(|m| m.planet_of.is_none()) {
        for gear in &m.gears {
            let body = body_owner[train.gear_index(gear).expect("validated")];
            if let Some(s) = frame_of_body[body] {
                return Err(TrainError::invalid(
                    format!("mesh '{}'", m.name),
                    format!(
                        "gear '{gear}' translates radially in the carrier frame of set '{}' and cannot also mesh in the housing frame: hold its body radially (no kx, ky)",
                        train.planetary_sets[s].name
                    ),
                ));
            }
        }
    }
    let mut frames = Vec::new();
    for (s, _) in train.planetary_sets.iter().enumerate() {
        let rate_per_theta = kinematics.ratio[ng + s] * kinematics.sense[ng + s];
        let mut bodies = Vec::new();
        for body in (0..train.member_count()).filter(|&b| frame_of_body[b] == Some(s)) {
            let [x, y, _] = member_dofs[body].translation;
            let (Some(x), Some(y)) = (x, y) else {
                return Err(TrainError::invalid(
                    format!("body '{}'", train.body_of(body)),
                    format!(
                        "translates in one radial direction only in the carrier frame of set '{}': give its bearings both kx and ky",
                        train.planetary_sets[s].name
                    ),
                ));
            };
            if rate_per_theta != 0.0 {
                for b in train.bearings.iter().filter(|b| body_owner[train.member_index(&b.gear).expect("validated")] == body) {
                    if b.kx != b.ky {
                        return Err(TrainError::invalid(
                            format!("bearing '{}'", b.name),
                            format!(
                                "holds a body in the turning carrier frame of set '{}': it must be isotropic, kx = ky (here {:?} and {:?})",
                                train.planetary_sets[s].name, b.kx, b.ky
                            ),
                        ));
                    }
                }
            }
            bodies.push(FrameBody { x, y, mass: mass[x], place: place[body] });
        }
        let planet_inertia_about_axis: f64 = (0..ng)
            .filter(|&g| train.gears[g].planet_of.is_some_and(|p| p.set == s))
            .map(|g| mass[member_dofs[g].translation[0].expect("a planet translates")] * layout.radius[s].powi(2))
            .sum();
        if rate_per_theta != 0.0 && !bodies.is_empty() {
            frames.push(RotatingFrame { rate_per_theta, bodies, carrier_rotation: member_dofs[ng + s].rotation, planet_inertia_about_axis });
        }
    }
    Ok(frames)
}

/// The assembled model: matrices, elements and the map of coordinates.
#[derive(Debug, Clone)]
pub struct Assembly {
    pub kinematics: Kinematics,
    pub dofs: Vec<Dof>,
    /// Per member: the gears, then the carriers.
    pub member_dofs: Vec<MemberDofs>,
    /// Diagonal of M.
    pub mass: DVector<f64>,
    /// 1 / M_ii: the right-hand side multiplies (a division costs several multiplications).
    pub inverse_mass: Vec<f64>,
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
    /// The planetary sets whose carriers turn, with the bodies in their frames.
    pub frames: Vec<RotatingFrame>,
    /// Carrier radius R_c per planetary set, m.
    pub carrier_radius: Vec<f64>,
    /// Per clutch and per brake of the train file: its spring while closed.
    pub clutches: Vec<Option<TorsionalSpring>>,
    pub brakes: Vec<Option<TorsionalSpring>>,
}

/// A torsional spring and damper between two rotations, or from one to the housing.
#[derive(Debug, Clone, PartialEq)]
pub struct TorsionalSpring {
    pub a: usize,
    pub b: Option<usize>,
    pub k: f64,
    pub c: f64,
}

impl TorsionalSpring {
    /// The torque it transmits from a (to b or the housing), N m: k (u_a - u_b) + c (u_a' - u_b').
    pub fn torque(&self, u: &[f64], du: &[f64]) -> f64 {
        let (twist, rate) = match self.b {
            Some(b) => (u[self.a] - u[b], du[self.a] - du[b]),
            None => (u[self.a], du[self.a]),
        };
        self.k * twist + self.c * rate
    }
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
        let nm = train.member_count();
        let member = |name: &str| train.member_index(name).expect("validated member");
        // Physical angular velocity per unit reference speed, counter-clockwise positive.
        let w = |m: usize| kinematics.ratio[m] * kinematics.sense[m];
        let mut dofs = Vec::new();
        let mut member_dofs: Vec<MemberDofs> = Vec::with_capacity(nm);
        // The first member of each body owns the body's translations.
        let body_owner: Vec<usize> = (0..nm).map(|g| (0..nm).find(|&h| train.body_of(h) == train.body_of(g)).expect("g itself")).collect();
        let planet = |m: usize| train.gears.get(m).and_then(|g| g.planet_of);
        for g in 0..nm {
            let rotation = dofs.len();
            dofs.push(Dof::Rotation(g));
            let translation = if body_owner[g] != g {
                member_dofs[body_owner[g]].translation
            } else {
                let on_body = |name: &String| train.member_index(name).is_some_and(|h| body_owner[h] == g);
                let mut translation = [None; 3];
                for axis in [Axis::X, Axis::Y, Axis::Z] {
                    let bearing = train.bearings.iter().filter(|b| on_body(&b.gear)).any(|b| [b.kx, b.ky, b.kz][axis as usize].is_some());
                    let beam = axis == Axis::Z && train.beams.iter().any(|b| b.gears.iter().any(on_body));
                    // A planet sits on its pin: radial and tangential springs, an axial one if given.
                    let pin = planet(g).is_some_and(|p| axis != Axis::Z || train.planetary_sets[p.set].pin_kz.is_some());
                    if bearing || beam || pin {
                        translation[axis as usize] = Some(dofs.len());
                        dofs.push(Dof::Translation(g, axis));
                    }
                }
                translation
            };
            member_dofs.push(MemberDofs { rotation, translation });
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
                torque_ports.push(TorquePort { port: p, node: dofs.len(), ratio: kinematics.ratio[member(&port.gear)] });
                dofs.push(Dof::PortRotation(p));
            }
        }
        let n = dofs.len();
        let set_of_carrier = |m: usize| train.carrier_set(m).map(|s| &train.planetary_sets[s]);
        let member_mass: Vec<f64> = (0..nm).map(|m| set_of_carrier(m).map_or_else(|| geometry::mass(&train.gears[m]), |s| s.carrier_mass)).collect();
        let member_inertia: Vec<f64> = (0..nm).map(|m| set_of_carrier(m).map_or_else(|| geometry::inertia(&train.gears[m]), |s| s.carrier_inertia)).collect();
        let carriers = PlanetaryLayout::new(train)?;

        let mut mass = DVector::zeros(n);
        let mut rigid = DVector::zeros(n);
        for (g, d) in member_dofs.iter().enumerate() {
            mass[d.rotation] = member_inertia[g];
            rigid[d.rotation] = kinematics.ratio[g];
            for t in d.translation.iter().flatten() {
                mass[*t] += member_mass[g];
            }
        }
        // A planet's rigid motion in the carrier frame at rest: R_c w_c along its tangent e_t.
        for g in 0..ng {
            if let Some(p) = planet(g) {
                let (_, e_t) = carriers.directions(p);
                let speed = carriers.radius[p.set] * w(ng + p.set);
                for axis in 0..2 {
                    rigid[member_dofs[g].translation[axis].expect("a planet translates")] = speed * e_t[axis];
                }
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

        let frames = rotating_frames(train, &kinematics, &member_dofs, &body_owner, &mass, &carriers)?;
        let mut k0 = DMatrix::zeros(n, n);
        let mut c0 = DMatrix::zeros(n, n);
        // Bearings: springs from a body to the housing along x, y, z (seed 000 eq. 7); on the
        // body of a planetary set's member, along the axes of the carrier frame.
        let mut bearings = Vec::new();
        let mut rigid_claimed = vec![[false; 3]; nm];
        for b in &train.bearings {
            let g = body_owner[member(&b.gear)];
            let mut springs = [None; 3];
            let mut carries_rigid = [false; 3];
            for axis in 0..3 {
                match (member_dofs[g].translation[axis], [b.kx, b.ky, b.kz][axis]) {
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
        // Planet pins: radial and tangential springs from each planet to its pin on the
        // carrier, which a carrier rotation theta_c moves by R_c theta_c along e_t; an axial one.
        for g in 0..ng {
            let Some(p) = planet(g) else { continue };
            let set = &train.planetary_sets[p.set];
            let carrier = &member_dofs[ng + p.set];
            let (e_r, e_t) = carriers.directions(p);
            let planet_dofs = &member_dofs[g];
            let c = element_damping(set.pin_damping_ratio, set.pin_k, member_mass[g]);
            for (direction, rotation) in [(e_r, 0.0), (e_t, -carriers.radius[p.set] * kinematics.sense[ng + p.set])] {
                let mut v = Vec::new();
                for axis in 0..2 {
                    v.push((planet_dofs.translation[axis].expect("a planet translates"), direction[axis]));
                    if let Some(i) = carrier.translation[axis] {
                        v.push((i, -direction[axis]));
                    }
                }
                if rotation != 0.0 {
                    v.push((carrier.rotation, rotation));
                }
                add_rank_one(&mut k0, &v, set.pin_k);
                add_rank_one(&mut c0, &v, c);
            }
            if let (Some(kz), Some(i)) = (set.pin_kz, planet_dofs.translation[2]) {
                let v: Vec<(usize, f64)> = std::iter::once((i, 1.0)).chain(carrier.translation[2].map(|j| (j, -1.0))).collect();
                add_rank_one(&mut k0, &v, kz);
                add_rank_one(&mut c0, &v, element_damping(set.pin_damping_ratio, kz, member_mass[g]));
            }
        }
        // Balance beams (seed 000 eq. 9): z_a - arm phi - z, z_b + arm phi - z, and z itself.
        for (beam, &(tilt, axial)) in train.beams.iter().zip(&beam_dofs) {
            let z_of = |gear: &String| member_dofs[member(gear)].translation[Axis::Z as usize].expect("a beam gives its bodies an axial coordinate");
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
        // Shafts and closed clutches: torsional springs between two members (seed 000 eq. 8,
        // seed 004 eq. 12); closed brakes: torsional springs to the housing.
        let connections = train
            .shafts
            .iter()
            .map(|s| (&s.gears, s.k, s.damping_ratio))
            .chain(train.clutches.iter().filter(|c| c.closed).map(|c| (&c.members, c.k, c.damping_ratio)));
        let mut clutches = Vec::new();
        for (members, k, zeta) in connections {
            let (a, b) = (member(&members[0]), member(&members[1]));
            let j_eq = member_inertia[a] * member_inertia[b] / (member_inertia[a] + member_inertia[b]);
            let spring = TorsionalSpring { a: member_dofs[a].rotation, b: Some(member_dofs[b].rotation), k, c: element_damping(zeta, k, j_eq) };
            add_spring(&mut k0, spring.a, spring.b, k);
            add_spring(&mut c0, spring.a, spring.b, spring.c);
            clutches.push(spring);
        }
        // The shafts' springs came first; the closed clutches' follow.
        let clutches = {
            let mut closed = clutches.into_iter().skip(train.shafts.len());
            train.clutches.iter().map(|c| if c.closed { closed.next() } else { None }).collect()
        };
        let brakes = train
            .brakes
            .iter()
            .map(|brake| {
                brake.closed.then(|| {
                    let m = member(&brake.member);
                    let spring = TorsionalSpring {
                        a: member_dofs[m].rotation,
                        b: None,
                        k: brake.k,
                        c: element_damping(brake.damping_ratio, brake.k, member_inertia[m]),
                    };
                    add_spring(&mut k0, spring.a, None, spring.k);
                    add_spring(&mut c0, spring.a, None, spring.c);
                    spring
                })
            })
            .collect();
        // Ports: a shaft spring from the port node to its member.
        let mut speed_ports = Vec::new();
        for (p, port) in train.ports.iter().enumerate() {
            let g = member(&port.gear);
            let ig = member_dofs[g].rotation;
            match port.drive {
                Drive::Speed => {
                    let c = element_damping(port.shaft_damping_ratio, port.shaft_k, member_inertia[g]);
                    add_spring(&mut k0, ig, None, port.shaft_k);
                    add_spring(&mut c0, ig, None, c);
                    speed_ports.push(SpeedPort { port: p, gear_rotation: ig, ratio: kinematics.ratio[g], k: port.shaft_k, c });
                }
                Drive::Torque => {
                    let node = torque_ports.iter().find(|tp| tp.port == p).expect("assembled above").node;
                    let j_port = mass[node];
                    let j_eq = j_port * member_inertia[g] / (j_port + member_inertia[g]);
                    add_spring(&mut k0, ig, Some(node), port.shaft_k);
                    add_spring(&mut c0, ig, Some(node), element_damping(port.shaft_damping_ratio, port.shaft_k, j_eq));
                }
            }
        }
        // Meshes: rank-one terms along the tooth normal (seed 000 eq. 4-6, seed 001 eq. 5); a
        // planetary set's in the frame of its carrier, where its planets stand still.
        let mut meshes = Vec::new();
        for m in &train.meshes {
            let entry = || format!("mesh '{}'", m.name);
            let a = train.gear_index(&m.gears[0]).expect("validated");
            let b = train.gear_index(&m.gears[1]).expect("validated");
            let geom = MeshGeometry::new(&train.gears[a], &train.gears[b], m.center_distance).map_err(|e| TrainError::invalid(entry(), e))?;
            let k_mean = m.k_mean.unwrap_or_else(|| stiffness::mean_mesh_stiffness(&train.gears[a], &train.gears[b], &geom));
            // Velocities relative to the frame of the mesh: the housing, or the carrier.
            let frame = m.planet_of.map_or(0.0, |p| w(ng + p.set));
            let relative_sense = |g: usize| if w(g) - frame < 0.0 { -1.0 } else { 1.0 };
            let sense_a = relative_sense(a);
            // The driving flank of gear a pushes gear b along the line of action: along a's motion
            // at the pitch point, tilted by the pressure angle so that it pushes the gears apart.
            // From the centre line (angle psi, a to b) that is psi + s_a (90 deg - alpha_wt), s_a
            // the sense of gear a; when b is a ring the pitch point lies behind the pinion: the
            // opposite direction; when a is the ring it lies beyond b, and the force on b points
            // back toward the ring's centre: psi + 180 deg - s_a (90 deg - alpha_wt).
            let psi = train.degrees(&m.installation_angle_deg).map_err(|e| TrainError::invalid(entry(), format!("installation_angle_deg {e}")))?.to_radians();
            let pressure_angle = match m.line_of_action {
                LineOfAction::PressureAngle => geom.working_pressure_angle,
                LineOfAction::Tangential => 0.0,
            };
            let lambda = match (train.gears[a].internal, train.gears[b].internal) {
                (true, _) => psi + PI - sense_a * (0.5 * PI - pressure_angle),
                (false, true) => psi + sense_a * (0.5 * PI - pressure_angle) + PI,
                (false, false) => psi + sense_a * (0.5 * PI - pressure_angle),
            };
            let (cb, sb) = (geom.base_helix_angle.cos(), geom.base_helix_angle.sin());
            // Axial share of the tooth normal: -s_a h_a sin(beta_b), h = +1 right hand.
            let hand = match train.gears[a].hand {
                Some(Hand::Right) => 1.0,
                Some(Hand::Left) => -1.0,
                None => 0.0,
            };
            let normal = match train.gears[b].face {
                // A face gear (seed 002 eq. 2: its F_mx, F_mz on the pinion): along the pinion's
                // surface motion at the pitch point, t = s_a h (e_a x e_z) with h = +1 when the
                // face gear lies above the pinion (-1 below), tilted by alpha_n toward h e_z,
                // which pushes the two apart.
                Some(side) => {
                    let above = side.above();
                    let axis = train.gears[a].axis_deg.expect("a face gear's pinion has an axis").to_radians();
                    let (c, s) = (pressure_angle.cos(), pressure_angle.sin());
                    [c * sense_a * above * axis.sin(), -c * sense_a * above * axis.cos(), s * above]
                }
                None => [cb * lambda.cos(), cb * lambda.sin(), -sense_a * hand * sb],
            };
            // delta = cos(beta_b) s_a (r_b,a phi_a +- r_b,b phi_b) + n . (x_a - x_b) in physical
            // angles phi = sense * theta (+ for an external pair, - for an internal one, -s for
            // a face gear).
            let pair_sign = match train.gears[b].face {
                Some(side) => -crate::physics::kinematics::face_sense(train, m, side),
                None if geom.internal => -1.0,
                None => 1.0,
            };
            let mut v = vec![
                (member_dofs[a].rotation, cb * sense_a * geom.base_radius[0] * kinematics.sense[a]),
                (member_dofs[b].rotation, cb * sense_a * pair_sign * geom.base_radius[1] * kinematics.sense[b]),
            ];
            for axis in 0..3 {
                if normal[axis] != 0.0 {
                    if let Some(i) = member_dofs[a].translation[axis] {
                        v.push((i, normal[axis]));
                    }
                    if let Some(i) = member_dofs[b].translation[axis] {
                        v.push((i, -normal[axis]));
                    }
                }
            }
            // The phase follows the driving gear, or in a planetary set the sun or ring turning
            // against the carrier: phi = z s (phi_g - phi_c) / (2 pi) + phase. The planets'
            // meshes are shifted by their spacing, -s z psi_n / (2 pi) cycles (equal spacing
            // puts the n-th planet psi_n further round).
            let (phase_gear, spacing) = match m.planet_of {
                Some(p) => {
                    let central = if planet(a).is_some() { b } else { a };
                    let s = relative_sense(central);
                    (central, -s * train.gears[central].teeth as f64 * p.planet as f64 / train.planetary_sets[p.set].planets as f64)
                }
                None => (a, 0.0),
            };
            let cycles = train.gears[phase_gear].teeth as f64 / (2.0 * PI) * relative_sense(phase_gear);
            let mut phase_terms = vec![(member_dofs[phase_gear].rotation, cycles * kinematics.sense[phase_gear])];
            if let Some(p) = m.planet_of {
                phase_terms.push((member_dofs[ng + p.set].rotation, -cycles * kinematics.sense[ng + p.set]));
            }
            let cycles_per_theta = cycles * (w(phase_gear) - frame);
            // m_eq = I_a I_b / (I_a r_b^2 + I_b r_a^2) (DESIGN.md sec. 3).
            let (ia, ib) = (member_inertia[a], member_inertia[b]);
            let (ra, rb) = (geom.base_radius[0], geom.base_radius[1]);
            let m_eq = ia * ib / (ia * rb * rb + ib * ra * ra);
            let excitation = MeshExcitation::new(m, &geom, k_mean, 0.0);
            let phase_deg = train.degrees(&m.phase_deg).map_err(|e| TrainError::invalid(entry(), format!("phase_deg {e}")))?;
            meshes.push(MeshElement {
                gears: [a, b],
                damping: element_damping(m.damping_ratio, excitation.mean_stiffness(), m_eq),
                excitation,
                v,
                normal,
                phase_terms,
                cycles_per_theta,
                phase: phase_deg / 360.0 + spacing,
                geometry: geom,
                backlash: m.backlash,
            });
        }
        let coupling = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .filter(|&(i, j)| k0[(i, j)] != 0.0 || c0[(i, j)] != 0.0)
            .map(|(i, j)| (i, j, k0[(i, j)], c0[(i, j)]))
            .collect();
        Ok(Assembly {
            kinematics,
            dofs,
            member_dofs,
            inverse_mass: mass.iter().map(|m| 1.0 / m).collect(),
            mass,
            k0,
            c0,
            coupling,
            rigid,
            meshes,
            bearings,
            speed_ports,
            torque_ports,
            frames,
            carrier_radius: carriers.radius,
            clutches,
            brakes,
        })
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
