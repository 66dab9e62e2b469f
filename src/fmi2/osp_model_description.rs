//! The Open Simulation Platform's model description (OSP-IS 1.0, `OspModelDescription`): each
//! port of the train as an angular mechanical port, a variable group of its torque and its
//! speed, so that a libcosim system structure connects two ports in one VariableGroupConnection.
//!
//! libcosim pairs the two groups' members by position (torque with torque, speed with speed)
//! and sets the direction by causality, without a change of sign. So a speed-driven port (speed
//! in) offers its reaction torque (out), the torque the train applies to what drives it, and a
//! torque-driven port (torque in) its speed (out): one FMU's torque-driven port connected to
//! another's speed-driven port then gets action and reaction right. libcosim reads the file
//! beside the .fmu, named `<modelName>_OspModelDescription.xml`, never from inside the archive.

use super::model_description::{base_unit, Xml};
use crate::model::Model;
use crate::train::Drive;
use crate::units::{Unit, UNITS};

/// The OspModelDescription.xml of a train's FMU.
pub fn osp_model_description(model: &Model) -> String {
    let mut x = Xml::new();
    x.open("OspModelDescription", &[("xmlns", "https://open-simulation-platform.com/OspModelDescription/1.0.0".into()), ("version", "1.0".into())]);
    x.open("UnitDefinitions", &[]);
    for u in UNITS.iter().filter(|u| matches!(u.unit, Unit::NewtonMetre | Unit::RadianPerSecond)) {
        x.open("Unit", &[("name", u.name.into())]);
        x.empty("BaseUnit", &base_unit(u));
        x.close("Unit");
    }
    x.close("UnitDefinitions");
    x.open("VariableGroups", &[]);
    for port in model.ports.values() {
        let torque = match port.drive {
            Drive::Speed => "reaction_torque",
            Drive::Torque => "torque",
        };
        x.open("AngularMechanicalPort", &[("name", port.name.clone())]);
        // Group names are unique in the file (libcosim finds nested groups by name): the
        // variables' own names.
        for (group, key, unit) in [("Torque", torque, "N.m"), ("AngularVelocity", "speed", "rad/s")] {
            let variable = format!("{}.{key}", port.name);
            x.open(group, &[("name", variable.clone())]);
            x.empty("Variable", &[("ref", variable), ("unit", unit.into())]);
            x.close(group);
        }
        x.close("AngularMechanicalPort");
    }
    x.close("VariableGroups");
    x.close("OspModelDescription");
    x.finish()
}
