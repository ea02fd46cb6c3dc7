//! canBeInstantiatedOnlyOncePerProcess = false: any number of instances, each usable from any
//! thread (one call at a time). The packaged binaries are loaded through their C API (the
//! benchmark's loader) and driven from several threads at once, and one instance is handed from
//! thread to thread; every run must give the single-threaded results bit for bit.

#[path = "../benches/fmi_cycle/fmu.rs"]
#[allow(dead_code)]
mod fmu;

use std::ffi::CString;

use fmu::{Component, Fmu, OK};

/// An instance handed to another thread: FMI 2.0 allows it between calls.
struct Handed(Component);
unsafe impl Send for Handed {}

const STEPS: usize = 400;
const DT: f64 = 2.5e-3;

/// Whether `vr` of model `id` is a Real (the Boolean outputs are read with fmi2GetBoolean).
fn is_real(id: &str, vr: u32) -> bool {
    ride_comfort::generated::ALL
        .iter()
        .find(|d| d.model_identifier == id)
        .and_then(|d| d.variable(vr))
        .is_some_and(|v| v.kind == ride_comfort::fmi2::description::Kind::Real)
}

fn packaged() -> Vec<Fmu> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu");
    ride_comfort::generated::ALL
        .iter()
        .map(|d| Fmu::load(&dir.join(format!("{}.fmu", d.model_identifier))))
        .collect()
}

/// Every height input on a ramp of 0.01 per second (its `_dot` rate input at 0.01), steps
/// `range` of the run, and returns every Real output after each step.
fn drive(fmu: &Fmu, c: Component, range: std::ops::Range<usize>) -> Vec<f64> {
    let inputs: Vec<(u32, f64)> = fmu
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| (v.vr, if v.name.ends_with("_dot") { 0.01 } else { 0.0 }))
        .collect();
    let outputs: Vec<u32> = fmu
        .variables
        .iter()
        .filter(|v| v.causality == "output" && is_real(&fmu.id, v.vr))
        .map(|v| v.vr)
        .collect();
    let mut recorded = Vec::new();
    let mut values = vec![0.0; outputs.len()];
    for k in range {
        let t = k as f64 * DT;
        unsafe {
            if k == 0 {
                for (vr, value) in &inputs {
                    assert_eq!((fmu.api.set_real)(c, vr, 1, value), OK);
                }
            }
            assert_eq!((fmu.api.do_step)(c, t, DT, 1), OK, "{}", fmu.id);
            let status =
                (fmu.api.get_real)(c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr());
            assert_eq!(status, OK);
        }
        recorded.extend_from_slice(&values);
    }
    recorded
}

fn run_alone(fmu: &Fmu) -> Vec<f64> {
    let c = fmu.start(&CString::new("alone").unwrap());
    let result = drive(fmu, c, 0..STEPS);
    unsafe { (fmu.api.free_instance)(c) };
    result
}

#[test]
fn instances_on_several_threads_at_once_match_one_thread() {
    for fmu in &packaged() {
        let expected = run_alone(fmu);
        std::thread::scope(|scope| {
            let runs: Vec<_> = (0..4)
                .map(|i| {
                    scope.spawn(move || {
                        let c = fmu.start(&CString::new(format!("thread{i}")).unwrap());
                        let result = drive(fmu, c, 0..STEPS);
                        unsafe { (fmu.api.free_instance)(c) };
                        result
                    })
                })
                .collect();
            for run in runs {
                assert!(
                    run.join().unwrap() == expected,
                    "{}: threads disagree",
                    fmu.id
                );
            }
        });
    }
}

#[test]
fn an_instance_continues_on_another_thread() {
    for fmu in &packaged() {
        let expected = run_alone(fmu);
        let handed = Handed(fmu.start(&CString::new("handed").unwrap()));
        let (first, handed) = std::thread::scope(|scope| {
            scope
                .spawn(move || {
                    let first = drive(fmu, handed.0, 0..STEPS / 2);
                    (first, handed)
                })
                .join()
                .unwrap()
        });
        let (second, handed) = std::thread::scope(|scope| {
            scope
                .spawn(move || (drive(fmu, handed.0, STEPS / 2..STEPS), handed))
                .join()
                .unwrap()
        });
        unsafe { (fmu.api.free_instance)(handed.0) };
        assert!([first, second].concat() == expected, "{}", fmu.id);
    }
}
