//! The sprung body of the half-car (section 26.5.1) and one axle's suspension.

use super::modes::{HEAVE, PITCH};
use crate::linear::Observation;
use crate::models::checks::{non_negative, positive};

/// Rigid sprung mass pitching about its centre of mass.
#[derive(Clone, Copy, Debug)]
pub struct PitchBody {
    /// m_s \[kg\], the whole sprung mass
    pub sprung_mass: f64,
    /// J_y [kg m^2], pitch moment of inertia about the centre of mass
    pub pitch_inertia: f64,
    /// a \[m\], centre of mass to front axle
    pub front_distance: f64,
    /// b \[m\], centre of mass to rear axle
    pub rear_distance: f64,
}

/// Suspension of a whole axle (twice one spring or damper, section 26.5.1).
#[derive(Clone, Copy, Debug)]
pub struct AxleSuspension {
    /// K_i [N/m]
    pub spring_stiffness: f64,
    /// c_i [N s/m]
    pub damping_coefficient: f64,
}

impl PitchBody {
    /// Example 26.7: m_s = 1080 kg, J_y = 1480 kg m^2, a = 1.064 m, b = 1.596 m.
    pub fn example_26_7() -> Self {
        PitchBody {
            sprung_mass: 1080.0,
            pitch_inertia: 1480.0,
            front_distance: 1.064,
            rear_distance: 1.596,
        }
    }

    pub fn validate(&self) -> Result<(), String> {
        positive("sprung_mass", self.sprung_mass)?;
        positive("pitch_inertia", self.pitch_inertia)?;
        positive("front.axle_distance", self.front_distance)?;
        positive("rear.axle_distance", self.rear_distance)
    }

    /// l = a + b
    pub fn wheelbase(&self) -> f64 {
        self.front_distance + self.rear_distance
    }

    /// r_y = sqrt(J_y / m_s), Eq. 26.77.
    pub fn radius_of_gyration(&self) -> f64 {
        (self.pitch_inertia / self.sprung_mass).sqrt()
    }

    /// I_d = r_y^2 / (a b), Eq. 26.69.
    pub fn dynamic_index(&self) -> f64 {
        self.pitch_inertia / (self.sprung_mass * self.front_distance * self.rear_distance)
    }

    /// m_1 = m_s b / l: the sprung mass carried by the front axle (Eq. 26.78).
    pub fn front_mass_share(&self) -> f64 {
        self.sprung_mass * self.rear_distance / self.wheelbase()
    }

    /// m_2 = m_s a / l: the sprung mass carried by the rear axle (Eq. 26.78).
    pub fn rear_mass_share(&self) -> f64 {
        self.sprung_mass * self.front_distance / self.wheelbase()
    }
}

impl AxleSuspension {
    pub fn validate(&self, axle: &str) -> Result<(), String> {
        // The axle named only in an error: no string formed when valid (issue 13, set-up).
        let named = |e: String| format!("{axle}.{e}");
        positive("spring_stiffness", self.spring_stiffness).map_err(named)?;
        non_negative("damping_coefficient", self.damping_coefficient).map_err(named)
    }
}

/// The two split quarter-car frequencies [rad/s]: sqrt(K_1/m_1) front and sqrt(K_2/m_2) rear
/// (Eqs. 26.74, 26.79).
pub fn split_quarter_car_frequencies(
    body: &PitchBody,
    front: &AxleSuspension,
    rear: &AxleSuspension,
) -> (f64, f64) {
    (
        (front.spring_stiffness / body.front_mass_share()).sqrt(),
        (rear.spring_stiffness / body.rear_mass_share()).sqrt(),
    )
}

/// d = (a K_1 - b K_2) / (K_1 + K_2): pitch centre ahead of the centre of mass (Eq. 26.83).
pub fn pitch_center_distance(
    body: &PitchBody,
    front: &AxleSuspension,
    rear: &AxleSuspension,
) -> f64 {
    let (k1, k2) = (front.spring_stiffness, rear.spring_stiffness);
    (body.front_distance * k1 - body.rear_distance * k2) / (k1 + k2)
}

/// Motions of the beam, common to the half-car models: Z_s and theta are their coordinates
/// `HEAVE` and `PITCH` (Eq. 26.67), and a point x ahead of the centre of mass moves by
/// Z_s - x theta.
pub trait BeamMotion {
    /// Coordinates of the model.
    const DOFS: usize;
    /// Road inputs of the model (front and rear).
    const INPUTS: usize = 2;

    fn observe() -> Observation {
        Observation::zero(Self::DOFS, Self::INPUTS)
    }
    /// Z_s - x theta at a point x ahead of the centre of mass (Eq. 26.67 for x = a, -b).
    fn point_displacement(x: f64) -> Observation {
        Self::observe().q(HEAVE, 1.0).q(PITCH, -x)
    }
    fn point_velocity(x: f64) -> Observation {
        Self::observe().qd(HEAVE, 1.0).qd(PITCH, -x)
    }
    fn point_acceleration(x: f64) -> Observation {
        Self::observe().qdd(HEAVE, 1.0).qdd(PITCH, -x)
    }
    fn heave_acceleration() -> Observation {
        Self::observe().qdd(HEAVE, 1.0)
    }
    fn pitch_acceleration() -> Observation {
        Self::observe().qdd(PITCH, 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The undamped axles of Example 26.7: K_1 = 45 kN/m, K_2 = 38 kN/m.
    fn example_26_7_axles() -> (AxleSuspension, AxleSuspension) {
        let axle = |k| AxleSuspension {
            spring_stiffness: k,
            damping_coefficient: 0.0,
        };
        (axle(45e3), axle(38e3))
    }

    /// Example 26.7 (Eqs. 26.77-26.79): r_y = 1.17 m, I_d = 0.807, m_1 = 648 kg, m_2 = 432 kg,
    /// split frequencies 1.33 and 1.49 Hz. Tolerances: half a unit of the last printed digit.
    #[test]
    fn example_26_7_split_quarter_cars() {
        let body = PitchBody::example_26_7();
        assert!((body.radius_of_gyration() - 1.17).abs() < 5e-3);
        assert!((body.dynamic_index() - 0.807).abs() < 5e-4);
        assert!((body.front_mass_share() - 648.0).abs() < 0.5);
        assert!((body.rear_mass_share() - 432.0).abs() < 0.5);
        let (front, rear) = example_26_7_axles();
        let (w1, w2) = split_quarter_car_frequencies(&body, &front, &rear);
        let hz = |w: f64| w / (2.0 * std::f64::consts::PI);
        assert!((hz(w1) - 1.33).abs() < 5e-3, "{}", hz(w1));
        assert!((hz(w2) - 1.49).abs() < 5e-3, "{}", hz(w2));
    }

    /// Eq. 26.83 makes theta of Eq. 26.82 vanish: a static force at the pitch centre
    /// (x = d ahead of the centre of mass, generalized force {F, -F d} in our convention
    /// Z(x) = Z_s - x theta) produces no pitch. Solved with the stiffness of Eq. 26.66.
    #[test]
    fn force_at_pitch_center_does_not_pitch() {
        let body = PitchBody::example_26_7();
        let (front, rear) = example_26_7_axles();
        let d = pitch_center_distance(&body, &front, &rear);
        assert!((d + 0.1538).abs() < 1e-4, "d = {d}"); // (47880 - 60648)/83000
        let (a, b, k1, k2) = (body.front_distance, body.rear_distance, 45e3, 38e3);
        let k = nalgebra::dmatrix![k1 + k2, -a * k1 + b * k2; -a * k1 + b * k2, a * a * k1 + b * b * k2];
        let q = k
            .lu()
            .solve(&nalgebra::dvector![1000.0, -1000.0 * d])
            .unwrap();
        assert!(q[1].abs() < 1e-15, "theta = {}", q[1]);
        assert!(q[0] > 0.0);
    }
}
