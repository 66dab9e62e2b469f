//! Helpers shared by the integration tests.

use geartrain::simulation::Simulation;
use nalgebra::{DMatrix, DVector};

/// Vibration energy about the equilibrium u_eq: 1/2 u'^T M u' + 1/2 (u - u_eq)^T K (u - u_eq).
pub fn vibration_energy(sim: &Simulation, k: &DMatrix<f64>, u_eq: &DVector<f64>) -> f64 {
    let n = sim.assembly.dimension();
    let (u, du) = sim.state().split_at(n);
    let d = DVector::from_column_slice(u) - u_eq;
    let du = DVector::from_column_slice(du);
    0.5 * du.component_mul(&sim.assembly.mass).dot(&du) + 0.5 * d.dot(&(k * &d))
}
