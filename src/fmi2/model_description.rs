//! modelDescription.xml (FMI 2.0 Co-Simulation), written from the variable table.

use super::instance::LOG_CATEGORIES;
use crate::interface::{guid, Causality, Initial, ValueType, Variability, Variable, UNITS};
use crate::train::Train;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// The shorter exact text of a real number.
fn real(x: f64) -> String {
    let plain = format!("{x}");
    let exp = format!("{x:e}");
    if exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

fn start(tag: &str, attributes: &[(&str, String)]) -> BytesStart<'static> {
    let mut e = BytesStart::new(tag.to_string());
    for (k, v) in attributes {
        e.push_attribute((*k, v.as_str()));
    }
    e
}

struct Xml {
    writer: Writer<Vec<u8>>,
}

impl Xml {
    fn open(&mut self, tag: &str, attributes: &[(&str, String)]) {
        self.writer.write_event(Event::Start(start(tag, attributes))).expect("writing to memory");
    }
    fn empty(&mut self, tag: &str, attributes: &[(&str, String)]) {
        self.writer.write_event(Event::Empty(start(tag, attributes))).expect("writing to memory");
    }
    fn close(&mut self, tag: &str) {
        self.writer.write_event(Event::End(BytesEnd::new(tag.to_string()))).expect("writing to memory");
    }
}

/// The whole modelDescription.xml of a train's FMU.
pub fn model_description(train: &Train, variables: &[Variable]) -> String {
    let mut x = Xml { writer: Writer::new_with_indent(Vec::new(), b' ', 2) };
    x.writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to memory");
    x.open(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", train.name.clone()),
            ("guid", guid(train, variables)),
            ("description", train.description.clone()),
            ("generationTool", format!("geartrain {}", env!("CARGO_PKG_VERSION"))),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    x.empty(
        "CoSimulation",
        &[
            ("modelIdentifier", train.name.clone()),
            ("needsExecutionTool", "false".into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            ("canInterpolateInputs", "true".into()),
            ("maxOutputDerivativeOrder", "0".into()),
            ("canRunAsynchronuously", "false".into()),
            ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
            ("canNotUseMemoryManagementFunctions", "true".into()),
            ("canGetAndSetFMUstate", "true".into()),
            ("canSerializeFMUstate", "true".into()),
            ("providesDirectionalDerivative", "false".into()),
        ],
    );
    x.open("UnitDefinitions", &[]);
    for u in UNITS {
        x.open("Unit", &[("name", u.name.into())]);
        let mut base = Vec::new();
        for (name, exponent) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if exponent != 0 {
                base.push((name, exponent.to_string()));
            }
        }
        x.empty("BaseUnit", &base);
        for (name, factor) in u.display_units {
            x.empty("DisplayUnit", &[("name", (*name).into()), ("factor", real(*factor))]);
        }
        x.close("Unit");
    }
    x.close("UnitDefinitions");
    x.open("LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        x.empty("Category", &[("name", name.into()), ("description", description.into())]);
    }
    x.close("LogCategories");
    let e = &train.experiment;
    x.empty("DefaultExperiment", &[("startTime", real(e.start_time)), ("stopTime", real(e.stop_time)), ("stepSize", real(e.step_size))]);
    x.open("ModelVariables", &[]);
    for (vr, v) in variables.iter().enumerate() {
        let mut attributes = vec![
            ("name", v.name.clone()),
            ("valueReference", vr.to_string()),
            ("description", v.description.clone()),
            ("causality", causality(v.causality).into()),
            (
                "variability",
                match v.variability {
                    Variability::Fixed => "fixed",
                    Variability::Discrete => "discrete",
                    Variability::Continuous => "continuous",
                }
                .into(),
            ),
        ];
        if let Some(initial) = v.initial {
            attributes.push((
                "initial",
                match initial {
                    Initial::Exact => "exact",
                    Initial::Calculated => "calculated",
                }
                .into(),
            ));
        }
        x.open("ScalarVariable", &attributes);
        let mut type_attributes = Vec::new();
        if let Some(unit) = v.unit {
            type_attributes.push(("unit", unit.to_string()));
        }
        if let Some(display) = v.display_unit {
            type_attributes.push(("displayUnit", display.to_string()));
        }
        let (min, max) = v.bound.min_max();
        let integer = v.value_type == ValueType::Integer;
        let number = |x: f64| if integer { format!("{}", x as i64) } else { real(x) };
        if let Some(min) = min {
            type_attributes.push(("min", number(min)));
        }
        if let Some(max) = max {
            type_attributes.push(("max", number(max)));
        }
        if let Some(s) = v.start {
            type_attributes.push(("start", number(s)));
        }
        x.empty(if integer { "Integer" } else { "Real" }, &type_attributes);
        x.close("ScalarVariable");
    }
    x.close("ModelVariables");
    x.open("ModelStructure", &[]);
    let index_of = |pred: &dyn Fn(&Variable) -> bool| -> Vec<usize> { variables.iter().enumerate().filter(|(_, v)| pred(v)).map(|(i, _)| i + 1).collect() };
    let outputs = index_of(&|v| v.causality == Causality::Output);
    x.open("Outputs", &[]);
    for i in &outputs {
        x.empty("Unknown", &[("index", i.to_string())]);
    }
    x.close("Outputs");
    let initial_unknowns =
        index_of(&|v| v.causality == Causality::CalculatedParameter || (v.causality == Causality::Output && v.initial == Some(Initial::Calculated)));
    x.open("InitialUnknowns", &[]);
    for i in &initial_unknowns {
        x.empty("Unknown", &[("index", i.to_string())]);
    }
    x.close("InitialUnknowns");
    x.close("ModelStructure");
    x.close("fmiModelDescription");
    let mut text = String::from_utf8(x.writer.into_inner()).expect("the writer wrote UTF-8");
    text.push('\n');
    text
}
