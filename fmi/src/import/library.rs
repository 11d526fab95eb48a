//! `dlopen` of an FMU's shared library and the 34 FMI 2.0 Co-Simulation symbols, resolved once. A
//! missing symbol is an error naming it (FMI 2.0 §2.3 requires all of them).
#![allow(non_snake_case)]

use std::ffi::{CStr, CString, c_char, c_int, c_void};
use std::path::Path;

use crate::import::ImportError;
use crate::types::*;

macro_rules! api {
    ($($name:ident: fn($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        /// The FMI 2.0 CS function table of one loaded library.
        #[allow(missing_docs)]
        pub struct Api {
            $(pub $name: unsafe extern "C" fn($($arg),*) $(-> $ret)?,)*
        }

        impl Api {
            /// Resolve every symbol from `handle`.
            unsafe fn resolve(handle: *mut c_void) -> Result<Api, ImportError> {
                Ok(Api {
                    $($name: {
                        let sym = CString::new(stringify!($name)).map_err(|_| ImportError::MissingSymbol(stringify!($name).into()))?;
                        // SAFETY: handle is a live dlopen handle.
                        let ptr = unsafe { libc::dlsym(handle, sym.as_ptr()) };
                        if ptr.is_null() {
                            return Err(ImportError::MissingSymbol(stringify!($name).into()));
                        }
                        // SAFETY: the standard fixes this symbol's C signature.
                        unsafe { std::mem::transmute::<*mut c_void, unsafe extern "C" fn($($arg),*) $(-> $ret)?>(ptr) }
                    },)*
                })
            }
        }

        /// The names of the functions, in the order of the standard's headers.
        pub const SYMBOLS: &[&str] = &[$(stringify!($name)),*];
    };
}

api! {
    fmi2GetTypesPlatform: fn() -> *const c_char;
    fmi2GetVersion: fn() -> *const c_char;
    fmi2SetDebugLogging: fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
    fmi2Instantiate: fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
    fmi2FreeInstance: fn(fmi2Component);
    fmi2SetupExperiment: fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
    fmi2EnterInitializationMode: fn(fmi2Component) -> fmi2Status;
    fmi2ExitInitializationMode: fn(fmi2Component) -> fmi2Status;
    fmi2Terminate: fn(fmi2Component) -> fmi2Status;
    fmi2Reset: fn(fmi2Component) -> fmi2Status;
    fmi2GetReal: fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
    fmi2GetInteger: fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
    fmi2GetBoolean: fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
    fmi2GetString: fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
    fmi2SetReal: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
    fmi2SetInteger: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
    fmi2SetBoolean: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
    fmi2SetString: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
    fmi2GetFMUstate: fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    fmi2SetFMUstate: fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
    fmi2FreeFMUstate: fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    fmi2SerializedFMUstateSize: fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
    fmi2SerializeFMUstate: fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
    fmi2DeSerializeFMUstate: fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
    fmi2GetDirectionalDerivative: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2ValueReference, usize, *const fmi2Real, *mut fmi2Real) -> fmi2Status;
    fmi2SetRealInputDerivatives: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status;
    fmi2GetRealOutputDerivatives: fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status;
    fmi2DoStep: fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
    fmi2CancelStep: fn(fmi2Component) -> fmi2Status;
    fmi2GetStatus: fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
    fmi2GetRealStatus: fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
    fmi2GetIntegerStatus: fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
    fmi2GetBooleanStatus: fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
    fmi2GetStringStatus: fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;
}

/// A loaded FMU library; `dlclose`d on drop (after every instance of it is gone, via `Arc`).
pub struct Library {
    handle: *mut c_void,
    /// The resolved functions.
    pub api: Api,
}

// SAFETY: dlopen handles and function pointers may be used from any thread; instance-level thread
// safety is the FMU's business (FMI 2.0 §2.1: distinct instances may run in parallel).
unsafe impl Send for Library {}
unsafe impl Sync for Library {}

impl Library {
    /// `dlopen(path, RTLD_NOW | RTLD_LOCAL)` and resolve the API.
    pub fn open(path: &Path) -> Result<Library, ImportError> {
        let cpath = CString::new(path.as_os_str().as_encoded_bytes())
            .map_err(|_| ImportError::Load(format!("{}: path contains NUL", path.display())))?;
        // SAFETY: valid C string; flags are standard.
        let handle = unsafe { libc::dlopen(cpath.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(ImportError::Load(format!(
                "{}: {}",
                path.display(),
                dlerror()
            )));
        }
        // SAFETY: live handle.
        match unsafe { Api::resolve(handle) } {
            Ok(api) => Ok(Library { handle, api }),
            Err(e) => {
                // SAFETY: live handle, closed once.
                unsafe { libc::dlclose(handle) };
                Err(e)
            }
        }
    }
}

fn dlerror() -> String {
    // SAFETY: dlerror returns NULL or a valid C string.
    let msg = unsafe { libc::dlerror() };
    if msg.is_null() {
        "unknown dlopen error".into()
    } else {
        // SAFETY: non-NULL C string from dlerror.
        unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned()
    }
}

impl Drop for Library {
    fn drop(&mut self) {
        // SAFETY: live handle, closed once; no instance outlives the Arc that owns this.
        let _: c_int = unsafe { libc::dlclose(self.handle) };
    }
}
