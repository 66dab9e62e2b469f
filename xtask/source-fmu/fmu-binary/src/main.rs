//! Builds a source FMU's binary for this platform: the model crate `geartrain` in
//! extra/rust-sources/ is compiled (release, offline: its dependencies are vendored in
//! extra/rust-sources/vendor) and its library copied to
//! `binaries/<platform>/<modelIdentifier>.<dll|so|dylib>` of the FMU folder that holds extra/.
//! With `--fmu FILE` the FMU folder is then packed into the archive FILE. Run in
//! extra/rust-sources/, where cargo finds the configuration that points it to the vendored crates:
//!
//!     cargo run --release --offline -p fmu-binary [-- --fmu FILE]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{exit, Command};

/// The FMI 2.0 platform folder of this machine (FMI 2.0.4 sec. 2.4: win32, win64, linux32,
/// linux64, darwin32, darwin64). FMI 2.0 names no processor: on ARM the folder is the one of the
/// operating system and word size, where masters on that machine (fmpy among them) look.
fn platform() -> Result<String, String> {
    let os = match std::env::consts::OS {
        "windows" => "win",
        "linux" => "linux",
        "macos" => "darwin",
        other => return Err(format!("FMI 2.0 names no binaries folder for the operating system '{other}' (only windows, linux and macos)")),
    };
    if !matches!(std::env::consts::ARCH, "x86_64" | "x86") {
        println!(
            "note: this is a {} machine; FMI 2.0's folder {os}{} does not say so, and a master on x86 hardware cannot load this binary",
            std::env::consts::ARCH,
            usize::BITS
        );
    }
    Ok(format!("{os}{}", usize::BITS))
}

/// The modelIdentifier of the FMU's modelDescription.xml.
fn model_identifier(fmu: &Path) -> Result<String, String> {
    let path = fmu.join("modelDescription.xml");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let key = "modelIdentifier=\"";
    let start = text.find(key).ok_or_else(|| format!("{}: no modelIdentifier", path.display()))? + key.len();
    let end = text[start..].find('"').ok_or_else(|| format!("{}: modelIdentifier unterminated", path.display()))?;
    Ok(text[start..start + end].to_string())
}

/// Every file below `folder`, relative to it, in a stable order, but those below `skip`.
fn files(folder: &Path, below: &Path, skip: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<_> = std::fs::read_dir(below)?.collect::<Result<_, _>>()?;
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let path = entry.path();
        if path.is_dir() {
            // The build's own output is no part of the FMU.
            if path != skip {
                files(folder, &path, skip, out)?;
            }
        } else {
            out.push(path.strip_prefix(folder).expect("below the folder").to_path_buf());
        }
    }
    Ok(())
}

/// The FMU folder packed into `archive`, without the build's output `target`.
fn pack(fmu: &Path, target: &Path, archive: &Path) -> Result<(), String> {
    let mut list = Vec::new();
    files(fmu, fmu, target, &mut list).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let file = std::fs::File::create(archive).map_err(|e| format!("{}: {e}", archive.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for relative in list {
        let name = relative.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/");
        let bytes = std::fs::read(fmu.join(&relative)).map_err(|e| format!("{}: {e}", relative.display()))?;
        // The binaries executable, as the packager writes them (it marks its one binary).
        let executable = name.starts_with("binaries/");
        zip.start_file(name, if executable { options.unix_permissions(0o755) } else { options }).map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn build() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let archive = match args.as_slice() {
        [] => None,
        [flag, file] if flag == "--fmu" => Some(PathBuf::from(file)),
        _ => return Err("usage (in extra/rust-sources/): cargo run --release --offline -p fmu-binary [-- --fmu FILE]".into()),
    };
    let sources = Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu-binary lies in extra/rust-sources/");
    let fmu = sources.parent().and_then(Path::parent).expect("extra/rust-sources/ lies in the FMU folder");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    // In extra/rust-sources/: cargo's configuration (the vendored crates) is found from the working folder.
    // The output folder is named, and a target set in the environment dropped, so that the
    // library is where it is copied from.
    let target = sources.join("target");
    let status = Command::new(cargo)
        .args(["build", "--release", "--offline", "--lib", "-p", "geartrain", "--target-dir"])
        .arg(&target)
        .env_remove("CARGO_BUILD_TARGET")
        .current_dir(sources)
        .status()
        .map_err(|e| format!("cannot start cargo: {e}"))?;
    if !status.success() {
        return Err(format!("the build of the model crate failed ({status})"));
    }
    let (prefix, suffix) = (std::env::consts::DLL_PREFIX, std::env::consts::DLL_SUFFIX);
    let library = target.join("release").join(format!("{prefix}geartrain{suffix}"));
    let folder = fmu.join("binaries").join(platform()?);
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let binary = folder.join(format!("{}{suffix}", model_identifier(fmu)?));
    std::fs::copy(&library, &binary).map_err(|e| format!("{} -> {}: {e}", library.display(), binary.display()))?;
    println!("wrote {}", binary.display());
    if let Some(archive) = archive {
        pack(fmu, &target, &archive)?;
        println!("packed {} into {}", fmu.display(), archive.display());
    }
    Ok(())
}

fn main() {
    if let Err(e) = build() {
        eprintln!("fmu-binary: {e}");
        exit(1);
    }
}
