//! The FMI 2.0 Co-Simulation layer: the C ABI, the instance state machine, the logger, FMU
//! states, the modelDescription.xml writer and the OSP model description of the ports. No physics in here: it drives a `Component`.

pub mod calls;
pub mod exports;
pub mod fmu_state;
pub mod host;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod osp_model_description;
pub mod types;
