//! `fmi` — generic FMI 2.0 and FMI 3.0 Co-Simulation support, with no knowledge of any particular
//! model:
//!
//! - [`types`], [`types3`]: the C ABI types of each standard;
//! - [`variables`]: the variable table a model declares once ([`variables::ModelInfo`]);
//! - [`export`]: the [`export::Model`] trait and the [`export_fmu!`] macro that emit all 34 `fmi2*`
//!   symbols and the 75 `fmi3*` ones, each standard with its own state machine, with argument checks,
//!   logging, FMU states and panic containment;
//! - [`model_description`]: modelDescription.xml types with a writer and a reader;
//! - [`documentation`]: the generated `documentation/index.html`;
//! - [`package`]: the `.fmu` packager;
//! - [`start_values`]: one product's start values shipped in an FMU's resources;
//! - [`import`]: load any FMI 2.0 or 3.0 CS `.fmu` and drive it through one safe API;
//! - [`files`]: bounded, non-blocking reads of the files a user hands in.

pub mod documentation;
pub mod export;
pub mod files;
pub mod guid;
pub mod import;
pub mod model_description;
pub mod package;
pub mod start_values;
pub mod types;
pub mod types3;
pub mod variables;

/// The FMI standard a description, an FMU or an instance follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    /// FMI 2.0 (the default of everything kingpin builds).
    V2,
    /// FMI 3.0.
    V3,
}

impl FmiVersion {
    /// As `fmiVersion` spells it.
    pub fn number(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }

    /// The folder under `binaries/` of an x86-64 Linux library (FMI 2.0 §2.5, FMI 3.0 §2.5.1.1).
    pub fn linux_binaries(self) -> &'static str {
        match self {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        }
    }
}
