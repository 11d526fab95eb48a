//! kingpin — a suspension–steering–handling vehicle model exported as an FMI 2.0 Co-Simulation FMU.
//!
//! - [`model`]: the physics in plain Rust (no FMI types);
//! - [`fmu`]: the variable table and the adapter that makes the model an FMU.
//!
//! The test metrics it computes online (the lane-change course) come from the `metrics` crate.
//! Built as a `cdylib`, this crate is `binaries/linux64/kingpin.so`: it exports exactly the 34 FMI 2.0
//! Co-Simulation functions. The `kingpin` command-line tool (package `kingpin-cli`) packages it and
//! drives it through `fmi::import`.

pub mod fmu;
pub mod model;

fmi::export_fmu!(crate::fmu::KingpinFmu);
