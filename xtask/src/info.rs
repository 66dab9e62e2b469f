//! `cargo xtask info FMU`: what an FMU of this project takes and gives, read from its own
//! gear-train file (the variable table its modelDescription.xml was written from).

use geartrain::component::Component;
use geartrain::interface::{Causality, ValueType, Variable};
use geartrain::units::readable;
use std::io::Read;
use std::path::Path;

pub const USAGE: &str = "cargo xtask info FMU [--all]

Lists the parameters of an FMU packaged by `cargo xtask fmu` (its gear-train file, read from
resources/): name, causality (parameter: given in the file; calculated: derived by the FMU),
start value (for a calculated parameter, its value at the file's parameters, after '='), min,
max, unit and meaning. The natural frequencies mode[n].frequency are calculated parameters
too; their labels (mode[n].torsional, ... .part) and the inputs and outputs only with --all.";

/// The FMU's resources unpacked into a temporary folder; the component of its train file.
fn component(fmu: &Path) -> Result<Component, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: not an FMU (a zip archive): {e}", fmu.display()))?;
    let folder = std::env::temp_dir().join(format!("geartrain-info-{}", std::process::id()));
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| e.to_string())?;
        let Some(relative) = entry.enclosed_name().and_then(|n| n.strip_prefix("resources").ok().map(Path::to_path_buf)) else { continue };
        if entry.is_dir() {
            continue;
        }
        let target = folder.join(relative);
        std::fs::create_dir_all(target.parent().expect("inside the folder")).map_err(|e| e.to_string())?;
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).map_err(|e| e.to_string())?;
        std::fs::write(&target, bytes).map_err(|e| e.to_string())?;
    }
    let train = folder.join(geartrain::fmi2::exports::TRAIN_FILE);
    if !train.is_file() {
        return Err(format!("{}: no resources/{} inside: not an FMU of this project", fmu.display(), geartrain::fmi2::exports::TRAIN_FILE));
    }
    let component = Component::from_file(&train).map_err(|e| e.to_string());
    let _ = std::fs::remove_dir_all(&folder);
    component
}

fn row(v: &Variable, calculated: Option<f64>) -> String {
    let number = |x: f64| if v.value_type == ValueType::Integer { format!("{}", x as i64) } else { readable(x) };
    let causality = match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated",
        Causality::Input => "input",
        Causality::Output => "output",
    };
    format!(
        "{:<44} {:<11} {:>14} {:>10} {:>10} {:<8} {}",
        v.name,
        causality,
        v.start.map(number).or(calculated.map(|x| format!("={}", number(x)))).unwrap_or_else(|| "-".to_string()),
        number(v.bound.0),
        number(v.bound.1),
        v.unit.name().unwrap_or("1"),
        v.description
    )
}

/// Whether `info` without --all lists a variable: every parameter and calculated parameter,
/// the natural frequencies among them, but not the modes' labels.
fn listed(v: &Variable) -> bool {
    let mode_label = v.name.starts_with("mode[") && !v.name.ends_with(".frequency");
    matches!(v.causality, Causality::Parameter | Causality::CalculatedParameter) && !mode_label
}

pub fn info(args: &[String]) -> Result<(), String> {
    let all = args.iter().any(|a| a == "--all");
    let files: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    if files.is_empty() {
        return Err(format!("info needs an FMU\n\n{USAGE}"));
    }
    for fmu in files {
        let mut component = component(Path::new(fmu))?;
        println!("{}: {} ({} variables)", fmu, component.model().name, component.variables().len());
        println!("{:<44} {:<11} {:>14} {:>10} {:>10} {:<8} meaning", "variable", "causality", "start", "min", "max", "unit");
        for (vr, v) in component.variables().to_vec().iter().enumerate() {
            if all || listed(v) {
                let calculated = (v.causality == Causality::CalculatedParameter).then(|| component.get(vr as u32).ok()).flatten();
                println!("{}", row(v, calculated));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::listed;
    use geartrain::component::Component;
    use geartrain::model::Model;

    #[test]
    fn info_lists_the_natural_frequencies_with_the_calculated_parameters() {
        let component = Component::new(Model::preset("GearPair").expect("a preset")).expect("valid");
        let names: Vec<&str> = component.variables().iter().filter(|v| listed(v)).map(|v| v.name.as_str()).collect();
        assert!(names.contains(&"mode[1].frequency") && names.contains(&"pinion.base_radius") && names.contains(&"mesh.k_mean"), "{names:?}");
        assert!(!names.iter().any(|n| n.ends_with(".torsional") || n.ends_with(".dte") || *n == "input.speed"), "{names:?}");
    }
}
