//! documentation/index.html of an FMU: the train's schematic (an SVG drawn from the gear-train
//! file), the equations, every variable with unit and meaning, and the gear-train file itself,
//! whose comments give the source of every number.

use geartrain::fmi2::exports::TRAIN_FILE;
use geartrain::interface::{Causality, Variable};
use geartrain::model::{GearForm, Member, MemberId, Model};
use geartrain::physics::geometry::reference_diameter;
use geartrain::simulation::Equations;
use geartrain::units::shortest;

use crate::side_view;
use geartrain::train::Drive;
use std::fmt::Write;

pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Centres of the members (gears, then carriers) in the transverse plane, m: the first gear at
/// the origin, every other placed from a meshing neighbour by the centre distance along the
/// installation angle (the centre line from the first gear of a mesh to the second; a planet's
/// in the frame of its carrier at rest); members on one body, joined by a shaft or a clutch, or
/// a carrier and its sun share a centre.
fn member_centres(model: &Model, equations: &Equations) -> Vec<[f64; 2]> {
    let n = model.member_count();
    let mut coaxial: Vec<(usize, usize)> = model.shafts.values().map(|s| (s.members[0].0, s.members[1].0)).collect();
    coaxial.extend(model.clutches.values().map(|c| (c.members[0].0, c.members[1].0)));
    coaxial.extend(model.sets.iter().map(|(s, set)| (model.carrier_member(s).0, set.sun.0)));
    for body in model.bodies.values() {
        coaxial.extend(body.members.windows(2).map(|w| (w[0].0, w[1].0)));
    }
    let mut centre: Vec<Option<[f64; 2]>> = vec![None; n];
    let mut placed_any = true;
    while centre.iter().any(Option::is_none) {
        if !placed_any {
            // A member nothing reaches from the placed ones: start a new group beside them.
            let right = centre.iter().flatten().map(|c| c[0]).fold(0.0, f64::max);
            let g = centre.iter().position(Option::is_none).expect("some unplaced");
            centre[g] = Some([right + 0.6 * member_radius(model, equations, MemberId(g)) + 0.05, 0.0]);
        }
        if centre.iter().all(Option::is_none) {
            centre[0] = Some([0.0, 0.0]);
        }
        placed_any = false;
        for &(g, h) in &coaxial {
            match (centre[g], centre[h]) {
                (Some(c), None) => centre[h] = Some(c),
                (None, Some(c)) => centre[g] = Some(c),
                _ => continue,
            }
            placed_any = true;
        }
        for (m, element) in model.meshes.values().zip(&equations.assembly.meshes) {
            let (a, b) = (m.gears[0].0, m.gears[1].0);
            let distance = element.geometry.center_distance;
            let psi = model.angle(&m.installation_angle).unwrap_or(0.0);
            let offset = [distance * psi.cos(), distance * psi.sin()];
            match (centre[a], centre[b]) {
                (Some(c), None) => {
                    centre[b] = Some([c[0] + offset[0], c[1] + offset[1]]);
                    placed_any = true;
                }
                (None, Some(c)) => {
                    centre[a] = Some([c[0] - offset[0], c[1] - offset[1]]);
                    placed_any = true;
                }
                _ => {}
            }
        }
    }
    centre.into_iter().map(|c| c.expect("placed")).collect()
}

/// A gear's pitch radius; a carrier's radius, the centre distance of its sun and planets.
fn member_radius(model: &Model, equations: &Equations, member: MemberId) -> f64 {
    match model.member(member) {
        Member::Carrier(s) => equations.assembly.carrier_radius[s.0],
        Member::Gear(g) => 0.5 * reference_diameter(&model.gears[g]),
    }
}

/// The schematic: pitch circles at their centres, each mesh as a line between centres marked at
/// the pitch point, bearings as hatched grounds, ports as arrows; every element named.
fn schematic(model: &Model, equations: &Equations, centres: &[[f64; 2]]) -> String {
    let radius: Vec<f64> = model.members().map(|m| member_radius(model, equations, m)).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for (c, r) in centres.iter().zip(&radius) {
        for k in 0..2 {
            lo[k] = lo[k].min(c[k] - r);
            hi[k] = hi[k].max(c[k] + r);
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-3);
    let scale = 560.0 / span;
    let (width, height) = ((hi[0] - lo[0]) * scale + 240.0, (hi[1] - lo[1]) * scale + 160.0);
    // SVG y runs down: flip.
    let at = |p: [f64; 2]| ((p[0] - lo[0]) * scale + 120.0, (hi[1] - p[1]) * scale + 80.0);
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{height:.0}\" viewBox=\"0 0 {width:.0} {height:.0}\" font-family=\"sans-serif\" font-size=\"11\">\n\
         <title>{} in the transverse plane (x right, y up), pitch circles to scale</title>\n",
        escape(&model.name)
    );
    // Bodies: the pitch circles of their gears, concentric when a body carries several; a
    // carrier as the dotted circle of its planets' centres.
    let mut labelled_centre: Vec<[f64; 2]> = Vec::new();
    for member in model.members() {
        let g = member.0;
        let (x, y) = at(centres[g]);
        let gear = match model.member(member) {
            Member::Gear(id) => Some(&model.gears[id]),
            Member::Carrier(_) => None,
        };
        let (dash, colour) = match gear {
            Some(gear) if gear.form == GearForm::Internal => (" stroke-dasharray=\"6 3\"", "#1f4e79"),
            Some(_) => ("", "#1f4e79"),
            None => (" stroke-dasharray=\"1 3\"", "#7b3f00"),
        };
        match gear.and_then(|gear| gear.axis.map(|axis| (gear, axis.to_degrees()))) {
            // A face gear's pinion, its axis in the plane: the outline of its pitch cylinder.
            Some((gear, axis)) => {
                let (length, diameter) = (gear.face_width * scale, 2.0 * radius[g] * scale);
                let _ = writeln!(
                    svg,
                    "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{length:.1}\" height=\"{diameter:.1}\" transform=\"rotate({:.1} {x:.1} {y:.1})\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\"/>",
                    x - 0.5 * length,
                    y - 0.5 * diameter,
                    -axis
                );
            }
            None => {
                let _ = writeln!(
                    svg,
                    "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{:.1}\" fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\"{dash}/>",
                    radius[g] * scale
                );
            }
        }
        let repeats = labelled_centre.iter().filter(|c| **c == centres[g]).count();
        labelled_centre.push(centres[g]);
        let _ = writeln!(
            svg,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" fill=\"{colour}\">{}</text>",
            x,
            y - 6.0 + 13.0 * repeats as f64,
            escape(model.member_name(member))
        );
    }
    for m in model.meshes.values() {
        let (a, b) = (m.gears[0].0, m.gears[1].0);
        let (pa, pb) = (at(centres[a]), at(centres[b]));
        let distance = ((centres[b][0] - centres[a][0]).powi(2) + (centres[b][1] - centres[a][1]).powi(2)).sqrt().max(1e-12);
        // A face mesh's pitch point lies over (or under) its pinion's axis.
        let s = if matches!(model.gears[m.gears[1]].form, GearForm::Face(_)) {
            0.0
        } else if model.gears[m.gears[1]].form == GearForm::Internal {
            -radius[a] / distance
        } else {
            radius[a] / distance
        };
        let pitch = (pa.0 + s * (pb.0 - pa.0), pa.1 + s * (pb.1 - pa.1));
        let _ = writeln!(svg, "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"#999\" stroke-dasharray=\"3 3\"/>", pa.0, pa.1, pb.0, pb.1);
        let _ = writeln!(svg, "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"4\" fill=\"#c00000\"/>", pitch.0, pitch.1);
        let _ = writeln!(svg, "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"#c00000\">{}</text>", pitch.0 + 6.0, pitch.1 - 6.0, escape(&m.name));
    }
    let mut per_body: Vec<usize> = vec![0; model.member_count()];
    for bearing in model.bearings.values() {
        let g = bearing.member.0;
        let (x, y) = at(centres[g]);
        let k = per_body[g];
        per_body[g] += 1;
        let (x, y) = (x - 40.0 - 90.0 * k as f64, y + 28.0);
        let dirs: String = ["x", "y", "z"].iter().zip(bearing.stiffness).filter(|(_, k)| k.is_some()).map(|(d, _)| *d).collect();
        let _ = writeln!(
            svg,
            "<path d=\"M{:.1} {:.1} l-7 10 h14 z M{:.1} {:.1} h24 M{:.1} {:.1} l-5 5 M{:.1} {:.1} l-5 5 M{:.1} {:.1} l-5 5\" fill=\"#666\" stroke=\"#444\"/>",
            x,
            y,
            x - 12.0,
            y + 10.0,
            x - 4.0,
            y + 10.0,
            x + 4.0,
            y + 10.0,
            x + 12.0,
            y + 10.0
        );
        let _ =
            writeln!(svg, "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" fill=\"#444\" font-size=\"9\">{}</text>", x, y + 24.0, escape(&bearing.name));
        let _ = writeln!(svg, "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\" fill=\"#444\" font-size=\"9\">k {dirs}</text>", x, y + 35.0);
    }
    for port in model.ports.values() {
        let g = port.member.0;
        let (x, y) = at(centres[g]);
        let (x, y) = (x + 18.0, y + 30.0);
        let drive = match port.drive {
            Drive::Speed => "speed in",
            Drive::Torque => "torque in",
        };
        let _ = writeln!(svg, "<path d=\"M{:.1} {:.1} l30 0 m-6 -4 l6 4 l-6 4\" fill=\"none\" stroke=\"#2e7d32\" stroke-width=\"2\"/>", x, y);
        let _ = writeln!(svg, "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"#2e7d32\">{}</text>", x + 34.0, y + 4.0, escape(&port.name));
        let _ = writeln!(svg, "<text x=\"{:.1}\" y=\"{:.1}\" fill=\"#2e7d32\" font-size=\"9\">port: {drive}</text>", x + 34.0, y + 15.0);
    }
    svg += "</svg>\n";
    svg
}

/// What the schematic cannot show: shafts, clutches, brakes, planetary sets, balance beams,
/// stages.
fn connections(model: &Model) -> String {
    let mut items = String::new();
    let name = |m: MemberId| escape(model.member_name(m));
    for c in model.clutches.values() {
        let state = if c.closed { format!("closed, {:.4e} N m/rad", c.k) } else { "open".to_string() };
        let _ = writeln!(
            items,
            "<li>clutch <code>{}</code> between <code>{}</code> and <code>{}</code>: {state}</li>",
            escape(&c.name),
            name(c.members[0]),
            name(c.members[1])
        );
    }
    for b in model.brakes.values() {
        let state = if b.closed { format!("closed, {:.4e} N m/rad", b.k) } else { "open".to_string() };
        let _ = writeln!(items, "<li>brake <code>{}</code> on <code>{}</code>: {state}</li>", escape(&b.name), name(b.member));
    }
    for s in model.sets.values() {
        let _ = writeln!(
            items,
            "<li>planetary set <code>{}</code>: sun <code>{}</code>, ring <code>{}</code>, carrier <code>{}</code>, {} planets <code>{}.planet[n]</code> on pins of {:.4e} N/m; in the carrier frame the {} drives</li>",
            escape(&s.name),
            escape(&model.gears[s.sun].name),
            escape(&model.gears[s.ring].name),
            escape(&s.carrier),
            s.planets.len(),
            escape(&s.name),
            s.pin_k,
            match s.driver {
                geartrain::train::SetDriver::Sun => "sun",
                geartrain::train::SetDriver::Ring => "ring",
            }
        );
    }
    for s in model.shafts.values() {
        let _ = writeln!(
            items,
            "<li>shaft <code>{}</code>: torsional spring between <code>{}</code> and <code>{}</code>, {:.4e} N m/rad</li>",
            escape(&s.name),
            name(s.members[0]),
            name(s.members[1]),
            s.k
        );
    }
    for m in model.meshes.values() {
        let (pinion, face) = (&model.gears[m.gears[0]], &model.gears[m.gears[1]]);
        if let (Some(axis), GearForm::Face(side)) = (pinion.axis.map(f64::to_degrees), face.form) {
            let _ = writeln!(
                items,
                "<li>face-gear mesh <code>{}</code>: pinion <code>{}</code>, its axis in the plane at {axis} deg, drives face gear <code>{}</code> {} it</li>",
                escape(&m.name),
                escape(&pinion.name),
                escape(&face.name),
                if side.above() > 0.0 { "above" } else { "below" }
            );
        }
    }
    for b in model.beams.values() {
        let _ = writeln!(
            items,
            "<li>balance beam <code>{}</code>: axial balance of <code>{}</code> and <code>{}</code>, arm {:.4} m</li>",
            escape(&b.name),
            escape(&model.gears[b.gears[0]].name),
            escape(&model.gears[b.gears[1]].name),
            b.arm
        );
    }
    for s in model.stages.values() {
        let _ = writeln!(
            items,
            "<li>stage <code>{}</code>: parallel meshes {}</li>",
            escape(&s.name),
            s.meshes.iter().map(|&m| format!("<code>{}</code>", escape(&model.meshes[m].name))).collect::<Vec<_>>().join(", ")
        );
    }
    for gear in model.gears.values() {
        let body = &model.bodies[gear.body].name;
        if *body != gear.name {
            let _ = writeln!(items, "<li>gear <code>{}</code> on body <code>{}</code></li>", escape(&gear.name), escape(body));
        }
    }
    if items.is_empty() {
        String::new()
    } else {
        format!("<ul>\n{items}</ul>\n")
    }
}

const EQUATIONS: &str = "<h2>Equations</h2>\n\
<p>Coordinates: the rotation of every gear, the translations (x, y, z axial) its bearings allow (gears on one body share them), \
the tilts (&theta;<sub>x</sub>, &theta;<sub>y</sub>) of a body whose supports restrain them (radial bearings at two axial positions, a bearing's k_tilt, a planet's pin_k_tilt), \
the rotation of each torque-driven port's node and the tilt and translation of balance beams. A body's translations and tilts are those of its centre of mass. They are written as the deviation \
u = q &minus; r &Theta; from the rigid-body rotation &Theta; of the train (r: the speed ratios), so the transmission error keeps its precision however far the train turns:</p>\n\
<pre>M u'' + C u' + (K0 + &Sigma;<sub>i</sub> k<sub>i</sub>(&phi;<sub>i</sub>) v<sub>i</sub> v<sub>i</sub><sup>T</sup>) u = f &minus; M r &Theta;'' + &Sigma;<sub>i</sub> v<sub>i</sub> (k<sub>i</sub> e<sub>i</sub> + c<sub>i</sub> e<sub>i</sub>')</pre>\n\
<ul>\n\
<li>M diagonal: masses and inertias; K0, C0: bearings (springs from a body to the housing, [Rashidi & Krantz 1992] eq. 7), shafts (torsional springs, eq. 8), balance beams (eq. 9), port shafts; proportional element damping c = 2 &zeta; &radic;(k m).</li>\n\
<li>Mesh i: deflection along the tooth normal &delta;<sub>i</sub> = v<sub>i</sub><sup>T</sup> u &minus; e<sub>i</sub>(&phi;<sub>i</sub>), tooth force F<sub>i</sub> = k<sub>i</sub>(&phi;<sub>i</sub>) &delta;<sub>i</sub> + c<sub>i</sub> &delta;<sub>i</sub>' ([Rashidi & Krantz 1992] eq. 4-6, [Double-input split n.d.] eq. 5); \
with backlash b the spring term is k<sub>i</sub> f(&delta;<sub>i</sub>), f = &delta; (driving flanks), 0 (apart), &delta; + b (back flanks), reported by <code>contact</code>; \
v<sub>i</sub> holds the base radii (rotations), the line of action turned by the working pressure angle (translations) and the base helix angle (axial). \
The mesh phase &phi;<sub>i</sub> = z<sub>a</sub> &theta;<sub>a</sub> / 2&pi; follows the driving gear's angle.</li>\n\
<li>Mesh stiffness k(&phi;): mean from the file or ISO 6336-1 method B, shaped as a Fourier series, a rectangular single/double-contact wave, the length of the contact lines, or a table per torque; \
static transmission error e(&phi;) = mean + ripple + path error te_amplitude sin(2&pi;&phi; + te_phase).</li>\n\
<li>Outputs: dynamic transmission error <code>dte</code> = v<sup>T</sup> u (the relative displacement along the tooth normal), static TE <code>ste</code>, tooth force, bearing forces, gear speeds and translations; \
load sharing &Omega; = N max P<sub>k</sub> / &Sigma; max P<sub>k</sub> of each stage ([Double-input split n.d.] eq. 10-12).</li>\n\
<li>Tilts: a bearing acts at its axial position (x + &theta;<sub>y</sub> d, y &minus; &theta;<sub>x</sub> d at lever d from the centre of mass), its k_tilt on the tilts (output <code>mx</code>, <code>my</code>); \
the mesh force at the pitch point of the gear's face-width centre, r from the centre of mass: v gains &theta; &middot; (r &times; n), so a helical mesh's axial force loads the bearings with its couple; \
the spin's gyroscopic moments I<sub>p</sub> &Omega; (and, for a planet in its carrier's frame, the frame's terms) act on the tilts ([Su et al. 2019] eq. 1, 11); \
a flanks mesh takes the relative tilt in the plane of action as a misalignment of its flanks (outputs <code>rx</code>, <code>ry</code>).</li>\n\
<li>Energy and losses: the tooth spring's energy k(&phi;) f<sup>2</sup> / 2 depends on the mesh phase; its reaction F e'(&phi;) &minus; k'(&phi;) f<sup>2</sup> / 2 acts on the rotations the phase follows (at a jump of a rectangular wave as an impulse), so the ports pay for the work of the waves and for every loss. \
Sliding friction (<code>friction_coefficient</code>, or ISO/TR 14179-2's coefficient from <code>oil_viscosity</code> and <code>roughness</code>): &mu; F<sub>k</sub> on each pair in contact, across the line of action against the flanks' sliding, which reverses at the pitch point, with its moment arms on both gears from the pair's place on the path ([Vaishya & Singh 2001]); \
the pairs share F by their contact-line length (a flanks mesh: by its solved loads). Bearings lose T<sub>0</sub> + &mu;<sub>b</sub> |F| d<sub>m</sub> / 2 against the spin. \
Outputs <code>power_loss</code> of each mesh and bearing, <code>train.power_loss</code>, <code>&lt;port&gt;.power</code>, <code>train.efficiency</code> (means over the last communication step, integrated with the state), <code>train.heat</code> since the start, <code>friction_force</code> now.</li>\n\
<li>Natural modes of the mean-stiffness system: K<sub>mean</sub> &phi; = &omega;<sup>2</sup> M &phi;, with spinning bodies that tilt M x'' + G x' + K x = 0 at the start speed (whirl modes, [Meirovitch 1974]); <code>mode[n].torsional/lateral/axial/tilt</code> split its kinetic energy by kind of motion, \
<code>mode[n].mesh_strain/bearing_strain</code> its strain energy by kind of spring, <code>mode[n].part</code> names the part that moves most.</li>\n\
<li>Planetary sets: the translations of a set's bodies (sun, ring, carrier, planets on their pins) are taken in the frame of its carrier, which turns at the rigid-body rate &Omega; = w<sub>c</sub> &Theta;'; there the meshes' lines of action stand still, and each body of mass m at place p feels m (2 &Omega; J x' + &Omega;' J x &minus; &Omega;<sup>2</sup> (p + x)) on the right (Coriolis, Euler, centrifugal; J the quarter turn), the carrier the stiffness &Omega;<sup>2</sup> &Sigma; m<sub>p</sub> R<sub>c</sub><sup>2</sup> of the pins turning the planets' centrifugal loads. A planet mesh's phase follows the sun or ring against the carrier, z s (&phi; &minus; &phi;<sub>c</sub>) / 2&pi;, shifted by the planet's place. Speeds follow from Willis' equation z<sub>s</sub> (w<sub>s</sub> &minus; w<sub>c</sub>) = &minus;z<sub>r</sub> (w<sub>r</sub> &minus; w<sub>c</sub>) with the closed clutches and brakes (torsional springs between members, or to the housing).</li>\n\
<li>Face-gear meshes ([Jin et al. 2018]): a spur pinion whose axis lies in the plane drives a face gear whose axis is z and meets the pinion's; the tooth normal lies in the pinion's transverse plane at the pressure angle &alpha; from the common tangent, n = cos &alpha; t + sin &alpha; e<sub>z</sub> (toward the face gear), so the mesh couples both rotations (base radii r cos &alpha;, r<sub>f</sub> = m z<sub>f</sub> / 2), the lateral translations along t and the axial ones; z<sub>f</sub> w<sub>f</sub> = z<sub>p</sub> w<sub>p</sub> with the senses of the pitch-point velocity.</li>\n\
<li>Integration (<code>solver.method</code>): 1 Dormand-Prince 5(4), explicit; 2 TR-BDF2, implicit and L-stable, for very stiff bearings; both error-controlled (<code>solver.tolerance</code>); internal steps stop at every jump of a rectangular wave.</li>\n\
</ul>\n";

/// documentation/index.html.
pub fn documentation(model: &Model, equations: &Equations, variables: &[Variable], train_text: &str) -> String {
    let centres = member_centres(model, equations);
    let mut rows = String::new();
    for (vr, v) in variables.iter().enumerate() {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculated parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        let number = |x: f64| if x.is_finite() { shortest(x) } else { String::new() };
        let _ = writeln!(
            rows,
            "<tr><td><code>{}</code></td><td>{vr}</td><td>{causality}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&v.name),
            v.start.map_or(String::new(), number),
            number(v.bound.0),
            number(v.bound.1),
            v.unit.name().unwrap_or("1"),
            v.display_unit.unwrap_or(""),
            escape(&v.description)
        );
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{name}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}} td,th{{border-bottom:1px solid #ddd;padding:2px 6px;text-align:left}} pre{{background:#f6f6f6;padding:8px;overflow-x:auto}}</style></head>\n\
         <body>\n<h1>{name}</h1>\n<p>{description}</p>\n\
         <h2>Schematic</h2>\n{svg}{connections}{side}\
         {EQUATIONS}\
         <h2>Variables</h2>\n<p>SI units at the interface (start, min and max in them); display units for people. A calculated parameter is derived from the others: the FMU reports it after fmi2EnterInitializationMode.</p>\n\
         <table>\n<tr><th>variable</th><th>value reference</th><th>causality</th><th>start</th><th>min</th><th>max</th><th>unit</th><th>display unit</th><th>meaning</th></tr>\n{rows}</table>\n\
         <h2>Sources of the numbers</h2>\n<p>The gear-train file of this FMU (<code>resources/{TRAIN_FILE}</code>); the comment beside each number gives its source \
         (a source paper by its key, such as [Nilsson 2013], and its section or equation) or says that it was chosen, and why.</p>\n<pre>{text}</pre>\n\
         </body>\n</html>\n",
        name = escape(&model.name),
        description = escape(&model.description),
        svg = schematic(model, equations, &centres),
        side = if side_view::wanted(model, &centres) {
            format!("<h2>Side view</h2>\n<p>The axes from the side: members on one axis in a row, meshing gears in one column.</p>\n{}", side_view::side_view(model, equations, &centres))
        } else {
            String::new()
        },
        connections = connections(model),
        text = escape(train_text),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use geartrain::component::Component;

    fn page(model: Model) -> (Model, String) {
        let mut component = Component::new(model).unwrap();
        let equations = component.equations().unwrap().clone();
        let html = documentation(component.model(), &equations, component.variables(), "");
        (component.model().clone(), html)
    }

    #[test]
    fn every_variable_row_shows_its_start_and_bounds() {
        let (_, html) = page(Model::preset("GearPair").unwrap());
        let component = Component::new(Model::preset("GearPair").unwrap()).unwrap();
        for v in component.variables() {
            let row =
                html.lines().find(|l| l.starts_with(&format!("<tr><td><code>{}</code>", escape(&v.name)))).unwrap_or_else(|| panic!("{} has a row", v.name));
            let start = v.start.map_or(String::new(), shortest);
            // An unbounded side (an angle an output reports) is an empty cell.
            let number = |x: f64| if x.is_finite() { shortest(x) } else { String::new() };
            assert!(row.contains(&format!("<td>{start}</td><td>{}</td><td>{}</td>", number(v.bound.0), number(v.bound.1))), "{row}");
        }
    }

    #[test]
    fn coaxial_trains_get_a_side_view_naming_each_member_once() {
        for name in geartrain::train::PRESET_NAMES {
            let (model, html) = page(Model::preset(name).unwrap());
            // Members of different bodies share an axis in a planetary set, or where a shaft or a
            // clutch joins them (both join coaxial members only).
            let joined = model.shafts.values().map(|s| s.members).chain(model.clutches.values().map(|c| c.members));
            let shared = !model.sets.is_empty() || joined.into_iter().any(|[a, b]| model.body_of(a) != model.body_of(b));
            let face = model.gears.values().any(|g| matches!(g.form, GearForm::Face(_)));
            let side = html.split("<h2>Side view</h2>").nth(1);
            assert_eq!(side.is_some(), shared && !face, "{name}");
            let Some(side) = side else { continue };
            let svg = &side[..side.find("</svg>").unwrap()];
            for m in model.members() {
                let drawn = match model.member(m) {
                    Member::Gear(g) => model.gears[g].planet_of.is_none_or(|p| p.planet == 0),
                    Member::Carrier(_) => true,
                };
                let label = format!(">{}</text>", escape(model.member_name(m)));
                assert_eq!(svg.matches(&label).count(), usize::from(drawn), "{name}: {}", model.member_name(m));
            }
        }
    }
}
