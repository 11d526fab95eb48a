//! Steering system (docs/model.md §3.2): the rack and pinion, and the torque-controlled column used by
//! the release test. The pinion turns with the steering wheel and moves the rack by the rack gain c
//! per radian; the tie rods (`tie_rod`) turn the wheels. The column carries the steering-wheel
//! inertia, damping and friction, with the wheels' kingpin moments reaching it through the rack.

use serde::{Deserialize, Serialize};

/// Speed scale of the Coulomb-friction smoothing tanh(ω/ω_s), rad/s: small against steering rates of
/// interest, large enough to keep the column equation smooth for a fixed-step integrator.
pub const FRICTION_SPEED: f64 = 0.02;

/// Steering parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Steering {
    /// Rack gain c: rack travel per radian of pinion (steering-wheel) angle, m/rad.
    pub rack_gain: f64,
    /// Rack travel from centre to either lock, m.
    pub rack_travel: f64,
    /// Inertia at the steering wheel (wheel, column, rack and road wheels reflected), kg m².
    pub inertia: f64,
    /// Viscous damping at the steering wheel, N m s/rad.
    pub damping: f64,
    /// Coulomb friction at the steering wheel, N m (smoothed by tanh over `friction_speed`).
    pub friction: f64,
    /// Speed scale of the friction smoothing, rad/s.
    pub friction_speed: f64,
    /// Lateral rate of the rack housing's mounting on the subframe, N/m (infinite: rigid; the
    /// compliance rig, `crate::model::compliance`).
    pub rack_mount_rate: f64,
}

impl Steering {
    /// The steering-wheel angle at either lock, rad.
    pub fn lock(&self) -> f64 {
        self.rack_travel / self.rack_gain
    }

    /// Column acceleration in torque control: driver torque plus the kingpin moments reflected to the
    /// wheel, less damping and smoothed Coulomb friction.
    pub fn acceleration(&self, driver_torque: f64, reflected_kingpin: f64, rate: f64) -> f64 {
        (driver_torque + reflected_kingpin
            - self.damping * rate
            - self.friction * (rate / self.friction_speed).tanh())
            / self.inertia
    }
}
