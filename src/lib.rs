// Numerical kernels index several arrays with one loop variable.
#![allow(clippy::needless_range_loop)]

//! Gear-train dynamics as an FMI 2.0 Co-Simulation FMU. A gear-train file travels:
//!
//! - `train`: the file's schema (serde), the built-in presets, tables and angle expressions;
//! - `model`: the file resolved into a validated, typed model in SI units; its parameters, each
//!   described once (`model::parameters`);
//! - `physics`: geometry, the kinds of mesh, mesh excitation, kinematics, the assembly of the
//!   equations of motion, modal analysis;
//! - `solver`: time integration and the driver across discontinuities;
//! - `simulation`: the fixed equations of a parameter set and the state of a run;
//! - `signals`: statistics over a communication step, load sharing;
//! - `interface`: the FMU's variable table, the one source of the XML and the dispatch;
//! - `component`: the model behind the FMU interface, addressed by value reference;
//! - `fmi2`: the C ABI, the instance state machine and the modelDescription.xml writer.

pub mod component;
pub mod error;
pub mod fmi2;
pub mod interface;
pub mod model;
pub mod physics;
pub mod signals;
pub mod simulation;
pub mod snapshot;
pub mod solver;
pub mod train;
pub mod units;
