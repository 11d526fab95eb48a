//! The bodies of the 75 `fmi3*` C functions, generic over the model, on the same [`Instance`] as
//! the 2.0 ones (`export::entry`). Each one runs in the same frame (panics caught, pointer, state
//! and array checks) with the 3.0 state machine of [`Function3`]. A value reference is the 3.0 one
//! of `model_description::v3` (one block per base type); it is checked against the variable's type
//! before the shared code sees the 2.0 reference it stands for (`values`). Functions of features
//! this FMU does not have (event mode, clocks, derivatives, Model Exchange, Scheduled Execution)
//! return `fmi3Error` naming the capability flag that says so.
#![allow(
    non_snake_case,
    non_upper_case_globals,
    clippy::missing_safety_doc,
    clippy::too_many_arguments,
    missing_docs
)]

use std::ffi::c_void;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use crate::export::fmu_state;
use crate::export::guard::{c_str, c_strs, guarded, instance_name, slice, tri};
use crate::export::instance::Instance;
use crate::export::logging::{Category, Logger};
use crate::export::model::Model;
use crate::export::state_machine3::Function3;
use crate::guid::guid;
use crate::types::Status;
use crate::types3::*;

mod values;
pub use values::*;

/// Run `body` on the instance behind `c` if `function` is legal in its state (FMI 3.0 §4.2).
unsafe fn with_instance<M: Model>(
    c: fmi3Instance,
    function: Function3,
    name: &str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi3Status {
    unsafe { guarded(c, name, |inst| inst.check_state3(function, name), body) }
}

/// A function legal in no state this FMU can be in: the state check refuses it with its reason.
unsafe fn never<M: Model>(c: fmi3Instance, function: Function3, name: &str) -> fmi3Status {
    unsafe { with_instance::<M>(c, function, name, |_| Status::Error) }
}

/// A function the state machine allows but this FMU does not provide.
unsafe fn unsupported<M: Model>(
    c: fmi3Instance,
    function: Function3,
    name: &str,
    why: &str,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, function, name, |inst| {
            inst.error(&format!("{name}: not supported ({why})"))
        })
    }
}

pub unsafe fn fmi3GetVersion<M: Model>() -> *const std::ffi::c_char {
    c"3.0".as_ptr()
}

pub unsafe fn fmi3SetDebugLogging<M: Model>(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    unsafe {
        with_instance::<M>(c, Function3::SetDebugLogging, F, |inst| {
            let cats = tri!(slice(inst, categories, n, "categories", F));
            let names: Vec<String> = tri!(c_strs(inst, cats, "categories", F))
                .into_iter()
                .map(str::to_string)
                .collect();
            inst.set_debug_logging(loggingOn != 0, &names)
        })
    }
}

/// A logger for an instantiate call, and a way to refuse it with a logged reason.
fn refuse(logger: &Logger, function: &str, message: &str) -> fmi3Instance {
    logger.log(
        Status::Error,
        Category::Error,
        &format!("{function}: {message}"),
    );
    std::ptr::null_mut()
}

pub unsafe fn fmi3InstantiateCoSimulation<M: Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = M::info();
        // SAFETY: strings from the importer, NULL-checked.
        let name = unsafe { instance_name(instanceName) };
        let logger = Logger::new3(
            logMessage,
            instanceEnvironment,
            name.unwrap_or("?"),
            &info.all_log_categories(),
            loggingOn != 0,
        );
        let name = match name {
            Ok(name) => name,
            Err(why) => return refuse(&logger, F, why),
        };
        if eventModeUsed != 0 {
            return refuse(
                &logger,
                F,
                "eventModeUsed is true, but this FMU has no Event Mode (hasEventMode=\"false\")",
            );
        }
        if nRequiredIntermediateVariables > 0 {
            return refuse(
                &logger,
                F,
                &format!(
                    "{nRequiredIntermediateVariables} intermediate variables are required, but this \
                     FMU provides no intermediate update (providesIntermediateUpdate=\"false\")"
                ),
            );
        }
        // FMI 3.0 §2.3.1: resourcePath is a native path (not a URI) ending in a separator.
        // SAFETY: as above.
        let resources = unsafe { c_str(resourcePath) }
            .filter(|p| !p.is_empty())
            .map(PathBuf::from);
        // The start values the FMU ships in its resources are part of what the token identifies.
        let info = match crate::start_values::from_resources(info, resources.as_deref()) {
            Ok(info) => info,
            Err(e) => return refuse(&logger, F, &e),
        };
        let expected = guid(&info);
        // SAFETY: as above.
        match unsafe { c_str(instantiationToken) } {
            Some(t) if t == expected => {}
            Some(t) => {
                return refuse(
                    &logger,
                    F,
                    &format!(
                        "wrong instantiationToken {t}; this FMU's instantiationToken is {expected}"
                    ),
                );
            }
            None => return refuse(&logger, F, "instantiationToken is NULL"),
        }
        let inst: Instance<M> = Instance::new(info, expected, logger, resources);
        inst.trace(|| format!("{F}: instance {name} created"));
        Box::into_raw(Box::new(inst)).cast::<c_void>()
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: refused with a log.
fn refuse_interface<M: Model>(
    function: &str,
    instanceName: fmi3String,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a string from the importer, NULL-checked.
        let name = unsafe { c_str(instanceName) }.unwrap_or("?");
        let logger = Logger::new3(
            logMessage,
            instanceEnvironment,
            name,
            &M::info().all_log_categories(),
            loggingOn != 0,
        );
        refuse(
            &logger,
            function,
            "this FMU supports Co-Simulation only (use fmi3InstantiateCoSimulation)",
        )
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn fmi3InstantiateModelExchange<M: Model>(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    refuse_interface::<M>(
        "fmi3InstantiateModelExchange",
        instanceName,
        loggingOn,
        instanceEnvironment,
        logMessage,
    )
}

pub unsafe fn fmi3InstantiateScheduledExecution<M: Model>(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    refuse_interface::<M>(
        "fmi3InstantiateScheduledExecution",
        instanceName,
        loggingOn,
        instanceEnvironment,
        logMessage,
    )
}

pub unsafe fn fmi3FreeInstance<M: Model>(c: fmi3Instance) {
    unsafe { crate::export::entry::fmi2FreeInstance::<M>(c) }
}

pub unsafe fn fmi3EnterInitializationMode<M: Model>(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3EnterInitializationMode";
    unsafe {
        with_instance::<M>(c, Function3::EnterInitializationMode, F, |inst| {
            let status = inst.setup_experiment(
                (toleranceDefined != 0).then_some(tolerance),
                startTime,
                (stopTimeDefined != 0).then_some(stopTime),
            );
            if status != Status::Ok {
                return status;
            }
            inst.enter_initialization_mode()
        })
    }
}

pub unsafe fn fmi3ExitInitializationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3ExitInitializationMode";
    unsafe {
        with_instance::<M>(c, Function3::ExitInitializationMode, F, |i| {
            i.exit_initialization_mode()
        })
    }
}

pub unsafe fn fmi3EnterEventMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe { never::<M>(c, Function3::EventMode, "fmi3EnterEventMode") }
}

pub unsafe fn fmi3Terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe { with_instance::<M>(c, Function3::Terminate, "fmi3Terminate", |i| i.terminate()) }
}

pub unsafe fn fmi3Reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe { with_instance::<M>(c, Function3::Reset, "fmi3Reset", |i| i.reset()) }
}

const DEPENDENCIES: &str = "providesPerElementDependencies=\"false\"; the dependencies are the \
                            modelDescription's <ModelStructure>";

pub unsafe fn fmi3GetNumberOfVariableDependencies<M: Model>(
    c: fmi3Instance,
    _valueReference: fmi3ValueReference,
    _nDependencies: *mut usize,
) -> fmi3Status {
    let f = "fmi3GetNumberOfVariableDependencies";
    unsafe { unsupported::<M>(c, Function3::VariableDependencies, f, DEPENDENCIES) }
}

pub unsafe fn fmi3GetVariableDependencies<M: Model>(
    c: fmi3Instance,
    _dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    _nDependencies: usize,
) -> fmi3Status {
    let f = "fmi3GetVariableDependencies";
    unsafe { unsupported::<M>(c, Function3::VariableDependencies, f, DEPENDENCIES) }
}

fmu_state::fmu_state_entry_points! {
    fmi3Instance, fmi3FMUState, fmi3Byte, fmi3Status;
    fmi3GetFMUState: Function3::GetFMUState,
    fmi3SetFMUState: Function3::SetFMUState,
    fmi3FreeFMUState: Function3::FreeFMUState,
    fmi3SerializedFMUStateSize: Function3::SerializeFMUState,
    fmi3SerializeFMUState: Function3::SerializeFMUState,
    fmi3DeserializeFMUState: Function3::SerializeFMUState,
}

pub unsafe fn fmi3GetDirectionalDerivative<M: Model>(
    c: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    let (f, why) = (
        "fmi3GetDirectionalDerivative",
        "providesDirectionalDerivatives=\"false\"",
    );
    unsafe { unsupported::<M>(c, Function3::Derivatives, f, why) }
}

pub unsafe fn fmi3GetAdjointDerivative<M: Model>(
    c: fmi3Instance,
    _unknowns: *const fmi3ValueReference,
    _nUnknowns: usize,
    _knowns: *const fmi3ValueReference,
    _nKnowns: usize,
    _seed: *const fmi3Float64,
    _nSeed: usize,
    _sensitivity: *mut fmi3Float64,
    _nSensitivity: usize,
) -> fmi3Status {
    let (f, why) = (
        "fmi3GetAdjointDerivative",
        "providesAdjointDerivatives=\"false\"",
    );
    unsafe { unsupported::<M>(c, Function3::Derivatives, f, why) }
}

pub unsafe fn fmi3EnterConfigurationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    let (f, why) = (
        "fmi3EnterConfigurationMode",
        "this FMU has no structural parameters",
    );
    unsafe { unsupported::<M>(c, Function3::EnterConfigurationMode, f, why) }
}

pub unsafe fn fmi3ExitConfigurationMode<M: Model>(c: fmi3Instance) -> fmi3Status {
    unsafe {
        never::<M>(
            c,
            Function3::ExitConfigurationMode,
            "fmi3ExitConfigurationMode",
        )
    }
}

/// Functions legal in no state this FMU reaches, all refused by the state machine with its reason.
macro_rules! never_functions {
    ($group:ident: $($name:ident($($arg:ident: $t:ty),*);)*) => {$(
        pub unsafe fn $name<M: Model>(c: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            $(let _ = $arg;)*
            unsafe { never::<M>(c, Function3::$group, stringify!($name)) }
        }
    )*};
}

never_functions! { Clocks:
    fmi3GetClock(vr: *const fmi3ValueReference, n: usize, values: *mut fmi3Clock);
    fmi3SetClock(vr: *const fmi3ValueReference, n: usize, values: *const fmi3Clock);
    fmi3GetIntervalDecimal(
        vr: *const fmi3ValueReference,
        n: usize,
        intervals: *mut fmi3Float64,
        qualifiers: *mut fmi3IntervalQualifier
    );
    fmi3GetIntervalFraction(
        vr: *const fmi3ValueReference,
        n: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64,
        qualifiers: *mut fmi3IntervalQualifier
    );
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, n: usize, shifts: *mut fmi3Float64);
    fmi3GetShiftFraction(
        vr: *const fmi3ValueReference,
        n: usize,
        counters: *mut fmi3UInt64,
        resolutions: *mut fmi3UInt64
    );
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, intervals: *const fmi3Float64);
    fmi3SetIntervalFraction(
        vr: *const fmi3ValueReference,
        n: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64
    );
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, n: usize, shifts: *const fmi3Float64);
    fmi3SetShiftFraction(
        vr: *const fmi3ValueReference,
        n: usize,
        counters: *const fmi3UInt64,
        resolutions: *const fmi3UInt64
    );
}

never_functions! { EventMode:
    fmi3EvaluateDiscreteStates();
    fmi3UpdateDiscreteStates(
        discreteStatesNeedUpdate: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
        nextEventTimeDefined: *mut fmi3Boolean,
        nextEventTime: *mut fmi3Float64
    );
    fmi3EnterStepMode();
}

never_functions! { OtherInterface:
    fmi3EnterContinuousTimeMode();
    fmi3CompletedIntegratorStep(
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        enterEventMode: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean
    );
    fmi3SetTime(time: fmi3Float64);
    fmi3SetContinuousStates(continuousStates: *const fmi3Float64, nContinuousStates: usize);
    fmi3GetContinuousStateDerivatives(derivatives: *mut fmi3Float64, nContinuousStates: usize);
    fmi3GetEventIndicators(eventIndicators: *mut fmi3Float64, nEventIndicators: usize);
    fmi3GetContinuousStates(continuousStates: *mut fmi3Float64, nContinuousStates: usize);
    fmi3GetNominalsOfContinuousStates(nominals: *mut fmi3Float64, nContinuousStates: usize);
    fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize);
    fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize);
    fmi3ActivateModelPartition(clockReference: fmi3ValueReference, activationTime: fmi3Float64);
}

pub unsafe fn fmi3GetOutputDerivatives<M: Model>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    _n: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    let (f, why) = ("fmi3GetOutputDerivatives", "maxOutputDerivativeOrder=\"0\"");
    unsafe { unsupported::<M>(c, Function3::GetOutputDerivatives, f, why) }
}

/// `fmi3DoStep`: a step reaches `t + h` or the model diverged. The flags are answered as they are:
/// no event handling is ever needed (no Event Mode), no early return is ever made, and
/// `terminateSimulation` is true exactly when the step is discarded, with `lastSuccessfulTime` the
/// model's last good time (FMI 3.0 §4.2.1, fmi3DoStep).
pub unsafe fn fmi3DoStep<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    unsafe {
        with_instance::<M>(c, Function3::DoStep, F, |inst| {
            for (p, what) in [
                (eventHandlingNeeded, "eventHandlingNeeded"),
                (terminateSimulation, "terminateSimulation"),
                (earlyReturn, "earlyReturn"),
            ] {
                if p.is_null() {
                    return inst.error(&format!("{F}: {what} is NULL"));
                }
            }
            if lastSuccessfulTime.is_null() {
                return inst.error(&format!("{F}: lastSuccessfulTime is NULL"));
            }
            let status = inst.do_step(t, h);
            *eventHandlingNeeded = fmi3False;
            *earlyReturn = fmi3False;
            *terminateSimulation = fmi3Boolean::from(status == Status::Discard);
            *lastSuccessfulTime = inst.last_successful_time();
            status
        })
    }
}
