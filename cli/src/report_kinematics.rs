//! The study report's kinematics-and-compliance section: for a study of the kingpin FMU, the front
//! axle's rig curves (`kingpin kinematics`, the same charts) of each front design and of the
//! baseline, from their design variables over the study's vehicle file (else the FMU's start
//! values).

use optimise::study::Study;
use serde_json::{Value, json};

use crate::kinematics::{CHARTS, column, input_label, input_value};

/// The section's data, or `Null` when the study's FMU is not kingpin (or a design variable is not
/// one of its Real parameters, e.g. an older FMU): one entry per design in `designs` (the front's,
/// then the baseline), each either the charts' points `[x, a, b]` or `{"error": …}`.
pub fn curves(study: &Study, designs: &[Vec<f64>], model_identifier: &str) -> Value {
    if model_identifier != kingpin::fmu::MODEL_IDENTIFIER {
        return Value::Null;
    }
    let names: Vec<Vec<String>> = study
        .design
        .iter()
        .map(|d| {
            std::iter::once(d.name.clone())
                .chain(d.also.iter().cloned())
                .collect()
        })
        .collect();
    // The car the designs change: the vehicle file's Real parameters (a manoeuvre or a speed in
    // it does not move the corner).
    let info = kingpin::fmu::model_info();
    let real_parameter = |name: &str| {
        info.variables.iter().any(|v| {
            v.name == name
                && v.causality == fmi::variables::Causality::Parameter
                && matches!(v.kind, fmi::variables::Kind::Real { .. })
        })
    };
    let car: Vec<(String, f64)> = study
        .starts()
        .unwrap_or_default()
        .into_iter()
        .filter_map(|(name, value)| match value {
            toml::Value::Float(v) if real_parameter(&name) => Some((name, v)),
            toml::Value::Integer(i) if real_parameter(&name) => Some((name, i as f64)),
            _ => None,
        })
        .collect();
    let per_design: Vec<Value> = designs
        .iter()
        .map(|x| {
            let values: Vec<(String, f64)> = car
                .iter()
                .cloned()
                .chain(
                    names
                        .iter()
                        .zip(x)
                        .flat_map(|(group, v)| group.iter().map(move |n| (n.clone(), *v))),
                )
                .collect();
            let readings = kingpin::fmu::vehicle_with(&values)
                .and_then(|p| kingpin::model::kinematics::analyse(&p).map_err(|e| e.to_string()));
            match readings {
                Ok(readings) => Value::Array(
                    CHARTS
                        .iter()
                        .map(|&(test, _, a, b)| {
                            let (fa, fb) = (column(a), column(b));
                            let points: Vec<[f64; 3]> = readings
                                .iter()
                                .filter(|r| r.test == test)
                                .map(|r| {
                                    [
                                        input_value(r),
                                        fa.map_or(f64::NAN, |f| f(r)),
                                        fb.map_or(f64::NAN, |f| f(r)),
                                    ]
                                })
                                .collect();
                            json!(points)
                        })
                        .collect(),
                ),
                Err(e) => json!({ "error": e }),
            }
        })
        .collect();
    json!({
        "charts": CHARTS
            .iter()
            .map(|&(test, title, a, b)| json!({"title": title, "x": input_label(test), "a": a, "b": b}))
            .collect::<Vec<_>>(),
        "designs": per_design,
    })
}
