//! `metrics` — test metrics computed from time histories, with no model inside: the FMU uses the
//! lane-change course online, `kingpin simulate` reports the metrics of a run, and the optimiser's
//! reducers call the ISO 7401 step metrics on any FMU's outputs.
//!
//! - [`iso7401`]: lateral transient response (step and sine);
//! - [`iso4138`]: steady-state circular driving (understeer and roll gradients);
//! - [`iso3888`]: the double lane-change course and the cone-hit test;
//! - [`returnability`]: the steering-release test;
//! - [`ride`]: ISO 2631-1 Wk-weighted vertical comfort;
//! - [`analysis`]: Welch PSD and zero-crossing frequency estimates;
//! - [`interpolate`]: crossing and peak times between samples.

pub mod analysis;
mod error;
pub mod interpolate;
pub mod iso3888;
pub mod iso4138;
pub mod iso7401;
pub mod returnability;
pub mod ride;

pub use error::MetricError;
