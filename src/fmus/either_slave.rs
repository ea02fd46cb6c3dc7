//! A slave that is one of two implementations of the same model description, chosen from the
//! parameter values at configuration (Roll3DOF: exact linear stepping when the mass matrix is
//! positive definite, the ODE path otherwise).

use std::marker::PhantomData;

use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::{Inputs, Slave, Values};

/// Chooses the implementation for the current values.
pub trait Choice: 'static {
    /// True for the first implementation.
    fn first(values: &Values) -> bool;
}

/// The second implementation is boxed: it is the integrated (ODE) path of the nonlinear and
/// degenerate variants, larger than the exact linear one, which would otherwise size every
/// instance (issue 13: about 0.8 KiB per HalfCarPitch4DOF instance).
pub enum EitherSlave<A: Slave, B: Slave, C: Choice> {
    First(A, PhantomData<C>),
    Second(Box<B>),
}

macro_rules! both {
    ($self:expr, $s:ident => $e:expr) => {
        match $self {
            EitherSlave::First($s, _) => $e,
            EitherSlave::Second($s) => $e,
        }
    };
}

impl<A: Slave, B: Slave, C: Choice> Slave for EitherSlave<A, B, C> {
    fn description() -> &'static ModelDescription {
        debug_assert!(std::ptr::eq(A::description(), B::description()));
        A::description()
    }

    fn rate_inputs() -> &'static [(u32, u32)] {
        A::rate_inputs()
    }

    fn configure(values: &Values, tolerance: Option<f64>) -> Result<Self, String> {
        if C::first(values) {
            Ok(EitherSlave::First(
                A::configure(values, tolerance)?,
                PhantomData,
            ))
        } else {
            Ok(EitherSlave::Second(Box::new(B::configure(
                values, tolerance,
            )?)))
        }
    }

    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)> {
        both!(self, s => s.take_calculated_parameters())
    }

    #[inline(always)]
    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        both!(self, s => s.evaluate(vr, inputs))
    }

    fn evaluate_into(&self, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        both!(self, s => s.evaluate_into(vrs, inputs, out))
    }

    fn outputs_surely_finite(&self, inputs: &Inputs) -> bool {
        both!(self, s => s.outputs_surely_finite(inputs))
    }

    #[inline(always)]
    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        both!(self, s => s.step(dt, inputs))
    }

    fn stepped_outputs_surely_finite(&self) -> bool {
        both!(self, s => s.stepped_outputs_surely_finite())
    }

    fn undoes_steps(&self) -> bool {
        both!(self, s => s.undoes_steps())
    }

    fn undo_step(&mut self) {
        both!(self, s => s.undo_step())
    }

    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        both!(self, s => s.output_derivative(vr, order, inputs))
    }

    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64> {
        both!(self, s => s.partial_derivative(unknown, known, inputs))
    }

    fn save_state(&self) -> Vec<f64> {
        both!(self, s => s.save_state())
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        both!(self, s => s.save_state_into(out))
    }

    /// The variant is fixed by the values, which a restored state shares.
    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        both!(self, s => s.restore_state(state))
    }
}
