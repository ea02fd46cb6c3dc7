//! Cost per communication step of every packaged FMU through its C API (issue 5), against the
//! bare physics step in Rust, plus accuracy per cost, instantiation time and memory per instance.
//! Prints a Markdown report; `scripts/bench.sh` writes it to bench/RESULTS.md.
//!
//! `cargo bench --bench fmi_cycle [-- [--quick] [--only <modelIdentifier>] [--steps <count>]]`
//! after `bash scripts/build.sh` (`--steps` e.g. for a short run under callgrind).
//! `-- --profile --only <modelIdentifier> --steps <count>` runs only the single-variable cycle
//! (set, step, get) of that FMU and of the C FMU, for a profiler:
//! `FMI_BENCH_KEEP=1 valgrind --tool=callgrind target/release/deps/fmi_cycle-* --profile ...`.

mod accuracy;
mod alloc_count;
mod baseline;
mod cycle;
mod fmu;
mod physics;
mod report;
mod targets;
mod threads;
mod timing;

use std::path::Path;

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (mut steps, reps, live) = if quick {
        (100_000, 3, 1_000)
    } else {
        (1_000_000, 7, 10_000)
    };
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--steps") {
        steps = args[i + 1].parse().expect("--steps <count>");
    }
    // FMI_BENCH_DIR: FMUs packaged elsewhere (a binary with symbols, for a profiler).
    let dir = std::env::var_os("FMI_BENCH_DIR").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu"),
        Into::into,
    );
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e} (run scripts/build.sh first)", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "fmu"))
        .collect();
    paths.sort();
    if let Some(i) = args.iter().position(|a| a == "--only") {
        let id = format!("{}.fmu", args.get(i + 1).expect("--only <modelIdentifier>"));
        paths.retain(|p| p.ends_with(&id));
    }
    // QuarterCar2DOF first: its memory figure is taken before anything else grew the heap.
    paths.sort_by_key(|p| !p.ends_with("QuarterCar2DOF.fmu"));
    let c_fmu = baseline::build();
    baseline::check_counting(&c_fmu);
    if args.iter().any(|a| a == "--profile") {
        for path in &paths {
            baseline::profile(&fmu::Fmu::load(path), &c_fmu, steps);
        }
        return;
    }
    let mut rows = Vec::new();
    let mut versus = Vec::new();
    let mut accuracy = None;
    let mut extras = Vec::new();
    let mut errors = None;
    for path in &paths {
        let fmu = fmu::Fmu::load(path);
        eprintln!("measuring {}", fmu.id);
        let is_2dof = fmu.id == "QuarterCar2DOF";
        let figures = cycle::measure(&fmu, steps, reps, if is_2dof { live } else { 0 });
        if is_2dof {
            accuracy = Some(accuracy::measure(&fmu, reps));
            errors = Some(targets::StepErrors {
                fmu: [
                    accuracy::step_error(&fmu, 10),
                    accuracy::step_error(&fmu, 1),
                ],
                c: [
                    accuracy::step_error(&c_fmu, 10),
                    accuracy::step_error(&c_fmu, 1),
                ],
            });
        }
        versus.push((fmu.id.clone(), baseline::compare(&fmu, &c_fmu, steps, reps)));
        extras.push(targets::Extra {
            heap_bytes: cycle::heap_per_instance(&fmu, 100),
            scaling: threads::measure(&fmu, steps / 2, reps),
        });
        rows.push((fmu.id.clone(), figures));
    }
    report::print(&rows, accuracy.as_ref(), steps, reps, live);
    report::print_versus_c(&versus, &c_fmu.id, steps, reps);
    let table: Vec<targets::Row> = rows
        .iter()
        .zip(&versus)
        .zip(&extras)
        .map(|(((id, cycle), (_, versus)), extra)| targets::Row {
            id,
            versus,
            cycle,
            extra,
        })
        .collect();
    targets::print(&table, errors.as_ref());
}
