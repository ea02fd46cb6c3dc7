//! QuarterCar3DOF: Eq. 26.35, secondary suspension (modelDescription/QuarterCar3DOF.xml).

use super::comfort_outputs::quarter_car_comfort;
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::QuarterCar3DOF::{vr, Parameters, DESCRIPTION};
use crate::models::checks::hz;
use crate::models::quarter_car::QuarterCar3Dof as Car;

pub struct QuarterCar3DofFmu;

impl LinearBinding for QuarterCar3DofFmu {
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
            frame_mass: p.frame_mass,
            unsprung_mass: p.unsprung_mass,
            spring_stiffness: p.spring_stiffness,
            damping_coefficient: p.damping_coefficient,
            secondary_stiffness: p.secondary_stiffness,
            secondary_damping: p.secondary_damping,
            tire_stiffness: p.tire_stiffness,
            tire_damping: p.tire_damping,
        };
        car.validate()?;
        let system = car.system();
        let (omegas, _) = system.undamped_modes();
        let (main, secondary, tire) = (car.suspension(), car.secondary(), car.tire());
        let spec = quarter_car_comfort!(
            vr,
            v,
            Car::acceleration(Car::BODY),
            tire.force(),
            (p.sprung_mass + p.frame_mass + p.unsprung_mass) * p.gravity, // static load
            main.deflection_rate(),
            main.deflection(),
        );
        Ok(LinearSetup::new(system)
            .comfort(spec)
            .state(Car::BODY, vr::BODY_Z, vr::BODY_V, v)
            .state(Car::FRAME, vr::FRAME_Z, vr::FRAME_V, v)
            .state(Car::WHEEL, vr::WHEEL_Z, vr::WHEEL_V, v)
            .output(vr::BODY_A, Car::acceleration(Car::BODY))
            .output(vr::FRAME_A, Car::acceleration(Car::FRAME))
            .output(vr::WHEEL_A, Car::acceleration(Car::WHEEL))
            .output(vr::SUSPENSION_DEFLECTION, main.deflection())
            .output(vr::SUSPENSION_DEFLECTION_RATE, main.deflection_rate())
            .output(vr::SUSPENSION_SPRING_FORCE, main.spring_force())
            .output(vr::SUSPENSION_DAMPER_FORCE, main.damper_force())
            .output(vr::SECONDARY_DEFLECTION, secondary.deflection())
            .output(vr::SECONDARY_DEFLECTION_RATE, secondary.deflection_rate())
            .output(vr::SECONDARY_SPRING_FORCE, secondary.spring_force())
            .output(vr::SECONDARY_DAMPER_FORCE, secondary.damper_force())
            .output(vr::TIRE_DEFLECTION, tire.deflection())
            .output(vr::TIRE_FORCE, tire.force())
            .calculated(vr::NATURAL_FREQUENCY_1, hz(omegas[0]))
            .calculated(vr::NATURAL_FREQUENCY_2, hz(omegas[1]))
            .calculated(vr::NATURAL_FREQUENCY_3, hz(omegas[2]))
            .calculated(vr::DAMPING_RATIO, car.damping_ratio())
            .calculated(vr::OPTIMUM_DAMPING, car.optimum_damping()))
    }
}
