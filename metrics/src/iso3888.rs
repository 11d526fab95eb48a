//! ISO 3888-1 double lane change course: gate layout from the vehicle width, the reference path the
//! preview driver follows, and the cone-hit test (docs/manoeuvres.md).
//!
//! Sections (b = vehicle width, lengths in m): 1 entry 15 long, 1.1 b + 0.25 wide; 2 free, 30; 3 offset
//! lane 25 long, 1.2 b + 0.25 wide, its centreline `offset` to the left of lane 1's; 4 free, 25; 5 exit
//! 15 long, 1.3 b + 0.25 wide; then 15 m of run-out. Implementations disagree on where the 3.5 m is
//! measured (docs/manoeuvres.md); here it is centreline to centreline, a parameter. The course starts
//! `approach` metres ahead of the vehicle's start. Cones stand on both edges of sections 1, 3 and 5 at
//! most 2.5 m apart.

use serde::{Deserialize, Serialize};

/// The course.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LaneChange {
    /// Vehicle width b, m.
    pub width: f64,
    /// Lateral offset of lane 3's centreline, m.
    pub offset: f64,
    /// Distance from the start to the first gate, m.
    pub approach: f64,
}

/// A gated section: x from, x to, centreline y, half width.
pub type Gate = (f64, f64, f64, f64);

impl LaneChange {
    /// Sections 1, 3 and 5.
    pub fn gates(&self) -> [Gate; 3] {
        let x0 = self.approach;
        let b = self.width;
        [
            (x0, x0 + 15.0, 0.0, (1.1 * b + 0.25) / 2.0),
            (x0 + 45.0, x0 + 70.0, self.offset, (1.2 * b + 0.25) / 2.0),
            (x0 + 95.0, x0 + 110.0, 0.0, (1.3 * b + 0.25) / 2.0),
        ]
    }

    /// End of the course (run-out included), m.
    pub fn length(&self) -> f64 {
        self.approach + 125.0
    }

    /// Every cone (x, y).
    pub fn cones(&self) -> Vec<[f64; 2]> {
        let mut cones = Vec::new();
        for (from, to, y, half) in self.gates() {
            let n = ((to - from) / 2.5).ceil() as usize;
            for k in 0..=n {
                let x = from + (to - from) * k as f64 / n as f64;
                cones.push([x, y - half]);
                cones.push([x, y + half]);
            }
        }
        cones
    }

    /// Reference lateral position at x for the driver: minimum-jerk blends 10s³ − 15s⁴ + 6s⁵ (the
    /// profile of a human reaching movement, Flash & Hogan 1985) from lane 1 to lane 3 over
    /// x0 + 10 … x0 + 50 and back over x0 + 66 … x0 + 99. Like a driver, the line uses the gates' width:
    /// it starts and ends its turns 4–5 m inside the gates, where it is still within 0.06 m of their
    /// centrelines, which halves the peak curvature of a blend confined to the free sections. The
    /// blend's curvature is continuous at its ends (a cosine's jumps), so a closed-loop simulation
    /// keeps its integrator's order.
    pub fn reference(&self, x: f64) -> f64 {
        let x0 = self.approach;
        let blend = |s: f64| {
            let s = s.clamp(0.0, 1.0);
            s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
        };
        if x < x0 + 58.0 {
            self.offset * blend((x - x0 - 10.0) / 40.0)
        } else {
            self.offset * (1.0 - blend((x - x0 - 66.0) / 33.0))
        }
    }
}

/// The car's path over one piece of a solution: its pose (x, y, heading ψ) and the pose's rates at
/// both ends, joined in each coordinate by the cubic Hermite interpolant (fourth-order accurate,
/// like the integration that gave the ends).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPiece {
    /// The piece's duration, s (zero: one pose).
    pub duration: f64,
    /// The pose at the start and at the end (m, m, rad).
    pub pose: [[f64; 3]; 2],
    /// Its rates at the start and at the end (m/s, m/s, rad/s).
    pub rate: [[f64; 3]; 2],
}

impl PathPiece {
    /// The pose at the fraction `s` ∈ [0, 1] of the piece.
    pub fn at(&self, s: f64) -> [f64; 3] {
        let (s2, s3, h) = (s * s, s * s * s, self.duration);
        let (b0, b1) = (2.0 * s3 - 3.0 * s2 + 1.0, 3.0 * s2 - 2.0 * s3);
        let (c0, c1) = ((s3 - 2.0 * s2 + s) * h, (s3 - s2) * h);
        let ([p0, p1], [m0, m1]) = (self.pose, self.rate);
        [0, 1, 2].map(|k| b0 * p0[k] + b1 * p1[k] + c0 * m0[k] + c1 * m1[k])
    }

    /// Over the piece, for x, y and ψ: the largest |rate| and the largest change of the rate from
    /// the start's. The interpolant's rate is a quadratic in s, a s² + b s + ṗ₀, so its extremes are
    /// at the ends or at its vertex.
    fn rate_bounds(&self) -> ([f64; 3], [f64; 3]) {
        let h = self.duration;
        let ([p0, p1], [m0, m1]) = (self.pose, self.rate);
        let each = |k: usize| {
            let chord = if h > 0.0 { (p1[k] - p0[k]) / h } else { 0.0 };
            let a = 3.0 * m0[k] + 3.0 * m1[k] - 6.0 * chord;
            let b = 6.0 * chord - 4.0 * m0[k] - 2.0 * m1[k];
            let change = |s: f64| a * s * s + b * s;
            let vertex = if a != 0.0 { -b / (2.0 * a) } else { 0.0 };
            let points = [0.0, 1.0, vertex.clamp(0.0, 1.0)];
            let largest = |f: fn(f64, f64) -> f64| {
                points
                    .iter()
                    .map(|&s| f(change(s), m0[k]).abs())
                    .fold(0.0, f64::max)
            };
            (largest(|c, m| c + m), largest(|c, _| c))
        };
        let [x, y, psi] = [each(0), each(1), each(2)];
        ([x.0, y.0, psi.0], [x.1, y.1, psi.1])
    }
}

/// Interval evaluations per cone and piece before the search gives up and counts no touch: far
/// more than a touch or a clear miss needs (a few dozen), a bound on a cone that stays within
/// nanometres of the footprint's edge for the whole piece.
const SEARCH_LIMIT: usize = 4096;

/// Indices of the cones the vehicle's footprint, a rectangle `length` × `width` centred on the
/// path with the path's heading, touches at any instant of `piece` (its edges included). The cones
/// are in ascending x, as [`LaneChange::cones`] lays them; only those within the footprint's
/// half-diagonal of the piece's x range are tried.
///
/// A cone is touched when both |a| − length/2 and |c| − width/2 are ≤ 0, with (a, c) the cone in
/// the car's axes. The search bisects the piece and drops an interval where either part cannot
/// reach zero: with g_a and g_b at its ends, a part is at least (g_a + g_b − Λ ℓ)/2 over an interval
/// of length ℓ, Λ the bound on its slope from the interpolant's rates (in the car's axes the cone
/// moves at ȧ = −u + ψ̇ c and ċ = −v − ψ̇ a). So a touch between two poses is found wherever it
/// happens, and the count does not depend on where the pieces end.
pub fn cones_touched<'a>(
    cones: &'a [[f64; 2]],
    piece: &PathPiece,
    length: f64,
    width: f64,
) -> impl Iterator<Item = usize> + use<'a> {
    let piece = *piece;
    let ([rx, ry, rpsi], [cx, cy, _]) = piece.rate_bounds();
    let h = piece.duration;
    let speed = norm(rx, ry);
    let travel = speed * h;
    let [[x0, y0, yaw0], [x1, _, _]] = piece.pose;
    let reach = 0.5 * norm(length, width);
    let (low, high) = (x0.min(x1) - travel - reach, x0.max(x1) + travel + reach);
    let first = cones.partition_point(|p| p[0] < low);
    let count = cones[first..].iter().take_while(|p| p[0] <= high).count();
    let near = &cones[first..first + count];
    // The footprint at s: its centre and heading as (x, y, sin ψ, cos ψ); the ends' once, and only
    // when a cone is near (most pieces of the course have none).
    let frame = move |s: f64| {
        let [x, y, yaw] = piece.at(s);
        let (sin, cos) = yaw.sin_cos();
        [x, y, sin, cos]
    };
    let ends = if near.is_empty() {
        [[0.0; 4]; 2]
    } else {
        [frame(0.0), frame(1.0)]
    };
    let g = move |cone: &[f64; 2], s: f64| {
        let [x, y, sin, cos] = match s {
            0.0 => ends[0],
            1.0 => ends[1],
            _ => frame(s),
        };
        let (dx, dy) = (cone[0] - x, cone[1] - y);
        let along = dx * cos + dy * sin;
        let across = dy * cos - dx * sin;
        [along.abs() - length / 2.0, across.abs() - width / 2.0]
    };
    let [vx, vy, _] = piece.rate[0];
    // The body's lateral velocity at the start, and how far it can move from it: the rate's own
    // change, and the start's velocity turned by the heading's change.
    let lateral =
        (vy * yaw0.cos() - vx * yaw0.sin()).abs() + norm(cx, cy) + norm(vx, vy) * rpsi * h;
    near.iter()
        .enumerate()
        .filter(move |(_, cone)| {
            // |a| and |c| in ȧ and ċ (above) are at most the cone's distance.
            let distance = norm(cone[0] - x0, cone[1] - y0) + travel;
            let slopes = [
                (speed + rpsi * distance) * h,
                (lateral + rpsi * distance) * h,
            ];
            touches(|s| g(cone, s), slopes)
        })
        .map(move |(k, _)| first + k)
}

/// The length of (x, y): the course's distances and the car's speeds are far from where `hypot`'s
/// care against overflow matters, which costs fifty instructions a call (1 % of the lane change).
fn norm(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// Whether both parts of g(s) are ≤ 0 at once somewhere on [0, 1], for parts whose slopes are at
/// most `slopes` in size: an interval with the parts g_a, g_b at its ends is dropped when either
/// part's lower bound there, (g_a + g_b − slope · length)/2, is above zero.
fn touches(g: impl Fn(f64) -> [f64; 2], slopes: [f64; 2]) -> bool {
    let mut evaluations = 0;
    within(&g, slopes, (0.0, g(0.0)), (1.0, g(1.0)), &mut evaluations)
}

/// [`touches`] on the interval from `(a, g_a)` to `(b, g_b)`, bisected depth first (f64 has fewer
/// than 64 levels of it).
fn within(
    g: &impl Fn(f64) -> [f64; 2],
    slopes: [f64; 2],
    (a, ga): (f64, [f64; 2]),
    (b, gb): (f64, [f64; 2]),
    evaluations: &mut usize,
) -> bool {
    let inside = |v: [f64; 2]| v[0] <= 0.0 && v[1] <= 0.0;
    if inside(ga) || inside(gb) {
        return true;
    }
    let clear = (0..2).any(|k| ga[k] + gb[k] - slopes[k] * (b - a) > 0.0);
    let m = 0.5 * (a + b);
    if clear || *evaluations >= SEARCH_LIMIT || m <= a || m >= b {
        return false;
    }
    *evaluations += 1;
    let gm = g(m);
    within(g, slopes, (a, ga), (m, gm), evaluations)
        || within(g, slopes, (m, gm), (b, gb), evaluations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn layout_and_hits() {
        let dlc = LaneChange {
            width: 1.74,
            offset: 3.5,
            approach: 20.0,
        };
        let gates = dlc.gates();
        assert!((gates[0].3 * 2.0 - (1.1 * 1.74 + 0.25)).abs() < 1e-12);
        assert_eq!(dlc.reference(25.0), 0.0);
        assert_eq!(dlc.reference(80.0), 3.5);
        assert_eq!(dlc.reference(125.0), 0.0);
        assert!(dlc.reference(50.0) > 0.0 && dlc.reference(50.0) < 3.5);
        // The line stays within 0.06 m of each gate's centreline at the gate's ends.
        for (from, to, y, _) in dlc.gates() {
            assert!(
                (dlc.reference(from) - y).abs() < 0.06 && (dlc.reference(to) - y).abs() < 0.06,
                "{from}-{to}"
            );
        }
        let cones = dlc.cones();
        // A car on the centreline of lane 1 touches nothing; one 1 m to the side touches the edge.
        let standing = |x: f64, y: f64| PathPiece {
            duration: 0.0,
            pose: [[x, y, 0.0]; 2],
            rate: [[0.0; 3]; 2],
        };
        assert_eq!(
            cones_touched(&cones, &standing(27.0, 0.0), 4.288, 1.74).count(),
            0
        );
        assert!(cones_touched(&cones, &standing(27.0, 1.0), 4.288, 1.74).count() > 0);
    }

    /// Over pieces of path that sweep the car across and along the course, turning and not, the
    /// cones touched are those a test of every cone at 20 001 poses along the same interpolant
    /// finds, and a cone brushed between the piece's ends (outside the footprint at both) is
    /// counted.
    #[test]
    fn a_piece_touches_the_cones_its_footprint_sweeps() {
        let cones = LaneChange {
            width: 1.74,
            offset: 3.5,
            approach: 20.0,
        }
        .cones();
        let (length, width) = (4.288, 1.74);
        let inside = |cone: &[f64; 2], [x, y, yaw]: [f64; 3]| {
            let (s, c) = yaw.sin_cos();
            let (dx, dy) = (cone[0] - x, cone[1] - y);
            (dx * c + dy * s).abs() <= length / 2.0 && (dy * c - dx * s).abs() <= width / 2.0
        };
        // Every cone within 10 m of the piece, at 2 001 poses along it.
        let dense = |piece: &PathPiece| -> Vec<usize> {
            let near = |c: &[f64; 2]| (c[0] - piece.pose[0][0]).abs() < 10.0;
            (0..cones.len())
                .filter(|&i| near(&cones[i]))
                .filter(|&i| (0..=2000).any(|k| inside(&cones[i], piece.at(f64::from(k) / 2e3))))
                .collect()
        };
        let mut hits = 0;
        for step in 0..=60 {
            let x = 12.0 + 2.0 * f64::from(step);
            for (y, v, yaw, r) in [
                (0.0, 0.0, 0.0, 0.0),
                (0.9, 2.0, 0.1, 0.3),
                (-0.4, -3.0, -0.2, -0.5),
                (2.5, 4.0, 0.25, 0.0),
                (3.9, -1.0, 0.0, 0.8),
            ] {
                let h = 0.05;
                let piece = PathPiece {
                    duration: h,
                    pose: [[x, y, yaw], [x + 25.0 * h, y + v * h, yaw + r * h]],
                    rate: [[25.0, v, r], [25.0, v, r]],
                };
                let swept: Vec<usize> = cones_touched(&cones, &piece, length, width).collect();
                assert_eq!(swept, dense(&piece), "piece from {x}, {y}");
                hits += swept.len();
            }
        }
        assert!(hits > 100, "the pieces must touch cones: {hits}");
        // A cone the footprint's front edge passes while the car yaws away from it: inside for
        // 13 ms of the piece's 50, outside at both ends. At 20 m/s and −3 rad/s from the origin,
        // x = (u/r) sin(r t) and y = (u/r)(1 − cos(r t)).
        let (u, r, h): (f64, f64, f64) = (20.0, -3.0, 0.05);
        let end = [
            (u / r) * (r * h).sin(),
            (u / r) * (1.0 - (r * h).cos()),
            r * h,
        ];
        let piece = PathPiece {
            duration: h,
            pose: [[0.0, 0.0, 0.0], end],
            rate: [[u, 0.0, r], [u * end[2].cos(), u * end[2].sin(), r]],
        };
        let cone = [[length / 2.0 + 0.3, 0.7]];
        assert!(!inside(&cone[0], piece.pose[0]) && !inside(&cone[0], piece.pose[1]));
        assert!((0..=2000).any(|k| inside(&cone[0], piece.at(f64::from(k) / 2e3))));
        assert_eq!(
            cones_touched(&cone, &piece, length, width).collect::<Vec<_>>(),
            [0]
        );
    }
}
