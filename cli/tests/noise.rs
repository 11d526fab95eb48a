//! `[[noise]]` studies end to end (docs/optimiser.md, "Noise factors"): one noise draw is the study
//! with the noise declared uncertain, bit for bit; several draws split each term's variance into
//! the product's and the test's, and the test's share matches the road-to-road scatter measured
//! directly on the FMU; threads and kill/resume stay byte-identical.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};

use common::study;
use kingpin::fmu::variables::{manoeuvre, road_class};

fn ride(table: &str, repeats: usize) -> String {
    study(&common::ride_study(table, repeats))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-noise-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn optimise(name: &str, text: &str, extra: &[&str]) -> PathBuf {
    let dir = scratch(name);
    std::fs::write(dir.join("study.toml"), text).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .arg("optimise")
        .arg(dir.join("study.toml"))
        .arg("--out")
        .arg(dir.join("out"))
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    dir.join("out")
}

/// A CSV file as rows of cells, without the columns whose header contains `drop`.
fn without(path: &Path, drop: &[&str]) -> Vec<Vec<String>> {
    let mut reader = csv::Reader::from_path(path).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let keep: Vec<usize> = (0..header.len())
        .filter(|&i| !drop.iter().any(|d| header[i].contains(d)))
        .collect();
    let mut rows = vec![keep.iter().map(|&i| header[i].clone()).collect()];
    for r in reader.records() {
        let r = r.unwrap();
        rows.push(keep.iter().map(|&i| r[i].to_string()).collect());
    }
    rows
}

#[test]
fn one_noise_draw_is_the_study_with_the_noise_declared_uncertain() {
    let noise = optimise("one-noise", &ride("noise", 1), &[]);
    let uncertain = optimise("one-uncertain", &ride("uncertain", 1), &[]);
    for file in ["pareto.csv", "evaluations.csv"] {
        let a = without(&noise.join(file), &["product sd", "noise sd"]);
        let b = without(&uncertain.join(file), &[]);
        assert!(a.len() > 2, "{file}: {} rows", a.len());
        assert_eq!(a, b, "{file}");
    }
    // With one draw the noise is not separable: its column is empty (NaN), never a made-up 0.
    let noise_columns = without(&noise.join("evaluations.csv"), &["sample", "product sd"]);
    let header = &noise_columns[0];
    let at = header.iter().position(|h| h.ends_with("noise sd")).unwrap();
    assert!(noise_columns[1..].iter().all(|r| r[at] == "NaN"));
}

#[test]
fn noise_draws_split_the_variance_into_the_test_s_and_the_product_s() {
    let out = optimise("split", &ride("noise", 3), &["--threads", "2"]);
    let again = optimise("split-1", &ride("noise", 3), &["--threads", "1"]);
    for file in ["pareto.csv", "evaluations.csv"] {
        assert_eq!(
            std::fs::read(out.join(file)).unwrap(),
            std::fs::read(again.join(file)).unwrap(),
            "{file} with 1 and 2 threads"
        );
    }
    let mut reader = csv::Reader::from_path(out.join("evaluations.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let col = |suffix: &str| {
        header
            .iter()
            .position(|h| h.ends_with(suffix))
            .unwrap_or_else(|| panic!("no column ending {suffix:?} in {header:?}"))
    };
    let time = "ride.seat_accel_wk_rms final mean+3std (m/s2)";
    let spectral = "ride.seat_accel_wk_rms_spectral final mean+3std (m/s2)";
    let (t_mean, t_noise, t_product) = (
        col(&format!("{time}: sample mean")),
        col(&format!("{time}: noise sd")),
        col(&format!("{time}: product sd")),
    );
    let (s_noise, s_product) = (
        col(&format!("{spectral}: noise sd")),
        col(&format!("{spectral}: product sd")),
    );
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| {
            r.unwrap()
                .iter()
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 24, "8 designs × 3 generations");
    // The stationary value does not depend on the road: no noise but the mean's rounding, some
    // product spread.
    let s_mean = col(&format!("{spectral}: sample mean"));
    for r in &rows {
        assert!(
            r[s_noise] < 1e-12 * r[s_mean],
            "spectral noise sd {}",
            r[s_noise]
        );
        assert!(r[s_product] > 0.0, "spectral product sd");
    }
    // The 2 s window's noise: its pooled coefficient of variation against the road-to-road scatter
    // of the same measure at the nominal car, straight from the FMU over 24 seeds. Sampling error:
    // about 15 % on the direct figure, 5 % on the study's pooled one.
    let pooled_cv = (rows
        .iter()
        .map(|r| (r[t_noise] / r[t_mean]).powi(2))
        .sum::<f64>()
        / rows.len() as f64)
        .sqrt();
    let direct = direct_road_scatter(24);
    assert!(
        (pooled_cv / direct - 1.0).abs() < 0.35,
        "noise CV {pooled_cv} in the study against {direct} measured directly"
    );
    // And, as measured in the issue, the road's share dwarfs the product's on a 2 s window.
    let product: f64 = rows.iter().map(|r| r[t_product]).sum::<f64>() / rows.len() as f64;
    let noise: f64 = rows.iter().map(|r| r[t_noise]).sum::<f64>() / rows.len() as f64;
    eprintln!(
        "2 s window: noise CV {pooled_cv:.4} (directly {direct:.4}); mean noise sd {noise:.4}, product sd {product:.4} m/s2"
    );
    assert!(
        noise > 2.0 * product,
        "noise sd {noise} vs product sd {product}"
    );
}

/// The coefficient of variation of the 2 s Wk seat RMS (from 1 s to 3 s) over road seeds 1..=n at
/// the nominal car, run directly on the FMU.
fn direct_road_scatter(n: i32) -> f64 {
    let fmu = common::load();
    let values: Vec<f64> = (1..=n)
        .map(|seed| {
            let mut inst = fmu.instantiate("direct", false).unwrap();
            inst.setup_experiment(None, 0.0, None).unwrap();
            inst.set_real_by_name("ride.measurement_start", 1.0)
                .unwrap();
            for (name, value) in [
                ("manoeuvre", manoeuvre::STRAIGHT_ROUGH_ROAD),
                ("road.class", road_class::C),
                ("road.seed", seed),
            ] {
                let (vr, _) = inst.lookup(name).unwrap();
                inst.set_integer(&[vr], &[value]).unwrap();
            }
            inst.enter_initialization_mode().unwrap();
            inst.exit_initialization_mode().unwrap();
            inst.do_step(0.0, 3.0).unwrap();
            let (vr, _) = inst.lookup("ride.seat_accel_wk_rms").unwrap();
            let mut v = [0.0];
            inst.get_real(&[vr], &mut v).unwrap();
            v[0]
        })
        .collect();
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (values.len() - 1) as f64;
    var.sqrt() / mean
}

#[test]
fn a_killed_noise_study_with_pooled_parents_resumes_byte_identical() {
    // Re-estimated parents pool their samples: the pool is part of the checkpoint.
    let text = ride("noise", 2)
        .replace("generations = 3", "generations = 12")
        .replace(
            "validation_samples = 4",
            "validation_samples = 4\nreestimate_parents = true",
        );
    let whole = optimise("resume-whole", &text, &[]);
    let dir = scratch("resume-killed");
    std::fs::write(dir.join("study.toml"), &text).unwrap();
    let out = dir.join("out");
    let command = || {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_kingpin"));
        c.arg("optimise")
            .arg(dir.join("study.toml"))
            .arg("--out")
            .arg(&out);
        c
    };
    let mut child = command()
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    common::wait_for_checkpoint(&mut child, &out, 3);
    child.kill().unwrap();
    let _ = child.wait();
    assert!(!out.join("pareto.csv").exists(), "killed before the end");
    let resumed = command().arg("--resume").output().unwrap();
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    for file in ["pareto.csv", "evaluations.csv"] {
        assert_eq!(
            std::fs::read(out.join(file)).unwrap(),
            std::fs::read(whole.join(file)).unwrap(),
            "{file} after kill and resume"
        );
    }
}

#[test]
fn the_example_noise_study_compiles_with_the_road_as_noise() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../docs/studies/ride-noise.toml"
    ))
    .unwrap();
    let parsed = optimise::study::Study::parse(&text, "ride-noise.toml").unwrap();
    let md = fmi::model_description::from_info(&kingpin::fmu::model_info(), "2026-01-01T00:00:00Z");
    let compiled = optimise::study::CompiledStudy::new(&parsed, &md).unwrap();
    assert_eq!((compiled.noise, compiled.repeats), (1, 4));
    assert_eq!(compiled.uncertain.len(), 5, "4 tolerances and the road");
}

#[test]
fn noise_draws_follow_the_common_random_numbers() {
    // A term that reads only the road height under the front-left wheel after 10 ms depends on the
    // road seed alone: with common random numbers per generation every design of a generation sees
    // the same noise draws, so the same figures; with none, each design its own.
    let body = |crn: &str| {
        ride("noise", 3)
            .replace(
                "method = \"lhs\"",
                &format!("method = \"lhs\"\ncommon_random_numbers = \"{crn}\""),
            )
            .replace("stop_time = 3", "stop_time = 0.01")
            .replace(
                "output = \"ride.seat_accel_wk_rms\"\nreduce = \"final\"",
                "output = \"road.height_fl\"\nreduce = \"final\"",
            )
    };
    for (crn, shared) in [("generation", true), ("none", false)] {
        let out = optimise(&format!("crn-{crn}"), &body(crn), &[]);
        let mut reader = csv::Reader::from_path(out.join("evaluations.csv")).unwrap();
        let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
        let term = "min ride: road.height_fl final mean+3std (m)";
        let at = |suffix: &str| {
            header
                .iter()
                .position(|h| *h == format!("{term}: {suffix}"))
                .unwrap()
        };
        let (mean, noise) = (at("sample mean"), at("noise sd"));
        let rows: Vec<(String, String, String)> = reader
            .records()
            .map(|r| {
                let r = r.unwrap();
                (r[0].to_string(), r[mean].to_string(), r[noise].to_string())
            })
            .collect();
        let mut generations: Vec<&String> = rows.iter().map(|r| &r.0).collect();
        generations.dedup();
        assert_eq!(generations.len(), 3, "{crn}");
        for g in generations {
            let figures: Vec<(&String, &String)> = rows
                .iter()
                .filter(|r| &r.0 == g)
                .map(|r| (&r.1, &r.2))
                .collect();
            let mut distinct = figures.clone();
            distinct.sort();
            distinct.dedup();
            assert_eq!(figures.len(), 8, "{crn}, generation {g}");
            if shared {
                assert_eq!(distinct.len(), 1, "{crn}, generation {g}: {figures:?}");
            } else {
                assert_eq!(distinct.len(), 8, "{crn}, generation {g}: {figures:?}");
            }
        }
    }
}
