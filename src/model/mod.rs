//! The vehicle model as plain Rust: parameter structs, states, derivative functions and outputs. No
//! FMI types live here; `crate::fmu` maps FMU variables onto these.

pub mod kingpin;
pub mod linear_handling;
pub mod logan;
pub mod macpherson;
pub mod manoeuvres;
pub mod quarter_car;
pub mod road;
pub mod steering;
pub mod tyre;
pub mod vehicle;
