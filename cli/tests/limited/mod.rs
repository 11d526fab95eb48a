//! Running `kingpin` as a hostile-input test does: with at most [`MEMORY`] of data (RLIMIT_DATA
//! on the child) and [`SECONDS`] of time, and comparing a folder's outputs before and after.
#![allow(dead_code)]

use std::ffi::OsString;
use std::os::unix::process::CommandExt;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

pub const MEMORY: u64 = 512 << 20;
pub const SECONDS: u64 = 10;

/// A fresh scratch folder for `name`.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("kingpin-limited-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `kingpin ARGS` spawned with at most [`MEMORY`] of data, stdin closed and stderr piped.
pub fn spawn(args: &[OsString]) -> Child {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_kingpin"));
    cmd.args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    limit(&mut cmd);
    cmd.spawn().expect("spawn kingpin")
}

/// At most [`MEMORY`] of data for the process `cmd` starts.
pub fn limit(cmd: &mut Command) {
    // SAFETY: setrlimit is async-signal-safe; nothing else runs between fork and exec.
    unsafe {
        cmd.pre_exec(|| {
            let limit = libc::rlimit {
                rlim_cur: MEMORY,
                rlim_max: MEMORY,
            };
            if libc::setrlimit(libc::RLIMIT_DATA, &limit) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
}

/// How a limited run ended.
pub enum Ended {
    /// It exited by itself: its exit code (None: killed by a signal) and stderr.
    Exited(Option<i32>, String),
    /// `started` appeared first: it was sent SIGTERM, and this is how it ended then.
    Started(Option<i32>, String),
    /// Neither within [`SECONDS`]: it was killed.
    Hung,
}

/// Wait for `child` to exit within [`SECONDS`]; once `started` exists, stop it with SIGTERM.
pub fn finish(mut child: Child, started: Option<&Path>) -> Ended {
    let start = Instant::now();
    loop {
        if child.try_wait().expect("wait").is_some() {
            let out = child.wait_with_output().expect("output");
            let err = String::from_utf8_lossy(&out.stderr).into_owned();
            return Ended::Exited(out.status.code(), err);
        }
        if started.is_some_and(Path::exists) {
            // SAFETY: kill(2) on our own child's pid.
            unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
            return match finish(child, None) {
                Ended::Exited(code, err) => Ended::Started(code, err),
                other => other,
            };
        }
        if start.elapsed() > Duration::from_secs(SECONDS) {
            let _ = child.kill();
            let _ = child.wait();
            return Ended::Hung;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// `kingpin ARGS` with at most [`MEMORY`] of data and [`SECONDS`] of time: (exit code, stderr).
/// A child still running then is killed and reported as None.
pub fn kingpin(args: &[OsString]) -> (Option<i32>, String) {
    match finish(spawn(args), None) {
        Ended::Exited(code, err) | Ended::Started(code, err) => (code, err),
        Ended::Hung => (None, format!("still running after {SECONDS} s")),
    }
}

/// Arguments from anything that is one.
pub fn args(list: &[&dyn AsRef<std::ffi::OsStr>]) -> Vec<OsString> {
    list.iter().map(|a| a.as_ref().to_os_string()).collect()
}

/// Every output file of `dir` with its bytes (what a refusal must leave as it was; the hidden
/// lock file holds the pid of whoever last held the folder).
pub fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| std::fs::symlink_metadata(p).is_ok_and(|m| m.is_file()))
        .filter(|p| {
            !p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with('.'))
        })
        .map(|p| {
            let bytes = std::fs::read(&p).unwrap();
            (p, bytes)
        })
        .collect();
    files.sort();
    files
}

/// The files that differ between two snapshots, by name.
pub fn changed(before: &[(PathBuf, Vec<u8>)], after: &[(PathBuf, Vec<u8>)]) -> Vec<String> {
    let names = |s: &[(PathBuf, Vec<u8>)]| s.iter().map(|(p, _)| p.clone()).collect::<Vec<_>>();
    if names(before) != names(after) {
        return vec![format!("{:?} became {:?}", names(before), names(after))];
    }
    before
        .iter()
        .zip(after)
        .filter(|(a, b)| a.1 != b.1)
        .map(|(a, _)| a.0.display().to_string())
        .collect()
}

/// Run `cmd` to its end with at most [`MEMORY`] of data and its output captured, or kill it after
/// `seconds` (None): a refusal must come before any run.
pub fn output_within(mut cmd: Command, seconds: u64) -> Option<std::process::Output> {
    limit(&mut cmd);
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn kingpin");
    let start = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if start.elapsed().as_secs() >= seconds {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    Some(child.wait_with_output().expect("output"))
}
