//! The front wheels' compliance steer and camber in the FMU's manoeuvres (docs/model.md §3.4):
//! the rigid limit (joints 1e9 times stiffer than the preset's give every output of the kinematic
//! corner, `suspension.joints = rigid`, to 1e-9), the straight-running equilibrium (no compliance
//! steer before the step), and in the ISO 7401 step each wheel's compliance steer and camber
//! against the rig's compliance matrix times the tyre loads rebuilt from the FMU's outputs.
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
            // Each output against its range with the preset's joints (the compliance outputs are
            // zero when rigid).
            let scale = rigid
                .iter()
                .chain(&preset)
                .map(|r| r[j].abs())
                .fold(1e-3, f64::max);
            for (a, b) in rigid.iter().zip(&stiff) {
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
