//! The running r.m.s. (ISO 2631-1 §6.3.1, exponential form, τ = 1 s), `Figure::RunningRms`, the
//! quantity whose maximum is MTVV: on the exact path (`ComfortStepper`) and on the integrated
//! one (`WithComfort`) it equals the closed form for a sine at every communication point, its
//! maximum over the communication points is at most MTVV and, with fine points, MTVV to the
//! sampling.
//!
//! Closed form: for a_w = B sin(ωt + φ) since t = −∞,
//! E(t) = (1/τ) ∫ a_w²(u) e^{(u − t)/τ} du = B²/2 [1 − Re(e^{2i(ωt+φ)} / (1 + 2iωτ))],
//! and the running r.m.s. is √E.

use nalgebra::{Complex, DMatrix, DVector};
use ride_comfort::comfort::{
    Channel, ComfortOutput, ComfortSpec, ComfortStepper, Figure, Statistics, WeightedSystem,
    Weighting, WithComfort, RUNNING_TIME,
};
use ride_comfort::integrate::{Dopri5, OdeModel, Road, Tolerances};
use std::f64::consts::PI;

type C = Complex<f64>;

/// Steady E of B sin(ωt + φ) at t (module documentation).
fn steady_e(b: f64, omega: f64, phase: f64, t: f64) -> f64 {
    let lag = C::new(1.0, 2.0 * omega * RUNNING_TIME);
    b * b / 2.0 * (1.0 - (C::from_polar(1.0, 2.0 * (omega * t + phase)) / lag).re)
}

/// MTVV² of the steady sine: the maximum of E, B²/2 (1 + 1/√(1 + 4ω²τ²)).
fn steady_mtvv2(b: f64, omega: f64) -> f64 {
    b * b / 2.0 * (1.0 + 1.0 / (1.0 + (2.0 * omega * RUNNING_TIME).powi(2)).sqrt())
}

/// x1' = ω x2, x2' = −ω x1 from x = [0, A]: x1 = A sin ωt, weighted.
fn sine_system(omega: f64, weighting: Weighting) -> WeightedSystem {
    let a = DMatrix::from_row_slice(2, 2, &[0.0, omega, -omega, 0.0]);
    let row = DVector::from_vec(vec![1.0, 0.0, 0.0, 0.0]);
    WeightedSystem::new(
        &a,
        &DMatrix::zeros(2, 1),
        &[Channel::weighted(row, weighting)],
    )
    .unwrap()
}

/// |W| and arg W at ω, and the filter's steady state for the input A sin ωt = Re(−iA e^{iωt}).
fn steady_filter(weighting: Weighting, omega: f64, amplitude: f64) -> (f64, f64, Vec<f64>) {
    let gain = weighting.transfer(C::new(0.0, omega));
    let fhat = weighting
        .filter()
        .harmonic_state(C::new(0.0, omega), C::new(0.0, -amplitude));
    (gain.norm(), gain.arg(), fhat.iter().map(|v| v.re).collect())
}

const CASES: [(Weighting, f64); 5] = [
    (Weighting::Wk, 1.0),
    (Weighting::Wk, 6.3),
    (Weighting::Wd, 2.0),
    (Weighting::We, 0.8),
    (Weighting::Wf, 0.2),
];
const AMPLITUDE: f64 = 1.3;

/// Exact path: the sine and its filter start in the steady state, E at its steady value, so
/// the closed form holds from the first step. Steps 1 ms, 23 ms and 0.37 s (longer than some
/// periods): √E after every step equals the closed form to 1e-9 relative of the mean B/√2
/// (round-off of the exact step over ≤ 10⁴ steps). The largest √E at the points is at most
/// MTVV (1e-12 for round-off), MTVV equals the closed-form maximum (1e-9, located maxima), and
/// at the 1 ms points the sampled maximum is MTVV to the sampling: E is smooth at its maximum,
/// so E_max − max E_i ≤ |E''|max (dt/2)²/2 with |E''| ≤ B²/2 · (2ω)²/√(1 + 4ω²τ²).
#[test]
fn exact_running_rms_of_a_sine_is_the_closed_form() {
    for (weighting, f) in CASES {
        let omega = 2.0 * PI * f;
        let (w_abs, phase, fhat) = steady_filter(weighting, omega, AMPLITUDE);
        let b = w_abs * AMPLITUDE;
        for dt in [1e-3_f64, 0.023, 0.37] {
            let mut stepper = ComfortStepper::new(sine_system(omega, weighting));
            let mut state = DVector::zeros(stepper.system().states());
            state[1] = AMPLITUDE;
            state.rows_mut(2, fhat.len()).copy_from_slice(&fhat);
            let mut stats: Statistics = stepper.statistics();
            stats.channels[0].running_mean_square = steady_e(b, omega, phase, 0.0);
            let mut sampled_max: f64 = 0.0;
            let steps = (12.0 / dt).ceil() as usize;
            for k in 1..=steps {
                stepper.advance(&mut state, &mut stats, &[0.0], &[0.0], dt);
                let got = Figure::RunningRms.value(&stats, 0, || f64::NAN);
                assert_eq!(got, stats.running_rms(0));
                let expected = steady_e(b, omega, phase, k as f64 * dt).sqrt();
                assert!(
                    (got - expected).abs() < 1e-9 * b / 2f64.sqrt(),
                    "{weighting:?} {f} Hz dt {dt} step {k}: {got} vs {expected}"
                );
                sampled_max = sampled_max.max(got);
            }
            let mtvv = stats.mtvv(0);
            let mtvv2 = steady_mtvv2(b, omega);
            assert!(
                (mtvv - mtvv2.sqrt()).abs() < 1e-9 * mtvv,
                "{weighting:?} {f} Hz"
            );
            assert!(
                sampled_max <= mtvv * (1.0 + 1e-12),
                "{weighting:?} {f} Hz dt {dt}"
            );
            if dt == 1e-3 {
                let curvature = b * b / 2.0 * (2.0 * omega).powi(2)
                    / (1.0 + (2.0 * omega * RUNNING_TIME).powi(2)).sqrt();
                let bound = curvature * (dt / 2.0).powi(2) / 2.0 + 1e-12 * mtvv2;
                assert!(
                    mtvv * mtvv - sampled_max * sampled_max <= bound,
                    "{weighting:?} {f} Hz: {mtvv} vs sampled {sampled_max}"
                );
            }
        }
    }
}

/// The sine oscillator as an ODE model (output x1 = A sin ωt).
#[derive(Clone, Copy)]
struct Sine(f64);

impl OdeModel for Sine {
    type Output = ();
    fn dimension(&self) -> usize {
        2
    }
    fn nominal(&self) -> Vec<f64> {
        vec![1.0, 1.0]
    }
    fn derivatives(&self, _t: f64, x: &[f64], _road: &Road, dx: &mut [f64]) {
        dx[0] = self.0 * x[1];
        dx[1] = -self.0 * x[0];
    }
    fn output(&self, _o: (), _t: f64, x: &[f64], _road: &Road) -> f64 {
        x[0]
    }
}

/// Integrated path (`WithComfort`, the roll models' and nonlinear quarter cars'): the same
/// steady start written into the appended states (filter after the model's two states, then
/// the channel's accumulators, E third), Dormand-Prince at rtol 1e-10 over 0.05 s
/// communication steps for 12 s. √E at every point equals the closed form to 1e-6 of B/√2
/// (the integrator's tolerance, with margin for its accumulation over 240 steps), and the
/// tracked MTVV is the closed-form maximum to 1e-6 and at least every sampled √E less 1e-6.
#[test]
fn integrated_running_rms_of_a_sine_is_the_closed_form() {
    for (weighting, f) in CASES {
        let omega = 2.0 * PI * f;
        let (w_abs, phase, fhat) = steady_filter(weighting, omega, AMPLITUDE);
        let b = w_abs * AMPLITUDE;
        let spec = ComfortSpec {
            enabled: true,
            ..ComfortSpec::default()
        }
        .channel((), Some(weighting))
        .figure(0, Figure::RunningRms)
        .figure(1, Figure::Mtvv);
        let model = WithComfort::new(Sine(omega), &spec);
        let road = Road {
            value: &[0.0],
            slope: &[0.0],
        };
        let mut x = model.initial_state(&[0.0, AMPLITUDE], &road);
        x[2..2 + fhat.len()].copy_from_slice(&fhat);
        let accumulators = 2 + fhat.len();
        x[accumulators + 2] = steady_e(b, omega, phase, 0.0);
        x[accumulators + 3] = x[accumulators + 2];
        let mut solver = Dopri5::new(Tolerances::scaled(1e-10, &model.nominal()));
        let dt = 0.05;
        let figure =
            |fig, t: f64, x: &[f64]| model.output(ComfortOutput::Figure(0, fig), t, x, &road);
        let mut sampled_max: f64 = 0.0;
        for k in 0..240 {
            let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
            let rhs = |t: f64, x: &[f64], dx: &mut [f64]| model.derivatives(t, x, &road, dx);
            solver.integrate(rhs, t0, t1, &mut x).unwrap();
            let got = figure(Figure::RunningRms, t1, &x);
            let expected = steady_e(b, omega, phase, t1).sqrt();
            assert!(
                (got - expected).abs() < 1e-6 * b / 2f64.sqrt(),
                "{weighting:?} {f} Hz at {t1}: {got} vs {expected}"
            );
            sampled_max = sampled_max.max(got);
        }
        let mtvv = figure(Figure::Mtvv, 12.0, &x);
        let expected = steady_mtvv2(b, omega).sqrt();
        assert!(
            (mtvv - expected).abs() < 1e-6 * expected,
            "{weighting:?} {f} Hz: {mtvv} vs {expected}"
        );
        assert!(sampled_max <= mtvv * (1.0 + 1e-6), "{weighting:?} {f} Hz");
    }
}
