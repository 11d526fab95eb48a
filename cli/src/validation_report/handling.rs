//! The handling's sections of the validation report: the steady state against the linear
//! bicycle model and the roll gradient by axle, the bicycle's closed forms, and the tyre.

use std::path::Path;

use anyhow::Result;
use kingpin::model::linear_handling::{G, system};
use kingpin::model::logan;
use kingpin::model::tyre::TyreModel;
use kingpin::model::vehicle::{self, Aux, Inputs, STATES, SteerInput, VehicleParams};
use nalgebra::SVector;

use crate::plot::line_chart;

use super::{Section, axes, dots, line, row};

fn settle(p: &VehicleParams, u: f64, steer: f64) -> Result<(SVector<f64, STATES>, Aux)> {
    let inputs = Inputs {
        speed: u,
        road: [0.0; 4],
        road_rate: [0.0; 4],
        steer: SteerInput::Angle(steer, 0.0),
        measuring: true,
    };
    Ok(kingpin::model::equilibrium::settle(
        p,
        &p.statics()?,
        &inputs,
        12.0,
    ))
}

pub(super) fn handling(dir: &Path) -> Result<Section> {
    let mut p = kingpin::fmu::default_vehicle();
    for t in &mut p.tyres {
        t.camber_stiffness = 0.0;
    }
    p.tyre_model = TyreModel::Linear;
    let (l, a, t) = (p.wheelbase, p.cg_to_front, p.pneumatic_trail);
    let s = p.statics()?;
    // The front axle's compliance steer in the loop (docs/model.md §3.4): C_t / (1 − C_t K).
    let k_steer = s.compliance().map_or(0.0, |c| c.in_phase_gains(t).0);
    let cf: f64 = [0, 1]
        .map(|i| p.tyres[i].cornering_stiffness)
        .iter()
        .map(|c| c / (1.0 - c * k_steer))
        .sum();
    let cr = p.tyres[2].cornering_stiffness + p.tyres[3].cornering_stiffness;
    let k = p.mass * ((l - a + t) / cf - (a - t) / cr) / l;
    let roll_oracle = roll_gradient_by_axle(&p, &s);
    let (mut model, mut worst_gain, mut worst_roll) = (Vec::new(), 0.0f64, 0.0f64);
    for u in [10.0, 15.0, 20.0, 25.0, 30.0, 35.0] {
        let delta = 1.5 / (u * u / (l + k * u * u));
        let (x, aux) = settle(&p, u, delta * s.ratio)?;
        let gain = x[vehicle::R] / delta;
        model.push((u * 3.6, gain));
        if (20.0..=30.0).contains(&u) {
            worst_gain = worst_gain.max((gain / (u / (l + k * u * u)) - 1.0).abs());
            worst_roll =
                worst_roll.max((x[2] / aux.lateral_acceleration / roll_oracle - 1.0).abs());
        }
    }
    let oracle: Vec<(f64, f64)> = (5..=40)
        .map(|u| {
            (
                f64::from(u) * 3.6,
                f64::from(u) / (l + k * f64::from(u).powi(2)),
            )
        })
        .collect();
    line_chart(
        &dir.join("yaw_gain.svg"),
        &axes(
            "Steady yaw-rate gain: coupled model vs u/(L + K u²)",
            "speed [km/h]",
            "yaw rate / road-wheel angle [1/s]",
        ),
        &[
            line(
                "u/(L + K u²), K from the tyre stiffnesses and the front compliance steer",
                oracle,
            ),
            dots("coupled model (a_y ≈ 1.5 m/s²)", model),
        ],
    )?;
    Ok(Section {
        title: "Handling in the linear range",
        text: format!(
            "The coupled model (linear tyre) settled on a smooth road at a_y ≈ 1.5 m/s², camber thrust off (the closed forms have none). K = m[(b + t)/C_f − (a − t)/C_r]/L = {:.2} deg/g at the road wheel, with the lateral forces acting the pneumatic trail t behind each axle; K_φ = {:.0} N m/rad (suspension and bars in series with the tyres). The roll gradient oracle splits the overturning moment with the roll centres: each axle's lateral force carries F_y h_rc through the links, the rest rolls the body on the springs, and all of it deflects the tyres ({:.2} deg/g).",
            k.to_degrees() * G,
            p.roll_stiffness_with_tyres(),
            roll_oracle.to_degrees() * G
        ),
        rows: vec![
            row(
                "yaw-rate gain vs u/(L + K u²), 20–30 m/s, worst",
                format!("{:.2} %", worst_gain * 100.0),
                "within 2 %",
                worst_gain < 0.02,
            ),
            row(
                "roll gradient vs the roll-centre split, 20–30 m/s, worst",
                format!("{:.2} %", worst_roll * 100.0),
                "within 3 %",
                worst_roll < 0.03,
            ),
        ],
        plots: &["yaw_gain.svg"],
    })
}

/// The steady roll gradient φ/a_y from the roll centres (docs/model.md §4): with F_y,f = m a_y b/L
/// and F_y,r = m a_y a/L the geometric moments are G = F_y h_rc per axle; the elastic moments M_e
/// share the rest of the overturning moment m_s a_y h_s + Σ m_u a_y r_w (less the toppling
/// moment's gravity part, which the gradient's denominator carries), and one body roll satisfies
/// φ = M_e/K_s + (M_e + G)/K_t on both axles.
fn roll_gradient_by_axle(p: &VehicleParams, s: &kingpin::model::statics::Statics) -> f64 {
    let (l, a) = (p.wheelbase, p.cg_to_front);
    let ay = 1.0;
    let geometric = [
        p.mass * ay * (l - a) / l * s.roll_centres[0],
        p.mass * ay * a / l * s.roll_centres[1],
    ];
    let radius = [
        p.front[0].wheel_radius(),
        p.front[1].wheel_radius(),
        p.rear_wheel_radius,
        p.rear_wheel_radius,
    ];
    let unsprung = [
        p.front[0].unsprung_mass,
        p.front[1].unsprung_mass,
        p.rear[0].unsprung_mass,
        p.rear[1].unsprung_mass,
    ];
    let wheels: f64 = (0..4).map(|i| unsprung[i] * ay * radius[i]).sum();
    let total = s.sprung_mass * ay * (s.roll_axis_height + s.roll_arm) + wheels;
    let suspension = [
        0.5 * p.track_front().powi(2) * s.front_dynamics(0).wheel_rate() + p.arb_front,
        0.5 * p.track_rear.powi(2) * p.rear[0].wheel_rate + p.arb_rear,
    ];
    let tyres = [
        0.5 * p.track_front().powi(2) * p.tyre_stiffness[0],
        0.5 * p.track_rear.powi(2) * p.tyre_stiffness[2],
    ];
    let lever = s.sprung_mass * s.roll_arm
        + (0..4)
            .map(|i| unsprung[i] * (radius[i] - s.roll_axis_height))
            .sum::<f64>();
    // φ = c + d φ: the gravity term m g h φ adds to the elastic moment.
    let solve = |elastic: f64| {
        let a = [0, 1].map(|i| 1.0 / suspension[i] + 1.0 / tyres[i]);
        let b = [0, 1].map(|i| geometric[i] / tyres[i]);
        let front = (a[1] * elastic + b[1] - b[0]) / (a[0] + a[1]);
        a[0] * front + b[0]
    };
    let c = solve(total - geometric[0] - geometric[1]);
    let d = solve(lever * G) - solve(0.0);
    c / (1.0 - d)
}

pub(super) fn bicycle() -> Section {
    let mut p = logan::linear_handling();
    p.roll_arm = 0.0;
    let mut rows = Vec::new();
    for u in [15.0, 22.2, 35.0] {
        let Some(sys) = system(&p, u) else { continue };
        let (a11, a12, a21, a22) = (sys.a[(0, 0)], sys.a[(0, 1)], sys.a[(1, 0)], sys.a[(1, 1)]);
        let det = a11 * a22 - a12 * a21;
        let (wn, zeta) = (det.sqrt(), -(a11 + a22) / (2.0 * det.sqrt()));
        let (wn_oracle, zeta_oracle) = p.bicycle_modes(u);
        let e = ((wn / wn_oracle - 1.0).abs()).max((zeta / zeta_oracle - 1.0).abs());
        rows.push(row(
            &format!(
                "{:.0} km/h: ω_n {:.3} Hz, ζ {:.3}",
                u * 3.6,
                wn / (2.0 * std::f64::consts::PI),
                zeta
            ),
            format!("{:.1e}", e),
            "≤ 0.1 %",
            e < 1e-3,
        ));
    }
    Section { title: "Linear 3-DOF module vs the 2-DOF bicycle", text: "The seed's linear yaw–roll module (Appendix 4) with its roll terms zero reproduces the bicycle model's natural frequency and damping (docs/model.md §4).".into(), rows, plots: &[] }
}

pub(super) fn tyre(dir: &Path) -> Result<Section> {
    let t = kingpin::fmu::default_vehicle().tyres[0];
    let fz = t.nominal_load;
    let (mut lin, mut mf, mut worst) = (Vec::new(), Vec::new(), 0.0f64);
    for i in 0..=60 {
        let alpha = f64::from(i) * 0.002;
        lin.push((alpha.to_degrees(), t.force(TyreModel::Linear, alpha, fz)));
        mf.push((
            alpha.to_degrees(),
            t.force(TyreModel::MagicFormula, alpha, fz),
        ));
        if i > 0 && alpha <= 0.002 {
            worst = worst.max(
                (t.force(TyreModel::MagicFormula, alpha, fz)
                    / t.force(TyreModel::Linear, alpha, fz)
                    - 1.0)
                    .abs(),
            );
        }
    }
    line_chart(
        &dir.join("tyre.svg"),
        &axes(
            "Front tyre lateral force at the static load",
            "slip angle [deg]",
            "lateral force [N]",
        ),
        &[
            line("linear (load-sensitive stiffness, friction-limited)", lin),
            line("Magic Formula", mf),
        ],
    )?;
    Ok(Section {
        title: "Tyre: Magic Formula vs linear at small slip",
        text: format!(
            "Per-tyre cornering stiffness {:.0} N/rad at F_z = {fz:.0} N; Magic Formula with B C D equal to it.",
            t.cornering_stiffness
        ),
        rows: vec![row(
            "MF / linear − 1 at α ≤ 0.002 rad",
            format!("{:.2} %", worst * 100.0),
            "within 1 %",
            worst < 0.01,
        )],
        plots: &["tyre.svg"],
    })
}
