//! The loaded contact of the flanks (`waveform = "flanks"`) against the analytical results of
//! ISO 6336-1 and the classic trends of tooth-contact analysis.

mod common;

use geartrain::model::{GearId, MeshId, Model};
use geartrain::physics::assembly::Assembly;
use geartrain::physics::flank_contact::{FlankContact, MeshSettings};
use geartrain::physics::stiffness::mean_mesh_stiffness;
use geartrain::simulation::Simulation;

/// A spur or helical pair z 25/41, m_n 3 mm, b 30 mm (a helical one with the face width that
/// makes eps_beta `overlap`), flanks waveform.
fn pair(helix_angle_deg: f64, overlap: f64, extra_gear_keys: &str, extra_mesh_keys: &str) -> String {
    let (hand, width) = if helix_angle_deg == 0.0 {
        (String::new(), 0.030)
    } else {
        ("hand = \"right\"".to_string(), overlap * std::f64::consts::PI * 3e-3 / helix_angle_deg.to_radians().sin())
    };
    let other_hand = hand.replace("right", "left");
    format!(
        r#"
name = "FlankPair"
[[gear]]
name = "pinion"
teeth = 25
normal_module = 3.0e-3
helix_angle_deg = {helix_angle_deg}
{hand}
face_width = {width}
{extra_gear_keys}
[[gear]]
name = "wheel"
teeth = 41
normal_module = 3.0e-3
helix_angle_deg = {helix_angle_deg}
{other_hand}
face_width = {width}
{extra_gear_keys}
[[mesh]]
name = "mesh"
gears = ["pinion", "wheel"]
waveform = "flanks"
{extra_mesh_keys}
[[port]]
name = "input"
gear = "pinion"
drive = "speed"
speed_rpm = 100.0
shaft_k = 1.0e5
[[port]]
name = "output"
gear = "wheel"
drive = "torque"
torque = -400.0
inertia = 0.1
shaft_k = 1.0e5
"#
    )
}

fn model(text: &str) -> Model {
    Model::from_toml(text, "test").unwrap()
}

fn contact_of(model: &Model) -> FlankContact {
    let asm = Assembly::new(model).unwrap();
    let mesh = &model.meshes[MeshId(0)];
    let geometry = &asm.meshes[0].geometry;
    let geartrain::model::Waveform::Flanks { slices, misalignment } = mesh.waveform else { panic!("a flanks mesh") };
    let [a, b] = mesh.gears.map(|g| &model.gears[g]);
    // The pinions of these pairs are right-handed and turn counter-clockwise.
    FlankContact::new(a, b, geometry, mean_mesh_stiffness(a, b, geometry), MeshSettings { slices, misalignment, lean: 1.0 }).unwrap()
}

fn eps_alpha(model: &Model) -> f64 {
    Assembly::new(model).unwrap().meshes[0].geometry.transverse_contact_ratio
}

/// Peak-to-peak of the loaded TE over one mesh cycle at a normal force.
fn te_peak_to_peak(contact: &FlankContact, force: f64) -> f64 {
    let te: Vec<f64> = (0..400).map(|i| contact.at(i as f64 / 400.0, force).approach).collect();
    te.iter().cloned().fold(f64::MIN, f64::max) - te.iter().cloned().fold(f64::MAX, f64::min)
}

#[test]
fn an_unmodified_spur_pair_steps_by_the_slice_stiffnesses_and_keeps_the_iso_mean() {
    let model = model(&pair(0.0, 0.0, "", ""));
    let contact = contact_of(&model);
    let eps = eps_alpha(&model);
    let force = 5000.0;
    let b = contact.width();
    // Double contact for phi in [0, eps - 1]: pairs at xi = phi and phi + 1; single beyond.
    let phi = eps - 1.0;
    let (before, after) = (contact.at(phi - 1e-9, force), contact.at(phi + 1e-9, force));
    let x = phi / eps;
    let (single, double) = (contact.pair_stiffness(x), contact.pair_stiffness(x) + contact.pair_stiffness(1.0));
    let expected = force / b * (1.0 / single - 1.0 / double);
    let step = after.approach - before.approach;
    assert!((step / expected - 1.0).abs() < 1e-6, "TE step {step:e} m, F/b (1/c_single - 1/c_double) = {expected:e} m");
    assert!((before.pairs_in_contact - 2.0).abs() < 1e-12 && (after.pairs_in_contact - 1.0).abs() < 1e-12);
    // The mean stiffness over the cycle against ISO 6336-1 c_gamma_alpha b (k_mean omitted).
    let [a, w] = [GearId(0), GearId(1)].map(|g| &model.gears[g]);
    let iso = mean_mesh_stiffness(a, w, &Assembly::new(&model).unwrap().meshes[0].geometry);
    let n = 4000;
    let mean = (0..n).map(|i| contact.at((i as f64 + 0.5) / n as f64, force).stiffness).sum::<f64>() / n as f64;
    assert!((mean / iso - 1.0).abs() < 0.02, "mean stiffness {mean:e} N/m, ISO {iso:e} N/m");
    // And as the simulation sees it: the tables' mean at the load of a running mesh.
    let sim = Simulation::new(&model).unwrap();
    let tabulated = sim.assembly().meshes[0].excitation.mean_stiffness(sim.mesh_waveforms(0));
    assert!((tabulated / iso - 1.0).abs() < 0.02, "tabulated mean stiffness {tabulated:e} N/m, ISO {iso:e} N/m");
}

/// K_Hbeta against [ISO 6336-1] clause 7 (a linear gap across the face width: the load wholly on
/// the face, or on the part that touches) with c_gamma_beta the model's own stiffness per unit
/// face width at the phase (a spur pair in single contact: the same at every slice).
#[test]
fn the_face_load_factor_follows_iso_6336_under_misalignment() {
    for slices in [30, 100] {
        for misalignment_um in [5.0, 10.0, 20.0, 40.0, 80.0] {
            let model = model(&pair(0.0, 0.0, "", &format!("misalignment = {}\nslices = {slices}", misalignment_um * 1e-6)));
            let contact = contact_of(&model);
            let eps = eps_alpha(&model);
            let phi = 0.5 * (eps - 1.0 + 1.0);
            let force = 10000.0;
            let c = contact.at(phi, 1e9).stiffness / contact.width();
            let w = force / contact.width();
            let f_beta_x = misalignment_um * 1e-6;
            let ratio = f_beta_x * c / w;
            let iso = if ratio <= 2.0 { 1.0 + ratio / 2.0 } else { (2.0 * ratio).sqrt() };
            let model_factor = contact.at(phi, force).face_load_factor;
            // Slices of the face width resolve the load's peak at the end to about half a slice.
            let tolerance = if slices == 30 { 0.03 } else { 0.01 };
            assert!(
                (model_factor / iso - 1.0).abs() < tolerance,
                "{slices} slices, F_betax {misalignment_um} um: K_Hbeta {model_factor:.4}, ISO 6336-1 {iso:.4}"
            );
        }
    }
}

/// [Harris 1958]'s map: a long linear tip relief on both gears whose amount equals the mesh
/// deflection at a design load makes the loaded TE flattest at that load, several times flatter
/// than the unmodified pair's.
#[test]
fn a_long_tip_relief_makes_the_loaded_te_flattest_at_its_design_load() {
    let unmodified = model(&pair(0.0, 0.0, "", ""));
    let plain = contact_of(&unmodified);
    let eps = eps_alpha(&unmodified);
    let asm = Assembly::new(&unmodified).unwrap();
    let g = &asm.meshes[0].geometry;
    let path = eps * 2.0 * std::f64::consts::PI * g.base_radius[0] / 25.0;
    // Long relief: from the tip to the point of single contact, (eps - 1) base pitches.
    let length = (eps - 1.0) / eps * path;
    // The amount: the mesh deflection at the design load where single contact begins ([Harris 1958]).
    let design_force = 8000.0;
    let amount = plain.at(eps - 1.0 + 1e-9, design_force).approach;
    let relieved = model(&pair(0.0, 0.0, &format!("tip_relief = {amount}\ntip_relief_length = {length}"), ""));
    let contact = contact_of(&relieved);
    let forces: Vec<f64> = (1..=24).map(|i| design_force * i as f64 / 12.0).collect();
    let te: Vec<f64> = forces.iter().map(|&f| te_peak_to_peak(&contact, f)).collect();
    let best = (0..forces.len()).min_by(|&i, &j| te[i].total_cmp(&te[j])).unwrap();
    assert!((forces[best] - design_force).abs() <= design_force / 12.0 + 1e-9, "flattest at {} N, designed for {design_force} N: {te:?}", forces[best]);
    let plain_te = te_peak_to_peak(&plain, design_force);
    assert!(te[best] < plain_te / 3.0, "at the design load TE p-p {:e} m against {plain_te:e} m unmodified", te[best]);
}

#[test]
fn a_helical_pair_with_a_whole_overlap_ratio_has_no_ripple_and_the_contact_line_stiffness() {
    for overlap in [1.0, 2.0] {
        let model = model(&pair(20.0, overlap, "", ""));
        let contact = contact_of(&model);
        let force = 20000.0;
        let states: Vec<_> = (0..256).map(|i| contact.at(i as f64 / 256.0, force)).collect();
        let (lo, hi) = states.iter().fold((f64::MAX, f64::MIN), |(lo, hi), s| (lo.min(s.approach), hi.max(s.approach)));
        assert!((hi - lo) < 1e-9 * hi, "eps_beta {overlap}: loaded TE p-p {:e} of {hi:e} m", hi - lo);
        // Aligned and unmodified: every slice carries its share, K_Hbeta = 1.
        assert!(states.iter().all(|s| (s.face_load_factor - 1.0).abs() < 1e-9), "eps_beta {overlap}: K_Hbeta off 1");
        // The contact-line waveform at the same mean: a constant stiffness for a whole eps_beta.
        let mut lines = model.clone();
        lines.meshes[MeshId(0)].waveform = geartrain::model::Waveform::ContactLines;
        let mean = states[0].stiffness;
        lines.meshes[MeshId(0)].k_mean = Some(mean);
        let sim = Simulation::new(&lines).unwrap();
        let e = &sim.assembly().meshes[0].excitation;
        for (i, s) in states.iter().enumerate() {
            let k_lines = e.at(sim.mesh_waveforms(0), i as f64 / 256.0).0;
            assert!((s.stiffness / k_lines - 1.0).abs() < 1e-9, "eps_beta {overlap}, phase {i}/256: {:e} against {k_lines:e} N/m", s.stiffness);
        }
    }
}

#[test]
/// Under 20 um of misalignment the contact is partial below about 10 kN: a crowning up to a fifth
/// of the misalignment moves the load toward the middle of the face, and narrows the light-load
/// contact, whose stiffness then varies more between single and double contact.
fn lead_crowning_eases_the_face_load_under_misalignment_and_raises_the_light_load_te() {
    let misalignment = 20e-6;
    let mut factors = Vec::new();
    let mut light_te = Vec::new();
    for crowning_um in [0.0, 1.0, 2.0, 3.0, 4.0] {
        let model = model(&pair(0.0, 0.0, &format!("lead_crowning = {}", crowning_um * 1e-6), &format!("misalignment = {misalignment}")));
        let contact = contact_of(&model);
        let eps = eps_alpha(&model);
        factors.push(contact.at(0.5 * eps, 10000.0).face_load_factor);
        light_te.push(te_peak_to_peak(&contact, 5000.0));
    }
    assert!(factors.windows(2).all(|w| w[1] < w[0]), "K_Hbeta with C_beta 0, 1, .. 4 um: {factors:?}");
    assert!(light_te.windows(2).all(|w| w[1] > w[0]), "TE p-p at 5000 N (partial contact) with C_beta 0, 1, .. 4 um: {light_te:?}");
}

#[test]
fn modifications_beyond_the_teeth_are_refused_with_the_unit() {
    for (keys, expected) in [
        ("tip_relief = 20.0\ntip_relief_length = 2e-3", "(2e-5 m?)"),
        ("tip_relief = 0.02\ntip_relief_length = 2e-3", "(2e-5 m?)"),
        ("tip_relief = 20e-6", "needs tip_relief_length > 0"),
        ("tip_relief = 20e-6\ntip_relief_length = 4.0", "(4e-3 m?)"),
        ("end_relief = 5e-6\nend_relief_length = 0.02", "exceeds half the face width"),
    ] {
        let error = Simulation::new(&model(&pair(0.0, 0.0, keys, ""))).unwrap_err().to_string();
        assert!(error.contains(expected) && error.contains("gear 'pinion'"), "{keys}: {error}");
    }
    let error = Model::from_toml(&pair(0.0, 0.0, "", "misalignment = 1e-5").replace("waveform = \"flanks\"", ""), "test").unwrap_err().to_string();
    assert!(error.contains("apply to waveform = \"flanks\" only"), "{error}");
}

/// A running flanks mesh at low speed is quasi-static: its DTE follows the loaded TE that the
/// contact gives at the force it carries, and its face load factor the contact's, away from the
/// jumps between single and double contact (which the tables' 64 phases smear over a cell).
#[test]
fn a_slow_flanks_mesh_runs_on_its_loaded_contact() {
    let model = model(&pair(0.0, 0.0, "lead_crowning = 3e-6", "misalignment = 10e-6"));
    let contact = contact_of(&model);
    let eps = eps_alpha(&model);
    let mut sim = Simulation::new(&model).unwrap();
    sim.initialize(0.0).unwrap();
    let mesh_period = 60.0 / (100.0 * 25.0);
    sim.step(20.0 * mesh_period).unwrap();
    let (mut checked, mut worst_te, mut worst_factor) = (0, 0.0_f64, 0.0_f64);
    for _ in 0..200 {
        sim.step(mesh_period / 37.0).unwrap();
        let state = sim.mesh(0);
        let phase = state.phase - state.phase.floor();
        let near_jump = [0.0, eps - 1.0, 1.0].iter().any(|&j| (phase - j).abs() < 2.0 / 64.0);
        if near_jump {
            continue;
        }
        let expected = contact.at(phase, state.force);
        worst_te = worst_te.max((state.dte / expected.approach - 1.0).abs());
        let (factor, pairs) = sim.flank_indicators(0).unwrap();
        worst_factor = worst_factor.max((factor / expected.face_load_factor - 1.0).abs());
        assert!((pairs - expected.pairs_in_contact).abs() < 0.15, "phase {phase}: {pairs} pairs, the contact {}", expected.pairs_in_contact);
        checked += 1;
    }
    assert!(checked > 100);
    assert!(worst_te < 0.01, "DTE off the loaded TE by {:.3} %", 100.0 * worst_te);
    assert!(worst_factor < 0.02, "K_Hbeta off the contact's by {:.3} %", 100.0 * worst_factor);
}

/// The amplitude of x (sampled at t) at frequency f, from one DFT term.
fn amplitude(x: &[f64], t: &[f64], f: f64) -> f64 {
    let (mut re, mut im) = (0.0, 0.0);
    for (xi, ti) in x.iter().zip(t) {
        let (s, c) = (2.0 * std::f64::consts::PI * f * ti).sin_cos();
        re += xi * c;
        im += xi * s;
    }
    2.0 * (re * re + im * im).sqrt() / x.len() as f64
}

/// Run-out e of the pinion at constant speed: the contact moves by e sin(theta_p) along the line
/// of action, a phase modulation of the mesh's TE by 2 pi e / p_bt radians per mesh order, whose
/// first sidebands f_mesh +- f_pinion have J1(beta) / J0(beta) = beta / 2 (1 - beta^2 / 8 ...) of
/// the carrier: pi e / p_bt for small beta. The wheel is true: nothing at f_mesh +- f_wheel.
#[test]
fn pinion_run_out_gives_the_mesh_order_sidebands_of_its_eccentricity() {
    let runout = 20e-6;
    let text = pair(20.0, 1.3, "", "").replacen("face_width", &format!("runout = {runout}\nface_width"), 1);
    let model = model(&text);
    let asm = Assembly::new(&model).unwrap();
    let g = &asm.meshes[0].geometry;
    let p_bt = 2.0 * std::f64::consts::PI * g.base_radius[0] / 25.0;
    let beta = 2.0 * std::f64::consts::PI * runout / p_bt;
    let mut sim = Simulation::new(&model).unwrap();
    sim.initialize(0.0).unwrap();
    // The hunting period: 41 pinion turns, 25 wheel turns, 1025 mesh cycles.
    let f_pinion = 100.0 / 60.0;
    let (f_mesh, f_wheel) = (25.0 * f_pinion, 25.0 * f_pinion / 41.0);
    let period = 41.0 / f_pinion;
    // 64 samples per mesh cycle: the loaded TE has harmonics far above the mesh frequency, whose
    // sidebands (n times as strong) would alias onto f_mesh +- f_pinion at fewer.
    let samples = 1025 * 64;
    sim.step(2.0 / f_pinion).unwrap();
    let (mut t, mut dte) = (Vec::new(), Vec::new());
    for i in 0..samples {
        sim.step(period / samples as f64).unwrap();
        t.push(i as f64 * period / samples as f64);
        dte.push(sim.mesh(0).dte);
    }
    let carrier = amplitude(&dte, &t, f_mesh);
    let sidebands = [amplitude(&dte, &t, f_mesh - f_pinion), amplitude(&dte, &t, f_mesh + f_pinion)];
    let wheel_sidebands = [amplitude(&dte, &t, f_mesh - f_wheel), amplitude(&dte, &t, f_mesh + f_wheel)];
    let expected = (beta / 2.0) * (1.0 - beta * beta / 8.0) / (1.0 - beta * beta / 4.0);
    for s in sidebands {
        assert!((s / carrier / expected - 1.0).abs() < 0.05, "sideband {s:e} over carrier {carrier:e}: {:.5}, expected {expected:.5}", s / carrier);
    }
    for s in wheel_sidebands {
        assert!(s < 1e-3 * carrier, "f_mesh +- f_wheel: {s:e} of carrier {carrier:e}");
    }
}

/// Pitch deviations: in single contact the TE gains the place of the pair's teeth, F_i of the
/// pinion's tooth plus F_j of the wheel's; in double contact the two pairs' places weighed by
/// their shares of the stiffness, c(x) / (c(x) + c(x + 1 / eps_alpha)).
#[test]
fn pitch_deviations_follow_the_teeth_in_contact() {
    let pinion_errors: Vec<f64> = (0..25).map(|i| if i == 3 { 6e-6 } else { 0.0 }).collect();
    let text = pair(0.0, 0.0, "", "").replacen("face_width", &format!("pitch_errors = {pinion_errors:?}\nface_width"), 1);
    let text = text.replacen("face_width = 0.03\n\n[[mesh]]", "cumulative_pitch = 4e-6\ncumulative_pitch_phase_deg = 30.0\nface_width = 0.03\n\n[[mesh]]", 1);
    let with_errors = model(&text);
    let without = model(&pair(0.0, 0.0, "", ""));
    let contact = contact_of(&without);
    let eps = eps_alpha(&without);
    // The places: the pinion's single deviation at tooth 3 less the mean, summed; the wheel's sine.
    let mean = 6e-6 / 25.0;
    let pinion_place = |i: i64| {
        let i = i.rem_euclid(25);
        (0..=i).map(|j| if j == 3 { 6e-6 - mean } else { -mean }).sum::<f64>()
    };
    let wheel_place = |j: i64| 4e-6 * (2.0 * std::f64::consts::PI * j.rem_euclid(41) as f64 / 41.0 + 30f64.to_radians()).sin();
    let place = |n: i64| pinion_place(n) + wheel_place(n);
    let [sim, plain] = [&with_errors, &without].map(|m| {
        let mut s = Simulation::new(m).unwrap();
        s.initialize(0.0).unwrap();
        s
    });
    let (e_with, e_plain) = (&sim.assembly().meshes[0].excitation, &plain.assembly().meshes[0].excitation);
    for cycle in [0_i64, 2, 3, 4, 17, 30, 77] {
        for x in [0.0, 0.05, 0.2, 0.35, 0.5, 0.7, 0.9, 0.98, 0.995] {
            let phi = cycle as f64 + x;
            let te = e_with.at(sim.mesh_waveforms(0), phi).1 - e_plain.at(plain.mesh_waveforms(0), phi).1;
            // Pair k at xi = x + k entered k cycles ago: k = 0 (the teeth of this cycle) always,
            // k = 1 (the previous teeth) while x + 1 <= eps_alpha.
            let (c0, c1) = (contact.pair_stiffness(x / eps), contact.pair_stiffness((x + 1.0) / eps));
            let expected = if x <= eps - 1.0 {
                (c0 * place(cycle) + c1 * place(cycle - 1)) / (c0 + c1)
            } else if x < 63.0 / 64.0 {
                place(cycle)
            } else {
                // The last cell of the 64 phases runs on to the next cycle's first point, where
                // the next teeth enter: this pair's share falls to c(1 / eps) / (c(0) + c(1 / eps)).
                let t = 64.0 * x - 63.0;
                let (entering, leaving) = (contact.pair_stiffness(0.0), contact.pair_stiffness(1.0 / eps));
                let share = leaving / (entering + leaving);
                (1.0 + t * (share - 1.0)) * place(cycle) + t * (1.0 - share) * place(cycle + 1)
            };
            // The shares are tabulated on 64 phases: exact in single contact, to a cell in double.
            let tolerance = if x <= eps - 1.0 { 2e-2 * 6e-6 } else { 1e-12 };
            assert!((te - expected).abs() < tolerance, "cycle {cycle}, x {x}: pitch TE {te:e} m, expected {expected:e} m");
        }
    }
}

/// [Nilsson 2013] sec. 4.1: without its micro-geometry the second contact's TE p-p is larger
/// across the motor's torque curve. EvReducer's second contact with the flanks waveform, bare and
/// with a 5 um tip relief over 3 mm of the path on both gears, at motor torques along the curve
/// of its Fig. 3.9 (165.5 N m at low speed, 158 N m at 6000 rpm, 102.5 N m at 9000 rpm, less
/// beyond), times the first ratio 51/19.
#[test]
fn evreducer_second_contact_has_the_larger_te_without_modifications() {
    // TE p-p, um.
    let peak_to_peak = |tip_relief: f64| -> Vec<f64> {
        let mut t = geartrain::train::preset("EvReducer").unwrap();
        let m = t.meshes.iter_mut().find(|m| m.name == "second_contact").unwrap();
        m.waveform = geartrain::train::Waveform::Flanks;
        m.k_mean = None;
        m.stiffness_cos.clear();
        m.ste_cos.clear();
        for g in t.gears.iter_mut().filter(|g| g.name == "pinion2" || g.name == "ring") {
            g.tip_relief = tip_relief;
            g.tip_relief_length = if tip_relief > 0.0 { 3e-3 } else { 0.0 };
        }
        let model = common::model(&t).unwrap();
        let asm = Assembly::new(&model).unwrap();
        let index = model.meshes.values().position(|m| m.name == "second_contact").unwrap();
        let mesh = &model.meshes[MeshId(index)];
        let g = &asm.meshes[index].geometry;
        let [a, b] = mesh.gears.map(|x| &model.gears[x]);
        let contact = FlankContact::new(a, b, g, mean_mesh_stiffness(a, b, g), MeshSettings { slices: 30, misalignment: 0.0, lean: 1.0 }).unwrap();
        [165.5, 158.0, 130.0, 102.5, 80.0, 60.0]
            .iter()
            .map(|motor_torque| 1e6 * te_peak_to_peak(&contact, motor_torque * 51.0 / 19.0 / (g.base_radius[0] * g.base_helix_angle.cos())))
            .collect()
    };
    let (bare, modified) = (peak_to_peak(0.0), peak_to_peak(5e-6));
    for (b, m) in bare.iter().zip(&modified) {
        assert!(b > m, "TE p-p bare {bare:.3?} um, modified {modified:.3?} um");
    }
}

/// The mirror image of a helical pair in its face width is the pair of the other hands with the
/// misalignment and helix slopes reversed: both give one loaded TE. With a tip relief on the
/// pinion alone (the path's two ends no longer alike), the same hands with the misalignment
/// reversed give another TE p-p: the misalignment's loaded end then meets the relieved or the
/// plain end of the lines first.
#[test]
fn the_hand_of_the_helix_sets_which_end_leads() {
    let at = |text: String| {
        let model = model(&text);
        let sim = Simulation::new(&model).unwrap();
        let e = &sim.assembly().meshes[0].excitation;
        let w = e.waveforms_at(500.0, 0.0, None);
        (0..256).map(|i| e.at(&w, (i as f64 + 0.3) / 256.0).1).collect::<Vec<f64>>()
    };
    let relief = |slope: f64| format!("helix_slope = {slope}");
    let with_pinion_relief = |t: String| t.replacen("face_width", "tip_relief = 15e-6\ntip_relief_length = 3e-3\nface_width", 1);
    let swapped =
        |t: String| t.replace("hand = \"right\"", "hand = \"x\"").replace("hand = \"left\"", "hand = \"right\"").replace("hand = \"x\"", "hand = \"left\"");
    let right = at(with_pinion_relief(pair(20.0, 1.3, &relief(3e-6), "misalignment = 30e-6")));
    let left_mirrored = at(with_pinion_relief(swapped(pair(20.0, 1.3, &relief(-3e-6), "misalignment = -30e-6"))));
    let right_reversed = at(with_pinion_relief(pair(20.0, 1.3, &relief(-3e-6), "misalignment = -30e-6")));
    let largest = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let p_p = |a: &[f64]| a.iter().cloned().fold(f64::MIN, f64::max) - a.iter().cloned().fold(f64::MAX, f64::min);
    assert!(largest(&right, &left_mirrored) < 1e-6 * p_p(&right), "mirror: {:e} of p-p {:e}", largest(&right, &left_mirrored), p_p(&right));
    let (a, b) = (p_p(&right), p_p(&right_reversed));
    assert!((a / b - 1.0).abs() > 0.02, "reversed misalignment, same hands: TE p-p {a:e} against {b:e}");
}

/// The mean stiffness of a helical flanks mesh over the cycle is ISO 6336-1's c_gamma_alpha b /
/// cos^2(beta_b) in the normal plane, as the other waveforms' mean.
#[test]
fn a_helical_flanks_mesh_keeps_the_iso_mean_stiffness() {
    for (helix, overlap) in [(15.0, 0.7), (20.0, 1.3), (30.0, 2.6)] {
        let model = model(&pair(helix, overlap, "", ""));
        let contact = contact_of(&model);
        let [a, w] = [GearId(0), GearId(1)].map(|g| &model.gears[g]);
        let iso = mean_mesh_stiffness(a, w, &Assembly::new(&model).unwrap().meshes[0].geometry);
        let n = 2000;
        let mean = (0..n).map(|i| contact.at((i as f64 + 0.5) / n as f64, 1e7).stiffness).sum::<f64>() / n as f64;
        assert!((mean / iso - 1.0).abs() < 1e-3, "beta {helix}: mean stiffness {mean:e} N/m, ISO {iso:e} N/m");
    }
}

/// The pitch deviations' TE is the pairs' stiffness shares times their deviations, which is the
/// contact re-solved with the deviation added to the pair's gaps while the touching points stay:
/// exact in full contact, and off by a few per cent of the deviation where it moves the edge of
/// a partial contact (measured: 2.8 % at 20 um misalignment and 2 kN, 6.0 % for 8 um of crowning
/// at 1 kN).
#[test]
fn the_pitch_share_weighting_matches_a_re_solved_contact() {
    for (gear_keys, mesh_keys, force, tolerance) in
        [("", "", 5000.0, 1e-12), ("lead_crowning = 4e-6", "misalignment = 20e-6", 2000.0, 0.1), ("lead_crowning = 8e-6", "", 1000.0, 0.1)]
    {
        let contact = contact_of(&model(&pair(0.0, 0.0, gear_keys, mesh_keys)));
        let eps = 3e-6;
        let (mut points, mut buffer) = (Vec::new(), Vec::new());
        for i in 0..200 {
            let phi = (i as f64 + 0.5) / 200.0;
            contact.points(phi, &mut points);
            let mut sorted = points.clone();
            sorted.sort_by(|p, q| p.gap.total_cmp(&q.gap));
            let base = contact.solve(&sorted, force, &mut buffer);
            let share = sorted[..base.touching].iter().filter(|p| p.pair == 0).map(|p| p.stiffness).sum::<f64>() / base.stiffness;
            for p in &mut sorted {
                if p.pair == 0 {
                    p.gap += eps;
                }
            }
            sorted.sort_by(|p, q| p.gap.total_cmp(&q.gap));
            let exact = contact.solve(&sorted, force, &mut buffer).approach - base.approach;
            assert!(
                (exact - share * eps).abs() <= tolerance * eps,
                "{gear_keys} {mesh_keys} at {force} N, phase {phi}: re-solved {exact:e}, share {:e}",
                share * eps
            );
        }
    }
}

/// A small generator of uniform numbers in [0, 1) (xorshift64*), so that the points differ from
/// any grid of the code's.
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Spur pair z 25/41 with [Harris 1958]'s long tip relief designed for `design_force` on both gears
/// (as `a_long_tip_relief_makes_the_loaded_te_flattest_at_its_design_load`).
fn harris_relief(design_force: f64) -> String {
    let unmodified = model(&pair(0.0, 0.0, "", ""));
    let eps = eps_alpha(&unmodified);
    let g = &Assembly::new(&unmodified).unwrap().meshes[0].geometry;
    let length = (eps - 1.0) * 2.0 * std::f64::consts::PI * g.base_radius[0] / 25.0;
    let amount = contact_of(&unmodified).at(eps - 1.0 + 1e-9, design_force).approach;
    format!("tip_relief = {amount}\ntip_relief_length = {length}")
}

/// Four trains of one's own run slowly under an output torque that walks at random within a band
/// from one communication step to the next (each step a random part of a mesh period). At each of 250 points the running mesh's DTE,
/// stiffness, K_Hbeta and loaded contact ratio equal the contact solved at its phase and force
/// by `FlankContact::at` (the force sorted onto the points: another solution than the running
/// mesh's, which takes the approach), the force the spring's (the mesh force less its damper's
/// c delta'): TE within 1 % of its p-p over the cycle at that force, the others within 1 %. The trains: spur with a tip relief across its Harris minimum, helical
/// under misalignment at light load, helical with lead and profile crowning, and the spur pair
/// driven backwards (its back flanks, solved alike).
#[test]
fn the_running_mesh_is_its_contact_at_random_phases_and_forces() {
    let design = 8000.0;
    let trains = [
        ("spur, Harris relief", pair(0.0, 0.0, &harris_relief(design), ""), 0.3..1.6),
        ("helical, misaligned, light", pair(15.0, 1.3, "", "misalignment = 15e-6"), 0.05..0.35),
        ("helical, crowned", pair(15.0, 1.3, "lead_crowning = 6e-6\nprofile_crowning = 3e-6", ""), 0.2..1.5),
        ("spur, driven backwards", pair(0.0, 0.0, &harris_relief(design), ""), -1.5..-0.3),
    ];
    let mut random = Uniform(0x9e37_79b9_7f4a_7c15);
    for (name, text, loads) in trains {
        let model = model(&text);
        let contact = contact_of(&model);
        let back = contact.back_flanks();
        let mut sim = Simulation::new(&model).unwrap();
        // The wheel's torque for a normal force: r_b,wheel cos(beta_b) per N.
        let torque_per_force = {
            let g = &sim.assembly().meshes[0].geometry;
            g.base_radius[1] * g.base_helix_angle.cos()
        };
        sim.set_port_input(1, -design * loads.start * torque_per_force);
        sim.initialize(0.0).unwrap();
        let mesh_period = 60.0 / (100.0 * 25.0);
        sim.step(5.0 * mesh_period).unwrap();
        let damping = sim.assembly().meshes[0].damping;
        let (mut worst_te, mut worst_k, mut worst_factor, mut worst_pairs) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
        let mut reversed = 0;
        let mut load = loads.start;
        for _ in 0..250 {
            load = (load + 0.1 * (random.next() - 0.5) * (loads.end - loads.start).abs()).clamp(loads.start.min(loads.end), loads.start.max(loads.end));
            sim.set_port_input(1, -design * load * torque_per_force);
            sim.step(mesh_period * (0.05 + 0.9 * random.next())).unwrap();
            let state = sim.mesh(0);
            let spring = state.force - damping * state.deformation_rate;
            assert!(spring != 0.0, "{name}: the teeth parted at a load of {load} times the design load");
            let phase = state.phase - state.phase.floor();
            let (flanks, force, te) = if spring > 0.0 { (&contact, spring, state.dte) } else { (&back, -spring, -state.dte) };
            reversed += usize::from(spring < 0.0);
            let exact = flanks.at(phase, force);
            let te_range = te_peak_to_peak(flanks, force);
            worst_te = worst_te.max((te - exact.approach).abs() / te_range);
            worst_k = worst_k.max((state.stiffness / exact.stiffness - 1.0).abs());
            let (factor, pairs) = sim.flank_indicators(0).unwrap();
            worst_factor = worst_factor.max((factor / exact.face_load_factor - 1.0).abs());
            worst_pairs = worst_pairs.max((pairs / exact.pairs_in_contact - 1.0).abs());
        }
        assert!(worst_te < 0.01, "{name}: DTE off the loaded TE by {:.3} % of its p-p", 100.0 * worst_te);
        assert!(worst_k < 0.01, "{name}: stiffness off by {:.3} %", 100.0 * worst_k);
        assert!(worst_factor < 0.01, "{name}: K_Hbeta off by {:.3} %", 100.0 * worst_factor);
        assert!(worst_pairs < 0.01, "{name}: contact ratio off by {:.3} %", 100.0 * worst_pairs);
        assert!(if loads.start < 0.0 { reversed > 200 } else { reversed < 50 }, "{name}: {reversed} of 250 points on the back flanks");
        // Both flanks of a tooth carry the same modifications: the back flanks' loaded TE over a
        // cycle is the driving flanks' run the other way (the same least, largest and mean).
        let summary = |c: &FlankContact| -> [f64; 3] {
            let te: Vec<f64> = (0..4096).map(|i| c.at(i as f64 / 4096.0, design).approach).collect();
            [te.iter().copied().fold(f64::MAX, f64::min), te.iter().copied().fold(f64::MIN, f64::max), te.iter().sum::<f64>() / te.len() as f64]
        };
        let (driving_te, back_te) = (summary(&contact), summary(&back));
        let range = driving_te[1] - driving_te[0];
        assert!(
            driving_te.iter().zip(&back_te).all(|(a, b)| (a - b).abs() < 0.01 * range),
            "{name}: least, largest and mean TE {driving_te:?} driving, {back_te:?} back"
        );
        eprintln!("{name}: worst TE {worst_te:.2e} of p-p, stiffness {worst_k:.1e}, K_Hbeta {worst_factor:.1e}, contact ratio {worst_pairs:.1e}, {reversed} on the back flanks");
    }
}

/// [Harris 1958]'s map as a user draws it from running the FMU: the DTE p-p of the spur pair with
/// the long tip relief, run slowly (20 rpm) at loads about its design load, against the loaded TE
/// p-p that the contact gives at each load. The map's minimum, what the relief is designed for,
/// at the contact's load and within 5 % of its depth. (Further beyond the design load a tooth
/// meets its partner as it enters the path, a step in the TE: the DTE then overshoots as any
/// step response does, at any speed.)
#[test]
fn the_harris_map_of_a_running_mesh_is_its_contacts() {
    let design = 8000.0;
    // The load on a soft, well-damped shaft behind a large inertia (its mode at 1.6 Hz, below the
    // 8.3 Hz mesh frequency), so that the tooth force stays the load's.
    let text = pair(0.0, 0.0, &harris_relief(design), "")
        .replace("speed_rpm = 100.0", "speed_rpm = 20.0\nshaft_damping_ratio = 0.5")
        .replace("inertia = 0.1\nshaft_k = 1.0e5", "inertia = 10.0\nshaft_k = 1.0e3\nshaft_damping_ratio = 0.5");
    let model = model(&text);
    let contact = contact_of(&model);
    let mesh_period = 60.0 / (20.0 * 25.0);
    let (mut running, mut exact) = (Vec::new(), Vec::new());
    for i in 0..11 {
        let force = design * (0.8 + 0.05 * i as f64);
        let mut sim = Simulation::new(&model).unwrap();
        let torque_per_force = {
            let g = &sim.assembly().meshes[0].geometry;
            g.base_radius[1] * g.base_helix_angle.cos()
        };
        sim.set_port_input(1, -force * torque_per_force);
        sim.initialize(0.0).unwrap();
        sim.step(30.0 * mesh_period).unwrap();
        let dte: Vec<f64> = (0..400)
            .map(|_| {
                sim.step(mesh_period / 200.0).unwrap();
                sim.mesh(0).dte
            })
            .collect();
        running.push(dte.iter().copied().fold(f64::MIN, f64::max) - dte.iter().copied().fold(f64::MAX, f64::min));
        exact.push(te_peak_to_peak(&contact, force));
    }
    let least = |map: &[f64]| (0..map.len()).min_by(|&i, &j| map[i].total_cmp(&map[j])).unwrap();
    let (best, best_exact) = (least(&running), least(&exact));
    assert_eq!(
        best,
        best_exact,
        "the running map's minimum at {} of the design load, the contact's at {}: {running:?} against {exact:?}",
        0.8 + 0.05 * best as f64,
        0.8 + 0.05 * best_exact as f64
    );
    assert!((running[best] / exact[best] - 1.0).abs() < 0.05, "the minimum: DTE p-p {:e} m against the contact's {:e} m", running[best], exact[best]);
    eprintln!("Harris map, DTE p-p against the contact's (um): {:?}", running.iter().zip(&exact).map(|(r, e)| (1e6 * r, 1e6 * e)).collect::<Vec<_>>());
}

/// The phase of a run-out's TE and which gear's turning it follows, against the hand calculation
/// of the file reference: a run-out e whose largest excursion lies at runout_phase_deg psi from
/// tooth 0 moves the involute along the line of action by e cos(theta - psi), theta the gear's
/// angle from tooth 0 in mesh at phase 0 (2 pi phi / z after phi mesh cycles), which adds
/// cos(beta_b) e cos(theta - psi) to the TE. On
/// a helical pair with a whole overlap ratio (no ripple of its own) run slowly, the DTE less its
/// mean is that, turn by turn of the gear that runs out: on the pinion, then on the wheel.
#[test]
fn a_run_out_adds_its_te_at_its_phase_and_with_its_gears_turning() {
    let (runout, psi) = (10e-6, 30.0_f64);
    for (gear, teeth) in [("pinion", 25.0), ("wheel", 41.0)] {
        let keys = format!("runout = {runout}\nrunout_phase_deg = {psi}\nface_width");
        let text = pair(20.0, 2.0, "", "");
        let at = text.find(&format!("name = \"{gear}\"")).unwrap();
        let text = format!("{}{}", &text[..at], text[at..].replacen("face_width", &keys, 1));
        let model = model(&text);
        let cos_beta_b = Assembly::new(&model).unwrap().meshes[0].geometry.base_helix_angle.cos();
        let mut sim = Simulation::new(&model).unwrap();
        sim.initialize(0.0).unwrap();
        let mesh_period = 60.0 / (100.0 * 25.0);
        sim.step(20.0 * mesh_period).unwrap();
        // Over two turns of the gear, the DTE against sin and cos of its angle (least squares).
        let (mut rows, mut values) = (Vec::new(), Vec::new());
        for _ in 0..(2.0 * teeth * 16.0) as usize {
            sim.step(mesh_period / 16.0).unwrap();
            let s = sim.mesh(0);
            let theta = 2.0 * std::f64::consts::PI * s.phase / teeth;
            rows.push([1.0, theta.sin(), theta.cos()]);
            values.push(s.dte);
        }
        let a = nalgebra::DMatrix::from_fn(rows.len(), 3, |i, j| rows[i][j]);
        let b = nalgebra::DVector::from_vec(values);
        let fit = a.clone().svd(true, true).solve(&b, 1e-15).unwrap();
        // e cos(theta - psi) = e sin(psi) sin(theta) + e cos(psi) cos(theta).
        let expected = [cos_beta_b * runout * psi.to_radians().sin(), cos_beta_b * runout * psi.to_radians().cos()];
        for (k, e) in expected.iter().enumerate() {
            assert!((fit[1 + k] - e).abs() < 0.02 * cos_beta_b * runout, "{gear}: sin, cos terms {:e} {:e}, expected {expected:?}", fit[1], fit[2]);
        }
    }
}
