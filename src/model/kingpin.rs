//! Steering-axis geometry (seed Appendix 3, eqs 40–45; docs/model.md §3): the wheel turns by δ about
//! the kingpin axis, which moves the contact point and the wheel centre and so lifts the vehicle.
//!
//! Left-wheel frame (ISO 8855: x forward, y left = outboard, z up), origin at the contact centre at
//! δ = 0. Axis direction u = (−tan ν, −tan σ, 1)/N with caster ν, inclination σ and
//! N = √(1 + tan²ν + tan²σ); it meets the ground at s = (s_a, −s_b, 0) (s_a caster trail ahead,
//! s_b scrub radius inboard). A point r turns to R(δ)(r − s) + s with the Rodrigues matrix
//! R = I cos δ + (1 − cos δ) u uᵀ + sin δ \[u\]×. The seed's printed closed forms have typos; the closed
//! form used here is re-derived (docs/model.md §3) and tested against the rotation. The right wheel
//! is the mirror image: its values at δ are the left wheel's at −δ.

use serde::{Deserialize, Serialize};

/// Kingpin-axis geometry (m, rad).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct KingpinAxis {
    /// Kingpin inclination σ (ϑ in the seed).
    pub inclination: f64,
    /// Caster angle ν (β in the seed).
    pub caster: f64,
    /// Caster trail at the ground s_a (positive: axis meets the ground ahead of the contact centre).
    pub caster_trail: f64,
    /// Scrub radius s_b (positive: axis meets the ground inboard).
    pub scrub_radius: f64,
    /// Loaded wheel radius R_w.
    pub wheel_radius: f64,
}

type V3 = [f64; 3];

/// The steer-dependent quantities of one wheel (see [`KingpinAxis::steer`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerGeometry {
    /// Height of the lowest point of the turned wheel, m (negative: the corner is lifted).
    pub drop: f64,
    /// d drop/dδ, m/rad.
    pub drop_rate: f64,
    /// Camber change from steer, rad (top outboard positive).
    pub camber: f64,
}

impl KingpinAxis {
    fn norm(&self) -> f64 {
        (1.0 + self.caster.tan().powi(2) + self.inclination.tan().powi(2)).sqrt()
    }

    fn axis(&self) -> V3 {
        let n = self.norm();
        [-self.caster.tan() / n, -self.inclination.tan() / n, 1.0 / n]
    }

    /// R(δ) v (Rodrigues).
    pub fn rotate(&self, v: V3, delta: f64) -> V3 {
        let u = self.axis();
        let (s, c) = delta.sin_cos();
        let dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        let cross = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        [0, 1, 2].map(|i| v[i] * c + (1.0 - c) * dot * u[i] + s * cross[i])
    }

    fn about_axis(&self, r: V3, delta: f64) -> V3 {
        let s = [self.caster_trail, -self.scrub_radius, 0.0];
        let d = self.rotate([r[0] - s[0], r[1] - s[1], r[2] - s[2]], delta);
        [d[0] + s[0], d[1] + s[1], d[2] + s[2]]
    }

    /// The original contact point after turning by δ (Rodrigues).
    pub fn contact_point(&self, delta: f64) -> V3 {
        self.about_axis([0.0; 3], delta)
    }

    /// Closed-form height of that point (docs/model.md §3):
    /// z = (1 − cos δ)(s_a tan ν − s_b tan σ)/N² − sin δ (s_b tan ν + s_a tan σ)/N.
    pub fn contact_height_closed_form(&self, delta: f64) -> f64 {
        let (tn, ts, n) = (self.caster.tan(), self.inclination.tan(), self.norm());
        (1.0 - delta.cos()) * (self.caster_trail * tn - self.scrub_radius * ts) / (n * n)
            - delta.sin() * (self.scrub_radius * tn + self.caster_trail * ts) / n
    }

    /// The wheel centre after turning by δ.
    pub fn wheel_centre(&self, delta: f64) -> V3 {
        self.about_axis([0.0, 0.0, self.wheel_radius], delta)
    }

    /// Height of the lowest point of the turned wheel disc: where the tyre now meets the road
    /// (z_low = z_C − R_w √(1 − a_z²), a the turned spin axis). Negative: the wheel would sink, so the
    /// corner rises by −z_low.
    pub fn lowest_point(&self, delta: f64) -> f64 {
        let a = self.rotate([0.0, 1.0, 0.0], delta);
        self.wheel_centre(delta)[2] - self.wheel_radius * (1.0 - a[2] * a[2]).max(0.0).sqrt()
    }

    /// Everything the vehicle model needs at steer δ in one pass: the lowest point z_low, its
    /// derivative dz_low/dδ (analytic: dR/dδ v = −v sin δ + sin δ (u·v) u + cos δ (u × v)), and the
    /// camber from steer.
    pub fn steer(&self, delta: f64) -> SteerGeometry {
        let u = self.axis();
        let (s, c) = delta.sin_cos();
        // Wheel centre relative to the axis' ground point, and the spin axis e_y.
        let r = [-self.caster_trail, self.scrub_radius, self.wheel_radius];
        let ur = u[0] * r[0] + u[1] * r[1] + u[2] * r[2];
        let cross_r_z = u[0] * r[1] - u[1] * r[0];
        let centre_z = r[2] * c + (1.0 - c) * ur * u[2] + s * cross_r_z;
        let centre_rate = -r[2] * s + s * ur * u[2] + c * cross_r_z;
        // e_y: u·e_y = u_y, (u × e_y)_z = u_x.
        let a_z = (1.0 - c) * u[1] * u[2] + s * u[0];
        let a_rate = s * u[1] * u[2] + c * u[0];
        let root = (1.0 - a_z * a_z).max(1e-300).sqrt();
        SteerGeometry {
            drop: centre_z - self.wheel_radius * root,
            drop_rate: centre_rate + self.wheel_radius * a_z * a_rate / root,
            camber: (-a_z).asin(),
        }
    }

    /// Camber change of the wheel from steering, rad (spin-axis tilt; positive: top outboard).
    pub fn camber_from_steer(&self, delta: f64) -> f64 {
        let a = self.rotate([0.0, 1.0, 0.0], delta);
        // The spin axis tilting down outboard (a_z < 0) puts the wheel top outboard.
        (-a[2]).asin()
    }
}

#[cfg(test)]
mod tests {
    use super::KingpinAxis;

    fn logan() -> KingpinAxis {
        KingpinAxis {
            inclination: 12.5f64.to_radians(),
            caster: 2.0f64.to_radians(),
            caster_trail: 0.02,
            scrub_radius: 0.01,
            wheel_radius: 0.295,
        }
    }

    #[test]
    fn single_pass_steer_geometry_matches_the_rotation() {
        let k = logan();
        for i in -40..=40 {
            let d = f64::from(i).to_radians();
            let g = k.steer(d);
            assert!((g.drop - k.lowest_point(d)).abs() < 1e-12);
            assert!((g.camber - k.camber_from_steer(d)).abs() < 1e-12);
            let e = 1e-6;
            let fd = (k.lowest_point(d + e) - k.lowest_point(d - e)) / (2.0 * e);
            assert!((g.drop_rate - fd).abs() < 1e-8, "δ = {i}°");
        }
    }

    #[test]
    fn closed_form_equals_rodrigues_within_forty_degrees() {
        for geometry in [
            logan(),
            KingpinAxis {
                caster: 6f64.to_radians(),
                scrub_radius: -0.02,
                ..logan()
            },
        ] {
            for i in -40..=40 {
                let d = f64::from(i).to_radians();
                let rod = geometry.contact_point(d)[2];
                assert!(
                    (rod - geometry.contact_height_closed_form(d)).abs() < 1e-9,
                    "δ = {i}°"
                );
            }
        }
    }

    #[test]
    fn steering_lifts_the_corner_and_the_lift_returns_the_wheel() {
        let k = logan();
        for deg in [2.0f64, 5.0, 15.0, 30.0] {
            let d = deg.to_radians();
            // Both front wheels steered by δ (the right one mirrors the left): the axle rises, in
            // either direction; the odd (caster-jacking) parts cancel in the average.
            let lift = |d: f64| -(k.lowest_point(d) + k.lowest_point(-d)) / 2.0;
            assert!(lift(d) > 0.0 && lift(-d) > 0.0, "{deg}°");
            // Weight moment of equal loads on both kingpins, F_z (dz_L/dδ(δ) − dz_L/dδ(−δ)), opposes δ.
            let moment = k.steer(d).drop_rate - k.steer(-d).drop_rate;
            assert!(
                moment < 0.0,
                "{deg}°: returning moment must oppose the steer"
            );
        }
        // Notes' worked example: ν 3°, σ 13°, s_a 20 mm, s_b 10 mm, R_w 0.29 m, 20° → 2.58 mm and 1.78 mm.
        let ex = KingpinAxis {
            inclination: 13f64.to_radians(),
            caster: 3f64.to_radians(),
            caster_trail: 0.02,
            scrub_radius: 0.01,
            wheel_radius: 0.29,
        };
        let d = 20f64.to_radians();
        assert!(
            (ex.lowest_point(d) + 2.58e-3).abs() < 0.05e-3,
            "{}",
            ex.lowest_point(d)
        );
        assert!((ex.contact_point(d)[2].abs() - 1.78e-3).abs() < 0.05e-3);
        // 1.76° in magnitude as the notes give; positive (top outboard) as inclination always makes it.
        assert!(
            (ex.camber_from_steer(d).to_degrees() - 1.76).abs() < 0.05,
            "{}",
            ex.camber_from_steer(d).to_degrees()
        );
    }
}
