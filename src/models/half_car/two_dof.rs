//! Beam on two elastic, damped supports with rigid tires (section 26.5.1, Eq. 26.66), with the
//! optional longitudinal interconnection of section 26.5.6 (Eqs. 26.114-26.118).
//! Coordinates q = [Z_s, theta]; road inputs [h_A, h_B] (front, rear).

use nalgebra::{dmatrix, DMatrix};

use super::body::{AxleSuspension, BeamMotion, PitchBody};
use super::modes::{HEAVE as Z, PITCH as T};
use crate::linear::{Observation, SecondOrderSystem};
use crate::models::checks::non_negative;

const FRONT: usize = 0;
const REAR: usize = 1;

/// Beam PQ hinged to the body at z + c theta, springs chi_1 at P (l_1 ahead of the hinge) and
/// chi_2 at Q (l_2 behind it) to the wheels (Fig. 26.35b). The beam is massless, so its angle
/// gamma follows from dU/dgamma = 0 (Eq. 26.116).
#[derive(Clone, Copy, Debug, Default)]
pub struct Interconnection {
    /// chi_1 [N/m]
    pub front_stiffness: f64,
    /// chi_2 [N/m]
    pub rear_stiffness: f64,
    /// l_1 \[m\]
    pub front_arm: f64,
    /// l_2 \[m\]
    pub rear_arm: f64,
    /// c \[m\]: the hinge moves by z + c theta (Eq. 26.114), i.e. it lies c behind the centre of
    /// mass in the convention Z_B = Z_s + b theta
    pub hinge_position: f64,
}

impl Interconnection {
    pub fn validate(&self) -> Result<(), String> {
        non_negative("interconnection.front_stiffness", self.front_stiffness)?;
        non_negative("interconnection.rear_stiffness", self.rear_stiffness)?;
        non_negative("interconnection.front_arm", self.front_arm)?;
        non_negative("interconnection.rear_arm", self.rear_arm)?;
        let springs = self.front_stiffness > 0.0 && self.rear_stiffness > 0.0;
        if springs && self.front_arm + self.rear_arm <= 0.0 {
            // Eq. 26.118 is 0/0: the beam has no length
            return Err("interconnection.front_arm + interconnection.rear_arm must be positive when both interconnection springs are present".into());
        }
        if self.hinge_position.is_finite() {
            Ok(())
        } else {
            Err("interconnection.hinge_position must be finite".into())
        }
    }

    /// chi = chi_1 chi_2 (l_1 + l_2)^2 / (l_1^2 chi_1 + l_2^2 chi_2) (Eq. 26.118); 0 when the
    /// beam is free to turn (denominator 0).
    pub fn stiffness(&self) -> f64 {
        let (front, rear) = self.shares();
        front + rear
    }

    /// (chi l_2 / (l_1 + l_2), chi l_1 / (l_1 + l_2)): the parts of chi carried by the front and
    /// rear spring. With the wheels at the road (rigid tires) the interconnection acts as one
    /// spring chi between the hinge and the road height interpolated at the hinge,
    /// (l_2 h_A + l_1 h_B)/(l_1 + l_2); with h = 0 this is Eq. 26.117.
    pub fn shares(&self) -> (f64, f64) {
        let (x1, x2, l1, l2) = (
            self.front_stiffness,
            self.rear_stiffness,
            self.front_arm,
            self.rear_arm,
        );
        let d = l1 * l1 * x1 + l2 * l2 * x2;
        if d <= 0.0 {
            return (0.0, 0.0);
        }
        let common = x1 * x2 * (l1 + l2) / d;
        (common * l2, common * l1)
    }
}

#[derive(Clone, Copy, Debug)]
pub struct HalfCar2Dof {
    pub body: PitchBody,
    pub front: AxleSuspension,
    pub rear: AxleSuspension,
    pub interconnection: Interconnection,
    /// x_seat \[m\]: seat ahead of the centre of mass (Remark 26.10)
    pub seat_position: f64,
}

impl HalfCar2Dof {
    /// Example 26.7 with the dampers of Example 26.8 (Eq. 26.89, c_i = sqrt(K_i m_i / 2):
    /// 3818 and 2865 Ns/m, printed 3,820 and 2,865).
    pub fn example_26_8() -> Self {
        let body = PitchBody::example_26_7();
        let optimum = |k: f64, m: f64| (k * m / 2.0).sqrt();
        HalfCar2Dof {
            body,
            front: AxleSuspension {
                spring_stiffness: 45e3,
                damping_coefficient: optimum(45e3, body.front_mass_share()),
            },
            rear: AxleSuspension {
                spring_stiffness: 38e3,
                damping_coefficient: optimum(38e3, body.rear_mass_share()),
            },
            interconnection: Interconnection::default(),
            seat_position: 0.0,
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        self.body.validate()?;
        self.front.validate("front")?;
        self.rear.validate("rear")?;
        self.interconnection.validate()?;
        if self.seat_position.is_finite() {
            Ok(())
        } else {
            Err("seat.position must be finite".into())
        }
    }

    /// Eq. 26.66 plus the interconnection terms of Eq. 26.118 (and their road forcing).
    pub fn system(&self) -> SecondOrderSystem {
        let (a, b) = (self.body.front_distance, self.body.rear_distance);
        let (k1, k2) = (self.front.spring_stiffness, self.rear.spring_stiffness);
        let (c1, c2) = (
            self.front.damping_coefficient,
            self.rear.damping_coefficient,
        );
        let chi = self.interconnection.stiffness();
        let (s1, s2) = self.interconnection.shares();
        let c = self.interconnection.hinge_position;
        let beam = |x1: f64, x2: f64| dmatrix![x1 + x2, -a * x1 + b * x2; -a * x1 + b * x2, a * a * x1 + b * b * x2];
        SecondOrderSystem {
            mass: DMatrix::from_diagonal(&nalgebra::dvector![
                self.body.sprung_mass,
                self.body.pitch_inertia
            ]),
            damping: beam(c1, c2),
            stiffness: beam(k1, k2) + dmatrix![chi, chi * c; chi * c, chi * c * c],
            input_stiffness: dmatrix![k1 + s1, k2 + s2; -a * k1 + c * s1, b * k2 + c * s2],
            input_damping: dmatrix![c1, c2; -a * c1, b * c2],
        }
    }

    /// Longitudinal position of axle `j` ahead of the centre of mass.
    fn axle_position(&self, j: usize) -> f64 {
        [self.body.front_distance, -self.body.rear_distance][j]
    }
    fn axle(&self, j: usize) -> AxleSuspension {
        [self.front, self.rear][j]
    }
    /// h_j - Z_j: suspension deflection, positive in compression.
    pub fn suspension_deflection(&self, j: usize) -> Observation {
        let x = self.axle_position(j);
        Self::observe().h(j, 1.0).q(Z, -1.0).q(T, x)
    }
    pub fn suspension_deflection_rate(&self, j: usize) -> Observation {
        let x = self.axle_position(j);
        Self::observe().hd(j, 1.0).qd(Z, -1.0).qd(T, x)
    }
    /// K_j (h_j - Z_j) + c_j (h_j' - Z_j'), positive in compression.
    pub fn suspension_force(&self, j: usize) -> Observation {
        let (x, s) = (self.axle_position(j), self.axle(j));
        let (k, c) = (s.spring_stiffness, s.damping_coefficient);
        Self::observe()
            .h(j, k)
            .q(Z, -k)
            .q(T, k * x)
            .hd(j, c)
            .qd(Z, -c)
            .qd(T, c * x)
    }
    /// Force of interconnection spring chi_j on wheel j, positive in compression:
    /// share_j ((l_2 h_A + l_1 h_B)/(l_1 + l_2) - (Z_s + c theta)).
    pub fn interconnection_force(&self, j: usize) -> Observation {
        let ic = &self.interconnection;
        let (s1, s2) = ic.shares();
        let share = [s1, s2][j];
        let chi = s1 + s2;
        let mut o = Self::observe()
            .q(Z, -share)
            .q(T, -share * ic.hinge_position);
        if chi > 0.0 {
            // (l_2, l_1)/(l_1 + l_2) = (s1, s2)/chi
            o = o.h(FRONT, share * s1 / chi).h(REAR, share * s2 / chi);
        }
        o
    }
    /// Dynamic tire load with rigid tires: suspension plus interconnection force at the axle.
    pub fn tire_force(&self, j: usize) -> Observation {
        self.suspension_force(j)
            .plus(&self.interconnection_force(j))
    }
}

impl BeamMotion for HalfCar2Dof {
    const DOFS: usize = 2;
}

#[cfg(test)]
mod tests {
    use super::super::body::split_quarter_car_frequencies;
    use super::super::modes::BodyModes;
    use super::*;
    use crate::linear::OutputRow;
    use nalgebra::DVector;

    const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

    fn example_26_7() -> HalfCar2Dof {
        HalfCar2Dof::example_26_8()
    }

    /// Example 26.7 (Eq. 26.80 and the eigenvectors, with the errata: vectors in (Z_s, theta),
    /// 1.36 Hz mainly bounce, 1.62 Hz mainly pitch). Tolerances: half a unit of the last
    /// printed digit.
    #[test]
    fn example_26_7_coupled_modes() {
        let modes = BodyModes::of(&example_26_7().system());
        assert!((modes.bounce_frequency / TWO_PI - 1.36).abs() < 5e-3);
        assert!((modes.pitch_frequency / TWO_PI - 1.62).abs() < 5e-3);
        assert!((modes.bounce_shape.0 - 1.0).abs() < 1e-12);
        assert!((modes.bounce_shape.1 + 0.32).abs() < 5e-3);
        assert!((modes.pitch_shape.0 - 0.44).abs() < 5e-3);
        assert!((modes.pitch_shape.1 - 1.0).abs() < 1e-12);
        // Fig. 26.28a/b: the bounce node lies outside the wheelbase, the pitch node inside.
        let (a, b) = (1.064, 1.596);
        assert!(modes.bounce_node() < -b || modes.bounce_node() > a);
        assert!(modes.pitch_node() > -b && modes.pitch_node() < a);
    }

    /// The eigen-solver agrees with the closed forms Eq. 26.73 (frequencies) and the eigenvector
    /// formula below it (in (Z_A, Z_B)), turned into node positions: round-off only.
    #[test]
    fn closed_form_eq_26_73() {
        let car = example_26_7();
        let (m, ry2) = (car.body.sprung_mass, car.body.radius_of_gyration().powi(2));
        let (a, b, l) = (
            car.body.front_distance,
            car.body.rear_distance,
            car.body.wheelbase(),
        );
        let (k1, k2) = (car.front.spring_stiffness, car.rear.spring_stiffness);
        let delta = ((b * b + ry2).powi(2) * k2 * k2
            + 2.0 * k1 * k2 * ((a * b - ry2).powi(2) - ry2 * l * l)
            + (a * a + ry2).powi(2) * k1 * k1)
            .sqrt();
        let s = (b * b + ry2) * k2 + (a * a + ry2) * k1;
        let w = |sign: f64| (s + sign * delta).sqrt() / (ry2.sqrt() * (2.0 * m).sqrt());
        let (omegas, _) = car.system().undamped_modes();
        assert!((omegas[0] - w(-1.0)).abs() < 1e-10 * omegas[0]);
        assert!((omegas[1] - w(1.0)).abs() < 1e-10 * omegas[1]);
        // q_i = {Z_A/Z_B, 1}; node x (ahead of G) = Z_s/theta with Eq. 26.67
        // the eigenvector of omega_i(+/-) carries -/+ Delta
        let node = |omega_sign: f64| {
            let za = ((b * b + ry2) * k2 - (a * a + ry2) * k1 - omega_sign * delta)
                / (2.0 * k1 * (a * b - ry2));
            let (zs, theta) = ((b * za + a) / l, (1.0 - za) / l);
            zs / theta
        };
        let modes = BodyModes::of(&car.system());
        // the lower root (-Delta, 1.36 Hz) is the bounce mode (errata, Ex. 26.7)
        assert!((modes.bounce_node() - node(-1.0)).abs() < 1e-9);
        assert!((modes.pitch_node() - node(1.0)).abs() < 1e-9);
    }

    /// Decoupling limit I_d = 1 (J_y = m a b): the two split quarter-cars of Eq. 26.74, modes
    /// {Z_A, Z_B} = {0, 1} and {1, 0}: nodes at the front and rear axle.
    #[test]
    fn unit_dynamic_index_gives_two_quarter_cars() {
        let mut car = example_26_7();
        let body = car.body;
        car.body.pitch_inertia = body.sprung_mass * body.front_distance * body.rear_distance;
        assert!((car.body.dynamic_index() - 1.0).abs() < 1e-15);
        let (omegas, _) = car.system().undamped_modes();
        let (wf, wr) = split_quarter_car_frequencies(&car.body, &car.front, &car.rear);
        let l = body.wheelbase();
        let eq_26_74 = [
            (l * car.front.spring_stiffness / (body.rear_distance * body.sprung_mass)).sqrt(),
            (l * car.rear.spring_stiffness / (body.front_distance * body.sprung_mass)).sqrt(),
        ];
        assert!((wf - eq_26_74[0]).abs() < 1e-12 * wf && (wr - eq_26_74[1]).abs() < 1e-12 * wr);
        assert!((omegas[0] - wf).abs() < 1e-10 * wf, "{omegas:?} {wf}");
        assert!((omegas[1] - wr).abs() < 1e-10 * wr);
        let modes = BodyModes::of(&car.system());
        let mut nodes = [modes.bounce_node(), modes.pitch_node()];
        nodes.sort_by(f64::total_cmp);
        // front-axle mode (f = 1.33 Hz) turns about the rear attachment and vice versa
        assert!((nodes[0] + body.rear_distance).abs() < 1e-9, "{nodes:?}");
        assert!((nodes[1] - body.front_distance).abs() < 1e-9, "{nodes:?}");
    }

    /// Decoupling limit a K_1 = b K_2 (Eq. 26.75): pure heave at sqrt(l K_1/(b m_s)) and pitch
    /// about the centre of mass at sqrt(l a K_1/(r_y^2 m_s)) (Eq. 26.76); d = 0 (Eq. 26.83).
    #[test]
    fn elastic_decoupling_eq_26_76() {
        let mut car = example_26_7();
        let (a, b, l) = (
            car.body.front_distance,
            car.body.rear_distance,
            car.body.wheelbase(),
        );
        car.rear.spring_stiffness = a * car.front.spring_stiffness / b;
        let k1 = car.front.spring_stiffness;
        let (m, ry2) = (car.body.sprung_mass, car.body.radius_of_gyration().powi(2));
        let bounce = (l * k1 / (b * m)).sqrt();
        let pitch = (l * a * k1 / (ry2 * m)).sqrt();
        assert!((pitch - bounce * (a * b / ry2).sqrt()).abs() < 1e-12 * pitch);
        let modes = BodyModes::of(&car.system());
        assert!((modes.bounce_frequency - bounce).abs() < 1e-10 * bounce);
        assert!((modes.pitch_frequency - pitch).abs() < 1e-10 * pitch);
        assert!(modes.bounce_shape.1.abs() < 1e-10 && modes.pitch_shape.0.abs() < 1e-10);
        let d = super::super::body::pitch_center_distance(&car.body, &car.front, &car.rear);
        assert!(d.abs() < 1e-15);
    }

    fn interconnected() -> HalfCar2Dof {
        let mut car = example_26_7();
        car.interconnection = Interconnection {
            front_stiffness: 20e3,
            rear_stiffness: 35e3,
            front_arm: 0.9,
            rear_arm: 0.6,
            hinge_position: 0.25,
        };
        car
    }

    /// Eqs. 26.115-26.118: the energy of the chi springs, minimized over the beam angle gamma
    /// by a direct 1-D solve, equals Eq. 26.117 and is the quadratic form of the stiffness
    /// increment of Eq. 26.118. Round-off tolerances.
    #[test]
    fn interconnection_stiffness_eq_26_118() {
        let car = interconnected();
        let ic = car.interconnection;
        let (x1, x2, l1, l2, c) = (
            ic.front_stiffness,
            ic.rear_stiffness,
            ic.front_arm,
            ic.rear_arm,
            ic.hinge_position,
        );
        let chi = x1 * x2 * (l1 + l2).powi(2) / (l1 * l1 * x1 + l2 * l2 * x2);
        assert!((ic.stiffness() - chi).abs() < 1e-9 * chi);
        let mut base = car;
        base.interconnection = Interconnection::default();
        let dk = car.system().stiffness - base.system().stiffness;
        for (z, theta) in [(0.01, 0.0), (0.0, 0.02), (0.03, -0.01)] {
            let u = z + c * theta; // Eq. 26.114
            let energy = |g: f64| 0.5 * (x1 * (u - l1 * g).powi(2) + x2 * (u + l2 * g).powi(2));
            // U is quadratic in gamma: its minimum from three samples (exact for a parabola)
            let (e0, ep, em) = (energy(0.0), energy(1.0), energy(-1.0));
            let g = (em - ep) / (2.0 * (ep + em - 2.0 * e0));
            let q = DVector::from_vec(vec![z, theta]);
            let quadratic = 0.5 * (q.transpose() * &dk * &q)[(0, 0)];
            assert!((energy(g) - 0.5 * u * u * chi).abs() < 1e-12 * chi * 1e-4);
            assert!((energy(g) - quadratic).abs() < 1e-12 * chi * 1e-4);
        }
    }

    /// Limits of Eq. 26.118: one spring alone (or a beam free to turn) adds nothing; with
    /// l_1 = 0 the front spring acts at the hinge and chi = chi_1; a beam of no length is
    /// rejected.
    #[test]
    fn interconnection_limits() {
        let mut ic = interconnected().interconnection;
        ic.rear_stiffness = 0.0;
        assert_eq!(ic.stiffness(), 0.0);
        ic.rear_stiffness = 35e3;
        ic.front_arm = 0.0;
        assert!((ic.stiffness() - ic.front_stiffness).abs() < 1e-9);
        ic.rear_arm = 0.0;
        assert!(ic.validate().is_err());
        assert!(Interconnection::default().validate().is_ok());
    }

    /// Road forcing of the interconnection: static equilibrium against an explicit model with
    /// the beam angle gamma as a third coordinate and the chi springs between P, Q and the
    /// wheels at the road (rigid tires). The stiffness matrix of that energy is built here by
    /// its own differentiation; both must give the same (Z_s, theta).
    #[test]
    fn interconnection_static_road_forcing() {
        let car = interconnected();
        let ic = car.interconnection;
        let (a, b) = (car.body.front_distance, car.body.rear_distance);
        let (k1, k2) = (car.front.spring_stiffness, car.rear.spring_stiffness);
        let (x1, x2, l1, l2, c) = (
            ic.front_stiffness,
            ic.rear_stiffness,
            ic.front_arm,
            ic.rear_arm,
            ic.hinge_position,
        );
        // displacements as rows over [Z_s, theta, gamma]: Z_A, Z_B, z_P, z_Q
        let rows = [
            ([1.0, -a, 0.0], k1, 0),
            ([1.0, b, 0.0], k2, 1),
            ([1.0, c, -l1], x1, 0),
            ([1.0, c, l2], x2, 1),
        ];
        let h = [0.02, -0.015];
        let mut kk = nalgebra::DMatrix::<f64>::zeros(3, 3);
        let mut f = DVector::<f64>::zeros(3);
        for (r, k, j) in rows {
            for i in 0..3 {
                f[i] += k * r[i] * h[j];
                for l in 0..3 {
                    kk[(i, l)] += k * r[i] * r[l];
                }
            }
        }
        let explicit = kk.lu().solve(&f).unwrap();
        let system = car.system();
        let hv = DVector::from_vec(h.to_vec());
        let ours = system
            .stiffness
            .clone()
            .lu()
            .solve(&(&system.input_stiffness * hv))
            .unwrap();
        assert!((ours[0] - explicit[0]).abs() < 1e-14, "{ours} {explicit}");
        assert!((ours[1] - explicit[1]).abs() < 1e-14);
        // uniform road rise: the body follows, no static deflection anywhere
        let up = system
            .stiffness
            .clone()
            .lu()
            .solve(&(&system.input_stiffness * DVector::from_vec(vec![0.05, 0.05])))
            .unwrap();
        assert!((up[0] - 0.05).abs() < 1e-15 && up[1].abs() < 1e-15);
    }

    /// Newton's laws for the body: the tire loads sum to m_s Z_s'' and their moment
    /// (suspension forces at the axles, interconnection forces through the hinge) is J_y theta''.
    #[test]
    fn tire_loads_balance_body_inertia() {
        let car = interconnected();
        let system = car.system();
        let space = system.state_space();
        let row = |o: &Observation| OutputRow::new(&system, &space, o);
        let x = DVector::from_vec(vec![0.01, -0.02, 30.0, -40.0]);
        let (h, r) = ([0.03, -0.01], [0.7, -0.4]);
        let v = |o: &Observation| row(o).value(&x, &h, &r);
        let (a, b, c) = (
            car.body.front_distance,
            car.body.rear_distance,
            car.interconnection.hinge_position,
        );
        let total = v(&car.tire_force(0)) + v(&car.tire_force(1));
        let heave = car.body.sprung_mass * v(&HalfCar2Dof::heave_acceleration());
        assert!(
            (total - heave).abs() < 1e-9 * heave.abs(),
            "{total} {heave}"
        );
        let moment = -a * v(&car.suspension_force(0))
            + b * v(&car.suspension_force(1))
            + c * (v(&car.interconnection_force(0)) + v(&car.interconnection_force(1)));
        let pitch = car.body.pitch_inertia * v(&HalfCar2Dof::pitch_acceleration());
        assert!(
            (moment - pitch).abs() < 1e-9 * pitch.abs(),
            "{moment} {pitch}"
        );
    }
}
