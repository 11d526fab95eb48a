//! Twist-beam rear axle geometry (docs/model.md §2): two trailing arms joined by a cross beam that
//! twists. In bounce the axle turns about the line through its two pivots, as trailing arms do; in
//! roll each arm turns about the line from its own pivot to the beam's shear centre, so the wheel
//! carrier's front-view instant centre is where that line crosses the wheel's transverse plane. The
//! roll centre, the camber in roll and the lateral scrub of the contact point all follow from it.
//!
//! Front view at the wheel centre's longitudinal station, vehicle axes: y outboard from the
//! centreline, z up from the ground, for the left side (the right is its mirror image).

use serde::{Deserialize, Serialize};

/// The twist beam's hardpoints (static, relative to the ground and the centreline), m.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TwistBeam {
    /// Height of the arms' body pivots above the ground.
    pub pivot_height: f64,
    /// Lateral distance of each pivot from the centreline.
    pub pivot_lateral: f64,
    /// Longitudinal distance from the pivots back to the wheel centres.
    pub arm_length: f64,
    /// Longitudinal distance from the pivots back to the beam's shear centre (0: the beam at the
    /// pivots, pure trailing arms; `arm_length`: the beam on the wheel axis, a rigid axle).
    pub beam_offset: f64,
    /// Height of the beam's shear centre above the ground.
    pub shear_centre_height: f64,
}

impl TwistBeam {
    /// The wheel carrier's front-view instant centre in roll, (y, z): the pivot–shear-centre line
    /// produced to the wheel station, a fraction τ = arm_length/beam_offset of the way from the
    /// pivot (y = pivot_lateral, z = pivot_height) to the shear centre (y = 0, z = shear height).
    /// `None` for pure trailing arms (beam_offset = 0), whose instant centre is at infinity.
    pub fn instant_centre(&self) -> Option<[f64; 2]> {
        if self.beam_offset <= 0.0 {
            return None;
        }
        let tau = self.arm_length / self.beam_offset;
        Some([
            self.pivot_lateral * (1.0 - tau),
            self.pivot_height + tau * (self.shear_centre_height - self.pivot_height),
        ])
    }

    /// Contact point's lateral movement (outboard) per unit of the wheel's roll travel, and the
    /// wheel's camber change (top outboard) per unit of it, for a contact point `half_track` out:
    /// a rotation about the instant centre (y_ic, z_ic) by ρ/(t/2 − y_ic) moves the contact by
    /// z_ic/(t/2 − y_ic) sideways and turns the wheel top inboard. Pure trailing arms: (0, 0), and
    /// the line from the contact point through the instant centre is the ground (roll centre at 0).
    pub fn roll_rates(&self, half_track: f64) -> (f64, f64) {
        match self.instant_centre() {
            Some([y, z]) => {
                let arm = half_track - y;
                (z / arm, -1.0 / arm)
            }
            None => {
                // τ → ∞: the instant centre recedes along the pivot–shear-centre direction.
                let slope = (self.shear_centre_height - self.pivot_height) / -self.pivot_lateral;
                (-slope, 0.0)
            }
        }
    }

    /// The axle's kinematic roll centre height above the ground: where the line from the contact
    /// point through the instant centre crosses the centreline, (t/2) × the lateral rate.
    pub fn roll_centre_height(&self, half_track: f64) -> f64 {
        half_track * self.roll_rates(half_track).0
    }

    /// The roll centre's height above the ground line through the two contact points with the
    /// wheels `travel` (left, right) up against the body, by the beam's construction at that
    /// position: each arm turns about the pivot line until its wheel centre has risen by its
    /// travel; the cross beam turns with the arms' mean (it twists by their difference), carrying
    /// the shear centre; each carrier's instant centre is its pivot–shear-centre line at its wheel's
    /// station, and the lines from the contact points (`wheel_radius` below the wheel centres)
    /// through them meet at the roll centre. In bounce the instant centres rise with the wheels, so
    /// the height above the ground stays close to the static one. `None` for pure trailing arms.
    pub fn roll_centre_at(
        &self,
        half_track: f64,
        wheel_radius: f64,
        travel: [f64; 2],
    ) -> Option<f64> {
        if self.beam_offset <= 0.0 {
            return None;
        }
        // Side view about the pivot line (x forward, z up): the wheel centre at (−l_a, R − z_p).
        // Turned about the pivot until it has risen by z it is at (−√(r² − (l_z + z)²), l_z + z),
        // r the lever's length: the branch through the design position, where the lever points
        // back (clamped at the lever's reach).
        let lever = [-self.arm_length, wheel_radius - self.pivot_height];
        let r2 = lever[0] * lever[0] + lever[1] * lever[1];
        let r = r2.sqrt();
        let wheel = travel.map(|z| {
            let height = (lever[1] + z).clamp(-r, r);
            [-(r2 - height * height).max(0.0).sqrt(), height]
        });
        // The cross beam turns with the arms' mean angle: its direction bisects the two arms'
        // turns (cos β, sin β) = (l·w, l × w)/r², whose angles differ by far less than π.
        let turned = wheel.map(|w| {
            [
                (lever[0] * w[0] + lever[1] * w[1]) / r2,
                (lever[0] * w[1] - lever[1] * w[0]) / r2,
            ]
        });
        let sum = [turned[0][0] + turned[1][0], turned[0][1] + turned[1][1]];
        let norm = (sum[0] * sum[0] + sum[1] * sum[1]).sqrt();
        let (c, s) = (sum[0] / norm, sum[1] / norm);
        let base = [
            -self.beam_offset,
            self.shear_centre_height - self.pivot_height,
        ];
        let shear = [base[0] * c - base[1] * s, base[0] * s + base[1] * c];
        // Front view (y lateral, z up from the static ground) of each side's contact point and
        // instant centre; the right side is the mirror image.
        let side = |i: usize, sign: f64| {
            let w = wheel[i];
            let tau = w[0] / shear[0];
            let ic = [
                sign * self.pivot_lateral * (1.0 - tau),
                self.pivot_height + tau * shear[1],
            ];
            let contact = [sign * half_track, self.pivot_height + w[1] - wheel_radius];
            (contact, [ic[0] - contact[0], ic[1] - contact[1]])
        };
        Some(crate::model::roll_centre_height(
            side(0, 1.0),
            side(1, -1.0),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn beam(offset: f64) -> TwistBeam {
        TwistBeam {
            pivot_height: 0.30,
            pivot_lateral: 0.60,
            arm_length: 0.45,
            beam_offset: offset,
            shear_centre_height: 0.26,
        }
    }

    #[test]
    fn the_limits_are_trailing_arms_and_a_rigid_axle() {
        // Beam on the wheel axis: a rigid axle rolling about the shear centre; the wheels keep
        // their camber to the road (camber to the body = −roll travel/(t/2)).
        let rigid = beam(0.45);
        assert_eq!(rigid.instant_centre(), Some([0.0, 0.26]));
        assert!((rigid.roll_centre_height(0.728) - 0.26).abs() < 1e-12);
        assert!((rigid.roll_rates(0.728).1 + 1.0 / 0.728).abs() < 1e-12);
        // Level pivots and shear centre with the beam at the pivots: trailing arms, the roll centre
        // on the ground and no camber against the body.
        let arms = TwistBeam {
            shear_centre_height: 0.30,
            ..beam(0.0)
        };
        assert_eq!(arms.roll_rates(0.728), (0.0, 0.0));
        // A beam close to the pivots tends to the trailing-arm limit.
        let near = TwistBeam {
            shear_centre_height: 0.30,
            ..beam(1e-6)
        };
        assert!(near.roll_centre_height(0.728).abs() < 1e-5);
    }

    #[test]
    fn the_roll_centre_lies_on_the_line_from_the_contact_point_through_the_instant_centre() {
        let b = beam(0.12);
        let [y, z] = b.instant_centre().unwrap_or([f64::NAN; 2]);
        let h = b.roll_centre_height(0.728);
        // Collinear: (0, h), (y, z) and (0.728, 0).
        let cross = (y - 0.728) * (h - 0.0) - (z - 0.0) * (0.0 - 0.728);
        assert!(cross.abs() < 1e-12, "{cross}");
        assert!(h > 0.0 && h < 0.3, "{h}");
    }
}
