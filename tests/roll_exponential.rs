//! Exponential stepping of the roll models (issue 13, `integrate::exponential`) against an
//! independent Dormand-Prince integration at rtol 1e-12 of the same equations and the same
//! road (the master's road: on each communication step the line through the value and slope at
//! its start). Large roll angles (phi up to about 0.3 rad) from a non-rest start, on a steep
//! version of the Example 26.11 ramp, at communication steps of 0.1 ms to 100 ms.
//!
//! Requirement (issue 13): within 1e-8 of the peak at the default tolerance (rtol 1e-8).

use ride_comfort::integrate::{
    Dopri5, ExponentialError, ExponentialStepper, OdeModel, Road, SemiLinear, Tolerances,
};
use ride_comfort::models::roll::{Roll1Dof, Roll3Dof};

/// The default relative tolerance of the ODE FMUs.
const RTOL: f64 = 1e-8;
/// The front slope ramps to ALPHA_T over RAMP seconds from t = 0.05 s, the rear DELAY later
/// (Example 26.11's 5 deg in 10 m at 30 m/s made ten times steeper and larger: 0.2 rad in
/// 0.1 s; 2.7 m wheelbase at 30 m/s).
const ALPHA_T: f64 = 0.2;
const RAMP: f64 = 0.1;
const START: f64 = 0.05;
const DELAY: f64 = 0.09;
/// Simulated time \[s\]: the ramp and three roll periods after it.
const END: f64 = 3.0;

/// (alpha, alpha') of one axle at t.
fn ramp(t: f64, start: f64) -> (f64, f64) {
    let u = (t - start) / RAMP;
    if u < 0.0 {
        (0.0, 0.0)
    } else if u < 1.0 {
        (ALPHA_T * u, ALPHA_T / RAMP)
    } else {
        (ALPHA_T, 0.0)
    }
}

fn road_at(t: f64) -> ([f64; 2], [f64; 2]) {
    let ((a1, r1), (a2, r2)) = (ramp(t, START), ramp(t, START + DELAY));
    ([a1, a2], [r1, r2])
}

/// Largest deviation of the two runs per state component, and the peaks of the reference.
struct Comparison {
    error: Vec<f64>,
    peak: Vec<f64>,
}

/// Runs `fast` (the stepper under test) and the Dopri5 reference from x0 with steps of `dt`.
fn compare<M: OdeModel + SemiLinear>(model: &M, x0: &[f64], dt: f64) -> Comparison {
    let n = x0.len();
    let nominal = OdeModel::nominal(model);
    let mut stepper = ExponentialStepper::new(model, RTOL, &nominal).unwrap();
    let mut reference = Dopri5::new(Tolerances::scaled(1e-12, &nominal));
    let (mut x, mut y) = (x0.to_vec(), x0.to_vec());
    let (mut error, mut peak) = (vec![0.0f64; n], vec![0.0f64; n]);
    let steps = (END / dt).round() as usize;
    for k in 0..steps {
        let t0 = k as f64 * dt;
        let (u0, r) = road_at(t0);
        stepper.step(model, dt, &mut x, &u0, &r).unwrap();
        let f = |tau: f64, x: &[f64], dx: &mut [f64]| {
            let u = [u0[0] + r[0] * (tau - t0), u0[1] + r[1] * (tau - t0)];
            let road = Road {
                value: &u,
                slope: &r,
            };
            model.derivatives(tau, x, &road, dx);
        };
        reference.integrate(f, t0, t0 + dt, &mut y).unwrap();
        for i in 0..n {
            error[i] = error[i].max((x[i] - y[i]).abs());
            peak[i] = peak[i].max(y[i].abs());
        }
    }
    Comparison { error, peak }
}

/// Both roll states within 1e-8 of their peaks (the requirement) at every step size.
#[test]
fn roll_1dof_large_angles_match_the_reference() {
    let mut car = Roll1Dof::example_26_11();
    car.axles[0].anti_roll_bar_stiffness = 2000.0;
    let x0 = car.state_from(0.12, -0.6, [0.0, 0.0]);
    for dt in [1e-4, 1e-3, 1e-2, 1e-1] {
        let c = compare(&car, &x0, dt);
        assert!(
            c.peak[0] > 0.28,
            "the test must reach large angles: {}",
            c.peak[0]
        );
        for i in 0..2 {
            let relative = c.error[i] / c.peak[i];
            eprintln!("Roll1DOF dt = {dt}: state {i} error / peak = {relative:.2e}");
            assert!(relative <= 1e-8, "dt = {dt}, state {i}: {relative:e}");
        }
    }
}

/// Eq. 26.128 (both axles massless, tire damping on one) is linear: exact stepping.
#[test]
fn roll_3dof_reduced_matches_the_reference() {
    let mut car = Roll3Dof::example_26_12();
    car.tires[0].tire_damping = 300.0;
    car.body.axles[1].anti_roll_bar_stiffness = 3000.0;
    let x0 = car.state_from([0.1, 0.02, -0.01], [-0.4, 0.0, 0.0], [0.0, 0.0]);
    for dt in [1e-4, 1e-3, 1e-2, 1e-1] {
        let c = compare(&car, &x0, dt);
        // theta_i of a massless axle is unused and constant (peak may be 0).
        for i in [0, 1, 3, 5] {
            let relative = c.error[i] / c.peak[i];
            eprintln!("Roll3DOF dt = {dt}: state {i} error / peak = {relative:.2e}");
            assert!(relative <= 1e-8, "dt = {dt}, state {i}: {relative:e}");
        }
    }
}

/// A remainder far stronger than the rate bound claims: the collocation iteration cannot
/// converge and the step is refused (the ODE slave then integrates it with Dopri5), not
/// returned wrong.
#[test]
fn a_diverging_iteration_is_refused() {
    struct Strong;
    impl SemiLinear for Strong {
        fn dimension(&self) -> usize {
            2
        }
        fn inputs(&self) -> usize {
            1
        }
        fn linear_derivatives(&self, x: &[f64], u: &[f64], dx: &mut [f64]) {
            dx[0] = x[1];
            dx[1] = -x[0] + u[0];
        }
        fn remainder_support(&self) -> &[usize] {
            &[1]
        }
        fn remainder(&self, x: &[f64], n: &mut [f64]) {
            n[0] = -1e6 * x[0].powi(3);
        }
        fn rate_bound(&self) -> f64 {
            1.0
        }
    }
    let mut stepper = ExponentialStepper::new(&Strong, RTOL, &[1.0, 1.0]).unwrap();
    let mut x = [1.0, 0.0];
    let result = stepper.step(&Strong, 1.0, &mut x, &[0.0], &[0.0]);
    assert_eq!(result, Err(ExponentialError::NotConverged));
    // A step size that is not positive is refused too.
    let result = stepper.step(&Strong, -1.0, &mut x, &[0.0], &[0.0]);
    assert!(matches!(result, Err(ExponentialError::Transition(_))));
}
