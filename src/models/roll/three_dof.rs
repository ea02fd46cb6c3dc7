//! Roll with three degrees of freedom (section 26.6.2, Eq. 26.127): body roll phi and the roll
//! phi_1, phi_2 of the two unsprung masses about the roll axis, tires as torsional springs
//! chi_pi and dampers G_pi to the road slopes alpha_i.
//!
//! With J_x1, J_x2 > 0 this is a [`SecondOrderSystem`] (exact stepping). With an unsprung
//! inertia of zero the mass matrix is singular and that coordinate obeys a first-order
//! equation (with G_pi = 0 too, Eq. 26.128). [`Roll3Dof`] then implements [`OdeModel`] in the
//! states x = [phi, p_s, theta_1, p_1, theta_2, p_2] with the damping terms integrated:
//!
//!   p_s = J_x phi' + (G1 + G2) phi - G1 phi_1 - G2 phi_2,
//!   p_s' = -(chi1 + chi2 - m_s g h_G) phi + chi1 phi_1 + chi2 phi_2,
//!   p_i = J_xi phi_i' + (G_i + G_pi) phi_i - G_i phi - G_pi alpha_i,
//!   p_i' = chi_i phi - (chi_i + chi_pi) phi_i + chi_pi alpha_i,
//!
//! (rows of Eq. 26.127 integrated once). For J_xi > 0, theta_i = phi_i is a state; for J_xi = 0
//! phi_i = (p_i + G_i phi + G_pi alpha_i) / (G_i + G_pi) is algebraic (theta_i is then unused
//! and stays constant), which needs G_i + G_pi > 0. No road rate enters the derivatives, so road
//! jumps are exact (a massless axle jumps by G_pi d(alpha_i) / (G_i + G_pi)).

use nalgebra::{dmatrix, DMatrix};

use super::axle::{AxleRoll, TireRoll};
use super::one_dof::{Roll1Dof, FRONT, OUTPUT_BOUND, REAR};
use super::passenger::Passenger;
use crate::integrate::{OdeModel, Road};
use crate::linear::{Observation, SecondOrderSystem};
use crate::models::checks::hz;

#[derive(Clone, Copy, Debug)]
pub struct Roll3Dof {
    /// Body, suspensions and passenger as in the 1-DOF model.
    pub body: Roll1Dof,
    pub tires: [TireRoll; 2],
}

/// Outputs of the 3-DOF model (linear, Eq. 26.127; passenger accelerations linearised).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Roll3DofOutput {
    Roll,
    RollRate,
    RollAcceleration,
    WheelRoll(usize),
    WheelRollRate(usize),
    /// chi_i (phi - phi_i) + G_i (phi' - phi_i')
    SuspensionMoment(usize),
    /// chi_pi (phi_i - alpha_i) + G_pi (phi_i' - alpha_i')
    TireMoment(usize),
    /// d_i (phi - phi_i), the deflection of suspension i at its spring offset (positive on the
    /// side a positive relative roll compresses).
    SuspensionDeflection(usize),
    /// -h phi''
    PassengerLateral,
    /// y phi''
    PassengerVertical,
    /// -h phi'' + g phi
    PassengerLateralSpecificForce,
}

/// Everything of one instant: angles and rates of body and unsprung masses.
struct Kinematics {
    phi: [f64; 3],
    rate: [f64; 3],
    acceleration: f64,
}

impl Roll3Dof {
    /// Example 26.12: Example 26.11 with tires of 125 kN/m on a 1.48 m track, unsprung inertia
    /// and tire damping neglected (Eq. 26.128).
    pub fn example_26_12() -> Self {
        let tire = TireRoll {
            tire_stiffness: 125e3,
            tire_damping: 0.0,
            track: 1.48,
            unsprung_roll_inertia: 0.0,
        };
        Roll3Dof {
            body: Roll1Dof::example_26_11(),
            tires: [tire, tire],
        }
    }

    fn axles(&self) -> &[AxleRoll; 2] {
        &self.body.axles
    }

    pub fn validate(&self) -> Result<(), String> {
        self.body.validate()?;
        for (i, name) in [(FRONT, "front"), (REAR, "rear")] {
            self.tires[i].validate(name)?;
            let g = self.axles()[i].roll_damping() + self.tires[i].roll_damping();
            if self.tires[i].unsprung_roll_inertia == 0.0 && g <= 0.0 {
                return Err(format!(
                    "{name}.unsprung_roll_inertia = 0 needs {name}.axle_damping or \
                     {name}.tire_damping > 0 (the massless axle follows a first-order \
                     equation, Eq. 26.128)"
                ));
            }
        }
        let margin = self.stability_margin_with_tires();
        if margin <= 0.0 {
            return Err(format!(
                "stability margin with the tires in series, sum chi_i chi_pi / (chi_i + chi_pi) \
                 - m_s g h_G = {margin} N m/rad, is not positive: lower cg_height or stiffen"
            ));
        }
        Ok(())
    }

    /// Whether Eq. 26.127 has a positive definite mass matrix (both unsprung inertias > 0).
    pub fn has_unsprung_inertia(&self) -> bool {
        self.tires.iter().all(|t| t.unsprung_roll_inertia > 0.0)
    }

    /// chi_i chi_pi / (chi_i + chi_pi): suspension and tire in series.
    fn series_stiffness(&self, i: usize) -> f64 {
        let (c, p) = (
            self.axles()[i].roll_stiffness(),
            self.tires[i].roll_stiffness(),
        );
        c * p / (c + p)
    }

    /// Static stiffness of the body on suspensions and tires minus m_s g h_G.
    pub fn stability_margin_with_tires(&self) -> f64 {
        self.series_stiffness(FRONT) + self.series_stiffness(REAR)
            - self.body.overturning_stiffness()
    }

    /// phi / alpha_t on a uniform slope: the static solution of Eq. 26.127 (Eq. 26.122 with
    /// the series stiffnesses).
    pub fn roll_gain_on_slope(&self) -> f64 {
        let s = self.series_stiffness(FRONT) + self.series_stiffness(REAR);
        s / (s - self.body.overturning_stiffness())
    }

    /// Body roll frequency with the tires in series and the unsprung inertia neglected \[Hz\].
    pub fn roll_frequency_with_tires(&self) -> f64 {
        hz((self.stability_margin_with_tires() / self.body.roll_inertia).sqrt())
    }

    /// Eq. 26.127 (needs both unsprung inertias > 0 to be a valid system).
    pub fn system(&self) -> SecondOrderSystem {
        let [c1, c2] = self.axles().map(|a| a.roll_stiffness());
        let [g1, g2] = self.axles().map(|a| a.roll_damping());
        let [p1, p2] = self.tires.map(|t| t.roll_stiffness());
        let [gp1, gp2] = self.tires.map(|t| t.roll_damping());
        let [j1, j2] = self.tires.map(|t| t.unsprung_roll_inertia);
        let mgh = self.body.overturning_stiffness();
        SecondOrderSystem {
            mass: DMatrix::from_diagonal(&nalgebra::dvector![self.body.roll_inertia, j1, j2]),
            damping: dmatrix![g1 + g2, -g1, -g2; -g1, g1 + gp1, 0.0; -g2, 0.0, g2 + gp2],
            stiffness: dmatrix![c1 + c2 - mgh, -c1, -c2; -c1, c1 + p1, 0.0; -c2, 0.0, c2 + p2],
            input_stiffness: dmatrix![0.0, 0.0; p1, 0.0; 0.0, p2],
            input_damping: dmatrix![0.0, 0.0; gp1, 0.0; 0.0, gp2],
        }
    }

    /// Output `o` as a linear observation of Eq. 26.127 (q = [phi, phi_1, phi_2]).
    pub fn observation(&self, o: Roll3DofOutput) -> Observation {
        let z = Observation::zero(3, 2);
        let Passenger { height, offset } = self.body.passenger;
        match o {
            Roll3DofOutput::Roll => z.q(0, 1.0),
            Roll3DofOutput::RollRate => z.qd(0, 1.0),
            Roll3DofOutput::RollAcceleration => z.qdd(0, 1.0),
            Roll3DofOutput::WheelRoll(i) => z.q(1 + i, 1.0),
            Roll3DofOutput::WheelRollRate(i) => z.qd(1 + i, 1.0),
            Roll3DofOutput::SuspensionMoment(i) => {
                let (c, g) = (
                    self.axles()[i].roll_stiffness(),
                    self.axles()[i].roll_damping(),
                );
                z.q(0, c).q(1 + i, -c).qd(0, g).qd(1 + i, -g)
            }
            Roll3DofOutput::TireMoment(i) => {
                let (c, g) = (self.tires[i].roll_stiffness(), self.tires[i].roll_damping());
                z.q(1 + i, c).h(i, -c).qd(1 + i, g).hd(i, -g)
            }
            Roll3DofOutput::SuspensionDeflection(i) => {
                let d = self.axles()[i].spring_offset;
                z.q(0, d).q(1 + i, -d)
            }
            Roll3DofOutput::PassengerLateral => z.qdd(0, -height),
            Roll3DofOutput::PassengerVertical => z.qdd(0, offset),
            Roll3DofOutput::PassengerLateralSpecificForce => {
                z.qdd(0, -height).q(0, self.body.gravity)
            }
        }
    }

    /// The first-order state (module documentation) for given angles, rates and road slopes.
    pub fn state_from(&self, phi: [f64; 3], rate: [f64; 3], alpha: [f64; 2]) -> Vec<f64> {
        let [g1, g2] = self.axles().map(|a| a.roll_damping());
        let j = self.body.roll_inertia;
        let mut x = vec![
            phi[0],
            j * rate[0] + (g1 + g2) * phi[0] - g1 * phi[1] - g2 * phi[2],
        ];
        for i in 0..2 {
            let (t, g) = (&self.tires[i], self.axles()[i].roll_damping());
            let gp = t.roll_damping();
            let p = t.unsprung_roll_inertia * rate[1 + i] + (g + gp) * phi[1 + i]
                - g * phi[0]
                - gp * alpha[i];
            x.extend([phi[1 + i], p]);
        }
        x
    }

    /// Whether every output is certainly finite: each is a sum of at most four products of a
    /// parameter with an angle, rate, acceleration or road value, all at most
    /// [`OUTPUT_BOUND`] in magnitude.
    pub fn outputs_bounded(&self, x: &[f64], road: &Road) -> bool {
        self.parameters_bounded() && self.state_bounded(x, road)
    }

    /// The parameters' part of [`Self::outputs_bounded`] (fixed for a model: an FMU checks it
    /// once).
    pub fn parameters_bounded(&self) -> bool {
        let body = &self.body;
        let axle = |i: usize| {
            [
                self.axles()[i].roll_stiffness(),
                self.axles()[i].roll_damping(),
            ]
        };
        let tire = |i: usize| [self.tires[i].roll_stiffness(), self.tires[i].roll_damping()];
        let parameters = [body.passenger.height, body.passenger.offset, body.gravity];
        parameters
            .iter()
            .chain(&axle(FRONT))
            .chain(&axle(REAR))
            .chain(&tire(FRONT))
            .chain(&tire(REAR))
            .all(|v| v.abs() <= OUTPUT_BOUND)
    }

    /// The part of [`Self::outputs_bounded`] that moves: angles, rates, body acceleration and
    /// road, without a branch per value.
    #[inline]
    pub fn state_bounded(&self, x: &[f64], road: &Road) -> bool {
        let k = self.kinematics(x, road);
        k.phi
            .iter()
            .chain(&k.rate)
            .chain(&[k.acceleration])
            .chain(road.value)
            .chain(road.slope)
            .fold(true, |bounded, v| bounded & (v.abs() <= OUTPUT_BOUND))
    }

    /// Angles, rates and body acceleration from the first-order state.
    fn kinematics(&self, x: &[f64], road: &Road) -> Kinematics {
        let (a, r) = (road.value, road.slope);
        let [c1, c2] = self.axles().map(|a| a.roll_stiffness());
        let g = self.axles().map(|a| a.roll_damping());
        let j = self.body.roll_inertia;
        let mut phi = [x[0], 0.0, 0.0];
        for i in 0..2 {
            let t = &self.tires[i];
            phi[1 + i] = if t.unsprung_roll_inertia > 0.0 {
                x[2 + 2 * i]
            } else {
                (x[3 + 2 * i] + g[i] * x[0] + t.roll_damping() * a[i]) / (g[i] + t.roll_damping())
            };
        }
        let mut rate = [0.0; 3];
        rate[0] = (x[1] - (g[0] + g[1]) * phi[0] + g[0] * phi[1] + g[1] * phi[2]) / j;
        let ps_dot =
            -(c1 + c2 - self.body.overturning_stiffness()) * phi[0] + c1 * phi[1] + c2 * phi[2];
        for i in 0..2 {
            let t = &self.tires[i];
            let (c, gp, p) = (
                self.axles()[i].roll_stiffness(),
                t.roll_damping(),
                t.roll_stiffness(),
            );
            rate[1 + i] = if t.unsprung_roll_inertia > 0.0 {
                (x[3 + 2 * i] - (g[i] + gp) * phi[1 + i] + g[i] * phi[0] + gp * a[i])
                    / t.unsprung_roll_inertia
            } else {
                let pi_dot = c * phi[0] - (c + p) * phi[1 + i] + p * a[i];
                (pi_dot + g[i] * rate[0] + gp * r[i]) / (g[i] + gp)
            };
        }
        let acceleration = (ps_dot - (g[0] + g[1]) * rate[0] + g[0] * rate[1] + g[1] * rate[2]) / j;
        Kinematics {
            phi,
            rate,
            acceleration,
        }
    }
}

impl OdeModel for Roll3Dof {
    type Output = Roll3DofOutput;

    fn dimension(&self) -> usize {
        6
    }

    fn nominal(&self) -> Vec<f64> {
        let j = self.body.roll_inertia;
        vec![0.01, 0.01 * j, 0.01, 0.01 * j, 0.01, 0.01 * j]
    }

    fn derivatives(&self, _t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        let k = self.kinematics(x, road);
        let [c1, c2] = self.axles().map(|a| a.roll_stiffness());
        dx[0] = k.rate[0];
        dx[1] = -(c1 + c2 - self.body.overturning_stiffness()) * k.phi[0]
            + c1 * k.phi[1]
            + c2 * k.phi[2];
        for i in 0..2 {
            let (c, p) = (
                self.axles()[i].roll_stiffness(),
                self.tires[i].roll_stiffness(),
            );
            let massive = self.tires[i].unsprung_roll_inertia > 0.0;
            dx[2 + 2 * i] = if massive { k.rate[1 + i] } else { 0.0 };
            dx[3 + 2 * i] = c * k.phi[0] - (c + p) * k.phi[1 + i] + p * road.value[i];
        }
    }

    fn output(&self, o: Roll3DofOutput, _t: f64, x: &[f64], road: &Road) -> f64 {
        let k = self.kinematics(x, road);
        let Passenger { height, offset } = self.body.passenger;
        match o {
            Roll3DofOutput::Roll => k.phi[0],
            Roll3DofOutput::RollRate => k.rate[0],
            Roll3DofOutput::RollAcceleration => k.acceleration,
            Roll3DofOutput::WheelRoll(i) => k.phi[1 + i],
            Roll3DofOutput::WheelRollRate(i) => k.rate[1 + i],
            Roll3DofOutput::SuspensionMoment(i) => {
                let a = &self.axles()[i];
                a.roll_stiffness() * (k.phi[0] - k.phi[1 + i])
                    + a.roll_damping() * (k.rate[0] - k.rate[1 + i])
            }
            Roll3DofOutput::TireMoment(i) => {
                let t = &self.tires[i];
                t.roll_stiffness() * (k.phi[1 + i] - road.value[i])
                    + t.roll_damping() * (k.rate[1 + i] - road.slope[i])
            }
            Roll3DofOutput::SuspensionDeflection(i) => {
                self.axles()[i].spring_offset * (k.phi[0] - k.phi[1 + i])
            }
            Roll3DofOutput::PassengerLateral => -height * k.acceleration,
            Roll3DofOutput::PassengerVertical => offset * k.acceleration,
            Roll3DofOutput::PassengerLateralSpecificForce => {
                -height * k.acceleration + self.body.gravity * k.phi[0]
            }
        }
    }
}

#[cfg(test)]
#[path = "three_dof_tests.rs"]
mod tests;
