//! The vehicle model as plain Rust: parameter structs, states, derivative functions and outputs. No
//! FMI types live here; `crate::fmu` maps FMU variables onto these.

pub mod linear_handling;
pub mod logan;
