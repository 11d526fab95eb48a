//! The steering axis of one front corner from its hardpoints (seed Appendix 3, eqs 40–45; docs/model.md
//! §3): the axis is the line from the lower ball joint W to the strut top mount F; the wheel turns by δ
//! about it, which moves the contact point and the wheel centre, lifts the corner, and sets the lever
//! arms of every tyre force about the axis.
//!
//! Corner frame: x forward, y outboard, z up, fixed in the body (for the right corner the mirror image
//! of the left: its values at δ are the left frame's at −δ). A vector v turns to R(δ) v with the
//! Rodrigues matrix R = I cos δ + (1 − cos δ) u uᵀ + sin δ \[u\]× about the axis direction u. The seed's
//! printed closed forms have typos; docs/model.md §3 re-derives the one kept here as a test, and every
//! quantity the model uses comes from the rotation itself.

/// A 3-vector in a corner frame.
pub type V3 = [f64; 3];

/// a · b.
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a − b.
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// The knuckle's points at one instant, relative to the body, in the corner frame (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CornerPose {
    /// Lower ball joint W (on the steering axis).
    pub ball_joint: V3,
    /// Strut top mount F (on the steering axis, fixed in the body).
    pub top_mount: V3,
    /// Wheel centre C.
    pub wheel_centre: V3,
    /// Unit spin axis of the wheel, pointing outboard.
    pub spin_axis: V3,
    /// Loaded wheel radius R_w.
    pub wheel_radius: f64,
}

/// The steering-axis angles and ground offsets of a [`CornerPose`] (ISO 8855 / SAE J670 definitions,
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

/// The steer-dependent geometry of one wheel at one δ (see [`CornerPose::steer`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteerGeometry {
    /// Height change of the lowest point of the turned wheel disc against δ = 0, m (negative: the
    /// wheel would sink into the road, so the corner is lifted).
    pub drop: f64,
    /// d drop/dδ, m/rad.
    pub drop_rate: f64,
    /// The turned wheel's lowest point (where the tyre forces act) less the ball joint, m.
    pub lever: V3,
    /// Unit axis direction u (W → F).
    pub axis: V3,
    /// The turned wheel's unit spin axis (its heading is `tie_rod::heading` of it).
    pub spin: V3,
}

impl SteerGeometry {
    /// The turned wheel's camber against the corner frame's y axis, top outboard positive: the spin
    /// axis' tilt, −asin e_z. For a pose of the linkage (its spin axis turned by the knuckle's
    /// rotation from rest) that is the camber change from travel and steer together.
    pub fn camber(&self) -> f64 {
        -self.spin[2].asin()
    }
}

impl CornerPose {
    /// Unit direction of the steering axis, W → F.
    pub fn axis(&self) -> V3 {
        self.axis_and_span().0
    }

    /// The axis' unit direction and 1/|F − W| (its rate with the arm needs both).
    pub fn axis_and_span(&self) -> (V3, f64) {
        let d = sub(self.top_mount, self.ball_joint);
        let inverse = 1.0 / dot(d, d).sqrt();
        ([d[0] * inverse, d[1] * inverse, d[2] * inverse], inverse)
    }

    /// The lowest point of the wheel disc of centre `c` and spin axis `e`: where it meets the road.
    fn lowest_point(&self, c: V3, e: V3) -> V3 {
        let s = (1.0 - e[2] * e[2]).max(1e-300).sqrt();
        let r = self.wheel_radius / s;
        [
            c[0] + r * e[2] * e[0],
            c[1] + r * e[2] * e[1],
            c[2] + r * (e[2] * e[2] - 1.0),
        ]
    }

    /// The contact point at δ = 0.
    pub fn contact(&self) -> V3 {
        self.lowest_point(self.wheel_centre, self.spin_axis)
    }

    /// Inclination, caster, scrub radius and caster trail of this pose.
    pub fn angles(&self) -> AxisAngles {
        let (w, f) = (self.ball_joint, self.top_mount);
        let height = f[2] - w[2];
        let p = self.contact();
        // Where the axis meets the plane z = p_z.
        let s = (p[2] - w[2]) / height;
        let ground = [w[0] + s * (f[0] - w[0]), w[1] + s * (f[1] - w[1])];
        AxisAngles {
            // The top mount sits above the ball joint (height > 0): atan of the ratio.
            inclination: ((w[1] - f[1]) / height).atan(),
            caster: ((w[0] - f[0]) / height).atan(),
            scrub_radius: p[1] - ground[1],
            caster_trail: ground[0] - p[0],
        }
    }

    /// The body-fixed point `r` of the knuckle after turning by δ (`sin_cos` = δ.sin_cos()).
    pub fn turned_point(&self, r: V3, sin_cos: (f64, f64)) -> V3 {
        let w = self.ball_joint;
        let d = Self::rotate(self.axis(), sub(r, w), sin_cos);
        [w[0] + d[0], w[1] + d[1], w[2] + d[2]]
    }

    /// R(δ) v, with (sin δ, cos δ) given.
    pub fn rotate(u: V3, v: V3, (s, c): (f64, f64)) -> V3 {
        let d = dot(u, v);
        let x = cross(u, v);
        let k = (1.0 - c) * d;
        [
            v[0] * c + k * u[0] + s * x[0],
            v[1] * c + k * u[1] + s * x[1],
            v[2] * c + k * u[2] + s * x[2],
        ]
    }

    /// The wheel turned by δ about the axis, with `sin_cos` = δ.sin_cos(): the drop of its lowest
    /// point, the drop's rate (by the envelope theorem the rate of the material point that is lowest,
    /// (u × (P − W))_z), the camber change and the lever of the tyre forces.
    pub fn steer(&self, sin_cos: (f64, f64)) -> SteerGeometry {
        self.steer_about(self.axis(), sin_cos)
    }

    /// [`CornerPose::steer`] with the axis direction `u` (= `self.axis()`) already known.
    pub fn steer_about(&self, u: V3, sin_cos: (f64, f64)) -> SteerGeometry {
        let w = self.ball_joint;
        let c = Self::rotate(u, sub(self.wheel_centre, w), sin_cos);
        let e = Self::rotate(u, self.spin_axis, sin_cos);
        let centre = [w[0] + c[0], w[1] + c[1], w[2] + c[2]];
        let low = self.lowest_point(centre, e);
        let lever = sub(low, w);
        SteerGeometry {
            drop: low[2] - self.contact()[2],
            drop_rate: cross(u, lever)[2],
            lever,
            axis: u,
            spin: e,
        }
    }

    /// The moment about the steering axis (positive turns the wheel towards +δ) of a force `force`
    /// (corner frame, N) at the turned contact point and a moment `aligning` about the vertical (N m):
    /// u · (lever × F) + u_z M_z.
    pub fn moment(steer: &SteerGeometry, force: V3, aligning: f64) -> f64 {
        dot(steer.axis, cross(steer.lever, force)) + steer.axis[2] * aligning
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pose with a vertical wheel of radius `r` standing on the origin and an axis of caster ν and
    /// inclination σ meeting the ground at (trail, −scrub, 0): the seed's parametrisation.
    fn from_angles(caster: f64, inclination: f64, trail: f64, scrub: f64, r: f64) -> CornerPose {
        let n = (1.0 + caster.tan().powi(2) + inclination.tan().powi(2)).sqrt();
        let u = [-caster.tan() / n, -inclination.tan() / n, 1.0 / n];
        let at = |s: f64| [trail + s * u[0], -scrub + s * u[1], s * u[2]];
        CornerPose {
            ball_joint: at(0.1),
            top_mount: at(0.7),
            wheel_centre: [0.0, 0.0, r],
            spin_axis: [0.0, 1.0, 0.0],
            wheel_radius: r,
        }
    }

    /// The original contact point after turning by δ.
    fn turned_contact(p: &CornerPose, delta: f64) -> V3 {
        p.turned_point(p.contact(), delta.sin_cos())
    }

    /// docs/model.md §3: the height of the turned contact point in closed form,
    /// z = (1 − cos δ)(s_a tan ν − s_b tan σ)/N² − sin δ (s_b tan ν + s_a tan σ)/N.
    fn closed_form(caster: f64, inclination: f64, trail: f64, scrub: f64, delta: f64) -> f64 {
        let (tn, ts) = (caster.tan(), inclination.tan());
        let n = (1.0 + tn * tn + ts * ts).sqrt();
        (1.0 - delta.cos()) * (trail * tn - scrub * ts) / (n * n)
            - delta.sin() * (scrub * tn + trail * ts) / n
    }

    #[test]
    fn the_angles_are_the_ones_the_pose_was_built_from() {
        let (nu, sigma) = (3f64.to_radians(), 13f64.to_radians());
        let a = from_angles(nu, sigma, 0.02, 0.01, 0.29).angles();
        assert!((a.caster - nu).abs() < 1e-12 && (a.inclination - sigma).abs() < 1e-12);
        assert!((a.caster_trail - 0.02).abs() < 1e-12 && (a.scrub_radius - 0.01).abs() < 1e-12);
    }

    #[test]
    fn closed_form_equals_rodrigues_within_forty_degrees() {
        for (nu, trail, scrub) in [(2.0f64, 0.02, 0.01), (6.0, 0.02, -0.02)] {
            let (nu, sigma) = (nu.to_radians(), 12.5f64.to_radians());
            let pose = from_angles(nu, sigma, trail, scrub, 0.295);
            for i in -40..=40 {
                let d = f64::from(i).to_radians();
                let z = turned_contact(&pose, d)[2];
                assert!(
                    (z - closed_form(nu, sigma, trail, scrub, d)).abs() < 1e-9,
                    "δ = {i}°"
                );
            }
        }
    }

    #[test]
    fn the_drop_rate_is_the_derivative_of_the_drop() {
        let pose = from_angles(0.05, 0.22, 0.018, 0.008, 0.295);
        for i in -40..=40 {
            let d = f64::from(i).to_radians();
            let e = 1e-6;
            let fd = (pose.steer((d + e).sin_cos()).drop - pose.steer((d - e).sin_cos()).drop)
                / (2.0 * e);
            assert!(
                (pose.steer(d.sin_cos()).drop_rate - fd).abs() < 1e-8,
                "δ = {i}°"
            );
        }
    }

    #[test]
    fn steering_lifts_the_corner_and_the_lift_returns_the_wheel() {
        let pose = from_angles(0.035, 0.218, 0.018, 0.008, 0.295);
        for deg in [2.0f64, 5.0, 15.0, 30.0] {
            let d = deg.to_radians();
            // Both wheels steered by δ (the right one mirrors the left): the axle rises either way.
            let (left, right) = (pose.steer(d.sin_cos()), pose.steer((-d).sin_cos()));
            assert!(left.drop + right.drop < 0.0, "{deg}°");
            // The weight moment of equal loads on both axes opposes the steer.
            assert!(left.drop_rate - right.drop_rate < 0.0, "{deg}°");
        }
        // Worked example: ν 3°, σ 13°, s_a 20 mm, s_b 10 mm, R_w 0.29 m at 20° → the wheel's lowest
        // point 2.58 mm down, the material contact point 1.78 mm, camber 1.76° top outboard.
        let ex = from_angles(3f64.to_radians(), 13f64.to_radians(), 0.02, 0.01, 0.29);
        let d = 20f64.to_radians();
        let g = ex.steer(d.sin_cos());
        assert!((g.drop + 2.58e-3).abs() < 0.05e-3, "{}", g.drop);
        assert!((turned_contact(&ex, d)[2].abs() - 1.78e-3).abs() < 0.05e-3);
        assert!(
            (g.camber().to_degrees() - 1.76).abs() < 0.05,
            "{}",
            g.camber().to_degrees()
        );
    }

    #[test]
    fn a_lateral_force_acts_on_the_trail_and_a_vertical_one_on_the_drop_rate() {
        let pose = from_angles(0.035, 0.218, 0.018, 0.008, 0.295);
        let g = pose.steer(0.0f64.sin_cos());
        let n = (1.0 + 0.035f64.tan().powi(2) + 0.218f64.tan().powi(2)).sqrt();
        // A force towards +y at the contact, behind the axis by the trail: M = −F s_a/N.
        let m = CornerPose::moment(&g, [0.0, 1000.0, 0.0], 0.0);
        assert!((m + 1000.0 * 0.018 / n).abs() < 1e-9, "{m}");
        let fz = CornerPose::moment(&g, [0.0, 0.0, 3000.0], 0.0);
        assert!((fz - 3000.0 * g.drop_rate).abs() < 1e-9);
        let mz = CornerPose::moment(&g, [0.0; 3], 10.0);
        assert!((mz - 10.0 / n).abs() < 1e-12);
    }
}
