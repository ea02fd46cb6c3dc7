//! The nonlinear variants of QuarterCar1DOF and QuarterCar2DOF (issue 11, section 26.7): the
//! same model descriptions, integrated with event location by the ODE slave whenever one
//! nonlinear element is on ([`one_dof::QuarterCar1DofNonlinear`],
//! [`two_dof::QuarterCar2DofNonlinear`]); with all of them off ([`one_dof::AllLinear`],
//! [`two_dof::AllLinear`]) the linear bindings step exactly, bit for bit as before, with the
//! static load added to their dynamic tire force for `tire.total_force` ([`one_dof::Linear`],
//! [`two_dof::Linear`]).

use super::comfort_outputs::quarter_car_comfort;
use super::either_slave::Choice;
use super::linear_slave::LinearBinding;
use super::nonlinear_elements::{with_comfort, Elements};
use super::ode_slave::{OdeBinding, OdeSetup};
use super::quarter_car_1dof::QuarterCar1DofFmu;
use super::quarter_car_2dof::QuarterCar2DofFmu;
use super::static_load::{PlusStatic, StaticLoads};
use super::LinearSlave;
use crate::comfort::{ComfortOutput, WithComfort};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::integrate::{OdeModel, Road};
use crate::models::nonlinear::quarter_car::{AIRBORNE, DISSIPATED, V_S, V_U, Z_S, Z_U};
use crate::models::nonlinear::{
    NonlinearQuarterCar, Output as O, UnilateralTire, Wheel, OUTPUT_BOUND,
};

/// [`Elements`] from the generated `Parameters` and `vr` of either quarter car, by variable name.
macro_rules! elements {
    ($p:expr) => {{
        let p = &$p;
        Elements {
            axle: "",
            kind: p.damper_kind,
            c: p.damping_coefficient,
            mu: p.damper_asymmetry,
            a: p.damper_sqrt_force,
            b: p.damper_linear_deviation,
            v_b: p.damper_blow_off_velocity,
            table_vr: vr::DAMPER_TABLE,
            friction: p.friction_force,
            bump: (p.bump_stop_clearance, p.bump_stop_stiffness),
            rebound: (p.rebound_stop_clearance, p.rebound_stop_stiffness),
        }
    }};
}

/// `StaticLoad`: `tire.total_force` of the linear variant, W plus its `tire.force`, with W from
/// the `static_load` function, `vr` and `Parameters` in scope (either quarter car).
macro_rules! static_load_output {
    () => {
        /// `tire.total_force` of the linear variant: W plus its `tire.force`.
        pub struct StaticLoad;

        impl StaticLoads for StaticLoad {
            fn loads(v: &Values) -> Vec<(u32, f64)> {
                vec![(
                    vr::TIRE_TOTAL_FORCE,
                    static_load(&Parameters::from_values(v)),
                )]
            }
        }
    };
}

/// The outputs both quarter cars declare, from the generated `vr` module of either (`load`:
/// the static load W of `tire.total_force`).
macro_rules! common_outputs {
    ($vr:ident, $load:expr) => {
        [
            ($vr::BODY_Z, O::State(Z_S)),
            ($vr::BODY_V, O::State(V_S)),
            ($vr::BODY_A, O::BodyAcceleration),
            ($vr::SUSPENSION_DEFLECTION, O::Deflection),
            ($vr::SUSPENSION_DEFLECTION_RATE, O::DeflectionRate),
            ($vr::SUSPENSION_SPRING_FORCE, O::SpringForce),
            ($vr::SUSPENSION_DAMPER_FORCE, O::DamperForce),
            ($vr::TIRE_FORCE, O::TireForce),
            ($vr::SUSPENSION_STOP_FORCE, O::StopForce),
            ($vr::SUSPENSION_FRICTION_FORCE, O::FrictionForce),
            ($vr::FRICTION_STICKING, O::Sticking),
            ($vr::SUSPENSION_DISSIPATED_ENERGY, O::State(DISSIPATED)),
            ($vr::TIRE_TOTAL_FORCE, O::TireTotalForce($load)),
        ]
    };
}

/// Without comfort channels (their statistics are not bounded here), by the car's bound.
fn outputs_bounded(model: &WithComfort<NonlinearQuarterCar>, x: &[f64], road: &Road) -> bool {
    model.dimension() == model.model.dimension() && model.model.outputs_bounded(x, road)
}

/// The static loads of the outputs within the car's bound.
fn loads_bounded(outputs: &[(u32, ComfortOutput<O>)]) -> bool {
    outputs.iter().all(|(_, o)| match o {
        ComfortOutput::Model(O::TireTotalForce(w)) => w.abs() <= OUTPUT_BOUND,
        _ => true,
    })
}

/// The `OdeBinding` bound functions of either quarter car.
macro_rules! bounds {
    () => {
        fn outputs_bounded(model: &Self::Model, x: &[f64], road: &Road) -> bool {
            outputs_bounded(model, x, road)
        }

        fn output_parameters_bounded(outputs: &[(u32, ComfortOutput<O>)]) -> bool {
            loads_bounded(outputs)
        }
    };
}

pub mod one_dof {
    use super::*;
    use crate::generated::QuarterCar1DOF::{vr, Parameters, DESCRIPTION};

    /// The linear variant unless a nonlinear element is on.
    pub struct AllLinear;

    impl Choice for AllLinear {
        fn first(v: &Values) -> bool {
            elements!(Parameters::from_values(v)).all_off()
        }
    }

    /// W = m_s g: the static load on the road (the suspension stands on it).
    fn static_load(p: &Parameters) -> f64 {
        p.sprung_mass * p.gravity
    }

    static_load_output!();

    /// The linear variant, exact step.
    pub type Linear = PlusStatic<LinearSlave<QuarterCar1DofFmu>, StaticLoad>;

    pub struct QuarterCar1DofNonlinear;

    impl OdeBinding for QuarterCar1DofNonlinear {
        type Model = WithComfort<NonlinearQuarterCar>;

        fn description() -> &'static ModelDescription {
            &DESCRIPTION
        }

        fn road() -> &'static [(u32, u32)] {
            &[(vr::ROAD_H, vr::ROAD_H_DOT)]
        }

        bounds!();

        fn build(v: &Values) -> Result<OdeSetup<Self::Model>, String> {
            let linear = QuarterCar1DofFmu::build(v)?;
            let p = Parameters::from_values(v);
            let e = elements!(p);
            let car = NonlinearQuarterCar {
                sprung_mass: p.sprung_mass,
                suspension: e.suspension(v, p.spring_stiffness, 1.0)?,
                wheel: None,
            };
            car.validate()?;
            let (h, hd) = ([v.get(vr::ROAD_H)], [v.get(vr::ROAD_H_DOT)]);
            let road = Road {
                value: &h,
                slope: &hd,
            };
            let x0 = car.initial_state([v.get(vr::BODY_Z), 0.0], [v.get(vr::BODY_V), 0.0], &road);
            let spec = quarter_car_comfort!(
                vr,
                v,
                O::BodyAcceleration,
                O::TireForce,
                static_load(&p),
                O::DeflectionRate,
                O::Deflection,
            );
            let outputs = common_outputs!(vr, static_load(&p));
            let calculated = linear.calculated_values();
            Ok(with_comfort(car, &x0, &road, &spec, &outputs, calculated))
        }
    }
}

pub mod two_dof {
    use super::*;
    use crate::generated::QuarterCar2DOF::{vr, Parameters, DESCRIPTION};

    /// The linear variant unless a nonlinear element is on.
    pub struct AllLinear;

    impl Choice for AllLinear {
        fn first(v: &Values) -> bool {
            let p = Parameters::from_values(v);
            elements!(p).all_off() && !p.tire_unilateral
        }
    }

    /// W = (m_s + m_u) g: the static tire load.
    fn static_load(p: &Parameters) -> f64 {
        (p.sprung_mass + p.unsprung_mass) * p.gravity
    }

    static_load_output!();

    /// The linear variant, exact step.
    pub type Linear = PlusStatic<LinearSlave<QuarterCar2DofFmu>, StaticLoad>;

    pub struct QuarterCar2DofNonlinear;

    impl OdeBinding for QuarterCar2DofNonlinear {
        type Model = WithComfort<NonlinearQuarterCar>;

        fn description() -> &'static ModelDescription {
            &DESCRIPTION
        }

        fn road() -> &'static [(u32, u32)] {
            &[(vr::ROAD_H, vr::ROAD_H_DOT)]
        }

        bounds!();

        fn build(v: &Values) -> Result<OdeSetup<Self::Model>, String> {
            let linear = QuarterCar2DofFmu::build(v)?;
            let p = Parameters::from_values(v);
            let e = elements!(p);
            let wheel_rate = p.spring_stiffness * p.kinematics_gamma;
            let tau = p.kinematics_delta.sqrt();
            let car = NonlinearQuarterCar {
                sprung_mass: p.sprung_mass,
                suspension: e.suspension(v, wheel_rate, tau)?,
                wheel: Some(Wheel {
                    mass: p.unsprung_mass,
                    beta: p.kinematics_beta,
                    tire: UnilateralTire {
                        stiffness: p.tire_stiffness,
                        damping: p.tire_damping,
                        static_load: static_load(&p),
                    },
                    unilateral: p.tire_unilateral,
                }),
            };
            car.validate()?;
            let (h, hd) = ([v.get(vr::ROAD_H)], [v.get(vr::ROAD_H_DOT)]);
            let road = Road {
                value: &h,
                slope: &hd,
            };
            let x0 = car.initial_state(
                [v.get(vr::BODY_Z), v.get(vr::WHEEL_Z)],
                [v.get(vr::BODY_V), v.get(vr::WHEEL_V)],
                &road,
            );
            let spec = quarter_car_comfort!(
                vr,
                v,
                O::BodyAcceleration,
                O::TireForce,
                static_load(&p),
                O::DeflectionRate,
                O::Deflection,
            );
            // The tire's own W in tire.total_force: exactly 0 in the air (its force is -W).
            let mut outputs = common_outputs!(vr, static_load(&p)).to_vec();
            outputs.extend([
                (vr::WHEEL_Z, O::State(Z_U)),
                (vr::WHEEL_V, O::State(V_U)),
                (vr::WHEEL_A, O::WheelAcceleration),
                (vr::TIRE_DEFLECTION, O::TireDeflection),
                (vr::TIRE_AIRBORNE, O::Airborne),
                (vr::TIRE_TIME_WITHOUT_CONTACT, O::State(AIRBORNE)),
            ]);
            let calculated = linear.calculated_values();
            Ok(with_comfort(car, &x0, &road, &spec, &outputs, calculated))
        }
    }
}
