//! Exact stepping of x' = A x + B h for a road that is linear over the step (docs/chapter-notes.md,
//! "Exact stepping"):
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

use super::kernel::{dispatch, dot, Kernel};

/// How many distinct step sizes are remembered.
const CACHE_SIZE: usize = 4;

/// Largest 1-norm of the balanced A dt whose exponential is formed. nalgebra's scaling and
/// squaring takes s = log2(norm / 4.25) squarings: this bound keeps s <= 50, its powers
/// A^4..A^10 far from overflow, and refuses (rather than loops on) an infinite norm.
pub const MAX_EXPONENT_NORM: f64 = 4.25 * (1u64 << 50) as f64;

#[derive(Clone, Debug)]
pub struct ExactStepper {
    /// The stored part of the augmented matrix, row-major, `stored_columns` values a row: [A B]
    /// when the rest is the fixed [0; 0 0 I; 0 0 0] of z = [x; h; r] (formed on demand,
    /// [`Self::augmented`]: less memory per instance, issue 13), else every row in full.
    rows: Box<[f64]>,
    stored_columns: usize,
    width: usize,
    states: usize,
    /// Step sizes (bit patterns) of the cached transitions; the first `cached` are valid.
    step_bits: [u64; CACHE_SIZE],
    cached: usize,
    /// [Phi Gamma_0 Gamma_1] of each cached step size, row-major, one after another.
    matrices: Vec<f64>,
    /// Cache slot used by the last step (checked first) and the next slot to replace.
    last: usize,
    next: usize,
    /// The next state, swapped with the caller's on success (no copy, no allocation).
    scratch: DVector<f64>,
}

/// The entry of [A B 0; 0 0 I; 0 0 0] over z = [x; h; r] outside [A B] (`states` = dim x,
/// `inputs` = dim h), or None inside [A B].
fn fixed_entry(i: usize, j: usize, states: usize, inputs: usize) -> Option<f64> {
    match (i < states, j < states + inputs) {
        (true, true) => None,
        (true, false) => Some(0.0),
        (false, _) => Some(f64::from(u8::from(i < states + inputs && j == i + inputs))),
    }
}

/// The dimension of h when `augmented` is [A B 0; 0 0 I; 0 0 0] over z = [x; h; r] (every
/// fixed entry exactly, +0.0 for the zeros), else None.
fn canonical_inputs(augmented: &DMatrix<f64>, states: usize) -> Option<usize> {
    let width = augmented.ncols();
    let inputs = width.checked_sub(states).filter(|extra| extra % 2 == 0)? / 2;
    let canonical = augmented.nrows() == width
        && (0..width).all(|i| {
            (0..width).all(|j| {
                fixed_entry(i, j, states, inputs)
                    .is_none_or(|fixed| augmented[(i, j)].to_bits() == fixed.to_bits())
            })
        });
    canonical.then_some(inputs)
}

/// Largest power of 2 by which balancing may scale a coordinate: bounds its loops.
const MAX_BALANCING_EXPONENT: i32 = 256;

/// Diagonal D (powers of 2, so scaling is exact) that balances row and column norms of `a`
/// (Parlett and Reinsch). Rows or columns whose sums are not finite are left alone, and every
/// scale stays within 2^+-MAX_BALANCING_EXPONENT, so the loops end for any input.
fn balancing(a: &DMatrix<f64>) -> Vec<f64> {
    let n = a.nrows();
    let mut d = vec![1.0; n];
    let limit = 2f64.powi(MAX_BALANCING_EXPONENT);
    for _ in 0..64 {
        let mut converged = true;
        for i in 0..n {
            let off = |k: usize| (0..n).filter(move |&j| j != k);
            let c: f64 = off(i).map(|j| (a[(j, i)] * d[i] / d[j]).abs()).sum();
            let r: f64 = off(i).map(|j| (a[(i, j)] * d[j] / d[i]).abs()).sum();
            if c == 0.0 || r == 0.0 || !(c + r).is_finite() {
                continue;
            }
            let (mut c2, mut r2, mut f) = (c, r, 1.0);
            while c2 < r2 / 2.0 && d[i] * f < limit {
                (c2, r2, f) = (c2 * 2.0, r2 / 2.0, f * 2.0);
            }
            while c2 >= r2 * 2.0 && d[i] * f > 1.0 / limit {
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

/// Largest column sum of |a|.
fn one_norm(a: &DMatrix<f64>) -> f64 {
    a.column_iter()
        .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// next = T z for the row-major `matrix` T (rows over z = [x; h; r]); the body returns
/// sum |next_i| (not finite if an entry is not, or if the sum overflows).
struct Advance<'a> {
    matrix: &'a [f64],
    x: &'a [f64],
    h: &'a [f64],
    r: &'a [f64],
    next: &'a mut [f64],
}

impl Kernel for Advance<'_> {
    type Output = f64;
    #[inline(always)]
    fn state(&self) -> &[f64] {
        self.x
    }
    #[inline(always)]
    fn inputs(&self) -> usize {
        self.h.len()
    }
    #[inline(always)]
    fn road(&self, j: usize) -> (f64, f64) {
        (self.h[j], self.r[j])
    }
    #[inline(always)]
    fn body(self, z: &[f64], states: usize, width: usize) -> f64 {
        let (matrix, next) = (&self.matrix[..states * width], &mut self.next[..states]);
        let mut sum = 0.0;
        for i in 0..states {
            next[i] = dot(&matrix[i * width..(i + 1) * width], z, width);
            sum += next[i].abs();
        }
        sum
    }
}

impl ExactStepper {
    /// `augmented` from [`super::observation::augmented_matrix`], `states` = dim x.
    pub fn new(augmented: DMatrix<f64>, states: usize) -> Self {
        let width = augmented.ncols();
        let (stored_rows, stored_columns) = match canonical_inputs(&augmented, states) {
            Some(inputs) => (states, states + inputs),
            None => (augmented.nrows(), width),
        };
        let rows = (0..stored_rows)
            .flat_map(|i| (0..stored_columns).map(move |j| (i, j)))
            .map(|(i, j)| augmented[(i, j)])
            .collect();
        ExactStepper {
            rows,
            stored_columns,
            width,
            states,
            step_bits: [0; CACHE_SIZE],
            cached: 0,
            matrices: Vec::new(),
            last: 0,
            next: 0,
            scratch: DVector::zeros(states),
        }
    }

    /// The augmented matrix [A B 0; 0 0 I; 0 0 0], formed from the stored rows.
    pub fn augmented(&self) -> DMatrix<f64> {
        let (width, columns) = (self.width, self.stored_columns);
        if columns == width {
            return DMatrix::from_fn(width, width, |i, j| self.rows[i * width + j]);
        }
        let inputs = columns - self.states;
        DMatrix::from_fn(width, width, |i, j| {
            fixed_entry(i, j, self.states, inputs).unwrap_or_else(|| self.rows[i * columns + j])
        })
    }

    /// [Phi Gamma_0 Gamma_1] for step `dt`, or why it cannot be formed: a step that is not
    /// finite and positive, an A dt that is not finite or too large for the exponential
    /// ([`MAX_EXPONENT_NORM`]), or a transition that is not finite. Never loops: every check
    /// comes before `exp`.
    pub fn transition(&self, dt: f64) -> Result<DMatrix<f64>, String> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("the step size {dt} s is not finite and positive"));
        }
        let Some((scaled, d)) = self.balanced_exponent(dt) else {
            return Err(format!(
                "a step of {dt:e} s makes A dt non-finite: the step is too long for this model"
            ));
        };
        let norm = one_norm(&scaled);
        if norm.is_nan() || norm > MAX_EXPONENT_NORM {
            return Err(format!(
                "a step of {dt:e} s is too long for this model: the exponent's norm \
                 ||A dt|| = {norm:e} exceeds {MAX_EXPONENT_NORM:e} (about 50 halvings); \
                 use shorter communication steps"
            ));
        }
        let e = scaled.exp();
        let t = DMatrix::from_fn(self.states, e.ncols(), |i, j| e[(i, j)] * d[i] / d[j]);
        if t.iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "the transition matrix over a step of {dt:e} s is not finite"
            ));
        }
        Ok(t)
    }

    /// D^-1 A dt D balanced (see [`Self::transition`]) and D, or None when A dt is not finite.
    fn balanced_exponent(&self, dt: f64) -> Option<(DMatrix<f64>, Vec<f64>)> {
        // exp(A) = D exp(D^-1 A D) D^-1: balancing keeps exp accurate in the small blocks when
        // states, inputs and their slopes differ in scale by orders of magnitude.
        let a = self.augmented() * dt;
        if a.iter().any(|v| !v.is_finite()) {
            return None;
        }
        let d = balancing(&a);
        let scaled = DMatrix::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)] * d[j] / d[i]);
        scaled.iter().all(|v| v.is_finite()).then_some((scaled, d))
    }

    /// The 1-norm of the balanced A dt whose exponential a step of `dt` needs (None: not
    /// finite); steps are refused above [`MAX_EXPONENT_NORM`].
    pub fn exponent_norm(&self, dt: f64) -> Option<f64> {
        self.balanced_exponent(dt).map(|(a, _)| one_norm(&a))
    }

    /// Elements of one cached transition matrix.
    fn matrix_len(&self) -> usize {
        self.states * self.width
    }

    fn slot_for(&mut self, dt: f64) -> Result<usize, String> {
        let bits = dt.to_bits();
        if self.last < self.cached && self.step_bits[self.last] == bits {
            return Ok(self.last);
        }
        if let Some(i) = self.step_bits[..self.cached]
            .iter()
            .position(|b| *b == bits)
        {
            self.last = i;
            return Ok(i);
        }
        let transition = self.transition(dt)?;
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
        let width = self.width;
        let target = &mut self.matrices[i * len..(i + 1) * len];
        for (r, row) in target.chunks_exact_mut(width).enumerate() {
            row.iter_mut()
                .enumerate()
                .for_each(|(c, v)| *v = transition[(r, c)]);
        }
        self.step_bits[i] = bits;
        self.last = i;
        Ok(i)
    }

    /// Advances `x` by `dt` with the road h(t + s) = h + r s at each input. A transaction:
    /// the next state is computed aside and `x` changes only when the step succeeds (the
    /// transition can be formed and the next state is finite).
    pub fn advance(
        &mut self,
        x: &mut DVector<f64>,
        h: &[f64],
        r: &[f64],
        dt: f64,
    ) -> Result<(), String> {
        self.advance_summed(x, h, r, dt).map(|_| ())
    }

    /// [`Self::advance`], returning sum |x_i| of the next state (for a bound of the outputs;
    /// infinite when the sum of finite entries overflows).
    #[inline]
    pub fn advance_summed(
        &mut self,
        x: &mut DVector<f64>,
        h: &[f64],
        r: &[f64],
        dt: f64,
    ) -> Result<f64, String> {
        let (nx, m) = (self.states, h.len());
        if x.len() != nx || r.len() != m || nx + 2 * m != self.width {
            return Err("state or road dimension does not match the model".into());
        }
        let i = self.slot_for(dt)?;
        let len = self.matrix_len();
        let next = self.scratch.as_mut_slice();
        let advance = Advance {
            matrix: &self.matrices[i * len..(i + 1) * len],
            x: x.as_slice(),
            h,
            r,
            next,
        };
        let sum = dispatch(advance);
        // (a finite sum shows every entry finite; else look at each)
        if !sum.is_finite() && !self.scratch.as_slice().iter().all(|v| v.is_finite()) {
            return Err(format!(
                "the state after a step of {dt:e} s would not be finite (road inputs of \
                 magnitude {:e}); the state is left at the step's start",
                h.iter().chain(r).fold(0.0, |s: f64, v| s.max(v.abs()))
            ));
        }
        std::mem::swap(x, &mut self.scratch);
        Ok(sum)
    }

    /// Puts back into `x` the state from before the last successful [`Self::advance`] of `x`
    /// (kept in the scratch it swapped with; only right after that advance).
    pub fn undo(&mut self, x: &mut DVector<f64>) {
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

    /// A damped oscillator with one road input, in the augmented form of docs/chapter-notes.md,
    /// "Exact stepping".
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
            let expected = (reference.augmented() * dt).exp() * z;
            s.advance(&mut x, &h, &r, dt).unwrap();
            for i in 0..2 {
                let scale = expected.rows(0, 2).amax().max(1e-3);
                assert!((x[i] - expected[i]).abs() <= 1e-13 * scale, "step {k}");
            }
        }
        assert_eq!(s.cached_step_sizes(), CACHE_SIZE);
    }

    /// The augmented matrix formed back from the stored part is the one given, bit for bit,
    /// whether it is [A B 0; 0 0 I; 0 0 0] (only [A B] kept) or not (a -0.0 among the fixed
    /// zeros, a chain of identities as `integrate::exponential` builds: all kept).
    #[test]
    fn the_augmented_matrix_is_kept_exactly() {
        let canonical = stepper();
        assert_eq!(canonical.rows.len(), 2 * 3, "only [A B] is stored");
        let mut other = canonical.augmented();
        #[rustfmt::skip]
        assert_eq!(other, DMatrix::from_row_slice(4, 4, &[
            0.0, 1.0, 0.0, 0.0,
            -400.0, -8.0, 400.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 0.0, 0.0,
        ]));
        other[(3, 0)] = -0.0;
        let kept = ExactStepper::new(other.clone(), 2);
        assert_eq!(kept.rows.len(), 16);
        let bits = |m: &DMatrix<f64>| m.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&kept.augmented()), bits(&other));
        #[rustfmt::skip]
        let chain = DMatrix::from_row_slice(4, 4, &[
            -2.0, 1.0, 0.0, 0.0,
            0.0, 0.0, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 0.0, 0.0,
        ]);
        let kept = ExactStepper::new(chain.clone(), 1);
        assert_eq!(bits(&kept.augmented()), bits(&chain));
        assert_eq!(kept.rows.len(), 16, "no [x; h; r] split: every row kept");
    }

    /// Steps whose exponential cannot be formed are refused before `exp` and leave the
    /// state as it was (issue 8: DBL_MAX looped forever in nalgebra's squaring count).
    #[test]
    fn steps_that_cannot_be_formed_are_refused_and_leave_the_state() {
        let mut s = stepper();
        let x0 = DVector::from_vec(vec![0.01, -0.2]);
        let mut x = x0.clone();
        for dt in [f64::MAX, 1e300, 1e20, f64::INFINITY, f64::NAN, 0.0, -1e-3] {
            assert!(s.advance(&mut x, &[0.1], &[0.2], dt).is_err(), "dt = {dt}");
            assert_eq!(x, x0);
        }
        assert_eq!(s.cached_step_sizes(), 0);
        // ||A dt|| ~ 400 dt: 1e12 s is still formed (about 37 squarings)
        assert!(s.advance(&mut x, &[0.1], &[0.2], 1e12).is_ok());
    }

    /// A system matrix with huge or infinite entries: balancing ends and the step is refused.
    #[test]
    fn huge_or_infinite_system_matrices_are_refused() {
        for big in [1e300, f64::MAX, f64::INFINITY, f64::NAN] {
            #[rustfmt::skip]
            let aug = DMatrix::from_row_slice(4, 4, &[
                0.0, 1.0, 0.0, 0.0,
                -big, -8.0, big, 0.0,
                0.0, 0.0, 0.0, 1.0,
                0.0, 0.0, 0.0, 0.0,
            ]);
            let _ = balancing(&aug);
            let mut s = ExactStepper::new(aug, 2);
            let mut x = DVector::from_vec(vec![0.01, -0.2]);
            assert!(s.advance(&mut x, &[0.1], &[0.2], 1e-3).is_err(), "{big}");
            assert_eq!(x.as_slice(), &[0.01, -0.2]);
        }
    }

    /// A result that is not finite (road inputs near DBL_MAX) is an Err and the state stays.
    #[test]
    fn a_non_finite_result_is_refused_and_leaves_the_state() {
        let mut s = stepper();
        let mut x = DVector::from_vec(vec![0.01, -0.2]);
        let r = s.advance(&mut x, &[1e308], &[1e308], 1.0);
        assert!(r.is_err());
        assert_eq!(x.as_slice(), &[0.01, -0.2]);
        assert!(s.advance(&mut x, &[0.0], &[0.0], 1.0).is_ok());
    }
}
