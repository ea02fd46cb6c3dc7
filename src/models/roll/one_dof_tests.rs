//! Roll1Dof against Example 26.11 and its own trajectory.

use super::*;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Example 26.11: chi1 = 11.25, chi2 = 9.5 kNm/rad, G1 = 955, G2 = 716 Nms/rad.
#[test]
fn example_26_11_stiffness_and_damping() {
    let car = Roll1Dof::example_26_11();
    assert!(close(car.axles[FRONT].roll_stiffness(), 11250.0, 1e-9));
    assert!(close(car.axles[REAR].roll_stiffness(), 9500.0, 1e-9));
    assert!(close(car.axles[FRONT].roll_damping(), 955.0, 1e-9));
    // 716.25, printed rounded to 716
    assert!(close(car.axles[REAR].roll_damping(), 716.0, 0.5));
    // total 1671 Nms/rad (printed "1.671")
    assert!(close(car.roll_damping(), 1671.0, 0.5));
}

/// Example 26.11 (h_G = 0.5 m, errata): 1.00 Hz with gravity, 1.16 Hz without; optimum
/// damping 1733 Nms/rad with gravity and 2008 without (the chapter: "neglecting the
/// gravitational effect (2.008)", "taking it into account (1.733)"); 1.13 Hz with a
/// 4000 Nm/rad anti-roll bar at the front. Tolerances: half a unit of the last printed digit.
#[test]
fn example_26_11_frequencies_and_optimum_damping() {
    let car = Roll1Dof::example_26_11();
    assert!(
        close(car.roll_frequency(true), 1.00, 0.005),
        "{}",
        car.roll_frequency(true)
    );
    assert!(close(car.roll_frequency(false), 1.16, 0.005));
    assert!(close(car.optimum_roll_damping(true), 1733.0, 0.5));
    assert!(close(car.optimum_roll_damping(false), 2008.0, 0.5));
    let mut bar = car;
    bar.axles[FRONT].anti_roll_bar_stiffness = 4000.0;
    assert!(
        close(bar.roll_frequency(true), 1.13, 0.005),
        "{}",
        bar.roll_frequency(true)
    );
}

/// Eq. 26.122 is the static solution of the linearised Eq. 26.119; the nonlinear static
/// solution chi (phi - alpha) = m_s g h_G sin(phi) lies slightly below it.
#[test]
fn steady_state_on_slope() {
    let car = Roll1Dof::example_26_11();
    let alpha = 5f64.to_radians();
    let linear = alpha * car.roll_gain_on_slope();
    let road = Road {
        value: &[alpha, alpha],
        slope: &[0.0, 0.0],
    };
    let x = car.state_from(linear, 0.0, [alpha, alpha]);
    let mut dx = [0.0; 2];
    car.derivatives(0.0, &x, &road, &mut dx);
    // residual = m_s g h_G (sin(phi) - phi) < 0, of order phi^3/6
    let residual = car.overturning_stiffness() * (linear.sin() - linear);
    assert!(close(dx[1], residual, 1e-9 * car.roll_stiffness()));
    assert!(dx[0].abs() < 1e-15);
}

/// The exact output derivatives agree with central differences of the outputs along an
/// accurately integrated trajectory (step 1e-4 s: O(h^2 w^2) ~ 1e-7 relative).
#[test]
fn output_derivatives_match_the_trajectory() {
    let mut car = Roll1Dof::example_26_11();
    car.passenger.offset = 0.4;
    let (a, r) = ([0.05, 0.02], [0.3, 0.1]);
    let x0 = car.state_from(0.03, 0.2, a);
    let mut solver =
        crate::integrate::Dopri5::new(crate::integrate::Tolerances::scaled(1e-12, &car.nominal()));
    let at = |t: f64, solver: &mut crate::integrate::Dopri5| {
        let mut x = x0;
        let f = |tau: f64, x: &[f64], dx: &mut [f64]| {
            let u = [a[0] + r[0] * tau, a[1] + r[1] * tau];
            car.derivatives(
                tau,
                x,
                &Road {
                    value: &u,
                    slope: &r,
                },
                dx,
            );
        };
        if t > 0.0 {
            solver.integrate(f, 0.0, t, &mut x).unwrap();
        }
        x
    };
    let h = 1e-4;
    let states = [
        at(0.0, &mut solver),
        at(h, &mut solver),
        at(2.0 * h, &mut solver),
    ];
    let roads: Vec<[f64; 2]> = (0..3)
        .map(|i| [a[0] + r[0] * h * i as f64, a[1] + r[1] * h * i as f64])
        .collect();
    let outputs = [
        RollOutput::Roll,
        RollOutput::RollRate,
        RollOutput::RollAcceleration,
        RollOutput::SuspensionMoment(FRONT),
        RollOutput::PassengerLateral,
        RollOutput::PassengerVertical,
        RollOutput::PassengerLateralSpecificForce,
    ];
    for o in outputs {
        let y: Vec<f64> = (0..3)
            .map(|i| {
                car.output(
                    o,
                    0.0,
                    &states[i],
                    &Road {
                        value: &roads[i],
                        slope: &r,
                    },
                )
            })
            .collect();
        let mid = Road {
            value: &roads[1],
            slope: &r,
        };
        let d1 = car.output_derivative(o, 1, 0.0, &states[1], &mid).unwrap();
        let d2 = car.output_derivative(o, 2, 0.0, &states[1], &mid).unwrap();
        let fd1 = (y[2] - y[0]) / (2.0 * h);
        let fd2 = (y[2] - 2.0 * y[1] + y[0]) / (h * h);
        assert!(
            close(d1, fd1, 1e-5 * d1.abs().max(1.0)),
            "{o:?}: {d1} vs {fd1}"
        );
        assert!(
            close(d2, fd2, 1e-3 * d2.abs().max(1.0)),
            "{o:?}: {d2} vs {fd2}"
        );
    }
}
