//! Export side: turn a [`Model`] into the 34 FMI 2.0 and the 75 FMI 3.0 Co-Simulation C functions,
//! all exported by the same library (which standard an importer uses is chosen by the
//! modelDescription it reads; both drive the same [`instance::Instance`]).
//!
//! A model implements [`Model`] and calls [`export_fmu!`](crate::export_fmu) once in its cdylib. All
//! argument checks, the state machine, logging, FMU states and panic containment live here.

pub mod entry;
pub mod entry3;
pub(crate) mod fmu_state;
pub(crate) mod guard;
pub mod instance;
pub mod logging;
mod macros;
pub mod model;
pub mod resource_uri;
pub mod state_codec;
pub mod state_machine;
pub mod state_machine3;

pub use model::{Model, StepFailure, Store, sub_steps};
