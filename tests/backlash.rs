//! Backlash ([Jin et al. 2018]): the dead-zone mesh force, contact loss and its jump phenomenon.

mod common;

use common::{parse, simulation};

use geartrain::train::Train;

/// A spur pair turning on rigid bearings: the pinion driven at a speed, the wheel loaded by
/// a light torque through a soft shaft, a large static TE harmonic exciting the mesh mode.
fn pair(backlash: f64, load: f64, start_rpm: f64) -> Train {
    let text = format!(
        r#"
name = "BacklashPair"
[[gear]]
name = "pinion"
teeth = 19
normal_module = 2.5e-3
normal_pressure_angle_deg = 20.0
face_width = 0.03
mass = 0.96
[[gear]]
name = "wheel"
teeth = 51
normal_module = 2.5e-3
normal_pressure_angle_deg = 20.0
face_width = 0.03
mass = 2.67
[[mesh]]
name = "mesh"
gears = ["pinion", "wheel"]
k_mean = 4.0e8
ste_cos = [2.0e-6]
damping_ratio = 0.05
backlash = {backlash}
[[port]]
name = "input"
gear = "pinion"
drive = "speed"
speed_rpm = {start_rpm}
shaft_k = 2.0e4
shaft_damping_ratio = 0.3
[[port]]
name = "output"
gear = "wheel"
drive = "torque"
torque = {load}
inertia = 1.0e-3
shaft_k = 5.0e4
shaft_damping_ratio = 0.3
"#
    );
    parse(&text, "test pair").unwrap()
}

/// A slow speed ramp from `lo` to `hi` rpm and back (seconds each way); the DTE peak-to-peak
/// over each 1 ms step (um) up and down, on one speed grid, and the lowest contact flag seen
/// at the ends of the steps (1 driving flanks, 0 apart, -1 back flanks).
fn sweep(train: &Train, lo: f64, hi: f64, seconds: f64) -> (Vec<f64>, Vec<f64>, f64) {
    let mut sim = simulation(train).unwrap();
    sim.initialize(0.0).unwrap();
    let rate = (hi - lo) * std::f64::consts::PI / 30.0 / seconds;
    let n = (seconds / 1e-3).round() as usize;
    let mut lowest: f64 = 1.0;
    let mut run = |rate: f64| -> Vec<f64> {
        (0..n)
            .map(|_| {
                sim.set_port_input_rate(0, rate);
                sim.step(1e-3).unwrap();
                lowest = lowest.min(sim.mesh(0).contact);
                sim.mesh_statistics(0).dte_peak_to_peak() * 1e6
            })
            .collect()
    };
    let up = run(rate);
    let mut down = run(-rate);
    down.reverse();
    // Up sample i ends at lo + (i + 1) / n of the way, down sample i (reversed) starts there:
    // shift by one so both describe the same millisecond of the ramp.
    down.rotate_left(1);
    (up, down, lowest)
}

#[test]
fn backlash_bends_the_resonance_and_sweeps_up_and_down_differ() {
    // Mesh mode 5177 Hz, i.e. mesh order 1 at 16350 rpm; a 2 um static TE harmonic against a
    // 2.2 um static deflection (48 N m): near resonance the teeth part.
    let (lo, hi, seconds) = (11000.0, 19000.0, 0.4);
    let (up, down, lowest) = sweep(&pair(0.0, -48.0, lo), lo, hi, seconds);
    // Without backlash the vibration near resonance swings the approach below zero: the back
    // flanks take load, where any clearance would let the teeth part.
    assert_eq!(lowest, -1.0, "the sweep must exceed the static deflection");
    let settled = 20..up.len() - 2;
    let peak = up[settled.clone()].iter().copied().fold(0.0, f64::max);
    for i in settled.clone() {
        assert!((up[i] - down[i]).abs() < 0.03 * peak, "linear pair: up {} vs down {} at sample {i}", up[i], down[i]);
    }
    let linear_peak_at = settled.clone().max_by(|&a, &b| up[a].total_cmp(&up[b])).unwrap();
    let (up_b, down_b, lowest_b) = sweep(&pair(40e-6, -48.0, lo), lo, hi, seconds);
    assert!(lowest_b <= 0.0, "with 40 um backlash the teeth part near resonance");
    // Softening: contact loss lowers the effective stiffness, the peak moves to lower speeds.
    let peak_at = settled.clone().max_by(|&a, &b| up_b[a].total_cmp(&up_b[b])).unwrap();
    assert!(peak_at + 40 < linear_peak_at, "peak at sample {peak_at}, linear at {linear_peak_at}");
    // The down sweep stays on the upper branch below the up sweep's resonance, then jumps down.
    let band: Vec<usize> = settled.clone().filter(|&i| down_b[i] > 1.2 * up_b[i] && i < peak_at).collect();
    assert!(band.len() >= 10, "down-sweep upper branch over {} ms only", band.len());
    let ratio = band.iter().map(|&i| down_b[i] / up_b[i]).fold(0.0, f64::max);
    assert!(ratio > 1.4, "largest down/up ratio {ratio}");
}

#[test]
fn zero_backlash_is_the_linear_model() {
    // Superposition, the mark of the linear model: with constant stiffness and no static TE
    // the response to a load step of twice the size is twice the response, even for a load
    // reversal that swings the approach negative (the back flanks take the load). With
    // backlash the same steps part the teeth and superposition fails.
    let run = |backlash: f64, step: f64| -> (Vec<f64>, f64) {
        let mut train = pair(backlash, -48.0, 16000.0);
        train.meshes[0].ste_cos.clear();
        train.solver.tolerance = 1e-12;
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        sim.set_port_input(1, -48.0 + step);
        let mut lowest_contact: f64 = 1.0;
        let dte = (0..400)
            .map(|_| {
                sim.step(2.5e-5).unwrap();
                lowest_contact = lowest_contact.min(sim.mesh(0).contact);
                sim.mesh(0).dte
            })
            .collect();
        (dte, lowest_contact)
    };
    let defect = |backlash: f64| {
        let ((base, _), (one, _), (two, contact)) = (run(backlash, 0.0), run(backlash, 60.0), run(backlash, 120.0));
        assert_eq!(contact, -1.0, "the reversed load ends on the back flanks");
        let swing = one.iter().zip(&base).map(|(o, b)| (o - b).abs()).fold(0.0, f64::max);
        base.iter().zip(&one).zip(&two).map(|((b, o), t)| ((t - b) - 2.0 * (o - b)).abs()).fold(0.0, f64::max) / swing
    };
    let linear = defect(0.0);
    assert!(linear < 1e-9, "superposition defect {linear:e} of the swing");
    let with_backlash = defect(40e-6);
    assert!(with_backlash > 0.1, "superposition defect {with_backlash} with backlash");
}

#[test]
fn contact_changes_are_resolved_at_the_default_tolerance() {
    // A load reversal with 40 um backlash: the teeth part, cross the clearance and land on the
    // back flanks, with impacts in between. The default tolerance follows the tight one.
    let run = |tolerance: f64| -> Vec<f64> {
        let mut train = pair(40e-6, -48.0, 16000.0);
        train.solver.tolerance = tolerance;
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        sim.set_port_input(1, 72.0);
        (0..400)
            .map(|_| {
                sim.step(2.5e-5).unwrap();
                sim.mesh(0).dte
            })
            .collect()
    };
    let (default, tight) = (run(1e-5), run(1e-11));
    let swing = tight.iter().copied().fold(f64::MIN, f64::max) - tight.iter().copied().fold(f64::MAX, f64::min);
    let error = default.iter().zip(&tight).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / swing;
    assert!(error < 1e-3, "default tolerance off by {error:e} of the swing");
}

#[test]
fn a_reversed_load_starts_at_rest_on_the_back_flanks() {
    // The static start finds the flanks in contact: under a driving torque on the output the
    // back flanks carry it, the approach is -(b + F/k), and the pair stays at rest.
    let train = pair(40e-6, 48.0, 6000.0);
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let start = sim.mesh(0);
    assert_eq!(start.contact, -1.0);
    let mut low_speed = pair(40e-6, 48.0, 60.0);
    low_speed.meshes[0].ste_cos.clear();
    let mut sim = simulation(&low_speed).unwrap();
    sim.initialize(0.0).unwrap();
    let d0 = sim.mesh(0).dte;
    for _ in 0..20 {
        sim.step(1e-3).unwrap();
    }
    let m = sim.mesh(0);
    let geometry = &sim.assembly().meshes[0].geometry;
    let force = 48.0 / geometry.base_radius[1];
    assert!((m.dte - d0).abs() < 1e-9, "the start was not at rest: moved {:e} m", m.dte - d0);
    assert!((m.dte + 40e-6 + force / 4.0e8).abs() < 1e-8, "approach {:e} m", m.dte);
}
