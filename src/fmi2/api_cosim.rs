//! fmi2DoStep, input/output derivatives, directional derivatives, status queries.

use libc::c_int;

use super::api_values::HUGE_INPUT;
use super::description::{Causality, Kind};
use super::guard::{self, call, non_null, slice, slice_mut};
use super::instance::{error, failure, Failure, Instance, Outcome};
use super::phase::{self, Phase};
use super::slave::Slave;
use super::trace;
use super::types::*;

/// Highest order fmi2GetRealOutputDerivatives serves (maxOutputDerivativeOrder in
/// modelDescription/shared/cosimulation.xml).
pub const MAX_OUTPUT_DERIVATIVE_ORDER: c_int = 2;

/// Allowed mismatch between the master's communication point and the FMU's time.
fn time_tolerance(time: f64, step: f64) -> f64 {
    (1e-9 * time.abs().max(1.0)).min(0.5 * step)
}

/// # Safety
/// `c` as for every FMI function.
pub unsafe fn do_step<S: Slave>(
    c: fmi2Component,
    current_communication_point: f64,
    step_size: f64,
    no_set_fmu_state_prior: fmi2Boolean,
) -> Status {
    let (t, h) = (current_communication_point, step_size);
    // SAFETY: `c` is looked up in the registry by `fast` and `call` (this function's contract).
    unsafe {
        if let Some(status) = guard::fast::<S, _>(c, |inst| step_lane(inst, t, h)) {
            return status;
        }
        do_step_full::<S>(c, t, h, no_set_fmu_state_prior)
    }
}

/// fmi2DoStep's fast lane (`guard::fast`): a configured slave in StepComplete and a step the
/// checks of [`check_step`] accept; anything else declines before changing anything. Once the
/// step runs the lane reports its outcome itself, as the full path does: a discarded step
/// (the transaction put everything back) and a panic (the instance goes to Error).
#[inline(always)]
fn step_lane<S: Slave>(inst: &mut Instance<S>, t: f64, h: f64) -> Option<Status> {
    if !(inst.phase.is_in(phase::STEP_COMPLETE) && inst.slave.is_some() && step_fits(inst, t, h)) {
        return None;
    }
    Some(match guard::attempt(|| inst.transaction(h)) {
        Ok(outcome) => step_outcome(inst, t, h, outcome),
        Err(panic) => guard::panicked(inst, "fmi2DoStep", &panic),
    })
}

/// The status of a step of `h` from `t` whose transaction ended with `outcome`: the FMU's
/// time moves on, or the step is discarded.
#[inline(always)]
fn step_outcome<S: Slave>(
    inst: &mut Instance<S>,
    t: f64,
    h: f64,
    outcome: Result<(), String>,
) -> Status {
    match outcome {
        Ok(()) => {
            inst.time = t + h;
            inst.last_step_status = Status::Ok;
            Status::Ok
        }
        Err(reason) => discarded(inst, t, h, &reason),
    }
}

/// fmi2DoStep with every check and message (out of line).
///
/// # Safety
/// As for fmi2DoStep.
#[inline(never)]
unsafe fn do_step_full<S: Slave>(
    c: fmi2Component,
    current_communication_point: f64,
    step_size: f64,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2DoStep",
            move || {
                format!("currentCommunicationPoint = {current_communication_point}, communicationStepSize = {step_size}, noSetFMUStatePriorToCurrentPoint = {_no_set_fmu_state_prior}")
            },
            move |inst| {
                inst.require("fmi2DoStep", phase::STEP_COMPLETE)?;
                check_step(inst, current_communication_point, step_size)?;
                if inst.log.wants_calls() {
                    let (t, h) = (current_communication_point, step_size);
                    inst.log.call(&format!(
                        "fmi2DoStep(currentCommunicationPoint = {t}, communicationStepSize = {h})"
                    ));
                }
                inst.ensure_configured()?;
                let outcome = inst.transaction(step_size);
                Ok(step_outcome(
                    inst,
                    current_communication_point,
                    step_size,
                    outcome,
                ))
            },
        )
    }
}

/// A step that could not be completed: the instance keeps the state, inputs and outputs of the
/// step's start (fmi2LastSuccessfulTime) and goes to StepFailed (FMI 2.0 section 4.2.3).
#[cold]
#[inline(never)]
fn discarded<S: Slave>(inst: &mut Instance<S>, t: f64, h: f64, reason: &str) -> Status {
    inst.phase = Phase::StepFailed;
    inst.last_step_status = Status::Discard;
    let message = format!(
        "fmi2DoStep: step from t = {t} by {h} discarded, the FMU stays at t = {}: {reason}",
        inst.time
    );
    inst.log
        .message(Status::Discard, "logStatusDiscard", &message);
    Status::Discard
}

/// A step of `h` from `t` is positive and finite, starts at the FMU's time and ends before
/// stopTime (each within [`time_tolerance`]).
#[inline(always)]
fn step_fits<S: Slave>(inst: &Instance<S>, t: f64, h: f64) -> bool {
    let step_ok = h.is_finite() && h > 0.0;
    let time_ok = t.is_finite() && (t - inst.time).abs() <= time_tolerance(inst.time, h);
    let stop_ok = inst
        .experiment
        .stop_time
        .is_none_or(|stop| t + h <= stop + time_tolerance(stop, h));
    step_ok && time_ok && stop_ok
}

#[inline]
fn check_step<S: Slave>(inst: &Instance<S>, t: f64, h: f64) -> Outcome<()> {
    if step_fits(inst, t, h) {
        Ok(())
    } else {
        Err(step_refusal(inst.time, inst.experiment.stop_time, t, h))
    }
}

/// Why `check_step` refused a step of `h` from `t` (FMU time `time`).
#[cold]
#[inline(never)]
fn step_refusal(time: f64, stop: Option<f64>, t: f64, h: f64) -> Failure {
    if !(h.is_finite() && h > 0.0) {
        return error(format!(
            "communicationStepSize {h} must be positive and finite"
        ));
    }
    if !t.is_finite() || (t - time).abs() > time_tolerance(time, h) {
        return error(format!(
            "currentCommunicationPoint {t} does not match the FMU's time {time}"
        ));
    }
    let stop = stop.unwrap_or(f64::INFINITY);
    error(format!("step to {} goes past stopTime {stop}", t + h))
}

/// # Safety
/// `c` as for every FMI function.
pub unsafe fn cancel_step<S: Slave>(c: fmi2Component) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(c, "fmi2CancelStep", String::new, |inst| {
            Err(error(format!(
                "not allowed in state {}: no asynchronous step is ever in progress \
                 (canRunAsynchronuously is false)",
                inst.phase.name()
            )))
        })
    }
}

/// # Safety
/// As for fmi2SetRealInputDerivatives.
pub unsafe fn set_real_input_derivatives<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2SetRealInputDerivatives",
            || {
                format!(
                    "{}, order = {}",
                    trace::named(S::description(), vr, Some(value), n),
                    trace::list(order, n)
                )
            },
            |inst| {
                inst.require("fmi2SetRealInputDerivatives", phase::SETTABLE)?;
                let (vrs, orders) = (slice(vr, n, "vr")?, slice(order, n, "order")?);
                let values = slice(value, n, "value")?;
                let mut ignored = false;
                for i in 0..n {
                    continuous_input(inst, vrs[i])?;
                    if orders[i] < 1 || !values[i].is_finite() {
                        let (o, v) = (orders[i], values[i]);
                        return Err(error(format!(
                            "order {o} / value {v} invalid for input {}",
                            vrs[i]
                        )));
                    }
                    ignored |= orders[i] > 1;
                }
                let huge = values.iter().any(|v| v.abs() > HUGE_INPUT);
                let previous = huge.then(|| (inst.values.clone(), inst.derivatives.clone()));
                for i in (0..n).filter(|i| orders[*i] == 1) {
                    let slot = continuous_input(inst, vrs[i])?;
                    inst.derivatives[slot] = Some(values[i]);
                }
                if let Some((values, derivatives)) = previous {
                    inst.keep_outputs_finite(values, derivatives)?;
                }
                if ignored {
                    return Err(failure(
                        Status::Warning,
                        "derivatives of order > 1 are ignored: inputs are lines over a step".into(),
                    ));
                }
                Ok(Status::Ok)
            },
        )
    }
}

fn continuous_input<S: Slave>(inst: &Instance<S>, vr: u32) -> Outcome<usize> {
    let (slot, v) = inst.variable(vr, Kind::Real)?;
    if v.causality != Causality::Input {
        return Err(error(format!("{} is not an input", v.name)));
    }
    Ok(slot)
}

/// # Safety
/// As for fmi2GetRealOutputDerivatives.
pub unsafe fn get_real_output_derivatives<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetRealOutputDerivatives",
            || {
                format!(
                    "{}, order = {}",
                    trace::named::<f64>(S::description(), vr, None, n),
                    trace::list(order, n)
                )
            },
            |inst| {
                inst.require("fmi2GetRealOutputDerivatives", phase::AFTER_INIT)?;
                let (vrs, orders) = (slice(vr, n, "vr")?, slice(order, n, "order")?);
                let out = slice_mut(value, n, "value")?;
                inst.ensure_configured()?;
                for i in 0..n {
                    let (_, v) = inst.variable(vrs[i], Kind::Real)?;
                    if v.causality != Causality::Output {
                        return Err(error(format!("{} is not an output", v.name)));
                    }
                    if !(1..=MAX_OUTPUT_DERIVATIVE_ORDER).contains(&orders[i]) {
                        let o = orders[i];
                        return Err(error(format!(
                            "order {o} outside 1..={MAX_OUTPUT_DERIVATIVE_ORDER} for {}",
                            v.name
                        )));
                    }
                    let slave = inst.slave.as_ref().expect("configured");
                    out[i] = slave
                        .output_derivative(vrs[i], orders[i] as u32, &inst.inputs())
                        .filter(|d| d.is_finite())
                        .ok_or_else(|| error(format!("no finite derivative for {}", v.name)))?;
                }
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2GetDirectionalDerivative.
pub unsafe fn get_directional_derivative<S: Slave>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetDirectionalDerivative",
            || {
                format!(
                    "vUnknown = {}, vKnown with dvKnown = {}",
                    trace::named::<f64>(S::description(), unknown, None, n_unknown),
                    trace::named(S::description(), known, Some(dv_known), n_known)
                )
            },
            |inst| {
                inst.require("fmi2GetDirectionalDerivative", phase::READABLE)?;
                let unknowns = slice(unknown, n_unknown, "vUnknown_ref")?;
                let knowns = slice(known, n_known, "vKnown_ref")?;
                let seeds = slice(dv_known, n_known, "dvKnown")?;
                let out = slice_mut(dv_unknown, n_unknown, "dvUnknown")?;
                if let Some(bad) = seeds.iter().find(|s| !s.is_finite()) {
                    return Err(error(format!("seed {bad} is not finite")));
                }
                for vr in knowns {
                    continuous_input(inst, *vr)?;
                }
                inst.ensure_configured()?;
                for (vr, out) in unknowns.iter().zip(out.iter_mut()) {
                    let (_, v) = inst.variable(*vr, Kind::Real)?;
                    let slave = inst.slave.as_ref().expect("configured");
                    let inputs = inst.inputs();
                    let mut sum = 0.0;
                    for (k, seed) in knowns.iter().zip(seeds) {
                        let partial =
                            slave.partial_derivative(*vr, *k, &inputs).ok_or_else(|| {
                                error(format!("{} is not an output of the inputs", v.name))
                            })?;
                        sum += partial * seed;
                    }
                    if !sum.is_finite() {
                        return Err(error(format!("the derivative of {} is not finite", v.name)));
                    }
                    *out = sum;
                }
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2GetStatus.
pub unsafe fn get_status<S: Slave>(c: fmi2Component, kind: c_int, value: *mut c_int) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetStatus",
            || format!("kind = {kind}"),
            |inst| {
                inst.require("fmi2GetStatus", phase::STATUS)?;
                let value = non_null(value, "value")?;
                if kind != FMI2_DO_STEP_STATUS {
                    return Err(no_status("fmi2Status", kind, "fmi2DoStepStatus"));
                }
                *value = inst.last_step_status as c_int;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2GetRealStatus.
pub unsafe fn get_real_status<S: Slave>(c: fmi2Component, kind: c_int, value: *mut f64) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetRealStatus",
            || format!("kind = {kind}"),
            |inst| {
                inst.require("fmi2GetRealStatus", phase::STATUS)?;
                let value = non_null(value, "value")?;
                if kind != FMI2_LAST_SUCCESSFUL_TIME {
                    return Err(no_status("fmi2Real", kind, "fmi2LastSuccessfulTime"));
                }
                *value = inst.time;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2GetIntegerStatus.
pub unsafe fn get_integer_status<S: Slave>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Integer,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetIntegerStatus",
            || format!("kind = {kind}"),
            |inst| {
                inst.require("fmi2GetIntegerStatus", phase::STATUS)?;
                non_null(value, "value")?;
                Err(no_status("fmi2Integer", kind, "none"))
            },
        )
    }
}

/// # Safety
/// As for fmi2GetBooleanStatus.
pub unsafe fn get_boolean_status<S: Slave>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetBooleanStatus",
            || format!("kind = {kind}"),
            |inst| {
                inst.require("fmi2GetBooleanStatus", phase::STATUS)?;
                let value = non_null(value, "value")?;
                if kind != FMI2_TERMINATED {
                    return Err(no_status("fmi2Boolean", kind, "fmi2Terminated"));
                }
                *value = FMI2_FALSE;
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2GetStringStatus.
pub unsafe fn get_string_status<S: Slave>(
    c: fmi2Component,
    kind: c_int,
    value: *mut fmi2String,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetStringStatus",
            || format!("kind = {kind}"),
            |inst| {
                inst.require("fmi2GetStringStatus", phase::STATUS)?;
                let value = non_null(value, "value")?;
                *value = c"".as_ptr();
                if kind != FMI2_PENDING_STATUS {
                    return Err(no_status("fmi2String", kind, "fmi2PendingStatus"));
                }
                Err(failure(
                    Status::Discard,
                    "fmi2PendingStatus: no step is pending (fmi2DoStep never returns fmi2Pending)"
                        .into(),
                ))
            },
        )
    }
}

/// fmi2Get*Status asked for a kind this function does not serve (FMI 2.0 section 4.2.3: the
/// status is fmi2Discard).
#[cold]
#[inline(never)]
fn no_status(type_name: &str, kind: c_int, served: &str) -> Failure {
    let name = match kind {
        FMI2_DO_STEP_STATUS => "fmi2DoStepStatus",
        FMI2_PENDING_STATUS => "fmi2PendingStatus",
        FMI2_LAST_SUCCESSFUL_TIME => "fmi2LastSuccessfulTime",
        FMI2_TERMINATED => "fmi2Terminated",
        _ => "not an fmi2StatusKind",
    };
    failure(
        Status::Discard,
        format!(
            "status kind {kind} ({name}) has no {type_name} value; this function serves {served}"
        ),
    )
}
