//! The guards every C entry point of both standards runs first: a panic caught and logged
//! (→ fatal), the instance pointer checked against its magic number, the call checked against the
//! state machine (FMI 2.0 §4.2.4, FMI 3.0 §4.2), NULL arrays with `n > 0` and NULL strings refused.
//! A call that returns an error moves the instance to the error state, a fatal one to the fatal
//! state.

use std::ffi::{CStr, c_char, c_int, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::export::instance::{INSTANCE_MAGIC, Instance};
use crate::export::logging::Category;
use crate::export::model::Model;
use crate::export::state_machine::{Function, State};
use crate::types::*;

pub(crate) const ERROR: fmi2Status = 3;
const FATAL: fmi2Status = 4;

pub(crate) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Run `body` on the instance behind `c` if `function` is legal in its state.
pub(crate) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: Function,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2Status {
    unsafe { guarded(c, name, |inst| inst.check_state(function, name), body) }
}

/// The frame of every entry point of either standard: a NULL or foreign pointer is refused, a
/// fatal instance refuses everything, `check` (the state machine) runs first, an Error or Fatal
/// status moves the instance to that state, and a panic is caught and makes the instance fatal.
pub(crate) unsafe fn guarded<M: Model>(
    c: *mut c_void,
    name: &str,
    check: impl FnOnce(&Instance<M>) -> Result<(), Status>,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> c_int {
    if c.is_null() {
        return ERROR;
    }
    let ptr = c.cast::<Instance<M>>();
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the importer passes back the pointer the instantiate call returned; the magic
        // check catches most stale or foreign pointers.
        let inst = unsafe { &mut *ptr };
        if inst.magic != INSTANCE_MAGIC {
            return Status::Error;
        }
        if inst.fsm == State::Fatal {
            let free = inst.c_name("FreeInstance");
            inst.logger.log(
                Status::Error,
                Category::Error,
                &format!("{name}: the instance is in the fatal state; only {free} is possible"),
            );
            return Status::Error;
        }
        if let Err(status) = check(inst) {
            inst.fsm = State::Error;
            return status;
        }
        inst.trace(|| format!("{name} called in {}", inst.state_label()));
        let status = body(inst);
        match status {
            Status::Error => inst.fsm = State::Error,
            Status::Fatal => inst.fsm = State::Fatal,
            _ => {}
        }
        status
    }));
    match result {
        Ok(status) => status.raw(),
        Err(payload) => {
            // SAFETY: as above; the body panicked, so the model may be inconsistent: go fatal.
            let inst = unsafe { &mut *ptr };
            inst.fsm = State::Fatal;
            inst.logger.log(
                Status::Fatal,
                Category::Fatal,
                &format!(
                    "{name}: internal error (panic: {}); the instance is unusable",
                    panic_text(payload.as_ref())
                ),
            );
            FATAL
        }
    }
}

/// Borrow a C array of `n` items, rejecting NULL when `n > 0`.
pub(crate) unsafe fn slice<'a, T>(
    inst: &Instance<impl Model>,
    ptr: *const T,
    n: usize,
    what: &str,
    function: &str,
) -> Result<&'a [T], Status> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(inst.error(&format!("{function}: {what} is NULL but its length is {n}")));
    }
    // SAFETY: non-NULL and the importer promises `n` elements.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

pub(crate) unsafe fn slice_mut<'a, T>(
    inst: &Instance<impl Model>,
    ptr: *mut T,
    n: usize,
    what: &str,
    function: &str,
) -> Result<&'a mut [T], Status> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(inst.error(&format!("{function}: {what} is NULL but its length is {n}")));
    }
    // SAFETY: non-NULL and the importer promises `n` writable elements.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// The importer's `instanceName`, or why it cannot name an instance: NULL, not UTF-8, or without a
/// character that is not white space (FMI 2.0 §2.1.5, FMI 3.0 §2.3.1: "a non-empty string, i.e.
/// with at least one character that is not a white space").
pub(crate) unsafe fn instance_name<'a>(ptr: *const c_char) -> Result<&'a str, &'static str> {
    if ptr.is_null() {
        return Err("instanceName is NULL");
    }
    // SAFETY: non-NULL, NUL-terminated per the standard.
    match unsafe { CStr::from_ptr(ptr) }.to_str() {
        Err(_) => Err("instanceName is not valid UTF-8"),
        Ok(name) if name.trim().is_empty() => Err(
            "instanceName is empty or white space only; give it a character that is not white space",
        ),
        Ok(name) => Ok(name),
    }
}

/// The UTF-8 strings of the C array `ptrs`; `what[i]` named when one is NULL or not UTF-8.
pub(crate) unsafe fn c_strs<'a>(
    inst: &Instance<impl Model>,
    ptrs: &[*const c_char],
    what: &str,
    function: &str,
) -> Result<Vec<&'a str>, Status> {
    ptrs.iter()
        .enumerate()
        // SAFETY: each the importer's NUL-terminated string, NULL-checked by c_str.
        .map(|(i, &p)| {
            unsafe { c_str(p) }
                .ok_or_else(|| inst.error(&format!("{function}: {what}[{i}] is NULL or not UTF-8")))
        })
        .collect()
}

pub(crate) unsafe fn c_str<'a>(ptr: *const c_char) -> Option<&'a str> {
    if ptr.is_null() {
        return None;
    }
    // SAFETY: non-NULL, NUL-terminated per the standard.
    unsafe { CStr::from_ptr(ptr) }.to_str().ok()
}

macro_rules! tri {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(s) => return s,
        }
    };
}
pub(crate) use tri;
