//! SVG line charts (plotters): labelled axes with units, a legend, optional log axes.

use std::path::Path;

use anyhow::{Result, anyhow};
use plotters::prelude::*;

/// How a series is drawn.
#[derive(Clone, Copy, PartialEq)]
pub enum Style {
    /// A line.
    Line,
    /// Markers only (e.g. model points against an oracle line).
    Points,
}

/// One named series.
pub struct Series {
    /// Legend text.
    pub name: String,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
    /// Line or markers.
    pub style: Style,
}

/// Axis labels and scales of a chart.
pub struct Axes<'a> {
    /// Title above the chart.
    pub title: &'a str,
    /// x-axis label with unit.
    pub x: &'a str,
    /// y-axis label with unit.
    pub y: &'a str,
    /// Logarithmic x axis.
    pub log_x: bool,
    /// Logarithmic y axis.
    pub log_y: bool,
}

fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    if log {
        return (lo / 1.5, hi * 1.5);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        lo.abs().max(1.0) * 0.1
    };
    (lo - pad, hi + pad)
}

/// Tick labels: a few significant digits, scientific notation outside 1e-3..1e5.
fn tick(v: &f64) -> String {
    let a = v.abs();
    if *v == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.0e}")
    } else {
        let text = format!("{v:.4}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        text.to_string()
    }
}

const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(23, 190, 207),
];

/// Write a line chart of `series` to `path` (SVG).
pub fn line_chart(path: &Path, axes: &Axes<'_>, series: &[Series]) -> Result<()> {
    panels(path, &[(axes, series)], (760, 440))
}

/// Write several charts stacked vertically into one SVG of `size` (width, height per panel).
pub fn panels(path: &Path, charts: &[(&Axes<'_>, &[Series])], size: (u32, u32)) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| anyhow!("{}: {e}", path.display());
    let rows = charts.len().max(1);
    let root = SVGBackend::new(path, (size.0, size.1 * rows as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    for (area, (axes, series)) in root.split_evenly((rows, 1)).iter().zip(charts) {
        draw(area, axes, series).map_err(|e| err(&e))?;
    }
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

type Area<'a> = DrawingArea<SVGBackend<'a>, plotters::coord::Shift>;

fn draw(area: &Area<'_>, axes: &Axes<'_>, series: &[Series]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| e.to_string();
    let (x0, x1) = range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        axes.log_x,
    );
    let (y0, y1) = range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
        axes.log_y,
    );
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(axes.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70);
    macro_rules! draw {
        ($chart:expr) => {{
            let mut chart = $chart.map_err(|e| err(&e))?;
            chart
                .configure_mesh()
                .x_desc(axes.x)
                .y_desc(axes.y)
                .x_labels(8)
                .y_labels(8)
                .x_label_formatter(&tick)
                .y_label_formatter(&tick)
                .light_line_style(RGBColor(235, 235, 235))
                .draw()
                .map_err(|e| err(&e))?;
            for (i, s) in series.iter().enumerate() {
                let colour = COLOURS[i % COLOURS.len()];
                let drawn = match s.style {
                    Style::Line => chart.draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        colour.stroke_width(2),
                    )),
                    Style::Points => chart
                        .draw_series(s.points.iter().map(|&p| Circle::new(p, 4, colour.filled()))),
                }
                .map_err(|e| err(&e))?;
                // The legend shows what the chart shows: a marker for points, a stroke for lines.
                let style = s.style;
                drawn.label(s.name.clone()).legend(
                    move |(x, y)| -> DynElement<'static, SVGBackend, (i32, i32)> {
                        match style {
                            Style::Points => Circle::new((x + 9, y), 4, colour.filled()).into_dyn(),
                            Style::Line => {
                                PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2))
                                    .into_dyn()
                            }
                        }
                    },
                );
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(|e| err(&e))?;
        }};
    }
    match (axes.log_x, axes.log_y) {
        (false, false) => draw!(builder.build_cartesian_2d(x0..x1, y0..y1)),
        (true, true) => {
            draw!(builder.build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale()))
        }
        (true, false) => draw!(builder.build_cartesian_2d((x0..x1).log_scale(), y0..y1)),
        (false, true) => draw!(builder.build_cartesian_2d(x0..x1, (y0..y1).log_scale())),
    }
    Ok(())
}

/// A grouped bar chart: one group per label, one bar per series (values may be negative).
pub fn bar_chart(
    path: &Path,
    title: &str,
    y: &str,
    labels: &[String],
    series: &[(String, Vec<f64>)],
) -> Result<()> {
    let err = |e: &dyn std::fmt::Display| anyhow!("{}: {e}", path.display());
    let root = SVGBackend::new(path, (880, 460)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (lo, hi) = series
        .iter()
        .flat_map(|s| s.1.iter().copied())
        .fold((0.0f64, 0.0f64), |(a, b), v| (a.min(v), b.max(v)));
    let pad = 0.1 * (hi - lo).max(1e-9);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(60)
        .y_label_area_size(60)
        .build_cartesian_2d(0f64..labels.len() as f64, (lo - pad)..(hi + pad))
        .map_err(|e| err(&e))?;
    let names = labels.to_vec();
    chart
        .configure_mesh()
        .y_desc(y)
        .x_labels(labels.len().max(1))
        .x_label_formatter(&move |x| names.get(x.floor() as usize).cloned().unwrap_or_default())
        .y_label_formatter(&tick)
        .disable_x_mesh()
        .draw()
        .map_err(|e| err(&e))?;
    let width = 0.8 / series.len().max(1) as f64;
    for (k, (name, values)) in series.iter().enumerate() {
        let colour = COLOURS[k % COLOURS.len()];
        chart
            .draw_series(values.iter().enumerate().map(|(i, v)| {
                let x0 = i as f64 + 0.1 + k as f64 * width;
                Rectangle::new([(x0, 0.0), (x0 + width, *v)], colour.filled())
            }))
            .map_err(|e| err(&e))?
            .label(name.clone())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
