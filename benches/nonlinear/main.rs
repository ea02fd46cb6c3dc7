//! Cost of the nonlinear suspensions (issue 11: the quarter cars and HalfCarPitch4DOF's axles)
//! per 1 ms communication cycle (set the road, doStep, get the outputs) through the packaged
//! FMU's C API, beside the linear variant of the same FMU measured in the same run, and their
//! ratio. `cargo bench --bench nonlinear` after `bash scripts/build.sh`. Only Real parameters
//! (friction and bump-stop stiffness) are set (the minimal master of benches/fmi_cycle sets
//! Reals only): both switch to the event-locating integration.

#[path = "../fmi_cycle/fmu.rs"]
#[allow(dead_code)]
mod fmu;

use std::ffi::CString;
use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

const CYCLES: usize = 20_000;
const DT: f64 = 1e-3;

/// What a bench case drives and reads: the (height, rate) road inputs (every wheel gets the same
/// road: the cost does not depend on the wheelbase delay) and three outputs. HalfCarPitch4DOF's
/// nonlinear elements are set on the front axle.
struct Ports {
    road: &'static [(&'static str, &'static str)],
    outputs: [&'static str; 3],
}

const QUARTER_CAR: Ports = Ports {
    road: &[("road.h", "road.h_dot")],
    outputs: ["body.a", "tire.force", "suspension.deflection"],
};

const HALF_CAR: Ports = Ports {
    road: &[
        ("road.front.h", "road.front.h_dot"),
        ("road.rear.h", "road.rear.h_dot"),
    ],
    outputs: ["body.a", "tire.front.force", "suspension.front.deflection"],
};

/// Nanoseconds per cycle over a random-ish road (deterministic), best of three runs.
fn cost(fmu: &fmu::Fmu, ports: &Ports, parameters: &[(&str, f64)]) -> f64 {
    let vr = |n: &str| fmu.vr(n).unwrap_or_else(|| panic!("no variable {n}"));
    let params: Vec<(u32, f64)> = parameters.iter().map(|(n, v)| (vr(n), *v)).collect();
    let road: Vec<(u32, u32)> = ports.road.iter().map(|(h, r)| (vr(h), vr(r))).collect();
    let outputs = ports.outputs.map(vr);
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
                for (h, h_dot) in &road {
                    (api.set_real)(c, h, 1, &height);
                    (api.set_real)(c, h_dot, 1, &slope);
                }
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
    let stop_and_friction = |prefix: &str| {
        [
            (
                "bump stop (1e7 N/m2)",
                vec![(format!("bump_stop.{prefix}stiffness"), 1e7)],
            ),
            (
                "friction 60 N",
                vec![(format!("friction.{prefix}force"), 60.0)],
            ),
        ]
    };
    for (id, ports, prefix) in [
        ("QuarterCar1DOF", &QUARTER_CAR, ""),
        ("QuarterCar2DOF", &QUARTER_CAR, ""),
        ("HalfCarPitch4DOF", &HALF_CAR, "front."),
    ] {
        let path = root.join("target/fmu").join(format!("{id}.fmu"));
        if !path.exists() {
            eprintln!("{} is missing: run scripts/build.sh first", path.display());
            std::process::exit(1);
        }
        let fmu = fmu::Fmu::load(&path);
        let linear = cost(&fmu, ports, &[]);
        for (what, parameters) in stop_and_friction(prefix) {
            let parameters: Vec<(&str, f64)> =
                parameters.iter().map(|(n, v)| (n.as_str(), *v)).collect();
            let nonlinear = cost(&fmu, ports, &parameters);
            println!(
                "{id:>16}: linear {linear:8.0} ns   {what:<22} {nonlinear:9.0} ns   ratio {:6.1}",
                nonlinear / linear
            );
        }
    }
}
