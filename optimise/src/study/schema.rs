//! The study file (TOML) as typed data: what to vary, what is uncertain, which load cases to run, and
//! the robust objectives and constraints. Every closed set (sampling method, common random numbers,
//! reducer, statistic, sense) is an enum, so a misspelling is refused while parsing with the allowed
//! values; unknown fields are refused too. [`Study::check`] then validates every name against the
//! FMU's modelDescription and every range, before any simulation.
//!
//! ```toml
//! fmu = "target/fmu/kingpin.fmu"
//! seed = 42
//! # vehicle = "car.toml"               # start values every run begins from (the product's baseline)
//! [nsga2]
//! population = 48
//! generations = 40
//! [sampling]
//! method = "sobol"                    # mc | lhs | sobol
//! samples = 16
//! common_random_numbers = "generation" # generation | run | none
//! validation_samples = 64
//! [[design]]
//! name = "suspension.fl.top_mount.x"
//! also = ["suspension.fr.top_mount.x"]   # the same value on the right: a symmetric design
//! # also_any_unit = false                # linking variables of different unit dimensions needs true
//! min = "-40 mm"
//! max = "10 mm"
//! [[design]]
//! name = "suspension.fl.lca_outer.y"
//! also_mirror = ["suspension.fr.lca_outer.y"]  # the value negated: a lateral coordinate's mirror image
//! min = "670 mm"
//! max = "690 mm"
//! [[uncertain]]                       # a tolerance on a design value: no mean
//! name = "suspension.fl.top_mount.x"
//! normal = { sd = "1 mm" }
//! # truncate = false                  # true: draw the law within the variable's declared range
//! [[load_case]]
//! name = "ride"
//! manoeuvre = "straight_rough_road"
//! stop_time = 5
//! # step = 0.01                       # default: one step when every term reads only "final", else 0.01 s
//! # tolerance = 5e-5                  # for fmi2SetupExperiment (the default)
//! set = { "road.class" = "C" }
//! # input = "measured/step.csv"      # a table of the FMU's Real inputs (time, then one column each)
//! [[objective]]
//! load_case = "ride"
//! output = "ride.sprung_accel_rms"
//! reduce = "final"                    # rms | max | max_abs | min | mean | final | integral | response_time | peak_time | overshoot | gradient | tb
//! # from = 1.0                        # the window the reducer reads, s (default: the whole run)
//! # to = 3.0
//! # reference = "steering.wheel_angle_applied"  # the input signal, for response_time, peak_time, overshoot, tb; the abscissa of a gradient
//! # sideslip = "handling.sideslip"   # the sideslip angle, for tb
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

use fmi::model_description::ModelDescription;
use fmi::variables::{Causality, Variability};
use serde::{Deserialize, Serialize};

use super::StudyError;
use super::reducers::Reducer;
use super::start_value::known;
use super::statistics::Statistic;
use super::units::Quantity;
use crate::sampling::Method;

/// The whole study.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Study {
    /// The FMU (relative to the working directory); a front end may supply a default.
    pub fmu: Option<String>,
    /// A file of start values (relative to the working directory, [`super::starts`]): the product
    /// every run starts from. Its values replace the FMU's start values, so the design and the
    /// uncertainty act on them (an uncertain law without a mean is centred there), and every load
    /// case sets them before its own `set`. Read by [`Study::read_inputs`] into [`Study::inputs`].
    pub vehicle: Option<String>,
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
    /// The files the study names, by path, as text: the load cases' input tables (CSV) and the
    /// vehicle file (TOML); read by [`Study::read_inputs`] (or sent by MPI rank 0), not written in
    /// the study file.
    #[serde(skip)]
    pub inputs: BTreeMap<String, String>,
    /// Uncertain parameters: the product's variation (tolerances, batches).
    #[serde(default)]
    pub uncertain: Vec<Uncertain>,
    /// Noise factors: the test's variation (a road realisation, sensor noise), with the same laws.
    /// Each uncertainty sample runs under `sampling.repeats` noise draws and takes their mean.
    #[serde(default)]
    pub noise: Vec<Uncertain>,
    /// Correlations between uncertain parameters.
    #[serde(default)]
    pub correlation: Vec<Correlation>,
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
    /// Noise draws per uncertainty sample (with `[[noise]]`).
    pub repeats: usize,
    /// Re-estimate the surviving parents on each generation's samples (twice the runs per
    /// generation; see `nsga2::Settings::reestimate_parents`).
    pub reestimate_parents: bool,
}

impl Default for SamplingSection {
    fn default() -> Self {
        SamplingSection {
            method: Method::LatinHypercube,
            samples: 8,
            common_random_numbers: CommonRandomNumbers::Generation,
            validation_samples: 32,
            repeats: 1,
            reestimate_parents: false,
        }
    }
}

/// `[[design]]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// FMU parameter name.
    pub name: String,
    /// Further parameters that take the same value (a left/right symmetric design: the design
    /// variable is one number, set on each).
    #[serde(default)]
    pub also: Vec<String>,
    /// Further parameters that take the value negated: the mirror image of a lateral coordinate
    /// (a name ending in `.y`) in the plane y = 0, as a left/right symmetric design's right corner
    /// takes it. Refused on anything else.
    #[serde(default)]
    pub also_mirror: Vec<String>,
    /// Link `also` variables of another unit dimension (e.g. a stiffness and a mass): refused
    /// unless set, since it is almost surely a mistake.
    #[serde(default)]
    pub also_any_unit: bool,
    /// Lower bound.
    pub min: Quantity,
    /// Upper bound.
    pub max: Quantity,
}

impl Design {
    /// The variables this design sets besides its own: (`also` or `also_mirror`, name, the sign
    /// its value takes there).
    pub fn linked(&self) -> impl Iterator<Item = (&'static str, &String, f64)> {
        let same = self.also.iter().map(|n| ("also", n, 1.0));
        same.chain(self.also_mirror.iter().map(|n| ("also_mirror", n, -1.0)))
    }

    /// Whether `name` is one of the variables this design sets besides its own.
    pub fn sets(&self, name: &String) -> bool {
        self.also.contains(name) || self.also_mirror.contains(name)
    }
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
    /// Every integer of [min, max] equally likely (an Integer or Enumeration variable), or every
    /// item named in `items` (an Enumeration).
    pub discrete_uniform: Option<Discrete>,
    /// Draw the law within the variable's declared range (its conditional law there) instead of
    /// refusing a law that reaches outside it.
    #[serde(default)]
    pub truncate: bool,
}

/// `discrete_uniform = { min = 1, max = 1000 }` or `{ items = ["C", "D"] }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Discrete {
    /// Smallest value.
    pub min: Option<i64>,
    /// Largest value.
    pub max: Option<i64>,
    /// Enumeration items by name.
    pub items: Option<Vec<String>>,
}

/// `[[correlation]]`: the correlation of two uncertain parameters' normal scores (a Gaussian
/// copula, so each keeps its own law).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Correlation {
    /// The two uncertain parameters.
    pub names: Vec<String>,
    /// The coefficient, in (−1, 1).
    pub coefficient: f64,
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
        match (given.as_slice(), &self.discrete_uniform) {
            ([one], None) => Ok(*one),
            _ => Err(StudyError::new(format!(
                "{field}: give exactly one of normal, uniform, lognormal, truncated_normal, discrete_uniform{}",
                if self.discrete_uniform.is_some() {
                    " (discrete_uniform for Integer and Enumeration parameters)"
                } else {
                    ""
                }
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
    /// Communication step, s. Default: a single step over the whole run when every term of the case
    /// reads only its final value (an FMU integrates a long step with its own solver; the
    /// intermediate points would only be discarded), else [`DEFAULT_STEP`].
    pub step: Option<f64>,
    /// Integration tolerance given to `fmi2SetupExperiment`, in [1e-12, 1); default
    /// [`DEFAULT_TOLERANCE`].
    pub tolerance: Option<f64>,
    /// Start values: numbers, unit strings or Enumeration item names.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// An input table (CSV, relative to the working directory): `time`, then one column per Real
    /// input of the FMU, optionally with a unit (`steering.wheel_angle [deg]`); interpolated
    /// linearly and set before every communication step, as `kingpin simulate --input` does. The
    /// way to drive the model with a measured test's inputs.
    pub input: Option<String>,
    /// Wall-clock limit of one run, s: a run past it is a design failure (default
    /// [`LoadCase::default_time_limit`]).
    pub time_limit: Option<f64>,
}

impl LoadCase {
    /// 30 s plus 10 s per simulated second: a thousand times what a real-time-capable FMU needs,
    /// and a bound on a run that hangs.
    pub fn default_time_limit(&self) -> f64 {
        30.0 + 10.0 * self.stop_time
    }
}

/// The communication step of a load case whose terms read a history, s.
pub const DEFAULT_STEP: f64 = 0.01;

/// The integration tolerance of a load case: a robust statistic over a few samples carries a
/// sampling error of order 1 %, so integrating each run to the FMUs' usual 1e-6 buys nothing; the
/// validated front of the default study is as good at 5e-5 as with 1e-6 (docs/optimiser.md).
pub const DEFAULT_TOLERANCE: f64 = 5e-5;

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
    /// Start of the time window the reducer reads, s (default: the start).
    pub from: Option<f64>,
    /// End of the window, s (default: the stop time).
    pub to: Option<f64>,
    /// The reference (input) signal of a step-response reducer.
    pub reference: Option<String>,
    /// The sideslip angle signal the TB value reads.
    pub sideslip: Option<String>,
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
    /// Start of the time window the reducer reads, s (default: the start).
    pub from: Option<f64>,
    /// End of the window, s (default: the stop time).
    pub to: Option<f64>,
    /// The reference (input) signal of a step-response reducer.
    pub reference: Option<String>,
    /// The sideslip angle signal the TB value reads.
    pub sideslip: Option<String>,
    /// Statistic over samples.
    pub statistic: Statistic,
    /// Upper limit.
    pub max: Option<f64>,
    /// Lower limit.
    pub min: Option<f64>,
}

/// Sizes a study may have. They bound memory (every evaluation is kept, and checkpointed, for
/// `evaluations.csv`: about 200 bytes each) and time; a larger study is refused before it starts.
pub mod limits {
    /// Evaluated designs in all (population × generations): about 200 MB of checkpoint.
    pub const EVALUATIONS: usize = 1_000_000;
    /// Samples per design, in the optimisation or the validation.
    pub const SAMPLES: usize = 100_000;
    /// FMU runs in all (evaluations × samples × load cases).
    pub const RUNS: f64 = 1e10;
    /// Communication steps of one run.
    pub const STEPS: f64 = 1e7;
    /// Characters of a name shown in a message.
    pub const NAME: usize = 80;
    /// Bytes of one load case's input table (a million rows of a dozen columns).
    pub const INPUT_BYTES: u64 = 64 << 20;
    /// Bytes of a vehicle file of start values (a car is a few hundred lines).
    pub const VEHICLE_BYTES: u64 = 1 << 20;
    /// Bytes of a study file (a long one is a few KiB).
    pub const STUDY_BYTES: u64 = 4 << 20;
    /// Bytes of a checkpoint: [`EVALUATIONS`] of about 400 bytes each, and the population.
    pub const CHECKPOINT_BYTES: u64 = 1 << 30;
    /// Bytes of a results folder's `evaluations.csv`: [`EVALUATIONS`] rows of about 200 bytes.
    pub const EVALUATIONS_BYTES: u64 = 256 << 20;
    /// Bytes of a results folder's `pareto.csv` (one row per front design).
    pub const PARETO_BYTES: u64 = 64 << 20;
    /// Bytes of a results folder's `summary.json` or `sensitivity.csv`.
    pub const SUMMARY_BYTES: u64 = 16 << 20;
    /// Noise draws per uncertainty sample (`sampling.repeats`).
    pub const REPEATS: usize = 64;
    /// The largest share of an uncertain law's draws that may fall outside its variable's declared
    /// range (each such draw would fail its runs): a normal law 4.9 sd from the nearer bound.
    pub const LAW_OUTSIDE: f64 = 1e-6;
    /// The tightest integration tolerance a load case may ask for: the finest an FMU built by the
    /// fmi crate accepts (a double's 1e-16 relative precision over 10⁵–10⁶ steps).
    pub const TOLERANCE: f64 = fmi::export::instance::FINEST_TOLERANCE;
}

/// `name` for a message, cut to [`limits::NAME`] characters.
pub(super) fn shown(name: &str) -> String {
    if name.chars().count() <= limits::NAME {
        name.to_string()
    } else {
        format!("{}…", name.chars().take(limits::NAME).collect::<String>())
    }
}

/// `value` is finite and `ok`, else a refusal saying it is not `what`.
pub(super) fn finite(field: &str, value: f64, what: &str, ok: bool) -> Result<(), StudyError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(StudyError::new(format!(
            "{field}: {} is not {what}",
            short(value)
        )))
    }
}

/// `x` in short form for a message: as Rust prints it, or in exponent form when that is longer
/// than 12 characters (1e-300, not 300 digits).
pub fn short(x: f64) -> String {
    let plain = format!("{x}");
    if plain.len() > 12 {
        format!("{x:e}")
    } else {
        plain
    }
}

/// The values a `discrete_uniform` law draws from, checked against the variable: every integer of
/// [min, max] within an Integer's range or an Enumeration's item values, or the named items.
pub fn discrete_values(
    md: &ModelDescription,
    field: &str,
    name: &str,
    d: &Discrete,
) -> Result<Vec<i32>, StudyError> {
    let fail = |m: String| Err(StudyError::new(m));
    let v = known(md, &format!("{field}.name"), name)?;
    if v.causality != Causality::Parameter || v.variability == Variability::Constant {
        return fail(format!(
            "{field}: \"{}\" has causality {:?}; it must be a parameter",
            shown(name),
            v.causality
        ));
    }
    let items = md.enumeration_items(v);
    match (d.min, d.max, &d.items, v.variable_type()) {
        (None, None, Some(names), Some(fmi::model_description::VariableType::Enumeration)) => {
            if names.is_empty() {
                return fail(format!("{field}.discrete_uniform.items: empty"));
            }
            names
                .iter()
                .map(|item| {
                    md.enumeration_value(name, item).map_err(|e| {
                        StudyError::new(format!("{field}.discrete_uniform.items: {e}"))
                    })
                })
                .collect()
        }
        (Some(lo), Some(hi), None, Some(kind)) => {
            if lo > hi {
                return fail(format!(
                    "{field}.discrete_uniform: min {lo} is above max {hi}"
                ));
            }
            let (vmin, vmax) = match (kind, &v.integer, &items) {
                (fmi::model_description::VariableType::Integer, Some(int), _) => (
                    int.min.map_or(i64::from(i32::MIN), i64::from),
                    int.max.map_or(i64::from(i32::MAX), i64::from),
                ),
                (fmi::model_description::VariableType::Enumeration, _, Some(items)) => (
                    items.iter().map(|i| i64::from(i.value)).min().unwrap_or(0),
                    items.iter().map(|i| i64::from(i.value)).max().unwrap_or(0),
                ),
                _ => {
                    return fail(format!(
                        "{field}: \"{}\" is {:?}; discrete_uniform draws Integer and Enumeration parameters",
                        shown(name),
                        kind
                    ));
                }
            };
            if lo < vmin || hi > vmax {
                return fail(format!(
                    "{field}.discrete_uniform: [{lo}, {hi}] is outside the variable's range [{vmin}, {vmax}]"
                ));
            }
            if hi - lo > 1 << 24 {
                return fail(format!(
                    "{field}.discrete_uniform: [{lo}, {hi}] has more than 2^24 values"
                ));
            }
            let values: Vec<i32> = (lo..=hi).filter_map(|x| i32::try_from(x).ok()).collect();
            match &items {
                Some(items) if values.iter().any(|x| !items.iter().any(|i| i.value == *x)) => {
                    fail(format!(
                        "{field}.discrete_uniform: [{lo}, {hi}] includes values that are not items of the enumeration; name them with items = [...]"
                    ))
                }
                _ => Ok(values),
            }
        }
        _ => fail(format!(
            "{field}.discrete_uniform: give min and max (Integer or Enumeration values), or items = [...] (Enumeration item names)"
        )),
    }
}

/// The lower Cholesky factor of the uncertain parameters' correlation matrix (the identity where
/// none is given), or `None` without correlations; each `[[correlation]]` is checked: two distinct
/// uncertain parameters, a coefficient in (−1, 1), no pair twice, and the whole set positive
/// definite.
pub fn correlation_factor(study: &Study) -> Result<Option<nalgebra::DMatrix<f64>>, StudyError> {
    if study.correlation.is_empty() {
        return Ok(None);
    }
    let fail = |m: String| Err(StudyError::new(m));
    let n = study.uncertain.len();
    let mut r = nalgebra::DMatrix::<f64>::identity(n, n);
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    for (k, c) in study.correlation.iter().enumerate() {
        let field = format!("correlation[{k}]");
        let [a, b] = c.names.as_slice() else {
            return fail(format!(
                "{field}.names: give two uncertain parameters, not {}",
                c.names.len()
            ));
        };
        let index = |name: &String| {
            study
                .uncertain
                .iter()
                .position(|u| &u.name == name)
                .ok_or_else(|| {
                    StudyError::new(format!(
                        "{field}.names: \"{}\" is not an uncertain parameter of the study",
                        shown(name)
                    ))
                })
        };
        let (i, j) = (index(a)?, index(b)?);
        if i == j {
            return fail(format!("{field}.names: \"{}\" twice", shown(a)));
        }
        finite(
            &format!("{field}.coefficient"),
            c.coefficient,
            "a correlation coefficient in (-1, 1)",
            c.coefficient.abs() < 1.0,
        )?;
        let key = (i.min(j), i.max(j));
        if pairs.contains(&key) {
            return fail(format!("{field}: the pair ({a}, {b}) is listed twice"));
        }
        pairs.push(key);
        r[(i, j)] = c.coefficient;
        r[(j, i)] = c.coefficient;
    }
    // Cholesky on growing leading blocks: the first block that fails names the pair that breaks it.
    for size in 2..=n {
        if r.view((0, 0), (size, size))
            .into_owned()
            .cholesky()
            .is_none()
        {
            let last = size - 1;
            let (k, c) = study
                .correlation
                .iter()
                .enumerate()
                .rev()
                .find(|(_, c)| c.names.iter().any(|x| x == &study.uncertain[last].name))
                .unwrap_or((0, &study.correlation[0]));
            return fail(format!(
                "correlation[{k}] ({}, {}) = {}: with the other coefficients the correlation matrix is not positive definite (no joint distribution has these correlations)",
                c.names[0], c.names[1], c.coefficient
            ));
        }
    }
    Ok(r.cholesky().map(|c| c.l()))
}

/// A TOML file of the study conventions read into `T`; a refusal names the line and column and
/// quotes the line (at most 80 characters of it), with the parser's reason.
pub fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    origin: &str,
) -> Result<T, StudyError> {
    toml::from_str(text).map_err(|e: toml::de::Error| {
        // The parser's own rendering quotes the offending line, which may be megabytes long:
        // keep its reason whole and quote at most 80 characters of the line instead.
        let reason = e.message().trim();
        let Some(span) = e.span() else {
            return StudyError::new(format!("{origin}: {reason}"));
        };
        let start = span.start.min(text.len());
        let before = text.get(..start).unwrap_or("");
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        let rest = &text[line_start..];
        let quoted = rest.lines().next().unwrap_or("");
        let shown: String = quoted.chars().take(80).collect();
        let more = if quoted.chars().count() > 80 {
            " …"
        } else {
            ""
        };
        StudyError::new(format!(
            "{origin}: line {line}, column {column}: {reason} (the line reads: {shown}{more})"
        ))
    })
}

impl Study {
    /// Parse a study; errors name the field (toml reports line and column).
    pub fn parse(text: &str, origin: &str) -> Result<Study, StudyError> {
        parse_toml(text, origin)
    }

    /// Read the input tables the load cases name (at most [`limits::INPUT_BYTES`] each) and the
    /// vehicle file (at most [`limits::VEHICLE_BYTES`]) into [`Study::inputs`].
    pub fn read_inputs(&mut self) -> Result<(), StudyError> {
        if let Some(path) = &self.vehicle {
            let text = fmi::files::read_text(
                std::path::Path::new(path),
                "a vehicle file",
                limits::VEHICLE_BYTES,
            )
            .map_err(|e| StudyError::new(format!("vehicle: {e}")))?;
            self.inputs.insert(path.clone(), text);
        }
        for (i, c) in self.load_case.iter().enumerate() {
            let Some(path) = &c.input else { continue };
            let field = format!("load_case[{i}] ({}).input", shown(&c.name));
            let text = fmi::files::read_text(
                std::path::Path::new(path),
                "an input table",
                limits::INPUT_BYTES,
            )
            .map_err(|e| StudyError::new(format!("{field}: {e}")))?;
            self.inputs.insert(path.clone(), text);
        }
        Ok(())
    }

    /// The vehicle file's start values (none without one), from [`Study::inputs`].
    pub fn starts(&self) -> Result<Vec<(String, toml::Value)>, StudyError> {
        let Some(path) = &self.vehicle else {
            return Ok(Vec::new());
        };
        let text = self
            .inputs
            .get(path)
            .ok_or_else(|| StudyError::new(format!("vehicle: the file {path} was not read")))?;
        super::starts::parse(text, &format!("vehicle ({path})"))
    }

    /// `md` with the vehicle file's start values in place of its own (`md` itself without one).
    pub fn with_starts(&self, md: &ModelDescription) -> Result<ModelDescription, StudyError> {
        let starts = self.starts()?;
        if starts.is_empty() {
            return Ok(md.clone());
        }
        let field = format!("vehicle ({})", self.vehicle.as_deref().unwrap_or(""));
        super::starts::apply(md, &starts, &field)
    }
}
