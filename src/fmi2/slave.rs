//! What the generic FMI 2.0 layer asks of a model. Implemented once per model family by the
//! adapters in `src/fmus`; the layer itself knows no model.

use super::description::ModelDescription;

/// Variable values by value reference, as the layer holds them (parameters, inputs, starts).
pub struct Values<'a> {
    pub(crate) description: &'static ModelDescription,
    pub(crate) values: &'a [f64],
    /// String variables by value reference.
    pub(crate) strings: &'a [(u32, String)],
    /// The FMU's `resources/` folder (fmi2Instantiate's fmuResourceLocation), if known.
    pub(crate) resources: Option<&'a std::path::Path>,
}

impl Values<'_> {
    /// Current value of String variable `vr`. Panics on an unknown `vr` (a binding bug).
    pub fn string(&self, vr: u32) -> &str {
        self.strings
            .iter()
            .find(|(v, _)| *v == vr)
            .map(|(_, s)| s.as_str())
            .unwrap_or_else(|| panic!("value reference {vr} is not a String variable"))
    }

    /// The FMU's unpacked `resources/` folder, when the master gave a usable location.
    pub fn resources(&self) -> Option<&std::path::Path> {
        self.resources
    }

    /// Where the file named `name` by String parameter `variable` is: an absolute path as it
    /// is, a relative one in the FMU's `resources/` folder (refused without a usable resource
    /// location).
    pub fn resource_file(&self, name: &str, variable: &str) -> Result<std::path::PathBuf, String> {
        let path = std::path::Path::new(name);
        if path.is_absolute() {
            return Ok(path.to_path_buf());
        }
        match self.resources {
            Some(dir) => Ok(dir.join(path)),
            None => Err(format!(
                "{variable} '{name}' is relative, but the master gave no usable resource location: give an absolute path"
            )),
        }
    }

    /// Current value of variable `vr` (Integer and Boolean as f64). Panics on an unknown `vr`,
    /// which is a bug in the model binding, never a master's input.
    pub fn get(&self, vr: u32) -> f64 {
        let slot = self
            .description
            .slot(vr)
            .unwrap_or_else(|| panic!("value reference {vr} is not in the model description"));
        self.values[slot]
    }

    /// Where input `vr` and its rate input live, for [`Inputs::line_at`]: resolving them once
    /// at configuration spares the lookups on every call.
    pub fn line_slots(&self, vr: u32, rate_vr: u32) -> LineSlots {
        let slot = |vr: u32| {
            self.description
                .slot(vr)
                .unwrap_or_else(|| panic!("value reference {vr} is not in the model description"))
        };
        LineSlots {
            value: slot(vr),
            rate: slot(rate_vr),
        }
    }
}

/// Slots of an input and of the input that is its rate (from [`Values::line_slots`]).
#[derive(Clone, Copy, Debug)]
pub struct LineSlots {
    value: usize,
    rate: usize,
}

/// The continuous inputs over the coming step: each is a line value + slope * (tau - t).
pub struct Inputs<'a> {
    pub(crate) description: &'static ModelDescription,
    pub(crate) values: &'a [f64],
    /// Input derivatives by slot, for the slots below `ModelDescription::input_slots` (a
    /// slot beyond has none).
    pub(crate) derivatives: &'a [Option<f64>],
    pub(crate) rate_of: &'static [(u32, u32)],
}

impl Inputs<'_> {
    /// The derivative the master set for the input in `slot`, if any.
    #[inline(always)]
    pub fn derivative(&self, slot: usize) -> Option<f64> {
        self.derivatives.get(slot).copied().flatten()
    }

    #[inline]
    fn slot(&self, vr: u32) -> usize {
        self.description
            .slot(vr)
            .unwrap_or_else(|| panic!("value reference {vr} is not in the model description"))
    }

    /// Value of input `vr` at the start of the step.
    #[inline]
    pub fn value(&self, vr: u32) -> f64 {
        self.values[self.slot(vr)]
    }

    /// The input rate that stands for the slope of `vr` when the master set no derivative.
    #[inline]
    fn rate_input(&self, vr: u32) -> Option<u32> {
        self.rate_of.iter().find(|(v, _)| *v == vr).map(|(_, r)| *r)
    }

    /// Slope of input `vr` over the step: the derivative the master set with
    /// fmi2SetRealInputDerivatives, else the value of its rate input, else 0.
    #[inline]
    pub fn slope(&self, vr: u32) -> f64 {
        self.line(vr).1
    }

    /// (value, slope) of the input at `slots`: as [`Inputs::line`] for its value reference, when
    /// `slots` names one of the pairs in `rate_of`.
    #[inline]
    pub fn line_at(&self, slots: LineSlots) -> (f64, f64) {
        let slope = match self.derivative(slots.value) {
            Some(d) => d,
            None => self.values[slots.rate],
        };
        (self.values[slots.value], slope)
    }

    /// (value, slope) of the input at `slots` at the end of a step of `dt`: where the layer
    /// moves the inputs along their lines once the step is taken (`Instance::move_inputs`: a
    /// value along its derivative or rate input, a rate input along its own derivative or held).
    #[inline]
    pub fn line_at_end(&self, slots: LineSlots, dt: f64) -> (f64, f64) {
        let (value, slope) = self.line_at(slots);
        let rate = self.values[slots.rate];
        let rate_end = self.derivative(slots.rate).map_or(rate, |d| rate + d * dt);
        let slope_end = self.derivative(slots.value).map_or(rate_end, |d| d);
        (value + slope * dt, slope_end)
    }

    /// (value, slope) of input `vr`: one slot lookup for both.
    #[inline]
    pub fn line(&self, vr: u32) -> (f64, f64) {
        let slot = self.slot(vr);
        let slope = match self.derivative(slot) {
            Some(d) => d,
            None => self.rate_input(vr).map_or(0.0, |r| self.value(r)),
        };
        (self.values[slot], slope)
    }

    /// d slope(value_vr) / d input(known_vr): 1 when `known_vr` is the rate input that
    /// currently defines the slope of `value_vr`, else 0.
    pub fn slope_sensitivity(&self, value_vr: u32, known_vr: u32) -> f64 {
        let uses_rate = self.derivative(self.slot(value_vr)).is_none();
        if uses_rate && self.rate_input(value_vr) == Some(known_vr) {
            1.0
        } else {
            0.0
        }
    }
}

/// A co-simulation slave: plain model plus the bookkeeping the FMI layer cannot do generically.
pub trait Slave: Sized + 'static {
    /// The generated description of this model's variables.
    fn description() -> &'static ModelDescription;

    /// Pairs (input, input that is its rate): `road.h` and `road.h_dot`, say.
    fn rate_inputs() -> &'static [(u32, u32)];

    /// Builds the model from the current variable values (parameters and state start values).
    /// The message names the offending parameter when the values are not physical.
    fn configure(values: &Values, tolerance: Option<f64>) -> Result<Self, String>;

    /// Values of the calculated parameters, as (value reference, value), handed over once
    /// right after `configure` (the layer keeps them with the other values; the slave need not
    /// hold them any longer: less memory per instance). Later calls may return nothing.
    fn take_calculated_parameters(&mut self) -> Vec<(u32, f64)>;

    /// Value of output or local `vr` at the current time. `None` if `vr` is not one.
    fn evaluate(&self, vr: u32, inputs: &Inputs) -> Option<f64>;

    /// `evaluate` for several outputs or locals at once (a master reading its outputs after a
    /// step); `false` if one of `vrs` is not an output or local. Slaves override it when the
    /// work they share (gathering the state and the road lines) is worth doing once.
    fn evaluate_into(&self, vrs: &[u32], inputs: &Inputs, out: &mut [f64]) -> bool {
        for (vr, out) in vrs.iter().zip(out.iter_mut()) {
            match self.evaluate(*vr, inputs) {
                Some(value) => *out = value,
                None => return false,
            }
        }
        true
    }

    /// Whether every Real output and local is certainly finite now, shown by a bound cheaper
    /// than evaluating them all (after every step). `false` means "not shown": the layer then
    /// evaluates them. Never `true` when one of them is not finite.
    #[inline]
    fn outputs_surely_finite(&self, _inputs: &Inputs) -> bool {
        false
    }

    /// Advances by `dt` with the inputs given as lines over the step.
    fn step(&mut self, dt: f64, inputs: &Inputs) -> Result<(), String>;

    /// Whether every Real output and local is certainly finite after the step just taken, with
    /// the inputs moved along their lines to the step's end: a bound the step formed anyway
    /// (the layer then skips its own check). `false` means "not shown". Never `true` when one
    /// of them is not finite.
    #[inline]
    fn stepped_outputs_surely_finite(&self) -> bool {
        false
    }

    /// Whether this slave can put back the state from before the step just taken
    /// ([`Slave::undo_step`]): the layer then saves no state for a roll-back before each step.
    #[inline]
    fn undoes_steps(&self) -> bool {
        false
    }

    /// Puts back the state from before the step just taken (called only right after a
    /// successful `step`, and only when [`Slave::undoes_steps`]).
    #[inline]
    fn undo_step(&mut self) {}

    /// `order`-th time derivative of output `vr` at the current time.
    fn output_derivative(&self, vr: u32, order: u32, inputs: &Inputs) -> Option<f64>;

    /// Partial derivative of output `unknown` with respect to input `known`, at the current time.
    fn partial_derivative(&self, unknown: u32, known: u32, inputs: &Inputs) -> Option<f64>;

    /// The dynamic state (everything `step` changes), for FMU states.
    fn save_state(&self) -> Vec<f64>;

    /// `save_state` into a buffer kept between calls (before every step, to roll it back).
    /// Slaves override it to spare the allocation.
    #[inline]
    fn save_state_into(&self, out: &mut Vec<f64>) {
        *out = self.save_state();
    }

    /// Restores a state from `save_state` of a slave configured with the same values.
    fn restore_state(&mut self, state: &[f64]) -> Result<(), String>;
}
