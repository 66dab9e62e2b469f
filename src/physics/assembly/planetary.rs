//! Planetary sets in the assembly: the carrier radius and the planets' places, and the bodies
//! that translate in the frame of a turning carrier with the inertial forces of that frame.

use super::coordinates::MemberDofs;
use crate::error::{Error, Result};
use crate::model::{BodyId, Member, Model, PlanetOf, SetId};
use crate::physics::geometry::MeshGeometry;
use crate::physics::kinematics::Kinematics;
use crate::units::readable;
use nalgebra::DVector;
use std::f64::consts::PI;

/// A body that translates in the frame of a turning carrier: in that frame (angle w_c Theta,
/// rate Omega = w_c Theta') m (x'' + 2 Omega J x' + Omega' J (p + x) - Omega^2 (p + x)) = F,
/// J the quarter turn and p the body's place in the frame (a planet's pin, the centre).
#[derive(Debug, Clone, PartialEq)]
pub struct FrameBody {
    pub x: usize,
    pub y: usize,
    pub mass: f64,
    pub place: [f64; 2],
}

/// The bodies of one planetary set whose carrier turns, and the carrier's rate per unit
/// reference speed w_c (counter-clockwise positive).
#[derive(Debug, Clone, PartialEq)]
pub struct RotatingFrame {
    pub rate_per_theta: f64,
    pub bodies: Vec<FrameBody>,
    /// The carrier's rotation and sum m_p R_c^2 over its planets: the pins carry the planets'
    /// centrifugal loads P = m_p Omega^2 R_c and turn them with the carrier, a torsional
    /// stiffness Omega^2 sum m_p R_c^2 (the second-order term 1/2 k_pin theta_c^2 R_c x_r of the
    /// pin springs at x_r = P / k_pin). It cancels the tangential pull the centrifugal field
    /// exerts on planets the carrier has turned, which no rigid rotation may feel.
    pub carrier_rotation: usize,
    pub planet_inertia_about_axis: f64,
}

impl RotatingFrame {
    /// Adds the frame's inertial forces (Coriolis, centrifugal, Euler) and the turning pin
    /// loads at reference speed and acceleration omega, alpha to `force`; the Euler term on p
    /// is M r Theta'' (`Assembly::rigid`).
    pub fn add_inertial_forces(&self, omega: f64, alpha: f64, u: &[f64], du: &[f64], force: &mut [f64]) {
        let (rate, rate_change) = (self.rate_per_theta * omega, self.rate_per_theta * alpha);
        for b in &self.bodies {
            let (x, y) = (u[b.x], u[b.y]);
            force[b.x] += b.mass * (2.0 * rate * du[b.y] + rate_change * y + rate * rate * (b.place[0] + x));
            force[b.y] += b.mass * (-2.0 * rate * du[b.x] - rate_change * x + rate * rate * (b.place[1] + y));
        }
        force[self.carrier_rotation] -= rate * rate * self.planet_inertia_about_axis * u[self.carrier_rotation];
    }

    /// The stiffness these forces add at reference speed omega, as diagonal entries (the
    /// constant centrifugal load m Omega^2 p aside).
    pub fn stiffness(&self, omega: f64) -> Vec<(usize, f64)> {
        let rate_squared = (self.rate_per_theta * omega).powi(2);
        let mut entries: Vec<(usize, f64)> = self.bodies.iter().flat_map(|b| [(b.x, -b.mass * rate_squared), (b.y, -b.mass * rate_squared)]).collect();
        entries.push((self.carrier_rotation, rate_squared * self.planet_inertia_about_axis));
        entries
    }
}

/// The radii and planet places of the planetary sets.
pub struct PlanetaryLayout {
    /// Carrier radius R_c per set: the working centre distance of its sun-planet meshes.
    pub radius: Vec<f64>,
    planets: Vec<usize>,
}

impl PlanetaryLayout {
    /// Checks that each planet meshes with sun and ring at one centre distance.
    pub fn new(model: &Model) -> Result<PlanetaryLayout> {
        let mut radius = Vec::new();
        for set in model.sets.values() {
            let entry = format!("planetary set '{}'", set.name);
            let (sun, ring) = (&model.gears[set.sun], &model.gears[set.ring]);
            let mut r_c = None;
            for planet in set.planets.iter().map(|&g| &model.gears[g]) {
                let a_sun = MeshGeometry::cylindrical(sun, planet, None).map_err(|e| Error::invalid(&entry, e))?.center_distance;
                let a_ring = MeshGeometry::cylindrical(planet, ring, None).map_err(|e| Error::invalid(&entry, e))?.center_distance;
                if (a_sun - a_ring).abs() > 1e-9 * a_sun || r_c.is_some_and(|r: f64| (r - a_sun).abs() > 1e-9 * a_sun) {
                    return Err(Error::invalid(
                        &entry,
                        format!(
                            "planet '{}' meets the sun at a centre distance of {a_sun:.6e} m and the ring at {a_ring:.6e} m: they must be one carrier radius (z_ring = z_sun + 2 z_planet without profile shifts)",
                            planet.name
                        ),
                    ));
                }
                r_c = Some(a_sun);
            }
            radius.push(r_c.expect("a set has planets"));
        }
        Ok(PlanetaryLayout { radius, planets: model.sets.values().map(|s| s.planets.len()).collect() })
    }

    /// The radial and tangential unit vectors of a planet's place in its carrier frame.
    pub fn directions(&self, p: PlanetOf) -> ([f64; 2], [f64; 2]) {
        let psi = 2.0 * PI * p.planet as f64 / self.planets[p.set.0] as f64;
        ([psi.cos(), psi.sin()], [-psi.sin(), psi.cos()])
    }
}

/// Per body, the set in whose carrier frame it translates, and its place in that frame.
type FramePlaces = (Vec<Option<SetId>>, Vec<[f64; 2]>);

/// The set in whose carrier frame each body translates, and its place in that frame; refuses a
/// body in two frames, and a body in a frame that also meshes in the housing frame.
fn frame_of_bodies(model: &Model, member_dofs: &[MemberDofs], layout: &PlanetaryLayout) -> Result<FramePlaces> {
    let mut frame_of_body: Vec<Option<SetId>> = vec![None; model.bodies.len()];
    let mut place: Vec<[f64; 2]> = vec![[0.0; 2]; model.bodies.len()];
    for (s, set) in model.sets.iter() {
        let central = [set.sun.into(), set.ring.into(), model.carrier_member(s)];
        for m in central.into_iter().chain(set.planets.iter().map(|&g| g.into())) {
            let body = model.body_of(m);
            let owner = model.bodies[body].members[0];
            if member_dofs[owner.0].translation[0].is_none() && member_dofs[owner.0].translation[1].is_none() {
                continue;
            }
            if let Some(other) = frame_of_body[body.0].filter(|&o| o != s) {
                return Err(Error::invalid(
                    format!("body '{}'", model.bodies[body].name),
                    format!(
                        "translates in the carrier frames of the sets '{}' and '{}': hold it radially (no kx, ky) in one of them",
                        model.sets[other].name, set.name
                    ),
                ));
            }
            frame_of_body[body.0] = Some(s);
            if let Member::Gear(g) = model.member(m) {
                if let Some(p) = model.gears[g].planet_of {
                    let (e_r, _) = layout.directions(p);
                    place[body.0] = [layout.radius[s.0] * e_r[0], layout.radius[s.0] * e_r[1]];
                }
            }
        }
    }
    for m in model.meshes.values().filter(|m| m.planet_of.is_none()) {
        for &gear in &m.gears {
            if let Some(s) = frame_of_body[model.gears[gear].body.0] {
                return Err(Error::invalid(
                    format!("mesh '{}'", m.name),
                    format!(
                        "gear '{}' translates radially in the carrier frame of set '{}' and cannot also mesh in the housing frame: hold its body radially (no kx, ky)",
                        model.gears[gear].name, model.sets[s].name
                    ),
                ));
            }
        }
    }
    Ok((frame_of_body, place))
}

/// The bodies that translate in the frame of a turning carrier. Their bearings must be
/// isotropic (the frame turns against the housing) and they may not also mesh in the housing
/// frame or in another set.
pub fn rotating_frames(
    model: &Model,
    kinematics: &Kinematics,
    member_dofs: &[MemberDofs],
    mass: &DVector<f64>,
    layout: &PlanetaryLayout,
) -> Result<Vec<RotatingFrame>> {
    let (frame_of_body, place) = frame_of_bodies(model, member_dofs, layout)?;
    let mut frames = Vec::new();
    for (s, set) in model.sets.iter() {
        let rate_per_theta = kinematics.rate(model.carrier_member(s));
        let mut bodies = Vec::new();
        for body in model.bodies.ids().filter(|b| frame_of_body[b.0] == Some(s)) {
            let owner = model.bodies[body].members[0];
            let [x, y, _] = member_dofs[owner.0].translation;
            let (Some(x), Some(y)) = (x, y) else {
                return Err(Error::invalid(
                    format!("body '{}'", model.bodies[body].name),
                    format!("translates in one radial direction only in the carrier frame of set '{}': give its bearings both kx and ky", set.name),
                ));
            };
            if rate_per_theta != 0.0 {
                check_isotropic(model, body, &set.name)?;
            }
            bodies.push(FrameBody { x, y, mass: mass[x], place: place[body.0] });
        }
        let planet_inertia_about_axis: f64 =
            set.planets.iter().map(|&g| mass[member_dofs[g.0].translation[0].expect("a planet translates")] * layout.radius[s.0].powi(2)).sum();
        if rate_per_theta != 0.0 && !bodies.is_empty() {
            frames.push(RotatingFrame { rate_per_theta, bodies, carrier_rotation: member_dofs[model.carrier_member(s).0].rotation, planet_inertia_about_axis });
        }
    }
    Ok(frames)
}

/// The bearings of a body in a turning carrier frame must be isotropic: the frame turns
/// against the housing.
fn check_isotropic(model: &Model, body: BodyId, set: &str) -> Result<()> {
    for b in model.bearings.values().filter(|b| model.body_of(b.member) == body) {
        let [kx, ky, _] = b.stiffness;
        if kx != ky {
            return Err(Error::invalid(
                format!("bearing '{}'", b.name),
                format!(
                    "holds a body in the turning carrier frame of set '{set}': it must be isotropic, kx = ky (here {} and {} N/m)",
                    kx.map_or("none".into(), readable),
                    ky.map_or("none".into(), readable)
                ),
            ));
        }
    }
    Ok(())
}
