//! `--set NAME=VALUE` as every command reads it: a quantity with a unit as study files write it is
//! the same run as its SI number, a typo gets close matches, an output is refused by name, in
//! `simulate`, `compare` and `kinematics` alike.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-set-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Run kingpin's `command` with one `--set` and `rest`, the FMU inserted where the command takes it.
fn kingpin(command: &str, set: &str, rest: &[&str]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg(command);
    match command {
        "simulate" => {
            cmd.arg(common::fmu_path());
        }
        "compare" => {
            cmd.arg(
                Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/examples/measured-step.csv"),
            )
            .arg("--fmu")
            .arg(common::fmu_path())
            .args(["--manoeuvre", "iso7401_step"]);
        }
        _ => {}
    }
    cmd.args(["--set", set]).args(rest).output().unwrap()
}

fn ok(run: &Output) {
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
}

/// The file a command wrote under `dir`, as text.
fn written(dir: &Path, name: &str) -> String {
    std::fs::read_to_string(dir.join(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

#[test]
fn a_quantity_with_a_unit_is_its_si_number_in_every_command() {
    // The factor the study files' unit table gives km/h, so both spell one double.
    let speed = format!("vehicle.speed={}", 80.0 * (1.0 / 3.6));
    let dir = scratch("units");
    for (set, name) in [("vehicle.speed=80 km/h", "unit"), (speed.as_str(), "si")] {
        let csv = dir.join(format!("simulate-{name}.csv"));
        let csv = csv.to_str().unwrap();
        let run = kingpin(
            "simulate",
            set,
            &[
                "--manoeuvre",
                "iso7401_step",
                "--stop-time",
                "0.5",
                "--out",
                csv,
            ],
        );
        ok(&run);
        let out = dir.join(format!("compare-{name}"));
        ok(&kingpin("compare", set, &["--out", out.to_str().unwrap()]));
    }
    let simulated = written(&dir, "simulate-unit.csv");
    assert!(
        simulated.lines().count() > 10,
        "a run of 0.5 s has its rows"
    );
    assert_eq!(simulated, written(&dir, "simulate-si.csv"));
    let compared = written(&dir.join("compare-unit"), "compare.csv");
    assert_eq!(compared, written(&dir.join("compare-si"), "compare.csv"));
    // The speed reached the runs: a different one gives a different comparison.
    let other = dir.join("compare-other");
    ok(&kingpin(
        "compare",
        "vehicle.speed=70 km/h",
        &["--out", other.to_str().unwrap()],
    ));
    assert_ne!(compared, written(&other, "compare.csv"));

    for (set, name) in [
        ("suspension.fl.tierod_outer.z=300 mm", "unit"),
        ("suspension.fl.tierod_outer.z=0.3", "si"),
    ] {
        let out = dir.join(format!("kinematics-{name}"));
        ok(&kingpin(
            "kinematics",
            set,
            &["--out", out.to_str().unwrap()],
        ));
    }
    let rig = written(&dir.join("kinematics-unit"), "kinematics.csv");
    assert_eq!(rig, written(&dir.join("kinematics-si"), "kinematics.csv"));
    // The speed is an input, which the quasi-static rig says it does not read.
    let out = dir.join("kinematics-speed");
    let run = kingpin(
        "kinematics",
        "vehicle.speed=80 km/h",
        &["--out", out.to_str().unwrap()],
    );
    ok(&run);
    assert!(
        String::from_utf8_lossy(&run.stderr)
            .contains("--set vehicle.speed: an input, which the rig does not read")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_typo_an_output_or_a_value_out_of_range_is_refused_by_name_in_every_command() {
    let dir = scratch("refused");
    let out = dir.join("never");
    let out = out.to_str().unwrap();
    for command in ["simulate", "compare", "kinematics"] {
        let refused = |set: &str, says: &str| {
            let run = kingpin(command, set, &["--out", out]);
            let err = String::from_utf8_lossy(&run.stderr);
            assert_eq!(run.status.code(), Some(2), "{command} --set {set}: {err}");
            assert!(err.contains(says), "{command} --set {set}: {err}");
        };
        refused(
            "suspension.fl.strut_stifness=30000",
            "--set suspension.fl.strut_stifness: the FMU has no variable \"suspension.fl.strut_stifness\"; did you mean suspension.fl.strut_stiffness",
        );
        refused(
            "handling.yaw_rate=1",
            "--set handling.yaw_rate: the variable has causality Output",
        );
        // 0.1 meant as degrees is 5.7 deg as a radian: the range says so in degrees.
        refused(
            "suspension.fl.static_toe=0.1",
            "--set suspension.fl.static_toe: 0.1 rad is outside the variable's range [-0.0872665, 0.0872665] rad (5.72958 deg; the range is [-5, 5] deg)",
        );
        refused(
            "suspension.fl.strut_stiffness=30 kN",
            "--set suspension.fl.strut_stiffness: unknown unit \"kN\"",
        );
    }
    assert!(!Path::new(out).exists());
    let _ = std::fs::remove_dir_all(&dir);
}
