//! `kingpin optimise` on hostile study files: each case of the table (`hostile_study`) breaks one
//! field of a valid study and must be refused before any simulation with exit code 2 and a message
//! naming the field — never a panic, an abort, a hang or a run that "succeeds" on nonsense. Valid
//! edge cases must run.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod hostile_study;
mod limited;

use std::path::Path;
use std::process::Command;

use hostile_study::{Case, base, cases};

fn refuse_one(dir: &Path, k: usize, (what, from, to, needle): &Case, text: &str) {
    let study = if from.is_empty() {
        format!("{text}{to}\n")
    } else {
        assert!(
            text.contains(from),
            "case {what}: the base study has no {from:?}"
        );
        text.replacen(from, to, 1)
    };
    let file = dir.join(format!("case{k}.toml"));
    std::fs::write(&file, &study).unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&file)
        .arg("--out")
        .arg(dir.join(format!("out{k}")));
    let out = limited::output_within(cmd, limited::SECONDS)
        .unwrap_or_else(|| panic!("case {k} ({what}) ran for {} s", limited::SECONDS));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "case {k} ({what}): {err}");
    assert!(
        err.contains(needle),
        "case {k} ({what}): {needle:?} not in {err}"
    );
    assert!(!err.contains("panicked"), "case {k} ({what}): {err}");
    assert!(
        !dir.join(format!("out{k}")).join("checkpoint.json").exists(),
        "case {k} ({what}) ran"
    );
}

#[test]
fn every_hostile_study_is_refused_before_any_simulation_naming_the_field() {
    let dir = limited::scratch("studies");
    let text = base();
    let all = cases();
    assert!(all.len() >= 150, "only {} cases", all.len());
    eprintln!("{} hostile studies", all.len());
    // Two at a time: each process loads the FMU.
    std::thread::scope(|s| {
        for half in [0, 1] {
            let (dir, text, all) = (&dir, &text, &all);
            s.spawn(move || {
                for (k, c) in all.iter().enumerate().filter(|(k, _)| k % 2 == half) {
                    refuse_one(dir, k, c, text);
                }
            });
        }
    });
}

#[test]
fn valid_edge_cases_run() {
    let dir = limited::scratch("edges");
    let edges = [
        base()
            .replace("population = 8", "population = 4")
            .replace("generations = 2", "generations = 1")
            .replace("samples = 2", "samples = 1")
            .replace("validation_samples = 2", "validation_samples = 1"),
        base()
            .replace("crossover_probability = 0.9", "crossover_probability = 0")
            .replace("mutation_eta = 20", "mutation_eta = 0"),
        base().replace("step = 0.01", "step = 2"),
        // A law reaching past its variable's range, drawn within it.
        base().replace(
            "name = \"vehicle.mass\"\nnormal = { mean = 1250, sd = 40 }",
            "name = \"vehicle.mass\"\nnormal = { mean = 400, sd = 80 }\ntruncate = true",
        ),
        // The most noise draws allowed, on a single sample.
        format!(
            "{}[[noise]]\nname = \"road.seed\"\ndiscrete_uniform = {{ min = 1, max = 9 }}\n",
            base()
                .replace("samples = 2", "samples = 1")
                .replace(
                    "validation_samples = 1",
                    "validation_samples = 1\nrepeats = 64"
                )
                .replace("population = 8", "population = 4")
                .replace("generations = 2", "generations = 1")
                .replace(
                    "validation_samples = 2",
                    "validation_samples = 1\nrepeats = 64"
                )
        ),
    ];
    for (k, study) in edges.iter().enumerate() {
        let file = dir.join(format!("edge{k}.toml"));
        std::fs::write(&file, study).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_kingpin"))
            .arg("optimise")
            .arg(&file)
            .arg("--out")
            .arg(dir.join(format!("out{k}")))
            .output()
            .expect("run kingpin");
        assert!(
            out.status.success(),
            "edge case {k}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}
