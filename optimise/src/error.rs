//! The library's error type: every failure that stops a run, by kind. A design whose simulation fails
//! is not an error but an infeasible [`crate::problem::Evaluation`] with its reason.

use std::path::PathBuf;

use crate::study::StudyError;

/// What stopped a run (or kept it from starting).
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// An algorithm setting outside what the algorithm allows.
    #[error("{0}")]
    Settings(String),
    /// A study field that is wrong, named with its value and what is allowed.
    #[error(transparent)]
    Study(#[from] StudyError),
    /// The FMU could not be loaded or driven.
    #[error(transparent)]
    Fmu(#[from] fmi::import::ImportError),
    /// The machinery executing the runs broke (a worker rank died, say): the run must stop.
    #[error("{0}")]
    Execution(String),
    /// A signal stopped the runs in flight (the caller knows which checkpoint is intact).
    #[error("stopped by {0}")]
    Stopped(&'static str),
    /// Stopped by a signal (or an observer) before the last generation; the checkpoint is intact.
    #[error("interrupted ({signal}) after generation {generation}: the checkpoint is in {}; continue with --resume", .checkpoint.display())]
    Interrupted {
        /// The signal's name, or "stopped".
        signal: &'static str,
        /// The last generation done.
        generation: usize,
        /// Where its checkpoint is.
        checkpoint: PathBuf,
    },
    /// Another run holds the output folder.
    #[error("{}: {holder} is writing this folder (its lock is {}/.kingpin.lock); wait for it, or choose another --out", .dir.display(), .dir.display())]
    Locked {
        /// The folder.
        dir: PathBuf,
        /// Who holds it ("process 1234").
        holder: String,
    },
    /// A checkpoint that cannot be read or belongs to another run.
    #[error("{0}")]
    Checkpoint(String),
    /// Reading or writing a file.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// Writing a CSV table.
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// Encoding or decoding JSON.
    #[error(transparent)]
    Json(#[from] serde_json::Error),
}

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Error {
        let path = path.into();
        move |source| Error::Io { path, source }
    }
}
