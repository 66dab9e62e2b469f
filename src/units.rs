//! The units of the model's quantities: SI at the FMU boundary and inside, with the display units
//! people read (rpm, um, mm, deg, kN), and the physical range of each: far beyond any gear train,
//! yet inside what the arithmetic of the model carries without overflow or a step size that never
//! ends.

use std::f64::consts::PI;

/// Degrees per radian.
pub const DEG: f64 = 180.0 / PI;
/// Revolutions per minute per rad/s.
pub const RPM: f64 = 30.0 / PI;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// A ratio, a count or a coefficient.
    One,
    Metre,
    Radian,
    RadianPerSecond,
    Newton,
    NewtonMetre,
    NewtonPerMetre,
    NewtonMetrePerRadian,
    Kilogram,
    KilogramSquareMetre,
    Hertz,
    Watt,
    Joule,
    PascalSecond,
}

/// A unit's SI base-unit exponents (kg, m, s, rad) and its display units (name, factor), with
/// display value = factor * value.
pub struct UnitDefinition {
    pub unit: Unit,
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub display_units: &'static [(&'static str, f64)],
}

/// Every unit with a name, in the order the modelDescription.xml lists them.
pub const UNITS: &[UnitDefinition] = &[
    UnitDefinition { unit: Unit::Metre, name: "m", kg: 0, m: 1, s: 0, rad: 0, display_units: &[("um", 1e6), ("mm", 1e3)] },
    UnitDefinition { unit: Unit::Radian, name: "rad", kg: 0, m: 0, s: 0, rad: 1, display_units: &[("deg", DEG)] },
    UnitDefinition { unit: Unit::RadianPerSecond, name: "rad/s", kg: 0, m: 0, s: -1, rad: 1, display_units: &[("rpm", RPM)] },
    UnitDefinition { unit: Unit::Newton, name: "N", kg: 1, m: 1, s: -2, rad: 0, display_units: &[("kN", 1e-3)] },
    UnitDefinition { unit: Unit::NewtonMetre, name: "N.m", kg: 1, m: 2, s: -2, rad: 0, display_units: &[] },
    UnitDefinition { unit: Unit::NewtonPerMetre, name: "N/m", kg: 1, m: 0, s: -2, rad: 0, display_units: &[] },
    UnitDefinition { unit: Unit::NewtonMetrePerRadian, name: "N.m/rad", kg: 1, m: 2, s: -2, rad: -1, display_units: &[] },
    UnitDefinition { unit: Unit::Kilogram, name: "kg", kg: 1, m: 0, s: 0, rad: 0, display_units: &[] },
    UnitDefinition { unit: Unit::KilogramSquareMetre, name: "kg.m2", kg: 1, m: 2, s: 0, rad: 0, display_units: &[] },
    UnitDefinition { unit: Unit::Hertz, name: "Hz", kg: 0, m: 0, s: -1, rad: 0, display_units: &[] },
    UnitDefinition { unit: Unit::Watt, name: "W", kg: 1, m: 2, s: -3, rad: 0, display_units: &[("kW", 1e-3)] },
    UnitDefinition { unit: Unit::Joule, name: "J", kg: 1, m: 2, s: -2, rad: 0, display_units: &[("kJ", 1e-3)] },
    UnitDefinition { unit: Unit::PascalSecond, name: "Pa.s", kg: 1, m: -1, s: -1, rad: 0, display_units: &[("mPa.s", 1e3)] },
];

impl Unit {
    /// The name in modelDescription.xml; None for a plain number.
    pub fn name(self) -> Option<&'static str> {
        UNITS.iter().find(|d| d.unit == self).map(|d| d.name)
    }

    /// The physical range of a quantity of this unit; a `positive` quantity (stiffness, mass,
    /// length) starts at the small end, the others are symmetric about 0.
    pub fn physical_range(self, positive: bool) -> Bound {
        let (small, large) = match self {
            Unit::Metre => (1e-6, 100.0),
            Unit::NewtonPerMetre => (1.0, 1e14),
            Unit::NewtonMetrePerRadian => (1e-3, 1e13),
            Unit::Kilogram => (1e-6, 1e7),
            Unit::KilogramSquareMetre => (1e-9, 1e7),
            Unit::Radian => (1e-6, 1e4),
            Unit::RadianPerSecond => (1e-6, 1e5),
            Unit::NewtonMetre => (1e-6, 1e10),
            Unit::One | Unit::Newton | Unit::Hertz => (1e-9, 1e6),
            Unit::Watt | Unit::Joule => (1e-9, 1e12),
            Unit::PascalSecond => (1e-6, 1e3),
        };
        if positive {
            Bound(small, large)
        } else {
            Bound(-large, large)
        }
    }
}

/// The values a quantity admits: [lo, hi], inclusive (the XML's min and max).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound(pub f64, pub f64);

impl Bound {
    pub fn admits(&self, value: f64) -> bool {
        value >= self.0 && value <= self.1
    }
}

impl std::fmt::Display for Bound {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "in [{:e}, {:e}]", self.0, self.1)
    }
}

/// The shorter exact text of a number: plain or with an exponent.
pub fn shortest(x: f64) -> String {
    let plain = format!("{x}");
    let exponent = format!("{x:e}");
    if exponent.len() < plain.len() {
        exponent
    } else {
        plain
    }
}

/// A number for people: `shortest` of it rounded to 12 significant digits, so that a bound
/// converted to degrees reads 45, not 45.00000000000001.
pub fn readable(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    shortest(format!("{x:.11e}").parse().unwrap_or(x))
}
