//! Physics checks on the model itself (the FMU-level checks are in tests/python).

mod common;

use common::simulation;

use common::vibration_energy;
use geartrain::physics::assembly::{Axis, Dof};
use geartrain::solver::Method;
use geartrain::train::{preset, Train};
use nalgebra::DVector;
use std::f64::consts::PI;

/// The preset with constant stiffness, no static TE and no damping anywhere.
fn conservative_gear_pair() -> Train {
    let mut t = preset("GearPair").unwrap();
    for m in &mut t.meshes {
        m.stiffness_cos.clear();
        m.ste_cos.clear();
        m.damping_ratio = 0.0;
    }
    for b in &mut t.bearings {
        b.damping_ratio = 0.0;
    }
    for p in &mut t.ports {
        p.shaft_damping_ratio = 0.0;
    }
    // The energy balance is checked at a tolerance tighter than the default 1e-5 (which keeps
    // DTE errors under 0.1 % and lets the energy drift by 2.7e-6 over these 1000 cycles).
    t.solver.tolerance = 1e-7;
    t
}

/// The largest relative energy drift over 1000 mesh cycles of free vibration.
fn energy_drift(train: &Train) -> f64 {
    let output = train.ports.iter().position(|p| p.name == "output").unwrap();
    // Start in equilibrium under the full load, then release half of it: free vibration about
    // the new equilibrium, in the frame turning at the constant input speed.
    let mut sim = simulation(train).unwrap();
    sim.initialize(0.0).unwrap();
    let half_load = 0.5 * train.ports[output].torque;
    let mut reference = simulation(train).unwrap();
    reference.set_port_input(output, half_load);
    reference.initialize(0.0).unwrap();
    let n = sim.assembly().dimension();
    let u_eq = DVector::from_column_slice(&reference.state()[..n]);
    sim.set_port_input(output, half_load);
    let k = sim.assembly().mean_stiffness();
    let e0 = vibration_energy(&sim, &k, &u_eq);
    assert!(e0 > 0.0);
    let mesh_period = 60.0 / (6000.0 * 19.0);
    let steps = 100;
    let mut max_drift: f64 = 0.0;
    for _ in 0..steps {
        sim.step(1000.0 * mesh_period / steps as f64).unwrap();
        max_drift = max_drift.max((vibration_energy(&sim, &k, &u_eq) - e0).abs() / e0);
    }
    max_drift
}

#[test]
fn energy_is_conserved_without_damping_and_with_constant_stiffness() {
    // Both integrators; TR-BDF2 damps only what its steps do not resolve.
    let explicit = conservative_gear_pair();
    let drift = energy_drift(&explicit);
    assert!(drift < 1e-6, "Dormand-Prince: energy drift {drift:e} over 1000 mesh cycles");
    let mut implicit = conservative_gear_pair();
    implicit.solver.method = Method::TrBdf2;
    implicit.solver.tolerance = 1e-9;
    let drift = energy_drift(&implicit);
    assert!(drift < 1e-6, "TR-BDF2: energy drift {drift:e} over 1000 mesh cycles");
}

#[test]
fn mesh_vectors_are_orthogonal_to_the_rigid_rotation() {
    let sim = simulation(&preset("GearPair").unwrap()).unwrap();
    for m in &sim.assembly().meshes {
        let v_dot_r: f64 = m.v.iter().map(|&(i, c)| c * sim.assembly().rigid[i]).sum();
        let scale: f64 = m.v.iter().map(|&(i, c)| (c * sim.assembly().rigid[i]).abs()).sum();
        assert!(v_dot_r.abs() < 1e-14 * scale, "v.r = {v_dot_r:e}");
    }
    let k0r = &sim.assembly().k0 * &sim.assembly().rigid;
    // Speed-port shaft springs ground the rotation; everything else must not load r.
    for (i, value) in k0r.iter().enumerate() {
        let grounded = sim.assembly().speed_ports.iter().any(|sp| sp.gear_rotation == i);
        if !grounded {
            assert!(value.abs() < 1e-9, "K0 r [{i}] = {value:e}");
        }
    }
}

#[test]
fn a_free_train_keeps_its_rigid_rotation_out_of_the_deviation() {
    // Both ports torque-driven: the train accelerates freely under a net torque.
    let mut train = preset("GearPair").unwrap();
    let input = &mut train.ports[0];
    input.drive = geartrain::train::Drive::Torque;
    input.torque = 10.0;
    input.inertia = Some(0.01);
    train.ports[1].torque = 0.0;
    let mut sim = simulation(&train).unwrap();
    assert!(sim.assembly().is_free());
    assert_eq!(sim.modes().len(), sim.assembly().dimension() - 1);
    sim.initialize(0.0).unwrap();
    let w0 = sim.port_speed(0);
    for _ in 0..200 {
        sim.step(1e-3).unwrap();
    }
    // Rigid-body acceleration a = T / J_total(reduced to the input), J from the model's masses.
    let r = &sim.assembly().rigid;
    let generalized_inertia = r.component_mul(&sim.assembly().mass).dot(r);
    let expected = w0 + 10.0 / generalized_inertia * 0.2;
    let speed = sim.port_speed(0);
    assert!((speed - expected).abs() < 1e-3 * expected.abs(), "speed {speed} vs {expected}");
    // The deviation stays a small elastic deflection although the train turned ~ 20 rad.
    let n = sim.assembly().dimension();
    let largest = sim.state()[..n].iter().fold(0.0f64, |a, b| a.max(b.abs()));
    assert!(largest < 1e-2, "largest deviation {largest}");
}

#[test]
fn gears_on_one_body_share_its_translations_and_mass() {
    let train = preset("EvReducer").unwrap();
    let sim = simulation(&train).unwrap();
    let wheel = common::gear_index(&train, "wheel");
    let pinion2 = common::gear_index(&train, "pinion2");
    let (a, b) = (&sim.assembly().member_dofs[wheel], &sim.assembly().member_dofs[pinion2]);
    assert_eq!(a.translation, b.translation);
    assert_ne!(a.rotation, b.rotation);
    let x = a.translation[0].unwrap();
    let body_mass = train.gears[wheel].mass.unwrap() + train.gears[pinion2].mass.unwrap();
    assert!((sim.assembly().mass[x] - body_mass).abs() < 1e-12);
    // The main shaft's two gears turn at one speed ratio, the shaft spring between them.
    assert_eq!(sim.assembly().kinematics.ratio[wheel], sim.assembly().kinematics.ratio[pinion2]);
}

#[test]
fn the_balance_beam_equalises_the_static_thrusts() {
    // [Rashidi & Krantz 1992]: the pivoting beam balances the axial thrusts of the two helical meshes, and so
    // their tooth forces, whatever the small differences of the paths.
    let mut train = preset("SplitTorque").unwrap();
    train.meshes[1].te_amplitude = 0.0;
    train.meshes[2].ste_mean = 5e-6; // an error in one confluence mesh
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let (f1, f2) = (sim.mesh(0).force, sim.mesh(1).force);
    // Static: the beam tilts until k_a (z_1 - L phi - z) = k_b (z_2 + L phi - z); with equal arms
    // and springs the two thrusts F sin(beta_b) are equal to the beam's tilt stiffness.
    assert!((f1 - f2).abs() < 1e-3 * f1, "helical mesh forces {f1} and {f2}");
    let mut rigid = train.clone();
    rigid.beams.clear();
    for b in &mut rigid.bearings {
        if b.name.starts_with("compound") {
            b.kz = Some(5e8);
        }
    }
    let mut without = simulation(&rigid).unwrap();
    without.initialize(0.0).unwrap();
    let (g1, g2) = (without.mesh(0).force, without.mesh(1).force);
    assert!((g1 - g2).abs() > 10.0 * (f1 - f2).abs(), "without the beam {g1} and {g2}");
}

/// Net force the housing takes (bearing springs, rigid supports, beam pivots) less the
/// centripetal forces of the bodies that turn with a carrier, per housing axis, and the largest
/// of the forces summed.
fn housing_imbalance(sim: &geartrain::simulation::Simulation, model: &geartrain::model::Model) -> [(f64, f64); 3] {
    let asm = sim.assembly();
    let (u, omega, theta) = (&sim.state()[..asm.dimension()], sim.run_state().omega, sim.run_state().theta);
    [Axis::X, Axis::Y, Axis::Z].map(|axis| {
        // Bearing springs, and the supports of every body held rigidly in this direction (by a
        // bearing without stiffness there, or by no bearing at all).
        let mut forces: Vec<f64> =
            (0..model.bearings.len()).filter(|&b| asm.bearings[b].springs[axis as usize].is_some()).map(|b| sim.bearing_force(b, axis)).collect();
        for (body, b) in model.bodies.iter() {
            if asm.member_dofs[b.members[0].0].translation[axis as usize].is_none() {
                forces.push(sim.support_force(body, axis));
            }
        }
        if axis == Axis::Z {
            forces.extend(model.beams.iter().map(|(b, beam)| beam.k_pivot * sim.coordinate(Dof::BeamTranslation(b))));
        }
        // m Omega^2 (p + x) in the frame, turned by the frame's angle into the housing's.
        let mut centripetal = 0.0;
        for frame in &asm.frames {
            let (rate, (s, c)) = (frame.rate_per_theta * omega, (frame.rate_per_theta * theta).sin_cos());
            for b in &frame.bodies {
                let (x, y) = (b.place[0] + u[b.x], b.place[1] + u[b.y]);
                centripetal += b.mass
                    * rate
                    * rate
                    * match axis {
                        Axis::X => c * x - s * y,
                        Axis::Y => s * x + c * y,
                        Axis::Z => 0.0,
                    };
            }
        }
        let scale = forces.iter().fold(0.0_f64, |m, f| m.max(f.abs()));
        (forces.iter().sum::<f64>() - centripetal, scale)
    })
}

/// The model of a train with every mesh at its mean stiffness and mean TE.
fn without_ripple(train: &Train) -> geartrain::model::Model {
    let mut model = common::model(train).unwrap();
    for m in model.meshes.values_mut() {
        m.ripple_scale = 0.0;
        m.te_amplitude = 0.0;
        m.ste.cos.clear();
        m.ste.sin.clear();
    }
    model
}

#[test]
fn the_housing_takes_no_net_force_at_equilibrium() {
    // Ports load the train with torques about its axes only. With every mesh at its mean
    // stiffness and TE the static start is an equilibrium (in the frame of each carrier), kept
    // as the train turns, and Newton's law for the whole train says: the forces the bearings,
    // rigid supports and beam pivots pass to the housing sum to the centripetal forces
    // m Omega^2 (p + x) of the bodies that turn with a carrier, in every direction, whichever
    // body is held rigidly and in whichever frame it moves. The planetary example is taken
    // also with its carrier held radially (its bearing axial only), so that the carrier's
    // bearing reports the planet pins' loads, and after its carrier has turned.
    let planetary = Train::read(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/planetary_set/PlanetarySet.toml")).unwrap();
    let mut held_carrier = planetary.clone();
    let carrier_bearing = held_carrier.bearings.iter_mut().find(|b| b.name == "carrier_bearing").unwrap();
    (carrier_bearing.kx, carrier_bearing.ky, carrier_bearing.kz) = (None, None, Some(1.0e8));
    let trains = geartrain::train::PRESET_NAMES
        .iter()
        .map(|n| (n.to_string(), preset(n).unwrap()))
        .chain([("PlanetarySet".into(), planetary), ("PlanetarySet, carrier held radially".into(), held_carrier)]);
    for (name, train) in trains {
        let mut model = without_ripple(&train);
        // A planet set 20 um deeper into the sun than the others carries more than its share:
        // the loads on the sun and on the carrier no longer cancel.
        if let Some(m) = model.meshes.values_mut().find(|m| m.name.ends_with("sun_planet[1]") && name.starts_with("PlanetarySet")) {
            m.ste.mean = 20e-6;
        }
        let mut sim = geartrain::simulation::Simulation::new(&model).unwrap();
        sim.initialize(0.0).unwrap();
        let sun_bearing = model.bearings.iter().find(|(_, b)| b.name == "sun_bearing").map(|(b, _)| b.0);
        let sun_load = |sim: &geartrain::simulation::Simulation| sun_bearing.map(|b| (sim.bearing_force(b, Axis::X), sim.bearing_force(b, Axis::Y)));
        let (start_load, start_theta) = (sun_load(&sim), sim.run_state().theta);
        let turning = !sim.assembly().frames.is_empty();
        for time in [0.0, 0.013] {
            if time > 0.0 {
                if !turning {
                    break;
                }
                sim.step(time).unwrap();
            }
            for (axis, (imbalance, scale)) in ["x", "y", "z"].iter().zip(housing_imbalance(&sim, &model)) {
                let tolerance = if time == 0.0 { 1e-9 } else { 1e-5 };
                assert!(
                    imbalance.abs() <= tolerance * scale.max(1.0),
                    "{name} at t = {time} s, {axis}: the housing takes {imbalance} N more than the turning bodies need, of forces up to {scale} N"
                );
            }
        }
        // The sun's load is fixed in the carrier frame: in the housing's it turns with the
        // carrier, by the carrier's angle, at one magnitude.
        if let (Some((fx0, fy0)), Some((fx, fy))) = (start_load, sun_load(&sim)) {
            let carrier = model.member_named("carrier").unwrap();
            let turned = sim.assembly().kinematics.rate(carrier) * (sim.run_state().theta - start_theta);
            let advance = (fy.atan2(fx) - fy0.atan2(fx0) - turned + PI).rem_euclid(2.0 * PI) - PI;
            assert!(
                fx0.hypot(fy0) > 1.0 && (fx.hypot(fy) / fx0.hypot(fy0) - 1.0).abs() < 1e-3,
                "{name}: sun bearing load {fx0}, {fy0} N at the start, {fx}, {fy} N later"
            );
            assert!(turned.abs() > 0.5 && advance.abs() < 1e-3, "{name}: the carrier turned {turned} rad, the sun's load {advance} rad more");
        }
    }
}

#[test]
fn a_body_held_radially_passes_the_tooth_force_to_its_first_bearing() {
    // GearPair with both bodies held radially (their bearings axial only) and the pinion's body
    // on a second, axial bearing: at the static start (mean stiffness and TE) the first bearing
    // of each body carries the transverse tooth force T / r_b, that of the wheel opposite to the
    // pinion's, and the second bearing none of it. r_b from the gear data (ISO 21771):
    // r_b = m_n z cos(alpha_t) / (2 cos beta), tan(alpha_t) = tan(alpha_n) / cos(beta).
    let text = geartrain::train::preset_text("GearPair")
        .unwrap()
        .replace("kx = 2.0e8", "")
        .replace("ky = 2.0e8", "")
        .replace("ky = 2.0e8          # chosen: as kx", "");
    let text = format!("{text}\n[[bearing]]\nname = \"pinion_second_bearing\"\ngear = \"pinion\"\nkz = 1.0e8\n");
    let train = common::parse(&text, "GearPair held radially").unwrap();
    let model = without_ripple(&train);
    let mut sim = geartrain::simulation::Simulation::new(&model).unwrap();
    sim.initialize(0.0).unwrap();
    let wheel = &train.gears[1];
    let (beta, alpha_n) = (wheel.helix_angle_deg.to_radians(), wheel.normal_pressure_angle_deg.to_radians());
    let alpha_t = (alpha_n.tan() / beta.cos()).atan();
    let r_b = wheel.normal_module * f64::from(wheel.teeth) * alpha_t.cos() / (2.0 * beta.cos());
    let torque = train.ports.iter().find(|p| p.name == "output").unwrap().torque.abs();
    let index = |name: &str| model.bearings.iter().find(|(_, b)| b.name == name).map(|(b, _)| b.0).unwrap();
    let radial = |b: usize| [Axis::X, Axis::Y].map(|axis| sim.bearing_force(b, axis));
    let (pinion, wheel_load, second) = (radial(index("pinion_bearing")), radial(index("wheel_bearing")), radial(index("pinion_second_bearing")));
    let transverse = torque / r_b;
    let asm = sim.assembly();
    assert!(["pinion_bearing", "wheel_bearing"].iter().all(|b| asm.bearings[index(b)].springs[..2].iter().all(Option::is_none)), "held radially");
    assert!((pinion[0].hypot(pinion[1]) / transverse - 1.0).abs() < 1e-6, "{pinion:?}: |F| against T / r_b = {transverse} N");
    assert!((pinion[0] + wheel_load[0]).abs() < 1e-6 * transverse && (pinion[1] + wheel_load[1]).abs() < 1e-6 * transverse, "{pinion:?} {wheel_load:?}");
    assert_eq!(second, [0.0, 0.0]);
}

/// The damping ratio of the mesh mode from a free decay: GearPair (helical, beta_b = 30 deg) and
/// a spur variant on rigid supports, constant stiffness, no load and soft port shafts that leave
/// the mesh mode alone; started from the static state displaced along the mesh mode, the
/// logarithmic decrement of the DTE over ten periods.
#[test]
fn a_mesh_damping_ratio_is_the_damping_ratio_of_its_mesh_mode() {
    for helix_angle_deg in [32.1467, 0.0] {
        let mut t = preset("GearPair").unwrap();
        t.bearings.clear();
        for g in &mut t.gears {
            g.helix_angle_deg = helix_angle_deg;
            if helix_angle_deg == 0.0 {
                g.hand = None;
            }
        }
        let zeta = 0.05;
        for m in &mut t.meshes {
            m.stiffness_cos.clear();
            m.ste_cos.clear();
            m.damping_ratio = zeta;
        }
        for p in &mut t.ports {
            p.shaft_k = 10.0;
            p.shaft_damping_ratio = 0.0;
            p.torque = 0.0;
        }
        t.solver.tolerance = 1e-9;
        let mut sim = simulation(&t).unwrap();
        sim.initialize(0.0).unwrap();
        let n = sim.assembly().dimension();
        let mesh_mode = sim.modes().last().unwrap().clone();
        let mut run = sim.run_state().clone();
        let scale = 1e-6 / mesh_mode.shape.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        for i in 0..n {
            run.state[i] += scale * mesh_mode.shape[i];
        }
        sim.restore(&run, geartrain::model::SolverSettings { tolerance: 1e-9, method: Method::DormandPrince });
        let period = 1.0 / mesh_mode.frequency;
        let samples_per_period = 200;
        let mut d = Vec::new();
        for _ in 0..10 * samples_per_period {
            sim.step(period / samples_per_period as f64).unwrap();
            d.push(sim.mesh(0).dte);
        }
        let peaks: Vec<f64> = (1..d.len() - 1).filter(|&i| d[i].abs() > d[i - 1].abs() && d[i].abs() >= d[i + 1].abs()).map(|i| d[i].abs()).collect();
        assert!(peaks.len() >= 16, "beta {helix_angle_deg}: {} peaks", peaks.len());
        // Half periods: ln(a_n / a_n+k) / k = pi zeta / sqrt(1 - zeta^2).
        let k = (peaks.len() - 1) as f64;
        let decrement = 2.0 * (peaks[0] / peaks[peaks.len() - 1]).ln() / k;
        let measured = decrement / (4.0 * PI * PI + decrement * decrement).sqrt();
        assert!(
            (measured / zeta - 1.0).abs() < 0.02,
            "beta {helix_angle_deg}: mesh mode at {:.0} Hz decays with zeta {measured:.5}, damping_ratio {zeta}",
            mesh_mode.frequency
        );
    }
}

/// A torque-driven port's shaft torque (`<port>.shaft_torque`): at the static start it is the
/// input torque; while the port node accelerates it is the input less J_node times the node's
/// acceleration (Newton on the node), here after a step of the load on examples/minimal/pair.toml.
#[test]
fn a_torque_driven_ports_shaft_torque_is_its_input_less_the_nodes_inertia_times_its_acceleration() {
    let model = geartrain::model::Model::from_toml(include_str!("../examples/minimal/pair.toml"), "pair").unwrap();
    let output = model.ports.values().position(|p| p.name == "output").unwrap();
    let inertia = model.ports.values().nth(output).unwrap().inertia.unwrap();
    let mut sim = geartrain::simulation::Simulation::new(&model).unwrap();
    sim.initialize(0.0).unwrap();
    let load = sim.port_input(output);
    let shaft = sim.port_shaft_torque(output).unwrap();
    assert!((shaft / load - 1.0).abs() < 1e-9, "static start: shaft {shaft} N m, input {load} N m");
    assert_eq!(sim.port_shaft_torque(0), None, "the speed-driven input has no shaft-torque output");
    sim.set_port_input(output, 2.0 * load);
    sim.step(2e-3).unwrap();
    let h = 1e-6;
    let mut speeds = Vec::new();
    let mut shaft_torques = Vec::new();
    for _ in 0..3 {
        speeds.push(sim.port_speed(output));
        shaft_torques.push(sim.port_shaft_torque(output).unwrap());
        sim.step(h).unwrap();
    }
    let acceleration = (speeds[2] - speeds[0]) / (2.0 * h);
    let residual = 2.0 * load - shaft_torques[1] - inertia * acceleration;
    assert!(residual.abs() < 1e-3 * load.abs(), "input {} N m, shaft {} N m, J a {} N m", 2.0 * load, shaft_torques[1], inertia * acceleration);
    assert!((shaft_torques[1] - 2.0 * load).abs() > 1e-2 * load.abs(), "the node accelerates: the shaft torque differs from the input");
}
