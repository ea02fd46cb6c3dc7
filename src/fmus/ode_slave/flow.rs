//! Output derivatives of an [`OdeSlave`] by central differences along the flow and in the road
//! inputs (module documentation of `ode_slave`).

use super::{OdeBinding, OdeSlave, OutputOf, FLOW_STEP, FLOW_STEP_2, INPUT_STEP};
use crate::fmi2::slave::Inputs;
use crate::integrate::{OdeModel, Road};

impl<B: OdeBinding> OdeSlave<B> {
    /// Value of `o` at the point reached from (t, x, u) by moving `e` along the flow.
    pub(super) fn along_flow(
        &self,
        o: OutputOf<B::Model>,
        e: f64,
        order: u32,
        x: &[f64],
        u: &[f64],
        r: &[f64],
    ) -> f64 {
        let mut dx = vec![0.0; x.len()];
        let road = Road { value: u, slope: r };
        self.model.derivatives(self.t, x, &road, &mut dx);
        let xs: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + e * d).collect();
        let us: Vec<f64> = u.iter().zip(r).map(|(u, r)| u + e * r).collect();
        if order == 0 {
            self.value(o, self.t + e, &xs, &us, r)
        } else {
            self.flow_derivative(o, &xs, &us, r)
        }
    }

    /// dy/dt by a central difference along the flow (module documentation).
    pub(super) fn flow_derivative(
        &self,
        o: OutputOf<B::Model>,
        x: &[f64],
        u: &[f64],
        r: &[f64],
    ) -> f64 {
        self.central_along_flow(o, FLOW_STEP, 0, x, u, r)
    }

    /// d²y/dt²: the central difference of dy/dt along the flow.
    pub(super) fn flow_second_derivative(
        &self,
        o: OutputOf<B::Model>,
        x: &[f64],
        u: &[f64],
        r: &[f64],
    ) -> f64 {
        self.central_along_flow(o, FLOW_STEP_2, 1, x, u, r)
    }

    /// The central difference over ±`e` along the flow of `o` (`order` 0) or of its dy/dt
    /// (`order` 1).
    fn central_along_flow(
        &self,
        o: OutputOf<B::Model>,
        e: f64,
        order: u32,
        x: &[f64],
        u: &[f64],
        r: &[f64],
    ) -> f64 {
        (self.along_flow(o, e, order, x, u, r) - self.along_flow(o, -e, order, x, u, r)) / (2.0 * e)
    }

    /// d y / d u_j (`slope` false) or d y / d r_j (`slope` true) by a central difference.
    pub(super) fn input_partial(
        &self,
        o: OutputOf<B::Model>,
        j: usize,
        slope: bool,
        inputs: &Inputs,
    ) -> f64 {
        let lines = self.road(inputs);
        let base = if slope {
            lines.slope[j]
        } else {
            lines.value[j]
        };
        let d = INPUT_STEP * base.abs().max(1.0);
        let shifted = |s: f64| {
            let mut shifted = lines;
            if slope {
                shifted.slope[j] += s
            } else {
                shifted.value[j] += s
            }
            self.value(o, self.t, &self.x, shifted.value(), shifted.slope())
        };
        (shifted(d) - shifted(-d)) / (2.0 * d)
    }
}
