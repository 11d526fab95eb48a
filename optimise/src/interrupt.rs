//! Ctrl-C (SIGINT) and SIGTERM (sent by `kill`, Slurm's `scancel`, and by `mpirun` to every rank
//! when one of them dies): the handler only records the signal, which is async-signal-safe; the run
//! loops act on it. A threaded run stops after the generation in progress, once its checkpoint is
//! written; an MPI master stops at once and says which ranks and designs were in flight.

use std::sync::atomic::{AtomicI32, Ordering};

static RECEIVED: AtomicI32 = AtomicI32::new(0);

extern "C" fn record(signal: libc::c_int) {
    RECEIVED.store(signal, Ordering::SeqCst);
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
