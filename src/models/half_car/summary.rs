//! The calculated parameters both half-car FMUs report (sections 26.5.1-26.5.3).

use super::body::{
    pitch_center_distance, split_quarter_car_frequencies, AxleSuspension, PitchBody,
};
use super::modes::{BodyModes, OlleyCriteria};
use nalgebra::DMatrix;

use crate::linear::SecondOrderSystem;

/// Geometry, split quarter-cars, body modes and Olley's criteria; frequencies in rad/s.
#[derive(Clone, Debug)]
pub struct HalfCarSummary {
    pub wheelbase: f64,
    pub radius_of_gyration: f64,
    pub dynamic_index: f64,
    pub front_mass_share: f64,
    pub rear_mass_share: f64,
    /// sqrt(K_1/m_1), sqrt(K_2/m_2) (Eq. 26.79)
    pub front_quarter_car: f64,
    pub rear_quarter_car: f64,
    pub pitch_center_distance: f64,
    /// all undamped natural frequencies, ascending
    pub natural_frequencies: Vec<f64>,
    /// their mass-normalized mode shapes (columns), as `SecondOrderSystem::undamped_modes`
    pub mode_shapes: DMatrix<f64>,
    pub modes: BodyModes,
    pub olley: OlleyCriteria,
}

impl HalfCarSummary {
    pub fn new(
        body: &PitchBody,
        front: &AxleSuspension,
        rear: &AxleSuspension,
        system: &SecondOrderSystem,
    ) -> Self {
        let (f, r) = split_quarter_car_frequencies(body, front, rear);
        // One eigen-decomposition for the body modes and the frequencies (issue 13: set-up).
        let (omegas, shapes) = system.undamped_modes();
        let modes = BodyModes::from_modes(system, &omegas, &shapes);
        HalfCarSummary {
            wheelbase: body.wheelbase(),
            radius_of_gyration: body.radius_of_gyration(),
            dynamic_index: body.dynamic_index(),
            front_mass_share: body.front_mass_share(),
            rear_mass_share: body.rear_mass_share(),
            front_quarter_car: f,
            rear_quarter_car: r,
            pitch_center_distance: pitch_center_distance(body, front, rear),
            natural_frequencies: omegas,
            mode_shapes: shapes,
            olley: OlleyCriteria::new(f, r, &modes),
            modes,
        }
    }
}
