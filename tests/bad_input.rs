//! Bad gear-train files, one edit each of a valid minimal file: every one is refused (or
//! warned about) with a message that names the entry, the key and the bound, and suggests the
//! unit where a unit slip is likely; none panics. The table is the usability check of the
//! file format: what a new user's mistakes get as an answer.

use geartrain::component::Component;
use geartrain::model::Model;
use std::panic::{catch_unwind, AssertUnwindSafe};

const PAIR: &str = include_str!("../examples/minimal/pair.toml");
const PLANETARY: &str = include_str!("../examples/minimal/planetary.toml");
const TWO_STAGE: &str = include_str!("../examples/minimal/two_stage.toml");
const FLANK_PAIR: &str = include_str!("../examples/minimal/flank_pair.toml");

/// What the project answers to a file: the refusal, the warnings of an accepted file, or that
/// it panicked.
enum Answer {
    Refused(String),
    Warned(Vec<String>),
    Accepted,
    Panicked(String),
}

fn answer(text: &str) -> Answer {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // As the packager and the FMU answer: every refusal names the file.
        let mut component = Model::from_toml(text, "bad.toml").and_then(Component::new).map_err(|e| e.in_file("bad.toml"))?;
        component.prepare().map_err(|e| e.in_file("bad.toml"))?;
        Ok::<_, geartrain::error::Error>(component.warnings())
    }));
    match outcome {
        Err(payload) => {
            Answer::Panicked(payload.downcast_ref::<String>().cloned().or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default())
        }
        Ok(Err(e)) => Answer::Refused(e.to_string()),
        Ok(Ok(w)) if w.is_empty() => Answer::Accepted,
        Ok(Ok(w)) => Answer::Warned(w),
    }
}

/// `base` with `from` replaced by `to` (which must occur).
fn edit(base: &str, from: &str, to: &str) -> String {
    assert!(base.contains(from), "the base file holds {from:?}");
    base.replacen(from, to, 1)
}

/// Each case: what it is, the file, and what the answer must contain (a word after "!": must
/// not contain): a refusal that names the file, unless the first word starts with "warning:"
/// (accepted with a warning) or is "accepted".
fn cases() -> Vec<(&'static str, String, &'static [&'static str])> {
    let pair = |from: &str, to: &str| edit(PAIR, from, to);
    let planetary = |from: &str, to: &str| edit(PLANETARY, from, to);
    let two_stage = |from: &str, to: &str| edit(TWO_STAGE, from, to);
    let flanks = |from: &str, to: &str| edit(FLANK_PAIR, from, to);
    let mesh = "[[mesh]]\nname = \"mesh\"\ngears = [\"pinion\", \"wheel\"]  # the first drives\nwaveform = \"contact_lines\"   # stiffness from the contact-line length, its mean from ISO 6336-1";
    vec![
        // The file itself.
        ("not TOML", "name = \"x\"\n[[gear]\nname = 1".into(), &["bad.toml", "line"]),
        ("empty file", String::new(), &["bad.toml", "name"]),
        ("unknown top-level key", pair("description =", "descripton = \"typo\"\ndescription ="), &["descripton", "`description`"]),
        ("unknown gear key", pair("face_width = 0.025\n\n[[gear]]", "face_width = 0.025\nteth = 3\n\n[[gear]]"), &["teth", "teeth"]),
        ("teeth as text", pair("teeth = 21", "teeth = \"21\""), &["teeth", "a whole number"]),
        ("fractional teeth", pair("teeth = 21", "teeth = 21.5"), &["teeth", "a whole number"]),
        ("negative teeth", pair("teeth = 21", "teeth = -21"), &["teeth", "a whole number from 3 to 1000000", "!0 or more"]),
        ("module as text", pair("normal_module = 2.0e-3      # m, not mm", "normal_module = \"2 mm\""), &["normal_module", "a number"]),
        ("unknown drive", pair("drive = \"speed\"", "drive = \"velocity\""), &["velocity", "speed", "torque"]),
        ("unknown waveform", pair("waveform = \"contact_lines\"", "waveform = \"sine\""), &["sine", "contact_lines"]),
        ("unknown hand", pair("hand = \"right\"", "hand = \"clockwise\""), &["clockwise", "right", "left"]),
        // Names and references.
        ("no name", pair("name = \"MinimalPair\"\n", ""), &["name"]),
        ("two gears of one name", pair("name = \"wheel\"", "name = \"pinion\""), &["pinion", "twice"]),
        ("mesh names an unknown gear", pair("gears = [\"pinion\", \"wheel\"]", "gears = [\"pinion\", \"whee\"]"), &["mesh 'mesh'", "whee", "wheel"]),
        ("mesh without gears", pair("gears = [\"pinion\", \"wheel\"]  # the first drives\n", ""), &["mesh 'mesh'", "gears = [", "!unknown gear ''"]),
        ("mesh of one gear", pair("gears = [\"pinion\", \"wheel\"]", "gears = [\"pinion\", \"pinion\"]"), &["mesh 'mesh'", "'pinion' with itself"]),
        ("bearing of an unknown gear", pair("gear = \"wheel\"\nkx", "gear = \"wheal\"\nkx"), &["wheel_bearing", "wheal"]),
        ("port of an unknown gear", pair("gear = \"wheel\"\ndrive", "gear = \"wheal\"\ndrive"), &["port 'output'", "wheal"]),
        ("no port", pair("[[port]]\nname = \"input\"", "[[porter]]\nname = \"input\""), &["porter", "`port`"]),
        (
            "a gear meshing with nothing",
            pair(
                "[[bearing]]\nname = \"pinion_bearing\"",
                "[[gear]]\nname = \"idle\"\nteeth = 30\nnormal_module = 2.0e-3\nface_width = 0.02\n\n[[bearing]]\nname = \"pinion_bearing\"",
            ),
            &["idle", "nothing"],
        ),
        ("a train without a mesh", pair(mesh, ""), &["wheel", "nothing"]),
        // Gear geometry and plausibility.
        ("module in mm", pair("normal_module = 2.0e-3      # m, not mm", "normal_module = 2.0"), &["normal_module", "2e-3 m?"]),
        (
            "module in mm on both",
            edit(&pair("normal_module = 2.0e-3      # m, not mm", "normal_module = 3.0"), "normal_module = 2.0e-3\n", "normal_module = 3.0\n"),
            &["normal_module", "3e-3 m?"],
        ),
        ("zero module", pair("normal_module = 2.0e-3      # m, not mm", "normal_module = 0.0"), &["normal_module", "pinion", "> 0"]),
        ("negative module", pair("normal_module = 2.0e-3      # m, not mm", "normal_module = -2.0e-3"), &["normal_module", "pinion", "> 0"]),
        ("face width in mm", pair("face_width = 0.025\n\n[[gear]]", "face_width = 25.0\n\n[[gear]]"), &["face_width", "0.025 m?"]),
        ("face width of 30 m", pair("face_width = 0.025\n\n[[gear]]", "face_width = 30.0\n\n[[gear]]"), &["face_width", "pinion", "three diameters"]),
        ("face width of a micrometre", pair("face_width = 0.025\n\n[[gear]]", "face_width = 1.0e-6\n\n[[gear]]"), &["face_width", "pinion", "half a module"]),
        ("a million teeth", pair("teeth = 63", "teeth = 1000000"), &["wheel", "beyond the 20 m"]),
        ("two teeth", pair("teeth = 21", "teeth = 2"), &["teeth", "pinion"]),
        ("profile shift 1.5 on z 21: pointed teeth", pair("hand = \"right\"", "hand = \"right\"\nprofile_shift = 1.5"), &["pinion", "pointed"]),
        ("profile shift 1.3: thin tips", pair("hand = \"right\"", "hand = \"right\"\nprofile_shift = 1.3"), &["warning:pinion", "tip"]),
        ("helix of 80 degrees", pair("helix_angle_deg = 20.0\nhand = \"right\"", "helix_angle_deg = 80.0\nhand = \"right\""), &["helix_angle_deg", "pinion"]),
        ("helical without hand", pair("hand = \"right\"\n", ""), &["pinion", "hand"]),
        ("external helical pair of one hand", pair("hand = \"left\" ", "hand = \"right\" "), &["mesh 'mesh'", "hand"]),
        ("modules differ", pair("normal_module = 2.0e-3\nhelix", "normal_module = 2.5e-3\nhelix"), &["mesh 'mesh'", "module"]),
        (
            "pressure angle of 60 degrees",
            pair("hand = \"right\"", "hand = \"right\"\nnormal_pressure_angle_deg = 60.0"),
            &["normal_pressure_angle_deg", "pinion"],
        ),
        ("bore larger than the gear", pair("hand = \"right\"", "hand = \"right\"\nbore_diameter = 0.5"), &["bore_diameter", "pinion"]),
        ("negative mass", pair("hand = \"right\"", "hand = \"right\"\nmass = -1.0"), &["mass", "pinion"]),
        ("mass in grams", pair("hand = \"right\"", "hand = \"right\"\nmass = 800.0"), &["pinion", "mass = 800 kg", "0.8 kg?"]),
        ("mass of a gear with its shaft", pair("hand = \"right\"", "hand = \"right\"\nmass = 8.0"), &["warning:pinion", "mass = 8 kg"]),
        ("mass of a light pinion in grams", pair("hand = \"right\"", "hand = \"right\"\nmass = 250.0"), &["pinion", "mass = 250 kg", "0.25 kg?"]),
        ("mass of a pinion with a motor's rotor", pair("hand = \"right\"", "hand = \"right\"\nmass = 60.0"), &["warning:pinion", "mass = 60 kg"]),
        // Bearings, shafts, ports.
        ("negative bearing stiffness", pair("kx = 3.0e8                   # N/m", "kx = -3.0e8"), &["pinion_bearing", "kx"]),
        ("NaN bearing stiffness", pair("kx = 3.0e8                   # N/m", "kx = nan"), &["pinion_bearing", "kx"]),
        ("bearing without stiffness", pair("kx = 5.0e8\nky = 5.0e8\nkz = 3.0e8", ""), &["wheel_bearing", "stiffness"]),
        ("bearing of 1e14 N/m", pair("kx = 3.0e8                   # N/m\nky = 3.0e8", "kx = 1.0e14\nky = 1.0e14"), &["pinion_bearing", "above 1e6 Hz"]),
        ("damping ratio of 5", pair("kz = 3.0e8", "kz = 3.0e8\ndamping_ratio = 5.0"), &["damping_ratio", "wheel_bearing"]),
        ("port speed of 1e9 rpm", pair("speed_rpm = 3000.0", "speed_rpm = 1.0e9"), &["speed", "input"]),
        ("port shaft of zero stiffness", pair("shaft_k = 5.0e3              # N m/rad", "shaft_k = 0.0"), &["shaft_k", "input"]),
        ("torque port without inertia", pair("inertia = 0.05               # kg m^2 of the load's port node\n", ""), &["output", "inertia"]),
        ("speed port with a torque", pair("speed_rpm = 3000.0", "speed_rpm = 3000.0\ntorque = 10.0"), &["port 'input'", "no torque"]),
        ("a load of 1e9 N m", pair("torque = -300.0", "torque = -1.0e9"), &["mesh", "module"]),
        ("a load of 1e6 N m", pair("torque = -300.0", "torque = -1.0e6"), &["mesh 'mesh'", "module", "a unit"]),
        ("a load of 5e3 N m", pair("torque = -300.0", "torque = -5.0e3"), &["warning:mesh 'mesh'", "contact stress"]),
        ("NaN load", pair("torque = -300.0", "torque = nan"), &["output", "torque"]),
        ("infinite speed", pair("speed_rpm = 3000.0", "speed_rpm = inf"), &["input", "speed"]),
        ("shaft of 1e13 N m/rad", two_stage("k = 1.0e6 ", "k = 1.0e13 "), &["intermediate_shaft", "above 1e6 Hz"]),
        (
            "a shaft from a gear to itself",
            two_stage("gears = [\"wheel\", \"pinion2\"]", "gears = [\"wheel\", \"wheel\"]"),
            &["intermediate_shaft", "'wheel' with itself"],
        ),
        // Meshes.
        ("k_mean in N/mm", pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 4.0e5"), &["mesh 'mesh'", "k_mean"]),
        ("k_mean 1e6 times ISO", pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 4.0e14"), &["mesh 'mesh'", "k_mean"]),
        (
            "k_mean of a soft mesh in N/mm",
            pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 1.7e5"),
            &["mesh 'mesh'", "k_mean", "1.7e8 N/m?"],
        ),
        ("k_mean 50 times ISO", pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 2.5e10"), &["warning:mesh 'mesh'", "k_mean"]),
        ("k_mean 200 times ISO", pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 1.0e11"), &["mesh 'mesh'", "k_mean"]),
        ("k_mean 20 times ISO", pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 8.0e9"), &["warning:mesh 'mesh'", "k_mean"]),
        ("negative k_mean", pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = -4.0e8"), &["k_mean", "mesh 'mesh'"]),
        (
            "TE amplitude of 10 mm",
            pair("waveform = \"contact_lines\"", "waveform = \"contact_lines\"\nte_amplitude = 0.01"),
            &["mesh 'mesh'", "from te_amplitude", "1e-5 m?"],
        ),
        (
            "static TE mean in um as m",
            pair("waveform = \"contact_lines\"", "waveform = \"contact_lines\"\nste_mean = 5.0"),
            &["mesh 'mesh'", "from ste_mean", "5e-6 m?"],
        ),
        (
            "fourier terms with contact lines",
            pair("waveform = \"contact_lines\"", "waveform = \"contact_lines\"\nstiffness_cos = [1.0e7]"),
            &["mesh 'mesh'", "stiffness_cos"],
        ),
        (
            "ripple beyond the mean",
            pair("waveform = \"contact_lines\"", "waveform = \"fourier\"\nk_mean = 4.0e8\nstiffness_cos = [6.0e8]"),
            &["mesh 'mesh'", "stiffness"],
        ),
        (
            "centre distance too small",
            pair("gears = [\"pinion\", \"wheel\"]", "gears = [\"pinion\", \"wheel\"]\ncenter_distance = 0.05"),
            &["mesh 'mesh'", "center_distance"],
        ),
        (
            "centre distance in mm",
            pair("gears = [\"pinion\", \"wheel\"]", "gears = [\"pinion\", \"wheel\"]\ncenter_distance = 89.4"),
            &["mesh 'mesh'", "center_distance = 89.4 m", "0.0894 m?"],
        ),
        ("negative backlash", pair("gears = [\"pinion\", \"wheel\"]", "gears = [\"pinion\", \"wheel\"]\nbacklash = -1.0e-4"), &["backlash", "mesh 'mesh'"]),
        ("a table file that does not exist", pair("waveform = \"contact_lines\"", "waveform = \"table\"\ntable = \"missing.csv\""), &["missing.csv"]),
        // Flank meshes.
        (
            "tip relief in um as m",
            flanks("tip_relief = 8.0e-6          # m: 8 um removed at the tip", "tip_relief = 8.0"),
            &["mesh 'mesh'", "pinion", "tip_relief", "8e-6 m?"],
        ),
        (
            "tip relief without its length",
            flanks("tip_relief_length = 2.0e-3   # m along the path of contact from the tip", ""),
            &["pinion", "needs tip_relief_length"],
        ),
        (
            "relief length in mm",
            flanks("tip_relief_length = 2.0e-3   # m along the path of contact from the tip", "tip_relief_length = 2.0"),
            &["pinion", "tip_relief_length", "2e-3 m?"],
        ),
        (
            "negative lead crowning",
            flanks("lead_crowning = 4.0e-6       # m at both ends of the face width", "lead_crowning = -4e-6"),
            &["pinion", "lead_crowning"],
        ),
        (
            "misalignment in um as m",
            flanks("misalignment = 8.0e-6        # m: F_betax across the face width in the plane of action", "misalignment = 8.0"),
            &["mesh 'mesh'", "misalignment", "8e-6 m?"],
        ),
        (
            "no slices",
            flanks("misalignment = 8.0e-6        # m: F_betax across the face width in the plane of action", "slices = 0"),
            &["mesh 'mesh'", "slices"],
        ),
        (
            "a pitch error per tooth short",
            flanks("lead_crowning = 4.0e-6       # m at both ends of the face width", "pitch_errors = [1e-6, -1e-6]"),
            &["pinion", "pitch_errors", "21"],
        ),
        (
            "a rectangular wave on a helical pair below one pair in contact",
            edit(
                &edit(
                    &pair("waveform = \"contact_lines\"", "waveform = \"rectangular\""),
                    "face_width = 0.025\n\n[[gear]]",
                    "face_width = 0.025\naddendum_coefficient = 0.4\n\n[[gear]]",
                ),
                "face_width = 0.025\n\n[[bearing]]",
                "face_width = 0.025\naddendum_coefficient = 0.4\n\n[[bearing]]",
            ),
            &["mesh 'mesh'", "rectangular", "eps_alpha = 0.", "contact_lines", "!NaN", "!inf"],
        ),
        (
            "flank keys on a contact-line mesh",
            pair("face_width = 0.025\n\n[[gear]]", "face_width = 0.025\ntip_relief = 10e-6\ntip_relief_length = 2e-3\n\n[[gear]]"),
            &["pinion", "waveform = \"flanks\" only"],
        ),
        (
            "misalignment on a contact-line mesh",
            pair("waveform = \"contact_lines\"", "waveform = \"contact_lines\"\nmisalignment = 8e-6"),
            &["mesh 'mesh'", "waveform = \"flanks\" only"],
        ),
        (
            "a static TE on a flanks mesh",
            flanks("misalignment = 8.0e-6        # m: F_betax across the face width in the plane of action", "ste_cos = [1e-7]"),
            &["mesh 'mesh'", "ste_cos", "flanks"],
        ),
        // Planetary sets.
        ("planets that cannot be spaced", planetary("planets = 3 ", "planets = 5 "), &["planetary set 'set'", "equally spaced"]),
        ("ring too small for the planets", planetary("teeth = 72 ", "teeth = 70 "), &["planetary set 'set'"]),
        ("ring not internal", planetary("internal = true\n", ""), &["ring"]),
        ("set names an unknown sun", planetary("sun = \"sun\"", "sun = \"sunn\""), &["sunn"]),
        (
            "planet mesh given a centre distance",
            planetary("sun_mesh = { k_mean = 5.0e8 }", "sun_mesh = { k_mean = 5.0e8, center_distance = 0.05 }"),
            &["planetary set 'set'", "center_distance"],
        ),
        ("anisotropic bearing in a turning frame", planetary("ky = 1.0e8\n", "ky = 2.0e8\n"), &["sun_bearing", "isotropic"]),
        ("no pin stiffness", planetary("pin_k = 1.0e8\n", ""), &["[[planetary]]", "missing key `pin_k`"]),
        ("bearing of a carrier-frame body without ky", planetary("ky = 1.0e8\n", ""), &["kx", "ky"]),
        // Tilt.
        (
            "tilt held about one axis only",
            pair(
                "kz = 2.0e8\n",
                "kz = 2.0e8\naxial_position = -0.03\n\n[[bearing]]\nname = \"pinion_far\"\ngear = \"pinion\"\naxial_position = 0.03\nkx = 3.0e8\n",
            ),
            &["body 'pinion'", "along x stand at two axial positions", "k_tilt"],
        ),
        (
            "negative k_tilt",
            pair("kz = 2.0e8\n", "kz = 2.0e8\nk_tilt = -1.0e5\n"),
            &["bearing 'pinion_bearing'", "k_tilt = -100000 N.m/rad must be finite and > 0"],
        ),
        (
            "bearing place in mm",
            pair(
                "kz = 2.0e8\n",
                "kz = 2.0e8\naxial_position = -30.0\n\n[[bearing]]\nname = \"pinion_far\"\ngear = \"pinion\"\naxial_position = 30.0\nkx = 3.0e8\nky = 3.0e8\n",
            ),
            &["bearing 'pinion_bearing'", "axial_position = -30 m", "diameters", "(-0.03 m?)"],
        ),
        ("gear place not a number", pair("face_width = 0.025\n", "face_width = 0.025\naxial_position = nan\n"), &["gear 'pinion'", "axial_position", "finite"]),
        ("tilt of a sun", planetary("ky = 1.0e8\n", "ky = 1.0e8\nk_tilt = 1.0e5\n"), &["body 'sun'", "sun, ring or carrier", "not modelled"]),
        ("negative pin_k_tilt", planetary("pin_k = 1.0e8\n", "pin_k = 1.0e8\npin_k_tilt = -5.0e3\n"), &["planetary set 'set'", "pin_k_tilt", "> 0"]),
        ("a bearing of tilt alone", pair("kz = 2.0e8\n", "kz = 2.0e8\nk_tilt = 2.0e5\n"), &["accepted"]),
        // A friction coefficient of dry steel on lubricated gears: warned, with the range.
        (
            "a dry friction coefficient",
            pair("waveform = \"contact_lines\"", "waveform = \"contact_lines\"\nfriction_coefficient = 0.3"),
            &["warning:mesh 'mesh'", "friction_coefficient = 0.3", "0.02 to 0.1"],
        ),
        // A bearing's stiffness in N/mm: the bearing named with its stiffness, not the mesh.
        (
            "bearing stiffness in N/mm",
            pair("kx = 3.0e8                   # N/m\nky = 3.0e8", "kx = 3.0e5\nky = 3.0e5"),
            &["bearing 'pinion_bearing'", "gives way", "3e5 N/m", "N/mm", "3e8 N/m", "!mesh 'mesh'"],
        ),
        // Two engines whose start speeds the ratios do not allow: the port named, in rpm, and
        // the speed that fits.
        (
            "a second engine at a speed the ratios do not allow",
            geartrain::train::preset_text("DoubleInputSplit").unwrap().replace(
                "name = \"left_input\"\ngear = \"left_pinion\"\ndrive = \"speed\"\nspeed_rpm = 10000.0",
                "name = \"left_input\"\ngear = \"left_pinion\"\ndrive = \"speed\"\nspeed_rpm = 9000.0",
            ),
            &["port 'left_input'", "9000.000000 rpm", "10000.000000 rpm", "speed_rpm = 10000.000000 for port 'left_input'", "'right_input'"],
        ),
        // A start speed on a torque-driven port that is not the train's reference: refused, the
        // port named with the one the speed comes from.
        (
            "a start speed on the load's torque-driven port",
            pair("torque = -300.0              # N m: a load is negative", "torque = -300.0\nspeed_rpm = 1000.0"),
            &["port 'output'", "speed_rpm = 1000 is ignored", "port 'input'", "leave it out"],
        ),
        (
            "a second start speed in a train that only torques drive",
            pair("drive = \"speed\"\nspeed_rpm = 3000.0", "drive = \"torque\"\ninertia = 0.01\nspeed_rpm = 3000.0")
                .replace("torque = -300.0              # N m: a load is negative", "torque = -300.0\nspeed_rpm = 1000.0"),
            &["port 'output'", "is ignored", "port 'input'", "only torques drive"],
        ),
        // The base files themselves are good.
        ("the pair as given", PAIR.to_string(), &["accepted"]),
        ("the planetary set as given", PLANETARY.to_string(), &["accepted"]),
        ("the two-stage reducer as given", TWO_STAGE.to_string(), &["accepted"]),
        ("the flank pair as given", FLANK_PAIR.to_string(), &["accepted"]),
    ]
}

#[test]
fn every_bad_file_gets_a_clear_answer_and_none_panics() {
    let mut failures = Vec::new();
    for (what, text, expected) in cases() {
        let (kind, message) = match answer(&text) {
            Answer::Refused(m) => ("refused", m),
            Answer::Warned(w) => ("warning", w.join(" | ")),
            Answer::Accepted => ("accepted", String::new()),
            Answer::Panicked(m) => ("PANICKED", m),
        };
        println!("{what}: {kind}: {}", message.replace('\n', " / "));
        let kind_ok = match expected.first() {
            Some(&"accepted") => kind == "accepted",
            Some(e) if e.starts_with("warning:") => kind == "warning",
            _ => kind == "refused" && message.starts_with("bad.toml: "),
        };
        let words: Vec<&str> = expected.iter().filter(|e| **e != "accepted").map(|e| e.trim_start_matches("warning:")).collect();
        // A word after "!" must not appear.
        let answered = |w: &&str| w.strip_prefix('!').map_or_else(|| message.contains(w), |absent| !message.contains(absent));
        if !kind_ok || !words.iter().all(answered) {
            failures.push(format!("{what}: {kind}: {message} (expected {expected:?})"));
        }
    }
    assert!(failures.is_empty(), "{} of {} cases answered badly:\n{}", failures.len(), cases().len(), failures.join("\n"));
}

#[test]
fn a_tooth_count_set_through_fmi_meets_the_pitch_errors_check_of_the_file() {
    // A flanks pinion with one pitch error per tooth (21), its tooth count then set to 22 as a
    // master sets a parameter: refused with the gear and the counts named, as the file would be.
    let errors: Vec<String> = (0..21).map(|i| format!("{:e}", 1e-6 * ((i % 3) as f64 - 1.0))).collect();
    let text = FLANK_PAIR.replacen(
        "lead_crowning = 4.0e-6       # m at both ends of the face width",
        &format!("lead_crowning = 4.0e-6\npitch_errors = [{}]", errors.join(", ")),
        1,
    );
    let mut component = Model::from_toml(&text, "pitch.toml").and_then(Component::new).expect("21 errors for 21 teeth");
    let vr = component.variables().iter().position(|v| v.name == "pinion.teeth").expect("teeth is a parameter") as u32;
    component.set(vr, 22.0).expect("a whole number in its range");
    let Err(refusal) = component.prepare().map(|_| ()) else { panic!("22 teeth with 21 pitch errors accepted") };
    let refusal = refusal.to_string();
    assert!(refusal.contains("gear 'pinion'") && refusal.contains("pitch_errors holds 21 values") && refusal.contains("22 for this gear"), "{refusal}");
}
