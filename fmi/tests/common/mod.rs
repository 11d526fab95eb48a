//! Helpers of the `fmi` tests: the oscillator test FMU, a started instance, and running one test in
//! a child process ([`child`]).
#![allow(dead_code, clippy::expect_used)]

use fmi::import::{Fmu, Instance};

/// The packaged oscillator FMU, loaded.
pub fn load() -> Fmu {
    let path = oscillator::fmu().expect("build and package the oscillator FMU");
    Fmu::load(&path).expect("load the oscillator FMU")
}

/// Instantiate, set `reals` by name and `excitation`, and initialise at t = 0.
pub fn start(fmu: &Fmu, name: &str, reals: &[(&str, f64)], excitation: i32) -> Instance {
    let mut inst = fmu.instantiate(name, false).expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    for (n, v) in reals {
        inst.set_real_by_name(n, *v).expect("set start value");
    }
    inst.set_integer(&[oscillator::EXCITATION], &[excitation])
        .expect("set excitation");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

mod child;
#[allow(unused_imports)]
pub use child::run_in_child;
