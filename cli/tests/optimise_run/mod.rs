//! Running `kingpin optimise` in a test: a study in a fresh folder, the command, and what a run
//! wrote (the evaluations' columns). Shared by the `optimise*` tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// `kingpin optimise` on the study `text` in a fresh folder named after `name`, with `extra`
/// arguments: (exit code, stdout and stderr, the output folder).
pub fn run(name: &str, text: &str, extra: &[&str]) -> (Option<i32>, String, PathBuf) {
    let dir = std::env::temp_dir().join(format!("kingpin-opt-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("dir");
    let file = dir.join("study.toml");
    std::fs::write(&file, text).expect("write study");
    let out = optimise_cmd(&file, &dir.join("out"))
        .args(extra)
        .output()
        .expect("run kingpin optimise");
    (
        out.status.code(),
        format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ),
        dir.join("out"),
    )
}

/// `kingpin optimise STUDY --out OUT`, to which a test adds its own arguments.
pub fn optimise_cmd(study: &std::path::Path, out: &std::path::Path) -> std::process::Command {
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise").arg(study).arg("--out").arg(out);
    cmd
}

/// The named columns of `evaluations.csv` in `out`, one vector per row (NaN where a cell is not a
/// number).
pub fn evaluation_columns(out: &std::path::Path, labels: &[&str]) -> Vec<Vec<f64>> {
    let mut reader = csv::Reader::from_path(out.join("evaluations.csv")).expect("evaluations");
    let header = reader.headers().expect("header").clone();
    let at: Vec<usize> = labels
        .iter()
        .map(|l| {
            header
                .iter()
                .position(|h| h == *l)
                .unwrap_or_else(|| panic!("no column {l} in {header:?}"))
        })
        .collect();
    reader
        .records()
        .map(|r| {
            let r = r.expect("row");
            at.iter()
                .map(|&i| r[i].parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

/// Assert that a finished command succeeded, showing its standard error otherwise.
pub fn succeeded(out: &std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
