//! The integrator against theory: its order of convergence, and the first parametric
//! instability region of a gear pair with k = k0 (1 + eps cos(Omega t)).

mod common;

use common::{parse, simulation};

use geartrain::solver::{DormandPrince, Imex, Integrator, LinearPart, Method, OdeSystem, TrBdf2};
use geartrain::train::{preset_text, Train};
use std::sync::Arc;

/// Two coupled undamped oscillators with a forcing term, y = [x1, x2, v1, v2].
struct Oscillators {
    scale: Vec<f64>,
}

impl OdeSystem for Oscillators {
    fn dimension(&self) -> usize {
        4
    }
    fn derivative(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = -400.0 * y[0] + 100.0 * (y[1] - y[0]) + (30.0 * t).cos();
        dy[3] = -900.0 * y[1] - 100.0 * (y[1] - y[0]);
    }
    fn error_scale(&self) -> &[f64] {
        &self.scale
    }
}

/// Fixed steps of size h: a tolerance no step can fail, the step capped at h.
fn solve(integrator: &mut dyn Integrator) -> Vec<f64> {
    let system = Oscillators { scale: vec![1.0; 4] };
    let mut y = vec![1.0, 0.0, 0.0, 0.5];
    integrator.advance(&system, 0.0, &mut y, 1.0, &mut |_, _| true).unwrap();
    y
}

/// Least-squares slope of log(error) over log(h), the errors of fixed steps h against a
/// tight DP5 reference.
fn order(steps: &[f64], fixed: &dyn Fn(f64) -> Vec<f64>) -> (f64, Vec<f64>) {
    let reference = solve(&mut DormandPrince::new(1e-13, 1e-4));
    let errors: Vec<f64> = steps.iter().map(|&h| fixed(h).iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)).collect();
    let xs: Vec<f64> = steps.iter().map(|h| h.ln()).collect();
    let ys: Vec<f64> = errors.iter().map(|e| e.ln()).collect();
    let count = steps.len() as f64;
    let (mx, my) = (xs.iter().sum::<f64>() / count, ys.iter().sum::<f64>() / count);
    let slope = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum::<f64>() / xs.iter().map(|x| (x - mx).powi(2)).sum::<f64>();
    (slope, errors)
}

#[test]
fn dormand_prince_converges_at_fifth_order() {
    // A tolerance no step can fail: the steps are the cap h.
    let (slope, errors) = order(&[0.02, 0.01, 0.005, 0.0025], &|h| solve(&mut DormandPrince::new(1e30, h)));
    assert!((slope - 5.0).abs() < 0.5, "order {slope} from errors {errors:?}");
}

#[test]
fn tr_bdf2_converges_at_second_order() {
    let (slope, errors) = order(&[0.01, 0.005, 0.0025, 0.00125], &|h| solve(&mut TrBdf2::new(1e30, h)));
    assert!((slope - 2.0).abs() < 0.5, "order {slope} from errors {errors:?}");
}

#[test]
fn imex_converges_at_fourth_order() {
    // Four fifths of the oscillators' stiffness implicit, the rest and the forcing explicit: the
    // coupling conditions of the two tableaux count as well as each one's.
    let entries = vec![(0, 0, 0.8 * 500.0, 0.0), (0, 1, -0.8 * 100.0, 0.0), (1, 0, -0.8 * 100.0, 0.0), (1, 1, 0.8 * 1000.0, 0.0)];
    let part = Arc::new(LinearPart::new(vec![1.0, 1.0], entries, Vec::new()).expect("symmetric"));
    let reference = solve(&mut DormandPrince::new(1e-13, 1e-4));
    // Its steps divide the span equally, at most h each: the order is taken over the steps taken.
    let (mut steps, mut errors) = (Vec::new(), Vec::new());
    for h in [0.02, 0.01, 0.005, 0.0025] {
        let mut imex = Imex::new(1e30, h, Some(part.clone()));
        let y = solve(&mut imex);
        steps.push(1.0 / imex.history().steps as f64);
        errors.push(y.iter().zip(&reference).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max));
    }
    let slope = (errors[0] / errors[3]).ln() / (steps[0] / steps[3]).ln();
    assert!((slope - 4.0).abs() < 0.5, "order {slope} from errors {errors:?} at steps {steps:?}");
}

#[test]
fn imex_steps_over_stiff_bearings() {
    // The stiff case of tr_bdf2_steps_over_stiff_bearings: the mean-stiffness system implicit,
    // fourth order. Its error estimate is looser than Dormand-Prince's: at the preset's 3e-5
    // the DTE errs by 1.2 % of the p-p, at 1e-6 by 5e-6.
    let (train, exact, explicit_steps) = stiff_gear_pair();
    let mut imex = train.clone();
    imex.solver.method = Method::Imex;
    imex.solver.tolerance = 1e-6;
    let (dte, imex_steps) = stiff_run(&imex);
    println!("IMEX {imex_steps} steps, Dormand-Prince {explicit_steps}, DTE error {:.2e}", relative_error(&dte, &exact));
    assert!(relative_error(&dte, &exact) < 1e-4, "IMEX DTE error {}", relative_error(&dte, &exact));
    assert!(imex_steps * 10 < explicit_steps, "IMEX {imex_steps} steps, Dormand-Prince {explicit_steps}");
}

/// GearPair with bearings 1e5 times stiffer, its converged DTE over 20 ms (tolerance 1e-11)
/// and the steps Dormand-Prince takes at the preset's tolerance.
fn stiff_gear_pair() -> (Train, Vec<Vec<f64>>, u64) {
    let mut train = parse(preset_text("GearPair").unwrap(), "preset").unwrap();
    for b in &mut train.bearings {
        for k in [&mut b.kx, &mut b.ky, &mut b.kz] {
            *k = k.map(|k| k * 1e5);
        }
    }
    let mut reference = train.clone();
    reference.solver.tolerance = 1e-11;
    let (exact, _) = stiff_run(&reference);
    let (_, explicit_steps) = stiff_run(&train);
    (train, exact, explicit_steps)
}

/// 20 ms of a train at 1 ms steps: the first mesh's DTE after each, and the internal steps.
fn stiff_run(train: &Train) -> (Vec<Vec<f64>>, u64) {
    let mut sim = simulation(train).unwrap();
    sim.initialize(0.0).unwrap();
    let dte: Vec<Vec<f64>> = (0..20)
        .map(|_| {
            sim.step(1e-3).unwrap();
            vec![sim.mesh(0).dte]
        })
        .collect();
    (dte, sim.internal_steps())
}

/// The path error that drives the forced response, m.
const PATH_ERROR: f64 = 1e-8;

/// A spur pair turning freely (one torque-driven port at zero torque, rigid supports), with
/// k = k0 (1 + eps cos(2 pi phi)), damping ratio zeta, and a small static-TE error at mesh
/// frequency that keeps a bounded forced response going where the pair is stable.
fn mathieu_pair(eps: f64, zeta: f64) -> Train {
    let text = preset_text("GearPair")
        .unwrap()
        .replace("helix_angle_deg = 32.1467", "helix_angle_deg = 0.0")
        .replace("hand = \"right\"", "")
        .replace("hand = \"left\"", "")
        .replace("stiffness_cos = [1.15e7]", &format!("stiffness_cos = [{:e}]", eps * 4.19e8))
        .replace("ste_cos = [-2.0e-7]", &format!("te_amplitude = {PATH_ERROR:e}"))
        .replace("damping_ratio = 0.05", &format!("damping_ratio = {zeta}"));
    let mut train = parse(&text, "mathieu").unwrap();
    train.bearings.clear();
    train.ports.retain(|p| p.name == "input");
    let port = &mut train.ports[0];
    port.drive = geartrain::train::Drive::Torque;
    port.torque = 0.0;
    port.inertia = Some(1e-3);
    port.shaft_k = 1e-3;
    train
}

/// Whether the response at Omega = r omega_n grows to a hundred times the path error over 600
/// periods of omega_n (or runs away, which the model reports as an error). The stable forced
/// response stays near the path error; an unstable one grows until the rotation, which pays
/// for the growth through the reaction of the mesh's phase-dependent energy, detunes it.
fn grows(eps: f64, zeta: f64, r: f64) -> bool {
    let mut train = mathieu_pair(eps, zeta);
    let probe = simulation(&train).unwrap();
    // The mesh mode: the highest one (the port mode sits near 1 Hz).
    let f_n = probe.modes().last().unwrap().frequency;
    let teeth = train.gears[0].teeth as f64;
    train.ports[0].speed_rpm = r * f_n / teeth * 60.0;
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let period = 1.0 / f_n;
    let mut largest: f64 = 0.0;
    for _ in 0..600 {
        if sim.step(period).is_err() {
            return true;
        }
        largest = largest.max(sim.mesh(0).dte.abs());
    }
    largest > 100.0 * PATH_ERROR
}

/// Band edges of first-order theory: (1 - r^2/4)^2 + zeta^2 r^2 = eps^2/4.
fn edges(eps: f64, zeta: f64) -> (f64, f64) {
    // In x = r^2: x^2/16 + (zeta^2 - 1/2) x + 1 - eps^2/4 = 0.
    let (a, b, c) = (1.0 / 16.0, zeta * zeta - 0.5, 1.0 - eps * eps / 4.0);
    let d = (b * b - 4.0 * a * c).sqrt();
    (((-b - d) / (2.0 * a)).sqrt(), ((-b + d) / (2.0 * a)).sqrt())
}

#[test]
fn parametric_instability_fills_the_first_region_and_nothing_else() {
    for zeta in [0.0, 0.03] {
        let (lo, hi) = edges(0.2, zeta);
        assert!(!grows(0.2, zeta, 0.98 * lo), "zeta {zeta}: stable below {lo}");
        assert!(grows(0.2, zeta, 1.02 * lo), "zeta {zeta}: unstable above {lo}");
        assert!(grows(0.2, zeta, 0.5 * (lo + hi)), "zeta {zeta}: unstable at the centre");
        assert!(grows(0.2, zeta, 0.98 * hi), "zeta {zeta}: unstable below {hi}");
        assert!(!grows(0.2, zeta, 1.02 * hi), "zeta {zeta}: stable above {hi}");
    }
    // zeta = 0.06: zeta^2 r^2 > eps^2/4 near r = 2, no growth anywhere.
    for r in [1.9, 1.95, 2.0, 2.05, 2.1] {
        assert!(!grows(0.2, 0.06, r), "zeta 0.06 must not grow at r = {r}");
    }
}

/// DTE of every mesh after each of `steps` communication steps of length h.
fn dte_run(train: &Train, h: f64, steps: usize) -> Vec<Vec<f64>> {
    let mut sim = simulation(train).unwrap();
    sim.initialize(0.0).unwrap();
    (0..steps)
        .map(|_| {
            sim.step(h).unwrap();
            (0..train.meshes.len()).map(|m| sim.mesh(m).dte).collect()
        })
        .collect()
}

/// Largest |a - b| over the run relative to b's peak-to-peak, worst mesh.
fn relative_error(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    (0..b[0].len())
        .map(|m| {
            let pp = b.iter().map(|r| r[m]).fold(f64::MIN, f64::max) - b.iter().map(|r| r[m]).fold(f64::MAX, f64::min);
            a.iter().zip(b).map(|(x, y)| (x[m] - y[m]).abs()).fold(0.0, f64::max) / pp
        })
        .fold(0.0, f64::max)
}

#[test]
fn rectangular_stiffness_jumps_are_integrated_to_the_accuracy_target() {
    // DoubleInputSplit's split meshes jump between one and two tooth pairs ~41000 times a
    // second. The integrator stops at every jump predicted at the step's start and holds the
    // level between jumps: the default tolerance stays within 0.1 % of the DTE p-p of a
    // converged run, and the result does not depend on the communication step.
    let train = parse(preset_text("DoubleInputSplit").unwrap(), "preset").unwrap();
    let mut tight = train.clone();
    tight.solver.tolerance = 1e-10;
    let reference = dte_run(&tight, 1e-3, 20);
    let default = dte_run(&train, 1e-3, 20);
    assert!(relative_error(&default, &reference) < 1e-3, "{}", relative_error(&default, &reference));
    let fine: Vec<Vec<f64>> = dte_run(&tight, 1e-4, 200).into_iter().skip(9).step_by(10).collect();
    assert!(relative_error(&fine, &reference) < 1e-5, "{}", relative_error(&fine, &reference));
    // The two split meshes of one pinion jump at the same instant and switch together: the
    // stage's load sharing (a maximum over sampled forces, which a half-switched sample
    // would spoil) does not depend on the tolerance.
    let sharing = |tolerance: f64| {
        let mut train = train.clone();
        train.solver.tolerance = tolerance;
        let faulty = common::mesh_index(&train, "right_split_1");
        train.meshes[faulty].ste_mean = 20e-6;
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        for _ in 0..10 {
            sim.step(1e-3).unwrap();
        }
        sim.stage(0).coefficient()
    };
    let (loose, tight) = (sharing(1e-5), sharing(1e-10));
    assert!((loose - tight).abs() < 1e-6 * tight, "{loose} vs {tight}");
}

#[test]
fn tr_bdf2_steps_over_stiff_bearings() {
    // GearPair with bearings 1e5 times stiffer: modes up to ~0.2 MHz that the mesh barely
    // excites. Dormand-Prince must resolve them (half a period per step at most); TR-BDF2
    // damps them and steps at the pace of the mesh, at the DTE accuracy target.
    let (train, exact, explicit_steps) = stiff_gear_pair();
    let mut implicit = train.clone();
    implicit.solver.method = Method::TrBdf2;
    implicit.solver.tolerance = 1e-8;
    let (dte, implicit_steps) = stiff_run(&implicit);
    assert!(relative_error(&dte, &exact) < 1e-3, "TR-BDF2 DTE error {}", relative_error(&dte, &exact));
    assert!(implicit_steps * 10 < explicit_steps, "TR-BDF2 {implicit_steps} steps, Dormand-Prince {explicit_steps}");
}

#[test]
fn tr_bdf2_reproduces_the_static_load() {
    // The mean tooth force under a static load is T / (r_b cos beta_b), as with Dormand-Prince
    // (the energy balance of both methods is in tests/physics.rs).
    let mut train = parse(preset_text("GearPair").unwrap(), "preset").unwrap();
    train.solver.method = Method::TrBdf2;
    train.solver.tolerance = 1e-9;
    train.meshes[0].stiffness_cos.clear();
    train.meshes[0].ste_cos.clear();
    let output = train.ports.iter().position(|p| p.name == "output").unwrap();
    let mut sim = simulation(&train).unwrap();
    sim.set_port_input(output, -300.0);
    sim.initialize(0.0).unwrap();
    for _ in 0..20 {
        sim.step(1e-3).unwrap();
    }
    let geometry = &sim.assembly().meshes[0].geometry;
    let expected = 300.0 / (geometry.base_radius[1] * geometry.base_helix_angle.cos());
    assert!((sim.mesh_statistics(0).force_mean() - expected).abs() < 1e-3 * expected);
}

#[test]
fn a_step_too_long_for_its_new_speed_is_refused_before_it_runs() {
    // GearPair from 100 rpm to 60000 rpm: 100 s at the new speed needs ~4e6 internal steps
    // (two per mesh period, 19 kHz), over the bound of 2e6; at the old speed it would need
    // ~1.2e6 (the modal limit), pass the bound and run for minutes.
    let train = geartrain::train::preset("GearPair").unwrap();
    let rpm = std::f64::consts::PI / 30.0;
    let mut sim = simulation(&train).unwrap();
    sim.set_port_input(0, 100.0 * rpm);
    sim.initialize(0.0).unwrap();
    sim.step(1e-3).unwrap();
    let state = sim.state().to_vec();
    sim.set_port_input(0, 60000.0 * rpm);
    let refusal = sim.step(100.0).unwrap_err().to_string();
    assert!(refusal.contains("internal steps") && refusal.contains("use shorter communication steps"), "{refusal}");
    // Nothing moved: the run goes on, here with the same change of speed ramped over 1 s through
    // the input's derivative (a jump of the speed would load the teeth beyond contact).
    assert_eq!(sim.state(), &state[..]);
    assert_eq!(sim.time(), 1e-3);
    sim.set_port_input(0, 100.0 * rpm);
    sim.set_port_input_rate(0, 59900.0 * rpm);
    sim.step(1.0).unwrap();
    assert!((sim.port_speed(0) - 60000.0 * rpm).abs() < 1e-6 * 60000.0 * rpm, "{}", sim.port_speed(0) / rpm);
}

#[test]
fn the_jumps_a_step_meets_are_those_of_the_mesh_cycles_and_within_their_bound() {
    // A speed-driven pair whose stiffness is a rectangular wave jumps twice per mesh cycle
    // (single to double contact and back): in a step of h at speed w, 2 z_1 w h / 2 pi jumps, up to
    // one more or less by where the step starts in the cycle, each an approach and an arrival
    // segment, and one segment more. The admission's bound holds them.
    let text = geartrain::train::preset_text("GearPair").unwrap().replacen("stiffness_cos = [1.15e7]", "waveform = \"rectangular\"", 1);
    let train = common::parse(&text, "rectangular GearPair").unwrap();
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let (z, w) = (f64::from(train.gears[0].teeth), sim.port_speed(0));
    for h in [1e-4, 1e-3, 4e-3] {
        let bound = sim.jump_estimate(h);
        sim.step(h).unwrap();
        let (segments, jumps) = (sim.segments() as f64, 2.0 * z * w * h / (2.0 * std::f64::consts::PI));
        assert!((segments - (2.0 * jumps + 1.0)).abs() <= 2.0 + 1e-9, "h = {h}: {segments} segments for {jumps} jumps");
        assert!(segments <= 2.0 * bound + 1.0, "h = {h}: {segments} segments, bound {bound}");
    }
    // The presets' trains with jumps stay within their bound too.
    for name in geartrain::train::PRESET_NAMES {
        let mut sim = simulation(&geartrain::train::preset(name).unwrap()).unwrap();
        sim.initialize(0.0).unwrap();
        let bound = sim.jump_estimate(2e-3);
        sim.step(2e-3).unwrap();
        assert!(sim.segments() as f64 <= 2.0 * bound + 1.0, "{name}: {} segments, bound {bound}", sim.segments());
    }
}
