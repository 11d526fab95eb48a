//! Cost of the FMI layer: one 10 s run at the communication step given (default 1 ms), (1) calling
//! the model through the `Model` trait in process and (2) through `fmi::import` and the C API of the
//! packaged FMU, reading every output after every step in both. Arguments: FMU path, communication
//! step, `manoeuvre` item (default 4, the step steer), `solver.method` item (default 3, tsit5),
//! `suspension.joints` item (default 1, compliant; 2 is rigid).
//! Prints seconds per run; `scripts/bench-fmi` adds FMPy and the ratios.

use std::hint::black_box;
use std::time::Instant;

use fmi::export::{Model, Store};
use fmi::import::Fmu;
use kingpin::fmu::{KingpinFmu, model_info};

const STOP: f64 = 10.0;

fn best_of(n: usize, mut f: impl FnMut() -> f64) -> f64 {
    (0..n).map(|_| f()).fold(f64::INFINITY, f64::min)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let fmu_path = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| "target/fmu/kingpin.fmu".into());
    let h: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(0.001);
    let manoeuvre: i32 = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(4);
    let solver: i32 = args.get(4).and_then(|a| a.parse().ok()).unwrap_or(3);
    let joints: i32 = args.get(5).and_then(|a| a.parse().ok()).unwrap_or(1);
    let steps = (STOP / h).round() as usize;
    let info = model_info();
    let vr = |name: &str| {
        info.variables
            .iter()
            .find(|v| v.name == name)
            .map_or(u32::MAX, |v| v.vr)
    };
    let settings = [
        vr("manoeuvre"),
        vr("solver.method"),
        vr("suspension.joints"),
    ];
    let outputs: Vec<usize> = info
        .variables
        .iter()
        .filter(|v| v.causality == fmi::variables::Causality::Output)
        .map(|v| v.vr as usize)
        .collect();

    let in_process = best_of(5, || {
        let start = Instant::now();
        let mut store = Store::from_start_values(&info);
        store.integer[settings[0] as usize] = manoeuvre;
        store.integer[settings[1] as usize] = solver;
        store.integer[settings[2] as usize] = joints;
        let mut model = KingpinFmu::new();
        if model.initialize(&mut store, 0.0).is_err() {
            return f64::NAN;
        }
        let mut sum = 0.0;
        for k in 0..steps {
            if model.step(&mut store, k as f64 * h, h).is_err() {
                return f64::NAN;
            }
            sum += outputs.iter().map(|&i| store.real[i]).sum::<f64>();
        }
        black_box(sum);
        start.elapsed().as_secs_f64()
    });

    let Ok(fmu) = Fmu::load(std::path::Path::new(&fmu_path)) else {
        eprintln!("cannot load {fmu_path}: run scripts/build-fmu first");
        std::process::exit(2);
    };
    // The FMU's own references: an FMI 3.0 FMU numbers its Integers apart from its Reals.
    let md = fmu.model_description();
    let own = |name: &str| md.variable(name).map_or(u32::MAX, |v| v.value_reference);
    let settings = [
        own("manoeuvre"),
        own("solver.method"),
        own("suspension.joints"),
    ];
    let vrs: Vec<u32> = info
        .variables
        .iter()
        .filter(|v| v.causality == fmi::variables::Causality::Output)
        .map(|v| own(&v.name))
        .collect();
    let Ok(mut inst) = fmu.instantiate("bench", false) else {
        std::process::exit(2)
    };
    let through_fmu = best_of(5, || {
        let start = Instant::now();
        let mut values = vec![0.0; vrs.len()];
        let ok = inst.reset().is_ok()
            && inst.setup_experiment(None, 0.0, None).is_ok()
            && inst
                .set_integer(&settings, &[manoeuvre, solver, joints])
                .is_ok()
            && inst.enter_initialization_mode().is_ok()
            && inst.exit_initialization_mode().is_ok();
        if !ok {
            return f64::NAN;
        }
        let mut sum = 0.0;
        for k in 0..steps {
            if inst.do_step(k as f64 * h, h).is_err() || inst.get_real(&vrs, &mut values).is_err() {
                return f64::NAN;
            }
            sum += values.iter().sum::<f64>();
        }
        black_box(sum);
        start.elapsed().as_secs_f64()
    });
    println!("in_process_s {in_process:.6}");
    println!("importer_s {through_fmu:.6}");
}
