//! Every output at a communication point as one [`Outputs`] value, from the state, the derivative's
//! by-products (`Aux`) and the inputs there: the kinematics the travel and the steer give, the
//! compliant parts, the running RMS and the online metrics. The variable table's generated
//! `write_outputs` copies it into the store.

use nalgebra::SVector;

use super::outputs::{
    Compliance, CornerCompliance, Front, Handling, Joint, Metrics, Outputs, Rear, Ride, Steering,
    Tyres,
};
use super::{KingpinFmu, settings_pull};
use crate::model::corner::Pose;
use crate::model::macpherson::CornerDynamics;
use crate::model::statics::Statics;
use crate::model::vehicle::{self, Aux, Inputs, STATES, SteerInput};
use crate::model::wheel_compliance::Parts;

impl KingpinFmu {
    /// Every output at time `t` from the current state, `aux` and `inputs` evaluated there (none
    /// before the parameters are read).
    pub(super) fn outputs(&self, t: f64, aux: &Aux, inputs: &Inputs) -> Option<Outputs> {
        let (Some(p), Some(s)) = (&self.params, &self.statics) else {
            return None;
        };
        let x = SVector::<f64, STATES>::from_column_slice(&self.x);
        let (steer, u) = (inputs.steer, inputs.speed);
        let from = self.settings.map_or(self.start_time, |s| {
            s.measurement_start.max(self.start_time)
        });
        let elapsed = t - from;
        let rms = |i: f64| {
            if elapsed > 0.0 {
                (i / elapsed).max(0.0).sqrt()
            } else {
                0.0
            }
        };
        let (sw, sw_rate) = match steer {
            SteerInput::Angle(a, rate) => (a, rate),
            SteerInput::Torque(_) => (x[vehicle::SW], x[vehicle::SW + 1]),
        };
        let spectral = self.spectrum.map_or([0.0; 3], |(_, v)| v);
        let poses = aux.front_poses();
        let kc = match &poses {
            Some(poses) => s.steering_kinematics_at(poses, sw),
            None => s.steering_kinematics([x[vehicle::ARM], x[vehicle::ARM + 1]], sw),
        };
        // The same arms with the rack centred: what the travel does, apart from the steer.
        let centred = kc.centred;
        let centred_camber = centred.map(|w| w.camber());
        Some(Outputs {
            ride: Ride {
                heave: x[vehicle::HEAVE],
                pitch: x[vehicle::PITCH],
                acceleration: [aux.accel[0], aux.accel[1], aux.accel[2]],
                seat_acceleration: aux.accel[7],
                rms: [rms(x[vehicle::RMS]), rms(x[vehicle::RMS + 1])],
                wk_rms: [rms(x[vehicle::WK_RMS]), rms(x[vehicle::WK_RMS + 1])],
                wk: aux.weighted,
                wk_rms_spectral: [spectral[0], spectral[1]],
                dynamic_load_spectral: spectral[2],
            },
            tyre: Tyres {
                load: aux.fz,
                deflection: aux.tyre_deflection,
                slip: aux.slip,
                lateral_force: aux.fy,
            },
            front: front(s, &x, aux, poses.as_ref(), &centred_camber),
            rear: Rear {
                travel: aux.rear_travel,
                camber: aux.rear_camber,
                track: s.rear_track_change(aux.rear_travel),
                roll_centre: p
                    .twist_beam
                    .roll_centre_at(p.track_rear / 2.0, p.rear_wheel_radius, aux.rear_travel)
                    .unwrap_or(s.roll_centres[1]),
            },
            steering: Steering {
                road_wheel_angle: [0, 1].map(|i| {
                    let (s, c) = aux.heading[i];
                    libm::atan2(s, c) + aux.compliance_steer[i]
                }),
                wheel_angle: sw,
                wheel_rate: sw_rate,
                kingpin_moment: aux.kingpin_moment,
                wheel_torque: aux.steering_torque,
                camber_from_steer: [0, 1].map(|i| aux.camber[i] - centred_camber[i]),
                lift: -[0, 1]
                    .map(|i| {
                        (poses.as_ref()).map_or(0.0, |k| k[i].contact[2] - centred[i].contact[2])
                    })
                    .iter()
                    .sum::<f64>()
                    / 2.0,
                toe: kc.toe,
                bump_steer: kc.bump_steer,
                bump_steer_difference: kc.bump_steer[0] - kc.bump_steer[1],
                roll_steer: kc.roll_steer,
                ratio: kc.ratio,
                tie_rod_force: aux.tie_rod_force,
                rack_force: aux.rack_force,
                ackermann: kc.ackermann,
            },
            handling: Handling {
                yaw_rate: x[vehicle::R],
                lateral_acceleration: aux.lateral_acceleration,
                lateral_velocity: x[vehicle::V],
                sideslip: libm::atan2(x[vehicle::V], u),
                roll: x[vehicle::ROLL],
                roll_rate: x[vehicle::NQ + vehicle::ROLL],
                overturning: aux.overturning,
                load_transfer: {
                    let total: f64 = aux.fz.iter().sum();
                    let right = aux.fz[1] + aux.fz[3];
                    if total > 0.0 {
                        (2.0 * right - total) / total
                    } else {
                        0.0
                    }
                },
                path: [x[vehicle::PATH], x[vehicle::PATH + 1], x[vehicle::PATH + 2]],
                distance: self.distance,
                road: inputs.road,
            },
            metrics: {
                let pull = &self.online.pull;
                let drift = pull.drift.unwrap_or_else(|| pull.since_release(&x));
                Metrics {
                    cones_hit: self.online.cones_touched.iter().filter(|c| **c).count() as f64,
                    peak_lateral_acceleration: self.online.peak_lateral_acceleration.value,
                    peak_load_transfer: self.online.peak_load_transfer.value,
                    residual_angle: if self.online.released.is_some() {
                        sw
                    } else {
                        0.0
                    },
                    return_time: self.online.return_time.unwrap_or(-1.0),
                    pull: [
                        match (settings_pull(self.settings), self.online.released) {
                            (true, None) => aux.steering_torque,
                            (true, Some(_)) => pull.holding_torque,
                            _ => 0.0,
                        },
                        drift[0],
                        drift[1],
                    ],
                }
            },
            compliance: s.compliance().map_or_else(Compliance::default, |c| {
                compliance_outputs(&c.parts(&aux.knuckle_loads))
            }),
        })
    }
}

/// The front corners' outputs, once the derivative has placed them (`poses`, from `aux.front`);
/// `centred_camber` the wheels' camber on the same arms with the rack centred.
fn front(
    s: &Statics,
    x: &SVector<f64, STATES>,
    aux: &Aux,
    poses: Option<&[Pose; 2]>,
    centred_camber: &[f64; 2],
) -> Front {
    let mut f = Front::default();
    if let Some(poses) = poses {
        for (i, k) in poses.iter().enumerate() {
            let rest = &s.rest()[i];
            f.arm[i] = x[vehicle::ARM + i];
            f.strut[i] = rest.strut_length - k.strut_length;
            f.strut_rate[i] = -k.strut_length_rate * x[vehicle::NQ + vehicle::ARM + i];
            f.travel[i] = k.wheel_centre[2] - rest.wheel_centre[2];
            f.camber[i] = centred_camber[i] - rest.camber();
            f.track[i] = k.contact[1] - rest.contact[1];
            f.recession[i] = k.wheel_centre[0] - rest.wheel_centre[0];
            (f.anti_dive[i], f.anti_lift[i]) = s.anti_pitch(k);
            f.motion_ratio[i] = CornerDynamics::motion_ratio(k);
            let a = k.axis_angles();
            f.inclination[i] = a.inclination;
            f.scrub[i] = a.scrub_radius;
            f.caster[i] = a.caster;
            f.caster_trail[i] = a.caster_trail;
        }
        f.roll_centre = s.front_roll_centre(poses).1;
    }
    f.compliance_steer = aux.compliance_steer;
    f.compliance_camber = aux.compliance_camber;
    f
}

/// The compliant parts in vehicle axes: the right corner's frame is the mirror image in y.
fn compliance_outputs(parts: &Parts) -> Compliance {
    let vehicle = |i: usize, v: [f64; 3]| if i == 0 { v } else { [v[0], -v[1], v[2]] };
    let corner = |i: usize| {
        let joint = |j: usize| Joint {
            deflection: vehicle(i, parts.deflection[i][j]),
            force: vehicle(i, parts.force[i][j]),
        };
        CornerCompliance {
            wheel_centre: vehicle(i, parts.centre[i]),
            lca_front: joint(0),
            lca_rear: joint(1),
            top_mount: joint(2),
        }
    };
    Compliance {
        fl: corner(0),
        fr: corner(1),
        rack_deflection: parts.rack.0,
        rack_force: parts.rack.1,
    }
}
