//! Mean mesh stiffness from geometry: ISO 6336-1:2006, sec. 9 (method B), checked against
//! ISO/TR 6336-30 Example 1 by the tests.

use super::geometry::{base_helix_angle, MeshGeometry};
use crate::model::{Gear, GearForm};

/// Coefficients C1..C9 of the fit for the minimum flexibility q' of a tooth pair, mm um/N
/// (ISO 6336-1 Table 9).
const C: [f64; 9] = [0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182];
/// Theoretical correction factor C_M (ISO 6336-1 eq. 67).
const C_M: f64 = 0.8;

/// Stiffness values per unit face width, N/(mm um), as ISO 6336-1 states them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Iso6336Stiffness {
    /// Theoretical single stiffness c'_th = 1 / q'.
    pub single_theoretical: f64,
    /// Single stiffness c' = c'_th C_M C_R C_B cos(beta).
    pub single: f64,
    /// Mesh stiffness for the transverse load, c_gamma_alpha = c' (0.75 eps_alpha + 0.25).
    pub mesh_alpha: f64,
    /// Mesh stiffness for the face load, c_gamma_beta = 0.85 c_gamma_alpha.
    pub mesh_beta: f64,
}

/// Blank factor C_R = 1 + ln(b_s / b) / (5 exp(s_R / (5 m_n))) (ISO 6336-1 eq. 70), 1 for a
/// solid blank.
fn blank_factor(g: &Gear) -> f64 {
    match g.webbed {
        Some(blank) => {
            let ratio = (blank.web_width / g.face_width).clamp(0.2, 1.2);
            let rim = (blank.rim_thickness / g.normal_module).max(1.0);
            1.0 + ratio.ln() / (5.0 * (rim / 5.0).exp())
        }
        None => 1.0,
    }
}

/// Basic rack factor C_B = [1 + 0.5 (1.2 - h_fP/m_n)] [1 - 0.02 (20 deg - alpha_n)] (eq. 71).
fn rack_factor(g: &Gear) -> f64 {
    (1.0 + 0.5 * (1.2 - g.dedendum_coefficient)) * (1.0 - 0.02 * (20.0 - g.normal_pressure_angle.to_degrees()))
}

pub fn iso6336(a: &Gear, b: &Gear, geometry: &MeshGeometry) -> Iso6336Stiffness {
    let beta = a.helix_angle;
    let beta_b = base_helix_angle(a);
    // Virtual numbers of teeth z_n = z / (cos^2 beta_b cos beta); 1/z_n = 0 for an internal gear.
    let inverse_virtual = |g: &Gear| if g.form == GearForm::Internal { 0.0 } else { beta_b.cos().powi(2) * beta.cos() / f64::from(g.teeth) };
    // Pinion (the smaller) first, as in the fit.
    let (p, w) = if a.teeth <= b.teeth && a.form != GearForm::Internal { (a, b) } else { (b, a) };
    let (x1, x2) = (p.profile_shift, w.profile_shift);
    let (n1, n2) = (inverse_virtual(p), inverse_virtual(w));
    let q = C[0] + C[1] * n1 + C[2] * n2 + C[3] * x1 + C[4] * x1 * n1 + C[5] * x2 + C[6] * x2 * n2 + C[7] * x1 * x1 + C[8] * x2 * x2;
    let single_theoretical = 1.0 / q;
    let c_r = 0.5 * (blank_factor(a) + blank_factor(b));
    let c_b = 0.5 * (rack_factor(a) + rack_factor(b));
    let single = single_theoretical * C_M * c_r * c_b * beta.cos();
    let mesh_alpha = single * (0.75 * geometry.transverse_contact_ratio + 0.25);
    Iso6336Stiffness { single_theoretical, single, mesh_alpha, mesh_beta: 0.85 * mesh_alpha }
}

/// Mean normal-plane mesh stiffness, N/m, from c_gamma_alpha: ISO's stiffness relates the
/// transverse load to the transverse deflection (it enters the resonance speed with the mass
/// reduced to the transverse line of action, ISO 6336-1 eq. 30), so k_n = c_gamma_alpha b /
/// cos^2(beta_b) for our rank-one term along the tooth normal.
pub fn mean_mesh_stiffness(a: &Gear, b: &Gear, geometry: &MeshGeometry) -> f64 {
    let width_mm = 1e3 * a.face_width.min(b.face_width);
    let n_per_um = iso6336(a, b, geometry).mesh_alpha * width_mm;
    1e6 * n_per_um / geometry.base_helix_angle.cos().powi(2)
}
