//! Quantities in study files: a plain number (SI) or a string with a unit, e.g. `"12 deg"`,
//! `"80 km/h"`, `"25 mm"`, `"0.25 deg"`, `"2 %"`. Converted to SI at load time.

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

const UNITS: [(&str, f64); 14] = [
    ("deg", std::f64::consts::PI / 180.0),
    ("rad", 1.0),
    ("mm", 1e-3),
    ("cm", 1e-2),
    ("m", 1.0),
    ("km/h", 1.0 / 3.6),
    ("m/s", 1.0),
    ("kg", 1.0),
    ("N/m", 1.0),
    ("kN/m", 1e3),
    ("N.s/m", 1.0),
    ("N/rad", 1.0),
    ("kN/rad", 1e3),
    ("%", 0.01),
];

impl Quantity {
    /// The SI value; `field` names the study field in errors.
    pub fn si(&self, field: &str) -> Result<f64, StudyError> {
        let value = match self {
            Quantity::Number(v) => *v,
            Quantity::Text(t) => {
                let t = t.trim();
                let split = t
                    .find(|c: char| c.is_ascii_alphabetic() || c == '%')
                    .unwrap_or(t.len());
                let (num, unit) = (t[..split].trim(), t[split..].trim());
                let number: f64 = num.parse().map_err(|_| {
                    StudyError::new(format!(
                        "{field}: \"{t}\" is not a number with an optional unit"
                    ))
                })?;
                if unit.is_empty() {
                    number
                } else {
                    let factor = UNITS
                        .iter()
                        .find(|(u, _)| *u == unit)
                        .map(|(_, f)| *f)
                        .ok_or_else(|| {
                            let known: Vec<&str> = UNITS.iter().map(|(u, _)| *u).collect();
                            StudyError::new(format!(
                                "{field}: unknown unit \"{unit}\" (known: {})",
                                known.join(", ")
                            ))
                        })?;
                    number * factor
                }
            }
        };
        if value.is_finite() {
            Ok(value)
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
            Quantity::Text("12 furlong".into())
                .si("design[0].min")
                .is_err_and(|e| e.0.contains("design[0].min") && e.0.contains("furlong"))
        );
    }
}
