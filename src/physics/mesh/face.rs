//! An orthogonal face-gear mesh ([Jin et al. 2018]): a spur pinion whose axis lies in the global
//! xy-plane (`axis_deg`) drives a face gear whose axis is global z, above (`face = "down"`) or
//! below (`"up"`) it. At the pitch point, at the face gear's pitch radius r_f = m z_f / 2, the
//! face gear moves with the pinion's pitch circle (r_p = m z_p / 2): the tooth normal lies in
//! the pinion's transverse plane, inclined by alpha_n from the common tangent, so the base radii
//! along it are r_p cos alpha_n and r_f cos alpha_n.

use super::{KindPhysics, NormalFrame};
use crate::model::{Gear, GearForm, Mesh, Model, Waveform};
use crate::physics::geometry::{tip_radius, MeshGeometry};
use crate::train::FaceSide;
use crate::units::readable;
use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Face {
    pub side: FaceSide,
    /// The pinion's axis in the xy-plane, rad.
    pub pinion_axis: f64,
}

impl KindPhysics for Face {
    fn check(&self, model: &Model, mesh: &Mesh) -> Result<(), String> {
        let [a, b] = mesh.gears.map(|g| &model.gears[g]);
        if mesh.center_distance.is_some() {
            return Err(format!(
                "gears '{}' and '{}' form a face-gear mesh, whose centre distance is the face gear's pitch radius: give no center_distance",
                a.name, b.name
            ));
        }
        if mesh.k_mean.is_none() || matches!(mesh.waveform, Waveform::ContactLines | Waveform::Flanks { .. }) {
            return Err("a face-gear mesh needs k_mean (ISO 6336-1 does not cover face gears) and a fourier, rectangular or table waveform".into());
        }
        let psi = model.angle(&mesh.installation_angle).ok_or("installation_angle_deg is not finite at the design angles' values")?;
        let axis = self.pinion_axis;
        if (psi - axis).sin().abs() > 1e-9 {
            return Err(format!(
                "installation_angle_deg = {} must lie along the pinion's axis_deg = {} (or opposite): the face gear's axis meets the pinion's",
                readable(psi.to_degrees()),
                readable(axis.to_degrees())
            ));
        }
        Ok(())
    }

    /// The face gear's profile meets the pinion like a rack:
    /// eps_alpha = (sqrt(r_a^2 - r_b^2) - r_p sin alpha + h_a* m / sin alpha) / (pi m cos alpha).
    fn geometry(&self, p: &Gear, f: &Gear, _: Option<f64>) -> Result<MeshGeometry, String> {
        let pair = format!("gears '{}' and '{}'", p.name, f.name);
        let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * x.abs().max(y.abs());
        if !close(p.normal_module, f.normal_module) || !close(p.normal_pressure_angle, f.normal_pressure_angle) {
            return Err(format!("{pair} need one module and one pressure angle"));
        }
        if p.helix_angle != 0.0 || f.helix_angle != 0.0 || p.form != GearForm::External || p.profile_shift != 0.0 || f.profile_shift != 0.0 {
            return Err(format!(
                "{pair}: a face-gear mesh takes a spur pinion without profile shift (helix_angle_deg = 0, profile_shift = 0) and an external face gear"
            ));
        }
        let m = p.normal_module;
        let alpha = p.normal_pressure_angle;
        let (r_p, r_f) = (0.5 * m * f64::from(p.teeth), 0.5 * m * f64::from(f.teeth));
        let (r_a, r_b) = (tip_radius(p), r_p * alpha.cos());
        let base_pitch = PI * m * alpha.cos();
        let eps_alpha = ((r_a * r_a - r_b * r_b).sqrt() - r_p * alpha.sin() + f.addendum_coefficient * m / alpha.sin()) / base_pitch;
        if eps_alpha < 1.0 {
            return Err(format!("{pair}: the contact ratio eps_alpha = {eps_alpha:.4} of the face-gear mesh is below 1"));
        }
        Ok(MeshGeometry {
            base_radius: [r_b, r_f * alpha.cos()],
            base_helix_angle: 0.0,
            transverse_pressure_angle: alpha,
            working_pressure_angle: alpha,
            center_distance: r_f,
            transverse_contact_ratio: eps_alpha,
            transverse_base_pitch: base_pitch,
            overlap_ratio: 0.0,
            // The face gear's sliding is not modelled (`friction` refuses it).
            approach_path: f64::NAN,
        })
    }

    fn iso_stiffness(&self, _: &Gear, _: &Gear, _: &MeshGeometry) -> Option<f64> {
        None
    }

    fn iso_contact_sign(&self) -> Option<f64> {
        None
    }

    /// z_f w_f = s z_p w_p with s = +1 when the face gear lies above the pinion's axis and on the
    /// side the axis points to (each sense about the gear's own axis).
    fn relative_sense(&self, model: &Model, mesh: &Mesh) -> f64 {
        let psi = model.angle(&mesh.installation_angle).expect("checked when assembled");
        self.side.above() * (psi - self.pinion_axis).cos().signum()
    }

    /// [Jin et al. 2018] eq. 2 (its F_mx, F_mz on the pinion): along the pinion's surface motion at the
    /// pitch point, t = s h (e_a x e_z), h = +1 when the face gear lies above the pinion, tilted by
    /// alpha_n toward h e_z, which pushes the two apart.
    fn pitch_point(&self, _: &NormalFrame, _: &MeshGeometry) -> Option<[[f64; 2]; 2]> {
        None
    }

    fn tooth_normal(&self, frame: &NormalFrame) -> [f64; 3] {
        let (above, axis) = (self.side.above(), self.pinion_axis);
        let (c, s) = (frame.pressure_angle.cos(), frame.pressure_angle.sin());
        [c * frame.sense * above * axis.sin(), -c * frame.sense * above * axis.cos(), s * above]
    }
}
