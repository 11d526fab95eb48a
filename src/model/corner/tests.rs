//! Tests of the 3-D Macpherson corner's closure ([`super::Corner::solve`]) on a general corner:
//! every joint kept, the rates and curvatures against central differences of the pose, the static
//! toe and camber at the design position, the tie rod's lever against the rack rate by virtual work,
//! a corner that cannot assemble refused with its reason, and two corners solved as a pair equal
//! to each solved alone.
use super::*;

/// A corner with nothing special: the arm axis inclined in side and plan view, the ball joint
/// off the strut's axis, caster, a steering arm behind the axis, static toe and camber.
fn general() -> (CornerPoints, f64, f64) {
    (
        CornerPoints {
            arm_front: [0.20, 0.35, 0.18],
            arm_rear: [-0.15, 0.37, 0.20],
            ball_joint: [0.0, 0.70, 0.13],
            strut_lower: [0.01, 0.62, 0.35],
            top_mount: [-0.03, 0.56, 0.80],
            tie_rod_outer: [-0.14, 0.66, 0.20],
            tie_rod_inner: [-0.16, 0.30, 0.22],
            wheel_centre: [0.01, 0.74, 0.29],
            wheel_radius: 0.29,
        },
        0.1f64.to_radians(),
        -0.5f64.to_radians(),
    )
}

fn solved() -> Corner {
    let (p, toe, camber) = general();
    Corner::new(&p, toe, camber).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_pose_keeps_every_joint() {
    let c = solved();
    let p = c.points;
    let length = |a: V3, b: V3| dot(sub(a, b), sub(a, b)).sqrt();
    for (omega, rack) in [(0.0, 0.0), (0.2, 0.03), (-0.15, -0.05)] {
        let pose = c.solve(omega, rack);
        assert!(pose.reached);
        // The ball joint stays on its circle about the arm axis.
        let arm = |x: V3| length(cross(c.arm_axis, sub(x, p.arm_rear)), [0.0; 3]);
        assert!((arm(pose.ball_joint) - arm(p.ball_joint)).abs() < 1e-12);
        // Knuckle distances are kept (rigid) and the top mount lies on the strut axis.
        for (a, b) in [
            (p.ball_joint, p.wheel_centre),
            (p.ball_joint, p.tie_rod_outer),
            (p.wheel_centre, p.tie_rod_outer),
        ] {
            let now = length(pose.carry(a, &p), pose.carry(b, &p));
            assert!((now - length(a, b)).abs() < 1e-12);
        }
        let lower = pose.carry(p.strut_lower, &p);
        let off = cross(sub(p.top_mount, lower), pose.strut_direction);
        assert!(dot(off, off).sqrt() < 1e-12, "top mount off the strut axis");
        assert!((length(pose.tie_rod_outer, pose.tie_rod_inner) - c.length2.sqrt()).abs() < 1e-12);
    }
}

/// The pair solve does each corner's operations two-wide: its poses are the corners' own, bit for
/// bit, with different hardpoints, toe and camber on the two sides, and past the tie rod's toggle
/// on one side only; and the pair's wheels turned on from them are each corner's solved afresh.
#[test]
fn two_corners_solved_as_a_pair_equal_each_solved_alone() {
    let left = solved();
    let (mut p, _, _) = general();
    p.ball_joint[1] += 0.012;
    p.top_mount[0] -= 0.02;
    p.tie_rod_inner[2] -= 0.015;
    let right = Corner::new(&p, -0.3f64.to_radians(), 0.8f64.to_radians())
        .unwrap_or_else(|e| panic!("{e}"));
    let pair = Corner::pair(&left, &right);
    // Debug prints each number in the shortest form that reads back to its bits.
    let bits = |k: &Pose| format!("{k:?}");
    for (omega, rack) in [
        ([0.0, 0.0], [0.0, 0.0]),
        ([0.2, -0.1], [0.03, -0.03]),
        ([-0.15, 0.05], [0.4, 0.0]),
    ] {
        let poses = pair.solve_pair(omega, rack).split();
        let alone = [
            left.solve(omega[0], rack[0]),
            right.solve(omega[1], rack[1]),
        ];
        assert_eq!(
            poses[0].reached,
            rack[0] < 0.3,
            "the left rod reaches at {rack:?}"
        );
        for i in 0..2 {
            assert_eq!(poses[i], alone[i], "corner {i} at {omega:?}, {rack:?}");
            assert_eq!(bits(&poses[i]), bits(&alone[i]));
        }
        // The wheels turned on from the solved poses are the ones each corner solves afresh there.
        let racks = [[rack[0], rack[0] - 0.01], [rack[1], rack[1] + 0.02]];
        let wheels = pair.wheels_from(&poses, racks);
        for (i, corner) in [left, right].iter().enumerate() {
            for (n, wheel) in wheels[i].iter().enumerate() {
                let fresh = corner.solve(omega[i], racks[i][n]);
                for (a, b) in wheel
                    .spin
                    .iter()
                    .chain(&wheel.contact)
                    .zip(fresh.spin.iter().chain(&fresh.contact))
                {
                    assert!(
                        (a - b).abs() < 1e-12,
                        "corner {i}, rack {}: {a} against {b}",
                        racks[i][n]
                    );
                }
            }
        }
    }
}

#[test]
fn the_rates_are_the_derivatives_of_the_pose() {
    let c = solved();
    let e = 1e-6;
    for (omega, rack) in [(0.0, 0.0), (0.2, 0.03), (-0.15, -0.05)] {
        let (m, a, b) = (
            c.solve(omega, rack),
            c.solve(omega + e, rack),
            c.solve(omega - e, rack),
        );
        let fd = |x: V3, y: V3| scale(sub(x, y), 0.5 / e);
        let close = |x: V3, y: V3, tol: f64| {
            let d = sub(x, y);
            assert!(dot(d, d).sqrt() < tol, "{x:?} vs {y:?}");
        };
        close(
            m.velocity(m.wheel_centre),
            fd(a.wheel_centre, b.wheel_centre),
            1e-8,
        );
        close(
            m.velocity(m.tie_rod_outer),
            fd(a.tie_rod_outer, b.tie_rod_outer),
            1e-8,
        );
        close(cross(m.angular_rate, m.spin), fd(a.spin, b.spin), 1e-8);
        close(
            m.acceleration(m.wheel_centre),
            fd(a.velocity(a.wheel_centre), b.velocity(b.wheel_centre)),
            1e-6,
        );
        close(
            m.angular_curvature,
            fd(a.angular_rate, b.angular_rate),
            1e-6,
        );
        assert!((m.strut_length_rate - (a.strut_length - b.strut_length) * 0.5 / e).abs() < 1e-8);
        // The contact point's height moves as the knuckle point there (envelope theorem).
        assert!((m.velocity(m.contact)[2] - (a.contact[2] - b.contact[2]) * 0.5 / e).abs() < 1e-8);
        let (r1, r2) = (c.solve(omega, rack + e), c.solve(omega, rack - e));
        close(
            m.rack_velocity(m.wheel_centre),
            fd(r1.wheel_centre, r2.wheel_centre),
            1e-8,
        );
        let (_, h_arm, h_rack) = m.heading_rates();
        let fd_arm = (heading(a.spin) - heading(b.spin)) * 0.5 / e;
        let fd_rack = (heading(r1.spin) - heading(r2.spin)) * 0.5 / e;
        assert!((h_arm - fd_arm).abs() < 1e-8 && (h_rack - fd_rack).abs() < 1e-6 * fd_rack.abs());
    }
}

#[test]
fn the_design_position_has_the_static_toe_and_camber() {
    let (_, toe, camber) = general();
    let pose = solved().solve(0.0, 0.0);
    assert!((heading(pose.spin) + toe).abs() < 1e-12);
    // The static toe turns the cambered wheel about an inclined axis: its camber moves a little.
    assert!((pose.camber() - camber).abs() < 1e-4, "{}", pose.camber());
}

/// The tension that holds a moment M about the axis does the same virtual work on the rack:
/// t n·e_y ds = −M dδ, so lever · ∂δ/∂s = n_y.
#[test]
fn the_tie_rod_lever_and_the_rack_rate_agree_by_virtual_work() {
    let c = solved();
    for (omega, rack) in [(0.0, 0.0), (0.1, -0.04), (-0.1, 0.06)] {
        let pose = c.solve(omega, rack);
        let (lever, n) = pose.tie_rod();
        let rate = dot(pose.rack_angular_rate, pose.axis);
        assert!((lever * rate - n[1]).abs() < 1e-12);
    }
}

#[test]
fn a_corner_that_cannot_be_assembled_is_refused_with_its_reason() {
    let (p, toe, camber) = general();
    let mut close_pivots = p;
    close_pivots.arm_front = add(p.arm_rear, [0.005, 0.0, 0.0]);
    let mut short_arm = p;
    short_arm.tie_rod_outer = add(
        p.ball_joint,
        scale(unit(sub(p.top_mount, p.ball_joint)), 0.1),
    );
    let mut far_strut = p;
    far_strut.strut_lower = [0.0, 0.30, 0.35];
    for (points, says) in [
        (close_pivots, "pivot points are 5.0 mm apart"),
        (short_arm, "from the steering axis"),
        (far_strut, "off the strut's axis"),
    ] {
        match Corner::new(&points, toe, camber) {
            Err(e) => assert!(e.contains(says), "{e}"),
            Ok(_) => panic!("assembled: {says}"),
        }
    }
}
