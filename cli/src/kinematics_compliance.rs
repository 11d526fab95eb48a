//! The compliance half of `kingpin kinematics` (`kingpin::model::compliance_rig`): compliance.csv
//! (every sweep point), compliance_gradients.csv and the printed table (the rig report's gradients),
//! compliance_matrix.csv (the axle's compliance matrix about its static loads) and compliance.svg
//! (the sweeps), for the design against the baseline.

use std::path::Path;

use anyhow::{Context, Result, anyhow};
use kingpin::model::compliance_rig::{self, Reading, Test};
use kingpin::model::kinematics::Figure;
use nalgebra::DMatrix;

use crate::rig_files;

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// Sweep points per test, −range to +range.
pub const POINTS: usize = 13;

/// One column: header (with unit) and how to read it off a reading, in display units. The same
/// list gives the gradients, per kN (per 100 N m for the aligning moment).
type Column = rig_files::Column<Reading>;

/// Every quantity of a sweep point, in display units; one list for the CSV, the plots and a
/// calibration's rig tables.
pub const COLUMNS: &[Column] = &[
    ("steer_fl [deg]", |r| r.steer[0] * DEG),
    ("steer_fr [deg]", |r| r.steer[1] * DEG),
    ("toe_fl [deg]", |r| r.toe[0] * DEG),
    ("toe_fr [deg]", |r| r.toe[1] * DEG),
    ("camber_fl [deg]", |r| r.camber[0] * DEG),
    ("camber_fr [deg]", |r| r.camber[1] * DEG),
    ("centre_x_fl [mm]", |r| r.centre[0][0] * 1e3),
    ("centre_x_fr [mm]", |r| r.centre[1][0] * 1e3),
    ("centre_y_fl [mm]", |r| r.centre[0][1] * 1e3),
    ("centre_y_fr [mm]", |r| r.centre[1][1] * 1e3),
    ("centre_z_fl [mm]", |r| r.centre[0][2] * 1e3),
    ("centre_z_fr [mm]", |r| r.centre[1][2] * 1e3),
    ("lca_front_deflection_fl [mm]", |r| r.deflection[0][0] * 1e3),
    ("lca_front_deflection_fr [mm]", |r| r.deflection[1][0] * 1e3),
    ("lca_rear_deflection_fl [mm]", |r| r.deflection[0][1] * 1e3),
    ("lca_rear_deflection_fr [mm]", |r| r.deflection[1][1] * 1e3),
    ("top_mount_deflection_fl [mm]", |r| r.deflection[0][2] * 1e3),
    ("top_mount_deflection_fr [mm]", |r| r.deflection[1][2] * 1e3),
    ("lca_front_force_fl [N]", |r| r.force[0][0]),
    ("lca_front_force_fr [N]", |r| r.force[1][0]),
    ("lca_rear_force_fl [N]", |r| r.force[0][1]),
    ("lca_rear_force_fr [N]", |r| r.force[1][1]),
    ("top_mount_force_fl [N]", |r| r.force[0][2]),
    ("top_mount_force_fr [N]", |r| r.force[1][2]),
    ("rack [mm]", |r| r.rack * 1e3),
];

/// The test's load in display units (kN, or N m), with its label.
fn input(r: &Reading) -> (f64, &'static str) {
    match r.test {
        Test::Aligning => (r.input, "aligning moment [N m]"),
        Test::LateralInPhase => (r.input * 1e-3, "lateral force, both left [kN]"),
        Test::LateralOpposed => (r.input * 1e-3, "lateral force, both outboard [kN]"),
        Test::Braking => (
            r.input * 1e-3,
            "braking force at the contact, rearward [kN]",
        ),
        Test::Traction => (
            r.input * 1e-3,
            "traction force at the wheel centre, forward [kN]",
        ),
    }
}

/// A gradient's unit: per kN, or per 100 N m.
fn per(test: Test) -> (&'static str, f64) {
    match test {
        Test::Aligning => ("100 N m", 100.0),
        _ => ("kN", 1e3),
    }
}

/// The gradients a rig report gives, per test: (label, fl column, fr column).
const REPORTED: &[(Test, &str, &str, &str)] = &[
    (
        Test::LateralInPhase,
        "lateral force compliance steer",
        "steer_fl [deg]",
        "steer_fr [deg]",
    ),
    (
        Test::LateralInPhase,
        "lateral force camber compliance",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ),
    (
        Test::LateralInPhase,
        "lateral wheel-centre compliance",
        "centre_y_fl [mm]",
        "centre_y_fr [mm]",
    ),
    (
        Test::LateralOpposed,
        "opposed lateral force toe compliance",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::LateralOpposed,
        "opposed lateral force camber compliance",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ),
    (
        Test::Braking,
        "braking force toe compliance",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::Braking,
        "longitudinal wheel-centre compliance (braking)",
        "centre_x_fl [mm]",
        "centre_x_fr [mm]",
    ),
    (
        Test::Traction,
        "traction force toe compliance",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::Traction,
        "longitudinal wheel-centre compliance (traction)",
        "centre_x_fl [mm]",
        "centre_x_fr [mm]",
    ),
    (
        Test::Aligning,
        "aligning moment compliance steer",
        "steer_fl [deg]",
        "steer_fr [deg]",
    ),
];

fn column(name: &str) -> Result<fn(&Reading) -> f64> {
    rig_files::column(COLUMNS, name)
}

/// One car's compliance: the rig's sweeps and its compliance matrix about the static loads.
pub struct Car {
    /// Every sweep point.
    pub readings: Vec<Reading>,
    /// `compliance_rig::matrix`.
    pub matrix: DMatrix<f64>,
}

impl Car {
    /// The rig's sweeps and matrix of `p`; errors name a parameter that is not allowed.
    pub fn of(p: &kingpin::model::vehicle::VehicleParams) -> Result<Car> {
        let to = |e: kingpin::model::ParameterError| anyhow!("{e}");
        Ok(Car {
            readings: compliance_rig::analyse(p, POINTS).map_err(to)?,
            matrix: compliance_rig::matrix(p).map_err(to)?,
        })
    }
}

/// Write compliance.csv, compliance_gradients.csv, compliance_matrix.csv and compliance.svg into
/// `out`; returns the gradient table to print.
pub fn write(out: &Path, design: &Car, baseline: &Car) -> Result<String> {
    write_matrix(&out.join("compliance_matrix.csv"), design, baseline)?;
    let (design, baseline) = (&design.readings[..], &baseline.readings[..]);
    rig_files::write_csv(&out.join("compliance.csv"), COLUMNS, design, baseline)?;
    let table = rig_files::write_figures(
        &out.join("compliance_gradients.csv"),
        ("compliance gradient", "gradient"),
        &reported(&compliance_rig::gradients(design))?,
        &reported(&compliance_rig::gradients(baseline))?,
    )?;
    rig_files::write_svg(
        &out.join("compliance.svg"),
        CHARTS,
        COLUMNS,
        design,
        baseline,
    )?;
    Ok(table)
}

/// The compliance matrices of both cars in display units: each row a reading, each column a load
/// (vehicle axes, ISO 8855).
fn write_matrix(path: &Path, design: &Car, baseline: &Car) -> Result<()> {
    const READINGS: [(&str, &str, f64); 5] = [
        ("steer", "deg", DEG),
        ("camber", "deg", DEG),
        ("centre_x", "mm", 1e3),
        ("centre_y", "mm", 1e3),
        ("centre_z", "mm", 1e3),
    ];
    // Forces per kN, moments per 100 N m.
    const LOADS: [(&str, &str, f64); 9] = [
        ("contact_fx", "kN", 1e3),
        ("contact_fy", "kN", 1e3),
        ("contact_fz", "kN", 1e3),
        ("moment_mx", "100 N m", 100.0),
        ("moment_my", "100 N m", 100.0),
        ("moment_mz", "100 N m", 100.0),
        ("centre_fx", "kN", 1e3),
        ("centre_fy", "kN", 1e3),
        ("centre_fz", "kN", 1e3),
    ];
    let mut csv =
        csv::Writer::from_path(path).with_context(|| format!("cannot write {}", path.display()))?;
    let mut header = vec!["car".to_string(), "reading".to_string()];
    for wheel in ["fl", "fr"] {
        header.extend(
            LOADS
                .iter()
                .map(|(n, u, _)| format!("per {n}_{wheel} [{u}]")),
        );
    }
    csv.write_record(&header)?;
    for (car, c) in [("design", design), ("baseline", baseline)] {
        for i in 0..c.matrix.nrows() {
            let (name, unit, scale) = READINGS[i % 5];
            let wheel = if i < 5 { "fl" } else { "fr" };
            let mut row = vec![car.to_string(), format!("{name}_{wheel} [{unit}]")];
            row.extend((0..c.matrix.ncols()).map(|j| {
                let (_, _, per) = LOADS[j % 9];
                format!("{}", c.matrix[(i, j)] * scale * per)
            }));
            csv.write_record(&row)?;
        }
    }
    csv.flush()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

/// The gradients a rig report gives, in display units, from the rig's `gradients`.
pub fn reported(gradients: &[Reading]) -> Result<Vec<Figure>> {
    let mut out = Vec::new();
    for &(test, label, a, b) in REPORTED {
        let (unit_per, scale) = per(test);
        let (fa, fb) = (column(a)?, column(b)?);
        let unit = format!(
            "{}/{unit_per}",
            a.split('[').nth(1).unwrap_or("]").trim_end_matches(']')
        );
        if let Some(g) = gradients.iter().find(|g| g.test == test) {
            out.push(Figure {
                label,
                unit,
                value: [fa(g) * scale, fb(g) * scale],
            });
        }
    }
    Ok(out)
}

/// The sweeps: each chart one quantity against one test's load.
const CHARTS: &[(Test, &str, &str, &str)] = &[
    (
        Test::LateralInPhase,
        "Steer under lateral force (compliance steer)",
        "steer_fl [deg]",
        "steer_fr [deg]",
    ),
    (
        Test::LateralInPhase,
        "Camber under lateral force",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ),
    (
        Test::LateralInPhase,
        "Wheel centre under lateral force (left positive)",
        "centre_y_fl [mm]",
        "centre_y_fr [mm]",
    ),
    (
        Test::LateralOpposed,
        "Toe under opposed lateral force",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::Braking,
        "Toe under braking force",
        "toe_fl [deg]",
        "toe_fr [deg]",
    ),
    (
        Test::Braking,
        "Wheel centre under braking force (forward positive)",
        "centre_x_fl [mm]",
        "centre_x_fr [mm]",
    ),
    (
        Test::Traction,
        "Wheel centre under traction force (forward positive)",
        "centre_x_fl [mm]",
        "centre_x_fr [mm]",
    ),
    (
        Test::Aligning,
        "Steer under aligning moment",
        "steer_fl [deg]",
        "steer_fr [deg]",
    ),
];

impl rig_files::RigReading for Reading {
    type Test = Test;
    fn test(&self) -> Test {
        self.test
    }
    fn test_name(&self) -> &'static str {
        self.test.name()
    }
    fn input(&self) -> (f64, &'static str) {
        input(self)
    }
}
