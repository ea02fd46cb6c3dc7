//! QuarterCarAbsorber: Eq. 26.38, dynamic vibration absorber on the unsprung mass
//! (modelDescription/QuarterCarAbsorber.xml).

use super::comfort_outputs::quarter_car_comfort;
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::QuarterCarAbsorber::{vr, Parameters, DESCRIPTION};
use crate::models::checks::hz;
use crate::models::quarter_car::QuarterCarAbsorber as Car;

pub struct QuarterCarAbsorberFmu;

impl LinearBinding for QuarterCarAbsorberFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &[(vr::ROAD_H, vr::ROAD_H_DOT)]
    }

    fn build(v: &Values) -> Result<LinearSetup, String> {
        let p = Parameters::from_values(v);
        let car = Car {
            sprung_mass: p.sprung_mass,
            absorber_mass: p.absorber_mass,
            unsprung_mass: p.unsprung_mass,
            spring_stiffness: p.spring_stiffness,
            damping_coefficient: p.damping_coefficient,
            absorber_stiffness: p.absorber_stiffness,
            absorber_damping: p.absorber_damping,
            tire_stiffness: p.tire_stiffness,
            tire_damping: p.tire_damping,
        };
        car.validate()?;
        let system = car.system();
        let (omegas, _) = system.undamped_modes();
        let (suspension, absorber, tire) = (car.suspension(), car.absorber(), car.tire());
        let (k_opt, c_opt) = car.optimum_absorber();
        let spec = quarter_car_comfort!(
            vr,
            v,
            Car::acceleration(Car::BODY),
            tire.force(),
            (p.sprung_mass + p.absorber_mass + p.unsprung_mass) * p.gravity, // static load
            suspension.deflection_rate(),
            suspension.deflection(),
        );
        Ok(LinearSetup::new(system)
            .comfort(spec)
            .state(Car::BODY, vr::BODY_Z, vr::BODY_V, v)
            .state(Car::ABSORBER, vr::ABSORBER_Z, vr::ABSORBER_V, v)
            .state(Car::WHEEL, vr::WHEEL_Z, vr::WHEEL_V, v)
            .output(vr::BODY_A, Car::acceleration(Car::BODY))
            .output(vr::ABSORBER_A, Car::acceleration(Car::ABSORBER))
            .output(vr::WHEEL_A, Car::acceleration(Car::WHEEL))
            .output(vr::SUSPENSION_DEFLECTION, suspension.deflection())
            .output(vr::SUSPENSION_DEFLECTION_RATE, suspension.deflection_rate())
            .output(vr::SUSPENSION_SPRING_FORCE, suspension.spring_force())
            .output(vr::SUSPENSION_DAMPER_FORCE, suspension.damper_force())
            .output(vr::ABSORBER_DEFLECTION, absorber.deflection())
            .output(vr::ABSORBER_FORCE, absorber.force())
            .output(vr::TIRE_DEFLECTION, tire.deflection())
            .output(vr::TIRE_FORCE, tire.force())
            .calculated(vr::NATURAL_FREQUENCY_1, hz(omegas[0]))
            .calculated(vr::NATURAL_FREQUENCY_2, hz(omegas[1]))
            .calculated(vr::NATURAL_FREQUENCY_3, hz(omegas[2]))
            .calculated(vr::ABSORBER_TUNING_FREQUENCY, hz(car.tuning_frequency()))
            .calculated(vr::ABSORBER_OPTIMUM_STIFFNESS, k_opt)
            .calculated(vr::ABSORBER_OPTIMUM_DAMPING, c_opt))
    }
}
