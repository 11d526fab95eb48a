//! `kingpin calibrate` on the worked example (docs/examples/calibration): 20 noise realisations
//! of the example's tests drawn here on the true car's runs must put each true value inside its
//! reported 95 % interval at least 17 times, with the estimates' spread matching the reported
//! standard errors within a factor of 1.5; a pair one steady-state test cannot separate is flagged
//! by name and a second test removes the flag.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod calibrate_example;
#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::Path;

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

use calibrate_example::*;

#[test]
fn intervals_cover_the_truth_over_twenty_noise_seeds() {
    let dir = scratch("coverage");
    let t = truth(&dir);
    let seeds = 20;
    let mut estimates = vec![Vec::new(); TRUTH.len()];
    let mut errors = vec![Vec::new(); TRUTH.len()];
    let mut hits = [0; 4];
    for seed in 0..seeds {
        let case = dir.join(format!("seed-{seed}"));
        std::fs::create_dir_all(&case).unwrap();
        noisy_example(&t, seed, &case);
        let study = case.join("calibrate.toml");
        std::fs::write(&study, example_study(&case)).unwrap();
        let out = case.join("out");
        ok(&kingpin(&[
            "calibrate",
            study.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]));
        let c = calibration(&out);
        for (j, (name, value)) in TRUTH.iter().enumerate() {
            let p = &c["parameters"][j];
            assert_eq!(p["name"], *name);
            let (x, se) = (
                p["estimate"].as_f64().unwrap(),
                p["standard_error"].as_f64().unwrap(),
            );
            let (lo, hi) = (
                p["interval_95"][0].as_f64().unwrap(),
                p["interval_95"][1].as_f64().unwrap(),
            );
            assert!(
                ((hi - lo) / (2.0 * 1.959_96 * se) - 1.0).abs() < 1e-4,
                "{name}: [{lo}, {hi}] is not ±1.96 se {se}"
            );
            if (lo..=hi).contains(value) {
                hits[j] += 1;
            }
            estimates[j].push(x);
            errors[j].push(se);
        }
        assert!(
            c["flags"].as_array().unwrap().is_empty(),
            "seed {seed}: {}",
            c["flags"]
        );
    }
    for (j, (name, value)) in TRUTH.iter().enumerate() {
        let n = estimates[j].len() as f64;
        let mean = estimates[j].iter().sum::<f64>() / n;
        let spread =
            (estimates[j].iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
        let se = errors[j].iter().sum::<f64>() / n;
        eprintln!(
            "{name}: truth {value}, mean estimate {mean}, spread {spread:.4e}, reported se {se:.4e} (ratio {:.3}), {} of {seeds} intervals hold the truth",
            spread / se,
            hits[j]
        );
        assert!(hits[j] >= 17, "{name}: {} of {seeds} intervals", hits[j]);
        assert!(
            (1.0 / 1.5..=1.5).contains(&(spread / se)),
            "{name}: spread {spread} against se {se}"
        );
    }
}

#[test]
fn a_pair_one_steady_state_test_cannot_separate_is_flagged_and_a_second_test_separates_it() {
    let dir = scratch("identifiability");
    // ISO 4138 constant steer: at every speed the yaw rate and lateral acceleration follow the
    // understeer gradient, one combination of the front and rear cornering stiffnesses.
    nominal_test(
        &dir,
        "iso4138_constant_steer",
        &["--stop-time", "30", "--step", "0.1"],
        &[
            ("handling.yaw_rate", 0.0026),
            ("handling.lateral_acceleration", 0.05),
        ],
        "steady.csv",
    );
    // ISO 7401 step with the sideslip an optical sensor measures: the rear axle's slip alone.
    nominal_test(
        &dir,
        "iso7401_step",
        &["--step", "0.02"],
        &[
            ("handling.yaw_rate", 0.0026),
            ("handling.lateral_acceleration", 0.05),
            ("handling.sideslip", 0.0005),
        ],
        "step.csv",
    );
    let fmu = common::fmu_path();
    let mut study = format!(
        r#"fmu = "{}"
[[parameter]]
name = "tyre.fl.cornering_stiffness"
also = ["tyre.fr.cornering_stiffness"]
min = 30000
max = 80000
start = 40000
[[parameter]]
name = "tyre.rl.cornering_stiffness"
also = ["tyre.rr.cornering_stiffness"]
min = 30000
max = 80000
start = 55000
[[test]]
name = "constant steer"
measured = "{}"
manoeuvre = "iso4138_constant_steer"
[[test.signal]]
name = "handling.yaw_rate"
noise = 0.0026
[[test.signal]]
name = "handling.lateral_acceleration"
noise = 0.05
"#,
        fmu.display(),
        dir.join("steady.csv").display()
    );
    let flags = |study: &str, name: &str| {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, study).unwrap();
        let out = dir.join(name);
        let printed = ok(&kingpin(&[
            "calibrate",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]));
        let c = calibration(&out);
        let flags: Vec<String> = c["flags"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_str().unwrap().to_string())
            .collect();
        (flags, printed, c)
    };
    let (one, printed, c) = flags(&study, "steady");
    let pair = "not separable: tyre.fl.cornering_stiffness and tyre.rl.cornering_stiffness";
    assert!(one.iter().any(|f| f.starts_with(pair)), "{one:?}");
    assert!(printed.contains(&format!("warning: {pair}")), "{printed}");
    assert!(c["correlation"][0][1].as_f64().unwrap() > 0.95);
    study.push_str(&format!(
        r#"[[test]]
name = "step with sideslip"
measured = "{}"
manoeuvre = "iso7401_step"
[[test.signal]]
name = "handling.yaw_rate"
noise = 0.0026
[[test.signal]]
name = "handling.lateral_acceleration"
noise = 0.05
[[test.signal]]
name = "handling.sideslip"
noise = "0.0286 deg"
"#,
        dir.join("step.csv").display()
    ));
    let (two, _, c) = flags(&study, "both");
    assert!(two.is_empty(), "{two:?}");
    let rho = c["correlation"][0][1].as_f64().unwrap();
    assert!(rho.abs() < 0.95, "{rho}");
    // Both stiffnesses are then found: the nominal car's, within their intervals.
    for (j, truth) in [44800.0, 47500.0].into_iter().enumerate() {
        let p = &c["parameters"][j];
        let (lo, hi) = (
            p["interval_95"][0].as_f64().unwrap(),
            p["interval_95"][1].as_f64().unwrap(),
        );
        assert!((lo..=hi).contains(&truth), "{}: [{lo}, {hi}]", p["name"]);
    }
}

const DEG: f64 = 180.0 / std::f64::consts::PI;

/// The example's three files with noise of `seed` on the truth, written into `dir`, as
/// scripts/make-calibration-example writes them (signals, display units, sensor sds).
fn noisy_example(t: &Truth, seed: u64, dir: &Path) {
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(seed);
    let mut history = |(header, rows): &(Vec<String>, Vec<Vec<String>>),
                       signals: &[(&str, &str, f64, f64)],
                       file: &str| {
        let at = |name: &str| {
            header
                .iter()
                .position(|h| h.split(" [").next() == Some(name))
                .unwrap_or_else(|| panic!("{name}"))
        };
        let mut head = vec!["time [s]".to_string()];
        head.extend(signals.iter().map(|(n, u, _, _)| format!("{n} [{u}]")));
        let body: Vec<Vec<String>> = rows
            .iter()
            .map(|r| {
                let mut row = vec![r[0].clone()];
                for &(name, _, scale, sd) in signals {
                    let x: f64 = r[at(name)].parse().unwrap();
                    let noise = Normal::new(0.0, sd).unwrap().sample(&mut rng);
                    row.push(format!("{:.6}", x * scale + noise));
                }
                row
            })
            .collect();
        write_table(&dir.join(file), &head, &body);
    };
    history(
        &t.step,
        &[
            ("handling.yaw_rate", "deg/s", DEG, 0.15),
            ("handling.lateral_acceleration", "m/s2", 1.0, 0.05),
            ("handling.roll_angle", "deg", DEG, 0.03),
        ],
        "step.csv",
    );
    history(
        &t.release,
        &[
            ("steering.wheel_angle_applied", "deg", DEG, 0.2),
            ("handling.yaw_rate", "deg/s", DEG, 0.15),
        ],
        "release.csv",
    );
    let (header, rows) = &t.rig;
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    let columns = [
        "toe_fl [deg]",
        "toe_fr [deg]",
        "camber_fl [deg]",
        "camber_fr [deg]",
    ];
    let mut head = vec!["test".to_string(), "input".into()];
    head.extend(columns.iter().map(|c| c.to_string()));
    let mut body = Vec::new();
    for test in ["parallel_travel", "roll"] {
        let chosen: Vec<&Vec<String>> = rows
            .iter()
            .filter(|r| r[at("car")] == "design" && r[at("test")] == test)
            .step_by(2)
            .collect();
        for r in chosen {
            let mut row = vec![test.to_string(), r[at("input")].clone()];
            for c in columns {
                let x: f64 = r[at(c)].parse().unwrap();
                row.push(format!(
                    "{:.6}",
                    x + Normal::new(0.0, 0.01).unwrap().sample(&mut rng)
                ));
            }
            body.push(row);
        }
    }
    write_table(&dir.join("rig.csv"), &head, &body);
}

/// `simulate` of the nominal car, with noise of `sds` (SI) on `signals`, as a measured table.
fn nominal_test(dir: &Path, manoeuvre: &str, extra: &[&str], signals: &[(&str, f64)], file: &str) {
    let run = dir.join(format!("run-{file}"));
    let fmu = crate::common::fmu_path();
    let mut args = vec![
        "simulate",
        fmu.to_str().unwrap(),
        "--manoeuvre",
        manoeuvre,
        "--tolerance",
        "1e-9",
        "--out",
        run.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    ok(&kingpin(&args));
    let (header, rows) = read_table(&run);
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(file.len() as u64);
    let at = |name: &str| {
        header
            .iter()
            .position(|h| h.split(" [").next() == Some(name))
            .unwrap()
    };
    let mut head = vec!["time [s]".to_string()];
    head.extend(signals.iter().map(|(n, _)| n.to_string()));
    let body: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            let mut row = vec![r[0].clone()];
            for &(name, sd) in signals {
                let x: f64 = r[at(name)].parse().unwrap();
                row.push(format!(
                    "{:.8}",
                    x + Normal::new(0.0, sd).unwrap().sample(&mut rng)
                ));
            }
            row
        })
        .collect();
    write_table(&dir.join(file), &head, &body);
}
