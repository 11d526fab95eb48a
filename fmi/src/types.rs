//! FMI 2.0 C types and constants (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`), spelled exactly as the
//! C ABI needs them: `fmi2Boolean` is a C `int`, enums are plain `int`s (an unknown integer from an
//! importer must never be transmuted into a Rust enum).
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_double, c_int, c_uint, c_void};

/// `fmi2Component`: the opaque instance pointer.
pub type fmi2Component = *mut c_void;
/// `fmi2ComponentEnvironment`: the importer's opaque pointer, passed back unchanged to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// `fmi2FMUstate`: the opaque FMU state pointer.
pub type fmi2FMUstate = *mut c_void;
/// `fmi2ValueReference`.
pub type fmi2ValueReference = c_uint;
/// `fmi2Real`.
pub type fmi2Real = c_double;
/// `fmi2Integer`.
pub type fmi2Integer = c_int;
/// `fmi2Boolean` (0 or 1; a C `int`, not a Rust `bool`).
pub type fmi2Boolean = c_int;
/// `fmi2String`.
pub type fmi2String = *const c_char;
/// `fmi2Byte`.
pub type fmi2Byte = c_char;
/// `fmi2Status` as the C `int` it is.
pub type fmi2Status = c_int;
/// `fmi2Type` as a C `int`.
pub type fmi2Type = c_int;
/// `fmi2StatusKind` as a C `int`.
pub type fmi2StatusKind = c_int;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2ModelExchange`.
pub const fmi2ModelExchange: fmi2Type = 0;
/// `fmi2CoSimulation`.
pub const fmi2CoSimulation: fmi2Type = 1;

/// `fmi2DoStepStatus`.
pub const fmi2DoStepStatus: fmi2StatusKind = 0;
/// `fmi2PendingStatus`.
pub const fmi2PendingStatus: fmi2StatusKind = 1;
/// `fmi2LastSuccessfulTime`.
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
/// `fmi2Terminated`.
pub const fmi2Terminated: fmi2StatusKind = 3;

/// The status codes of FMI 2.0 §2.1.3, ordered by severity so that the worst of several is `max`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Status {
    /// `fmi2OK`
    Ok = 0,
    /// `fmi2Warning`
    Warning = 1,
    /// `fmi2Discard`
    Discard = 2,
    /// `fmi2Error`
    Error = 3,
    /// `fmi2Fatal`
    Fatal = 4,
    /// `fmi2Pending`
    Pending = 5,
}

impl Status {
    /// The C value.
    pub fn raw(self) -> fmi2Status {
        self as fmi2Status
    }

    /// Decode a C value; anything unknown is treated as `Fatal` (the importer must not trust it).
    pub fn from_raw(raw: fmi2Status) -> Status {
        match raw {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            5 => Status::Pending,
            _ => Status::Fatal,
        }
    }

    /// The FMI spelling, e.g. `fmi2Discard`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

/// `fmi2CallbackLogger`: C-variadic. Stable Rust can call it but not define one (the importer side uses
/// a small C shim, see `import::logger`).
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;
/// `fmi2CallbackAllocateMemory`.
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>;
/// `fmi2CallbackFreeMemory`.
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(*mut c_void)>;
/// `fmi2StepFinished`.
pub type fmi2StepFinished = Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>;

/// `fmi2CallbackFunctions` (declared under `#pragma pack(push,8)`: natural alignment on 64-bit).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger, required by the standard.
    pub logger: fmi2CallbackLogger,
    /// Memory allocation (unused: `canNotUseMemoryManagementFunctions="true"`).
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// Memory release (unused).
    pub freeMemory: fmi2CallbackFreeMemory,
    /// Asynchronous step notification (unused: no asynchronous DoStep).
    pub stepFinished: fmi2StepFinished,
    /// Passed unchanged as the first logger argument.
    pub componentEnvironment: fmi2ComponentEnvironment,
}
