//! Prints, for every preset, its coordinates, lowest and highest natural frequencies and the
//! mesh geometry: `cargo run --release --example preset_summary`.

use geartrain::model::Model;
use geartrain::simulation::Simulation;
use geartrain::train::PRESET_NAMES;

fn main() {
    for name in PRESET_NAMES {
        let model = Model::preset(name).expect("listed preset");
        let sim = Simulation::new(&model).expect("presets are valid");
        let f: Vec<String> = sim.modes().iter().map(|m| format!("{:.0}", m.frequency)).collect();
        println!("{name}: {} coordinates; modes {} Hz", sim.assembly().dimension(), f.join(" "));
        for warning in &sim.assembly().warnings {
            println!("  warning: {warning}");
        }
        for (m, mesh) in model.meshes.values().zip(&sim.assembly().meshes) {
            println!(
                "  {}: eps_alpha {:.3} eps_beta {:.3} k_mean {:.3e} N/m a_w {:.2} mm",
                m.name,
                mesh.geometry.transverse_contact_ratio,
                mesh.geometry.overlap_ratio,
                mesh.excitation.mean_stiffness(mesh.excitation.waveforms()),
                mesh.geometry.center_distance * 1e3
            );
        }
    }
}
