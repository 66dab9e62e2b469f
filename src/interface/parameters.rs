//! The parameters: every number of the model, from its description (`model::parameters`). A
//! number the file gives is a parameter; one it does not give is derived from the others and
//! is a calculated parameter, so that a master that writes every start value never freezes a
//! derived value.

use super::{Binding, Causality, Variable};
use crate::model::parameters::{info_of, Derivation, Owner, ParameterId, Presence};
use crate::model::Model;
use crate::simulation::Equations;

fn variable(model: &Model, p: ParameterId) -> Option<Variable> {
    let info = info_of(p);
    let name = model.parameter_name(p);
    let description = match p.owner {
        Owner::DesignAngle(i) if !model.design_angles[i].description.is_empty() => model.design_angles[i].description.clone(),
        _ => match p.element {
            Some(i) => format!("{} {}", info.description, i + 1),
            None => info.description.to_string(),
        },
    };
    match model.parameter(p) {
        Presence::Given(value) => {
            let mut v = Variable::new(name, description, Binding::Parameter(p), Causality::Parameter, info.unit, info.display_unit, info.integer);
            v.start = Some(value);
            v.bound = info.bound();
            Some(v)
        }
        Presence::Derived => {
            let (_, derived) = info.derived.expect("a derived parameter says what it is derived from");
            let mut v =
                Variable::new(name, derived.to_string(), Binding::Derived(p), Causality::CalculatedParameter, info.unit, info.display_unit, info.integer);
            v.bound = info.bound();
            Some(v)
        }
        Presence::Absent => None,
    }
}

/// The parameters, owner by owner in the order of the FMU's variable table.
pub fn parameters(model: &Model) -> Vec<Variable> {
    model.all_parameters().into_iter().filter_map(|p| variable(model, p)).collect()
}

/// The value of a derived parameter (SI), from the assembled equations.
pub fn derived_value(equations: &Equations, model: &Model, p: ParameterId) -> f64 {
    let (derivation, _) = info_of(p).derived.expect("a derived parameter");
    let asm = &equations.assembly;
    match (derivation, p.owner) {
        (Derivation::BlankMass, Owner::Gear(g)) => asm.member_mass[g.0],
        (Derivation::BlankInertia, Owner::Gear(g)) => asm.member_inertia[g.0],
        (Derivation::CenterDistance, Owner::Mesh(m)) => asm.meshes[m.0].geometry.center_distance,
        (Derivation::IsoStiffness, Owner::Mesh(m)) => {
            let element = &asm.meshes[m.0];
            let [a, b] = model.meshes[m].gears.map(|g| &model.gears[g]);
            element.kind.physics().iso_stiffness(a, b, &element.geometry).unwrap_or(f64::NAN)
        }
        (Derivation::InstallationAngle, Owner::Mesh(m)) => model.angle(&model.meshes[m].installation_angle).unwrap_or(f64::NAN),
        (Derivation::MeshPhase, Owner::Mesh(m)) => model.angle(&model.meshes[m].phase).unwrap_or(f64::NAN),
        (derivation, owner) => unreachable!("{derivation:?} is no derivation of {owner:?}"),
    }
}
