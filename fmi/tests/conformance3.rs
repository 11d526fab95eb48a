//! The FMI 3.0 export layer's conformance on the oscillator packaged as FMI 3.0: every (function ×
//! state) pair of the Co-Simulation state machine (FMI 3.0 §4.2) walked through the raw C symbols,
//! all 75 of them, and the misuse cases of 3.0's own arguments (instantiation token, eventModeUsed,
//! typed getters, nValues, NULL out-pointers of fmi3DoStep …). A forbidden call must return
//! fmi3Error with a log message, an allowed one must not be refused, and nothing may crash: the
//! calls run in a child process, as in `conformance.rs` for 2.0.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "conformance3/arguments.rs"]
mod arguments;
mod common;

use std::ffi::{CString, c_void};
use std::ptr::{null, null_mut};

use fmi::import::{Fmu, Instance, StepOutcome};
use fmi::types3::*;

const CHILD_ENV: &str = "FMI3_MISUSE_CHILD";

#[test]
fn fmi3_misuse_suite_runs_without_crashing_in_a_child_process() {
    let text = common::run_in_child("fmi3_misuse_child", CHILD_ENV);
    assert!(text.contains("fmi3 misuse checks passed"), "{text}");
}

/// The states a Co-Simulation instance without event mode can reach.
#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Init,
    Step,
    /// Step Mode after fmi3DoStep returned fmi3Discard (terminateSimulation = true).
    Discarded,
    Terminated,
    Error,
}

const STATES: [S; 6] = [
    S::Instantiated,
    S::Init,
    S::Step,
    S::Discarded,
    S::Terminated,
    S::Error,
];

/// How a function is called: its C signature, by shape.
#[derive(Clone, Copy, PartialEq)]
enum Shape {
    /// `(instance)`
    Plain,
    /// `(instance, vrs, n, values, nValues)`: typed getters and setters, called with n = 0 except
    /// Float64 (`position`, n = 1).
    Values,
    /// `(instance, vrs, n, sizes, values, nValues)`: Binary.
    Binary,
    /// `(instance, vrs, n, a)`: clocks, shift/interval decimal setters, GetShiftDecimal.
    Three,
    /// `(instance, vrs, n, a, b)`.
    Four,
    /// `(instance, vrs, n, a, b, c)`.
    Five,
    /// Every other signature, each called with valid pointers.
    Own,
}

use S::*;
use Shape::*;

const ALL: &[S] = &[Instantiated, Init, Step, Discarded, Terminated, Error];
/// The getters: also in Instantiated, for the start values (§2.3.2), and after an error, which is
/// Terminated (§2.3.1).
const GET: &[S] = ALL;
const DERIVATIVES: &[S] = &[Init, Step, Discarded, Terminated, Error];
const SET: &[S] = &[Instantiated, Init, Step];
const NONE: &[S] = &[];

/// Every `fmi3*` function that takes an instance, its shape and the states in which the standard
/// allows it (FMI 3.0 §4.2 and §2.3, for an FMU with hasEventMode="false", no clocks and no
/// structural parameters; a call that returned fmi3Error leaves the FMU in Terminated, §2.3.1),
/// transcribed independently of `fmi/src/export/state_machine3.rs`.
const TABLE: &[(&str, Shape, &[S])] = &[
    ("fmi3SetDebugLogging", Own, ALL),
    ("fmi3EnterInitializationMode", Own, &[Instantiated]),
    ("fmi3ExitInitializationMode", Plain, &[Init]),
    ("fmi3EnterEventMode", Plain, NONE),
    ("fmi3Terminate", Plain, &[Step, Discarded]),
    ("fmi3Reset", Plain, ALL),
    ("fmi3GetFloat32", Values, GET),
    ("fmi3GetFloat64", Values, GET),
    ("fmi3GetInt8", Values, GET),
    ("fmi3GetUInt8", Values, GET),
    ("fmi3GetInt16", Values, GET),
    ("fmi3GetUInt16", Values, GET),
    ("fmi3GetInt32", Values, GET),
    ("fmi3GetUInt32", Values, GET),
    ("fmi3GetInt64", Values, GET),
    ("fmi3GetUInt64", Values, GET),
    ("fmi3GetBoolean", Values, GET),
    ("fmi3GetString", Values, GET),
    ("fmi3GetBinary", Binary, GET),
    ("fmi3GetClock", Three, NONE),
    ("fmi3SetFloat32", Values, SET),
    ("fmi3SetFloat64", Values, SET),
    ("fmi3SetInt8", Values, SET),
    ("fmi3SetUInt8", Values, SET),
    ("fmi3SetInt16", Values, SET),
    ("fmi3SetUInt16", Values, SET),
    ("fmi3SetInt32", Values, SET),
    ("fmi3SetUInt32", Values, SET),
    ("fmi3SetInt64", Values, SET),
    ("fmi3SetUInt64", Values, SET),
    ("fmi3SetBoolean", Values, SET),
    ("fmi3SetString", Values, SET),
    ("fmi3SetBinary", Binary, SET),
    ("fmi3SetClock", Three, NONE),
    ("fmi3GetNumberOfVariableDependencies", Own, ALL),
    ("fmi3GetVariableDependencies", Own, ALL),
    ("fmi3GetFMUState", Own, ALL),
    ("fmi3SetFMUState", Own, ALL),
    ("fmi3FreeFMUState", Own, ALL),
    ("fmi3SerializedFMUStateSize", Own, ALL),
    ("fmi3SerializeFMUState", Own, ALL),
    ("fmi3DeserializeFMUState", Own, ALL),
    ("fmi3GetDirectionalDerivative", Own, DERIVATIVES),
    ("fmi3GetAdjointDerivative", Own, DERIVATIVES),
    ("fmi3EnterConfigurationMode", Plain, &[Instantiated, Step]),
    ("fmi3ExitConfigurationMode", Plain, NONE),
    ("fmi3GetIntervalDecimal", Four, NONE),
    ("fmi3GetIntervalFraction", Five, NONE),
    ("fmi3GetShiftDecimal", Three, NONE),
    ("fmi3GetShiftFraction", Four, NONE),
    ("fmi3SetIntervalDecimal", Three, NONE),
    ("fmi3SetIntervalFraction", Four, NONE),
    ("fmi3SetShiftDecimal", Three, NONE),
    ("fmi3SetShiftFraction", Four, NONE),
    ("fmi3EvaluateDiscreteStates", Plain, NONE),
    ("fmi3UpdateDiscreteStates", Own, NONE),
    ("fmi3EnterContinuousTimeMode", Plain, NONE),
    ("fmi3CompletedIntegratorStep", Own, NONE),
    ("fmi3SetTime", Own, NONE),
    ("fmi3SetContinuousStates", Own, NONE),
    ("fmi3GetContinuousStateDerivatives", Own, NONE),
    ("fmi3GetEventIndicators", Own, NONE),
    ("fmi3GetContinuousStates", Own, NONE),
    ("fmi3GetNominalsOfContinuousStates", Own, NONE),
    ("fmi3GetNumberOfEventIndicators", Own, NONE),
    ("fmi3GetNumberOfContinuousStates", Own, NONE),
    ("fmi3EnterStepMode", Plain, NONE),
    (
        "fmi3GetOutputDerivatives",
        Own,
        &[Step, Discarded, Terminated, Error],
    ),
    ("fmi3DoStep", Own, &[Step]),
    ("fmi3ActivateModelPartition", Own, NONE),
];

/// Allowed by the table but not provided by this FMU (its capability flags say so).
const UNSUPPORTED: [&str; 6] = [
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3GetOutputDerivatives",
];

/// The symbol `name` of the instance's library as a function of type `F`.
fn symbol<F: Copy>(inst: &Instance, name: &str) -> F {
    let (_, _, library) = inst.raw3().expect("an FMI 3.0 instance");
    let ptr = library
        .symbol(name)
        .unwrap_or_else(|| panic!("{name} is not exported"));
    assert_eq!(std::mem::size_of::<F>(), std::mem::size_of::<*mut c_void>());
    // SAFETY: F is the C signature the standard gives `name` (each call site names it).
    unsafe { std::mem::transmute_copy::<*mut c_void, F>(&ptr) }
}

type Plain = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
type Values =
    unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut c_void, usize) -> fmi3Status;
type BinaryFn = unsafe extern "C" fn(
    fmi3Instance,
    *const u32,
    usize,
    *mut usize,
    *mut c_void,
    usize,
) -> fmi3Status;
type ThreeFn = unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut c_void) -> fmi3Status;
type FourFn =
    unsafe extern "C" fn(fmi3Instance, *const u32, usize, *mut c_void, *mut c_void) -> fmi3Status;
type FiveFn = unsafe extern "C" fn(
    fmi3Instance,
    *const u32,
    usize,
    *mut c_void,
    *mut c_void,
    *mut c_void,
) -> fmi3Status;

/// Negative damping: the oscillation grows until the FMU reports a divergence.
fn drive_to(fmu: &Fmu, s: S) -> (Instance, fmi3FMUState) {
    let mut inst = fmu.instantiate("walk", false).expect("instantiate");
    inst.set_real_by_name("damping", -50.0)
        .expect("unstable damping");
    let (c, api, _) = inst.raw3().expect("an FMI 3.0 instance");
    let mut state: fmi3FMUState = null_mut();
    // SAFETY: live instance.
    assert_eq!(unsafe { (api.fmi3GetFMUState)(c, &mut state) }, 0);
    if s == Instantiated {
        return (inst, state);
    }
    if s == Error {
        // SAFETY: live instance; an illegal call puts it in the error state.
        assert_eq!(unsafe { (api.fmi3ExitInitializationMode)(c) }, 3);
        inst.take_log();
        return (inst, state);
    }
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter");
    if s == Init {
        return (inst, state);
    }
    inst.exit_initialization_mode().expect("exit");
    match s {
        Step => {}
        Discarded => {
            let out = inst.do_step(0.0, 20.0).expect("step");
            assert!(
                matches!(out, StepOutcome::Discarded { .. }),
                "negative damping must diverge: {out:?}"
            );
        }
        Terminated => inst.terminate().expect("terminate"),
        _ => unreachable!(),
    }
    inst.take_log();
    (inst, state)
}

/// Call `name` (of `shape`) with valid arguments; returns its status.
fn call(inst: &Instance, name: &str, shape: Shape, saved: fmi3FMUState) -> fmi3Status {
    let (c, api, _) = inst.raw3().expect("an FMI 3.0 instance");
    let position = common::vr_of(inst, "position");
    let mut buf = [0u64; 4];
    let out = buf.as_mut_ptr().cast::<c_void>();
    // SAFETY: every pointer is valid for what the signature writes (n ≤ 1, a 32-byte buffer).
    unsafe {
        match shape {
            Plain => symbol::<Plain>(inst, name)(c),
            Values if name.ends_with("Float64") => {
                if name.starts_with("fmi3Get") {
                    symbol::<Values>(inst, name)(c, &position, 1, out, 1)
                } else {
                    // An input, settable in every state the table allows a setter in.
                    let force = common::vr_of(inst, "force");
                    let x = [0.5f64];
                    symbol::<Values>(inst, name)(c, &force, 1, x.as_ptr().cast_mut().cast(), 1)
                }
            }
            Values => symbol::<Values>(inst, name)(c, null(), 0, out, 0),
            Binary => symbol::<BinaryFn>(inst, name)(c, null(), 0, out.cast(), out, 0),
            Three => symbol::<ThreeFn>(inst, name)(c, null(), 0, out),
            Four => symbol::<FourFn>(inst, name)(c, null(), 0, out, out),
            Five => symbol::<FiveFn>(inst, name)(c, null(), 0, out, out, out),
            Own => match name {
                "fmi3SetDebugLogging" => (api.fmi3SetDebugLogging)(c, fmi3True, 0, null()),
                "fmi3EnterInitializationMode" => {
                    (api.fmi3EnterInitializationMode)(c, 0, 0.0, 0.0, 0, 0.0)
                }
                "fmi3GetNumberOfVariableDependencies" => {
                    let f: unsafe extern "C" fn(fmi3Instance, u32, *mut usize) -> fmi3Status =
                        symbol(inst, name);
                    f(c, position, out.cast())
                }
                "fmi3GetVariableDependencies" => {
                    type F = unsafe extern "C" fn(
                        fmi3Instance,
                        u32,
                        *mut usize,
                        *mut u32,
                        *mut usize,
                        *mut fmi3DependencyKind,
                        usize,
                    ) -> fmi3Status;
                    symbol::<F>(inst, name)(
                        c,
                        position,
                        null_mut(),
                        null_mut(),
                        null_mut(),
                        null_mut(),
                        0,
                    )
                }
                "fmi3GetFMUState" => {
                    let mut s: fmi3FMUState = null_mut();
                    (api.fmi3GetFMUState)(c, &mut s)
                }
                "fmi3SetFMUState" => (api.fmi3SetFMUState)(c, saved),
                "fmi3FreeFMUState" => {
                    let mut s = saved;
                    (api.fmi3FreeFMUState)(c, &mut s)
                }
                "fmi3SerializedFMUStateSize" => {
                    let mut size = 0usize;
                    (api.fmi3SerializedFMUStateSize)(c, saved, &mut size)
                }
                "fmi3SerializeFMUState" => {
                    let mut size = 0usize;
                    if (api.fmi3SerializedFMUStateSize)(c, saved, &mut size) != 0 {
                        return (api.fmi3SerializeFMUState)(c, saved, out.cast(), 0);
                    }
                    let mut bytes = vec![0u8; size];
                    (api.fmi3SerializeFMUState)(c, saved, bytes.as_mut_ptr(), size)
                }
                "fmi3DeserializeFMUState" => {
                    // The bytes of a state serialized by a fresh instance of the same FMU.
                    let mut other = common::fmu3()
                        .instantiate("other", false)
                        .expect("instantiate");
                    let bytes = other
                        .get_state()
                        .and_then(|s| other.serialize_state(&s))
                        .expect("serialize");
                    let mut s: fmi3FMUState = null_mut();
                    (api.fmi3DeserializeFMUState)(c, bytes.as_ptr(), bytes.len(), &mut s)
                }
                "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                    type F = unsafe extern "C" fn(
                        fmi3Instance,
                        *const u32,
                        usize,
                        *const u32,
                        usize,
                        *const f64,
                        usize,
                        *mut f64,
                        usize,
                    ) -> fmi3Status;
                    let (seed, mut out) = ([1.0f64], [0.0f64]);
                    let force = common::vr_of(inst, "force");
                    symbol::<F>(inst, name)(
                        c,
                        &position,
                        1,
                        &force,
                        1,
                        seed.as_ptr(),
                        1,
                        out.as_mut_ptr(),
                        1,
                    )
                }
                "fmi3UpdateDiscreteStates" => {
                    type F = unsafe extern "C" fn(
                        fmi3Instance,
                        *mut u8,
                        *mut u8,
                        *mut u8,
                        *mut u8,
                        *mut u8,
                        *mut f64,
                    ) -> fmi3Status;
                    let b = out.cast::<u8>();
                    symbol::<F>(inst, name)(c, b, b, b, b, b, out.cast())
                }
                "fmi3CompletedIntegratorStep" => {
                    type F = unsafe extern "C" fn(fmi3Instance, u8, *mut u8, *mut u8) -> fmi3Status;
                    symbol::<F>(inst, name)(c, 1, out.cast(), out.cast())
                }
                "fmi3SetTime" => symbol::<unsafe extern "C" fn(fmi3Instance, f64) -> fmi3Status>(
                    inst, name,
                )(c, 0.0),
                "fmi3SetContinuousStates"
                | "fmi3GetContinuousStateDerivatives"
                | "fmi3GetEventIndicators"
                | "fmi3GetContinuousStates"
                | "fmi3GetNominalsOfContinuousStates" => {
                    type F = unsafe extern "C" fn(fmi3Instance, *mut f64, usize) -> fmi3Status;
                    symbol::<F>(inst, name)(c, out.cast(), 0)
                }
                "fmi3GetNumberOfEventIndicators" | "fmi3GetNumberOfContinuousStates" => {
                    symbol::<unsafe extern "C" fn(fmi3Instance, *mut usize) -> fmi3Status>(
                        inst, name,
                    )(c, out.cast())
                }
                "fmi3GetOutputDerivatives" => {
                    type F = unsafe extern "C" fn(
                        fmi3Instance,
                        *const u32,
                        usize,
                        *const i32,
                        *mut f64,
                        usize,
                    ) -> fmi3Status;
                    let order = [1i32];
                    symbol::<F>(inst, name)(c, &position, 1, order.as_ptr(), out.cast(), 1)
                }
                "fmi3DoStep" => {
                    let (mut a, mut b, mut d, mut last) = (0u8, 0u8, 0u8, 0.0);
                    (api.fmi3DoStep)(c, 0.0, 0.01, 1, &mut a, &mut b, &mut d, &mut last)
                }
                "fmi3ActivateModelPartition" => symbol::<
                    unsafe extern "C" fn(fmi3Instance, u32, f64) -> fmi3Status,
                >(inst, name)(c, 0, 0.0),
                other => panic!("no call for {other}"),
            },
        }
    }
}

fn walk_state_machine(fmu: &Fmu) {
    let mut checked = 0;
    for s in STATES {
        for &(f, shape, allowed) in TABLE {
            let (inst, saved) = drive_to(fmu, s);
            let status = call(&inst, f, shape, saved);
            let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
            let illegal = log
                .iter()
                .any(|m| m.contains("illegal call sequence") && m.contains(f));
            if !allowed.contains(&s) {
                assert_eq!(status, 3, "{f} in {s:?} must be refused: {log:?}");
                assert!(
                    illegal,
                    "{f} in {s:?}: log must say illegal call sequence, got {log:?}"
                );
            } else if UNSUPPORTED.contains(&f) {
                assert_eq!(status, 3, "{f} in {s:?} is unsupported");
                assert!(
                    log.iter().any(|m| m.contains("not supported")),
                    "{f}: {log:?}"
                );
            } else {
                assert_eq!(
                    status, 0,
                    "{f} in {s:?} is allowed but returned {status}: {log:?}"
                );
                assert!(!illegal);
            }
            checked += 1;
        }
    }
    // The 75 functions less the five that take no instance (GetVersion, the three Instantiate*, FreeInstance).
    assert_eq!(checked, 6 * 70);
}

#[test]
fn fmi3_misuse_child() {
    if std::env::var_os(CHILD_ENV).is_none() {
        return;
    }
    let fmu = common::fmu3();
    walk_state_machine(&fmu);
    arguments::bad_arguments(&fmu);
    arguments::bad_messages(&fmu);
    arguments::bad_steps(&fmu);
    arguments::bad_instantiation(&fmu);
    println!("fmi3 misuse checks passed");
}
