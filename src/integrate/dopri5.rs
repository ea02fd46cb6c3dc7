//! The Dormand-Prince 5(4) integrator (see the module documentation of `integrate`).
// Stage arithmetic indexes several parallel vectors by component: plain index loops read best.
#![allow(clippy::needless_range_loop)]

use super::control::{Controller, Tolerances};
use super::tableau::{A, C, D, E};

/// Why an integration stopped early. The state is left at the last accepted point.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError {
    /// The step size fell below the resolution of the time axis at `t`.
    StepSizeUnderflow { t: f64, h: f64 },
    /// The derivatives are not finite at `t`.
    NotFinite { t: f64 },
    /// More than `MAX_STEPS` steps in one call.
    TooManySteps { t: f64 },
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::StepSizeUnderflow { t, h } => write!(f, "step size {h} underflow at t = {t}"),
            Self::NotFinite { t } => write!(f, "the derivatives are not finite at t = {t}"),
            Self::TooManySteps { t } => {
                write!(f, "more than {MAX_STEPS} steps, stopped at t = {t}")
            }
        }
    }
}

/// Upper bound of the steps of one `integrate` call.
pub const MAX_STEPS: usize = 1_000_000;

/// What an observer wants after seeing an accepted step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    Continue,
    /// End the integration at this time inside the step just seen (an event).
    StopAt(f64),
}

/// Counters of work done (cumulative).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Stats {
    pub accepted: usize,
    pub rejected: usize,
    pub evaluations: usize,
}

/// Components [start, end) of the state that the integrator holds: their derivative is 0 by
/// construction (the mode of a hybrid model, `OdeModel::held`), so they are left out of the
/// stage sums, the error estimate and the continuous extension. The result is the same bit for
/// bit (a stage of a held component is x + h 0 = x, its error 0, its extension x); the error
/// norm still divides by the full dimension.
pub type Held = (usize, usize);

/// The component indices below `n` that are not held, as two ranges.
#[inline(always)]
fn free(held: Held, n: usize) -> [std::ops::Range<usize>; 2] {
    let (a, b) = (held.0.min(n), held.1.min(n));
    [0..a, b.max(a)..n]
}

/// The 4th-order continuous extension over the last accepted step [t0, t0 + h]:
/// x(t0 + theta h) = r0 + theta (r1 + (1 - theta) (r2 + theta (r3 + (1 - theta) r4))); a held
/// component is r0.
#[derive(Clone, Debug)]
pub struct DenseOutput {
    pub t0: f64,
    pub h: f64,
    r: [Vec<f64>; 5],
    held: Held,
}

impl DenseOutput {
    fn new(n: usize) -> Self {
        DenseOutput {
            t0: 0.0,
            h: 0.0,
            r: std::array::from_fn(|_| vec![0.0; n]),
            held: (0, 0),
        }
    }

    /// The interpolated state at `t` (within the step; extrapolates outside it).
    pub fn at(&self, t: f64, out: &mut [f64]) {
        let theta = (t - self.t0) / self.h;
        let theta1 = 1.0 - theta;
        let r = &self.r;
        let n = out.len();
        let [first, last] = free(self.held, n);
        out[first.end..last.start].copy_from_slice(&r[0][first.end..last.start]);
        for range in [first, last] {
            for i in range {
                out[i] = r[0][i]
                    + theta * (r[1][i] + theta1 * (r[2][i] + theta * (r[3][i] + theta1 * r[4][i])));
            }
        }
    }
}

/// Dormand-Prince 5(4) with FSAL, PI control and dense output, for x' = f(t, x), x in R^n.
#[derive(Clone, Debug)]
pub struct Dopri5 {
    tolerances: Tolerances,
    /// The step size the next call starts with (0: choose one).
    h: f64,
    controller: Controller,
    k: [Vec<f64>; 7],
    stage: Vec<f64>,
    x_new: Vec<f64>,
    err: Vec<f64>,
    dense: DenseOutput,
    /// Components held constant (`Held`).
    held: Held,
    /// The event search's scratch space (`events::integrate_hybrid`).
    pub(super) events: super::events::Scratch,
    pub stats: Stats,
}

/// Step-size memory kept across calls (for FMU states): [h, err_old].
pub type Memory = [f64; 2];

impl Dopri5 {
    pub fn new(tolerances: Tolerances) -> Self {
        let n = tolerances.atol.len();
        Dopri5 {
            tolerances,
            h: 0.0,
            controller: Controller::default(),
            k: std::array::from_fn(|_| vec![0.0; n]),
            stage: vec![0.0; n],
            x_new: vec![0.0; n],
            err: vec![0.0; n],
            dense: DenseOutput::new(n),
            held: (0, 0),
            events: Default::default(),
            stats: Default::default(),
        }
    }

    pub fn dimension(&self) -> usize {
        self.stage.len()
    }

    /// Holds components [start, end) constant from now on (`Held`): the caller promises their
    /// derivative is exactly 0. An empty range integrates every component.
    pub fn hold(&mut self, held: std::ops::Range<usize>) {
        let n = self.dimension();
        let held = if held.start < held.end {
            (held.start.min(n), held.end.min(n))
        } else {
            (0, 0)
        };
        self.held = held;
        self.dense.held = held;
    }

    /// The step-size memory, to save with a state.
    pub fn memory(&self) -> Memory {
        [self.h, self.controller.err_old]
    }

    pub fn set_memory(&mut self, memory: Memory) {
        self.h = memory[0];
        self.controller.err_old = memory[1];
    }

    /// The continuous extension over the last accepted step.
    pub fn dense(&self) -> &DenseOutput {
        &self.dense
    }

    /// Fixed steps of size (t1 - t0) / n without error control (for order checks).
    pub fn integrate_fixed<F>(&mut self, mut f: F, t0: f64, t1: f64, x: &mut [f64], n: usize)
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        let h = (t1 - t0) / n as f64;
        f(t0, x, &mut self.k[0]);
        for i in 0..n {
            self.attempt(&mut f, t0 + i as f64 * h, h, x);
            x.copy_from_slice(&self.x_new);
            self.k.swap(0, 6);
        }
    }

    /// Integrates x from t0 to t1 > t0, ending exactly on t1.
    pub fn integrate<F>(
        &mut self,
        f: F,
        t0: f64,
        t1: f64,
        x: &mut [f64],
    ) -> Result<(), IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        self.integrate_observed(f, t0, t1, x, |_| Verdict::Continue)
            .map(|_| ())
    }

    /// As [`Self::integrate`], calling `observer` with the dense output of every accepted step;
    /// it may end the integration inside that step (event location). Returns the end time.
    pub fn integrate_observed<F, O>(
        &mut self,
        mut f: F,
        t0: f64,
        t1: f64,
        x: &mut [f64],
        mut observer: O,
    ) -> Result<f64, IntegrationError>
    where
        F: FnMut(f64, &[f64], &mut [f64]),
        O: FnMut(&DenseOutput) -> Verdict,
    {
        if t1 <= t0 {
            return Ok(t0);
        }
        f(t0, x, &mut self.k[0]);
        self.stats.evaluations += 1;
        if !all_finite(&self.k[0]) || !all_finite(x) {
            return Err(IntegrationError::NotFinite { t: t0 });
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(&mut f, t0, x, t1 - t0);
        }
        let mut t = t0;
        let mut rejected_before = false;
        for _ in 0..MAX_STEPS {
            let planned = self.h;
            let last = t + 1.01 * planned >= t1;
            let h = if last { t1 - t } else { planned };
            if h <= 16.0 * f64::EPSILON * t.abs() && !last {
                return Err(IntegrationError::StepSizeUnderflow { t, h });
            }
            let err = self.attempt(&mut f, t, h, x);
            let (accepted, h_new) = self.controller.next(h, err, rejected_before);
            if !accepted {
                self.stats.rejected += 1;
                rejected_before = true;
                self.h = h_new;
                if h_new <= 16.0 * f64::EPSILON * t.abs().max(1e-300) {
                    return Err(IntegrationError::StepSizeUnderflow { t, h: h_new });
                }
                continue;
            }
            self.stats.accepted += 1;
            rejected_before = false;
            // A step cut short to land on t1 does not shrink the step of the next call; the
            // step stays finite (it is saved with FMU states) even after an interval of DBL_MAX.
            self.h = if last { h_new.max(planned) } else { h_new }.min(f64::MAX);
            self.fill_dense(t, h, x);
            let t_next = if last { t1 } else { t + h };
            if let Verdict::StopAt(te) = observer(&self.dense) {
                let te = te.clamp(t, t_next);
                self.dense.at(te, x);
                return Ok(te);
            }
            x.copy_from_slice(&self.x_new);
            self.k.swap(0, 6); // FSAL
            t = t_next;
            if last {
                return Ok(t1);
            }
        }
        Err(IntegrationError::TooManySteps { t })
    }

    /// One trial step from (t, x) by h: x_new, k[1..7], and the error norm.
    fn attempt<F>(&mut self, f: &mut F, t: f64, h: f64, x: &[f64]) -> f64
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        let (n, held) = (x.len(), self.held);
        // Held components: the stage is x (x + h 0 exactly), the error 0.
        let [first, last] = free(held, n);
        self.stage[first.end..last.start].copy_from_slice(&x[first.end..last.start]);
        // Stage by stage with the stage number a constant (the sums unrolled).
        self.stage_sum::<1>(f, t, h, x);
        self.stage_sum::<2>(f, t, h, x);
        self.stage_sum::<3>(f, t, h, x);
        self.stage_sum::<4>(f, t, h, x);
        self.stage_sum::<5>(f, t, h, x);
        self.stage_sum::<6>(f, t, h, x);
        self.stats.evaluations += 6;
        // Stage 7 was evaluated at x_new (FSAL): the 5th-order solution is stage 6's argument.
        self.x_new.copy_from_slice(&self.stage);
        for range in free(held, n) {
            for i in range {
                self.err[i] = h * (0..7).map(|j| E[j] * self.k[j][i]).sum::<f64>();
            }
        }
        if !all_finite(&self.x_new) || !all_finite(&self.k[6]) {
            return f64::NAN;
        }
        self.tolerances.norm_free(&self.err, x, &self.x_new, held)
    }

    /// Stage S: its argument x + h sum_j<S a_Sj k_j (summed from j = 0 up, as an iterator sum)
    /// and k_S.
    #[inline(always)]
    fn stage_sum<const S: usize>(
        &mut self,
        f: &mut impl FnMut(f64, &[f64], &mut [f64]),
        t: f64,
        h: f64,
        x: &[f64],
    ) {
        let a = &A[S];
        for range in free(self.held, x.len()) {
            for i in range {
                let mut incr = a[0] * self.k[0][i];
                for j in 1..S {
                    incr += a[j] * self.k[j][i];
                }
                self.stage[i] = x[i] + h * incr;
            }
        }
        f(t + C[S] * h, &self.stage, &mut self.k[S]);
    }

    fn fill_dense(&mut self, t: f64, h: f64, x: &[f64]) {
        let d = &mut self.dense;
        d.t0 = t;
        d.h = h;
        d.r[0].copy_from_slice(x);
        let k = &self.k;
        for range in free(self.held, x.len()) {
            for i in range {
                let diff = self.x_new[i] - x[i];
                let bspl = h * k[0][i] - diff;
                d.r[1][i] = diff;
                d.r[2][i] = bspl;
                d.r[3][i] = diff - h * k[6][i] - bspl;
                d.r[4][i] = h * (0..7).map(|j| D[j] * k[j][i]).sum::<f64>();
            }
        }
    }

    /// Hairer's starting step (Solving ODEs I, II.4): h ~ (0.01 / max(|f|, |f'|))^(1/5) scaled.
    fn initial_step<F>(&mut self, f: &mut F, t: f64, x: &[f64], span: f64) -> f64
    where
        F: FnMut(f64, &[f64], &mut [f64]),
    {
        let d0 = self.tolerances.norm(x, x, x);
        let d1 = self.tolerances.norm(&self.k[0], x, x);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let h0 = h0.min(span);
        for i in 0..x.len() {
            self.stage[i] = x[i] + h0 * self.k[0][i];
        }
        f(t + h0, &self.stage, &mut self.k[1]);
        self.stats.evaluations += 1;
        for i in 0..x.len() {
            self.err[i] = (self.k[1][i] - self.k[0][i]) / h0;
        }
        let d2 = self.tolerances.norm(&self.err, x, x);
        let h1 = if d1.max(d2) <= 1e-15 {
            (1e-6f64).max(h0 * 1e-3)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        (100.0 * h0).min(h1).min(span)
    }
}

/// Every value finite: 0 x is 0 for a finite x and NaN otherwise (no early exit, no branch
/// per component).
fn all_finite(v: &[f64]) -> bool {
    v.iter().fold(0.0, |s, x| s + 0.0 * x) == 0.0
}
