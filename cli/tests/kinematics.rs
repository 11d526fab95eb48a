//! `kingpin kinematics` end to end: the files it writes, a refused `--set`, a vehicle file as the
//! baseline and refused when it is not a car, and every example study in docs/studies compiling
//! against the FMU's own description.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Command;

#[path = "../../tests/common/mod.rs"]
mod common;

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
        "suspension.fl.tierod_outer.z=0.2984",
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
    // The summary's bump steer is the curves' slope at the design position (the central
    // difference of the 5 mm points, within the curve's h² term), printed as well.
    let (header, summary) = rows(&dir.join("kinematics_summary.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).expect(name);
    let figure = |who: &str, what: &str| -> [f64; 2] {
        let r = summary
            .iter()
            .find(|r| &r[col("car")] == who && &r[col("figure")] == what)
            .expect(what);
        [r[col("fl")].parse().unwrap(), r[col("fr")].parse().unwrap()]
    };
    assert_eq!(summary.len(), 2 * 18);
    let bump = |who: &str| figure(who, "bump steer (toe-in)");
    let slope = |curve: &[(f64, f64)]| 10.0 * (curve[17].0 - curve[15].0);
    for (who, curve) in [("design", &design), ("baseline", &baseline)] {
        assert!(
            (bump(who)[0] - slope(curve)).abs() < 2e-3,
            "{who}: {:?} against {}",
            bump(who),
            slope(curve)
        );
    }
    assert!(
        bump("design")[0] < bump("baseline")[0] - 0.1 && bump("design")[1] == bump("baseline")[1]
    );
    let printed = String::from_utf8_lossy(&run.stdout);
    assert!(
        printed.contains("kinematics at the design position")
            && printed.contains("bump steer (toe-in)")
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn kinematics_refuses_what_is_not_a_real_parameter_in_range_with_exit_2() {
    for (set, says) in [
        (
            "suspension.fl.tierod_outer.q=1",
            "the FMU has no variable \"suspension.fl.tierod_outer.q\"; did you mean suspension.fl.tierod_outer.x",
        ),
        (
            "steering.rack_gain=7",
            "steering.rack_gain: 7 m/rad is outside the variable's range [0.002, 0.03] m/rad (43982.3 mm/rev; the range is [12.5664, 188.496] mm/rev)",
        ),
        (
            "handling.yaw_rate=1",
            "handling.yaw_rate: the variable has causality Output",
        ),
        ("steering.rack_gain", "expected NAME=VALUE"),
        (
            "steering.rack_gain=fast",
            "\"fast\" is not a number with an optional unit",
        ),
        (
            "steering.rack_gain=2 kg",
            "\"kg\" is not a unit of the variable's dimension",
        ),
        (
            "manoeuvre=iso7401_step",
            "the rig reads Real parameters; manoeuvre is Enumeration",
        ),
        ("steering.rack_travel=0.2", "past its toggle"),
        (
            "suspension.fl.lca_rear_bushing.radial_rate=0",
            "suspension.fl.lca_rear_bushing.radial_rate: 0 N/m is outside the variable's range [1000, inf] N/m",
        ),
        (
            "suspension.fr.top_mount_bushing.axial_rate=-5e5",
            "suspension.fr.top_mount_bushing.axial_rate: -500000 N/m is outside the variable's range [1000, inf] N/m (-500 N/mm",
        ),
        ("steering.rack_mount_rate=nan", "NaN is not a number"),
        (
            "suspension.fl.lca_rear_bushing.radial_rate=inf",
            "rigid in both axes",
        ),
    ] {
        let run = kingpin(&["kinematics", "--set", set, "--out", "/nonexistent/never"]);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{set}: {err}");
        assert!(err.contains(says), "{set}: {err}");
    }
}

#[test]
fn kinematics_writes_the_compliance_rig_and_a_softer_bushing_moves_its_own_wheel() {
    let dir = std::env::temp_dir().join(format!("kingpin-compliance-{}", std::process::id()));
    let run = kingpin(&[
        "kinematics",
        "--set",
        "suspension.fl.lca_rear_bushing.axial_rate=250000",
        "--set",
        "suspension.fr.lca_front_bushing.radial_rate=inf",
        "--set",
        "suspension.fr.lca_front_bushing.axial_rate=inf",
        "--out",
        dir.to_str().unwrap(),
    ]);
    let printed = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(
        printed.contains("lateral force compliance steer"),
        "{printed}"
    );
    assert!(dir.join("compliance.svg").exists());
    let (header, records) = rows(&dir.join("compliance.csv"));
    // 13 points of each of five tests, for the design and the baseline.
    assert_eq!(records.len(), 2 * 5 * 13);
    assert!(header.iter().any(|h| h == "top_mount_deflection_fl [mm]"));
    // The compliance matrix: ten readings per car, eighteen loads.
    let (header, matrix) = rows(&dir.join("compliance_matrix.csv"));
    assert_eq!((header.len(), matrix.len()), (2 + 18, 2 * 10));
    assert_eq!(&header[3], "per contact_fy_fl [kN]");
    let (header, gradients) = rows(&dir.join("compliance_gradients.csv"));
    let col = |name: &str| header.iter().position(|h| h == name).expect(name);
    let value = |car: &str, gradient: &str, wheel: &str| -> f64 {
        gradients
            .iter()
            .find(|r| &r[col("car")] == car && &r[col("gradient")] == gradient)
            .map(|r| r[col(wheel)].parse().unwrap())
            .expect(gradient)
    };
    let braking = "longitudinal wheel-centre compliance (braking)";
    // Halving the left rear bushing's axial rate lets the left wheel centre go further back under
    // braking; the rigid right front bushing holds the right one closer.
    let (d_fl, b_fl) = (
        value("design", braking, "fl"),
        value("baseline", braking, "fl"),
    );
    let (d_fr, b_fr) = (
        value("design", braking, "fr"),
        value("baseline", braking, "fr"),
    );
    assert!(b_fl < 0.0 && (b_fl - b_fr).abs() < 1e-9, "{b_fl} {b_fr}");
    assert!(d_fl < 1.05 * b_fl, "{d_fl} against {b_fl}");
    assert!(d_fr > 0.8 * b_fr, "{d_fr} against {b_fr}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A scratch folder for one test.
fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-vehicle-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    dir
}

#[test]
fn a_vehicle_file_is_the_baseline_and_the_design_s_start() {
    let dir = scratch("file");
    let car = dir.join("car.toml");
    // One value as a dotted key, one in a table: the same car as the two --set values.
    std::fs::write(
        &car,
        "steering.rack_gain = 0.0078\n[suspension.fl.tierod_outer]\nz = 0.2984\n",
    )
    .expect("write");
    let from_file = dir.join("from-file");
    let from_set = dir.join("from-set");
    let a = kingpin(&[
        "kinematics",
        "--vehicle",
        car.to_str().unwrap(),
        "--out",
        from_file.to_str().unwrap(),
    ]);
    assert!(a.status.success(), "{}", String::from_utf8_lossy(&a.stderr));
    assert!(String::from_utf8_lossy(&a.stdout).contains("car.toml"));
    let b = kingpin(&[
        "kinematics",
        "--set",
        "steering.rack_gain=0.0078",
        "--set",
        "suspension.fl.tierod_outer.z=0.2984",
        "--out",
        from_set.to_str().unwrap(),
    ]);
    assert!(b.status.success(), "{}", String::from_utf8_lossy(&b.stderr));
    let (header, file_rows) = rows(&from_file.join("kinematics.csv"));
    let (_, set_rows) = rows(&from_set.join("kinematics.csv"));
    let car_col = header.iter().position(|h| h == "car").unwrap();
    let pick = |rows: &[csv::StringRecord], who: &str| -> Vec<Vec<String>> {
        rows.iter()
            .filter(|r| &r[car_col] == who)
            .map(|r| r.iter().skip(1).map(str::to_string).collect())
            .collect()
    };
    // The file's car is the baseline, and with no --set also the design: both equal the design
    // given by --set, cell for cell.
    assert_eq!(pick(&file_rows, "baseline"), pick(&set_rows, "design"));
    assert_eq!(pick(&file_rows, "design"), pick(&set_rows, "design"));
    assert_ne!(pick(&set_rows, "baseline"), pick(&set_rows, "design"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn simulate_takes_a_vehicle_file_as_its_start_values_before_set() {
    let dir = scratch("simulate");
    let car = dir.join("car.toml");
    std::fs::write(
        &car,
        "manoeuvre = \"iso7401_step\"\nroad.seed = 7\n[vehicle]\nspeed = 22.0\nmass = 1150\n",
    )
    .expect("write");
    let fmu = common::fmu_path();
    let run = |extra: &[&str], out: &str| {
        let out = dir.join(out);
        let mut args = vec!["simulate", fmu.to_str().unwrap()];
        args.extend_from_slice(extra);
        args.extend(["--stop-time", "2", "--out", out.to_str().unwrap()]);
        let r = kingpin(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        std::fs::read_to_string(out).expect("csv")
    };
    let by_file = run(
        &[
            "--vehicle",
            car.to_str().unwrap(),
            "--set",
            "vehicle.speed=25",
        ],
        "a.csv",
    );
    let by_set = run(
        &[
            "--set",
            "manoeuvre=iso7401_step",
            "--set",
            "road.seed=7",
            "--set",
            "vehicle.mass=1150",
            "--set",
            "vehicle.speed=25",
        ],
        "b.csv",
    );
    assert_eq!(
        by_file, by_set,
        "--set after the file wins, and the file's values hold"
    );
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "vehicle.mass = 1e9\n").expect("write");
    let refused = kingpin(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--vehicle",
        bad.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{err}");
    assert!(err.contains("vehicle.mass"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_vehicle_file_that_is_not_a_car_is_refused_by_name_with_exit_2() {
    let dir = scratch("bad");
    let huge = "a = 1\n".repeat(200_000);
    for (i, (text, says)) in [
        (
            "suspension.fl.tierod_outer.q = 1.0",
            "the FMU has no variable \"suspension.fl.tierod_outer.q\"; did you mean suspension.fl.tierod_outer.x",
        ),
        (
            "steering.rack_gain = 7.0",
            "steering.rack_gain: 7 m/rad is outside the variable's range [0.002, 0.03] m/rad (43982.3 mm/rev; the range is [12.5664, 188.496] mm/rev)",
        ),
        (
            "manoeuvre = \"iso7401_step\"",
            "the rig reads Real parameters; manoeuvre is Enumeration",
        ),
        ("steering.rack_gain = [1, 2]", "steering.rack_gain is array"),
        (
            "steering.rack_gain = \"fast",
            "not a TOML file of start values",
        ),
        (
            "steering.rack_gain = 0.007\nsteering.rack_gain = 0.008",
            "not a TOML file of start values",
        ),
        ("", "holds no start values"),
        (huge.as_str(), "may have at most"),
    ]
    .into_iter()
    .enumerate()
    {
        let car = dir.join(format!("car{i}.toml"));
        std::fs::write(&car, text).expect("write");
        let run = kingpin(&[
            "kinematics",
            "--vehicle",
            car.to_str().unwrap(),
            "--out",
            "/nonexistent/never",
        ]);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{says}: {err}");
        assert!(err.contains(says), "{says}: {err}");
    }
    let missing = kingpin(&["kinematics", "--vehicle", "/nonexistent/car.toml"]);
    assert_eq!(missing.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(&dir);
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
