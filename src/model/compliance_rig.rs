//! The compliance half of the kinematics-and-compliance rig (docs/model.md §3.4): the front axle with
//! the body held, each arm's travel held at the design position and the steering wheel held on
//! centre, under the static wheel loads and a test load swept through ±3 kN (±100 N m): lateral
//! force at the contact points in phase and opposed, longitudinal force at the contact points
//! (braking) and at the wheel centres (traction), and aligning moment. Each point reads the change
//! from the static loads alone (`crate::model::compliance::Axle::solve`); the gradients are the
//! slopes between the sweep's ends, as rig reports give them (SAE J670 and ISO 8855 axes and signs).

use nalgebra::DMatrix;

use crate::model::ParameterError;
use crate::model::compliance::{Axle, Deflected, Loads, front_axle};
use crate::model::corner::heading;
use crate::model::vehicle::VehicleParams;

/// A compliance test: which load the rig sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Test {
    /// Lateral force F_y at both contact points, the same way (vehicle y, left positive), N.
    LateralInPhase,
    /// Lateral force at both contact points, equal and opposite (outboard positive), N.
    LateralOpposed,
    /// Braking force at both contact points (rearward positive: the road pulls the tyres back), N.
    Braking,
    /// Longitudinal force at both wheel centres (vehicle x; traction positive), N.
    Traction,
    /// Aligning moment on both wheels about the vertical, the same way (vehicle z), N m.
    Aligning,
}

impl Test {
    /// Every test, in the order the rig runs them.
    pub const ALL: [Test; 5] = [
        Test::LateralInPhase,
        Test::LateralOpposed,
        Test::Braking,
        Test::Traction,
        Test::Aligning,
    ];

    /// The test's name in tables.
    pub fn name(self) -> &'static str {
        match self {
            Test::LateralInPhase => "lateral_in_phase",
            Test::LateralOpposed => "lateral_opposed",
            Test::Braking => "braking",
            Test::Traction => "traction",
            Test::Aligning => "aligning",
        }
    }

    /// The sweep's end: 3 kN, or 100 N m for the aligning moment.
    pub fn range(self) -> f64 {
        match self {
            Test::Aligning => 100.0,
            _ => 3000.0,
        }
    }

    /// The test's load `f` on corner `i` (0 left, 1 right), in its corner frame (y outboard; the
    /// right corner's frame is the mirror image, so a vehicle y and a moment about z change sign).
    pub fn loads(self, i: usize, f: f64) -> Loads {
        let side = if i == 0 { 1.0 } else { -1.0 };
        let mut l = Loads::default();
        match self {
            Test::LateralInPhase => l.contact[1] = side * f,
            Test::LateralOpposed => l.contact[1] = f,
            Test::Braking => l.contact[0] = -f,
            Test::Traction => l.wheel_centre[0] = f,
            Test::Aligning => l.moment[2] = side * f,
        }
        l
    }
}

/// What the rig reads at one load, as changes from the static loads alone; per corner fl, fr.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reading {
    /// The test.
    pub test: Test,
    /// Its load, N (N m for the aligning moment).
    pub input: f64,
    /// Road-wheel steer angle about the vehicle's z (left positive), rad: the compliance steer.
    pub steer: [f64; 2],
    /// Toe-in (the wheel's front turned inboard positive, ISO 8855), rad.
    pub toe: [f64; 2],
    /// Camber (top outboard positive), rad.
    pub camber: [f64; 2],
    /// Wheel-centre displacement along the vehicle's x, y (left positive) and z, m.
    pub centre: [[f64; 3]; 2],
    /// Deflection of the arm's front and rear bushings and of the top mount, m (their size).
    pub deflection: [[f64; 3]; 2],
    /// Force in the arm's front and rear bushings and in the top mount, N (their size; with the
    /// static loads).
    pub force: [[f64; 3]; 2],
    /// The rack's displacement on its mounting along the vehicle's y (left positive), m.
    pub rack: f64,
}

/// The axle of `p` on the rig, with its static loads.
fn axle(p: &VehicleParams) -> Result<(Axle, [Loads; 2]), ParameterError> {
    let s = p.statics()?;
    front_axle(
        &[*s.front_dynamics(0), *s.front_dynamics(1)],
        [p.front[0].joints, p.front[1].joints],
        p.steering.rack_mount_rate,
    )
    .map_err(ParameterError)
}

/// The rig's tests on `p`: each swept through `points` loads from −range to +range. Errors name a
/// parameter that is not allowed, or a load the axle cannot carry.
pub fn analyse(p: &VehicleParams, points: usize) -> Result<Vec<Reading>, ParameterError> {
    let (axle, statics) = axle(p)?;
    let (reference, _) = axle.solve(statics).map_err(ParameterError)?;
    let mut out = Vec::new();
    for test in Test::ALL {
        for j in 0..points {
            let f = test.range() * (2.0 * j as f64 / (points - 1).max(1) as f64 - 1.0);
            let loads = [0, 1].map(|i| add(statics[i], test.loads(i, f)));
            let (corners, rack) = axle.solve(loads).map_err(ParameterError)?;
            out.push(reading(test, f, &corners, &reference, rack));
        }
    }
    Ok(out)
}

/// The axle's compliance matrix about its static equilibrium (`Axle::linearised`), in vehicle axes
/// (ISO 8855: x forward, y left, z up): rows the readings per corner fl then fr (steer about z, left
/// positive, rad; camber, top outboard positive, rad; wheel centre x, y, z, m), columns the loads per
/// corner (force at the contact point x, y, z, N; moment on the knuckle x, y, z, N m; force at the
/// wheel centre x, y, z, N).
pub fn matrix(p: &VehicleParams) -> Result<DMatrix<f64>, ParameterError> {
    let (axle, statics) = axle(p)?;
    let corner = axle.linearised(statics).map_err(ParameterError)?.matrix;
    // The right corner's frame is the mirror image of vehicle axes: a force's y, a moment's x and
    // z, a heading and a displacement's y change sign there.
    let load_sign = |j: usize| {
        let right = j >= 9;
        let flips = matches!(j % 9, 1 | 3 | 5 | 7);
        if right && flips { -1.0 } else { 1.0 }
    };
    let reading_sign = |i: usize| {
        let right = i >= 5;
        let flips = matches!(i % 5, 0 | 3);
        if right && flips { -1.0 } else { 1.0 }
    };
    Ok(DMatrix::from_fn(corner.nrows(), corner.ncols(), |i, j| {
        reading_sign(i) * corner[(i, j)] * load_sign(j)
    }))
}

/// The gradients of each test: the readings' change per unit of load between the sweep's ends
/// (rad/N, m/N; per N m for the aligning moment), in a [`Reading`] whose `input` is the range.
pub fn gradients(readings: &[Reading]) -> Vec<Reading> {
    Test::ALL
        .iter()
        .filter_map(|&test| {
            let of: Vec<&Reading> = readings.iter().filter(|r| r.test == test).collect();
            let (first, last) = (of.first()?, of.last()?);
            let span = last.input - first.input;
            (span > 0.0).then(|| slope(first, last, span))
        })
        .collect()
}

fn slope(a: &Reading, b: &Reading, span: f64) -> Reading {
    let d = |x: f64, y: f64| (y - x) / span;
    let pair = |x: [f64; 2], y: [f64; 2]| [d(x[0], y[0]), d(x[1], y[1])];
    let triple =
        |x: [[f64; 3]; 2], y: [[f64; 3]; 2]| [0, 1].map(|i| [0, 1, 2].map(|k| d(x[i][k], y[i][k])));
    Reading {
        test: a.test,
        input: b.input,
        steer: pair(a.steer, b.steer),
        toe: pair(a.toe, b.toe),
        camber: pair(a.camber, b.camber),
        centre: triple(a.centre, b.centre),
        deflection: triple(a.deflection, b.deflection),
        force: triple(a.force, b.force),
        rack: d(a.rack, b.rack),
    }
}

fn add(a: Loads, b: Loads) -> Loads {
    let sum = |x: [f64; 3], y: [f64; 3]| [x[0] + y[0], x[1] + y[1], x[2] + y[2]];
    Loads {
        contact: sum(a.contact, b.contact),
        wheel_centre: sum(a.wheel_centre, b.wheel_centre),
        moment: sum(a.moment, b.moment),
    }
}

fn reading(
    test: Test,
    input: f64,
    corners: &[Deflected; 2],
    reference: &[Deflected; 2],
    rack: f64,
) -> Reading {
    let size = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let side = [1.0, -1.0];
    // The heading is positive with the wheel's front turned outboard in each corner's frame.
    let turn = |i: usize| heading(corners[i].spin) - heading(reference[i].spin);
    let camber = |c: &Deflected| crate::model::corner::camber(c.spin);
    Reading {
        test,
        input,
        steer: [0, 1].map(|i| side[i] * turn(i)),
        toe: [0, 1].map(|i| -turn(i)),
        camber: [0, 1].map(|i| camber(&corners[i]) - camber(&reference[i])),
        centre: [0, 1].map(|i| {
            let (c, r) = (corners[i].wheel_centre, reference[i].wheel_centre);
            [c[0] - r[0], side[i] * (c[1] - r[1]), c[2] - r[2]]
        }),
        deflection: corners.map(|c| c.deflection.map(size)),
        force: corners.map(|c| c.force.map(size)),
        rack,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::default_vehicle;

    #[test]
    fn the_compliance_matrix_gives_each_tests_gradients() {
        let p = default_vehicle();
        let m = matrix(&p).unwrap_or_else(|e| panic!("{e:?}"));
        let g = gradients(&analyse(&p, 3).unwrap_or_else(|e| panic!("{e:?}")));
        // Each test's load as a combination of the matrix's columns (vehicle axes).
        let combination: [(Test, [(usize, f64); 2]); 5] = [
            (Test::LateralInPhase, [(1, 1.0), (10, 1.0)]),
            (Test::LateralOpposed, [(1, 1.0), (10, -1.0)]),
            (Test::Braking, [(0, -1.0), (9, -1.0)]),
            (Test::Traction, [(6, 1.0), (15, 1.0)]),
            (Test::Aligning, [(5, 1.0), (14, 1.0)]),
        ];
        for (test, columns) in combination {
            let r = g
                .iter()
                .find(|r| r.test == test)
                .unwrap_or_else(|| panic!("{test:?}"));
            let of = |row: usize| columns.iter().map(|&(c, k)| k * m[(row, c)]).sum::<f64>();
            let pairs = [
                (r.steer[0], of(0)),
                (r.steer[1], of(5)),
                (r.camber[0], of(1)),
                (r.camber[1], of(6)),
            ];
            let lengths = [
                (r.centre[0][0], of(2)),
                (r.centre[1][0], of(7)),
                (r.centre[0][1], of(3)),
                (r.centre[1][1], of(8)),
            ];
            for set in [pairs, lengths] {
                let scale = set.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
                for (k, (secant, tangent)) in set.iter().enumerate() {
                    assert!(
                        (secant - tangent).abs() <= 5e-3 * scale,
                        "{test:?} reading {k}: the ±3 kN sweep's {secant:e}, the matrix's {tangent:e}"
                    );
                }
            }
        }
    }
}
