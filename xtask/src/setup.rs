//! What the tests and the demo need beyond the Rust toolchain, installed on first use: the
//! Python environment (fmpy, pytest, numpy, matplotlib, libcosimpy), the zig linker of the
//! portable FMU binary (cargo-zigbuild and ziglang, as Python wheels in the same environment)
//! and libclang (for the bindgen build of the `fmi` crate's importer).

use crate::{root, run};
use std::path::PathBuf;
use std::process::Command;

const REQUIREMENTS: &str = "tests/python/requirements.txt";
const PORTABLE_REQUIREMENTS: &str = "xtask/portable-requirements.txt";

/// The project's virtual environment `.venv`, created and brought up to
/// tests/python/requirements.txt when that file changed; returns its python.
pub fn python_environment() -> Result<PathBuf, String> {
    install_requirements(REQUIREMENTS, "installed-requirements.txt")
}

/// cargo-zigbuild and zig in `.venv`, brought up to xtask/portable-requirements.txt; returns
/// the folder of their programs. The environment gets tests/python/requirements.txt first:
/// whichever command makes `.venv`, it runs every script the README names (the studies after
/// `cargo xtask fmu` among them).
pub fn zig_build_tools() -> Result<PathBuf, String> {
    python_environment()?;
    let python = install_requirements(PORTABLE_REQUIREMENTS, "installed-portable-requirements.txt")?;
    Ok(python.parent().expect("python lies in .venv/bin").to_path_buf())
}

/// `.venv` (created on first use) with the packages of `requirements` installed, once per
/// change of that file (recorded in `stamp` in .venv); returns its python.
fn install_requirements(requirements: &str, stamp: &str) -> Result<PathBuf, String> {
    let venv = root().join(".venv");
    let python = venv.join("bin/python");
    if !python.exists() {
        println!("creating the Python environment .venv");
        run(Command::new("python3").args(["-m", "venv"]).arg(&venv))?;
    }
    let wanted = std::fs::read_to_string(root().join(requirements)).map_err(|e| format!("{requirements}: {e}"))?;
    let stamp = venv.join(stamp);
    if std::fs::read_to_string(&stamp).ok().as_deref() != Some(wanted.as_str()) {
        println!("installing {requirements} into .venv");
        run(Command::new(&python).args(["-m", "pip", "install", "--quiet", "-r"]).arg(root().join(requirements)))?;
        std::fs::write(&stamp, wanted).map_err(|e| format!("{}: {e}", stamp.display()))?;
    }
    Ok(python)
}

/// Whether a file name is one of the libraries bindgen (clang-sys) loads: `libclang.so`,
/// `libclang.so.<v>` or `libclang-<v>.so[.<v>]`; not `libclang-cpp.so`, the C++ library that
/// Debian installs with LLVM and that bindgen cannot use.
fn is_loadable_libclang(file_name: &str) -> bool {
    let Some(rest) = file_name.strip_prefix("libclang") else { return false };
    match rest.strip_prefix('-') {
        Some(versioned) => versioned.starts_with(|c: char| c.is_ascii_digit()) && versioned.contains(".so"),
        None => rest.starts_with(".so"),
    }
}

/// libclang as bindgen finds it: LIBCLANG_PATH, the dynamic linker's cache, or the library
/// folder `llvm-config` names.
fn libclang_present() -> bool {
    if std::env::var_os("LIBCLANG_PATH").is_some() {
        return true;
    }
    let in_cache = Command::new("ldconfig")
        .arg("-p")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).lines().filter_map(|line| line.split_whitespace().next()).any(is_loadable_libclang));
    let in_llvm_libdir = || {
        let Ok(output) = Command::new("llvm-config").arg("--libdir").output() else { return false };
        let libdir = String::from_utf8_lossy(&output.stdout).trim().to_string();
        std::fs::read_dir(libdir).is_ok_and(|entries| entries.flatten().any(|e| is_loadable_libclang(&e.file_name().to_string_lossy())))
    };
    in_cache || in_llvm_libdir()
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

#[cfg(test)]
mod tests {
    use super::is_loadable_libclang;

    #[test]
    fn libclang_cpp_is_not_the_libclang_bindgen_loads() {
        for name in ["libclang.so", "libclang.so.14", "libclang-14.so", "libclang-14.so.1", "libclang.so.14.0.6"] {
            assert!(is_loadable_libclang(name), "{name}");
        }
        for name in ["libclang-cpp.so.14", "libclang-cpp.so", "libclangBasic.a", "libclang.a", "libLLVM-14.so"] {
            assert!(!is_loadable_libclang(name), "{name}");
        }
    }
}
