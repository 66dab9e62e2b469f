//! The calculated parameters of the assembled model: natural modes and what labels them, gear
//! and mesh geometry. (Parameters the file does not give are calculated too: `parameters`.)

use super::{Binding, Causality, Row, Variable};
use crate::model::{GearId, MeshId, Model};
use crate::physics::geometry;
use crate::simulation::Equations;
use crate::units::Unit;

/// A calculated parameter: its value (SI) for entity `index` of the assembled model.
pub type CalculatedRow = Row<fn(&Equations, &Model, usize) -> f64>;

macro_rules! row {
    ($key:literal, $describe:expr, $unit:expr, $display:expr, $value:expr) => {
        CalculatedRow { key: $key, describe: $describe, unit: $unit, display_unit: $display, integer: false, value: $value }
    };
}

/// The parts a mode's kinetic energy is counted in (1-based): gears, port nodes, beams, carriers.
fn parts(model: &Model) -> String {
    let names = model
        .gears
        .values()
        .map(|g| g.name.as_str())
        .chain(model.ports.values().map(|p| p.name.as_str()))
        .chain(model.beams.values().map(|b| b.name.as_str()))
        .chain(model.sets.values().map(|s| s.carrier.as_str()));
    names.enumerate().map(|(i, name)| format!("{} = {name}", i + 1)).collect::<Vec<_>>().join(", ")
}

static MODE: [CalculatedRow; 8] = [
    row!(
        "frequency",
        |_, i| format!("natural frequency {} of the mean-stiffness system (ascending, rigid-body modes left out)", i + 1),
        Unit::Hertz,
        None,
        |e, _, i| e.modes[i].frequency
    ),
    row!("torsional", |_, i| format!("fraction of the kinetic energy of mode {} in rotations", i + 1), Unit::One, None, |e, _, i| e.mode_energies[i].torsional),
    row!("lateral", |_, i| format!("fraction of the kinetic energy of mode {} in lateral (x, y) translations", i + 1), Unit::One, None, |e, _, i| e
        .mode_energies[i]
        .lateral),
    row!("axial", |_, i| format!("fraction of the kinetic energy of mode {} in axial translations and balance beams", i + 1), Unit::One, None, |e, _, i| e
        .mode_energies[i]
        .axial),
    row!("tilt", |_, i| format!("fraction of the kinetic energy of mode {} in the tilts of bodies", i + 1), Unit::One, None, |e, _, i| e.mode_energies[i].tilt),
    row!("mesh_strain", |_, i| format!("fraction of the strain energy of mode {} in the tooth springs (mean stiffness)", i + 1), Unit::One, None, |e, _, i| e
        .mode_energies[i]
        .mesh_strain),
    row!(
        "bearing_strain",
        |_, i| format!("fraction of the strain energy of mode {} in the bearings (the rest is in shafts and beams)", i + 1),
        Unit::One,
        None,
        |e, _, i| e.mode_energies[i].bearing_strain
    ),
    CalculatedRow {
        key: "part",
        describe: |m, i| format!("part with the largest share of the kinetic energy of mode {}: {}", i + 1, parts(m)),
        unit: Unit::One,
        display_unit: None,
        integer: true,
        value: |e, _, i| (e.mode_energies[i].dominant_part() + 1) as f64,
    },
];

static GEAR: [CalculatedRow; 1] =
    [row!("base_radius", |_, _| "transverse base radius".into(), Unit::Metre, Some("mm"), |_, m, g| geometry::base_radius(&m.gears[GearId(g)]))];

static MESH: [CalculatedRow; 5] = [
    row!("base_helix_angle", |_, _| "helix angle at the base cylinder".into(), Unit::Radian, Some("deg"), |e, _, m| e.assembly.meshes[m]
        .geometry
        .base_helix_angle),
    row!("contact_ratio", |_, _| "total contact ratio eps_alpha + eps_beta".into(), Unit::One, None, |e, _, m| e.assembly.meshes[m].geometry.contact_ratio()),
    row!("transverse_contact_ratio", |_, _| "transverse contact ratio eps_alpha".into(), Unit::One, None, |e, _, m| e.assembly.meshes[m]
        .geometry
        .transverse_contact_ratio),
    row!("overlap_ratio", |_, _| "overlap ratio eps_beta = b sin(beta) / (pi m_n)".into(), Unit::One, None, |e, _, m| e.assembly.meshes[m]
        .geometry
        .overlap_ratio),
    row!("working_pressure_angle", |_, _| "transverse working pressure angle".into(), Unit::Radian, Some("deg"), |e, _, m| e.assembly.meshes[m]
        .geometry
        .working_pressure_angle),
];

fn variable(model: &Model, name: String, row: &'static CalculatedRow, index: usize) -> Variable {
    row.variable(model, name, index, Binding::Calculated(row, index), Causality::CalculatedParameter)
}

/// The modes (their count is structural: one per coordinate, less a free train's rigid-body
/// mode), then gear and mesh geometry.
pub fn calculated(model: &Model, equations: &Equations) -> Vec<Variable> {
    let mut out = Vec::new();
    for i in 0..equations.modes.len() {
        out.extend(MODE.iter().map(|row| variable(model, format!("mode[{}].{}", i + 1, row.key), row, i)));
    }
    for (g, gear) in model.gears.iter() {
        out.extend(GEAR.iter().map(|row| variable(model, format!("{}.{}", gear.name, row.key), row, g.0)));
    }
    for (m, mesh) in model.meshes.iter() {
        let MeshId(i) = m;
        out.extend(MESH.iter().map(|row| variable(model, format!("{}.{}", mesh.name, row.key), row, i)));
    }
    out
}
