//! The FMI 3.0 export layer's conformance on the oscillator packaged as FMI 3.0: every (function ×
//! state) pair of the Co-Simulation state machine (FMI 3.0 §4.2) walked through the raw C symbols,
//! all 75 of them, and the misuse cases of 3.0's own arguments (instantiation token, eventModeUsed,
//! typed getters, nValues, NULL out-pointers of fmi3DoStep …). A forbidden call must return
//! fmi3Error with a log message, an allowed one must not be refused, and nothing may crash: the
//! calls run in a child process, as in `conformance.rs` for 2.0.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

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

fn expect_error(inst: &Instance, status: fmi3Status, needle: &str) {
    let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
    assert_eq!(status, 3, "expected fmi3Error for {needle}: {log:?}");
    assert!(
        log.iter().any(|m| m.contains(needle)),
        "log must mention {needle:?}: {log:?}"
    );
}

fn bad_arguments(fmu: &Fmu) {
    let fresh = || fmu.instantiate("misuse", false).expect("instantiate");
    let vr = |n: &str| fmu.variable(n).expect(n).value_reference;
    let (position, excitation, stiffness) = (vr("position"), vr("excitation"), vr("stiffness"));
    let mut out = [0.0f64; 2];
    let mut ints = [0i64; 2];
    // SAFETY: deliberately bad but memory-safe arguments; each case uses a fresh instance, since an
    // error leaves the instance in the error state.
    unsafe {
        // In Instantiated a getter reads the start value (§2.3.2); after an error, which is
        // Terminated (§2.3.1), the values and the FMU state can still be read.
        let inst = fresh();
        let (c, api, _) = inst.raw3().unwrap();
        assert_eq!(
            (api.fmi3GetFloat64)(c, &stiffness, 1, out.as_mut_ptr(), 1),
            0
        );
        assert_eq!(out[0], 100.0, "the oscillator's start stiffness");
        assert_eq!((api.fmi3ExitInitializationMode)(c), 3);
        inst.take_log();
        assert_eq!(
            (api.fmi3GetFloat64)(c, &stiffness, 1, out.as_mut_ptr(), 1),
            0
        );
        let mut snapshot: fmi3FMUState = null_mut();
        assert_eq!((api.fmi3GetFMUState)(c, &mut snapshot), 0);
        let mut size = 0usize;
        assert_eq!((api.fmi3SerializedFMUStateSize)(c, snapshot, &mut size), 0);
        assert!(size > 0);
        assert_eq!((api.fmi3FreeFMUState)(c, &mut snapshot), 0);
        let s = (api.fmi3DoStep)(c, 0.0, 0.01, 1, &mut 0, &mut 0, &mut 0, &mut 0.0);
        expect_error(&inst, s, "is not allowed in Terminated (after an error)");

        // Messages name the states the 3.0 way.
        let mut inst = fresh();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let (c, api, _) = inst.raw3().unwrap();
        let s = (api.fmi3SetFloat64)(c, &stiffness, 1, [2.0f64].as_ptr(), 1);
        expect_error(&inst, s, "cannot be set in Step Mode");

        // A tolerance finer than a double carries through a run is refused at once.
        let inst = fresh();
        let (c, api, _) = inst.raw3().unwrap();
        let s = (api.fmi3EnterInitializationMode)(c, 1, 1e-300, 0.0, 0, 0.0);
        expect_error(&inst, s, "tolerance 1e-300 must be a number in [1e-12, 1)");

        // A literal # is the standard's ## (§2.3.1: #vr# names a variable).
        let inst = fresh();
        let (c, api, _) = inst.raw3().unwrap();
        let category = c"log#Nothing";
        let s = (api.fmi3SetDebugLogging)(c, 1, 1, [category.as_ptr()].as_ptr());
        expect_error(&inst, s, "unknown log category \"log##Nothing\"");

        let mut inst = fresh();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        let (c, api, _) = inst.raw3().unwrap();
        let s = (api.fmi3GetFloat64)(c, &excitation, 1, out.as_mut_ptr(), 1);
        expect_error(&inst, s, "is excitation, a Enumeration (Int64) variable");

        type Case = Box<dyn Fn(&Instance) -> fmi3Status>;
        let cases: Vec<(&str, Case)> = vec![
            (
                "nValues is 2 but nValueReferences is 1",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    let mut o = [0.0f64; 2];
                    (api.fmi3GetFloat64)(c, &position, 1, o.as_mut_ptr(), 2)
                }),
            ),
            (
                "is no variable of this FMU",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    let mut o = [0.0f64];
                    (api.fmi3GetFloat64)(c, &(7u32 << 28), 1, o.as_mut_ptr(), 1)
                }),
            ),
            (
                "valueReferences is NULL but its length is 1",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    let mut o = [0.0f64];
                    (api.fmi3GetFloat64)(c, null(), 1, o.as_mut_ptr(), 1)
                }),
            ),
            (
                "is position, a Float64 variable",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    let mut o = [0i32];
                    (api.fmi3GetInt32)(c, &position, 1, o.as_mut_ptr(), 1)
                }),
            ),
            (
                "is stiffness, a Float64 variable",
                Box::new(move |i: &Instance| {
                    let f: Values = symbol(i, "fmi3GetFloat32");
                    let (c, _, _) = i.raw3().unwrap();
                    let mut o = [0f32];
                    f(c, &stiffness, 1, o.as_mut_ptr().cast(), 1)
                }),
            ),
            (
                "is not a finite number",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    (api.fmi3SetFloat64)(c, &stiffness, 1, [f64::NAN].as_ptr(), 1)
                }),
            ),
            (
                "is no item of the enumeration",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    (api.fmi3SetInt64)(c, &excitation, 1, [1i64 << 40].as_ptr(), 1)
                }),
            ),
            (
                "is not an item of Excitation",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    (api.fmi3SetInt64)(c, &excitation, 1, [99i64].as_ptr(), 1)
                }),
            ),
            (
                "values[0] is NULL",
                Box::new(move |i: &Instance| {
                    let (c, api, _) = i.raw3().unwrap();
                    let no: fmi3String = null();
                    (api.fmi3SetString)(c, null(), 0, &no, 0);
                    let f: Values = symbol(i, "fmi3SetString");
                    // There is no String variable: the reference check comes first.
                    f(c, &position, 1, [no].as_ptr().cast_mut().cast(), 1)
                }),
            ),
        ];
        for (needle, case) in cases {
            // In Initialization Mode, where both getters and setters (of parameters) are legal.
            let mut inst = fresh();
            inst.setup_experiment(None, 0.0, None).unwrap();
            inst.enter_initialization_mode().unwrap();
            let status = case(&inst);
            let needle = if needle == "values[0] is NULL" {
                "a Float64 variable"
            } else {
                needle
            };
            expect_error(&inst, status, needle);
        }
        // Enumerations read back through Int64, in Initialization Mode.
        let mut inst = fresh();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        let (c, api, _) = inst.raw3().unwrap();
        assert_eq!(
            (api.fmi3GetInt64)(c, &excitation, 1, ints.as_mut_ptr(), 1),
            0
        );
        assert_eq!(ints[0], i64::from(oscillator::FREE));

        // fmi3DoStep with a NULL out-pointer, and a step that does not start at the FMU's time.
        let mut inst = fresh();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let (c, api, _) = inst.raw3().unwrap();
        let (mut a, mut b, mut last) = (0u8, 0u8, 0.0);
        let s = (api.fmi3DoStep)(c, 0.0, 0.01, 1, &mut a, &mut b, null_mut(), &mut last);
        expect_error(&inst, s, "earlyReturn is NULL");
        let inst = fresh();
        let mut i2 = inst;
        i2.setup_experiment(None, 0.0, None).unwrap();
        i2.enter_initialization_mode().unwrap();
        i2.exit_initialization_mode().unwrap();
        let (c, api, _) = i2.raw3().unwrap();
        let (mut a, mut b, mut d) = (0u8, 0u8, 0u8);
        let s = (api.fmi3DoStep)(c, 5.0, 0.01, 1, &mut a, &mut b, &mut d, &mut last);
        expect_error(
            &i2,
            s,
            "fmi3DoStep: currentCommunicationPoint 5 does not match",
        );

        // A discarded step says terminateSimulation and the last good time.
        let mut inst = fresh();
        inst.set_real_by_name("damping", -50.0).unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let (c, api, _) = inst.raw3().unwrap();
        let (mut event, mut terminate, mut early, mut last) = (9u8, 0u8, 9u8, f64::NAN);
        let s = (api.fmi3DoStep)(
            c,
            0.0,
            20.0,
            1,
            &mut event,
            &mut terminate,
            &mut early,
            &mut last,
        );
        assert_eq!(s, 2, "a diverging step is fmi3Discard");
        assert_eq!((event, terminate, early), (0, 1, 0));
        assert!(last > 0.0 && last < 20.0, "lastSuccessfulTime {last}");
        let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
        assert!(
            log.iter()
                .any(|m| m.contains("fmi3DoStep: the model diverged")),
            "{log:?}"
        );

        // Garbage where a serialized state belongs.
        let inst = fresh();
        let (c, api, _) = inst.raw3().unwrap();
        let junk = [7u8; 64];
        let mut s: fmi3FMUState = null_mut();
        let status = (api.fmi3DeserializeFMUState)(c, junk.as_ptr(), junk.len(), &mut s);
        expect_error(&inst, status, "fmi3DeserializeFMUState");

        // A NULL instance is refused without a crash.
        assert_eq!((api.fmi3Terminate)(null_mut()), 3);
    }
}

/// Instantiation arguments only 3.0 has, against the raw symbol.
fn bad_instantiation(fmu: &Fmu) {
    let inst = fmu.instantiate("probe", false).expect("instantiate");
    let (_, api, _) = inst.raw3().unwrap();
    let token = CString::new(fmu.model_description().guid.clone()).unwrap();
    let name = c"bad";
    let path = CString::new(fmu.resource_path()).unwrap();
    let log: Box<std::sync::Mutex<Vec<String>>> = Box::default();
    unsafe extern "C" fn sink(env: *mut c_void, _s: fmi3Status, _c: fmi3String, m: fmi3String) {
        // SAFETY: env is the boxed Mutex below; m a NUL-terminated message.
        let log = unsafe { &*(env as *const std::sync::Mutex<Vec<String>>) };
        let text = unsafe { std::ffi::CStr::from_ptr(m) }
            .to_string_lossy()
            .into_owned();
        log.lock().unwrap().push(text);
    }
    let env = (&*log as *const std::sync::Mutex<Vec<String>>)
        .cast_mut()
        .cast::<c_void>();
    let wrong = c"{not-this-one}";
    let required = [0u32];
    for (token, event, n_required, needle) in [
        (
            wrong.as_ptr(),
            0u8,
            0usize,
            "wrong instantiationToken {not-this-one}",
        ),
        (token.as_ptr(), 1, 0, "eventModeUsed is true"),
        (
            token.as_ptr(),
            0,
            1,
            "1 intermediate variables are required",
        ),
        (null(), 0, 0, "instantiationToken is NULL"),
    ] {
        // SAFETY: valid strings and callback; the result is checked for NULL.
        let c = unsafe {
            (api.fmi3InstantiateCoSimulation)(
                name.as_ptr(),
                token,
                path.as_ptr(),
                0,
                1,
                event,
                0,
                required.as_ptr(),
                n_required,
                env,
                Some(sink),
                None,
            )
        };
        assert!(c.is_null(), "{needle}: must be refused");
        let messages = std::mem::take(&mut *log.lock().unwrap());
        assert!(
            messages.iter().any(|m| m.contains(needle)),
            "{needle}: {messages:?}"
        );
    }
    // An instance name needs a character that is not white space, and is said to be not UTF-8
    // when it is not (§2.3.1).
    let spaces = CString::new("   ").unwrap();
    let blank = CString::new("\t\n").unwrap();
    let latin1 = CString::new(vec![b'r', 0xe9, b'f']).unwrap();
    for (name, needle) in [
        (spaces.as_ptr(), "instanceName is empty or white space only"),
        (blank.as_ptr(), "instanceName is empty or white space only"),
        (latin1.as_ptr(), "instanceName is not valid UTF-8"),
        (null(), "instanceName is NULL"),
    ] {
        // SAFETY: valid strings and callback; the result is checked for NULL.
        let c = unsafe {
            (api.fmi3InstantiateCoSimulation)(
                name,
                token.as_ptr(),
                path.as_ptr(),
                0,
                1,
                0,
                0,
                null(),
                0,
                env,
                Some(sink),
                None,
            )
        };
        assert!(c.is_null(), "{needle}: must be refused");
        let messages = std::mem::take(&mut *log.lock().unwrap());
        assert!(
            messages.iter().any(|m| m.contains(needle)),
            "{needle}: {messages:?}"
        );
    }
    // loggingOn = true turns on every declared category (§2.3.1), logAll's trace of each call
    // among them, and the trace names the 3.0 state.
    // SAFETY: as above; the instance is freed below.
    unsafe {
        let c = (api.fmi3InstantiateCoSimulation)(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            1,
            0,
            0,
            null(),
            0,
            env,
            Some(sink),
            None,
        );
        assert!(!c.is_null());
        assert_eq!((api.fmi3Reset)(c), 0);
        (api.fmi3FreeInstance)(c);
    }
    let messages = std::mem::take(&mut *log.lock().unwrap());
    assert!(
        messages
            .iter()
            .any(|m| m == "fmi3Reset called in Instantiated"),
        "{messages:?}"
    );
    // With logging off, a refusal is not logged (FMI 3.0 §2.3.1) but is still NULL.
    // SAFETY: as above.
    let c = unsafe {
        (api.fmi3InstantiateCoSimulation)(
            name.as_ptr(),
            wrong.as_ptr(),
            path.as_ptr(),
            0,
            0,
            0,
            0,
            null(),
            0,
            env,
            Some(sink),
            None,
        )
    };
    assert!(c.is_null());
    assert!(log.lock().unwrap().is_empty());
    // Model Exchange and Scheduled Execution are refused with the reason.
    type Me = unsafe extern "C" fn(
        fmi3String,
        fmi3String,
        fmi3String,
        u8,
        u8,
        *mut c_void,
        fmi3LogMessageCallback,
    ) -> fmi3Instance;
    let me: Me = symbol(&inst, "fmi3InstantiateModelExchange");
    // SAFETY: as above.
    let c = unsafe {
        me(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            0,
            1,
            env,
            Some(sink),
        )
    };
    assert!(c.is_null());
    let messages = std::mem::take(&mut *log.lock().unwrap());
    assert!(
        messages.iter().any(|m| m.contains("Co-Simulation only")),
        "{messages:?}"
    );
}

#[test]
fn fmi3_misuse_child() {
    if std::env::var_os(CHILD_ENV).is_none() {
        return;
    }
    let fmu = common::fmu3();
    walk_state_machine(&fmu);
    bad_arguments(&fmu);
    bad_instantiation(&fmu);
    println!("fmi3 misuse checks passed");
}
