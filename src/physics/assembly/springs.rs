//! The constant springs and dampers of K0 and C0: bearings ([Rashidi & Krantz 1992] eq. 7), planet pins,
//! balance beams ([Rashidi & Krantz 1992] eq. 9), shafts and closed clutches and brakes ([Rashidi & Krantz 1992] eq. 8,
//! [Su et al. 2019] eq. 12), port shafts. Damping is proportional per element, c = 2 zeta sqrt(k m)
//! ([Rashidi & Krantz 1992]; its text garbles the formula).

use super::coordinates::Axis;
use super::{add_rank_one, add_spring, element_damping, Builder};
use crate::error::Result;
use crate::model::{BodyId, MemberId, PortId};
use crate::physics::friction::BearingFriction;
use crate::physics::plausibility::check_bearing_friction;
use crate::train::Drive;

/// A spring and damper on a combination of coordinates: its extension e = sum_j w_j q_j.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSpring {
    /// (coordinate, w_j).
    pub extension: Vec<(usize, f64)>,
    pub k: f64,
    pub c: f64,
}

impl LinearSpring {
    /// k e + c e'.
    pub fn force(&self, u: &[f64], du: &[f64]) -> f64 {
        self.extension.iter().map(|&(i, w)| w * (self.k * u[i] + self.c * du[i])).sum()
    }

    /// The extension for the coordinates x.
    pub fn extension_of(&self, x: &[f64]) -> f64 {
        self.extension.iter().map(|&(i, w)| w * x[i]).sum()
    }
}

/// A bearing with the coordinates and constants of each direction.
#[derive(Debug, Clone, PartialEq)]
pub struct BearingElement {
    /// The body the bearing holds, and its translation coordinates.
    pub body: BodyId,
    pub translation: [Option<usize>; 3],
    /// Per direction x, y, z, the spring where the bearing has stiffness there: on the body's
    /// translation at the bearing, x + theta_y d and y - theta_x d at axial offset d from the
    /// body's centre of mass where the body tilts.
    pub springs: [Option<LinearSpring>; 3],
    /// Per transverse axis x, y, its moment spring k_tilt on the body's tilt, where it has one.
    pub moments: [Option<LinearSpring>; 2],
    /// Per direction: whether this bearing carries the load of a rigid direction of its body.
    pub carries_rigid: [bool; 3],
    /// The turning rate per unit reference speed of the frame its body translates in (a turning
    /// carrier's, or 0: the housing).
    pub frame_rate: f64,
    /// Its losses against the body's spin, where it has any.
    pub friction: Option<BearingFriction>,
    /// The load of its rigid directions: (mesh, axis, coefficient of the normal force,
    /// coefficient of the friction force across the line of action) of the meshes on its body,
    /// for the load-dependent loss.
    pub rigid_loads: Vec<(usize, usize, f64, f64)>,
}

/// A planet's pin on its carrier: the springs whose reactions load the carrier.
#[derive(Debug, Clone, PartialEq)]
pub struct PinElement {
    pub carrier_body: BodyId,
    /// The carrier's turning rate per unit reference speed (its frame's angle: rate Theta).
    pub frame_rate: f64,
    pub springs: Vec<PinSpring>,
}

/// One spring of a pin: the carrier takes (k v.u + c v.u') along its direction.
#[derive(Debug, Clone, PartialEq)]
pub struct PinSpring {
    /// In the carrier frame.
    pub direction: [f64; 3],
    /// v (coordinate, coefficient) of its extension.
    pub extension: Vec<(usize, f64)>,
    pub k: f64,
    pub c: f64,
}

/// A torsional spring and damper between two rotations, or from one to the housing.
#[derive(Debug, Clone, PartialEq)]
pub struct TorsionalSpring {
    pub a: usize,
    pub b: Option<usize>,
    pub k: f64,
    pub c: f64,
}

impl TorsionalSpring {
    /// The torque it transmits from a (to b or the housing), N m: k (u_a - u_b) + c (u_a' - u_b').
    pub fn torque(&self, u: &[f64], du: &[f64]) -> f64 {
        let (twist, rate) = match self.b {
            Some(b) => (u[self.a] - u[b], du[self.a] - du[b]),
            None => (u[self.a], du[self.a]),
        };
        self.k * twist + self.c * rate
    }
}

/// A port whose speed the master prescribes: a shaft spring from a moving node to its member.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedPort {
    pub port: PortId,
    pub gear_rotation: usize,
    /// d(node angle)/d Theta of rigid rotation (the ratio of its member).
    pub ratio: f64,
    pub k: f64,
    pub c: f64,
}

/// A port whose torque the master prescribes, acting on a port node with inertia through the
/// port shaft k from the node to its member's rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct TorquePort {
    pub port: PortId,
    pub node: usize,
    pub gear_rotation: usize,
    pub ratio: f64,
    /// The port shaft's stiffness and damper, N m/rad and N m s/rad.
    pub k: f64,
    pub c: f64,
}

impl Builder<'_> {
    /// Bearings: springs from a body to the housing along x, y, z; on the body of a planetary
    /// set's member, along the axes of the carrier frame. A rigid direction's load is reported
    /// by the body's first bearing.
    pub(super) fn bearings(&mut self) -> Result<()> {
        let mut rigid_claimed = vec![[false; 3]; self.model.bodies.len()];
        for b in self.model.bearings.values() {
            let body = self.model.body_of(b.member);
            let owner = self.model.bodies[body].members[0];
            let dofs = self.coordinates.member_dofs[owner.0].clone();
            let lever = b.axial_position.map_or(0.0, |z| z - self.body_reference[body.0]);
            let mut springs = [None, None, None];
            let mut carries_rigid = [false; 3];
            for axis in 0..3 {
                match (dofs.translation[axis], b.stiffness[axis]) {
                    (Some(i), Some(k)) => {
                        let c = element_damping(b.damping_ratio, k, self.mass[i]);
                        let mut extension = vec![(i, 1.0)];
                        // x + theta_y d, y - theta_x d.
                        if let (Some([tilt_x, tilt_y]), true) = (dofs.tilt, axis < 2 && lever != 0.0) {
                            extension.push(if axis == 0 { (tilt_y, lever) } else { (tilt_x, -lever) });
                        }
                        add_rank_one(&mut self.k0, &extension, k);
                        add_rank_one(&mut self.c0, &extension, c);
                        springs[axis] = Some(LinearSpring { extension, k, c });
                    }
                    (None, _) if !rigid_claimed[body.0][axis] => {
                        rigid_claimed[body.0][axis] = true;
                        carries_rigid[axis] = true;
                    }
                    _ => {}
                }
            }
            let mut moments = [None, None];
            if let (Some(tilt), Some(k)) = (dofs.tilt, b.k_tilt) {
                for (moment, i) in moments.iter_mut().zip(tilt) {
                    let c = element_damping(b.damping_ratio, k, self.mass[i]);
                    add_spring(&mut self.k0, i, None, k);
                    add_spring(&mut self.c0, i, None, c);
                    *moment = Some(LinearSpring { extension: vec![(i, 1.0)], k, c });
                }
            }
            // The frame's rate and the rigid loads follow with the frames and the meshes
            // (`Builder::finish`).
            let friction = check_bearing_friction(b)?.map(|(drag_torque, coefficient, mean_diameter)| BearingFriction {
                drag_torque,
                coefficient,
                mean_diameter,
                rotation: dofs.rotation,
            });
            self.bearings.push(BearingElement {
                body,
                translation: dofs.translation,
                springs,
                moments,
                carries_rigid,
                frame_rate: 0.0,
                friction,
                rigid_loads: Vec::new(),
            });
        }
        Ok(())
    }

    /// Planet pins: radial and tangential springs from each planet to its pin on the carrier,
    /// which a carrier rotation theta_c moves by R_c theta_c along e_t; an axial one.
    pub(super) fn planet_pins(&mut self) {
        for (g, gear) in self.model.gears.iter() {
            let Some(p) = gear.planet_of else { continue };
            let set = &self.model.sets[p.set];
            let carrier_member = self.model.carrier_member(p.set);
            let carrier = self.coordinates.member_dofs[carrier_member.0].clone();
            let planet = self.coordinates.member_dofs[g.0].clone();
            let (e_r, e_t) = self.layout.directions(p);
            let c = element_damping(set.pin_damping_ratio, set.pin_k, self.member_mass[g.0]);
            let mut pin =
                PinElement { carrier_body: self.model.body_of(carrier_member), frame_rate: self.kinematics.rate(carrier_member), springs: Vec::new() };
            for (direction, rotation) in [(e_r, 0.0), (e_t, -self.layout.radius[p.set.0] * self.kinematics.sense[carrier_member.0])] {
                let mut v = Vec::new();
                for axis in 0..2 {
                    v.push((planet.translation[axis].expect("a planet translates"), direction[axis]));
                    if let Some(i) = carrier.translation[axis] {
                        v.push((i, -direction[axis]));
                    }
                }
                if rotation != 0.0 {
                    v.push((carrier.rotation, rotation));
                }
                add_rank_one(&mut self.k0, &v, set.pin_k);
                add_rank_one(&mut self.c0, &v, c);
                pin.springs.push(PinSpring { direction: [direction[0], direction[1], 0.0], extension: v, k: set.pin_k, c });
            }
            // The pin's moment stiffness on the planet's tilt against the carrier's (rigid in tilt).
            if let (Some(k), Some(tilt)) = (set.pin_k_tilt, planet.tilt) {
                for i in tilt {
                    add_spring(&mut self.k0, i, None, k);
                    add_spring(&mut self.c0, i, None, element_damping(set.pin_damping_ratio, k, self.mass[i]));
                }
            }
            if let (Some(kz), Some(i)) = (set.pin_kz, planet.translation[2]) {
                let v: Vec<(usize, f64)> = std::iter::once((i, 1.0)).chain(carrier.translation[2].map(|j| (j, -1.0))).collect();
                let c = element_damping(set.pin_damping_ratio, kz, self.member_mass[g.0]);
                add_rank_one(&mut self.k0, &v, kz);
                add_rank_one(&mut self.c0, &v, c);
                pin.springs.push(PinSpring { direction: [0.0, 0.0, 1.0], extension: v, k: kz, c });
            }
            self.pins.push(pin);
        }
    }

    /// Balance beams ([Rashidi & Krantz 1992] eq. 9): z_a - arm phi - z, z_b + arm phi - z, and z itself.
    pub(super) fn beams(&mut self) {
        for (beam, &(tilt, axial)) in self.model.beams.values().zip(&self.coordinates.beam_dofs) {
            let z_of = |g: usize| self.coordinates.member_dofs[g].translation[Axis::Z as usize].expect("a beam gives its bodies an axial coordinate");
            let springs = [
                (beam.k_a, vec![(z_of(beam.gears[0].0), 1.0), (tilt, -beam.arm), (axial, -1.0)]),
                (beam.k_b, vec![(z_of(beam.gears[1].0), 1.0), (tilt, beam.arm), (axial, -1.0)]),
                (beam.k_pivot, vec![(axial, 1.0)]),
            ];
            for (k, v) in springs {
                add_rank_one(&mut self.k0, &v, k);
                add_rank_one(&mut self.c0, &v, element_damping(beam.damping_ratio, k, beam.mass));
            }
        }
    }

    /// Shafts and closed clutches: torsional springs between two members; closed brakes:
    /// torsional springs to the housing.
    pub(super) fn torsional_springs(&mut self) {
        let rotation = |b: &Builder, m: MemberId| b.coordinates.member_dofs[m.0].rotation;
        let between = |b: &Builder, [m0, m1]: [MemberId; 2], k: f64, zeta: f64| {
            let (ja, jb) = (b.member_inertia[m0.0], b.member_inertia[m1.0]);
            TorsionalSpring { a: rotation(b, m0), b: Some(rotation(b, m1)), k, c: element_damping(zeta, k, ja * jb / (ja + jb)) }
        };
        self.shafts = self.model.shafts.values().map(|s| between(self, s.members, s.k, s.damping_ratio)).collect();
        self.clutches = self.model.clutches.values().map(|c| c.closed.then(|| between(self, c.members, c.k, c.damping_ratio))).collect();
        self.brakes = self
            .model
            .brakes
            .values()
            .map(|b| {
                let spring =
                    TorsionalSpring { a: rotation(self, b.member), b: None, k: b.k, c: element_damping(b.damping_ratio, b.k, self.member_inertia[b.member.0]) };
                b.closed.then_some(spring)
            })
            .collect();
        let springs: Vec<TorsionalSpring> = self.shafts.iter().chain(self.clutches.iter().flatten()).chain(self.brakes.iter().flatten()).cloned().collect();
        for s in springs {
            add_spring(&mut self.k0, s.a, s.b, s.k);
            add_spring(&mut self.c0, s.a, s.b, s.c);
        }
    }

    /// Ports: a shaft spring from the port node to its member.
    pub(super) fn ports(&mut self) {
        for (p, port) in self.model.ports.iter() {
            let m = port.member;
            let ig = self.coordinates.member_dofs[m.0].rotation;
            let ratio = self.kinematics.ratio[m.0];
            match (port.drive, self.coordinates.port_nodes[p.0]) {
                (Drive::Torque, Some(node)) => {
                    let j_port = self.mass[node];
                    let j_eq = j_port * self.member_inertia[m.0] / (j_port + self.member_inertia[m.0]);
                    add_spring(&mut self.k0, ig, Some(node), port.shaft_k);
                    let c = element_damping(port.shaft_damping_ratio, port.shaft_k, j_eq);
                    add_spring(&mut self.c0, ig, Some(node), c);
                    self.torque_ports.push(TorquePort { port: p, node, gear_rotation: ig, ratio, k: port.shaft_k, c });
                }
                _ => {
                    let c = element_damping(port.shaft_damping_ratio, port.shaft_k, self.member_inertia[m.0]);
                    add_spring(&mut self.k0, ig, None, port.shaft_k);
                    add_spring(&mut self.c0, ig, None, c);
                    self.speed_ports.push(SpeedPort { port: p, gear_rotation: ig, ratio, k: port.shaft_k, c });
                }
            }
        }
    }
}
