//! Reading a file a user hands in (a study, an FMU, a table, a checkpoint, a results folder's
//! files) without trusting it: opened without blocking, refused unless it is a regular file, and
//! never read past a limit the caller names, whatever size the file claims or reaches meanwhile.
//!
//! A FIFO would block `open(2)` until a writer appears and a device such as `/dev/zero` never
//! ends, so the file is opened with `O_NONBLOCK` and checked with `fstat` on the open descriptor
//! (a `stat` before the open could be raced by a rename). A regular file ignores `O_NONBLOCK`.
//! Its size is checked before any read, and the read itself stops one byte past the limit, which
//! holds for files that grow while read or report no size (`/proc`).

use std::fs::File;
use std::io::Read;
use std::os::unix::fs::{FileTypeExt, OpenOptionsExt};
use std::path::Path;

/// Why a file was not read. Every message names the file.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// The operating system refused to open or read it.
    #[error("{path}: cannot be read ({cause})")]
    Io {
        /// The file as given.
        path: String,
        /// The operating system's reason.
        cause: std::io::Error,
    },
    /// A FIFO, device, socket or directory.
    #[error("{path}: is a {kind}, not a regular file")]
    NotRegular {
        /// The file as given.
        path: String,
        /// What it is.
        kind: &'static str,
    },
    /// Larger than the limit for what it is.
    #[error("{path}: {size} bytes; {what} may have at most {limit} bytes{}", binary(*limit))]
    TooLarge {
        /// The file as given.
        path: String,
        /// Its size, or more than the limit when it grew while read.
        size: u64,
        /// What the file is ("a study file").
        what: String,
        /// The limit, bytes.
        limit: u64,
    },
    /// Not UTF-8 where text is expected.
    #[error("{path}: is not UTF-8 text (invalid byte at offset {at})")]
    NotText {
        /// The file as given.
        path: String,
        /// Offset of the first invalid byte.
        at: usize,
    },
}

/// " (256 MiB)" for a limit of whole MiB or KiB, else nothing.
fn binary(bytes: u64) -> String {
    match bytes {
        b if b >= 1 << 20 && b % (1 << 20) == 0 => format!(" ({} MiB)", b >> 20),
        b if b >= 1 << 10 && b % (1 << 10) == 0 => format!(" ({} KiB)", b >> 10),
        _ => String::new(),
    }
}

/// What a file type is called in a refusal.
fn kind(t: std::fs::FileType) -> Option<&'static str> {
    if t.is_file() {
        None
    } else if t.is_dir() {
        Some("directory")
    } else if t.is_fifo() {
        Some("FIFO (named pipe)")
    } else if t.is_socket() {
        Some("socket")
    } else if t.is_char_device() {
        Some("character device")
    } else if t.is_block_device() {
        Some("block device")
    } else {
        Some("special file")
    }
}

/// Open `path` for reading without blocking and check it is a regular file of at most `limit`
/// bytes (`what` names it in the refusal: "a study file"). Returns the file and its size.
pub fn open(path: &Path, what: &str, limit: u64) -> Result<(File, u64), FileError> {
    let shown = path.display().to_string();
    let io = |cause| FileError::Io {
        path: shown.clone(),
        cause,
    };
    // A socket cannot be opened at all (ENXIO): say what it is rather than the errno.
    if let Ok(m) = std::fs::metadata(path)
        && m.file_type().is_socket()
    {
        return Err(FileError::NotRegular {
            path: shown,
            kind: "socket",
        });
    }
    let file = std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY)
        .open(path)
        .map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if let Some(kind) = kind(meta.file_type()) {
        return Err(FileError::NotRegular { path: shown, kind });
    }
    if meta.len() > limit {
        return Err(FileError::TooLarge {
            path: shown,
            size: meta.len(),
            what: what.to_string(),
            limit,
        });
    }
    Ok((file, meta.len()))
}

/// The bytes of `path`, a regular file of at most `limit` bytes ([`open`]).
pub fn read(path: &Path, what: &str, limit: u64) -> Result<Vec<u8>, FileError> {
    let (file, size) = open(path, what, limit)?;
    let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
    file.take(limit.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|cause| FileError::Io {
            path: path.display().to_string(),
            cause,
        })?;
    if bytes.len() as u64 > limit {
        return Err(FileError::TooLarge {
            path: path.display().to_string(),
            size: bytes.len() as u64,
            what: what.to_string(),
            limit,
        });
    }
    Ok(bytes)
}

/// The text of `path` ([`read`]), refused unless it is UTF-8.
pub fn read_text(path: &Path, what: &str, limit: u64) -> Result<String, FileError> {
    String::from_utf8(read(path, what, limit)?).map_err(|e| FileError::NotText {
        path: path.display().to_string(),
        at: e.utf8_error().valid_up_to(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("fmi-files-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
        dir
    }

    #[test]
    fn a_regular_file_within_its_limit_is_read_whole() {
        let dir = scratch("regular");
        let path = dir.join("a.txt");
        std::fs::write(&path, "x = 1\n").unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            read_text(&path, "a study file", 6).ok().as_deref(),
            Some("x = 1\n")
        );
        let refused = read_text(&path, "a study file", 5)
            .err()
            .map(|e| e.to_string());
        assert_eq!(
            refused.as_deref(),
            Some(
                format!(
                    "{}: 6 bytes; a study file may have at most 5 bytes",
                    path.display()
                )
                .as_str()
            )
        );
    }

    #[test]
    fn fifos_devices_and_directories_are_refused_at_once() {
        let dir = scratch("special");
        let fifo = dir.join("pipe");
        let c = std::ffi::CString::new(fifo.as_os_str().as_encoded_bytes())
            .unwrap_or_else(|e| panic!("{e}"));
        // SAFETY: a valid NUL-terminated path.
        assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
        // No writer: a blocking open would never return.
        let started = std::time::Instant::now();
        for (path, kind) in [
            (fifo.as_path(), "FIFO (named pipe)"),
            (Path::new("/dev/zero"), "character device"),
            (dir.as_path(), "directory"),
        ] {
            let e = read(path, "a table", 1 << 20)
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default();
            assert_eq!(
                e,
                format!("{}: is a {kind}, not a regular file", path.display())
            );
        }
        // A hang guard, not a timing: the refusals do not wait for anything.
        assert!(started.elapsed() < std::time::Duration::from_secs(30));
    }

    #[test]
    fn a_file_that_claims_no_size_is_still_cut_at_the_limit() {
        // /proc files report size 0 and have content.
        let e = read(Path::new("/proc/self/maps"), "a table", 16)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(
            e.starts_with("/proc/self/maps: 17 bytes; a table may have at most 16 bytes"),
            "{e}"
        );
    }

    #[test]
    fn a_missing_file_and_binary_text_are_named() {
        let dir = scratch("missing");
        let e = read(&dir.join("none"), "a table", 10)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(e.starts_with(&format!("{}: cannot be read (", dir.join("none").display())));
        let path = dir.join("bin");
        std::fs::write(&path, [b'a', 0xff, b'b']).unwrap_or_else(|e| panic!("{e}"));
        let e = read_text(&path, "a table", 10)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert_eq!(
            e,
            format!(
                "{}: is not UTF-8 text (invalid byte at offset 1)",
                path.display()
            )
        );
    }
}
