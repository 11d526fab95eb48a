//! The study file (TOML) as typed data: what to vary, what is uncertain, which load cases to run, and
//! the robust objectives and constraints. Every closed set (sampling method, common random numbers,
//! reducer, statistic, sense) is an enum, so a misspelling is refused while parsing with the allowed
//! values; unknown fields are refused too. [`Study::check`] then validates every name against the
//! FMU's modelDescription and every range, before any simulation.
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
//! # reference = "steering.wheel_angle_applied"  # the input signal, for response_time, peak_time, overshoot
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
use serde::{Deserialize, Serialize};

use super::StudyError;
use super::reducers::Reducer;
use super::statistics::Statistic;
use super::units::Quantity;
use crate::sampling::Method;

/// The whole study.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Study {
    /// The FMU (relative to the working directory); a front end may supply a default.
    pub fmu: Option<String>,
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

/// `[nsga2]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Nsga2Section {
    /// Population size (multiple of 4).
    pub population: usize,
    /// Generations.
    pub generations: usize,
    /// SBX probability.
    pub crossover_probability: f64,
    /// SBX η_c.
    pub crossover_eta: f64,
    /// Polynomial mutation η_m.
    pub mutation_eta: f64,
    /// Hypervolume reference point (objective units, after sign flips for maximised objectives).
    pub reference_point: Option<Vec<f64>>,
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

/// Which designs share their uncertainty samples (common random numbers).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CommonRandomNumbers {
    /// The same samples for every design of a generation.
    Generation,
    /// The same samples for every design of the whole run.
    Run,
    /// Every design its own samples.
    None,
}

/// `[sampling]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SamplingSection {
    /// How the unit hypercube is filled.
    pub method: Method,
    /// Samples per design.
    pub samples: usize,
    /// Which designs share samples.
    pub common_random_numbers: CommonRandomNumbers,
    /// Samples for re-evaluating the final front.
    pub validation_samples: usize,
}

impl Default for SamplingSection {
    fn default() -> Self {
        SamplingSection {
            method: Method::LatinHypercube,
            samples: 8,
            common_random_numbers: CommonRandomNumbers::Generation,
            validation_samples: 32,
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

/// A distribution's parameters as written.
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

/// The laws an uncertain parameter can follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// Normal.
    Normal,
    /// Uniform.
    Uniform,
    /// Lognormal.
    Lognormal,
    /// Normal truncated to [min, max].
    TruncatedNormal,
}

impl Law {
    /// The law's name in a study.
    pub fn name(self) -> &'static str {
        match self {
            Law::Normal => "normal",
            Law::Uniform => "uniform",
            Law::Lognormal => "lognormal",
            Law::TruncatedNormal => "truncated_normal",
        }
    }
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

impl Uncertain {
    /// The law given, with its parameters; `field` names the entry in the error.
    pub fn law(&self, field: &str) -> Result<(Law, &Distribution), StudyError> {
        let given: Vec<(Law, &Distribution)> = [
            (Law::Normal, &self.normal),
            (Law::Uniform, &self.uniform),
            (Law::Lognormal, &self.lognormal),
            (Law::TruncatedNormal, &self.truncated_normal),
        ]
        .into_iter()
        .filter_map(|(law, d)| d.as_ref().map(|d| (law, d)))
        .collect();
        match given.as_slice() {
            [one] => Ok(*one),
            _ => Err(StudyError::new(format!(
                "{field}: give exactly one of normal, uniform, lognormal, truncated_normal"
            ))),
        }
    }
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

/// Minimise or maximise.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Sense {
    /// Minimise.
    #[default]
    Min,
    /// Maximise.
    Max,
}

impl Sense {
    /// +1 to minimise, −1 to maximise (NSGA-II minimises).
    pub fn sign(self) -> f64 {
        match self {
            Sense::Min => 1.0,
            Sense::Max => -1.0,
        }
    }
}

impl std::fmt::Display for Sense {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Sense::Min => "min",
            Sense::Max => "max",
        })
    }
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
    pub reduce: Reducer,
    /// The reference (input) signal of a step-response reducer.
    pub reference: Option<String>,
    /// Statistic over samples.
    pub statistic: Statistic,
    /// Minimise or maximise.
    #[serde(default)]
    pub sense: Sense,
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
    pub reduce: Reducer,
    /// The reference (input) signal of a step-response reducer.
    pub reference: Option<String>,
    /// Statistic over samples.
    pub statistic: Statistic,
    /// Upper limit.
    pub max: Option<f64>,
    /// Lower limit.
    pub min: Option<f64>,
}

fn known(md: &ModelDescription, field: &str, name: &str) -> Result<(), StudyError> {
    if md.variable(name).is_some() {
        return Ok(());
    }
    let close = close_matches(
        name,
        md.model_variables.variables.iter().map(|v| v.name.as_str()),
    );
    Err(StudyError::new(if close.is_empty() {
        format!("{field}: the FMU has no variable \"{name}\"")
    } else {
        format!(
            "{field}: the FMU has no variable \"{name}\"; did you mean {}?",
            close.join(", ")
        )
    }))
}

impl Study {
    /// Parse a study; errors name the field (toml reports line and column).
    pub fn parse(text: &str, origin: &str) -> Result<Study, StudyError> {
        toml::from_str(text).map_err(|e| StudyError::new(format!("{origin}: {e}")))
    }

    /// Check names against the FMU and every range; nothing has been simulated yet.
    pub fn check(&self, md: &ModelDescription) -> Result<(), StudyError> {
        let fail = |m: String| Err(StudyError::new(m));
        if self.design.is_empty() {
            return fail("design: the study needs at least one [[design]] variable".into());
        }
        if self.objective.is_empty() {
            return fail("objective: the study needs at least one [[objective]]".into());
        }
        for (i, d) in self.design.iter().enumerate() {
            let field = format!("design[{i}] ({})", d.name);
            known(md, &format!("design[{i}].name"), &d.name)?;
            let (lo, hi) = (
                d.min.si(&format!("{field}.min"))?,
                d.max.si(&format!("{field}.max"))?,
            );
            if lo >= hi {
                return fail(format!("{field}: min {lo} is not below max {hi}"));
            }
        }
        for (i, u) in self.uncertain.iter().enumerate() {
            known(md, &format!("uncertain[{i}].name"), &u.name)?;
            u.law(&format!("uncertain[{i}] ({})", u.name))?;
        }
        let cases: Vec<&str> = self.load_case.iter().map(|c| c.name.as_str()).collect();
        for (i, c) in self.load_case.iter().enumerate() {
            if !(c.stop_time > 0.0 && c.step > 0.0 && c.step <= c.stop_time) {
                return fail(format!(
                    "load_case[{i}] ({}): need 0 < step ≤ stop_time",
                    c.name
                ));
            }
            if cases[..i].contains(&c.name.as_str()) {
                return fail(format!(
                    "load_case[{i}].name: \"{}\" names an earlier load case too",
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
                          reduce: Reducer,
                          reference: Option<&str>|
         -> Result<(), StudyError> {
            if !cases.contains(&case) {
                return fail(format!(
                    "{kind}[{i}].load_case: no load case \"{case}\" (the study has {})",
                    cases.join(", ")
                ));
            }
            known(md, &format!("{kind}[{i}].output"), output)?;
            match (reduce.needs_reference(), reference) {
                (true, None) => fail(format!(
                    "{kind}[{i}].reference: reduce = \"{reduce}\" measures a response to an input: name the input signal (e.g. reference = \"steering.wheel_angle_applied\")"
                )),
                (false, Some(r)) => fail(format!(
                    "{kind}[{i}].reference: \"{r}\" is only used by response_time, peak_time and overshoot, not by \"{reduce}\""
                )),
                (true, Some(r)) => known(md, &format!("{kind}[{i}].reference"), r),
                (false, None) => Ok(()),
            }
        };
        for (i, o) in self.objective.iter().enumerate() {
            check_term(
                "objective",
                i,
                &o.load_case,
                &o.output,
                o.reduce,
                o.reference.as_deref(),
            )?;
        }
        for (i, c) in self.constraint.iter().enumerate() {
            check_term(
                "constraint",
                i,
                &c.load_case,
                &c.output,
                c.reduce,
                c.reference.as_deref(),
            )?;
            if c.max.is_none() && c.min.is_none() {
                return fail(format!("constraint[{i}]: give max, min or both"));
            }
        }
        if self.sampling.samples == 0 {
            return fail("sampling.samples: must be at least 1".into());
        }
        Ok(())
    }
}
