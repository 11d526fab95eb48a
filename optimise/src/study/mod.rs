//! The robust study over any FMU, in the order its data flows:
//! [`schema`] (the TOML study file as typed data) → [`compile`] (checked against the FMU's
//! modelDescription: value references, SI values, distributions, terms) → [`runner`] (each design on
//! each uncertainty sample and load case, as runs on FMU instances) → [`reducers`] (one number per
//! run and output) → [`statistics`] (one robust number per design and term) → NSGA-II ([`run`], with
//! its checkpoint) → [`report`] (`pareto.csv`, `evaluations.csv`, `summary.json`).

pub mod compile;
pub mod reducers;
pub mod report;
pub mod run;
pub mod runner;
pub mod schema;
pub mod statistics;
pub mod units;

pub use compile::CompiledStudy;
pub use run::{Options, StudyOutcome, optimise};
pub use runner::FmuStudy;
pub use schema::Study;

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
