//! The Rust sources a source FMU carries under extra/rust-sources/ (`cargo xtask fmu
//! --sources`): the model crate, the builder of its binary (xtask/source-fmu/fmu-binary), a
//! vendored copy of every crate they depend on, and a README with the one command that builds
//! the binary offline. Not under sources/: FMI 2.0 tools that build source FMUs (fmpy,
//! fmu-manipulation-toolbox) take that folder for C sources listed in `<SourceFiles>`.

/// The folder of the Rust sources in the FMU archive.
pub const FOLDER: &str = "extra/rust-sources";

use crate::{root, run};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The sections of the workspace's Cargo.toml whose header starts with one of `keep`, in their
/// order; a section that is neither kept nor known to stay behind (`skip`) is refused, so that
/// a new kind of section (features, build dependencies) cannot silently miss the source FMU.
fn sections(manifest: &str, keep: &[&str], skip: &[&str]) -> Result<String, String> {
    let mut out = String::new();
    let mut kept = false;
    for line in manifest.lines() {
        if line.starts_with('[') {
            kept = keep.iter().any(|h| line.starts_with(h));
            if !kept && !skip.iter().any(|h| line.starts_with(h)) {
                return Err(format!("Cargo.toml: the source FMU does not know where section {line} belongs (xtask/src/source_fmu.rs)"));
            }
        }
        if kept {
            out += line;
            out.push('\n');
        }
    }
    Ok(out)
}

/// Copies the folder `from` into `to`, every file.
fn copy_folder(from: &Path, to: &Path) -> Result<(), String> {
    std::fs::create_dir_all(to).map_err(|e| format!("{}: {e}", to.display()))?;
    for entry in std::fs::read_dir(from).map_err(|e| format!("{}: {e}", from.display()))? {
        let path = entry.map_err(|e| e.to_string())?.path();
        let target = to.join(path.file_name().expect("a directory entry has a name"));
        if path.is_dir() {
            copy_folder(&path, &target)?;
        } else {
            std::fs::copy(&path, &target).map_err(|e| format!("{}: {e}", path.display()))?;
        }
    }
    Ok(())
}

/// Every file below `folder` as (path relative to it with '/', contents), in a stable order,
/// without the build's output.
fn entries(folder: &Path, below: &Path, out: &mut Vec<(String, Vec<u8>)>) -> Result<(), String> {
    let listing = std::fs::read_dir(below).map_err(|e| format!("{}: {e}", below.display()))?;
    let mut paths: Vec<PathBuf> = listing.map(|e| e.map(|e| e.path())).collect::<Result<_, _>>().map_err(|e| format!("{}: {e}", below.display()))?;
    paths.sort();
    for path in paths {
        if path == folder.join("target") {
            continue;
        }
        if path.is_dir() {
            entries(folder, &path, out)?;
        } else {
            let relative = path.strip_prefix(folder).expect("below the folder");
            let name = relative.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/");
            out.push((format!("{FOLDER}/{name}"), std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?));
        }
    }
    Ok(())
}

/// The entries of a source FMU's Rust sources (the same for every train; the train file is added
/// per FMU): staged in target/source-fmu, vendored there with `cargo vendor`.
pub fn crate_sources() -> Result<Vec<(String, Vec<u8>)>, String> {
    let stage = crate::target_dir().join("source-fmu");
    if stage.exists() {
        std::fs::remove_dir_all(&stage).map_err(|e| format!("{}: {e}", stage.display()))?;
    }
    let manifest = std::fs::read_to_string(root().join("Cargo.toml")).map_err(|e| format!("Cargo.toml: {e}"))?;
    copy_folder(&root().join("src"), &stage.join("geartrain/src"))?;
    const CRATE: [&str; 3] = ["[package]", "[lib]", "[dependencies]"];
    const WORKSPACE: [&str; 2] = ["[workspace]", "[profile."];
    std::fs::write(stage.join("geartrain/Cargo.toml"), sections(&manifest, &CRATE, &WORKSPACE)?).map_err(|e| e.to_string())?;
    copy_folder(&root().join("xtask/source-fmu/fmu-binary"), &stage.join("fmu-binary"))?;
    let workspace = format!(
        "[workspace]\nmembers = [\"geartrain\", \"fmu-binary\"]\nresolver = \"2\"\n\n{}",
        sections(&manifest, &["[profile.release]"], &[&CRATE[..], &WORKSPACE[..]].concat())?
    );
    std::fs::write(stage.join("Cargo.toml"), workspace).map_err(|e| e.to_string())?;
    // The workspace's lock: the same versions as the packaged binary (cargo drops the rest).
    std::fs::copy(root().join("Cargo.lock"), stage.join("Cargo.lock")).map_err(|e| format!("Cargo.lock: {e}"))?;
    let output = Command::new(env!("CARGO"))
        .args(["vendor", "--quiet", "--manifest-path"])
        .arg(stage.join("Cargo.toml"))
        .arg(stage.join("vendor"))
        .output()
        .map_err(|e| format!("cannot start cargo vendor: {e}"))?;
    if !output.status.success() {
        return Err(format!("cargo vendor failed: {}", String::from_utf8_lossy(&output.stderr)));
    }
    // What cargo vendor prints is the source replacement, with the vendor folder's full path:
    // the FMU's is relative to the sources' folder.
    let config = "[source.crates-io]\nreplace-with = \"vendored-sources\"\n\n[source.vendored-sources]\ndirectory = \"vendor\"\n";
    std::fs::create_dir_all(stage.join(".cargo")).map_err(|e| e.to_string())?;
    std::fs::write(stage.join(".cargo/config.toml"), config).map_err(|e| e.to_string())?;
    let rustc = Command::new("rustc")
        .arg("--version")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|_| "a stable Rust".into());
    let readme = std::fs::read_to_string(root().join("xtask/source-fmu/README.md")).map_err(|e| format!("xtask/source-fmu/README.md: {e}"))?;
    std::fs::write(stage.join("README.md"), readme.replace("{rustc}", &rustc)).map_err(|e| e.to_string())?;
    // The lock as cargo trimmed it to this workspace.
    run(Command::new(env!("CARGO"))
        .args(["metadata", "--offline", "--format-version", "1", "--quiet", "--manifest-path"])
        .arg(stage.join("Cargo.toml"))
        .stdout(std::process::Stdio::null()))?;
    let mut out = Vec::new();
    entries(&stage, &stage, &mut out)?;
    Ok(out)
}
