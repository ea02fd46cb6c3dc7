//! Outputs of a linear model: linear combinations of displacements, velocities, accelerations
//! and road inputs, written in the chapter's physical terms (turned into rows of the
//! first-order output equation y = C_x x + D_h h + D_r r by `output_row`).

use nalgebra::{DMatrix, DVector};

use super::second_order::StateSpace;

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

    /// The dense form (for the analysis; the FMUs form rows with [`super::OutputRow::augmented_row`]).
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

    /// Past the inline terms (12 terms, several on one coordinate, a -0.0 weight) the dense
    /// form is each coordinate's terms summed in order from 0, as the dense vectors were
    /// accumulated; `plus` is the sum of the two dense forms and `first_coordinates` keeps the
    /// first coordinates and every input, bit for bit.
    #[test]
    fn dense_form_plus_and_restriction_bit_for_bit() {
        let weights = [
            0.1,
            1e16,
            -1e16,
            0.3,
            -0.0,
            7.0,
            2.5e-3,
            -4.0,
            9.0,
            1.0 / 3.0,
            5.0,
            -2.0,
        ];
        let mut a = Observation::zero(3, 2);
        let mut expected = [DVector::zeros(3), DVector::zeros(3), DVector::zeros(3)];
        let mut h = DVector::zeros(2);
        for (k, w) in weights.iter().enumerate() {
            let i = k % 3;
            a = match k % 4 {
                0 => a.q(i, *w),
                1 => a.qd(i, *w),
                2 => a.qdd(i, *w),
                _ => a.h(k % 2, *w),
            };
            match k % 4 {
                3 => h[k % 2] += *w,
                kind => expected[kind][i] += *w,
            }
        }
        assert!(!a.more.is_empty(), "the test goes past the inline terms");
        let bits = |v: &DVector<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let d = a.dense();
        for (got, want) in [(&d.q, &expected[0]), (&d.qdot, &expected[1])] {
            assert_eq!(bits(got), bits(want));
        }
        assert_eq!(bits(&d.qddot), bits(&expected[2]));
        assert_eq!(bits(&d.h), bits(&h));
        let b = Observation::zero(3, 2)
            .q(0, 0.7)
            .q(0, 1e-17)
            .hd(1, -3.0)
            .qdd(2, 0.25);
        let (sum, db) = (a.plus(&b).dense(), b.dense());
        assert_eq!(bits(&sum.q), bits(&(&d.q + &db.q)));
        assert_eq!(bits(&sum.qdot), bits(&(&d.qdot + &db.qdot)));
        assert_eq!(bits(&sum.qddot), bits(&(&d.qddot + &db.qddot)));
        assert_eq!(bits(&sum.h), bits(&(&d.h + &db.h)));
        assert_eq!(bits(&sum.hdot), bits(&(&d.hdot + &db.hdot)));
        let first = a.first_coordinates(1).dense();
        assert_eq!(bits(&first.q), bits(&d.q.rows(0, 1).into_owned()));
        assert_eq!(bits(&first.qddot), bits(&d.qddot.rows(0, 1).into_owned()));
        assert_eq!(bits(&first.h), bits(&d.h));
        assert!(Observation::zero(3, 2).q(1, 1.0).is_coordinate(1));
        assert!(!Observation::zero(3, 2).q(1, 1.0).h(0, 0.1).is_coordinate(1));
    }
}
