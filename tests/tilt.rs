//! Bodies that tilt: bearings at their axial positions, the mesh force at its pitch point, the
//! gyroscopic moments of the spin (issue anchors 1-4; anchor 5, that trains without tilt
//! supports keep their results, is every other test of the suite).

mod common;

use common::{model, simulation};
use geartrain::physics::assembly::{Assembly, Axis};
use geartrain::physics::dynamics::{Dynamics, PortDrive};
use geartrain::physics::modal::natural_modes;
use geartrain::solver::OdeSystem;
use geartrain::train::{Train, PRESET_NAMES};
use nalgebra::{Matrix2, SymmetricEigen};
use std::cell::Cell;
use std::f64::consts::PI;

/// A pinion on two bearings at z = -a (kx, ky, kz) and z = +b (kx, ky) driving a wheel on one
/// bearing, with a constant mesh stiffness (no ripple, no transmission error) so that the
/// static start is the equilibrium the lever rule describes.
fn shaft(helix_deg: f64, a: f64, b: f64, [k1, k2]: [f64; 2]) -> Train {
    let hands = if helix_deg > 0.0 { ("hand = \"right\"", "hand = \"left\"") } else { ("", "") };
    let text = format!(
        r#"
name = "Shaft"
[[gear]]
name = "pinion"
teeth = 21
normal_module = 3.0e-3
helix_angle_deg = {helix_deg}
{}
face_width = 0.03
mass = 1.2
inertia = 1.5e-3
[[gear]]
name = "wheel"
teeth = 47
normal_module = 3.0e-3
helix_angle_deg = {helix_deg}
{}
face_width = 0.03
mass = 4.0
inertia = 2.0e-2
[[bearing]]
name = "left"
gear = "pinion"
axial_position = {}
kx = {k1}
ky = {k1}
kz = 2.0e8
[[bearing]]
name = "right"
gear = "pinion"
axial_position = {b}
kx = {k2}
ky = {k2}
[[bearing]]
name = "wheel_bearing"
gear = "wheel"
kx = 5.0e8
ky = 5.0e8
kz = 2.0e8
[[mesh]]
name = "mesh"
gears = ["pinion", "wheel"]
installation_angle_deg = 30.0
k_mean = 4.0e8
damping_ratio = 0.05
[[port]]
name = "input"
gear = "pinion"
drive = "speed"
speed_rpm = 3000.0
shaft_k = 2.0e4
[[port]]
name = "output"
gear = "wheel"
drive = "torque"
torque = -500.0
inertia = 0.05
shaft_k = 3.0e4
"#,
        hands.0, hands.1, -a
    );
    Train::parse(&text, "shaft").unwrap()
}

/// Anchor 1: the radial reactions of a helical pinion's two bearings are the lever rule of the
/// transverse mesh force plus the couple F_a r_w / (a + b) of its axial force.
#[test]
fn helical_pinion_bearings_carry_the_lever_rule_and_the_axial_couple() {
    let (a, b) = (0.04, 0.07);
    let train = shaft(20.0, a, b, [3.0e8, 5.0e8]);
    let mut sim = simulation(&train).unwrap();
    sim.initialize(0.0).unwrap();
    let asm = sim.assembly();
    let mesh = &asm.meshes[0];
    let force = sim.mesh(0).force;
    assert!(force > 1e3, "the mesh carries {force} N");
    // The force on the pinion, -F n, at its pitch point P = r_w (cos psi, sin psi) at z = 0.
    let f = mesh.normal.map(|n| -force * n);
    let r_w = mesh.geometry.base_radius[0] / mesh.geometry.working_pressure_angle.cos();
    let psi = 30.0_f64.to_radians();
    let (px, py) = (r_w * psi.cos(), r_w * psi.sin());
    // Equilibrium of the pinion, the bearings taking R_1 (at z = -a) and R_2 (at z = +b) from it:
    // R_1 + R_2 = f, and about its centre P x f + (-a e_z) x (-R_1) + (b e_z) x (-R_2) = 0, whose
    // transverse parts (p_y f_z - a R_1y + b R_2y, -p_x f_z + a R_1x - b R_2x) give
    // R_1 = (b f + p f_z) / (a + b): the lever rule and the couple of the axial force.
    let span = a + b;
    let expected_left = [(b * f[0] + px * f[2]) / span, (b * f[1] + py * f[2]) / span];
    let expected_right = [(a * f[0] - px * f[2]) / span, (a * f[1] - py * f[2]) / span];
    assert!(f[2].abs() > 0.2 * force, "a helical mesh has an axial force: {f:?}");
    for (bearing, expected) in [(0, expected_left), (1, expected_right)] {
        for (axis, e) in [Axis::X, Axis::Y].into_iter().zip(expected) {
            let got = sim.bearing_force(bearing, axis);
            assert!((got - e).abs() < 1e-6 * force, "bearing {bearing} {axis:?}: {got} N against the lever rule's {e} N (F = {force} N)");
        }
    }
    // The couple is there: without it the reactions would differ by far more than the tolerance.
    assert!((px * f[2] / span).abs() > 1e-2 * force);
}

/// The tilt terms of the mesh vector put the mesh force at the pitch point: the torque part of
/// r x n is the rotation entry of v, for every cylindrical mesh of the presets on the pressure
/// angle line of action.
#[test]
fn the_pitch_point_lever_is_the_base_radius_of_the_torque() {
    for name in PRESET_NAMES {
        let model = geartrain::model::Model::preset(name).unwrap();
        let asm = Assembly::new(&model).unwrap();
        for (m, mesh) in asm.meshes.iter().zip(model.meshes.values()) {
            let (Some(points), geartrain::train::LineOfAction::PressureAngle) = (m.pitch_point, mesh.line_of_action) else { continue };
            let n = m.normal;
            for (side, sign) in [(0, 1.0), (1, -1.0)] {
                let [rx, ry] = points[side];
                let torque_lever = sign * (rx * n[1] - ry * n[0]);
                let g = m.gears[side];
                let rotation = asm.member_dofs[g.0].rotation;
                let entry = m.v.iter().find(|(i, _)| *i == rotation).unwrap().1 * asm.kinematics.sense[g.0];
                assert!((torque_lever - entry).abs() < 1e-12, "{name} mesh '{}' gear {side}: r x n gives {torque_lever}, v {entry}", mesh.name);
            }
        }
    }
}

/// The two frequencies of a shaft's translation x and tilt theta_y on two bearings
/// (k_1 at -a, k_2 at +b): K = sum k_i [1, d_i; d_i, d_i^2], M = diag(m, I_d).
fn two_bearing_frequencies(m: f64, i_d: f64, [k1, k2]: [f64; 2], a: f64, b: f64) -> [f64; 2] {
    let k = Matrix2::new(k1 + k2, -k1 * a + k2 * b, -k1 * a + k2 * b, k1 * a * a + k2 * b * b);
    let scale = Matrix2::new(1.0 / m.sqrt(), 0.0, 0.0, 1.0 / i_d.sqrt());
    let eigen = SymmetricEigen::new(scale * k * scale);
    let mut f = [eigen.eigenvalues[0], eigen.eigenvalues[1]].map(|w2| w2.sqrt() / (2.0 * PI));
    f.sort_by(f64::total_cmp);
    f
}

/// A disc on a shaft between two bearings, alone with its port.
fn disc(text_bearings: &str, speed_rpm: f64) -> Train {
    let text = format!(
        r#"
name = "Disc"
[[gear]]
name = "disc"
teeth = 40
normal_module = 3.0e-3
face_width = 0.04
mass = 3.0
inertia = 8.0e-3
{text_bearings}
[[port]]
name = "input"
gear = "disc"
drive = "speed"
speed_rpm = {speed_rpm}
shaft_k = 1.0e4
"#
    );
    Train::parse(&text, "disc").unwrap()
}

/// The disc's diametral inertia about its centre: I_p / 2 + m b^2 / 12.
const DISC_DIAMETRAL: f64 = 0.5 * 8.0e-3 + 3.0 * 0.04 * 0.04 / 12.0;

/// Anchor 2: at rest, the coupled translation and tilt frequencies of a disc between two unequal
/// bearings at unequal distances equal the two-degree-of-freedom eigen-solution.
#[test]
fn disc_between_two_bearings_tilts_at_the_two_dof_frequencies() {
    let (a, b, k) = (0.05, 0.11, [2.0e8, 7.0e8]);
    let bearings = format!(
        "[[bearing]]\nname = \"b1\"\ngear = \"disc\"\naxial_position = {}\nkx = {}\nky = {}\n[[bearing]]\nname = \"b2\"\ngear = \"disc\"\naxial_position = {b}\nkx = {}\nky = {}\n",
        -a, k[0], k[0], k[1], k[1]
    );
    let train = disc(&bearings, 0.0);
    let asm = Assembly::new(&model(&train).unwrap()).unwrap();
    assert_eq!(asm.tilting.len(), 1, "the disc tilts");
    assert!((asm.tilting[0].diametral_inertia - DISC_DIAMETRAL).abs() < 1e-15);
    let modes: Vec<f64> = natural_modes(&asm, 0.0).iter().map(|m| m.frequency).collect();
    let expected = two_bearing_frequencies(3.0, DISC_DIAMETRAL, k, a, b);
    for f in expected {
        // Once in the x-z plane, once in the y-z plane.
        let matches = modes.iter().filter(|&&g| (g - f).abs() < 1e-9 * f).count();
        assert_eq!(matches, 2, "{f} Hz among {modes:?}");
    }
    // Coupled: neither is the uncoupled tilt sqrt((k1 a^2 + k2 b^2) / I_d).
    let uncoupled = ((k[0] * a * a + k[1] * b * b) / DISC_DIAMETRAL).sqrt() / (2.0 * PI);
    assert!(expected.iter().all(|f| (f - uncoupled).abs() > 1e-3 * uncoupled));
}

/// Anchor 3: a disc spinning on a tilt stiffness whirls forward and backward at the roots of
/// I_d w^2 -+ I_p Omega w - k_tilt = 0, at three speeds; the equations of motion move its whirl
/// modes as the modes say (the gyroscopic moments of `Dynamics` have the modal analysis's sign).
#[test]
fn spinning_disc_whirls_forward_and_backward_at_the_analytic_frequencies() {
    let k_tilt = 4.0e5;
    // Undamped, as the modes are.
    let bearing = format!("[[bearing]]\nname = \"b\"\ngear = \"disc\"\nk_tilt = {k_tilt}\ndamping_ratio = 0.0\n");
    for rpm in [0.0, 6000.0, 30000.0] {
        let train = disc(&bearing, rpm);
        let asm = Assembly::new(&model(&train).unwrap()).unwrap();
        let omega = rpm * PI / 30.0;
        let modes = natural_modes(&asm, omega);
        let (i_p, i_d) = (8.0e-3, DISC_DIAMETRAL);
        let root = |sign: f64| (sign * i_p * omega + ((i_p * omega).powi(2) + 4.0 * i_d * k_tilt).sqrt()) / (2.0 * i_d) / (2.0 * PI);
        for (whirl, f) in [("forward", root(1.0)), ("backward", root(-1.0))] {
            let mode = modes
                .iter()
                .find(|m| (m.frequency - f).abs() < 1e-9 * f)
                .unwrap_or_else(|| panic!("{rpm} rpm: no {whirl} whirl at {f} Hz in {:?}", modes.iter().map(|m| m.frequency).collect::<Vec<_>>()));
            // x(t) = Re(phi e^{i w t}): u = Re phi, u' = -w Im phi, and u'' must be -w^2 Re phi.
            let w = 2.0 * PI * mode.frequency;
            let n = asm.dimension();
            let quadrature = if mode.quadrature.is_empty() { vec![0.0; n] } else { mode.quadrature.clone() };
            let mut y: Vec<f64> = mode.shape.clone();
            y.extend(quadrature.iter().map(|q| -w * q));
            let drive =
                PortDrive { omega0: omega, speed_offset0: vec![0.0], speed_offset_rate: vec![0.0], speed_offset_acceleration: vec![0.0], ..Default::default() };
            let levels: Vec<Cell<Option<f64>>> = Vec::new();
            let scale = vec![1.0; 2 * n];
            let (friction, forces) = (vec![0.0; asm.meshes.len()], vec![Cell::new([0.0; 2]); asm.meshes.len()]);
            let dynamics = Dynamics {
                assembly: &asm,
                waveforms: &[],
                drive: &drive,
                error_scale: &scale,
                level_phases: &levels,
                friction: &friction,
                mesh_forces: &forces,
            };
            let mut dy = vec![0.0; dynamics.dimension()];
            dynamics.derivative(0.0, &y, &mut dy);
            let largest = mode.shape.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            for i in 0..n {
                let expected = -w * w * mode.shape[i];
                assert!((dy[n + i] - expected).abs() < 1e-7 * w * w * largest, "{rpm} rpm {whirl}: u''[{i}] = {} against {expected}", dy[n + i]);
            }
        }
        if rpm > 0.0 {
            assert!(root(1.0) > 1.01 * root(-1.0), "the whirls split with speed");
        }
    }
}

/// Anchor 4: a spur pinion whose mesh point sits midway between symmetric bearings does not
/// tilt, under load and while it runs; moving one bearing tilts it, more the further.
#[test]
fn a_spur_pinion_between_symmetric_bearings_stays_level() {
    let tilt_with = |a: f64, b: f64| {
        let mut sim = simulation(&shaft(0.0, a, b, [4.0e8, 4.0e8])).unwrap();
        sim.initialize(0.0).unwrap();
        let start = [Axis::X, Axis::Y].map(|axis| sim.gear_tilt(0, axis));
        let mut largest = start.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
        for _ in 0..20 {
            sim.step(1e-4).unwrap();
            largest = largest.max(sim.gear_tilt(0, Axis::X).abs()).max(sim.gear_tilt(0, Axis::Y).abs());
        }
        (start, largest, sim.mesh(0).force)
    };
    let (start, largest, force) = tilt_with(0.05, 0.05);
    // The mesh deflection of 1 um over a 50 mm lever is 2e-5 rad: level means far below.
    assert!(largest < 1e-12, "symmetric bearings: the pinion tilts {largest} rad (start {start:?}) at {force} N");
    let tilt = |b: f64| {
        let (start, _, _) = tilt_with(0.05, b);
        start[0].hypot(start[1])
    };
    let (t1, t2) = (tilt(0.06), tilt(0.08));
    assert!(t1 > 1e-7, "asymmetric bearings tilt the pinion: {t1} rad");
    assert!(t2 > 1.5 * t1, "further apart, more tilt: {t1} then {t2} rad");
}

/// An overhung spur pinion (both bearings on one side of its face) in a flanks mesh: the load
/// tilts it in the plane of action, which misaligns the flanks by -b (theta_a - theta_b) .
/// (e_z x e_t) and raises K_Hbeta; a helix slope deviation of the opposite amount on the pinion
/// (the lead correction a designer grinds against a shaft's deflection) brings K_Hbeta back to
/// the aligned pinion's.
fn overhung(bearings: [f64; 2], helix_slope: f64) -> Train {
    let text = format!(
        r#"
name = "Overhung"
[[gear]]
name = "pinion"
teeth = 25
normal_module = 3.0e-3
face_width = 0.03
helix_slope = {helix_slope}
[[gear]]
name = "wheel"
teeth = 41
normal_module = 3.0e-3
face_width = 0.03
[[bearing]]
name = "near"
gear = "pinion"
axial_position = {}
kx = 3.0e8
ky = 3.0e8
kz = 2.0e8
[[bearing]]
name = "far"
gear = "pinion"
axial_position = {}
kx = 3.0e8
ky = 3.0e8
[[bearing]]
name = "wheel_bearing"
gear = "wheel"
kx = 5.0e8
ky = 5.0e8
[[mesh]]
name = "mesh"
gears = ["pinion", "wheel"]
waveform = "flanks"
[[port]]
name = "input"
gear = "pinion"
drive = "speed"
speed_rpm = 100.0
shaft_k = 1.0e5
[[port]]
name = "output"
gear = "wheel"
drive = "torque"
torque = -400.0
inertia = 0.1
shaft_k = 1.0e5
"#,
        bearings[0], bearings[1]
    );
    Train::parse(&text, "overhung").unwrap()
}

#[test]
fn an_overhung_pinion_misaligns_its_flanks_and_a_lead_correction_restores_them() {
    let start = |train: &Train| {
        let mut sim = simulation(train).unwrap();
        sim.initialize(0.0).unwrap();
        sim
    };
    let aligned = start(&overhung([-0.05, -0.05], 0.0));
    assert!(aligned.assembly().tilting.is_empty());
    let tilted = start(&overhung([-0.05, -0.12], 0.0));
    // The misalignment from the tilts and the tooth normal, as the mesh's definition says.
    let mesh = &tilted.assembly().meshes[0];
    let transverse = mesh.normal[0].hypot(mesh.normal[1]);
    let e_t = [mesh.normal[0] / transverse, mesh.normal[1] / transverse];
    let theta = [Axis::X, Axis::Y].map(|axis| tilted.gear_tilt(0, axis) - tilted.gear_tilt(1, axis));
    let misalignment = -0.03 * (-theta[0] * e_t[1] + theta[1] * e_t[0]);
    assert!((misalignment - tilted.run_state().table_misalignment[0]).abs() < 1e-12, "{misalignment} against {}", tilted.run_state().table_misalignment[0]);
    assert!(misalignment.abs() > 5e-6 && misalignment.abs() < 50e-6, "the tilt misaligns the flanks by {misalignment} m");
    let factor = |sim: &geartrain::simulation::Simulation| sim.flank_indicators(0).unwrap().0;
    let (k_aligned, k_tilted) = (factor(&aligned), factor(&tilted));
    assert!(k_tilted > k_aligned + 0.2, "K_Hbeta {k_tilted} tilted, {k_aligned} aligned");
    // The free +z end of the face opens: the pinion bends away from the wheel beyond its bearings.
    assert!(misalignment > 0.0, "{misalignment}");
    let k_corrected = factor(&start(&overhung([-0.05, -0.12], -misalignment)));
    // Exact: the static start solves the contact again at the misalignment its tilts settle at.
    assert!((k_corrected - k_aligned).abs() < 1e-3 * (k_tilted - k_aligned), "K_Hbeta {k_corrected} corrected, {k_aligned} aligned, {k_tilted} tilted");
    // The correction on the other side doubles the misalignment instead.
    let doubled = factor(&start(&overhung([-0.05, -0.12], misalignment)));
    assert!(doubled > k_tilted + 0.1, "K_Hbeta {doubled} with the correction reversed, {k_tilted} without");
}

/// Which bodies tilt is the gear-train file's (the coordinates do not change with a parameter);
/// a parameter that later puts a tilting shaft's bearings at one place is refused, the body named.
#[test]
fn a_parameter_that_frees_a_tilt_is_refused() {
    let mut model = model(&shaft(20.0, 0.04, 0.07, [3.0e8, 5.0e8])).unwrap();
    Assembly::new(&model).unwrap();
    let right = model.bearings.ids().find(|&b| model.bearings[b].name == "right").unwrap();
    model.bearings[right].axial_position = Some(-0.04);
    let message = Assembly::new(&model).unwrap_err().to_string();
    assert!(message.contains("body 'pinion'") && message.contains("nothing would hold its tilt"), "{message}");
}

/// A serialized FMU state of a tilting flanks mesh, restored into a new instance, runs on as
/// the saved one does: the state carries the misalignment grid the static start solved about.
#[test]
fn a_serialized_state_of_a_tilting_flanks_mesh_runs_on_in_a_new_instance() {
    use geartrain::component::Component;
    let model = model(&overhung([-0.05, -0.12], 0.0)).unwrap();
    let mut first = Component::new(model.clone()).unwrap();
    first.start().unwrap();
    first.step(1e-3).unwrap();
    let numbers = Component::to_numbers(&first.save());
    let mut second = Component::new(model).unwrap();
    let state = second.from_numbers(&numbers).unwrap();
    second.restore(&state);
    let dte = second.variables().iter().position(|v| v.name == "mesh.dte").unwrap() as u32;
    for _ in 0..5 {
        first.step(1e-4).unwrap();
        second.step(1e-4).unwrap();
        let (a, b) = (first.get(dte).unwrap(), second.get(dte).unwrap());
        assert_eq!(a, b, "the restored run's DTE {b} against the saved run's {a}");
    }
}

/// A two-stage reducer whose intermediate shaft tilts on bearings at -30 and +110 mm, its wheel
/// at z = 0 and its pinion at z = 60 mm (so that the body's centre of mass lies off both): the
/// bearing reactions balance both mesh forces, each at its gear's pitch point and axial position,
/// force and moment about the origin solved here from the forces alone.
#[test]
fn a_countershaft_with_two_gears_balances_both_mesh_forces_at_their_places() {
    let text = include_str!("../examples/minimal/two_stage.toml")
        .replace("waveform = \"contact_lines\"", "waveform = \"fourier\"")
        .replace("body = \"intermediate\"        # the shaft body both intermediate gears sit on", "body = \"intermediate\"\naxial_position = 0.0")
        .replacen("face_width = 0.03\nbody = \"intermediate\"", "face_width = 0.03\nbody = \"intermediate\"\naxial_position = 0.06", 1)
        .replace(
            "gear = \"wheel\"               # any gear of the body names it\n",
            "gear = \"wheel\"\naxial_position = -0.03\n",
        )
        .replace("[[bearing]]\nname = \"output_bearing\"", "[[bearing]]\nname = \"intermediate_far\"\ngear = \"pinion2\"\naxial_position = 0.11\nkx = 4.0e8\nky = 4.0e8\n\n[[bearing]]\nname = \"output_bearing\"");
    let train = Train::parse(&text, "countershaft").unwrap();
    let model = model(&train).unwrap();
    let mut sim = geartrain::simulation::Simulation::new(&model).unwrap();
    sim.initialize(0.0).unwrap();
    let asm = sim.assembly();
    assert_eq!(asm.tilting.len(), 1, "the intermediate shaft tilts");
    let reference = asm.body_reference[asm.tilting[0].body.0];
    assert!(reference > 0.001 && reference < 0.059, "the centre of mass {reference} m lies between the gears");
    // The force each mesh puts on the intermediate body and where: the first mesh's wheel is its
    // second gear (+F n, at -r_w psi from its centre), the second's pinion its first (-F n, at +r_w psi).
    let mut force = [0.0; 3];
    let mut moment = [0.0; 3];
    for (mesh, sign, z, psi) in [(0, 1.0, 0.0, 0.0_f64), (1, -1.0, 0.06, -60.0_f64.to_radians())] {
        let m = &asm.meshes[mesh];
        let side = if sign > 0.0 { 1 } else { 0 };
        let r_w = m.geometry.base_radius[side] / m.geometry.working_pressure_angle.cos();
        let p = [-sign * r_w * psi.cos(), -sign * r_w * psi.sin(), z];
        let f = m.normal.map(|n| sign * sim.mesh(mesh).force * n);
        for i in 0..3 {
            force[i] += f[i];
        }
        let torque = [p[1] * f[2] - p[2] * f[1], p[2] * f[0] - p[0] * f[2], p[0] * f[1] - p[1] * f[0]];
        for i in 0..3 {
            moment[i] += torque[i];
        }
    }
    // Bearings at z_1, z_2 take R_1, R_2 from the body: R_1 + R_2 = f, and M_x + z_1 R_1y + z_2 R_2y
    // = 0, M_y - z_1 R_1x - z_2 R_2x = 0.
    let (z1, z2) = (-0.03, 0.11);
    let r1y = (-moment[0] - z2 * force[1]) / (z1 - z2);
    let r1x = (moment[1] - z2 * force[0]) / (z1 - z2);
    let expected = [(1, [r1x, r1y]), (2, [force[0] - r1x, force[1] - r1y])];
    let scale = force[0].hypot(force[1]);
    for (bearing, [ex, ey]) in expected {
        let (gx, gy) = (sim.bearing_force(bearing, Axis::X), sim.bearing_force(bearing, Axis::Y));
        assert!((gx - ex).abs() < 1e-6 * scale && (gy - ey).abs() < 1e-6 * scale, "bearing {bearing}: ({gx}, {gy}) N against ({ex}, {ey}) N");
    }
}

/// Two discs on one shaft, off its centre of mass: the coupled translation and tilt frequencies
/// of the two-degree-of-freedom solution with I_d = sum (I_p / 2 + m b^2 / 12 + m (z - z_c)^2)
/// about the mass-weighted centre z_c, the bearings' levers from z_c.
#[test]
fn two_discs_off_centre_tilt_about_their_centre_of_mass() {
    let text = r#"
name = "TwoDiscs"
[[gear]]
name = "a"
teeth = 40
normal_module = 3.0e-3
face_width = 0.04
mass = 3.0
inertia = 8.0e-3
body = "shaft"
axial_position = -0.03
[[gear]]
name = "b"
teeth = 30
normal_module = 3.0e-3
face_width = 0.02
mass = 1.0
inertia = 1.5e-3
body = "shaft"
axial_position = 0.05
[[shaft]]
name = "s"
gears = ["a", "b"]
k = 1.0e6
[[bearing]]
name = "b1"
gear = "a"
axial_position = -0.08
kx = 2.0e8
ky = 2.0e8
[[bearing]]
name = "b2"
gear = "b"
axial_position = 0.1
kx = 6.0e8
ky = 6.0e8
[[port]]
name = "input"
gear = "a"
drive = "speed"
speed_rpm = 0.0
shaft_k = 1.0e4
"#;
    let asm = Assembly::new(&model(&Train::parse(text, "two discs").unwrap()).unwrap()).unwrap();
    let z_c: f64 = (3.0 * -0.03 + 1.0 * 0.05) / 4.0;
    let i_d = 0.5 * 8.0e-3 + 3.0 * (0.04_f64.powi(2) / 12.0 + (-0.03 - z_c).powi(2)) + 0.5 * 1.5e-3 + 1.0 * (0.02_f64.powi(2) / 12.0 + (0.05 - z_c).powi(2));
    assert!((asm.tilting[0].diametral_inertia - i_d).abs() < 1e-15 * i_d);
    let modes: Vec<f64> = natural_modes(&asm, 0.0).iter().map(|m| m.frequency).collect();
    for f in two_bearing_frequencies(4.0, i_d, [2.0e8, 6.0e8], z_c + 0.08, 0.1 - z_c) {
        assert_eq!(modes.iter().filter(|&&g| (g - f).abs() < 1e-9 * f).count(), 2, "{f} Hz among {modes:?}");
    }
}

/// A planet tilting on its pin in the turning carrier frame: in the housing it whirls forward
/// at the root of I_d w^2 - I_p Omega_p w - k = 0 (Omega_p its absolute spin), so in the carrier
/// frame at w - Omega_c; the equations of motion (G, S of `TiltingBody`) move that whirl so.
#[test]
fn a_planet_whirls_in_its_carrier_frame_as_in_the_housing_less_the_carrier_rate() {
    let k_tilt = 2.0e4;
    let text = include_str!("../examples/minimal/planetary.toml").replace("pin_k = 1.0e8\n", &format!("pin_k = 1.0e8\npin_k_tilt = {k_tilt}\n"));
    let model = model(&Train::parse(&text, "tilting planets").unwrap()).unwrap();
    let asm = Assembly::new(&model).unwrap();
    let planet = asm.tilting.iter().find(|t| t.frame_per_theta != 0.0).expect("the planets tilt in the carrier frame");
    // The spur meshes act at the planet's centre: nothing but the pin holds its tilt.
    assert!(asm.meshes.iter().all(|m| m.v.iter().all(|(i, _)| !planet.tilt.contains(i))));
    let omega = 3000.0 * PI / 30.0;
    let (spin, carrier) = (planet.spin_per_theta * omega, planet.frame_per_theta * omega);
    let (i_p, i_d) = (planet.polar_inertia, planet.diametral_inertia);
    let housing = (i_p * spin + ((i_p * spin).powi(2) + 4.0 * i_d * k_tilt).sqrt()) / (2.0 * i_d);
    let w = housing - carrier;
    // In the carrier frame theta_x + i theta_y = e^{i w t}: at t = 0 theta = (1, 0), theta' = (0, w),
    // and theta'' must be (-w^2, 0).
    let n = asm.dimension();
    let mut y = vec![0.0; 2 * n];
    let [x_tilt, y_tilt] = planet.tilt;
    y[x_tilt] = 1.0;
    y[n + y_tilt] = w;
    let speeds = asm.speed_ports.len();
    let drive = PortDrive {
        omega0: omega,
        speed_offset0: vec![0.0; speeds],
        speed_offset_rate: vec![0.0; speeds],
        speed_offset_acceleration: vec![0.0; speeds],
        port_torque: vec![0.0; asm.torque_ports.len()],
        port_torque_rate: vec![0.0; asm.torque_ports.len()],
        ..Default::default()
    };
    let waveforms = asm.waveforms();
    let levels: Vec<Cell<Option<f64>>> = vec![Cell::new(None); asm.meshes.len()];
    let scale = vec![1.0; 2 * n];
    let (friction, forces) = (vec![0.0; asm.meshes.len()], vec![Cell::new([0.0; 2]); asm.meshes.len()]);
    let dynamics = Dynamics {
        assembly: &asm,
        waveforms: &waveforms,
        drive: &drive,
        error_scale: &scale,
        level_phases: &levels,
        friction: &friction,
        mesh_forces: &forces,
    };
    let mut dy = vec![0.0; dynamics.dimension()];
    dynamics.derivative(0.0, &y, &mut dy);
    // The pin's damping acts on theta_y' = w: take it out (the modes of this test are undamped).
    let damping = asm.c0[(y_tilt, y_tilt)];
    assert!((dy[n + x_tilt] + w * w).abs() < 1e-9 * w * w, "theta_x'' = {} against {}", dy[n + x_tilt], -w * w);
    assert!((dy[n + y_tilt] + damping * w / i_d).abs() < 1e-9 * w * w, "theta_y'' = {} against {}", dy[n + y_tilt], -damping * w / i_d);
    assert!(carrier.abs() > 1.0 && (spin - carrier).abs() > 1.0, "the carrier turns ({carrier} rad/s) and the planet in it ({spin} rad/s)");
}

/// The forward whirl, the higher of a spinning disc's pair, turns with the spin.
#[test]
fn the_forward_whirl_turns_with_the_spin() {
    let bearing = "[[bearing]]\nname = \"b\"\ngear = \"disc\"\nk_tilt = 4.0e5\ndamping_ratio = 0.0\n";
    let asm = Assembly::new(&model(&disc(bearing, 30000.0)).unwrap()).unwrap();
    let spin = asm.tilting[0].spin_per_theta * 30000.0 * PI / 30.0;
    let modes = natural_modes(&asm, 30000.0 * PI / 30.0);
    let [x, y] = asm.tilting[0].tilt;
    let whirls: Vec<&geartrain::physics::modal::Mode> =
        modes.iter().filter(|m| m.shape[x].abs() + m.shape[y].abs() > 0.0 && !m.quadrature.is_empty()).collect();
    let forward = whirls.iter().max_by(|a, b| a.frequency.total_cmp(&b.frequency)).unwrap();
    let backward = whirls.iter().min_by(|a, b| a.frequency.total_cmp(&b.frequency)).unwrap();
    // x(t) = Re(phi e^{i w t}): the orbit's rate theta_x theta_y' - theta_y theta_x' at t = 0.
    let sense = |m: &geartrain::physics::modal::Mode| m.shape[y] * m.quadrature[x] - m.shape[x] * m.quadrature[y];
    assert!(sense(forward) * spin > 0.0 && sense(backward) * spin < 0.0, "forward {} backward {} spin {spin}", sense(forward), sense(backward));
}
