//! The master's communication loops through the C API.

use std::ffi::{c_uint, CString};
use std::hint::black_box;
use std::time::Instant;

use crate::fmu::{Component, Fmu, OK};
use crate::physics::Bare;
use crate::timing::{interleaved, median_each, resident_bytes, Sample};

/// Outputs an engineer logs, in preference order; other outputs fill up to five.
const LOGGED: &[&str] = &[
    "body.z",
    "body.a",
    "wheel.z",
    "suspension.deflection",
    "tire.force",
];

/// Road samples the master cycles through (1024, cache resident): a triangle wave of 10 mm.
pub fn road_samples() -> Vec<[f64; 2]> {
    (0..1024)
        .map(|i| {
            let phase = (i % 256) as f64 / 256.0;
            let h = 0.01 * (1.0 - (2.0 * phase - 1.0).abs());
            let slope = if phase < 0.5 { 0.08 } else { -0.08 };
            [h, slope]
        })
        .collect()
}

/// One instance with the inputs and outputs of a master's cycle.
pub struct Master<'a> {
    fmu: &'a Fmu,
    c: Component,
    pub inputs: Vec<c_uint>,
    pub outputs: Vec<c_uint>,
    pub output_names: Vec<String>,
    values: Vec<f64>,
    out: Vec<f64>,
    /// Input values of each road sample, in the order of `inputs`.
    table: Vec<Vec<f64>>,
    time: f64,
}

impl<'a> Master<'a> {
    pub fn new(fmu: &'a Fmu) -> Self {
        let c = fmu.start(&CString::new("bench").unwrap());
        let inputs: Vec<c_uint> = fmu
            .variables
            .iter()
            .filter(|v| v.causality == "input")
            .map(|v| v.vr)
            .collect();
        let mut names: Vec<String> = LOGGED
            .iter()
            .filter(|n| fmu.vr(n).is_some())
            .map(|n| n.to_string())
            .collect();
        for v in fmu.variables.iter().filter(|v| v.causality == "output") {
            if names.len() < 5 && !names.contains(&v.name) {
                names.push(v.name.clone());
            }
        }
        let outputs = names.iter().map(|n| fmu.vr(n).unwrap()).collect();
        // Heights from the road samples, rates (inputs named *_dot) their slopes.
        let is_rate: Vec<bool> = inputs
            .iter()
            .map(|vr| {
                fmu.variables
                    .iter()
                    .any(|v| v.vr == *vr && v.name.ends_with("_dot"))
            })
            .collect();
        let table = road_samples()
            .into_iter()
            .map(|[h, slope]| is_rate.iter().map(|r| if *r { slope } else { h }).collect())
            .collect();
        Master {
            fmu,
            c,
            values: vec![0.0; inputs.len()],
            out: vec![0.0; names.len()],
            inputs,
            outputs,
            output_names: names,
            table,
            time: 0.0,
        }
    }

    /// `steps` steps of fmi2DoStep alone, step size `dt(k)`.
    pub fn steps(&mut self, steps: usize, dt: impl Fn(usize) -> f64) {
        let api = &self.fmu.api;
        let mut t = self.time;
        for k in 0..steps {
            let h = dt(k);
            let status = unsafe { (api.do_step)(self.c, t, h, 1) };
            assert_eq!(status, OK);
            t += h;
        }
        self.time = t;
    }

    /// `steps` full cycles: fmi2SetReal (road), fmi2DoStep, fmi2GetReal (logged outputs).
    pub fn cycles(&mut self, steps: usize, dt: impl Fn(usize) -> f64) {
        let api = &self.fmu.api;
        let mut t = self.time;
        let (n_in, n_out) = (self.inputs.len(), self.outputs.len());
        for k in 0..steps {
            let h = dt(k);
            unsafe {
                let values = &self.table[k & 1023];
                let s1 = (api.set_real)(self.c, self.inputs.as_ptr(), n_in, values.as_ptr());
                let s2 = (api.do_step)(self.c, t, h, 1);
                let s3 =
                    (api.get_real)(self.c, self.outputs.as_ptr(), n_out, self.out.as_mut_ptr());
                assert_eq!(s1 | s2 | s3, OK);
            }
            black_box(&self.out);
            t += h;
        }
        self.time = t;
    }

    /// Holds the road still (so fmi2DoStep alone keeps it bounded).
    pub fn hold_road(&mut self) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
        let api = &self.fmu.api;
        let n = self.inputs.len();
        unsafe { (api.set_real)(self.c, self.inputs.as_ptr(), n, self.values.as_ptr()) };
    }
}

impl Drop for Master<'_> {
    fn drop(&mut self) {
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}

pub const DT: f64 = 1e-3;
/// The variable-step master alternates between these.
pub const DT_ALTERNATING: [f64; 2] = [1e-3, 0.5e-3];

pub fn alternating(k: usize) -> f64 {
    DT_ALTERNATING[k & 1]
}

pub struct CycleFigures {
    pub outputs: Vec<String>,
    pub bare_fixed: Sample,
    pub bare_variable: Sample,
    /// State update plus the logged outputs, in plain Rust.
    pub bare_update: Sample,
    pub step_fixed: Sample,
    pub cycle_fixed: Sample,
    pub step_variable: Sample,
    pub cycle_variable: Sample,
    pub cycle_short: Sample,
    pub cycle_long: Sample,
    pub init_ns: f64,
    pub first_step_ns: f64,
    pub bytes_per_instance: Option<f64>,
}

/// Every timing of one FMU, the bare Rust step interleaved with the C API loops.
pub fn measure(fmu: &Fmu, steps: usize, reps: usize, live: usize) -> CycleFigures {
    let bytes_per_instance = (live > 0).then(|| memory(fmu, live));
    let mut bare = Bare::new();
    let mut m = Master::new(fmu);
    let mut samples = interleaved(7, reps, steps, |kind, n| match kind {
        0 => bare.run(n, |_| DT),
        1 => bare.run(n, alternating),
        6 => bare.run_update(n, |_| DT),
        2 => {
            m.hold_road();
            m.steps(n, |_| DT)
        }
        3 => {
            m.hold_road();
            m.steps(n, alternating)
        }
        4 => m.cycles(n, |_| DT),
        5 => m.cycles(n, alternating),
        _ => unreachable!(),
    })
    .into_iter();
    let mut next = || samples.next().unwrap();
    let (bare_fixed, bare_variable, step_fixed) = (next(), next(), next());
    let (step_variable, cycle_fixed, cycle_variable) = (next(), next(), next());
    let bare_update = next();
    // Growth: 1/10 and 10x the steps, interleaved (the long runs fewer times).
    let cycle_short = interleaved(1, reps, steps / 10, |_, n| m.cycles(n, |_| DT)).remove(0);
    let long_reps = reps.div_ceil(3);
    let cycle_long = interleaved(1, long_reps, steps * 10, |_, n| m.cycles(n, |_| DT)).remove(0);
    let outputs = m.output_names.clone();
    drop(m);
    let (init_ns, first_step_ns) = instantiation(fmu, 2000);
    CycleFigures {
        outputs,
        bare_fixed,
        bare_variable,
        bare_update,
        step_fixed,
        cycle_fixed,
        step_variable,
        cycle_variable,
        cycle_short,
        cycle_long,
        init_ns,
        first_step_ns,
        bytes_per_instance,
    }
}

/// Medians of fmi2Instantiate + fmi2SetupExperiment + enter/exit initialization, and of the
/// first fmi2DoStep (which computes the transition matrix of its step size).
fn instantiation(fmu: &Fmu, count: usize) -> (f64, f64) {
    let name = CString::new("init").unwrap();
    let api = &fmu.api;
    let mut first = Vec::with_capacity(count);
    let init = median_each(count, || {
        let start = Instant::now();
        let c = black_box(fmu.start(&name));
        let elapsed = start.elapsed().as_nanos();
        let start = Instant::now();
        assert_eq!(unsafe { (api.do_step)(c, 0.0, DT, 1) }, OK);
        first.push(start.elapsed().as_nanos());
        unsafe { (api.free_instance)(c) };
        elapsed
    });
    first.sort_unstable();
    (init, first[count / 2] as f64)
}

/// Resident bytes per live instance, each initialized and stepped once.
fn memory(fmu: &Fmu, live: usize) -> f64 {
    let name = CString::new("live").unwrap();
    let api = &fmu.api;
    // The pointer table is touched before the first reading, so it is not counted; freed heap
    // of earlier measurements goes back to the system so that it cannot hide new instances.
    let mut instances: Vec<Component> = vec![std::ptr::null_mut(); live];
    unsafe { libc::malloc_trim(0) };
    let before = resident_bytes();
    for slot in instances.iter_mut() {
        let c = fmu.start(&name);
        assert_eq!(unsafe { (api.do_step)(c, 0.0, DT, 1) }, OK);
        *slot = c;
    }
    let after = resident_bytes();
    for c in instances {
        unsafe { (api.free_instance)(c) };
    }
    (after - before) / live as f64
}

/// Heap bytes each live instance takes: fmi2Instantiate, set-up, initialization and a first
/// fmi2DoStep of `count` instances, measured by the allocation counter (bytes in use after
/// minus before, per instance).
pub fn heap_per_instance(fmu: &Fmu, count: usize) -> f64 {
    let name = CString::new("heap").unwrap();
    let api = &fmu.api;
    let mut instances: Vec<Component> = Vec::with_capacity(count);
    let bytes = crate::alloc_count::bytes_left(count, || {
        for _ in 0..count {
            let c = fmu.start(&name);
            assert_eq!(unsafe { (api.do_step)(c, 0.0, DT, 1) }, OK);
            instances.push(c);
        }
    });
    for c in instances {
        unsafe { (api.free_instance)(c) };
    }
    bytes
}
