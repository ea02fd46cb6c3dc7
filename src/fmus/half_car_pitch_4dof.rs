//! HalfCarPitch4DOF: Eq. 26.112 (modelDescription/HalfCarPitch4DOF.xml).

use super::comfort_outputs::half_car_comfort;
use super::half_car_common::{half_car_calculated, half_car_parameters};
use super::linear_slave::{LinearBinding, LinearSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::HalfCarPitch4DOF::{vr, Parameters, DESCRIPTION};
use crate::models::checks::hz;
use crate::models::half_car::{Axle, BeamMotion, HalfCar4Dof, HalfCarSummary};

pub struct HalfCarPitch4DofFmu;

const FRONT: usize = 0;
const REAR: usize = 1;

impl LinearBinding for HalfCarPitch4DofFmu {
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
        let car = HalfCar4Dof {
            body,
            front: Axle {
                suspension: front,
                unsprung_mass: p.front_unsprung_mass,
                tire_stiffness: p.front_tire_stiffness,
                tire_damping: p.front_tire_damping,
            },
            rear: Axle {
                suspension: rear,
                unsprung_mass: p.rear_unsprung_mass,
                tire_stiffness: p.rear_tire_stiffness,
                tire_damping: p.rear_tire_damping,
            },
            seat_position: p.seat_position,
        };
        car.validate()?;
        let system = car.system();
        let summary = HalfCarSummary::new(&body, &front, &rear, &system);
        let (hop_front, hop_rear) = car.wheel_hop_frequencies();
        let (a, b) = (body.front_distance, -body.rear_distance);
        // Static axle loads: the sprung-mass shares (Eq. 26.78) and the axle's unsprung mass.
        let loads = [
            (summary.front_mass_share + p.front_unsprung_mass) * p.gravity,
            (summary.rear_mass_share + p.rear_unsprung_mass) * p.gravity,
        ];
        let tires = [car.tire_force(FRONT), car.tire_force(REAR)];
        let deflections = [
            car.suspension_deflection(FRONT),
            car.suspension_deflection(REAR),
        ];
        let spec = half_car_comfort!(
            vr,
            v,
            HalfCar4Dof,
            car.seat_position,
            tires,
            loads,
            deflections,
        );
        let setup = LinearSetup::new(system)
            .comfort(spec)
            .state(0, vr::BODY_Z, vr::BODY_V, v)
            .state(1, vr::BODY_PITCH, vr::BODY_PITCH_RATE, v)
            .state(2, vr::WHEEL_FRONT_Z, vr::WHEEL_FRONT_V, v)
            .state(3, vr::WHEEL_REAR_Z, vr::WHEEL_REAR_V, v)
            .output(vr::BODY_A, HalfCar4Dof::heave_acceleration())
            .output(
                vr::BODY_PITCH_ACCELERATION,
                HalfCar4Dof::pitch_acceleration(),
            )
            .output(vr::BODY_FRONT_Z, HalfCar4Dof::point_displacement(a))
            .output(vr::BODY_FRONT_V, HalfCar4Dof::point_velocity(a))
            .output(vr::BODY_FRONT_A, HalfCar4Dof::point_acceleration(a))
            .output(vr::BODY_REAR_Z, HalfCar4Dof::point_displacement(b))
            .output(vr::BODY_REAR_V, HalfCar4Dof::point_velocity(b))
            .output(vr::BODY_REAR_A, HalfCar4Dof::point_acceleration(b))
            .output(
                vr::SEAT_A,
                HalfCar4Dof::point_acceleration(car.seat_position),
            )
            .output(vr::WHEEL_FRONT_A, HalfCar4Dof::wheel_acceleration(FRONT))
            .output(vr::WHEEL_REAR_A, HalfCar4Dof::wheel_acceleration(REAR))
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
            .output(vr::TIRE_FRONT_DEFLECTION, car.tire_deflection(FRONT))
            .output(vr::TIRE_FRONT_FORCE, car.tire_force(FRONT))
            .output(vr::TIRE_REAR_DEFLECTION, car.tire_deflection(REAR))
            .output(vr::TIRE_REAR_FORCE, car.tire_force(REAR))
            .calculated(vr::NATURAL_FREQUENCY_3, hz(summary.natural_frequencies[2]))
            .calculated(vr::NATURAL_FREQUENCY_4, hz(summary.natural_frequencies[3]))
            .calculated(vr::FRONT_WHEEL_HOP_FREQUENCY, hz(hop_front))
            .calculated(vr::REAR_WHEEL_HOP_FREQUENCY, hz(hop_rear));
        Ok(half_car_calculated!(vr, setup, summary))
    }
}
