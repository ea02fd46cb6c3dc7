//! Heave, pitch and the two unsprung masses with tire compliance (section 26.5.5, Eq. 26.112).
//! Coordinates q = [Z_s, theta, Z_1, Z_2]; road inputs [h_A, h_B] (front, rear).
//! docs/chapter-notes.md (Ex. 26.10): m_1, m_2 are whole-axle unsprung masses; P_i and c_pi are per
//! tire and
//! enter as 2 P_i and 2 c_pi.

use nalgebra::{dmatrix, DMatrix};

use super::body::{AxleSuspension, BeamMotion, PitchBody};
use super::modes::{HEAVE as Z, PITCH as T};
use crate::linear::{Observation, SecondOrderSystem};
use crate::models::checks::{non_negative, positive};

/// Index of the unsprung mass of axle j (0 front, 1 rear) in q.
const fn wheel(j: usize) -> usize {
    2 + j
}

/// Unsprung mass and tires of one axle.
#[derive(Clone, Copy, Debug)]
pub struct Axle {
    pub suspension: AxleSuspension,
    /// m_i \[kg\], whole axle
    pub unsprung_mass: f64,
    /// P_i [N/m], one tire
    pub tire_stiffness: f64,
    /// c_pi [N s/m], one tire
    pub tire_damping: f64,
}

impl Axle {
    pub fn validate(&self, axle: &str) -> Result<(), String> {
        self.suspension.validate(axle)?;
        // The axle named only in an error: no string formed when valid (issue 13, set-up).
        let named = |e: String| format!("{axle}.{e}");
        positive("unsprung_mass", self.unsprung_mass).map_err(named)?;
        positive("tire_stiffness", self.tire_stiffness).map_err(named)?;
        non_negative("tire_damping", self.tire_damping).map_err(named)
    }
}

#[derive(Clone, Copy, Debug)]
pub struct HalfCar4Dof {
    pub body: PitchBody,
    pub front: Axle,
    pub rear: Axle,
    /// x_seat \[m\]: seat ahead of the centre of mass (Remark 26.10)
    pub seat_position: f64,
}

impl HalfCar4Dof {
    /// Example 26.10: the car of Examples 26.7 and 26.8, m_1 = m_2 = 65 kg, P = 125 kN/m per
    /// tire, c_p = 0.
    pub fn example_26_10() -> Self {
        let rigid = super::two_dof::HalfCar2Dof::example_26_8();
        let axle = |suspension| Axle {
            suspension,
            unsprung_mass: 65.0,
            tire_stiffness: 125e3,
            tire_damping: 0.0,
        };
        HalfCar4Dof {
            body: rigid.body,
            front: axle(rigid.front),
            rear: axle(rigid.rear),
            seat_position: 0.0,
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        self.body.validate()?;
        self.front.validate("front")?;
        self.rear.validate("rear")?;
        if self.seat_position.is_finite() {
            Ok(())
        } else {
            Err("seat.position must be finite".into())
        }
    }

    fn axle(&self, j: usize) -> Axle {
        [self.front, self.rear][j]
    }

    /// Longitudinal position of axle `j` ahead of the centre of mass.
    fn axle_position(&self, j: usize) -> f64 {
        [self.body.front_distance, -self.body.rear_distance][j]
    }

    /// The 4x4 matrix of Eq. 26.112 for per-axle suspension values s_j and tire values t_j.
    fn assemble(&self, s: [f64; 2], t: [f64; 2]) -> DMatrix<f64> {
        let (a, b) = (self.body.front_distance, self.body.rear_distance);
        dmatrix![
            s[0] + s[1], -a * s[0] + b * s[1], -s[0], -s[1];
            -a * s[0] + b * s[1], a * a * s[0] + b * b * s[1], a * s[0], -b * s[1];
            -s[0], a * s[0], s[0] + t[0], 0.0;
            -s[1], -b * s[1], 0.0, s[1] + t[1]
        ]
    }

    /// Eq. 26.112 (errata: 2 P_i, 2 c_pi per axle).
    pub fn system(&self) -> SecondOrderSystem {
        let (f, r) = (self.front, self.rear);
        let k = [f.suspension.spring_stiffness, r.suspension.spring_stiffness];
        let c = [
            f.suspension.damping_coefficient,
            r.suspension.damping_coefficient,
        ];
        let p = [2.0 * f.tire_stiffness, 2.0 * r.tire_stiffness];
        let cp = [2.0 * f.tire_damping, 2.0 * r.tire_damping];
        let column = |v: [f64; 2]| dmatrix![0.0, 0.0; 0.0, 0.0; v[0], 0.0; 0.0, v[1]];
        SecondOrderSystem {
            mass: DMatrix::from_diagonal(&nalgebra::dvector![
                self.body.sprung_mass,
                self.body.pitch_inertia,
                f.unsprung_mass,
                r.unsprung_mass
            ]),
            damping: self.assemble(c, cp),
            stiffness: self.assemble(k, p),
            input_stiffness: column(p),
            input_damping: column(cp),
        }
    }

    pub fn wheel_acceleration(j: usize) -> Observation {
        Self::observe().qdd(wheel(j), 1.0)
    }
    /// Z_j - (Z_s - x_j theta): suspension deflection, positive in compression.
    pub fn suspension_deflection(&self, j: usize) -> Observation {
        let x = self.axle_position(j);
        Self::observe().q(wheel(j), 1.0).q(Z, -1.0).q(T, x)
    }
    pub fn suspension_deflection_rate(&self, j: usize) -> Observation {
        let x = self.axle_position(j);
        Self::observe().qd(wheel(j), 1.0).qd(Z, -1.0).qd(T, x)
    }
    /// K_j deflection + c_j deflection rate, positive in compression.
    pub fn suspension_force(&self, j: usize) -> Observation {
        let (x, s) = (self.axle_position(j), self.axle(j).suspension);
        let (k, c) = (s.spring_stiffness, s.damping_coefficient);
        let w = wheel(j);
        Self::observe()
            .q(w, k)
            .q(Z, -k)
            .q(T, k * x)
            .qd(w, c)
            .qd(Z, -c)
            .qd(T, c * x)
    }
    /// h_j - Z_j: tire deflection, positive in compression.
    pub fn tire_deflection(&self, j: usize) -> Observation {
        Self::observe().h(j, 1.0).q(wheel(j), -1.0)
    }
    /// 2 P_j (h_j - Z_j) + 2 c_pj (h_j' - Z_j'): dynamic load of the axle's two tires.
    pub fn tire_force(&self, j: usize) -> Observation {
        let axle = self.axle(j);
        let (p, cp) = (2.0 * axle.tire_stiffness, 2.0 * axle.tire_damping);
        let w = wheel(j);
        Self::observe().h(j, p).q(w, -p).hd(j, cp).qd(w, -cp)
    }

    /// Wheel-hop frequencies [rad/s], (front, rear): of the two upper modes, the one with the
    /// larger front unsprung kinetic energy m_1 Z_1^2 is the front one.
    pub fn wheel_hop_frequencies(&self) -> (f64, f64) {
        let (omegas, shapes) = self.system().undamped_modes();
        self.wheel_hop_frequencies_from(&omegas, &shapes)
    }

    /// As [`Self::wheel_hop_frequencies`], from `self.system().undamped_modes()` already formed.
    pub fn wheel_hop_frequencies_from(&self, omegas: &[f64], shapes: &DMatrix<f64>) -> (f64, f64) {
        let energy =
            |j: usize, k: usize| self.axle(j).unsprung_mass * shapes[(wheel(j), k)].powi(2);
        // front share of mode 2 >= front share of mode 3, cross-multiplied
        let front_first = energy(0, 2) * energy(1, 3) >= energy(0, 3) * energy(1, 2);
        if front_first {
            (omegas[2], omegas[3])
        } else {
            (omegas[3], omegas[2])
        }
    }
}

impl BeamMotion for HalfCar4Dof {
    const DOFS: usize = 4;
}

#[cfg(test)]
mod tests {
    use super::super::modes::BodyModes;
    use super::super::two_dof::HalfCar2Dof;
    use super::*;
    use crate::linear::OutputRow;
    use nalgebra::DVector;

    const TWO_PI: f64 = 2.0 * std::f64::consts::PI;

    /// Example 26.10 (errata: 65 kg per axle, 2P per axle): 1.25, 1.51, 10.61, 10.74 Hz.
    /// Tolerance: half a unit of the last printed digit.
    #[test]
    fn example_26_10_natural_frequencies() {
        let car = HalfCar4Dof::example_26_10();
        let f = car.system().natural_frequencies_hz();
        for (got, printed) in f.iter().zip([1.25, 1.51, 10.61, 10.74]) {
            assert!((got - printed).abs() < 5e-3, "{f:?}");
        }
        let modes = BodyModes::of(&car.system());
        assert!((modes.bounce_frequency / TWO_PI - 1.25).abs() < 5e-3);
        assert!((modes.pitch_frequency / TWO_PI - 1.51).abs() < 5e-3);
        // the rear axle (K_2 + 2P = 288 kN/m) hops lower than the front (295 kN/m)
        let (front, rear) = car.wheel_hop_frequencies();
        assert!((front / TWO_PI - 10.74).abs() < 5e-3 && (rear / TWO_PI - 10.61).abs() < 5e-3);
    }

    /// Rigid-tire limit: with P -> infinity and m_i -> 0 the body modes tend to those of
    /// Eq. 26.66 (Example 26.7). P = 1e9 N/m, m_i = 1e-3 kg: the springs in series with the
    /// tires are softer by K/(2P) ~ 2.3e-5, frequencies by half that; the eigen-solver loses
    /// ~1e-16 * (w_hop/w_body)^2 ~ 1e-6. Tolerance 5e-5.
    #[test]
    fn rigid_tire_limit_is_eq_26_66() {
        let mut car = HalfCar4Dof::example_26_10();
        for axle in [&mut car.front, &mut car.rear] {
            axle.tire_stiffness = 1e9;
            axle.unsprung_mass = 1e-3;
        }
        let four = BodyModes::of(&car.system());
        let two = BodyModes::of(&HalfCar2Dof::example_26_8().system());
        assert!((four.bounce_frequency / two.bounce_frequency - 1.0).abs() < 5e-5);
        assert!((four.pitch_frequency / two.pitch_frequency - 1.0).abs() < 5e-5);
        assert!((four.bounce_node() / two.bounce_node() - 1.0).abs() < 5e-5);
    }

    /// Newton's laws for the whole half-car: the tire loads sum to
    /// m_s Z_s'' + m_1 Z_1'' + m_2 Z_2''; on the body alone, the suspension forces sum to
    /// m_s Z_s'' and their moment is J_y theta''.
    #[test]
    fn loads_balance_inertia() {
        let mut car = HalfCar4Dof::example_26_10();
        car.front.tire_damping = 150.0;
        car.rear.tire_damping = 90.0;
        let system = car.system();
        let space = system.state_space();
        let x = DVector::from_vec(vec![0.01, -0.02, 0.004, 0.003, 30.0, -40.0, 0.2, -0.1]);
        let (h, r) = ([0.03, -0.01], [0.7, -0.4]);
        let v = |o: &Observation| OutputRow::new(&system, &space, o).value(&x, &h, &r);
        let (ms, j) = (car.body.sprung_mass, car.body.pitch_inertia);
        let body = ms * v(&HalfCar4Dof::heave_acceleration());
        let wheels = car.front.unsprung_mass * v(&HalfCar4Dof::wheel_acceleration(0))
            + car.rear.unsprung_mass * v(&HalfCar4Dof::wheel_acceleration(1));
        let tires = v(&car.tire_force(0)) + v(&car.tire_force(1));
        assert!((tires - body - wheels).abs() < 1e-9 * tires.abs().max(body.abs()));
        let suspension = v(&car.suspension_force(0)) + v(&car.suspension_force(1));
        assert!((suspension - body).abs() < 1e-9 * body.abs());
        let (a, b) = (car.body.front_distance, car.body.rear_distance);
        let moment = -a * v(&car.suspension_force(0)) + b * v(&car.suspension_force(1));
        let pitch = j * v(&HalfCar4Dof::pitch_acceleration());
        assert!((moment - pitch).abs() < 1e-9 * pitch.abs());
    }
}
