//! Time integration: one trait for first-order systems y' = f(t, y), the integrators, and the
//! driver that integrates across the discontinuities of a system (`driver`).

mod dormand_prince;
pub mod driver;
mod imex;
mod linear_part;
mod tr_bdf2;

pub use dormand_prince::{stable_step, DormandPrince};
pub use imex::Imex;
pub use linear_part::{LinearPart, RankOne};
use std::sync::Arc;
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
    /// Implicit-explicit, fourth order, error-controlled (ARK4(3)6L[2]SA): the mean-stiffness
    /// system implicit, the mesh ripple, the transmission error and the ports explicit; for
    /// trains whose stiff modes, not their excitation, would set an explicit step.
    Imex,
}

impl Method {
    /// The number of the method at the FMU interface.
    pub fn number(self) -> f64 {
        match self {
            Method::DormandPrince => 1.0,
            Method::TrBdf2 => 2.0,
            Method::Imex => 3.0,
        }
    }

    pub fn from_number(value: f64) -> Option<Method> {
        match value {
            1.0 => Some(Method::DormandPrince),
            2.0 => Some(Method::TrBdf2),
            3.0 => Some(Method::Imex),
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
    Imex(Imex),
}

impl Solver {
    /// The integrator of `method`; `linear` is the system's constant linear part, which the
    /// implicit-explicit method takes implicitly (None: it has none).
    pub fn new(method: Method, rtol: f64, linear: Option<Arc<LinearPart>>) -> Solver {
        match method {
            Method::DormandPrince => Solver::DormandPrince(DormandPrince::new(rtol, f64::INFINITY)),
            Method::TrBdf2 => Solver::TrBdf2(TrBdf2::new(rtol, f64::INFINITY)),
            Method::Imex => Solver::Imex(Imex::new(rtol, f64::INFINITY, linear)),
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
            Solver::Imex(s) => s.max_step = h,
        }
    }

    /// The state changed from outside (a new communication step, an input jump): forget
    /// everything derived from the old one.
    pub fn restart(&mut self) {
        match self {
            Solver::DormandPrince(s) => s.restart(),
            Solver::TrBdf2(s) => s.restart(),
            Solver::Imex(s) => s.restart(),
        }
    }

    /// A new integration segment within a step (after a stiffness jump).
    pub fn new_segment(&mut self) {
        match self {
            Solver::DormandPrince(s) => s.restart(),
            Solver::TrBdf2(s) => s.new_segment(),
            Solver::Imex(s) => s.new_segment(),
        }
    }

    pub fn history(&self) -> History {
        match self {
            Solver::DormandPrince(s) => s.history(),
            Solver::TrBdf2(s) => s.history(),
            Solver::Imex(s) => s.history(),
        }
    }

    pub fn set_history(&mut self, history: History) {
        match self {
            Solver::DormandPrince(s) => s.set_history(history),
            Solver::TrBdf2(s) => s.set_history(history),
            Solver::Imex(s) => s.set_history(history),
        }
    }
}

impl Integrator for Solver {
    fn advance(&mut self, system: &dyn OdeSystem, t: f64, y: &mut [f64], t_end: f64, observe: &mut dyn FnMut(f64, &[f64]) -> bool) -> Result<(), SolverError> {
        match self {
            Solver::DormandPrince(s) => s.advance(system, t, y, t_end, observe),
            Solver::TrBdf2(s) => s.advance(system, t, y, t_end, observe),
            Solver::Imex(s) => s.advance(system, t, y, t_end, observe),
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
    /// The leading components the integrator controls the error of; those after are
    /// quadratures of them (integrals that no derivative depends on), integrated alike.
    fn controlled(&self) -> usize {
        self.dimension()
    }
}

/// What an integrator carries from one communication step to the next: the step size it
/// would take next, its last error norm and its step counts. An FMU state saves it.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct History {
    pub next_step: Option<f64>,
    pub last_error: f64,
    pub steps: u64,
    pub rejected: u64,
}

impl History {
    /// A fresh history: no step size yet, and the error a PI controller starts from.
    fn new() -> History {
        History { next_step: None, last_error: ERROR_FLOOR, steps: 0, rejected: 0 }
    }

    /// Forget the last error (the state was changed from outside); the counts stay.
    fn restart(&mut self) {
        self.last_error = ERROR_FLOOR;
    }
}

impl crate::snapshot::Numbers for History {
    /// Its step size (NaN: none yet), last error and counts as numbers.
    fn each_number(&mut self, pass: &mut dyn crate::snapshot::Pass) -> crate::error::Result<()> {
        let mut numbers = [self.next_step.unwrap_or(f64::NAN), self.last_error, self.steps as f64, self.rejected as f64];
        pass.numbers(&mut numbers)?;
        let [next_step, last_error, steps, rejected] = numbers;
        *self = History { next_step: (!next_step.is_nan()).then_some(next_step), last_error, steps: steps as u64, rejected: rejected as u64 };
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The state or its error estimate became non-finite.
    NonFinite { time: f64 },
    /// The step size shrank to nothing: the dynamics or the tolerance are out of reach.
    StepCollapsed { time: f64, step: f64, error: f64 },
    /// An implicit method's Newton iteration converged at no step size.
    NewtonFails { time: f64 },
    /// The observer stopped the run (it grows without bound).
    Stopped { time: f64 },
    /// More segments between events than the driver allows in one advance.
    TooManySegments { time: f64, limit: usize },
}

impl SolverError {
    pub fn time(&self) -> f64 {
        match *self {
            SolverError::NonFinite { time }
            | SolverError::StepCollapsed { time, .. }
            | SolverError::NewtonFails { time }
            | SolverError::Stopped { time }
            | SolverError::TooManySegments { time, .. } => time,
        }
    }
}

/// The smallest last error a PI controller remembers, and the one it starts from.
const ERROR_FLOOR: f64 = 1e-4;

/// A first step for an explicit start from y with derivative f0: a hundredth of the time the
/// derivative takes to move y by its own size ([Hairer et al. 1993], sec. II.4), within `max_step`
/// and `span`.
fn initial_step(system: &dyn OdeSystem, y: &[f64], f0: &[f64], span: f64, max_step: f64) -> f64 {
    let scale = &system.error_scale()[..system.controlled()];
    let norm = |x: &[f64]| (x.iter().zip(y).zip(scale).map(|((v, yi), s)| (v / (s + yi.abs())).powi(2)).sum::<f64>() / scale.len() as f64).sqrt();
    let d1 = norm(f0);
    let h = if d1 > 1e-300 { 0.01 * norm(y).max(1.0) / d1 } else { span };
    h.min(max_step).min(span)
}

/// The refusal of a step size that shrank to nothing; None while the step is still usable.
fn collapsed(t: f64, h: f64, err: f64) -> Option<SolverError> {
    (h < 1e-14 * t.abs().max(1.0)).then_some(SolverError::StepCollapsed { time: t, step: h, error: err })
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolverError::NonFinite { .. } => write!(f, "the state became non-finite"),
            SolverError::StepCollapsed { step, error, .. } => write!(f, "the step size collapsed to {step:e} s (error estimate {error:e})"),
            SolverError::NewtonFails { .. } => write!(f, "TR-BDF2: Newton does not converge at any step size"),
            SolverError::Stopped { .. } => write!(f, "stopped: the response grows without bound"),
            SolverError::TooManySegments { limit, .. } => write!(f, "over {limit} segments between discontinuities in one step"),
        }
    }
}

impl std::error::Error for SolverError {}

/// An integrator that advances a system from t to t_end, calling `observe(t, y)` after every
/// accepted internal step (for the statistics over a communication step); `observe` returns
/// false to stop the run, which then ends in `SolverError::Stopped` at that time.
pub trait Integrator {
    fn advance(&mut self, system: &dyn OdeSystem, t: f64, y: &mut [f64], t_end: f64, observe: &mut dyn FnMut(f64, &[f64]) -> bool) -> Result<(), SolverError>;
}
