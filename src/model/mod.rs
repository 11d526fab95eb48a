//! The vehicle model as plain Rust: parameter structs, states, derivative functions and outputs. No
//! FMI types live here; `crate::fmu` maps FMU variables onto these.

pub mod comfort;
pub mod compliance;
pub mod compliance_rig;
pub mod compliance_steer;
pub mod corner;
pub mod equilibrium;
mod ground_forces;
pub mod kinematics;
pub mod kingpin;
pub mod lanes;
pub mod linear_handling;
pub mod logan;
pub mod macpherson;
pub mod manoeuvres;
pub mod quarter_car;
pub mod ride_spectrum;
pub mod road;
pub mod solver;
pub mod statics;
pub mod steering;
pub mod twist_beam;
pub mod tyre;
pub mod vehicle;
pub mod wheel_compliance;

/// The kinematic roll centre in front view, in the ground line's axes: each side is (contact point,
/// direction of the line from it through its instant centre), left then right; the roll centre is
/// where the two lines meet. Returns its position along the ground line through the two contact
/// points from their midpoint (towards the left contact point positive) and its height square to
/// that line.
pub fn roll_centre(left: ([f64; 2], [f64; 2]), right: ([f64; 2], [f64; 2])) -> (f64, f64) {
    let ((pl, dl), (pr, dr)) = (left, right);
    let det = dl[0] * dr[1] - dl[1] * dr[0];
    let s = ((pr[0] - pl[0]) * dr[1] - (pr[1] - pl[1]) * dr[0]) / det;
    let rc = [pl[0] + s * dl[0], pl[1] + s * dl[1]];
    let g = [pl[0] - pr[0], pl[1] - pr[1]];
    let n = libm::hypot(g[0], g[1]);
    let mid = [(pl[0] + pr[0]) / 2.0, (pl[1] + pr[1]) / 2.0];
    (
        ((rc[0] - mid[0]) * g[0] + (rc[1] - mid[1]) * g[1]) / n,
        ((rc[1] - pr[1]) * g[0] - (rc[0] - pr[0]) * g[1]) / n,
    )
}

/// The kinematic roll centre's height above the ground line ([`roll_centre`]).
pub fn roll_centre_height(left: ([f64; 2], [f64; 2]), right: ([f64; 2], [f64; 2])) -> f64 {
    roll_centre(left, right).1
}

/// A parameter set the model cannot run with; the message names the parameters and their values.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct ParameterError(pub String);
