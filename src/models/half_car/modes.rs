//! Which body mode is bounce and which is pitch (section 26.5.1, Fig. 26.28), their nodes, and
//! Olley's empirical criteria (section 26.5.3).

use nalgebra::DMatrix;

use crate::linear::SecondOrderSystem;

/// Coordinate indices of the body heave Z_s and pitch theta in q.
pub const HEAVE: usize = 0;
pub const PITCH: usize = 1;

/// The two body modes of a half-car, undamped.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyModes {
    /// [rad/s] of the mode whose kinetic energy is mostly heave
    pub bounce_frequency: f64,
    /// [rad/s] of the other body mode
    pub pitch_frequency: f64,
    /// (Z_s, theta) of the bounce mode, largest element 1 (Example 26.7)
    pub bounce_shape: (f64, f64),
    /// (Z_s, theta) of the pitch mode, largest element 1
    pub pitch_shape: (f64, f64),
}

impl BodyModes {
    /// The two lowest modes of `system` are the body modes (for Eq. 26.112 the wheel-hop modes
    /// are about ten times higher). The mode with the larger share of heave kinetic energy
    /// m_s Z_s^2 / (m_s Z_s^2 + J_y theta^2) is bounce; the two shares of M-orthogonal modes of the
    /// rigid-tire model sum to 1, so the split is unambiguous unless both are exactly 1/2.
    pub fn of(system: &SecondOrderSystem) -> Self {
        let (omegas, shapes) = system.undamped_modes();
        Self::from_modes(system, &omegas, &shapes)
    }

    /// As [`Self::of`], from `system.undamped_modes()` already formed.
    pub fn from_modes(system: &SecondOrderSystem, omegas: &[f64], shapes: &DMatrix<f64>) -> Self {
        let (m, j) = (system.mass[(HEAVE, HEAVE)], system.mass[(PITCH, PITCH)]);
        let shape = |k: usize| normalized(shapes[(HEAVE, k)], shapes[(PITCH, k)]);
        let heave_share = |k: usize| {
            let (z, t) = (shapes[(HEAVE, k)], shapes[(PITCH, k)]);
            m * z * z / (m * z * z + j * t * t)
        };
        let (bounce, pitch) = if heave_share(0) >= heave_share(1) {
            (0, 1)
        } else {
            (1, 0)
        };
        BodyModes {
            bounce_frequency: omegas[bounce],
            pitch_frequency: omegas[pitch],
            bounce_shape: shape(bounce),
            pitch_shape: shape(pitch),
        }
    }

    /// Node of the bounce mode: distance ahead of the centre of mass where Z_s - x theta = 0,
    /// x = Z_s / theta (infinite for pure heave, a K_1 = b K_2, Eq. 26.75).
    pub fn bounce_node(&self) -> f64 {
        self.bounce_shape.0 / self.bounce_shape.1
    }

    /// Node of the pitch mode, as `bounce_node` (0 for pitch about the centre of mass).
    pub fn pitch_node(&self) -> f64 {
        self.pitch_shape.0 / self.pitch_shape.1
    }
}

/// (z, t) scaled so that the element of larger magnitude is +1 (Example 26.7).
fn normalized(z: f64, t: f64) -> (f64, f64) {
    let s = if z.abs() >= t.abs() { z } else { t };
    (z / s, t / s)
}

/// Olley's criteria (section 26.5.3), as numbers and as pass/fail.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OlleyCriteria {
    /// f_front / f_rear of the split quarter-cars (Eq. 26.79); rule 1 wants < 1
    pub front_to_rear_frequency_ratio: f64,
    /// f_bounce / f_pitch; rule 2 wants < 1.2 (and close to 1)
    pub bounce_to_pitch_frequency_ratio: f64,
    pub front_below_rear: bool,
    pub bounce_below_1_2_pitch: bool,
    /// rule 3: neither frequency above 1.3 Hz
    pub bounce_below_1_3_hz: bool,
    pub pitch_below_1_3_hz: bool,
}

impl OlleyCriteria {
    /// From the split quarter-car frequencies and the body modes (any consistent unit; the
    /// 1.3 Hz limit needs rad/s).
    pub fn new(front: f64, rear: f64, modes: &BodyModes) -> Self {
        let limit = 2.0 * std::f64::consts::PI * 1.3;
        let ratio = modes.bounce_frequency / modes.pitch_frequency;
        OlleyCriteria {
            front_to_rear_frequency_ratio: front / rear,
            bounce_to_pitch_frequency_ratio: ratio,
            front_below_rear: front < rear,
            bounce_below_1_2_pitch: ratio < 1.2,
            bounce_below_1_3_hz: modes.bounce_frequency <= limit,
            pitch_below_1_3_hz: modes.pitch_frequency <= limit,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::body::split_quarter_car_frequencies;
    use super::super::two_dof::HalfCar2Dof;
    use super::*;

    /// Example 26.8: front 1.33 Hz below rear 1.49 Hz ((1.49/1.33)^2 - 1 ~ 0.27 more K/m,
    /// errata), bounce 1.36 Hz < 1.2 x pitch 1.62 Hz, but neither below 1.3 Hz (the chapter
    /// remarks only on the pitch frequency). Ratios to 0.5 % (printed 3-digit frequencies).
    #[test]
    fn example_26_8_olley_criteria() {
        let car = HalfCar2Dof::example_26_8();
        let (front, rear) = split_quarter_car_frequencies(&car.body, &car.front, &car.rear);
        let olley = OlleyCriteria::new(front, rear, &BodyModes::of(&car.system()));
        assert!((olley.front_to_rear_frequency_ratio / (1.33 / 1.49) - 1.0).abs() < 5e-3);
        assert!(((1.0 / olley.front_to_rear_frequency_ratio).powi(2) - 1.27).abs() < 0.01);
        assert!((olley.bounce_to_pitch_frequency_ratio / (1.36 / 1.62) - 1.0).abs() < 5e-3);
        assert!(olley.front_below_rear && olley.bounce_below_1_2_pitch);
        assert!(!olley.bounce_below_1_3_hz && !olley.pitch_below_1_3_hz);
    }
}
