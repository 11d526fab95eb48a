//! The files both halves of `kingpin kinematics` write, the design against the baseline: a CSV of
//! every reading (one list of columns) and an SVG of charts, each one quantity pair against one
//! test's input.

use std::path::Path;

use anyhow::{Context, Result, anyhow};

use kingpin::model::kinematics::Figure;

use crate::plot::{Series, Style, linear_panels};

/// One rig reading as the files need it.
pub trait RigReading {
    /// Which test it belongs to.
    type Test: Copy + PartialEq;
    /// Its test.
    fn test(&self) -> Self::Test;
    /// Its test's name in tables.
    fn test_name(&self) -> &'static str;
    /// The test's input in display units, with its label (unit included).
    fn input(&self) -> (f64, &'static str);
}

/// The figures of both cars as a CSV (`car`, `what`, `unit`, `fl`, `fr`, the values unrounded)
/// and as the text table to print, `title` heading its first column.
pub fn write_figures(
    path: &Path,
    (title, what): (&str, &str),
    design: &[Figure],
    baseline: &[Figure],
) -> Result<String> {
    let mut csv =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    csv.write_record(["car", what, "unit", "fl", "fr"])?;
    for (car, rows) in [("design", design), ("baseline", baseline)] {
        for Figure {
            label,
            unit,
            value: [l, r],
        } in rows
        {
            csv.write_record([car, label, unit, &format!("{l}"), &format!("{r}")])?;
        }
    }
    csv.flush()
        .with_context(|| format!("cannot write {}", path.display()))?;
    let mut table = format!(
        "{title:<48} {:>14} {:>9} {:>9} {:>9} {:>9}\n",
        "unit", "fl", "fr", "base fl", "base fr"
    );
    for (d, b) in design.iter().zip(baseline) {
        let (label, unit, [l, r], [bl, br]) = (d.label, &d.unit, d.value, b.value);
        table.push_str(&format!(
            "{label:<48} {unit:>14} {l:>9.4} {r:>9.4} {bl:>9.4} {br:>9.4}\n"
        ));
    }
    Ok(table)
}

/// One column: its header (with the unit) and how to read it off a reading, in display units.
pub type Column<R> = (&'static str, fn(&R) -> f64);

/// The column called `name`.
pub fn column<R>(columns: &[Column<R>], name: &str) -> Result<fn(&R) -> f64> {
    columns
        .iter()
        .find(|c| c.0 == name)
        .map(|c| c.1)
        .ok_or_else(|| anyhow!("no column {name}"))
}

/// Every reading of the design and the baseline, one row each.
pub fn write_csv<R: RigReading>(
    path: &Path,
    columns: &[Column<R>],
    design: &[R],
    baseline: &[R],
) -> Result<()> {
    let mut csv =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut header = vec!["car", "test", "input", "input_unit"];
    header.extend(columns.iter().map(|c| c.0));
    csv.write_record(&header)?;
    for (car, readings) in [("design", design), ("baseline", baseline)] {
        for r in readings {
            let (x, label) = r.input();
            let mut row = vec![
                car.to_string(),
                r.test_name().into(),
                format!("{x}"),
                label.into(),
            ];
            row.extend(columns.iter().map(|c| format!("{}", (c.1)(r))));
            csv.write_record(&row)?;
        }
    }
    csv.flush()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// A column's name without its unit, and the unit with its brackets ("toe_fl [deg]" → ("toe_fl",
/// " [deg]")).
fn split_unit(name: &str) -> (&str, &str) {
    name.find(" [").map_or((name, ""), |i| name.split_at(i))
}

/// The legend's name of column `name` in a chart of `a` and `b`: the part of its name (without
/// the unit) that is not common to both, e.g. "fl" of "toe_fl [deg]" and "toe_fr [deg]", "front"
/// of "roll_centre_front" and "roll_centre_rear".
pub fn legend_name<'a>(name: &'a str, a: &str, b: &str) -> &'a str {
    let (base, (qa, qb)) = (split_unit(name).0, (split_unit(a).0, split_unit(b).0));
    let common = qa
        .char_indices()
        .zip(qb.chars())
        .take_while(|((_, x), y)| x == y)
        .filter(|((_, x), _)| *x == '_')
        .map(|((i, _), _)| i + 1)
        .last()
        .unwrap_or(0);
    match base.get(common..) {
        Some(rest) if !rest.is_empty() => rest,
        _ => base,
    }
}

/// The y axis' label of a chart of `a` and `b` (`b` empty for one quantity).
fn y_label(a: &str, b: &str) -> String {
    let ((qa, unit), (qb, _)) = (split_unit(a), split_unit(b));
    match (qa.strip_suffix("_fl"), qb.strip_suffix("_fr")) {
        _ if b.is_empty() => a.to_string(),
        (Some(x), Some(y)) if x == y => format!("{x}{unit}"),
        _ => format!("{qa}, {qb}{unit}"),
    }
}

/// The charts `(test, title, a, b)`: columns a and b (b empty for one) against the test's input,
/// the design's lines over the baseline's markers, three charts a row.
pub fn write_svg<R: RigReading>(
    path: &Path,
    charts: &[(R::Test, &str, &str, &str)],
    columns: &[Column<R>],
    design: &[R],
    baseline: &[R],
) -> Result<()> {
    let mut drawn = Vec::new();
    for &(test, title, a, b) in charts {
        let mut series = Vec::new();
        let mut x_label = "";
        let names: Vec<&str> = [a, b].into_iter().filter(|n| !n.is_empty()).collect();
        for (car, readings, style) in [
            ("design", design, Style::Line),
            ("baseline", baseline, Style::Points),
        ] {
            for &name in &names {
                let f = column(columns, name)?;
                let points: Vec<(f64, f64)> = readings
                    .iter()
                    .filter(|r| r.test() == test)
                    .map(|r| {
                        let (x, label) = r.input();
                        x_label = label;
                        (x, f(r))
                    })
                    .collect();
                let name = if names.len() == 1 {
                    car.to_string()
                } else {
                    format!("{car} {}", legend_name(name, a, b))
                };
                series.push(Series {
                    name,
                    points,
                    style,
                });
            }
        }
        drawn.push((title, x_label, y_label(a, b), series));
    }
    linear_panels(path, &drawn, 3, (520, 340))
}
