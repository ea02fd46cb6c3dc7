//! One FMU instance: variable values, the state machine, the configured slave.
//! Every method that serves an FMI function checks the phase and its arguments first.

use std::collections::HashMap;

use super::description::{Causality, Kind, ModelDescription, Variable};
use super::logger::Log;
use super::phase::{Phase, Phases};
use super::slave::{Inputs, Slave, Values};
use super::types::Status;

/// A refused call: the status to return and the message for the master's logger.
#[derive(Debug)]
pub struct Refusal {
    pub status: Status,
    pub message: String,
}

/// Boxed, so that `Outcome` stays two words and the calls that succeed move little.
pub type Failure = Box<Refusal>;

/// A failure with `status` (cold: the calls that succeed never build one).
#[cold]
#[inline(never)]
pub fn failure(status: Status, message: String) -> Failure {
    Box::new(Refusal { status, message })
}

/// An fmi2Error failure.
#[cold]
pub fn error(message: impl Into<String>) -> Failure {
    failure(Status::Error, message.into())
}

pub type Outcome<T = Status> = Result<T, Failure>;

/// The relative tolerances fmi2SetupExperiment accepts: tighter than 1e-12 is below what
/// double-precision integration can deliver over a step, looser than 0.1 is no accuracy at all
/// (a tolerance of 1e300 let the integrator return nonsense with fmi2OK).
pub const TOLERANCE_RANGE: (f64, f64) = (1e-12, 0.1);

/// Experiment set-up from fmi2SetupExperiment.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Experiment {
    pub defined: bool,
    pub tolerance: Option<f64>,
    pub start_time: f64,
    pub stop_time: Option<f64>,
}

impl Experiment {
    /// The checks of fmi2SetupExperiment: a finite start, a finite stop not before it, a
    /// tolerance in [`TOLERANCE_RANGE`]. An undefined experiment is the default one.
    pub fn validate(&self) -> Result<(), String> {
        if !self.defined {
            return match *self == Experiment::default() {
                true => Ok(()),
                false => Err("an experiment that was not set up has values".into()),
            };
        }
        let start = self.start_time;
        if !start.is_finite() {
            return Err(format!("startTime {start} is not finite"));
        }
        if let Some(stop) = self.stop_time {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!(
                    "stopTime {stop} must be finite and >= startTime {start}"
                ));
            }
        }
        let (lo, hi) = TOLERANCE_RANGE;
        match self.tolerance {
            Some(t) if !(lo..=hi).contains(&t) => Err(format!(
                "tolerance {t} is outside the accepted range [{lo:e}, {hi}]"
            )),
            _ => Ok(()),
        }
    }
}

/// Why `value` is not a legal value of `v` (type, finiteness, [min, max]), or `None`.
pub fn value_problem(v: &Variable, value: f64) -> Option<String> {
    if !value.is_finite() {
        return Some(format!("value {value} for {} is not finite", v.name));
    }
    match v.kind {
        Kind::Integer if value.fract() != 0.0 || value.abs() > f64::from(i32::MAX) => {
            return Some(format!("value {value} for {} is not an Integer", v.name));
        }
        Kind::Boolean if value != 0.0 && value != 1.0 => {
            return Some(format!("value {value} for {} is not a Boolean", v.name));
        }
        _ => {}
    }
    if in_range(v, value) {
        return None;
    }
    let (lo, hi) = (
        v.min.unwrap_or(f64::NEG_INFINITY),
        v.max.unwrap_or(f64::INFINITY),
    );
    Some(format!(
        "value {value} for {} is outside [{lo}, {hi}]",
        v.name
    ))
}

pub struct Instance<S: Slave> {
    pub log: Log,
    pub phase: Phase,
    pub experiment: Experiment,
    pub time: f64,
    pub last_step_status: Status,
    /// Values by slot: parameters, inputs, start values, calculated parameters.
    pub values: Vec<f64>,
    /// Input derivatives set by fmi2SetRealInputDerivatives, by slot, for the slots of the
    /// inputs only (`ModelDescription::input_slots`).
    pub derivatives: Vec<Option<f64>>,
    /// The model, configured from `values`; `None` until needed or after a parameter change.
    pub slave: Option<S>,
    /// FMU states handed out to the master and not freed yet, by the address handed out.
    pub snapshots: HashMap<usize, Box<super::snapshot::Snapshot>>,
    /// The slave's state before the step in progress, to roll it back.
    before_step: Vec<f64>,
    /// The continuous inputs (in the order of `lines`) moved along their lines over the step
    /// in progress; once they are in `values`, the values they replaced (to roll back).
    moved: Vec<f64>,
    /// Value references of the Real outputs and locals (checked after every step), and room
    /// for their values.
    computed: &'static [u32],
    /// Room for their values, allocated the first time they are evaluated after a step (a
    /// linear slave's bound usually spares that: less memory per instance).
    outputs_scratch: Vec<f64>,
    /// What the call being traced (logCalls) returned, for its message.
    pub returned: Option<String>,
    /// Continuous inputs (slot) and the slot of their rate input, if any.
    lines: Vec<(usize, Option<usize>)>,
    /// String variables.
    pub strings: super::strings::Strings,
    /// The FMU's resources folder from fmi2Instantiate.
    pub resources: Option<std::path::PathBuf>,
}

/// A function called in a phase that does not allow it.
#[cold]
#[inline(never)]
fn phase_refusal(function: &str, phase: Phase) -> Failure {
    error(format!(
        "{function} is not allowed in state {}",
        phase.name()
    ))
}

/// `vr` is unknown or not of `kind`.
#[cold]
#[inline(never)]
fn variable_refusal(description: &ModelDescription, vr: u32, kind: Kind) -> Failure {
    match description.variable(vr) {
        None => error(format!("unknown value reference {vr}")),
        Some(v) => error(format!(
            "variable {} (value reference {vr}) is {:?}, not {kind:?}",
            v.name, v.kind
        )),
    }
}

/// `value` within the variable's declared [min, max].
#[inline]
fn in_range(v: &Variable, value: f64) -> bool {
    v.min.is_none_or(|lo| value >= lo) && v.max.is_none_or(|hi| value <= hi)
}

/// Whether `v` may be set in `phase` (FMI 2.0 section 2.2.7).
#[inline]
pub fn may_set(phase: Phase, v: &Variable) -> bool {
    match phase {
        Phase::Instantiated | Phase::InitializationMode => v.settable_before_init(),
        Phase::StepComplete => v.settable_after_init(),
        _ => false,
    }
}

/// A slave configured from `values`, whose calculated parameters are written into `values`.
pub fn configured<S: Slave>(
    values: &mut [f64],
    strings: &[(u32, String)],
    resources: Option<&std::path::Path>,
    tolerance: Option<f64>,
) -> Result<S, String> {
    let view = Values {
        description: S::description(),
        values,
        strings,
        resources,
    };
    let mut slave = S::configure(&view, tolerance)?;
    for (vr, value) in slave.take_calculated_parameters() {
        if let Some(slot) = S::description().slot(vr) {
            values[slot] = value;
        }
    }
    Ok(slave)
}

/// Whether the slave computes variables of this causality (else they are stored values).
fn is_computed(causality: Causality) -> bool {
    matches!(
        causality,
        Causality::Output | Causality::Local | Causality::CalculatedParameter
    )
}

/// The name of the first of the outputs `computed` that `slave` does not evaluate to a finite
/// number with these values and input derivatives; `out` is room for them all (sized here).
#[inline]
fn first_non_finite_output<S: Slave>(
    slave: &S,
    values: &[f64],
    derivatives: &[Option<f64>],
    computed: &[u32],
    out: &mut Vec<f64>,
) -> Option<&'static str> {
    let inputs = Inputs {
        description: S::description(),
        values,
        derivatives,
        rate_of: S::rate_inputs(),
    };
    if slave.outputs_surely_finite(&inputs) {
        return None;
    }
    out.resize(computed.len(), 0.0);
    if slave.evaluate_into(computed, &inputs, out) && out.iter().all(|y| y.is_finite()) {
        return None;
    }
    let description = S::description();
    computed
        .iter()
        .find(|vr| !slave.evaluate(**vr, &inputs).is_some_and(f64::is_finite))
        .and_then(|vr| description.variable(*vr))
        .map(|v| v.name)
}

/// Slots of the continuous Real inputs and of the inputs that are their rates.
fn input_lines<S: Slave>() -> Vec<(usize, Option<usize>)> {
    let description = S::description();
    let rate_slot = |vr: u32| {
        S::rate_inputs()
            .iter()
            .find(|(v, _)| *v == vr)
            .and_then(|(_, r)| description.slot(*r))
    };
    description
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input && v.kind == Kind::Real)
        .map(|(slot, v)| (slot, rate_slot(v.value_reference)))
        .collect()
}

impl<S: Slave> Instance<S> {
    pub fn new(log: Log) -> Self {
        let description = S::description();
        Instance {
            log,
            phase: Phase::Instantiated,
            experiment: Experiment::default(),
            time: 0.0,
            last_step_status: Status::Ok,
            values: description.start_values(),
            derivatives: vec![None; description.input_slots()],
            slave: None,
            snapshots: HashMap::new(),
            before_step: Vec::new(),
            moved: vec![0.0; input_lines::<S>().len()],
            computed: description.computed_reals,
            outputs_scratch: Vec::new(),
            returned: None,
            lines: input_lines::<S>(),
            strings: super::strings::Strings::new(description),
            resources: None,
        }
    }

    pub fn description(&self) -> &'static ModelDescription {
        S::description()
    }

    /// Refuses the call unless the instance is in one of `allowed`.
    #[inline]
    pub fn require(&self, function: &str, allowed: Phases) -> Outcome<()> {
        if self.phase.is_in(allowed) {
            Ok(())
        } else {
            Err(phase_refusal(function, self.phase))
        }
    }

    pub fn inputs(&self) -> Inputs<'_> {
        Inputs {
            description: S::description(),
            values: &self.values,
            derivatives: &self.derivatives,
            rate_of: S::rate_inputs(),
        }
    }

    /// The variable `vr` if it exists and is of `kind`.
    #[inline]
    pub fn variable(&self, vr: u32, kind: Kind) -> Outcome<(usize, &'static Variable)> {
        let description = S::description();
        match description.slot(vr) {
            Some(slot) if description.variables[slot].kind == kind => {
                Ok((slot, &description.variables[slot]))
            }
            _ => Err(variable_refusal(description, vr, kind)),
        }
    }

    /// Builds the slave from the current values if it is missing.
    #[inline]
    pub fn ensure_configured(&mut self) -> Outcome<&mut S> {
        if self.slave.is_none() {
            self.configure()?;
        }
        Ok(self.slave.as_mut().expect("configured above"))
    }

    /// Builds the slave from the current values.
    #[cold]
    fn configure(&mut self) -> Outcome<()> {
        let slave = configured::<S>(
            &mut self.values,
            &self.strings.values,
            self.resources.as_deref(),
            self.experiment.tolerance,
        )
        .map_err(|m| error(format!("invalid parameters: {m}")))?;
        self.slave = Some(slave);
        Ok(())
    }

    /// Configures the slave if reading any of `vrs` needs it (outputs, locals and calculated
    /// parameters are computed by the slave); unknown references are left to `read`.
    pub fn prepare_reads(&mut self, vrs: &[u32]) -> Outcome<()> {
        if self.slave.is_some() {
            return Ok(());
        }
        let description = S::description();
        let computed = vrs
            .iter()
            .filter_map(|vr| description.variable(*vr))
            .any(|v| is_computed(v.causality));
        if computed {
            self.ensure_configured()?;
        }
        Ok(())
    }

    /// Current value of the variable in `slot`, after `prepare_reads`.
    #[inline]
    pub fn read(&self, slot: usize, inputs: &Inputs) -> Outcome<f64> {
        let variable = &S::description().variables[slot];
        match variable.causality {
            Causality::Output | Causality::Local => self
                .slave
                .as_ref()
                .and_then(|slave| slave.evaluate(variable.value_reference, inputs))
                .ok_or_else(|| error(format!("{} cannot be evaluated", variable.name))),
            _ => Ok(self.values[slot]),
        }
    }

    /// Checks that `value` may be written to the variable in `slot` now.
    #[inline]
    pub fn check_write(&self, slot: usize, value: f64) -> Outcome<()> {
        let v = &S::description().variables[slot];
        if may_set(self.phase, v) && value.is_finite() && in_range(v, value) {
            Ok(())
        } else {
            Err(self.write_refusal(v, value))
        }
    }

    /// Why `check_write` refused `value` for `v`.
    #[cold]
    #[inline(never)]
    fn write_refusal(&self, v: &Variable, value: f64) -> Failure {
        if !may_set(self.phase, v) {
            let (c, var, phase) = (v.causality, v.variability, self.phase.name());
            return error(format!(
                "variable {} ({c:?}, {var:?}) cannot be set in state {phase}",
                v.name
            ));
        }
        error(value_problem(v, value).unwrap_or_else(|| format!("value {value} refused")))
    }

    /// Writes checked values; true when a parameter or start value changed during the
    /// simulation, which needs [`Instance::retune`]. Before initialization a parameter or start
    /// value just invalidates the configured slave.
    #[inline]
    pub fn write(&mut self, slot: usize, value: f64) -> bool {
        let v = &S::description().variables[slot];
        self.values[slot] = value;
        if v.causality == Causality::Input {
            self.clear_derivative(slot);
            false
        } else if self.phase == Phase::StepComplete {
            true
        } else {
            self.slave = None;
            false
        }
    }

    /// Writes a checked value of the input in `slot` (its derivative set by
    /// fmi2SetRealInputDerivatives no longer applies). Without a bounds check that could panic
    /// (the fast lane, `guard::fast`): `slot` comes from the generated access table, so it is
    /// always in range.
    #[inline(always)]
    pub fn write_input(&mut self, slot: usize, value: f64) {
        if let Some(v) = self.values.get_mut(slot) {
            *v = value;
        }
        self.clear_derivative(slot);
    }

    /// The input in `slot` has no derivative set any more.
    #[inline(always)]
    fn clear_derivative(&mut self, slot: usize) {
        // Written only when one was set: the common call only reads (no cache line of this
        // small block is dirtied, which another instance's block may share: two threads).
        if let Some(derivative) = self.derivatives.get_mut(slot) {
            if derivative.is_some() {
                *derivative = None;
            }
        }
    }

    /// Tunable parameters changed during the simulation: rebuilds the slave from the current
    /// values and moves its dynamic state over. On failure the slave and the values are left as
    /// they were (`previous` are the values before the change) and the reason is returned.
    #[cold]
    pub fn retune(&mut self, previous: Vec<f64>) -> Outcome<()> {
        let state = self.slave.as_ref().map(S::save_state);
        let rebuilt = configured::<S>(
            &mut self.values,
            &self.strings.values,
            self.resources.as_deref(),
            self.experiment.tolerance,
        )
        .and_then(|mut slave| match &state {
            Some(state) => slave.restore_state(state).map(|()| slave),
            None => Ok(slave),
        });
        match rebuilt {
            Ok(slave) => {
                self.slave = Some(slave);
                Ok(())
            }
            Err(reason) => {
                self.values = previous;
                Err(error(format!("parameter change refused: {reason}")))
            }
        }
    }

    /// After huge inputs were written: unless every output is still finite, puts `values` and
    /// `derivatives` back and refuses with fmi2Discard (FMI 2.0 section 2.1.3 allows it for
    /// fmi2SetReal in Co-Simulation).
    #[cold]
    pub fn keep_outputs_finite(
        &mut self,
        values: Vec<f64>,
        derivatives: Vec<Option<f64>>,
    ) -> Outcome<()> {
        let Some(name) = self.non_finite_output() else {
            return Ok(());
        };
        self.values = values;
        self.derivatives = derivatives;
        Err(failure(
            Status::Discard,
            format!("the values would make output {name} non-finite; nothing was set"),
        ))
    }

    /// The continuous inputs moved along their lines by `dt`, into `moved` (a held input, a
    /// rate input itself say, stays); `Err` names the first that would not be finite.
    #[inline(always)]
    fn move_inputs(&mut self, dt: f64) -> Result<(), String> {
        let mut finite = true;
        for (moved, &(slot, rate)) in self.moved.iter_mut().zip(&self.lines) {
            *moved = match line_slope(&self.values, &self.derivatives, slot, rate) {
                Some(slope) => self.values[slot] + slope * dt,
                None => self.values[slot],
            };
            finite &= moved.is_finite();
        }
        if finite {
            Ok(())
        } else {
            Err(self.unmovable_input(dt))
        }
    }

    /// Why an input cannot move along its line by `dt` (the first that would not be finite).
    #[cold]
    #[inline(never)]
    fn unmovable_input(&self, dt: f64) -> String {
        let position = self.moved.iter().position(|m| !m.is_finite());
        let Some((k, &(slot, rate))) = position.and_then(|k| Some((k, self.lines.get(k)?))) else {
            return "an input moved along its line would not be finite".into();
        };
        let name = S::description().variables[slot].name;
        let slope = line_slope(&self.values, &self.derivatives, slot, rate).unwrap_or(0.0);
        let moved = self.moved[k];
        format!("input {name} moved along its slope {slope} would be {moved} after {dt} s")
    }

    /// Exchanges the inputs in `values` with `moved` (forth after a step, back to roll it back).
    #[inline]
    fn swap_moved_inputs(&mut self) {
        for (moved, &(slot, _)) in self.moved.iter_mut().zip(&self.lines) {
            std::mem::swap(moved, &mut self.values[slot]);
        }
    }

    /// One communication step as a transaction: the slave steps and the inputs move along their
    /// lines; unless the new state, the moved inputs and every output are finite, the slave's
    /// state and the inputs are put back and the reason is returned.
    #[inline(always)]
    pub fn transaction(&mut self, dt: f64) -> Result<(), String> {
        self.move_inputs(dt)?;
        let slave = self.slave.as_mut().expect("configured before the step");
        let undoes = slave.undoes_steps();
        if !undoes {
            slave.save_state_into(&mut self.before_step);
        }
        let inputs = Inputs {
            description: S::description(),
            values: &self.values,
            derivatives: &self.derivatives,
            rate_of: S::rate_inputs(),
        };
        if let Err(reason) = slave.step(dt, &inputs) {
            if !undoes {
                // (a slave that undoes steps leaves its state unchanged when a step fails)
                self.roll_back(false, false);
            }
            return Err(reason);
        }
        self.swap_moved_inputs();
        if self
            .slave
            .as_ref()
            .is_some_and(S::stepped_outputs_surely_finite)
        {
            return Ok(());
        }
        match self.non_finite_output() {
            None => Ok(()),
            Some(name) => {
                self.roll_back(true, undoes);
                Err(format!("output {name} would not be finite"))
            }
        }
    }

    /// Puts the slave's state from before the step back (`undo`: the slave's own undo, else
    /// the state saved before the step), and the inputs if they had moved.
    #[cold]
    fn roll_back(&mut self, inputs_moved: bool, undo: bool) {
        if inputs_moved {
            self.swap_moved_inputs();
        }
        if undo {
            if let Some(slave) = self.slave.as_mut() {
                slave.undo_step();
            }
            return;
        }
        if let Some(slave) = self.slave.as_mut() {
            // The state was saved from this very slave a moment ago: it fits.
            let restored = slave.restore_state(&self.before_step);
            debug_assert!(restored.is_ok(), "a saved state restores");
        }
    }

    /// The name of the first output or local that is not finite now, if any.
    #[inline]
    fn non_finite_output(&mut self) -> Option<&'static str> {
        let slave = self.slave.as_ref()?;
        first_non_finite_output(
            slave,
            &self.values,
            &self.derivatives,
            self.computed,
            &mut self.outputs_scratch,
        )
    }

    /// The Real outputs and locals with the values and input derivatives given, for a slave
    /// not yet installed (a restored FMU state): the name of the first that is not finite.
    pub fn check_outputs(
        &self,
        slave: &S,
        values: &[f64],
        derivatives: &[Option<f64>],
    ) -> Option<&'static str> {
        let mut out = Vec::new();
        first_non_finite_output(slave, values, derivatives, self.computed, &mut out)
    }

    /// Back to the state just after fmi2Instantiate.
    pub fn reset(&mut self) {
        let description = S::description();
        self.phase = Phase::Instantiated;
        self.experiment = Experiment::default();
        self.time = 0.0;
        self.last_step_status = Status::Ok;
        self.values = description.start_values();
        self.derivatives = vec![None; description.input_slots()];
        self.slave = None;
        self.strings = super::strings::Strings::new(description);
    }
}

/// The slope of the continuous input in `slot` over a step: its derivative if the master set
/// one, else the value of its rate input (`rate`), else none (the input is held).
#[inline(always)]
fn line_slope(
    values: &[f64],
    derivatives: &[Option<f64>],
    slot: usize,
    rate: Option<usize>,
) -> Option<f64> {
    match (derivatives.get(slot).copied().flatten(), rate) {
        (Some(derivative), _) => Some(derivative),
        (None, Some(rate)) => Some(values[rate]),
        (None, None) => None,
    }
}
