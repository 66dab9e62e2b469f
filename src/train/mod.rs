//! The gear-train file: what a user writes in TOML, read with serde. These types are the file's
//! schema only: `model::resolve` turns a `Train` into the validated, typed model (planets
//! expanded, tables loaded, names turned into ids, SI units).
//!
//! Units are SI, except where a key names its unit: `_deg` (degrees) and `_rpm`
//! (revolutions per minute).

pub mod expression;
mod presets;
pub mod table;

pub use expression::{Angle, DesignParameter};
pub use presets::{preset, preset_text, PRESET_NAMES};

use crate::error::Error;
use serde::Deserialize;
use std::path::Path;

/// A whole gear train: gears (rigid bodies), their bearings, torsional shafts between gears,
/// meshes and the ports that connect the train to the outside world.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Train {
    /// Model name, also the FMU's model identifier.
    pub name: String,
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub experiment: Experiment,
    #[serde(default)]
    pub solver: SolverSettings,
    /// Design angles that installation and phase angles may name in expressions.
    #[serde(rename = "parameter", default)]
    pub parameters: Vec<DesignParameter>,
    #[serde(rename = "gear")]
    pub gears: Vec<Gear>,
    #[serde(rename = "bearing", default)]
    pub bearings: Vec<Bearing>,
    #[serde(rename = "shaft", default)]
    pub shafts: Vec<Shaft>,
    #[serde(rename = "mesh", default)]
    pub meshes: Vec<Mesh>,
    #[serde(rename = "port")]
    pub ports: Vec<Port>,
    /// Balance beams coupling the axial motions of two bodies ([Rashidi & Krantz 1992] eq. 9).
    #[serde(rename = "beam", default)]
    pub beams: Vec<Beam>,
    /// Stages: meshes that share one load, for the load sharing coefficient ([Double-input split n.d.]).
    #[serde(rename = "stage", default)]
    pub stages: Vec<Stage>,
    /// Planetary gear sets ([Su et al. 2019]); each adds its planets, their meshes and its carrier.
    #[serde(rename = "planetary", default)]
    pub planetary_sets: Vec<PlanetarySet>,
    /// Clutches: torsional connections that lock two members together when closed ([Su et al. 2019]).
    #[serde(rename = "clutch", default)]
    pub clutches: Vec<Clutch>,
    /// Brakes: torsional connections that hold a member to the housing when closed ([Su et al. 2019]).
    #[serde(rename = "brake", default)]
    pub brakes: Vec<Brake>,
}

/// Which central member drives the planets in the frame of the carrier: it selects the loaded
/// flanks of both meshes of every planet.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "lowercase")]
pub enum SetDriver {
    /// The sun drives the planets, the planets drive the ring.
    #[default]
    Sun,
    /// The ring drives the planets, the planets drive the sun.
    Ring,
}

/// A simple planetary set ([Su et al. 2019]): a sun and a ring gear of the train, `planets` equally
/// spaced planets on the pins of a carrier. Reading the file adds the planets as gears
/// `<name>.planet[n]`, their meshes as `<name>.sun_planet[n]` and `<name>.ring_planet[n]`, and a
/// stage `<name>.planets` over the sun meshes; the carrier is a member named `carrier` that
/// shafts, clutches, brakes, bearings and ports may name like a gear.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PlanetarySet {
    pub name: String,
    pub sun: String,
    pub ring: String,
    /// Name of the carrier member.
    pub carrier: String,
    pub planets: u32,
    /// The planet gear: the keys of a `[[gear]]` without name, body or bearings.
    pub planet: Gear,
    /// The settings of every sun-planet and every ring-planet mesh: the keys of a `[[mesh]]`
    /// without name, gears, installation angle or centre distance (the set places the planets).
    /// `phase_deg` shifts all meshes of the kind; the planets' own phases follow their spacing.
    pub sun_mesh: Mesh,
    pub ring_mesh: Mesh,
    #[serde(default)]
    pub driver: SetDriver,
    /// Mass (kg) and polar moment of inertia (kg m^2) of the carrier.
    pub carrier_mass: f64,
    pub carrier_inertia: f64,
    /// Radial and tangential stiffness of each planet pin, N/m, and its axial one (a helical
    /// set needs it).
    pub pin_k: f64,
    #[serde(default)]
    pub pin_kz: Option<f64>,
    /// Moment stiffness of each pin about the planet's two transverse axes, N m/rad: the planets
    /// tilt on their pins when it is given, and are rigid in tilt otherwise.
    #[serde(default)]
    pub pin_k_tilt: Option<f64>,
    #[serde(default = "default_damping_ratio")]
    pub pin_damping_ratio: f64,
}

/// A clutch between two members (gears or carriers): a torsional spring k while closed,
/// nothing while open ([Su et al. 2019] eq. 12 treats a closed clutch pack torsionally only).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Clutch {
    pub name: String,
    pub members: [String; 2],
    #[serde(default = "yes")]
    pub closed: bool,
    /// Torsional stiffness of the closed clutch, N m/rad.
    pub k: f64,
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
}

/// A brake: a torsional spring k from a member to the housing while closed.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Brake {
    pub name: String,
    pub member: String,
    #[serde(default = "yes")]
    pub closed: bool,
    pub k: f64,
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
}

fn yes() -> bool {
    true
}

/// A pivoting balance beam ([Rashidi & Krantz 1992] eq. 9): springs k_a, k_b from the axial motion of two
/// bodies to the beam ends at +-arm, the beam held axially by k_pivot:
/// V = k_a/2 (z_a - arm phi - z) ^2 + k_b/2 (z_b + arm phi - z)^2 + k_pivot/2 z^2.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Beam {
    pub name: String,
    /// A gear on each of the two bodies.
    pub gears: [String; 2],
    pub arm: f64,
    pub k_a: f64,
    pub k_b: f64,
    pub k_pivot: f64,
    /// Mass and tilt inertia of the beam ([Rashidi & Krantz 1992] neglects them; an explicit integrator
    /// needs small positive ones).
    pub mass: f64,
    pub inertia: f64,
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
}

/// Meshes that share one load (a split or confluence stage).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Stage {
    pub name: String,
    pub meshes: Vec<String>,
}

/// The default experiment written into modelDescription.xml.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    #[serde(default)]
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment { start_time: 0.0, stop_time: 0.1, step_size: 1e-4 }
    }
}

/// Integrator settings.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SolverSettings {
    /// Relative tolerance of the error-controlled integrator.
    #[serde(default = "default_tolerance")]
    pub tolerance: f64,
    /// "dormand_prince" (default), "tr_bdf2" or "imex".
    #[serde(default)]
    pub method: crate::solver::Method,
}

/// The fastest tolerance that keeps every preset's DTE within 0.1 % of its peak-to-peak of a
/// converged run (measured by `cargo xtask bench`: at most 0.02 %).
fn default_tolerance() -> f64 {
    1e-5
}

impl Default for SolverSettings {
    fn default() -> Self {
        SolverSettings { tolerance: default_tolerance(), method: crate::solver::Method::default() }
    }
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Hand {
    Right,
    Left,
}

/// A cylindrical involute gear, carried by its own rigid body (rotation, and the translations
/// its bearings allow).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Gear {
    #[serde(default)]
    pub name: String,
    pub teeth: u32,
    /// Normal module m_n, m.
    pub normal_module: f64,
    #[serde(default = "default_pressure_angle")]
    pub normal_pressure_angle_deg: f64,
    /// Reference helix angle beta; 0 for spur gears.
    #[serde(default)]
    pub helix_angle_deg: f64,
    /// Hand of the helix; required when the helix angle is not zero.
    #[serde(default)]
    pub hand: Option<Hand>,
    pub face_width: f64,
    /// Profile shift coefficient x.
    #[serde(default)]
    pub profile_shift: f64,
    /// Addendum coefficient h_a* (tip radius r + m_n (h_a* + x); r - m_n (h_a* - x) internal).
    #[serde(default = "one")]
    pub addendum_coefficient: f64,
    /// Dedendum of the basic rack h_fP / m_n (ISO 6336-1 factor C_B).
    #[serde(default = "default_dedendum")]
    pub dedendum_coefficient: f64,
    /// An internal (ring) gear: teeth on the inside of the rim.
    #[serde(default)]
    pub internal: bool,
    /// Web width b_s and rim thickness s_R of a webbed blank, m (ISO 6336-1 factor C_R); a
    /// solid blank when omitted.
    #[serde(default)]
    pub web_width: Option<f64>,
    #[serde(default)]
    pub rim_thickness: Option<f64>,
    /// Name of the shaft body that carries the gear: gears on one body share its translations
    /// (a compound gear); the gear's own name when omitted.
    #[serde(default)]
    pub body: Option<String>,
    /// Bore diameter of the steel blank used when mass or inertia are omitted, m.
    #[serde(default)]
    pub bore_diameter: f64,
    /// Where the centre of the face width sits along the body's axis, m (global z for a body
    /// whose axis is z): the point the mesh force acts at, for a body that tilts.
    #[serde(default)]
    pub axial_position: f64,
    /// Mass of the body, kg; derived from a steel blank when omitted.
    #[serde(default)]
    pub mass: Option<f64>,
    /// Polar moment of inertia, kg m^2; derived from the blank when omitted.
    #[serde(default)]
    pub inertia: Option<f64>,
    /// A face gear ([Jin et al. 2018]): teeth on its face, its axis global z, facing `down` (it lies
    /// above its pinion) or `up` (below).
    #[serde(default)]
    pub face: Option<FaceSide>,
    /// The pinion of a face-gear mesh: its axis lies in the global xy-plane at this angle (deg)
    /// and meets the face gear's axis; omitted: the axis is global z.
    #[serde(default)]
    pub axis_deg: Option<f64>,
    /// The micro-geometry of the flanks (ISO 21771 names) for meshes with `waveform = "flanks"`,
    /// m: material removed from the involute helicoid, measured along the transverse line of
    /// action; lengths along the path of contact (profile) or the face width (lead).
    /// Linear tip relief C_a over `tip_relief_length` of the path of contact from the tip.
    #[serde(default)]
    pub tip_relief: f64,
    #[serde(default)]
    pub tip_relief_length: f64,
    /// Linear root relief C_f over `root_relief_length` from the start of the active profile.
    #[serde(default)]
    pub root_relief: f64,
    #[serde(default)]
    pub root_relief_length: f64,
    /// Profile crowning C_alpha: parabolic over the active profile, C_alpha at both ends.
    #[serde(default)]
    pub profile_crowning: f64,
    /// Profile slope deviation f_Halpha: linear over the active profile, + removes material toward
    /// the tip (f_Halpha / 2 there, -f_Halpha / 2 at the start of the active profile).
    #[serde(default)]
    pub profile_slope: f64,
    /// Lead crowning C_beta: parabolic over the face width, C_beta at both ends.
    #[serde(default)]
    pub lead_crowning: f64,
    /// Helix slope deviation f_Hbeta: linear over the face width, + removes material toward the
    /// +z end (f_Hbeta / 2 there).
    #[serde(default)]
    pub helix_slope: f64,
    /// Linear end relief C_I over `end_relief_length` from both ends of the face width.
    #[serde(default)]
    pub end_relief: f64,
    #[serde(default)]
    pub end_relief_length: f64,
    /// Tooth errors for meshes with `waveform = "flanks"`, m: the eccentricity of the pitch
    /// circle and the angle of its largest excursion from tooth 0 (the tooth in mesh at phase 0).
    #[serde(default)]
    pub runout: f64,
    #[serde(default)]
    pub runout_phase_deg: f64,
    /// The single pitch deviation f_pt of each tooth (z values, teeth numbered as they come into
    /// mesh from tooth 0), m; their mean is taken out, as a whole gear's pitches close.
    #[serde(default)]
    pub pitch_errors: Vec<f64>,
    /// A sinusoidal cumulative pitch deviation: its amplitude (ISO 1328-1's F_p, the total, is
    /// twice it), m, and the tooth angle of its largest excursion.
    #[serde(default)]
    pub cumulative_pitch: f64,
    #[serde(default)]
    pub cumulative_pitch_phase_deg: f64,
}

/// Which way a face gear's teeth face along global z.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum FaceSide {
    /// Toward -z: the face gear lies above its pinion's axis.
    Down,
    /// Toward +z: the face gear lies below it.
    Up,
}

impl FaceSide {
    /// +1 when the face gear lies above the pinion's axis, -1 below.
    pub fn above(self) -> f64 {
        match self {
            FaceSide::Down => 1.0,
            FaceSide::Up => -1.0,
        }
    }
}

fn default_pressure_angle() -> f64 {
    20.0
}

fn one() -> f64 {
    1.0
}

fn default_dedendum() -> f64 {
    1.25
}

fn default_damping_ratio() -> f64 {
    0.01
}

/// A bearing: springs from a gear's body to the housing. A direction without stiffness is
/// rigid (no degree of freedom).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Bearing {
    pub name: String,
    pub gear: String,
    pub kx: Option<f64>,
    pub ky: Option<f64>,
    pub kz: Option<f64>,
    /// Where the bearing sits along its body's axis, m (the axis of the gears' axial_position).
    #[serde(default)]
    pub axial_position: f64,
    /// Moment stiffness about both transverse axes, N m/rad (a bearing that resists tilt: a
    /// pair of angular-contact bearings, a long journal); none: it holds no moment.
    pub k_tilt: Option<f64>,
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Its losses against the body's spin: the load-independent drag torque, N m, and
    /// friction_coefficient times the bearing load times half the mean_diameter (m), the
    /// simplified form of the rolling-bearing makers.
    #[serde(default)]
    pub drag_torque: f64,
    #[serde(default)]
    pub friction_coefficient: f64,
    #[serde(default)]
    pub mean_diameter: f64,
}

/// A torsional spring between two gears on one shaft (the compound gears of [Rashidi & Krantz 1992] and [Double-input split n.d.]).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Shaft {
    pub name: String,
    pub gears: [String; 2],
    /// Torsional stiffness, N m/rad.
    pub k: f64,
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
}

/// How the mesh stiffness varies over the mesh cycle.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum Waveform {
    /// Fourier series `stiffness_cos`, `stiffness_sin` about the mean ([Rashidi & Krantz 1992]: seven terms).
    #[default]
    Fourier,
    /// Rectangular wave between n and n + 1 tooth pairs in contact, from eps_alpha (spur gears).
    Rectangular,
    /// Proportional to the total length of the contact lines in the plane of action (helical).
    ContactLines,
    /// Tabulated stiffness and static TE over the mesh cycle from the CSV file `table`.
    Table,
    /// The loaded tooth contact of the flanks: slices across the face width with the ISO 6336-1
    /// stiffness, the gears' flank modifications and the mesh's misalignment.
    Flanks,
}

/// What the TE column of a table holds.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum TableTe {
    /// The unloaded static TE e(phi) (geometric errors and modifications).
    #[default]
    Unloaded,
    /// The loaded static TE of a loaded-tooth-contact program ([Nilsson 2013]'s LDP), which holds the
    /// tooth deflection F/k(phi) at the table's torque besides the unloaded error.
    Loaded,
}

/// A mesh between two gears; the first of `gears` drives.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Mesh {
    #[serde(default)]
    pub name: String,
    #[serde(default)]
    pub gears: [String; 2],
    /// Direction of the centre line from the first gear to the second, in the global frame
    /// (a number, or an expression of the design parameters).
    #[serde(default)]
    pub installation_angle_deg: Angle,
    /// Working centre distance, m; when omitted, the centre distance the profile shifts give
    /// without backlash.
    #[serde(default)]
    pub center_distance: Option<f64>,
    /// Mean normal-plane mesh stiffness, N/m; ISO 6336-1 c_gamma_alpha times the face width
    /// when omitted.
    #[serde(default)]
    pub k_mean: Option<f64>,
    #[serde(default)]
    pub waveform: Waveform,
    /// Fourier waveform: stiffness harmonics, N/m: k = k_mean + sum a_n cos(2 pi n phi) + b_n sin(2 pi n phi).
    #[serde(default)]
    pub stiffness_cos: Vec<f64>,
    #[serde(default)]
    pub stiffness_sin: Vec<f64>,
    /// Rectangular waveform: stiffness with n + 1 pairs over stiffness with n pairs in contact;
    /// (n + 1) / n (equal pair stiffness) when omitted.
    #[serde(default)]
    pub double_pair_ratio: Option<f64>,
    /// Flanks waveform: slices of the face width the loaded contact is solved on.
    #[serde(default)]
    pub slices: Option<u32>,
    /// Flanks waveform: the equivalent misalignment F_betax in the plane of action across the
    /// face width (ISO 6336-1), m: the gap grows by it from the -z to the +z end.
    #[serde(default)]
    pub misalignment: f64,
    /// Table waveform: CSV file beside the gear-train file (columns position, stiffness, ste,
    /// with a leading torque column for one table per torque).
    #[serde(default)]
    pub table: Option<String>,
    #[serde(default)]
    pub table_te: TableTe,
    /// Static transmission error along the tooth normal, m: mean and Fourier harmonics.
    #[serde(default)]
    pub ste_mean: f64,
    #[serde(default)]
    pub ste_cos: Vec<f64>,
    #[serde(default)]
    pub ste_sin: Vec<f64>,
    /// Manufacturing/assembly error of this path ([Double-input split n.d.]): te_amplitude sin(2 pi phi + te_phase), m.
    #[serde(default)]
    pub te_amplitude: f64,
    #[serde(default)]
    pub te_phase_deg: f64,
    /// Scales for parameter studies: of the whole stiffness, of its ripple about the mean, of
    /// the static-TE variation about its mean.
    #[serde(default = "one")]
    pub k_scale: f64,
    #[serde(default = "one")]
    pub ripple_scale: f64,
    #[serde(default = "one")]
    pub te_scale: f64,
    #[serde(default = "default_damping_ratio")]
    pub damping_ratio: f64,
    /// Mesh phase offset, degrees of the mesh cycle (360 = one tooth period); a number or an
    /// expression of the design parameters.
    #[serde(default)]
    pub phase_deg: Angle,
    #[serde(default)]
    pub line_of_action: LineOfAction,
    /// Clearance between the flanks along the tooth normal, m ([Jin et al. 2018]'s b): the tooth spring
    /// carries no force while the approach delta lies in (-backlash, 0) and the back flanks
    /// touch beyond it. 0: the teeth never part (the linear model).
    #[serde(default)]
    pub backlash: f64,
    /// Sliding friction of the teeth: a constant coefficient (0: none), or with `oil_viscosity`
    /// (dynamic, Pa s, at the contact's temperature; 0: none) and `roughness` (the flanks' mean
    /// Ra, m) ISO/TR 14179-2's coefficient, which follows the load and speed; `lubricant_factor`
    /// its X_L (1 mineral oil).
    #[serde(default)]
    pub friction_coefficient: f64,
    #[serde(default)]
    pub oil_viscosity: f64,
    #[serde(default)]
    pub roughness: f64,
    #[serde(default = "one")]
    pub lubricant_factor: f64,
}

/// The direction of the mesh force in the transverse plane.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, Default)]
#[serde(rename_all = "snake_case")]
pub enum LineOfAction {
    /// Tangent to both base circles, inclined by the working pressure angle.
    #[default]
    PressureAngle,
    /// Perpendicular to the centre line, the pressure angle left out: the simplification of
    /// [Rashidi & Krantz 1992] eq. 5-6, under which mirror-image paths load their gears alike.
    Tangential,
}

#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum Drive {
    /// The master prescribes the port speed; the port torque is an output.
    Speed,
    /// The master prescribes the port torque; speed and angle are outputs.
    Torque,
}

/// A port: a shaft spring from a gear to a port node driven by the master.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Port {
    pub name: String,
    pub gear: String,
    pub drive: Drive,
    /// Start value of the port speed (the input of a speed-driven port, the initial speed otherwise).
    #[serde(default)]
    pub speed_rpm: f64,
    /// Start value of the torque input of a torque-driven port, N m (a load is negative).
    #[serde(default)]
    pub torque: f64,
    /// Inertia of the port node, kg m^2 (torque-driven ports only).
    #[serde(default)]
    pub inertia: Option<f64>,
    /// Torsional stiffness of the shaft from the port node to the gear, N m/rad.
    pub shaft_k: f64,
    #[serde(default = "default_damping_ratio")]
    pub shaft_damping_ratio: f64,
}

/// The types serde names in its messages, as a gear-train file's author says them.
const TYPE_WORDS: [(&str, &str); 13] = [
    ("expected u32", "expected a whole number, 0 or more"),
    ("expected f64", "expected a number"),
    ("expected a boolean", "expected true or false"),
    ("expected a sequence", "expected a list [..]"),
    ("expected an array of length 2", "expected a list of two names [\"a\", \"b\"]"),
    ("expected struct ", "expected a table: "),
    ("invalid type: floating point", "a number with a fraction,"),
    ("invalid type: integer", "a whole number,"),
    ("invalid type: string", "a text,"),
    ("invalid value: integer", "a whole number,"),
    ("unknown field", "unknown key"),
    ("missing field", "missing key"),
    ("unknown variant", "unknown choice"),
];

fn plain_words(message: &str) -> String {
    TYPE_WORDS.iter().fold(message.to_string(), |m, (rust, plain)| m.replace(rust, plain))
}

impl Train {
    /// Reads a gear-train file; the tables it names are read when it is resolved
    /// (`model::Model::from_file`).
    pub fn read(path: &Path) -> Result<Train, Error> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::Read { file: path.display().to_string(), message: e.to_string() })?;
        Train::parse(&text, &path.display().to_string())
    }

    /// Parses gear-train TOML; `origin` names the source in errors, in the file's words rather
    /// than Rust's.
    pub fn parse(text: &str, origin: &str) -> Result<Train, Error> {
        toml::from_str(text).map_err(|e| Error::Syntax { file: origin.to_string(), message: plain_words(&e.to_string()) })
    }

    /// The table files the train names, relative to its file.
    pub fn table_files(&self) -> Vec<&str> {
        let templates = self.planetary_sets.iter().flat_map(|s| [&s.sun_mesh, &s.ring_mesh]);
        let mut files: Vec<&str> = Vec::new();
        for file in self.meshes.iter().chain(templates).filter_map(|m| m.table.as_deref()) {
            if !files.contains(&file) {
                files.push(file);
            }
        }
        files
    }
}
