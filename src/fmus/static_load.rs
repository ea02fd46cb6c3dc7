//! A slave whose outputs are another slave's plus constants fixed at configuration: the total
//! tire load of the linear quarter cars, the static load W plus the linear system's dynamic
//! force (an `Observation` has no constant term, and W does not change the exact step).

use std::marker::PhantomData;

use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::{Inputs, Slave, Values};

/// The constants a binding adds to some outputs of its slave.
pub trait StaticLoads: 'static {
    /// (output value reference, constant added to it) for the current values.
    fn loads(values: &Values) -> Vec<(u32, f64)>;
}

/// `S` with the constants of `L` added to their outputs.
pub struct PlusStatic<S: Slave, L: StaticLoads> {
    inner: S,
    loads: Vec<(u32, f64)>,
    _loads: PhantomData<L>,
}

/// Above this magnitude a constant could overflow a finite output (a finite y plus a c below
/// it rounds to a finite number: the spacing of doubles near f64::MAX is about 2e292).
const SAFE_CONSTANT: f64 = 1e290;

impl<S: Slave, L: StaticLoads> PlusStatic<S, L> {
    /// The constant added to output `vr`, if any.
    #[inline]
    fn constant(&self, vr: u32) -> Option<f64> {
        self.loads.iter().find(|(v, _)| *v == vr).map(|(_, c)| *c)
    }
}

impl<S: Slave, L: StaticLoads> Slave for PlusStatic<S, L> {
    fn description() -> &'static ModelDescription {
        S::description()
    }

    fn rate_inputs() -> &'static [(u32, u32)] {
        S::rate_inputs()
    }

    fn configure(values: &Values, tolerance: Option<f64>) -> Result<Self, String> {
        let inner = S::configure(values, tolerance)?;
        let loads = L::loads(values);
        S::description().check_evaluated(loads.iter().map(|(vr, _)| *vr))?;
        if let Some((vr, c)) = loads.iter().find(|(_, c)| !c.is_finite()) {
            return Err(format!("the static load {c} of output {vr} is not finite"));
        }
        Ok(PlusStatic {
            inner,
            loads,
            _loads: PhantomData,
        })
    }

    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)> {
        self.inner.take_calculated_parameters()
    }

    #[inline(always)]
    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        // As `evaluate_into`: nothing added where no load is (a -0.0 stays -0.0).
        let y = self.inner.evaluate(vr, inputs)?;
        Some(self.constant(vr).map_or(y, |c| y + c))
    }

    fn evaluate_into(&self, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        if !self.inner.evaluate_into(vrs, inputs, out) {
            return false;
        }
        for &(vr, c) in &self.loads {
            for (_, y) in vrs.iter().zip(out.iter_mut()).filter(|(v, _)| **v == vr) {
                *y += c;
            }
        }
        true
    }

    #[inline]
    fn outputs_surely_finite(&self, inputs: &Inputs) -> bool {
        self.loads.iter().all(|(_, c)| c.abs() < SAFE_CONSTANT)
            && self.inner.outputs_surely_finite(inputs)
    }

    #[inline(always)]
    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        self.inner.step(dt, inputs)
    }

    /// A finite output plus a constant below `SAFE_CONSTANT` is finite.
    #[inline]
    fn stepped_outputs_surely_finite(&self) -> bool {
        self.loads.iter().all(|(_, c)| c.abs() < SAFE_CONSTANT)
            && self.inner.stepped_outputs_surely_finite()
    }

    fn undoes_steps(&self) -> bool {
        self.inner.undoes_steps()
    }

    fn undo_step(&mut self) {
        self.inner.undo_step()
    }

    /// A constant has no time derivative.
    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        self.inner.output_derivative(vr, order, inputs)
    }

    /// Nor a partial derivative.
    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64> {
        self.inner.partial_derivative(unknown, known, inputs)
    }

    fn save_state(&self) -> Vec<f64> {
        self.inner.save_state()
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        self.inner.save_state_into(out);
    }

    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        self.inner.restore_state(state)
    }
}
