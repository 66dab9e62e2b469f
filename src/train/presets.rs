//! Built-in presets: gear-train files embedded in the binary, one per system of a source paper (docs/references.md).

use super::Train;

pub const PRESET_NAMES: [&str; 6] = ["GearPair", "EvReducer", "SplitTorque", "DoubleInputSplit", "FaceGearSplit", "AutomaticD4"];

/// The text of a preset's gear-train file.
pub fn preset_text(name: &str) -> Option<&'static str> {
    match name {
        "GearPair" => Some(include_str!("presets/GearPair.toml")),
        "EvReducer" => Some(include_str!("presets/EvReducer.toml")),
        "SplitTorque" => Some(include_str!("presets/SplitTorque.toml")),
        "DoubleInputSplit" => Some(include_str!("presets/DoubleInputSplit.toml")),
        "FaceGearSplit" => Some(include_str!("presets/FaceGearSplit.toml")),
        "AutomaticD4" => Some(include_str!("presets/AutomaticD4.toml")),
        _ => None,
    }
}

/// A parsed preset's file; the presets are resolved by the tests, so this only fails on an
/// unknown name.
pub fn preset(name: &str) -> Option<Train> {
    preset_text(name).map(|text| Train::parse(text, &format!("preset {name}")).expect("built-in presets parse"))
}
