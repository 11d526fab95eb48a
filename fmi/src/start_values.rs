//! Start values shipped in an FMU's resources, so that one binary serves many products: the packager
//! writes `resources/start-values.json` (an object of variable name → value) and a modelDescription
//! with those start values, and `fmi2Instantiate` / `fmi3InstantiateCoSimulation` read the file
//! back, apply it to the model's own table and derive the GUID (instantiation token) from the
//! result, so the two can only be used together. Only a parameter's start value can be given, of
//! its own type and within its range; anything else is refused by name.

use serde_json::{Map, Value};

use crate::variables::{Causality, Kind, ModelInfo};

/// The file's name inside the FMU's `resources/` folder.
pub const FILE: &str = "start-values.json";

/// The largest start-value file read, bytes.
pub const MAX_BYTES: u64 = 1 << 20;

/// `info` with the start values of `values` (an object of name → number, boolean, or an
/// Enumeration's item name). Errors name the variable, its value and what is allowed.
pub fn apply(info: &ModelInfo, values: &Map<String, Value>) -> Result<ModelInfo, String> {
    let mut out = info.clone();
    for (name, value) in values {
        let Some(v) = out.variables.iter_mut().find(|v| &v.name == name) else {
            return Err(format!("{name} is not a variable of this FMU"));
        };
        if v.causality != Causality::Parameter {
            let causality = serde_json::to_value(v.causality)
                .ok()
                .and_then(|c| c.as_str().map(String::from))
                .unwrap_or_default();
            return Err(format!(
                "{name} has causality \"{causality}\": only a parameter's start value can be given"
            ));
        }
        let shown = value.to_string();
        let shown: String = shown.chars().take(40).collect();
        match &mut v.kind {
            Kind::Real {
                start, min, max, ..
            } => {
                let x = value
                    .as_f64()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| format!("{name} = {shown}: a Real needs a finite number"))?;
                let (lo, hi) = (
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY),
                );
                if !(lo..=hi).contains(&x) {
                    return Err(format!("{name} = {x} is outside its range [{lo}, {hi}]"));
                }
                *start = Some(x);
            }
            Kind::Integer { start, min, max } => {
                let x = value
                    .as_i64()
                    .and_then(|x| i32::try_from(x).ok())
                    .ok_or_else(|| format!("{name} = {shown}: an Integer needs a whole number"))?;
                let (lo, hi) = (min.unwrap_or(i32::MIN), max.unwrap_or(i32::MAX));
                if !(lo..=hi).contains(&x) {
                    return Err(format!("{name} = {x} is outside its range [{lo}, {hi}]"));
                }
                *start = Some(x);
            }
            Kind::Boolean { start } => {
                *start =
                    Some(value.as_bool().ok_or_else(|| {
                        format!("{name} = {shown}: a Boolean needs true or false")
                    })?);
            }
            Kind::Enumeration {
                declared_type,
                start,
            } => {
                let Some(items) = info
                    .enumerations
                    .iter()
                    .find(|e| &e.name == declared_type)
                    .map(|e| &e.items)
                else {
                    return Err(format!("{name}: its type {declared_type} is not declared"));
                };
                let item = items.iter().find(|(n, i, _)| {
                    value.as_str() == Some(n.as_str()) || value.as_i64() == Some(i64::from(*i))
                });
                let Some((_, item, _)) = item else {
                    let names: Vec<&str> = items.iter().map(|(n, _, _)| n.as_str()).collect();
                    return Err(format!(
                        "{name} = {shown} is not an item of {declared_type} ({})",
                        names.join(", ")
                    ));
                };
                *start = Some(*item);
            }
            Kind::String { start } => {
                *start = Some(
                    value
                        .as_str()
                        .ok_or_else(|| format!("{name} = {shown}: a String needs a string"))?
                        .to_string(),
                );
            }
        }
    }
    Ok(out)
}

/// The start-value object in `text` (the file's contents), refused unless it is one JSON object.
pub fn parse(text: &str) -> Result<Map<String, Value>, String> {
    match serde_json::from_str::<Value>(text) {
        Ok(Value::Object(map)) => Ok(map),
        Ok(_) => Err("it is not a JSON object of name → value".into()),
        Err(e) => Err(format!("it is not JSON: {e}")),
    }
}

/// `info` as the FMU unpacked at `resources` ships it: with the start values of its
/// `start-values.json` if there is one, else as it is. Errors say what in the file is refused.
pub fn from_resources(
    info: ModelInfo,
    resources: Option<&std::path::Path>,
) -> Result<ModelInfo, String> {
    let Some(path) = resources.map(|d| d.join(FILE)).filter(|p| p.exists()) else {
        return Ok(info);
    };
    let text = crate::files::read_text(&path, "a start-value file", MAX_BYTES)
        .map_err(|e| e.to_string())?;
    let values = parse(&text).map_err(|e| format!("resources/{FILE}: {e}"))?;
    apply(&info, &values).map_err(|e| format!("resources/{FILE}: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{Variability, Variable};

    fn info() -> ModelInfo {
        let mut i = ModelInfo {
            model_name: "m".into(),
            model_identifier: "m".into(),
            description: String::new(),
            author: String::new(),
            version: "1".into(),
            generation_tool: String::new(),
            units: Vec::new(),
            enumerations: Vec::new(),
            log_categories: Vec::new(),
            default_experiment: crate::variables::DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                step_size: 0.01,
                tolerance: 1e-6,
            },
            variables: Vec::new(),
        };
        i.variables.push(Variable::real(
            "k",
            0,
            (Causality::Parameter, Variability::Fixed),
            Some(1.0),
            (0.0, 10.0),
            ("", ""),
            String::new(),
        ));
        i.variables.push(Variable::real(
            "y",
            1,
            (Causality::Output, Variability::Continuous),
            None,
            (f64::NEG_INFINITY, f64::INFINITY),
            ("", ""),
            String::new(),
        ));
        i
    }

    #[test]
    fn a_parameter_s_start_changes_and_the_guid_with_it() {
        let values = parse(r#"{"k": 2.5}"#).unwrap_or_default();
        let changed = apply(&info(), &values).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            changed.variables[0].kind,
            Kind::Real {
                start: Some(2.5),
                min: Some(0.0),
                max: Some(10.0),
                unit: None,
                display_unit: None
            }
        );
        assert_ne!(crate::guid::guid(&changed), crate::guid::guid(&info()));
    }

    #[test]
    fn what_is_not_a_parameter_s_start_is_refused_by_name() {
        for (text, says) in [
            (r#"{"q": 1}"#, "q is not a variable"),
            (r#"{"y": 1}"#, "y has causality \"output\""),
            (r#"{"k": 11}"#, "k = 11 is outside its range [0, 10]"),
            (r#"{"k": "two"}"#, "a Real needs a finite number"),
            ("[1, 2]", "not a JSON object"),
            ("{", "not JSON"),
        ] {
            let refused = parse(text).and_then(|v| apply(&info(), &v));
            assert!(
                refused.as_ref().is_err_and(|e| e.contains(says)),
                "{text}: {refused:?}"
            );
        }
    }
}
