//! `kingpin compare` on the shipped synthetic test (docs/examples/measured-step.csv: the FMU with
//! stiffer front struts, logged at 50 Hz in display units with sensor noise): it must pick the run
//! with the changed parameter, leave only the noise as its error, agree with a comparison of the
//! same run's CSV, write its table, metrics and overlay, and refuse bad arguments with exit code 2.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/examples/measured-step.csv")
}

fn compare(out: &Path, extra: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .arg("compare")
        .arg(example())
        .arg("--fmu")
        .arg(common::fmu_path())
        .args(["--manoeuvre", "iso7401_step", "--out"])
        .arg(out)
        .args(extra)
        .output()
        .expect("run kingpin compare")
}

/// compare.csv as (simulation, signal) → RMS error.
fn table(out: &Path) -> Vec<(String, String, f64)> {
    let mut reader = csv::Reader::from_path(out.join("compare.csv")).expect("compare.csv");
    reader
        .records()
        .map(|r| {
            let r = r.expect("row");
            (
                r[0].to_string(),
                r[1].to_string(),
                r[3].parse().expect("rms"),
            )
        })
        .collect()
}

#[test]
fn compare_finds_the_run_with_the_changed_parameter() {
    let dir = std::env::temp_dir().join(format!("kingpin-compare-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = compare(
        &dir.join("out"),
        &[
            "--variant",
            "nominal",
            "--variant",
            "softer: suspension.fl.strut_stiffness=22000, suspension.fr.strut_stiffness=22000",
            "--variant",
            "stiffer: suspension.fl.strut_stiffness=40000, suspension.fr.strut_stiffness=40000",
        ],
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("best match: stiffer"), "{stdout}");
    assert!(
        stdout.contains("every run steered with the test's amplitude"),
        "{stdout}"
    );
    assert!(
        stdout.contains("yaw_rate.peak_time"),
        "the ISO 7401 metrics: {stdout}"
    );
    let rows = table(&dir.join("out"));
    assert_eq!(rows.len(), 3 * 5, "three runs, five signals: {rows:?}");
    let rms = |run: &str, signal: &str| {
        rows.iter()
            .find(|(r, s, _)| r == run && s == signal)
            .map(|r| r.2)
            .unwrap_or_else(|| panic!("no {run} {signal}"))
    };
    // The right run leaves the sensor noise the example was made with (0.03 deg on roll); the
    // others carry the change as well, about ten times as much.
    let noise = 0.03f64.to_radians();
    let right = rms("stiffer", "handling.roll_angle");
    assert!(
        (right / noise - 1.0).abs() < 0.25,
        "{right} vs noise {noise}"
    );
    assert!(rms("nominal", "handling.roll_angle") > 5.0 * right);
    // One steering input for every run, the test's: each run's steering error is the sensor
    // noise (0.2 deg), not the difference between two cars' steady-turn angles.
    let steering_noise = 0.2f64.to_radians();
    for run in ["nominal", "softer", "stiffer"] {
        let e = rms(run, "steering.wheel_angle_applied");
        assert!(
            (e / steering_noise - 1.0).abs() < 0.25,
            "{run}: steering error {e} against the noise {steering_noise}"
        );
    }
    assert!(rms("softer", "handling.roll_angle") > rms("nominal", "handling.roll_angle"));
    let svg = std::fs::read_to_string(dir.join("out/compare.svg")).expect("overlay");
    assert!(svg.contains("handling.roll_angle") && svg.contains("stiffer"));
    let metrics: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("out/metrics.json")).expect("metrics"),
    )
    .expect("JSON");
    assert_eq!(metrics["ranking"][0]["simulation"], "stiffer");
    assert!(metrics["measured"]["yaw_rate"]["steady"].as_f64().unwrap() > 0.1);

    // The same nominal run as a CSV from `kingpin simulate`, steered with the test's amplitude
    // worked out here from the example (the mean over the samples within 10 % of the largest
    // angle): the same errors.
    let mut reader = csv::Reader::from_path(example()).expect("example");
    let angles: Vec<f64> = reader
        .records()
        .map(|r| {
            r.expect("row")[1]
                .parse::<f64>()
                .expect("angle")
                .to_radians()
        })
        .collect();
    let largest = angles.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let held: Vec<f64> = angles
        .into_iter()
        .filter(|a| a.abs() >= 0.9 * largest)
        .collect();
    let amplitude = held.iter().sum::<f64>() / held.len() as f64;
    let csv = dir.join("nominal.csv");
    let sim = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .arg("simulate")
        .arg(common::fmu_path())
        .args(["--manoeuvre", "iso7401_step", "--set"])
        .arg(format!("manoeuvre.steering_amplitude={amplitude}"))
        .arg("--out")
        .arg(&csv)
        .output()
        .expect("simulate");
    assert!(sim.status.success());
    let out = compare(&dir.join("csv"), &["--simulated", csv.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows = table(&dir.join("csv"));
    assert!(!rows.is_empty(), "compare wrote no rows");
    for (_, signal, value) in rows {
        let run = rms("nominal", &signal);
        assert!(
            (value / run - 1.0).abs() < 1e-6,
            "{signal}: {value} vs {run}"
        );
    }
}

#[test]
fn compare_refuses_bad_arguments() {
    let dir = std::env::temp_dir().join(format!("kingpin-compare-bad-{}", std::process::id()));
    let missing = dir.join("missing.csv");
    for (args, says) in [
        (vec!["--signals", "handling.yaw"], "no such column"),
        (
            vec!["--variant", "x: suspension.fl.strut_stiffness"],
            "NAME=VALUE",
        ),
        (vec!["--variant", "x: vehicle.mas=3"], "vehicle.mas"),
        (vec!["--variant", "a", "--variant", "a"], "labelled \"a\""),
        (vec!["--offset", "nan"], "--offset"),
        (
            vec!["--simulated", missing.to_str().unwrap()],
            "missing.csv",
        ),
    ] {
        let out = compare(&dir.join("out"), &args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
