//! The export and import layers end to end on the oscillator, against closed forms: the free and the
//! step response of m ẍ + c ẋ + k x = F, the simulation loop with an input hook, a tunable parameter
//! changed mid-run, FMU states, and enumeration lookup by item name.
// Tests may fail loudly: unwrap/expect/panic are the assertions here.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use fmi::import::Instance;
use fmi::import::simulation::{self, Grid, Hooks, SimulationError};
use fmi::model_description::EnumerationError;
use oscillator::{FREE, INPUT, R, STEP};

/// x(t) of the underdamped oscillator released from x0 at rest (t ≥ 0).
fn free(m: f64, k: f64, c: f64, x0: f64, t: f64) -> f64 {
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    x0 * (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
}

/// Samples `position` at every communication point.
struct Positions(Vec<(f64, f64)>);

impl Hooks for Positions {
    fn sample(&mut self, inst: &mut Instance, _k: u64, t: f64) -> Result<(), SimulationError> {
        let mut x = [0.0];
        inst.get_real(&[R::Position as u32], &mut x)?;
        self.0.push((t, x[0]));
        Ok(())
    }
}

#[test]
fn free_response_matches_the_closed_form() {
    for fmu in common::both() {
        let mut inst = common::start(&fmu, "free", &[("mass", 2.0), ("damping", 3.0)], FREE);
        let mut rec = Positions(Vec::new());
        let grid = Grid {
            start: 0.0,
            stop: 3.0,
            step: 0.01,
        };
        simulation::run(&mut inst, &grid, &mut rec).unwrap();
        assert_eq!(rec.0.len(), 301);
        assert_eq!(rec.0.last().map(|p| p.0), Some(3.0));
        for &(t, x) in &rec.0 {
            let want = free(2.0, 100.0, 3.0, 1.0, t);
            assert!((x - want).abs() < 1e-9, "t = {t}: {x} against {want}");
        }
    }
}

#[test]
fn step_response_settles_at_the_static_deflection_and_the_step_time_is_hit() {
    for fmu in common::both() {
        // x0 = 0, F = 10 N from t = 0.505 s (inside a communication step and an internal step).
        let reals = [("initial_position", 0.0), ("step_time", 0.5055)];
        let mut inst = common::start(&fmu, "step", &reals, STEP);
        let mut rec = Positions(Vec::new());
        let grid = Grid {
            start: 0.0,
            stop: 2.0,
            step: 0.01,
        };
        simulation::run(&mut inst, &grid, &mut rec).unwrap();
        assert_eq!(rec.0.len(), 201);
        for &(t, x) in &rec.0 {
            // The step response is F/k (1 − free response of a unit release) shifted to the step time.
            let want = if t < 0.5055 {
                0.0
            } else {
                0.1 * (1.0 - free(1.0, 100.0, 2.0, 1.0, t - 0.5055))
            };
            assert!((x - want).abs() < 1e-9, "t = {t}: {x} against {want}");
        }
    }
}

/// Sets the `force` input before every step.
struct Push(Vec<f64>);

impl Hooks for Push {
    fn before_step(&mut self, inst: &mut Instance, t: f64) -> Result<(), SimulationError> {
        inst.set_real(&[R::Force as u32], &[if t < 1.0 { 0.0 } else { 50.0 }])?;
        Ok(())
    }
    fn sample(&mut self, inst: &mut Instance, _k: u64, _t: f64) -> Result<(), SimulationError> {
        let mut x = [0.0];
        inst.get_real(&[R::Position as u32], &mut x)?;
        self.0.push(x[0]);
        Ok(())
    }
}

#[test]
fn inputs_set_before_each_step_drive_the_model() {
    for fmu in common::both() {
        let reals = [("initial_position", 0.0), ("damping", 20.0)];
        let mut inst = common::start(&fmu, "push", &reals, INPUT);
        let mut rec = Push(Vec::new());
        let grid = Grid {
            start: 0.0,
            stop: 4.0,
            step: 0.05,
        };
        simulation::run(&mut inst, &grid, &mut rec).unwrap();
        assert_eq!(rec.0[20], 0.0, "no force before t = 1 s");
        // Critically damped (c = 2√(km)): x = F/k (1 − (1 + ω τ) e^(−ω τ)), τ = t − 1 s, ω = 10/s.
        let tau: f64 = 3.0;
        let want = 0.5 * (1.0 - (1.0 + 10.0 * tau) * (-10.0 * tau).exp());
        let last = rec.0.last().copied().unwrap();
        assert!((last - want).abs() < 1e-9, "{last} against {want}");
    }
}

#[test]
fn a_discarded_step_ends_the_run_with_the_fmu_s_reason() {
    for fmu in common::both() {
        let mut inst = common::start(&fmu, "unstable", &[("damping", -50.0)], FREE);
        let grid = Grid {
            start: 0.0,
            stop: 10.0,
            step: 0.1,
        };
        match simulation::run(&mut inst, &grid, &mut Positions(Vec::new())) {
            Err(SimulationError::Discarded { time, messages }) => {
                assert!(time > 0.0 && time < 10.0, "{time}");
                assert!(
                    messages.iter().any(|m| m.contains("left ±1000 m")),
                    "{messages:?}"
                );
            }
            other => panic!("expected a discarded step, got {other:?}"),
        }
    }
}

#[test]
fn a_tunable_parameter_changed_mid_run_changes_the_next_step() {
    for fmu in common::both() {
        let run = |change: bool| {
            let mut inst = common::start(&fmu, "tune", &[], FREE);
            let mut x = [0.0];
            for k in 0..100 {
                if change && k == 50 {
                    inst.set_real(&[R::Mass as u32], &[4.0]).unwrap();
                }
                inst.do_step(k as f64 * 0.01, 0.01).unwrap();
            }
            inst.get_real(&[R::Position as u32], &mut x).unwrap();
            x[0]
        };
        assert_ne!(run(false), run(true));
        // Fixed parameters are refused after initialization, with the reason.
        let mut inst = common::start(&fmu, "fixed", &[], FREE);
        let err = inst.set_real(&[R::Stiffness as u32], &[50.0]).unwrap_err();
        assert!(err.to_string().contains("stiffness"), "{err}");
    }
}

#[test]
fn fmu_states_repeat_a_trajectory_bit_for_bit() {
    for fmu in common::both() {
        let mut inst = common::start(&fmu, "state", &[], FREE);
        inst.do_step(0.0, 0.3).unwrap();
        let state = inst.get_state().unwrap();
        let bytes = inst.serialize_state(&state).unwrap();
        let mut x = [0.0; 2];
        inst.do_step(0.3, 0.4).unwrap();
        inst.get_real(&[R::Position as u32], &mut x[..1]).unwrap();
        inst.set_state(&state).unwrap();
        inst.do_step(0.3, 0.4).unwrap();
        inst.get_real(&[R::Position as u32], &mut x[1..]).unwrap();
        assert_eq!(x[0].to_bits(), x[1].to_bits());
        let mut other = common::start(&fmu, "other", &[], FREE);
        let restored = other.deserialize_state(&bytes).unwrap();
        other.set_state(&restored).unwrap();
        let mut y = [0.0];
        other.do_step(0.3, 0.4).unwrap();
        other.get_real(&[R::Position as u32], &mut y).unwrap();
        assert_eq!(y[0].to_bits(), x[0].to_bits());
    }
}

#[test]
fn enumeration_items_are_looked_up_by_name() {
    for fmu in common::both() {
        let md = fmu.model_description();
        assert_eq!(md.enumeration_value("excitation", "step"), Ok(STEP));
        assert_eq!(md.enumeration_value("excitation", "input"), Ok(INPUT));
        let err = md.enumeration_value("excitation", "sine").unwrap_err();
        assert_eq!(
            err,
            EnumerationError::NoItem {
                item: "sine".into(),
                items: vec!["free".into(), "step".into(), "input".into(), "hang".into()],
            }
        );
        assert_eq!(
            err.to_string(),
            "\"sine\" is not one of free, step, input, hang"
        );
        assert!(matches!(
            md.enumeration_value("mass", "x"),
            Err(EnumerationError::NotEnumeration(_))
        ));
        assert!(matches!(
            md.enumeration_value("nothing", "x"),
            Err(EnumerationError::NoVariable(_))
        ));
    }
}
