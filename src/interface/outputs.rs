//! The outputs: one row per quantity, with its unit and its evaluation on the running
//! simulation; one variable per row and entity (port, mesh, bearing, member, ...).

use super::{Binding, Causality, Row, Variable};
use crate::model::{BeamId, BearingId, BrakeId, ClutchId, Member, MemberId, Model, PortId, Waveform};
use crate::physics::assembly::{Axis, Dof};
use crate::simulation::Simulation;
use crate::train::Drive;
use crate::units::Unit;

/// How an output is evaluated on entity `index` of the running simulation: its value now
/// (SI), and its rate (SI per second) where a master may ask for it (the ports' coupling
/// variables, which masters extrapolate: fmi2GetRealOutputDerivatives).
pub struct Evaluation {
    pub now: fn(&Simulation, usize) -> f64,
    pub rate: Option<fn(&Simulation, usize) -> f64>,
}

pub type OutputRow = Row<Evaluation>;

const UM: Option<&str> = Some("um");
const KN: Option<&str> = Some("kN");

macro_rules! row {
    ($key:literal, $describe:expr, $unit:expr, $display:expr, $value:expr) => {
        OutputRow { key: $key, describe: $describe, unit: $unit, display_unit: $display, integer: false, value: Evaluation { now: $value, rate: None } }
    };
    ($key:literal, $describe:expr, $unit:expr, $display:expr, $value:expr, rate: $rate:expr) => {
        OutputRow { key: $key, describe: $describe, unit: $unit, display_unit: $display, integer: false, value: Evaluation { now: $value, rate: Some($rate) } }
    };
}

static PORT_TORQUE: OutputRow = row!(
    "torque",
    |m, p| format!("torque the port shaft applies to the train at {}, positive in the forward sense of its member, the way it turns when the reference speed is positive", m.ports[PortId(p)].name),
    Unit::NewtonMetre,
    None,
    |s, p| s.port_torque(p),
    rate: |s, p| s.port_rates(p)[2]
);
static PORT_REACTION_TORQUE: OutputRow = row!(
    "reaction_torque",
    |m, p| {
        let name = &m.ports[PortId(p)].name;
        format!("torque the train applies through port {name} to what drives it, -{name}.torque: the torque input of a torque-driven port of another FMU connected to this one (the OSP port group of {name})")
    },
    Unit::NewtonMetre,
    None,
    |s, p| -s.port_torque(p),
    rate: |s, p| -s.port_rates(p)[2]
);
static PORT_SHAFT_TORQUE: OutputRow = row!(
    "shaft_torque",
    |m, p| {
        let name = &m.ports[PortId(p)].name;
        format!("torque the shaft of torque-driven port {name} applies to the train, in the sense of {name}.torque: the input torque less what the port node's inertia takes (a motor's shaft torque)")
    },
    Unit::NewtonMetre,
    None,
    |s, p| s.port_shaft_torque(p).expect("a torque-driven port")
);
static PORT_SPEED: OutputRow = row!(
    "speed",
    |m, p| format!("speed of port node {}", m.ports[PortId(p)].name),
    Unit::RadianPerSecond,
    Some("rpm"),
    |s, p| s.port_speed(p),
    rate: |s, p| s.port_rates(p)[1]
);
static PORT_ANGLE: OutputRow = row!(
    "angle",
    |m, p| format!("angle of port node {}", m.ports[PortId(p)].name),
    Unit::Radian,
    Some("deg"),
    |s, p| s.port_angle(p),
    rate: |s, p| s.port_speed(p)
);

static PORT_POWER: OutputRow = row!(
    "power",
    |m, p| format!("mean power the port {} put into the train over the last communication step (negative: taken out)", m.ports[PortId(p)].name),
    Unit::Watt,
    Some("kW"),
    |s, p| s.port_power(p)
);

static MESH: [OutputRow; 11] = [
    row!("dte", |_, _| "dynamic transmission error along the tooth normal, v^T q".into(), Unit::Metre, UM, |s, m| s.mesh(m).dte),
    row!("force", |_, _| "dynamic normal tooth force k (dte - ste) + c d(dte - ste)/dt".into(), Unit::Newton, KN, |s, m| s.mesh(m).force),
    row!("stiffness", |_, _| "mesh stiffness k(phi) now".into(), Unit::NewtonPerMetre, None, |s, m| s.mesh(m).stiffness),
    row!("ste", |_, _| "static transmission error e(phi) now".into(), Unit::Metre, UM, |s, m| s.mesh(m).ste),
    row!("dte_rms", |_, _| "RMS of dte over the last communication step".into(), Unit::Metre, UM, |s, m| s.mesh_statistics(m).dte_rms()),
    row!("dte_pp", |_, _| "peak-to-peak of dte over the last communication step".into(), Unit::Metre, UM, |s, m| s.mesh_statistics(m).dte_peak_to_peak()),
    OutputRow {
        key: "contact",
        describe: |_, _| {
            "flanks in contact: 1 the driving flanks, 0 none (the teeth apart inside the backlash, or pressed by less than 10 nm), -1 the back flanks".into()
        },
        unit: Unit::One,
        display_unit: None,
        integer: true,
        value: Evaluation { now: |s, m| s.mesh(m).loaded_flanks(), rate: None },
    },
    row!("force_max", |_, _| "largest tooth force over the last communication step".into(), Unit::Newton, KN, |s, m| s.mesh_statistics(m).force_max()),
    row!(
        "power_loss",
        |_, _| "mean power lost in the mesh over the last communication step: the teeth's sliding friction and the mesh damping".into(),
        Unit::Watt,
        Some("kW"),
        |s, m| s.mesh_power_loss(m)
    ),
    row!(
        "friction_force",
        |_, _| {
            "sliding friction force of the teeth now, across the line of action in the transverse plane: the force the first gear exerts on the second along e_z x l, l the line of action (it changes sign where a pair passes the pitch point; 0 without friction)".into()
        },
        Unit::Newton,
        KN,
        |s, m| s.mesh_friction_force(m)
    ),
    row!(
        "friction_coefficient_used",
        |_, _| "friction coefficient of the teeth in this communication step (ISO/TR 14179-2's follows the last step's load and the speed)".into(),
        Unit::One,
        None,
        |s, m| s.mesh_friction_coefficient(m)
    ),
];

/// The whole train's losses.
static TRAIN: [OutputRow; 3] = [
    row!(
        "power_loss",
        |_, _| "mean power the whole train lost over the last communication step: teeth friction, bearing losses and every damper".into(),
        Unit::Watt,
        Some("kW"),
        |s, _| s.train_power_loss()
    ),
    row!(
        "efficiency",
        |_, _| {
            "1 - loss / (power the ports put in), means over the last communication step, whichever way the power flows: never above 1; the ports' power out over in over whole mesh cycles of steady running; 0 while no power flows in or the stored energy pays the losses".into()
        },
        Unit::One,
        None,
        |s, _| s.train_efficiency()
    ),
    row!("heat", |_, _| "heat the train's losses made since the start".into(), Unit::Joule, Some("kJ"), |s, _| s.train_heat()),
];

/// The contact indicators of a mesh with the flanks waveform.
static FLANK_MESH: [OutputRow; 2] = [
    row!(
        "face_load_factor",
        |_, _| {
            "face load factor K_Hbeta now, from the loaded contact of the flanks: the largest load of a slice of the face width over its share of the mesh force by stiffness (ISO 6336-1's largest over mean load per unit face width where the stiffness is uniform across the face)".into()
        },
        Unit::One,
        None,
        |s, m| s.flank_indicators(m).map_or(f64::NAN, |i| i.0)
    ),
    row!(
        "pairs_in_contact",
        |_, _| "loaded contact ratio now: the loaded contact-line width over the face width (the tooth pairs in contact of a spur pair)".into(),
        Unit::One,
        None,
        |s, m| s.flank_indicators(m).map_or(f64::NAN, |i| i.1)
    ),
];

static BEARING: [OutputRow; 4] = [
    row!("fx", |m, b| format!("force bearing {} transmits to the housing along x", m.bearings[BearingId(b)].name), Unit::Newton, KN, |s, b| s
        .bearing_force(b, Axis::X)),
    row!("fy", |m, b| format!("force bearing {} transmits to the housing along y", m.bearings[BearingId(b)].name), Unit::Newton, KN, |s, b| s
        .bearing_force(b, Axis::Y)),
    row!("fz", |m, b| format!("force bearing {} transmits to the housing along z", m.bearings[BearingId(b)].name), Unit::Newton, KN, |s, b| s
        .bearing_force(b, Axis::Z)),
    row!(
        "power_loss",
        |m, b| format!(
            "mean power lost in bearing {} over the last communication step: its drag and load-dependent friction (its damping counts in train.power_loss)",
            m.bearings[BearingId(b)].name
        ),
        Unit::Watt,
        Some("kW"),
        |s, b| s.bearing_power_loss(b)
    ),
];

static BEARING_MOMENT: [OutputRow; 2] = [
    row!(
        "mx",
        |m, b| format!("moment bearing {} transmits to the housing about x (its k_tilt)", m.bearings[BearingId(b)].name),
        Unit::NewtonMetre,
        None,
        |s, b| s.bearing_moment(b, Axis::X)
    ),
    row!(
        "my",
        |m, b| format!("moment bearing {} transmits to the housing about y (its k_tilt)", m.bearings[BearingId(b)].name),
        Unit::NewtonMetre,
        None,
        |s, b| s.bearing_moment(b, Axis::Y)
    ),
];

/// "gear g" or "carrier c", and whether the member's body translates in a carrier frame.
fn member_words(model: &Model, m: usize) -> (String, &'static str) {
    let member = MemberId(m);
    let name = model.member_name(member);
    let (kind, planet) = match model.member(member) {
        Member::Gear(g) => ("gear", model.gears[g].planet_of.is_some()),
        Member::Carrier(_) => ("carrier", false),
    };
    let in_set = model.sets.values().any(|s| model.gears[s.sun].name == name || model.gears[s.ring].name == name || s.carrier == name);
    (format!("{kind} {name}"), if in_set || planet { " in the carrier frame" } else { "" })
}

/// For a planet: that its speed is absolute, and how to have it against the carrier.
fn planet_speed_words(model: &Model, m: usize) -> String {
    match model.member(MemberId(m)) {
        Member::Gear(g) => model.gears[g].planet_of.map_or(String::new(), |p| {
            format!(
                ", absolute: against the housing, in the planet's own forward sense (its spin against {} is the difference of the two absolute speeds taken in one direction)",
                model.sets[p.set].carrier
            )
        }),
        Member::Carrier(_) => String::new(),
    }
}

/// What a member's translations are of: its body, the body's centre of mass where it tilts.
fn body_point(model: &Model, m: usize) -> &'static str {
    if model.bodies[model.body_of(MemberId(m))].tilts {
        "the centre of mass of the body"
    } else {
        "the body"
    }
}

static MEMBER: [OutputRow; 4] = [
    row!(
        "x",
        |m, i| {
            let (who, frame) = member_words(m, i);
            format!("translation of {} of {who} along x{frame}", body_point(m, i))
        },
        Unit::Metre,
        UM,
        |s, i| s.gear_translation(i, Axis::X)
    ),
    row!(
        "y",
        |m, i| {
            let (who, frame) = member_words(m, i);
            format!("translation of {} of {who} along y{frame}", body_point(m, i))
        },
        Unit::Metre,
        UM,
        |s, i| s.gear_translation(i, Axis::Y)
    ),
    row!(
        "z",
        |m, i| {
            let (who, frame) = member_words(m, i);
            format!("translation of {} of {who} along z{frame}", body_point(m, i))
        },
        Unit::Metre,
        UM,
        |s, i| s.gear_translation(i, Axis::Z)
    ),
    row!("speed", |m, i| format!("speed of {}{}", member_words(m, i).0, planet_speed_words(m, i)), Unit::RadianPerSecond, Some("rpm"), |s, i| s.gear_speed(i)),
];

static GEAR_TILT: [OutputRow; 2] = [
    row!(
        "rx",
        |m, i| {
            let (who, frame) = member_words(m, i);
            format!("tilt of the body of {who} about x{frame} (right-handed)")
        },
        Unit::Radian,
        Some("deg"),
        |s, i| s.gear_tilt(i, Axis::X)
    ),
    row!(
        "ry",
        |m, i| {
            let (who, frame) = member_words(m, i);
            format!("tilt of the body of {who} about y{frame} (right-handed)")
        },
        Unit::Radian,
        Some("deg"),
        |s, i| s.gear_tilt(i, Axis::Y)
    ),
];

static CLUTCH: OutputRow = row!(
    "torque",
    |m, c| {
        let clutch = &m.clutches[ClutchId(c)];
        let [a, b] = clutch.members.map(|x| m.member_name(x));
        format!("torque clutch {} transmits from {a} to {b} (0 while open)", clutch.name)
    },
    Unit::NewtonMetre,
    None,
    |s, c| s.clutch_torque(c)
);

static BRAKE: OutputRow = row!(
    "torque",
    |m, b| {
        let brake = &m.brakes[BrakeId(b)];
        format!("torque brake {} takes from {} to the housing (0 while open)", brake.name, m.member_name(brake.member))
    },
    Unit::NewtonMetre,
    None,
    |s, b| s.brake_torque(b)
);

static BEAM: [OutputRow; 2] = [
    row!("angle", |_, _| "tilt of the balance beam".into(), Unit::Radian, Some("deg"), |s, b| s.coordinate(Dof::BeamTilt(BeamId(b)))),
    row!("z", |_, _| "axial translation of the balance beam".into(), Unit::Metre, UM, |s, b| s.coordinate(Dof::BeamTranslation(BeamId(b)))),
];

static STAGE: [OutputRow; 2] = [
    row!(
        "load_sharing",
        |_, _| "load sharing coefficient Omega: the largest N max(P_k) / sum max(P_k) over the tooth periods so far ([Double-input split n.d.] eq. 10-12)"
            .into(),
        Unit::One,
        None,
        |s, i| s.stage(i).coefficient()
    ),
    row!(
        "load_sharing_period",
        |_, _| "N max(P_k) / sum max(P_k) over the last complete tooth period ([Double-input split n.d.] eq. 10)".into(),
        Unit::One,
        None,
        |s, i| s.stage(i).last_period()
    ),
];

fn variable(model: &Model, owner: &str, row: &'static OutputRow, index: usize) -> Variable {
    row.variable(model, format!("{owner}.{}", row.key), index, Binding::Output(row, index), Causality::Output)
}

/// A port's outputs after its input: the torque of a speed-driven port or the speed of a
/// torque-driven one, and its angle.
pub fn port_outputs(model: &Model, p: PortId) -> Vec<Variable> {
    let port = &model.ports[p];
    let reaction = match port.drive {
        Drive::Speed => &PORT_TORQUE,
        Drive::Torque => &PORT_SPEED,
    };
    let mut reaction = variable(model, &port.name, reaction, p.0);
    // T = k (angle offset - u) + c (w_in - ratio Omega - u'): the input speed acts at once.
    reaction.direct_input = (port.drive == Drive::Speed).then_some(p);
    vec![reaction, variable(model, &port.name, &PORT_ANGLE, p.0), variable(model, &port.name, &PORT_POWER, p.0)]
}

/// The reaction torque of each speed-driven port, which a master connects to the torque input
/// of another FMU's torque-driven port without a change of sign.
pub fn port_reactions(model: &Model) -> Vec<Variable> {
    let speed_driven = model.ports.ids().filter(|&p| model.ports[p].drive == Drive::Speed);
    speed_driven.map(|p| Variable { direct_input: Some(p), ..variable(model, &model.ports[p].name, &PORT_REACTION_TORQUE, p.0) }).collect()
}

/// The shaft torque of each torque-driven port (after every other variable, so that the
/// interfaces before it keep their value references).
pub fn port_shaft_torques(model: &Model) -> Vec<Variable> {
    let torque_driven = model.ports.ids().filter(|&p| model.ports[p].drive == Drive::Torque);
    torque_driven.map(|p| variable(model, &model.ports[p].name, &PORT_SHAFT_TORQUE, p.0)).collect()
}

/// The outputs of meshes, bearings, members, clutches, brakes, beams and stages, then those of
/// the flanks meshes, the tilts of the gears whose bodies tilt, the moments of the bearings
/// with k_tilt, and the train's losses.
pub fn outputs(model: &Model) -> Vec<Variable> {
    let mut out = Vec::new();
    let mut add = |names: Vec<String>, rows: &'static [OutputRow]| {
        for (i, name) in names.iter().enumerate() {
            out.extend(rows.iter().map(|row| variable(model, name, row, i)));
        }
    };
    add(model.meshes.values().map(|m| m.name.clone()).collect(), &MESH);
    add(model.bearings.values().map(|b| b.name.clone()).collect(), &BEARING);
    add(model.members().map(|m| model.member_name(m).to_string()).collect(), &MEMBER);
    add(model.clutches.values().map(|c| c.name.clone()).collect(), std::slice::from_ref(&CLUTCH));
    add(model.brakes.values().map(|b| b.name.clone()).collect(), std::slice::from_ref(&BRAKE));
    add(model.beams.values().map(|b| b.name.clone()).collect(), &BEAM);
    add(model.stages.values().map(|s| s.name.clone()).collect(), &STAGE);
    for (id, m) in model.meshes.iter().filter(|(_, m)| matches!(m.waveform, Waveform::Flanks { .. })) {
        out.extend(FLANK_MESH.iter().map(|row| variable(model, &m.name, row, id.0)));
    }
    for (g, gear) in model.gears.iter().filter(|(_, g)| model.bodies[g.body].tilts) {
        out.extend(GEAR_TILT.iter().map(|row| variable(model, &gear.name, row, g.0)));
    }
    for (b, bearing) in model.bearings.iter().filter(|(_, b)| b.k_tilt.is_some()) {
        out.extend(BEARING_MOMENT.iter().map(|row| variable(model, &bearing.name, row, b.0)));
    }
    out.extend(TRAIN.iter().map(|row| variable(model, "train", row, 0)));
    out
}
