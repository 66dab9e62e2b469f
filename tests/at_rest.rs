//! A train at 0 rpm with its excitation off (ripple_scale = te_scale = 0) stays in its static
//! equilibrium, with every integration method: no mode the step does not resolve may grow from
//! round-off into a limit cycle, whose line a spectrum would show as physics.

use geartrain::model::Model;
use geartrain::simulation::Simulation;
use geartrain::solver::Method;
use geartrain::train::PRESET_NAMES;

/// The largest gear speed, rad/s, and the largest DTE change relative to the static DTE over
/// 20 ms at 1 ms steps.
fn drift(name: &str, method: Method) -> (f64, f64) {
    let mut model = Model::preset(name).expect("a preset");
    for m in model.meshes.values_mut() {
        (m.ripple_scale, m.te_scale) = (0.0, 0.0);
    }
    for p in model.ports.values_mut() {
        p.speed = 0.0;
    }
    model.solver.method = method;
    let mut sim = Simulation::new(&model).expect("a preset is valid");
    sim.initialize(0.0).expect("it starts at rest");
    let meshes = model.meshes.len();
    let static_dte: Vec<f64> = (0..meshes).map(|m| sim.mesh(m).dte).collect();
    let (mut speed, mut dte) = (0.0f64, 0.0f64);
    for _ in 0..20 {
        sim.step(1e-3).expect("it runs");
        for member in 0..model.member_count() {
            speed = speed.max(sim.gear_speed(member).abs());
        }
        for (m, &d0) in static_dte.iter().enumerate() {
            dte = dte.max(((sim.mesh(m).dte - d0) / d0).abs());
        }
    }
    (speed, dte)
}

#[test]
fn every_preset_stays_at_rest_with_every_method() {
    let mut failures = Vec::new();
    for name in PRESET_NAMES {
        for method in [Method::DormandPrince, Method::TrBdf2, Method::Imex] {
            let (speed, dte) = drift(name, method);
            println!("{name} {method:?}: largest speed {speed:.2e} rad/s, DTE change {dte:.2e} of the static DTE");
            if speed > 1e-8 || dte > 1e-7 {
                failures.push(format!("{name} {method:?}: {speed:.2e} rad/s, {dte:.2e}"));
            }
        }
    }
    assert!(failures.is_empty(), "moved from rest: {failures:?}");
}

/// A mesh without backlash resting unloaded: GearPair at 0 rpm under an output torque of
/// +-0.1 N m that changes sign every step (tooth forces of a few newtons, nanometres of
/// compression) reports no flanks in contact once its start's transient has died away (the
/// static start is the equilibrium at the mean TE, which the TE at the start's phase is not),
/// instead of the sign of each nanometre; under its load it reports the driving flanks at every
/// step.
#[test]
fn a_mesh_resting_unloaded_reports_no_flanks_in_contact() {
    for (torque, expected) in [(0.1_f64, 0.0), (-424.1, 1.0)] {
        let mut model = Model::preset("GearPair").expect("a preset");
        for p in model.ports.values_mut() {
            p.speed = 0.0;
        }
        assert_eq!(model.meshes.values().next().expect("a mesh").backlash, 0.0);
        let mut sim = Simulation::new(&model).expect("valid");
        sim.set_port_input(1, torque);
        sim.initialize(0.0).expect("it starts at rest");
        let mut seen = Vec::new();
        for i in 0..200 {
            let sign = if torque.abs() < 1.0 && i % 2 == 1 { -1.0 } else { 1.0 };
            sim.set_port_input(1, sign * torque);
            sim.step(1e-3).expect("it runs");
            let s = sim.mesh(0);
            assert!(i < 50 || torque.abs() > 1.0 || (s.stiffness * s.compression).abs() < 10.0, "a few newtons: {} N", s.stiffness * s.compression);
            seen.push(s.loaded_flanks());
        }
        assert!(seen[50..].iter().all(|&c| c == expected), "output torque {torque} N m: contact {seen:?}");
    }
}
