//! `fmuResourceLocation` → a directory path. Importers send `file:///p` (FMPy, FMI Library, encoded),
//! `file:////p` (fmi4c/OMSimulator, raw), `file:/p`, or odd things; an FMU that needs no resources must
//! not fail on any of them (docs/fmi.md).

use std::path::PathBuf;

/// Decode a resource URI; `None` when it is not a local `file:` URI.
pub fn resource_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    // `file://host/path` is only meaningful for localhost; `file:////p` and `file:///p` and `file:/p`
    // all mean the absolute path `/p`.
    let path = if let Some(after) = rest.strip_prefix("//") {
        if after.starts_with('/') {
            after.trim_start_matches('/')
        } else {
            after.strip_prefix("localhost/")?
        }
    } else {
        rest.trim_start_matches('/')
    };
    let decoded = percent_decode(path)?;
    Some(PathBuf::from(format!("/{decoded}")))
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::resource_path;
    use std::path::PathBuf;

    #[test]
    fn accepts_the_forms_importers_send() {
        let want = Some(PathBuf::from("/tmp/my fmu/resources"));
        assert_eq!(resource_path("file:///tmp/my%20fmu/resources"), want);
        assert_eq!(resource_path("file:////tmp/my fmu/resources"), want);
        assert_eq!(resource_path("file:/tmp/my%20fmu/resources"), want);
        assert_eq!(
            resource_path("file://localhost/tmp/my%20fmu/resources"),
            want
        );
        assert_eq!(resource_path("http://example.invalid/x"), None);
        assert_eq!(resource_path("file:///bad%zz"), None);
        assert_eq!(resource_path("file://otherhost/x"), None);
    }
}
