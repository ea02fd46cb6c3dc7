//! Roll1DOF: Eq. 26.119 (nonlinear), integrated by the ODE slave (modelDescription/Roll1DOF.xml).

use super::ode_slave::{OdeBinding, OdeSetup};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::Roll1DOF::{vr, DESCRIPTION};
use crate::models::roll::{AxleRoll, Passenger, Roll1Dof, RollOutput};

pub struct Roll1DofFmu;

/// Road inputs of both roll FMUs: (slope, slope rate) at the front and rear axle.
pub const ROAD: [(u32, u32); 2] = [
    (vr::ROAD_FRONT_ALPHA, vr::ROAD_FRONT_ALPHA_DOT),
    (vr::ROAD_REAR_ALPHA, vr::ROAD_REAR_ALPHA_DOT),
];

/// The body, suspensions and passenger from the variables shared by Roll1DOF and Roll3DOF
/// (same value references in both descriptions).
pub fn body(v: &Values) -> Roll1Dof {
    let axle = |k, c, d, b| AxleRoll {
        axle_stiffness: v.get(k),
        axle_damping: v.get(c),
        spring_offset: v.get(d),
        anti_roll_bar_stiffness: v.get(b),
    };
    Roll1Dof {
        sprung_mass: v.get(vr::SPRUNG_MASS),
        roll_inertia: v.get(vr::ROLL_INERTIA),
        cg_height: v.get(vr::CG_HEIGHT),
        gravity: v.get(vr::GRAVITY),
        axles: [
            axle(
                vr::FRONT_AXLE_STIFFNESS,
                vr::FRONT_AXLE_DAMPING,
                vr::FRONT_SPRING_OFFSET,
                vr::FRONT_ANTI_ROLL_BAR_STIFFNESS,
            ),
            axle(
                vr::REAR_AXLE_STIFFNESS,
                vr::REAR_AXLE_DAMPING,
                vr::REAR_SPRING_OFFSET,
                vr::REAR_ANTI_ROLL_BAR_STIFFNESS,
            ),
        ],
        passenger: Passenger {
            height: v.get(vr::PASSENGER_HEIGHT),
            offset: v.get(vr::PASSENGER_OFFSET),
        },
    }
}

/// Calculated parameters of Eqs. 26.120-26.123 (same value references in both FMUs).
pub fn calculated(car: &Roll1Dof) -> Vec<(u32, f64)> {
    let optimum = car.optimum_roll_damping(true);
    vec![
        (vr::FRONT_ROLL_STIFFNESS, car.axles[0].roll_stiffness()),
        (vr::REAR_ROLL_STIFFNESS, car.axles[1].roll_stiffness()),
        (vr::FRONT_ROLL_DAMPING, car.axles[0].roll_damping()),
        (vr::REAR_ROLL_DAMPING, car.axles[1].roll_damping()),
        (vr::ROLL_FREQUENCY, car.roll_frequency(true)),
        (
            vr::ROLL_FREQUENCY_WITHOUT_GRAVITY,
            car.roll_frequency(false),
        ),
        (vr::OPTIMUM_ROLL_DAMPING, optimum),
        (
            vr::OPTIMUM_ROLL_DAMPING_WITHOUT_GRAVITY,
            car.optimum_roll_damping(false),
        ),
        (
            vr::ROLL_DAMPING_TO_OPTIMUM_RATIO,
            car.roll_damping() / optimum,
        ),
        (vr::ROLL_GAIN_ON_SLOPE, car.roll_gain_on_slope()),
        (vr::STABILITY_MARGIN, car.stability_margin()),
    ]
}

impl OdeBinding for Roll1DofFmu {
    type Model = Roll1Dof;

    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &ROAD
    }

    fn build(v: &Values) -> Result<OdeSetup<Roll1Dof>, String> {
        let car = body(v);
        car.validate()?;
        let alpha = [v.get(vr::ROAD_FRONT_ALPHA), v.get(vr::ROAD_REAR_ALPHA)];
        let x0 = car.state_from(v.get(vr::BODY_ROLL), v.get(vr::BODY_ROLL_RATE), alpha);
        let mut setup = OdeSetup::new(car, x0.to_vec())
            .output(vr::BODY_ROLL, RollOutput::Roll)
            .output(vr::BODY_ROLL_RATE, RollOutput::RollRate)
            .output(vr::BODY_ROLL_ACCELERATION, RollOutput::RollAcceleration)
            .output(vr::SUSPENSION_FRONT_MOMENT, RollOutput::SuspensionMoment(0))
            .output(vr::SUSPENSION_REAR_MOMENT, RollOutput::SuspensionMoment(1))
            .output(
                vr::PASSENGER_LATERAL_ACCELERATION,
                RollOutput::PassengerLateral,
            )
            .output(
                vr::PASSENGER_VERTICAL_ACCELERATION,
                RollOutput::PassengerVertical,
            )
            .output(
                vr::PASSENGER_LATERAL_SPECIFIC_FORCE,
                RollOutput::PassengerLateralSpecificForce,
            );
        for (vr, value) in calculated(&car) {
            setup = setup.calculated(vr, value);
        }
        Ok(setup)
    }
}
