//! Error norm and the PI step-size controller (Hairer & Wanner, Solving ODEs I, IV.2, Eq. 2.43c).

/// Mixed tolerances: component i is accepted when |err_i| <= atol_i + rtol * |x_i|.
#[derive(Clone, Debug, PartialEq)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: Vec<f64>,
}

impl Tolerances {
    /// The same relative tolerance for every component and absolute tolerance rtol * nominal_i.
    pub fn scaled(rtol: f64, nominal: &[f64]) -> Self {
        Tolerances {
            rtol,
            atol: nominal.iter().map(|n| rtol * n.abs()).collect(),
        }
    }

    /// RMS of err_i / (atol_i + rtol * max(|x_i|, |x_new_i|)).
    pub fn norm(&self, err: &[f64], x: &[f64], x_new: &[f64]) -> f64 {
        let sum: f64 = (0..err.len())
            .map(|i| {
                let scale = self.atol[i] + self.rtol * x[i].abs().max(x_new[i].abs());
                (err[i] / scale).powi(2)
            })
            .sum();
        (sum / err.len().max(1) as f64).sqrt()
    }
}

impl Tolerances {
    /// [`Self::norm`] without the held components [held.0, held.1) (their error is 0 by
    /// construction, `dopri5::Held`), still divided by the full dimension: the same value.
    pub fn norm_free(&self, err: &[f64], x: &[f64], x_new: &[f64], held: (usize, usize)) -> f64 {
        let n = err.len();
        let term = |i: usize| {
            let scale = self.atol[i] + self.rtol * x[i].abs().max(x_new[i].abs());
            (err[i] / scale).powi(2)
        };
        let (a, b) = (held.0.min(n), held.1.min(n).max(held.0.min(n)));
        let sum: f64 = (0..a).map(term).chain((b..n).map(term)).sum();
        (sum / n.max(1) as f64).sqrt()
    }
}

/// PI controller state: the error of the last accepted step.
#[derive(Clone, Copy, Debug)]
pub struct Controller {
    pub err_old: f64,
}

const SAFETY: f64 = 0.9;
const BETA: f64 = 0.04;
/// 1/5 - 0.75 beta (order 4 error estimate).
const ALPHA: f64 = 0.2 - BETA * 0.75;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

impl Default for Controller {
    fn default() -> Self {
        Controller { err_old: 1e-4 }
    }
}

impl Controller {
    /// Next step size after a step `h` with error norm `err`; `accepted` when err <= 1.
    pub fn next(&mut self, h: f64, err: f64, rejected_before: bool) -> (bool, f64) {
        if !err.is_finite() {
            return (false, h * MIN_FACTOR);
        }
        let fac11 = err.powf(ALPHA);
        if err <= 1.0 {
            let fac = (fac11 / self.err_old.powf(BETA) / SAFETY)
                .clamp(1.0 / MAX_FACTOR, 1.0 / MIN_FACTOR);
            self.err_old = err.max(1e-4);
            let mut h_new = h / fac;
            if rejected_before {
                h_new = h_new.min(h);
            }
            (true, h_new)
        } else {
            (false, h / (fac11 / SAFETY).min(1.0 / MIN_FACTOR))
        }
    }
}
