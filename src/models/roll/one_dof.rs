//! Roll with one degree of freedom (section 26.6.1, Eq. 26.119), nonlinear in the overturning
//! moment m_s g h_G sin(phi):
//!
//!   J_x phi'' + (G1 + G2) phi' + (chi1 + chi2) phi - m_s g h_G sin(phi)
//!       = G1 alpha1' + G2 alpha2' + chi1 alpha1 + chi2 alpha2.
//!
//! State x = [phi, p] with p = J_x phi' - G1 alpha1 - G2 alpha2 (the damping of the road input
//! integrated, as in `linear::second_order`):
//!
//!   phi' = (p + G1 alpha1 + G2 alpha2) / J_x,
//!   p'   = -(G1 + G2) phi' - (chi1 + chi2) phi + m_s g h_G sin(phi) + chi1 alpha1 + chi2 alpha2,
//!
//! so the road rates do not enter the derivatives and a road that jumps moves phi' by
//! G_i d(alpha_i) / J_x, the impulse of the dampers, with p continuous.

use super::axle::AxleRoll;
use super::passenger::Passenger;
use crate::integrate::{OdeModel, Road, SemiLinear};
use crate::models::checks::{hz, positive};

/// Largest magnitude of a parameter, jet entry or road value for which
/// [`Roll1Dof::outputs_bounded`] (and Roll3Dof's) vouch.
pub const OUTPUT_BOUND: f64 = 1e60;

pub const FRONT: usize = 0;
pub const REAR: usize = 1;

#[derive(Clone, Copy, Debug)]
pub struct Roll1Dof {
    /// m_s \[kg\]
    pub sprung_mass: f64,
    /// J_x: roll moment of inertia of the sprung mass about the roll axis [kg m^2]
    pub roll_inertia: f64,
    /// h_G: height of the centre of mass above the roll axis \[m\]
    pub cg_height: f64,
    /// g [m/s^2]
    pub gravity: f64,
    pub axles: [AxleRoll; 2],
    pub passenger: Passenger,
}

/// The outputs of the roll models.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RollOutput {
    Roll,
    RollRate,
    RollAcceleration,
    /// chi_i (phi - alpha_i) + G_i (phi' - alpha_i'), the roll moment of suspension i.
    SuspensionMoment(usize),
    /// d_i (phi - alpha_i), the deflection of suspension i at its spring offset (positive on
    /// the side a positive relative roll compresses).
    SuspensionDeflection(usize),
    PassengerLateral,
    PassengerVertical,
    PassengerLateralSpecificForce,
}

impl Roll1Dof {
    /// Example 26.11 (h_G = 0.50 m above the roll axis, errata), no anti-roll bar.
    pub fn example_26_11() -> Self {
        let axle = |k, c| AxleRoll {
            axle_stiffness: k,
            axle_damping: c,
            spring_offset: 0.5,
            anti_roll_bar_stiffness: 0.0,
        };
        Roll1Dof {
            sprung_mass: 1080.0,
            roll_inertia: 388.8,
            cg_height: 0.5,
            gravity: 9.81,
            axles: [axle(45e3, 3820.0), axle(38e3, 2865.0)],
            passenger: Passenger {
                height: 0.5,
                offset: 0.0,
            },
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        positive("sprung_mass", self.sprung_mass)?;
        positive("roll_inertia", self.roll_inertia)?;
        crate::models::checks::non_negative("cg_height", self.cg_height)?;
        positive("gravity", self.gravity)?;
        self.axles[FRONT].validate("front")?;
        self.axles[REAR].validate("rear")?;
        let margin = self.stability_margin();
        if margin <= 0.0 {
            return Err(format!(
                "stability margin chi1 + chi2 - m_s g h_G = {margin} N m/rad is not positive \
                 (Eq. 26.120): the roll stiffness cannot hold the overturning moment; lower \
                 cg_height or raise the roll stiffness"
            ));
        }
        Ok(())
    }

    /// chi1 + chi2.
    pub fn roll_stiffness(&self) -> f64 {
        self.axles.iter().map(AxleRoll::roll_stiffness).sum()
    }

    /// G1 + G2.
    pub fn roll_damping(&self) -> f64 {
        self.axles.iter().map(AxleRoll::roll_damping).sum()
    }

    /// m_s g h_G: the overturning stiffness.
    pub fn overturning_stiffness(&self) -> f64 {
        self.sprung_mass * self.gravity * self.cg_height
    }

    /// chi1 + chi2 - m_s g h_G.
    pub fn stability_margin(&self) -> f64 {
        self.roll_stiffness() - self.overturning_stiffness()
    }

    /// Eq. 26.120 \[Hz\]; `with_gravity` false drops m_s g h_G.
    pub fn roll_frequency(&self, with_gravity: bool) -> f64 {
        hz((self.effective_stiffness(with_gravity) / self.roll_inertia).sqrt())
    }

    /// Eq. 26.121.
    pub fn optimum_roll_damping(&self, with_gravity: bool) -> f64 {
        (self.roll_inertia * self.effective_stiffness(with_gravity) / 2.0).sqrt()
    }

    fn effective_stiffness(&self, with_gravity: bool) -> f64 {
        if with_gravity {
            self.stability_margin()
        } else {
            self.roll_stiffness()
        }
    }

    /// phi / alpha_t on a uniform transverse slope (Eq. 26.122).
    pub fn roll_gain_on_slope(&self) -> f64 {
        self.roll_stiffness() / self.stability_margin()
    }

    /// The state [phi, p] for roll angle, roll rate and road slopes.
    pub fn state_from(&self, phi: f64, phi_dot: f64, alpha: [f64; 2]) -> [f64; 2] {
        let g = self.axles.map(|a| a.roll_damping());
        [
            phi,
            self.roll_inertia * phi_dot - g[0] * alpha[0] - g[1] * alpha[1],
        ]
    }

    /// [phi, phi', ..., phi''''] along the trajectory, the road on its lines (alpha'' = 0).
    pub fn jet(&self, x: &[f64], road: &Road) -> [f64; 5] {
        self.jet_to(x, road, 5)
    }

    /// The first `len` entries of [`Self::jet`] (the others 0): an output read computes no
    /// more derivatives than it needs.
    fn jet_to(&self, x: &[f64], road: &Road, len: usize) -> [f64; 5] {
        let (j, mgh) = (self.roll_inertia, self.overturning_stiffness());
        let (chi, gam) = (self.roll_stiffness(), self.roll_damping());
        let (a, r) = (road.value, road.slope);
        let (c1, c2) = (
            self.axles[FRONT].roll_stiffness(),
            self.axles[REAR].roll_stiffness(),
        );
        let (g1, g2) = (
            self.axles[FRONT].roll_damping(),
            self.axles[REAR].roll_damping(),
        );
        let phi = x[0];
        let mut jet = [phi, 0.0, 0.0, 0.0, 0.0];
        if len <= 1 {
            return jet;
        }
        let d1 = (x[1] + g1 * a[0] + g2 * a[1]) / j;
        jet[1] = d1;
        if len <= 2 {
            return jet;
        }
        let (s, c) = phi.sin_cos();
        let d2 =
            (-gam * d1 - chi * phi + mgh * s + g1 * r[0] + g2 * r[1] + c1 * a[0] + c2 * a[1]) / j;
        let d3 = (-gam * d2 - chi * d1 + mgh * c * d1 + c1 * r[0] + c2 * r[1]) / j;
        let d4 = (-gam * d3 - chi * d2 + mgh * (c * d2 - s * d1 * d1)) / j;
        jet[2..].copy_from_slice(&[d2, d3, d4]);
        jet
    }

    /// Whether every output (`RollOutput`, no derivative) is certainly finite, without the
    /// sine: with the parameters (and 1/J_x), the state, the road and phi' at most
    /// [`OUTPUT_BOUND`] = 1e60 in magnitude, phi'' (seven such products over J_x) stays below
    /// 1e182 and every output (a few products of a parameter with phi, phi', phi'', phi'^2 or
    /// a road value) below 1e243.
    pub fn outputs_bounded(&self, x: &[f64], road: &Road) -> bool {
        self.parameters_bounded() && self.state_bounded(x, road)
    }

    /// The parameters' part of [`Self::outputs_bounded`] (fixed for a model: an FMU checks it
    /// once).
    pub fn parameters_bounded(&self) -> bool {
        [
            self.axles[FRONT].roll_stiffness(),
            self.axles[REAR].roll_stiffness(),
            self.axles[FRONT].roll_damping(),
            self.axles[REAR].roll_damping(),
            self.overturning_stiffness(),
            1.0 / self.roll_inertia,
            self.passenger.height,
            self.passenger.offset,
            self.gravity,
        ]
        .iter()
        .all(|v| v.abs() <= OUTPUT_BOUND)
    }

    /// The state's and road's part of [`Self::outputs_bounded`] (the state, the road and
    /// phi'), without a branch per value.
    #[inline]
    pub fn state_bounded(&self, x: &[f64], road: &Road) -> bool {
        let rate = self.jet_to(x, road, 2)[1];
        x.iter()
            .chain(road.value)
            .chain(road.slope)
            .chain([&rate])
            .fold(true, |bounded, v| bounded & (v.abs() <= OUTPUT_BOUND))
    }

    /// k-th derivative (k <= 2) of output `o`.
    fn output_jet(&self, o: RollOutput, k: usize, x: &[f64], road: &Road) -> f64 {
        let len = k + match o {
            RollOutput::Roll => 1,
            RollOutput::RollRate | RollOutput::SuspensionMoment(_) => 2,
            _ => 3,
        };
        let jet = self.jet_to(x, road, len);
        match o {
            RollOutput::Roll => jet[k],
            RollOutput::RollRate => jet[k + 1],
            RollOutput::RollAcceleration => jet[k + 2],
            RollOutput::SuspensionMoment(i) => {
                let alpha = [road.value[i], road.slope[i], 0.0, 0.0];
                let axle = &self.axles[i];
                axle.roll_stiffness() * (jet[k] - alpha[k])
                    + axle.roll_damping() * (jet[k + 1] - alpha[k + 1])
            }
            RollOutput::SuspensionDeflection(i) => {
                let alpha = [road.value[i], road.slope[i], 0.0];
                self.axles[i].spring_offset * (jet[k] - alpha[k])
            }
            RollOutput::PassengerLateral => self.passenger.lateral_acceleration(&jet, k),
            RollOutput::PassengerVertical => self.passenger.vertical_acceleration(&jet, k),
            RollOutput::PassengerLateralSpecificForce => {
                self.passenger.lateral_specific_force(&jet, k, self.gravity)
            }
        }
    }
}

impl OdeModel for Roll1Dof {
    type Output = RollOutput;

    fn dimension(&self) -> usize {
        2
    }

    /// 0.01 rad and the momentum of 0.01 rad/s.
    fn nominal(&self) -> Vec<f64> {
        vec![0.01, 0.01 * self.roll_inertia]
    }

    /// The linear part and the remainder of `split` (one statement of Eq. 26.119).
    fn derivatives(&self, _t: f64, x: &[f64], road: &Road, dx: &mut [f64]) {
        self.linear_derivatives(x, road.value, dx);
        let mut n = [0.0];
        self.remainder(x, &mut n);
        dx[1] += n[0];
    }

    fn output(&self, o: RollOutput, _t: f64, x: &[f64], road: &Road) -> f64 {
        self.output_jet(o, 0, x, road)
    }

    fn output_derivative(
        &self,
        o: RollOutput,
        order: u32,
        _t: f64,
        x: &[f64],
        road: &Road,
    ) -> Option<f64> {
        (order <= 2).then(|| self.output_jet(o, order as usize, x, road))
    }
}

#[cfg(test)]
#[path = "one_dof_tests.rs"]
mod tests;
