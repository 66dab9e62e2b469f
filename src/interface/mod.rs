//! The FMU's variable table: one list, built from a resolved model, that the
//! modelDescription.xml writer and the get/set dispatch both read. Value references are
//! positions in the list. Each kind of variable has its file: the inputs of the ports, the
//! outputs (one row per quantity with its evaluation), the calculated parameters, and the
//! parameters, which the model's parameter descriptions give (`model::parameters`).

mod calculated;
mod inputs;
mod outputs;
mod parameters;

pub use calculated::CalculatedRow;
pub use outputs::OutputRow;
pub use parameters::derived_value;

use crate::model::parameters::ParameterId;
use crate::model::{Model, PortId};
use crate::simulation::Equations;
use crate::units::{Bound, Unit};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    /// Changes only at communication points (FMI 2.0 requires it of Integer outputs).
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
}

/// A quantity of one kind of entity (an output, a calculated parameter): its key after the
/// entity's name, its description, unit, display unit, type, and how it is evaluated.
pub struct Row<Evaluate> {
    pub key: &'static str,
    /// The description of the variable of entity `index`.
    pub describe: fn(&Model, usize) -> String,
    pub unit: Unit,
    pub display_unit: Option<&'static str>,
    pub integer: bool,
    pub value: Evaluate,
}

impl<E> std::fmt::Debug for Row<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Row({})", self.key)
    }
}

impl<E> Row<E> {
    fn variable(&'static self, model: &Model, name: String, index: usize, binding: Binding, causality: Causality) -> Variable {
        Variable::new(name, (self.describe)(model, index), binding, causality, self.unit, self.display_unit, self.integer)
    }
}

/// What a variable is bound to.
#[derive(Debug, Clone, Copy)]
pub enum Binding {
    /// A number of the model, read and written by its description.
    Parameter(ParameterId),
    /// A parameter the file does not give, derived from the others (a calculated parameter).
    Derived(ParameterId),
    /// The master's input at a port: speed (speed-driven) or torque (torque-driven).
    PortInput(PortId),
    /// An output: its row and the index of its entity.
    Output(&'static OutputRow, usize),
    /// A calculated parameter of the assembled model: its row and the index of its entity.
    Calculated(&'static CalculatedRow, usize),
}

#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub value_type: ValueType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Unit,
    pub display_unit: Option<&'static str>,
    pub start: Option<f64>,
    pub bound: Bound,
    pub binding: Binding,
    /// An output that follows its port's input at once, before any step (the damper of a
    /// speed-driven port's shaft passes the speed to the torque): the port. Every other output
    /// depends on inputs through the steps only.
    pub direct_input: Option<PortId>,
}

impl Variable {
    fn new(
        name: String,
        description: String,
        binding: Binding,
        causality: Causality,
        unit: Unit,
        display_unit: Option<&'static str>,
        integer: bool,
    ) -> Variable {
        let (variability, initial) = match causality {
            Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
            Causality::CalculatedParameter => (Variability::Fixed, Some(Initial::Calculated)),
            Causality::Input => (Variability::Continuous, None),
            Causality::Output => (Variability::Continuous, Some(Initial::Calculated)),
        };
        // FMI 2.0 requires Integer variables to change only at events.
        let variability = if integer && variability == Variability::Continuous { Variability::Discrete } else { variability };
        Variable {
            name,
            description,
            value_type: if integer { ValueType::Integer } else { ValueType::Real },
            causality,
            variability,
            initial,
            unit,
            display_unit,
            start: None,
            // An angle an output reports grows without bound as the train turns: no limit.
            bound: if causality == Causality::Output && unit == Unit::Radian { Bound(f64::NEG_INFINITY, f64::INFINITY) } else { unit.physical_range(false) },
            binding,
            direct_input: None,
        }
    }
}

/// The variable table of a model whose equations are assembled: inputs and outputs of the
/// ports, the outputs of the rest, the calculated parameters, the parameters, then the reaction
/// torques of the speed-driven ports (last, so that the value references before them stay
/// those of the FMUs packaged before they were added).
pub fn variables(model: &Model, equations: &Equations) -> Vec<Variable> {
    let mut table = Vec::new();
    for p in model.ports.ids() {
        table.push(inputs::port_input(model, p));
        table.extend(outputs::port_outputs(model, p));
    }
    table.extend(outputs::outputs(model));
    table.extend(calculated::calculated(model, equations));
    table.extend(parameters::parameters(model));
    table.extend(outputs::port_reactions(model));
    table.extend(outputs::port_shaft_torques(model));
    table
}

/// A GUID derived from the interface (model name, every variable's name, type, causality,
/// variability and unit), so that it changes exactly when the interface does.
pub fn guid(model: &Model, variables: &[Variable]) -> String {
    let mut text = format!("{}\n", model.name);
    for v in variables {
        text += &format!("{}|{:?}|{:?}|{:?}|{:?}\n", v.name, v.value_type, v.causality, v.variability, v.unit.name());
    }
    // Two FNV-1a 64-bit hashes with different offset bases make 128 bits.
    let fnv = |offset: u64| text.bytes().fold(offset, |h, b| (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3));
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!("{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}", a >> 32, (a >> 16) & 0xffff, a & 0xffff, b >> 48, b & 0xffff_ffff_ffff)
}
