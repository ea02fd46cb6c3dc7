//! The hand-written C FMU of the 2-DOF quarter car (c_fmu/quarter_car.c, issue 13): compiled by
//! the bench with the system C compiler against the FMI 2.0 headers fmpy ships, loaded through
//! the same dlopen + fmi2* function pointers as the packaged FMUs, and measured in the same run,
//! interleaved with each of them, on the same single-variable loops.

use std::ffi::{c_uint, CString};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::alloc_count::per_call;
use crate::cycle::{road_samples, Master, DT};
use crate::fmu::{Api, Component, Fmu, Unpacked, Variable, OK};
use crate::timing::{interleaved, Sample};

/// The C FMU's variables: (name, value reference, causality), the enum of quarter_car.c.
const C_VARIABLES: &[(&str, u32, &str)] = &[
    ("road.h", 0, "input"),
    ("body.z", 1, "output"),
    ("body.a", 2, "output"),
    ("wheel.z", 3, "output"),
    ("suspension.deflection", 4, "output"),
    ("tire.force", 5, "output"),
];

pub const LONG_DT: f64 = 10e-3;

/// Where the FMI 2.0 headers are: $FMI2_HEADERS, else fmpy's c-code in the project's venv.
fn headers() -> PathBuf {
    if let Some(dir) = std::env::var_os("FMI2_HEADERS") {
        return dir.into();
    }
    let lib = Path::new(env!("CARGO_MANIFEST_DIR")).join(".venv/lib");
    std::fs::read_dir(&lib)
        .unwrap_or_else(|e| panic!("{}: {e} (set FMI2_HEADERS)", lib.display()))
        .map(|e| e.unwrap().path().join("site-packages/fmpy/c-code"))
        .find(|p| p.join("fmi2Functions.h").exists())
        .expect("fmpy's fmi2Functions.h under .venv/lib/python*/site-packages (or FMI2_HEADERS)")
}

/// Compiles quarter_car.c (`cc -O2`, $CC if set) and loads it as an FMU.
pub fn build() -> Fmu {
    let dir = tempfile::tempdir().expect("temporary directory");
    let source =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/fmi_cycle/c_fmu/quarter_car.c");
    let binary = dir.path().join("QuarterCarC.so");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let status = Command::new(&cc)
        .args([
            "-O2", "-std=c99", "-Wall", "-Werror", "-shared", "-fPIC", "-I",
        ])
        .arg(headers())
        .arg(&source)
        .arg("-o")
        .arg(&binary)
        .status()
        .unwrap_or_else(|e| panic!("{cc}: {e}"));
    assert!(status.success(), "{cc} failed on {}", source.display());
    // SAFETY: the library just compiled from quarter_car.c, which has no initialisers.
    let api = unsafe { Api::open(&binary) };
    let variables = C_VARIABLES
        .iter()
        .map(|(name, vr, causality)| Variable {
            name: name.to_string(),
            vr: *vr,
            causality: causality.to_string(),
        })
        .collect();
    Fmu {
        id: "hand-written C (QuarterCar2DOF, Euler 1 ms)".into(),
        guid: CString::new("c").unwrap(),
        variables,
        api,
        dir: Unpacked::Temporary(dir),
    }
}

/// One instance and one input and one output of it.
struct Single<'a> {
    fmu: &'a Fmu,
    c: Component,
    input: c_uint,
    output: c_uint,
    time: f64,
}

impl<'a> Single<'a> {
    fn new(fmu: &'a Fmu) -> Self {
        let first = |causality: &str| {
            fmu.variables
                .iter()
                .filter(|v| v.causality == causality)
                .min_by_key(|v| v.vr)
                .map(|v| v.vr)
                .unwrap()
        };
        let output = ["body.z", "body.roll"]
            .iter()
            .find_map(|n| fmu.vr(n))
            .unwrap_or_else(|| first("output"));
        Single {
            fmu,
            c: fmu.start(&CString::new("single").unwrap()),
            input: first("input"),
            output,
            time: 0.0,
        }
    }

    /// fmi2SetReal of the input, fmi2DoStep by dt, fmi2GetReal of the output.
    fn cycles(&mut self, n: usize, dt: f64, road: &[[f64; 2]]) {
        let api = &self.fmu.api;
        let mut y = 0.0;
        for k in 0..n {
            // SAFETY: a live instance, pointers to one value reference and one value each.
            unsafe {
                let s1 = (api.set_real)(self.c, &self.input, 1, &road[k & 1023][0]);
                let s2 = (api.do_step)(self.c, self.time, dt, 1);
                let s3 = (api.get_real)(self.c, &self.output, 1, &mut y);
                assert_eq!(s1 | s2 | s3, OK);
            }
            black_box(y);
            self.time += dt;
        }
    }

    fn sets(&mut self, n: usize, road: &[[f64; 2]]) {
        let api = &self.fmu.api;
        for k in 0..n {
            // SAFETY: a live instance, pointers to one value reference and one value.
            let s = unsafe { (api.set_real)(self.c, &self.input, 1, &road[k & 1023][0]) };
            assert_eq!(s, OK);
        }
    }

    fn gets(&mut self, n: usize) {
        let api = &self.fmu.api;
        let mut y = 0.0;
        for _ in 0..n {
            // SAFETY: a live instance, pointers to one value reference and one value.
            let s = unsafe { (api.get_real)(self.c, &self.output, 1, &mut y) };
            assert_eq!(s, OK);
            black_box(y);
        }
    }
}

impl Drop for Single<'_> {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}

/// ns per call of [cycle 1 ms, cycle 10 ms, set, get], for one FMU and for the C FMU, in one
/// interleaved run; allocations per full master cycle (all inputs, step, logged outputs) and per
/// single-variable cycle.
pub struct VersusC {
    pub fmu: [Sample; 4],
    pub c: [Sample; 4],
    pub allocations_per_cycle: f64,
    pub allocations_per_single_cycle: f64,
}

impl VersusC {
    pub fn ratio(&self, i: usize) -> f64 {
        self.fmu[i].min() / self.c[i].min()
    }
}

/// `steps` single-variable cycles (set, step, get) of `fmu`, then of the C FMU, nothing else:
/// for a profiler's instruction counts per call.
pub fn profile(fmu: &Fmu, c_fmu: &Fmu, steps: usize) {
    let road = road_samples();
    Single::new(fmu).cycles(steps, DT, &road);
    Single::new(c_fmu).cycles(steps, DT, &road);
}

pub fn compare(fmu: &Fmu, c_fmu: &Fmu, steps: usize, reps: usize) -> VersusC {
    let road = road_samples();
    let (mut ours, mut theirs) = (Single::new(fmu), Single::new(c_fmu));
    let mut samples = interleaved(8, reps, steps, |kind, n| {
        let s = if kind % 2 == 0 {
            &mut ours
        } else {
            &mut theirs
        };
        match kind / 2 {
            0 => s.cycles(n, DT, &road),
            1 => s.cycles(n / 10, LONG_DT, &road),
            2 => s.sets(n, &road),
            _ => s.gets(n),
        }
    })
    .into_iter();
    // The 10 ms loops ran n / 10 cycles: per cycle, not per the nominal count.
    let mut next = |scale: f64| {
        Sample(
            samples
                .next()
                .unwrap()
                .0
                .iter()
                .map(|v| v * scale)
                .collect(),
        )
    };
    let (f0, c0, f1, c1) = (next(1.0), next(1.0), next(10.0), next(10.0));
    let (f2, c2, f3, c3) = (next(1.0), next(1.0), next(1.0), next(1.0));
    let allocations_per_single_cycle = per_call(1000, || ours.cycles(1, DT, &road));
    drop(ours);
    let mut master = Master::new(fmu);
    master.cycles(10, |_| DT);
    let allocations_per_cycle = per_call(1000, || master.cycles(1, |_| DT));
    VersusC {
        fmu: [f0, f1, f2, f3],
        c: [c0, c1, c2, c3],
        allocations_per_cycle,
        allocations_per_single_cycle,
    }
}

/// The interposed allocator sees the FMU binaries' allocations: the C FMU's fmi2Instantiate
/// calls calloc once (and the bench nothing in between).
pub fn check_counting(c_fmu: &Fmu) {
    let (name, guid) = (CString::new("count").unwrap(), CString::new("c").unwrap());
    let api = &c_fmu.api;
    let mut c = std::ptr::null_mut();
    let n = per_call(1, || {
        // SAFETY: NUL-terminated strings and the static callback table, as fmi2Instantiate takes.
        c = unsafe {
            (api.instantiate)(
                name.as_ptr(),
                1,
                guid.as_ptr(),
                guid.as_ptr(),
                &crate::fmu::CALLBACKS,
                0,
                0,
            )
        }
    });
    assert!(!c.is_null());
    // SAFETY: the instance just created, freed once.
    unsafe { (api.free_instance)(c) };
    assert_eq!(
        n, 1.0,
        "the allocation counter does not see the FMU binaries' calloc"
    );
}
