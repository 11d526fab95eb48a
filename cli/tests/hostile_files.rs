//! Every file the CLI reads is hostile until checked (issue 23): a FIFO, a device, a directory, a
//! link to `/dev/zero` or a multi-gigabyte sparse file, in every place a command reads a path, and
//! a results folder's files and a checkpoint damaged and re-sealed. Each is refused with exit code
//! 2, a message naming the file (and for a checkpoint the field), within 10 s and 512 MiB of data
//! (RLIMIT_DATA set on the child), and leaves every earlier output byte-identical.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod limited;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use limited::{args, changed, kingpin, scratch, snapshot};

use serde_json::Value;

/// Exit code 2, `needle` in the message, no panic.
fn refused(what: &str, (code, err): (Option<i32>, String), needle: &str) {
    assert_eq!(code, Some(2), "{what}: {err}");
    assert!(err.contains(needle), "{what}: {needle:?} not in {err}");
    assert!(!err.contains("panicked"), "{what}: {err}");
    assert!(err.len() < 4000, "{what}: a {} byte message", err.len());
}

fn mkfifo(path: &Path) {
    let c = std::ffi::CString::new(path.as_os_str().as_encoded_bytes()).unwrap();
    // SAFETY: a valid NUL-terminated path.
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0, "mkfifo");
}

/// A file of `bytes` holes: no disk space, any size.
fn sparse(path: &Path, bytes: u64) {
    std::fs::File::create(path).unwrap().set_len(bytes).unwrap();
}

/// The hostile things a path can name, created at `path` (a fresh name), with what the refusal says.
#[derive(Clone, Copy, Debug)]
enum Special {
    Fifo,
    Directory,
    LinkToZero,
    Sparse300M,
    Sparse2G,
}

impl Special {
    const ALL: [Special; 5] = [
        Special::Fifo,
        Special::Directory,
        Special::LinkToZero,
        Special::Sparse300M,
        Special::Sparse2G,
    ];

    fn make(self, path: &Path) {
        let _ = std::fs::remove_file(path);
        let _ = std::fs::remove_dir_all(path);
        match self {
            Special::Fifo => mkfifo(path),
            Special::Directory => std::fs::create_dir_all(path).unwrap(),
            Special::LinkToZero => std::os::unix::fs::symlink("/dev/zero", path).unwrap(),
            Special::Sparse300M => sparse(path, 300 << 20),
            Special::Sparse2G => sparse(path, 2 << 30),
        }
    }

    /// What the message says about it besides the path (a directory in the FMU's place is an
    /// unpacked FMU, whose modelDescription.xml is then missing; FMU archives may be larger than
    /// tables; a file too large is given with its size and the limit, "… bytes; a table may have at
    /// most …").
    fn said(self, fmu: bool) -> &'static str {
        match self {
            Special::Fifo => "is a FIFO (named pipe), not a regular file",
            Special::Directory if fmu => "modelDescription.xml: cannot be read",
            Special::Directory => "is a directory, not a regular file",
            Special::LinkToZero => "is a character device, not a regular file",
            // Within the archive limit: the zip reader finds no central directory at its end.
            Special::Sparse300M if fmu => "not a valid FMU archive",
            Special::Sparse300M | Special::Sparse2G => " bytes; a",
        }
    }
}

/// A finished run of the small study: (its folder, the study file, the output folder), made once.
fn results() -> &'static (PathBuf, PathBuf, PathBuf) {
    static RESULTS: std::sync::OnceLock<(PathBuf, PathBuf, PathBuf)> = std::sync::OnceLock::new();
    RESULTS.get_or_init(|| {
        let dir = scratch("results");
        let study = dir.join("study.toml");
        std::fs::write(&study, common::study(common::SMALL_STUDY)).unwrap();
        let out = dir.join("out");
        let status = Command::new(env!("CARGO_BIN_EXE_kingpin"))
            .arg("optimise")
            .arg(&study)
            .arg("--out")
            .arg(&out)
            .stdout(Stdio::null())
            .status()
            .expect("run kingpin optimise");
        assert!(status.success(), "the small study runs");
        (dir, study, out)
    })
}

/// A copy of the finished results folder in `to` (regular files only).
fn copy_results(to: &Path) {
    let (_, _, out) = results();
    std::fs::create_dir_all(to).unwrap();
    for (path, bytes) in snapshot(out) {
        std::fs::write(to.join(path.file_name().unwrap()), bytes).unwrap();
    }
}

#[test]
fn special_files_are_refused_in_every_place_a_path_is_read() {
    let dir = scratch("special");
    let fmu = common::fmu_path();
    let small = common::study(common::SMALL_STUDY);
    // Every refusal of the walk, counted, so the count below is the cases checked. Each names
    // the offending path as well as what it is.
    let mut checked = 0;
    let mut refuse = |what: &str, outcome: (Option<i32>, String), path: &Path, needle: &str| {
        let shown = path.display().to_string();
        assert!(
            outcome.1.contains(&shown),
            "{what}: {shown} not in {}",
            outcome.1
        );
        refused(what, outcome, needle);
        checked += 1;
    };
    for (k, special) in Special::ALL.into_iter().enumerate() {
        let bad = dir.join(format!("bad{k}"));
        special.make(&bad);
        let shown = bad.display().to_string();
        let out = dir.join(format!("out{k}"));
        // The study file itself.
        refuse(
            &format!("optimise on a {special:?}"),
            kingpin(&args(&[&"optimise", &bad, &"--out", &out])),
            &bad,
            special.said(false),
        );
        // The FMU a study names, and an input table it names.
        let names_fmu = dir.join(format!("fmu{k}.toml"));
        std::fs::write(
            &names_fmu,
            small.replacen(&fmu.display().to_string(), &shown, 1),
        )
        .unwrap();
        refuse(
            &format!("a study's fmu a {special:?}"),
            kingpin(&args(&[&"optimise", &names_fmu, &"--out", &out])),
            &bad,
            special.said(true),
        );
        let names_input = dir.join(format!("input{k}.toml"));
        std::fs::write(
            &names_input,
            small.replacen(
                "manoeuvre = \"iso7401_step\"",
                &format!("manoeuvre = \"external\"\ninput = \"{shown}\""),
                1,
            ),
        )
        .unwrap();
        refuse(
            &format!("a study's input table a {special:?}"),
            kingpin(&args(&[&"optimise", &names_input, &"--out", &out])),
            &bad,
            special.said(false),
        );
        // simulate's FMU and input table; compare's measured file, simulated run and FMU.
        refuse(
            &format!("simulate a {special:?}"),
            kingpin(&args(&[&"simulate", &bad])),
            &bad,
            special.said(true),
        );
        refuse(
            &format!("simulate --input a {special:?}"),
            kingpin(&args(&[
                &"simulate",
                &fmu,
                &"--set",
                &"manoeuvre=external",
                &"--input",
                &bad,
            ])),
            &bad,
            special.said(false),
        );
        refuse(
            &format!("compare a measured {special:?}"),
            kingpin(&args(&[&"compare", &bad, &"--fmu", &fmu, &"--out", &out])),
            &bad,
            special.said(false),
        );
        let measured = dir.join("measured.csv");
        std::fs::write(
            &measured,
            "time [s],handling.yaw_rate [rad/s]\n0,0\n1,0.1\n",
        )
        .unwrap();
        refuse(
            &format!("compare --simulated a {special:?}"),
            kingpin(&args(&[
                &"compare",
                &measured,
                &"--fmu",
                &fmu,
                &"--simulated",
                &bad,
                &"--out",
                &out,
            ])),
            &bad,
            special.said(false),
        );
        refuse(
            &format!("compare --fmu a {special:?}"),
            kingpin(&args(&[
                &"compare", &measured, &"--fmu", &bad, &"--out", &out,
            ])),
            &bad,
            special.said(true),
        );
        // A results folder whose files are the special thing: the checkpoint --resume reads, and
        // each file the report reads.
        let (_, study, _) = results();
        for name in [
            "checkpoint.json",
            "study.toml",
            "summary.json",
            "pareto.csv",
            "evaluations.csv",
        ] {
            let folder = dir.join(format!("folder{k}-{name}"));
            copy_results(&folder);
            let target = folder.join(name);
            special.make(&target);
            let before = snapshot(&folder);
            let outcome = if name == "checkpoint.json" {
                kingpin(&args(&[&"optimise", study, &"--out", &folder, &"--resume"]))
            } else {
                kingpin(&args(&[&"report", &folder]))
            };
            // A checkpoint may be larger than 300 MB: that one is read and is not a checkpoint.
            let said = match (special, name) {
                (Special::Sparse300M, "checkpoint.json") => "is not a kingpin checkpoint",
                _ => special.said(false),
            };
            refuse(&format!("{name} a {special:?}"), outcome, &target, said);
            assert_eq!(
                changed(&before, &snapshot(&folder)),
                Vec::<String>::new(),
                "{name} a {special:?}: outputs changed"
            );
        }
    }
    assert_eq!(checked, Special::ALL.len() * 13);
}

#[test]
fn a_results_folder_s_damaged_files_are_refused_naming_the_file() {
    let dir = scratch("damaged");
    let (_, _, out) = results();
    let original = |name: &str| std::fs::read_to_string(out.join(name)).unwrap();
    let pareto = original("pareto.csv");
    let evaluations = original("evaluations.csv");
    let summary = original("summary.json");
    let header = |text: &str| format!("{}\n", text.lines().next().unwrap());
    let edited = |edit: fn(&mut Value)| {
        let mut v: Value = serde_json::from_str(&summary).unwrap();
        edit(&mut v["study"]);
        v.to_string()
    };
    let mut huge_generation = evaluations.lines().map(String::from).collect::<Vec<_>>();
    huge_generation[1] = huge_generation[1].replacen('1', "1000000000", 1);
    let cases: Vec<(&str, &str, String, &str)> = vec![
        ("pareto.csv", "empty", String::new(), "no column"),
        (
            "pareto.csv",
            "header only",
            header(&pareto),
            "no front designs",
        ),
        (
            "pareto.csv",
            "cut in a row",
            pareto[..pareto.len() * 2 / 3].to_string(),
            "pareto.csv",
        ),
        ("evaluations.csv", "empty", String::new(), "no column"),
        (
            "evaluations.csv",
            "cut in a row",
            evaluations[..evaluations.len() / 2].to_string(),
            "evaluations.csv",
        ),
        (
            "evaluations.csv",
            "generation 1e9",
            huge_generation.join("\n") + "\n",
            "row 2: generation 1000000000",
        ),
        ("summary.json", "empty", String::new(), "not JSON"),
        (
            "summary.json",
            "another study's",
            edited(|s| s["design"][0] = Value::from("vehicle.mass")),
            "are not those of",
        ),
        (
            "summary.json",
            "a billion generations",
            edited(|s| s["generations"] = Value::from(1_000_000_000u64)),
            "study.generations = 1000000000",
        ),
        ("study.toml", "empty", String::new(), "study.toml"),
    ];
    for (k, (name, what, text, needle)) in cases.iter().enumerate() {
        let folder = dir.join(format!("case{k}"));
        copy_results(&folder);
        std::fs::write(folder.join(name), text).unwrap();
        let before = snapshot(&folder);
        let (code, err) = kingpin(&args(&[&"report", &folder]));
        refused(&format!("{name} {what}"), (code, err.clone()), needle);
        assert!(
            err.contains(name),
            "{name} {what}: the file is not named: {err}"
        );
        assert_eq!(
            changed(&before, &snapshot(&folder)),
            Vec::<String>::new(),
            "{name} {what}: outputs changed"
        );
    }
}

/// `v`, an array, one element shorter.
fn shorten(v: &mut Value) {
    v.as_array_mut().unwrap().pop();
}

/// `v`, an array, one element longer (its first again).
fn lengthen(v: &mut Value) {
    let first = v[0].clone();
    v.as_array_mut().unwrap().push(first);
}

/// The checksum a checkpoint seals its state with: over the state's JSON with sorted keys.
fn reseal(mut file: Value) -> Vec<u8> {
    let state = serde_json::to_vec(&file["state"]).unwrap();
    file["checksum"] = Value::from(format!("{:016x}", fmi::guid::checksum(&state)));
    serde_json::to_vec(&file).unwrap()
}

#[test]
fn resealed_checkpoints_that_cannot_fit_the_run_are_refused_naming_the_field() {
    let dir = scratch("resealed");
    let (_, study, out) = results();
    let sealed: Value =
        serde_json::from_slice(&std::fs::read(out.join("checkpoint.json")).unwrap()).unwrap();
    // The seal itself, recomputed, is accepted: what follows is refused for its content only.
    assert_eq!(
        reseal(sealed.clone()),
        serde_json::to_vec(&sealed).unwrap(),
        "the test's seal is the checkpoint's own"
    );
    type Edit = fn(&mut Value);
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "a member's objectives one short",
            |s| shorten(&mut s["algorithm"]["population"][0]["objectives"]),
            "state.algorithm.population[0].objectives has 1 values",
        ),
        (
            "a member's objectives one long",
            |s| lengthen(&mut s["algorithm"]["population"][2]["objectives"]),
            "state.algorithm.population[2].objectives has 3 values",
        ),
        (
            "a member's constraints emptied",
            |s| s["algorithm"]["population"][1]["constraints"] = Value::Array(vec![]),
            "state.algorithm.population[1].constraints has 0 values",
        ),
        (
            "a member's moments one short",
            |s| shorten(&mut s["algorithm"]["population"][3]["moments"]),
            "state.algorithm.population[3].moments",
        ),
        (
            "a member's design one short",
            |s| shorten(&mut s["algorithm"]["population"][0]["x"]),
            "state.algorithm.population[0].x has 1 design variables",
        ),
        (
            "an evaluation's design one short",
            |s| shorten(&mut s["evaluations"][5][1]),
            "state.evaluations[5] (the design) has 1 design variables",
        ),
        (
            "an evaluation's objectives one long",
            |s| lengthen(&mut s["evaluations"][7][2]),
            "state.evaluations[7] (objectives) has 3 values",
        ),
        (
            "an evaluation's constraints one long",
            |s| lengthen(&mut s["evaluations"][0][4]),
            "state.evaluations[0] (constraints)",
        ),
        (
            "an evaluation's generation out of order",
            |s| s["evaluations"][3][0] = Value::from(3),
            "state.evaluations",
        ),
        (
            "the reference point one short",
            |s| shorten(&mut s["reference"]),
            "state.reference has 1 values",
        ),
        (
            "the reference point one long",
            |s| lengthen(&mut s["reference"]),
            "state.reference has 3 values",
        ),
        (
            "a hypervolume too few",
            |s| shorten(&mut s["history"]),
            "state.history has",
        ),
        (
            "an evaluation dropped",
            |s| shorten(&mut s["evaluations"]),
            "state.evaluations has",
        ),
        (
            "the generation retyped",
            |s| s["algorithm"]["generation"] = Value::from("three"),
            "at state.algorithm.generation",
        ),
        (
            "an objective retyped",
            |s| s["algorithm"]["population"][4]["objectives"][0] = Value::from(-1.5),
            "at state.algorithm.population[4].objectives[0]",
        ),
        (
            "an evaluation record retyped",
            |s| s["evaluations"][2] = Value::from("gone"),
            "at state.evaluations[2]",
        ),
        (
            "a rank beyond the population",
            |s| s["algorithm"]["population"][0]["rank"] = Value::from(1000),
            "state.algorithm.population[0].rank = 1000",
        ),
    ];
    for (k, (what, edit, needle)) in cases.iter().enumerate() {
        let folder = dir.join(format!("case{k}"));
        copy_results(&folder);
        let mut file = sealed.clone();
        edit(&mut file["state"]);
        std::fs::write(folder.join("checkpoint.json"), reseal(file)).unwrap();
        let before = snapshot(&folder);
        let (code, err) = kingpin(&args(&[&"optimise", study, &"--out", &folder, &"--resume"]));
        refused(what, (code, err.clone()), needle);
        assert!(err.contains("checkpoint.json"), "{what}: {err}");
        assert_eq!(
            changed(&before, &snapshot(&folder)),
            Vec::<String>::new(),
            "{what}: outputs changed"
        );
    }
}

#[test]
fn a_table_s_huge_cell_or_column_name_is_echoed_cut_with_its_length() {
    let dir = scratch("huge-cells");
    let fmu = common::fmu_path();
    let long = "x".repeat(50_000_000);
    for (what, text, needle) in [
        (
            "a 50 MB cell",
            format!("time,steering.wheel_angle\n0,{long}\n"),
            "row 2, column \"steering.wheel_angle\": \"xxx",
        ),
        (
            "a 50 MB column name",
            format!("time,{long}\n0,1\n"),
            "column \"xxx",
        ),
    ] {
        let table = dir.join("table.csv");
        std::fs::write(&table, text).unwrap();
        let (code, err) = kingpin(&args(&[
            &"simulate",
            &fmu,
            &"--set",
            &"manoeuvre=external",
            &"--input",
            &table,
        ]));
        refused(what, (code, err.clone()), needle);
        assert!(
            err.contains("(50000000 characters)") && err.len() < 1000,
            "{what}: a {} byte message",
            err.len()
        );
    }
}
