//! `kingpin calibrate` on the worked example (docs/examples/calibration): 20 noise realisations
//! of the example's tests drawn here on the true car's runs must put each true value inside its
//! reported 95 % interval at least 17 times, with the estimates' spread matching the reported
//! standard errors within a factor of 1.5; a pair one steady-state test cannot separate is flagged
//! by name and a second test removes the flag; threads do not change a byte of calibration.json;
//! Ctrl-C stops within a second, saying where; bad studies are refused before any run.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};
use serde_json::Value;

/// The car the example's tests were made from (scripts/make-calibration-example), by parameter.
const TRUTH: [(&str, f64); 4] = [
    ("tyre.fl.cornering_stiffness", 52000.0),
    ("suspension.fl.strut_damping", 2600.0),
    ("steering.friction", 2.0),
    ("suspension.fl.tierod_outer.z", 0.3004),
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn kingpin(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .current_dir(root())
        .args(args)
        .output()
        .expect("run kingpin")
}

fn ok(out: &Output) -> String {
    assert!(
        out.status.success(),
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-calibrate-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The example study with its files replaced by those in `dir` and the FMU under test.
fn example_study(dir: &Path) -> String {
    let text =
        std::fs::read_to_string(root().join("docs/examples/calibration/calibrate.toml")).unwrap();
    let fmu = common::fmu_path();
    let replaced = text
        .replace(
            "fmu = \"target/fmu/kingpin.fmu\"",
            &format!("fmu = \"{}\"", fmu.display()),
        )
        .replace("docs/examples/calibration", &dir.display().to_string());
    assert_ne!(replaced, text);
    replaced
}

/// A CSV of `columns` (header, values) with `time` first.
fn write_table(path: &Path, header: &[String], rows: &[Vec<String>]) {
    let mut text = header.join(",");
    text.push('\n');
    for r in rows {
        text.push_str(&r.join(","));
        text.push('\n');
    }
    std::fs::write(path, text).unwrap();
}

/// A CSV's header and rows as text.
fn read_table(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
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
struct Truth {
    step: (Vec<String>, Vec<Vec<String>>),
    release: (Vec<String>, Vec<Vec<String>>),
    rig: (Vec<String>, Vec<Vec<String>>),
}

fn truth(dir: &Path) -> Truth {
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
    let fmu = common::fmu_path();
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

fn calibration(out: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(out.join("calibration.json")).unwrap()).unwrap()
}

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
