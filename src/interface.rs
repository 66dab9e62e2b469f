//! The FMU's variable table (DESIGN.md sec. 4): one list, built from a gear-train
//! description, that both the modelDescription.xml writer and the get/set dispatch read.
//! Value references are positions in the list.

use crate::physics::assembly::Axis;
use crate::physics::geometry::{self, MeshGeometry};
use crate::train::{Angle, Drive, Train, Waveform};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    /// Changes only at communication points (FMI 2.0 requires it of Integer outputs).
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
}

/// A number of the gear-train file, read from and written to the `Train`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parameter {
    GearTeeth(usize),
    GearNormalModule(usize),
    GearNormalPressureAngle(usize),
    GearHelixAngle(usize),
    GearFaceWidth(usize),
    GearProfileShift(usize),
    GearAddendumCoefficient(usize),
    GearDedendumCoefficient(usize),
    GearMass(usize),
    GearInertia(usize),
    BearingStiffness(usize, Axis),
    BearingDampingRatio(usize),
    ShaftStiffness(usize),
    ShaftDampingRatio(usize),
    MeshInstallationAngle(usize),
    /// A design angle of `[[parameter]]`.
    DesignAngle(usize),
    BeamArm(usize),
    BeamStiffness(usize, usize),
    BeamPivotStiffness(usize),
    BeamMass(usize),
    BeamInertia(usize),
    BeamDampingRatio(usize),
    MeshCenterDistance(usize),
    MeshMeanStiffness(usize),
    MeshStiffnessCos(usize, usize),
    MeshStiffnessSin(usize, usize),
    MeshSteMean(usize),
    MeshSteCos(usize, usize),
    MeshSteSin(usize, usize),
    MeshDoublePairRatio(usize),
    MeshStiffnessScale(usize),
    MeshRippleScale(usize),
    MeshTeScale(usize),
    MeshTeAmplitude(usize),
    MeshTePhase(usize),
    MeshDampingRatio(usize),
    MeshBacklash(usize),
    MeshPhase(usize),
    PlanetPinStiffness(usize),
    PlanetPinAxialStiffness(usize),
    PlanetPinDampingRatio(usize),
    CarrierMass(usize),
    CarrierInertia(usize),
    ClutchStiffness(usize),
    ClutchDampingRatio(usize),
    BrakeStiffness(usize),
    BrakeDampingRatio(usize),
    PortInertia(usize),
    PortShaftStiffness(usize),
    PortShaftDampingRatio(usize),
    SolverTolerance,
    /// 1 Dormand-Prince 5(4), 2 TR-BDF2.
    SolverMethod,
}

/// A quantity of the running model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    PortTorque(usize),
    PortSpeed(usize),
    PortAngle(usize),
    MeshDte(usize),
    MeshForce(usize),
    MeshStiffness(usize),
    MeshSte(usize),
    MeshDteRms(usize),
    MeshDtePeakToPeak(usize),
    /// Which flanks touch at the communication point: 1, 0 or -1.
    MeshContact(usize),
    MeshForceMax(usize),
    BearingForce(usize, Axis),
    /// Of a member (gears, then carriers).
    GearTranslation(usize, Axis),
    GearSpeed(usize),
    ClutchTorque(usize),
    BrakeTorque(usize),
    BeamTilt(usize),
    BeamTranslation(usize),
    /// Omega of seed 001 eq. 11-12: the largest b over the tooth periods so far.
    StageLoadSharing(usize),
    /// b of seed 001 eq. 10 over the last complete tooth period.
    StageLoadSharingPeriod(usize),
}

/// A quantity computed from the parameters when the model is built.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Calculated {
    ModeFrequency(usize),
    /// Fractions of a mode's kinetic energy in rotations, lateral and axial translations.
    ModeTorsional(usize),
    ModeLateral(usize),
    ModeAxial(usize),
    /// Fractions of a mode's strain energy in the tooth springs and in the bearings.
    ModeMeshStrain(usize),
    ModeBearingStrain(usize),
    /// The part (1-based: gears, ports, beams, carriers) with the largest share of kinetic energy.
    ModePart(usize),
    GearBaseRadius(usize),
    MeshBaseHelixAngle(usize),
    MeshContactRatio(usize),
    MeshTransverseContactRatio(usize),
    MeshOverlapRatio(usize),
    MeshWorkingPressureAngle(usize),
    /// The ISO 6336-1 mean stiffness of a mesh whose file gives none.
    MeshMeanStiffness(usize),
    /// Installation and phase angles given as expressions of design angles.
    MeshInstallationAngle(usize),
    MeshPhase(usize),
}

/// What a variable is bound to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Binding {
    Parameter(Parameter),
    /// The master's input at a port: speed (speed-driven) or torque (torque-driven).
    PortInput(usize),
    Output(Output),
    Calculated(Calculated),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub start: Option<f64>,
    pub bound: Bound,
    pub binding: Binding,
}

/// The values a variable admits: [lo, hi], inclusive (the XML's min and max).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound(pub f64, pub f64);

impl Bound {
    pub fn admits(&self, value: f64) -> bool {
        value >= self.0 && value <= self.1
    }

    /// The (inclusive) min and max attributes of the XML.
    pub fn min_max(&self) -> (Option<f64>, Option<f64>) {
        (Some(self.0), Some(self.1))
    }
}

impl std::fmt::Display for Bound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "in [{:e}, {:e}]", self.0, self.1)
    }
}

/// The physical range of a quantity of a unit: far beyond any gear train, yet inside what the
/// arithmetic of the model carries without overflow or a step size that never ends. A
/// `positive` quantity (stiffness, mass, length) starts at the small end, others are symmetric.
fn physical_range(unit: Option<&str>, positive: bool) -> Bound {
    let (small, large) = match unit {
        Some("m") => (1e-6, 100.0),
        Some("N/m") => (1.0, 1e14),
        Some("N.m/rad") => (1e-3, 1e13),
        Some("kg") => (1e-6, 1e7),
        Some("kg.m2") => (1e-9, 1e7),
        Some("rad") => (1e-6, 1e4),
        Some("rad/s") => (1e-6, 1e5),
        Some("N.m") => (1e-6, 1e10),
        _ => (1e-9, 1e6),
    };
    if positive {
        Bound(small, large)
    } else {
        Bound(-large, large)
    }
}

/// A unit of the FMU: name, SI base-unit exponents (kg, m, s, rad) and its display units
/// (name, factor), with display value = factor * value.
pub struct UnitDefinition {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display_units: &'static [(&'static str, f64)],
}

const DEG: f64 = 180.0 / std::f64::consts::PI;
const RPM: f64 = 30.0 / std::f64::consts::PI;

pub const UNITS: &[UnitDefinition] = &[
    UnitDefinition { name: "m", kg: 0, m: 1, s: 0, rad: 0, display_units: &[("um", 1e6), ("mm", 1e3)] },
    UnitDefinition { name: "rad", kg: 0, m: 0, s: 0, rad: 1, display_units: &[("deg", DEG)] },
    UnitDefinition { name: "rad/s", kg: 0, m: 0, s: -1, rad: 1, display_units: &[("rpm", RPM)] },
    UnitDefinition { name: "N", kg: 1, m: 1, s: -2, rad: 0, display_units: &[("kN", 1e-3)] },
    UnitDefinition { name: "N.m", kg: 1, m: 2, s: -2, rad: 0, display_units: &[] },
    UnitDefinition { name: "N/m", kg: 1, m: 0, s: -2, rad: 0, display_units: &[] },
    UnitDefinition { name: "N.m/rad", kg: 1, m: 2, s: -2, rad: -1, display_units: &[] },
    UnitDefinition { name: "kg", kg: 1, m: 0, s: 0, rad: 0, display_units: &[] },
    UnitDefinition { name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0, display_units: &[] },
    UnitDefinition { name: "Hz", kg: 0, m: 0, s: -1, rad: 0, display_units: &[] },
];

struct Table {
    variables: Vec<Variable>,
}

impl Variable {
    /// Makes the variable an Integer; a continuous one becomes discrete, as FMI 2.0 requires
    /// of Integer variables.
    fn make_integer(&mut self) {
        self.value_type = ValueType::Integer;
        if self.variability == Variability::Continuous {
            self.variability = Variability::Discrete;
        }
    }
}

impl Table {
    fn push(
        &mut self,
        name: String,
        description: String,
        binding: Binding,
        causality: Causality,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
    ) -> &mut Variable {
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::CalculatedParameter => (Variability::Fixed, Some(Initial::Calculated)),
            Causality::Input => (Variability::Continuous, None),
            Causality::Output => (Variability::Continuous, Some(Initial::Calculated)),
        };
        self.variables.push(Variable {
            name,
            description,
            value_type: ValueType::Real,
            causality,
            variability,
            initial,
            unit,
            display_unit,
            start: None,
            bound: physical_range(unit, false),
            binding,
        });
        self.variables.last_mut().expect("just pushed")
    }

    fn output(&mut self, name: String, description: String, output: Output, unit: Option<&'static str>, display_unit: Option<&'static str>) {
        self.push(name, description, Binding::Output(output), Causality::Output, unit, display_unit);
    }

    fn calculated(&mut self, name: String, description: String, calculated: Calculated, unit: Option<&'static str>, display_unit: Option<&'static str>) {
        self.push(name, description, Binding::Calculated(calculated), Causality::CalculatedParameter, unit, display_unit);
    }

    /// A parameter with its start value from the train and its admissible range.
    #[allow(clippy::too_many_arguments)]
    fn parameter(
        &mut self,
        train: &Train,
        name: String,
        description: String,
        parameter: Parameter,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
        bound: Bound,
    ) {
        let start = read_parameter(train, parameter);
        let v = self.push(name, description, Binding::Parameter(parameter), Causality::Parameter, unit, display_unit);
        v.start = Some(start);
        v.bound = if bound == POSITIVE {
            physical_range(unit, true)
        } else if bound == ANY {
            physical_range(unit, false)
        } else {
            bound
        };
        if matches!(parameter, Parameter::GearTeeth(_) | Parameter::SolverMethod) {
            v.make_integer();
        }
    }
}

/// Placeholders for `Table::parameter`, which turns them into the unit's physical range.
const POSITIVE: Bound = Bound(0.0, f64::INFINITY);
const ANY: Bound = Bound(f64::NEG_INFINITY, f64::INFINITY);
const RATIO: Bound = Bound(0.0, 1.0);

/// The variable table of a validated train.
pub fn variables(train: &Train) -> Vec<Variable> {
    let mut t = Table { variables: Vec::new() };
    for (p, port) in train.ports.iter().enumerate() {
        let n = &port.name;
        match port.drive {
            Drive::Speed => {
                let v =
                    t.push(format!("{n}.speed"), format!("prescribed speed at port {n}"), Binding::PortInput(p), Causality::Input, Some("rad/s"), Some("rpm"));
                v.start = Some(port.start_input());
                t.output(
                    format!("{n}.torque"),
                    format!("torque the port shaft applies to the train at {n}, positive in the running direction"),
                    Output::PortTorque(p),
                    Some("N.m"),
                    None,
                );
            }
            Drive::Torque => {
                let v = t.push(
                    format!("{n}.torque"),
                    format!("torque applied at port {n}, positive in the running direction (a load is negative)"),
                    Binding::PortInput(p),
                    Causality::Input,
                    Some("N.m"),
                    None,
                );
                v.start = Some(port.start_input());
                t.output(format!("{n}.speed"), format!("speed of port node {n}"), Output::PortSpeed(p), Some("rad/s"), Some("rpm"));
            }
        }
        t.output(format!("{n}.angle"), format!("angle of port node {n}"), Output::PortAngle(p), Some("rad"), Some("deg"));
    }
    for (m, mesh) in train.meshes.iter().enumerate() {
        let n = &mesh.name;
        t.output(format!("{n}.dte"), "dynamic transmission error along the tooth normal, v^T q".into(), Output::MeshDte(m), Some("m"), Some("um"));
        t.output(format!("{n}.force"), "dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt".into(), Output::MeshForce(m), Some("N"), Some("kN"));
        t.output(format!("{n}.stiffness"), "mesh stiffness k(phi) now".into(), Output::MeshStiffness(m), Some("N/m"), None);
        t.output(format!("{n}.ste"), "static transmission error e(phi) now".into(), Output::MeshSte(m), Some("m"), Some("um"));
        t.output(format!("{n}.dte_rms"), "RMS of dte over the last communication step".into(), Output::MeshDteRms(m), Some("m"), Some("um"));
        t.output(format!("{n}.dte_pp"), "peak-to-peak of dte over the last communication step".into(), Output::MeshDtePeakToPeak(m), Some("m"), Some("um"));
        t.output(
            format!("{n}.contact"),
            "flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash), -1 the back flanks".into(),
            Output::MeshContact(m),
            None,
            None,
        );
        t.variables.last_mut().expect("pushed").make_integer();
        t.output(format!("{n}.force_max"), "largest tooth force over the last communication step".into(), Output::MeshForceMax(m), Some("N"), Some("kN"));
    }
    for (b, bearing) in train.bearings.iter().enumerate() {
        for (axis, a) in [(Axis::X, "fx"), (Axis::Y, "fy"), (Axis::Z, "fz")] {
            t.output(
                format!("{}.{a}", bearing.name),
                format!("force bearing {} transmits to the housing along {}", bearing.name, &a[1..]),
                Output::BearingForce(b, axis),
                Some("N"),
                Some("kN"),
            );
        }
    }
    // The bodies of a planetary set translate in its carrier frame.
    let in_set = |name: &str| train.planetary_sets.iter().any(|s| s.sun == name || s.ring == name || s.carrier == name);
    for g in 0..train.member_count() {
        let name = train.member_name(g);
        let kind = if train.carrier_set(g).is_some() { "carrier" } else { "gear" };
        let frame = if in_set(name) || train.gears.get(g).is_some_and(|g| g.planet_of.is_some()) { " in the carrier frame" } else { "" };
        for (axis, a) in [(Axis::X, "x"), (Axis::Y, "y"), (Axis::Z, "z")] {
            t.output(
                format!("{name}.{a}"),
                format!("translation of the body of {kind} {name} along {a}{frame}"),
                Output::GearTranslation(g, axis),
                Some("m"),
                Some("um"),
            );
        }
        t.output(format!("{name}.speed"), format!("speed of {kind} {name}"), Output::GearSpeed(g), Some("rad/s"), Some("rpm"));
    }
    for (c, clutch) in train.clutches.iter().enumerate() {
        t.output(
            format!("{}.torque", clutch.name),
            format!("torque clutch {} transmits from {} to {} (0 while open)", clutch.name, clutch.members[0], clutch.members[1]),
            Output::ClutchTorque(c),
            Some("N.m"),
            None,
        );
    }
    for (b, brake) in train.brakes.iter().enumerate() {
        t.output(
            format!("{}.torque", brake.name),
            format!("torque brake {} takes from {} to the housing (0 while open)", brake.name, brake.member),
            Output::BrakeTorque(b),
            Some("N.m"),
            None,
        );
    }
    for (b, beam) in train.beams.iter().enumerate() {
        t.output(format!("{}.angle", beam.name), "tilt of the balance beam".into(), Output::BeamTilt(b), Some("rad"), Some("deg"));
        t.output(format!("{}.z", beam.name), "axial translation of the balance beam".into(), Output::BeamTranslation(b), Some("m"), Some("um"));
    }
    for (s, stage) in train.stages.iter().enumerate() {
        t.output(
            format!("{}.load_sharing", stage.name),
            "load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far (seed 001 eq. 10-12)".into(),
            Output::StageLoadSharing(s),
            None,
            None,
        );
        t.output(
            format!("{}.load_sharing_period", stage.name),
            "N max(P_k) / sum max(P_k) over the last complete tooth period (seed 001 eq. 10)".into(),
            Output::StageLoadSharingPeriod(s),
            None,
            None,
        );
    }
    let assembly = crate::physics::assembly::Assembly::new(train).expect("the table is built for a validated train");
    let mode_count = crate::physics::modal::mode_count(&assembly);
    let part_names = train
        .gears
        .iter()
        .map(|g| g.name.as_str())
        .chain(train.ports.iter().map(|p| p.name.as_str()))
        .chain(train.beams.iter().map(|b| b.name.as_str()))
        .chain(train.planetary_sets.iter().map(|s| s.carrier.as_str()));
    let parts = part_names.enumerate().map(|(i, name)| format!("{} = {name}", i + 1)).collect::<Vec<_>>().join(", ");
    for i in 0..mode_count {
        let n = i + 1;
        t.calculated(
            format!("mode[{n}].frequency"),
            format!("natural frequency {n} of the mean-stiffness system (ascending, rigid-body modes left out)"),
            Calculated::ModeFrequency(i),
            Some("Hz"),
            None,
        );
        t.calculated(
            format!("mode[{n}].torsional"),
            format!("fraction of the kinetic energy of mode {n} in rotations"),
            Calculated::ModeTorsional(i),
            None,
            None,
        );
        t.calculated(
            format!("mode[{n}].lateral"),
            format!("fraction of the kinetic energy of mode {n} in lateral (x, y) translations"),
            Calculated::ModeLateral(i),
            None,
            None,
        );
        t.calculated(
            format!("mode[{n}].axial"),
            format!("fraction of the kinetic energy of mode {n} in axial translations and balance beams"),
            Calculated::ModeAxial(i),
            None,
            None,
        );
        t.calculated(
            format!("mode[{n}].mesh_strain"),
            format!("fraction of the strain energy of mode {n} in the tooth springs (mean stiffness)"),
            Calculated::ModeMeshStrain(i),
            None,
            None,
        );
        t.calculated(
            format!("mode[{n}].bearing_strain"),
            format!("fraction of the strain energy of mode {n} in the bearings (the rest is in shafts and beams)"),
            Calculated::ModeBearingStrain(i),
            None,
            None,
        );
        t.calculated(
            format!("mode[{n}].part"),
            format!("part with the largest share of the kinetic energy of mode {n}: {parts}"),
            Calculated::ModePart(i),
            None,
            None,
        );
        t.variables.last_mut().expect("pushed").make_integer();
    }
    for (g, gear) in train.gears.iter().enumerate() {
        t.calculated(format!("{}.base_radius", gear.name), "transverse base radius".into(), Calculated::GearBaseRadius(g), Some("m"), Some("mm"));
    }
    for (m, mesh) in train.meshes.iter().enumerate() {
        t.calculated(
            format!("{}.base_helix_angle", mesh.name),
            "helix angle at the base cylinder".into(),
            Calculated::MeshBaseHelixAngle(m),
            Some("rad"),
            Some("deg"),
        );
        t.calculated(format!("{}.contact_ratio", mesh.name), "total contact ratio eps_alpha + eps_beta".into(), Calculated::MeshContactRatio(m), None, None);
        t.calculated(
            format!("{}.transverse_contact_ratio", mesh.name),
            "transverse contact ratio eps_alpha".into(),
            Calculated::MeshTransverseContactRatio(m),
            None,
            None,
        );
        t.calculated(
            format!("{}.overlap_ratio", mesh.name),
            "overlap ratio eps_beta = b sin(beta) / (pi m_n)".into(),
            Calculated::MeshOverlapRatio(m),
            None,
            None,
        );
        t.calculated(
            format!("{}.working_pressure_angle", mesh.name),
            "transverse working pressure angle".into(),
            Calculated::MeshWorkingPressureAngle(m),
            Some("rad"),
            Some("deg"),
        );
        if mesh.k_mean.is_none() && mesh.waveform != Waveform::Table {
            t.calculated(
                format!("{}.k_mean", mesh.name),
                "mean normal-plane mesh stiffness from ISO 6336-1 (c_gamma_alpha b / cos^2 beta_b)".into(),
                Calculated::MeshMeanStiffness(m),
                Some("N/m"),
                None,
            );
        }
    }
    for (g, gear) in train.gears.iter().enumerate() {
        let n = &gear.name;
        t.parameter(train, format!("{n}.teeth"), "number of teeth".into(), Parameter::GearTeeth(g), None, None, Bound(3.0, 1e6));
        t.parameter(train, format!("{n}.normal_module"), "normal module".into(), Parameter::GearNormalModule(g), Some("m"), Some("mm"), POSITIVE);
        t.parameter(
            train,
            format!("{n}.normal_pressure_angle"),
            "normal pressure angle".into(),
            Parameter::GearNormalPressureAngle(g),
            Some("rad"),
            Some("deg"),
            Bound(5.0 / DEG, 45.0 / DEG),
        );
        t.parameter(
            train,
            format!("{n}.helix_angle"),
            "reference helix angle".into(),
            Parameter::GearHelixAngle(g),
            Some("rad"),
            Some("deg"),
            Bound(0.0, 60.0 / DEG),
        );
        t.parameter(train, format!("{n}.face_width"), "face width".into(), Parameter::GearFaceWidth(g), Some("m"), Some("mm"), POSITIVE);
        t.parameter(train, format!("{n}.profile_shift"), "profile shift coefficient".into(), Parameter::GearProfileShift(g), None, None, Bound(-1.5, 1.5));
        t.parameter(
            train,
            format!("{n}.addendum_coefficient"),
            "addendum coefficient".into(),
            Parameter::GearAddendumCoefficient(g),
            None,
            None,
            Bound(0.0, 2.0),
        );
        t.parameter(
            train,
            format!("{n}.dedendum_coefficient"),
            "basic-rack dedendum h_fP / m_n".into(),
            Parameter::GearDedendumCoefficient(g),
            None,
            None,
            Bound(0.5, 2.0),
        );
        t.parameter(train, format!("{n}.mass"), "mass of the gear's body".into(), Parameter::GearMass(g), Some("kg"), None, POSITIVE);
        t.parameter(train, format!("{n}.inertia"), "polar moment of inertia".into(), Parameter::GearInertia(g), Some("kg.m2"), None, POSITIVE);
    }
    for (b, bearing) in train.bearings.iter().enumerate() {
        let n = &bearing.name;
        for (axis, k, name) in [(Axis::X, bearing.kx, "kx"), (Axis::Y, bearing.ky, "ky"), (Axis::Z, bearing.kz, "kz")] {
            if k.is_some() {
                t.parameter(
                    train,
                    format!("{n}.{name}"),
                    format!("bearing stiffness along {}", &name[1..]),
                    Parameter::BearingStiffness(b, axis),
                    Some("N/m"),
                    None,
                    POSITIVE,
                );
            }
        }
        t.parameter(train, format!("{n}.damping_ratio"), "damping ratio of the bearing springs".into(), Parameter::BearingDampingRatio(b), None, None, RATIO);
    }
    for (s, shaft) in train.shafts.iter().enumerate() {
        let n = &shaft.name;
        t.parameter(train, format!("{n}.k"), "torsional stiffness".into(), Parameter::ShaftStiffness(s), Some("N.m/rad"), None, POSITIVE);
        t.parameter(train, format!("{n}.damping_ratio"), "damping ratio".into(), Parameter::ShaftDampingRatio(s), None, None, RATIO);
    }
    for (c, clutch) in train.clutches.iter().enumerate() {
        let n = &clutch.name;
        t.parameter(train, format!("{n}.k"), "torsional stiffness of the closed clutch".into(), Parameter::ClutchStiffness(c), Some("N.m/rad"), None, POSITIVE);
        t.parameter(train, format!("{n}.damping_ratio"), "damping ratio".into(), Parameter::ClutchDampingRatio(c), None, None, RATIO);
    }
    for (b, brake) in train.brakes.iter().enumerate() {
        let n = &brake.name;
        t.parameter(train, format!("{n}.k"), "torsional stiffness of the closed brake".into(), Parameter::BrakeStiffness(b), Some("N.m/rad"), None, POSITIVE);
        t.parameter(train, format!("{n}.damping_ratio"), "damping ratio".into(), Parameter::BrakeDampingRatio(b), None, None, RATIO);
    }
    for (s, set) in train.planetary_sets.iter().enumerate() {
        let (n, c) = (&set.name, &set.carrier);
        t.parameter(
            train,
            format!("{n}.pin_k"),
            "radial and tangential stiffness of each planet pin".into(),
            Parameter::PlanetPinStiffness(s),
            Some("N/m"),
            None,
            POSITIVE,
        );
        if set.pin_kz.is_some() {
            t.parameter(
                train,
                format!("{n}.pin_kz"),
                "axial stiffness of each planet pin".into(),
                Parameter::PlanetPinAxialStiffness(s),
                Some("N/m"),
                None,
                POSITIVE,
            );
        }
        t.parameter(train, format!("{n}.pin_damping_ratio"), "damping ratio of the pin springs".into(), Parameter::PlanetPinDampingRatio(s), None, None, RATIO);
        t.parameter(train, format!("{c}.mass"), "mass of the carrier".into(), Parameter::CarrierMass(s), Some("kg"), None, POSITIVE);
        t.parameter(
            train,
            format!("{c}.inertia"),
            "polar moment of inertia of the carrier".into(),
            Parameter::CarrierInertia(s),
            Some("kg.m2"),
            None,
            POSITIVE,
        );
    }
    for (m, mesh) in train.meshes.iter().enumerate() {
        let n = &mesh.name;
        if mesh.installation_angle_deg.is_expression() {
            t.calculated(
                format!("{n}.installation_angle"),
                "direction of the centre line from the driving gear to the driven one (from the design angles)".into(),
                Calculated::MeshInstallationAngle(m),
                Some("rad"),
                Some("deg"),
            );
        } else {
            t.parameter(
                train,
                format!("{n}.installation_angle"),
                "direction of the centre line from the driving gear to the driven one".into(),
                Parameter::MeshInstallationAngle(m),
                Some("rad"),
                Some("deg"),
                ANY,
            );
        }
        t.parameter(train, format!("{n}.center_distance"), "working centre distance".into(), Parameter::MeshCenterDistance(m), Some("m"), Some("mm"), POSITIVE);
        if mesh.k_mean.is_some() {
            t.parameter(train, format!("{n}.k_mean"), "mean normal-plane mesh stiffness".into(), Parameter::MeshMeanStiffness(m), Some("N/m"), None, POSITIVE);
        }
        if mesh.double_pair_ratio.is_some() {
            t.parameter(
                train,
                format!("{n}.double_pair_ratio"),
                "stiffness with one more tooth pair in contact over the stiffness without".into(),
                Parameter::MeshDoublePairRatio(m),
                None,
                None,
                Bound(1.0, 10.0),
            );
        }
        t.parameter(train, format!("{n}.k_scale"), "scale of the whole mesh stiffness".into(), Parameter::MeshStiffnessScale(m), None, None, POSITIVE);
        t.parameter(
            train,
            format!("{n}.ripple_scale"),
            "scale of the stiffness ripple about its mean".into(),
            Parameter::MeshRippleScale(m),
            None,
            None,
            Bound(0.0, 100.0),
        );
        t.parameter(
            train,
            format!("{n}.te_scale"),
            "scale of the static-TE variation about its mean".into(),
            Parameter::MeshTeScale(m),
            None,
            None,
            Bound(0.0, 100.0),
        );
        t.parameter(
            train,
            format!("{n}.te_amplitude"),
            "amplitude of the path error te_amplitude sin(2 pi phi + te_phase)".into(),
            Parameter::MeshTeAmplitude(m),
            Some("m"),
            Some("um"),
            Bound(0.0, 1e-2),
        );
        t.parameter(
            train,
            format!("{n}.te_phase"),
            "phase of the path error (2 pi = one mesh cycle)".into(),
            Parameter::MeshTePhase(m),
            Some("rad"),
            Some("deg"),
            ANY,
        );
        for i in 0..mesh.stiffness_cos.len() {
            t.parameter(
                train,
                format!("{n}.stiffness_cos[{}]", i + 1),
                format!("cosine amplitude of stiffness harmonic {}", i + 1),
                Parameter::MeshStiffnessCos(m, i),
                Some("N/m"),
                None,
                ANY,
            );
        }
        for i in 0..mesh.stiffness_sin.len() {
            t.parameter(
                train,
                format!("{n}.stiffness_sin[{}]", i + 1),
                format!("sine amplitude of stiffness harmonic {}", i + 1),
                Parameter::MeshStiffnessSin(m, i),
                Some("N/m"),
                None,
                ANY,
            );
        }
        t.parameter(train, format!("{n}.ste_mean"), "mean static transmission error".into(), Parameter::MeshSteMean(m), Some("m"), Some("um"), ANY);
        for i in 0..mesh.ste_cos.len() {
            t.parameter(
                train,
                format!("{n}.ste_cos[{}]", i + 1),
                format!("cosine amplitude of static TE harmonic {}", i + 1),
                Parameter::MeshSteCos(m, i),
                Some("m"),
                Some("um"),
                ANY,
            );
        }
        for i in 0..mesh.ste_sin.len() {
            t.parameter(
                train,
                format!("{n}.ste_sin[{}]", i + 1),
                format!("sine amplitude of static TE harmonic {}", i + 1),
                Parameter::MeshSteSin(m, i),
                Some("m"),
                Some("um"),
                ANY,
            );
        }
        t.parameter(train, format!("{n}.damping_ratio"), "mesh damping ratio".into(), Parameter::MeshDampingRatio(m), None, None, RATIO);
        t.parameter(
            train,
            format!("{n}.backlash"),
            "clearance between the flanks along the tooth normal (0: always in contact)".into(),
            Parameter::MeshBacklash(m),
            Some("m"),
            Some("um"),
            Bound(0.0, 1e-2),
        );
        if mesh.phase_deg.is_expression() {
            t.calculated(
                format!("{n}.phase"),
                "mesh phase offset (2 pi = one mesh cycle), from the design angles".into(),
                Calculated::MeshPhase(m),
                Some("rad"),
                Some("deg"),
            );
        } else {
            t.parameter(
                train,
                format!("{n}.phase"),
                "mesh phase offset (2 pi = one mesh cycle)".into(),
                Parameter::MeshPhase(m),
                Some("rad"),
                Some("deg"),
                ANY,
            );
        }
    }
    for (p, port) in train.ports.iter().enumerate() {
        let n = &port.name;
        if port.drive == Drive::Torque {
            t.parameter(train, format!("{n}.inertia"), "inertia of the port node".into(), Parameter::PortInertia(p), Some("kg.m2"), None, POSITIVE);
        }
        t.parameter(
            train,
            format!("{n}.shaft_k"),
            "torsional stiffness of the port shaft".into(),
            Parameter::PortShaftStiffness(p),
            Some("N.m/rad"),
            None,
            POSITIVE,
        );
        t.parameter(
            train,
            format!("{n}.shaft_damping_ratio"),
            "damping ratio of the port shaft".into(),
            Parameter::PortShaftDampingRatio(p),
            None,
            None,
            RATIO,
        );
    }
    for (i, p) in train.parameters.iter().enumerate() {
        let description = if p.description.is_empty() { "design angle".to_string() } else { p.description.clone() };
        t.parameter(train, p.name.clone(), description, Parameter::DesignAngle(i), Some("rad"), Some("deg"), ANY);
    }
    for (b, beam) in train.beams.iter().enumerate() {
        let n = &beam.name;
        t.parameter(train, format!("{n}.arm"), "distance from the pivot to each beam end".into(), Parameter::BeamArm(b), Some("m"), Some("mm"), POSITIVE);
        t.parameter(
            train,
            format!("{n}.k_a"),
            format!("axial spring from gear {}'s body to the beam", beam.gears[0]),
            Parameter::BeamStiffness(b, 0),
            Some("N/m"),
            None,
            POSITIVE,
        );
        t.parameter(
            train,
            format!("{n}.k_b"),
            format!("axial spring from gear {}'s body to the beam", beam.gears[1]),
            Parameter::BeamStiffness(b, 1),
            Some("N/m"),
            None,
            POSITIVE,
        );
        t.parameter(train, format!("{n}.k_pivot"), "axial stiffness of the beam pivot".into(), Parameter::BeamPivotStiffness(b), Some("N/m"), None, POSITIVE);
        t.parameter(train, format!("{n}.mass"), "beam mass".into(), Parameter::BeamMass(b), Some("kg"), None, POSITIVE);
        t.parameter(train, format!("{n}.inertia"), "beam tilt inertia".into(), Parameter::BeamInertia(b), Some("kg.m2"), None, POSITIVE);
        t.parameter(train, format!("{n}.damping_ratio"), "damping ratio of the beam springs".into(), Parameter::BeamDampingRatio(b), None, None, RATIO);
    }
    t.parameter(
        train,
        "solver.tolerance".into(),
        "relative tolerance of the error-controlled integrator".into(),
        Parameter::SolverTolerance,
        None,
        None,
        Bound(1e-14, 1e-2),
    );
    t.parameter(
        train,
        "solver.method".into(),
        "integration method: 1 Dormand-Prince 5(4) (explicit, the default), 2 TR-BDF2 (implicit, L-stable: for very stiff bearings)".into(),
        Parameter::SolverMethod,
        None,
        None,
        Bound(1.0, 2.0),
    );
    t.variables
}

fn harmonic(list: &[f64], i: usize) -> f64 {
    list.get(i).copied().unwrap_or(0.0)
}

/// A GUID derived from the interface (model name, every variable's name, type, causality,
/// variability and unit), so that it changes exactly when the interface does.
pub fn guid(train: &Train, variables: &[Variable]) -> String {
    let mut text = format!("{}\n", train.name);
    for v in variables {
        text += &format!("{}|{:?}|{:?}|{:?}|{:?}\n", v.name, v.value_type, v.causality, v.variability, v.unit);
    }
    // Two FNV-1a 64-bit hashes with different offset bases make 128 bits.
    let fnv = |offset: u64| text.bytes().fold(offset, |h, b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3));
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!("{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}", a >> 32, (a >> 16) & 0xffff, a & 0xffff, b >> 48, b & 0xffff_ffff_ffff)
}

/// The value of a parameter in SI units.
pub fn read_parameter(train: &Train, p: Parameter) -> f64 {
    match p {
        Parameter::GearTeeth(g) => train.gears[g].teeth as f64,
        Parameter::GearNormalModule(g) => train.gears[g].normal_module,
        Parameter::GearNormalPressureAngle(g) => train.gears[g].normal_pressure_angle_deg / DEG,
        Parameter::GearHelixAngle(g) => train.gears[g].helix_angle_deg / DEG,
        Parameter::GearFaceWidth(g) => train.gears[g].face_width,
        Parameter::GearProfileShift(g) => train.gears[g].profile_shift,
        Parameter::GearAddendumCoefficient(g) => train.gears[g].addendum_coefficient,
        Parameter::GearDedendumCoefficient(g) => train.gears[g].dedendum_coefficient,
        Parameter::GearMass(g) => geometry::mass(&train.gears[g]),
        Parameter::GearInertia(g) => geometry::inertia(&train.gears[g]),
        Parameter::BearingStiffness(b, axis) => {
            let bearing = &train.bearings[b];
            [bearing.kx, bearing.ky, bearing.kz][axis as usize].unwrap_or(0.0)
        }
        Parameter::BearingDampingRatio(b) => train.bearings[b].damping_ratio,
        Parameter::ShaftStiffness(s) => train.shafts[s].k,
        Parameter::ShaftDampingRatio(s) => train.shafts[s].damping_ratio,
        Parameter::ClutchStiffness(c) => train.clutches[c].k,
        Parameter::ClutchDampingRatio(c) => train.clutches[c].damping_ratio,
        Parameter::BrakeStiffness(b) => train.brakes[b].k,
        Parameter::BrakeDampingRatio(b) => train.brakes[b].damping_ratio,
        Parameter::PlanetPinStiffness(s) => train.planetary_sets[s].pin_k,
        Parameter::PlanetPinAxialStiffness(s) => train.planetary_sets[s].pin_kz.unwrap_or(0.0),
        Parameter::PlanetPinDampingRatio(s) => train.planetary_sets[s].pin_damping_ratio,
        Parameter::CarrierMass(s) => train.planetary_sets[s].carrier_mass,
        Parameter::CarrierInertia(s) => train.planetary_sets[s].carrier_inertia,
        Parameter::MeshInstallationAngle(m) => train.degrees(&train.meshes[m].installation_angle_deg).expect("validated") / DEG,
        Parameter::DesignAngle(i) => train.parameters[i].value_deg / DEG,
        Parameter::BeamArm(b) => train.beams[b].arm,
        Parameter::BeamStiffness(b, 0) => train.beams[b].k_a,
        Parameter::BeamStiffness(b, _) => train.beams[b].k_b,
        Parameter::BeamPivotStiffness(b) => train.beams[b].k_pivot,
        Parameter::BeamMass(b) => train.beams[b].mass,
        Parameter::BeamInertia(b) => train.beams[b].inertia,
        Parameter::BeamDampingRatio(b) => train.beams[b].damping_ratio,
        Parameter::MeshCenterDistance(m) => mesh_geometry(train, m).center_distance,
        Parameter::MeshMeanStiffness(m) => train.meshes[m].k_mean.unwrap_or(0.0),
        Parameter::MeshDoublePairRatio(m) => train.meshes[m].double_pair_ratio.unwrap_or(0.0),
        Parameter::MeshStiffnessScale(m) => train.meshes[m].k_scale,
        Parameter::MeshRippleScale(m) => train.meshes[m].ripple_scale,
        Parameter::MeshTeScale(m) => train.meshes[m].te_scale,
        Parameter::MeshTeAmplitude(m) => train.meshes[m].te_amplitude,
        Parameter::MeshTePhase(m) => train.meshes[m].te_phase_deg / DEG,
        Parameter::MeshStiffnessCos(m, i) => harmonic(&train.meshes[m].stiffness_cos, i),
        Parameter::MeshStiffnessSin(m, i) => harmonic(&train.meshes[m].stiffness_sin, i),
        Parameter::MeshSteMean(m) => train.meshes[m].ste_mean,
        Parameter::MeshSteCos(m, i) => harmonic(&train.meshes[m].ste_cos, i),
        Parameter::MeshSteSin(m, i) => harmonic(&train.meshes[m].ste_sin, i),
        Parameter::MeshDampingRatio(m) => train.meshes[m].damping_ratio,
        Parameter::MeshBacklash(m) => train.meshes[m].backlash,
        Parameter::MeshPhase(m) => train.degrees(&train.meshes[m].phase_deg).expect("validated") / DEG,
        Parameter::PortInertia(p) => train.ports[p].inertia.unwrap_or(0.0),
        Parameter::PortShaftStiffness(p) => train.ports[p].shaft_k,
        Parameter::PortShaftDampingRatio(p) => train.ports[p].shaft_damping_ratio,
        Parameter::SolverTolerance => train.solver.tolerance,
        Parameter::SolverMethod => train.solver.method.number(),
    }
}

/// Writes a parameter given in SI units into the train.
pub fn write_parameter(train: &mut Train, p: Parameter, value: f64) {
    match p {
        Parameter::GearTeeth(g) => train.gears[g].teeth = value as u32,
        Parameter::GearNormalModule(g) => train.gears[g].normal_module = value,
        Parameter::GearNormalPressureAngle(g) => train.gears[g].normal_pressure_angle_deg = value * DEG,
        Parameter::GearHelixAngle(g) => train.gears[g].helix_angle_deg = value * DEG,
        Parameter::GearFaceWidth(g) => train.gears[g].face_width = value,
        Parameter::GearProfileShift(g) => train.gears[g].profile_shift = value,
        Parameter::GearAddendumCoefficient(g) => train.gears[g].addendum_coefficient = value,
        Parameter::GearDedendumCoefficient(g) => train.gears[g].dedendum_coefficient = value,
        Parameter::GearMass(g) => train.gears[g].mass = Some(value),
        Parameter::GearInertia(g) => train.gears[g].inertia = Some(value),
        Parameter::BearingStiffness(b, axis) => {
            let bearing = &mut train.bearings[b];
            *[&mut bearing.kx, &mut bearing.ky, &mut bearing.kz][axis as usize] = Some(value);
        }
        Parameter::BearingDampingRatio(b) => train.bearings[b].damping_ratio = value,
        Parameter::ShaftStiffness(s) => train.shafts[s].k = value,
        Parameter::ShaftDampingRatio(s) => train.shafts[s].damping_ratio = value,
        Parameter::ClutchStiffness(c) => train.clutches[c].k = value,
        Parameter::ClutchDampingRatio(c) => train.clutches[c].damping_ratio = value,
        Parameter::BrakeStiffness(b) => train.brakes[b].k = value,
        Parameter::BrakeDampingRatio(b) => train.brakes[b].damping_ratio = value,
        Parameter::PlanetPinStiffness(s) => train.planetary_sets[s].pin_k = value,
        Parameter::PlanetPinAxialStiffness(s) => train.planetary_sets[s].pin_kz = Some(value),
        Parameter::PlanetPinDampingRatio(s) => train.planetary_sets[s].pin_damping_ratio = value,
        Parameter::CarrierMass(s) => train.planetary_sets[s].carrier_mass = value,
        Parameter::CarrierInertia(s) => train.planetary_sets[s].carrier_inertia = value,
        Parameter::MeshInstallationAngle(m) => train.meshes[m].installation_angle_deg = Angle::Value(value * DEG),
        Parameter::DesignAngle(i) => train.parameters[i].value_deg = value * DEG,
        Parameter::BeamArm(b) => train.beams[b].arm = value,
        Parameter::BeamStiffness(b, 0) => train.beams[b].k_a = value,
        Parameter::BeamStiffness(b, _) => train.beams[b].k_b = value,
        Parameter::BeamPivotStiffness(b) => train.beams[b].k_pivot = value,
        Parameter::BeamMass(b) => train.beams[b].mass = value,
        Parameter::BeamInertia(b) => train.beams[b].inertia = value,
        Parameter::BeamDampingRatio(b) => train.beams[b].damping_ratio = value,
        Parameter::MeshCenterDistance(m) => train.meshes[m].center_distance = Some(value),
        Parameter::MeshMeanStiffness(m) => train.meshes[m].k_mean = Some(value),
        Parameter::MeshDoublePairRatio(m) => train.meshes[m].double_pair_ratio = Some(value),
        Parameter::MeshStiffnessScale(m) => train.meshes[m].k_scale = value,
        Parameter::MeshRippleScale(m) => train.meshes[m].ripple_scale = value,
        Parameter::MeshTeScale(m) => train.meshes[m].te_scale = value,
        Parameter::MeshTeAmplitude(m) => train.meshes[m].te_amplitude = value,
        Parameter::MeshTePhase(m) => train.meshes[m].te_phase_deg = value * DEG,
        Parameter::MeshStiffnessCos(m, i) => train.meshes[m].stiffness_cos[i] = value,
        Parameter::MeshStiffnessSin(m, i) => train.meshes[m].stiffness_sin[i] = value,
        Parameter::MeshSteMean(m) => train.meshes[m].ste_mean = value,
        Parameter::MeshSteCos(m, i) => train.meshes[m].ste_cos[i] = value,
        Parameter::MeshSteSin(m, i) => train.meshes[m].ste_sin[i] = value,
        Parameter::MeshDampingRatio(m) => train.meshes[m].damping_ratio = value,
        Parameter::MeshBacklash(m) => train.meshes[m].backlash = value,
        Parameter::MeshPhase(m) => train.meshes[m].phase_deg = Angle::Value(value * DEG),
        Parameter::PortInertia(p) => train.ports[p].inertia = Some(value),
        Parameter::PortShaftStiffness(p) => train.ports[p].shaft_k = value,
        Parameter::PortShaftDampingRatio(p) => train.ports[p].shaft_damping_ratio = value,
        Parameter::SolverTolerance => train.solver.tolerance = value,
        Parameter::SolverMethod => train.solver.method = crate::solver::Method::from_number(value).expect("the bound admits 1 and 2 only"),
    }
}

fn mesh_gears(train: &Train, m: usize) -> (&crate::train::Gear, &crate::train::Gear) {
    let mesh = &train.meshes[m];
    (&train.gears[train.gear_index(&mesh.gears[0]).expect("validated")], &train.gears[train.gear_index(&mesh.gears[1]).expect("validated")])
}

fn mesh_geometry(train: &Train, m: usize) -> MeshGeometry {
    let (a, b) = mesh_gears(train, m);
    MeshGeometry::new(a, b, train.meshes[m].center_distance).expect("validated")
}

/// The calculated parameters of a built model.
pub fn calculated_value(train: &Train, sim: &crate::simulation::Simulation, c: Calculated) -> f64 {
    match c {
        Calculated::ModeFrequency(i) => sim.modes[i].frequency,
        Calculated::ModeTorsional(i) => sim.mode_energies[i].torsional,
        Calculated::ModeLateral(i) => sim.mode_energies[i].lateral,
        Calculated::ModeAxial(i) => sim.mode_energies[i].axial,
        Calculated::ModeMeshStrain(i) => sim.mode_energies[i].mesh_strain,
        Calculated::ModeBearingStrain(i) => sim.mode_energies[i].bearing_strain,
        Calculated::ModePart(i) => (sim.mode_energies[i].dominant_part() + 1) as f64,
        Calculated::GearBaseRadius(g) => geometry::base_radius(&train.gears[g]),
        Calculated::MeshBaseHelixAngle(m) => mesh_geometry(train, m).base_helix_angle,
        Calculated::MeshContactRatio(m) => mesh_geometry(train, m).contact_ratio(),
        Calculated::MeshTransverseContactRatio(m) => mesh_geometry(train, m).transverse_contact_ratio,
        Calculated::MeshOverlapRatio(m) => mesh_geometry(train, m).overlap_ratio,
        Calculated::MeshWorkingPressureAngle(m) => mesh_geometry(train, m).working_pressure_angle,
        Calculated::MeshInstallationAngle(m) => train.degrees(&train.meshes[m].installation_angle_deg).expect("validated") / DEG,
        Calculated::MeshPhase(m) => train.degrees(&train.meshes[m].phase_deg).expect("validated") / DEG,
        Calculated::MeshMeanStiffness(m) => {
            let (a, b) = mesh_gears(train, m);
            crate::physics::stiffness::mean_mesh_stiffness(a, b, &mesh_geometry(train, m))
        }
    }
}
