//! The importer refuses hostile FMU archives with their cause and writes nothing outside its own
//! temporary directory: entries that leave the archive (`..`, absolute paths), symbolic links, a
//! modelIdentifier that is a path, too many entries, a zip bomb, a missing binary.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};

use fmi::import::{Fmu, MAX_ENTRIES, MAX_UNPACKED_BYTES};
use zip::write::SimpleFileOptions;

/// The oscillator FMU's modelDescription and binary.
fn parts() -> (String, Vec<u8>) {
    let path = oscillator::fmu().unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut md = String::new();
    std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut md)
        .unwrap();
    let mut so = Vec::new();
    std::io::Read::read_to_end(
        &mut zip.by_name("binaries/linux64/oscillator.so").unwrap(),
        &mut so,
    )
    .unwrap();
    (md, so)
}

/// A directory of its own for one test's archive and whatever might escape from it.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("fmi-hostile-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Write an archive of `entries` (name, bytes) plus `extra` (writes symlinks and the like) to `dir`.
fn archive(
    dir: &Path,
    entries: &[(&str, &[u8])],
    extra: impl FnOnce(&mut zip::ZipWriter<std::fs::File>),
) -> PathBuf {
    let path = dir.join("hostile.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    let options = SimpleFileOptions::default();
    for (name, bytes) in entries {
        zip.start_file(*name, options).unwrap();
        zip.write_all(bytes).unwrap();
    }
    extra(&mut zip);
    zip.finish().unwrap();
    path
}

fn refused(path: &Path, needles: &[&str]) {
    let err = match Fmu::load(path) {
        Ok(_) => panic!("{} was accepted", path.display()),
        Err(e) => e.to_string(),
    };
    for n in needles {
        assert!(err.contains(n), "{n:?} not in: {err}");
    }
}

#[test]
fn the_oscillator_itself_loads() {
    let (md, so) = parts();
    let dir = scratch("good");
    let path = archive(
        &dir,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/linux64/oscillator.so", &so),
        ],
        |_| {},
    );
    let fmu = Fmu::load(&path).unwrap();
    fmu.instantiate("ok", false).unwrap();
}

#[test]
fn entries_that_leave_the_archive_are_refused_and_write_nothing_outside() {
    let (md, so) = parts();
    let dir = scratch("traversal");
    let base = [
        ("modelDescription.xml", md.as_bytes()),
        ("binaries/linux64/oscillator.so", &so[..]),
    ];
    for evil in [
        "../escaped.txt",
        "resources/../../escaped.txt",
        "/tmp/fmi-escaped-abs.txt",
    ] {
        let mut entries = base.to_vec();
        entries.push((evil, b"pwned"));
        let path = archive(&dir, &entries, |_| {});
        refused(&path, &[evil, "absolute path or leaves the archive"]);
    }
    assert!(
        !dir.join("escaped.txt").exists() && !dir.parent().unwrap().join("escaped.txt").exists()
    );
    assert!(!Path::new("/tmp/fmi-escaped-abs.txt").exists());
}

#[test]
fn symbolic_links_are_refused() {
    let (md, _) = parts();
    let dir = scratch("symlink");
    let path = archive(&dir, &[("modelDescription.xml", md.as_bytes())], |zip| {
        zip.add_symlink(
            "binaries/linux64/oscillator.so",
            "/usr/lib/x86_64-linux-gnu/libc.so.6",
            SimpleFileOptions::default(),
        )
        .unwrap();
    });
    refused(&path, &["binaries/linux64/oscillator.so", "symbolic link"]);
}

#[test]
fn a_model_identifier_that_is_a_path_is_refused() {
    let (md, so) = parts();
    let dir = scratch("identifier");
    let evil = md.replace(
        "modelIdentifier=\"oscillator\"",
        "modelIdentifier=\"../../../../tmp/evil\"",
    );
    assert_ne!(evil, md, "the test must change the identifier");
    let path = archive(
        &dir,
        &[
            ("modelDescription.xml", evil.as_bytes()),
            ("binaries/linux64/oscillator.so", &so),
        ],
        |_| {},
    );
    refused(
        &path,
        &[
            "modelIdentifier \"../../../../tmp/evil\"",
            "not a C identifier",
        ],
    );
}

#[test]
fn a_missing_binary_is_refused_naming_the_file() {
    let (md, _) = parts();
    let dir = scratch("missing");
    let path = archive(&dir, &[("modelDescription.xml", md.as_bytes())], |_| {});
    refused(&path, &["binaries/linux64/oscillator.so", "no such file"]);
}

#[test]
fn too_many_entries_are_refused_before_unpacking() {
    let dir = scratch("entries");
    let path = archive(&dir, &[], |zip| {
        for k in 0..=MAX_ENTRIES {
            zip.start_file(format!("resources/{k}"), SimpleFileOptions::default())
                .unwrap();
        }
    });
    refused(&path, &[&format!("{} entries", MAX_ENTRIES + 1), "at most"]);
}

#[test]
fn a_zip_bomb_is_stopped_at_the_unpacked_size_limit() {
    let (md, so) = parts();
    let dir = scratch("bomb");
    // Zeros deflate about 1000:1: an archive of under a megabyte that unpacks past the limit.
    let path = archive(
        &dir,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/linux64/oscillator.so", &so),
        ],
        |zip| {
            let options = SimpleFileOptions::default().large_file(true);
            zip.start_file("resources/zeros", options).unwrap();
            let chunk = vec![0u8; 1 << 20];
            for _ in 0..=(MAX_UNPACKED_BYTES >> 20) {
                zip.write_all(&chunk).unwrap();
            }
        },
    );
    assert!(std::fs::metadata(&path).unwrap().len() < 4 << 20);
    refused(&path, &["unpacks to more than 512 MiB"]);
}

#[test]
fn a_foreign_binary_is_refused_with_the_loader_s_reason() {
    let (md, _) = parts();
    let dir = scratch("foreign");
    let path = archive(
        &dir,
        &[
            ("modelDescription.xml", md.as_bytes()),
            (
                "binaries/linux64/oscillator.so",
                b"MZ\x90\x00 not an ELF shared object",
            ),
        ],
        |_| {},
    );
    refused(
        &path,
        &["cannot load the FMU's shared library", "oscillator.so"],
    );
}

#[test]
fn unpacked_copies_of_killed_processes_are_removed_and_live_ones_kept() {
    // A copy named as the importer names them, for a pid that cannot exist, and one of this process.
    let stale = std::env::temp_dir().join("fmi-someone-2147483646-0-123");
    let live = std::env::temp_dir().join(format!("fmi-mine-{}-999-456", std::process::id()));
    std::fs::create_dir_all(stale.join("binaries")).unwrap();
    std::fs::create_dir_all(&live).unwrap();
    // The sweep runs once per process, before the first unpacking: in a child, to see it.
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", "the_oscillator_itself_loads", "--test-threads=1"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(!stale.exists(), "a dead process's copy is left");
    assert!(live.exists(), "a live process's copy was removed");
    std::fs::remove_dir_all(&live).unwrap();
}
