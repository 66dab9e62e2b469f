//! Instantiate / initialize / step / free, and get / serialize / deserialize / free FMU states,
//! in a loop through the exported FMI functions; `cargo xtask test` runs it under valgrind to
//! show no leak and no invalid access.

use geartrain::fmi2::exports::*;
use geartrain::fmi2::host::{Host, Unpacked};
use geartrain::fmi2::types::*;

fn main() {
    let fmu = Unpacked::preset("GearPair");
    let iterations = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    for _ in 0..iterations {
        // No logger at all: the FMU must cope.
        let host = Host::new(&fmu, None);
        host.init();
        host.run(0.0, 5e-4, 1e-4);
        let c = host.c;
        // SAFETY: a live instance and state pointers this loop owns.
        unsafe {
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
            // A refused step and a refused call with no logger; after the error, terminate.
            assert_eq!(fmi2DoStep(c, 5e-4, 1e6, 1), Fmi2Status::Discard);
            assert_eq!(fmi2DoStep(c, 99.0, 1e-4, 1), Fmi2Status::Error);
            assert_eq!(fmi2Terminate(c), Fmi2Status::Ok);
        }
    }
    println!("{iterations} lifecycles done");
}
