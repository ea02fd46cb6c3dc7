//! Forged FMU states: a genuine state of the FMU, decoded, one field set to an illegal value,
//! re-encoded with a valid checksum. fmi2DeSerializeFMUstate or, at the latest, fmi2SetFMUstate
//! must refuse it with fmi2Error, the instance must recover with a genuine state, and random
//! byte changes (checksum recomputed) must never crash, hang or yield non-finite outputs.

use std::ffi::c_char;
use std::ptr::null_mut;
use std::sync::atomic::Ordering;

use bincode::Options;
use ride_comfort::fmi2::description::{Causality, Kind, ModelDescription};
use ride_comfort::fmi2::phase::Phase;
use ride_comfort::fmi2::snapshot::Snapshot;

use super::api::{Component, Fmu, State, DISCARD, ERROR, OK, REFUSAL_MESSAGES};
use super::Prng;

fn description(id: &str) -> &'static ModelDescription {
    ride_comfort::generated::ALL
        .iter()
        .find(|d| d.model_identifier == id)
        .expect("a model of this crate")
}

/// The payload of a serialized state (header: 8-byte magic, version, length; CRC at the end).
fn decode(bytes: &[u8]) -> Snapshot {
    let length = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    bincode::options()
        .deserialize(&bytes[16..16 + length])
        .expect("a genuine state decodes")
}

/// Every single-field forgery of `genuine`, with a label.
fn forgeries(d: &ModelDescription, genuine: &Snapshot) -> Vec<(String, Snapshot)> {
    let mut list = Vec::new();
    let mut add = |label: String, change: &dyn Fn(&mut Snapshot)| {
        let mut s = genuine.clone();
        change(&mut s);
        list.push((label, s));
    };
    for (slot, v) in d.variables.iter().enumerate() {
        let mut bad = vec![f64::NAN, f64::INFINITY, -f64::INFINITY];
        match v.kind {
            Kind::Integer => {
                // Non-integral, beyond i32, and the sizes of the forged-state defect (3000, 1e6)
                // where they lie outside the declared range (a seed of 3000 is legal).
                bad.extend([0.5, 2f64.powi(40), 1e300]);
                let outside =
                    |x: &f64| v.max.is_some_and(|m| *x > m) || v.min.is_some_and(|m| *x < m);
                bad.extend([3000.0, 1e6, -1.0].into_iter().filter(outside));
            }
            Kind::Boolean => bad.extend([0.5, 2.0, -1.0]),
            Kind::Real | Kind::String => {}
        }
        bad.extend(v.max.map(|m| m + 1.0 + m.abs()));
        bad.extend(v.min.map(|m| m - 1.0 - m.abs()));
        let settable = v.settable_before_init() || v.settable_after_init();
        if !settable && v.causality != Causality::CalculatedParameter {
            bad.push(v.start.unwrap_or(0.0) + 1.0);
        }
        if v.causality == Causality::CalculatedParameter {
            continue; // recomputed from the parameters on restore, whatever the blob says
        }
        if v.kind == Kind::String {
            continue; // the text is in `strings` (forged below); the numeric slot is unused
        }
        for x in bad {
            if x.to_bits() == genuine.values[slot].to_bits() {
                continue; // the genuine value itself
            }
            add(format!("{} = {x}", v.name), &|s| s.values[slot] = x);
        }
        if slot >= genuine.derivatives.len() {
            // (input derivatives are kept for the input slots only: no room for one here)
        } else if v.causality != Causality::Input {
            add(format!("derivative of {}", v.name), &|s| {
                s.derivatives[slot] = Some(1.0)
            });
        } else {
            add(format!("NaN derivative of {}", v.name), &|s| {
                s.derivatives[slot] = Some(f64::NAN)
            });
        }
    }
    add("a derivative beyond the input slots".into(), &|s| {
        s.derivatives.push(Some(1.0))
    });
    add("derivatives missing".into(), &|s| s.derivatives.clear());
    add("phase Fatal".into(), &|s| s.phase = Phase::Fatal);
    add("status 1".into(), &|s| s.last_step_status = 1);
    add("status 7".into(), &|s| s.last_step_status = 7);
    add("StepComplete with status Discard".into(), &|s| {
        s.last_step_status = 2
    });
    add("StepFailed with status OK".into(), &|s| {
        s.phase = Phase::StepFailed
    });
    add("Instantiated at another time".into(), &|s| {
        s.phase = Phase::Instantiated;
        s.time += 1.0;
    });
    for tol in [1e300, 0.0, -1.0, f64::NAN, 1e-30] {
        add(format!("tolerance {tol}"), &|s| {
            s.experiment.tolerance = Some(tol)
        });
    }
    add("start NaN".into(), &|s| s.experiment.start_time = f64::NAN);
    add("stop before start".into(), &|s| {
        s.experiment.stop_time = Some(s.experiment.start_time - 1.0)
    });
    add("stop infinite".into(), &|s| {
        s.experiment.stop_time = Some(f64::INFINITY)
    });
    add("experiment undefined".into(), &|s| {
        s.experiment.defined = false
    });
    for t in [f64::NAN, f64::INFINITY, -1.0, 1e9] {
        add(format!("time {t}"), &|s| s.time = t);
    }
    add("other GUID".into(), &|s| s.guid = "{not this model}".into());
    add("a String variable that does not exist".into(), &|s| {
        s.strings.push((999_999, "text".into()))
    });
    if !genuine.strings.is_empty() {
        add("String variables missing".into(), &|s| s.strings.clear());
    }
    add("values missing".into(), &|s| {
        s.values.pop();
    });
    add("no model state".into(), &|s| s.slave_state = None);
    add("empty model state".into(), &|s| {
        s.slave_state = Some(Vec::new())
    });
    add("model state too long".into(), &|s| {
        s.slave_state.as_mut().unwrap().push(0.0)
    });
    add("model state 1e6 long".into(), &|s| {
        s.slave_state = Some(vec![0.0; 1_000_000])
    });
    add("model state NaN".into(), &|s| {
        s.slave_state.as_mut().unwrap()[0] = f64::NAN
    });
    add("model state huge".into(), &|s| {
        s.slave_state
            .as_mut()
            .unwrap()
            .iter_mut()
            .for_each(|x| *x = 1e308)
    });
    list
}

/// Restores `bytes`: returns the status of fmi2DeSerializeFMUstate, else of fmi2SetFMUstate.
///
/// # Safety
/// `c` is a live instance of `fmu`.
unsafe fn restore(fmu: &Fmu, c: Component, bytes: &[u8]) -> i32 {
    let api = &fmu.api;
    let mut state: State = null_mut();
    // SAFETY: this function's contract; the buffer holds bytes.len() bytes.
    unsafe {
        let s = (api.deserialize)(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut state);
        if s != OK {
            return s;
        }
        let s = (api.set_fmu_state)(c, state);
        assert_eq!((api.free_fmu_state)(c, &mut state), OK);
        s
    }
}

pub fn run(fmu: &Fmu) {
    let d = description(&fmu.id);
    let api = &fmu.api;
    let c = fmu.instantiate("forged");
    assert!(!c.is_null());
    let outputs: Vec<u32> = fmu.of("Real", &["output"]).iter().map(|v| v.vr).collect();
    let inputs = fmu.of("Real", &["input"]);
    // SAFETY: a live instance; arrays of the lengths passed.
    let genuine = unsafe {
        assert_eq!((api.setup_experiment)(c, 1, 1e-6, 0.5, 1, 100.0), OK);
        assert_eq!((api.enter_initialization_mode)(c), OK);
        assert_eq!((api.exit_initialization_mode)(c), OK);
        for (k, v) in inputs.iter().enumerate() {
            let x = 0.01 * (k as f64 + 1.0);
            assert_eq!((api.set_real)(c, &v.vr, 1, &x), OK);
        }
        let mut t = 0.5;
        for _ in 0..3 {
            assert_eq!((api.do_step)(c, t, 0.01, 1), OK);
            t += 0.01;
        }
        let mut state: State = null_mut();
        assert_eq!((api.get_fmu_state)(c, &mut state), OK);
        let bytes = super::serialize(api, c, state);
        assert_eq!((api.free_fmu_state)(c, &mut state), OK);
        bytes
    };
    let snapshot = decode(&genuine);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            restore(fmu, c, &snapshot.serialize()),
            OK,
            "the re-encoded genuine state"
        );
    }
    let forged = forgeries(d, &snapshot);
    for (label, forgery) in &forged {
        let before = REFUSAL_MESSAGES.load(Ordering::SeqCst);
        // SAFETY: a live instance.
        let s = unsafe { restore(fmu, c, &forgery.serialize()) };
        assert_eq!(s, ERROR, "{}: forged state ({label}) accepted", fmu.id);
        assert!(
            REFUSAL_MESSAGES.load(Ordering::SeqCst) > before,
            "{label}: no message"
        );
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(restore(fmu, c, &genuine), OK, "recovery after {label}");
        }
    }
    mutations(fmu, c, &genuine, &outputs);
    // SAFETY: a live instance, freed once.
    unsafe { (api.free_instance)(c) };
    eprintln!("{}: {} forgeries refused", fmu.id, forged.len());
}

/// 1-4 random bytes of the payload changed, the checksum recomputed: refused, or a state whose
/// outputs are finite and whose next step returns.
fn mutations(fmu: &Fmu, c: Component, genuine: &[u8], outputs: &[u32]) {
    let api = &fmu.api;
    let mut rng = Prng::new(0x5eed ^ fmu.id.len() as u64);
    let body = genuine.len() - 4;
    let trials = std::env::var("FUZZ_MUTATIONS").map_or(300, |n| n.parse().unwrap());
    let mut accepted = 0;
    for _ in 0..trials {
        let mut bytes = genuine.to_vec();
        for _ in 0..1 + rng.below(4) {
            let at = 16 + rng.below(body - 16);
            bytes[at] ^= 1 << rng.below(8);
        }
        let crc = crc32fast::hash(&bytes[..body]);
        bytes[body..].copy_from_slice(&crc.to_le_bytes());
        // SAFETY: a live instance; arrays of the lengths passed.
        unsafe {
            let s = restore(fmu, c, &bytes);
            assert!(s == OK || s == ERROR, "mutated state: status {s}");
            if s == OK {
                accepted += 1;
                let mut out = vec![0.0; outputs.len()];
                let r = (api.get_real)(c, outputs.as_ptr(), outputs.len(), out.as_mut_ptr());
                if r == OK {
                    assert!(out.iter().all(|y| y.is_finite()), "accepted state: {out:?}");
                }
                let mut t = 0.0;
                if (api.get_real_status)(c, 2, &mut t) == OK {
                    let s = (api.do_step)(c, t, 1e-3, 1);
                    assert!([OK, DISCARD, ERROR].contains(&s), "step: {s}");
                }
            }
            assert_eq!(restore(fmu, c, genuine), OK);
        }
    }
    eprintln!(
        "{}: {accepted} of {trials} byte mutations accepted as legal states",
        fmu.id
    );
}
