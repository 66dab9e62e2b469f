//! Planetary sets: kinematics (Willis), the rigid rotation in the carrier frame, the static
//! load sharing of equally spaced planets, the energy of free vibration in the turning frame,
//! and the refusals of sets that cannot be built.

use geartrain::physics::assembly::Axis;
use geartrain::simulation::Simulation;
use geartrain::train::{preset, Train, PRESET_NAMES};
use nalgebra::{DMatrix, DVector};
use std::path::Path;

const EXAMPLE: &str = "examples/planetary_set/PlanetarySet.toml";

fn planetary_set() -> Train {
    Train::from_file(&Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE)).unwrap()
}

fn refusal(edit: impl Fn(&str) -> String) -> String {
    let text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(EXAMPLE)).unwrap();
    Train::from_toml(&edit(&text), "edited").map(|_| ()).expect_err("the edited train must be refused").to_string()
}

fn member(train: &Train, name: &str) -> usize {
    train.member_index(name).unwrap()
}

#[test]
fn speeds_follow_willis_equation() {
    // Ring held, carrier driven: w_s = (1 + z_r / z_s) w_c; the planet turns against the carrier
    // at -(z_s / z_p) (w_s - w_c).
    let train = planetary_set();
    let sim = Simulation::new(&train).unwrap();
    let k = &sim.assembly.kinematics;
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
fn the_rigid_rotation_loads_no_element() {
    // In the carrier frame a rigid rotation moves each planet along its tangent by R_c w_c:
    // no mesh, pin, bearing, shaft, clutch or brake may see it (speed-port shafts ground it).
    let trains: Vec<(String, Train)> =
        PRESET_NAMES.iter().map(|n| (n.to_string(), preset(n).unwrap())).chain([("PlanetarySet".to_string(), planetary_set())]).collect();
    for (name, train) in trains {
        let sim = Simulation::new(&train).unwrap();
        let r = &sim.assembly.rigid;
        for (m, mesh) in sim.assembly.meshes.iter().enumerate() {
            let scale: f64 = mesh.v.iter().map(|&(i, c)| (c * r[i]).abs()).sum();
            assert!(
                mesh.project(r.as_slice()).abs() < 1e-12 * scale.max(1e-30),
                "{name}: mesh {} v.r = {:e}",
                train.meshes[m].name,
                mesh.project(r.as_slice())
            );
        }
        let k0r = &sim.assembly.k0 * r;
        for (i, value) in k0r.iter().enumerate() {
            if !sim.assembly.speed_ports.iter().any(|sp| sp.gear_rotation == i) {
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
    let mut sim = Simulation::new(&train).unwrap();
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

/// The energy of the motion relative to the carrier frame turning at the constant rate Omega
/// (the Jacobi integral): 1/2 u'^T M u' + 1/2 (u - u_eq)^T (K + K_frame) (u - u_eq), K_frame the
/// centrifugal softening and the turning pin loads.
/// The Coriolis forces do no work on it; with constant stiffness and no damping it is constant.
fn frame_energy(sim: &Simulation, k: &DMatrix<f64>, u_eq: &DVector<f64>) -> f64 {
    let n = sim.assembly.dimension();
    let (u, du) = sim.state().split_at(n);
    let d = DVector::from_column_slice(u) - u_eq;
    let du = DVector::from_column_slice(du);
    0.5 * du.component_mul(&sim.assembly.mass).dot(&du) + 0.5 * d.dot(&(k * &d))
}

#[test]
fn free_vibration_keeps_its_energy_in_the_turning_carrier_frame() {
    // A fast carrier (the sun at 120000 rpm): Coriolis and centrifugal terms of a few per cent
    // of the pin stiffness, 1000 revolutions in 2 s.
    let carrier_rpm = 30000.0;
    let train = conservative_set(carrier_rpm);
    let output = train.ports.iter().position(|p| p.name == "output").unwrap();
    // Start in equilibrium under the full sun load, then release half of it.
    let mut sim = Simulation::new(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let half_load = 0.5 * train.ports[output].torque;
    let mut reference = Simulation::new(&train).unwrap();
    reference.set_port_input(output, half_load);
    reference.initialize(0.0).unwrap();
    let n = sim.assembly.dimension();
    let u_eq = DVector::from_column_slice(&reference.state()[..n]);
    sim.set_port_input(output, half_load);
    let omega = carrier_rpm * std::f64::consts::PI / 30.0;
    let mut k = sim.assembly.mean_stiffness();
    for (i, value) in sim.assembly.frames.iter().flat_map(|f| f.stiffness(omega)) {
        k[(i, i)] += value;
    }
    assert_eq!(sim.assembly.frames.len(), 1);
    let e0 = frame_energy(&sim, &k, &u_eq);
    assert!(e0 > 0.0);
    // 1000 carrier revolutions.
    let revolutions = 1000.0;
    let steps = 200;
    let mut drift: f64 = 0.0;
    for _ in 0..steps {
        sim.step(revolutions * 60.0 / carrier_rpm / steps as f64).unwrap();
        drift = drift.max((frame_energy(&sim, &k, &u_eq) - e0).abs() / e0);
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
    assert!(pin.contains("pin_k = -100000000 must be finite and > 0"), "{pin}");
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
