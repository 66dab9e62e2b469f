//! The FMI 2.0 Co-Simulation layer: the C ABI, the instance state machine, the logger, FMU
//! states and the modelDescription.xml writer. No physics in here: it drives a `Component`.

pub mod calls;
pub mod exports;
pub mod fmu_state;
pub mod host;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod types;
