//! `kingpin hardpoints TABLE`: a front axle's hardpoint table (an Adams Car `[HARDPOINT]` block, a
//! CSV or a vehicle file; `crate::hardpoint_table`) onto the kingpin FMU's hardpoint parameters
//! through one name table ([`POINTS`], docs/hardpoints.md), checked by assembling the car, written
//! as a vehicle file, with the static alignment printed for comparison with the user's own sheet.

use std::path::PathBuf;

use anyhow::{Context, Result, anyhow, bail};
use kingpin::model::kinematics::{Rig, Test, analyse, summary};

use crate::hardpoint_table::{self, Side, Table};

/// `kingpin hardpoints` arguments.
#[derive(clap::Args)]
pub struct Args {
    /// The hardpoint table: a CSV (`.csv`, its axes on line 1), a kingpin vehicle file (`.toml`), or
    /// any other file with an Adams Car `[HARDPOINT]` block.
    pub table: PathBuf,
    /// The vehicle file to write (TOML of the FMU's parameters, SI units).
    #[arg(long, default_value = "target/car.toml")]
    pub out: PathBuf,
    /// The ground's height in the table's own axes, mm: the table's z is measured from it (the
    /// kingpin car's origin is on the ground under the front axle's centre).
    #[arg(
        long,
        default_value_t = 0.0,
        allow_negative_numbers = true,
        value_name = "MM"
    )]
    pub ground_height: f64,
    /// Static toe-in of both front wheels, deg (ISO 8855: front turned inboard positive).
    #[arg(long, allow_negative_numbers = true, value_name = "DEG")]
    pub toe: Option<f64>,
    /// Static camber of both front wheels, deg (top outboard positive).
    #[arg(long, allow_negative_numbers = true, value_name = "DEG")]
    pub camber: Option<f64>,
}

/// The FMU's front hardpoints and the table names each is read from (lower case; Adams' `hpl_`
/// prefixes are taken off before).
pub const POINTS: [(&str, &[&str]); 8] = [
    ("lca_front", &["lca_front"]),
    ("lca_rear", &["lca_rear"]),
    ("lca_outer", &["lca_outer", "lower_ball_joint"]),
    (
        "strut_lower",
        &["strut_lower", "strut_lwr_mount", "lwr_strut_mount"],
    ),
    ("top_mount", &["top_mount", "strut_top_mount"]),
    ("tierod_outer", &["tierod_outer", "tie_rod_outer"]),
    ("tierod_inner", &["tierod_inner", "tie_rod_inner"]),
    ("wheel_center", &["wheel_center", "wheel_centre"]),
];

/// The two corners' position of FMU point `point` in `table` (left, right): a `left/right` row
/// gives the left one and the right one mirrored; `left` and `right` rows give their own.
fn corners(table: &Table, point: &str, names: &[&str]) -> Result<[[f64; 3]; 2]> {
    let find = |side: Side| {
        let hits: Vec<(&String, [f64; 3])> = names
            .iter()
            .filter_map(|n| table.get_key_value(&(n.to_string(), side)))
            .map(|((n, _), p)| (n, *p))
            .collect();
        match hits.as_slice() {
            [] => Ok(None),
            [(_, p)] => Ok(Some(*p)),
            _ => Err(anyhow!(
                "the table gives {point} twice, as {}",
                hits.iter()
                    .map(|(n, _)| n.as_str())
                    .collect::<Vec<_>>()
                    .join(" and ")
            )),
        }
    };
    let (both, left, right) = (find(Side::Both)?, find(Side::Left)?, find(Side::Right)?);
    let mirror = both.map(|p| [p[0], -p[1], p[2]]);
    let pick = |own: Option<[f64; 3]>, from_both: Option<[f64; 3]>, corner: &str| match (
        own, from_both,
    ) {
        (Some(_), Some(_)) => Err(anyhow!(
            "the table gives {point} both as left/right and for the {corner} corner alone: say one"
        )),
        (Some(p), None) | (None, Some(p)) => Ok(p),
        (None, None) => Err(anyhow!(
            "the table has no {point} for the {corner} corner (read as {})",
            names.join(" or ")
        )),
    };
    Ok([pick(left, both, "left")?, pick(right, mirror, "right")?])
}

/// `v` (m) to the nearest nanometre, as its shortest decimal: a table's 320.9 mm is written
/// 0.3209, not the 0.32089999999999996 that dividing by 1000 gives.
fn nanometres(v: f64) -> f64 {
    format!("{v:.9}").parse().unwrap_or(v)
}

/// `kingpin hardpoints`.
pub fn run(args: &Args) -> Result<()> {
    if !args.ground_height.is_finite() {
        bail!(
            "--ground-height {}: give a height in mm",
            args.ground_height
        );
    }
    for (flag, value) in [("--toe", args.toe), ("--camber", args.camber)] {
        if value.is_some_and(|v| !v.is_finite() || v.abs() > 5.0) {
            bail!("{flag} {}: give -5 to 5 deg", value.unwrap_or(f64::NAN));
        }
    }
    let text = fmi::files::read_text(
        &args.table,
        "a hardpoint table",
        optimise::study::limits::VEHICLE_BYTES,
    )?;
    let shown = args.table.display().to_string();
    let (table, source) =
        hardpoint_table::read(&args.table, &text).with_context(|| shown.clone())?;
    let format = source.label();
    let mut points = Vec::new();
    for (point, names) in POINTS {
        points.push((
            point,
            corners(&table, point, names).with_context(|| shown.clone())?,
        ));
    }
    // The origin: x on the front axle (the wheel centres' mean), z on the ground.
    let centres = points[7].1;
    let shift = [
        (centres[0][0] + centres[1][0]) / 2.0,
        0.0,
        args.ground_height / 1e3,
    ];
    let mut values = Vec::new();
    for (point, at) in &points {
        for (corner, p) in ["fl", "fr"].iter().zip(at) {
            for (k, axis) in ["x", "y", "z"].iter().enumerate() {
                values.push((
                    format!("suspension.{corner}.{point}.{axis}"),
                    nanometres(p[k] - shift[k]),
                ));
            }
        }
    }
    let unused: Vec<String> = table
        .keys()
        .filter(|(n, _)| !POINTS.iter().any(|(_, names)| names.contains(&n.as_str())))
        .map(|(n, _)| n.clone())
        .collect();
    // A vehicle file's other values stay with it.
    if let hardpoint_table::Source::Vehicle(all) = source {
        let hardpoint = |n: &str| POINTS.iter().any(|(p, _)| n.contains(&format!(".{p}.")));
        values.extend(all.into_iter().filter(|(n, _)| !hardpoint(n)));
    }
    for (name, value) in [("static_toe", args.toe), ("static_camber", args.camber)] {
        if let Some(v) = value {
            for corner in ["fl", "fr"] {
                values.push((format!("suspension.{corner}.{name}"), v.to_radians()));
            }
        }
    }
    let car = kingpin::fmu::vehicle_with(&values).map_err(|e| anyhow!("{shown}: {e}"))?;
    let readings = analyse(&car, &Rig::default())
        .map_err(|e| anyhow!("{shown}: the car cannot be assembled: {e}"))?;
    let design = readings
        .iter()
        .find(|r| r.test == Test::ParallelTravel && r.input == 0.0)
        .ok_or_else(|| anyhow!("the rig gave no design position"))?;
    write_vehicle(args, &values, format)?;
    say!("read {shown} ({format}); wrote {}", args.out.display())?;
    if shift[0] != 0.0 || shift[2] != 0.0 {
        say!(
            "origin moved to the ground under the front axle's centre: x by {:+.1} mm, z by {:+.1} mm",
            -shift[0] * 1e3,
            -shift[2] * 1e3
        )?;
    }
    if !unused.is_empty() {
        say!("not used by the kingpin corner: {}", unused.join(", "))?;
    }
    let deg = |v: f64| v.to_degrees();
    say!("static alignment (design position, rack centred)      left     right")?;
    for (what, unit, v) in [
        ("camber", "deg", design.camber.map(deg)),
        ("toe-in", "deg", design.toe.map(deg)),
        ("caster", "deg", design.caster.map(deg)),
        ("kingpin inclination", "deg", design.inclination.map(deg)),
        ("scrub radius", "mm", design.scrub.map(|v| v * 1e3)),
        ("caster trail", "mm", design.trail.map(|v| v * 1e3)),
        ("anti-dive", "%", design.anti_dive),
        (
            "wheel radius",
            "mm",
            [0, 1].map(|i| car.front[i].wheel_radius() * 1e3),
        ),
    ] {
        say!("  {:<22} [{unit:>3}] {:>26.3} {:>9.3}", what, v[0], v[1])?;
    }
    say!(
        "  front track {:.1} mm, front roll centre {:.1} mm above the ground",
        car.track_front() * 1e3,
        design.roll_centre_front * 1e3
    )?;
    // The gradients a K&C sheet gives beside the alignment (the curves: `kingpin kinematics
    // --vehicle`).
    say!("kinematics at the design position                             left     right")?;
    for f in summary(&car).map_err(|e| anyhow!("{shown}: {e}"))? {
        say!(
            "  {:<46} [{:>10}] {:>9.4} {:>9.4}",
            f.label,
            f.unit,
            f.value[0],
            f.value[1]
        )?;
    }
    say!(
        "(the curves: kingpin kinematics --vehicle {})",
        args.out.display()
    )?;
    Ok(())
}

/// Write the vehicle file: nested tables by name, SI values.
fn write_vehicle(args: &Args, values: &[(String, f64)], format: &str) -> Result<()> {
    let mut root = toml::Table::new();
    for (name, value) in values {
        let mut at = &mut root;
        let parts: Vec<&str> = name.split('.').collect();
        let (last, path) = parts
            .split_last()
            .ok_or_else(|| anyhow!("an empty parameter name"))?;
        for part in path {
            at = at
                .entry(part.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()))
                .as_table_mut()
                .ok_or_else(|| anyhow!("{name}: {part} is both a value and a table"))?;
        }
        at.insert(last.to_string(), toml::Value::Float(*value));
    }
    let body = toml::to_string(&root)?;
    let text = format!(
        "# kingpin vehicle file, written by `kingpin hardpoints` from {} ({format}).\n# Front hardpoints in ISO 8855 vehicle axes (x forward, y left, z up), origin on the ground under\n# the front axle's centre, m; every value in its parameter's SI unit.\n{body}",
        args.table.display()
    );
    if let Some(dir) = args.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
    }
    std::fs::write(&args.out, text).with_context(|| format!("cannot write {}", args.out.display()))
}
