//! `cargo xtask <command>`: the project's build, packaging and test driver.
//!
//! - `fmu [--config FILE]... [--preset NAME]...`: builds the release cdylib and packages one
//!   `build/<Name>.fmu` per gear train (every preset when none is named);
//! - `model-descriptions`: rewrites the checked-in `modelDescription/<Preset>.xml`;
//! - `demo`: the main job: packages GearPair and simulates it with fmpy (examples/demo.py);
//! - `bench [--smoke]`: speed and memory of every preset, side by side (see bench.rs);
//! - `test`: every test: Rust (unit, integration, the `fmi` crate importer) and Python (fmpy,
//!   libcosimpy), installing what they need first.

mod bench;
mod documentation;
mod package;
mod setup;

use std::path::{Path, PathBuf};
use std::process::{exit, Command};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("xtask lives in the workspace").to_path_buf()
}

fn run(command: &mut Command) -> Result<(), String> {
    let status = command.status().map_err(|e| format!("cannot start {command:?}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{command:?} failed with {status}"))
    }
}

/// Example gear-train files the Python tests use as FMUs.
const EXAMPLE_TRAINS: [&str; 2] = ["examples/tabulated_pair/TabulatedPair.toml", "examples/planetary_set/PlanetarySet.toml"];

fn usage() -> ! {
    eprintln!("usage: cargo xtask fmu [--config FILE]... [--preset NAME]... | model-descriptions | demo | test | bench [--smoke]");
    exit(2)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("fmu") => package::fmu_command(&args[1..]).map(|_| ()),
        Some("model-descriptions") => package::write_model_descriptions(),
        Some("demo") => demo(),
        Some("test") => test(),
        Some("bench") => bench::bench(&args[1..]),
        _ => usage(),
    };
    if let Err(e) = result {
        eprintln!("xtask: {e}");
        exit(1);
    }
}

fn demo() -> Result<(), String> {
    let python = setup::python_environment()?;
    package::fmu_command(&["--preset".into(), "GearPair".into()])?;
    run(Command::new(python).arg(root().join("examples/demo.py")).current_dir(root()))
}

/// The FMI lifecycle and FMU-state loop under valgrind: no definite leak, no invalid access.
fn memory_check() -> Result<(), String> {
    setup::valgrind()?;
    run(Command::new(env!("CARGO")).args(["build", "--release", "--example", "lifecycle_loop"]).current_dir(root()))?;
    println!("valgrind: FMI lifecycle and FMU states");
    run(Command::new("valgrind")
        .args(["--leak-check=full", "--errors-for-leak-kinds=definite", "--error-exitcode=3", "-q"])
        .arg(root().join("target/release/examples/lifecycle_loop"))
        .arg("20"))
}

fn test() -> Result<(), String> {
    setup::libclang()?;
    let python = setup::python_environment()?;
    package::fmu_command(&[])?;
    // The example gear-train files too: the tests drive them as FMUs.
    for example in EXAMPLE_TRAINS {
        package::fmu_command(&["--config".into(), root().join(example).display().to_string()])?;
    }
    run(Command::new(env!("CARGO")).args(["test", "--workspace", "--release"]).current_dir(root()))?;
    memory_check()?;
    // The benchmark's smoke run: every part of it works (its numbers are no test).
    bench::bench(&["--smoke".to_string()])?;
    run(Command::new(python).args(["-m", "pytest", "-q", "tests/python"]).current_dir(root()))
}
