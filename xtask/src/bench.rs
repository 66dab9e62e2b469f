//! `cargo xtask bench [--smoke]`: speed and memory, measured side by side in one run.
//!
//! Per preset at its nominal operating point: real-time factor and internal steps per second
//! of the native simulation (1 ms communication steps), the largest DTE error against a
//! converged reference (tolerance 1e-11) relative to the DTE peak-to-peak, the exported FMI
//! functions called in-process as a C master calls them, the same FMU driven by fmpy at 1 ms
//! (its stepping loop, and `simulate_fmu` whole), the scipy DOP853 peer
//! (xtask/scripts/scipy_peer.py) at the same accuracy, cost per simulated second and per internal
//! step per coordinate (scaling), the ode_solvers crate's Dopri5 on the same equations, the
//! [Nilsson 2013] sweep (EvReducer at 120 speeds on both cores) and the resident-size growth of live
//! instances and FMU states. `--smoke` runs everything short, for CI: numbers, not targets.

use crate::{package, setup};
use geartrain::fmi2::host::{Host, Unpacked};
use geartrain::fmi2::types::{Fmi2FmuState, Fmi2Status};
use geartrain::model::parameters::FileUnit;
use geartrain::model::{Model, PortId};
use geartrain::physics::dynamics::Dynamics;
use geartrain::simulation::Simulation;
use geartrain::solver::{Method, OdeSystem};
use geartrain::train::PRESET_NAMES;
use std::process::Command;
use std::time::Instant;

/// The DTE of every mesh after each 1 ms, m.
type DteSeries = Vec<Vec<f64>>;

/// What `run` measures: the DTE, the wall time, the accepted and the rejected steps.
type Run = (DteSeries, f64, u64, u64);

struct Sizes {
    duration: f64,
    /// Turns of native, C ABI and fmpy runs per preset.
    rounds: usize,
    sweep_points: usize,
    sweep_duration: f64,
    instances: usize,
}

fn preset(name: &str) -> Model {
    Model::preset(name).expect("a listed preset")
}

/// Runs a train for `duration` at 1 ms communication steps; the DTE of every mesh after each
/// step, the wall time and the accepted and rejected internal steps.
fn run(model: &Model, duration: f64) -> Run {
    let mut sim = Simulation::new(model).expect("presets are valid");
    sim.initialize(0.0).expect("presets initialise");
    let steps = (duration / 1e-3).round() as usize;
    let mut dte = Vec::with_capacity(steps);
    let start = Instant::now();
    for _ in 0..steps {
        sim.step(1e-3).expect("presets run");
        dte.push((0..model.meshes.len()).map(|m| sim.mesh(m).dte).collect());
    }
    (dte, start.elapsed().as_secs_f64(), sim.internal_steps(), sim.rejected_steps())
}

/// The same run through the exported FMI 2.0 functions, called in this process as a C master
/// calls them (instantiate from resources, 1 ms fmi2DoStep, fmi2GetReal of every DTE): the wall
/// time, which shows what the FMI layer adds to the native run.
fn c_abi_wall(name: &str, duration: f64) -> f64 {
    let fmu = Unpacked::preset(name);
    let dte: Vec<u32> = fmu.vr.iter().filter(|(n, _)| n.ends_with(".dte")).map(|(_, &vr)| vr).collect();
    let instance = Host::new(&fmu, None);
    instance.init();
    let start = Instant::now();
    for i in 0..(duration / 1e-3).round() as usize {
        // A warning (a tooth force changing sign in the start transient of a rectangular wave) runs on.
        let status = instance.step(i as f64 * 1e-3, 1e-3);
        assert!(matches!(status, Fmi2Status::Ok | Fmi2Status::Warning), "the bench's C ABI run: {status:?}");
        instance.get(&dte);
    }
    start.elapsed().as_secs_f64()
}

/// The ode_solvers crate's Dopri5 on the same equations (inputs held, as in the bench's native
/// runs), with the same tolerance, error norm and largest step: the state is scaled by the error
/// scale, so that the crate's single absolute tolerance rtol gives our weights
/// rtol (scale_i + |y_i|). Dense output every 1 ms. The DTE of every mesh after each ms, the
/// wall time of the integration (over duration + 1 ms) and its step counts; None for a train
/// whose stiffness jumps (its segments need the simulation's own loop).
fn ode_solvers_run(model: &Model, duration: f64) -> Option<(DteSeries, f64, ode_solvers::dop_shared::Stats)> {
    use ode_solvers::{DVector, Dopri5, OutputType, System};
    use std::cell::RefCell;
    struct Scaled<'a> {
        system: &'a Dynamics<'a>,
        scale: Vec<f64>,
        y: RefCell<Vec<f64>>,
        dy: RefCell<Vec<f64>>,
    }
    impl System<f64, DVector<f64>> for Scaled<'_> {
        fn system(&self, t: f64, z: &DVector<f64>, dz: &mut DVector<f64>) {
            let (mut y, mut dy) = (self.y.borrow_mut(), self.dy.borrow_mut());
            for ((y, z), s) in y.iter_mut().zip(z.iter()).zip(&self.scale) {
                *y = z * s;
            }
            self.system.derivative(t, &y, &mut dy);
            for ((dz, dy), s) in dz.iter_mut().zip(dy.iter()).zip(&self.scale) {
                *dz = dy / s;
            }
        }
    }
    let mut sim = Simulation::new(model).expect("presets are valid");
    sim.initialize(0.0).expect("presets initialise");
    let rtol = model.solver.tolerance;
    sim.with_equations(|system, y0, max_step| {
        let assembly = system.assembly;
        let scale = system.error_scale().to_vec();
        let z0 = DVector::from_iterator(y0.len(), y0.iter().zip(&scale).map(|(y, s)| y / s));
        let scaled = Scaled { system, scale: scale.clone(), y: RefCell::new(y0.to_vec()), dy: RefCell::new(y0.to_vec()) };
        // Hairer's DOPRI5 controller constants, as ours; h = 0: the crate's initial step. The
        // run goes 1 ms past the last sample: the crate's dense output at the end point itself
        // is not the solution (0.6.2, measured: -1.8e-3 m against a DTE of 1.6e-5 m).
        let mut solver =
            Dopri5::from_param(scaled, 0.0, duration + 1e-3, 1e-3, z0, rtol, rtol, 0.9, 0.04, 0.2, 10.0, max_step, 0.0, u32::MAX, 1000, OutputType::Dense);
        let start = Instant::now();
        let stats = solver.integrate().expect("the crate integrates the preset");
        let wall = start.elapsed().as_secs_f64();
        let n = assembly.dimension();
        let dte = (1..=(duration / 1e-3).round() as usize)
            .map(|k| {
                let at = solver.x_out().iter().position(|&x| (x - k as f64 * 1e-3).abs() < 1e-9).expect("dense output every ms");
                let u: Vec<f64> = solver.y_out()[at].iter().zip(&scale).take(n).map(|(z, s)| z * s).collect();
                assembly.meshes.iter().map(|m| m.project(&u)).collect()
            })
            .collect();
        (dte, wall, stats)
    })
}

/// Largest |dte - reference| over the run, relative to the reference's DTE peak-to-peak, in %.
fn dte_error(dte: &[Vec<f64>], reference: &[Vec<f64>]) -> f64 {
    let meshes = reference[0].len();
    (0..meshes)
        .map(|m| {
            let values: Vec<f64> = reference.iter().map(|r| r[m]).collect();
            let pp = values.iter().copied().fold(f64::MIN, f64::max) - values.iter().copied().fold(f64::MAX, f64::min);
            let err = dte.iter().zip(reference).map(|(a, b)| (a[m] - b[m]).abs()).fold(0.0, f64::max);
            100.0 * err / pp
        })
        .fold(0.0, f64::max)
}

/// fmpy on an FMU at 1 ms communication steps (xtask/scripts/fmpy_timing.py), in wall seconds:
/// its stepping loop alone, and `simulate_fmu` whole.
fn fmpy_wall(python: &std::path::Path, fmu: &std::path::Path, duration: f64) -> Result<(f64, f64), String> {
    let script = crate::root().join("xtask/scripts/fmpy_timing.py");
    let out = Command::new(python).arg(script).arg(fmu).arg(duration.to_string()).output().map_err(|e| e.to_string())?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).into_owned());
    }
    // The last line: fmpy prints the FMU's log messages (a warning) before it.
    let text = String::from_utf8_lossy(&out.stdout);
    let last = text.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or_default();
    let times: Vec<f64> = last.split_whitespace().map(|w| w.parse().map_err(|e| format!("fmpy timing '{last}': {e}"))).collect::<Result<_, _>>()?;
    match times[..] {
        [looped, whole] => Ok((looped, whole)),
        _ => Err(format!("fmpy timing: '{last}'")),
    }
}

/// The scipy peer (xtask/scripts/scipy_peer.py) on an FMU: its wall time and DTE of every mesh after
/// each 1 ms, or None for a train it does not cover (it says why on stderr).
fn scipy_peer(python: &std::path::Path, fmu: &std::path::Path, duration: f64, rtol: f64) -> Result<Option<(f64, DteSeries)>, String> {
    let script = crate::root().join("xtask/scripts/scipy_peer.py");
    let out = Command::new(python).arg(script).arg(fmu).arg(duration.to_string()).arg(rtol.to_string()).output().map_err(|e| e.to_string())?;
    let text = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() {
        let reason = String::from_utf8_lossy(&out.stderr);
        return if reason.contains("the peer covers") { Ok(None) } else { Err(format!("scipy peer: {reason}")) };
    }
    let mut lines = text.lines();
    let wall = lines.next().and_then(|l| l.strip_prefix("wall ")).and_then(|w| w.parse().ok()).ok_or("scipy peer: no wall time")?;
    let _rhs = lines.next();
    let dte = lines.map(|l| l.split(',').map(|x| x.parse().unwrap_or(f64::NAN)).collect()).collect();
    Ok(Some((wall, dte)))
}

/// The fastest peer run whose DTE error is at most `error` (in % of the p-p, against
/// `reference`): (rtol, wall). Tolerances from 1e-3 down to 1e-11.
fn scipy_at_equal_accuracy(
    python: &std::path::Path,
    fmu: &std::path::Path,
    duration: f64,
    reference: &[Vec<f64>],
    error: f64,
) -> Result<Option<(f64, f64, f64)>, String> {
    for exponent in 3..=11 {
        let rtol = 10f64.powi(-exponent);
        match scipy_peer(python, fmu, duration, rtol)? {
            None => return Ok(None),
            Some((wall, dte)) => {
                let peer_error = dte_error(&dte, reference);
                if peer_error <= error {
                    return Ok(Some((rtol, wall, peer_error)));
                }
            }
        }
    }
    Ok(None)
}

/// Motor torque of [Nilsson 2013] Fig. 3.9 at a speed, N m (linear between its points).
fn motor_torque(rpm: f64) -> f64 {
    const CURVE: [(f64, f64); 4] = [(100.0, 165.5), (6000.0, 158.0), (9000.0, 102.5), (12000.0, 60.0)];
    let i = CURVE.iter().position(|&(r, _)| r >= rpm).unwrap_or(CURVE.len() - 1).max(1);
    let ((r0, t0), (r1, t1)) = (CURVE[i - 1], CURVE[i]);
    t0 + (t1 - t0) * (rpm - r0) / (r1 - r0)
}

/// The [Nilsson 2013] sweep: EvReducer at the motor curve, each point on its own instance, spread
/// over two threads. Returns the wall time.
fn sweep(points: usize, duration: f64) -> f64 {
    let base = preset("EvReducer");
    let ratio = (51.0 / 19.0) * (83.0 / 23.0);
    let speeds: Vec<f64> = (0..points).map(|i| 100.0 + (12000.0 - 100.0) * i as f64 / (points.max(2) - 1) as f64).collect();
    let start = Instant::now();
    std::thread::scope(|s| {
        for half in speeds.chunks(speeds.len().div_ceil(2)) {
            let base = &base;
            s.spawn(move || {
                for &rpm in half {
                    let mut model = base.clone();
                    model.ports[PortId(0)].speed = FileUnit::Rpm.to_si(rpm);
                    model.ports[PortId(1)].torque = -motor_torque(rpm) * ratio;
                    run(&model, duration);
                }
            });
        }
    });
    start.elapsed().as_secs_f64()
}

/// DTE of GearPair over one mesh period at t1 and at t2 (both whole numbers of mesh periods
/// at 6000 rpm, the transient long gone): the largest difference relative to the p-p.
fn long_run_precision(t1: f64, t2: f64, tolerance: f64) -> f64 {
    let mut model = preset("GearPair");
    model.solver.tolerance = tolerance;
    let mut sim = Simulation::new(&model).expect("valid");
    sim.initialize(0.0).expect("initialises");
    let period = 60.0 / (6000.0 * f64::from(model.gears.values().next().expect("a gear").teeth));
    let samples = 40;
    let window = |sim: &mut Simulation, start: f64| -> Vec<f64> {
        // Whole 1 ms steps up to the last one before `start`, then one step onto it.
        while sim.time() + 1e-3 < start {
            sim.step(1e-3).expect("runs");
        }
        sim.step(start - sim.time()).expect("runs");
        (0..samples)
            .map(|_| {
                sim.step(period / samples as f64).expect("runs");
                sim.mesh(0).dte
            })
            .collect()
    };
    let first = window(&mut sim, t1);
    let second = window(&mut sim, t2);
    let pp = first.iter().copied().fold(f64::MIN, f64::max) - first.iter().copied().fold(f64::MAX, f64::min);
    first.iter().zip(&second).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / pp
}

fn resident_kib() -> u64 {
    std::fs::read_to_string("/proc/self/statm").ok().and_then(|s| s.split_whitespace().nth(1).and_then(|p| p.parse::<u64>().ok())).map_or(0, |pages| pages * 4)
}

pub fn bench(args: &[String]) -> Result<(), String> {
    if cfg!(debug_assertions) {
        // Timings of an unoptimised model say nothing: measure in a release build of xtask.
        return crate::run(
            Command::new(env!("CARGO")).args(["run", "--quiet", "--release", "-p", "xtask", "--", "bench"]).args(args).current_dir(crate::root()),
        );
    }
    let smoke = args.iter().any(|a| a == "--smoke");
    let sizes = if smoke {
        Sizes { duration: 0.01, rounds: 1, sweep_points: 4, sweep_duration: 0.01, instances: 10 }
    } else {
        Sizes { duration: 0.2, rounds: 5, sweep_points: 120, sweep_duration: 0.508, instances: 1000 }
    };
    let python = setup::python_environment()?;
    let fmus = package::fmu_command(&[])?;
    println!("\nbench{}: native at 1 ms communication steps, {} s simulated per preset", if smoke { " (smoke)" } else { "" }, sizes.duration);
    println!(
        "{:<18}{:>6}{:>12}{:>16}{:>10}{:>14}{:>14}{:>14}{:>21}{:>18}{:>16}{:>30}",
        "preset",
        "dofs",
        "real-time x",
        "steps/s wall",
        "rejected",
        "DTE err %pp",
        "C ABI/native",
        "fmpy/native",
        "simulate_fmu/native",
        "us/(sim s dof)",
        "ns/(step dof)",
        "scipy DOP853/native (rtol)"
    );
    let (mut peer_notes, mut crate_notes) = (Vec::new(), Vec::new());
    for (name, fmu) in PRESET_NAMES.iter().zip(&fmus) {
        let train = preset(name);
        // The native run, the C ABI run and fmpy take turns, and each keeps its fastest round:
        // the machine is shared, and noise only ever adds time, to whichever ran then.
        let mut native: Option<Run> = None;
        let (mut c_abi, mut fmpy, mut fmpy_whole) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
        for _ in 0..sizes.rounds {
            // Three native runs back to back: the first after a Python process often starts cold.
            let round = (0..3).map(|_| run(&train, sizes.duration)).min_by(|a, b| a.1.total_cmp(&b.1)).expect("three runs");
            if native.as_ref().is_none_or(|n| round.1 < n.1) {
                native = Some(round);
            }
            c_abi = c_abi.min(c_abi_wall(name, sizes.duration));
            let (looped, whole) = fmpy_wall(&python, fmu, sizes.duration)?;
            (fmpy, fmpy_whole) = (fmpy.min(looped), fmpy_whole.min(whole));
        }
        let (dte, wall, steps, rejected) = native.expect("at least one round");
        let mut tight = train.clone();
        tight.solver.tolerance = 1e-11;
        let (reference, ..) = run(&tight, sizes.duration);
        let dofs = Simulation::new(&train).expect("valid").assembly().dimension();
        let error = dte_error(&dte, &reference);
        let peer = match scipy_at_equal_accuracy(&python, fmu, sizes.duration, &reference, error)? {
            Some((rtol, peer_wall, peer_error)) => {
                peer_notes.push(format!("{name}: scipy at rtol {rtol:e} has DTE error {peer_error:.4} % of the p-p (native {error:.4} %)"));
                format!("{:.0} ({rtol:e})", peer_wall / wall)
            }
            None => "not covered".to_string(),
        };
        let fastest_crate_run = (0..sizes.rounds).filter_map(|_| ode_solvers_run(&train, sizes.duration)).min_by(|a, b| a.1.total_cmp(&b.1));
        if let Some((crate_dte, crate_wall, stats)) = fastest_crate_run {
            crate_notes.push(format!(
                "{name}: ode_solvers Dopri5 {:.2}x the native wall, {} steps ({} rejected) against {steps} ({rejected}), DTE error {:.4} % of the p-p (native {error:.4} %)",
                // Per simulated second: the crate ran 1 ms longer.
                crate_wall / (sizes.duration + 1e-3) / (wall / sizes.duration),
                stats.accepted_steps,
                stats.rejected_steps,
                dte_error(&crate_dte, &reference)
            ));
        }
        println!(
            "{:<18}{:>6}{:>12.2}{:>16.0}{:>10}{:>14.4}{:>14.2}{:>14.2}{:>21.2}{:>18.1}{:>16.1}{:>30}",
            name,
            dofs,
            sizes.duration / wall,
            steps as f64 / wall,
            rejected,
            error,
            c_abi / wall,
            fmpy / wall,
            fmpy_whole / wall,
            1e6 * wall / sizes.duration / dofs as f64,
            // Scaling: the cost of one attempted step per coordinate.
            1e9 * wall / (steps + rejected) as f64 / dofs as f64,
            peer
        );
    }
    for note in peer_notes {
        println!("  {note}");
    }
    println!("  the scipy peer (xtask/scripts/scipy_peer.py) covers Fourier waveforms on the pressure-angle line of action without beams");
    println!("the ode_solvers crate's Dopri5 on the same equations, tolerance, error norm and largest step (presets without stiffness jumps):");
    for note in crate_notes {
        println!("  {note}");
    }
    // Both methods where the explicit one is at its worst: GearPair with bearings 1e5 times
    // stiffer (modes up to ~0.2 MHz that the mesh barely excites).
    let mut stiff = preset("GearPair");
    for b in stiff.bearings.values_mut() {
        for k in &mut b.stiffness {
            *k = k.map(|k| k * 1e5);
        }
    }
    let mut tight = stiff.clone();
    tight.solver.tolerance = 1e-11;
    let (reference, ..) = run(&tight, sizes.duration);
    for (method, tolerance) in [(Method::DormandPrince, stiff.solver.tolerance), (Method::TrBdf2, 1e-8), (Method::Imex, 1e-6)] {
        let mut train = stiff.clone();
        train.solver.method = method;
        train.solver.tolerance = tolerance;
        let (dte, wall, steps, rejected) = (0..3).map(|_| run(&train, sizes.duration)).min_by(|a, b| a.1.total_cmp(&b.1)).expect("three runs");
        println!(
            "stiff bearings (GearPair, bearings x1e5), {method:?} at tolerance {tolerance:e}: {:.2}x real time, {steps} steps ({rejected} rejected), DTE error {:.4} % of the p-p",
            sizes.duration / wall,
            dte_error(&dte, &reference)
        );
    }
    flank_meshes(sizes.rounds, sizes.duration);
    tilts(sizes.rounds, sizes.duration);
    let wall = sweep(sizes.sweep_points, sizes.sweep_duration);
    println!(
        "\n[Nilsson 2013] sweep: EvReducer at {} speeds, 100-12000 rpm on the motor curve, {} s each, 2 threads: {wall:.2} s wall ([Nilsson 2013]'s FE approach: 4,900 s per point)",
        sizes.sweep_points, sizes.sweep_duration
    );
    // The first second against 100 s, and 50 s against 100 s: a difference that shrinks with
    // the later start is a transient still decaying, one that does not is drift.
    let windows: &[(f64, f64)] = if smoke { &[(0.01, 0.02)] } else { &[(1.0, 100.0), (50.0, 100.0)] };
    let default_tolerance = preset("GearPair").solver.tolerance;
    let tolerances: &[f64] = if smoke { &[default_tolerance] } else { &[default_tolerance, 1e-9] };
    for (&(t1, t2), &tolerance) in windows.iter().flat_map(|w| tolerances.iter().map(move |t| (w, t))) {
        let start = Instant::now();
        let precision = long_run_precision(t1, t2, tolerance);
        println!(
            "precision: GearPair DTE over one mesh period at {t2} s against {t1} s, tolerance {tolerance:e}: largest difference {precision:.2e} of the p-p ({:.1} s wall)",
            start.elapsed().as_secs_f64()
        );
    }
    memory(sizes.instances);
    Ok(())
}

/// GearPair's mesh with the flanks waveform: 5 um tip relief over 2 mm and 3 um lead crowning
/// on both gears, 8 um misalignment.
fn flank_gear_pair() -> Model {
    Model::from_train(&flank_gear_pair_train(), "GearPair with flanks", None).expect("a valid train")
}

fn flank_gear_pair_train() -> geartrain::train::Train {
    let mut train = geartrain::train::preset("GearPair").expect("a preset");
    for g in &mut train.gears {
        (g.tip_relief, g.tip_relief_length, g.lead_crowning) = (5e-6, 2e-3, 3e-6);
    }
    let m = &mut train.meshes[0];
    (m.waveform, m.k_mean, m.misalignment) = (geartrain::train::Waveform::Flanks, None, 8e-6);
    m.stiffness_cos.clear();
    m.ste_cos.clear();
    train
}

/// The flanks waveform: the time to solve a mesh's contact onto its grid (30 slices, 64 phases,
/// 16 forces; best of 20), and the step cost of a running flanks mesh against a table mesh that
/// holds the same tables, side by side (best of `rounds`); AutomaticD4 with all its meshes on
/// their flanks beside its contact-line meshes.
fn flank_meshes(rounds: usize, duration: f64) {
    use geartrain::model::{MeshId, Waveform};
    use geartrain::physics::flank_contact::ContactSolver;
    // The mesh damping takes its stiffness from a flanks mesh's middle block but from a table's
    // first: without it the two run the same equations.
    let mut flanks = flank_gear_pair();
    flanks.meshes[MeshId(0)].damping_ratio = 0.0;
    let asm = geartrain::physics::assembly::Assembly::new(&flanks).expect("valid");
    let (mesh, element) = (&flanks.meshes[MeshId(0)], &asm.meshes[0]);
    let Waveform::Flanks { slices, misalignment } = mesh.waveform else { unreachable!("a flanks mesh") };
    let gears = mesh.gears.map(|g| &flanks.gears[g]);
    let k_mean = geartrain::physics::stiffness::mean_mesh_stiffness(gears[0], gears[1], &element.geometry);
    // GearPair's pinion is right-handed and turns counter-clockwise.
    let settings = geartrain::physics::flank_contact::MeshSettings { slices, misalignment, lean: 1.0 };
    let solve = || ContactSolver::new(gears, &element.kind, &element.geometry, k_mean, settings).expect("valid").1;
    let solve_wall = (0..20)
        .map(|_| {
            let start = Instant::now();
            std::hint::black_box(solve());
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min);
    let mut table = flanks.clone();
    table.meshes[MeshId(0)].waveform = Waveform::Table { table: std::sync::Arc::new(solve().table), te: geartrain::train::TableTe::Loaded };
    let (mut flank_run, mut table_run): (Option<Run>, Option<Run>) = (None, None);
    for _ in 0..rounds {
        for (model, best) in [(&flanks, &mut flank_run), (&table, &mut table_run)] {
            let r = run(model, duration);
            if best.as_ref().is_none_or(|b| r.1 < b.1) {
                *best = Some(r);
            }
        }
    }
    let ((_, fw, fs, _), (_, tw, ts, _)) = (flank_run.expect("a round"), table_run.expect("a round"));
    println!(
        "\nflanks waveform: GearPair's mesh on its flanks ({slices} slices, 64 phases, 16 forces) solves in {:.2} ms; running (mesh damping off), {:.2}x real time ({fs} steps) against {:.2}x ({ts} steps) for a table mesh of the same tables: flanks/table wall per step {:.3} (the step counts differ: the step limit and error scales come from the modes, which a flanks mesh takes at its middle block and a table at its first)",
        1e3 * solve_wall,
        duration / fw,
        duration / tw,
        (fw / fs as f64) / (tw / ts as f64),
    );
    let text = geartrain::train::preset_text("AutomaticD4").expect("a preset");
    let on_flanks = Model::from_toml(&text.replace("waveform = \"contact_lines\"", "waveform = \"flanks\""), "AutomaticD4 on its flanks").expect("valid");
    let start = Instant::now();
    Simulation::new(&on_flanks).expect("valid");
    let build = start.elapsed().as_secs_f64();
    let lines = preset("AutomaticD4");
    let (mut flank_wall, mut line_wall) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..rounds {
        flank_wall = flank_wall.min(run(&on_flanks, duration).1);
        line_wall = line_wall.min(run(&lines, duration).1);
    }
    println!(
        "  AutomaticD4 with its {} meshes on their flanks: assembled in {:.1} ms, {:.2}x real time against {:.2}x on contact lines",
        on_flanks.meshes.len(),
        1e3 * build,
        duration / flank_wall,
        duration / line_wall
    );
}

/// Bodies that tilt: AutomaticD4 with the motions of its source (tilts of the parallel gears and
/// the planets) beside its four-motion variant (the k_tilt and pin_k_tilt lines left out), and
/// GearPair's flanks mesh with its pinion on two bearings 80 mm apart (its flanks follow the
/// tilt: 29 contact solves, and again about the static start's misalignment) beside the same pinion on one, side by side (best of `rounds`).
fn tilts(rounds: usize, duration: f64) {
    let text = geartrain::train::preset_text("AutomaticD4").expect("a preset");
    let four: String = text.lines().filter(|l| !l.starts_with("k_tilt") && !l.starts_with("pin_k_tilt")).collect::<Vec<_>>().join("\n");
    let four = Model::from_toml(&four, "AutomaticD4 in four motions").expect("valid");
    let six = preset("AutomaticD4");
    let flank_model = flank_gear_pair();
    let tilted_flanks = {
        let mut train = flank_gear_pair_train();
        let pinion = train.bearings.iter().position(|b| b.gear == "pinion").expect("GearPair's pinion bearing");
        let mut far = train.bearings[pinion].clone();
        far.name = "pinion_far_bearing".into();
        (far.kz, far.axial_position) = (None, 0.04);
        train.bearings[pinion].axial_position = -0.04;
        train.bearings.push(far);
        Model::from_train(&train, "GearPair with flanks and a tilting pinion", None).expect("a valid train")
    };
    let start = Instant::now();
    Simulation::new(&tilted_flanks).expect("valid");
    let build_tilted = start.elapsed().as_secs_f64();
    let start = Instant::now();
    Simulation::new(&flank_model).expect("valid");
    let build_level = start.elapsed().as_secs_f64();
    let mut walls = [f64::INFINITY; 4];
    for _ in 0..rounds {
        for (wall, model) in walls.iter_mut().zip([&six, &four, &tilted_flanks, &flank_model]) {
            *wall = wall.min(run(model, duration).1);
        }
    }
    let dofs = |m: &Model| Simulation::new(m).expect("valid").assembly().dimension();
    println!(
        "\ntilts: AutomaticD4 with its source's motions ({} coordinates) {:.2}x real time, in four motions ({}) {:.2}x: {:.2} of the wall",
        dofs(&six),
        duration / walls[0],
        dofs(&four),
        duration / walls[1],
        walls[0] / walls[1]
    );
    println!(
        "  GearPair on its flanks, the pinion tilting between bearings 80 mm apart: assembled in {:.1} ms (against {:.1} ms level), {:.2}x real time against {:.2}x level",
        1e3 * build_tilted,
        1e3 * build_level,
        duration / walls[2],
        duration / walls[3]
    );
}

/// Resident-size growth per live object of `count` made by `make`, KiB.
fn growth_per<T>(count: usize, make: impl Fn() -> T) -> (Vec<T>, f64) {
    let before = resident_kib();
    let objects: Vec<T> = (0..count).map(|_| make()).collect();
    let growth = resident_kib().saturating_sub(before);
    (objects, growth as f64 / count as f64)
}

/// Memory: a simulation alone, a whole FMU instance (instantiated from its resources and
/// initialised, through the C ABI), and an FMU state of a running instance, with the size of its
/// serialized form. Everything stays alive to the end: memory freed by one measurement would
/// be reused by the next and hide its growth.
fn memory(count: usize) {
    let model = preset("DoubleInputSplit");
    let (simulations, each) = growth_per(count, || {
        let mut s = Simulation::new(&model).expect("valid");
        s.initialize(0.0).expect("initialises");
        s
    });
    println!("memory: {} live DoubleInputSplit simulations add {each:.1} KiB resident each", simulations.len());
    let mut alive = Vec::new();
    for name in ["DoubleInputSplit", "AutomaticD4"] {
        let fmu = Unpacked::preset(name);
        let (instances, each) = growth_per(count, || {
            let host = Host::new(&fmu, None);
            host.init();
            host
        });
        println!("memory: {} whole {name} FMU instances (instantiated and initialised) add {each:.1} KiB resident each", instances.len());
        let host = Host::new(&fmu, None);
        host.init();
        host.run(0.0, 0.01, 1e-3);
        let (states, each) = growth_per(count, || {
            let mut state: Fmi2FmuState = std::ptr::null_mut();
            // SAFETY: a live instance and a fresh state pointer.
            assert_eq!(unsafe { geartrain::fmi2::exports::fmi2GetFMUstate(host.c, &mut state) }, Fmi2Status::Ok);
            state
        });
        let mut size = 0;
        // SAFETY: a state of this instance.
        unsafe { geartrain::fmi2::exports::fmi2SerializedFMUstateSize(host.c, states[0], &mut size) };
        println!(
            "memory: {} FMU states of a running {name} instance add {each:.1} KiB resident each; serialized, one takes {:.1} KiB",
            states.len(),
            size as f64 / 1024.0
        );
        alive.push((instances, host, states));
    }
    for (_, host, states) in &mut alive {
        for state in states.iter_mut() {
            // SAFETY: states of this instance, freed once.
            unsafe { geartrain::fmi2::exports::fmi2FreeFMUstate(host.c, state) };
        }
    }
    drop(simulations);
}
