//! Assembly of the equations of motion (the common form of the five source papers of docs/references.md):
//!
//!   M u'' + C0 u' + K0 u + sum_i v_i [k_i(phi_i) (v_i^T u - e_i) + c_i (v_i^T u' - e_i')]
//!       = f_ports - M r Theta''
//!
//! written for the deviation u = q - r Theta from the rigid-body rotation r Theta of the
//! train (Theta: the reference port angle, r: the speed ratios of `Kinematics`). Every element
//! satisfies K0 r = 0, C0 r = 0 and v_i^T r = 0, so u stays small however far the train turns
//! and the transmission error v_i^T q = v_i^T u keeps its precision over long runs.
//!
//! `Assembly::new` takes a resolved model and refuses what its geometry and kinematics do not
//! allow, with the entry named; the names are the model's ids, so it cannot fail on one.

mod coordinates;
mod meshes;
mod planetary;
mod springs;
mod tilt;

pub use coordinates::{Axis, Coordinates, Dof, MemberDofs, AXES};
pub use meshes::MeshElement;
pub use planetary::{FrameBody, RotatingFrame};
pub use springs::{BearingElement, LinearSpring, PinElement, SpeedPort, TorquePort, TorsionalSpring};
pub use tilt::TiltingBody;

use super::excitation::Waveforms;
use super::geometry;
use super::kinematics::Kinematics;
use super::mesh::MeshKind;
use crate::error::{Error, Result};
use crate::model::{BodyId, Member, MeshId, Model, StageId};
use nalgebra::{DMatrix, DVector};
use planetary::PlanetaryLayout;

/// The assembled model: matrices, elements and the map of coordinates.
#[derive(Debug, Clone)]
pub struct Assembly {
    pub kinematics: Kinematics,
    pub dofs: Vec<Dof>,
    /// Per member: the gears, then the carriers.
    pub member_dofs: Vec<MemberDofs>,
    /// Per member, the body that carries it.
    pub body_of_member: Vec<BodyId>,
    /// Per beam: (tilt, axial translation).
    pub beam_dofs: Vec<(usize, usize)>,
    /// Per body, the axial position its translations and tilts refer to (its centre of mass
    /// where it tilts), m.
    pub body_reference: Vec<f64>,
    /// The bodies that tilt, with their gyroscopic terms.
    pub tilting: Vec<TiltingBody>,
    /// Mass and polar inertia of every member (given, or of its steel blank), kg and kg m^2.
    pub member_mass: Vec<f64>,
    pub member_inertia: Vec<f64>,
    /// Diagonal of M.
    pub mass: DVector<f64>,
    /// 1 / M_ii: the right-hand side multiplies (a division costs several multiplications).
    pub inverse_mass: Vec<f64>,
    pub k0: DMatrix<f64>,
    pub c0: DMatrix<f64>,
    /// The nonzero entries (i, j, K0_ij, C0_ij): K0 and C0 are sparse (springs couple few
    /// coordinates), and the equations of motion run over these only.
    pub coupling: Vec<(usize, usize, f64, f64)>,
    /// The dampers' dissipation u'^T C0 u' as (i, j, c) over i <= j (2 C0_ij off the diagonal).
    pub dissipation: Vec<(usize, usize, f64)>,
    /// Rigid-body direction r: dq/dTheta.
    pub rigid: DVector<f64>,
    pub meshes: Vec<MeshElement>,
    pub bearings: Vec<BearingElement>,
    pub pins: Vec<PinElement>,
    pub speed_ports: Vec<SpeedPort>,
    pub torque_ports: Vec<TorquePort>,
    /// The planetary sets whose carriers turn, with the bodies in their frames.
    pub frames: Vec<RotatingFrame>,
    /// Carrier radius R_c per planetary set, m.
    pub carrier_radius: Vec<f64>,
    /// Per shaft its spring; per clutch and per brake its spring while closed.
    pub shafts: Vec<TorsionalSpring>,
    pub clutches: Vec<Option<TorsionalSpring>>,
    pub brakes: Vec<Option<TorsionalSpring>>,
    /// What is unusual about the model's numbers, though not wrong (`physics::plausibility`).
    pub warnings: Vec<String>,
}

/// c = 2 zeta sqrt(k m): proportional damping per element.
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

/// What the assembly builds up, element kind by element kind.
struct Builder<'a> {
    model: &'a Model,
    kinematics: Kinematics,
    coordinates: Coordinates,
    layout: PlanetaryLayout,
    body_reference: Vec<f64>,
    tilting: Vec<TiltingBody>,
    member_mass: Vec<f64>,
    member_inertia: Vec<f64>,
    mass: DVector<f64>,
    rigid: DVector<f64>,
    k0: DMatrix<f64>,
    c0: DMatrix<f64>,
    meshes: Vec<MeshElement>,
    bearings: Vec<BearingElement>,
    pins: Vec<PinElement>,
    speed_ports: Vec<SpeedPort>,
    torque_ports: Vec<TorquePort>,
    shafts: Vec<TorsionalSpring>,
    clutches: Vec<Option<TorsionalSpring>>,
    brakes: Vec<Option<TorsionalSpring>>,
}

/// The bore of each gear lies inside its reference circle, and its size and teeth are those
/// of a gear (`plausibility`); the warnings.
fn check_gears(model: &Model) -> Result<Vec<String>> {
    let mut warnings = Vec::new();
    for g in model.gears.values() {
        warnings.extend(super::plausibility::check_gear(g)?);
        let pitch_diameter = geometry::reference_diameter(g);
        if g.bore_diameter < 0.0 || g.bore_diameter >= pitch_diameter {
            return Err(Error::invalid(
                format!("gear '{}'", g.name),
                format!("bore_diameter = {} m must lie in [0, {}) m (the reference diameter)", g.bore_diameter, crate::units::readable(pitch_diameter)),
            ));
        }
    }
    Ok(warnings)
}

impl Assembly {
    pub fn new(model: &Model) -> Result<Assembly> {
        model.check_values()?;
        let mut warnings = check_gears(model)?;
        let body_reference = tilt::reference_positions(model);
        super::plausibility::check_tilt_supports(model, &body_reference)?;
        let bases = Builder::mesh_bases(model)?;
        let kinds: Vec<MeshKind> = bases.iter().map(|b| b.kind).collect();
        let kinematics = Kinematics::new(model, &kinds)?;
        let mut b = Builder::start(model, kinematics, body_reference)?;
        let frames = planetary::rotating_frames(model, &b.kinematics, &b.coordinates.member_dofs, &b.mass, &b.layout)?;
        b.bearings()?;
        b.planet_pins();
        b.beams();
        b.torsional_springs();
        b.ports();
        warnings.extend(b.meshes(bases)?);
        let mut assembly = b.finish(frames);
        assembly.warnings = warnings;
        assembly.check_meshes(model)?;
        Ok(assembly)
    }
}

impl<'a> Builder<'a> {
    /// The coordinates, the masses and the rigid-body direction.
    fn start(model: &'a Model, kinematics: Kinematics, body_reference: Vec<f64>) -> Result<Builder<'a>> {
        let coordinates = coordinates::layout(model);
        let layout = PlanetaryLayout::new(model)?;
        let n = coordinates.dofs.len();
        let (member_mass, member_inertia): (Vec<f64>, Vec<f64>) = model
            .members()
            .map(|m| match model.member(m) {
                Member::Gear(g) => (geometry::mass(&model.gears[g]), geometry::inertia(&model.gears[g])),
                Member::Carrier(s) => (model.sets[s].carrier_mass, model.sets[s].carrier_inertia),
            })
            .unzip();
        let mut mass = DVector::zeros(n);
        let mut rigid = DVector::zeros(n);
        for (m, d) in coordinates.member_dofs.iter().enumerate() {
            mass[d.rotation] = member_inertia[m];
            rigid[d.rotation] = kinematics.ratio[m];
            for t in d.translation.iter().flatten() {
                mass[*t] += member_mass[m];
            }
        }
        // A planet's rigid motion in the carrier frame at rest: R_c w_c along its tangent e_t.
        for (g, gear) in model.gears.iter() {
            if let Some(p) = gear.planet_of {
                let (_, e_t) = layout.directions(p);
                let speed = layout.radius[p.set.0] * kinematics.rate(model.carrier_member(p.set));
                let dofs = &coordinates.member_dofs[g.0];
                for axis in 0..2 {
                    rigid[dofs.translation[axis].expect("a planet translates")] = speed * e_t[axis];
                }
            }
        }
        for (beam, &(tilt, axial)) in model.beams.values().zip(&coordinates.beam_dofs) {
            mass[tilt] = beam.inertia;
            mass[axial] = beam.mass;
        }
        let mut tilting = Vec::new();
        for (b, body) in model.bodies.iter() {
            let owner = body.members[0];
            let Some(tilt) = coordinates.member_dofs[owner.0].tilt else { continue };
            let diametral_inertia = tilt::diametral_inertia(model, b, body_reference[b.0]);
            for i in tilt {
                mass[i] = diametral_inertia;
            }
            let frame_per_theta = match model.member(owner) {
                Member::Gear(g) => model.gears[g].planet_of.map_or(0.0, |p| kinematics.rate(model.carrier_member(p.set))),
                Member::Carrier(_) => 0.0,
            };
            // The spin's angular momentum sum_m I_m Omega_m: its members' polar inertias at the
            // inertia-weighted rate.
            let polar_inertia: f64 = body.members.iter().map(|m| member_inertia[m.0]).sum();
            let momentum: f64 = body.members.iter().map(|&m| member_inertia[m.0] * kinematics.rate(m)).sum();
            tilting.push(TiltingBody { body: b, tilt, polar_inertia, diametral_inertia, spin_per_theta: momentum / polar_inertia, frame_per_theta });
        }
        for (port, node) in model.ports.values().zip(&coordinates.port_nodes) {
            if let Some(node) = *node {
                mass[node] = port.inertia.expect("a torque-driven port has an inertia");
                rigid[node] = kinematics.ratio[port.member.0];
            }
        }
        Ok(Builder {
            model,
            kinematics,
            coordinates,
            layout,
            body_reference,
            tilting,
            member_mass,
            member_inertia,
            mass,
            rigid,
            k0: DMatrix::zeros(n, n),
            c0: DMatrix::zeros(n, n),
            meshes: Vec::new(),
            bearings: Vec::new(),
            pins: Vec::new(),
            speed_ports: Vec::new(),
            torque_ports: Vec::new(),
            shafts: Vec::new(),
            clutches: Vec::new(),
            brakes: Vec::new(),
        })
    }

    fn finish(mut self, frames: Vec<RotatingFrame>) -> Assembly {
        for bearing in &mut self.bearings {
            let in_frame = |f: &&RotatingFrame| f.bodies.iter().any(|b| Some(b.x) == bearing.translation[0]);
            bearing.frame_rate = frames.iter().find(in_frame).map_or(0.0, |f| f.rate_per_theta);
            if bearing.friction.is_none() {
                continue;
            }
            for (mi, m) in self.meshes.iter().enumerate() {
                let on_body = |side: usize| self.model.body_of(m.gears[side].into()) == bearing.body;
                // The first gear takes -F n (and minus the friction across), the second +.
                let sign = f64::from(u8::from(on_body(1))) - f64::from(u8::from(on_body(0)));
                let across = m.friction.as_ref().map_or([0.0; 2], |f| f.across);
                for axis in (0..3).filter(|&a| bearing.carries_rigid[a] && sign != 0.0) {
                    let t = if axis < 2 { across[axis] } else { 0.0 };
                    if m.normal[axis] != 0.0 || t != 0.0 {
                        bearing.rigid_loads.push((mi, axis, sign * m.normal[axis], sign * t));
                    }
                }
            }
        }
        let n = self.coordinates.dofs.len();
        let (k0, c0) = (&self.k0, &self.c0);
        let coupling = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .filter(|&(i, j)| k0[(i, j)] != 0.0 || c0[(i, j)] != 0.0)
            .map(|(i, j)| (i, j, k0[(i, j)], c0[(i, j)]))
            .collect();
        let dissipation = (0..n)
            .flat_map(|i| (i..n).map(move |j| (i, j)))
            .filter(|&(i, j)| c0[(i, j)] != 0.0)
            .map(|(i, j)| (i, j, if i == j { c0[(i, j)] } else { 2.0 * c0[(i, j)] }))
            .collect();
        Assembly {
            kinematics: self.kinematics,
            dofs: self.coordinates.dofs,
            member_dofs: self.coordinates.member_dofs,
            body_of_member: self.model.members().map(|m| self.model.body_of(m)).collect(),
            beam_dofs: self.coordinates.beam_dofs,
            body_reference: self.body_reference,
            tilting: self.tilting,
            member_mass: self.member_mass,
            member_inertia: self.member_inertia,
            inverse_mass: self.mass.iter().map(|m| 1.0 / m).collect(),
            mass: self.mass,
            k0: self.k0,
            c0: self.c0,
            coupling,
            dissipation,
            rigid: self.rigid,
            meshes: self.meshes,
            bearings: self.bearings,
            pins: self.pins,
            speed_ports: self.speed_ports,
            torque_ports: self.torque_ports,
            frames,
            carrier_radius: self.layout.radius,
            shafts: self.shafts,
            clutches: self.clutches,
            brakes: self.brakes,
            warnings: Vec::new(),
        }
    }
}

impl Assembly {
    /// What the assembled meshes show: a stiffness waveform that stays positive, and stages
    /// whose meshes share one tooth period.
    fn check_meshes(&self, model: &Model) -> Result<()> {
        for (m, mesh) in self.meshes.iter().zip(model.meshes.values()) {
            let k_min = m.excitation.minimum_stiffness();
            if k_min <= 0.0 {
                return Err(Error::invalid(
                    format!("mesh '{}'", mesh.name),
                    format!(
                        "the stiffness waveform reaches {k_min:.4e} N/m; it must stay > 0 over the mesh cycle (the ripple must stay below the mean stiffness {:.4e} N/m)",
                        m.excitation.mean_stiffness(m.excitation.waveforms())
                    ),
                ));
            }
        }
        for s in model.stages.ids() {
            self.check_stage(model, s)?;
        }
        Ok(())
    }

    /// Mesh cycles per reference revolution: the meshes of a stage share their tooth period.
    fn check_stage(&self, model: &Model, s: StageId) -> Result<()> {
        let stage = &model.stages[s];
        let cycles = |m: MeshId| 2.0 * std::f64::consts::PI * self.kinematics.mesh_cycles_per_radian(model, m);
        let first = cycles(stage.meshes[0]);
        for &m in &stage.meshes[1..] {
            let f = cycles(m);
            if (f - first).abs() > 1e-9 * first {
                return Err(Error::invalid(
                    format!("stage '{}'", stage.name),
                    format!(
                        "mesh '{}' meshes {f} times per reference revolution, the stage's first mesh {first}: the meshes of a stage share one tooth period",
                        model.meshes[m].name
                    ),
                ));
            }
        }
        Ok(())
    }

    pub fn dimension(&self) -> usize {
        self.dofs.len()
    }

    /// Whether some body that tilts spins: its modes then whirl and change with the speed.
    pub fn spins(&self) -> bool {
        self.tilting.iter().any(|t| t.spin_per_theta != 0.0)
    }

    /// Whether the train can turn freely (no port prescribes a speed): one rigid-body mode.
    pub fn is_free(&self) -> bool {
        self.speed_ports.is_empty()
    }

    /// The no-load waveforms of every mesh.
    pub fn waveforms(&self) -> Vec<Waveforms> {
        self.meshes.iter().map(|m| m.excitation.waveforms().clone()).collect()
    }

    /// K0 + sum_i k_mean,i v_i v_i^T: the stiffness of the mean-stiffness system at no load.
    pub fn mean_stiffness(&self) -> DMatrix<f64> {
        self.mean_stiffness_with(&self.waveforms(), |_| true)
    }

    /// The same with the meshes' waveforms at their loads, and only the meshes whose teeth
    /// touch (`in_contact(mesh index)`).
    pub fn mean_stiffness_with(&self, waveforms: &[Waveforms], in_contact: impl Fn(usize) -> bool) -> DMatrix<f64> {
        let mut k = self.k0.clone();
        for (i, m) in self.meshes.iter().enumerate().filter(|(i, _)| in_contact(*i)) {
            add_rank_one(&mut k, &m.v, m.excitation.mean_stiffness(&waveforms[i]));
        }
        k
    }
}
