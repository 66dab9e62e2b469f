//! An internal pair: a pinion in a ring gear (internal teeth). Both turn the same way; centre
//! distance, tooth sums and the contact path take differences (ISO 21771).

use super::external::helical_normal;
use super::{KindPhysics, NormalFrame};
use crate::model::{Gear, Mesh, Model};
use crate::physics::geometry::MeshGeometry;
use crate::physics::stiffness::mean_mesh_stiffness;
use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Internal {
    /// The ring is the first, driving gear (a set driven from its ring).
    pub ring_drives: bool,
}

impl KindPhysics for Internal {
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
        Some(-1.0)
    }

    fn relative_sense(&self, _: &Model, _: &Mesh) -> f64 {
        1.0
    }

    /// The pitch point lies behind the pinion when the ring is driven: the external direction
    /// turned by 180 deg; when the ring drives, the pitch point lies beyond the pinion and the
    /// force on it points back toward the ring's centre: psi + 180 deg - s (90 deg - alpha_wt).
    fn tooth_normal(&self, frame: &NormalFrame) -> [f64; 3] {
        let tilt = frame.sense * (0.5 * PI - frame.pressure_angle);
        let lambda = if self.ring_drives { frame.installation_angle + PI - tilt } else { frame.installation_angle + tilt + PI };
        helical_normal(lambda, frame)
    }

    /// On the centre line beyond the pinion: psi runs from the pinion to the ring's centre when
    /// the ring is driven, so the pitch point lies at -r_w psi from both centres; from the ring's
    /// centre to the pinion when the ring drives, +r_w psi.
    fn pitch_point(&self, frame: &NormalFrame, geometry: &MeshGeometry) -> Option<[[f64; 2]; 2]> {
        let (radius, e) = super::centre_line(frame, geometry);
        let side = if self.ring_drives { 1.0 } else { -1.0 };
        Some(radius.map(|r| e.map(|c| side * r * c)))
    }
}
