//! Face-gear meshes ([Jin et al. 2018]): the ratio and its sense from the velocities at the pitch point,
//! the static tooth force along the tooth normal with its bearing reactions, the torsional
//! natural frequencies against an independent eigen-solution, and the refusals.

mod common;

use common::{parse, simulation};

use geartrain::physics::assembly::Axis;
use geartrain::train::Train;
use nalgebra::{DMatrix, Vector3};

const Z_PINION: f64 = 25.0;
const Z_FACE: f64 = 100.0;
const MODULE: f64 = 3e-3;
const ALPHA_DEG: f64 = 25.0;
const J_PINION: f64 = 2e-4;
const J_FACE: f64 = 0.09;
const J_LOAD: f64 = 1.0;
const K_MESH: f64 = 5.6e8;
const K_INPUT: f64 = 5e4;
const K_OUTPUT: f64 = 1e6;
const LOAD: f64 = 400.0;

/// A spur pinion whose axis lies in the xy-plane at `axis_deg` driving one face gear, the mesh
/// at `psi_deg`; `bearings` gives both gears their translations.
fn face_pair_text(axis_deg: f64, psi_deg: f64, face: &str, bearings: bool) -> String {
    let mut text = format!(
        r#"
name = "FacePair"
[[gear]]
name = "pinion"
teeth = {Z_PINION}
normal_module = {MODULE}
normal_pressure_angle_deg = {ALPHA_DEG}
face_width = 0.04
axis_deg = {axis_deg}
mass = 0.8
inertia = {J_PINION}

[[gear]]
name = "face"
teeth = {Z_FACE}
normal_module = {MODULE}
normal_pressure_angle_deg = {ALPHA_DEG}
face_width = 0.04
face = "{face}"
mass = 6.0
inertia = {J_FACE}

[[mesh]]
name = "mesh"
gears = ["pinion", "face"]
installation_angle_deg = {psi_deg}
k_mean = {K_MESH}
waveform = "fourier"             # no harmonics: constant stiffness, no static TE
damping_ratio = 0.05

[[port]]
name = "input"
gear = "pinion"
drive = "speed"
speed_rpm = 3000.0
shaft_k = {K_INPUT}

[[port]]
name = "output"
gear = "face"
drive = "torque"
torque = -{LOAD}
inertia = {J_LOAD}
shaft_k = {K_OUTPUT}
"#
    );
    if bearings {
        text += r#"
[[bearing]]
name = "pinion_bearing"
gear = "pinion"
kx = 5.0e8
ky = 4.0e8
kz = 3.0e8

[[bearing]]
name = "face_bearing"
gear = "face"
kx = 2.0e8
ky = 3.0e8
kz = 4.0e8
"#;
    }
    text
}

fn face_pair(axis_deg: f64, psi_deg: f64, face: &str, bearings: bool) -> Train {
    parse(&face_pair_text(axis_deg, psi_deg, face, bearings), "face pair").unwrap()
}

/// The layouts tried: the face gear above or below the pinion, on either side along its axis.
const LAYOUTS: [(f64, f64, &str); 5] = [(90.0, 90.0, "down"), (90.0, 270.0, "up"), (0.0, 180.0, "down"), (30.0, 210.0, "up"), (-60.0, -60.0, "up")];

/// Geometry of the pitch point, independent of the model: the pinion's axis a through the
/// origin, the contact at z = +-r_p (above or below it), the face gear's axis (global z) at
/// r_f along psi. Returns the face gear's speed about +z per unit pinion speed about a (equal
/// velocities at the pitch point), the unit direction the contact moves in, and +-1 for above.
fn pitch_point(axis_deg: f64, psi_deg: f64, face: &str) -> (f64, Vector3<f64>, f64) {
    let above = if face == "down" { 1.0 } else { -1.0 };
    let (r_p, r_f) = (0.5 * MODULE * Z_PINION, 0.5 * MODULE * Z_FACE);
    let (axis, psi) = (axis_deg.to_radians(), psi_deg.to_radians());
    let a = Vector3::new(axis.cos(), axis.sin(), 0.0);
    let contact = Vector3::new(0.0, 0.0, above * r_p);
    let centre = Vector3::new(r_f * psi.cos(), r_f * psi.sin(), 0.0);
    let v_pinion = a.cross(&contact);
    let v_face_per_speed = Vector3::z().cross(&(contact - centre));
    (v_pinion.dot(&v_face_per_speed) / v_face_per_speed.norm_squared(), v_pinion.normalize(), above)
}

#[test]
fn the_face_gear_turns_at_the_tooth_ratio_in_the_sense_of_the_pitch_point() {
    for (axis, psi, face) in LAYOUTS {
        let (expected, _, _) = pitch_point(axis, psi, face);
        assert!((expected.abs() - Z_PINION / Z_FACE).abs() < 1e-12);
        let train = face_pair(axis, psi, face, true);
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        let (pinion, gear) = (common::gear_index(&train, "pinion"), common::gear_index(&train, "face"));
        // Speeds are positive in each body's running direction; the sense (+-1) says which
        // that is: about +z for the face gear, about the axis a for the pinion.
        let w_pinion = sim.gear_speed(pinion);
        assert!((w_pinion - 3000.0 * std::f64::consts::PI / 30.0).abs() < 1e-9 * w_pinion, "pinion {w_pinion}");
        let sense = &sim.assembly().kinematics.sense;
        let ratio = sim.gear_speed(gear) * sense[gear] / (w_pinion * sense[pinion]);
        assert!((ratio - expected).abs() < 1e-9, "axis {axis}, psi {psi}, {face}: {ratio} against {expected}");
    }
}

#[test]
fn the_static_tooth_force_lies_along_the_normal_and_the_bearings_carry_it() {
    // The face gear carries the load T on its pitch radius: F = T / (r_f cos alpha), of which F
    // cos alpha drives it along the contact's motion and F sin alpha pushes it axially away from
    // the pinion; the pinion's bearing takes the opposite, and its shaft T r_p / r_f.
    let alpha = ALPHA_DEG.to_radians();
    let (r_p, r_f) = (0.5 * MODULE * Z_PINION, 0.5 * MODULE * Z_FACE);
    for (axis, psi, face) in LAYOUTS {
        let (_, direction, above) = pitch_point(axis, psi, face);
        let train = face_pair(axis, psi, face, true);
        let mut sim = simulation(&train).unwrap();
        sim.initialize(0.0).unwrap();
        let force = sim.mesh(0).force;
        let expected = LOAD / (r_f * alpha.cos());
        assert!((force - expected).abs() < 1e-9 * expected, "{axis} {psi} {face}: {force} against {expected}");
        let on_face = force * (alpha.cos() * direction + alpha.sin() * above * Vector3::z());
        let bearing = |b: usize| Vector3::new(sim.bearing_force(b, Axis::X), sim.bearing_force(b, Axis::Y), sim.bearing_force(b, Axis::Z));
        let (pinion_bearing, face_bearing) = (bearing(0), bearing(1));
        assert!((face_bearing - on_face).norm() < 1e-9 * force, "{axis} {psi} {face}: face bearing {face_bearing} against {on_face}");
        assert!((pinion_bearing + on_face).norm() < 1e-9 * force, "{axis} {psi} {face}: pinion bearing {pinion_bearing}");
        let input = sim.port_torque(0);
        assert!((input - LOAD * r_p / r_f).abs() < 1e-9 * LOAD, "{axis} {psi} {face}: input torque {input}");
    }
}

#[test]
fn torsional_frequencies_match_an_independent_eigen_solution() {
    // Without bearings only the rotations move: the pinion on its input shaft, the face gear,
    // the load inertia behind the output shaft; the mesh couples r_b,p theta_p and r_b,f
    // theta_f with r_b = r cos alpha: M theta'' + K theta = 0 with the 3 x 3 matrices below.
    let cos_alpha = ALPHA_DEG.to_radians().cos();
    let (rb_p, rb_f) = (0.5 * MODULE * Z_PINION * cos_alpha, 0.5 * MODULE * Z_FACE * cos_alpha);
    #[rustfmt::skip]
    let k = DMatrix::from_row_slice(3, 3, &[
        K_INPUT + K_MESH * rb_p * rb_p, K_MESH * rb_p * rb_f, 0.0,
        K_MESH * rb_p * rb_f, K_MESH * rb_f * rb_f + K_OUTPUT, -K_OUTPUT,
        0.0, -K_OUTPUT, K_OUTPUT,
    ]);
    let m_inv_sqrt = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![J_PINION, J_FACE, J_LOAD]).map(|j| 1.0 / j.sqrt()));
    let mut expected: Vec<f64> =
        (&m_inv_sqrt * k * &m_inv_sqrt).symmetric_eigen().eigenvalues.iter().map(|l| l.sqrt() / (2.0 * std::f64::consts::PI)).collect();
    expected.sort_by(f64::total_cmp);
    for (axis, psi, face) in LAYOUTS {
        let sim = simulation(&face_pair(axis, psi, face, false)).unwrap();
        let found: Vec<f64> = sim.modes().iter().map(|m| m.frequency).collect();
        assert_eq!(found.len(), 3, "{found:?}");
        for (f, e) in found.iter().zip(&expected) {
            assert!((f - e).abs() < 1e-9 * e, "{axis} {psi} {face}: {found:?} against {expected:?}");
        }
    }
}

#[test]
fn face_meshes_that_cannot_be_built_are_refused() {
    let refusal = |edit: &dyn Fn(String) -> String| {
        parse(&edit(face_pair_text(90.0, 90.0, "down", true)), "edited").map(|_| ()).expect_err("must be refused").to_string()
    };
    let across = refusal(&|t| t.replace("installation_angle_deg = 90", "installation_angle_deg = 135"));
    assert!(across.contains("installation_angle_deg = 135") && across.contains("axis_deg = 90"), "{across}");
    let contact_lines = refusal(&|t| t.replace("waveform = \"fourier\"", "waveform = \"contact_lines\""));
    assert!(contact_lines.contains("k_mean") && contact_lines.contains("waveform"), "{contact_lines}");
    let no_stiffness = refusal(&|t| t.replace("k_mean = 560000000", ""));
    assert!(no_stiffness.contains("k_mean"), "{no_stiffness}");
    let helical = refusal(&|t| t.replace("face_width = 0.04\naxis_deg", "helix_angle_deg = 20.0\nhand = \"right\"\nface_width = 0.04\naxis_deg"));
    assert!(helical.contains("spur pinion"), "{helical}");
    let reversed = refusal(&|t| t.replace("gears = [\"pinion\", \"face\"]", "gears = [\"face\", \"pinion\"]"));
    assert!(reversed.contains("list the pinion first"), "{reversed}");
    let two_modules = refusal(&|t| t.replacen("normal_module = 0.003", "normal_module = 0.004", 1));
    assert!(two_modules.contains("one module"), "{two_modules}");
    let both = refusal(&|t| t.replace("face = \"down\"", "face = \"down\"\naxis_deg = 0.0"));
    assert!(both.contains("face or axis_deg"), "{both}");
    // A spur gear about global z beside the pinion, whose axis lies in the plane.
    let spur = "\n[[gear]]\nname = \"spur\"\nteeth = 30\nnormal_module = 0.003\nface_width = 0.04\n";
    let on_body = refusal(&|t| format!("{t}{spur}body = \"pinion\"\n"));
    assert!(on_body.contains("body 'pinion'") && on_body.contains("one axis"), "{on_body}");
    let shaft = refusal(&|t| format!("{t}{spur}\n[[shaft]]\nname = \"crossed\"\ngears = [\"pinion\", \"spur\"]\nk = 1.0e4\n"));
    assert!(shaft.contains("shaft 'crossed'") && shaft.contains("coaxial"), "{shaft}");
}
