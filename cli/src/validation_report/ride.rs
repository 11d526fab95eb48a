//! The ride's sections of the validation report: the quarter car's energy balance and natural
//! frequencies against closed forms, and the road's spectrum against ISO 8608.

use std::path::Path;

use anyhow::Result;
use kingpin::model::quarter_car::{QuarterCar, rk4 as quarter_rk4};
use kingpin::model::road::{N0, RoadProfile, class_psd, stationary_variance};
use metrics::analysis::{band_psd, crossing_frequency};

use crate::plot::{Axes, line_chart};

use super::{Section, axes, dots, line, row};

fn quarter_car(damped: bool) -> Result<QuarterCar> {
    Ok(QuarterCar::front_of(
        &kingpin::fmu::default_vehicle(),
        damped,
    )?)
}

pub(super) fn energy(dir: &Path) -> Result<Section> {
    let car = quarter_car(false)?;
    let mut x = [0.003, 0.012, 0.0, 0.0];
    let e0 = car.energy(&x);
    let dt = 2.5e-4;
    let (mut worst, mut points) = (0.0f64, Vec::new());
    for k in 1..=40_000 {
        x = quarter_rk4(&car, &x, dt);
        let e = (car.energy(&x) - e0) / e0;
        worst = worst.max(e.abs());
        if k % 100 == 0 {
            points.push((k as f64 * dt, e * 1e6));
        }
    }
    line_chart(
        &dir.join("energy.svg"),
        &axes(
            "Undamped Macpherson quarter car released from 6 mm: energy",
            "time [s]",
            "(E - E0)/E0 [ppm]",
        ),
        &[line("relative energy error", points)],
    )?;
    Ok(Section {
        title: "Energy of the undamped Macpherson corner",
        text: format!(
            "The seed's quarter car (sprung heave and arm rotation Ω, equations from the Lagrangian) with strut and tyre damping off, released from rest; E0 = {e0:.3} J, RK4 at 0.25 ms for 10 s."
        ),
        rows: vec![row(
            "max relative energy error",
            format!("{worst:.1e}"),
            "≤ 1e-6",
            worst <= 1e-6,
        )],
        plots: &["energy.svg"],
    })
}

pub(super) fn frequencies() -> Result<Section> {
    let car = quarter_car(false)?;
    let (fb, fh) = car.linear_frequencies();
    let rest = car.corner.corner.solve(0.0, 0.0);
    let kp = rest.velocity(rest.contact)[2];
    let (ms, kw) = (car.sprung_mass, car.corner.wheel_rate());
    let dt = 2e-4;
    let mut rows = Vec::new();
    for (f, name) in [(fb, "body"), (fh, "wheel hop")] {
        let ratio = (kw - (2.0 * std::f64::consts::PI * f).powi(2) * ms) / kw;
        let (zs, zw) = if ratio.abs() < 1.0 {
            (1e-4, 1e-4 * ratio)
        } else {
            (1e-4 / ratio, 1e-4)
        };
        let mut x = [zs, (zw - zs) / kp, 0.0, 0.0];
        let mut signal = Vec::new();
        for _ in 0..50_000 {
            x = quarter_rk4(&car, &x, dt);
            signal.push(if f < 5.0 { x[0] } else { x[0] + x[1] * kp });
        }
        let measured = crossing_frequency(&signal, dt);
        rows.push(row(
            &format!("{name}: simulated {measured:.3} Hz vs linearised {f:.3} Hz"),
            format!("{:+.2} %", (measured / f - 1.0) * 100.0),
            "within 2 %",
            (measured / f - 1.0).abs() < 0.02,
        ));
    }
    Ok(Section {
        title: "Ride frequencies of the front corner",
        text: format!(
            "Free small-amplitude response of each mode (started on its eigenvector) against the 2-DOF values from the linearised wheel rate {kw:.0} N/m and effective unsprung mass {:.1} kg at the contact point.",
            car.corner.effective_unsprung_mass()
        ),
        rows,
        plots: &[],
    })
}

pub(super) fn road(dir: &Path) -> Result<Section> {
    let mut rows = Vec::new();
    let mut series = Vec::new();
    for (class, name) in [(2u32, "C"), (4, "E")] {
        let gd = class_psd(class);
        let ds = 0.02;
        let (z, _) = RoadProfile::sample(gd, 7 + u64::from(class), ds, 3_000_000);
        let var = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
        let ratio = var / stationary_variance(gd);
        rows.push(row(
            &format!("class {name}: variance / closed form π n0² Gd(n0)/(2 n00)"),
            format!("{ratio:.3}"),
            "1 ± 0.05",
            (ratio - 1.0).abs() < 0.05,
        ));
        let freqs: Vec<f64> = (0..=12)
            .map(|i| 0.05 * 40f64.powf(f64::from(i) / 12.0))
            .collect();
        let measured: Vec<(f64, f64)> = freqs
            .iter()
            .map(|&n| (n, band_psd(&z[..1_600_000], ds, n, 16_384)))
            .collect();
        let worst = measured
            .iter()
            .map(|&(n, g)| (g / (gd * (n / N0).powi(-2)) - 1.0).abs())
            .fold(0.0, f64::max);
        rows.push(row(
            &format!("class {name}: PSD vs Gd(n) over 0.05–2 cycles/m, worst"),
            format!("{:.1} %", worst * 100.0),
            "within ±15 %",
            worst < 0.15,
        ));
        series.push(dots(
            &format!("class {name} generated (Welch, ±3 % band)"),
            measured,
        ));
        series.push(line(
            &format!("class {name} ISO 8608 Gd(n)"),
            freqs.iter().map(|&n| (n, gd * (n / N0).powi(-2))).collect(),
        ));
    }
    line_chart(
        &dir.join("road_psd.svg"),
        &Axes {
            title: "ISO 8608 road: generated PSD vs class",
            x: "spatial frequency n [cycles/m]",
            y: "Gd(n) [m^3]",
            log_x: true,
            log_y: true,
        },
        &series,
    )?;
    Ok(Section {
        title: "ISO 8608 road profile",
        text: "Shaping filter in distance with the one-sided white-noise scaling (docs/model.md §6's factor-of-two pitfall avoided), sampled exactly on a 25 mm grid and joined by a quintic B-spline; 60 km of profile per class read at 20 mm spacing.".into(),
        rows,
        plots: &["road_psd.svg"],
    })
}
