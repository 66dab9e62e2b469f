//! Integration across the discontinuities of a system: the right-hand side changes its law at
//! events (a rectangular stiffness wave jumps), and no internal step may straddle one, since
//! the derivative after an event is a new start. Each event's time is predicted from the state;
//! the integration stops at 99 % of the way, predicts again over the short rest (the error of a
//! prediction ~ y'' tau^2, far below a nanosecond there) and passes the event on arrival.
//! The second prediction is needed: from a whole step away a vibrating phase puts the event
//! tens of nanoseconds off, and a DTE errs by several per cent.

use super::{Integrator, OdeSystem, Solver, SolverError};

/// The events of a system, in several sources (one per mesh whose stiffness jumps).
pub trait Events {
    /// Per source, the time from `t` until its next event given the state y (INFINITY: none
    /// ahead); `due` holds one entry per source.
    fn time_to_next(&self, t: f64, y: &[f64], due: &mut [f64]);
    /// Source `s` passes its event at time t: the system's law changes from here on, and the
    /// state y may change with it (an impulse).
    fn pass(&mut self, s: usize, t: f64, y: &mut [f64]);
}

/// Events closer in time than this, s, are one instant: every source due then passes at once,
/// so that no sample sees one passed and the other not (meshes of one pinion jump together).
pub const SIMULTANEOUS: f64 = 1e-9;

/// Advances y from t to t_end, segment by segment between the events; `due` is a buffer of one
/// entry per source; at most `max_segments` segments. Returns the segments taken.
#[allow(clippy::too_many_arguments)]
pub fn advance(
    integrator: &mut Solver,
    system: &dyn OdeSystem,
    events: &mut dyn Events,
    due: &mut [f64],
    t0: f64,
    y: &mut [f64],
    t_end: f64,
    observe: &mut dyn FnMut(f64, &[f64]) -> bool,
    max_segments: usize,
) -> Result<usize, SolverError> {
    let mut t = t0;
    let mut approached = None;
    let mut segments = 0usize;
    while t < t_end {
        events.time_to_next(t, y, due);
        let next = due.iter().copied().enumerate().min_by(|a, b| a.1.total_cmp(&b.1));
        let (target, arrival) = match next {
            Some((s, dt)) if t + dt < t_end => {
                if approached != Some(s) && dt > SIMULTANEOUS {
                    approached = Some(s);
                    (t + 0.99 * dt, None)
                } else {
                    (t + dt, Some(dt))
                }
            }
            _ => (t_end, None),
        };
        if target > t {
            integrator.advance(system, t, y, target, observe)?;
            t = target;
        }
        if let Some(dt) = arrival {
            for s in (0..due.len()).filter(|&s| due[s] <= dt + SIMULTANEOUS) {
                events.pass(s, t, y);
            }
            // A new start after the event; the approach point before it is none (the
            // integrator keeps its last derivative there).
            integrator.new_segment();
            approached = None;
        }
        segments += 1;
        if segments > max_segments {
            return Err(SolverError::TooManySegments { time: t, limit: max_segments });
        }
    }
    // An event predicted beyond t_end that the integration passed all the same (a prediction
    // from a whole step away errs by the vibration's share of the phase) passes at t_end, so
    // that the next step starts in the law its state is in.
    events.time_to_next(t, y, due);
    for s in (0..due.len()).filter(|&s| due[s] <= SIMULTANEOUS) {
        events.pass(s, t, y);
        integrator.new_segment();
    }
    Ok(segments)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::Method;

    /// y' = 1, with an event every `period` s from t = period / 2 on.
    struct Clock {
        period: f64,
        passed: usize,
        scale: [f64; 1],
    }

    impl OdeSystem for Clock {
        fn dimension(&self) -> usize {
            1
        }
        fn derivative(&self, _: f64, _: &[f64], dy: &mut [f64]) {
            dy[0] = 1.0;
        }
        fn error_scale(&self) -> &[f64] {
            &self.scale
        }
    }

    impl Events for Clock {
        fn time_to_next(&self, t: f64, _: &[f64], due: &mut [f64]) {
            due[0] = (self.passed as f64 + 0.5) * self.period - t;
        }
        fn pass(&mut self, _: usize, _: f64, _: &mut [f64]) {
            self.passed += 1;
        }
    }

    #[test]
    fn each_event_takes_an_approach_and_an_arrival_segment() {
        // The bound the simulation's segment limit rests on: 2 per event, and the last one.
        for events in [0usize, 1, 7, 40] {
            let period = if events == 0 { 4.0 } else { 1.0 / events as f64 };
            let mut clock = Clock { period, passed: 0, scale: [1.0] };
            let clock_system = Clock { period: clock.period, passed: 0, scale: [1.0] };
            let mut solver = Solver::new(Method::DormandPrince, 1e-8, None);
            let (mut y, mut due) = ([0.0], [0.0]);
            let segments = advance(&mut solver, &clock_system, &mut clock, &mut due, 0.0, &mut y, 1.0, &mut |_, _| true, 1000).unwrap();
            assert_eq!(clock.passed, events, "{events} events");
            assert_eq!(segments, 2 * events + 1, "{events} events");
            assert!((y[0] - 1.0).abs() < 1e-9);
            let refused = advance(
                &mut Solver::new(Method::DormandPrince, 1e-8, None),
                &clock_system,
                &mut Clock { passed: 0, ..clock_system },
                &mut due,
                0.0,
                &mut [0.0],
                1.0,
                &mut |_, _| true,
                2 * events,
            );
            assert!(matches!(refused, Err(SolverError::TooManySegments { .. })), "{events}: {refused:?}");
        }
    }
}
