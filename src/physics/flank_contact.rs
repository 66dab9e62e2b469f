//! The loaded tooth contact of a cylindrical mesh from its flanks (`waveform = "flanks"`).
//!
//! The plane of action holds the contact lines of the tooth pairs: in base pitches, pair k lies
//! at xi = phi + k + eps_beta u over the face width u in [0, 1] (the lines of the contact-line
//! waveform), and touches where 0 <= xi <= eps_alpha. The face width is cut into slices; where a
//! line crosses a slice it is one spring (a point of contact) whose stiffness is the single-pair
//! stiffness per unit face width integrated exactly over the part of the slice it crosses, and
//! whose initial separation is the sum of both flanks' modifications and the misalignment at the
//! middle of that part. At a normal force F the approach delta of the gears solves
//! sum_i k_i max(0, delta - g_i) = F (a point that does not touch carries nothing): delta is the
//! loaded transmission error and sum of the touching k_i the mesh stiffness dF/d(delta).
//!
//! The single-pair stiffness along the path, c(x) = c_max (1 - a (2x - 1)^2) with x the fraction
//! of the path of contact, is highest mid-path and lower toward tip and root, as the single-pair
//! curves of the tooth-stiffness literature; its two numbers keep both of ISO 6336-1's: the
//! maximum is the single stiffness c' and the mesh mean sum c over the cycle is
//! c_gamma_alpha = c' (0.75 eps_alpha + 0.25) ([ISO 6336-1] clause 9), which holds for
//! a = 0.75 (eps_alpha - 1) / eps_alpha. A given `k_mean` scales c to it. Stiffnesses are taken
//! in the normal plane (c / cos^2 beta_b per unit face width, as `stiffness::mean_mesh_stiffness`),
//! separations along the tooth normal (cos beta_b times the transverse modification).
//!
//! The back flanks (`back_flanks`), which touch when the load reverses, are a contact like the
//! driving flanks with the same modifications, their path run the other way.

use super::friction::FrictionArms;
use super::geometry::MeshGeometry;
use super::mesh::MeshKind;
use super::plausibility::{contact_stress_per_root_force, slip, CONTACT_STRESS_WARNED};
use super::tooth_errors::MeshToothErrors;
use crate::model::{FlankModifications, Gear};
use crate::train::table::MeshTable;
use crate::units::readable;

/// The grid the contact is solved onto: normal forces uniform in contact stress up to the
/// largest, and phases over the mesh cycle.
const GRID_FORCES: usize = 16;
const GRID_PHASES: usize = 64;

/// The contact solved onto the grid, as the torque tables of a tabulated mesh take it, with the
/// contact's indicators beside.
#[derive(Debug, Clone, PartialEq)]
pub struct FlankTables {
    /// Driving-gear torques, the stiffness dF/d(delta) and the loaded TE delta at each block's own
    /// force: a loaded table (`TableTe::Loaded`: the simulation runs on the tangent at that force).
    pub table: MeshTable,
    /// Per block, per phase: K_Hbeta and the loaded contact ratio.
    pub face_load_factor: Vec<Vec<f64>>,
    pub pairs_in_contact: Vec<Vec<f64>>,
    /// The pair of slot 0 (pair k = first_pair + s in slot s).
    pub first_pair: i64,
    /// Per pair slot, per block: the pair's share of the mesh stiffness at the phases and at 1
    /// (what its tooth errors weigh by).
    pub pair_shares: Vec<Vec<Vec<f64>>>,
    /// Per block, per phase: the friction arms of the solved loads (`friction::FrictionArms`).
    pub friction_arms: [Vec<Vec<f64>>; 3],
    /// The gears' tooth errors, which the running mesh adds (`ContactSolver` gives them).
    pub tooth_errors: Option<MeshToothErrors>,
    /// The contact itself, which a running mesh solves where the integrator is.
    pub contact: FlankContact,
    /// The common face width the contact lines run across, m.
    pub width: f64,
}

/// A tooth pair's contact line within one slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// Normal-plane stiffness, N/m.
    pub stiffness: f64,
    /// Initial separation along the tooth normal, m.
    pub gap: f64,
    pub slice: usize,
    /// The part of the face width the line crosses in this slice within the path of contact, m.
    pub width: f64,
    /// The tooth pair: pair k entered the path k cycles before pair 0.
    pub pair: i64,
    /// Where the point lies: along the path of contact from the pitch point, m (toward the
    /// driving gear's tip), and across the face from its middle toward +z, m.
    pub from_pitch_point: f64,
    pub z: f64,
}

/// The loaded contact at one mesh phase and one normal force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadedContact {
    /// Approach of the flanks along the tooth normal: the loaded transmission error, m.
    pub approach: f64,
    /// dF / d(approach) of the touching points, N/m.
    pub stiffness: f64,
    /// K_Hbeta: the largest load of a slice over its share of the force by its stiffness (the
    /// largest load per unit face width over the mean F / b where the stiffness is uniform).
    pub face_load_factor: f64,
    /// The loaded contact ratio: the touching contact-line width over the face width (the
    /// number of tooth pairs in contact of a spur pair).
    pub pairs_in_contact: f64,
    /// How many of the points sorted by gap touch (the first ones).
    pub touching: usize,
}

/// The contact solved at one phase and force of the grid: with each pair slot's share of the
/// stiffness and the friction arms of the points' loads.
#[derive(Debug, Clone, PartialEq)]
pub struct GridPoint {
    pub contact: LoadedContact,
    pub shares: Vec<f64>,
    pub arms: FrictionArms,
}

/// The flanks of one mesh, ready to be solved at any phase and force.
#[derive(Debug, Clone, PartialEq)]
pub struct FlankContact {
    /// Common face width b, m, and the number of slices across it.
    width: f64,
    slices: usize,
    eps_alpha: f64,
    eps_beta: f64,
    /// Length of the path of contact in the transverse plane, m, and the pitch point's place on
    /// it, base pitches from its start.
    path_length: f64,
    pitch_point: f64,
    base_pitch: f64,
    cos_beta_b: f64,
    /// c(x) = peak (1 - arch (2x - 1)^2), normal plane, N/m per m of face width.
    peak: f64,
    arch: f64,
    /// The driving gear's flanks, then the driven gear's, and their face widths.
    flanks: [FlankModifications; 2],
    face_widths: [f64; 2],
    misalignment: f64,
    lean: f64,
    /// The back flanks (`back_flanks`): their path runs from the driving gear's tip, `phase_offset`
    /// cycles on from the driving flanks' phase.
    back: bool,
    phase_offset: f64,
}

/// A tooth pair of a spur mesh at one phase (`FlankContact::spur_pairs`): its stiffness per slice
/// (N/m) and the profiles' separation (m) with their rates along the phase (per cycle), and its
/// place from the pitch point (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SpurPair {
    pub pair: i64,
    pub stiffness: f64,
    pub stiffness_rate: f64,
    pub gap: f64,
    pub gap_rate: f64,
    pub from_pitch_point: f64,
}

/// The integral of 1 - a (2x - 1)^2 from x0 to x1, Delta (1 - a ((2 x_m - 1)^2 + Delta^2 / 3))
/// with Delta = x1 - x0 and x_m their middle: no difference of two nearly equal numbers.
fn arch_integral(x0: f64, x1: f64, arch: f64) -> f64 {
    let (delta, middle) = (x1 - x0, 0.5 * (x0 + x1));
    delta * (1.0 - arch * ((2.0 * middle - 1.0).powi(2) + delta * delta / 3.0))
}

/// K_Hbeta of the slices' (load, stiffness) under the force F of total stiffness sum k: a slice's
/// load over its share of the force by its stiffness, F k_j / sum k. With the stiffness uniform
/// across the face (a spur pair) that is the load per unit face width over the mean, ISO
/// 6336-1's definition; a helical pair's instantaneous contact lines, whose stiffness differs
/// between slices, then count 1.
fn face_load_factor(slices: &[(f64, f64)], force: f64, total_stiffness: f64) -> f64 {
    if force > 0.0 {
        slices.iter().filter(|s| s.1 > 0.0).map(|&(load, k)| load / (force * k / total_stiffness)).fold(0.0, f64::max)
    } else {
        1.0
    }
}

/// What a mesh sets of its contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSettings {
    pub slices: u32,
    /// The equivalent misalignment F_betax, m.
    pub misalignment: f64,
    /// +1 where a contact line runs further along the path of contact toward +z (a right-hand
    /// driving gear turning counter-clockwise about +z in the mesh's frame), -1 the other way:
    /// `lean(hand, sense)`.
    pub lean: f64,
}

/// A right-hand (hand +1) helix climbs +z as it turns counter-clockwise, and the path of contact
/// runs the way the driving gear's flank moves (for internal teeth as for external): for a
/// right-hand driving gear turning counter-clockwise (sense +1) the part of a contact line nearer
/// +z lies further along the path. The sense is that of the train's kinematics (a positive
/// reference speed), as for the tooth normal. A spur gear (hand 0) has no lean to give; +1 then,
/// which its eps_beta = 0 makes irrelevant.
pub fn lean(hand: f64, sense: f64) -> f64 {
    if hand * sense < 0.0 {
        -1.0
    } else {
        1.0
    }
}

/// The separation a profile modification makes at x_g along the gear's active profile (0 at the
/// start of its active profile, 1 at its tip), transverse, m, and its derivative in x_g.
fn profile_separation(f: &FlankModifications, x_g: f64, path_length: f64) -> (f64, f64) {
    // A linear relief of `amount` over `length` at `distance` from its end of the profile, and
    // its rate per unit of that distance.
    let linear = |amount: f64, length: f64, distance: f64| {
        if amount == 0.0 || distance >= length {
            (0.0, 0.0)
        } else {
            (amount * (1.0 - distance / length), -amount / length)
        }
    };
    let (tip, tip_rate) = linear(f.tip_relief, f.tip_relief_length, (1.0 - x_g) * path_length);
    let (root, root_rate) = linear(f.root_relief, f.root_relief_length, x_g * path_length);
    let value = tip + root + f.profile_crowning * (2.0 * x_g - 1.0).powi(2) + f.profile_slope * (x_g - 0.5);
    let rate = (root_rate - tip_rate) * path_length + 4.0 * f.profile_crowning * (2.0 * x_g - 1.0) + f.profile_slope;
    (value, rate)
}

/// The separation a lead modification makes at z from the middle of the gear's face width b_g, m.
fn lead_separation(f: &FlankModifications, z: f64, face_width: f64) -> f64 {
    let end = if f.end_relief == 0.0 { 0.0 } else { f.end_relief * (1.0 - (0.5 * face_width - z.abs()) / f.end_relief_length).max(0.0) };
    f.lead_crowning * (2.0 * z / face_width).powi(2) + f.helix_slope * z / face_width + end
}

/// The amounts and lengths of a gear's modifications against its teeth: a number beyond the
/// module or the path is refused, with the unit it was perhaps meant in.
fn check_flanks(gear: &Gear, path_length: f64) -> Result<(), String> {
    let Some(f) = gear.flanks else { return Ok(()) };
    let module = gear.normal_module;
    let amounts = [
        ("tip_relief", f.tip_relief),
        ("root_relief", f.root_relief),
        ("profile_crowning", f.profile_crowning),
        ("profile_slope", f.profile_slope),
        ("lead_crowning", f.lead_crowning),
        ("helix_slope", f.helix_slope),
        ("end_relief", f.end_relief),
    ];
    for (key, amount) in amounts {
        if amount.abs() > 0.2 * module {
            return Err(format!(
                "gear '{}': {key} = {} m is more than a fifth of the normal module {} m: flank modifications are micrometres{}",
                gear.name,
                readable(amount),
                readable(module),
                slip(amount, |v| v.abs() <= 0.2 * module, "m")
            ));
        }
    }
    let lengths = [
        ("tip_relief", f.tip_relief, "tip_relief_length", f.tip_relief_length, path_length, "the path of contact"),
        ("root_relief", f.root_relief, "root_relief_length", f.root_relief_length, path_length, "the path of contact"),
        ("end_relief", f.end_relief, "end_relief_length", f.end_relief_length, 0.5 * gear.face_width, "half the face width"),
    ];
    for (amount_key, amount, key, length, limit, what) in lengths {
        if amount != 0.0 && length <= 0.0 {
            return Err(format!("gear '{}': {amount_key} = {} m needs {key} > 0, the length it runs over", gear.name, readable(amount)));
        }
        if length > limit {
            return Err(format!(
                "gear '{}': {key} = {} m exceeds {what}, {} m{}",
                gear.name,
                readable(length),
                readable(limit),
                slip(length, |v| v <= limit, "m")
            ));
        }
    }
    Ok(())
}

impl FlankContact {
    /// The contact of the driving gear `a` with the driven gear `b` whose mean normal-plane mesh
    /// stiffness is `k_mean` (N/m, given or ISO 6336-1).
    pub fn new(a: &Gear, b: &Gear, geometry: &MeshGeometry, k_mean: f64, settings: MeshSettings) -> Result<FlankContact, String> {
        let MeshSettings { slices, misalignment, lean } = settings;
        let eps_alpha = geometry.transverse_contact_ratio;
        let path_length = eps_alpha * geometry.transverse_base_pitch;
        check_flanks(a, path_length)?;
        check_flanks(b, path_length)?;
        let module = a.normal_module;
        if misalignment.abs() > 0.2 * module {
            return Err(format!(
                "misalignment = {} m is more than a fifth of the normal module {} m: a misalignment across the face width is micrometres{}",
                readable(misalignment),
                readable(module),
                slip(misalignment, |v| v.abs() <= 0.2 * module, "m")
            ));
        }
        let width = a.face_width.min(b.face_width);
        // ISO 6336-1 gives c' and c_gamma_alpha (for eps_alpha >= 1.2); the arch keeps both, and
        // an eps_alpha below 1, which ISO's form does not cover, keeps a uniform c. k_mean and
        // so the peak are normal-plane values already (c' / cos^2 beta_b per unit face width).
        let arch = (0.75 * (eps_alpha - 1.0) / eps_alpha).clamp(0.0, 0.75);
        let peak = k_mean / (width * eps_alpha * (1.0 - arch / 3.0));
        // A helix so small that its lines cross a slice by less than rounding is a spur gear.
        let eps_beta = if geometry.overlap_ratio < 1e-9 { 0.0 } else { geometry.overlap_ratio };
        Ok(FlankContact {
            width,
            slices: slices as usize,
            eps_alpha,
            eps_beta,
            path_length,
            pitch_point: geometry.approach_path / geometry.transverse_base_pitch,
            base_pitch: geometry.transverse_base_pitch,
            cos_beta_b: geometry.base_helix_angle.cos(),
            peak,
            arch,
            flanks: [a.flanks.unwrap_or_default(), b.flanks.unwrap_or_default()],
            face_widths: [a.face_width, b.face_width],
            misalignment,
            lean,
            back: false,
            phase_offset: 0.0,
        })
    }

    /// The back flanks of the same teeth, which touch when the load reverses (coast,
    /// regeneration): the same modifications and stiffness, their path of contact run the other
    /// way (from the driving gear's tip to its root as the gears turn on) and the misalignment
    /// mirrored. A pair's back flanks pass their pitch point half a base pitch after its driving
    /// flanks pass theirs, as teeth of equal thickness and space on the working pitch circle do
    /// (profile shifts and the backlash move that by a small part of a cycle).
    pub fn back_flanks(&self) -> FlankContact {
        let pitch_point = self.eps_alpha - self.pitch_point;
        let offset = pitch_point - self.pitch_point - 0.5;
        FlankContact { back: true, pitch_point, phase_offset: offset - offset.floor(), ..self.clone() }
    }

    /// The phases (fractions of the cycle) where a spur mesh's pairs enter and leave the path, and
    /// with `pitch_point` where they pass the pitch point (their sliding reverses): its
    /// right-hand side's jumps. None for a helical mesh, whose lines enter gradually.
    pub fn jumps(&self, pitch_point: bool) -> Vec<f64> {
        if self.eps_beta != 0.0 {
            return Vec::new();
        }
        let mut places = vec![0.0, self.eps_alpha];
        if pitch_point {
            places.push(self.pitch_point);
        }
        places.into_iter().map(|p| p - self.phase_offset).map(|p| p - p.floor()).collect()
    }

    /// K_Hbeta and the loaded contact ratio at mesh phase phi and approach delta (a spur mesh's
    /// pairs at `level`, the misalignment `offset` added, each pair's gap raised by `pair_gap` of
    /// the number of the teeth it joins): what `solve` gives at the force the approach makes.
    pub fn indicators(&self, phi: f64, level: f64, approach: f64, offset: f64, pair_gap: Option<&dyn Fn(i64) -> f64>) -> (f64, f64) {
        let cycle = self.cycle(phi, level) as i64;
        let (mut slices, mut force, mut total, mut width) = (vec![(0.0, 0.0); self.slices], 0.0, 0.0, 0.0);
        self.walk(phi, level, offset, |p| {
            let gap = p.gap + pair_gap.map_or(0.0, |g| g(cycle - p.pair));
            let load = p.stiffness * (approach - gap).max(0.0);
            if load > 0.0 {
                width += p.width;
            }
            slices[p.slice].0 += load;
            slices[p.slice].1 += p.stiffness;
            force += load;
            total += p.stiffness;
        });
        (face_load_factor(&slices, force, total), width / self.width)
    }

    /// The single-pair stiffness per unit face width at x along the path of contact, normal
    /// plane, N/m^2.
    pub fn pair_stiffness(&self, x: f64) -> f64 {
        self.peak * (1.0 - self.arch * (2.0 * x - 1.0).powi(2))
    }

    /// The initial separation along the tooth normal at x along the path of contact (0 its start,
    /// 1 its end) and z from the middle of the face width, m. On the driving flanks the path runs
    /// from the driven gear's tip (the driving gear's root) to the driving gear's tip; on the back
    /// flanks the other way, and the misalignment that opens one flank closes the other.
    pub fn separation(&self, x: f64, z: f64) -> f64 {
        self.separation_at(x, z, 0.0)
    }

    /// The separation with `offset` added to the misalignment.
    fn separation_at(&self, x: f64, z: f64, offset: f64) -> f64 {
        self.profile_gap(x).0 + self.lead_gap(z, offset)
    }

    /// The part of the separation the profiles make at x along the path, normal plane, m, and its
    /// derivative in x.
    pub(crate) fn profile_gap(&self, x: f64) -> (f64, f64) {
        let [a, b] = &self.flanks;
        // The driving gear's place on its profile, and its rate along the path.
        let (x_a, along) = if self.back { (1.0 - x, -1.0) } else { (x, 1.0) };
        let ((pa, dpa), (pb, dpb)) = (profile_separation(a, x_a, self.path_length), profile_separation(b, 1.0 - x_a, self.path_length));
        (self.cos_beta_b * (pa + pb), self.cos_beta_b * along * (dpa - dpb))
    }

    /// The part the leads and the misalignment (`offset` added) make at z across the face, normal
    /// plane, m.
    pub(crate) fn lead_gap(&self, z: f64, offset: f64) -> f64 {
        let [a, b] = &self.flanks;
        let misalignment = if self.back { -(self.misalignment + offset) } else { self.misalignment + offset };
        self.cos_beta_b * (lead_separation(a, z, self.face_widths[0]) + lead_separation(b, z, self.face_widths[1]) + misalignment * z / self.width)
    }

    /// Per slice of a spur mesh, its place z across the face (m) and the part of the separation
    /// the leads and the misalignment (`offset` added) make there: the same at every phase.
    pub(crate) fn slice_leads(&self, offset: f64) -> Vec<(f64, f64)> {
        let n = self.slices;
        (0..n)
            .map(|slice| {
                let z = self.lean * ((slice as f64 + 0.5) / n as f64 - 0.5) * self.width;
                (z, self.lead_gap(z, offset))
            })
            .collect()
    }

    /// Each pair of a spur mesh in contact at phase phi (the pairs at `level`, see `walk`): the
    /// pair k, its place x on the path, its stiffness per slice and that stiffness's rate along
    /// the phase, the profiles' separation and its rate, and its place from the pitch point (m).
    #[inline(always)]
    pub(crate) fn spur_pairs(&self, phi: f64, level: f64, mut visit: impl FnMut(SpurPair)) {
        let ea = self.eps_alpha;
        let base = self.cycle(phi, level);
        let (phi, x_level) = (phi + self.phase_offset - base, level + self.phase_offset - base);
        let slice_width = self.width / self.slices as f64;
        for pair in 0..=((ea - x_level).floor() as i64) {
            let x = (phi + pair as f64) / ea;
            let (gap, gap_x) = self.profile_gap(x);
            let from_pitch_point = (x * ea - self.pitch_point) * self.base_pitch;
            visit(SpurPair {
                pair,
                stiffness: self.pair_stiffness(x) * slice_width,
                stiffness_rate: -4.0 * self.peak * self.arch * (2.0 * x - 1.0) / ea * slice_width,
                gap,
                gap_rate: gap_x / ea,
                from_pitch_point: if self.back { -from_pitch_point } else { from_pitch_point },
            });
        }
    }

    pub(crate) fn is_spur(&self) -> bool {
        self.eps_beta == 0.0
    }

    /// The points of contact at mesh phase phi (cycles), into `points` (cleared first).
    pub fn points(&self, phi: f64, points: &mut Vec<ContactPoint>) {
        points.clear();
        self.walk(phi, phi, 0.0, |p| points.push(p));
    }

    /// The whole cycles the pairs of `walk` count from: pair k entered the path as the teeth of
    /// number cycle(phi, level) - k came into mesh.
    pub(crate) fn cycle(&self, phi: f64, level: f64) -> f64 {
        if self.eps_beta == 0.0 {
            (level + self.phase_offset).floor()
        } else {
            (phi + self.phase_offset).floor()
        }
    }

    /// Each point of contact at mesh phase phi, the misalignment `offset` added. The pairs of a
    /// spur mesh, which enter and leave the path at once (their stiffness jumps), are those at
    /// `level`, a phase between the same jumps (`simulation::jumps`), placed at phi; a helical
    /// pair's lines enter and leave gradually.
    #[inline]
    fn walk(&self, phi: f64, level: f64, offset: f64, mut visit: impl FnMut(ContactPoint)) {
        let (n, b, ea, eb) = (self.slices, self.width, self.eps_alpha, self.eps_beta);
        if eb == 0.0 {
            // Spur: each pair's line lies across the whole face at one place on the path.
            let leads = self.slice_leads(offset);
            self.spur_pairs(phi, level, |p| {
                for (slice, &(z, lead)) in leads.iter().enumerate() {
                    let (stiffness, gap, width) = (p.stiffness, p.gap + lead, b / n as f64);
                    visit(ContactPoint { stiffness, gap, slice, width, pair: p.pair, from_pitch_point: p.from_pitch_point, z });
                }
            });
            return;
        }
        let phi = phi + self.phase_offset - self.cycle(phi, level);
        let (first, last) = ((-phi - eb).ceil() as i64, (ea - phi).floor() as i64);
        for pair in first..=last {
            for slice in 0..n {
                let (point, on_path) = self.helical_point(phi + pair as f64, slice, offset);
                if on_path {
                    visit(ContactPoint { pair, ..point });
                }
            }
        }
    }

    /// The point of a helical mesh's line at `start` (xi = start + eps_beta u, base pitches, the
    /// back flanks' phase offset included) in `slice`, the misalignment `offset` added, and
    /// whether the line crosses the slice within the path of contact. Off the path it has no
    /// stiffness, and the gap and place of the line's end nearest the path (where it enters).
    pub(crate) fn helical_point(&self, start: f64, slice: usize, offset: f64) -> (ContactPoint, bool) {
        let (n, b, ea, eb) = (self.slices, self.width, self.eps_alpha, self.eps_beta);
        // xi = start + eps_beta u over the slice, clipped to the path [0, eps_alpha].
        let (u0, u1) = (slice as f64 / n as f64, (slice + 1) as f64 / n as f64);
        let (lo, hi) = ((start + eb * u0).max(0.0), (start + eb * u1).min(ea));
        let on_path = hi > lo;
        let (stiffness, middle, width) = if on_path {
            (self.peak * ea * arch_integral(lo / ea, hi / ea, self.arch) * b / eb, 0.5 * (lo + hi), (hi - lo) * b / eb)
        } else {
            (0.0, (start + eb * 0.5 * (u0 + u1)).clamp(0.0, ea), 0.0)
        };
        let x = middle / ea;
        // u runs along the line toward larger xi: toward +z when the lines lean so.
        let z = self.lean * (((middle - start) / eb).clamp(u0, u1) - 0.5) * b;
        let gap = self.separation_at(x, z, offset);
        let from_pitch_point = (x * ea - self.pitch_point) * self.base_pitch;
        let from_pitch_point = if self.back { -from_pitch_point } else { from_pitch_point };
        (ContactPoint { stiffness, gap, slice, width, pair: 0, from_pitch_point, z }, on_path)
    }

    /// The pairs k of a helical mesh's lines that may touch at a phase in [0, 1], and the phase
    /// offset of its flanks: pair k's line starts at phase + offset + k.
    pub(crate) fn helical_pairs(&self) -> (std::ops::RangeInclusive<i64>, f64) {
        ((-1.0 - self.eps_beta).ceil() as i64..=(self.eps_alpha + 1.0).floor() as i64, self.phase_offset)
    }

    /// The gap a misalignment of 1 m adds at z across the face, along the normal (m per m): the
    /// back flanks close where the driving ones open.
    pub(crate) fn misalignment_gap(&self, z: f64) -> f64 {
        let sign = if self.back { -1.0 } else { 1.0 };
        sign * self.cos_beta_b * z / self.width
    }

    /// The loaded contact of `points` sorted by ascending gap under the normal force `force` >= 0.
    /// `slices` holds per slice its load and its stiffness (a buffer).
    /// No points (no line on the face, which a total contact ratio of 1 or more rules out) give
    /// no stiffness.
    pub fn solve(&self, sorted: &[ContactPoint], force: f64, slices: &mut Vec<(f64, f64)>) -> LoadedContact {
        let (mut stiffness, mut weighted_gaps, mut approach) = (0.0, 0.0, sorted.first().map_or(0.0, |p| p.gap));
        let mut touching = 0;
        for (i, p) in sorted.iter().enumerate() {
            stiffness += p.stiffness;
            weighted_gaps += p.stiffness * p.gap;
            approach = (force + weighted_gaps) / stiffness;
            touching = i + 1;
            if sorted.get(i + 1).is_none_or(|next| approach <= next.gap) {
                break;
            }
        }
        slices.clear();
        slices.resize(self.slices, (0.0, 0.0));
        let (mut width, mut total_stiffness) = (0.0, 0.0);
        for (i, p) in sorted.iter().enumerate() {
            if i < touching {
                slices[p.slice].0 += p.stiffness * (approach - p.gap);
                width += p.width;
            }
            slices[p.slice].1 += p.stiffness;
            total_stiffness += p.stiffness;
        }
        let face_load_factor = face_load_factor(slices, force, total_stiffness);
        LoadedContact { approach, stiffness, face_load_factor, pairs_in_contact: width / self.width, touching }
    }

    /// The loaded contact at phase phi and normal force F >= 0.
    pub fn at(&self, phi: f64, force: f64) -> LoadedContact {
        let mut points = Vec::new();
        self.points(phi, &mut points);
        points.sort_by(|p, q| p.gap.total_cmp(&q.gap));
        self.solve(&points, force, &mut Vec::new())
    }

    /// The pairs k of the contact at any phase in [0, 1): from first_pair, how many.
    fn pair_slots(&self) -> (i64, usize) {
        let first = (-1.0 - self.eps_beta).ceil() as i64;
        let last = self.eps_alpha.floor() as i64;
        (first, (last - first + 1) as usize)
    }

    /// The loaded contact on a grid: per normal force of `forces`, per phase i / `phases`, with
    /// each pair slot's share of the stiffness and the friction arms of the loads.
    pub fn grid(&self, forces: &[f64], phases: usize) -> Vec<Vec<GridPoint>> {
        let (first, slots) = self.pair_slots();
        let mut grid: Vec<Vec<GridPoint>> = forces.iter().map(|_| Vec::with_capacity(phases)).collect();
        let (mut points, mut slice_loads) = (Vec::new(), Vec::new());
        for i in 0..phases {
            self.points(i as f64 / phases as f64, &mut points);
            points.sort_by(|p, q| p.gap.total_cmp(&q.gap));
            for (row, &force) in grid.iter_mut().zip(forces) {
                let contact = self.solve(&points, force, &mut slice_loads);
                let mut shares = vec![0.0; slots];
                let mut arms = FrictionArms::default();
                for p in &points[..contact.touching] {
                    shares[(p.pair - first) as usize] += p.stiffness / contact.stiffness;
                    arms.add(p.stiffness * (contact.approach - p.gap) / force, p.from_pitch_point, p.z);
                }
                row.push(GridPoint { contact, shares, arms });
            }
        }
        grid
    }

    pub fn width(&self) -> f64 {
        self.width
    }

    /// The contact on the grid: GRID_FORCES normal forces F_i = F_max ((i + 1) / n)^2 (uniform
    /// steps in contact stress, which grows with sqrt(F)), GRID_PHASES phases; `torque_per_force`
    /// turns a normal force into the driving gear's torque.
    fn tables(&self, max_force: f64, torque_per_force: f64, tooth_errors: Option<MeshToothErrors>) -> FlankTables {
        let n = GRID_FORCES;
        let forces: Vec<f64> = (1..=n).map(|i| max_force * (i as f64 / n as f64).powi(2)).collect();
        let grid = self.grid(&forces, GRID_PHASES);
        let column = |f: &dyn Fn(&GridPoint) -> f64| -> Vec<Vec<f64>> { grid.iter().map(|row| row.iter().map(f).collect()).collect() };
        // A pair's share over the cycle and on to x = 1, where slot s meets slot s + 1 at x = 0
        // (the same teeth one cycle on).
        let (first_pair, slots) = self.pair_slots();
        let share = |row: &[GridPoint], s: usize| -> Vec<f64> {
            row.iter().map(|p| p.shares[s]).chain(std::iter::once(row[0].shares.get(s + 1).copied().unwrap_or(0.0))).collect()
        };
        let pair_shares = (0..slots).map(|s| grid.iter().map(|row| share(row, s)).collect()).collect();
        FlankTables {
            table: MeshTable {
                file: String::new(),
                positions: (0..GRID_PHASES).map(|i| i as f64 / GRID_PHASES as f64).collect(),
                torques: Some(forces.iter().map(|f| f * torque_per_force).collect()),
                stiffness: column(&|p| p.contact.stiffness),
                ste: column(&|p| p.contact.approach),
            },
            face_load_factor: column(&|p| p.contact.face_load_factor),
            pairs_in_contact: column(&|p| p.contact.pairs_in_contact),
            friction_arms: [column(&|p| p.arms.sliding), column(&|p| p.arms.lever), column(&|p| p.arms.across)],
            first_pair,
            pair_shares,
            tooth_errors,
            width: self.width,
            contact: self.clone(),
        }
    }
}

/// A mesh's contact with what its grid needs: solved onto tables at the file's misalignment, or
/// at an offset from it (a flanks mesh whose gears tilt).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactSolver {
    contact: FlankContact,
    max_force: f64,
    torque_per_force: f64,
    tooth_errors: Option<MeshToothErrors>,
}

impl ContactSolver {
    /// The contact of a mesh's driving gear `a` and driven gear `b`, its grid up to the normal
    /// force at which ISO 6336-2's nominal contact stress reaches the warned one (the static
    /// start warns beyond); with its tables at the file's misalignment.
    pub fn new(
        [a, b]: [&Gear; 2],
        kind: &MeshKind,
        geometry: &MeshGeometry,
        k_mean: f64,
        settings: MeshSettings,
    ) -> Result<(ContactSolver, FlankTables), String> {
        let contact = FlankContact::new(a, b, geometry, k_mean, settings)?;
        let per_root_force = contact_stress_per_root_force([a, b], kind, geometry).ok_or("waveform = \"flanks\" needs a cylindrical mesh")?;
        let solver = ContactSolver {
            contact,
            max_force: (CONTACT_STRESS_WARNED / per_root_force).powi(2),
            torque_per_force: geometry.base_radius[0] * geometry.base_helix_angle.cos(),
            tooth_errors: MeshToothErrors::new(a, b, geometry.transverse_base_pitch, geometry.base_helix_angle.cos()),
        };
        let tables = solver.tables_at(0.0);
        if tables.table.stiffness.iter().flatten().any(|&k| k.is_nan() || k <= 0.0) {
            return Err("at some phase no contact line lies on the face width: the contact ratio is too small for the flank contact".into());
        }
        Ok((solver, tables))
    }

    /// The normal tooth force per N m on the driving gear, 1 / (r_b,a cos beta_b).
    pub fn force_per_torque(&self) -> f64 {
        1.0 / self.torque_per_force
    }

    /// The tables with `offset` added to the file's misalignment F_betax, m.
    pub fn tables_at(&self, offset: f64) -> FlankTables {
        let contact = FlankContact { misalignment: self.contact.misalignment + offset, ..self.contact.clone() };
        contact.tables(self.max_force, self.torque_per_force, self.tooth_errors.clone())
    }
}
