//! Outputs of a linear model: linear combinations of displacements, velocities, accelerations
//! and road inputs, written in the chapter's physical terms and turned into rows of the
//! first-order output equation y = C_x x + D_h h + D_r r.

use nalgebra::{DMatrix, DVector};
type Complex64 = nalgebra::Complex<f64>;

use super::second_order::{SecondOrderSystem, StateSpace};

/// What a term of an [`Observation`] weighs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Coordinate {
    /// Displacement q_i.
    Q,
    /// Velocity q'_i.
    Qd,
    /// Acceleration q''_i.
    Qdd,
    /// Road height h_j.
    H,
    /// Road velocity h'_j.
    Hd,
}

/// `weight` times coordinate `index` of kind `kind`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Term {
    pub kind: Coordinate,
    pub index: u32,
    pub weight: f64,
}

/// Terms held in the observation itself: the models' largest (a suspension force) has 6, so
/// an observation needs no heap at all (issue 13: set-up made ~5 allocations per output).
const INLINE_TERMS: usize = 8;

const NO_TERM: Term = Term {
    kind: Coordinate::Q,
    index: 0,
    weight: 0.0,
};

/// y = q . a + q' . b + q'' . c + h . d + h' . e, kept as the list of terms added (in order):
/// the dense weights a..e are the sums of each coordinate's terms in that order, from 0
/// ([`Observation::dense`]), as the dense vectors accumulated them before.
#[derive(Clone, Debug)]
pub struct Observation {
    dofs: usize,
    inputs: usize,
    len: usize,
    inline: [Term; INLINE_TERMS],
    /// Terms past the inline ones (none for every model's outputs; `Vec::new` allocates nothing).
    more: Vec<Term>,
}

/// The dense form of an [`Observation`]: its weights a..e as vectors.
#[derive(Clone, Debug, PartialEq)]
pub struct DenseObservation {
    pub q: DVector<f64>,
    pub qdot: DVector<f64>,
    pub qddot: DVector<f64>,
    pub h: DVector<f64>,
    pub hdot: DVector<f64>,
}

impl Observation {
    /// The zero observation for `dofs` coordinates and `inputs` road inputs.
    pub fn zero(dofs: usize, inputs: usize) -> Self {
        Observation {
            dofs,
            inputs,
            len: 0,
            inline: [NO_TERM; INLINE_TERMS],
            more: Vec::new(),
        }
    }

    pub fn dofs(&self) -> usize {
        self.dofs
    }

    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// Adds `weight` times coordinate `index` of `kind` (an index past the model's coordinates
    /// or inputs panics, as indexing the dense vectors did).
    pub fn add(mut self, kind: Coordinate, index: usize, weight: f64) -> Self {
        let size = match kind {
            Coordinate::Q | Coordinate::Qd | Coordinate::Qdd => self.dofs,
            Coordinate::H | Coordinate::Hd => self.inputs,
        };
        assert!(index < size, "{kind:?} index {index} of {size}");
        let term = Term {
            kind,
            index: index as u32,
            weight,
        };
        match self.inline.get_mut(self.len) {
            Some(slot) => {
                *slot = term;
                self.len += 1;
            }
            None => self.more.push(term),
        }
        self
    }

    /// Adds `w` times displacement q_i.
    pub fn q(self, i: usize, w: f64) -> Self {
        self.add(Coordinate::Q, i, w)
    }

    /// Adds `w` times velocity q'_i.
    pub fn qd(self, i: usize, w: f64) -> Self {
        self.add(Coordinate::Qd, i, w)
    }

    /// Adds `w` times acceleration q''_i.
    pub fn qdd(self, i: usize, w: f64) -> Self {
        self.add(Coordinate::Qdd, i, w)
    }

    /// Adds `w` times road height h_j.
    pub fn h(self, j: usize, w: f64) -> Self {
        self.add(Coordinate::H, j, w)
    }

    /// Adds `w` times road velocity h'_j.
    pub fn hd(self, j: usize, w: f64) -> Self {
        self.add(Coordinate::Hd, j, w)
    }

    /// The terms in the order added.
    pub fn terms(&self) -> impl Iterator<Item = &Term> + '_ {
        self.inline[..self.len].iter().chain(&self.more)
    }

    /// The weights of `kind` into `out` (its coordinates' or inputs' length): each the sum of
    /// its terms in order, from 0.
    pub fn weights_into(&self, kind: Coordinate, out: &mut [f64]) {
        out.fill(0.0);
        for t in self.terms().filter(|t| t.kind == kind) {
            out[t.index as usize] += t.weight;
        }
    }

    /// The weights of `kind` as a vector.
    fn weights(&self, kind: Coordinate) -> DVector<f64> {
        let size = match kind {
            Coordinate::Q | Coordinate::Qd | Coordinate::Qdd => self.dofs,
            Coordinate::H | Coordinate::Hd => self.inputs,
        };
        let mut v = DVector::zeros(size);
        self.weights_into(kind, v.as_mut_slice());
        v
    }

    /// The dense form (for the analysis; the FMUs form rows with [`OutputRow::augmented_row`]).
    pub fn dense(&self) -> DenseObservation {
        DenseObservation {
            q: self.weights(Coordinate::Q),
            qdot: self.weights(Coordinate::Qd),
            qddot: self.weights(Coordinate::Qdd),
            h: self.weights(Coordinate::H),
            hdot: self.weights(Coordinate::Hd),
        }
    }

    /// The weight of one coordinate: the sum of its terms in order, from 0.
    fn weight_of(&self, kind: Coordinate, index: u32) -> f64 {
        self.terms()
            .filter(|t| t.kind == kind && t.index == index)
            .fold(0.0, |s, t| s + t.weight)
    }

    /// `self + other` (the same dofs and inputs): each coordinate weighs the sum of its two
    /// weights, as adding the two dense forms (one term per coordinate, in first-seen order).
    pub fn plus(&self, other: &Observation) -> Observation {
        assert!(self.dofs == other.dofs && self.inputs == other.inputs);
        let mut sum = Observation::zero(self.dofs, self.inputs);
        let mut seen = Observation::zero(self.dofs, self.inputs);
        for t in self.terms().chain(other.terms()) {
            if seen.terms().any(|s| s.kind == t.kind && s.index == t.index) {
                continue;
            }
            seen = seen.add(t.kind, t.index as usize, 0.0);
            let w = self.weight_of(t.kind, t.index) + other.weight_of(t.kind, t.index);
            sum = sum.add(t.kind, t.index as usize, w);
        }
        sum
    }

    /// The observation of the model made of the first `dofs` coordinates (the same inputs):
    /// the terms of the other coordinates dropped.
    pub fn first_coordinates(&self, dofs: usize) -> Observation {
        let mut o = Observation::zero(dofs, self.inputs);
        for t in self.terms() {
            let coordinate = matches!(t.kind, Coordinate::Q | Coordinate::Qd | Coordinate::Qdd);
            if !coordinate || (t.index as usize) < dofs {
                o = o.add(t.kind, t.index as usize, t.weight);
            }
        }
        o
    }

    /// Whether the observation is the displacement q_i alone (weight 1, every other 0).
    pub fn is_coordinate(&self, i: usize) -> bool {
        let unit = |k: usize| if k == i { 1.0 } else { 0.0 };
        let d = self.dense();
        d.q.iter().enumerate().all(|(k, v)| *v == unit(k))
            && [&d.qdot, &d.qddot, &d.h, &d.hdot]
                .iter()
                .all(|v| v.iter().all(|x| *x == 0.0))
    }
}

/// Room for the dense weights and the products of [`OutputRow::augmented_row_into`], formed
/// once for the rows of a model.
#[derive(Clone, Debug, Default)]
pub struct RowScratch {
    q: DVector<f64>,
    qdot: DVector<f64>,
    qddot: DVector<f64>,
    h: DVector<f64>,
    hdot: DVector<f64>,
    g: DVector<f64>,
    n: DVector<f64>,
    m: DVector<f64>,
}

impl RowScratch {
    /// Sized for `n` coordinates and `m` inputs.
    fn fit(&mut self, n: usize, m: usize) {
        if self.g.len() != n || self.m.len() != m {
            *self = RowScratch {
                q: DVector::zeros(n),
                qdot: DVector::zeros(n),
                qddot: DVector::zeros(n),
                h: DVector::zeros(m),
                hdot: DVector::zeros(m),
                g: DVector::zeros(n),
                n: DVector::zeros(n),
                m: DVector::zeros(m),
            };
        }
    }

    /// The dense weights of `o` into the scratch, in one pass over the terms (each
    /// coordinate's terms summed in order, from 0, as [`Observation::weights_into`]).
    fn load(&mut self, o: &Observation) {
        for v in [
            &mut self.q,
            &mut self.qdot,
            &mut self.qddot,
            &mut self.h,
            &mut self.hdot,
        ] {
            v.fill(0.0);
        }
        for t in o.terms() {
            let v = match t.kind {
                Coordinate::Q => &mut self.q,
                Coordinate::Qd => &mut self.qdot,
                Coordinate::Qdd => &mut self.qddot,
                Coordinate::H => &mut self.h,
                Coordinate::Hd => &mut self.hdot,
            };
            v[t.index as usize] += t.weight;
        }
    }
}

/// One row of y = C_x x + D_h h + D_r r, x = [q; w] (see `second_order`).
#[derive(Clone, Debug)]
pub struct OutputRow {
    pub x: DVector<f64>,
    pub h: DVector<f64>,
    pub r: DVector<f64>,
}

impl OutputRow {
    pub fn new(system: &SecondOrderSystem, space: &StateSpace, o: &Observation) -> Self {
        let n = system.dofs();
        let o = o.dense();
        let mut row = OutputRow {
            x: DVector::zeros(2 * n),
            h: o.h.clone(),
            r: o.hdot.clone(),
        };
        row.x.rows_mut(0, n).zip_apply(&o.q, |a, b| *a += b);
        row.add_velocity(space, &o.qdot);
        // q'' = M^-1 (F_h h + F_hdot r - C q' - K q); most outputs weigh no acceleration,
        // and their rows skip these products (which would add zeros).
        if o.qddot.iter().any(|w| *w != 0.0) {
            let g = space.mass_inverse.tr_mul(&o.qddot);
            row.x
                .rows_mut(0, n)
                .zip_apply(&(-system.stiffness.tr_mul(&g)), |a, b| *a += b);
            row.add_velocity(space, &(-system.damping.tr_mul(&g)));
            row.h += system.input_stiffness.tr_mul(&g);
            row.r += system.input_damping.tr_mul(&g);
        }
        row
    }

    /// Adds b . q' with q' = w + M^-1 F_hdot h (nothing for b = 0).
    fn add_velocity(&mut self, space: &StateSpace, b: &DVector<f64>) {
        if b.iter().all(|w| *w == 0.0) {
            return;
        }
        let n = b.len();
        self.x.rows_mut(n, n).zip_apply(b, |a, b| *a += b);
        self.h += space.mass_inverse_input_damping.tr_mul(b);
    }

    /// `OutputRow::new(system, space, o).augmented()`, bit for bit (the same operations in the
    /// same order), as a vector (see [`Self::augmented_row_into`]).
    pub fn augmented_row(
        system: &SecondOrderSystem,
        space: &StateSpace,
        o: &Observation,
        scratch: &mut RowScratch,
    ) -> DVector<f64> {
        let (n, m) = (system.dofs(), system.inputs());
        let mut w = DVector::zeros(2 * n + 2 * m);
        Self::augmented_row_into(system, space, o, scratch, w.as_mut_slice());
        w
    }

    /// `OutputRow::new(system, space, o).augmented()`, bit for bit (the same operations in the
    /// same order), written into `out` (2n + 2m long) with the dense weights and the products
    /// in `scratch` (kept across the rows of one model): no allocation per output (issue 13).
    pub fn augmented_row_into(
        system: &SecondOrderSystem,
        space: &StateSpace,
        o: &Observation,
        scratch: &mut RowScratch,
        out: &mut [f64],
    ) {
        let (n, m) = (system.dofs(), system.inputs());
        scratch.fit(n, m);
        scratch.load(o);
        let s = scratch;
        let mut w = nalgebra::DVectorViewMut::from_slice(out, 2 * n + 2 * m);
        w.fill(0.0);
        w.rows_mut(0, n).zip_apply(&s.q, |a, b| *a += b);
        w.rows_mut(2 * n, m).copy_from(&s.h);
        w.rows_mut(2 * n + m, m).copy_from(&s.hdot);
        Self::add_velocity_into(&mut w, space, &s.qdot, &mut s.m);
        if s.qddot.iter().any(|v| *v != 0.0) {
            space.mass_inverse.tr_mul_to(&s.qddot, &mut s.g);
            system.stiffness.tr_mul_to(&s.g, &mut s.n);
            w.rows_mut(0, n).zip_apply(&s.n, |a, b| *a += -b);
            system.damping.tr_mul_to(&s.g, &mut s.n);
            s.n.neg_mut();
            Self::add_velocity_into(&mut w, space, &s.n, &mut s.m);
            system.input_stiffness.tr_mul_to(&s.g, &mut s.m);
            w.rows_mut(2 * n, m).zip_apply(&s.m, |a, b| *a += b);
            system.input_damping.tr_mul_to(&s.g, &mut s.m);
            w.rows_mut(2 * n + m, m).zip_apply(&s.m, |a, b| *a += b);
        }
    }

    /// [`Self::add_velocity`] on the augmented row `w`, with `product` of the inputs' length.
    fn add_velocity_into(
        w: &mut nalgebra::DVectorViewMut<f64>,
        space: &StateSpace,
        b: &DVector<f64>,
        product: &mut DVector<f64>,
    ) {
        if b.iter().all(|v| *v == 0.0) {
            return;
        }
        let (n, m) = (b.len(), product.len());
        w.rows_mut(n, n).zip_apply(b, |a, b| *a += b);
        space.mass_inverse_input_damping.tr_mul_to(b, product);
        w.rows_mut(2 * n, m).zip_apply(&*product, |a, b| *a += b);
    }

    /// y for state x and inputs (h, r).
    pub fn value(&self, x: &DVector<f64>, h: &[f64], r: &[f64]) -> f64 {
        let inputs: f64 = (0..h.len())
            .map(|j| self.h[j] * h[j] + self.r[j] * r[j])
            .sum();
        self.x.dot(x) + inputs
    }

    /// The row as one vector over z = [x; h; r].
    pub fn augmented(&self) -> DVector<f64> {
        let (nx, m) = (self.x.len(), self.h.len());
        let mut w = DVector::zeros(nx + 2 * m);
        w.rows_mut(0, nx).copy_from(&self.x);
        w.rows_mut(nx, m).copy_from(&self.h);
        w.rows_mut(nx + m, m).copy_from(&self.r);
        w
    }

    /// Steady-state complex amplitude of y for a unit harmonic road height e^{iwt} at input `j`
    /// (all other inputs zero): y = C_x (iw - A)^-1 B e_j + D_h e_j + iw D_r e_j.
    pub fn frequency_response(&self, space: &StateSpace, j: usize, omega: f64) -> Complex64 {
        let nx = space.a.nrows();
        let iw = Complex64::new(0.0, omega);
        let lhs = DMatrix::<Complex64>::from_fn(nx, nx, |r, c| {
            let diagonal = if r == c { iw } else { Complex64::new(0.0, 0.0) };
            diagonal - Complex64::new(space.a[(r, c)], 0.0)
        });
        let rhs = DVector::<Complex64>::from_fn(nx, |r, _| Complex64::new(space.b[(r, j)], 0.0));
        let x = lhs
            .lu()
            .solve(&rhs)
            .expect("no undamped resonance at this frequency");
        let cx: Complex64 = (0..nx).map(|k| x[k] * self.x[k]).sum();
        cx + self.h[j] + iw * self.r[j]
    }
}

/// The augmented matrix [A B 0; 0 0 I; 0 0 0] of z = [x; h; r] (docs/chapter-notes.md, "Exact
/// stepping").
pub fn augmented_matrix(space: &StateSpace) -> DMatrix<f64> {
    let (nx, m) = (space.a.nrows(), space.b.ncols());
    let mut aug = DMatrix::zeros(nx + 2 * m, nx + 2 * m);
    aug.view_mut((0, 0), (nx, nx)).copy_from(&space.a);
    aug.view_mut((0, nx), (nx, m)).copy_from(&space.b);
    aug.view_mut((nx, nx + m), (m, m))
        .copy_from(&DMatrix::identity(m, m));
    aug
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `augmented_row` is `OutputRow::new(..).augmented()` bit for bit, for observations of
    /// every kind and mixed (accelerations through M^-1, road velocities through the dampers,
    /// a -0.0 weight), on a coupled two-mass system with two inputs, one scratch for all.
    #[test]
    fn augmented_rows_are_the_output_rows_bit_for_bit() {
        let system = crate::linear::second_order::coupled_two_mass();
        let space = system.state_space();
        let zero = || Observation::zero(2, 2);
        let observations = [
            zero(),
            zero().q(0, -0.0),
            zero().q(1, 1.0).qd(0, 0.3),
            zero().qdd(0, 1.0),
            zero().qdd(1, -2.5).qd(1, 7.0).h(0, 1e5).hd(1, -300.0),
            zero().qdd(0, 0.1).qdd(1, 0.7).q(0, 3.0).h(1, -1.0),
            zero().h(0, 1.0).q(0, -1.0),
        ];
        let bits = |v: &DVector<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let mut scratch = RowScratch::default();
        for o in &observations {
            let expected = OutputRow::new(&system, &space, o).augmented();
            let got = OutputRow::augmented_row(&system, &space, o, &mut scratch);
            assert_eq!(bits(&got), bits(&expected), "{o:?}");
        }
    }
}
