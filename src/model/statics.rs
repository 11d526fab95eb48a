//! What a parameter set fixes before the first derivative call (docs/model.md §1–4): the static
//! loads and preloads, each front corner's mechanism and its rest pose, the steering's sign and
//! on-centre ratio, the roll axis; and the rig readings of the front axle at any arm angles and
//! steering-wheel angle (toe, bump and roll steer, ratio, Ackermann, roll centre, anti-dive).
//! Every refusal names the parameter that makes the car impossible.

use crate::model::ParameterError;
use crate::model::compliance::{Joints, front_axle};
use crate::model::corner::{self, Corner, Pose, Wheel};
use crate::model::kingpin::V3;
use crate::model::lanes::Pair;
use crate::model::linear_handling::G;
use crate::model::macpherson::{CornerDynamics, RowConstants};
use crate::model::tyre;
use crate::model::vehicle::VehicleParams;
use crate::model::wheel_compliance::WheelCompliance;

/// Values fixed by the parameters: static loads, preloads, positions and the roll axis (computed
/// once).
#[derive(Debug, Clone)]
pub struct Statics {
    /// Static tyre loads fl, fr, rl, rr, N.
    pub loads: [f64; 4],
    /// Sprung mass (incl. seat), kg.
    pub sprung_mass: f64,
    pub(crate) body_mass: f64,
    /// Corner positions (x ahead of the sprung CG, y left), m.
    pub corners: [[f64; 2]; 4],
    pub(crate) body_cg: [f64; 2],
    pub(crate) lambda_free: [f64; 2],
    pub(crate) rest: [Pose; 2],
    pub(crate) front: [CornerDynamics; 2],
    /// Both front corners' mechanisms (`front`'s), solved together on the hot path.
    pub(crate) front_pair: Corner<Pair>,
    /// Both front corners' constants of their rows of the equations of motion.
    pub(crate) front_rows: RowConstants<Pair>,
    /// The body rows' block of the mass matrix with the front unsprung masses
    /// ([`crate::model::vehicle::body_block`]).
    pub(crate) body_block: [[f64; 3]; 3],
    /// The front wheels' compliance about the static loads (none when every joint is rigid).
    pub(crate) compliance: Option<WheelCompliance>,
    /// Rack travel towards the left per radian of steering-wheel angle, m/rad: the rack gain with
    /// the sign that makes a positive steering-wheel angle turn left, whichever side of the axle the
    /// rack is on.
    pub rack: f64,
    /// The overall steering ratio on centre at the design position, dθ_sw over the mean dδ.
    pub ratio: f64,
    /// Front track and wheelbase, m (for the Ackermann rule and the roll steer).
    pub(crate) track: f64,
    pub(crate) wheelbase: f64,
    /// The anti-dive and anti-lift percentages per unit of side-view slope:
    /// 100 l/h × the front brake share, and 100 l/h (front-wheel drive).
    pub(crate) anti_pitch: [f64; 2],
    /// Static kinematic roll-centre heights front, rear, m.
    pub roll_centres: [f64; 2],
    /// Height of the roll axis (through the two roll centres) under the sprung CG: the axis the
    /// roll coordinate φ turns about, m.
    pub roll_axis_height: f64,
    /// Sprung CG height above the roll axis h, m.
    pub roll_arm: f64,
    /// Σ m_u (r_w − h_ra): the unsprung masses' lateral inertia lever about the roll axis, kg m.
    pub(crate) unsprung_roll_lever: f64,
    /// Σ m_u (r_w − h_ra)², kg m².
    pub(crate) unsprung_roll_inertia: f64,
    /// Rear: contact lateral movement and camber per unit of roll travel (`TwistBeam::roll_rates`).
    pub(crate) rear_roll_rates: (f64, f64),
    /// Each tyre's slip angle in straight running at rest (fl, fr, rl, rr: the front wheels' static
    /// toe, the rear wheels' none), rad: the origin of the lagged slips `vehicle::LAG`, so that the
    /// zero state stays the static equilibrium.
    pub(crate) rest_slip: [f64; 4],
}

/// The steering's kinematics at one state (`Statics::steering_kinematics`), fl and fr.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SteeringKinematics {
    /// Toe-in (ISO 8855: the wheel's front turned inboard positive), rad.
    pub toe: [f64; 2],
    /// d toe/d wheel-centre travel, rad/m.
    pub bump_steer: [f64; 2],
    /// d road-wheel angle/d body roll (seed eq 46's C_δφ), rad/rad.
    pub roll_steer: [f64; 2],
    /// d steering-wheel angle/d road-wheel angle.
    pub ratio: [f64; 2],
    /// Ackermann percentage, 100 (cot δ_o − cot δ_i) l/w.
    pub ackermann: f64,
    /// Ackermann error: the outer wheel's angle less the one exact Ackermann gives for the inner
    /// wheel's, acot(cot δ_i + w/l), rad (positive: towards parallel steer).
    pub ackermann_error: f64,
    /// Each wheel at the same travel with the rack centred: what the travel does, apart from the
    /// steer.
    pub centred: [Wheel; 2],
}

/// The mean road-wheel angle (as a steering-wheel angle through the on-centre ratio) below which the
/// Ackermann outputs are interpolated between their values at ± this angle, rad: on centre the
/// cotangent rule is 0/0.
const ACKERMANN_REFERENCE: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Standard name of each corner, for messages.
const CORNER_NAMES: [&str; 4] = ["fl", "fr", "rl", "rr"];

impl VehicleParams {
    /// Static loads, preloads and positions; errors name the offending parameter.
    pub fn statics(&self) -> Result<Statics, ParameterError> {
        self.checked_statics().map_err(ParameterError)
    }

    fn checked_statics(&self) -> Result<Statics, String> {
        let l = self.wheelbase;
        if self.cg_to_front <= 0.0 || self.cg_to_front >= l {
            return Err(format!(
                "vehicle.cg_to_front_axle ({} m) must lie within vehicle.wheelbase ({l} m)",
                self.cg_to_front
            ));
        }
        let unsprung = [
            self.front[0].unsprung_mass,
            self.front[1].unsprung_mass,
            self.rear[0].unsprung_mass,
            self.rear[1].unsprung_mass,
        ];
        let sprung = self.mass - unsprung.iter().sum::<f64>();
        let body_mass = sprung - self.seat_mass;
        if body_mass <= 0.1 * self.mass {
            return Err(format!(
                "vehicle.mass ({} kg) leaves no sprung body once the unsprung and seat masses are taken",
                self.mass
            ));
        }
        // The springs' preloads carry equal loads left and right (a corner-weighted car).
        let b = l - self.cg_to_front;
        let wf = self.mass * G * b / (2.0 * l);
        let wr = self.mass * G * self.cg_to_front / (2.0 * l);
        self.check_front_corners()?;
        let tf = [
            self.front[0].half_track(1.0),
            self.front[1].half_track(-1.0),
        ];
        let tr = self.track_rear / 2.0;
        let rear_unsprung = unsprung[2] + unsprung[3];
        let a_s = (self.mass * self.cg_to_front - rear_unsprung * l) / sprung;
        let corners = [[a_s, tf[0]], [a_s, -tf[1]], [a_s - l, tr], [a_s - l, -tr]];
        // The body's CG sits where the whole car's CG stays on the centreline.
        let lateral: f64 = (0..4).map(|i| unsprung[i] * corners[i][1]).sum();
        let body_cg = [
            -self.seat_mass * self.seat_position[0] / body_mass,
            -(self.seat_mass * self.seat_position[1] + lateral) / body_mass,
        ];
        let mut front = Vec::with_capacity(2);
        for (i, name) in CORNER_NAMES.iter().take(2).enumerate() {
            let dynamics = self.front_corner(i, wf).map_err(|e| e.0)?;
            let rest = dynamics.corner.solve(0.0, 0.0);
            if rest.strut_length_rate.abs() < 1e-6 || rest.velocity(rest.wheel_centre)[2] <= 0.0 {
                return Err(format!(
                    "suspension.{name}: this geometry does not move the wheel up when the arm rotates up"
                ));
            }
            front.push(dynamics);
        }
        let front = [front[0], front[1]];
        // The wheels' compliance about the static loads, when a joint is compliant (§3.4).
        let joints = [self.front[0].joints, self.front[1].joints];
        let compliance =
            if joints.iter().all(Joints::is_rigid) && self.steering.rack_mount_rate.is_infinite() {
                None
            } else {
                let (axle, loads) = front_axle(&front, joints, self.steering.rack_mount_rate)?;
                Some(WheelCompliance::of(&axle, &axle.linearised(loads)?, &loads))
            };
        let rest = [0, 1].map(|i| front[i].corner.solve(0.0, 0.0));
        let lambda_free = [0, 1].map(|i| front[i].free_length());
        // The pinion meshes on whichever side of the rack turns the car left for a positive angle.
        let rack = rest[0].heading_rates().2.signum() * self.steering.rack_gain;
        self.check_rack_travel(&front, rack)?;
        let front_rc = front_roll_centre(&rest).1;
        let rear_rc = self.twist_beam.roll_centre_height(tr);
        if !front_rc.is_finite() || !rear_rc.is_finite() {
            return Err("suspension: the roll centre is not defined (the arm line is parallel to the strut's normal, or the twist beam's instant centre lies on its contact point)".into());
        }
        let roll_axis_height = front_rc + (rear_rc - front_rc) * a_s / l;
        let wheel_heights = [
            self.front[0].wheel_radius(),
            self.front[1].wheel_radius(),
            self.rear_wheel_radius,
            self.rear_wheel_radius,
        ];
        let unsprung_moment: f64 = (0..4).map(|i| unsprung[i] * wheel_heights[i]).sum();
        let sprung_height = (self.mass * self.cg_height - unsprung_moment) / sprung;
        let roll_arm = sprung_height - roll_axis_height;
        let unsprung_roll_lever: f64 = (0..4)
            .map(|i| unsprung[i] * (wheel_heights[i] - roll_axis_height))
            .sum();
        let unsprung_roll_inertia: f64 = (0..4)
            .map(|i| unsprung[i] * (wheel_heights[i] - roll_axis_height).powi(2))
            .sum();
        let roll_stiffness = self.roll_stiffness_with_tyres();
        let toppling = (sprung * roll_arm + unsprung_roll_lever) * G;
        if roll_stiffness <= toppling {
            return Err(format!(
                "roll stiffness {roll_stiffness:.0} N m/rad does not exceed the toppling moment {toppling:.0} N m/rad of the body on its roll axis (vehicle.cg_height {} m): the body would fall over",
                self.cg_height
            ));
        }
        let mut statics = Statics {
            loads: [wf, wf, wr, wr],
            sprung_mass: sprung,
            body_mass,
            corners,
            body_cg,
            lambda_free,
            rest,
            front_pair: Corner::pair(&front[0].corner, &front[1].corner),
            front_rows: RowConstants::pair(&front[0], &front[1]),
            body_block: [[0.0; 3]; 3],
            front,
            compliance,
            rack,
            ratio: 0.0,
            track: tf[0] + tf[1],
            wheelbase: self.wheelbase,
            anti_pitch: [
                100.0 * self.wheelbase / self.cg_height * self.front_brake_fraction,
                100.0 * self.wheelbase / self.cg_height,
            ],
            roll_centres: [front_rc, rear_rc],
            roll_axis_height,
            roll_arm,
            unsprung_roll_lever,
            unsprung_roll_inertia,
            rear_roll_rates: self.twist_beam.roll_rates(tr),
            rest_slip: [rest_slip(0, &rest[0]), rest_slip(1, &rest[1]), 0.0, 0.0],
        };
        statics.ratio = on_centre_ratio(&statics)?;
        statics.body_block = crate::model::vehicle::body_block(self, &statics);
        Ok(statics)
    }

    /// Each front corner's hardpoints as the model needs them (a loaded wheel radius of 100 to
    /// 1000 mm, the wheel centres on the front axle at x = 0, at least 200 mm of half track), its
    /// joints' rates, and the rack mount's rate.
    fn check_front_corners(&self) -> Result<(), String> {
        for (i, side) in [(0, 1.0), (1, -1.0)] {
            let radius = self.front[i].wheel_radius();
            if !(0.1..=1.0).contains(&radius) {
                return Err(format!(
                    "suspension.{}.wheel_center.z ({:.1} mm) gives a loaded wheel radius of {:.1} mm (100 to 1000 mm): the hardpoints' origin is on the ground",
                    CORNER_NAMES[i],
                    self.front[i].hardpoints.wheel_center[2] * 1e3,
                    radius * 1e3
                ));
            }
            // The front wheel centres are the front axle: x = 0, where the wheelbase starts.
            let x = self.front[i].hardpoints.wheel_center[0];
            if x.abs() > 1e-3 {
                return Err(format!(
                    "suspension.{}.wheel_center.x ({:.1} mm): the front wheel centres are the front axle, x = 0 within 1 mm (move the other hardpoints by {:.1} mm instead)",
                    CORNER_NAMES[i],
                    x * 1e3,
                    -x * 1e3
                ));
            }
            let y = self.front[i].hardpoints.wheel_center[1];
            if self.front[i].half_track(side) < 0.2 {
                return Err(format!(
                    "suspension.{}.wheel_center.y ({:.1} mm) puts the wheel's contact point {:.1} mm outboard of the centre plane (at least 200 mm; the right corner's y are negative, ISO 8855)",
                    CORNER_NAMES[i],
                    y * 1e3,
                    self.front[i].half_track(side) * 1e3
                ));
            }
            self.front[i]
                .joints
                .check(&format!("suspension.{}", CORNER_NAMES[i]))?;
        }
        let rack_mount = self.steering.rack_mount_rate;
        if rack_mount.is_nan() || rack_mount <= 0.0 {
            return Err(format!(
                "steering.rack_mount_rate = {rack_mount} N/m: a rate is positive (inf for a rigid mount)"
            ));
        }
        Ok(())
    }

    /// The rack's travel over the lock keeps both tie rods short of their toggle.
    fn check_rack_travel(&self, front: &[CornerDynamics; 2], rack: f64) -> Result<(), String> {
        let lock = self.steering.lock();
        for i in 0..2 {
            for j in -20..=20 {
                let theta = lock * f64::from(j) / 20.0;
                let side = if i == 0 { 1.0 } else { -1.0 };
                let t = front[i].corner.solve(0.0, side * rack * theta);
                if !t.reached || t.tie_rod().0.abs() < 1e-3 {
                    return Err(format!(
                        "steering.rack_travel ({} m) takes suspension.{}'s tie rod past its toggle at {:.1} mm of rack travel: shorten the travel or move the tie-rod joints",
                        self.steering.rack_travel,
                        CORNER_NAMES[i],
                        rack * theta * 1e3
                    ));
                }
            }
        }
        Ok(())
    }

    /// Front corner `i`'s mechanism and dynamic description under the static load `load`, with the
    /// tyre's other static forces on it (`static_tyre_force`); errors say why it cannot be
    /// assembled.
    pub fn front_corner(&self, i: usize, load: f64) -> Result<CornerDynamics, ParameterError> {
        let c = &self.front[i];
        let side = if i == 0 { 1.0 } else { -1.0 };
        let corner = Corner::new(&c.corner_points(side), c.static_toe, c.static_camber)
            .map_err(|e| ParameterError(format!("suspension.{}: {e}", CORNER_NAMES[i])))?;
        let (static_force, static_aligning) =
            self.static_tyre_force(i, &corner.solve(0.0, 0.0), load);
        Ok(CornerDynamics {
            corner,
            strut_stiffness: c.strut_stiffness,
            strut_damping: c.strut_damping,
            unsprung_mass: c.unsprung_mass,
            wheel_roll_inertia: self.wheel_roll_inertia,
            tyre_stiffness: self.tyre_stiffness[i],
            tyre_damping: self.tyre_damping,
            static_load: load,
            static_force,
            static_aligning,
        })
    }

    /// The tyre's force on front corner `i`'s knuckle (corner frame) and its aligning moment at
    /// the design position `rest` under the load `load`, as `derivative` computes them in straight
    /// running: the slip the static toe gives, the camber thrust of the static camber, and the
    /// drive less the rolling resistance (the front wheels drive against f_r m g).
    fn static_tyre_force(&self, i: usize, rest: &Pose, load: f64) -> (V3, f64) {
        let side = if i == 0 { 1.0 } else { -1.0 };
        let heading = wheel_heading(rest.spin);
        let slip = rest_slip(i, rest);
        let fy = self.tyres[i].force(self.tyre_model, slip, load)
            + side
                * self.tyres[i].camber_stiffness
                * rest.camber()
                * tyre::in_contact(self.tyre_stiffness[i], load);
        let fx = self.rolling_resistance * (self.mass * G / 2.0 - load);
        let fy = side * fy;
        (
            knuckle_force(heading, fx, fy, load),
            -self.pneumatic_trail * fy,
        )
    }

    /// Use the static loads as the tyres' nominal loads (the cornering stiffness parameters are at the
    /// static load).
    pub fn set_nominal_tyre_loads(&mut self) {
        let front = self.front_static_load();
        let rear = self.mass * G * self.cg_to_front / (2.0 * self.wheelbase);
        for (i, t) in self.tyres.iter_mut().enumerate() {
            t.nominal_load = if i < 2 { front } else { rear };
        }
    }

    /// Tyre understeer gradient at the static loads, rad/(m/s²), with the lateral forces acting the
    /// pneumatic trail t behind each axle: K = m [(b + t)/C_f − (a − t)/C_r]/L, C the axle cornering
    /// stiffness (sum of its tyres, road wheel). Camber, roll steer and the steering axis are left
    /// out: this is the closed form the manoeuvres' automatic amplitudes and driver use.
    pub fn understeer_gradient(&self) -> f64 {
        let (l, a, t) = (self.wheelbase, self.cg_to_front, self.pneumatic_trail);
        let cf = self.tyres[0].cornering_stiffness + self.tyres[1].cornering_stiffness;
        let cr = self.tyres[2].cornering_stiffness + self.tyres[3].cornering_stiffness;
        self.mass * ((l - a + t) / cf - (a - t) / cr) / l
    }

    /// The front track at the design position with the wheels straight ahead, m: between the
    /// contact points' centres (ISO 8855), from the hardpoints.
    pub fn track_front(&self) -> f64 {
        self.front[0].half_track(1.0) + self.front[1].half_track(-1.0)
    }

    /// Static load of each front tyre, N.
    pub fn front_static_load(&self) -> f64 {
        self.mass * G * (self.wheelbase - self.cg_to_front) / (2.0 * self.wheelbase)
    }

    /// The linearised roll stiffness per axle (½ t² × the mean wheel rate of its sides, + bar) in
    /// series with the tyres' roll stiffness ½ t² k_t, summed over both axles: what the coupled
    /// model shows in steady roll.
    pub fn roll_stiffness_with_tyres(&self) -> f64 {
        let load = self.front_static_load();
        let rate = |i: usize| {
            self.front_corner(i, load)
                .map_or(f64::NAN, |c| c.wheel_rate())
        };
        let front_rate = (rate(0) + rate(1)) / 2.0;
        let rear_rate = (self.rear[0].wheel_rate + self.rear[1].wheel_rate) / 2.0;
        let kf = 0.5 * self.track_front().powi(2) * front_rate + self.arb_front;
        let kr = 0.5 * self.track_rear.powi(2) * rear_rate + self.arb_rear;
        let kt = |i: usize| (self.tyre_stiffness[i] + self.tyre_stiffness[i + 1]) / 2.0;
        let tf = 0.5 * self.track_front().powi(2) * kt(0);
        let tr = 0.5 * self.track_rear.powi(2) * kt(2);
        kf * tf / (kf + tf) + kr * tr / (kr + tr)
    }
}

impl Statics {
    /// The front kinematic roll centre with the corners at `k` (fl, fr): its position along the
    /// ground line through the front contact points from their midpoint (left positive) and its
    /// height above that line, m ([`crate::model::roll_centre`]).
    pub fn front_roll_centre(&self, k: &[Pose; 2]) -> (f64, f64) {
        front_roll_centre(k)
    }

    /// Anti-dive and anti-lift of the front corner at `k`, % (SAE J670; W. F. Milliken,
    /// D. L. Milliken, *Race Car Vehicle Dynamics*, SAE 1995, ch. 17): the side-view slope
    /// tan θ = v_x/v_z of the path of the point where the force enters the knuckle, against h/l,
    /// times the axle's share of the force. Braking acts at the contact patch (outboard brakes),
    /// the drive at the wheel centre (inboard drive shafts), all of it on the front axle.
    pub fn anti_pitch(&self, k: &Pose) -> (f64, f64) {
        let (p, c) = (k.velocity(k.contact), k.velocity(k.wheel_centre));
        (
            self.anti_pitch[0] * p[0] / p[2],
            self.anti_pitch[1] * c[0] / c[2],
        )
    }

    /// Front corner `i`'s dynamic description (its mechanism, strut, masses, tyre).
    pub fn front_dynamics(&self, i: usize) -> &CornerDynamics {
        &self.front[i]
    }

    /// Front corner `i`'s pose with its arm at `omega` and the steering wheel at `theta` (the rack
    /// free of its stops).
    pub fn front_wheel(&self, i: usize, omega: f64, theta: f64) -> Pose {
        let side = if i == 0 { 1.0 } else { -1.0 };
        self.front[i].corner.solve(omega, side * self.rack * theta)
    }

    /// Road-wheel angles fl, fr (ISO 8855 steer angles against the body, left positive) with the
    /// arms at `omega` and the steering wheel at `theta`.
    pub fn road_wheel_angles(&self, omega: [f64; 2], theta: f64) -> [f64; 2] {
        let wheels = [0, 1].map(|i| {
            let rack = [1.0, -1.0][i] * self.rack * theta;
            self.front[i].corner.wheels_at(omega[i], [rack])
        });
        road_wheel_angles_of(&wheels)[0]
    }

    /// The wheels with the corners as the poses `k` have them, turned on to each steering-wheel
    /// angle of `thetas`, and the tangents of their road-wheel angles.
    fn turned_to<const N: usize>(
        &self,
        k: &[Pose; 2],
        thetas: [f64; N],
    ) -> ([[f64; 2]; N], [[Wheel; N]; 2]) {
        let racks = [0, 1].map(|i| thetas.map(|theta| [1.0, -1.0][i] * self.rack * theta));
        let wheels = self.front_pair.wheels_from(k, racks);
        let tangents =
            std::array::from_fn(|n| [0, 1].map(|i| road_wheel_tangent(i, wheels[i][n].spin)));
        (tangents, wheels)
    }

    /// What a K&C rig reads off the steering at arms `omega` and steering-wheel angle `theta`
    /// (docs/model.md §3.2): toe, bump steer, roll steer, ratio and the Ackermann percentage and
    /// error.
    pub fn steering_kinematics(&self, omega: [f64; 2], theta: f64) -> SteeringKinematics {
        let k = [0, 1].map(|i| self.front_wheel(i, omega[i], theta));
        self.steering_kinematics_at(&k, theta)
    }

    /// [`Statics::steering_kinematics`] with the corners' poses `k` already solved at that state
    /// (as `derivative` leaves them in [`crate::model::vehicle::Aux`]).
    pub fn steering_kinematics_at(&self, k: &[Pose; 2], theta: f64) -> SteeringKinematics {
        let mut out = SteeringKinematics::default();
        for (i, pose) in k.iter().enumerate() {
            let (heading, arm, rack) = pose.heading_rates();
            let travel = pose.velocity(pose.wheel_centre)[2];
            // In both corner frames a positive heading is toe-out.
            out.toe[i] = -heading;
            out.bump_steer[i] = -arm / travel;
            // Body roll φ moves the left contact point −y_l φ and the right one +|y_r| φ against
            // the body: dδ/dφ = side · arm · (∓ |y|)/(∂P_z/∂Ω).
            out.roll_steer[i] = -arm * self.corners[i][1].abs() / pose.velocity(pose.contact)[2];
            out.ratio[i] = 1.0 / (rack * self.rack);
        }
        // Each wheel's angle from its straight-ahead value at the current travel, as its tangent
        // tan(δ − δ_0) = (t − t_0)/(1 + t t_0): the cotangent rule needs no angle but the error's.
        let from = |t: [f64; 2], straight: [f64; 2]| {
            self.ackermann([0, 1].map(|j| (t[j] - straight[j]) / (1.0 + t[j] * straight[j])))
        };
        // Near centre the cotangents' difference is 0/0 and magnifies any left–right difference of
        // the ratios: between ± the reference the straight line between the values there, at the
        // current travel, which the cotangent rule meets at both ends (continuous in θ and in the
        // travel).
        let reference = ACKERMANN_REFERENCE * self.ratio;
        [out.ackermann, out.ackermann_error] = if theta.abs() < reference {
            let ([straight, right, left], wheels) = self.turned_to(k, [0.0, -reference, reference]);
            out.centred = wheels.map(|w| w[0]);
            let (right, left) = (from(right, straight), from(left, straight));
            let w = 0.5 * (theta / reference + 1.0);
            [0, 1].map(|j| right[j] + w * (left[j] - right[j]))
        } else {
            let ([straight], wheels) = self.turned_to(k, [0.0]);
            out.centred = wheels.map(|w| w[0]);
            from([0, 1].map(|i| road_wheel_tangent(i, k[i].spin)), straight)
        };
        out
    }

    /// The Ackermann percentage and error of the road-wheel angles whose tangents are `t` (fl, fr,
    /// each from its straight-ahead value): the inner wheel is the one on the side of the turn
    /// (t_l + t_r = sin(δ_l + δ_r)/(cos δ_l cos δ_r) has the sign of δ_l + δ_r). The error is the
    /// outer wheel's angle less the one whose cotangent is the inner's plus w/l.
    fn ackermann(&self, t: [f64; 2]) -> [f64; 2] {
        let (inner, outer) = if t[0] + t[1] > 0.0 {
            (t[0], t[1])
        } else {
            (-t[1], -t[0])
        };
        let (l, w) = (self.wheelbase, self.track);
        let ideal = 1.0 / (1.0 / inner + w / l);
        [
            100.0 * (1.0 / outer - 1.0 / inner) * l / w,
            libm::atan2(outer - ideal, 1.0 + outer * ideal),
        ]
    }

    /// The front wheels' compliance about the static loads (none when every joint is rigid).
    pub fn compliance(&self) -> Option<&WheelCompliance> {
        self.compliance.as_ref()
    }

    /// The front corners' poses at the design position, fl and fr.
    pub fn rest(&self) -> &[Pose; 2] {
        &self.rest
    }

    /// The rear contact points' lateral movement against the body (outboard positive, rl, rr) with
    /// the wheels `travel` up: the twist beam's scrub per unit of its roll travel ±(s_l − s_r)/2.
    pub fn rear_track_change(&self, travel: [f64; 2]) -> [f64; 2] {
        let lateral = self.rear_roll_rates.0 * (travel[0] - travel[1]) / 2.0;
        [lateral, -lateral]
    }
}

/// Each placement's road-wheel angles fl, fr (ISO 8855, left positive) of the wheels `wheels`
/// (fl, fr, each at N placements).
fn road_wheel_angles_of<const N: usize>(wheels: &[[Wheel; N]; 2]) -> [[f64; 2]; N] {
    std::array::from_fn(|k| [0, 1].map(|i| [1.0, -1.0][i] * corner::heading(wheels[i][k].spin)))
}

/// The tangent of front wheel `i`'s road-wheel angle (ISO 8855, left positive) with the spin axis
/// `e`: the heading's, tan atan(−e_x/e_y) ([`corner::heading`]), the right corner's mirrored.
fn road_wheel_tangent(i: usize, e: V3) -> f64 {
    [1.0, -1.0][i] * (-e[0] / e[1])
}

/// The wheel's heading against the body (corner frame: its front turned outboard positive) as
/// (sin, cos), from its spin axis `e`.
pub(crate) fn wheel_heading(e: V3) -> (f64, f64) {
    let n = (e[0] * e[0] + e[1] * e[1]).sqrt();
    (-e[0] / n, e[1] / n)
}

/// Front wheel `i`'s slip angle (ISO, vehicle axes) in straight running at the pose `rest`: its
/// road-wheel angle (the right corner's frame is mirrored).
fn rest_slip(i: usize, rest: &Pose) -> f64 {
    let side = if i == 0 { 1.0 } else { -1.0 };
    let heading = wheel_heading(rest.spin);
    side * libm::atan2(heading.0, heading.1)
}

/// A tyre's force on the knuckle in the corner frame: the longitudinal force `fx` along the
/// wheel's heading (sin, cos) on the ground, the lateral `fy` (corner frame, outboard positive)
/// square to it, and the vertical load `fz`.
pub(crate) fn knuckle_force((sd, cd): (f64, f64), fx: f64, fy: f64, fz: f64) -> V3 {
    [fx * cd - fy * sd, fx * sd + fy * cd, fz]
}

/// The on-centre ratio of the finished linkage (steering-wheel over mean road-wheel angle, from a
/// central difference), checked to turn both wheels into the turn, so that the Ackermann readings
/// are defined: each wheel's angle at the band's ends has the steering's sign.
fn on_centre_ratio(statics: &Statics) -> Result<f64, String> {
    // The on-centre ratio, from the finished linkage.
    let e = 1e-6;
    let plus = statics.road_wheel_angles([0.0; 2], e);
    let minus = statics.road_wheel_angles([0.0; 2], -e);
    let ratio = 4.0 * e / (plus[0] - minus[0] + plus[1] - minus[1]);
    // The steering turns both wheels into the turn, so the Ackermann readings are defined: each
    // wheel's angle at the band's ends has the steering's sign.
    let band = ACKERMANN_REFERENCE * ratio;
    let straight = statics.road_wheel_angles([0.0; 2], 0.0);
    for sign in [1.0, -1.0] {
        let at = statics.road_wheel_angles([0.0; 2], sign * band);
        for i in 0..2 {
            let turn = sign * (at[i] - straight[i]);
            if !(ratio.is_finite() && ratio > 0.0 && turn > 0.0) {
                return Err(format!(
                    "suspension.{}: a steering-wheel angle of {:.1}° (5° of mean steer through the on-centre ratio {:.2}) turns this wheel by {:.2}°, the other way: the tie-rod joints do not steer the front wheels together",
                    CORNER_NAMES[i],
                    (sign * band).to_degrees(),
                    ratio,
                    (at[i] - straight[i]).to_degrees(),
                ));
            }
        }
    }
    Ok(ratio)
}

/// The front kinematic roll centre with the corners at `k` (fl, fr), as (lateral position, height): in
/// the body's front view, each contact point moves square to the line from it through its
/// instant centre, so the lines square to the contact points' front-view velocities meet at the
/// roll centre (the point a lateral force at the contact points acts through on the body without
/// working on the arms, SAE J670); its height is measured square to the ground line through the
/// two contact points. The corner frames share the vehicle's origin; the right is the mirror.
fn front_roll_centre(k: &[Pose; 2]) -> (f64, f64) {
    let line = |i: usize, side: f64| {
        let p = k[i].contact;
        let v = k[i].velocity(p);
        ([side * p[1], p[2]], [-side * v[2], v[1]])
    };
    crate::model::roll_centre(line(0, 1.0), line(1, -1.0))
}
