//! Sliding friction of the teeth and the losses of the bearings.
//!
//! A tooth pair in contact at C, s from the pitch point along the transverse line of action l,
//! slides at v_s = t . (v_a(C) - v_b(C)), t = e_z x l: the sliding velocity of the driving gear's
//! flank over the driven one's, which reverses where the contact passes the pitch point. Its
//! friction mu F_i acts against it on each gear, across the line of action in the transverse
//! plane ([Vaishya & Singh 2001]'s model of the spur mesh, per contact line of a helical pair).
//! v_s is linear in the coordinates and in s, z (the place across the face): v_s = g(s, z) . q'
//! with g = g_0 + s g_s + z g_z, so that over the pairs in contact with shares w_i of the normal
//! force F the generalized friction force is
//!
//!   Q = -mu F sigma (A_0 g_0 + A_1 g_s + A_2 g_z),  A = sum_i w_i sgn(s_i) (1, s_i, z_i),
//!
//! sigma the sense of the rigid sliding (its sign at s > 0), and the friction loss -Q . q'. The
//! shares: the solved loads of a flanks mesh; for every other waveform a load uniform per unit
//! contact length (the pairs of a spur mesh alike, the contact lines of a helical one).
//!
//! A bearing loses the drag torque T_0 and mu_b |F| d_m / 2 (the simplified form of the rolling
//! bearing makers, [SKF 2018], F the bearing's load, d_m its mean diameter) against its body's
//! spin.

use super::excitation::on_grid;

/// The sums A = sum_i w_i sgn(s_i) (1, s_i, z_i) over the points of a contact, per unit of its
/// normal force: what the friction force, its moments about the gears and across the face take.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrictionArms {
    /// sum w sgn(s): the net friction force per unit mu F.
    pub sliding: f64,
    /// sum w |s|, m: the lever of the sliding about the pitch point.
    pub lever: f64,
    /// sum w sgn(s) z, m: the lever across the face width.
    pub across: f64,
}

impl FrictionArms {
    /// Adds a point with share w at s from the pitch point and z across the face (m).
    pub fn add(&mut self, w: f64, s: f64, z: f64) {
        let sign = sliding_sign(s);
        self.sliding += w * sign;
        self.lever += w * sign * s;
        self.across += w * sign * z;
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
    /// A helical pair: the arms of its contact lines on a uniform grid over the cycle, closed
    /// (they change continuously: each line passes the pitch point gradually).
    Grid { sliding: Vec<f64>, lever: Vec<f64>, across: Vec<f64> },
    /// A flanks mesh: the arms of its solved loads, which follow its load (its waveforms).
    Flanks,
}

/// Points of the grid of a helical pair's arms over one mesh cycle.
const GRID_POINTS: usize = 512;

impl ContactPattern {
    /// The contact lines of a helical pair with a load uniform along them: line k lies at
    /// xi = frac(phi) + k + eps_beta u over the face u in [0, 1] (`excitation`'s contact lines),
    /// touches where 0 <= xi <= eps_alpha, at z = lean (u - 1/2) b. The integrals along each line
    /// are exact (split at the pitch point), each line's share its length in the plane of action.
    pub fn contact_lines(eps_alpha: f64, eps_beta: f64, pitch_point: f64, base_pitch: f64, width: f64, lean: f64) -> ContactPattern {
        let arms_at = |phi: f64| {
            let mut sums = FrictionArms::default();
            let mut length = 0.0;
            let first = (-phi - eps_beta).ceil() as i64;
            let last = (eps_alpha - phi).floor() as i64;
            for k in first..=last {
                let start = phi + k as f64;
                // u where the line is on the path, and where it passes the pitch point.
                let (u0, u1) = (((0.0 - start) / eps_beta).max(0.0), ((eps_alpha - start) / eps_beta).min(1.0));
                if u1 <= u0 {
                    continue;
                }
                length += u1 - u0;
                let pitch = ((pitch_point - start) / eps_beta).clamp(u0, u1);
                for (lo, hi) in [(u0, pitch), (pitch, u1)] {
                    if hi <= lo {
                        continue;
                    }
                    // Integrals over u of 1, s = (start + eps_beta u - xi_P) p_bt, z = lean (u - 1/2) b.
                    let (du, du2) = (hi - lo, 0.5 * (hi * hi - lo * lo));
                    let s = base_pitch * ((start - pitch_point) * du + eps_beta * du2);
                    let z = lean * width * (du2 - 0.5 * du);
                    let sign = sliding_sign(start + eps_beta * 0.5 * (lo + hi) - pitch_point);
                    sums.sliding += sign * du;
                    sums.lever += sign * s;
                    sums.across += sign * z;
                }
            }
            // No line on the face (a total contact ratio of exactly 1, at one phase): no sliding.
            let share = if length > 0.0 { 1.0 / length } else { 0.0 };
            FrictionArms { sliding: sums.sliding * share, lever: sums.lever * share, across: sums.across * share }
        };
        let arms: Vec<FrictionArms> = (0..=GRID_POINTS).map(|i| arms_at(i as f64 / GRID_POINTS as f64)).collect();
        ContactPattern::Grid {
            sliding: arms.iter().map(|a| a.sliding).collect(),
            lever: arms.iter().map(|a| a.lever).collect(),
            across: arms.iter().map(|a| a.across).collect(),
        }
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
    /// The coefficient at the normal tooth force F (N) and reference speed Omega (rad/s).
    pub fn coefficient(&self, force: f64, omega: f64) -> f64 {
        let sum_velocity = 2.0 * self.pitch_line_speed * omega * self.sin_working_pressure_angle;
        self.law.coefficient(force * self.cos_base_helix, sum_velocity)
    }

    /// The sense of the sliding at reference speed Omega: sgn of the rigid sliding beyond the
    /// pitch point (0 at rest).
    pub fn sense(&self, omega: f64) -> f64 {
        sliding_sign(self.sliding_rate * omega)
    }

    /// The arms at mesh phase phi (cycles), the pairs in contact and their sides of the pitch
    /// point taken at `level` (a phase between the same jumps, `jumps`), the flanks' arms from
    /// `flank_arms` (a flanks mesh's waveforms: the closed grid of each).
    #[inline]
    pub fn arms(&self, phi: f64, level: f64, flank_arms: Option<&[Vec<f64>; 3]>) -> FrictionArms {
        match &self.pattern {
            ContactPattern::Pairs { eps_alpha } => {
                let x = level - level.floor();
                let offset = phi - level;
                let mut sums = FrictionArms::default();
                let mut pairs = 0.0;
                let mut xi = x;
                while xi <= *eps_alpha {
                    let sign = sliding_sign(xi - self.pitch_point);
                    sums.sliding += sign;
                    sums.lever += sign * (xi + offset - self.pitch_point) * self.base_pitch;
                    pairs += 1.0;
                    xi += 1.0;
                }
                FrictionArms { sliding: sums.sliding / pairs, lever: sums.lever / pairs, across: 0.0 }
            }
            ContactPattern::Grid { sliding, lever, across } => grid_arms([sliding, lever, across], phi),
            ContactPattern::Flanks => {
                let [sliding, lever, across] = flank_arms.expect("a flanks mesh's waveforms carry its arms");
                grid_arms([sliding, lever, across], phi)
            }
        }
    }

    /// The phases (fractions of the cycle) where a spur pair's arms jump: a pair enters (0),
    /// leaves (eps_alpha) or passes the pitch point; none for a pattern that changes
    /// continuously.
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

/// The arms at phase phi from their closed grids over the cycle, linear between the points.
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
