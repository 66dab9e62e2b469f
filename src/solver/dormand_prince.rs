//! Dormand-Prince 5(4) with FSAL and a PI step-size controller (Hairer, Norsett, Wanner,
//! "Solving ODEs I", sec. II.4-II.5: the DOPRI5 coefficients and controller constants).

use super::{History, Integrator, OdeSystem, SolverError};

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// Fifth-order solution minus the embedded fourth-order one.
const E: [f64; 7] = [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const ALPHA: f64 = 0.2 - 0.75 * BETA;

/// Growth per step that counts as stable: over a million steps it multiplies round-off by e^10,
/// which leaves it at round-off (a mode without damping keeps within it up to h omega = 1.0).
const STABILITY_SLACK: f64 = 1e-5;

/// The largest step at which every mode (natural frequency omega, rad/s, and damping ratio
/// zeta, eigenvalues omega (-zeta +- i sqrt(1 - zeta^2))) stays inside the stability region
/// |R(h lambda)| <= 1 of the method, R(z) = sum_k<=5 z^k / k! + z^6 / 600 (Hairer, Norsett,
/// Wanner, "Solving ODEs I", sec. II.4; with FSAL the sixth power is the last stage's).
/// Beyond it a mode grows from round-off until the error control holds it in a limit cycle.
pub fn stable_step(modes: impl Iterator<Item = (f64, f64)>) -> f64 {
    let growth = |z: nalgebra::Complex<f64>| {
        let mut term = nalgebra::Complex::new(1.0, 0.0);
        let mut sum = term;
        for k in 1..=5 {
            term *= z / k as f64;
            sum += term;
        }
        (sum + z.powi(6) / 600.0).norm()
    };
    modes
        .filter(|&(omega, _)| omega > 0.0)
        .map(|(omega, zeta)| {
            let zeta = zeta.clamp(0.0, 1.0);
            let direction = nalgebra::Complex::new(-zeta, (1.0 - zeta * zeta).sqrt());
            // The first h omega, in steps of 0.01, beyond which R leaves the region.
            let reach = (1..=400).map(|i| 0.01 * i as f64).take_while(|&y| growth(direction * y) <= 1.0 + STABILITY_SLACK).last().unwrap_or(0.01);
            reach / omega
        })
        .fold(f64::INFINITY, f64::min)
}

/// Error-controlled explicit Runge-Kutta of order 5; the step follows the dynamics (highest
/// excited frequency) and never exceeds `max_step`, which the caller sets from the mesh
/// frequencies.
#[derive(Debug, Clone)]
pub struct DormandPrince {
    pub rtol: f64,
    pub max_step: f64,
    /// The next step size, the last error and the counts.
    record: History,
    k: Vec<Vec<f64>>,
    stage: Vec<f64>,
    fsal_valid: bool,
}

impl DormandPrince {
    pub fn new(rtol: f64, max_step: f64) -> DormandPrince {
        DormandPrince { rtol, max_step, record: History::new(), k: Vec::new(), stage: Vec::new(), fsal_valid: false }
    }

    /// The step-size history, for saving a state; the FSAL derivative is recomputed after
    /// `set_history`, which gives the same numbers.
    pub fn history(&self) -> History {
        self.record
    }

    pub fn set_history(&mut self, history: History) {
        self.record = history;
        self.fsal_valid = false;
    }

    /// Forget the step history (after the state was changed from outside).
    pub fn restart(&mut self) {
        self.fsal_valid = false;
        self.record.restart();
    }
}

/// stage = y + h sum_j a_j k_j in one pass over the state (the Dormand-Prince stages have at
/// most five nonzero a_j).
fn stage_state(stage: &mut [f64], y: &[f64], k: &[Vec<f64>], a: &[f64], h: f64) {
    let mut terms: [(&[f64], f64); 5] = [(&[], 0.0); 5];
    let mut count = 0;
    for (kj, &aj) in k.iter().zip(a) {
        if aj != 0.0 {
            terms[count] = (kj, h * aj);
            count += 1;
        }
    }
    let n = stage.len();
    let [(k0, c0), (k1, c1), (k2, c2), (k3, c3), (k4, c4)] = terms;
    let (stage, y) = (&mut stage[..n], &y[..n]);
    match count {
        1 => (0..n).for_each(|i| stage[i] = y[i] + c0 * k0[i]),
        2 => (0..n).for_each(|i| stage[i] = y[i] + c0 * k0[i] + c1 * k1[i]),
        3 => (0..n).for_each(|i| stage[i] = y[i] + c0 * k0[i] + c1 * k1[i] + c2 * k2[i]),
        4 => (0..n).for_each(|i| stage[i] = y[i] + c0 * k0[i] + c1 * k1[i] + c2 * k2[i] + c3 * k3[i]),
        _ => (0..n).for_each(|i| stage[i] = y[i] + c0 * k0[i] + c1 * k1[i] + c2 * k2[i] + c3 * k3[i] + c4 * k4[i]),
    }
}

impl Integrator for DormandPrince {
    fn advance(
        &mut self,
        system: &dyn OdeSystem,
        mut t: f64,
        y: &mut [f64],
        t_end: f64,
        observe: &mut dyn FnMut(f64, &[f64]) -> bool,
    ) -> Result<(), SolverError> {
        let n = system.dimension();
        if self.k.len() != 7 || self.k[0].len() != n {
            self.k = vec![vec![0.0; n]; 7];
            self.stage = vec![0.0; n];
            self.fsal_valid = false;
        }
        if !self.fsal_valid {
            system.derivative(t, y, &mut self.k[0]);
            self.fsal_valid = true;
        }
        let scale = system.error_scale();
        let controlled = system.controlled();
        let mut h = match self.record.next_step {
            Some(h) => h.min(self.max_step),
            None => super::initial_step(system, y, &self.k[0], t_end - t, self.max_step),
        };
        while t < t_end {
            let last = t + 1.01 * h >= t_end;
            let h_try = if last { t_end - t } else { h };
            for s in 1..7 {
                let (done, rest) = self.k.split_at_mut(s);
                // The quadratures feed no derivative: the solution (the last stage) needs them, the
                // stages before do not.
                let formed = if s == 6 { n } else { controlled };
                stage_state(&mut self.stage[..formed], &y[..formed], done, &A[s][..s], h_try);
                system.derivative(t + C[s] * h_try, &self.stage, &mut rest[0]);
            }
            // The last stage is the fifth-order solution, and its derivative k[6] (FSAL).
            let y_new = &self.stage;
            let mut err = 0.0;
            let [k0, _, k2, k3, k4, k5, k6] = &self.k[..] else { unreachable!("seven stages") };
            for i in 0..controlled {
                let e = E[0] * k0[i] + E[2] * k2[i] + E[3] * k3[i] + E[4] * k4[i] + E[5] * k5[i] + E[6] * k6[i];
                let sc = self.rtol * (scale[i] + y[i].abs().max(y_new[i].abs()));
                err += (h_try * e / sc).powi(2);
            }
            let err = (err / controlled as f64).sqrt();
            if !err.is_finite() || y_new.iter().any(|v| !v.is_finite()) {
                return Err(SolverError::NonFinite { time: t });
            }
            if err <= 1.0 {
                let fac = (SAFETY * err.max(1e-10).powf(-ALPHA) * self.record.last_error.powf(BETA)).clamp(FAC_MIN, FAC_MAX);
                self.record.last_error = err.max(super::ERROR_FLOOR);
                t = if last { t_end } else { t + h_try };
                y.copy_from_slice(y_new);
                self.k.swap(0, 6);
                self.record.steps += 1;
                if !observe(t, y) {
                    self.fsal_valid = false;
                    return Err(SolverError::Stopped { time: t });
                }
                if !last || h_try >= h {
                    h = (h_try * fac).min(self.max_step);
                }
            } else {
                let fac = (SAFETY * err.powf(-ALPHA)).clamp(FAC_MIN, 1.0);
                h = h_try * fac;
                self.record.rejected += 1;
                if let Some(refusal) = super::collapsed(t, h, err) {
                    return Err(refusal);
                }
            }
        }
        self.record.next_step = Some(h);
        Ok(())
    }
}
