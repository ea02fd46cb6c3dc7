//! `ExponentialStepper::step_fixed` (the dimensions as constants, what the roll FMUs call) is
//! the same arithmetic as `step` (dimensions at run time): the same bits, at large roll angles,
//! several substeps per step and a road that moves; and dimensions that are not the model's
//! fall back to `step` (the same bits again), never a wrong or panicking step.

use ride_comfort::integrate::{ExponentialStepper, OdeModel, SemiLinear};
use ride_comfort::models::roll::{Roll1Dof, Roll3Dof};

/// The default relative tolerance of the ODE FMUs, and a tight one (more substeps).
const TOLERANCES: [f64; 2] = [1e-8, 1e-12];

/// Runs `steps` steps of `dt` with `step` and with `fixed` from x0 on a road that moves by
/// steep lines (slopes up to 2 rad/s), and returns the largest angle reached; asserts that
/// every state after every step is the same in both bit for bit.
fn same_bits<M: SemiLinear + OdeModel>(
    model: &M,
    x0: &[f64],
    rtol: f64,
    dt: f64,
    steps: usize,
    fixed: impl Fn(&mut ExponentialStepper, &mut [f64], &[f64; 2], &[f64; 2]),
) -> f64 {
    let nominal = OdeModel::nominal(model);
    let mut general = ExponentialStepper::new(model, rtol, &nominal).unwrap();
    let mut constant = general.clone();
    let (mut x, mut y) = (x0.to_vec(), x0.to_vec());
    let mut peak = 0.0f64;
    for k in 0..steps {
        let t = k as f64 * dt;
        let u0 = [0.2 * (3.0 * t).sin(), 0.15 * (2.0 * t + 1.0).sin()];
        let r = [0.6 * (3.0 * t).cos(), 0.3 * (2.0 * t + 1.0).cos()];
        general.step(model, dt, &mut x, &u0, &r).unwrap();
        fixed(&mut constant, &mut y, &u0, &r);
        let (a, b): (Vec<u64>, Vec<u64>) = (
            x.iter().map(|v| v.to_bits()).collect(),
            y.iter().map(|v| v.to_bits()).collect(),
        );
        assert_eq!(a, b, "rtol {rtol}, dt {dt}, step {k}: {x:?} vs {y:?}");
        peak = peak.max(x[0].abs());
    }
    peak
}

#[test]
fn roll_1dof_fixed_dimensions_give_the_same_bits() {
    let mut car = Roll1Dof::example_26_11();
    car.axles[1].anti_roll_bar_stiffness = 3000.0;
    let x0 = car.state_from(0.25, -0.8, [0.0, 0.0]);
    for rtol in TOLERANCES {
        // 1 ms: one substep; 0.1 s: several (rate bound ~ 13 1/s, theta 0.5 at rtol 1e-8).
        for (dt, steps) in [(1e-3, 600), (0.1, 30)] {
            let peak = same_bits(&car, &x0, rtol, dt, steps, |s, x, u0, r| {
                s.step_fixed::<_, 2, 2, 1>(&car, dt, x, u0, r).unwrap()
            });
            assert!(peak > 0.24, "large angles: {peak}");
            // Dimensions that are not the model's: the general step.
            same_bits(&car, &x0, rtol, dt, steps, |s, x, u0, r| {
                s.step_fixed::<_, 3, 2, 1>(&car, dt, x, u0, r).unwrap()
            });
        }
    }
}

#[test]
fn roll_3dof_reduced_fixed_dimensions_give_the_same_bits() {
    let mut car = Roll3Dof::example_26_12();
    car.tires[0].tire_damping = 300.0;
    let x0 = car.state_from([0.1, 0.02, -0.01], [-0.4, 0.3, 0.0], [0.0, 0.0]);
    for (dt, steps) in [(1e-3, 300), (0.1, 20)] {
        same_bits(&car, &x0, 1e-8, dt, steps, |s, x, u0, r| {
            s.step_fixed::<_, 6, 2, 0>(&car, dt, x, u0, r).unwrap()
        });
    }
}

/// A state of the wrong length is refused with an error, not a panic.
#[test]
fn a_state_of_the_wrong_length_is_refused() {
    let car = Roll1Dof::example_26_11();
    let mut stepper = ExponentialStepper::new(&car, 1e-8, &OdeModel::nominal(&car)).unwrap();
    let mut x = [0.1, 0.0, 0.0];
    let (u0, r) = ([0.0; 2], [0.0; 2]);
    assert!(stepper
        .step_fixed::<_, 2, 2, 1>(&car, 1e-3, &mut x, &u0, &r)
        .is_err());
    assert!(stepper.step(&car, 1e-3, &mut x[..2], &u0[..1], &r).is_err());
}
