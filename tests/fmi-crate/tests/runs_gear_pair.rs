//! A second FMI master from outside the project: the `fmi` crate's FMI 2.0 importer loads the
//! packaged GearPair.fmu (built by `cargo xtask fmu`), parses its modelDescription.xml with its
//! strict schema and co-simulates it.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiStatus};
use std::path::Path;

#[test]
fn fmi_crate_runs_gear_pair() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../build/GearPair.fmu");
    assert!(path.exists(), "{} is missing: run `cargo xtask fmu` first (`cargo xtask test` does)", path.display());
    let import: Fmi2Import = fmi::import::from_path(&path).expect("the fmi crate reads the FMU");
    let md = import.model_description();
    let vr =
        |name: &str| md.model_variables.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name} in the modelDescription")).value_reference;
    let (dte, force, speed_in, speed_out, k_mean) = (vr("mesh.dte"), vr("mesh.force"), vr("input.speed"), vr("output.speed"), vr("mesh.k_mean"));
    let (dte_vr, force_vr) = (dte, force);
    let mut instance = import.instantiate_cs("gear_pair", false, true).expect("instantiate");
    instance.setup_experiment(None, 0.0, None).expect("setup");
    instance.enter_initialization_mode().expect("enter init");
    instance.exit_initialization_mode().expect("exit init");
    let h = 1e-3;
    for i in 0..50 {
        instance.do_step(i as f64 * h, h, true).expect("step");
    }
    let mut v = [0.0; 5];
    instance.get_real(&[dte, force, speed_in, speed_out, k_mean], &mut v).expect("get");
    let [dte, force, speed_in, speed_out, k_mean] = v;
    // Near the static loaded TE F/k and the gear ratio 19/51 after 50 ms at 6000 rpm.
    assert!((dte - force / k_mean).abs() < 0.1 * dte, "dte {dte} vs F/k {}", force / k_mean);
    assert!((speed_out / speed_in - 19.0 / 51.0).abs() < 1e-3, "ratio {}", speed_out / speed_in);
    // FMU state through the importer: save, run on, restore, run again: the same outputs;
    // and a serialized state deserialized back gives them too.
    let state = instance.get_fmu_state().expect("get state");
    let bytes = instance.serialize_fmu_state(&state).expect("serialize");
    let run_on = |instance: &mut fmi::fmi2::instance::InstanceCS| {
        for i in 50..60 {
            instance.do_step(i as f64 * h, h, true).expect("step");
        }
        let mut v = [0.0; 2];
        instance.get_real(&[dte_vr, force_vr], &mut v).expect("get");
        v.map(f64::to_bits)
    };
    let first = run_on(&mut instance);
    instance.set_fmu_state(&state).ok().expect("set state");
    assert_eq!(run_on(&mut instance), first);
    let restored = instance.deserialize_fmu_state(&bytes).expect("deserialize");
    instance.set_fmu_state(&restored).ok().expect("set deserialized state");
    assert_eq!(run_on(&mut instance), first);
    instance.terminate().expect("terminate");
}
