//! From a gear-train file to the typed model: names checked and turned into ids, planetary sets
//! expanded, tables read, angle expressions parsed, file units turned into SI, every number
//! checked against its parameter's bound. What depends on geometry or kinematics is the
//! physics' to check when it assembles the model.

use super::parameters::{bound_message, info_of, FileUnit, Owner, Presence, PORT_INPUT};
use super::*;
use crate::error::ValueRule;
use crate::train::{self, Angle, Drive};

/// Names that would collide with the FMU's own structured names.
const RESERVED_NAMES: [&str; 3] = ["mode", "solver", "train"];

fn name_rule(name: &str) -> bool {
    !name.is_empty() && name.chars().next().is_some_and(|c| c.is_ascii_alphabetic()) && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// The names used so far: unique across every kind of entry.
#[derive(Default)]
struct Names(Vec<String>);

impl Names {
    fn claim(&mut self, kind: &str, name: &str) -> Result<()> {
        let entry = format!("{kind} '{name}'");
        if !name_rule(name) {
            return Err(Error::invalid(entry, "a name must start with a letter and hold only letters, digits and '_'"));
        }
        if RESERVED_NAMES.contains(&name) {
            return Err(Error::invalid(entry, format!("the name '{name}' is reserved")));
        }
        if self.0.iter().any(|s| s == name) {
            return Err(Error::invalid(
                entry,
                "the name is used twice (names are unique across gears, bearings, shafts, clutches, brakes, meshes, ports, planetary sets and carriers)",
            ));
        }
        self.0.push(name.to_string());
        Ok(())
    }
}

fn finite(entry: &str, quantity: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(Error::invalid(entry, format!("{quantity} = {value} must be finite")))
    }
}

fn positive(entry: &str, quantity: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(Error::invalid(entry, format!("{quantity} = {value} must be finite and > 0")))
    }
}

/// Slices of the face width of a flanks mesh: the slice stiffness sums the contact-line length
/// within each slice exactly, so that 30 keep the unmodified mesh stiffness exact and the load
/// distribution under misalignment within about 1 % (the tests of `physics::flank_contact`).
const DEFAULT_SLICES: u32 = 30;

struct Resolver<'a> {
    train: &'a Train,
    folder: Option<&'a std::path::Path>,
    names: Names,
    model: Model,
}

pub fn resolve(train: &Train, folder: Option<&std::path::Path>) -> Result<Model> {
    if !name_rule(&train.name) || RESERVED_NAMES.contains(&train.name.as_str()) {
        Names::default().claim("model", &train.name)?;
    }
    let e = &train.experiment;
    finite("experiment", "start_time", e.start_time)?;
    if !(e.stop_time.is_finite() && e.stop_time > e.start_time) {
        return Err(Error::invalid("experiment", format!("stop_time = {} must be finite and > start_time = {}", e.stop_time, e.start_time)));
    }
    positive("experiment", "step_size", e.step_size)?;
    let model = Model {
        name: train.name.clone(),
        description: train.description.clone(),
        experiment: Experiment { start_time: e.start_time, stop_time: e.stop_time, step_size: e.step_size },
        solver: SolverSettings { tolerance: train.solver.tolerance, method: train.solver.method },
        design_angles: Entities::new(Vec::new()),
        gears: Entities::new(Vec::new()),
        bodies: Entities::new(Vec::new()),
        bearings: Entities::new(Vec::new()),
        shafts: Entities::new(Vec::new()),
        clutches: Entities::new(Vec::new()),
        brakes: Entities::new(Vec::new()),
        meshes: Entities::new(Vec::new()),
        ports: Entities::new(Vec::new()),
        beams: Entities::new(Vec::new()),
        stages: Entities::new(Vec::new()),
        sets: Entities::new(Vec::new()),
    };
    let mut r = Resolver { train, folder, names: Names::default(), model };
    r.design_angles()?;
    if train.gears.is_empty() {
        return Err(Error::invalid("gear", "a train needs at least one gear"));
    }
    for set in &train.planetary_sets {
        r.names.claim("planetary set", &set.name)?;
        r.names.claim("carrier", &set.carrier)?;
    }
    r.gears()?;
    r.planetary_sets()?;
    r.connections()?;
    r.meshes()?;
    r.flank_gears()?;
    r.tilting_bodies()?;
    r.ports()?;
    r.beams()?;
    r.stages()?;
    let model = r.model;
    check_bounds(&model)?;
    model.check_values()?;
    Ok(model)
}

impl Resolver<'_> {
    fn design_angles(&mut self) -> Result<()> {
        for p in &self.train.parameters {
            self.names.claim("parameter", &p.name)?;
            finite(&format!("parameter '{}'", p.name), "value_deg", p.value_deg)?;
            self.model.design_angles.push(DesignAngle { name: p.name.clone(), value: p.value_deg.to_radians(), description: p.description.clone() });
        }
        Ok(())
    }

    /// The body named so, added when new.
    fn body(&mut self, name: &str, member: MemberId) -> BodyId {
        match self.model.bodies.position(|b| b.name == name) {
            Some(b) => {
                self.model.bodies[b].members.push(member);
                b
            }
            None => self.model.bodies.push(Body { name: name.to_string(), members: vec![member], tilts: false }),
        }
    }

    /// A gear of the file (or a planet from its set's template) in SI units.
    fn gear(&mut self, g: &train::Gear, name: &str, entry: &str, planet_of: Option<PlanetOf>) -> Result<Gear> {
        let form = match (g.internal, g.face) {
            (false, None) => GearForm::External,
            (true, None) => GearForm::Internal,
            (false, Some(side)) => GearForm::Face(side),
            (true, Some(_)) => return Err(Error::invalid(entry, "a face gear has its teeth on its face: give it face or internal, not both")),
        };
        if let Some(axis) = g.axis_deg {
            finite(entry, "axis_deg", axis)?;
            if g.face.is_some() {
                return Err(Error::invalid(entry, "a face gear turns about global z: give it face or axis_deg, not both"));
            }
        }
        let webbed = match (g.web_width, g.rim_thickness) {
            (Some(web_width), Some(rim_thickness)) => {
                positive(entry, "web_width", web_width)?;
                positive(entry, "rim_thickness", rim_thickness)?;
                Some(WebbedBlank { web_width, rim_thickness })
            }
            (None, None) => None,
            _ => return Err(Error::invalid(entry, "web_width and rim_thickness describe a webbed blank together: give both or neither")),
        };
        finite(entry, "bore_diameter", g.bore_diameter)?;
        let body_name = g.body.clone().unwrap_or_else(|| name.to_string());
        if g.body.is_some() && !name_rule(&body_name) {
            return Err(Error::invalid(entry, format!("body = \"{body_name}\": a name must start with a letter and hold only letters, digits and '_'")));
        }
        let body = self.body(&body_name, MemberId(self.model.gears.len()));
        Ok(Gear {
            name: name.to_string(),
            teeth: g.teeth,
            normal_module: g.normal_module,
            normal_pressure_angle: g.normal_pressure_angle_deg.to_radians(),
            helix_angle: g.helix_angle_deg.to_radians(),
            hand: g.hand,
            face_width: g.face_width,
            profile_shift: g.profile_shift,
            addendum_coefficient: g.addendum_coefficient,
            dedendum_coefficient: g.dedendum_coefficient,
            form,
            axis: g.axis_deg.map(f64::to_radians),
            webbed,
            body,
            // Kept by `tilting_bodies` for the gears of a body that tilts.
            axial_position: Some(g.axial_position),
            bore_diameter: g.bore_diameter,
            mass: g.mass,
            inertia: g.inertia,
            planet_of,
            // Kept by `flank_gears` for the gears of a flanks mesh.
            flanks: Some(FlankModifications {
                tip_relief: g.tip_relief,
                tip_relief_length: g.tip_relief_length,
                root_relief: g.root_relief,
                root_relief_length: g.root_relief_length,
                profile_crowning: g.profile_crowning,
                profile_slope: g.profile_slope,
                lead_crowning: g.lead_crowning,
                helix_slope: g.helix_slope,
                end_relief: g.end_relief,
                end_relief_length: g.end_relief_length,
            }),
            tooth_errors: Some(ToothErrors {
                runout: g.runout,
                runout_phase: g.runout_phase_deg.to_radians(),
                pitch_errors: g.pitch_errors.clone(),
                cumulative_pitch: g.cumulative_pitch,
                cumulative_pitch_phase: g.cumulative_pitch_phase_deg.to_radians(),
            }),
        })
    }

    /// The flank modifications stay with the gears of a mesh whose waveform is the flanks' and
    /// are refused elsewhere, where nothing would read them.
    fn flank_gears(&mut self) -> Result<()> {
        let in_flank_mesh: Vec<bool> =
            self.model.gears.ids().map(|g| self.model.meshes.values().any(|m| m.gears.contains(&g) && matches!(m.waveform, Waveform::Flanks { .. }))).collect();
        for (g, keep) in self.model.gears.ids().zip(in_flank_mesh).collect::<Vec<_>>() {
            let gear = &mut self.model.gears[g];
            let entry = match gear.planet_of {
                Some(p) => format!("planetary set '{}'", self.model.sets[p.set].name),
                None => format!("gear '{}'", gear.name),
            };
            let errors = gear.tooth_errors.as_ref().expect("set by `gear`");
            if !keep {
                if gear.flanks.is_some_and(|f| f != FlankModifications::default()) || !errors.is_none() {
                    return Err(Error::invalid(
                        entry,
                        "flank modifications and tooth errors (tip_relief, lead_crowning, runout, pitch_errors, ...) apply to the gears of a mesh with waveform = \"flanks\" only",
                    ));
                }
                gear.flanks = None;
                gear.tooth_errors = None;
            }
        }
        Ok(())
    }

    /// Which bodies tilt: a planet whose set gives pin_k_tilt; another body with a bearing's
    /// k_tilt, or with radial bearings at two axial positions along both x and y. The axial
    /// positions stay with the gears and bearings of the bodies that tilt, the only ones they
    /// act on. Refused: tilt restrained about one axis only, and the tilt of a sun, a ring, a
    /// carrier or a face-gear mesh's gear, which the meshes of their frames do not yet take.
    fn tilting_bodies(&mut self) -> Result<()> {
        let model = &self.model;
        let mut tilts = vec![false; model.bodies.len()];
        for (b, body) in model.bodies.iter() {
            let entry = format!("body '{}'", body.name);
            let bearings: Vec<&Bearing> = model.bearings.values().filter(|x| model.body_of(x.member) == b).collect();
            let planet = body.members.iter().find_map(|&m| match model.member(m) {
                Member::Gear(g) => model.gears[g].planet_of,
                Member::Carrier(_) => None,
            });
            tilts[b.0] = match planet {
                Some(p) => model.sets[p.set].pin_k_tilt.is_some(),
                None => {
                    let by_moment = bearings.iter().any(|x| x.k_tilt.is_some());
                    let (about_y, about_x) = (model.radial_places(b, 0) >= 2, model.radial_places(b, 1) >= 2);
                    if !by_moment && about_x != about_y {
                        let (held, free) = if about_x { ("y", "x") } else { ("x", "y") };
                        return Err(Error::invalid(
                            entry,
                            format!("its bearings along {held} stand at two axial positions, those along {free} at one: its tilt would be held about one axis only. Give the bearings along {free} stiffness at both places, or a bearing k_tilt (N m/rad)"),
                        ));
                    }
                    by_moment || about_x
                }
            };
            if !tilts[b.0] {
                continue;
            }
            for &m in &body.members {
                let central = model.sets.iter().find(|(s, set)| [set.sun.into(), set.ring.into(), model.carrier_member(*s)].contains(&m));
                if let Some((_, set)) = central {
                    return Err(Error::invalid(
                        entry,
                        format!("its supports restrain tilt, but it holds the sun, ring or carrier of planetary set '{}', whose tilt is not modelled: hold it at one axial position without k_tilt", set.name),
                    ));
                }
                if let Member::Gear(g) = model.member(m) {
                    if model.meshes.values().any(|mesh| mesh.gears.contains(&g) && model.gears[mesh.gears[0]].axis.is_some()) {
                        return Err(Error::invalid(
                            entry,
                            format!("its supports restrain tilt, but gear '{}' takes part in a face-gear mesh, whose tilt is not modelled: hold it at one axial position without k_tilt", model.gears[g].name),
                        ));
                    }
                }
            }
        }
        for (b, tilts) in tilts.into_iter().enumerate() {
            self.model.bodies[BodyId(b)].tilts = tilts;
        }
        let body_tilts = |model: &Model, m: MemberId| model.bodies[model.body_of(m)].tilts;
        for g in self.model.gears.ids().collect::<Vec<_>>() {
            let tilts = body_tilts(&self.model, g.into());
            let gear = &mut self.model.gears[g];
            finite(&format!("gear '{}'", gear.name), "axial_position", gear.axial_position.expect("set by `gear`"))?;
            if !tilts {
                gear.axial_position = None;
            }
        }
        for b in self.model.bearings.ids().collect::<Vec<_>>() {
            let tilts = body_tilts(&self.model, self.model.bearings[b].member);
            let bearing = &mut self.model.bearings[b];
            finite(&format!("bearing '{}'", bearing.name), "axial_position", bearing.axial_position.expect("set by `connections`"))?;
            if !tilts {
                bearing.axial_position = None;
            }
        }
        Ok(())
    }

    fn gears(&mut self) -> Result<()> {
        for g in &self.train.gears {
            self.names.claim("gear", &g.name)?;
            let gear = self.gear(g, &g.name, &format!("gear '{}'", g.name), None)?;
            self.model.gears.push(gear);
        }
        // One body turns about one axis: its gears share the axis of rotation.
        let axis_text = |axis_deg: Option<f64>| axis_deg.map_or("global z".to_string(), |a| format!("axis_deg = {a}"));
        for (i, g) in self.train.gears.iter().enumerate() {
            let body = self.model.gears[GearId(i)].body;
            if let Some((_, other)) =
                self.train.gears[..i].iter().enumerate().find(|&(j, o)| self.model.gears[GearId(j)].body == body && o.axis_deg != g.axis_deg)
            {
                return Err(Error::invalid(
                    format!("gear '{}'", g.name),
                    format!(
                        "it shares body '{}' with gear '{}' but not its axis ({} against {}): a body turns about one axis",
                        self.model.bodies[body].name,
                        other.name,
                        axis_text(g.axis_deg),
                        axis_text(other.axis_deg)
                    ),
                ));
            }
        }
        Ok(())
    }

    fn gear_named(&self, entry: &str, name: &str) -> Result<GearId> {
        self.model.gears.position(|g| g.name == name).ok_or_else(|| {
            let known: Vec<&str> = self.model.gears.values().map(|g| g.name.as_str()).collect();
            Error::invalid(entry, format!("unknown gear '{name}' (gears: {})", known.join(", ")))
        })
    }

    /// A gear or a carrier; the carriers are members once the sets are resolved.
    fn member_named(&self, entry: &str, name: &str) -> Result<MemberId> {
        let carrier = self.train.planetary_sets.iter().position(|s| s.carrier == name).map(|s| MemberId(self.model.gears.len() + s));
        self.model.gears.position(|g| g.name == name).map(MemberId::from).or(carrier).ok_or_else(|| {
            let gears = self.model.gears.values().map(|g| g.name.as_str());
            let known: Vec<&str> = gears.chain(self.train.planetary_sets.iter().map(|s| s.carrier.as_str())).collect();
            Error::invalid(entry, format!("unknown gear or carrier '{name}' (members: {})", known.join(", ")))
        })
    }
}

impl Resolver<'_> {
    /// The sets, their planets (gears `<set>.planet[n]` after the file's gears) and the carriers'
    /// bodies; their meshes come with the file's meshes.
    fn planetary_sets(&mut self) -> Result<()> {
        let mut planets = Vec::new();
        for set in &self.train.planetary_sets {
            let entry = format!("planetary set '{}'", set.name);
            let p = &set.planet;
            if !p.name.is_empty() || p.body.is_some() || p.internal || p.face.is_some() || p.axis_deg.is_some() {
                return Err(Error::invalid(
                    &entry,
                    "planet takes the keys of an external cylindrical [[gear]] without name, body, face and axis_deg: the set names its planets",
                ));
            }
            if !(1..=64).contains(&set.planets) {
                return Err(Error::invalid(&entry, format!("planets = {} must lie in [1, 64]", set.planets)));
            }
            let sun = self.gear_named(&entry, &set.sun)?;
            let ring = self.gear_named(&entry, &set.ring)?;
            if self.model.gears[sun].form != GearForm::External || self.model.gears[sun].planet_of.is_some() {
                return Err(Error::invalid(&entry, format!("sun = \"{}\" must be an external gear of the train, not a ring or a planet", set.sun)));
            }
            if self.model.gears[ring].form != GearForm::Internal {
                return Err(Error::invalid(&entry, format!("ring = \"{}\" must be an internal gear (internal = true)", set.ring)));
            }
            let id = SetId(planets.len());
            let mut of_set = Vec::new();
            for n in 0..set.planets as usize {
                let name = format!("{}.planet[{}]", set.name, n + 1);
                let gear = self.gear(p, &name, &entry, Some(PlanetOf { set: id, planet: n }))?;
                of_set.push(self.model.gears.push(gear));
            }
            planets.push((sun, ring, of_set));
        }
        // The carriers are members after every gear, planets included.
        for (s, (set, (sun, ring, planets))) in self.train.planetary_sets.iter().zip(planets).enumerate() {
            let carrier_body = self.body(&set.carrier, MemberId(self.model.gears.len() + s));
            self.model.sets.push(PlanetarySet {
                name: set.name.clone(),
                sun,
                ring,
                carrier: set.carrier.clone(),
                carrier_body,
                planets,
                sun_meshes: Vec::new(),
                ring_meshes: Vec::new(),
                driver: set.driver,
                carrier_mass: set.carrier_mass,
                carrier_inertia: set.carrier_inertia,
                pin_k: set.pin_k,
                pin_kz: set.pin_kz,
                pin_k_tilt: set.pin_k_tilt,
                pin_damping_ratio: set.pin_damping_ratio,
            });
        }
        Ok(())
    }

    /// Bearings, shafts, clutches and brakes.
    fn connections(&mut self) -> Result<()> {
        for b in &self.train.bearings {
            self.names.claim("bearing", &b.name)?;
            let entry = format!("bearing '{}'", b.name);
            let member = self.member_named(&entry, &b.gear)?;
            if [b.kx, b.ky, b.kz, b.k_tilt].iter().all(Option::is_none) {
                return Err(Error::invalid(&entry, "the bearing has no stiffness: give kx, ky or kz in N/m or k_tilt in N m/rad (a direction without one is rigid; a body held rigidly in every direction needs no bearing)"));
            }
            if let Member::Gear(g) = self.model.member(member) {
                if self.model.gears[g].planet_of.is_some() {
                    return Err(Error::invalid(&entry, format!("gear '{}' is a planet: its planetary set's pin_k holds it", b.gear)));
                }
            }
            self.model.bearings.push(Bearing {
                name: b.name.clone(),
                member,
                stiffness: [b.kx, b.ky, b.kz],
                axial_position: Some(b.axial_position),
                k_tilt: b.k_tilt,
                damping_ratio: b.damping_ratio,
                drag_torque: b.drag_torque,
                friction_coefficient: b.friction_coefficient,
                mean_diameter: b.mean_diameter,
            });
        }
        for s in &self.train.shafts {
            self.names.claim("shaft", &s.name)?;
            let members =
                self.coaxial_pair(&format!("shaft '{}'", s.name), &s.gears, "a shaft connects two different gears", "gears", "a shaft joins coaxial gears")?;
            self.model.shafts.push(Shaft { name: s.name.clone(), members, k: s.k, damping_ratio: s.damping_ratio });
        }
        for c in &self.train.clutches {
            self.names.claim("clutch", &c.name)?;
            let members = self.coaxial_pair(
                &format!("clutch '{}'", c.name),
                &c.members,
                "a clutch connects two different members",
                "members",
                "a clutch joins coaxial members",
            )?;
            self.model.clutches.push(Clutch { name: c.name.clone(), members, closed: c.closed, k: c.k, damping_ratio: c.damping_ratio });
        }
        for b in &self.train.brakes {
            self.names.claim("brake", &b.name)?;
            let member = self.member_named(&format!("brake '{}'", b.name), &b.member)?;
            self.model.brakes.push(Brake { name: b.name.clone(), member, closed: b.closed, k: b.k, damping_ratio: b.damping_ratio });
        }
        Ok(())
    }

    /// Two different members about one axis.
    fn coaxial_pair(&self, entry: &str, names: &[String; 2], different: &str, kind: &str, coaxial: &str) -> Result<[MemberId; 2]> {
        let members = [self.member_named(entry, &names[0])?, self.member_named(entry, &names[1])?];
        if members[0] == members[1] {
            return Err(Error::invalid(entry, format!("{different}, not '{}' with itself", names[0])));
        }
        if self.model.member_axis(members[0]) != self.model.member_axis(members[1]) {
            return Err(Error::invalid(entry, format!("{kind} '{}' and '{}' turn about different axes (axis_deg): {coaxial}", names[0], names[1])));
        }
        Ok(members)
    }
}

impl Resolver<'_> {
    fn angle(&self, entry: &str, quantity: &str, angle: &Angle) -> Result<AngleValue> {
        let value = match angle {
            Angle::Value(degrees) => AngleValue::Given(degrees.to_radians()),
            Angle::Expression(text) => {
                let names: Vec<&str> = self.model.design_angles.values().map(|a| a.name.as_str()).collect();
                let expression = train::expression::Expression::parse(text, &names).map_err(|e| Error::invalid(entry, format!("{quantity} {e}")))?;
                AngleValue::Expression { text: text.clone(), expression }
            }
        };
        self.model.angle_of(entry, quantity, &value)?;
        Ok(value)
    }

    /// The waveform of a mesh (or of a set's mesh template) with its table read.
    fn waveform(&self, entry: &str, m: &train::Mesh) -> Result<Waveform> {
        use train::Waveform as File;
        if m.waveform != File::Fourier && !(m.stiffness_cos.is_empty() && m.stiffness_sin.is_empty()) {
            return Err(Error::invalid(entry, "stiffness_cos and stiffness_sin apply to waveform = \"fourier\" only"));
        }
        if m.double_pair_ratio.is_some() && m.waveform != File::Rectangular {
            return Err(Error::invalid(entry, "double_pair_ratio applies to waveform = \"rectangular\" only"));
        }
        if (m.slices.is_some() || m.misalignment != 0.0) && m.waveform != File::Flanks {
            return Err(Error::invalid(entry, "slices and misalignment apply to waveform = \"flanks\" only"));
        }
        let no_ste = |waveform: &str, what: &str| {
            if m.ste_mean == 0.0 && m.ste_cos.is_empty() && m.ste_sin.is_empty() {
                Ok(())
            } else {
                Err(Error::invalid(
                    entry,
                    format!("ste_mean, ste_cos and ste_sin do not apply to waveform = \"{waveform}\": {what} gives the static TE (te_amplitude adds an error)"),
                ))
            }
        };
        match (&m.table, m.waveform) {
            (Some(file), File::Table) => {
                if m.k_mean.is_some() {
                    return Err(Error::invalid(entry, "k_mean does not apply to waveform = \"table\": the table gives the stiffness"));
                }
                no_ste("table", "the table")?;
                let folder =
                    self.folder.ok_or_else(|| Error::invalid(entry, format!("table = \"{file}\" needs a gear-train file on disk to be found beside")))?;
                train::table::check_relative(file).map_err(|message| Error::invalid(entry, message))?;
                let table = train::table::MeshTable::read(&folder.join(file), file)?;
                if m.table_te == train::TableTe::Loaded && table.torques.is_none() {
                    return Err(Error::invalid(entry, format!("table_te = \"loaded\" needs the torque of the table: a torque column in {}", table.file)));
                }
                Ok(Waveform::Table { table: Arc::new(table), te: m.table_te })
            }
            (None, File::Table) => Err(Error::invalid(entry, "waveform = \"table\" needs table = \"<file>.csv\"")),
            (Some(_), _) => Err(Error::invalid(entry, "table applies to waveform = \"table\" only")),
            (None, File::Fourier) => Ok(Waveform::Fourier { cos: m.stiffness_cos.clone(), sin: m.stiffness_sin.clone() }),
            (None, File::Rectangular) => Ok(Waveform::Rectangular { double_pair_ratio: m.double_pair_ratio }),
            (None, File::ContactLines) => Ok(Waveform::ContactLines),
            (None, File::Flanks) => {
                no_ste("flanks", "the loaded contact of the flanks")?;
                Ok(Waveform::Flanks { slices: m.slices.unwrap_or(DEFAULT_SLICES), misalignment: m.misalignment })
            }
        }
    }

    /// A mesh of the file, or of a set from its template (`gears`, `installation` and `name` given).
    fn mesh(&self, entry: &str, m: &train::Mesh, name: &str, gears: [GearId; 2], installation: AngleValue, planet_of: Option<PlanetOf>) -> Result<Mesh> {
        if gears[0] == gears[1] {
            return Err(Error::invalid(entry, format!("a mesh connects two different gears, not '{}' with itself", self.model.gears[gears[0]].name)));
        }
        Ok(Mesh {
            name: name.to_string(),
            gears,
            installation_angle: installation,
            center_distance: m.center_distance,
            k_mean: m.k_mean,
            waveform: self.waveform(entry, m)?,
            ste: Harmonics { mean: m.ste_mean, cos: m.ste_cos.clone(), sin: m.ste_sin.clone() },
            te_amplitude: m.te_amplitude,
            te_phase: m.te_phase_deg.to_radians(),
            k_scale: m.k_scale,
            ripple_scale: m.ripple_scale,
            te_scale: m.te_scale,
            damping_ratio: m.damping_ratio,
            phase: self.angle(entry, "phase_deg", &m.phase_deg)?,
            line_of_action: m.line_of_action,
            backlash: m.backlash,
            friction_coefficient: m.friction_coefficient,
            oil_viscosity: m.oil_viscosity,
            roughness: m.roughness,
            lubricant_factor: m.lubricant_factor,
            planet_of,
        })
    }

    fn meshes(&mut self) -> Result<()> {
        for m in &self.train.meshes {
            self.names.claim("mesh", &m.name)?;
            let entry = format!("mesh '{}'", m.name);
            if m.gears.iter().any(String::is_empty) {
                return Err(Error::invalid(&entry, "a mesh names its two gears, the driving one first: gears = [\"pinion\", \"wheel\"]"));
            }
            let gears = [self.gear_named(&entry, &m.gears[0])?, self.gear_named(&entry, &m.gears[1])?];
            let installation = self.angle(&entry, "installation_angle_deg", &m.installation_angle_deg)?;
            let mesh = self.mesh(&entry, m, &m.name, gears, installation, None)?;
            self.model.meshes.push(mesh);
        }
        for (s, set) in self.train.planetary_sets.iter().enumerate() {
            self.set_meshes(SetId(s), set)?;
        }
        Ok(())
    }

    /// A set's sun and ring meshes, planet by planet: planet n sits at psi_n = 360 deg n / N in
    /// the frame of the carrier; the installation angle is the centre line in that frame, from
    /// the driving member of each mesh (`driver`) to the driven one.
    fn set_meshes(&mut self, s: SetId, set: &train::PlanetarySet) -> Result<()> {
        let entry = format!("planetary set '{}'", set.name);
        for (kind, m) in [("sun_mesh", &set.sun_mesh), ("ring_mesh", &set.ring_mesh)] {
            if !m.name.is_empty() || m.gears.iter().any(|g| !g.is_empty()) || m.center_distance.is_some() || m.installation_angle_deg != Angle::Value(0.0) {
                return Err(Error::invalid(
                    &entry,
                    format!("{kind} takes the keys of a [[mesh]] without name, gears, installation_angle_deg and center_distance: the set places its planets"),
                ));
            }
        }
        let (sun, ring) = (self.model.sets[s].sun, self.model.sets[s].ring);
        for (n, planet) in self.model.sets[s].planets.clone().into_iter().enumerate() {
            let planet_of = Some(PlanetOf { set: s, planet: n });
            let psi = 360.0 * n as f64 / set.planets as f64;
            let (sun_gears, sun_angle, ring_gears, ring_angle) = match set.driver {
                SetDriver::Sun => ([sun, planet], psi, [planet, ring], psi + 180.0),
                SetDriver::Ring => ([planet, sun], psi + 180.0, [ring, planet], psi),
            };
            // Each central member's meshes, and the set's list of them.
            type Meshes = fn(&mut PlanetarySet) -> &mut Vec<MeshId>;
            let central: [(&str, _, _, _, Meshes); 2] = [
                ("sun", &set.sun_mesh, sun_gears, sun_angle, |set| &mut set.sun_meshes),
                ("ring", &set.ring_mesh, ring_gears, ring_angle, |set| &mut set.ring_meshes),
            ];
            for (kind, template, gears, angle, meshes) in central {
                let name = format!("{}.{kind}_planet[{}]", set.name, n + 1);
                let mesh = self.mesh(&entry, template, &name, gears, AngleValue::Placed(angle.to_radians()), planet_of)?;
                let id = self.model.meshes.push(mesh);
                meshes(&mut self.model.sets[s]).push(id);
            }
        }
        Ok(())
    }
}

impl Resolver<'_> {
    fn ports(&mut self) -> Result<()> {
        if self.train.ports.is_empty() {
            return Err(Error::invalid("port", "a train needs at least one port"));
        }
        for p in &self.train.ports {
            self.names.claim("port", &p.name)?;
            let entry = format!("port '{}'", p.name);
            let member = self.member_named(&entry, &p.gear)?;
            match (p.drive, p.inertia) {
                (Drive::Torque, None) => return Err(Error::invalid(&entry, "a torque-driven port needs the inertia of its port node")),
                (Drive::Speed, Some(_)) => return Err(Error::invalid(&entry, "a speed-driven port has a prescribed motion: its node takes no inertia")),
                (Drive::Speed, _) if p.torque != 0.0 => {
                    return Err(Error::invalid(
                        &entry,
                        format!(
                            "a speed-driven port takes no torque: the train gives it ({}.torque, an output); give its speed_rpm, or drive = \"torque\"",
                            p.name
                        ),
                    ))
                }
                _ => {}
            }
            self.model.ports.push(Port {
                name: p.name.clone(),
                member,
                drive: p.drive,
                speed: FileUnit::Rpm.to_si(p.speed_rpm),
                torque: p.torque,
                inertia: p.inertia,
                shaft_k: p.shaft_k,
                shaft_damping_ratio: p.shaft_damping_ratio,
            });
        }
        // A torque-driven port turns as the train does: a start speed given on one that is not
        // the reference would be ignored.
        let reference = self.model.reference_port();
        let ignored = self.model.ports.iter().find(|(id, p)| *id != reference && p.drive == Drive::Torque && p.speed != 0.0);
        if let Some((_, p)) = ignored {
            let from = &self.model.ports[reference];
            let source = if from.drive == Drive::Speed { "its speed input" } else { "its speed_rpm: the first port's, in a train that only torques drive" };
            return Err(Error::invalid(
                format!("port '{}'", p.name),
                format!(
                    "speed_rpm = {} is ignored: a torque-driven port turns as the train does, whose start speed comes from port '{}' ({source}); leave it out",
                    FileUnit::Rpm.from_si(p.speed),
                    from.name
                ),
            ));
        }
        Ok(())
    }

    fn beams(&mut self) -> Result<()> {
        for b in &self.train.beams {
            self.names.claim("beam", &b.name)?;
            let entry = format!("beam '{}'", b.name);
            let gears = [self.gear_named(&entry, &b.gears[0])?, self.gear_named(&entry, &b.gears[1])?];
            if self.model.gears[gears[0]].body == self.model.gears[gears[1]].body {
                return Err(Error::invalid(&entry, format!("gears '{}' and '{}' are on one body; a beam couples two bodies", b.gears[0], b.gears[1])));
            }
            self.model.beams.push(Beam {
                name: b.name.clone(),
                gears,
                arm: b.arm,
                k_a: b.k_a,
                k_b: b.k_b,
                k_pivot: b.k_pivot,
                mass: b.mass,
                inertia: b.inertia,
                damping_ratio: b.damping_ratio,
            });
        }
        Ok(())
    }

    /// The file's stages, then one per planetary set of two planets or more over its sun meshes.
    fn stages(&mut self) -> Result<()> {
        for s in &self.train.stages {
            self.names.claim("stage", &s.name)?;
            let entry = format!("stage '{}'", s.name);
            if s.meshes.len() < 2 {
                return Err(Error::invalid(&entry, "a stage shares its load between at least two meshes"));
            }
            let meshes = s
                .meshes
                .iter()
                .map(|name| {
                    self.model.meshes.position(|m| &m.name == name).ok_or_else(|| {
                        let known: Vec<&str> = self.model.meshes.values().map(|m| m.name.as_str()).collect();
                        Error::invalid(&entry, format!("unknown mesh '{name}' (meshes: {})", known.join(", ")))
                    })
                })
                .collect::<Result<_>>()?;
            self.model.stages.push(Stage { name: s.name.clone(), meshes });
        }
        let generated: Vec<Stage> = self
            .model
            .sets
            .values()
            .filter(|set| set.sun_meshes.len() >= 2)
            .map(|set| Stage { name: format!("{}.planets", set.name), meshes: set.sun_meshes.clone() })
            .collect();
        for stage in generated {
            self.model.stages.push(stage);
        }
        Ok(())
    }
}

/// The entry of the file that holds an owner's numbers, and the prefix of their keys there: a
/// planet's numbers are its set's `planet.`, a planet mesh's `sun_mesh.` or `ring_mesh.`.
fn file_entry(model: &Model, owner: Owner) -> (String, &'static str) {
    let entry = |kind: &str, name: &str| format!("{kind} '{name}'");
    match owner {
        Owner::Solver => ("solver".to_string(), ""),
        Owner::DesignAngle(i) => (entry("parameter", &model.design_angles[i].name), ""),
        Owner::Gear(g) => match model.gears[g].planet_of {
            Some(p) => (entry("planetary set", &model.sets[p.set].name), "planet."),
            None => (entry("gear", &model.gears[g].name), ""),
        },
        Owner::Mesh(m) => match model.meshes[m].planet_of {
            Some(p) if model.sets[p.set].sun_meshes.contains(&m) => (entry("planetary set", &model.sets[p.set].name), "sun_mesh."),
            Some(p) => (entry("planetary set", &model.sets[p.set].name), "ring_mesh."),
            None => (entry("mesh", &model.meshes[m].name), ""),
        },
        Owner::Bearing(i) => (entry("bearing", &model.bearings[i].name), ""),
        Owner::Shaft(i) => (entry("shaft", &model.shafts[i].name), ""),
        Owner::Clutch(i) => (entry("clutch", &model.clutches[i].name), ""),
        Owner::Brake(i) => (entry("brake", &model.brakes[i].name), ""),
        Owner::Set(s) | Owner::Carrier(s) => (entry("planetary set", &model.sets[s].name), ""),
        Owner::Port(i) => (entry("port", &model.ports[i].name), ""),
        Owner::Beam(i) => (entry("beam", &model.beams[i].name), ""),
    }
}

/// Every number of the file against its parameter's bound (the bound the FMU's set checks), and
/// the ports' start inputs against theirs; the refusal in the file's keys and units.
fn check_bounds(model: &Model) -> Result<()> {
    for p in model.all_parameters() {
        let info = info_of(p);
        if let Presence::Given(value) = model.parameter(p) {
            if ValueRule::broken_by(value, info.bound(), info.integer).is_some() {
                let (entry, prefix) = file_entry(model, p.owner);
                let element = p.element.map_or(String::new(), |i| format!("[{}]", i + 1));
                return Err(Error::invalid(
                    entry,
                    format!("{prefix}{}", bound_message(info, value).replacen(info.file_key, &format!("{}{element}", info.file_key), 1)),
                ));
            }
        }
    }
    for port in model.ports.values() {
        for (info, value) in PORT_INPUT.iter().zip([port.speed, port.torque]) {
            if ValueRule::broken_by(value, info.bound(), false).is_some() {
                return Err(Error::invalid(format!("port '{}'", port.name), bound_message(info, value)));
            }
        }
    }
    Ok(())
}

impl Model {
    /// The rules between numbers that any parameter change must keep (the bounds of single
    /// numbers are the parameters' own): a helical gear's hand, equally spaced planets.
    pub fn check_values(&self) -> Result<()> {
        for g in self.gears.values() {
            if g.helix_angle > 0.0 && g.hand.is_none() {
                let (entry, prefix) = match g.planet_of {
                    Some(p) => (format!("planetary set '{}'", self.sets[p.set].name), "planet: "),
                    None => (format!("gear '{}'", g.name), ""),
                };
                return Err(Error::invalid(entry, format!("{prefix}a helical gear needs hand = \"right\" or \"left\"")));
            }
        }
        for set in self.sets.values() {
            // Equal spacing: every planet meets sun and ring teeth alike when (z_s + z_r) / N is a
            // whole number (the assembly condition of a simple planetary set).
            let (z_sun, z_ring, n) = (self.gears[set.sun].teeth, self.gears[set.ring].teeth, set.planets.len() as u32);
            if (z_sun + z_ring) % n != 0 {
                return Err(Error::invalid(
                    format!("planetary set '{}'", set.name),
                    format!(
                        "{n} planets cannot be assembled equally spaced: (z_sun + z_ring) / N = ({z_sun} + {z_ring}) / {n} = {:.3} must be a whole number",
                        (z_sun + z_ring) as f64 / n as f64
                    ),
                ));
            }
        }
        Ok(())
    }
}
