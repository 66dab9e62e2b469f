//! A flanks mesh's contact prepared for the right-hand side: the tooth force at the
//! instantaneous phase and approach delta (`flank_contact` solves the approach for a force; here
//! the approach gives the force), from the potential V = sum_i k_i max(0, delta - g_i)^2 / 2 of
//! its points, F = dV/d(delta).
//! - A spur mesh exactly. Each pair's line lies across the face at one place x on the path, so
//!   the gaps of its points are the pair's profile separation P(x) plus the slices' lead
//!   separations L_s, which are the same at every phase: with L sorted and summed once,
//!   F = sum_k c_k S(delta - P_k), S(d) = sum_s max(0, d - L_s), one search per pair.
//! - A helical mesh, whose lines cross the slices at places that move with the phase, point by
//!   point: each point's stiffness and gap exact at phase nodes and linear between (`PhaseNodes`),
//!   so that the force dV/d(delta) and the reaction on the phase -dV/dphi belong to one potential
//!   and which points touch is decided at the instantaneous phase and approach.

use super::flank_contact::FlankContact;
use super::friction::{FrictionArms, Sliding};

/// Phase nodes over the cycle of a helical mesh: a point's gap, linear between them, is within
/// rounding of the exact one where the profiles are smooth, and within a few nanometres across a
/// relief's start.
const NODES: usize = 128;

/// The contact of one side's flanks at an approach delta.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Engagement {
    /// The normal force F, N, and its stiffness dF/d(delta), N/m.
    pub force: f64,
    pub stiffness: f64,
    /// V, J, and dV/dphi at the approach held, J per cycle.
    pub energy: f64,
    pub energy_rate: f64,
    /// How the TE at which the tangent meets zero force moves along the phase, m per cycle
    /// (where none touches, the nearest point's gap).
    pub gap_rate: f64,
    /// The nearest gap (the approach at which the flanks meet) and that point's stiffness.
    pub nearest_gap: f64,
    pub nearest_stiffness: f64,
    /// The friction arms of the loads under the sliding given (`friction`).
    pub arms: FrictionArms,
}

/// One side's flanks ready for the right-hand side, at a misalignment offset.
#[derive(Debug, Clone, PartialEq)]
pub enum RunningFlanks {
    Spur(SpurFace),
    Helical(PhaseNodes),
}

/// A spur mesh's slices: their lead separations sorted, with per count j the sums over the first
/// j of L and L^2, and each slice's place z across the face.
#[derive(Debug, Clone, PartialEq)]
pub struct SpurFace {
    offset: f64,
    leads: Vec<f64>,
    sums: Vec<[f64; 2]>,
    places: Vec<f64>,
}

/// A helical mesh's points over the NODES cells of its cycle. Each point (a pair's line in a
/// slice) has its stiffness k, gap g, place s from the pitch point and z across the face exact at
/// the cells' ends and linear between: which points touch is decided at the instantaneous phase,
/// not at a node's. Per cell the points that stay at one z (the line crosses the whole slice)
/// are sorted by their largest gap over it, with the sums over the first j that make the contact
/// of the points touching throughout the cell a polynomial in the approach, the phase and the
/// misalignment offset (`Sums`): an evaluation is a search, those sums, and one by one the few
/// points whose gap the approach lies within over the cell and the points where a line enters
/// or leaves the path.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseNodes {
    /// Per cell, its points at one z, sorted: `Point`; their largest gaps beside (what the search
    /// reads).
    points: Vec<Point>,
    highs: Vec<f64>,
    /// Per cell, per count j of its sorted points (0 to n), the sums over the first j.
    sums: Vec<Sums>,
    /// Where each cell's points start in `points` (and the end); its sums start at cells[i] + i.
    cells: Vec<usize>,
    /// Per cell, the points where a line enters or leaves the path (their z moves), and where
    /// each cell's start in it.
    ends: Vec<Point>,
    end_cells: Vec<usize>,
    /// Per cell, the largest change of a point's gap over it, m.
    spread: Vec<f64>,
    /// The gap a misalignment offset of 1 m adds per m of z (`FlankContact::misalignment_gap`),
    /// and the largest |z|, m.
    tilt: f64,
    half_width: f64,
}

/// A point over one cell: k, g, s, z at the cell's start and their changes over it, and its gap's
/// largest and least value over the cell (without a misalignment offset).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    k: f64,
    dk: f64,
    g: f64,
    dg: f64,
    s: f64,
    ds: f64,
    z: f64,
    dz: f64,
    high: f64,
    low: f64,
}

/// Sums over points at one z of k0 (1, g0, g0^2, dg, g0 dg, dg^2, z, g0 z, z^2, z dg) and of dk
/// times the same: with k = k0 + w dk and d = delta - (g0 + t z) - w dg at w in the cell and the
/// misalignment's gap t per m of z, sum k d, sum k, sum k d^2, sum dk d^2 and sum k d dg are
/// polynomials in delta, w and t with these coefficients.
type Sums = [f64; 20];

/// The sums a cell's contact takes, per point or all at once: sum k d, sum k, sum k d^2,
/// sum dk d^2 and sum k d g' (the last two per unit of the cell's w).
#[derive(Debug, Clone, Copy, Default)]
struct Contact {
    force: f64,
    stiffness: f64,
    kd2: f64,
    dkd2: f64,
    kddg: f64,
}

impl Point {
    /// Its contribution at w with the misalignment's gap `tilt` per m of z.
    #[inline(always)]
    fn add(&self, w: f64, approach: f64, tilt: f64, c: &mut Contact) {
        let d = approach - (self.g + w * self.dg + tilt * (self.z + w * self.dz));
        if d <= 0.0 {
            return;
        }
        let k = self.k + w * self.dk;
        let load = k * d;
        c.force += load;
        c.stiffness += k;
        c.kd2 += load * d;
        c.dkd2 += self.dk * d * d;
        c.kddg += load * (self.dg + tilt * self.dz);
    }
}

impl Contact {
    /// The points of `sums` touching throughout the cell, at w with the misalignment's gap t per m
    /// of z.
    fn of(sums: &Sums, w: f64, delta: f64, t: f64) -> Contact {
        // The sums of the gap G = g0 + t z in place of g0 (dG = dg: these points keep their z).
        let shifted = |s: &[f64]| -> [f64; 6] {
            let [one, g, g2, dg, gdg, dg2, z, gz, z2, zdg] = s.try_into().expect("ten sums per weight");
            [one, g + t * z, g2 + 2.0 * t * gz + t * t * z2, dg, gdg + t * zdg, dg2]
        };
        let [k, kg, kg2, kdg, kgdg, kdg2] = shifted(&sums[..10]);
        let [dk, dkg, dkg2, dkdg, dkgdg, dkdg2] = shifted(&sums[10..]);
        // With D = delta - G0: sum k0 D = delta k - kg, sum k0 D^2 = delta^2 k - 2 delta kg + kg2,
        // sum k0 D dg = delta kdg - kgdg; and alike for dk.
        let (kd, dkd) = (delta * k - kg, delta * dk - dkg);
        let (kd2, dkd2) = (delta * delta * k - 2.0 * delta * kg + kg2, delta * delta * dk - 2.0 * delta * dkg + dkg2);
        let (kddg, dkddg) = (delta * kdg - kgdg, delta * dkdg - dkgdg);
        // d = D - w dg, k = k0 + w dk.
        let dkd2_w = dkd2 - 2.0 * w * dkddg + w * w * dkdg2;
        Contact {
            force: kd + w * (dkd - kdg) - w * w * dkdg,
            stiffness: k + w * dk,
            kd2: kd2 - 2.0 * w * kddg + w * w * kdg2 + w * dkd2_w,
            dkd2: dkd2_w,
            kddg: kddg - w * kdg2 + w * (dkddg - w * dkdg2),
        }
    }
}

impl RunningFlanks {
    /// `contact`'s flanks, a spur mesh's with the misalignment `offset` added (m; a helical mesh
    /// takes its offset where it runs).
    pub fn new(contact: &FlankContact, offset: f64) -> RunningFlanks {
        if contact.is_spur() {
            let mut slices = contact.slice_leads(offset);
            slices.sort_by(|a, b| a.1.total_cmp(&b.1));
            let mut sums = vec![[0.0; 2]];
            for &(_, lead) in &slices {
                let [l, l2] = *sums.last().expect("starts with zeros");
                sums.push([l + lead, l2 + lead * lead]);
            }
            let (places, leads) = slices.into_iter().unzip();
            return RunningFlanks::Spur(SpurFace { offset, leads, sums, places });
        }
        let (pairs, phase_offset) = contact.helical_pairs();
        let slices = contact.slice_leads(0.0).len();
        let node = |i: usize| -> Vec<[f64; 4]> {
            let phi = i as f64 / NODES as f64 + phase_offset;
            let points = pairs.clone().flat_map(|k| (0..slices).map(move |slice| (k, slice)));
            points
                .map(|(k, slice)| {
                    let (p, _) = contact.helical_point(phi + k as f64, slice, 0.0);
                    [p.stiffness, p.gap, p.from_pitch_point, p.z]
                })
                .collect()
        };
        let nodes: Vec<Vec<[f64; 4]>> = (0..=NODES).map(node).collect();
        let (mut points, mut sums, mut cells, mut spread) = (Vec::new(), Vec::new(), vec![0], Vec::new());
        let (mut ends, mut end_cells) = (Vec::new(), vec![0]);
        for pair in nodes.windows(2) {
            let cell: Vec<Point> = pair[0]
                .iter()
                .zip(&pair[1])
                .filter(|(a, b)| a[0] > 0.0 || b[0] > 0.0)
                .map(|(a, b)| Point {
                    k: a[0],
                    dk: b[0] - a[0],
                    g: a[1],
                    dg: b[1] - a[1],
                    s: a[2],
                    ds: b[2] - a[2],
                    z: a[3],
                    dz: b[3] - a[3],
                    high: a[1].max(b[1]),
                    low: a[1].min(b[1]),
                })
                .collect();
            // A line that crosses the whole slice at both ends of the cell keeps its z (to
            // rounding: the place is computed at each end).
            let keeps_z = |p: &Point| p.dz.abs() <= 1e-12 * contact.width();
            let (mut whole, moving): (Vec<Point>, Vec<Point>) =
                cell.into_iter().map(|p| if keeps_z(&p) { Point { dz: 0.0, ..p } } else { p }).partition(|p| p.dz == 0.0);
            whole.sort_by(|a, b| a.high.total_cmp(&b.high));
            let mut sum = [0.0; 20];
            sums.push(sum);
            for p in &whole {
                let terms = [1.0, p.g, p.g * p.g, p.dg, p.g * p.dg, p.dg * p.dg, p.z, p.g * p.z, p.z * p.z, p.z * p.dg];
                for (t, term) in terms.iter().enumerate() {
                    sum[t] += p.k * term;
                    sum[10 + t] += p.dk * term;
                }
                sums.push(sum);
            }
            spread.push(whole.iter().map(|p| p.high - p.low).fold(0.0, f64::max));
            points.extend(whole);
            cells.push(points.len());
            ends.extend(moving);
            end_cells.push(ends.len());
        }
        let half_width = 0.5 * contact.width();
        let highs = points.iter().map(|p| p.high).collect();
        RunningFlanks::Helical(PhaseNodes { points, highs, sums, cells, ends, end_cells, spread, tilt: contact.misalignment_gap(1.0), half_width })
    }

    /// Whether it serves the misalignment offset (m): a spur mesh's face is sorted for one.
    pub fn serves(&self, offset: f64) -> bool {
        match self {
            RunningFlanks::Spur(s) => s.offset == offset,
            RunningFlanks::Helical(_) => true,
        }
    }

    /// The contact at mesh phase phi (a spur mesh's pairs at `level`, `FlankContact::walk`) and
    /// approach delta, a helical mesh's at the misalignment `offset`, a spur mesh's pairs' gaps
    /// raised by `pair_gap` of the number of the teeth they join (their pitch deviations), the
    /// friction arms under `sliding`.
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn engage(
        &self,
        contact: &FlankContact,
        phi: f64,
        level: f64,
        approach: f64,
        offset: f64,
        pair_gap: Option<&dyn Fn(i64) -> f64>,
        sliding: Option<&Sliding>,
    ) -> Engagement {
        match self {
            RunningFlanks::Spur(face) => face.engage(contact, phi, level, approach, pair_gap, sliding),
            RunningFlanks::Helical(nodes) => nodes.engage(phi, approach, offset, sliding),
        }
    }
}

impl SpurFace {
    #[inline]
    fn engage(
        &self,
        contact: &FlankContact,
        phi: f64,
        level: f64,
        approach: f64,
        pair_gap: Option<&dyn Fn(i64) -> f64>,
        sliding: Option<&Sliding>,
    ) -> Engagement {
        let mut e = Engagement { nearest_gap: f64::INFINITY, ..Engagement::default() };
        let (mut weighted_rate, mut nearest_rate) = (0.0, 0.0);
        let cycle = contact.cycle(phi, level) as i64;
        let first_lead = self.leads[0];
        contact.spur_pairs(phi, level, |p| {
            let gap = p.gap + pair_gap.map_or(0.0, |g| g(cycle - p.pair));
            if gap + first_lead < e.nearest_gap {
                (e.nearest_gap, e.nearest_stiffness, nearest_rate) = (gap + first_lead, p.stiffness, p.gap_rate);
            }
            let d = approach - gap;
            if d <= first_lead {
                return;
            }
            let j = self.leads.partition_point(|&l| l < d);
            let [l, l2] = self.sums[j];
            let touching = j as f64;
            // S = sum (d - L_s) and Q = sum (d - L_s)^2 / 2 over the touching slices.
            let (s, q) = (touching * d - l, 0.5 * (touching * d * d - 2.0 * d * l + l2));
            let load = p.stiffness * s;
            e.force += load;
            e.stiffness += p.stiffness * touching;
            e.energy += p.stiffness * q;
            // The leads are the same at every phase: dV/dphi = c' Q - c P' S.
            e.energy_rate += p.stiffness_rate * q - p.stiffness * p.gap_rate * s;
            weighted_rate += load * p.gap_rate;
            if let Some(sliding) = sliding {
                // Each touching slice against its own sliding (tilts slide the face's ends
                // apart): its loss is never negative.
                for (lead, &z) in self.leads[..j].iter().zip(&self.places) {
                    e.arms.add_at(p.stiffness * (d - lead), p.from_pitch_point, z, sliding);
                }
            }
        });
        if e.force > 0.0 {
            e.gap_rate = weighted_rate / e.force;
            e.arms = e.arms.scaled(1.0 / e.force);
        } else {
            e.gap_rate = nearest_rate;
        }
        e
    }
}

impl PhaseNodes {
    #[inline]
    fn engage(&self, phi: f64, approach: f64, offset: f64, sliding: Option<&Sliding>) -> Engagement {
        let cell = (phi - phi.floor()) * NODES as f64;
        let i = (cell as usize).min(NODES - 1);
        let w = cell - i as f64;
        let tilt = self.tilt * offset;
        let points = &self.points[self.cells[i]..self.cells[i + 1]];
        let ends = &self.ends[self.end_cells[i]..self.end_cells[i + 1]];
        // The points touching throughout the cell (whatever their z makes of the misalignment)
        // from the sums, then one by one those whose gap the approach may lie within over the
        // cell (beyond them none touches), and the lines' ends.
        let margin = tilt.abs() * self.half_width;
        let highs = &self.highs[self.cells[i]..self.cells[i + 1]];
        // Under load most points touch throughout: no search then.
        let sure = if highs.last().is_some_and(|&h| h < approach - margin) { highs.len() } else { highs.partition_point(|&h| h < approach - margin) };
        let mut c = Contact::of(&self.sums[self.cells[i] + i + sure], w, approach, tilt);
        let reach = approach + self.spread[i] + margin;
        let near = highs[sure..].iter().take_while(|&&h| h < reach).count();
        for p in points[sure..sure + near].iter().chain(ends) {
            p.add(w, approach, tilt, &mut c);
        }
        let touching = points[..sure + near].iter().chain(ends);
        let per_cycle = NODES as f64;
        let mut e = Engagement {
            force: c.force,
            stiffness: c.stiffness,
            energy: 0.5 * c.kd2,
            // dV/dphi = sum (k' d / 2 - k g') d.
            energy_rate: per_cycle * (0.5 * c.dkd2 - c.kddg),
            ..Engagement::default()
        };
        if c.force > 0.0 {
            e.gap_rate = per_cycle * c.kddg / c.force;
            if let Some(sliding) = sliding {
                for p in touching {
                    let z = p.z + w * p.dz;
                    let d = approach - (p.g + w * p.dg + tilt * z);
                    if d > 0.0 {
                        e.arms.add_at((p.k + w * p.dk) * d, p.s + w * p.ds, z, sliding);
                    }
                }
                e.arms = e.arms.scaled(1.0 / c.force);
            }
            return e;
        }
        // Apart: the nearest point on the path.
        e.nearest_gap = f64::INFINITY;
        for p in points.iter().chain(ends) {
            let (k, gap) = (p.k + w * p.dk, p.g + w * p.dg + tilt * (p.z + w * p.dz));
            if k > 0.0 && gap < e.nearest_gap {
                (e.nearest_gap, e.nearest_stiffness, e.gap_rate) = (gap, k, per_cycle * (p.dg + tilt * p.dz));
            }
        }
        e
    }
}
