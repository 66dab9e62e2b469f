//! The model's parameters, each described once: its key in the FMU and in the gear-train file,
//! unit and display unit, bound, how it is read and written, and when it applies (given in the
//! file, derived by the physics, or absent). The file checks of `resolve`, the FMU's variable
//! table, its XML and its get/set dispatch all read these descriptions.

use super::*;
use crate::units::{Bound, Unit, DEG, RPM};

/// How a parameter appears in one model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Presence {
    /// A number of the file (SI): an FMU parameter.
    Given(f64),
    /// Not in the file: derived from the other parameters (an FMU calculated parameter).
    Derived,
    /// Does not apply (a rigid bearing direction, a key of another waveform).
    Absent,
}

/// What a derived parameter is derived from; `physics` computes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Derivation {
    /// A steel blank of the reference diameter and the face width, less the bore.
    BlankMass,
    BlankInertia,
    /// The profile shifts without backlash (cylindrical), the face gear's pitch radius.
    CenterDistance,
    /// ISO 6336-1 c_gamma_alpha b / cos^2 beta_b.
    IsoStiffness,
    /// Expressions of the design angles.
    InstallationAngle,
    MeshPhase,
}

/// The values a parameter admits, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Range {
    /// The physical range of a positive quantity of its unit (`Unit::physical_range`).
    Positive,
    /// The physical range of its unit, about 0.
    Any,
    /// [0, 1].
    Ratio,
    Within(f64, f64),
}

impl Range {
    pub fn bound(self, unit: Unit) -> Bound {
        match self {
            Range::Positive => unit.physical_range(true),
            Range::Any => unit.physical_range(false),
            Range::Ratio => Bound(0.0, 1.0),
            Range::Within(lo, hi) => Bound(lo, hi),
        }
    }
}

/// The unit of a key in the gear-train file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FileUnit {
    Si,
    Degrees,
    Rpm,
}

impl FileUnit {
    /// A value in the file's unit from SI.
    pub fn from_si(self, value: f64) -> f64 {
        match self {
            FileUnit::Si => value,
            FileUnit::Degrees => value * DEG,
            FileUnit::Rpm => value * RPM,
        }
    }

    /// A value in SI from the file's unit (rpm as pi/30 rad/s, rounded once).
    pub fn to_si(self, value: f64) -> f64 {
        match self {
            FileUnit::Si => value,
            FileUnit::Degrees => value.to_radians(),
            FileUnit::Rpm => value * std::f64::consts::PI / 30.0,
        }
    }
}

/// The description of a parameter, independent of the entity it belongs to.
#[derive(Debug)]
pub struct Info {
    /// The FMU name is `<entity>.<key>` (a design angle's is its own name).
    pub key: &'static str,
    /// The key in the gear-train file, in `file_unit`.
    pub file_key: &'static str,
    pub description: &'static str,
    pub unit: Unit,
    pub display_unit: Option<&'static str>,
    pub range: Range,
    pub file_unit: FileUnit,
    pub integer: bool,
    /// What it is derived from when the file does not give it, and the description then.
    pub derived: Option<(Derivation, &'static str)>,
}

impl Info {
    pub fn bound(&self) -> Bound {
        self.range.bound(self.unit)
    }
}

/// A scalar parameter of an entity E.
pub struct Scalar<E> {
    pub info: Info,
    pub value: fn(&E) -> Presence,
    pub set: fn(&mut E, f64),
}

/// A list of numbers of an entity E (harmonics): one parameter `<key>[n]` per element.
pub struct List<E> {
    pub info: Info,
    pub list: fn(&E) -> &[f64],
    pub list_mut: fn(&mut E) -> &mut [f64],
}

pub enum Field<E: 'static> {
    Scalar(Scalar<E>),
    List(List<E>),
}

impl<E> Field<E> {
    pub fn info(&self) -> &Info {
        match self {
            Field::Scalar(s) => &s.info,
            Field::List(l) => &l.info,
        }
    }

    fn value(&self, entity: &E, element: Option<usize>) -> Presence {
        match (self, element) {
            (Field::Scalar(s), _) => (s.value)(entity),
            (Field::List(l), Some(i)) => Presence::Given((l.list)(entity)[i]),
            (Field::List(_), None) => Presence::Absent,
        }
    }

    fn set(&self, entity: &mut E, element: Option<usize>, value: f64) {
        match (self, element) {
            (Field::Scalar(s), _) => (s.set)(entity, value),
            (Field::List(l), Some(i)) => (l.list_mut)(entity)[i] = value,
            (Field::List(_), None) => {}
        }
    }

    /// The parameters of this field on one entity: one, one per list element, or none.
    fn elements(&self, entity: &E) -> Vec<Option<usize>> {
        match self {
            Field::Scalar(s) if (s.value)(entity) == Presence::Absent => Vec::new(),
            Field::Scalar(_) => vec![None],
            Field::List(l) => (0..(l.list)(entity).len()).map(Some).collect(),
        }
    }
}

/// The entity a parameter belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Owner {
    Solver,
    DesignAngle(DesignAngleId),
    Gear(GearId),
    Bearing(BearingId),
    Shaft(ShaftId),
    Clutch(ClutchId),
    Brake(BrakeId),
    /// The pins of a planetary set.
    Set(SetId),
    /// The carrier of a planetary set.
    Carrier(SetId),
    Mesh(MeshId),
    Port(PortId),
    Beam(BeamId),
}

/// One parameter of a model: a field of an owner, and the element of a list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParameterId {
    pub owner: Owner,
    pub field: usize,
    pub element: Option<usize>,
}

const fn info(key: &'static str, description: &'static str, unit: Unit, display_unit: Option<&'static str>, range: Range) -> Info {
    Info { key, file_key: key, description, unit, display_unit, range, file_unit: FileUnit::Si, integer: false, derived: None }
}

const MM: Option<&str> = Some("mm");
const UM: Option<&str> = Some("um");
const DEG_UNIT: Option<&str> = Some("deg");

fn given(x: f64) -> Presence {
    Presence::Given(x)
}

fn given_or_derived(x: Option<f64>) -> Presence {
    x.map_or(Presence::Derived, Presence::Given)
}

fn given_or_absent(x: Option<f64>) -> Presence {
    x.map_or(Presence::Absent, Presence::Given)
}

fn angle_presence(angle: &AngleValue) -> Presence {
    match angle {
        AngleValue::Given(x) => Presence::Given(*x),
        AngleValue::Expression { .. } | AngleValue::Placed(_) => Presence::Derived,
    }
}

macro_rules! scalar {
    ($info:expr, |$e:ident: $t:ty| $value:expr, |$m:ident, $v:ident| $set:expr) => {
        Field::Scalar(Scalar { info: $info, value: |$e: &$t| $value, set: |$m: &mut $t, $v: f64| $set })
    };
}

/// The solver's tolerance: what fmi2SetupExperiment's tolerance sets, within its bound.
pub const SOLVER_TOLERANCE: ParameterId = ParameterId { owner: Owner::Solver, field: 0, element: None };

pub static SOLVER: [Field<SolverSettings>; 2] = [
    scalar!(
        info("tolerance", "relative tolerance of the error-controlled integrator", Unit::One, None, Range::Within(1e-14, 1e-2)),
        |s: SolverSettings| given(s.tolerance),
        |s, v| s.tolerance = v
    ),
    scalar!(
        Info {
            key: "method",
            file_key: "method",
            description: "integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings), 3 ARK4(3)6L implicit-explicit (the mean-stiffness system implicit: for trains whose stiff modes set the step)",
            unit: Unit::One,
            display_unit: None,
            range: Range::Within(1.0, 3.0),
            file_unit: FileUnit::Si,
            integer: true,
            derived: None,
        },
        |s: SolverSettings| given(s.method.number()),
        |s, v| if let Some(method) = Method::from_number(v) {
            s.method = method;
        }
    ),
];

pub static DESIGN_ANGLE: [Field<DesignAngle>; 1] = [scalar!(
    Info { file_key: "value_deg", file_unit: FileUnit::Degrees, ..info("", "design angle", Unit::Radian, DEG_UNIT, Range::Any) },
    |a: DesignAngle| given(a.value),
    |a, v| a.value = v
)];

/// A flank modification of a gear in a flanks mesh (absent for the others), m. The bound is
/// wide: the physics refuses a number beyond the teeth and names the unit it was meant in.
macro_rules! flank {
    ($key:literal, $description:literal, $field:ident, $low:expr) => {
        scalar!(
            info($key, $description, Unit::Metre, UM, Range::Within($low, 1e3)),
            |g: Gear| g.flanks.map_or(Presence::Absent, |f| Presence::Given(f.$field)),
            |g, v| if let Some(f) = g.flanks.as_mut() {
                f.$field = v
            }
        )
    };
}

/// A tooth error of a gear in a flanks mesh (absent for the others).
macro_rules! tooth_error {
    ($info:expr, $field:ident) => {
        scalar!($info, |g: Gear| g.tooth_errors.as_ref().map_or(Presence::Absent, |t| Presence::Given(t.$field)), |g, v| if let Some(t) =
            g.tooth_errors.as_mut()
        {
            t.$field = v
        })
    };
}

pub static GEAR: [Field<Gear>; 26] = [
    scalar!(
        Info { integer: true, ..info("teeth", "number of teeth", Unit::One, None, Range::Within(3.0, 1e6)) },
        |g: Gear| given(f64::from(g.teeth)),
        |g, v| g.teeth = v as u32
    ),
    scalar!(info("normal_module", "normal module", Unit::Metre, MM, Range::Positive), |g: Gear| given(g.normal_module), |g, v| g.normal_module = v),
    scalar!(
        Info {
            file_key: "normal_pressure_angle_deg",
            file_unit: FileUnit::Degrees,
            ..info("normal_pressure_angle", "normal pressure angle", Unit::Radian, DEG_UNIT, Range::Within(5.0 / DEG, 45.0 / DEG))
        },
        |g: Gear| given(g.normal_pressure_angle),
        |g, v| g.normal_pressure_angle = v
    ),
    scalar!(
        Info {
            file_key: "helix_angle_deg",
            file_unit: FileUnit::Degrees,
            ..info("helix_angle", "reference helix angle", Unit::Radian, DEG_UNIT, Range::Within(0.0, 60.0 / DEG))
        },
        |g: Gear| given(g.helix_angle),
        |g, v| g.helix_angle = v
    ),
    scalar!(info("face_width", "face width", Unit::Metre, MM, Range::Positive), |g: Gear| given(g.face_width), |g, v| g.face_width = v),
    scalar!(info("profile_shift", "profile shift coefficient", Unit::One, None, Range::Within(-1.5, 1.5)), |g: Gear| given(g.profile_shift), |g, v| g
        .profile_shift =
        v),
    scalar!(info("addendum_coefficient", "addendum coefficient", Unit::One, None, Range::Within(0.0, 2.0)), |g: Gear| given(g.addendum_coefficient), |g, v| {
        g.addendum_coefficient = v
    }),
    scalar!(
        info("dedendum_coefficient", "basic-rack dedendum h_fP / m_n", Unit::One, None, Range::Within(0.5, 2.0)),
        |g: Gear| given(g.dedendum_coefficient),
        |g, v| g.dedendum_coefficient = v
    ),
    scalar!(
        Info {
            derived: Some((Derivation::BlankMass, "mass of the gear's body, from a steel blank (the gear-train file gives none)")),
            ..info("mass", "mass of the gear's body (given in the gear-train file)", Unit::Kilogram, None, Range::Positive)
        },
        |g: Gear| given_or_derived(g.mass),
        |g, v| g.mass = Some(v)
    ),
    scalar!(
        Info {
            derived: Some((Derivation::BlankInertia, "polar moment of inertia, from a steel blank (the gear-train file gives none)")),
            ..info("inertia", "polar moment of inertia (given in the gear-train file)", Unit::KilogramSquareMetre, None, Range::Positive)
        },
        |g: Gear| given_or_derived(g.inertia),
        |g, v| g.inertia = Some(v)
    ),
    scalar!(
        info("axial_position", "centre of the face width along the body's axis (the mesh point of a tilting body)", Unit::Metre, MM, AXIAL_RANGE),
        |g: Gear| given_or_absent(g.axial_position),
        |g, v| g.axial_position = Some(v)
    ),
    flank!("tip_relief", "linear tip relief C_a (material removed at the tip)", tip_relief, 0.0),
    flank!("tip_relief_length", "length of the tip relief along the path of contact from the tip", tip_relief_length, 0.0),
    flank!("root_relief", "linear root relief C_f (material removed at the start of the active profile)", root_relief, 0.0),
    flank!("root_relief_length", "length of the root relief along the path of contact", root_relief_length, 0.0),
    flank!("profile_crowning", "profile crowning C_alpha (parabolic, at both ends of the active profile)", profile_crowning, 0.0),
    flank!("profile_slope", "profile slope deviation f_Halpha (+ removes material toward the tip)", profile_slope, -1e3),
    flank!("lead_crowning", "lead crowning C_beta (parabolic, at both ends of the face width)", lead_crowning, 0.0),
    flank!("helix_slope", "helix slope deviation f_Hbeta (+ removes material toward the +z end)", helix_slope, -1e3),
    flank!("end_relief", "linear end relief C_I at both ends of the face width", end_relief, 0.0),
    flank!("end_relief_length", "length of the end relief from each end of the face width", end_relief_length, 0.0),
    tooth_error!(info("runout", "eccentricity of the pitch circle", Unit::Metre, UM, Range::Within(0.0, 1e3)), runout),
    tooth_error!(
        Info {
            file_key: "runout_phase_deg",
            file_unit: FileUnit::Degrees,
            ..info("runout_phase", "angle of the run-out's largest excursion from tooth 0", Unit::Radian, DEG_UNIT, Range::Any)
        },
        runout_phase
    ),
    Field::List(List {
        info: info("pitch_errors", "single pitch deviation f_pt of tooth", Unit::Metre, UM, Range::Within(-1e3, 1e3)),
        list: |g| g.tooth_errors.as_ref().map_or(&[], |t| &t.pitch_errors),
        list_mut: |g| g.tooth_errors.as_mut().map_or(&mut [], |t| &mut t.pitch_errors),
    }),
    tooth_error!(
        info("cumulative_pitch", "amplitude of the sinusoidal cumulative pitch deviation", Unit::Metre, UM, Range::Within(0.0, 1e3)),
        cumulative_pitch
    ),
    tooth_error!(
        Info {
            file_key: "cumulative_pitch_phase_deg",
            file_unit: FileUnit::Degrees,
            ..info("cumulative_pitch_phase", "angle of the cumulative pitch deviation's largest excursion from tooth 0", Unit::Radian, DEG_UNIT, Range::Any)
        },
        cumulative_pitch_phase
    ),
];

/// Axial positions, m: wide enough that a length in mm given as m reaches the plausibility
/// check, which names the slip (`physics::plausibility::check_tilt_supports`).
const AXIAL_RANGE: Range = Range::Within(-1e4, 1e4);

pub static BEARING: [Field<Bearing>; 9] = [
    scalar!(info("kx", "bearing stiffness along x", Unit::NewtonPerMetre, None, Range::Positive), |b: Bearing| given_or_absent(b.stiffness[0]), |b, v| b
        .stiffness[0] =
        Some(v)),
    scalar!(info("ky", "bearing stiffness along y", Unit::NewtonPerMetre, None, Range::Positive), |b: Bearing| given_or_absent(b.stiffness[1]), |b, v| b
        .stiffness[1] =
        Some(v)),
    scalar!(info("kz", "bearing stiffness along z", Unit::NewtonPerMetre, None, Range::Positive), |b: Bearing| given_or_absent(b.stiffness[2]), |b, v| b
        .stiffness[2] =
        Some(v)),
    scalar!(
        info("axial_position", "place of the bearing along its body's axis", Unit::Metre, MM, AXIAL_RANGE),
        |b: Bearing| given_or_absent(b.axial_position),
        |b, v| b.axial_position = Some(v)
    ),
    scalar!(
        info("k_tilt", "moment stiffness about both transverse axes", Unit::NewtonMetrePerRadian, None, Range::Positive),
        |b: Bearing| given_or_absent(b.k_tilt),
        |b, v| b.k_tilt = Some(v)
    ),
    scalar!(info("damping_ratio", "damping ratio of the bearing springs", Unit::One, None, Range::Ratio), |b: Bearing| given(b.damping_ratio), |b, v| b
        .damping_ratio =
        v),
    scalar!(
        info("drag_torque", "load-independent drag torque against the body's spin", Unit::NewtonMetre, None, Range::Within(0.0, 1e6)),
        |b: Bearing| given(b.drag_torque),
        |b, v| b.drag_torque = v
    ),
    scalar!(
        info("friction_coefficient", "friction coefficient of the load-dependent loss mu_b |F| d_m / 2", Unit::One, None, Range::Within(0.0, 0.5)),
        |b: Bearing| given(b.friction_coefficient),
        |b, v| b.friction_coefficient = v
    ),
    scalar!(
        info("mean_diameter", "mean diameter d_m of the bearing (of its rolling elements' pitch circle; 0: none)", Unit::Metre, MM, Range::Within(0.0, 1e4)),
        |b: Bearing| given(b.mean_diameter),
        |b, v| b.mean_diameter = v
    ),
];

pub static SHAFT: [Field<Shaft>; 2] = [
    scalar!(info("k", "torsional stiffness", Unit::NewtonMetrePerRadian, None, Range::Positive), |s: Shaft| given(s.k), |s, v| s.k = v),
    scalar!(info("damping_ratio", "damping ratio", Unit::One, None, Range::Ratio), |s: Shaft| given(s.damping_ratio), |s, v| s.damping_ratio = v),
];

pub static CLUTCH: [Field<Clutch>; 2] = [
    scalar!(info("k", "torsional stiffness of the closed clutch", Unit::NewtonMetrePerRadian, None, Range::Positive), |c: Clutch| given(c.k), |c, v| c.k = v),
    scalar!(info("damping_ratio", "damping ratio", Unit::One, None, Range::Ratio), |c: Clutch| given(c.damping_ratio), |c, v| c.damping_ratio = v),
];

pub static BRAKE: [Field<Brake>; 2] = [
    scalar!(info("k", "torsional stiffness of the closed brake", Unit::NewtonMetrePerRadian, None, Range::Positive), |b: Brake| given(b.k), |b, v| b.k = v),
    scalar!(info("damping_ratio", "damping ratio", Unit::One, None, Range::Ratio), |b: Brake| given(b.damping_ratio), |b, v| b.damping_ratio = v),
];

pub static SET: [Field<PlanetarySet>; 4] = [
    scalar!(
        info("pin_k", "radial and tangential stiffness of each planet pin", Unit::NewtonPerMetre, None, Range::Positive),
        |s: PlanetarySet| given(s.pin_k),
        |s, v| s.pin_k = v
    ),
    scalar!(
        info("pin_kz", "axial stiffness of each planet pin", Unit::NewtonPerMetre, None, Range::Positive),
        |s: PlanetarySet| given_or_absent(s.pin_kz),
        |s, v| s.pin_kz = Some(v)
    ),
    scalar!(
        info("pin_k_tilt", "moment stiffness of each planet pin about the planet's transverse axes", Unit::NewtonMetrePerRadian, None, Range::Positive),
        |s: PlanetarySet| given_or_absent(s.pin_k_tilt),
        |s, v| s.pin_k_tilt = Some(v)
    ),
    scalar!(
        info("pin_damping_ratio", "damping ratio of the pin springs", Unit::One, None, Range::Ratio),
        |s: PlanetarySet| given(s.pin_damping_ratio),
        |s, v| s.pin_damping_ratio = v
    ),
];

pub static CARRIER: [Field<PlanetarySet>; 2] = [
    scalar!(
        Info { file_key: "carrier_mass", ..info("mass", "mass of the carrier", Unit::Kilogram, None, Range::Positive) },
        |s: PlanetarySet| given(s.carrier_mass),
        |s, v| s.carrier_mass = v
    ),
    scalar!(
        Info { file_key: "carrier_inertia", ..info("inertia", "polar moment of inertia of the carrier", Unit::KilogramSquareMetre, None, Range::Positive) },
        |s: PlanetarySet| given(s.carrier_inertia),
        |s, v| s.carrier_inertia = v
    ),
];

fn fourier_cos(m: &Mesh) -> &[f64] {
    match &m.waveform {
        Waveform::Fourier { cos, .. } => cos,
        _ => &[],
    }
}

fn fourier_sin(m: &Mesh) -> &[f64] {
    match &m.waveform {
        Waveform::Fourier { sin, .. } => sin,
        _ => &[],
    }
}

fn fourier_cos_mut(m: &mut Mesh) -> &mut [f64] {
    match &mut m.waveform {
        Waveform::Fourier { cos, .. } => cos,
        _ => &mut [],
    }
}

fn fourier_sin_mut(m: &mut Mesh) -> &mut [f64] {
    match &mut m.waveform {
        Waveform::Fourier { sin, .. } => sin,
        _ => &mut [],
    }
}

pub static MESH: [Field<Mesh>; 23] = [
    scalar!(
        Info {
            file_key: "installation_angle_deg",
            file_unit: FileUnit::Degrees,
            derived: Some((Derivation::InstallationAngle, "direction of the centre line from the driving gear to the driven one (from the design angles; a planet mesh's from its place in its set)")),
            ..info("installation_angle", "direction of the centre line from the driving gear to the driven one", Unit::Radian, DEG_UNIT, Range::Any)
        },
        |m: Mesh| angle_presence(&m.installation_angle),
        |m, v| m.installation_angle = AngleValue::Given(v)
    ),
    scalar!(
        Info {
            derived: Some((
                Derivation::CenterDistance,
                "working centre distance (the gear-train file gives none: from the profile shifts without backlash; a face gear's pitch radius; a planet's, its set's carrier radius)"
            )),
            ..info("center_distance", "working centre distance (given in the gear-train file)", Unit::Metre, MM, Range::Positive)
        },
        |m: Mesh| given_or_derived(m.center_distance),
        |m, v| m.center_distance = Some(v)
    ),
    scalar!(
        Info {
            derived: Some((Derivation::IsoStiffness, "mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)")),
            ..info("k_mean", "mean normal-plane mesh stiffness", Unit::NewtonPerMetre, None, Range::Positive)
        },
        |m: Mesh| match (&m.waveform, m.k_mean) {
            (Waveform::Table { .. }, _) => Presence::Absent,
            (_, k) => given_or_derived(k),
        },
        |m, v| m.k_mean = Some(v)
    ),
    scalar!(
        info("double_pair_ratio", "stiffness with one more tooth pair in contact over the stiffness without", Unit::One, None, Range::Within(1.0, 10.0)),
        |m: Mesh| match m.waveform {
            Waveform::Rectangular { double_pair_ratio } => given_or_absent(double_pair_ratio),
            _ => Presence::Absent,
        },
        |m, v| m.waveform = Waveform::Rectangular { double_pair_ratio: Some(v) }
    ),
    scalar!(
        Info { integer: true, ..info("slices", "slices of the face width the flank contact is solved on", Unit::One, None, Range::Within(1.0, 1000.0)) },
        |m: Mesh| match m.waveform {
            Waveform::Flanks { slices, .. } => given(f64::from(slices)),
            _ => Presence::Absent,
        },
        |m, v| if let Waveform::Flanks { slices, .. } = &mut m.waveform {
            *slices = v as u32
        }
    ),
    scalar!(
        info("misalignment", "equivalent misalignment F_betax in the plane of action across the face width", Unit::Metre, UM, Range::Within(-1e3, 1e3)),
        |m: Mesh| match m.waveform {
            Waveform::Flanks { misalignment, .. } => given(misalignment),
            _ => Presence::Absent,
        },
        |m, v| if let Waveform::Flanks { misalignment, .. } = &mut m.waveform {
            *misalignment = v
        }
    ),
    scalar!(info("k_scale", "scale of the whole mesh stiffness", Unit::One, None, Range::Positive), |m: Mesh| given(m.k_scale), |m, v| m.k_scale = v),
    scalar!(
        info("ripple_scale", "scale of the stiffness ripple about its mean", Unit::One, None, Range::Within(0.0, 100.0)),
        |m: Mesh| given(m.ripple_scale),
        |m, v| m.ripple_scale = v
    ),
    scalar!(
        info("te_scale", "scale of the static-TE variation about its mean", Unit::One, None, Range::Within(0.0, 100.0)),
        |m: Mesh| given(m.te_scale),
        |m, v| m.te_scale = v
    ),
    scalar!(
        info("te_amplitude", "amplitude of the path error te_amplitude sin(2 pi phi + te_phase)", Unit::Metre, UM, Range::Within(0.0, 1e-2)),
        |m: Mesh| given(m.te_amplitude),
        |m, v| m.te_amplitude = v
    ),
    scalar!(
        Info {
            file_key: "te_phase_deg",
            file_unit: FileUnit::Degrees,
            ..info("te_phase", "phase of the path error (2 pi = one mesh cycle)", Unit::Radian, DEG_UNIT, Range::Any)
        },
        |m: Mesh| given(m.te_phase),
        |m, v| m.te_phase = v
    ),
    Field::List(List {
        info: info("stiffness_cos", "cosine amplitude of stiffness harmonic", Unit::NewtonPerMetre, None, Range::Any),
        list: fourier_cos,
        list_mut: fourier_cos_mut,
    }),
    Field::List(List {
        info: info("stiffness_sin", "sine amplitude of stiffness harmonic", Unit::NewtonPerMetre, None, Range::Any),
        list: fourier_sin,
        list_mut: fourier_sin_mut,
    }),
    scalar!(info("ste_mean", "mean static transmission error", Unit::Metre, UM, Range::Any), |m: Mesh| given(m.ste.mean), |m, v| m.ste.mean = v),
    Field::List(List {
        info: info("ste_cos", "cosine amplitude of static TE harmonic", Unit::Metre, UM, Range::Any),
        list: |m| &m.ste.cos,
        list_mut: |m| &mut m.ste.cos,
    }),
    Field::List(List {
        info: info("ste_sin", "sine amplitude of static TE harmonic", Unit::Metre, UM, Range::Any),
        list: |m| &m.ste.sin,
        list_mut: |m| &mut m.ste.sin,
    }),
    scalar!(info("damping_ratio", "mesh damping ratio", Unit::One, None, Range::Ratio), |m: Mesh| given(m.damping_ratio), |m, v| m.damping_ratio = v),
    scalar!(
        info("backlash", "clearance between the flanks along the tooth normal (0: always in contact)", Unit::Metre, UM, Range::Within(0.0, 1e-2)),
        |m: Mesh| given(m.backlash),
        |m, v| m.backlash = v
    ),
    scalar!(
        info("friction_coefficient", "constant sliding friction coefficient of the teeth (0: none)", Unit::One, None, Range::Within(0.0, 0.5)),
        |m: Mesh| given(m.friction_coefficient),
        |m, v| m.friction_coefficient = v
    ),
    scalar!(
        info("oil_viscosity", "dynamic viscosity of the oil at the contact, for ISO/TR 14179-2's friction coefficient (0: none)", Unit::PascalSecond, None, Range::Within(0.0, 1e3)),
        |m: Mesh| given(m.oil_viscosity),
        |m, v| m.oil_viscosity = v
    ),
    scalar!(
        info("roughness", "mean arithmetic roughness Ra of the flanks, for ISO/TR 14179-2's friction coefficient", Unit::Metre, UM, Range::Within(0.0, 1.0)),
        |m: Mesh| given(m.roughness),
        |m, v| m.roughness = v
    ),
    scalar!(
        info("lubricant_factor", "lubricant factor X_L of ISO/TR 14179-2 (1 mineral oil)", Unit::One, None, Range::Within(0.1, 2.0)),
        |m: Mesh| given(m.lubricant_factor),
        |m, v| m.lubricant_factor = v
    ),
    scalar!(
        Info {
            file_key: "phase_deg",
            file_unit: FileUnit::Degrees,
            derived: Some((Derivation::MeshPhase, "mesh phase offset (2 pi = one mesh cycle), from the design angles")),
            ..info("phase", "mesh phase offset (2 pi = one mesh cycle)", Unit::Radian, DEG_UNIT, Range::Any)
        },
        |m: Mesh| angle_presence(&m.phase),
        |m, v| m.phase = AngleValue::Given(v)
    ),
];

pub static PORT: [Field<Port>; 3] = [
    scalar!(info("inertia", "inertia of the port node", Unit::KilogramSquareMetre, None, Range::Positive), |p: Port| given_or_absent(p.inertia), |p, v| p
        .inertia =
        Some(v)),
    scalar!(info("shaft_k", "torsional stiffness of the port shaft", Unit::NewtonMetrePerRadian, None, Range::Positive), |p: Port| given(p.shaft_k), |p, v| {
        p.shaft_k = v
    }),
    scalar!(info("shaft_damping_ratio", "damping ratio of the port shaft", Unit::One, None, Range::Ratio), |p: Port| given(p.shaft_damping_ratio), |p, v| p
        .shaft_damping_ratio =
        v),
];

pub static BEAM: [Field<Beam>; 7] = [
    scalar!(info("arm", "distance from the pivot to each beam end", Unit::Metre, MM, Range::Positive), |b: Beam| given(b.arm), |b, v| b.arm = v),
    scalar!(info("k_a", "axial spring from the first gear's body to the beam", Unit::NewtonPerMetre, None, Range::Positive), |b: Beam| given(b.k_a), |b, v| {
        b.k_a = v
    }),
    scalar!(
        info("k_b", "axial spring from the second gear's body to the beam", Unit::NewtonPerMetre, None, Range::Positive),
        |b: Beam| given(b.k_b),
        |b, v| b.k_b = v
    ),
    scalar!(info("k_pivot", "axial stiffness of the beam pivot", Unit::NewtonPerMetre, None, Range::Positive), |b: Beam| given(b.k_pivot), |b, v| b.k_pivot =
        v),
    scalar!(info("mass", "beam mass", Unit::Kilogram, None, Range::Positive), |b: Beam| given(b.mass), |b, v| b.mass = v),
    scalar!(info("inertia", "beam tilt inertia", Unit::KilogramSquareMetre, None, Range::Positive), |b: Beam| given(b.inertia), |b, v| b.inertia = v),
    scalar!(info("damping_ratio", "damping ratio of the beam springs", Unit::One, None, Range::Ratio), |b: Beam| given(b.damping_ratio), |b, v| b
        .damping_ratio =
        v),
];

/// The inputs of a port: its speed (the input of a speed-driven port, the start speed of a
/// torque-driven one) and its torque (the input of a torque-driven port).
/// They are set as inputs, not as parameters: descriptions only.
pub static PORT_INPUT: [Info; 2] = [
    Info { file_key: "speed_rpm", file_unit: FileUnit::Rpm, ..info("speed", "speed", Unit::RadianPerSecond, Some("rpm"), Range::Any) },
    info("torque", "torque", Unit::NewtonMetre, None, Range::Any),
];

/// Dispatches `$body` with `$fields` the owner's field list and `$entity` its entity.
macro_rules! with_owner {
    ($model:expr, $owner:expr, |$fields:ident, $entity:ident| $body:expr) => {
        match $owner {
            Owner::Solver => {
                let ($fields, $entity) = (&SOLVER[..], &$model.solver);
                $body
            }
            Owner::DesignAngle(i) => {
                let ($fields, $entity) = (&DESIGN_ANGLE[..], &$model.design_angles[i]);
                $body
            }
            Owner::Gear(i) => {
                let ($fields, $entity) = (&GEAR[..], &$model.gears[i]);
                $body
            }
            Owner::Bearing(i) => {
                let ($fields, $entity) = (&BEARING[..], &$model.bearings[i]);
                $body
            }
            Owner::Shaft(i) => {
                let ($fields, $entity) = (&SHAFT[..], &$model.shafts[i]);
                $body
            }
            Owner::Clutch(i) => {
                let ($fields, $entity) = (&CLUTCH[..], &$model.clutches[i]);
                $body
            }
            Owner::Brake(i) => {
                let ($fields, $entity) = (&BRAKE[..], &$model.brakes[i]);
                $body
            }
            Owner::Set(i) => {
                let ($fields, $entity) = (&SET[..], &$model.sets[i]);
                $body
            }
            Owner::Carrier(i) => {
                let ($fields, $entity) = (&CARRIER[..], &$model.sets[i]);
                $body
            }
            Owner::Mesh(i) => {
                let ($fields, $entity) = (&MESH[..], &$model.meshes[i]);
                $body
            }
            Owner::Port(i) => {
                let ($fields, $entity) = (&PORT[..], &$model.ports[i]);
                $body
            }
            Owner::Beam(i) => {
                let ($fields, $entity) = (&BEAM[..], &$model.beams[i]);
                $body
            }
        }
    };
}

impl Model {
    /// The parameters of one owner, in the order of its fields.
    pub fn parameters_of(&self, owner: Owner) -> Vec<ParameterId> {
        with_owner!(self, owner, |fields, entity| {
            let mut out = Vec::new();
            for (field, f) in fields.iter().enumerate() {
                out.extend(f.elements(entity).into_iter().map(|element| ParameterId { owner, field, element }));
            }
            out
        })
    }

    /// A parameter's value (SI) or whether it is derived.
    pub fn parameter(&self, p: ParameterId) -> Presence {
        with_owner!(self, p.owner, |fields, entity| fields[p.field].value(entity, p.element))
    }

    /// Writes a parameter (SI); the caller checked it against its bound.
    pub fn set_parameter(&mut self, p: ParameterId, value: f64) {
        match p.owner {
            Owner::Solver => SOLVER[p.field].set(&mut self.solver, p.element, value),
            Owner::DesignAngle(i) => DESIGN_ANGLE[p.field].set(&mut self.design_angles[i], p.element, value),
            Owner::Gear(i) => GEAR[p.field].set(&mut self.gears[i], p.element, value),
            Owner::Bearing(i) => BEARING[p.field].set(&mut self.bearings[i], p.element, value),
            Owner::Shaft(i) => SHAFT[p.field].set(&mut self.shafts[i], p.element, value),
            Owner::Clutch(i) => CLUTCH[p.field].set(&mut self.clutches[i], p.element, value),
            Owner::Brake(i) => BRAKE[p.field].set(&mut self.brakes[i], p.element, value),
            Owner::Set(i) => SET[p.field].set(&mut self.sets[i], p.element, value),
            Owner::Carrier(i) => CARRIER[p.field].set(&mut self.sets[i], p.element, value),
            Owner::Mesh(i) => MESH[p.field].set(&mut self.meshes[i], p.element, value),
            Owner::Port(i) => PORT[p.field].set(&mut self.ports[i], p.element, value),
            Owner::Beam(i) => BEAM[p.field].set(&mut self.beams[i], p.element, value),
        }
    }

    /// The FMU name of a parameter: `<entity>.<key>`, `[n]` for a list element; a design angle
    /// goes by its own name.
    pub fn parameter_name(&self, p: ParameterId) -> String {
        let key = info_of(p).key;
        let element = p.element.map_or(String::new(), |i| format!("[{}]", i + 1));
        match p.owner {
            Owner::DesignAngle(i) => self.design_angles[i].name.clone(),
            owner => format!("{}.{key}{element}", self.owner_name(owner)),
        }
    }

    /// The name an owner's FMU variables start with.
    pub fn owner_name(&self, owner: Owner) -> &str {
        match owner {
            Owner::Solver => "solver",
            Owner::DesignAngle(i) => &self.design_angles[i].name,
            Owner::Gear(i) => &self.gears[i].name,
            Owner::Bearing(i) => &self.bearings[i].name,
            Owner::Shaft(i) => &self.shafts[i].name,
            Owner::Clutch(i) => &self.clutches[i].name,
            Owner::Brake(i) => &self.brakes[i].name,
            Owner::Set(i) => &self.sets[i].name,
            Owner::Carrier(i) => &self.sets[i].carrier,
            Owner::Mesh(i) => &self.meshes[i].name,
            Owner::Port(i) => &self.ports[i].name,
            Owner::Beam(i) => &self.beams[i].name,
        }
    }

    /// The owners of parameters, in the order of the FMU's variable table.
    pub fn owners(&self) -> Vec<Owner> {
        let mut owners: Vec<Owner> = Vec::new();
        owners.extend(self.gears.ids().map(Owner::Gear));
        owners.extend(self.bearings.ids().map(Owner::Bearing));
        owners.extend(self.shafts.ids().map(Owner::Shaft));
        owners.extend(self.clutches.ids().map(Owner::Clutch));
        owners.extend(self.brakes.ids().map(Owner::Brake));
        owners.extend(self.sets.ids().flat_map(|s| [Owner::Set(s), Owner::Carrier(s)]));
        owners.extend(self.meshes.ids().map(Owner::Mesh));
        owners.extend(self.ports.ids().map(Owner::Port));
        owners.extend(self.design_angles.ids().map(Owner::DesignAngle));
        owners.extend(self.beams.ids().map(Owner::Beam));
        owners.push(Owner::Solver);
        owners
    }

    /// Every parameter of the model, owner by owner.
    pub fn all_parameters(&self) -> Vec<ParameterId> {
        self.owners().into_iter().flat_map(|o| self.parameters_of(o)).collect()
    }
}

/// The description of a parameter.
pub fn info_of(p: ParameterId) -> &'static Info {
    match p.owner {
        Owner::Solver => SOLVER[p.field].info(),
        Owner::DesignAngle(_) => DESIGN_ANGLE[p.field].info(),
        Owner::Gear(_) => GEAR[p.field].info(),
        Owner::Bearing(_) => BEARING[p.field].info(),
        Owner::Shaft(_) => SHAFT[p.field].info(),
        Owner::Clutch(_) => CLUTCH[p.field].info(),
        Owner::Brake(_) => BRAKE[p.field].info(),
        Owner::Set(_) => SET[p.field].info(),
        Owner::Carrier(_) => CARRIER[p.field].info(),
        Owner::Mesh(_) => MESH[p.field].info(),
        Owner::Port(_) => PORT[p.field].info(),
        Owner::Beam(_) => BEAM[p.field].info(),
    }
}

/// The refusal of a file's value outside its bound, in the file's terms: the key and unit of
/// the file, the bound converted to them.
pub fn bound_message(info: &Info, value_si: f64) -> String {
    let shown = |x: f64| crate::units::readable(info.file_unit.from_si(x));
    let key = info.file_key;
    // A number of the file as it was written; a converted one rounded.
    let value = if info.file_unit == FileUnit::Si { format!("{value_si}") } else { shown(value_si) };
    let bound = info.bound();
    let unit = match info.file_unit {
        FileUnit::Si => info.unit.name().map_or(String::new(), |u| format!(" {u}")),
        FileUnit::Degrees => " deg".to_string(),
        FileUnit::Rpm => " rpm".to_string(),
    };
    if info.range == Range::Positive && !(value_si > 0.0 && value_si.is_finite()) {
        format!("{key} = {value}{unit} must be finite and > 0")
    } else if !value_si.is_finite() {
        format!("{key} = {value}{unit} must be finite")
    } else {
        format!("{key} = {value}{unit} must lie in [{}, {}]{unit}", shown(bound.0), shown(bound.1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_solver_tolerance_names_the_tolerance() {
        let info = info_of(SOLVER_TOLERANCE);
        assert_eq!((info.key, info.unit), ("tolerance", Unit::One));
    }
}
