//! FMU states (fmi2GetFMUstate and friends) and their serialized form.
//!
//! A serialized state is `MAGIC | u32 version | u32 payload length | payload | u32 CRC-32` where
//! the payload is the bincode encoding of [`Snapshot`], which carries the model's GUID: a blob of
//! another model, a truncated or a corrupted blob is refused.

use bincode::Options;
use serde::{Deserialize, Serialize};

use super::description::{Causality, Kind, Variable};
use super::instance::{configured, error, value_problem, Experiment, Instance, Outcome};
use super::phase::Phase;
use super::slave::Slave;
use super::types::Status;

const MAGIC: &[u8; 8] = b"RCFMUST\0";
/// 3: input derivatives for the input slots only (2: one per variable).
const VERSION: u32 = 3;

/// Everything that defines an instance's state.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Snapshot {
    pub guid: String,
    pub phase: Phase,
    pub experiment: Experiment,
    pub time: f64,
    pub last_step_status: u8,
    pub values: Vec<f64>,
    pub derivatives: Vec<Option<f64>>,
    /// The slave's dynamic state, if it was configured.
    pub slave_state: Option<Vec<f64>>,
    /// String variables (value reference, value).
    pub strings: Vec<(u32, String)>,
}

impl Snapshot {
    pub fn take<S: Slave>(instance: &Instance<S>) -> Snapshot {
        Snapshot {
            guid: S::description().guid.to_string(),
            phase: instance.phase,
            experiment: instance.experiment,
            time: instance.time,
            last_step_status: instance.last_step_status as u8,
            values: instance.values.clone(),
            derivatives: instance.derivatives.clone(),
            slave_state: instance.slave.as_ref().map(S::save_state),
            strings: instance.strings.values.clone(),
        }
    }

    /// The values (calculated parameters recomputed) and the slave this state describes,
    /// configured and restored, after every check a master's own calls would have passed.
    fn rebuild<S: Slave>(
        &self,
        resources: Option<&std::path::Path>,
    ) -> Outcome<(Vec<f64>, Option<S>)> {
        self.check::<S>()
            .map_err(|m| error(format!("FMU state refused: {m}")))?;
        let mut values = self.values.clone();
        let Some(state) = &self.slave_state else {
            return Ok((values, None));
        };
        let mut slave = configured::<S>(
            &mut values,
            &self.strings,
            resources,
            self.experiment.tolerance,
        )
        .map_err(|m| error(format!("FMU state has invalid parameters: {m}")))?;
        slave
            .restore_state(state)
            .map_err(|m| error(format!("FMU state does not fit the model: {m}")))?;
        Ok((values, Some(slave)))
    }

    /// Puts the instance into this state. The instance is left unchanged if that fails.
    pub fn restore<S: Slave>(&self, instance: &mut Instance<S>) -> Outcome<()> {
        let (values, slave) = self.rebuild::<S>(instance.resources.as_deref())?;
        if let Some(slave) = &slave {
            if let Some(name) = instance.check_outputs(slave, &values, &self.derivatives) {
                return Err(error(format!(
                    "FMU state refused: output {name} would not be finite"
                )));
            }
        }
        instance.phase = self.phase;
        instance.experiment = self.experiment;
        instance.time = self.time;
        instance.last_step_status = status_of(self.last_step_status).unwrap_or(Status::Ok);
        instance.values = values;
        instance.derivatives.clone_from(&self.derivatives);
        instance.slave = slave;
        instance.strings.values.clone_from(&self.strings);
        Ok(())
    }

    /// Everything but the slave's state, as fmi2SetupExperiment, fmi2Set* and
    /// fmi2SetRealInputDerivatives would have checked it.
    fn check<S: Slave>(&self) -> Result<(), String> {
        let description = S::description();
        let n = description.variables.len();
        if self.guid != description.guid {
            return Err("it belongs to another model (GUID differs)".into());
        }
        if self.values.len() != n || self.derivatives.len() != description.input_slots() {
            return Err("wrong number of variables".into());
        }
        let same_strings = self.strings.len() == description.string_starts.len()
            && self
                .strings
                .iter()
                .zip(description.string_starts)
                .all(|((a, _), (b, _))| a == b);
        if !same_strings {
            return Err("wrong String variables".into());
        }
        self.check_phase()?;
        self.experiment.validate()?;
        self.check_time()?;
        for (v, value) in description.variables.iter().zip(&self.values) {
            check_value(v, *value)?;
        }
        // (the derivatives cover the input slots only: their length was checked above)
        for (v, derivative) in description.variables.iter().zip(&self.derivatives) {
            check_derivative(v, *derivative)?;
        }
        Ok(())
    }

    fn check_phase(&self) -> Result<(), String> {
        let phase = self.phase;
        let status = status_of(self.last_step_status).ok_or_else(|| {
            format!(
                "last step status {} is not OK or Discard",
                self.last_step_status
            )
        })?;
        if phase == Phase::Fatal {
            return Err("its state is Fatal".into());
        }
        if !self.experiment.defined && !matches!(phase, Phase::Instantiated | Phase::Error) {
            return Err(format!(
                "state {} without fmi2SetupExperiment",
                phase.name()
            ));
        }
        let initialized = matches!(
            phase,
            Phase::StepComplete | Phase::StepFailed | Phase::Terminated
        );
        if initialized && self.slave_state.is_none() {
            return Err(format!("state {} without a model state", phase.name()));
        }
        if (phase == Phase::StepFailed) != (status == Status::Discard)
            && !matches!(phase, Phase::Terminated | Phase::Error)
        {
            return Err(format!(
                "last step status {} in state {}",
                status.name(),
                phase.name()
            ));
        }
        Ok(())
    }

    fn check_time(&self) -> Result<(), String> {
        let (t, e) = (self.time, &self.experiment);
        if !t.is_finite() {
            return Err(format!("time {t} is not finite"));
        }
        let before_init = matches!(self.phase, Phase::Instantiated | Phase::InitializationMode);
        if before_init && t != e.start_time {
            return Err(format!("time {t} before initialization is not startTime"));
        }
        let slack = 1e-9 * t.abs().max(1.0);
        let past_stop = e.stop_time.is_some_and(|stop| t > stop + slack);
        if t < e.start_time || past_stop {
            return Err(format!("time {t} is outside the experiment {e:?}"));
        }
        Ok(())
    }
    pub fn serialize(&self) -> Vec<u8> {
        let payload = bincode::options()
            .serialize(self)
            .expect("a snapshot always serializes");
        let mut bytes = Vec::with_capacity(payload.len() + 20);
        bytes.extend_from_slice(MAGIC);
        bytes.extend_from_slice(&VERSION.to_le_bytes());
        bytes.extend_from_slice(&(payload.len() as u32).to_le_bytes());
        bytes.extend_from_slice(&payload);
        bytes.extend_from_slice(&crc32fast::hash(&bytes).to_le_bytes());
        bytes
    }

    /// Decodes and checks a serialized state; `resources` is the instance's resources folder
    /// (a slave may read files from it when it is configured).
    pub fn deserialize<S: Slave>(
        bytes: &[u8],
        resources: Option<&std::path::Path>,
    ) -> Outcome<Snapshot> {
        let header = MAGIC.len() + 8;
        if bytes.len() < header + 4 || &bytes[..MAGIC.len()] != MAGIC {
            return Err(error("not a serialized FMU state of this FMU (bad header)"));
        }
        let word = |at: usize| u32::from_le_bytes(bytes[at..at + 4].try_into().expect("4 bytes"));
        if word(MAGIC.len()) != VERSION {
            return Err(error("serialized FMU state has an unsupported version"));
        }
        let length = word(MAGIC.len() + 4) as usize;
        if bytes.len() != header + length + 4 {
            return Err(error(format!(
                "serialized FMU state is truncated or padded: {} bytes, expected {}",
                bytes.len(),
                header + length + 4
            )));
        }
        let body = &bytes[..header + length];
        if crc32fast::hash(body) != word(header + length) {
            return Err(error(
                "serialized FMU state is corrupted (checksum mismatch)",
            ));
        }
        let snapshot: Snapshot = bincode::options()
            .with_limit(length as u64)
            .deserialize(&body[header..])
            .map_err(|e| error(format!("serialized FMU state cannot be decoded: {e}")))?;
        snapshot.rebuild::<S>(resources)?;
        Ok(snapshot)
    }
}

fn status_of(code: u8) -> Option<Status> {
    match code {
        0 => Some(Status::Ok),
        2 => Some(Status::Discard),
        _ => None,
    }
}

/// A stored value: what the master may set is checked as fmi2Set* checks it (in any phase: a
/// state may hold values set before initialization); calculated parameters are recomputed;
/// everything else must be the start value of the model description.
fn check_value(v: &Variable, value: f64) -> Result<(), String> {
    if v.kind == Kind::String {
        // Its text is in `strings` (checked above); the numeric slot is a placeholder.
        return Ok(());
    }
    if v.settable_before_init() || v.settable_after_init() {
        return value_problem(v, value).map_or(Ok(()), Err);
    }
    if v.causality == Causality::CalculatedParameter {
        return Ok(());
    }
    let start = v.start.unwrap_or(f64::NAN);
    if value.to_bits() == start.to_bits() {
        Ok(())
    } else {
        Err(format!("{} = {value} is not its start value", v.name))
    }
}

/// An input derivative exists only for a continuous Real input and is finite.
fn check_derivative(v: &Variable, derivative: Option<f64>) -> Result<(), String> {
    match derivative {
        None => Ok(()),
        Some(d) if v.causality == Causality::Input && v.kind == Kind::Real && d.is_finite() => {
            Ok(())
        }
        Some(d) => Err(format!("input derivative {d} for {}", v.name)),
    }
}
