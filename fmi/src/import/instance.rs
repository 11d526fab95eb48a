//! The safe wrapper around one imported FMU instance: every call checks the status, collects what the
//! FMU logged, and turns Error/Fatal into a typed [`ImportError`]. The instance is freed on drop.

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::{Arc, Mutex};

use crate::import::library::Library;
use crate::import::{Fmu, ImportError};
use crate::model_description::{ModelDescription, VariableType};
use crate::types::*;

/// One message the FMU passed to the logger.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMessage {
    /// Status the FMU gave with it.
    pub status: Status,
    /// Log category.
    pub category: String,
    /// The formatted text.
    pub message: String,
}

type Sink = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);

/// Mirrors `struct fmi_log_env` in `csrc/import_logger.c`.
#[repr(C)]
struct LogEnv {
    sink: Sink,
    ctx: *mut c_void,
}

unsafe extern "C" {
    fn fmi_rs_import_logger(
        env: *mut c_void,
        instance: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        format: fmi2String,
        ...
    );
}

unsafe extern "C" fn collect(
    ctx: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: NUL-terminated strings from the shim.
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: ctx is the `Mutex<Vec<LogMessage>>` boxed in the Instance, alive while it is.
    let log = unsafe { &*(ctx as *const Mutex<Vec<LogMessage>>) };
    if let Ok(mut log) = log.lock() {
        log.push(LogMessage {
            status: Status::from_raw(status),
            category: text(category),
            message: text(message),
        });
    }
}

/// Result of `fmi2DoStep`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepOutcome {
    /// The step completed.
    Completed,
    /// `fmi2Discard`: the FMU stopped at `last_successful_time`.
    Discarded {
        /// From `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
        last_successful_time: f64,
    },
}

/// A saved FMU state, valid for the instance that made it (freed with it).
#[derive(Debug)]
pub struct FmuState(fmi2FMUstate);

/// An instance of an imported FMU.
pub struct Instance {
    library: Arc<Library>,
    md: Arc<ModelDescription>,
    c: fmi2Component,
    log: Box<Mutex<Vec<LogMessage>>>,
    _env: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
    states: Vec<fmi2FMUstate>,
}

// SAFETY: an FMI instance may be driven from any one thread at a time (FMI 2.0 §2.1); `&mut self`
// methods guarantee that.
unsafe impl Send for Instance {}

impl Instance {
    pub(crate) fn new(fmu: &Fmu, name: &str, logging_on: bool) -> Result<Instance, ImportError> {
        let log: Box<Mutex<Vec<LogMessage>>> = Box::new(Mutex::new(Vec::new()));
        let mut env = Box::new(LogEnv {
            sink: collect,
            ctx: (&*log as *const Mutex<Vec<LogMessage>>).cast_mut().cast(),
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_rs_import_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: (&mut *env as *mut LogEnv).cast(),
        });
        let cs_id = fmu.md.guid.clone();
        let name_c =
            CString::new(name).map_err(|_| ImportError::Io("instance name contains NUL".into()))?;
        let guid = CString::new(cs_id).map_err(|_| ImportError::Io("GUID contains NUL".into()))?;
        let uri = CString::new(fmu.resource_uri())
            .map_err(|_| ImportError::Io("path contains NUL".into()))?;
        // SAFETY: all strings live across the call; callbacks stay boxed for the instance's lifetime.
        let c = unsafe {
            (fmu.library.api.fmi2Instantiate)(
                name_c.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                fmi2False,
                fmi2Boolean::from(logging_on),
            )
        };
        if c.is_null() {
            let messages = log
                .lock()
                .map(|mut l| std::mem::take(&mut *l))
                .unwrap_or_default();
            return Err(ImportError::Instantiate(messages));
        }
        Ok(Instance {
            library: fmu.library.clone(),
            md: fmu.md.clone(),
            c,
            log,
            _env: env,
            _callbacks: callbacks,
            states: Vec::new(),
        })
    }

    /// The FMU's modelDescription.
    pub fn model_description(&self) -> &ModelDescription {
        &self.md
    }

    /// Take the messages logged so far.
    pub fn take_log(&self) -> Vec<LogMessage> {
        self.log
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }

    fn check(&self, function: &'static str, raw: fmi2Status) -> Result<Status, ImportError> {
        let status = Status::from_raw(raw);
        match status {
            Status::Ok | Status::Warning => Ok(status),
            _ => Err(ImportError::Call {
                function,
                status: status.name(),
                log: self.take_log(),
            }),
        }
    }

    fn api(&self) -> &crate::import::library::Api {
        &self.library.api
    }

    /// `fmi2SetDebugLogging` for all categories.
    pub fn set_debug_logging(&mut self, on: bool) -> Result<(), ImportError> {
        // SAFETY: live instance, zero categories.
        let s = unsafe {
            (self.api().fmi2SetDebugLogging)(self.c, fmi2Boolean::from(on), 0, std::ptr::null())
        };
        self.check("fmi2SetDebugLogging", s).map(drop)
    }

    /// `fmi2SetupExperiment`; `tolerance: None` leaves it undefined (the FMU's own default).
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), ImportError> {
        // SAFETY: live instance.
        let s = unsafe {
            (self.api().fmi2SetupExperiment)(
                self.c,
                fmi2Boolean::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                fmi2Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s).map(drop)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), ImportError> {
        // SAFETY: live instance.
        let s = unsafe { (self.api().fmi2EnterInitializationMode)(self.c) };
        self.check("fmi2EnterInitializationMode", s).map(drop)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), ImportError> {
        // SAFETY: live instance.
        let s = unsafe { (self.api().fmi2ExitInitializationMode)(self.c) };
        self.check("fmi2ExitInitializationMode", s).map(drop)
    }

    /// `fmi2DoStep`; `fmi2Discard` is an outcome, not an error.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ImportError> {
        // SAFETY: live instance.
        let raw = unsafe { (self.api().fmi2DoStep)(self.c, t, h, fmi2True) };
        if Status::from_raw(raw) == Status::Discard {
            let mut last = f64::NAN;
            // SAFETY: live instance, valid out pointer.
            let s = unsafe {
                (self.api().fmi2GetRealStatus)(self.c, fmi2LastSuccessfulTime, &mut last)
            };
            if Status::from_raw(s) != Status::Ok {
                last = t;
            }
            return Ok(StepOutcome::Discarded {
                last_successful_time: last,
            });
        }
        self.check("fmi2DoStep", raw)
            .map(|_| StepOutcome::Completed)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), ImportError> {
        // SAFETY: live instance.
        let s = unsafe { (self.api().fmi2Terminate)(self.c) };
        self.check("fmi2Terminate", s).map(drop)
    }

    /// `fmi2Reset`: back to the instantiated state with start values, ready for another run.
    pub fn reset(&mut self) -> Result<(), ImportError> {
        // SAFETY: live instance.
        let s = unsafe { (self.api().fmi2Reset)(self.c) };
        self.check("fmi2Reset", s).map(drop)
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        // SAFETY: both slices have at least n elements.
        let s = unsafe { (self.api().fmi2SetReal)(self.c, vrs.as_ptr(), n, values.as_ptr()) };
        self.check("fmi2SetReal", s).map(drop)
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        // SAFETY: both slices have at least n elements.
        let s = unsafe { (self.api().fmi2GetReal)(self.c, vrs.as_ptr(), n, values.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(drop)
    }

    /// `fmi2SetInteger` (also Enumerations).
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        // SAFETY: both slices have at least n elements.
        let s = unsafe { (self.api().fmi2SetInteger)(self.c, vrs.as_ptr(), n, values.as_ptr()) };
        self.check("fmi2SetInteger", s).map(drop)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        // SAFETY: both slices have at least n elements.
        let s =
            unsafe { (self.api().fmi2GetInteger)(self.c, vrs.as_ptr(), n, values.as_mut_ptr()) };
        self.check("fmi2GetInteger", s).map(drop)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), ImportError> {
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| fmi2Boolean::from(b)).collect();
        let n = vrs.len().min(raw.len());
        // SAFETY: both slices have at least n elements.
        let s = unsafe { (self.api().fmi2SetBoolean)(self.c, vrs.as_ptr(), n, raw.as_ptr()) };
        self.check("fmi2SetBoolean", s).map(drop)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ImportError> {
        let mut raw = vec![0; vrs.len().min(values.len())];
        // SAFETY: raw has n elements.
        let s = unsafe {
            (self.api().fmi2GetBoolean)(self.c, vrs.as_ptr(), raw.len(), raw.as_mut_ptr())
        };
        self.check("fmi2GetBoolean", s)?;
        for (v, r) in values.iter_mut().zip(raw) {
            *v = r != 0;
        }
        Ok(())
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), ImportError> {
        let owned: Vec<CString> = values
            .iter()
            .map(|s| {
                CString::new(*s)
                    .map_err(|_| ImportError::Io(format!("string value {s:?} contains NUL")))
            })
            .collect::<Result<_, _>>()?;
        let ptrs: Vec<fmi2String> = owned.iter().map(|s| s.as_ptr()).collect();
        let n = vrs.len().min(ptrs.len());
        // SAFETY: ptrs (and the strings) live across the call.
        let s = unsafe { (self.api().fmi2SetString)(self.c, vrs.as_ptr(), n, ptrs.as_ptr()) };
        self.check("fmi2SetString", s).map(drop)
    }

    /// `fmi2GetString`.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, ImportError> {
        let mut ptrs: Vec<fmi2String> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: ptrs has vrs.len() slots.
        let s = unsafe {
            (self.api().fmi2GetString)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_mut_ptr())
        };
        self.check("fmi2GetString", s)?;
        Ok(ptrs
            .iter()
            .map(|&p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: the FMU returns NUL-terminated strings valid until its next call.
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect())
    }

    /// The value reference and type of a variable, with close matches if it does not exist.
    pub fn lookup(&self, name: &str) -> Result<(u32, VariableType), ImportError> {
        match self.md.variable(name) {
            Some(v) => v
                .variable_type()
                .map(|t| (v.value_reference, t))
                .ok_or_else(|| {
                    ImportError::ModelDescription(format!("variable {name} has no type element"))
                }),
            None => Err(ImportError::UnknownVariable {
                name: name.to_string(),
                suggestions: crate::import::close_matches(
                    name,
                    self.md
                        .model_variables
                        .variables
                        .iter()
                        .map(|v| v.name.as_str()),
                ),
            }),
        }
    }

    /// Set a Real variable by name.
    pub fn set_real_by_name(&mut self, name: &str, value: f64) -> Result<(), ImportError> {
        match self.lookup(name)? {
            (vr, VariableType::Real) => self.set_real(&[vr], &[value]),
            (_, actual) => Err(ImportError::WrongType {
                name: name.into(),
                actual,
                wanted: "Real",
            }),
        }
    }

    /// Get a Real variable by name.
    pub fn get_real_by_name(&mut self, name: &str) -> Result<f64, ImportError> {
        match self.lookup(name)? {
            (vr, VariableType::Real) => {
                let mut v = [0.0];
                self.get_real(&[vr], &mut v)?;
                Ok(v[0])
            }
            (_, actual) => Err(ImportError::WrongType {
                name: name.into(),
                actual,
                wanted: "Real",
            }),
        }
    }

    /// `fmi2GetFMUstate` into a new state.
    pub fn get_state(&mut self) -> Result<FmuState, ImportError> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: live instance, valid out pointer.
        let s = unsafe { (self.api().fmi2GetFMUstate)(self.c, &mut state) };
        self.check("fmi2GetFMUstate", s)?;
        self.states.push(state);
        Ok(FmuState(state))
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&mut self, state: &FmuState) -> Result<(), ImportError> {
        // SAFETY: live instance; the state came from it.
        let s = unsafe { (self.api().fmi2SetFMUstate)(self.c, state.0) };
        self.check("fmi2SetFMUstate", s).map(drop)
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&mut self, state: FmuState) -> Result<(), ImportError> {
        self.states.retain(|&p| p != state.0);
        let mut p = state.0;
        // SAFETY: live instance; the state came from it and is freed once.
        let s = unsafe { (self.api().fmi2FreeFMUstate)(self.c, &mut p) };
        self.check("fmi2FreeFMUstate", s).map(drop)
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, ImportError> {
        let mut size = 0usize;
        // SAFETY: live instance and state, valid out pointer.
        let s = unsafe { (self.api().fmi2SerializedFMUstateSize)(self.c, state.0, &mut size) };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut buf = vec![0u8; size];
        // SAFETY: buf has `size` bytes.
        let s = unsafe {
            (self.api().fmi2SerializeFMUstate)(self.c, state.0, buf.as_mut_ptr().cast(), size)
        };
        self.check("fmi2SerializeFMUstate", s)?;
        Ok(buf)
    }

    /// `fmi2DeSerializeFMUstate` into a new state of this instance.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, ImportError> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: bytes valid for its length; valid out pointer.
        let s = unsafe {
            (self.api().fmi2DeSerializeFMUstate)(
                self.c,
                bytes.as_ptr().cast(),
                bytes.len(),
                &mut state,
            )
        };
        self.check("fmi2DeSerializeFMUstate", s)?;
        self.states.push(state);
        Ok(FmuState(state))
    }

    /// The raw component pointer and function table, for tests that must make calls the safe API
    /// forbids (misuse tests).
    pub fn raw(&self) -> (fmi2Component, &crate::import::library::Api) {
        (self.c, &self.library.api)
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        for mut state in std::mem::take(&mut self.states) {
            // SAFETY: states made by this live instance, freed once.
            unsafe { (self.library.api.fmi2FreeFMUstate)(self.c, &mut state) };
        }
        // SAFETY: freed exactly once; the library outlives this call through the Arc.
        unsafe { (self.library.api.fmi2FreeInstance)(self.c) };
    }
}

unsafe extern "C" fn calloc(n: usize, size: usize) -> *mut c_void {
    // SAFETY: plain libc calloc.
    unsafe { libc::calloc(n, size) }
}

unsafe extern "C" fn free(p: *mut c_void) {
    // SAFETY: plain libc free of a calloc'd pointer.
    unsafe { libc::free(p) }
}
