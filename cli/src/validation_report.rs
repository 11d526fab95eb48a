//! `kingpin validation-report`: runs the model against its independent oracles (docs/model.md) and writes a
//! Markdown page with the figures and SVG plots of model vs oracle, so a user can see why to trust the
//! model without reading the tests. Uses the current default (Logan) parameters.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use kingpin::model::corner::Corner;
use kingpin::model::kingpin::{cross, dot, turned_contact_height};
use kingpin::model::linear_handling::{G, system};
use kingpin::model::logan;
use kingpin::model::macpherson::{
    CornerDynamics, MacphersonGeometry, TieRodPoints, from_hardpoints_by_vectors,
};
use kingpin::model::quarter_car::{QuarterCar, rk4 as quarter_rk4};
use kingpin::model::road::{N0, RoadProfile, class_psd, stationary_variance};
use kingpin::model::tyre::TyreModel;
use kingpin::model::vehicle::{self, Aux, Inputs, STATES, SteerInput, VehicleParams};
use kingpin_oracle::{Hardpoints, Reference, front_roll_centre};
use metrics::analysis::{band_psd, crossing_frequency};
use nalgebra::SVector;

use crate::plot::{Axes, Series, Style, line_chart, panels};

/// One comparison: what it checks, its figures, and whether each meets its target.
struct Section {
    title: &'static str,
    text: String,
    rows: Vec<(String, String, String, bool)>,
    plots: &'static [&'static str],
}

fn row(what: &str, value: String, target: &str, pass: bool) -> (String, String, String, bool) {
    (what.to_string(), value, target.to_string(), pass)
}

fn line(name: &str, points: Vec<(f64, f64)>) -> Series {
    Series {
        name: name.into(),
        points,
        style: Style::Line,
    }
}

fn dots(name: &str, points: Vec<(f64, f64)>) -> Series {
    Series {
        name: name.into(),
        points,
        style: Style::Points,
    }
}

fn axes<'a>(title: &'a str, x: &'a str, y: &'a str) -> Axes<'a> {
    Axes {
        title,
        x,
        y,
        log_x: false,
        log_y: false,
    }
}

/// Hurel et al. (2013) hardpoints, docs/model.md §1.
const HUREL: [[f64; 2]; 4] = [
    [0.0, 0.0],
    [0.2490, -0.0608],
    [0.1074, 0.5825],
    [0.3721, 0.0275],
];

fn macpherson(dir: &Path) -> Result<Section> {
    let [o, w, f, c] = HUREL;
    let g = MacphersonGeometry::from_hardpoints(o, w, f, c, 0.29);
    let corner = Corner::new(&g.points(&TieRodPoints::parallel_to_the_arm()), 0.0, 0.0)
        .map_err(|e| anyhow::anyhow!("Hurel's corner: {e}"))?;
    let (mut err_len, mut err_cam, mut err_travel) = (0.0f64, 0.0f64, 0.0f64);
    let (mut closed, mut vectors) = (Vec::new(), Vec::new());
    let k0 = corner.solve(0.0, 0.0);
    for i in -40..=40 {
        let om = f64::from(i) * 0.005;
        let k = corner.solve(om, 0.0);
        let (len, centre, camber) = from_hardpoints_by_vectors(o, w, f, c, om);
        err_len = err_len.max((k.strut_length - len).abs());
        err_cam = err_cam.max((k.camber() - camber).abs());
        err_travel = err_travel.max((k.wheel_centre[2] - centre[1]).abs());
        let travel = (k.wheel_centre[2] - k0.wheel_centre[2]) * 1000.0;
        closed.push((travel, k.camber().to_degrees()));
        if i % 5 == 0 {
            vectors.push(((centre[1] - c[1]) * 1000.0, camber.to_degrees()));
        }
    }
    line_chart(
        &dir.join("macpherson_camber.svg"),
        &axes(
            "Macpherson camber change vs wheel travel (Hurel hardpoints)",
            "wheel-centre travel [mm]",
            "camber change [deg]",
        ),
        &[
            line("3-D mechanism (seed eqs 24-29, knuckle rigid)", closed),
            dots("direct vector computation", vectors),
        ],
    )?;
    Ok(Section {
        title: "Macpherson kinematics",
        text: format!(
            "The 3-D corner's closed-form kinematics from the seed's symbols, with a tie rod parallel to the arm (so the wheel does not steer), (λ_A = {:.4} m, λ_B = {:.4} m, Φ = {:.2}°, Ω0 = {:.2}°) against a direct vector computation from the Hurel et al. hardpoints, for arm rotations of ±0.2 rad. Static strut length {:.4} m, dz_C/dΩ = {:.3} m/rad, motion ratio {:.3} (docs/model.md §1: 0.6587 m, 0.270 m/rad, 0.852).",
            g.lambda_a,
            g.lambda_b,
            g.phi.to_degrees(),
            g.omega0.to_degrees(),
            k0.strut_length,
            k0.velocity(k0.wheel_centre)[2],
            CornerDynamics::motion_ratio(&k0)
        ),
        rows: vec![
            row(
                "strut length, max difference",
                format!("{err_len:.1e} m"),
                "≤ 1e-9 m",
                err_len <= 1e-9,
            ),
            row(
                "wheel travel, max difference",
                format!("{err_travel:.1e} m"),
                "≤ 1e-9 m",
                err_travel <= 1e-9,
            ),
            row(
                "camber, max difference",
                format!("{err_cam:.1e} rad"),
                "≤ 1e-9 rad",
                err_cam <= 1e-9,
            ),
        ],
        plots: &["macpherson_camber.svg"],
    })
}

fn quarter_car(damped: bool) -> Result<QuarterCar> {
    Ok(QuarterCar::front_of(
        &kingpin::fmu::default_vehicle(),
        damped,
    )?)
}

fn energy(dir: &Path) -> Result<Section> {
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

fn frequencies() -> Result<Section> {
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

fn kingpin_axis(dir: &Path) -> Result<Section> {
    let p = kingpin::fmu::default_vehicle();
    let s = p.statics()?;
    let rest = *s.rest();
    let a = rest[0].axis_angles();
    let corner = s.front_dynamics(0).corner;
    let (u, e0) = (rest[0].axis, rest[0].spin);
    let across = [0, 1, 2].map(|j| e0[j] - u[j] * dot(u, e0));
    let lock = p.steering.lock();
    let load = p.front_static_load();
    let mut worst = 0.0f64;
    let (mut lift, mut moment) = (Vec::new(), Vec::new());
    for i in -40..=40 {
        let theta = lock * f64::from(i) / 40.0;
        let k = [0, 1].map(|j| s.front_wheel(j, 0.0, theta));
        // The arm held, the knuckle turns about the fixed axis: δ from the spin axis.
        let delta = dot(u, cross(e0, k[0].spin)).atan2(dot(across, k[0].spin));
        let turned = k[0].carry(rest[0].contact, corner.points())[2] - rest[0].contact[2];
        worst = worst.max((turned - turned_contact_height(&a, delta)).abs());
        let rise = -(k[0].contact[2] - rest[0].contact[2] + k[1].contact[2] - rest[1].contact[2]);
        let deg = theta.to_degrees();
        lift.push((deg, rise / 2.0 * 1000.0));
        // The static loads' virtual work per radian of steering-wheel angle (the rack moves the
        // right corner's inner joint by −s in its mirrored frame).
        let work: f64 = [1.0, -1.0]
            .iter()
            .zip(&k)
            .map(|(side, k)| side * s.rack * load * k.rack_velocity(k.contact)[2])
            .sum();
        moment.push((deg, work));
    }
    line_chart(
        &dir.join("kingpin_lift.svg"),
        &axes(
            "Front-axle lift from the steering axes, body held (Logan defaults)",
            "steering-wheel angle [deg]",
            "lift [mm]",
        ),
        &[line(
            "axle lift (lowest point of the turned wheels)",
            lift.clone(),
        )],
    )?;
    line_chart(
        &dir.join("kingpin_moment.svg"),
        &axes(
            "Weight-returning torque at the steering wheel, static loads",
            "steering-wheel angle [deg]",
            "torque [N m]",
        ),
        &[line("F_z ∂z_P/∂θ, left + right", moment.clone())],
    )?;
    let rises = lift
        .iter()
        .filter(|(d, _)| *d != 0.0)
        .all(|(_, l)| *l > 0.0);
    let returns = moment.iter().all(|(d, m)| *d == 0.0 || m * d < 0.0);
    Ok(Section {
        title: "Steering axis (kingpin) geometry",
        text: format!(
            "The steering axis is the line from the lower ball joint W to the strut top mount F. At the design position the default hardpoints give KPI {:.2}°, caster {:.2}°, caster trail {:.1} mm, scrub radius {:.1} mm, R_w {:.3} m. The height of the turned contact point from the re-derived closed form (docs/model.md §3; the seed's eqs 40–45 have typos) against the corner's mechanism turning the knuckle with the rack, arm held; plots: the lift and the weight-returning torque for both front wheels steered by the linkage, lock to lock.",
            a.inclination.to_degrees(),
            a.caster.to_degrees(),
            a.caster_trail * 1000.0,
            a.scrub_radius * 1000.0,
            corner.points().wheel_radius
        ),
        rows: vec![
            row(
                "closed form vs mechanism, max difference lock to lock",
                format!("{worst:.1e} m"),
                "≤ 1e-9 m",
                worst <= 1e-9,
            ),
            row(
                "the axle rises when steered either way",
                rises.to_string(),
                "true",
                rises,
            ),
            row(
                "the weight moment returns the wheels towards centre",
                returns.to_string(),
                "true",
                returns,
            ),
        ],
        plots: &["kingpin_lift.svg", "kingpin_moment.svg"],
    })
}

/// One kinematic reading of the model and of the vector computation: inclination, caster, camber
/// (deg), scrub, trail, track change, roll-centre height (mm).
type Reading = ([f64; 3], [f64; 4]);

fn kinematics(dir: &Path) -> Result<Section> {
    let p = kingpin::fmu::default_vehicle();
    let s = p.statics()?;
    let reference = [(0, 1.0), (1, -1.0)]
        .map(|(i, side)| Reference::new(&Hardpoints::of_front_corner(&p.front[i], side)));
    let h = &reference[0];
    let (model_rest, vector_rest) = (s.rest()[0], h.at(0.0, 0.0));
    let reading = |left: f64, right: f64| -> (Reading, Reading) {
        let (kl, kr) = (s.front_wheel(0, left, 0.0), s.front_wheel(1, right, 0.0));
        let a = kl.axis_angles();
        let model = (
            [a.inclination, a.caster, kl.camber() - model_rest.camber()].map(f64::to_degrees),
            [
                a.scrub_radius,
                a.caster_trail,
                kl.contact[1] - model_rest.contact[1],
                s.front_roll_centre(&[kl, kr]),
            ]
            .map(|v| v * 1000.0),
        );
        let (r, rr) = (h.at(left, 0.0), reference[1].at(right, 0.0));
        let vectors = (
            [r.inclination, r.caster, r.camber - vector_rest.camber].map(f64::to_degrees),
            [
                r.scrub_radius,
                r.caster_trail,
                r.contact[1] - vector_rest.contact[1],
                front_roll_centre(&r, &rr),
            ]
            .map(|v| v * 1000.0),
        );
        (model, vectors)
    };
    let mut worst = [0.0f64; 2];
    let mut curves: Vec<(f64, Reading, Reading)> = Vec::new();
    let mut roll_curves: Vec<(f64, Reading, Reading)> = Vec::new();
    for mm in -80..=80 {
        let omega = h.arm_for_travel(f64::from(mm) * 1e-3);
        let (m, v) = reading(omega, omega);
        curves.push((f64::from(mm), m, v));
    }
    let half = p.track_front() / 2.0;
    for tenth in -40..=40 {
        let deg = f64::from(tenth) / 10.0;
        let rise = half * deg.to_radians().tan();
        let (left, right) = (
            h.arm_for_contact_travel(rise),
            h.arm_for_contact_travel(-rise),
        );
        let (m, v) = reading(left, right);
        roll_curves.push((deg, m, v));
    }
    for (_, m, v) in curves.iter().chain(&roll_curves) {
        for i in 0..3 {
            worst[0] = worst[0].max((m.0[i] - v.0[i]).to_radians().abs());
        }
        for i in 0..4 {
            worst[1] = worst[1].max(((m.1[i] - v.1[i]) / 1000.0).abs());
        }
    }
    let angle_names = ["kingpin inclination", "caster", "camber change"];
    let length_names = [
        "scrub radius",
        "caster trail",
        "track change (contact point, outboard)",
        "front roll-centre height",
    ];
    let series = |data: &[(f64, Reading, Reading)], angles: bool| -> Vec<Series> {
        let n = if angles { 3 } else { 4 };
        let mut out = Vec::new();
        for i in 0..n {
            let pick = |r: &Reading| if angles { r.0[i] } else { r.1[i] };
            let name = if angles {
                angle_names[i]
            } else {
                length_names[i]
            };
            out.push(line(
                name,
                data.iter().map(|(x, m, _)| (*x, pick(m))).collect(),
            ));
            out.push(dots(
                &format!("{name}, vector computation"),
                data.iter()
                    .step_by(10)
                    .map(|(x, _, v)| (*x, pick(v)))
                    .collect(),
            ));
        }
        out
    };
    let (ta, tl, ra, rl) = (
        series(&curves, true),
        series(&curves, false),
        series(&roll_curves, true),
        series(&roll_curves, false),
    );
    let travel_angles = axes(
        "Front-left angles against wheel-centre travel (both wheels)",
        "wheel-centre travel [mm]",
        "angle [deg]",
    );
    let travel_lengths = axes(
        "Front-left offsets and the roll centre against wheel-centre travel",
        "wheel-centre travel [mm]",
        "length [mm]",
    );
    let roll_angles = axes(
        "Front-left angles against body roll (left side up)",
        "body roll [deg]",
        "angle [deg]",
    );
    let roll_lengths = axes(
        "Front-left offsets and the roll centre against body roll",
        "body roll [deg]",
        "length [mm]",
    );
    panels(
        &dir.join("kinematics_travel.svg"),
        &[(&travel_angles, &ta), (&travel_lengths, &tl)],
        (760, 440),
    )?;
    panels(
        &dir.join("kinematics_roll.svg"),
        &[(&roll_angles, &ra), (&roll_lengths, &rl)],
        (760, 440),
    )?;
    let at = |data: &[(f64, Reading, Reading)], x: f64| {
        data.iter()
            .find(|(v, _, _)| *v == x)
            .map_or(([f64::NAN; 3], [f64::NAN; 4]), |(_, m, _)| *m)
    };
    let (up, down) = (at(&curves, 80.0), at(&curves, -80.0));
    Ok(Section {
        title: "Suspension kinematics against travel and roll",
        text: format!(
            "The curves a suspension engineer reads, from the model's closed forms (lines) and from an independent numerical solution of the 3-D corner's constraint equations (dots; `kingpin_oracle`: the knuckle placed by Gauss–Newton on its joints' residuals, continued from the design position; leans, bisection and least-squares line intersections): both front wheels through ±80 mm of wheel-centre travel, and the body through ±4° of roll (contact points ±(t/2) tan φ against the body). Static front roll centre {:.0} mm, rear (twist beam) {:.0} mm, sprung CG {:.0} mm above the roll axis. Over +80 / −80 mm: inclination {:.2}° / {:.2}°, scrub {:.1} / {:.1} mm, caster {:.2}° / {:.2}°, roll centre {:.0} / {:.0} mm.",
            s.roll_centres[0] * 1000.0,
            s.roll_centres[1] * 1000.0,
            s.roll_arm * 1000.0,
            up.0[0],
            down.0[0],
            up.1[0],
            down.1[0],
            up.0[1],
            down.0[1],
            up.1[3],
            down.1[3],
        ),
        rows: vec![
            row(
                "inclination, caster, camber: max difference",
                format!("{:.1e} rad", worst[0]),
                "≤ 1e-9 rad",
                worst[0] <= 1e-9,
            ),
            row(
                "scrub, trail, track change, roll-centre height: max difference",
                format!("{:.1e} m", worst[1]),
                "≤ 1e-9 m",
                worst[1] <= 1e-9,
            ),
        ],
        plots: &["kinematics_travel.svg", "kinematics_roll.svg"],
    })
}

fn road(dir: &Path) -> Result<Section> {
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

fn settle(p: &VehicleParams, u: f64, steer: f64) -> Result<(SVector<f64, STATES>, Aux)> {
    let inputs = Inputs {
        speed: u,
        road: [0.0; 4],
        road_rate: [0.0; 4],
        steer: SteerInput::Angle(steer, 0.0),
        measuring: true,
    };
    Ok(vehicle::settle(p, &p.statics()?, &inputs, 12.0))
}

fn handling(dir: &Path) -> Result<Section> {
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

fn bicycle() -> Section {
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

fn tyre(dir: &Path) -> Result<Section> {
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

/// Run every comparison and write `report.md` and the SVGs into `dir`.
pub fn run(dir: &Path) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}", dir.display()))?;
    let sections = vec![
        macpherson(dir)?,
        energy(dir)?,
        frequencies()?,
        kingpin_axis(dir)?,
        kinematics(dir)?,
        road(dir)?,
        handling(dir)?,
        bicycle(),
        tyre(dir)?,
    ];
    let mut md = String::from(
        "# kingpin model validation\n\nGenerated by `kingpin validation-report` (re-run it with `scripts/validation-report`) from the default Renault Logan I parameters. Each section compares the model with something independent of it: a closed form, a second computation, or a standard. The same comparisons run as tests (`tests/coupled_model.rs`, `src/model/*`).\n\n",
    );
    let (mut passed, mut total) = (0, 0);
    for s in &sections {
        let _ = write!(
            md,
            "## {}\n\n{}\n\n| check | result | target | |\n|---|---|---|---|\n",
            s.title, s.text
        );
        for (what, value, target, pass) in &s.rows {
            total += 1;
            passed += usize::from(*pass);
            let _ = writeln!(
                md,
                "| {what} | {value} | {target} | {} |",
                if *pass { "pass" } else { "**FAIL**" }
            );
        }
        for plot in s.plots {
            let _ = write!(md, "\n![{}]({plot})\n", s.title);
        }
        md.push('\n');
    }
    let _ = writeln!(md, "**{passed} of {total} checks pass.**");
    std::fs::write(dir.join("report.md"), md)
        .with_context(|| format!("{}", dir.join("report.md").display()))?;
    say!(
        "wrote {} ({passed} of {total} checks pass)",
        dir.join("report.md").display()
    )?;
    if passed != total {
        anyhow::bail!("{} validation checks failed", total - passed);
    }
    Ok(())
}
