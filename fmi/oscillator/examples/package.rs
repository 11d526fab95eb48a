//! Write the oscillator FMU (FMI 2.0) to the path given, for tests outside cargo (the Python
//! suite's check of `kingpin calibrate` against scipy on the same FMU in FMPy):
//! `cargo run --release -p fmi-oscillator --example package -- target/fmu/oscillator.fmu`.

use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(out) = std::env::args_os().nth(1) else {
        eprintln!("usage: package OUT.fmu");
        return ExitCode::from(2);
    };
    let made = oscillator::fmu().and_then(|fmu| {
        std::fs::copy(&fmu, &out)
            .map(|_| ())
            .map_err(|e| format!("cannot write {}: {e}", out.to_string_lossy()))
    });
    match made {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package: {e}");
            ExitCode::from(2)
        }
    }
}
