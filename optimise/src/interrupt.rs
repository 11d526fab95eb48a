//! Ctrl-C (SIGINT) and SIGTERM (sent by `kill`, Slurm's `scancel`, and by `mpirun` to every rank
//! when one of them dies). The first signal is only recorded (async-signal-safe); the runs in flight
//! see it at their next communication step and stop, the generation in progress is abandoned, and the
//! run ends with its last complete checkpoint. A second signal exits at once (`_exit`, also
//! async-signal-safe), for an FMU stuck inside one step. An MPI master stops at once and says which
//! ranks and designs were in flight.

use std::sync::atomic::{AtomicI32, Ordering};

static RECEIVED: AtomicI32 = AtomicI32::new(0);

extern "C" fn record(signal: libc::c_int) {
    if RECEIVED.swap(signal, Ordering::SeqCst) != 0 {
        // SAFETY: _exit is async-signal-safe; the first signal already asked for an orderly stop.
        unsafe { libc::_exit(128 + signal) };
    }
}

/// Record SIGINT and SIGTERM from now on.
pub fn install() {
    for signal in [libc::SIGINT, libc::SIGTERM] {
        // SAFETY: the handler only stores to an atomic, which is async-signal-safe.
        unsafe { libc::signal(signal, record as *const () as libc::sighandler_t) };
    }
}

/// The signal received since `install`, by name.
pub fn received() -> Option<&'static str> {
    match RECEIVED.load(Ordering::SeqCst) {
        0 => None,
        libc::SIGINT => Some("SIGINT"),
        libc::SIGTERM => Some("SIGTERM"),
        _ => Some("a signal"),
    }
}
