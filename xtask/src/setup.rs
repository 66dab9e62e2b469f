//! What the tests and the demo need beyond the Rust toolchain, installed on first use: the
//! Python environment (fmpy, pytest, numpy, matplotlib, libcosimpy) and libclang (for the
//! bindgen build of the `fmi` crate's importer).

use crate::{root, run};
use std::path::PathBuf;
use std::process::Command;

const REQUIREMENTS: &str = "tests/python/requirements.txt";

/// The project's virtual environment `.venv`, created and brought up to
/// tests/python/requirements.txt when that file changed; returns its python.
pub fn python_environment() -> Result<PathBuf, String> {
    let venv = root().join(".venv");
    let python = venv.join("bin/python");
    if !python.exists() {
        println!("creating the Python environment .venv");
        run(Command::new("python3").args(["-m", "venv"]).arg(&venv))?;
    }
    let requirements = std::fs::read_to_string(root().join(REQUIREMENTS)).map_err(|e| format!("{REQUIREMENTS}: {e}"))?;
    let stamp = venv.join("installed-requirements.txt");
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(requirements.as_str()) {
        println!("installing {REQUIREMENTS} into .venv");
        run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "-r"]).arg(root().join(REQUIREMENTS)))?;
        std::fs::write(&stamp, requirements).map_err(|e| format!("{}: {e}", stamp.display()))?;
    }
    Ok(python)
}

fn libclang_present() -> bool {
    if std::env::var_os("LIBCLANG_PATH").is_some() {
        return true;
    }
    Command::new("ldconfig").arg("-p").output().map(|o| String::from_utf8_lossy(&o.stdout).contains("libclang")).unwrap_or(false)
}

/// Installs a Debian package as root, or explains what is missing.
fn debian_package(package: &str, why: &str) -> Result<(), String> {
    let root_user = Command::new("id").arg("-u").output().map(|o| o.stdout.starts_with(b"0")).unwrap_or(false);
    if !root_user {
        return Err(format!("{package} is missing ({why}): install Debian's {package}"));
    }
    println!("installing {package} ({why})");
    run(Command::new("apt-get").args(["update", "-qq"]))?;
    run(Command::new("apt-get").args(["install", "-y", "-qq", package]).env("DEBIAN_FRONTEND", "noninteractive"))
}

/// libclang for bindgen: Debian's libclang-dev when it is missing.
pub fn libclang() -> Result<(), String> {
    if libclang_present() {
        return Ok(());
    }
    debian_package("libclang-dev", "the `fmi` crate's bindings need libclang; or set LIBCLANG_PATH")
}

/// valgrind, for the memory check of the FMI lifecycle.
pub fn valgrind() -> Result<(), String> {
    if Command::new("valgrind").arg("--version").output().is_ok_and(|o| o.status.success()) {
        return Ok(());
    }
    debian_package("valgrind", "the memory check of the FMI lifecycle")
}
