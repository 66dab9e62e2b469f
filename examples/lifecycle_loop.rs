//! Instantiate / initialize / step / free, and get / serialize / deserialize / free FMU states,
//! in a loop through the exported FMI functions; `cargo xtask test` runs it under valgrind to
//! show no leak and no invalid access.

use geartrain::fmi2::exports::*;
use geartrain::fmi2::types::*;
use geartrain::interface::{guid, variables};
use geartrain::train::{preset, preset_text};
use std::ffi::CString;

fn main() {
    let dir = std::env::temp_dir().join(format!("geartrain-lifecycle-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("resources")).expect("temporary folder");
    std::fs::write(dir.join("resources").join(TRAIN_FILE), preset_text("GearPair").expect("preset")).expect("train file");
    let train = preset("GearPair").expect("preset");
    let guid = CString::new(guid(&train, &variables(&train))).expect("guid");
    let resources = CString::new(format!("file://{}", dir.join("resources").display())).expect("uri");
    let name = CString::new("lifecycle").expect("name");
    // No logger at all: the FMU must cope (FMI2-CHECKLIST).
    let callbacks =
        Fmi2CallbackFunctions { logger: None, allocate_memory: None, free_memory: None, step_finished: None, component_environment: std::ptr::null_mut() };
    let iterations = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    for _ in 0..iterations {
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), resources.as_ptr(), &callbacks, 0, 0);
            assert!(!c.is_null());
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), Fmi2Status::Ok);
            assert_eq!(fmi2EnterInitializationMode(c), Fmi2Status::Ok);
            assert_eq!(fmi2ExitInitializationMode(c), Fmi2Status::Ok);
            for i in 0..5 {
                assert_eq!(fmi2DoStep(c, i as f64 * 1e-4, 1e-4, 1), Fmi2Status::Ok);
            }
            let mut state: Fmi2FmuState = std::ptr::null_mut();
            assert_eq!(fmi2GetFMUstate(c, &mut state), Fmi2Status::Ok);
            let mut size = 0;
            assert_eq!(fmi2SerializedFMUstateSize(c, state, &mut size), Fmi2Status::Ok);
            let mut bytes = vec![0 as Fmi2Byte; size];
            assert_eq!(fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size), Fmi2Status::Ok);
            let mut copy: Fmi2FmuState = std::ptr::null_mut();
            assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut copy), Fmi2Status::Ok);
            assert_eq!(fmi2SetFMUstate(c, copy), Fmi2Status::Ok);
            assert_eq!(fmi2FreeFMUstate(c, &mut state), Fmi2Status::Ok);
            assert_eq!(fmi2FreeFMUstate(c, &mut copy), Fmi2Status::Ok);
            // A refused call with no logger.
            assert_eq!(fmi2DoStep(c, 99.0, 1e-4, 1), Fmi2Status::Error);
            assert_eq!(fmi2Terminate(c), Fmi2Status::Ok);
            fmi2FreeInstance(c);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    println!("{iterations} lifecycles done");
}
