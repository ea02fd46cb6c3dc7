//! QuarterCarTire: ring-chain tire reduced by component mode synthesis, Eqs. 26.39-26.42
//! (modelDescription/QuarterCarTire.xml). The eta coordinates are states without outputs.

use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::QuarterCarTire::{vr, DESCRIPTION};
use crate::models::checks::hz;
use crate::models::quarter_car::tire::{QuarterCarTire, RingChain};

pub struct QuarterCarTireFmu;

/// An Integer parameter (held as f64 by the generic layer) as a count.
fn count(v: &Values, vr: u32) -> usize {
    v.get(vr).max(0.0) as usize
}

/// The i-th value of `list`, 0 when there are fewer.
fn nth_hz(list: &[f64], i: usize) -> f64 {
    list.get(i).map_or(0.0, |w| hz(*w))
}

impl LinearBinding for QuarterCarTireFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &[(vr::ROAD_H, vr::ROAD_H_DOT)]
    }

    fn build(v: &Values) -> Result<LinearSetup, String> {
        let car = QuarterCarTire {
            sprung_mass: v.get(vr::SPRUNG_MASS),
            unsprung_mass: v.get(vr::UNSPRUNG_MASS),
            spring_stiffness: v.get(vr::SPRING_STIFFNESS),
            damping_coefficient: v.get(vr::DAMPING_COEFFICIENT),
            tire: RingChain {
                ring_count: count(v, vr::TIRE_RING_COUNT),
                ring_mass: v.get(vr::TIRE_RING_MASS),
                ring_stiffness: v.get(vr::TIRE_RING_STIFFNESS),
                ring_damping: v.get(vr::TIRE_RING_DAMPING),
            },
            mode_count: count(v, vr::TIRE_MODE_COUNT),
        };
        car.validate()?;
        let system = car.system();
        let (omegas, _) = system.undamped_modes();
        let internal = car.modes().internal_frequencies;
        let suspension = car.suspension();
        Ok(LinearSetup::new(system)
            .state(0, vr::BODY_Z, vr::BODY_V, v)
            .state(1, vr::WHEEL_Z, vr::WHEEL_V, v)
            .output(vr::BODY_A, car.body_acceleration())
            .output(vr::WHEEL_A, car.wheel_acceleration())
            .output(vr::SUSPENSION_DEFLECTION, suspension.deflection())
            .output(vr::SUSPENSION_DEFLECTION_RATE, suspension.deflection_rate())
            .output(vr::SUSPENSION_SPRING_FORCE, suspension.spring_force())
            .output(vr::SUSPENSION_DAMPER_FORCE, suspension.damper_force())
            .output(vr::TIRE_CONTACT_Z, car.contact_displacement())
            .output(vr::TIRE_DEFLECTION, car.tire_deflection())
            .output(vr::TIRE_FORCE, car.tire_force())
            .calculated(vr::NATURAL_FREQUENCY_1, nth_hz(&omegas, 0))
            .calculated(vr::NATURAL_FREQUENCY_2, nth_hz(&omegas, 1))
            .calculated(vr::NATURAL_FREQUENCY_3, nth_hz(&omegas, 2))
            .calculated(vr::TIRE_INTERNAL_FREQUENCY_1, nth_hz(&internal, 0))
            .calculated(vr::TIRE_INTERNAL_FREQUENCY_2, nth_hz(&internal, 1)))
    }
}
