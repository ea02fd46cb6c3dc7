//! QuarterCar2DOF: Eq. 26.22 with the kinematics of Eqs. 26.54-26.65 (modelDescription/QuarterCar2DOF.xml).

use super::comfort_outputs::quarter_car_comfort;
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::QuarterCar2DOF::{vr, Parameters, DESCRIPTION};
use crate::linear::Observation;
use crate::models::checks::hz;
use crate::models::quarter_car::{QuarterCar2Dof, SuspensionKinematics};

pub struct QuarterCar2DofFmu;

impl LinearBinding for QuarterCar2DofFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &[(vr::ROAD_H, vr::ROAD_H_DOT)]
    }

    fn build(v: &Values) -> Result<LinearSetup, String> {
        let p = Parameters::from_values(v);
        let car = QuarterCar2Dof {
            sprung_mass: p.sprung_mass,
            unsprung_mass: p.unsprung_mass,
            spring_stiffness: p.spring_stiffness,
            damping_coefficient: p.damping_coefficient,
            tire_stiffness: p.tire_stiffness,
            tire_damping: p.tire_damping,
            kinematics: SuspensionKinematics {
                beta: p.kinematics_beta,
                gamma: p.kinematics_gamma,
                delta: p.kinematics_delta,
            },
        };
        car.validate()?;
        let system = car.system();
        let (omegas, _) = system.undamped_modes();
        let (suspension, tire) = (car.suspension(), car.tire());
        // ż_s − ż_u: the body against the wheel.
        let travel = Observation::zero(2, 1).qd(0, 1.0).qd(1, -1.0);
        let spec = quarter_car_comfort!(
            vr,
            v,
            car.body_acceleration(),
            tire.force(),
            (p.sprung_mass + p.unsprung_mass) * p.gravity, // static load (m_s + m_u) g
            travel,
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
            .output(vr::TIRE_DEFLECTION, tire.deflection())
            .output(vr::TIRE_FORCE, tire.force())
            // The nonlinear elements' outputs (issue 11) are 0 with all of them off.
            .output(vr::SUSPENSION_STOP_FORCE, Observation::zero(2, 1))
            .output(vr::SUSPENSION_FRICTION_FORCE, Observation::zero(2, 1))
            .output(vr::FRICTION_STICKING, Observation::zero(2, 1))
            .output(vr::SUSPENSION_DISSIPATED_ENERGY, Observation::zero(2, 1))
            // Its dynamic part: the FMU adds the static load (`quarter_car_nonlinear::two_dof::Linear`).
            .output(vr::TIRE_TOTAL_FORCE, tire.force())
            .output(vr::TIRE_AIRBORNE, Observation::zero(2, 1))
            .output(vr::TIRE_TIME_WITHOUT_CONTACT, Observation::zero(2, 1))
            .calculated(vr::NATURAL_FREQUENCY_1, hz(omegas[0]))
            .calculated(vr::NATURAL_FREQUENCY_2, hz(omegas[1]))
            .calculated(vr::DAMPING_RATIO, car.damping_ratio())
            .calculated(vr::OPTIMUM_DAMPING, car.optimum_damping())
            .calculated(
                vr::DAMPING_TO_OPTIMUM_RATIO,
                car.damping_coefficient / car.optimum_damping(),
            ))
    }
}
