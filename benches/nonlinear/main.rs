//! Cost of the nonlinear quarter cars (issue 11) per 1 ms communication cycle (set the road,
//! doStep, get the outputs) through the packaged FMU's C API, beside the linear variant of the
//! same FMU measured in the same run, and their ratio. `cargo bench --bench nonlinear` after
//! `bash scripts/build.sh`. Only the Real parameters friction.force and bump_stop.stiffness are
//! set (the minimal master of benches/fmi_cycle sets Reals only): both switch to the
//! event-locating integration.

#[path = "../fmi_cycle/fmu.rs"]
#[allow(dead_code)]
mod fmu;

use std::ffi::CString;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

const CYCLES: usize = 20_000;
const DT: f64 = 1e-3;

/// Nanoseconds per cycle over a random-ish road (deterministic), best of three runs.
fn cost(fmu: &fmu::Fmu, parameters: &[(&str, f64)]) -> f64 {
    let vr = |n: &str| fmu.vr(n).unwrap_or_else(|| panic!("no variable {n}"));
    let params: Vec<(u32, f64)> = parameters.iter().map(|(n, v)| (vr(n), *v)).collect();
    let (h, h_dot) = (vr("road.h"), vr("road.h_dot"));
    let outputs = [vr("body.a"), vr("tire.force"), vr("suspension.deflection")];
    let mut best = f64::INFINITY;
    for run in 0..3 {
        let name = CString::new(format!("bench{run}")).unwrap();
        let c = fmu.start_with(&name, &params);
        let api = &fmu.api;
        let mut y = [0.0; 3];
        let (mut height, mut seed) = (0.0f64, 11u64);
        let start = Instant::now();
        for i in 0..CYCLES {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let slope = ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.4 - height * 2.0;
            // SAFETY: a live instance; arrays of the lengths given.
            unsafe {
                (api.set_real)(c, &h, 1, &height);
                (api.set_real)(c, &h_dot, 1, &slope);
                let status = (api.do_step)(c, i as f64 * DT, DT, 1);
                assert_eq!(status, fmu::OK);
                (api.get_real)(c, outputs.as_ptr(), 3, y.as_mut_ptr());
            }
            height += slope * DT;
            black_box(&y);
        }
        best = best.min(start.elapsed().as_nanos() as f64 / CYCLES as f64);
        // SAFETY: the instance is not used again.
        unsafe { (api.free_instance)(c) };
    }
    best
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    println!("cost per 1 ms cycle (set road, doStep, get 3 outputs), best of 3 x {CYCLES}");
    for id in ["QuarterCar1DOF", "QuarterCar2DOF"] {
        let path = root.join("target/fmu").join(format!("{id}.fmu"));
        if !path.exists() {
            eprintln!("{} is missing: run scripts/build.sh first", path.display());
            std::process::exit(1);
        }
        let fmu = fmu::Fmu::load(&path);
        let linear = cost(&fmu, &[]);
        for (what, parameters) in [
            ("bump stop (1e7 N/m2)", vec![("bump_stop.stiffness", 1e7)]),
            ("friction 60 N", vec![("friction.force", 60.0)]),
        ] {
            let nonlinear = cost(&fmu, &parameters);
            println!(
                "{id:>16}: linear {linear:8.0} ns   {what:<22} {nonlinear:9.0} ns   ratio {:6.1}",
                nonlinear / linear
            );
        }
    }
}
