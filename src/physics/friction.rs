//! Sliding friction of the teeth and the losses of the bearings.
//!
//! A tooth pair in contact at C, s from the pitch point along the transverse line of action l,
//! slides at v_s = t . (v_a(C) - v_b(C)), t = e_z x l: the sliding velocity of the driving gear's
//! flank over the driven one's, which reverses where the contact passes the pitch point. Its
//! friction mu F_i acts against it on each gear, across the line of action in the transverse
//! plane ([Vaishya & Singh 2001]'s model of the spur mesh, per contact line of a helical pair).
//! v_s is linear in the coordinates and in s, z (the place across the face): v_s = g(s, z) . q'
//! with g = g_0 + s g_s + z g_z, so that with the actual motion q' = r Omega + u' it is
//! v_s = a + b s + c z (a = g_0 . q', b = g_s . q', c = g_z . q': `Sliding`). Friction opposes
//! the actual sliding of each point: over the pairs in contact with shares w_i of the normal force
//! F the generalized friction force is
//!
//!   Q = -mu F (A_0 g_0 + A_1 g_s + A_2 g_z),  A = sum_i w_i sigma(v_i) (1, s_i, z_i),
//!
//! sigma the sign of the sliding, regularised: v / v_t within the threshold v_t, the sign beyond
//! (`regularised_sign`). Its loss -Q . q' = mu F sum_i w_i sigma(v_i) v_i is never negative, at
//! rest with vibration, when the gears run backwards and when the sliding reverses. The shares:
//! for a spur pair and the contact lines of a helical one a load uniform per unit contact length,
//! each point's sliding taken exactly (the lines' integrals split where v_s passes the
//! threshold); for a flanks mesh its solved loads, each point's sliding taken at its place
//! (`running_contact`), or on its tables (study scales away from 1)
//! arms tabulated with the sign of the rigid sliding, sgn(s_i), that take the regularised sign of
//! the actual rolling b (exact while the rolling dominates the sliding, as in running gears).
//!
//! A bearing loses the drag torque T_0 and mu_b |F| d_m / 2 (the simplified form of the rolling
//! bearing makers, [SKF 2018], F the bearing's load, d_m its mean diameter) against its body's
//! actual spin, with the regularised sign.

use super::excitation::on_grid;

/// The sliding speed below which tooth friction grows in proportion to the sliding instead of
/// keeping its full value, m/s: the linear branch of the traction curve of a lubricated contact at
/// small slip, and the regularisation of Coulomb's sign (as Simscape's friction velocity
/// threshold). Running gears slide at m/s; within 0.1 mm/s of zero sliding lies a tenth of a
/// micrometre of the path about the pitch point at 1000 rpm, 12 um at 60 rpm.
pub const SLIDING_THRESHOLD: f64 = 1e-4;

/// The spin below which a bearing's friction torque grows in proportion to it, rad/s (0.1 rad/s
/// is 1 rpm): a coasting shaft comes to rest in the time T_0 / J predicts, to the threshold over
/// its start speed, and then creeps to zero instead of chattering.
pub const SPIN_THRESHOLD: f64 = 0.1;

/// The sign of a velocity v, regularised: v / threshold within it, the sign beyond.
#[inline(always)]
pub fn regularised_sign(v: f64, threshold: f64) -> f64 {
    (v / threshold).clamp(-1.0, 1.0)
}

/// The sliding velocity v_s = a + b s + c z of the actual motion at a place s from the pitch
/// point along the path and z across the face: a = g_0 . q' (m/s), b = g_s . q' (1/s), c = g_z .
/// q' (1/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sliding {
    pub at_pitch_point: f64,
    pub along_path: f64,
    pub across_face: f64,
}

impl Sliding {
    #[inline(always)]
    pub fn at(&self, s: f64, z: f64) -> f64 {
        self.at_pitch_point + self.along_path * s + self.across_face * z
    }

    /// The loss per unit mu F of the arms A: sum_i w_i sigma_i v_i = a A_0 + b A_1 + c A_2.
    #[inline(always)]
    pub fn power(&self, arms: &FrictionArms) -> f64 {
        self.at_pitch_point * arms.sliding + self.along_path * arms.lever + self.across_face * arms.across
    }
}

/// The sums A = sum_i w_i sigma_i (1, s_i, z_i) over the points of a contact, per unit of its
/// normal force, sigma_i the sign of the point's sliding: what the friction force, its moments
/// about the gears and across the face take.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrictionArms {
    /// sum w sigma: the net friction force per unit mu F.
    pub sliding: f64,
    /// sum w sigma s, m: the lever of the sliding about the pitch point.
    pub lever: f64,
    /// sum w sigma z, m: the lever across the face width.
    pub across: f64,
}

impl FrictionArms {
    /// Adds a point with share w at s from the pitch point and z across the face (m), with the
    /// sign of the rigid sliding (beyond the pitch point positive): a flanks mesh's tables.
    pub fn add(&mut self, w: f64, s: f64, z: f64) {
        self.add_sliding(w * sliding_sign(s), s, z);
    }

    /// Adds a point with share w at s from the pitch point and z across the face (m) under the
    /// actual sliding: a flanks mesh's contact, solved in the right-hand side.
    #[inline(always)]
    pub fn add_at(&mut self, w: f64, s: f64, z: f64, sliding: &Sliding) {
        self.add_sliding(w * regularised_sign(sliding.at(s, z), SLIDING_THRESHOLD), s, z);
    }

    /// Adds a point at s, z whose share times the sign of its sliding is w_sigma.
    #[inline(always)]
    fn add_sliding(&mut self, w_sigma: f64, s: f64, z: f64) {
        self.sliding += w_sigma;
        self.lever += w_sigma * s;
        self.across += w_sigma * z;
    }

    pub fn scaled(&self, factor: f64) -> FrictionArms {
        FrictionArms { sliding: self.sliding * factor, lever: self.lever * factor, across: self.across * factor }
    }
}

/// The sign of the sliding at s from the pitch point: +1 beyond it, -1 before it, 0 at it.
fn sliding_sign(s: f64) -> f64 {
    if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// How a mesh's pairs share its normal force along the path of contact.
#[derive(Debug, Clone, PartialEq)]
pub enum ContactPattern {
    /// A spur pair: tooth pair k at xi = frac(phi) + k base pitches from the start of the path
    /// touches while 0 <= xi <= eps_alpha, and the pairs that touch share the force equally.
    /// Its arms jump where a pair enters, leaves or passes the pitch point: evaluated exactly.
    Pairs { eps_alpha: f64 },
    /// A helical pair: its contact lines.
    Lines(ContactLines),
    /// A flanks mesh: the arms of its solved loads, which follow its load (its waveforms).
    Flanks,
}

/// The integrals over u in [lo, hi] of sigma(alpha + beta u) and of sigma(alpha + beta u) u,
/// sigma the regularised sign at `threshold`: split where the sliding passes -threshold and
/// +threshold, constant beyond them and linear between.
fn regularised_moments(alpha: f64, beta: f64, threshold: f64, lo: f64, hi: f64) -> (f64, f64) {
    let mut cuts = [lo, hi, hi, hi];
    if beta != 0.0 {
        for (slot, v) in [(1, -threshold), (2, threshold)] {
            cuts[slot] = ((v - alpha) / beta).clamp(lo, hi);
        }
        cuts[1..3].sort_by(f64::total_cmp);
    }
    let (mut first, mut second) = (0.0, 0.0);
    for pair in cuts.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if b <= a {
            continue;
        }
        let (d1, d2, d3) = (b - a, 0.5 * (b * b - a * a), (b * b * b - a * a * a) / 3.0);
        let middle = alpha + beta * 0.5 * (a + b);
        if middle.abs() >= threshold {
            let sign = middle.signum();
            first += sign * d1;
            second += sign * d2;
        } else {
            first += (alpha * d1 + beta * d2) / threshold;
            second += (alpha * d2 + beta * d3) / threshold;
        }
    }
    (first, second)
}

/// The contact lines of a helical pair: line k lies at xi = frac(phi) + k + eps_beta u over the
/// face u in [0, 1] (`excitation`'s contact lines), touches where 0 <= xi <= eps_alpha, at
/// z = lean (u - 1/2) b (b the face width), with a load uniform along it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLines {
    pub eps_alpha: f64,
    pub eps_beta: f64,
    pub width: f64,
    pub lean: f64,
}

impl ContactLines {
    /// The arms at mesh phase phi (cycles) under the actual sliding, the pitch point
    /// `pitch_point` base pitches of `base_pitch` (m) from the start of the path: each line's
    /// integrals exact, each line's share its length in the plane of action.
    fn arms(&self, pitch_point: f64, base_pitch: f64, phi: f64, sliding: &Sliding) -> FrictionArms {
        let ContactLines { eps_alpha, eps_beta, width, lean } = *self;
        let phi = phi - phi.floor();
        let mut sums = FrictionArms::default();
        let mut length = 0.0;
        let first = (-phi - eps_beta).ceil() as i64;
        let last = (eps_alpha - phi).floor() as i64;
        for k in first..=last {
            let start = phi + k as f64;
            // u where the line is on the path.
            let (u0, u1) = (((0.0 - start) / eps_beta).max(0.0), ((eps_alpha - start) / eps_beta).min(1.0));
            if u1 <= u0 {
                continue;
            }
            length += u1 - u0;
            // s = s_0 + s_1 u and z = z_0 + z_1 u along the line, so v = alpha + beta u.
            let (s0, s1) = ((start - pitch_point) * base_pitch, eps_beta * base_pitch);
            let (z0, z1) = (-0.5 * lean * width, lean * width);
            let alpha = sliding.at(s0, z0);
            let beta = sliding.along_path * s1 + sliding.across_face * z1;
            let (m0, m1) = regularised_moments(alpha, beta, SLIDING_THRESHOLD, u0, u1);
            sums.sliding += m0;
            sums.lever += s0 * m0 + s1 * m1;
            sums.across += z0 * m0 + z1 * m1;
        }
        // No line on the face (a total contact ratio of exactly 1, at one phase): no sliding.
        sums.scaled(if length > 0.0 { 1.0 / length } else { 0.0 })
    }
}

/// The friction law of a mesh's teeth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionLaw {
    /// A constant coefficient mu.
    Constant(f64),
    /// ISO/TR 14179-2's mean coefficient of the tooth contact ([ISO/TR 14179-2], after
    /// Schlenk): mu = 0.048 (F_bt / b / (v_Sigma,C rho_red,C))^0.2 eta^-0.05 Ra^0.25 X_L in its
    /// units (N/mm, m/s, mm, mPa s, um), which `factor` holds all but the load and speed of:
    /// mu = factor (F_bt / (v_Sigma,C))^0.2, F_bt in N and v_Sigma,C in m/s.
    IsoTr14179 { factor: f64 },
}

/// The sum velocity at the pitch point below which ISO/TR 14179-2's coefficient is held (its
/// v^-0.2 grows without bound toward rest, where a film no longer forms), m/s.
pub const ISO_MINIMUM_SUM_VELOCITY: f64 = 0.5;

impl FrictionLaw {
    /// The ISO/TR 14179-2 factor of a pair: face width b, the reduced radius of curvature at the
    /// pitch point rho (m), dynamic viscosity eta (Pa s), arithmetic mean roughness Ra (m), the
    /// lubricant factor X_L.
    pub fn iso_tr_14179(width: f64, rho: f64, viscosity: f64, roughness: f64, lubricant_factor: f64) -> FrictionLaw {
        let per_mm = |x: f64| x * 1e3;
        let factor = 0.048 * (1.0 / (per_mm(width) * per_mm(rho))).powf(0.2) * (viscosity * 1e3).powf(-0.05) * (roughness * 1e6).powf(0.25) * lubricant_factor;
        FrictionLaw::IsoTr14179 { factor }
    }

    /// The coefficient at the transverse tooth force F_bt (N, either sign: a reversed load
    /// slides alike) and the sum velocity at the pitch point v_Sigma,C (m/s).
    pub fn coefficient(&self, transverse_force: f64, sum_velocity: f64) -> f64 {
        match *self {
            FrictionLaw::Constant(mu) => mu,
            FrictionLaw::IsoTr14179 { factor } => factor * (transverse_force.abs() / sum_velocity.abs().max(ISO_MINIMUM_SUM_VELOCITY)).powf(0.2),
        }
    }
}

/// The sliding friction of one cylindrical mesh.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshFriction {
    pub law: FrictionLaw,
    /// The pitch point's place on the path, base pitches from its start, and the base pitch, m.
    pub pitch_point: f64,
    pub base_pitch: f64,
    /// v_s = (g_0 + s g_s + z g_z) . q': nonzero entries (coordinate, coefficient).
    pub base: Vec<(usize, f64)>,
    pub along_path: Vec<(usize, f64)>,
    pub across_face: Vec<(usize, f64)>,
    /// g_s . r: the rigid sliding per m of s and unit reference speed, 1/s per (rad/s); its sign
    /// with the reference speed's is the sense sigma. g_0 . r, m/s per (rad/s): the rigid sliding
    /// at the pitch point, zero but for rounding (g_z . r is zero: tilts have no rigid motion).
    pub sliding_rate: f64,
    pub base_rate: f64,
    /// The transverse pitch-line speed per unit reference speed, m/s per (rad/s), and
    /// sin(alpha_wt) (the sum velocity at the pitch point is 2 v_t sin(alpha_wt)).
    pub pitch_line_speed: f64,
    pub sin_working_pressure_angle: f64,
    pub cos_base_helix: f64,
    pub pattern: ContactPattern,
    /// t = e_z x l in the mesh's frame (x, y): the direction of the friction force the first gear
    /// exerts on the second per unit of mu |F| sigma A_0.
    pub across: [f64; 2],
}

impl MeshFriction {
    /// Whether the coefficient follows the load (ISO/TR 14179-2's), not a constant.
    pub fn follows_load(&self) -> bool {
        matches!(self.law, FrictionLaw::IsoTr14179 { .. })
    }

    /// The sliding of the actual motion at reference speed Omega (rad/s) and deviation rates u':
    /// v_s = (g_0 + s g_s + z g_z) . (r Omega + u'); g_z . r is zero (tilts have no rigid motion).
    #[inline(always)]
    pub fn sliding(&self, omega: f64, du: &[f64]) -> Sliding {
        let rate = |terms: &[(usize, f64)]| terms.iter().map(|&(i, g)| g * du[i]).sum::<f64>();
        Sliding {
            at_pitch_point: omega * self.base_rate + rate(&self.base),
            along_path: omega * self.sliding_rate + rate(&self.along_path),
            across_face: rate(&self.across_face),
        }
    }

    /// The coefficient at the normal tooth force F (N) and reference speed Omega (rad/s).
    pub fn coefficient(&self, force: f64, omega: f64) -> f64 {
        let sum_velocity = 2.0 * self.pitch_line_speed * omega * self.sin_working_pressure_angle;
        self.law.coefficient(force * self.cos_base_helix, sum_velocity)
    }

    /// The arms at mesh phase phi (cycles) under the actual sliding: the pairs in contact taken
    /// at `level` (a phase between the same jumps, `jumps`), the flanks' arms from `flank_arms` (a
    /// flanks mesh's waveforms: the closed grid of each).
    #[inline]
    pub fn arms(&self, phi: f64, level: f64, flank_arms: Option<&[Vec<f64>; 3]>, sliding: &Sliding) -> FrictionArms {
        match &self.pattern {
            ContactPattern::Pairs { eps_alpha } => {
                let x = level - level.floor();
                let offset = phi - level;
                let mut sums = FrictionArms::default();
                let mut pairs = 0.0;
                let mut xi = x;
                while xi <= *eps_alpha {
                    let s = (xi + offset - self.pitch_point) * self.base_pitch;
                    sums.add_sliding(regularised_sign(sliding.at(s, 0.0), SLIDING_THRESHOLD), s, 0.0);
                    pairs += 1.0;
                    xi += 1.0;
                }
                sums.scaled(1.0 / pairs)
            }
            ContactPattern::Lines(lines) => lines.arms(self.pitch_point, self.base_pitch, phi, sliding),
            ContactPattern::Flanks => {
                let [s, lever, across] = flank_arms.expect("a flanks mesh's waveforms carry its arms");
                // The tables' signs are the rigid sliding's (beyond the pitch point positive): the
                // actual rolling b sets their sense.
                grid_arms([s, lever, across], phi).scaled(regularised_sign(sliding.along_path * self.base_pitch, SLIDING_THRESHOLD))
            }
        }
    }

    /// The phases (fractions of the cycle) where a spur pair's arms jump: a pair enters (0),
    /// leaves (eps_alpha) or passes the pitch point (where, in running gears, its sliding
    /// reverses within micrometres); none for a pattern that changes continuously.
    pub fn jumps(&self) -> Vec<f64> {
        match &self.pattern {
            ContactPattern::Pairs { eps_alpha } => {
                let fraction = |x: f64| x - x.floor();
                let mut phases = vec![0.0, fraction(*eps_alpha), fraction(self.pitch_point)];
                phases.sort_by(f64::total_cmp);
                phases.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
                phases
            }
            _ => Vec::new(),
        }
    }
}

/// The arms at phase phi from their closed grids over the cycle, linear between the points (a
/// flanks mesh's tables).
#[inline(always)]
fn grid_arms([sliding, lever, across]: [&[f64]; 3], phi: f64) -> FrictionArms {
    let x = phi - phi.floor();
    FrictionArms { sliding: on_grid(sliding, x).0, lever: on_grid(lever, x).0, across: on_grid(across, x).0 }
}

/// The losses of one bearing: a torque against its body's spin.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingFriction {
    /// The load-independent drag torque T_0, N m, the coefficient mu_b and the mean diameter, m.
    pub drag_torque: f64,
    pub coefficient: f64,
    pub mean_diameter: f64,
    /// The rotation coordinate of the body's spin (against the housing, which holds the bearing).
    pub rotation: usize,
}

impl BearingFriction {
    /// The torque T_0 + mu_b |F| d_m / 2 at the bearing load |F| (N), N m.
    pub fn torque(&self, load: f64) -> f64 {
        self.drag_torque + self.coefficient * load * 0.5 * self.mean_diameter
    }
}
