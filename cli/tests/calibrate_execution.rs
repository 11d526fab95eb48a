//! `kingpin calibrate` run as a user runs it: threads do not change a byte of calibration.json;
//! Ctrl-C stops the fit and the bootstrap, saying where; the bootstrap's spread matches the
//! linearised errors; the report opens offline in Chromium; bushing rates come back from a
//! compliance-rig table.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod calibrate_example;
#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::Path;
use std::process::{Command, Output};

use rand::SeedableRng;
use rand_distr::{Distribution, Normal};

use calibrate_example::*;

#[test]
fn threads_do_not_change_a_byte_and_ctrl_c_stops_the_fit_saying_where() {
    let (dir, study) = example_in("threads");
    let run = |threads: &str| {
        let out = dir.join(format!("out-{threads}"));
        ok(&kingpin(&[
            "calibrate",
            study.to_str().unwrap(),
            "--threads",
            threads,
            "--out",
            out.to_str().unwrap(),
        ]));
        out
    };
    let (one, two) = (run("1"), run("2"));
    for file in ["calibration.json", "calibrated.toml", "uncertain.toml"] {
        let (a, b) = (
            std::fs::read(one.join(file)).unwrap(),
            std::fs::read(two.join(file)).unwrap(),
        );
        assert!(a == b, "{file} differs between 1 and 2 threads");
    }
    // The calibrated car is a vehicle file the other commands read, and its fragment a study's laws.
    ok(&kingpin(&[
        "simulate",
        common::fmu_path().to_str().unwrap(),
        "--vehicle",
        one.join("calibrated.toml").to_str().unwrap(),
        "--stop-time",
        "0.1",
    ]));
    let fragment = std::fs::read_to_string(one.join("uncertain.toml")).unwrap();
    assert!(fragment.contains("name = \"tyre.fr.cornering_stiffness\""));
    assert!(fragment.contains("coefficient = 0.999000"), "{fragment}");
    // A robust study takes the fragment as its laws (here without the strut damping, which the
    // small study designs), its correlations included, and runs.
    let kept: Vec<&str> = fragment
        .split("\n[[")
        .filter(|block| !block.contains("strut_damping"))
        .collect();
    let robust = dir.join("robust.toml");
    std::fs::write(
        &robust,
        common::study(&format!(
            "{}\n{}",
            common::SMALL_STUDY.replace("generations = 3", "generations = 1"),
            kept.join("\n[[")
        )),
    )
    .unwrap();
    let printed = ok(&kingpin(&[
        "optimise",
        robust.to_str().unwrap(),
        "--out",
        dir.join("robust").to_str().unwrap(),
    ]));
    assert!(printed.contains("designs on the front"), "{printed}");

    // Many starts keep it busy; SIGINT after a second must end it within another, saying where.
    let long = dir.join("long.toml");
    let text = std::fs::read_to_string(&study)
        .unwrap()
        .replace("iterations = 30", "iterations = 30\nstarts = 200");
    std::fs::write(&long, text).unwrap();
    let (out, took) = interrupted(&long, &dir.join("out-long"), 1500);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("stopped by SIGINT in start ") && stderr.contains("nothing written"),
        "{stderr}"
    );
    // The latency is measured, not asserted here (cli/benches/signals.rs reports it).
    eprintln!("stopped {took:.3} s after SIGINT: {stderr}");
    assert!(!dir.join("out-long/calibration.json").exists());
}

#[test]
fn the_bootstrap_spread_matches_the_linearised_errors_on_the_example_and_ctrl_c_stops_it() {
    // The example's tests carry white sensor noise and the model is nearly linear over the
    // intervals, so the refits' spread must match the linearised standard errors: with 20
    // replicates an sd is known to about 16 %, hence the band 0.6 … 1.6.
    let dir = scratch("bootstrap");
    let study = dir.join("calibrate.toml");
    let text = example_study(&root().join("docs/examples/calibration"));
    std::fs::write(
        &study,
        text.replace("iterations = 30", "iterations = 30\nbootstrap = 20"),
    )
    .unwrap();
    let out = dir.join("out");
    let printed = calibrate_into(&study, &out);
    assert!(printed.contains("bootstrap (20 replicates"), "{printed}");
    let c = calibration(&out);
    let b = &c["bootstrap"];
    assert_eq!(b["replicates"], 20);
    assert_eq!(b["seed"], c["seed"]);
    // One segment per measured signal, the rig's columns included.
    let signals = c["residuals"]["per_signal"].as_array().unwrap();
    assert_eq!(b["segments"].as_array().unwrap().len(), signals.len());
    for (p, q) in c["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .zip(b["parameters"].as_array().unwrap())
    {
        let ratio = q["sd_over_standard_error"].as_f64().unwrap();
        let se = p["standard_error"].as_f64().unwrap();
        assert!(
            (ratio - q["sd"].as_f64().unwrap() / se).abs() < 1e-12 && (0.6..1.6).contains(&ratio),
            "{}: bootstrap sd / linearised se = {ratio}",
            p["name"]
        );
        let (lo, hi) = (
            q["interval_95"][0].as_f64().unwrap(),
            q["interval_95"][1].as_f64().unwrap(),
        );
        let x = p["estimate"].as_f64().unwrap();
        assert!(lo < x && x < hi, "{}: {x} outside [{lo}, {hi}]", p["name"]);
    }
    let html = std::fs::read_to_string(out.join("calibration.html")).unwrap();
    assert!(html.contains("<h2>Bootstrap</h2>"));

    // A long bootstrap is stopped by SIGINT within a second, naming the replicate.
    std::fs::write(
        &study,
        text.replace("iterations = 30", "iterations = 30\nbootstrap = 2000"),
    )
    .unwrap();
    let (out, took) = interrupted(&study, &dir.join("out-long"), 4000);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("stopped by SIGINT in bootstrap replicate ")
            && stderr.contains("nothing written"),
        "{stderr}"
    );
    eprintln!("stopped {took:.3} s after SIGINT: {stderr}");
    assert!(!dir.join("out-long/calibration.json").exists());
}

#[test]
fn the_calibration_report_opens_offline_in_chromium_with_every_estimate_and_overlay() {
    if !common::have_chromium() {
        return;
    }
    let (dir, study) = example_in("report");
    let out = dir.join("out");
    calibrate_into(&study, &out);
    let page = out.join("calibration.html");
    let text = std::fs::read_to_string(&page).unwrap();
    let stripped = text.replace("http://www.w3.org/2000/svg", "");
    for what in [
        "http://",
        "https://",
        "<link",
        "@import",
        "<script src",
        "url(",
    ] {
        assert!(!stripped.contains(what), "calibration.html names {what}");
    }
    let dom = common::chromium(&dir.join("profile"), &["--dump-dom"], &page);
    assert!(
        dom.status.success(),
        "{}",
        String::from_utf8_lossy(&dom.stderr)
    );
    let html = String::from_utf8_lossy(&dom.stdout);
    let c = calibration(&out);
    // Every parameter's row with its estimate as printed, the three overlays drawn inline.
    for p in c["parameters"].as_array().unwrap() {
        let shown = format!(
            "<td>{:.6}</td>",
            p["estimate"].as_f64().unwrap() / p["display_factor"].as_f64().unwrap()
        );
        assert!(html.contains(&shown), "{} {shown}", p["name"]);
    }
    assert_eq!(html.matches("<svg").count(), 3, "overlays");
    assert!(html.contains("No warnings"));
    let shot = dir.join("calibration.png");
    common::chromium(
        &dir.join("profile"),
        &[
            &format!("--screenshot={}", shot.display()),
            "--window-size=1200,2400",
        ],
        &page,
    );
    assert!(
        std::fs::metadata(&shot).unwrap().len() > 50_000,
        "screenshot"
    );
}

#[test]
fn bushing_rates_come_back_from_a_compliance_rig_table() {
    // The compliance half of the rig: a lateral-force and a braking sweep of a car whose rear
    // lower-arm bushings and top mounts are softer than nominal, read as a K&C rig reports them
    // (compliance steer, camber and wheel-centre movement), with 0.005° and 0.02 mm of noise.
    let dir = scratch("compliance");
    let truth = [
        ("suspension.fl.lca_rear_bushing.radial_rate", 1.6e6),
        ("suspension.fr.lca_rear_bushing.radial_rate", 1.6e6),
        ("suspension.fl.top_mount_bushing.radial_rate", 1.5e6),
        ("suspension.fr.top_mount_bushing.radial_rate", 1.5e6),
    ];
    let rig = dir.join("rig");
    let mut args = vec![
        "kinematics".to_string(),
        "--out".into(),
        rig.display().to_string(),
    ];
    for (name, value) in truth {
        args.push("--set".into());
        args.push(format!("{name}={value}"));
    }
    ok(&kingpin(
        &args.iter().map(String::as_str).collect::<Vec<_>>(),
    ));
    let (header, rows) = read_table(&rig.join("compliance.csv"));
    let at = |name: &str| header.iter().position(|h| h == name).unwrap();
    let columns = [
        ("steer_fl [deg]", 0.005),
        ("camber_fl [deg]", 0.005),
        ("centre_y_fl [mm]", 0.02),
        ("centre_x_fl [mm]", 0.02),
    ];
    let mut rng = rand_xoshiro::Xoshiro256PlusPlus::seed_from_u64(5);
    let mut head = vec!["test".to_string(), "input".into()];
    head.extend(columns.iter().map(|c| c.0.to_string()));
    let body: Vec<Vec<String>> = rows
        .iter()
        .filter(|r| {
            r[at("car")] == "design"
                && ["lateral_in_phase", "braking"].contains(&r[at("test")].as_str())
        })
        .map(|r| {
            let mut row = vec![r[at("test")].clone(), r[at("input")].clone()];
            for (c, sd) in columns {
                let x: f64 = r[at(c)].parse().unwrap();
                row.push(format!(
                    "{:.6}",
                    x + Normal::new(0.0, sd).unwrap().sample(&mut rng)
                ));
            }
            row
        })
        .collect();
    assert_eq!(body.len(), 26, "two sweeps of 13 points");
    write_table(&dir.join("compliance.csv"), &head, &body);
    let study = dir.join("calibrate.toml");
    std::fs::write(
        &study,
        format!(
            r#"fmu = "{}"
[[parameter]]
name = "suspension.fl.lca_rear_bushing.radial_rate"
also = ["suspension.fr.lca_rear_bushing.radial_rate"]
min = 5e5
max = 5e6
[[parameter]]
name = "suspension.fl.top_mount_bushing.radial_rate"
also = ["suspension.fr.top_mount_bushing.radial_rate"]
min = 5e5
max = 5e6
[[rig]]
name = "compliance"
measured = "{}"
[[rig.signal]]
name = "steer_fl [deg]"
noise = 0.005
[[rig.signal]]
name = "camber_fl [deg]"
noise = "0.005 deg"
[[rig.signal]]
name = "centre_y_fl [mm]"
noise = "0.02 mm"
[[rig.signal]]
name = "centre_x_fl [mm]"
noise = 0.02
"#,
            common::fmu_path().display(),
            dir.join("compliance.csv").display()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    calibrate_into(&study, &out);
    let c = calibration(&out);
    for (j, truth) in [1.6e6, 1.5e6].into_iter().enumerate() {
        let p = &c["parameters"][j];
        let (x, se) = (
            p["estimate"].as_f64().unwrap(),
            p["standard_error"].as_f64().unwrap(),
        );
        eprintln!("{}: {x} ± {se} (truth {truth})", p["name"]);
        assert!((x - truth).abs() < 3.0 * se, "{}: {x} ± {se}", p["name"]);
        assert!(se < 0.1 * truth, "{}: se {se}", p["name"]);
    }
    assert!(c["flags"].as_array().unwrap().is_empty(), "{}", c["flags"]);
    assert!(out.join("rig-1.svg").exists());
}

/// `kingpin calibrate STUDY --out OUT`, sent SIGINT `after_ms` into its run; its output and the
/// seconds it took to stop.
fn interrupted(study: &Path, out: &Path, after_ms: u64) -> (Output, f64) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .current_dir(root())
        .args(["calibrate", study.to_str().unwrap(), "--out"])
        .arg(out)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(after_ms));
    // SAFETY: signalling our own child.
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let sent = std::time::Instant::now();
    loop {
        if let Some(_status) = child.try_wait().unwrap() {
            return (
                child.wait_with_output().unwrap(),
                sent.elapsed().as_secs_f64(),
            );
        }
        assert!(
            sent.elapsed().as_secs_f64() < 30.0,
            "still running 30 s after SIGINT: the signal is not seen"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}
