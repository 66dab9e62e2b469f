//! The checked-in modelDescription/<Preset>.xml is exactly what the packaging writes, so that
//! every interface change shows up in review as a diff (`cargo xtask model-descriptions`).

use geartrain::component::Component;
use geartrain::fmi2::model_description::model_description;
use geartrain::model::Model;
use geartrain::train::PRESET_NAMES;
use std::path::Path;

#[test]
fn checked_in_model_descriptions_match_the_generated_ones() {
    for name in PRESET_NAMES {
        let component = Component::new(Model::preset(name).expect("listed preset")).expect("presets assemble");
        let generated = model_description(&component);
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("modelDescription/{name}.xml"));
        let checked_in = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(checked_in == generated, "{} is out of date: run `cargo xtask model-descriptions` and review the diff", path.display());
    }
}
