//! The bodies of the 34 `fmi2*` C functions, generic over the model. Each one runs the guards of
//! `export::guard` (panics caught → `fmi2Fatal` and a log, the instance pointer, the §4.2.4 state,
//! NULL arrays with `n > 0` and NULL strings), then calls [`Instance`]. A call that returns
//! `fmi2Error` moves the instance to the error state, `fmi2Fatal` to the fatal state. The `export_fmu!` macro wraps these as `#[no_mangle]`
//! symbols.
#![allow(
    non_snake_case,
    non_upper_case_globals,
    clippy::missing_safety_doc,
    missing_docs
)]

use std::ffi::{c_char, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::export::fmu_state;
use crate::export::guard::{c_str, c_strs, instance_name, slice, slice_mut, tri, with_instance};
use crate::export::instance::{INSTANCE_MAGIC, Instance, Value};
use crate::export::logging::{Category, Logger};
use crate::export::model::Model;
use crate::export::resource_uri::resource_path;
use crate::export::state_machine::Function;
use crate::guid::guid;
use crate::start_values;
use crate::types::*;
use crate::variables::BaseType;

pub fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

pub fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn fmi2Instantiate<M: Model>(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a non-NULL callbacks pointer points to the importer's struct; we copy its fields.
        let callbacks = unsafe { functions.as_ref() };
        let info = M::info();
        let categories = info.all_log_categories();
        // SAFETY: strings from the importer, NULL-checked.
        let name = unsafe { instance_name(instanceName) };
        let logger = Logger::new(callbacks, name.unwrap_or("?"), &categories, loggingOn != 0);
        let fail = |message: String| {
            logger.log(
                Status::Error,
                Category::Error,
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut::<c_void>()
        };
        let name = match name {
            Ok(name) => name,
            Err(why) => return fail(why.into()),
        };
        if fmuType != fmi2CoSimulation {
            return fail(format!(
                "fmuType {fmuType} is not fmi2CoSimulation ({fmi2CoSimulation}): this FMU only supports Co-Simulation"
            ));
        }
        // SAFETY: as above.
        let resources = unsafe { c_str(fmuResourceLocation) }.and_then(resource_path);
        // The start values the FMU ships in its resources are part of what the GUID identifies.
        let info = match start_values::from_resources(info, resources.as_deref()) {
            Ok(info) => info,
            Err(e) => return fail(e),
        };
        let expected = guid(&info);
        // SAFETY: as above.
        match unsafe { c_str(fmuGUID) } {
            Some(g) if g == expected => {}
            Some(g) => return fail(format!("wrong GUID {g}; this FMU's GUID is {expected}")),
            None => return fail("fmuGUID is NULL".into()),
        }
        let inst: Instance<M> = Instance::new(info, expected, logger, resources);
        inst.trace(|| format!("fmi2Instantiate: instance {name} created"));
        Box::into_raw(Box::new(inst)).cast::<c_void>()
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi2FreeInstance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let ptr = c.cast::<Instance<M>>();
        // SAFETY: pointer from fmi2Instantiate; freed once (magic cleared by Drop).
        if unsafe { (*ptr).magic } == INSTANCE_MAGIC {
            // Allowed in every state, including fatal, so that nothing leaks.
            drop(unsafe { Box::from_raw(ptr) });
        }
    }));
}

pub unsafe fn fmi2SetDebugLogging<M: Model>(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    unsafe {
        with_instance::<M>(c, Function::SetDebugLogging, F, |inst| {
            let cats = tri!(slice(inst, categories, n, "categories", F));
            let names: Vec<String> = tri!(c_strs(inst, cats, "categories", F))
                .into_iter()
                .map(str::to_string)
                .collect();
            inst.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

pub unsafe fn fmi2SetupExperiment<M: Model>(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            Function::SetupExperiment,
            "fmi2SetupExperiment",
            |inst| {
                inst.setup_experiment(
                    (toleranceDefined != 0).then_some(tolerance),
                    startTime,
                    (stopTimeDefined != 0).then_some(stopTime),
                )
            },
        )
    }
}

pub unsafe fn fmi2EnterInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            Function::EnterInitializationMode,
            "fmi2EnterInitializationMode",
            |i| i.enter_initialization_mode(),
        )
    }
}

pub unsafe fn fmi2ExitInitializationMode<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(
            c,
            Function::ExitInitializationMode,
            "fmi2ExitInitializationMode",
            |i| i.exit_initialization_mode(),
        )
    }
}

pub unsafe fn fmi2Terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Function::Terminate, "fmi2Terminate", |i| i.terminate()) }
}

pub unsafe fn fmi2Reset<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe { with_instance::<M>(c, Function::Reset, "fmi2Reset", |i| i.reset()) }
}

pub unsafe fn fmi2GetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    unsafe {
        with_instance::<M>(c, Function::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let out = tri!(slice_mut(inst, value, n, "value", F));
            inst.get_real(vrs, out)
        })
    }
}

pub unsafe fn fmi2GetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetInteger";
    unsafe {
        with_instance::<M>(c, Function::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let out = tri!(slice_mut(inst, value, n, "value", F));
            inst.get_integer(vrs, out)
        })
    }
}

pub unsafe fn fmi2GetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    unsafe {
        with_instance::<M>(c, Function::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let out = tri!(slice_mut(inst, value, n, "value", F));
            let mut values = vec![false; n];
            let status = inst.get_boolean(vrs, &mut values);
            for (o, v) in out.iter_mut().zip(values) {
                *o = fmi2Boolean::from(v);
            }
            status
        })
    }
}

pub unsafe fn fmi2GetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    unsafe {
        with_instance::<M>(c, Function::GetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let out = tri!(slice_mut(inst, value, n, "value", F));
            let ptrs = tri!(inst.get_string(vrs));
            out.copy_from_slice(&ptrs);
            Status::Ok
        })
    }
}

pub unsafe fn fmi2SetReal<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    unsafe {
        with_instance::<M>(c, Function::SetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let vals = tri!(slice(inst, value, n, "value", F));
            let values: Vec<Value<'_>> = vals.iter().map(|&x| Value::Real(x)).collect();
            inst.set_values(BaseType::Real, vrs, &values)
        })
    }
}

pub unsafe fn fmi2SetInteger<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    unsafe {
        with_instance::<M>(c, Function::SetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let vals = tri!(slice(inst, value, n, "value", F));
            let values: Vec<Value<'_>> = vals.iter().map(|&x| Value::Integer(x)).collect();
            inst.set_values(BaseType::Integer, vrs, &values)
        })
    }
}

pub unsafe fn fmi2SetBoolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    unsafe {
        with_instance::<M>(c, Function::SetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let vals = tri!(slice(inst, value, n, "value", F));
            let values: Vec<Value<'_>> = vals.iter().map(|&x| Value::Boolean(x != 0)).collect();
            inst.set_values(BaseType::Boolean, vrs, &values)
        })
    }
}

pub unsafe fn fmi2SetString<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    unsafe {
        with_instance::<M>(c, Function::SetValues, F, |inst| {
            let vrs = tri!(slice(inst, vr, n, "vr", F));
            let vals = tri!(slice(inst, value, n, "value", F));
            let values: Vec<Value> = tri!(c_strs(inst, vals, "value", F))
                .into_iter()
                .map(Value::String)
                .collect();
            inst.set_values(BaseType::String, vrs, &values)
        })
    }
}

fmu_state::fmu_state_entry_points! {
    fmi2Component, fmi2FMUstate, fmi2Byte, fmi2Status;
    fmi2GetFMUstate: Function::GetFMUstate,
    fmi2SetFMUstate: Function::SetFMUstate,
    fmi2FreeFMUstate: Function::FreeFMUstate,
    fmi2SerializedFMUstateSize: Function::SerializedFMUstateSize,
    fmi2SerializeFMUstate: Function::SerializeFMUstate,
    fmi2DeSerializeFMUstate: Function::DeSerializeFMUstate,
}

pub unsafe fn fmi2GetDirectionalDerivative<M: Model>(
    c: fmi2Component,
    _u: *const fmi2ValueReference,
    _nu: usize,
    _k: *const fmi2ValueReference,
    _nk: usize,
    _dk: *const fmi2Real,
    _du: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    unsafe {
        with_instance::<M>(c, Function::GetDirectionalDerivative, F, |inst| {
            inst.error(&format!(
                "{F}: not supported (providesDirectionalDerivative=\"false\")"
            ))
        })
    }
}

pub unsafe fn fmi2SetRealInputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    unsafe {
        with_instance::<M>(c, Function::SetRealInputDerivatives, F, |inst| {
            inst.error(&format!("{F}: not supported (canInterpolateInputs=\"false\"); inputs are held constant over a step"))
        })
    }
}

pub unsafe fn fmi2GetRealOutputDerivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    unsafe {
        with_instance::<M>(c, Function::GetRealOutputDerivatives, F, |inst| {
            inst.error(&format!(
                "{F}: not supported (maxOutputDerivativeOrder=\"0\")"
            ))
        })
    }
}

pub unsafe fn fmi2DoStep<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _noSetPrior: fmi2Boolean,
) -> fmi2Status {
    unsafe { with_instance::<M>(c, Function::DoStep, "fmi2DoStep", |inst| inst.do_step(t, h)) }
}

pub unsafe fn fmi2CancelStep<M: Model>(c: fmi2Component) -> fmi2Status {
    // Reachable only in stepInProgress, which a synchronous DoStep never enters.
    unsafe { with_instance::<M>(c, Function::CancelStep, "fmi2CancelStep", |_| Status::Ok) }
}

fn status_kind_name(s: fmi2StatusKind) -> String {
    match s {
        fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        fmi2PendingStatus => "fmi2PendingStatus".into(),
        fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        fmi2Terminated => "fmi2Terminated".into(),
        other => format!("unknown status kind {other}"),
    }
}

/// A status kind this function cannot answer: `fmi2Discard` ("not able to return the required
/// status information", FMI 2.0 §4.2.3).
fn unavailable<M: Model>(inst: &Instance<M>, function: &str, s: fmi2StatusKind) -> Status {
    inst.logger.log(
        Status::Discard,
        Category::Discard,
        &format!(
            "{function}: {} is not available from this function (DoStep is synchronous)",
            status_kind_name(s)
        ),
    );
    Status::Discard
}

pub unsafe fn fmi2GetStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    unsafe {
        with_instance::<M>(c, Function::GetStatus, F, |inst| {
            if value.is_null() {
                return inst.error(&format!("{F}: value is NULL"));
            }
            unavailable(inst, F, s)
        })
    }
}

pub unsafe fn fmi2GetRealStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    unsafe {
        with_instance::<M>(c, Function::GetStatus, F, |inst| {
            if value.is_null() {
                return inst.error(&format!("{F}: value is NULL"));
            }
            if s != fmi2LastSuccessfulTime {
                return unavailable(inst, F, s);
            }
            *value = inst.last_successful_time();
            Status::Ok
        })
    }
}

pub unsafe fn fmi2GetIntegerStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    unsafe {
        with_instance::<M>(c, Function::GetStatus, F, |inst| {
            if value.is_null() {
                return inst.error(&format!("{F}: value is NULL"));
            }
            unavailable(inst, F, s)
        })
    }
}

pub unsafe fn fmi2GetBooleanStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    unsafe {
        with_instance::<M>(c, Function::GetStatus, F, |inst| {
            if value.is_null() {
                return inst.error(&format!("{F}: value is NULL"));
            }
            if s != fmi2Terminated {
                return unavailable(inst, F, s);
            }
            *value = fmi2Boolean::from(inst.terminated());
            Status::Ok
        })
    }
}

pub unsafe fn fmi2GetStringStatus<M: Model>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    unsafe {
        with_instance::<M>(c, Function::GetStatus, F, |inst| {
            if value.is_null() {
                return inst.error(&format!("{F}: value is NULL"));
            }
            unavailable(inst, F, s)
        })
    }
}
