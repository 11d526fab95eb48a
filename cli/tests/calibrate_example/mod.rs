//! The calibration example as the `calibrate*` tests use it: the true car, its noise-free runs, the
//! example's tables read and written, and `kingpin` run on them.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// The car the example's tests were made from (scripts/make-calibration-example), by parameter.
pub const TRUTH: [(&str, f64); 4] = [
    ("tyre.fl.cornering_stiffness", 52000.0),
    ("suspension.fl.strut_damping", 2600.0),
    ("steering.friction", 2.0),
    ("suspension.fl.tierod_outer.z", 0.3004),
];

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

pub fn kingpin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .current_dir(root())
        .args(args)
        .output()
        .expect("run kingpin")
}

pub fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into()
}

/// `kingpin calibrate STUDY --out OUT`, which must succeed: what it printed.
pub fn calibrate_into(study: &Path, out: &Path) -> String {
    ok(&kingpin(&[
        "calibrate",
        study.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]))
}

pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-calibrate-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The example study with its files replaced by those in `dir` and the FMU under test.
pub fn example_study(dir: &Path) -> String {
    let text =
        std::fs::read_to_string(root().join("docs/examples/calibration/calibrate.toml")).unwrap();
    let fmu = crate::common::fmu_path();
    let replaced = text
        .replace(
            "fmu = \"target/fmu/kingpin.fmu\"",
            &format!("fmu = \"{}\"", fmu.display()),
        )
        .replace("docs/examples/calibration", &dir.display().to_string());
    assert_ne!(replaced, text);
    replaced
}

/// A fresh scratch folder `name` holding the example study on the example's own files, and the
/// study's path.
pub fn example_in(name: &str) -> (PathBuf, PathBuf) {
    let dir = scratch(name);
    let study = dir.join("calibrate.toml");
    std::fs::write(
        &study,
        example_study(&root().join("docs/examples/calibration")),
    )
    .unwrap();
    (dir, study)
}

/// A CSV of `columns` (header, values) with `time` first.
pub fn write_table(path: &Path, header: &[String], rows: &[Vec<String>]) {
    let mut text = header.join(",");
    text.push('\n');
    for r in rows {
        text.push_str(&r.join(","));
        text.push('\n');
    }
    std::fs::write(path, text).unwrap();
}

/// A CSV's header and rows as text.
pub fn read_table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header = reader
        .headers()
        .unwrap()
        .iter()
        .map(str::to_string)
        .collect();
    let rows = reader
        .records()
        .map(|r| r.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

/// The true car's runs, once: the step and the release at 50 Hz, and the rig.
pub struct Truth {
    pub step: (Vec<String>, Vec<Vec<String>>),
    pub release: (Vec<String>, Vec<Vec<String>>),
    pub rig: (Vec<String>, Vec<Vec<String>>),
}

pub fn truth(dir: &Path) -> Truth {
    let mut sets = Vec::new();
    for (name, value) in TRUTH {
        sets.push("--set".to_string());
        sets.push(format!("{name}={value}"));
        if let Some(right) = name
            .strip_prefix("tyre.fl.")
            .map(|n| format!("tyre.fr.{n}"))
            .or_else(|| {
                name.strip_prefix("suspension.fl.")
                    .map(|n| format!("suspension.fr.{n}"))
            })
        {
            sets.push("--set".to_string());
            sets.push(format!("{right}={value}"));
        }
    }
    let fmu = crate::common::fmu_path();
    let run = |manoeuvre: &str, file: &str| {
        let out = dir.join(file);
        let mut args = vec![
            "simulate".to_string(),
            fmu.display().to_string(),
            "--manoeuvre".into(),
            manoeuvre.into(),
            "--step".into(),
            "0.02".into(),
            "--tolerance".into(),
            "1e-9".into(),
            "--out".into(),
            out.display().to_string(),
        ];
        args.extend(sets.iter().cloned());
        if manoeuvre == "iso7401_step" {
            // The steering the example study sets for its step.
            args.extend(["--set".into(), "manoeuvre.steering_amplitude=40 deg".into()]);
        }
        ok(&kingpin(
            &args.iter().map(String::as_str).collect::<Vec<_>>(),
        ));
        read_table(&out)
    };
    let step = run("iso7401_step", "truth-step.csv");
    let release = run("steering_release", "truth-release.csv");
    let rig_dir = dir.join("rig");
    let mut args = vec![
        "kinematics".to_string(),
        "--out".into(),
        rig_dir.display().to_string(),
    ];
    args.extend(sets.iter().cloned());
    ok(&kingpin(
        &args.iter().map(String::as_str).collect::<Vec<_>>(),
    ));
    let rig = read_table(&rig_dir.join("kinematics.csv"));
    Truth { step, release, rig }
}

pub fn calibration(out: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("calibration.json")).unwrap()).unwrap()
}
