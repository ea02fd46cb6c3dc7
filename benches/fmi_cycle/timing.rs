//! Repeated timing: min and median over repetitions (the machine is shared, so min is the figure
//! least disturbed by other processes).

use std::time::Instant;

/// ns per step of each repetition, sorted.
pub struct Sample(pub Vec<f64>);

impl Sample {
    pub fn min(&self) -> f64 {
        self.0[0]
    }
    pub fn median(&self) -> f64 {
        self.0[self.0.len() / 2]
    }
}

/// Runs `body(steps)` `repetitions` times; each run is timed and divided by `steps`.
pub fn repeat(repetitions: usize, steps: usize, mut body: impl FnMut(usize)) -> Sample {
    let mut ns: Vec<f64> = (0..repetitions)
        .map(|_| {
            let start = Instant::now();
            body(steps);
            start.elapsed().as_nanos() as f64 / steps as f64
        })
        .collect();
    ns.sort_by(f64::total_cmp);
    Sample(ns)
}

/// Median of single timings of `body` in ns.
pub fn median_each(count: usize, mut body: impl FnMut() -> u128) -> f64 {
    let mut ns: Vec<u128> = (0..count).map(|_| body()).collect();
    ns.sort_unstable();
    ns[count / 2] as f64
}

/// Resident set size in bytes (/proc/self/statm, second field, in pages).
pub fn resident_bytes() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: f64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * unsafe { libc::sysconf(libc::_SC_PAGESIZE) } as f64
}
