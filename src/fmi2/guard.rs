//! The C boundary: pointer checks, panic containment and status logging for every call.

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::instance::{error, Instance, Outcome, Refusal};
use super::phase::Phase;
use super::slave::Slave;
use super::types::{fmi2Component, fmi2String, Status};

/// The instance behind `c`, or `None` for NULL, a freed or forged pointer or an instance of
/// another model: only addresses in the registry are dereferenced.
///
/// # Safety
/// No other reference to the instance may be alive while the result is (the FMI standard
/// forbids concurrent calls on one instance).
#[inline(always)]
unsafe fn instance<'a, S: Slave>(c: fmi2Component) -> Option<&'a mut Instance<S>> {
    if !super::registry::is_live(c as usize, S::description().marker) {
        return None;
    }
    // SAFETY: the registry holds exactly the addresses of the boxed `Instance<S>` that
    // fmi2Instantiate of this model returned and fmi2FreeInstance has not freed yet, so `c` is
    // valid and aligned; exclusivity is the caller's contract.
    unsafe { (c as *mut Instance<S>).as_mut() }
}

/// Runs `body` on the instance behind `c`: refuses NULL and freed instances, contains panics,
/// logs failures through the master's logger and moves the instance to the Error state on
/// fmi2Error (FMI 2.0 section 2.1.3).
///
/// # Safety
/// `c` may be any pointer (it is looked up in the registry); the master must not call into the
/// same instance from two threads at once (FMI 2.0 section 2.1.1).
#[inline(always)]
pub unsafe fn call<S: Slave>(
    c: fmi2Component,
    function: &str,
    arguments: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<S>) -> Outcome,
) -> Status {
    // SAFETY: exclusivity is this function's contract.
    let Some(instance) = (unsafe { instance::<S>(c) }) else {
        return Status::Error;
    };
    if instance.phase == Phase::Fatal {
        return Status::Fatal;
    }
    if instance.log.wants_calls() {
        return traced(instance, function, arguments, body);
    }
    run(instance, function, body)
}

/// The fast lane of a frequent call (fmi2SetReal, fmi2GetReal, fmi2DoStep in the common case):
/// runs `lane` on the instance behind `c` without the panic containment and the logging of
/// [`call`], and returns what it returns. `None` (NULL, a freed or forged pointer, an instance in
/// the Fatal state, logCalls on, or `lane` declining) means: take the full path through [`call`],
/// which checks and reports everything again.
///
/// `lane` must not panic: it uses no indexing, `unwrap` or other operation that can, only
/// checked lookups (`get`), comparisons and float arithmetic, and it declines (`None`) before
/// changing anything whenever a check fails. Model code, which may panic, runs in it only
/// inside [`contained`].
///
/// # Safety
/// As for [`call`].
#[inline(always)]
pub unsafe fn fast<S: Slave, R>(
    c: fmi2Component,
    lane: impl FnOnce(&mut Instance<S>) -> Option<R>,
) -> Option<R> {
    // SAFETY: exclusivity is this function's contract.
    let instance = unsafe { instance::<S>(c) }?;
    if instance.phase == Phase::Fatal || instance.log.wants_calls() {
        return None;
    }
    lane(instance)
}

/// `body` with a panic contained: `None` if it panicked (the fast lane then declines, and the
/// full path, which runs the same code, reports the panic).
#[inline(always)]
pub fn contained<T>(body: impl FnOnce() -> T) -> Option<T> {
    catch_unwind(AssertUnwindSafe(body)).ok()
}

/// `body` with a panic contained, for a fast lane that has changed state before model code
/// ran and so cannot decline any more: the panic's message on a panic (report it with
/// [`panicked`]).
#[inline(always)]
pub fn attempt<T>(body: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(body)).map_err(|panic| panic_text(panic.as_ref()))
}

/// Reports a panic a fast lane caught ([`attempt`]) as the full path does: logged, and the
/// instance goes to the Error state.
#[cold]
#[inline(never)]
pub fn panicked<S: Slave>(instance: &mut Instance<S>, function: &str, text: &str) -> Status {
    let failure = error(format!("internal error (please report): {text}"));
    refused(instance, function, &failure)
}

/// Runs `body`, containing panics and reporting refusals (inlined into each FMI function:
/// its closures then live in registers, not in a frame built for the traced path).
#[inline(always)]
fn run<S: Slave>(
    instance: &mut Instance<S>,
    function: &str,
    body: impl FnOnce(&mut Instance<S>) -> Outcome,
) -> Status {
    match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
        Ok(Ok(status)) => status,
        Ok(Err(failure)) => refused(instance, function, &failure),
        Err(panic) => panicked(instance, function, &panic_text(panic.as_ref())),
    }
}

/// logCalls: one message per call, once it returned: the function, its arguments, the state it
/// was called in, the status and what a get call returned.
#[cold]
#[inline(never)]
fn traced<S: Slave>(
    instance: &mut Instance<S>,
    function: &str,
    arguments: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance<S>) -> Outcome,
) -> Status {
    let state = instance.phase.name();
    let arguments = catch_unwind(AssertUnwindSafe(arguments)).unwrap_or_default();
    instance.returned = None;
    let status = run(instance, function, body);
    let returned = instance
        .returned
        .take()
        .map_or(String::new(), |r| format!(", returned {r}"));
    let status_name = status.name();
    instance.log.call(&format!(
        "{function}({arguments}) in state {state}: {status_name}{returned}"
    ));
    status
}

/// Logs a refused call and moves the instance to the Error (Fatal) state on fmi2Error
/// (fmi2Fatal); returns the status for the master.
#[cold]
#[inline(never)]
fn refused<S: Slave>(instance: &mut Instance<S>, function: &str, failure: &Refusal) -> Status {
    let category = match failure.status {
        Status::Error | Status::Fatal => "logStatusError",
        Status::Discard => "logStatusDiscard",
        _ => "logStatusWarning",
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
    // SAFETY: `ptr` is non-NULL and points to `n` elements (this function's contract).
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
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
    // SAFETY: `ptr` is non-NULL and points to `n` writable elements (this function's contract).
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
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
    // SAFETY: `s` is non-NULL and NUL-terminated (this function's contract).
    unsafe { CStr::from_ptr(s) }
        .to_str()
        .map_err(|_| error(format!("{what} is not valid UTF-8")))
}
