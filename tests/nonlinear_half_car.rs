//! The nonlinear half car of issue 11 (HalfCarPitch4DOF per axle): with every element linear or
//! off it is Eq. 26.112 exactly; the energy balance with dry friction on both axles; stick
//! without chatter; the unilateral tire never pulls.

use nalgebra::DVector;
use ride_comfort::integrate::{integrate_hybrid, Dopri5, OdeModel, Road, Tolerances};
use ride_comfort::models::half_car::HalfCar4Dof;
use ride_comfort::models::nonlinear::half_car::{
    mode, wheel, wheel_rate, NonlinearAxle, NonlinearHalfCar, Output, DISSIPATED, STICK, V_S,
};
use ride_comfort::models::nonlinear::{Coulomb, Damper, Stop, Stops, Suspension, UnilateralTire};

const G: f64 = 9.81;

/// Example 26.10 with tire damping (150, 90 Ns/m per tire) and the given dampers, friction and
/// tires; bilateral unless `unilateral`.
fn car(dampers: [Damper; 2], friction: [f64; 2], unilateral: bool) -> NonlinearHalfCar {
    let linear = linear_car();
    let [d0, d1] = dampers;
    let axle =
        |l: ride_comfort::models::half_car::Axle, damper, friction, share: f64| NonlinearAxle {
            suspension: Suspension {
                wheel_rate: l.suspension.spring_stiffness,
                damper,
                damper_ratio: 1.0,
                stops: Stops::default(),
                friction: Coulomb { force: friction },
            },
            unsprung_mass: l.unsprung_mass,
            tire: UnilateralTire {
                stiffness: 2.0 * l.tire_stiffness,
                damping: 2.0 * l.tire_damping,
                static_load: (share + l.unsprung_mass) * G,
            },
            unilateral,
        };
    let b = linear.body;
    let l = b.wheelbase();
    NonlinearHalfCar {
        body: b,
        axles: [
            axle(
                linear.front,
                d0,
                friction[0],
                b.sprung_mass * b.rear_distance / l,
            ),
            axle(
                linear.rear,
                d1,
                friction[1],
                b.sprung_mass * b.front_distance / l,
            ),
        ],
    }
}

fn linear_car() -> HalfCar4Dof {
    let mut c = HalfCar4Dof::example_26_10();
    c.front.tire_damping = 150.0;
    c.rear.tire_damping = 90.0;
    c
}

fn linear_dampers() -> [Damper; 2] {
    let c = linear_car();
    [
        Damper::Linear {
            c: c.front.suspension.damping_coefficient,
        },
        Damper::Linear {
            c: c.rear.suspension.damping_coefficient,
        },
    ]
}

/// With linear dampers, no friction, no stops and bilateral tires the derivatives are those of
/// Eq. 26.112, M q'' + C q' + K q = F_h h + F_hdot h', at a non-zero state and road.
/// Tolerance 1e-12 relative to the largest acceleration term: the two evaluate the same sums in
/// a different order (round-off ~1e-16 of the terms, K q ~ 1e4 N against m q'' ~ 1e3 N).
#[test]
fn all_linear_is_eq_26_112() {
    let nl = car(linear_dampers(), [0.0, 0.0], false);
    let system = linear_car().system();
    let q = [0.013, -0.021, 0.004, -0.007];
    let qd = [0.31, -0.42, 0.9, -1.3];
    let (h, r) = ([0.025, -0.011], [0.73, -0.44]);
    let road = Road {
        value: &h,
        slope: &r,
    };
    let x = nl.initial_state(q, qd, &road);
    let mut dx = vec![0.0; nl.dimension()];
    nl.derivatives(0.0, &x, &road, &mut dx);
    let (q, qd) = (DVector::from_row_slice(&q), DVector::from_row_slice(&qd));
    let (hv, rv) = (DVector::from_row_slice(&h), DVector::from_row_slice(&r));
    let force = &system.input_stiffness * &hv + &system.input_damping * &rv
        - &system.damping * &qd
        - &system.stiffness * &q;
    let qdd = system.mass.clone().lu().solve(&force).unwrap();
    let scale = force.amax() / 65.0;
    for i in 0..4 {
        assert_eq!(dx[i], qd[i]);
        let err = (dx[4 + i] - qdd[i]).abs();
        assert!(
            err <= 1e-12 * scale,
            "q''[{i}]: {} vs {}",
            dx[4 + i],
            qdd[i]
        );
    }
    // The outputs agree with the linear observations' definitions.
    let d0 = nl.output(Output::Deflection(0), 0.0, &x, &road);
    assert_eq!(d0, q[2] - q[0] + 1.064 * q[1]);
    let total = nl.output(Output::TireTotalForce(1), 0.0, &x, &road);
    let dynamic = 2.0 * 125e3 * (h[1] - q[3]) + 2.0 * 90.0 * (r[1] - qd[3]);
    let load = nl.axles[1].tire.static_load;
    assert!((total - load - dynamic).abs() < 1e-9 * load);
}

/// Integrates `steps` communication steps of `dt` on a flat road; returns the states at the
/// communication points and the number of switches.
fn free_run(
    car: &NonlinearHalfCar,
    x: &mut [f64],
    dt: f64,
    steps: usize,
) -> (Vec<Vec<f64>>, usize) {
    let zero = [0.0, 0.0];
    let road = Road {
        value: &zero,
        slope: &zero,
    };
    let mut solver = Dopri5::new(Tolerances::scaled(1e-10, &car.nominal()));
    let mut out = vec![x.to_vec()];
    let mut events = 0;
    for i in 0..steps {
        let t = i as f64 * dt;
        events += integrate_hybrid(&mut solver, car, t, t + dt, x, &road).unwrap();
        out.push(x.to_vec());
    }
    (out, events)
}

/// Dry friction on both axles (200 N front, 150 N rear), bilinear dampers, no road, from a body
/// displaced 3 cm with 0.01 rad of pitch: the energy dissipated (dampers, friction, tire
/// damping) equals the loss of mechanical energy to 1e-7 of the initial energy (rtol 1e-10 of
/// the states accumulated over ~1e4 steps), the car ends stuck on both axles, and the stick/slip
/// switches stay few (no chattering).
#[test]
fn friction_energy_balance_and_stick_without_chatter() {
    let c = linear_car();
    let dampers = [
        Damper::Bilinear {
            c: c.front.suspension.damping_coefficient / 3.0,
            mu: 0.2,
        },
        Damper::Bilinear {
            c: c.rear.suspension.damping_coefficient / 3.0,
            mu: 0.2,
        },
    ];
    let car = car(dampers, [200.0, 150.0], false);
    let zero = [0.0, 0.0];
    let road = Road {
        value: &zero,
        slope: &zero,
    };
    let mut x = car.initial_state([0.03, 0.01, 0.0, 0.0], [0.0; 4], &road);
    let e0 = car.mechanical_energy(&x, &road);
    let (run, events) = free_run(&car, &mut x, 1e-3, 4000);
    let mut changes = 0;
    for w in run.windows(2) {
        for j in 0..2 {
            changes += usize::from(w[0][mode(j, STICK)] != w[1][mode(j, STICK)]);
        }
        let balance = e0 - car.mechanical_energy(&w[1], &road) - w[1][DISSIPATED];
        assert!(balance.abs() < 1e-7 * e0, "balance {balance} of {e0}");
    }
    let last = run.last().unwrap();
    assert_eq!((last[mode(0, STICK)], last[mode(1, STICK)]), (1.0, 1.0));
    assert!(
        changes < 40 && events < 400,
        "{changes} stick changes, {events} events"
    );
    // Stuck on both: the relative velocities stay 0 and the body is at rest.
    for j in 0..2 {
        let v = last[wheel_rate(j)] - last[V_S] + car.position(j) * last[5];
        assert!(v.abs() < 1e-12, "axle {j}: {v}");
    }
    // The holding force is within F_f and the body is held off equilibrium by friction.
    for (j, ff) in [200.0, 150.0].iter().enumerate() {
        let f = car.output(Output::FrictionForce(j), 0.0, last, &road);
        assert!(f.abs() <= *ff + 1e-9, "axle {j}: {f}");
    }
    assert!(last[wheel(0)] != 0.0);
}

/// A weak front damper over a large bump at speed: the front wheel leaves the road, the total
/// tire force is exactly 0 while airborne and never negative, the wheel lands again.
#[test]
fn lift_off_total_force_never_negative() {
    let mut dampers = linear_dampers();
    dampers[0] = Damper::Linear { c: 300.0 };
    let mut car = car(dampers, [0.0, 0.0], true);
    car.axles[0].suspension.stops.bump = Some(Stop {
        clearance: 0.08,
        stiffness: 5e6,
    });
    let (height, length, speed, dt) = (0.1, 0.6, 25.0, 1e-3);
    let h = |t: f64| {
        let s = speed * (t - 0.05);
        if (0.0..length).contains(&s) {
            height * (std::f64::consts::PI * s / length).sin()
        } else {
            0.0
        }
    };
    let zero = [0.0, 0.0];
    let mut x = car.initial_state(
        [0.0; 4],
        [0.0; 4],
        &Road {
            value: &zero,
            slope: &zero,
        },
    );
    let mut solver = Dopri5::new(Tolerances::scaled(1e-9, &car.nominal()));
    let (mut airborne, mut landed) = (0, false);
    for i in 0..1000 {
        let t = i as f64 * dt;
        let (u, u1) = ([h(t), 0.0], [h(t + dt), 0.0]);
        let r = [(u1[0] - u[0]) / dt, 0.0];
        let road = Road {
            value: &u,
            slope: &r,
        };
        integrate_hybrid(&mut solver, &car, t, t + dt, &mut x, &road).unwrap();
        let here = Road {
            value: &u1,
            slope: &r,
        };
        let total = car.output(Output::TireTotalForce(0), t + dt, &x, &here);
        assert!(total >= 0.0, "t {}: {total}", t + dt);
        if car.output(Output::Airborne(0), t + dt, &x, &here) == 1.0 {
            assert_eq!(total, 0.0);
            airborne += 1;
        } else if airborne > 0 {
            landed = true;
        }
    }
    assert!(
        airborne > 5 && landed,
        "{airborne} steps airborne, landed {landed}"
    );
}

/// While friction holds one axle (or both) its deflection rate stays 0: d_j'' = 0 from the
/// solved holding forces (1x1 and 2x2 systems), at a state with the other axle moving and a
/// road under both; the friction force reported is the holding force less spring and damper.
/// Tolerance 1e-12 of the accelerations' scale (round-off of the small solves).
#[test]
fn holding_forces_keep_the_sticking_deflection_rates_at_zero() {
    let car = car(linear_dampers(), [5e4, 5e4], false);
    let (h, r) = ([0.02, -0.01], [0.5, -0.3]);
    let road = Road {
        value: &h,
        slope: &r,
    };
    for stick in [[true, false], [false, true], [true, true]] {
        // Velocities with d_j' = 0 on the sticking axles (Z_j' = Z_s' - x_j theta').
        let (vs, om) = (0.2, -0.1);
        let mut qd = [vs, om, 0.7, -0.4];
        for j in 0..2 {
            if stick[j] {
                qd[2 + j] = vs - car.position(j) * om;
            }
        }
        let mut x = car.initial_state([0.01, 0.005, -0.003, 0.004], qd, &road);
        for j in 0..2 {
            x[mode(j, STICK)] = if stick[j] { 1.0 } else { 0.0 };
            x[mode(j, 0)] = 1.0;
        }
        let mut dx = vec![0.0; car.dimension()];
        car.derivatives(0.0, &x, &road, &mut dx);
        let scale = dx[4..8].iter().fold(0.0f64, |m, a| m.max(a.abs()));
        assert!(scale > 1.0);
        for j in 0..2 {
            let ddv = dx[wheel_rate(j)] - dx[V_S] + car.position(j) * dx[5];
            if stick[j] {
                assert!(ddv.abs() < 1e-12 * scale, "{stick:?} axle {j}: {ddv}");
                let total = car.output(Output::SuspensionForce(j), 0.0, &x, &road);
                let friction = car.output(Output::FrictionForce(j), 0.0, &x, &road);
                let d = car.output(Output::Deflection(j), 0.0, &x, &road);
                let k = car.axles[j].suspension.wheel_rate;
                assert!((total - friction - k * d).abs() < 1e-9 * total.abs().max(1.0));
            } else {
                assert!(ddv.abs() > 1e-3 * scale, "{stick:?} axle {j} moves: {ddv}");
            }
        }
    }
}
