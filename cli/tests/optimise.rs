//! `kingpin optimise` on FMU studies end to end (issue 5 acceptance): study errors name the field and
//! exit with code 2 before any simulation; the same seed gives byte-identical `pareto.csv` with 1 and
//! 2 threads; a design that makes the FMU diverge is recorded infeasible with its reason and the run
//! completes; every output file is written.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod optimise_run;

use common::{SMALL_STUDY as SMALL, study};
use optimise_run::{evaluation_columns, optimise_cmd, run, succeeded};

#[test]
fn bad_studies_fail_before_any_simulation_naming_the_field() {
    for (name, text, needle) in [
        (
            "unknown",
            study(&SMALL.replace("name = \"vehicle.mass\"", "name = \"vehicle.mas\"")),
            "uncertain[1].name: the FMU has no variable \"vehicle.mas\"; did you mean vehicle.mass",
        ),
        (
            "missing",
            study(&SMALL.replace("stop_time = 2.5\n", "")),
            "missing field `stop_time`",
        ),
        (
            "minmax",
            study(&SMALL.replace("min = 1500\nmax = 5000", "min = 5000\nmax = 1500")),
            "design[1] (suspension.fl.strut_damping): min 5000 is not below max 1500",
        ),
        (
            "unit",
            study(&SMALL.replace("\"11 mm\"", "\"11 furlong\"")),
            "unknown unit \"furlong\"",
        ),
        (
            "field",
            study(&format!("{SMALL}\n[extra]\nx = 1\n")),
            "unknown field `extra`",
        ),
    ] {
        let (code, text, out) = run(name, &text, &[]);
        assert_eq!(code, Some(2), "{name}: {text}");
        assert!(
            text.contains(needle),
            "{name}: expected {needle:?} in\n{text}"
        );
        assert!(!out.exists(), "{name}: nothing may be written");
    }
}

#[test]
fn same_seed_same_front_with_one_and_two_threads_and_all_outputs() {
    let text = study(SMALL);
    let (c1, t1, o1) = run("t1", &text, &["--threads", "1"]);
    let (c2, t2, o2) = run("t2", &text, &["--threads", "2"]);
    assert_eq!((c1, c2), (Some(0), Some(0)), "{t1}\n{t2}");
    assert!(t1.contains("seed 7"), "the seed is printed: {t1}");
    let a = std::fs::read(o1.join("pareto.csv")).expect("pareto.csv");
    let b = std::fs::read(o2.join("pareto.csv")).expect("pareto.csv");
    assert!(!a.is_empty());
    assert_eq!(a, b, "byte-identical pareto.csv with 1 and 2 threads");
    for f in [
        "evaluations.csv",
        "summary.json",
        "pareto.svg",
        "convergence.svg",
    ] {
        assert!(
            o1.join(f).metadata().is_ok_and(|m| m.len() > 100),
            "{f} written"
        );
    }
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(o1.join("summary.json")).expect("summary"))
            .expect("json");
    assert_eq!(
        summary["hypervolume_per_generation"]
            .as_array()
            .map(Vec::len),
        Some(3)
    );
    assert!(
        summary["validation"]["front_objectives_validation"]
            .as_array()
            .is_some_and(|v| !v.is_empty())
    );
}

#[test]
fn diverging_designs_are_infeasible_with_their_reason_and_the_run_completes() {
    // A tall car stepped with large steering-wheel angles rolls over for part of this range.
    let text = study(&common::rolling_over_study());
    let (code, out_text, out) = run("diverge", &text, &["--generations", "2"]);
    assert_eq!(code, Some(0), "{out_text}");
    let evaluations = std::fs::read_to_string(out.join("evaluations.csv")).expect("evaluations");
    assert!(
        evaluations.contains("stopped at t ="),
        "a failure reason is recorded:\n{}",
        &evaluations[..evaluations.len().min(2000)]
    );
}

#[test]
fn killed_and_resumed_run_ends_byte_identical_to_an_uninterrupted_one() {
    let text = study(
        &SMALL
            .replace("generations = 3", "generations = 30")
            .replace("samples = 3", "samples = 2"),
    );
    let (code, log, whole) = run("whole", &text, &[]);
    assert_eq!(code, Some(0), "{log}");
    // The same run, killed with SIGKILL once its checkpoint has reached generation 5, then resumed.
    let dir = std::env::temp_dir().join(format!("kingpin-opt-{}-killed", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let file = dir.join("study.toml");
    std::fs::write(&file, &text).expect("study");
    let out = dir.join("out");
    let mut child = optimise_cmd(&file, &out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn");
    common::wait_for_checkpoint(&mut child, &out, 5);
    child.kill().expect("SIGKILL");
    let _ = child.wait();
    assert!(!out.join("pareto.csv").exists(), "killed before the end");
    let resumed = optimise_cmd(&file, &out)
        .arg("--resume")
        .output()
        .expect("resume");
    succeeded(&resumed);
    assert!(String::from_utf8_lossy(&resumed.stdout).contains("resuming after generation"));
    for f in ["pareto.csv", "evaluations.csv"] {
        assert_eq!(
            std::fs::read(out.join(f)).expect(f),
            std::fs::read(whole.join(f)).expect(f),
            "{f} differs after kill and resume"
        );
    }
}

#[test]
fn each_validation_figure_comes_with_its_standard_error() {
    // A mean's bootstrap standard error is sd/√n of its own sample (the validation's sample sd,
    // written beside it): within 10 % for the bootstrap's 3.5 % and the plug-in sd's √((n − 1)/n).
    // summary.json states each member's errors and the agreement in them.
    let text = study(&format!(
        "{}\n[[objective]]\nload_case = \"step\"\noutput = \"handling.yaw_rate\"\nreduce = \"max_abs\"\nstatistic = \"mean\"\n",
        SMALL.replace("validation_samples = 4", "validation_samples = 32")
    ));
    let (code, log, out) = run("errors", &text, &["--generations", "1"]);
    assert_eq!(code, Some(0), "{log}");
    let term = "min step: handling.yaw_rate max_abs mean (rad/s)";
    let mut reader = csv::Reader::from_path(out.join("pareto.csv")).expect("pareto.csv");
    let header = reader.headers().expect("header").clone();
    let at = |label: String| {
        header
            .iter()
            .position(|h| h == label)
            .unwrap_or_else(|| panic!("{label}"))
    };
    let (sd, se) = (
        at(format!("validation: {term}: sample sd")),
        at(format!("validation: {term}: standard error")),
    );
    let mut checked = 0;
    for row in reader.records() {
        let row = row.expect("row");
        let (sd, se): (f64, f64) = (row[sd].parse().unwrap(), row[se].parse().unwrap());
        let textbook = sd / 32f64.sqrt();
        assert!(
            se > 0.0 && (se / textbook - 1.0).abs() < 0.1,
            "{se} against {textbook}"
        );
        checked += 1;
    }
    assert!(checked > 0);
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    let v = &summary["validation"];
    assert_eq!(v["standard_errors"].as_array().map(Vec::len), Some(checked));
    let a = v["agreement"]
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["term"] == term)
        .expect("the mean's agreement");
    assert!(
        a["median_relative_standard_error"]
            .as_f64()
            .is_some_and(|x| x > 0.0),
        "{a}"
    );
    assert!(
        a["median_error_in_standard_errors"]
            .as_f64()
            .is_some_and(|x| x >= 0.0),
        "{a}"
    );
}

/// The study of issue 5's description, as written there (plus the `dlc` load case its constraint
/// names), scaled down for the test with the command-line overrides and smaller samples.
const ISSUE_EXAMPLE: &str = r#"
[nsga2]
population = 48          # plus SBX/PM eta and probabilities
generations = 40

[sampling]
method = "sobol"         # mc | lhs | sobol
samples = 16
common_random_numbers = "generation"
validation_samples = 256

[[design]]
name = "suspension.fl.lca_outer.z"
also = ["suspension.fr.lca_outer.z"]
min = "165 mm"
max = "225 mm"

[[uncertain]]            # a manufacturing tolerance on a design value
name = "suspension.fl.lca_outer.z"
normal = { sd = "1 mm" }

[[uncertain]]
name = "vehicle.mass"
normal = { mean = 1250, sd = 40 }

[[load_case]]
name = "ride"
manoeuvre = "straight_rough_road"
stop_time = 5
set = { "road.class" = "C" }

[[load_case]]
name = "dlc"
manoeuvre = "iso3888_1_double_lane_change"
stop_time = 9

[[objective]]
load_case = "ride"
output = "ride.sprung_accel_rms"
reduce = "final"
statistic = "mean+3std"
sense = "min"

[[constraint]]
load_case = "dlc"
output = "dlc.cones_hit"
reduce = "final"
statistic = { probability_above = 0 }
max = 0.05
"#;

/// A left/right symmetric design on a lateral hardpoint coordinate, with tolerances on hardpoint
/// coordinates of each corner that leave the axis alone.
const MIRRORED: &str = r#"
[nsga2]
population = 4
generations = 2
[sampling]
method = "lhs"
samples = 2
validation_samples = 2
[[design]]
name = "suspension.fl.lca_outer.y"
also_mirror = ["suspension.fr.lca_outer.y"]
min = "660 mm"
max = "700 mm"
[[uncertain]]
name = "suspension.fl.tierod_outer.z"
normal = { sd = "1 mm" }
[[uncertain]]
name = "suspension.fr.tierod_outer.z"
normal = { sd = "1 mm" }
[[load_case]]
name = "still"
manoeuvre = "straight_pull"
stop_time = 0.02
[[objective]]
load_case = "still"
output = "steering.fl.kingpin_inclination"
reduce = "final"
statistic = "mean"
sense = "min"
[[objective]]
load_case = "still"
output = "steering.fr.kingpin_inclination"
reduce = "final"
statistic = "mean"
sense = "max"
"#;

#[test]
fn a_mirrored_lateral_design_sets_the_right_corner_to_its_mirror_image() {
    let (code, log, out) = run("mirrored", &study(MIRRORED), &[]);
    assert_eq!(code, Some(0), "{log}");
    let rows = evaluation_columns(
        &out,
        &[
            "suspension.fl.lca_outer.y",
            "min still: steering.fl.kingpin_inclination final mean (rad)",
            "max still: steering.fr.kingpin_inclination final mean (rad)",
        ],
    );
    assert!(rows.len() >= 4, "{} evaluations", rows.len());
    let mut spread = (f64::INFINITY, f64::NEG_INFINITY);
    for r in &rows {
        // The right ball joint at -y: both axes lean alike, for every design.
        assert!((r[1] - r[2]).abs() < 1e-12, "{r:?}");
        spread = (spread.0.min(r[1]), spread.1.max(r[1]));
    }
    assert!(
        spread.1 - spread.0 > 1e-3,
        "the design moves the axis: {spread:?}"
    );
    // The same study with the mirror written as a plain link is refused, naming it.
    let linked = study(MIRRORED).replace("also_mirror", "also");
    let (code, log, _) = run("linked", &linked, &[]);
    assert_eq!(code, Some(2), "{log}");
    assert!(
        log.contains("design[0] (suspension.fl.lca_outer.y).min, for design[0].also[0] (suspension.fr.lca_outer.y)"),
        "{log}"
    );
}

#[test]
fn the_issue_example_study_runs_with_sobol_sampling() {
    let text = study(
        &ISSUE_EXAMPLE
            .replace("samples = 16", "samples = 4")
            .replace("validation_samples = 256", "validation_samples = 8"),
    );
    let (code, log, out) = run("issue", &text, &["--population", "8", "--generations", "2"]);
    assert_eq!(code, Some(0), "{log}");
    let pareto = std::fs::read_to_string(out.join("pareto.csv")).expect("pareto");
    assert!(
        pareto.lines().next().is_some_and(|h| h.starts_with(
            "suspension.fl.lca_outer.z,suspension.fl.lca_outer.z [mm],min ride: ride.sprung_accel_rms final mean+3std (m/s2)"
        )),
        "{pareto}"
    );
    assert!(pareto.lines().count() >= 2, "a front: {pareto}");
}

#[test]
fn bad_execution_options_are_refused_with_exit_code_2() {
    let text = study(SMALL);
    let (code, log, out) = run("threads0", &text, &["--threads", "0"]);
    assert_eq!(code, Some(2), "{log}");
    assert!(log.contains("--threads"), "{log}");
    assert!(!out.join("checkpoint.json").exists());
    if !cfg!(feature = "mpi") {
        let (code, log, _) = run("nompi", &text, &["--mpi"]);
        assert_eq!(code, Some(2), "{log}");
        assert!(log.contains("--features mpi"), "{log}");
    }
}

/// The uncertainty model on the kingpin FMU's own variables: correlated left and right strut
/// stiffnesses and a road realisation per sample.
const CORRELATED: &str = r#"
[sampling]
method = "lhs"
samples = 4
validation_samples = 4
[nsga2]
population = 8
generations = 1
[[design]]
name = "suspension.fl.strut_damping"
also = ["suspension.fr.strut_damping"]
min = 1500
max = 5000
[[uncertain]]
name = "suspension.fl.strut_stiffness"
normal = { mean = "29.34 kN/m", sd = "2 kN/m" }
[[uncertain]]
name = "suspension.fr.strut_stiffness"
lognormal = { mean = "29.34 kN/m", sd = "7 %" }
[[uncertain]]
name = "road.seed"
discrete_uniform = { min = 1, max = 100000 }
[[correlation]]
names = ["suspension.fl.strut_stiffness", "suspension.fr.strut_stiffness"]
coefficient = 0.8
[[load_case]]
name = "ride"
manoeuvre = "straight_rough_road"
stop_time = 2
[[objective]]
load_case = "ride"
output = "body.heave_acceleration"
reduce = "rms"
from = 1
to = 2
statistic = "mean+3std"
"#;

#[test]
fn correlated_uncertain_parameters_keep_their_laws_and_every_sample_drives_its_own_road() {
    use optimise::sampling::{Method, unit_points};
    let text = study(CORRELATED);
    let parsed = optimise::study::Study::parse(&text, "correlated").expect("parse");
    let md = fmi::model_description::from_info(&kingpin::fmu::model_info(), "2026-01-01T00:00:00Z");
    let compiled = optimise::study::CompiledStudy::new(&parsed, &md).expect("compile");
    let points = unit_points(Method::MonteCarlo, 2000, 3, 5, 9);
    let draws: Vec<Vec<f64>> = points
        .iter()
        .map(|u| {
            compiled
                .uncertain_values(&[3000.0], u)
                .iter()
                .map(|(_, v)| *v)
                .collect()
        })
        .collect();
    let column = |j: usize| draws.iter().map(|d| d[j]).collect::<Vec<f64>>();
    let (fl, fr, seeds) = (column(0), column(1), column(2));
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let sd = |v: &[f64]| {
        let m = mean(v);
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() as f64 - 1.0)).sqrt()
    };
    // The Pearson correlation of the left (normal) and right (lognormal, 7 %) stiffnesses: the
    // copula's 0.8 on the normal scores gives 0.8 × (a factor within 0.2 % of 1 for a 7 % spread),
    // with a sampling error of (1 − ρ²)/√n ≈ 0.008.
    let r = fl
        .iter()
        .zip(&fr)
        .map(|(a, b)| (a - mean(&fl)) * (b - mean(&fr)))
        .sum::<f64>()
        / ((fl.len() as f64 - 1.0) * sd(&fl) * sd(&fr));
    assert!((r - 0.8).abs() < 0.03, "sample correlation {r}");
    // Each keeps its marginal law.
    assert!(
        (mean(&fl) - 29_340.0).abs() < 0.01 * 29_340.0 && (sd(&fl) / 2000.0 - 1.0).abs() < 0.05
    );
    let logs: Vec<f64> = fr.iter().map(|x| x.ln()).collect();
    assert!((sd(&logs) / 0.07 - 1.0).abs() < 0.05, "{}", sd(&logs));
    // The road realisation: integers in range, and the study's own 4 samples of one design all
    // drive different roads.
    assert!(
        seeds
            .iter()
            .all(|s| s.fract() == 0.0 && (1.0..=100_000.0).contains(s))
    );
    let own = unit_points(Method::LatinHypercube, 4, 3, 7, 1);
    let mut seen: Vec<i64> = own
        .iter()
        .map(|u| compiled.uncertain_values(&[3000.0], u)[2].1 as i64)
        .collect();
    seen.sort_unstable();
    seen.dedup();
    assert_eq!(seen.len(), 4, "{seen:?}");
    let heights: Vec<u64> = seen
        .iter()
        .map(|&seed| {
            let mut road = kingpin::model::road::RoadProfile::new(
                kingpin::model::road::class_psd(2),
                seed as u64,
                2.63,
            );
            road.at(50.0).0[0].to_bits()
        })
        .collect();
    let mut distinct = heights.clone();
    distinct.sort_unstable();
    distinct.dedup();
    assert_eq!(distinct.len(), 4, "each seed its own road: {heights:?}");
    // And the study runs, with the windowed objective.
    let (code, log, _) = run("correlated", &text, &[]);
    assert_eq!(code, Some(0), "{log}");
}

#[test]
fn every_column_is_unique_and_each_robust_term_has_its_sample_mean_and_sd() {
    let (code, log, out) = run("moments", &study(SMALL), &["--generations", "2"]);
    assert_eq!(code, Some(0), "{log}");
    let mut reader = csv::Reader::from_path(out.join("pareto.csv")).expect("pareto");
    let header: Vec<String> = reader
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    let mut unique = header.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), header.len(), "{header:?}");
    // The labels say load case, output, reducer, statistic and unit.
    let at = |label: &str| {
        header
            .iter()
            .position(|h| h == label)
            .unwrap_or_else(|| panic!("no column {label} in {header:?}"))
    };
    // The design bounded in mm also appears in mm.
    let (si, mm) = (
        at("suspension.fl.top_mount.x"),
        at("suspension.fl.top_mount.x [mm]"),
    );
    let front: Vec<csv::StringRecord> = csv::Reader::from_path(out.join("pareto.csv"))
        .expect("pareto")
        .records()
        .map(|r| r.expect("row"))
        .collect();
    // Every loop below checks something: the front is not empty.
    assert!(!front.is_empty(), "an empty front");
    for row in &front {
        let v = |i: usize| row[i].parse::<f64>().unwrap_or(f64::NAN);
        assert!((v(mm) - 1000.0 * v(si)).abs() < 1e-9 * v(mm).abs().max(1.0));
    }
    let torque = "max step: steering.wheel_torque final mean+1std (N.m)";
    let response = "min step: handling.yaw_rate response_time mean (s)";
    for prefix in ["", "validation: "] {
        let (value, mean, sd) = (
            at(&format!("{prefix}{torque}")),
            at(&format!("{prefix}{torque}: sample mean")),
            at(&format!("{prefix}{torque}: sample sd")),
        );
        let (r, r_mean) = (
            at(&format!("{prefix}{response}")),
            at(&format!("{prefix}{response}: sample mean")),
        );
        at(&format!(
            "{prefix}step: handling.roll_angle max_abs P(> 0.2) (1): sample sd"
        ));
        for row in &front {
            let v = |i: usize| row[i].parse::<f64>().unwrap_or(f64::NAN);
            // The statistics recomputed from the columns: mean + 1 sd, and the mean itself.
            assert!(
                (v(value) - (v(mean) + v(sd))).abs() <= 1e-12 * v(value).abs().max(1.0),
                "{prefix}: {} vs {} + {}",
                v(value),
                v(mean),
                v(sd)
            );
            assert!(v(sd) > 0.0, "the samples differ");
            assert_eq!(v(r), v(r_mean));
        }
    }
    // evaluations.csv: every member of every generation, the statistic recomputed from its own
    // mean and sd columns; and each front design's moments there are the ones pareto.csv shows.
    let mut log = csv::Reader::from_path(out.join("evaluations.csv")).expect("evaluations");
    let log_header: Vec<String> = log
        .headers()
        .expect("header")
        .iter()
        .map(String::from)
        .collect();
    let col = |label: &str| {
        log_header
            .iter()
            .position(|h| h == label)
            .unwrap_or_else(|| panic!("no column {label} in {log_header:?}"))
    };
    let (value, mean, sd) = (
        col(torque),
        col(&format!("{torque}: sample mean")),
        col(&format!("{torque}: sample sd")),
    );
    let design = col("suspension.fl.top_mount.x");
    let rows: Vec<csv::StringRecord> = log.records().map(|r| r.expect("row")).collect();
    let mut checked = 0;
    for row in &rows {
        if !row[log_header.len() - 1].is_empty() {
            continue; // a failed design has no statistics
        }
        let v = |i: usize| row[i].parse::<f64>().unwrap_or(f64::NAN);
        assert!((v(value) - (v(mean) + v(sd))).abs() <= 1e-12 * v(value).abs().max(1.0));
        checked += 1;
    }
    assert!(checked >= front.len(), "{checked} evaluations checked");
    for row in &front {
        let found = rows.iter().any(|r| {
            r[design] == row[si]
                && r[mean] == row[at(&format!("{torque}: sample mean"))]
                && r[sd] == row[at(&format!("{torque}: sample sd"))]
        });
        assert!(
            found,
            "front design {} not in evaluations.csv with the same moments",
            &row[si]
        );
    }
}

/// A study's vehicle file is the car every run starts from: the same study with its values set in
/// the load case gives the same evaluations; an uncertain law without a mean is centred on the
/// file's value; a file that is not a car is refused by name with exit 2.
#[test]
fn a_study_s_vehicle_file_is_the_car_every_run_starts_from() {
    let dir = std::env::temp_dir().join(format!("kingpin-opt-{}-vehicle", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let car = dir.join("car.toml");
    std::fs::write(&car, "[vehicle]\ncg_height = 0.6\n[tyre]\nfriction = 1.1\n").expect("car");
    let with_file = study(&format!("vehicle = \"{}\"\n{SMALL}", car.display()));
    let with_set = study(&SMALL.replace(
        "manoeuvre = \"iso7401_step\"\nstop_time = 2.5",
        "manoeuvre = \"iso7401_step\"\nstop_time = 2.5\nset = { \"vehicle.cg_height\" = 0.6, \"tyre.friction\" = 1.1 }",
    ));
    let plain = study(SMALL);
    let (a, said_a, out_a) = run("vehicle-file", &with_file, &[]);
    assert_eq!(a, Some(0), "{said_a}");
    let (b, said_b, out_b) = run("vehicle-set", &with_set, &[]);
    assert_eq!(b, Some(0), "{said_b}");
    let (c, said_c, out_c) = run("vehicle-none", &plain, &[]);
    assert_eq!(c, Some(0), "{said_c}");
    let read =
        |out: &std::path::Path| std::fs::read_to_string(out.join("evaluations.csv")).expect("csv");
    assert_eq!(read(&out_a), read(&out_b));
    assert_ne!(read(&out_a), read(&out_c));

    // An uncertain law without a mean is centred on the car's value, not the FMU's.
    let centred = |text: &str| {
        let mut s = optimise::study::Study::parse(text, "study").expect("parse");
        s.read_inputs().expect("inputs");
        let md =
            fmi::model_description::from_info(&kingpin::fmu::model_info(), "2026-01-01T00:00:00Z");
        s.with_starts(&md)
            .expect("starts")
            .variable("vehicle.cg_height")
            .and_then(|v| v.real.as_ref()?.start)
            .expect("start")
    };
    assert_eq!(centred(&with_file), 0.6);
    assert!((centred(&plain) - 0.6).abs() > 1e-3);

    for (i, (text, says)) in [
        ("vehicle.cg_heigth = 0.6", "vehicle ("),
        ("vehicle.cg_height = 9.0", "vehicle.cg_height"),
        ("vehicle.cg_height = [1]", "vehicle.cg_height is array"),
        ("handling.yaw_rate = 1.0", "handling.yaw_rate"),
        ("", "holds no start values"),
    ]
    .into_iter()
    .enumerate()
    {
        let bad = dir.join(format!("bad{i}.toml"));
        std::fs::write(&bad, text).expect("bad");
        let (code, said, _) = run(
            &format!("vehicle-bad{i}"),
            &study(&format!("vehicle = \"{}\"\n{SMALL}", bad.display())),
            &[],
        );
        assert_eq!(code, Some(2), "{text}: {said}");
        assert!(said.contains(says), "{text}: {said}");
    }
    let (code, said, _) = run(
        "vehicle-missing",
        &study(&format!(
            "vehicle = \"{}\"\n{SMALL}",
            dir.join("none.toml").display()
        )),
        &[],
    );
    assert_eq!(code, Some(2), "{said}");
    assert!(said.contains("vehicle"), "{said}");
    let _ = std::fs::remove_dir_all(&dir);
}
