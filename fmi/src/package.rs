//! The `.fmu` packager: a zip (Deflate, no ZIP64, forward slashes, regular files only) holding
//! `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.so` and `documentation/index.html`,
//! for FMI 2.0 (`linux64`) or FMI 3.0 (`x86_64-linux`): the same library serves both.

use std::fs::File;
use std::io::Write;
use std::path::Path;

use zip::CompressionMethod;
use zip::write::SimpleFileOptions;

use crate::FmiVersion;
use crate::documentation::index_html;
use crate::guid::guid;
use crate::model_description::v3::from_info3;
use crate::model_description::{from_info, utc_timestamp};
use crate::variables::ModelInfo;

/// Errors while packaging.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// The variable table breaks an FMI rule.
    #[error("the variable table is invalid:\n  {}", .0.join("\n  "))]
    InvalidTable(Vec<String>),
    /// File-system error, naming the path.
    #[error("{path}: {source}")]
    Io {
        /// The file involved.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Zip or XML writing failed.
    #[error("{0}")]
    Write(String),
    /// A start value the model's table does not accept.
    #[error("start values: {0}")]
    StartValues(String),
    /// The shared library could not be read.
    #[error(transparent)]
    Read(#[from] crate::files::FileError),
}

/// Write `out` (a `.fmu` of `version`) from the model's table, its compiled shared library and extra
/// HTML for the documentation page; `start_values`, if given, go into
/// `resources/start-values.json` ([`crate::start_values`]) and into the modelDescription, whose GUID
/// then identifies them. Returns the modelDescription XML that went into it.
pub fn package(
    info: &ModelInfo,
    shared_library: &Path,
    docs_html: &str,
    out: &Path,
    version: FmiVersion,
    start_values: Option<&serde_json::Map<String, serde_json::Value>>,
) -> Result<String, PackageError> {
    let shipped = match start_values {
        Some(values) => Some((
            crate::start_values::apply(info, values).map_err(PackageError::StartValues)?,
            serde_json::to_string_pretty(values).map_err(|e| PackageError::Write(e.to_string()))?,
        )),
        None => None,
    };
    let info = shipped.as_ref().map_or(info, |(i, _)| i);
    let problems = info.validate();
    if !problems.is_empty() {
        return Err(PackageError::InvalidTable(problems));
    }
    let io = |path: &Path| {
        let path = path.display().to_string();
        move |source| PackageError::Io { path, source }
    };
    let at = utc_timestamp();
    let xml = match version {
        FmiVersion::V2 => from_info(info, &at).to_xml(),
        FmiVersion::V3 => from_info3(info, &at).and_then(|d| d.to_xml()),
    }
    .map_err(|e| PackageError::Write(e.to_string()))?;
    let binary = crate::files::read(
        shared_library,
        "a shared library",
        crate::import::MAX_UNPACKED_BYTES,
    )?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    let tmp = out.with_extension("fmu.partial");
    let file = File::create(&tmp).map_err(io(&tmp))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .large_file(false)
        .unix_permissions(0o644);
    let html = index_html(info, &guid(info), docs_html);
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (
            format!(
                "binaries/{}/{}.so",
                version.linux_binaries(),
                info.model_identifier
            ),
            &binary,
        ),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    if let Some((_, json)) = &shipped {
        entries.push((
            format!("resources/{}", crate::start_values::FILE),
            json.as_bytes(),
        ));
    }
    for (name, bytes) in entries.iter() {
        let opts = if name.ends_with(".so") {
            options.unix_permissions(0o755)
        } else {
            options
        };
        zip.start_file(name.as_str(), opts)
            .map_err(|e| PackageError::Write(format!("{name}: {e}")))?;
        zip.write_all(bytes).map_err(io(Path::new(name)))?;
    }
    zip.finish()
        .map_err(|e| PackageError::Write(e.to_string()))?;
    std::fs::rename(&tmp, out).map_err(io(out))?;
    Ok(xml)
}
