//! Involute geometry of a cylindrical gear pair: transverse and base angles, radii, working
//! pressure angle and contact ratios (ISO 21771 / ISO 6336-1 definitions; [Nilsson 2013] sec. 2.2-2.3).

use crate::model::{Gear, GearForm};
use crate::train::Hand;
use std::f64::consts::PI;

/// Reference (pitch) diameter d = z m_n / cos(beta).
pub fn reference_diameter(g: &Gear) -> f64 {
    f64::from(g.teeth) * g.normal_module / g.helix_angle.cos()
}

/// Transverse pressure angle: tan(alpha_t) = tan(alpha_n) / cos(beta).
pub fn transverse_pressure_angle(g: &Gear) -> f64 {
    (g.normal_pressure_angle.tan() / g.helix_angle.cos()).atan()
}

/// Transverse base radius r_b = (d/2) cos(alpha_t) ([Nilsson 2013] eq. 2.5).
pub fn base_radius(g: &Gear) -> f64 {
    0.5 * reference_diameter(g) * transverse_pressure_angle(g).cos()
}

/// Tip radius r_a = d/2 + m_n (h_a* + x); for an internal gear d/2 - m_n (h_a* - x).
pub fn tip_radius(g: &Gear) -> f64 {
    if g.form == GearForm::Internal {
        0.5 * reference_diameter(g) - g.normal_module * (g.addendum_coefficient - g.profile_shift)
    } else {
        0.5 * reference_diameter(g) + g.normal_module * (g.addendum_coefficient + g.profile_shift)
    }
}

/// inv(alpha) = tan(alpha) - alpha.
pub fn involute(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// The angle whose involute is `value` (Newton's method from Cheng's starting value).
pub fn inverse_involute(value: f64) -> f64 {
    let mut alpha = (3.0 * value).cbrt();
    for _ in 0..30 {
        let step = (involute(alpha) - value) / alpha.tan().powi(2);
        alpha -= step;
        if step.abs() < 1e-15 {
            break;
        }
    }
    alpha
}

/// Base helix angle: tan(beta_b) = tan(beta) cos(alpha_t).
pub fn base_helix_angle(g: &Gear) -> f64 {
    (g.helix_angle.tan() * transverse_pressure_angle(g).cos()).atan()
}

/// Mass of a steel blank (density 7850 kg/m^3): a disc of the reference diameter and the
/// face width, less the bore.
pub fn blank_mass(g: &Gear) -> f64 {
    const STEEL_DENSITY: f64 = 7850.0;
    let d = reference_diameter(g);
    STEEL_DENSITY * PI / 4.0 * (d * d - g.bore_diameter * g.bore_diameter) * g.face_width
}

/// Polar inertia of a uniform annular disc of mass m: J = m (d^2 + d_bore^2) / 8.
pub fn disc_inertia(g: &Gear, mass: f64) -> f64 {
    let d = reference_diameter(g);
    mass * (d * d + g.bore_diameter * g.bore_diameter) / 8.0
}

pub fn mass(g: &Gear) -> f64 {
    g.mass.unwrap_or_else(|| blank_mass(g))
}

pub fn inertia(g: &Gear) -> f64 {
    g.inertia.unwrap_or_else(|| disc_inertia(g, mass(g)))
}

/// The geometry of one mesh, the first gear driving: a cylindrical pair (external or internal)
/// or a face-gear pair (`mesh::face`).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshGeometry {
    pub base_radius: [f64; 2],
    /// Base helix angle beta_b, rad.
    pub base_helix_angle: f64,
    /// Transverse pressure angle alpha_t at the reference circle, rad.
    pub transverse_pressure_angle: f64,
    /// Transverse working pressure angle alpha_wt, rad.
    pub working_pressure_angle: f64,
    pub center_distance: f64,
    /// Transverse contact ratio eps_alpha, and the transverse base pitch p_bt it counts in, m.
    pub transverse_contact_ratio: f64,
    pub transverse_base_pitch: f64,
    /// Overlap ratio eps_beta = b sin(beta) / (pi m_n).
    pub overlap_ratio: f64,
    /// Where the pitch point lies on the path of contact, m from its start (where the driven
    /// gear's tip meets the driving flank): the approach path g_f, which the sliding reverses at.
    pub approach_path: f64,
}

impl MeshGeometry {
    /// A cylindrical pair, external or internal.
    pub fn cylindrical(a: &Gear, b: &Gear, center_distance: Option<f64>) -> Result<MeshGeometry, String> {
        let pair = format!("gears '{}' and '{}'", a.name, b.name);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
        if !close(a.normal_module, b.normal_module) {
            return Err(format!("{pair} have different normal modules ({} and {} m)", a.normal_module, b.normal_module));
        }
        if !close(a.normal_pressure_angle, b.normal_pressure_angle) {
            return Err(format!(
                "{pair} have different normal pressure angles ({} and {} deg)",
                a.normal_pressure_angle.to_degrees(),
                b.normal_pressure_angle.to_degrees()
            ));
        }
        if !close(a.helix_angle, b.helix_angle) {
            return Err(format!("{pair} have different helix angles ({} and {} deg)", a.helix_angle.to_degrees(), b.helix_angle.to_degrees()));
        }
        let internal = a.form == GearForm::Internal || b.form == GearForm::Internal;
        if a.helix_angle > 0.0 {
            let same_hand = a.hand == b.hand;
            let hand = if a.hand == Some(Hand::Right) { "right" } else { "left" };
            if !internal && same_hand {
                return Err(format!("{pair} are both {hand}-handed; an external helical pair needs opposite hands"));
            }
            if internal && !same_hand {
                return Err(format!("{pair} have opposite hands; an internal helical pair needs the same hand"));
            }
        }
        // (pinion, ring) roles for an internal pair; the ring turns the sums into differences.
        let (p, g) = if b.form == GearForm::Internal { (a, b) } else { (b, a) };
        let sign = if internal { -1.0 } else { 1.0 };
        let rb = [base_radius(a), base_radius(b)];
        let (rb_p, rb_g) = (base_radius(p), base_radius(g));
        let alpha_t = transverse_pressure_angle(a);
        // Sums of teeth and profile shifts; differences (ring minus pinion) for an internal pair.
        let teeth = f64::from(g.teeth) + sign * f64::from(p.teeth);
        let shifts = g.profile_shift + sign * p.profile_shift;
        if teeth <= 0.0 {
            return Err(format!("{pair}: the internal gear needs more teeth than its pinion"));
        }
        let base_sum = rb_p + sign * rb_g;
        let aw = match center_distance {
            Some(aw) => aw,
            None => {
                // inv(alpha_wt) = inv(alpha_t) + 2 tan(alpha_n) (x_1 +- x_2) / (z_1 +- z_2) (ISO 21771).
                let inv_wt = involute(alpha_t) + 2.0 * a.normal_pressure_angle.tan() * shifts / teeth;
                if inv_wt <= 0.0 {
                    return Err(format!("{pair}: the profile shifts give no working pressure angle (inv alpha_wt = {inv_wt:e})"));
                }
                base_sum.abs() / inverse_involute(inv_wt).cos()
            }
        };
        check_center_distance(p, g, aw, internal, base_sum.abs())?;
        let alpha_wt = (base_sum.abs() / aw).acos();
        let line_of_action = aw * alpha_wt.sin();
        let beta = a.helix_angle;
        let transverse_base_pitch = 2.0 * PI * rb[0] / f64::from(a.teeth);
        let mut approach = [0.0; 2];
        for (i, gear) in [p, g].into_iter().enumerate() {
            let (ra, rb_i) = (tip_radius(gear), base_radius(gear));
            if ra <= rb_i {
                return Err(format!("the tip radius {ra} m of gear '{}' does not reach beyond its base radius {rb_i} m", gear.name));
            }
            approach[i] = (ra * ra - rb_i * rb_i).sqrt();
        }
        // The tip of each gear must meet the mate's flank outside the mate's base circle.
        let interference = if internal {
            (approach[1] < line_of_action).then_some(g)
        } else if approach[0] > line_of_action {
            Some(p)
        } else {
            (approach[1] > line_of_action).then_some(g)
        };
        if let Some(gear) = interference {
            return Err(format!(
                "the tip of gear '{}' reaches the mate inside its base circle (involute interference): path of contact beyond a_w sin(alpha_wt) = {line_of_action:.6e} m",
                gear.name
            ));
        }
        let eps_alpha = (approach[0] + sign * approach[1] - sign * line_of_action) / transverse_base_pitch;
        // The path starts at the driven gear's tip: g_f = sqrt(r_a^2 - r_b^2) - r_b tan(alpha_wt) of
        // an external driven gear, the opposite of an internal one (its tip lies inside).
        // The driven gear b is the pinion p of the roles unless it is the ring.
        let (driven, driven_sign) = if b.form == GearForm::Internal { (1, -1.0) } else { (0, 1.0) };
        let approach_path = driven_sign * (approach[driven] - base_radius(b) * alpha_wt.tan());
        let eps_beta = a.face_width.min(b.face_width) * beta.sin() / (PI * a.normal_module);
        if eps_alpha < 1.0 && eps_beta == 0.0 {
            return Err(format!(
                "the transverse contact ratio eps_alpha = {eps_alpha:.4} of the spur pair is below 1: the pair cannot transmit motion continuously"
            ));
        }
        if eps_alpha + eps_beta < 1.0 {
            return Err(format!(
                "the total contact ratio eps_alpha + eps_beta = {eps_alpha:.4} + {eps_beta:.4} is below 1: the pair cannot transmit motion continuously"
            ));
        }
        Ok(MeshGeometry {
            base_radius: rb,
            base_helix_angle: base_helix_angle(a),
            transverse_pressure_angle: alpha_t,
            working_pressure_angle: alpha_wt,
            center_distance: aw,
            transverse_contact_ratio: eps_alpha,
            transverse_base_pitch,
            overlap_ratio: eps_beta,
            approach_path,
        })
    }

    /// Total contact ratio eps_gamma = eps_alpha + eps_beta.
    pub fn contact_ratio(&self) -> f64 {
        self.transverse_contact_ratio + self.overlap_ratio
    }
}

/// A centre distance a pair can run at: beyond the sum (difference, for an internal pair) of
/// the base radii, and with teeth that reach each other: an external pair's tip circles overlap
/// (a < r_a1 + r_a2), an internal pinion's tip circle passes the ring's (a + r_a1 > r_a2); `p`
/// the pinion, `g` the other gear (the ring of an internal pair).
fn check_center_distance(p: &Gear, g: &Gear, aw: f64, internal: bool, base_radii: f64) -> Result<(), String> {
    if aw.is_nan() || aw <= base_radii {
        let between = if internal { "difference" } else { "sum" };
        return Err(format!(
            "center_distance = {} m must exceed {} m, the base radii {between}",
            crate::units::readable(aw),
            crate::units::readable(base_radii)
        ));
    }
    let apart = if internal { aw + tip_radius(p) <= tip_radius(g) } else { aw >= tip_radius(p) + tip_radius(g) };
    if !apart {
        return Ok(());
    }
    let sign = if internal { -1.0 } else { 1.0 };
    let reference = 0.5 * (reference_diameter(g) + sign * reference_diameter(p)).abs();
    let plausible = |a: f64| (0.5..2.0).contains(&(a / reference));
    let hint = [1e-3, 1e-6].into_iter().map(|f| aw * f).find(|&a| plausible(a)).map_or(String::new(), |a| format!(" ({} m?)", crate::units::readable(a)));
    Err(format!(
        "center_distance = {} m leaves the teeth apart (the reference centre distance is {} m){hint}",
        crate::units::readable(aw),
        crate::units::readable(reference)
    ))
}
