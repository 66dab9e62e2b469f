//! Bad gear-train files are refused with the file, the entry and what is wrong named.

mod common;

use common::parse;

use geartrain::component::Component;
use geartrain::train::preset_text;

fn gear_pair() -> String {
    preset_text("GearPair").expect("preset").to_string()
}

/// Writes `text` to a file and reads it back as a train; the error text.
fn refusal(text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("geartrain-train-file-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("case-{:x}.toml", text.len() * 31 + text.bytes().map(|b| b as usize).sum::<usize>()));
    std::fs::write(&path, text).unwrap();
    let error = Component::from_file(&path).map(|_| ()).expect_err("the file must be refused").to_string();
    assert!(error.contains(&path.display().to_string()), "the error names the file: {error}");
    error
}

#[test]
fn the_preset_file_is_accepted() {
    parse(&gear_pair(), "GearPair").expect("valid preset");
}

#[test]
fn unknown_gear_in_a_mesh_is_named() {
    let e = refusal(&gear_pair().replace("gears = [\"pinion\", \"wheel\"]", "gears = [\"pinion\", \"whee1\"]"));
    assert!(e.contains("mesh 'mesh'") && e.contains("unknown gear 'whee1'") && e.contains("pinion, wheel"), "{e}");
}

#[test]
fn negative_stiffness_is_named_with_its_bound() {
    let e = refusal(&gear_pair().replacen("kx = 2.0e8", "kx = -2.0e8", 1));
    assert!(e.contains("bearing 'pinion_bearing'") && e.contains("kx = -200000000") && e.contains("> 0"), "{e}");
}

#[test]
fn contact_ratio_below_one_is_refused() {
    // Spur gears with a stub addendum of 0.3 m_n cannot keep one tooth pair in contact.
    let text = gear_pair()
        .replace("helix_angle_deg = 32.1467", "helix_angle_deg = 0.0\naddendum_coefficient = 0.3")
        .replace("hand = \"right\"", "")
        .replace("hand = \"left\"", "");
    let e = refusal(&text);
    assert!(e.contains("mesh 'mesh'") && e.contains("contact ratio") && e.contains("below 1"), "{e}");
}

#[test]
fn missing_field_is_named_with_its_line() {
    let e = refusal(&gear_pair().replace("teeth = 19", ""));
    assert!(e.contains("missing key `teeth`") && e.contains("line"), "{e}");
}

#[test]
fn unknown_key_is_refused() {
    let e = refusal(&gear_pair().replace("k_mean = 4.19e8", "k_mean = 4.19e8\nk_maen = 1.0"));
    assert!(e.contains("unknown key"), "{e}");
    assert!(e.contains("k_maen"), "{e}");
}

#[test]
fn same_hands_of_an_external_helical_pair_are_refused() {
    let e = refusal(&gear_pair().replace("hand = \"left\"", "hand = \"right\""));
    assert!(e.contains("both right-handed"), "{e}");
}

#[test]
fn a_torque_port_needs_an_inertia() {
    let e = refusal(&gear_pair().replace("inertia = 0.1", ""));
    assert!(e.contains("port 'output'") && e.contains("inertia"), "{e}");
}

#[test]
fn duplicate_names_are_refused() {
    let e = refusal(&gear_pair().replace("name = \"wheel_bearing\"", "name = \"pinion_bearing\""));
    assert!(e.contains("bearing 'pinion_bearing'") && e.contains("used twice"), "{e}");
}
