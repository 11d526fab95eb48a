//! Metrics (JSON) and plots (SVG) of a `kingpin simulate` run, chosen by the manoeuvre. The metric
//! definitions live in `kingpin::metrics`; parameters the metrics need come from `--set` or else from
//! the kingpin FMU's defaults.

use std::path::Path;

use anyhow::{Context, Result, anyhow};
use fmi::variables::Kind;
use metrics::{iso3888, iso4138, iso7401, returnability, ride};
use serde_json::{Value, json};

use crate::plot::{Axes, Series, Style, panels};
use crate::simulate::Table;

fn column(table: &Table, name: &str) -> Result<Vec<f64>> {
    table
        .column(name)
        .ok_or_else(|| anyhow!("the FMU has no output {name}: these metrics need the kingpin FMU"))
}

/// A parameter's value in this run: from --set, or the kingpin FMU's start value.
fn parameter(table: &Table, name: &str) -> Result<f64> {
    if let Some((_, v)) = table.parameters.iter().rev().find(|(n, _)| n == name) {
        return Ok(*v);
    }
    kingpin::fmu::model_info()
        .variables
        .iter()
        .find(|v| v.name == name)
        .and_then(|v| match v.kind {
            Kind::Real { start, .. } => start,
            _ => None,
        })
        .ok_or_else(|| anyhow!("no default for {name}"))
}

/// The overall steering ratio on centre of the vehicle the run's parameters describe (a calculated
/// parameter of the linkage, not a start value).
fn on_centre_ratio(table: &Table) -> Result<f64> {
    let info = kingpin::fmu::model_info();
    let reals: Vec<(String, f64)> = table
        .parameters
        .iter()
        .filter(|(n, _)| {
            info.variables
                .iter()
                .any(|v| &v.name == n && matches!(v.kind, Kind::Real { .. }))
        })
        .cloned()
        .collect();
    let p = kingpin::fmu::vehicle_with(&reals).map_err(|e| anyhow!(e))?;
    Ok(p.statics()?.ratio)
}

fn last(table: &Table, name: &str) -> Result<f64> {
    column(table, name)?
        .last()
        .copied()
        .ok_or_else(|| anyhow!("the run has no samples"))
}

/// The metrics of the run as JSON.
pub fn metrics(manoeuvre: Option<&str>, table: &Table) -> Result<Value> {
    let t = &table.time;
    let dt = if t.len() > 1 { t[1] - t[0] } else { 0.0 };
    let sprung = column(table, "body.heave_acceleration")?;
    let seat = column(table, "seat.acceleration")?;
    let ride = ride::ride(&sprung, &seat, dt);
    let specific = test_metrics(manoeuvre, table)?;
    Ok(json!({
        "manoeuvre": manoeuvre.unwrap_or("external"),
        "stop_time": t.last().copied().unwrap_or(0.0),
        "metrics": specific,
        "ride": ride,
        "peak_lateral_acceleration": last(table, "dlc.peak_lateral_acceleration")?,
    }))
}

/// The metrics of the test the manoeuvre is (ISO 7401 step or sine, ISO 4138, ISO 3888-1,
/// returnability, straight pull), from the signals that test records: what a measured run of the
/// same test can be compared on.
pub fn test_metrics(manoeuvre: Option<&str>, table: &Table) -> Result<Value> {
    let t = &table.time;
    Ok(match manoeuvre.unwrap_or("external") {
        "iso7401_step" => serde_json::to_value(
            iso7401::step(
                t,
                &column(table, "steering.wheel_angle_applied")?,
                &column(table, "handling.yaw_rate")?,
                &column(table, "handling.lateral_acceleration")?,
                &column(table, "handling.sideslip")?,
            )
            .map_err(|e| anyhow!("ISO 7401 step metrics: {e}"))?,
        )?,
        "iso7401_sine" => serde_json::to_value(
            iso7401::sine(
                t,
                &column(table, "steering.wheel_angle_applied")?,
                &column(table, "handling.yaw_rate")?,
                &column(table, "handling.lateral_acceleration")?,
            )
            .map_err(|e| anyhow!("ISO 7401 sine metrics: {e}"))?,
        )?,
        "iso4138_constant_radius" | "iso4138_constant_steer" => {
            // Forward speed from the path: |d(x, y)/dt| (the FMU's speed is an input or a ramp).
            let (x, y) = (column(table, "path.x")?, column(table, "path.y")?);
            let u: Vec<f64> = (0..t.len())
                .map(|i| {
                    let (a, b) = (i.saturating_sub(1), (i + 1).min(t.len() - 1));
                    let ds = (x[b] - x[a]).hypot(y[b] - y[a]);
                    if t[b] > t[a] {
                        (ds / (t[b] - t[a])).max(0.1)
                    } else {
                        0.1
                    }
                })
                .collect();
            serde_json::to_value(
                iso4138::gradients(
                    [0.5, 3.0],
                    &column(table, "handling.lateral_acceleration")?,
                    &column(table, "steering.wheel_angle_applied")?,
                    &column(table, "handling.sideslip")?,
                    &column(table, "handling.roll_angle")?,
                    &column(table, "handling.yaw_rate")?,
                    &u,
                    on_centre_ratio(table)?,
                    parameter(table, "vehicle.wheelbase")?,
                )
                .map_err(|e| anyhow!("ISO 4138 gradients: {e}"))?,
            )?
        }
        "iso3888_1_double_lane_change" => {
            let course = iso3888::LaneChange {
                width: parameter(table, "vehicle.width")?,
                offset: parameter(table, "manoeuvre.lane_offset")?,
                approach: parameter(table, "manoeuvre.approach")?,
            };
            json!({
                "cones_hit": last(table, "dlc.cones_hit")?,
                "cones": course.cones().len(),
                "passed": last(table, "dlc.cones_hit")? == 0.0 && last(table, "path.x")? >= course.length() - 15.0,
                "peak_lateral_acceleration": last(table, "dlc.peak_lateral_acceleration")?,
                "peak_load_transfer_ratio": last(table, "dlc.peak_load_transfer")?,
            })
        }
        "steering_release" => serde_json::to_value(
            returnability::release(
                t,
                &column(table, "steering.wheel_angle_applied")?,
                parameter(table, "manoeuvre.release_time")?,
            )
            .map_err(|e| anyhow!("returnability: {e}"))?,
        )?,
        "straight_pull" => json!({
            "holding_torque": last(table, "pull.holding_torque")?,
            "lateral_drift_100m": last(table, "pull.lateral_drift")?,
            "yaw_drift_100m": last(table, "pull.yaw_drift")?,
        }),
        _ => json!({}),
    })
}

fn series(table: &Table, name: &str, label: &str, scale: f64) -> Result<Series> {
    let y = column(table, name)?;
    Ok(Series {
        name: label.into(),
        points: table
            .time
            .iter()
            .zip(y)
            .map(|(t, v)| (*t, v * scale))
            .collect(),
        style: Style::Line,
    })
}

/// The plot of the run: the steering input and the handling responses against time; for the lane
/// change also the path between the cones; for the rough road the accelerations.
pub fn plot(manoeuvre: Option<&str>, table: &Table, path: &Path) -> Result<()> {
    let deg = 180.0 / std::f64::consts::PI;
    let title = format!("kingpin: {}", manoeuvre.unwrap_or("external"));
    let steer = [series(
        table,
        "steering.wheel_angle_applied",
        "steering-wheel angle",
        deg,
    )?];
    let yaw = [series(table, "handling.yaw_rate", "yaw rate", deg)?];
    let lateral = [series(
        table,
        "handling.lateral_acceleration",
        "lateral acceleration",
        1.0,
    )?];
    let roll = [
        series(table, "handling.roll_angle", "roll angle", deg)?,
        series(table, "handling.sideslip", "sideslip", deg)?,
    ];
    let axes_steer = Axes {
        title: &title,
        x: "time [s]",
        y: "steering-wheel angle [deg]",
        log_x: false,
        log_y: false,
    };
    let axes_steer_plain = Axes {
        title: "Steering",
        ..axes_steer
    };
    let axes_yaw = Axes {
        title: "Yaw rate",
        x: "time [s]",
        y: "yaw rate [deg/s]",
        log_x: false,
        log_y: false,
    };
    let axes_ay = Axes {
        title: "Lateral acceleration",
        x: "time [s]",
        y: "a_y [m/s^2]",
        log_x: false,
        log_y: false,
    };
    let axes_roll = Axes {
        title: "Roll and sideslip",
        x: "time [s]",
        y: "angle [deg]",
        log_x: false,
        log_y: false,
    };
    let mut charts: Vec<(&Axes<'_>, &[Series])> = vec![
        (&axes_steer, &steer),
        (&axes_yaw, &yaw),
        (&axes_ay, &lateral),
        (&axes_roll, &roll),
    ];
    let ride_series;
    let axes_ride = Axes {
        title: "Vertical accelerations",
        x: "time [s]",
        y: "acceleration [m/s^2]",
        log_x: false,
        log_y: false,
    };
    let path_series;
    let axes_path = Axes {
        title: "Path through the ISO 3888-1 gates (cones as dots)",
        x: "x [m]",
        y: "y [m]",
        log_x: false,
        log_y: false,
    };
    match manoeuvre {
        Some("straight_rough_road") => {
            ride_series = [
                series(table, "body.heave_acceleration", "sprung mass", 1.0)?,
                series(table, "seat.acceleration", "seat", 1.0)?,
            ];
            charts = vec![(&axes_steer, &steer), (&axes_ride, &ride_series)];
        }
        Some("iso3888_1_double_lane_change") => {
            let course = iso3888::LaneChange {
                width: parameter(table, "vehicle.width")?,
                offset: parameter(table, "manoeuvre.lane_offset")?,
                approach: parameter(table, "manoeuvre.approach")?,
            };
            let (x, y) = (column(table, "path.x")?, column(table, "path.y")?);
            path_series = [
                Series {
                    name: "CG path".into(),
                    points: x.into_iter().zip(y).collect(),
                    style: Style::Line,
                },
                Series {
                    name: "cones".into(),
                    points: course.cones().into_iter().map(|c| (c[0], c[1])).collect(),
                    style: Style::Points,
                },
            ];
            charts[0].0 = &axes_steer_plain;
            charts.insert(0, (&axes_path, &path_series));
        }
        _ => {}
    }
    panels(path, &charts, (820, 300)).context("writing the plot")
}
