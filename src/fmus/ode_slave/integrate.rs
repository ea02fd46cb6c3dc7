//! One communication step of an [`OdeSlave`]: exponential collocation when the binding gives a
//! semi-linear split, else Dormand-Prince (module documentation of `ode_slave`).

use super::{OdeBinding, OdeSlave};
use crate::fmi2::slave::Inputs;
use crate::integrate::{integrate_hybrid, OdeModel, Road};

impl<B: OdeBinding> OdeSlave<B> {
    /// The step from (t_before, x_before, memory_before), which `step` set: exponentially
    /// when the binding gives a split (a refused step goes to Dormand-Prince from the same
    /// start), else by Dormand-Prince. On failure the state is that of the start again.
    pub(super) fn integrate(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        let lines = self.road(inputs);
        let (u0, r) = (lines.value(), lines.slope());
        if let Some(stepper) = self.exponential.as_mut() {
            match B::exponential_step(&self.model, stepper, dt, &mut self.x, (u0, r)) {
                Ok(()) => {
                    self.t += dt;
                    return Ok(());
                }
                // Refused: Dormand-Prince takes the step from the same start.
                Err(_) => self.x.copy_from_slice(&self.x_before),
            }
        }
        let (t0, model) = (self.t, &self.model);
        let mut moved = lines;
        let u = &mut moved.value[..lines.len];
        let f = |tau: f64, x: &[f64], dx: &mut [f64]| {
            for j in 0..u.len() {
                u[j] = u0[j] + r[j] * (tau - t0);
            }
            model.derivatives(tau, x, &Road { value: u, slope: r }, dx);
        };
        let result = if model.switches() > 0 {
            let road = Road {
                value: u0,
                slope: r,
            };
            integrate_hybrid(&mut self.solver, model, t0, t0 + dt, &mut self.x, &road)
                .map(|_| ())
                .map_err(|e| e.to_string())
        } else {
            self.solver
                .integrate(f, t0, t0 + dt, &mut self.x)
                .map_err(|e| e.to_string())
        };
        let finite = self.x.iter().all(|v| v.is_finite());
        if let Err(e) = result.and_then(|()| match finite {
            true => Ok(()),
            false => Err("the state is no longer finite".to_string()),
        }) {
            self.x.copy_from_slice(&self.x_before);
            self.solver.set_memory(self.memory_before);
            return Err(e);
        }
        self.t = t0 + dt;
        Ok(())
    }
}
