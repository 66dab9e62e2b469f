//! ARK4(3)6L[2]SA, the additive Runge-Kutta pair of [Kennedy & Carpenter 2003]: fourth order with an embedded third, six stages; the constant linear part L of the
//! system (`LinearPart`: the mean-stiffness system, whose stiff modes limit an explicit step)
//! in its L-stable, stiffly accurate ESDIRK tableau, the rest f - L y in its explicit one. A
//! mode far above the step's resolution is then followed quasi-statically instead of setting
//! the step. The implicit stages are linear: (I - h gamma L) z = b, with S(h gamma) factored
//! once per step size (`StageFactor`). The steps of one `advance` divide its span equally, so
//! that a run of equal communication steps reuses a few factors.

use super::linear_part::{LinearPart, StageFactor};
use super::{History, Integrator, OdeSystem, SolverError};
use std::sync::Arc;

const GAMMA: f64 = 0.25;
const C: [f64; 6] = [0.0, 0.5, 83.0 / 250.0, 31.0 / 50.0, 17.0 / 20.0, 1.0];
/// The explicit tableau.
const AE: [[f64; 5]; 6] = [
    [0.0; 5],
    [0.5, 0.0, 0.0, 0.0, 0.0],
    [13861.0 / 62500.0, 6889.0 / 62500.0, 0.0, 0.0, 0.0],
    [-116923316275.0 / 2393684061468.0, -2731218467317.0 / 15368042101831.0, 9408046702089.0 / 11113171139209.0, 0.0, 0.0],
    [-451086348788.0 / 2902428689909.0, -2682348792572.0 / 7519795681897.0, 12662868775082.0 / 11960479115383.0, 3355817975965.0 / 11060851509271.0, 0.0],
    [647845179188.0 / 3216320057751.0, 73281519250.0 / 8382639484533.0, 552539513391.0 / 3454668386233.0, 3354512671639.0 / 8306763924573.0, 4040.0 / 17871.0],
];
/// The implicit tableau below its diagonal (which is GAMMA); its last row is B.
const AI: [[f64; 5]; 6] = [
    [0.0; 5],
    [0.25, 0.0, 0.0, 0.0, 0.0],
    [8611.0 / 62500.0, -1743.0 / 31250.0, 0.0, 0.0, 0.0],
    [5012029.0 / 34652500.0, -654441.0 / 2922500.0, 174375.0 / 388108.0, 0.0, 0.0],
    [15267082809.0 / 155376265600.0, -71443401.0 / 120774400.0, 730878875.0 / 902184768.0, 2285395.0 / 8070912.0, 0.0],
    [82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0],
];
const B: [f64; 6] = [82889.0 / 524892.0, 0.0, 15625.0 / 83664.0, 69875.0 / 102672.0, -2260.0 / 8211.0, 0.25];
const B_HAT: [f64; 6] = [4586570599.0 / 29645900160.0, 0.0, 178811875.0 / 945068544.0, 814220225.0 / 1159782912.0, -3700637.0 / 11593932.0, 61727.0 / 225920.0];
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 5.0;
/// PI control of an error of order h^4 (Gustafsson's controller, the usual 0.7/k and 0.4/k at k = 4).
const ALPHA: f64 = 0.7 / 4.0;
const BETA: f64 = 0.4 / 4.0;
/// Factors kept for reuse: a run of equal communication steps takes two or three step sizes.
const FACTORS: usize = 4;
/// Two step sizes closer than this, relatively, share a factor.
const SAME_STEP: f64 = 1e-10;

/// Equal steps over `span` of at most `h` each, their count taken from a geometric series
/// (ratio about 2^(1/4)): equal communication steps then meet a few step sizes again and again,
/// each with its factor. Returns the step and the count.
fn planned_steps(span: f64, h: f64) -> (f64, u64) {
    let needed = (span / h * (1.0 - 1e-12)).ceil().max(1.0);
    let mut count = 1.0f64;
    while count < needed {
        count = (count * 1.189).ceil();
    }
    (span / count, count as u64)
}

#[derive(Debug, Clone)]
pub struct Imex {
    pub rtol: f64,
    pub max_step: f64,
    linear: Option<Arc<LinearPart>>,
    /// The next step size, the last error and the counts.
    record: History,
    /// Per stage, f(z_i) and its linear part L z_i.
    f: Vec<Vec<f64>>,
    fi: Vec<Vec<f64>>,
    stage: Vec<f64>,
    base: Vec<f64>,
    work: Vec<f64>,
    f0_valid: bool,
    /// The factors of S(h gamma), with the turn each was last used in.
    factors: Vec<(StageFactor, u64)>,
    turn: u64,
}

impl Imex {
    /// The method with the linear part `linear` implicit (None: all explicit).
    pub fn new(rtol: f64, max_step: f64, linear: Option<Arc<LinearPart>>) -> Imex {
        Imex {
            rtol,
            max_step,
            linear,
            record: History::new(),
            f: Vec::new(),
            fi: Vec::new(),
            stage: Vec::new(),
            base: Vec::new(),
            work: Vec::new(),
            f0_valid: false,
            factors: Vec::new(),
            turn: 0,
        }
    }

    pub fn history(&self) -> History {
        self.record
    }

    pub fn set_history(&mut self, history: History) {
        self.record = history;
        self.f0_valid = false;
    }

    /// Forget the step history (after the state was changed from outside).
    pub fn restart(&mut self) {
        self.f0_valid = false;
        self.record.restart();
    }

    /// A new integration segment (the right-hand side changed its law): the first stage anew.
    pub fn new_segment(&mut self) {
        self.f0_valid = false;
    }

    /// The factor of S(h gamma), formed into the least recently used slot when none has it.
    fn factor(&mut self, linear: &LinearPart, h: f64) -> Option<usize> {
        self.turn += 1;
        let a = GAMMA * h;
        if let Some(i) = self.factors.iter().position(|(f, _)| (f.a - a).abs() <= SAME_STEP * a) {
            self.factors[i].1 = self.turn;
            return Some(i);
        }
        let slot = if self.factors.len() < FACTORS {
            self.factors.push((StageFactor::default(), 0));
            self.factors.len() - 1
        } else {
            (0..FACTORS).min_by_key(|&i| self.factors[i].1).expect("slots")
        };
        self.factors[slot].1 = self.turn;
        self.factors[slot].0.factor(linear, a).then_some(slot)
    }
}

impl Integrator for Imex {
    fn advance(
        &mut self,
        system: &dyn OdeSystem,
        mut t: f64,
        y: &mut [f64],
        t_end: f64,
        observe: &mut dyn FnMut(f64, &[f64]) -> bool,
    ) -> Result<(), SolverError> {
        let n = system.dimension();
        if self.f.len() != 6 || self.f[0].len() != n {
            self.f = vec![vec![0.0; n]; 6];
            self.fi = vec![vec![0.0; n]; 6];
            self.stage = vec![0.0; n];
            self.base = vec![0.0; n];
            self.f0_valid = false;
        }
        let linear = self.linear.clone();
        let states = linear.as_ref().map_or(0, |l| 2 * l.coordinates());
        assert!(states <= n, "the linear part has more states than the system");
        self.work.resize(states / 2, 0.0);
        let scale = system.error_scale();
        let controlled = system.controlled();
        if !self.f0_valid {
            system.derivative(t, y, &mut self.f[0]);
        }
        let mut h = match self.record.next_step {
            Some(h) => h.min(self.max_step),
            None => super::initial_step(system, y, &self.f[0], t_end - t, self.max_step),
        };
        // The span in equal steps of a planned count; the last one lands on t_end.
        let (mut h_try, mut left) = planned_steps(t_end - t, h);
        while t < t_end {
            if !self.f0_valid {
                system.derivative(t, y, &mut self.f[0]);
                self.f0_valid = true;
            }
            if left == 1 {
                h_try = t_end - t;
            }
            let factor = match &linear {
                Some(l) => {
                    l.apply(y, &mut self.fi[0]);
                    match self.factor(l, h_try) {
                        Some(i) => Some(i),
                        None => return Err(SolverError::NonFinite { time: t }),
                    }
                }
                None => None,
            };
            for s in 1..6 {
                // base = y + h sum_j<s (AE_sj (f_j - fi_j) + AI_sj fi_j); fi is nil after the states.
                self.base.copy_from_slice(y);
                for j in 0..s {
                    let (explicit, implicit) = (h_try * AE[s][j], h_try * (AI[s][j] - AE[s][j]));
                    for (b, f) in self.base.iter_mut().zip(&self.f[j]) {
                        *b += explicit * f;
                    }
                    for (b, f) in self.base[..states].iter_mut().zip(&self.fi[j][..states]) {
                        *b += implicit * f;
                    }
                }
                let a = GAMMA * h_try;
                match (&linear, factor) {
                    (Some(l), Some(slot)) => {
                        let (stage_factor, _) = &self.factors[slot];
                        stage_factor.solve(l, &self.base, &mut self.stage, &mut self.work);
                        self.stage[states..].copy_from_slice(&self.base[states..]);
                        // L z = (z - b) / (h gamma) where the stage is implicit.
                        let fi = &mut self.fi[s];
                        for i in 0..states {
                            fi[i] = (self.stage[i] - self.base[i]) / a;
                        }
                        fi[states..].iter_mut().for_each(|v| *v = 0.0);
                    }
                    _ => self.stage.copy_from_slice(&self.base),
                }
                system.derivative(t + C[s] * h_try, &self.stage, &mut self.f[s]);
            }
            // y + h sum b_i f_i: both tableaux share b, so the split cancels.
            let mut err = 0.0;
            for i in 0..n {
                let (mut step, mut estimate) = (0.0, 0.0);
                for s in 0..6 {
                    step += B[s] * self.f[s][i];
                    estimate += (B[s] - B_HAT[s]) * self.f[s][i];
                }
                self.stage[i] = y[i] + h_try * step;
                if i < controlled {
                    let sc = self.rtol * (scale[i] + y[i].abs().max(self.stage[i].abs()));
                    err += (h_try * estimate / sc).powi(2);
                }
            }
            let err = (err / controlled as f64).sqrt();
            if !err.is_finite() || self.stage.iter().any(|v| !v.is_finite()) {
                return Err(SolverError::NonFinite { time: t });
            }
            if err <= 1.0 {
                let fac = (SAFETY * err.max(1e-10).powf(-ALPHA) * self.record.last_error.powf(BETA)).clamp(FAC_MIN, FAC_MAX);
                self.record.last_error = err.max(super::ERROR_FLOOR);
                t = if left == 1 { t_end } else { t + h_try };
                left -= 1;
                y.copy_from_slice(&self.stage);
                self.f0_valid = false;
                self.record.steps += 1;
                if !observe(t, y) {
                    return Err(SolverError::Stopped { time: t });
                }
                // The next advance plans with it; this one keeps its steps, and their factor,
                // unless the steps may grow twice as long (a start from a cautious guess).
                h = (h_try * fac).min(self.max_step);
                if h >= 2.0 * h_try && left > 1 {
                    (h_try, left) = planned_steps(t_end - t, h);
                }
            } else {
                h = h_try * (SAFETY * err.powf(-0.25)).clamp(FAC_MIN, 1.0);
                self.record.rejected += 1;
                if let Some(refusal) = super::collapsed(t, h, err) {
                    return Err(refusal);
                }
                (h_try, left) = planned_steps(t_end - t, h);
            }
        }
        self.record.next_step = Some(h);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The order conditions to fourth order of both tableaux and their coupling, to third of the
    /// embedded weights (Kennedy and Carpenter 2003, sec. 2.1).
    #[test]
    fn the_tableaux_meet_the_order_conditions() {
        let ae = |i: usize, j: usize| if j < i { AE[i][j] } else { 0.0 };
        let ai = |i: usize, j: usize| {
            if j < i {
                AI[i][j]
            } else if i == j && i > 0 {
                GAMMA
            } else {
                0.0
            }
        };
        let tableaux: [&dyn Fn(usize, usize) -> f64; 2] = [&ae, &ai];
        for a in tableaux {
            for i in 0..6 {
                assert!(((0..6).map(|j| a(i, j)).sum::<f64>() - C[i]).abs() < 1e-14, "row sum {i}");
            }
        }
        let dot = |w: &[f64; 6], v: &dyn Fn(usize) -> f64| (0..6).map(|i| w[i] * v(i)).sum::<f64>();
        for (w, order) in [(&B, 4), (&B_HAT, 3)] {
            assert!((dot(w, &|_| 1.0) - 1.0).abs() < 1e-14);
            assert!((dot(w, &|i| C[i]) - 0.5).abs() < 1e-14);
            assert!((dot(w, &|i| C[i] * C[i]) - 1.0 / 3.0).abs() < 1e-14);
            for p in tableaux {
                assert!((dot(w, &|i| (0..6).map(|j| p(i, j) * C[j]).sum()) - 1.0 / 6.0).abs() < 1e-14);
            }
            if order == 4 {
                assert!((dot(w, &|i| C[i].powi(3)) - 0.25).abs() < 1e-14);
                for p in tableaux {
                    assert!((dot(w, &|i| C[i] * (0..6).map(|j| p(i, j) * C[j]).sum::<f64>()) - 1.0 / 8.0).abs() < 1e-14);
                    assert!((dot(w, &|i| (0..6).map(|j| p(i, j) * C[j] * C[j]).sum()) - 1.0 / 12.0).abs() < 1e-14);
                    for q in tableaux {
                        let pqc = |i: usize| (0..6).map(|j| p(i, j) * (0..6).map(|k| q(j, k) * C[k]).sum::<f64>()).sum::<f64>();
                        assert!((dot(w, &pqc) - 1.0 / 24.0).abs() < 1e-14);
                    }
                }
            }
        }
        // Stiffly accurate: the implicit tableau's last row is b.
        assert!((0..6).all(|j| (ai(5, j) - B[j]).abs() < 1e-15));
    }
}
