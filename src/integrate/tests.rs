//! Dopri5 against closed-form solutions.

use super::*;

fn decay(_t: f64, x: &[f64], dx: &mut [f64]) {
    dx[0] = -x[0];
}

/// x'' = -w^2 x as [x, x'].
fn oscillator(w: f64) -> impl FnMut(f64, &[f64], &mut [f64]) {
    move |_t, x, dx| {
        dx[0] = x[1];
        dx[1] = -w * w * x[0];
    }
}

fn solver(rtol: f64, n: usize) -> Dopri5 {
    Dopri5::new(Tolerances::scaled(rtol, &vec![1.0; n]))
}

/// x' = -x, x(0) = 1: x(5) = e^-5. The global error stays below the tolerance (the local
/// error per unit step is controlled to rtol and this problem damps earlier errors).
#[test]
fn exponential_decay_within_tolerance() {
    for rtol in [1e-6, 1e-8, 1e-10] {
        let mut s = solver(rtol, 1);
        let mut x = [1.0];
        s.integrate(decay, 0.0, 5.0, &mut x).unwrap();
        let exact = (-5.0f64).exp();
        assert!((x[0] - exact).abs() < rtol, "rtol {rtol}: {}", x[0] - exact);
    }
}

/// Harmonic oscillator (1 Hz): after `periods` periods the error is below 2 rtol per period
/// (an undamped system keeps every local error, so the global error grows linearly with time;
/// measured ~1.25 rtol per period), and it shrinks in proportion to the tolerance.
#[test]
fn harmonic_oscillator_within_tolerance() {
    let w = 2.0 * std::f64::consts::PI;
    for periods in [1.0, 10.0] {
        let mut errors = Vec::new();
        for rtol in [1e-7, 1e-9] {
            let mut s = solver(rtol, 2);
            let mut x = [1.0, 0.0];
            s.integrate(oscillator(w), 0.0, periods, &mut x).unwrap();
            let e = (x[0] - 1.0).abs().max((x[1] / w).abs());
            assert!(e < 2.0 * rtol * periods, "rtol {rtol}: error {e}");
            errors.push(e);
        }
        assert!(errors[1] < errors[0] / 30.0, "{errors:?}");
    }
}

/// Fixed steps: halving h divides the error by ~2^5 = 32 (fifth order).
#[test]
fn fifth_order_convergence() {
    let w = 2.0 * std::f64::consts::PI;
    let error = |n: usize| {
        let mut s = solver(1e-6, 2);
        let mut x = [1.0, 0.0];
        s.integrate_fixed(oscillator(w), 0.0, 1.0, &mut x, n);
        (x[0] - 1.0).abs().max((x[1] / w).abs())
    };
    let (e1, e2, e3) = (error(20), error(40), error(80));
    for ratio in [e1 / e2, e2 / e3] {
        let order = ratio.log2();
        assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    }
}

/// Cutting [0, 10] into 1000 calls changes the result only within the tolerance, and each
/// call ends exactly on its end point.
#[test]
fn result_independent_of_call_boundaries() {
    let w = 2.0 * std::f64::consts::PI;
    let rtol = 1e-9;
    let mut whole = [1.0, 0.0];
    let mut one = solver(rtol, 2);
    one.integrate(oscillator(w), 0.0, 10.0, &mut whole).unwrap();
    let mut pieces = [1.0, 0.0];
    let mut s = solver(rtol, 2);
    for i in 0..1000 {
        let (a, b) = (i as f64 * 0.01, (i + 1) as f64 * 0.01);
        s.integrate(oscillator(w), a, b, &mut pieces).unwrap();
    }
    // Both are within 20 rtol of the exact solution (test above): they agree within that.
    assert!((whole[0] - pieces[0]).abs() < 20.0 * rtol);
    assert!((whole[1] - pieces[1]).abs() < 20.0 * rtol * w);
    // Landing on each end point costs at most one extra step per call: the step is kept
    // across calls and not shrunk by the short last step of a call.
    assert!(
        s.stats.accepted <= one.stats.accepted + 1000,
        "{:?} vs {:?}",
        s.stats,
        one.stats
    );
}

/// The continuous extension is 4th order inside every step: at rtol 1e-9 its error at
/// arbitrary interior points is a small multiple of the tolerance.
#[test]
fn dense_output_accuracy() {
    let w = 2.0 * std::f64::consts::PI;
    let mut s = solver(1e-9, 2);
    let mut x = [1.0, 0.0];
    let mut worst = 0.0f64;
    let mut out = [0.0; 2];
    s.integrate_observed(oscillator(w), 0.0, 3.0, &mut x, |d| {
        for theta in [0.1, 0.37, 0.5, 0.81] {
            let t = d.t0 + theta * d.h;
            d.at(t, &mut out);
            worst = worst.max((out[0] - (w * t).cos()).abs());
        }
        Verdict::Continue
    })
    .unwrap();
    assert!(worst < 1e-7, "dense error {worst}");
}

/// Event location on the dense output: x' = -x reaches 1/2 at t = ln 2.
#[test]
fn stop_at_event() {
    let mut s = solver(1e-10, 1);
    let mut x = [1.0];
    let mut y = [0.0];
    let end = s
        .integrate_observed(decay, 0.0, 5.0, &mut x, |d| {
            d.at(d.t0 + d.h, &mut y);
            if y[0] > 0.5 {
                return Verdict::Continue;
            }
            let (mut a, mut b) = (d.t0, d.t0 + d.h);
            for _ in 0..60 {
                let m = 0.5 * (a + b);
                d.at(m, &mut y);
                if y[0] > 0.5 {
                    a = m
                } else {
                    b = m
                }
            }
            Verdict::StopAt(0.5 * (a + b))
        })
        .unwrap();
    assert!((end - 2f64.ln()).abs() < 1e-8, "{end}");
    assert!((x[0] - 0.5).abs() < 1e-8);
}

/// x' = x^2, x(0) = 1 blows up at t = 1: the integration fails instead of returning garbage.
#[test]
fn blow_up_is_an_error() {
    let mut s = solver(1e-8, 1);
    let mut x = [1.0];
    let r = s.integrate(|_, x, dx| dx[0] = x[0] * x[0], 0.0, 2.0, &mut x);
    assert!(r.is_err(), "{r:?} x = {x:?}");
}

/// A ball dropped from 1 m bouncing with restitution e: the hybrid integration locates every
/// impact (x = 0) to the root tolerance, so the impact times follow the closed form
/// t_1 = sqrt(2/g), t_(k+1) = t_k + 2 e^k sqrt(2/g), and the state after the last one is exact.
struct Ball;

const G: f64 = 9.81;
const E_RESTITUTION: f64 = 0.8;

impl OdeModel for Ball {
    type Output = ();
    fn dimension(&self) -> usize {
        3
    }
    fn nominal(&self) -> Vec<f64> {
        vec![1.0; 3]
    }
    /// [height, velocity, impacts]
    fn derivatives(&self, _t: f64, x: &[f64], _road: &Road, dx: &mut [f64]) {
        dx[0] = x[1];
        dx[1] = -G;
        dx[2] = 0.0;
    }
    fn output(&self, _o: (), _t: f64, x: &[f64], _road: &Road) -> f64 {
        x[0]
    }
    fn switches(&self) -> usize {
        1
    }
    fn switching(&self, _t: f64, x: &[f64], _road: &Road, g: &mut [f64]) {
        g[0] = x[0];
    }
    fn switch(&self, _i: usize, _t: f64, x: &mut [f64], _road: &Road) {
        x[1] *= -E_RESTITUTION;
        x[2] += 1.0;
    }
}

#[test]
fn bouncing_ball_impacts_at_the_closed_form_times() {
    let mut s = solver(1e-10, 3);
    let mut x = [1.0, 0.0, 0.0];
    let road = Road {
        value: &[],
        slope: &[],
    };
    let fall = (2.0 / G).sqrt();
    // Five impacts: 1 + 2 (e + e^2 + e^3 + e^4) fall times; stop halfway to the sixth.
    let mut impacts = vec![fall];
    for k in 1..6 {
        impacts.push(impacts[k - 1] + 2.0 * E_RESTITUTION.powi(k as i32) * fall);
    }
    let t_end = 0.5 * (impacts[4] + impacts[5]);
    let mut t = 0.0;
    let mut count = 0;
    while t < t_end {
        let next = (t + 0.01).min(t_end);
        count += integrate_hybrid(&mut s, &Ball, t, next, &mut x, &road).unwrap();
        t = next;
    }
    assert_eq!(count, 5);
    // After the 5th impact the ball flies with v = e^5 sqrt(2 g) from t_5.
    let (v5, t5) = (E_RESTITUTION.powi(5) * (2.0 * G).sqrt(), impacts[4]);
    let tau = t_end - t5;
    let height = v5 * tau - 0.5 * G * tau * tau;
    assert!((x[0] - height).abs() < 1e-9, "{} vs {height}", x[0]);
    assert!((x[1] - (v5 - G * tau)).abs() < 1e-9, "{}", x[1]);
}
