//! Time integration: one trait for first-order systems y' = f(t, y), and the integrators.

mod dormand_prince;

pub use dormand_prince::DormandPrince;

/// A first-order system y' = f(t, y).
pub trait OdeSystem {
    fn dimension(&self) -> usize;
    fn derivative(&self, t: f64, y: &[f64], dy: &mut [f64]);
    /// Error weight of each component: the integrator controls |err_i| / (atol_i + rtol |y_i|)
    /// with atol_i = rtol * scale_i.
    fn error_scale(&self) -> &[f64];
}

#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The state or its derivative became non-finite, the step size collapsed, or the
    /// observer stopped a run that grows without bound.
    Diverged { time: f64, reason: String },
    /// The inputs or the model do not allow a step at all.
    Refused(String),
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::Diverged { time, reason } => write!(f, "integration failed at t = {time} s: {reason}"),
            SolverError::Refused(reason) => write!(f, "{reason}"),
        }
    }
}

/// An integrator that advances a system from t to t_end, calling `observe(t, y)` after every
/// accepted internal step (for the statistics over a communication step); `observe` returns
/// false to stop the run, which then ends in `SolverError::Diverged` at that time.
pub trait Integrator {
    fn advance(&mut self, system: &dyn OdeSystem, t: f64, y: &mut [f64], t_end: f64, observe: &mut dyn FnMut(f64, &[f64]) -> bool) -> Result<(), SolverError>;

    /// Accepted internal steps since construction.
    fn steps(&self) -> u64;
    /// Rejected (repeated with a shorter step) internal steps since construction.
    fn rejected_steps(&self) -> u64;
}
