//! Running the FMU: parallel instances are independent, FMU states reproduce trajectories bit for
//! bit (also after serialization into a fresh instance), corrupt state bytes are rejected, and
//! thousands of instantiate/free and load/unload cycles neither crash nor grow memory.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use fmi::import::{Fmu, StepOutcome};

const STEER: [(&str, f64); 2] = [
    ("vehicle.speed", 25.0),
    ("manoeuvre.steering_amplitude", 0.6),
];

#[test]
fn eight_threads_match_eight_serial_runs_bit_for_bit() {
    let fmu = common::load();
    let vrs = common::output_vrs(&fmu);
    let run_one = |k: usize| {
        let speed = 10.0 + 3.0 * k as f64;
        let mut inst = common::start(&fmu, &format!("i{k}"), &[("vehicle.speed", speed)], 4);
        common::run(&mut inst, &vrs, 0.0, 0.01, 300)
    };
    let serial: Vec<_> = (0..8).map(run_one).collect();
    let parallel: Vec<_> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..8).map(|k| s.spawn(move || run_one(k))).collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("thread"))
            .collect()
    });
    for k in 0..8 {
        let a: Vec<u64> = serial[k].iter().flatten().map(|x| x.to_bits()).collect();
        let b: Vec<u64> = parallel[k].iter().flatten().map(|x| x.to_bits()).collect();
        assert_eq!(a, b, "instance {k}");
    }
    assert_ne!(
        serial[0], serial[1],
        "different speeds must give different runs"
    );
}

#[test]
fn restored_state_reproduces_the_rest_of_the_run_bit_for_bit() {
    let fmu = common::load();
    let vrs = common::output_vrs(&fmu);
    let mut inst = common::start(&fmu, "a", &STEER, 4);
    common::run(&mut inst, &vrs, 0.0, 0.01, 120);
    let saved = inst.get_state().expect("get state");
    let bytes = inst.serialize_state(&saved).expect("serialize");
    let first = common::run(&mut inst, &vrs, 1.2, 0.01, 200);
    inst.set_state(&saved).expect("set state");
    let again = common::run(&mut inst, &vrs, 1.2, 0.01, 200);
    assert_eq!(first, again);

    let mut fresh = fmu.instantiate("b", false).expect("instantiate");
    let restored = fresh.deserialize_state(&bytes).expect("deserialize");
    fresh.set_state(&restored).expect("set");
    let elsewhere = common::run(&mut fresh, &vrs, 1.2, 0.01, 200);
    let bits = |r: &Vec<Vec<f64>>| r.iter().flatten().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&first), bits(&elsewhere));
    assert!(
        first.iter().any(|row| row[0] != 0.0),
        "the tail of the run must move"
    );

    for i in [0, 10, bytes.len() / 2, bytes.len() - 1] {
        let mut bad = bytes.clone();
        bad[i] ^= 0x20;
        let err = fresh
            .deserialize_state(&bad)
            .expect_err("corrupt bytes must be rejected");
        assert!(err.to_string().contains("fmi2DeSerializeFMUstate"), "{err}");
        fresh.reset().expect("reset after the error");
    }
    assert!(fresh.deserialize_state(&bytes[..bytes.len() - 3]).is_err());
}

#[test]
fn variable_communication_steps_land_on_the_same_trajectory() {
    let fmu = common::load();
    let yaw = fmu
        .variable("handling.yaw_rate")
        .expect("yaw")
        .value_reference;
    let mut a = common::start(&fmu, "a", &STEER, 4);
    let mut b = common::start(&fmu, "b", &STEER, 4);
    // One 2 s step vs. 0.0137 s steps (not a multiple of the 1 ms internal step) ending at 2 s.
    a.do_step(0.0, 2.0).expect("big step");
    let mut t = 0.0;
    while t < 2.0 - 1e-12 {
        let h = (2.0f64 - t).min(0.0137);
        b.do_step(t, h).expect("small step");
        t += h;
    }
    let (mut ya, mut yb) = ([0.0], [0.0]);
    a.get_real(&[yaw], &mut ya).expect("get");
    b.get_real(&[yaw], &mut yb).expect("get");
    assert!(ya[0] > 0.1);
    assert!(
        (ya[0] - yb[0]).abs() < 1e-6 * ya[0].abs(),
        "{} vs {}",
        ya[0],
        yb[0]
    );
}

#[test]
fn diverging_model_returns_discard_with_the_reason_and_last_good_time() {
    let fmu = common::load();
    let mut inst = common::start(
        &fmu,
        "spin",
        &[
            // A tall car on grippy tyres, steered hard at speed: it rolls over.
            ("vehicle.cg_height", 1.1),
            ("tyre.friction", 1.6),
            ("manoeuvre.steering_amplitude", 4.0),
            ("vehicle.speed", 30.0),
        ],
        4,
    );
    let out = inst.do_step(0.0, 20.0).expect("discard is not an error");
    let StepOutcome::Discarded {
        last_successful_time,
    } = out
    else {
        panic!("must diverge: {out:?}")
    };
    assert!(
        last_successful_time > 1.0 && last_successful_time < 20.0,
        "{last_successful_time}"
    );
    let log: Vec<String> = inst.take_log().into_iter().map(|m| m.message).collect();
    assert!(
        log.iter().any(|m| m.contains("diverged at t =")
            && ["yaw rate", "roll angle", "control arm", "into the ground"]
                .iter()
                .any(|q| m.contains(q))),
        "{log:?}"
    );
}

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("statm");
    let pages: u64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .expect("rss");
    pages * 4
}

const SOAK_CHILD: &str = "KINGPIN_SOAK_CHILD";

/// Resident memory is per process, and the other tests of this binary allocate in parallel threads:
/// the soak runs alone in a child process so that only its own growth is measured.
#[test]
fn ten_thousand_instantiate_free_cycles_and_a_hundred_reloads_do_not_leak() {
    let text = common::run_in_child("soak_child", SOAK_CHILD);
    assert!(text.contains("soak passed"), "{text}");
}

#[test]
fn soak_child() {
    if std::env::var_os(SOAK_CHILD).is_none() {
        return;
    }
    let fmu = common::load();
    for k in 0..200 {
        drop(
            fmu.instantiate(&format!("warm{k}"), false)
                .expect("instantiate"),
        );
    }
    let before = resident_kib();
    for k in 0..10_000 {
        let mut inst = fmu.instantiate("cycle", false).expect("instantiate");
        if k % 100 == 0 {
            inst.setup_experiment(None, 0.0, None).expect("setup");
            inst.enter_initialization_mode().expect("init");
            inst.exit_initialization_mode().expect("exit");
            inst.do_step(0.0, 0.1).expect("step");
            let s = inst.get_state().expect("state");
            inst.serialize_state(&s).expect("serialize");
        }
    }
    let after_instances = resident_kib();
    let dir = fmu.root().to_path_buf();
    for _ in 0..100 {
        let again = Fmu::load(&dir).expect("reload from the unpacked directory");
        let mut inst = again.instantiate("reload", false).expect("instantiate");
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("init");
        inst.exit_initialization_mode().expect("exit");
        inst.do_step(0.0, 0.05).expect("step");
    }
    let after_reloads = resident_kib();
    assert!(
        after_instances < before + 4096,
        "instantiate/free grew RSS by {} KiB",
        after_instances - before
    );
    assert!(
        after_reloads < after_instances + 4096,
        "load/unload grew RSS by {} KiB",
        after_reloads.saturating_sub(after_instances)
    );
    println!(
        "soak passed: RSS {before} KiB, after 10,000 instances {after_instances} KiB, after 100 reloads {after_reloads} KiB"
    );
}

#[test]
fn unloading_after_a_foreign_thread_used_the_fmu_is_safe() {
    let fmu = common::load();
    let dir = fmu.root().to_path_buf();
    std::thread::scope(|s| {
        s.spawn(|| {
            let other = Fmu::load(&dir).expect("load");
            let mut inst = common::start(&other, "thread", &STEER, 4);
            inst.do_step(0.0, 1.0).expect("step");
            drop(inst);
            drop(other);
        });
    });
    // The thread exited after the library was unloaded: reaching this line means no crash.
    let mut inst = common::start(&fmu, "after", &STEER, 4);
    inst.do_step(0.0, 0.1).expect("step");
}

#[test]
fn tunable_parameter_takes_effect_at_the_next_communication_point() {
    let fmu = common::load();
    let mut a = common::start(&fmu, "a", &STEER, 4);
    let mut b = common::start(&fmu, "b", &STEER, 4);
    for k in 0..200 {
        a.do_step(k as f64 * 0.01, 0.01).expect("step");
        b.do_step(k as f64 * 0.01, 0.01).expect("step");
    }
    b.set_real_by_name("steering.rack_gain", 0.0106)
        .expect("the rack gain is tunable");
    a.do_step(2.0, 0.01).expect("step");
    b.do_step(2.0, 0.01).expect("step");
    let ra = a
        .get_real_by_name("steering.road_wheel_angle_fl")
        .expect("delta");
    let rb = b
        .get_real_by_name("steering.road_wheel_angle_fl")
        .expect("delta");
    assert!(
        (ra - rb).abs() > 1e-4,
        "the new rack gain must act within the very next step: {ra} vs {rb}"
    );
    let err = b
        .set_real_by_name("vehicle.mass", 1300.0)
        .expect_err("mass is fixed after initialization");
    assert!(err.to_string().contains("vehicle.mass (causality Parameter, variability Fixed) cannot be set in state stepComplete"), "{err}");
}

#[test]
fn debug_messages_only_when_logging_is_on_errors_always() {
    let fmu = common::load();
    let mut quiet = fmu.instantiate("quiet", false).expect("instantiate");
    quiet.setup_experiment(None, 0.0, None).expect("setup");
    assert!(quiet.take_log().is_empty());
    let mut chatty = fmu.instantiate("chatty", true).expect("instantiate");
    chatty.setup_experiment(None, 0.0, None).expect("setup");
    let log = chatty.take_log();
    assert!(
        log.iter()
            .any(|m| m.category == "logAll" && m.message.contains("fmi2SetupExperiment")),
        "{log:?}"
    );
    chatty.set_debug_logging(false).expect("switch off");
    chatty.take_log();
    chatty.enter_initialization_mode().expect("init");
    assert!(chatty.take_log().is_empty());
    assert!(quiet.set_real_by_name("vehicle.mass", f64::NAN).is_err());
    let log = quiet.take_log();
    assert!(log.is_empty(), "already drained into the error");
    let err = fmu
        .instantiate("q2", false)
        .and_then(|mut i| i.set_real_by_name("vehicle.mass", 1e9))
        .expect_err("out of range");
    assert!(
        err.to_string()
            .contains("vehicle.mass: 1000000000 kg is above its maximum"),
        "{err}"
    );
}

#[test]
fn documentation_page_lists_every_variable() {
    let fmu = common::load();
    let html = std::fs::read_to_string(fmu.root().join("documentation/index.html"))
        .expect("documentation/index.html");
    for v in &fmu.model_description().model_variables.variables {
        assert!(
            html.contains(&format!("<code>{}</code>", v.name)),
            "{} missing from the docs page",
            v.name
        );
    }
    assert!(html.contains("fmpy simulate kingpin.fmu"));
    assert!(
        html.contains("estimated: "),
        "provenance of preset values is shown"
    );
}

#[test]
fn an_fmu_loaded_from_bytes_runs_like_one_loaded_from_its_file() {
    // What an MPI worker does with the FMU that rank 0 sends it.
    let bytes = std::fs::read(common::fmu_path()).expect("read the FMU");
    let from_bytes = Fmu::from_bytes(&bytes, "sent").expect("load from bytes");
    let from_file = common::load();
    assert_eq!(
        from_bytes.model_description().guid,
        from_file.model_description().guid
    );
    let vrs = common::output_vrs(&from_file);
    let run = |fmu: &Fmu| {
        let mut inst = common::start(fmu, "i", &STEER, 4);
        common::run(&mut inst, &vrs, 0.0, 0.01, 100)
    };
    assert_eq!(run(&from_bytes), run(&from_file));
    let broken = Fmu::from_bytes(&bytes[..bytes.len() / 2], "half an FMU")
        .err()
        .expect("a truncated FMU is refused");
    assert!(broken.to_string().contains("half an FMU"), "{broken}");
}
