//! `comfort::WithComfort`: the statistics appended to an ODE model and integrated by the model's
//! own Dormand-Prince integrator agree with the exact statistics of `ComfortStepper` (Van Loan,
//! located maxima) for the same linear model, and disabled it is the bare model.

use nalgebra::DVector;
use ride_comfort::comfort::{
    Channel, ComfortOutput, ComfortSpec, ComfortStepper, Figure, WeightedSystem, Weighting,
    WithComfort,
};
use ride_comfort::integrate::{Dopri5, OdeModel, Road, Tolerances};
use ride_comfort::linear::OutputRow;
use ride_comfort::models::quarter_car::QuarterCar1Dof;

/// Eq. 26.7 as an ODE over x = [z, z'] (the state-space form of `QuarterCar1Dof` from rest
/// with the road at 0 is the same point), outputs z'', the tire force m z'' and the
/// suspension deflection h - z.
#[derive(Clone, Copy)]
struct Car(QuarterCar1Dof);

#[derive(Clone, Copy, Debug, PartialEq)]
enum Out {
    Acceleration,
    TireForce,
    Deflection,
}

impl OdeModel for Car {
    type Output = Out;
    fn dimension(&self) -> usize {
        2
    }
    fn nominal(&self) -> Vec<f64> {
        vec![0.01, 0.1]
    }
    fn derivatives(&self, t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = self.output(Out::Acceleration, t, x, road);
    }
    fn output(&self, o: Out, _t: f64, x: &[f64], road: &Road) -> f64 {
        let c = &self.0;
        let force = c.spring_stiffness * (road.value[0] - x[0])
            + c.damping_coefficient * (road.slope[0] - x[1]);
        match o {
            Out::Acceleration => force / c.sprung_mass,
            Out::TireForce => force,
            Out::Deflection => road.value[0] - x[0],
        }
    }
}

const CAR: QuarterCar1Dof = QuarterCar1Dof {
    sprung_mass: 400.0,
    spring_stiffness: 30e3,
    damping_coefficient: 1500.0,
};
/// A "static" value for the min-total figures of the deflection channel [m].
const STATIC: f64 = 0.02;

/// The extremes of the integrated statistics follow the solution between communication points:
/// a signal that jumps there (the tire force's c h' when the road slope changes) is tracked
/// from its value after the jump only, so the extremes are tested on the continuous
/// deflection (its derivative h' - z' jumps, which the tracker handles).
fn spec<C: Clone>(enabled: bool, acceleration: C, tire: C, deflection: C) -> ComfortSpec<C> {
    ComfortSpec {
        enabled,
        ..ComfortSpec::default()
    }
    .channel(acceleration.clone(), Some(Weighting::Wk))
    .figure(0, Figure::Rms)
    .figure(1, Figure::Vdv)
    .figure(2, Figure::Mtvv)
    .figure(3, Figure::CrestFactor)
    .figure(4, Figure::Signal)
    .channel(tire, None)
    .figure(5, Figure::Rms)
    .figure(6, Figure::Vdv)
    .channel(deflection, None)
    .figure(7, Figure::MinTotal(STATIC))
    .figure(8, Figure::LiftOffMargin(STATIC))
    .figure(9, Figure::MaxPositive)
    .figure(10, Figure::MaxNegative)
    .figure(11, Figure::AbsIntegral)
    .channel(acceleration, Some(Weighting::Wf))
    .figure(12, Figure::Msdv)
}

/// A road linear between knots 0.01 s apart, from 0 (a random walk of 4 mm per knot).
fn road(steps: usize) -> Vec<f64> {
    let mut state = 12345u64;
    let mut h = vec![0.0];
    for _ in 0..steps {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let u = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        h.push(h.last().unwrap() + 0.008 * u);
    }
    h
}

/// Integrates `model` along the road lines as the ODE slave does.
fn integrate<M: OdeModel>(model: &M, x: &mut [f64], heights: &[f64], dt: f64, rtol: f64) {
    let mut solver = Dopri5::new(Tolerances::scaled(rtol, &model.nominal()));
    for (k, pair) in heights.windows(2).enumerate() {
        let (t0, r) = (k as f64 * dt, [(pair[1] - pair[0]) / dt]);
        let f = |tau: f64, x: &[f64], dx: &mut [f64]| {
            let u = [pair[0] + r[0] * (tau - t0)];
            model.derivatives(
                tau,
                x,
                &Road {
                    value: &u,
                    slope: &r,
                },
                dx,
            );
        };
        solver.integrate(f, t0, t0 + dt, x).unwrap();
    }
}

/// 3 s of road, comm step 0.01 s: every figure of the integrated statistics (rtol 1e-11)
/// against the exact ones. Tolerances: 1e-10 relative for the smooth integrals (∫a², ∫a⁴:
/// the integrator's global error over 300 steps at rtol 1e-11, seen ~1e-13); 1e-6 for the
/// extremes, MTVV and ∫|a| (seen ~1e-7: a tracker's derivative and |a| have kinks, which the
/// step control resolves only to the tolerance; the exact maxima are located by Newton).
#[test]
fn integrated_statistics_equal_the_exact_ones() {
    let (dt, steps) = (0.01, 300);
    let heights = road(steps);
    // Exact: ComfortStepper on the state space of the same car.
    let system = CAR.system();
    let space = system.state_space();
    let row = |o| OutputRow::new(&system, &space, &o).augmented();
    let exact_spec = spec(
        true,
        CAR.body_acceleration(),
        CAR.tire_force(),
        CAR.suspension_deflection(),
    );
    let channels: Vec<Channel> = exact_spec
        .channels
        .iter()
        .map(|(o, w)| Channel {
            row: row(o.clone()),
            weighting: *w,
        })
        .collect();
    let weighted = WeightedSystem::new(&space.a, &space.b, &channels).unwrap();
    let mut stepper = ComfortStepper::new(weighted);
    let mut stats = stepper.statistics();
    let mut state = DVector::zeros(stepper.system().states());
    for pair in heights.windows(2) {
        let r = (pair[1] - pair[0]) / dt;
        stepper.advance(&mut state, &mut stats, &[pair[0]], &[r], dt);
    }
    // Integrated: WithComfort on the ODE, its initial state from rest.
    let model = WithComfort::new(
        Car(CAR),
        &spec(true, Out::Acceleration, Out::TireForce, Out::Deflection),
    );
    let at_rest = Road {
        value: &[0.0],
        slope: &[0.0],
    };
    let mut x = model.initial_state(&[0.0, 0.0], &at_rest);
    assert_eq!(x.len(), model.dimension());
    integrate(&model, &mut x, &heights, dt, 1e-11);
    let t = steps as f64 * dt;
    let last = Road {
        value: &[heights[steps]],
        slope: &[(heights[steps] - heights[steps - 1]) / dt],
    };
    let exact_signal = stepper
        .system()
        .signal(0, &state, &[heights[steps]], last.slope);
    for (vr, k, figure) in &exact_spec.figures {
        let want = figure.value(&stats, *k, || exact_signal);
        let got = model.output(ComfortOutput::Figure(*k, *figure), t, &x, &last);
        let tracked = figure.needs_extremes() || *figure == Figure::Mtvv;
        let tolerance = match tracked || *figure == Figure::AbsIntegral {
            true => 1e-6,
            false => 1e-10,
        };
        // The min-total figures relative to the static value they offset.
        let scale = match figure {
            Figure::MinTotal(load) => *load,
            Figure::LiftOffMargin(_) => 1.0,
            _ => want.abs(),
        };
        assert!(
            (got - want).abs() <= tolerance * scale,
            "figure {vr} {figure:?}: integrated {got}, exact {want}"
        );
        assert!(want.abs() > 0.0, "figure {vr} {figure:?} is trivially 0");
    }
}

/// Disabled: the wrapped model's own dimension, nominal and trajectory bit for bit, and every
/// figure 0.
#[test]
fn disabled_is_the_bare_model() {
    let heights = road(50);
    let off = WithComfort::new(
        Car(CAR),
        &spec(false, Out::Acceleration, Out::TireForce, Out::Deflection),
    );
    assert_eq!(off.dimension(), 2);
    assert_eq!(off.nominal(), Car(CAR).nominal());
    let mut x = off.initial_state(
        &[0.01, -0.2],
        &Road {
            value: &[0.0],
            slope: &[0.0],
        },
    );
    let mut bare = vec![0.01, -0.2];
    integrate(&off, &mut x, &heights, 0.01, 1e-9);
    integrate(&Car(CAR), &mut bare, &heights, 0.01, 1e-9);
    assert_eq!(x, bare);
    let road = Road {
        value: &[0.0],
        slope: &[0.0],
    };
    let figure = ComfortOutput::Figure(0, Figure::Rms);
    assert_eq!(off.output(figure, 0.5, &x, &road), 0.0);
    let model = ComfortOutput::Model(Out::Acceleration);
    assert_eq!(
        off.output(model, 0.5, &x, &road),
        Car(CAR).output(Out::Acceleration, 0.5, &bare, &road)
    );
}
