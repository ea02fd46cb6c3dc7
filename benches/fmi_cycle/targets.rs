//! The targets of issue 13, each measured in this run: against the hand-written C FMU, memory
//! and set-up per instance, throughput on two threads, and the exact step's error beside its
//! cost.

use crate::baseline::VersusC;
use crate::cycle::CycleFigures;
use crate::threads::Scaling;

/// What the issue-13 table needs of one FMU beside its [`VersusC`] and [`CycleFigures`].
pub struct Extra {
    pub heap_bytes: f64,
    pub scaling: Scaling,
}

/// Errors of body.z and wheel.z relative to their peaks (accuracy.rs), at 1 ms and 10 ms, of
/// QuarterCar2DOF and of the C FMU.
pub struct StepErrors {
    pub fmu: [f64; 2],
    pub c: [f64; 2],
}

fn verdict(ok: bool) -> &'static str {
    if ok {
        "met"
    } else {
        "NOT met"
    }
}

pub struct Row<'a> {
    pub id: &'a str,
    pub versus: &'a VersusC,
    pub cycle: &'a CycleFigures,
    pub extra: &'a Extra,
}

pub fn print(rows: &[Row], errors: Option<&StepErrors>) {
    println!("\n## Issue 13: memory, set-up, two threads, per FMU\n");
    println!("Heap: bytes in use after fmi2Instantiate + set-up + initialization + one fmi2DoStep");
    println!("of 100 instances, minus before, per instance (the allocation counter). Two threads:");
    println!("each steps an instance of its own through the full master cycle; speed-up = steps/s");
    println!("on two threads over steps/s on one (wall time, mins of the same run; each thread");
    println!("pinned to a CPU of its own). Control: a plain arithmetic loop that shares nothing,");
    println!("as long as the FMU's run, timed alike in the same repetitions: what the machine");
    println!("gave two threads then (the FMU's speed-up is conclusive only where the control's is");
    println!(">= 1.8).\n");
    println!("| FMU | heap per instance (KiB) | instantiate + init (us, median) | 1 thread (ns/cycle) | 2 threads (ns/cycle, wall) | speed-up | control speed-up |");
    println!("|---|---|---|---|---|---|---|");
    for r in rows {
        let s = &r.extra.scaling;
        println!(
            "| {} | {:.2} | {:.1} | {:.1} | {:.1} | {:.2} | {:.2} |",
            r.id,
            r.extra.heap_bytes / 1024.0,
            r.cycle.init_ns / 1e3,
            s.one.min(),
            s.two.min(),
            s.speedup(),
            s.control_speedup()
        );
    }
    if let Some(e) = errors {
        println!(
            "\n## Exact step beside its cost (QuarterCar2DOF and the C FMU, Example 26.3 road)\n"
        );
        println!(
            "Error: largest |error| of body.z and wheel.z at the 10 ms points relative to each"
        );
        println!(
            "peak, against the analytic solution (accuracy.rs); the C FMU holds road.h over a"
        );
        println!("step (it has no rate input) and integrates with 1 ms semi-implicit Euler.\n");
        println!("| FMU | cycle 1 ms (ns) | error at 1 ms | cycle 10 ms (ns) | error at 10 ms |");
        println!("|---|---|---|---|---|");
        if let Some(r) = rows.iter().find(|r| r.id == "QuarterCar2DOF") {
            let v = r.versus;
            println!(
                "| QuarterCar2DOF | {:.1} | {:.1e} | {:.1} | {:.1e} |",
                v.fmu[0].min(),
                e.fmu[0],
                v.fmu[1].min(),
                e.fmu[1]
            );
            println!(
                "| hand-written C | {:.1} | {:.1e} | {:.1} | {:.1e} |",
                v.c[0].min(),
                e.c[0],
                v.c[1].min(),
                e.c[1]
            );
        }
    }
    print_targets(rows);
}

fn print_targets(rows: &[Row]) {
    let Some(qc2) = rows.iter().find(|r| r.id == "QuarterCar2DOF") else {
        return;
    };
    println!("\n## Issue 13 targets\n");
    println!("| target | measured | |");
    println!("|---|---|---|");
    let v = qc2.versus;
    let (c1, c10) = (v.ratio(0), v.ratio(1));
    println!(
        "| QuarterCar2DOF set + step + get <= 1.0x the C FMU at 1 ms | {c1:.2}x | {} |",
        verdict(c1 <= 1.0)
    );
    println!(
        "| ... and below it at 10 ms | {c10:.2}x | {} |",
        verdict(c10 < 1.0)
    );
    let (set, get) = (v.ratio(2), v.ratio(3));
    println!(
        "| fmi2SetReal / fmi2GetReal of one variable <= 1.5x the C FMU's | {set:.2}x / {get:.2}x | {} |",
        verdict(set <= 1.5 && get <= 1.5)
    );
    let qc1 = rows.iter().find(|r| r.id == "QuarterCar1DOF");
    for id in ["Roll1DOF", "Roll3DOF"] {
        let (Some(r), Some(q)) = (rows.iter().find(|r| r.id == id), qc1) else {
            continue;
        };
        let ratio = r.versus.fmu[0].min() / q.versus.fmu[0].min();
        let allocations = r.versus.allocations_per_cycle + r.versus.allocations_per_single_cycle;
        println!(
            "| {id}: no allocation per cycle, cycle <= 4x QuarterCar1DOF's at 1 ms | {:.2} allocations, {ratio:.1}x | {} |",
            allocations,
            verdict(allocations == 0.0 && ratio <= 4.0)
        );
    }
    let heap = rows.iter().map(|r| r.extra.heap_bytes).fold(0.0, f64::max);
    println!(
        "| every FMU <= 8 KiB heap per live instance | largest {:.2} KiB | {} |",
        heap / 1024.0,
        verdict(heap <= 8192.0)
    );
    let init = rows.iter().map(|r| r.cycle.init_ns).fold(0.0, f64::max) / 1e3;
    println!(
        "| instantiate + initialize <= 20 us | largest {init:.1} us | {} |",
        verdict(init <= 20.0)
    );
    print_threads_target(rows);
}

/// The two-thread target over the FMUs whose run the machine could show it in (the control
/// reached 1.8x); "not shown" when it could for none.
fn print_threads_target(rows: &[Row]) {
    let conclusive: Vec<&Scaling> = rows
        .iter()
        .map(|r| &r.extra.scaling)
        .filter(|s| s.control_speedup() >= 1.8)
        .collect();
    let speedup = conclusive
        .iter()
        .map(|s| s.speedup())
        .fold(f64::INFINITY, f64::min);
    if conclusive.is_empty() {
        let control = rows
            .iter()
            .map(|r| r.extra.scaling.control_speedup())
            .fold(0.0, f64::max);
        println!(
            "| 2 threads >= 1.8x the steps/s of 1 thread | not shown: the control loop itself reached at most {control:.2}x | not measurable in this run |"
        );
        return;
    }
    println!(
        "| 2 threads >= 1.8x the steps/s of 1 thread | smallest {speedup:.2}x ({} of {} FMUs measured with the control >= 1.8x) | {} |",
        conclusive.len(),
        rows.len(),
        verdict(speedup >= 1.8)
    );
}
