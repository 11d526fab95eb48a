//! The files both halves of `kingpin kinematics` write, the design against the baseline: a CSV of
//! every reading (one list of columns) and an SVG of charts, each one quantity pair against one
//! test's input.

use std::path::Path;

use anyhow::{Context, Result, anyhow};

use crate::plot::{Axes, Series, Style, panels};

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

/// The charts `(test, title, a, b)`: columns a and b against the test's input, the design's lines
/// over the baseline's markers.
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
        for (car, readings, style) in [
            ("design", design, Style::Line),
            ("baseline", baseline, Style::Points),
        ] {
            for name in [a, b] {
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
                series.push(Series {
                    name: format!("{car}: {name}"),
                    points,
                    style,
                });
            }
        }
        drawn.push((
            Axes {
                title,
                x: x_label,
                y: a,
                log_x: false,
                log_y: false,
            },
            series,
        ));
    }
    let refs: Vec<(&Axes<'_>, &[Series])> = drawn.iter().map(|(a, s)| (a, s.as_slice())).collect();
    panels(path, &refs, (760, 320))
}
