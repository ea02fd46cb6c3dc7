//! Exact stepping of x' = A x + B h for a road that is linear over the step (exact-step.md):
//! with z = [x; h; r], z' = [A B 0; 0 0 I; 0 0 0] z, so z(t + dt) = exp(that * dt) z(t) and
//!
//!   x(t + dt) = Phi x + Gamma_0 h + Gamma_1 r,
//!
//! the analytic solution to round-off for any dt (Van Loan). [Phi Gamma_0 Gamma_1] depends on dt
//! only: it is computed once per distinct step size and kept in a small cache, so a master with
//! a fixed step, or one alternating between a few, pays one matrix-vector product per step.

use nalgebra::{DMatrix, DVector};

/// How many distinct step sizes are remembered.
const CACHE_SIZE: usize = 4;

#[derive(Clone, Debug)]
struct Transition {
    step_bits: u64,
    /// [Phi Gamma_0 Gamma_1]: nx x (nx + 2m).
    matrix: DMatrix<f64>,
}

#[derive(Clone, Debug)]
pub struct ExactStepper {
    augmented: DMatrix<f64>,
    states: usize,
    cache: Vec<Transition>,
    /// Cache slot used by the last step (checked first) and the next slot to replace.
    last: usize,
    next: usize,
    z: DVector<f64>,
    scratch: DVector<f64>,
}

/// Diagonal D (powers of 2, so scaling is exact) that balances row and column norms of `a`
/// (Parlett and Reinsch).
fn balancing(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut d = vec![1.0; n];
    for _ in 0..64 {
        let mut converged = true;
        for i in 0..n {
            let off = |k: usize| (0..n).filter(move |&j| j != k);
            let c: f64 = off(i).map(|j| (a[(j, i)] * d[i] / d[j]).abs()).sum();
            let r: f64 = off(i).map(|j| (a[(i, j)] * d[j] / d[i]).abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut c2, mut r2, mut f) = (c, r, 1.0);
            while c2 < r2 / 2.0 {
                (c2, r2, f) = (c2 * 2.0, r2 / 2.0, f * 2.0);
            }
            while c2 >= r2 * 2.0 {
                (c2, r2, f) = (c2 / 2.0, r2 * 2.0, f / 2.0);
            }
            if c2 + r2 < 0.95 * (c + r) {
                converged = false;
                d[i] *= f;
            }
        }
        if converged {
            break;
        }
    }
    d
}

impl ExactStepper {
    /// `augmented` from [`super::observation::augmented_matrix`], `states` = dim x.
    pub fn new(augmented: DMatrix<f64>, states: usize) -> Self {
        let size = augmented.nrows();
        ExactStepper {
            augmented,
            states,
            cache: Vec::with_capacity(CACHE_SIZE),
            last: 0,
            next: 0,
            z: DVector::zeros(size),
            scratch: DVector::zeros(states),
        }
    }

    /// [Phi Gamma_0 Gamma_1] for step `dt`.
    pub fn transition(&self, dt: f64) -> DMatrix<f64> {
        // exp(A) = D exp(D^-1 A D) D^-1: balancing keeps exp accurate in the small blocks when
        // states, inputs and their slopes differ in scale by orders of magnitude.
        let a = &self.augmented * dt;
        let d = balancing(&a);
        let scaled = DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)] * d[j] / d[i]);
        let e = scaled.exp();
        DMatrix::from_fn(self.states, a.ncols(), |i, j| e[(i, j)] * d[i] / d[j])
    }

    fn slot_for(&mut self, dt: f64) -> usize {
        let bits = dt.to_bits();
        if self
            .cache
            .get(self.last)
            .is_some_and(|t| t.step_bits == bits)
        {
            return self.last;
        }
        if let Some(i) = self.cache.iter().position(|t| t.step_bits == bits) {
            self.last = i;
            return i;
        }
        let entry = Transition {
            step_bits: bits,
            matrix: self.transition(dt),
        };
        let i = if self.cache.len() < CACHE_SIZE {
            self.cache.push(entry);
            self.cache.len() - 1
        } else {
            let i = self.next;
            self.cache[i] = entry;
            self.next = (i + 1) % CACHE_SIZE;
            i
        };
        self.last = i;
        i
    }

    /// Advances `x` by `dt` with the road h(t + s) = h + r s at each input.
    pub fn advance(&mut self, x: &mut DVector<f64>, h: &[f64], r: &[f64], dt: f64) {
        let (nx, m) = (self.states, h.len());
        self.z.rows_mut(0, nx).copy_from(x);
        self.z.rows_mut(nx, m).copy_from_slice(h);
        self.z.rows_mut(nx + m, m).copy_from_slice(r);
        let i = self.slot_for(dt);
        self.scratch.gemv(1.0, &self.cache[i].matrix, &self.z, 0.0);
        x.copy_from(&self.scratch);
    }

    /// How many step sizes are cached (for tests and benchmarks).
    pub fn cached_step_sizes(&self) -> usize {
        self.cache.len()
    }
}
