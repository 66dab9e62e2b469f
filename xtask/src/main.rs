//! `cargo xtask <command>`: the project's build, packaging and test driver. `cargo xtask help`
//! lists the commands, `cargo xtask <command> --help` explains one.

mod bench;
mod documentation;
mod info;
mod package;
mod reference;
mod setup;
mod side_view;
mod source_fmu;

use std::path::{Path, PathBuf};
use std::process::{exit, Command};

/// The checkout xtask runs in: the nearest folder above the working directory that holds the
/// workspace (its Cargo.toml and xtask/). Found when it runs, so that a moved or copied
/// checkout builds and packages into itself, not into the folder xtask was first built in.
fn find_root(start: &Path) -> Option<PathBuf> {
    start.ancestors().find(|d| d.join("Cargo.toml").is_file() && d.join("xtask").join("Cargo.toml").is_file()).map(Path::to_path_buf)
}

fn root() -> PathBuf {
    let cwd = std::env::current_dir().unwrap_or_else(|e| {
        eprintln!("xtask: the working directory cannot be read: {e}");
        exit(1)
    });
    find_root(&cwd).unwrap_or_else(|| {
        eprintln!("xtask: {} is not inside the geartrain checkout (no Cargo.toml with xtask/ above it): run cargo xtask there", cwd.display());
        exit(1)
    })
}

/// Where cargo puts its builds: `CARGO_TARGET_DIR` when set (relative to the checkout when
/// relative, as cargo reads it from there), else target/ of the checkout.
fn target_dir() -> PathBuf {
    target_dir_of(&root(), std::env::var_os("CARGO_TARGET_DIR"))
}

fn target_dir_of(root: &std::path::Path, variable: Option<std::ffi::OsString>) -> PathBuf {
    match variable.filter(|v| !v.is_empty()) {
        Some(dir) => root.join(dir),
        None => root.join("target"),
    }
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

const COMMANDS: &[(&str, &str)] = &[
    ("fmu", package::USAGE),
    ("info", info::USAGE),
    ("model-descriptions", "cargo xtask model-descriptions\n\nRewrites the checked-in modelDescription/<Preset>.xml of every preset (a test keeps them in sync)."),
    ("file-reference", reference::USAGE),
    ("demo", "cargo xtask demo\n\nThe main job: packages GearPair and simulates it with fmpy (examples/demo.py): DTE, force, modes, build/GearPair_dte.png."),
    ("test", "cargo xtask test\n\nEvery test: Rust (unit, integration, the `fmi` crate importer), valgrind, the bench's smoke run, Python (fmpy, libcosimpy).\nInstalls what they need first: the Python environment .venv, Debian's libclang-dev and valgrind."),
    ("bench", "cargo xtask bench [--smoke]\n\nSpeed and memory of every preset, side by side (xtask/src/bench.rs says what it measures); --smoke runs everything short."),
];

/// The first sentence of a command's description (its help's second paragraph), whole.
fn summary(help: &str) -> String {
    let paragraph = help.split("\n\n").nth(1).unwrap_or("").split_whitespace().collect::<Vec<_>>().join(" ");
    match paragraph.find(". ") {
        Some(end) => paragraph[..=end].to_string(),
        None => paragraph,
    }
}

fn usage() -> String {
    let mut text = String::from("usage: cargo xtask <command> [options]; cargo xtask <command> --help explains one\n\ncommands:\n");
    for (name, help) in COMMANDS {
        // Wrapped at 100 columns, the continuation under the summary's start.
        let mut line = format!("  {name:<20}");
        for word in summary(help).split(' ') {
            if line.len() + word.len() > 100 && !line.trim_end().ends_with(name) {
                text += line.trim_end();
                text.push('\n');
                line = " ".repeat(22);
            }
            line += word;
            line.push(' ');
        }
        text += line.trim_end();
        text.push('\n');
    }
    text
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let command = args.first().map(String::as_str).unwrap_or("help");
    let rest = &args[args.len().min(1)..];
    if matches!(command, "help" | "--help" | "-h") {
        print!("{}", usage());
        return;
    }
    let Some((_, help)) = COMMANDS.iter().find(|(name, _)| *name == command) else {
        eprint!("xtask: unknown command '{command}'\n\n{}", usage());
        exit(2)
    };
    if rest.iter().any(|a| a == "--help" || a == "-h") {
        println!("{help}");
        return;
    }
    let result = match command {
        "fmu" => package::fmu_command(rest).map(|_| ()),
        "info" => info::info(rest),
        "model-descriptions" => package::write_model_descriptions(),
        "file-reference" => reference::write(rest),
        "demo" => demo(),
        "test" => test(),
        _ => bench::bench(rest),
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
        .arg(target_dir().join("release/examples/lifecycle_loop"))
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

#[cfg(test)]
mod tests {
    use super::{find_root, summary, target_dir_of, usage, COMMANDS};

    #[test]
    fn help_gives_each_command_its_first_sentence_whole() {
        let text = usage().split_whitespace().collect::<Vec<_>>().join(" ");
        for (name, help) in COMMANDS {
            let first = summary(help);
            assert!(first.ends_with('.') && first.len() > 20, "{name}: {first}");
            assert!(text.contains(&first), "{name}: help shows no whole \"{first}\"");
        }
        assert!(usage().lines().all(|l| l.len() <= 100), "{}", usage());
    }

    #[test]
    fn builds_are_looked_for_where_cargo_target_dir_puts_them() {
        let root = std::path::Path::new("/checkout");
        assert_eq!(target_dir_of(root, None), root.join("target"));
        assert_eq!(target_dir_of(root, Some("".into())), root.join("target"));
        assert_eq!(target_dir_of(root, Some("/elsewhere/build".into())), std::path::PathBuf::from("/elsewhere/build"));
        assert_eq!(target_dir_of(root, Some("out".into())), root.join("out"));
    }

    #[test]
    fn the_root_is_found_from_the_working_directory_not_from_where_xtask_was_built() {
        let copy = std::env::temp_dir().join(format!("geartrain-root-{}", std::process::id()));
        std::fs::create_dir_all(copy.join("xtask")).unwrap();
        std::fs::create_dir_all(copy.join("src/deep")).unwrap();
        std::fs::write(copy.join("Cargo.toml"), "[workspace]\n").unwrap();
        std::fs::write(copy.join("xtask/Cargo.toml"), "[package]\n").unwrap();
        assert_eq!(find_root(&copy.join("src/deep")), Some(copy.clone()));
        assert_eq!(find_root(&copy.join("xtask")), Some(copy.clone()));
        assert_eq!(find_root(std::path::Path::new("/")), None);
        std::fs::remove_dir_all(&copy).unwrap();
    }
}
