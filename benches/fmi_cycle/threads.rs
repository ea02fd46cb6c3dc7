//! Throughput on two threads (issue 13): instances of one FMU, each stepped by its own thread,
//! against one instance on one thread, in the same run. FMI 2.0 lets every instance be used
//! from any thread; the FMU's shared state (the registry of live instances, the logger) must not
//! serialise them.

use std::sync::Barrier;
use std::time::Instant;

use crate::cycle::{Master, DT};
use crate::fmu::Fmu;
use crate::timing::Sample;

/// ns of wall time for `threads` threads each running `steps` full cycles on an instance of
/// its own (created before the clock starts).
fn wall_ns(fmu: &Fmu, threads: usize, steps: usize) -> f64 {
    let ready = Barrier::new(threads + 1);
    let done = Barrier::new(threads + 1);
    std::thread::scope(|scope| {
        for _ in 0..threads {
            scope.spawn(|| {
                let mut master = Master::new(fmu);
                master.cycles(100, |_| DT);
                ready.wait();
                master.cycles(steps, |_| DT);
                done.wait();
            });
        }
        ready.wait();
        let start = Instant::now();
        done.wait();
        start.elapsed().as_nanos() as f64
    })
}

/// Wall ns per cycle on one thread and on two (each thread `steps` cycles), `reps` runs of
/// each, interleaved.
pub struct Scaling {
    pub one: Sample,
    pub two: Sample,
}

impl Scaling {
    /// Steps per second on two threads over steps per second on one (mins of the same run).
    pub fn speedup(&self) -> f64 {
        2.0 * self.one.min() / self.two.min()
    }
}

pub fn measure(fmu: &Fmu, steps: usize, reps: usize) -> Scaling {
    let (mut one, mut two) = (Vec::new(), Vec::new());
    for _ in 0..reps {
        one.push(wall_ns(fmu, 1, steps) / steps as f64);
        two.push(wall_ns(fmu, 2, steps) / steps as f64);
    }
    one.sort_by(f64::total_cmp);
    two.sort_by(f64::total_cmp);
    Scaling {
        one: Sample(one),
        two: Sample(two),
    }
}
