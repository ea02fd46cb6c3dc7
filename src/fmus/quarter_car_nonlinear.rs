//! The nonlinear variants of QuarterCar1DOF and QuarterCar2DOF (issue 11, section 26.7): the
//! same model descriptions, integrated with event location by the ODE slave whenever one
//! nonlinear element is on ([`one_dof::QuarterCar1DofNonlinear`],
//! [`two_dof::QuarterCar2DofNonlinear`]); with all of them off ([`one_dof::AllLinear`],
//! [`two_dof::AllLinear`]) the linear bindings step exactly, bit for bit as before.

use std::path::{Path, PathBuf};

use super::either_slave::Choice;
use super::linear_slave::LinearBinding;
use super::ode_slave::{OdeBinding, OdeSetup};
use super::quarter_car_1dof::QuarterCar1DofFmu;
use super::quarter_car_2dof::QuarterCar2DofFmu;
use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::Values;
use crate::integrate::Road;
use crate::models::nonlinear::quarter_car::{AIRBORNE, DISSIPATED, V_S, V_U, Z_S, Z_U};
use crate::models::nonlinear::{
    Coulomb, Damper, DamperTable, NonlinearQuarterCar, Output as O, Stop, Stops, Suspension,
    UnilateralTire, Wheel,
};

/// The nonlinear parameters both descriptions declare (read by the `elements!` macro).
pub struct Elements {
    pub kind: i32,
    pub c: f64,
    pub mu: f64,
    pub a: f64,
    pub b: f64,
    pub v_b: f64,
    pub friction: f64,
    pub bump: (f64, f64),
    pub rebound: (f64, f64),
    pub comfort: bool,
}

/// [`Elements`] from the generated `Parameters` of either quarter car, by variable name.
macro_rules! elements {
    ($p:expr) => {{
        let p = &$p;
        Elements {
            kind: p.damper_kind,
            c: p.damping_coefficient,
            mu: p.damper_asymmetry,
            a: p.damper_sqrt_force,
            b: p.damper_linear_deviation,
            v_b: p.damper_blow_off_velocity,
            friction: p.friction_force,
            bump: (p.bump_stop_clearance, p.bump_stop_stiffness),
            rebound: (p.rebound_stop_clearance, p.rebound_stop_stiffness),
            comfort: p.comfort_enabled,
        }
    }};
}

impl Elements {
    /// True when every nonlinear element is off (the linear model, exact step).
    pub fn all_off(&self) -> bool {
        self.kind == 0 && self.friction == 0.0 && self.bump.1 == 0.0 && self.rebound.1 == 0.0
    }

    /// The parameter that makes the model nonlinear, for messages.
    fn first_on(&self, unilateral: bool) -> &'static str {
        match () {
            _ if self.kind != 0 => "damper.kind",
            _ if self.friction != 0.0 => "friction.force",
            _ if self.bump.1 != 0.0 => "bump_stop.stiffness",
            _ if self.rebound.1 != 0.0 => "rebound_stop.stiffness",
            _ if unilateral => "tire.unilateral",
            _ => "none",
        }
    }

    /// Comfort statistics are not yet computed along a nonlinear integration.
    fn refuse_comfort(&self, unilateral: bool) -> Result<(), String> {
        if self.comfort {
            return Err(format!(
                "comfort.enabled = true is not available with a nonlinear suspension ({} is on): switch one of them off",
                self.first_on(unilateral)
            ));
        }
        Ok(())
    }

    /// The suspension at the wheel: wheel rate K gamma, damper ratio tau = sqrt(delta).
    fn suspension(
        &self,
        v: &Values,
        table_vr: u32,
        wheel_rate: f64,
        tau: f64,
    ) -> Result<Suspension, String> {
        let c = self.c;
        let damper = match self.kind {
            0 => Damper::Linear { c },
            1 => Damper::Bilinear { c, mu: self.mu },
            2 => Damper::Figure41 {
                c,
                a: self.a,
                b: self.b,
                v_b: self.v_b,
            },
            3 => Damper::Table(DamperTable::read(&table_path(v, table_vr)?)?),
            k => return Err(format!("damper.kind = {k} must be 0, 1, 2 or 3")),
        };
        let stop = |(clearance, stiffness): (f64, f64)| {
            (stiffness != 0.0).then_some(Stop {
                clearance,
                stiffness,
            })
        };
        Ok(Suspension {
            wheel_rate,
            damper,
            damper_ratio: tau,
            stops: Stops {
                bump: stop(self.bump),
                rebound: stop(self.rebound),
            },
            friction: Coulomb {
                force: self.friction,
            },
        })
    }
}

/// The CSV file named by `damper.table`: an absolute path, or a name in `resources/`.
fn table_path(v: &Values, vr: u32) -> Result<PathBuf, String> {
    let name = v.string(vr);
    if name.is_empty() {
        return Err("damper.table is empty: name a CSV file (damper.kind = 3)".into());
    }
    let path = Path::new(name);
    if path.is_absolute() {
        return Ok(path.to_path_buf());
    }
    match v.resources() {
        Some(dir) => Ok(dir.join(path)),
        None => Err(format!(
            "damper.table '{name}' is relative, but the master gave no usable resource location: give an absolute path"
        )),
    }
}

/// Outputs the linear variant reports as comfort statistics (0 here).
fn comfort_zeros<M: crate::integrate::OdeModel<Output = O>>(
    mut setup: OdeSetup<M>,
    vrs: &[u32],
) -> OdeSetup<M> {
    for vr in vrs {
        setup = setup.output(*vr, O::Zero);
    }
    setup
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

    pub struct QuarterCar1DofNonlinear;

    impl OdeBinding for QuarterCar1DofNonlinear {
        type Model = NonlinearQuarterCar;

        fn description() -> &'static ModelDescription {
            &DESCRIPTION
        }

        fn road() -> &'static [(u32, u32)] {
            &[(vr::ROAD_H, vr::ROAD_H_DOT)]
        }

        fn build(v: &Values) -> Result<OdeSetup<NonlinearQuarterCar>, String> {
            let linear = QuarterCar1DofFmu::build(v)?;
            let p = Parameters::from_values(v);
            let e = elements!(p);
            e.refuse_comfort(false)?;
            let car = NonlinearQuarterCar {
                sprung_mass: p.sprung_mass,
                suspension: e.suspension(v, vr::DAMPER_TABLE, p.spring_stiffness, 1.0)?,
                wheel: None,
            };
            car.validate()?;
            let (h, hd) = ([v.get(vr::ROAD_H)], [v.get(vr::ROAD_H_DOT)]);
            let road = Road {
                value: &h,
                slope: &hd,
            };
            let x0 = car.initial_state([v.get(vr::BODY_Z), 0.0], [v.get(vr::BODY_V), 0.0], &road);
            let mut setup = OdeSetup::new(car, x0)
                .output(vr::BODY_Z, O::State(Z_S))
                .output(vr::BODY_V, O::State(V_S))
                .output(vr::BODY_A, O::BodyAcceleration)
                .output(vr::SUSPENSION_DEFLECTION, O::Deflection)
                .output(vr::SUSPENSION_DEFLECTION_RATE, O::DeflectionRate)
                .output(vr::SUSPENSION_SPRING_FORCE, O::SpringForce)
                .output(vr::SUSPENSION_DAMPER_FORCE, O::DamperForce)
                .output(vr::TIRE_FORCE, O::TireForce)
                .output(vr::SUSPENSION_STOP_FORCE, O::StopForce)
                .output(vr::SUSPENSION_FRICTION_FORCE, O::FrictionForce)
                .output(vr::FRICTION_STICKING, O::Sticking)
                .output(vr::SUSPENSION_DISSIPATED_ENERGY, O::State(DISSIPATED));
            setup = comfort_zeros(setup, &comfort_vrs());
            for (vr, value) in linear.calculated_values() {
                setup = setup.calculated(*vr, *value);
            }
            Ok(setup)
        }
    }

    fn comfort_vrs() -> [u32; 9] {
        [
            vr::COMFORT_BODY_A_W,
            vr::COMFORT_BODY_A_W_RMS,
            vr::COMFORT_BODY_MTVV,
            vr::COMFORT_BODY_VDV,
            vr::COMFORT_BODY_A_RMS,
            vr::TIRE_FORCE_RMS,
            vr::SUSPENSION_TRAVEL_ACCUMULATED,
            vr::SUSPENSION_TRAVEL_MAX_JOUNCE,
            vr::SUSPENSION_TRAVEL_MAX_REBOUND,
        ]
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

    pub struct QuarterCar2DofNonlinear;

    impl OdeBinding for QuarterCar2DofNonlinear {
        type Model = NonlinearQuarterCar;

        fn description() -> &'static ModelDescription {
            &DESCRIPTION
        }

        fn road() -> &'static [(u32, u32)] {
            &[(vr::ROAD_H, vr::ROAD_H_DOT)]
        }

        fn build(v: &Values) -> Result<OdeSetup<NonlinearQuarterCar>, String> {
            let linear = QuarterCar2DofFmu::build(v)?;
            let p = Parameters::from_values(v);
            let e = elements!(p);
            e.refuse_comfort(p.tire_unilateral)?;
            let wheel_rate = p.spring_stiffness * p.kinematics_gamma;
            let tau = p.kinematics_delta.sqrt();
            let car = NonlinearQuarterCar {
                sprung_mass: p.sprung_mass,
                suspension: e.suspension(v, vr::DAMPER_TABLE, wheel_rate, tau)?,
                wheel: Some(Wheel {
                    mass: p.unsprung_mass,
                    beta: p.kinematics_beta,
                    tire: UnilateralTire {
                        stiffness: p.tire_stiffness,
                        damping: p.tire_damping,
                        static_load: (p.sprung_mass + p.unsprung_mass) * p.gravity,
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
            let mut setup = OdeSetup::new(car, x0)
                .output(vr::BODY_Z, O::State(Z_S))
                .output(vr::BODY_V, O::State(V_S))
                .output(vr::BODY_A, O::BodyAcceleration)
                .output(vr::WHEEL_Z, O::State(Z_U))
                .output(vr::WHEEL_V, O::State(V_U))
                .output(vr::WHEEL_A, O::WheelAcceleration)
                .output(vr::SUSPENSION_DEFLECTION, O::Deflection)
                .output(vr::SUSPENSION_DEFLECTION_RATE, O::DeflectionRate)
                .output(vr::SUSPENSION_SPRING_FORCE, O::SpringForce)
                .output(vr::SUSPENSION_DAMPER_FORCE, O::DamperForce)
                .output(vr::TIRE_DEFLECTION, O::TireDeflection)
                .output(vr::TIRE_FORCE, O::TireForce)
                .output(vr::SUSPENSION_STOP_FORCE, O::StopForce)
                .output(vr::SUSPENSION_FRICTION_FORCE, O::FrictionForce)
                .output(vr::FRICTION_STICKING, O::Sticking)
                .output(vr::SUSPENSION_DISSIPATED_ENERGY, O::State(DISSIPATED))
                .output(vr::TIRE_TOTAL_FORCE, O::TireTotalForce)
                .output(vr::TIRE_AIRBORNE, O::Airborne)
                .output(vr::TIRE_TIME_WITHOUT_CONTACT, O::State(AIRBORNE));
            setup = comfort_zeros(setup, &comfort_vrs());
            for (vr, value) in linear.calculated_values() {
                setup = setup.calculated(*vr, *value);
            }
            Ok(setup)
        }
    }

    fn comfort_vrs() -> [u32; 9] {
        [
            vr::COMFORT_BODY_A_W,
            vr::COMFORT_BODY_A_W_RMS,
            vr::COMFORT_BODY_MTVV,
            vr::COMFORT_BODY_VDV,
            vr::COMFORT_BODY_A_RMS,
            vr::TIRE_FORCE_RMS,
            vr::SUSPENSION_TRAVEL_ACCUMULATED,
            vr::SUSPENSION_TRAVEL_MAX_JOUNCE,
            vr::SUSPENSION_TRAVEL_MAX_REBOUND,
        ]
    }
}
