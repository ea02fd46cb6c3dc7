//! Roll1DOF: Eq. 26.119 (nonlinear), integrated by the ODE slave (modelDescription/Roll1DOF.xml).

use super::comfort_outputs::roll_comfort;
use super::ode_slave::{OdeBinding, OdeSetup};
use crate::comfort::{ComfortOutput, WithComfort};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::Roll1DOF::{vr, Parameters, DESCRIPTION};
use crate::integrate::{ExponentialError, ExponentialStepper, OdeModel, Road, SemiLinear};
use crate::models::roll::{Roll1Dof, RollOutput};

pub struct Roll1DofFmu;

/// Road inputs: (slope, slope rate) at the front and rear axle.
pub(crate) const ROAD: [(u32, u32); 2] = [
    (vr::ROAD_FRONT_ALPHA, vr::ROAD_FRONT_ALPHA_DOT),
    (vr::ROAD_REAR_ALPHA, vr::ROAD_REAR_ALPHA_DOT),
];

/// The body, suspensions and passenger from the generated `Parameters` of Roll1DOF or Roll3DOF,
/// by the variable names both descriptions declare (the compiler checks each has them).
macro_rules! roll_body {
    ($p:expr) => {{
        use crate::models::roll::{AxleRoll, Passenger, Roll1Dof};
        let p = &$p;
        Roll1Dof {
            sprung_mass: p.sprung_mass,
            roll_inertia: p.roll_inertia,
            cg_height: p.cg_height,
            gravity: p.gravity,
            axles: [
                AxleRoll {
                    axle_stiffness: p.front_axle_stiffness,
                    axle_damping: p.front_axle_damping,
                    spring_offset: p.front_spring_offset,
                    anti_roll_bar_stiffness: p.front_anti_roll_bar_stiffness,
                },
                AxleRoll {
                    axle_stiffness: p.rear_axle_stiffness,
                    axle_damping: p.rear_axle_damping,
                    spring_offset: p.rear_spring_offset,
                    anti_roll_bar_stiffness: p.rear_anti_roll_bar_stiffness,
                },
            ],
            passenger: Passenger {
                height: p.passenger_height,
                offset: p.passenger_offset,
            },
        }
    }};
}

/// Calculated parameters of Eqs. 26.120-26.123 of `car` (a `Roll1Dof`), by the value references
/// of the generated `vr` module given (Roll1DOF's or Roll3DOF's).
macro_rules! roll_calculated {
    ($vr:ident, $car:expr) => {{
        let car = &$car;
        let optimum = car.optimum_roll_damping(true);
        vec![
            ($vr::FRONT_ROLL_STIFFNESS, car.axles[0].roll_stiffness()),
            ($vr::REAR_ROLL_STIFFNESS, car.axles[1].roll_stiffness()),
            ($vr::FRONT_ROLL_DAMPING, car.axles[0].roll_damping()),
            ($vr::REAR_ROLL_DAMPING, car.axles[1].roll_damping()),
            ($vr::ROLL_FREQUENCY, car.roll_frequency(true)),
            (
                $vr::ROLL_FREQUENCY_WITHOUT_GRAVITY,
                car.roll_frequency(false),
            ),
            ($vr::OPTIMUM_ROLL_DAMPING, optimum),
            (
                $vr::OPTIMUM_ROLL_DAMPING_WITHOUT_GRAVITY,
                car.optimum_roll_damping(false),
            ),
            (
                $vr::ROLL_DAMPING_TO_OPTIMUM_RATIO,
                car.roll_damping() / optimum,
            ),
            ($vr::ROLL_GAIN_ON_SLOPE, car.roll_gain_on_slope()),
            ($vr::STABILITY_MARGIN, car.stability_margin()),
        ]
    }};
}

pub(crate) use {roll_body, roll_calculated};

/// The road lines at the start (slopes and their rates) of a roll FMU, front then rear.
pub(crate) fn initial_road(v: &Values) -> ([f64; 2], [f64; 2]) {
    let get = |i: usize| v.get(ROAD[i].0);
    let rate = |i: usize| v.get(ROAD[i].1);
    ([get(0), get(1)], [rate(0), rate(1)])
}

impl OdeBinding for Roll1DofFmu {
    type Model = WithComfort<Roll1Dof>;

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
        stepper.step_fixed::<Roll1Dof, 2, 2, 1>(&model.model, dt, x, u0, r)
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
        let p = Parameters::from_values(v);
        let car: Roll1Dof = roll_body!(p);
        car.validate()?;
        let (alpha, rate) = initial_road(v);
        let x0 = car.state_from(v.get(vr::BODY_ROLL), v.get(vr::BODY_ROLL_RATE), alpha);
        let spec = roll_comfort!(
            vr,
            v,
            RollOutput::PassengerLateral,
            RollOutput::PassengerVertical,
            RollOutput::RollAcceleration,
            [0, 1].map(RollOutput::SuspensionDeflection),
        );
        let model = WithComfort::new(car, &spec);
        let road = Road {
            value: &alpha,
            slope: &rate,
        };
        let x0 = model.initial_state(&x0, &road);
        let mut setup = OdeSetup::new(model, x0)
            .output(vr::BODY_ROLL, M(RollOutput::Roll))
            .output(vr::BODY_ROLL_RATE, M(RollOutput::RollRate))
            .output(vr::BODY_ROLL_ACCELERATION, M(RollOutput::RollAcceleration))
            .output(
                vr::SUSPENSION_FRONT_MOMENT,
                M(RollOutput::SuspensionMoment(0)),
            )
            .output(
                vr::SUSPENSION_REAR_MOMENT,
                M(RollOutput::SuspensionMoment(1)),
            )
            .output(
                vr::PASSENGER_LATERAL_ACCELERATION,
                M(RollOutput::PassengerLateral),
            )
            .output(
                vr::PASSENGER_VERTICAL_ACCELERATION,
                M(RollOutput::PassengerVertical),
            )
            .output(
                vr::PASSENGER_LATERAL_SPECIFIC_FORCE,
                M(RollOutput::PassengerLateralSpecificForce),
            );
        for (vr, k, figure) in spec.figures {
            setup = setup.output(vr, ComfortOutput::Figure(k, figure));
        }
        for (vr, value) in roll_calculated!(vr, car) {
            setup = setup.calculated(vr, value);
        }
        Ok(setup)
    }
}
