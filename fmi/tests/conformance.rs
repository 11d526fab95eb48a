//! The export layer's conformance on the crate's own tiny model (the oscillator): FMI 2.0 §4.2.4
//! walked call by call, and every kind of misuse — each forbidden call must return fmi2Error with a
//! log message, each allowed one must not be refused, and nothing may crash. The calls run in a child
//! process, so a crash fails the test instead of killing the runner.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi::import::{Fmu, Instance};
use fmi::types::*;

const CHILD_ENV: &str = "FMI_MISUSE_CHILD";

#[test]
fn misuse_suite_runs_without_crashing_in_a_child_process() {
    let text = common::run_in_child("misuse_child", CHILD_ENV);
    assert!(text.contains("misuse checks passed"), "{text}");
}

/// The states reachable with a synchronous DoStep (stepInProgress/stepCanceled are never entered).
#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

const STATES: [S; 6] = [
    S::Instantiated,
    S::Init,
    S::StepComplete,
    S::StepFailed,
    S::Terminated,
    S::Error,
];

/// The §4.2.4 table (FMI 2.0.4, Table in §4.2.4), transcribed from the standard independently of the
/// export layer's own (`fmi/src/export/state_machine.rs`).
fn allowed(function: &str, s: S) -> bool {
    use S::*;
    let states: &[S] = match function {
        "fmi2SetDebugLogging" | "fmi2Reset" | "fmi2SetFMUstate" | "fmi2SerializedFMUstateSize" => {
            &[
                Instantiated,
                Init,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
            ]
        }
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => &[Instantiated],
        "fmi2ExitInitializationMode" => &[Init],
        "fmi2Terminate" => &[StepComplete, StepFailed],
        "fmi2GetReal" | "fmi2GetDirectionalDerivative" => {
            &[Init, StepComplete, StepFailed, Terminated, Error]
        }
        "fmi2GetFMUstate" => &[
            Instantiated,
            Init,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
        ],
        "fmi2SetReal" | "fmi2SetRealInputDerivatives" => &[Instantiated, Init, StepComplete],
        "fmi2GetRealOutputDerivatives" => &[StepComplete, StepFailed, Terminated, Error],
        "fmi2DoStep" => &[StepComplete],
        "fmi2CancelStep" => &[],
        "fmi2GetRealStatus" => &[StepComplete, StepFailed, Terminated],
        other => panic!("no table row for {other}"),
    };
    states.contains(&s)
}

/// Functions that are allowed by the table but unsupported by this FMU (capability flags false).
const UNSUPPORTED: [&str; 3] = [
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
];

/// Negative damping: the oscillation grows until the FMU reports a divergence.
const UNSTABLE: [(&str, f64); 1] = [("damping", -50.0)];

fn drive_to(fmu: &Fmu, s: S) -> (Instance, fmi2FMUstate) {
    let mut inst = fmu.instantiate("walk", false).expect("instantiate");
    for (n, v) in UNSTABLE {
        inst.set_real_by_name(n, v).expect("unstable parameters");
    }
    let (c, api) = inst.raw().expect("an FMI 2.0 instance");
    let mut state: fmi2FMUstate = null_mut();
    // SAFETY: live instance.
    assert_eq!(unsafe { (api.fmi2GetFMUstate)(c, &mut state) }, 0);
    if s == S::Instantiated {
        return (inst, state);
    }
    if s == S::Error {
        // SAFETY: live instance; an illegal call puts it in the error state.
        assert_eq!(unsafe { (api.fmi2DoStep)(c, 0.0, 0.1, 1) }, 3);
        inst.take_log();
        return (inst, state);
    }
    inst.setup_experiment(None, 0.0, None).expect("setup");
    inst.enter_initialization_mode().expect("enter");
    if s == S::Init {
        return (inst, state);
    }
    inst.exit_initialization_mode().expect("exit");
    match s {
        S::StepComplete => {}
        S::StepFailed => {
            let out = inst.do_step(0.0, 20.0).expect("step");
            assert!(
                matches!(out, fmi::import::StepOutcome::Discarded { .. }),
                "negative damping must diverge: {out:?}"
            );
        }
        S::Terminated => inst.terminate().expect("terminate"),
        _ => unreachable!(),
    }
    inst.take_log();
    (inst, state)
}

/// Call `function` with valid arguments on the raw API; returns the status.
fn call(inst: &Instance, function: &str, s: S, saved: fmi2FMUstate) -> fmi2Status {
    let (c, api) = inst.raw().expect("an FMI 2.0 instance");
    let md = inst.model_description();
    let vr_of = |n: &str| md.variable(n).expect(n).value_reference;
    // A variable that is settable in the state, if any: an exact parameter before init, an input after.
    let set_vr = if matches!(s, S::Instantiated | S::Init) {
        vr_of("stiffness")
    } else {
        vr_of("force")
    };
    let value = if set_vr == vr_of("stiffness") {
        120.0
    } else {
        0.1
    };
    let mut out = [0.0f64; 1];
    let mut r = 0.0f64;
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    let order = [1i32];
    // SAFETY: valid arguments for each function on a live instance.
    unsafe {
        match function {
            "fmi2SetDebugLogging" => (api.fmi2SetDebugLogging)(c, 0, 0, null()),
            "fmi2SetupExperiment" => (api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => (api.fmi2EnterInitializationMode)(c),
            "fmi2ExitInitializationMode" => (api.fmi2ExitInitializationMode)(c),
            "fmi2Terminate" => (api.fmi2Terminate)(c),
            "fmi2Reset" => (api.fmi2Reset)(c),
            "fmi2GetReal" => (api.fmi2GetReal)(c, &0, 1, out.as_mut_ptr()),
            "fmi2SetReal" => (api.fmi2SetReal)(c, &set_vr, 1, &value),
            "fmi2GetFMUstate" => (api.fmi2GetFMUstate)(c, &mut st),
            "fmi2SetFMUstate" => (api.fmi2SetFMUstate)(c, saved),
            "fmi2SerializedFMUstateSize" => (api.fmi2SerializedFMUstateSize)(c, saved, &mut size),
            "fmi2GetDirectionalDerivative" => {
                (api.fmi2GetDirectionalDerivative)(c, &0, 1, &0, 1, &1.0, out.as_mut_ptr())
            }
            "fmi2SetRealInputDerivatives" => {
                (api.fmi2SetRealInputDerivatives)(c, &1, 1, order.as_ptr(), &0.0)
            }
            "fmi2GetRealOutputDerivatives" => {
                (api.fmi2GetRealOutputDerivatives)(c, &40, 1, order.as_ptr(), out.as_mut_ptr())
            }
            "fmi2DoStep" => (api.fmi2DoStep)(c, 0.0, 0.01, 1),
            "fmi2CancelStep" => (api.fmi2CancelStep)(c),
            "fmi2GetRealStatus" => (api.fmi2GetRealStatus)(c, fmi2LastSuccessfulTime, &mut r),
            other => panic!("{other}"),
        }
    }
}

const FUNCTIONS: [&str; 17] = [
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetRealStatus",
];

fn walk_state_machine(fmu: &Fmu) {
    let mut checked = 0;
    for s in STATES {
        for f in FUNCTIONS {
            let (inst, saved) = drive_to(fmu, s);
            let status = call(&inst, f, s, saved);
            let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
            let illegal = log
                .iter()
                .any(|m| m.contains("illegal call sequence") && m.contains(f));
            if !allowed(f, s) {
                assert_eq!(status, 3, "{f} in {s:?} must be refused");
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
                assert!(
                    status == 0,
                    "{f} in {s:?} is allowed but returned {status}: {log:?}"
                );
                assert!(!illegal);
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 102);
}

fn expect_error(inst: &Instance, status: fmi2Status, needle: &str) {
    let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
    assert_eq!(status, 3, "expected fmi2Error for {needle}: {log:?}");
    assert!(
        log.iter().any(|m| m.contains(needle)),
        "log must mention {needle:?}: {log:?}"
    );
}

fn bad_arguments(fmu: &Fmu) {
    let md = fmu.model_description().clone();
    let vr = |n: &str| md.variable(n).expect(n).value_reference;
    let fresh = || fmu.instantiate("misuse", false).expect("instantiate");
    let inst = fresh();
    let (c, api) = inst.raw().expect("an FMI 2.0 instance");
    let x = [1.0f64];
    let mut out = [0.0f64; 2];
    // SAFETY: deliberately bad but memory-safe arguments.
    unsafe {
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, null(), 1, x.as_ptr()),
            "vr is NULL",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, &vr("mass"), 1, null()),
            "value is NULL",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        assert_eq!(
            (api.fmi2SetReal)(c, null(), 0, null()),
            0,
            "n = 0 with NULL arrays is fine"
        );
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, &9999, 1, x.as_ptr()),
            "unknown value reference 9999",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, &vr("mass"), 1, &f64::NAN),
            "mass",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, &vr("mass"), 1, &f64::INFINITY),
            "not a finite number",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, &vr("mass"), 1, &-5.0),
            "mass: -5 kg is below its minimum",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, &vr("position"), 1, &0.0),
            "position (causality Output",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(&inst, (api.fmi2SetReal)(c, &vr("time"), 1, &0.0), "time");
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetInteger)(c, &vr("excitation"), 1, &99),
            "excitation: 99 is not an item of Excitation",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetBoolean)(c, &0, 1, &1),
            "unknown value reference 0 for type Boolean",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        let mut s: *const std::ffi::c_char = null();
        expect_error(
            &inst,
            (api.fmi2GetString)(c, &0, 1, &mut s),
            "illegal call sequence",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        let cat = CString::new("logNoSuchThing").unwrap();
        expect_error(
            &inst,
            (api.fmi2SetDebugLogging)(c, 1, 1, &cat.as_ptr()),
            "unknown log category \"logNoSuchThing\"",
        );
        // A NULL among the strings is named by its index.
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetDebugLogging)(c, 1, 1, [null()].as_ptr()),
            "fmi2SetDebugLogging: categories[0] is NULL or not UTF-8",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2SetString)(c, &0, 1, [null()].as_ptr()),
            "fmi2SetString: value[0] is NULL or not UTF-8",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2GetFMUstate)(c, null_mut()),
            "FMUstate is NULL",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        let garbage = [7u8; 64];
        let mut st: fmi2FMUstate = null_mut();
        expect_error(
            &inst,
            (api.fmi2DeSerializeFMUstate)(c, garbage.as_ptr().cast(), 64, &mut st),
            "not a serialized FMU state",
        );
        let inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        let foreign = garbage.as_ptr() as fmi2FMUstate;
        expect_error(&inst, (api.fmi2SetFMUstate)(c, foreign), "not a live state");
        // A rejected set changes nothing (checked before anything is applied).
        let mut inst = fresh();
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        let vrs = [vr("mass"), vr("stiffness")];
        let vals = [3.0, -1.0];
        expect_error(
            &inst,
            (api.fmi2SetReal)(c, vrs.as_ptr(), 2, vals.as_ptr()),
            "stiffness",
        );
        inst.reset().expect("reset recovers from the error state");
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("init");
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        assert_eq!((api.fmi2GetReal)(c, vrs.as_ptr(), 2, out.as_mut_ptr()), 0);
        assert_eq!(out, [1.0, 100.0], "the start values, untouched");
    }
}

/// fmi2DoStep's step size and time, and a NULL instance.
fn bad_steps(fmu: &Fmu) {
    let fresh = || fmu.instantiate("misuse", false).expect("instantiate");
    let mut out = [0.0f64; 2];
    // SAFETY: deliberately bad but memory-safe arguments.
    unsafe {
        let mut inst = fresh();
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("init");
        inst.exit_initialization_mode().expect("exit");
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2DoStep)(c, 0.0, -0.1, 1),
            "must be a positive finite number",
        );
        let inst = common::start(fmu, "t", &[], oscillator::FREE);
        let (c, api) = inst.raw().expect("an FMI 2.0 instance");
        expect_error(
            &inst,
            (api.fmi2DoStep)(c, 3.0, 0.1, 1),
            "does not match the FMU time 0",
        );
        // A NULL instance: error, no crash, nothing to log to.
        assert_eq!((api.fmi2DoStep)(null_mut(), 0.0, 0.1, 1), 3);
        assert_eq!((api.fmi2GetReal)(null_mut(), &0, 1, out.as_mut_ptr()), 3);
        (api.fmi2FreeInstance)(null_mut());
    }
}

fn bad_instantiation(fmu: &Fmu) {
    let guid = fmu.model_description().guid.clone();
    // The importer's Instance always passes the right GUID, so use the raw function directly.
    let probe = fmu.instantiate("probe", false).expect("instantiate");
    let (_, api) = probe.raw().expect("an FMI 2.0 instance");
    let name = CString::new("x").unwrap();
    let empty = CString::new("").unwrap();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    let good = CString::new(guid).unwrap();
    let uri = CString::new("file:///nonexistent/resources").unwrap();
    // SAFETY: NULL callbacks are allowed (nothing can be logged); strings are valid.
    unsafe {
        assert!(
            (api.fmi2Instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                wrong.as_ptr(),
                uri.as_ptr(),
                null(),
                0,
                0
            )
            .is_null()
        );
        assert!(
            (api.fmi2Instantiate)(
                empty.as_ptr(),
                fmi2CoSimulation,
                good.as_ptr(),
                uri.as_ptr(),
                null(),
                0,
                0
            )
            .is_null()
        );
        assert!(
            (api.fmi2Instantiate)(
                null(),
                fmi2CoSimulation,
                good.as_ptr(),
                uri.as_ptr(),
                null(),
                0,
                0
            )
            .is_null()
        );
        assert!(
            (api.fmi2Instantiate)(
                name.as_ptr(),
                fmi2ModelExchange,
                good.as_ptr(),
                uri.as_ptr(),
                null(),
                0,
                0
            )
            .is_null()
        );
        assert!(
            (api.fmi2Instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                null(),
                uri.as_ptr(),
                null(),
                0,
                0
            )
            .is_null()
        );
        let odd = CString::new("not a uri").unwrap();
        let c = (api.fmi2Instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            good.as_ptr(),
            odd.as_ptr(),
            null(),
            0,
            0,
        );
        assert!(
            !c.is_null(),
            "an odd resource URI must not stop an FMU that needs no resources"
        );
        (api.fmi2FreeInstance)(c);
    }
}

fn instantiation_failures_are_logged() {
    // Through a wrapper FMU whose modelDescription carries a wrong GUID: the importer's error must
    // carry the FMU's message.
    let dir = std::env::temp_dir().join(format!("fmi-wrong-guid-{}", std::process::id()));
    let fmu_path = oscillator::fmu().expect("oscillator FMU");
    let file = std::fs::File::open(&fmu_path).unwrap();
    zip::ZipArchive::new(file).unwrap().extract(&dir).unwrap();
    let md_path = dir.join("modelDescription.xml");
    let xml = std::fs::read_to_string(&md_path).unwrap();
    let start = xml.find("guid=\"").unwrap() + 6;
    let end = start + xml[start..].find('"').unwrap();
    std::fs::write(
        &md_path,
        format!(
            "{}{{deadbeef-0000-0000-0000-000000000000}}{}",
            &xml[..start],
            &xml[end..]
        ),
    )
    .unwrap();
    let fmu = Fmu::load(&dir).unwrap();
    let err = fmu
        .instantiate("g", false)
        .err()
        .expect("wrong GUID must fail");
    let text = err.to_string();
    assert!(text.contains("wrong GUID {deadbeef"), "{text}");
    assert!(text.contains("this FMU's GUID is"), "{text}");
    drop(fmu);
    let _ = std::fs::remove_dir_all(&dir);
    let fmu = common::load();
    for name in ["", "  \t"] {
        let err = fmu
            .instantiate(name, false)
            .err()
            .expect("an empty or blank instance name must fail");
        assert!(
            err.to_string()
                .contains("instanceName is empty or white space only"),
            "{err}"
        );
    }
}

#[test]
fn misuse_child() {
    if std::env::var_os(CHILD_ENV).is_none() {
        return;
    }
    let fmu = common::load();
    walk_state_machine(&fmu);
    bad_arguments(&fmu);
    bad_steps(&fmu);
    bad_instantiation(&fmu);
    instantiation_failures_are_logged();
    println!("misuse checks passed");
}
