//! The steering axis' angles and the re-derived closed form of the steered contact point's height
//! (seed Appendix 3, eqs 40–45; docs/model.md §3), and the 3-vector arithmetic of the corner frame.
//!
//! The model itself turns the wheel with the corner's mechanism ([`crate::model::corner`]); the
//! closed form is kept because the seed states its lift that way, and it is tested here against the
//! mechanism. The seed's printed forms have typos; docs/model.md §3 derives this one.

use crate::model::lanes::Lane;

/// A 3-vector in a corner frame.
pub type V3 = [f64; 3];

/// a · b.
pub fn dot<L: Lane>(a: [L; 3], b: [L; 3]) -> L {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
pub fn cross<L: Lane>(a: [L; 3], b: [L; 3]) -> [L; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a − b.
pub fn sub<L: Lane>(a: [L; 3], b: [L; 3]) -> [L; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The steering-axis angles and ground offsets of one corner (ISO 8855 / SAE J670 definitions,
/// relative to the body).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxisAngles {
    /// Kingpin inclination σ: the axis' front-view angle to the vertical, top inboard positive, rad.
    pub inclination: f64,
    /// Caster ν: its side-view angle to the vertical, top rearward positive, rad.
    pub caster: f64,
    /// Scrub radius: the contact point's lateral offset outboard of where the axis meets the ground
    /// (the horizontal plane through the contact point), m.
    pub scrub_radius: f64,
    /// Caster trail: how far ahead of the contact point the axis meets the ground, m.
    pub caster_trail: f64,
}

/// The height change of a vertical wheel's material contact point turned by δ about a fixed axis
/// of these angles (docs/model.md §3):
/// z = (1 − cos δ)(s_a tan ν − s_b tan σ)/N² − sin δ (s_b tan ν + s_a tan σ)/N,
/// N = √(1 + tan²ν + tan²σ), with s_a the caster trail and s_b the scrub radius.
pub fn turned_contact_height(a: &AxisAngles, delta: f64) -> f64 {
    let (tn, ts) = (libm::tan(a.caster), libm::tan(a.inclination));
    let n = (1.0 + tn * tn + ts * ts).sqrt();
    (1.0 - libm::cos(delta)) * (a.caster_trail * tn - a.scrub_radius * ts) / (n * n)
        - libm::sin(delta) * (a.scrub_radius * tn + a.caster_trail * ts) / n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::corner::{Corner, CornerPoints};

    /// A corner with a vertical wheel of radius `r` standing on the origin and an axis of caster ν
    /// and inclination σ meeting the ground at (trail, −scrub, 0), the strut on the axis: the
    /// seed's parametrisation, as a mechanism.
    fn from_angles(caster: f64, inclination: f64, trail: f64, scrub: f64, r: f64) -> Corner {
        let n = (1.0 + libm::tan(caster).powi(2) + libm::tan(inclination).powi(2)).sqrt();
        let u = [-libm::tan(caster) / n, -libm::tan(inclination) / n, 1.0 / n];
        let at = |s: f64| [trail + s * u[0], -scrub + s * u[1], s * u[2]];
        let w = at(0.1);
        let points = CornerPoints {
            arm_front: [0.15, w[1] - 0.35, w[2]],
            arm_rear: [-0.15, w[1] - 0.35, w[2]],
            ball_joint: w,
            strut_lower: w,
            top_mount: at(0.7),
            tie_rod_outer: [w[0] - 0.14, w[1], w[2] + 0.05],
            tie_rod_inner: [w[0] - 0.15, w[1] - 0.35, w[2] + 0.06],
            wheel_centre: [0.0, 0.0, r],
            wheel_radius: r,
        };
        Corner::new(&points, 0.0, 0.0).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn the_angles_are_the_ones_the_corner_was_built_from() {
        let (nu, sigma) = (3f64.to_radians(), 13f64.to_radians());
        let a = from_angles(nu, sigma, 0.02, 0.01, 0.29)
            .solve(0.0, 0.0)
            .axis_angles();
        assert!((a.caster - nu).abs() < 1e-12 && (a.inclination - sigma).abs() < 1e-12);
        assert!((a.caster_trail - 0.02).abs() < 1e-12 && (a.scrub_radius - 0.01).abs() < 1e-12);
    }

    #[test]
    fn the_closed_form_equals_the_mechanism_within_forty_degrees() {
        for (nu, trail, scrub) in [(2.0f64, 0.02, 0.01), (6.0, 0.02, -0.02)] {
            let (nu, sigma) = (nu.to_radians(), 12.5f64.to_radians());
            let corner = from_angles(nu, sigma, trail, scrub, 0.295);
            let rest = corner.solve(0.0, 0.0);
            let angles = rest.axis_angles();
            let (u, e0) = (rest.axis, rest.spin);
            let across = sub(e0, u.map(|x| x * dot(u, e0)));
            let mut widest = 0.0f64;
            for i in -40..=40 {
                // With the arm held the axis stands still and the rack turns the knuckle about it:
                // read δ off the spin axis, and compare the design contact point's height.
                let pose = corner.solve(0.0, 0.0015 * f64::from(i));
                let e = pose.spin;
                let delta = libm::atan2(dot(u, cross(e0, e)), dot(across, e));
                widest = widest.max(delta.abs());
                let z = pose.carry(rest.contact, corner.points())[2] - rest.contact[2];
                assert!(
                    (z - turned_contact_height(&angles, delta)).abs() < 1e-9,
                    "rack {:.1} mm",
                    1.5 * f64::from(i)
                );
            }
            assert!(widest > 20f64.to_radians(), "{widest}");
        }
    }

    #[test]
    fn steering_lifts_the_corner_either_way() {
        // ν 3°, σ 13°, s_a 20 mm, s_b 10 mm, turned 20°: the material contact point goes 1.78 mm
        // down, as the contact point turned about the axis by Rodrigues' formula puts it (the axis
        // through (s_a, −s_b, 0), as in `from_angles`), so the wheel's lowest point lifts the corner.
        let a = AxisAngles {
            caster: 3f64.to_radians(),
            inclination: 13f64.to_radians(),
            caster_trail: 0.02,
            scrub_radius: 0.01,
        };
        let n = (1.0 + libm::tan(a.caster).powi(2) + libm::tan(a.inclination).powi(2)).sqrt();
        let u = [
            -libm::tan(a.caster) / n,
            -libm::tan(a.inclination) / n,
            1.0 / n,
        ];
        let rodrigues = |d: f64| {
            // v = P − A with P the contact point at the origin.
            let v = [-a.caster_trail, a.scrub_radius, 0.0];
            let w = cross(u, v);
            let along = dot(u, v) * (1.0 - libm::cos(d));
            // z of A + R(u, δ) v, A on the ground.
            v[2] * libm::cos(d) + w[2] * libm::sin(d) + u[2] * along
        };
        for d in [20f64.to_radians(), -20f64.to_radians(), 0.1, 0.7] {
            assert!(
                (turned_contact_height(&a, d) - rodrigues(d)).abs() < 1e-15,
                "{d}: {} against {}",
                turned_contact_height(&a, d),
                rodrigues(d)
            );
        }
        let d = 20f64.to_radians();
        assert!(
            (rodrigues(d) + 1.78e-3).abs() < 0.005e-3,
            "{}",
            rodrigues(d)
        );
        assert!(turned_contact_height(&a, d) + turned_contact_height(&a, -d) < 0.0);
    }
}
