//! `kingpin kinematics` end to end: the files it writes, a refused `--set`, and every example study
//! in docs/studies compiling against the FMU's own description.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Command;

fn kingpin(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args)
        .output()
        .expect("run kingpin")
}

fn rows(path: &std::path::Path) -> (csv::StringRecord, Vec<csv::StringRecord>) {
    let mut reader = csv::Reader::from_path(path).expect("kinematics.csv");
    let header = reader.headers().expect("header").clone();
    (
        header,
        reader.records().map(|r| r.expect("record")).collect(),
    )
}

#[test]
fn kinematics_writes_the_rig_curves_of_a_design_against_the_baseline() {
    let dir = std::env::temp_dir().join(format!("kingpin-kinematics-{}", std::process::id()));
    let out = dir.to_str().unwrap();
    let run = kingpin(&[
        "kinematics",
        "--set",
        "suspension.fl.tie_rod_outer_z=0.0934",
        "--out",
        out,
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(dir.join("kinematics.svg").exists());
    let (header, records) = rows(&dir.join("kinematics.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).expect(name);
    let (car, test, toe_fl, toe_fr) = (
        col("car"),
        col("test"),
        col("toe_fl [deg]"),
        col("toe_fr [deg]"),
    );
    // 33 points of travel, 33 of roll and 41 of steer, for the design and the baseline.
    assert_eq!(records.len(), 2 * (33 + 33 + 41));
    let travel = |who: &str| -> Vec<(f64, f64)> {
        records
            .iter()
            .filter(|r| &r[car] == who && &r[test] == "parallel_travel")
            .map(|r| (r[toe_fl].parse().unwrap(), r[toe_fr].parse().unwrap()))
            .collect()
    };
    let (design, baseline) = (travel("design"), travel("baseline"));
    // The baseline is symmetric; the design's raised left steering arm changes the left toe curve
    // only (toe-out in bump: a lower toe-in at +80 mm).
    for (d, b) in design.iter().zip(&baseline) {
        assert!((b.0 - b.1).abs() < 1e-9);
        assert!((d.1 - b.1).abs() < 1e-12);
    }
    assert!(
        design[32].0 < baseline[32].0 - 0.05,
        "{:?} vs {:?}",
        design[32],
        baseline[32]
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn kinematics_refuses_what_is_not_a_real_parameter_in_range_with_exit_2() {
    for (set, says) in [
        (
            "suspension.fl.tie_rod_outer_q=1",
            "suspension.fl.tie_rod_outer_q is not a variable",
        ),
        (
            "steering.rack_gain=7",
            "steering.rack_gain = 7 lies outside its range",
        ),
        (
            "handling.yaw_rate=1",
            "handling.yaw_rate is not a parameter",
        ),
        ("steering.rack_gain", "expected NAME=VALUE"),
        ("steering.rack_gain=fast", "is not a number"),
        ("steering.rack_travel=0.2", "past its toggle"),
    ] {
        let run = kingpin(&["kinematics", "--set", set, "--out", "/nonexistent/never"]);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{set}: {err}");
        assert!(err.contains(says), "{set}: {err}");
    }
}

#[test]
fn every_example_study_compiles_against_the_fmu() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/studies");
    let md = fmi::model_description::from_info(&kingpin::fmu::model_info(), "2026-01-01T00:00:00Z");
    let mut seen = 0;
    for entry in std::fs::read_dir(dir).expect("docs/studies") {
        let path = entry.expect("entry").path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("study");
        let name = path.display().to_string();
        let parsed =
            optimise::study::Study::parse(&text, &name).unwrap_or_else(|e| panic!("{name}: {e}"));
        optimise::study::CompiledStudy::new(&parsed, &md).unwrap_or_else(|e| panic!("{name}: {e}"));
        seen += 1;
    }
    assert!(seen >= 4, "{seen} studies");
}
