//! fmi2Get/Set Real, Integer, Boolean, String.

use super::description::{Causality, Kind};
use super::guard::{self, call, slice, slice_mut, text};
use super::instance::{error, Instance, Outcome};
use super::phase;
use super::slave::Slave;
use super::trace;
use super::types::*;

/// Reads variables of `kind` into `out`, converted by `convert`.
unsafe fn get<S: Slave, T: std::fmt::Display>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    convert: impl Fn(f64) -> T + Copy,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            function,
            move || trace::named::<f64>(S::description(), vr, None, n),
            move |inst| {
                inst.require(function, phase::READABLE)?;
                let vrs = slice(vr, n, "vr")?;
                let out = slice_mut(out, n, "value")?;
                inst.prepare_reads(vrs)?;
                let inputs = inst.inputs();
                for (vr, out) in vrs.iter().zip(out.iter_mut()) {
                    let (slot, _) = inst.variable(*vr, kind)?;
                    *out = convert(inst.read(slot, &inputs)?);
                }
                log_results(inst, out);
                Ok(Status::Ok)
            },
        )
    }
}

/// A Real is never returned non-finite with fmi2OK (the last line of defence: steps, inputs and
/// restored states are already checked).
#[inline]
fn finite<S: Slave>(inst: &Instance<S>, vrs: &[u32], out: &[f64]) -> Outcome<()> {
    match out.iter().position(|y| !y.is_finite()) {
        None => Ok(()),
        Some(i) => Err(non_finite(inst, vrs[i], out[i])),
    }
}

#[cold]
#[inline(never)]
fn non_finite<S: Slave>(inst: &Instance<S>, vr: u32, value: f64) -> super::instance::Failure {
    let name = inst.description().variable(vr).map_or("?", |v| v.name);
    error(format!(
        "{name} [{vr}] evaluates to {value}, which is not finite"
    ))
}

/// logCalls: the values a get call returns, for the call's message (nothing is formatted when
/// logCalls is off).
#[inline]
fn log_results<S: Slave, T: std::fmt::Display>(inst: &mut Instance<S>, out: &[T]) {
    if inst.log.wants_calls() {
        // SAFETY: `out` is a slice, so its pointer holds out.len() elements.
        inst.returned = Some(unsafe { trace::list(out.as_ptr(), out.len()) });
    }
}

/// Checks every value first, then writes them all: a refused call changes nothing. Out of
/// line: the fast lanes' callers keep a small frame.
#[inline(never)]
unsafe fn set<S: Slave, T: Copy + std::fmt::Display>(
    c: fmi2Component,
    function: &str,
    kind: Kind,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const T,
    convert: impl Fn(T) -> f64 + Copy,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            function,
            move || trace::named(S::description(), vr, Some(values), n),
            move |inst| {
                inst.require(function, phase::SETTABLE)?;
                let vrs = slice(vr, n, "vr")?;
                let values = slice(values, n, "value")?;
                // The hot path: inputs of this type, in [min, max], of ordinary magnitude
                // (settable in every state `require` let through): one table load each.
                if write_plain_inputs(inst, kind, vrs, values, convert) {
                    return Ok(Status::Ok);
                }
                set_checked(inst, kind, vrs, values, convert)
            },
        )
    }
}

/// Whether every value goes to an input of `kind` and is in its [min, max] and of ordinary
/// magnitude (the set call's common case, checked from the generated access table).
#[inline(always)]
fn plain_input_writes<S: Slave, T: Copy>(
    kind: Kind,
    vrs: &[fmi2ValueReference],
    values: &[T],
    convert: impl Fn(T) -> f64 + Copy,
) -> bool {
    let description = S::description();
    vrs.iter().zip(values).all(|(vr, value)| {
        description
            .access(*vr)
            .is_some_and(|a| a.plain_input_write(kind, convert(*value), HUGE_INPUT))
    })
}

/// Writes every value if each goes to an input of `kind`, in its [min, max] and of ordinary
/// magnitude (the set call's common case: one table load each); else writes nothing and
/// returns false. Panic-free (the fast lane's, `guard::fast`); the caller checked the state.
#[inline(always)]
fn write_plain_inputs<S: Slave, T: Copy>(
    inst: &mut Instance<S>,
    kind: Kind,
    vrs: &[fmi2ValueReference],
    values: &[T],
    convert: impl Fn(T) -> f64 + Copy,
) -> bool {
    if !plain_input_writes::<S, T>(kind, vrs, values, convert) {
        return false;
    }
    for (vr, value) in vrs.iter().zip(values) {
        if let Some(access) = S::description().access(*vr) {
            inst.write_input(access.slot as usize, convert(*value));
        }
    }
    true
}

/// A set call beyond the hot path: every check with its message (a refusal changes nothing),
/// then the writes (parameters, start values, huge inputs).
#[cold]
#[inline(never)]
fn set_checked<S: Slave, T: Copy>(
    inst: &mut Instance<S>,
    kind: Kind,
    vrs: &[fmi2ValueReference],
    values: &[T],
    convert: impl Fn(T) -> f64 + Copy,
) -> Outcome {
    let writes: Vec<(fmi2ValueReference, f64)> = vrs
        .iter()
        .zip(values)
        .map(|(vr, value)| (*vr, convert(*value)))
        .collect();
    if check_writes(inst, kind, &writes)? {
        return set_carefully(inst, kind, &writes);
    }
    for (vr, value) in &writes {
        let (slot, _) = inst.variable(*vr, kind)?;
        let retune = inst.write(slot, *value);
        debug_assert!(!retune, "an input needs no retuning");
    }
    Ok(Status::Ok)
}

/// Writes checked values of which one is not an input or is huge. A parameter change during
/// the simulation may be refused by the model, a huge input may overflow an output: keeps what
/// to put back first.
#[cold]
#[inline(never)]
fn set_carefully<S: Slave>(
    inst: &mut Instance<S>,
    kind: Kind,
    writes: &[(fmi2ValueReference, f64)],
) -> Outcome {
    let huge = writes.iter().any(|(_, v)| v.abs() > HUGE_INPUT);
    let previous = inst.values.clone();
    let derivatives = huge.then(|| inst.derivatives.clone());
    let mut retune = false;
    for (vr, value) in writes {
        let (slot, _) = inst.variable(*vr, kind)?;
        retune |= inst.write(slot, *value);
    }
    if retune {
        inst.retune(previous.clone())?;
    }
    if let Some(derivatives) = derivatives {
        inst.keep_outputs_finite(previous, derivatives)?;
    }
    Ok(Status::Ok)
}

/// Inputs above this magnitude are checked for overflowing an output when they are set.
pub const HUGE_INPUT: f64 = 1e100;

/// Checks every value; true if one of them is not an input (a parameter or start value) or is
/// huge (above [`HUGE_INPUT`]).
#[inline]
fn check_writes<S: Slave>(
    inst: &Instance<S>,
    kind: Kind,
    writes: &[(fmi2ValueReference, f64)],
) -> Outcome<bool> {
    let mut careful = false;
    for &(vr, value) in writes {
        let (slot, v) = inst.variable(vr, kind)?;
        inst.check_write(slot, value)?;
        careful |= v.causality != Causality::Input || value.abs() > HUGE_INPUT;
    }
    Ok(careful)
}

fn to_integer(v: f64) -> fmi2Integer {
    v as fmi2Integer
}

fn to_boolean(v: f64) -> fmi2Boolean {
    if v != 0.0 {
        FMI2_TRUE
    } else {
        FMI2_FALSE
    }
}

/// # Safety
/// As for fmi2GetReal.
pub unsafe fn get_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `fast` and `call`; the pointer arguments are
    // the master's, valid as the FMI standard requires of them (this function's contract).
    unsafe {
        let lane = |inst: &mut Instance<S>| {
            if value.is_null() {
                return None;
            }
            let vrs = raw_slice(vr, n)?;
            // SAFETY: non-NULL, and `n` writable elements by the FMI contract.
            let out = std::slice::from_raw_parts_mut(value, n);
            get_real_lane(inst, vrs, out)
        };
        if let Some(status) = guard::fast::<S, _>(c, lane) {
            return status;
        }
        get_real_full::<S>(c, vr, n, value)
    }
}

/// fmi2GetReal's fast lane (`guard::fast`): Real outputs and locals of a configured slave in a
/// readable state, every value finite. Anything else declines (the full path then reports it).
#[inline(always)]
fn get_real_lane<S: Slave>(inst: &Instance<S>, vrs: &[u32], out: &mut [f64]) -> Option<Status> {
    let description = S::description();
    let computed = |vr: &u32| {
        description
            .access(*vr)
            .is_some_and(|a| a.computed && a.kind == Some(Kind::Real))
    };
    if !inst.phase.is_in(phase::READABLE) {
        return None;
    }
    let slave = inst.slave.as_ref()?;
    if let ([vr], [y]) = (vrs, &mut *out) {
        // One variable, the commonest call: its row found once (`Slave::evaluate`).
        if !computed(vr) {
            return None;
        }
        let value = guard::contained(|| slave.evaluate(*vr, &inst.inputs()))??;
        *y = value;
        return value.is_finite().then_some(Status::Ok);
    }
    if !vrs.iter().all(computed) {
        return None;
    }
    let evaluated = guard::contained(|| slave.evaluate_into(vrs, &inst.inputs(), out))?;
    (evaluated && out.iter().all(|y| y.is_finite())).then_some(Status::Ok)
}

/// fmi2GetReal with every check and message (out of line).
///
/// # Safety
/// As for fmi2GetReal.
#[inline(never)]
unsafe fn get_real_full<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetReal",
            move || trace::named::<f64>(S::description(), vr, None, n),
            move |inst| {
                inst.require("fmi2GetReal", phase::READABLE)?;
                let vrs = slice(vr, n, "vr")?;
                let out = slice_mut(value, n, "value")?;
                // (the usual call, Real outputs of a configured slave, took the fast lane
                // unless logCalls is on: every variable is read on its own here)
                inst.prepare_reads(vrs)?;
                let inputs = inst.inputs();
                for (vr, out) in vrs.iter().zip(out.iter_mut()) {
                    let (slot, _) = inst.variable(*vr, Kind::Real)?;
                    *out = inst.read(slot, &inputs)?;
                }
                finite(inst, vrs, out)?;
                log_results(inst, out);
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2GetInteger.
pub unsafe fn get_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe { get::<S, fmi2Integer>(c, "fmi2GetInteger", Kind::Integer, vr, n, value, to_integer) }
}

/// # Safety
/// As for fmi2GetBoolean.
pub unsafe fn get_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe { get::<S, fmi2Boolean>(c, "fmi2GetBoolean", Kind::Boolean, vr, n, value, to_boolean) }
}

/// # Safety
/// As for fmi2SetReal.
pub unsafe fn set_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `fast` and `call`; the pointer arguments are
    // the master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        let lane = |inst: &mut Instance<S>| {
            let (vrs, values) = (raw_slice(vr, n)?, raw_slice(value, n)?);
            set_real_lane(inst, vrs, values)
        };
        if let Some(status) = guard::fast::<S, _>(c, lane) {
            return status;
        }
        set::<S, f64>(c, "fmi2SetReal", Kind::Real, vr, n, value, |v| v)
    }
}

/// A non-empty C array as a slice, `None` for NULL or length 0 (the fast lanes leave those to
/// the full path and its messages).
///
/// # Safety
/// A non-NULL `ptr` must point to `n` valid elements.
#[inline(always)]
unsafe fn raw_slice<'a, T>(ptr: *const T, n: usize) -> Option<&'a [T]> {
    if ptr.is_null() || n == 0 {
        return None;
    }
    // SAFETY: `ptr` is non-NULL and points to `n` elements (this function's contract).
    Some(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// fmi2SetReal's fast lane (`guard::fast`: panic-free): inputs, each value in its [min, max]
/// and of ordinary magnitude, in a state that lets inputs be set. Anything else declines.
#[inline(always)]
fn set_real_lane<S: Slave>(inst: &mut Instance<S>, vrs: &[u32], values: &[f64]) -> Option<Status> {
    if let ([vr], [value]) = (vrs, values) {
        return set_one_real(inst, *vr, *value);
    }
    let written = inst.phase.is_in(phase::SETTABLE)
        && write_plain_inputs(inst, Kind::Real, vrs, values, |v| v);
    written.then_some(Status::Ok)
}

/// The fast lane of one variable: one table load for the checks and the slot.
#[inline(always)]
fn set_one_real<S: Slave>(inst: &mut Instance<S>, vr: u32, value: f64) -> Option<Status> {
    let access = S::description().access(vr)?;
    let plain = access.plain_input_write(Kind::Real, value, HUGE_INPUT);
    if !(plain && inst.phase.is_in(phase::SETTABLE)) {
        return None;
    }
    inst.write_input(access.slot as usize, value);
    Some(Status::Ok)
}

/// # Safety
/// As for fmi2SetInteger.
pub unsafe fn set_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe { set::<S, fmi2Integer>(c, "fmi2SetInteger", Kind::Integer, vr, n, value, f64::from) }
}

/// # Safety
/// As for fmi2SetBoolean.
pub unsafe fn set_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        set::<S, fmi2Boolean>(c, "fmi2SetBoolean", Kind::Boolean, vr, n, value, |b| {
            if b != FMI2_FALSE {
                1.0
            } else {
                0.0
            }
        })
    }
}

/// # Safety
/// As for fmi2GetString. The returned pointers stay valid until the next fmi2GetString.
pub unsafe fn get_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2GetString",
            || trace::named::<f64>(S::description(), vr, None, n),
            |inst| {
                inst.require("fmi2GetString", phase::READABLE)?;
                let vrs = slice(vr, n, "vr")?;
                let out = slice_mut(value, n, "value")?;
                let mut texts = Vec::with_capacity(n);
                for vr in vrs {
                    inst.variable(*vr, Kind::String)?;
                    texts.push(inst.strings.get(*vr).unwrap_or_default().to_string());
                }
                if inst.log.wants_calls() {
                    inst.returned = Some(format!("{texts:?}"));
                }
                for (out, ptr) in out.iter_mut().zip(inst.strings.hand_out(texts)) {
                    *out = ptr;
                }
                Ok(Status::Ok)
            },
        )
    }
}

/// # Safety
/// As for fmi2SetString. Every value is checked (a String variable settable now, a non-NULL,
/// UTF-8 C string) before any is written.
pub unsafe fn set_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> Status {
    // SAFETY: `c` is looked up in the registry by `call`; the pointer arguments are the
    // master's, valid as the FMI standard requires of them (this function's contract), and
    // are checked for NULL before use.
    unsafe {
        call::<S>(
            c,
            "fmi2SetString",
            || trace::named::<f64>(S::description(), vr, None, n),
            |inst| {
                inst.require("fmi2SetString", phase::SETTABLE)?;
                let vrs = slice(vr, n, "vr")?;
                let values = slice(value, n, "value")?;
                let mut checked = Vec::with_capacity(n);
                for (vr, value) in vrs.iter().zip(values) {
                    let (slot, _) = inst.variable(*vr, Kind::String)?;
                    // no min/max for text: only whether it may be set in this state
                    inst.check_write(slot, 0.0)?;
                    checked.push((slot, *vr, text(*value, "value")?.to_string()));
                }
                for (slot, vr, text) in checked {
                    inst.strings.set(vr, &text);
                    // String variables are fixed parameters: never a tuning during the run.
                    let _ = inst.write(slot, 0.0);
                }
                Ok(Status::Ok)
            },
        )
    }
}
