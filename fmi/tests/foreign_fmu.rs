//! The importer on an FMU that the fmi crate did not build: a first-order lag written in C
//! (`tests/foreign_fmu/first_order_lag.c`), compiled with the system C compiler, zipped with a
//! hand-written modelDescription, and checked against the analytic step response.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::io::Write;
use std::path::PathBuf;

use fmi::import::Fmu;

fn build_foreign_fmu() -> PathBuf {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/foreign_fmu");
    let work = std::env::temp_dir().join(format!("fmi-foreign-{}", std::process::id()));
    std::fs::create_dir_all(&work).expect("dir");
    let so = work.join("lag.so");
    let status = std::process::Command::new(std::env::var("CC").unwrap_or_else(|_| "cc".into()))
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(&so)
        .arg(src.join("first_order_lag.c"))
        .arg("-lm")
        .status()
        .expect("run the C compiler");
    assert!(status.success(), "compiling the foreign FMU failed");
    let fmu = work.join("lag.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).expect("create"));
    let opts = zip::write::SimpleFileOptions::default();
    zip.start_file("modelDescription.xml", opts).expect("entry");
    zip.write_all(&std::fs::read(src.join("modelDescription.xml")).expect("md"))
        .expect("write");
    zip.start_file("binaries/linux64/lag.so", opts)
        .expect("entry");
    zip.write_all(&std::fs::read(&so).expect("so"))
        .expect("write");
    zip.finish().expect("finish");
    fmu
}

#[test]
fn importer_runs_an_fmu_it_did_not_build() {
    let path = build_foreign_fmu();
    let fmu = Fmu::load(&path).expect("load the foreign FMU");
    let md = fmu.model_description();
    assert_eq!(
        md.co_simulation
            .as_ref()
            .map(|c| c.model_identifier.as_str()),
        Some("lag")
    );
    let mut inst = fmu.instantiate("lag1", true).expect("instantiate");
    let log = inst.take_log();
    assert!(
        log.iter()
            .any(|m| m.message == "lag instantiated with T = 0.5 s"),
        "printf-style message formatted: {log:?}"
    );
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.set_real_by_name("T", 0.25).expect("set T");
    inst.enter_initialization_mode().expect("init");
    inst.exit_initialization_mode().expect("exit");
    inst.set_real_by_name("u", 2.0).expect("set u");
    for k in 0..20 {
        inst.do_step(k as f64 * 0.05, 0.05).expect("step");
    }
    let x = inst.get_real_by_name("x").expect("x");
    let exact = 2.0 * (1.0 - (-1.0f64 / 0.25).exp());
    assert!((x - exact).abs() < 1e-12, "{x} vs {exact}");
    let err = inst.get_real_by_name("y").expect_err("unknown variable");
    assert!(err.to_string().contains("unknown variable \"y\""), "{err}");
    assert!(
        inst.get_state().is_err(),
        "the lag has no FMU state support and says so"
    );
}
