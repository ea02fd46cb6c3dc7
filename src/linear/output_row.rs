//! Rows of the first-order output equation y = C_x x + D_h h + D_r r from an [`Observation`]
//! (x = [q; w], see `second_order`), and their frequency response.

use nalgebra::{DMatrix, DVector};
type Complex64 = nalgebra::Complex<f64>;

use super::observation::{Coordinate, Observation};
use super::second_order::{SecondOrderSystem, StateSpace};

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
