//! modelDescription.xml (FMI 2.0 Co-Simulation), written from the variable table.

use super::logger::CATEGORIES;
use crate::component::Component;
use crate::interface::{guid, Binding, Causality, Initial, ValueType, Variability, Variable};
use crate::units::{shortest as real, UnitDefinition, UNITS};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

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

/// The attributes of a unit's BaseUnit element: its nonzero SI exponents.
pub(super) fn base_unit(u: &UnitDefinition) -> Vec<(&'static str, String)> {
    [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)].into_iter().filter(|&(_, e)| e != 0).map(|(name, e)| (name, e.to_string())).collect()
}

/// An indented XML document in memory.
pub(super) struct Xml {
    writer: Writer<Vec<u8>>,
}

impl Xml {
    /// A document with its XML declaration.
    pub(super) fn new() -> Xml {
        let mut x = Xml { writer: Writer::new_with_indent(Vec::new(), b' ', 2) };
        x.writer.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("writing to memory");
        x
    }
    /// The document's text, ending in a newline.
    pub(super) fn finish(self) -> String {
        let mut text = String::from_utf8(self.writer.into_inner()).expect("the writer wrote UTF-8");
        text.push('\n');
        text
    }
    pub(super) fn open(&mut self, tag: &str, attributes: &[(&str, String)]) {
        self.writer.write_event(Event::Start(start(tag, attributes))).expect("writing to memory");
    }
    pub(super) fn empty(&mut self, tag: &str, attributes: &[(&str, String)]) {
        self.writer.write_event(Event::Empty(start(tag, attributes))).expect("writing to memory");
    }
    pub(super) fn close(&mut self, tag: &str) {
        self.writer.write_event(Event::End(BytesEnd::new(tag.to_string()))).expect("writing to memory");
    }
}

impl Xml {
    /// UnitDefinitions and LogCategories: what the variables and the log refer to.
    fn definitions(&mut self) {
        self.open("UnitDefinitions", &[]);
        for u in UNITS {
            self.open("Unit", &[("name", u.name.into())]);
            self.empty("BaseUnit", &base_unit(u));
            for (name, factor) in u.display_units {
                self.empty("DisplayUnit", &[("name", (*name).into()), ("factor", real(*factor))]);
            }
            self.close("Unit");
        }
        self.close("UnitDefinitions");
        self.open("LogCategories", &[]);
        for (_, name, description) in CATEGORIES {
            self.empty("Category", &[("name", name.into()), ("description", description.into())]);
        }
        self.close("LogCategories");
    }

    fn variable(&mut self, vr: usize, v: &Variable) {
        let variability = match v.variability {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
        let mut attributes = vec![
            ("name", v.name.clone()),
            ("valueReference", vr.to_string()),
            ("description", v.description.clone()),
            ("causality", causality(v.causality).into()),
            ("variability", variability.into()),
        ];
        if let Some(initial) = v.initial {
            let initial = match initial {
                Initial::Exact => "exact",
                Initial::Calculated => "calculated",
            };
            attributes.push(("initial", initial.into()));
        }
        self.open("ScalarVariable", &attributes);
        let mut type_attributes = Vec::new();
        if let Some(unit) = v.unit.name() {
            type_attributes.push(("unit", unit.to_string()));
        }
        if let Some(display) = v.display_unit {
            type_attributes.push(("displayUnit", display.to_string()));
        }
        let integer = v.value_type == ValueType::Integer;
        let number = |x: f64| if integer { format!("{}", x as i64) } else { real(x) };
        // An unbounded side has no attribute (the XML cannot hold an infinity).
        if v.bound.0.is_finite() {
            type_attributes.push(("min", number(v.bound.0)));
        }
        if v.bound.1.is_finite() {
            type_attributes.push(("max", number(v.bound.1)));
        }
        if let Some(s) = v.start {
            type_attributes.push(("start", number(s)));
        }
        self.empty(if integer { "Integer" } else { "Real" }, &type_attributes);
        self.close("ScalarVariable");
    }

    /// ModelStructure: the outputs with the inputs they follow at once (none for most: they
    /// change through the steps only), and the initial unknowns (calculated outputs and
    /// parameters) with the inputs they follow at initialisation, by their 1-based index in
    /// ModelVariables.
    fn model_structure(&mut self, variables: &[Variable], initial: &InitialUnknowns) {
        let index_of = |pred: &dyn Fn(&Variable) -> bool| -> Vec<usize> { variables.iter().enumerate().filter(|(_, v)| pred(v)).map(|(i, _)| i + 1).collect() };
        self.open("ModelStructure", &[]);
        self.open("Outputs", &[]);
        for i in index_of(&|v| v.causality == Causality::Output) {
            let inputs = variables[i - 1].direct_input.map_or_else(Vec::new, |port| index_of(&|v| matches!(v.binding, Binding::PortInput(q) if q == port)));
            self.unknown(i, Some(&inputs));
        }
        self.close("Outputs");
        self.open("InitialUnknowns", &[]);
        for (k, &vr) in initial.unknowns.iter().enumerate() {
            let inputs = initial.dependencies.as_ref().map(|d| d[k].iter().map(|&j| j + 1).collect::<Vec<_>>());
            self.unknown(vr + 1, inputs.as_deref());
        }
        self.close("InitialUnknowns");
        self.close("ModelStructure");
    }

    /// One Unknown of ModelStructure: its index and the indices of the inputs it depends on
    /// (none: it depends on every known, FMI 2.0.4 sec. 2.2.8).
    fn unknown(&mut self, index: usize, inputs: Option<&[usize]>) {
        let mut attributes = vec![("index", index.to_string())];
        if let Some(inputs) = inputs {
            attributes.push(("dependencies", inputs.iter().map(usize::to_string).collect::<Vec<_>>().join(" ")));
            attributes.push(("dependenciesKind", inputs.iter().map(|_| "dependent").collect::<Vec<_>>().join(" ")));
        }
        self.empty("Unknown", &attributes);
    }
}

/// The initial unknowns (outputs and calculated parameters, by value reference) and, for each,
/// the inputs (by value reference) it follows at initialisation.
struct InitialUnknowns {
    unknowns: Vec<usize>,
    /// None where the static start cannot be taken at the file's values: each unknown then
    /// depends on every known.
    dependencies: Option<Vec<Vec<usize>>>,
}

/// Relative changes by which the probe moves an input: the first, or where the train refuses it
/// (a second speed-driven port must follow the gear ratios to 1e-9) the second.
const PROBE_STEPS: [f64; 2] = [1e-6, 1e-10];

/// The relative change of an unknown beyond which it follows the input it was probed with:
/// far above the rounding of the static start (1e-16 to 1e-14), so that an unknown follows an
/// input when its sensitivity d ln y / d ln x exceeds 1e-6 at the larger probe step.
const FOLLOWS: f64 = 1e-12;

impl InitialUnknowns {
    /// Which inputs each initial unknown follows, found as a master would see it: the static
    /// start at the file's inputs, then again with each input moved by a probe step, and an
    /// unknown follows an input when it changes by more than FOLLOWS of its size. The
    /// parameters, which every unknown follows and a master sets before initialisation, are not
    /// listed: the lists name what a master needs to order its couplings (all knowns would be
    /// parameters x unknowns entries).
    fn of(component: &Component) -> InitialUnknowns {
        let variables = component.variables();
        let of_causality = |pred: &dyn Fn(&Variable) -> bool| -> Vec<usize> { variables.iter().enumerate().filter(|(_, v)| pred(v)).map(|(i, _)| i).collect() };
        let unknowns =
            of_causality(&|v| v.causality == Causality::CalculatedParameter || (v.causality == Causality::Output && v.initial == Some(Initial::Calculated)));
        let inputs = of_causality(&|v| v.causality == Causality::Input);
        let started = |c: &mut Component| -> Option<Vec<f64>> {
            c.start().ok()?;
            unknowns.iter().map(|&vr| c.get(vr as u32).ok()).collect()
        };
        let moved = |input: usize, step: f64| -> Option<Vec<f64>> {
            let mut c = component.before_start();
            let value = c.get(input as u32).ok()?;
            c.set(input as u32, value + step * value.abs().max(1.0)).ok()?;
            started(&mut c)
        };
        let changed = |a: f64, b: f64| if a.is_nan() || b.is_nan() { a.is_nan() != b.is_nan() } else { (a - b).abs() > FOLLOWS * a.abs().max(b.abs()) };
        let dependencies = started(&mut component.before_start()).and_then(|base| {
            let mut follows = vec![Vec::new(); unknowns.len()];
            for &input in &inputs {
                let values = PROBE_STEPS.iter().find_map(|&step| moved(input, step))?;
                for (k, _) in base.iter().zip(&values).enumerate().filter(|(_, (&a, &b))| changed(a, b)) {
                    follows[k].push(input);
                }
            }
            Some(follows)
        });
        InitialUnknowns { unknowns, dependencies }
    }
}

/// The whole modelDescription.xml of a train's FMU.
pub fn model_description(component: &Component) -> String {
    let (model, variables) = (component.model(), component.variables());
    let mut x = Xml::new();
    x.open(
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", model.name.clone()),
            ("guid", guid(model, variables)),
            ("description", model.description.clone()),
            ("generationTool", format!("geartrain {}", env!("CARGO_PKG_VERSION"))),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    let capabilities = [
        ("modelIdentifier", model.name.as_str()),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "true"),
        ("maxOutputDerivativeOrder", "1"),
        ("canRunAsynchronuously", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("providesDirectionalDerivative", "false"),
    ];
    x.empty("CoSimulation", &capabilities.map(|(k, v)| (k, v.to_string())));
    x.definitions();
    let e = &model.experiment;
    x.empty(
        "DefaultExperiment",
        &[("startTime", real(e.start_time)), ("stopTime", real(e.stop_time)), ("tolerance", real(model.solver.tolerance)), ("stepSize", real(e.step_size))],
    );
    x.open("ModelVariables", &[]);
    for (vr, v) in variables.iter().enumerate() {
        x.variable(vr, v);
    }
    x.close("ModelVariables");
    x.model_structure(variables, &InitialUnknowns::of(component));
    x.close("fmiModelDescription");
    x.finish()
}
