//! The stationary ride output against the simulation it replaces, side by side: (1) the spectral
//! Wk seat RMS of the default car on class C at 80 km/h (`ride_spectrum::stationary`, the
//! linearisation and the frequency integral), (2) one 60 s run of the same car on one class-C road
//! in process, which estimates the same quantity with a sampling error of 3–4 %. Best of several
//! runs each; prints both values, both times and the ratio. Run by `scripts/bench-fmi`.

use std::hint::black_box;
use std::time::Instant;

use fmi::export::{Model, Store};
use kingpin::fmu::variables::{I, R, manoeuvre, road_class};
use kingpin::fmu::{KingpinFmu, default_vehicle, model_info};
use kingpin::model::{ride_spectrum, road};

fn best_of(n: usize, mut f: impl FnMut() -> (f64, f64)) -> (f64, f64) {
    (0..n).map(|_| f()).fold(
        (f64::INFINITY, f64::NAN),
        |a, b| if b.0 < a.0 { b } else { a },
    )
}

fn main() {
    let p = default_vehicle();
    let Ok(s) = p.statics() else {
        std::process::exit(2)
    };
    let speed = 80.0 / 3.6;
    let spectral = best_of(50, || {
        let start = Instant::now();
        let value = ride_spectrum::stationary(&p, &s, speed, road::class_psd(2))
            .map_or(f64::NAN, |r| r.seat_wk_rms);
        (start.elapsed().as_secs_f64(), black_box(value))
    });
    let info = model_info();
    let simulated = best_of(3, || {
        let start = Instant::now();
        let mut store = Store::from_start_values(&info);
        store.integer[I::Manoeuvre as usize] = manoeuvre::STRAIGHT_ROUGH_ROAD;
        store.integer[I::RoadClass as usize] = road_class::C;
        store.real[R::Speed as usize] = speed;
        store.real[R::MeasurementStart as usize] = 2.0;
        let mut model = KingpinFmu::new();
        if model.initialize(&mut store, 0.0).is_err() || model.step(&mut store, 0.0, 62.0).is_err()
        {
            return (f64::NAN, f64::NAN);
        }
        (
            start.elapsed().as_secs_f64(),
            store.real[R::SeatWkRms as usize],
        )
    });
    println!("spectral_s {:.6} value {:.4}", spectral.0, spectral.1);
    println!(
        "simulated_60s_s {:.6} value {:.4}",
        simulated.0, simulated.1
    );
    println!("ratio {:.0}", simulated.0 / spectral.0);
}
