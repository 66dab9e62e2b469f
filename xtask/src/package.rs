//! Packaging: release cdylib + modelDescription.xml + resources + documentation -> .fmu.

use crate::documentation::documentation;
use crate::{root, run};
use geartrain::fmi2::exports::TRAIN_FILE;
use geartrain::fmi2::model_description::model_description;
use geartrain::interface;
use geartrain::train::{preset_text, Train, PRESET_NAMES};
use std::io::Write;
use std::path::PathBuf;
use std::process::Command;

/// A train to package: its parsed description, the text of its file and its table files
/// (path relative to the file, contents).
struct Source {
    train: Train,
    text: String,
    tables: Vec<(String, Vec<u8>)>,
}

fn sources(args: &[String]) -> Result<Vec<Source>, String> {
    let mut out = Vec::new();
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let value = it.next().ok_or_else(|| format!("{flag} needs a value"))?;
        match flag.as_str() {
            "--config" => {
                let path = std::path::Path::new(value);
                let train = Train::from_file(path).map_err(|e| e.to_string())?;
                let text = std::fs::read_to_string(path).map_err(|e| format!("{value}: {e}"))?;
                let folder = path.parent().unwrap_or(std::path::Path::new("."));
                let tables = train
                    .table_files()
                    .into_iter()
                    .map(|f| std::fs::read(folder.join(f)).map(|bytes| (f.to_string(), bytes)).map_err(|e| format!("{f}: {e}")))
                    .collect::<Result<_, _>>()?;
                out.push(Source { train, text, tables });
            }
            "--preset" => {
                let text = preset_text(value).ok_or_else(|| format!("unknown preset '{value}' (presets: {})", PRESET_NAMES.join(", ")))?;
                let train = Train::from_toml(text, &format!("preset {value}")).map_err(|e| e.to_string())?;
                out.push(Source { train, text: text.to_string(), tables: Vec::new() });
            }
            other => return Err(format!("unknown option '{other}' (fmu takes --config FILE and --preset NAME)")),
        }
    }
    if out.is_empty() {
        for name in PRESET_NAMES {
            let text = preset_text(name).expect("listed preset");
            let train = Train::from_toml(text, &format!("preset {name}")).map_err(|e| e.to_string())?;
            out.push(Source { train, text: text.to_string(), tables: Vec::new() });
        }
    }
    Ok(out)
}

/// `cargo xtask fmu`: returns the paths of the packaged FMUs.
pub fn fmu_command(args: &[String]) -> Result<Vec<PathBuf>, String> {
    let sources = sources(args)?;
    run(Command::new(env!("CARGO")).args(["build", "--release", "--lib", "-p", "geartrain"]).current_dir(root()))?;
    let binary = root().join("target/release/libgeartrain.so");
    let binary = std::fs::read(&binary).map_err(|e| format!("{}: {e}", binary.display()))?;
    let build = root().join("build");
    std::fs::create_dir_all(&build).map_err(|e| format!("{}: {e}", build.display()))?;
    let mut paths = Vec::new();
    for source in sources {
        let path = build.join(format!("{}.fmu", source.train.name));
        write_fmu(&path, &source, &binary).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("packaged {}", path.display());
        paths.push(path);
    }
    Ok(paths)
}

fn write_fmu(path: &PathBuf, source: &Source, binary: &[u8]) -> Result<(), String> {
    let variables = interface::variables(&source.train);
    let name = &source.train.name;
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let xml = model_description(&source.train, &variables);
    let html = documentation(&source.train, &variables, &source.text);
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{name}.so"), binary),
        (format!("resources/{TRAIN_FILE}"), source.text.as_bytes()),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    for (file, bytes) in &source.tables {
        entries.push((format!("resources/{}", file.replace('\\', "/")), bytes));
    }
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
        let train = Train::from_toml(preset_text(name).expect("listed preset"), name).map_err(|e| e.to_string())?;
        let path = folder.join(format!("{name}.xml"));
        std::fs::write(&path, model_description(&train, &interface::variables(&train))).map_err(|e| format!("{}: {e}", path.display()))?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
