//! The study report's kinematics-and-compliance section: for a study of the kingpin FMU, the front
//! axle's rig curves (`kingpin kinematics`, the same charts), its summary of the design position
//! and its compliance gradients (the same rows as `kingpin kinematics` prints) of each front
//! design and of the baseline, from their design variables over the study's vehicle file (else the
//! FMU's start values).

use optimise::study::Study;
use serde_json::{Value, json};

use crate::kinematics::{CHARTS, column, input_label, input_value};
use crate::kinematics_compliance::reported;
use crate::rig_files::legend_name;
use kingpin::model::kinematics::summary;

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
    let per_design: Vec<(Value, (Value, Value))> = designs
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
            let car = kingpin::fmu::vehicle_with(&values);
            let summary = match car
                .clone()
                .and_then(|p| summary(&p).map_err(|e| e.to_string()))
            {
                Ok(rows) => json!(rows.iter().map(|r| r.value).collect::<Vec<_>>()),
                Err(e) => json!({ "error": e }),
            };
            let readings = car.clone().and_then(|p| {
                kingpin::model::kinematics::analyse(&p, &Default::default())
                    .map_err(|e| e.to_string())
            });
            let compliance = car.and_then(|p| {
                let rig =
                    kingpin::model::compliance_rig::analyse(&p, 3).map_err(|e| e.to_string())?;
                reported(&kingpin::model::compliance_rig::gradients(&rig))
                    .map_err(|e| e.to_string())
            });
            let compliance = match compliance {
                Ok(rows) => json!(rows.iter().map(|r| r.value).collect::<Vec<_>>()),
                Err(e) => json!({ "error": e }),
            };
            let curves = match readings {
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
            };
            (curves, (summary, compliance))
        })
        .collect();
    let (per_design, tables): (Vec<Value>, Vec<(Value, Value)>) = per_design.into_iter().unzip();
    let (summaries, compliance): (Vec<Value>, Vec<Value>) = tables.into_iter().unzip();
    let summary_rows: Vec<Value> = summary(&kingpin::fmu::default_vehicle())
        .unwrap_or_default()
        .iter()
        .map(|r| json!({"gradient": r.label, "unit": r.unit}))
        .collect();
    // The rows' labels and units do not depend on the car: any car's reported gradients give them.
    let rows: Vec<Value> =
        kingpin::model::compliance_rig::analyse(&kingpin::fmu::default_vehicle(), 3)
            .ok()
            .and_then(|rig| reported(&kingpin::model::compliance_rig::gradients(&rig)).ok())
            .unwrap_or_default()
            .iter()
            .map(|r| json!({"gradient": r.label, "unit": r.unit}))
            .collect();
    json!({
        "summary": { "rows": summary_rows, "designs": summaries },
        "compliance": { "rows": rows, "designs": compliance },
        "charts": CHARTS
            .iter()
            .map(|&(test, title, a, b)| json!({
                "title": title,
                "x": input_label(test),
                "a": a,
                "b": b,
                "legend": [legend_name(a, a, b), legend_name(b, a, b)],
            }))
            .collect::<Vec<_>>(),
        "designs": per_design,
    })
}
