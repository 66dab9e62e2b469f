//! Load sharing between parallel paths ([Double-input split n.d.] eq. 10-12) on DoubleInputSplit made purely
//! torsional (rigid supports), against a static stiffness calculation written here.

mod common;

use common::{mesh_index, simulation};
use geartrain::model::Model;
use geartrain::physics::geometry::{base_helix_angle, base_radius, MeshGeometry};
use geartrain::physics::stiffness::mean_mesh_stiffness;
use geartrain::simulation::Simulation;
use geartrain::train::{preset, Drive, Train};
use nalgebra::{DMatrix, DVector};

/// DoubleInputSplit on rigid supports, constant mesh stiffness, no static TE.
fn torsional_split() -> Train {
    let mut t = preset("DoubleInputSplit").unwrap();
    t.bearings.clear();
    for m in &mut t.meshes {
        m.ripple_scale = 0.0;
        m.te_scale = 0.0;
    }
    t
}

fn run(train: &Train, duration: f64) -> Simulation {
    let mut sim = simulation(train).unwrap();
    sim.initialize(0.0).unwrap();
    let steps = (duration / 1e-3).round() as usize;
    for _ in 0..steps {
        sim.step(1e-3).unwrap();
    }
    sim
}

#[test]
fn identical_paths_share_the_load_equally() {
    let train = torsional_split();
    let sim = run(&train, 0.01);
    for (s, stage) in train.stages.iter().enumerate() {
        let omega = sim.stage(s).coefficient();
        assert!((omega - 1.0).abs() < 1e-3, "stage {}: Omega = {omega}", stage.name);
    }
}

/// Static mesh forces of the torsional model: one rotation per gear and per torque-port node,
/// meshes k_mean (cos(beta_b) (r_a theta_a - r_b theta_b) - e)^2 / 2, shafts and port springs;
/// speed-driven port nodes held.
fn static_mesh_forces(train: &Train) -> Vec<f64> {
    let model: Model = common::model(train).unwrap();
    let ng = model.gears.len();
    let ports: Vec<_> = model.ports.values().collect();
    let torque_ports: Vec<usize> = (0..ports.len()).filter(|&p| ports[p].drive == Drive::Torque).collect();
    let n = ng + torque_ports.len();
    let mut k = DMatrix::zeros(n, n);
    let mut f = DVector::zeros(n);
    let mut meshes = Vec::new();
    for m in model.meshes.values() {
        let (a, b) = (m.gears[0].0, m.gears[1].0);
        let (ga, gb) = (&model.gears[m.gears[0]], &model.gears[m.gears[1]]);
        let geometry = MeshGeometry::cylindrical(ga, gb, m.center_distance).unwrap();
        let km = m.k_mean.unwrap_or_else(|| mean_mesh_stiffness(ga, gb, &geometry)) * m.k_scale;
        let c = base_helix_angle(ga).cos();
        let mut v = DVector::zeros(n);
        v[a] = c * base_radius(ga);
        v[b] = -c * base_radius(gb);
        k += &v * v.transpose() * km;
        f += &v * (km * m.ste.mean);
        meshes.push((v, km, m.ste.mean));
    }
    for s in model.shafts.values() {
        let (a, b) = (s.members[0].0, s.members[1].0);
        let mut v = DVector::zeros(n);
        v[a] = 1.0;
        v[b] = -1.0;
        k += &v * v.transpose() * s.k;
    }
    for (p, port) in ports.iter().enumerate() {
        let g = port.member.0;
        match port.drive {
            Drive::Speed => k[(g, g)] += port.shaft_k,
            Drive::Torque => {
                let node = ng + torque_ports.iter().position(|&q| q == p).unwrap();
                let mut v = DVector::zeros(n);
                v[g] = 1.0;
                v[node] = -1.0;
                k += &v * v.transpose() * port.shaft_k;
                f[node] += port.torque;
            }
        }
    }
    let u = k.lu().solve(&f).unwrap();
    meshes.iter().map(|(v, km, e)| km * (v.dot(&u) - e)).collect()
}

#[test]
fn an_error_in_one_path_gives_the_statically_predicted_share() {
    let mut train = torsional_split();
    let faulty = mesh_index(&train, "right_split_1");
    train.meshes[faulty].ste_mean = 20e-6;
    let forces = static_mesh_forces(&train);
    let sim = run(&train, 0.01);
    for (s, stage) in train.stages.iter().enumerate() {
        let p: Vec<f64> = stage.meshes.iter().map(|m| forces[mesh_index(&train, m)]).collect();
        let expected = p.len() as f64 * p.iter().copied().fold(f64::MIN, f64::max) / p.iter().sum::<f64>();
        let omega = sim.stage(s).coefficient();
        assert!((omega - expected).abs() < 0.02 * expected, "stage {}: Omega {omega} vs static {expected}", stage.name);
        if stage.name == "right_split" {
            assert!(expected > 1.05, "the error must unbalance the right split stage: {expected}");
        }
    }
}

#[test]
fn softer_compound_shafts_improve_the_load_sharing() {
    // [Double-input split n.d.] sec. 4.2 (Fig. 11): with an error in one path, lowering the torsional stiffness
    // of the compound shafts moves Omega of the split stage towards 1.
    let mut omegas = Vec::new();
    for k in [1e7, 3e6, 1e6, 3e5] {
        let mut train = preset("DoubleInputSplit").unwrap();
        let faulty = mesh_index(&train, "right_split_1");
        train.meshes[faulty].ste_mean = 20e-6;
        for s in &mut train.shafts {
            s.k = k;
        }
        let sim = run(&train, 0.01);
        omegas.push(sim.stage(train.stages.iter().position(|s| s.name == "right_split").unwrap()).coefficient());
    }
    for w in omegas.windows(2) {
        assert!(w[1] < w[0], "Omega must fall with the compound-shaft stiffness: {omegas:?}");
    }
    assert!(omegas[3] > 1.0);
}
