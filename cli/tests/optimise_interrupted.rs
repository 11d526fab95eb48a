//! `kingpin optimise` interrupted and obstructed: damaged or foreign checkpoints are refused and
//! leave every output untouched, a second run on the same folder is refused naming the first,
//! SIGTERM in every phase leaves the last checkpoint intact, and a full disk or a read-only folder is
//! named with its cause and leaves no partial file.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;
mod optimise_run;

use std::path::PathBuf;

use common::{SMALL_STUDY as SMALL, study};
use optimise_run::{optimise_cmd, run, succeeded};

#[test]
fn damaged_or_foreign_checkpoints_are_refused_and_leave_every_output_untouched() {
    let text = study(SMALL);
    let (code, log, out) = run("damage", &text, &["--threads", "1"]);
    assert_eq!(code, Some(0), "{log}");
    let good = std::fs::read(out.join("checkpoint.json")).unwrap();
    let v: serde_json::Value = serde_json::from_slice(&good).unwrap();
    let text_of = |b: &[u8]| String::from_utf8(b.to_vec()).unwrap();
    // A checkpoint of another study (another seed) in the same folder.
    let (code, log, other) = run("damage-other", &text.replace("seed = 7", "seed = 8"), &[]);
    assert_eq!(code, Some(0), "{log}");
    let foreign = std::fs::read(other.join("checkpoint.json")).unwrap();
    let mut dropped = v.clone();
    dropped["state"]["algorithm"]["population"]
        .as_array_mut()
        .unwrap()
        .pop();
    let mut generation = v.clone();
    generation["state"]["algorithm"]["generation"] = 9_223_372_036_854_775_808u64.into();
    let mut copied = v.clone();
    let first = copied["state"]["algorithm"]["population"][0]["x"].clone();
    copied["state"]["algorithm"]["population"][1]["x"] = first;
    let mut outside = v.clone();
    outside["state"]["algorithm"]["population"][0]["x"][0] = 4_700_000_000_000_000_000u64.into();
    let digit = {
        let s = text_of(&good);
        let at = s.find("\"history\":[").unwrap() + 11;
        let d = s.as_bytes()[at];
        let swapped = if d == b'1' { '2' } else { '1' };
        format!("{}{swapped}{}", &s[..at], &s[at + 1..]).into_bytes()
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("one digit changed", digit, "does not match its checksum"),
        (
            "a member dropped",
            serde_json::to_vec(&dropped).unwrap(),
            "does not match its checksum",
        ),
        (
            "generation 2^63",
            serde_json::to_vec(&generation).unwrap(),
            "does not match its checksum",
        ),
        (
            "a member's x copied",
            serde_json::to_vec(&copied).unwrap(),
            "does not match its checksum",
        ),
        (
            "truncated",
            good[..good.len() / 2].to_vec(),
            "is not a kingpin checkpoint",
        ),
        ("another study's", foreign, "belongs to another study"),
        (
            "resealed without a member",
            reseal(dropped),
            "state.algorithm.population has 7 members; the run has 8",
        ),
        (
            "resealed with generation 2^63",
            reseal(generation),
            "is not within 1 … 3",
        ),
        (
            "resealed outside the bounds",
            reseal(outside),
            "outside the design bounds",
        ),
        (
            "not JSON",
            b"\x00\xffgarbage".to_vec(),
            "is not a kingpin checkpoint",
        ),
    ];
    let before = outputs(&out);
    for (what, bytes, needle) in cases {
        std::fs::write(out.join("checkpoint.json"), &bytes).unwrap();
        let resumed = optimise_cmd(&out.parent().unwrap().join("study.toml"), &out)
            .arg("--resume")
            .output()
            .expect("resume");
        let err = String::from_utf8_lossy(&resumed.stderr);
        assert_eq!(resumed.status.code(), Some(2), "{what}: {err}");
        assert!(err.contains(needle), "{what}: {needle:?} not in {err}");
        assert!(err.contains("nothing was changed"), "{what}: {err}");
        let mut after = outputs(&out);
        after.retain(|(n, _)| n != "checkpoint.json");
        let mut expected = before.clone();
        expected.retain(|(n, _)| n != "checkpoint.json");
        assert!(after == expected, "{what}: an output changed");
        assert!(!out.join("checkpoint.json.tmp").exists());
    }
}

#[test]
fn a_second_run_on_the_same_folder_is_refused_naming_the_first() {
    let text = study(&SMALL.replace("generations = 3", "generations = 40"));
    let (_, _, out) = run("lock-setup", "not a study", &[]);
    let file = out.parent().unwrap().join("study.toml");
    std::fs::write(&file, &text).unwrap();
    let mut first = optimise_cmd(&file, &out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("first run");
    common::wait_for_checkpoint(&mut first, &out, 1);
    let second = optimise_cmd(&file, &out).output().expect("second run");
    let err = String::from_utf8_lossy(&second.stderr);
    let _ = first.kill();
    let _ = first.wait();
    assert_eq!(second.status.code(), Some(2), "{err}");
    assert!(
        err.contains(&format!("process {} is writing this folder", first.id())),
        "{err}"
    );
    // The lock goes with its holder, even when it is killed: the folder is free again.
    std::fs::write(&file, study(SMALL)).unwrap();
    let third = optimise_cmd(&file, &out).output().expect("third run");
    succeeded(&third);
}

/// Send SIGTERM to `child` and return how long it took to exit, and its stderr.
fn terminate(child: std::process::Child) -> (std::time::Duration, String) {
    let pid = child.id() as i32;
    let sent = std::time::Instant::now();
    // SAFETY: kill(2) on our own child's pid.
    assert_eq!(unsafe { libc::kill(pid, libc::SIGTERM) }, 0);
    let out = child.wait_with_output().expect("wait");
    (
        sent.elapsed(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn sigterm_in_every_phase_stops_with_the_last_checkpoint_intact() {
    // Runs of about 0.1 s each on one thread, so every phase lasts long enough to be hit. The 20 s
    // bounds are hang guards, not timings: the latencies are printed (tens of ms on 2 cores).
    let text = study(
        &SMALL
            .replace("generations = 3", "generations = 4")
            .replace("stop_time = 2.5", "stop_time = 60")
            .replace("validation_samples = 4", "validation_samples = 12"),
    );
    let (_, _, out) = run("sigterm", "not a study", &[]);
    let file = out.parent().unwrap().join("study.toml");
    std::fs::write(&file, &text).unwrap();
    let spawn = || {
        optimise_cmd(&file, &out)
            .args(["--threads", "1"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("spawn")
    };
    // During the first generation: nothing to resume yet, and it says so.
    let _ = std::fs::remove_dir_all(&out);
    let child = spawn();
    let started = std::time::Instant::now();
    while !out.join(".kingpin.lock").exists() && started.elapsed().as_secs() < 30 {
        std::thread::sleep(std::time::Duration::from_millis(10));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    let (took, err) = terminate(child);
    eprintln!("SIGTERM latency, first generation: {took:?}");
    assert!(took.as_secs_f64() < 20.0, "first generation: {took:?}");
    assert!(err.contains("during the first generation"), "{err}");
    // During a later generation: the last complete generation's checkpoint is intact.
    let _ = std::fs::remove_dir_all(&out);
    let mut child = spawn();
    let reached = common::wait_for_checkpoint(&mut child, &out, 2);
    assert!(reached < 4, "the run ended before it could be interrupted");
    let (took, err) = terminate(child);
    eprintln!("SIGTERM latency, generations: {took:?}");
    assert!(took.as_secs_f64() < 20.0, "generations: {took:?}");
    assert!(
        err.contains("interrupted (SIGTERM) after generation"),
        "{err}"
    );
    assert!(common::checkpoint_generation(&out) >= 2);
    // During the validation of the front: the final checkpoint is intact.
    let _ = std::fs::remove_dir_all(&out);
    let mut child = spawn();
    common::wait_for_checkpoint(&mut child, &out, 4);
    std::thread::sleep(std::time::Duration::from_millis(300));
    let (took, err) = terminate(child);
    eprintln!("SIGTERM latency, validation: {took:?}");
    assert!(took.as_secs_f64() < 20.0, "validation: {took:?}");
    assert!(
        err.contains("interrupted (SIGTERM) after generation 4"),
        "{err}"
    );
    assert!(
        !out.join("pareto.csv").exists(),
        "no output before the validation is complete"
    );
    // And the run continues from there.
    let resumed = optimise_cmd(&file, &out)
        .arg("--resume")
        .output()
        .expect("resume");
    succeeded(&resumed);
    assert!(out.join("pareto.csv").exists());
}

/// A tmpfs of `options` mounted at a fresh directory, unmounted on drop; None where this process
/// may not mount (not root): the caller skips, except under CI, where it must work.
struct Tmpfs(PathBuf);

impl Tmpfs {
    fn mount(name: &str, options: &str) -> Option<Tmpfs> {
        let dir = std::env::temp_dir().join(format!("kingpin-tmpfs-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let ok = std::process::Command::new("mount")
            .args(["-t", "tmpfs", "-o", options, "tmpfs"])
            .arg(&dir)
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            assert!(
                std::env::var_os("CI").is_none(),
                "CI runs as root and must be able to mount a tmpfs"
            );
            eprintln!("skipped: cannot mount a tmpfs here (not root)");
            return None;
        }
        Some(Tmpfs(dir))
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = std::process::Command::new("umount").arg(&self.0).status();
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn a_full_disk_or_a_read_only_folder_is_named_with_its_cause_and_leaves_no_partial_file() {
    let text = study(&SMALL.replace("generations = 3", "generations = 40"));
    let (_, _, scratch) = run("disk", "not a study", &[]);
    let file = scratch.parent().unwrap().join("study.toml");
    std::fs::write(&file, &text).unwrap();
    let optimise = |out: &std::path::Path| optimise_cmd(&file, out).output().expect("run");
    if let Some(full) = Tmpfs::mount("full", "size=16k") {
        let out = full.0.join("out");
        let run = optimise(&out);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{err}");
        assert!(err.contains("No space left on device"), "{err}");
        assert!(
            err.contains("checkpoint.json.tmp"),
            "the message names the file: {err}"
        );
        assert!(
            !out.join("checkpoint.json.tmp").exists(),
            "a partial file was left behind"
        );
        assert!(
            common::checkpoint_generation(&out) >= 1,
            "the last complete checkpoint is intact"
        );
    }
    if let Some(read_only) = Tmpfs::mount("ro", "ro,size=16k") {
        let out = read_only.0.join("out");
        let run = optimise(&out);
        let err = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{err}");
        assert!(err.contains("Read-only file system"), "{err}");
        assert!(
            err.contains(&out.display().to_string()),
            "the message names the folder: {err}"
        );
    }
}

/// Re-seal an edited checkpoint state with a correct checksum (as other code might), so that the
/// content checks rather than the checksum must refuse it.
fn reseal(mut v: serde_json::Value) -> Vec<u8> {
    let state = serde_json::to_vec(&v["state"]).unwrap();
    v["checksum"] = format!("{:016x}", fmi::guid::checksum(&state)).into();
    serde_json::to_vec(&v).unwrap()
}

/// Every output file of a run folder, by name, with its bytes.
fn outputs(out: &std::path::Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(out)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file() && !p.ends_with(".kingpin.lock"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect();
    files.sort();
    files
}
