//! The matrices of one step size (module documentation of `exponential`): the transition
//! and input integrals at the nodes and the end (Van Loan), the collocation weights W from the
//! Lagrange basis of the Gauss nodes, and the Picard iteration's settled limit.

use nalgebra::DMatrix;

use super::{ExponentialStepper, NODES, PICARD_TOLERANCE};
use crate::linear::ExactStepper;

/// The s Gauss-Legendre nodes on [0, 1].
fn gauss_nodes(s: usize) -> Vec<f64> {
    match s {
        0 => vec![],
        4 => {
            let (a, b) = (3.0 / 7.0, 2.0 / 7.0 * (6.0f64 / 5.0).sqrt());
            let r = [
                -(a + b).sqrt(),
                -(a - b).sqrt(),
                (a - b).sqrt(),
                (a + b).sqrt(),
            ];
            r.iter().map(|x| (1.0 + x) / 2.0).collect()
        }
        _ => unreachable!("only 0 or {NODES} nodes"),
    }
}

/// Monomial coefficients L_jk of the Lagrange basis polynomials l_j of `nodes`.
fn lagrange(nodes: &[f64]) -> Vec<Vec<f64>> {
    (0..nodes.len())
        .map(|j| {
            let mut p = vec![1.0];
            for (_, c) in nodes.iter().enumerate().filter(|(k, _)| *k != j) {
                let d = nodes[j] - c;
                // p * (tau - c) / d
                let mut q = vec![0.0; p.len() + 1];
                for (i, v) in p.iter().enumerate() {
                    q[i + 1] += v / d;
                    q[i] -= c * v / d;
                }
                p = q;
            }
            p
        })
        .collect()
}

/// k!
fn factorial(k: usize) -> f64 {
    (1..=k).map(|i| i as f64).product()
}

impl ExponentialStepper {
    /// The matrices of substep h = dt / substeps at every point (module documentation).
    pub(super) fn build(
        &self,
        dt: f64,
        substeps: usize,
        data: &mut Vec<f64>,
    ) -> Result<(), String> {
        let (n, s) = (self.n, self.nodes);
        let h = dt / substeps as f64;
        let chain = s.max(2);
        let size = n * (1 + chain);
        let mut aug = DMatrix::zeros(size, size);
        aug.view_mut((0, 0), (n, n)).copy_from(&(&self.a * h));
        for k in 0..chain {
            for i in 0..n {
                aug[(k * n + i, (k + 1) * n + i)] = 1.0;
            }
        }
        let stepper = ExactStepper::new(aug, n);
        let nodes = gauss_nodes(s);
        let basis = lagrange(&nodes);
        let points: Vec<f64> = nodes.iter().copied().chain([1.0]).collect();
        data.clear();
        for c in points {
            let e = stepper.transition(c)?;
            let block = |k: usize| e.view((0, (k + 1) * n), (n, n)).into_owned();
            let phi = e.view((0, 0), (n, n)).into_owned();
            let g0 = block(0) * &self.b * h;
            let g1 = block(1) * &self.b * (h * h);
            let weights: Vec<DMatrix<f64>> = basis
                .iter()
                .map(|l| {
                    let mut w = DMatrix::zeros(n, n);
                    for (k, coefficient) in l.iter().enumerate() {
                        w += block(k) * (h * coefficient * factorial(k));
                    }
                    w
                })
                .collect();
            // Rows [Phi G0 G1] over z = [x; u; r], then rows of W over [N_1; ..; N_s].
            for i in 0..n {
                data.extend(
                    phi.row(i)
                        .iter()
                        .chain(g0.row(i).iter())
                        .chain(g1.row(i).iter()),
                );
            }
            for i in 0..n {
                for w in &weights {
                    data.extend(self.support.iter().map(|&k| w[(i, k)]));
                }
            }
        }
        debug_assert_eq!(data.len(), (s + 1) * self.point_len());
        Ok(())
    }

    /// [`Slot::settled`] of the matrices `data`.
    pub(super) fn settled(&self, data: &[f64]) -> f64 {
        let (n, s, q) = (self.n, self.nodes, self.q());
        let (width, len) = (n + 2 * self.m, self.point_len());
        let mut limit = f64::INFINITY;
        for row in 0..n {
            let sum = (0..s)
                .map(|i| {
                    let w = &data[i * len + n * width + row * s * q..][..s * q];
                    w.iter().map(|w| w.abs()).sum::<f64>()
                })
                .fold(0.0, f64::max);
            if sum > 0.0 {
                limit = limit.min(PICARD_TOLERANCE * self.atol[row] / sum);
            }
        }
        limit
    }
}
