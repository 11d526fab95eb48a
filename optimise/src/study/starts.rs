//! A file of start values for an FMU: one TOML table of values by variable name, written as dotted
//! keys or as nested tables (`a.b = 1.0` or `[a] b = 1.0`), numbers in the variable's unit, strings
//! for Enumeration items or quantities with a unit, booleans. A study names one as
//! `vehicle = "car.toml"`: the product every run starts from, whose values become the start values
//! the design and the uncertainty act on.

use fmi::model_description::ModelDescription;

use super::StudyError;
use super::start_value::SetValue;

/// The start values of the file `text` (called `origin` in messages), flattened to dotted names,
/// sorted within each table. A value that is not a finite number, an integer an f64 holds
/// exactly, a string or a boolean is refused by name.
pub fn parse(text: &str, origin: &str) -> Result<Vec<(String, toml::Value)>, StudyError> {
    let table: toml::Table = text
        .parse()
        .map_err(|e| StudyError::new(format!("{origin}: not a TOML file of start values: {e}")))?;
    let mut out = Vec::new();
    flatten(origin, "", &table, &mut out)?;
    if out.is_empty() {
        return Err(StudyError::new(format!("{origin}: holds no start values")));
    }
    Ok(out)
}

fn flatten(
    origin: &str,
    prefix: &str,
    table: &toml::Table,
    out: &mut Vec<(String, toml::Value)>,
) -> Result<(), StudyError> {
    for (key, value) in table {
        let name = if prefix.is_empty() {
            key.clone()
        } else {
            format!("{prefix}.{key}")
        };
        let fail = |why: String| Err(StudyError::new(format!("{origin}: {name} {why}")));
        match value {
            toml::Value::Table(t) => flatten(origin, &name, t, out)?,
            toml::Value::Float(v) if !v.is_finite() => return fail(format!("= {v} is not finite")),
            // Beyond 2^53 an integer read as a Real value is no longer the number written.
            toml::Value::Integer(i) if i.unsigned_abs() > 1 << 53 => {
                return fail(format!(
                    "= {i} is beyond ±2^53, where a number is no longer exact"
                ));
            }
            toml::Value::Array(_) | toml::Value::Datetime(_) => {
                return fail(format!(
                    "is {}; a start value is a number, a string or a boolean",
                    value.type_str()
                ));
            }
            _ => out.push((name, value.clone())),
        }
    }
    Ok(())
}

/// `md` with the start values `starts` in place of its own, so that every default a study reads
/// (an uncertain law's centre, the baseline) is the file's. Each name must be a Real, Integer or
/// Enumeration parameter or input the study could set, with a value it accepts; `field` prefixes
/// the messages.
pub fn apply(
    md: &ModelDescription,
    starts: &[(String, toml::Value)],
    field: &str,
) -> Result<ModelDescription, StudyError> {
    let mut out = md.clone();
    for (name, value) in starts {
        let at = format!("{field}.{name}");
        super::start_value::known(md, field, name)?;
        let set = super::start_value::start_value(md, name, value, &at)?;
        let Some(var) = out
            .model_variables
            .variables
            .iter_mut()
            .find(|v| &v.name == name)
        else {
            return Err(StudyError::new(format!("{at}: no such variable")));
        };
        match set {
            SetValue::Real(_, x) => {
                if let Some(real) = var.real.as_mut() {
                    real.start = Some(x);
                }
            }
            SetValue::Integer(_, i) => {
                if let Some(int) = var.integer.as_mut() {
                    int.start = Some(i);
                } else if let Some(e) = var.enumeration.as_mut() {
                    e.start = Some(i);
                }
            }
            SetValue::Boolean(_, b) => {
                if let Some(boolean) = var.boolean.as_mut() {
                    boolean.start = Some(b);
                }
            }
            SetValue::Text(_, t) => {
                if let Some(string) = var.string.as_mut() {
                    string.start = Some(t);
                }
            }
        }
    }
    Ok(out)
}
