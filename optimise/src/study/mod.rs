//! The robust study over any FMU, in the order its data flows:
//! [`schema`] (the TOML study file as typed data) → `check` (every name, unit, range and size
//! against the FMU's modelDescription, with [`start_value`] for the values a study sets) →
//! [`compile`] (value references, SI values, distributions, terms) → [`runner`] (each design on
//! each uncertainty sample and load case, as runs on FMU instances) → [`reducers`] (one number per
//! run and output) → [`statistics`] (one robust number per design and term) → NSGA-II ([`run`], with
//! its checkpoint) → [`report`] (`pareto.csv`, `evaluations.csv`, `summary.json`).
//!
//! A robust study of any FMU — here the `fmi` crate's mass–spring–damper test FMU: choose stiffness
//! and damping for a fast step response and a small force into the ground, with an uncertain mass.
//!
//! ```
//! use fmi::import::Fmu;
//! use optimise::study::{CompiledStudy, FmuStudy, Options, Study, optimise, report};
//!
//! let fmu_path = oscillator::fmu()?; // builds and packages the test FMU
//! let text = format!(r#"
//!     fmu = "{}"
//!     seed = 3
//!     [nsga2]
//!     population = 12
//!     generations = 5
//!     [sampling]
//!     samples = 4
//!     validation_samples = 8
//!     [[design]]
//!     name = "stiffness"
//!     min = 50
//!     max = 400
//!     [[design]]
//!     name = "damping"
//!     min = 2
//!     max = 40
//!     [[uncertain]]
//!     name = "mass"
//!     normal = {{ mean = 1.0, sd = 0.05 }}
//!     [[load_case]]
//!     name = "step"
//!     stop_time = 3
//!     set = {{ excitation = "step", initial_position = 0, step_time = 0.5 }}
//!     [[objective]]
//!     load_case = "step"
//!     output = "position"
//!     reduce = "response_time"
//!     reference = "applied_force"
//!     statistic = "mean"
//!     [[objective]]
//!     load_case = "step"
//!     output = "transmitted_force"
//!     reduce = "max_abs"
//!     statistic = "mean+3std"
//! "#, fmu_path.display());
//! let study = Study::parse(&text, "the example")?;
//! let fmu = Fmu::load(&fmu_path)?;
//! let compiled = CompiledStudy::new(&study, fmu.model_description())?;
//! let problem = FmuStudy::new(compiled, &fmu, 2)?;
//! let out = std::env::temp_dir().join(format!("optimise-example-{}", std::process::id()));
//! let options = Options { text: &text, out: &out, resume: false };
//! let outcome = optimise(&study, &problem, &options, &mut ())?;
//! report::write(&out, &study, problem.labels(), &outcome, 2, "example")?;
//! assert!(!outcome.front.is_empty());
//! for member in &outcome.front {
//!     // A response time within the 2.5 s after the step, a force of at least the step's 10 N.
//!     let (time, force) = (member.eval.objectives[0], member.eval.objectives[1]);
//!     assert!(time > 0.0 && time < 2.5 && force >= 10.0, "{time} s, {force} N");
//! }
//! assert!(std::fs::read_to_string(out.join("pareto.csv"))?.starts_with("stiffness,damping,"));
//! # std::fs::remove_dir_all(&out)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod case_run;
mod check;
pub mod compile;
pub mod reducers;
pub mod report;
pub mod run;
pub mod runner;
pub mod schema;
pub mod start_value;
pub mod starts;
pub mod statistics;
pub mod units;

pub use compile::CompiledStudy;
pub use run::{Options, StudyOutcome, optimise};
pub use runner::FmuStudy;
pub use schema::{Study, limits};

/// A study field that is wrong: the message names the field, its value and what is allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct StudyError(pub String);

impl StudyError {
    /// An error with this message.
    pub fn new(message: impl Into<String>) -> StudyError {
        StudyError(message.into())
    }
}
