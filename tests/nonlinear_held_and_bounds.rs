//! Issue 13's shortcuts on the nonlinear path change nothing a master can see:
//! - the mode components held out of the Dopri5 loops (`OdeModel::held`) give the same
//!   trajectory bit for bit as integrating them (their derivative is 0);
//! - the output bound (`outputs_bounded`, the FMI layer's check after a step) says "finite"
//!   only where every output is, and does say it in ordinary states.

use ride_comfort::integrate::{integrate_hybrid, Dopri5, OdeModel, Road, Tolerances};
use ride_comfort::models::half_car::HalfCar4Dof;
use ride_comfort::models::nonlinear::half_car::{NonlinearAxle, NonlinearHalfCar};
use ride_comfort::models::nonlinear::half_car::{Output as HalfOutput, DIMENSION as HALF_DIM};
use ride_comfort::models::nonlinear::quarter_car::{BUMP, DIMENSION, SEGMENT, Z_S};
use ride_comfort::models::nonlinear::{
    Coulomb, Damper, NonlinearQuarterCar, Output, Stop, Stops, Suspension, UnilateralTire, Wheel,
};

/// `M` with every component integrated (the default `held`: none).
struct Unheld<M>(M);

impl<M: OdeModel> OdeModel for Unheld<M> {
    type Output = M::Output;
    fn dimension(&self) -> usize {
        self.0.dimension()
    }
    fn nominal(&self) -> Vec<f64> {
        self.0.nominal()
    }
    fn derivatives(&self, t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        self.0.derivatives(t, x, road, dx)
    }
    fn output(&self, o: M::Output, t: f64, x: &[f64], road: &Road) -> f64 {
        self.0.output(o, t, x, road)
    }
    fn switches(&self) -> usize {
        self.0.switches()
    }
    fn switching(&self, t: f64, x: &[f64], road: &Road, g: &mut [f64]) {
        self.0.switching(t, x, road, g)
    }
    fn switch(&self, i: usize, t: f64, x: &mut [f64], road: &Road) {
        self.0.switch(i, t, x, road)
    }
    fn make_consistent(&self, t: f64, x: &mut [f64], road: &Road) {
        self.0.make_consistent(t, x, road)
    }
}

/// Example 26.3 with friction, both stops close (they engage on this road), a unilateral tire
/// and the Fig. 26.41 damper with a blow-off kink: every kind of switch.
fn busy_car() -> NonlinearQuarterCar {
    let stop = |clearance| {
        Some(Stop {
            clearance,
            stiffness: 2e7,
        })
    };
    NonlinearQuarterCar {
        sprung_mass: 250.0,
        suspension: Suspension {
            wheel_rate: 25e3,
            damper: Damper::Figure41 {
                c: 1000.0,
                a: 268.6,
                b: 350.0,
                v_b: 0.05,
            },
            damper_ratio: 0.9,
            stops: Stops {
                bump: stop(0.01),
                rebound: stop(0.012),
            },
            friction: Coulomb { force: 60.0 },
        },
        wheel: Some(Wheel {
            mass: 25.0,
            beta: 0.1,
            tire: UnilateralTire {
                stiffness: 100e3,
                damping: 50.0,
                static_load: 275.0 * 9.81,
            },
            unilateral: true,
        }),
    }
}

/// The road of benches/nonlinear (random slopes pulled back to 0), 5x rougher: (h, h') of
/// each 1 ms step.
fn rough_road(steps: usize) -> Vec<(f64, f64)> {
    let (mut h, mut seed) = (0.0f64, 11u64);
    (0..steps)
        .map(|_| {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let slope = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.0 - h * 2.0;
            let line = (h, slope);
            h += slope * 1e-3;
            line
        })
        .collect()
}

/// The state after every 1 ms step on `road`, and the switch count.
fn run<M: OdeModel>(model: &M, x0: &[f64], road: &[(f64, f64)]) -> (Vec<Vec<f64>>, usize) {
    let mut solver = Dopri5::new(Tolerances::scaled(1e-8, &model.nominal()));
    let mut x = x0.to_vec();
    let (mut states, mut events) = (Vec::new(), 0);
    for (i, (h, r)) in road.iter().enumerate() {
        let t = i as f64 * 1e-3;
        let line = Road {
            value: &[*h],
            slope: &[*r],
        };
        events += integrate_hybrid(&mut solver, model, t, t + 1e-3, &mut x, &line).unwrap();
        states.push(x.clone());
    }
    (states, events)
}

/// Holding the mode changes no bit of the trajectory, over a road with many switches of
/// every kind (at least 50: the comparison covers the event paths, not only smooth steps).
#[test]
fn held_mode_is_bit_for_bit_the_same() {
    let car = busy_car();
    assert_eq!(car.held(), 6..DIMENSION);
    let road = rough_road(3000);
    let x0 = car.initial_state(
        [0.0, 0.0],
        [0.0, 0.0],
        &Road {
            value: &[0.0],
            slope: &[road[0].1],
        },
    );
    let (held, events) = run(&car, &x0, &road);
    let (integrated, events_integrated) = run(&Unheld(car.clone()), &x0, &road);
    assert!(events >= 50, "only {events} switches");
    assert_eq!(events, events_integrated);
    for (step, (a, b)) in held.iter().zip(&integrated).enumerate() {
        let same = a.iter().zip(b).all(|(a, b)| a.to_bits() == b.to_bits());
        assert!(same, "step {step}: {a:?} != {b:?}");
    }
    // The damper segment moved (the kink events were exercised).
    assert!(held.iter().any(|x| x[SEGMENT] != held[0][SEGMENT]));
}

/// Every output of the quarter car.
fn quarter_outputs(load: f64) -> Vec<Output> {
    let mut o: Vec<Output> = (0..DIMENSION).map(Output::State).collect();
    o.extend([
        Output::BodyAcceleration,
        Output::WheelAcceleration,
        Output::Deflection,
        Output::DeflectionRate,
        Output::SpringForce,
        Output::DamperForce,
        Output::StopForce,
        Output::FrictionForce,
        Output::TireForce,
        Output::TireDeflection,
        Output::TireTotalForce(load),
        Output::Airborne,
        Output::Sticking,
    ]);
    o
}

/// Along the rough road the bound holds and the outputs are finite; states and parameters far
/// out (a stop force beyond f64 with a state below the bound, a huge or NaN state) are "not
/// shown", never a false "finite".
#[test]
fn quarter_car_bound_is_sound_and_useful() {
    let car = busy_car();
    let load = 275.0 * 9.81;
    let road = rough_road(500);
    let line = |i: usize| (road[i].0, road[i].1);
    let x0 = car.initial_state([0.0; 2], [0.0; 2], &road_at(0.0, road[0].1));
    let (states, _) = run(&car, &x0, &road);
    for (i, x) in states.iter().enumerate() {
        let (h, r) = line(i);
        let road = road_at(h, r);
        assert!(car.outputs_bounded(x, &road), "step {i}");
        for o in quarter_outputs(load) {
            assert!(car.output(o, 0.0, x, &road).is_finite());
        }
    }
    let x = states[100].clone();
    let flat = road_at(0.0, 0.0);
    // A state beyond the bound, NaN, a road beyond it.
    for (i, v) in [(Z_S, 1e200), (Z_S, f64::NAN), (1, f64::INFINITY)] {
        let mut y = x.clone();
        y[i] = v;
        assert!(!car.outputs_bounded(&y, &flat));
    }
    assert!(!car.outputs_bounded(&x, &road_at(1e300, 0.0)));
    // A stop so stiff that its force overflows at a modest deflection: not finite, not shown.
    let mut stiff = car.clone();
    stiff.suspension.stops.bump = Some(Stop {
        clearance: 0.0,
        stiffness: 1e300,
    });
    let mut y = x.clone();
    y[Z_S] = -1e10; // d = z_u - z_s = 1e10 > 0: the bump stop engaged
    y[BUMP] = 1.0;
    assert!(!stiff.output(Output::StopForce, 0.0, &y, &flat).is_finite());
    assert!(!stiff.outputs_bounded(&y, &flat));
}

fn road_at(h: f64, r: f64) -> Road<'static> {
    Road {
        value: Box::leak(Box::new([h])),
        slope: Box::leak(Box::new([r])),
    }
}

/// Example 26.10 with friction and a stop on the front axle, unilateral tires.
fn half_car() -> NonlinearHalfCar {
    let linear = HalfCar4Dof::example_26_10();
    let b = linear.body;
    let axle = |l: ride_comfort::models::half_car::Axle, friction, share: f64| NonlinearAxle {
        suspension: Suspension {
            wheel_rate: l.suspension.spring_stiffness,
            damper: Damper::Linear {
                c: l.suspension.damping_coefficient,
            },
            damper_ratio: 1.0,
            stops: Stops {
                bump: Some(Stop {
                    clearance: 0.01,
                    stiffness: 1e7,
                }),
                rebound: None,
            },
            friction: Coulomb { force: friction },
        },
        unsprung_mass: l.unsprung_mass,
        tire: UnilateralTire {
            stiffness: 2.0 * l.tire_stiffness,
            damping: 2.0 * l.tire_damping,
            static_load: (share + l.unsprung_mass) * 9.81,
        },
        unilateral: true,
    };
    let l = b.wheelbase();
    NonlinearHalfCar {
        body: b,
        axles: [
            axle(linear.front, 60.0, b.sprung_mass * b.rear_distance / l),
            axle(linear.rear, 0.0, b.sprung_mass * b.front_distance / l),
        ],
    }
}

/// The half car: the bound holds in ordinary states with every output finite, and not beyond.
#[test]
fn half_car_bound_is_sound_and_useful() {
    let car = half_car();
    let road = Road {
        value: &[0.02, -0.01],
        slope: &[0.3, -0.2],
    };
    let mut x = car.initial_state([0.01, 0.002, 0.015, -0.005], [0.1, -0.05, 0.4, 0.2], &road);
    assert_eq!(x.len(), HALF_DIM);
    assert!(car.outputs_bounded(&x, &road));
    let outputs = [
        HalfOutput::HeaveAcceleration,
        HalfOutput::PitchAcceleration,
        HalfOutput::PointAcceleration(1.2),
        HalfOutput::WheelAcceleration(0),
        HalfOutput::SuspensionForce(0),
        HalfOutput::StopForce(0),
        HalfOutput::FrictionForce(0),
        HalfOutput::TireForce(1),
        HalfOutput::TireTotalForce(1),
    ];
    for o in outputs {
        assert!(car.output(o, 0.0, &x, &road).is_finite());
    }
    x[1] = 1e200;
    assert!(!car.outputs_bounded(&x, &road));
    x[1] = f64::NAN;
    assert!(!car.outputs_bounded(&x, &road));
}
