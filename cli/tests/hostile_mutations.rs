//! Random damage (issue 23): 100 mutations of the default study and 100 of a finished results
//! folder — truncated, bit-flipped, a table or line duplicated, a value swapped for another type,
//! a number made huge — seeded (`KINGPIN_MUTATION_SEED`, printed) so a failure replays. None may
//! panic, abort, hang or write a wrong output: a damaged study is refused with exit code 2 and a
//! message, or, still valid, starts its runs and stops on SIGTERM; a damaged results folder gives
//! exit code 2 and leaves the folder as it was, or a report from what is there, and a damaged
//! checkpoint is refused.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod limited;

use std::path::{Path, PathBuf};

use limited::{Ended, args, changed, finish, scratch, snapshot, spawn};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

const DEFAULT_STUDY: &str = include_str!("../src/default_study.toml");

fn seed() -> u64 {
    let seed = std::env::var("KINGPIN_MUTATION_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_261_220);
    eprintln!("mutation seed {seed} (KINGPIN_MUTATION_SEED replays it)");
    seed
}

/// One random mutation of `text`, and what it was.
fn mutate(text: &str, rng: &mut Xoshiro256PlusPlus) -> (String, String) {
    let bytes = text.as_bytes();
    let lines: Vec<&str> = text.lines().collect();
    let line = rng.random_range(0..lines.len());
    let numbers: Vec<(usize, usize)> = number_spans(text);
    match rng.random_range(0..6) {
        0 => {
            let at = rng.random_range(0..bytes.len());
            (
                String::from_utf8_lossy(&bytes[..at]).into_owned(),
                format!("truncated at byte {at}"),
            )
        }
        1 => {
            let mut b = bytes.to_vec();
            let flips = rng.random_range(1..4);
            let mut at = Vec::new();
            for _ in 0..flips {
                let i = rng.random_range(0..b.len());
                b[i] ^= 1 << rng.random_range(0..8);
                at.push(i);
            }
            (
                String::from_utf8_lossy(&b).into_owned(),
                format!("bits flipped at bytes {at:?}"),
            )
        }
        2 => {
            // A table (from a `[[…]]` header to the next header) or a line, twice.
            let headers: Vec<usize> = (0..lines.len())
                .filter(|&i| lines[i].starts_with('['))
                .collect();
            if let Some(&from) = headers.get(rng.random_range(0..headers.len().max(1))) {
                let to = headers
                    .iter()
                    .find(|&&h| h > from)
                    .copied()
                    .unwrap_or(lines.len());
                let mut out: Vec<&str> = lines[..to].to_vec();
                out.extend_from_slice(&lines[from..to]);
                out.extend_from_slice(&lines[to..]);
                (out.join("\n"), format!("lines {from}..{to} duplicated"))
            } else {
                let mut out = lines.clone();
                out.insert(line, lines[line]);
                (out.join("\n"), format!("line {line} duplicated"))
            }
        }
        3 => {
            // A value of another type: a number, a string, a boolean, an array, a table.
            let other = ["\"x\"", "true", "[]", "{}", "7", "-1", "\"\""][rng.random_range(0..7)];
            let mut out = lines.clone();
            let replaced;
            if let Some(eq) = lines[line].find('=') {
                replaced = format!("{}= {other}", &lines[line][..eq]);
                out[line] = &replaced;
            }
            (out.join("\n"), format!("line {line}'s value now {other}"))
        }
        4 if !numbers.is_empty() => {
            let (from, to) = numbers[rng.random_range(0..numbers.len())];
            let huge = [
                "1e300",
                "-1e300",
                "1e18",
                "nan",
                "inf",
                "0",
                "1e-300",
                "4294967297",
            ][rng.random_range(0..8)];
            (
                format!("{}{huge}{}", &text[..from], &text[to..]),
                format!("the number at byte {from} now {huge}"),
            )
        }
        _ => {
            let mut out = lines.clone();
            out.remove(line);
            (out.join("\n"), format!("line {line} deleted"))
        }
    }
}

/// Byte spans of the decimal numbers in `text`.
fn number_spans(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut spans = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !b[i - 1].is_ascii_alphanumeric() && b[i - 1] != b'_')
        {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b".eE-+".contains(&b[i])) {
                i += 1;
            }
            spans.push((start, i));
        }
        i += 1;
    }
    spans
}

/// An outcome that is never acceptable: a panic, an abort, a hang or a huge message.
fn sane(what: &str, ended: &Ended) {
    match ended {
        Ended::Hung => panic!("{what}: still running after {} s", limited::SECONDS),
        Ended::Exited(code, err) | Ended::Started(code, err) => {
            assert!(
                !err.contains("panicked") && !err.contains("memory allocation"),
                "{what}: {err}"
            );
            assert!(code.is_some(), "{what}: killed by a signal: {err}");
            assert!(err.len() < 4000, "{what}: a {} byte message", err.len());
        }
    }
}

#[test]
fn a_hundred_damaged_default_studies_are_refused_or_run() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed());
    let dir = scratch("mutated-studies");
    let base = DEFAULT_STUDY.replacen(
        "fmu = \"target/fmu/kingpin.fmu\"",
        &format!("fmu = \"{}\"", common::fmu_path().display()),
        1,
    );
    assert_ne!(base, DEFAULT_STUDY, "the default study names its FMU");
    let (mut refused, mut ran) = (0, 0);
    for k in 0..100 {
        let (text, what) = mutate(&base, &mut rng);
        let what = format!("study mutant {k} ({what})");
        let file = dir.join(format!("m{k}.toml"));
        std::fs::write(&file, &text).unwrap();
        let out = dir.join(format!("out{k}"));
        let ended = finish(
            spawn(&args(&[
                &"optimise",
                &file,
                &"--out",
                &out,
                &"--threads",
                &"1",
            ])),
            Some(&out.join(".kingpin.lock")),
        );
        sane(&what, &ended);
        match ended {
            Ended::Exited(Some(2), err) => {
                assert!(err.starts_with("kingpin: error: "), "{what}: {err}");
                assert!(
                    !out.join("checkpoint.json").exists(),
                    "{what}: refused but wrote a checkpoint"
                );
                refused += 1;
            }
            // Still a valid study: it got as far as its runs, and stopped on the signal.
            Ended::Started(_, err) => {
                assert!(err.contains("interrupted (SIGTERM)"), "{what}: {err}");
                assert!(!out.join("pareto.csv").exists(), "{what}: wrote a front");
                ran += 1;
            }
            Ended::Exited(code, err) => panic!("{what}: exit {code:?}: {err}"),
            Ended::Hung => unreachable!(),
        }
    }
    eprintln!("{refused} refused, {ran} valid and started");
    assert_eq!(refused + ran, 100);
    assert!(refused >= 30, "only {refused} mutants were refused");
}

/// A finished run of the small study in `dir/out`, with its study file.
fn finished(dir: &Path) -> (PathBuf, PathBuf) {
    let study = dir.join("study.toml");
    std::fs::write(&study, common::study(common::SMALL_STUDY)).unwrap();
    let out = dir.join("out");
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .arg("optimise")
        .arg(&study)
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .status()
        .expect("run kingpin optimise");
    assert!(status.success(), "the small study runs");
    (study, out)
}

#[test]
fn a_hundred_damaged_results_folders_are_refused_or_reported() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed() ^ 0x5eed);
    let dir = scratch("mutated-folders");
    let (study, out) = finished(&dir);
    let files = [
        "pareto.csv",
        "evaluations.csv",
        "summary.json",
        "study.toml",
        "checkpoint.json",
    ];
    let originals: Vec<String> = files
        .iter()
        .map(|f| std::fs::read_to_string(out.join(f)).unwrap())
        .collect();
    let everything = snapshot(&out);
    let (mut refused, mut reported) = (0, 0);
    for k in 0..100 {
        let which = rng.random_range(0..files.len());
        let (text, what) = mutate(&originals[which], &mut rng);
        let what = format!("folder mutant {k}: {} {what}", files[which]);
        let folder = dir.join(format!("f{k}"));
        std::fs::create_dir_all(&folder).unwrap();
        for (path, bytes) in &everything {
            std::fs::write(folder.join(path.file_name().unwrap()), bytes).unwrap();
        }
        std::fs::write(folder.join(files[which]), &text).unwrap();
        let before = snapshot(&folder);
        let ended = if files[which] == "checkpoint.json" {
            finish(
                spawn(&args(&[
                    &"optimise",
                    &study,
                    &"--out",
                    &folder,
                    &"--resume",
                ])),
                None,
            )
        } else {
            finish(spawn(&args(&[&"report", &folder])), None)
        };
        sane(&what, &ended);
        let Ended::Exited(code, err) = ended else {
            unreachable!()
        };
        match code {
            Some(2) => {
                assert_eq!(
                    changed(&before, &snapshot(&folder)),
                    Vec::<String>::new(),
                    "{what}: refused, but outputs changed"
                );
                assert!(err.starts_with("kingpin: error: "), "{what}: {err}");
                refused += 1;
            }
            // A change the files allow (a comment, a digit in a number): the report is rebuilt
            // from them, or the finished run resumes to nothing new: its front and evaluations
            // stay byte-identical (the summary's timings and the checkpoint may be rewritten).
            Some(0) => {
                let changes = changed(&before, &snapshot(&folder));
                let allowed: &[&str] = if files[which] == "checkpoint.json" {
                    &["report.html", "summary.json", "checkpoint.json"]
                } else {
                    &["report.html"]
                };
                assert!(
                    changes
                        .iter()
                        .all(|c| allowed.iter().any(|a| c.ends_with(a))),
                    "{what}: {changes:?}"
                );
                reported += 1;
            }
            _ => panic!("{what}: exit {code:?}: {err}"),
        }
    }
    eprintln!("{refused} refused, {reported} reported");
    assert_eq!(refused + reported, 100);
    assert!(refused >= 30, "only {refused} mutants were refused");
}
