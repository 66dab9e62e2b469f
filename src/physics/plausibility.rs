//! What a number inside its bound can still get wrong: a gear no one would build, a unit slip
//! (a module in mm where m is meant), pointed teeth, a mesh stiffness a thousand times off
//! ISO 6336-1, a static TE larger than the teeth. Refusals give the engineering reason and,
//! where a slip of a thousand is likely, the value the author may have meant; warnings say what
//! is merely unusual.

use super::geometry::{blank_mass, disc_inertia, involute, reference_diameter, tip_radius, transverse_pressure_angle, MeshGeometry};
use crate::error::{Error, Result};
use crate::model::{Bearing, Gear, GearForm, Member, Mesh, Model, Waveform};
use crate::units::readable;
use std::f64::consts::PI;

/// The largest gear this model is meant for, m across.
const LARGEST_DIAMETER: f64 = 20.0;
/// Normal modules this model is meant for, m (watch gears to mill drives).
const MODULES: (f64, f64) = (1e-5, 0.1);
/// A mesh stiffness this many times off ISO 6336-1's estimate is refused (a unit slip), beyond
/// the second warned about.
const STIFFNESS_REFUSED: f64 = 100.0;
const STIFFNESS_WARNED: f64 = 10.0;
/// Normal tooth thickness at the tip below this share of the module: warned (ISO practice
/// keeps s_an >= 0.2-0.4 m_n against a brittle, pointed tip).
const THIN_TIP: f64 = 0.2;
/// A given mass or inertia this many times the steel blank's of the gear's size is refused (a
/// unit slip: g for kg, which makes a real gear, lighter than its solid blank, some 300 to 1000
/// times it), beyond the second (a gear with its shaft, hub or a motor's rotor lumped in) warned
/// about.
const BLANK_REFUSED: f64 = 300.0;
const BLANK_WARNED: f64 = 10.0;

/// " (0.003 m?)": the value a slip of a thousand or a million would have made, when that one is plausible.
pub(crate) fn slip(value: f64, plausible: impl Fn(f64) -> bool, unit: &str) -> String {
    [1e-3, 1e3, 1e-6, 1e6].into_iter().map(|f| value * f).find(|&v| plausible(v)).map_or(String::new(), |v| format!(" ({} {unit}?)", readable(v)))
}

/// A tilting body's gears and bearings lie along its axis within this many diameters of its
/// largest gear from the body's centre of mass: a shaft is a few diameters long, and a length in
/// mm given as m lands a thousand times further.
const AXIAL_REACH_IN_DIAMETERS: f64 = 20.0;

/// The supports of each tilting body: its gears and bearings along its axis within
/// `AXIAL_REACH_IN_DIAMETERS` of its gears of its centre of mass (`references`), and its tilt
/// still held with the current parameters (a body tilts as its gear-train file decides; a
/// parameter may since have put its bearings at one place).
pub fn check_tilt_supports(model: &Model, references: &[f64]) -> Result<()> {
    for (b, body) in model.bodies.iter().filter(|(_, body)| body.tilts) {
        let bearings: Vec<_> = model.bearings.values().filter(|x| model.body_of(x.member) == b).collect();
        let planet = body.members.iter().any(|&m| matches!(model.member(m), Member::Gear(g) if model.gears[g].planet_of.is_some()));
        if !planet && bearings.iter().all(|x| x.k_tilt.is_none()) && (model.radial_places(b, 0) < 2 || model.radial_places(b, 1) < 2) {
            return Err(Error::invalid(
                format!("body '{}'", body.name),
                "it tilts (its gear-train file puts its radial bearings at two axial positions), but their axial_position parameters now put them at one along x or y: nothing would hold its tilt. Keep two places, or give a bearing k_tilt in the file",
            ));
        }
        let gears: Vec<&Gear> = body.members.iter().filter_map(|&m| if let Member::Gear(g) = model.member(m) { Some(&model.gears[g]) } else { None }).collect();
        let reach = AXIAL_REACH_IN_DIAMETERS * gears.iter().map(|g| reference_diameter(g)).fold(0.0, f64::max);
        let centre = references[b.0];
        let places = gears
            .iter()
            .map(|g| (format!("gear '{}'", g.name), g.axial_position))
            .chain(bearings.iter().map(|x| (format!("bearing '{}'", x.name), x.axial_position)));
        for (entry, place) in places {
            let z = place.expect("the gears and bearings of a tilting body have axial positions");
            let plausible = |z: f64| (z - centre).abs() <= reach;
            if !plausible(z) {
                return Err(Error::invalid(
                    entry,
                    format!(
                        "axial_position = {} m lies {} m from the centre of body '{}', more than {reach:.3} m ({AXIAL_REACH_IN_DIAMETERS} diameters of its largest gear): a shaft is a few diameters long{}",
                        readable(z),
                        readable((z - centre).abs()),
                        body.name,
                        slip(z, plausible, "m")
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// Normal tooth thickness at the tip of an external gear, m (ISO 21771: s_at = d_a (s_t / d +
/// inv alpha_t - inv alpha_at), s_an = s_at cos beta_a).
pub fn tip_thickness(g: &Gear) -> f64 {
    let alpha_t = transverse_pressure_angle(g);
    let m_t = g.normal_module / g.helix_angle.cos();
    let d = reference_diameter(g);
    let d_a = 2.0 * tip_radius(g);
    let d_b = d * alpha_t.cos();
    let s_t = m_t * (0.5 * PI + 2.0 * g.profile_shift * g.normal_pressure_angle.tan());
    let alpha_at = (d_b / d_a).min(1.0).acos();
    let s_at = d_a * (s_t / d + involute(alpha_t) - involute(alpha_at));
    let beta_a = (g.helix_angle.tan() * d_a / d).atan();
    s_at * beta_a.cos()
}

/// A gear's size and teeth: a module and a diameter of a gear, a face width in proportion,
/// teeth that are not pointed. Returns the warnings.
pub fn check_gear(g: &Gear) -> Result<Vec<String>> {
    let entry = format!("gear '{}'", g.name);
    // At every assembly, so that a tooth count set through FMI meets it as a file's does.
    if let Some(errors) = g.tooth_errors.as_ref().filter(|e| !e.pitch_errors.is_empty() && e.pitch_errors.len() != g.teeth as usize) {
        return Err(Error::invalid(&entry, format!("pitch_errors holds {} values: one per tooth, {} for this gear", errors.pitch_errors.len(), g.teeth)));
    }
    let m = g.normal_module;
    let in_range = |x: f64| x >= MODULES.0 && x <= MODULES.1;
    if !in_range(m) {
        return Err(Error::invalid(
            &entry,
            format!(
                "normal_module = {} m is no gear module (they lie between {} and {} m; 2 mm is 2e-3){}",
                readable(m),
                MODULES.0,
                MODULES.1,
                slip(m, in_range, "m")
            ),
        ));
    }
    let d = reference_diameter(g);
    if d > LARGEST_DIAMETER {
        return Err(Error::invalid(
            &entry,
            format!(
                "it would measure {} m across (z {} at m_n {} mm), beyond the {LARGEST_DIAMETER} m this model is meant for: the teeth or the module are off",
                readable(d),
                g.teeth,
                readable(1e3 * m)
            ),
        ));
    }
    let b = g.face_width;
    let proportionate = |x: f64| x >= 0.5 * m && x <= 3.0 * d;
    if !proportionate(b) {
        return Err(Error::invalid(
            &entry,
            format!(
                "face_width = {} m is out of proportion to its teeth (m_n {} mm, reference diameter {} mm): a face width lies between half a module and three diameters{}",
                readable(b),
                readable(1e3 * m),
                readable(1e3 * d),
                slip(b, proportionate, "m")
            ),
        ));
    }
    let mut warnings = Vec::new();
    let blank = blank_mass(g);
    for (key, given, of_blank, unit) in [("mass", g.mass, blank, "kg"), ("inertia", g.inertia, disc_inertia(g, blank), "kg m^2")] {
        let Some(value) = given else { continue };
        let ratio = value / of_blank;
        let what = format!(
            "{key} = {} {unit} is {} times a solid steel disc of its reference diameter and face width ({} {unit})",
            readable(value),
            readable(ratio),
            readable(of_blank)
        );
        if ratio > BLANK_REFUSED {
            let plausible = |x: f64| x / of_blank <= BLANK_WARNED;
            return Err(Error::invalid(&entry, format!("{what}: a gear's {key} is in {unit}{}", slip(value, plausible, unit))));
        }
        if !(1.0 / BLANK_REFUSED..=BLANK_WARNED).contains(&ratio) {
            warnings.push(format!("{entry}: {what}"));
        }
    }
    if g.form == GearForm::External {
        let s_an = tip_thickness(g);
        if s_an <= 0.0 {
            return Err(Error::invalid(
                &entry,
                format!(
                    "its teeth are pointed: the tip thickness is {} mm (profile_shift {} and addendum_coefficient {} on z {}): lower them",
                    readable(1e3 * s_an),
                    g.profile_shift,
                    g.addendum_coefficient,
                    g.teeth
                ),
            ));
        }
        if s_an < THIN_TIP * m {
            warnings.push(format!(
                "{entry}: the tooth tip is {} mm thick, {:.2} of the module (below {THIN_TIP} m_n tips are brittle and nearly pointed)",
                readable(1e3 * s_an),
                s_an / m
            ));
        }
    }
    Ok(warnings)
}

/// A mesh's stiffness against ISO 6336-1's estimate for its gears, and its static TE against
/// the size of the teeth. Returns the warnings.
pub fn check_mesh(model: &Model, mesh: &Mesh, k_mean: f64, iso: Option<f64>) -> Result<Vec<String>> {
    let entry = format!("mesh '{}'", mesh.name);
    let module = model.gears[mesh.gears[0]].normal_module;
    let mut warnings = Vec::new();
    if mesh.friction_coefficient > LUBRICATED_FRICTION {
        warnings.push(format!(
            "{entry}: friction_coefficient = {} is beyond the {LUBRICATED_FRICTION} that lubricated steel gears reach (their mean coefficient lies about 0.02 to 0.1: ISO/TR 14179-2's for gear oils); the sliding friction here takes an oil film, which a dry contact does not have",
            readable(mesh.friction_coefficient)
        ));
    }
    if let Some(iso) = iso {
        let ratio = k_mean / iso;
        let what = if matches!(mesh.waveform, Waveform::Table { .. }) { "the table's mean stiffness" } else { "k_mean" };
        if !(1.0 / STIFFNESS_REFUSED..=STIFFNESS_REFUSED).contains(&ratio) {
            let near = |k: f64| (k / iso) > 1.0 / STIFFNESS_WARNED && (k / iso) < STIFFNESS_WARNED;
            return Err(Error::invalid(
                &entry,
                format!(
                    "{what} = {} N/m is {} times ISO 6336-1's {} N/m for these gears: a mesh stiffness is in N/m along the tooth normal (1 N/um is 1e6 N/m){}",
                    readable(k_mean),
                    readable(ratio),
                    readable(iso),
                    slip(k_mean, near, "N/m")
                ),
            ));
        }
        if !(1.0 / STIFFNESS_WARNED..=STIFFNESS_WARNED).contains(&ratio) {
            warnings.push(format!(
                "{entry}: {what} = {} N/m is {} times ISO 6336-1's {} N/m for these gears",
                readable(k_mean),
                readable(ratio),
                readable(iso)
            ));
        }
    }
    let parts = static_te_parts(mesh);
    let ste: f64 = parts.iter().map(|p| p.1).sum();
    if ste > 0.5 * module {
        let small = |e: f64| e < 0.05 * module;
        let (key, largest) = parts.iter().copied().fold(("", 0.0), |a, p| if p.1 > a.1 { p } else { a });
        return Err(Error::invalid(
            &entry,
            format!(
                "the static transmission error reaches {} m, {} modules, {} m of it from {key}: TE is a few micrometres, in m (1 um is 1e-6 m){}",
                readable(ste),
                readable(ste / module),
                readable(largest),
                slip(largest, small, "m")
            ),
        ));
    }
    Ok(warnings)
}

/// The parts of the largest static TE a mesh's file gives, m, by the keys that give them: the
/// mean, the harmonics, the path error, a table's TE column.
fn static_te_parts(mesh: &Mesh) -> [(&'static str, f64); 4] {
    let harmonics: f64 = mesh.ste.cos.iter().chain(&mesh.ste.sin).map(|x| x.abs()).sum();
    let table = match &mesh.waveform {
        Waveform::Table { table, .. } => table.ste.iter().flatten().fold(0.0, |a: f64, e| a.max(e.abs())),
        _ => 0.0,
    };
    [("ste_mean", mesh.ste.mean.abs()), ("ste_cos and ste_sin", harmonics), ("te_amplitude", mesh.te_amplitude.abs()), ("the table's TE column", table)]
}

/// Young's modulus and Poisson's ratio of steel give the elasticity factor Z_E = 189.8 sqrt(MPa)
/// (ISO 6336-2).
const Z_E: f64 = 189.8e3;

/// sigma_H0 / sqrt(F_n) of ISO 6336-2's nominal contact stress
/// sigma_H0 = Z_H Z_E Z_eps Z_beta sqrt(F_t (u +- 1) / (d_1 b u)), F_t = F_n cos(beta_b) cos(alpha_t)
/// the tangential force at the reference circle, Pa / N^0.5; None where the standard does not
/// cover the kind of mesh (a face gear).
pub fn contact_stress_per_root_force([a, b]: [&Gear; 2], kind: &crate::physics::mesh::MeshKind, g: &MeshGeometry) -> Option<f64> {
    let sign = kind.physics().iso_contact_sign()?;
    let internal = sign < 0.0;
    // The pinion: the external gear of an internal pair, the smaller of an external one.
    let (pinion, wheel) = match (internal, a.form == GearForm::Internal) {
        (true, true) => (b, a),
        (true, false) => (a, b),
        (false, _) if a.teeth <= b.teeth => (a, b),
        (false, _) => (b, a),
    };
    let u = f64::from(wheel.teeth) / f64::from(pinion.teeth);
    let (alpha_t, alpha_wt, beta_b) = (g.transverse_pressure_angle, g.working_pressure_angle, g.base_helix_angle);
    let z_h = (2.0 * beta_b.cos() * alpha_wt.cos() / (alpha_t.cos().powi(2) * alpha_wt.sin())).sqrt();
    let (eps_a, eps_b) = (g.transverse_contact_ratio, g.overlap_ratio);
    let z_eps = if eps_b < 1.0 { ((4.0 - eps_a) / 3.0 * (1.0 - eps_b) + eps_b / eps_a).sqrt() } else { (1.0 / eps_a).sqrt() };
    // [ISO 6336-2] of 2006: Z_beta = sqrt(cos beta).
    let z_beta = pinion.helix_angle.cos().sqrt();
    let ratio = (u + sign) / u;
    let width = a.face_width.min(b.face_width);
    Some(z_h * Z_E * z_eps * z_beta * (beta_b.cos() * alpha_t.cos() * ratio / (reference_diameter(pinion) * width)).sqrt())
}

/// A nominal contact stress this far beyond what case-hardened steel carries (sigma_H,lim about
/// 1500 MPa, ISO 6336-5) is warned about, Pa.
pub const CONTACT_STRESS_WARNED: f64 = 2500e6;

/// What a mesh's file gives of its teeth's friction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToothFriction {
    Constant(f64),
    /// ISO/TR 14179-2's coefficient: the oil's dynamic viscosity (Pa s), the flanks' Ra (m).
    Iso {
        viscosity: f64,
        roughness: f64,
    },
}

/// A gear oil's dynamic viscosity at its running temperature, Pa s (from a thin ATF hot to a
/// heavy gear oil cold), and the arithmetic mean roughness of gear flanks, m (superfinished to
/// hobbed).
const OIL_VISCOSITY: (f64, f64) = (5e-4, 2.0);
const FLANK_ROUGHNESS: (f64, f64) = (2e-8, 1e-5);

/// A value of `key` inside its plausible `range` (of `what`), or why not with the unit slip
/// that would bring it there.
fn inside(key: &str, value: f64, unit: &str, (lo, hi): (f64, f64), what: &str) -> std::result::Result<(), String> {
    let plausible = |v: f64| (lo..=hi).contains(&v);
    if plausible(value) {
        return Ok(());
    }
    Err(format!("{key} = {} {unit} lies outside [{}, {}] {unit}, {what}{}", readable(value), readable(lo), readable(hi), slip(value, plausible, unit)))
}

/// The largest mean tooth friction coefficient of lubricated steel gears: ISO/TR 14179-2's mean
/// coefficient for gear oils lies about 0.02 to 0.1 ([ISO/TR 14179-2]).
const LUBRICATED_FRICTION: f64 = 0.15;

/// The friction a mesh's numbers give: none, a constant coefficient, or ISO/TR 14179-2's with
/// a plausible viscosity and roughness.
pub fn check_tooth_friction(m: &Mesh) -> std::result::Result<Option<ToothFriction>, String> {
    let given = |x: f64| (x != 0.0).then_some(x);
    match (m.friction_coefficient, given(m.oil_viscosity), given(m.roughness)) {
        (0.0, None, _) => Ok(None),
        (mu, None, _) => Ok(Some(ToothFriction::Constant(mu))),
        (mu, Some(_), _) if mu != 0.0 => Err(format!(
            "friction_coefficient = {} and oil_viscosity both given: give a constant friction_coefficient, or oil_viscosity and roughness for ISO/TR 14179-2's coefficient, which follows the load and speed",
            readable(mu)
        )),
        (_, Some(_), None) => Err("oil_viscosity needs roughness, the flanks' mean arithmetic roughness Ra in m (ground flanks: about 0.4 um = 4e-7 m)".into()),
        (_, Some(eta), Some(ra)) => {
            inside("oil_viscosity", eta, "Pa s", OIL_VISCOSITY, "a gear oil's dynamic viscosity at its running temperature (30 mPa s is 0.03 Pa s)")?;
            inside("roughness", ra, "m", FLANK_ROUGHNESS, "the mean roughness Ra of gear flanks (0.4 um is 4e-7 m)")?;
            Ok(Some(ToothFriction::Iso { viscosity: eta, roughness: ra }))
        }
    }
}

/// A rolling bearing's mean diameter, m (a needle bearing of a small pinion to a slewing ring).
const BEARING_DIAMETER: (f64, f64) = (3e-3, 3.0);

/// A bearing's losses, (drag torque, coefficient, mean diameter), where it has any: a
/// load-dependent loss needs the bearing's plausible mean diameter.
pub fn check_bearing_friction(b: &Bearing) -> Result<Option<(f64, f64, f64)>> {
    let entry = || format!("bearing '{}'", b.name);
    if b.drag_torque == 0.0 && b.friction_coefficient == 0.0 {
        return Ok(None);
    }
    let diameter = match (b.friction_coefficient, (b.mean_diameter != 0.0).then_some(b.mean_diameter)) {
        (mu, None) if mu > 0.0 => {
            return Err(Error::invalid(entry(), "friction_coefficient needs mean_diameter, the bearing's mean diameter d_m in m (its loss is mu |F| d_m / 2)"));
        }
        (_, Some(d)) => {
            inside("mean_diameter", d, "m", BEARING_DIAMETER, "the mean diameters of rolling bearings").map_err(|e| Error::invalid(entry(), e))?;
            d
        }
        (_, None) => 0.0,
    };
    Ok(Some((b.drag_torque, b.friction_coefficient, diameter)))
}
