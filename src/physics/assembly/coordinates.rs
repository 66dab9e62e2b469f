//! The generalized coordinates of a model: per member its rotation, per body the translations
//! its bearings (and balance beams, and a planet's pin) allow and the tilts its supports
//! restrain (`Body::tilts`), per balance beam its tilt and axial translation, per torque-driven
//! port the rotation of its node. A body's translations and tilts are those of its centre of
//! mass (`Assembly::body_frames`), which keeps the mass matrix diagonal.

use crate::model::{BeamId, Member, MemberId, Model, PortId};
use crate::train::Drive;

/// What a generalized coordinate is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dof {
    /// Rotation of a member, rad, positive in its running direction.
    Rotation(MemberId),
    /// Translation of a body along x, y or z (axial), m, named by the body's first member: the
    /// global axes, or those of the carrier frame for the bodies of a planetary set.
    Translation(MemberId, Axis),
    /// Tilt of a body about the x or y axis (of the same frame as its translations), rad, named
    /// by the body's first member: small rotations, right-handed about the axis.
    Tilt(MemberId, Axis),
    /// Rotation of the node of a torque-driven port, rad.
    PortRotation(PortId),
    /// Tilt (rad) and axial translation (m) of a balance beam.
    BeamTilt(BeamId),
    BeamTranslation(BeamId),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    X = 0,
    Y = 1,
    Z = 2,
}

pub const AXES: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

/// The coordinates of one member: its rotation and its body's translations and tilts.
#[derive(Debug, Clone, PartialEq)]
pub struct MemberDofs {
    pub rotation: usize,
    pub translation: [Option<usize>; 3],
    /// About x and y; both or neither.
    pub tilt: Option<[usize; 2]>,
}

/// The coordinates of a model, in the order of `dofs`.
#[derive(Debug, Clone, PartialEq)]
pub struct Coordinates {
    pub dofs: Vec<Dof>,
    /// Per member (`MemberId` order).
    pub member_dofs: Vec<MemberDofs>,
    /// Per beam: (tilt, axial translation).
    pub beam_dofs: Vec<(usize, usize)>,
    /// Per port: the node's rotation of a torque-driven port.
    pub port_nodes: Vec<Option<usize>>,
}

/// Whether a body translates along an axis: a bearing on it has stiffness there, a balance beam
/// couples its axial motion, or it is a planet on its pin (radially always, axially with pin_kz).
fn translates(model: &Model, owner: MemberId, axis: Axis) -> bool {
    let body = model.body_of(owner);
    let on_body = |m: MemberId| model.body_of(m) == body;
    let bearing = model.bearings.values().any(|b| on_body(b.member) && b.stiffness[axis as usize].is_some());
    let beam = axis == Axis::Z && model.beams.values().any(|b| b.gears.iter().any(|&g| on_body(g.into())));
    let pin = match model.member(owner) {
        Member::Gear(g) => model.gears[g].planet_of.is_some_and(|p| axis != Axis::Z || model.sets[p.set].pin_kz.is_some()),
        Member::Carrier(_) => false,
    };
    bearing || beam || pin
}

pub fn layout(model: &Model) -> Coordinates {
    let mut dofs = Vec::new();
    let mut member_dofs: Vec<MemberDofs> = Vec::with_capacity(model.member_count());
    for m in model.members() {
        let rotation = dofs.len();
        dofs.push(Dof::Rotation(m));
        // The first member of each body owns the body's translations.
        let owner = model.bodies[model.body_of(m)].members[0];
        let (translation, tilt) = if owner != m {
            (member_dofs[owner.0].translation, member_dofs[owner.0].tilt)
        } else {
            let mut translation = [None; 3];
            for axis in AXES.into_iter().filter(|&axis| translates(model, m, axis)) {
                translation[axis as usize] = Some(dofs.len());
                dofs.push(Dof::Translation(m, axis));
            }
            let tilt = model.bodies[model.body_of(m)].tilts.then(|| {
                dofs.extend([Dof::Tilt(m, Axis::X), Dof::Tilt(m, Axis::Y)]);
                [dofs.len() - 2, dofs.len() - 1]
            });
            (translation, tilt)
        };
        member_dofs.push(MemberDofs { rotation, translation, tilt });
    }
    let mut beam_dofs = Vec::new();
    for b in model.beams.ids() {
        beam_dofs.push((dofs.len(), dofs.len() + 1));
        dofs.push(Dof::BeamTilt(b));
        dofs.push(Dof::BeamTranslation(b));
    }
    let mut port_nodes = Vec::new();
    for (p, port) in model.ports.iter() {
        port_nodes.push((port.drive == Drive::Torque).then(|| {
            dofs.push(Dof::PortRotation(p));
            dofs.len() - 1
        }));
    }
    Coordinates { dofs, member_dofs, beam_dofs, port_nodes }
}
