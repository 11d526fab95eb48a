//! Import side: load any FMI 2.0 Co-Simulation `.fmu` (unzip to a private temporary directory,
//! `dlopen` its `binaries/linux64` library, read its modelDescription) and drive it through the safe
//! [`Instance`] API. Works on FMUs that kingpin did not build.

mod instance;
pub mod library;
mod names;
pub mod simulation;

pub use instance::{FmuState, Instance, LogMessage, StepOutcome};
pub use names::close_matches;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::model_description::{ModelDescription, ScalarVariable, VariableType};
use library::Library;

/// Everything that can go wrong while importing or running an FMU.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// File-system error.
    #[error("{0}")]
    Io(String),
    /// The archive is not a readable zip.
    #[error("{path}: not a valid FMU archive: {reason}")]
    Archive {
        /// The archive.
        path: String,
        /// Why.
        reason: String,
    },
    /// The modelDescription is missing or invalid.
    #[error("{0}")]
    ModelDescription(String),
    /// dlopen failed.
    #[error("cannot load the FMU's shared library {0}")]
    Load(String),
    /// A required function is missing from the library.
    #[error("the FMU's shared library does not export {0}, which FMI 2.0 requires")]
    MissingSymbol(String),
    /// fmi2Instantiate returned NULL.
    #[error("fmi2Instantiate failed{}", log_suffix(.0))]
    Instantiate(Vec<LogMessage>),
    /// A call returned Error or Fatal (or Discard where that is not a valid answer).
    #[error("{function} returned {status}{}", log_suffix(.log))]
    Call {
        /// The function.
        function: &'static str,
        /// Its status name.
        status: &'static str,
        /// Messages the FMU logged during the call.
        log: Vec<LogMessage>,
    },
    /// No variable of that name.
    #[error("unknown variable \"{name}\"{}", suggest(.suggestions))]
    UnknownVariable {
        /// The name asked for.
        name: String,
        /// Close matches.
        suggestions: Vec<String>,
    },
    /// The variable exists with another type.
    #[error("variable \"{name}\" is {actual:?}, not {wanted}")]
    WrongType {
        /// The variable.
        name: String,
        /// Its type.
        actual: VariableType,
        /// What the caller used.
        wanted: &'static str,
    },
}

fn log_suffix(log: &[LogMessage]) -> String {
    if log.is_empty() {
        String::new()
    } else {
        let lines: Vec<String> = log.iter().map(|m| m.message.clone()).collect();
        format!(": {}", lines.join("; "))
    }
}

fn suggest(s: &[String]) -> String {
    if s.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", s.join(", "))
    }
}

/// A directory removed when dropped.
struct TempDir(PathBuf);

impl TempDir {
    fn new(stem: &str) -> Result<TempDir, ImportError> {
        static COUNTER: AtomicU64 = AtomicU64::new(0);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let dir = std::env::temp_dir().join(format!(
            "fmi-{stem}-{}-{}-{nanos}",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        std::fs::create_dir_all(&dir)
            .map_err(|e| ImportError::Io(format!("{}: {e}", dir.display())))?;
        Ok(TempDir(dir))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A loaded FMU: its unpacked files, modelDescription and library. Cheap to share (`Arc` inside);
/// instances keep the library loaded.
pub struct Fmu {
    md: Arc<ModelDescription>,
    library: Arc<Library>,
    root: PathBuf,
    _temp: Option<TempDir>,
}

impl Fmu {
    /// Load a `.fmu` file (unzipped to a temporary directory removed on drop) or an already unpacked
    /// FMU directory.
    pub fn load(path: &Path) -> Result<Fmu, ImportError> {
        if path.is_dir() {
            return Fmu::from_dir(path.to_path_buf(), None);
        }
        let file = std::fs::File::open(path)
            .map_err(|e| ImportError::Io(format!("{}: {e}", path.display())))?;
        let stem = path
            .file_stem()
            .map_or("fmu".into(), |s| s.to_string_lossy().into_owned());
        Fmu::from_archive(file, &path.display().to_string(), &stem)
    }

    /// Load a `.fmu` held in memory (received from another process, say); `name` labels it in
    /// errors and names its temporary directory.
    pub fn from_bytes(bytes: &[u8], name: &str) -> Result<Fmu, ImportError> {
        Fmu::from_archive(std::io::Cursor::new(bytes), name, name)
    }

    fn from_archive<R: std::io::Read + std::io::Seek>(
        reader: R,
        label: &str,
        stem: &str,
    ) -> Result<Fmu, ImportError> {
        let archive_err = |reason: String| ImportError::Archive {
            path: label.to_string(),
            reason,
        };
        let mut zip = zip::ZipArchive::new(reader).map_err(|e| archive_err(e.to_string()))?;
        let temp = TempDir::new(stem)?;
        // `extract` refuses entries that would escape the directory.
        zip.extract(&temp.0)
            .map_err(|e| archive_err(e.to_string()))?;
        let root = temp.0.clone();
        Fmu::from_dir(root, Some(temp))
    }

    fn from_dir(root: PathBuf, temp: Option<TempDir>) -> Result<Fmu, ImportError> {
        let md_path = root.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path)
            .map_err(|e| ImportError::ModelDescription(format!("{}: {e}", md_path.display())))?;
        let md = ModelDescription::from_xml(&xml)
            .map_err(|e| ImportError::ModelDescription(e.to_string()))?;
        let Some(cs) = &md.co_simulation else {
            return Err(ImportError::ModelDescription(
                "the FMU has no <CoSimulation> element: only Co-Simulation FMUs are supported"
                    .into(),
            ));
        };
        let so = root
            .join("binaries")
            .join("linux64")
            .join(format!("{}.so", cs.model_identifier));
        if !so.is_file() {
            return Err(ImportError::Load(format!(
                "{}: no such file (is there a linux64 binary?)",
                so.display()
            )));
        }
        let library = Library::open(&so)?;
        Ok(Fmu {
            md: Arc::new(md),
            library: Arc::new(library),
            root,
            _temp: temp,
        })
    }

    /// The parsed modelDescription.
    pub fn model_description(&self) -> &ModelDescription {
        &self.md
    }

    /// The directory the FMU is unpacked in.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// `file:///…/resources` URI (percent-encoded) for fmi2Instantiate.
    pub fn resource_uri(&self) -> String {
        let path = self.root.join("resources");
        let mut uri = String::from("file://");
        for b in path.to_string_lossy().bytes() {
            if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
                uri.push(b as char);
            } else {
                uri.push_str(&format!("%{b:02X}"));
            }
        }
        uri
    }

    /// Look up a variable by name, with close matches in the error.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, ImportError> {
        self.md
            .variable(name)
            .ok_or_else(|| ImportError::UnknownVariable {
                name: name.to_string(),
                suggestions: close_matches(
                    name,
                    self.md
                        .model_variables
                        .variables
                        .iter()
                        .map(|v| v.name.as_str()),
                ),
            })
    }

    /// A new instance.
    pub fn instantiate(&self, name: &str, logging_on: bool) -> Result<Instance, ImportError> {
        Instance::new(self, name, logging_on)
    }
}
