//! `kingpin optimise` on hostile command lines and hostile environments: bad options, a full or
//! closed standard output, huge names, tables and sample counts — each refused with exit code 2 and
//! a message naming the offending thing, briefly and without a panic.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod hostile_study;
mod limited;

use std::path::Path;
use std::process::Command;

use hostile_study::base;

/// Run `cmd` under the limits and check it is refused: exit code 2 with `needle` in its message,
/// which is returned.
fn refused_command(cmd: Command, what: &str, needle: &str) -> String {
    let out = limited::output_within(cmd, limited::SECONDS)
        .unwrap_or_else(|| panic!("{what}: not refused within {} s", limited::SECONDS));
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{what}: {err}");
    assert!(err.contains(needle), "{what}: {needle:?} not in {err}");
    err
}

#[test]
fn hostile_command_lines_are_refused_with_exit_code_2() {
    let dir = limited::scratch("cli");
    let file = dir.join("study.toml");
    std::fs::write(&file, base()).unwrap();
    for (args, needle) in [
        (vec!["--threads", "0"], "--threads 0"),
        (
            vec!["--threads", "-1"],
            "'-1' for '--threads <THREADS>': -1 is negative",
        ),
        (
            vec!["--seed", "-1"],
            "'-1' for '--seed <SEED>': -1 is negative",
        ),
        (vec!["--population", "-8"], "-8 is negative"),
        (vec!["--seed", "1e3"], "\"1e3\" is not a whole number"),
        (vec!["--threads", "100000"], "--threads 100000"),
        (vec!["--population", "6"], "nsga2.population"),
        (vec!["--generations", "0"], "nsga2.generations"),
        (vec!["--budget", "huge"], "--budget huge"),
        (
            vec!["--mpi-batch", "0", "--mpi"],
            "--mpi-batch 0: give at least 1 run",
        ),
    ] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.arg("optimise")
            .arg(&file)
            .arg("--out")
            .arg(dir.join("out"))
            .args(&args);
        refused_command(cmd, &format!("{args:?}"), needle);
    }
    for (args, needle) in [
        (vec!["--step", "1e-300"], "communication steps"),
        (
            vec!["--tolerance", "0"],
            "--tolerance 0 is not a number in [1e-12, 1)",
        ),
        (
            vec!["--tolerance", "nan"],
            "--tolerance NaN is not a number in [1e-12, 1)",
        ),
        (
            vec!["--tolerance", "2"],
            "--tolerance 2 is not a number in [1e-12, 1)",
        ),
        (
            vec!["--tolerance", "1e-300"],
            "--tolerance 1e-300 is not a number in [1e-12, 1)",
        ),
        (vec!["--step", "nan"], "positive step"),
        (vec!["--stop-time", "inf"], "finite times"),
        (
            vec!["--step", "-1"],
            "a positive step (got start 0, stop 5, step -1)",
        ),
    ] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.arg("simulate").arg(common::fmu_path()).args(&args);
        refused_command(cmd, &format!("{args:?}"), needle);
    }
    // compare: an offset that leaves nothing of the test after 0 s, or needs 10^302 steps, is
    // blamed on --offset in short numbers.
    let measured = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/examples/measured-step.csv");
    for (args, needle) in [
        (
            vec!["--offset", "1e300"],
            "--offset 1e300 s: the runs would last to 1e300 s, 1e302 communication steps",
        ),
        (
            vec!["--offset", "-1e300"],
            "--offset -1e300 s puts the measured test at -1e300 … -1e300 s",
        ),
        (
            vec!["--offset", "nan"],
            "--offset NaN: give a finite number",
        ),
        (
            vec!["--step", "-1"],
            "a positive step (got start 0, stop 6, step -1)",
        ),
    ] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.arg("compare")
            .arg(&measured)
            .arg("--fmu")
            .arg(common::fmu_path())
            .arg("--out")
            .arg(dir.join("compare"))
            .args(&args);
        let err = refused_command(cmd, &format!("{args:?}"), needle);
        assert!(err.len() < 400, "{args:?}: a {} byte message", err.len());
    }
    // A TMPDIR that does not exist is an error, not created with its parents.
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .args(["--stop-time", "0.1"])
        .env("TMPDIR", "/nonexistent/kingpin-tmp");
    let out = limited::output_within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("cannot unpack the FMU into /nonexistent/kingpin-tmp/"),
        "{err}"
    );
    assert!(!Path::new("/nonexistent").exists());
    // A negative number is a value, not an option.
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate").arg(common::fmu_path()).args([
        "--set",
        "vehicle.speed=-1",
        "--stop-time",
        "0.1",
    ]);
    let out = limited::output_within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(
            "--set vehicle.speed: -1 m/s is outside the variable's range [1, 70] m/s (-3.6 km/h; the range is [3.6, 252] km/h)"
        ),
        "{err}"
    );
}

#[test]
fn a_full_standard_output_or_a_closed_pipe_ends_without_a_panic() {
    let dir = limited::scratch("stdout");
    let args = |out: &str| {
        vec![
            "optimise".to_string(),
            "--problem".into(),
            "zdt1".into(),
            "--generations".into(),
            "3".into(),
            "--population".into(),
            "8".into(),
            "--out".into(),
            dir.join(out).display().to_string(),
        ]
    };
    let full = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args("full"))
        .stdout(std::fs::File::create("/dev/full").expect("/dev/full"))
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&full.stderr);
    assert_eq!(full.status.code(), Some(2), "{err}");
    assert!(
        err.contains("cannot write to standard output: No space left on device"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    // A pipe whose reader is gone before kingpin starts (as `kingpin … | head -c0`).
    let mut fds = [0; 2];
    // SAFETY: pipe(2) fills the two descriptors; the read end is closed at once, and the write end
    // becomes the child's standard output (owned by the Stdio from here on).
    let stdout = unsafe {
        assert_eq!(libc::pipe(fds.as_mut_ptr()), 0);
        libc::close(fds[0]);
        <std::process::Stdio as std::os::fd::FromRawFd>::from_raw_fd(fds[1])
    };
    let out = Command::new(env!("CARGO_BIN_EXE_kingpin"))
        .args(args("pipe"))
        .stdout(stdout)
        .output()
        .expect("run");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success(),
        "a closed pipe must not look like success"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn huge_names_bad_input_tables_and_absurd_sample_counts_are_refused_briefly() {
    let dir = limited::scratch("huge");
    // A 3 MB variable name (within the 4 MiB a study file may have): refused, with a short message.
    let name = "x".repeat(3 << 20);
    let file = dir.join("huge.toml");
    std::fs::write(
        &file,
        base().replace(
            "name = \"suspension.fl.static_camber\"",
            &format!("name = \"{name}\""),
        ),
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&file)
        .arg("--out")
        .arg(dir.join("out"));
    let out =
        limited::output_within(cmd, limited::SECONDS).expect("a huge name must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
    assert!(
        err.contains("design[0].name"),
        "{}",
        &err[..err.len().min(300)]
    );
    assert!(err.len() < 2000, "a {} byte message", err.len());
    // Through simulate --set (an argument may hold at most 128 KiB).
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .arg("--set")
        .arg(format!("{}=1", &name[..100_000]));
    let out = limited::output_within(cmd, limited::SECONDS)
        .expect("a huge --set name must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        err.len() < 2000 && err.contains("the FMU has no variable \"xxx"),
        "{}",
        &err[..err.len().min(300)]
    );
    // A 100 000-character dotted key: the parser's reason (its recursion limit) is kept whole and
    // the quoted line is cut.
    let dotted = dir.join("dotted.toml");
    std::fs::write(
        &dotted,
        format!("{}\n{} = [1, 2\n", base(), vec!["a"; 50_000].join(".")),
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&dotted)
        .arg("--out")
        .arg(dir.join("dotted-out"));
    let out = limited::output_within(cmd, limited::SECONDS)
        .expect("a long dotted key must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
    assert!(
        err.len() < 1000
            && err.contains("max recursion depth met")
            && err.contains("the line reads: a.a.a"),
        "{}",
        &err[..err.len().min(400)]
    );
    // A 1 MB quantity string: refused at once, its echo cut to 200 characters with its length.
    let huge = dir.join("huge-unit.toml");
    std::fs::write(
        &huge,
        base().replacen(
            "min = \"0 deg\"",
            &format!("min = \"{} deg\"", "1".repeat(1_000_000)),
            1,
        ),
    )
    .unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("optimise")
        .arg(&huge)
        .arg("--out")
        .arg(dir.join("huge-out"));
    let out =
        limited::output_within(cmd, limited::SECONDS).expect("a 1 MB quantity must not take 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", &err[..err.len().min(300)]);
    assert!(
        err.len() < 1000 && err.contains("(1000004 characters)"),
        "{}",
        &err[..err.len().min(400)]
    );
    // NaN in an input table's time column.
    let table = dir.join("input.csv");
    std::fs::write(&table, "time,steering.wheel_angle\n0,0\nnan,0.1\n1,0.2\n").unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .args(["--set", "manoeuvre=external", "--input"])
        .arg(&table);
    let out = limited::output_within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("row 3") && err.contains("finite"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // An input table asking for 100 rad of steering: refused before any step, naming the cell.
    std::fs::write(&table, "time,steering.wheel_angle\n0,0\n1,100\n").unwrap();
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.arg("simulate")
        .arg(common::fmu_path())
        .args(["--set", "manoeuvre=external", "--input"])
        .arg(&table);
    let out = limited::output_within(cmd, limited::SECONDS).expect("a refusal within 10 s");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains(
            "row 3, column \"steering.wheel_angle\": 100 rad is outside the input's range"
        ),
        "{err}"
    );
    // sensitivity --samples beyond what it can hold.
    for samples in ["1e12", "1000000000000", "2"] {
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
        cmd.args(["sensitivity", "--samples", samples]);
        let out = limited::output_within(cmd, limited::SECONDS).expect("a refusal within 10 s");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "--samples {samples}: {err}");
        assert!(err.contains("samples"), "{err}");
    }
}
