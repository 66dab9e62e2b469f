//! The kinds of mesh, one file each, behind one set of hooks (`KindPhysics`): its checks, its
//! geometry, how the driven gear turns against the driving one (the speed constraint and the
//! flank sign of the mesh deflection follow from it) and its tooth normal. A new kind is a file
//! here, a variant of `MeshKind` and its arm in `MeshKind::of` and `MeshKind::physics`; the
//! compiler names both matches.

mod external;
mod face;
mod internal;

pub use external::External;
pub use face::Face;
pub use internal::Internal;

use super::geometry::MeshGeometry;
use crate::model::{Gear, GearForm, Mesh, Model};

/// What a mesh is, from the forms and axes of its gears.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MeshKind {
    External(External),
    Internal(Internal),
    Face(Face),
}

/// The quantities a tooth normal is built from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NormalFrame {
    /// Direction psi of the centre line from the first gear to the second, rad.
    pub installation_angle: f64,
    /// Sense of rotation of the driving gear in the frame of the mesh: +1 counter-clockwise.
    pub sense: f64,
    /// The pressure angle the force is inclined by (0 for a tangential line of action), rad.
    pub pressure_angle: f64,
    pub base_helix_angle: f64,
    /// +1 for a right-hand driving gear, -1 left, 0 spur.
    pub hand: f64,
}

/// The physics of one kind of mesh.
pub trait KindPhysics {
    /// The keys and numbers this kind takes, beyond what its geometry checks.
    fn check(&self, model: &Model, mesh: &Mesh) -> Result<(), String>;

    /// Radii, angles and contact ratios of the pair, or why the two gears cannot mesh.
    fn geometry(&self, a: &Gear, b: &Gear, center_distance: Option<f64>) -> Result<MeshGeometry, String>;

    /// The ISO 6336-1 mean stiffness where the standard covers this kind, N/m.
    fn iso_stiffness(&self, a: &Gear, b: &Gear, geometry: &MeshGeometry) -> Option<f64>;

    /// The sign of u +- 1 in ISO 6336-2's contact stress (+1 an external pair, -1 an internal
    /// one), None where the standard does not cover this kind.
    fn iso_contact_sign(&self) -> Option<f64>;

    /// s in z_b w_b = s z_a w_a (physical angular velocities, in the frame of the mesh): -1 for
    /// an external pair, which turns the other way; the kinematic constraint and the sign of the
    /// driven gear's base-radius term in the deflection (-s) follow from it.
    fn relative_sense(&self, model: &Model, mesh: &Mesh) -> f64;

    /// The unit normal (global x, y, z) of the force the first gear exerts on the second.
    fn tooth_normal(&self, frame: &NormalFrame) -> [f64; 3];

    /// The pitch point from each gear's centre in the transverse plane (x, y of the mesh's
    /// frame), m: where the mesh force acts on a body that tilts. None where the kind's tilt is
    /// not modelled (face gears).
    fn pitch_point(&self, frame: &NormalFrame, geometry: &MeshGeometry) -> Option<[[f64; 2]; 2]>;
}

/// The working pitch radii r_w = r_b / cos(alpha_wt) of a cylindrical pair, and the unit vector
/// of its centre line psi.
pub(crate) fn centre_line(frame: &NormalFrame, geometry: &MeshGeometry) -> ([f64; 2], [f64; 2]) {
    let radius = geometry.base_radius.map(|r| r / geometry.working_pressure_angle.cos());
    (radius, [frame.installation_angle.cos(), frame.installation_angle.sin()])
}

impl MeshKind {
    /// The kind of a mesh, or why its gears cannot mesh at all.
    pub fn of(model: &Model, mesh: &Mesh) -> Result<MeshKind, String> {
        let [a, b] = mesh.gears.map(|g| &model.gears[g]);
        let pair = format!("gears '{}' and '{}'", a.name, b.name);
        let face = |g: &Gear| matches!(g.form, GearForm::Face(_));
        match (a.axis, b.form, face(a), b.axis.is_some()) {
            (Some(pinion_axis), GearForm::Face(side), false, false) => Ok(MeshKind::Face(Face { side, pinion_axis })),
            (None, _, false, false) if !face(b) => match (a.form, b.form) {
                (GearForm::Internal, GearForm::Internal) => Err(format!("{pair} are both internal gears")),
                (GearForm::Internal, _) => Ok(MeshKind::Internal(Internal { ring_drives: true })),
                (_, GearForm::Internal) => Ok(MeshKind::Internal(Internal { ring_drives: false })),
                _ => Ok(MeshKind::External(External)),
            },
            (None, _, true, true) => Err(format!("{pair}: in a face-gear mesh the pinion (axis_deg) drives the face gear: list the pinion first")),
            _ => Err(format!("{pair}: a pinion with axis_deg meshes face gears only, and a face gear such a pinion only")),
        }
    }

    pub fn physics(&self) -> &dyn KindPhysics {
        match self {
            MeshKind::External(kind) => kind,
            MeshKind::Internal(kind) => kind,
            MeshKind::Face(kind) => kind,
        }
    }
}
