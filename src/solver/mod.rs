//! Time integration: one trait for first-order systems y' = f(t, y), and the integrators.

mod dormand_prince;
mod tr_bdf2;

pub use dormand_prince::DormandPrince;
pub use tr_bdf2::TrBdf2;

/// The integration methods a train can pick (`[solver] method`, FMU parameter `solver.method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Explicit, fifth order, error-controlled: the default, fastest where the step is set by
    /// the mesh excitation.
    #[default]
    DormandPrince,
    /// Implicit, second order, L-stable, error-controlled: for trains whose stiffest modes
    /// (very stiff bearings on light bodies) would otherwise set the step.
    TrBdf2,
}

impl Method {
    /// The number of the method at the FMU interface.
    pub fn number(self) -> f64 {
        match self {
            Method::DormandPrince => 1.0,
            Method::TrBdf2 => 2.0,
        }
    }

    pub fn from_number(value: f64) -> Option<Method> {
        match value {
            1.0 => Some(Method::DormandPrince),
            2.0 => Some(Method::TrBdf2),
            _ => None,
        }
    }
}

/// The integrator of a running model: one of the methods, with what the simulation needs of
/// both (step limit, restarts, the history an FMU state saves).
#[derive(Debug, Clone)]
pub enum Solver {
    DormandPrince(DormandPrince),
    TrBdf2(TrBdf2),
}

impl Solver {
    pub fn new(method: Method, rtol: f64) -> Solver {
        match method {
            Method::DormandPrince => Solver::DormandPrince(DormandPrince::new(rtol, f64::INFINITY)),
            Method::TrBdf2 => Solver::TrBdf2(TrBdf2::new(rtol, f64::INFINITY)),
        }
    }

    /// Whether the step must resolve the highest natural frequency (explicit methods).
    pub fn resolves_every_mode(&self) -> bool {
        matches!(self, Solver::DormandPrince(_))
    }

    pub fn set_max_step(&mut self, h: f64) {
        match self {
            Solver::DormandPrince(s) => s.max_step = h,
            Solver::TrBdf2(s) => s.max_step = h,
        }
    }

    /// The state changed from outside (a new communication step, an input jump): forget
    /// everything derived from the old one.
    pub fn restart(&mut self) {
        match self {
            Solver::DormandPrince(s) => s.restart(),
            Solver::TrBdf2(s) => s.restart(),
        }
    }

    /// A new integration segment within a step (after a stiffness jump).
    pub fn new_segment(&mut self) {
        match self {
            Solver::DormandPrince(s) => s.restart(),
            Solver::TrBdf2(s) => s.new_segment(),
        }
    }

    pub fn history(&self) -> [f64; 3] {
        match self {
            Solver::DormandPrince(s) => s.history(),
            Solver::TrBdf2(s) => s.history(),
        }
    }

    pub fn set_history(&mut self, history: [f64; 3]) {
        match self {
            Solver::DormandPrince(s) => s.set_history(history),
            Solver::TrBdf2(s) => s.set_history(history),
        }
    }
}

impl Integrator for Solver {
    fn advance(&mut self, system: &dyn OdeSystem, t: f64, y: &mut [f64], t_end: f64, observe: &mut dyn FnMut(f64, &[f64]) -> bool) -> Result<(), SolverError> {
        match self {
            Solver::DormandPrince(s) => s.advance(system, t, y, t_end, observe),
            Solver::TrBdf2(s) => s.advance(system, t, y, t_end, observe),
        }
    }

    fn steps(&self) -> u64 {
        match self {
            Solver::DormandPrince(s) => s.steps(),
            Solver::TrBdf2(s) => s.steps(),
        }
    }

    fn rejected_steps(&self) -> u64 {
        match self {
            Solver::DormandPrince(s) => s.rejected_steps(),
            Solver::TrBdf2(s) => s.rejected_steps(),
        }
    }
}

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

/// The end of a run the observer stopped (its response grows without bound).
fn stopped(t: f64) -> SolverError {
    SolverError::Diverged { time: t, reason: "stopped: the response grows without bound".into() }
}

/// The refusal of a step size that shrank to nothing (the dynamics or the tolerance are out of
/// reach); None while the step is still usable.
fn collapsed(t: f64, h: f64, err: f64) -> Option<SolverError> {
    (h < 1e-14 * t.abs().max(1.0)).then(|| SolverError::Diverged { time: t, reason: format!("the step size collapsed to {h:e} s (error estimate {err:e})") })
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
