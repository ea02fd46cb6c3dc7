//! Linear second-order models M q'' + C q' + K q = F_h h + F_hdot h' (docs/chapter-notes.md, "Exact
//! stepping") and their
//! first-order form.
//!
//! The first-order state is x = [q; w] with w = q' - M^-1 F_hdot h (the velocity less the part the
//! road velocity imposes through the dampers; M w is the momentum less the damper impulse of the
//! road). The road velocity then drops out of the state equation:
//!
//!   q' = w + M^-1 F_hdot h
//!   w' = M^-1 (-K q - C q' + F_h h)
//!
//! so x' = A x + B h with the road height alone as input. A road that jumps (a master that
//! connects only the height, holding it over each step) moves q' by M^-1 F_hdot dh, exactly the
//! impulse the damper would transmit, and w stays continuous; a continuous road gives the usual
//! solution. Velocities and accelerations are outputs y = C_x x + D_h h + D_r r, with r = h'.
//! (w rather than the momentum keeps A as well scaled as the usual [q; q'] form, which the
//! matrix exponential's accuracy depends on.)

use nalgebra::{Cholesky, DMatrix, DVector, SymmetricEigen};

/// Eigen-decomposition of a symmetric matrix, or None when it has non-finite entries or the
/// iteration does not converge within a bounded number of sweeps (nalgebra's
/// `SymmetricEigen::new` iterates without bound, forever on NaN).
pub fn symmetric_eigen(m: DMatrix<f64>) -> Option<SymmetricEigen<f64, nalgebra::Dyn>> {
    if m.iter().any(|v| !v.is_finite()) {
        return None;
    }
    SymmetricEigen::try_new(m, f64::EPSILON, 10_000)
}

/// M q'' + C q' + K q = F_h h + F_hdot h' for n coordinates and m road inputs.
#[derive(Clone, Debug)]
pub struct SecondOrderSystem {
    /// M (n x n), symmetric positive definite.
    pub mass: DMatrix<f64>,
    /// C (n x n).
    pub damping: DMatrix<f64>,
    /// K (n x n).
    pub stiffness: DMatrix<f64>,
    /// F_h (n x m): generalized force per unit road height at each input.
    pub input_stiffness: DMatrix<f64>,
    /// F_hdot (n x m): generalized force per unit road velocity at each input.
    pub input_damping: DMatrix<f64>,
}

/// x' = A x + B h, with the matrices that map the state back to velocities.
#[derive(Clone, Debug)]
pub struct StateSpace {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    /// M^-1
    pub mass_inverse: DMatrix<f64>,
    /// M^-1 F_hdot (the road-rate part of q' = w + M^-1 F_hdot h), formed once for the
    /// output rows.
    pub mass_inverse_input_damping: DMatrix<f64>,
}

impl SecondOrderSystem {
    pub fn dofs(&self) -> usize {
        self.mass.nrows()
    }

    pub fn inputs(&self) -> usize {
        self.input_stiffness.ncols()
    }

    /// Checks dimensions, finiteness and that M is symmetric positive definite.
    pub fn validate(&self) -> Result<(), String> {
        let n = self.dofs();
        let m = self.inputs();
        let square = [&self.mass, &self.damping, &self.stiffness];
        if square.iter().any(|a| a.shape() != (n, n)) || self.input_damping.shape() != (n, m) {
            return Err("matrix dimensions do not agree".into());
        }
        let all = square
            .into_iter()
            .chain([&self.input_stiffness, &self.input_damping]);
        if all.flat_map(|a| a.iter()).any(|v| !v.is_finite()) {
            return Err("a parameter is not finite".into());
        }
        let asymmetry = (&self.mass - self.mass.transpose()).amax();
        if asymmetry > 1e-12 * self.mass.amax() || Cholesky::new(self.mass.clone()).is_none() {
            return Err("the mass matrix is not symmetric positive definite".into());
        }
        Ok(())
    }

    /// The first-order form in x = [q; w] (module documentation).
    pub fn state_space(&self) -> StateSpace {
        let n = self.dofs();
        let m = self.inputs();
        let mass_inverse = Cholesky::new(self.mass.clone())
            .expect("validated positive definite")
            .inverse();
        let minv_c = &mass_inverse * &self.damping;
        let minv_fhd = &mass_inverse * &self.input_damping;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n))
            .copy_from(&(-&mass_inverse * &self.stiffness));
        a.view_mut((n, n), (n, n)).copy_from(&(-&minv_c));
        let mut b = DMatrix::zeros(2 * n, m);
        b.view_mut((0, 0), (n, m)).copy_from(&minv_fhd);
        b.view_mut((n, 0), (n, m))
            .copy_from(&(&mass_inverse * &self.input_stiffness - &minv_c * &minv_fhd));
        StateSpace {
            a,
            b,
            mass_inverse,
            mass_inverse_input_damping: minv_fhd,
        }
    }

    /// Undamped natural frequencies [rad/s], ascending, with mass-normalized mode shapes
    /// (columns): det(K - w^2 M) = 0. All NaN when M is not positive definite or the
    /// eigenproblem has non-finite entries (configuration then refuses the system).
    pub fn undamped_modes(&self) -> (Vec<f64>, DMatrix<f64>) {
        let n = self.dofs();
        let failed = || (vec![f64::NAN; n], DMatrix::from_element(n, n, f64::NAN));
        let Some(l_inv) = Cholesky::new(self.mass.clone()).and_then(|c| c.l().try_inverse()) else {
            return failed();
        };
        let reduced = &l_inv * &self.stiffness * l_inv.transpose();
        let Some(eigen) = symmetric_eigen((&reduced + reduced.transpose()) * 0.5) else {
            return failed();
        };
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
        let omegas = order
            .iter()
            .map(|&i| eigen.eigenvalues[i].max(0.0).sqrt())
            .collect();
        let mut shapes = DMatrix::zeros(n, n);
        for (k, &i) in order.iter().enumerate() {
            shapes.set_column(k, &(l_inv.transpose() * eigen.eigenvectors.column(i)));
        }
        (omegas, shapes)
    }

    /// Undamped natural frequencies \[Hz\], ascending.
    pub fn natural_frequencies_hz(&self) -> Vec<f64> {
        let (omegas, _) = self.undamped_modes();
        omegas
            .into_iter()
            .map(|w| w / (2.0 * std::f64::consts::PI))
            .collect()
    }

    /// x = [q; w] from displacements, velocities and road heights: w = q' - M^-1 F_hdot h
    /// (module documentation), so that q' = w + M^-1 F_hdot h gives back `qdot`.
    pub fn state_from(
        &self,
        q: &DVector<f64>,
        qdot: &DVector<f64>,
        h: &DVector<f64>,
    ) -> DVector<f64> {
        let n = self.dofs();
        let imposed = Cholesky::new(self.mass.clone())
            .expect("validated positive definite")
            .solve(&(&self.input_damping * h));
        let mut x = DVector::zeros(2 * n);
        x.rows_mut(0, n).copy_from(q);
        x.rows_mut(n, n).copy_from(&(qdot - imposed));
        x
    }
}

/// A coupled two-mass system with two road inputs, road damping on both and an off-diagonal
/// mass matrix: the tests' case away from the chapter's diagonal ones.
#[cfg(test)]
pub(crate) fn coupled_two_mass() -> SecondOrderSystem {
    use nalgebra::dmatrix;
    SecondOrderSystem {
        mass: dmatrix![250.0, -8.0; -8.0, 33.0],
        damping: dmatrix![2000.0, -2000.0; -2000.0, 2300.0],
        stiffness: dmatrix![25e3, -25e3; -25e3, 125e3],
        input_stiffness: dmatrix![0.0, 10.0; 1e5, 0.0],
        input_damping: dmatrix![40.0, 0.0; 300.0, 70.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linear::{Observation, OutputRow};

    /// state_from and the output rows are inverse: q and q' read back from x = [q; w] for a
    /// coupled mass matrix and road damping on both inputs (the old p = M q' - F_hdot h form
    /// reads back q' = M q' - ... instead). Tolerance: round-off of a 2x2 solve.
    #[test]
    fn velocities_read_back_from_the_state() {
        let system = coupled_two_mass();
        let space = system.state_space();
        let (q, qdot) = (dvector(&[0.01, -0.02]), dvector(&[0.3, -0.7]));
        let (h, r) = ([0.02, -0.05], [0.4, 1.1]);
        let x = system.state_from(&q, &qdot, &dvector(&h));
        for i in 0..2 {
            let z = OutputRow::new(&system, &space, &Observation::zero(2, 2).q(i, 1.0));
            let v = OutputRow::new(&system, &space, &Observation::zero(2, 2).qd(i, 1.0));
            assert!((z.value(&x, &h, &r) - q[i]).abs() < 1e-16);
            assert!((v.value(&x, &h, &r) - qdot[i]).abs() < 1e-15);
        }
    }

    fn dvector(v: &[f64]) -> DVector<f64> {
        DVector::from_column_slice(v)
    }
}
