//! The nonlinear quarter cars of issue 11 (section 26.7) integrated with event location,
//! against closed forms: piecewise-linear free decays (bilinear damper, Coulomb friction),
//! the energy balance, stick without chatter, lift-off and flight, tolerance convergence.

use ride_comfort::integrate::{integrate_hybrid, Dopri5, OdeModel, Road, Tolerances};
use ride_comfort::models::nonlinear::quarter_car::{
    AIRBORNE, CONTACT, DISSIPATED, SEGMENT, STICK, V_S, V_U, Z_S, Z_U,
};
use ride_comfort::models::nonlinear::{
    Coulomb, Damper, DamperTable, NonlinearQuarterCar, Output, Stop, Stops, Suspension,
    UnilateralTire, Wheel,
};
use std::f64::consts::PI;

fn one_dof(damper: Damper, friction: f64) -> NonlinearQuarterCar {
    NonlinearQuarterCar {
        sprung_mass: 250.0,
        suspension: Suspension {
            wheel_rate: 25e3,
            damper,
            damper_ratio: 1.0,
            stops: Stops::default(),
            friction: Coulomb { force: friction },
        },
        wheel: None,
    }
}

/// Example 26.3 with the given suspension elements.
fn two_dof(damper: Damper, friction: f64, stops: Stops, unilateral: bool) -> NonlinearQuarterCar {
    NonlinearQuarterCar {
        sprung_mass: 250.0,
        suspension: Suspension {
            wheel_rate: 25e3,
            damper,
            damper_ratio: 1.0,
            stops,
            friction: Coulomb { force: friction },
        },
        wheel: Some(Wheel {
            mass: 25.0,
            beta: 0.0,
            tire: UnilateralTire {
                stiffness: 100e3,
                damping: 0.0,
                static_load: 275.0 * 9.81,
            },
            unilateral,
        }),
    }
}

/// One sample per communication point: (t, state).
type Run = Vec<(f64, Vec<f64>)>;

/// Integrates from (q, q') with road h(t) (height and slope at each communication point held
/// as a line over the step), `steps` steps of `dt`; returns the samples and the switch count.
fn simulate(
    car: &NonlinearQuarterCar,
    q: [f64; 2],
    qdot: [f64; 2],
    road: &dyn Fn(f64) -> (f64, f64),
    dt: f64,
    steps: usize,
    rtol: f64,
) -> (Run, usize) {
    let (h0, s0) = road(0.0);
    let mut x = car.initial_state(
        q,
        qdot,
        &Road {
            value: &[h0],
            slope: &[s0],
        },
    );
    let mut solver = Dopri5::new(Tolerances::scaled(rtol, &car.nominal()));
    let mut out = vec![(0.0, x.clone())];
    let mut events = 0;
    for i in 0..steps {
        let t = i as f64 * dt;
        let (h, s) = road(t);
        let line = Road {
            value: &[h],
            slope: &[s],
        };
        events += integrate_hybrid(&mut solver, car, t, t + dt, &mut x, &line).unwrap();
        out.push((t + dt, x.clone()));
    }
    (out, events)
}

fn flat(_t: f64) -> (f64, f64) {
    (0.0, 0.0)
}

/// The extrema of z_s (one DOF, no road): every sign change of z_s' between samples, refined
/// by the quadratic through three samples.
fn extrema(run: &Run) -> Vec<(f64, f64)> {
    let mut found = Vec::new();
    for w in run.windows(3) {
        let (a, b, c) = (&w[0].1, &w[1].1, &w[2].1);
        if (b[Z_S] - a[Z_S]) * (c[Z_S] - b[Z_S]) < 0.0 {
            found.push((w[1].0, b[Z_S]));
        }
    }
    found
}

/// Bilinear free decay from rest: each half cycle between velocity zeros is the linear
/// oscillator with c (1 - mu) (jounce, d' > 0) or c (1 + mu) (rebound), so the successive
/// extrema shrink by exp(-zeta_i pi / sqrt(1 - zeta_i^2)) and are pi / omega_d,i apart. The
/// events land on the velocity zeros: the extrema at the event times match the closed form to
/// the tolerance.
#[test]
fn bilinear_free_decay_alternates_two_linear_half_cycles() {
    let (c, mu) = (800.0, 0.4);
    let car = one_dof(Damper::Bilinear { c, mu }, 0.0);
    let (m, k) = (250.0f64, 25e3f64);
    let wn = (k / m).sqrt();
    let zeta = |ci: f64| ci / (2.0 * (k * m).sqrt());
    let ratio = |ci: f64| (-zeta(ci) * PI / (1.0 - zeta(ci).powi(2)).sqrt()).exp();
    let half = |ci: f64| PI / (wn * (1.0 - zeta(ci).powi(2)).sqrt());
    // z0 > 0 at rest: the body falls, d = -z grows: jounce first.
    let (run, events) = simulate(&car, [0.05, 0.0], [0.0; 2], &flat, 1e-4, 20_000, 1e-10);
    let (mut t, mut z) = (0.0, 0.05);
    let mut predicted = Vec::new();
    for i in 0..6 {
        let ci = if i % 2 == 0 {
            c * (1.0 - mu)
        } else {
            c * (1.0 + mu)
        };
        t += half(ci);
        z *= -ratio(ci);
        predicted.push((t, z));
    }
    let found = extrema(&run);
    assert!(events >= 6, "{events} switches");
    for ((tp, zp), (tf, zf)) in predicted.iter().zip(&found) {
        // Sample spacing 1e-4 s limits the extremum time; the value is flat there.
        assert!((tp - tf).abs() < 1e-4, "time {tp} vs {tf}");
        assert!(
            (zp - zf).abs() < 1e-6 * 0.05 + 0.5 * wn * wn * zp.abs() * 1e-8,
            "z {zp} vs {zf}"
        );
    }
}

/// Coulomb friction alone (no damper): each half cycle is a linear oscillation about the
/// shifted centre -+F_f/K, the amplitude drops by 2 F_f / K per half cycle and the suspension
/// sticks for good at the first rest point with |K d| <= F_f (no chatter: few switches, then
/// none; the body never moves again).
#[test]
fn coulomb_decay_sticks_at_the_closed_form_rest_point() {
    let (k, ff) = (25e3, 400.0);
    let car = one_dof(Damper::Linear { c: 0.0 }, ff);
    let d0 = 0.05;
    // d = -z; a start at rest with |K d| > F_f slips.
    let (run, events) = simulate(&car, [-d0, 0.0], [0.0; 2], &flat, 1e-3, 4000, 1e-10);
    let mut d = d0;
    let mut halves = 0;
    while k * d.abs() > ff {
        d = -(d.abs() - 2.0 * ff / k) * d.signum();
        halves += 1;
    }
    let end = &run.last().unwrap().1;
    assert_eq!(end[STICK], 1.0, "sticks at the end");
    assert!((-end[Z_S] - d).abs() < 1e-8, "rest {} vs {d}", -end[Z_S]);
    // One switch per half cycle into the next slip, the last one into stick.
    assert_eq!(events, halves, "{events} switches for {halves} half cycles");
    let stuck_from = run.iter().position(|(_, x)| x[STICK] == 1.0).unwrap();
    assert!(run[stuck_from..]
        .iter()
        .all(|(_, x)| x[Z_S] == end[Z_S] && x[V_S] == 0.0));
}

/// Energy: with no road, the mechanical energy lost equals the energy the damper (bilinear),
/// the friction and the tire damping dissipated, with the stops storing energy in between.
#[test]
fn energy_balance_with_every_element() {
    let stops = Stops {
        bump: Some(Stop {
            clearance: 0.02,
            stiffness: 5e7,
        }),
        rebound: Some(Stop {
            clearance: 0.03,
            stiffness: 5e7,
        }),
    };
    let mut car = two_dof(Damper::Bilinear { c: 1500.0, mu: 0.3 }, 80.0, stops, false);
    if let Some(w) = car.wheel.as_mut() {
        w.tire.damping = 200.0;
        w.beta = 0.3;
    }
    let road = Road {
        value: &[0.0],
        slope: &[0.0],
    };
    for rtol in [1e-8, 1e-10] {
        let (run, events) = simulate(&car, [0.06, -0.01], [0.0, 0.5], &flat, 1e-3, 3000, rtol);
        let e0 = car.mechanical_energy(&run[0].1, &road);
        assert!(events > 10, "{events}");
        for (t, x) in &run {
            let balance = e0 - car.mechanical_energy(x, &road) - x[DISSIPATED];
            assert!(
                balance.abs() < 100.0 * rtol * e0,
                "rtol {rtol} t {t}: {balance} of {e0}"
            );
        }
    }
}

/// Linear damper through the hybrid path with a kink at 0 that changes nothing (mu = 0): the
/// free response equals the closed form of Eq. 26.7, whatever the events.
#[test]
fn symmetric_bilinear_is_the_linear_closed_form() {
    let (m, k, c) = (250.0f64, 25e3f64, 2150.0 * 0.3);
    let car = one_dof(Damper::Bilinear { c, mu: 0.0 }, 0.0);
    let (z0, v0) = (0.03, -0.2);
    let (run, _) = simulate(&car, [z0, 0.0], [v0, 0.0], &flat, 1e-3, 2000, 1e-10);
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    for (t, x) in run.iter().step_by(37) {
        let a = z0;
        let b = (v0 + zeta * wn * z0) / wd;
        let z = (-zeta * wn * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin());
        assert!((x[Z_S] - z).abs() < 1e-9, "t {t}: {} vs {z}", x[Z_S]);
    }
}

/// Half-sine bump (Eq. 26.19) of `h0` over `length` at `speed`, starting at t = 0.05 s.
fn bump(h0: f64, length: f64, speed: f64) -> impl Fn(f64) -> (f64, f64) {
    move |t: f64| {
        let x = speed * (t - 0.05);
        if !(0.0..length).contains(&x) {
            return (0.0, 0.0);
        }
        let arg = PI * x / length;
        (h0 * arg.sin(), PI * speed * h0 / length * arg.cos())
    }
}

/// Lift-off: a weak damper over a 10 cm bump at 20 m/s throws the wheel off the road: the
/// contact flag drops, the total tire force is exactly 0 in the air and never negative, the
/// wheel lands again, and in the air the car's momentum falls freely:
/// d/dt (m_s z_s' + m_u z_u') = -(m_s + m_u) g.
#[test]
fn lift_off_flight_and_landing() {
    let car = two_dof(Damper::Linear { c: 300.0 }, 0.0, Stops::default(), true);
    let road = bump(0.1, 0.6, 20.0);
    let dt = 1e-3;
    let (run, events) = simulate(&car, [0.0; 2], [0.0; 2], &road, dt, 1500, 1e-9);
    assert!(events >= 2, "{events}");
    let total = |t: f64, x: &[f64]| {
        let (h, s) = road(t);
        car.output(
            Output::TireTotalForce(car.wheel.unwrap().tire.static_load),
            t,
            x,
            &Road {
                value: &[h],
                slope: &[s],
            },
        )
    };
    let airborne: Vec<usize> = (0..run.len())
        .filter(|&i| run[i].1[CONTACT] == 0.0)
        .collect();
    assert!(airborne.len() > 10, "{} samples in the air", airborne.len());
    for (t, x) in &run {
        let f = total(*t, x);
        assert!(f >= 0.0, "t {t}: total tire force {f}");
        if x[CONTACT] == 0.0 {
            assert_eq!(f, 0.0);
        }
    }
    assert_eq!(run.last().unwrap().1[CONTACT], 1.0, "lands again");
    let flight_time = run.last().unwrap().1[AIRBORNE];
    assert!(
        (flight_time - airborne.len() as f64 * dt).abs() < 2.0 * dt,
        "{flight_time}"
    );
    let momentum = |x: &[f64]| 250.0 * x[V_S] + 25.0 * x[V_U];
    for w in airborne.windows(2).filter(|w| w[1] == w[0] + 1) {
        let (a, b) = (&run[w[0]].1, &run[w[1]].1);
        let rate = (momentum(b) - momentum(a)) / dt;
        assert!((rate + 275.0 * 9.81).abs() < 1e-5 * 275.0 * 9.81, "{rate}");
    }
    // While in the air the wheel is above the road.
    for &i in &airborne {
        let (t, x) = (&run[i].0, &run[i].1);
        assert!(x[Z_U] - road(*t).0 > -275.0 * 9.81 / 100e3, "t {t}");
    }
}

/// `smooth` (value, slope) as a master sends it: sampled every `piece` [s], linear in between.
fn in_pieces(smooth: impl Fn(f64) -> (f64, f64), piece: f64) -> impl Fn(f64) -> (f64, f64) {
    move |t: f64| {
        let t0 = (t / piece + 1e-9).floor() * piece;
        let (a, b) = (smooth(t0).0, smooth(t0 + piece).0);
        let s = (b - a) / piece;
        (a + s * (t - t0), s)
    }
}

/// Tightening the tolerance 100x changes the bumpy ride with every element by less than the
/// looser tolerance (relative to the motion), and communication steps of 1 ms instead of 10 ms
/// over the same road (piecewise linear with 10 ms pieces, as a master would send it) change
/// it by no more than the tolerance either.
#[test]
fn convergence_in_tolerance_and_communication_step() {
    let stops = Stops {
        bump: Some(Stop {
            clearance: 0.03,
            stiffness: 1e7,
        }),
        rebound: None,
    };
    let car = two_dof(Damper::Bilinear { c: 1500.0, mu: 0.3 }, 50.0, stops, true);
    let road = in_pieces(bump(0.08, 0.5, 15.0), 1e-2);
    let end = |rtol: f64, dt: f64| {
        let steps = (0.6 / dt).round() as usize;
        let (mut run, events) = simulate(&car, [0.01, 0.0], [0.0; 2], &road, dt, steps, rtol);
        (run.pop().unwrap().1, events)
    };
    let scale = 0.08;
    let (loose, events) = end(1e-7, 1e-2);
    let (tight, _) = end(1e-9, 1e-2);
    let (fine_steps, _) = end(1e-7, 1e-3);
    assert!(events > 5, "{events}");
    for i in [Z_S, Z_U] {
        let (a, b, c) = (loose[i], tight[i], fine_steps[i]);
        assert!((a - b).abs() < 1e-7 * scale, "{i}: {a} vs {b} (tight)");
        assert!((a - c).abs() < 1e-7 * scale, "{i}: {a} vs {c} (1 ms steps)");
    }
}

/// An impossible tolerance fails with an error instead of a silently wrong answer.
#[test]
fn impossible_tolerance_is_an_error() {
    let car = two_dof(
        Damper::Bilinear { c: 1500.0, mu: 0.3 },
        50.0,
        Stops::default(),
        true,
    );
    let mut x = car.initial_state(
        [0.05, 0.0],
        [0.0; 2],
        &Road {
            value: &[0.0],
            slope: &[0.0],
        },
    );
    let mut solver = Dopri5::new(Tolerances::scaled(1e-300, &car.nominal()));
    let line = Road {
        value: &[0.0],
        slope: &[0.0],
    };
    let r = integrate_hybrid(&mut solver, &car, 0.0, 1.0, &mut x, &line);
    assert!(r.is_err(), "{r:?}");
}

/// The kinks of the damper characteristic are events (the measured table's points, the
/// blow-off velocity of the Fig. 26.41 absorber): at every communication point the damper's
/// segment in the state is the one of its velocity (the integrator never stepped across a
/// kink), the run crosses several of them, and tightening the tolerance 100x or taking 1 ms
/// instead of 10 ms communication steps over the same road (10 ms pieces) changes it by less
/// than the looser tolerance (relative to the motion).
#[test]
fn damper_kinks_are_events_and_the_result_is_step_independent() {
    let table = "v,F\n-1.5,-4200\n-1,-3300\n-0.5,-2200\n-0.2,-1300\n-0.1,-700\n0,0\n0.1,300\n\
                 0.2,550\n0.5,900\n1,1300\n1.5,1650\n";
    let figure_41 = Damper::Figure41 {
        c: 1000.0,
        a: 268.6,
        b: 350.0,
        v_b: 0.1,
    };
    let road = in_pieces(bump(0.1, 0.5, 15.0), 1e-2);
    for damper in [Damper::Table(DamperTable::parse(table).unwrap()), figure_41] {
        let kinks: Vec<f64> = (0..damper.kinks()).map(|j| damper.kink(j)).collect();
        for car in [
            one_dof(damper.clone(), 0.0),
            two_dof(damper.clone(), 0.0, Stops::default(), false),
        ] {
            let run = |rtol: f64, dt: f64| {
                let steps = (0.6 / dt).round() as usize;
                simulate(&car, [0.01, 0.0], [0.0; 2], &road, dt, steps, rtol).0
            };
            let (loose, tight, fine) = (run(1e-7, 1e-2), run(1e-9, 1e-2), run(1e-7, 1e-3));
            let mut segments = std::collections::BTreeSet::new();
            for (t, x) in &fine {
                // the road's slope over the step that ended at t
                let (_, s) = road(*t - 1e-6);
                let v = match car.wheel {
                    None => s - x[V_S],
                    Some(_) => x[V_U] - x[V_S],
                };
                let segment = x[SEGMENT] as usize;
                if !kinks.iter().any(|k| (v - k).abs() < 1e-9) {
                    assert_eq!(segment, damper.segment_of(v), "t {t}: v {v}");
                }
                segments.insert(segment);
            }
            // several table segments, both sides of the blow-off velocity
            assert!(segments.len() >= (kinks.len() + 1).min(3), "{segments:?}");
            let scale = 0.1;
            for i in [Z_S, Z_U] {
                let (a, b, c) = (
                    loose.last().unwrap().1[i],
                    tight.last().unwrap().1[i],
                    fine.last().unwrap().1[i],
                );
                assert!((a - b).abs() < 1e-7 * scale, "{i}: {a} vs {b} (tight)");
                assert!((a - c).abs() < 1e-7 * scale, "{i}: {a} vs {c} (1 ms steps)");
            }
        }
    }
}
