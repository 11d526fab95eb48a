//! Tests of the axle's compliant joints and equilibrium ([`super::Axle`]): a rigid axle unmoved
//! by any load, each joint's force against its energy's gradient, rates refused by name, opposed
//! and in-phase loads against the axle's symmetry, the linearisation against the equilibrium's
//! response to small loads.
use super::*;
use crate::fmu::default_vehicle;

fn axle(joints: Joints, rack_rate: f64) -> Axle {
    let p = default_vehicle();
    let s = p.statics().unwrap_or_else(|e| panic!("{e:?}"));
    let corners = [0, 1].map(|i| {
        let d = s.front_dynamics(i);
        RigCorner {
            corner: d.corner,
            joints,
            spring: (d.strut_stiffness, d.free_length()),
        }
    });
    Axle::new(corners, rack_rate).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_rigid_axle_does_not_move_under_any_load() {
    let rigid = axle(Joints::RIGID, f64::INFINITY);
    let load = Loads {
        contact: [2000.0, -3000.0, 4000.0],
        wheel_centre: [1500.0, 0.0, 0.0],
        moment: [10.0, 20.0, -100.0],
    };
    let (corners, rack) = rigid.solve([load; 2]).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(rack, 0.0);
    for (c, r) in corners.iter().zip(&rigid.corners) {
        let k = r.corner.solve(0.0, 0.0);
        for i in 0..3 {
            assert!(c.deflection.iter().all(|d| d[i].abs() < 1e-15));
            assert!((c.wheel_centre[i] - k.wheel_centre[i]).abs() < 1e-12);
            assert!((c.spin[i] - k.spin[i]).abs() < 1e-12);
            assert!((c.contact[i] - k.contact[i]).abs() < 1e-12);
        }
    }
}

#[test]
fn a_joints_force_is_minus_the_gradient_of_its_energy() {
    let b = Bushing {
        radial: 3.0e6,
        axial: 0.7e6,
    };
    let axis = unit([0.9, 0.3, -0.2]);
    let delta = [1.2e-3, -0.4e-3, 0.7e-3];
    let force = b.force(delta, axis);
    for i in 0..3 {
        let h = 1e-7;
        let (mut up, mut down) = (delta, delta);
        up[i] += h;
        down[i] -= h;
        let slope =
            (b.energy_if_compliant(up, axis) - b.energy_if_compliant(down, axis)) / (2.0 * h);
        assert!((force[i] + slope).abs() < 1e-6 * force[i].abs().max(1.0));
    }
}

#[test]
fn rates_that_are_not_allowed_are_refused_by_name() {
    let ok = Bushing {
        radial: 1e6,
        axial: 1e6,
    };
    assert!(ok.check("x").is_ok() && Bushing::RIGID.check("x").is_ok());
    for (radial, axial, says) in [
        (-1.0, 1e6, "suspension.fl.lca_rear_bushing.radial_rate = -1"),
        (
            1e6,
            f64::NAN,
            "suspension.fl.lca_rear_bushing.axial_rate = NaN",
        ),
        (0.0, 1e6, "suspension.fl.lca_rear_bushing.radial_rate = 0"),
        (f64::INFINITY, 1e6, "rigid in both"),
    ] {
        let joints = Joints {
            lca_rear: Bushing { radial, axial },
            ..Joints::RIGID
        };
        let e = joints.check("suspension.fl").err().unwrap_or_default();
        assert!(e.contains(says), "{e}");
    }
    let e = Axle::new(axle(Joints::RIGID, 1e7).corners, 0.0).err();
    assert!(e.is_some_and(|e| e.contains("steering.rack_mount_rate = 0")));
}

#[test]
fn opposed_loads_leave_the_rack_and_mirror_the_corners_in_phase_ones_move_it() {
    let compliant = Joints {
        lca_front: Bushing {
            radial: 6e6,
            axial: 1e6,
        },
        lca_rear: Bushing {
            radial: 2e6,
            axial: 0.5e6,
        },
        top_mount: Bushing {
            radial: 2e6,
            axial: 1e6,
        },
    };
    let a = axle(compliant, 5e6);
    let mut outboard = Loads::default();
    outboard.contact[1] = 2000.0;
    let (corners, rack) = a.solve([outboard; 2]).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        rack.abs() < 1e-9,
        "opposed loads leave the rack where it is: {rack}"
    );
    for j in 0..3 {
        for k in 0..3 {
            let (l, r) = (corners[0].deflection[j][k], corners[1].deflection[j][k]);
            assert!((l - r).abs() < 1e-9, "joint {j} axis {k}: {l} against {r}");
        }
    }
    // The same force to the left on both: the right corner's is inboard in its own frame.
    let mut inboard = outboard;
    inboard.contact[1] = -2000.0;
    let (_, rack) = a
        .solve([outboard, inboard])
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(rack.abs() > 1e-6, "in-phase loads pull the rack: {rack}");
}

#[test]
fn the_linearised_axle_is_the_equilibriums_response_to_small_loads() {
    let p = default_vehicle();
    let joints = p.front[0].joints;
    let a = axle(joints, p.steering.rack_mount_rate);
    let s = p.statics().unwrap_or_else(|e| panic!("{e:?}"));
    let statics = [0, 1].map(|i| Loads {
        contact: s.front_dynamics(i).static_force,
        ..Loads::default()
    });
    let linear = a.linearised(statics).unwrap_or_else(|e| panic!("{e}"));
    let readings = |loads: [Loads; 2]| -> Vec<f64> {
        let (c, _) = a.solve(loads).unwrap_or_else(|e| panic!("{e}"));
        c.iter()
            .flat_map(|c| {
                [
                    crate::model::corner::heading(c.spin),
                    -libm::asin(c.spin[2]),
                    c.wheel_centre[0],
                    c.wheel_centre[1],
                    c.wheel_centre[2],
                ]
            })
            .collect()
    };
    // Each load of each corner in turn, ±200 N (±20 N m): the secant of the equilibrium against
    // the matrix's column, every reading within 1e-3 of the column's largest.
    for column in 0..LOADS {
        let (corner, within) = (column / 9, column % 9);
        let size = if (3..6).contains(&within) {
            20.0
        } else {
            200.0
        };
        let moved = |f: f64| {
            let mut l = statics;
            let target = match within / 3 {
                0 => &mut l[corner].contact,
                1 => &mut l[corner].moment,
                _ => &mut l[corner].wheel_centre,
            };
            target[within % 3] += f;
            readings(l)
        };
        let (up, down) = (moved(size), moved(-size));
        let scale = (0..READINGS)
            .map(|r| linear.matrix[(r, column)].abs())
            .fold(0.0, f64::max);
        for r in 0..READINGS {
            let secant = (up[r] - down[r]) / (2.0 * size);
            let m = linear.matrix[(r, column)];
            assert!(
                (secant - m).abs() <= 1e-3 * scale,
                "load {column}, reading {r}: equilibrium {secant:e}, matrix {m:e}"
            );
        }
    }
}
