//! Mesh excitation over one mesh cycle: the normal-plane mesh stiffness k(phi) and the static
//! transmission error e(phi), phi the mesh phase in cycles. The waveforms:
//! - Fourier series ([Rashidi & Krantz 1992] uses seven terms for both k and e);
//! - rectangular wave between n and n + 1 tooth pairs in contact, from eps_alpha (spur);
//! - total contact-line length in the plane of action, from eps_alpha and eps_beta (helical);
//! - tables over the mesh cycle, one per torque, interpolated in torque ([Nilsson 2013] sec. 3.3);
//! - the loaded contact of the flanks (`flank_contact`), solved onto such tables for the static
//!   start and the modes, and in the right-hand side where the integrator is (`running_contact`).
//!
//! On top: the scales of a parameter study and a first-harmonic manufacturing/assembly error
//! per path, te_amplitude sin(2 pi phi + te_phase) ([Double-input split n.d.]).

use super::flank_contact::{ContactSolver, FlankContact, FlankTables};
use super::friction::{FrictionArms, Sliding};
use super::geometry::MeshGeometry;
use super::running_contact::{Engagement, RunningFlanks};
use super::tooth_errors::MeshToothErrors;
use crate::model::{Mesh, Waveform};
use crate::train::table::MeshTable;
use crate::train::TableTe;
use std::f64::consts::PI;
use std::sync::Arc;
use std::sync::OnceLock;

/// A real Fourier series f(phi) = mean + sum_n a_n cos(2 pi n phi) + b_n sin(2 pi n phi).
#[derive(Debug, Clone, PartialEq)]
pub struct FourierSeries {
    pub mean: f64,
    pub cos: Vec<f64>,
    pub sin: Vec<f64>,
}

impl FourierSeries {
    fn harmonics(&self) -> usize {
        self.cos.len().max(self.sin.len())
    }

    /// Value and derivative d f / d phi at phase phi.
    pub fn eval(&self, phi: f64) -> (f64, f64) {
        let (s1, c1) = (2.0 * PI * phi).sin_cos();
        self.eval_at(s1, c1)
    }

    /// The same from sin(2 pi phi), cos(2 pi phi): the harmonics follow by the angle-addition
    /// recurrence.
    fn eval_at(&self, s1: f64, c1: f64) -> (f64, f64) {
        let (mut s, mut c) = (s1, c1);
        let mut value = self.mean;
        let mut slope = 0.0;
        for n in 0..self.harmonics() {
            let a = self.cos.get(n).copied().unwrap_or(0.0);
            let b = self.sin.get(n).copied().unwrap_or(0.0);
            let w = 2.0 * PI * (n + 1) as f64;
            value += a * c + b * s;
            slope += w * (b * c - a * s);
            let next_c = c * c1 - s * s1;
            s = s * c1 + c * s1;
            c = next_c;
        }
        (value, slope)
    }
}

/// k(phi), dk/dphi of one series and e(phi), de/dphi of another from one run of the harmonic
/// recurrence (a mesh's stiffness and static TE share the phase).
fn fourier_pair(k: &FourierSeries, e: &FourierSeries, s1: f64, c1: f64) -> ExcitationValue {
    let (mut s, mut c) = (s1, c1);
    let mut value = ExcitationValue { stiffness: k.mean, stiffness_slope: 0.0, ste: e.mean, ste_slope: 0.0 };
    let coefficient = |list: &[f64], n: usize| if n < list.len() { list[n] } else { 0.0 };
    for n in 0..k.harmonics().max(e.harmonics()) {
        let w = 2.0 * PI * (n + 1) as f64;
        let (a, b) = (coefficient(&k.cos, n), coefficient(&k.sin, n));
        value.stiffness += a * c + b * s;
        value.stiffness_slope += w * (b * c - a * s);
        let (a, b) = (coefficient(&e.cos, n), coefficient(&e.sin, n));
        value.ste += a * c + b * s;
        value.ste_slope += w * (b * c - a * s);
        let next_c = c * c1 - s * s1;
        s = s * c1 + c * s1;
        c = next_c;
    }
    value
}

/// A mesh's stiffness k (N/m) and static TE e (m) at one phase, with their slopes d/dphi (per
/// cycle): what the mesh force and the reaction of its phase-dependent energy need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExcitationValue {
    pub stiffness: f64,
    pub stiffness_slope: f64,
    pub ste: f64,
    pub ste_slope: f64,
}

/// One periodic waveform over the mesh cycle.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    Fourier(FourierSeries),
    /// `high` for phi in [0, duty) of each cycle (one more pair in contact), `low` elsewhere.
    Rectangular {
        low: f64,
        high: f64,
        duty: f64,
    },
    /// mean * (contact-line length at phi) / (its mean), lines inclined by the base helix.
    ContactLines {
        mean: f64,
        eps_alpha: f64,
        eps_beta: f64,
    },
    /// Periodic linear interpolation between tabulated points.
    Table(Polyline),
}

/// A periodic piecewise-linear waveform through points (p_i, v_i), 0 <= p_0 < ... < p_n-1 < 1,
/// closed from the last point round to (1 + p_0, v_0). It is held as pieces over [0, 1), each
/// the line v + b (x - p) from its first point (p, v), and a uniform grid that names the piece
/// at each cell's start: an evaluation in the right-hand side is a lookup and at most a few
/// comparisons, not a search, and it returns a point's value exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// Start of each piece: 0, p_0, ..., p_n-1 (piece 0 runs from 0 to p_0 on the closing line).
    starts: Vec<f64>,
    /// Per piece: its first point (p, v) and its slope b.
    lines: Vec<(f64, f64, f64)>,
    /// Per cell [c / CELLS, (c + 1) / CELLS): the last piece that starts at or before it.
    cells: Vec<u32>,
    /// Mean over one cycle (trapezoids between the points).
    mean: f64,
}

impl Polyline {
    const CELLS: usize = 64;

    /// Points in increasing position within [0, 1), at least one (validated by the caller).
    pub fn new(positions: Vec<f64>, values: Vec<f64>) -> Polyline {
        let n = positions.len();
        let line = |(p0, v0): (f64, f64), (p1, v1): (f64, f64)| (p0, v0, (v1 - v0) / (p1 - p0));
        let closing_start = (positions[n - 1] - 1.0, values[n - 1]);
        let closing_end = (positions[0] + 1.0, values[0]);
        let mut lines = vec![line(closing_start, (positions[0], values[0]))];
        lines.extend((1..n).map(|i| line((positions[i - 1], values[i - 1]), (positions[i], values[i]))));
        lines.push(line((positions[n - 1], values[n - 1]), closing_end));
        let starts: Vec<f64> = std::iter::once(0.0).chain(positions.iter().copied()).collect();
        let cells = (0..Self::CELLS).map(|c| (starts.partition_point(|&p| p <= c as f64 / Self::CELLS as f64) - 1) as u32).collect();
        let mean = (0..n)
            .map(|i| {
                let (p1, v1) = if i + 1 < n { (positions[i + 1], values[i + 1]) } else { closing_end };
                0.5 * (values[i] + v1) * (p1 - positions[i])
            })
            .sum();
        Polyline { starts, lines, cells, mean }
    }

    /// p_0, ..., p_n-1.
    pub fn positions(&self) -> &[f64] {
        &self.starts[1..]
    }

    /// Value and slope at x in [0, 1).
    #[inline(always)]
    fn eval(&self, x: f64) -> (f64, f64) {
        let mut piece = self.cells[((x * Self::CELLS as f64) as usize).min(Self::CELLS - 1)] as usize;
        while piece + 1 < self.starts.len() && x >= self.starts[piece + 1] {
            piece += 1;
        }
        let (p, v, slope) = self.lines[piece];
        (v + slope * (x - p), slope)
    }
}

/// Value and slope at x in [0, 1) of values v_0 .. v_n at x = i / n, linear between them.
#[inline(always)]
pub(super) fn on_grid(values: &[f64], x: f64) -> (f64, f64) {
    let n = values.len() - 1;
    let cell = x * n as f64;
    let i = (cell as usize).min(n - 1);
    let slope = values[i + 1] - values[i];
    (values[i] + (cell - i as f64) * slope, slope * n as f64)
}

/// Length (in units of the face width over eps_beta) of the contact line at offset c in the
/// plane of action [0, eps_alpha] x [0, eps_beta] (transverse x axial, both in base pitches):
/// the line x = y + c. Returns the length and its derivative in c.
fn contact_line(c: f64, eps_alpha: f64, eps_beta: f64) -> (f64, f64) {
    let upper = eps_beta.min(eps_alpha - c);
    let lower = (-c).max(0.0);
    if upper <= lower {
        return (0.0, 0.0);
    }
    let slope = -f64::from(u8::from(eps_alpha - c < eps_beta)) + f64::from(u8::from(c < 0.0));
    (upper - lower, slope)
}

/// The stiffness of mean `mean` proportional to the total contact-line length at phase phi,
/// and its slope.
#[inline(never)]
fn contact_line_length(phi: f64, mean: f64, eps_alpha: f64, eps_beta: f64) -> (f64, f64) {
    // Sum over the lines k = ..., -1, 0, 1, ... that cross the plane of action now.
    let x = fraction(phi);
    let first = (-eps_beta - x).ceil() as i64;
    let last = (eps_alpha - x).floor() as i64;
    let (mut length, mut slope) = (0.0, 0.0);
    for k in first..=last {
        let (l, s) = contact_line(x + k as f64, eps_alpha, eps_beta);
        length += l;
        slope += s;
    }
    let scale = mean / (eps_alpha * eps_beta);
    (scale * length, scale * slope)
}

/// phi - floor(phi) without the libm call that `floor` is on the baseline x86-64 target (the
/// phases stay far below 2^63).
fn fraction(phi: f64) -> f64 {
    let f = phi - (phi as i64) as f64;
    if f < 0.0 {
        f + 1.0
    } else {
        f
    }
}

impl Shape {
    /// The contact-line length as the piecewise-linear table it is: its kinks lie where a line
    /// enters or leaves the plane of action or meets a corner, at the phases 0, -eps_beta,
    /// eps_alpha - eps_beta and eps_alpha (mod 1). Equal values, fewer operations.
    fn as_table(&self) -> Shape {
        let Shape::ContactLines { eps_alpha, eps_beta, .. } = *self else { return self.clone() };
        let mut positions: Vec<f64> = [0.0, -eps_beta, eps_alpha - eps_beta, eps_alpha].iter().map(|&p| fraction(p)).collect();
        positions.sort_by(f64::total_cmp);
        positions.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        let values = positions.iter().map(|&p| self.eval(p).0).collect();
        Shape::Table(Polyline::new(positions, values))
    }

    /// Value and d/dphi at phase phi (cycles).
    pub fn eval(&self, phi: f64) -> (f64, f64) {
        let (s1, c1) = (2.0 * PI * phi).sin_cos();
        self.eval_at(phi, s1, c1)
    }

    /// The same with sin(2 pi phi), cos(2 pi phi) given (shared by the waveforms of a mesh).
    /// Inlined into the right-hand side; the contact lines, which run only while a mesh is
    /// built (`as_table`), are not.
    #[inline(always)]
    fn eval_at(&self, phi: f64, s1: f64, c1: f64) -> (f64, f64) {
        match self {
            Shape::Fourier(f) => f.eval_at(s1, c1),
            Shape::Rectangular { low, high, duty } => {
                let x = fraction(phi);
                (if x < *duty { *high } else { *low }, 0.0)
            }
            Shape::ContactLines { mean, eps_alpha, eps_beta } => contact_line_length(phi, *mean, *eps_alpha, *eps_beta),
            Shape::Table(line) => line.eval(fraction(phi)),
        }
    }

    /// Mean over one cycle.
    pub fn mean(&self) -> f64 {
        match self {
            Shape::Fourier(f) => f.mean,
            Shape::Rectangular { low, high, duty } => low + duty * (high - low),
            Shape::ContactLines { mean, .. } => *mean,
            Shape::Table(line) => line.mean,
        }
    }
}

/// A tabulated mesh whose waveforms follow the torque it carries; the TE column holds the
/// unloaded error (a loaded table is converted block by block when built).
#[derive(Debug, Clone, PartialEq)]
struct TorqueTables {
    table: MeshTable,
}

impl TorqueTables {
    /// `force_per_torque`: normal tooth force per N m on the driving gear, 1 / (r_b,a cos beta_b).
    fn new(mut table: MeshTable, te: TableTe, force_per_torque: f64) -> TorqueTables {
        if te == TableTe::Loaded {
            // A loaded TE holds the deflection F/k at the block's own torque: e = TE - F/k.
            let torques = table.torques.clone().expect("resolved: a loaded table has a torque column");
            for (b, torque) in torques.iter().enumerate() {
                let force = torque * force_per_torque;
                for (e, k) in table.ste[b].iter_mut().zip(&table.stiffness[b]) {
                    *e -= force / k;
                }
            }
        }
        TorqueTables { table }
    }

    /// The torque of the middle block: the load a flanks mesh's waveforms stand for before a load
    /// selects its block (a nominal contact stress half the warned one).
    fn middle_torque(&self) -> f64 {
        let torques = self.table.torques.as_ref().expect("flank tables have torques");
        torques[torques.len() / 2 - 1]
    }

    /// Stiffness and static TE shapes at a driving-gear torque (for a loaded table the TE of the
    /// tangent at the block's force, e = TE - F / k).
    fn shapes(&self, torque: f64) -> (Shape, Shape) {
        let (k, e) = self.table.at_torque(torque);
        self.shapes_of(k, e)
    }

    fn shapes_of(&self, k: Vec<f64>, e: Vec<f64>) -> (Shape, Shape) {
        let positions = self.table.positions.clone();
        (Shape::Table(Polyline::new(positions.clone(), k)), Shape::Table(Polyline::new(positions, e)))
    }
}

/// A flanks mesh's contact solved at one misalignment of a grid about the file's, for a mesh
/// whose gears tilt: the relative tilt in the plane of action adds `offset` to F_betax.
#[derive(Debug, Clone, PartialEq)]
pub struct MisalignedContact {
    offset: f64,
    tables: TorqueTables,
    indicators: [Vec<Vec<f64>>; 2],
    pair_shares: Vec<Vec<Vec<f64>>>,
    friction_arms: [Vec<Vec<f64>>; 3],
}

impl MisalignedContact {
    fn new(offset: f64, flanks: FlankTables, force_per_torque: f64) -> MisalignedContact {
        MisalignedContact {
            offset,
            tables: TorqueTables::new(flanks.table, TableTe::Loaded, force_per_torque),
            indicators: [flanks.face_load_factor, flanks.pairs_in_contact],
            pair_shares: flanks.pair_shares,
            friction_arms: flanks.friction_arms,
        }
    }
}

/// The misalignment offsets a tilting flanks mesh is solved at about a centre (the offset its
/// tilts add at the static start; 0 before it is known): every FINE_STEP within FINE_STEPS steps
/// of it, where a running train stays and the load distribution may turn about a corner (a
/// lead correction that cancels the tilt, an end of the face that parts), and COARSE beyond it
/// for transients (held at the last beyond those).
const FINE_STEP: f64 = 0.25e-6;
const FINE_STEPS: i32 = 8;
const COARSE: [f64; 6] = [3e-6, 5e-6, 8e-6, 13e-6, 25e-6, 50e-6];

/// The contact of a flanks mesh whose gears tilt at the misalignment offsets about a centre,
/// and the solver that solves it again about another.
#[derive(Debug, Clone, PartialEq)]
pub struct MisalignmentGrid {
    solver: ContactSolver,
    centre: f64,
    contacts: Vec<MisalignedContact>,
}

impl MisalignmentGrid {
    pub fn new(solver: ContactSolver, centre: f64) -> MisalignmentGrid {
        let fine = (-FINE_STEPS..=FINE_STEPS).map(|j| f64::from(j) * FINE_STEP);
        let mut offsets: Vec<f64> = fine.chain(COARSE.iter().flat_map(|&c| [-c, c])).map(|d| centre + d).collect();
        offsets.sort_by(f64::total_cmp);
        let contacts = offsets.into_iter().map(|offset| MisalignedContact::new(offset, solver.tables_at(offset), solver.force_per_torque())).collect();
        MisalignmentGrid { solver, centre, contacts }
    }

    pub fn centre(&self) -> f64 {
        self.centre
    }

    /// Whether an offset lies within the fine part of the grid.
    pub fn covers(&self, offset: f64) -> bool {
        (offset - self.centre).abs() <= 0.5 * f64::from(FINE_STEPS) * FINE_STEP
    }

    /// The grid solved again about another centre.
    pub fn recentred(&self, centre: f64) -> MisalignmentGrid {
        MisalignmentGrid::new(self.solver.clone(), centre)
    }
}

/// Values of the grid's entries at a misalignment offset, linear between its two neighbours
/// (held at the ends outside the grid); `value` evaluates one entry.
fn across(grid: &[MisalignedContact], offset: f64, value: impl Fn(&MisalignedContact) -> Vec<f64>) -> Vec<f64> {
    let upper = grid.partition_point(|m| m.offset < offset);
    if upper == 0 || upper == grid.len() {
        return value(&grid[upper.saturating_sub(1)]);
    }
    let (low, high) = (&grid[upper - 1], &grid[upper]);
    let w = (offset - low.offset) / (high.offset - low.offset);
    value(low).iter().zip(value(high)).map(|(x, y)| x + w * (y - x)).collect()
}

/// The stiffness and static-TE waveforms of a mesh at one transmitted torque (tables follow the
/// torque; every other waveform is the same at any): what a running simulation keeps per mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct Waveforms {
    stiffness: Shape,
    ste: Shape,
    /// A flanks mesh with pitch errors: each pair slot's share of the stiffness on the uniform
    /// grid of the cycle and at its end (`on_grid`).
    pair_shares: Vec<Vec<f64>>,
    /// A flanks mesh: the friction arms of its loads on the same grid (`friction`).
    friction_arms: Option<[Vec<f64>; 3]>,
    stiffness_mean: f64,
    ste_mean: f64,
    /// A tilting flanks mesh: the misalignment its gears' tilts add, m, at which these waveforms
    /// are taken.
    misalignment: f64,
    /// A mesh that solves its contact in the right-hand side: its flanks ready for that
    /// misalignment.
    running: Option<Arc<RunningPair>>,
    /// Whether k(phi) or e(phi) has a harmonic (a Fourier series with terms, the sinusoidal TE):
    /// without one the right-hand side needs no sine of the phase.
    harmonic: bool,
}

impl Waveforms {
    fn new(stiffness: Shape, ste: Shape, te_amplitude: f64, pair_shares: Vec<Vec<f64>>) -> Waveforms {
        let harmonic = |s: &Shape| matches!(s, Shape::Fourier(f) if f.harmonics() > 0);
        Waveforms {
            pair_shares,
            friction_arms: None,
            misalignment: 0.0,
            running: None,
            stiffness_mean: stiffness.mean(),
            ste_mean: ste.mean(),
            harmonic: te_amplitude != 0.0 || harmonic(&stiffness) || harmonic(&ste),
            stiffness,
            ste,
        }
    }

    /// A flanks mesh's friction arms (sliding, lever, across) on the grid of its cycle, closed.
    pub fn friction_arms(&self) -> Option<&[Vec<f64>; 3]> {
        self.friction_arms.as_ref()
    }
}

/// The excitation of one mesh: its waveforms (those of the reference load for tables that follow
/// the torque: the first block of a table, the middle block of a flanks mesh) and the study
/// scales applied to them.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshExcitation {
    waveforms: Waveforms,
    k_scale: f64,
    ripple_scale: f64,
    te_scale: f64,
    te_amplitude: f64,
    /// sin and cos of 2 pi te_phase.
    te_phase: (f64, f64),
    tables: Option<TorqueTables>,
    /// A flanks mesh's K_Hbeta and loaded contact ratio per block of `tables`, per phase.
    indicators: Option<[Vec<Vec<f64>>; 2]>,
    /// A flanks mesh's tooth errors, and where they need them the pairs' shares of the stiffness
    /// per slot, block and phase (slot s the pair first_pair + s).
    tooth_errors: Option<MeshToothErrors>,
    pair_shares: Option<(i64, Vec<Vec<Vec<f64>>>)>,
    /// A flanks mesh's friction arms per block of `tables`, per phase.
    friction_arms: Option<[Vec<Vec<f64>>; 3]>,
    /// Phases of the stiffness jumps (rectangular waves).
    jump_phases: Vec<f64>,
    /// A flanks mesh whose gears tilt: its contact at misalignment offsets about a centre.
    misalignment: Option<MisalignmentGrid>,
    /// A flanks mesh at the study scales' 1: its contact, solved where the integrator is.
    contact: Option<Box<ExactContact>>,
}

/// A flanks mesh's contact solved in the right-hand side, at the instantaneous phase and approach:
/// both flanks of its teeth, and both ready for the right-hand side at the file's misalignment.
#[derive(Debug, Clone, PartialEq)]
struct ExactContact {
    driving: FlankContact,
    back: FlankContact,
    running: Arc<RunningPair>,
}

/// Both flanks of a solved contact ready for the right-hand side at a misalignment offset: the
/// driving flanks at once, the back flanks when the load first reverses (a running contact takes
/// megabytes; a run that never reverses needs half).
#[derive(Debug, PartialEq)]
struct RunningPair {
    offset: f64,
    driving: RunningFlanks,
    back: OnceLock<RunningFlanks>,
}

impl RunningPair {
    fn new(driving: &FlankContact, offset: f64) -> RunningPair {
        RunningPair { offset, driving: RunningFlanks::new(driving, offset), back: OnceLock::new() }
    }

    /// The back flanks, `back` ready at this offset.
    fn back(&self, back: &FlankContact) -> &RunningFlanks {
        self.back.get_or_init(|| RunningFlanks::new(back, self.offset))
    }
}

impl ExactContact {
    fn new(driving: FlankContact) -> ExactContact {
        let running = Arc::new(RunningPair::new(&driving, 0.0));
        ExactContact { back: driving.back_flanks(), driving, running }
    }

    /// Both flanks ready for the misalignment offset (m), taken from `previous` where that serves
    /// it.
    fn running_at(&self, offset: f64, previous: Option<&Arc<RunningPair>>) -> Arc<RunningPair> {
        match previous {
            Some(p) if p.driving.serves(offset) => p.clone(),
            _ if self.running.driving.serves(offset) => self.running.clone(),
            _ => Arc::new(RunningPair::new(&self.driving, offset)),
        }
    }
}

/// Where a solved contact is: the contact phase q (the mesh phase shifted by the run-outs) and
/// dq/dphi, the level of a spur mesh's pairs at q, the TE common to all pairs (the run-outs', the
/// sinusoidal error's, a helical mesh's pitch deviations') with its rate d/dphi, the approach
/// dte less it, and the pitch deviations a spur mesh's pairs take one by one.
struct ContactFrame<'a> {
    q: f64,
    dq: f64,
    level: f64,
    approach: f64,
    common: f64,
    common_rate: f64,
    per_pair: Option<&'a MeshToothErrors>,
}

/// A flanks mesh's contact at one instant, in the terms of the mesh's state: the spring's force
/// (N, negative on the back flanks) is k (dte - e) with k its stiffness and e the TE at which the
/// tangent at the instant meets zero force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactValue {
    pub spring_force: f64,
    pub stiffness: f64,
    pub ste: f64,
    /// de/dphi: the rate of the touching gaps (where none touch, the nearest's), m per cycle.
    pub ste_slope: f64,
    /// The potential V, J, and -dV/dphi at the approach held, N m per cycle.
    pub energy: f64,
    pub phase_force: f64,
    /// 1 the driving flanks touch, -1 the back flanks, 0 none.
    pub contact: f64,
    pub arms: FrictionArms,
}

/// A rectangular wave between n and n + 1 pairs in contact with mean k_mean, the second level
/// `ratio` times the first ((n + 1) / n when None).
fn rectangular(k_mean: f64, eps_alpha: f64, ratio: Option<f64>) -> Shape {
    let pairs = eps_alpha.floor();
    let duty = eps_alpha - pairs;
    let ratio = ratio.unwrap_or((pairs + 1.0) / pairs);
    let low = k_mean / (1.0 + duty * (ratio - 1.0));
    Shape::Rectangular { low, high: ratio * low, duty }
}

impl MeshExcitation {
    /// The excitation of a mesh with mean stiffness `k_mean` (given or from ISO 6336); a flanks
    /// mesh's with its contact solved onto tables.
    pub fn new(m: &Mesh, geometry: &MeshGeometry, k_mean: f64, flanks: Option<FlankTables>, misalignment: Option<MisalignmentGrid>) -> MeshExcitation {
        let fourier_ste = Shape::Fourier(FourierSeries { mean: m.ste.mean, cos: m.ste.cos.clone(), sin: m.ste.sin.clone() });
        let eps_alpha = geometry.transverse_contact_ratio;
        let mut tables = None;
        let mut indicators = None;
        let mut tooth_errors = None;
        let mut pair_shares = None;
        let mut friction_arms = None;
        let mut reference_torque = 0.0;
        let mut contact = None;
        let force_per_torque = 1.0 / (geometry.base_radius[0] * geometry.base_helix_angle.cos());
        let (stiffness, ste) = match &m.waveform {
            Waveform::Fourier { cos, sin } => (Shape::Fourier(FourierSeries { mean: k_mean, cos: cos.clone(), sin: sin.clone() }), fourier_ste),
            Waveform::Rectangular { double_pair_ratio } => (rectangular(k_mean, eps_alpha, *double_pair_ratio), fourier_ste),
            Waveform::ContactLines if geometry.overlap_ratio > 0.0 => {
                (Shape::ContactLines { mean: k_mean, eps_alpha, eps_beta: geometry.overlap_ratio }.as_table(), fourier_ste)
            }
            // Spur gears: the contact lines are whole tooth pairs, the rectangular wave of equal pairs.
            Waveform::ContactLines => (rectangular(k_mean, eps_alpha, None), fourier_ste),
            Waveform::Table { table, te } => {
                let source = TorqueTables::new((**table).clone(), *te, force_per_torque);
                let shapes = source.shapes(0.0);
                tables = Some(source);
                shapes
            }
            // Before a load selects its block (and for the modes), the middle block: a nominal
            // contact stress half the warned one, a design load.
            Waveform::Flanks { .. } => {
                let flanks = flanks.expect("the assembly solves a flanks mesh's contact");
                let source = TorqueTables::new(flanks.table, TableTe::Loaded, force_per_torque);
                reference_torque = source.middle_torque();
                let shapes = source.shapes(reference_torque);
                tables = Some(source);
                indicators = Some([flanks.face_load_factor, flanks.pairs_in_contact]);
                friction_arms = Some(flanks.friction_arms);
                if flanks.tooth_errors.as_ref().is_some_and(MeshToothErrors::has_pitch_errors) {
                    pair_shares = Some((flanks.first_pair, flanks.pair_shares));
                }
                tooth_errors = flanks.tooth_errors;
                // The study scales act on waveforms about their means: a mesh that sets them
                // runs on its tables.
                if m.ripple_scale == 1.0 && m.te_scale == 1.0 {
                    contact = Some(Box::new(ExactContact::new(flanks.contact)));
                }
                shapes
            }
        };
        let mut jump_phases = match stiffness {
            Shape::Rectangular { duty, .. } if duty > 0.0 => vec![0.0, duty],
            _ => Vec::new(),
        };
        if let Some(c) = &contact {
            jump_phases = c.driving.jumps(false).into_iter().chain(c.back.jumps(false)).collect();
            jump_phases.sort_by(f64::total_cmp);
            jump_phases.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        }
        let mut excitation = MeshExcitation {
            waveforms: Waveforms::new(stiffness, ste, m.te_amplitude, Vec::new()),
            jump_phases,
            k_scale: m.k_scale,
            ripple_scale: m.ripple_scale,
            te_scale: m.te_scale,
            te_amplitude: m.te_amplitude,
            te_phase: m.te_phase.sin_cos(),
            tables,
            indicators,
            tooth_errors,
            pair_shares,
            friction_arms,
            misalignment,
            contact,
        };
        excitation.waveforms.running = excitation.contact.as_ref().map(|c| c.running.clone());
        excitation.waveforms.pair_shares = excitation.shares_at(reference_torque, 0.0);
        excitation.waveforms.friction_arms = excitation.arms_at(reference_torque, 0.0);
        excitation
    }

    /// A flanks mesh's friction arms at a driving-gear torque and misalignment offset, closed
    /// round the cycle (None for another waveform).
    fn arms_at(&self, torque: f64, misalignment: f64) -> Option<[Vec<f64>; 3]> {
        let arms = self.friction_arms.as_ref()?;
        let torques = self.tables.as_ref()?.table.torques.as_deref()?;
        Some(std::array::from_fn(|which| {
            let mut values = match self.grid() {
                None => crate::train::table::blend(torques, &arms[which], torque),
                Some(grid) => across(grid, misalignment, |m| crate::train::table::blend(torques, &m.friction_arms[which], torque)),
            };
            values.push(values[0]);
            values
        }))
    }

    /// The pairs' shares of the stiffness at a driving-gear torque and misalignment offset (none
    /// without pitch errors).
    fn shares_at(&self, torque: f64, misalignment: f64) -> Vec<Vec<f64>> {
        let (Some((_, shares)), Some(tables)) = (&self.pair_shares, &self.tables) else { return Vec::new() };
        let torques = tables.table.torques.as_deref().expect("flank tables have torques");
        match self.grid() {
            None => shares.iter().map(|blocks| crate::train::table::blend(torques, blocks, torque)).collect(),
            Some(grid) => {
                (0..shares.len()).map(|slot| across(grid, misalignment, |m| crate::train::table::blend(torques, &m.pair_shares[slot], torque))).collect()
            }
        }
    }

    /// A tilting flanks mesh's contacts at its misalignment offsets.
    fn grid(&self) -> Option<&[MisalignedContact]> {
        self.misalignment.as_ref().map(|g| &g.contacts[..])
    }

    /// A tilting flanks mesh's misalignment grid.
    pub fn misalignment_grid(&self) -> Option<&MisalignmentGrid> {
        self.misalignment.as_ref()
    }

    /// The same excitation with its misalignment grid solved again about `centre`.
    pub fn recentred(&self, centre: f64) -> MeshExcitation {
        MeshExcitation { misalignment: self.misalignment.as_ref().map(|g| g.recentred(centre)), ..self.clone() }
    }

    /// The phase the contact is at: the mesh phase shifted by the run-outs, if any.
    pub fn contact_phase(&self, phi: f64) -> f64 {
        self.tooth_errors.as_ref().map_or(phi, |e| e.shifted_phase(phi).0)
    }

    /// Whether the mesh's contact is solved where the integrator is (`engage`).
    pub fn solves_contact(&self) -> bool {
        self.contact.is_some()
    }

    /// The phases where a solved spur contact's sliding reverses (its pairs pass the pitch point on
    /// either flank): the jumps its friction adds.
    pub fn contact_friction_jumps(&self) -> Vec<f64> {
        self.contact.as_ref().map_or_else(Vec::new, |c| c.driving.jumps(true).into_iter().chain(c.back.jumps(true)).collect())
    }

    /// Where a solved contact is at mesh phase phi (a spur mesh's pairs at `level`) and dynamic TE
    /// `dte` (`ContactFrame`). The pitch deviations go to a spur mesh's pairs one by one (the
    /// errors returned); a helical mesh's takes them as a TE too, their sum weighed by the pairs'
    /// shares of the stiffness (`tooth_errors`).
    #[inline(always)]
    fn contact_frame(&self, w: &Waveforms, phi: f64, level: f64, dte: f64) -> ContactFrame<'_> {
        let (q, dq, mut te, mut rate) = self.tooth_errors.as_ref().map_or((phi, 1.0, 0.0, 0.0), |e| e.shifted_phase(phi));
        if self.te_amplitude != 0.0 {
            let (sp, cp) = self.te_phase;
            let (s1, c1) = (2.0 * PI * fraction(phi)).sin_cos();
            te += self.te_amplitude * (s1 * cp + c1 * sp);
            rate += 2.0 * PI * self.te_amplitude * (c1 * cp - s1 * sp);
        }
        let mut per_pair = self.tooth_errors.as_ref().filter(|e| e.has_pitch_errors());
        if let (Some(errors), Some(RunningFlanks::Helical(_))) = (per_pair, w.running.as_deref().map(|r| &r.driving)) {
            let first_pair = self.pair_shares.as_ref().map_or(0, |(first, _)| *first);
            let (pitch_te, pitch_slope) = errors.pitch_te(q, first_pair, w.pair_shares.len(), |slot, x| on_grid(&w.pair_shares[slot], x));
            te += pitch_te;
            rate += pitch_slope * dq;
            per_pair = None;
        }
        ContactFrame { q, dq, level: level + (q - phi), approach: dte - te, common: te, common_rate: rate, per_pair }
    }

    /// A solved flanks mesh's contact at mesh phase phi (a spur mesh's pairs at `level`), dynamic
    /// TE `dte` and clearance `backlash` (m) with its waveforms' misalignment: the driving flanks
    /// where they touch, else the back flanks; where neither touches, the nearer. The friction
    /// arms under `sliding`. The back flanks take no pitch deviations.
    #[inline]
    pub fn engage(&self, w: &Waveforms, phi: f64, level: f64, dte: f64, backlash: f64, sliding: Option<&Sliding>) -> Option<ContactValue> {
        let contact = self.contact.as_ref()?;
        let ContactFrame { q, dq, level, approach, common, common_rate, per_pair } = self.contact_frame(w, phi, level, dte);
        let pitch = per_pair.map(|e| move |tooth: i64| e.pair_gap(tooth));
        let pitch = pitch.as_ref().map(|f| f as &dyn Fn(i64) -> f64);
        let ks = self.k_scale;
        let running = w.running.as_deref().expect("the waveforms of a mesh that solves its contact carry it");
        let driving = running.driving.engage(&contact.driving, q, level, approach, w.misalignment, pitch, sliding);
        let value = |e: &Engagement, sign: f64, contact: f64| {
            // The back flanks' approach is -(dte - common) - backlash: dV/dphi takes the common
            // TE's rate with the opposite sign, and e = dte + F / k.
            let spring_force = sign * ks * e.force;
            let (stiffness, ste) = if e.stiffness > 0.0 {
                (ks * e.stiffness, dte - spring_force / (ks * e.stiffness))
            } else {
                (ks * e.nearest_stiffness, common + sign * (e.nearest_gap + (1.0 - sign) * 0.5 * backlash))
            };
            ContactValue {
                spring_force,
                stiffness,
                ste,
                ste_slope: sign * dq * e.gap_rate + common_rate,
                energy: ks * e.energy,
                phase_force: ks * (sign * e.force * common_rate - dq * e.energy_rate),
                contact,
                arms: e.arms,
            }
        };
        if driving.force > 0.0 {
            return Some(value(&driving, 1.0, 1.0));
        }
        let back = running.back(&contact.back).engage(&contact.back, q, level, -approach - backlash, w.misalignment, None, sliding);
        if back.force > 0.0 {
            return Some(value(&back, -1.0, -1.0));
        }
        // Apart: the flanks nearer to meeting.
        let (to_driving, to_back) = (driving.nearest_gap - approach, back.nearest_gap + approach + backlash);
        Some(if to_driving <= to_back { value(&driving, 1.0, 0.0) } else { value(&back, -1.0, 0.0) })
    }

    /// A solved flanks mesh's K_Hbeta and loaded contact ratio at the state of `engage`, on the
    /// flanks `contact` (of its `ContactValue`: negative the back flanks) says touch.
    pub fn contact_indicators(&self, w: &Waveforms, phi: f64, level: f64, dte: f64, backlash: f64, contact_side: f64) -> Option<(f64, f64)> {
        let contact = self.contact.as_ref()?;
        let ContactFrame { q, level, approach, per_pair, .. } = self.contact_frame(w, phi, level, dte);
        let pitch = per_pair.map(|e| move |tooth: i64| e.pair_gap(tooth));
        let pitch = pitch.as_ref().map(|f| f as &dyn Fn(i64) -> f64);
        if contact_side >= 0.0 {
            Some(contact.driving.indicators(q, level, approach, w.misalignment, pitch))
        } else {
            Some(contact.back.indicators(q, level, -approach - backlash, w.misalignment, None))
        }
    }

    /// A flanks mesh's face load factor K_Hbeta and loaded contact ratio at a driving-gear
    /// torque (held at the first and last block outside the grid), misalignment offset and phase
    /// phi, linear between the grid's points; None for another waveform.
    pub fn flank_indicators(&self, torque: f64, misalignment: f64, phi: f64) -> Option<(f64, f64)> {
        let [factor, pairs] = self.indicators.as_ref()?;
        let torques = self.tables.as_ref()?.table.torques.as_ref()?;
        let at = |which: usize, grid: &[Vec<f64>]| {
            let mut values = match self.grid() {
                None => crate::train::table::blend(torques, grid, torque),
                Some(offsets) => across(offsets, misalignment, |m| crate::train::table::blend(torques, &m.indicators[which], torque)),
            };
            values.push(values[0]);
            on_grid(&values, fraction(phi)).0
        };
        Some((at(0, factor), at(1, pairs)))
    }

    /// The waveforms at the reference load (see `MeshExcitation`).
    pub fn waveforms(&self) -> &Waveforms {
        &self.waveforms
    }

    /// Whether the waveforms depend on the transmitted torque (tables with a torque column).
    pub fn follows_torque(&self) -> bool {
        self.tables.as_ref().is_some_and(|t| t.table.torques.is_some())
    }

    /// The waveforms at a driving-gear torque, N m, and misalignment offset, m: tables
    /// interpolated between their blocks (and between the misalignments of a flanks mesh whose
    /// gears tilt), every other waveform as it is.
    /// A mesh that solves its contact takes it from `previous` where that was solved at the same
    /// rounded misalignment.
    pub fn waveforms_at(&self, torque: f64, misalignment: f64, previous: Option<&Waveforms>) -> Waveforms {
        match &self.tables {
            Some(tables) if self.follows_torque() => {
                let (k, e) = match self.grid() {
                    None => tables.shapes(torque),
                    Some(grid) => {
                        // Stiffness and TE blended in one pass: k then e in one list.
                        let mut both = across(grid, misalignment, |m| {
                            let (mut k, e) = m.tables.table.at_torque(torque);
                            k.extend(e);
                            k
                        });
                        let e = both.split_off(both.len() / 2);
                        tables.shapes_of(both, e)
                    }
                };
                let mut waveforms = Waveforms::new(k, e, self.te_amplitude, self.shares_at(torque, misalignment));
                waveforms.friction_arms = self.arms_at(torque, misalignment);
                waveforms.misalignment = misalignment;
                waveforms.running = self.contact.as_ref().map(|c| c.running_at(misalignment, previous.and_then(|p| p.running.as_ref())));
                waveforms
            }
            _ => self.waveforms.clone(),
        }
    }

    /// At phase phi: k(phi) = k_scale (k_mean + ripple_scale (w_k(phi) - k_mean)),
    /// e(phi) = e_mean + te_scale (w_e(phi) - e_mean) + te_amplitude sin(2 pi phi + te_phase)
    /// and d e / d phi, from one sin/cos pair (this runs in every right-hand side).
    pub fn at(&self, w: &Waveforms, phi: f64) -> (f64, f64, f64) {
        let v = self.at_level(w, phi, phi);
        (v.stiffness, v.ste, v.ste_slope)
    }

    /// The same with the stiffness slope, and a stiffness that jumps (rectangular wave) taken at
    /// `level_phi`: the integrator holds its level over a segment between jumps
    /// (`simulation::jumps`), so that no internal step meets the jump whatever the small
    /// vibratory part of the phase does. A jump has no slope: its energy is the jump's
    /// (`simulation::jumps`).
    #[inline(always)]
    pub fn at_level(&self, w: &Waveforms, phi: f64, level_phi: f64) -> ExcitationValue {
        match &self.tooth_errors {
            None => self.waveforms_at_level(w, phi, level_phi),
            Some(errors) => self.with_tooth_errors(errors, w, phi),
        }
    }

    /// A flanks mesh with tooth errors: its waveforms at the phase the run-outs shift the contact
    /// to, plus the run-outs' and pitch deviations' TE (`tooth_errors`).
    #[inline(never)]
    fn with_tooth_errors(&self, errors: &MeshToothErrors, w: &Waveforms, phi: f64) -> ExcitationValue {
        let (q, dq, runout_te, runout_slope) = errors.shifted_phase(phi);
        let v = self.waveforms_at_level(w, q, q);
        let first_pair = self.pair_shares.as_ref().map_or(0, |(first, _)| *first);
        let (pitch_te, pitch_slope) = errors.pitch_te(q, first_pair, w.pair_shares.len(), |slot, x| on_grid(&w.pair_shares[slot], x));
        let scale = self.te_scale;
        ExcitationValue {
            stiffness: v.stiffness,
            stiffness_slope: v.stiffness_slope * dq,
            ste: v.ste + scale * (runout_te + pitch_te),
            ste_slope: (v.ste_slope + scale * pitch_slope) * dq + scale * runout_slope,
        }
    }

    #[inline(always)]
    fn waveforms_at_level(&self, w: &Waveforms, phi: f64, level_phi: f64) -> ExcitationValue {
        // The phase grows without bound; its fraction gives the same sine, faster and exactly.
        // Waveforms without harmonics (rectangular, tabulated, a constant TE) need none.
        let (s1, c1) = if w.harmonic { (2.0 * PI * fraction(phi)).sin_cos() } else { (0.0, 1.0) };
        let raw = match (&w.stiffness, &w.ste) {
            (Shape::Fourier(k), Shape::Fourier(e)) => fourier_pair(k, e, s1, c1),
            (stiffness, ste) => {
                let (w_k, k_slope) = stiffness.eval_at(if matches!(stiffness, Shape::Rectangular { .. }) { level_phi } else { phi }, s1, c1);
                let (w_e, slope) = ste.eval_at(phi, s1, c1);
                ExcitationValue { stiffness: w_k, stiffness_slope: k_slope, ste: w_e, ste_slope: slope }
            }
        };
        let (sp, cp) = self.te_phase;
        let (s, c) = (s1 * cp + c1 * sp, c1 * cp - s1 * sp);
        let k_ripple = self.k_scale * self.ripple_scale;
        ExcitationValue {
            stiffness: self.k_scale * w.stiffness_mean + k_ripple * (raw.stiffness - w.stiffness_mean),
            stiffness_slope: k_ripple * raw.stiffness_slope,
            ste: w.ste_mean + self.te_scale * (raw.ste - w.ste_mean) + self.te_amplitude * s,
            ste_slope: self.te_scale * raw.ste_slope + 2.0 * PI * self.te_amplitude * c,
        }
    }

    /// The mean stiffness k_scale k_mean of the waveforms.
    pub fn mean_stiffness(&self, w: &Waveforms) -> f64 {
        self.k_scale * w.stiffness_mean
    }

    pub fn mean_ste(&self, w: &Waveforms) -> f64 {
        w.ste_mean
    }

    /// Smallest stiffness over the cycle at the reference load (sampled finely, and at every
    /// table point).
    pub fn minimum_stiffness(&self) -> f64 {
        const SAMPLES: usize = 4096;
        let w = &self.waveforms;
        let mut phases: Vec<f64> = (0..SAMPLES).map(|i| i as f64 / SAMPLES as f64).collect();
        if let Shape::Table(line) = &w.stiffness {
            phases.extend(line.positions());
        }
        phases.into_iter().map(|phi| self.at(w, phi).0).fold(f64::INFINITY, f64::min)
    }

    /// Phases (fractions of the mesh cycle) at which the stiffness jumps: the ends of the
    /// rectangular wave's plateaus; none for continuous waveforms.
    pub fn jumps(&self) -> &[f64] {
        if self.ripple_scale == 0.0 {
            &[]
        } else {
            &self.jump_phases
        }
    }

    /// Number of harmonics that the integrator's step must resolve.
    pub fn harmonics(&self) -> usize {
        let count = |s: &Shape| match s {
            Shape::Fourier(f) => f.harmonics(),
            // Jumps end the integration segments and the level holds within one: nothing to resolve.
            Shape::Rectangular { .. } => 1,
            // Kinks: steps of at most a tenth of the cycle (five harmonics, two steps each).
            Shape::ContactLines { .. } | Shape::Table(_) => 5,
        };
        count(&self.waveforms.stiffness).max(count(&self.waveforms.ste)).max(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_contact_line_table_equals_the_contact_lines() {
        for (eps_alpha, eps_beta) in [(1.55, 1.87), (1.4, 0.3), (2.0, 1.0), (1.62, 2.41), (1.3, 0.999999)] {
            let exact = Shape::ContactLines { mean: 3.0e8, eps_alpha, eps_beta };
            let table = exact.as_table();
            for i in 0..2000 {
                let phi = -3.0 + 7.0 * i as f64 / 1999.0 + 1e-4;
                let (a, b) = (exact.eval(phi), table.eval(phi));
                assert!((a.0 - b.0).abs() < 1e-9 * 3.0e8, "eps {eps_alpha} {eps_beta} phi {phi}: {a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn the_polyline_interpolates_between_its_points_and_round_the_cycle() {
        // Points closer together than a grid cell, one at 0, one just below 1.
        let positions = vec![0.0, 0.003, 0.005, 0.4, 0.41, 0.999];
        let values = vec![2.0, -1.0, 4.0, 0.5, 3.0, 7.0];
        let line = Polyline::new(positions.clone(), values.clone());
        let n = positions.len();
        for i in 0..=20000 {
            let x = i as f64 / 20001.0;
            // The bracketing points by a plain search, the closing line from p_n-1 to 1 + p_0.
            let k = positions.iter().rposition(|&p| p <= x).expect("p_0 = 0");
            let (p0, v0) = (positions[k], values[k]);
            let (p1, v1) = if k + 1 < n { (positions[k + 1], values[k + 1]) } else { (1.0 + positions[0], values[0]) };
            let slope = (v1 - v0) / (p1 - p0);
            let (v, s) = line.eval(x);
            assert!((v - (v0 + slope * (x - p0))).abs() < 1e-12 && (s - slope).abs() < 1e-9 * slope.abs().max(1.0), "x {x}: {v} {s}");
        }
        // Without a point at 0 the first piece is the closing line.
        let line = Polyline::new(vec![0.25, 0.75], vec![1.0, 3.0]);
        assert!((line.eval(0.0).0 - 2.0).abs() < 1e-15 && (line.eval(0.9).0 - 2.4).abs() < 1e-15);
        assert!((line.mean - 2.0).abs() < 1e-15);
    }

    #[test]
    fn the_joint_fourier_evaluation_equals_the_separate_ones() {
        let k = FourierSeries { mean: 4e8, cos: vec![1e7, -3e6, 2e5], sin: vec![5e6] };
        let e = FourierSeries { mean: 1e-6, cos: vec![-2e-7], sin: vec![1e-7, 0.0, 0.0, 4e-8, 1e-8] };
        for i in 0..500 {
            let phi = -2.0 + 5.0 * i as f64 / 499.0;
            let (s1, c1) = (2.0 * PI * phi).sin_cos();
            let v = fourier_pair(&k, &e, s1, c1);
            let ((k1, ks), (e1, s)) = (k.eval_at(s1, c1), e.eval_at(s1, c1));
            assert!((v.stiffness - k1).abs() < 1e-12 * 4e8 && (v.stiffness_slope - ks).abs() < 1e-11 * 4e8, "{phi}");
            assert!((v.ste - e1).abs() < 1e-20 && (v.ste_slope - s).abs() < 1e-18, "{phi}");
        }
    }

    #[test]
    fn fraction_is_phi_minus_floor() {
        for phi in [-2.75, -1.0, -1e-3, 0.0, 0.25, 1.0, 3.5, 123456.125, -98765.5] {
            assert_eq!(fraction(phi), phi - phi.floor(), "{phi}");
        }
    }
}
