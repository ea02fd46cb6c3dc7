//! HalfCarPitch2DOF: Eq. 26.66 with the interconnection of Eqs. 26.114-26.118
//! (modelDescription/HalfCarPitch2DOF.xml).

use super::half_car_common::{
    half_car_calculated, half_car_parameters, linear_half_car_comfort, static_loads,
};
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::HalfCarPitch2DOF::{vr, Parameters, DESCRIPTION};
use crate::models::half_car::{BeamMotion, HalfCar2Dof, HalfCarSummary, Interconnection};

pub struct HalfCarPitch2DofFmu;

const FRONT: usize = 0;
const REAR: usize = 1;

impl LinearBinding for HalfCarPitch2DofFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    /// Front first, as the system's input columns.
    fn road() -> &'static [(u32, u32)] {
        &[
            (vr::ROAD_FRONT_H, vr::ROAD_FRONT_H_DOT),
            (vr::ROAD_REAR_H, vr::ROAD_REAR_H_DOT),
        ]
    }

    fn build(v: &Values) -> Result<LinearSetup, String> {
        let p = Parameters::from_values(v);
        let (body, front, rear) = half_car_parameters!(p);
        let car = HalfCar2Dof {
            body,
            front,
            rear,
            interconnection: Interconnection {
                front_stiffness: p.interconnection_front_stiffness,
                rear_stiffness: p.interconnection_rear_stiffness,
                front_arm: p.interconnection_front_arm,
                rear_arm: p.interconnection_rear_arm,
                hinge_position: p.interconnection_hinge_position,
            },
            seat_position: p.seat_position,
        };
        car.validate()?;
        let system = car.system();
        let summary = HalfCarSummary::new(&body, &front, &rear, &system);
        let (a, b) = (body.front_distance, -body.rear_distance);
        let loads = static_loads(&summary, [0.0, 0.0], p.gravity);
        let spec = linear_half_car_comfort!(vr, v, HalfCar2Dof, car, loads);
        let setup = LinearSetup::new(system)
            .comfort(spec)
            .state(0, vr::BODY_Z, vr::BODY_V, v)
            .state(1, vr::BODY_PITCH, vr::BODY_PITCH_RATE, v)
            .output(vr::BODY_A, HalfCar2Dof::heave_acceleration())
            .output(
                vr::BODY_PITCH_ACCELERATION,
                HalfCar2Dof::pitch_acceleration(),
            )
            .output(vr::BODY_FRONT_Z, HalfCar2Dof::point_displacement(a))
            .output(vr::BODY_FRONT_V, HalfCar2Dof::point_velocity(a))
            .output(vr::BODY_FRONT_A, HalfCar2Dof::point_acceleration(a))
            .output(vr::BODY_REAR_Z, HalfCar2Dof::point_displacement(b))
            .output(vr::BODY_REAR_V, HalfCar2Dof::point_velocity(b))
            .output(vr::BODY_REAR_A, HalfCar2Dof::point_acceleration(b))
            .output(
                vr::SEAT_A,
                HalfCar2Dof::point_acceleration(car.seat_position),
            )
            .output(
                vr::SUSPENSION_FRONT_DEFLECTION,
                car.suspension_deflection(FRONT),
            )
            .output(
                vr::SUSPENSION_FRONT_DEFLECTION_RATE,
                car.suspension_deflection_rate(FRONT),
            )
            .output(vr::SUSPENSION_FRONT_FORCE, car.suspension_force(FRONT))
            .output(
                vr::SUSPENSION_REAR_DEFLECTION,
                car.suspension_deflection(REAR),
            )
            .output(
                vr::SUSPENSION_REAR_DEFLECTION_RATE,
                car.suspension_deflection_rate(REAR),
            )
            .output(vr::SUSPENSION_REAR_FORCE, car.suspension_force(REAR))
            .output(
                vr::INTERCONNECTION_FRONT_FORCE,
                car.interconnection_force(FRONT),
            )
            .output(
                vr::INTERCONNECTION_REAR_FORCE,
                car.interconnection_force(REAR),
            )
            .output(vr::TIRE_FRONT_FORCE, car.tire_force(FRONT))
            .output(vr::TIRE_REAR_FORCE, car.tire_force(REAR))
            .calculated(
                vr::INTERCONNECTION_STIFFNESS,
                car.interconnection.stiffness(),
            );
        Ok(half_car_calculated!(vr, setup, summary))
    }
}
