//! Checks of a gear-train description as a whole. Every refusal names the entry, the
//! quantity and the bound it broke, so that the same text serves a file's author and an FMU
//! user who set a parameter.

use super::{Angle, Drive, TableTe, Train, Waveform};
use crate::physics::{excitation::MeshExcitation, geometry::MeshGeometry, kinematics::Kinematics, stiffness::mean_mesh_stiffness};
use std::fmt;

#[derive(Debug, Clone, PartialEq)]
pub enum TrainError {
    Io { file: String, message: String },
    Syntax { file: String, message: String },
    Invalid { file: Option<String>, entry: String, message: String },
}

impl TrainError {
    pub fn invalid(entry: impl Into<String>, message: impl Into<String>) -> TrainError {
        TrainError::Invalid { file: None, entry: entry.into(), message: message.into() }
    }

    /// Attaches the file name to an error found after parsing.
    pub fn in_file(self, origin: &str) -> TrainError {
        match self {
            TrainError::Invalid { entry, message, .. } => TrainError::Invalid { file: Some(origin.to_string()), entry, message },
            other => other,
        }
    }
}

impl fmt::Display for TrainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TrainError::Io { file, message } => write!(f, "{file}: cannot read: {message}"),
            TrainError::Syntax { file, message } => write!(f, "{file}: {}", message.trim_end()),
            TrainError::Invalid { file: Some(file), entry, message } => {
                write!(f, "{file}: {entry}: {message}")
            }
            TrainError::Invalid { file: None, entry, message } => write!(f, "{entry}: {message}"),
        }
    }
}

impl std::error::Error for TrainError {}

/// Names that would collide with the FMU's own structured names.
const RESERVED_NAMES: [&str; 2] = ["mode", "solver"];

fn check_positive(entry: &str, quantity: &str, value: f64) -> Result<(), TrainError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(TrainError::invalid(entry, format!("{quantity} = {value} must be finite and > 0")))
    }
}

fn check_range(entry: &str, quantity: &str, value: f64, lo: f64, hi: f64) -> Result<(), TrainError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(TrainError::invalid(entry, format!("{quantity} = {value} must lie in [{lo}, {hi}]")))
    }
}

fn check_finite(entry: &str, quantity: &str, value: f64) -> Result<(), TrainError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(TrainError::invalid(entry, format!("{quantity} = {value} must be finite")))
    }
}

fn check_name(kind: &str, name: &str, seen: &mut Vec<String>) -> Result<(), TrainError> {
    let entry = format!("{kind} '{name}'");
    let valid = !name.is_empty() && name.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !valid {
        return Err(TrainError::invalid(entry, "a name must start with a letter and hold only letters, digits and '_'"));
    }
    if RESERVED_NAMES.contains(&name) {
        return Err(TrainError::invalid(entry, format!("the name '{name}' is reserved")));
    }
    if seen.iter().any(|s| s == name) {
        return Err(TrainError::invalid(
            entry,
            "the name is used twice (names are unique across gears, bearings, shafts, clutches, brakes, meshes, ports, planetary sets and carriers)",
        ));
    }
    seen.push(name.to_string());
    Ok(())
}

impl Train {
    /// Checks the description as a whole: names and references, signs and ranges of every
    /// number, geometry of every mesh (contact ratio of at least 1) and the kinematics
    /// (a connected train whose meshes agree on every speed ratio and sense of rotation).
    pub fn validate(&self) -> Result<(), TrainError> {
        let mut seen = Vec::new();
        check_name("model", &self.name, &mut Vec::new())?;
        let e = &self.experiment;
        check_finite("experiment", "start_time", e.start_time)?;
        if !(e.stop_time.is_finite() && e.stop_time > e.start_time) {
            return Err(TrainError::invalid("experiment", format!("stop_time = {} must be finite and > start_time = {}", e.stop_time, e.start_time)));
        }
        check_positive("experiment", "step_size", e.step_size)?;
        check_range("solver", "tolerance", self.solver.tolerance, 1e-14, 1e-2)?;

        for p in &self.parameters {
            check_name("parameter", &p.name, &mut seen)?;
            check_finite(&format!("parameter '{}'", p.name), "value_deg", p.value_deg)?;
        }
        if self.gears.is_empty() {
            return Err(TrainError::invalid("gear", "a train needs at least one gear"));
        }
        self.validate_planetary_sets(&mut seen)?;
        for g in &self.gears {
            // A planet's name is the set's name with ".planet[n]".
            if g.planet_of.is_none() {
                check_name("gear", &g.name, &mut seen)?;
            }
            let entry = format!("gear '{}'", g.name);
            if g.teeth < 3 {
                return Err(TrainError::invalid(&entry, format!("teeth = {} must be >= 3", g.teeth)));
            }
            check_positive(&entry, "normal_module", g.normal_module)?;
            check_range(&entry, "normal_pressure_angle_deg", g.normal_pressure_angle_deg, 5.0, 45.0)?;
            check_range(&entry, "helix_angle_deg", g.helix_angle_deg, 0.0, 60.0)?;
            if g.helix_angle_deg > 0.0 && g.hand.is_none() {
                return Err(TrainError::invalid(&entry, "a helical gear needs hand = \"right\" or \"left\""));
            }
            check_positive(&entry, "face_width", g.face_width)?;
            if let Some(body) = &g.body {
                check_name("body", body, &mut Vec::new()).map_err(|_| {
                    TrainError::invalid(&entry, format!("body = \"{body}\": a name must start with a letter and hold only letters, digits and '_'"))
                })?;
            }
            check_range(&entry, "profile_shift", g.profile_shift, -1.5, 1.5)?;
            check_range(&entry, "addendum_coefficient", g.addendum_coefficient, 0.0, 2.0)?;
            check_range(&entry, "dedendum_coefficient", g.dedendum_coefficient, 0.5, 2.0)?;
            for (quantity, value) in [("web_width", g.web_width), ("rim_thickness", g.rim_thickness)] {
                if let Some(v) = value {
                    check_positive(&entry, quantity, v)?;
                }
            }
            if g.web_width.is_some() != g.rim_thickness.is_some() {
                return Err(TrainError::invalid(&entry, "web_width and rim_thickness describe a webbed blank together: give both or neither"));
            }
            check_finite(&entry, "bore_diameter", g.bore_diameter)?;
            let pitch_diameter = crate::physics::geometry::reference_diameter(g);
            if g.bore_diameter < 0.0 || g.bore_diameter >= pitch_diameter {
                return Err(TrainError::invalid(
                    &entry,
                    format!("bore_diameter = {} must lie in [0, {pitch_diameter}) (the reference diameter)", g.bore_diameter),
                ));
            }
            if let Some(m) = g.mass {
                check_positive(&entry, "mass", m)?;
            }
            if let Some(j) = g.inertia {
                check_positive(&entry, "inertia", j)?;
            }
            if let Some(axis) = g.axis_deg {
                check_finite(&entry, "axis_deg", axis)?;
                if g.face.is_some() {
                    return Err(TrainError::invalid(&entry, "a face gear turns about global z: give it face or axis_deg, not both"));
                }
            }
        }
        // One body turns about one axis: its gears share the axis of rotation.
        for (i, g) in self.gears.iter().enumerate() {
            if let Some(other) = self.gears[..i].iter().enumerate().find(|&(j, o)| self.body_of(j) == self.body_of(i) && o.axis_deg != g.axis_deg) {
                return Err(TrainError::invalid(
                    format!("gear '{}'", g.name),
                    format!(
                        "it shares body '{}' with gear '{}' but not its axis ({} against {}): a body turns about one axis",
                        self.body_of(i),
                        other.1.name,
                        axis_text(g.axis_deg),
                        axis_text(other.1.axis_deg)
                    ),
                ));
            }
        }
        for b in &self.bearings {
            check_name("bearing", &b.name, &mut seen)?;
            let entry = format!("bearing '{}'", b.name);
            self.expect_member(&entry, &b.gear)?;
            if self.gear_index(&b.gear).is_some_and(|g| self.gears[g].planet_of.is_some()) {
                return Err(TrainError::invalid(&entry, format!("gear '{}' is a planet: its planetary set's pin_k holds it", b.gear)));
            }
            for (quantity, k) in [("kx", b.kx), ("ky", b.ky), ("kz", b.kz)] {
                if let Some(k) = k {
                    check_positive(&entry, quantity, k)?;
                }
            }
            check_range(&entry, "damping_ratio", b.damping_ratio, 0.0, 1.0)?;
        }
        for s in &self.shafts {
            check_name("shaft", &s.name, &mut seen)?;
            let entry = format!("shaft '{}'", s.name);
            self.expect_member(&entry, &s.gears[0])?;
            self.expect_member(&entry, &s.gears[1])?;
            if s.gears[0] == s.gears[1] {
                return Err(TrainError::invalid(&entry, "a shaft connects two different gears"));
            }
            if self.member_axis(&s.gears[0]) != self.member_axis(&s.gears[1]) {
                return Err(TrainError::invalid(
                    &entry,
                    format!("gears '{}' and '{}' turn about different axes (axis_deg): a shaft joins coaxial gears", s.gears[0], s.gears[1]),
                ));
            }
            check_positive(&entry, "k", s.k)?;
            check_range(&entry, "damping_ratio", s.damping_ratio, 0.0, 1.0)?;
        }
        for c in &self.clutches {
            check_name("clutch", &c.name, &mut seen)?;
            let entry = format!("clutch '{}'", c.name);
            self.expect_member(&entry, &c.members[0])?;
            self.expect_member(&entry, &c.members[1])?;
            if c.members[0] == c.members[1] {
                return Err(TrainError::invalid(&entry, "a clutch connects two different members"));
            }
            if self.member_axis(&c.members[0]) != self.member_axis(&c.members[1]) {
                return Err(TrainError::invalid(
                    &entry,
                    format!("members '{}' and '{}' turn about different axes (axis_deg): a clutch joins coaxial members", c.members[0], c.members[1]),
                ));
            }
            check_positive(&entry, "k", c.k)?;
            check_range(&entry, "damping_ratio", c.damping_ratio, 0.0, 1.0)?;
        }
        for b in &self.brakes {
            check_name("brake", &b.name, &mut seen)?;
            let entry = format!("brake '{}'", b.name);
            self.expect_member(&entry, &b.member)?;
            check_positive(&entry, "k", b.k)?;
            check_range(&entry, "damping_ratio", b.damping_ratio, 0.0, 1.0)?;
        }
        for m in &self.meshes {
            if m.planet_of.is_none() {
                check_name("mesh", &m.name, &mut seen)?;
            }
            let entry = format!("mesh '{}'", m.name);
            self.expect_gear(&entry, &m.gears[0])?;
            self.expect_gear(&entry, &m.gears[1])?;
            if m.gears[0] == m.gears[1] {
                return Err(TrainError::invalid(&entry, "a mesh connects two different gears"));
            }
            for (quantity, angle) in [("installation_angle_deg", &m.installation_angle_deg), ("phase_deg", &m.phase_deg)] {
                self.degrees(angle).map_err(|e| TrainError::invalid(&entry, format!("{quantity} {e}")))?;
            }
            if let Some(a) = m.center_distance {
                check_positive(&entry, "center_distance", a)?;
            }
            match (m.k_mean, m.waveform) {
                (Some(_), Waveform::Table) => {
                    return Err(TrainError::invalid(&entry, "k_mean does not apply to waveform = \"table\": the table gives the stiffness"))
                }
                (Some(k), _) => check_positive(&entry, "k_mean", k)?,
                (None, _) => {}
            }
            if m.waveform != Waveform::Fourier && !(m.stiffness_cos.is_empty() && m.stiffness_sin.is_empty()) {
                return Err(TrainError::invalid(&entry, "stiffness_cos and stiffness_sin apply to waveform = \"fourier\" only"));
            }
            match (m.double_pair_ratio, m.waveform) {
                (Some(r), Waveform::Rectangular) => check_range(&entry, "double_pair_ratio", r, 1.0, 10.0)?,
                (Some(_), _) => return Err(TrainError::invalid(&entry, "double_pair_ratio applies to waveform = \"rectangular\" only")),
                (None, _) => {}
            }
            match (&m.table, m.waveform) {
                (Some(_), Waveform::Table) => {
                    let Some(table) = &m.table_data else {
                        return Err(TrainError::invalid(&entry, "the table file was not read (a gear-train file with tables is read from disk)"));
                    };
                    if m.table_te == TableTe::Loaded && table.torques.is_none() {
                        return Err(TrainError::invalid(
                            &entry,
                            format!("table_te = \"loaded\" needs the torque of the table: a torque column in {}", table.file),
                        ));
                    }
                    if !(m.ste_mean == 0.0 && m.ste_cos.is_empty() && m.ste_sin.is_empty()) {
                        return Err(TrainError::invalid(
                            &entry,
                            "ste_mean, ste_cos and ste_sin do not apply to waveform = \"table\": the table gives the static TE (te_amplitude adds an error)",
                        ));
                    }
                }
                (None, Waveform::Table) => return Err(TrainError::invalid(&entry, "waveform = \"table\" needs table = \"<file>.csv\"")),
                (Some(_), _) => return Err(TrainError::invalid(&entry, "table applies to waveform = \"table\" only")),
                (None, _) => {}
            }
            check_positive(&entry, "k_scale", m.k_scale)?;
            check_range(&entry, "ripple_scale", m.ripple_scale, 0.0, 100.0)?;
            check_range(&entry, "te_scale", m.te_scale, 0.0, 100.0)?;
            check_range(&entry, "te_amplitude", m.te_amplitude, 0.0, 1e-2)?;
            check_finite(&entry, "te_phase_deg", m.te_phase_deg)?;
            for (quantity, list) in [("stiffness_cos", &m.stiffness_cos), ("stiffness_sin", &m.stiffness_sin), ("ste_cos", &m.ste_cos), ("ste_sin", &m.ste_sin)]
            {
                for (n, v) in list.iter().enumerate() {
                    check_finite(&entry, &format!("{quantity}[{}]", n + 1), *v)?;
                }
            }
            check_finite(&entry, "ste_mean", m.ste_mean)?;
            check_range(&entry, "damping_ratio", m.damping_ratio, 0.0, 1.0)?;
            check_range(&entry, "backlash", m.backlash, 0.0, 1e-2)?;
            let a = &self.gears[self.gear_index(&m.gears[0]).unwrap()];
            let b = &self.gears[self.gear_index(&m.gears[1]).unwrap()];
            let geometry = MeshGeometry::new(a, b, m.center_distance).map_err(|message| TrainError::invalid(&entry, message))?;
            if b.face.is_some() {
                let psi = self.degrees(&m.installation_angle_deg).expect("checked");
                let axis = a.axis_deg.expect("a face-gear mesh has a pinion axis");
                if (psi - axis).to_radians().sin().abs() > 1e-9 {
                    return Err(TrainError::invalid(
                        &entry,
                        format!("installation_angle_deg = {psi} must lie along the pinion's axis_deg = {axis} (or opposite): the face gear's axis meets the pinion's"),
                    ));
                }
                if m.k_mean.is_none() || m.waveform == Waveform::ContactLines {
                    return Err(TrainError::invalid(
                        &entry,
                        "a face-gear mesh needs k_mean (ISO 6336-1 does not cover face gears) and a fourier, rectangular or table waveform",
                    ));
                }
            }
            let k_mean = m.k_mean.unwrap_or_else(|| mean_mesh_stiffness(a, b, &geometry));
            let excitation = MeshExcitation::new(m, &geometry, k_mean, 0.0);
            let k_min = excitation.minimum_stiffness();
            if k_min <= 0.0 {
                return Err(TrainError::invalid(&entry, format!("the stiffness waveform reaches {k_min:.4e} N/m; it must stay > 0 over the mesh cycle (the ripple must stay below the mean stiffness {:.4e} N/m)", excitation.mean_stiffness())));
            }
        }
        if self.ports.is_empty() {
            return Err(TrainError::invalid("port", "a train needs at least one port"));
        }
        for p in &self.ports {
            check_name("port", &p.name, &mut seen)?;
            let entry = format!("port '{}'", p.name);
            self.expect_member(&entry, &p.gear)?;
            check_finite(&entry, "speed_rpm", p.speed_rpm)?;
            check_finite(&entry, "torque", p.torque)?;
            check_positive(&entry, "shaft_k", p.shaft_k)?;
            check_range(&entry, "shaft_damping_ratio", p.shaft_damping_ratio, 0.0, 1.0)?;
            match (p.drive, p.inertia) {
                (Drive::Torque, Some(j)) => check_positive(&entry, "inertia", j)?,
                (Drive::Torque, None) => return Err(TrainError::invalid(&entry, "a torque-driven port needs the inertia of its port node")),
                (Drive::Speed, Some(_)) => return Err(TrainError::invalid(&entry, "a speed-driven port has a prescribed motion: its node takes no inertia")),
                (Drive::Speed, None) => {}
            }
        }
        for b in &self.beams {
            check_name("beam", &b.name, &mut seen)?;
            let entry = format!("beam '{}'", b.name);
            self.expect_gear(&entry, &b.gears[0])?;
            self.expect_gear(&entry, &b.gears[1])?;
            let bodies = [0, 1].map(|i| self.body_of(self.gear_index(&b.gears[i]).expect("checked")));
            if bodies[0] == bodies[1] {
                return Err(TrainError::invalid(&entry, format!("gears '{}' and '{}' are on one body; a beam couples two bodies", b.gears[0], b.gears[1])));
            }
            for (quantity, value) in [("arm", b.arm), ("k_a", b.k_a), ("k_b", b.k_b), ("k_pivot", b.k_pivot), ("mass", b.mass), ("inertia", b.inertia)] {
                check_positive(&entry, quantity, value)?;
            }
            check_range(&entry, "damping_ratio", b.damping_ratio, 0.0, 1.0)?;
        }
        let kinematics = Kinematics::new(self)?;
        for s in &self.stages {
            if !s.generated {
                check_name("stage", &s.name, &mut seen)?;
            }
            let entry = format!("stage '{}'", s.name);
            if s.meshes.len() < 2 {
                return Err(TrainError::invalid(&entry, "a stage shares its load between at least two meshes"));
            }
            let mut frequency = None;
            for name in &s.meshes {
                let m = self.mesh_index(name).ok_or_else(|| {
                    let known: Vec<&str> = self.meshes.iter().map(|m| m.name.as_str()).collect();
                    TrainError::invalid(&entry, format!("unknown mesh '{name}' (meshes: {})", known.join(", ")))
                })?;
                // Mesh cycles per reference revolution: the meshes of a stage share their tooth period.
                let f = 2.0 * std::f64::consts::PI * kinematics.mesh_cycles_per_radian(self, m);
                match frequency {
                    None => frequency = Some(f),
                    Some(f0) if (f - f0).abs() > 1e-9 * f0 => {
                        return Err(TrainError::invalid(&entry, format!("mesh '{name}' meshes {f} times per reference revolution, the stage's first mesh {f0}: the meshes of a stage share one tooth period")));
                    }
                    _ => {}
                }
            }
        }
        // What only the assembled model shows: one carrier radius per planet, and the bodies
        // that translate in a turning carrier frame held isotropically and nowhere else.
        crate::physics::assembly::Assembly::new(self)?;
        Ok(())
    }

    /// The sets' own entries: names, the sun and ring they name, their numbers, the templates
    /// of planet and meshes, and whether the planets can be assembled equally spaced.
    fn validate_planetary_sets(&self, seen: &mut Vec<String>) -> Result<(), TrainError> {
        for set in &self.planetary_sets {
            check_name("planetary set", &set.name, seen)?;
            check_name("carrier", &set.carrier, seen)?;
            let entry = format!("planetary set '{}'", set.name);
            self.expect_gear(&entry, &set.sun)?;
            self.expect_gear(&entry, &set.ring)?;
            let (sun, ring) = (&self.gears[self.gear_index(&set.sun).expect("checked")], &self.gears[self.gear_index(&set.ring).expect("checked")]);
            if sun.internal || sun.planet_of.is_some() {
                return Err(TrainError::invalid(&entry, format!("sun = \"{}\" must be an external gear of the train, not a ring or a planet", set.sun)));
            }
            if !ring.internal {
                return Err(TrainError::invalid(&entry, format!("ring = \"{}\" must be an internal gear (internal = true)", set.ring)));
            }
            if !(1..=64).contains(&set.planets) {
                return Err(TrainError::invalid(&entry, format!("planets = {} must lie in [1, 64]", set.planets)));
            }
            // Equal spacing: every planet meets sun and ring teeth alike when (z_s + z_r) / N is
            // a whole number (the assembly condition of a simple planetary set).
            let teeth_sum = sun.teeth + ring.teeth;
            if teeth_sum % set.planets != 0 {
                return Err(TrainError::invalid(
                    &entry,
                    format!(
                        "{} planets cannot be assembled equally spaced: (z_sun + z_ring) / N = ({} + {}) / {} = {:.3} must be a whole number",
                        set.planets,
                        sun.teeth,
                        ring.teeth,
                        set.planets,
                        teeth_sum as f64 / set.planets as f64
                    ),
                ));
            }
            let p = &set.planet;
            if !p.name.is_empty() || p.body.is_some() || p.internal || p.face.is_some() || p.axis_deg.is_some() {
                return Err(TrainError::invalid(
                    &entry,
                    "planet takes the keys of an external cylindrical [[gear]] without name, body, face and axis_deg: the set names its planets",
                ));
            }
            for (kind, m) in [("sun_mesh", &set.sun_mesh), ("ring_mesh", &set.ring_mesh)] {
                if !m.name.is_empty() || m.gears.iter().any(|g| !g.is_empty()) || m.center_distance.is_some() || m.installation_angle_deg != Angle::Value(0.0) {
                    return Err(TrainError::invalid(
                        &entry,
                        format!(
                            "{kind} takes the keys of a [[mesh]] without name, gears, installation_angle_deg and center_distance: the set places its planets"
                        ),
                    ));
                }
            }
            for (quantity, value) in [("carrier_mass", set.carrier_mass), ("carrier_inertia", set.carrier_inertia), ("pin_k", set.pin_k)] {
                check_positive(&entry, quantity, value)?;
            }
            if let Some(kz) = set.pin_kz {
                check_positive(&entry, "pin_kz", kz)?;
            }
            check_range(&entry, "pin_damping_ratio", set.pin_damping_ratio, 0.0, 1.0)?;
        }
        Ok(())
    }

    fn expect_member(&self, entry: &str, member: &str) -> Result<(), TrainError> {
        if self.member_index(member).is_some() {
            Ok(())
        } else {
            let known: Vec<&str> = (0..self.member_count()).map(|m| self.member_name(m)).collect();
            Err(TrainError::invalid(entry, format!("unknown gear or carrier '{member}' (members: {})", known.join(", "))))
        }
    }

    fn expect_gear(&self, entry: &str, gear: &str) -> Result<(), TrainError> {
        if self.gear_index(gear).is_some() {
            Ok(())
        } else {
            let known: Vec<&str> = self.gears.iter().map(|g| g.name.as_str()).collect();
            Err(TrainError::invalid(entry, format!("unknown gear '{gear}' (gears: {})", known.join(", "))))
        }
    }
}

/// A gear's axis for messages: `axis_deg = a` in the plane, or global z.
fn axis_text(axis_deg: Option<f64>) -> String {
    axis_deg.map_or("global z".to_string(), |a| format!("axis_deg = {a}"))
}
