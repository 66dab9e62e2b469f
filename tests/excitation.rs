//! Mesh excitation from geometry and from data: ISO 6336-1 stiffness against ISO/TR 6336-30
//! Example 1, the waveform models, tables over the mesh cycle and per torque.

mod common;

use common::{parse, simulation};
use geartrain::model::{BodyId, Gear, GearForm, MeshId, Model};
use geartrain::physics::excitation::{MeshExcitation, Shape};
use geartrain::physics::geometry::MeshGeometry;
use geartrain::physics::stiffness::{iso6336, mean_mesh_stiffness};
use geartrain::simulation::Simulation;
use geartrain::train::{preset_text, Train};

/// ISO/TR 6336-30 Example 1: m_n 8 mm, alpha_n 20 deg, z 17/103, x 0.145/0, beta 15.8 deg,
/// b 100 mm, a_w 500 mm, basic rack h_fP = 1.4 m_n, h_aP = 1.0 m_n.
fn iso_example() -> (Gear, Gear) {
    let gear = |name: &str, teeth, x, hand| Gear {
        name: name.into(),
        teeth,
        normal_module: 8e-3,
        normal_pressure_angle: 20f64.to_radians(),
        helix_angle: 15.8f64.to_radians(),
        hand: Some(hand),
        face_width: 0.1,
        profile_shift: x,
        addendum_coefficient: 1.0,
        dedendum_coefficient: 1.4,
        form: GearForm::External,
        axis: None,
        webbed: None,
        body: BodyId(0),
        axial_position: None,
        bore_diameter: 0.0,
        mass: None,
        inertia: None,
        planet_of: None,
        flanks: None,
        tooth_errors: None,
    };
    (gear("pinion", 17, 0.145, geartrain::train::Hand::Right), gear("wheel", 103, 0.0, geartrain::train::Hand::Left))
}

fn relative(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn iso_6336_example_1_stiffness() {
    let (p, w) = iso_example();
    let g = MeshGeometry::cylindrical(&p, &w, Some(0.5)).unwrap();
    let s = iso6336(&p, &w, &g);
    for (name, value, expected) in
        [("c'_th", s.single_theoretical, 17.8558), ("c'", s.single, 12.3705), ("c_gamma_alpha", s.mesh_alpha, 17.4648), ("c_gamma_beta", s.mesh_beta, 14.8451)]
    {
        assert!(relative(value, expected) < 1e-3, "{name} = {value}, ISO/TR 6336-30: {expected}");
    }
    // The example's c_gamma_alpha / c' = 0.75 eps_alpha + 0.25 implies its eps_alpha.
    let eps_alpha_example = (17.4648 / 12.3705 - 0.25) / 0.75;
    assert!(relative(g.transverse_contact_ratio, eps_alpha_example) < 1e-3, "eps_alpha {}", g.transverse_contact_ratio);
    let eps_beta = 0.1 * 15.8f64.to_radians().sin() / (std::f64::consts::PI * 8e-3);
    assert!(relative(g.overlap_ratio, eps_beta) < 1e-12);
    // The profile shifts alone give the example's centre distance (no backlash).
    let from_shifts = MeshGeometry::cylindrical(&p, &w, None).unwrap();
    assert!(relative(from_shifts.center_distance, 0.5) < 1e-5, "a_w = {}", from_shifts.center_distance);
    // k_n = c_gamma_alpha b / cos^2(beta_b), N/m.
    let k = mean_mesh_stiffness(&p, &w, &g);
    assert!(relative(k, 17.4648e6 * 100.0 / g.base_helix_angle.cos().powi(2)) < 1e-3);
}

#[test]
fn internal_pair_contact_ratio_matches_the_textbook_formula() {
    let (mut p, mut ring) = iso_example();
    for g in [&mut p, &mut ring] {
        g.helix_angle = 0.0;
        g.hand = None;
        g.profile_shift = 0.0;
    }
    ring.form = GearForm::Internal;
    ring.teeth = 80;
    // 24 teeth keep the ring's tips out of the pinion's base circle (17 would interfere).
    p.teeth = 24;
    let g = MeshGeometry::cylindrical(&p, &ring, None).unwrap();
    // eps_alpha = (sqrt(ra1^2 - rb1^2) - sqrt(ra2^2 - rb2^2) + a sin(alpha)) / (pi m cos(alpha)),
    // ra2 = r2 - m for the ring, a = r2 - r1.
    let (m, alpha) = (8e-3, 20f64.to_radians());
    let (r1, r2) = (24.0 * m / 2.0, 80.0 * m / 2.0);
    let (rb1, rb2) = (r1 * alpha.cos(), r2 * alpha.cos());
    let (ra1, ra2) = (r1 + m, r2 - m);
    let expected = ((ra1 * ra1 - rb1 * rb1).sqrt() - (ra2 * ra2 - rb2 * rb2).sqrt() + (r2 - r1) * alpha.sin()) / (std::f64::consts::PI * m * alpha.cos());
    assert!(relative(g.transverse_contact_ratio, expected) < 1e-12, "{} vs {expected}", g.transverse_contact_ratio);
    assert!(relative(g.center_distance, r2 - r1) < 1e-12);
    p.teeth = 17;
    let e = MeshGeometry::cylindrical(&p, &ring, None).unwrap_err();
    assert!(e.contains("interference"), "{e}");
}

fn ripple(shape: &Shape) -> (f64, f64, f64) {
    let n = 20000;
    let values: Vec<f64> = (0..n).map(|i| shape.eval(i as f64 / n as f64).0).collect();
    let mean = values.iter().sum::<f64>() / n as f64;
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (mean, min, max)
}

#[test]
fn contact_line_ripple_vanishes_for_integer_ratios() {
    for (eps_alpha, eps_beta, integer) in [(1.0, 1.37, true), (2.0, 0.6, true), (1.45, 2.0, true), (1.45, 1.0, true), (1.45, 0.6, false), (1.62, 1.3, false)] {
        let shape = Shape::ContactLines { mean: 1.0, eps_alpha, eps_beta };
        let (mean, min, max) = ripple(&shape);
        assert!((mean - 1.0).abs() < 1e-4, "mean {mean}");
        if integer {
            assert!(max - min < 1e-9, "eps {eps_alpha}/{eps_beta}: ripple {}", max - min);
        } else {
            assert!(max - min > 1e-2, "eps {eps_alpha}/{eps_beta}: ripple {}", max - min);
        }
    }
}

/// A helical pair after the ISO example with the given waveform and no k_mean.
fn iso_mesh(waveform: &str) -> Train {
    let text = preset_text("GearPair")
        .unwrap()
        .replace("k_mean = 4.19e8                     ", "")
        .replace("stiffness_cos = [1.15e7]", &format!("waveform = \"{waveform}\""));
    parse(&text, "test").unwrap()
}

#[test]
fn contact_line_waveform_mean_is_the_iso_stiffness() {
    let model = common::model(&iso_mesh("contact_lines")).unwrap();
    let sim = Simulation::new(&model).unwrap();
    let mesh = &sim.assembly().meshes[0];
    let (a, b) = (&model.gears.values().next().unwrap(), &model.gears.values().nth(1).unwrap());
    let iso = mean_mesh_stiffness(a, b, &mesh.geometry);
    let n = 20000;
    let w = mesh.excitation.waveforms();
    let mean = (0..n).map(|i| mesh.excitation.at(w, i as f64 / n as f64).0).sum::<f64>() / n as f64;
    assert!(relative(mean, iso) < 1e-6, "mean {mean} vs ISO {iso}");
    assert!(relative(mesh.excitation.mean_stiffness(w), iso) < 1e-12);
}

#[test]
fn rectangular_wave_duty_and_mean() {
    // Spur version of GearPair: eps_alpha between 1 and 2.
    let text = preset_text("GearPair")
        .unwrap()
        .replace("helix_angle_deg = 32.1467", "helix_angle_deg = 0.0")
        .replace("hand = \"right\"", "")
        .replace("hand = \"left\"", "")
        .replace("stiffness_cos = [1.15e7]", "waveform = \"rectangular\"\ndouble_pair_ratio = 1.6");
    let train = parse(&text, "spur").unwrap();
    let sim = simulation(&train).unwrap();
    let mesh = &sim.assembly().meshes[0];
    let eps_alpha = mesh.geometry.transverse_contact_ratio;
    assert!(eps_alpha > 1.0 && eps_alpha < 2.0);
    let n = 100000;
    let values: Vec<f64> = (0..n).map(|i| mesh.excitation.at(mesh.excitation.waveforms(), (i as f64 + 0.5) / n as f64).0).collect();
    let k_d = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let k_s = values.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(relative(k_d / k_s, 1.6) < 1e-12);
    let duty = values.iter().filter(|&&k| k == k_d).count() as f64 / n as f64;
    assert!((duty - (eps_alpha - 1.0)).abs() < 2.0 / n as f64, "duty {duty} vs {}", eps_alpha - 1.0);
    let mean = values.iter().sum::<f64>() / n as f64;
    let expected = k_s + (eps_alpha - 1.0) * (k_d - k_s);
    assert!(relative(mean, expected) < 1e-4, "mean {mean} vs {expected}");
    assert!(relative(mean, 4.19e8) < 1e-4);
}

fn write_table(name: &str, csv: &str, mesh_extra: &str) -> Result<Model, String> {
    let dir = std::env::temp_dir().join(format!("geartrain-excitation-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("mesh.csv"), csv).unwrap();
    let text = preset_text("GearPair")
        .unwrap()
        .replace("k_mean = 4.19e8                     ", "")
        .replace("stiffness_cos = [1.15e7]", &format!("waveform = \"table\"\ntable = \"mesh.csv\"\n{mesh_extra}"))
        .replace("ste_cos = [-2.0e-7]", "");
    let path = dir.join("train.toml");
    std::fs::write(&path, text).unwrap();
    Model::from_file(&path).map_err(|e| e.to_string())
}

#[test]
fn table_is_reproduced_at_its_positions_and_interpolated_between() {
    let positions = [0.0, 0.1, 0.35, 0.6, 0.8];
    let k = [4.0e8, 4.3e8, 4.1e8, 3.9e8, 4.2e8];
    let e = [1.0e-7, -2.0e-7, 0.5e-7, 3.0e-7, 0.0];
    let mut csv = String::from("# test table\nposition,stiffness,ste\n");
    for i in 0..5 {
        csv += &format!("{},{:e},{:e}\n", positions[i], k[i], e[i]);
    }
    let model = write_table("exact", &csv, "").unwrap();
    let sim = Simulation::new(&model).unwrap();
    let x = &sim.assembly().meshes[0].excitation;
    let w = x.waveforms();
    let stiffness = |phi| x.at(w, phi).0;
    let ste = |phi| x.at(w, phi).1;
    for i in 0..5 {
        assert_eq!(stiffness(positions[i]), k[i]);
        assert_eq!(ste(positions[i]), e[i]);
        // A whole mesh cycle later: the same.
        assert!(relative(stiffness(positions[i] + 3.0), k[i]) < 1e-12);
    }
    // Linear between the points, and across the wrap from 0.8 to 1.0.
    assert!(relative(stiffness(0.225), 0.5 * (k[1] + k[2])) < 1e-12);
    assert!(relative(stiffness(0.9), 0.5 * (k[4] + k[0])) < 1e-12);
    assert!((ste(0.7) - 0.5 * (e[3] + e[4])).abs() < 1e-20);
}

/// Torque blocks whose TE ripple grows with torque (as [Nilsson 2013] Fig. 4.2 and 4.4).
fn torque_table() -> String {
    let mut csv = String::from("torque,position,stiffness,ste\n");
    for torque in [50.0, 100.0, 150.0, 200.0] {
        for i in 0..50 {
            let p = i as f64 / 50.0;
            let phase = 2.0 * std::f64::consts::PI * p;
            let k = 4.0e8 + 1.0e7 * phase.cos();
            let e = torque * 2.0e-9 * phase.sin();
            csv += &format!("{torque},{p},{k:e},{e:e}\n");
        }
    }
    csv
}

fn ste_ripple_at_load(model: &Model, load: f64) -> f64 {
    let mut sim = Simulation::new(model).unwrap();
    let output = model.ports.position(|p| p.name == "output").unwrap().0;
    sim.set_port_input(output, -load);
    sim.initialize(0.0).unwrap();
    let x = &sim.assembly().meshes[0].excitation;
    let values: Vec<f64> = (0..500).map(|i| x.at(sim.mesh_waveforms(0), i as f64 / 500.0).1).collect();
    values.iter().copied().fold(f64::NEG_INFINITY, f64::max) - values.iter().copied().fold(f64::INFINITY, f64::min)
}

#[test]
fn torque_dependent_table_gives_a_te_ripple_growing_with_torque() {
    let train = write_table("torque", &torque_table(), "").unwrap();
    // Output loads giving driving-gear torques between and at the table's blocks.
    let ratio = 51.0 / 19.0;
    let ripples: Vec<f64> = [60.0, 100.0, 140.0, 190.0].iter().map(|t| ste_ripple_at_load(&train, t * ratio)).collect();
    for w in ripples.windows(2) {
        assert!(w[1] > w[0], "TE ripple must grow with torque: {ripples:?}");
    }
    // At a block's torque the table's own ripple: 2 * 100 * 2e-9 at 100 N m (within the
    // interpolation of the equilibrium torque, which carries the load to 0.5 %).
    assert!(relative(ripples[1], 2.0 * 100.0 * 2.0e-9) < 5e-3, "{}", ripples[1]);
}

#[test]
fn loaded_te_table_is_the_static_loaded_te() {
    // A loaded table (TE including the deflection at each block's torque): in the static
    // equilibrium at that torque the loaded TE dte - 0 equals the table's mean TE.
    let mut csv = String::from("torque,position,stiffness,ste\n");
    let (rb1, beta_b) = {
        let t = write_table("probe", &torque_table(), "").unwrap();
        let sim = Simulation::new(&t).unwrap();
        (sim.assembly().meshes[0].geometry.base_radius[0], sim.assembly().meshes[0].geometry.base_helix_angle)
    };
    for torque in [100.0, 200.0] {
        let force = torque / (rb1 * beta_b.cos());
        for i in 0..10 {
            let p = i as f64 / 10.0;
            csv += &format!("{torque},{p},4.0e8,{:e}\n", force / 4.0e8 + 1.0e-7);
        }
    }
    let train = write_table("loaded", &csv, "table_te = \"loaded\"").unwrap();
    let mut sim = Simulation::new(&train).unwrap();
    let output = train.ports.position(|p| p.name == "output").unwrap().0;
    sim.set_port_input(output, -100.0 * 51.0 / 19.0);
    sim.initialize(0.0).unwrap();
    let mesh = sim.mesh(0);
    let loaded_te = 100.0 / (rb1 * beta_b.cos()) / 4.0e8 + 1.0e-7;
    assert!(relative(mesh.dte, loaded_te) < 1e-3, "dte {} vs loaded TE {loaded_te}", mesh.dte);
    assert!(relative(mesh.ste, 1.0e-7) < 1e-3, "unloaded error {}", mesh.ste);
}

#[test]
fn malformed_tables_are_refused_with_file_and_line() {
    let cases = [
        ("position,stiffness,ste\n0.0,4e8,0\n0.5,4e8,0\n0.4,4e8,0\n", "line 4", "increase"),
        ("position,stiffness,ste\n0.0,4e8,0\n0.5,NaN,0\n", "line 3", "finite"),
        ("position,stiffness,ste\n0.0,4e8,0\n0.5,4e8\n", "line 3", "3 columns"),
        ("torque,position,stiffness,ste\n50,0.0,4e8,0\n50,0.5,4e8,0\n100,0.0,4e8,0\n", "line 4", "positions"),
        ("torque,position,stiffness,ste\n100,0.0,4e8,0\n100,0.5,4e8,0\n50,0.0,4e8,0\n50,0.5,4e8,0\n", "line 4", "ascend"),
        ("torque,position,stiffness,ste\n0.0,4e8,0\n", "line 2", "3 values"),
        ("position,stiffness,ste\n0.0,4e8,0\n1.2,4e8,0\n", "line 3", "[0, 1)"),
        ("position,stiffness,ste\n0.0,-4e8,0\n0.5,4e8,0\n", "line 2", "> 0"),
        ("pos,k,e\n0.0,4e8,0\n", "line 1", "header"),
    ];
    for (i, (csv, line, what)) in cases.iter().enumerate() {
        let e = write_table(&format!("bad{i}"), csv, "").expect_err("refused");
        assert!(e.contains("mesh.csv") && e.contains(line) && e.contains(what), "case {i}: {e}");
    }
}

#[test]
fn scales_and_path_error_shape_the_waveforms() {
    let mut train = parse(preset_text("GearPair").unwrap(), "GearPair").unwrap();
    let model = common::model(&train).unwrap();
    let base = MeshExcitation::new(&model.meshes[MeshId(0)], &Simulation::new(&model).unwrap().assembly().meshes[0].geometry, 4.19e8, None, None);
    let m = &mut train.meshes[0];
    m.k_scale = 1.1;
    m.ripple_scale = 0.0;
    m.te_scale = 2.0;
    m.te_amplitude = 1e-7;
    m.te_phase_deg = 90.0;
    let sim = simulation(&train).unwrap();
    let x = &sim.assembly().meshes[0].excitation;
    let w = x.waveforms();
    for phi in [0.0, 0.13, 0.5, 0.77] {
        assert!(relative(x.at(w, phi).0, 1.1 * 4.19e8) < 1e-12);
        // 2 x (-2e-7 cos) + 1e-7 sin(2 pi phi + pi/2).
        let expected = 2.0 * base.at(base.waveforms(), phi).1 + 1e-7 * (2.0 * std::f64::consts::PI * phi).cos();
        assert!((x.at(w, phi).1 - expected).abs() < 1e-18, "phi {phi}");
    }
}
