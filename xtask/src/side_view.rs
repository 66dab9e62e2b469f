//! The side view of a train whose members share axes (planetary sets, gears and carriers on
//! coaxial shafts): a stick diagram. Each axis is a horizontal centre line at its distance from
//! the first; each gear a vertical bar of its pitch diameter, so that meshing gears touch at the
//! pitch point; the gears of one mesh stand in one column. Rings show as the stubs of their
//! teeth, carriers as the arm out to their planets' pins, shafts and bodies as thick lines along
//! the axis, clutches as a gap, brakes as grounds, ports as arrows. Of a planetary set's planets
//! the first is drawn (the others repeat it around the axis).

use geartrain::model::{GearForm, Member, MemberId, Model};
use geartrain::physics::geometry::reference_diameter;
use geartrain::simulation::Equations;
use std::fmt::Write;

use crate::documentation::escape;

/// Column pitch and margins, px.
const COLUMN: f64 = 78.0;
const MARGIN: f64 = 70.0;
const HEIGHT: f64 = 460.0;

/// Whether a train has members on one axis that are not one body (the transverse schematic
/// draws them on top of each other) and no face gear (whose pinion's axis lies across).
pub fn wanted(model: &Model, centres: &[[f64; 2]]) -> bool {
    let face = model.gears.values().any(|g| matches!(g.form, GearForm::Face(_)));
    let shared = (0..centres.len()).any(|a| (0..a).any(|b| same(centres[a], centres[b]) && model.body_of(MemberId(a)) != model.body_of(MemberId(b))));
    shared && !face
}

fn same(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-9
}

/// The members drawn: all but the second and later planets of each set.
fn drawn(model: &Model, m: MemberId) -> bool {
    match model.member(m) {
        Member::Gear(g) => model.gears[g].planet_of.is_none_or(|p| p.planet == 0),
        Member::Carrier(_) => true,
    }
}

/// Where each drawn member goes: its axis, the axes' heights (m from the first), its column.
struct Layout {
    axis_of: Vec<usize>,
    height: Vec<f64>,
    column: Vec<Option<usize>>,
    columns: usize,
}

impl Layout {
    fn new(model: &Model, equations: &Equations, centres: &[[f64; 2]]) -> Layout {
        // Axes: one per distinct centre.
        let mut axes: Vec<[f64; 2]> = Vec::new();
        let axis_of: Vec<usize> = centres
            .iter()
            .map(|&c| {
                axes.iter().position(|&a| same(a, c)).unwrap_or_else(|| {
                    axes.push(c);
                    axes.len() - 1
                })
            })
            .collect();
        let meshes: Vec<usize> =
            (0..model.meshes.len()).filter(|&i| model.meshes.values().nth(i).is_some_and(|m| m.gears.iter().all(|&g| drawn(model, g.into())))).collect();
        let height = heights(model, equations, &axis_of, axes.len(), &meshes);
        let (column, columns) = columns(model, &axis_of, &meshes);
        Layout { axis_of, height, column, columns }
    }
}

/// Heights of the axes: the first at 0, each other at the centre distance from one it meshes
/// with (so that the bars of meshing gears touch at the pitch point).
fn heights(model: &Model, equations: &Equations, axis_of: &[usize], axes: usize, meshes: &[usize]) -> Vec<f64> {
    let mut height: Vec<Option<f64>> = vec![None; axes];
    height[axis_of[0]] = Some(0.0);
    for _ in 0..axes {
        for &i in meshes {
            let m = model.meshes.values().nth(i).expect("listed");
            let (a, b) = (axis_of[m.gears[0].0], axis_of[m.gears[1].0]);
            let distance = equations.assembly.meshes[i].geometry.center_distance;
            match (height[a], height[b]) {
                (Some(h), None) => height[b] = Some(h + distance),
                (None, Some(h)) => height[a] = Some(h + distance),
                _ => {}
            }
        }
        // An axis no mesh reaches (a carrier's own is its sun's): beside the highest.
        if let Some(free) = height.iter().position(Option::is_none) {
            if meshes.iter().all(|&i| {
                let m = model.meshes.values().nth(i).expect("listed");
                m.gears.iter().all(|g| axis_of[g.0] != free)
            }) {
                height[free] = Some(height.iter().flatten().fold(0.0, |a: f64, &b| a.max(b)) + 0.05);
            }
        }
    }
    height.into_iter().map(|h| h.unwrap_or(0.0)).collect()
}

/// Columns: a planetary set in one, its carrier beside it; the gears of a mesh in one where
/// their axes allow; a member without a mesh in its own. Returns them and their count.
fn columns(model: &Model, axis_of: &[usize], meshes: &[usize]) -> (Vec<Option<usize>>, usize) {
    let n = model.member_count();
    let mut column: Vec<Option<usize>> = vec![None; n];
    let mut next = 0;
    let mut taken: Vec<(usize, usize)> = Vec::new(); // (axis, column)
    let place = |column: &mut Vec<Option<usize>>, m: usize, c: usize, taken: &mut Vec<(usize, usize)>| {
        column[m] = Some(c);
        taken.push((axis_of[m], c));
    };
    // A planetary set in one column (sun, its first planet, ring), its carrier beside it.
    for (s, set) in model.sets.iter() {
        for g in [set.sun, set.planets[0], set.ring] {
            place(&mut column, g.0, next, &mut taken);
        }
        place(&mut column, model.carrier_member(s).0, next + 1, &mut taken);
        next += 2;
    }
    for &i in meshes {
        let m = model.meshes.values().nth(i).expect("listed");
        let (a, b) = (m.gears[0].0, m.gears[1].0);
        match (column[a], column[b]) {
            (Some(c), None) if !taken.contains(&(axis_of[b], c)) || axis_of[b] == axis_of[a] => place(&mut column, b, c, &mut taken),
            (None, Some(c)) if !taken.contains(&(axis_of[a], c)) || axis_of[b] == axis_of[a] => place(&mut column, a, c, &mut taken),
            (None, None) => {
                place(&mut column, a, next, &mut taken);
                place(&mut column, b, next, &mut taken);
                next += 1;
            }
            (Some(_), None) => {
                place(&mut column, b, next, &mut taken);
                next += 1;
            }
            (None, Some(_)) => {
                place(&mut column, a, next, &mut taken);
                next += 1;
            }
            _ => {}
        }
    }
    for m in 0..n {
        if column[m].is_none() && drawn(model, MemberId(m)) {
            place(&mut column, m, next, &mut taken);
            next += 1;
        }
    }
    (column, next)
}

pub fn side_view(model: &Model, equations: &Equations, centres: &[[f64; 2]]) -> String {
    let layout = Layout::new(model, equations, centres);
    let Layout { axis_of, height, column, columns: next } = &layout;
    let n = model.member_count();
    let radius = |m: usize| match model.member(MemberId(m)) {
        Member::Gear(g) => 0.5 * reference_diameter(&model.gears[g]),
        Member::Carrier(s) => equations.assembly.carrier_radius[s.0],
    };
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for m in (0..n).filter(|&m| drawn(model, MemberId(m))) {
        lo = lo.min(height[axis_of[m]] - radius(m));
        hi = hi.max(height[axis_of[m]] + radius(m));
    }
    let scale = HEIGHT / (hi - lo).max(1e-3);
    let width = 2.0 * MARGIN + COLUMN * (*next).max(1) as f64 + 80.0;
    let total = HEIGHT + 2.0 * MARGIN;
    let y_of = |h: f64| MARGIN + (hi - h) * scale;
    let x_of = |m: usize| MARGIN + 40.0 + COLUMN * column[m].unwrap_or(0) as f64;
    let mut svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width:.0}\" height=\"{total:.0}\" viewBox=\"0 0 {width:.0} {total:.0}\" font-family=\"sans-serif\" font-size=\"10\">\n\
         <title>{} from the side: axes as centre lines, gears as bars of their pitch diameter (to scale across, not along the axes)</title>\n",
        escape(&model.name)
    );
    // Centre lines, across the columns of their members.
    for (a, &h) in height.iter().enumerate() {
        let xs: Vec<f64> = (0..n).filter(|&m| axis_of[m] == a && column[m].is_some()).map(x_of).collect();
        if xs.is_empty() {
            continue;
        }
        let (x0, x1) = (xs.iter().fold(f64::INFINITY, |a, &b| a.min(b)) - 25.0, xs.iter().fold(0.0, |a: f64, &b| a.max(b)) + 25.0);
        let _ = writeln!(svg, "<line x1=\"{x0:.1}\" y1=\"{y:.1}\" x2=\"{x1:.1}\" y2=\"{y:.1}\" stroke=\"#888\" stroke-dasharray=\"12 3 2 3\"/>", y = y_of(h));
    }
    draw_links(&mut svg, model, &layout, &x_of, &y_of);
    draw_members(&mut svg, model, &layout, &radius, &x_of, &y_of);
    // Brakes: grounds under their member on its axis; ports: arrows into it.
    let mut grounds = vec![0usize; n];
    let ground = |svg: &mut String, grounds: &mut Vec<usize>, m: MemberId, text: String, colour: &str| {
        let (x, y) = (x_of(m.0) + 12.0 * grounds[m.0] as f64, y_of(height[axis_of[m.0]]) + 4.0);
        grounds[m.0] += 1;
        let _ = writeln!(svg, "<path d=\"M{x:.1} {y:.1} l-5 9 h10 z\" fill=\"{colour}\"/>");
        let _ = writeln!(
            svg,
            "<text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\" fill=\"{colour}\" font-size=\"8\">{}</text>",
            y + 18.0 + 9.0 * (grounds[m.0] - 1) as f64,
            escape(&text)
        );
    };
    for b in model.brakes.values().filter(|b| column[b.member.0].is_some()) {
        ground(&mut svg, &mut grounds, b.member, format!("brake {}", b.name), "#a00000");
    }
    for p in model.ports.values().filter(|p| column[p.member.0].is_some()) {
        let (x, y) = (x_of(p.member.0), y_of(height[axis_of[p.member.0]]));
        let _ = writeln!(svg, "<path d=\"M{:.1} {y:.1} h-22 m6 -4 l-6 4 l6 4\" fill=\"none\" stroke=\"#2e7d32\" stroke-width=\"2\"/>", x - 6.0);
        let _ = writeln!(svg, "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\" fill=\"#2e7d32\">{}</text>", x - 30.0, y + 4.0, escape(&p.name));
    }
    svg += "</svg>\n";
    svg
}

/// Shafts and bodies along their axis; clutches with a gap.
fn draw_links(svg: &mut String, model: &Model, layout: &Layout, x_of: &dyn Fn(usize) -> f64, y_of: &dyn Fn(f64) -> f64) {
    let Layout { axis_of, height, column, .. } = layout;
    let mut links: Vec<(MemberId, MemberId, &str, String)> = model.shafts.values().map(|s| (s.members[0], s.members[1], "shaft", s.name.clone())).collect();
    links.extend(model.clutches.values().map(|c| (c.members[0], c.members[1], "clutch", c.name.clone())));
    for body in model.bodies.values() {
        links.extend(body.members.windows(2).map(|w| (w[0], w[1], "body", String::new())));
    }
    let mut labels_on_axis = vec![0usize; height.len()];
    for (a, b, kind, name) in links {
        if column[a.0].is_none() || column[b.0].is_none() {
            continue;
        }
        let (xa, xb, y) = (x_of(a.0), x_of(b.0), y_of(height[axis_of[a.0]]));
        let (x0, x1) = (xa.min(xb), xa.max(xb));
        let _ = writeln!(svg, "<line x1=\"{x0:.1}\" y1=\"{y:.1}\" x2=\"{x1:.1}\" y2=\"{y:.1}\" stroke=\"#1f4e79\" stroke-width=\"4\"/>");
        let middle = 0.5 * (x0 + x1);
        if kind == "clutch" {
            let _ = writeln!(
                svg,
                "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"8\" height=\"16\" fill=\"white\" stroke=\"#b8860b\" stroke-width=\"2\"/>",
                middle - 4.0,
                y - 8.0
            );
        }
        if !name.is_empty() {
            // Neighbouring labels of one axis alternate between two rows.
            let row = labels_on_axis[axis_of[a.0]] % 2;
            labels_on_axis[axis_of[a.0]] += 1;
            let _ = writeln!(
                svg,
                "<text x=\"{middle:.1}\" y=\"{:.1}\" text-anchor=\"middle\" fill=\"#555\" font-size=\"9\">{kind} {}</text>",
                y + 18.0 + 11.0 * row as f64,
                escape(&name)
            );
        }
    }
}

/// The members: gears as bars (a ring as its teeth's stubs), carriers as the arm to their
/// first planet's pin, each named.
fn draw_members(svg: &mut String, model: &Model, layout: &Layout, radius: &dyn Fn(usize) -> f64, x_of: &dyn Fn(usize) -> f64, y_of: &dyn Fn(f64) -> f64) {
    let Layout { axis_of, height, column, .. } = layout;
    let n = model.member_count();
    for m in (0..n).filter(|&m| column[m].is_some()) {
        let (x, h, r) = (x_of(m), height[axis_of[m]], radius(m));
        let (top, bottom, axis_y) = (y_of(h + r), y_of(h - r), y_of(h));
        match model.member(MemberId(m)) {
            Member::Gear(g) if model.gears[g].form == GearForm::Internal => {
                // A ring: its teeth at the pitch circle, pointing inward, and its web outside.
                for (tooth, out) in [(top, top - 10.0), (bottom, bottom + 10.0)] {
                    let _ = writeln!(svg, "<line x1=\"{x:.1}\" y1=\"{tooth:.1}\" x2=\"{x:.1}\" y2=\"{out:.1}\" stroke=\"#1f4e79\" stroke-width=\"4\"/>");
                    let _ = writeln!(
                        svg,
                        "<line x1=\"{:.1}\" y1=\"{tooth:.1}\" x2=\"{:.1}\" y2=\"{tooth:.1}\" stroke=\"#1f4e79\" stroke-width=\"2\"/>",
                        x - 7.0,
                        x + 7.0
                    );
                }
            }
            Member::Gear(_) => {
                let _ = writeln!(svg, "<line x1=\"{x:.1}\" y1=\"{top:.1}\" x2=\"{x:.1}\" y2=\"{bottom:.1}\" stroke=\"#1f4e79\" stroke-width=\"4\"/>");
            }
            Member::Carrier(s) => {
                // The arm from the axis out to the first planet's pin, and the pin.
                let planet = model.sets[s].planets[0].0;
                let (px, py) = (x_of(planet), y_of(height[axis_of[planet]]));
                let _ = writeln!(
                    svg,
                    "<polyline points=\"{x:.1},{axis_y:.1} {x:.1},{py:.1} {px:.1},{py:.1}\" fill=\"none\" stroke=\"#7b3f00\" stroke-width=\"3\"/>"
                );
            }
        }
        // Labels clear of a set's column: the sun's left of it, a planet's right of its top, a
        // ring's above its stub; a carrier's under its axis, any other gear's above its top.
        let (lx, ly, anchor) = match model.member(MemberId(m)) {
            Member::Carrier(_) => (x, axis_y + 30.0, "middle"),
            Member::Gear(g) if model.sets.values().any(|s| s.sun == g) => (x - 7.0, y_of(h + 0.5 * r) + 4.0, "end"),
            Member::Gear(g) if model.gears[g].planet_of.is_some() => (x + 7.0, top + 4.0, "start"),
            Member::Gear(g) if model.gears[g].form == GearForm::Internal => (x, top - 14.0, "middle"),
            Member::Gear(_) => (x, top - 6.0, "middle"),
        };
        let _ = writeln!(svg, "<text x=\"{lx:.1}\" y=\"{ly:.1}\" text-anchor=\"{anchor}\" fill=\"#1f4e79\">{}</text>", escape(model.member_name(MemberId(m))));
    }
}
