//! Calling the importer's logger safely, for either standard.
//!
//! - FMI 2.0: the variadic `fmi2CallbackLogger`, always with `"%s"` as the format and the message as
//!   the only vararg (a `%` in a message can then never be interpreted), and the §2.1.3 rule that
//!   warnings, errors and fatal errors are always shown while everything else needs debug logging.
//! - FMI 3.0: the plain `fmi3LogMessageCallback`, and the §2.3.1 rule that with `loggingOn = false`
//!   it is never called; `loggingOn = true` turns on every declared category.
//!
//! Both: a declared non-NULL category, the importer's environment pointer passed back unchanged, and
//! a literal `#` written `##` (2.0 §2.1.5, 3.0 §2.3.1: `#` starts a value-reference escape `#vr#`).

use std::ffi::{CString, c_char};

use crate::types::{Status, fmi2CallbackFunctions, fmi2CallbackLogger, fmi2ComponentEnvironment};
use crate::types3::fmi3LogMessageCallback;
use crate::variables::STANDARD_LOG_CATEGORIES;

/// Index of a standard log category in [`STANDARD_LOG_CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// `logEvents`
    Events = 0,
    /// `logStatusWarning`
    Warning = 1,
    /// `logStatusDiscard`
    Discard = 2,
    /// `logStatusError`
    Error = 3,
    /// `logStatusFatal`
    Fatal = 4,
    /// `logAll`
    All = 5,
}

/// The importer's callback, of one standard or the other.
#[derive(Clone, Copy)]
enum Sink {
    Fmi2(fmi2CallbackLogger),
    Fmi3(fmi3LogMessageCallback),
}

/// The copied callback fields plus the per-category switches of one instance.
pub struct Logger {
    sink: Sink,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    categories: Vec<CString>,
    logging_on: bool,
    enabled: Vec<bool>,
}

// SAFETY: the environment pointer is only passed back to the importer's own logger, which the standard
// requires to be callable from whatever thread drives the instance.
unsafe impl Send for Logger {}

impl Logger {
    /// Copy the callback fields (never the pointer to the struct, which the importer may free).
    pub fn new(
        callbacks: Option<&fmi2CallbackFunctions>,
        instance_name: &str,
        categories: &[(String, String)],
        logging_on: bool,
    ) -> Logger {
        let categories: Vec<CString> = categories.iter().map(|(n, _)| to_c_string(n)).collect();
        let enabled = vec![logging_on; categories.len()];
        Logger {
            sink: Sink::Fmi2(callbacks.and_then(|c| c.logger)),
            environment: callbacks.map_or(std::ptr::null_mut(), |c| c.componentEnvironment),
            instance_name: to_c_string(instance_name),
            categories,
            logging_on,
            enabled,
        }
    }

    /// An FMI 3.0 logger: `callback` and `environment` as `fmi3Instantiate*` gave them.
    pub fn new3(
        callback: fmi3LogMessageCallback,
        environment: *mut std::ffi::c_void,
        instance_name: &str,
        categories: &[(String, String)],
        logging_on: bool,
    ) -> Logger {
        let categories: Vec<CString> = categories.iter().map(|(n, _)| to_c_string(n)).collect();
        let enabled = vec![logging_on; categories.len()];
        Logger {
            sink: Sink::Fmi3(callback),
            environment,
            instance_name: to_c_string(instance_name),
            categories,
            logging_on,
            enabled,
        }
    }

    /// Whether this is an FMI 3.0 instance's logger.
    pub fn is_fmi3(&self) -> bool {
        matches!(self.sink, Sink::Fmi3(_))
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging`: `names` empty switches every category.
    pub fn set_debug_logging(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        self.logging_on = on;
        if names.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        let mut indices = Vec::with_capacity(names.len());
        for name in names {
            match self
                .categories
                .iter()
                .position(|c| c.to_bytes() == name.as_bytes())
            {
                Some(i) => indices.push(i),
                None => {
                    let known: Vec<String> = self
                        .categories
                        .iter()
                        .map(|c| c.to_string_lossy().into_owned())
                        .collect();
                    return Err(format!(
                        "unknown log category \"{name}\"; the declared ones are {}",
                        known.join(", ")
                    ));
                }
            }
        }
        for i in indices {
            self.enabled[i] = on;
        }
        Ok(())
    }

    /// Whether a debug message in `category` would be shown.
    pub fn enabled(&self, category: Category) -> bool {
        self.logging_on && (self.enabled[category as usize] || self.enabled[Category::All as usize])
    }

    /// Log `message` with `status`; in 2.0 Warning, Error and Fatal always, the rest when enabled;
    /// in 3.0 whatever is enabled.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        let always =
            !self.is_fmi3() && matches!(status, Status::Warning | Status::Error | Status::Fatal);
        if !always && !self.enabled(category) {
            return;
        }
        self.emit(status, category, message);
    }

    /// Log regardless of the debug switches (used for divergence reports, see the crate docs); in
    /// 3.0 still never with logging off.
    pub fn emit(&self, status: Status, category: Category, message: &str) {
        let category = &self.categories[category as usize];
        match self.sink {
            Sink::Fmi2(Some(logger)) => {
                let text = to_c_string(&message.replace('#', "##"));
                let format: &[u8] = b"%s\0";
                // SAFETY: every pointer is a valid NUL-terminated string that outlives the call;
                // the single vararg is a `char*` matching the `%s` format.
                unsafe {
                    logger(
                        self.environment,
                        self.instance_name.as_ptr(),
                        status.raw(),
                        category.as_ptr(),
                        format.as_ptr().cast::<c_char>(),
                        text.as_ptr(),
                    );
                }
            }
            Sink::Fmi3(Some(logger)) if self.logging_on => {
                let text = to_c_string(&message.replace('#', "##"));
                // SAFETY: valid NUL-terminated strings that outlive the call.
                unsafe {
                    logger(
                        self.environment,
                        status.raw(),
                        category.as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
            _ => {}
        }
    }

    /// Name of the instance.
    pub fn instance_name(&self) -> &str {
        self.instance_name.to_str().unwrap_or("?")
    }
}

/// A C string of `s` with interior NULs replaced, so that no message is ever lost.
pub fn to_c_string(s: &str) -> CString {
    CString::new(s.replace('\0', "\u{2400}")).unwrap_or_default()
}

/// The number of standard categories (model categories follow them).
pub const STANDARD_CATEGORY_COUNT: usize = STANDARD_LOG_CATEGORIES.len();
