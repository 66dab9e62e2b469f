//! The inputs: per port the quantity the master prescribes, its speed (speed-driven) or its
//! torque (torque-driven), with the bound and unit of the port's input descriptions.

use super::{Binding, Causality, Variable};
use crate::model::parameters::PORT_INPUT;
use crate::model::{Model, PortId};
use crate::train::Drive;

pub fn port_input(model: &Model, p: PortId) -> Variable {
    let port = &model.ports[p];
    let n = &port.name;
    let (info, description) = match port.drive {
        Drive::Speed => (&PORT_INPUT[0], format!("prescribed speed at port {n}")),
        Drive::Torque => (&PORT_INPUT[1], format!("torque applied at port {n}, positive in the forward sense of its member, the way it turns when the reference speed is positive (a load is negative)")),
    };
    let mut v = Variable::new(format!("{n}.{}", info.key), description, Binding::PortInput(p), Causality::Input, info.unit, info.display_unit, false);
    v.start = Some(port.start_input());
    v.bound = info.bound();
    v
}
