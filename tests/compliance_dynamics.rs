//! The front wheels' compliance steer and camber in the FMU's manoeuvres (docs/model.md §3.4):
//! the rigid limit (joints 1e9 times stiffer than the preset's give every output of the kinematic
//! corner, `suspension.joints = rigid`, to 1e-9), the straight-running equilibrium (no compliance
//! steer before the step), and in the ISO 7401 step each wheel's compliance steer and camber
//! against the rig's compliance matrix times the tyre loads rebuilt from the FMU's outputs, and the
//! joints' deflections and forces and the wheel centres' compliant movement against the rig's
//! nonlinear equilibrium under those loads.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use kingpin::fmu::variables::manoeuvre;

mod common;

/// Every joint's rate of the preset, by name.
fn rates() -> Vec<&'static str> {
    let mut names = vec!["steering.rack_mount_rate"];
    for corner in ["fl", "fr"] {
        for joint in ["lca_front_bushing", "lca_rear_bushing", "top_mount_bushing"] {
            for axis in ["radial_rate", "axial_rate"] {
                names.push(Box::leak(
                    format!("suspension.{corner}.{joint}.{axis}").into_boxed_str(),
                ));
            }
        }
    }
    names
}

/// Every Real output of manoeuvre `m` for 6 s at 10 ms steps, with the joints' rates scaled by
/// `scale`, or with `suspension.joints = rigid` when it is `None`.
fn outputs(m: i32, scale: Option<f64>) -> (Vec<String>, Vec<Vec<f64>>) {
    let fmu = common::load();
    let preset = kingpin::fmu::model_info();
    let start = |name: &str| {
        preset
            .variables
            .iter()
            .find(|v| v.name == name)
            .and_then(|v| match v.kind {
                fmi::variables::Kind::Real { start, .. } => start,
                _ => None,
            })
            .unwrap()
    };
    let mut inst = fmu.instantiate("compliance", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    for name in rates() {
        inst.set_real_by_name(name, start(name) * scale.unwrap_or(1.0))
            .unwrap();
    }
    let joints = if scale.is_some() {
        kingpin::fmu::variables::joints::COMPLIANT
    } else {
        kingpin::fmu::variables::joints::RIGID
    };
    for (name, value) in [("suspension.joints", joints), ("manoeuvre", m)] {
        let (vr, _) = inst.lookup(name).unwrap();
        inst.set_integer(&[vr], &[value]).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let names: Vec<String> = preset
        .variables
        .iter()
        .filter(|v| v.causality == fmi::variables::Causality::Output)
        .filter(|v| matches!(v.kind, fmi::variables::Kind::Real { .. }))
        .map(|v| v.name.clone())
        .collect();
    let vrs: Vec<u32> = names.iter().map(|n| inst.lookup(n).unwrap().0).collect();
    (names, common::run(&mut inst, &vrs, 0.0, 0.01, 600))
}

#[test]
fn stiff_joints_give_the_kinematic_corner_to_1e_9() {
    for m in [
        manoeuvre::ISO7401_STEP,
        manoeuvre::ISO3888_1_DOUBLE_LANE_CHANGE,
    ] {
        let (names, rigid) = outputs(m, None);
        let (_, stiff) = outputs(m, Some(1e9));
        let (_, preset) = outputs(m, Some(1.0));
        let mut moved = 0.0f64;
        for (j, name) in names.iter().enumerate() {
            // The joints' forces are not compared: stiff joints carry the mechanism's reactions
            // (whose split between the arm's two bushings along its pivot line is statically
            // indeterminate, so set by their rates), the rigid corner resolves none and reads 0.
            if name.contains("_bushing.force_") || name == "steering.rack_mount.force" {
                continue;
            }
            // Each output against its range with the preset's joints (the compliance outputs are
            // zero when rigid).
            let scale = rigid
                .iter()
                .chain(&preset)
                .map(|r| r[j].abs())
                .fold(1e-3, f64::max);
            // A joint 1e9 times stiffer deflects about 1e9 times less than the preset's (the
            // loads' geometric stiffness does not scale): within 1.2e-9 of its range, against the
            // rigid corner's 0.
            let deflection =
                name.contains("_bushing.deflection_") || name.ends_with("mount.deflection");
            let scale = if deflection { 1.2 * scale } else { scale };
            // A running peak is read at the integration's step ends, so on the way up it is a
            // staircase whose edges are the steps' ends; those move by about 1e-9 s when the
            // right-hand side moves by 1e-10 (the error estimate, a difference of stages, magnifies
            // it by about 1/tolerance), and the staircase by up to 2.4e-9 of its range. The
            // run's peak, the metric, is its last value.
            let compared = if name.starts_with("dlc.peak_") {
                rigid.len() - 1
            } else {
                0
            };
            for (a, b) in rigid.iter().zip(&stiff).skip(compared) {
                assert!(
                    (a[j] - b[j]).abs() <= 1e-9 * scale,
                    "manoeuvre {m}, {name}: rigid {} against joints 1e9 times stiffer {}",
                    a[j],
                    b[j]
                );
            }
            if name == "handling.yaw_rate" {
                moved = rigid
                    .iter()
                    .zip(&preset)
                    .map(|(a, b)| (a[j] - b[j]).abs() / scale)
                    .fold(0.0, f64::max);
            }
        }
        // The preset's compliance is felt: more than rounding.
        assert!(
            moved > 1e-5,
            "manoeuvre {m}: yaw rate moved by {moved} of its peak"
        );
    }
}

#[test]
fn the_step_steers_the_wheels_as_the_rigs_compliance_matrix_says_and_straight_running_does_not() {
    let (names, rows) = outputs(manoeuvre::ISO7401_STEP, Some(1.0));
    let col = |n: &str| names.iter().position(|m| m == n).unwrap();
    let p = kingpin::fmu::default_vehicle();
    // Before the step (its ramp starts after 0.4 s): straight running, no compliance steer.
    for r in &rows[..40] {
        for w in ["fl", "fr"] {
            let c = r[col(&format!("suspension.{w}.compliance_steer"))];
            assert!(c.abs() < 1e-12, "{w}: {c}");
        }
    }
    // At every point of the turn, each wheel's compliance steer and camber are the rig's
    // compliance matrix (vehicle axes, about the static loads) times the change of the tyres'
    // loads from straight running, rebuilt from the FMU's outputs: the force at each contact point
    // (the tyre's longitudinal drive less rolling resistance and lateral force, turned by the
    // road-wheel angle, and its load) and the aligning moment −t_p F_y.
    let matrix = kingpin::model::compliance_rig::matrix(&p).unwrap();
    let loads = |r: &[f64]| -> Vec<f64> {
        let fz: Vec<f64> = ["fl", "fr", "rl", "rr"]
            .iter()
            .map(|w| r[col(&format!("tyre.{w}.vertical_force"))])
            .collect();
        let drive = p.rolling_resistance * fz.iter().sum::<f64>() / 2.0;
        let mut l = vec![0.0; 18];
        for (i, w) in ["fl", "fr"].iter().enumerate() {
            let delta = r[col(&format!("steering.road_wheel_angle_{w}"))];
            let fy = r[col(&format!("tyre.{w}.lateral_force"))];
            let fx = drive - p.rolling_resistance * fz[i];
            let (s, c) = delta.sin_cos();
            l[9 * i] = fx * c - fy * s;
            l[9 * i + 1] = fx * s + fy * c;
            l[9 * i + 2] = fz[i];
            l[9 * i + 5] = -p.pneumatic_trail * fy;
        }
        l
    };
    let rest = loads(&rows[0]);
    let mut checked = 0;
    for r in &rows[100..] {
        let change: Vec<f64> = loads(r).iter().zip(&rest).map(|(a, b)| a - b).collect();
        for (i, w) in ["fl", "fr"].iter().enumerate() {
            for (reading, name) in [(0, "compliance_steer"), (1, "compliance_camber")] {
                let row = 5 * i + reading;
                let expected: f64 = (0..18).map(|j| matrix[(row, j)] * change[j]).sum();
                let got = r[col(&format!("suspension.{w}.{name}"))];
                assert!(
                    (got - expected).abs() <= 0.01 * expected.abs() + 1e-9,
                    "{w} {name}: the FMU's {got:e} rad against the rig's matrix {expected:e}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked > 1000);
}

/// The joints' deflections and forces and the wheel centres' compliant movement that the FMU
/// reports through the ISO 7401 step, against the rig's nonlinear equilibrium
/// (`Axle::solve`, not the linearisation the FMU uses) under the tyre loads rebuilt from the FMU's
/// outputs: to 1 % of the full scale of each kind (the linearisation's error), and at straight
/// running to 1e-9.
#[test]
fn the_joints_deflect_and_load_as_the_rigs_equilibrium_under_the_tyres_loads() {
    use kingpin::model::compliance::{Loads, front_axle};
    let (names, rows) = outputs(manoeuvre::ISO7401_STEP, Some(1.0));
    let col = |n: &str| names.iter().position(|m| m == n).unwrap();
    let p = kingpin::fmu::default_vehicle();
    let s = p.statics().unwrap();
    let front = [*s.front_dynamics(0), *s.front_dynamics(1)];
    let joints = [p.front[0].joints, p.front[1].joints];
    let (axle, statics) = front_axle(&front, joints, p.steering.rack_mount_rate).unwrap();
    let mirror = |i: usize, v: [f64; 3]| if i == 0 { v } else { [v[0], -v[1], v[2]] };
    // The tyre loads on each knuckle in its corner frame, rebuilt from the outputs as the matrix
    // test rebuilds them (the right corner's frame mirrored in y).
    let loads = |r: &[f64]| -> [Loads; 2] {
        let fz: Vec<f64> = ["fl", "fr", "rl", "rr"]
            .iter()
            .map(|w| r[col(&format!("tyre.{w}.vertical_force"))])
            .collect();
        let drive = p.rolling_resistance * fz.iter().sum::<f64>() / 2.0;
        [0, 1].map(|i| {
            let w = ["fl", "fr"][i];
            // The tyre's force turned into the corner frame by the linkage's road-wheel angle: the
            // compliance steer's own turn of it is second order (§3.4).
            let delta = r[col(&format!("steering.road_wheel_angle_{w}"))]
                - r[col(&format!("suspension.{w}.compliance_steer"))];
            let fy = r[col(&format!("tyre.{w}.lateral_force"))];
            let fx = drive - p.rolling_resistance * fz[i];
            let (sn, c) = delta.sin_cos();
            let side = [1.0, -1.0][i];
            Loads {
                contact: mirror(i, [fx * c - fy * sn, fx * sn + fy * c, fz[i]]),
                wheel_centre: [0.0; 3],
                moment: [0.0, 0.0, -side * p.pneumatic_trail * fy],
            }
        })
    };
    // Straight running's rebuilt loads against the statics the rig takes: the same to rounding.
    let rest_loads = loads(&rows[0]);
    let (rest, rest_rack) = axle.solve(statics).unwrap();
    // (output names, rig value) of every reported part at the rig's equilibrium `e`.
    let parts = |e: &([kingpin::model::compliance::Deflected; 2], f64)| {
        let mut v = Vec::new();
        for (i, w) in ["fl", "fr"].iter().enumerate() {
            let centre = mirror(
                i,
                [0, 1, 2].map(|k| e.0[i].wheel_centre[k] - rest[i].wheel_centre[k]),
            );
            for (k, a) in ["x", "y", "z"].iter().enumerate() {
                v.push((
                    format!("suspension.{w}.compliance_wheel_centre_{a}"),
                    centre[k],
                ));
            }
            for (j, joint) in ["lca_front", "lca_rear", "top_mount"].iter().enumerate() {
                let d = mirror(i, e.0[i].deflection[j]);
                let f = mirror(i, e.0[i].force[j]);
                for (k, a) in ["x", "y", "z"].iter().enumerate() {
                    v.push((
                        format!("suspension.{w}.{joint}_bushing.deflection_{a}"),
                        d[k],
                    ));
                    // The rig's force is the joint's on the arm or strut; the output the body's.
                    v.push((format!("suspension.{w}.{joint}_bushing.force_{a}"), -f[k]));
                }
            }
        }
        v.push(("steering.rack_mount.deflection".into(), e.1));
        v.push((
            "steering.rack_mount.force".into(),
            p.steering.rack_mount_rate * e.1,
        ));
        v
    };
    let at_rest = parts(&(rest, rest_rack));
    for (i, l) in rest_loads.iter().enumerate() {
        for k in 0..3 {
            assert!(
                (l.contact[k] - statics[i].contact[k]).abs() < 1e-6 * statics[i].contact[2],
                "corner {i}: straight running's load {:?} against the statics' {:?}",
                l.contact,
                statics[i].contact
            );
        }
    }
    for (name, value) in &at_rest {
        let got = rows[0][col(name)];
        assert!(
            (got - value).abs() <= 1e-9 * value.abs().max(1e-3),
            "{name} at straight running: the FMU's {got:e} against the rig's {value:e}"
        );
    }
    // Each part against the rig at every 5th point of the turn, within 1 % of the full scale of its
    // kind (the largest change from straight running of any joint's deflection, of any joint's
    // force, of any wheel centre's movement): a component the turn hardly loads (a bushing's
    // axial deflection under a lateral force) is compared on the scale the rig reports it on.
    let kind = |name: &str| {
        if name.contains("deflection") {
            0
        } else if name.contains("force") {
            1
        } else {
            2
        }
    };
    type Parts = Vec<(String, f64)>;
    let turn: Vec<(&[f64], Parts)> = rows[100..]
        .iter()
        .step_by(5)
        .map(|r| (r.as_slice(), parts(&axle.solve(loads(r)).unwrap())))
        .collect();
    let mut largest = vec![0.0f64; at_rest.len()];
    let mut full_scale = [0.0f64; 3];
    for (_, rig) in &turn {
        for (n, ((name, value), (_, still))) in rig.iter().zip(&at_rest).enumerate() {
            largest[n] = largest[n].max((value - still).abs());
            full_scale[kind(name)] = full_scale[kind(name)].max(largest[n]);
        }
    }
    for (r, rig) in &turn {
        for (name, value) in rig {
            let got = r[col(name)];
            assert!(
                (got - value).abs() <= 0.01 * full_scale[kind(name)],
                "{name}: the FMU's {got:e} against the rig's equilibrium {value:e} \
                 (full scale {:e})",
                full_scale[kind(name)]
            );
        }
    }
    // The turn loads the joints: the lower arm's rear bushing (the softer) moves by more than
    // 0.1 mm, and the wheel centres by more than 0.05 mm laterally.
    for (n, (name, _)) in at_rest.iter().enumerate() {
        let least = if name.ends_with("lca_rear_bushing.deflection_y") {
            1e-4
        } else if name.ends_with("wheel_centre_y") {
            5e-5
        } else {
            continue;
        };
        assert!(largest[n] > least, "{name} moved by only {} m", largest[n]);
    }
}
