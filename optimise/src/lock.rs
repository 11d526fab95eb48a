//! An advisory lock on an output folder, so that two runs cannot write one folder: `flock(2)` on
//! `.kingpin.lock` inside it, which the kernel releases on any exit (a crash or SIGKILL included).
//! The holder writes its pid into the file, so a refused run can name it.

use std::fs::File;
use std::io::{Read, Seek, Write};
use std::os::fd::AsRawFd;
use std::path::{Path, PathBuf};

use crate::Error;

/// Held while a run writes its folder.
#[derive(Debug)]
pub struct OutputLock {
    _file: File,
    /// The lock file.
    pub path: PathBuf,
}

impl OutputLock {
    /// Lock `dir` (created if missing), or say which process holds it.
    pub fn acquire(dir: &Path) -> Result<OutputLock, Error> {
        std::fs::create_dir_all(dir).map_err(Error::io(dir))?;
        let path = dir.join(".kingpin.lock");
        let mut file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(&path)
            .map_err(Error::io(&path))?;
        // SAFETY: flock on a file descriptor this function owns; it touches no memory.
        if unsafe { libc::flock(file.as_raw_fd(), libc::LOCK_EX | libc::LOCK_NB) } != 0 {
            let mut holder = String::new();
            let _ = file.read_to_string(&mut holder);
            let holder = holder.trim();
            return Err(Error::Locked {
                dir: dir.to_path_buf(),
                holder: if holder.is_empty() {
                    "another process".to_string()
                } else {
                    format!("process {holder}")
                },
            });
        }
        let written = file
            .set_len(0)
            .and_then(|()| file.rewind())
            .and_then(|()| write!(file, "{}", std::process::id()))
            .and_then(|()| file.flush());
        written.map_err(Error::io(&path))?;
        Ok(OutputLock { _file: file, path })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_lock_on_a_folder_is_refused_naming_the_holder_and_freed_on_drop() {
        let dir = std::env::temp_dir().join(format!("optimise-lock-{}", std::process::id()));
        let first = OutputLock::acquire(&dir).unwrap_or_else(|e| panic!("{e}"));
        // flock locks belong to the open file description: a second open conflicts, even here.
        match OutputLock::acquire(&dir) {
            Err(Error::Locked { holder, .. }) => {
                assert_eq!(holder, format!("process {}", std::process::id()));
            }
            other => panic!("expected a refusal, got {other:?}"),
        }
        drop(first);
        assert!(OutputLock::acquire(&dir).is_ok());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
