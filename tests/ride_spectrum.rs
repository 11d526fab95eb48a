//! The FMU's stationary ride outputs (`ride.*_wk_rms_spectral`, docs/model.md §6.1) against long
//! simulations of the same FMU: 10 road seeds × 60 s at the nominal car and at two corner designs
//! of the default study's bounds, ISO 8608 classes A–D, 40, 80 and 120 km/h. Where every wheel
//! stays on the road the spectral value is within the 1.1 % of the time-domain RMS that the README
//! and docs/model.md §6.1 claim, with a mean signed error within 0.5 % (so a uniform bias fails);
//! where a wheel lifts off (from a dynamic load of about 0.3 of the static), the dynamic-load output
//! says so and the value is still within the 4 % claimed there.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use kingpin::fmu::variables::{manoeuvre, road_class};

const SEEDS: i32 = 10;
const DURATION: f64 = 60.0;
/// The running RMS starts past the start-up transient from rest in equilibrium.
const START: f64 = 2.0;
/// Communication step: the tyre loads are sampled at it, to see a lift-off.
const STEP: f64 = 0.01;
/// The claimed relative error with every wheel on the road (measured: 1.06 %, each case's own
/// seed error 0.4–0.85 %).
const IN_CONTACT: f64 = 0.011;
/// The largest mean signed error over the cases in contact, seat and sprung (measured +0.31 and
/// +0.36 %): a uniform bias of the spectral value fails here.
const BIAS: f64 = 0.005;
/// The claimed relative error with a wheel lifting off (measured 3.83 % seat, 3.36 % sprung).
const LIFTING_OFF: f64 = 0.04;

/// The nominal car and the two opposite corners of the default study's design bounds (the top
/// mount's x, the ball joint's height, strut stiffness and damping, both sides).
fn cars() -> Vec<(&'static str, Vec<(String, f64)>)> {
    let corner = |top_mount_x: f64, ball_joint_z: f64, k: f64, c: f64| {
        ["fl", "fr"]
            .iter()
            .flat_map(|side| {
                [
                    ("top_mount.x", top_mount_x),
                    ("lca_outer.z", ball_joint_z),
                    ("strut_stiffness", k),
                    ("strut_damping", c),
                ]
                .map(|(n, v)| (format!("suspension.{side}.{n}"), v))
            })
            .collect::<Vec<_>>()
    };
    vec![
        ("nominal", Vec::new()),
        ("soft corner", corner(0.011, 0.165, 20_000.0, 1_200.0)),
        ("stiff corner", corner(-0.039, 0.225, 50_000.0, 6_000.0)),
    ]
}

/// One case's figures: the spectral seat and sprung-mass values, the pooled RMS over the seeds,
/// the dynamic-load output, and the least tyre load seen (N).
struct Case {
    spectral: [f64; 2],
    simulated: [f64; 2],
    /// The pooled RMS's relative standard error from the seeds' spread (half the mean square's).
    seed_error: [f64; 2],
    dynamic_load: f64,
    least_load: f64,
}

fn run_case(fmu: &fmi::import::Fmu, car: &[(String, f64)], class: i32, kmh: f64) -> Case {
    let mut squares: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut spectral = [0.0; 2];
    let mut dynamic_load = 0.0;
    let mut least_load = f64::INFINITY;
    for seed in 1..=SEEDS {
        let mut inst = fmu.instantiate("ride", false).unwrap();
        inst.setup_experiment(None, 0.0, None).unwrap();
        for (n, v) in car {
            inst.set_real_by_name(n, *v).unwrap();
        }
        inst.set_real_by_name("vehicle.speed", kmh / 3.6).unwrap();
        inst.set_real_by_name("ride.measurement_start", START)
            .unwrap();
        for (name, value) in [
            ("manoeuvre", manoeuvre::STRAIGHT_ROUGH_ROAD),
            ("road.class", class),
            ("road.seed", seed),
        ] {
            let (vr, _) = inst.lookup(name).unwrap();
            inst.set_integer(&[vr], &[value]).unwrap();
        }
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        let names = [
            "ride.seat_accel_wk_rms",
            "ride.sprung_accel_wk_rms",
            "ride.seat_accel_wk_rms_spectral",
            "ride.sprung_accel_wk_rms_spectral",
            "ride.dynamic_load_spectral",
            "tyre.fl.vertical_force",
            "tyre.fr.vertical_force",
            "tyre.rl.vertical_force",
            "tyre.rr.vertical_force",
        ];
        let vrs: Vec<u32> = names.iter().map(|n| inst.lookup(n).unwrap().0).collect();
        let mut v = vec![0.0; vrs.len()];
        let steps = (DURATION / STEP).round() as usize;
        for k in 0..steps {
            inst.do_step(k as f64 * STEP, STEP).unwrap_or_else(|e| {
                panic!("{car:?} on class {class} at {kmh} km/h, road seed {seed}: {e}")
            });
            inst.get_real(&vrs, &mut v).unwrap();
            least_load = v[5..].iter().copied().fold(least_load, f64::min);
        }
        squares[0].push(v[0] * v[0]);
        squares[1].push(v[1] * v[1]);
        spectral = [v[2], v[3]];
        dynamic_load = v[4];
    }
    let n = f64::from(SEEDS);
    let mean = |x: &[f64]| x.iter().sum::<f64>() / n;
    let sd = |x: &[f64]| {
        let m = mean(x);
        (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    };
    Case {
        spectral,
        simulated: [0, 1].map(|k| mean(&squares[k]).sqrt()),
        seed_error: [0, 1].map(|k| 0.5 * sd(&squares[k]) / n.sqrt() / mean(&squares[k])),
        dynamic_load,
        least_load,
    }
}

#[test]
fn the_stationary_ride_output_matches_long_simulations_where_the_wheels_stay_on_the_road() {
    let fmu = common::load();
    let classes = [
        ("A", road_class::A),
        ("B", road_class::B),
        ("C", road_class::C),
        ("D", road_class::D),
    ];
    let mut cases = Vec::new();
    for (car, settings) in cars() {
        for (class_name, class) in classes {
            for kmh in [40.0, 80.0, 120.0] {
                cases.push((car, settings.clone(), class_name, class, kmh));
            }
        }
    }
    // Two workers (the machine's cores), each its own FMU instances; results in case order.
    let results: Vec<Case> = std::thread::scope(|scope| {
        let chunks: Vec<_> = cases
            .chunks(cases.len().div_ceil(2))
            .map(|chunk| {
                let fmu = &fmu;
                scope.spawn(move || {
                    chunk
                        .iter()
                        .map(|(_, car, _, class, kmh)| run_case(fmu, car, *class, *kmh))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        chunks.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    let (mut checked, mut lifted) = (0, 0);
    let mut failures = Vec::new();
    let mut signed = [0.0; 2];
    for ((car, _, class, _, kmh), r) in cases.iter().zip(&results) {
        let error = [0, 1].map(|k| r.spectral[k] / r.simulated[k] - 1.0);
        eprintln!(
            "{car:>12} class {class} {kmh:>3} km/h: seat {:.4} vs {:.4} ({:+.2} % ± {:.2}), sprung {:.4} vs {:.4} ({:+.2} % ± {:.2}), dynamic load {:.3}, least tyre load {:.0} N",
            r.spectral[0],
            r.simulated[0],
            100.0 * error[0],
            100.0 * r.seed_error[0],
            r.spectral[1],
            r.simulated[1],
            100.0 * error[1],
            100.0 * r.seed_error[1],
            r.dynamic_load,
            r.least_load
        );
        if r.least_load > 0.0 {
            checked += 1;
            signed = [0, 1].map(|k| signed[k] + error[k]);
            if error.iter().any(|e| e.abs() > IN_CONTACT) {
                failures.push(format!(
                    "{car} class {class} {kmh} km/h in contact: {error:?}"
                ));
            }
        } else {
            lifted += 1;
            // Brief lift-offs (the tyre force's floor at 0) leave the answer within 4 %.
            if error.iter().any(|e| e.abs() > LIFTING_OFF) {
                failures.push(format!(
                    "{car} class {class} {kmh} km/h lifting off: {error:?}"
                ));
            }
            // The dynamic-load output foretells it: a wheel leaves the road when its dynamic load
            // reaches −1 static, 3.3 σ away at 0.3 (0.04 % of the time), 4 σ at 0.25 (0.003 %).
            if r.dynamic_load < 0.25 {
                failures.push(format!(
                    "{car} class {class} {kmh} km/h: a wheel lifted off at a dynamic load of {}",
                    r.dynamic_load
                ));
            }
        }
    }
    assert!(
        checked >= 20 && lifted >= 10,
        "{checked} cases in contact, {lifted} lifting off"
    );
    let bias = signed.map(|e| e / checked as f64);
    if bias.iter().any(|b| b.abs() > BIAS) {
        failures.push(format!(
            "mean signed error in contact (seat, sprung): {bias:?}"
        ));
    }
    assert!(failures.is_empty(), "{failures:#?}");
    eprintln!(
        "{checked} cases in contact within {IN_CONTACT}, mean signed error {bias:?}; {lifted} with a wheel lifting off within {LIFTING_OFF}"
    );
}
