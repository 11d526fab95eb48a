//! Every tyre's slip angle against the kinematic slip of its contact patch, rebuilt from the FMU's
//! other outputs in the ISO 7401 step: the patch moves with the body (v + h_ra φ̇ + x_i r, the
//! contact points h_ra below the roll axis) and against it by the suspension's scrub, here the
//! numerical time derivative of each corner's own track-change output, and its slip is
//! δ_i − atan2(lateral, u − y_i r). Independent of the model's analytic ∂P_y/∂(travel).
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

#[test]
fn each_tyre_slips_as_its_contact_patch_moves_scrub_included() {
    let fmu = common::load();
    let p = kingpin::fmu::default_vehicle();
    let s = p.statics().unwrap();
    let mut inst = common::start(
        &fmu,
        "slip",
        &[],
        kingpin::fmu::variables::manoeuvre::ISO7401_STEP,
    );
    let names = [
        "handling.lateral_velocity",
        "handling.yaw_rate",
        "handling.roll_rate",
        "steering.road_wheel_angle_fl",
        "steering.road_wheel_angle_fr",
        "suspension.fl.track_change",
        "suspension.fr.track_change",
        "suspension.rl.track_change",
        "suspension.rr.track_change",
        "tyre.fl.slip_angle",
        "tyre.fr.slip_angle",
        "tyre.rl.slip_angle",
        "tyre.rr.slip_angle",
        "vehicle.speed",
    ];
    let vrs: Vec<u32> = names.iter().map(|n| inst.lookup(n).unwrap().0).collect();
    let h = 1e-3;
    let rows = common::run(&mut inst, &vrs, 0.0, h, 3000);
    // Corner positions from the CG (x ahead, y left) and which way is outboard.
    let (a, b) = (p.cg_to_front, p.wheelbase - p.cg_to_front);
    let corner = [
        (a, p.track_front() / 2.0, 1.0),
        (a, -p.track_front() / 2.0, -1.0),
        (-b, p.track_rear / 2.0, 1.0),
        (-b, -p.track_rear / 2.0, -1.0),
    ];
    let mut worst = [0.0f64; 4];
    let mut peak = [0.0f64; 4];
    let mut scrub_share = [0.0f64; 4];
    for k in 1..rows.len() - 1 {
        let (row, before, after) = (&rows[k], &rows[k - 1], &rows[k + 1]);
        let (v, r, roll_rate, u) = (row[0], row[1], row[2], row[13]);
        for (i, &(x, y, outboard)) in corner.iter().enumerate() {
            let delta = if i < 2 { row[3 + i] } else { 0.0 };
            let scrub = outboard * (after[5 + i] - before[5 + i]) / (2.0 * h);
            let lateral = v + s.roll_axis_height * roll_rate + x * r + scrub;
            let kinematic = delta - lateral.atan2(u - y * r);
            let slip = row[9 + i];
            worst[i] = worst[i].max((slip - kinematic).abs());
            peak[i] = peak[i].max(slip.abs());
            scrub_share[i] = scrub_share[i].max(scrub.abs() / u);
        }
    }
    for i in 0..4 {
        eprintln!(
            "tyre {i}: largest difference {:.2e} rad of a peak slip {:.2e} rad; the scrub alone reaches {:.2e} rad",
            worst[i], peak[i], scrub_share[i]
        );
        // The rear contact points move as their track change says (measured 2.7e-8 rad: the
        // central difference of the track change); a steered front wheel's lowest point also
        // slides round the rim as it cambers, which its slip (of the material point) rightly
        // leaves out (measured 0.39 % of the peak).
        let limit = if i < 2 { 0.005 * peak[i] } else { 5e-8 };
        assert!(worst[i] < limit, "tyre {i}: {} of {}", worst[i], peak[i]);
        // The scrub matters at every corner, far above what is left: a scrub term off by a
        // fraction shows (at the front it is 4.6–6 times the rim's share, at the rear 10⁴ times
        // the bound).
        let above = if i < 2 { 3.0 * worst[i] } else { 1e3 * limit };
        assert!(
            scrub_share[i] > above,
            "tyre {i}: the scrub reaches {} rad, {} is left",
            scrub_share[i],
            worst[i]
        );
    }
}
