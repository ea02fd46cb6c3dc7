//! Exponential collocation for semi-linear models x' = A x + B u(t) + N(x) with a road that is
//! linear over the step, u(t0 + s) = u0 + r s, and a small smooth remainder N (issue 13; the
//! roll models: N = m_s g h_G (sin phi - phi) of Eq. 26.119, or N = 0 for Eq. 26.128).
//!
//! Variation of constants over a substep [0, h]:
//!
//!   x(c h) = e^{A c h} x0 + int_0^{ch} e^{A (ch - s)} (B u(s) + N(x(s))) ds.
//!
//! The linear part is exact (Van Loan, as `linear::exact_step`): with the Jordan chain
//! M = [A h, I, 0..; 0, 0, I, ..; ..; 0 .. 0] (blocks of dim x),
//! exp(M c) = [Phi(c h), P_0(c), .., P_{L-1}(c); ..] with P_k(c) = int_0^c e^{A h (c - tau)}
//! tau^k / k! d tau, so int_0^{ch} e^{A(ch-s)} B (u0 + r s) ds = h P_0 B u0 + h^2 P_1 B r.
//! N(x(s)) is replaced by its interpolant through the s = [`NODES`] Gauss-Legendre nodes c_j
//! (Lagrange basis l_j(tau) = sum_k L_jk tau^k), so the stage values and the end point are
//!
//!   X_i = XL(c_i) + sum_j W_ij N(X_j),   W_ij = h sum_k L_jk k! P_k(c_i),
//!
//! (the exponential Gauss collocation method, order 2s = 8 at the end point, exact when N = 0),
//! solved by fixed-point (Picard) iteration from X = XL: the contraction is about
//! h^2 |dN/dx| / J, tiny at the substep lengths used. The iteration stops when an update moves
//! no stage by more than [`PICARD_TOLERANCE`] of the error scale atol + rtol |X|; if it does not
//! within [`MAX_ITERATIONS`] the step is refused (the slave then integrates it with Dopri5).
//! A pass whose remainder values changed (from 0 at the first) by less than the step size's
//! settled limit, PICARD_TOLERANCE atol over the largest row sum of |W|, could move no stage
//! by more than that: it stops before the stage update (the end point is the same).
//!
//! Substeps: a communication step dt is cut into m equal substeps of h <= theta / omega, omega
//! the model's [`SemiLinear::rate_bound`] (largest rate of the motion, 1/s) and
//! theta = [`THETA`] (rtol / 1e-8)^(1/8): the quadrature error of the remainder goes as
//! (omega h)^8. A linear model (N = 0) takes one exact step of any length.
//!
//! Everything that depends on dt (Phi, the input integrals, the weights W) is computed once per
//! distinct dt and cached ([`CACHE_SIZE`] step sizes); a step allocates nothing.
//! [`ExponentialStepper::step_fixed`] takes the model's dimensions as constants (the FMU
//! bindings' call: the loops unrolled, no bounds checks, the same bits as `step`).
// Stage arithmetic indexes several parallel arrays by component: plain index loops read best.
#![allow(clippy::needless_range_loop)]

mod dims;
mod matrices;

use dims::{Dims, Fixed, Runtime};
use nalgebra::DMatrix;

/// Gauss-Legendre nodes per substep.
pub const NODES: usize = 4;
/// omega h per substep at rtol = 1e-8 (tuned against a Dopri5 reference at rtol 1e-12: the
/// roll model at phi = 0.3 rad stays within 1e-10 of the peak, `tests/roll_exponential.rs`).
pub const THETA: f64 = 0.5;
/// A Picard update smaller than this fraction of atol + rtol |X| ends the iteration.
pub const PICARD_TOLERANCE: f64 = 1e-3;
/// Most Picard iterations per substep.
pub const MAX_ITERATIONS: usize = 12;
/// Most substeps per communication step (beyond: refused, the slave falls back to Dopri5).
pub const MAX_SUBSTEPS: usize = 1_000_000;
/// Distinct step sizes remembered (a master's fixed step and an alternate one).
pub const CACHE_SIZE: usize = 2;
/// Largest state dimension (stage values live in fixed arrays).
pub const MAX_STATES: usize = 6;
/// Largest number of remainder components.
pub const MAX_REMAINDER: usize = 2;

/// A model x' = A x + B u + N(x) whose linear part is given by a function linear in (x, u)
/// (plain physics: the model's own equations split in two). The road slope must not enter
/// the derivatives (the integrated-damping states of the roll models).
pub trait SemiLinear {
    fn dimension(&self) -> usize;
    /// Number of road inputs u.
    fn inputs(&self) -> usize;
    /// A x + B u.
    fn linear_derivatives(&self, x: &[f64], u: &[f64], dx: &mut [f64]);
    /// The state components N writes (empty: a linear model).
    fn remainder_support(&self) -> &[usize];
    /// N(x) on `remainder_support` (one value per component there).
    fn remainder(&self, x: &[f64], n: &mut [f64]);
    /// An upper bound of the rates (|eigenvalues| of the Jacobian) of any motion \[1/s\].
    fn rate_bound(&self) -> f64;
}

/// Why a step was not taken (the state is then unspecified: the caller restores it).
#[derive(Clone, Debug, PartialEq)]
pub enum ExponentialError {
    /// The transition for this step size cannot be formed (too long, not finite).
    Transition(String),
    /// More than [`MAX_SUBSTEPS`] substeps.
    TooManySubsteps,
    /// The Picard iteration did not converge.
    NotConverged,
    /// The state is no longer finite.
    NotFinite,
}

impl std::fmt::Display for ExponentialError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Transition(e) => write!(f, "{e}"),
            Self::TooManySubsteps => write!(f, "more than {MAX_SUBSTEPS} substeps"),
            Self::NotConverged => write!(f, "the collocation iteration did not converge"),
            Self::NotFinite => write!(f, "the state is no longer finite"),
        }
    }
}

/// The matrices of one step size.
#[derive(Clone, Debug)]
struct Slot {
    dt_bits: u64,
    substeps: usize,
    /// Per point p (the nodes, then the end): Phi (n x n), G0 = h P_0 B (n x m),
    /// G1 = h^2 P_1 B (n x m), then W_pj (n x q) for each node j; row-major.
    data: Vec<f64>,
    /// A change of the remainder values summing (in magnitude) to at most this moves no
    /// stage by more than [`PICARD_TOLERANCE`] atol: min over rows of PICARD_TOLERANCE
    /// atol_row / (max over nodes of the row's sum of |W|).
    settled: f64,
}

/// The exponential collocation stepper of one model (module documentation).
#[derive(Clone, Debug)]
pub struct ExponentialStepper {
    n: usize,
    m: usize,
    /// The remainder's components (q of them) and its node count (0 for a linear model).
    support: Vec<usize>,
    nodes: usize,
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    rtol: f64,
    atol: Vec<f64>,
    rate_bound: f64,
    slots: Vec<Slot>,
    /// Slot used last, and the next one to replace when full.
    last: usize,
    next: usize,
}

impl ExponentialStepper {
    /// A and B of `model` by its linear part at unit vectors (exact for a linear function),
    /// tolerances rtol and atol_i = rtol * nominal_i.
    pub fn new(model: &dyn SemiLinear, rtol: f64, nominal: &[f64]) -> Result<Self, String> {
        let (n, m) = (model.dimension(), model.inputs());
        let support = model.remainder_support().to_vec();
        if n > MAX_STATES || m > MAX_STATES || support.len() > MAX_REMAINDER || nominal.len() != n {
            return Err(format!(
                "exponential stepping takes at most {MAX_STATES} states and inputs and \
                 {MAX_REMAINDER} remainder components"
            ));
        }
        let (mut a, mut b) = (DMatrix::zeros(n, n), DMatrix::zeros(n, m));
        let mut dx = vec![0.0; n];
        for j in 0..n + m {
            let mut x = vec![0.0; n];
            let mut u = vec![0.0; m];
            if j < n {
                x[j] = 1.0;
            } else {
                u[j - n] = 1.0;
            }
            model.linear_derivatives(&x, &u, &mut dx);
            for i in 0..n {
                match j < n {
                    true => a[(i, j)] = dx[i],
                    false => b[(i, j - n)] = dx[i],
                }
            }
        }
        let nodes = if support.is_empty() { 0 } else { NODES };
        Ok(ExponentialStepper {
            n,
            m,
            support,
            nodes,
            a,
            b,
            rtol,
            atol: nominal.iter().map(|v| rtol * v.abs()).collect(),
            rate_bound: model.rate_bound(),
            slots: Vec::new(),
            last: 0,
            next: 0,
        })
    }

    fn q(&self) -> usize {
        self.support.len()
    }

    fn point_len(&self) -> usize {
        let (n, m) = (self.n, self.m);
        n * n + 2 * n * m + self.nodes * n * self.q()
    }

    /// Substeps for a step of `dt` (module documentation).
    fn substeps(&self, dt: f64) -> Result<usize, ExponentialError> {
        if self.nodes == 0 {
            return Ok(1);
        }
        let theta = THETA * (self.rtol / 1e-8).powf(1.0 / 8.0);
        let m = (dt * self.rate_bound / theta).ceil().max(1.0);
        // NaN (a rate bound that is not finite) is refused too.
        if m.is_nan() || m > MAX_SUBSTEPS as f64 {
            return Err(ExponentialError::TooManySubsteps);
        }
        Ok(m as usize)
    }

    /// The slot for `dt`: the one used last (inlined), else [`Self::find_slot`].
    #[inline(always)]
    fn slot(&mut self, dt: f64) -> Result<usize, ExponentialError> {
        match self.slots.get(self.last) {
            Some(slot) if slot.dt_bits == dt.to_bits() => Ok(self.last),
            _ => self.find_slot(dt),
        }
    }

    /// The slot for `dt` among the others, built when missing.
    #[cold]
    #[inline(never)]
    fn find_slot(&mut self, dt: f64) -> Result<usize, ExponentialError> {
        let bits = dt.to_bits();
        if let Some(i) = self.slots.iter().position(|s| s.dt_bits == bits) {
            self.last = i;
            return Ok(i);
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ExponentialError::Transition(format!(
                "the step size {dt} s is not finite and positive"
            )));
        }
        let substeps = self.substeps(dt)?;
        let i = if self.slots.len() < CACHE_SIZE {
            self.slots.push(Slot {
                dt_bits: bits,
                substeps,
                data: Vec::new(),
                settled: 0.0,
            });
            self.slots.len() - 1
        } else {
            let i = self.next;
            self.next = (self.next + 1) % CACHE_SIZE;
            i
        };
        let mut data = std::mem::take(&mut self.slots[i].data);
        let built = self.build(dt, substeps, &mut data);
        let slot = &mut self.slots[i];
        slot.data = data;
        if let Err(e) = built {
            slot.dt_bits = f64::NAN.to_bits();
            return Err(ExponentialError::Transition(e));
        }
        (slot.dt_bits, slot.substeps) = (bits, substeps);
        self.slots[i].settled = self.settled(&self.slots[i].data);
        self.last = i;
        Ok(i)
    }

    /// Advances `x` over `dt` for the road u0 + r s (module documentation).
    pub fn step<M: SemiLinear + ?Sized>(
        &mut self,
        model: &M,
        dt: f64,
        x: &mut [f64],
        u0: &[f64],
        r: &[f64],
    ) -> Result<(), ExponentialError> {
        let dims = Runtime {
            n: self.n,
            m: self.m,
            q: self.q(),
        };
        self.step_in(dims, model, dt, x, u0, r)
    }

    /// [`Self::step`] with the dimensions as constants: N states, U inputs, Q remainder
    /// components (the same arithmetic in the same order, so the same bits, with the loops
    /// unrolled and no bounds checks). A model of other dimensions takes [`Self::step`].
    #[inline]
    pub fn step_fixed<M: SemiLinear + ?Sized, const N: usize, const U: usize, const Q: usize>(
        &mut self,
        model: &M,
        dt: f64,
        x: &mut [f64],
        u0: &[f64],
        r: &[f64],
    ) -> Result<(), ExponentialError> {
        if (self.n, self.m, self.q()) == (N, U, Q) && N <= MAX_STATES && U <= MAX_STATES {
            self.step_in(Fixed::<N, U, Q>, model, dt, x, u0, r)
        } else {
            self.step(model, dt, x, u0, r)
        }
    }

    #[inline(always)]
    fn step_in<D: Dims, M: SemiLinear + ?Sized>(
        &mut self,
        dims: D,
        model: &M,
        dt: f64,
        x: &mut [f64],
        u0: &[f64],
        r: &[f64],
    ) -> Result<(), ExponentialError> {
        let (n, m) = (dims.n(), dims.m());
        if x.len() != n || u0.len() != m || r.len() != m {
            return Err(ExponentialError::Transition(format!(
                "{} states and {} road lines given, the model has {n} and {m}",
                x.len(),
                u0.len()
            )));
        }
        let i = self.slot(dt)?;
        let slot = &self.slots[i];
        let h = dt / slot.substeps as f64;
        let mut u = [0.0; MAX_STATES];
        for k in 0..slot.substeps {
            for j in 0..m {
                u[j] = u0[j] + r[j] * (k as f64 * h);
            }
            self.substep(dims, model, slot, x, &u[..m], r)?;
        }
        if x.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(ExponentialError::NotFinite)
        }
    }

    /// One substep from x (u: the road at its start).
    #[inline(always)]
    fn substep<D: Dims, M: SemiLinear + ?Sized>(
        &self,
        dims: D,
        model: &M,
        slot: &Slot,
        x: &mut [f64],
        u: &[f64],
        r: &[f64],
    ) -> Result<(), ExponentialError> {
        let (n, m, q) = (dims.n(), dims.m(), dims.q());
        let data = &slot.data;
        let s = if q == 0 { 0 } else { NODES };
        let (width, stages) = (n + 2 * m, s * q);
        let len = n * width + s * n * q;
        // One check of the length: the slices below are then within it.
        let data = &data[..(s + 1) * len];
        let (x, u, r) = (&mut x[..n], &u[..m], &r[..m]);
        let mut z = [0.0; 3 * MAX_STATES];
        z[..n].copy_from_slice(x);
        z[n..n + m].copy_from_slice(u);
        z[n + m..width].copy_from_slice(r);
        let z = &z[..width];
        // The linear response XL at every point.
        let mut xl = [[0.0; MAX_STATES]; NODES + 1];
        for (p, out) in xl.iter_mut().enumerate().take(s + 1) {
            let d = &data[p * len..p * len + n * width];
            for (row, o) in d.chunks_exact(width).zip(out[..n].iter_mut()) {
                *o = dot(row, z);
            }
        }
        if s == 0 {
            x.copy_from_slice(&xl[0][..n]);
            return Ok(());
        }
        // Rows of W at point p over the remainder values [N_1; ..; N_s].
        let weights = |p: usize| &data[p * len + n * width..(p + 1) * len];
        let mut stage = xl;
        let (mut values, mut previous) =
            ([0.0; NODES * MAX_REMAINDER], [0.0; NODES * MAX_REMAINDER]);
        let (values, previous) = (&mut values[..stages], &mut previous[..stages]);
        let atol = &self.atol[..n];
        let mut converged = false;
        for _ in 0..MAX_ITERATIONS {
            for (j, chunk) in values.chunks_exact_mut(q).enumerate() {
                model.remainder(&stage[j][..n], chunk);
            }
            // The update this pass would make is at most the change of the remainder values
            // (from 0 at the first: the stages start at XL) times a row's sum of |W|: when
            // that is below the Picard tolerance of atol, the stages stand (a NaN goes on).
            let change: f64 = values
                .iter()
                .zip(&*previous)
                .map(|(v, p)| (v - p).abs())
                .sum();
            if change <= slot.settled {
                converged = true;
                break;
            }
            previous.copy_from_slice(values);
            let mut moved = false;
            for i in 0..s {
                for (row, w) in weights(i).chunks_exact(stages).enumerate() {
                    let v = xl[i][row] + dot(w, values);
                    let scale = atol[row] + self.rtol * v.abs();
                    // A NaN update counts as moved: it never converges.
                    let d = (v - stage[i][row]).abs();
                    moved |= d > PICARD_TOLERANCE * scale || d.is_nan();
                    stage[i][row] = v;
                }
            }
            if !moved {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(ExponentialError::NotConverged);
        }
        for ((o, w), l) in x
            .iter_mut()
            .zip(weights(s).chunks_exact(stages))
            .zip(&xl[s])
        {
            *o = l + dot(w, values);
        }
        Ok(())
    }
}

#[inline(always)]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests;
