//! The resolved gear train: the entries of a gear-train file as typed values in SI units, names
//! turned into ids, planetary sets expanded into their planets, meshes and stage, tables loaded
//! and angle expressions parsed. `Model::from_train` makes it and refuses what does not form a
//! train structurally; the physics assembles it (`physics::assembly`) and can no longer fail on
//! a name. Its numbers are the FMU's parameters (`parameters`): they are read and written here,
//! and every other quantity is derived from them by the physics.

mod ids;
pub mod parameters;
mod resolve;

pub use ids::*;

use crate::error::{Error, Result};
use crate::solver::Method;
use crate::train::expression::Expression;
use crate::train::table::MeshTable;
use crate::train::{Drive, FaceSide, Hand, LineOfAction, SetDriver, TableTe, Train};
use std::path::Path;
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Model name, also the FMU's model identifier.
    pub name: String,
    pub description: String,
    pub experiment: Experiment,
    pub solver: SolverSettings,
    pub design_angles: Entities<DesignAngleId, DesignAngle>,
    pub gears: Entities<GearId, Gear>,
    pub bodies: Entities<BodyId, Body>,
    pub bearings: Entities<BearingId, Bearing>,
    pub shafts: Entities<ShaftId, Shaft>,
    pub clutches: Entities<ClutchId, Clutch>,
    pub brakes: Entities<BrakeId, Brake>,
    pub meshes: Entities<MeshId, Mesh>,
    pub ports: Entities<PortId, Port>,
    pub beams: Entities<BeamId, Beam>,
    pub stages: Entities<StageId, Stage>,
    pub sets: Entities<SetId, PlanetarySet>,
}

/// The default experiment written into modelDescription.xml, s.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverSettings {
    /// Relative tolerance of the error-controlled integrator.
    pub tolerance: f64,
    pub method: Method,
}

/// An angle that installation and phase angles may name in expressions, rad.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignAngle {
    pub name: String,
    pub value: f64,
    pub description: String,
}

/// Where a gear's teeth are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GearForm {
    /// On the outside of the rim: a cylindrical gear.
    External,
    /// On the inside of the rim: a ring gear.
    Internal,
    /// On its face ([Jin et al. 2018]), facing up or down along global z.
    Face(FaceSide),
}

/// The planet a planetary set added: its set and its number (from 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PlanetOf {
    pub set: SetId,
    pub planet: usize,
}

/// Web width b_s and rim thickness s_R of a webbed blank, m (ISO 6336-1 factor C_R).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WebbedBlank {
    pub web_width: f64,
    pub rim_thickness: f64,
}

/// An involute gear (SI: m, rad, kg).
#[derive(Debug, Clone, PartialEq)]
pub struct Gear {
    pub name: String,
    pub teeth: u32,
    pub normal_module: f64,
    pub normal_pressure_angle: f64,
    /// Reference helix angle beta; 0 for spur gears.
    pub helix_angle: f64,
    pub hand: Option<Hand>,
    pub face_width: f64,
    pub profile_shift: f64,
    pub addendum_coefficient: f64,
    pub dedendum_coefficient: f64,
    pub form: GearForm,
    /// The axis of a face-gear pinion in the global xy-plane, rad; None: global z.
    pub axis: Option<f64>,
    /// A webbed blank; None: solid.
    pub webbed: Option<WebbedBlank>,
    pub body: BodyId,
    /// The centre of its face width along its body's axis, m, where its body tilts (None: the
    /// body is rigid in tilt and the position does not enter).
    pub axial_position: Option<f64>,
    pub bore_diameter: f64,
    /// Given in the file; None: derived from a steel blank.
    pub mass: Option<f64>,
    pub inertia: Option<f64>,
    pub planet_of: Option<PlanetOf>,
    /// The micro-geometry of its flanks where it takes part in a mesh with the flanks waveform;
    /// None otherwise.
    pub flanks: Option<FlankModifications>,
    /// Its tooth errors where it takes part in a flanks mesh; None otherwise.
    pub tooth_errors: Option<ToothErrors>,
}

/// The errors of a gear's teeth (ISO 1328-1), m and rad; teeth numbered as they come into mesh,
/// tooth 0 in mesh at the mesh's phase 0.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ToothErrors {
    /// Eccentricity of the pitch circle and the angle of its largest excursion along the line of
    /// action, from tooth 0.
    pub runout: f64,
    pub runout_phase: f64,
    /// Single pitch deviation f_pt of each tooth (empty: none).
    pub pitch_errors: Vec<f64>,
    /// Amplitude of a sinusoidal cumulative pitch deviation and the angle of its largest excursion.
    pub cumulative_pitch: f64,
    pub cumulative_pitch_phase: f64,
}

impl ToothErrors {
    pub fn is_none(&self) -> bool {
        *self == ToothErrors::default()
    }
}

/// The micro-geometry of a gear's flanks, m: the material removed from the involute helicoid
/// along the transverse line of action (the keys of `train::Gear`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FlankModifications {
    pub tip_relief: f64,
    pub tip_relief_length: f64,
    pub root_relief: f64,
    pub root_relief_length: f64,
    pub profile_crowning: f64,
    pub profile_slope: f64,
    pub lead_crowning: f64,
    pub helix_slope: f64,
    pub end_relief: f64,
    pub end_relief_length: f64,
}

/// A rigid body: its members share its translations; the first one names them.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub name: String,
    pub members: Vec<MemberId>,
    /// Whether it tilts about its two transverse axes: its supports restrain tilt (radial
    /// bearings at two axial positions, a bearing's k_tilt, a planet's pin_k_tilt), decided from
    /// the gear-train file so that the coordinates do not change with a parameter's value.
    pub tilts: bool,
}

/// Springs from a body to the housing; a direction without stiffness is rigid.
#[derive(Debug, Clone, PartialEq)]
pub struct Bearing {
    pub name: String,
    pub member: MemberId,
    /// kx, ky, kz, N/m.
    pub stiffness: [Option<f64>; 3],
    /// Its place along its body's axis, m, where the body tilts (None: it does not).
    pub axial_position: Option<f64>,
    /// Moment stiffness about both transverse axes, N m/rad, where the body tilts.
    pub k_tilt: Option<f64>,
    pub damping_ratio: f64,
    /// Losses: drag torque T_0 (N m), and mu_b |F| d_m / 2 with d_m the mean diameter (m).
    pub drag_torque: f64,
    pub friction_coefficient: f64,
    /// 0: none given.
    pub mean_diameter: f64,
}

/// A torsional spring between two coaxial members (compound gears).
#[derive(Debug, Clone, PartialEq)]
pub struct Shaft {
    pub name: String,
    pub members: [MemberId; 2],
    /// N m/rad.
    pub k: f64,
    pub damping_ratio: f64,
}

/// A torsional spring between two members while closed ([Su et al. 2019] eq. 12).
#[derive(Debug, Clone, PartialEq)]
pub struct Clutch {
    pub name: String,
    pub members: [MemberId; 2],
    pub closed: bool,
    pub k: f64,
    pub damping_ratio: f64,
}

/// A torsional spring from a member to the housing while closed.
#[derive(Debug, Clone, PartialEq)]
pub struct Brake {
    pub name: String,
    pub member: MemberId,
    pub closed: bool,
    pub k: f64,
    pub damping_ratio: f64,
}

/// An angle of the file: a number (rad) or an expression of the design angles (degrees).
#[derive(Debug, Clone, PartialEq)]
pub enum AngleValue {
    Given(f64),
    /// Set by the train's structure, not by a number of the file: a planet mesh's direction,
    /// which its planetary set places.
    Placed(f64),
    Expression {
        text: String,
        expression: Expression,
    },
}

/// How the mesh stiffness varies over the mesh cycle.
#[derive(Debug, Clone, PartialEq)]
pub enum Waveform {
    /// Harmonics about the mean, N/m ([Rashidi & Krantz 1992]: seven terms).
    Fourier { cos: Vec<f64>, sin: Vec<f64> },
    /// n and n + 1 pairs in contact from eps_alpha; the ratio of the two stiffnesses, or
    /// (n + 1) / n when None.
    Rectangular { double_pair_ratio: Option<f64> },
    /// Proportional to the total contact-line length in the plane of action.
    ContactLines,
    /// Stiffness and static TE tabulated over the mesh cycle (one block per torque).
    Table { table: Arc<MeshTable>, te: TableTe },
    /// The loaded contact of the flanks on `slices` slices of the face width, with the
    /// equivalent misalignment F_betax in the plane of action, m.
    Flanks { slices: u32, misalignment: f64 },
}

/// Static transmission error along the tooth normal, m: mean and harmonics.
#[derive(Debug, Clone, PartialEq)]
pub struct Harmonics {
    pub mean: f64,
    pub cos: Vec<f64>,
    pub sin: Vec<f64>,
}

/// A mesh between two gears; the first drives.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    pub name: String,
    pub gears: [GearId; 2],
    /// Direction of the centre line from the first gear to the second (for a planet's mesh in
    /// the frame of its carrier).
    pub installation_angle: AngleValue,
    /// Given; None: from the profile shifts without backlash, or set by the kind of mesh.
    pub center_distance: Option<f64>,
    /// Given mean normal-plane stiffness, N/m; None: ISO 6336-1.
    pub k_mean: Option<f64>,
    pub waveform: Waveform,
    pub ste: Harmonics,
    /// Path error te_amplitude sin(2 pi phi + te_phase) ([Double-input split n.d.]), m and rad.
    pub te_amplitude: f64,
    pub te_phase: f64,
    pub k_scale: f64,
    pub ripple_scale: f64,
    pub te_scale: f64,
    pub damping_ratio: f64,
    /// Mesh phase offset, rad of the mesh cycle.
    pub phase: AngleValue,
    pub line_of_action: LineOfAction,
    /// Clearance along the tooth normal, m.
    pub backlash: f64,
    /// Sliding friction of the teeth: a constant coefficient, or ISO/TR 14179-2's from the oil's
    /// dynamic viscosity (Pa s), the flanks' roughness Ra (m) and the lubricant factor X_L.
    pub friction_coefficient: f64,
    /// 0: none.
    pub oil_viscosity: f64,
    pub roughness: f64,
    pub lubricant_factor: f64,
    pub planet_of: Option<PlanetOf>,
}

/// A shaft spring from a member to a port node the master drives.
#[derive(Debug, Clone, PartialEq)]
pub struct Port {
    pub name: String,
    pub member: MemberId,
    pub drive: Drive,
    /// Start speed, rad/s (the input of a speed-driven port).
    pub speed: f64,
    /// Start torque of a torque-driven port, N m.
    pub torque: f64,
    /// Inertia of a torque-driven port's node, kg m^2.
    pub inertia: Option<f64>,
    pub shaft_k: f64,
    pub shaft_damping_ratio: f64,
}

impl Port {
    /// The start value of the port's input, SI: speed in rad/s or torque in N m.
    pub fn start_input(&self) -> f64 {
        match self.drive {
            Drive::Speed => self.speed,
            Drive::Torque => self.torque,
        }
    }
}

/// A pivoting balance beam coupling the axial motions of two bodies ([Rashidi & Krantz 1992] eq. 9).
#[derive(Debug, Clone, PartialEq)]
pub struct Beam {
    pub name: String,
    pub gears: [GearId; 2],
    pub arm: f64,
    pub k_a: f64,
    pub k_b: f64,
    pub k_pivot: f64,
    pub mass: f64,
    pub inertia: f64,
    pub damping_ratio: f64,
}

/// Meshes that share one load ([Double-input split n.d.]'s load sharing); a planetary set adds one over its
/// sun meshes.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    pub name: String,
    pub meshes: Vec<MeshId>,
}

/// A simple planetary set ([Su et al. 2019]): planets equally spaced on the pins of a carrier.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanetarySet {
    pub name: String,
    pub sun: GearId,
    pub ring: GearId,
    pub carrier: String,
    /// The body of the carrier (its own, unless a gear names it as its body).
    pub carrier_body: BodyId,
    pub planets: Vec<GearId>,
    /// The meshes of each planet with the sun and with the ring, planet by planet.
    pub sun_meshes: Vec<MeshId>,
    pub ring_meshes: Vec<MeshId>,
    pub driver: SetDriver,
    pub carrier_mass: f64,
    pub carrier_inertia: f64,
    /// Radial and tangential stiffness of each pin, N/m, and the axial one.
    pub pin_k: f64,
    pub pin_kz: Option<f64>,
    /// Moment stiffness of each pin about the planet's transverse axes, N m/rad: the planets tilt.
    pub pin_k_tilt: Option<f64>,
    pub pin_damping_ratio: f64,
}

/// What a member is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Member {
    Gear(GearId),
    Carrier(SetId),
}

/// A syntax error at a whole-number key (a negative or fractional tooth count, say) names the
/// key's own bound, where the file's reader knows only that it takes whole numbers.
fn with_integer_bound(error: Error) -> Error {
    const ANY_WHOLE: &str = "expected a whole number, 0 or more";
    let Error::Syntax { file, message } = error else { return error };
    // The key on the source line the message shows ("10 | teeth = -21").
    let key = message.lines().filter_map(|l| l.split_once('|')).filter_map(|(_, code)| code.split_once('=')).map(|(k, _)| k.trim()).next_back();
    let info = key.and_then(|k| {
        let mut infos =
            parameters::GEAR.iter().map(|f| f.info()).chain(parameters::MESH.iter().map(|f| f.info())).chain(parameters::SET.iter().map(|f| f.info()));
        infos.find(|i| i.integer && i.file_key == k)
    });
    let message = match info {
        Some(i) if message.contains(ANY_WHOLE) => {
            let crate::units::Bound(lo, hi) = i.bound();
            message.replace(ANY_WHOLE, &format!("expected a whole number from {lo} to {hi} ({}: {})", i.file_key, i.description))
        }
        _ => message,
    };
    Error::Syntax { file, message }
}

impl Model {
    /// Reads a gear-train file and the tables it names (beside it) and resolves it; errors
    /// name the file.
    pub fn from_file(path: &Path) -> Result<Model> {
        let train = Train::read(path).map_err(with_integer_bound)?;
        Model::from_train(&train, &path.display().to_string(), path.parent())
    }

    /// Resolves gear-train TOML without tables; `origin` names the source in errors.
    pub fn from_toml(text: &str, origin: &str) -> Result<Model> {
        Model::from_train(&Train::parse(text, origin).map_err(with_integer_bound)?, origin, None)
    }

    /// Resolves a parsed file: tables are read from `folder` (None: a train without tables).
    pub fn from_train(train: &Train, origin: &str, folder: Option<&Path>) -> Result<Model> {
        resolve::resolve(train, folder).map_err(|e| e.in_file(origin))
    }

    /// A built-in preset.
    pub fn preset(name: &str) -> Option<Model> {
        let text = crate::train::preset_text(name)?;
        Some(Model::from_toml(text, &format!("preset {name}")).expect("built-in presets resolve"))
    }

    /// The port whose speed the train's reference rotation follows: the first speed-driven port,
    /// or the first port of a train that only torques drive (its start speed is that port's).
    pub fn reference_port(&self) -> PortId {
        self.ports.position(|p| p.drive == Drive::Speed).unwrap_or(PortId(0))
    }

    /// Members are what turns: the gears, then the carriers of the planetary sets.
    pub fn member_count(&self) -> usize {
        self.gears.len() + self.sets.len()
    }

    pub fn members(&self) -> impl Iterator<Item = MemberId> {
        (0..self.member_count()).map(MemberId)
    }

    pub fn member(&self, m: MemberId) -> Member {
        match m.0.checked_sub(self.gears.len()) {
            Some(s) => Member::Carrier(SetId(s)),
            None => Member::Gear(GearId(m.0)),
        }
    }

    pub fn carrier_member(&self, set: SetId) -> MemberId {
        MemberId(self.gears.len() + set.0)
    }

    pub fn member_name(&self, m: MemberId) -> &str {
        match self.member(m) {
            Member::Gear(g) => &self.gears[g].name,
            Member::Carrier(s) => &self.sets[s].carrier,
        }
    }

    /// The member named so: a gear or a carrier.
    pub fn member_named(&self, name: &str) -> Option<MemberId> {
        let gear = self.gears.position(|g| g.name == name).map(MemberId::from);
        gear.or_else(|| self.sets.position(|s| s.carrier == name).map(|s| self.carrier_member(s)))
    }

    /// The body that carries a member.
    /// How many distinct axial positions a body's bearings with stiffness along `axis` (0 x,
    /// 1 y) stand at: two or more hold its tilt about the other transverse axis.
    pub fn radial_places(&self, body: BodyId, axis: usize) -> usize {
        let mut places: Vec<f64> =
            (self.bearings.values()).filter(|b| self.body_of(b.member) == body && b.stiffness[axis].is_some()).filter_map(|b| b.axial_position).collect();
        places.sort_by(f64::total_cmp);
        places.dedup();
        places.len()
    }

    pub fn body_of(&self, m: MemberId) -> BodyId {
        match self.member(m) {
            Member::Gear(g) => self.gears[g].body,
            Member::Carrier(s) => self.sets[s].carrier_body,
        }
    }

    /// The in-plane axis of a member (a face-gear pinion's), rad; None: global z.
    pub fn member_axis(&self, m: MemberId) -> Option<f64> {
        match self.member(m) {
            Member::Gear(g) => self.gears[g].axis,
            Member::Carrier(_) => None,
        }
    }

    /// The design angles in degrees, as expressions take them.
    fn design_angles_deg(&self) -> Vec<f64> {
        self.design_angles.values().map(|a| a.value.to_degrees()).collect()
    }

    /// An angle of the file, rad; None for an expression whose value is not finite at the
    /// design angles' values (a division by zero).
    pub fn angle(&self, angle: &AngleValue) -> Option<f64> {
        match angle {
            AngleValue::Given(value) | AngleValue::Placed(value) => Some(*value),
            AngleValue::Expression { expression, .. } => Some(expression.evaluate(&self.design_angles_deg()).to_radians()).filter(|a| a.is_finite()),
        }
    }

    /// An angle of an entry, or its refusal naming the key and the expression.
    pub fn angle_of(&self, entry: &str, key: &str, angle: &AngleValue) -> Result<f64> {
        self.angle(angle).ok_or_else(|| {
            let text = match angle {
                AngleValue::Expression { text, .. } => text.as_str(),
                AngleValue::Given(_) | AngleValue::Placed(_) => "",
            };
            Error::invalid(entry, format!("{key} = \"{text}\" is not finite at the design angles' values"))
        })
    }
}
