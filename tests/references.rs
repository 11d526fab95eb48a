//! The repository stands alone: no file (code, tests, scripts, README, docs, the committed
//! modelDescription) and no FMU variable description refers to a document outside it, and every
//! repository path a text names (`docs/model.md`, `src/fmu/variables.rs`, a Markdown link) exists.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};

/// Names of material that is not in the repository (built from pieces, so that this file does not
/// name them itself).
fn outside_names() -> Vec<String> {
    [
        ["..", "/shared"],
        ["vehicle", "-notes"],
        ["fmi2", "-notes"],
        ["nsga2-robust", "-notes"],
        ["DESIGN", " §"],
        ["DESIGN", ".md"],
    ]
    .iter()
    .map(|p| p.concat())
    .collect()
}

/// Top-level directories a path in a text may start with.
const ROOTS: [&str; 9] = [
    "docs/",
    "src/",
    "tests/",
    "scripts/",
    "fmi/",
    "optimise/",
    "metrics/",
    "cli/",
    "modelDescription/",
];

/// File endings that make a token a file path worth checking.
const ENDINGS: [&str; 8] = [".md", ".rs", ".toml", ".py", ".svg", ".c", ".xml", ".txt"];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every text file of the repository (not `target/`, `.git/` or Python caches).
fn text_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("read dir") {
        let path = entry.expect("entry").path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            if !["target", ".git", "__pycache__", ".venv", "venv"].contains(&name.as_str()) {
                text_files(&path, out);
            }
        } else if std::fs::read(&path)
            .map(|b| !b.contains(&0) && std::str::from_utf8(&b).is_ok())
            .unwrap_or(false)
        {
            out.push(path);
        }
    }
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || "_./-".contains(c)
}

/// Repository paths named in `text`: tokens that start with a top-level directory (not inside a
/// longer path) and end with a file ending.
fn named_paths(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    for prefix in ROOTS {
        let mut from = 0;
        while let Some(i) = text[from..].find(prefix) {
            let start = from + i;
            from = start + prefix.len();
            if text[..start].chars().next_back().is_some_and(is_path_char) {
                continue;
            }
            let token: String = text[start..]
                .chars()
                .take_while(|c| is_path_char(*c))
                .collect();
            let token = token.trim_end_matches(['.', '-', '/']).to_string();
            if ENDINGS.iter().any(|e| token.ends_with(e)) {
                found.push(token);
            }
        }
    }
    found
}

/// Relative targets of Markdown links `](target)` in `text`.
fn markdown_links(text: &str) -> Vec<String> {
    text.split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .map(|t| t.split('#').next().unwrap_or("").to_string())
        .filter(|t| !t.is_empty() && !t.contains("://") && !t.starts_with("mailto:"))
        .collect()
}

#[test]
fn no_text_names_a_document_outside_the_repository() {
    let mut files = Vec::new();
    text_files(&root(), &mut files);
    assert!(files.len() > 50, "found only {} files", files.len());
    let names = outside_names();
    let mut problems = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for name in &names {
            if text.contains(name.as_str()) {
                problems.push(format!("{}: names {name}", file.display()));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_fmu_variable_descriptions_cite_no_outside_document() {
    let names = outside_names();
    for v in kingpin::fmu::model_info().variables {
        for name in &names {
            assert!(
                !v.description.contains(name.as_str()),
                "{}: {}",
                v.name,
                v.description
            );
        }
    }
}

#[test]
fn every_repository_path_a_text_names_exists() {
    let mut files = Vec::new();
    text_files(&root(), &mut files);
    let mut problems = Vec::new();
    let mut checked = 0;
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for path in named_paths(&text) {
            checked += 1;
            // Relative to the repository, or to the package the file is in (`src/lib.rs` in fmi/…).
            let package = file
                .ancestors()
                .find(|d| d.join("Cargo.toml").is_file())
                .unwrap_or(&root())
                .to_path_buf();
            if !root().join(&path).exists() && !package.join(&path).exists() {
                problems.push(format!("{}: {path} does not exist", file.display()));
            }
        }
        if file.extension().is_some_and(|e| e == "md") {
            for link in markdown_links(&text) {
                checked += 1;
                let dir = file.parent().unwrap();
                if !dir.join(&link).exists() {
                    problems.push(format!("{}: link {link} does not resolve", file.display()));
                }
            }
        }
    }
    assert!(
        checked > 20,
        "only {checked} references found: is the scan broken?"
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_scanner_finds_what_it_should() {
    assert_eq!(
        named_paths("see docs/model.md §3, `src/fmu/variables.rs`; x/docs/no.md and docs/ alone"),
        vec![
            "docs/model.md".to_string(),
            "src/fmu/variables.rs".to_string()
        ]
    );
    assert_eq!(
        markdown_links("[a](model.md) [b](https://x.org/y.md) [c](fmi.md#export)"),
        vec!["model.md".to_string(), "fmi.md".to_string()]
    );
}
