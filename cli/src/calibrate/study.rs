//! A calibration study as written (TOML, the optimiser's conventions: quantities with units, ranges,
//! refusals that name the field) and the files it names, read once; [`super::check`] checks it
//! against the FMU and those files. `docs/calibrate.md` is its reference.

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, Result, anyhow};
use optimise::study::units::Quantity;
use serde::Deserialize;

use crate::simulate;

/// `kingpin calibrate`'s study file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// The FMU (default: the one `scripts/build-fmu` writes).
    pub fmu: Option<String>,
    /// Start values every run begins from (a vehicle file, as `kingpin simulate --vehicle`).
    pub vehicle: Option<String>,
    /// Seed of the extra starts' draws (default 1).
    pub seed: Option<u64>,
    /// How the fit runs.
    #[serde(default)]
    pub fit: FitSection,
    /// The parameters to identify.
    #[serde(default, rename = "parameter")]
    pub parameters: Vec<Parameter>,
    /// Measured time histories, each driven through the FMU as `kingpin compare` drives one.
    #[serde(default, rename = "test")]
    pub tests: Vec<TestSection>,
    /// Measured K&C rig tables, matched against `kingpin kinematics`' curves (kingpin FMU only).
    #[serde(default, rename = "rig")]
    pub rigs: Vec<RigSection>,
}

/// `[fit]`.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FitSection {
    /// Jacobians at most per start.
    pub iterations: usize,
    /// Starts: the first from the start values, the others drawn by Latin hypercube in the bounds.
    pub starts: usize,
    /// Finite-difference step, fraction of each parameter's range.
    pub difference: f64,
    /// Integration tolerance of every run (fmi2SetupExperiment): tight, so a difference of two
    /// runs measures the model and not the step-size control.
    pub tolerance: f64,
    /// Replicates of the moving-block residual bootstrap (0: none), the nonlinear check of the
    /// linearised intervals.
    pub bootstrap: usize,
}

impl Default for FitSection {
    fn default() -> FitSection {
        FitSection {
            iterations: 30,
            starts: 1,
            difference: 1e-3,
            tolerance: 1e-9,
            bootstrap: 0,
        }
    }
}

/// `[[parameter]]`: one identified value, set in `name` and every variable of `also` (left and
/// right corners from one value, as a study's `[[design]]` links them).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Parameter {
    /// A Real parameter of the FMU.
    pub name: String,
    /// Further variables that take the same value.
    #[serde(default)]
    pub also: Vec<String>,
    /// Lower bound.
    pub min: Quantity,
    /// Upper bound.
    pub max: Quantity,
    /// The fit's first start (default: the FMU's start value, or the vehicle file's).
    pub start: Option<Quantity>,
    /// A normal prior: its mean and sd enter the fit as one more residual.
    pub prior: Option<Prior>,
}

/// `prior = { mean = …, sd = … }`.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Prior {
    /// Mean.
    pub mean: Quantity,
    /// Standard deviation, > 0.
    pub sd: Quantity,
}

/// `[[test]]`: a measured time history.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TestSection {
    /// Label.
    pub name: String,
    /// CSV: `time [s]`, the FMU's inputs that drive the run, and the signals (`name [unit]`).
    pub measured: String,
    /// The FMU's `manoeuvre` item.
    pub manoeuvre: Option<String>,
    /// Start values of this test's runs (e.g. its speed).
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// Seconds added to the measured times to put them on the simulation's clock.
    #[serde(default)]
    pub offset: f64,
    /// Communication step of the runs, s (default: the FMU's).
    pub step: Option<f64>,
    /// The window the fit reads, s on the simulation's clock (default: the whole test).
    pub from: Option<f64>,
    /// End of the window.
    pub to: Option<f64>,
    /// The measured signals the fit matches.
    #[serde(default)]
    pub signal: Vec<SignalSection>,
}

/// `[[test.signal]]` or `[[rig.signal]]`: a measured column and how much it counts.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignalSection {
    /// The column: an output of the FMU (a test) or a `kingpin kinematics` column (a rig).
    pub name: String,
    /// The sensor's noise sd: residuals are divided by it, and the intervals use it.
    pub noise: Option<Quantity>,
    /// A weight instead (> 0): the intervals then estimate the noise from the residuals.
    pub weight: Option<f64>,
}

/// `[[rig]]`: a measured kinematic rig table.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigSection {
    /// Label.
    pub name: String,
    /// CSV: `test` (parallel_travel, roll or steer), `input` (mm, deg, deg, as `kingpin
    /// kinematics` writes it) and the measured columns by their kinematics.csv names.
    pub measured: String,
    /// The columns the fit matches.
    #[serde(default)]
    pub signal: Vec<SignalSection>,
}

/// The limits of a study's numbers.
pub mod limits {
    /// Parameters at most.
    pub const PARAMETERS: usize = 64;
    /// Tests and rigs, each, at most.
    pub const TESTS: usize = 64;
    /// Jacobians at most per start.
    pub const ITERATIONS: usize = 1000;
    /// Starts at most.
    pub const STARTS: usize = 256;
    /// Bootstrap replicates: none, or from enough for a 95 % percentile interval's ends to mean
    /// something up to a bound on the runs.
    pub const BOOTSTRAP: std::ops::RangeInclusive<usize> = 20..=2000;
    /// Residuals at most (a Jacobian holds `residuals × parameters` numbers).
    pub const RESIDUALS: usize = 2_000_000;
    /// A study file's size at most.
    pub const STUDY_BYTES: u64 = 1 << 20;
}

/// Parse a study's text; a refusal names the line and quotes it, as for an optimiser's study.
pub fn parse(text: &str, origin: &str) -> Result<Calibration> {
    Ok(optimise::study::schema::parse_toml(text, origin)?)
}

/// The text of every file a study names (its measured tables and its vehicle file), by the path the
/// study writes: read once, where the study is read, and handed to the MPI workers with it, so a
/// worker checks the same study against the same data and needs no shared file system.
pub type Files = BTreeMap<String, String>;

impl Calibration {
    /// Read every file the study names; a refusal names the field.
    pub fn read_files(&self) -> Result<Files> {
        let mut files = Files::new();
        if let Some(path) = &self.vehicle {
            let limit = optimise::study::limits::VEHICLE_BYTES;
            let text = fmi::files::read_text(Path::new(path), "a vehicle file", limit)
                .context("vehicle")?;
            files.insert(path.clone(), text);
        }
        let tests = self
            .tests
            .iter()
            .enumerate()
            .map(|(i, t)| ("test", i, &t.name, &t.measured));
        let rigs = self
            .rigs
            .iter()
            .enumerate()
            .map(|(i, r)| ("rig", i, &r.name, &r.measured));
        for (kind, i, name, path) in tests.chain(rigs) {
            if !files.contains_key(path) {
                let text = simulate::read_text(Path::new(path))
                    .with_context(|| format!("{kind}[{i}] ({name}).measured"))?;
                files.insert(path.clone(), text);
            }
        }
        Ok(files)
    }
}

/// The text of `path` among the study's `files`.
pub(super) fn file<'a>(files: &'a Files, path: &str) -> Result<&'a str> {
    files
        .get(path)
        .map(String::as_str)
        .ok_or_else(|| anyhow!("{path}: not among the files read with the study"))
}
