//! The study file (TOML): what to vary, what is uncertain, which load cases to run, and the robust
//! objectives and constraints. Parsing rejects unknown fields; [`Study::check`] then validates every
//! name against the FMU's modelDescription and every range, before any simulation.
//!
//! ```toml
//! fmu = "target/fmu/kingpin.fmu"
//! seed = 42
//! [nsga2]
//! population = 48
//! generations = 40
//! [sampling]
//! method = "sobol"                    # mc | lhs | sobol
//! samples = 16
//! common_random_numbers = "generation" # generation | run | none
//! validation_samples = 64
//! [[design]]
//! name = "steering.kingpin_inclination"
//! min = "8 deg"
//! max = "16 deg"
//! [[uncertain]]                       # a tolerance on a design value: no mean
//! name = "steering.kingpin_inclination"
//! normal = { sd = "0.25 deg" }
//! [[load_case]]
//! name = "ride"
//! manoeuvre = "straight_rough_road"
//! stop_time = 5
//! set = { "road.class" = "C" }
//! [[objective]]
//! load_case = "ride"
//! output = "ride.sprung_accel_rms"
//! reduce = "final"                    # rms | max | max_abs | min | mean | final | integral | response_time | peak_time | overshoot
//! statistic = "mean+3std"             # mean | std | mean+kstd | mean-kstd | { quantile = q } | { probability_above = x } | { probability_below = x }
//! sense = "min"                       # min | max
//! [[constraint]]
//! load_case = "dlc"
//! output = "dlc.cones_hit"
//! reduce = "final"
//! statistic = { probability_above = 0 }
//! max = 0.05
//! ```

use std::collections::BTreeMap;

use fmi::import::close_matches;
use fmi::model_description::ModelDescription;
use serde::Deserialize;

use super::units::Quantity;

/// The whole study.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Study {
    /// The FMU (relative to the working directory).
    #[serde(default = "default_fmu")]
    pub fmu: String,
    /// Seed of every random choice.
    #[serde(default)]
    pub seed: u64,
    /// Algorithm settings.
    #[serde(default)]
    pub nsga2: Nsga2Section,
    /// Sampling of the uncertain parameters.
    #[serde(default)]
    pub sampling: SamplingSection,
    /// Design variables.
    pub design: Vec<Design>,
    /// Uncertain parameters.
    #[serde(default)]
    pub uncertain: Vec<Uncertain>,
    /// Load cases.
    pub load_case: Vec<LoadCase>,
    /// Objectives.
    pub objective: Vec<Objective>,
    /// Constraints.
    #[serde(default)]
    pub constraint: Vec<Constraint>,
}

fn default_fmu() -> String {
    "target/fmu/kingpin.fmu".into()
}

/// `[nsga2]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Nsga2Section {
    /// Population size (multiple of 4).
    #[serde(default = "default_population")]
    pub population: usize,
    /// Generations.
    #[serde(default = "default_generations")]
    pub generations: usize,
    /// SBX probability.
    #[serde(default = "default_pc")]
    pub crossover_probability: f64,
    /// SBX η_c.
    #[serde(default = "default_eta")]
    pub crossover_eta: f64,
    /// Polynomial mutation η_m.
    #[serde(default = "default_eta")]
    pub mutation_eta: f64,
    /// Hypervolume reference point (objective units, after sign flips for maximised objectives).
    pub reference_point: Option<Vec<f64>>,
}

fn default_population() -> usize {
    48
}
fn default_generations() -> usize {
    40
}
fn default_pc() -> f64 {
    0.9
}
fn default_eta() -> f64 {
    20.0
}

impl Default for Nsga2Section {
    fn default() -> Self {
        Nsga2Section {
            population: 48,
            generations: 40,
            crossover_probability: 0.9,
            crossover_eta: 20.0,
            mutation_eta: 20.0,
            reference_point: None,
        }
    }
}

/// `[sampling]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SamplingSection {
    /// "mc", "lhs" or "sobol".
    #[serde(default = "default_method")]
    pub method: String,
    /// Samples per design.
    #[serde(default = "default_samples")]
    pub samples: usize,
    /// "generation", "run" or "none".
    #[serde(default = "default_crn")]
    pub common_random_numbers: String,
    /// Samples for re-evaluating the final front.
    #[serde(default = "default_validation")]
    pub validation_samples: usize,
}

fn default_method() -> String {
    "lhs".into()
}
fn default_samples() -> usize {
    8
}
fn default_crn() -> String {
    "generation".into()
}
fn default_validation() -> usize {
    32
}

impl Default for SamplingSection {
    fn default() -> Self {
        SamplingSection {
            method: default_method(),
            samples: default_samples(),
            common_random_numbers: default_crn(),
            validation_samples: default_validation(),
        }
    }
}

/// `[[design]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// FMU parameter name.
    pub name: String,
    /// Lower bound.
    pub min: Quantity,
    /// Upper bound.
    pub max: Quantity,
}

/// A distribution as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Distribution {
    /// Mean (absent: the design value or the FMU default).
    pub mean: Option<Quantity>,
    /// Standard deviation (normal, lognormal as a fraction, truncated normal).
    pub sd: Option<Quantity>,
    /// Lower bound (uniform, truncated normal).
    pub min: Option<Quantity>,
    /// Upper bound (uniform, truncated normal).
    pub max: Option<Quantity>,
    /// Half width around the mean (uniform).
    pub half_width: Option<Quantity>,
}

/// `[[uncertain]]`: exactly one distribution.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uncertain {
    /// FMU parameter name.
    pub name: String,
    /// Normal.
    pub normal: Option<Distribution>,
    /// Uniform.
    pub uniform: Option<Distribution>,
    /// Lognormal with median `mean` and log-sd `sd` (relative spread).
    pub lognormal: Option<Distribution>,
    /// Normal truncated to [min, max].
    pub truncated_normal: Option<Distribution>,
}

/// `[[load_case]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LoadCase {
    /// Name the objectives refer to.
    pub name: String,
    /// Value of the FMU's `manoeuvre` Enumeration, by item name.
    pub manoeuvre: Option<String>,
    /// Stop time, s.
    pub stop_time: f64,
    /// Communication step, s.
    #[serde(default = "default_step")]
    pub step: f64,
    /// Start values: numbers, unit strings or Enumeration item names.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
}

fn default_step() -> f64 {
    0.01
}

/// A statistic over the samples, as written.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum StatisticSpec {
    /// "mean", "std", "mean+3std", "mean-2std".
    Name(String),
    /// { quantile = q } or { probability_above = x } or { probability_below = x }.
    Table(BTreeMap<String, f64>),
}

/// `[[objective]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Objective {
    /// Load case name.
    pub load_case: String,
    /// FMU output.
    pub output: String,
    /// Reducer over time.
    pub reduce: String,
    /// Statistic over samples.
    pub statistic: StatisticSpec,
    /// "min" or "max".
    #[serde(default = "default_sense")]
    pub sense: String,
}

fn default_sense() -> String {
    "min".into()
}

/// `[[constraint]]`: `min ≤ statistic ≤ max`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Constraint {
    /// Load case name.
    pub load_case: String,
    /// FMU output.
    pub output: String,
    /// Reducer over time.
    pub reduce: String,
    /// Statistic over samples.
    pub statistic: StatisticSpec,
    /// Upper limit.
    pub max: Option<f64>,
    /// Lower limit.
    pub min: Option<f64>,
}

/// The study's error: the field and what is wrong with it.
pub type StudyError = String;

const REDUCERS: [&str; 10] = [
    "rms",
    "max",
    "max_abs",
    "min",
    "mean",
    "final",
    "integral",
    "response_time",
    "peak_time",
    "overshoot",
];

fn known(md: &ModelDescription, field: &str, name: &str) -> Result<(), StudyError> {
    if md.variable(name).is_some() {
        return Ok(());
    }
    let close = close_matches(
        name,
        md.model_variables.variables.iter().map(|v| v.name.as_str()),
    );
    Err(if close.is_empty() {
        format!("{field}: the FMU has no variable \"{name}\"")
    } else {
        format!(
            "{field}: the FMU has no variable \"{name}\"; did you mean {}?",
            close.join(", ")
        )
    })
}

impl Study {
    /// Parse a study; errors name the field (toml reports line and column).
    pub fn parse(text: &str, origin: &str) -> Result<Study, StudyError> {
        toml::from_str(text).map_err(|e| format!("{origin}: {e}"))
    }

    /// Check names against the FMU and every range; nothing has been simulated yet.
    pub fn check(&self, md: &ModelDescription) -> Result<(), StudyError> {
        if self.design.is_empty() {
            return Err("design: the study needs at least one [[design]] variable".into());
        }
        if self.objective.is_empty() {
            return Err("objective: the study needs at least one [[objective]]".into());
        }
        for (i, d) in self.design.iter().enumerate() {
            let field = format!("design[{i}] ({})", d.name);
            known(md, &format!("design[{i}].name"), &d.name)?;
            let (lo, hi) = (
                d.min.si(&format!("{field}.min"))?,
                d.max.si(&format!("{field}.max"))?,
            );
            if lo >= hi {
                return Err(format!("{field}: min {lo} is not below max {hi}"));
            }
        }
        for (i, u) in self.uncertain.iter().enumerate() {
            known(md, &format!("uncertain[{i}].name"), &u.name)?;
            let count = [
                u.normal.is_some(),
                u.uniform.is_some(),
                u.lognormal.is_some(),
                u.truncated_normal.is_some(),
            ]
            .iter()
            .filter(|b| **b)
            .count();
            if count != 1 {
                return Err(format!(
                    "uncertain[{i}] ({}): give exactly one of normal, uniform, lognormal, truncated_normal",
                    u.name
                ));
            }
        }
        let cases: Vec<&str> = self.load_case.iter().map(|c| c.name.as_str()).collect();
        for (i, c) in self.load_case.iter().enumerate() {
            if !(c.stop_time > 0.0 && c.step > 0.0 && c.step <= c.stop_time) {
                return Err(format!(
                    "load_case[{i}] ({}): need 0 < step ≤ stop_time",
                    c.name
                ));
            }
            for name in c.set.keys() {
                known(md, &format!("load_case[{i}].set"), name)?;
            }
        }
        let check_term = |kind: &str,
                          i: usize,
                          case: &str,
                          output: &str,
                          reduce: &str|
         -> Result<(), StudyError> {
            if !cases.contains(&case) {
                return Err(format!(
                    "{kind}[{i}].load_case: no load case \"{case}\" (the study has {})",
                    cases.join(", ")
                ));
            }
            known(md, &format!("{kind}[{i}].output"), output)?;
            if !REDUCERS.contains(&reduce) {
                return Err(format!(
                    "{kind}[{i}].reduce: \"{reduce}\" is not one of {}",
                    REDUCERS.join(", ")
                ));
            }
            Ok(())
        };
        for (i, o) in self.objective.iter().enumerate() {
            check_term("objective", i, &o.load_case, &o.output, &o.reduce)?;
            if o.sense != "min" && o.sense != "max" {
                return Err(format!(
                    "objective[{i}].sense: \"{}\" is neither min nor max",
                    o.sense
                ));
            }
        }
        for (i, c) in self.constraint.iter().enumerate() {
            check_term("constraint", i, &c.load_case, &c.output, &c.reduce)?;
            if c.max.is_none() && c.min.is_none() {
                return Err(format!("constraint[{i}]: give max, min or both"));
            }
        }
        if !["mc", "lhs", "sobol"].contains(&self.sampling.method.as_str()) {
            return Err(format!(
                "sampling.method: \"{}\" is not mc, lhs or sobol",
                self.sampling.method
            ));
        }
        if !["generation", "run", "none"].contains(&self.sampling.common_random_numbers.as_str()) {
            return Err(format!(
                "sampling.common_random_numbers: \"{}\" is not generation, run or none",
                self.sampling.common_random_numbers
            ));
        }
        if self.sampling.samples == 0 {
            return Err("sampling.samples: must be at least 1".into());
        }
        Ok(())
    }
}
