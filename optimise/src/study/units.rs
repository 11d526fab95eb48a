//! Quantities in study files: a plain number (SI) or a string with a unit, e.g. `"12 deg"`,
//! `"80 km/h"`, `"25 mm"`, `"0.25 deg"`, `"2 %"`. Converted to SI at load time.

use fmi::model_description::{ModelDescription, RealXml};
use serde::Deserialize;

use super::StudyError;

/// A value as written in the study: number or "number unit".
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Quantity {
    /// SI number.
    Number(f64),
    /// Number with a unit.
    Text(String),
}

/// SI base-unit exponents, in FMI's order: kg, m, s, A, K, mol, cd, rad.
pub type Dimension = [i32; 8];

const ANGLE: Dimension = [0, 0, 0, 0, 0, 0, 0, 1];
const LENGTH: Dimension = [0, 1, 0, 0, 0, 0, 0, 0];
const SPEED: Dimension = [0, 1, -1, 0, 0, 0, 0, 0];
const MASS: Dimension = [1, 0, 0, 0, 0, 0, 0, 0];
const STIFFNESS: Dimension = [1, 0, -2, 0, 0, 0, 0, 0];
const DAMPING: Dimension = [1, 0, -1, 0, 0, 0, 0, 0];
const PER_ANGLE: Dimension = [1, 1, -2, 0, 0, 0, 0, -1];
const NONE: Dimension = [0; 8];

/// The units a study may write: name, factor to SI, dimension.
const UNITS: [(&str, f64, Dimension); 22] = [
    ("deg", std::f64::consts::PI / 180.0, ANGLE),
    ("rad", 1.0, ANGLE),
    ("mm", 1e-3, LENGTH),
    ("cm", 1e-2, LENGTH),
    ("m", 1.0, LENGTH),
    ("km/h", 1.0 / 3.6, SPEED),
    ("m/s", 1.0, SPEED),
    ("m/s2", 1.0, [0, 1, -2, 0, 0, 0, 0, 0]),
    ("kg", 1.0, MASS),
    ("kg.m2", 1.0, [1, 2, 0, 0, 0, 0, 0, 0]),
    ("s", 1.0, [0, 0, 1, 0, 0, 0, 0, 0]),
    ("ms", 1e-3, [0, 0, 1, 0, 0, 0, 0, 0]),
    ("Hz", 1.0, [0, 0, -1, 0, 0, 0, 0, 0]),
    ("N", 1.0, [1, 1, -2, 0, 0, 0, 0, 0]),
    ("N.m", 1.0, [1, 2, -2, 0, 0, 0, 0, 0]),
    ("N/m", 1.0, STIFFNESS),
    ("kN/m", 1e3, STIFFNESS),
    ("N.s/m", 1.0, DAMPING),
    ("N/rad", 1.0, PER_ANGLE),
    ("kN/rad", 1e3, PER_ANGLE),
    ("N.m/rad", 1.0, [1, 2, -2, 0, 0, 0, 0, -1]),
    ("%", 0.01, NONE),
];

/// A unit as written: its name and dimension.
type Written = (&'static str, Dimension);

/// The unit a value must have: the variable's declared unit and its dimension.
#[derive(Debug, Clone, PartialEq)]
pub struct Expected {
    /// The declared unit's name ("" for a dimensionless variable).
    pub unit: String,
    /// Its dimension.
    pub dimension: Dimension,
}

impl Expected {
    /// A dimensionless number (a fraction).
    pub fn dimensionless() -> Expected {
        Expected {
            unit: String::new(),
            dimension: NONE,
        }
    }
}

/// The unit `real` declares, with its dimension from the modelDescription's UnitDefinitions: no unit
/// is dimensionless; a unit the FMU does not define cannot be checked (`None`).
pub fn expected(md: &ModelDescription, real: &RealXml) -> Option<Expected> {
    let Some(name) = &real.unit else {
        return Some(Expected::dimensionless());
    };
    let unit = md
        .unit_definitions
        .as_ref()?
        .units
        .iter()
        .find(|u| &u.name == name)?;
    let b = unit.base_unit.clone().unwrap_or_default();
    let e = |x: Option<i32>| x.unwrap_or(0);
    Some(Expected {
        unit: name.clone(),
        dimension: [b.kg, b.m, b.s, b.a, b.k, b.mol, b.cd, b.rad].map(e),
    })
}

/// The longest quantity text (`"1.6e1 deg"`), characters.
const QUANTITY_CHARS: usize = 64;

pub use fmi::import::echo;

impl Quantity {
    /// The SI value; `field` names the study field in errors.
    pub fn si(&self, field: &str) -> Result<f64, StudyError> {
        self.parse(field).map(|(v, _)| v)
    }

    /// The SI value, refused unless its unit has the dimension of `expected` (a plain number is
    /// SI and always fits).
    pub fn si_as(&self, field: &str, expected: Option<&Expected>) -> Result<f64, StudyError> {
        let (value, unit) = self.parse(field)?;
        if let (Some((name, dimension)), Some(e)) = (unit, expected) {
            if dimension != e.dimension {
                let wanted = if e.unit.is_empty() {
                    "a dimensionless number (a plain number or %)".to_string()
                } else {
                    let fits: Vec<&str> = UNITS
                        .iter()
                        .filter(|u| u.2 == e.dimension)
                        .map(|u| u.0)
                        .collect();
                    format!("a quantity in {} ({})", e.unit, fits.join(", "))
                };
                return Err(StudyError::new(format!(
                    "{field}: \"{name}\" is not a unit of the variable's dimension: it needs {wanted}"
                )));
            }
        }
        Ok(value)
    }

    /// The unit written (its name and factor to SI), if any: the display unit the study chose.
    pub fn display_unit(&self) -> Option<(&'static str, f64)> {
        match self.parse("") {
            Ok((_, Some((name, _)))) => UNITS.iter().find(|u| u.0 == name).map(|u| (u.0, u.1)),
            _ => None,
        }
    }

    /// The SI value and the unit written (name, dimension), if any.
    fn parse(&self, field: &str) -> Result<(f64, Option<Written>), StudyError> {
        let (value, unit) = match self {
            Quantity::Number(v) => (*v, None),
            Quantity::Text(t) => {
                let t = t.trim();
                // A quantity is a few characters; a longer text is refused before it is parsed
                // (the number's end is found by trying each prefix) or echoed.
                if t.chars().count() > QUANTITY_CHARS {
                    return Err(StudyError::new(format!(
                        "{field}: {} is not a number with an optional unit (at most {QUANTITY_CHARS} characters)",
                        echo(t)
                    )));
                }
                let bad = || {
                    StudyError::new(format!(
                        "{field}: \"{t}\" is not a number with an optional unit"
                    ))
                };
                // The longest leading number ("1.6e1 deg", "25mm"), then a known unit or nothing.
                let split = (1..=t.len())
                    .rev()
                    .filter(|&i| t.is_char_boundary(i))
                    .find(|&i| t[..i].trim().parse::<f64>().is_ok())
                    .ok_or_else(bad)?;
                let number: f64 = t[..split].trim().parse().map_err(|_| bad())?;
                let unit = t[split..].trim();
                if unit.is_empty() {
                    (number, None)
                } else {
                    let u = UNITS.iter().find(|(u, _, _)| *u == unit).ok_or_else(|| {
                        let known: Vec<&str> = UNITS.iter().map(|(u, _, _)| *u).collect();
                        StudyError::new(format!(
                            "{field}: unknown unit \"{unit}\" (known: {})",
                            known.join(", ")
                        ))
                    })?;
                    (number * u.1, Some((u.0, u.2)))
                }
            }
        };
        if value.is_finite() {
            Ok((value, unit))
        } else {
            Err(StudyError::new(format!("{field}: {value} is not finite")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Quantity;

    #[test]
    fn parses_units() {
        assert_eq!(Quantity::Number(3.0).si("x"), Ok(3.0));
        assert!(
            (Quantity::Text("12 deg".into()).si("x").unwrap_or(0.0) - 12f64.to_radians()).abs()
                < 1e-15
        );
        assert!((Quantity::Text("72 km/h".into()).si("x").unwrap_or(0.0) - 20.0).abs() < 1e-12);
        assert_eq!(Quantity::Text("25mm".into()).si("x"), Ok(0.025));
        assert!(
            (Quantity::Text("1.6e1 deg".into()).si("x").unwrap_or(0.0) - 16f64.to_radians()).abs()
                < 1e-15
        );
        assert_eq!(Quantity::Text("2.5e-2m".into()).si("x"), Ok(0.025));
        assert!(Quantity::Text("deg".into()).si("x").is_err());
        assert!(Quantity::Text("1e400 deg".into()).si("x").is_err());
        assert!(
            Quantity::Text("12 furlong".into())
                .si("design[0].min")
                .is_err_and(|e| e.0.contains("design[0].min") && e.0.contains("furlong"))
        );
    }

    #[test]
    fn a_unit_of_another_dimension_is_refused() {
        use super::{Expected, LENGTH, MASS, NONE};
        let mass = Expected {
            unit: "kg".into(),
            dimension: MASS,
        };
        let length = Expected {
            unit: "m".into(),
            dimension: LENGTH,
        };
        let q = |t: &str| Quantity::Text(t.into());
        assert!(q("8 deg").si_as("vehicle.mass", Some(&mass)).is_err_and(|e| e
            .0
            .contains("\"deg\" is not a unit of the variable's dimension: it needs a quantity in kg (kg)")));
        assert!(q("80 km/h").si_as("x", Some(&length)).is_err());
        assert_eq!(q("25 mm").si_as("x", Some(&length)), Ok(0.025));
        assert_eq!(Quantity::Number(3.0).si_as("x", Some(&mass)), Ok(3.0));
        let fraction = Expected::dimensionless();
        assert_eq!(q("5 %").si_as("x", Some(&fraction)), Ok(0.05));
        assert!(q("5 mm").si_as("x", Some(&fraction)).is_err());
        assert_eq!(fraction.dimension, NONE);
        // A unit the FMU does not define cannot be checked.
        assert_eq!(q("8 deg").si_as("x", None), Ok(8f64.to_radians()));
    }
}
