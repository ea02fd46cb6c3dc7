//! QuarterCar1DOF: Eq. 26.7 (modelDescription/QuarterCar1DOF.xml).

use super::comfort_outputs::quarter_car_comfort;
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::QuarterCar1DOF::{vr, Parameters, DESCRIPTION};
use crate::linear::Observation;
use crate::models::checks::hz;
use crate::models::quarter_car::QuarterCar1Dof;

pub struct QuarterCar1DofFmu;

impl LinearBinding for QuarterCar1DofFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &[(vr::ROAD_H, vr::ROAD_H_DOT)]
    }

    fn build(v: &Values) -> Result<LinearSetup, String> {
        let p = Parameters::from_values(v);
        let car = QuarterCar1Dof {
            sprung_mass: p.sprung_mass,
            spring_stiffness: p.spring_stiffness,
            damping_coefficient: p.damping_coefficient,
        };
        car.validate()?;
        // ż − ḣ: the body against the road (rigid tire).
        let travel = Observation::zero(1, 1).qd(0, 1.0).hd(0, -1.0);
        let spec = quarter_car_comfort!(
            vr,
            v,
            car.body_acceleration(),
            car.tire_force(),
            p.sprung_mass * p.gravity, // static load m g
            travel,
            car.suspension_deflection(),
        );
        Ok(LinearSetup::new(car.system())
            .comfort(spec)
            .state(0, vr::BODY_Z, vr::BODY_V, v)
            .output(vr::BODY_A, car.body_acceleration())
            .output(vr::SUSPENSION_DEFLECTION, car.suspension_deflection())
            .output(
                vr::SUSPENSION_DEFLECTION_RATE,
                car.suspension_deflection_rate(),
            )
            .output(vr::SUSPENSION_SPRING_FORCE, car.spring_force())
            .output(vr::SUSPENSION_DAMPER_FORCE, car.damper_force())
            .output(vr::TIRE_FORCE, car.tire_force())
            // The nonlinear elements' outputs (issue 11) are 0 with all of them off.
            .output(vr::SUSPENSION_STOP_FORCE, Observation::zero(1, 1))
            .output(vr::SUSPENSION_FRICTION_FORCE, Observation::zero(1, 1))
            .output(vr::FRICTION_STICKING, Observation::zero(1, 1))
            .output(vr::SUSPENSION_DISSIPATED_ENERGY, Observation::zero(1, 1))
            // Its dynamic part: the FMU adds the static load (`quarter_car_nonlinear::one_dof::Linear`).
            .output(vr::TIRE_TOTAL_FORCE, car.tire_force())
            .calculated(vr::NATURAL_FREQUENCY_1, hz(car.natural_frequency()))
            .calculated(vr::DAMPING_RATIO, car.damping_ratio())
            .calculated(vr::OPTIMUM_DAMPING, car.optimum_damping())
            .calculated(
                vr::DAMPING_TO_OPTIMUM_RATIO,
                car.damping_coefficient / car.optimum_damping(),
            ))
    }
}
