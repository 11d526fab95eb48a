//! How long `kingpin` takes to end after one SIGTERM, in each phase of a study run and in the other
//! long commands, calibrate among them (issue 23: within about a second in every phase). A run of the small test study
//! with 60 s load cases on one thread, so that every phase lasts long enough to be hit; each
//! phase three times, the median against the 1 s target. `scripts/bench-signals` runs it.

// A measurement harness: a failure to start a child is a loud failure.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

const TARGET: f64 = 1.0;

fn kingpin() -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.stdout(Stdio::null()).stderr(Stdio::piped());
    cmd
}

/// SIGTERM to `child` once `ready` holds (polled every 5 ms, up to a minute): seconds to its exit
/// and the last line it printed, or None if the phase never came.
fn terminate(mut child: Child, ready: &dyn Fn() -> bool) -> Option<(f64, String)> {
    let waiting = Instant::now();
    while !ready() {
        if child.try_wait().ok().flatten().is_some() || waiting.elapsed().as_secs() > 60 {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let sent = Instant::now();
    // SAFETY: kill(2) on our own child's pid.
    unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    let out = child.wait_with_output().ok()?;
    let err = String::from_utf8_lossy(&out.stderr);
    Some((
        sent.elapsed().as_secs_f64(),
        err.lines().last().unwrap_or("").chars().take(90).collect(),
    ))
}

fn generation(out: &Path) -> u64 {
    if out.join("checkpoint.json").exists() {
        common::checkpoint_generation(out)
    } else {
        0
    }
}

fn main() {
    let dir = std::env::temp_dir().join(format!("kingpin-bench-signals-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        common::study(
            &common::SMALL_STUDY
                .replace("generations = 3", "generations = 4")
                .replace("stop_time = 2.5", "stop_time = 60")
                .replace("validation_samples = 4", "validation_samples = 12"),
        ),
    )
    .expect("study");
    let out: PathBuf = dir.join("out");
    let optimise = |extra: &[&str]| {
        let mut cmd = kingpin();
        cmd.arg("optimise")
            .arg(&study)
            .arg("--out")
            .arg(&out)
            .args(["--threads", "1"])
            .args(extra);
        cmd
    };
    let started = |at: Instant, ms: u64| move || at.elapsed() > Duration::from_millis(ms);
    type Phase<'a> = (&'a str, Box<dyn Fn() -> Option<(f64, String)> + 'a>);
    let phases: Vec<Phase> = vec![
        (
            "optimise: start-up (study, FMU)",
            Box::new(|| {
                let _ = std::fs::remove_dir_all(&out);
                let child = optimise(&[]).spawn().ok()?;
                terminate(child, &started(Instant::now(), 20))
            }),
        ),
        (
            "optimise: first generation",
            Box::new(|| {
                let _ = std::fs::remove_dir_all(&out);
                let at = Instant::now();
                let child = optimise(&[]).spawn().ok()?;
                terminate(child, &|| {
                    out.join(".kingpin.lock").exists() && at.elapsed() > Duration::from_millis(500)
                })
            }),
        ),
        (
            "optimise: a later generation",
            Box::new(|| {
                let _ = std::fs::remove_dir_all(&out);
                let child = optimise(&[]).spawn().ok()?;
                terminate(child, &|| generation(&out) >= 2)
            }),
        ),
        (
            "optimise: validation of the front",
            Box::new(|| {
                let _ = std::fs::remove_dir_all(&out);
                let child = optimise(&[]).spawn().ok()?;
                let since = std::cell::Cell::new(None::<Instant>);
                terminate(child, &|| {
                    if generation(&out) < 4 {
                        return false;
                    }
                    let t = since.get().unwrap_or_else(Instant::now);
                    since.set(Some(t));
                    t.elapsed() > Duration::from_millis(300)
                })
            }),
        ),
        (
            "optimise --resume: reading the checkpoint",
            Box::new(|| {
                let child = optimise(&["--resume"]).spawn().ok()?;
                terminate(child, &started(Instant::now(), 30))
            }),
        ),
        (
            "report: the histories of the front",
            Box::new(|| {
                // A finished run to report on (the phases before leave none).
                if !out.join("pareto.csv").exists() {
                    optimise(&["--resume"]).status().ok()?;
                }
                let child = kingpin().arg("report").arg(&out).spawn().ok()?;
                terminate(child, &started(Instant::now(), 60))
            }),
        ),
        (
            "simulate: a 10^5 s run",
            Box::new(|| {
                let child = kingpin()
                    .arg("simulate")
                    .arg(common::fmu_path())
                    .args(["--stop-time", "100000", "--out"])
                    .arg(dir.join("long.csv"))
                    .spawn()
                    .ok()?;
                terminate(child, &started(Instant::now(), 500))
            }),
        ),
        (
            "calibrate: the worked example, 200 starts",
            Box::new(|| {
                let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
                let text =
                    std::fs::read_to_string(root.join("docs/examples/calibration/calibrate.toml"))
                        .ok()?
                        .replace("iterations = 30", "iterations = 30\nstarts = 200");
                let file = dir.join("calibrate.toml");
                std::fs::write(&file, text).ok()?;
                let child = kingpin()
                    .current_dir(&root)
                    .arg("calibrate")
                    .arg(&file)
                    .arg("--out")
                    .arg(dir.join("calibrate"))
                    .spawn()
                    .ok()?;
                terminate(child, &started(Instant::now(), 1500))
            }),
        ),
    ];
    println!(
        "{:<44} {:>9} {:>9} {:>9} {:>8}  last message",
        "phase (SIGTERM once)", "run 1 s", "run 2 s", "run 3 s", "median/1s"
    );
    for (name, phase) in &phases {
        let runs: Vec<(f64, String)> = (0..3).filter_map(|_| phase()).collect();
        let mut times: Vec<f64> = runs.iter().map(|r| r.0).collect();
        let shown: Vec<String> = times.iter().map(|t| format!("{t:9.3}")).collect();
        times.sort_by(f64::total_cmp);
        let median = times.get(times.len() / 2).copied().unwrap_or(f64::NAN);
        println!(
            "{name:<44} {} {:>8.2}  {}",
            shown.join(" "),
            median / TARGET,
            runs.last()
                .map_or("(the phase was not reached)", |r| r.1.as_str())
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
