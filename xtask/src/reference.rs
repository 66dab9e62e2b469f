//! The reference of the gear-train file (docs/gear-train-file.md): every table and key with its
//! type, default, unit, bound and meaning, and a minimal complete example per kind of train.
//! Units and bounds come from the parameters' own descriptions (`model::parameters`); the
//! tests hold the keys against the file's schema and resolve the examples, so that the
//! reference cannot drift from what the FMU reads.

use crate::root;
use geartrain::model::parameters::{self as catalogue, Field, FileUnit, Info};
use geartrain::units::readable;

pub const USAGE: &str = "cargo xtask file-reference [--check]

Writes docs/gear-train-file.md, the reference of the gear-train file, from the project's
definitions; --check only compares (a test does too).";

/// A key of a table: type, default (or "required"), meaning; unit and bound come from the
/// parameter description of the same file key where there is one, else from `unit`.
struct Key {
    key: &'static str,
    kind: &'static str,
    default: &'static str,
    unit: &'static str,
    meaning: &'static str,
}

const fn key(key: &'static str, kind: &'static str, default: &'static str, meaning: &'static str) -> Key {
    Key { key, kind, default, unit: "", meaning }
}

const fn with_unit(key: &'static str, kind: &'static str, default: &'static str, unit: &'static str, meaning: &'static str) -> Key {
    Key { key, kind, default, unit, meaning }
}

/// A table of the file, the TOML that reaches it (to probe its keys against the schema) and
/// the parameter descriptions of its numbers.
struct Table {
    heading: &'static str,
    meaning: &'static str,
    probe: &'static str,
    descriptions: fn() -> Vec<&'static Info>,
    keys: &'static [Key],
}

fn infos<E>(fields: &'static [Field<E>]) -> Vec<&'static Info> {
    fields.iter().map(Field::info).collect()
}

const NUMBER: &str = "number";
const TEXT: &str = "string";
const REQUIRED: &str = "required";
const DAMPING: &str = "proportional damping ratio: c = 2 zeta sqrt(k m) of the element";

static TABLES: &[Table] = &[
    Table {
        heading: "top level",
        meaning: "The train's name and description, and its tables.",
        probe: "",
        descriptions: Vec::new,
        keys: &[
            key("name", TEXT, REQUIRED, "the train's name, also the FMU's model identifier and file name: a letter, then letters, digits and _"),
            key("description", TEXT, "\"\"", "one line for the FMU's description"),
            key("experiment", "table", "see [experiment]", "the default experiment of modelDescription.xml"),
            key("solver", "table", "see [solver]", "the integrator"),
            key("parameter", "array of tables", "none", "design angles that angle keys may name in expressions"),
            key("gear", "array of tables", "required, one at least", "the gears"),
            key("bearing", "array of tables", "none", "springs from a body to the housing"),
            key("shaft", "array of tables", "none", "torsional springs between coaxial members"),
            key("mesh", "array of tables", "none", "the meshes"),
            key("port", "array of tables", "required, one at least", "where the master drives the train"),
            key("beam", "array of tables", "none", "balance beams coupling two bodies' axial motions"),
            key("stage", "array of tables", "none", "meshes that share one load, for the load sharing coefficient"),
            key("planetary", "array of tables", "none", "simple planetary sets"),
            key("clutch", "array of tables", "none", "clutches between two members"),
            key("brake", "array of tables", "none", "brakes from a member to the housing"),
        ],
    },
    Table {
        heading: "[experiment]",
        meaning: "The default experiment written into modelDescription.xml (a master may use another).",
        probe: "[experiment]\n",
        descriptions: Vec::new,
        keys: &[
            with_unit("start_time", NUMBER, "0", "s", "start of the default experiment"),
            with_unit("stop_time", NUMBER, "0.1 (without the table)", "s", "end of the default experiment; > start_time"),
            with_unit("step_size", NUMBER, "1e-4 (without the table)", "s", "communication step of the default experiment; > 0"),
        ],
    },
    Table {
        heading: "[solver]",
        meaning: "The integrator of every communication step; both keys are FMU parameters too (solver.tolerance, solver.method).",
        probe: "[solver]\n",
        descriptions: || infos(&catalogue::SOLVER),
        keys: &[
            key("tolerance", NUMBER, "1e-5", "relative tolerance of the error control"),
            key("method", TEXT, "\"dormand_prince\"", "\"dormand_prince\" (explicit, fifth order), \"tr_bdf2\" (implicit, L-stable: very stiff bearings) or \"imex\" (implicit-explicit ARK4(3)6L, fourth order: the mean-stiffness system implicit, for trains whose stiff modes set the step; give it a tolerance near 1e-6)"),
        ],
    },
    Table {
        heading: "[[parameter]]",
        meaning: "A design angle: an FMU parameter (rad) that installation_angle_deg and phase_deg may name in expressions such as \"180 - alpha_p / 2\" (+, -, *, /, parentheses, in degrees).",
        probe: "[[parameter]]\n",
        descriptions: || infos(&catalogue::DESIGN_ANGLE),
        keys: &[
            key("name", TEXT, REQUIRED, "the angle's name, also its FMU name"),
            key("value_deg", NUMBER, REQUIRED, "its value"),
            key("description", TEXT, "\"\"", "its meaning, for the FMU's description"),
        ],
    },
    Table {
        heading: "[[gear]]",
        meaning: "An involute gear on a rigid body: its rotation, the translations the bearings of its body allow, and its body's tilts where the supports restrain them (radial bearings at two axial positions, a bearing's k_tilt, a planetary set's pin_k_tilt).",
        probe: "[[gear]]\n",
        descriptions: || infos(&catalogue::GEAR),
        keys: &[
            key("name", TEXT, REQUIRED, "the gear's name"),
            key("teeth", "integer", REQUIRED, "number of teeth z"),
            key("normal_module", NUMBER, REQUIRED, "normal module m_n (m: 2 mm is 2.0e-3)"),
            key("normal_pressure_angle_deg", NUMBER, "20", "normal pressure angle alpha_n"),
            key("helix_angle_deg", NUMBER, "0 (spur)", "reference helix angle beta"),
            key("hand", TEXT, "required when helical", "\"right\" or \"left\"; an external pair has opposite hands, an internal one the same"),
            key("face_width", NUMBER, REQUIRED, "face width b"),
            key("profile_shift", NUMBER, "0", "profile shift coefficient x"),
            key("addendum_coefficient", NUMBER, "1", "addendum h_a* / m_n: tip radius r + m_n (h_a* + x) (r - m_n (h_a* - x) internal)"),
            key("dedendum_coefficient", NUMBER, "1.25", "basic-rack dedendum h_fP / m_n (ISO 6336-1 factor C_B)"),
            key("internal", "boolean", "false", "a ring gear: teeth on the inside of the rim"),
            with_unit("web_width", NUMBER, "none (solid blank)", "m", "web width b_s of a webbed blank (ISO 6336-1 factor C_R); with rim_thickness"),
            with_unit("rim_thickness", NUMBER, "none (solid blank)", "m", "rim thickness s_R of a webbed blank; with web_width"),
            key("body", TEXT, "the gear's own name", "the shaft body that carries it: gears on one body share its translations (a compound gear)"),
            with_unit("bore_diameter", NUMBER, "0", "m", "bore of the steel blank that derived mass and inertia assume; below the reference diameter"),
            key("mass", NUMBER, "derived", "mass of the body's part that is this gear; derived from a steel blank (density 7850 kg/m^3) when omitted"),
            key("inertia", NUMBER, "derived", "polar moment of inertia; derived from the blank when omitted (the diametral one is half of it plus m b^2 / 12)"),
            key("axial_position", NUMBER, "0", "where the centre of its face width sits along its body's axis (the mesh force acts there); read where its body tilts"),
            key("face", TEXT, "none", "a face gear (axis global z): \"down\" (it lies above its pinion) or \"up\" (below)"),
            with_unit("axis_deg", NUMBER, "none (axis global z)", "deg", "a face-gear pinion: the direction of its axis in the xy-plane"),
            key("tip_relief", NUMBER, "0", "flanks meshes: linear tip relief C_a, the material removed at the tip along the transverse line of action"),
            key("tip_relief_length", NUMBER, "0", "the length of the path of contact from the tip the tip relief runs over"),
            key("root_relief", NUMBER, "0", "flanks meshes: linear root relief C_f at the start of the active profile"),
            key("root_relief_length", NUMBER, "0", "the length of the path of contact the root relief runs over"),
            key("profile_crowning", NUMBER, "0", "flanks meshes: profile crowning C_alpha, parabolic over the active profile (C_alpha at both ends)"),
            key("profile_slope", NUMBER, "0", "flanks meshes: profile slope deviation f_Halpha, linear over the active profile, + removes material toward the tip"),
            key("lead_crowning", NUMBER, "0", "flanks meshes: lead crowning C_beta, parabolic over the face width (C_beta at both ends)"),
            key("helix_slope", NUMBER, "0", "flanks meshes: helix slope deviation f_Hbeta, linear over the face width, + removes material toward the +z end"),
            key("end_relief", NUMBER, "0", "flanks meshes: linear end relief C_I at both ends of the face width"),
            key("end_relief_length", NUMBER, "0", "the length from each end of the face width the end relief runs over"),
            key("runout", NUMBER, "0", "flanks meshes: eccentricity of the pitch circle (teeth numbered as they come into mesh, tooth 0 at the mesh's phase 0)"),
            key("runout_phase_deg", NUMBER, "0", "the angle of the run-out's largest excursion along the line of action from tooth 0"),
            key("pitch_errors", "list of numbers", "[]", "flanks meshes: the single pitch deviation f_pt of each tooth (z values; their mean is taken out); + puts the flank behind its place, away from the mating flank, on the driving and the driven gear alike: it opens the pair's separation and adds to the TE"),
            key("cumulative_pitch", NUMBER, "0", "flanks meshes: amplitude of a sinusoidal cumulative pitch deviation (ISO 1328-1's F_p is twice it)"),
            key("cumulative_pitch_phase_deg", NUMBER, "0", "the tooth angle of its largest excursion from tooth 0"),
        ],
    },
    Table {
        heading: "[[bearing]]",
        meaning: "Springs from a body to the housing along x, y, z (axial); a direction without stiffness is rigid. A bearing needs stiffness in one direction at least.",
        probe: "[[bearing]]\n",
        descriptions: || infos(&catalogue::BEARING),
        keys: &[
            key("name", TEXT, REQUIRED, "the bearing's name"),
            key("gear", TEXT, REQUIRED, "a gear (or a planetary set's carrier) of the body it holds"),
            key("kx", NUMBER, "none (rigid)", "stiffness along x"),
            key("ky", NUMBER, "none (rigid)", "stiffness along y"),
            key("kz", NUMBER, "none (rigid)", "stiffness along z, the axis of rotation"),
            key("axial_position", NUMBER, "0", "where it sits along its body's axis (as the gears' axial_position): radial bearings at two places let the body tilt"),
            key("k_tilt", NUMBER, "none (holds no moment)", "moment stiffness about both transverse axes (a pair of angular-contact bearings, a long journal); the body tilts"),
            key("damping_ratio", NUMBER, "0.01", DAMPING),
            key("drag_torque", NUMBER, "0", "load-independent loss: a drag torque against the body's spin (seals, churning)"),
            key("friction_coefficient", NUMBER, "0", "load-dependent loss mu_b |F| d_m / 2 against the body's spin, F the bearing's load (the simplified form of the rolling-bearing makers)"),
            key("mean_diameter", NUMBER, "0 (none)", "the bearing's mean diameter d_m; needed with friction_coefficient"),
        ],
    },
    Table {
        heading: "[[shaft]]",
        meaning: "A torsional spring between two coaxial members (compound gears on one shaft).",
        probe: "[[shaft]]\n",
        descriptions: || infos(&catalogue::SHAFT),
        keys: &[
            key("name", TEXT, REQUIRED, "the shaft's name"),
            key("gears", "[string, string]", REQUIRED, "the two members it joins"),
            key("k", NUMBER, REQUIRED, "torsional stiffness"),
            key("damping_ratio", NUMBER, "0.01", DAMPING),
        ],
    },
    Table {
        heading: "[[mesh]]",
        meaning: "A mesh between two gears, the first driving: a spring along the tooth normal whose stiffness k(phi) and static transmission error e(phi) vary over the mesh cycle.",
        probe: "[[mesh]]\n",
        descriptions: || infos(&catalogue::MESH),
        keys: &[
            key("name", TEXT, REQUIRED, "the mesh's name"),
            key("gears", "[string, string]", REQUIRED, "the driving and the driven gear"),
            key("installation_angle_deg", "number or expression", "0", "direction of the centre line from the first gear to the second, in the global frame"),
            key("center_distance", NUMBER, "derived", "working centre distance; from the profile shifts without backlash when omitted; a face-gear mesh takes none"),
            key("k_mean", NUMBER, "ISO 6336-1", "mean normal-plane mesh stiffness; ISO 6336-1 c_gamma_alpha b / cos^2(beta_b) when omitted (a face-gear mesh needs it); not with a table"),
            key("waveform", TEXT, "\"fourier\"", "\"fourier\" (stiffness_cos, stiffness_sin), \"rectangular\" (n / n+1 pairs from eps_alpha), \"contact_lines\" (the contact-line length), \"table\", \"flanks\" (the loaded contact of the flanks, see Flank contact)"),
            key("stiffness_cos", "list of numbers", "[]", "fourier: stiffness harmonics a_n in k = k_mean + sum a_n cos(2 pi n phi) + b_n sin(2 pi n phi)"),
            key("stiffness_sin", "list of numbers", "[]", "fourier: the b_n"),
            key("double_pair_ratio", NUMBER, "(n + 1) / n", "rectangular: stiffness with one pair more in contact over the stiffness without"),
            key("slices", "integer", "30", "flanks: slices of the face width the contact is solved on"),
            key("misalignment", NUMBER, "0", "flanks: equivalent misalignment F_betax in the plane of action across the face width (ISO 6336-1): the gap grows by it from the -z to the +z end"),
            key("table", TEXT, "none", "table: a CSV file beside the gear-train file (see Tables)"),
            key("table_te", TEXT, "\"unloaded\"", "table: \"unloaded\" (e(phi)) or \"loaded\" (a loaded TE of a contact program, which holds the deflection F/k)"),
            key("ste_mean", NUMBER, "0", "static transmission error along the tooth normal: its mean"),
            key("ste_cos", "list of numbers", "[]", "static TE harmonics (cosine)"),
            key("ste_sin", "list of numbers", "[]", "static TE harmonics (sine)"),
            key("te_amplitude", NUMBER, "0", "path error te_amplitude sin(2 pi phi + te_phase), the manufacturing error of one path in [Double-input split n.d.]"),
            key("te_phase_deg", NUMBER, "0", "its phase (360 = one mesh cycle)"),
            key("k_scale", NUMBER, "1", "study scale of the whole stiffness"),
            key("ripple_scale", NUMBER, "1", "study scale of the stiffness ripple about its mean"),
            key("te_scale", NUMBER, "1", "study scale of the static-TE variation about its mean"),
            key("damping_ratio", NUMBER, "0.01", "damping ratio of the mesh mode on rigid supports: c = 2 zeta sqrt(k_mean m), m the mass of the mesh deflection (I_a I_b / (I_a r_b,b^2 + I_b r_b,a^2) / cos^2 beta_b for a cylindrical pair)"),
            key("phase_deg", "number or expression", "0", "mesh phase offset (360 = one mesh cycle)"),
            key("line_of_action", TEXT, "\"pressure_angle\"", "\"pressure_angle\" (tangent to both base circles) or \"tangential\" (perpendicular to the centre line)"),
            key("backlash", NUMBER, "0", "clearance along the tooth normal: no force while the teeth are apart, back flanks beyond"),
            key("friction_coefficient", NUMBER, "0", "constant sliding friction coefficient of the teeth: mu F on each pair in contact, across the line of action, reversing at the pitch point (see Friction and losses)"),
            key("oil_viscosity", NUMBER, "0 (none)", "instead of a constant coefficient, ISO/TR 14179-2's, which follows the load and speed: the oil's dynamic viscosity at the contact (Pa s; 30 mPa s = 0.03)"),
            key("roughness", NUMBER, "0", "with oil_viscosity: the flanks' mean arithmetic roughness Ra (ground: about 4e-7)"),
            key("lubricant_factor", NUMBER, "1", "with oil_viscosity: ISO/TR 14179-2's lubricant factor X_L (1 mineral oil)"),
        ],
    },
    Table {
        heading: "[[port]]",
        meaning: "A shaft spring from a member to a port node the master drives: with its speed (the port torque is an output) or its torque (speed and angle are outputs).",
        probe: "[[port]]\n",
        descriptions: || catalogue::PORT.iter().map(Field::info).chain(&catalogue::PORT_INPUT).collect(),
        keys: &[
            key("name", TEXT, REQUIRED, "the port's name"),
            key("gear", TEXT, REQUIRED, "the member it drives: a gear or a carrier"),
            key("drive", TEXT, REQUIRED, "\"speed\" or \"torque\""),
            key("speed_rpm", NUMBER, "0", "start value of the speed input (speed); the train's start speed on the first port of a train that only torques drive (torque), refused on any other torque-driven port, which turns as the train does"),
            key("torque", NUMBER, "0", "start value of the torque input (torque-driven; a load is negative)"),
            key("inertia", NUMBER, "required when torque-driven", "inertia of the port node; a speed-driven port takes none"),
            key("shaft_k", NUMBER, REQUIRED, "torsional stiffness of the port shaft"),
            key("shaft_damping_ratio", NUMBER, "0.01", DAMPING),
        ],
    },
    Table {
        heading: "[[beam]]",
        meaning: "A pivoting balance beam ([Rashidi & Krantz 1992] eq. 9): springs k_a, k_b from the axial motions of two bodies to the beam ends at +-arm, the beam held axially by k_pivot.",
        probe: "[[beam]]\n",
        descriptions: || infos(&catalogue::BEAM),
        keys: &[
            key("name", TEXT, REQUIRED, "the beam's name"),
            key("gears", "[string, string]", REQUIRED, "a gear on each of the two bodies"),
            key("arm", NUMBER, REQUIRED, "distance from the pivot to each end"),
            key("k_a", NUMBER, REQUIRED, "spring from the first body"),
            key("k_b", NUMBER, REQUIRED, "spring from the second body"),
            key("k_pivot", NUMBER, REQUIRED, "axial stiffness of the pivot"),
            key("mass", NUMBER, REQUIRED, "beam mass (small but positive)"),
            key("inertia", NUMBER, REQUIRED, "beam tilt inertia (small but positive)"),
            key("damping_ratio", NUMBER, "0.01", DAMPING),
        ],
    },
    Table {
        heading: "[[stage]]",
        meaning: "Meshes that share one load (a split or confluence stage): <stage>.load_sharing reports the Omega of [Double-input split n.d.].",
        probe: "[[stage]]\n",
        descriptions: Vec::new,
        keys: &[key("name", TEXT, REQUIRED, "the stage's name"), key("meshes", "list of strings", REQUIRED, "two meshes or more with one tooth period")],
    },
    Table {
        heading: "[[planetary]]",
        meaning: "A simple planetary set ([Su et al. 2019]): planets equally spaced on the pins of a carrier. It adds the gears <set>.planet[n], the meshes <set>.sun_planet[n] and <set>.ring_planet[n], and the stage <set>.planets.",
        probe: "[[planetary]]\n",
        descriptions: || catalogue::SET.iter().chain(&catalogue::CARRIER).map(Field::info).collect(),
        keys: &[
            key("name", TEXT, REQUIRED, "the set's name"),
            key("sun", TEXT, REQUIRED, "an external gear of the train"),
            key("ring", TEXT, REQUIRED, "an internal gear of the train"),
            key("carrier", TEXT, REQUIRED, "the carrier member's name"),
            key("planets", "integer", REQUIRED, "1 to 64; (z_sun + z_ring) / planets must be whole"),
            key("planet", "inline table", REQUIRED, "the keys of a [[gear]] without name, body, face, axis_deg, internal"),
            key("sun_mesh", "inline table", REQUIRED, "the keys of a [[mesh]] without name, gears, installation_angle_deg, center_distance"),
            key("ring_mesh", "inline table", REQUIRED, "the same for the ring meshes"),
            key("driver", TEXT, "\"sun\"", "which central member drives the planets in the carrier frame: \"sun\" or \"ring\" (it picks the loaded flanks)"),
            key("carrier_mass", NUMBER, REQUIRED, "mass of the carrier"),
            key("carrier_inertia", NUMBER, REQUIRED, "polar moment of inertia of the carrier"),
            key("pin_k", NUMBER, REQUIRED, "radial and tangential stiffness of each planet pin"),
            key("pin_kz", NUMBER, "none (axially rigid)", "axial stiffness of each pin (a helical set needs it)"),
            key("pin_k_tilt", NUMBER, "none (rigid in tilt)", "moment stiffness of each pin about the planet's transverse axes: the planets tilt on their pins"),
            key("pin_damping_ratio", NUMBER, "0.01", DAMPING),
        ],
    },
    Table {
        heading: "[[clutch]]",
        meaning: "A torsional spring between two coaxial members while closed ([Su et al. 2019] eq. 12).",
        probe: "[[clutch]]\n",
        descriptions: || infos(&catalogue::CLUTCH),
        keys: &[
            key("name", TEXT, REQUIRED, "the clutch's name"),
            key("members", "[string, string]", REQUIRED, "the two members it joins"),
            key("closed", "boolean", "true", "closed: the spring acts; open: nothing"),
            key("k", NUMBER, REQUIRED, "torsional stiffness of the closed clutch"),
            key("damping_ratio", NUMBER, "0.01", DAMPING),
        ],
    },
    Table {
        heading: "[[brake]]",
        meaning: "A torsional spring from a member to the housing while closed.",
        probe: "[[brake]]\n",
        descriptions: || infos(&catalogue::BRAKE),
        keys: &[
            key("name", TEXT, REQUIRED, "the brake's name"),
            key("member", TEXT, REQUIRED, "the member it holds"),
            key("closed", "boolean", "true", "closed: the spring acts"),
            key("k", NUMBER, REQUIRED, "torsional stiffness of the closed brake"),
            key("damping_ratio", NUMBER, "0.01", DAMPING),
        ],
    },
];

/// The minimal complete examples, one per kind of train.
pub const EXAMPLES: [(&str, &str); 6] = [
    ("a gear pair", "examples/minimal/pair.toml"),
    ("a gear pair with modified flanks", "examples/minimal/flank_pair.toml"),
    ("a gear pair whose shafts tilt", "examples/minimal/tilting_pair.toml"),
    ("a two-stage reducer", "examples/minimal/two_stage.toml"),
    ("a planetary set", "examples/minimal/planetary.toml"),
    ("a face-gear drive", "examples/minimal/face_gear.toml"),
];

/// The unit and bound of a key in the file's terms, from its parameter description.
fn unit_and_bound(info: &Info) -> (String, String) {
    let unit = match info.file_unit {
        FileUnit::Degrees => "deg".to_string(),
        FileUnit::Rpm => "rpm".to_string(),
        FileUnit::Si => info.unit.name().unwrap_or("1").to_string(),
    };
    let bound = info.bound();
    let shown = |x: f64| readable(info.file_unit.from_si(x));
    (unit, format!("[{}, {}]", shown(bound.0), shown(bound.1)))
}

fn table_text(t: &Table) -> String {
    let descriptions = (t.descriptions)();
    let mut text = format!("## {}\n\n{}\n\n| key | type | default | unit | bound | meaning |\n| --- | --- | --- | --- | --- | --- |\n", t.heading, t.meaning);
    for k in t.keys {
        // A string key (the method's name) shows no numeric bound.
        let (unit, bound) = match descriptions.iter().find(|i| i.file_key == k.key && k.kind != TEXT) {
            Some(info) => unit_and_bound(info),
            None => (k.unit.to_string(), String::new()),
        };
        text += &format!("| `{}` | {} | {} | {unit} | {bound} | {} |\n", k.key, k.kind, k.default, k.meaning);
    }
    text + "\n"
}

const INTRODUCTION: &str = "# The gear-train file

A gear train is described once, in a TOML file, and `cargo xtask fmu --config FILE` makes it an
FMU. This page lists every table and key the file takes. It is generated from the project's own
definitions (`cargo xtask file-reference`; a test compares it), so it says what the FMU reads.

Units are SI (m, kg, N, s, rad) except where a key names its unit: `_deg` (degrees), `_rpm`
(revolutions per minute). A module of 2 mm is `normal_module = 2.0e-3`. The bound of a key is the
bound of its FMU parameter: a value outside it is refused when the file is read, with the file,
the entry and the bound named. A key marked \"derived\" may be omitted: the FMU computes it and
reports it as a calculated parameter; give it in the file to make it a parameter a master can
set.

Names (of gears, bearings, meshes, ports, ...) start with a letter and hold letters, digits and
`_`; they are unique across the whole file, because they name the FMU's variables
(`<mesh>.dte`, `<bearing>.fx`, ...). `mode`, `solver` and `train` are reserved.

";

const TABLES_TEXT: &str = "## Tables over the mesh cycle

`waveform = \"table\"` reads a CSV file beside the gear-train file (packaged into the FMU's
resources). `#` starts a comment; a header names the columns:

    position,stiffness,ste            one table: position in [0, 1) of the mesh cycle, N/m, m
    torque,position,stiffness,ste     one block per torque (N m on the driving gear), ascending

Every block holds the same positions, strictly increasing; the FMU interpolates linearly in
position (periodically) and in the torque the mesh carries: its mean over the last 0.5 ms,
taken every 0.5 ms from the start of the run whatever steps the master takes.

## Flank contact

`waveform = \"flanks\"` (spur, helical and internal meshes) computes the mesh stiffness and the
transmission error from the tooth flanks. The contact lines of the tooth pairs in the plane of
action are cut into `slices` across the face width; each piece is a spring with the single-pair
stiffness per unit face width of ISO 6336-1, highest mid-path: c(x) = c_max (1 - a (2x - 1)^2)
with c_max = c' and a = 0.75 (eps_alpha - 1) / eps_alpha, so that the mesh mean is ISO's
c_gamma_alpha = c' (0.75 eps_alpha + 0.25) (ISO states it for eps_alpha >= 1.2; below 1 the
stiffness is uniform along the path; a given `k_mean` scales it). Which end of a helical
contact line runs ahead follows from the driving gear's hand and its sense of rotation, so that
`misalignment` and `helix_slope` (both measured toward +z) meet the right end of the lines. The initial separation
of each piece is the sum of both gears' flank modifications there (tip and root relief, profile
crowning and slope, lead crowning, helix slope, end relief: the gear keys above, amounts along
the transverse line of action) plus the mesh's `misalignment`. At each normal force the loaded
contact is solved (a piece that does not touch carries nothing): the loaded transmission error
and the stiffness dF/d(delta).

Tooth errors (run-out, pitch deviations) make the excitation follow which teeth are in contact,
periodic in both gears' rotations (the hunting-tooth period). Teeth are numbered as they come
into mesh, tooth 0 in mesh at the mesh's phase 0; a gear in two meshes (a planet, an idler)
counts them from each mesh's phase 0. A run-out e moves the involute along the line of action by
e cos(angle of the gear - runout_phase), largest where the gear has turned by `runout_phase_deg`
from tooth 0: it adds to the transmission error and shifts the
contact by as many base pitches, which modulates the mesh (sidebands f_mesh +- f_gear). A tooth
pair whose flanks lie eps behind their places adds eps to all its separations; the TE gains the
pairs' eps weighed by their shares of the mesh stiffness (exact while the touching points stay).
`te_scale` scales the tooth errors' TE with the rest of the static TE.

The running mesh solves its contact where the integrator is: at the instantaneous mesh phase
and approach delta (the dynamic TE less the run-outs' and the path error's), the force
F = sum k_i max(0, delta - g_i) of its pieces and the stiffness of those that touch, from one
potential whose change along the phase acts back on the gears. A spur mesh exactly: each pair's
line lies across the face at one place on the path, its pieces' separations that place's
profile separation plus the slices' lead separations; its pairs enter and leave the path at
once, as events of the integration: where a pair meets its partner as it enters (no relief, or a
load beyond the relief's), the stored energy jumps, which the gears' motion pays; at a crawl, where
that motion holds less, the rest is booked as a negative loss of the mesh for that step. A helical mesh piece by piece, each piece's stiffness and
separation exact at 128 phases of the mesh cycle and linear between (which pieces touch is
decided at the instantaneous phase: within rounding of the exact contact where the profiles are
smooth, within a few nanometres across a relief's start). The back flanks (a reversed load:
coast, regeneration; with `backlash` beyond the clearance) are a contact like the driving ones,
with the same modifications, their path run from the driving gear's tip to its root and the
misalignment mirrored; a pair's back flanks pass their pitch point half a base pitch after its
driving flanks pass theirs (teeth of equal thickness and space on the working pitch circle).
Pitch deviations move each pair of a spur mesh by its own; a helical mesh takes their sum
weighed by the pairs' shares of the stiffness at the load on the tables below, and the back
flanks take none. A mesh whose gears tilt takes the mean misalignment of every 0.5 ms of the run
(whatever the master's steps).

The FMU also solves the contact onto tables when it is instantiated, and again when it leaves
initialization mode after a parameter changed: on 64 phases of the mesh cycle and 16 normal
forces up to the one at which ISO 6336-2's nominal contact stress reaches 2500 MPa (uniform
steps in contact stress). The static start takes from them the mean stiffness and TE of the load
the mesh carries, the natural frequencies the stiffness of the middle block (a nominal contact
stress of 1250 MPa), and a mesh whose `ripple_scale` or `te_scale` is not 1 runs on them (the
study scales act on waveforms about their means), as on a table with a torque column: the
stiffness and the static TE of the load the mesh carries, linearised about it.
`<mesh>.face_load_factor` (K_Hbeta: the largest load of a slice over its share of the mesh force
by stiffness, which is ISO 6336-1's largest over mean load per unit face width where the
stiffness is uniform across the face, and 1 for aligned unmodified flanks of any helix) and
`<mesh>.pairs_in_contact` (the loaded contact-line width over the face width) report the contact
now, on the flanks that touch.

## Friction and losses

A mesh's `friction_coefficient` mu puts the sliding friction mu F_i on each tooth pair in
contact, F_i its share of the normal force: across the line of action in the transverse plane,
against the actual sliding of the flanks at that point (the gears' rolling and every vibration,
backwards running and idling included), with its moment arms on both gears from the contact's
place on the path (and, where the gears tilt, its moments about their tilts). In running gears
the sliding reverses where the pair passes the pitch point; within 0.1 mm/s of zero sliding
the friction grows in proportion to it (the regularisation of its sign, the linear branch of a
lubricated contact's traction at small slip), so that the flanks stick there while the bearings
take up the friction's reversal, and its loss is never negative. The shares: for a spur mesh
equal pairs, for a helical one a load uniform along its contact lines, each point's sliding
taken exactly; a flanks mesh's solved loads (per slice), each against its own actual sliding
(a flanks mesh on its tables, with study scales
away from 1, takes its tables' arms, the sign of the sliding in rolling gears with the sense of
the actual rolling: exact while the rolling dominates the sliding, as in running gears). Instead of a constant coefficient, `oil_viscosity` with
`roughness` (and `lubricant_factor`) gives ISO/TR 14179-2's mean coefficient, taken every 0.5 ms
from the start of the run from the mean load of the 0.5 ms before and the speed (whatever steps
the master takes: a run at 1 or 5 ms steps equals the run at 0.1 ms). Friction acts with the force's
magnitude whichever flanks carry it, on the mesh's one line of action and path (as the mesh's
spring does: the back flanks' own line of action is not modelled; a flanks mesh's back flanks
take their places on their own path); a face-gear mesh takes none. A bearing loses `drag_torque` and `friction_coefficient`
times its load times half its `mean_diameter` against its body's actual spin, in proportion to
it within 0.1 rad/s of rest: a coasting shaft stops when its drag has taken its kinetic energy,
and then stays at rest.

The mesh stiffness and the static TE vary with the mesh phase, and so does the tooth spring's
energy k f^2 / 2: its reaction F e'(phi) - k'(phi) f^2 / 2 acts on the gears' rotations (where a
rectangular wave jumps, as an impulse), so that the ports pay for what the waves do, and for
every loss. `<mesh>.power_loss`, `<bearing>.power_loss`, `train.power_loss` (friction and every
damper), `<port>.power`, `train.efficiency` (means over the last communication step) and
`train.heat` (since the start) report it. `train.efficiency` is 1 - loss / (the power the ports
put in), whichever way the power flows (a motor driving, or a wheel regenerating): never above
1, and over whole mesh cycles of steady running the ports' power out over in (within a shorter
step the ports' powers also carry the energy the train stores and gives back); it reads 0 while
no power flows in, or where the losses exceed it (the stored energy pays them, as in a
coast-down).

";

/// The whole reference.
pub fn text() -> String {
    let mut text = INTRODUCTION.to_string();
    for t in TABLES {
        text += &table_text(t);
    }
    text += TABLES_TEXT;
    text += "## Minimal complete examples\n\nEach resolves and assembles as it stands (a test makes sure): copy one and edit it.\n\n";
    for (kind, path) in EXAMPLES {
        let example = std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"));
        text += &format!("### {kind} (`{path}`)\n\n```toml\n{}```\n\n", example);
    }
    text
}

/// The keys the schema takes in a table: serde names them when it meets an unknown one.
fn schema_keys(probe: &str) -> Vec<String> {
    let text = format!("{probe}zz_not_a_key = 1\n");
    let error = geartrain::train::Train::parse(&text, "probe").map(|_| ()).expect_err("an unknown key is refused").to_string();
    // "expected one of `a`, `b`, ...", "expected `a` or `b`" or "expected `a`": the quoted words.
    let list = error.split("expected ").nth(1).unwrap_or_default();
    list.split('`').skip(1).step_by(2).map(str::to_string).collect()
}

/// Every key of the schema is listed, and no other.
fn check_keys() -> Result<(), String> {
    for t in TABLES {
        let schema = schema_keys(t.probe);
        let listed: Vec<&str> = t.keys.iter().map(|k| k.key).collect();
        if let Some(key) = schema.iter().find(|k| !listed.contains(&k.as_str())) {
            return Err(format!("{}: the file takes `{key}`, which the reference does not list", t.heading));
        }
        if let Some(key) = listed.iter().find(|k| !schema.iter().any(|s| s == *k)) {
            return Err(format!("{}: the reference lists `{key}`, which the file does not take", t.heading));
        }
    }
    Ok(())
}

const PATH: &str = "docs/gear-train-file.md";

pub fn write(args: &[String]) -> Result<(), String> {
    check_keys()?;
    let path = root().join(PATH);
    let generated = text();
    if args.iter().any(|a| a == "--check") {
        let current = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        return if current == generated { Ok(()) } else { Err(format!("{PATH} is out of date: run cargo xtask file-reference")) };
    }
    std::fs::write(&path, generated).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use geartrain::component::Component;

    #[test]
    fn every_key_of_the_schema_is_documented_and_no_other() {
        for t in TABLES {
            assert!(!schema_keys(t.probe).is_empty(), "{}: the probe reaches no table", t.heading);
        }
        check_keys().unwrap();
    }

    #[test]
    fn every_number_with_a_parameter_shows_its_unit_and_bound() {
        for t in TABLES {
            for info in (t.descriptions)() {
                if t.keys.iter().any(|k| k.key == info.file_key && k.kind != TEXT) {
                    let (unit, bound) = unit_and_bound(info);
                    assert!(table_text(t).contains(&format!("| {unit} | {bound} |")), "{}: {}", t.heading, info.file_key);
                }
            }
        }
    }

    #[test]
    fn the_examples_resolve_and_assemble() {
        for (kind, path) in EXAMPLES {
            Component::from_file(&root().join(path)).unwrap_or_else(|e| panic!("{kind}: {e}"));
        }
    }

    #[test]
    fn the_checked_in_reference_is_the_generated_one() {
        write(&["--check".to_string()]).unwrap();
    }
}
