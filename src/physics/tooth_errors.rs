//! The errors of the teeth of a flanks mesh ([ISO 1328-1]): run-out and pitch deviations. They make
//! the excitation follow which teeth are in contact, periodic in both gears' rotations (the
//! hunting-tooth period), not in the mesh phase alone: the shaft orders and the sidebands about
//! the mesh orders of a gear-whine spectrum.
//!
//! Teeth are numbered as they come into mesh: after phi mesh cycles (phi counts whole teeth) the
//! pair k of the contact (`flank_contact`), which entered the path k cycles ago, joins tooth
//! (floor(phi) - k) mod z of either gear, and the gear has turned 2 pi phi / z from tooth 0.
//! - Run-out: the pitch circle's centre, e from the axis, moves the involute along the line of
//!   action by s = e cos(2 pi phi / z - psi), largest at the angle psi from tooth 0. A
//!   translation of an involute along the line of
//!   action is a rotation of it: s adds to the transmission error and shifts the contact by
//!   s / p_bt mesh cycles, which modulates the mesh's own waveforms (the sidebands
//!   f_mesh +- f_gear).
//! - Pitch deviations: tooth i's flank lies F_i behind its place along the line of action, the
//!   cumulative sum of the single pitch deviations (their mean taken out, so that the pitches
//!   close) plus a sinusoidal cumulative deviation. A tooth pair whose flanks lie eps = F_a + F_b
//!   apart adds eps to the separation of all its points; while the touching points stay the same
//!   this adds sum_k w_k eps_k to the loaded TE, w_k the share of pair k in the mesh stiffness,
//!   which the contact tabulates with its other results.

use crate::model::{Gear, ToothErrors};
use std::f64::consts::PI;

/// The tooth errors of both gears of one mesh, along the transverse line of action.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshToothErrors {
    teeth: [f64; 2],
    runout: [f64; 2],
    runout_phase: [f64; 2],
    /// Per gear, the place F_i of each tooth's flank behind its nominal one, m (empty: none).
    places: [Vec<f64>; 2],
    /// Transverse base pitch p_bt, m, and cos(beta_b) (the normal share of a transverse error).
    pitch: f64,
    cos_beta_b: f64,
}

/// F_i = sum_{j <= i} (f_pt,j - mean f_pt) + F_c sin(2 pi i / z + psi_c).
fn tooth_places(gear: &Gear, errors: &ToothErrors) -> Vec<f64> {
    let z = gear.teeth as usize;
    if errors.pitch_errors.is_empty() && errors.cumulative_pitch == 0.0 {
        return Vec::new();
    }
    let mean = if errors.pitch_errors.is_empty() { 0.0 } else { errors.pitch_errors.iter().sum::<f64>() / z as f64 };
    let mut cumulative = 0.0;
    (0..z)
        .map(|i| {
            cumulative += errors.pitch_errors.get(i).map_or(0.0, |f| f - mean);
            cumulative + errors.cumulative_pitch * (2.0 * PI * i as f64 / z as f64 + errors.cumulative_pitch_phase).sin()
        })
        .collect()
}

impl MeshToothErrors {
    /// The errors of the driving gear `a` and the driven `b`; None when neither has any.
    pub fn new(a: &Gear, b: &Gear, transverse_base_pitch: f64, cos_beta_b: f64) -> Option<MeshToothErrors> {
        let none = ToothErrors::default();
        let [ea, eb] = [a, b].map(|g| g.tooth_errors.as_ref().unwrap_or(&none));
        if ea.is_none() && eb.is_none() {
            return None;
        }
        Some(MeshToothErrors {
            teeth: [a, b].map(|g| f64::from(g.teeth)),
            runout: [ea.runout, eb.runout],
            runout_phase: [ea.runout_phase, eb.runout_phase],
            places: [tooth_places(a, ea), tooth_places(b, eb)],
            pitch: transverse_base_pitch,
            cos_beta_b,
        })
    }

    /// Whether the pitch deviations need the pairs' shares of the stiffness.
    pub fn has_pitch_errors(&self) -> bool {
        self.places.iter().any(|p| !p.is_empty())
    }

    /// The run-outs' displacement s along the transverse line of action at mesh phase phi, m,
    /// and ds/dphi.
    fn runout(&self, phi: f64) -> (f64, f64) {
        let (mut s, mut slope) = (0.0, 0.0);
        for g in 0..2 {
            if self.runout[g] != 0.0 {
                let w = 2.0 * PI / self.teeth[g];
                // Largest where the gear's angle from tooth 0 is the run-out's phase.
                let (sin, cos) = (w * phi - self.runout_phase[g]).sin_cos();
                s += self.runout[g] * cos;
                slope -= self.runout[g] * w * sin;
            }
        }
        (s, slope)
    }

    /// The phase the contact is at, phi + s / p_bt, its derivative in phi, and the normal-plane
    /// TE of the run-outs, cos(beta_b) s, with its slope.
    pub fn shifted_phase(&self, phi: f64) -> (f64, f64, f64, f64) {
        let (s, slope) = self.runout(phi);
        (phi + s / self.pitch, 1.0 + slope / self.pitch, self.cos_beta_b * s, self.cos_beta_b * slope)
    }

    /// The pitch deviations' normal-plane TE sum_k w_k eps_k at the contact's phase q, and its
    /// slope, with the pairs' shares `shares(slot, x)` (value, slope) at x = q - floor(q), slot
    /// s the pair k = first_pair + s.
    pub fn pitch_te(&self, q: f64, first_pair: i64, slots: usize, shares: impl Fn(usize, f64) -> (f64, f64)) -> (f64, f64) {
        let whole = q.floor();
        let x = q - whole;
        let (mut te, mut slope) = (0.0, 0.0);
        for slot in 0..slots {
            let (w, dw) = shares(slot, x);
            if w == 0.0 && dw == 0.0 {
                continue;
            }
            // Pair k entered the path k cycles ago: its teeth came into mesh as number floor(q) - k.
            let eps = self.pair_gap(whole as i64 - (first_pair + slot as i64));
            te += w * eps;
            slope += dw * eps;
        }
        (te, slope)
    }

    /// The normal-plane separation cos(beta_b) (F_a + F_b) of the flanks of the teeth that came
    /// into mesh as number `tooth` (counted on from tooth 0 of either gear), m.
    pub fn pair_gap(&self, tooth: i64) -> f64 {
        let eps: f64 = (0..2).filter(|&g| !self.places[g].is_empty()).map(|g| self.places[g][tooth.rem_euclid(self.teeth[g] as i64) as usize]).sum();
        self.cos_beta_b * eps
    }
}
