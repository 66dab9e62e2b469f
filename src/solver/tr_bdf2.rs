//! TR-BDF2: a trapezoidal stage to t + gamma h, then a BDF2 stage to t + h, both implicit
//! with the one Newton matrix I - d h J (d = gamma / 2, gamma = 2 - sqrt 2). Second order,
//! L-stable: modes far above the step's resolution are damped instead of limiting the step,
//! so stiff bearings cost no steps. Error from the embedded third-order weights, filtered
//! through (I - d h J)^-1 so that stiff components do not inflate it (Hosea and Shampine,
//! "Analysis and implementation of TR-BDF2", Appl. Numer. Math. 20, 1996).
//!
//! Written as the three-stage ESDIRK c = (0, gamma, 1), A = ((0), (d, d), (w, w, d)),
//! b = (w, w, d), b^ = ((1 - w) / 3, (3 w + 1) / 3, d / 3), w = (1 - d) / 2 (its order
//! conditions are checked in the tests). The Jacobian J = df/dy is taken by finite differences
//! at the first step after `restart` and again whenever Newton stalls; between those the
//! Newton iteration is the modified one.

use super::{History, Integrator, OdeSystem, SolverError};
use nalgebra::{DMatrix, DVector};

const GAMMA: f64 = 2.0 - std::f64::consts::SQRT_2;
const D: f64 = GAMMA / 2.0;
const W: f64 = (1.0 - D) / 2.0;
/// Weights of the embedded third-order solution.
const B_HAT: [f64; 3] = [(1.0 - W) / 3.0, (3.0 * W + 1.0) / 3.0, D / 3.0];
const B: [f64; 3] = [W, W, D];
const NEWTON_ITERATIONS: usize = 6;
/// Newton stops when the scaled correction is below this fraction of the tolerance.
const NEWTON_TOLERANCE: f64 = 0.01;

#[derive(Debug, Clone)]
pub struct TrBdf2 {
    pub rtol: f64,
    pub max_step: f64,
    h: Option<f64>,
    steps: u64,
    rejected: u64,
    jacobian: Option<DMatrix<f64>>,
    /// LU of I - d h J and the h it was formed with.
    newton: Option<(f64, nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>)>,
    f0: Vec<f64>,
    f0_valid: bool,
}

impl TrBdf2 {
    pub fn new(rtol: f64, max_step: f64) -> TrBdf2 {
        TrBdf2 { rtol, max_step, h: None, steps: 0, rejected: 0, jacobian: None, newton: None, f0: Vec::new(), f0_valid: false }
    }

    /// The step-size history, for saving a state.
    pub fn history(&self) -> History {
        History { next_step: self.h, last_error: 0.0, steps: self.steps, rejected: self.rejected }
    }

    pub fn set_history(&mut self, history: History) {
        self.h = history.next_step;
        self.steps = history.steps;
        self.rejected = history.rejected;
        self.restart();
    }

    /// Forget the derivative and the Jacobian (after the state or the inputs changed).
    pub fn restart(&mut self) {
        self.f0_valid = false;
        self.jacobian = None;
        self.newton = None;
    }

    /// Forget the derivative only (the system changed its right-hand side, not its Jacobian
    /// much: a stiffness level switched, a communication step ended).
    pub fn new_segment(&mut self) {
        self.f0_valid = false;
    }

    /// Error weights rtol (scale_i + |y_i|) of the controlled components.
    fn weights(system: &dyn OdeSystem, rtol: f64, y: &[f64]) -> Vec<f64> {
        system.error_scale().iter().zip(y).take(system.controlled()).map(|(s, v)| rtol * (s + v.abs())).collect()
    }

    fn jacobian(system: &dyn OdeSystem, t: f64, y: &[f64], f: &[f64]) -> DMatrix<f64> {
        let n = y.len();
        let scale = system.error_scale();
        let mut j = DMatrix::zeros(n, n);
        let mut shifted = y.to_vec();
        let mut df = vec![0.0; n];
        // The quadratures feed no derivative: their columns are zero.
        for c in 0..system.controlled() {
            let delta = 1e-7 * (y[c].abs() + scale[c]).max(1e-300);
            shifted[c] = y[c] + delta;
            system.derivative(t, &shifted, &mut df);
            for r in 0..n {
                j[(r, c)] = (df[r] - f[r]) / delta;
            }
            shifted[c] = y[c];
        }
        j
    }

    /// Solves z = base + d h f(t, z) by modified Newton from the guess in z; None if it stalls.
    #[allow(clippy::too_many_arguments)]
    fn stage(&self, system: &dyn OdeSystem, t: f64, h: f64, base: &[f64], z: &mut [f64], fz: &mut [f64], weight: &[f64]) -> Option<()> {
        let (_, lu) = self.newton.as_ref().expect("formed before the stages");
        let n = z.len();
        let mut correction = DVector::zeros(n);
        for _ in 0..NEWTON_ITERATIONS {
            system.derivative(t, z, fz);
            for i in 0..n {
                correction[i] = base[i] + D * h * fz[i] - z[i];
            }
            if !lu.solve_mut(&mut correction) {
                return None;
            }
            let mut size = 0.0;
            for i in 0..n {
                z[i] += correction[i];
            }
            for (c, w) in correction.iter().zip(weight) {
                size += (c / w).powi(2);
            }
            if !z.iter().all(|v| v.is_finite()) {
                return None;
            }
            if (size / weight.len() as f64).sqrt() < NEWTON_TOLERANCE {
                system.derivative(t, z, fz);
                return Some(());
            }
        }
        None
    }
}

impl Integrator for TrBdf2 {
    fn advance(
        &mut self,
        system: &dyn OdeSystem,
        mut t: f64,
        y: &mut [f64],
        t_end: f64,
        observe: &mut dyn FnMut(f64, &[f64]) -> bool,
    ) -> Result<(), SolverError> {
        let n = system.dimension();
        if self.f0.len() != n {
            self.f0 = vec![0.0; n];
            self.restart();
        }
        if !self.f0_valid {
            system.derivative(t, y, &mut self.f0);
            self.f0_valid = true;
        }
        let mut h = self.h.unwrap_or(1e-3 * (t_end - t)).min(self.max_step);
        let (mut z, mut fz, mut y1, mut f1, mut base) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut refreshed = false;
        while t < t_end {
            let last = t + 1.01 * h >= t_end;
            let h_try = if last { t_end - t } else { h };
            if self.jacobian.is_none() {
                self.jacobian = Some(Self::jacobian(system, t, y, &self.f0));
                self.newton = None;
                refreshed = true;
            }
            if self.newton.as_ref().is_none_or(|(hn, _)| *hn != h_try) {
                let j = self.jacobian.as_ref().expect("just formed");
                let matrix = DMatrix::identity(n, n) - j * (D * h_try);
                self.newton = Some((h_try, matrix.lu()));
            }
            let weight = Self::weights(system, self.rtol, y);
            // Trapezoidal stage to t + gamma h: z = y + d h (f0 + f(z)).
            for i in 0..n {
                base[i] = y[i] + D * h_try * self.f0[i];
                z[i] = y[i] + GAMMA * h_try * self.f0[i];
            }
            let converged = self.stage(system, t + GAMMA * h_try, h_try, &base, &mut z, &mut fz, &weight).and_then(|_| {
                // BDF2 stage to t + h: y1 = y + h (w f0 + w f(z) + d f(y1)).
                for i in 0..n {
                    base[i] = y[i] + W * h_try * (self.f0[i] + fz[i]);
                    y1[i] = z[i] + (1.0 - GAMMA) * h_try * fz[i];
                }
                self.stage(system, t + h_try, h_try, &base, &mut y1, &mut f1, &weight)
            });
            if converged.is_none() {
                self.rejected += 1;
                if !refreshed {
                    // A stale Jacobian: take it again at this state and retry the step.
                    self.jacobian = None;
                    continue;
                }
                h = 0.25 * h_try;
                if h < 1e-14 * t.abs().max(1.0) {
                    return Err(SolverError::NewtonFails { time: t });
                }
                continue;
            }
            // Error: h (b - b^) . (f0, f(z), f(y1)), filtered through (I - d h J)^-1.
            let (_, lu) = self.newton.as_ref().expect("formed above");
            let estimate = DVector::from_fn(n, |i, _| h_try * ((B[0] - B_HAT[0]) * self.f0[i] + (B[1] - B_HAT[1]) * fz[i] + (B[2] - B_HAT[2]) * f1[i]));
            let filtered = lu.solve(&estimate).unwrap_or(estimate);
            let err = (filtered.iter().zip(&weight).map(|(e, w)| (e / w).powi(2)).sum::<f64>() / weight.len() as f64).sqrt();
            if !err.is_finite() {
                return Err(SolverError::NonFinite { time: t });
            }
            let factor = (0.9 * err.max(1e-10).powf(-1.0 / 3.0)).clamp(0.2, 5.0);
            if err <= 1.0 {
                t = if last { t_end } else { t + h_try };
                y.copy_from_slice(&y1);
                self.f0.copy_from_slice(&f1);
                self.steps += 1;
                refreshed = false;
                if !observe(t, y) {
                    self.f0_valid = false;
                    return Err(SolverError::Stopped { time: t });
                }
                if !last || h_try >= h {
                    h = (h_try * factor).min(self.max_step);
                }
            } else {
                self.rejected += 1;
                h = h_try * factor.min(1.0);
                if let Some(refusal) = super::collapsed(t, h, err) {
                    return Err(refusal);
                }
            }
        }
        self.h = Some(h);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tableau_meets_the_order_conditions() {
        let c = [0.0, GAMMA, 1.0];
        let a = [[0.0, 0.0, 0.0], [D, D, 0.0], [W, W, D]];
        for (i, row) in a.iter().enumerate() {
            assert!((row.iter().sum::<f64>() - c[i]).abs() < 1e-15, "row sum {i}");
        }
        let dot = |w: &[f64; 3], v: [f64; 3]| w.iter().zip(v).map(|(a, b)| a * b).sum::<f64>();
        // Second order for b, third for b^.
        assert!((dot(&B, [1.0; 3]) - 1.0).abs() < 1e-15);
        assert!((dot(&B, c) - 0.5).abs() < 1e-15);
        assert!((dot(&B_HAT, [1.0; 3]) - 1.0).abs() < 1e-15);
        assert!((dot(&B_HAT, c) - 0.5).abs() < 1e-15);
        assert!((dot(&B_HAT, [0.0, GAMMA * GAMMA, 1.0]) - 1.0 / 3.0).abs() < 1e-15);
        let ac = [0.0, D * GAMMA, W * GAMMA + D];
        assert!((dot(&B_HAT, ac) - 1.0 / 6.0).abs() < 1e-15);
    }
}
