//! Planetary sets: kinematics (Willis), the rigid rotation in the carrier frame, the static
//! load sharing of equally spaced planets, the energy of free vibration in the turning frame,
//! and the refusals of sets that cannot be built.

mod common;

use common::{parse, simulation};

use common::vibration_energy;
use geartrain::physics::assembly::Axis;
use geartrain::train::{preset, Train, PRESET_NAMES};
use nalgebra::{DMatrix, DVector};
use std::path::Path;

const EXAMPLE: &str = "examples/planetary_set/PlanetarySet.toml";

fn planetary_set() -> Train {
    Train::read(&Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE)).unwrap()
}

fn refusal(edit: impl Fn(&str) -> String) -> String {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE)).unwrap();
    parse(&edit(&text), "edited").map(|_| ()).expect_err("the edited train must be refused").to_string()
}

fn member(train: &Train, name: &str) -> usize {
    common::model(train).unwrap().member_named(name).unwrap().0
}

#[test]
fn speeds_follow_willis_equation() {
    // Ring held, carrier driven: w_s = (1 + z_r / z_s) w_c; the planet turns against the carrier
    // at -(z_s / z_p) (w_s - w_c).
    let train = planetary_set();
    let sim = simulation(&train).unwrap();
    let k = &sim.assembly().kinematics;
    let w = |name: &str| k.ratio[member(&train, name)] * k.sense[member(&train, name)];
    let (zs, zr, zp) = (24.0, 72.0, 24.0);
    assert_eq!(w("carrier"), 1.0);
    assert_eq!(w("ring"), 0.0);
    assert!((w("sun") - (1.0 + zr / zs)).abs() < 1e-12);
    for n in 1..=3 {
        let planet = w(&format!("set.planet[{n}]"));
        assert!((planet - 1.0 + zs / zp * (w("sun") - 1.0)).abs() < 1e-12, "planet {n}: {planet}");
    }
}

#[test]
fn a_planets_speed_output_is_absolute_and_says_so() {
    // The FMU's planet speed is against the housing: Willis's w_c - (z_s / z_p) (w_s - w_c) at
    // the static start (negative here, the planet turning against the sun: the output is in its
    // own forward sense), and its description says so.
    let mut component = geartrain::component::Component::from_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE)).unwrap();
    let vr = |c: &geartrain::component::Component, name: &str| c.variables().iter().position(|v| v.name == name).unwrap_or_else(|| panic!("{name}")) as u32;
    let [planet, sun, carrier] = ["set.planet[1].speed", "sun.speed", "carrier.speed"].map(|n| vr(&component, n));
    let description = component.variable(planet).unwrap().description.clone();
    assert!(description.contains("absolute: against the housing") && description.contains("carrier"), "{description}");
    let [w_p, w_s, w_c] = [planet, sun, carrier].map(|v| component.get(v).unwrap());
    let (zs, zp) = (24.0, 24.0);
    let willis = w_c - zs / zp * (w_s - w_c);
    assert!(w_c != 0.0 && (w_p - willis.abs()).abs() < 1e-9 * w_s.abs(), "planet {w_p}, sun {w_s}, carrier {w_c}: Willis {willis}");
}

#[test]
fn the_rigid_rotation_loads_no_element() {
    // In the carrier frame a rigid rotation moves each planet along its tangent by R_c w_c:
    // no mesh, pin, bearing, shaft, clutch or brake may see it (speed-port shafts ground it).
    let trains: Vec<(String, Train)> =
        PRESET_NAMES.iter().map(|n| (n.to_string(), preset(n).unwrap())).chain([("PlanetarySet".to_string(), planetary_set())]).collect();
    for (name, train) in trains {
        let sim = simulation(&train).unwrap();
        let model = common::model(&train).unwrap();
        let r = &sim.assembly().rigid;
        for ((_, m), mesh) in model.meshes.iter().zip(&sim.assembly().meshes) {
            let scale: f64 = mesh.v.iter().map(|&(i, c)| (c * r[i]).abs()).sum();
            assert!(mesh.project(r.as_slice()).abs() < 1e-12 * scale.max(1e-30), "{name}: mesh {} v.r = {:e}", m.name, mesh.project(r.as_slice()));
        }
        let k0r = &sim.assembly().k0 * r;
        for (i, value) in k0r.iter().enumerate() {
            if !sim.assembly().speed_ports.iter().any(|sp| sp.gear_rotation == i) {
                assert!(value.abs() < 1e-6, "{name}: K0 r [{i}] = {value:e}");
            }
        }
    }
}

#[test]
fn equally_spaced_planets_share_the_static_load_equally() {
    // Sun torque T_s on N planets: each sun mesh carries T_s / (N r_b,s); the ring's brake takes
    // T_s z_r / z_s and the carrier's input T_s (1 + z_r / z_s), the torque balance of the set.
    let train = planetary_set();
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let t_sun = 20.0;
    let base_radius = 0.5 * 24.0 * 2e-3 * 20f64.to_radians().cos();
    for (m, mesh) in train.meshes.iter().enumerate() {
        let force = sim.mesh(m).force;
        assert!((force - t_sun / (3.0 * base_radius)).abs() < 1e-9 * force, "{}: {force} N", mesh.name);
    }
    let input = train.ports.iter().position(|p| p.name == "input").unwrap();
    // The linear model balances torques to m Omega^2 R_c x_t per planet: the centrifugal pull
    // on a planet's elastic lag x_t behind its pin (second order; 3e-5 of the torque here).
    assert!((sim.brake_torque(0).abs() - t_sun * 3.0).abs() < 1e-4 * t_sun * 3.0, "brake {}", sim.brake_torque(0));
    assert!((sim.port_torque(input) - t_sun * 4.0).abs() < 1e-4 * t_sun * 4.0, "input {}", sim.port_torque(input));
    // Symmetry: the sun and ring centres stay put, and so does the carrier's.
    for name in ["sun", "ring", "carrier"] {
        for axis in [Axis::X, Axis::Y] {
            assert!(sim.gear_translation(member(&train, name), axis).abs() < 1e-12, "{name} moves");
        }
    }
}

/// The preset with constant stiffness, no static TE and no damping anywhere.
fn conservative_set(carrier_rpm: f64) -> Train {
    let mut t = planetary_set();
    // The set's meshes are its templates' in the file.
    for set in &mut t.planetary_sets {
        set.sun_mesh.damping_ratio = 0.0;
        set.ring_mesh.damping_ratio = 0.0;
    }
    for m in &mut t.meshes {
        m.damping_ratio = 0.0;
    }
    for b in &mut t.bearings {
        b.damping_ratio = 0.0;
    }
    for p in &mut t.ports {
        p.shaft_damping_ratio = 0.0;
    }
    for b in &mut t.brakes {
        b.damping_ratio = 0.0;
    }
    t.planetary_sets[0].pin_damping_ratio = 0.0;
    t.ports[0].speed_rpm = carrier_rpm;
    // A sun load ten times the file's: the vibration stands well above the 1 um scale of the
    // error control.
    t.ports[1].torque = -200.0;
    t.solver.tolerance = 1e-9;
    t
}

#[test]
fn free_vibration_keeps_its_energy_in_the_turning_carrier_frame() {
    // A fast carrier (the sun at 120000 rpm): Coriolis and centrifugal terms of a few per cent
    // of the pin stiffness, 1000 revolutions in 2 s.
    let carrier_rpm = 30000.0;
    let train = conservative_set(carrier_rpm);
    let output = train.ports.iter().position(|p| p.name == "output").unwrap();
    // Start in equilibrium under the full sun load, then release half of it.
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let half_load = 0.5 * train.ports[output].torque;
    let mut reference = simulation(&train).unwrap();
    reference.set_port_input(output, half_load);
    reference.initialize(0.0).unwrap();
    let n = sim.assembly().dimension();
    let u_eq = DVector::from_column_slice(&reference.state()[..n]);
    sim.set_port_input(output, half_load);
    let omega = carrier_rpm * std::f64::consts::PI / 30.0;
    // The energy of the motion relative to the carrier frame turning at the constant rate
    // Omega (the Jacobi integral) takes K + K_frame, the centrifugal softening and the turning
    // pin loads; the Coriolis forces do no work on it: with constant stiffness and no damping
    // it is constant.
    let mut k = sim.assembly().mean_stiffness();
    for (i, value) in sim.assembly().frames.iter().flat_map(|f| f.stiffness(omega)) {
        k[(i, i)] += value;
    }
    assert_eq!(sim.assembly().frames.len(), 1);
    let e0 = vibration_energy(&sim, &k, &u_eq);
    assert!(e0 > 0.0);
    // 1000 carrier revolutions.
    let revolutions = 1000.0;
    let steps = 200;
    let mut drift: f64 = 0.0;
    for _ in 0..steps {
        sim.step(revolutions * 60.0 / carrier_rpm / steps as f64).unwrap();
        drift = drift.max((vibration_energy(&sim, &k, &u_eq) - e0).abs() / e0);
    }
    eprintln!("energy drift {drift:e} over 1000 carrier revolutions");
    assert!(drift < 1e-6, "energy drift {drift:e} over 1000 carrier revolutions");
}

#[test]
fn sets_that_cannot_be_built_are_refused_with_the_reason() {
    let five = refusal(|t| t.replace("planets = 3", "planets = 5"));
    assert!(five.contains("cannot be assembled equally spaced") && five.contains("(24 + 72) / 5"), "{five}");
    let ring = refusal(|t| t.replace("internal = true", ""));
    assert!(ring.contains("must be an internal gear"), "{ring}");
    let radius = refusal(|t| t.replace("teeth = 72 ", "teeth = 75 "));
    assert!(radius.contains("centre distance"), "{radius}");
    let pin = refusal(|t| t.replace("pin_k = 1.0e8", "pin_k = -1.0e8"));
    assert!(pin.contains("pin_k = -100000000 N/m must be finite and > 0"), "{pin}");
    // Without the brake the ring turns freely: the set keeps a degree of freedom.
    let free =
        refusal(|t| t.replace("[[brake]]\nname = \"ring_brake\"\nmember = \"ring\"", "[[brake]]\nname = \"ring_brake\"\nmember = \"ring\"\nclosed = false"));
    assert!(free.contains("are not fixed") && free.contains("'ring'"), "{free}");
    // A second brake on the sun locks the set against the driven carrier.
    let locked = refusal(|t| format!("{t}\n[[brake]]\nname = \"sun_brake\"\nmember = \"sun\"\nk = 1.0e6\n"));
    assert!(locked.contains("locks the train"), "{locked}");
    let anisotropic = refusal(|t| t.replacen("ky = 1.0e8", "ky = 2.0e8", 1));
    assert!(anisotropic.contains("isotropic"), "{anisotropic}");
    let bearing = refusal(|t| format!("{t}\n[[bearing]]\nname = \"planet_bearing\"\ngear = \"set.planet[1]\"\nkx = 1.0e8\n"));
    assert!(bearing.contains("is a planet"), "{bearing}");
}

/// The natural frequencies and mode shapes of the example set from the model of Lin and Parker
/// (J. Vib. Acoust. 121, 1999; [Su et al. 2019] ref. 10), written here independently: every translation
/// in fixed x, y (the carrier at rest), rotations counter-clockwise, and for the flanks
/// `sigma` (+1 when the sun drives, -1 when the ring does) the lines of action at
/// psi_n -+ sigma alpha + 90 deg: delta_sn = d_s . (x_s - x_n) + r_s theta_s + r_p theta_n,
/// delta_rn = d_r . (x_r - x_n) + r_r theta_r - r_p theta_n; pins (x_n - x_c) . e_r and
/// (x_n - x_c) . e_t - R_c theta_c; the sun's load port a spring to a node.
fn lin_parker_modes(train: &Train, sigma: f64) -> (Vec<f64>, DMatrix<f64>, usize) {
    let set = &train.planetary_sets[0];
    let gear = |name: &str| &train.gears[common::gear_index(train, name)];
    let (sun, ring) = (gear("sun"), gear("ring"));
    let planet = &set.planet;
    let alpha = planet.normal_pressure_angle_deg.to_radians();
    let base = |z: u32| 0.5 * z as f64 * planet.normal_module * alpha.cos();
    let (rs, rr, rp) = (base(sun.teeth), base(ring.teeth), base(planet.teeth));
    let carrier_radius = 0.5 * (sun.teeth + planet.teeth) as f64 * planet.normal_module;
    let n = set.planets as usize;
    let size = 9 + 3 * n + 1;
    let node = size - 1;
    let mut m: DVector<f64> = DVector::zeros(size);
    for (i, (mass, inertia)) in
        [(sun.mass.unwrap(), sun.inertia.unwrap()), (ring.mass.unwrap(), ring.inertia.unwrap()), (set.carrier_mass, set.carrier_inertia)]
            .into_iter()
            .chain(std::iter::repeat_n((planet.mass.unwrap(), planet.inertia.unwrap()), n))
            .enumerate()
    {
        m[3 * i] = mass;
        m[3 * i + 1] = mass;
        m[3 * i + 2] = inertia;
    }
    let output = train.ports.iter().find(|p| p.name == "output").unwrap();
    let input = train.ports.iter().find(|p| p.name == "input").unwrap();
    m[node] = output.inertia.unwrap();
    let mut k: DMatrix<f64> = DMatrix::zeros(size, size);
    let mut spring = |value: f64, v: &[(usize, f64)]| {
        for &(i, a) in v {
            for &(j, b) in v {
                k[(i, j)] += value * a * b;
            }
        }
    };
    let bearing = |name: &str| train.bearings.iter().find(|b| b.name == name).unwrap().kx.unwrap();
    for (body, name) in [(0, "sun_bearing"), (1, "ring_bearing"), (2, "carrier_bearing")] {
        spring(bearing(name), &[(3 * body, 1.0)]);
        spring(bearing(name), &[(3 * body + 1, 1.0)]);
    }
    spring(train.brakes[0].k, &[(5, 1.0)]);
    spring(input.shaft_k, &[(8, 1.0)]);
    spring(output.shaft_k, &[(2, 1.0), (node, -1.0)]);
    let (k_sun, k_ring) = (set.sun_mesh.k_mean.unwrap(), set.ring_mesh.k_mean.unwrap());
    for p in 0..n {
        let psi = 2.0 * std::f64::consts::PI * p as f64 / n as f64;
        let (x, y, t) = (9 + 3 * p, 10 + 3 * p, 11 + 3 * p);
        let unit = |angle: f64| (angle.cos(), angle.sin());
        let d_s = unit(psi - sigma * alpha + std::f64::consts::FRAC_PI_2);
        let d_r = unit(psi + sigma * alpha + std::f64::consts::FRAC_PI_2);
        spring(k_sun, &[(0, d_s.0), (1, d_s.1), (x, -d_s.0), (y, -d_s.1), (2, rs), (t, rp)]);
        spring(k_ring, &[(3, d_r.0), (4, d_r.1), (x, -d_r.0), (y, -d_r.1), (5, rr), (t, -rp)]);
        let (e_r, e_t) = (unit(psi), unit(psi + std::f64::consts::FRAC_PI_2));
        spring(set.pin_k, &[(x, e_r.0), (y, e_r.1), (6, -e_r.0), (7, -e_r.1)]);
        spring(set.pin_k, &[(x, e_t.0), (y, e_t.1), (6, -e_t.0), (7, -e_t.1), (8, -carrier_radius)]);
    }
    let scale = m.map(|v: f64| 1.0 / v.sqrt());
    let a = DMatrix::from_fn(size, size, |i, j| k[(i, j)] * scale[i] * scale[j]);
    let eigen = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..size).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let frequencies = order.iter().map(|&i| eigen.eigenvalues[i].sqrt() / (2.0 * std::f64::consts::PI)).collect();
    let shapes = DMatrix::from_fn(size, size, |r, c| eigen.eigenvectors[(r, order[c])] * scale[r]);
    (frequencies, shapes, n)
}

/// Groups ascending frequencies that agree to 1e-7: (frequency, multiplicity, first index).
fn multiplets(frequencies: &[f64]) -> Vec<(f64, usize, usize)> {
    let mut groups: Vec<(f64, usize, usize)> = Vec::new();
    for (i, &f) in frequencies.iter().enumerate() {
        match groups.last_mut() {
            Some((f0, count, _)) if (f - *f0).abs() < 1e-7 * f0.abs() => *count += 1,
            _ => groups.push((f, 1, i)),
        }
    }
    groups
}

#[test]
fn natural_modes_have_the_structure_of_lin_and_parker() {
    for planets in [3, 4] {
        let text =
            std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE)).unwrap().replace("planets = 3", &format!("planets = {planets}"));
        let train = parse(&text, "example").unwrap();
        let sim = simulation(&train).unwrap();
        // The example's ring drives the planets: its flanks are the mirror image of a sun drive.
        let (expected, shapes, n) = lin_parker_modes(&train, -1.0);
        let model: Vec<f64> = sim.modes().iter().map(|m| m.frequency).collect();
        assert_eq!(model.len(), expected.len(), "{planets} planets");
        for (i, (a, b)) in model.iter().zip(&expected).enumerate() {
            assert!((a - b).abs() < 1e-6 * b, "{planets} planets, mode {}: {a} Hz, independent {b} Hz", i + 1);
        }
        // Lin and Parker: rotational modes (simple; central members turn, do not translate),
        // translational modes (pairs; the planets' rotation sums to zero) and, from four
        // planets on, planet modes (multiplicity N - 3; central members at rest).
        let central_translation = |c: usize| [0, 1, 3, 4, 6, 7].iter().map(|&r| shapes[(r, c)].powi(2)).sum::<f64>().sqrt();
        let central_rotation = |c: usize| [2, 5, 8, 9 + 3 * n].iter().map(|&r| shapes[(r, c)].powi(2)).sum::<f64>().sqrt();
        let norm = |c: usize| shapes.column(c).norm();
        let groups = multiplets(&expected);
        let (mut rotational, mut translational, mut planet_modes) = (0, 0, 0);
        for &(f, count, first) in &groups {
            match count {
                1 if central_translation(first) < 1e-9 * norm(first) && central_rotation(first) > 1e-6 * norm(first) => rotational += 1,
                1 if central_translation(first) < 1e-9 * norm(first) && central_rotation(first) < 1e-9 * norm(first) => planet_modes += 1,
                2 if central_rotation(first) < 1e-9 * norm(first) && central_rotation(first + 1) < 1e-9 * norm(first + 1) => translational += 1,
                _ => panic!("{planets} planets: the mode at {f} Hz (multiplicity {count}) fits no class"),
            }
        }
        // 3 (N + 3) coordinates and the load port's node: N + 3 + 1 rotational modes ...
        assert_eq!(rotational, 7, "{planets} planets: {groups:?}");
        assert_eq!(translational, 6, "{planets} planets: {groups:?}");
        assert_eq!(planet_modes, if planets > 3 { 3 } else { 0 }, "{planets} planets: {groups:?}");
        // The model's frequencies show the same multiplicities.
        let model_groups: Vec<usize> = multiplets(&model).iter().map(|g| g.1).collect();
        assert_eq!(model_groups, groups.iter().map(|g| g.1).collect::<Vec<_>>(), "{planets} planets");
    }
}

#[test]
fn every_d4_path_turns_at_its_tooth_count_ratio() {
    // The power flow of the preset's header: engine at H1; P1 splits to R1 = G4 (G47, and C3 to
    // G5, G58 to G8 = R2) and S1 (C4 to G6, G61 to G1 = S3); P2 joins S2 = G7 and R2 into
    // H2 = R3; P3 joins S3 and R3 into H3, which C2 ties to R2; H3 = G2 drives G11. Willis per
    // set, z_s (w_s - w_c) = -z_r (w_r - w_c), and w_b = -(z_a / z_b) w_a per external pair:
    // every speed is affine in w_R1, and P3's equation fixes it.
    let train = preset("AutomaticD4").unwrap();
    let sim = simulation(&train).unwrap();
    let z = |name: &str| train.gears[common::gear_index(&train, name)].teeth as f64;
    let speeds = |r1: f64| {
        let s1 = 1.0 - z("R1") / z("S1") * (r1 - 1.0);
        let (s2, r2, s3) = (-z("G4") / z("G7") * r1, -z("G5") / z("G8") * r1, -z("G6") / z("G1") * s1);
        let h2 = (z("S2") * s2 + z("R2") * r2) / (z("S2") + z("R2"));
        (s1, s2, r2, s3, h2)
    };
    let p3 = |r1: f64| {
        let (_, _, r2, s3, h2) = speeds(r1);
        z("S3") * (s3 - r2) + z("R3") * (h2 - r2)
    };
    let r1 = -p3(0.0) / (p3(1.0) - p3(0.0));
    let (s1, s2, r2, s3, h2) = speeds(r1);
    let wheels = -z("G2") / z("G11") * r2;
    let mut expected = vec![
        ("H1", 1.0),
        ("R1", r1),
        ("G4", r1),
        ("G5", r1),
        ("S1", s1),
        ("G6", s1),
        ("S2", s2),
        ("G7", s2),
        ("R2", r2),
        ("G8", r2),
        ("H3", r2),
        ("G2", r2),
        ("S3", s3),
        ("G1", s3),
        ("H2", h2),
        ("R3", h2),
        ("G11", wheels),
    ];
    let planet = |carrier: f64, sun: f64, sun_teeth: f64| carrier - sun_teeth / 18.0 * (sun - carrier);
    let planets = [("P1", planet(1.0, s1, z("S1"))), ("P2", planet(h2, s2, z("S2"))), ("P3", planet(r2, s3, z("S3")))];
    let planet_names: Vec<(String, f64)> = planets.iter().flat_map(|&(set, w)| (1..=3).map(move |n| (format!("{set}.planet[{n}]"), w))).collect();
    expected.extend(planet_names.iter().map(|(n, w)| (n.as_str(), *w)));
    let k = &sim.assembly().kinematics;
    for (name, w) in expected {
        let m = member(&train, name);
        let model = k.ratio[m] * k.sense[m];
        assert!((model - w).abs() < 1e-12 * w.abs().max(1.0), "{name}: {model} against {w}");
    }
    // D4: 1.1148 from the engine to G2, 4.0230 to the wheels (the preset's header).
    assert!((1.0 / r2.abs() - 1.1148).abs() < 1e-4 && (1.0 / wheels - 4.0230).abs() < 1e-4, "{} {}", 1.0 / r2, 1.0 / wheels);
}
