//! The safe wrapper around one imported FMU instance, of either standard: every call checks the
//! status, collects what the FMU logged, and turns Error/Fatal into a typed [`ImportError`]. The
//! instance is freed on drop.
//!
//! The two standards behind one API (docs/fmi.md, "FMI 3.0"):
//! - value references are the FMU's own: per base type in 2.0, unique in 3.0;
//! - Real is Float64, Integer is Int32, and an Enumeration is an Int32 in 2.0 but an Int64 in 3.0
//!   (the integer getters and setters pick the call per variable);
//! - 3.0 has no `fmi2SetupExperiment`: the experiment is kept and handed to
//!   `fmi3EnterInitializationMode`;
//! - a 3.0 instance is made with `loggingOn = true`, because a 3.0 FMU with logging off may not log
//!   even its errors (FMI 3.0 §2.3.1); unless debug logging was asked for, its declared `logStatus*`
//!   categories are then the only ones switched on (`loggingOn = true` switches on all of them); the
//!   log kept is bounded ([`MAX_LOG_MESSAGES`]).

use std::collections::HashSet;
use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::sync::{Arc, Mutex};

use crate::import::library::{Api, Api3, Apis, Library};
use crate::import::{Fmu, ImportError};
use crate::model_description::{ModelDescription, VariableType};
use crate::types::*;
use crate::types3::*;

/// At most this many log messages are kept between two [`Instance::take_log`] calls; the oldest go
/// first, so that a chatty FMU cannot grow the importer without bound.
pub const MAX_LOG_MESSAGES: usize = 1000;

type Log = Mutex<Vec<LogMessage>>;

fn push(log: &Log, message: LogMessage) {
    if let Ok(mut log) = log.lock() {
        if log.len() >= MAX_LOG_MESSAGES {
            log.drain(..MAX_LOG_MESSAGES / 2);
        }
        log.push(message);
    }
}

fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: a NUL-terminated string from the FMU or the shim, valid during the callback.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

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
    // SAFETY: ctx is the `Log` boxed in the Instance, alive while it is.
    let log = unsafe { &*(ctx as *const Log) };
    push(
        log,
        LogMessage {
            status: Status::from_raw(status),
            category: text(category),
            message: text(message),
        },
    );
}

/// The `fmi3LogMessageCallback`: the environment is the instance's `Log`.
unsafe extern "C" fn collect3(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: env is the `Log` boxed in the Instance, alive while it is.
    let log = unsafe { &*(env as *const Log) };
    push(
        log,
        LogMessage {
            status: Status::from_raw(status),
            category: text(category),
            message: text(message),
        },
    );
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
pub struct FmuState(*mut c_void);

/// An instance of an imported FMU.
pub struct Instance {
    library: Arc<Library>,
    md: Arc<ModelDescription>,
    c: *mut c_void,
    log: Box<Log>,
    _env: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
    states: Vec<*mut c_void>,
    /// FMI 3.0: the value references of Enumerations (Int64 there).
    enumerations: HashSet<u32>,
    /// FMI 3.0: the experiment `setup_experiment` was given, for `fmi3EnterInitializationMode`.
    experiment: (Option<f64>, f64, Option<f64>),
}

// SAFETY: an FMI instance may be driven from any one thread at a time (FMI 2.0 §2.1, FMI 3.0
// §2.2.5); `&mut self` methods guarantee that.
unsafe impl Send for Instance {}

/// Call `$two` of the 2.0 table or `$three` of the 3.0 one, whichever the library has; gives the
/// standard's prefix, the function's name and its raw status for [`Instance::check`].
macro_rules! call {
    ($self:ident, $two:ident($($a2:expr),*), $three:ident($($a3:expr),*)) => {
        // SAFETY: a live instance of this library, and arguments as the standard fixes them (each
        // caller documents its buffers).
        match &$self.library.api {
            Apis::V2(api) => ("fmi2", stringify!($two), unsafe { (api.$two)($self.c, $($a2),*) }),
            Apis::V3(api) => ("fmi3", stringify!($three), unsafe { (api.$three)($self.c, $($a3),*) }),
        }
    };
}

impl Instance {
    pub(crate) fn new(fmu: &Fmu, name: &str, logging_on: bool) -> Result<Instance, ImportError> {
        let log: Box<Log> = Box::new(Mutex::new(Vec::new()));
        let log_ptr = (&*log as *const Log).cast_mut().cast::<c_void>();
        let mut env = Box::new(LogEnv {
            sink: collect,
            ctx: log_ptr,
        });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_rs_import_logger),
            allocateMemory: Some(calloc),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: (&mut *env as *mut LogEnv).cast(),
        });
        let name_c =
            CString::new(name).map_err(|_| ImportError::Io("instance name contains NUL".into()))?;
        let token = CString::new(fmu.md.guid.clone())
            .map_err(|_| ImportError::Io("GUID contains NUL".into()))?;
        let (function, c) = match &fmu.library.api {
            Apis::V2(api) => {
                let uri = CString::new(fmu.resource_uri())
                    .map_err(|_| ImportError::Io("path contains NUL".into()))?;
                // SAFETY: all strings live across the call; callbacks stay boxed for the
                // instance's lifetime.
                let c = unsafe {
                    (api.fmi2Instantiate)(
                        name_c.as_ptr(),
                        fmi2CoSimulation,
                        token.as_ptr(),
                        uri.as_ptr(),
                        &*callbacks,
                        fmi2False,
                        fmi2Boolean::from(logging_on),
                    )
                };
                ("fmi2Instantiate", c)
            }
            Apis::V3(api) => {
                let path = CString::new(fmu.resource_path())
                    .map_err(|_| ImportError::Io("path contains NUL".into()))?;
                // SAFETY: as above; the environment is the boxed log, alive as long as the
                // instance.
                let c = unsafe {
                    (api.fmi3InstantiateCoSimulation)(
                        name_c.as_ptr(),
                        token.as_ptr(),
                        path.as_ptr(),
                        fmi3False,
                        fmi3True,
                        fmi3False,
                        fmi3False,
                        std::ptr::null(),
                        0,
                        log_ptr,
                        Some(collect3),
                        None,
                    )
                };
                ("fmi3InstantiateCoSimulation", c)
            }
        };
        if c.is_null() {
            let log = log
                .lock()
                .map(|mut l| std::mem::take(&mut *l))
                .unwrap_or_default();
            return Err(ImportError::Instantiate { function, log });
        }
        let enumerations = fmu
            .md
            .model_variables
            .variables
            .iter()
            .filter(|v| v.enumeration.is_some())
            .map(|v| v.value_reference)
            .collect();
        let inst = Instance {
            library: fmu.library.clone(),
            md: fmu.md.clone(),
            c,
            log,
            _env: env,
            _callbacks: callbacks,
            states: Vec::new(),
            enumerations,
            experiment: (None, 0.0, None),
        };
        if !logging_on {
            inst.log_statuses_only();
        }
        Ok(inst)
    }

    /// A 3.0 instance's debug logging narrowed to its declared status categories (those named
    /// `logStatus…`, FMI 3.0 §2.4.5's recommended names), when it declares any. Best effort: an FMU
    /// that refuses keeps logging everything, which costs time, not correctness.
    fn log_statuses_only(&self) {
        let Apis::V3(api) = &self.library.api else {
            return;
        };
        let names: Vec<CString> = self
            .md
            .log_categories
            .iter()
            .flat_map(|l| &l.categories)
            .filter(|c| c.name.starts_with("logStatus"))
            .filter_map(|c| CString::new(c.name.as_str()).ok())
            .collect();
        if names.is_empty() {
            return;
        }
        let pointers: Vec<*const c_char> = names.iter().map(|n| n.as_ptr()).collect();
        // SAFETY: a live instance; the names outlive both calls.
        unsafe {
            (api.fmi3SetDebugLogging)(self.c, fmi3False, 0, std::ptr::null());
            (api.fmi3SetDebugLogging)(self.c, fmi3True, pointers.len(), pointers.as_ptr());
        }
        self.take_log();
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

    fn check(
        &self,
        (prefix, function, raw): (&'static str, &'static str, c_int),
    ) -> Result<Status, ImportError> {
        let status = Status::from_raw(raw);
        match status {
            Status::Ok | Status::Warning => Ok(status),
            _ => Err(ImportError::Call {
                function,
                status: status_name(prefix, status),
                log: self.take_log(),
            }),
        }
    }

    fn is_fmi3(&self) -> bool {
        matches!(self.library.api, Apis::V3(_))
    }

    /// `fmi2SetDebugLogging` / `fmi3SetDebugLogging` for all categories.
    pub fn set_debug_logging(&mut self, on: bool) -> Result<(), ImportError> {
        let null = std::ptr::null();
        let r = call!(
            self,
            fmi2SetDebugLogging(fmi2Boolean::from(on), 0, null),
            fmi3SetDebugLogging(fmi3Boolean::from(on), 0, null)
        );
        self.check(r).map(drop)
    }

    /// `fmi2SetupExperiment`; `tolerance: None` leaves it undefined (the FMU's own default). For
    /// FMI 3.0 the experiment is kept for [`Instance::enter_initialization_mode`].
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), ImportError> {
        let Apis::V2(api) = &self.library.api else {
            self.experiment = (tolerance, start, stop);
            return Ok(());
        };
        // SAFETY: live instance.
        let s = unsafe {
            (api.fmi2SetupExperiment)(
                self.c,
                fmi2Boolean::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                fmi2Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check(("fmi2", "fmi2SetupExperiment", s)).map(drop)
    }

    /// `fmi2EnterInitializationMode` / `fmi3EnterInitializationMode` (with the experiment).
    pub fn enter_initialization_mode(&mut self) -> Result<(), ImportError> {
        let (tolerance, start, stop) = self.experiment;
        let r = call!(
            self,
            fmi2EnterInitializationMode(),
            fmi3EnterInitializationMode(
                fmi3Boolean::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                fmi3Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0)
            )
        );
        self.check(r).map(drop)
    }

    /// `fmi2ExitInitializationMode` / `fmi3ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), ImportError> {
        let r = call!(
            self,
            fmi2ExitInitializationMode(),
            fmi3ExitInitializationMode()
        );
        self.check(r).map(drop)
    }

    /// `fmi2DoStep` / `fmi3DoStep`; a discarded step (or, in 3.0, one after which the FMU asks to
    /// terminate) is an outcome, not an error.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ImportError> {
        match &self.library.api {
            Apis::V2(api) => {
                // SAFETY: live instance.
                let raw = unsafe { (api.fmi2DoStep)(self.c, t, h, fmi2True) };
                if Status::from_raw(raw) == Status::Discard {
                    let mut last = f64::NAN;
                    // SAFETY: live instance, valid out pointer.
                    let s = unsafe {
                        (api.fmi2GetRealStatus)(self.c, fmi2LastSuccessfulTime, &mut last)
                    };
                    if Status::from_raw(s) != Status::Ok {
                        last = t;
                    }
                    return Ok(StepOutcome::Discarded {
                        last_successful_time: last,
                    });
                }
                self.check(("fmi2", "fmi2DoStep", raw))
                    .map(|_| StepOutcome::Completed)
            }
            Apis::V3(api) => {
                let (mut event, mut terminate, mut early, mut last) =
                    (fmi3False, fmi3False, fmi3False, f64::NAN);
                // SAFETY: live instance, valid out pointers.
                let raw = unsafe {
                    (api.fmi3DoStep)(
                        self.c,
                        t,
                        h,
                        fmi3True,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                let status = Status::from_raw(raw);
                if status == Status::Discard || (status <= Status::Warning && terminate != 0) {
                    return Ok(StepOutcome::Discarded {
                        last_successful_time: if last.is_finite() { last } else { t },
                    });
                }
                self.check(("fmi3", "fmi3DoStep", raw))?;
                // Early return was not allowed at instantiation: a step that ends short of t + h
                // while saying OK would silently shift the communication grid.
                if early != 0 && last < t + h {
                    return Err(ImportError::Call {
                        function: "fmi3DoStep",
                        status: "fmi3OK with earlyReturn = true, which was not allowed",
                        log: self.take_log(),
                    });
                }
                Ok(StepOutcome::Completed)
            }
        }
    }

    /// `fmi2Terminate` / `fmi3Terminate`.
    pub fn terminate(&mut self) -> Result<(), ImportError> {
        let r = call!(self, fmi2Terminate(), fmi3Terminate());
        self.check(r).map(drop)
    }

    /// `fmi2Reset` / `fmi3Reset`: back to the instantiated state with start values, ready for
    /// another run.
    pub fn reset(&mut self) -> Result<(), ImportError> {
        let r = call!(self, fmi2Reset(), fmi3Reset());
        self.check(r).map(drop)
    }

    /// `fmi2SetReal` / `fmi3SetFloat64`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        let (v, p) = (vrs.as_ptr(), values.as_ptr());
        let r = call!(self, fmi2SetReal(v, n, p), fmi3SetFloat64(v, n, p, n));
        self.check(r).map(drop)
    }

    /// `fmi2GetReal` / `fmi3GetFloat64`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        let (v, p) = (vrs.as_ptr(), values.as_mut_ptr());
        let r = call!(self, fmi2GetReal(v, n, p), fmi3GetFloat64(v, n, p, n));
        self.check(r).map(drop)
    }

    /// Whether the 3.0 call for these integer references is Int64 (all Enumerations) or Int32 (no
    /// Enumeration); None when they are mixed.
    fn int64(&self, vrs: &[u32]) -> Option<bool> {
        let enums = vrs.iter().filter(|v| self.enumerations.contains(v)).count();
        match enums {
            0 => Some(false),
            n if n == vrs.len() => Some(true),
            _ => None,
        }
    }

    /// `fmi2SetInteger` (also Enumerations) / `fmi3SetInt32`, or `fmi3SetInt64` for Enumerations.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        let Apis::V3(api) = &self.library.api else {
            let (v, p) = (vrs.as_ptr(), values.as_ptr());
            let r = call!(self, fmi2SetInteger(v, n, p), fmi3SetInt32(v, n, p, n));
            return self.check(r).map(drop);
        };
        match self.int64(&vrs[..n]) {
            Some(false) => {
                // SAFETY: both slices have at least n elements.
                let s = unsafe { (api.fmi3SetInt32)(self.c, vrs.as_ptr(), n, values.as_ptr(), n) };
                self.check(("fmi3", "fmi3SetInt32", s)).map(drop)
            }
            Some(true) => {
                let wide: Vec<i64> = values[..n].iter().map(|&x| i64::from(x)).collect();
                // SAFETY: both have n elements.
                let s = unsafe { (api.fmi3SetInt64)(self.c, vrs.as_ptr(), n, wide.as_ptr(), n) };
                self.check(("fmi3", "fmi3SetInt64", s)).map(drop)
            }
            None => (0..n).try_for_each(|i| self.set_integer(&vrs[i..=i], &values[i..=i])),
        }
    }

    /// `fmi2GetInteger` / `fmi3GetInt32`, or `fmi3GetInt64` for Enumerations.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        let Apis::V3(api) = &self.library.api else {
            let (v, p) = (vrs.as_ptr(), values.as_mut_ptr());
            let r = call!(self, fmi2GetInteger(v, n, p), fmi3GetInt32(v, n, p, n));
            return self.check(r).map(drop);
        };
        match self.int64(&vrs[..n]) {
            Some(false) => {
                // SAFETY: both slices have at least n elements.
                let s =
                    unsafe { (api.fmi3GetInt32)(self.c, vrs.as_ptr(), n, values.as_mut_ptr(), n) };
                self.check(("fmi3", "fmi3GetInt32", s)).map(drop)
            }
            Some(true) => {
                let mut wide = vec![0i64; n];
                // SAFETY: both have n elements.
                let s =
                    unsafe { (api.fmi3GetInt64)(self.c, vrs.as_ptr(), n, wide.as_mut_ptr(), n) };
                self.check(("fmi3", "fmi3GetInt64", s))?;
                for (v, w) in values.iter_mut().zip(wide) {
                    // An item beyond 32 bits was refused when the modelDescription was read.
                    *v = i32::try_from(w).unwrap_or(i32::MIN);
                }
                Ok(())
            }
            None => (0..n).try_for_each(|i| {
                let mut one = [0];
                self.get_integer(&vrs[i..=i], &mut one)?;
                values[i] = one[0];
                Ok(())
            }),
        }
    }

    /// `fmi2SetBoolean` / `fmi3SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        let two: Vec<fmi2Boolean> = values[..n].iter().map(|&b| fmi2Boolean::from(b)).collect();
        let three: Vec<fmi3Boolean> = values[..n].iter().map(|&b| fmi3Boolean::from(b)).collect();
        let (v, p2, p3) = (vrs.as_ptr(), two.as_ptr(), three.as_ptr());
        let r = call!(self, fmi2SetBoolean(v, n, p2), fmi3SetBoolean(v, n, p3, n));
        self.check(r).map(drop)
    }

    /// `fmi2GetBoolean` / `fmi3GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), ImportError> {
        let n = vrs.len().min(values.len());
        let mut two: Vec<fmi2Boolean> = vec![0; n];
        let mut three: Vec<fmi3Boolean> = vec![0; n];
        let (v, p2, p3) = (vrs.as_ptr(), two.as_mut_ptr(), three.as_mut_ptr());
        let r = call!(self, fmi2GetBoolean(v, n, p2), fmi3GetBoolean(v, n, p3, n));
        self.check(r)?;
        for (i, value) in values.iter_mut().take(n).enumerate() {
            *value = if self.is_fmi3() {
                three[i] != 0
            } else {
                two[i] != 0
            };
        }
        Ok(())
    }

    /// `fmi2SetString` / `fmi3SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), ImportError> {
        let owned: Vec<CString> = values
            .iter()
            .map(|s| {
                CString::new(*s)
                    .map_err(|_| ImportError::Io(format!("string value {s:?} contains NUL")))
            })
            .collect::<Result<_, _>>()?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        let n = vrs.len().min(ptrs.len());
        let (v, p) = (vrs.as_ptr(), ptrs.as_ptr());
        let r = call!(self, fmi2SetString(v, n, p), fmi3SetString(v, n, p, n));
        self.check(r).map(drop)
    }

    /// `fmi2GetString` / `fmi3GetString`.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, ImportError> {
        let n = vrs.len();
        let mut ptrs: Vec<*const c_char> = vec![std::ptr::null(); n];
        let (v, p) = (vrs.as_ptr(), ptrs.as_mut_ptr());
        let r = call!(self, fmi2GetString(v, n, p), fmi3GetString(v, n, p, n));
        self.check(r)?;
        // The FMU's strings are valid until its next call: copied now.
        Ok(ptrs.iter().map(|&p| text(p)).collect())
    }
    /// The value reference and type of a variable, with close matches if it does not exist.
    pub fn lookup(&self, name: &str) -> Result<(u32, VariableType), ImportError> {
        match self.md.variable(name) {
            Some(v) => v
                .variable_type()
                .map(|t| (v.value_reference, t))
                .ok_or_else(|| {
                    ImportError::ModelDescription(match &v.unsupported {
                        Some(why) => format!("variable {name} is {why}"),
                        None => format!("variable {name} has no type element"),
                    })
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

    /// `fmi2GetFMUstate` / `fmi3GetFMUState` into a new state.
    pub fn get_state(&mut self) -> Result<FmuState, ImportError> {
        let mut state: *mut c_void = std::ptr::null_mut();
        let p = &mut state as *mut *mut c_void;
        let r = call!(self, fmi2GetFMUstate(p), fmi3GetFMUState(p));
        self.check(r)?;
        self.states.push(state);
        Ok(FmuState(state))
    }

    /// `fmi2SetFMUstate` / `fmi3SetFMUState`.
    pub fn set_state(&mut self, state: &FmuState) -> Result<(), ImportError> {
        let r = call!(self, fmi2SetFMUstate(state.0), fmi3SetFMUState(state.0));
        self.check(r).map(drop)
    }

    /// `fmi2FreeFMUstate` / `fmi3FreeFMUState`.
    pub fn free_state(&mut self, state: FmuState) -> Result<(), ImportError> {
        self.states.retain(|&p| p != state.0);
        let mut s = state.0;
        let p = &mut s as *mut *mut c_void;
        let r = call!(self, fmi2FreeFMUstate(p), fmi3FreeFMUState(p));
        self.check(r).map(drop)
    }

    /// The serialized-size and serialize calls of either standard.
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, ImportError> {
        let mut size = 0usize;
        let sp = &mut size as *mut usize;
        let r = call!(
            self,
            fmi2SerializedFMUstateSize(state.0, sp),
            fmi3SerializedFMUStateSize(state.0, sp)
        );
        self.check(r)?;
        let mut buf = vec![0u8; size];
        let b = buf.as_mut_ptr();
        let r = call!(
            self,
            fmi2SerializeFMUstate(state.0, b.cast(), size),
            fmi3SerializeFMUState(state.0, b, size)
        );
        self.check(r)?;
        Ok(buf)
    }

    /// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState` into a new state of this instance.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, ImportError> {
        let mut state: *mut c_void = std::ptr::null_mut();
        let (b, n, p) = (bytes.as_ptr(), bytes.len(), &mut state as *mut *mut c_void);
        let r = call!(
            self,
            fmi2DeSerializeFMUstate(b.cast(), n, p),
            fmi3DeserializeFMUState(b, n, p)
        );
        self.check(r)?;
        self.states.push(state);
        Ok(FmuState(state))
    }

    /// The raw instance pointer and FMI 2.0 function table (None for a 3.0 FMU), for tests that
    /// must make calls the safe API forbids (misuse tests).
    pub fn raw(&self) -> Option<(fmi2Component, &Api)> {
        match &self.library.api {
            Apis::V2(api) => Some((self.c, api)),
            Apis::V3(_) => None,
        }
    }

    /// The raw instance pointer, FMI 3.0 function table (None for a 2.0 FMU) and library (for the
    /// symbols the table leaves out), for misuse tests.
    pub fn raw3(&self) -> Option<(fmi3Instance, &Api3, &Library)> {
        match &self.library.api {
            Apis::V3(api) => Some((self.c, api, &self.library)),
            Apis::V2(_) => None,
        }
    }
}

/// A status spelled in the standard of the call (`fmi2Discard`, `fmi3Discard`).
fn status_name(prefix: &'static str, status: Status) -> &'static str {
    if prefix == "fmi2" {
        return status.name();
    }
    match status {
        Status::Ok => "fmi3OK",
        Status::Warning => "fmi3Warning",
        Status::Discard => "fmi3Discard",
        Status::Error => "fmi3Error",
        Status::Fatal | Status::Pending => "fmi3Fatal",
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        for mut state in std::mem::take(&mut self.states) {
            let p = &mut state as *mut *mut c_void;
            let _ = call!(self, fmi2FreeFMUstate(p), fmi3FreeFMUState(p));
        }
        // SAFETY: freed exactly once; the library outlives this call through the Arc.
        match &self.library.api {
            Apis::V2(api) => unsafe { (api.fmi2FreeInstance)(self.c) },
            Apis::V3(api) => unsafe { (api.fmi3FreeInstance)(self.c) },
        }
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
