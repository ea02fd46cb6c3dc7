//! The C boundary: pointer checks, panic containment and status logging for every call.

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{error, Instance, Outcome, Refusal, MAGIC};
use super::phase::Phase;
use super::slave::Slave;
use super::types::{fmi2Component, fmi2String, Status};

/// The instance behind `c`, or `None` for NULL or a pointer that is not a live instance.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` of this FMU.
unsafe fn instance<'a, S: Slave>(c: fmi2Component) -> Option<&'a mut Instance<S>> {
    let instance = (c as *mut Instance<S>).as_mut()?;
    (instance.magic == MAGIC).then_some(instance)
}

/// Runs `body` on the instance behind `c`: refuses NULL and freed instances, contains panics,
/// logs failures through the master's logger and moves the instance to the Error state on
/// fmi2Error (FMI 2.0 section 2.1.3).
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` of this FMU.
pub unsafe fn call<S: Slave>(
    c: fmi2Component,
    function: &str,
    body: impl FnOnce(&mut Instance<S>) -> Outcome,
) -> Status {
    let Some(instance) = instance::<S>(c) else {
        return Status::Error;
    };
    if instance.phase == Phase::Fatal {
        return Status::Fatal;
    }
    if instance.log.wants_calls() {
        log_call(instance, function);
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => refused(instance, function, &failure),
        Err(panic) => {
            let text = panic_text(panic.as_ref());
            let failure = error(format!("internal error (please report): {text}"));
            refused(instance, function, &failure)
        }
    }
}

/// logCalls: the function and the state it was called in.
#[cold]
#[inline(never)]
fn log_call<S: Slave>(instance: &Instance<S>, function: &str) {
    let state = instance.phase.name();
    let message = format!("{function} in state {state}");
    instance.log.message(Status::Ok, "logCalls", &message);
}

/// Logs a refused call and moves the instance to the Error (Fatal) state on fmi2Error
/// (fmi2Fatal); returns the status for the master.
#[cold]
#[inline(never)]
fn refused<S: Slave>(instance: &mut Instance<S>, function: &str, failure: &Refusal) -> Status {
    let category = if failure.status >= Status::Error {
        "logStatusError"
    } else {
        "logStatusWarning"
    };
    let message = format!("{function}: {}", failure.message);
    instance.log.message(failure.status, category, &message);
    match failure.status {
        Status::Fatal => instance.phase = Phase::Fatal,
        Status::Error => instance.phase = Phase::Error,
        _ => {}
    }
    failure.status
}

fn panic_text(panic: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = panic.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = panic.downcast_ref::<String>() {
        s.clone()
    } else {
        "panic".into()
    }
}

/// A slice from a C array; NULL is accepted only for an empty array.
///
/// # Safety
/// A non-NULL `ptr` must point to `n` valid elements.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Outcome<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(error(format!("{what} is NULL but its length is {n}")));
    }
    Ok(std::slice::from_raw_parts(ptr, n))
}

/// A mutable slice from a C array; NULL is accepted only for an empty array.
///
/// # Safety
/// A non-NULL `ptr` must point to `n` valid, writable elements.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Outcome<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(error(format!("{what} is NULL but its length is {n}")));
    }
    Ok(std::slice::from_raw_parts_mut(ptr, n))
}

/// A pointer the caller must supply for a result.
pub fn non_null<T>(ptr: *mut T, what: &str) -> Outcome<*mut T> {
    if ptr.is_null() {
        Err(error(format!("{what} is NULL")))
    } else {
        Ok(ptr)
    }
}

/// A C string as UTF-8.
///
/// # Safety
/// A non-NULL `s` must point to a NUL-terminated string.
pub unsafe fn text<'a>(s: fmi2String, what: &str) -> Outcome<&'a str> {
    if s.is_null() {
        return Err(error(format!("{what} is NULL")));
    }
    CStr::from_ptr(s)
        .to_str()
        .map_err(|_| error(format!("{what} is not valid UTF-8")))
}
