//! Quarter-car with the tire as a chain of rigid rings reduced by component mode synthesis
//! (section 26.4.6, Eqs. 26.39-26.42, Example 26.5, Fig. 26.23).
//!
//! The tire has `ring_count` = n degrees of freedom: ring 0 is attached to the rim (its
//! displacement is z_u, the boundary coordinate q_1), rings 1..n-1 are internal (q_2). Ring i
//! is linked to ring i+1 by a spring k_0 and a damper c_0, the last ring to the road h. The
//! internal part is replaced by its constrained modes, q_2 = -K22^-1 K21 q_1 + Phi eta
//! (Eq. 26.41), keeping the first k modes; the assembled coordinates are [z_s, z_u, eta_1..k].

use nalgebra::{Cholesky, DMatrix, DVector};

use crate::linear::second_order::symmetric_eigen;
use crate::linear::{Observation, SecondOrderSystem};
use crate::models::checks::{non_negative, positive};

const S: usize = 0;
const U: usize = 1;

/// The ring chain of Fig. 26.23a: n rings of mass m_0 joined by springs k_0 and dampers c_0.
#[derive(Clone, Copy, Debug)]
pub struct RingChain {
    /// n: tire degrees of freedom, the rim ring included
    pub ring_count: usize,
    /// m_0 \[kg\]
    pub ring_mass: f64,
    /// k_0 [N/m]
    pub ring_stiffness: f64,
    /// c_0 [N s/m]
    pub ring_damping: f64,
}

impl RingChain {
    /// Example 26.5: three tire DOFs, m_0 = 1 kg, k_0 = 300 kN/m, c_0 = 100 Ns/m.
    pub fn example_26_5() -> Self {
        RingChain {
            ring_count: 3,
            ring_mass: 1.0,
            ring_stiffness: 300e3,
            ring_damping: 100.0,
        }
    }

    /// coefficient * [1 -1; -1 2 -1; ...; -1 2]: ring i has the link to ring i+1 (the road for
    /// the last ring) and, for i > 0, the link to ring i-1 (Example 26.5's K and C).
    pub fn link_matrix(&self, coefficient: f64) -> DMatrix<f64> {
        let n = self.ring_count;
        DMatrix::from_fn(n, n, |i, j| match (i, j) {
            (i, j) if i == j && i == 0 => coefficient,
            (i, j) if i == j => 2.0 * coefficient,
            (i, j) if i.abs_diff(j) == 1 => -coefficient,
            _ => 0.0,
        })
    }

    pub fn mass_matrix(&self) -> DMatrix<f64> {
        DMatrix::identity(self.ring_count, self.ring_count) * self.ring_mass
    }

    /// The road force f = h (c_0 s + k_0) acts on the last ring: the unit vector selecting it.
    pub fn road_vector(&self) -> DVector<f64> {
        let mut e = DVector::zeros(self.ring_count);
        e[self.ring_count - 1] = 1.0;
        e
    }

    /// Static stiffness of the n springs in series, k_0 / n.
    pub fn static_stiffness(&self) -> f64 {
        self.ring_stiffness / self.ring_count as f64
    }
}

/// The constrained modes of the chain and the transformation of Eq. 26.41.
#[derive(Clone, Debug)]
pub struct ComponentModes {
    /// Natural frequencies of the tire with the rim locked [rad/s], ascending (all n - 1).
    pub internal_frequencies: Vec<f64>,
    /// Phi: unit-norm eigenvectors of (K22, M22), sign such that the last ring moves positive.
    pub phi: DMatrix<f64>,
    /// Psi = [1 0; -K22^-1 K21 Phi] (Eq. 26.41), n x (1 + n - 1).
    pub psi: DMatrix<f64>,
}

impl ComponentModes {
    /// Partition (Eq. 26.39), constrained modes det(K22 - w^2 M22) = 0 and Psi (Eq. 26.41).
    pub fn of(chain: &RingChain) -> Self {
        let n = chain.ring_count;
        let (k, m) = (chain.link_matrix(chain.ring_stiffness), chain.mass_matrix());
        let internal = n - 1;
        let k22 = k.view((1, 1), (internal, internal)).into_owned();
        let m22 = m.view((1, 1), (internal, internal)).into_owned();
        let k21 = k.view((1, 0), (internal, 1)).into_owned();
        let (internal_frequencies, phi) = constrained_modes(&k22, &m22);
        let mut psi = DMatrix::zeros(n, n);
        psi[(0, 0)] = 1.0;
        if internal > 0 {
            // K22 is positive definite for k_0 > 0; NaN otherwise (the system is then refused).
            let static_shape = Cholesky::new(k22).map_or_else(
                || DMatrix::from_element(internal, 1, f64::NAN),
                |c| -c.solve(&k21),
            );
            psi.view_mut((1, 0), (internal, 1)).copy_from(&static_shape);
            psi.view_mut((1, 1), (internal, internal)).copy_from(&phi);
        }
        ComponentModes {
            internal_frequencies,
            phi,
            psi,
        }
    }

    /// Psi with the boundary column and the first `modes` constrained modes.
    pub fn truncated(&self, modes: usize) -> DMatrix<f64> {
        self.psi.columns(0, 1 + modes).into_owned()
    }
}

/// det(K22 - w^2 M22) = 0 via L^-1 K22 L^-T (M22 = L L^T); eigenvectors scaled to unit norm
/// like Example 26.5's Phi, the last component made positive.
fn constrained_modes(k22: &DMatrix<f64>, m22: &DMatrix<f64>) -> (Vec<f64>, DMatrix<f64>) {
    let n = k22.nrows();
    if n == 0 {
        return (Vec::new(), DMatrix::zeros(0, 0));
    }
    let failed = || (vec![f64::NAN; n], DMatrix::from_element(n, n, f64::NAN));
    let Some(l_inv) = Cholesky::new(m22.clone()).and_then(|c| c.l().try_inverse()) else {
        return failed();
    };
    let reduced = &l_inv * k22 * l_inv.transpose();
    let Some(eigen) = symmetric_eigen((&reduced + reduced.transpose()) * 0.5) else {
        return failed();
    };
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let mut phi = DMatrix::zeros(n, n);
    for (col, &i) in order.iter().enumerate() {
        let mut v = l_inv.transpose() * eigen.eigenvectors.column(i);
        v /= v.norm();
        if v[n - 1] < 0.0 {
            v = -v;
        }
        phi.set_column(col, &v);
    }
    let omegas = order
        .iter()
        .map(|&i| eigen.eigenvalues[i].max(0.0).sqrt())
        .collect();
    (omegas, phi)
}

#[derive(Clone, Copy, Debug)]
pub struct QuarterCarTire {
    /// m_s \[kg\]
    pub sprung_mass: f64,
    /// m_u \[kg\]: wheel without the tire rings
    pub unsprung_mass: f64,
    /// K [N/m]
    pub spring_stiffness: f64,
    /// c [N s/m]
    pub damping_coefficient: f64,
    pub tire: RingChain,
    /// k: constrained tire modes kept, 0..n-1
    pub mode_count: usize,
}

impl QuarterCarTire {
    /// Example 26.5 with m_u = 22 kg (docs/chapter-notes.md: the printed frequencies were computed
    /// with
    /// 25 kg minus the 3 kg of tire rings) and one tire mode (the 3-DOF model of the example).
    pub fn example_26_5() -> Self {
        QuarterCarTire {
            sprung_mass: 250.0,
            unsprung_mass: 22.0,
            spring_stiffness: 25e3,
            damping_coefficient: 2150.0,
            tire: RingChain::example_26_5(),
            mode_count: 1,
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        positive("sprung_mass", self.sprung_mass)?;
        positive("unsprung_mass", self.unsprung_mass)?;
        positive("spring_stiffness", self.spring_stiffness)?;
        non_negative("damping_coefficient", self.damping_coefficient)?;
        positive("tire.ring_mass", self.tire.ring_mass)?;
        positive("tire.ring_stiffness", self.tire.ring_stiffness)?;
        non_negative("tire.ring_damping", self.tire.ring_damping)?;
        if self.tire.ring_count == 0 {
            return Err("tire.ring_count = 0 must be at least 1".into());
        }
        if self.mode_count >= self.tire.ring_count {
            return Err(format!(
                "tire.mode_count = {} must be below tire.ring_count = {}",
                self.mode_count, self.tire.ring_count
            ));
        }
        Ok(())
    }

    pub fn modes(&self) -> ComponentModes {
        ComponentModes::of(&self.tire)
    }

    pub fn dofs(&self) -> usize {
        2 + self.mode_count
    }

    /// Sprung mass and suspension on [z_s, z_u] around the tire block at offset 1.
    fn assemble(&self, tire: &DMatrix<f64>, body: f64, link: f64, wheel: f64) -> DMatrix<f64> {
        let n = self.dofs();
        let mut a = DMatrix::zeros(n, n);
        a.view_mut((1, 1), (n - 1, n - 1)).copy_from(tire);
        a[(S, S)] += body + link;
        a[(S, U)] -= link;
        a[(U, S)] -= link;
        a[(U, U)] += link + wheel;
        a
    }

    /// The reduced tire (Eq. 26.42) assembled with the sprung and unsprung masses.
    pub fn system(&self) -> SecondOrderSystem {
        self.system_of(&self.modes())
    }

    /// [`Self::system`] with the tire's modes already formed (`self.modes()`: an
    /// eigen-decomposition, formed once at set-up, issue 13).
    pub fn system_of(&self, modes: &ComponentModes) -> SecondOrderSystem {
        let psi = modes.truncated(self.mode_count);
        let t = &self.tire;
        let reduce = |a: DMatrix<f64>| psi.transpose() * a * &psi;
        let (m, k, c) = (
            reduce(t.mass_matrix()),
            reduce(t.link_matrix(t.ring_stiffness)),
            reduce(t.link_matrix(t.ring_damping)),
        );
        let f = psi.transpose() * t.road_vector();
        let mut road = DMatrix::zeros(self.dofs(), 1);
        road.view_mut((1, 0), (self.dofs() - 1, 1)).copy_from(&f);
        SecondOrderSystem {
            mass: self.assemble(&m, self.sprung_mass, 0.0, self.unsprung_mass),
            damping: self.assemble(&c, 0.0, self.damping_coefficient, 0.0),
            stiffness: self.assemble(&k, 0.0, self.spring_stiffness, 0.0),
            input_stiffness: &road * t.ring_stiffness,
            input_damping: &road * t.ring_damping,
        }
    }

    /// The unreduced chain assembled with the car, coordinates [z_s, q_0 = z_u, q_1..q_n-1]
    /// (Remark 26.8's reference).
    pub fn full_system(&self) -> SecondOrderSystem {
        let mut full = *self;
        full.mode_count = self.tire.ring_count - 1;
        let t = &self.tire;
        let road = {
            let mut f = DMatrix::zeros(full.dofs(), 1);
            f.view_mut((1, 0), (t.ring_count, 1))
                .copy_from(&t.road_vector());
            f
        };
        SecondOrderSystem {
            mass: full.assemble(&t.mass_matrix(), self.sprung_mass, 0.0, self.unsprung_mass),
            damping: full.assemble(
                &t.link_matrix(t.ring_damping),
                0.0,
                self.damping_coefficient,
                0.0,
            ),
            stiffness: full.assemble(
                &t.link_matrix(t.ring_stiffness),
                0.0,
                self.spring_stiffness,
                0.0,
            ),
            input_stiffness: &road * t.ring_stiffness,
            input_damping: &road * t.ring_damping,
        }
    }

    fn observe(&self) -> Observation {
        Observation::zero(self.dofs(), 1)
    }

    pub fn body_displacement(&self) -> Observation {
        self.observe().q(S, 1.0)
    }
    pub fn body_velocity(&self) -> Observation {
        self.observe().qd(S, 1.0)
    }
    pub fn body_acceleration(&self) -> Observation {
        self.observe().qdd(S, 1.0)
    }
    pub fn wheel_displacement(&self) -> Observation {
        self.observe().q(U, 1.0)
    }
    pub fn wheel_velocity(&self) -> Observation {
        self.observe().qd(U, 1.0)
    }
    pub fn wheel_acceleration(&self) -> Observation {
        self.observe().qdd(U, 1.0)
    }

    /// The suspension K, c between body and wheel.
    pub fn suspension(&self) -> super::links::Link {
        super::links::Link {
            dofs: self.dofs(),
            upper: S,
            lower: U,
            stiffness: self.spring_stiffness,
            damping: self.damping_coefficient,
        }
    }

    /// Weights of [z_u, eta] in the last ring's displacement: the last row of Psi.
    fn contact_row(&self, modes: &ComponentModes) -> Vec<f64> {
        let psi = modes.truncated(self.mode_count);
        psi.row(self.tire.ring_count - 1).iter().copied().collect()
    }

    /// Static correction of the dropped modes for the last ring (mode-acceleration method):
    /// the constrained modes of Eq. 26.41 hold the road end fixed, so a truncated basis misses
    /// the quasi-static deflection of the rings under the road force f = k_0 h e_last. Each
    /// dropped mode j (unit-norm phi_j, modal stiffness kappa_j = phi_j' K22 phi_j) answers
    /// quasi-statically with eta_j = phi_j,last k_0 h / kappa_j (also with the damper: C =
    /// (c_0/k_0) K),
    /// so q_last gains r h with r = sum over dropped j of k_0 phi_j,last^2 / kappa_j.
    /// r = 0 when all modes are kept (Remark 26.8); for Example 26.5 with one mode, r = 1/6.
    pub fn contact_residual(&self) -> f64 {
        self.contact_residual_of(&self.modes())
    }

    /// [`Self::contact_residual`] with the tire's modes already formed.
    pub fn contact_residual_of(&self, modes: &ComponentModes) -> f64 {
        let k22 = self.tire.link_matrix(self.tire.ring_stiffness);
        let internal = self.tire.ring_count - 1;
        let k22 = k22.view((1, 1), (internal, internal));
        (self.mode_count..internal)
            .map(|j| {
                let phi = modes.phi.column(j);
                let kappa = (phi.transpose() * k22 * phi)[(0, 0)];
                self.tire.ring_stiffness * phi[internal - 1].powi(2) / kappa
            })
            .sum()
    }

    /// q_last = Psi_last . [z_u, eta] (Eq. 26.41) + r h (the dropped modes' static
    /// correction, [`Self::contact_residual`]): the ring touching the road.
    pub fn contact_displacement(&self) -> Observation {
        self.contact_displacement_of(&self.modes())
    }

    /// [`Self::contact_displacement`] with the tire's modes already formed.
    pub fn contact_displacement_of(&self, modes: &ComponentModes) -> Observation {
        let mut o = self.observe().h(0, self.contact_residual_of(modes));
        for (j, w) in self.contact_row(modes).into_iter().enumerate() {
            o = o.q(U + j, w);
        }
        o
    }

    /// h - z_u: deflection of the whole tire, positive in compression.
    pub fn tire_deflection(&self) -> Observation {
        self.observe().h(0, 1.0).q(U, -1.0)
    }

    /// k_0 (h - q_last) + c_0 (h' - q_last'): force of the road on the last ring, with q_last
    /// as in [`Self::contact_displacement`].
    pub fn tire_force(&self) -> Observation {
        self.tire_force_of(&self.modes())
    }

    /// [`Self::tire_force`] with the tire's modes already formed.
    pub fn tire_force_of(&self, modes: &ComponentModes) -> Observation {
        let (k0, c0) = (self.tire.ring_stiffness, self.tire.ring_damping);
        let keep = 1.0 - self.contact_residual_of(modes);
        let mut o = self.observe().h(0, k0 * keep).hd(0, c0 * keep);
        for (j, w) in self.contact_row(modes).into_iter().enumerate() {
            o = o.q(U + j, -k0 * w).qd(U + j, -c0 * w);
        }
        o
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::checks::hz;

    const R2: f64 = std::f64::consts::FRAC_1_SQRT_2;

    /// Example 26.5 with errata: constrained modes sqrt(k_0/m_0) = 547.7 rad/s (not 457) = 87 Hz
    /// and sqrt(3 k_0/m_0) = 949 rad/s = 151 Hz, Phi = [r r; r -r] columns as printed with
    /// r = sqrt(2)/2 (last component positive).
    #[test]
    fn example_26_5_constrained_modes() {
        let modes = ComponentModes::of(&RingChain::example_26_5());
        let w = &modes.internal_frequencies;
        assert!((w[0] - 547.7).abs() < 0.05, "{}", w[0]);
        assert!((w[1] - 949.0).abs() < 0.5, "{}", w[1]);
        assert!((hz(w[0]) - 87.0).abs() < 0.5 && (hz(w[1]) - 151.0).abs() < 0.5);
        let printed = nalgebra::dmatrix![R2, -R2; R2, R2];
        assert!((&modes.phi - printed).amax() < 1e-12, "{}", modes.phi);
    }

    /// Psi, M*, K*, C* and f* of Example 26.5 (Eqs. 26.41, 26.42), to the printed 4 digits.
    #[test]
    #[allow(clippy::approx_constant)] // 0.7071 is the printed value, compared to 4 digits
    fn example_26_5_reduced_matrices() {
        let chain = RingChain::example_26_5();
        let psi = ComponentModes::of(&chain).psi;
        let printed_psi = nalgebra::dmatrix![
            1.0, 0.0, 0.0;
            2.0 / 3.0, R2, -R2;
            1.0 / 3.0, R2, R2
        ];
        assert!((&psi - printed_psi).amax() < 1e-12, "{psi}");
        let reduce = |a: DMatrix<f64>| psi.transpose() * a * &psi;
        let m = reduce(chain.mass_matrix()) / chain.ring_mass;
        let printed_m = nalgebra::dmatrix![
            1.556, 0.7071, -0.2357;
            0.7071, 1.0, 0.0;
            -0.2357, 0.0, 1.0
        ];
        assert!((&m - printed_m).amax() < 5e-4, "{m}");
        let printed_k = DMatrix::from_diagonal(&nalgebra::dvector![0.3333, 1.0, 3.0]);
        let k = reduce(chain.link_matrix(chain.ring_stiffness)) / chain.ring_stiffness;
        let c = reduce(chain.link_matrix(chain.ring_damping)) / chain.ring_damping;
        assert!((&k - &printed_k).amax() < 5e-5, "{k}");
        assert!((&c - &printed_k).amax() < 5e-5, "{c}");
        // f* = Psi^T f: {1/3, sqrt(2)/2, sqrt(2)/2} (errata: +sqrt(2)/2 for the modal rows)
        let f = psi.transpose() * chain.road_vector();
        let printed_f = nalgebra::dvector![1.0 / 3.0, R2, R2];
        assert!((f - printed_f).amax() < 1e-12);
    }

    /// Assembled 3-DOF model of Example 26.5 with m_u = 22 kg (errata): 1.42, 11.61, 88.13 Hz
    /// (8.93, 72.97, 553.74 rad/s), to half a unit of the printed last digit.
    #[test]
    fn example_26_5_assembled_frequencies() {
        let omegas = QuarterCarTire::example_26_5().system().undamped_modes().0;
        for (w, printed) in omegas.iter().zip([8.93, 72.97, 553.74]) {
            assert!((w - printed).abs() < 5e-3, "{w} vs {printed} rad/s");
        }
        for (w, printed) in omegas.iter().zip([1.42, 11.61, 88.13]) {
            assert!(
                (hz(*w) - printed).abs() < 5e-3,
                "{} vs {printed} Hz",
                hz(*w)
            );
        }
    }

    /// Remark 26.8: keeping all n - 1 modes the reduced model is the full chain in other
    /// coordinates: same frequencies (1e-9 relative), for 3 and 6 rings.
    #[test]
    fn all_modes_reproduce_the_full_chain() {
        for rings in [3, 6] {
            let mut car = QuarterCarTire::example_26_5();
            car.tire.ring_count = rings;
            car.mode_count = rings - 1;
            let reduced = car.system().undamped_modes().0;
            let full = car.full_system().undamped_modes().0;
            assert_eq!(reduced.len(), full.len());
            for (a, b) in reduced.iter().zip(&full) {
                assert!((a - b).abs() < 1e-9 * b, "{a} vs {b}");
            }
        }
    }

    /// With all modes, the body and contact-ring responses equal the full chain's (1e-9).
    #[test]
    fn all_modes_reproduce_the_full_response() {
        use crate::linear::OutputRow;
        let mut car = QuarterCarTire::example_26_5();
        car.mode_count = 2;
        let (reduced, full) = (car.system(), car.full_system());
        let (rs, fs) = (reduced.state_space(), full.state_space());
        let body_r = OutputRow::new(&reduced, &rs, &car.body_displacement());
        let body_f = OutputRow::new(&full, &fs, &Observation::zero(4, 1).q(0, 1.0));
        let last_r = OutputRow::new(&reduced, &rs, &car.contact_displacement());
        let last_f = OutputRow::new(&full, &fs, &Observation::zero(4, 1).q(3, 1.0));
        for omega in [1.0, 9.0, 73.0, 550.0, 950.0, 3000.0] {
            let (a, b) = (
                body_r.frequency_response(&rs, 0, omega),
                body_f.frequency_response(&fs, 0, omega),
            );
            // 1e-15 absolute: round-off of a unit road input (the body response at 3000 rad/s is
            // only 1.5e-8, found by cancellation)
            assert!(
                (a - b).norm() < 1e-9 * b.norm() + 1e-15,
                "body w = {omega}: {a} vs {b}"
            );
            let (a, b) = (
                last_r.frequency_response(&rs, 0, omega),
                last_f.frequency_response(&fs, 0, omega),
            );
            assert!((a - b).norm() < 1e-9 * b.norm(), "contact w = {omega}");
        }
    }

    /// Static check: the n springs in series carry the tire at k_0/n (100 kN/m in Ex. 26.5) and
    /// the reduced K*_11 (boundary) equals it for any number of kept modes.
    #[test]
    fn boundary_stiffness_is_springs_in_series() {
        for rings in [1, 2, 3, 5] {
            let chain = RingChain {
                ring_count: rings,
                ..RingChain::example_26_5()
            };
            let psi = ComponentModes::of(&chain).psi;
            let k = psi.transpose() * chain.link_matrix(chain.ring_stiffness) * &psi;
            assert!((k[(0, 0)] - chain.static_stiffness()).abs() < 1e-9 * chain.static_stiffness());
        }
    }

    /// The static correction: a road held at h (static) leaves every ring at h in the full
    /// chain; the truncated model's q_last is exact with the correction (r = 1/6 for
    /// Example 26.5 with one mode) and 0 with all modes. At 0.5 rad/s the tire force of the
    /// truncated models (k = 0, 1) is within 1 % of the full chain's, whose value is dominated by
    /// the small inertia forces; without the correction it would be off by k_0 r = 50 kN/m.
    #[test]
    fn dropped_modes_static_correction() {
        use crate::linear::OutputRow;
        let mut car = QuarterCarTire::example_26_5();
        assert!((car.contact_residual() - 1.0 / 6.0).abs() < 1e-12);
        car.mode_count = 2;
        assert!(car.contact_residual().abs() < 1e-15);
        car.mode_count = 0;
        assert!((car.contact_residual() - 2.0 / 3.0).abs() < 1e-12);
        let full = {
            let mut c = car;
            c.mode_count = 2;
            c
        };
        let (fs, fsp) = (full.system(), full.system().state_space());
        let full_force = OutputRow::new(&fs, &fsp, &full.tire_force());
        for modes in [0, 1] {
            car.mode_count = modes;
            let (sys, sp) = (car.system(), car.system().state_space());
            let force = OutputRow::new(&sys, &sp, &car.tire_force());
            let z = OutputRow::new(&sys, &sp, &car.contact_displacement());
            // static: the whole car follows h, the contact ring too
            let static_z = z.frequency_response(&sp, 0, 1e-9);
            assert!((static_z.re - 1.0).abs() < 1e-9, "k = {modes}: {static_z}");
            let (a, b) = (
                force.frequency_response(&sp, 0, 0.5),
                full_force.frequency_response(&fsp, 0, 0.5),
            );
            assert!((a - b).norm() < 1e-2 * b.norm(), "k = {modes}: {a} vs {b}");
            assert!(b.norm() < 1e3, "{b}");
        }
    }
}
