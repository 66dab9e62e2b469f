//! Bodies that tilt: where their centre of mass sits along the axis, their diametral inertia,
//! and the gyroscopic moments of their spin.
//!
//! A body's translations and tilts are those of its centre of mass z_c (mass-weighted over its
//! gears' axial positions), so that the mass matrix stays diagonal: the tilt inertia is
//! I_d = sum_g (I_d,g + m_g (z_g - z_c)^2) with a gear's own I_d,g = I_p,g / 2 + m_g b_g^2 / 12
//! (a disc or an annulus of width b). A point at axial offset d = z - z_c on the axis moves by
//! (theta_y d, -theta_x d): the small rotation theta x (0, 0, d).

use crate::model::{BodyId, Member, Model};
use crate::physics::geometry;

/// Where a body's coordinates refer to along its axis, m (0 for a body that does not tilt).
pub fn reference_positions(model: &Model) -> Vec<f64> {
    model
        .bodies
        .values()
        .map(|body| {
            let (mut mass, mut moment) = (0.0, 0.0);
            for &m in &body.members {
                if let Member::Gear(g) = model.member(m) {
                    let gear = &model.gears[g];
                    let m_g = geometry::mass(gear);
                    mass += m_g;
                    moment += m_g * gear.axial_position.unwrap_or(0.0);
                }
            }
            if mass > 0.0 {
                moment / mass
            } else {
                0.0
            }
        })
        .collect()
}

/// The diametral moment of inertia of a body about its centre of mass, kg m^2.
pub fn diametral_inertia(model: &Model, body: BodyId, reference: f64) -> f64 {
    model.bodies[body]
        .members
        .iter()
        .map(|&m| match model.member(m) {
            Member::Gear(g) => {
                let gear = &model.gears[g];
                let m_g = geometry::mass(gear);
                let d = gear.axial_position.unwrap_or(0.0) - reference;
                0.5 * geometry::inertia(gear) + m_g * (gear.face_width.powi(2) / 12.0 + d * d)
            }
            Member::Carrier(s) => 0.5 * model.sets[s].carrier_inertia,
        })
        .sum()
}

/// A body that tilts, with what its tilt equations hold beyond the springs: in a frame turning
/// at Omega_c (a planet's carrier; 0 for the housing), a body spinning at Omega_p (both about
/// +z, counter-clockwise positive) obeys, to first order in the tilt
///
///   I_d theta_x'' + G theta_y' + S theta_x + E theta_y = M_x
///   I_d theta_y'' - G theta_x' + S theta_y - E theta_x = M_y
///
/// with G = I_p Omega_p - 2 I_d Omega_c, S = (I_p Omega_p - I_d Omega_c) Omega_c and
/// E = I_p Omega_p' - I_d Omega_c' (the rate of its angular momentum H = I_d w_perp + I_p Omega_p e_z,
/// w_perp = (theta_x' - Omega_c theta_y, theta_y' + Omega_c theta_x), seen from the turning frame).
/// Without a frame, G = I_p Omega: the gyroscopic coupling that splits forward and backward whirl.
#[derive(Debug, Clone, PartialEq)]
pub struct TiltingBody {
    pub body: BodyId,
    /// The coordinates theta_x, theta_y.
    pub tilt: [usize; 2],
    pub polar_inertia: f64,
    pub diametral_inertia: f64,
    /// Spin Omega_p and frame rate Omega_c per unit reference speed.
    pub spin_per_theta: f64,
    pub frame_per_theta: f64,
}

impl TiltingBody {
    /// G, S and E at reference speed and acceleration omega, alpha.
    pub fn coefficients(&self, omega: f64, alpha: f64) -> (f64, f64, f64) {
        let (spin, frame) = (self.spin_per_theta * omega, self.frame_per_theta * omega);
        let gyroscopic = self.polar_inertia * spin - 2.0 * self.diametral_inertia * frame;
        let stiffness = (self.polar_inertia * spin - self.diametral_inertia * frame) * frame;
        let euler = (self.polar_inertia * self.spin_per_theta - self.diametral_inertia * self.frame_per_theta) * alpha;
        (gyroscopic, stiffness, euler)
    }

    /// The gyroscopic coefficient of the spin alone, I_p Omega_p: what the modes take (they
    /// leave out the carrier frame's inertial terms, for translations and tilts alike).
    pub fn spin_gyroscopic(&self, omega: f64) -> f64 {
        self.polar_inertia * self.spin_per_theta * omega
    }

    /// Adds the inertial moments -G theta' x-terms, -S theta, -E theta to `force`.
    pub fn add_inertial_moments(&self, omega: f64, alpha: f64, u: &[f64], du: &[f64], force: &mut [f64]) {
        let (g, s, e) = self.coefficients(omega, alpha);
        let [x, y] = self.tilt;
        force[x] -= g * du[y] + s * u[x] + e * u[y];
        force[y] -= -g * du[x] + s * u[y] - e * u[x];
    }
}
