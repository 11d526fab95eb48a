//! `fmi` — generic FMI 2.0 Co-Simulation support, with no knowledge of any particular model:
//!
//! - [`types`]: the C ABI types;
//! - [`variables`]: the variable table a model declares once ([`variables::ModelInfo`]);
//! - [`export`]: the [`export::Model`] trait and the [`export_fmu!`] macro that emit all 34 `fmi2*`
//!   symbols with the §4.2.4 state machine, argument checks, logging, FMU states and panic containment;
//! - [`model_description`]: modelDescription.xml types with a writer and a reader;
//! - [`documentation`]: the generated `documentation/index.html`;
//! - [`package`]: the `.fmu` packager;
//! - [`import`]: load any FMI 2.0 CS `.fmu` and drive it through a safe API;
//! - [`files`]: bounded, non-blocking reads of the files a user hands in.

pub mod documentation;
pub mod export;
pub mod files;
pub mod guid;
pub mod import;
pub mod model_description;
pub mod package;
pub mod types;
pub mod variables;
