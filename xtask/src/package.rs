//! Packaging: release cdylib + modelDescription.xml + resources + documentation -> .fmu.

pub const USAGE: &str = "cargo xtask fmu [--config FILE]... [--preset NAME]... [--out DIR] [--sources]

Packages one FMU per gear train: each file given with --config (the tables it names go into the
FMU's resources), each preset named with --preset, every preset when neither is given. Writes
DIR/<name>.fmu and, beside it, DIR/<name>_OspModelDescription.xml (the ports as OSP variable
groups, where libcosim looks for them); DIR is build/ of the checkout unless --out names
another folder.

The Linux binary is linked with zig (cargo-zigbuild, installed into .venv on first use) against
glibc 2.17, so that it loads on every Linux since RHEL 7; where zig cannot be installed, the
plain build is used and a warning says so. --sources adds the Rust sources under extra/rust-sources/ (the
model crate, a vendored copy of every dependency, the train file and a README with the one
command that builds the binary for Windows, macOS or Linux, offline).

A gear-train file is resolved, assembled and started (its static equilibrium) first: a bad file
is refused with the file, the entry and the bound named, and nothing is written; what is
unusual though not wrong is printed as a warning (the FMU logs it too). A file whose train has
the name of a preset is refused when its FMU would go where the preset's goes (rename it, or
give --out), and two trains of one name in one call are refused.";

use crate::documentation::documentation;
use crate::{root, run, setup, source_fmu, target_dir};
use geartrain::component::Component;
use geartrain::fmi2::exports::TRAIN_FILE;
use geartrain::fmi2::model_description::model_description;
use geartrain::fmi2::osp_model_description::osp_model_description;
use geartrain::model::Model;
use geartrain::train::{preset_text, Train, PRESET_NAMES};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A train to package: its component (resolved and assembled), the text of its file and its
/// table files (path relative to the file, contents).
struct TrainSource {
    component: Component,
    text: String,
    tables: Vec<(String, Vec<u8>)>,
}

fn preset_source(name: &str) -> Result<TrainSource, String> {
    let text = preset_text(name).ok_or_else(|| format!("unknown preset '{name}' (presets: {})", PRESET_NAMES.join(", ")))?;
    let origin = format!("preset {name}");
    let component = Model::from_toml(text, &origin).and_then(Component::new).and_then(started).map_err(|e| e.in_file(&origin).to_string())?;
    Ok(TrainSource { component, text: text.to_string(), tables: Vec::new() })
}

/// The component after its static start at the file's values, which refuses what only the
/// start shows (a static TE beyond the teeth); its warnings printed.
fn started(mut component: Component) -> geartrain::error::Result<Component> {
    component.prepare()?;
    for warning in component.warnings() {
        eprintln!("warning: {}: {warning}", component.model().name);
    }
    let (flow, warning) = power_flow(&mut component)?;
    println!("{}: {flow}", component.model().name);
    if let Some(warning) = warning {
        eprintln!("warning: {}: {warning}", component.model().name);
    }
    component.reset();
    Ok(component)
}

/// How the power flows at the static start, port by port (T omega: positive into the train),
/// so that a load of the wrong sign shows; a warning where no port puts power in, or none
/// takes it out.
fn power_flow(component: &mut Component) -> geartrain::error::Result<(String, Option<String>)> {
    let ports: Vec<String> = component.model().ports.values().map(|p| p.name.clone()).collect();
    let value = |c: &mut Component, name: String| -> geartrain::error::Result<f64> {
        let vr = c.variables().iter().position(|v| v.name == name).expect("every port has its torque and speed") as u32;
        c.get(vr)
    };
    let mut flows = Vec::new();
    for port in &ports {
        let (torque, speed) = (value(component, format!("{port}.torque"))?, value(component, format!("{port}.speed"))?);
        flows.push((port.as_str(), torque * speed, speed * 30.0 / std::f64::consts::PI));
    }
    let words: Vec<String> = flows
        .iter()
        .map(|(port, power, rpm)| format!("{port} {} {:.3} kW at {rpm:.1} rpm", if *power >= 0.0 { "puts" } else { "takes" }, power.abs() / 1e3))
        .collect();
    let names = |into: bool| flows.iter().filter(|f| (f.1 > 0.0) == into && f.1 != 0.0).map(|f| f.0).collect::<Vec<_>>().join(", ");
    let (sources, sinks) = (names(true), names(false));
    let text = format!("at the static start {}; the power flows from {} to {}", words.join(", "), or_none(&sources), or_none(&sinks));
    let warning = match (sources.is_empty(), sinks.is_empty(), flows.iter().any(|f| f.1 != 0.0)) {
        (_, true, true) => Some("no port takes power out: every port drives the train (a load is a negative torque: torque = -T)".to_string()),
        (true, _, true) => Some("no port puts power in: every port brakes the train".to_string()),
        _ => None,
    };
    Ok((text, warning))
}

fn or_none(names: &str) -> &str {
    if names.is_empty() {
        "no port"
    } else {
        names
    }
}

fn file_source(path: &Path) -> Result<TrainSource, String> {
    let component = Component::from_file(path).and_then(started).map_err(|e| e.in_file(&path.display().to_string()).to_string())?;
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let folder = path.parent().unwrap_or(Path::new("."));
    let train = Train::parse(&text, &path.display().to_string()).map_err(|e| e.to_string())?;
    let tables = train
        .table_files()
        .into_iter()
        .map(|f| std::fs::read(folder.join(f)).map(|bytes| (f.to_string(), bytes)).map_err(|e| format!("{f}: {e}")))
        .collect::<Result<_, _>>()?;
    Ok(TrainSource { component, text, tables })
}

/// What `fmu` packages and where.
struct Plan {
    trains: Vec<TrainSource>,
    folder: PathBuf,
    with_sources: bool,
}

fn plan(args: &[String]) -> Result<Plan, String> {
    let (mut out, mut folder) = (Vec::new(), None);
    let mut from_files = Vec::new();
    let with_sources = args.iter().any(|a| a == "--sources");
    let mut it = args.iter().filter(|a| *a != "--sources");
    while let Some(flag) = it.next() {
        if !["--config", "--preset", "--out"].contains(&flag.as_str()) {
            return Err(format!("unknown option '{flag}' (cargo xtask fmu --help)"));
        }
        let value = it.next().ok_or_else(|| format!("{flag} needs a value (cargo xtask fmu --help)"))?;
        match flag.as_str() {
            "--config" => {
                from_files.push((out.len(), value.clone()));
                out.push(file_source(Path::new(value))?);
            }
            "--preset" => out.push(preset_source(value)?),
            "--out" => folder = Some(PathBuf::from(value)),
            other => return Err(format!("unknown option '{other}' (cargo xtask fmu --help)")),
        }
    }
    if out.is_empty() {
        for name in PRESET_NAMES {
            out.push(preset_source(name)?);
        }
    }
    let default = root().join("build");
    let folder = folder.unwrap_or_else(|| default.clone());
    for (i, file) in from_files {
        let name = &out[i].component.model().name;
        if PRESET_NAMES.contains(&name.as_str()) && folder == default {
            return Err(format!(
                "{file}: the train is named '{name}', like a preset: its FMU would overwrite the preset's build/{name}.fmu; rename it (name = \"...\") or give --out DIR"
            ));
        }
    }
    let names: Vec<&str> = out.iter().map(|s| s.component.model().name.as_str()).collect();
    if let Some(twice) = names.iter().enumerate().find(|(i, n)| names[..*i].contains(n)).map(|(_, n)| n) {
        return Err(format!("two trains are named '{twice}': their FMUs would be one file {twice}.fmu"));
    }
    Ok(Plan { trains: out, folder, with_sources })
}

/// The target of the portable build: the host's architecture, glibc 2.17 (RHEL 7's, the oldest
/// that Rust's standard library supports).
fn portable_target() -> String {
    format!("{}-unknown-linux-gnu.2.17", std::env::consts::ARCH)
}

/// The FMU's Linux binary: linked with zig against glibc 2.17 where cargo-zigbuild and zig can
/// be installed, else the plain build for this machine's glibc, with a warning.
fn linux_binary() -> Result<Vec<u8>, String> {
    let path = match setup::zig_build_tools() {
        Ok(tools) => {
            let path = std::env::join_paths(std::iter::once(tools.clone()).chain(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())))
                .map_err(|e| e.to_string())?;
            let target = portable_target();
            run(Command::new(tools.join("cargo-zigbuild"))
                .args(["zigbuild", "--release", "--lib", "-p", "geartrain", "--target", &target])
                .env("PATH", path)
                .current_dir(root()))?;
            let triple = target.rsplit_once(".2.17").map_or(target.as_str(), |(t, _)| t).to_string();
            target_dir().join(triple).join("release/libgeartrain.so")
        }
        Err(why) => {
            eprintln!("warning: the zig linker is not available ({why}): the FMU's binary is built for this machine's glibc and may not load on older Linux (RHEL 8, Ubuntu 20.04)");
            run(Command::new(env!("CARGO")).args(["build", "--release", "--lib", "-p", "geartrain"]).current_dir(root()))?;
            target_dir().join("release/libgeartrain.so")
        }
    };
    std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))
}

/// `cargo xtask fmu`: returns the paths of the packaged FMUs.
pub fn fmu_command(args: &[String]) -> Result<Vec<PathBuf>, String> {
    let Plan { trains, folder, with_sources } = plan(args)?;
    let binary = linux_binary()?;
    let crate_sources = if with_sources { source_fmu::crate_sources()? } else { Vec::new() };
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let mut paths = Vec::new();
    for train in trains {
        let name = train.component.model().name.clone();
        let path = folder.join(format!("{name}.fmu"));
        let osp = osp_model_description(train.component.model());
        let mut extra: Vec<(String, Vec<u8>)> = vec![("OspModelDescription.xml".into(), osp.clone().into_bytes())];
        if with_sources {
            extra.extend(crate_sources.iter().cloned());
            extra.push((format!("{}/{name}.toml", source_fmu::FOLDER), train.text.clone().into_bytes()));
        }
        write_fmu(&path, train, &binary, &extra).map_err(|e| format!("{}: {e}", path.display()))?;
        let beside = folder.join(format!("{name}_OspModelDescription.xml"));
        std::fs::write(&beside, osp).map_err(|e| format!("{}: {e}", beside.display()))?;
        println!("packaged {}", path.display());
        paths.push(path);
    }
    Ok(paths)
}

/// Writes the FMU archive: modelDescription.xml, the binary, the train file and its tables as
/// resources, the documentation, and `extra` entries (path in the archive, contents).
fn write_fmu(path: &PathBuf, mut source: TrainSource, binary: &[u8], extra: &[(String, Vec<u8>)]) -> Result<(), String> {
    let equations = source.component.equations().map_err(|e| e.to_string())?.clone();
    let component = &source.component;
    let name = &component.model().name;
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let xml = model_description(component);
    let html = documentation(component.model(), &equations, component.variables(), &source.text);
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{name}.so"), binary),
        (format!("resources/{TRAIN_FILE}"), source.text.as_bytes()),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (file, bytes) in &source.tables {
        entries.push((format!("resources/{}", file.replace('\\', "/")), bytes));
    }
    entries.extend(extra.iter().map(|(entry, bytes)| (entry.clone(), bytes.as_slice())));
    for (entry, bytes) in entries {
        let exec = entry.ends_with(".so");
        let opts = if exec { options.unix_permissions(0o755) } else { options };
        zip.start_file(entry, opts).map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

/// `cargo xtask model-descriptions`: the checked-in XML of every preset.
pub fn write_model_descriptions() -> Result<(), String> {
    let folder = root().join("modelDescription");
    std::fs::create_dir_all(&folder).map_err(|e| e.to_string())?;
    for name in PRESET_NAMES {
        let path = folder.join(format!("{name}.xml"));
        let component = preset_source(name)?.component;
        std::fs::write(&path, model_description(&component)).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::power_flow;
    use geartrain::component::Component;
    use geartrain::model::Model;

    #[test]
    fn packaging_says_which_way_the_power_flows_so_a_load_of_the_wrong_sign_shows() {
        let text = geartrain::train::preset_text("GearPair").unwrap();
        let mut component = Component::new(Model::from_toml(text, "GearPair").unwrap()).unwrap();
        let (flow, warning) = power_flow(&mut component).unwrap();
        assert!(flow.contains("input puts 99.") && flow.contains("from input to output") && warning.is_none(), "{flow}");
        // The load given as a positive torque: the output drives, the input brakes.
        let wrong = text.replace("torque = -424.1", "torque = 424.1");
        let mut component = Component::new(Model::from_toml(&wrong, "GearPair").unwrap()).unwrap();
        let (flow, _) = power_flow(&mut component).unwrap();
        assert!(flow.contains("from output to input"), "{flow}");
        // Both ports driving (a second speed-driven port would have to follow the ratios): the
        // warning names the slip.
        let both = text.replace("drive = \"speed\"", "drive = \"torque\"\ntorque = 158.0\ninertia = 0.01").replace("torque = -424.1", "torque = 424.1");
        let mut component = Component::new(Model::from_toml(&both, "GearPair").unwrap()).unwrap();
        let (flow, warning) = power_flow(&mut component).unwrap();
        println!("{flow}");
        assert!(warning.is_some_and(|w| w.contains("no port takes power out")), "{flow}");
    }
}
