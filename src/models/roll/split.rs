//! The roll models as semi-linear systems x' = A x + B alpha + N(x) for exponential stepping
//! (`integrate::exponential`):
//!
//! - Roll1DOF (Eq. 26.119 in the states [phi, p] of `one_dof`): the linear part with the
//!   overturning moment linearized, m_s g h_G phi, in the stiffness, and the remainder
//!   N = [0, m_s g h_G (sin phi - phi)] (~ -m_s g h_G phi^3 / 6):
//!
//!   phi' = (p + G1 alpha1 + G2 alpha2) / J_x,
//!   p'   = -(G1 + G2) phi' - (chi1 + chi2 - m_s g h_G) phi + chi1 alpha1 + chi2 alpha2 + N.
//!
//! - Roll3DOF reduced (Eq. 26.128): linear, N = 0.
//!
//! Neither lets the road slope alpha' enter the derivatives (the dampers act through the
//! integrated momenta), which exponential stepping of a road line requires.

use super::one_dof::{Roll1Dof, FRONT, REAR};
use super::three_dof::Roll3Dof;
use crate::integrate::{OdeModel, Road, SemiLinear};

/// The coefficients (-1)^k / (2k + 1)! of the series of (sin(phi) - phi) / phi^3 in phi^2,
/// k = 1..=10.
const SERIES: [f64; 10] = {
    let mut c = [0.0; 10];
    let (mut factorial, mut k) = (6.0, 0);
    while k < 10 {
        c[k] = if k % 2 == 0 { -1.0 } else { 1.0 } / factorial;
        let n = (2 * k + 4) as f64;
        factorial *= n * (n + 1.0);
        k += 1;
    }
    c
};

/// Below this |phi| [`sin_minus_identity`] takes the first 7 terms of the series (to phi^15):
/// the first left out, phi^17 / 17!, is then below 6 * 0.5^14 / 17! ~ 1e-18 of phi^3 / 6.
pub const SHORT_SERIES_BOUND: f64 = 0.5;

/// sin(phi) - phi without the cancellation of the difference: its Taylor series for
/// |phi| < 1 (terms to phi^21, whose size 1/21! ~ 2e-20 is below the last bit of phi^3/6;
/// below [`SHORT_SERIES_BOUND`] the first 7 terms, by Estrin's scheme: a third of Horner's
/// chain of dependent operations), else the difference itself.
#[inline]
pub fn sin_minus_identity(phi: f64) -> f64 {
    let z = phi * phi;
    let c = &SERIES;
    let sum = if phi.abs() < SHORT_SERIES_BOUND {
        let (z2, z4) = (z * z, z * z * (z * z));
        let low = (c[0] + c[1] * z) + z2 * (c[2] + c[3] * z);
        let high = (c[4] + c[5] * z) + z2 * c[6];
        low + z4 * high
    } else if phi.abs() < 1.0 {
        c.iter().rev().fold(0.0, |sum, c| sum * z + c)
    } else {
        return phi.sin() - phi;
    };
    phi * z * sum
}

impl SemiLinear for Roll1Dof {
    fn dimension(&self) -> usize {
        2
    }

    fn inputs(&self) -> usize {
        2
    }

    fn linear_derivatives(&self, x: &[f64], u: &[f64], dx: &mut [f64]) {
        let (front, rear) = (&self.axles[FRONT], &self.axles[REAR]);
        let (g1, g2) = (front.roll_damping(), rear.roll_damping());
        dx[0] = (x[1] + g1 * u[0] + g2 * u[1]) / self.roll_inertia;
        dx[1] = -self.roll_damping() * dx[0] - self.stability_margin() * x[0]
            + front.roll_stiffness() * u[0]
            + rear.roll_stiffness() * u[1];
    }

    fn remainder_support(&self) -> &[usize] {
        &[1]
    }

    fn remainder(&self, x: &[f64], n: &mut [f64]) {
        n[0] = self.overturning_stiffness() * sin_minus_identity(x[0]);
    }

    /// The Jacobian's frequency sqrt((chi - m_s g h_G cos phi) / J_x) <= sqrt((chi + m_s g h_G)
    /// / J_x) plus its damping rate (G1 + G2) / J_x.
    fn rate_bound(&self) -> f64 {
        let j = self.roll_inertia;
        ((self.roll_stiffness() + self.overturning_stiffness()) / j).sqrt()
            + self.roll_damping() / j
    }
}

impl SemiLinear for Roll3Dof {
    fn dimension(&self) -> usize {
        6
    }

    fn inputs(&self) -> usize {
        2
    }

    /// The model's own derivatives: they are linear and take no road slope.
    fn linear_derivatives(&self, x: &[f64], u: &[f64], dx: &mut [f64]) {
        let road = Road {
            value: u,
            slope: &[0.0; 2],
        };
        self.derivatives(0.0, x, &road, dx);
    }

    fn remainder_support(&self) -> &[usize] {
        &[]
    }

    fn remainder(&self, _x: &[f64], _n: &mut [f64]) {}

    /// Not used: a linear model takes one exact step.
    fn rate_bound(&self) -> f64 {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series agrees with sin(phi) - phi where the difference loses few digits (|phi|
    /// near 1: relative 1e-14), and keeps its first two terms -phi^3/6 + phi^5/120 for tiny phi
    /// (to the last bit of phi^3/6).
    #[test]
    fn series_of_sin_minus_identity() {
        for phi in [-0.999f64, -0.7, -0.4999, -0.3, 0.5, 0.9, 0.999999] {
            let direct = phi.sin() - phi;
            let series = sin_minus_identity(phi);
            assert!((series - direct).abs() <= 1e-14 * direct.abs(), "{phi}");
        }
        let phi: f64 = 1e-6;
        let series = sin_minus_identity(phi);
        assert!((series + phi.powi(3) / 6.0 - phi.powi(5) / 120.0).abs() <= 1e-16 * phi.powi(3));
        // Below the bound, the 7 terms by Estrin's scheme agree with all 10 by Horner's to
        // round-off (a few units in the last place of the sum, ~1.1e-16 each).
        for phi in [1e-3f64, -0.05, 0.2, 0.35, -0.4999] {
            let z = phi * phi;
            let horner = phi * z * SERIES.iter().rev().fold(0.0, |sum, c| sum * z + c);
            let short = sin_minus_identity(phi);
            assert!((short - horner).abs() <= 4e-16 * horner.abs(), "{phi}");
        }
        assert_eq!(sin_minus_identity(0.0), 0.0);
        assert_eq!(sin_minus_identity(1.5), 1.5f64.sin() - 1.5);
    }

    /// Linear part plus remainder are the derivatives, for any road slope (which must not
    /// enter): checked at large angles with non-zero slopes and rates. Tolerance: round-off of
    /// sums of terms up to chi |phi| ~ 1e4.
    #[test]
    fn split_is_the_model() {
        let mut car = Roll1Dof::example_26_11();
        car.axles[FRONT].anti_roll_bar_stiffness = 4000.0;
        let mut three = Roll3Dof::example_26_12();
        three.tires[1].unsprung_roll_inertia = 1.5;
        three.tires[0].tire_damping = 200.0;
        for (phi, p, a, r) in [
            (0.3, 150.0, [0.05, -0.02], [0.4, -3.0]),
            (-1.2, -40.0, [0.0, 0.1], [2.0, 0.0]),
        ] {
            let x = [phi, p];
            let road = Road {
                value: &a,
                slope: &r,
            };
            let (mut full, mut split, mut n) = ([0.0; 2], [0.0; 2], [0.0]);
            car.derivatives(0.0, &x, &road, &mut full);
            car.linear_derivatives(&x, &a, &mut split);
            car.remainder(&x, &mut n);
            split[1] += n[0];
            for i in 0..2 {
                assert!(
                    (full[i] - split[i]).abs() <= 1e-12 * (1.0 + full[i].abs()),
                    "{i}"
                );
            }
            let x3 = [phi, p, 0.5 * phi, 20.0, -0.1, 3.0];
            let (mut full, mut split) = ([0.0; 6], [0.0; 6]);
            three.derivatives(0.0, &x3, &road, &mut full);
            three.linear_derivatives(&x3, &a, &mut split);
            assert_eq!(full, split);
        }
    }
}
