//! `kingpin build-fmu --vehicle car.toml`: an FMU whose start values are that car, in its
//! modelDescription and in `resources/start-values.json`; its runs equal the default FMU's with the
//! car set; a car that does not assemble is refused, and a tampered start-value file is refused at
//! instantiation by name (out of range) or by the GUID it no longer matches.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

#[path = "../../tests/common/mod.rs"]
mod common;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-vfmu-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    dir
}

const CAR: &str = "manoeuvre = \"iso7401_step\"\n[vehicle]\nmass = 1300.0\n[suspension.fl.lca_outer]\nz = 0.2\n[suspension.fr.lca_outer]\nz = 0.21\n";

fn build(dir: &Path, car: &str) -> (std::process::Output, PathBuf) {
    build_as(dir, car, "2")
}

/// `kingpin build-fmu --fmi VERSION --vehicle` of the car `car` into `dir`.
fn build_as(dir: &Path, car: &str, version: &str) -> (std::process::Output, PathBuf) {
    let file = dir.join("car.toml");
    std::fs::write(&file, car).expect("car");
    let out = dir.join(format!("car-{version}.fmu"));
    let run = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(["build-fmu", "--fmi", version, "--library"])
        .arg(common::library())
        .arg("--vehicle")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .output()
        .expect("build-fmu");
    (run, out)
}

/// Three outputs every 10 ms over a second of the FMU's own manoeuvre, with `reals` set.
fn run(fmu: &fmi::import::Fmu, reals: &[(&str, f64)], manoeuvre: Option<i32>) -> Vec<f64> {
    let mut inst = fmu.instantiate("car", false).expect("instantiate");
    inst.setup_experiment(None, 0.0, None).expect("setup");
    for (n, v) in reals {
        inst.set_real_by_name(n, *v).expect(n);
    }
    if let Some(m) = manoeuvre {
        let (vr, _) = inst.lookup("manoeuvre").expect("manoeuvre");
        inst.set_integer(&[vr], &[m]).expect("manoeuvre");
    }
    inst.enter_initialization_mode().expect("init");
    inst.exit_initialization_mode().expect("exit");
    let mut out = Vec::new();
    for k in 0..100 {
        inst.do_step(k as f64 * 0.01, 0.01).expect("step");
        for n in ["body.heave", "steering.fl.toe", "handling.yaw_rate"] {
            out.push(inst.get_real_by_name(n).expect(n));
        }
    }
    out
}

#[test]
fn a_vehicle_fmu_starts_as_the_car_and_runs_as_the_default_fmu_with_it_set() {
    let dir = scratch("car");
    let (built, path) = build(&dir, CAR);
    assert!(
        built.status.success(),
        "{}",
        String::from_utf8_lossy(&built.stderr)
    );
    let car = fmi::import::Fmu::load(&path).expect("load");
    let md = car.model_description();
    let start = |n: &str| {
        md.variable(n)
            .and_then(|v| v.real.as_ref())
            .and_then(|r| r.start)
    };
    assert_eq!(start("vehicle.mass"), Some(1300.0));
    assert_eq!(start("suspension.fr.lca_outer.z"), Some(0.21));
    let plain = common::load();
    assert_ne!(md.guid, plain.model_description().guid);
    let own = run(&car, &[], None);
    let set = run(
        &plain,
        &[
            ("vehicle.mass", 1300.0),
            ("suspension.fl.lca_outer.z", 0.2),
            ("suspension.fr.lca_outer.z", 0.21),
        ],
        Some(kingpin::fmu::variables::manoeuvre::ISO7401_STEP),
    );
    assert_eq!(own.len(), 300);
    assert!(
        own.iter()
            .zip(&set)
            .all(|(a, b)| a.to_bits() == b.to_bits())
    );
    // The FMI 3.0 FMU of the same car reads the same file (its resource path is a native path).
    let (built3, path3) = build_as(&dir, CAR, "3");
    assert!(
        built3.status.success(),
        "{}",
        String::from_utf8_lossy(&built3.stderr)
    );
    let three = fmi::import::Fmu::load(&path3).expect("load FMI 3.0");
    assert_eq!(run(&three, &[], None), own);
    assert_ne!(
        own,
        run(
            &plain,
            &[],
            Some(kingpin::fmu::variables::manoeuvre::ISO7401_STEP)
        )
    );
}

#[test]
fn a_car_that_does_not_assemble_or_a_value_out_of_range_is_refused_by_name() {
    let dir = scratch("bad");
    for (car, says) in [
        ("[vehicle]\nmass = 1.0\n", "vehicle.mass"),
        (
            "[suspension.fl.lca_rear]\nx = 0.161\n",
            "suspension.fl: the arm's two pivot points are 0.0 mm apart",
        ),
        (
            "[suspension.fl.wheel_center]\nx = 0.005\n",
            "suspension.fl.wheel_center.x (5.0 mm): the front wheel centres are the front axle",
        ),
        (
            "[suspension.fr.top_mount_bushing]\nradial_rate = 0.0\n",
            "suspension.fr.top_mount_bushing.radial_rate",
        ),
        (
            "[steering]\nrack_mount_rate = -1e6\n",
            "steering.rack_mount_rate",
        ),
        (
            "manoeuvre = \"loop\"\n",
            "manoeuvre = \"loop\" is not an item",
        ),
        (
            "[vehicle]\nsprung_mass = 900.0\n",
            "vehicle.sprung_mass is not a parameter",
        ),
    ] {
        let (run, _) = build(&dir, car);
        let text = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{car}: {text}");
        assert!(text.contains(says), "{car}: {text}");
    }
}

/// The FMU at `from` rewritten to `to` with its start-value file replaced by `json`.
fn with_start_values(from: &Path, to: &Path, json: &str) {
    let mut archive = zip::ZipArchive::new(std::fs::File::open(from).expect("open")).expect("zip");
    let mut out = zip::ZipWriter::new(std::fs::File::create(to).expect("create"));
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).expect("entry");
        let name = entry.name().expect("name").to_string();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).expect("read");
        if name == "resources/start-values.json" {
            bytes = json.as_bytes().to_vec();
        }
        let options = zip::write::SimpleFileOptions::default()
            .unix_permissions(entry.unix_mode().unwrap_or(0o644));
        out.start_file(name, options).expect("start");
        out.write_all(&bytes).expect("write");
    }
    out.finish().expect("finish");
}

#[test]
fn a_tampered_start_value_file_is_refused_at_instantiation() {
    let dir = scratch("tampered");
    let (built, path) = build(&dir, CAR);
    assert!(
        built.status.success(),
        "{}",
        String::from_utf8_lossy(&built.stderr)
    );
    for (json, says) in [
        (
            r#"{"vehicle.mass": 99999.0}"#,
            "vehicle.mass = 99999 is outside its range",
        ),
        (r#"{"vehicle.mass": 1250.0}"#, "wrong GUID"),
        ("not json", "resources/start-values.json: it is not JSON"),
    ] {
        let tampered = dir.join("tampered.fmu");
        with_start_values(&path, &tampered, json);
        let fmu = fmi::import::Fmu::load(&tampered).expect("load");
        let refused = fmu.instantiate("t", false).err().map(|e| e.to_string());
        assert!(
            refused.as_deref().is_some_and(|e| e.contains(says)),
            "{json}: {refused:?}"
        );
    }
}
