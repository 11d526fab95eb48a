//! The vehicle model as plain Rust: parameter structs, states, derivative functions and outputs. No
//! FMI types live here; `crate::fmu` maps FMU variables onto these.

pub mod comfort;
pub mod hardpoints;
pub mod kinematics;
pub mod kingpin;
pub mod linear_handling;
pub mod logan;
pub mod macpherson;
pub mod manoeuvres;
pub mod quarter_car;
pub mod ride_spectrum;
pub mod road;
pub mod solver;
pub mod steering;
pub mod tie_rod;
pub mod twist_beam;
pub mod tyre;
pub mod vehicle;

/// A parameter set the model cannot run with; the message names the parameters and their values.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ParameterError(pub String);
