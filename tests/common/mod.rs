//! Helpers shared by the integration tests.
#![allow(dead_code)]

use geartrain::error::Error;
use geartrain::model::Model;
use geartrain::simulation::Simulation;
use geartrain::train::Train;
use nalgebra::{DMatrix, DVector};

/// Vibration energy about the equilibrium u_eq: 1/2 u'^T M u' + 1/2 (u - u_eq)^T K (u - u_eq).
pub fn vibration_energy(sim: &Simulation, k: &DMatrix<f64>, u_eq: &DVector<f64>) -> f64 {
    let n = sim.assembly().dimension();
    let (u, du) = sim.state().split_at(n);
    let d = DVector::from_column_slice(u) - u_eq;
    let du = DVector::from_column_slice(du);
    0.5 * du.component_mul(&sim.assembly().mass).dot(&du) + 0.5 * d.dot(&(k * &d))
}

/// The resolved model of a gear-train file without tables.
pub fn model(train: &Train) -> Result<Model, Error> {
    Model::from_train(train, &train.name, None)
}

/// The simulation of a gear-train file without tables, not yet initialised.
pub fn simulation(train: &Train) -> Result<Simulation, Error> {
    Simulation::new(&model(train)?)
}

/// A gear-train file's text parsed, and refused as the FMU refuses it: resolved and assembled.
pub fn parse(text: &str, origin: &str) -> Result<Train, Error> {
    let train = Train::parse(text, origin)?;
    Simulation::new(&Model::from_train(&train, origin, None)?)?;
    Ok(train)
}

/// The position of a gear of the file (the model keeps the file's gears first, in order).
pub fn gear_index(train: &Train, name: &str) -> usize {
    train.gears.iter().position(|g| g.name == name).unwrap_or_else(|| panic!("no gear '{name}'"))
}

pub fn mesh_index(train: &Train, name: &str) -> usize {
    train.meshes.iter().position(|m| m.name == name).unwrap_or_else(|| panic!("no mesh '{name}'"))
}
