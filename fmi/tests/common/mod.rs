//! Helpers of the `fmi` tests: the oscillator test FMU, a started instance, and running one test in
//! a child process (so that a crash fails the test instead of killing the runner).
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
    inst.setup_experiment(0.0, None).expect("setup");
    for (n, v) in reals {
        inst.set_real_by_name(n, *v).expect("set start value");
    }
    inst.set_integer(&[oscillator::EXCITATION], &[excitation])
        .expect("set excitation");
    inst.enter_initialization_mode().expect("enter init");
    inst.exit_initialization_mode().expect("exit init");
    inst
}

/// Run the test `name` of this test binary alone in a child process with `env` set, and return what
/// it printed; panics (failing the caller) if the child failed or crashed.
pub fn run_in_child(name: &str, env: &str) -> String {
    let exe = std::env::current_exe().expect("exe");
    let out = std::process::Command::new(exe)
        .args(["--exact", name, "--nocapture", "--test-threads=1"])
        .env(env, "1")
        .output()
        .expect("spawn child");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.status.success(),
        "{name} failed or crashed ({:?}):\n{text}",
        out.status
    );
    text
}
