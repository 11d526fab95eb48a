//! The front wheels' compliance as the equations of motion use it (docs/model.md §3.4): the
//! compliant axle's linearisation about its static equilibrium ([`Axle::linearised`]) cut to the
//! wheels' heading and camber per unit of the tyres' loads, with the wheel centres' movement and
//! the joints' deflections and forces for the outputs.

use crate::model::compliance::{Axle, Bushing, JOINT_READINGS, Linearised, Loads};
use crate::model::kingpin::V3;

/// The front wheels' compliance steer and camber per unit of their tyres' loads about the static
/// equilibrium, as the equations of motion use it (docs/model.md §3.4): rows the heading and the
/// camber of the left, then the right wheel, columns the tyre's force at the contact point (x, y,
/// z) and its moment about z on the left, then the right knuckle, all in the corner frames; from
/// [`Axle::linearised`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelCompliance {
    /// ∂(heading, camber)/∂(F_x, F_y, F_z, M_z), rad/N and rad/(N m), column by column: each
    /// load's rates of (heading fl, camber fl, heading fr, camber fr).
    matrix: [[f64; 4]; 8],
    /// The loads the matrix is taken about: the static tyre force and aligning moment per corner.
    pub reference: [[f64; 4]; 2],
    /// The same columns for the outputs, stored column by column (each one load's rates): the
    /// wheel centres (x, y, z of the left, then the right corner), m/N and m/(N m).
    centre: [[f64; 6]; 8],
    /// The same columns for the joints' deflections ([`JOINT_READINGS`]), column by column.
    deflection: [[f64; JOINT_READINGS]; 8],
    /// The joints' deflections under the reference loads, m.
    rest: [f64; JOINT_READINGS],
    /// Each corner's joints with their axes, and the rack mount's rate ([`Axle::joints`]).
    joints: ([[(Bushing, V3); 3]; 2], f64),
}

/// The compliant parts of the front axle under the tyre loads ([`WheelCompliance::parts`]), corner
/// frames.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Parts {
    /// The wheel centres' movement from where the reference loads put them, m.
    pub centre: [V3; 2],
    /// The deflections of the arm's front bushing, its rear bushing and the top mount, m.
    pub deflection: [[V3; 3]; 2],
    /// The force each of them passes to the body, k δ in its own axes (none for a rigid one), N.
    pub force: [[V3; 3]; 2],
    /// The rack's displacement along the vehicle's y (left positive) and the force its mounting
    /// passes to the body, m and N.
    pub rack: (f64, f64),
}

impl WheelCompliance {
    /// The wheels' part of `linear` about the static loads `statics`, with the joints of `axle`.
    pub fn of(axle: &Axle, linear: &Linearised, statics: &[Loads; 2]) -> WheelCompliance {
        const ROWS: [usize; 4] = [0, 1, 5, 6];
        const CENTRE: [usize; 6] = [2, 3, 4, 7, 8, 9];
        const COLUMNS: [usize; 8] = [0, 1, 2, 5, 9, 10, 11, 14];
        WheelCompliance {
            matrix: COLUMNS.map(|c| ROWS.map(|r| linear.matrix[(r, c)])),
            reference: statics.map(|l| [l.contact[0], l.contact[1], l.contact[2], l.moment[2]]),
            centre: COLUMNS.map(|c| CENTRE.map(|r| linear.matrix[(r, c)])),
            deflection: COLUMNS.map(|c| std::array::from_fn(|r| linear.joints[(r, c)])),
            rest: linear.rest,
            joints: axle.joints(),
        }
    }

    /// The wheel centres' compliant movement and the joints' deflections and forces under the tyre
    /// loads `loads` (as [`WheelCompliance::response`] takes them).
    pub fn parts(&self, loads: &[[f64; 4]; 2]) -> Parts {
        let d = self.change(loads);
        let centre = columns_times(&self.centre, &d);
        let moved = columns_times(&self.deflection, &d);
        let joint = |r: usize| self.rest[r] + moved[r];
        let mut parts = Parts::default();
        let (bushings, rack_rate) = &self.joints;
        for (i, corner) in bushings.iter().enumerate() {
            parts.centre[i] = [0, 1, 2].map(|k| centre[3 * i + k]);
            for (j, (bushing, axis)) in corner.iter().enumerate() {
                let delta = [0, 1, 2].map(|k| joint(9 * i + 3 * j + k));
                parts.deflection[i][j] = delta;
                if !bushing.is_rigid() {
                    parts.force[i][j] = bushing.force(delta, *axis).map(|f| -f);
                }
            }
        }
        let rack = joint(JOINT_READINGS - 1);
        let force = if rack_rate.is_finite() {
            rack_rate * rack
        } else {
            0.0
        };
        parts.rack = (rack, force);
        parts
    }

    /// The loads less the reference, [F_x, F_y, F_z, M_z] of the left then the right corner.
    fn change(&self, loads: &[[f64; 4]; 2]) -> [f64; 8] {
        let mut d = [0.0; 8];
        for i in 0..2 {
            for k in 0..4 {
                d[4 * i + k] = loads[i][k] - self.reference[i][k];
            }
        }
        d
    }

    /// The left wheel's compliance steer (vehicle z) and camber per newton of a lateral tyre force
    /// on both front wheels the same way, with its aligning moment −`trail` F_y (the right wheel's
    /// are the mirror image), rad/N: the loop gains the effective cornering stiffness follows from,
    /// C_eff = C_t / (1 − C_t K − C_γ K_γ).
    pub fn in_phase_gains(&self, trail: f64) -> (f64, f64) {
        // One newton outboard on each corner's frame y, the right's the mirror of the left's.
        let [left, right] = [1.0, -1.0].map(|side| [0.0, side, 0.0, -trail * side]);
        let [l, r] = [(0, left), (1, right)].map(|(k, unit)| self.response_rates(k, &unit));
        (l[0] + r[0], l[2] + r[2])
    }

    /// The rates of (heading fl, heading fr, camber fl, camber fr) per unit of the load `unit` on
    /// corner `k` (its contact force x, y, z and moment about z, corner frame): the matrix's
    /// columns of that corner.
    pub fn response_rates(&self, k: usize, unit: &[f64; 4]) -> [f64; 4] {
        let [steer_fl, camber_fl, steer_fr, camber_fr] =
            columns_times(&std::array::from_fn(|c| self.matrix[4 * k + c]), unit);
        [steer_fl, steer_fr, camber_fl, camber_fr]
    }

    /// The change of each wheel's (heading, camber) under the tyre loads `loads` (per corner the
    /// contact force x, y, z and the moment about z, corner frames).
    pub fn response(&self, loads: &[[f64; 4]; 2]) -> [(f64, f64); 2] {
        let [steer_fl, camber_fl, steer_fr, camber_fr] =
            columns_times(&self.matrix, &self.change(loads));
        [(steer_fl, camber_fl), (steer_fr, camber_fr)]
    }
}

/// The matrix whose columns are `columns` times `d`, one column after the other: each reading's
/// sum runs over the loads in their order as a row's would (from −0.0, as `f64`'s `Sum` does),
/// while the readings go two to a register.
fn columns_times<const N: usize, const M: usize>(
    columns: &[[f64; N]; M],
    d: &[f64; M],
) -> [f64; N] {
    let mut out = [-0.0; N];
    for (column, dk) in columns.iter().zip(d) {
        for (o, m) in out.iter_mut().zip(column) {
            *o += m * dk;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use crate::fmu::default_vehicle;

    /// The rates read off the matrix's columns against the difference of two responses, the
    /// loads moved on one corner at a time.
    #[test]
    fn the_response_rates_are_the_responses_difference() {
        let p = default_vehicle();
        let s = p.statics().unwrap_or_else(|e| panic!("{e:?}"));
        let c = s
            .compliance()
            .unwrap_or_else(|| panic!("the preset's joints are compliant"));
        let unit = [120.0, -850.0, 40.0, 35.0];
        for k in 0..2 {
            let mut loads = c.reference;
            for (l, u) in loads[k].iter_mut().zip(unit) {
                *l += u;
            }
            let [r, base] = [c.response(&loads), c.response(&c.reference)];
            let difference = [
                r[0].0 - base[0].0,
                r[1].0 - base[1].0,
                r[0].1 - base[0].1,
                r[1].1 - base[1].1,
            ];
            let rates = c.response_rates(k, &unit);
            for (m, (a, b)) in rates.iter().zip(difference).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-12 * b.abs().max(1e-9),
                    "corner {k}, reading {m}: {a} from the columns, {b} from the responses"
                );
            }
            assert!(rates.iter().any(|r| r.abs() > 1e-6), "{rates:?}");
        }
    }
}
