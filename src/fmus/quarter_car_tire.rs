//! QuarterCarTire: ring-chain tire reduced by component mode synthesis, Eqs. 26.39-26.42
//! (modelDescription/QuarterCarTire.xml). The eta coordinates are states without outputs.

use super::comfort_outputs::quarter_car_comfort;
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::QuarterCarTire::{vr, Parameters, DESCRIPTION};
use crate::models::checks::hz;
use crate::models::quarter_car::tire::{QuarterCarTire, RingChain};

pub struct QuarterCarTireFmu;

/// An Integer parameter as a count (the layer keeps it within its declared [min, max]).
fn count(n: i32) -> usize {
    n.max(0) as usize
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
        let p = Parameters::from_values(v);
        let car = QuarterCarTire {
            sprung_mass: p.sprung_mass,
            unsprung_mass: p.unsprung_mass,
            spring_stiffness: p.spring_stiffness,
            damping_coefficient: p.damping_coefficient,
            tire: RingChain {
                ring_count: count(p.tire_ring_count),
                ring_mass: p.tire_ring_mass,
                ring_stiffness: p.tire_ring_stiffness,
                ring_damping: p.tire_ring_damping,
            },
            mode_count: count(p.tire_mode_count),
        };
        car.validate()?;
        // The tire's modes (an eigen-decomposition) once for the system and every output
        // (issue 13: set-up).
        let modes = car.modes();
        let system = car.system_of(&modes);
        let (omegas, _) = system.undamped_modes();
        let tire_force = car.tire_force_of(&modes);
        let suspension = car.suspension();
        // Static load: the body, the wheel and every tire ring, (m_s + m_u + n m_0) g.
        let rings = car.tire.ring_count as f64 * car.tire.ring_mass;
        let static_load = (p.sprung_mass + p.unsprung_mass + rings) * p.gravity;
        let spec = quarter_car_comfort!(
            vr,
            v,
            car.body_acceleration(),
            tire_force.clone(),
            static_load,
            suspension.deflection_rate(),
            suspension.deflection(),
        );
        Ok(LinearSetup::new(system)
            .comfort(spec)
            .state(0, vr::BODY_Z, vr::BODY_V, v)
            .state(1, vr::WHEEL_Z, vr::WHEEL_V, v)
            .output(vr::BODY_A, car.body_acceleration())
            .output(vr::WHEEL_A, car.wheel_acceleration())
            .output(vr::SUSPENSION_DEFLECTION, suspension.deflection())
            .output(vr::SUSPENSION_DEFLECTION_RATE, suspension.deflection_rate())
            .output(vr::SUSPENSION_SPRING_FORCE, suspension.spring_force())
            .output(vr::SUSPENSION_DAMPER_FORCE, suspension.damper_force())
            .output(vr::TIRE_CONTACT_Z, car.contact_displacement_of(&modes))
            .output(vr::TIRE_DEFLECTION, car.tire_deflection())
            .output(vr::TIRE_FORCE, tire_force)
            .calculated(vr::NATURAL_FREQUENCY_1, nth_hz(&omegas, 0))
            .calculated(vr::NATURAL_FREQUENCY_2, nth_hz(&omegas, 1))
            .calculated(vr::NATURAL_FREQUENCY_3, nth_hz(&omegas, 2))
            .calculated(
                vr::TIRE_INTERNAL_FREQUENCY_1,
                nth_hz(&modes.internal_frequencies, 0),
            )
            .calculated(
                vr::TIRE_INTERNAL_FREQUENCY_2,
                nth_hz(&modes.internal_frequencies, 1),
            ))
    }
}
