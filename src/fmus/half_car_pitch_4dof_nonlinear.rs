//! The nonlinear variant of HalfCarPitch4DOF (issue 11, section 26.7): the same model
//! description, integrated with event location by the ODE slave whenever one nonlinear element
//! of either axle is on ([`HalfCarPitch4DofNonlinear`]); with all of them off ([`AllLinear`])
//! the linear binding steps exactly, bit for bit as before.

use super::comfort_outputs::half_car_comfort;
use super::either_slave::Choice;
use super::half_car_pitch_4dof::{axle_loads, linear_car, HalfCarPitch4DofFmu};
use super::linear_slave::LinearBinding;
use super::nonlinear_elements::{with_comfort, Elements};
use super::ode_slave::{OdeBinding, OdeSetup};
use crate::comfort::{ComfortOutput, WithComfort};
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::generated::HalfCarPitch4DOF::{vr, Parameters, DESCRIPTION};
use crate::integrate::{OdeModel, Road};
use crate::models::nonlinear::half_car::{
    airborne, wheel, wheel_rate, NonlinearAxle, NonlinearHalfCar, Output as O, DISSIPATED, THETA,
    THETA_RATE, V_S, Z_S,
};
use crate::models::nonlinear::{UnilateralTire, OUTPUT_BOUND};

/// One axle's nonlinear elements and whether its tire is unilateral.
struct Axle {
    elements: Elements,
    unilateral: bool,
}

/// Both axles' [`Axle`], by the generated field names.
fn axles(p: &Parameters) -> [Axle; 2] {
    [
        Axle {
            elements: Elements {
                axle: "front.",
                kind: p.damper_front_kind,
                c: p.front_damping_coefficient,
                mu: p.damper_front_asymmetry,
                a: p.damper_front_sqrt_force,
                b: p.damper_front_linear_deviation,
                v_b: p.damper_front_blow_off_velocity,
                table_vr: vr::DAMPER_FRONT_TABLE,
                friction: p.friction_front_force,
                bump: (p.bump_stop_front_clearance, p.bump_stop_front_stiffness),
                rebound: (
                    p.rebound_stop_front_clearance,
                    p.rebound_stop_front_stiffness,
                ),
            },
            unilateral: p.tire_front_unilateral,
        },
        Axle {
            elements: Elements {
                axle: "rear.",
                kind: p.damper_rear_kind,
                c: p.rear_damping_coefficient,
                mu: p.damper_rear_asymmetry,
                a: p.damper_rear_sqrt_force,
                b: p.damper_rear_linear_deviation,
                v_b: p.damper_rear_blow_off_velocity,
                table_vr: vr::DAMPER_REAR_TABLE,
                friction: p.friction_rear_force,
                bump: (p.bump_stop_rear_clearance, p.bump_stop_rear_stiffness),
                rebound: (p.rebound_stop_rear_clearance, p.rebound_stop_rear_stiffness),
            },
            unilateral: p.tire_rear_unilateral,
        },
    ]
}

impl Axle {
    fn all_off(&self) -> bool {
        self.elements.all_off() && !self.unilateral
    }
}

/// The linear variant unless a nonlinear element is on.
pub struct AllLinear;

impl Choice for AllLinear {
    fn first(v: &Values) -> bool {
        axles(&Parameters::from_values(v)).iter().all(Axle::all_off)
    }
}

pub struct HalfCarPitch4DofNonlinear;

impl OdeBinding for HalfCarPitch4DofNonlinear {
    type Model = WithComfort<NonlinearHalfCar>;

    fn description() -> &'static ModelDescription {
        &DESCRIPTION
    }

    fn road() -> &'static [(u32, u32)] {
        &[
            (vr::ROAD_FRONT_H, vr::ROAD_FRONT_H_DOT),
            (vr::ROAD_REAR_H, vr::ROAD_REAR_H_DOT),
        ]
    }

    /// Without comfort channels (their statistics are not bounded here), by the car's bound.
    fn outputs_bounded(model: &Self::Model, x: &[f64], road: &Road) -> bool {
        model.dimension() == model.model.dimension() && model.model.outputs_bounded(x, road)
    }

    /// The body points of the outputs within the bound.
    fn output_parameters_bounded(outputs: &[(u32, ComfortOutput<O>)]) -> bool {
        outputs.iter().all(|(_, o)| match o {
            ComfortOutput::Model(
                O::PointDisplacement(p) | O::PointVelocity(p) | O::PointAcceleration(p),
            ) => p.abs() <= OUTPUT_BOUND,
            _ => true,
        })
    }

    fn build(v: &Values) -> Result<OdeSetup<Self::Model>, String> {
        let (linear, summary) = linear_car(v)?;
        let loads = axle_loads(v, &summary);
        let p = Parameters::from_values(v);
        let elements = axles(&p);
        let linear_axles = [linear.front, linear.rear];
        let mut built = Vec::with_capacity(2);
        for j in 0..2 {
            let (e, l) = (&elements[j], &linear_axles[j]);
            built.push(NonlinearAxle {
                suspension: e
                    .elements
                    .suspension(v, l.suspension.spring_stiffness, 1.0)?,
                unsprung_mass: l.unsprung_mass,
                tire: UnilateralTire {
                    stiffness: 2.0 * l.tire_stiffness,
                    damping: 2.0 * l.tire_damping,
                    static_load: loads[j],
                },
                unilateral: e.unilateral,
            });
        }
        let rear = built.pop().expect("two axles");
        let front = built.pop().expect("two axles");
        let car = NonlinearHalfCar {
            body: linear.body,
            axles: [front, rear],
        };
        car.validate()?;
        let h = [v.get(vr::ROAD_FRONT_H), v.get(vr::ROAD_REAR_H)];
        let hd = [v.get(vr::ROAD_FRONT_H_DOT), v.get(vr::ROAD_REAR_H_DOT)];
        let road = Road {
            value: &h,
            slope: &hd,
        };
        let q = [
            vr::BODY_Z,
            vr::BODY_PITCH,
            vr::WHEEL_FRONT_Z,
            vr::WHEEL_REAR_Z,
        ]
        .map(|r| v.get(r));
        let qdot = [
            vr::BODY_V,
            vr::BODY_PITCH_RATE,
            vr::WHEEL_FRONT_V,
            vr::WHEEL_REAR_V,
        ]
        .map(|r| v.get(r));
        let x0 = car.initial_state(q, qdot, &road);
        let spec = half_car_comfort!(
            vr,
            v,
            O,
            p.seat_position,
            [O::TireForce(0), O::TireForce(1)],
            loads,
            [O::Deflection(0), O::Deflection(1)],
        );
        let outputs = outputs(
            linear.body.front_distance,
            linear.body.rear_distance,
            p.seat_position,
        );
        // The calculated parameters are the linear car's (modes, Olley's criteria).
        let linear_setup = HalfCarPitch4DofFmu::build(v)?;
        let calculated = linear_setup.calculated_values();
        Ok(with_comfort(car, &x0, &road, &spec, &outputs, calculated))
    }
}

/// Every model output of the description, with a = front axle distance, b = rear.
fn outputs(a: f64, b: f64, seat: f64) -> Vec<(u32, O)> {
    let mut out = vec![
        (vr::BODY_Z, O::State(Z_S)),
        (vr::BODY_V, O::State(V_S)),
        (vr::BODY_A, O::HeaveAcceleration),
        (vr::BODY_PITCH, O::State(THETA)),
        (vr::BODY_PITCH_RATE, O::State(THETA_RATE)),
        (vr::BODY_PITCH_ACCELERATION, O::PitchAcceleration),
        (vr::BODY_FRONT_Z, O::PointDisplacement(a)),
        (vr::BODY_FRONT_V, O::PointVelocity(a)),
        (vr::BODY_FRONT_A, O::PointAcceleration(a)),
        (vr::BODY_REAR_Z, O::PointDisplacement(-b)),
        (vr::BODY_REAR_V, O::PointVelocity(-b)),
        (vr::BODY_REAR_A, O::PointAcceleration(-b)),
        (vr::SEAT_A, O::PointAcceleration(seat)),
        (vr::SUSPENSION_DISSIPATED_ENERGY, O::State(DISSIPATED)),
    ];
    let per_axle = [
        [
            vr::WHEEL_FRONT_Z,
            vr::WHEEL_FRONT_V,
            vr::WHEEL_FRONT_A,
            vr::SUSPENSION_FRONT_DEFLECTION,
            vr::SUSPENSION_FRONT_DEFLECTION_RATE,
            vr::SUSPENSION_FRONT_FORCE,
            vr::TIRE_FRONT_DEFLECTION,
            vr::TIRE_FRONT_FORCE,
            vr::SUSPENSION_FRONT_STOP_FORCE,
            vr::SUSPENSION_FRONT_FRICTION_FORCE,
            vr::FRICTION_FRONT_STICKING,
            vr::TIRE_FRONT_TOTAL_FORCE,
            vr::TIRE_FRONT_AIRBORNE,
            vr::TIRE_FRONT_TIME_WITHOUT_CONTACT,
        ],
        [
            vr::WHEEL_REAR_Z,
            vr::WHEEL_REAR_V,
            vr::WHEEL_REAR_A,
            vr::SUSPENSION_REAR_DEFLECTION,
            vr::SUSPENSION_REAR_DEFLECTION_RATE,
            vr::SUSPENSION_REAR_FORCE,
            vr::TIRE_REAR_DEFLECTION,
            vr::TIRE_REAR_FORCE,
            vr::SUSPENSION_REAR_STOP_FORCE,
            vr::SUSPENSION_REAR_FRICTION_FORCE,
            vr::FRICTION_REAR_STICKING,
            vr::TIRE_REAR_TOTAL_FORCE,
            vr::TIRE_REAR_AIRBORNE,
            vr::TIRE_REAR_TIME_WITHOUT_CONTACT,
        ],
    ];
    for (j, vrs) in per_axle.iter().enumerate() {
        let signals = [
            O::State(wheel(j)),
            O::State(wheel_rate(j)),
            O::WheelAcceleration(j),
            O::Deflection(j),
            O::DeflectionRate(j),
            O::SuspensionForce(j),
            O::TireDeflection(j),
            O::TireForce(j),
            O::StopForce(j),
            O::FrictionForce(j),
            O::Sticking(j),
            O::TireTotalForce(j),
            O::Airborne(j),
            O::State(airborne(j)),
        ];
        out.extend(vrs.iter().copied().zip(signals));
    }
    out
}
