//! `documentation/index.html` of the FMU, generated from the variable table: what the model is, how to
//! run it in FMPy, and every variable with its unit, range and description.

use crate::variables::{Causality, Kind, ModelInfo};

/// `s` with &, <, > and " escaped for HTML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn fmt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v}"))
}

/// The HTML page. `how_to` is extra model-specific HTML placed after the FMPy example.
pub fn index_html(info: &ModelInfo, guid: &str, how_to: &str) -> String {
    let id = escape(&info.model_identifier);
    let mut rows = String::new();
    for group in [
        Causality::Input,
        Causality::Output,
        Causality::Parameter,
        Causality::CalculatedParameter,
        Causality::Local,
        Causality::Independent,
    ] {
        for v in info.variables.iter().filter(|v| v.causality == group) {
            let (ty, start, min, max, unit) = match &v.kind {
                Kind::Real {
                    start,
                    min,
                    max,
                    unit,
                    display_unit,
                } => (
                    "Real".to_string(),
                    fmt(*start),
                    fmt(*min),
                    fmt(*max),
                    match (unit, display_unit) {
                        (Some(u), Some(d)) => format!("{u} (display {d})"),
                        (Some(u), None) => u.clone(),
                        _ => String::new(),
                    },
                ),
                Kind::Integer { start, min, max } => (
                    "Integer".into(),
                    start.map_or(String::new(), |s| s.to_string()),
                    min.map_or(String::new(), |s| s.to_string()),
                    max.map_or(String::new(), |s| s.to_string()),
                    String::new(),
                ),
                Kind::Boolean { start } => (
                    "Boolean".into(),
                    start.map_or(String::new(), |s| s.to_string()),
                    String::new(),
                    String::new(),
                    String::new(),
                ),
                Kind::String { start } => (
                    "String".into(),
                    start.clone().unwrap_or_default(),
                    String::new(),
                    String::new(),
                    String::new(),
                ),
                Kind::Enumeration {
                    declared_type,
                    start,
                } => {
                    let items = info
                        .enumerations
                        .iter()
                        .find(|e| &e.name == declared_type)
                        .map(|e| {
                            e.items
                                .iter()
                                .map(|(n, val, _)| format!("{val}={n}"))
                                .collect::<Vec<_>>()
                                .join(", ")
                        })
                        .unwrap_or_default();
                    (
                        format!("{declared_type} ({items})"),
                        start.map_or(String::new(), |s| s.to_string()),
                        String::new(),
                        String::new(),
                        String::new(),
                    )
                }
            };
            rows.push_str(&format!(
                "<tr><td><code>{}</code></td><td>{}</td><td>{:?}/{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                escape(&v.name),
                v.vr,
                v.causality,
                v.variability,
                escape(&ty),
                escape(&start),
                escape(&min),
                escape(&max),
                escape(&unit),
                escape(&v.description)
            ));
        }
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{name}</title>
<style>body{{font-family:sans-serif;max-width:75em;margin:1em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}th{{background:#eee}}</style>
</head><body>
<h1>{name}</h1>
<p>{description}</p>
<p>FMI 2.0 Co-Simulation, model identifier <code>{id}</code>, version {version}, GUID <code>{guid}</code>.
Fixed internal step; any communication step size works. FMU state get/set and serialization are supported;
several instances may run in one process and in parallel threads.</p>
<h2>Running it in FMPy</h2>
<pre>pip install fmpy
fmpy validate {id}.fmu
fmpy simulate {id}.fmu --show-plot
python -c "import fmpy; r = fmpy.simulate_fmu('{id}.fmu', stop_time=10); print(r.dtype.names)"</pre>
{how_to}
<h2>Variables</h2>
<table><tr><th>name</th><th>vr</th><th>causality/variability</th><th>type</th><th>start</th><th>min</th><th>max</th><th>unit</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        name = escape(&info.model_name),
        description = escape(&info.description),
        version = escape(&info.version),
        guid = escape(guid),
    )
}
