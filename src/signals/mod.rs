//! Derived outputs that need more than the current state.

use crate::physics::dynamics::MeshState;
use crate::snapshot::{Numbers, Pass};

/// Statistics of one mesh over the last communication step, sampled at every accepted
/// internal step (so that a master stepping at 1 ms still sees kHz mesh dynamics: README, Interface, `<mesh>.dte_rms`, `.dte_pp`, `.force_max`).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StepStatistics {
    t_last: f64,
    dte_last: f64,
    t_start: f64,
    dte_min: f64,
    dte_max: f64,
    /// Integral of dte^2 dt by the trapezoidal rule.
    dte_square_integral: f64,
    force_last: f64,
    force_integral: f64,
    force_max: f64,
    /// The misalignment a tilting flanks mesh's gears add, m, and its integral over the step.
    misalignment_last: f64,
    misalignment_integral: f64,
}

impl Numbers for StepStatistics {
    fn each_number(&mut self, pass: &mut dyn Pass) -> crate::error::Result<()> {
        let StepStatistics {
            t_last,
            dte_last,
            t_start,
            dte_min,
            dte_max,
            dte_square_integral,
            force_last,
            force_integral,
            force_max,
            misalignment_last,
            misalignment_integral,
        } = self;
        for x in
            [t_last, dte_last, t_start, dte_min, dte_max, dte_square_integral, force_last, force_integral, force_max, misalignment_last, misalignment_integral]
        {
            pass.number(x)?;
        }
        Ok(())
    }
}

impl StepStatistics {
    /// Starts a step at the mesh's state and the misalignment its gears' tilts add, m.
    pub fn start(&mut self, t: f64, s: &MeshState, misalignment: f64) {
        *self = StepStatistics {
            t_last: t,
            dte_last: s.dte,
            t_start: t,
            dte_min: s.dte,
            dte_max: s.dte,
            dte_square_integral: 0.0,
            force_last: s.force,
            force_integral: 0.0,
            force_max: s.force,
            misalignment_last: misalignment,
            misalignment_integral: 0.0,
        };
    }

    pub fn add(&mut self, t: f64, s: &MeshState, misalignment: f64) {
        let dt = t - self.t_last;
        self.dte_square_integral += 0.5 * dt * (self.dte_last * self.dte_last + s.dte * s.dte);
        self.force_integral += 0.5 * dt * (self.force_last + s.force);
        self.force_last = s.force;
        self.misalignment_integral += 0.5 * dt * (self.misalignment_last + misalignment);
        self.misalignment_last = misalignment;
        self.t_last = t;
        self.dte_last = s.dte;
        self.dte_min = self.dte_min.min(s.dte);
        self.dte_max = self.dte_max.max(s.dte);
        self.force_max = self.force_max.max(s.force);
    }

    /// RMS of the dynamic TE over the step (the current value before any step).
    pub fn dte_rms(&self) -> f64 {
        let span = self.t_last - self.t_start;
        if span > 0.0 {
            (self.dte_square_integral / span).sqrt()
        } else {
            self.dte_last.abs()
        }
    }

    pub fn dte_peak_to_peak(&self) -> f64 {
        self.dte_max - self.dte_min
    }

    pub fn force_max(&self) -> f64 {
        self.force_max
    }

    /// Mean tooth force over the step (the current force before any step).
    pub fn force_mean(&self) -> f64 {
        self.mean(self.force_integral, self.force_last)
    }

    /// The mean misalignment a tilting flanks mesh's gears added over the step, m.
    pub fn misalignment_mean(&self) -> f64 {
        self.mean(self.misalignment_integral, self.misalignment_last)
    }

    fn mean(&self, integral: f64, last: f64) -> f64 {
        let span = self.t_last - self.t_start;
        if span > 0.0 {
            integral / span
        } else {
            last
        }
    }
}

/// The load sharing of one stage ([Double-input split n.d.] eq. 10-12): over each tooth period the largest
/// force of every mesh P_k,max; b = N max_k(P_k,max) / sum_k P_k,max; Omega = max over periods.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadSharing {
    /// Mesh indices of the stage; the first one's phase counts the tooth periods.
    pub meshes: Vec<usize>,
    period: f64,
    period_max: Vec<f64>,
    last_period: f64,
    omega: f64,
}

impl Numbers for LoadSharing {
    fn each_number(&mut self, pass: &mut dyn Pass) -> crate::error::Result<()> {
        for x in [&mut self.period, &mut self.last_period, &mut self.omega] {
            pass.number(x)?;
        }
        pass.numbers(&mut self.period_max)
    }
}

impl LoadSharing {
    pub fn new(meshes: Vec<usize>) -> LoadSharing {
        let n = meshes.len();
        LoadSharing { meshes, period: f64::NAN, period_max: vec![f64::NEG_INFINITY; n], last_period: 1.0, omega: 1.0 }
    }

    /// Becomes a copy of `other` in the memory it already holds.
    pub fn copy_from(&mut self, other: &LoadSharing) {
        let LoadSharing { meshes, period, period_max, last_period, omega } = other;
        self.meshes.clone_from(meshes);
        self.period_max.clone_from(period_max);
        (self.period, self.last_period, self.omega) = (*period, *last_period, *omega);
    }

    fn share(maxima: &[f64]) -> f64 {
        let total: f64 = maxima.iter().sum();
        let largest = maxima.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if total > 0.0 {
            maxima.len() as f64 * largest / total
        } else {
            1.0
        }
    }

    /// Starts from a static state: its forces give the first value.
    pub fn start(&mut self, states: &[MeshState]) {
        let forces: Vec<f64> = self.meshes.iter().map(|&m| states[m].force).collect();
        self.last_period = Self::share(&forces);
        self.omega = self.last_period;
        self.period = states[self.meshes[0]].phase.floor();
        self.period_max.iter_mut().for_each(|p| *p = f64::NEG_INFINITY);
    }

    pub fn add(&mut self, states: &[MeshState]) {
        let period = states[self.meshes[0]].phase.floor();
        if period != self.period {
            if self.period_max.iter().all(|p| p.is_finite()) {
                self.last_period = Self::share(&self.period_max);
                self.omega = self.omega.max(self.last_period);
            }
            self.period = period;
            self.period_max.iter_mut().for_each(|p| *p = f64::NEG_INFINITY);
        }
        for (max, &m) in self.period_max.iter_mut().zip(&self.meshes) {
            *max = max.max(states[m].force);
        }
    }

    pub fn coefficient(&self) -> f64 {
        self.omega
    }

    pub fn last_period(&self) -> f64 {
        self.last_period
    }
}
