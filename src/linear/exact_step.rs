//! Exact stepping of x' = A x + B h for a road that is linear over the step (exact-step.md):
//! with z = [x; h; r], z' = [A B 0; 0 0 I; 0 0 0] z, so z(t + dt) = exp(that * dt) z(t) and
//!
//!   x(t + dt) = Phi x + Gamma_0 h + Gamma_1 r,
//!
//! the analytic solution to round-off for any dt (Van Loan). [Phi Gamma_0 Gamma_1] depends on dt
//! only: it is computed once per distinct step size and kept in a small cache, so a master with
//! a fixed step, or one alternating between a few, pays one matrix-vector product per step.
//!
//! The cached matrices are kept row-major in one contiguous buffer and applied with plain dot
//! loops: for the few states of these models that is several times faster than a dynamic gemv,
//! and a step allocates nothing.

use nalgebra::{DMatrix, DVector};

/// How many distinct step sizes are remembered.
const CACHE_SIZE: usize = 4;

#[derive(Clone, Debug)]
pub struct ExactStepper {
    augmented: DMatrix<f64>,
    states: usize,
    /// Step sizes (bit patterns) of the cached transitions; the first `cached` are valid.
    step_bits: [u64; CACHE_SIZE],
    cached: usize,
    /// [Phi Gamma_0 Gamma_1] of each cached step size, row-major, one after another.
    matrices: Vec<f64>,
    /// Cache slot used by the last step (checked first) and the next slot to replace.
    last: usize,
    next: usize,
    /// The next state, swapped with the caller's (no copy).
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

/// next = T z for row-major T of rows of width W = NX + 2 M, z = [x; h; r] gathered on the
/// stack: the sizes are constants, so the copies and dot products are unrolled. Sums in index
/// order.
#[inline(always)]
fn apply<const NX: usize, const M: usize, const W: usize>(
    matrix: &[f64],
    x: &[f64],
    h: &[f64],
    r: &[f64],
    next: &mut [f64],
) {
    let x: &[f64; NX] = x.try_into().expect("NX states");
    let h: &[f64; M] = h.try_into().expect("M inputs");
    let r: &[f64; M] = r.try_into().expect("M inputs");
    let mut z = [0.0; W];
    z[..NX].copy_from_slice(x);
    z[NX..NX + M].copy_from_slice(h);
    z[NX + M..].copy_from_slice(r);
    let next: &mut [f64; NX] = next.try_into().expect("NX states");
    for (row, out) in matrix.chunks_exact(W).zip(next) {
        let row: &[f64; W] = row.try_into().expect("rows of width W");
        *out = row.iter().zip(&z).fold(0.0, |s, (a, b)| s + a * b);
    }
}

/// As `apply` for any width.
fn apply_any(width: usize, matrix: &[f64], z: [&[f64]; 3], next: &mut [f64]) {
    for (row, out) in matrix.chunks_exact(width).zip(next) {
        let coefficients = row.iter();
        let values = z[0].iter().chain(z[1]).chain(z[2]);
        *out = coefficients.zip(values).fold(0.0, |s, (a, b)| s + a * b);
    }
}

impl ExactStepper {
    /// `augmented` from [`super::observation::augmented_matrix`], `states` = dim x.
    pub fn new(augmented: DMatrix<f64>, states: usize) -> Self {
        ExactStepper {
            augmented,
            states,
            step_bits: [0; CACHE_SIZE],
            cached: 0,
            matrices: Vec::new(),
            last: 0,
            next: 0,
            scratch: DVector::zeros(states),
        }
    }

    /// The augmented matrix [A B 0; 0 0 I; 0 0 0].
    pub fn augmented(&self) -> &DMatrix<f64> {
        &self.augmented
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

    /// Elements of one cached transition matrix.
    fn matrix_len(&self) -> usize {
        self.states * self.augmented.ncols()
    }

    fn slot_for(&mut self, dt: f64) -> usize {
        let bits = dt.to_bits();
        if self.last < self.cached && self.step_bits[self.last] == bits {
            return self.last;
        }
        if let Some(i) = self.step_bits[..self.cached]
            .iter()
            .position(|b| *b == bits)
        {
            self.last = i;
            return i;
        }
        let transition = self.transition(dt);
        let len = self.matrix_len();
        let i = if self.cached < CACHE_SIZE {
            self.matrices.reserve_exact(len);
            self.matrices.resize((self.cached + 1) * len, 0.0);
            self.cached += 1;
            self.cached - 1
        } else {
            let i = self.next;
            self.next = (i + 1) % CACHE_SIZE;
            i
        };
        let width = self.augmented.ncols();
        let target = &mut self.matrices[i * len..(i + 1) * len];
        for (r, row) in target.chunks_exact_mut(width).enumerate() {
            row.iter_mut()
                .enumerate()
                .for_each(|(c, v)| *v = transition[(r, c)]);
        }
        self.step_bits[i] = bits;
        self.last = i;
        i
    }

    /// Advances `x` by `dt` with the road h(t + s) = h + r s at each input.
    pub fn advance(&mut self, x: &mut DVector<f64>, h: &[f64], r: &[f64], dt: f64) {
        let (nx, m) = (self.states, h.len());
        assert!(
            x.len() == nx && r.len() == m && nx + 2 * m == self.augmented.ncols(),
            "state or road dimension does not match the model"
        );
        let i = self.slot_for(dt);
        let len = self.matrix_len();
        let matrix = &self.matrices[i * len..(i + 1) * len];
        let (state, next) = (x.as_slice(), self.scratch.as_mut_slice());
        // Unrolled kernels for the sizes of these models (states, road inputs).
        macro_rules! sizes {
            ($(($nx:literal, $m:literal))*) => {
                match (nx, m) {
                    $(($nx, $m) => apply::<$nx, $m, { $nx + 2 * $m }>(matrix, state, h, r, next),)*
                    _ => apply_any(nx + 2 * m, matrix, [state, h, r], next),
                }
            };
        }
        sizes!((2, 1)(4, 1)(6, 1)(8, 1)(4, 2)(6, 2)(8, 2)(10, 2)(12, 2)(
            8, 4
        )(10, 4)(12, 4)(14, 4));
        std::mem::swap(x, &mut self.scratch);
    }

    /// How many step sizes are cached (for tests and benchmarks).
    pub fn cached_step_sizes(&self) -> usize {
        self.cached
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped oscillator with one road input, in the augmented form of exact-step.md.
    fn stepper() -> ExactStepper {
        #[rustfmt::skip]
        let aug = DMatrix::from_row_slice(4, 4, &[
            0.0, 1.0, 0.0, 0.0,
            -400.0, -8.0, 400.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 0.0, 0.0,
        ]);
        ExactStepper::new(aug, 2)
    }

    /// Every step equals exp(aug dt) z computed directly, also when more distinct step sizes
    /// than the cache holds alternate (eviction). Tolerance: round-off of a 6-term dot product.
    #[test]
    fn advance_matches_the_matrix_exponential_with_cache_eviction() {
        let mut s = stepper();
        let reference = stepper();
        let mut x = DVector::from_vec(vec![0.01, -0.2]);
        let steps = [1e-3, 2e-3, 5e-4, 3e-3, 7e-3, 1e-3];
        for k in 0..60 {
            let dt = steps[k % steps.len()];
            let (h, r) = ([0.05 * k as f64], [-0.3]);
            let z = DVector::from_vec(vec![x[0], x[1], h[0], r[0]]);
            let expected = (&reference.augmented * dt).exp() * z;
            s.advance(&mut x, &h, &r, dt);
            for i in 0..2 {
                let scale = expected.rows(0, 2).amax().max(1e-3);
                assert!((x[i] - expected[i]).abs() <= 1e-13 * scale, "step {k}");
            }
        }
        assert_eq!(s.cached_step_sizes(), CACHE_SIZE);
    }
}
