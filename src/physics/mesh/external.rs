//! An external cylindrical pair, spur or helical: the gears turn opposite ways, the line of
//! action is tangent to both base circles at the working pressure angle ([Rashidi & Krantz 1992] eq. 4-6,
//! [Double-input split n.d.] eq. 2-5).

use super::{KindPhysics, NormalFrame};
use crate::model::{Gear, Mesh, Model};
use crate::physics::geometry::MeshGeometry;
use crate::physics::stiffness::mean_mesh_stiffness;
use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct External;

/// The tooth normal of a cylindrical pair along the line of action at lambda in the transverse
/// plane, tilted by the base helix: axial share -s h sin(beta_b), h = +1 right hand.
pub(super) fn helical_normal(lambda: f64, frame: &NormalFrame) -> [f64; 3] {
    let (cb, sb) = (frame.base_helix_angle.cos(), frame.base_helix_angle.sin());
    [cb * lambda.cos(), cb * lambda.sin(), -frame.sense * frame.hand * sb]
}

impl KindPhysics for External {
    fn check(&self, _: &Model, _: &Mesh) -> Result<(), String> {
        Ok(())
    }

    fn geometry(&self, a: &Gear, b: &Gear, center_distance: Option<f64>) -> Result<MeshGeometry, String> {
        MeshGeometry::cylindrical(a, b, center_distance)
    }

    fn iso_stiffness(&self, a: &Gear, b: &Gear, geometry: &MeshGeometry) -> Option<f64> {
        Some(mean_mesh_stiffness(a, b, geometry))
    }

    fn iso_contact_sign(&self) -> Option<f64> {
        Some(1.0)
    }

    fn relative_sense(&self, _: &Model, _: &Mesh) -> f64 {
        -1.0
    }

    /// The driving flank pushes the driven gear along the driving gear's motion at the pitch
    /// point, tilted by the pressure angle so that it pushes the gears apart: from the centre
    /// line psi that is psi + s (90 deg - alpha_wt).
    fn tooth_normal(&self, frame: &NormalFrame) -> [f64; 3] {
        helical_normal(frame.installation_angle + frame.sense * (0.5 * PI - frame.pressure_angle), frame)
    }

    /// On the centre line, r_w,a from the first gear toward the second.
    fn pitch_point(&self, frame: &NormalFrame, geometry: &MeshGeometry) -> Option<[[f64; 2]; 2]> {
        let ([ra, rb], e) = super::centre_line(frame, geometry);
        Some([e.map(|c| ra * c), e.map(|c| -rb * c)])
    }
}
