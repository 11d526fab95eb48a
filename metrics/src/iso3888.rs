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

/// Indices of the cones inside the vehicle's footprint: a rectangle `length` × `width` centred on
/// (x, y) with heading `yaw`. The cones are in ascending x, as [`LaneChange::cones`] lays them:
/// only those within the rectangle's half-diagonal of x can be inside it, so only those are tried.
pub fn cones_touched(
    cones: &[[f64; 2]],
    x: f64,
    y: f64,
    yaw: f64,
    length: f64,
    width: f64,
) -> impl Iterator<Item = usize> + '_ {
    let (s, c) = yaw.sin_cos();
    let reach = 0.5 * length.hypot(width);
    let first = cones.partition_point(|p| p[0] < x - reach);
    let near = cones[first..].iter().take_while(move |p| p[0] <= x + reach);
    near.enumerate().filter_map(move |(k, p)| {
        let (dx, dy) = (p[0] - x, p[1] - y);
        let along = dx * c + dy * s;
        let across = -dx * s + dy * c;
        (along.abs() <= length / 2.0 && across.abs() <= width / 2.0).then_some(first + k)
    })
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
        assert_eq!(
            cones_touched(&cones, 27.0, 0.0, 0.0, 4.288, 1.74).count(),
            0
        );
        assert!(cones_touched(&cones, 27.0, 1.0, 0.0, 4.288, 1.74).count() > 0);
    }

    /// The cones tried near x only are those a test of every cone against the rotated footprint
    /// finds, over poses along and across the course at headings up to ±60°.
    #[test]
    fn the_near_cones_are_all_the_touched_ones() {
        let cones = LaneChange {
            width: 1.74,
            offset: 3.5,
            approach: 20.0,
        }
        .cones();
        let (length, width) = (4.288, 1.74);
        let every = |x: f64, y: f64, yaw: f64| -> Vec<usize> {
            let (s, c) = yaw.sin_cos();
            (0..cones.len())
                .filter(|&i| {
                    let (dx, dy) = (cones[i][0] - x, cones[i][1] - y);
                    (dx * c + dy * s).abs() <= length / 2.0
                        && (dy * c - dx * s).abs() <= width / 2.0
                })
                .collect()
        };
        let mut hits = 0;
        for step in 0..=600 {
            let x = 10.0 + 0.25 * f64::from(step);
            for y in [-1.0, 0.0, 0.9, 2.5, 3.5, 4.4] {
                for yaw in [-1.05, -0.3, 0.0, 0.2, 1.05] {
                    let near: Vec<usize> =
                        cones_touched(&cones, x, y, yaw, length, width).collect();
                    let all = every(x, y, yaw);
                    hits += all.len();
                    assert_eq!(near, all, "at x {x}, y {y}, yaw {yaw}");
                }
            }
        }
        assert!(hits > 1000, "the poses must touch cones: {hits}");
    }
}
