//! Export side: turn a [`Model`] into the 34 FMI 2.0 Co-Simulation C functions.
//!
//! A model implements [`Model`] and calls [`export_fmu!`](crate::export_fmu) once in its cdylib. All
//! argument checks, the state machine, logging, FMU states and panic containment live here.

pub mod entry;
pub mod instance;
pub mod logging;
mod macros;
pub mod model;
pub mod resource_uri;
pub mod state_codec;
pub mod state_machine;

pub use model::{Model, StepFailure, Store, sub_steps};
