//! One adapter for every nonlinear (or first-order) model: an [`OdeBinding`] says how the
//! variables of one FMU map to an [`OdeModel`]; [`OdeSlave`] integrates it over each
//! communication step with the error-controlled Dormand-Prince 5(4) of `crate::integrate`.
//!
//! - Inputs: over a step [t, t + dt] each road input is the line u + r (tau - t) (value and
//!   slope from `Inputs`), evaluated at every stage time; the model sees both u(tau) and r.
//! - Tolerance: rtol = the tolerance of fmi2SetupExperiment (default [`DEFAULT_TOLERANCE`]),
//!   atol_i = rtol * the model's nominal magnitude of state i.
//! - The integrator keeps its step size (and PI-controller memory) across communication points
//!   and ends every step exactly on the communication point: the result depends on the
//!   communication step only within the tolerance. Both are part of the FMU state, so a
//!   restored state continues bit for bit.
//! - Hybrid models (`OdeModel::switches` > 0: switching dampers, friction, stops, lift-off) are
//!   integrated with event location (`crate::integrate::events`); their mode is part of the
//!   state, so it is saved and restored with it. Smooth models take the plain path unchanged.
//! - Semi-linear models (the roll models without comfort outputs: [`OdeBinding::semilinear`])
//!   are stepped by exponential collocation instead (`crate::integrate::exponential`): the
//!   linear part and the road line exactly, the small remainder to the tolerance, no
//!   step-size memory. A step it refuses (collocation not converging, too many substeps) is
//!   integrated by Dormand-Prince as before; the saved state is the same.
//! - Every step keeps the state, time and step-size memory from before it: the slave undoes a
//!   step the FMI layer rejects (`Slave::undo_step`; the layer saves nothing before a step),
//!   and bounds the outputs at the step's end itself (`Slave::stepped_outputs_surely_finite`).
//! - Integration failure (step-size underflow, non-finite derivatives) returns Err, which the
//!   FMI layer reports as fmi2Discard.
//! - Road jumps: a master that connects only the road value makes it jump at communication
//!   points. A model should then use states in which the road rate does not appear in the
//!   derivatives (for a damper, the integrated momentum p = J phi' - Gamma alpha): the state stays
//!   continuous, the velocity jumps by Gamma d(alpha) / J, exactly the impulse of the damper.
//! - Output derivatives: the model's exact ones when it provides them
//!   ([`OdeModel::output_derivative`]); else central differences along the flow,
//!   dy/dt = [y(x + e f, u + e r) - y(x - e f, u - e r)] / 2e (the chain rule to O(e^2), with
//!   e = [`FLOW_STEP`]; relative error ~ (e w)^2 / 6 ~ 1e-8 for modes w below 100 Hz), and the
//!   second derivative as the central difference of that with e2 = [`FLOW_STEP_2`] (relative
//!   error ~ 1e-6).
//! - Partial derivatives w.r.t. inputs, at a fixed state: central differences in the road value
//!   and slope with step [`INPUT_STEP`] (max(1, |u|) scaled); exact up to round-off for outputs
//!   at most quadratic in the inputs (all outputs of the roll models).

mod flow;
mod integrate;

use std::marker::PhantomData;

use crate::fmi2::description::ModelDescription;
use crate::fmi2::slave::{Inputs, LineSlots, Slave, Values};
use crate::integrate::{Dopri5, ExponentialError, ExponentialStepper, SemiLinear, Tolerances};
pub use crate::integrate::{OdeModel, Road};

/// Relative tolerance when the master sets none.
pub const DEFAULT_TOLERANCE: f64 = 1e-8;
/// Time step \[s\] of the first-derivative central difference along the flow.
pub const FLOW_STEP: f64 = 1e-6;
/// Time step \[s\] of the second-derivative central difference along the flow.
pub const FLOW_STEP_2: f64 = 1e-4;
/// Relative input step of the partial-derivative central differences.
pub const INPUT_STEP: f64 = 1e-6;
/// Most road inputs an ODE FMU may have: their values and slopes live in fixed arrays, so a step
/// and an output read allocate nothing.
pub const MAX_ROAD_INPUTS: usize = 4;

/// The road lines at the current time (values u and slopes r), on the stack.
#[derive(Clone, Copy)]
struct RoadLines {
    value: [f64; MAX_ROAD_INPUTS],
    slope: [f64; MAX_ROAD_INPUTS],
    len: usize,
}

impl RoadLines {
    fn value(&self) -> &[f64] {
        &self.value[..self.len]
    }

    fn slope(&self) -> &[f64] {
        &self.slope[..self.len]
    }
}

/// What one ODE FMU declares.
pub trait OdeBinding: 'static {
    type Model: OdeModel;
    fn description() -> &'static ModelDescription;
    /// Road inputs in the model's order: (value vr, rate vr).
    fn road() -> &'static [(u32, u32)];
    /// The model and initial state for the current variable values.
    fn build(values: &Values) -> Result<OdeSetup<Self::Model>, String>;
    /// The model as a semi-linear system over the same state, when it is one in this
    /// configuration (then stepped exponentially); None: Dormand-Prince.
    fn semilinear(_model: &Self::Model) -> Option<&dyn SemiLinear> {
        None
    }
    /// One exponential step of the split `semilinear` gives (called only when it gives one);
    /// a binding overrides it to step its concrete split with its dimensions as constants
    /// ([`ExponentialStepper::step_fixed`]: the same bits, faster).
    fn exponential_step(
        model: &Self::Model,
        stepper: &mut ExponentialStepper,
        dt: f64,
        x: &mut [f64],
        lines: (&[f64], &[f64]),
    ) -> Result<(), ExponentialError> {
        match Self::semilinear(model) {
            Some(split) => stepper.step(split, dt, x, lines.0, lines.1),
            None => Err(ExponentialError::Transition("no semi-linear split".into())),
        }
    }
    /// Whether every output is certainly finite in state `x` on `road`, by a bound cheaper
    /// than evaluating them all (the slave's check at the end of every step, and the FMI
    /// layer's before one); false: not shown. It may take `output_parameters_bounded` and
    /// `model_parameters_bounded` as given (the slave checks them once).
    fn outputs_bounded(_model: &Self::Model, _x: &[f64], _road: &Road) -> bool {
        false
    }
    /// Whether the parameters the declared outputs carry (a static load, a body point) are
    /// within what `outputs_bounded` assumes of them; checked once, at configuration (false:
    /// the layer evaluates the outputs after every step).
    fn output_parameters_bounded(_outputs: &[(u32, OutputOf<Self::Model>)]) -> bool {
        true
    }
    /// Whether the model's own parameters are within what `outputs_bounded` assumes of them;
    /// checked once, at configuration, like `output_parameters_bounded` (`outputs_bounded` may
    /// then check only what moves: the state and the road).
    fn model_parameters_bounded(_model: &Self::Model) -> bool {
        true
    }
}

type OutputOf<M> = <M as OdeModel>::Output;

/// A model as an FMU sees it.
pub struct OdeSetup<M: OdeModel> {
    pub model: M,
    pub x0: Vec<f64>,
    outputs: Vec<(u32, OutputOf<M>)>,
    calculated: Vec<(u32, f64)>,
}

impl<M: OdeModel> OdeSetup<M> {
    pub fn new(model: M, x0: Vec<f64>) -> Self {
        OdeSetup {
            model,
            x0,
            outputs: Vec::new(),
            calculated: Vec::new(),
        }
    }

    /// Output or local `vr` is `output`.
    pub fn output(mut self, vr: u32, output: OutputOf<M>) -> Self {
        self.outputs.push((vr, output));
        self
    }

    pub fn calculated(mut self, vr: u32, value: f64) -> Self {
        self.calculated.push((vr, value));
        self
    }
}

pub struct OdeSlave<B: OdeBinding> {
    model: B::Model,
    /// Sorted by value reference (a binary search per output read).
    outputs: Vec<(u32, OutputOf<B::Model>)>,
    /// `B::output_parameters_bounded` of the outputs and `B::model_parameters_bounded`.
    parameters_bounded: bool,
    /// The outputs' bound at the end of the step just taken (false: not shown, or no step).
    stepped_finite: bool,
    calculated: Vec<(u32, f64)>,
    solver: Dopri5,
    /// The exponential stepper when the binding gives a semi-linear split.
    exponential: Option<ExponentialStepper>,
    /// Time since initialization.
    t: f64,
    x: Vec<f64>,
    /// The state, time and step-size memory at the start of the step in progress or just
    /// taken, to roll a failed step back or undo a taken one ([`Slave::undo_step`]).
    x_before: Vec<f64>,
    t_before: f64,
    memory_before: [f64; 2],
    /// Slots of each road input and of its rate, in the order of `B::road()` (resolved once:
    /// no value-reference lookups per call).
    road_slots: Box<[LineSlots]>,
    _binding: PhantomData<B>,
}

impl<B: OdeBinding> OdeSlave<B> {
    fn lookup(&self, vr: u32) -> Option<OutputOf<B::Model>> {
        let i = self.outputs.partition_point(|(v, _)| *v < vr);
        self.outputs
            .get(i)
            .filter(|(v, _)| *v == vr)
            .map(|(_, o)| *o)
    }

    /// Road values and slopes at the current time (at most [`MAX_ROAD_INPUTS`], checked by
    /// `configure`).
    #[inline]
    fn road(&self, inputs: &Inputs) -> RoadLines {
        self.lines(|slots| inputs.line_at(slots))
    }

    /// The road lines by `line` of each input's slots.
    #[inline(always)]
    fn lines(&self, line: impl Fn(LineSlots) -> (f64, f64)) -> RoadLines {
        let mut lines = RoadLines {
            value: [0.0; MAX_ROAD_INPUTS],
            slope: [0.0; MAX_ROAD_INPUTS],
            len: self.road_slots.len(),
        };
        for (j, slots) in self.road_slots.iter().enumerate() {
            (lines.value[j], lines.slope[j]) = line(*slots);
        }
        lines
    }

    fn value(&self, o: OutputOf<B::Model>, t: f64, x: &[f64], u: &[f64], r: &[f64]) -> f64 {
        let road = Road { value: u, slope: r };
        self.model.output(o, t, x, &road)
    }

    /// `B::outputs_bounded` after a step of `dt`, with the road where the FMI layer moves the
    /// inputs (along their lines to the step's end).
    #[inline]
    fn bounded_at_end(&self, dt: f64, inputs: &Inputs) -> bool {
        let lines = self.lines(|slots| inputs.line_at_end(slots, dt));
        let road = Road {
            value: lines.value(),
            slope: lines.slope(),
        };
        B::outputs_bounded(&self.model, &self.x, &road)
    }
}

impl<B: OdeBinding> Slave for OdeSlave<B> {
    fn description() -> &'static ModelDescription {
        B::description()
    }

    fn rate_inputs() -> &'static [(u32, u32)] {
        B::road()
    }

    fn configure(values: &Values, tolerance: Option<f64>) -> Result<Self, String> {
        if B::road().len() > MAX_ROAD_INPUTS {
            return Err(format!(
                "{} road inputs, an ODE FMU takes at most {MAX_ROAD_INPUTS}",
                B::road().len()
            ));
        }
        let mut setup = B::build(values)?;
        B::description().check_evaluated(setup.outputs.iter().map(|(vr, _)| *vr))?;
        // Stable: of two entries for one value reference the first stays the one read.
        setup.outputs.sort_by_key(|(vr, _)| *vr);
        let parameters_bounded = B::output_parameters_bounded(&setup.outputs)
            && B::model_parameters_bounded(&setup.model);
        let n = setup.model.dimension();
        if setup.x0.len() != n || setup.x0.iter().any(|v| !v.is_finite()) {
            return Err(format!("the initial state must be {n} finite values"));
        }
        let rtol = tolerance.unwrap_or(DEFAULT_TOLERANCE);
        let nominal = setup.model.nominal();
        let solver = Dopri5::new(Tolerances::scaled(rtol, &nominal));
        let exponential = match B::semilinear(&setup.model) {
            Some(split) if split.dimension() == n && setup.model.switches() == 0 => {
                Some(ExponentialStepper::new(split, rtol, &nominal)?)
            }
            _ => None,
        };
        Ok(OdeSlave {
            model: setup.model,
            outputs: setup.outputs,
            parameters_bounded,
            stepped_finite: false,
            calculated: setup.calculated,
            memory_before: solver.memory(),
            solver,
            exponential,
            t: 0.0,
            t_before: 0.0,
            x_before: setup.x0.clone(),
            x: setup.x0,
            road_slots: B::road()
                .iter()
                .map(|(h, rate)| values.line_slots(*h, *rate))
                .collect(),
            _binding: PhantomData,
        })
    }

    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)> {
        std::mem::take(&mut self.calculated)
    }

    fn outputs_surely_finite(&self, inputs: &Inputs) -> bool {
        let lines = self.road(inputs);
        let road = Road {
            value: lines.value(),
            slope: lines.slope(),
        };
        self.parameters_bounded && B::outputs_bounded(&self.model, &self.x, &road)
    }

    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64> {
        let o = self.lookup(vr)?;
        let lines = self.road(inputs);
        Some(self.value(o, self.t, &self.x, lines.value(), lines.slope()))
    }

    /// The road lines once for all `vrs`.
    fn evaluate_into(&self, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        let lines = self.road(inputs);
        for (vr, out) in vrs.iter().zip(out.iter_mut()) {
            match self.lookup(*vr) {
                Some(o) => *out = self.value(o, self.t, &self.x, lines.value(), lines.slope()),
                None => return false,
            }
        }
        true
    }

    /// A transaction: on failure the state and the step-size memory are those of the step's
    /// start, not the integrator's last accepted point inside the step.
    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String> {
        self.stepped_finite = false;
        self.x_before.copy_from_slice(&self.x);
        (self.t_before, self.memory_before) = (self.t, self.solver.memory());
        self.integrate(dt, inputs)?;
        self.stepped_finite = self.parameters_bounded && self.bounded_at_end(dt, inputs);
        Ok(())
    }

    #[inline]
    fn stepped_outputs_surely_finite(&self) -> bool {
        self.stepped_finite
    }

    /// Every step keeps the state, time and step-size memory from before it.
    #[inline]
    fn undoes_steps(&self) -> bool {
        true
    }

    fn undo_step(&mut self) {
        self.x.copy_from_slice(&self.x_before);
        self.t = self.t_before;
        self.solver.set_memory(self.memory_before);
        self.stepped_finite = false;
    }

    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64> {
        let o = self.lookup(vr)?;
        let lines = self.road(inputs);
        let (u, r) = (lines.value(), lines.slope());
        let road = Road { value: u, slope: r };
        if let Some(d) = self
            .model
            .output_derivative(o, order, self.t, &self.x, &road)
        {
            return Some(d);
        }
        match order {
            0 => Some(self.value(o, self.t, &self.x, u, r)),
            1 => Some(self.flow_derivative(o, &self.x, u, r)),
            2 => Some(self.flow_second_derivative(o, &self.x, u, r)),
            _ => None,
        }
    }

    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64> {
        let o = self.lookup(unknown)?;
        let mut partial = 0.0;
        for (j, (u, _)) in B::road().iter().enumerate() {
            if *u == known {
                partial += self.input_partial(o, j, false, inputs);
            }
            let sensitivity = inputs.slope_sensitivity(*u, known);
            if sensitivity != 0.0 {
                partial += sensitivity * self.input_partial(o, j, true, inputs);
            }
        }
        Some(partial)
    }

    /// [x..., t, h, err_old]
    fn save_state(&self) -> Vec<f64> {
        let mut state = self.x.clone();
        state.push(self.t);
        state.extend(self.solver.memory());
        state
    }

    fn save_state_into(&self, out: &mut Vec<f64>) {
        out.clear();
        out.extend_from_slice(&self.x);
        out.push(self.t);
        out.extend(self.solver.memory());
    }

    /// Checks what the integrator relies on: finite values, a time since initialization and a
    /// step size that are not negative, a positive error memory.
    fn restore_state(&mut self, state: &[f64]) -> Result<(), String> {
        let n = self.x.len();
        if state.len() != n + 3 || state.iter().any(|v| !v.is_finite()) {
            return Err(format!(
                "expected {} finite state values, got {}",
                n + 3,
                state.len()
            ));
        }
        let (t, h, err_old) = (state[n], state[n + 1], state[n + 2]);
        if t < 0.0 || h < 0.0 || err_old <= 0.0 {
            return Err(format!(
                "integrator time {t}, step {h} or error memory {err_old} is negative"
            ));
        }
        self.x.copy_from_slice(&state[..n]);
        self.t = state[n];
        self.solver.set_memory([state[n + 1], state[n + 2]]);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
