//! The nonlinear elements of one suspension (section 26.7: damper kinds, end stops, Coulomb
//! friction) from the parameters the nonlinear bindings declare, shared by the quarter cars
//! (`quarter_car_nonlinear`) and the half car (`half_car_pitch_4dof_nonlinear`), and their ODE
//! setup with the comfort channels ([`with_comfort`]).

use super::ode_slave::OdeSetup;
use crate::comfort::{ComfortOutput, ComfortSpec, WithComfort};
use crate::fmi2::slave::Values;
use crate::integrate::{OdeModel, Road};
use crate::models::nonlinear::{Coulomb, Damper, DamperTable, Stop, Stops, Suspension};

/// One suspension's nonlinear parameters (read from the generated `Parameters` by the bindings).
pub(crate) struct Elements {
    /// The variable names' infix after `damper.`: `""` (quarter cars) or `"front."`, `"rear."`.
    pub axle: &'static str,
    pub kind: i32,
    pub c: f64,
    pub mu: f64,
    pub a: f64,
    pub b: f64,
    pub v_b: f64,
    /// The value reference of the `damper.<axle>table` string.
    pub table_vr: u32,
    pub friction: f64,
    pub bump: (f64, f64),
    pub rebound: (f64, f64),
}

impl Elements {
    /// True when every element is off (the linear suspension, exact step).
    pub fn all_off(&self) -> bool {
        self.kind == 0 && self.friction == 0.0 && self.bump.1 == 0.0 && self.rebound.1 == 0.0
    }

    /// The damper of `damper.<axle>kind`: linear, bilinear, figure 4.1 or a CSV table.
    fn damper(&self, v: &Values) -> Result<Damper, String> {
        let (c, axle) = (self.c, self.axle);
        Ok(match self.kind {
            0 => Damper::Linear { c },
            1 => Damper::Bilinear { c, mu: self.mu },
            2 => Damper::Figure41 {
                c,
                a: self.a,
                b: self.b,
                v_b: self.v_b,
            },
            3 => {
                // An absolute path, or a name in `resources/`.
                let variable = format!("damper.{axle}table");
                let name = v.string(self.table_vr);
                if name.is_empty() {
                    return Err(format!(
                        "{variable} is empty: name a CSV file (damper.{axle}kind = 3)"
                    ));
                }
                Damper::Table(DamperTable::read(&v.resource_file(name, &variable)?)?)
            }
            k => return Err(format!("damper.{axle}kind = {k} must be 0, 1, 2 or 3")),
        })
    }

    /// The suspension at the wheel: wheel rate K gamma, damper ratio tau = sqrt(delta).
    pub fn suspension(&self, v: &Values, wheel_rate: f64, tau: f64) -> Result<Suspension, String> {
        let stop = |(clearance, stiffness): (f64, f64)| {
            (stiffness != 0.0).then_some(Stop {
                clearance,
                stiffness,
            })
        };
        Ok(Suspension {
            wheel_rate,
            damper: self.damper(v)?,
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

/// The nonlinear car with the comfort channels of `spec` (issue 10: the filters and
/// accumulators integrated with the car, `crate::comfort::ode`), its initial state from the car's
/// `x0`, the outputs of the figures and the linear variant's calculated parameters.
pub(crate) fn with_comfort<M: OdeModel>(
    car: M,
    x0: &[f64],
    road: &Road,
    spec: &ComfortSpec<M::Output>,
    outputs: &[(u32, M::Output)],
    calculated: &[(u32, f64)],
) -> OdeSetup<WithComfort<M>> {
    let model = WithComfort::new(car, spec);
    let x0 = model.initial_state(x0, road);
    let mut setup = OdeSetup::new(model, x0);
    for (vr, o) in outputs {
        setup = setup.output(*vr, ComfortOutput::Model(*o));
    }
    for (vr, k, figure) in &spec.figures {
        setup = setup.output(*vr, ComfortOutput::Figure(*k, *figure));
    }
    for (vr, value) in calculated {
        setup = setup.calculated(*vr, *value);
    }
    setup
}
