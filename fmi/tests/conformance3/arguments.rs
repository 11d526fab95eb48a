//! The FMI 3.0 misuse cases of 3.0's own arguments, run in the child process of `conformance3.rs`:
//! bad value references, counts and out-pointers in every typed getter and setter, the FMU-state
//! functions, fmi3DoStep's arguments, and fmi3InstantiateCoSimulation's token, name, paths and
//! flags. Each must return fmi3Error with a log message naming what was wrong.

use super::*;

fn expect_error(inst: &Instance, status: fmi3Status, needle: &str) {
    let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
    assert_eq!(status, 3, "expected fmi3Error for {needle}: {log:?}");
    assert!(
        log.iter().any(|m| m.contains(needle)),
        "log must mention {needle:?}: {log:?}"
    );
}

pub fn bad_arguments(fmu: &Fmu) {
    let fresh = || fmu.instantiate("misuse", false).expect("instantiate");
    let vr = |n: &str| fmu.variable(n).expect(n).value_reference;
    let (position, excitation, stiffness) = (vr("position"), vr("excitation"), vr("stiffness"));
    let mut out = [0.0f64; 2];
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
    }
}

/// What the 3.0 FMU's messages say: its states by 3.0's names, a tolerance no run can keep refused at
/// once, `#` escaped as the standard asks, a NULL log category named by its index.
pub fn bad_messages(fmu: &Fmu) {
    let fresh = || fmu.instantiate("misuse", false).expect("instantiate");
    let stiffness = fmu
        .variable("stiffness")
        .expect("stiffness")
        .value_reference;
    // SAFETY: deliberately bad but memory-safe arguments, a fresh instance for each.
    unsafe {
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

        // A category that is NULL is named by its index.
        let inst = fresh();
        let (c, api, _) = inst.raw3().unwrap();
        let s = (api.fmi3SetDebugLogging)(c, 1, 1, [null()].as_ptr());
        expect_error(
            &inst,
            s,
            "fmi3SetDebugLogging: categories[0] is NULL or not UTF-8",
        );
    }
}

/// fmi3DoStep's and the FMU-state functions' arguments, and what a discarded step reports.
pub fn bad_steps(fmu: &Fmu) {
    let fresh = || fmu.instantiate("misuse", false).expect("instantiate");
    let excitation = fmu
        .variable("excitation")
        .expect("excitation")
        .value_reference;
    let mut ints = [0i64; 2];
    // SAFETY: as in `bad_arguments`.
    unsafe {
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
pub fn bad_instantiation(fmu: &Fmu) {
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
    // fmi3InstantiateCoSimulation with visible = false and the sink above: (instance name, token,
    // loggingOn, eventModeUsed, number of required intermediate variables).
    let instantiate = |name: fmi3String, token: fmi3String, logging: u8, event: u8, n: usize| {
        // SAFETY: valid or NULL strings, a valid callback; the result is checked by the caller.
        unsafe {
            (api.fmi3InstantiateCoSimulation)(
                name,
                token,
                path.as_ptr(),
                0,
                logging,
                event,
                0,
                required.as_ptr(),
                n,
                env,
                Some(sink),
                None,
            )
        }
    };
    // What was logged since the last look, which must mention `needle`.
    let logged = |needle: &str| {
        let messages = std::mem::take(&mut *log.lock().unwrap());
        assert!(
            messages.iter().any(|m| m.contains(needle)),
            "{needle}: {messages:?}"
        );
    };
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
        let c = instantiate(name.as_ptr(), token, 1, event, n_required);
        assert!(c.is_null(), "{needle}: must be refused");
        logged(needle);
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
        let c = instantiate(name, token.as_ptr(), 1, 0, 0);
        assert!(c.is_null(), "{needle}: must be refused");
        logged(needle);
    }
    // loggingOn = true turns on every declared category (§2.3.1), logAll's trace of each call
    // among them, and the trace names the 3.0 state.
    let c = instantiate(name.as_ptr(), token.as_ptr(), 1, 0, 0);
    assert!(!c.is_null());
    // SAFETY: a live instance, freed here.
    unsafe {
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
    assert!(instantiate(name.as_ptr(), wrong.as_ptr(), 0, 0, 0).is_null());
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
    logged("Co-Simulation only");
}
