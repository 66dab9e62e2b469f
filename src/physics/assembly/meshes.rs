//! Meshes as rank-one elements along the tooth normal ([Rashidi & Krantz 1992] eq. 4-6, [Double-input split n.d.] eq. 5): the
//! mesh deflection delta = v^T u - e(phi), with the mesh phase phi following the bodies' angles;
//! a planetary set's meshes in the frame of its carrier, where its planets stand still.

use super::Builder;
use crate::error::{Error, Result};
use crate::model::{GearId, MeshId, Waveform};
use crate::physics::excitation::{MeshExcitation, MisalignmentGrid};
use crate::physics::flank_contact;
use crate::physics::friction::{ContactLines, ContactPattern, FrictionLaw, MeshFriction};
use crate::physics::geometry::MeshGeometry;
use crate::physics::mesh::{MeshKind, NormalFrame};
use crate::physics::plausibility;
use crate::physics::plausibility::ToothFriction;
use crate::train::{Hand, LineOfAction};
use std::f64::consts::PI;

/// A mesh as a rank-one element: delta = v^T u - e(phi) along the tooth normal.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshElement {
    pub gears: [GearId; 2],
    pub kind: MeshKind,
    pub geometry: MeshGeometry,
    pub excitation: MeshExcitation,
    /// Nonzero entries of v (coordinate index, coefficient).
    pub v: Vec<(usize, f64)>,
    /// Unit normal (x, y, z of the mesh's frame) of the force the first gear exerts on the second.
    pub normal: [f64; 3],
    /// The pitch point from each gear's centre (x, y of the mesh's frame), m; None for a face-gear
    /// mesh.
    pub pitch_point: Option<[[f64; 2]; 2]>,
    /// The turning rate of the mesh's frame per unit reference speed: a planet mesh's carrier's
    /// (its frame's angle is frame_rate Theta), 0 for a mesh in the housing frame.
    pub frame_rate: f64,
    /// Viscous mesh damping c = 2 zeta sqrt(k_mean m_eq), m_eq the mass of the mesh coordinate, N s/m.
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
    /// A flanks mesh whose gears tilt: the misalignment their relative tilt adds to F_betax,
    /// sum_j w_j u_j (m), which moves the load across the face width (`MisalignmentGrid`).
    pub misalignment_terms: Vec<(usize, f64)>,
    /// The sliding friction of its teeth, where the file gives it.
    pub friction: Option<MeshFriction>,
    /// The phases (fractions of the cycle) where its right-hand side jumps: its stiffness's
    /// (a rectangular wave) and its friction's (a spur pair's), sorted.
    pub jump_phases: Vec<f64>,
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

    /// The misalignment the gears' tilts add to F_betax now, m (0 without tilt).
    pub fn tilt_misalignment(&self, u: &[f64]) -> f64 {
        self.misalignment_terms.iter().map(|&(i, w)| w * u[i]).sum()
    }

    /// The phases (fractions of the cycle) where its right-hand side jumps (`simulation::jumps`).
    pub fn jumps(&self) -> &[f64] {
        &self.jump_phases
    }

    /// Torque on the driving gear per unit normal tooth force: r_b,a cos(beta_b).
    pub fn driving_torque_per_force(&self) -> f64 {
        self.geometry.base_radius[0] * self.geometry.base_helix_angle.cos()
    }
}

/// A mesh's kind, geometry and mean stiffness (given, or ISO 6336-1), checked.
pub(super) struct MeshBasis {
    pub kind: MeshKind,
    pub geometry: MeshGeometry,
    pub k_mean: f64,
}

impl Builder<'_> {
    /// The kind, geometry and mean stiffness of every mesh, with the checks of its kind.
    pub(super) fn mesh_bases(model: &crate::model::Model) -> Result<Vec<MeshBasis>> {
        model
            .meshes
            .values()
            .map(|m| {
                let entry = || format!("mesh '{}'", m.name);
                let kind = MeshKind::of(model, m).map_err(|e| Error::invalid(entry(), e))?;
                let physics = kind.physics();
                physics.check(model, m).map_err(|e| Error::invalid(entry(), e))?;
                let [a, b] = m.gears.map(|g| &model.gears[g]);
                let geometry = physics.geometry(a, b, m.center_distance).map_err(|e| Error::invalid(entry(), e))?;
                let eps_alpha = geometry.transverse_contact_ratio;
                if matches!(m.waveform, Waveform::Rectangular { .. }) && eps_alpha < 1.0 {
                    return Err(Error::invalid(
                        entry(),
                        format!(
                            "waveform = \"rectangular\" alternates between n and n + 1 tooth pairs in contact, n the whole part of the transverse contact ratio, which must be 1 or more: eps_alpha = {eps_alpha:.4} (a helical pair that meshes through its overlap, eps_alpha + eps_beta = {:.4}, takes waveform = \"contact_lines\")",
                            eps_alpha + geometry.overlap_ratio
                        ),
                    ));
                }
                let k_mean = m.k_mean.or_else(|| physics.iso_stiffness(a, b, &geometry)).expect("a kind without ISO stiffness requires k_mean");
                Ok(MeshBasis { kind, geometry, k_mean })
            })
            .collect()
    }

    /// Velocities relative to the frame of a mesh (the housing, or its carrier): the sense of
    /// each gear there.
    fn relative_sense(&self, mesh: MeshId, gear: GearId) -> f64 {
        let frame = self.model.meshes[mesh].planet_of.map_or(0.0, |p| self.kinematics.rate(self.model.carrier_member(p.set)));
        if self.kinematics.rate(gear.into()) - frame < 0.0 {
            -1.0
        } else {
            1.0
        }
    }

    /// The mesh elements; the warnings of their plausibility checks.
    pub(super) fn meshes(&mut self, bases: Vec<MeshBasis>) -> Result<Vec<String>> {
        let mut warnings = Vec::new();
        for (basis, (id, m)) in bases.into_iter().zip(self.model.meshes.iter()) {
            let [a, b] = m.gears;
            let physics = basis.kind.physics();
            let geom = &basis.geometry;
            let sense_a = self.relative_sense(id, a);
            let psi = self.model.angle_of(&format!("mesh '{}'", m.name), "installation_angle_deg", &m.installation_angle)?;
            let frame = NormalFrame {
                installation_angle: psi,
                sense: sense_a,
                pressure_angle: match m.line_of_action {
                    LineOfAction::PressureAngle => geom.working_pressure_angle,
                    LineOfAction::Tangential => 0.0,
                },
                base_helix_angle: geom.base_helix_angle,
                hand: match self.model.gears[a].hand {
                    Some(Hand::Right) => 1.0,
                    Some(Hand::Left) => -1.0,
                    None => 0.0,
                },
            };
            let normal = physics.tooth_normal(&frame);
            let mut v = self.mesh_vector(m.gears, geom, sense_a, -physics.relative_sense(self.model, m), normal);
            let pitch_point = physics.pitch_point(&frame, geom);
            v.extend(self.tilt_terms(m.gears, pitch_point, normal));
            let (phase_terms, cycles_per_theta, spacing) = self.mesh_phase(id);
            // The mass of the mesh coordinate delta on rigid supports, 1 / m = v_a^2 / I_a + v_b^2 / I_b
            // with v the rotation entries of the mesh vector: I_a I_b / (I_a r_b^2 + I_b r_a^2) over
            // cos^2(beta_b) for a cylindrical pair, so that damping_ratio is its mode's damping ratio.
            let m_eq = 1.0 / (v[0].1.powi(2) / self.member_inertia[a.0] + v[1].1.powi(2) / self.member_inertia[b.0]);
            let mut misalignment_terms = Vec::new();
            let mut misalignment_grid = None;
            let flanks = match m.waveform {
                Waveform::Flanks { slices, misalignment } => {
                    let settings = flank_contact::MeshSettings { slices, misalignment, lean: flank_contact::lean(frame.hand, sense_a) };
                    let gears = m.gears.map(|g| &self.model.gears[g]);
                    let (solver, tables) = flank_contact::ContactSolver::new(gears, &basis.kind, geom, basis.k_mean, settings)
                        .map_err(|e| Error::invalid(format!("mesh '{}'", m.name), e))?;
                    misalignment_terms = self.misalignment_terms(m.gears, normal, tables.width);
                    if !misalignment_terms.is_empty() {
                        misalignment_grid = Some(MisalignmentGrid::new(solver, 0.0));
                    }
                    Some(tables)
                }
                _ => None,
            };
            let excitation = MeshExcitation::new(m, geom, basis.k_mean, flanks, misalignment_grid);
            // A flanks mesh's stiffness follows its load; what the file sets is k_mean.
            let file_stiffness = match m.waveform {
                Waveform::Flanks { .. } => basis.k_mean,
                _ => excitation.mean_stiffness(excitation.waveforms()) / m.k_scale,
            };
            let [ga, gb] = m.gears.map(|g| &self.model.gears[g]);
            warnings.extend(plausibility::check_mesh(self.model, m, file_stiffness, physics.iso_stiffness(ga, gb, geom))?);
            let friction = self.mesh_friction(m, &basis, &frame, pitch_point, normal)?;
            let mut jump_phases: Vec<f64> = excitation.jumps().iter().copied().chain(friction.iter().flat_map(MeshFriction::jumps)).collect();
            if friction.is_some() {
                jump_phases.extend(excitation.contact_friction_jumps());
            }
            jump_phases.sort_by(f64::total_cmp);
            jump_phases.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
            let phase = self.model.angle_of(&format!("mesh '{}'", m.name), "phase_deg", &m.phase)?;
            self.meshes.push(MeshElement {
                gears: m.gears,
                kind: basis.kind,
                damping: super::element_damping(m.damping_ratio, excitation.mean_stiffness(excitation.waveforms()), m_eq),
                excitation,
                v,
                normal,
                pitch_point,
                frame_rate: m.planet_of.map_or(0.0, |p| self.kinematics.rate(self.model.carrier_member(p.set))),
                phase_terms,
                cycles_per_theta,
                phase: phase / (2.0 * PI) + spacing,
                geometry: basis.geometry,
                backlash: m.backlash,
                misalignment_terms,
                friction,
                jump_phases,
            });
        }
        Ok(warnings)
    }

    /// The sliding friction of a mesh whose file gives it (`friction`): v_s = (g_0 + s g_s + z g_z)
    /// . q' with t = e_z x l, l the transverse line of action (the normal's transverse part):
    /// t on the first gear's translations and -t on the second's; on a gear's rotation its
    /// physical sense times (C - O) . l = P . l + s (P the pitch point from its centre; - for
    /// the second gear); on a tilting gear's tilts (theta x r) . t with r = (C, r_z + z) from its
    /// body's centre of mass: (-r_z t_y, r_z t_x) and per unit z (-t_y, t_x).
    fn mesh_friction(
        &self,
        m: &crate::model::Mesh,
        basis: &MeshBasis,
        frame: &NormalFrame,
        pitch_point: Option<[[f64; 2]; 2]>,
        normal: [f64; 3],
    ) -> Result<Option<MeshFriction>> {
        let entry = || format!("mesh '{}'", m.name);
        let law = plausibility::check_tooth_friction(m).map_err(|e| Error::invalid(entry(), e))?;
        let Some(law) = law else { return Ok(None) };
        let Some(pitch_point) = pitch_point else {
            return Err(Error::invalid(entry(), "the sliding of a face-gear mesh is not modelled: give it no friction_coefficient or oil_viscosity"));
        };
        let geom = &basis.geometry;
        let transverse = normal[0].hypot(normal[1]);
        let l = [normal[0] / transverse, normal[1] / transverse];
        let t = [-l[1], l[0]];
        let dofs = &self.coordinates.member_dofs;
        let (mut base, mut along_path, mut across_face) = (Vec::new(), Vec::new(), Vec::new());
        for (side, (g, sign)) in m.gears.into_iter().zip([1.0, -1.0]).enumerate() {
            let d = &dofs[g.0];
            let sense = sign * self.kinematics.sense[g.0];
            base.push((d.rotation, sense * (pitch_point[side][0] * l[0] + pitch_point[side][1] * l[1])));
            along_path.push((d.rotation, sense));
            for axis in 0..2 {
                if let (Some(i), true) = (d.translation[axis], t[axis] != 0.0) {
                    base.push((i, sign * t[axis]));
                }
            }
            if let Some([tilt_x, tilt_y]) = d.tilt {
                let gear = &self.model.gears[g];
                let rz = gear.axial_position.expect("a tilting body's gear has its axial position") - self.body_reference[gear.body.0];
                base.extend([(tilt_x, -sign * rz * t[1]), (tilt_y, sign * rz * t[0])]);
                across_face.extend([(tilt_x, -sign * t[1]), (tilt_y, sign * t[0])]);
            }
        }
        base.retain(|&(_, c)| c != 0.0);
        let rigid = |terms: &[(usize, f64)]| terms.iter().map(|&(i, c)| c * self.rigid[i]).sum::<f64>();
        let (base_rate, sliding_rate) = (rigid(&base), rigid(&along_path));
        let [a, b] = m.gears.map(|g| &self.model.gears[g]);
        let width = a.face_width.min(b.face_width);
        let pattern = match m.waveform {
            Waveform::Flanks { .. } => ContactPattern::Flanks,
            _ if geom.overlap_ratio == 0.0 => ContactPattern::Pairs { eps_alpha: geom.transverse_contact_ratio },
            _ => ContactPattern::Lines(ContactLines {
                eps_alpha: geom.transverse_contact_ratio,
                eps_beta: geom.overlap_ratio,
                width,
                lean: flank_contact::lean(frame.hand, frame.sense),
            }),
        };
        let frame_rate = m.planet_of.map_or(0.0, |p| self.kinematics.rate(self.model.carrier_member(p.set)));
        let working_radius = geom.base_radius[0] / geom.working_pressure_angle.cos();
        let law = match law {
            ToothFriction::Constant(mu) => FrictionLaw::Constant(mu),
            ToothFriction::Iso { viscosity, roughness } => {
                // rho_red,C = rho_1 rho_2 / (rho_1 + rho_2), rho_i = r_w,i sin(alpha_wt) / cos(beta_b) in
                // the normal section, an internal gear's negative.
                let curvature = |g: &crate::model::Gear, r_b: f64| {
                    let rho = r_b * geom.working_pressure_angle.tan() / geom.base_helix_angle.cos();
                    if g.form == crate::model::GearForm::Internal {
                        -rho
                    } else {
                        rho
                    }
                };
                let (r1, r2) = (curvature(a, geom.base_radius[0]), curvature(b, geom.base_radius[1]));
                FrictionLaw::iso_tr_14179(width, r1 * r2 / (r1 + r2), viscosity, roughness, m.lubricant_factor)
            }
        };
        Ok(Some(MeshFriction {
            law,
            pitch_point: geom.approach_path / geom.transverse_base_pitch,
            base_pitch: geom.transverse_base_pitch,
            base,
            along_path,
            across_face,
            sliding_rate,
            base_rate,
            pitch_line_speed: (self.kinematics.rate(m.gears[0].into()) - frame_rate).abs() * working_radius,
            sin_working_pressure_angle: geom.working_pressure_angle.sin(),
            cos_base_helix: geom.base_helix_angle.cos(),
            pattern,
            across: t,
        }))
    }

    /// v of delta = cos(beta_b) s_a (r_b,a phi_a + f r_b,b phi_b) + n . (x_a - x_b) in physical
    /// angles phi = sense * theta: s_a the driving gear's sense in the mesh frame, f the flank
    /// sign of the kind (+1 external, -1 internal, -s face).
    fn mesh_vector(&self, [a, b]: [GearId; 2], geom: &MeshGeometry, sense_a: f64, flank_sign: f64, normal: [f64; 3]) -> Vec<(usize, f64)> {
        let dofs = &self.coordinates.member_dofs;
        let cb = geom.base_helix_angle.cos();
        let mut v = vec![
            (dofs[a.0].rotation, cb * sense_a * geom.base_radius[0] * self.kinematics.sense[a.0]),
            (dofs[b.0].rotation, cb * sense_a * flank_sign * geom.base_radius[1] * self.kinematics.sense[b.0]),
        ];
        for axis in 0..3 {
            if normal[axis] != 0.0 {
                if let Some(i) = dofs[a.0].translation[axis] {
                    v.push((i, normal[axis]));
                }
                if let Some(i) = dofs[b.0].translation[axis] {
                    v.push((i, -normal[axis]));
                }
            }
        }
        v
    }

    /// The tilt entries of v: the approach at the pitch point P of a gear whose body tilts gains
    /// n . (theta x r) = theta . (r x n), r = P - C from the body's centre of mass C (the pitch
    /// point in the transverse plane, the gear's axial position less the body's along z); + for
    /// the first gear, - for the second, as their translations.
    fn tilt_terms(&self, gears: [GearId; 2], pitch_point: Option<[[f64; 2]; 2]>, n: [f64; 3]) -> Vec<(usize, f64)> {
        let mut terms = Vec::new();
        for (side, (g, sign)) in gears.into_iter().zip([1.0, -1.0]).enumerate() {
            let Some([tilt_x, tilt_y]) = self.coordinates.member_dofs[g.0].tilt else { continue };
            let [rx, ry] = pitch_point.expect("a face-gear mesh's gears do not tilt (`resolve`)")[side];
            let gear = &self.model.gears[g];
            let rz = gear.axial_position.expect("a tilting body's gear has its axial position") - self.body_reference[gear.body.0];
            terms.push((tilt_x, sign * (ry * n[2] - rz * n[1])));
            terms.push((tilt_y, sign * (rz * n[0] - rx * n[2])));
        }
        // A spur mesh at a gear's centre of mass has no lever on its tilt.
        terms.retain(|&(_, c)| c != 0.0);
        terms
    }

    /// The misalignment a flanks mesh's tilts add: at z along the face width the tilts theta_a,
    /// theta_b add the approach z (theta_a - theta_b) . (e_z x n); along the transverse line of
    /// action e_t (n's transverse part over cos beta_b, the measure of F_betax, whose gap grows
    /// by it from -b/2 to +b/2) that is a misalignment -b (theta_a - theta_b) . (e_z x e_t).
    /// Empty when neither gear tilts.
    fn misalignment_terms(&self, gears: [GearId; 2], n: [f64; 3], width: f64) -> Vec<(usize, f64)> {
        let transverse = n[0].hypot(n[1]);
        let e_t = [n[0] / transverse, n[1] / transverse];
        let mut terms = Vec::new();
        for (g, sign) in gears.into_iter().zip([1.0, -1.0]) {
            if let Some([tilt_x, tilt_y]) = self.coordinates.member_dofs[g.0].tilt {
                // e_z x e_t = (-e_t,y, e_t,x, 0).
                terms.push((tilt_x, sign * width * e_t[1]));
                terms.push((tilt_y, -sign * width * e_t[0]));
            }
        }
        terms
    }

    /// The phase follows the driving gear, or in a planetary set the sun or ring turning against
    /// the carrier: phi = z s (phi_g - phi_c) / (2 pi) + phase. The planets' meshes are shifted by
    /// their spacing, -s z psi_n / (2 pi) cycles (equal spacing puts the n-th planet psi_n
    /// further round). Returns the phase terms, the cycles per reference radian and the shift.
    fn mesh_phase(&self, id: MeshId) -> (Vec<(usize, f64)>, f64, f64) {
        let m = &self.model.meshes[id];
        let [a, b] = m.gears;
        let (phase_gear, spacing) = match m.planet_of {
            Some(p) => {
                let central = if self.model.gears[a].planet_of.is_some() { b } else { a };
                let s = self.relative_sense(id, central);
                (central, -s * f64::from(self.model.gears[central].teeth) * p.planet as f64 / self.model.sets[p.set].planets.len() as f64)
            }
            None => (a, 0.0),
        };
        let cycles = f64::from(self.model.gears[phase_gear].teeth) / (2.0 * PI) * self.relative_sense(id, phase_gear);
        let mut phase_terms = vec![(self.coordinates.member_dofs[phase_gear.0].rotation, cycles * self.kinematics.sense[phase_gear.0])];
        let frame = match m.planet_of {
            Some(p) => {
                let carrier = self.model.carrier_member(p.set);
                phase_terms.push((self.coordinates.member_dofs[carrier.0].rotation, -cycles * self.kinematics.sense[carrier.0]));
                self.kinematics.rate(carrier)
            }
            None => 0.0,
        };
        (phase_terms, cycles * (self.kinematics.rate(phase_gear.into()) - frame), spacing)
    }
}
