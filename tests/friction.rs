//! Friction and power loss: the teeth's sliding friction against Niemann's loss factor and
//! against the geometry of the path of contact, the energy balance of every communication step,
//! the reversal at the pitch point, the bearings' losses.

mod common;

use common::{parse, simulation};
use geartrain::physics::assembly::{Assembly, Axis};
use geartrain::simulation::Simulation;
use geartrain::train::{preset_text, Train, PRESET_NAMES};
use std::f64::consts::PI;

/// The involute geometry of a standard pair without profile shift at its reference centre
/// distance (ISO 21771), worked out here from the file's numbers: what the expected values rest on.
struct Pair {
    teeth: [f64; 2],
    base_radius: [f64; 2],
    tip_radius: [f64; 2],
    /// Transverse pressure angle (the working one: no shifts), base helix angle, rad.
    alpha: f64,
    beta_b: f64,
    /// Transverse base pitch, m.
    base_pitch: f64,
    width: f64,
}

impl Pair {
    fn new(teeth: [f64; 2], module: f64, pressure_angle_deg: f64, helix_angle_deg: f64, width: f64) -> Pair {
        let beta = helix_angle_deg.to_radians();
        let alpha = (pressure_angle_deg.to_radians().tan() / beta.cos()).atan();
        let pitch_radius = teeth.map(|z| 0.5 * z * module / beta.cos());
        Pair {
            teeth,
            base_radius: pitch_radius.map(|r| r * alpha.cos()),
            tip_radius: pitch_radius.map(|r| r + module),
            alpha,
            beta_b: (beta.tan() * alpha.cos()).atan(),
            base_pitch: PI * module / beta.cos() * alpha.cos(),
            width,
        }
    }

    /// The addendum contact ratios eps_1, eps_2: each gear's tip beyond the pitch point along the
    /// path, in base pitches.
    fn addendum_ratios(&self) -> [f64; 2] {
        [0, 1].map(|i| ((self.tip_radius[i].powi(2) - self.base_radius[i].powi(2)).sqrt() - self.base_radius[i] * self.alpha.tan()) / self.base_pitch)
    }

    fn overlap_ratio(&self, helix_angle_deg: f64, module: f64) -> f64 {
        self.width * helix_angle_deg.to_radians().sin() / (PI * module)
    }

    /// Niemann's H_V = pi (u + 1) / (z_1 u cos beta_b) (1 - eps_alpha + eps_1^2 + eps_2^2): the
    /// pairs of a spur mesh share the load equally in double contact.
    fn niemann(&self) -> f64 {
        let [e1, e2] = self.addendum_ratios();
        self.loss_prefactor() * (1.0 - (e1 + e2) + e1 * e1 + e2 * e2)
    }

    /// The same for a load uniform along contact lines of constant total length (eps_beta a
    /// whole number, nearly so beyond 1): the mean of |s| over the path, pi (u + 1) / (z_1 u
    /// cos beta_b) (eps_1^2 + eps_2^2) / eps_alpha.
    fn uniform_lines(&self) -> f64 {
        let [e1, e2] = self.addendum_ratios();
        self.loss_prefactor() * (e1 * e1 + e2 * e2) / (e1 + e2)
    }

    fn loss_prefactor(&self) -> f64 {
        let u = self.teeth[1] / self.teeth[0];
        PI * (u + 1.0) / (self.teeth[0] * u * self.beta_b.cos())
    }

    /// The mean tooth loss over mu P_in with a load uniform along the contact lines, by
    /// quadrature of the plane of action (lines at xi = phi + k + eps_beta u, u across the face;
    /// the path from -eps_2 to eps_1 about the pitch point): (1 + 1/u) mean(sum w |s|) / (r_b,1
    /// cos beta_b), the sliding speed at s from the pitch point being omega_1 (1 + 1/u) s.
    fn uniform_load_factor(&self, eps_beta: f64) -> f64 {
        let [e1, e2] = self.addendum_ratios();
        let (phases, points) = (1000, 1000);
        let mut mean = 0.0;
        for i in 0..phases {
            let phi = (i as f64 + 0.5) / phases as f64;
            let (mut length, mut lever) = (0.0, 0.0);
            for k in -8..8 {
                for j in 0..points {
                    let u = (j as f64 + 0.5) / points as f64;
                    // From the pitch point, base pitches.
                    let s = phi + k as f64 + eps_beta * u - e2;
                    if (-e2..=e1).contains(&s) {
                        length += 1.0;
                        lever += s.abs();
                    }
                }
            }
            mean += lever / length * self.base_pitch / phases as f64;
        }
        let u = self.teeth[1] / self.teeth[0];
        (1.0 + 1.0 / u) * mean / (self.base_radius[0] * self.beta_b.cos())
    }
}

/// GearPair's geometry with `helix` (deg), its mesh's `waveform`, friction coefficient `mu`, the
/// input at `rpm`, no static TE.
fn pair(helix: f64, waveform: &str, mu: f64, rpm: f64) -> Train {
    let mut text = preset_text("GearPair")
        .unwrap()
        .replace("helix_angle_deg = 32.1467", &format!("helix_angle_deg = {helix}"))
        .replace("speed_rpm = 6000.0", &format!("speed_rpm = {rpm}"))
        .replace("ste_cos = [-2.0e-7]", "")
        .replace("stiffness_cos = [1.15e7]", &format!("waveform = \"{waveform}\"\nfriction_coefficient = {mu}"));
    if helix == 0.0 {
        text = text.replace("hand = \"right\"", "").replace("hand = \"left\"", "");
    }
    parse(&text, "friction pair").unwrap()
}

fn gear_pair_geometry(helix: f64) -> Pair {
    Pair::new([19.0, 51.0], 2.5e-3, 20.0, helix, 0.0312)
}

/// Mean over `steps` communication steps of h after `settle` of them: per mesh its power loss,
/// per port its power, W.
fn means(sim: &mut Simulation, h: f64, settle: usize, steps: usize) -> (Vec<f64>, Vec<f64>) {
    for _ in 0..settle {
        sim.step(h).unwrap();
    }
    let (meshes, ports) = (sim.assembly().meshes.len(), sim.assembly().speed_ports.len() + sim.assembly().torque_ports.len());
    let (mut loss, mut power) = (vec![0.0; meshes], vec![0.0; ports]);
    for _ in 0..steps {
        sim.step(h).unwrap();
        for (i, l) in loss.iter_mut().enumerate() {
            *l += sim.mesh_power_loss(i) / steps as f64;
        }
        for (p, w) in power.iter_mut().enumerate() {
            *w += sim.port_power(p) / steps as f64;
        }
    }
    (loss, power)
}

/// The friction loss of the mesh (its loss less that without friction) over mu P_in, at a slow
/// steady run of whole mesh cycles.
fn measured_loss_factor(helix: f64, waveform: &str, mu: f64) -> f64 {
    let rpm = 60.0;
    let mesh_period = 60.0 / (rpm * 19.0);
    let h = mesh_period / 8.0;
    let run = |mu: f64| {
        let mut sim = simulation(&pair(helix, waveform, mu, rpm)).unwrap();
        sim.initialize(0.0).unwrap();
        means(&mut sim, h, 8 * 40, 8 * 60)
    };
    let (with, power) = run(mu);
    let (without, _) = run(0.0);
    (with[0] - without[0]) / (mu * power[0])
}

#[test]
fn a_spur_pair_loses_mu_h_v_of_its_power_in_its_teeth() {
    // Anchor 1: Niemann's loss factor for equal sharing in double contact (a stiffness uniform
    // per unit contact length: the rectangular wave of equal pairs).
    let geometry = gear_pair_geometry(0.0);
    let expected = geometry.niemann();
    // To first order in mu (the normal force the output torque needs changes by O(mu) with the
    // friction's moments, which moves the loss factor by about -0.5 % per 0.01 of mu).
    let measured = measured_loss_factor(0.0, "rectangular", 0.02);
    println!("spur H_V: {measured:.5} at mu = 0.02, Niemann's {expected:.5}");
    assert!((measured / expected - 1.0).abs() < 0.02, "H_V measured {measured:.5} against Niemann's {expected:.5}");
    // The quadrature of the uniform load gives Niemann's value for a spur pair.
    assert!((geometry.uniform_load_factor(0.0) / expected - 1.0).abs() < 2e-3);
}

#[test]
fn a_helical_pair_loses_what_its_contact_lines_slide() {
    // Anchor 1 for a helical pair: a load uniform along the contact lines.
    let helix = 32.1467;
    let geometry = gear_pair_geometry(helix);
    let eps_beta = geometry.overlap_ratio(helix, 2.5e-3);
    let expected = geometry.uniform_load_factor(eps_beta);
    let measured = measured_loss_factor(helix, "contact_lines", 0.02);
    println!(
        "helical H_V: {measured:.5} at mu = 0.02, contact lines {expected:.5}, closed form {:.5}, Niemann's spur sharing {:.5}",
        geometry.uniform_lines(),
        geometry.niemann()
    );
    assert!((measured / expected - 1.0).abs() < 0.02, "H_V measured {measured:.5} against {expected:.5} (Niemann's spur sharing: {:.5})", geometry.niemann());
    // With eps_beta = 2.11 the total contact length hardly varies: the closed form holds, and
    // it lies 19 % above the spur sharing of Niemann's formula.
    assert!((geometry.uniform_lines() / expected - 1.0).abs() < 2e-3, "{} {expected}", geometry.uniform_lines());
    assert!(geometry.uniform_lines() / geometry.niemann() > 1.15);
}

/// A preset with friction mu on every cylindrical mesh, its planetary sets' included (a
/// face-gear mesh takes none).
fn with_friction(name: &str, mu: f64) -> Train {
    let mut train = Train::parse(preset_text(name).unwrap(), name).unwrap();
    let face: Vec<String> = train.gears.iter().filter(|g| g.face.is_some()).map(|g| g.name.clone()).collect();
    for m in train.meshes.iter_mut().filter(|m| !m.gears.iter().any(|g| face.contains(g))) {
        m.friction_coefficient = mu;
    }
    for s in train.planetary_sets.iter_mut() {
        s.sun_mesh.friction_coefficient = mu;
        s.ring_mesh.friction_coefficient = mu;
    }
    train
}

/// Every cylindrical mesh of every preset, given friction: its sliding vanishes at the pitch
/// point (external, internal, planets in their carriers' frames) and grows along the path as
/// the two gears' rates relative to the mesh's frame give.
#[test]
fn the_sliding_reverses_at_the_pitch_point_in_every_kind_of_mesh() {
    for name in PRESET_NAMES {
        let train = with_friction(name, 0.05);
        let model = common::model(&train).unwrap();
        let asm = Assembly::new(&model).unwrap();
        let mut kinds = std::collections::BTreeSet::new();
        for (m, mesh) in asm.meshes.iter().zip(model.meshes.values()) {
            let Some(f) = &m.friction else { continue };
            kinds.insert((format!("{:?}", m.kind).chars().take(8).collect::<String>(), mesh.planet_of.is_some()));
            assert!(f.base_rate.abs() < 1e-9 * f.sliding_rate.abs() * f.base_pitch, "{name} {}: sliding {} at the pitch point", mesh.name, f.base_rate);
            assert!(f.sliding_rate != 0.0, "{name} {}: no sliding", mesh.name);
        }
        if name == "AutomaticD4" {
            // External pairs, the suns and rings of planets in their carriers' frames.
            assert!(kinds.len() >= 3, "{kinds:?}");
        }
    }
}

/// The largest miss of the energy balance over a step (stored energy change against the ports'
/// work less the losses) after the first 20 of `steps` steps of h, and the loss of the last step.
fn balance_miss(train: &Train, h: f64, steps: usize) -> (f64, f64, Simulation) {
    let mut sim = simulation(train).unwrap();
    sim.initialize(0.0).unwrap();
    let ports = train.ports.len();
    let mut worst: f64 = 0.0;
    for step in 0..steps {
        let before = sim.stored_energy();
        sim.step(h).unwrap();
        let work: f64 = (0..ports).map(|p| sim.port_power(p) * h).sum();
        let residual = sim.stored_energy() - before - (work - sim.train_power_loss() * h);
        if step >= 20 {
            worst = worst.max(residual.abs());
        }
    }
    let loss = sim.train_power_loss() * h;
    (worst, loss, sim)
}

#[test]
fn the_port_powers_pay_for_every_loss_step_by_step() {
    // Anchor 2: input - output - losses = the change of the stored energy, each communication
    // step, with friction in the teeth and the bearings.
    let mut text = preset_text("GearPair").unwrap().replace("stiffness_cos = [1.15e7]", "stiffness_cos = [1.15e7]\nfriction_coefficient = 0.06");
    text = text.replace("damping_ratio = 0.02  #", "drag_torque = 0.05\nfriction_coefficient = 0.0015\nmean_diameter = 0.04\ndamping_ratio = 0.02  #");
    let (worst, loss, sim) = balance_miss(&parse(&text, "lossy pair").unwrap(), 1e-4, 300);
    println!("GearPair with friction: the balance misses by at most {worst:.3e} J a step that loses {loss:.3e} J; efficiency {:.5}", sim.train_efficiency());
    assert!(worst < 1e-3 * loss, "the balance misses by {worst:e} J in a step that loses {loss:e} J");
    assert!(sim.train_efficiency() < 1.0 && sim.train_efficiency() > 0.95, "efficiency {}", sim.train_efficiency());
    assert!(sim.train_heat() > 0.0);
}

#[test]
fn a_rectangular_wave_is_paid_for_at_its_jumps() {
    // The tooth spring's energy jumps with the stiffness; the impulse on the phase pays for it.
    let (worst, loss, _) = balance_miss(&pair(0.0, "rectangular", 0.05, 3000.0), 1e-4, 300);
    println!("rectangular wave: the balance misses by at most {worst:.3e} J a step that loses {loss:.3e} J");
    assert!(worst < 1e-3 * loss, "the balance misses by {worst:e} J in a step that loses {loss:e} J");
}

#[test]
fn split_torque_ports_pay_its_damping() {
    // Anchor 2 without friction: what the ports put in less what they take out is what the
    // dampers dissipate, on the mean.
    let name = "SplitTorque";
    let train = Train::parse(preset_text(name).unwrap(), name).unwrap();
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let h = train.experiment.step_size;
    // Past the start's transient: modes whose only damping is the meshes' ring for seconds.
    for _ in 0..30_000 {
        sim.step(h).unwrap();
    }
    let ports = sim.assembly().speed_ports.len() + sim.assembly().torque_ports.len();
    let (mut difference, mut damping) = (0.0, 0.0);
    let start = sim.stored_energy();
    let steps = 50_000;
    for _ in 0..steps {
        sim.step(h).unwrap();
        difference += (0..ports).map(|p| sim.port_power(p)).sum::<f64>() / steps as f64;
        damping += sim.train_power_loss() / steps as f64;
    }
    let stored = (sim.stored_energy() - start) / (steps as f64 * h);
    println!("SplitTorque: ports {difference:.3} W, damping {damping:.3} W, stored {stored:.3} W");
    assert!((difference - damping).abs() < 0.02 * damping, "ports {difference} W, damping {damping} W, stored {stored} W");
}

#[test]
fn the_friction_force_turns_where_the_contact_passes_the_pitch_point() {
    // Anchor 3: a slow spur pair; the net friction of its pairs turns where a pair passes the
    // pitch point, eps_2 base pitches after it entered the path (where the rectangular wave
    // rises), once the flanks' stick there has ended, and the bearings see the turn across the
    // line of action.
    let mu = 0.05;
    let rpm = 60.0;
    // Bearings damped heavily, so that their forces follow the friction within a few samples.
    let mut train = pair(0.0, "rectangular", mu, rpm);
    train.bearings.iter_mut().for_each(|b| b.damping_ratio = 0.5);
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let geometry = gear_pair_geometry(0.0);
    let [_, e2] = geometry.addendum_ratios();
    let eps_alpha: f64 = geometry.addendum_ratios().iter().sum();
    let mesh_period = 60.0 / (rpm * 19.0);
    let samples = 2000;
    let h = mesh_period / samples as f64;
    for _ in 0..4 * samples {
        sim.step(h).unwrap();
    }
    // Phase 0 is where a pair enters: sample the next cycle.
    let (mut friction, mut across, mut phases, mut forces) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    // The line of action of this mesh runs along (sin(alpha), cos(alpha)) (installation angle 0,
    // pinion turning counter-clockwise): its normal across it along e_z x l.
    for _ in 0..3 * samples / 2 {
        sim.step(h).unwrap();
        phases.push(sim.mesh(0).phase);
        friction.push(sim.mesh_friction_force(0));
        forces.push(sim.mesh(0).force);
        let n = sim.assembly().meshes[0].normal;
        let t = [-n[1], n[0]];
        let wheel = t[0] * sim.bearing_force(1, Axis::X) + t[1] * sim.bearing_force(1, Axis::Y);
        across.push(wheel);
    }
    let force = forces[0];
    // The pitch point lies eps_2 after the entry; a pair passes it in double or single contact.
    let pitch = e2 - e2.floor();
    // The single pair passes it: the net friction turns from -mu F to +mu F (a pair entering or
    // leaving changes it by mu F / 2 or mu F). Friction follows the actual sliding: where a pair
    // enters, the rectangular wave's impulse sets the mesh swinging, and the sliding with it; the
    // pitch point is passed in single contact, half a cycle from there.
    let single_contact = |i: usize| (phases[i] - phases[i].floor() - pitch).abs() < 0.25 * (1.0 - (eps_alpha - 1.0));
    assert!(eps_alpha - 1.0 < pitch && pitch < 1.0, "the pitch point in single contact for this pair");
    let at_pitch = (1..phases.len()).find(|&i| single_contact(i) && phases[i] - phases[i].floor() >= pitch).expect("the pitch point is passed");
    // Past the pitch point the flanks stick while the friction turns: the sliding a + b s stays at
    // zero (within `friction::SLIDING_THRESHOLD`) as the bearings give way across the line of
    // action by delta = 2 mu F (1 / k_1 + 1 / k_2), the rolling b s being taken up by their
    // motion a: delta = b s^2 / (2 s'), so the stick ends s = sqrt(2 s' delta / b) past the pitch
    // point (s' the contact's speed along the path, b the rolling's sliding per metre of it).
    let k_bearing = train.bearings[0].kx.expect("the pinion bearing's stiffness");
    assert!(train.bearings.iter().all(|b| b.kx == Some(k_bearing) && b.ky == Some(k_bearing)), "isotropic bearings, all alike");
    let delta = 2.0 * mu * force * 2.0 / k_bearing;
    let base_pitch = std::f64::consts::PI * 2.5e-3 * 20f64.to_radians().cos();
    let contact_speed = base_pitch / mesh_period;
    let rolling = sim.assembly().meshes[0].friction.as_ref().unwrap().sliding_rate * rpm * std::f64::consts::PI / 30.0;
    let stick = (2.0 * contact_speed * delta / rolling).sqrt() / base_pitch;
    let end = (at_pitch..phases.len()).find(|&i| friction[i] >= 0.999 * mu * forces[i]).expect("the friction turns");
    let turned = phases[end] - phases[end].floor() - pitch;
    assert!((turned / stick - 1.0).abs() < 0.15, "the friction has turned {turned} cycles past the pitch point, the stick ends {stick} past it");
    // From -mu F to +mu F, the normal force itself changing with the friction's moments.
    let before = at_pitch - 5;
    let jump = friction[end] - friction[before];
    let expected = mu * (forces[end] + forces[before]);
    assert!((jump / expected - 1.0).abs() < 1e-3, "friction jump {jump} N against mu (F- + F+) = {expected} N");
    // The wheel takes the jump at the contact and passes it to its bearing (1 ms to 2.6 ms after
    // the turn against 2.6 ms to 1 ms before the pitch point; the next pair enters 2.8 ms after
    // the turn).
    let mean = |range: std::ops::Range<usize>| range.clone().map(|j| across[j]).sum::<f64>() / range.len() as f64;
    let bearing_jump = mean(end + 40..end + 100) - mean(before - 100..before - 40);
    assert!((bearing_jump / jump - 1.0).abs() < 0.05, "the wheel bearing's force across the line of action jumps {bearing_jump} N, the friction {jump} N");
}

#[test]
fn a_bearing_loses_its_drag_and_its_load_friction() {
    // T = T_0 + mu_b |F| d_m / 2 against the spin: at a steady run the bearing's loss less its
    // damping is T omega.
    let (drag, mu_b, d_m) = (0.2, 0.002, 0.05);
    let base = preset_text("GearPair").unwrap();
    let lossy = base.replacen(
        "damping_ratio = 0.02  #",
        &format!("drag_torque = {drag}\nfriction_coefficient = {mu_b}\nmean_diameter = {d_m}\ndamping_ratio = 0.02  #"),
        1,
    );
    let run = |text: &str| {
        let mut sim = simulation(&parse(text, "bearing").unwrap()).unwrap();
        sim.initialize(0.0).unwrap();
        for _ in 0..400 {
            sim.step(1e-4).unwrap();
        }
        let load = (sim.bearing_force(0, Axis::X).powi(2) + sim.bearing_force(0, Axis::Y).powi(2) + sim.bearing_force(0, Axis::Z).powi(2)).sqrt();
        (sim.bearing_power_loss(0), load, sim.gear_speed(0))
    };
    let (with, load, speed) = run(&lossy);
    let (without, _, _) = run(base);
    let expected = (drag + mu_b * load * 0.5 * d_m) * speed.abs();
    assert!(((with - without) / expected - 1.0).abs() < 0.01, "bearing loss {} W against {expected} W", with - without);
}

#[test]
fn bad_friction_numbers_are_refused_with_the_bound() {
    let base = preset_text("GearPair").unwrap();
    let refused = |from: &str, to: &str, words: &[&str]| {
        let text = base.replacen(from, to, 1);
        let error = parse(&text, "bad").err().unwrap_or_else(|| panic!("{to} accepted")).to_string();
        for w in words {
            assert!(error.contains(w), "{to}: {error}");
        }
    };
    let mesh = "damping_ratio = 0.05";
    refused(mesh, "damping_ratio = 0.05\nfriction_coefficient = -0.1", &["friction_coefficient", "0.5"]);
    refused(mesh, "damping_ratio = 0.05\noil_viscosity = 0.03", &["roughness"]);
    refused(mesh, "damping_ratio = 0.05\noil_viscosity = 30\nroughness = 4e-7", &["oil_viscosity", "0.03 Pa s?"]);
    refused(mesh, "damping_ratio = 0.05\noil_viscosity = 0.03\nroughness = 0.4", &["roughness", "4e-7 m?"]);
    refused(mesh, "damping_ratio = 0.05\noil_viscosity = 0.03\nroughness = 4e-7\nfriction_coefficient = 0.05", &["both"]);
    let bearing = "damping_ratio = 0.02  #";
    refused(bearing, "friction_coefficient = 0.002\ndamping_ratio = 0.02  #", &["mean_diameter"]);
    refused(bearing, "friction_coefficient = 0.002\nmean_diameter = 50\ndamping_ratio = 0.02  #", &["mean_diameter", "0.05 m?"]);
}

/// The amplitude of the line at `frequency` (Hz) in samples x taken every dt (s), over a whole
/// number of its periods.
fn line(x: &[f64], dt: f64, frequency: f64) -> f64 {
    let periods = (x.len() as f64 * dt * frequency).floor();
    let n = (periods / (frequency * dt)).round() as usize;
    let (mut c, mut s) = (0.0, 0.0);
    for (i, v) in x[..n].iter().enumerate() {
        let angle = 2.0 * PI * frequency * i as f64 * dt;
        c += v * angle.cos();
        s += v * angle.sin();
    }
    2.0 * c.hypot(s) / n as f64
}

/// EvReducer at its nominal point with friction mu in both meshes: per mesh its loss, the
/// ports' powers, and per bearing the force across its mesh's line of action (the input bearing
/// the first mesh's, the others the second's) sampled every dt.
fn ev_reducer(mu: f64, dt: f64, samples: usize) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let mut sim = simulation(&with_friction("EvReducer", mu)).unwrap();
    sim.initialize(0.0).unwrap();
    let (loss, power) = means(&mut sim, 1e-4, 200, 200);
    let mut across = vec![Vec::new(); 3];
    for _ in 0..samples {
        sim.step(dt).unwrap();
        for (b, list) in across.iter_mut().enumerate() {
            let m = if b == 0 { 0 } else { 1 };
            let n = sim.assembly().meshes[m].normal;
            let t = [-n[1], n[0]];
            let norm = t[0].hypot(t[1]);
            list.push((t[0] * sim.bearing_force(b, Axis::X) + t[1] * sim.bearing_force(b, Axis::Y)) / norm);
        }
    }
    (loss, power, across)
}

#[test]
fn ev_reducer_stages_lose_what_their_contact_lines_slide_and_its_bearings_feel_it() {
    // Anchor 4: EvReducer at its nominal point (6000 rpm, 1530.5 N m) with mu = 0.05.
    let mu = 0.05;
    let dt = 1e-5;
    let (loss0, _, across0) = ev_reducer(0.0, dt, 5000);
    let (loss, power, across) = ev_reducer(mu, dt, 5000);
    // Each stage loses mu H_V of the power it passes (its contact lines' uniform load).
    let stage_input = [power[0], power[0] - loss[0]];
    for (i, (teeth, width)) in [([19.0, 51.0], 0.0312), ([23.0, 83.0], 0.05839)].into_iter().enumerate() {
        let h_v = Pair::new(teeth, 2.5e-3, 20.0, 32.1467, width).uniform_lines();
        let measured = (loss[i] - loss0[i]) / (mu * stage_input[i]);
        println!("stage {i}: H_V {measured:.5} against its contact lines' {h_v:.5}");
        assert!((measured / h_v - 1.0).abs() < 0.02, "stage {i}: H_V {measured:.5} against {h_v:.5}");
    }
    // The input pinion's only mesh pushes its bearing along the line of action alone; friction
    // adds a force across it, at the mesh frequency.
    let f_mesh = 6000.0 / 60.0 * 19.0;
    let f_second = f_mesh * 23.0 / 51.0;
    // The spectra (`-- --nocapture`): each bearing's force across its mesh's line of action at
    // the first two harmonics of both meshes.
    for (b, name) in ["input_bearing", "main_bearing", "differential_bearing"].iter().enumerate() {
        for f in [f_mesh, 2.0 * f_mesh, f_second, 2.0 * f_second] {
            println!("{name} at {f:.1} Hz: {:.3} N without friction, {:.3} N with mu = {mu}", line(&across0[b], dt, f), line(&across[b], dt, f));
        }
    }
    println!("stage losses {:?} W of {:?} W in; efficiency {:.5}", loss, stage_input, -power[1] / power[0]);
    let (without, with) = (line(&across0[0], dt, f_mesh), line(&across[0], dt, f_mesh));
    assert!(without < 1e-6 && with > 10.0, "input bearing across the line of action at {f_mesh} Hz: {without} N without friction, {with} N with");
}

#[test]
fn iso_tr_14179_2_takes_its_coefficient_from_the_load_and_the_speed() {
    // mu = 0.048 (F_bt / b / (v_Sigma,C rho_red,C))^0.2 eta^-0.05 Ra^0.25 X_L in N/mm, m/s, mm,
    // mPa s, um; GearPair at 6000 rpm with a 30 mPa s oil and 0.4 um flanks.
    let (eta, ra): (f64, f64) = (0.03, 0.4e-6);
    let text = preset_text("GearPair").unwrap().replace("damping_ratio = 0.05", &format!("damping_ratio = 0.05\noil_viscosity = {eta}\nroughness = {ra}"));
    let mut sim = simulation(&parse(&text, "iso").unwrap()).unwrap();
    sim.initialize(0.0).unwrap();
    let g = gear_pair_geometry(32.1467);
    let force = sim.mesh(0).force;
    let v_t = 6000.0 * PI / 30.0 * g.base_radius[0] / g.alpha.cos();
    let v_sum = 2.0 * v_t * g.alpha.sin();
    let rho = g.base_radius.map(|r| r * g.alpha.tan() / g.beta_b.cos());
    let rho_red = rho[0] * rho[1] / (rho[0] + rho[1]);
    let expected = 0.048 * (force * g.beta_b.cos() / (g.width * 1e3) / (v_sum * rho_red * 1e3)).powf(0.2) * (eta * 1e3).powf(-0.05) * (ra * 1e6).powf(0.25);
    let mu = sim.mesh_friction_coefficient(0);
    println!("ISO/TR 14179-2 on GearPair at 6000 rpm, 30 mPa s, Ra 0.4 um: mu = {mu:.5}");
    assert!((mu / expected - 1.0).abs() < 1e-9, "mu {mu} against {expected}");
    assert!((0.02..0.08).contains(&mu), "a gear oil's mean coefficient: {mu}");
    // At each point of the tables' schedule (every 0.5 ms from the start, here the end of each
    // step) the coefficient takes the mean load of the interval before.
    let interval = geartrain::simulation::TABLE_INTERVAL;
    for _ in 0..2 {
        sim.step(interval).unwrap();
        let mean = sim.mesh_statistics(0).force_mean();
        assert!((sim.mesh_friction_coefficient(0) / (expected * (mean / force).powf(0.2)) - 1.0).abs() < 1e-9);
    }
}

#[test]
fn a_flanks_mesh_slides_under_its_solved_loads() {
    // A spur flanks mesh without modifications: every point touches, the pairs share the force
    // by their stiffness c(x) = c_max (1 - a (2x - 1)^2), a = 0.75 (eps_alpha - 1) / eps_alpha,
    // x the fraction of the path; the loss factor is the mean of sum c |s| / sum c.
    let mu = 0.02;
    let geometry = gear_pair_geometry(0.0);
    let [e1, e2] = geometry.addendum_ratios();
    let eps_alpha = e1 + e2;
    let arch = 0.75 * (eps_alpha - 1.0) / eps_alpha;
    let phases = 20_000;
    let mut mean = 0.0;
    for i in 0..phases {
        let phi = (i as f64 + 0.5) / phases as f64;
        let (mut weights, mut lever) = (0.0, 0.0);
        let mut xi = phi;
        while xi <= eps_alpha {
            let c = 1.0 - arch * (2.0 * xi / eps_alpha - 1.0).powi(2);
            weights += c;
            lever += c * (xi - e2).abs() * geometry.base_pitch;
            xi += 1.0;
        }
        mean += lever / weights / phases as f64;
    }
    let u = 51.0 / 19.0;
    let expected = (1.0 + 1.0 / u) * mean / geometry.base_radius[0];
    let measured = measured_loss_factor(0.0, "flanks", mu);
    println!("spur flanks H_V: {measured:.5} at mu = {mu}, its loads' {expected:.5}");
    assert!((measured / expected - 1.0).abs() < 0.02, "H_V measured {measured:.5} against {expected:.5}");
}

#[test]
fn planetary_and_face_gear_trains_run_with_friction_and_lose_a_plausible_share() {
    // AutomaticD4 (planets in their carriers' frames) and FaceGearSplit (its cylindrical meshes;
    // a face-gear mesh takes none) with mu = 0.05: each mesh loses a few per cent of a per cent
    // to a per cent of the power, the train as a whole 1-5 %.
    for name in ["AutomaticD4", "FaceGearSplit"] {
        let train = with_friction(name, 0.05);
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        // Past the start, over the slow swing of the input shaft (0.3 s in AutomaticD4): the
        // mean powers.
        let (_, power) = means(&mut sim, 2e-4, 500, 1500);
        let efficiency = -power.iter().filter(|&&p| p < 0.0).sum::<f64>() / power.iter().filter(|&&p| p > 0.0).sum::<f64>();
        println!("{name}: efficiency {efficiency:.5} with mu = 0.05 on its cylindrical meshes");
        assert!((0.95..0.995).contains(&efficiency), "{name}: efficiency {efficiency}");
    }
}

/// A pair with tooth friction and bearing drag and friction, at `rpm`, with a load of `load` N m:
/// spur with a constant stiffness, helical with its contact lines' (waves without jumps: a
/// stiffness jump met at a crawl books the energy the phase's motion cannot pay as a negative
/// loss, `simulation::jumps`).
fn lossy_pair(helix: f64, waveform: &str, rpm: f64, load: f64) -> Simulation {
    let mut train = pair(helix, waveform, 0.05, rpm);
    for b in &mut train.bearings {
        b.drag_torque = 0.2;
        b.friction_coefficient = 0.002;
        b.mean_diameter = 0.05;
    }
    let mut sim = simulation(&train).unwrap();
    let output = sim.assembly().torque_ports[0].port.0;
    sim.set_port_input(output, -load);
    sim.initialize(0.0).unwrap();
    sim
}

/// Steps `steps` times h, `drive(sim, i)` before each step; asserts that no mesh's and no
/// bearing's loss is below zero (to the quadrature, below) against the throughput (the mean of
/// the ports' absolute powers over the run); returns the throughput and the mean magnitude of
/// the first mesh's friction force.
fn never_negative(sim: &mut Simulation, h: f64, steps: usize, mut drive: impl FnMut(&mut Simulation, usize)) -> (f64, f64) {
    let ports = sim.assembly().speed_ports.len() + sim.assembly().torque_ports.len();
    let (mut losses, mut throughput, mut friction) = (Vec::new(), 0.0, 0.0);
    for i in 0..steps {
        drive(sim, i);
        sim.step(h).unwrap();
        throughput += (0..ports).map(|p| sim.port_power(p).abs()).sum::<f64>() / steps as f64;
        friction += sim.mesh_friction_force(0).abs() / steps as f64;
        let bearings = sim.assembly().bearings.len();
        losses.extend((0..sim.assembly().meshes.len()).map(|m| sim.mesh_power_loss(m)).chain((0..bearings).map(|b| sim.bearing_power_loss(b))));
    }
    let lowest = losses.iter().cloned().fold(f64::INFINITY, f64::min);
    // Each evaluation's loss is never negative; a step's is its quadrature, whose Dormand-Prince
    // weights hold one negative (b_5 = -2187/6784): over a step where the loss changes fast it
    // reads below zero by up to 2e-5 of the throughput, dampers alone by 4e-8. Friction from the
    // reference speed's sense read -0.09 of it here.
    assert!(lowest >= -1e-4 * throughput, "a loss of {lowest} W against a throughput of {throughput} W");
    (throughput, friction)
}

#[test]
fn friction_opposes_the_actual_sliding_when_the_gears_reverse_start_and_idle() {
    // Friction takes its sign from each point's actual sliding, not from the reference speed's
    // sense: no loss is ever negative. A spur pair (its pairs) and a helical one (its contact
    // lines), and both on their flanks (their contact solved in the right-hand side), all with
    // bearing drag and friction.
    for (helix, waveform) in [(0.0, "fourier"), (20.0, "contact_lines"), (20.0, "flanks")] {
        // A slow pair whose load drops from 400 to 20 N m: the wheel swings backwards.
        let mut sim = lossy_pair(helix, waveform, 5.0, 400.0);
        let output = sim.assembly().torque_ports[0].port.0;
        let wheel = sim.assembly().torque_ports[0].node;
        let mut backwards = 0;
        never_negative(&mut sim, 1e-4, 1500, |sim, i| {
            if i == 100 {
                sim.set_port_input(output, -20.0);
            }
            backwards += usize::from(sim.state()[sim.assembly().dimension() + wheel] < -(5.0 * PI / 30.0) * 19.0 / 51.0);
        });
        assert!(backwards > 0, "helix {helix} {waveform}: the wheel never turned backwards: the run tests nothing");
        // From rest: the input speed ramps up from 0 at 2000 rad/s^2.
        let mut sim = lossy_pair(helix, waveform, 0.0, 100.0);
        let input = sim.assembly().speed_ports[0].port.0;
        never_negative(&mut sim, 1e-4, 300, |sim, i| {
            if i == 0 {
                sim.set_port_input_rate(input, 2000.0);
            }
        });
        // At rest, the load stepping between 200 and 0 N m every 2 ms: the gears swing within
        // their compliance, and friction acts against it (it did not at all before).
        let mut sim = lossy_pair(helix, waveform, 0.0, 100.0);
        let (_, friction) = never_negative(&mut sim, 1e-4, 300, |sim, i| sim.set_port_input(output, if (i / 20) % 2 == 0 { -200.0 } else { 0.0 }));
        assert!(friction > 1.0, "helix {helix} {waveform}: the idling gears swing without friction ({friction} N)");
        assert!(sim.train_heat() > 0.0, "helix {helix} {waveform}: idling dissipates nothing");
    }
}

#[test]
fn a_disc_coasting_on_its_bearing_drag_stops_when_its_momentum_is_spent() {
    // A steel disc on a bearing with drag torque T_d, driving an idler on a bearing without drag,
    // its port free (0 N m): it slows at T_d / J and stops at t = J omega_0 / T_d (J: the disc,
    // the idler and the port node, each at its ratio), to 1 %.
    let text = r#"
        name = "CoastingDisc"
        [[gear]]
        name = "disc"
        teeth = 40
        normal_module = 2.5e-3
        face_width = 0.02
        [[gear]]
        name = "idler"
        teeth = 40
        normal_module = 2.5e-3
        face_width = 0.02
        [[bearing]]
        name = "disc_bearing"
        gear = "disc"
        kx = 2.0e8
        ky = 2.0e8
        drag_torque = 0.5
        [[bearing]]
        name = "idler_bearing"
        gear = "idler"
        kx = 2.0e8
        ky = 2.0e8
        [[mesh]]
        name = "mesh"
        gears = ["disc", "idler"]
        [[port]]
        name = "shaft"
        gear = "disc"
        drive = "torque"
        torque = 0.0
        speed_rpm = 300.0
        inertia = 1.0e-3
        shaft_k = 1.0e4
    "#;
    let train = parse(text, "coasting disc").unwrap();
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let asm = sim.assembly();
    let inertia: f64 = (0..asm.dimension()).filter(|&i| asm.rigid[i] != 0.0).map(|i| asm.mass[i] * asm.rigid[i] * asm.rigid[i]).sum();
    let omega_0 = 300.0 * PI / 30.0;
    let stop = inertia * omega_0 / 0.5;
    let h = stop / 2000.0;
    let mut stopped = None;
    for i in 0..2400 {
        sim.step(h).unwrap();
        let speed = sim.port_speed(0);
        if stopped.is_none() && speed.abs() < 1e-3 * omega_0 {
            stopped = Some((i + 1) as f64 * h);
        }
        assert!(speed > -1e-3 * omega_0, "the disc turns backwards at {speed} rad/s");
    }
    let stopped = stopped.expect("the disc never stopped");
    assert!((stopped / stop - 1.0).abs() < 0.01, "stopped at {stopped} s, J omega_0 / T_d = {stop} s");
    // It comes to rest (within the threshold its drag creeps to zero: no chatter about it), and
    // the heat is the kinetic energy it had.
    assert!(sim.port_speed(0).abs() < 1e-6 * omega_0, "still turning at {} rad/s", sim.port_speed(0));
    let energy = 0.5 * inertia * omega_0 * omega_0;
    assert!((sim.train_heat() / energy - 1.0).abs() < 0.01, "heat {} J against J omega_0^2 / 2 = {energy} J", sim.train_heat());
}

#[test]
fn the_efficiency_never_exceeds_one_and_is_the_port_energies_ratio_over_whole_mesh_cycles() {
    // GearPair with tooth and bearing friction in steady running: at every communication point,
    // at steps from 1e-5 s to 1e-2 s, 1 - loss / input <= 1 (the ports' out over in swings
    // about it at short steps, with the energy the train stores within each); at a step of
    // whole mesh cycles the two agree within 1e-4. The port shafts damped, so that the load's
    // slow mode (112 Hz, 1 % damping: it rings for a second) has settled: running steady.
    let mut text = preset_text("GearPair").unwrap().replace("stiffness_cos = [1.15e7]", "stiffness_cos = [1.15e7]\nfriction_coefficient = 0.06");
    text = text.replace("shaft_damping_ratio = 0.01", "shaft_damping_ratio = 0.3");
    text = text.replace("damping_ratio = 0.02  #", "drag_torque = 0.05\nfriction_coefficient = 0.0015\nmean_diameter = 0.04\ndamping_ratio = 0.02  #");
    let train = parse(&text, "lossy pair").unwrap();
    let mesh_period = 60.0 / (6000.0 * f64::from(train.gears[0].teeth));
    let settled = |h: f64| {
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        for _ in 0..(0.1 / h).round() as usize {
            sim.step(h).unwrap();
        }
        sim
    };
    let ratio = |sim: &Simulation| {
        let powers: Vec<f64> = (0..2).map(|p| sim.port_power(p)).collect();
        -powers.iter().filter(|&&p| p < 0.0).sum::<f64>() / powers.iter().filter(|&&p| p > 0.0).sum::<f64>()
    };
    for h in [1e-5, 1e-4, 1e-3, 1e-2] {
        let mut sim = settled(h);
        let (mut highest, mut highest_ratio) = (0.0f64, 0.0f64);
        for _ in 0..((0.02 / h).round() as usize).max(2) {
            sim.step(h).unwrap();
            highest = highest.max(sim.train_efficiency());
            highest_ratio = highest_ratio.max(ratio(&sim));
        }
        println!("h = {h:e}: efficiency at most {highest:.6}, the ports' out over in at most {highest_ratio:.6}");
        assert!(highest <= 1.0 && highest > 0.9, "h = {h}: efficiency {highest}");
    }
    // A two-stage reducer with friction at the default 0.1 ms step: the ports' out over in,
    // the efficiency before, swung from 0.962 to 1.009 here.
    let two_stage =
        include_str!("../examples/minimal/two_stage.toml").replace("waveform = \"contact_lines\"", "waveform = \"contact_lines\"\nfriction_coefficient = 0.05");
    let mut sim = simulation(&parse(&two_stage, "two-stage reducer with friction").unwrap()).unwrap();
    sim.initialize(0.0).unwrap();
    let (mut lowest, mut highest) = (1.0f64, 0.0f64);
    for i in 0..1000 {
        sim.step(1e-4).unwrap();
        if i >= 200 {
            (lowest, highest) = (lowest.min(sim.train_efficiency()), highest.max(sim.train_efficiency()));
        }
    }
    println!("two-stage reducer at 0.1 ms: efficiency {lowest:.5} to {highest:.5}");
    assert!(highest <= 1.0 && lowest > 0.9, "two-stage reducer: efficiency {lowest} to {highest}");
    let h = 100.0 * mesh_period;
    let mut sim = settled(h);
    for _ in 0..3 {
        sim.step(h).unwrap();
        println!("over 100 mesh cycles: efficiency {:.6}, the ports' out over in {:.6}", sim.train_efficiency(), ratio(&sim));
        assert!(
            (sim.train_efficiency() - ratio(&sim)).abs() < 1e-4,
            "over 100 mesh cycles: efficiency {} against the ports' {}",
            sim.train_efficiency(),
            ratio(&sim)
        );
    }
}
