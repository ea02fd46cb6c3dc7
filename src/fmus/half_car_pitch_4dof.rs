//! HalfCarPitch4DOF: Eq. 26.112 (modelDescription/HalfCarPitch4DOF.xml), the linear variant
//! (every nonlinear element off, exact step); the nonlinear one is in
//! `half_car_pitch_4dof_nonlinear.rs`.

use super::half_car_common::{
    body_static_loads, half_car_calculated, half_car_parameters, linear_half_car_comfort,
    static_loads,
};
use super::linear_slave::{LinearBinding, LinearSetup, LinearSlave};
use super::static_load::{PlusStatic, StaticLoads};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::HalfCarPitch4DOF::{vr, Parameters, DESCRIPTION};
use crate::linear::{Observation, SecondOrderSystem};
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
        let (car, system, summary) = linear_car_and_system(v)?;
        let body = car.body;
        let (hop_front, hop_rear) =
            car.wheel_hop_frequencies_from(&summary.natural_frequencies, &summary.mode_shapes);
        let (a, b) = (body.front_distance, -body.rear_distance);
        let spec = linear_half_car_comfort!(vr, v, HalfCar4Dof, car, axle_loads(v, &summary));
        let zero = || Observation::zero(4, 2);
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
            // The nonlinear elements' outputs (issue 11) are 0 with all of them off; the total
            // tire loads are the dynamic ones here, `WithStaticLoads` adds the static loads.
            .output(vr::SUSPENSION_FRONT_STOP_FORCE, zero())
            .output(vr::SUSPENSION_FRONT_FRICTION_FORCE, zero())
            .output(vr::FRICTION_FRONT_STICKING, zero())
            .output(vr::TIRE_FRONT_TOTAL_FORCE, car.tire_force(FRONT))
            .output(vr::TIRE_FRONT_AIRBORNE, zero())
            .output(vr::TIRE_FRONT_TIME_WITHOUT_CONTACT, zero())
            .output(vr::SUSPENSION_REAR_STOP_FORCE, zero())
            .output(vr::SUSPENSION_REAR_FRICTION_FORCE, zero())
            .output(vr::FRICTION_REAR_STICKING, zero())
            .output(vr::TIRE_REAR_TOTAL_FORCE, car.tire_force(REAR))
            .output(vr::TIRE_REAR_AIRBORNE, zero())
            .output(vr::TIRE_REAR_TIME_WITHOUT_CONTACT, zero())
            .output(vr::SUSPENSION_DISSIPATED_ENERGY, zero())
            .calculated(vr::NATURAL_FREQUENCY_3, hz(summary.natural_frequencies[2]))
            .calculated(vr::NATURAL_FREQUENCY_4, hz(summary.natural_frequencies[3]))
            .calculated(vr::FRONT_WHEEL_HOP_FREQUENCY, hz(hop_front))
            .calculated(vr::REAR_WHEEL_HOP_FREQUENCY, hz(hop_rear));
        Ok(half_car_calculated!(vr, setup, summary))
    }
}

/// The linear car of the current values (checked) and its summary.
pub fn linear_car(v: &Values) -> Result<(HalfCar4Dof, HalfCarSummary), String> {
    linear_car_and_system(v).map(|(car, _, summary)| (car, summary))
}

/// [`linear_car`] with the car's system, formed once for both (issue 13, set-up).
fn linear_car_and_system(
    v: &Values,
) -> Result<(HalfCar4Dof, SecondOrderSystem, HalfCarSummary), String> {
    let p = Parameters::from_values(v);
    let (body, front, rear) = half_car_parameters!(p);
    let axle = |suspension, unsprung_mass, tire_stiffness, tire_damping| Axle {
        suspension,
        unsprung_mass,
        tire_stiffness,
        tire_damping,
    };
    let car = HalfCar4Dof {
        body,
        front: axle(
            front,
            p.front_unsprung_mass,
            p.front_tire_stiffness,
            p.front_tire_damping,
        ),
        rear: axle(
            rear,
            p.rear_unsprung_mass,
            p.rear_tire_stiffness,
            p.rear_tire_damping,
        ),
        seat_position: p.seat_position,
    };
    car.validate()?;
    let system = car.system();
    let summary = HalfCarSummary::new(&body, &front, &rear, &system);
    Ok((car, system, summary))
}

/// The static axle loads (front, rear) of the current values and their car's summary.
pub fn axle_loads(v: &Values, summary: &HalfCarSummary) -> [f64; 2] {
    let p = Parameters::from_values(v);
    let unsprung = [p.front_unsprung_mass, p.rear_unsprung_mass];
    static_loads(summary, unsprung, p.gravity)
}

/// The static axle loads added to `tire.front.total_force` and `tire.rear.total_force` of the
/// linear variant (an observation has no constant term).
pub struct AxleLoads;

impl StaticLoads for AxleLoads {
    /// Called after the linear slave configured from the same values, so the car is valid; the
    /// loads need the body alone (not the car's modes: issue 13, set-up).
    fn loads(v: &Values) -> Vec<(u32, f64)> {
        let p = Parameters::from_values(v);
        let (body, _, _) = half_car_parameters!(p);
        let unsprung = [p.front_unsprung_mass, p.rear_unsprung_mass];
        let [front, rear] = body_static_loads(&body, unsprung, p.gravity);
        vec![
            (vr::TIRE_FRONT_TOTAL_FORCE, front),
            (vr::TIRE_REAR_TOTAL_FORCE, rear),
        ]
    }
}

/// The linear variant: every output, the step and the state are the linear slave's, bit for
/// bit, with the static axle loads in the total tire forces.
pub type WithStaticLoads = PlusStatic<LinearSlave<HalfCarPitch4DofFmu>, AxleLoads>;
