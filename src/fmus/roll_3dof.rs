//! Roll3DOF: Eq. 26.127 (modelDescription/Roll3DOF.xml). Exact linear stepping when both
//! unsprung roll inertias are positive; with one of them zero (Eq. 26.128, the default of
//! Example 26.12) the first-order model of `models::roll::three_dof` on the ODE slave.

use super::comfort_outputs::{roll_comfort, roll_tire_comfort};
use super::either_slave::Choice;
use super::linear_slave::{LinearBinding, LinearSetup};
use super::ode_slave::{OdeBinding, OdeSetup};
use super::roll_1dof::{initial_road, roll_body, roll_calculated};
use crate::comfort::{ComfortOutput, WithComfort};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::Roll3DOF::{vr, Parameters, DESCRIPTION};
use crate::integrate::{ExponentialError, ExponentialStepper, OdeModel, Road, SemiLinear};
use crate::models::roll::{Roll3Dof, Roll3DofOutput as O, TireRoll};

/// Road inputs: (slope, slope rate) at the front and rear axle.
const ROAD: [(u32, u32); 2] = [
    (vr::ROAD_FRONT_ALPHA, vr::ROAD_FRONT_ALPHA_DOT),
    (vr::ROAD_REAR_ALPHA, vr::ROAD_REAR_ALPHA_DOT),
];

fn model(v: &Values) -> Result<Roll3Dof, String> {
    let p = Parameters::from_values(v);
    let car = Roll3Dof {
        body: roll_body!(p),
        tires: [
            TireRoll {
                tire_stiffness: p.front_tire_stiffness,
                tire_damping: p.front_tire_damping,
                track: p.front_track,
                unsprung_roll_inertia: p.front_unsprung_roll_inertia,
            },
            TireRoll {
                tire_stiffness: p.rear_tire_stiffness,
                tire_damping: p.rear_tire_damping,
                track: p.rear_track,
                unsprung_roll_inertia: p.rear_unsprung_roll_inertia,
            },
        ],
    };
    car.validate()?;
    Ok(car)
}

/// (value reference, output) of every output but the states.
const OUTPUTS: [(u32, O); 10] = [
    (vr::BODY_ROLL_ACCELERATION, O::RollAcceleration),
    (vr::SUSPENSION_FRONT_MOMENT, O::SuspensionMoment(0)),
    (vr::SUSPENSION_REAR_MOMENT, O::SuspensionMoment(1)),
    (vr::TIRE_FRONT_MOMENT, O::TireMoment(0)),
    (vr::TIRE_REAR_MOMENT, O::TireMoment(1)),
    (vr::PASSENGER_LATERAL_ACCELERATION, O::PassengerLateral),
    (vr::PASSENGER_VERTICAL_ACCELERATION, O::PassengerVertical),
    (
        vr::PASSENGER_LATERAL_SPECIFIC_FORCE,
        O::PassengerLateralSpecificForce,
    ),
    (vr::WHEEL_FRONT_ROLL, O::WheelRoll(0)),
    (vr::WHEEL_REAR_ROLL, O::WheelRoll(1)),
];

fn all_calculated(car: &Roll3Dof) -> Vec<(u32, f64)> {
    let mut c = roll_calculated!(vr, car.body);
    // Eq. 26.122 with the tires in series replaces the suspension-only gain.
    c.retain(|(v, _)| *v != vr::ROLL_GAIN_ON_SLOPE);
    c.extend([
        (vr::ROLL_GAIN_ON_SLOPE, car.roll_gain_on_slope()),
        (vr::FRONT_TIRE_ROLL_STIFFNESS, car.tires[0].roll_stiffness()),
        (vr::REAR_TIRE_ROLL_STIFFNESS, car.tires[1].roll_stiffness()),
        (vr::FRONT_TIRE_ROLL_DAMPING, car.tires[0].roll_damping()),
        (vr::REAR_TIRE_ROLL_DAMPING, car.tires[1].roll_damping()),
        (
            vr::STABILITY_MARGIN_WITH_TIRES,
            car.stability_margin_with_tires(),
        ),
        (
            vr::ROLL_FREQUENCY_WITH_TIRES,
            car.roll_frequency_with_tires(),
        ),
    ]);
    c
}

/// Exact linear stepping of Eq. 26.127 (both unsprung inertias > 0).
pub struct Roll3DofLinearFmu;

impl LinearBinding for Roll3DofLinearFmu {
    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &ROAD
    }

    fn build(v: &Values) -> Result<LinearSetup, String> {
        let car = model(v)?;
        let spec = roll_comfort!(
            vr,
            v,
            car.observation(O::PassengerLateral),
            car.observation(O::PassengerVertical),
            car.observation(O::RollAcceleration),
            [0, 1].map(|i| car.observation(O::SuspensionDeflection(i))),
        );
        let spec = roll_tire_comfort!(
            vr,
            spec,
            [0, 1].map(|i| car.observation(O::TireMoment(i))),
            car.tires.map(|t| t.track),
        );
        let mut setup = LinearSetup::new(car.system())
            .comfort(spec)
            .state(0, vr::BODY_ROLL, vr::BODY_ROLL_RATE, v)
            .state(1, vr::WHEEL_FRONT_ROLL, vr::WHEEL_FRONT_ROLL_RATE, v)
            .state(2, vr::WHEEL_REAR_ROLL, vr::WHEEL_REAR_ROLL_RATE, v);
        for (vr, o) in OUTPUTS
            .iter()
            .filter(|(_, o)| !matches!(o, O::WheelRoll(_)))
        {
            setup = setup.output(*vr, car.observation(*o));
        }
        for (vr, value) in all_calculated(&car) {
            setup = setup.calculated(vr, value);
        }
        Ok(setup)
    }
}

/// The first-order model (some unsprung inertia zero, Eq. 26.128).
pub struct Roll3DofReducedFmu;

impl OdeBinding for Roll3DofReducedFmu {
    type Model = WithComfort<Roll3Dof>;

    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &ROAD
    }

    /// Without comfort outputs (the default) the model alone is the state: exponential
    /// stepping. With them, Dormand-Prince integrates the model and the statistics together.
    fn semilinear(model: &Self::Model) -> Option<&dyn SemiLinear> {
        let alone = model.dimension() == SemiLinear::dimension(&model.model);
        alone.then_some(&model.model as &dyn SemiLinear)
    }

    /// The model's own split, its dimensions as constants.
    fn exponential_step(
        model: &Self::Model,
        stepper: &mut ExponentialStepper,
        dt: f64,
        x: &mut [f64],
        (u0, r): (&[f64], &[f64]),
    ) -> Result<(), ExponentialError> {
        stepper.step_fixed::<Roll3Dof, 6, 2, 0>(&model.model, dt, x, u0, r)
    }

    /// Without comfort outputs: the model's bound (the comfort figures are then 0), its
    /// parameters' part checked once (`model_parameters_bounded`).
    fn outputs_bounded(model: &Self::Model, x: &[f64], road: &Road) -> bool {
        Self::semilinear(model).is_some() && model.model.state_bounded(x, road)
    }

    /// The model's parameters, for `outputs_bounded`.
    fn model_parameters_bounded(model: &Self::Model) -> bool {
        model.model.parameters_bounded()
    }

    fn build(v: &Values) -> Result<OdeSetup<Self::Model>, String> {
        use ComfortOutput::Model as M;
        let car = model(v)?;
        let phi = [vr::BODY_ROLL, vr::WHEEL_FRONT_ROLL, vr::WHEEL_REAR_ROLL].map(|r| v.get(r));
        let rate = [
            vr::BODY_ROLL_RATE,
            vr::WHEEL_FRONT_ROLL_RATE,
            vr::WHEEL_REAR_ROLL_RATE,
        ]
        .map(|r| v.get(r));
        let (alpha, alpha_rate) = initial_road(v);
        let spec = roll_comfort!(
            vr,
            v,
            O::PassengerLateral,
            O::PassengerVertical,
            O::RollAcceleration,
            [0, 1].map(O::SuspensionDeflection),
        );
        let spec = roll_tire_comfort!(
            vr,
            spec,
            [0, 1].map(O::TireMoment),
            car.tires.map(|t| t.track),
        );
        let calculated = all_calculated(&car);
        let x0 = car.state_from(phi, rate, alpha);
        let model = WithComfort::new(car, &spec);
        let road = Road {
            value: &alpha,
            slope: &alpha_rate,
        };
        let x0 = model.initial_state(&x0, &road);
        let mut setup = OdeSetup::new(model, x0)
            .output(vr::BODY_ROLL, M(O::Roll))
            .output(vr::BODY_ROLL_RATE, M(O::RollRate))
            .output(vr::WHEEL_FRONT_ROLL_RATE, M(O::WheelRollRate(0)))
            .output(vr::WHEEL_REAR_ROLL_RATE, M(O::WheelRollRate(1)));
        for (vr, o) in OUTPUTS {
            setup = setup.output(vr, M(o));
        }
        for (vr, k, figure) in spec.figures {
            setup = setup.output(vr, ComfortOutput::Figure(k, figure));
        }
        for (vr, value) in calculated {
            setup = setup.calculated(vr, value);
        }
        Ok(setup)
    }
}

/// Linear when both unsprung roll inertias are positive.
pub struct HasUnsprungInertia;

impl Choice for HasUnsprungInertia {
    fn first(v: &Values) -> bool {
        let p = Parameters::from_values(v);
        p.front_unsprung_roll_inertia > 0.0 && p.rear_unsprung_roll_inertia > 0.0
    }
}
