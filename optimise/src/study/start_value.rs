//! A start value by variable name: the one reader behind a load case's `set`, a vehicle file and
//! the command line's `--set NAME=VALUE`. It finds the variable (close matches for a typo), refuses
//! one an importer may not set (an output, a constant: FMI 2.0 §2.2.7), reads the value as the
//! variable's type wants it (a Real as a number in the declared unit or a quantity with a unit, as
//! study files write them; an Enumeration by item name or value; a Boolean as true/false) and checks
//! it against the declared range, stated in the variable's display unit too.

use fmi::model_description::{ModelDescription, RealXml, ScalarVariable};
use fmi::variables::{Causality, Variability};

use super::StudyError;
use super::schema::short;
use super::units::{Quantity, expected};

/// A start value, by value reference, in the variable's own type and unit.
#[derive(Debug, Clone, PartialEq)]
pub enum SetValue {
    /// A Real, in its declared unit.
    Real(u32, f64),
    /// An Integer or Enumeration.
    Integer(u32, i32),
    /// A Boolean.
    Boolean(u32, bool),
    /// A String.
    Text(u32, String),
}

/// The variable called `name`, or a refusal under `field` with its close matches.
pub fn known<'m>(
    md: &'m ModelDescription,
    field: &str,
    name: &str,
) -> Result<&'m ScalarVariable, StudyError> {
    if let Some(v) = md.variable(name) {
        return Ok(v);
    }
    let close = fmi::import::close_matches(
        name,
        md.model_variables.variables.iter().map(|v| v.name.as_str()),
    );
    let name = fmi::import::echo(name);
    Err(StudyError::new(if close.is_empty() {
        format!("{field}: the FMU has no variable {name}")
    } else {
        format!(
            "{field}: the FMU has no variable {name}; did you mean {}?",
            close.join(", ")
        )
    }))
}

/// `NAME=VALUE` as the command line writes it (`"vehicle.speed=80 km/h"`, `manoeuvre=step_steer`,
/// `suspension.joints=rigid`); `field` (e.g. `--set`) prefixes the messages.
pub fn assignment(
    md: &ModelDescription,
    text: &str,
    field: &str,
) -> Result<(String, SetValue), StudyError> {
    let (name, value) = text.split_once('=').ok_or_else(|| {
        StudyError::new(format!(
            "{field} {}: expected NAME=VALUE",
            fmi::import::echo(text)
        ))
    })?;
    let (name, value) = (name.trim(), value.trim());
    // The text as TOML would type it: a number, a boolean, else a string (a quantity with a unit,
    // an Enumeration item, a String's value). `inf` is a Real: a rigid joint's rate.
    let typed = if let Ok(i) = value.parse::<i64>() {
        toml::Value::Integer(i)
    } else if let Ok(x) = value.parse::<f64>() {
        toml::Value::Float(x)
    } else if let Ok(b) = value.parse::<bool>() {
        toml::Value::Boolean(b)
    } else {
        toml::Value::String(value.to_string())
    };
    // A name no variable has may be any length: the message quotes at most its start.
    let shown = if name.chars().count() <= 200 {
        name.to_string()
    } else {
        fmi::import::echo(name)
    };
    let set = start_value(md, name, &typed, &format!("{field} {shown}"))?;
    Ok((name.to_string(), set))
}

/// The start value `value` for the variable `name`, checked: settable, of the variable's type, a
/// quantity of its dimension, within its range. `field` names it in the messages.
pub fn start_value(
    md: &ModelDescription,
    name: &str,
    value: &toml::Value,
    field: &str,
) -> Result<SetValue, StudyError> {
    let fail = |m: String| Err(StudyError::new(format!("{field}: {m}")));
    let v = known(md, field, name)?;
    let settable = matches!(v.causality, Causality::Parameter | Causality::Input)
        && v.variability != Variability::Constant;
    if !settable {
        return fail(format!(
            "the variable has causality {:?} and variability {:?}; only parameters and inputs that are not constants take start values",
            v.causality, v.variability
        ));
    }
    let vr = v.value_reference;
    if let Some(real) = &v.real {
        let x = match value {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(x) => *x as f64,
            toml::Value::String(s) => {
                Quantity::Text(s.clone()).si_as(field, expected(md, real).as_ref())?
            }
            other => return fail(format!("{other} is not a number")),
        };
        in_range(md, field, x, real)?;
        return Ok(SetValue::Real(vr, x));
    }
    if let Some(int) = &v.integer {
        let toml::Value::Integer(x) = value else {
            return fail(format!("{value} is not an integer"));
        };
        let (lo, hi) = (
            int.min.map_or(i64::from(i32::MIN), i64::from),
            int.max.map_or(i64::from(i32::MAX), i64::from),
        );
        return match i32::try_from(*x) {
            Ok(i) if (lo..=hi).contains(x) => Ok(SetValue::Integer(vr, i)),
            _ => fail(format!("{x} is outside the variable's range [{lo}, {hi}]")),
        };
    }
    if v.enumeration.is_some() {
        let items = md.enumeration_items(v).unwrap_or_default();
        let found = match value {
            toml::Value::String(s) => items.iter().find(|i| &i.name == s),
            toml::Value::Integer(x) => items.iter().find(|i| i64::from(i.value) == *x),
            _ => None,
        };
        return match found {
            Some(item) => Ok(SetValue::Integer(vr, item.value)),
            None => {
                let names: Vec<&str> = items.iter().map(|i| i.name.as_str()).collect();
                fail(format!("{value} is not one of {}", names.join(", ")))
            }
        };
    }
    if v.boolean.is_some() {
        return match value {
            toml::Value::Boolean(b) => Ok(SetValue::Boolean(vr, *b)),
            other => fail(format!("{other} is not a boolean (true or false)")),
        };
    }
    if v.string.is_some() {
        return match value {
            toml::Value::String(s) => Ok(SetValue::Text(vr, s.clone())),
            other => Ok(SetValue::Text(vr, other.to_string())),
        };
    }
    // A type the importer does not drive (an FMI 3.0 Float32, say) is named as the FMU declares it.
    match &v.unsupported {
        Some(why) => fail(format!("the variable is {why}")),
        None => fail(format!(
            "the variable is {}, which has no start value to set",
            v.type_name()
        )),
    }
}

/// Refuse `value` (in `real`'s unit) outside `real`'s range, or not a number; the message gives
/// the range in the declared unit and, where the variable has one, in its display unit.
pub(super) fn in_range(
    md: &ModelDescription,
    field: &str,
    value: f64,
    real: &RealXml,
) -> Result<(), StudyError> {
    let (lo, hi) = (
        real.min.unwrap_or(f64::NEG_INFINITY),
        real.max.unwrap_or(f64::INFINITY),
    );
    if value.is_nan() {
        return Err(StudyError::new(format!("{field}: NaN is not a number")));
    }
    if value < lo || value > hi || (value.is_infinite() && hi.is_finite()) {
        let unit = real.unit.as_deref().unwrap_or("");
        let mut message = format!(
            "{field}: {} {unit} is outside the variable's range [{}, {}] {unit}",
            short(value),
            short(round(lo)),
            short(round(hi))
        );
        if let Some((name, factor, offset)) = display_unit(md, real) {
            let d = |x: f64| short(round(factor * x + offset));
            message += &format!(
                " ({} {name}; the range is [{}, {}] {name})",
                d(value),
                d(lo),
                d(hi)
            );
        }
        return Err(StudyError::new(message.replace(" ]", "]")));
    }
    Ok(())
}

/// The variable's display unit other than its declared one, if it has one: name, factor and offset
/// (display = factor · value + offset, FMI 2.0 §2.2.2).
fn display_unit<'m>(md: &'m ModelDescription, real: &RealXml) -> Option<(&'m str, f64, f64)> {
    let declared = real.unit.as_deref()?;
    let wanted = real.display_unit.as_deref().filter(|d| *d != declared)?;
    let unit = md
        .unit_definitions
        .as_ref()?
        .units
        .iter()
        .find(|u| u.name == declared)?;
    let d = unit.display_units.iter().find(|d| d.name == wanted)?;
    Some((
        d.name.as_str(),
        d.factor.unwrap_or(1.0),
        d.offset.unwrap_or(0.0),
    ))
}

/// `x` to six significant digits, so a converted bound reads `2`, not `2.0000000000000004`.
fn round(x: f64) -> f64 {
    if x.is_finite() && x != 0.0 {
        format!("{x:.5e}").parse().unwrap_or(x)
    } else {
        x
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{0}">
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="toe" valueReference="7" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0" min="-0.03490658503988659" max="0.03490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate" valueReference="8" causality="output">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;

    type Result = std::result::Result<(), Box<dyn std::error::Error>>;

    #[test]
    fn reads_a_quantity_with_its_unit_and_states_the_range_in_the_display_unit() -> Result {
        let md = ModelDescription::from_xml(XML)?;
        assert_eq!(
            assignment(&md, "toe = 1.5 deg", "--set").ok(),
            Some(("toe".into(), SetValue::Real(7, 1.5f64.to_radians())))
        );
        assert_eq!(
            assignment(&md, "toe=0.01", "--set").ok(),
            Some(("toe".into(), SetValue::Real(7, 0.01)))
        );
        // 0.05 meant as degrees is 2.9 deg as a radian: refused, with the range in degrees.
        let e = assignment(&md, "toe=0.05", "--set").err().map(|e| e.0);
        assert_eq!(
            e.as_deref(),
            Some(
                "--set toe: 0.05 rad is outside the variable's range [-0.0349066, 0.0349066] rad (2.86479 deg; the range is [-2, 2] deg)"
            )
        );
        Ok(())
    }

    #[test]
    fn refuses_by_name_with_what_is_allowed() -> Result {
        let md = ModelDescription::from_xml(XML)?;
        let e = |t: &str| {
            assignment(&md, t, "--set")
                .err()
                .map(|e| e.0)
                .unwrap_or_default()
        };
        assert!(
            e("tow=0.01").contains("did you mean toe?"),
            "{}",
            e("tow=0.01")
        );
        assert!(
            e("yaw_rate=1").contains("causality Output"),
            "{}",
            e("yaw_rate=1")
        );
        assert!(e("toe").contains("expected NAME=VALUE"));
        assert!(e("toe=1 kg").contains("\"kg\" is not a unit of the variable's dimension"));
        assert!(e("toe=inf").contains("outside the variable's range"));
        assert!(e("toe=NaN").contains("NaN is not a number"));
        assert!(e("toe=true").contains("true is not a number"));
        Ok(())
    }
}
