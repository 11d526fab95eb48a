//! Input tables: time histories for an FMU's Real inputs, read from CSV. The first column is `time`
//! and each further column names an input variable, optionally with a unit in brackets
//! (`steering.wheel_angle [deg]`) that is the variable's unit or one of its display units, converted
//! to the variable's unit as FMI 2.0 §2.2.2 defines display units (display = factor · value + offset).
//! Between rows the values are interpolated linearly, and beyond the ends held, as FMPy's `input`
//! does; within one communication step an input is constant (FMI 2.0 §4.2.2, no input derivatives).

use crate::import::names::echo;
use crate::model_description::{ModelDescription, VariableType};
use crate::variables::Causality;

/// Rows an input table may have (about 80 MB per input column).
pub const MAX_ROWS: usize = 10_000_000;

/// A table that cannot drive the FMU.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{source_name}: {message}")]
pub struct InputError {
    /// The file (or other source) it came from.
    pub source_name: String,
    /// What is wrong, naming the column or row.
    pub message: String,
}

/// Time histories of Real inputs, in the variables' own units.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    names: Vec<String>,
    vrs: Vec<u32>,
    times: Vec<f64>,
    rows: Vec<Vec<f64>>,
}

/// A header cell `name [unit]` split into the name and the unit, if it has one.
pub fn split_header(cell: &str) -> (&str, Option<&str>) {
    let cell = cell.trim();
    match cell.strip_suffix(']').and_then(|c| c.rsplit_once('[')) {
        Some((name, unit)) => (name.trim(), Some(unit.trim())),
        None => (cell, None),
    }
}

/// How to bring a value in `unit` to the unit `variable` declares: (factor, offset) with
/// value = (shown − offset) / factor; the error names the units allowed.
pub fn unit_conversion(
    md: &ModelDescription,
    variable: &str,
    unit: Option<&str>,
) -> Result<(f64, f64), String> {
    let declared = md
        .variable(variable)
        .and_then(|v| v.real.as_ref())
        .and_then(|r| r.unit.clone());
    let Some(unit) = unit.filter(|u| !u.is_empty()) else {
        return Ok((1.0, 0.0));
    };
    let Some(declared) = declared else {
        return if unit == "1" {
            Ok((1.0, 0.0))
        } else {
            Err(format!(
                "{variable} has no unit, so the unit {} cannot be converted",
                echo(unit)
            ))
        };
    };
    if unit == declared {
        return Ok((1.0, 0.0));
    }
    let display = md
        .unit_definitions
        .as_ref()
        .and_then(|d| d.units.iter().find(|u| u.name == declared))
        .map(|u| u.display_units.as_slice())
        .unwrap_or_default();
    match display.iter().find(|d| d.name == unit) {
        Some(d) => Ok((d.factor.unwrap_or(1.0), d.offset.unwrap_or(0.0))),
        None => {
            let mut allowed = vec![declared.clone()];
            allowed.extend(display.iter().map(|d| d.name.clone()));
            Err(format!(
                "{variable} is in {declared}; {} is not one of its units ({})",
                echo(unit),
                allowed.join(", ")
            ))
        }
    }
}

/// Time histories read from CSV: `time` (s), then named columns, each with an optional unit.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeSeries {
    /// The columns kept, in order.
    pub names: Vec<String>,
    /// Their units as the header gave them.
    pub units: Vec<Option<String>>,
    /// Times, s, non-decreasing.
    pub times: Vec<f64>,
    /// One row of converted values per time.
    pub rows: Vec<Vec<f64>>,
}

impl TimeSeries {
    /// Parse `text` (`source` names it in errors). `select` sees each column's name and unit and
    /// gives the (factor, offset) that converts it (value = (shown − offset) / factor), `None` to
    /// leave it out, or why it is refused. Every value must be a finite number; at most
    /// [`MAX_ROWS`] rows, at least one.
    pub fn parse(
        text: &str,
        source: &str,
        mut select: impl FnMut(&str, Option<&str>) -> Result<Option<(f64, f64)>, String>,
    ) -> Result<TimeSeries, InputError> {
        let fail = |message: String| InputError {
            source_name: source.to_string(),
            message,
        };
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let headers = reader
            .headers()
            .map_err(|e| fail(format!("cannot read the header: {e}")))?
            .clone();
        if !matches!(
            headers.get(0).map(split_header),
            Some(("time", None | Some("s")))
        ) {
            return Err(fail(format!(
                "the first column is {}; it must be time (in s)",
                echo(headers.get(0).unwrap_or(""))
            )));
        }
        let mut series = TimeSeries {
            names: Vec::new(),
            units: Vec::new(),
            times: Vec::new(),
            rows: Vec::new(),
        };
        let (mut columns, mut conversions) = (Vec::new(), Vec::new());
        for (k, cell) in headers.iter().enumerate().skip(1) {
            let (name, unit) = split_header(cell);
            let Some(conversion) =
                select(name, unit).map_err(|m| fail(format!("column {}: {m}", echo(name))))?
            else {
                continue;
            };
            if series.names.iter().any(|n| n == name) {
                return Err(fail(format!("column {} appears twice", echo(name))));
            }
            series.names.push(name.to_string());
            series.units.push(unit.map(str::to_string));
            columns.push(k);
            conversions.push(conversion);
        }
        for (line, record) in reader.records().enumerate() {
            let row = line + 2;
            let record = record.map_err(|e| fail(format!("row {row}: {e}")))?;
            if series.times.len() == MAX_ROWS {
                return Err(fail(format!("more than {MAX_ROWS} rows")));
            }
            let value = |k: usize| {
                let (cell, column) = (&record[k], headers.get(k).unwrap_or(""));
                match cell.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    Ok(v) => Err(fail(format!(
                        "row {row}, column {}: {v}; every value must be a finite number",
                        echo(column)
                    ))),
                    Err(_) => Err(fail(format!(
                        "row {row}, column {}: {} is not a number",
                        echo(column),
                        echo(cell)
                    ))),
                }
            };
            let values: Vec<f64> = (0..record.len()).map(value).collect::<Result<_, _>>()?;
            let t = values[0];
            if let Some(&last) = series.times.last() {
                if t < last {
                    return Err(fail(format!(
                        "row {row}: time {t} s comes before {last} s; times must not decrease"
                    )));
                }
            }
            series.times.push(t);
            series.rows.push(
                columns
                    .iter()
                    .zip(&conversions)
                    .map(|(&k, (factor, offset))| (values[k] - offset) / factor)
                    .collect(),
            );
        }
        if series.times.is_empty() {
            return Err(fail("the table has no rows".into()));
        }
        Ok(series)
    }
}

impl InputTable {
    /// Read a CSV table for the FMU `md` describes; `source` names it in errors. Every column after
    /// `time` must be a Real input.
    pub fn parse(
        text: &str,
        source: &str,
        md: &ModelDescription,
    ) -> Result<InputTable, InputError> {
        Self::read(text, source, md, false)
    }

    /// The Real inputs among the columns of a wider table (a measured test with its responses),
    /// the other columns left out; `None` when it has none.
    pub fn inputs_of(
        text: &str,
        source: &str,
        md: &ModelDescription,
    ) -> Result<Option<InputTable>, InputError> {
        let table = Self::read(text, source, md, true)?;
        Ok((!table.names.is_empty()).then_some(table))
    }

    fn read(
        text: &str,
        source: &str,
        md: &ModelDescription,
        only_inputs: bool,
    ) -> Result<InputTable, InputError> {
        let mut vrs = Vec::new();
        let mut ranges = Vec::new();
        let series = TimeSeries::parse(text, source, |name, unit| {
            let variable = md.variable(name);
            let input = variable.filter(|v| {
                v.causality == Causality::Input && v.variable_type() == Some(VariableType::Real)
            });
            match (input, variable) {
                (None, _) if only_inputs => Ok(None),
                (None, None) => Err("the FMU has no such variable".into()),
                (None, Some(v)) => Err(format!(
                    "only Real inputs can be tabulated; it is a {:?} {:?}",
                    v.causality,
                    v.variable_type()
                )),
                (Some(v), _) => {
                    vrs.push(v.value_reference);
                    let real = v.real.as_ref();
                    ranges.push((
                        real.and_then(|r| r.min).unwrap_or(f64::NEG_INFINITY),
                        real.and_then(|r| r.max).unwrap_or(f64::INFINITY),
                        real.and_then(|r| r.unit.clone()).unwrap_or_default(),
                    ));
                    unit_conversion(md, name, unit).map(Some)
                }
            }
        })?;
        // Every value within its input's declared range: a run would otherwise fail at the first
        // fmi2SetReal of it, after the work before.
        for (i, row) in series.rows.iter().enumerate() {
            for ((value, (lo, hi, unit)), name) in row.iter().zip(&ranges).zip(&series.names) {
                if !(*lo..=*hi).contains(value) {
                    return Err(InputError {
                        source_name: source.to_string(),
                        message: format!(
                            "row {}, column {}: {value} {unit} is outside the input's range [{lo}, {hi}] {unit}",
                            i + 2,
                            echo(name)
                        ),
                    });
                }
            }
        }
        Ok(InputTable {
            names: series.names,
            vrs,
            times: series.times,
            rows: series.rows,
        })
    }

    /// The inputs it sets, in column order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Their value references.
    pub fn value_references(&self) -> &[u32] {
        &self.vrs
    }

    /// The same table on a clock `dt` later (each row at time + `dt`).
    pub fn shifted(mut self, dt: f64) -> InputTable {
        for t in &mut self.times {
            *t += dt;
        }
        self
    }

    /// The first and last time, s.
    pub fn span(&self) -> (f64, f64) {
        (
            self.times.first().copied().unwrap_or(0.0),
            self.times.last().copied().unwrap_or(0.0),
        )
    }

    /// The inputs at time `t`: linear between rows, held beyond the ends; at a repeated time (a
    /// jump) the later row.
    pub fn at(&self, t: f64) -> Vec<f64> {
        let n = self.times.len();
        if n == 0 {
            return Vec::new();
        }
        let i = self.times.partition_point(|&x| x <= t);
        if i == 0 {
            return self.rows[0].clone();
        }
        if i == n {
            return self.rows[n - 1].clone();
        }
        let (t0, t1) = (self.times[i - 1], self.times[i]);
        let w = (t - t0) / (t1 - t0);
        self.rows[i - 1]
            .iter()
            .zip(&self.rows[i])
            .map(|(a, b)| a + w * (b - a))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn md() -> ModelDescription {
        let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="t" guid="{0}">
  <CoSimulation modelIdentifier="t"/>
  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="angle" valueReference="3" causality="input" variability="continuous"><Real unit="rad" start="0"/></ScalarVariable>
    <ScalarVariable name="gain" valueReference="4" causality="parameter" variability="fixed"><Real unit="rad" start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>"#;
        ModelDescription::from_xml(xml).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn reads_converts_and_interpolates() {
        let table = InputTable::parse(
            "time [s], angle [deg]\n0, 0\n1, 90\n1, 180\n2, 180\n",
            "t",
            &md(),
        )
        .unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(table.value_references(), &[3]);
        let quarter = std::f64::consts::FRAC_PI_2;
        assert!((table.at(0.5)[0] - quarter / 2.0).abs() < 1e-15);
        assert_eq!(table.at(1.0)[0], 2.0 * quarter, "the later row of a jump");
        assert_eq!(table.at(-1.0)[0], 0.0);
        assert_eq!(table.at(9.0)[0], 2.0 * quarter);
        assert_eq!(table.span(), (0.0, 2.0));
    }

    #[test]
    fn the_inputs_of_a_wider_table() {
        let text = "time, response [deg], angle [deg]\n0, 5, 0\n2, 7, 90\n";
        let table = InputTable::inputs_of(text, "m", &md())
            .unwrap_or_else(|e| panic!("{e}"))
            .unwrap_or_else(|| panic!("no inputs"));
        assert_eq!(table.names(), &["angle".to_string()]);
        assert!((table.at(1.0)[0] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        let none = InputTable::inputs_of("time, gain\n0, 1\n", "m", &md());
        assert!(matches!(none, Ok(None)));
    }

    #[test]
    fn refuses_what_cannot_drive_the_fmu() {
        for (text, says) in [
            ("t, angle\n0, 1\n", "first column"),
            ("time, speed\n0, 1\n", "no such variable"),
            ("time, gain\n0, 1\n", "only Real inputs"),
            ("time, angle [km/h]\n0, 1\n", "rad, deg"),
            ("time, angle\n0, x\n", "not a number"),
            ("time, angle\n0, inf\n", "finite"),
            ("time, angle\n1, 0\n0, 0\n", "must not decrease"),
            ("time, angle\n0, 0, 3\n", "row 2"),
            ("time, angle, angle\n0, 0, 0\n", "twice"),
            ("time, angle\n", "no rows"),
        ] {
            match InputTable::parse(text, "t.csv", &md()) {
                Ok(_) => panic!("accepted {text:?}"),
                Err(e) => assert!(e.to_string().contains(says), "{text:?}: {e}"),
            }
        }
    }
}
