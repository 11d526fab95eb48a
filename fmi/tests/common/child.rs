//! Running one test of the current test binary alone in a child process, so that a crash fails the
//! test instead of killing the runner and per-process measurements (RSS) see only that test. Shared
//! by the `fmi` and the vehicle package's tests.
#![allow(dead_code, clippy::expect_used)]

/// Run the test `name` of this test binary alone in a child process with `env` set, and return what
/// it printed; panics (failing the caller) if the child failed or crashed.
pub fn run_in_child(name: &str, env: &str) -> String {
    let exe = std::env::current_exe().expect("exe");
    let out = std::process::Command::new(exe)
        .args(["--exact", name, "--nocapture", "--test-threads=1"])
        .env(env, "1")
        .output()
        .expect("spawn child");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.status.success(),
        "{name} failed or crashed ({:?}):\n{text}",
        out.status
    );
    text
}
